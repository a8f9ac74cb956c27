//! The event script (`SOFTGL_EVENTS`): what the headless "user" does once
//! glutMainLoop has shown the window.
//!
//! A script is a list of whitespace-separated tokens, `name` or
//! `name:arguments`; `#` starts a comment that runs to the end of the line and
//! double quotes group text with spaces (`menu:right:"Quit program"`). The
//! syntax is documented with examples in docs/glut.md.

use crate::abi::glut as g;

/// Press (down then up), or only one half of it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Press,
    Down,
    Up,
}

/// One step of a menu path: a 1-based item number or an entry label.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MenuStep {
    Index(usize),
    Label(String),
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Event {
    /// An ASCII key (glutKeyboardFunc / glutKeyboardUpFunc).
    Key {
        key: u8,
        phase: Phase,
    },
    /// A GLUT_KEY_* key (glutSpecialFunc / glutSpecialUpFunc).
    Special {
        key: i32,
        phase: Phase,
    },
    /// The modifier keys held from now on (GLUT_ACTIVE_* bits).
    Modifiers(i32),
    /// A mouse button at a position (or where the pointer is).
    Button {
        button: i32,
        phase: Phase,
        at: Option<(i32, i32)>,
    },
    /// The pointer moves (motion while a button is held, else passive).
    Move {
        x: i32,
        y: i32,
    },
    /// Button down at `from`, `steps` moves ending at `to`, button up.
    Drag {
        button: i32,
        from: (i32, i32),
        to: (i32, i32),
        steps: u32,
    },
    /// One wheel notch: direction +1 (up) or -1 (down).
    Wheel {
        direction: i32,
        at: Option<(i32, i32)>,
    },
    /// The pointer enters (true) or leaves the window.
    Entry(bool),
    /// The user resizes the window.
    Reshape {
        width: i32,
        height: i32,
    },
    /// `n` ticks of the idle callback.
    Idle(u32),
    /// The virtual clock advances; due timers fire.
    Wait(u32),
    /// An explicit redisplay of the event window.
    Redisplay,
    /// The menu attached to `button` is opened and the entry at `path` picked.
    Menu {
        button: i32,
        path: Vec<MenuStep>,
    },
    /// Later events go to window `id`.
    Window(i32),
    Show,
    Hide,
    /// The user closes the event window (as with the window manager's button).
    Close,
}

/// A parsed event, with the token it came from (for messages).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Step {
    pub event: Event,
    pub token: String,
    /// 1-based position of the token in the script.
    pub number: usize,
}

/// Parses a whole script.
pub fn parse(text: &str) -> Result<Vec<Step>, String> {
    let mut steps = Vec::new();
    for (i, token) in tokenize(text)?.into_iter().enumerate() {
        let number = i + 1;
        let events = parse_token(&token).map_err(|e| format!("token {number} `{token}`: {e}"))?;
        steps.extend(events.into_iter().map(|event| Step {
            event,
            token: token.clone(),
            number,
        }));
    }
    Ok(steps)
}

/// Splits on whitespace outside double quotes and drops `#` comments. The
/// quotes stay in the tokens (menu paths need to know what was quoted).
fn tokenize(text: &str) -> Result<Vec<String>, String> {
    let mut tokens = Vec::new();
    let mut current = String::new();
    let mut quoted = false;
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if quoted {
            current.push(c);
            if c == '\\' {
                if let Some(n) = chars.next() {
                    current.push(n);
                }
            } else if c == '"' {
                quoted = false;
            }
        } else if c.is_whitespace() {
            if !current.is_empty() {
                tokens.push(std::mem::take(&mut current));
            }
        } else if c == '#' && current.is_empty() {
            for n in chars.by_ref() {
                if n == '\n' {
                    break;
                }
            }
        } else {
            if c == '"' {
                quoted = true;
            }
            current.push(c);
        }
    }
    if quoted {
        return Err(format!("unterminated double quote in `{current}`"));
    }
    if !current.is_empty() {
        tokens.push(current);
    }
    Ok(tokens)
}

/// Removes double quotes and backslash escapes inside them.
fn unquote(text: &str) -> String {
    let mut out = String::new();
    let mut quoted = false;
    let mut chars = text.chars();
    while let Some(c) = chars.next() {
        match c {
            '"' => quoted = !quoted,
            '\\' if quoted => {
                if let Some(n) = chars.next() {
                    out.push(n);
                }
            }
            _ => out.push(c),
        }
    }
    out
}

