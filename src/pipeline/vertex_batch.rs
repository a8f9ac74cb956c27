//! The batched vertex front end: the vertices of a `glBegin`/`glEnd` (and
//! so of vertex arrays and display lists, which feed the same path) are
//! collected as a struct of arrays and transformed and lit eight at a time
//! (`wide`'s `f32x8`), then handed to the assembler in order.
//!
//! Every lane computes exactly what [`VertexSetup::process_into`] computes
//! for that vertex: the same single-precision operations in the same order
//! (no fused multiply-add, which the scalar path does not use either), the
//! same branches as lane masks, and the same power function per lane. The
//! pictures are the same to the byte (`tests/front_end.rs` checks it).
//!
//! What runs eight at a time: the modelview-projection transform, the
//! eye-space position and normal (rescaled or normalised), the lighting
//! equation for every enabled light (directional or positional, attenuated,
//! spot, local or infinite viewer, one or two faces, Blinn or Phong
//! highlights) and its clamping, the clip tests and the window mapping and
//! snapping. What stays per vertex, with the scalar
//! path's own functions: the texture coordinates (generation and matrices), user clip planes, fog and
//! point size. The `exact` mode's double-precision transform and lighting
//! under colour material (whose material changes at every `glColor`) are not
//! batched: the context sends those vertices one by one, as before.
//!
//! The batch has a fixed capacity ([`CAPACITY`] vertices); the context runs
//! it when it is full, at `glEnd`, and before anything the vertex stage
//! reads changes between `glBegin` and `glEnd` (a `glMaterial`).

use std::sync::OnceLock;

use glam::{Mat3, Mat4, Vec3, Vec4};
use wide::{f32x4, f32x8};

#[cfg(target_arch = "x86_64")]
use super::lanes::Array8;
use super::lanes::Lane;

use super::clip::point_visible;
use super::light::{FaceProducts, LightProducts, LightSetup, MaterialProducts, Placement, clamp_unit};
use super::options::Specular;
use super::raster::Corners;
use super::raster::line::End;
use super::snap::SUBPIXEL_BITS;
use super::transform::{CurrentAttribs, NormalScaling, UnitCoords, VertexSetup};
use super::varyings::live_units;
use super::{EyeAttribs, Vertex, WindowPos};
use crate::framebuffer::DEPTH_MAX;
use crate::gl::lighting::{Lighting, MAX_LIGHTS};
use crate::gl::texture::MAX_UNITS;

/// Vertices a batch holds (at most 64: [`VertexBatch::points_outside`]
/// answers in the bits of a `u64`).
pub const CAPACITY: usize = 64;
const _: () = assert!(CAPACITY <= 64);
const LANES: usize = 8;
/// Fewer vertices than this (a primitive of its own, as in a
/// `glBegin(GL_TRIANGLES)` per triangle) are processed one by one: most of
/// eight lanes would be wasted.
pub const SCALAR_BELOW: usize = 4;

type Lanes = [f32; CAPACITY];

/// The batch's lane work ([`VertexBatch::process_with`]) compiled for a
/// wider instruction set than the baseline target's: the batch, its
/// set-up, and the products of the set-up's lighting when it is lit.
pub type LanesFn = fn(&mut VertexBatch, &VertexSetup, Option<&MaterialProducts>);

/// The lane work the FFI layer installs once it knows what the CPU has.
static WIDE_LANES: OnceLock<LanesFn> = OnceLock::new();

/// Makes [`VertexBatch::process`] run the lanes with `lanes`, for the rest
/// of the process (the first installed stays).
pub fn install_wide_lanes(lanes: LanesFn) {
    let _ = WIDE_LANES.get_or_init(|| lanes);
}

/// The lane work in AVX2: the same code as the baseline's, on [`Array8`]
/// lanes, which compile to one 256-bit register per operation here.
///
/// # Safety
///
/// The CPU must have AVX2 (the FFI layer checks before it installs this).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
pub fn lanes_avx2(batch: &mut VertexBatch, setup: &VertexSetup, products: Option<&MaterialProducts>) {
    batch.lanes::<Array8>(setup, products);
}

/// One vertex in the order the assembler takes them: a lane of the batch
/// (a vertex to process, or the same element of a `glDrawElements` again),
/// or an element's vertex processed by an earlier batch.
#[derive(Clone, Copy, Debug)]
enum Entry {
    Lane(u8),
    Copy(u8),
}

/// What the batch keeps of the current attributes for the current setup.
#[derive(Clone, Copy, Debug, Default)]
struct Needs {
    normal: bool,
    color: bool,
    secondary: bool,
    fog_coord: bool,
    /// The units whose current coordinates are kept.
    units: u8,
    /// Anything beyond the position, colour and unit 0's coordinates (one
    /// test per vertex for the unlit case).
    more: bool,
}

/// The vertices of a primitive not yet processed, as a struct of arrays.
pub struct VertexBatch {
    lanes: usize,
    /// The vertices are drawn as points (see [`Self::points_outside`]).
    points: bool,
    /// The vertices the batch takes before it is full (at most
    /// [`CAPACITY`]; see [`Self::keep_triangles_whole`]).
    limit: usize,
    /// The batch is processed by the scalar path (it is small).
    scalar: bool,
    /// Lit with two faces: the back face's colours are in lanes of their
    /// own (else they are the front's).
    two_faces: bool,
    /// Texture unit 0's coordinates are written as they came (the units
    /// are unit 0 alone, neither generated nor transformed).
    plain_unit0: bool,
    /// The powers of the lighting equation computed lately.
    pow_memo: PowMemo,
    entries: [Entry; CAPACITY],
    len: usize,
    needs: Needs,
    // Inputs, per lane.
    object: [Lanes; 4],
    normal: [Lanes; 3],
    /// Primary colours, read per vertex (never in lanes): one store each.
    color: [Vec4; CAPACITY],
    secondary: [Vec4; CAPACITY],
    fog_coord: Lanes,
    edge: [bool; CAPACITY],
    texcoord: [[Vec4; CAPACITY]; MAX_UNITS],
    /// The element index of a `glDrawElements` vertex (`usize::MAX` for
    /// the others).
    element: [usize; CAPACITY],
    /// Element index modulo [`CAPACITY`] → the lane that holds it.
    pending: [u8; CAPACITY],
    copies: Vec<Vertex>,
    // Outputs, per lane.
    /// Unlit and not points, the primary colours clamped (both faces'
    /// colour).
    unit_color: [Vec4; CAPACITY],
    clip: [Lanes; 4],
    eye: [Lanes; 3],
    eye_normal: [Lanes; 3],
    /// Front and back primary colours, then secondary colours.
    primary: [[Lanes; 4]; 2],
    specular: [[Lanes; 4]; 2],
    /// Window x, y, depth and 1/w, where `inside`.
    window: [Lanes; 4],
    snap: [[i32; CAPACITY]; 2],
    /// Bit k: lane k lies inside the near and far planes and the guard
    /// band.
    inside: u64,
    /// Bit k: lane k fails the view volume's x or y test (|x| ≤ w,
    /// |y| ≤ w), so a point there is clipped away whole.
    outside_xy: u64,
    /// Bit k: lane k fails the z test (|z| ≤ w), which depth clamping
    /// skips.
    outside_z: u64,
}

impl VertexBatch {
    pub fn new() -> Box<VertexBatch> {
        let zero = [0.0; CAPACITY];
        Box::new(VertexBatch {
            lanes: 0,
            points: false,
            limit: CAPACITY,
            scalar: false,
            two_faces: false,
            plain_unit0: false,
            pow_memo: PowMemo::new(),
            entries: [Entry::Lane(0); CAPACITY],
            len: 0,
            needs: Needs::default(),
            object: [zero; 4],
            normal: [zero; 3],
            color: [Vec4::ZERO; CAPACITY],
            secondary: [Vec4::ZERO; CAPACITY],
            fog_coord: zero,
            edge: [true; CAPACITY],
            texcoord: [[Vec4::ZERO; CAPACITY]; MAX_UNITS],
            element: [usize::MAX; CAPACITY],
            pending: [0; CAPACITY],
            copies: Vec::with_capacity(CAPACITY),
            unit_color: [Vec4::ZERO; CAPACITY],
            clip: [zero; 4],
            eye: [zero; 3],
            eye_normal: [zero; 3],
            primary: [[zero; 4]; 2],
            specular: [[zero; 4]; 2],
            window: [zero; 4],
            snap: [[0; CAPACITY]; 2],
            inside: 0,
            outside_xy: 0,
            outside_z: 0,
        })
    }

