//! State of the stencil test (OpenGL 1.5 §4.1.5) with its per-face state
//! (`ATI_separate_stencil`, `EXT_stencil_two_side`), the logic op
//! (§4.1.10) and the polygon stipple (§3.5.2), and the commands that set it.

use super::error::{GlResult, check_enum};
use crate::abi::gl::*;
use crate::abi::glext::{GL_DECR_WRAP, GL_INCR_WRAP};
use crate::abi::types::GLenum;

/// The stencil buffer's bits, when the drawable has one.
pub const STENCIL_BITS: u32 = 8;
/// The largest stencil value, 2^s − 1.
pub const STENCIL_MAX: u32 = (1 << STENCIL_BITS) - 1;

pub use crate::abi::glext::GL_ACTIVE_STENCIL_FACE_EXT;
pub use crate::abi::glext::GL_STENCIL_BACK_FAIL_ATI as GL_STENCIL_BACK_FAIL;
/// The back face's state (`ATI_separate_stencil`'s names, GL 2.0's values).
pub use crate::abi::glext::GL_STENCIL_BACK_FUNC_ATI as GL_STENCIL_BACK_FUNC;
pub use crate::abi::glext::GL_STENCIL_BACK_PASS_DEPTH_FAIL_ATI as GL_STENCIL_BACK_PASS_DEPTH_FAIL;
pub use crate::abi::glext::GL_STENCIL_BACK_PASS_DEPTH_PASS_ATI as GL_STENCIL_BACK_PASS_DEPTH_PASS;
/// `EXT_stencil_two_side`'s enable and the query of its active face.
pub use crate::abi::glext::GL_STENCIL_TEST_TWO_SIDE_EXT;
pub const GL_STENCIL_BACK_REF: GLenum = 0x8CA3;
pub const GL_STENCIL_BACK_VALUE_MASK: GLenum = 0x8CA4;
pub const GL_STENCIL_BACK_WRITEMASK: GLenum = 0x8CA5;

/// The front face's state.
pub const FRONT: usize = 0;
/// The back face's state of `glStencilFuncSeparate` / `ATI_separate_stencil`
/// (used by back faces while the two-sided test is off).
pub const BACK: usize = 1;
/// The back face's state of `EXT_stencil_two_side` (used by back faces
/// while `GL_STENCIL_TEST_TWO_SIDE_EXT` is on), as Mesa keeps it.
pub const BACK_EXT: usize = 2;

/// `glStencilFunc`, `glStencilOp`, `glStencilMask` of one face.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilFace {
    pub func: GLenum,
    /// As given; the test and queries clamp it to 0 ..= 2^s − 1.
    pub reference: i32,
    pub value_mask: u32,
    /// Stencil fail, depth fail, depth pass.
    pub ops: [GLenum; 3],
    pub write_mask: u32,
}

impl Default for StencilFace {
    fn default() -> Self {
        StencilFace {
            func: GL_ALWAYS,
            reference: 0,
            // All ones of the 8-bit buffer, as Mesa has them.
            value_mask: STENCIL_MAX,
            ops: [GL_KEEP; 3],
            write_mask: STENCIL_MAX,
        }
    }
}

impl StencilFace {
    /// The reference value the test compares with.
    pub fn clamped_reference(&self) -> u32 {
        self.reference.clamp(0, STENCIL_MAX as i32) as u32
    }
}

/// The stencil test's enable and the state of its faces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct StencilState {
    pub enabled: bool,
    /// `GL_STENCIL_TEST_TWO_SIDE_EXT`.
    pub two_side: bool,
    /// `glActiveStencilFaceEXT`: [`FRONT`] or [`BACK_EXT`].
    pub active_face: usize,
    /// Indexed by [`FRONT`], [`BACK`], [`BACK_EXT`].
    pub faces: [StencilFace; 3],
}

/// The eight stencil operations (`GL_INCR_WRAP`/`GL_DECR_WRAP` are GL 1.4's,
/// with the same values as `EXT_stencil_wrap`'s names).
pub fn is_stencil_op(op: GLenum) -> bool {
    matches!(
        op,
        GL_KEEP | GL_ZERO | GL_REPLACE | GL_INCR | GL_DECR | GL_INVERT | GL_INCR_WRAP | GL_DECR_WRAP
    )
}

fn is_stencil_func(func: GLenum) -> bool {
    (GL_NEVER..=GL_ALWAYS).contains(&func)
}

/// The faces a `GL_FRONT` / `GL_BACK` / `GL_FRONT_AND_BACK` argument names.
fn separate_faces(face: GLenum) -> Result<&'static [usize], super::error::GlError> {
    match face {
        GL_FRONT => Ok(&[FRONT]),
        GL_BACK => Ok(&[BACK]),
        GL_FRONT_AND_BACK => Ok(&[FRONT, BACK]),
        _ => Err(super::error::GlError::InvalidEnum),
    }
}

