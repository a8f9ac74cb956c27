//! Display lists' vertex blocks: a list whose runs of per-vertex commands
//! are compiled into blocks (copied into the vertex batch when replayed)
//! draws, feeds back, selects and leaves current exactly what the same
//! list kept as one command per call does, for random lists (attributes
//! set before the first vertex, at some vertices only, after the last one
//! or never; fourth components other than 1; a `glMaterial`, `glEdgeFlag`
//! or nested `glCallList` between the vertices; per-vertex commands outside
//! `glBegin`/`glEnd`; `GL_COMPILE_AND_EXECUTE`; lighting, colour material,
//! texturing, flat shading), and what a list leaves current is what GL
//! says.

use std::ptr;

mod scenes;

use scenes::{MODES, Rng, current_context, enable_small_texture, random_view};
use softgl::abi::gl::*;
use softgl::abi::glext::GL_DEPTH_CLAMP;
use softgl::abi::types::*;
use softgl::ffi::boundary::with_current;
use softgl::ffi::gl::attrib::{glBegin, glEdgeFlag, glEnd};
use softgl::ffi::gl::attribs::{glColor3f, glColor4f, glNormal3f, glTexCoord2f, glTexCoord4f, glVertex3f, glVertex4f};
use softgl::ffi::gl::framebuffer::{glClear, glFinish};
use softgl::ffi::gl::lighting::{glColorMaterial, glGetMaterialfv, glLightfv, glMaterialfv};
use softgl::ffi::gl::lists::{glCallList, glEndList, glNewList};
use softgl::ffi::gl::query::{glGetBooleanv, glGetError, glGetFloatv};
use softgl::ffi::gl::select::{glFeedbackBuffer, glInitNames, glPushName, glRenderMode, glSelectBuffer};
use softgl::ffi::gl::state::{glClearColor, glEnable, glPointSize, glShadeModel};
use softgl::ffi::osmesa::{OSMesaContext, OSMesaDestroyContext, OSMesaMakeCurrent};

fn done(ctx: OSMesaContext) {
    OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
}

fn set_vertex_blocks(on: bool) {
    with_current("test", (), |os| os.gl.lists_mut().set_vertex_blocks(on));
}

fn blocks_fed() -> u64 {
    with_current("test", 0, |os| os.gl.lists().blocks_fed())
}

fn points_skipped() -> u64 {
    with_current("test", 0, |os| os.gl.lists().points_skipped())
}

fn get_floats(pname: GLenum, n: usize) -> Vec<f32> {
    let mut v = vec![0.0f32; 16];
    // SAFETY: 16 floats hold any of the values queried here.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v.truncate(n);
    v
}

/// The current colour, normal, texture coordinates, edge flag and front
/// diffuse material, as bits.
fn current_state() -> Vec<u32> {
    let mut v = get_floats(GL_CURRENT_COLOR, 4);
    v.extend(get_floats(GL_CURRENT_NORMAL, 3));
    v.extend(get_floats(GL_CURRENT_TEXTURE_COORDS, 4));
    let mut edge: GLboolean = 7;
    // SAFETY: one boolean.
    unsafe { glGetBooleanv(GL_EDGE_FLAG, &mut edge) };
    v.push(f32::from(edge));
    let mut m = [0.0f32; 4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m.as_mut_ptr());
    v.extend(m);
    v.into_iter().map(f32::to_bits).collect()
}

/// How often a run sets an attribute.
#[derive(Clone, Copy)]
enum Rate {
    Never,
    /// Before the first vertex only.
    Once,
    Always,
    Sometimes,
}

fn rate(r: &mut Rng) -> Rate {
    [Rate::Never, Rate::Once, Rate::Always, Rate::Sometimes][r.pick(4)]
}

fn sets(rate: Rate, first: bool, r: &mut Rng) -> bool {
    match rate {
        Rate::Never => false,
        Rate::Once => first,
        Rate::Always => true,
        Rate::Sometimes => r.chance(0.3),
    }
}

fn color(r: &mut Rng) {
    if r.chance(0.3) {
        glColor4f(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0));
    } else {
        glColor3f(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0));
    }
}

fn normal(r: &mut Rng) {
    glNormal3f(r.f(-1.0, 1.0), r.f(-1.0, 1.0), r.f(0.0, 1.0));
}

fn texcoord(r: &mut Rng) {
    if r.chance(0.1) {
        glTexCoord4f(r.f(-1.0, 2.0), r.f(-1.0, 2.0), 0.0, r.f(0.5, 2.0));
    } else {
        glTexCoord2f(r.f(-1.0, 2.0), r.f(-1.0, 2.0));
    }
}

