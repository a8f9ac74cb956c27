//! glutInit's command line and glutInitDisplayString, as pure functions.

use crate::abi::glut as g;

/// The options glutInit understands, taken out of the command line.
#[derive(Debug, Default, PartialEq, Eq)]
pub struct InitOptions {
    pub display: Option<String>,
    pub geometry: Option<String>,
    pub direct: Option<bool>,
    pub iconic: bool,
    pub gldebug: bool,
    pub sync: bool,
    /// Indices (into the original argv) of the arguments left for the program.
    pub kept: Vec<usize>,
}

/// Scans argv[1..] as freeglut does: `-display NAME`, `-geometry SPEC`,
/// `-direct`, `-indirect`, `-iconic`, `-gldebug`, `-sync` are removed.
pub fn parse_args(args: &[String]) -> Result<InitOptions, String> {
    let mut o = InitOptions::default();
    if !args.is_empty() {
        o.kept.push(0);
    }
    let mut i = 1;
    while i < args.len() {
        match args[i].as_str() {
            "-display" => {
                i += 1;
                o.display = Some(
                    args.get(i)
                        .ok_or("-display parameter must be followed by display name")?
                        .clone(),
                );
            }
            "-geometry" => {
                i += 1;
                o.geometry = Some(
                    args.get(i)
                        .ok_or("-geometry parameter must be followed by window geometry settings")?
                        .clone(),
                );
            }
            "-direct" | "-indirect" => {
                let direct = args[i] == "-direct";
                if o.direct == Some(!direct) {
                    return Err("parameters ambiguity, -direct and -indirect cannot be both specified".into());
                }
                o.direct = Some(direct);
            }
            "-iconic" => o.iconic = true,
            "-gldebug" => o.gldebug = true,
            "-sync" => o.sync = true,
            _ => o.kept.push(i),
        }
        i += 1;
    }
    Ok(o)
}

/// An X11 geometry string `[=][W[xH]][{+-}X{+-}Y]`: the size and position it
/// gives. Negative offsets count from the right/bottom edge of a screen of
/// `screen` size.
#[derive(Debug, Default, PartialEq, Eq)]
pub struct Geometry {
    pub size: (Option<i32>, Option<i32>),
    pub position: Option<(i32, i32)>,
}

pub fn parse_geometry(spec: &str, screen: (i32, i32)) -> Option<Geometry> {
    let mut rest = spec.strip_prefix('=').unwrap_or(spec);
    let number = |s: &mut &str| -> Option<i32> {
        let n = s.bytes().take_while(u8::is_ascii_digit).count();
        if n == 0 {
            return None;
        }
        let v = s[..n].parse().ok();
        *s = &s[n..];
        v
    };
    let mut geo = Geometry::default();
    if rest.starts_with(|c: char| c.is_ascii_digit()) {
        geo.size.0 = number(&mut rest);
    }
    if let Some(r) = rest.strip_prefix(['x', 'X']) {
        rest = r;
        geo.size.1 = Some(number(&mut rest)?);
    }
    if rest.starts_with(['+', '-']) {
        let offset = |s: &mut &str| -> Option<(bool, i32)> {
            let negative = s.starts_with('-');
            *s = &s[1..];
            // "+-5" style offsets: a sign may follow.
            let inner_negative = s.starts_with('-');
            if s.starts_with(['+', '-']) {
                *s = &s[1..];
            }
            let v = number(s)?;
            Some((negative, if inner_negative { -v } else { v }))
        };
        let (xneg, x) = offset(&mut rest)?;
        if !rest.starts_with(['+', '-']) {
            return None;
        }
        let (yneg, y) = offset(&mut rest)?;
        let w = geo.size.0.unwrap_or(300);
        let h = geo.size.1.unwrap_or(300);
        let x = if xneg { screen.0 - x - w } else { x };
        let y = if yneg { screen.1 - y - h } else { y };
        geo.position = Some((x, y));
    }
    rest.is_empty().then_some(geo)
}