/// Splits on `sep` outside double quotes.
fn split_outside_quotes(text: &str, sep: char) -> Vec<&str> {
    let mut parts = Vec::new();
    let mut quoted = false;
    let mut escaped = false;
    let mut start = 0;
    for (i, c) in text.char_indices() {
        if escaped {
            escaped = false;
            continue;
        }
        match c {
            '\\' if quoted => escaped = true,
            '"' => quoted = !quoted,
            c if c == sep && !quoted => {
                parts.push(&text[start..i]);
                start = i + c.len_utf8();
            }
            _ => {}
        }
    }
    parts.push(&text[start..]);
    parts
}

fn parse_token(token: &str) -> Result<Vec<Event>, String> {
    let (name, args) = match token.split_once(':') {
        Some((n, a)) => (n, Some(a)),
        None => (token, None),
    };
    let need = |what: &str| {
        args.filter(|a| !a.is_empty())
            .ok_or_else(|| format!("`{name}` needs {what}"))
    };
    let none = |e: Event| match args {
        None => Ok(vec![e]),
        Some(_) => Err(format!("`{name}` takes no arguments")),
    };
    match name.to_ascii_lowercase().as_str() {
        "key" => Ok(vec![Event::Key {
            key: key_code(&unquote(need("a key, like key:a or key:ESC")?))?,
            phase: Phase::Press,
        }]),
        "keydown" => Ok(vec![Event::Key {
            key: key_code(&unquote(need("a key")?))?,
            phase: Phase::Down,
        }]),
        "keyup" => Ok(vec![Event::Key {
            key: key_code(&unquote(need("a key")?))?,
            phase: Phase::Up,
        }]),
        "keys" => keys_text(&unquote(need("text, like keys:w{UP}{UP}")?)),
        "special" => Ok(vec![Event::Special {
            key: special_code(need("a key name, like special:UP")?)?,
            phase: Phase::Press,
        }]),
        "specialdown" => Ok(vec![Event::Special {
            key: special_code(need("a key name")?)?,
            phase: Phase::Down,
        }]),
        "specialup" => Ok(vec![Event::Special {
            key: special_code(need("a key name")?)?,
            phase: Phase::Up,
        }]),
        "mod" | "mods" => Ok(vec![Event::Modifiers(modifiers(need(
            "modifiers, like mod:shift+ctrl or mod:none",
        )?)?)]),
        "click" | "down" | "up" => {
            let args = need("a button, like click:left:10,20")?;
            let phase = match name.to_ascii_lowercase().as_str() {
                "click" => Phase::Press,
                "down" => Phase::Down,
                _ => Phase::Up,
            };
            let (button, at) = match args.split_once(':') {
                Some((b, p)) => (b, Some(point(p)?)),
                None => (args, None),
            };
            Ok(vec![Event::Button {
                button: button_code(button)?,
                phase,
                at,
            }])
        }
        "move" => {
            let (x, y) = point(need("a position, like move:10,20")?)?;
            Ok(vec![Event::Move { x, y }])
        }
        "drag" => {
            let args = need("a button and two positions, like drag:left:10,20:50,60")?;
            let parts: Vec<&str> = args.split(':').collect();
            if parts.len() != 3 && parts.len() != 4 {
                return Err("expected drag:BUTTON:X1,Y1:X2,Y2 or drag:BUTTON:X1,Y1:X2,Y2:STEPS".into());
            }
            let steps = match parts.get(3) {
                Some(s) => count(s, "the number of moves")?,
                None => 1,
            };
            Ok(vec![Event::Drag {
                button: button_code(parts[0])?,
                from: point(parts[1])?,
                to: point(parts[2])?,
                steps,
            }])
        }
        "wheel" => {
            let args = need("a direction, like wheel:up or wheel:down:10,20")?;
            let (dir, at) = match args.split_once(':') {
                Some((d, p)) => (d, Some(point(p)?)),
                None => (args, None),
            };
            let direction = match dir.to_ascii_lowercase().as_str() {
                "up" | "+1" | "1" => 1,
                "down" | "-1" => -1,
                _ => return Err(format!("`{dir}` is not a wheel direction (up or down)")),
            };
            Ok(vec![Event::Wheel { direction, at }])
        }
        "enter" => none(Event::Entry(true)),
        "leave" => none(Event::Entry(false)),
        "reshape" => {
            let (width, height) = crate::glut::config::parse_size(need("a size, like reshape:640x480")?)
                .ok_or("expected a size WxH, like reshape:640x480")?;
            Ok(vec![Event::Reshape { width, height }])
        }
        "idle" => Ok(vec![Event::Idle(match args {
            Some(n) => count(n, "the number of idle ticks")?,
            None => 1,
        })]),
        "wait" => Ok(vec![Event::Wait(duration(need(
            "a time in milliseconds, like wait:500",
        )?)?)]),
        "redisplay" => none(Event::Redisplay),
        "menu" => {
            let args = need("a button and an entry, like menu:right:2 or menu:right:Colors/Red")?;
            let (button, path) = args
                .split_once(':')
                .ok_or("expected menu:BUTTON:ENTRY, like menu:right:2")?;
            let mut steps = Vec::new();
            for part in split_outside_quotes(path, '/') {
                let quoted = part.contains('"');
                let text = unquote(part);
                if text.is_empty() {
                    return Err("an empty menu entry in the path".into());
                }
                match text.parse::<usize>() {
                    Ok(n) if !quoted => {
                        if n == 0 {
                            return Err("menu items count from 1".into());
                        }
                        steps.push(MenuStep::Index(n))
                    }
                    _ => steps.push(MenuStep::Label(text)),
                }
            }
            Ok(vec![Event::Menu {
                button: button_code(button)?,
                path: steps,
            }])
        }
        "window" => {
            let id: i32 = need("a window number, like window:2")?
                .parse()
                .map_err(|_| "expected a window number".to_string())?;
            if id < 1 {
                return Err("window numbers start at 1".into());
            }
            Ok(vec![Event::Window(id)])
        }
        "show" => none(Event::Show),
        "hide" => none(Event::Hide),
        "close" => none(Event::Close),
        _ => Err(format!(
            "unknown event `{name}` (known: key keydown keyup keys special specialdown specialup mod \
             click down up move drag wheel enter leave reshape idle wait redisplay menu window show hide close)"
        )),
    }
}

