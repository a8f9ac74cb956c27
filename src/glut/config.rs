//! The environment variables that drive an unchanged GLUT program
//! (`SOFTGL_OUTPUT`, `SOFTGL_FRAMES`, `SOFTGL_EVENTS`, `SOFTGL_SIZE`,
//! `SOFTGL_ALPHA`, `SOFTGL_VERBOSE`, `SOFTGL_SHEET`, `SOFTGL_ANIMATION`),
//! read once at glutInit.

use super::animation::Format;

/// Which frames are written (`SOFTGL_FRAMES`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FrameSelection {
    Last,
    First,
    All,
    /// Inclusive ranges of frame numbers (frames count from 1).
    List(Vec<(u32, u32)>),
}

impl FrameSelection {
    pub fn parse(spec: &str) -> Result<FrameSelection, String> {
        let spec = spec.trim();
        match spec {
            "" | "last" => return Ok(FrameSelection::Last),
            "first" => return Ok(FrameSelection::First),
            "all" => return Ok(FrameSelection::All),
            _ => {}
        }
        let number = |s: &str| -> Result<u32, String> {
            match s.trim().parse::<u32>() {
                Ok(n) if n >= 1 => Ok(n),
                _ => Err(format!(
                    "SOFTGL_FRAMES: `{s}` is not a frame number (frames count from 1); \
                     expected last, first, all or a list like 1,3,5-7"
                )),
            }
        };
        let mut ranges = Vec::new();
        for part in spec.split(',') {
            let range = match part.split_once('-') {
                Some((a, b)) => (number(a)?, number(b)?),
                None => {
                    let n = number(part)?;
                    (n, n)
                }
            };
            if range.0 > range.1 {
                return Err(format!("SOFTGL_FRAMES: the range `{part}` is empty"));
            }
            ranges.push(range);
        }
        Ok(FrameSelection::List(ranges))
    }

    /// Whether frame `n` is written as soon as it is drawn (`last` is only
    /// known when the program ends).
    pub fn selects(&self, n: u32) -> bool {
        match self {
            FrameSelection::Last => false,
            FrameSelection::First => n == 1,
            FrameSelection::All => true,
            FrameSelection::List(r) => r.iter().any(|&(a, b)| (a..=b).contains(&n)),
        }
    }

    /// Whether more than one frame can be selected: then file names without
    /// a `%d` pattern get a `-NNNN` frame number.
    pub fn several(&self) -> bool {
        match self {
            FrameSelection::Last | FrameSelection::First => false,
            FrameSelection::All => true,
            FrameSelection::List(r) => r.len() > 1 || r.iter().any(|&(a, b)| a != b),
        }
    }

    /// The highest frame number a list names (to warn about missing frames).
    pub fn highest(&self) -> Option<u32> {
        match self {
            FrameSelection::List(r) => r.iter().map(|&(_, b)| b).max(),
            FrameSelection::First => Some(1),
            _ => None,
        }
    }
}

/// `WxH` with both at least 1.
pub fn parse_size(text: &str) -> Option<(i32, i32)> {
    let (w, h) = text.trim().split_once(['x', 'X'])?;
    let w: i32 = w.trim().parse().ok()?;
    let h: i32 = h.trim().parse().ok()?;
    (w >= 1 && h >= 1 && w <= 16384 && h <= 16384).then_some((w, h))
}

/// The file name of frame `frame`: `%d` / `%0Nd` in `pattern` become the
/// frame number; otherwise, when several frames are written, `-NNNN` goes
/// before the extension.
pub fn frame_path(pattern: &str, frame: u32, several: bool) -> String {
    if let Some(path) = substitute_number(pattern, frame) {
        return path;
    }
    if !several {
        return pattern.to_owned();
    }
    let name_start = pattern.rfind('/').map_or(0, |i| i + 1);
    match pattern[name_start..].rfind('.') {
        Some(dot) if dot > 0 => {
            let dot = name_start + dot;
            format!("{}-{frame:04}{}", &pattern[..dot], &pattern[dot..])
        }
        _ => format!("{pattern}-{frame:04}"),
    }
}

/// Replaces every `%d` / `%0Nd` (and turns `%%` into `%`); `None` if there is
/// no number pattern.
fn substitute_number(pattern: &str, n: u32) -> Option<String> {
    let mut out = String::new();
    let mut found = false;
    let mut rest = pattern;
    while let Some(i) = rest.find('%') {
        out.push_str(&rest[..i]);
        let after = &rest[i + 1..];
        if let Some(tail) = after.strip_prefix('%') {
            out.push('%');
            rest = tail;
            continue;
        }
        let digits = after.bytes().take_while(u8::is_ascii_digit).count();
        if after[digits..].starts_with('d') {
            let spec = &after[..digits];
            let width: usize = spec.parse().unwrap_or(0);
            if spec.starts_with('0') {
                out.push_str(&format!("{n:0width$}"));
            } else {
                out.push_str(&format!("{n:width$}"));
            }
            found = true;
            rest = &after[digits + 1..];
        } else {
            out.push('%');
            rest = after;
        }
    }
    out.push_str(rest);
    found.then_some(out)
}

