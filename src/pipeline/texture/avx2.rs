//! The eight-lane fixed-point trilinear filter ([`super::fixed_trilinear8`])
//! in AVX2: the wrap in 8 × 32-bit lanes, four lanes' RGBA in 16-bit
//! channels per vector where SSE2 holds two, the columns of the texel
//! pairs taken apart by one cross-lane permute, or, where the lanes read
//! two rows within 16 texels, a row's texels loaded as one or two vectors
//! and each lane's picked by a permute.
//!
//! It computes the same integers with the same operations as the baseline
//! (same rounding, same wrapping arithmetic), so the texels are the same
//! (`ffi::cpu`'s test runs both on random coordinates). When the lanes of
//! a chunk read more than one level it hands over to the baseline. Only the
//! FFI layer calls [`fixed_trilinear`], after checking the CPU.

use core::arch::x86_64::*;

use bytemuck::cast;
use wide::f32x8;

use super::{Env, Level, TextureStage, Trilinear, WideMip, WideWrap};

pub(crate) mod avx512;

/// Whether every lane of `v` holds its first lane's value, and that value.
#[target_feature(enable = "avx2")]
#[inline]
fn uniform(v: __m256i) -> Option<i32> {
    let first = _mm256_cvtsi256_si32(v);
    let same = _mm256_cmpeq_epi32(v, _mm256_set1_epi32(first));
    (_mm256_movemask_epi8(same) == -1).then_some(first)
}

/// The baseline's `floor8` by one rounding: the same value for every
/// input but −0, where `floor8` gives +0 and this −0. Neither use here
/// tells the two apart: a coordinate's [`fraction`] ±0 times the level's
/// size rounds to the integer 0 either way, and a level of detail of ±0
/// is not minified ([`choose_levels`] then returns the base level and no
/// weight whatever its floor).
#[target_feature(enable = "avx2")]
#[inline]
fn floor(x: __m256) -> __m256 {
    _mm256_round_ps::<{ _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC }>(x)
}

/// `v` between 0 and `last` (signed).
#[target_feature(enable = "avx2")]
#[inline]
fn inside(v: __m256i, last: __m256i) -> __m256i {
    _mm256_min_epi32(_mm256_max_epi32(v, _mm256_setzero_si256()), last)
}

/// The first step of the baseline's `wrap_fixed8`: the coordinate as a
/// fraction of the level (the same for every level of the chain).
#[target_feature(enable = "avx2")]
#[inline]
fn fraction(mode: WideWrap, s: __m256) -> __m256 {
    match mode {
        WideWrap::Repeat | WideWrap::RepeatPow2 => _mm256_sub_ps(s, floor(s)),
        WideWrap::ClampToEdge => {
            let zero = _mm256_setzero_ps();
            let one = _mm256_set1_ps(1.0);
            let lo = _mm256_blendv_ps(s, zero, _mm256_cmp_ps::<_CMP_LT_OS>(s, zero));
            _mm256_blendv_ps(lo, one, _mm256_cmp_ps::<_CMP_LT_OS>(one, lo))
        }
    }
}

