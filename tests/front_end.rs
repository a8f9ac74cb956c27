//! The vertex front end's shortcuts give the bytes of the long way: a
//! `glDrawElements` whose vertices are shared (each processed once) draws
//! exactly what the same vertices sent one by one with `glBegin`/`glEnd`
//! draw, lit, with colour material and per-vertex colours and normals; and
//! a `glColor` under colour material (noted, lit from the vertex's colour)
//! draws what a `glMaterial` of that colour before each vertex draws (a
//! material write, the material × light products made again).

use std::ptr;

mod scenes;

use scenes::{MODES, Rng, SIZE, current_context, enable_small_texture, random_view};
use softgl::abi::gl::*;
use softgl::abi::types::*;
use softgl::ffi::gl::arrays::{glColorPointer, glDrawElements, glEnableClientState, glNormalPointer, glVertexPointer};
use softgl::ffi::gl::attrib::{glBegin, glEnd};
use softgl::ffi::gl::attribs::{glColor4fv, glNormal3fv, glVertex3fv};
use softgl::ffi::gl::framebuffer::{glClear, glFinish};
use softgl::ffi::gl::lighting::{glColorMaterial, glLightf, glLightfv, glMaterialf, glMaterialfv};
use softgl::ffi::gl::matrix::{glLoadIdentity, glMatrixMode, glRotatef};
use softgl::ffi::gl::query::glGetError;
use softgl::ffi::gl::state::{glClearColor, glDisable, glEnable};
use softgl::ffi::osmesa::{OSMesaDestroyContext, OSMesaMakeCurrent};

/// Grid of N × N cells, (N + 1)² shared vertices.
const N: usize = 12;

struct Mesh {
    positions: Vec<f32>,
    normals: Vec<f32>,
    colors: Vec<f32>,
}

fn mesh() -> Mesh {
    let mut m = Mesh {
        positions: Vec::new(),
        normals: Vec::new(),
        colors: Vec::new(),
    };
    for j in 0..=N {
        for i in 0..=N {
            let (u, v) = (i as f32 / N as f32, j as f32 / N as f32);
            let (x, y) = (u * 1.8 - 0.9, v * 1.8 - 0.9);
            let z = 0.3 * (x * 3.0).sin() * (y * 2.0).cos();
            m.positions.extend([x, y, z]);
            let n = [
                -0.9 * (x * 3.0).cos() * (y * 2.0).cos(),
                0.6 * (x * 3.0).sin() * (y * 2.0).sin(),
                1.0,
            ];
            m.normals.extend(n);
            m.colors.extend([u, v, 1.0 - u * v, 0.5 + 0.5 * u]);
        }
    }
    m
}

/// Indices of the grid for `mode`: quads, or one triangle strip per row
/// (drawn as separate calls).
fn rows(mode: GLenum) -> Vec<Vec<u16>> {
    let at = |i: usize, j: usize| (j * (N + 1) + i) as u16;
    match mode {
        GL_QUADS => vec![
            (0..N)
                .flat_map(|j| (0..N).flat_map(move |i| [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]))
                .collect(),
        ],
        _ => (0..N)
            .map(|j| (0..=N).flat_map(|i| [at(i, j + 1), at(i, j)]).collect())
            .collect(),
    }
}

/// How the mesh's vertices are sent.
#[derive(Clone, Copy, PartialEq)]
enum Feed {
    /// `glColor`, `glNormal`, `glVertex` under colour material.
    Immediate,
    /// `glDrawElements` of the same, under colour material.
    Elements,
    /// Colour material off, and a `glMaterial` of the vertex's colour
    /// before each vertex instead.
    Materials,
}

