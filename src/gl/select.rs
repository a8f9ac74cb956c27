//! The render mode (OpenGL 1.5 §5.2 selection, §5.3 feedback):
//! `glRenderMode`, `glSelectBuffer`, the name stack, `glFeedbackBuffer`
//! and `glPassThrough`.
//!
//! While the mode is not `GL_RENDER`, primitives leave the pipeline after
//! clipping, facing, culling and polygon mode (`pipeline::sink`) and come
//! here instead of the rasterizer: no fragment is produced. Records go into
//! buffers owned by the context, at most the size the program gave, and
//! are copied to the program's memory when `glRenderMode` leaves the mode
//! (the spec leaves the buffer's contents undefined until then), so only
//! the C boundary writes client memory.

use glam::Vec4;

use super::error::{GlError, GlResult};
use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::pipeline::Vertex;
use crate::pipeline::raster::RasterSetup;
use crate::pipeline::sink::{self, Face, Order, Sink, SinkVertex};

/// `GL_MAX_NAME_STACK_DEPTH` (Mesa's).
pub const MAX_NAME_STACK_DEPTH: usize = 64;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum RenderMode {
    #[default]
    Render,
    Select,
    Feedback,
}

impl RenderMode {
    pub fn to_gl(self) -> GLenum {
        match self {
            RenderMode::Render => GL_RENDER,
            RenderMode::Select => GL_SELECT,
            RenderMode::Feedback => GL_FEEDBACK,
        }
    }
}

/// Selection state: the buffer, the name stack and the pending hit.
#[derive(Clone, Debug, Default)]
pub struct Selection {
    /// The program's buffer (an address, only for
    /// `GL_SELECTION_BUFFER_POINTER`) and its size in values.
    pub pointer: usize,
    pub size: usize,
    /// Hit records written so far (at most `size` values are kept).
    pub records: Vec<u32>,
    /// Values written, kept or not: more than `size` is an overflow.
    pub written: usize,
    pub hits: i32,
    pub names: Vec<u32>,
    /// A primitive hit since the last record, and its window z range.
    hit: bool,
    min_z: f32,
    max_z: f32,
}

impl Selection {
    fn write(&mut self, value: u32) {
        if self.written < self.size {
            self.records.push(value);
        }
        self.written += 1;
    }

    /// Notes a hit at window depth `z` (in [0, 1]).
    pub fn hit(&mut self, z: f32) {
        if !self.hit {
            self.hit = true;
            self.min_z = z;
            self.max_z = z;
        } else {
            self.min_z = self.min_z.min(z);
            self.max_z = self.max_z.max(z);
        }
    }

    /// Writes the pending hit record, if there is one: the name count, the
    /// depth range and the names.
    fn flush_hit(&mut self) {
        if !self.hit {
            return;
        }
        self.hit = false;
        let names = std::mem::take(&mut self.names);
        self.write(names.len() as u32);
        self.write(depth_to_u32(self.min_z));
        self.write(depth_to_u32(self.max_z));
        for &n in &names {
            self.write(n);
        }
        self.names = names;
        self.hits += 1;
    }
}

/// A window depth in [0, 1] as a hit record stores it: scaled by 2^32 − 1
/// in single precision as Mesa does (where 2^32 − 1 rounds to 2^32) and
/// truncated, but saturating at the far end, where Mesa's conversion
/// overflows to 0.
pub fn depth_to_u32(z: f32) -> u32 {
    let scaled = u32::MAX as f32 * z.clamp(0.0, 1.0);
    // `as` saturates: exactly 1.0 gives 2^32 − 1.
    scaled as u32
}

/// Which values a feedback vertex carries (Table 5.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FeedbackType {
    pub gl: GLenum,
    pub z: bool,
    pub w: bool,
    pub color: bool,
    pub texture: bool,
}

impl Default for FeedbackType {
    fn default() -> Self {
        FeedbackType::from_gl(GL_2D).expect("GL_2D is a feedback type")
    }
}