/// The rest of the baseline's `wrap_fixed8` for the [`fraction`] `u` of a
/// coordinate: the two texel indices and the 8-bit weight of the second.
#[target_feature(enable = "avx2")]
#[inline]
fn wrap_fixed(mode: WideWrap, u: __m256, size: __m256i) -> (__m256i, __m256i, __m256i) {
    let n256 = _mm256_cvtepi32_ps(_mm256_slli_epi32::<8>(size));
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

/// The rows one level reads for eight lanes' t: the two row indices, the
/// weight of the second in [`weights`]' layout and, when every lane reads
/// the same two rows, where they start.
#[derive(Clone, Copy)]
struct Rows {
    j: [__m256i; 2],
    weight: [__m256i; 2],
    starts: Option<[usize; 2]>,
}

impl Rows {
    #[target_feature(enable = "avx2")]
    #[inline]
    fn of(level: &Level, mode: WideWrap, t: __m256) -> Rows {
        let height = _mm256_set1_epi32(level.size[1] as i32);
        let (j0, j1, b) = wrap_fixed(mode, fraction(mode, t), height);
        let starts = match (uniform(j0), uniform(j1)) {
            (Some(j0), Some(j1)) if j0 >= 0 && j1 >= 0 => {
                Some([j0 as usize * level.size[0], j1 as usize * level.size[0]])
            }
            _ => None,
        };
        Rows {
            j: [j0, j1],
            weight: weights(b),
            starts,
        }
    }
}

/// The [`Rows`] of the last chunks' two levels, kept while t and the
/// levels stay the same: along a span where t and q do not change with x
/// (screen-aligned and receding planes), every chunk reads the same rows.
/// The rows are a function of t's bits and the level alone, so reusing
/// them changes no value.
pub(crate) struct RowMemo {
    t: __m256i,
    /// The level each slot's rows are of (`usize::MAX`: none yet).
    level: [usize; 2],
    rows: [Rows; 2],
}

impl RowMemo {
    #[target_feature(enable = "avx2")]
    pub(crate) fn new() -> RowMemo {
        let zero = _mm256_setzero_si256();
        let rows = Rows {
            j: [zero; 2],
            weight: [zero; 2],
            starts: None,
        };
        RowMemo {
            t: zero,
            level: [usize::MAX; 2],
            rows: [rows; 2],
        }
    }

    /// Starts a chunk at `t`: the slots are kept only if t is the last
    /// chunk's, bit for bit.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn at(&mut self, t: __m256) {
        let t = _mm256_castps_si256(t);
        if _mm256_movemask_epi8(_mm256_cmpeq_epi32(t, self.t)) != -1 {
            self.t = t;
            self.level = [usize::MAX; 2];
        }
    }

    /// The rows of level `index` of `chain` in `slot`, computed when the
    /// slot holds another level's.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn rows(&mut self, slot: usize, chain: &[Level], index: usize, mode: WideWrap, t: __m256) -> Rows {
        if self.level[slot] != index {
            self.rows[slot] = Rows::of(&chain[index], mode, t);
            self.level[slot] = index;
        }
        self.rows[slot]
    }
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

/// The least of the eight lanes of `v`.
#[target_feature(enable = "avx2")]
#[inline]
fn least(v: __m256i) -> i32 {
    let v = _mm_min_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256::<1>(v));
    let v = _mm_min_epi32(v, _mm_shuffle_epi32::<0b01_00_11_10>(v));
    _mm_cvtsi128_si32(_mm_min_epi32(v, _mm_shuffle_epi32::<0b10_11_00_01>(v)))
}

/// The greatest of the eight lanes of `v`.
#[target_feature(enable = "avx2")]
#[inline]
fn greatest(v: __m256i) -> i32 {
    let v = _mm_max_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256::<1>(v));
    let v = _mm_max_epi32(v, _mm_shuffle_epi32::<0b01_00_11_10>(v));
    _mm_cvtsi128_si32(_mm_max_epi32(v, _mm_shuffle_epi32::<0b10_11_00_01>(v)))
}

/// Eight texels from `at` on, one vector (`None` past the end).
#[target_feature(enable = "avx2")]
#[inline]
fn window(texels: &[[u8; 4]], at: usize) -> Option<__m256i> {
    let w: [[u8; 4]; 8] = texels.get(at..at + 8)?.try_into().ok()?;
    Some(cast(w))
}

