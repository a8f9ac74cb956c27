//! Binning: triangles are set up as they arrive but shaded later, band by
//! band (a band is a run of whole rows), so that the colour and depth rows
//! being written stay in the processor's caches while every triangle that
//! touches them is shaded. Within a band, triangles are shaded in the order
//! they were drawn, so the result is exactly that of drawing them one by one.
//! Bands are independent, which is also what lets them be shaded in parallel.
//!
//! The scene is flushed before anything reads or writes the framebuffer
//! otherwise (clears, points and lines, read-back, presenting a frame), and
//! when it holds [`MAX_TRIANGLES`], which bounds its memory.

use super::triangle::TriangleSetup;
use crate::framebuffer::Framebuffer;
use crate::pipeline::fragment::{DrawTargets, FragmentSetup, Targets};

/// Triangles held before the scene flushes itself.
pub const MAX_TRIANGLES: usize = 8192;

/// About this many bytes of one buffer per band: small enough for the
/// colour and depth rows of a band to stay in a core's cache.
const BAND_BYTES: usize = 64 * 1024;

#[derive(Default)]
pub struct Scene {
    triangles: Vec<TriangleSetup>,
    fragments: Vec<FragmentSetup>,
    /// Indices into `triangles`, per band.
    bands: Vec<Vec<u32>>,
    band_height: usize,
    /// The line stipple counter s (§3.4.2): reset by `glBegin` and before
    /// each independent segment, counting fragments along strips.
    pub stipple_counter: u32,
}

impl Scene {
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }

    /// The fragment state's index, reusing the last one when unchanged.
    pub fn fragment_index(&mut self, f: &FragmentSetup) -> u32 {
        if self.fragments.last() != Some(f) {
            self.fragments.push(f.clone());
        }
        (self.fragments.len() - 1) as u32
    }

    /// Bins a triangle set up with [`Self::fragment_index`]; flushes into
    /// `fb` when the scene is full.
    pub fn add(&mut self, tri: TriangleSetup, fb: &mut Framebuffer) {
        if self.bands.is_empty() {
            let row_bytes = (fb.width * 4).max(1);
            self.band_height = (BAND_BYTES / row_bytes).clamp(4, 64);
            self.bands = vec![Vec::new(); fb.height.div_ceil(self.band_height).max(1)];
        }
        let h = self.band_height as i32;
        let index = self.triangles.len() as u32;
        let (first, last) = (tri.rows.0 / h, tri.rows.1 / h);
        for b in first.max(0)..=last.min(self.bands.len() as i32 - 1) {
            self.bands[b as usize].push(index);
        }
        self.triangles.push(tri);
        if self.triangles.len() >= MAX_TRIANGLES {
            self.flush(fb);
        }
    }

    /// Shades every binned triangle into `fb`.
    pub fn flush(&mut self, fb: &mut Framebuffer) {
        if self.triangles.is_empty() {
            self.fragments.clear();
            return;
        }
        let (width, height, h) = (fb.width, fb.height, self.band_height);
        let double = fb.config.double_buffered;
        let Framebuffer {
            front,
            back,
            depth,
            stencil,
            ..
        } = fb;
        for (b, list) in self.bands.iter_mut().enumerate() {
            if list.is_empty() {
                continue;
            }
            let y0 = b * h;
            let y1 = ((b + 1) * h).min(height);
            let range = y0 * width..y1 * width;
            let band_of =
                |len: usize| -> std::ops::Range<usize> { if len >= range.end { range.clone() } else { 0..0 } };
            let (fr, br, dr) = (band_of(front.len()), band_of(back.len()), band_of(depth.len()));
            let sr = band_of(stencil.len());
            for &i in list.iter() {
                let tri = &self.triangles[i as usize];
                let frag = &self.fragments[tri.fragment as usize];
                let (color, color2): (&mut [u32], Option<&mut [u32]>) = match frag.targets {
                    DrawTargets::Back if double => (&mut back[br.clone()], None),
                    DrawTargets::FrontAndBack if double => (&mut front[fr.clone()], Some(&mut back[br.clone()])),
                    _ => (&mut front[fr.clone()], None),
                };
                let mut t = Targets {
                    width,
                    y0,
                    color,
                    color2,
                    depth: &mut depth[dr.clone()],
                    stencil: &mut stencil[sr.clone()],
                };
                tri.shade_rows(y0 as i32, y1 as i32, &mut t, frag);
            }
            list.clear();
        }
        self.triangles.clear();
        self.fragments.clear();
    }

    /// Forgets the bands (the framebuffer changed size); nothing may be binned.
    pub fn reset(&mut self) {
        debug_assert!(self.triangles.is_empty());
        self.bands.clear();
    }
}