    /// Empties the batch for vertices processed by `setup`; `points`: they
    /// are drawn as `GL_POINTS`.
    pub fn start(&mut self, setup: &VertexSetup, points: bool) {
        self.clear();
        self.points = points;
        self.limit = CAPACITY;
        let lit = setup.lighting.is_some();
        let texgen = setup.tex_units.iter().any(|u| u.texgen.is_some());
        let needs = Needs {
            normal: lit || texgen,
            color: !lit || setup.per_pixel,
            secondary: !lit && setup.color_sum,
            fog_coord: setup.fog && setup.fog_from_coord,
            units: setup.tex_mask,
            more: false,
        };
        self.needs = Needs {
            more: needs.normal || needs.secondary || needs.fog_coord || needs.units & !1 != 0,
            ..needs
        };
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Makes the batch started last full at a multiple of three vertices,
    /// for `GL_TRIANGLES`: its batches then split no triangle (one split
    /// took the vertex-by-vertex path, a triangle in every 21 or so). The
    /// limit is read where a vertex is added the slow way only (see
    /// [`Self::push_unless_last`]).
    pub fn keep_triangles_whole(&mut self) {
        debug_assert!(self.is_empty());
        self.limit = CAPACITY - CAPACITY % 3;
    }

    /// No room for another vertex (there are never more lanes than
    /// vertices). [`Self::push_unless_last`] may leave a batch of triangles
    /// full: run it before adding a vertex by any other way.
    pub fn is_full(&self) -> bool {
        self.len >= self.limit
    }

    fn clear(&mut self) {
        self.lanes = 0;
        self.len = 0;
        self.copies.clear();
    }

    /// Adds a vertex at `object` with the attributes `current` (of element
    /// `element` of a `glDrawElements`, if it is one). The caller runs the
    /// batch when it [is full](Self::is_full).
    #[inline(always)]
    pub fn push(&mut self, object: Vec4, current: &CurrentAttribs, element: Option<usize>) {
        if self.len >= self.limit {
            return;
        }
        self.push_lane(object, current, element);
    }

    /// [`Self::push`] unless this vertex would be the batch's
    /// [`CAPACITY`]th (the caller would have to run the batch then): false,
    /// nothing added. Never panics, and calls nothing that reaches the
    /// context (the entry points' fast path). Tested against the constant,
    /// not the batch's limit: a
    /// batch [kept to whole triangles](Self::keep_triangles_whole) may be
    /// left [full](Self::is_full) here, and whoever adds the next vertex by
    /// another way runs it first (a load and a subtraction a vertex less).
    #[inline(always)]
    pub fn push_unless_last(&mut self, object: Vec4, current: &CurrentAttribs) -> bool {
        if self.next_is_last() {
            return false;
        }
        self.push_lane(object, current, None);
        true
    }

    /// The next vertex would be the batch's [`CAPACITY`]th (or the batch
    /// is full): [`Self::push_unless_last`] takes none.
    #[inline(always)]
    pub fn next_is_last(&self) -> bool {
        self.len >= CAPACITY - 1
    }

    /// Adds a vertex to the next lane; the batch is not full. The indices
    /// are taken modulo [`CAPACITY`] (a power of two), which changes none
    /// (there are never more lanes than entries, and fewer entries than
    /// [`CAPACITY`] here) and leaves no bound to check: this cannot panic.
    #[inline(always)]
    fn push_lane(&mut self, object: Vec4, current: &CurrentAttribs, element: Option<usize>) {
        const MASK: usize = CAPACITY - 1;
        const _: () = assert!(CAPACITY.is_power_of_two());
        let k = self.lanes & MASK;
        let n = self.needs;
        for (c, v) in self.object.iter_mut().zip(object.to_array()) {
            c[k] = v;
        }
        // The colour and unit 0's coordinates are kept whether needed or
        // not: one store each, no test.
        self.color[k] = current.color;
        self.texcoord[0][k] = current.texcoord[0];
        self.edge[k] = current.edge_flag;
        self.element[k] = element.unwrap_or(usize::MAX);
        if let Some(i) = element {
            self.pending[i & MASK] = k as u8;
        }
        self.entries[self.len & MASK] = Entry::Lane(k as u8);
        // Both are below CAPACITY here: no overflow (and no check of one).
        self.lanes = self.lanes.wrapping_add(1);
        self.len = self.len.wrapping_add(1);
        // Last, so that nothing is live after `push_units`' call.
        if n.more {
            self.push_more(k, current);
        }
    }

    /// The attributes of lane `k` (< [`CAPACITY`]) beyond its position and
    /// colour.
    #[inline(always)]
    fn push_more(&mut self, k: usize, current: &CurrentAttribs) {
        let n = self.needs;
        if n.normal {
            for (c, v) in self.normal.iter_mut().zip(current.normal.to_array()) {
                c[k] = v;
            }
        }
        if n.secondary {
            self.secondary[k] = current.secondary_color;
        }
        if n.fog_coord {
            self.fog_coord[k] = current.fog_coord;
        }
        if n.units & !1 != 0 {
            self.push_units(k, current);
        }
    }

    /// The coordinates of the units beyond unit 0 for lane `k`, out of
    /// line: inlined, the loop's registers made every `glVertex` save and
    /// restore two (seven instructions a vertex that multitexturing alone
    /// needs).
    #[inline(never)]
    fn push_units(&mut self, k: usize, current: &CurrentAttribs) {
        for u in live_units(self.needs.units & !1) {
            if let (Some(lanes), Some(t)) = (self.texcoord.get_mut(u), current.texcoord.get(u))
                && let Some(lane) = lanes.get_mut(k)
            {
                *lane = *t;
            }
        }
    }

    /// Adds element `index` again if this batch already holds it: true
    /// then.
    #[inline]
    pub fn push_pending_element(&mut self, index: usize) -> bool {
        let k = self.pending[index % CAPACITY] as usize;
        if k < self.lanes && self.element[k] == index && self.len < self.limit {
            self.entries[self.len] = Entry::Lane(k as u8);
            self.len += 1;
            true
        } else {
            false
        }
    }

    /// Adds a vertex an earlier batch processed.
    pub fn push_processed(&mut self, v: &Vertex) {
        if self.len < self.limit && self.copies.len() < CAPACITY {
            self.entries[self.len] = Entry::Copy(self.copies.len() as u8);
            self.copies.push(*v);
            self.len += 1;
        }
    }

    /// Vertices in the batch, in the order the assembler takes them.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Transforms and lights the batch's vertices; then [`Self::write`]
    /// gives each. `products` are the material products of the current
    /// lights and materials (made here if `None`).
    pub fn process(&mut self, setup: &VertexSetup, lighting: &Lighting, products: Option<&MaterialProducts>) {
        self.process_with(setup, lighting, products, WIDE_LANES.get().copied());
    }

    /// [`Self::process`] with the lane code of `wide` (`None`: the
    /// baseline target's).
    pub fn process_with(
        &mut self,
        setup: &VertexSetup,
        lighting: &Lighting,
        products: Option<&MaterialProducts>,
        wide: Option<LanesFn>,
    ) {
        self.scalar = self.lanes < SCALAR_BELOW;
        self.outside_xy = 0;
        self.outside_z = 0;
        self.inside = 0;
        if self.scalar {
            return;
        }
        self.plain_unit0 = setup.tex_mask == 1 && setup.tex_units[0] == UnitCoords::default();
        let made;
        let p = match (&setup.lighting, products) {
            (None, _) => None,
            (Some(_), Some(p)) => Some(p),
            (Some(light), None) => {
                made = MaterialProducts::new(light, lighting);
                Some(&made)
            }
        };
        if let (Some(light), Some(p)) = (&setup.lighting, p) {
            self.two_faces = p.back.is_some();
            self.pow_memo.keep_for(light);
        }
        match wide {
            Some(lanes) => lanes(self, setup, p),
            None => self.lanes::<f32x8>(setup, p),
        }
    }

    /// The lanes' work of [`Self::process_with`], built for the lane type
    /// `F` (`products`: those of `setup`'s lighting, when it is lit).
    #[inline(always)]
    fn lanes<F: Lane>(&mut self, setup: &VertexSetup, products: Option<&MaterialProducts>) {
        if let (Some(light), Some(p)) = (&setup.lighting, products) {
            self.light_lanes::<F>(setup, light, p);
        } else {
            for start in (0..self.lanes).step_by(LANES) {
                let clip = transform(&setup.mvp, load::<F, 4>(&self.object, start));
                store(&mut self.clip, start, clip);
                self.window_lanes(setup, start, clip);
                // Points are mostly call-bound and clipped away whole:
                // theirs are clamped as they are written.
                if !self.points {
                    self.clamp_colors(start);
                }
            }
        }
    }

    /// The colours of lanes `start..start + 8` clamped as `clamp_unit`
    /// clamps them, in the lanes of each vector (a triangle drawn from the
    /// columns read each three times clamped one component at a time).
    #[inline(always)]
    fn clamp_colors(&mut self, start: usize) {
        for (out, &c) in self.unit_color[start..start + LANES]
            .iter_mut()
            .zip(&self.color[start..start + LANES])
        {
            *out = clamp_vec4(c);
        }
    }

    /// The window positions of lanes `start..start + 8`, as
    /// `VertexSetup::window`: the same tests, the viewport map of
    /// `ViewportMap::map`, and the snapping of `snap_coordinate` (a product
    /// by 256 is exact in single precision as in double, and rounding it to
    /// the nearest integer, ties to even, gives the same integer).
    #[inline(always)]
    fn window_lanes<F: Lane>(&mut self, setup: &VertexSetup, start: usize, [x, y, z, w]: [F; 4]) {
        let max = F::splat(f32::MAX);
        // (guard · w).min(f32::MAX): ∞ and NaN become the maximum.
        let bound = |g: f32| {
            let b = F::splat(g) * w;
            b.simd_lt(max).bitselect(b, max)
        };
        let inside = w.simd_gt(F::ZERO)
            & w.simd_lt(F::splat(f32::INFINITY))
            & z.abs().simd_le(w)
            & x.abs().simd_le(bound(setup.guard.0))
            & y.abs().simd_le(bound(setup.guard.1));
        let inside = inside.to_bitmask() as u8;
        self.inside |= u64::from(inside) << start;
        let mut points_outside = false;
        if self.points {
            // The tests of `clip::point_visible` that can fail for a finite
            // point, with the same comparisons: where one fails, so does
            // it. Only points read them ([`Self::points_outside`]).
            let xy_in = x.abs().simd_le(w) & y.abs().simd_le(w);
            let z_in = z.abs().simd_le(w);
            let outside = !(xy_in.to_bitmask() as u8);
            self.outside_xy |= u64::from(outside) << start;
            self.outside_z |= u64::from(!(z_in.to_bitmask() as u8)) << start;
            points_outside = outside == u8::MAX;
        }
        // Window positions are read only for a vertex inside (`write`),
        // and never for a point outside the view volume (the context does
        // not write it).
        if points_outside || inside == 0 {
            return;
        }
        let vp = &setup.viewport;
        let inv_w = F::ONE / w;
        let z01 = F::splat(vp.oz) + F::splat(vp.sz) * (z * inv_w);
        let wx = F::splat(vp.ox) + F::splat(vp.sx) * (x * inv_w);
        let wy = F::splat(vp.oy) + F::splat(vp.sy) * (y * inv_w);
        let wz = z01 * F::splat(DEPTH_MAX as f32);
        store(&mut self.window, start, [wx, wy, wz, inv_w]);
        let grid = F::splat((1u32 << SUBPIXEL_BITS) as f32);
        let limit = F::splat((1u32 << 30) as f32);
        for (axis, v) in [wx, wy].into_iter().enumerate() {
            let t = v * grid;
            let t = t.simd_lt(-limit).bitselect(-limit, t);
            let t = t.simd_gt(limit).bitselect(limit, t);
            // Within ±2^30 or NaN now.
            self.snap[axis][start..start + LANES].copy_from_slice(&t.round_int_within());
        }
    }

    /// Which of the batch's vertices (bit i: the i-th in order) lie outside
    /// the view volume, found in lanes by [`Self::process`]: as points they
    /// would be clipped away whole, so they need not be written and sent.
    /// Conservative: a vertex not marked may still be clipped. `depth_clamp`:
    /// the near and far planes do not clip. None but in a batch of points
    /// (the lanes test only those).
    pub fn points_outside(&self, depth_clamp: bool) -> u64 {
        if self.scalar {
            return 0;
        }
        let lanes = self.outside_xy | if depth_clamp { 0 } else { self.outside_z };
        if self.len == self.lanes {
            // Every vertex is its own lane, in order.
            return lanes & low_bits(self.len);
        }
        let mut out = 0;
        for (i, e) in self.entries[..self.len].iter().enumerate() {
            if let Entry::Lane(k) = e
                && lanes >> k & 1 != 0
            {
                out |= 1 << i;
            }
        }
        out
    }

    /// Empties the batch once its vertices are written.
    pub fn finish(&mut self) {
        self.clear();
    }

    /// Transforms and lights the batch's lanes, eight at a time. One loop
    /// over the chunks here, so that what every chunk splats of the
    /// matrices and the state is splatted once.
    #[inline(always)]
    fn light_lanes<F: Lane>(&mut self, setup: &VertexSetup, light: &LightSetup, p: &MaterialProducts) {
        // The lit alpha is the material's, the same in every lane: clamped
        // once.
        let alpha = [
            clamp8(F::splat(p.front.alpha)),
            p.back.as_ref().map_or(F::ZERO, |b| clamp8(F::splat(b.alpha))),
        ];
        // The viewer's kind chosen once per batch: a local viewer's vector
        // is made only for it.
        for start in (0..self.lanes).step_by(LANES) {
            let valid = (self.lanes - start).min(LANES);
            if light.local_viewer {
                self.light_chunk::<F, true>(setup, light, p, alpha, start, valid);
            } else {
                self.light_chunk::<F, false>(setup, light, p, alpha, start, valid);
            }
        }
    }

    /// Transforms and lights lanes `start..start + valid`.
    #[inline(always)]
    fn light_chunk<F: Lane, const LOCAL: bool>(
        &mut self,
        setup: &VertexSetup,
        light: &LightSetup,
        p: &MaterialProducts,
        alpha: [F; 2],
        start: usize,
        valid: usize,
    ) {
        let o = load::<F, 4>(&self.object, start);
        let clip = transform(&setup.mvp, o);
        store(&mut self.clip, start, clip);
        self.window_lanes(setup, start, clip);
        let eye = if light.needs_eye_position {
            let [x, y, z, w] = transform(&setup.modelview, o);
            // Divided only where w is neither 0 nor 1 (NaN included).
            let divide = w.simd_ne(F::ZERO) & w.simd_ne(F::ONE);
            V3 {
                x: divide.bitselect(x / w, x),
                y: divide.bitselect(y / w, y),
                z: divide.bitselect(z / w, z),
            }
        } else {
            V3::splat(Vec3::ZERO)
        };
        let n = eye_normal(setup, V3::load(&self.normal, start));
        if setup.per_pixel {
            store(&mut self.eye, start, [eye.x, eye.y, eye.z]);
            store(&mut self.eye_normal, start, [n.x, n.y, n.z]);
        }
        // Only what `write` reads is stored: the back face's colours with
        // two faces, the secondary colours with separate specular (zero
        // otherwise: the specular sum then stays +0, and so does its
        // clamp).
        let faces = [Some(&p.front), p.back.as_ref()];
        for (face, products) in faces.into_iter().enumerate() {
            let Some(products) = products else {
                continue;
            };
            let normal = if face == 0 { n } else { -n };
            let (primary, specular) =
                shade::<F, LOCAL>(light, products, alpha[face], eye, normal, valid, &mut self.pow_memo);
            store(&mut self.primary[face], start, primary);
            if light.separate_specular {
                store(&mut self.specular[face], start, specular);
            }
        }
    }

    /// Writes the processed vertex `i` (in order) into `out`, as
    /// [`VertexSetup::process_into`] would have (with `lighting` and
    /// `products`, as [`Self::process`]); returns its element index when
    /// this batch processed it for a `glDrawElements`.
    #[inline(always)]
    pub fn write(
        &self,
        setup: &VertexSetup,
        lighting: &Lighting,
        products: Option<&MaterialProducts>,
        i: usize,
        out: &mut Vertex,
    ) -> Option<usize> {
        let k = match self.entries[i] {
            Entry::Lane(k) => k as usize,
            Entry::Copy(c) => {
                *out = self.copies[c as usize];
                return None;
            }
        };
        let lane4 = |a: &[Lanes; 4]| Vec4::new(a[0][k], a[1][k], a[2][k], a[3][k]);
        let lane3 = |a: &[Lanes; 3]| Vec3::new(a[0][k], a[1][k], a[2][k]);
        let object = lane4(&self.object);
        let element = (self.element[k] != usize::MAX).then_some(self.element[k]);
        if self.scalar {
            // What the scalar path reads of the attributes is what the
            // batch kept.
            let mut current = CurrentAttribs {
                color: self.color[k],
                secondary_color: self.secondary[k],
                normal: lane3(&self.normal),
                fog_coord: self.fog_coord[k],
                edge_flag: self.edge[k],
                ..CurrentAttribs::default()
            };
            for u in live_units(self.needs.units) {
                current.texcoord[u] = self.texcoord[u][k];
            }
            setup.process_into(object, &current, lighting, products, out);
            return element;
        }
        let clip = lane4(&self.clip);
        out.clip = clip;
        match &setup.lighting {
            None => {
                out.color = [if self.points {
                    clamp_unit(self.color[k])
                } else {
                    self.unit_color[k]
                }; 2];
                let secondary = if setup.color_sum {
                    clamp_unit(self.secondary[k])
                } else {
                    Vec4::ZERO
                };
                out.secondary = [secondary; 2];
                out.eye = EyeAttribs::default();
            }
            Some(light) => {
                // As `light_lanes` stored them.
                let face = |a: &[[Lanes; 4]; 2]| {
                    let front = lane4(&a[0]);
                    [front, if self.two_faces { lane4(&a[1]) } else { front }]
                };
                out.color = face(&self.primary);
                out.secondary = if light.separate_specular {
                    face(&self.specular)
                } else {
                    [Vec4::ZERO; 2]
                };
                out.eye = if setup.per_pixel {
                    EyeAttribs {
                        position: if light.needs_eye_position {
                            lane3(&self.eye)
                        } else {
                            Vec3::ZERO
                        },
                        normal: lane3(&self.eye_normal),
                        color: self.color[k],
                    }
                } else {
                    EyeAttribs::default()
                };
            }
        }
        let t = &mut out.texcoord;
        t.mask = setup.tex_mask;
        if setup.tex_mask == 0 {
            // No unit's coordinates to write.
        } else if self.plain_unit0 {
            t.units[0] = self.texcoord[0][k];
        } else {
            let current = CurrentAttribs {
                normal: lane3(&self.normal),
                ..CurrentAttribs::default()
            };
            for u in live_units(setup.tex_mask) {
                t.units[u] = setup.unit_texcoord(&setup.tex_units[u], self.texcoord[u][k], &current, object);
            }
        }
        out.edge = self.edge[k];
        let eye_position = if setup.user_planes.is_empty() {
            Vec4::ZERO
        } else {
            setup.modelview * object
        };
        out.window = if self.inside >> k & 1 != 0 {
            WindowPos {
                x: self.window[0][k],
                y: self.window[1][k],
                z: self.window[2][k],
                inv_w: self.window[3][k],
                snap: [self.snap[0][k], self.snap[1][k]],
                inside: setup.user_planes.is_empty() || setup.user_planes.contains(eye_position),
            }
        } else {
            WindowPos::default()
        };
        out.eye_position = eye_position;
        out.fog = if !setup.fog {
            0.0
        } else if setup.fog_from_coord {
            self.fog_coord[k].abs()
        } else {
            setup.modelview.row(2).dot(object).abs()
        };
        out.point_size = setup.point.map_or(0.0, |p| p.size_at(setup.modelview * object));
        element
    }
}

/// Triangles drawn from the batch's columns, without writing their
/// vertices out (`gl::context` draws `GL_TRIANGLES` so when their
/// corners need no clipping).
impl VertexBatch {
    /// The lanes of vertices `i..i + 3` (in order) when the three were
    /// processed in lanes by this batch and lie inside the near and far
    /// planes and the guard band, so that their triangle needs no clipping
    /// (the caller checks there is no user clip plane).
    #[inline(always)]
    pub fn unclipped_lanes(&self, i: usize) -> Option<[usize; 3]> {
        if self.scalar || i + 3 > self.len {
            return None;
        }
        let all_inside = |k: [usize; 3]| {
            let bits = (self.inside >> k[0]) & (self.inside >> k[1]) & (self.inside >> k[2]);
            (bits & 1 != 0).then_some(k)
        };
        if self.len == self.lanes {
            // Every vertex is its own lane, in order (as in
            // `points_outside`): lanes i..i + 3, below CAPACITY as
            // i + 3 ≤ len, their three bits tested at once.
            let k = i & (CAPACITY - 1);
            return (self.inside >> k & 0b111 == 0b111).then_some([
                k,
                (k + 1) & (CAPACITY - 1),
                (k + 2) & (CAPACITY - 1),
            ]);
        }
        let lane = |e: &Entry| match *e {
            // Below CAPACITY: the mask changes nothing, and the lanes'
            // columns are then read without a bound check.
            Entry::Lane(k) => Some(usize::from(k) & (CAPACITY - 1)),
            Entry::Copy(_) => None,
        };
        let [a, b, c] = self.entries.get(i..i + 3)? else {
            return None;
        };
        all_inside([lane(a)?, lane(b)?, lane(c)?])
    }

