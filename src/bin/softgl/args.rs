//! A small command-line reader: `--name VALUE`, `--name=VALUE`, flags,
//! positionals and `--` (everything after it goes to the program).

use std::ffi::OsString;

use crate::error::{Failure, Result};

pub struct Args {
    items: Vec<OsString>,
    pos: usize,
    /// The value of the last `--name=VALUE` word, handed out by `value`.
    pending: Option<String>,
}

/// One word of the command line, classified.
#[derive(Debug, PartialEq, Eq)]
pub enum Arg {
    /// `-o`, `--frames` (without any `=VALUE`).
    Option(String),
    Positional(OsString),
    /// `--`: the rest are the program's own arguments.
    Rest,
}

impl Args {
    pub fn new(items: Vec<OsString>) -> Args {
        Args {
            items,
            pos: 0,
            pending: None,
        }
    }

    pub fn next_arg(&mut self) -> Result<Option<Arg>> {
        if let Some(v) = self.pending.take() {
            return Err(Failure::usage(format!("unexpected value `{v}`")));
        }
        let Some(word) = self.items.get(self.pos).cloned() else {
            return Ok(None);
        };
        self.pos += 1;
        let Some(text) = word.to_str() else {
            return Ok(Some(Arg::Positional(word)));
        };
        if text == "--" {
            return Ok(Some(Arg::Rest));
        }
        if text.starts_with("--") {
            if let Some((name, value)) = text.split_once('=') {
                self.pending = Some(value.to_string());
                return Ok(Some(Arg::Option(name.to_string())));
            }
            return Ok(Some(Arg::Option(text.to_string())));
        }
        if text.starts_with('-') && text.len() > 1 {
            return Ok(Some(Arg::Option(text.to_string())));
        }
        Ok(Some(Arg::Positional(word)))
    }

    /// The value of the option just read.
    pub fn value(&mut self, option: &str) -> Result<String> {
        if let Some(v) = self.pending.take() {
            return Ok(v);
        }
        match self.items.get(self.pos) {
            Some(word) => {
                self.pos += 1;
                word.to_str()
                    .map(str::to_string)
                    .ok_or_else(|| Failure::usage(format!("the value of {option} is not valid UTF-8")))
            }
            None => Err(Failure::usage(format!("{option} needs a value"))),
        }
    }

    /// Fails when a flag without value was given one (`--alpha=1`).
    pub fn no_value(&mut self, option: &str) -> Result<()> {
        match self.pending.take() {
            Some(v) => Err(Failure::usage(format!("{option} takes no value (got `{v}`)"))),
            None => Ok(()),
        }
    }

    /// Everything not read yet (after `--`).
    pub fn rest(&mut self) -> Vec<OsString> {
        let rest = self.items[self.pos..].to_vec();
        self.pos = self.items.len();
        rest
    }
}

/// Splits a line into words the way a shell would for simple cases:
/// whitespace separates, '…' and "…" group, backslash escapes in "…".
pub fn split_words(line: &str) -> Result<Vec<String>> {
    let mut words = Vec::new();
    let mut word = String::new();
    let mut in_word = false;
    let mut chars = line.chars();
    while let Some(c) = chars.next() {
        match c {
            c if c.is_whitespace() => {
                if in_word {
                    words.push(std::mem::take(&mut word));
                    in_word = false;
                }
            }
            '\'' => {
                in_word = true;
                loop {
                    match chars.next() {
                        Some('\'') => break,
                        Some(c) => word.push(c),
                        None => return Err(Failure::usage(format!("unclosed ' in: {line}"))),
                    }
                }
            }
            '"' => {
                in_word = true;
                loop {
                    match chars.next() {
                        Some('"') => break,
                        Some('\\') => match chars.next() {
                            Some(c) => word.push(c),
                            None => return Err(Failure::usage(format!("unclosed \" in: {line}"))),
                        },
                        Some(c) => word.push(c),
                        None => return Err(Failure::usage(format!("unclosed \" in: {line}"))),
                    }
                }
            }
            c => {
                in_word = true;
                word.push(c);
            }
        }
    }
    if in_word {
        words.push(word);
    }
    Ok(words)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(words: &[&str]) -> Args {
        Args::new(words.iter().map(OsString::from).collect())
    }

    #[test]
    fn options_values_and_rest() {
        let mut a = args(&["-o", "x.png", "--size=10x20", "p.c", "--", "-v", "1"]);
        assert_eq!(a.next_arg().unwrap(), Some(Arg::Option("-o".into())));
        assert_eq!(a.value("-o").unwrap(), "x.png");
        assert_eq!(a.next_arg().unwrap(), Some(Arg::Option("--size".into())));
        assert_eq!(a.value("--size").unwrap(), "10x20");
        assert_eq!(a.next_arg().unwrap(), Some(Arg::Positional("p.c".into())));
        assert_eq!(a.next_arg().unwrap(), Some(Arg::Rest));
        assert_eq!(a.rest(), vec![OsString::from("-v"), OsString::from("1")]);
        assert_eq!(a.next_arg().unwrap(), None);
    }

    #[test]
    fn missing_and_unwanted_values() {
        let mut a = args(&["--frames"]);
        a.next_arg().unwrap();
        assert!(a.value("--frames").is_err());
        let mut a = args(&["--alpha=1"]);
        a.next_arg().unwrap();
        assert!(a.no_value("--alpha").is_err());
    }

    #[test]
    fn words_like_a_shell() {
        assert_eq!(
            split_words(r#"--size 500x500 --events "key:x key:\"y" 'a b'"#).unwrap(),
            vec!["--size", "500x500", "--events", "key:x key:\"y", "a b"]
        );
        assert_eq!(split_words("  ").unwrap(), Vec::<String>::new());
        assert_eq!(split_words("''").unwrap(), vec![""]);
        assert!(split_words("\"open").is_err());
    }
}
