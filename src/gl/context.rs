//! The GL context: all state, the sticky error, the primitive being
//! assembled, and the drawable it renders into.
//!
//! State lives in [`State`]; anything that derived setups depend on is
//! changed through [`Context::state_mut`], which drops the cached
//! [`Derived`] setups so the next `glBegin` recomputes them, or through
//! [`Context::update`] and [`Context::change_state`], which drop them only
//! when the value changed, or [`Context::matrices_mut`], after which only
//! the transform is recomputed. Current vertex attributes and materials
//! (which may change between `glBegin` and `glEnd`) are read per vertex and
//! never invalidate anything. No state change flushes the binned scene: each
//! binned triangle keeps the fragment state it was drawn with.
//!
//! The vertices of a primitive are collected in a [`VertexBatch`] and
//! processed eight at a time (at `glEnd`, when the batch is full, and before
//! a `glMaterial` changes what they are lit with), then assembled in order;
//! the `exact` mode and lighting under colour material process each vertex
//! as it arrives. The program's `glEnd` holds a batched primitive in the
//! batch, and its next `glBegin` of the same mode and state continues it,
//! so that small primitives share the lanes; any other command draws the
//! held primitives first (the entry points and the state gateways do).
//!
//! Independent quads are held back in a batch until something ends it (a
//! state change, another primitive type, a clear, a flush or read-back),
//! because the way a quad is split into two triangles — which shows in its
//! smooth shading — is up to the implementation, and llvmpipe's choice
//! depends on the batch: a fan from the first vertex, unless some vertex of
//! the batch lies outside the view volume or polygons are not filled, when
//! it splits along the other diagonal (as softpipe always does). softgl
//! makes the same choice so its pictures agree with llvmpipe's.

use std::collections::BTreeSet;
use std::ffi::{CStr, CString};
use std::sync::Arc;

use glam::{Vec3, Vec4};

use super::accum::{self, AccumState};
use super::arrays::ClientArrays;
use super::attrib_stack::AttribStacks;
use super::buffers::{ColorState, DepthState, Hints, Scissor, Viewport};
use super::clip_plane::ClipPlanes;
use super::derive::{Derived, derive, with_new_matrices};
use super::error::{GlError, GlResult, check_value};
use super::fragment_ops::{AlphaTest, BlendState, FogState};
use super::lighting::Lighting;
use super::lists::DisplayLists;
use super::matrix::{MatrixMode, MatrixState};
use super::pixels::PixelStore;
use super::pixels::transfer::{PixelMaps, PixelMode};
use super::point::PointParams;
use super::polygon::PolygonState;
use super::select::{RenderMode, RenderModeState};
use super::texture::TextureState;
use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::framebuffer::{BufferConfig, DEPTH_MAX, Framebuffer, MAX_DIMENSION};
use crate::pipeline::Vertex;
use crate::pipeline::assemble::{Assembler, Mode, Primitive, QuadSplit, split_quad};
use crate::pipeline::fragment::DrawTargets;
use crate::pipeline::light::MaterialProducts;
use crate::pipeline::options::RenderOptions;
use crate::pipeline::raster::scene::{BandDone, Clear, ColorClear, Scene};
use crate::pipeline::raster::{FillCache, PolygonMode};
use crate::pipeline::sink;
use crate::pipeline::transform::CurrentAttribs;
use crate::pipeline::vertex_batch::{SCALAR_BELOW, VertexBatch};

/// `GL_RENDERER` with the default options.
const RENDERER: &str = "softgl software rasterizer";

/// GL state that the derived setups are computed from.
#[derive(Clone, Debug)]
pub struct State {
    pub matrices: MatrixState,
    pub lighting: Lighting,
    pub viewport: Viewport,
    pub scissor: Scissor,
    pub polygon: PolygonState,
    /// `glPointParameter`: the derived point size's bounds and attenuation.
    pub point: PointParams,
    /// User clip planes (`glClipPlane`, `GL_CLIP_PLANEi`).
    pub clip_planes: ClipPlanes,
    pub depth: DepthState,
    pub color: ColorState,
    pub stencil_clear: i32,
    /// `glClearAccum`'s value.
    pub accum: AccumState,
    pub pixel: PixelStore,
    /// `glPixelTransfer` and `glPixelZoom` (`GL_PIXEL_MODE_BIT`).
    pub pixel_mode: PixelMode,
    /// The `glPixelMap` tables (in no attribute group).
    pub pixel_maps: Arc<PixelMaps>,
    pub hints: Hints,
    pub alpha_test: AlphaTest,
    pub blend: BlendState,
    pub fog: FogState,
    pub texture: TextureState,
    /// The stencil test, the logic op and the polygon stipple.
    pub stencil: super::stencil::StencilState,
    pub logic_op: super::stencil::LogicOpState,
    pub polygon_stipple: super::stencil::PolygonStipple,
    /// The occlusion query being counted, if any.
    pub occlusion: Option<super::occlusion::ActiveQuery>,
    /// `glSampleCoverage` (`GL_MULTISAMPLE_BIT`).
    pub sample_coverage: super::multisample::SampleCoverage,
    /// `glTexGen`, per texture unit.
    pub texgen: [super::texgen::TexGen; super::texture::MAX_UNITS],
    /// Capabilities softgl accepts but does not implement yet (textures,
    /// stencil, logic ops, ...), so `glIsEnabled` answers truthfully.
    pub other_enables: BTreeSet<GLenum>,
}

struct Begin {
    derived: Arc<Derived>,
    /// The vertices of a `glDrawElements` processed so far.
    elements: Option<Box<ElementCache>>,
    /// Vertices go through the context's [`VertexBatch`]; else each is
    /// processed as it arrives.
    batched: bool,
    /// The vertices sent so far.
    vertices: usize,
}

/// Slots of [`ElementCache`]: more than the vertices a strip or a mesh of
/// quads shares between neighbouring primitives.
const ELEMENT_CACHE: usize = 64;

/// Processed vertices of the current `glDrawElements` by element index,
/// direct-mapped (as a GPU's post-transform cache): a vertex that several
/// primitives share is transformed and lit once. Within one draw the state
/// is fixed and an element sets the same attributes each time, so its
/// vertex is the same each time.
struct ElementCache {
    slots: Box<[(usize, Vertex)]>,
}

impl ElementCache {
    fn new() -> Box<ElementCache> {
        Box::new(ElementCache {
            slots: vec![(usize::MAX, Vertex::default()); ELEMENT_CACHE].into_boxed_slice(),
        })
    }
}

/// The material × light products of `derived`'s lighting set-up with the
/// current materials: made again when either changes (a new set-up, a
/// material write, a new colour-material colour), not per vertex.
struct LitCache {
    derived: Arc<Derived>,
    products: MaterialProducts,
}