/// Renders the mesh lit, with colour material or its equivalent, fed as
/// `feed` says; returns the pixels.
fn render(mode: GLenum, feed: Feed) -> Vec<u8> {
    let (ctx, buffer) = current_context();
    let m = mesh();
    glClearColor(0.1, 0.1, 0.1, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    if feed == Feed::Materials {
        glDisable(GL_COLOR_MATERIAL);
    }
    let white = [1.0f32, 1.0, 1.0, 1.0];
    let position = [0.5f32, 1.0, 2.0, 1.0];
    // SAFETY: 4 values each.
    unsafe {
        glLightfv(GL_LIGHT0, GL_SPECULAR, white.as_ptr());
        glLightfv(GL_LIGHT0, GL_POSITION, position.as_ptr());
    }
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.2);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(-35.0, 1.0, 0.0, 0.0);
    glRotatef(20.0, 0.0, 0.0, 1.0);
    for row in rows(mode) {
        if feed == Feed::Elements {
            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_NORMAL_ARRAY);
            glEnableClientState(GL_COLOR_ARRAY);
            glVertexPointer(3, GL_FLOAT, 0, m.positions.as_ptr().cast());
            glNormalPointer(GL_FLOAT, 0, m.normals.as_ptr().cast());
            glColorPointer(4, GL_FLOAT, 0, m.colors.as_ptr().cast());
            glDrawElements(mode, row.len() as i32, GL_UNSIGNED_SHORT, row.as_ptr().cast());
        } else {
            glBegin(mode);
            for &k in &row {
                let k = k as usize;
                // SAFETY: 4 colour, 3 normal and 3 position values at k.
                unsafe {
                    if feed == Feed::Materials {
                        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, m.colors[4 * k..].as_ptr());
                    }
                    glColor4fv(m.colors[4 * k..].as_ptr());
                    glNormal3fv(m.normals[3 * k..].as_ptr());
                    glVertex3fv(m.positions[3 * k..].as_ptr());
                }
            }
            glEnd();
        }
    }
    glFinish();
    assert_eq!(glGetError(), GL_NO_ERROR);
    OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    buffer
}

#[test]
fn draw_elements_with_shared_vertices_draws_what_immediate_mode_draws() {
    for mode in [GL_QUADS, GL_TRIANGLE_STRIP] {
        let immediate = render(mode, Feed::Immediate);
        let background = immediate.chunks_exact(4).filter(|p| p[..3] == [26, 26, 26]).count();
        assert!(background < SIZE * SIZE / 2, "the mesh covers most of the image");
        assert!(
            render(mode, Feed::Elements) == immediate,
            "mode {mode:#x}: the images differ"
        );
    }
}

#[test]
fn colour_material_lights_as_the_same_material_set_per_vertex() {
    for mode in [GL_QUADS, GL_TRIANGLE_STRIP] {
        let tracked = render(mode, Feed::Immediate);
        let distinct: std::collections::HashSet<&[u8]> = tracked.chunks_exact(4).collect();
        assert!(distinct.len() > 100, "the colours vary over the mesh");
        assert!(
            render(mode, Feed::Materials) == tracked,
            "mode {mode:#x}: the images differ"
        );
    }
}

mod random_scenes {
    use super::*;
    use softgl::abi::glext::{
        GL_COLOR_SUM, GL_FIRST_VERTEX_CONVENTION_EXT, GL_FOG_COORDINATE, GL_FOG_COORDINATE_SOURCE,
    };
    use softgl::abi::glext_ext::GL_DEPTH_CLAMP;
    use softgl::ffi::boundary::with_current;
    use softgl::ffi::gl::attrib::glEdgeFlag;
    use softgl::ffi::gl::attribs::{glColor4f, glNormal3f, glTexCoord4f, glVertex4f};
    use softgl::ffi::gl::fragment_ops::{glFogf, glFogi};
    use softgl::ffi::gl::framebuffer::glFlush;
    use softgl::ffi::gl::lighting::{glLightModeli, glMaterialfv};
    use softgl::ffi::gl::lists::{glCallList, glEndList, glNewList};
    use softgl::ffi::gl::matrix::{glScalef, glTranslatef};
    use softgl::ffi::gl::query::glGetFloatv;
    use softgl::ffi::gl::select::{
        glFeedbackBuffer, glInitNames, glLoadName, glPassThrough, glPushName, glRenderMode, glSelectBuffer,
    };
    use softgl::ffi::gl::state::{
        glClipPlane, glCullFace, glFrontFace, glLineStipple, glPolygonMode, glPolygonOffset, glShadeModel,
    };
    use softgl::ffi::gl::texgen::{glTexGenfv, glTexGeni};
    use softgl::ffi::glext::attribs::{glFogCoordf, glSecondaryColor3f};
    use softgl::ffi::glext::provoking_vertex::glProvokingVertexEXT;