impl FeedbackType {
    pub fn from_gl(ty: GLenum) -> Option<FeedbackType> {
        let t = |z, w, color, texture| FeedbackType {
            gl: ty,
            z,
            w,
            color,
            texture,
        };
        Some(match ty {
            GL_2D => t(false, false, false, false),
            GL_3D => t(true, false, false, false),
            GL_3D_COLOR => t(true, false, true, false),
            GL_3D_COLOR_TEXTURE => t(true, false, true, true),
            GL_4D_COLOR_TEXTURE => t(true, true, true, true),
            _ => return None,
        })
    }
}

/// Feedback state: the buffer and what has been written to it.
#[derive(Clone, Debug, Default)]
pub struct Feedback {
    pub pointer: usize,
    pub size: usize,
    pub ty: FeedbackType,
    /// Values written so far (at most `size` are kept).
    pub values: Vec<f32>,
    pub written: usize,
    /// The next line segment restarts the line stipple
    /// (`GL_LINE_RESET_TOKEN`).
    pub line_reset: bool,
}

impl Feedback {
    fn token(&mut self, value: f32) {
        if self.written < self.size {
            self.values.push(value);
        }
        self.written += 1;
    }

    fn vertex(&mut self, v: &SinkVertex) {
        let ty = self.ty;
        self.token(v.window.x);
        self.token(v.window.y);
        if ty.z {
            self.token(v.window.z);
        }
        if ty.w {
            self.token(v.window.w);
        }
        if ty.color {
            for c in v.color.to_array() {
                self.token(c);
            }
        }
        if ty.texture {
            for t in v.texcoord.to_array() {
                self.token(t);
            }
        }
    }
}

/// The render mode and the selection and feedback state.
#[derive(Clone, Debug, Default)]
pub struct RenderModeState {
    pub mode: RenderMode,
    pub select: Selection,
    pub feedback: Feedback,
}

/// What `glRenderMode` hands the C boundary to copy into the program's
/// buffer when a mode ends.
pub enum Finished {
    None,
    Select { pointer: usize, records: Vec<u32> },
    Feedback { pointer: usize, values: Vec<f32> },
}

impl RenderModeState {
    /// `glRenderMode`: ends the current mode (its result: hits, values, or
    /// -1 on overflow) and enters `mode`. Entering a mode whose buffer was
    /// never given is `GL_INVALID_OPERATION`, but the mode is entered and
    /// the ended mode's result returned all the same (as in Mesa).
    pub fn set_mode(&mut self, mode: GLenum) -> GlResult<(i32, Finished, Option<GlError>)> {
        let new = match mode {
            GL_RENDER => RenderMode::Render,
            GL_SELECT => RenderMode::Select,
            GL_FEEDBACK => RenderMode::Feedback,
            _ => return Err(GlError::InvalidEnum),
        };
        let (result, finished) = match self.mode {
            RenderMode::Render => (0, Finished::None),
            RenderMode::Select => {
                let s = &mut self.select;
                s.flush_hit();
                let result = if s.written > s.size { -1 } else { s.hits };
                let records = std::mem::take(&mut s.records);
                s.written = 0;
                s.hits = 0;
                s.names.clear();
                let pointer = s.pointer;
                (result, Finished::Select { pointer, records })
            }
            RenderMode::Feedback => {
                let f = &mut self.feedback;
                let result = if f.written > f.size { -1 } else { f.written as i32 };
                let values = std::mem::take(&mut f.values);
                f.written = 0;
                let pointer = f.pointer;
                (result, Finished::Feedback { pointer, values })
            }
        };
        let missing = match new {
            RenderMode::Select => self.select.size == 0,
            RenderMode::Feedback => self.feedback.size == 0,
            RenderMode::Render => false,
        };
        self.mode = new;
        Ok((result, finished, missing.then_some(GlError::InvalidOperation)))
    }

