//! The accumulation buffer (GL 1.5 §4.2.4): `glClearAccum`'s value, the
//! accumulation part of `glClear`, and `glAccum`'s five operations.
//!
//! Values are stored as signed 16-bit fractions of [`ACCUM_ONE`], as Mesa's
//! `RGBA16_SNORM` accumulation buffer is: converting into the buffer
//! truncates towards zero, as Mesa does. Results outside −1 ..= 1 are
//! undefined by the spec; softgl saturates them (Mesa's integers wrap).
//! Every operation is limited to the scissor box; `GL_RETURN` writes
//! through the colour mask to every draw buffer and skips the other
//! per-fragment operations, as the spec says.

use super::context::Context;
use super::error::{GlError, GlResult};
use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::framebuffer::{ACCUM_ONE, ColorBuffer, Framebuffer};
use crate::pipeline::fragment::{DrawTargets, to_byte};
use crate::pipeline::raster::Rect;

/// `GL_ACCUM_CLEAR_VALUE`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AccumState {
    pub clear: [f32; 4],
}

impl AccumState {
    /// `glClearAccum`: the value is clamped to −1 ..= 1.
    pub fn set_clear(&mut self, c: [f32; 4]) {
        self.clear = c.map(|v| if v.is_nan() { 0.0 } else { v.clamp(-1.0, 1.0) });
    }
}

/// A value in −1 ..= 1 (beyond saturates) as stored.
fn to_accum(v: f32) -> i16 {
    // `as` truncates towards zero and saturates (NaN becomes 0).
    (v * ACCUM_ONE).clamp(-ACCUM_ONE, ACCUM_ONE) as i16
}

fn saturate(v: i32) -> i16 {
    v.clamp(-(ACCUM_ONE as i32), ACCUM_ONE as i32) as i16
}

/// The accumulation part of `glClear`, over `rect` (the scissor box). A
/// context without an accumulation buffer ignores it, as Mesa does.
pub fn clear(fb: &mut Framebuffer, rect: Rect, value: [f32; 4]) {
    if !fb.config.accum {
        return;
    }
    let v = value.map(to_accum);
    let width = fb.width;
    for y in rect.y0..rect.y1 {
        fb.accum[y * width + rect.x0..y * width + rect.x1].fill(v);
    }
}

