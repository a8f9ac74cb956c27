//! The batch's lighting on meshes sent as separate triangles: every
//! vertex comes again for each triangle around it, so the batch takes the
//! powers of the lighting equation (specular highlights, spot cones) it
//! computed for the vertex before from its memo instead of computing them
//! again. The pictures and the feedback values must be those of the scalar
//! front end, which computes every power: with lights that differ only in
//! their spot exponent (the same bases, other exponents), both faces lit
//! with other shininesses, shininess 0, separate specular, local viewers.

use std::ptr;

mod scenes;

use scenes::{Rng, SIZE, current_context, random_view};
use softgl::abi::gl::*;
use softgl::abi::types::*;
use softgl::ffi::boundary::with_current;
use softgl::ffi::gl::attrib::{glBegin, glEnd};
use softgl::ffi::gl::attribs::{glNormal3f, glVertex3f};
use softgl::ffi::gl::framebuffer::{glClear, glFinish};
use softgl::ffi::gl::lighting::{glLightModeli, glLightf, glLightfv, glMaterialf, glMaterialfv};
use softgl::ffi::gl::lists::{glCallList, glEndList, glNewList};
use softgl::ffi::gl::query::glGetError;
use softgl::ffi::gl::select::{glFeedbackBuffer, glRenderMode};
use softgl::ffi::gl::state::{glClearColor, glDisable, glEnable, glShadeModel};
use softgl::ffi::osmesa::{OSMesaDestroyContext, OSMesaMakeCurrent};

/// Cells of the mesh's side: (N + 1)² shared vertices, 2·N² triangles.
const N: usize = 10;

/// The triangles' corners of a bumpy patch, each vertex (position and
/// normal) repeated for every triangle that has it.
fn mesh() -> Vec<([f32; 3], [f32; 3])> {
    let at = |i: usize, j: usize| {
        let (u, v) = (i as f32 / N as f32 * 2.0 - 1.0, j as f32 / N as f32 * 2.0 - 1.0);
        let z = 0.3 * (3.0 * u).sin() * (2.0 * v).cos();
        let (du, dv) = (
            0.9 * (3.0 * u).cos() * (2.0 * v).cos(),
            -0.6 * (3.0 * u).sin() * (2.0 * v).sin(),
        );
        ([u, v, z], [-du, -dv, 1.0])
    };
    let mut corners = Vec::new();
    for i in 0..N {
        for j in 0..N {
            for (a, b) in [(0, 0), (1, 0), (1, 1), (0, 0), (1, 1), (0, 1)] {
                corners.push(at(i + a, j + b));
            }
        }
    }
    corners
}

fn light(light: GLenum, pname: GLenum, v: [f32; 4]) {
    // SAFETY: four values.
    unsafe { glLightfv(light, pname, v.as_ptr()) };
}

fn material(face: GLenum, pname: GLenum, v: [f32; 4]) {
    // SAFETY: four values.
    unsafe { glMaterialfv(face, pname, v.as_ptr()) };
}

/// Random lights and materials from `r`; lights come in pairs now and
/// then, the second a copy of the first with another spot exponent.
fn random_lighting(r: &mut Rng) {
    glEnable(GL_LIGHTING);
    let (mut i, count) = (0, 1 + r.pick(6));
    // At most GL_LIGHT7: the last of `count` may come with its copy.
    while i < count {
        let position = [
            r.f(-3.0, 3.0),
            r.f(-3.0, 3.0),
            r.f(-1.0, 4.0),
            if r.chance(0.5) { 0.0 } else { 1.0 },
        ];
        let (diffuse, specular) = (r.color(), if r.chance(0.2) { [0.0; 4] } else { r.color() });
        let spot = r.chance(0.5).then(|| {
            let direction = [r.f(-1.0, 1.0), r.f(-1.0, 1.0), r.f(-1.0, 1.0), 0.0];
            (direction, r.f(20.0, 90.0))
        });
        let copies = if spot.is_some() && r.chance(0.6) { 2 } else { 1 };
        for _ in 0..copies {
            let l = GL_LIGHT0 + i as GLenum;
            glEnable(l);
            light(l, GL_POSITION, position);
            light(l, GL_DIFFUSE, diffuse.map(|c| c * 0.6));
            light(l, GL_SPECULAR, specular);
            if let Some((direction, cutoff)) = spot {
                light(l, GL_SPOT_DIRECTION, direction);
                glLightf(l, GL_SPOT_CUTOFF, cutoff);
                // Now and then a power of two: exponents whose bits differ
                // only in the exponent field (the memo's slots must tell
                // them apart).
                let exponent = if r.chance(0.5) {
                    [0.5, 2.0, 8.0, 32.0][r.pick(4)]
                } else {
                    r.f(0.0, 60.0)
                };
                glLightf(l, GL_SPOT_EXPONENT, exponent);
            }
            if r.chance(0.3) {
                glLightf(l, GL_LINEAR_ATTENUATION, r.f(0.0, 1.0));
            }
            i += 1;
        }
    }
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, r.chance(0.3) as GLint);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, r.chance(0.5) as GLint);
    if r.chance(0.3) {
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR as GLint);
    }
    for face in [GL_FRONT, GL_BACK] {
        material(face, GL_AMBIENT, r.color().map(|c| c * 0.3));
        material(face, GL_DIFFUSE, r.color());
        material(face, GL_SPECULAR, r.color());
        glMaterialf(face, GL_SHININESS, if r.chance(0.15) { 0.0 } else { r.f(1.0, 128.0) });
    }
    if r.chance(0.4) {
        glEnable(GL_NORMALIZE);
    }
    if r.chance(0.2) {
        glShadeModel(GL_FLAT);
    }
}

