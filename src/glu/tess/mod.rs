//! The GLU 1.3 polygon tessellator, producing what SGI's tessellator (the
//! one Mesa's GLU ships) produces: the same triangles, fans and strips in
//! the same order, the same combined vertices, the same errors.
//!
//! `gluTessVertex` builds a mesh of contours (the first hundred vertices of
//! a single contour are only cached: a contour whose fan from its first
//! vertex is consistently oriented is drawn as one fan without a mesh).
//! `gluTessEndPolygon` projects the vertices onto a plane, sweeps it
//! ([`sweep`]) to find intersections and the winding number of every
//! region, cuts the inside regions into triangles and renders them
//! ([`render`]) through the program's callbacks.

mod geom;
mod mesh;
mod pq;
mod render;
mod sweep;

use crate::abi::gl::{GL_LINE_LOOP, GL_TRIANGLE_FAN, GL_TRIANGLES};
use crate::abi::glu::*;
use crate::abi::types::GLenum;
use mesh::{F_HEAD, Mesh, V_HEAD};

/// The program's callbacks. Data pointers are opaque numbers (0 is null);
/// `polygon` is the pointer given to `gluTessBeginPolygon`.
pub trait Callbacks {
    fn begin(&mut self, mode: GLenum, polygon: usize);
    fn edge_flag(&mut self, boundary: bool, polygon: usize);
    fn vertex(&mut self, data: usize, polygon: usize);
    fn end(&mut self, polygon: usize);
    fn error(&mut self, code: GLenum, polygon: usize);
    /// Returns the new vertex's data, 0 when there is no combine callback
    /// or it gave none.
    fn combine(&mut self, coords: [f64; 3], data: [usize; 4], weights: [f32; 4], polygon: usize) -> usize;
    /// Whether any of begin, edge flag, vertex or end is set (else nothing
    /// is rendered).
    fn renders(&self) -> bool;
    /// Whether an edge-flag callback is set: then only separate triangles
    /// are produced, with their boundary edges flagged.
    fn flags_boundary(&self) -> bool;
}

/// The callbacks with the current polygon data.
pub struct Output<'c> {
    cb: &'c mut dyn Callbacks,
    polygon: usize,
}

impl Output<'_> {
    fn begin(&mut self, mode: GLenum) {
        self.cb.begin(mode, self.polygon);
    }
    fn edge_flag(&mut self, boundary: bool) {
        self.cb.edge_flag(boundary, self.polygon);
    }
    fn vertex(&mut self, data: usize) {
        self.cb.vertex(data, self.polygon);
    }
    fn end(&mut self) {
        self.cb.end(self.polygon);
    }
    fn error(&mut self, code: GLenum) {
        self.cb.error(code, self.polygon);
    }
    fn combine(&mut self, coords: [f64; 3], data: [usize; 4], weights: [f32; 4]) -> usize {
        self.cb.combine(coords, data, weights, self.polygon)
    }
}

/// Which winding numbers are inside the polygon.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WindingRule {
    Odd,
    NonZero,
    Positive,
    Negative,
    AbsGeqTwo,
}

impl WindingRule {
    pub fn from_enum(e: GLenum) -> Option<WindingRule> {
        Some(match e {
            GLU_TESS_WINDING_ODD => WindingRule::Odd,
            GLU_TESS_WINDING_NONZERO => WindingRule::NonZero,
            GLU_TESS_WINDING_POSITIVE => WindingRule::Positive,
            GLU_TESS_WINDING_NEGATIVE => WindingRule::Negative,
            GLU_TESS_WINDING_ABS_GEQ_TWO => WindingRule::AbsGeqTwo,
            _ => return None,
        })
    }

    pub fn to_enum(self) -> GLenum {
        match self {
            WindingRule::Odd => GLU_TESS_WINDING_ODD,
            WindingRule::NonZero => GLU_TESS_WINDING_NONZERO,
            WindingRule::Positive => GLU_TESS_WINDING_POSITIVE,
            WindingRule::Negative => GLU_TESS_WINDING_NEGATIVE,
            WindingRule::AbsGeqTwo => GLU_TESS_WINDING_ABS_GEQ_TWO,
        }
    }

