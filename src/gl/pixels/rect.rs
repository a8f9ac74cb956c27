//! `glDrawPixels` (OpenGL 1.5 §3.6.4), `glCopyPixels` (§4.3.3),
//! `glPixelZoom`, `glPixelTransfer` and `glPixelMap` (§3.6.3, §3.6.5).
//!
//! Both draw at the current raster position (nothing while it is
//! invalid): the image is unpacked ([`super::unpack`]) or read from the
//! framebuffer, goes through pixel transfer ([`super::transfer`]) and
//! becomes fragments ([`crate::pipeline::pixel_rect`]).

use std::sync::Arc;

use super::client::ClientImage;
use super::format::{GL_DEPTH_STENCIL, Kind};
use super::transfer::{self, TransferOps};
use super::{Rows, inside, read_row};
use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::framebuffer::{ColorBuffer, DEPTH_MAX, Framebuffer};
use crate::gl::context::Context;
use crate::gl::error::{GlError, GlResult, check_value};
use crate::gl::select::raster_rectangle_outside_render;
use crate::pipeline::fragment::pack_unit_color;
use crate::pipeline::pixel_rect::{self, Coverage, Fragment, Placement};

/// The colour buffer `glReadPixels` and `glCopyPixels` read.
pub fn read_buffer(ctx: &Context) -> ColorBuffer {
    match ctx.state().color.read_buffer {
        GL_BACK | GL_BACK_LEFT => ColorBuffer::Back,
        _ => ColorBuffer::Front,
    }
}

/// The pixel-transfer operations of the current state.
pub fn transfer_ops(ctx: &Context) -> TransferOps {
    let s = ctx.state();
    TransferOps {
        mode: s.pixel_mode,
        maps: Arc::clone(&s.pixel_maps),
    }
}

/// Depth and stencil images need those buffers (`GL_INVALID_OPERATION`).
fn check_buffers(fb: &Framebuffer, kind: Kind) -> GlResult {
    match kind {
        Kind::Depth if !fb.config.depth => Err(GlError::InvalidOperation),
        Kind::Stencil if !fb.config.stencil => Err(GlError::InvalidOperation),
        Kind::DepthStencil if !(fb.config.depth && fb.config.stencil) => Err(GlError::InvalidOperation),
        _ => Ok(()),
    }
}

/// `glPixelZoom`.
pub fn pixel_zoom(ctx: &mut Context, x: f32, y: f32) {
    if ctx.state().pixel_mode.zoom != [x, y] {
        ctx.state_mut().pixel_mode.zoom = [x, y];
    }
}

/// `glPixelTransfer{if}`.
pub fn pixel_transfer(ctx: &mut Context, pname: GLenum, value: f32) -> GlResult {
    let mut mode = ctx.state().pixel_mode;
    transfer::set_transfer(&mut mode, pname, value)?;
    if mode != ctx.state().pixel_mode {
        ctx.state_mut().pixel_mode = mode;
    }
    Ok(())
}

/// `glPixelMap{fv,uiv,usv}`, the values already as floats.
pub fn pixel_map(ctx: &mut Context, map: GLenum, values: &[f32]) -> GlResult {
    transfer::set_map(&mut ctx.state_mut().pixel_maps, map, values)
}

/// What the fragments of an image take from the raster position.
fn fragment(ctx: &Context) -> Fragment {
    let r = &ctx.raster;
    Fragment {
        depth: r.window.z * DEPTH_MAX as f32,
        color: pack_unit_color(r.color),
        fog: r.distance,
        tex: r.texcoord,
    }
}

/// The placement of a `width × height` image whose lower left corner is
/// `offset` groups from the raster position, which Mesa rounds to the
/// nearest pixel corner (ties to even) first.
fn placement(ctx: &Context, width: usize, height: usize, offset: (usize, usize)) -> Placement {
    let zoom = ctx.state().pixel_mode.zoom;
    let w = ctx.raster.window;
    Placement {
        x: w.x.round_ties_even() + offset.0 as f32 * zoom[0],
        y: w.y.round_ties_even() + offset.1 as f32 * zoom[1],
        zoom,
        width,
        height,
    }
}

