//! What the CPU has beyond the baseline x86-64 target (SSE2), detected once
//! at run time, and the one place where kernels compiled for more are
//! called: `SOFTGL_SIMD=baseline` keeps the baseline kernels whatever the
//! CPU has. The pictures are the same either way.

/// Installs the kernels the CPU can run; called when a context is made.
pub fn install() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        if baseline_only() {
            return;
        }
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            let spans = if avx2::has_avx512() {
                avx2::picker_avx512()
            } else {
                avx2::picker()
            };
            crate::pipeline::fragment::install_wide_spans(spans);
            crate::pipeline::texture::install_wide_trilinear(avx2::trilinear_kernel());
            crate::pipeline::vertex_batch::install_wide_lanes(avx2::batch_lanes());
        }
    });
}

/// Whether `SOFTGL_SIMD` asks for the baseline target's kernels only.
fn baseline_only() -> bool {
    std::env::var("SOFTGL_SIMD").is_ok_and(|v| v.trim().eq_ignore_ascii_case("baseline"))
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use crate::pipeline::fragment::{FragmentSetup, Span, SpanFn, Targets, WideSpanPicker};
    use crate::pipeline::fragment_avx2::{self, Avx2Entry};
    use crate::pipeline::light::MaterialProducts;
    use crate::pipeline::texture::{self, Trilinear, TrilinearFn};
    use crate::pipeline::transform::VertexSetup;
    use crate::pipeline::vertex_batch::{self, LanesFn, VertexBatch};
    use wide::f32x8;

    /// The AVX2 span functions. Only [`picker`] hands them out, and only
    /// `install` (and the tests) call it, after checking for AVX2.
    struct Checked;

    impl Avx2Entry for Checked {
        fn entry<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool, const TEXTURED: bool>() -> SpanFn {
            span::<SHADE, DEPTH, ZWRITE, TEXTURED>
        }
    }

    fn span<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool, const TEXTURED: bool>(
        t: &mut Targets<'_>,
        f: &FragmentSetup,
        s: &Span,
    ) {
        // SAFETY: this function is only reachable through `picker`, whose
        // callers first check that the CPU has AVX2.
        unsafe { fragment_avx2::span::<SHADE, DEPTH, ZWRITE, TEXTURED>(t, f, s) }
    }

    /// The AVX2 spans' picker; call only when the CPU has AVX2.
    pub(super) fn picker() -> WideSpanPicker {
        fragment_avx2::pick::<Checked>
    }

    /// Whether the CPU has the AVX-512 subsets the textured span takes
    /// (F, BW, VL), besides AVX2.
    pub(super) fn has_avx512() -> bool {
        std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512bw")
            && std::arch::is_x86_feature_detected!("avx512vl")
    }

    /// The AVX2 spans with the textured ones in AVX-512. Only
    /// [`picker_avx512`] hands them out, after [`has_avx512`].
    struct CheckedAvx512;

    impl Avx2Entry for CheckedAvx512 {
        fn entry<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool, const TEXTURED: bool>() -> SpanFn {
            if TEXTURED {
                textured_span_avx512::<SHADE, DEPTH, ZWRITE>
            } else {
                span::<SHADE, DEPTH, ZWRITE, false>
            }
        }
    }

    fn textured_span_avx512<const SHADE: u8, const DEPTH: u8, const ZWRITE: bool>(
        t: &mut Targets<'_>,
        f: &FragmentSetup,
        s: &Span,
    ) {
        // SAFETY: this function is only reachable through `picker_avx512`,
        // whose callers first check `has_avx512`.
        unsafe { fragment_avx2::textured_span_avx512::<SHADE, DEPTH, ZWRITE>(t, f, s) }
    }

    /// [`picker`] with the textured spans in AVX-512; call only when
    /// [`has_avx512`].
    pub(super) fn picker_avx512() -> WideSpanPicker {
        fragment_avx2::pick::<CheckedAvx512>
    }

    fn trilinear(args: &Trilinear<'_>) -> [f32x8; 4] {
        // SAFETY: only reachable through `trilinear_kernel`, whose callers
        // first check that the CPU has AVX2.
        unsafe { texture::avx2::fixed_trilinear(args) }
    }

    /// The AVX2 fixed-point trilinear filter; call only when the CPU has
    /// AVX2.
    pub(super) fn trilinear_kernel() -> TrilinearFn {
        trilinear
    }

    fn lanes(batch: &mut VertexBatch, setup: &VertexSetup, products: Option<&MaterialProducts>) {
        // SAFETY: only reachable through `batch_lanes`, whose callers first
        // check that the CPU has AVX2.
        unsafe { vertex_batch::lanes_avx2(batch, setup, products) }
    }

    /// The vertex batch's lanes in AVX2; call only when the CPU has AVX2.
    pub(super) fn batch_lanes() -> LanesFn {
        lanes
    }
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use crate::abi::gl::*;
    use crate::abi::types::GLenum;
    use crate::gl::clip_plane::UserPlanes;
    use crate::gl::lighting::Lighting;
    use crate::gl::texture::{BaseFormat, Target, TexImage, TextureObject};
    use crate::pipeline::Vertex;
    use crate::pipeline::fragment::{
        DepthTest, DrawTargets, FragmentSetup, Lerp, SharedTexture, Span, SpanInterpolation, Targets, WideSpanPicker,
        select_span_fn_with,
    };
    use crate::pipeline::options::{LightingMode, Quality, RenderOptions, Specular};
    use crate::pipeline::raster::ViewportMap;
    use crate::pipeline::texture::TextureStage;
    use crate::pipeline::transform::{CurrentAttribs, VertexSetup};
    use crate::pipeline::vertex_batch::{CAPACITY, VertexBatch};
    use glam::{Mat4, Quat, Vec3, Vec4};
    use wide::f32x8;

    /// A 2D RGBA texture of `size` texels with all its mipmaps, pseudo-random
    /// texels, trilinear (or `min`) filtering, 8-bit fixed point.
    fn mipmapped(size: [usize; 2], min: GLenum, wrap: [GLenum; 2], rng: &mut Rng) -> TextureStage {
        let mut o = TextureObject::default();
        let (mut n, mut level) = (size, 0);
        loop {
            let mut img = TexImage::filled(n[0], n[1], 4, BaseFormat::Rgba, 0, [0; 4]).unwrap();
            img.texels = std::sync::Arc::new((0..n[0] * n[1]).map(|_| rng.next().to_le_bytes()).collect());
            o.set_level(level, Some(img));
            if n == [1, 1] {
                break;
            }
            level += 1;
            n = n.map(|n| (n / 2).max(1));
        }
        o.params.min_filter = min;
        o.params.mag_filter = GL_LINEAR;
        o.params.wrap_s = wrap[0];
        o.params.wrap_t = wrap[1];
        let stage = TextureStage::new(Target::D2, &o, GL_MODULATE, glam::Vec4::ZERO, 0.0).unwrap();
        assert!(stage.samples_by_8());
        stage
    }

    #[test]
    fn avx2_trilinear_filters_the_baseline_texels() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this CPU: nothing to compare");
            return;
        }
        let kernel = super::avx2::trilinear_kernel();
        let mut rng = Rng(0x2545_f491);
        for min in [GL_LINEAR, GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR] {
            for size in [
                [256, 256],
                [16, 16],
                [12, 12],
                [64, 4],
                [5, 7],
                [1, 1],
                [2, 32],
                [40, 24],
                [20, 3],
            ] {
                for wrap in [
                    [GL_REPEAT, GL_REPEAT],
                    [GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE],
                    [GL_REPEAT, GL_CLAMP_TO_EDGE],
                    [GL_CLAMP_TO_EDGE, GL_REPEAT],
                ] {
                    let stage = mipmapped(size, min, wrap, &mut rng);
                    for round in 0..400u32 {
                        let coord = |rng: &mut Rng| -> [f32; 8] {
                            match round % 4 {
                                // Runs of neighbouring fragments, as spans have.
                                0 | 1 => {
                                    let (start, step) = (rng.range(-3.0, 3.0), rng.range(-0.2, 0.2));
                                    std::array::from_fn(|k| start + step * k as f32)
                                }
                                // Texel edges and centres, the wrap.
                                2 => std::array::from_fn(|_| {
                                    let n = size[0].max(size[1]) as f32;
                                    let i = (rng.next() % (2 * n as u32 + 3)) as f32 - 1.0;
                                    i * 0.5 / n + rng.range(-1e-4, 1e-4)
                                }),
                                // Anything, infinities and NaN included.
                                _ => std::array::from_fn(|_| match rng.next() % 8 {
                                    0 => f32::NAN,
                                    1 => f32::INFINITY,
                                    2 => -1e9,
                                    _ => rng.range(-100.0, 100.0),
                                }),
                            }
                        };
                        let (s, t) = if round % 8 >= 6 {
                            // Along a screen row where t is constant: the
                            // lanes read the same two rows of a level,
                            // their columns up to 3 texels of level 0 apart.
                            let step = rng.range(-3.0, 3.0) / size[0] as f32;
                            let start = rng.range(-2.0, 2.0);
                            (
                                std::array::from_fn(|k| start + step * k as f32),
                                [rng.range(-2.0, 2.0); 8],
                            )
                        } else {
                            (coord(&mut rng), coord(&mut rng))
                        };
                        let lambda: [f32; 8] = if round.is_multiple_of(2) {
                            [rng.range(-2.0, 10.0); 8]
                        } else {
                            std::array::from_fn(|_| rng.range(-2.0, 10.0))
                        };
                        let c = [f32x8::from(s), f32x8::from(t), f32x8::ZERO];
                        let want = stage
                            .sample8_with(c, &lambda, None)
                            .map(|v| v.to_array().map(f32::to_bits));
                        let got = stage
                            .sample8_with(c, &lambda, Some(kernel))
                            .map(|v| v.to_array().map(f32::to_bits));
                        assert_eq!(
                            got, want,
                            "{min:#x} {size:?} {wrap:?} round {round}: {s:?} {t:?} {lambda:?}"
                        );
                    }
                }
            }
        }
    }

    /// Runs of chunks sampled in turn as a span samples them (the rows of
    /// the last chunk's levels kept while t stays the same): t the same
    /// for a few chunks, then another; the levels the same or not from one
    /// chunk to the next. Each chunk's texels are the baseline's.
    #[test]
    fn avx2_trilinear_in_turn_filters_the_baseline_texels() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this CPU: nothing to compare");
            return;
        }
        let mut rng = Rng(0x3c6e_f372);
        for min in [GL_LINEAR, GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR] {
            for size in [[256, 256], [16, 16], [12, 12], [64, 4], [5, 7], [2, 32], [40, 24]] {
                for wrap in [
                    [GL_REPEAT, GL_REPEAT],
                    [GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE],
                    [GL_REPEAT, GL_CLAMP_TO_EDGE],
                    [GL_CLAMP_TO_EDGE, GL_REPEAT],
                ] {
                    let stage = mipmapped(size, min, wrap, &mut rng);
                    for _ in 0..40 {
                        let mut t = [rng.range(-2.0, 2.0); 8];
                        let chunks: Vec<([f32x8; 3], [f32; 8])> = (0..8)
                            .map(|_| {
                                match rng.next() % 4 {
                                    // Another t, all lanes alike or not.
                                    0 => t = [rng.range(-2.0, 2.0); 8],
                                    1 => t = std::array::from_fn(|_| rng.range(-2.0, 2.0)),
                                    _ => {}
                                }
                                let (start, step) = (rng.range(-3.0, 3.0), rng.range(-3.0, 3.0) / size[0] as f32);
                                let s: [f32; 8] = std::array::from_fn(|k| start + step * k as f32);
                                // Levels of detail of one level or two, the
                                // same for all lanes or not.
                                let lambda: [f32; 8] = match rng.next() % 4 {
                                    0 => std::array::from_fn(|_| rng.range(-2.0, 10.0)),
                                    1 => [rng.range(-2.0, 10.0); 8],
                                    _ => [(rng.next() % 8) as f32 + rng.pick(&[0.0, 0.25, 0.5]); 8],
                                };
                                ([f32x8::from(s), f32x8::from(t), f32x8::ZERO], lambda)
                            })
                            .collect();
                        let args: Vec<_> = chunks
                            .iter()
                            .map(|(c, lambda)| stage.trilinear_args(*c, lambda).expect("a trilinear stage"))
                            .collect();
                        // SAFETY: the CPU has AVX2 (checked above).
                        let got = unsafe { crate::pipeline::texture::avx2::fixed_trilinear_in_turn(&args) };
                        for (k, ((c, lambda), got)) in chunks.iter().zip(got).enumerate() {
                            let want = stage
                                .sample8_with(*c, lambda, None)
                                .map(|v| v.to_array().map(f32::to_bits));
                            assert_eq!(
                                got.map(|v| v.to_array().map(f32::to_bits)),
                                want,
                                "{min:#x} {size:?} {wrap:?} chunk {k}: {c:?} {lambda:?}"
                            );
                        }
                    }
                }
            }
        }
    }

    /// A xorshift generator: the same cases on every run.
    struct Rng(u32);

    impl Rng {
        fn next(&mut self) -> u32 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 17;
            self.0 ^= self.0 << 5;
            self.0
        }

        /// A float in [lo, hi).
        fn range(&mut self, lo: f32, hi: f32) -> f32 {
            lo + (hi - lo) * (self.next() >> 8) as f32 / (1 << 24) as f32
        }

        fn pick<T: Copy>(&mut self, items: &[T]) -> T {
            items[self.next() as usize % items.len()]
        }
    }

    #[test]
    fn avx2_spans_write_the_baseline_bytes() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this CPU: nothing to compare");
            return;
        }
        compare_random_spans(20_000, 0x9e37_79b9, &[]);
    }

    /// A 2D texture of `size` with all its mipmaps (pseudo-random texels of
    /// base format `base`), LINEAR magnification, minification `min`, the
    /// environment `env`, LOD bias `bias` and LOD range `lod`.
    fn textured_stage(
        size: [usize; 2],
        base: BaseFormat,
        (min, wrap, env): (GLenum, [GLenum; 2], GLenum),
        (bias, lod): (f32, [f32; 2]),
        rng: &mut Rng,
    ) -> TextureStage {
        let mut o = TextureObject::default();
        let (mut n, mut level) = (size, 0);
        loop {
            let mut img = TexImage::filled(n[0], n[1], 4, base, 0, [0; 4]).unwrap();
            img.texels = std::sync::Arc::new((0..n[0] * n[1]).map(|_| rng.next().to_le_bytes()).collect());
            o.set_level(level, Some(img));
            if n == [1, 1] {
                break;
            }
            level += 1;
            n = n.map(|n| (n / 2).max(1));
        }
        o.params.min_filter = min;
        o.params.mag_filter = GL_LINEAR;
        o.params.wrap_s = wrap[0];
        o.params.wrap_t = wrap[1];
        o.params.min_lod = lod[0];
        o.params.max_lod = lod[1];
        TextureStage::new(Target::D2, &o, env, glam::Vec4::ZERO, bias).unwrap()
    }

    #[test]
    fn avx2_textured_spans_write_the_baseline_bytes() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this CPU: nothing to compare");
            return;
        }
        compare_random_spans(12_000, 0x1b87_3593, &random_span_stages());
    }

    /// The textured spans in AVX-512 against the baseline, as
    /// [`avx2_textured_spans_write_the_baseline_bytes`] compares the AVX2
    /// ones.
    #[test]
    fn avx512_textured_spans_write_the_baseline_bytes() {
        if !super::avx2::has_avx512() {
            eprintln!("no AVX-512 (F, BW, VL) with AVX2 on this CPU: nothing to compare");
            return;
        }
        compare_random_spans_of(super::avx2::picker_avx512(), 12_000, 0x1b87_3593, &random_span_stages());
    }

    /// The textures of the random textured spans: every base format, both
    /// wrap modes, each LINEAR filter, REPLACE and MODULATE, sizes from 1×1
    /// to 256×256, a bias and LOD clamps.
    fn random_span_stages() -> [SharedTexture; 10] {
        let mut rng = Rng(0x7f4a_7c15);
        let all = (-1000.0, [-1000.0, 1000.0]);
        [
            (
                [256, 256],
                BaseFormat::Rgb,
                (GL_LINEAR_MIPMAP_LINEAR, [GL_REPEAT; 2], GL_MODULATE),
                all,
            ),
            (
                [64, 64],
                BaseFormat::Rgba,
                (GL_LINEAR_MIPMAP_LINEAR, [GL_REPEAT; 2], GL_REPLACE),
                all,
            ),
            (
                [16, 16],
                BaseFormat::Rgba,
                (GL_LINEAR_MIPMAP_NEAREST, [GL_CLAMP_TO_EDGE; 2], GL_MODULATE),
                all,
            ),
            (
                [12, 12],
                BaseFormat::Luminance,
                (GL_LINEAR_MIPMAP_LINEAR, [GL_REPEAT; 2], GL_MODULATE),
                all,
            ),
            (
                [5, 7],
                BaseFormat::Alpha,
                (GL_LINEAR_MIPMAP_LINEAR, [GL_REPEAT, GL_CLAMP_TO_EDGE], GL_MODULATE),
                all,
            ),
            (
                [64, 4],
                BaseFormat::LuminanceAlpha,
                (GL_LINEAR_MIPMAP_NEAREST, [GL_CLAMP_TO_EDGE, GL_REPEAT], GL_REPLACE),
                all,
            ),
            (
                [32, 32],
                BaseFormat::Intensity,
                (GL_LINEAR, [GL_REPEAT; 2], GL_MODULATE),
                all,
            ),
            (
                [1, 1],
                BaseFormat::Rgb,
                (GL_LINEAR_MIPMAP_LINEAR, [GL_REPEAT; 2], GL_REPLACE),
                all,
            ),
            // A bias and a LOD range (the clamped fast log2).
            (
                [32, 32],
                BaseFormat::Rgba,
                (GL_LINEAR_MIPMAP_LINEAR, [GL_REPEAT; 2], GL_MODULATE),
                (0.7, [0.5, 3.2]),
            ),
            (
                [32, 16],
                BaseFormat::Rgb,
                (GL_LINEAR_MIPMAP_NEAREST, [GL_REPEAT; 2], GL_MODULATE),
                (-1.3, [-2.0, 9.0]),
            ),
        ]
        .map(|(size, base, modes, lod)| {
            let stage = textured_stage(size, base, modes, lod, &mut rng);
            assert!(stage.fixed_linear_by_8(), "{size:?} {base:?} {modes:?}");
            SharedTexture(std::sync::Arc::from([stage]))
        })
    }

    /// Textured spans along which q does not change, as on screen-parallel
    /// quads (q the same on every row) and planes receding along the
    /// screen's y (q changing from row to row): the AVX2 span takes one
    /// level choice for the whole span or a run of its chunks where the
    /// bounds of the quads' ρ² allow, and λ per quad elsewhere. Long spans
    /// with texel steps from magnified to minified by several levels, so
    /// that λ lies near a weight's or a level's edge now and then, through
    /// every LINEAR filter the span takes, a bias and LOD clamps, both wrap
    /// modes; the bytes against the baseline's.
    #[test]
    fn avx2_textured_spans_of_constant_q_write_the_baseline_bytes() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this CPU: nothing to compare");
            return;
        }
        compare_spans_of_constant_q(super::avx2::picker());
    }

    /// [`avx2_textured_spans_of_constant_q_write_the_baseline_bytes`] for
    /// the textured spans in AVX-512.
    #[test]
    fn avx512_textured_spans_of_constant_q_write_the_baseline_bytes() {
        if !super::avx2::has_avx512() {
            eprintln!("no AVX-512 (F, BW, VL) with AVX2 on this CPU: nothing to compare");
            return;
        }
        compare_spans_of_constant_q(super::avx2::picker_avx512());
    }

    /// The spans of constant q of the tests above, drawn by `wide` and by
    /// the baseline.
    fn compare_spans_of_constant_q(wide: WideSpanPicker) {
        let mut rng = Rng(0x5bd1_e995);
        let all = (0.0, [-1000.0, 1000.0]);
        let stages = [
            (
                [256, 256],
                BaseFormat::Rgb,
                (GL_LINEAR_MIPMAP_LINEAR, [GL_REPEAT; 2], GL_MODULATE),
                all,
            ),
            (
                [64, 32],
                BaseFormat::Rgba,
                (GL_LINEAR_MIPMAP_LINEAR, [GL_CLAMP_TO_EDGE, GL_REPEAT], GL_REPLACE),
                (0.7, [0.5, 3.2]),
            ),
            (
                [128, 8],
                BaseFormat::Luminance,
                (GL_LINEAR_MIPMAP_LINEAR, [GL_REPEAT; 2], GL_MODULATE),
                (0.0, [1.25, 1000.0]),
            ),
            // The fast log2 by a bias; log2 itself (λ per quad).
            (
                [32, 32],
                BaseFormat::Rgba,
                (GL_LINEAR_MIPMAP_NEAREST, [GL_REPEAT; 2], GL_MODULATE),
                (-1.3, [-2.0, 9.0]),
            ),
            (
                [16, 16],
                BaseFormat::Rgba,
                (GL_LINEAR_MIPMAP_NEAREST, [GL_CLAMP_TO_EDGE; 2], GL_MODULATE),
                all,
            ),
            // No level of detail.
            ([32, 16], BaseFormat::Rgb, (GL_LINEAR, [GL_REPEAT; 2], GL_MODULATE), all),
        ]
        .map(|(size, base, modes, lod)| {
            let stage = textured_stage(size, base, modes, lod, &mut rng);
            assert!(stage.fixed_linear_by_8(), "{size:?} {base:?} {modes:?}");
            SharedTexture(std::sync::Arc::from([stage]))
        });
        const W: usize = 700;
        const H: usize = 2;
        for case in 0..3000u32 {
            let f = FragmentSetup {
                depth: None,
                color_mask: !0,
                targets: DrawTargets::Front,
                ops: None,
                texture: Some(stages[case as usize % stages.len()].clone()),
                stencil: None,
                logic_op: None,
                stipple: None,
                samples: None,
            };
            let x0 = rng.next() as usize % 40;
            let x1 = x0 + 1 + rng.next() as usize % (W - x0);
            let y = rng.next() as usize % H;
            let q = rng.range(0.2, 2.0) * if case % 7 == 3 { -1.0 } else { 1.0 };
            let mut s = Span {
                y,
                x0,
                x1,
                color: [(); 4].map(|_| Lerp {
                    start: rng.range(0.0, 255.0),
                    step: rng.range(-0.1, 0.1),
                }),
                flat: rng.next(),
                ..Span::default()
            };
            // Texels a pixel from a tenth to about 20 (λ from −3 to 4.5),
            // over texture coordinates from 0 (or anywhere) on.
            let texels = 0.1 * 200f32.powf(rng.range(0.0, 1.0));
            let per_pixel = |rng: &mut Rng| texels / 256.0 * q * rng.range(-1.0, 1.0);
            let t = &mut s.tex[0];
            for (l, dy) in t.iter_mut().zip(&mut s.tex_dy[0]).take(2) {
                let start = if rng.next().is_multiple_of(2) {
                    0.0
                } else {
                    rng.range(-50.0, 50.0) * q
                };
                *l = Lerp {
                    start,
                    step: per_pixel(&mut rng),
                };
                *dy = per_pixel(&mut rng);
            }
            t[2] = Lerp {
                start: q,
                step: if rng.next().is_multiple_of(2) { 0.0 } else { -0.0 },
            };
            match case % 3 {
                // Screen-parallel: t constant along the row, s along the
                // column, q everywhere.
                0 => {
                    t[1].step = 0.0;
                    s.tex_dy[0][0] = 0.0;
                }
                // Receding: q changes from row to row.
                1 => s.tex_dy[0][2] = q * rng.range(-0.01, 0.01),
                _ => {}
            }
            let shading = if case % 5 == 0 {
                SpanInterpolation::Flat
            } else {
                SpanInterpolation::Linear
            };
            let colors: Vec<u32> = (0..W * H).map(|_| rng.next()).collect();
            let run = |wide| {
                let mut color = colors.clone();
                let mut t = Targets {
                    width: W,
                    y0: 0,
                    color: &mut color,
                    color2: None,
                    depth: &mut [],
                    stencil: &mut [],
                };
                select_span_fn_with(&f, shading, false, wide)(&mut t, &f, &s);
                color
            };
            assert!(run(Some(wide)) == run(None), "case {case}: {f:?} {s:?}");
        }
    }

    /// Random spans drawn by the baseline and the AVX2 span functions, the
    /// colour and depth buffers compared bit for bit; textured by one of
    /// `textures` (random coordinates, q crossing zero now and then) when
    /// it is not empty.
    fn compare_random_spans(cases: u32, seed: u32, textures: &[SharedTexture]) {
        compare_random_spans_of(super::avx2::picker(), cases, seed, textures);
    }

    /// [`compare_random_spans`] with the span functions of `wide`.
    fn compare_random_spans_of(wide: WideSpanPicker, cases: u32, seed: u32, textures: &[SharedTexture]) {
        let mut rng = Rng(seed);
        const W: usize = 48;
        const H: usize = 3;
        let funcs = [
            GL_NEVER,
            GL_LESS,
            GL_EQUAL,
            GL_LEQUAL,
            GL_GREATER,
            GL_NOTEQUAL,
            GL_GEQUAL,
            GL_ALWAYS,
        ];
        let shadings = [
            SpanInterpolation::Flat,
            SpanInterpolation::Linear,
            SpanInterpolation::Perspective,
        ];
        let max = crate::framebuffer::DEPTH_MAX;
        for case in 0..cases {
            let depth = match rng.next() % 5 {
                0 => None,
                _ => {
                    let range = if rng.next().is_multiple_of(4) {
                        let a = rng.next() % (max + 1);
                        let b = rng.next() % (max + 1);
                        [a.min(b), a.max(b)]
                    } else {
                        [0, max]
                    };
                    Some(DepthTest {
                        func: rng.pick(&funcs),
                        write: !rng.next().is_multiple_of(3),
                        range,
                    })
                }
            };
            let f = FragmentSetup {
                depth,
                color_mask: rng.pick(&[!0, !0, 0, 0xff, 0x00ff_ff00, 0xff00_0000]),
                targets: DrawTargets::Front,
                ops: None,
                texture: (!textures.is_empty()).then(|| textures[rng.next() as usize % textures.len()].clone()),
                stencil: None,
                logic_op: None,
                stipple: None,
                samples: None,
            };
            let x0 = rng.next() as usize % W;
            let x1 = x0 + rng.next() as usize % (W - x0 + 1);
            let lerp = |rng: &mut Rng, lo: f32, hi: f32, step: f32| Lerp {
                start: rng.range(lo, hi),
                step: rng.range(-step, step),
            };
            let z_top = max as f32 * 1.01;
            let y = 1 + rng.next() as usize % (H - 1);
            let flat = rng.next();
            let mut s = Span {
                y,
                x0,
                x1,
                z: lerp(&mut rng, -0.01 * max as f32, z_top, 0.02 * max as f32),
                q: lerp(&mut rng, 0.2, 2.0, 0.05),
                color: [(); 4].map(|_| lerp(&mut rng, -40.0, 300.0, 20.0)),
                secondary: [(); 3].map(|_| lerp(&mut rng, -20.0, 100.0, 10.0)),
                flat,
                ..Span::default()
            };
            // Now and then q through zero: infinite and NaN colours.
            if case.is_multiple_of(16) {
                s.q = lerp(&mut rng, -0.1, 0.1, 0.05);
            }
            if !textures.is_empty() {
                // s and t over w from magnified to far minified, q (over w)
                // positive or now and then through zero, r anything.
                let step = rng.pick(&[0.002, 0.02, 0.2, 2.0]);
                let t = &mut s.tex[0];
                t[0] = lerp(&mut rng, -4.0, 4.0, step);
                t[1] = lerp(&mut rng, -4.0, 4.0, step);
                t[2] = if case.is_multiple_of(8) {
                    lerp(&mut rng, -0.1, 0.1, 0.05)
                } else {
                    lerp(&mut rng, 0.3, 2.0, 0.02)
                };
                t[3] = lerp(&mut rng, -2.0, 2.0, 0.1);
                s.tex_dy[0] = [(); 4].map(|_| rng.range(-step, step));
                // Now and then t and q that do not change along the span,
                // as on screen-aligned and receding planes: every chunk
                // reads the same rows.
                if case % 4 == 1 {
                    t[1].step = 0.0;
                    t[2].step = 0.0;
                }
                // Now and then coordinates (q too) exactly ±0 at a fragment
                // of the span, or all along it: the signs of the zeros
                // where λ's quad points are a row away.
                if case % 8 == 5 {
                    for l in s.tex[0].iter_mut() {
                        match rng.next() % 6 {
                            0 => *l = Lerp { start: 0.0, step: 0.0 },
                            1 => *l = Lerp { start: -0.0, step: 0.0 },
                            2 | 3 => l.start = -(l.step * (rng.next() % 8) as f32),
                            _ => {}
                        }
                    }
                }
                // Mostly r over w ±0 all along, as with 2D coordinates (λ
                // then leaves r out while q is neither 0 nor NaN).
                if !case.is_multiple_of(3) {
                    let mut zero = || if rng.next().is_multiple_of(2) { 0.0 } else { -0.0 };
                    s.tex[0][3] = Lerp {
                        start: zero(),
                        step: zero(),
                    };
                    s.tex_dy[0][3] = zero();
                }
            }
            let shading = rng.pick(&shadings);
            let secondary = rng.next().is_multiple_of(2);
            let two = rng.next().is_multiple_of(4);
            // Stored depths: integers, as spans write them, and the
            // clamped span's own values, so that EQUAL passes now and then.
            let stored: Vec<f32> = (0..W * H)
                .map(|i| match rng.next() % 3 {
                    0 => (rng.next() % (max + 1)) as f32,
                    1 => {
                        s.z.at(i as f32 % W as f32 - x0 as f32)
                            .round_ties_even()
                            .clamp(0.0, max as f32)
                    }
                    _ => max as f32,
                })
                .collect();
            let colors: Vec<u32> = (0..W * H).map(|_| rng.next()).collect();
            // `cut`: the planes end with the span (its last chunk is then
            // shaded through copies, not in place).
            let run = |wide, cut: bool| {
                let mut color = colors.clone();
                let mut color2 = colors.iter().map(|c| c.rotate_left(8)).collect::<Vec<_>>();
                let mut depth = stored.clone();
                let end = if cut { W * y + x1 } else { W * H };
                let mut t = Targets {
                    width: W,
                    y0: 1,
                    color: &mut color[W..end],
                    color2: two.then_some(&mut color2[W..end]),
                    depth: &mut depth[W..end],
                    stencil: &mut [],
                };
                select_span_fn_with(&f, shading, secondary, wide)(&mut t, &f, &s);
                (color, color2, depth.iter().map(|d| d.to_bits()).collect::<Vec<_>>())
            };
            let want = run(None, true);
            for (wide, cut) in [(None, false), (Some(wide), true), (Some(wide), false)] {
                let got = run(wide, cut);
                assert!(
                    got == want,
                    "case {case} (wide {}, cut {cut}): {f:?} {shading:?} secondary {secondary} two {two} {s:?}",
                    wide.is_some()
                );
            }
        }
    }

    /// Random batches of vertices through the baseline and the AVX2 lane
    /// code: every value the lanes compute and every vertex written have
    /// the same bits. Lit by 1–8 lights (directional or positional,
    /// attenuated or not, spots), local or infinite viewer, one face or
    /// two, separate specular, Blinn or Phong highlights, fast or exact
    /// powers, shininess 0 now and then, per-pixel shading, normals
    /// rescaled, normalised or neither; and unlit. As points now and then,
    /// and two batches in a row on one batch (its powers remembered).
    #[test]
    fn avx2_batch_lanes_compute_the_baseline_bits() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this CPU: nothing to compare");
            return;
        }
        let wide = super::avx2::batch_lanes();
        let mut rng = Rng(0x5851_f42d);
        for case in 0..2500u32 {
            let (lighting, options) = random_lighting(&mut rng, !case.is_multiple_of(5));
            let setup = random_vertex_setup(&mut rng, &lighting, &options);
            let points = rng.next().is_multiple_of(4);
            let count = 4 + rng.next() as usize % 125;
            let mut vertices: Vec<(Vec4, CurrentAttribs)> = Vec::new();
            for _ in 0..count {
                // A third are vertices again, as meshes of triangles send them.
                if !vertices.is_empty() && rng.next().is_multiple_of(3) {
                    let again = vertices[rng.next() as usize % vertices.len()];
                    vertices.push(again);
                    continue;
                }
                let w = rng.pick(&[1.0, 1.0, 1.0, 0.0, -0.5, 2.0, 1e-30]);
                let object = Vec4::new(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), w);
                let normal = match rng.next() % 8 {
                    0 => Vec3::ZERO,
                    1 => Vec3::new(rng.range(-50.0, 50.0), 0.0, rng.range(-1.0, 1.0)),
                    _ => Vec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)),
                };
                let color = if rng.next().is_multiple_of(50) {
                    Vec4::new(f32::NAN, 0.5, -0.0, 2.0)
                } else {
                    Vec4::new(
                        rng.range(-0.5, 1.5),
                        rng.range(-0.5, 1.5),
                        rng.range(-0.5, 1.5),
                        rng.range(0.0, 1.0),
                    )
                };
                let current = CurrentAttribs {
                    color,
                    normal,
                    ..CurrentAttribs::default()
                };
                vertices.push((object, current));
            }
            let split = rng.next() as usize % vertices.len();
            let run = |wide| {
                let mut batch = VertexBatch::new();
                let mut seen = Vec::new();
                for part in [&vertices[..split], &vertices[split..]] {
                    for chunk in part.chunks(CAPACITY) {
                        batch.start(&setup, points);
                        for (object, current) in chunk {
                            batch.push(*object, current, None);
                        }
                        batch.process_with(&setup, &lighting, None, wide);
                        seen.push(format!("{:?}", batch.lane_bits()));
                        seen.push(format!(
                            "{} {}",
                            batch.points_outside(false),
                            batch.points_outside(true)
                        ));
                        for i in 0..batch.len() {
                            let mut v = Vertex::default();
                            batch.write(&setup, &lighting, None, i, &mut v);
                            seen.push(format!("{v:?}"));
                        }
                        batch.finish();
                    }
                }
                seen
            };
            let want = run(None);
            let got = run(Some(wide));
            if let Some(i) = (0..want.len()).find(|&i| want.get(i) != got.get(i)) {
                panic!(
                    "case {case} ({} vertices, points {points}): {:?}\nwant {}\ngot  {}",
                    vertices.len(),
                    setup.lighting,
                    want[i],
                    got[i]
                );
            }
            assert_eq!(got.len(), want.len());
        }
    }

    /// Lights and materials at random (lit or not), and the options.
    fn random_lighting(rng: &mut Rng, lit: bool) -> (Lighting, RenderOptions) {
        let mut l = Lighting {
            enabled: lit,
            normalize: rng.next().is_multiple_of(3),
            rescale_normal: rng.next().is_multiple_of(3),
            ..Lighting::default()
        };
        let color = |rng: &mut Rng| {
            Vec4::new(
                rng.range(0.0, 1.0),
                rng.range(0.0, 1.0),
                rng.range(0.0, 1.0),
                rng.range(0.0, 1.0),
            )
        };
        l.model.ambient = color(rng);
        l.model.local_viewer = rng.next().is_multiple_of(2);
        l.model.two_side = rng.next().is_multiple_of(2);
        l.model.separate_specular = rng.next().is_multiple_of(2);
        let count = 1 + rng.next() as usize % 8;
        for light in l.lights.iter_mut().take(count) {
            light.enabled = true;
            light.ambient = color(rng);
            light.diffuse = color(rng);
            light.specular = if rng.next().is_multiple_of(5) {
                Vec4::ZERO
            } else {
                color(rng)
            };
            light.position = Vec4::new(
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
                rng.range(-1.0, 4.0),
                rng.pick(&[0.0, 1.0]),
            );
            if rng.next().is_multiple_of(2) {
                light.spot_cutoff = rng.range(5.0, 90.0);
                light.spot_direction = Vec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
                let any = rng.range(0.0, 128.0);
                light.spot_exponent = rng.pick(&[0.0, 1.0, 7.5, 40.0, 128.0, any]);
            }
            if rng.next().is_multiple_of(2) {
                light.attenuation = [rng.range(0.0, 2.0), rng.range(0.0, 1.0), rng.range(0.0, 0.5)];
            }
        }
        for m in &mut l.material {
            m.ambient = color(rng);
            m.diffuse = color(rng);
            m.specular = if rng.next().is_multiple_of(6) {
                Vec4::ZERO
            } else {
                color(rng)
            };
            m.emission = color(rng) * 0.3;
            let any = rng.range(0.0, 128.0);
            m.shininess = rng.pick(&[0.0, 1.0, 10.0, 64.5, 128.0, any]);
        }
        let options = RenderOptions {
            quality: rng.pick(&[Quality::Conformant, Quality::Fast]),
            shading: rng.pick(&[LightingMode::Gouraud, LightingMode::Phong]),
            specular: rng.pick(&[Specular::Blinn, Specular::Phong]),
        };
        (l, options)
    }

    /// A modelview of scales (uniform or not), a rotation and a step back,
    /// a perspective or orthographic projection, a viewport and a guard
    /// band at random.
    fn random_vertex_setup(rng: &mut Rng, lighting: &Lighting, options: &RenderOptions) -> VertexSetup {
        let scale = if rng.next().is_multiple_of(2) {
            Vec3::splat(rng.range(0.3, 3.0))
        } else {
            Vec3::new(rng.range(0.3, 3.0), rng.range(0.3, 3.0), rng.range(0.3, 3.0))
        };
        let axis = Vec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(0.1, 1.0)).normalize();
        let rotation = Quat::from_axis_angle(axis, rng.range(-3.0, 3.0));
        let step = Vec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), -rng.range(1.0, 8.0));
        let modelview = Mat4::from_scale_rotation_translation(scale, rotation, step);
        // glOrtho's and glFrustum's matrices (column by column).
        let (near, far) = (rng.range(0.1, 2.0), rng.range(5.0, 50.0));
        let projection = if rng.next().is_multiple_of(3) {
            let (sx, sy, d) = (rng.range(0.2, 1.0), rng.range(0.2, 1.0), far - near);
            Mat4::from_cols_array(&[
                sx,
                0.0,
                0.0,
                0.0,
                0.0,
                sy,
                0.0,
                0.0,
                0.0,
                0.0,
                -2.0 / d,
                0.0,
                0.0,
                0.0,
                -(far + near) / d,
                1.0,
            ])
        } else {
            let (fx, fy, d) = (rng.range(0.5, 3.0), rng.range(0.5, 3.0), near - far);
            Mat4::from_cols_array(&[
                fx,
                0.0,
                0.0,
                0.0,
                0.0,
                fy,
                0.0,
                0.0,
                0.0,
                0.0,
                (far + near) / d,
                -1.0,
                0.0,
                0.0,
                2.0 * far * near / d,
                0.0,
            ])
        };
        let viewport = ViewportMap {
            ox: rng.range(0.0, 200.0),
            oy: rng.range(0.0, 200.0),
            sx: rng.range(1.0, 200.0),
            sy: rng.range(1.0, 200.0),
            oz: 0.5,
            sz: rng.range(0.0, 0.5),
        };
        let guard = (rng.range(1.0, 8.0), rng.range(1.0, 8.0));
        VertexSetup::new(
            &modelview,
            &projection,
            lighting,
            viewport,
            guard,
            UserPlanes::default(),
            options,
        )
    }
}