    /// `glSelectBuffer`.
    pub fn select_buffer(&mut self, size: i32, pointer: usize) -> GlResult {
        if size < 0 {
            return Err(GlError::InvalidValue);
        }
        if self.mode == RenderMode::Select {
            return Err(GlError::InvalidOperation);
        }
        let s = &mut self.select;
        s.pointer = pointer;
        s.size = size as usize;
        s.records.clear();
        s.written = 0;
        s.hits = 0;
        Ok(())
    }

    /// `glFeedbackBuffer`.
    pub fn feedback_buffer(&mut self, size: i32, ty: GLenum, pointer: usize) -> GlResult {
        if self.mode == RenderMode::Feedback {
            return Err(GlError::InvalidOperation);
        }
        if size < 0 {
            return Err(GlError::InvalidValue);
        }
        if pointer == 0 && size > 0 {
            self.feedback.size = 0;
            return Err(GlError::InvalidValue);
        }
        let ty = FeedbackType::from_gl(ty).ok_or(GlError::InvalidEnum)?;
        let f = &mut self.feedback;
        f.pointer = pointer;
        f.size = size as usize;
        f.ty = ty;
        f.values.clear();
        f.written = 0;
        Ok(())
    }

    fn selecting(&mut self) -> Option<&mut Selection> {
        (self.mode == RenderMode::Select).then_some(&mut self.select)
    }

    /// `glInitNames`; the name commands do nothing outside selection.
    pub fn init_names(&mut self) {
        if let Some(s) = self.selecting() {
            s.flush_hit();
            s.names.clear();
        }
    }

    /// `glLoadName`.
    pub fn load_name(&mut self, name: u32) -> GlResult {
        let Some(s) = self.selecting() else { return Ok(()) };
        if s.names.is_empty() {
            return Err(GlError::InvalidOperation);
        }
        s.flush_hit();
        if let Some(top) = s.names.last_mut() {
            *top = name;
        }
        Ok(())
    }

    /// `glPushName`.
    pub fn push_name(&mut self, name: u32) -> GlResult {
        let Some(s) = self.selecting() else { return Ok(()) };
        s.flush_hit();
        if s.names.len() >= MAX_NAME_STACK_DEPTH {
            return Err(GlError::StackOverflow);
        }
        s.names.push(name);
        Ok(())
    }

    /// `glPopName`.
    pub fn pop_name(&mut self) -> GlResult {
        let Some(s) = self.selecting() else { return Ok(()) };
        s.flush_hit();
        s.names.pop().map(|_| ()).ok_or(GlError::StackUnderflow)
    }

    /// `glPassThrough`: a token in the feedback buffer.
    pub fn pass_through(&mut self, token: f32) {
        if self.mode == RenderMode::Feedback {
            self.feedback.token(GL_PASS_THROUGH_TOKEN as f32);
            self.feedback.token(token);
        }
    }

    /// A pixel rectangle or bitmap at the raster position in window
    /// coordinates `window` (z in [0, 1], w the clip w) while not rendering:
    /// the feedback token `token` (`GL_BITMAP_TOKEN`, `GL_DRAW_PIXEL_TOKEN`,
    /// `GL_COPY_PIXEL_TOKEN`) with the raster position's colour and texture
    /// coordinates, or a selection hit at its depth.
    pub fn raster_rectangle(&mut self, token: GLenum, window: Vec4, color: Vec4, texcoord: Vec4) {
        match self.mode {
            RenderMode::Render => {}
            RenderMode::Select => self.select.hit(window.z),
            RenderMode::Feedback => {
                self.feedback.token(token as f32);
                self.feedback.vertex(&SinkVertex {
                    window,
                    color,
                    texcoord,
                });
            }
        }
    }
}

