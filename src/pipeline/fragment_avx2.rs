//! The fused span of [`super::fragment`] (no fog, alpha test or blending;
//! no stencil, logic op, stipple or query; untextured, or one unit whose
//! stage is [`TextureStage::fixed_linear_by_8`]) in AVX2: eight lanes per
//! instruction where the baseline x86-64 target (SSE2) needs two.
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
    self, DEPTH_LEQUAL, DEPTH_LESS, DEPTH_OFF, DEPTH_OTHER, DepthTest, FragmentSetup, LANES, Lerp, PERSPECTIVE,
    SECONDARY, SMOOTH, Span, SpanFn, Targets, for_each_chunk,
};
use super::texture::TextureStage;
use super::texture::avx2::{self as sampler, Levels, SpanSampler};
use super::texture::span_lod::SpanRho;
use crate::abi::gl::*;
use crate::abi::types::GLenum;

/// Hands out the AVX2 span of one state as a safe span function. Only the
/// FFI layer implements it, after checking that the CPU has AVX2.
pub trait Avx2Entry {
    fn entry<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool, const TEXTURED: bool>() -> SpanFn;
}

/// The AVX2 span function for a shading (`SMOOTH` … flags) and a depth
/// mode, as [`super::fragment::select_span_fn`] names them, textured by
/// one unit or not.
pub fn pick<E: Avx2Entry>(shade: u8, depth: u8, write: bool, textured: bool) -> SpanFn {
    macro_rules! by_depth {
        ($shade:expr, $tex:expr) => {
            match (depth, write) {
                (DEPTH_OFF, _) => E::entry::<{ $shade }, DEPTH_OFF, false, $tex>(),
                (DEPTH_LESS, true) => E::entry::<{ $shade }, DEPTH_LESS, true, $tex>(),
                (DEPTH_LESS, false) => E::entry::<{ $shade }, DEPTH_LESS, false, $tex>(),
                (DEPTH_LEQUAL, true) => E::entry::<{ $shade }, DEPTH_LEQUAL, true, $tex>(),
                (DEPTH_LEQUAL, false) => E::entry::<{ $shade }, DEPTH_LEQUAL, false, $tex>(),
                (_, true) => E::entry::<{ $shade }, DEPTH_OTHER, true, $tex>(),
                (_, false) => E::entry::<{ $shade }, DEPTH_OTHER, false, $tex>(),
            }
        };
    }
    macro_rules! by_shade {
        ($tex:expr) => {
            match shade {
                0 => by_depth!(0, $tex),
                SMOOTH => by_depth!(SMOOTH, $tex),
                x if x == SMOOTH | SECONDARY => by_depth!(SMOOTH | SECONDARY, $tex),
                x if x == SMOOTH | PERSPECTIVE => by_depth!(SMOOTH | PERSPECTIVE, $tex),
                _ => by_depth!(SMOOTH | PERSPECTIVE | SECONDARY, $tex),
            }
        };
    }
    if textured { by_shade!(true) } else { by_shade!(false) }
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
struct SpanConsts<'a> {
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
    /// The textured span's unit.
    tex: Option<TexConsts<'a>>,
}

impl SpanConsts<'_> {
    #[target_feature(enable = "avx2")]
    fn new(s: &Span, test: &DepthTest, mask: u32) -> SpanConsts<'static> {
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
            tex: None,
        }
    }
}

/// What a textured span's chunks share of its one unit (slot 0).
struct TexConsts<'a> {
    stage: &'a TextureStage,
    /// s, t, q, r over w along the span.
    l: [Lerp8; 4],
    /// The row steps times the rows (relative to the span's) the
    /// coordinates are taken at, each `dy * d` as the baseline's
    /// `coords8` splats it: d = 0 (the fragment's own row), 1, and for
    /// the quad's rows −(y mod 2) and 1 − (y mod 2).
    own: [__m256; 4],
    above: [__m256; 4],
    quad_lower: [__m256; 4],
    quad_upper: [__m256; 4],
    /// The span's first column.
    x0: __m256,
    odd_row: bool,
    /// The texture's size, splat for the level of detail.
    size: [__m256; 3],
    /// A texture with no r extent whose r over w is ±0 all over the span
    /// (as with 2D texture coordinates): r over q is then ±0 wherever q
    /// is neither 0 nor NaN, so λ needs no r.
    flat_r: bool,
    /// Where q is the same all along the span (and λ leaves r out): the
    /// bounds of the quads' ρ² over runs of the span.
    rho: Option<SpanRho>,
    /// The span's length.
    len: f32,
}

