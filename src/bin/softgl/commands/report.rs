//! `softgl report`: placeholder while it is written.
use crate::args::Args;
use crate::error::Result;
pub const HELP: &str = "";
pub fn main(_args: Args) -> Result<i32> {
    Ok(0)
}
