//! Pixel transfer (OpenGL 1.5 §3.6.3, §3.6.5): `glPixelTransfer`'s scales,
//! biases, index shift and offset and map enables, `glPixelZoom`, and the
//! ten `glPixelMap` tables, with the operations they define on unpacked
//! colours, depths and indices. Applied by glDrawPixels, glCopyPixels,
//! glReadPixels and glTexImage.

use std::sync::Arc;

use crate::abi::gl::*;
use crate::abi::types::GLenum;
use crate::gl::error::{GlError, GlResult};

/// The largest pixel map (`GL_MAX_PIXEL_MAP_TABLE`, Mesa's value).
pub const MAX_PIXEL_MAP_TABLE: usize = 256;

/// The `GL_PIXEL_MODE_BIT` state besides the read buffer: what
/// `glPixelTransfer` and `glPixelZoom` set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelMode {
    /// RGBA scale and bias.
    pub scale: [f32; 4],
    pub bias: [f32; 4],
    pub depth_scale: f32,
    pub depth_bias: f32,
    pub map_color: bool,
    pub map_stencil: bool,
    pub index_shift: i32,
    pub index_offset: i32,
    pub zoom: [f32; 2],
}

impl Default for PixelMode {
    fn default() -> Self {
        PixelMode {
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth_scale: 1.0,
            depth_bias: 0.0,
            map_color: false,
            map_stencil: false,
            index_shift: 0,
            index_offset: 0,
            zoom: [1.0, 1.0],
        }
    }
}

/// The ten maps in the order of their enums (`GL_PIXEL_MAP_I_TO_I` …
/// `GL_PIXEL_MAP_A_TO_A`).
pub const MAPS: [GLenum; 10] = [
    GL_PIXEL_MAP_I_TO_I,
    GL_PIXEL_MAP_S_TO_S,
    GL_PIXEL_MAP_I_TO_R,
    GL_PIXEL_MAP_I_TO_G,
    GL_PIXEL_MAP_I_TO_B,
    GL_PIXEL_MAP_I_TO_A,
    GL_PIXEL_MAP_R_TO_R,
    GL_PIXEL_MAP_G_TO_G,
    GL_PIXEL_MAP_B_TO_B,
    GL_PIXEL_MAP_A_TO_A,
];

/// The slot of a map enum (`GL_INVALID_ENUM` for another value).
pub fn map_slot(map: GLenum) -> GlResult<usize> {
    MAPS.iter().position(|&m| m == map).ok_or(GlError::InvalidEnum)
}

/// Whether a map's entries are indices (I_TO_I, S_TO_S) rather than
/// colour components in [0, 1].
pub fn holds_indices(slot: usize) -> bool {
    slot < 2
}

/// The ten maps, each 1 to [`MAX_PIXEL_MAP_TABLE`] entries (one 0 at first).
#[derive(Clone, Debug, PartialEq)]
pub struct PixelMaps {
    maps: [Vec<f32>; 10],
}

impl Default for PixelMaps {
    fn default() -> Self {
        PixelMaps {
            maps: std::array::from_fn(|_| vec![0.0]),
        }
    }
}

impl PixelMaps {
    pub fn get(&self, slot: usize) -> &[f32] {
        &self.maps[slot]
    }
}

/// `glPixelTransfer{if}`. `value` is the float argument (integers arrive
/// converted); booleans are "not zero".
pub fn set_transfer(mode: &mut PixelMode, pname: GLenum, value: f32) -> GlResult {
    // Mesa truncates the integer parameters.
    let i = |v: f32| v as i32;
    match pname {
        GL_MAP_COLOR => mode.map_color = value != 0.0,
        GL_MAP_STENCIL => mode.map_stencil = value != 0.0,
        GL_INDEX_SHIFT => mode.index_shift = i(value),
        GL_INDEX_OFFSET => mode.index_offset = i(value),
        GL_RED_SCALE => mode.scale[0] = value,
        GL_GREEN_SCALE => mode.scale[1] = value,
        GL_BLUE_SCALE => mode.scale[2] = value,
        GL_ALPHA_SCALE => mode.scale[3] = value,
        GL_RED_BIAS => mode.bias[0] = value,
        GL_GREEN_BIAS => mode.bias[1] = value,
        GL_BLUE_BIAS => mode.bias[2] = value,
        GL_ALPHA_BIAS => mode.bias[3] = value,
        GL_DEPTH_SCALE => mode.depth_scale = value,
        GL_DEPTH_BIAS => mode.depth_bias = value,
        _ => return Err(GlError::InvalidEnum),
    }
    Ok(())
}

