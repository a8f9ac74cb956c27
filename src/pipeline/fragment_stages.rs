//! The per-fragment operations in the order of OpenGL 1.5 §4.1, in one
//! place: polygon stipple (§3.5.2, a rasterization rule, applied here by
//! window position), fog (§3.10) and the alpha test (§4.1.4), the stencil
//! test (§4.1.5), the depth test (§4.1.6), the occlusion query's count, then
//! blending (§4.1.8) or the logic op (§4.1.10), and the write under the
//! colour mask. (The scissor test is part of rasterization: spans never
//! leave the scissor box.)
//!
//! [`run`] takes up to eight fragments at once. The span functions of
//! [`super::fragment`] call it for states with a stencil test, a logic op,
//! a polygon stipple or an occlusion query; their own fused chunk does the
//! same operations for the common states without those (no stencil plane
//! read, nothing counted). The per-pixel path ([`super::per_pixel`]) calls
//! it for every pixel through [`run_one`].

use wide::{f32x8, u32x8};

use super::fragment::{DEPTH_OFF, DEPTH_OTHER, DepthTest, FragmentSetup, LANES, Span, Targets, depth_chunk};
use crate::abi::gl::*;
use crate::abi::glext::{GL_DECR_WRAP, GL_INCR_WRAP};
use crate::abi::types::GLenum;

/// The stencil test and its operations as the state configures them
/// (`None` in [`FragmentSetup`] when the test is off or there is no
/// stencil buffer).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilSetup {
    pub func: GLenum,
    /// Clamped to 0..=255.
    pub reference: u8,
    pub value_mask: u8,
    pub write_mask: u8,
    /// Stencil fail, depth fail, depth pass.
    pub ops: [GLenum; 3],
}

/// The pixels under a chunk of fragments, as the stages read and write them.
pub struct Pixels {
    pub color: [u32; LANES],
    /// The second colour buffer of `GL_FRONT_AND_BACK`.
    pub color2: Option<[u32; LANES]>,
    pub depth: [f32; LANES],
    pub stencil: [u8; LANES],
}

/// The lanes the polygon stipple lets through: bit `x mod 32` of row
/// `y mod 32` for the fragments at window `x0 + lane`, row `y`.
#[inline]
fn stipple_mask(rows: &[u32; 32], x0: usize, y: usize) -> u32x8 {
    let row = rows[y % 32];
    u32x8::from(std::array::from_fn::<u32, LANES, _>(|k| {
        if row >> ((x0 + k) % 32) & 1 == 1 { !0 } else { 0 }
    }))
}

fn stencil_passes(st: &StencilSetup, stored: u8) -> bool {
    let (r, s) = (st.reference & st.value_mask, stored & st.value_mask);
    match st.func {
        GL_NEVER => false,
        GL_LESS => r < s,
        GL_EQUAL => r == s,
        GL_LEQUAL => r <= s,
        GL_GREATER => r > s,
        GL_NOTEQUAL => r != s,
        GL_GEQUAL => r >= s,
        _ => true,
    }
}

/// One stencil operation on a stored value, before the write mask.
fn stencil_op(op: GLenum, reference: u8, v: u8) -> u8 {
    match op {
        GL_ZERO => 0,
        GL_REPLACE => reference,
        GL_INCR => v.saturating_add(1),
        GL_DECR => v.saturating_sub(1),
        GL_INVERT => !v,
        GL_INCR_WRAP => v.wrapping_add(1),
        GL_DECR_WRAP => v.wrapping_sub(1),
        _ => v,
    }
}

/// The sixteen logic ops on packed colours: `s` the fragment, `d` the
/// buffer (§4.1.10, Table 4.5).
#[inline]
pub fn logic_op(op: GLenum, s: u32x8, d: u32x8) -> u32x8 {
    match op {
        GL_CLEAR => u32x8::ZERO,
        GL_AND => s & d,
        GL_AND_REVERSE => s & !d,
        GL_NOOP => d,
        GL_AND_INVERTED => !s & d,
        GL_XOR => s ^ d,
        GL_OR => s | d,
        GL_NOR => !(s | d),
        GL_EQUIV => !(s ^ d),
        GL_INVERT => !d,
        GL_OR_REVERSE => s | !d,
        GL_COPY_INVERTED => !s,
        GL_OR_INVERTED => !s | d,
        GL_NAND => !(s & d),
        GL_SET => u32x8::splat(!0),
        _ => s,
    }
}