fn count(text: &str, what: &str) -> Result<u32, String> {
    match text.trim().parse::<u32>() {
        Ok(n) if n <= 1_000_000 => Ok(n),
        _ => Err(format!("`{text}` is not a valid count for {what} (0 to 1000000)")),
    }
}

/// `500`, `500ms` or `2s`, in milliseconds.
fn duration(text: &str) -> Result<u32, String> {
    let t = text.trim();
    let (number, scale) = if let Some(n) = t.strip_suffix("ms") {
        (n, 1)
    } else if let Some(n) = t.strip_suffix('s') {
        (n, 1000)
    } else {
        (t, 1)
    };
    number
        .parse::<u32>()
        .ok()
        .and_then(|n| n.checked_mul(scale))
        .filter(|&ms| ms <= 86_400_000)
        .ok_or_else(|| format!("`{text}` is not a time (milliseconds like 500, or 500ms, 2s; at most a day)"))
}

fn point(text: &str) -> Result<(i32, i32), String> {
    let (x, y) = text
        .split_once(',')
        .ok_or_else(|| format!("`{text}` is not a position X,Y"))?;
    let x: i32 = x
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a position X,Y"))?;
    let y: i32 = y
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a position X,Y"))?;
    Ok((x, y))
}

fn button_code(text: &str) -> Result<i32, String> {
    match text.to_ascii_lowercase().as_str() {
        "left" => Ok(g::GLUT_LEFT_BUTTON),
        "middle" => Ok(g::GLUT_MIDDLE_BUTTON),
        "right" => Ok(g::GLUT_RIGHT_BUTTON),
        other => match other.parse::<i32>() {
            Ok(n) if (0..32).contains(&n) => Ok(n),
            _ => Err(format!(
                "`{text}` is not a mouse button (left, middle, right or a number 0-31)"
            )),
        },
    }
}

/// Named characters, shared with the `{NAME}` form of `keys:`.
fn named_char(name: &str) -> Option<u8> {
    Some(match name.to_ascii_uppercase().as_str() {
        "ESC" | "ESCAPE" => 27,
        "ENTER" | "RETURN" | "CR" => 13,
        "TAB" => 9,
        "SPACE" => b' ',
        "BS" | "BACKSPACE" => 8,
        "DEL" => 127,
        "LBRACE" => b'{',
        "RBRACE" => b'}',
        "COLON" => b':',
        "HASH" => b'#',
        "QUOTE" => b'"',
        _ => return None,
    })
}

/// `a` (the character itself), a name (`ESC`), `#65` or `0x41`.
fn key_code(text: &str) -> Result<u8, String> {
    let bytes = text.as_bytes();
    if bytes.len() == 1 {
        return Ok(bytes[0]);
    }
    if let Some(c) = named_char(text) {
        return Ok(c);
    }
    let number = if let Some(d) = text.strip_prefix('#') {
        d.parse::<u32>().ok()
    } else if let Some(h) = text.strip_prefix("0x").or_else(|| text.strip_prefix("0X")) {
        u32::from_str_radix(h, 16).ok()
    } else {
        None
    };
    match number {
        Some(n) if n <= 255 => Ok(n as u8),
        _ => Err(format!(
            "`{text}` is not a key: use one character, a name (ESC ENTER TAB SPACE BS DEL), \
             #CODE or 0xHEX; for special keys use special:NAME"
        )),
    }
}