fn vertex(r: &mut Rng) {
    let (x, y, z) = (r.f(-1.5, 1.5), r.f(-1.5, 1.5), r.f(-1.5, 1.5));
    if r.chance(0.05) {
        glVertex4f(x, y, z, r.f(0.5, 2.0));
    } else {
        glVertex3f(x, y, z);
    }
}

/// `count` vertices with their attributes set at the rates `r` picks; now
/// and then (`extras`) a command that is not per-vertex between them.
fn vertices(r: &mut Rng, count: usize, extras: bool) {
    let rates = [rate(r), rate(r), rate(r)];
    for i in 0..count {
        if sets(rates[0], i == 0, r) {
            color(r);
        }
        if sets(rates[1], i == 0, r) {
            normal(r);
        }
        if sets(rates[2], i == 0, r) {
            texcoord(r);
        }
        if extras && r.chance(0.01) {
            let m = [r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0];
            // SAFETY: four values.
            unsafe { glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m.as_ptr()) };
        }
        if extras && r.chance(0.01) {
            glEdgeFlag(r.chance(0.5) as GLboolean);
        }
        if extras && r.chance(0.01) {
            glCallList(2);
        }
        vertex(r);
    }
    // Attributes set after the last vertex are left current.
    if r.chance(0.3) {
        color(r);
    }
    if r.chance(0.3) {
        texcoord(r);
    }
}

/// Random state: lighting, colour material, texturing, shading.
fn random_state(r: &mut Rng) {
    random_view(r);
    if r.chance(0.6) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        let position = [r.f(-3.0, 3.0), r.f(-3.0, 3.0), r.f(-1.0, 4.0), 1.0];
        // SAFETY: four values.
        unsafe { glLightfv(GL_LIGHT0, GL_POSITION, position.as_ptr()) };
    }
    if r.chance(0.3) {
        glEnable(GL_COLOR_MATERIAL);
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    }
    if r.chance(0.4) {
        enable_small_texture();
    }
    if r.chance(0.3) {
        glShadeModel(GL_FLAT);
    }
}

/// Compiles list 2 (a few vertices and attributes, no `glBegin`) and list 1
/// (primitives of random vertices, per-vertex commands between them) from
/// `r`: list 1 with `GL_COMPILE_AND_EXECUTE` now and then.
fn compile(r: &mut Rng) {
    glNewList(2, GL_COMPILE);
    let n = r.pick(12);
    vertices(r, n, false);
    glEndList();
    glNewList(
        1,
        if r.chance(0.2) {
            GL_COMPILE_AND_EXECUTE
        } else {
            GL_COMPILE
        },
    );
    for _ in 0..1 + r.pick(3) {
        if r.chance(0.5) {
            color(r);
            normal(r);
        }
        let mode = MODES[r.pick(MODES.len())];
        glBegin(mode);
        let n = 1 + r.pick(150);
        vertices(r, n, true);
        glEnd();
        if r.chance(0.3) {
            // Per-vertex commands outside glBegin/glEnd: only the
            // attributes count.
            let n = r.pick(20);
            vertices(r, n, false);
        }
    }
    glEndList();
}

/// Draws the lists: list 1, then list 2 inside a `glBegin`/`glEnd`.
fn draw(mode: GLenum) {
    glCallList(1);
    glBegin(mode);
    glCallList(2);
    glEnd();
}

struct Outcome {
    pixels: Vec<u8>,
    /// The current attributes after each draw, the feedback and the
    /// selection values, as bits.
    values: Vec<u32>,
    fed: u64,
    /// Points of blocks skipped outside the view volume.
    skipped: u64,
}

/// Scene `seed` drawn with lists compiled into blocks or kept as commands.
fn render(seed: u64, blocks: bool) -> Outcome {
    render_scene(seed, blocks, random_state, compile, |r| {
        let mode = MODES[r.pick(MODES.len())];
        move || draw(mode)
    })
}