/// The per-fragment operations on the fragments of `valid` (up to eight, at
/// window `x0 + lane`, row `s.y`), whose depth and fog coordinate `s`
/// gives at offsets `lane`; `shade` gives their colours (called once, and
/// only if some fragment needs it).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn run<const DEPTH: u8, const ZWRITE: bool>(
    f: &FragmentSetup,
    s: &Span,
    lane: f32x8,
    x0: usize,
    valid: u32x8,
    shade: impl FnOnce() -> u32x8,
    px: &mut Pixels,
) {
    let mut valid = valid;
    if let Some(rows) = &f.stipple {
        valid &= stipple_mask(rows, x0, s.y);
    }
    let ops = f.ops.as_ref();
    // Fog and the alpha test, before the stencil and depth tests (so a
    // fragment the alpha test discards changes neither).
    let mut shade = Some(shade);
    let mut shaded = || shade.take().map_or(u32x8::ZERO, |f| f());
    let mut color = None;
    if let Some(o) = ops
        && let Some(front) = o.front
    {
        let (c, v) = front(&o.params, s, lane, shaded(), valid);
        color = Some(c);
        valid = v;
    }
    let test = f.depth.unwrap_or(DepthTest::NONE);
    let pass = match &f.stencil {
        None => depth_chunk::<DEPTH, ZWRITE>(s, lane, test, valid, &mut px.depth),
        Some(st) => {
            let valid_lanes = valid.to_array();
            let stencil_pass: [u32; LANES] = std::array::from_fn(|k| {
                if valid_lanes[k] != 0 && stencil_passes(st, px.stencil[k]) {
                    !0
                } else {
                    0
                }
            });
            let pass = depth_chunk::<DEPTH, ZWRITE>(s, lane, test, u32x8::from(stencil_pass), &mut px.depth);
            let depth_pass = pass.to_array();
            for k in 0..LANES {
                if valid_lanes[k] == 0 {
                    continue;
                }
                let op = if stencil_pass[k] == 0 {
                    st.ops[0]
                } else if depth_pass[k] == 0 {
                    st.ops[1]
                } else {
                    st.ops[2]
                };
                let old = px.stencil[k];
                let new = stencil_op(op, st.reference, old);
                px.stencil[k] = (old & !st.write_mask) | (new & st.write_mask);
            }
            pass
        }
    };
    if let Some(counter) = &f.samples {
        let n = pass.to_array().iter().filter(|&&m| m != 0).count();
        counter.add(n as u64);
    }
    if f.color_mask == 0 || !pass.any() {
        return;
    }
    let c = color.unwrap_or_else(shaded);
    let write = pass & u32x8::splat(f.color_mask);
    let out = |dst: &mut [u32; LANES]| {
        let old = u32x8::from(*dst);
        let new = match (f.logic_op, ops.and_then(|o| o.blend.map(|b| (o, b)))) {
            (Some(op), _) => logic_op(op, c, old),
            (None, Some((o, blend))) => blend(&o.params, c, old),
            (None, None) => c,
        };
        *dst = ((new & write) | (old & !write)).to_array();
    };
    out(&mut px.color);
    if let Some(c2) = px.color2.as_mut() {
        out(c2);
    }
}

/// [`run`] on the `n` (≤ 8) fragments of `s` starting `offset` pixels into
/// it, at buffer index `at` of `t`: loads their pixels, runs the stages,
/// stores the pixels back.
#[inline(always)]
pub fn run_chunk<const DEPTH: u8, const ZWRITE: bool>(
    t: &mut Targets<'_>,
    f: &FragmentSetup,
    s: &Span,
    offset: usize,
    n: usize,
    shade: impl FnOnce(f32x8) -> u32x8,
) {
    let at = (s.y - t.y0) * t.width + s.x0 + offset;
    let mut px = Pixels {
        color: [0; LANES],
        color2: t.color2.as_ref().map(|_| [0; LANES]),
        depth: [0.0; LANES],
        stencil: [0; LANES],
    };
    let mut valid = [0u32; LANES];
    valid[..n].fill(!0);
    px.color[..n].copy_from_slice(&t.color[at..at + n]);
    if let (Some(c2), Some(src)) = (px.color2.as_mut(), t.color2.as_deref()) {
        c2[..n].copy_from_slice(&src[at..at + n]);
    }
    if DEPTH != DEPTH_OFF {
        px.depth[..n].copy_from_slice(&t.depth[at..at + n]);
    }
    if f.stencil.is_some() {
        px.stencil[..n].copy_from_slice(&t.stencil[at..at + n]);
    }
    let lane = f32x8::splat(offset as f32) + f32x8::new([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]);
    run::<DEPTH, ZWRITE>(f, s, lane, s.x0 + offset, u32x8::from(valid), || shade(lane), &mut px);
    t.color[at..at + n].copy_from_slice(&px.color[..n]);
    if let (Some(c2), Some(dst)) = (px.color2.as_ref(), t.color2.as_deref_mut()) {
        dst[at..at + n].copy_from_slice(&c2[..n]);
    }
    if DEPTH != DEPTH_OFF && ZWRITE {
        t.depth[at..at + n].copy_from_slice(&px.depth[..n]);
    }
    if f.stencil.is_some() {
        t.stencil[at..at + n].copy_from_slice(&px.stencil[..n]);
    }
}