    /// [`Self::unclipped_lanes`] when the batch holds its vertices in lane
    /// order (no copies: vertex i is lane i): the first of the three lanes,
    /// whose triangle's corners [`Self::run_corners`] reads side by side.
    #[inline(always)]
    pub fn unclipped_run(&self, i: usize) -> Option<usize> {
        if self.scalar || self.len != self.lanes || i + 3 > self.len {
            return None;
        }
        // Below CAPACITY - 2, as i + 3 ≤ len ≤ CAPACITY.
        (self.inside >> i & 0b111 == 0b111).then_some(i)
    }

    /// The batch holds its vertices in lane order (vertex i is lane i) and
    /// went through the lanes: [`Self::unclipped_run`] then needs only the
    /// inside bits ([`Self::run_triangles`]).
    #[inline(always)]
    pub fn in_lane_order(&self) -> bool {
        !self.scalar && self.len == self.lanes
    }

    /// How many triangles of `GL_TRIANGLES` from vertex `i` (in a batch
    /// [in lane order](Self::in_lane_order), `i < len`) a run may take, as
    /// testing each in turn would find: while a whole triangle is left,
    /// its three lanes are all inside and no primitive ends (bit j of
    /// `ends`: after vertex j) after its first or second vertex; the one
    /// after whose third a primitive ends is the last. Found from the bits
    /// of every third vertex at once.
    #[inline(always)]
    pub fn run_triangles(&self, i: usize, ends: u64) -> usize {
        // Bits 0, 3, 6, …, 63: the first vertices of the triangles from i.
        const FIRSTS: u64 = 0x9249_2492_4924_9249;
        let i = i & (CAPACITY - 1);
        let (inside, ends) = (self.inside >> i, ends >> i);
        let whole = inside & inside >> 1 & inside >> 2 & !(ends | ends >> 1);
        let taken = (!whole & FIRSTS).trailing_zeros() as usize / 3;
        let last = (ends >> 2 & FIRSTS).trailing_zeros() as usize / 3 + 1;
        taken.min(last).min(self.len.saturating_sub(i) / 3)
    }