    pub fn contains(self, n: i32) -> bool {
        match self {
            WindingRule::Odd => n & 1 != 0,
            WindingRule::NonZero => n != 0,
            WindingRule::Positive => n > 0,
            WindingRule::Negative => n < 0,
            WindingRule::AbsGeqTwo => !(-1..=1).contains(&n),
        }
    }
}

/// Where the begin/end calls stand, in nesting order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum State {
    Dormant,
    InPolygon,
    InContour,
}

/// Vertices of a single contour are cached up to this many before a mesh
/// is built.
const MAX_CACHE: usize = 100;

#[derive(Clone, Copy)]
struct Cached {
    coords: [f64; 3],
    data: usize,
}

pub struct Tessellator {
    state: State,
    normal: [f64; 3],
    tolerance: f64,
    rule: WindingRule,
    boundary_only: bool,
    polygon_data: usize,
    mesh: Option<Mesh>,
    /// The contour's last edge (NIL at the start of a contour).
    last_edge: usize,
    cache: Vec<Cached>,
    /// A new contour began after cached vertices: build the mesh at its
    /// first vertex.
    empty_cache: bool,
}

impl Default for Tessellator {
    fn default() -> Self {
        Self::new()
    }
}

impl Tessellator {
    pub fn new() -> Tessellator {
        Tessellator {
            state: State::Dormant,
            normal: [0.0; 3],
            tolerance: 0.0,
            rule: WindingRule::Odd,
            boundary_only: false,
            polygon_data: 0,
            mesh: None,
            last_edge: mesh::NIL,
            cache: Vec::new(),
            empty_cache: false,
        }
    }