/// One fragment of the per-pixel path: `s` holds its depth (already
/// rounded) and fog coordinate as span starts, at window (`s.x0`, `s.y`).
pub fn run_one(t: &mut Targets<'_>, f: &FragmentSetup, s: &Span, shade: impl FnOnce() -> u32) {
    let shade = |_| u32x8::splat(shade());
    match f.depth {
        None => run_chunk::<DEPTH_OFF, false>(t, f, s, 0, 1, shade),
        Some(d) if d.write => run_chunk::<DEPTH_OTHER, true>(t, f, s, 0, 1, shade),
        Some(_) => run_chunk::<DEPTH_OTHER, false>(t, f, s, 0, 1, shade),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stencil_ops_saturate_or_wrap() {
        assert_eq!(stencil_op(GL_INCR, 0, 255), 255);
        assert_eq!(stencil_op(GL_INCR_WRAP, 0, 255), 0);
        assert_eq!(stencil_op(GL_DECR, 0, 0), 0);
        assert_eq!(stencil_op(GL_DECR_WRAP, 0, 0), 255);
        assert_eq!(stencil_op(GL_INVERT, 0, 0x0f), 0xf0);
        assert_eq!(stencil_op(GL_REPLACE, 7, 3), 7);
        assert_eq!(stencil_op(GL_KEEP, 7, 3), 3);
        assert_eq!(stencil_op(GL_ZERO, 7, 3), 0);
    }

    #[test]
    fn stencil_test_compares_masked_reference_with_masked_value() {
        let st = StencilSetup {
            func: GL_LESS,
            reference: 0x12,
            value_mask: 0x0f,
            write_mask: 0xff,
            ops: [GL_KEEP; 3],
        };
        // 0x2 < 0x3 (the high nibbles are masked off).
        assert!(stencil_passes(&st, 0x03));
        assert!(!stencil_passes(&st, 0xf2));
    }

    #[test]
    fn logic_ops_follow_the_table() {
        let (s, d) = (u32x8::splat(0b1100), u32x8::splat(0b1010));
        let at = |op| logic_op(op, s, d).to_array()[0] & 0xf;
        let want = [
            (GL_CLEAR, 0b0000),
            (GL_AND, 0b1000),
            (GL_AND_REVERSE, 0b0100),
            (GL_COPY, 0b1100),
            (GL_AND_INVERTED, 0b0010),
            (GL_NOOP, 0b1010),
            (GL_XOR, 0b0110),
            (GL_OR, 0b1110),
            (GL_NOR, 0b0001),
            (GL_EQUIV, 0b1001),
            (GL_INVERT, 0b0101),
            (GL_OR_REVERSE, 0b1101),
            (GL_COPY_INVERTED, 0b0011),
            (GL_OR_INVERTED, 0b1011),
            (GL_NAND, 0b0111),
            (GL_SET, 0b1111),
        ];
        for (op, v) in want {
            assert_eq!(at(op), v, "{op:#x}");
        }
    }

    #[test]
    fn stipple_mask_is_window_aligned() {
        let mut rows = [0u32; 32];
        rows[1] = 1 << 3 | 1 << 4;
        let m = stipple_mask(&rows, 32 + 1, 33).to_array();
        assert_eq!(m, [0, 0, !0, !0, 0, 0, 0, 0]);
    }
}
