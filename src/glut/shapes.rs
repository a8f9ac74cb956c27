//! GLUT's geometric shapes, built exactly as freeglut 3 builds them: the same
//! vertex and normal arrays (computed with the same float arithmetic), the
//! same primitives and index order. freeglut draws them with vertex arrays
//! (`glDrawArrays`/`glDrawElements`); softgl sends the same vertices, in the
//! same order, through immediate mode (`glBegin`/`glNormal3f`/`glVertex3f`
//! for each array element), which is what those calls mean. Either way the
//! GL sees the same primitives, so the pictures agree with freeglut's.
//!
//! Shapes leave the current normal and texture coordinates as they found
//! them (as drawing from arrays does in Mesa).
//!
//! The solid of revolution conventions (freeglut's): slices go around +z
//! clockwise seen from +z (the circle tables run backwards), stacks from the
//! base (z = 0) up, or from +z down for the sphere.

use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::client::{GlSink, Immediate, gl};

/// One draw call: a primitive over array elements.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    pub mode: GLenum,
    pub indices: Vec<u32>,
}

/// A shape as freeglut hands it to the GL: arrays and draw calls.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub vertices: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    /// Texture coordinates, when the shape has them (the solid teaset).
    pub texcoords: Vec<[f32; 2]>,
    pub parts: Vec<Part>,
    /// Solid shapes can show their normals (GLUT_GEOMETRY_VISUALIZE_NORMALS).
    pub solid: bool,
}

impl Mesh {
    fn part(&mut self, mode: GLenum, indices: impl IntoIterator<Item = u32>) {
        self.parts.push(Part {
            mode,
            indices: indices.into_iter().collect(),
        });
    }

    /// Draw calls of `count` consecutive indices each, from `indices`.
    fn parts_of(&mut self, mode: GLenum, indices: &[u32], count: usize) {
        if count == 0 {
            return;
        }
        for chunk in indices.chunks(count) {
            self.part(mode, chunk.iter().copied());
        }
    }

    /// Line strips of `count` consecutive indices each.
    pub fn parts_of_strips(&mut self, indices: &[u32], count: usize) {
        self.parts_of(GL_LINE_STRIP, indices, count);
    }

    /// Sends the draw calls as immediate-mode primitives. Indices wrap at
    /// 2^16, as freeglut's 16-bit index arrays do for very fine shapes.
    pub fn emit(&self, out: &mut impl Immediate) {
        for p in &self.parts {
            out.begin(p.mode);
            for &i in &p.indices {
                let i = (i & 0xffff) as usize;
                if let Some(t) = self.texcoords.get(i) {
                    out.tex_coord(t[0], t[1]);
                }
                let n = self.normals[i];
                out.normal(n[0], n[1], n[2]);
                let v = self.vertices[i];
                out.vertex(v[0], v[1], v[2]);
            }
            out.end();
        }
    }

    /// freeglut's normal visualisation: a line from each vertex a quarter of
    /// its normal long, drawn after the shape.
    pub fn emit_normals(&self, out: &mut impl Immediate) {
        out.begin(GL_LINES);
        for (v, n) in self.vertices.iter().zip(&self.normals) {
            out.vertex(v[0], v[1], v[2]);
            out.vertex(v[0] + n[0] / 4.0, v[1] + n[1] / 4.0, v[2] + n[2] / 4.0);
        }
        out.end();
    }
}

/// Draws a mesh through the GL, keeping the current normal and texture
/// coordinates, optionally with its normals shown in the inverse of the
/// current colour (drawn, as by freeglut, with the current normal as it was
/// before the shape).
pub fn draw(mesh: &Mesh, show_normals: bool) {
    let g = gl();
    let normal = g.get_float4(GL_CURRENT_NORMAL);
    let tex = g.get_float4(GL_CURRENT_TEXTURE_COORDS);
    mesh.emit(&mut GlSink);
    if let (Some(n), Some(t)) = (normal, tex) {
        g.set_normal_and_tex(n, t);
    }
    if show_normals
        && mesh.solid
        && let Some(c) = g.get_float4(GL_CURRENT_COLOR)
    {
        g.color([1.0 - c[0], 1.0 - c[1], 1.0 - c[2], c[3]]);
        mesh.emit_normals(&mut GlSink);
        g.color(c);
    }
}