/// `glAccum`.
pub fn accum(ctx: &mut Context, op: GLenum, value: f32) -> GlResult {
    if !matches!(op, GL_ACCUM | GL_LOAD | GL_RETURN | GL_MULT | GL_ADD) {
        return Err(GlError::InvalidEnum);
    }
    if !ctx.framebuffer().config.accum {
        return Err(GlError::InvalidOperation);
    }
    if ctx.render_mode.mode != super::select::RenderMode::Render {
        // Selection and feedback touch no buffer (as in Mesa).
        return Ok(());
    }
    // Pending quads are drawn first: they come before in command order.
    ctx.flush_batch();
    let derived = ctx.raster_setup();
    let rect = derived.raster.buffer_rect;
    let targets = derived.raster.fragment.targets;
    let color_mask = derived.raster.fragment.color_mask;
    let read = match ctx.state().color.read_buffer {
        GL_BACK | GL_BACK_LEFT => ColorBuffer::Back,
        _ => ColorBuffer::Front,
    };
    let fb = ctx.framebuffer_mut();
    let width = fb.width;
    let rows = rect.y0..rect.y1;
    let span = |y: usize| y * width + rect.x0..y * width + rect.x1;
    match op {
        GL_ACCUM | GL_LOAD => {
            // The colour read, in 0 ..= 1, times `value`, in stored units.
            let scale = value * ACCUM_ONE / 255.0;
            // Distinct fields, so the plane and the colours borrow apart.
            let colors = match read {
                ColorBuffer::Back if fb.config.double_buffered => &fb.back,
                _ => &fb.front,
            };
            for y in rows {
                let (accum, colors) = (&mut fb.accum[span(y)], &colors[span(y)]);
                for (a, &c) in accum.iter_mut().zip(colors) {
                    let bytes = c.to_le_bytes();
                    for k in 0..4 {
                        let add = (f32::from(bytes[k]) * scale) as i32;
                        let base = if op == GL_ACCUM { i32::from(a[k]) } else { 0 };
                        a[k] = saturate(base + add);
                    }
                }
            }
        }
        GL_MULT => {
            for y in rows {
                for a in &mut fb.accum[span(y)] {
                    *a = a.map(|v| saturate((f32::from(v) * value) as i32));
                }
            }
        }
        GL_ADD => {
            let add = i32::from(to_accum(value));
            for y in rows {
                for a in &mut fb.accum[span(y)] {
                    *a = a.map(|v| saturate(i32::from(v) + add));
                }
            }
        }
        _ => {
            // GL_RETURN: value · accumulation, clamped to 0 ..= 1, through
            // the colour mask into each draw buffer.
            let buffers: &[ColorBuffer] = match targets {
                DrawTargets::None => &[],
                DrawTargets::Back if fb.config.double_buffered => &[ColorBuffer::Back],
                DrawTargets::FrontAndBack if fb.config.double_buffered => &[ColorBuffer::Front, ColorBuffer::Back],
                _ => &[ColorBuffer::Front],
            };
            if color_mask == 0 {
                return Ok(());
            }
            let scale = value / ACCUM_ONE * 255.0;
            for &buffer in buffers {
                for y in rows.clone() {
                    let s = span(y);
                    let returned: Vec<u32> = fb.accum[s.clone()]
                        .iter()
                        .map(|a| {
                            let c = a.map(|v| to_byte(f32::from(v) * scale));
                            c[0] | c[1] << 8 | c[2] << 16 | c[3] << 24
                        })
                        .collect();
                    for (p, new) in fb.color_mut(buffer)[s].iter_mut().zip(returned) {
                        *p = (*p & !color_mask) | (new & color_mask);
                    }
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::BufferConfig;

    fn context(accum: bool) -> Context {
        // With destination alpha, so that alpha goes through the buffer too.
        let mut ctx = Context::new(BufferConfig {
            alpha: true,
            accum,
            ..BufferConfig::default()
        });
        ctx.resize_drawable(2, 1);
        ctx
    }

    fn fill(ctx: &mut Context, rgba: [u8; 4]) {
        ctx.framebuffer_mut().front.fill(u32::from_le_bytes(rgba));
    }

    #[test]
    fn no_accumulation_buffer_is_invalid_operation_after_the_enum_check() {
        let mut ctx = context(false);
        assert_eq!(accum(&mut ctx, GL_RETURN, 1.0), Err(GlError::InvalidOperation));
        assert_eq!(accum(&mut ctx, GL_ZERO, 1.0), Err(GlError::InvalidEnum));
        let mut ctx = context(true);
        assert_eq!(accum(&mut ctx, GL_ZERO, 1.0), Err(GlError::InvalidEnum));
    }

    #[test]
    fn load_then_return_gives_the_colour_back() {
        let mut ctx = context(true);
        fill(&mut ctx, [0, 51, 128, 255]);
        accum(&mut ctx, GL_LOAD, 1.0).unwrap();
        fill(&mut ctx, [9, 9, 9, 9]);
        accum(&mut ctx, GL_RETURN, 1.0).unwrap();
        assert_eq!(ctx.framebuffer().front[0].to_le_bytes(), [0, 51, 128, 255]);
    }

    #[test]
    fn accumulate_halves_and_return_clamps_negative_and_large_values() {
        let mut ctx = context(true);
        fill(&mut ctx, [255, 255, 0, 0]);
        accum(&mut ctx, GL_LOAD, 0.5).unwrap();
        accum(&mut ctx, GL_ACCUM, 0.5).unwrap();
        assert_eq!(ctx.framebuffer().accum[0], [32766, 32766, 0, 0]);
        accum(&mut ctx, GL_ADD, -0.25).unwrap();
        accum(&mut ctx, GL_MULT, 2.0).unwrap();
        // 1 − 0.25 doubled saturates at 1; 0 − 0.25 doubled is −0.5.
        assert_eq!(ctx.framebuffer().accum[0], [32767, 32767, -16382, -16382]);
        accum(&mut ctx, GL_RETURN, 1.0).unwrap();
        assert_eq!(ctx.framebuffer().front[0].to_le_bytes(), [255, 255, 0, 0]);
    }

    #[test]
    fn clear_value_is_clamped_and_cleared_within_the_rect() {
        let mut st = AccumState::default();
        st.set_clear([2.0, -3.0, 0.5, f32::NAN]);
        assert_eq!(st.clear, [1.0, -1.0, 0.5, 0.0]);
        let mut ctx = context(true);
        let rect = Rect {
            x0: 1,
            y0: 0,
            x1: 2,
            y1: 1,
        };
        clear(ctx.framebuffer_mut(), rect, st.clear);
        assert_eq!(ctx.framebuffer().accum, vec![[0; 4], [32767, -32767, 16383, 0]]);
    }
}