/// The texels (t00, t10, t01, t11) of eight lanes at columns `i` of a
/// level `width` texels wide, when all the lanes read the same two rows
/// (starting at texels `starts`) and their columns lie within 8 or 16
/// texels of each other, or of a seam (as along a screen row where t is
/// constant and the texels are about the pixels' size): one or two loads a
/// row and a permute a texel instead of a load a lane. `None` otherwise.
/// `pick16` picks a lane's texel of a 16-texel window ([`pick16`] here,
/// one permute with AVX-512).
#[target_feature(enable = "avx2")]
#[inline]
fn row_windows(
    texels: &[[u8; 4]],
    width: usize,
    i: [__m256i; 2],
    starts: Option<[usize; 2]>,
    pick16: impl Fn([__m256i; 2], __m256i) -> __m256i + Copy,
) -> Option<[__m256i; 4]> {
    let [row0, row1] = starts?;
    // The wrap keeps the indices inside the level: 0 ≤ first ≤ last < width.
    let first = least(_mm256_min_epi32(i[0], i[1]));
    let last = greatest(_mm256_max_epi32(i[0], i[1]));
    let width = width as i32;
    if first < 0 || last >= width {
        return None;
    }
    let reach = last - first;
    // The window starts at `first`, or earlier where it would pass the
    // row's end, and it stays in the row.
    let (n, start) = if reach < 8 && width >= 8 {
        (8, first.min(width - 8))
    } else if reach < 16 && width >= 16 {
        (16, first.min(width - 16))
    } else if width >= 16 {
        return seam_windows(texels, width as usize, i, [row0, row1], pick16);
    } else {
        return None;
    };
    let offset = _mm256_set1_epi32(start);
    let c = [_mm256_sub_epi32(i[0], offset), _mm256_sub_epi32(i[1], offset)];
    let start = start as usize;
    let (r0, r1) = (row0 + start, row1 + start);
    if n == 8 {
        let (w0, w1) = (window(texels, r0)?, window(texels, r1)?);
        return Some([
            _mm256_permutevar8x32_epi32(w0, c[0]),
            _mm256_permutevar8x32_epi32(w0, c[1]),
            _mm256_permutevar8x32_epi32(w1, c[0]),
            _mm256_permutevar8x32_epi32(w1, c[1]),
        ]);
    }
    let w0 = [window(texels, r0)?, window(texels, r0 + 8)?];
    let w1 = [window(texels, r1)?, window(texels, r1 + 8)?];
    Some([pick16(w0, c[0]), pick16(w0, c[1]), pick16(w1, c[0]), pick16(w1, c[1])])
}

/// [`row_windows`] where the lanes' columns wrap from the row's end to its
/// start (a repeating texture's seam): when every column lies in the last
/// 8 texels of the row or the first 8, the window is those 16, the last
/// ones first. `width` is at least 16.
#[target_feature(enable = "avx2")]
#[inline]
fn seam_windows(
    texels: &[[u8; 4]],
    width: usize,
    i: [__m256i; 2],
    rows: [usize; 2],
    pick16: impl Fn([__m256i; 2], __m256i) -> __m256i,
) -> Option<[__m256i; 4]> {
    // Column k is k + 8 − width in the window from the row's last 8, and
    // k + 8 in the first 8 after them.
    let (eight, n) = (_mm256_set1_epi32(8), _mm256_set1_epi32(width as i32));
    let at = |k: __m256i| {
        let c = _mm256_add_epi32(k, eight);
        let past = _mm256_cmpgt_epi32(n, c);
        _mm256_blendv_epi8(_mm256_sub_epi32(c, n), c, past)
    };
    let c = [at(i[0]), at(i[1])];
    if greatest(_mm256_max_epi32(c[0], c[1])) >= 16 {
        return None;
    }
    let pair = |row: usize| Some([window(texels, row + width - 8)?, window(texels, row)?]);
    let (w0, w1) = (pair(rows[0])?, pair(rows[1])?);
    Some([pick16(w0, c[0]), pick16(w0, c[1]), pick16(w1, c[0]), pick16(w1, c[1])])
}

/// Texel `c` (0 to 15) of the 16 in `w`, lane by lane.
#[target_feature(enable = "avx2")]
#[inline]
fn pick16(w: [__m256i; 2], c: __m256i) -> __m256i {
    let a = _mm256_castsi256_ps(_mm256_permutevar8x32_epi32(w[0], c));
    let b = _mm256_castsi256_ps(_mm256_permutevar8x32_epi32(w[1], c));
    // Columns 8 to 15 (bit 3 of c, moved to the sign) from the second half.
    let upper = _mm256_castsi256_ps(_mm256_slli_epi32::<28>(c));
    _mm256_castps_si256(_mm256_blendv_ps(a, b, upper))
}