/// For `glBitmap`, `glDrawPixels` and `glCopyPixels` while selecting or in
/// feedback: records a hit at the raster position, or the feedback token
/// `token` (`GL_BITMAP_TOKEN`, `GL_DRAW_PIXEL_TOKEN`, `GL_COPY_PIXEL_TOKEN`)
/// with the raster position, colour and texture coordinates, when the
/// raster position is valid. Returns whether the command is done with —
/// true unless the mode is `GL_RENDER` — so that the caller draws nothing.
pub fn raster_rectangle_outside_render(ctx: &mut super::Context, token: GLenum) -> bool {
    if ctx.render_mode.mode == RenderMode::Render {
        return false;
    }
    let r = ctx.raster;
    if r.valid {
        ctx.render_mode
            .raster_rectangle(token, r.window, r.color, r.texcoord[0]);
    }
    true
}

impl RenderModeState {
    fn point_of(&mut self, v: &SinkVertex) {
        match self.mode {
            RenderMode::Render => {}
            RenderMode::Select => self.select.hit(v.window.z),
            RenderMode::Feedback => {
                self.feedback.token(GL_POINT_TOKEN as f32);
                self.feedback.vertex(v);
            }
        }
    }

    fn line_of(&mut self, a: &SinkVertex, b: &SinkVertex, reset: bool) {
        match self.mode {
            RenderMode::Render => {}
            RenderMode::Select => {
                self.select.hit(a.window.z);
                self.select.hit(b.window.z);
            }
            RenderMode::Feedback => {
                let token = if reset { GL_LINE_RESET_TOKEN } else { GL_LINE_TOKEN };
                self.feedback.token(token as f32);
                self.feedback.vertex(a);
                self.feedback.vertex(b);
            }
        }
    }

    fn triangle_of(&mut self, v: [&SinkVertex; 3]) {
        match self.mode {
            RenderMode::Render => {}
            RenderMode::Select => {
                for p in v {
                    self.select.hit(p.window.z);
                }
            }
            RenderMode::Feedback => {
                self.feedback.token(GL_POLYGON_TOKEN as f32);
                self.feedback.token(3.0);
                for p in v {
                    self.feedback.vertex(p);
                }
            }
        }
    }
}

/// Selection and feedback as the sinks of clipped primitives, in the order
/// Mesa's feedback reports them.
impl Sink for RenderModeState {
    type Win<'v> = SinkVertex;
    const ORDER: Order = Order::Draw;

    fn window(&self, setup: &RasterSetup, v: &Vertex) -> SinkVertex {
        SinkVertex {
            window: sink::window(setup, v.clip),
            color: v.color[0].clamp(Vec4::ZERO, Vec4::ONE),
            // Feedback reports unit 0's coordinates.
            texcoord: v.texcoord.units[0],
        }
    }

    fn xy(w: &SinkVertex) -> (f32, f32) {
        (w.window.x, w.window.y)
    }

    fn shade(&self, w: &mut SinkVertex, v: &Vertex, face: Face<'_>) {
        w.color = face.flat.unwrap_or(v).color[face.side].clamp(Vec4::ZERO, Vec4::ONE);
    }

    fn restart_stipple(&mut self) {
        self.feedback.line_reset = true;
    }

    fn point(&mut self, _setup: &RasterSetup, w: &SinkVertex, _v: &Vertex, _outline: Option<Face<'_>>) {
        self.point_of(w);
    }

    fn line(&mut self, _setup: &RasterSetup, a: &SinkVertex, b: &SinkVertex, _face: Face<'_>, _outline: bool) {
        let reset = std::mem::take(&mut self.feedback.line_reset);
        self.line_of(a, b, reset);
    }