/// `glPixelMap*`: `values` already as floats (colour maps' integer forms
/// normalised by the caller). `GL_INVALID_VALUE` for a size outside
/// 1 ..= [`MAX_PIXEL_MAP_TABLE`], or not a power of two for S_TO_S and
/// the I_TO_R … I_TO_A maps (Mesa lets I_TO_I have any size). S_TO_S
/// entries are rounded to integers, colour entries clamped to [0, 1].
pub fn set_map(maps: &mut Arc<PixelMaps>, map: GLenum, values: &[f32]) -> GlResult {
    let slot = check_map(map, values.len())?;
    let stored = values
        .iter()
        .map(|&v| match slot {
            0 => v,
            1 => v.round(),
            _ => v.clamp(0.0, 1.0),
        })
        .collect();
    Arc::make_mut(maps).maps[slot] = stored;
    Ok(())
}

/// Checks a map name and size as [`set_map`] does: the map's slot.
pub fn check_map(map: GLenum, n: usize) -> GlResult<usize> {
    let slot = map_slot(map)?;
    if !(1..=MAX_PIXEL_MAP_TABLE).contains(&n) || ((1..6).contains(&slot) && !n.is_power_of_two()) {
        return Err(GlError::InvalidValue);
    }
    Ok(slot)
}

/// The pixel-transfer operations in effect for one command.
#[derive(Clone, Debug)]
pub struct TransferOps {
    pub mode: PixelMode,
    pub maps: Arc<PixelMaps>,
}

impl TransferOps {
    /// Whether colours pass unchanged (no scale, bias or map).
    pub fn colors_unchanged(&self) -> bool {
        let m = &self.mode;
        m.scale == [1.0; 4] && m.bias == [0.0; 4] && !m.map_color
    }

    /// Whether depths pass unchanged (no depth scale or bias).
    pub fn depth_unchanged(&self) -> bool {
        self.mode.depth_scale == 1.0 && self.mode.depth_bias == 0.0
    }

    /// Scale and bias, then the colour maps (each component, clamped to
    /// [0, 1], picks entry round(c × (size − 1))), then the clamp to
    /// [0, 1] (§3.6.5, §3.6.4 "Final conversion").
    pub fn colors(&self, row: &mut [[f32; 4]]) {
        if self.colors_unchanged() {
            for c in row.iter_mut() {
                *c = c.map(|v| v.clamp(0.0, 1.0));
            }
            return;
        }
        let m = &self.mode;
        for c in row.iter_mut() {
            for (k, x) in c.iter_mut().enumerate() {
                let mut v = *x * m.scale[k] + m.bias[k];
                if m.map_color {
                    v = lookup(self.maps.get(6 + k), v);
                }
                *x = if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
            }
        }
    }

    /// Depth scale and bias, then the clamp to [0, 1].
    pub fn depths(&self, row: &mut [f32]) {
        let m = &self.mode;
        for d in row.iter_mut() {
            let v = *d * m.depth_scale + m.depth_bias;
            *d = if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
        }
    }

    /// Index shift and offset (§3.6.5 "Arithmetic on indices").
    fn shift(&self, i: i64) -> i64 {
        let s = self.mode.index_shift.clamp(-63, 63);
        let shifted = if s >= 0 { i.wrapping_shl(s as u32) } else { i >> (-s) };
        shifted.wrapping_add(i64::from(self.mode.index_offset))
    }

