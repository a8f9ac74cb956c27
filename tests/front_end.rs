//! The vertex front end's shortcuts give the bytes of the long way: a
//! `glDrawElements` whose vertices are shared (each processed once) draws
//! exactly what the same vertices sent one by one with `glBegin`/`glEnd`
//! draw, lit, with colour material and per-vertex colours and normals; and
//! a `glColor` under colour material (noted, lit from the vertex's colour)
//! draws what a `glMaterial` of that colour before each vertex draws (a
//! material write, the material × light products made again).

use std::ptr;

use softgl::abi::gl::*;
use softgl::abi::osmesa::*;
use softgl::abi::types::*;
use softgl::ffi::gl::arrays::{glColorPointer, glDrawElements, glEnableClientState, glNormalPointer, glVertexPointer};
use softgl::ffi::gl::attrib::{glBegin, glEnd};
use softgl::ffi::gl::attribs::{glColor4fv, glNormal3fv, glVertex3fv};
use softgl::ffi::gl::framebuffer::{glClear, glFinish};
use softgl::ffi::gl::lighting::{glColorMaterial, glLightf, glLightfv, glMaterialf, glMaterialfv};
use softgl::ffi::gl::matrix::{glLoadIdentity, glMatrixMode, glRotatef};
use softgl::ffi::gl::query::glGetError;
use softgl::ffi::gl::state::{glClearColor, glDisable, glEnable};
use softgl::ffi::osmesa::{OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaMakeCurrent};

const SIZE: usize = 64;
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
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, ptr::null_mut());
    assert!(!ctx.is_null());
    let mut buffer = vec![0u8; SIZE * SIZE * 4];
    assert_eq!(
        OSMesaMakeCurrent(
            ctx,
            buffer.as_mut_ptr().cast(),
            GL_UNSIGNED_BYTE,
            SIZE as i32,
            SIZE as i32
        ),
        GL_TRUE
    );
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