    fn fill(&mut self, _setup: &RasterSetup, win: &[SinkVertex], _face: Face<'_>, clipped: bool) {
        for [i, j, k] in sink::draw_order_fan(win.len(), clipped) {
            self.triangle_of([&win[i], &win[j], &win[k]]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::BufferConfig;
    use crate::gl::Context;
    use crate::pipeline::options::RenderOptions;

    fn context() -> Context {
        let mut ctx = Context::with_options(BufferConfig::default(), RenderOptions::default());
        ctx.resize_drawable(16, 16);
        ctx
    }

    /// Feeds back a triangle (identity matrices, a 16 × 16 viewport) whose
    /// first vertex has its edge flag off.
    fn feedback_of_flagged_triangle(ctx: &mut Context, mode: GLenum) -> Vec<f32> {
        ctx.state_mut().polygon.mode = [mode; 2];
        ctx.render_mode.feedback_buffer(64, GL_2D, 1).unwrap();
        ctx.render_mode.set_mode(GL_FEEDBACK).unwrap();
        ctx.begin(GL_TRIANGLES).unwrap();
        for (i, (x, y)) in [(-0.5, -0.5), (0.5, -0.5), (0.0, 0.5)].into_iter().enumerate() {
            ctx.set_edge_flag(i != 0);
            ctx.vertex(Vec4::new(x, y, 0.0, 1.0));
        }
        ctx.end().unwrap();
        let (n, finished, _) = ctx.render_mode.set_mode(GL_RENDER).unwrap();
        let Finished::Feedback { values, .. } = finished else {
            panic!("not feedback")
        };
        assert_eq!(n as usize, values.len());
        values
    }

    #[test]
    fn edge_flags_leave_out_edges_and_points_in_feedback() {
        // (Mesa 22.3 feeds back nothing for such a triangle, so this is
        // checked here rather than against Mesa.)
        let mut ctx = context();
        let (line, reset) = (GL_LINE_TOKEN as f32, GL_LINE_RESET_TOKEN as f32);
        assert_eq!(
            feedback_of_flagged_triangle(&mut ctx, GL_LINE),
            vec![reset, 8.0, 12.0, 4.0, 4.0, line, 12.0, 4.0, 8.0, 12.0]
        );
        let point = GL_POINT_TOKEN as f32;
        assert_eq!(
            feedback_of_flagged_triangle(&mut ctx, GL_POINT),
            vec![point, 12.0, 4.0, point, 8.0, 12.0]
        );
    }

    #[test]
    fn selection_draws_nothing() {
        let mut ctx = context();
        ctx.render_mode.select_buffer(16, 1).unwrap();
        ctx.render_mode.set_mode(GL_SELECT).unwrap();
        ctx.render_mode.push_name(5).unwrap();
        ctx.state_mut().color.clear = Vec4::ONE;
        ctx.clear(GL_COLOR_BUFFER_BIT).unwrap();
        ctx.rect(-1.0, -1.0, 1.0, 1.0).unwrap();
        ctx.flush_batch();
        assert!(ctx.framebuffer().front.iter().all(|&p| p == ctx.framebuffer().front[0]));
        assert_ne!(ctx.framebuffer().front[0] & 0x00ff_ffff, 0x00ff_ffff);
        let (hits, finished, _) = ctx.render_mode.set_mode(GL_RENDER).unwrap();
        let Finished::Select { records, .. } = finished else {
            panic!("not selection")
        };
        assert_eq!(hits, 1);
        assert_eq!(records, vec![1, 2_147_483_648, 2_147_483_648, 5]);
    }

    #[test]
    fn hit_depths_scale_as_mesa_and_saturate_at_the_far_end() {
        assert_eq!(depth_to_u32(0.0), 0);
        assert_eq!(depth_to_u32(0.5), 2_147_483_648);
        // 0.35 * 2^32 in single precision.
        assert_eq!(depth_to_u32(0.35), 1_503_238_528);
        assert_eq!(depth_to_u32(1.0), u32::MAX);
    }

    #[test]
    fn overflow_returns_minus_one_and_keeps_what_fits() {
        let mut r = RenderModeState::default();
        r.select_buffer(4, 1).unwrap();
        r.set_mode(GL_SELECT).unwrap();
        r.push_name(7).unwrap();
        r.select.hit(0.5);
        r.push_name(8).unwrap(); // writes 1, z, z: fits
        r.select.hit(0.25);
        let (hits, finished, err) = r.set_mode(GL_RENDER).unwrap();
        assert_eq!((hits, err), (-1, None));
        let Finished::Select { records, .. } = finished else {
            panic!()
        };
        assert_eq!(records, vec![1, 2_147_483_648, 2_147_483_648, 7]);
    }
}