/// The products for `derived` and `lighting`, from `cache` when they are
/// still current; `None` when the vertex stage makes none.
#[inline(always)]
fn lit_products<'a>(
    cache: &'a mut Option<LitCache>,
    derived: &Arc<Derived>,
    lighting: &Lighting,
) -> Option<&'a MaterialProducts> {
    let current = cache
        .as_ref()
        .is_some_and(|c| Arc::ptr_eq(&c.derived, derived) && c.products.current_for(lighting));
    if !current {
        remake_products(cache, derived, lighting);
    }
    cache.as_ref().map(|c| &c.products)
}

/// Out of line: kept in the vertex path, the products' code pushed the
/// rest of it out of `glVertex`.
#[cold]
#[inline(never)]
fn remake_products(cache: &mut Option<LitCache>, derived: &Arc<Derived>, lighting: &Lighting) {
    *cache = derived.vertex.products(lighting).map(|products| LitCache {
        derived: Arc::clone(derived),
        products,
    });
}

/// Quads whose split is decided when the batch ends.
struct QuadBatch {
    quads: Vec<[Vertex; 4]>,
    /// Some vertex lies outside the view volume.
    clipped: bool,
    derived: Arc<Derived>,
    /// Fills may take the short way (see [`FillCache::new`]).
    quick: bool,
}

/// A batch ends after this many quads at the latest (Mesa's immediate-mode
/// buffer is of the same order).
const MAX_BATCHED_QUADS: usize = 1024;

/// Outside the view volume or a user clip plane: the vertex needs clipping.
fn outside_view_volume(v: &Vertex, derived: &Derived) -> bool {
    let c = v.clip;
    let in_volume = c.w > 0.0 && c.x.abs() <= c.w && c.y.abs() <= c.w && c.z.abs() <= c.w;
    !(in_volume && derived.vertex.user_planes.contains(v.eye_position))
}

/// Where a primitive goes: the rasterizer, or selection or feedback.
struct Targets<'a> {
    fb: &'a mut Framebuffer,
    scene: &'a mut Scene,
    batch: &'a mut Option<QuadBatch>,
    render: &'a mut RenderModeState,
    /// What the fills drawn with this `Derived` share (a `Targets` lives
    /// within one primitive's set-ups).
    fill: FillCache,
}

/// Draws a primitive, adds a quad to the batch, or (while the render mode
/// is not `GL_RENDER`) sends it to selection or feedback. By reference:
/// taken by value, it was copied once more for the rasterizer, a load of
/// the bytes just stored that stalled (a tenth of a vertex's time).
fn dispatch(p: &Primitive<'_>, derived: &Arc<Derived>, t: &mut Targets<'_>) {
    if t.render.mode != RenderMode::Render {
        sink::send(p, &derived.raster, &mut *t.render);
        return;
    }
    let (fb, scene, batch) = (&mut *t.fb, &mut *t.scene, &mut *t.batch);
    match p {
        Primitive::Quad(q) if derived.raster.batch_quads => {
            let b = batch.get_or_insert_with(|| QuadBatch {
                quads: Vec::new(),
                clipped: false,
                derived: Arc::clone(derived),
                quick: t.fill.quick_allowed(),
            });
            b.clipped |= q.iter().any(|v| outside_view_volume(v, derived));
            b.quads.push(q.map(|v| *v));
            if b.quads.len() >= MAX_BATCHED_QUADS {
                draw_quads(batch.take(), fb, scene);
            }
        }
        other => derived.raster.draw_with(other, fb, scene, &mut t.fill),
    }
}

fn draw_quads(batch: Option<QuadBatch>, fb: &mut Framebuffer, scene: &mut Scene) {
    let Some(b) = batch else { return };
    let raster = &b.derived.raster;
    let unfilled = raster.polygon_mode.iter().any(|m| *m != PolygonMode::Fill);
    let split = if b.clipped || unfilled {
        QuadSplit::OtherDiagonal
    } else {
        QuadSplit::Fan
    };
    let mut cache = FillCache::new(b.quick);
    for q in &b.quads {
        for t in split_quad(&q.each_ref(), split) {
            raster.draw_with(&t, fb, scene, &mut cache);
        }
    }
}

pub struct Context {
    state: State,
    /// The setups last derived; `None` when they must be derived afresh.
    derived: Option<Arc<Derived>>,
    /// Only the current matrices changed since `derived` was computed.
    matrices_changed: bool,
    /// How many times `derived` has been computed.
    derivations: u64,
    /// The material products the vertex stage lights with.
    lit: Option<LitCache>,
    error: Option<GlError>,
    pub current: CurrentAttribs,
    /// The current raster position (`glRasterPos`, `glWindowPos`, `glBitmap`).
    pub raster: super::raster_pos::RasterPos,
    begin: Option<Begin>,
    /// Assembles the primitive being drawn; restarted at every `glBegin`
    /// (it holds five vertices: made afresh and moved into place, it was
    /// most of the cost of a small `glBegin`).
    assembler: Assembler,
    /// The vertices of the primitive being assembled not yet processed.
    vertex_batch: Box<VertexBatch>,
    /// Sends every vertex through the scalar path, and every filled
    /// triangle through the rasterizer's general fill (a test hook: the
    /// batched path and the short way of unclipped triangles must give the
    /// same bytes).
    scalar_front_end: bool,
    /// How many `glBegin`/`glEnd` in a row had fewer vertices than the
    /// batch would process in lanes: after two, the next primitives skip the
    /// batch (a program with a `glBegin` per triangle would only pay for
    /// filling it), until a larger one comes.
    small_primitives: u8,
    /// A primitive ended by `glEnd` whose vertices still wait in the batch
    /// (with those of the primitives before it): a `glBegin` of the same
    /// mode with nothing changed in between continues the batch, so that
    /// a program drawing one triangle per `glBegin` still fills its lanes.
    /// Anything else runs the batch first ([`Self::end_held_primitives`]):
    /// the entry points do so for every command but `glBegin`, `glEnd` and
    /// the per-vertex attributes, and so do the state gateways.
    held: Option<Begin>,
    /// Bit i: a primitive ends after the batch's vertex i.
    ends: u64,
    /// The assembler finished a primitive at the last end in the batch:
    /// the next vertex starts a new one (restarted then, as `glBegin` would).
    restart_due: bool,
    /// Vertices processed by the batch so far (for the tests).
    batched_vertices: u64,
    /// Triangles drawn straight from the batch's columns so far (for the
    /// tests).
    column_triangles: u64,
    /// Line primitives drawn straight from the batch's columns so far (for
    /// the tests).
    column_line_primitives: u64,
    quads: Option<QuadBatch>,
    /// Triangles set up but not yet shaded.
    scene: Scene,
    fb: Framebuffer,
    /// Whether the drawable has been given a size yet (the first time sets
    /// the viewport and scissor to it).
    sized: bool,
    /// Features already reported as not implemented (each once).
    reported: BTreeSet<&'static str>,
    lists: DisplayLists,
    /// Client state: the vertex arrays.
    pub arrays: ClientArrays,
    /// Buffer objects (`glGenBuffers`, `glBufferData`, ...).
    pub buffers: super::buffer_objects::BufferObjects,
    /// Occlusion query objects.
    pub queries: super::occlusion::QueryObjects,
    /// `glPushAttrib` and `glPushClientAttrib`.
    pub attrib_stacks: AttribStacks,
    /// Evaluator maps and grids.
    pub eval: super::eval::EvalState,
    /// The rendering options of this run (from the environment).
    options: RenderOptions,
    /// `glRenderMode`: rendering, selection or feedback.
    pub render_mode: RenderModeState,
    /// `GL_RENDERER`: names the options that are not the default.
    renderer: CString,
}