    fn out<'c>(&self, cb: &'c mut dyn Callbacks) -> Output<'c> {
        Output {
            cb,
            polygon: self.polygon_data,
        }
    }

    fn error(&self, cb: &mut dyn Callbacks, code: GLenum) {
        cb.error(code, self.polygon_data);
    }

    /// Reports an error of a call the tessellator itself does not see
    /// (a bad callback name).
    pub fn report(&self, cb: &mut dyn Callbacks, code: GLenum) {
        self.error(cb, code);
    }

    /// A dormant tessellator with the same properties, after an internal
    /// error left this one unusable.
    pub fn new_with_settings_of(old: &Tessellator) -> Tessellator {
        Tessellator {
            normal: old.normal,
            tolerance: old.tolerance,
            rule: old.rule,
            boundary_only: old.boundary_only,
            ..Tessellator::new()
        }
    }

    /// Whether the tessellator is between gluTessBeginPolygon and
    /// gluTessEndPolygon (it cannot be deleted then without an error).
    pub fn is_dormant(&self) -> bool {
        self.state == State::Dormant
    }

    // ---- properties -------------------------------------------------------

    pub fn set_property(&mut self, cb: &mut dyn Callbacks, which: GLenum, value: f64) {
        match which {
            GLU_TESS_TOLERANCE => {
                if (0.0..=1.0).contains(&value) {
                    self.tolerance = value;
                } else {
                    self.error(cb, GLU_INVALID_VALUE);
                }
            }
            GLU_TESS_WINDING_RULE => {
                let rule = (value as GLenum as f64 == value)
                    .then(|| WindingRule::from_enum(value as GLenum))
                    .flatten();
                match rule {
                    Some(r) => self.rule = r,
                    None => self.error(cb, GLU_INVALID_VALUE),
                }
            }
            GLU_TESS_BOUNDARY_ONLY => self.boundary_only = value != 0.0,
            _ => self.error(cb, GLU_INVALID_ENUM),
        }
    }

    /// The property's value; `None` (and GLU_INVALID_ENUM) for an unknown one.
    pub fn property(&self, cb: &mut dyn Callbacks, which: GLenum) -> Option<f64> {
        match which {
            GLU_TESS_TOLERANCE => Some(self.tolerance),
            GLU_TESS_WINDING_RULE => Some(f64::from(self.rule.to_enum())),
            GLU_TESS_BOUNDARY_ONLY => Some(if self.boundary_only { 1.0 } else { 0.0 }),
            _ => {
                self.error(cb, GLU_INVALID_ENUM);
                None
            }
        }
    }

    pub fn set_normal(&mut self, n: [f64; 3]) {
        self.normal = n;
    }

    // ---- the begin/end state machine ---------------------------------------

    /// Moves to `target` one level at a time, reporting each missing call
    /// and making it (an unfinished polygon is dropped, not drawn).
    fn require(&mut self, cb: &mut dyn Callbacks, target: State) {
        while self.state != target {
            if self.state < target {
                match self.state {
                    State::Dormant => {
                        self.error(cb, GLU_TESS_MISSING_BEGIN_POLYGON);
                        self.begin_polygon(cb, 0);
                    }
                    _ => {
                        self.error(cb, GLU_TESS_MISSING_BEGIN_CONTOUR);
                        self.begin_contour(cb);
                    }
                }
            } else {
                match self.state {
                    State::InContour => {
                        self.error(cb, GLU_TESS_MISSING_END_CONTOUR);
                        self.end_contour(cb);
                    }
                    _ => {
                        self.error(cb, GLU_TESS_MISSING_END_POLYGON);
                        self.make_dormant();
                    }
                }
            }
        }
    }

    fn make_dormant(&mut self) {
        self.mesh = None;
        self.state = State::Dormant;
        self.last_edge = mesh::NIL;
    }

    /// Before deleting: ends an unfinished polygon, as gluDeleteTess does.
    pub fn finish_for_delete(&mut self, cb: &mut dyn Callbacks) {
        self.require(cb, State::Dormant);
    }

    pub fn begin_polygon(&mut self, cb: &mut dyn Callbacks, data: usize) {
        self.require(cb, State::Dormant);
        self.state = State::InPolygon;
        self.cache.clear();
        self.empty_cache = false;
        self.mesh = None;
        self.polygon_data = data;
    }

    pub fn begin_contour(&mut self, cb: &mut dyn Callbacks) {
        self.require(cb, State::InPolygon);
        self.state = State::InContour;
        self.last_edge = mesh::NIL;
        if !self.cache.is_empty() {
            // Only a flag: an empty contour (easy to make with
            // gluNextContour) must not build the mesh.
            self.empty_cache = true;
        }
    }

    pub fn end_contour(&mut self, cb: &mut dyn Callbacks) {
        self.require(cb, State::InContour);
        self.state = State::InPolygon;
    }

    /// Appends a vertex to the contour's loop of edges.
    fn add_vertex(&mut self, coords: [f64; 3], data: usize) {
        let m = self.mesh.get_or_insert_with(Mesh::new);
        let e = if self.last_edge == mesh::NIL {
            // A loop of one vertex and one edge.
            let e = m.make_edge();
            m.splice(e, mesh::sym(e));
            e
        } else {
            m.split_edge(self.last_edge);
            m.lnext(self.last_edge)
        };
        let v = m.org(e);
        m.v[v].data = data;
        m.v[v].coords = coords;
        // Counter-clockwise contours add +1 inside.
        m.e[e].winding = 1;
        m.e[mesh::sym(e)].winding = -1;
        self.last_edge = e;
    }

    /// Moves the cached vertices into a mesh.
    fn empty_the_cache(&mut self) {
        self.mesh = Some(Mesh::new());
        let cache = std::mem::take(&mut self.cache);
        for c in &cache {
            self.add_vertex(c.coords, c.data);
        }
        self.empty_cache = false;
    }

    pub fn vertex(&mut self, cb: &mut dyn Callbacks, coords: [f64; 3], data: usize) {
        self.require(cb, State::InContour);
        if self.empty_cache {
            self.empty_the_cache();
            self.last_edge = mesh::NIL;
        }
        let mut too_large = false;
        let clamped = coords.map(|x| {
            if x < -GLU_TESS_MAX_COORD {
                too_large = true;
                -GLU_TESS_MAX_COORD
            } else if x > GLU_TESS_MAX_COORD {
                too_large = true;
                GLU_TESS_MAX_COORD
            } else if x.is_nan() {
                // Not a position at all; SGI's code has no answer for it.
                too_large = true;
                0.0
            } else {
                x
            }
        });
        if too_large {
            self.error(cb, GLU_TESS_COORD_TOO_LARGE);
        }
        if self.mesh.is_none() {
            if self.cache.len() < MAX_CACHE {
                self.cache.push(Cached { coords: clamped, data });
                return;
            }
            self.empty_the_cache();
        }
        self.add_vertex(clamped, data);
    }

    pub fn end_polygon(&mut self, cb: &mut dyn Callbacks) {
        self.require(cb, State::InPolygon);
        self.state = State::Dormant;
        if self.mesh.is_none() {
            if !cb.flags_boundary() && self.render_cache(cb) {
                self.polygon_data = 0;
                return;
            }
            self.empty_the_cache();
        }
        let mut m = self.mesh.take().unwrap_or_default();
        project_polygon(&mut m, self.normal);
        let (rule, boundary_only, flag_boundary, renders) =
            (self.rule, self.boundary_only, cb.flags_boundary(), cb.renders());
        let mut out = self.out(cb);
        let fatal = {
            let mut sweep = sweep::Sweep::new(&mut m, &mut out, rule);
            sweep.compute_interior();
            sweep.fatal_error
        };
        if !fatal {
            if boundary_only {
                render::keep_only_boundary(&mut m, 1);
            } else {
                render::tessellate_interior(&mut m);
            }
            if renders {
                if boundary_only {
                    render::render_boundary(&m, &mut out);
                } else {
                    render::render_mesh(&mut m, &mut out, flag_boundary);
                }
            }
        }
        self.polygon_data = 0;
        self.last_edge = mesh::NIL;
    }

    /// The fast path for one cached contour: drawn as a single fan (or
    /// triangle, or line loop) from its first vertex when every triangle of
    /// that fan has the same orientation. False when the full algorithm is
    /// needed.
    fn render_cache(&self, cb: &mut dyn Callbacks) -> bool {
        let n = self.cache.len();
        if n < 3 {
            return true; // degenerate: nothing to draw
        }
        let mut norm = self.normal;
        if norm == [0.0; 3] {
            norm = cache_normal(&self.cache);
        }
        let sign = match fan_orientation(&self.cache, norm) {
            None => return false,
            Some(0) => return true, // every triangle degenerate
            Some(s) => s,
        };
        match self.rule {
            WindingRule::Odd | WindingRule::NonZero => {}
            WindingRule::Positive if sign < 0 => return true,
            WindingRule::Negative if sign > 0 => return true,
            WindingRule::AbsGeqTwo => return true,
            _ => {}
        }
        let mode = if self.boundary_only {
            GL_LINE_LOOP
        } else if n > 3 {
            GL_TRIANGLE_FAN
        } else {
            GL_TRIANGLES
        };
        let mut out = self.out(cb);
        out.begin(mode);
        out.vertex(self.cache[0].data);
        if sign > 0 {
            for c in &self.cache[1..] {
                out.vertex(c.data);
            }
        } else {
            for c in self.cache[1..].iter().rev() {
                out.vertex(c.data);
            }
        }
        out.end();
        true
    }
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// (p × c) for the fan triangle (v0, v0 + p, v0 + c).
fn cross(p: [f64; 3], c: [f64; 3]) -> [f64; 3] {
    [
        p[1] * c[2] - p[2] * c[1],
        p[2] * c[0] - p[0] * c[2],
        p[0] * c[1] - p[1] * c[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The cached contour's normal: the sum of its fan triangles' normals,
/// each flipped to agree with the sum so far (so that a bow-tie still
/// gets a sensible normal).
fn cache_normal(cache: &[Cached]) -> [f64; 3] {
    let v0 = cache[0].coords;
    let mut norm = [0.0; 3];
    let mut c = sub(cache[1].coords, v0);
    for v in &cache[2..] {
        let p = c;
        c = sub(v.coords, v0);
        let n = cross(p, c);
        if dot(n, norm) >= 0.0 {
            norm = [norm[0] + n[0], norm[1] + n[1], norm[2] + n[2]];
        } else {
            norm = [norm[0] - n[0], norm[1] - n[1], norm[2] - n[2]];
        }
    }
    norm
}

/// The common orientation of the fan triangles against `norm`: 1, -1, 0
/// when all are degenerate, or None when they disagree.
fn fan_orientation(cache: &[Cached], norm: [f64; 3]) -> Option<i32> {
    let v0 = cache[0].coords;
    let mut sign = 0;
    let mut c = sub(cache[1].coords, v0);
    for v in &cache[2..] {
        let p = c;
        c = sub(v.coords, v0);
        let d = dot(cross(p, c), norm);
        if d > 0.0 {
            if sign < 0 {
                return None;
            }
            sign = 1;
        } else if d < 0.0 {
            if sign > 0 {
                return None;
            }
            sign = -1;
        }
    }
    Some(sign)
}

fn long_axis(v: [f64; 3]) -> usize {
    let mut i = 0;
    if v[1].abs() > v[0].abs() {
        i = 1;
    }
    if v[2].abs() > v[i].abs() {
        i = 2;
    }
    i
}

/// The normal of the mesh's vertices: from the two vertices farthest apart
/// along an axis and the third making the largest triangle with them.
fn mesh_normal(m: &Mesh) -> [f64; 3] {
    let mut max_val = [-2.0 * GLU_TESS_MAX_COORD; 3];
    let mut min_val = [2.0 * GLU_TESS_MAX_COORD; 3];
    let mut max_vert = [V_HEAD; 3];
    let mut min_vert = [V_HEAD; 3];
    let mut v = m.v[V_HEAD].next;
    while v != V_HEAD {
        for i in 0..3 {
            let c = m.v[v].coords[i];
            if c < min_val[i] {
                min_val[i] = c;
                min_vert[i] = v;
            }
            if c > max_val[i] {
                max_val[i] = c;
                max_vert[i] = v;
            }
        }
        v = m.v[v].next;
    }
    let mut i = 0;
    if max_val[1] - min_val[1] > max_val[0] - min_val[0] {
        i = 1;
    }
    if max_val[2] - min_val[2] > max_val[i] - min_val[i] {
        i = 2;
    }
    if min_val[i] >= max_val[i] {
        return [0.0, 0.0, 1.0]; // all vertices at one place
    }
    let v2 = m.v[max_vert[i]].coords;
    let d1 = sub(m.v[min_vert[i]].coords, v2);
    let mut norm = [0.0; 3];
    let mut max_len2 = 0.0;
    let mut v = m.v[V_HEAD].next;
    while v != V_HEAD {
        let d2 = sub(m.v[v].coords, v2);
        let n = [
            d1[1] * d2[2] - d1[2] * d2[1],
            d1[2] * d2[0] - d1[0] * d2[2],
            d1[0] * d2[1] - d1[1] * d2[0],
        ];
        let len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
        if len2 > max_len2 {
            max_len2 = len2;
            norm = n;
        }
        v = m.v[v].next;
    }
    if max_len2 <= 0.0 {
        // All on one line: any normal across it will do.
        norm = [0.0; 3];
        norm[long_axis(d1)] = 1.0;
    }
    norm
}

/// Projects every vertex onto the plane perpendicular to the normal's
/// longest axis (s, t); with a computed normal, flips t so that the
/// contours' total signed area is not negative.
fn project_polygon(m: &mut Mesh, normal: [f64; 3]) {
    let computed = normal == [0.0; 3];
    let norm = if computed { mesh_normal(m) } else { normal };
    let i = long_axis(norm);
    let mut s_unit = [0.0; 3];
    let mut t_unit = [0.0; 3];
    s_unit[(i + 1) % 3] = 1.0;
    s_unit[(i + 2) % 3] = 0.0;
    t_unit[(i + 1) % 3] = if norm[i] > 0.0 { -0.0 } else { 0.0 };
    t_unit[(i + 2) % 3] = if norm[i] > 0.0 { 1.0 } else { -1.0 };
    let mut v = m.v[V_HEAD].next;
    while v != V_HEAD {
        let c = m.v[v].coords;
        m.v[v].s = dot(c, s_unit);
        m.v[v].t = dot(c, t_unit);
        v = m.v[v].next;
    }
    if computed {
        let mut area = 0.0;
        let mut f = m.f[F_HEAD].next;
        while f != F_HEAD {
            let start = m.f[f].an_edge;
            if m.e[start].winding > 0 {
                let mut e = start;
                loop {
                    let (o, d) = (m.org(e), m.dst(e));
                    area += (m.v[o].s - m.v[d].s) * (m.v[o].t + m.v[d].t);
                    e = m.lnext(e);
                    if e == start {
                        break;
                    }
                }
            }
            f = m.f[f].next;
        }
        if area < 0.0 {
            let mut v = m.v[V_HEAD].next;
            while v != V_HEAD {
                m.v[v].t = -m.v[v].t;
                v = m.v[v].next;
            }
        }
    }
}
