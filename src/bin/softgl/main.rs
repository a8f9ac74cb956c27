//! The `softgl` command-line tool.
fn main() {}