/// A `glDrawPixels` image as read from client memory at call time.
#[derive(Clone, Debug)]
pub struct DrawImage {
    pub image: ClientImage,
    /// `None` for a null pointer or an empty image: nothing is drawn.
    pub data: Option<Vec<u8>>,
}

/// `glDrawPixels`; `image` is the call's client image or the error its
/// arguments raise.
pub fn draw_pixels(ctx: &mut Context, image: &GlResult<DrawImage>) -> GlResult {
    let DrawImage { image, data } = image.as_ref().map_err(|e| *e)?;
    let kind = image.format.kind;
    check_buffers(ctx.framebuffer(), kind)?;
    // Selection and feedback take the command instead of the framebuffer.
    if raster_rectangle_outside_render(ctx, GL_DRAW_PIXEL_TOKEN) {
        return Ok(());
    }
    let Some(data) = data.as_deref().filter(|d| d.len() >= image.total) else {
        return Ok(());
    };
    if !ctx.raster.valid || image.width == 0 || image.height == 0 {
        return Ok(());
    }
    ctx.flush_batch();
    let ops = transfer_ops(ctx);
    let frag = fragment(ctx);
    let place = placement(ctx, image.width, image.height, (0, 0));
    let derived = ctx.raster_setup();
    let setup = &derived.raster;
    let cover = pixel_rect::coverage(setup, &place);
    let stencil_mask = ctx.state().stencil.front().write_mask as u8;
    let depth_write = ctx.state().depth.write_mask;
    let fb = ctx.framebuffer_mut();
    let mut colors = Vec::new();
    let mut depths = Vec::new();
    let mut indices = Vec::new();
    match kind {
        Kind::DepthStencil => {
            let write = Writes {
                depth: depth_write,
                stencil_mask,
            };
            draw_depth_stencil(fb, &cover, image, data, &ops, write);
        }
        Kind::Color | Kind::Index => pixel_rect::draw(setup, fb, &cover, frag, false, |j, out| {
            if kind == Kind::Index {
                image.unpack_indices(data, j, &mut indices);
                ops.index_colors(&indices, &mut colors);
            } else {
                image.unpack_colors(data, j, &mut colors);
                ops.colors(&mut colors);
            }
            out.colors.clear();
            out.colors
                .extend(colors.iter().map(|c| pack_unit_color(glam::Vec4::from_array(*c))));
        }),
        Kind::Depth => pixel_rect::draw(setup, fb, &cover, frag, true, |j, out| {
            image.unpack_depths(data, j, &mut depths);
            ops.depths(&mut depths);
            out.depths.clear();
            out.depths.extend(depths.iter().map(|d| d * DEPTH_MAX as f32));
        }),
        Kind::Stencil => pixel_rect::draw_stencil(fb, &cover, stencil_mask, |j, out| {
            image.unpack_indices(data, j, &mut indices);
            ops.stencil(&mut indices);
            out.clear();
            out.extend(indices.iter().map(|&s| s as u8));
        }),
    }
    Ok(())
}

/// What a `GL_DEPTH_STENCIL` image may change: depth (`glDepthMask`) and
/// the stencil bits of the front write mask.
#[derive(Clone, Copy)]
struct Writes {
    depth: bool,
    stencil_mask: u8,
}

/// `glDrawPixels` of `GL_DEPTH_STENCIL` (EXT_packed_depth_stencil): each
/// group's depth (through depth scale and bias) and stencil index (through
/// shift, offset and `GL_MAP_STENCIL`) go straight into the depth and
/// stencil buffers at the pixels the image covers (scissored, zoomed), as
/// both Mesa drivers write them: no depth or stencil test and no colour;
/// the depth mask and the stencil write mask apply.
fn draw_depth_stencil(
    fb: &mut Framebuffer,
    cover: &Coverage,
    image: &ClientImage,
    data: &[u8],
    ops: &TransferOps,
    write: Writes,
) {
    write_depth_stencil(fb, cover, write, |j, units, stencil| {
        image.unpack_depth_stencil(data, j, units, stencil);
        if !ops.depth_unchanged() {
            for d in units.iter_mut() {
                *d = super::scaled_depth_units(*d as f32 / DEPTH_MAX as f32, ops);
            }
        }
        ops.stencil(stencil);
    });
}