/// Why a shape cannot be made: freeglut's allocation of a negative size
/// fails, which it reports as a fatal error naming the function.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ShapeError(pub &'static str);

impl ShapeError {
    pub fn message(&self) -> String {
        format!("Failed to allocate memory in {}", self.0)
    }
}

pub type ShapeResult = Result<Mesh, ShapeError>;

/// A negative element count, which freeglut's malloc refuses.
fn check_count(n: i64, function: &'static str) -> Result<usize, ShapeError> {
    usize::try_from(n).map_err(|_| ShapeError(function))
}

// ---- polyhedra ---------------------------------------------------------------

/// A polyhedron as freeglut's tables give it: vertices, one normal per
/// face, and each face's vertex indices (counter-clockwise from outside).
struct Polyhedron {
    vertices: &'static [[f32; 3]],
    normals: &'static [[f32; 3]],
    faces: &'static [u8],
    edges_per_face: usize,
}

#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's own digits
const CUBE: Polyhedron = Polyhedron {
    vertices: &[
        [0.5, 0.5, 0.5],
        [-0.5, 0.5, 0.5],
        [-0.5, -0.5, 0.5],
        [0.5, -0.5, 0.5],
        [0.5, -0.5, -0.5],
        [0.5, 0.5, -0.5],
        [-0.5, 0.5, -0.5],
        [-0.5, -0.5, -0.5],
    ],
    normals: &[
        [0.0, 0.0, 1.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
    ],
    faces: &[0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1, 1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5],
    edges_per_face: 4,
};

// The dodecahedron's vertices are (±x, 0, ±z), (±1, ±1, ±1), (0, ±z, ±x)
// and (±z, ±x, 0) with x = (√5 − 1)/2 and z = (√5 + 1)/2.
#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's own digits
const DODECAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [0.0, 1.618_033_988_75, 0.618_033_988_75],
        [-1.0, 1.0, 1.0],
        [-0.618_033_988_75, 0.0, 1.618_033_988_75],
        [0.618_033_988_75, 0.0, 1.618_033_988_75],
        [1.0, 1.0, 1.0],
        [0.0, 1.618_033_988_75, -0.618_033_988_75],
        [1.0, 1.0, -1.0],
        [0.618_033_988_75, 0.0, -1.618_033_988_75],
        [-0.618_033_988_75, 0.0, -1.618_033_988_75],
        [-1.0, 1.0, -1.0],
        [0.0, -1.618_033_988_75, 0.618_033_988_75],
        [1.0, -1.0, 1.0],
        [-1.0, -1.0, 1.0],
        [0.0, -1.618_033_988_75, -0.618_033_988_75],
        [-1.0, -1.0, -1.0],
        [1.0, -1.0, -1.0],
        [1.618_033_988_75, -0.618_033_988_75, 0.0],
        [1.618_033_988_75, 0.618_033_988_75, 0.0],
        [-1.618_033_988_75, 0.618_033_988_75, 0.0],
        [-1.618_033_988_75, -0.618_033_988_75, 0.0],
    ],
    normals: &[
        [0.0, 0.525_731_112_119, 0.850_650_808_354],
        [0.0, 0.525_731_112_119, -0.850_650_808_354],
        [0.0, -0.525_731_112_119, 0.850_650_808_354],
        [0.0, -0.525_731_112_119, -0.850_650_808_354],
        [0.850_650_808_354, 0.0, 0.525_731_112_119],
        [-0.850_650_808_354, 0.0, 0.525_731_112_119],
        [0.850_650_808_354, 0.0, -0.525_731_112_119],
        [-0.850_650_808_354, 0.0, -0.525_731_112_119],
        [0.525_731_112_119, 0.850_650_808_354, 0.0],
        [0.525_731_112_119, -0.850_650_808_354, 0.0],
        [-0.525_731_112_119, 0.850_650_808_354, 0.0],
        [-0.525_731_112_119, -0.850_650_808_354, 0.0],
    ],
    faces: &[
        0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 2, 12, 13, 14, 8, 7, 15, 3, 11, 16, 17, 4, 2, 1, 18, 19, 12, 7, 6, 17,
        16, 15, 8, 14, 19, 18, 9, 17, 6, 5, 0, 4, 16, 11, 10, 13, 15, 18, 1, 0, 5, 9, 19, 14, 13, 10, 12,
    ],
    edges_per_face: 5,
};

