//! The eight-lane fixed-point trilinear filter ([`super::fixed_trilinear8`])
//! in AVX2: the wrap in 8 × 32-bit lanes, four lanes' RGBA in 16-bit
//! channels per vector where SSE2 holds two, the columns of the texel
//! pairs taken apart by one cross-lane permute.
//!
//! It computes the same integers with the same operations as the baseline
//! (same rounding, same wrapping arithmetic), so the texels are the same
//! (`ffi::cpu`'s test runs both on random coordinates). When the lanes of
//! a chunk read more than one level it hands over to the baseline. Only the
//! FFI layer calls [`fixed_trilinear`], after checking the CPU.

use core::arch::x86_64::*;

use bytemuck::cast;
use wide::f32x8;

use super::{Level, Trilinear, WideWrap};

/// Whether every lane of `v` holds its first lane's value, and that value.
#[target_feature(enable = "avx2")]
#[inline]
fn uniform(v: __m256i) -> Option<i32> {
    let first = _mm256_cvtsi256_si32(v);
    let same = _mm256_cmpeq_epi32(v, _mm256_set1_epi32(first));
    (_mm256_movemask_epi8(same) == -1).then_some(first)
}

/// The baseline's `floor8`, operation for operation.
#[target_feature(enable = "avx2")]
#[inline]
fn floor(x: __m256) -> __m256 {
    let abs = _mm256_and_ps(x, _mm256_castsi256_ps(_mm256_set1_epi32(i32::MAX)));
    let small = _mm256_cmp_ps::<_CMP_LT_OS>(abs, _mm256_set1_ps(8_388_608.0));
    let t = _mm256_cvtepi32_ps(_mm256_cvttps_epi32(x));
    let t = _mm256_sub_ps(t, _mm256_and_ps(_mm256_cmp_ps::<_CMP_LT_OS>(x, t), _mm256_set1_ps(1.0)));
    _mm256_blendv_ps(x, t, small)
}

/// `v` between 0 and `last` (signed).
#[target_feature(enable = "avx2")]
#[inline]
fn inside(v: __m256i, last: __m256i) -> __m256i {
    _mm256_min_epi32(_mm256_max_epi32(v, _mm256_setzero_si256()), last)
}

/// The baseline's `wrap_fixed8`: the two texel indices and the 8-bit
/// weight of the second.
#[target_feature(enable = "avx2")]
#[inline]
fn wrap_fixed(mode: WideWrap, s: __m256, size: __m256i) -> (__m256i, __m256i, __m256i) {
    let n256 = _mm256_cvtepi32_ps(_mm256_slli_epi32::<8>(size));
    let u = match mode {
        WideWrap::Repeat | WideWrap::RepeatPow2 => _mm256_sub_ps(s, floor(s)),
        WideWrap::ClampToEdge => {
            let zero = _mm256_setzero_ps();
            let one = _mm256_set1_ps(1.0);
            let lo = _mm256_blendv_ps(s, zero, _mm256_cmp_ps::<_CMP_LT_OS>(s, zero));
            _mm256_blendv_ps(lo, one, _mm256_cmp_ps::<_CMP_LT_OS>(one, lo))
        }
    };
    let x = _mm256_sub_epi32(_mm256_cvtps_epi32(_mm256_mul_ps(u, n256)), _mm256_set1_epi32(128));
    let i = _mm256_srai_epi32::<8>(x);
    let weight = _mm256_and_si256(x, _mm256_set1_epi32(0xff));
    let one = _mm256_set1_epi32(1);
    let last = _mm256_sub_epi32(size, one);
    let next = _mm256_add_epi32(i, one);
    let (i0, i1) = match mode {
        WideWrap::Repeat => {
            let i0 = _mm256_blendv_epi8(
                i,
                _mm256_add_epi32(i, size),
                _mm256_cmpgt_epi32(_mm256_setzero_si256(), i),
            );
            let i1 = _mm256_blendv_epi8(_mm256_sub_epi32(next, size), next, _mm256_cmpgt_epi32(size, next));
            (inside(i0, last), inside(i1, last))
        }
        WideWrap::RepeatPow2 => (_mm256_and_si256(i, last), _mm256_and_si256(next, last)),
        WideWrap::ClampToEdge => (inside(i, last), inside(next, last)),
    };
    (i0, i1, weight)
}

/// Texels `at` and `at + 1` as one 8-byte read.
#[inline]
fn texel_pair(texels: &[[u8; 4]], at: i32) -> i64 {
    let at = at as u32 as usize;
    let p = &texels[at..at + 2];
    i64::from_le_bytes(cast([p[0], p[1]]))
}

/// Eight lanes' texels at `at` and `at + 1`: the first ones, the second.
#[target_feature(enable = "avx2")]
#[inline]
fn pair_columns(texels: &[[u8; 4]], at: __m256i) -> (__m256i, __m256i) {
    let at: [i32; 8] = cast(at);
    let p = at.map(|a| texel_pair(texels, a));
    let lo = _mm256_setr_epi64x(p[0], p[1], p[2], p[3]);
    let hi = _mm256_setr_epi64x(p[4], p[5], p[6], p[7]);
    // Each half: the four first texels, then the four second ones.
    let apart = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
    let lo = _mm256_permutevar8x32_epi32(lo, apart);
    let hi = _mm256_permutevar8x32_epi32(hi, apart);
    (
        _mm256_permute2x128_si256::<0x20>(lo, hi),
        _mm256_permute2x128_si256::<0x31>(lo, hi),
    )
}