/// glutInitDisplayString: the display mode bits its words ask for
/// (`rgba double depth>=16 stencil ...`); unknown words are returned too.
pub fn parse_display_string(text: &str) -> (u32, Vec<String>) {
    let mut mode = 0;
    let mut unknown = Vec::new();
    for word in text.split_ascii_whitespace() {
        let name_end = word.find(['=', '!', '<', '>', '~']).unwrap_or(word.len());
        let name = &word[..name_end];
        // `depth=0`, `samples=0`, `stencil~0` turn the capability off.
        let value = word[name_end..].trim_start_matches(['=', '!', '<', '>', '~']);
        let off = value == "0" && !word[name_end..].starts_with('!');
        let bit = match name {
            "alpha" => g::GLUT_ALPHA,
            "acc" | "acca" => g::GLUT_ACCUM | if name == "acca" { g::GLUT_ALPHA } else { 0 },
            "blue" | "green" | "red" | "rgb" | "rgba" | "buffer" | "conformant" | "slow" | "win32pfd" | "xvisual"
            | "xstaticgray" | "xgrayscale" | "xstaticcolor" | "xpseudocolor" | "xtruecolor" | "xdirectcolor"
            | "num" => g::GLUT_RGBA,
            "depth" => g::GLUT_DEPTH,
            "double" => g::GLUT_DOUBLE,
            "single" => g::GLUT_SINGLE,
            "index" => g::GLUT_INDEX,
            "luminance" => g::GLUT_LUMINANCE,
            "stencil" => g::GLUT_STENCIL,
            "samples" => g::GLUT_MULTISAMPLE,
            "stereo" => g::GLUT_STEREO,
            "aux" => g::GLUT_AUX,
            "borderless" => g::GLUT_BORDERLESS,
            "captionless" => g::GLUT_CAPTIONLESS,
            _ => {
                unknown.push(word.to_owned());
                continue;
            }
        };
        if !off {
            mode |= bit as u32;
        }
    }
    (mode, unknown)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn glut_options_are_taken_out() {
        let a = args(&[
            "prog",
            "-geometry",
            "640x480+10+20",
            "file",
            "-iconic",
            "-direct",
            "-display",
            ":1",
            "-x",
        ]);
        let o = parse_args(&a).unwrap();
        assert_eq!(o.kept, vec![0, 3, 8]);
        assert_eq!(o.geometry.as_deref(), Some("640x480+10+20"));
        assert_eq!(o.display.as_deref(), Some(":1"));
        assert_eq!(o.direct, Some(true));
        assert!(o.iconic && !o.gldebug);
        assert!(
            parse_args(&args(&["p", "-geometry"]))
                .unwrap_err()
                .contains("-geometry")
        );
        assert!(
            parse_args(&args(&["p", "-direct", "-indirect"]))
                .unwrap_err()
                .contains("ambiguity")
        );
        assert_eq!(parse_args(&[]).unwrap().kept, Vec::<usize>::new());
    }

    #[test]
    fn geometry_strings() {
        let screen = (1280, 1024);
        assert_eq!(
            parse_geometry("640x480+10+20", screen),
            Some(Geometry {
                size: (Some(640), Some(480)),
                position: Some((10, 20))
            })
        );
        assert_eq!(
            parse_geometry("=200x100", screen),
            Some(Geometry {
                size: (Some(200), Some(100)),
                position: None
            })
        );
        assert_eq!(
            parse_geometry("100x50-0-10", screen),
            Some(Geometry {
                size: (Some(100), Some(50)),
                position: Some((1180, 964))
            })
        );
        assert_eq!(
            parse_geometry("+5+6", screen),
            Some(Geometry {
                size: (None, None),
                position: Some((5, 6))
            })
        );
        assert_eq!(parse_geometry("640x", screen), None);
        assert_eq!(parse_geometry("abc", screen), None);
    }

    #[test]
    fn display_strings() {
        let (mode, unknown) = parse_display_string("rgba double depth>=16 stencil~8 samples=0 wobbly");
        assert_eq!(mode, (g::GLUT_DOUBLE | g::GLUT_DEPTH | g::GLUT_STENCIL) as u32);
        assert_eq!(unknown, vec!["wobbly".to_string()]);
    }
}