/// Writes depths (depth-buffer units) and stencil indices straight into
/// the pixels `cover` says, as [`draw_depth_stencil`] describes;
/// `row(j, depths, stencil)` fills image row `j`.
fn write_depth_stencil(
    fb: &mut Framebuffer,
    cover: &Coverage,
    write: Writes,
    mut row: impl FnMut(usize, &mut Vec<u32>, &mut Vec<i64>),
) {
    let width = fb.width;
    let (mut units, mut stencil) = (Vec::new(), Vec::new());
    let mut current = None;
    for &(y, j) in &cover.rows {
        if current != Some(j) {
            row(j, &mut units, &mut stencil);
            current = Some(j);
        }
        for &(x, i) in &cover.columns {
            let at = y * width + x;
            if write.depth
                && let (Some(dst), Some(&d)) = (fb.depth.get_mut(at), units.get(i))
            {
                *dst = d as f32;
            }
            if let (Some(dst), Some(&s)) = (fb.stencil.get_mut(at), stencil.get(i)) {
                *dst = (*dst & !write.stencil_mask) | (s as u8 & write.stencil_mask);
            }
        }
    }
}

/// `glCopyPixels`: the framebuffer's `width × height` rectangle at
/// (`x`, `y`) drawn at the raster position. The source is read whole
/// before anything is drawn, so overlapping rectangles copy correctly;
/// source pixels outside the framebuffer are not drawn. `GL_DEPTH_STENCIL`
/// (EXT_packed_depth_stencil) copies both, written as glDrawPixels writes
/// such an image.
pub fn copy_pixels(ctx: &mut Context, x: i32, y: i32, width: i32, height: i32, ty: GLenum) -> GlResult {
    check_value(width >= 0 && height >= 0)?;
    let kind = match ty {
        GL_COLOR => Kind::Color,
        GL_DEPTH => Kind::Depth,
        GL_STENCIL => Kind::Stencil,
        GL_DEPTH_STENCIL => Kind::DepthStencil,
        _ => return Err(GlError::InvalidEnum),
    };
    check_buffers(ctx.framebuffer(), kind)?;
    if raster_rectangle_outside_render(ctx, GL_COPY_PIXEL_TOKEN) {
        return Ok(());
    }
    if !ctx.raster.valid {
        return Ok(());
    }
    ctx.flush_batch();
    let fb = ctx.framebuffer();
    let cols = inside(x, width as usize, fb.width);
    let rows = inside(y, height as usize, fb.height);
    if cols.is_empty() || rows.is_empty() {
        return Ok(());
    }
    let ops = transfer_ops(ctx);
    let buffer = read_buffer(ctx);
    let (w, h) = (cols.len(), rows.len());
    let x0 = x + cols.start as i32;
    // The source, read whole: colours packed, depths in buffer units,
    // stencil values.
    let mut source = Rows::default();
    let mut colors = Vec::new();
    let mut depths = Vec::new();
    let mut stencil = Vec::new();
    // GL_DEPTH_STENCIL: depths in depth-buffer units, stencil indices.
    let (mut units, mut ds_depths, mut ds_stencil) = (Vec::new(), Vec::new(), Vec::new());
    let color_ops = (!ops.colors_unchanged()).then_some(&ops);
    let depth_ops = (ops.mode.depth_scale != 1.0 || ops.mode.depth_bias != 0.0).then_some(&ops);
    for r in rows.clone() {
        let fy = (i64::from(y) + r as i64) as usize;
        match kind {
            Kind::Color | Kind::Index => {
                let start = fy * fb.width + x0 as usize;
                match color_ops {
                    None => colors.extend_from_slice(&fb.color(buffer)[start..start + w]),
                    Some(ops) => {
                        read_row(fb, buffer, kind, x0, fy, 0..w, Some(ops), &mut source);
                        colors.extend(
                            source
                                .colors
                                .iter()
                                .map(|c| pack_unit_color(glam::Vec4::from_array(*c))),
                        );
                    }
                }
            }
            Kind::Depth => {
                let start = fy * fb.width + x0 as usize;
                match depth_ops {
                    None => depths.extend_from_slice(&fb.depth[start..start + w]),
                    Some(ops) => {
                        read_row(fb, buffer, kind, x0, fy, 0..w, Some(ops), &mut source);
                        depths.extend(source.depths.iter().map(|d| d * DEPTH_MAX as f32));
                    }
                }
            }
            Kind::DepthStencil => {
                // Depth as a depth read, stencil as a stencil read.
                super::depth_units(fb, x0, fy, 0..w, &ops, &mut units);
                ds_depths.extend_from_slice(&units);
                read_row(fb, buffer, Kind::Stencil, x0, fy, 0..w, Some(&ops), &mut source);
                ds_stencil.extend_from_slice(&source.indices);
            }
            Kind::Stencil => {
                read_row(fb, buffer, kind, x0, fy, 0..w, Some(&ops), &mut source);
                stencil.extend(source.indices.iter().map(|&s| s as u8));
            }
        }
    }
    let frag = fragment(ctx);
    let place = placement(ctx, w, h, (cols.start, rows.start));
    let derived = ctx.raster_setup();
    let setup = &derived.raster;
    let cover: Coverage = pixel_rect::coverage(setup, &place);
    let stencil_mask = ctx.state().stencil.front().write_mask as u8;
    let depth_write = ctx.state().depth.write_mask;
    let fb = ctx.framebuffer_mut();
    let row_of = |v: &[u32], j: usize| v[j * w..(j + 1) * w].to_vec();
    match kind {
        Kind::Color | Kind::Index => pixel_rect::draw(setup, fb, &cover, frag, false, |j, out| {
            out.colors = row_of(&colors, j);
        }),
        Kind::Depth => pixel_rect::draw(setup, fb, &cover, frag, true, |j, out| {
            out.depths.clear();
            out.depths.extend_from_slice(&depths[j * w..(j + 1) * w]);
        }),
        Kind::Stencil => pixel_rect::draw_stencil(fb, &cover, stencil_mask, |j, out| {
            out.clear();
            out.extend_from_slice(&stencil[j * w..(j + 1) * w]);
        }),
        // Written as glDrawPixels writes a GL_DEPTH_STENCIL image.
        Kind::DepthStencil => {
            let write = Writes {
                depth: depth_write,
                stencil_mask,
            };
            write_depth_stencil(fb, &cover, write, |j, d, s| {
                d.clear();
                d.extend_from_slice(&ds_depths[j * w..(j + 1) * w]);
                s.clear();
                s.extend_from_slice(&ds_stencil[j * w..(j + 1) * w]);
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::BufferConfig;
    use crate::gl::pixels::PixelLayout;

    fn context(w: usize, h: usize) -> Context {
        let mut ctx = Context::new(BufferConfig {
            alpha: true,
            stencil: true,
            ..BufferConfig::default()
        });
        ctx.resize_drawable(w, h);
        ctx
    }

    fn image(w: i32, h: i32, format: GLenum, ty: GLenum, data: &[u8], modes: PixelLayout) -> GlResult<DrawImage> {
        Ok(DrawImage {
            image: ClientImage::new(w, h, format, ty, &modes)?,
            data: Some(data.to_vec()),
        })
    }

    fn reds(ctx: &Context) -> Vec<u8> {
        ctx.framebuffer().front.iter().map(|c| c.to_le_bytes()[0]).collect()
    }

    #[test]
    fn stencil_images_take_shift_offset_and_zoom() {
        let mut ctx = context(4, 1);
        pixel_transfer(&mut ctx, GL_INDEX_OFFSET, 1.0).unwrap();
        pixel_zoom(&mut ctx, 2.0, 1.0);
        let img = image(
            2,
            1,
            GL_STENCIL_INDEX,
            GL_UNSIGNED_BYTE,
            &[3, 7],
            PixelLayout::default(),
        );
        draw_pixels(&mut ctx, &img).unwrap();
        assert_eq!(ctx.framebuffer().stencil, vec![4, 4, 8, 8]);
    }

    #[test]
    fn depth_stencil_copies_copy_both() {
        let mut ctx = Context::new(BufferConfig {
            depth: true,
            stencil: true,
            ..BufferConfig::default()
        });
        ctx.resize_drawable(2, 2);
        ctx.framebuffer_mut().stencil.copy_from_slice(&[1, 2, 3, 4]);
        let d = [10.0, 20.0, 30.0, 40.0];
        ctx.framebuffer_mut().depth.copy_from_slice(&d);
        ctx.state_mut().depth.test = true;
        ctx.state_mut().depth.func = GL_ALWAYS;
        crate::gl::raster_pos::window_pos(&mut ctx, 1.0, 0.0, 0.0);
        copy_pixels(&mut ctx, 0, 0, 1, 2, GL_DEPTH_STENCIL).unwrap();
        assert_eq!(ctx.framebuffer().stencil, vec![1, 1, 3, 3]);
        assert_eq!(ctx.framebuffer().depth, vec![10.0, 10.0, 30.0, 30.0]);
    }

    #[test]
    fn overlapping_stencil_copies_read_the_source_first() {
        let mut ctx = context(4, 1);
        ctx.framebuffer_mut().stencil.copy_from_slice(&[1, 2, 3, 4]);
        ctx.raster.window.x = 1.0;
        copy_pixels(&mut ctx, 0, 0, 3, 1, GL_STENCIL).unwrap();
        assert_eq!(ctx.framebuffer().stencil, vec![1, 1, 2, 3]);
        // Without a stencil buffer the copy is an error.
        let mut plain = Context::new(BufferConfig::default());
        plain.resize_drawable(1, 1);
        assert_eq!(
            copy_pixels(&mut plain, 0, 0, 1, 1, GL_STENCIL),
            Err(GlError::InvalidOperation)
        );
    }

    #[test]
    fn colour_indices_shift_and_offset_and_bitmaps_read_lsb_first() {
        let mut ctx = context(4, 1);
        pixel_map(&mut ctx, GL_PIXEL_MAP_I_TO_R, &[0.0, 1.0]).unwrap();
        let lsb = PixelLayout {
            lsb_first: true,
            ..PixelLayout::default()
        };
        // Bits 0 and 2 set: indices 1, 0, 1, 0 from the least significant.
        let img = image(4, 1, GL_COLOR_INDEX, GL_BITMAP, &[0b0000_0101], lsb);
        draw_pixels(&mut ctx, &img).unwrap();
        assert_eq!(reds(&ctx), vec![255, 0, 255, 0]);
        // (0 << 1) + 1 = 1 and (1 << 1) + 1 = 3, masked to the map's size: 1.
        pixel_transfer(&mut ctx, GL_INDEX_SHIFT, 1.0).unwrap();
        pixel_transfer(&mut ctx, GL_INDEX_OFFSET, 1.0).unwrap();
        let img = image(2, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, &[0, 1], PixelLayout::default());
        draw_pixels(&mut ctx, &img).unwrap();
        assert_eq!(reds(&ctx), vec![255, 255, 255, 0]);
    }

    #[test]
    fn map_color_looks_every_component_up() {
        let mut ctx = context(1, 1);
        pixel_map(&mut ctx, GL_PIXEL_MAP_R_TO_R, &[0.0, 0.2]).unwrap();
        pixel_map(&mut ctx, GL_PIXEL_MAP_G_TO_G, &[0.0, 0.4]).unwrap();
        pixel_map(&mut ctx, GL_PIXEL_MAP_B_TO_B, &[1.0, 0.6]).unwrap();
        pixel_map(&mut ctx, GL_PIXEL_MAP_A_TO_A, &[0.8, 0.0]).unwrap();
        pixel_transfer(&mut ctx, GL_MAP_COLOR, 1.0).unwrap();
        let img = image(
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            &[255, 255, 255, 0],
            PixelLayout::default(),
        );
        draw_pixels(&mut ctx, &img).unwrap();
        assert_eq!(ctx.framebuffer().front[0].to_le_bytes(), [51, 102, 153, 204]);
    }

    #[test]
    fn nothing_is_drawn_at_an_invalid_raster_position_and_positions_round() {
        let mut ctx = context(3, 1);
        let img = image(
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            &[200, 0, 0, 255],
            PixelLayout::default(),
        );
        ctx.raster.valid = false;
        draw_pixels(&mut ctx, &img).unwrap();
        assert_eq!(reds(&ctx), vec![0, 0, 0]);
        ctx.raster.valid = true;
        // 1.5 rounds to 2 (ties to even), 0.4 to 0.
        ctx.raster.window.x = 1.5;
        ctx.raster.window.y = 0.4;
        draw_pixels(&mut ctx, &img).unwrap();
        assert_eq!(reds(&ctx), vec![0, 0, 200]);
    }
}