fn draw(corners: &[([f32; 3], [f32; 3])], list: bool) {
    if list {
        glNewList(1, GL_COMPILE);
    }
    glBegin(GL_TRIANGLES);
    for ([x, y, z], [nx, ny, nz]) in corners {
        glNormal3f(*nx, *ny, *nz);
        glVertex3f(*x, *y, *z);
    }
    glEnd();
    if list {
        glEndList();
        glCallList(1);
    }
}

/// Scene `seed` with the batched or the scalar front end: the pixels, the
/// feedback values (as bits) and the vertices batched.
fn render(seed: u64, scalar: bool) -> (Vec<u8>, Vec<u32>, u64) {
    render_lit(seed, scalar, &random_lighting)
}

/// [`render`] with the lights and materials `lights` sets.
fn render_lit(seed: u64, scalar: bool, lights: &dyn Fn(&mut Rng)) -> (Vec<u8>, Vec<u32>, u64) {
    let (ctx, buffer) = current_context();
    with_current("test", (), |os| os.gl.set_scalar_front_end(scalar));
    let mut r = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    random_view(&mut r);
    lights(&mut r);
    // Back faces are drawn (two-sided lighting shows on them).
    glDisable(GL_CULL_FACE);
    let list = r.chance(0.4);
    let corners = mesh();
    glClearColor(0.1, 0.1, 0.1, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw(&corners, list);
    glFinish();
    let mut feedback = vec![0f32; 100_000];
    glFeedbackBuffer(feedback.len() as i32, GL_3D_COLOR, feedback.as_mut_ptr());
    glRenderMode(GL_FEEDBACK);
    draw(&corners, list);
    let n = glRenderMode(GL_RENDER);
    assert!(n >= 0, "seed {seed}: the feedback buffer overflowed");
    assert_eq!(glGetError(), GL_NO_ERROR, "seed {seed}");
    let batched = with_current("test", 0, |os| os.gl.batched_vertices());
    OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    let values = feedback[..n as usize].iter().map(|v| v.to_bits()).collect();
    (buffer, values, batched)
}

#[test]
fn repeated_vertices_are_lit_as_the_scalar_path_lights_them() {
    let (mut lit_pixels, mut batched_scenes) = (0, 0);
    for seed in 0..120 {
        let (pixels, feedback, batched) = render(seed, false);
        let (scalar_pixels, scalar_feedback, none) = render(seed, true);
        assert_eq!(none, 0, "seed {seed}: the scalar path batched vertices");
        assert!(pixels == scalar_pixels, "seed {seed}: the pictures differ");
        assert!(feedback == scalar_feedback, "seed {seed}: the feedback differs");
        batched_scenes += usize::from(batched > 0);
        // Pixels brighter than the clear colour: lit, not black.
        lit_pixels += pixels
            .chunks_exact(4)
            .filter(|p| p[..3].iter().any(|&c| c > 40))
            .count();
    }
    // Every scene (two draws of 600 vertices) goes through the batch, and
    // the patch (a ninth of the buffer when it faces the eye) is lit in
    // many of them.
    assert_eq!(batched_scenes, 120);
    assert!(lit_pixels > 120 * SIZE * SIZE / 40, "{lit_pixels} lit pixels");
}

/// A light of each kind the batch lights in its own way: directional
/// (its factor 1 in every lane), positional without attenuation (1 too),
/// positional attenuated, and with a spot (a factor per lane).
#[derive(Clone, Copy, Debug)]
enum Kind {
    Directional,
    Positional,
    Attenuated,
    Spot,
}

/// Fixed rigs of lights (dense_sphere's pair among them: a directional
/// light and a positional one with linear attenuation, both with a white
/// highlight of shininess 40), each alone and in company, with a local
/// viewer, two faces, separate specular and a black specular material:
/// the batch must light them as the scalar path does.
#[test]
fn each_kind_of_light_is_lit_as_the_scalar_path_lights_it() {
    use Kind::*;
    let rigs: [&[Kind]; 9] = [
        &[Directional],
        &[Positional],
        &[Attenuated],
        &[Spot],
        &[Directional, Attenuated],
        &[Attenuated, Directional],
        &[Positional, Directional, Spot],
        &[
            Directional,
            Positional,
            Attenuated,
            Spot,
            Directional,
            Positional,
            Attenuated,
            Spot,
        ],
        &[Directional, Directional],
    ];
    let mut lit_pixels = 0;
    for (r, rig) in rigs.iter().enumerate() {
        for variant in 0..8u32 {
            let (local, two_side, separate, black) =
                (variant & 1 != 0, variant & 2 != 0, variant & 4 != 0, variant == 6);
            let lights = |_: &mut Rng| {
                glEnable(GL_LIGHTING);
                for (i, kind) in rig.iter().enumerate() {
                    let l = GL_LIGHT0 + i as GLenum;
                    let a = i as f32 * 0.7;
                    glEnable(l);
                    let w = if matches!(kind, Directional) { 0.0 } else { 1.0 };
                    light(l, GL_POSITION, [2.0 * a.cos() - 1.0, 1.5 * a.sin() + 0.5, 2.0, w]);
                    light(l, GL_DIFFUSE, [0.5, 0.6, 0.9, 1.0]);
                    light(l, GL_SPECULAR, [1.0, 0.9, 0.8, 1.0]);
                    match kind {
                        Attenuated => glLightf(l, GL_LINEAR_ATTENUATION, 0.1),
                        Spot => {
                            light(l, GL_SPOT_DIRECTION, [0.1, -0.3, -1.0, 0.0]);
                            glLightf(l, GL_SPOT_CUTOFF, 60.0);
                            glLightf(l, GL_SPOT_EXPONENT, 8.0);
                        }
                        Directional | Positional => {}
                    }
                }
                glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local as GLint);
                glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_side as GLint);
                if separate {
                    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR as GLint);
                }
                let specular = if black { [0.0; 4] } else { [1.0; 4] };
                material(GL_FRONT, GL_AMBIENT, [0.2, 0.2, 0.2, 1.0]);
                material(GL_FRONT, GL_DIFFUSE, [0.7, 0.7, 0.75, 1.0]);
                material(GL_FRONT, GL_SPECULAR, specular);
                glMaterialf(GL_FRONT, GL_SHININESS, 40.0);
                material(GL_BACK, GL_DIFFUSE, [0.9, 0.3, 0.2, 0.5]);
                material(GL_BACK, GL_SPECULAR, specular);
                glMaterialf(GL_BACK, GL_SHININESS, 10.0);
            };
            let seed = (r * 8) as u64 + u64::from(variant);
            let (pixels, feedback, batched) = render_lit(seed, false, &lights);
            let (scalar_pixels, scalar_feedback, _) = render_lit(seed, true, &lights);
            let what = format!("rig {rig:?}, local {local}, two-sided {two_side}, separate {separate}, black {black}");
            assert!(batched > 0, "{what}: nothing batched");
            assert!(pixels == scalar_pixels, "{what}: the pictures differ");
            assert!(feedback == scalar_feedback, "{what}: the feedback differs");
            lit_pixels += pixels
                .chunks_exact(4)
                .filter(|p| p[..3].iter().any(|&c| c > 40))
                .count();
        }
    }
    assert!(lit_pixels > 72 * SIZE * SIZE / 40, "{lit_pixels} lit pixels");
}