impl Context {
    pub fn new(config: BufferConfig) -> Context {
        Context::with_options(config, RenderOptions::from_env())
    }

    pub fn with_options(config: BufferConfig, options: RenderOptions) -> Context {
        let described = options.describe();
        let renderer = if described.is_empty() {
            RENDERER.to_owned()
        } else {
            format!("{RENDERER} ({described})")
        };
        let mut other_enables = BTreeSet::new();
        other_enables.insert(GL_DITHER);
        Context {
            state: State {
                matrices: MatrixState::default(),
                lighting: Lighting::default(),
                viewport: Viewport::default(),
                scissor: Scissor {
                    enabled: false,
                    x: 0,
                    y: 0,
                    width: 0,
                    height: 0,
                },
                polygon: PolygonState::default(),
                point: PointParams::default(),
                clip_planes: ClipPlanes::default(),
                depth: DepthState::default(),
                color: ColorState::new(config.double_buffered),
                stencil_clear: 0,
                accum: AccumState::default(),
                pixel: PixelStore::default(),
                pixel_mode: PixelMode::default(),
                pixel_maps: Arc::default(),
                hints: Hints::default(),
                alpha_test: AlphaTest::default(),
                blend: BlendState::default(),
                fog: FogState::default(),
                texture: TextureState::default(),
                stencil: Default::default(),
                logic_op: Default::default(),
                polygon_stipple: Default::default(),
                occlusion: None,
                texgen: Default::default(),
                sample_coverage: Default::default(),
                other_enables,
            },
            derived: None,
            matrices_changed: false,
            derivations: 0,
            lit: None,
            error: None,
            current: CurrentAttribs::default(),
            raster: Default::default(),
            begin: None,
            assembler: Assembler::new(Mode::Points, false),
            vertex_batch: VertexBatch::new(),
            scalar_front_end: false,
            small_primitives: 0,
            held: None,
            ends: 0,
            restart_due: false,
            batched_vertices: 0,
            column_triangles: 0,
            column_line_primitives: 0,
            quads: None,
            scene: Scene::default(),
            fb: Framebuffer::new(config),
            sized: false,
            reported: BTreeSet::new(),
            lists: DisplayLists::default(),
            arrays: ClientArrays::default(),
            buffers: Default::default(),
            queries: Default::default(),
            attrib_stacks: AttribStacks::default(),
            eval: Default::default(),
            options,
            render_mode: RenderModeState::default(),
            renderer: CString::new(renderer).unwrap_or_default(),
        }
    }

    pub fn options(&self) -> &RenderOptions {
        &self.options
    }

    pub fn renderer(&self) -> &CStr {
        &self.renderer
    }

    pub fn state(&self) -> &State {
        &self.state
    }

    /// Mutable state; the derived setups are recomputed before the next
    /// primitive.
    pub fn state_mut(&mut self) -> &mut State {
        self.end_quad_batch();
        self.write_pending_color();
        self.derived = None;
        &mut self.state
    }

    /// Writes the colour a `glColor` gave the colour-material properties
    /// into the materials ([`Lighting::pending_color`]): call before the
    /// materials are read from the state directly (queries, the attribute
    /// stack) or written.
    pub fn write_pending_color(&mut self) {
        if self.state.lighting.write_pending_color() {
            self.lit = None;
        }
    }

    /// State that no derived setup reads (clear values, hints, pixel
    /// storage, the read buffer): changing it keeps every setup. Keep in
    /// step with [`derive`](super::derive::derive), which must not read
    /// what is changed through here.
    pub fn underived_mut(&mut self) -> &mut State {
        &mut self.state
    }

    /// How many times the setups have been derived (afresh or for new
    /// matrices), for the tests that check which commands cost a rebuild.
    pub fn derivations(&self) -> u64 {
        self.derivations
    }

    /// Changes the state through `f`, which returns its result and whether
    /// it changed anything: only then are the derived setups recomputed.
    pub fn change_state<R>(&mut self, f: impl FnOnce(&mut State) -> (R, bool)) -> R {
        self.end_quad_batch();
        self.write_pending_color();
        let (result, changed) = f(&mut self.state);
        if changed {
            self.derived = None;
            self.lit = None;
        }
        result
    }

    /// Changes one group of the state (`group` picks it) through `f`; a
    /// setter that sets what is already there costs no new setups.
    pub fn update<T: Clone + PartialEq>(
        &mut self,
        group: impl Fn(&mut State) -> &mut T,
        f: impl FnOnce(&mut T) -> GlResult,
    ) -> GlResult {
        self.change_state(|s| {
            let target = group(s);
            let before = target.clone();
            let result = f(target);
            let changed = *target != before;
            (result, changed)
        })
    }

    /// The matrix stacks, for a command on the current stack (all but
    /// `glMatrixMode`): when the current matrix changes only the transform
    /// is recomputed; `glPushMatrix`, or a `glPopMatrix` back to the same
    /// matrix, recomputes nothing.
    pub fn matrices_mut<R>(&mut self, f: impl FnOnce(&mut MatrixState) -> R) -> R {
        self.end_quad_batch();
        let m = &mut self.state.matrices;
        let before = (m.mode, *m.current().top());
        let result = f(&mut *m);
        if (m.mode, *m.current().top()) != before {
            self.matrices_changed = true;
        }
        result
    }

    /// `glMatrixMode`: which stack later matrix commands change (no setup
    /// depends on it).
    pub fn set_matrix_mode(&mut self, mode: MatrixMode) {
        self.end_quad_batch();
        self.state.matrices.mode = mode;
    }

    /// Draws the held-back quads (a state change ends their batch, as it
    /// ends llvmpipe's).
    pub fn end_quad_batch(&mut self) {
        // The held primitives come first: they may add quads.
        self.end_held_primitives();
        draw_quads(self.quads.take(), &mut self.fb, &mut self.scene);
    }

    /// Processes and draws the primitives held in the batch after their
    /// `glEnd` ([`Self::end_immediate`]): call before anything they could
    /// depend on changes or anything they draw is looked at.
    #[inline(always)]
    pub fn end_held_primitives(&mut self) {
        if self.held.is_some() {
            self.run_held();
        }
    }