/// Eight lanes' texels at `at`.
#[target_feature(enable = "avx2")]
#[inline]
fn texels_at(texels: &[[u8; 4]], at: __m256i) -> __m256i {
    let at: [i32; 8] = cast(at);
    cast(at.map(|a| i32::from_le_bytes(texels[a as u32 as usize])))
}

/// An 8-bit value per 32-bit lane as the weight of each of the lane's four
/// channels, in the layout of [`widen`].
#[target_feature(enable = "avx2")]
#[inline]
fn weights(w: __m256i) -> [__m256i; 2] {
    let w = _mm256_or_si256(w, _mm256_slli_epi32::<16>(w));
    [_mm256_unpacklo_epi32(w, w), _mm256_unpackhi_epi32(w, w)]
}

/// Packed RGBA texels widened to 16 bits: lanes (0, 1, 4, 5), then
/// (2, 3, 6, 7) (AVX2's unpacks work within each 128-bit half).
#[target_feature(enable = "avx2")]
#[inline]
fn widen(v: __m256i) -> [__m256i; 2] {
    let zero = _mm256_setzero_si256();
    [_mm256_unpacklo_epi8(v, zero), _mm256_unpackhi_epi8(v, zero)]
}

/// The baseline's `lerp_u8`: `(a·(256 − w) + b·w + 128) >> 8` in 16 bits.
#[target_feature(enable = "avx2")]
#[inline]
fn lerp(a: __m256i, b: __m256i, w: __m256i) -> __m256i {
    let aw = _mm256_mullo_epi16(a, _mm256_sub_epi16(_mm256_set1_epi16(256), w));
    let bw = _mm256_mullo_epi16(b, w);
    _mm256_srli_epi16::<8>(_mm256_add_epi16(_mm256_add_epi16(aw, bw), _mm256_set1_epi16(128)))
}

/// Bilinear filtering of eight lanes in one level, in [`widen`]'s layout.
#[target_feature(enable = "avx2")]
#[inline]
fn level_bilinear(level: &Level, wrap: [WideWrap; 2], s: __m256, t: __m256) -> [__m256i; 2] {
    let width = _mm256_set1_epi32(level.size[0] as i32);
    let height = _mm256_set1_epi32(level.size[1] as i32);
    let (i0, i1, a) = wrap_fixed(wrap[0], s, width);
    let (j0, j1, b) = wrap_fixed(wrap[1], t, height);
    // The rows are inside the level: the products are the baseline's
    // 16 × 16-bit ones.
    let row0 = _mm256_mullo_epi32(j0, width);
    let row1 = _mm256_mullo_epi32(j1, width);
    let texels = &level.texels[..];
    let adjacent = _mm256_cmpeq_epi32(_mm256_sub_epi32(i1, i0), _mm256_set1_epi32(1));
    let [t00, t10, t01, t11] = if _mm256_movemask_epi8(adjacent) == -1 {
        let (t00, t10) = pair_columns(texels, _mm256_add_epi32(row0, i0));
        let (t01, t11) = pair_columns(texels, _mm256_add_epi32(row1, i0));
        [t00, t10, t01, t11]
    } else {
        [
            texels_at(texels, _mm256_add_epi32(row0, i0)),
            texels_at(texels, _mm256_add_epi32(row0, i1)),
            texels_at(texels, _mm256_add_epi32(row1, i0)),
            texels_at(texels, _mm256_add_epi32(row1, i1)),
        ]
    };
    let [t00, t10, t01, t11] = [t00, t10, t01, t11].map(|v| widen(v));
    let (a, b) = (weights(a), weights(b));
    [0, 1].map(|k| {
        let lo = lerp(t00[k], t10[k], a[k]);
        let hi = lerp(t01[k], t11[k], a[k]);
        lerp(lo, hi, b[k])
    })
}

/// What [`super::fixed_trilinear8`] returns for `args`.
///
/// # Safety
///
/// The CPU must have AVX2 (the call is `unsafe` outside AVX2 code).
#[target_feature(enable = "avx2")]
pub fn fixed_trilinear(args: &Trilinear<'_>) -> [f32x8; 4] {
    let near: __m256i = cast(args.near);
    let far: __m256i = cast(args.far);
    let (Some(near), Some(far)) = (uniform(near), uniform(far)) else {
        return args.baseline();
    };
    let s: __m256 = cast(args.s);
    let t: __m256 = cast(args.t);
    let mut texels = level_bilinear(&args.chain[near as usize], args.wrap, s, t);
    let blend: __m256 = cast(args.blend);
    let w = _mm256_cvttps_epi32(_mm256_mul_ps(blend, _mm256_set1_ps(256.0)));
    let w = _mm256_min_epi32(_mm256_max_epi32(w, _mm256_setzero_si256()), _mm256_set1_epi32(255));
    // A weight of 0 keeps the first level's value: the second level is
    // read only when some lane blends it in.
    if _mm256_testz_si256(w, w) == 0 {
        let other = level_bilinear(&args.chain[far as usize], args.wrap, s, t);
        let w = weights(w);
        texels = [0, 1].map(|k| lerp(texels[k], other[k], w[k]));
    }
    let packed = _mm256_packus_epi16(texels[0], texels[1]);
    let byte = _mm256_set1_epi32(0xff);
    let channel = |v: __m256i| -> f32x8 { cast(_mm256_cvtepi32_ps(_mm256_and_si256(v, byte))) };
    [
        channel(packed),
        channel(_mm256_srli_epi32::<8>(packed)),
        channel(_mm256_srli_epi32::<16>(packed)),
        channel(_mm256_srli_epi32::<24>(packed)),
    ]
}
