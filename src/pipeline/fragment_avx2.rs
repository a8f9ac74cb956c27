//! The fused span of [`super::fragment`] (no texture, fog, alpha test or
//! blending; no stencil, logic op, stipple or query) in AVX2: eight lanes
//! per instruction where the baseline x86-64 target (SSE2) needs two.
//!
//! Every value is computed with the same IEEE operations in the same order
//! as the baseline chunk (no fused multiply-add), so the bytes are the same
//! (`ffi::cpu`'s test runs both on random spans). The functions carry
//! `#[target_feature(enable = "avx2")]`: they can only be called where the
//! CPU is known to have it, which the FFI layer checks once ([`Avx2Entry`]);
//! loads and stores go through `bytemuck` casts, so no pointer is touched
//! here.

use core::arch::x86_64::*;

use bytemuck::cast;

use super::fragment::{
    DEPTH_LEQUAL, DEPTH_LESS, DEPTH_OFF, DEPTH_OTHER, DepthTest, FragmentSetup, LANES, Lerp, PERSPECTIVE, SECONDARY,
    SMOOTH, Span, SpanFn, Targets, for_each_chunk,
};
use crate::abi::gl::*;
use crate::abi::types::GLenum;

/// Hands out the AVX2 span of one state as a safe span function. Only the
/// FFI layer implements it, after checking that the CPU has AVX2.
pub trait Avx2Entry {
    fn entry<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool>() -> SpanFn;
}

/// The AVX2 span function for a shading (`SMOOTH` … flags) and a depth
/// mode, as [`super::fragment::select_span_fn`] names them.
pub fn pick<E: Avx2Entry>(shade: u8, depth: u8, write: bool) -> SpanFn {
    macro_rules! by_depth {
        ($shade:expr) => {
            match (depth, write) {
                (DEPTH_OFF, _) => E::entry::<{ $shade }, DEPTH_OFF, false>(),
                (DEPTH_LESS, true) => E::entry::<{ $shade }, DEPTH_LESS, true>(),
                (DEPTH_LESS, false) => E::entry::<{ $shade }, DEPTH_LESS, false>(),
                (DEPTH_LEQUAL, true) => E::entry::<{ $shade }, DEPTH_LEQUAL, true>(),
                (DEPTH_LEQUAL, false) => E::entry::<{ $shade }, DEPTH_LEQUAL, false>(),
                (_, true) => E::entry::<{ $shade }, DEPTH_OTHER, true>(),
                (_, false) => E::entry::<{ $shade }, DEPTH_OTHER, false>(),
            }
        };
    }
    match shade {
        0 => by_depth!(0),
        SMOOTH => by_depth!(SMOOTH),
        x if x == SMOOTH | SECONDARY => by_depth!(SMOOTH | SECONDARY),
        x if x == SMOOTH | PERSPECTIVE => by_depth!(SMOOTH | PERSPECTIVE),
        _ => by_depth!(SMOOTH | PERSPECTIVE | SECONDARY),
    }
}

/// A [`Lerp`] splat across eight lanes.
#[derive(Clone, Copy)]
struct Lerp8 {
    start: __m256,
    step: __m256,
}

impl Lerp8 {
    #[target_feature(enable = "avx2")]
    fn new(l: &Lerp) -> Lerp8 {
        Lerp8 {
            start: _mm256_set1_ps(l.start),
            step: _mm256_set1_ps(l.step),
        }
    }

    /// `start + step * lane`, as the baseline's `lerp8`.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn at(&self, lane: __m256) -> __m256 {
        _mm256_add_ps(self.start, _mm256_mul_ps(self.step, lane))
    }
}

/// What a span's chunks share, splat once per span.
struct SpanConsts {
    z: Lerp8,
    q: Lerp8,
    color: [Lerp8; 4],
    secondary: [Lerp8; 3],
    flat: __m256i,
    /// The depth range the fragment depths are clamped to.
    z_lo: __m256,
    z_hi: __m256,
    func: GLenum,
    mask: __m256i,
}

impl SpanConsts {
    #[target_feature(enable = "avx2")]
    fn new(s: &Span, test: &DepthTest, mask: u32) -> SpanConsts {
        SpanConsts {
            z: Lerp8::new(&s.z),
            q: Lerp8::new(&s.q),
            color: [
                Lerp8::new(&s.color[0]),
                Lerp8::new(&s.color[1]),
                Lerp8::new(&s.color[2]),
                Lerp8::new(&s.color[3]),
            ],
            secondary: [
                Lerp8::new(&s.secondary[0]),
                Lerp8::new(&s.secondary[1]),
                Lerp8::new(&s.secondary[2]),
            ],
            flat: _mm256_set1_epi32(s.flat as i32),
            z_lo: _mm256_set1_ps(test.range[0] as f32),
            z_hi: _mm256_set1_ps(test.range[1] as f32),
            func: test.func,
            mask: _mm256_set1_epi32(mask as i32),
        }
    }
}

/// `new` where `mask` is set, `old` elsewhere (bit by bit, as the colour
/// mask needs).
#[target_feature(enable = "avx2")]
#[inline]
fn select_bits(new: __m256i, old: __m256i, mask: __m256i) -> __m256i {
    _mm256_or_si256(_mm256_and_si256(new, mask), _mm256_andnot_si256(mask, old))
}

/// `b << (8 * channel)`.
#[target_feature(enable = "avx2")]
#[inline]
fn to_channel(b: __m256i, channel: usize) -> __m256i {
    match channel {
        0 => b,
        1 => _mm256_slli_epi32::<8>(b),
        2 => _mm256_slli_epi32::<16>(b),
        _ => _mm256_slli_epi32::<24>(b),
    }
}