#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's own digits
const ICOSAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [1.0, 0.0, 0.0],
        [0.447_213_595_500, 0.894_427_191_000, 0.0],
        [0.447_213_595_500, 0.276_393_202_252, 0.850_650_808_354],
        [0.447_213_595_500, -0.723_606_797_748, 0.525_731_112_119],
        [0.447_213_595_500, -0.723_606_797_748, -0.525_731_112_119],
        [0.447_213_595_500, 0.276_393_202_252, -0.850_650_808_354],
        [-0.447_213_595_500, -0.894_427_191_000, 0.0],
        [-0.447_213_595_500, -0.276_393_202_252, 0.850_650_808_354],
        [-0.447_213_595_500, 0.723_606_797_748, 0.525_731_112_119],
        [-0.447_213_595_500, 0.723_606_797_748, -0.525_731_112_119],
        [-0.447_213_595_500, -0.276_393_202_252, -0.850_650_808_354],
        [-1.0, 0.0, 0.0],
    ],
    normals: &[
        [0.760_845_213_037_948, 0.470_228_201_835_026, 0.341_640_786_498_800],
        [0.760_845_213_036_861, -0.179_611_190_632_978, 0.552_786_404_500_000],
        [0.760_845_213_033_849, -0.581_234_022_404_097, 0.0],
        [0.760_845_213_036_861, -0.179_611_190_632_978, -0.552_786_404_500_000],
        [0.760_845_213_037_948, 0.470_228_201_835_026, -0.341_640_786_498_800],
        [0.179_611_190_628_666, 0.760_845_213_037_948, 0.552_786_404_498_399],
        [0.179_611_190_634_277, -0.290_617_011_204_044, 0.894_427_191_000_000],
        [0.179_611_190_633_958, -0.940_456_403_667_806, 0.0],
        [0.179_611_190_634_278, -0.290_617_011_204_044, -0.894_427_191_000_000],
        [0.179_611_190_628_666, 0.760_845_213_037_948, -0.552_786_404_498_399],
        [-0.179_611_190_633_958, 0.940_456_403_667_806, 0.0],
        [-0.179_611_190_634_277, 0.290_617_011_204_044, 0.894_427_191_000_000],
        [-0.179_611_190_628_666, -0.760_845_213_037_948, 0.552_786_404_498_399],
        [-0.179_611_190_628_666, -0.760_845_213_037_948, -0.552_786_404_498_399],
        [-0.179_611_190_634_277, 0.290_617_011_204_044, -0.894_427_191_000_000],
        [-0.760_845_213_036_861, 0.179_611_190_632_978, -0.552_786_404_500_000],
        [-0.760_845_213_033_849, 0.581_234_022_404_097, 0.0],
        [-0.760_845_213_036_861, 0.179_611_190_632_978, 0.552_786_404_500_000],
        [-0.760_845_213_037_948, -0.470_228_201_835_026, 0.341_640_786_498_800],
        [-0.760_845_213_037_948, -0.470_228_201_835_026, -0.341_640_786_498_800],
    ],
    faces: &[
        0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 1, 1, 8, 2, 2, 7, 3, 3, 6, 4, 4, 10, 5, 5, 9, 1, 1, 9, 8, 2, 8, 7, 3,
        7, 6, 4, 6, 10, 5, 10, 9, 11, 9, 10, 11, 8, 9, 11, 7, 8, 11, 6, 7, 11, 10, 6,
    ],
    edges_per_face: 3,
};

#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's own digits
const OCTAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
    ],
    // ±√(1/3) in each coordinate.
    normals: &[
        [0.577_350_269_189, 0.577_350_269_189, 0.577_350_269_189],
        [0.577_350_269_189, 0.577_350_269_189, -0.577_350_269_189],
        [0.577_350_269_189, -0.577_350_269_189, 0.577_350_269_189],
        [0.577_350_269_189, -0.577_350_269_189, -0.577_350_269_189],
        [-0.577_350_269_189, 0.577_350_269_189, 0.577_350_269_189],
        [-0.577_350_269_189, 0.577_350_269_189, -0.577_350_269_189],
        [-0.577_350_269_189, -0.577_350_269_189, 0.577_350_269_189],
        [-0.577_350_269_189, -0.577_350_269_189, -0.577_350_269_189],
    ],
    faces: &[0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4],
    edges_per_face: 3,
};