/// Scene `seed`: the state `state` sets, the lists `compile` compiles,
/// drawn by the function `pick_draw` picks (three times: rendered, fed
/// back, selected), with lists compiled into blocks or kept as commands.
fn render_scene<D: Fn()>(
    seed: u64,
    blocks: bool,
    state: fn(&mut Rng),
    compile: fn(&mut Rng),
    pick_draw: impl FnOnce(&mut Rng) -> D,
) -> Outcome {
    let (ctx, buffer) = current_context();
    set_vertex_blocks(blocks);
    let mut r = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    state(&mut r);
    glClearColor(0.1, 0.1, 0.1, 1.0);
    // What the caller has current before the lists run.
    glColor4f(0.3, 0.6, 0.9, 0.5);
    glNormal3f(0.0, 0.6, 0.8);
    glTexCoord4f(0.25, 0.75, 0.0, 1.0);
    compile(&mut r);
    let mut values = current_state();
    let draw = pick_draw(&mut r);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw();
    glFinish();
    values.extend(current_state());
    let mut feedback = vec![0f32; 100_000];
    glFeedbackBuffer(feedback.len() as i32, GL_4D_COLOR_TEXTURE, feedback.as_mut_ptr());
    glRenderMode(GL_FEEDBACK);
    draw();
    let n = glRenderMode(GL_RENDER);
    assert!(n >= 0, "seed {seed}: the feedback buffer overflowed");
    values.extend(feedback[..n as usize].iter().map(|v| v.to_bits()));
    let mut select = vec![0u32; 1000];
    glSelectBuffer(select.len() as i32, select.as_mut_ptr());
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(7);
    draw();
    let hits = glRenderMode(GL_RENDER);
    assert!(hits >= 0, "seed {seed}: the selection buffer overflowed");
    values.push(hits as u32);
    values.extend(&select[..(hits as usize * 4).min(select.len())]);
    values.extend(current_state());
    values.push(glGetError());
    let fed = blocks_fed();
    let skipped = points_skipped();
    done(ctx);
    Outcome {
        pixels: buffer,
        values,
        fed,
        skipped,
    }
}

#[test]
fn lists_replayed_from_blocks_give_the_bytes_and_state_of_commands() {
    let (mut fed_scenes, mut drawn) = (0, 0);
    for seed in 0..300 {
        let blocks = render(seed, true);
        let commands = render(seed, false);
        assert_eq!(commands.fed, 0, "seed {seed}: blocks without blocks");
        assert!(blocks.pixels == commands.pixels, "seed {seed}: the pictures differ");
        assert!(
            blocks.values == commands.values,
            "seed {seed}: the state, feedback or selection differs"
        );
        fed_scenes += usize::from(blocks.fed > 0);
        drawn += usize::from(blocks.pixels.chunks_exact(4).any(|p| p[..3] != [26, 26, 26]));
    }
    // Most scenes replay some block into the batch (not those lit under
    // colour material) and draw something.
    assert!(fed_scenes > 150, "{fed_scenes} scenes fed blocks");
    assert!(drawn > 150, "{drawn} scenes drew something");
}

/// A list that sets the colour before its first vertex and after its last,
/// the texture coordinates at some vertices, and never the normal: after
/// `glCallList` the colour and coordinates are the last it set, the normal
/// is the caller's.
#[test]
fn a_list_leaves_current_the_last_values_it_set() {
    for blocks in [true, false] {
        let (ctx, _buffer) = current_context();
        set_vertex_blocks(blocks);
        glNewList(1, GL_COMPILE);
        glBegin(GL_TRIANGLES);
        glColor3f(0.5, 0.25, 1.0);
        for i in 0..30 {
            if i % 7 == 3 {
                glTexCoord4f(i as f32, 1.0, 0.0, 2.0);
            }
            glVertex3f(i as f32 * 0.01, 0.5, 0.0);
        }
        glColor4f(0.125, 0.75, 0.5, 0.25);
        glEnd();
        glEndList();
        glColor3f(1.0, 1.0, 1.0);
        glNormal3f(0.0, 0.6, 0.8);
        glTexCoord2f(9.0, 9.0);
        glCallList(1);
        assert_eq!(get_floats(GL_CURRENT_COLOR, 4), [0.125, 0.75, 0.5, 0.25]);
        assert_eq!(get_floats(GL_CURRENT_NORMAL, 3), [0.0, 0.6, 0.8]);
        assert_eq!(get_floats(GL_CURRENT_TEXTURE_COORDS, 4), [24.0, 1.0, 0.0, 2.0]);
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(blocks_fed(), u64::from(blocks), "blocks {blocks}");
        done(ctx);
    }
}

/// Identity matrices (clip coordinates are the object's) or a random view;
/// wide points or not, depth clamping or not, lit or not.
fn points_state(r: &mut Rng) {
    if r.chance(0.5) {
        glEnable(GL_DEPTH_TEST);
    } else {
        random_view(r);
    }
    if r.chance(0.5) {
        glPointSize(r.f(1.0, 5.0));
    }
    if r.chance(0.3) {
        glEnable(GL_DEPTH_CLAMP);
    }
    if r.chance(0.3) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
    }
}