/// An 8-bit value per 32-bit lane as the weight of each of the lane's four
/// channels, in the layout of [`widen`], times 128 (as [`lerp`] takes it).
#[target_feature(enable = "avx2")]
#[inline]
fn weights(w: __m256i) -> [__m256i; 2] {
    let w = _mm256_slli_epi32::<7>(w);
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

/// The baseline's `lerp_u8`, `(a·(256 − w) + b·w + 128) >> 8`, for the
/// weight `w128` = 128·w ([`weights`]): that is `a + ⌊((b − a)·w + 128) / 256⌋`
/// (256·a is a multiple of 256), and `vpmulhrsw` of `b − a` (at most 255
/// either way) and 128·w (at most 32 640) gives the floor term exactly:
/// `⌊((b − a)·128·w + 2^14) / 2^15⌋`.
#[target_feature(enable = "avx2")]
#[inline]
fn lerp(a: __m256i, b: __m256i, w128: __m256i) -> __m256i {
    _mm256_add_epi16(a, _mm256_mulhrs_epi16(_mm256_sub_epi16(b, a), w128))
}

/// The texels (t00, t10, t01, t11) of eight lanes at columns `i` and rows
/// `j` of a level `width` texels wide, read lane by lane.
#[target_feature(enable = "avx2")]
#[inline]
fn lane_texels(texels: &[[u8; 4]], width: __m256i, i: [__m256i; 2], j: [__m256i; 2]) -> [__m256i; 4] {
    let [i0, i1] = i;
    // The rows are inside the level: the products are the baseline's
    // 16 × 16-bit ones.
    let row0 = _mm256_mullo_epi32(j[0], width);
    let row1 = _mm256_mullo_epi32(j[1], width);
    let adjacent = _mm256_cmpeq_epi32(_mm256_sub_epi32(i1, i0), _mm256_set1_epi32(1));
    if _mm256_movemask_epi8(adjacent) == -1 {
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
    }
}

/// Bilinear filtering of eight lanes in one level, in [`widen`]'s layout:
/// columns at the [`fraction`] `su` of s, rows `rows`.
#[target_feature(enable = "avx2")]
#[inline]
fn level_bilinear(level: &Level, wrap: WideWrap, su: __m256, rows: &Rows) -> [__m256i; 2] {
    let width = _mm256_set1_epi32(level.size[0] as i32);
    let (i0, i1, a) = wrap_fixed(wrap, su, width);
    let texels = &level.texels[..];
    let [t00, t10, t01, t11] = match row_windows(texels, level.size[0], [i0, i1], rows.starts, |w, c| pick16(w, c)) {
        Some(t) => t,
        None => lane_texels(texels, width, [i0, i1], rows.j),
    };
    // Written out (no closures): each step stays in registers.
    let (t00, t10, t01, t11) = (widen(t00), widen(t10), widen(t01), widen(t11));
    let (a, b) = (weights(a), rows.weight);
    let lo0 = lerp(t00[0], t10[0], a[0]);
    let hi0 = lerp(t01[0], t11[0], a[0]);
    let lo1 = lerp(t00[1], t10[1], a[1]);
    let hi1 = lerp(t01[1], t11[1], a[1]);
    [lerp(lo0, hi0, b[0]), lerp(lo1, hi1, b[1])]
}

/// Packed RGBA texels (a byte a channel) by channel, × 255.
#[target_feature(enable = "avx2")]
#[inline]
fn channels(packed: __m256i) -> [__m256; 4] {
    [0, 1, 2, 3].map(|k| channel(packed, k))
}

/// Channel `k` of packed RGBA texels, × 255.
#[target_feature(enable = "avx2")]
#[inline]
fn channel(packed: __m256i, k: usize) -> __m256 {
    let byte = _mm256_set1_epi32(0xff);
    let v = match k {
        0 => packed,
        1 => _mm256_srli_epi32::<8>(packed),
        2 => _mm256_srli_epi32::<16>(packed),
        _ => return _mm256_cvtepi32_ps(_mm256_srli_epi32::<24>(packed)),
    };
    _mm256_cvtepi32_ps(_mm256_and_si256(v, byte))
}

/// What [`super::fixed_trilinear8`] returns for `args`.
///
/// # Safety
///
/// The CPU must have AVX2 (the call is `unsafe` outside AVX2 code).
#[target_feature(enable = "avx2")]
pub fn fixed_trilinear(args: &Trilinear<'_>) -> [f32x8; 4] {
    let packed = trilinear(
        &mut RowMemo::new(),
        args.chain,
        cast(args.near),
        cast(args.far),
        cast(args.blend),
        args.wrap,
        [cast(args.s), cast(args.t)],
    );
    channels(packed).map(cast)
}

/// [`fixed_trilinear`] of `args` in turn through one [`RowMemo`], as a
/// span's chunks are sampled (the tests compare it with the baseline).
///
/// # Safety
///
/// The CPU must have AVX2 (the call is `unsafe` outside AVX2 code).
#[cfg(test)]
#[target_feature(enable = "avx2")]
pub fn fixed_trilinear_in_turn(args: &[Trilinear<'_>]) -> Vec<[f32x8; 4]> {
    let mut memo = RowMemo::new();
    args.iter()
        .map(|a| {
            let (near, far, blend) = (cast(a.near), cast(a.far), cast(a.blend));
            let packed = trilinear(&mut memo, a.chain, near, far, blend, a.wrap, [cast(a.s), cast(a.t)]);
            channels(packed).map(cast)
        })
        .collect()
}

/// [`super::fixed_trilinear8`] on vectors: the texels of eight lanes in
/// levels `near` and `far` of `chain`, blended by `blend`, as packed RGBA.
#[target_feature(enable = "avx2")]
#[inline]
fn trilinear(
    memo: &mut RowMemo,
    chain: &[Level],
    near: __m256i,
    far: __m256i,
    blend: __m256,
    wrap: [WideWrap; 2],
    [s, t]: [__m256; 2],
) -> __m256i {
    let (Some(near_level), Some(far_level)) = (uniform(near), uniform(far)) else {
        return mixed_levels(chain, near, far, blend, wrap, [s, t]);
    };
    let levels = [near_level as usize, far_level as usize];
    filter_levels(memo, chain, levels, blend_weight(blend), wrap, [s, t])
}

/// [`trilinear`] where the lanes read different levels: the baseline's
/// filter.
#[target_feature(enable = "avx2")]
#[inline(never)]
fn mixed_levels(
    chain: &[Level],
    near: __m256i,
    far: __m256i,
    blend: __m256,
    wrap: [WideWrap; 2],
    [s, t]: [__m256; 2],
) -> __m256i {
    let args = Trilinear {
        chain,
        near: cast(near),
        far: cast(far),
        blend: cast(blend),
        wrap,
        s: cast(s),
        t: cast(t),
    };
    // Whole numbers from 0 to 255 by channel: packed again exactly.
    let c: [__m256; 4] = args.baseline().map(cast);
    pack_bytes(c.map(|v| _mm256_cvtps_epi32(v)))
}

/// The 8-bit weight of the second level for the blend factor `blend`.
#[target_feature(enable = "avx2")]
#[inline]
fn blend_weight(blend: __m256) -> __m256i {
    let w = _mm256_cvttps_epi32(_mm256_mul_ps(blend, _mm256_set1_ps(256.0)));
    _mm256_min_epi32(_mm256_max_epi32(w, _mm256_setzero_si256()), _mm256_set1_epi32(255))
}

/// [`trilinear`] once every lane's levels are `index` (near, far): the
/// two levels' bilinear texels blended by the 8-bit weights `w`.
#[target_feature(enable = "avx2")]
#[inline]
fn filter_levels(
    memo: &mut RowMemo,
    chain: &[Level],
    index: [usize; 2],
    w: __m256i,
    wrap: [WideWrap; 2],
    [s, t]: [__m256; 2],
) -> __m256i {
    // A weight of 0 keeps the first level's value: the second level is
    // read only when some lane blends it in.
    let levels = if _mm256_testz_si256(w, w) == 0 { 2 } else { 1 };
    let su = fraction(wrap[0], s);
    memo.at(t);
    // One call site (a loop over the levels), so that the filter is
    // inlined here.
    let mut texels = [_mm256_setzero_si256(); 2];
    for slot in 0..levels {
        let index = index[slot];
        let rows = memo.rows(slot, chain, index, wrap[1], t);
        let v = level_bilinear(&chain[index], wrap[0], su, &rows);
        texels = if slot == 0 {
            v
        } else {
            let w = weights(w);
            [lerp(texels[0], v[0], w[0]), lerp(texels[1], v[1], w[1])]
        };
    }
    _mm256_packus_epi16(texels[0], texels[1])
}

/// Four channels' values (each 0 to 255 in 32 bits) as packed RGBA.
#[target_feature(enable = "avx2")]
#[inline]
pub(crate) fn pack_bytes(c: [__m256i; 4]) -> __m256i {
    // Per 128-bit half: lanes 0–3 (4–7) of R, G, B, A, a byte each; then
    // each lane's four bytes gathered.
    let bytes = _mm256_packus_epi16(_mm256_packus_epi32(c[0], c[1]), _mm256_packus_epi32(c[2], c[3]));
    let order = _mm256_setr_epi8(
        0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15,
    );
    _mm256_shuffle_epi8(bytes, order)
}

/// `mask ? a : b` on floats, lane by lane (`bitselect` of the baseline
/// for an all-ones or all-zeros mask).
#[target_feature(enable = "avx2")]
#[inline]
fn select(mask: __m256, a: __m256, b: __m256) -> __m256 {
    _mm256_blendv_ps(b, a, mask)
}

/// The baseline's `choose_levels8`: each lane's two levels (at most
/// `last`) and the weight of the second.
#[target_feature(enable = "avx2")]
#[inline]
fn choose_levels(mip: WideMip, last: usize, lambda: __m256) -> (__m256i, __m256i, __m256) {
    let zero = _mm256_setzero_ps();
    let minified = _mm256_cmp_ps::<_CMP_GT_OS>(lambda, zero);
    let last_f = _mm256_set1_ps(last as f32);
    let (near, far, blend) = match mip {
        WideMip::Base => return (_mm256_setzero_si256(), _mm256_setzero_si256(), zero),
        WideMip::Nearest => {
            let d = _mm256_min_ps(floor(_mm256_add_ps(lambda, _mm256_set1_ps(0.5))), last_f);
            let d = _mm256_cvttps_epi32(d);
            (d, d, zero)
        }
        WideMip::Linear => {
            let d = floor(lambda);
            let past = _mm256_cmp_ps::<_CMP_GE_OS>(d, last_f);
            let past_i = _mm256_castps_si256(past);
            let lo = _mm256_cvttps_epi32(_mm256_min_ps(d, last_f));
            let last_i = _mm256_set1_epi32(last as i32);
            (
                _mm256_blendv_epi8(lo, last_i, past_i),
                _mm256_blendv_epi8(_mm256_add_epi32(lo, _mm256_set1_epi32(1)), last_i, past_i),
                select(past, zero, _mm256_sub_ps(lambda, d)),
            )
        }
    };
    let minified_i = _mm256_castps_si256(minified);
    (
        _mm256_and_si256(near, minified_i),
        _mm256_and_si256(far, minified_i),
        select(minified, blend, zero),
    )
}

/// The baseline's `fast_log2_8`.
#[target_feature(enable = "avx2")]
#[inline]
fn fast_log2(x: __m256) -> __m256 {
    let bits = _mm256_castps_si256(x);
    let exponent = _mm256_sub_epi32(
        _mm256_and_si256(_mm256_srai_epi32::<23>(bits), _mm256_set1_epi32(0xff)),
        _mm256_set1_epi32(127),
    );
    let mantissa = _mm256_castsi256_ps(_mm256_or_si256(
        _mm256_and_si256(bits, _mm256_set1_epi32(0x007f_ffff)),
        _mm256_set1_epi32(0x3f80_0000),
    ));
    let one = _mm256_set1_ps(1.0);
    let v = _mm256_add_ps(_mm256_cvtepi32_ps(exponent), _mm256_sub_ps(mantissa, one));
    let inf = _mm256_set1_ps(f32::INFINITY);
    let v = select(_mm256_cmp_ps::<_CMP_EQ_OQ>(x, inf), inf, v);
    select(
        _mm256_cmp_ps::<_CMP_GT_OS>(x, _mm256_setzero_ps()),
        v,
        _mm256_set1_ps(f32::NEG_INFINITY),
    )
}

/// The squared length in texels of a difference of coordinates `d`; of
/// s and t alone without `R`.
#[target_feature(enable = "avx2")]
#[inline]
fn length2<const R: bool>(d: [__m256; 3], size: &[__m256; 3]) -> __m256 {
    let square = |k: usize| {
        let v = _mm256_mul_ps(d[k], size[k]);
        _mm256_mul_ps(v, v)
    };
    let st = _mm256_add_ps(square(0), square(1));
    if R { _mm256_add_ps(st, square(2)) } else { st }
}

/// The baseline's `rho_squared8` (the squared scale factor from the
/// coordinates' differences across a quad), for the texture's `size`
/// splat ([`TextureStage::size`]).
///
/// Without `R` the r differences are taken as finite on a texture with no
/// r extent (`size[2]` 0): their term, `(dr·0)² = +0`, adds nothing to the
/// sum of two squares (never −0), so it is left out.
#[target_feature(enable = "avx2")]
#[inline]
pub(crate) fn rho_squared<const R: bool>(dx: [__m256; 3], dy: [__m256; 3], size: &[__m256; 3]) -> __m256 {
    let (a, b) = (length2::<R>(dx, size), length2::<R>(dy, size));
    // wide's `max`: maxps, except that a NaN in `b` gives `a`.
    let b_nan = _mm256_cmp_ps::<_CMP_UNORD_Q>(b, b);
    let r = select(b_nan, a, _mm256_max_ps(a, b));
    // Finite: the exponent bits are not all ones.
    let exp = _mm256_set1_epi32(0x7f80_0000);
    let bits = _mm256_and_si256(_mm256_castps_si256(r), exp);
    let infinite = _mm256_castsi256_ps(_mm256_cmpeq_epi32(bits, exp));
    select(infinite, _mm256_setzero_ps(), r)
}

/// The baseline's `TextureStage::lambda8`: each lane's level of detail
/// for its squared scale factor.
#[target_feature(enable = "avx2")]
#[inline]
pub(crate) fn lambda(stage: &TextureStage, rho2: __m256) -> __m256 {
    if !(stage.adjusted || stage.mip_linear()) {
        // log2 itself, lane by lane (no vector form with its bits).
        return cast(stage.lambda8(cast(rho2)));
    }
    let v = _mm256_add_ps(
        _mm256_mul_ps(_mm256_set1_ps(0.5), fast_log2(rho2)),
        _mm256_set1_ps(stage.bias),
    );
    // f32::clamp's order, which keeps NaN.
    let (lo, hi) = (_mm256_set1_ps(stage.min_lod), _mm256_set1_ps(stage.max_lod));
    let v = select(_mm256_cmp_ps::<_CMP_LT_OS>(v, lo), lo, v);
    select(_mm256_cmp_ps::<_CMP_GT_OS>(v, hi), hi, v)
}

/// The levels (near, far) and the 8-bit weight of the far one that a run
/// of fragments shares.
#[derive(Clone, Copy)]
pub(crate) struct Levels {
    index: [usize; 2],
    w: __m256i,
}

/// A textured span's sampler for a stage of
/// [`TextureStage::fixed_linear_by_8`]: its chain, modes and environment
/// looked up once, and the rows of the span's last chunk kept.
pub(crate) struct SpanSampler<'a> {
    chain: &'a [Level],
    wrap: [WideWrap; 2],
    mip: WideMip,
    memo: RowMemo,
    /// MODULATE (else REPLACE).
    modulate: bool,
    /// The environment takes the texel's colour, its alpha.
    color: bool,
    alpha: bool,
}

impl<'a> SpanSampler<'a> {
    /// The sampler of `stage`, `None` for a stage the span does not take.
    #[target_feature(enable = "avx2")]
    pub(crate) fn new(stage: &'a TextureStage) -> Option<SpanSampler<'a>> {
        use crate::gl::texture::BaseFormat::*;
        if !stage.fixed_linear_by_8() {
            return None;
        }
        let w = stage.wide?;
        Some(SpanSampler {
            chain: &stage.faces[0],
            wrap: w.wrap,
            mip: w.mip,
            memo: RowMemo::new(),
            modulate: stage.env == Env::Modulate,
            color: stage.base != Alpha,
            alpha: matches!(stage.base, Alpha | LuminanceAlpha | Intensity | Rgba),
        })
    }

    /// The levels and weight that every λ from `lambda[0]` to `lambda[1]`
    /// chooses, when they are the same: the level choice is monotonic in
    /// λ (whether it minifies, then the near level, then the weight, with
    /// the far level following the near one), so the same choice at both
    /// ends is the choice of every λ between them.
    #[target_feature(enable = "avx2")]
    pub(crate) fn levels_between(&self, lambda: [f32; 2]) -> Option<Levels> {
        let l = _mm256_setr_ps(
            lambda[0], lambda[1], lambda[1], lambda[1], lambda[1], lambda[1], lambda[1], lambda[1],
        );
        let (near, far, blend) = choose_levels(self.mip, self.chain.len() - 1, l);
        let minified = _mm256_castps_si256(_mm256_cmp_ps::<_CMP_GT_OS>(l, _mm256_setzero_ps()));
        let w = blend_weight(blend);
        // Both ends minified or neither, then the same choice.
        uniform(minified)?;
        let (near, far, w) = (uniform(near)?, uniform(far)?, uniform(w)?);
        Some(Levels {
            index: [near as usize, far as usize],
            w: _mm256_set1_epi32(w),
        })
    }

    /// The levels and weight of every ρ² from `rho2[0]` to `rho2[1]`
    /// ([`Self::levels_between`] of their λ), where λ is taken by
    /// `fast_log2` (monotonic; `log2` is not looked into).
    #[target_feature(enable = "avx2")]
    pub(crate) fn levels_of_rho2(&self, stage: &TextureStage, rho2: [f32; 2]) -> Option<Levels> {
        if !(stage.adjusted || stage.mip_linear()) {
            return None;
        }
        let l: [f32; 8] = cast(lambda(
            stage,
            _mm256_setr_ps(rho2[0], rho2[1], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ));
        self.levels_between([l[0], l[1]])
    }

    /// [`Self::texels`] for fragments whose levels are known
    /// ([`Self::levels_between`]) or whose λ is given: one call of the
    /// filter either way, so that it is inlined here.
    #[target_feature(enable = "avx2")]
    #[inline]
    pub(crate) fn texels_by(&mut self, s: __m256, t: __m256, levels: Result<Levels, __m256>) -> __m256i {
        let levels = match levels {
            Ok(levels) => levels,
            Err(lambda) => {
                let (near, far, blend) = choose_levels(self.mip, self.chain.len() - 1, lambda);
                match (uniform(near), uniform(far)) {
                    (Some(near), Some(far)) => Levels {
                        index: [near as usize, far as usize],
                        w: blend_weight(blend),
                    },
                    // Lanes of several levels: the baseline's filter.
                    _ => return mixed_levels(self.chain, near, far, blend, self.wrap, [s, t]),
                }
            }
        };
        filter_levels(&mut self.memo, self.chain, levels.index, levels.w, self.wrap, [s, t])
    }

    /// The environment of eight fragments, colour `cf` (× 255, by channel)
    /// and packed texels `texels`: what [`TextureStage::combine8`] returns
    /// for REPLACE and MODULATE, each channel in [0, 255] or NaN when `cf`'s
    /// are.
    #[target_feature(enable = "avx2")]
    #[inline]
    pub(crate) fn combine(&self, cf: [__m256; 4], texels: __m256i) -> [__m256; 4] {
        let k255 = _mm256_set1_ps(255.0);
        let mut out = cf;
        for (k, o) in out.iter_mut().enumerate() {
            if (k < 3 && self.color) || (k == 3 && self.alpha) {
                let ct = channel(texels, k);
                *o = if self.modulate {
                    _mm256_div_ps(_mm256_mul_ps(cf[k], ct), k255)
                } else {
                    ct
                };
            }
        }
        out
    }
}
