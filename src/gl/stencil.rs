//! State of the stencil test (OpenGL 1.5 §4.1.5), the logic op (§4.1.10)
//! and the polygon stipple (§3.5.2), and the commands that set it.

use super::error::{GlResult, check_enum};
use crate::abi::gl::*;
use crate::abi::glext::{GL_DECR_WRAP, GL_INCR_WRAP};
use crate::abi::types::GLenum;

/// The stencil buffer's bits, when the drawable has one.
pub const STENCIL_BITS: u32 = 8;
/// The largest stencil value, 2^s − 1.
pub const STENCIL_MAX: u32 = (1 << STENCIL_BITS) - 1;

/// `glStencilFunc`, `glStencilOp`, `glStencilMask`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilState {
    pub enabled: bool,
    pub func: GLenum,
    /// As given; the test and queries clamp it to 0 ..= 2^s − 1.
    pub reference: i32,
    pub value_mask: u32,
    /// Stencil fail, depth fail, depth pass.
    pub ops: [GLenum; 3],
    pub write_mask: u32,
}

impl Default for StencilState {
    fn default() -> Self {
        StencilState {
            enabled: false,
            func: GL_ALWAYS,
            reference: 0,
            // All ones of the 8-bit buffer, as Mesa has them.
            value_mask: STENCIL_MAX,
            ops: [GL_KEEP; 3],
            write_mask: STENCIL_MAX,
        }
    }
}

/// The eight stencil operations (`GL_INCR_WRAP`/`GL_DECR_WRAP` are GL 1.4's,
/// with the same values as `EXT_stencil_wrap`'s names).
pub fn is_stencil_op(op: GLenum) -> bool {
    matches!(
        op,
        GL_KEEP | GL_ZERO | GL_REPLACE | GL_INCR | GL_DECR | GL_INVERT | GL_INCR_WRAP | GL_DECR_WRAP
    )
}

impl StencilState {
    pub fn set_func(&mut self, func: GLenum, reference: i32, mask: u32) -> GlResult {
        check_enum((GL_NEVER..=GL_ALWAYS).contains(&func))?;
        (self.func, self.reference, self.value_mask) = (func, reference, mask);
        Ok(())
    }

    pub fn set_ops(&mut self, fail: GLenum, zfail: GLenum, zpass: GLenum) -> GlResult {
        check_enum([fail, zfail, zpass].into_iter().all(is_stencil_op))?;
        self.ops = [fail, zfail, zpass];
        Ok(())
    }

    /// The reference value the test compares with.
    pub fn clamped_reference(&self) -> u32 {
        self.reference.clamp(0, STENCIL_MAX as i32) as u32
    }
}

/// `glLogicOp` and `GL_COLOR_LOGIC_OP`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LogicOpState {
    pub enabled: bool,
    pub mode: GLenum,
}

impl Default for LogicOpState {
    fn default() -> Self {
        LogicOpState {
            enabled: false,
            mode: GL_COPY,
        }
    }
}

impl LogicOpState {
    pub fn set(&mut self, mode: GLenum) -> GlResult {
        check_enum((GL_CLEAR..=GL_SET).contains(&mode))?;
        self.mode = mode;
        Ok(())
    }
}

/// `glPolygonStipple` and `GL_POLYGON_STIPPLE`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PolygonStipple {
    pub enabled: bool,
    /// Row `y mod 32` of the pattern; bit `x mod 32` is that column (bit 0
    /// the leftmost). All ones by default.
    pub rows: [u32; 32],
}

impl Default for PolygonStipple {
    fn default() -> Self {
        PolygonStipple {
            enabled: false,
            rows: [!0; 32],
        }
    }
}

impl PolygonStipple {
    /// Sets the pattern from its bits: `bit(i, j)` is column `i` of row `j`
    /// (row 0 at the bottom), as the unpacked bitmap has them.
    pub fn set_bits(&mut self, bit: impl Fn(usize, usize) -> bool) {
        for (j, row) in self.rows.iter_mut().enumerate() {
            *row = (0..32).filter(|&i| bit(i, j)).fold(0, |r, i| r | 1 << i);
        }
    }

    /// Column `i`, row `j` of the pattern.
    pub fn bit(&self, i: usize, j: usize) -> bool {
        self.rows[j % 32] >> (i % 32) & 1 == 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stencil_commands_check_their_enums_and_keep_the_old_state() {
        let mut s = StencilState::default();
        assert!(s.set_func(GL_ZERO, 1, 1).is_err());
        assert!(s.set_ops(GL_KEEP, GL_INCR_WRAP, GL_LESS).is_err());
        assert_eq!(s, StencilState::default());
        s.set_func(GL_EQUAL, 300, 0x0f).unwrap();
        assert_eq!(s.clamped_reference(), 255);
        s.set_ops(GL_DECR_WRAP, GL_INVERT, GL_REPLACE).unwrap();
        assert_eq!(s.ops, [GL_DECR_WRAP, GL_INVERT, GL_REPLACE]);
    }

    #[test]
    fn stipple_bits_round_trip() {
        let mut p = PolygonStipple::default();
        p.set_bits(|i, j| (i + j) % 3 == 0);
        assert_eq!(p.rows[0] & 0b1001, 0b1001);
        assert!(p.bit(3, 0) && !p.bit(1, 0) && p.bit(2, 1));
        assert!(LogicOpState::default().set(GL_SET + 1).is_err());
    }
}