#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's own digits
const RHOMBIC_DODECAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [0.0, 0.0, 1.0],
        [0.707_106_781_187, 0.0, 0.5],
        [0.0, 0.707_106_781_187, 0.5],
        [-0.707_106_781_187, 0.0, 0.5],
        [0.0, -0.707_106_781_187, 0.5],
        [0.707_106_781_187, 0.707_106_781_187, 0.0],
        [-0.707_106_781_187, 0.707_106_781_187, 0.0],
        [-0.707_106_781_187, -0.707_106_781_187, 0.0],
        [0.707_106_781_187, -0.707_106_781_187, 0.0],
        [0.707_106_781_187, 0.0, -0.5],
        [0.0, 0.707_106_781_187, -0.5],
        [-0.707_106_781_187, 0.0, -0.5],
        [0.0, -0.707_106_781_187, -0.5],
        [0.0, 0.0, -1.0],
    ],
    normals: &[
        [0.353_553_390_594, 0.353_553_390_594, 0.5],
        [-0.353_553_390_594, 0.353_553_390_594, 0.5],
        [-0.353_553_390_594, -0.353_553_390_594, 0.5],
        [0.353_553_390_594, -0.353_553_390_594, 0.5],
        [0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.353_553_390_594, 0.353_553_390_594, -0.5],
        [-0.353_553_390_594, 0.353_553_390_594, -0.5],
        [-0.353_553_390_594, -0.353_553_390_594, -0.5],
        [0.353_553_390_594, -0.353_553_390_594, -0.5],
    ],
    faces: &[
        0, 1, 5, 2, 0, 2, 6, 3, 0, 3, 7, 4, 0, 4, 8, 1, 5, 10, 6, 2, 6, 11, 7, 3, 7, 12, 8, 4, 8, 9, 5, 1, 5, 9, 13,
        10, 6, 10, 13, 11, 7, 11, 13, 12, 8, 12, 13, 9,
    ],
    edges_per_face: 4,
};

// Vertices on the unit sphere, (1, 0, 0), (−1/3, 2√2/3, 0),
// (−1/3, −√2/3, ±√6/3); each face's normal is minus the opposite vertex.
#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's own digits
const TETRAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [1.0, 0.0, 0.0],
        [-0.333_333_333_333, 0.942_809_041_582, 0.0],
        [-0.333_333_333_333, -0.471_404_520_791, 0.816_496_580_928],
        [-0.333_333_333_333, -0.471_404_520_791, -0.816_496_580_928],
    ],
    normals: &[
        [-1.0, 0.0, 0.0],
        [0.333_333_333_333, -0.942_809_041_582, 0.0],
        [0.333_333_333_333, 0.471_404_520_791, -0.816_496_580_928],
        [0.333_333_333_333, 0.471_404_520_791, 0.816_496_580_928],
    ],
    faces: &[1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2],
    edges_per_face: 3,
};

/// How a face of four or five vertices is cut into triangles (fans from
/// the first vertex, keeping the winding).
const QUAD_TRIANGLES: [u32; 6] = [0, 1, 2, 0, 2, 3];
const PENTAGON_TRIANGLES: [u32; 9] = [0, 1, 2, 0, 2, 4, 4, 2, 3];

/// A polyhedron with its vertices scaled by `scale`: one array element per
/// face corner (each with its face's normal); solid as triangles (faces of
/// more than three corners cut by index), wire as a loop per face.
fn polyhedron(p: &Polyhedron, scale: f32, wire: bool) -> Mesh {
    let k = p.edges_per_face;
    let mut m = Mesh {
        solid: !wire,
        ..Mesh::default()
    };
    for (face, corners) in p.faces.chunks(k).enumerate() {
        for &c in corners {
            let v = p.vertices[c as usize];
            m.vertices.push(if scale == 1.0 {
                v
            } else {
                [scale * v[0], scale * v[1], scale * v[2]]
            });
            m.normals.push(p.normals[face]);
        }
    }
    let corners = m.vertices.len() as u32;
    if wire {
        let all: Vec<u32> = (0..corners).collect();
        m.parts_of(GL_LINE_LOOP, &all, k);
    } else {
        let cut: &[u32] = match k {
            4 => &QUAD_TRIANGLES,
            5 => &PENTAGON_TRIANGLES,
            _ => &[],
        };
        if cut.is_empty() {
            m.part(GL_TRIANGLES, 0..corners);
        } else {
            let faces = corners / k as u32;
            m.part(
                GL_TRIANGLES,
                (0..faces).flat_map(|f| cut.iter().map(move |c| f * k as u32 + c)),
            );
        }
    }
    m
}

