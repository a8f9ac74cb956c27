//! Binning: triangles are set up as they arrive but shaded later, band by
//! band (a band is a run of whole rows), so that the colour and depth rows
//! being written stay in the processor's caches while every triangle that
//! touches them is shaded. Within a band, triangles are shaded in the order
//! they were drawn, so the result is exactly that of drawing them one by one.
//!
//! Bands are independent: each writes only its own rows of every plane of
//! the framebuffer, so a flush with enough work shades them on several
//! threads ([`Scene::threads`]; `SOFTGL_THREADS` sets the number), and the
//! bytes written are the same for any number of threads.
//!
//! Each binned triangle carries everything it needs to be shaded (its planes
//! and a copy of the fragment state, textures shared by `Arc` with
//! copy-on-write texels), so state changes do not flush the scene. It is
//! flushed before anything reads or writes the framebuffer otherwise
//! (clears, points and lines, read-back, presenting a frame), and when it
//! holds [`MAX_TRIANGLES`], which bounds its memory.

use std::sync::{Mutex, OnceLock};

use super::triangle::{TriangleSetup, UnitPlanes};
use crate::framebuffer::Framebuffer;
use crate::pipeline::fragment::{DrawTargets, FragmentSetup, Targets};

/// Triangles held before the scene flushes itself.
pub const MAX_TRIANGLES: usize = 8192;

/// About this many bytes of one buffer per band: small enough for the
/// colour and depth rows of a band to stay in a core's cache.
const BAND_BYTES: usize = 64 * 1024;

/// Below this much work (pixels of the triangles' bounding boxes, plus
/// [`TRIANGLE_WORK`] per triangle) a flush stays on the calling thread:
/// starting threads costs more than they would save. `SOFTGL_THREAD_WORK`
/// overrides it (0 puts every flush on threads, as the tests do).
const PARALLEL_WORK: u64 = 1 << 16;

/// The work a triangle costs besides its pixels (setting up each row).
const TRIANGLE_WORK: u64 = 32;

/// The most threads a flush uses, whatever `SOFTGL_THREADS` says.
const MAX_THREADS: usize = 64;

/// A number from the environment, if the variable holds one.
fn env_number(name: &str) -> Option<u64> {
    std::env::var(name).ok().and_then(|v| v.trim().parse().ok())
}

/// The number of threads flushes use in this process: `SOFTGL_THREADS` when
/// it is a positive number, else one per core the process may run on.
pub fn configured_threads() -> usize {
    static THREADS: OnceLock<usize> = OnceLock::new();
    *THREADS.get_or_init(|| match env_number("SOFTGL_THREADS") {
        Some(n) if n > 0 => n.min(MAX_THREADS as u64) as usize,
        _ => std::thread::available_parallelism().map_or(1, |n| n.get().min(MAX_THREADS)),
    })
}

/// The least work a flush needs to be shaded on threads in this process.
fn configured_parallel_work() -> u64 {
    static WORK: OnceLock<u64> = OnceLock::new();
    *WORK.get_or_init(|| env_number("SOFTGL_THREAD_WORK").unwrap_or(PARALLEL_WORK))
}

pub struct Scene {
    triangles: Vec<TriangleSetup>,
    /// The texture planes of the binned triangles' second and further
    /// textured units (see `TriangleSetup::new`).
    pub tex_planes: Vec<UnitPlanes>,
    fragments: Vec<FragmentSetup>,
    /// Indices into `triangles`, per band.
    bands: Vec<Vec<u32>>,
    band_height: usize,
    /// The work binned since the last flush (see [`PARALLEL_WORK`]).
    work: u64,
    /// Threads a flush may use (1: shade on the calling thread only).
    threads: usize,
    /// The least work for which a flush uses them.
    parallel_work: u64,
    /// The line stipple counter s (§3.4.2): reset by `glBegin` and before
    /// each independent segment, counting fragments along strips.
    pub stipple_counter: u32,
}

impl Default for Scene {
    fn default() -> Scene {
        Scene::with_threads(configured_threads())
    }
}

/// One band's rows of each plane of the framebuffer (an empty slice for a
/// plane the framebuffer does not have).
struct BandPlanes<'a> {
    front: &'a mut [u32],
    back: &'a mut [u32],
    depth: &'a mut [f32],
    stencil: &'a mut [u8],
}

/// One band to shade: its first and last-but-one row, its triangles and
/// its rows of the framebuffer.
struct BandJob<'a> {
    rows: (usize, usize),
    list: &'a [u32],
    planes: BandPlanes<'a>,
}

/// `plane` cut into consecutive bands of `band_len` elements, then empty
/// slices for ever; a plane shorter than `len` (not allocated) gives only
/// empty slices.
fn split_plane<T>(plane: &mut [T], len: usize, band_len: usize) -> impl Iterator<Item = &mut [T]> {
    let whole: &mut [T] = if plane.len() >= len { &mut plane[..len] } else { &mut [] };
    whole
        .chunks_mut(band_len.max(1))
        .map(Some)
        .chain(std::iter::repeat_with(|| None))
        .map(Option::unwrap_or_default)
}