impl StencilState {
    /// The faces the one-face commands set: the active face of
    /// `EXT_stencil_two_side` when that is the back, else front and back.
    fn set_faces(&self) -> &'static [usize] {
        if self.active_face == BACK_EXT {
            &[BACK_EXT]
        } else {
            &[FRONT, BACK]
        }
    }

    /// The face `glGet` reports for `GL_STENCIL_FUNC` and the others.
    pub fn active(&self) -> &StencilFace {
        &self.faces[self.active_face]
    }

    pub fn front(&self) -> &StencilFace {
        &self.faces[FRONT]
    }

    /// The state back-facing polygons are tested with.
    pub fn back(&self) -> &StencilFace {
        &self.faces[if self.two_side { BACK_EXT } else { BACK }]
    }

    pub fn set_func(&mut self, func: GLenum, reference: i32, mask: u32) -> GlResult {
        check_enum(is_stencil_func(func))?;
        for &f in self.set_faces() {
            let face = &mut self.faces[f];
            (face.func, face.reference, face.value_mask) = (func, reference, mask);
        }
        Ok(())
    }

    pub fn set_ops(&mut self, fail: GLenum, zfail: GLenum, zpass: GLenum) -> GlResult {
        check_enum([fail, zfail, zpass].into_iter().all(is_stencil_op))?;
        for &f in self.set_faces() {
            self.faces[f].ops = [fail, zfail, zpass];
        }
        Ok(())
    }

    pub fn set_write_mask(&mut self, mask: u32) {
        for &f in self.set_faces() {
            self.faces[f].write_mask = mask;
        }
    }

    /// `glStencilFuncSeparateATI`: one function per face, one reference
    /// and mask for both.
    pub fn set_func_separate_ati(&mut self, front: GLenum, back: GLenum, reference: i32, mask: u32) -> GlResult {
        check_enum(is_stencil_func(front) && is_stencil_func(back))?;
        for (f, func) in [(FRONT, front), (BACK, back)] {
            let face = &mut self.faces[f];
            (face.func, face.reference, face.value_mask) = (func, reference, mask);
        }
        Ok(())
    }

    /// `glStencilOpSeparateATI` (GL 2.0's `glStencilOpSeparate`).
    pub fn set_ops_separate(&mut self, face: GLenum, fail: GLenum, zfail: GLenum, zpass: GLenum) -> GlResult {
        let faces = separate_faces(face)?;
        check_enum([fail, zfail, zpass].into_iter().all(is_stencil_op))?;
        for &f in faces {
            self.faces[f].ops = [fail, zfail, zpass];
        }
        Ok(())
    }

    /// `glActiveStencilFaceEXT`.
    pub fn set_active_face(&mut self, face: GLenum) -> GlResult {
        self.active_face = match face {
            GL_FRONT => FRONT,
            GL_BACK => BACK_EXT,
            _ => return Err(super::error::GlError::InvalidEnum),
        };
        Ok(())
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
        assert!(
            s.set_ops_separate(GL_FRONT_AND_BACK, GL_KEEP, GL_LESS, GL_KEEP)
                .is_err()
        );
        assert!(s.set_ops_separate(GL_LEFT, GL_KEEP, GL_KEEP, GL_KEEP).is_err());
        assert!(s.set_func_separate_ati(GL_EQUAL, GL_ZERO, 0, 0).is_err());
        assert!(s.set_active_face(GL_FRONT_AND_BACK).is_err());
        assert_eq!(s, StencilState::default());
        s.set_func(GL_EQUAL, 300, 0x0f).unwrap();
        assert_eq!(s.front().clamped_reference(), 255);
        s.set_ops(GL_DECR_WRAP, GL_INVERT, GL_REPLACE).unwrap();
        assert_eq!(s.back().ops, [GL_DECR_WRAP, GL_INVERT, GL_REPLACE]);
    }

    #[test]
    fn the_active_face_and_the_two_side_enable_pick_the_faces() {
        let mut s = StencilState::default();
        s.set_func_separate_ati(GL_LESS, GL_GREATER, 3, 7).unwrap();
        s.set_ops_separate(GL_BACK, GL_ZERO, GL_INCR, GL_DECR).unwrap();
        assert_eq!((s.front().func, s.back().func), (GL_LESS, GL_GREATER));
        assert_eq!(s.front().ops, [GL_KEEP; 3]);
        // The EXT back face is set only while it is the active face, and
        // used only under the two-sided test.
        s.set_active_face(GL_BACK).unwrap();
        s.set_func(GL_NEVER, 1, 1).unwrap();
        s.set_write_mask(0x0f);
        assert_eq!(s.active().func, GL_NEVER);
        assert_eq!((s.front().func, s.back().func), (GL_LESS, GL_GREATER));
        s.two_side = true;
        assert_eq!((s.back().func, s.back().write_mask), (GL_NEVER, 0x0f));
        assert_eq!(s.front().write_mask, STENCIL_MAX);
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