/// A point of stretch kind `kind`: inside the unit volume (on its faces
/// now and then), beyond it in x, y or z (by as little as a float
/// allows), on a face of it, at some w (negative included), or anywhere
/// near it.
fn point(r: &mut Rng, kind: usize) {
    let mut p = [r.f(-1.0, 1.0), r.f(-1.0, 1.0), r.f(-1.0, 1.0)];
    let sign = if r.chance(0.5) { 1.0 } else { -1.0 };
    match kind {
        0 if r.chance(0.2) => p[r.pick(3)] = sign,
        0 => {}
        1..=3 => {
            let beyond = if r.chance(0.2) {
                f32::from_bits(1.0f32.to_bits() + 1)
            } else {
                r.f(1.0, 3.0)
            };
            p[kind - 1] = sign * beyond;
        }
        4 if r.chance(0.5) => {
            // On a face of the volume (|x|, |y| or |z| = w): inside.
            let w = [0.5, 1.0, 2.0][r.pick(3)];
            let mut q = p.map(|c| c * w);
            q[r.pick(3)] = sign * w;
            glVertex4f(q[0], q[1], q[2], w);
            return;
        }
        4 => {
            let w = [-1.0, 0.0, 0.5, 2.0][r.pick(4)];
            glVertex4f(p[0], p[1], p[2], w);
            return;
        }
        _ => p = [r.f(-4.0, 4.0), r.f(-4.0, 4.0), r.f(-4.0, 4.0)],
    }
    glVertex3f(p[0], p[1], p[2]);
}

/// Stretches of `count` points in all: a kind each, 1–100 points long;
/// the colour set at every point, at some or never.
fn points(r: &mut Rng, count: usize) {
    let every = r.pick(3);
    let mut left = count;
    while left > 0 {
        let (kind, n) = (r.pick(6), (1 + r.pick(100)).min(left));
        for _ in 0..n {
            if every == 0 || every == 1 && r.chance(0.2) {
                color(r);
            }
            point(r, kind);
        }
        left -= n;
    }
}

/// List 1: `glBegin(GL_POINTS)` with long stretches of points; list 2:
/// points without `glBegin`, called between `glBegin` and `glEnd`.
fn compile_points(r: &mut Rng) {
    glNewList(2, GL_COMPILE);
    let n = 8 + r.pick(200);
    points(r, n);
    glEndList();
    glNewList(
        1,
        if r.chance(0.2) {
            GL_COMPILE_AND_EXECUTE
        } else {
            GL_COMPILE
        },
    );
    for _ in 0..1 + r.pick(2) {
        glBegin(GL_POINTS);
        let n = 8 + r.pick(600);
        points(r, n);
        glEnd();
    }
    glEndList();
}

/// A point drawn before list 1 (its primitive held in the batch), list 1,
/// then list 2 after some points of a `glBegin(GL_POINTS)` (the batch not
/// empty) or as its first vertices.
fn draw_points(before: usize) {
    glBegin(GL_POINTS);
    glVertex3f(0.25, 0.25, 0.0);
    glEnd();
    glCallList(1);
    glBegin(GL_POINTS);
    for i in 0..before {
        glVertex3f(i as f32 * 0.01, -0.5, 0.0);
    }
    glCallList(2);
    glVertex3f(-0.25, 0.5, 0.0);
    glEnd();
}

/// Points of a block that lie outside the view volume are tested where
/// they lie and skipped without a copy into the batch: the pictures,
/// feedback, selection and state are those of the same lists kept as
/// commands, whatever the stretches of points inside and outside (on the
/// volume's faces, a float beyond them, at w ≤ 0), with depth clamping,
/// wide points, lighting, and a batch not empty when the block comes.
#[test]
fn points_outside_the_volume_are_skipped_as_the_batch_skips_them() {
    let (mut skipped, mut drawn) = (0, 0);
    for seed in 0..200 {
        let pick = |r: &mut Rng| {
            let before = [0, 1, 5][r.pick(3)];
            move || draw_points(before)
        };
        let blocks = render_scene(seed, true, points_state, compile_points, pick);
        let commands = render_scene(seed, false, points_state, compile_points, pick);
        assert_eq!(commands.skipped, 0, "seed {seed}: skipped without blocks");
        assert!(blocks.pixels == commands.pixels, "seed {seed}: the pictures differ");
        assert!(
            blocks.values == commands.values,
            "seed {seed}: the state, feedback or selection differs"
        );
        skipped += usize::from(blocks.skipped > 0);
        drawn += usize::from(blocks.pixels.chunks_exact(4).any(|p| p[..3] != [26, 26, 26]));
    }
    assert!(skipped > 100, "{skipped} scenes skipped points");
    assert!(drawn > 150, "{drawn} scenes drew something");
}
