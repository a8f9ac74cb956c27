//! The one error type of the tool: what went wrong, in one line that also says
//! what to do, plus the exit status that tells scripts which kind it was.

use std::fmt;

/// Exit statuses of `softgl` (documented in docs/tool.md).
pub mod exit {
    /// The program ran but failed: crashed, exited non-zero, drew nothing, timed out.
    pub const PROGRAM_FAILED: i32 = 1;
    /// Bad command line.
    pub const USAGE: i32 = 2;
    /// The C sources did not compile or link.
    pub const COMPILE_FAILED: i32 = 3;
    /// Something softgl needs is missing: a compiler, its own libraries, Mesa.
    pub const SETUP: i32 = 4;
    /// `--strict`: the program used something softgl does not implement.
    pub const UNIMPLEMENTED: i32 = 6;
}

#[derive(Debug)]
pub struct Failure {
    /// One line: what happened and what to do about it.
    pub message: String,
    /// Printed before the message, e.g. the compiler's output.
    pub detail: Option<String>,
    pub status: i32,
}

impl Failure {
    pub fn new(status: i32, message: impl Into<String>) -> Failure {
        Failure {
            message: message.into(),
            detail: None,
            status,
        }
    }

    pub fn usage(message: impl Into<String>) -> Failure {
        Failure::new(exit::USAGE, message)
    }

    pub fn setup(message: impl Into<String>) -> Failure {
        Failure::new(exit::SETUP, message)
    }

    pub fn program(message: impl Into<String>) -> Failure {
        Failure::new(exit::PROGRAM_FAILED, message)
    }

    pub fn with_detail(mut self, detail: impl Into<String>) -> Failure {
        self.detail = Some(detail.into());
        self
    }

    /// Writes the detail (if any) and the one-line message to stderr.
    pub fn report(&self) {
        if let Some(detail) = &self.detail {
            eprint!("{detail}");
            if !detail.ends_with('\n') {
                eprintln!();
            }
        }
        eprintln!("softgl: error: {}", self.message);
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

pub type Result<T> = std::result::Result<T, Failure>;