    #[cold]
    #[inline(never)]
    fn run_held(&mut self) {
        self.begin = self.held.take();
        self.run_vertex_batch();
        self.begin = None;
        // The last vertex ended a primitive: the assembler is finished.
        self.restart_due = false;
    }

    /// Draws everything held back (batched quads, binned triangles, the
    /// batch being shaded on the worker), the planes back in place: call
    /// before the framebuffer is read or written otherwise.
    pub fn flush_batch(&mut self) {
        self.end_quad_batch();
        self.scene.flush(&mut self.fb);
    }

    /// [`Self::flush_batch`], handing each band's rows of the front buffer
    /// to `done` as soon as they are final, on the thread that shaded them
    /// (`Scene::flush_presenting`): true when every band's were; false when
    /// there was nothing to shade and `done` was not called.
    pub fn flush_batch_presenting(&mut self, done: BandDone<'_>) -> bool {
        self.end_quad_batch();
        self.scene.flush_presenting(&mut self.fb, done)
    }

    /// Whether binned triangles are being shaded on the worker thread now
    /// (the framebuffer's planes are detached until [`Self::flush_batch`]).
    pub fn shading_in_flight(&self) -> bool {
        self.scene.in_flight()
    }

    /// Shades with `threads` threads from now on (the tests' way to overlap
    /// on a machine of any size); nothing may be binned.
    #[cfg(test)]
    pub(crate) fn set_shading_threads(&mut self, threads: usize) {
        self.flush_batch();
        self.scene = Scene::with_threads(threads);
    }

    /// Lighting state for material and colour-material changes, which the
    /// derived setups do not depend on (the equation reads materials per
    /// vertex). Allowed between `glBegin` and `glEnd`.
    pub fn materials_mut(&mut self) -> &mut Lighting {
        // The vertices so far are lit with the materials they were given.
        self.end_held_primitives();
        self.run_vertex_batch();
        self.write_pending_color();
        self.lit = None;
        &mut self.state.lighting
    }

    pub fn lists(&self) -> &DisplayLists {
        &self.lists
    }

    /// Display lists are not GL state the derived setups read.
    pub fn lists_mut(&mut self) -> &mut DisplayLists {
        &mut self.lists
    }

    /// The framebuffer, for its size and configuration; its pixels lag
    /// behind the binned triangles until [`Self::flush_batch`], and while a
    /// batch is being shaded beside the program its planes are detached
    /// (empty): read pixels only after [`Self::flush_batch`].
    pub fn framebuffer(&self) -> &Framebuffer {
        &self.fb
    }

    /// The framebuffer, up to date (the binned triangles drawn), to read or
    /// write its pixels.
    pub fn framebuffer_mut(&mut self) -> &mut Framebuffer {
        self.flush_batch();
        &mut self.fb
    }

    /// Gives the drawable a size (OSMesaMakeCurrent, window resize). The
    /// first time, the viewport and scissor box are set to it, as GL does
    /// when a context is first made current.
    pub fn resize_drawable(&mut self, width: usize, height: usize) {
        self.flush_batch();
        let (w, h) = (width.min(MAX_DIMENSION), height.min(MAX_DIMENSION));
        self.fb.resize(w, h);
        self.scene.reset();
        self.derived = None;
        if !self.sized {
            self.sized = true;
            let s = &mut self.state;
            s.viewport.set(0, 0, w as i32, h as i32).ok();
            s.scissor = Scissor {
                enabled: false,
                x: 0,
                y: 0,
                width: w as i32,
                height: h as i32,
            };
        }
        if self.begin.is_some() {
            // Made current with a new size between glBegin and glEnd: the
            // rest of the primitive is drawn for the new size, never with
            // the old size's rectangles (which no longer fit the buffers).
            self.run_vertex_batch();
            let d = Arc::new(derive(&self.state, &self.fb, &self.options));
            if let Some(b) = self.begin.as_mut() {
                self.vertex_batch.start(&d.vertex, self.assembler.mode == Mode::Points);
                if self.assembler.mode == Mode::Triangles {
                    self.vertex_batch.keep_triangles_whole();
                }
                b.derived = d;
            }
        }
    }

    // ---- errors -------------------------------------------------------

    /// Records `e` unless an earlier error is still unread.
    pub fn record_error(&mut self, e: GlError) {
        if super::diagnostics::enabled() {
            super::diagnostics::gl_error(self, e);
        }
        self.error.get_or_insert(e);
    }

    /// Records the error an unimplemented feature raises where Mesa's
    /// stub raises one: the program gets it from `glGetError`, but
    /// `--check` does not count it as the program's mistake (the feature is
    /// reported as unimplemented instead).
    pub fn record_unimplemented_error(&mut self, e: GlError) {
        self.error.get_or_insert(e);
    }

    /// `glGetError`.
    pub fn take_error(&mut self) -> GLenum {
        self.error.take().map_or(GL_NO_ERROR, GlError::code)
    }

    /// Says once per process-lifetime of this context that a feature is
    /// accepted but not implemented.
    pub fn report_unimplemented(&mut self, what: &'static str) {
        super::diagnostics::unimplemented(what);
        if self.reported.insert(what) {
            eprintln!("softgl: {what} is not implemented yet; the call is ignored");
        }
    }

    // ---- begin / end and vertices -------------------------------------

    pub fn in_begin_end(&self) -> bool {
        self.begin.is_some()
    }

    fn derived(&mut self) -> Arc<Derived> {
        let fresh = match &self.derived {
            None => Some(derive(&self.state, &self.fb, &self.options)),
            Some(old) if self.matrices_changed => Some(with_new_matrices(old, &self.state, &self.options)),
            Some(_) => None,
        };
        if let Some(d) = fresh {
            self.derived = Some(Arc::new(d));
            self.derivations += 1;
        }
        self.matrices_changed = false;
        Arc::clone(self.derived.as_ref().expect("just computed"))
    }

    /// The setups for the current state, for drawing outside a primitive
    /// (`glBitmap`).
    pub fn raster_setup(&mut self) -> Arc<Derived> {
        self.derived()
    }

    /// `glBegin`.
    pub fn begin(&mut self, mode: GLenum) -> GlResult {
        self.begin_primitive(mode, false)
    }

    /// `glBegin` as the program calls it (not from a display list or an
    /// array draw): continues the primitives held in the batch when they
    /// are of the same mode and nothing they depend on has changed (the
    /// entry points ran them at any other command), and batches a small
    /// primitive too, since its `glEnd` may be held.
    #[inline]
    pub fn begin_immediate(&mut self, mode: GLenum) -> GlResult {
        if self.continue_held(mode) {
            return Ok(());
        }
        self.begin_primitive(mode, true)
    }

