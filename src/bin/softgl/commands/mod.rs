//! One module per subcommand; each has `HELP` and `main(args) -> Result<i32>`.

pub mod cc;
pub mod demo;
pub mod diff;
pub mod grade;
pub mod help;
pub mod install;
pub mod report;
pub mod run;