/// Every plane of `fb` cut into `count` bands of `band_height` rows. A new
/// plane is one more line here and one more field in [`BandPlanes`].
fn band_planes(fb: &mut Framebuffer, band_height: usize, count: usize) -> Vec<BandPlanes<'_>> {
    let (len, band_len) = (fb.width * fb.height, fb.width * band_height);
    let Framebuffer {
        front,
        back,
        depth,
        stencil,
        ..
    } = fb;
    let mut front = split_plane(front, len, band_len);
    let mut back = split_plane(back, len, band_len);
    let mut depth = split_plane(depth, len, band_len);
    let mut stencil = split_plane(stencil, len, band_len);
    (0..count)
        .map(|_| BandPlanes {
            front: front.next().unwrap_or_default(),
            back: back.next().unwrap_or_default(),
            depth: depth.next().unwrap_or_default(),
            stencil: stencil.next().unwrap_or_default(),
        })
        .collect()
}

impl Scene {
    /// An empty scene whose flushes use up to `threads` threads.
    pub fn with_threads(threads: usize) -> Scene {
        Scene {
            triangles: Vec::new(),
            tex_planes: Vec::new(),
            fragments: Vec::new(),
            bands: Vec::new(),
            band_height: 0,
            work: 0,
            threads: threads.clamp(1, MAX_THREADS),
            parallel_work: configured_parallel_work(),
            stipple_counter: 0,
        }
    }

    /// The most threads a flush uses.
    pub fn threads(&self) -> usize {
        self.threads
    }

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
    pub fn add(&mut self, tri: &TriangleSetup, fb: &mut Framebuffer) {
        if self.triangles.capacity() == 0 {
            // Room for a full scene at once: growing by doubling would copy
            // the triangles (and touch fresh pages) at every step, and pages
            // of the reserve that are never written are never mapped.
            self.triangles.reserve_exact(MAX_TRIANGLES);
        }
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
        self.work += tri.bounding_pixels() + TRIANGLE_WORK;
        // By reference: the set-up is copied once, into the scene.
        self.triangles.push(tri.clone());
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
        let planes = band_planes(fb, h, self.bands.len());
        let mut jobs: Vec<BandJob<'_>> = self
            .bands
            .iter()
            .zip(planes)
            .enumerate()
            .filter(|(_, (list, _))| !list.is_empty())
            .map(|(b, (list, planes))| BandJob {
                rows: (b * h, ((b + 1) * h).min(height)),
                list,
                planes,
            })
            .collect();
        let shade =
            |job: BandJob<'_>| shade_band(job, &self.triangles, &self.tex_planes, &self.fragments, width, double);
        let threads = if self.work >= self.parallel_work {
            self.threads.min(jobs.len())
        } else {
            1
        };
        if threads <= 1 {
            jobs.into_iter().for_each(shade);
        } else {
            // Bands are taken from a shared queue as threads become free,
            // so uneven bands balance; which thread shades a band does not
            // change what it writes.
            jobs.reverse();
            let queue = Mutex::new(jobs);
            let next = || queue.lock().unwrap_or_else(|e| e.into_inner()).pop();
            let worker = || {
                while let Some(job) = next() {
                    shade(job);
                }
            };
            std::thread::scope(|s| {
                for _ in 1..threads {
                    // A thread the system refuses leaves its bands to the others.
                    if std::thread::Builder::new().spawn_scoped(s, worker).is_err() {
                        break;
                    }
                }
                worker();
            });
        }
        for list in &mut self.bands {
            list.clear();
        }
        self.triangles.clear();
        self.tex_planes.clear();
        self.fragments.clear();
        self.work = 0;
    }

    /// Forgets the bands (the framebuffer changed size); nothing may be binned.
    pub fn reset(&mut self) {
        debug_assert!(self.triangles.is_empty());
        self.bands.clear();
    }
}

/// Shades a band's triangles, in the order they were drawn, into its rows.
fn shade_band(
    job: BandJob<'_>,
    triangles: &[TriangleSetup],
    tex_planes: &[UnitPlanes],
    fragments: &[FragmentSetup],
    width: usize,
    double: bool,
) {
    let BandJob { rows, list, planes } = job;
    let BandPlanes {
        front,
        back,
        depth,
        stencil,
    } = planes;
    for &i in list {
        let tri = &triangles[i as usize];
        let frag = &fragments[tri.fragment as usize];
        let (color, color2): (&mut [u32], Option<&mut [u32]>) = match frag.targets {
            DrawTargets::Back if double => (&mut *back, None),
            DrawTargets::FrontAndBack if double => (&mut *front, Some(&mut *back)),
            _ => (&mut *front, None),
        };
        let mut t = Targets {
            width,
            y0: rows.0,
            color,
            color2,
            depth: &mut *depth,
            stencil: &mut *stencil,
        };
        tri.shade_rows(rows.0 as i32, rows.1 as i32, &mut t, frag, tex_planes);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planes_split_into_bands_and_missing_planes_give_empty_slices() {
        let mut fb = Framebuffer::new(crate::framebuffer::BufferConfig {
            depth: true,
            ..Default::default()
        });
        fb.resize(3, 5);
        let bands = band_planes(&mut fb, 2, 3);
        let sizes: Vec<_> = bands
            .iter()
            .map(|b| (b.front.len(), b.back.len(), b.depth.len()))
            .collect();
        // Rows 0–1, 2–3, 4; no back buffer.
        assert_eq!(sizes, vec![(6, 0, 6), (6, 0, 6), (3, 0, 3)]);
    }

    #[test]
    fn thread_count_is_at_least_one() {
        assert_eq!(Scene::with_threads(0).threads(), 1);
        assert_eq!(Scene::with_threads(3).threads(), 3);
        assert!(configured_threads() >= 1);
    }
}