    /// Stencil indices: shift and offset, then S_TO_S when `GL_MAP_STENCIL`.
    pub fn stencil(&self, row: &mut [i64]) {
        for s in row.iter_mut() {
            let v = self.shift(*s);
            *s = if self.mode.map_stencil {
                let map = self.maps.get(1);
                map[(v as usize) & (map.len() - 1)] as i64
            } else {
                v
            };
        }
    }

    /// Colour indices converted to RGBA, as an RGBA context does with
    /// `GL_COLOR_INDEX` data: shift and offset, then the I_TO_R … I_TO_A
    /// maps (always). Scale, bias and the colour maps are for groups that
    /// were RGBA in memory, not for these.
    pub fn index_colors(&self, indices: &[i64], out: &mut Vec<[f32; 4]>) {
        out.clear();
        out.extend(indices.iter().map(|&i| {
            let v = self.shift(i) as usize;
            std::array::from_fn(|k| {
                let map = self.maps.get(2 + k);
                map[v & (map.len() - 1)]
            })
        }));
    }
}

/// A colour map's entry for component `v`.
fn lookup(map: &[f32], v: f32) -> f32 {
    let last = (map.len() - 1) as f32;
    let i = (v.clamp(0.0, 1.0) * last).round() as usize;
    map[i.min(map.len() - 1)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn map_sizes_are_checked() {
        let mut maps = Arc::new(PixelMaps::default());
        assert_eq!(
            set_map(&mut maps, GL_PIXEL_MAP_I_TO_R, &[0.0; 3]),
            Err(GlError::InvalidValue)
        );
        assert_eq!(set_map(&mut maps, GL_PIXEL_MAP_R_TO_R, &[0.0; 3]), Ok(()));
        assert_eq!(set_map(&mut maps, GL_PIXEL_MAP_R_TO_R, &[]), Err(GlError::InvalidValue));
        assert_eq!(set_map(&mut maps, GL_RED_SCALE, &[0.0]), Err(GlError::InvalidEnum));
        assert_eq!(maps.get(6).len(), 3);
    }

    #[test]
    fn scale_bias_then_map_then_clamp() {
        let mut maps = Arc::new(PixelMaps::default());
        set_map(&mut maps, GL_PIXEL_MAP_R_TO_R, &[0.0, 0.25, 1.0]).unwrap();
        let mut mode = PixelMode::default();
        set_transfer(&mut mode, GL_RED_SCALE, 0.5).unwrap();
        set_transfer(&mut mode, GL_GREEN_BIAS, 2.0).unwrap();
        let ops = TransferOps {
            mode,
            maps: maps.clone(),
        };
        let mut row = [[1.0, 0.0, 0.0, 1.0]];
        ops.colors(&mut row);
        assert_eq!(row, [[0.5, 1.0, 0.0, 1.0]]);
        set_transfer(&mut mode, GL_MAP_COLOR, 1.0).unwrap();
        let ops = TransferOps { mode, maps };
        let mut row = [[1.0, 0.0, 0.0, 1.0]];
        ops.colors(&mut row);
        // 0.5 picks entry 1 of R_TO_R; G, B, A maps are the one-entry 0.
        assert_eq!(row, [[0.25, 0.0, 0.0, 0.0]]);
    }

    #[test]
    fn indices_shift_offset_and_map() {
        let mut maps = Arc::new(PixelMaps::default());
        set_map(&mut maps, GL_PIXEL_MAP_I_TO_G, &[0.0, 0.5, 1.0, 0.25]).unwrap();
        let mut mode = PixelMode::default();
        set_transfer(&mut mode, GL_INDEX_SHIFT, 1.0).unwrap();
        set_transfer(&mut mode, GL_INDEX_OFFSET, 1.0).unwrap();
        let ops = TransferOps { mode, maps };
        let mut out = Vec::new();
        // 1 << 1 + 1 = 3: entry 3; 3 << 1 + 1 = 7, masked to 3.
        ops.index_colors(&[1, 3], &mut out);
        assert_eq!(out, vec![[0.0, 0.25, 0.0, 0.0], [0.0, 0.25, 0.0, 0.0]]);
        let mut s = [2i64];
        ops.stencil(&mut s);
        assert_eq!(s, [5]);
    }
}