    /// `glBegin` continuing the primitives held in the batch, when they are
    /// of `gl_mode` and nothing they depend on changed (no derivation, no
    /// flush, no dispatch: a one-triangle `glBegin` costs a few tests and
    /// stores); false, having done nothing, otherwise.
    #[inline(always)]
    fn continue_held(&mut self, gl_mode: GLenum) -> bool {
        let Some(h) = self.held.as_ref() else {
            return false;
        };
        let unchanged = !self.matrices_changed
            && !self.scalar_front_end
            && self.derived.as_ref().is_some_and(|d| Arc::ptr_eq(d, &h.derived))
            && Mode::from_gl(gl_mode) == Some(self.assembler.mode);
        if !unchanged {
            return false;
        }
        // Nothing is begun while primitives are held: swapped, no `Begin`
        // is dropped.
        debug_assert!(self.begin.is_none());
        std::mem::swap(&mut self.begin, &mut self.held);
        if let Some(b) = self.begin.as_mut() {
            b.vertices = 0;
        }
        // The assembler is restarted (stipple and feedback's line reset
        // too) at its first vertex, after the held primitives are drawn:
        // the last one's end in the batch says so.
        if super::diagnostics::enabled() {
            super::diagnostics::on_begin(self);
        }
        true
    }

    fn begin_primitive(&mut self, gl_mode: GLenum, immediate: bool) -> GlResult {
        if self.begin.is_some() {
            return Err(GlError::InvalidOperation);
        }
        let mode = Mode::from_gl(gl_mode).ok_or(GlError::InvalidEnum)?;
        // Held primitives that `continue_held` could not continue are drawn
        // first.
        self.end_held_primitives();
        if mode != Mode::Quads {
            self.end_quad_batch();
        }
        let derived = self.derived();
        self.scene.stipple_counter = 0;
        self.render_mode.feedback.line_reset = true;
        // Not batched: the `exact` mode's double-precision path, and
        // lighting under colour material, whose material (and so its
        // products) may change at every glColor.
        let setup = &derived.vertex;
        let batched = !self.scalar_front_end
            && setup.double.is_none()
            && !(setup.lighting.is_some() && self.state.lighting.color_material.enabled)
            && (immediate || self.small_primitives < 2);
        if batched {
            self.vertex_batch.start(setup, mode == Mode::Points);
            if mode == Mode::Triangles {
                self.vertex_batch.keep_triangles_whole();
            }
        }
        self.assembler.restart(mode, derived.raster.flat_first);
        self.begin = Some(Begin {
            derived,
            elements: None,
            batched,
            vertices: 0,
        });
        if super::diagnostics::enabled() {
            super::diagnostics::on_begin(self);
        }
        Ok(())
    }

    /// `glEnd`.
    pub fn end(&mut self) -> GlResult {
        self.end_primitive()
    }

    /// `glEnd` as the program calls it: a batched primitive's vertices are
    /// held in the batch (see [`Self::begin_immediate`]); its end is marked
    /// and nothing else is done.
    #[inline]
    pub fn end_immediate(&mut self) -> GlResult {
        if let Some(b) = self.begin.as_ref()
            && b.batched
            && b.elements.is_none()
            && let Some(last) = self.vertex_batch.len().checked_sub(1)
        {
            self.ends |= 1 << last;
            // Nothing is held while a primitive is begun: swapped, no
            // `Begin` is dropped.
            debug_assert!(self.held.is_none());
            std::mem::swap(&mut self.held, &mut self.begin);
            return Ok(());
        }
        self.end_primitive()
    }

    fn end_primitive(&mut self) -> GlResult {
        if self.begin.is_none() {
            return Err(GlError::InvalidOperation);
        }
        self.run_vertex_batch();
        let Some(b) = self.begin.take() else {
            return Err(GlError::InvalidOperation);
        };
        self.small_primitives = if b.vertices < SCALAR_BELOW {
            self.small_primitives.saturating_add(1)
        } else {
            0
        };
        let Context {
            assembler,
            fb,
            scene,
            quads,
            render_mode,
            restart_due,
            scalar_front_end,
            ..
        } = self;
        if std::mem::take(restart_due) {
            // An empty primitive after held ones: begun here.
            assembler.restart(assembler.mode, b.derived.raster.flat_first);
            scene.stipple_counter = 0;
            render_mode.feedback.line_reset = true;
        }
        let mut t = Targets {
            fb,
            scene,
            batch: quads,
            render: render_mode,
            fill: FillCache::new(!*scalar_front_end),
        };
        assembler.finish(&mut |p| dispatch(&p, &b.derived, &mut t));
        Ok(())
    }

    /// `glVertex`: transforms, lights and assembles a vertex. Outside
    /// `glBegin`/`glEnd` it does nothing (as in Mesa). Inlined into the
    /// entry points: called, it cost a tenth of the vertex's own work.
    #[inline(always)]
    pub fn vertex(&mut self, object: Vec4) {
        self.push_vertex(object, None);
    }

    /// `glVertex`'s fast path: adds the vertex to the batch of the batched
    /// primitive being drawn, unless it would be the batch's 64th (that
    /// vertex, whose batch then runs, and every vertex outside a batched
    /// primitive take [`Self::vertex`], which runs a batch of triangles
    /// left full at 63 first); false when it did nothing. Only stores, no
    /// call: the boundary's fast path ([`crate::ffi::boundary::quick`])
    /// relies on it.
    #[inline(always)]
    pub fn push_vertex_quick(&mut self, object: Vec4) -> bool {
        match self.begin.as_mut() {
            Some(b) if b.batched && !self.vertex_batch.next_is_last() => {
                // Cannot overflow (one per vertex); wrapping, so that no
                // overflow check could panic here. Counted first: the push
                // ends with a call when there are more units.
                b.vertices = b.vertices.wrapping_add(1);
                self.vertex_batch.push_unless_last(object, &self.current)
            }
            _ => false,
        }
    }

    /// The vertex of element `index` of a `glDrawElements` (its attributes
    /// already set): processed once however many primitives share it.
    pub fn element_vertex(&mut self, object: Vec4, index: usize) {
        self.push_vertex(object, Some(index));
    }

    /// Sends every vertex of later primitives through the scalar vertex
    /// path (`false`: batched where the state allows), for the tests that
    /// compare the two.
    pub fn set_scalar_front_end(&mut self, scalar: bool) {
        self.scalar_front_end = scalar;
    }

    /// How many vertices went through the batched path so far.
    pub fn batched_vertices(&self) -> u64 {
        self.batched_vertices
    }

    /// How many triangles were drawn from the batch's columns so far,
    /// their vertices never written out.
    pub fn column_triangles(&self) -> u64 {
        self.column_triangles
    }

    /// How many line primitives were drawn from the batch's columns so
    /// far, their vertices never written out.
    pub fn column_line_primitives(&self) -> u64 {
        self.column_line_primitives
    }