    /// [`Self::corners`] of lanes `k..k + 3` (from [`Self::unclipped_run`]).
    #[inline(always)]
    pub fn run_corners(&self, setup: &VertexSetup, k: usize, flat: usize) -> RunCorners<'_> {
        // Within the columns (k + 3 ≤ CAPACITY): their reads need no
        // bound check.
        let k = k.min(CAPACITY - 3);
        RunCorners {
            batch: self,
            k,
            flat: k + flat.min(2),
            lit: setup.lighting.is_some(),
        }
    }

    /// The element index of lane `k` when it holds a `glDrawElements`
    /// vertex.
    #[inline(always)]
    pub fn lane_element(&self, k: usize) -> Option<usize> {
        let e = self.element[k % CAPACITY];
        (e != usize::MAX).then_some(e)
    }

    /// The corners of the triangle of lanes `k` (from
    /// [`Self::unclipped_lanes`]) whose provoking vertex is `k[flat]`, as
    /// [`Self::write`] would write them for `setup`.
    #[inline(always)]
    pub fn corners(&self, setup: &VertexSetup, k: [usize; 3], flat: usize) -> LaneCorners<'_> {
        LaneCorners {
            batch: self,
            k,
            flat: k[flat.min(2)],
            lit: setup.lighting.is_some(),
        }
    }

    /// The primary colour of face `side` that [`Self::write`] gives lane
    /// `k`: the current colour clamped (in lanes), or the face's lit colour.
    #[inline(always)]
    fn lane_color(&self, k: usize, side: usize, lit: bool) -> Vec4 {
        if !lit {
            // One vector: as four floats, the record's colours were
            // copied (and spilled) one float at a time.
            return self.unit_color[k];
        }
        let face = &self.primary[usize::from(side == 1 && self.two_faces)];
        Vec4::new(face[0][k], face[1][k], face[2][k], face[3][k])
    }
}