/// Pixels a run of chunks takes one level choice for when the whole
/// span's quads do not share one.
const RUN: f32 = 64.0;

/// A textured span's sampler and the levels known for its chunks up to
/// `until` (pixels into the span).
struct Sampling<'a> {
    smp: SpanSampler<'a>,
    until: f32,
    levels: Option<Levels>,
}

impl TexConsts<'_> {
    #[target_feature(enable = "avx2")]
    fn new<'a>(stage: &'a TextureStage, s: &Span) -> TexConsts<'a> {
        let (l, dy) = (&s.tex[0], &s.tex_dy[0]);
        let size = stage.size();
        let flat_r = size[2] == 0.0 && l[3].start == 0.0 && l[3].step == 0.0 && dy[3] == 0.0;
        let row_in_quad = (s.y & 1) as f32;
        let times = |d: f32| {
            [
                _mm256_set1_ps(dy[0] * d),
                _mm256_set1_ps(dy[1] * d),
                _mm256_set1_ps(dy[2] * d),
                _mm256_set1_ps(dy[3] * d),
            ]
        };
        TexConsts {
            stage,
            l: [
                Lerp8::new(&l[0]),
                Lerp8::new(&l[1]),
                Lerp8::new(&l[2]),
                Lerp8::new(&l[3]),
            ],
            own: times(0.0),
            above: times(1.0),
            quad_lower: times(-row_in_quad),
            quad_upper: times(1.0 - row_in_quad),
            x0: _mm256_set1_ps(s.x0 as f32),
            odd_row: s.y & 1 == 1,
            size: size.map(|n| _mm256_set1_ps(n)),
            flat_r,
            rho: if flat_r && stage.needs_lod() {
                SpanRho::new(l, dy, s.y & 1 == 1, [size[0], size[1]], s.x1 - s.x0)
            } else {
                None
            },
            len: (s.x1 - s.x0) as f32,
        }
    }

    /// The levels every quad of the chunk `base` pixels into the span
    /// chooses, when they are known to be one choice: without a level of
    /// detail for the whole span (λ = 0), else where the bounds of ρ² over
    /// the span, or over the run of [`RUN`] pixels from the chunk on, give
    /// one choice. The chunks of a run compute λ themselves otherwise.
    #[target_feature(enable = "avx2")]
    #[inline(never)]
    fn known_levels(&self, state: &mut Sampling<'_>, base: f32) -> Option<Levels> {
        let Some(rho) = &self.rho else {
            state.until = f32::INFINITY;
            state.levels = if self.stage.needs_lod() {
                None
            } else {
                state.smp.levels_between([0.0; 2])
            };
            return state.levels;
        };
        // A quad's points lie within a column of its fragments: the
        // fragments `from..to` have theirs in `from − 1..=to`.
        let levels_over = |from: f32, to: f32| {
            let [lo, hi] = rho.rho2_bounds(f64::from(from) - 1.0, f64::from(to.min(self.len)))?;
            state.smp.levels_of_rho2(self.stage, [lo, hi])
        };
        if base == 0.0
            && let Some(levels) = levels_over(0.0, self.len)
        {
            state.until = f32::INFINITY;
            state.levels = Some(levels);
            return state.levels;
        }
        state.until = base + RUN;
        state.levels = levels_over(base, base + RUN);
        state.levels
    }

    /// Coordinate `k` at lanes `dx`, offset by `off` rows.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn at(&self, k: usize, dx: __m256, off: &[__m256; 4]) -> __m256 {
        _mm256_add_ps(self.l[k].at(dx), off[k])
    }

    /// (s, t, r) divided by q at lanes `dx`, `off` rows away (the
    /// baseline's `coords8`); without `R`, r is left at 0 and the lanes
    /// where q is 0 or NaN are added to `bad_q`.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn coords<const R: bool>(&self, dx: __m256, off: &[__m256; 4], bad_q: &mut __m256) -> [__m256; 3] {
        let q = self.at(2, dx, off);
        let r = if R {
            _mm256_div_ps(self.at(3, dx, off), q)
        } else {
            *bad_q = _mm256_or_ps(*bad_q, _mm256_cmp_ps::<_CMP_EQ_UQ>(q, _mm256_setzero_ps()));
            _mm256_setzero_ps()
        };
        [
            _mm256_div_ps(self.at(0, dx, off), q),
            _mm256_div_ps(self.at(1, dx, off), q),
            r,
        ]
    }

    /// Whether, on an even row, the quad's lower points (`dy * −0` away)
    /// are the chunk's own coordinates (`dy * 0` away): they are unless a
    /// coordinate or q before the offset is ±0, where the two zeros' signs
    /// could give sums of other signs (and ±∞ after the division). r is
    /// looked at only with `R` (without, λ does not take it).
    #[target_feature(enable = "avx2")]
    #[inline]
    fn own_is_lower<const R: bool>(&self, lane: __m256) -> bool {
        let zero = _mm256_setzero_ps();
        let is_zero = |k: usize| _mm256_cmp_ps::<_CMP_EQ_OQ>(self.l[k].at(lane), zero);
        let mut any = _mm256_or_ps(_mm256_or_ps(is_zero(0), is_zero(1)), is_zero(2));
        if R {
            any = _mm256_or_ps(any, is_zero(3));
        }
        _mm256_movemask_ps(any) == 0
    }

    /// Each lane's level of detail, shared by 2×2 quads (the baseline's
    /// `quad_lambdas8`); `st` and `q` are the chunk's own coordinates.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn quad_lambdas(&self, lane: __m256, st: [__m256; 2], q: __m256) -> __m256 {
        if !self.stage.needs_lod() {
            return _mm256_setzero_ps();
        }
        // Without r where r over q is ±0 at every point (q neither 0 nor
        // NaN): the same λ (`sampler::rho_squared`).
        if self.flat_r
            && let Some(lambda) = self.quad_lambdas_with::<false>(lane, st, q)
        {
            return lambda;
        }
        self.quad_lambdas_with::<true>(lane, st, q)
            .unwrap_or_else(|| _mm256_setzero_ps())
    }

    /// [`Self::quad_lambdas`] with r (`R`) or without: then `None` where
    /// q is 0 or NaN at a point.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn quad_lambdas_with<const R: bool>(&self, lane: __m256, st: [__m256; 2], q: __m256) -> Option<__m256> {
        let one = _mm256_set1_ps(1.0);
        let zero = _mm256_setzero_ps();
        let mut bad_q = if R { zero } else { _mm256_cmp_ps::<_CMP_EQ_UQ>(q, zero) };
        // The quad's left column, relative to the span's start.
        let odd = _mm256_and_si256(_mm256_cvttps_epi32(_mm256_add_ps(self.x0, lane)), _mm256_set1_epi32(1));
        let left = _mm256_sub_ps(lane, _mm256_cvtepi32_ps(odd));
        let right = _mm256_add_ps(left, one);
        // Lanes (0, 0, 2, 2 …) and (1, 1, 3, 3 …): when the chunk's lanes
        // pair into whole quads, the upper points are lanes of one row.
        let paired = _mm256_and_ps(
            _mm256_cmp_ps::<_CMP_EQ_OQ>(left, _mm256_moveldup_ps(lane)),
            _mm256_cmp_ps::<_CMP_EQ_OQ>(right, _mm256_movehdup_ps(lane)),
        );
        let (py, p0, px) = if _mm256_movemask_ps(paired) == 0xff {
            let r = if R {
                _mm256_div_ps(self.at(3, lane, &self.own), q)
            } else {
                zero
            };
            let own = [st[0], st[1], r];
            let (lower, upper) = if self.odd_row {
                // The quad's upper row is this one: `quad_upper` is
                // `dy * 0`, `own` itself.
                (self.coords::<R>(lane, &self.quad_lower, &mut bad_q), own)
            } else if self.own_is_lower::<R>(lane) {
                (own, self.coords::<R>(lane, &self.above, &mut bad_q))
            } else {
                (
                    self.coords::<R>(lane, &self.quad_lower, &mut bad_q),
                    self.coords::<R>(lane, &self.above, &mut bad_q),
                )
            };
            let left_of = |v: [__m256; 3]| v.map(|v| _mm256_moveldup_ps(v));
            let right_of = |v: [__m256; 3]| v.map(|v| _mm256_movehdup_ps(v));
            (left_of(lower), left_of(upper), right_of(upper))
        } else {
            (
                self.coords::<R>(left, &self.quad_lower, &mut bad_q),
                self.coords::<R>(left, &self.quad_upper, &mut bad_q),
                self.coords::<R>(right, &self.quad_upper, &mut bad_q),
            )
        };
        if !R && _mm256_movemask_ps(bad_q) != 0 {
            return None;
        }
        let d = |a: [__m256; 3]| {
            [
                _mm256_sub_ps(a[0], p0[0]),
                _mm256_sub_ps(a[1], p0[1]),
                _mm256_sub_ps(a[2], p0[2]),
            ]
        };
        let rho2 = sampler::rho_squared::<R>(d(px), d(py), &self.size);
        Some(sampler::lambda(self.stage, rho2))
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