    /// How many line segments were binned for the bands so far.
    pub fn binned_lines(&self) -> u64 {
        self.scene.lines_binned()
    }

    /// Processes a vertex (or takes element `index`'s from the cache) and
    /// assembles it, or adds it to the batch. Inlined, so `glVertex` has no
    /// cache test.
    #[inline(always)]
    fn push_vertex(&mut self, object: Vec4, index: Option<usize>) {
        // A batch of triangles the fast path left full (at 63 vertices) is
        // run before the next vertex is added.
        if self.begin.as_ref().is_some_and(|b| b.batched) && self.vertex_batch.is_full() {
            self.run_vertex_batch();
        }
        let Some(b) = self.begin.as_mut() else {
            return;
        };
        b.vertices += 1;
        if b.batched {
            let batch = &mut self.vertex_batch;
            match index {
                None => batch.push(object, &self.current, None),
                Some(i) => {
                    // An element this batch or an earlier one processed is
                    // taken as it is.
                    if !batch.push_pending_element(i) {
                        let cache = b.elements.get_or_insert_with(ElementCache::new);
                        let entry = &cache.slots[i % ELEMENT_CACHE];
                        if entry.0 == i {
                            batch.push_processed(&entry.1);
                        } else {
                            batch.push(object, &self.current, Some(i));
                        }
                    }
                }
            }
            if batch.is_full() {
                self.run_vertex_batch();
            }
            return;
        }
        match index {
            None => self.vertex_scalar(object),
            Some(_) => self.push_vertex_scalar(object, index),
        }
    }

    /// `glVertex`'s scalar path, out of line: inlined, it made the body
    /// behind the entry point's panic guard too big to be inlined there
    /// (a call, and the vertex stored to the stack and read back).
    #[inline(never)]
    fn vertex_scalar(&mut self, object: Vec4) {
        self.push_vertex_scalar(object, None);
    }

    /// Processes the batched vertices and assembles them, in order.
    fn run_vertex_batch(&mut self) {
        let Context {
            begin,
            assembler,
            vertex_batch,
            state,
            fb,
            scene,
            quads,
            render_mode,
            lit,
            batched_vertices,
            column_triangles,
            column_line_primitives,
            ends,
            restart_due,
            ..
        } = self;
        let Some(b) = begin.as_mut() else {
            return;
        };
        if vertex_batch.is_empty() {
            return;
        }
        let ends = std::mem::take(ends);
        let setup = &b.derived.vertex;
        let products = match setup.lighting {
            Some(_) => lit_products(lit, &b.derived, &state.lighting),
            None => None,
        };
        vertex_batch.process(setup, &state.lighting, products);
        *batched_vertices += vertex_batch.len() as u64;
        let mut t = Targets {
            fb,
            scene,
            batch: quads,
            render: render_mode,
            fill: FillCache::default(),
        };
        let cache = &mut b.elements;
        // Points outside the view volume are clipped away whole: they are
        // only counted (a call-bound program's points cost no vertex
        // writes, no assembly and no clipping).
        let len = vertex_batch.len();
        let outside = match assembler.mode {
            Mode::Points => vertex_batch.points_outside(b.derived.raster.volume.depth_clamp),
            _ => 0,
        };
        if ends == 0 && !*restart_due && outside.count_ones() as usize == len {
            assembler.skip_points(len);
            vertex_batch.finish();
            return;
        }
        let flat_first = b.derived.raster.flat_first;
        // Triangles of `GL_TRIANGLES` that need no clipping go from the
        // batch's columns to the rasterizer's short way when the state
        // allows it (the vertices are then never written out); the others,
        // and the vertices of a triangle the batch splits, are assembled.
        let columns = assembler.mode == Mode::Triangles
            && t.render.mode == RenderMode::Render
            && setup.user_planes.is_empty()
            && t.fill.quick(&b.derived.raster);
        let flat = if flat_first { 0 } else { 2 };
        let raster = &b.derived.raster;
        // Lanes in order and no elements to keep for later batches: runs of
        // column triangles take the loop below, with a test or two a
        // triangle instead of the general loop's dozen.
        let runs = columns && cache.is_none() && vertex_batch.in_lane_order();
        // Line primitives held whole in the batch go from its columns to
        // the rasterizer when no vertex needs clipping (no vertex written,
        // nothing assembled): in this state.
        let line_plot = matches!(assembler.mode, Mode::Lines | Mode::LineStrip | Mode::LineLoop)
            && t.render.mode == RenderMode::Render
            && setup.user_planes.is_empty()
            && cache.is_none()
            && vertex_batch.in_lane_order();
        let line_plot = line_plot.then(|| raster.column_line_state(&t.fill)).flatten();
        // The last vertex was a column triangle's third, within its
        // primitive: the next starts a triangle (the assembler's count is
        // not divided again).
        let mut after_column_triangle = false;
        let mut i = 0;
        while i < len {
            if std::mem::take(restart_due) {
                // The next held primitive begins (as `glBegin` began it).
                assembler.restart(assembler.mode, flat_first);
                t.scene.stipple_counter = 0;
                t.render.feedback.line_reset = true;
            }
            // A line primitive from its first vertex to its end, here.
            if let Some(plot) = line_plot
                && assembler.vertex_count() == 0
                && ends >> i != 0
            {
                let last = i + (ends >> i).trailing_zeros() as usize;
                let (mode, fill) = (assembler.mode, &mut t.fill);
                if raster.column_lines(vertex_batch, setup, (i, last), mode, plot, t.fb, t.scene, fill) {
                    *column_line_primitives += 1;
                    i = last + 1;
                    *restart_due = true;
                    continue;
                }
            }
            if runs && (after_column_triangle || assembler.at_triangle_start()) {
                // Up to a primitive's end, a triangle outside the guard band
                // or one the short way refuses (each left to the loop's
                // general path, as there).
                let corners = |m: usize| vertex_batch.run_corners(setup, i + 3 * m, flat);
                let n = raster.quick_run(vertex_batch.run_triangles(i, ends), corners, t.fb, t.scene, &mut t.fill);
                i += 3 * n;
                if n > 0 {
                    for _ in 0..n {
                        assembler.skip_triangle();
                    }
                    *column_triangles += n as u64;
                    after_column_triangle = true;
                    if ends >> (i - 1) & 1 != 0 {
                        assembler.finish(&mut |p| dispatch(&p, &b.derived, &mut t));
                        *restart_due = true;
                        after_column_triangle = false;
                    }
                    continue;
                }
            }
            // No primitive ends after the triangle's first or second vertex.
            // Lanes in order are read side by side.
            if columns
                && ends >> i & 0b11 == 0
                && (after_column_triangle || assembler.at_triangle_start())
                && let Some(k) = match vertex_batch.unclipped_run(i) {
                    Some(r) => raster
                        .quick_triangle(&vertex_batch.run_corners(setup, r, flat), t.fb, t.scene, &mut t.fill)
                        .then_some([r, r + 1, r + 2]),
                    None => vertex_batch.unclipped_lanes(i).filter(|&k| {
                        raster.quick_triangle(&vertex_batch.corners(setup, k, flat), t.fb, t.scene, &mut t.fill)
                    }),
                }
            {
                if let Some(cache) = cache.as_mut() {
                    // Elements are kept for later batches as the assembler
                    // would have kept them, in order (written straight
                    // into their slots).
                    for (j, &k) in k.iter().enumerate() {
                        if let Some(e) = vertex_batch.lane_element(k) {
                            let slot = &mut cache.slots[e % ELEMENT_CACHE];
                            vertex_batch.write(setup, &state.lighting, products, i + j, &mut slot.1);
                            slot.0 = e;
                        }
                    }
                }
                assembler.skip_triangle();
                *column_triangles += 1;
                i += 3;
                after_column_triangle = true;
                if ends >> (i - 1) & 1 != 0 {
                    assembler.finish(&mut |p| dispatch(&p, &b.derived, &mut t));
                    *restart_due = true;
                    after_column_triangle = false;
                }
                continue;
            }
            after_column_triangle = false;
            if outside >> i & 1 != 0 {
                assembler.skip_points(1);
            } else {
                assembler.push_with(
                    |slot| {
                        if let (Some(e), Some(cache)) = (
                            vertex_batch.write(setup, &state.lighting, products, i, slot),
                            cache.as_mut(),
                        ) {
                            cache.slots[e % ELEMENT_CACHE] = (e, *slot);
                        }
                    },
                    &mut |p| dispatch(&p, &b.derived, &mut t),
                );
            }
            if ends >> i & 1 != 0 {
                assembler.finish(&mut |p| dispatch(&p, &b.derived, &mut t));
                *restart_due = true;
            }
            i += 1;
        }
        vertex_batch.finish();
    }

