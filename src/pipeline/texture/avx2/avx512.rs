//! The textured span's filter ([`SpanSampler::texels_by`]) with AVX-512
//! (F, BW, VL): a level's eight lanes of RGBA in 16-bit channels are one
//! 512-bit vector where AVX2 needs two, so each lerp is one `vpmulhrsw`
//! of 32 channels, the texels are widened by one `vpmovzxbw` each and
//! packed again by one `vpmovwb`; a texel of a 16-texel row window is
//! picked by one two-source permute (`vpermt2d`) where AVX2 takes two
//! permutes and a blend.
//!
//! The wrap, the rows, the windows' bounds and the level choice are the
//! AVX2 filter's own functions (compiled here with AVX-512 enabled), the
//! lerps the same integer operations on the same values, so the texels are
//! the same (`ffi::cpu`'s tests compare the spans with the baseline's).

use core::arch::x86_64::*;

use super::{Level, Levels, Rows, SpanSampler, WideWrap, choose_levels, fraction, lane_texels};
use super::{blend_weight, mixed_levels, row_windows, uniform, wrap_fixed};

/// Packed RGBA texels widened to 16 bits, lane by lane: lane k's four
/// channels are words 4k to 4k + 3.
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vl")]
#[inline]
fn widen(v: __m256i) -> __m512i {
    _mm512_cvtepu8_epi16(v)
}

/// An 8-bit value per 32-bit lane as the weight of each of the lane's four
/// channels in [`widen`]'s layout, times 128 (as [`lerp`] takes it).
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vl")]
#[inline]
fn weights(w: __m256i) -> __m512i {
    // Word 2k holds lane k's weight; it goes to words 4k to 4k + 3.
    let spread = _mm512_set_epi16(
        14, 14, 14, 14, 12, 12, 12, 12, 10, 10, 10, 10, 8, 8, 8, 8, 6, 6, 6, 6, 4, 4, 4, 4, 2, 2, 2, 2, 0, 0, 0, 0,
    );
    let w = _mm512_castsi256_si512(_mm256_slli_epi32::<7>(w));
    _mm512_permutexvar_epi16(spread, w)
}

/// The AVX2 layout of [`Rows`]' weights (lanes 0, 1, 4, 5, then 2, 3, 6,
/// 7) in [`widen`]'s.
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vl")]
#[inline]
fn row_weights(w: [__m256i; 2]) -> __m512i {
    let both = _mm512_inserti64x4::<1>(_mm512_castsi256_si512(w[0]), w[1]);
    _mm512_permutexvar_epi64(_mm512_setr_epi64(0, 1, 4, 5, 2, 3, 6, 7), both)
}

/// The baseline's `lerp_u8` of 32 channels, as [`super::lerp`] computes it.
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vl")]
#[inline]
fn lerp(a: __m512i, b: __m512i, w128: __m512i) -> __m512i {
    _mm512_add_epi16(a, _mm512_mulhrs_epi16(_mm512_sub_epi16(b, a), w128))
}

/// Texel `c` (0 to 15) of the 16 in `w`, lane by lane (one permute of two
/// sources, where [`super::pick16`] takes three operations).
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vl")]
#[inline]
fn pick16(w: [__m256i; 2], c: __m256i) -> __m256i {
    _mm256_permutex2var_epi32(w[0], c, w[1])
}

/// [`super::level_bilinear`] in [`widen`]'s layout.
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vl")]
#[inline]
fn level_bilinear(level: &Level, wrap: WideWrap, su: __m256, rows: &Rows) -> __m512i {
    let width = _mm256_set1_epi32(level.size[0] as i32);
    let (i0, i1, a) = wrap_fixed(wrap, su, width);
    let texels = &level.texels[..];
    // The AVX2 windows, each texel picked by one permute.
    let [t00, t10, t01, t11] = match row_windows(texels, level.size[0], [i0, i1], rows.starts, |w, c| pick16(w, c)) {
        Some(t) => t,
        None => lane_texels(texels, width, [i0, i1], rows.j),
    };
    let (a, b) = (weights(a), row_weights(rows.weight));
    let lo = lerp(widen(t00), widen(t10), a);
    let hi = lerp(widen(t01), widen(t11), a);
    lerp(lo, hi, b)
}

/// [`super::filter_levels`] with [`level_bilinear`]: the packed texels.
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vl")]
#[inline]
fn filter_levels(smp: &mut SpanSampler<'_>, index: [usize; 2], w: __m256i, [s, t]: [__m256; 2]) -> __m256i {
    let levels = if _mm256_testz_si256(w, w) == 0 { 2 } else { 1 };
    let su = fraction(smp.wrap[0], s);
    smp.memo.at(t);
    let mut texels = _mm512_setzero_si512();
    for slot in 0..levels {
        let index = index[slot];
        let rows = smp.memo.rows(slot, smp.chain, index, smp.wrap[1], t);
        let v = level_bilinear(&smp.chain[index], smp.wrap[0], su, &rows);
        texels = if slot == 0 { v } else { lerp(texels, v, weights(w)) };
    }
    // Every channel is at most 255: truncating to bytes packs it exactly.
    _mm512_cvtepi16_epi8(texels)
}

impl SpanSampler<'_> {
    /// [`Self::texels_by`] through the 512-bit filter, for the `levels`
    /// known or else those of the λ of `lambda()`: the same texels.
    #[target_feature(enable = "avx2,avx512f,avx512bw,avx512vl")]
    #[inline]
    pub(crate) fn texels_by_avx512(
        &mut self,
        s: __m256,
        t: __m256,
        levels: Option<&Levels>,
        lambda: impl FnOnce() -> __m256,
    ) -> __m256i {
        let (index, w) = match levels {
            Some(levels) => (levels.index, levels.w),
            None => {
                let (near, far, blend) = choose_levels(self.mip, self.chain.len() - 1, lambda());
                match (uniform(near), uniform(far)) {
                    (Some(near), Some(far)) => ([near as usize, far as usize], blend_weight(blend)),
                    _ => return mixed_levels(self.chain, near, far, blend, self.wrap, [s, t]),
                }
            }
        };
        filter_levels(self, index, w, [s, t])
    }
}