/// `v` clamped to [0, 255], NaN kept (the baseline's `clamp_keep_nan`):
/// maxps and minps return their second operand for NaN.
#[target_feature(enable = "avx2")]
#[inline]
fn clamp_keep_nan(v: __m256) -> __m256 {
    _mm256_min_ps(_mm256_set1_ps(255.0), _mm256_max_ps(_mm256_setzero_ps(), v))
}

/// A textured chunk's primary colour, unrounded and clamped, and its
/// secondary colour (zero without one), lane by lane.
#[target_feature(enable = "avx2")]
#[inline]
fn chunk_colours<const SHADE: u8>(k: &SpanConsts<'_>, lane: __m256) -> ([__m256; 4], [__m256; 3]) {
    let zero = _mm256_setzero_ps();
    let mut primary = [zero; 4];
    let mut secondary = [zero; 3];
    if SHADE & SMOOTH == 0 {
        let b = (_mm256_cvtsi256_si32(k.flat) as u32).to_le_bytes();
        for (p, b) in primary.iter_mut().zip(b) {
            *p = _mm256_set1_ps(f32::from(b));
        }
    } else {
        // Without perspective the baseline multiplies by 1: the same value.
        let inv_q = if SHADE & PERSPECTIVE != 0 {
            _mm256_div_ps(_mm256_set1_ps(1.0), k.q.at(lane))
        } else {
            _mm256_set1_ps(1.0)
        };
        let times_inv_q = |v: __m256| {
            if SHADE & PERSPECTIVE != 0 {
                _mm256_mul_ps(v, inv_q)
            } else {
                v
            }
        };
        for (p, l) in primary.iter_mut().zip(&k.color) {
            *p = times_inv_q(l.at(lane));
        }
        if SHADE & SECONDARY != 0 {
            for (p, l) in secondary.iter_mut().zip(&k.secondary) {
                *p = times_inv_q(l.at(lane));
            }
        }
    }
    let cf = [
        clamp_keep_nan(primary[0]),
        clamp_keep_nan(primary[1]),
        clamp_keep_nan(primary[2]),
        clamp_keep_nan(primary[3]),
    ];
    (cf, secondary)
}