/// `glutSolidCube` / `glutWireCube`.
pub fn cube(size: f64, wire: bool) -> Mesh {
    polyhedron(&CUBE, size as f32, wire)
}

pub fn tetrahedron(wire: bool) -> Mesh {
    polyhedron(&TETRAHEDRON, 1.0, wire)
}

pub fn octahedron(wire: bool) -> Mesh {
    polyhedron(&OCTAHEDRON, 1.0, wire)
}

pub fn dodecahedron(wire: bool) -> Mesh {
    polyhedron(&DODECAHEDRON, 1.0, wire)
}

pub fn icosahedron(wire: bool) -> Mesh {
    polyhedron(&ICOSAHEDRON, 1.0, wire)
}

pub fn rhombic_dodecahedron(wire: bool) -> Mesh {
    polyhedron(&RHOMBIC_DODECAHEDRON, 1.0, wire)
}

/// `glutSolidSierpinskiSponge` / `glutWireSierpinskiSponge`: `levels`
/// times, a tetrahedron is replaced by four of half its size at its
/// corners; what is drawn are the 4^levels tetrahedra left.
pub fn sierpinski_sponge(levels: i32, offset: [f64; 3], scale: f64, wire: bool) -> Mesh {
    let mut m = Mesh {
        solid: !wire,
        ..Mesh::default()
    };
    if levels < 0 {
        return m;
    }
    sponge_level(levels, offset, scale as f32, &mut m);
    let all: Vec<u32> = (0..m.vertices.len() as u32).collect();
    if wire {
        m.parts_of(GL_LINE_LOOP, &all, 3);
    } else {
        m.part(GL_TRIANGLES, all);
    }
    m
}

fn sponge_level(levels: i32, offset: [f64; 3], scale: f32, m: &mut Mesh) {
    let t = &TETRAHEDRON;
    if levels == 0 {
        for (face, corners) in t.faces.chunks(3).enumerate() {
            for &c in corners {
                let v = t.vertices[c as usize];
                m.vertices.push([
                    offset[0] as f32 + scale * v[0],
                    offset[1] as f32 + scale * v[1],
                    offset[2] as f32 + scale * v[2],
                ]);
                m.normals.push(t.normals[face]);
            }
        }
        return;
    }
    // The corners' offsets are kept in double so rounding does not build up.
    let half = scale / 2.0;
    for v in t.vertices {
        let corner = [
            offset[0] + f64::from(half * v[0]),
            offset[1] + f64::from(half * v[1]),
            offset[2] + f64::from(half * v[2]),
        ];
        sponge_level(levels - 1, corner, half, m);
    }
}

// ---- solids of revolution ----------------------------------------------------

/// freeglut's circle table: sin and cos at `|n| + 1` equal steps around the
/// circle (half of it when `half`), the last a copy of the first (or exactly
/// −1 for the half circle). A negative `n` runs the other way round.
fn circle_table(n: i32, half: bool) -> (Vec<f32>, Vec<f32>) {
    let size = n.unsigned_abs() as usize;
    let turns: f32 = if half { 1.0 } else { 2.0 };
    let angle = turns * std::f32::consts::PI / (if n == 0 { 1 } else { n }) as f32;
    let mut sin = vec![0.0f32; size + 1];
    let mut cos = vec![0.0f32; size + 1];
    sin[0] = 0.0;
    cos[0] = 1.0;
    for i in 1..size {
        let a = f64::from(angle * i as f32);
        sin[i] = a.sin() as f32;
        cos[i] = a.cos() as f32;
    }
    if half {
        sin[size] = 0.0;
        cos[size] = -1.0;
    } else {
        sin[size] = sin[0];
        cos[size] = cos[0];
    }
    (sin, cos)
}