    /// How a scene's vertices are sent.
    #[derive(Clone, Copy, Debug)]
    enum Feed {
        Immediate,
        Elements,
        List,
        /// A `glBegin`/`glEnd` per few vertices (what the batch holds after
        /// `glEnd` and continues at the next `glBegin`), now and then a
        /// command between two of them.
        Small,
    }

    struct Attribs {
        position: [f32; 4],
        color: [f32; 4],
        normal: [f32; 3],
        texcoord: [f32; 4],
        secondary: [f32; 3],
        fog: f32,
        edge: bool,
        /// A glMaterial before this vertex (between glBegin and glEnd).
        material: Option<[f32; 4]>,
    }

    /// What the scenes draw.
    #[derive(Clone, Copy, PartialEq)]
    enum Scenes {
        /// Any mode, positions about the view volume.
        Any,
        /// Points, most of them outside the view volume (in x, y or depth),
        /// now and then with depth clamping: what the batch culls in lanes.
        FarPoints,
        /// Any mode, sent as many small primitives ([`Feed::Small`]).
        Small,
        /// `GL_TRIANGLES` under the state whose unclipped triangles are
        /// drawn from the batch's columns (no fog, texture, colour sum,
        /// clip plane, polygon mode or offset), any feed.
        Plain,
        /// [`Scenes::Plain`] of tiny triangles (a few pixels at most, many
        /// between pixel centres), any feed including small primitives.
        Tiny,
    }