/// Line segments drawn from the batch's columns, without writing their
/// vertices out (`gl::context` draws a held line primitive so when none of
/// its vertices needs clipping).
impl VertexBatch {
    /// Whether vertex `i` of a batch [in lane order](Self::in_lane_order)
    /// needs no clipping as a line's end: inside the near and far planes
    /// and the guard band (its window position was made) and inside the
    /// view volume, as `sink::line_inside` tests it (the caller checks
    /// there is no user clip plane and no depth clamping).
    #[inline(always)]
    pub fn line_end_inside(&self, i: usize) -> bool {
        // Below CAPACITY (i < len): the mask changes nothing.
        let k = i & (CAPACITY - 1);
        let c = &self.clip;
        self.inside >> k & 1 != 0 && point_visible(Vec4::new(c[0][k], c[1][k], c[2][k], c[3][k]), false)
    }

    /// The line end [`Self::write`] would give vertex `i` of a batch [in
    /// lane order](Self::in_lane_order) inside the guard band: its window
    /// position and front colours, and its snapped position.
    #[inline(always)]
    pub fn line_end(&self, setup: &VertexSetup, i: usize) -> (End, [i32; 2]) {
        let k = i & (CAPACITY - 1);
        let [x, y, z, inv_w] = &self.window;
        let secondary = match &setup.lighting {
            None if setup.color_sum => clamp_unit(self.secondary[k]),
            Some(light) if light.separate_specular => {
                let s = &self.specular[0];
                Vec4::new(s[0][k], s[1][k], s[2][k], s[3][k])
            }
            _ => Vec4::ZERO,
        };
        let end = End {
            x: x[k],
            y: y[k],
            z: z[k],
            inv_w: inv_w[k],
            color: self.lane_color(k, 0, setup.lighting.is_some()),
            secondary,
        };
        (end, [self.snap[0][k], self.snap[1][k]])
    }
}

/// A triangle's corners in the batch's columns.
pub struct LaneCorners<'a> {
    batch: &'a VertexBatch,
    k: [usize; 3],
    /// The provoking vertex's lane.
    flat: usize,
    lit: bool,
}

// Arrays written out element by element: `[T; 3]::map` was not inlined
// here (a call per element, a third of the triangle's time).
impl Corners for LaneCorners<'_> {
    #[inline(always)]
    fn snap(&self) -> [[i32; 2]; 3] {
        let ([x, y], [a, b, c]) = (&self.batch.snap, self.k);
        [[x[a], y[a]], [x[b], y[b]], [x[c], y[c]]]
    }

    #[inline(always)]
    fn depth(&self) -> ([f32; 3], [f32; 3]) {
        let ([_, _, z, inv_w], [a, b, c]) = (&self.batch.window, self.k);
        ([z[a], z[b], z[c]], [inv_w[a], inv_w[b], inv_w[c]])
    }

    #[inline(always)]
    fn colors(&self, side: usize) -> [[f32; 4]; 3] {
        let color = |k| self.batch.lane_color(k, side, self.lit).to_array();
        let [a, b, c] = self.k;
        [color(a), color(b), color(c)]
    }

    #[inline(always)]
    fn flat_color(&self, side: usize) -> Vec4 {
        self.batch.lane_color(self.flat, side, self.lit)
    }
}

/// The corners of a triangle of three lanes side by side, `k..k + 3`
/// (`k + 3 ≤ CAPACITY`): [`LaneCorners`] read three columns' neighbours.
pub struct RunCorners<'a> {
    batch: &'a VertexBatch,
    k: usize,
    /// The provoking vertex's lane.
    flat: usize,
    lit: bool,
}

impl Corners for RunCorners<'_> {
    #[inline(always)]
    fn snap(&self) -> [[i32; 2]; 3] {
        let ([x, y], k) = (&self.batch.snap, self.k);
        [[x[k], y[k]], [x[k + 1], y[k + 1]], [x[k + 2], y[k + 2]]]
    }

    #[inline(always)]
    fn depth(&self) -> ([f32; 3], [f32; 3]) {
        let ([_, _, z, inv_w], k) = (&self.batch.window, self.k);
        ([z[k], z[k + 1], z[k + 2]], [inv_w[k], inv_w[k + 1], inv_w[k + 2]])
    }

    #[inline(always)]
    fn colors(&self, side: usize) -> [[f32; 4]; 3] {
        let color = |k| self.batch.lane_color(k, side, self.lit).to_array();
        let k = self.k;
        [color(k), color(k + 1), color(k + 2)]
    }

    #[inline(always)]
    fn flat_color(&self, side: usize) -> Vec4 {
        self.batch.lane_color(self.flat, side, self.lit)
    }
}

/// The mask of the `n` lowest bits (n ≤ 64).
fn low_bits(n: usize) -> u64 {
    if n >= 64 { u64::MAX } else { (1 << n) - 1 }
}

/// Eight vectors of three components.
#[derive(Clone, Copy)]
struct V3<F> {
    x: F,
    y: F,
    z: F,
}

impl<F: Lane> V3<F> {
    #[inline(always)]
    fn splat(v: Vec3) -> V3<F> {
        V3 {
            x: F::splat(v.x),
            y: F::splat(v.y),
            z: F::splat(v.z),
        }
    }

    #[inline(always)]
    fn load(a: &[Lanes; 3], start: usize) -> V3<F> {
        let [x, y, z] = load::<F, 3>(a, start);
        V3 { x, y, z }
    }