/// `glutSolidSphere` / `glutWireSphere`: a vertex at each pole and
/// `stacks − 1` rings of `slices`; solid as one triangle strip per stack,
/// wire as a line strip per slice (pole to pole) and a loop per ring.
pub fn sphere(radius: f64, slices: i32, stacks: i32, wire: bool) -> ShapeResult {
    let radius = radius as f32;
    let mut m = Mesh {
        solid: !wire,
        ..Mesh::default()
    };
    if slices == 0 || stacks < 2 {
        return Ok(m);
    }
    let count = check_count(i64::from(slices) * i64::from(stacks - 1) + 2, "fghGenerateSphere")?;
    if slices < 0 {
        // freeglut's index buffers are then empty or garbage; draw nothing.
        return Ok(m);
    }
    let (s, st) = (slices as u32, stacks as u32);
    let (sin1, cos1) = circle_table(-slices, false);
    let (sin2, cos2) = circle_table(stacks, true);
    m.vertices.push([0.0, 0.0, radius]);
    m.normals.push([0.0, 0.0, 1.0]);
    for i in 1..stacks as usize {
        for j in 0..slices as usize {
            let (x, y, z) = (cos1[j] * sin2[i], sin1[j] * sin2[i], cos2[i]);
            m.vertices.push([x * radius, y * radius, z * radius]);
            m.normals.push([x, y, z]);
        }
    }
    m.vertices.push([0.0, 0.0, -radius]);
    m.normals.push([0.0, 0.0, -1.0]);
    let last = count as u32 - 1;

    if wire {
        for i in 0..s {
            let meridian = std::iter::once(0)
                .chain((0..st - 1).map(|j| 1 + i + j * s))
                .chain(std::iter::once(last));
            m.part(GL_LINE_STRIP, meridian);
        }
        for i in 0..st - 1 {
            m.part(GL_LINE_LOOP, (0..s).map(|j| 1 + i * s + j));
        }
    } else {
        let mut top = Vec::new();
        for j in 0..s {
            top.extend([j + 1, 0]);
        }
        top.extend([1, 0]);
        m.part(GL_TRIANGLE_STRIP, top);
        for i in 0..st - 2 {
            let offset = 1 + i * s;
            let mut strip = Vec::new();
            for j in 0..s {
                strip.extend([offset + j + s, offset + j]);
            }
            strip.extend([offset + s, offset]);
            m.part(GL_TRIANGLE_STRIP, strip);
        }
        let offset = 1 + (st - 2) * s;
        let mut bottom = Vec::new();
        for j in 0..s {
            bottom.extend([last, offset + j]);
        }
        bottom.extend([last, offset]);
        m.part(GL_TRIANGLE_STRIP, bottom);
    }
    Ok(m)
}

/// The strips of a cone or cylinder side and its base disk: the disk
/// around vertex 0 from ring 1, then a strip between each ring k and k + 1
/// for k in 1..=`bands` (rings of `s` vertices from index 1).
fn revolution_strips(m: &mut Mesh, s: u32, bands: u32) {
    let mut disk = Vec::new();
    for j in 0..s {
        disk.extend([0, j + 1]);
    }
    disk.extend([0, 1]);
    m.part(GL_TRIANGLE_STRIP, disk);
    for i in 0..bands {
        let offset = 1 + (i + 1) * s;
        let mut strip = Vec::new();
        for j in 0..s {
            strip.extend([offset + j, offset + j + s]);
        }
        strip.extend([offset, offset + s]);
        m.part(GL_TRIANGLE_STRIP, strip);
    }
}