/// A chunk's texture coordinates: q, and s/q and t/q.
#[target_feature(enable = "avx2")]
#[inline]
fn chunk_coords(x: &TexConsts<'_>, lane: __m256) -> (__m256, [__m256; 2]) {
    let q = x.at(2, lane, &x.own);
    let st = [
        _mm256_div_ps(x.at(0, lane, &x.own), q),
        _mm256_div_ps(x.at(1, lane, &x.own), q),
    ];
    (q, st)
}

/// The combined colour `c` with the secondary colour added, packed.
#[target_feature(enable = "avx2")]
#[inline]
fn chunk_bytes<const SHADE: u8>(c: [__m256; 4], secondary: [__m256; 3]) -> __m256i {
    let (zero, max) = (_mm256_setzero_ps(), _mm256_set1_ps(255.0));
    let bytes = [0, 1, 2, 3].map(|ch| {
        let mut v = c[ch];
        // The baseline adds 0 without a secondary colour: no change
        // that the clamp below does not undo (−0, NaN).
        if SHADE & SECONDARY != 0 && ch < 3 {
            v = _mm256_add_ps(v, secondary[ch]);
            v = _mm256_min_ps(v, max);
        }
        // maxps returns its second operand for NaN: 0, as the baseline.
        // Without a secondary colour the environment's values are at
        // most 255 already (or NaN).
        _mm256_cvtps_epi32(_mm256_max_ps(v, zero))
    });
    sampler::pack_bytes(bytes)
}