fn special_code(text: &str) -> Result<i32, String> {
    let upper = text.to_ascii_uppercase();
    if let Some(n) = upper.strip_prefix('F').and_then(|n| n.parse::<i32>().ok())
        && (1..=12).contains(&n)
    {
        return Ok(g::GLUT_KEY_F1 + n - 1);
    }
    Ok(match upper.as_str() {
        "LEFT" => g::GLUT_KEY_LEFT,
        "UP" => g::GLUT_KEY_UP,
        "RIGHT" => g::GLUT_KEY_RIGHT,
        "DOWN" => g::GLUT_KEY_DOWN,
        "PAGE_UP" | "PAGEUP" | "PGUP" => g::GLUT_KEY_PAGE_UP,
        "PAGE_DOWN" | "PAGEDOWN" | "PGDN" => g::GLUT_KEY_PAGE_DOWN,
        "HOME" => g::GLUT_KEY_HOME,
        "END" => g::GLUT_KEY_END,
        "INSERT" | "INS" => g::GLUT_KEY_INSERT,
        "NUM_LOCK" => g::GLUT_KEY_NUM_LOCK,
        "BEGIN" => g::GLUT_KEY_BEGIN,
        "DELETE" => g::GLUT_KEY_DELETE,
        "SHIFT_L" => g::GLUT_KEY_SHIFT_L,
        "SHIFT_R" => g::GLUT_KEY_SHIFT_R,
        "CTRL_L" => g::GLUT_KEY_CTRL_L,
        "CTRL_R" => g::GLUT_KEY_CTRL_R,
        "ALT_L" => g::GLUT_KEY_ALT_L,
        "ALT_R" => g::GLUT_KEY_ALT_R,
        "SUPER_L" => g::GLUT_KEY_SUPER_L,
        "SUPER_R" => g::GLUT_KEY_SUPER_R,
        _ => match text.parse::<i32>() {
            Ok(n) if n >= 0 => n,
            _ => {
                return Err(format!(
                    "`{text}` is not a special key (F1-F12 LEFT UP RIGHT DOWN PAGE_UP PAGE_DOWN HOME END \
                     INSERT DELETE NUM_LOCK BEGIN SHIFT_L ... or a number)"
                ));
            }
        },
    })
}

fn modifiers(text: &str) -> Result<i32, String> {
    if text.eq_ignore_ascii_case("none") {
        return Ok(0);
    }
    let mut bits = 0;
    for part in text.split('+') {
        bits |= match part.to_ascii_lowercase().as_str() {
            "shift" => g::GLUT_ACTIVE_SHIFT,
            "ctrl" | "control" => g::GLUT_ACTIVE_CTRL,
            "alt" => g::GLUT_ACTIVE_ALT,
            "super" => g::GLUT_ACTIVE_SUPER,
            _ => {
                return Err(format!("`{part}` is not a modifier (shift, ctrl, alt, super or none)"));
            }
        };
    }
    Ok(bits)
}