    /// (x·x' + y·y') + z·z', as `Vec3::dot`.
    #[inline(always)]
    fn dot(self, o: V3<F>) -> F {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Each component times `s`, as `Vec3 * f32`.
    #[inline(always)]
    fn scale(self, s: F) -> V3<F> {
        V3 {
            x: self.x * s,
            y: self.y * s,
            z: self.z * s,
        }
    }

    /// `a` in the lanes of `mask`, `b` in the others.
    #[inline(always)]
    fn select(mask: F, a: V3<F>, b: V3<F>) -> V3<F> {
        V3 {
            x: mask.bitselect(a.x, b.x),
            y: mask.bitselect(a.y, b.y),
            z: mask.bitselect(a.z, b.z),
        }
    }
}

impl<F: Lane> std::ops::Add for V3<F> {
    type Output = V3<F>;
    #[inline(always)]
    fn add(self, o: V3<F>) -> V3<F> {
        V3 {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
}

impl<F: Lane> std::ops::Sub for V3<F> {
    type Output = V3<F>;
    #[inline(always)]
    fn sub(self, o: V3<F>) -> V3<F> {
        V3 {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
}

impl<F: Lane> std::ops::Mul for V3<F> {
    type Output = V3<F>;
    #[inline(always)]
    fn mul(self, o: V3<F>) -> V3<F> {
        V3 {
            x: self.x * o.x,
            y: self.y * o.y,
            z: self.z * o.z,
        }
    }
}

impl<F: Lane> std::ops::Neg for V3<F> {
    type Output = V3<F>;
    /// A sign flip, as the scalar negation (−0 stays distinct from 0).
    #[inline(always)]
    fn neg(self) -> V3<F> {
        V3 {
            x: -self.x,
            y: -self.y,
            z: -self.z,
        }
    }
}

#[inline(always)]
fn load<F: Lane, const N: usize>(a: &[Lanes; N], start: usize) -> [F; N] {
    // A loop rather than `array::from_fn`, whose closure is not inlined
    // into the AVX2 build.
    let mut out = [F::ZERO; N];
    for (o, c) in out.iter_mut().zip(a) {
        let mut v = [0.0; LANES];
        v.copy_from_slice(&c[start..start + LANES]);
        *o = F::new(v);
    }
    out
}

#[inline(always)]
fn store<F: Lane, const N: usize>(a: &mut [Lanes; N], start: usize, v: [F; N]) {
    for (c, v) in a.iter_mut().zip(v) {
        c[start..start + LANES].copy_from_slice(&v.to_array());
    }
}

/// A matrix column splat across the lanes.
struct V4<F> {
    x: F,
    y: F,
    z: F,
    w: F,
}

impl<F: Lane> V4<F> {
    #[inline(always)]
    fn splat(v: Vec4) -> V4<F> {
        V4 {
            x: F::splat(v.x),
            y: F::splat(v.y),
            z: F::splat(v.z),
            w: F::splat(v.w),
        }
    }
}

/// `m * v` for eight vectors, in the order of glam's `Mat4 * Vec4`:
/// ((x-column·x + y-column·y) + z-column·z) + w-column·w.
#[inline(always)]
fn transform<F: Lane>(m: &Mat4, [x, y, z, w]: [F; 4]) -> [F; 4] {
    let (a, b, c, d) = (
        V4::<F>::splat(m.x_axis),
        V4::<F>::splat(m.y_axis),
        V4::<F>::splat(m.z_axis),
        V4::<F>::splat(m.w_axis),
    );
    [
        a.x * x + b.x * y + c.x * z + d.x * w,
        a.y * x + b.y * y + c.y * z + d.y * w,
        a.z * x + b.z * y + c.z * z + d.z * w,
        a.w * x + b.w * y + c.w * z + d.w * w,
    ]
}

/// `m * v` for eight vectors, as glam's `Mat3 * Vec3`.
#[inline(always)]
fn transform3<F: Lane>(m: &Mat3, v: V3<F>) -> V3<F> {
    let c = |a: Vec3| V3::<F>::splat(a);
    let (a, b, d) = (c(m.x_axis), c(m.y_axis), c(m.z_axis));
    V3 {
        x: a.x * v.x + b.x * v.y + d.x * v.z,
        y: a.y * v.x + b.y * v.y + d.y * v.z,
        z: a.z * v.x + b.z * v.y + d.z * v.z,
    }
}

/// The normal as the lighting equation sees it (`VertexSetup::eye_normal`).
#[inline(always)]
fn eye_normal<F: Lane>(setup: &VertexSetup, normal: V3<F>) -> V3<F> {
    let n = transform3(&setup.normal_matrix, normal);
    match setup.normal_scaling {
        NormalScaling::None => n,
        NormalScaling::Rescale(f) => n.scale(F::splat(f)),
        NormalScaling::Normalize => {
            let len2 = n.dot(n);
            let len = len2.sqrt();
            let divided = V3 {
                x: n.x / len,
                y: n.y / len,
                z: n.z / len,
            };
            V3::select(len2.simd_gt(F::ZERO), divided, n)
        }
    }
}

/// `v` scaled to unit length where it is not zero (the equation's
/// `normalized`: times the reciprocal of the length).
#[inline(always)]
fn normalized<F: Lane>(v: V3<F>) -> V3<F> {
    let len2 = v.dot(v);
    let inv = F::ONE / len2.sqrt();
    V3::select(len2.simd_gt(F::ZERO), v.scale(inv), v)
}

/// max(v, 0), NaN to 0, as the equation's `max0`.
#[inline(always)]
fn max0(v: f32) -> f32 {
    if v > 0.0 { v } else { 0.0 }
}

/// `light`'s power of max(x, 0) to `e` in the lanes of `mask` below
/// `valid`, zero elsewhere: per lane, the function the scalar path calls
/// (or the value it gave for the same bits).
#[inline(always)]
fn pow_lanes<F: Lane>(memo: &mut PowMemo, light: &LightSetup, x: F, e: f32, mask: F, valid: usize) -> F {
    let mut todo = mask.to_bitmask() & low_bits(valid) as u32;
    if todo == 0 {
        return F::ZERO;
    }
    // The bases and their memo slots for all eight lanes at once (vector
    // operations), then only the lanes that need a power, one set bit
    // after another.
    let xs = x.to_array();
    let mut bases = [0u32; LANES];
    let mut slots = [0u32; LANES];
    let eb = e.to_bits();
    for k in 0..LANES {
        let b = max0(xs[k]).to_bits();
        bases[k] = b;
        slots[k] = PowMemo::slot(b, eb);
    }
    let exponent = u64::from(eb) << 32;
    let mut out = [0.0; LANES];
    while todo != 0 {
        let i = todo.trailing_zeros() as usize & (LANES - 1);
        out[i] = memo.pow_at(light, slots[i], u64::from(bases[i]) | exponent);
        todo &= todo - 1;
    }
    F::new(out)
}

/// Slots of [`PowMemo`] (a power of two).
const POW_MEMO: usize = 256;

/// The last powers computed, by the bits of base and exponent: a vertex
/// drawn again (a mesh sent as separate triangles repeats each vertex for
/// each triangle around it) needs the very powers it needed before, and a
/// power is a function of its two arguments' bits, so a remembered value
/// is the one the call would give.
struct PowMemo {
    /// Powers by `fast_pow` (`LightSetup::fast_pow`), else by `powf`.
    fast: bool,
    /// Per slot the base's bits (low half) and the exponent's (high half).
    /// The base is never NaN (a power is taken of max(x, 0)), so the empty
    /// slots' all-ones key never matches.
    keys: [u64; POW_MEMO],
    powers: [f32; POW_MEMO],
}

impl PowMemo {
    const EMPTY: u64 = u64::MAX;

    fn new() -> PowMemo {
        PowMemo {
            fast: false,
            keys: [Self::EMPTY; POW_MEMO],
            powers: [0.0; POW_MEMO],
        }
    }

    /// Forgets the powers if `light` computes them another way.
    fn keep_for(&mut self, light: &LightSetup) {
        if self.fast != light.fast_pow {
            self.fast = light.fast_pow;
            self.keys = [Self::EMPTY; POW_MEMO];
        }
    }

    /// The slot of base bits `x` and exponent bits `e` (below [`POW_MEMO`]).
    #[inline(always)]
    fn slot(x: u32, e: u32) -> u32 {
        (x ^ (x >> 13) ^ e) & (POW_MEMO as u32 - 1)
    }

    /// `light.pow(x, e)`, remembered (the lanes take [`Self::pow_at`]).
    #[cfg(test)]
    fn pow(&mut self, light: &LightSetup, x: f32, e: f32) -> f32 {
        let (xb, eb) = (x.to_bits(), e.to_bits());
        self.pow_at(light, Self::slot(xb, eb), u64::from(xb) | u64::from(eb) << 32)
    }

    /// The power of `key` (base bits, exponent bits above them) in `slot`
    /// (its [`Self::slot`]), remembered.
    #[inline(always)]
    fn pow_at(&mut self, light: &LightSetup, slot: u32, key: u64) -> f32 {
        let slot = slot as usize & (POW_MEMO - 1);
        if self.keys[slot] == key {
            return self.powers[slot];
        }
        let p = light.pow(f32::from_bits(key as u32), f32::from_bits((key >> 32) as u32));
        self.keys[slot] = key;
        self.powers[slot] = p;
        p
    }
}

/// Colour clamping as `clamp_unit`: to [0, 1], NaN to 1 (−0 stays −0).
#[inline(always)]
fn clamp8<F: Lane>(v: F) -> F {
    let r = v.simd_lt(F::ZERO).bitselect(F::ZERO, v);
    let r = r.simd_gt(F::ONE).bitselect(F::ONE, r);
    v.is_nan().bitselect(F::ONE, r)
}

/// [`clamp8`] of one vector, in its four lanes, by `maxps` and `minps`
/// (`wide`'s `fast_max` / `fast_min`), whose operands are ordered so that
/// they give `clamp_unit`'s bits: max(0, v) is `0 > v ? 0 : v` (−0 and NaN
/// stay), then min(r, 1) is `r < 1 ? r : 1` (NaN becomes 1). Two
/// instructions instead of glam's compares and selects (a third of the
/// unlit lanes' work). Eight colours gathered into lanes of eight were
/// clamped component by component: the compiler transposed them.
#[inline(always)]
fn clamp_vec4(v: Vec4) -> Vec4 {
    let r = f32x4::ZERO.fast_max(f32x4::new(v.to_array()));
    Vec4::from_array(r.fast_min(f32x4::ONE).to_array())
}

/// One face lit for eight vertices: the primary colour (with the
/// material's alpha, `alpha` already clamped) and the secondary colour, clamped, as
/// `LightSetup::shade_products`. Each step mirrors `LightSetup::equation`.
#[inline(always)]
fn shade<F: Lane, const LOCAL: bool>(
    light: &LightSetup,
    p: &FaceProducts<f32>,
    alpha: F,
    eye: V3<F>,
    n: V3<F>,
    valid: usize,
    memo: &mut PowMemo,
) -> ([F; 4], [F; 4]) {
    let zero = F::ZERO;
    let mut color = V3::splat(p.base);
    let mut specular_sum = V3::splat(Vec3::ZERO);
    let to_eye = if LOCAL { normalized(-eye) } else { V3::splat(Vec3::Z) };
    for i in 0..light.lights.len().min(MAX_LIGHTS) {
        let (l, products) = (&light.lights[i], &p.lights[i]);
        let (to_light, mut factor, half_infinite) = match l.placement {
            Placement::Directional {
                to_light,
                half_infinite,
            } => (V3::splat(to_light), F::ONE, Some(half_infinite)),
            Placement::Positional { position, attenuation } => {
                let d_vec = V3::splat(position) - eye;
                let d = d_vec.dot(d_vec).sqrt();
                let to_light = V3::select(d.simd_gt(zero), d_vec.scale(F::ONE / d), d_vec);
                let att = match attenuation {
                    None => F::ONE,
                    Some([k0, k1, k2]) => {
                        let (k0, k1, k2) = (F::splat(k0), F::splat(k1), F::splat(k2));
                        F::ONE / (k0 + k1 * d + k2 * d * d)
                    }
                };
                (to_light, att, None)
            }
        };
        if let Some(spot) = &l.spot {
            let cos = (-to_light).dot(V3::splat(spot.direction));
            let inside = cos.simd_gt(F::splat(spot.cos_cutoff));
            factor *= pow_lanes(memo, light, cos, spot.exponent, inside, valid);
        }
        let light_dir = LightDir {
            to_light,
            half_infinite,
            factor,
        };
        let sums = (&mut color, &mut specular_sum);
        // A factor of 1 in every lane (no attenuation, no spot) is left
        // out: the scalar path's products by 1 change no number.
        let unit = l.spot.is_none()
            && match l.placement {
                Placement::Directional { .. } => true,
                Placement::Positional { attenuation, .. } => attenuation.is_none(),
            };
        if unit {
            add_light::<F, true>(light, p, products, light_dir, n, to_eye, sums, valid, memo);
        } else {
            add_light::<F, false>(light, p, products, light_dir, n, to_eye, sums, valid, memo);
        }
    }
    (
        [clamp8(color.x), clamp8(color.y), clamp8(color.z), alpha],
        [
            clamp8(specular_sum.x),
            clamp8(specular_sum.y),
            clamp8(specular_sum.z),
            zero,
        ],
    )
}

/// A light as seen from eight vertices: the unit vectors towards it, the
/// infinite viewer's halfway vector for a directional light, and the
/// attenuation times the spot factor.
#[derive(Clone, Copy)]
struct LightDir<F> {
    to_light: V3<F>,
    half_infinite: Option<Vec3>,
    factor: F,
}

/// Adds one light's terms for face products `p` (the light's are
/// `products`) to `sums` (the colour and the specular sum), as the loop of
/// `LightSetup::equation` does; `UNIT`: the factor is 1 in every lane, so
/// that its products and its test for zero are left out (they change no
/// number: x · 1 is x, and NaN stays NaN, clamped to 1 alike).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn add_light<F: Lane, const UNIT: bool>(
    light: &LightSetup,
    p: &FaceProducts<f32>,
    products: &LightProducts<Vec3>,
    dir: LightDir<F>,
    n: V3<F>,
    to_eye: V3<F>,
    (color, specular_sum): (&mut V3<F>, &mut V3<F>),
    valid: usize,
    memo: &mut PowMemo,
) {
    let zero = F::ZERO;
    let LightDir {
        to_light,
        half_infinite,
        factor,
    } = dir;
    // The scalar path skips a light whose factor is 0 (NaN is not).
    let active = factor.simd_ne(zero);
    if !UNIT && active.to_bitmask() == 0 {
        return;
    }
    let ambient = V3::splat(products.ambient);
    let n_dot_l = n.dot(to_light);
    let facing = if UNIT {
        n_dot_l.simd_gt(zero)
    } else {
        active & n_dot_l.simd_gt(zero)
    };
    let term = V3::select(facing, ambient + V3::splat(products.diffuse).scale(n_dot_l), ambient);
    if let Some(spec_color) = products.specular
        && facing.to_bitmask() != 0
    {
        let cos = match light.specular_model {
            Specular::Blinn => {
                let h = match (light.local_viewer, half_infinite) {
                    (false, Some(h)) => V3::splat(h),
                    _ => normalized(to_light + to_eye),
                };
                n.dot(h)
            }
            Specular::Phong => {
                let r = n.scale(n_dot_l + n_dot_l) - to_light;
                r.dot(to_eye)
            }
        };
        let shininess = p.shininess;
        let highlight = if shininess == 0.0 {
            facing
        } else {
            facing & cos.simd_gt(zero)
        };
        let power = pow_lanes(memo, light, cos, shininess, highlight, valid);
        let s = V3::splat(spec_color).scale(if UNIT { power } else { power * factor });
        if light.separate_specular {
            *specular_sum = V3::select(highlight, *specular_sum + s, *specular_sum);
        } else {
            *color = V3::select(highlight, *color + s, *color);
        }
    }
    *color = if UNIT {
        *color + term
    } else {
        V3::select(active, *color + term.scale(factor), *color)
    };
}

/// The values of one attribute for a run of vertices given to
/// [`VertexBatch::push_run`].
#[derive(Clone, Copy, Debug)]
pub enum Column<'a> {
    /// The current attribute's value, for every vertex.
    Current,
    /// One value for every vertex.
    Constant([f32; 4]),
    /// One value per vertex, a slice per component: x, y, z, and the
    /// fourth components unless they are all 1.
    PerVertex([&'a [f32]; 3], Option<&'a [f32]>),
}

impl Column<'_> {
    /// Writes the `n` values' components `0..N` into lanes `k..k + n` of
    /// `lanes`, or `current`'s where the column is [`Column::Current`]: a
    /// copy per component.
    #[inline(always)]
    fn write<const N: usize>(&self, lanes: &mut [Lanes; N], k: usize, n: usize, current: [f32; N]) {
        match *self {
            Column::Current => {
                for (c, v) in lanes.iter_mut().zip(current) {
                    c[k..k + n].fill(v);
                }
            }
            Column::Constant(v) => {
                for (c, v) in lanes.iter_mut().zip(v) {
                    c[k..k + n].fill(v);
                }
            }
            Column::PerVertex(xyz, w) => {
                for (lane, src) in lanes.iter_mut().zip(xyz) {
                    lane[k..k + n].copy_from_slice(&src[..n]);
                }
                if N == 4 {
                    match w {
                        Some(w) => lanes[3][k..k + n].copy_from_slice(&w[..n]),
                        None => lanes[3][k..k + n].fill(1.0),
                    }
                }
            }
        }
    }

    /// Writes the column's values into `out` (one per vertex, as many as
    /// `out` holds), `current`'s where the column is [`Column::Current`]:
    /// one loop per kind of column, none tested per vertex.
    #[inline(always)]
    fn write_vectors(&self, out: &mut [Vec4], current: Vec4) {
        match *self {
            Column::Current => out.fill(current),
            Column::Constant(v) => out.fill(Vec4::from_array(v)),
            Column::PerVertex([x, y, z], None) => {
                let n = out.len();
                let (x, y, z) = (&x[..n], &y[..n], &z[..n]);
                for (j, dst) in out.iter_mut().enumerate() {
                    *dst = Vec4::new(x[j], y[j], z[j], 1.0);
                }
            }
            Column::PerVertex([x, y, z], Some(w)) => {
                let n = out.len();
                let (x, y, z, w) = (&x[..n], &y[..n], &z[..n], &w[..n]);
                for (j, dst) in out.iter_mut().enumerate() {
                    *dst = Vec4::new(x[j], y[j], z[j], w[j]);
                }
            }
        }
    }
}

/// Runs of vertices copied in at once (display lists' vertex blocks).
impl VertexBatch {
    /// How many more vertices the batch takes.
    pub fn room(&self) -> usize {
        self.limit.saturating_sub(self.lanes.max(self.len))
    }

    /// Adds `n` vertices (at most [`Self::room`]) as `n` calls of
    /// [`Self::push`] would with `current` changed to each vertex's values:
    /// positions from `position`, colours, normals and unit 0's
    /// coordinates from their columns, the other attributes `current`'s.
    pub fn push_run(
        &mut self,
        n: usize,
        current: &CurrentAttribs,
        position: Column<'_>,
        color: Column<'_>,
        normal: Column<'_>,
        texcoord: Column<'_>,
    ) {
        let n = n.min(self.room());
        let k = self.lanes;
        let needs = self.needs;
        position.write(&mut self.object, k, n, [0.0, 0.0, 0.0, 1.0]);
        if needs.normal {
            normal.write(&mut self.normal, k, n, current.normal.to_array());
        }
        if needs.color {
            color.write_vectors(&mut self.color[k..k + n], current.color);
        }
        if needs.secondary {
            self.secondary[k..k + n].fill(current.secondary_color);
        }
        if needs.fog_coord {
            self.fog_coord[k..k + n].fill(current.fog_coord);
        }
        for u in live_units(needs.units) {
            let lanes = &mut self.texcoord[u][k..k + n];
            if u == 0 {
                texcoord.write_vectors(lanes, current.texcoord[0]);
            } else {
                lanes.fill(current.texcoord[u]);
            }
        }
        self.edge[k..k + n].fill(current.edge_flag);
        self.element[k..k + n].fill(usize::MAX);
        for (j, e) in self.entries[self.len..self.len + n].iter_mut().enumerate() {
            *e = Entry::Lane((k + j) as u8);
        }
        self.lanes += n;
        self.len += n;
    }
}

/// How many of the points at `position` (a run of `n`), from the first
/// on, lie outside the view volume, tested as the batch tests them
/// ([`VertexBatch::process`] then [`VertexBatch::points_outside`]): the
/// same transform and comparisons, eight at a time, read from the columns
/// where they lie (a display list's vertex block) instead of copied into
/// the batch. Such points are clipped away whole; a run of them costs no
/// copy and no batch. Counts in whole chunks of eight (or to the end of
/// the run): stops at the first chunk with a point inside.
pub fn points_outside_run(setup: &VertexSetup, position: Column<'_>, n: usize, depth_clamp: bool) -> usize {
    match position {
        Column::PerVertex(xyz, w) if xyz.iter().chain(&w).all(|c| c.len() >= n) => {
            outside_run::<f32x8>(&setup.mvp, xyz, w, n, depth_clamp)
        }
        Column::Constant(v) => {
            let one = v.map(|c| [c]);
            let [x, y, z, w] = one.each_ref().map(|c| &c[..]);
            match outside_run::<f32x8>(&setup.mvp, [x, y, z], Some(w), 1, depth_clamp) {
                0 => 0,
                _ => n,
            }
        }
        _ => 0,
    }
}

/// [`points_outside_run`] of columns (each at least `n` long), on the
/// lane type `F`.
#[inline(always)]
fn outside_run<F: Lane>(m: &Mat4, xyz: [&[f32]; 3], w: Option<&[f32]>, n: usize, depth_clamp: bool) -> usize {
    // The matrix splat once (`transform`'s operations, in its order).
    let (a, b, c, d) = (
        V4::<F>::splat(m.x_axis),
        V4::<F>::splat(m.y_axis),
        V4::<F>::splat(m.z_axis),
        V4::<F>::splat(m.w_axis),
    );
    let row = |a: F, b: F, c: F, d: F, [x, y, z]: [F; 3], w: Option<F>| {
        // With w = 1, `d * w` is `d` (a product by 1 is exact).
        a * x + b * y + c * z + w.map_or(d, |w| d * w)
    };
    // Whether a point of the chunk is kept (`valid`: its lanes in the
    // run): the x test first, then y, then z; a chunk all outside on one
    // needs no more (where the batch would test them all, and-ed).
    let kept = |v: [F; 3], vw: Option<F>, valid: u32| {
        let cw = row(a.w, b.w, c.w, d.w, v, vw);
        let inside = |m: F| m.to_bitmask() & valid != 0;
        let x_in = row(a.x, b.x, c.x, d.x, v, vw).abs().simd_le(cw);
        if !inside(x_in) {
            return false;
        }
        let xy_in = x_in & row(a.y, b.y, c.y, d.y, v, vw).abs().simd_le(cw);
        if !inside(xy_in) || depth_clamp {
            return inside(xy_in);
        }
        inside(xy_in & row(a.z, b.z, c.z, d.z, v, vw).abs().simd_le(cw))
    };
    let [xs, ys, zs] = xyz.map(|c| &c[..n.min(c.len())]);
    let full = n / LANES;
    if w.is_none() {
        // Whole chunks straight from the columns.
        let (xc, yc, zc) = (
            xs.as_chunks::<LANES>().0,
            ys.as_chunks::<LANES>().0,
            zs.as_chunks::<LANES>().0,
        );
        for (i, ((x, y), z)) in xc.iter().zip(yc).zip(zc).enumerate().take(full) {
            if kept([F::new(*x), F::new(*y), F::new(*z)], None, u32::from(u8::MAX)) {
                return i * LANES;
            }
        }
    }
    // The rest (or all, with w), eight at a time, past the run filled.
    let chunk = |col: &[f32], start: usize, fill: f32| {
        let mut v = [fill; LANES];
        let src = col.get(start..n.min(start + LANES)).unwrap_or_default();
        v[..src.len()].copy_from_slice(src);
        F::new(v)
    };
    let mut start = if w.is_none() { full * LANES } else { 0 };
    while start < n {
        let v = [chunk(xs, start, 0.0), chunk(ys, start, 0.0), chunk(zs, start, 0.0)];
        let vw = w.map(|col| chunk(col, start, 1.0));
        if kept(v, vw, low_bits((n - start).min(LANES)) as u32) {
            break;
        }
        start += LANES;
    }
    start.min(n)
}

/// For tests comparing builds of the lane code.
#[cfg(test)]
impl VertexBatch {
    /// The bits of everything the lanes computed for the batch's lanes:
    /// clip, eye and eye-normal positions, both faces' colours, window
    /// positions and snaps, the clamped unlit colours, the inside flags and
    /// the outside masks.
    pub(crate) fn lane_bits(&self) -> Vec<u32> {
        let n = self.lanes;
        let mut bits = Vec::new();
        let columns = self.clip.iter().chain(&self.eye).chain(&self.eye_normal);
        let faces = self.primary.iter().chain(&self.specular).flatten();
        // Any NaN counts as one (the compiler may swap the operands of a
        // sum or a product, and with them which NaN of two comes out).
        for c in columns.chain(faces).chain(&self.window) {
            bits.extend(c[..n].iter().map(|v| if v.is_nan() { u32::MAX } else { v.to_bits() }));
        }
        for s in &self.snap {
            bits.extend(s[..n].iter().map(|&v| v as u32));
        }
        bits.extend(self.unit_color[..n].iter().flat_map(|c| c.to_array().map(f32::to_bits)));
        bits.extend((0..n).map(|k| (self.inside >> k & 1) as u32));
        bits.extend([self.outside_xy, self.outside_z].map(|m| (m & low_bits(n)) as u32));
        bits.extend([self.outside_xy, self.outside_z].map(|m| ((m & low_bits(n)) >> 32) as u32));
        bits
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::options::{Quality, RenderOptions};

    /// The unlit lanes' clamp gives `clamp_unit`'s bits: ±0, NaN of
    /// either sign, the infinities, subnormals, the ends and their
    /// neighbours, and a sweep of values from −2 to 2.
    #[test]
    fn the_lanes_colour_clamp_is_clamp_unit() {
        let mut values = vec![
            0.0,
            -0.0,
            f32::NAN,
            -f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MIN_POSITIVE / 2.0,
            -f32::MIN_POSITIVE / 2.0,
            1.0,
            f32::from_bits(1.0f32.to_bits() + 1),
            f32::from_bits(1.0f32.to_bits() - 1),
            f32::MAX,
            f32::MIN,
        ];
        values.extend((0..=4096).map(|i| -2.0 + i as f32 / 1024.0));
        for quad in values.chunks(4).chain(values.windows(4)) {
            let mut v = [0.5; 4];
            v[..quad.len()].copy_from_slice(quad);
            let (got, want) = (clamp_vec4(Vec4::from_array(v)), clamp_unit(Vec4::from_array(v)));
            assert_eq!(
                got.to_array().map(f32::to_bits),
                want.to_array().map(f32::to_bits),
                "{v:?}"
            );
        }
    }

    fn light_setup(quality: Quality) -> LightSetup {
        let options = RenderOptions {
            quality,
            ..RenderOptions::default()
        };
        LightSetup::new(&Lighting::default(), &options)
    }

    /// The memo gives what `LightSetup::pow` gives, for bases and exponents
    /// that come again, collide in its slots and differ only in the
    /// exponent (1, 2 and 8 differ only in their exponent field, so they
    /// share slots), and after the way of computing powers changes.
    #[test]
    fn remembered_powers_are_the_powers() {
        let mut memo = PowMemo::new();
        let mut seed = 0x2545_f491_u32;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed
        };
        let mut hits = 0;
        for quality in [Quality::Conformant, Quality::Fast, Quality::Conformant] {
            let light = light_setup(quality);
            memo.keep_for(&light);
            let bases: Vec<f32> = (0..300).map(|_| (next() % 1000) as f32 / 999.0).collect();
            for round in 0..4000 {
                let x = bases[next() as usize % bases.len()];
                let e: f32 = [0.0, 1.0, 2.0, 8.0, 7.5, 40.0, 40.000_004, 128.0][(next() % 8) as usize];
                let i = PowMemo::slot(x.to_bits(), e.to_bits()) as usize;
                hits += usize::from(memo.keys[i] == u64::from(x.to_bits()) | u64::from(e.to_bits()) << 32);
                let want = light.pow(x, e);
                assert_eq!(
                    memo.pow(&light, x, e).to_bits(),
                    want.to_bits(),
                    "{quality:?} {round}: {x}^{e}"
                );
            }
        }
        assert!(hits > 500, "{hits} remembered");
        // Fast powers differ from exact ones, so remembering across the
        // change would have shown above.
        assert_ne!(light_setup(Quality::Fast).pow(0.7f32, 40.0), 0.7f32.powf(40.0));
    }
}