    /// [`Self::push_vertex`] one vertex at a time.
    #[inline(always)]
    fn push_vertex_scalar(&mut self, object: Vec4, index: Option<usize>) {
        let Context {
            begin,
            assembler,
            current,
            state,
            fb,
            scene,
            quads,
            render_mode,
            lit,
            scalar_front_end,
            ..
        } = self;
        let Some(b) = begin.as_mut() else {
            return;
        };
        let mut cache = index.map(|i| (i, b.elements.get_or_insert_with(ElementCache::new)));
        let setup = &b.derived.vertex;
        let products = match setup.lighting {
            Some(_) => lit_products(lit, &b.derived, &state.lighting),
            None => None,
        };
        let mut t = Targets {
            fb,
            scene,
            batch: quads,
            render: render_mode,
            fill: FillCache::new(!*scalar_front_end),
        };
        assembler.push_with(
            |slot| match &mut cache {
                None => setup.process_into(object, current, &state.lighting, products, slot),
                Some((index, cache)) => {
                    let entry = &mut cache.slots[*index % ELEMENT_CACHE];
                    if entry.0 == *index {
                        *slot = entry.1;
                    } else {
                        setup.process_into(object, current, &state.lighting, products, slot);
                        *entry = (*index, *slot);
                    }
                }
            },
            &mut |p| dispatch(&p, &b.derived, &mut t),
        );
    }

    /// `glColor`: also gives the material properties colour material
    /// tracks this colour (noted, written when the materials are read).
    #[inline(always)]
    pub fn set_color(&mut self, c: Vec4) {
        self.current.color = c;
        self.state.lighting.note_color(c);
    }

    #[inline(always)]
    pub fn set_normal(&mut self, n: Vec3) {
        self.current.normal = n;
    }

    /// `glTexCoord`: unit 0's coordinates.
    #[inline(always)]
    pub fn set_texcoord(&mut self, t: Vec4) {
        self.current.texcoord[0] = t;
    }

    /// `glMultiTexCoord` for unit `unit` (< `MAX_UNITS`).
    pub fn set_unit_texcoord(&mut self, unit: usize, t: Vec4) {
        self.current.texcoord[unit] = t;
    }

    /// `glActiveTexture`: the unit that texture state commands, the
    /// `GL_TEXTURE` matrix mode and their queries act on.
    pub fn set_active_texture(&mut self, unit: usize) {
        if self.state.texture.active_unit != unit {
            // No derived setup depends on which unit is active.
            self.state.texture.active_unit = unit;
            self.state.matrices.texture_unit = unit;
        }
    }

    pub fn set_secondary_color(&mut self, c: Vec4) {
        self.current.secondary_color = c;
    }

    pub fn set_fog_coord(&mut self, f: f32) {
        self.current.fog_coord = f;
    }

    pub fn set_edge_flag(&mut self, flag: bool) {
        self.current.edge_flag = flag;
    }

    /// `glRect`: a polygon in the z = 0 plane, counter-clockwise when
    /// x1 > x2 is false and y1 < y2.
    pub fn rect(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) -> GlResult {
        self.begin(GL_POLYGON)?;
        for (x, y) in [(x1, y1), (x2, y1), (x2, y2), (x1, y2)] {
            self.vertex(Vec4::new(x, y, 0.0, 1.0));
        }
        self.end()
    }

    // ---- buffers ------------------------------------------------------

    /// `glClear`.
    pub fn clear(&mut self, mask: u32) -> GlResult {
        let known = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        check_value(mask & !known == 0)?;
        if self.render_mode.mode != RenderMode::Render {
            // Selection and feedback write no pixels (as in Mesa).
            return Ok(());
        }
        // The held quads are binned first: the clear comes after them.
        self.end_quad_batch();
        let raster = self.derived().raster.clone();
        let rect = raster.buffer_rect;
        let s = &self.state;
        let double = self.fb.config.double_buffered;
        let write = raster.fragment.color_mask;
        let (front, back) = match raster.fragment.targets {
            DrawTargets::None => (false, false),
            DrawTargets::Back if double => (false, true),
            DrawTargets::FrontAndBack if double => (true, true),
            _ => (true, false),
        };
        let color = (mask & GL_COLOR_BUFFER_BIT != 0 && write != 0).then(|| ColorClear {
            value: crate::pipeline::fragment::pack_unit_color(s.color.clear),
            keep: !write,
            front,
            back,
        });
        let depth = (mask & GL_DEPTH_BUFFER_BIT != 0 && self.fb.config.depth && s.depth.write_mask)
            .then(|| (s.depth.clear * f64::from(DEPTH_MAX)).round() as f32);
        let clear = Clear { rect, color, depth };
        // Colour and depth alone, before anything is binned: the bands
        // clear their rows as they shade (stencil and accumulation are
        // cleared here, after the scene is flushed).
        let in_bands = mask & (GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT) == 0;
        if in_bands && self.scene.record_clear(clear, &self.fb) {
            return Ok(());
        }
        self.flush_batch();
        let s = &self.state;
        let fb = &mut self.fb;
        let width = fb.width;
        clear.apply(width, 0, &mut fb.front, &mut fb.back, &mut fb.depth);
        if mask & GL_STENCIL_BUFFER_BIT != 0 && fb.config.stencil {
            // Only the bits of the stencil write mask change.
            let v = s.stencil_clear as u8;
            let keep = !(s.stencil.front().write_mask as u8);
            for y in rect.y0..rect.y1 {
                for p in &mut fb.stencil[y * width + rect.x0..y * width + rect.x1] {
                    *p = (*p & keep) | (v & !keep);
                }
            }
        }
        if mask & GL_ACCUM_BUFFER_BIT != 0 {
            accum::clear(fb, rect, s.accum.clear);
        }
        Ok(())
    }
}