/// `glutSolidCone` / `glutWireCone`: base disk at z = 0, side rings from the
/// base up to the apex; wire as the slice lines (base to apex) and a loop
/// per stack.
pub fn cone(base: f64, height: f64, slices: i32, stacks: i32, wire: bool) -> ShapeResult {
    let (base, height) = (base as f32, height as f32);
    let mut m = Mesh {
        solid: !wire,
        ..Mesh::default()
    };
    let divisions = if stacks > 0 { stacks } else { 1 } as f32;
    let z_step = height / divisions;
    let r_step = base / divisions;
    let cos_n = (f64::from(height) / f64::from(height * height + base * base).sqrt()) as f32;
    let sin_n = (f64::from(base) / f64::from(height * height + base * base).sqrt()) as f32;
    if slices == 0 || stacks < 1 {
        return Ok(m);
    }
    check_count(i64::from(slices) * i64::from(stacks + 2) + 1, "fghGenerateCone")?;
    if slices < 0 {
        return Ok(m);
    }
    let (sin, cos) = circle_table(-slices, false);
    let n = slices as usize;
    let (mut z, mut r) = (0.0f32, base);
    m.vertices.push([0.0, 0.0, z]);
    m.normals.push([0.0, 0.0, -1.0]);
    for j in 0..n {
        m.vertices.push([cos[j] * r, sin[j] * r, z]);
        m.normals.push([0.0, 0.0, -1.0]);
    }
    for _ in 0..=stacks {
        for j in 0..n {
            m.vertices.push([cos[j] * r, sin[j] * r, z]);
            m.normals.push([cos[j] * cos_n, sin[j] * cos_n, sin_n]);
        }
        z += z_step;
        r -= r_step;
    }
    let (s, st) = (slices as u32, stacks as u32);
    if wire {
        m.part(GL_LINES, (0..s).flat_map(|i| [1 + i + s, 1 + i + (st + 1) * s]));
        for i in 0..st {
            let offset = 1 + (i + 1) * s;
            m.part(GL_LINE_LOOP, (0..s).map(|j| offset + j));
        }
    } else {
        revolution_strips(&mut m, s, st);
    }
    Ok(m)
}

/// `glutSolidCylinder` / `glutWireCylinder`: along +z from 0 to `height`,
/// with both end disks; wire as the slice lines and a loop per stack edge.
pub fn cylinder(radius: f64, height: f64, slices: i32, stacks: i32, wire: bool) -> ShapeResult {
    let (radius, height) = (radius as f32, height as f32);
    let mut m = Mesh {
        solid: !wire,
        ..Mesh::default()
    };
    let z_step = height / if stacks > 0 { stacks } else { 1 } as f32;
    if slices == 0 || stacks < 1 {
        return Ok(m);
    }
    let count = check_count(i64::from(slices) * i64::from(stacks + 3) + 2, "fghGenerateCylinder")?;
    if slices < 0 {
        return Ok(m);
    }
    let (sin, cos) = circle_table(-slices, false);
    let n = slices as usize;
    let mut z = 0.0f32;
    m.vertices.push([0.0, 0.0, 0.0]);
    m.normals.push([0.0, 0.0, -1.0]);
    for j in 0..n {
        m.vertices.push([cos[j] * radius, sin[j] * radius, z]);
        m.normals.push([0.0, 0.0, -1.0]);
    }
    for _ in 0..=stacks {
        for j in 0..n {
            m.vertices.push([cos[j] * radius, sin[j] * radius, z]);
            m.normals.push([cos[j], sin[j], 0.0]);
        }
        z += z_step;
    }
    z -= z_step;
    for j in 0..n {
        m.vertices.push([cos[j] * radius, sin[j] * radius, z]);
        m.normals.push([0.0, 0.0, 1.0]);
    }
    m.vertices.push([0.0, 0.0, height]);
    m.normals.push([0.0, 0.0, 1.0]);
    let (s, st) = (slices as u32, stacks as u32);
    let last = count as u32 - 1;
    if wire {
        m.part(GL_LINES, (0..s).flat_map(|i| [1 + i + s, 1 + i + (st + 1) * s]));
        for i in 0..=st {
            let offset = 1 + (i + 1) * s;
            m.part(GL_LINE_LOOP, (0..s).map(|j| offset + j));
        }
    } else {
        revolution_strips(&mut m, s, st);
        let offset = 1 + (st + 2) * s;
        let mut top = Vec::new();
        for j in 0..s {
            top.extend([offset + j, last]);
        }
        top.extend([offset, last]);
        m.part(GL_TRIANGLE_STRIP, top);
    }
    Ok(m)
}