    /// Sets up random state from `r` (lights, materials, fog, texturing,
    /// clip planes, shading) and returns the vertices, the mode and the feed.
    fn random_state(r: &mut Rng, scenes: Scenes) -> (Vec<Attribs>, GLenum, Feed) {
        let plain = matches!(scenes, Scenes::Plain | Scenes::Tiny);
        random_view(r);
        if r.chance(0.4) {
            glScalef(r.f(0.3, 2.0), r.f(0.3, 2.0), r.f(0.3, 2.0));
        }
        let lit = r.chance(0.7);
        if lit {
            glEnable(GL_LIGHTING);
            for i in 0..=r.pick(8) {
                let light = GL_LIGHT0 + i as GLenum;
                glEnable(light);
                let w = if r.chance(0.5) { 0.0 } else { 1.0 };
                let position = [r.f(-3.0, 3.0), r.f(-3.0, 3.0), r.f(-1.0, 4.0), w];
                let (ambient, diffuse) = (r.color(), r.color());
                let specular = if r.chance(0.3) { [0.0, 0.0, 0.0, 1.0] } else { r.color() };
                // SAFETY: four values each.
                unsafe {
                    glLightfv(light, GL_POSITION, position.as_ptr());
                    glLightfv(light, GL_AMBIENT, ambient.as_ptr());
                    glLightfv(light, GL_DIFFUSE, diffuse.as_ptr());
                    glLightfv(light, GL_SPECULAR, specular.as_ptr());
                }
                if r.chance(0.3) {
                    let direction = [r.f(-1.0, 1.0), r.f(-1.0, 1.0), r.f(-1.0, 1.0), 0.0];
                    // SAFETY: three values.
                    unsafe { glLightfv(light, GL_SPOT_DIRECTION, direction.as_ptr()) };
                    glLightf(light, GL_SPOT_CUTOFF, r.f(10.0, 90.0));
                    glLightf(light, GL_SPOT_EXPONENT, r.f(0.0, 20.0));
                }
                if r.chance(0.3) {
                    glLightf(light, GL_CONSTANT_ATTENUATION, r.f(0.5, 2.0));
                    glLightf(light, GL_LINEAR_ATTENUATION, r.f(0.0, 1.0));
                    glLightf(light, GL_QUADRATIC_ATTENUATION, r.f(0.0, 0.5));
                }
            }
            glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, r.chance(0.3) as GLint);
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, r.chance(0.3) as GLint);
            if r.chance(0.3) {
                glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR as GLint);
            }
            for face in [GL_FRONT, GL_BACK] {
                let (a, d, s, e) = (r.color(), r.color(), r.color(), r.color());
                // SAFETY: four values each.
                unsafe {
                    glMaterialfv(face, GL_AMBIENT, a.as_ptr());
                    glMaterialfv(face, GL_DIFFUSE, d.as_ptr());
                    glMaterialfv(face, GL_SPECULAR, s.as_ptr());
                    glMaterialfv(face, GL_EMISSION, e.map(|c| c * 0.3).as_ptr());
                }
                glMaterialf(face, GL_SHININESS, if r.chance(0.2) { 0.0 } else { r.f(1.0, 128.0) });
            }
            if r.chance(0.2) {
                glEnable(GL_COLOR_MATERIAL);
                glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
            }
            match r.pick(3) {
                0 => glEnable(GL_NORMALIZE),
                1 => glEnable(GL_RESCALE_NORMAL),
                _ => {}
            }
        } else if !plain && r.chance(0.3) {
            glEnable(GL_COLOR_SUM);
        }
        if !plain && r.chance(0.3) {
            glEnable(GL_FOG);
            glFogi(GL_FOG_MODE, GL_LINEAR as GLint);
            glFogf(GL_FOG_START, 1.0);
            glFogf(GL_FOG_END, 5.0);
            if r.chance(0.4) {
                glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE as GLint);
            }
        }
        if !plain && r.chance(0.4) {
            enable_small_texture();
            if r.chance(0.5) {
                let mode = [GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP][r.pick(3)];
                let plane = [r.f(-1.0, 1.0), r.f(-1.0, 1.0), r.f(-1.0, 1.0), r.f(-1.0, 1.0)];
                for (coord, enable) in [(GL_S, GL_TEXTURE_GEN_S), (GL_T, GL_TEXTURE_GEN_T)] {
                    glTexGeni(coord, GL_TEXTURE_GEN_MODE, mode as GLint);
                    // SAFETY: four values.
                    unsafe {
                        glTexGenfv(coord, GL_OBJECT_PLANE, plane.as_ptr());
                        glTexGenfv(coord, GL_EYE_PLANE, plane.as_ptr());
                    }
                    glEnable(enable);
                }
            }
            if r.chance(0.3) {
                glMatrixMode(GL_TEXTURE);
                glRotatef(r.f(0.0, 90.0), 0.0, 0.0, 1.0);
                glMatrixMode(GL_MODELVIEW);
            }
        }
        if !plain && r.chance(0.3) {
            let plane = [r.f(-1.0, 1.0) as f64, r.f(-1.0, 1.0) as f64, r.f(-1.0, 1.0) as f64, 0.3];
            // SAFETY: four doubles.
            unsafe { glClipPlane(GL_CLIP_PLANE0, plane.as_ptr()) };
            glEnable(GL_CLIP_PLANE0);
        }
        if r.chance(0.3) {
            glShadeModel(GL_FLAT);
        }
        // Facing, culling, polygon modes and offset, the provoking vertex
        // and the depth test: the scalar path's triangles take the
        // rasterizer's general fill, the batched path's the short way where
        // it applies.
        if r.chance(0.3) {
            glEnable(GL_CULL_FACE);
            glCullFace([GL_FRONT, GL_BACK, GL_FRONT_AND_BACK][r.pick(3)]);
        }
        if r.chance(0.3) {
            glFrontFace(GL_CW);
        }
        if !plain && r.chance(0.2) {
            let face = [GL_FRONT, GL_BACK, GL_FRONT_AND_BACK][r.pick(3)];
            glPolygonMode(face, [GL_POINT, GL_LINE, GL_FILL][r.pick(3)]);
        }
        if !plain && r.chance(0.2) {
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(r.f(-2.0, 2.0), r.f(-4.0, 4.0));
        }
        if r.chance(0.2) {
            glProvokingVertexEXT(GL_FIRST_VERTEX_CONVENTION_EXT);
        }
        if r.chance(0.4) {
            glEnable(GL_DEPTH_TEST);
        }
        let mut mode = MODES[r.pick(MODES.len())];
        let spread = match scenes {
            Scenes::Any | Scenes::Small => 1.0,
            Scenes::Plain | Scenes::Tiny => {
                mode = GL_TRIANGLES;
                1.0
            }
            Scenes::FarPoints => {
                mode = GL_POINTS;
                if r.chance(0.3) {
                    glEnable(GL_DEPTH_CLAMP);
                }
                r.f(1.5, 6.0)
            }
        };
        let feed = match scenes {
            Scenes::Small => Feed::Small,
            Scenes::Tiny => [Feed::Immediate, Feed::Elements, Feed::List, Feed::Small][r.pick(4)],
            _ => [Feed::Immediate, Feed::Elements, Feed::List][r.pick(3)],
        };
        // Plain scenes' triangles span several batches of 64 vertices.
        let count = 1 + r.pick(if plain { 400 } else { 200 });
        // Now and then a value at the extremes: infinite, NaN, huge, or a
        // zero normal (what normalisation leaves as it is).
        let odd = |r: &mut Rng, lo: f32, hi: f32| match (r.f(lo, hi), r.chance(0.02), r.pick(4)) {
            (v, false, _) => v,
            (_, true, 0) => f32::INFINITY,
            (_, true, 1) => f32::NAN,
            (_, true, 2) => -1e30,
            _ => 0.0,
        };
        let mut vertices: Vec<Attribs> = (0..count)
            .map(|_| Attribs {
                position: [
                    odd(r, -1.5, 1.5) * spread,
                    r.f(-1.5, 1.5) * spread,
                    r.f(-1.5, 1.5) * spread,
                    if r.chance(0.1) { r.f(0.5, 2.0) } else { 1.0 },
                ],
                color: r.color(),
                normal: if r.chance(0.03) {
                    [0.0; 3]
                } else {
                    [odd(r, -1.0, 1.0), r.f(-1.0, 1.0), r.f(-1.0, 1.0)]
                },
                texcoord: [r.f(-1.0, 2.0), r.f(-1.0, 2.0), 0.0, 1.0],
                secondary: [r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0)],
                fog: r.f(-4.0, 6.0),
                edge: r.chance(0.8),
                material: r.chance(0.03).then(|| r.color()),
            })
            .collect();
        if scenes == Scenes::Tiny {
            // Each triangle's corners within a pixel or two of a point.
            let d = r.f(0.2, 2.0) / SIZE as f32;
            for t in vertices.chunks_mut(3) {
                let c = [r.f(-1.2, 1.2), r.f(-1.2, 1.2), r.f(-1.0, 1.0)];
                for v in t {
                    for (p, c) in v.position.iter_mut().zip(c) {
                        *p = c + r.f(-d, d);
                    }
                }
            }
        }
        (vertices, mode, feed)
    }

    fn send(v: &Attribs) {
        if let Some(m) = v.material {
            // SAFETY: four values.
            unsafe { glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m.as_ptr()) };
        }
        let [r, g, b, a] = v.color;
        glColor4f(r, g, b, a);
        let [x, y, z] = v.normal;
        glNormal3f(x, y, z);
        let [s, t, p, q] = v.texcoord;
        glTexCoord4f(s, t, p, q);
        let [r, g, b] = v.secondary;
        glSecondaryColor3f(r, g, b);
        glFogCoordf(v.fog);
        glEdgeFlag(v.edge as GLboolean);
        let [x, y, z, w] = v.position;
        glVertex4f(x, y, z, w);
    }

    /// Draws the vertices: one by one, as a display list, or (the positions,
    /// colours and normals only) as glDrawElements of repeating indices.
    fn draw(vertices: &[Attribs], mode: GLenum, feed: Feed, r: &mut Rng) {
        match feed {
            Feed::Immediate => {
                glBegin(mode);
                vertices.iter().for_each(send);
                glEnd();
            }
            Feed::List => {
                glNewList(1, GL_COMPILE);
                glBegin(mode);
                vertices.iter().for_each(send);
                glEnd();
                glEndList();
                glCallList(1);
            }
            Feed::Small => draw_small(vertices, mode, r),
            Feed::Elements => {
                let positions: Vec<f32> = vertices.iter().flat_map(|v| v.position).collect();
                let colors: Vec<f32> = vertices.iter().flat_map(|v| v.color).collect();
                let normals: Vec<f32> = vertices.iter().flat_map(|v| v.normal).collect();
                // Mostly near the last index, so vertices repeat within and
                // across batches.
                let n = vertices.len();
                let mut last = 0usize;
                let indices: Vec<u16> = (0..n + r.pick(n + 1))
                    .map(|_| {
                        last = if r.chance(0.7) {
                            (last + r.pick(5)).saturating_sub(2).min(n - 1)
                        } else {
                            r.pick(n)
                        };
                        last as u16
                    })
                    .collect();
                glEnableClientState(GL_VERTEX_ARRAY);
                glEnableClientState(GL_NORMAL_ARRAY);
                glEnableClientState(GL_COLOR_ARRAY);
                glVertexPointer(4, GL_FLOAT, 0, positions.as_ptr().cast());
                glNormalPointer(GL_FLOAT, 0, normals.as_ptr().cast());
                glColorPointer(4, GL_FLOAT, 0, colors.as_ptr().cast());
                glDrawElements(mode, indices.len() as i32, GL_UNSIGNED_SHORT, indices.as_ptr().cast());
            }
        }
    }

    /// The vertices as primitives of 1–6 vertices (now and then up to 70),
    /// mostly of `mode`; between two of them, now and then, a command that
    /// the held primitives must be drawn before (or, for the per-vertex
    /// attributes, need not be): a material, a matrix, the shading or line
    /// stipple, a feedback token, a selection name, a query, a flush, an
    /// empty primitive, another mode.
    fn draw_small(vertices: &[Attribs], mode: GLenum, r: &mut Rng) {
        glInitNames();
        glPushName(0);
        let mut rest = vertices;
        let mut k = 0;
        while !rest.is_empty() {
            let n = if r.chance(0.05) { 1 + r.pick(70) } else { 1 + r.pick(6) }.min(rest.len());
            let this_mode = if r.chance(0.1) {
                MODES[r.pick(MODES.len())]
            } else {
                mode
            };
            glBegin(this_mode);
            rest[..n].iter().for_each(send);
            glEnd();
            rest = &rest[n..];
            k += 1;
            if r.chance(0.6) {
                continue;
            }
            match r.pick(12) {
                0 => glColor4f(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0),
                1 => glNormal3f(r.f(-1.0, 1.0), r.f(-1.0, 1.0), r.f(-1.0, 1.0)),
                2 => {
                    let m = r.color();
                    // SAFETY: four values.
                    unsafe { glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m.as_ptr()) };
                }
                3 => glTranslatef(r.f(-0.2, 0.2), r.f(-0.2, 0.2), 0.0),
                4 => glShadeModel(if r.chance(0.5) { GL_FLAT } else { GL_SMOOTH }),
                5 => glPassThrough(k as f32),
                6 => glLoadName(k),
                7 => {
                    let mut c = [0f32; 4];
                    // SAFETY: room for the four values of the current colour.
                    unsafe { glGetFloatv(GL_CURRENT_COLOR, c.as_mut_ptr()) };
                }
                8 => glFlush(),
                9 => {
                    glBegin(mode);
                    glEnd();
                }
                10 => {
                    glLineStipple(1 + r.pick(3) as GLint, r.next() as u16);
                    if r.chance(0.5) {
                        glEnable(GL_LINE_STIPPLE);
                    } else {
                        glDisable(GL_LINE_STIPPLE);
                    }
                }
                _ => glEdgeFlag(r.chance(0.5) as GLboolean),
            }
        }
    }

    /// Scene `seed` rendered with the batched or the scalar front end: the
    /// pixels, the feedback values (window position, colour and texture
    /// coordinates of every vertex, as bits; for small primitives also the
    /// selection's hit records), the vertices batched and the triangles
    /// drawn from the batch's columns.
    fn render(seed: u64, scalar: bool, scenes: Scenes) -> (Vec<u8>, Vec<u32>, u64, u64) {
        let (ctx, buffer) = current_context();
        with_current("test", (), |os| os.gl.set_scalar_front_end(scalar));
        let mut r = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
        let (vertices, mode, feed) = random_state(&mut r, scenes);
        let draw_seed = r.next();
        glClearColor(0.1, 0.1, 0.1, 1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw(&vertices, mode, feed, &mut Rng(u64::from(draw_seed) | 1));
        glFinish();
        let mut feedback = vec![0f32; 200_000];
        glFeedbackBuffer(feedback.len() as i32, GL_4D_COLOR_TEXTURE, feedback.as_mut_ptr());
        glRenderMode(GL_FEEDBACK);
        draw(&vertices, mode, feed, &mut Rng(u64::from(draw_seed) | 1));
        let n = glRenderMode(GL_RENDER);
        assert!(n >= 0, "seed {seed}: the feedback buffer overflowed");
        let mut values: Vec<u32> = feedback[..n as usize].iter().map(|v| v.to_bits()).collect();
        if matches!(scenes, Scenes::Small | Scenes::Plain | Scenes::Tiny) {
            let mut hits = vec![0u32; 4096];
            glSelectBuffer(hits.len() as i32, hits.as_mut_ptr());
            glRenderMode(GL_SELECT);
            draw(&vertices, mode, feed, &mut Rng(u64::from(draw_seed) | 1));
            let records = glRenderMode(GL_RENDER);
            assert!(records >= 0, "seed {seed}: the selection buffer overflowed");
            values.push(records as u32);
            values.extend(&hits);
        }
        assert_eq!(glGetError(), GL_NO_ERROR, "seed {seed}");
        let batched = with_current("test", 0, |os| os.gl.batched_vertices());
        let columns = with_current("test", 0, |os| os.gl.column_triangles());
        OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(ctx);
        (buffer, values, batched, columns)
    }

    #[test]
    fn the_batched_front_end_gives_the_bytes_of_the_scalar_one() {
        let (mut batched_scenes, mut drawn) = (0, 0);
        for seed in 0..300 {
            let (pixels, feedback, batched, _) = render(seed, false, Scenes::Any);
            let (scalar_pixels, scalar_feedback, none, _) = render(seed, true, Scenes::Any);
            assert_eq!(none, 0, "seed {seed}: the scalar path batched vertices");
            assert!(pixels == scalar_pixels, "seed {seed}: the pictures differ");
            assert!(feedback == scalar_feedback, "seed {seed}: the feedback differs");
            batched_scenes += usize::from(batched > 0);
            drawn += usize::from(pixels.chunks_exact(4).any(|p| p[..3] != [26, 26, 26]));
        }
        // Most scenes go through the batch (not those lit under colour
        // material) and draw something.
        assert!(batched_scenes > 200, "{batched_scenes} scenes batched");
        assert!(drawn > 200, "{drawn} scenes drew something");
    }

    /// Points outside the view volume are culled by the batch's clip tests
    /// in lanes, never written or clipped one by one: the same points are
    /// drawn and fed back as by the scalar path, which clips each.
    #[test]
    fn points_outside_the_view_volume_are_culled_as_the_scalar_path_clips_them() {
        let (mut batched_scenes, mut drawn, mut culled) = (0, 0, 0);
        for seed in 0..120 {
            let (pixels, feedback, batched, _) = render(seed, false, Scenes::FarPoints);
            let (scalar_pixels, scalar_feedback, _, _) = render(seed, true, Scenes::FarPoints);
            assert!(pixels == scalar_pixels, "seed {seed}: the pictures differ");
            assert!(feedback == scalar_feedback, "seed {seed}: the feedback differs");
            // GL_4D_COLOR_TEXTURE: a point token and 12 values.
            let points = feedback.len() / 13;
            batched_scenes += usize::from(batched > 0);
            drawn += usize::from(points > 0);
            culled += usize::from(batched > 0 && (points as u64) < batched / 2);
        }
        assert!(batched_scenes > 80, "{batched_scenes} scenes batched");
        assert!(drawn > 40, "{drawn} scenes drew a point");
        assert!(culled > 40, "{culled} scenes lost most points to clipping");
    }

    /// Many small primitives (a `glBegin`/`glEnd` per triangle, as the
    /// lecture's sphere draws) share the batch across their `glEnd` and
    /// `glBegin`, and whatever comes between them ends it in time: the same
    /// pixels, feedback and selection hits as the scalar path.
    #[test]
    fn small_primitives_held_in_the_batch_give_the_bytes_of_the_scalar_path() {
        let (mut batched_scenes, mut drawn, mut hits) = (0, 0, 0);
        for seed in 0..300 {
            let (pixels, feedback, batched, _) = render(seed, false, Scenes::Small);
            let (scalar_pixels, scalar_feedback, none, _) = render(seed, true, Scenes::Small);
            assert_eq!(none, 0, "seed {seed}: the scalar path batched vertices");
            assert!(pixels == scalar_pixels, "seed {seed}: the pictures differ");
            assert!(
                feedback == scalar_feedback,
                "seed {seed}: the feedback or selection differs"
            );
            batched_scenes += usize::from(batched > 0);
            drawn += usize::from(pixels.chunks_exact(4).any(|p| p[..3] != [26, 26, 26]));
            hits += usize::from(feedback.len() > 4096 && feedback[feedback.len() - 4097] > 1);
        }
        assert!(batched_scenes > 200, "{batched_scenes} scenes batched");
        assert!(drawn > 200, "{drawn} scenes drew something");
        assert!(hits > 50, "{hits} scenes had more than one selection hit");
    }

    /// Unclipped triangles of `GL_TRIANGLES` drawn from the batch's columns
    /// (their vertices never written out), culled or two-sided, flat with
    /// either provoking vertex, across batches, from arrays, lists and
    /// small primitives, beside clipped ones that are assembled: the same
    /// pixels, feedback and selection hits as the scalar path, whose
    /// triangles take the rasterizer's general fill.
    #[test]
    fn triangles_from_the_batch_columns_give_the_bytes_of_the_scalar_path() {
        columns_give_the_bytes_of_the_scalar_path(Scenes::Plain, 300, 100, 200);
    }

    /// [`triangles_from_the_batch_columns_give_the_bytes_of_the_scalar_path`]
    /// for triangles of a pixel or two, many of them covering no pixel
    /// centre, or culled, across batches (a batch of `GL_TRIANGLES` takes
    /// whole triangles only) and small primitives: the short way's bounds,
    /// taken before its state, cull what the general fill culls.
    #[test]
    fn tiny_triangles_from_the_batch_columns_give_the_bytes_of_the_scalar_path() {
        columns_give_the_bytes_of_the_scalar_path(Scenes::Tiny, 200, 80, 80);
    }

    /// Renders `seeds` random scenes of `scenes` through the batch and the
    /// scalar path and asserts the same pixels, feedback and selection;
    /// more than `min_columns` of them must draw triangles from the columns
    /// and more than `min_drawn` must draw something.
    fn columns_give_the_bytes_of_the_scalar_path(scenes: Scenes, seeds: u64, min_columns: usize, min_drawn: usize) {
        let (mut column_scenes, mut drawn) = (0, 0);
        for seed in 0..seeds {
            let (pixels, feedback, _, columns) = render(seed, false, scenes);
            let (scalar_pixels, scalar_feedback, none, no_columns) = render(seed, true, scenes);
            assert_eq!(
                (none, no_columns),
                (0, 0),
                "seed {seed}: the scalar path batched vertices"
            );
            assert!(pixels == scalar_pixels, "seed {seed}: the pictures differ");
            assert!(
                feedback == scalar_feedback,
                "seed {seed}: the feedback or selection differs"
            );
            column_scenes += usize::from(columns > 0);
            drawn += usize::from(pixels.chunks_exact(4).any(|p| p[..3] != [26, 26, 26]));
        }
        assert!(
            column_scenes > min_columns,
            "{column_scenes} scenes drew triangles from the columns"
        );
        assert!(drawn > min_drawn, "{drawn} scenes drew something");
    }
}