/// The packed colours of a textured chunk (the baseline's
/// `textured_chunk` for one unit sampled and combined by eights): the
/// primary colour unrounded, the texture environment, then the secondary
/// colour added.
#[target_feature(enable = "avx2")]
#[inline(never)]
fn textured<const SHADE: u8>(
    k: &SpanConsts<'_>,
    x: &TexConsts<'_>,
    state: &mut Sampling<'_>,
    base: f32,
    lane: __m256,
) -> __m256i {
    let (cf, secondary) = chunk_colours::<SHADE>(k, lane);
    let (q, st) = chunk_coords(x, lane);
    // The levels of the chunk's run, else from λ per quad.
    let known = if base < state.until {
        state.levels
    } else {
        x.known_levels(state, base)
    };
    let levels = known.ok_or_else(|| x.quad_lambdas(lane, st, q));
    let texels = state.smp.texels_by(st[0], st[1], levels);
    chunk_bytes::<SHADE>(state.smp.combine(cf, texels), secondary)
}

/// [`textured`] with AVX-512 (F, BW, VL): the texels filtered in 512-bit
/// vectors ([`SpanSampler::texels_by_avx512`]); the same values.
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vl")]
#[inline(never)]
fn textured_avx512<const SHADE: u8>(
    k: &SpanConsts<'_>,
    x: &TexConsts<'_>,
    state: &mut Sampling<'_>,
    base: f32,
    lane: __m256,
) -> __m256i {
    let (cf, secondary) = chunk_colours::<SHADE>(k, lane);
    let (q, st) = chunk_coords(x, lane);
    if base >= state.until {
        x.known_levels(state, base);
    }
    // The run's levels read where they are kept: a 64-byte copy of them
    // into a `Result` would be one load of values just stored by narrower
    // stores, which waits for them.
    let levels = state.levels.as_ref();
    let texels = state
        .smp
        .texels_by_avx512(st[0], st[1], levels, || x.quad_lambdas(lane, st, q));
    chunk_bytes::<SHADE>(state.smp.combine(cf, texels), secondary)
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
fn chunk<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool, const TEXTURED: bool>(
    k: &SpanConsts<'_>,
    smp: Option<&mut Sampling<'_>>,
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
    // Textured spans pass their sampler; untextured ones none.
    let c = match (&k.tex, smp) {
        (Some(x), Some(smp)) if TEXTURED => textured::<SHADE>(k, x, smp, base, lane),
        _ => shade::<SHADE>(k, lane),
    };
    let write = _mm256_and_si256(pass, k.mask);
    *color = cast(select_bits(c, cast(*color), write));
    if let Some(c2) = color2 {
        *c2 = cast(select_bits(c, cast(*c2), write));
    }
}

/// The span, as the baseline's `span` runs it with no post-shading
/// operations; `TEXTURED`: through the setup's one texture unit.
///
/// # Safety
///
/// The CPU must have AVX2 (the call is `unsafe` outside AVX2 code).
#[target_feature(enable = "avx2")]
pub fn span<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool, const TEXTURED: bool>(
    t: &mut Targets<'_>,
    f: &FragmentSetup,
    s: &Span,
) {
    let test = f.depth.unwrap_or(DepthTest::NONE);
    let mut k = SpanConsts::new(s, &test, f.color_mask);
    if !TEXTURED {
        return for_each_chunk::<DEPTH>(t, s, |x, valid, c, c2, d| {
            chunk::<SHADE, DEPTH, ZWRITE, false>(&k, None, x, cast(valid), c, c2, d)
        });
    }
    let Some(mut state) = sampling(&mut k, f, s) else {
        return fragment::span::<SHADE, DEPTH, ZWRITE, false>(t, f, s);
    };
    for_each_chunk::<DEPTH>(t, s, |x, valid, c, c2, d| {
        chunk::<SHADE, DEPTH, ZWRITE, TEXTURED>(&k, Some(&mut state), x, cast(valid), c, c2, d)
    });
}

/// The sampling of a textured span's one unit, its constants set in `k`;
/// `None` where the span does not take the unit's stage (the baseline's
/// span draws it then). The sampler keeps the textured chunks' rows from
/// chunk to chunk of the span (made only here: untextured spans do not
/// pay for it).
#[target_feature(enable = "avx2")]
#[inline]
fn sampling<'a>(k: &mut SpanConsts<'a>, f: &'a FragmentSetup, s: &Span) -> Option<Sampling<'a>> {
    let stage = match f.texture.as_ref().map(|t| &*t.0) {
        Some([stage]) => stage,
        // Not a state `pick` is asked for with a texture.
        _ => return None,
    };
    let smp = SpanSampler::new(stage)?;
    k.tex = Some(TexConsts::new(stage, s));
    Some(Sampling {
        smp,
        until: 0.0,
        levels: None,
    })
}

/// A textured [`span`] with AVX-512: its chunks' texels filtered in
/// 512-bit vectors ([`textured_avx512`]), the rest as in AVX2 (compiled
/// with AVX-512 enabled); the same bytes.
///
/// # Safety
///
/// The CPU must have AVX2 and AVX-512 F, BW and VL (the call is `unsafe`
/// outside such code).
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vl")]
pub fn textured_span_avx512<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool>(
    t: &mut Targets<'_>,
    f: &FragmentSetup,
    s: &Span,
) {
    let test = f.depth.unwrap_or(DepthTest::NONE);
    let mut k = SpanConsts::new(s, &test, f.color_mask);
    let Some(mut state) = sampling(&mut k, f, s) else {
        return fragment::span::<SHADE, DEPTH, ZWRITE, false>(t, f, s);
    };
    for_each_chunk::<DEPTH>(t, s, |x, valid, color, color2, depth| {
        // `chunk` with the textured colour of `textured_avx512`.
        let offsets = _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0);
        let lane = _mm256_add_ps(_mm256_set1_ps(x), offsets);
        let pass = depth_test::<DEPTH, ZWRITE>(&k, lane, cast(valid), depth);
        if DEPTH != DEPTH_OFF && _mm256_testz_si256(pass, pass) != 0 {
            return;
        }
        if _mm256_testz_si256(k.mask, k.mask) != 0 {
            return;
        }
        let Some(tex) = &k.tex else { return };
        let c = textured_avx512::<SHADE>(&k, tex, &mut state, x, lane);
        let write = _mm256_and_si256(pass, k.mask);
        *color = cast(select_bits(c, cast(*color), write));
        if let Some(c2) = color2 {
            *c2 = cast(select_bits(c, cast(*c2), write));
        }
    });
}