/// Display lists' vertex blocks, fed to the batch.
impl Context {
    /// Feeds `count` vertices to the vertex batch, when the current
    /// primitive's vertices go through it (else does nothing and returns
    /// false): `fill(batch, current, from)` adds the next vertices from
    /// vertex `from` on, as many as the batch has room for, and says how
    /// many; the batch runs each time it is full.
    ///
    /// Points are first offered to `outside(setup, depth_clamp, from)`
    /// while the batch is empty: it says how many of the vertices from
    /// `from` on lie outside the view volume (as the batch would find
    /// them); those are counted and skipped as the batch would skip them,
    /// without being copied into it. Once a point is found inside, the
    /// rest goes to the batch (a visible run pays the test once).
    pub(crate) fn feed_batch(
        &mut self,
        count: usize,
        mut outside: impl FnMut(&crate::pipeline::transform::VertexSetup, bool, usize) -> usize,
        mut fill: impl FnMut(&mut VertexBatch, &CurrentAttribs, usize) -> usize,
    ) -> bool {
        if !self.begin.as_ref().is_some_and(|b| b.batched) {
            return false;
        }
        let mut cull = self.assembler.mode == Mode::Points;
        let mut from = 0;
        while from < count {
            // Nothing held in the batch that must be drawn first, and no
            // primitive to begin: the skipped points are all there is.
            if cull && self.vertex_batch.is_empty() && self.ends == 0 && !self.restart_due {
                let n = match self.begin.as_mut() {
                    Some(b) => {
                        let n = outside(&b.derived.vertex, b.derived.raster.volume.depth_clamp, from);
                        let n = n.min(count - from);
                        b.vertices += n;
                        n
                    }
                    None => 0,
                };
                if n > 0 {
                    self.assembler.skip_points(n);
                    self.batched_vertices += n as u64;
                    from += n;
                    continue;
                }
                cull = false;
            }
            // As in `push_vertex`: a batch the fast path left full.
            if self.vertex_batch.is_full() {
                self.run_vertex_batch();
            }
            let n = fill(&mut self.vertex_batch, &self.current, from);
            if n == 0 {
                break;
            }
            from += n;
            if let Some(b) = self.begin.as_mut() {
                b.vertices += n;
            }
            if self.vertex_batch.is_full() {
                self.run_vertex_batch();
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 64 × 64 context drawing with `threads` threads, window coordinates
    /// as pixels.
    fn context(threads: usize) -> Context {
        let mut ctx = Context::with_options(
            BufferConfig {
                alpha: true,
                depth: true,
                ..BufferConfig::default()
            },
            RenderOptions::default(),
        );
        ctx.resize_drawable(64, 64);
        ctx.set_shading_threads(threads);
        let pixels = crate::gl::matrix::ortho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0).unwrap();
        ctx.matrices_mut(|m| *m.current().top_mut() = pixels);
        ctx
    }

    /// `n` one-pixel-high triangles over row `n % 64`, their colour from
    /// their index: full scenes for any `n` beyond `MAX_TRIANGLES`.
    fn draw(ctx: &mut Context, n: usize) {
        ctx.begin(GL_TRIANGLES).unwrap();
        for i in 0..n {
            let (x, y) = ((i / 64 % 64) as f32, (i % 64) as f32);
            ctx.set_color(Vec4::new((i % 251) as f32 / 255.0, 0.5, 1.0, 1.0));
            for (dx, dy) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                ctx.vertex(Vec4::new(x + dx, y + dy, 0.0, 1.0));
            }
        }
        ctx.end().unwrap();
    }

    #[test]
    fn a_full_scene_is_shaded_beside_the_program_and_reads_wait_for_it() {
        let n = crate::pipeline::raster::scene::MAX_TRIANGLES; // 2 triangles each: 2 scenes
        let mut sync = context(1);
        draw(&mut sync, n);
        assert!(!sync.shading_in_flight(), "one thread never overlaps");
        let expected = sync.framebuffer_mut().front.clone();
        let mut overlapped = context(2);
        draw(&mut overlapped, n);
        assert!(overlapped.shading_in_flight());
        assert_eq!(overlapped.framebuffer().width, 64, "the size is known in flight");
        assert!(
            overlapped.framebuffer().front.is_empty(),
            "the planes are on the worker"
        );
        assert_eq!(overlapped.framebuffer_mut().front, expected);
        assert!(!overlapped.shading_in_flight());
        assert!(expected.iter().all(|&p| p != 0), "every pixel drawn");
    }

    #[test]
    fn full_scenes_grow_to_the_limit_and_start_small_after_a_flush() {
        use crate::pipeline::raster::scene::{FIRST_TRIANGLES, MAX_TRIANGLES};
        // Limits 1, 2, 4, 4... × FIRST_TRIANGLES: three full scenes hold
        // 7 × FIRST_TRIANGLES triangles, and the next one 4 × more.
        assert_eq!(MAX_TRIANGLES, 4 * FIRST_TRIANGLES);
        for threads in [1, 2] {
            let mut ctx = context(threads);
            draw(&mut ctx, 7 * FIRST_TRIANGLES / 2 - 1);
            assert_eq!(ctx.scene.full_batches(), 2, "{threads} threads");
            draw(&mut ctx, 1);
            assert_eq!(ctx.scene.full_batches(), 3, "{threads} threads");
            draw(&mut ctx, 2 * FIRST_TRIANGLES - 1);
            assert_eq!(ctx.scene.full_batches(), 3, "{threads} threads");
            draw(&mut ctx, 1);
            assert_eq!(ctx.scene.full_batches(), 4, "{threads} threads");
            // A flush starts again from the first limit.
            ctx.flush_batch();
            draw(&mut ctx, FIRST_TRIANGLES / 2);
            assert_eq!(ctx.scene.full_batches(), 5, "{threads} threads");
        }
    }

    #[test]
    fn a_context_dropped_in_flight_joins_its_worker() {
        let mut ctx = context(2);
        draw(&mut ctx, crate::pipeline::raster::scene::MAX_TRIANGLES);
        assert!(ctx.shading_in_flight());
        drop(ctx);
    }
}