/// Everything read from the environment.
#[derive(Clone, Debug)]
pub struct Config {
    /// `SOFTGL_OUTPUT`, or `None` for `<program>.png`.
    pub output: Option<String>,
    pub frames: FrameSelection,
    /// The event script text (`SOFTGL_EVENTS`, or the file it names with `@path`).
    pub events: String,
    pub size: Option<(i32, i32)>,
    pub alpha: bool,
    pub verbose: bool,
    /// `SOFTGL_SHEET`: where the contact sheet of the frames goes.
    pub sheet: Option<String>,
    /// `SOFTGL_ANIMATION`: a `.gif` or `.apng` of every presented frame,
    /// written beside the PNG frames.
    pub animation: Option<String>,
}

impl Default for Config {
    fn default() -> Config {
        Config {
            output: None,
            frames: FrameSelection::Last,
            events: String::new(),
            size: None,
            alpha: false,
            verbose: false,
            sheet: None,
            animation: None,
        }
    }
}

fn flag(name: &str) -> bool {
    std::env::var(name).is_ok_and(|v| {
        let v = v.trim();
        !v.is_empty() && v != "0" && !v.eq_ignore_ascii_case("false") && !v.eq_ignore_ascii_case("no")
    })
}

impl Config {
    /// Reads the variables; a malformed one is an error (the caller exits
    /// with status 2).
    pub fn from_env() -> Result<Config, String> {
        let output = std::env::var("SOFTGL_OUTPUT").ok().filter(|s| !s.is_empty());
        let frames = match std::env::var("SOFTGL_FRAMES") {
            Ok(s) => FrameSelection::parse(&s)?,
            Err(_) => FrameSelection::Last,
        };
        let size = match std::env::var("SOFTGL_SIZE") {
            Ok(s) if !s.trim().is_empty() => {
                Some(parse_size(&s).ok_or_else(|| format!("SOFTGL_SIZE: `{s}` is not WxH (like 640x480)"))?)
            }
            _ => None,
        };
        let events = match std::env::var("SOFTGL_EVENTS") {
            Ok(s) => match s.trim().strip_prefix('@') {
                Some(path) => std::fs::read_to_string(path)
                    .map_err(|e| format!("SOFTGL_EVENTS: cannot read the script file {path}: {e}"))?,
                None => s,
            },
            Err(_) => String::new(),
        };
        let animation = std::env::var("SOFTGL_ANIMATION").ok().filter(|s| !s.is_empty());
        if let Some(path) = &animation
            && Format::of(path).is_none()
        {
            return Err(format!("SOFTGL_ANIMATION: `{path}` must end in .gif or .apng"));
        }
        Ok(Config {
            output,
            frames,
            events,
            size,
            alpha: flag("SOFTGL_ALPHA"),
            verbose: flag("SOFTGL_VERBOSE"),
            sheet: std::env::var("SOFTGL_SHEET").ok().filter(|s| !s.is_empty()),
            animation,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_selections() {
        assert_eq!(FrameSelection::parse("").unwrap(), FrameSelection::Last);
        assert_eq!(FrameSelection::parse("first").unwrap(), FrameSelection::First);
        let list = FrameSelection::parse("1,3,5-7").unwrap();
        let picked: Vec<u32> = (1..10).filter(|&n| list.selects(n)).collect();
        assert_eq!(picked, vec![1, 3, 5, 6, 7]);
        assert!(list.several());
        assert!(!FrameSelection::parse("4").unwrap().several());
        assert!(FrameSelection::All.several() && FrameSelection::All.selects(99));
        assert!(!FrameSelection::Last.selects(1));
        for bad in ["0", "x", "3-1", "1,,2", "-2"] {
            assert!(FrameSelection::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn frame_file_names() {
        assert_eq!(frame_path("out.png", 3, false), "out.png");
        assert_eq!(frame_path("out.png", 3, true), "out-0003.png");
        assert_eq!(frame_path("dir.d/out", 12, true), "dir.d/out-0012");
        assert_eq!(frame_path("f%03d.png", 7, false), "f007.png");
        assert_eq!(frame_path("f%d.png", 42, true), "f42.png");
        assert_eq!(frame_path("a%%b%d.png", 5, true), "a%b5.png");
        assert_eq!(frame_path(".hidden", 2, true), ".hidden-0002");
    }

    #[test]
    fn sizes() {
        assert_eq!(parse_size("640x480"), Some((640, 480)));
        assert_eq!(parse_size(" 1X2 "), Some((1, 2)));
        assert_eq!(parse_size("0x5"), None);
        assert_eq!(parse_size("640"), None);
    }
}