/// The packed colours of a chunk (the baseline's `shade_chunk`).
#[target_feature(enable = "avx2")]
#[inline]
fn shade<const SHADE: u8>(k: &SpanConsts, lane: __m256) -> __m256i {
    if SHADE & SMOOTH == 0 {
        return k.flat;
    }
    // Without perspective the baseline multiplies by 1, which changes no
    // value that the clamp below does not send to 0 anyway (NaN).
    let inv_q = if SHADE & PERSPECTIVE != 0 {
        _mm256_div_ps(_mm256_set1_ps(1.0), k.q.at(lane))
    } else {
        _mm256_set1_ps(1.0)
    };
    let zero = _mm256_setzero_ps();
    let max = _mm256_set1_ps(255.0);
    let mut out = _mm256_setzero_si256();
    for c in 0..4 {
        let mut v = k.color[c].at(lane);
        if SHADE & SECONDARY != 0 && c < 3 {
            v = _mm256_add_ps(v, k.secondary[c].at(lane));
        }
        if SHADE & PERSPECTIVE != 0 {
            v = _mm256_mul_ps(v, inv_q);
        }
        // maxps returns its second operand for NaN: 0, as the baseline.
        let byte = _mm256_cvtps_epi32(_mm256_min_ps(_mm256_max_ps(v, zero), max));
        out = _mm256_or_si256(out, to_channel(byte, c));
    }
    out
}

/// The depth test of a chunk (the baseline's `depth_chunk`): the lanes
/// that pass among `valid`, `depth` updated when the test writes.
#[target_feature(enable = "avx2")]
#[inline]
fn depth_test<const DEPTH: u8, const ZWRITE: bool>(
    k: &SpanConsts,
    lane: __m256,
    valid: __m256i,
    depth: &mut [f32; LANES],
) -> __m256i {
    if DEPTH == DEPTH_OFF {
        return valid;
    }
    let z = _mm256_min_ps(_mm256_max_ps(k.z.at(lane), k.z_lo), k.z_hi);
    // The clamped depth is a number in [0, 2^24]: converting to an integer
    // and back rounds it to nearest, ties to even, as the baseline's
    // add-and-subtract of 2^23 does (both in the current rounding mode).
    let z = _mm256_cvtepi32_ps(_mm256_cvtps_epi32(z));
    let stored: __m256 = cast(*depth);
    let pass = match DEPTH {
        DEPTH_LESS => _mm256_cmp_ps::<_CMP_LT_OS>(z, stored),
        DEPTH_LEQUAL => _mm256_cmp_ps::<_CMP_LE_OS>(z, stored),
        // The predicates of SSE's cmpps that the baseline uses.
        _ => match k.func {
            GL_NEVER => _mm256_setzero_ps(),
            GL_LESS => _mm256_cmp_ps::<_CMP_LT_OS>(z, stored),
            GL_EQUAL => _mm256_cmp_ps::<_CMP_EQ_OQ>(z, stored),
            GL_LEQUAL => _mm256_cmp_ps::<_CMP_LE_OS>(z, stored),
            GL_GREATER => _mm256_cmp_ps::<_CMP_LT_OS>(stored, z),
            GL_NOTEQUAL => _mm256_cmp_ps::<_CMP_NEQ_UQ>(z, stored),
            GL_GEQUAL => _mm256_cmp_ps::<_CMP_LE_OS>(stored, z),
            _ => _mm256_castsi256_ps(_mm256_set1_epi32(-1)),
        },
    };
    let pass = _mm256_and_si256(_mm256_castps_si256(pass), valid);
    if ZWRITE {
        *depth = cast(_mm256_blendv_ps(stored, z, _mm256_castsi256_ps(pass)));
    }
    pass
}

/// One chunk of [`LANES`] pixels `base` pixels into the span (the
/// baseline's `chunk` without the post-shading operations).
#[target_feature(enable = "avx2")]
#[inline]
fn chunk<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool>(
    k: &SpanConsts,
    base: f32,
    valid: __m256i,
    color: &mut [u32; LANES],
    color2: Option<&mut [u32; LANES]>,
    depth: &mut [f32; LANES],
) {
    let offsets = _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0);
    let lane = _mm256_add_ps(_mm256_set1_ps(base), offsets);
    let pass = depth_test::<DEPTH, ZWRITE>(k, lane, valid, depth);
    if DEPTH != DEPTH_OFF && _mm256_testz_si256(pass, pass) != 0 {
        return;
    }
    if _mm256_testz_si256(k.mask, k.mask) != 0 {
        return;
    }
    let c = shade::<SHADE>(k, lane);
    let write = _mm256_and_si256(pass, k.mask);
    *color = cast(select_bits(c, cast(*color), write));
    if let Some(c2) = color2 {
        *c2 = cast(select_bits(c, cast(*c2), write));
    }
}

/// The span, as the baseline's `span` runs it with no post-shading
/// operations.
///
/// # Safety
///
/// The CPU must have AVX2 (the call is `unsafe` outside AVX2 code).
#[target_feature(enable = "avx2")]
pub fn span<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool>(t: &mut Targets<'_>, f: &FragmentSetup, s: &Span) {
    let test = f.depth.unwrap_or(DepthTest::NONE);
    let k = SpanConsts::new(s, &test, f.color_mask);
    for_each_chunk::<DEPTH>(t, s, |x, valid, c, c2, d| {
        chunk::<SHADE, DEPTH, ZWRITE>(&k, x, cast(valid), c, c2, d)
    });
}