/// `glutSolidTorus` / `glutWireTorus`: `rings` circles of `sides` vertices
/// around the z axis; solid as a strip per side, wire as a loop per ring and
/// per side.
pub fn torus(inner: f64, outer: f64, sides: i32, rings: i32, wire: bool) -> ShapeResult {
    let (inner, outer) = (inner as f32, outer as f32);
    let mut m = Mesh {
        solid: !wire,
        ..Mesh::default()
    };
    if sides < 2 || rings < 2 {
        return Ok(m);
    }
    let (sin_psi, cos_psi) = circle_table(rings, false);
    let (sin_phi, cos_phi) = circle_table(-sides, false);
    for j in 0..rings as usize {
        for i in 0..sides as usize {
            let r = outer + cos_phi[i] * inner;
            m.vertices.push([cos_psi[j] * r, sin_psi[j] * r, sin_phi[i] * inner]);
            m.normals
                .push([cos_psi[j] * cos_phi[i], sin_psi[j] * cos_phi[i], sin_phi[i]]);
        }
    }
    let (ns, nr) = (sides as u32, rings as u32);
    if wire {
        for j in 0..nr {
            m.part(GL_LINE_LOOP, (0..ns).map(|i| j * ns + i));
        }
        for i in 0..ns {
            m.part(GL_LINE_LOOP, (0..nr).map(|j| j * ns + i));
        }
    } else {
        for i in 0..ns {
            // The next side, wrapping round after the last.
            let next = if i == ns - 1 { 0 } else { i + 1 };
            let mut strip = Vec::new();
            for j in 0..nr {
                strip.extend([j * ns + i, j * ns + next]);
            }
            strip.extend([i, next]);
            m.part(GL_TRIANGLE_STRIP, strip);
        }
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_tables_close_and_run_backwards_for_negative_counts() {
        let (s, c) = circle_table(4, false);
        assert_eq!(s.len(), 5);
        assert_eq!((s[0], c[0]), (s[4], c[4]));
        assert!(s[1] > 0.99 && c[1].abs() < 1e-6);
        let (s, _) = circle_table(-4, false);
        assert!(s[1] < -0.99);
        let (s, c) = circle_table(3, true);
        assert_eq!((s[3], c[3]), (0.0, -1.0));
    }

    #[test]
    fn polyhedra_have_one_corner_per_face_vertex() {
        let cube = cube(2.0, false);
        assert_eq!(cube.vertices.len(), 24);
        assert_eq!(cube.parts.len(), 1);
        assert_eq!(cube.parts[0].indices.len(), 36);
        assert!(cube.vertices.iter().all(|v| v.iter().all(|c| c.abs() == 1.0)));
        let wire = dodecahedron(true);
        assert_eq!(wire.parts.len(), 12);
        assert!(
            wire.parts
                .iter()
                .all(|p| p.mode == GL_LINE_LOOP && p.indices.len() == 5)
        );
        assert_eq!(icosahedron(false).parts[0].indices.len(), 60);
    }

    #[test]
    fn sphere_strips_cover_every_stack() {
        let m = sphere(2.0, 8, 4, false).unwrap();
        assert_eq!(m.vertices.len(), 8 * 3 + 2);
        assert_eq!(m.parts.len(), 4);
        assert!(
            m.parts
                .iter()
                .all(|p| p.mode == GL_TRIANGLE_STRIP && p.indices.len() == 18)
        );
        for (v, n) in m.vertices.iter().zip(&m.normals) {
            for k in 0..3 {
                assert!((v[k] - 2.0 * n[k]).abs() < 1e-6);
            }
        }
        assert!(sphere(1.0, 8, 1, false).unwrap().parts.is_empty());
        assert_eq!(sphere(1.0, -8, 4, false), Err(ShapeError("fghGenerateSphere")));
    }

    #[test]
    fn torus_vertices_lie_on_the_tube() {
        let m = torus(0.25, 1.0, 6, 10, false).unwrap();
        for v in &m.vertices {
            let d = (v[0].hypot(v[1]) - 1.0).hypot(v[2]);
            assert!((d - 0.25).abs() < 1e-5);
        }
        assert_eq!(m.parts.len(), 6);
    }

    #[test]
    fn sponge_has_four_to_the_levels_tetrahedra() {
        let m = sierpinski_sponge(2, [0.0; 3], 1.0, false);
        assert_eq!(m.vertices.len(), 16 * 12);
        assert!(sierpinski_sponge(-1, [0.0; 3], 1.0, true).parts.is_empty());
    }
}
