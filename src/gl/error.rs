//! GL errors: the spec's codes, and the sticky "first error" flag.

use crate::abi::gl::*;
use crate::abi::types::GLenum;

/// An error a command raises; the command then has no other effect.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GlError {
    InvalidEnum,
    InvalidValue,
    InvalidOperation,
    StackOverflow,
    StackUnderflow,
    OutOfMemory,
}

impl GlError {
    pub fn code(self) -> GLenum {
        match self {
            GlError::InvalidEnum => GL_INVALID_ENUM,
            GlError::InvalidValue => GL_INVALID_VALUE,
            GlError::InvalidOperation => GL_INVALID_OPERATION,
            GlError::StackOverflow => GL_STACK_OVERFLOW,
            GlError::StackUnderflow => GL_STACK_UNDERFLOW,
            GlError::OutOfMemory => GL_OUT_OF_MEMORY,
        }
    }
}

/// The result of a GL command.
pub type GlResult<T = ()> = Result<T, GlError>;

/// Returns `Err(InvalidEnum)` unless `ok`.
#[inline]
pub fn check_enum(ok: bool) -> GlResult {
    if ok { Ok(()) } else { Err(GlError::InvalidEnum) }
}

/// Returns `Err(InvalidValue)` unless `ok`.
#[inline]
pub fn check_value(ok: bool) -> GlResult {
    if ok { Ok(()) } else { Err(GlError::InvalidValue) }
}