/// `keys:` text: each character is pressed and released; `{NAME}` is a
/// special key (`{UP}`, `{F1}`, `{PGUP}`...) or a named character (`{ESC}`,
/// `{LBRACE}`...), as in the mesaref tool's REF_KEYS.
fn keys_text(text: &str) -> Result<Vec<Event>, String> {
    let mut events = Vec::new();
    let mut rest = text;
    while let Some(c) = rest.chars().next() {
        if c == '{' {
            let end = rest
                .find('}')
                .ok_or("a `{` without its `}` (write {LBRACE} for the character)")?;
            let name = &rest[1..end];
            let event = match named_char(name) {
                Some(k) => Event::Key {
                    key: k,
                    phase: Phase::Press,
                },
                None => Event::Special {
                    key: special_code(name)?,
                    phase: Phase::Press,
                },
            };
            events.push(event);
            rest = &rest[end + 1..];
        } else {
            if !c.is_ascii() {
                return Err(format!("`{c}` is not an ASCII key"));
            }
            events.push(Event::Key {
                key: c as u8,
                phase: Phase::Press,
            });
            rest = &rest[1..];
        }
    }
    Ok(events)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn events(text: &str) -> Vec<Event> {
        parse(text).unwrap().into_iter().map(|s| s.event).collect()
    }

    #[test]
    fn keys_and_special_keys() {
        assert_eq!(
            events("key:a key:: key:ESC keydown:#65 keyup:0x42 special:UP specialup:F12 special:PAGE_DOWN"),
            vec![
                Event::Key {
                    key: b'a',
                    phase: Phase::Press
                },
                Event::Key {
                    key: b':',
                    phase: Phase::Press
                },
                Event::Key {
                    key: 27,
                    phase: Phase::Press
                },
                Event::Key {
                    key: 65,
                    phase: Phase::Down
                },
                Event::Key {
                    key: 0x42,
                    phase: Phase::Up
                },
                Event::Special {
                    key: g::GLUT_KEY_UP,
                    phase: Phase::Press
                },
                Event::Special {
                    key: g::GLUT_KEY_F12,
                    phase: Phase::Up
                },
                Event::Special {
                    key: g::GLUT_KEY_PAGE_DOWN,
                    phase: Phase::Press
                },
            ]
        );
        assert_eq!(
            events("keys:w{UP}{ESC}"),
            vec![
                Event::Key {
                    key: b'w',
                    phase: Phase::Press
                },
                Event::Special {
                    key: g::GLUT_KEY_UP,
                    phase: Phase::Press
                },
                Event::Key {
                    key: 27,
                    phase: Phase::Press
                },
            ]
        );
    }

    #[test]
    fn mouse_events() {
        assert_eq!(
            events(
                "mod:shift+ctrl click:left:10,20 down:right up:2:5,6 move:-3,4 wheel:down:1,2 drag:middle:0,0:10,10:5 mod:none"
            ),
            vec![
                Event::Modifiers(g::GLUT_ACTIVE_SHIFT | g::GLUT_ACTIVE_CTRL),
                Event::Button {
                    button: g::GLUT_LEFT_BUTTON,
                    phase: Phase::Press,
                    at: Some((10, 20))
                },
                Event::Button {
                    button: g::GLUT_RIGHT_BUTTON,
                    phase: Phase::Down,
                    at: None
                },
                Event::Button {
                    button: 2,
                    phase: Phase::Up,
                    at: Some((5, 6))
                },
                Event::Move { x: -3, y: 4 },
                Event::Wheel {
                    direction: -1,
                    at: Some((1, 2))
                },
                Event::Drag {
                    button: g::GLUT_MIDDLE_BUTTON,
                    from: (0, 0),
                    to: (10, 10),
                    steps: 5
                },
                Event::Modifiers(0),
            ]
        );
    }

    #[test]
    fn window_time_and_menu_events() {
        let text = "# a comment\nreshape:640x480 idle idle:3 wait:250 wait:2s redisplay enter leave\n\
                    window:2 show hide close menu:right:2/\"Red / dark\" menu:left:Quit";
        assert_eq!(
            events(text),
            vec![
                Event::Reshape {
                    width: 640,
                    height: 480
                },
                Event::Idle(1),
                Event::Idle(3),
                Event::Wait(250),
                Event::Wait(2000),
                Event::Redisplay,
                Event::Entry(true),
                Event::Entry(false),
                Event::Window(2),
                Event::Show,
                Event::Hide,
                Event::Close,
                Event::Menu {
                    button: g::GLUT_RIGHT_BUTTON,
                    path: vec![MenuStep::Index(2), MenuStep::Label("Red / dark".into())]
                },
                Event::Menu {
                    button: g::GLUT_LEFT_BUTTON,
                    path: vec![MenuStep::Label("Quit".into())]
                },
            ]
        );
    }

    #[test]
    fn bad_scripts_say_which_token() {
        let cases = [
            ("key:a jump", "token 2 `jump`: unknown event"),
            ("click:left:10", "not a position"),
            ("special:FOO", "not a special key"),
            ("reshape:10", "WxH"),
            ("key:abc", "not a key"),
            ("menu:right:\"open", "unterminated"),
            ("wait:-5", "not a time"),
            ("redisplay:now", "takes no arguments"),
            ("window:0", "start at 1"),
            ("mod:hyper", "not a modifier"),
            ("keys:{NOPE}", "not a special key"),
            ("menu:right:0", "count from 1"),
        ];
        for (text, expected) in cases {
            let err = parse(text).unwrap_err();
            assert!(err.contains(expected), "{text}: {err}");
        }
    }

    #[test]
    fn token_numbers_follow_the_text() {
        let steps = parse("keys:ab special:UP").unwrap();
        assert_eq!(steps.iter().map(|s| s.number).collect::<Vec<_>>(), vec![1, 1, 2]);
        assert_eq!(steps[2].token, "special:UP");
    }
}
