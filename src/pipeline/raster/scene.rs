//! Binning: triangles are binned as they arrive but shaded later, band by
//! band (a band is a run of whole rows), so that the colour and depth rows
//! being written stay in the processor's caches while every triangle that
//! touches them is shaded. Within a band, triangles are shaded in the order
//! they were drawn, so the result is exactly that of drawing them one by one.
//!
//! Bands are independent: each writes only its own rows of every plane of
//! the framebuffer, so a flush with enough work shades them on several
//! threads ([`Scene::threads`]; `SOFTGL_THREADS` sets the number; the
//! threads beside the caller are [`super::pool`]'s, started once), and the
//! bytes written are the same for any number of threads. The flush that
//! presents a frame hands each band's rows of the front buffer to the copy
//! into the caller's buffer as the band is done ([`Scene::flush_presenting`]).
//!
//! A triangle with side planes (secondary colour, fog, textures) is set up
//! as it arrives; one without is binned as a `PendingTriangle` (its bounds
//! and vertex values) and set up by the thread that shades its band, with
//! the same arithmetic, which leaves the program's thread to the vertices.
//!
//! Each binned triangle carries everything it needs to be shaded (its planes
//! and a copy of the fragment state, textures shared by `Arc` with
//! copy-on-write texels), so state changes do not flush the scene. It is
//! flushed before anything reads or writes the framebuffer otherwise
//! (clears, points and lines, read-back, presenting a frame), and when it
//! holds its limit of triangles: [`FIRST_TRIANGLES`] after a flush, twice
//! as many at each full scene handed over, up to [`MAX_TRIANGLES`], which
//! bounds its memory. (Each hand-over costs the threads a wake-up, tens of
//! microseconds on a virtual machine: a stream of tiny triangles handed
//! over 8,192 at a time paid it more than a hundred times a frame; the
//! first scene stays small so that the worker starts early.)
//!
//! A `glClear` of colour and depth while nothing is binned (the start of a
//! frame) is recorded in the batch rather than done at once ([`Clear`]):
//! each band clears its own rows first, then shades its triangles, so the
//! planes are filled by the threads that shade them, while they are in
//! cache. A flush with only clears still does them, band by band.
//!
//! A full scene is not shaded while the program waits: with more than one
//! thread, [`Scene::submit`] moves it, and the framebuffer's planes, to a
//! worker thread and the program goes on binning into a second scene. The
//! next submit or flush first waits for that batch and puts the planes
//! back, so batches are shaded one after another in the order drawn, each
//! exactly as a synchronous flush shades it: the bytes are the same for any
//! number of threads. At most two scenes' triangles exist at a time. The
//! worker is one thread per scene, started with its first batch and kept
//! for the next ones (a program with small scenes hands over hundreds a
//! frame, and starting a thread costs tens of microseconds), joined when
//! the scene is dropped.

use std::collections::VecDeque;
use std::panic::{AssertUnwindSafe, catch_unwind, resume_unwind};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard, OnceLock};
use std::thread::JoinHandle;

use super::Rect;
use super::line::BandLine;
use super::pool;
use super::triangle::{PendingTriangle, Plane, TriangleSetup};
use crate::framebuffer::{Framebuffer, Planes};
use crate::pipeline::fragment::{
    DrawTargets, FragmentSetup, FusedPixel, Span, SpanFn, SpanInterpolation, Targets, select_span_fn,
};

/// The most triangles a scene holds before it is shaded.
pub const MAX_TRIANGLES: usize = 32768;

/// The triangles the first scene after a flush holds before it is shaded.
pub const FIRST_TRIANGLES: usize = 8192;

/// A band's entry naming a triangle of [`Batch::pending`] (set up when it
/// is shaded) rather than of [`Batch::triangles`].
const PENDING: u32 = 1 << 31;

/// A band's entry naming a line segment of [`Batch::lines`].
const LINE: u32 = 1 << 30;

/// A scene is also shaded once the fragment states of its triangles hold
/// this many bytes of texels: a binned triangle keeps its texture's
/// images alive, so a program that streams a new image for every quad
/// (video, `glTexImage2D` per frame) would otherwise keep up to
/// [`MAX_TRIANGLES`] images at once (piglit's streaming-texture-leak held
/// 16 GiB of 4 MiB images).
pub const MAX_TEXTURE_BYTES: usize = 64 << 20;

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

/// The most clears a batch records before its first triangle; a further
/// one flushes the batch and clears at once.
const MAX_CLEARS: usize = 4;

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

/// Binned triangles waiting to be shaded, with what they need: one scene's
/// worth. A [`Scene`] holds at most two: the one being binned and the one
/// being shaded on the worker (or kept, emptied, to be binned into next).
#[derive(Default)]
struct Batch {
    triangles: Vec<TriangleSetup>,
    /// Triangles binned before their set-up, which the thread shading them
    /// does (the program's thread is then free for the next vertices).
    pending: Vec<PendingTriangle>,
    /// Line segments of one colour, walked by each band they touch.
    lines: Vec<BandLine>,
    /// The binned triangles' planes beyond their inline ones (secondary
    /// colour, fog, texture coordinates: see `TriangleSetup`).
    side_planes: Vec<Plane>,
    fragments: Vec<FragmentSetup>,
    /// Indices into `triangles`, or into `pending` with [`PENDING`] set,
    /// or into `lines` with [`LINE`] set, per band, in the order the
    /// primitives were drawn.
    bands: Vec<Vec<u32>>,
    /// Rows per band: a power of two, `1 << band_shift` (binning a
    /// triangle is then a shift, not a division).
    band_height: usize,
    band_shift: u32,
    /// The work binned since the last flush (see [`PARALLEL_WORK`]).
    work: u64,
    /// The texel bytes of the textures in `fragments`, counted once per
    /// change of texture state (see [`MAX_TEXTURE_BYTES`]).
    texture_bytes: usize,
    /// The span function last chosen, with the fragment state (by index:
    /// an index names one state within a batch), shading and secondary
    /// colour it was chosen for.
    last_span: Option<(u32, SpanInterpolation, bool, SpanFn)>,
    /// Clears recorded before the first triangle, done in order by each
    /// band before its triangles.
    clears: Vec<Clear>,
}

impl Batch {
    /// No triangle or line is binned.
    fn is_empty(&self) -> bool {
        self.triangles.is_empty() && self.pending.is_empty() && self.lines.is_empty()
    }

    /// The number of triangles and lines binned.
    fn len(&self) -> usize {
        self.triangles.len() + self.pending.len() + self.lines.len()
    }

    /// Enters band entry `entry` in the bands of rows `rows` (inclusive),
    /// and its work, `pixels` those of its bounding box.
    #[inline(always)]
    fn bin(&mut self, entry: u32, rows: (i32, i32), pixels: u64) {
        // Rows are within the clip rect, so not negative.
        let (first, last) = (rows.0 >> self.band_shift, rows.1 >> self.band_shift);
        self.work += pixels + TRIANGLE_WORK;
        if first == last
            && let Some(band) = self.bands.get_mut(first as usize)
        {
            // Most triangles of a busy scene touch one band.
            band.push(entry);
            return;
        }
        self.bin_bands(entry, first, last);
    }

    /// [`Self::bin`] of a triangle over bands `first..=last`.
    #[inline(never)]
    fn bin_bands(&mut self, entry: u32, first: i32, last: i32) {
        let last = last.min(self.bands.len() as i32 - 1);
        for b in first.max(0)..=last {
            self.bands[b as usize].push(entry);
        }
    }

    /// The bands of `fb`'s rows ([`Scene::make_bands`]).
    #[cold]
    #[inline(never)]
    fn make_bands(&mut self, fb: &Framebuffer) {
        let row_bytes = (fb.width * 4).max(1);
        let rows = (BAND_BYTES / row_bytes).clamp(4, 64);
        self.band_shift = rows.ilog2();
        self.band_height = 1 << self.band_shift;
        self.bands = vec![Vec::new(); fb.height.div_ceil(self.band_height).max(1)];
    }

    /// Empties the batch, keeping its storage and bands for the next one.
    fn clear(&mut self) {
        for list in &mut self.bands {
            list.clear();
        }
        self.triangles.clear();
        self.pending.clear();
        self.lines.clear();
        self.side_planes.clear();
        self.fragments.clear();
        self.work = 0;
        self.texture_bytes = 0;
        self.last_span = None;
        self.clears.clear();
    }
}

/// A `glClear` of the colour and depth buffers within `rect` (the scissor
/// box), which the bands do ([`Scene::record_clear`]) or the caller at once
/// ([`Clear::apply`]): the same writes either way.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clear {
    pub rect: Rect,
    pub color: Option<ColorClear>,
    /// The depth written, in depth-buffer units (`None`: depth is kept).
    pub depth: Option<f32>,
}

/// The colour part of a [`Clear`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColorClear {
    /// The packed clear colour.
    pub value: u32,
    /// The bits the colour write mask keeps (0: all are written).
    pub keep: u32,
    /// The colour buffers written (the back one only when there is one).
    pub front: bool,
    pub back: bool,
}

impl Clear {
    /// Whether the clear writes any of rows `rows.0..rows.1`.
    fn touches(&self, rows: (usize, usize)) -> bool {
        let r = &self.rect;
        r.x0 < r.x1 && r.y0.max(rows.0) < r.y1.min(rows.1) && (self.color.is_some() || self.depth.is_some())
    }

    /// Clears the rows of the planes given, which start at row `first_row`
    /// of a framebuffer `width` wide (a band's rows, or whole planes with
    /// `first_row` 0; an empty plane is skipped).
    pub fn apply(&self, width: usize, first_row: usize, front: &mut [u32], back: &mut [u32], depth: &mut [f32]) {
        if let Some(c) = self.color {
            if c.front {
                fill_rows(front, width, first_row, &self.rect, |row| {
                    fill_color(row, c.value, c.keep)
                });
            }
            if c.back {
                fill_rows(back, width, first_row, &self.rect, |row| {
                    fill_color(row, c.value, c.keep)
                });
            }
        }
        if let Some(d) = self.depth {
            fill_rows(depth, width, first_row, &self.rect, |row| row.fill(d));
        }
    }
}

/// Calls `fill` with each row of `rect` that `plane` holds (its rows start
/// at row `first_row`).
fn fill_rows<T>(plane: &mut [T], width: usize, first_row: usize, rect: &Rect, mut fill: impl FnMut(&mut [T])) {
    if width == 0 || rect.x0 >= rect.x1 {
        return;
    }
    let rows = plane.len() / width;
    for y in rect.y0.max(first_row)..rect.y1.min(first_row + rows) {
        let start = (y - first_row) * width;
        fill(&mut plane[start + rect.x0..start + rect.x1]);
    }
}

/// Writes `value` into the bits of `row` that `keep` does not keep.
fn fill_color(row: &mut [u32], value: u32, keep: u32) {
    if keep == 0 {
        row.fill(value);
    } else {
        for p in row {
            *p = (*p & keep) | (value & !keep);
        }
    }
}

/// What a flush knows of the framebuffer besides its planes.
#[derive(Clone, Copy)]
struct Layout {
    width: usize,
    height: usize,
    double: bool,
}

impl Layout {
    fn of(fb: &Framebuffer) -> Layout {
        Layout {
            width: fb.width,
            height: fb.height,
            double: fb.config.double_buffered,
        }
    }
}

/// The threads that shade a batch: `start` at once, up to `most` once the
/// program's thread waits for the batch (its core is then free).
#[derive(Clone, Copy)]
struct Threads {
    start: usize,
    most: usize,
}

/// A batch handed to the worker thread, and the planes it shades into.
struct Job {
    batch: Batch,
    planes: Planes,
}

/// Between the program's thread and the worker shading a batch.
struct Handoff {
    /// The job, until the worker takes it (or the program's thread takes it
    /// back: the worker could not be started, or has not started yet when
    /// the program waits).
    job: Mutex<Option<Job>>,
    /// The shaded job, and whether shading panicked.
    done: Mutex<Option<(Job, bool)>>,
    finished: Condvar,
    /// The program's thread is waiting: the worker may use its core.
    waiting: AtomicBool,
}

/// A batch being shaded on the worker thread.
struct InFlight {
    handoff: Arc<Handoff>,
    /// The process that handed it over (a forked child has no worker).
    pid: u32,
    layout: Layout,
}

/// A batch for the worker: where it is, how it is laid out, its threads.
type Order = (Arc<Handoff>, Layout, Threads);

/// The batches handed to a scene's worker, in order, and whether the scene
/// is gone (the worker then returns).
#[derive(Default)]
struct Orders {
    state: Mutex<(VecDeque<Order>, bool)>,
    wake: Condvar,
}

/// A scene's worker thread, kept between batches.
struct Worker {
    orders: Arc<Orders>,
    thread: JoinHandle<()>,
    /// The process that started it: a forked child has none of its
    /// parent's threads and starts its own.
    pid: u32,
}

impl Worker {
    fn start() -> Option<Worker> {
        let orders = Arc::new(Orders::default());
        let theirs = Arc::clone(&orders);
        let thread = std::thread::Builder::new()
            .name("softgl-raster".into())
            .spawn(move || serve(&theirs))
            .ok()?;
        Some(Worker {
            orders,
            thread,
            pid: std::process::id(),
        })
    }

    fn send(&self, order: Order) {
        lock(&self.orders.state).0.push_back(order);
        self.orders.wake.notify_one();
    }

    /// Tells the worker to return once its orders are done, and joins it
    /// (in the process that started it: a forked child leaves it be, its
    /// locks may be held by a thread the child does not have).
    fn stop(self) {
        if self.pid != std::process::id() {
            std::mem::forget(self);
            return;
        }
        lock(&self.orders.state).1 = true;
        self.orders.wake.notify_one();
        let _ = self.thread.join();
    }
}

/// The worker's loop: shades the batches handed to it, in order, until its
/// scene is gone.
fn serve(orders: &Orders) {
    loop {
        let next = {
            let mut state = lock(&orders.state);
            loop {
                if let Some(order) = state.0.pop_front() {
                    break Some(order);
                }
                if state.1 {
                    break None;
                }
                state = orders.wake.wait(state).unwrap_or_else(|e| e.into_inner());
            }
        };
        let Some((handoff, layout, threads)) = next else {
            return;
        };
        work(&handoff, layout, threads);
    }
}

/// The batches being shaded in this process, for `fork` (see
/// [`wait_for_all_batches`]).
static OUTSTANDING: Mutex<usize> = Mutex::new(0);
static SETTLED: Condvar = Condvar::new();

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// Returns once no batch is being shaded on a worker in this process. A
/// `fork` prepare handler calls it, so that a child never inherits a
/// framebuffer whose planes are on a thread that the child does not have.
pub fn wait_for_all_batches() {
    let mut n = lock(&OUTSTANDING);
    while *n > 0 {
        n = SETTLED.wait(n).unwrap_or_else(|e| e.into_inner());
    }
}

pub struct Scene {
    /// The triangles being binned.
    batch: Batch,
    /// An emptied batch whose storage the next one reuses.
    spare: Option<Batch>,
    /// The batch being shaded beside the program, if any.
    in_flight: Option<InFlight>,
    /// The thread that shades batches beside the program, once one was.
    worker: Option<Worker>,
    /// Threads a flush may use (1: shade on the calling thread only, and
    /// never beside the program).
    threads: usize,
    /// The least work for which a flush uses them.
    parallel_work: u64,
    /// The line stipple counter s (§3.4.2): reset by `glBegin` and before
    /// each independent segment, counting fragments along strips.
    pub stipple_counter: u32,
    /// See [`Self::fragment_serial`].
    fragment_serial: u64,
    /// See [`Self::lines_binned`].
    lines_binned: u64,
    /// The triangles and lines the batch being binned holds before it is
    /// handed over (see the module's notes).
    limit: usize,
    /// See [`Self::full_batches`].
    full_batches: u64,
}

impl Default for Scene {
    fn default() -> Scene {
        Scene::with_threads(configured_threads())
    }
}

impl Drop for Scene {
    /// No worker outlives its scene (nor its context).
    fn drop(&mut self) {
        self.finish_in_flight();
        if let Some(worker) = self.worker.take() {
            worker.stop();
        }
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

/// Every plane cut into `count` bands of `band_height` rows of `width`. A
/// new plane is one more line here and one more field in [`BandPlanes`].
fn band_planes(
    planes: &mut Planes,
    (width, height): (usize, usize),
    band_height: usize,
    count: usize,
) -> Vec<BandPlanes<'_>> {
    let (len, band_len) = (width * height, width * band_height);
    let Planes {
        front,
        back,
        depth,
        stencil,
    } = planes;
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

/// Called by [`Scene::flush_presenting`] with each band's first row and
/// its rows of the front buffer, as soon as the band is done (the present
/// copy, while the rows are in cache, on the thread that shaded them).
pub type BandDone<'a> = &'a (dyn Fn(usize, &[u32]) + Sync);

/// Shades every triangle of `batch` into `planes`, band by band. Bands are
/// taken from a shared queue as threads become free, so uneven bands
/// balance; which thread shades a band does not change what it writes.
/// With `done`, every band is a job (one with nothing to shade only calls
/// `done`).
fn shade_batch(
    batch: &Batch,
    planes: &mut Planes,
    layout: Layout,
    threads: Threads,
    waiting: &AtomicBool,
    done: Option<BandDone<'_>>,
) {
    let h = batch.band_height;
    let bands = band_planes(planes, (layout.width, layout.height), h, batch.bands.len());
    let mut jobs: Vec<BandJob<'_>> = batch
        .bands
        .iter()
        .zip(bands)
        .enumerate()
        .map(|(b, (list, planes))| BandJob {
            rows: (b * h, ((b + 1) * h).min(layout.height)),
            list,
            planes,
        })
        .filter(|job| done.is_some() || !job.list.is_empty() || batch.clears.iter().any(|c| c.touches(job.rows)))
        .collect();
    let shade = |job: BandJob<'_>| {
        let Some(done) = done else {
            return shade_band(job, batch, layout.width, layout.double);
        };
        let BandJob { rows, list, planes } = job;
        let BandPlanes {
            front,
            back,
            depth,
            stencil,
        } = planes;
        let planes = BandPlanes {
            front: &mut *front,
            back,
            depth,
            stencil,
        };
        shade_band(BandJob { rows, list, planes }, batch, layout.width, layout.double);
        done(rows.0, front);
    };
    let most = threads.most.min(jobs.len()).max(1);
    if most <= 1 {
        jobs.into_iter().for_each(shade);
        return;
    }
    jobs.reverse();
    let queue = Mutex::new(jobs);
    let next = || lock(&queue).pop();
    let start = threads.start.clamp(1, most);
    if start < most {
        // Until the program's thread waits for the batch (its core is
        // busy binning the next one), `start` threads shade.
        pool::run(start - 1, &|| {
            while !waiting.load(Ordering::Relaxed)
                && let Some(job) = next()
            {
                shade(job);
            }
        });
        if lock(&queue).is_empty() {
            return;
        }
    }
    pool::run(most - 1, &|| {
        while let Some(job) = next() {
            shade(job);
        }
    });
}

/// Says once per process that a batch could not be shaded whole.
fn report_worker_panic() {
    static REPORTED: std::sync::Once = std::sync::Once::new();
    REPORTED.call_once(|| {
        eprintln!("softgl: internal error while shading triangles; some of them may be missing from the picture");
    });
}

impl Scene {
    /// An empty scene whose flushes use up to `threads` threads.
    pub fn with_threads(threads: usize) -> Scene {
        Scene {
            batch: Batch::default(),
            spare: None,
            in_flight: None,
            worker: None,
            threads: threads.clamp(1, MAX_THREADS),
            parallel_work: configured_parallel_work(),
            stipple_counter: 0,
            fragment_serial: 0,
            lines_binned: 0,
            limit: FIRST_TRIANGLES,
            full_batches: 0,
        }
    }

    /// The most threads a flush uses.
    pub fn threads(&self) -> usize {
        self.threads
    }

    /// Nothing is binned or recorded and nothing is being shaded.
    pub fn is_empty(&self) -> bool {
        self.batch.is_empty() && self.batch.clears.is_empty() && self.in_flight.is_none()
    }

    /// Whether a batch is being shaded beside the program (the
    /// framebuffer's planes are detached until [`Self::flush`] or
    /// [`Self::wait`]).
    pub fn in_flight(&self) -> bool {
        self.in_flight.is_some()
    }

    /// The side list of planes of the triangles being binned, for
    /// `TriangleSetup::new`.
    pub fn side_planes_mut(&mut self) -> &mut Vec<Plane> {
        &mut self.batch.side_planes
    }

    /// Counts the changes of the binned batch's list of fragment states
    /// other than appends (a flush or a hand-over starts a new list).
    pub fn fragment_serial(&self) -> u64 {
        self.fragment_serial
    }

    /// Whether index `i`, given by [`Self::fragment_index`] at fragment
    /// serial `serial`, still names the last fragment state binned: then
    /// `fragment_index` of the same state gives `i` again.
    #[inline(always)]
    pub fn is_last_fragment(&self, serial: u64, i: u32) -> bool {
        serial == self.fragment_serial && self.batch.fragments.len() == i as usize + 1
    }

    /// The fragment state's index, reusing the last one when unchanged.
    pub fn fragment_index(&mut self, f: &FragmentSetup) -> u32 {
        let fragments = &mut self.batch.fragments;
        if fragments.last() != Some(f) {
            if let Some(t) = &f.texture
                && fragments.last().is_none_or(|last| last.texture.as_ref() != Some(t))
            {
                self.batch.texture_bytes += t.0.iter().map(|s| s.texel_bytes()).sum::<usize>();
            }
            fragments.push(f.clone());
        }
        (fragments.len() - 1) as u32
    }

    /// The span function for the fragment state of index `fragment` (from
    /// [`Self::fragment_index`], `f` its state): the last one chosen while
    /// the state and the interpolation stay the same.
    #[inline(always)]
    pub fn span_fn(&mut self, fragment: u32, f: &FragmentSetup, shading: SpanInterpolation, secondary: bool) -> SpanFn {
        match self.batch.last_span {
            Some((i, s, sec, span_fn)) if (i, s, sec) == (fragment, shading, secondary) => span_fn,
            _ => self.choose_span_fn(fragment, f, shading, secondary),
        }
    }

    /// [`Self::span_fn`] when the state or interpolation changed.
    #[inline(never)]
    fn choose_span_fn(
        &mut self,
        fragment: u32,
        f: &FragmentSetup,
        shading: SpanInterpolation,
        secondary: bool,
    ) -> SpanFn {
        let span_fn = select_span_fn(f, shading, secondary);
        self.batch.last_span = Some((fragment, shading, secondary, span_fn));
        span_fn
    }

    /// Bins a triangle set up with [`Self::fragment_index`]; when the scene
    /// is full, hands it to be shaded into `fb` ([`Self::submit`]).
    pub fn add(&mut self, tri: &TriangleSetup, fb: &mut Framebuffer) {
        self.push(tri.clone(), fb);
    }

    /// [`Self::add`], taking the set-up (moved once, into the scene).
    pub fn push(&mut self, tri: TriangleSetup, fb: &mut Framebuffer) {
        self.make_bands(fb);
        let batch = &mut self.batch;
        if batch.triangles.capacity() == 0 {
            // Room for a full scene at once: growing by doubling would copy
            // the triangles (and touch fresh pages) at every step, and pages
            // of the reserve that are never written are never mapped.
            batch.triangles.reserve_exact(MAX_TRIANGLES);
        }
        let entry = batch.triangles.len() as u32;
        batch.bin(entry, tri.rows, tri.bounding_pixels());
        batch.triangles.push(tri);
        self.submit_if_full(fb);
    }

    /// Bins the triangle `tri` makes, to be set up when it is shaded (on
    /// the thread that shades it); when the scene is full, hands it to be
    /// shaded into `fb`. (Made where it is stored, not moved there.)
    #[inline(always)]
    pub fn push_pending(&mut self, fb: &mut Framebuffer, tri: impl FnOnce() -> PendingTriangle) {
        self.make_bands(fb);
        let batch = &mut self.batch;
        if batch.pending.capacity() == 0 {
            // As for `triangles` (see `push`).
            batch.pending.reserve_exact(MAX_TRIANGLES);
        }
        let entry = batch.pending.len() as u32 | PENDING;
        let tri = tri();
        // Taken before the push: read back from the record, they were
        // loaded again from memory.
        let (rows, pixels) = (tri.rows, tri.pixels());
        batch.pending.push(tri);
        batch.bin(entry, rows, pixels);
        self.submit_if_full(fb);
    }

    /// How many pending triangles ([`Self::bin_pending`]) the scene takes
    /// before it is full ([`Self::submit_if_full`] would hand it to be
    /// shaded after the last), at least one; the bands and the room for
    /// the records made first.
    pub fn pending_room(&mut self, fb: &Framebuffer) -> usize {
        self.make_bands(fb);
        let batch = &mut self.batch;
        if batch.pending.capacity() == 0 {
            // As for `triangles` (see `push`).
            batch.pending.reserve_exact(MAX_TRIANGLES);
        }
        if batch.texture_bytes >= MAX_TEXTURE_BYTES {
            return 1;
        }
        self.limit.saturating_sub(batch.len()).max(1)
    }

    /// [`Self::push_pending`] of `tri` without the test for a full scene:
    /// the caller counts [`Self::pending_room`] (made first) and submits.
    #[inline(always)]
    pub fn bin_pending(&mut self, tri: PendingTriangle) {
        let batch = &mut self.batch;
        let entry = batch.pending.len() as u32 | PENDING;
        let (rows, pixels) = (tri.rows, tri.pixels());
        batch.pending.push(tri);
        batch.bin(entry, rows, pixels);
    }

    /// Bins a line segment, walked by each band of rows it touches in order
    /// with the band's triangles; when the scene is full, hands it to be
    /// shaded into `fb`.
    #[inline(always)]
    pub fn push_line(&mut self, fb: &mut Framebuffer, line: BandLine) {
        self.make_bands(fb);
        let batch = &mut self.batch;
        if batch.lines.capacity() == 0 {
            // As for `triangles` (see `push`).
            batch.lines.reserve_exact(MAX_TRIANGLES);
        }
        let entry = batch.lines.len() as u32 | LINE;
        let (rows, pixels) = (line.rows(), line.pixels());
        batch.lines.push(line);
        batch.bin(entry, rows, pixels);
        self.lines_binned += 1;
        self.submit_if_full(fb);
    }

    /// How many batches were shaded for being full so far (for the tests).
    pub fn full_batches(&self) -> u64 {
        self.full_batches
    }

    /// How many line segments were binned so far (for the tests).
    pub fn lines_binned(&self) -> u64 {
        self.lines_binned
    }

    /// The bands of `fb`'s rows, made for the first triangle binned (the
    /// test inline: it was a call per triangle).
    #[inline(always)]
    fn make_bands(&mut self, fb: &Framebuffer) {
        if self.batch.bands.is_empty() {
            self.batch.make_bands(fb);
        }
    }

    /// Records `clear` for the bands to do before their triangles, when
    /// nothing is binned yet (a batch in flight is shaded before this one,
    /// so order holds); false when the caller must flush and clear itself.
    pub fn record_clear(&mut self, clear: Clear, fb: &Framebuffer) -> bool {
        if !self.batch.is_empty() || self.batch.clears.len() >= MAX_CLEARS {
            return false;
        }
        self.make_bands(fb);
        let r = &clear.rect;
        self.batch.work += ((r.x1 - r.x0) * (r.y1 - r.y0)) as u64;
        self.batch.clears.push(clear);
        true
    }

    /// Hands the batch to be shaded once it holds its limit of triangles
    /// or [`MAX_TEXTURE_BYTES`]; the next one may hold twice as many, up to
    /// [`MAX_TRIANGLES`].
    #[inline]
    fn submit_if_full(&mut self, fb: &mut Framebuffer) {
        if self.batch.len() >= self.limit || self.batch.texture_bytes >= MAX_TEXTURE_BYTES {
            self.submit_full(fb);
        }
    }

    /// [`Self::submit`] of a full batch: the next one may hold twice as
    /// many triangles, up to [`MAX_TRIANGLES`].
    pub fn submit_full(&mut self, fb: &mut Framebuffer) {
        let next = (self.limit * 2).min(MAX_TRIANGLES);
        self.submit(fb);
        self.limit = next;
        self.full_batches += 1;
    }

    /// Starts shading the binned triangles into `fb` and returns: with more
    /// than one thread and enough work, a worker thread shades them while
    /// the caller bins the next batch, `fb`'s planes detached until
    /// [`Self::wait`] or [`Self::flush`]. Batches are shaded in the order
    /// they were submitted, each exactly as a synchronous flush would.
    pub fn submit(&mut self, fb: &mut Framebuffer) {
        self.wait(fb);
        if self.threads <= 1 || self.batch.work < self.parallel_work {
            self.flush(fb);
            return;
        }
        let next = self.spare.take().unwrap_or_default();
        let batch = std::mem::replace(&mut self.batch, next);
        self.fragment_serial += 1;
        let layout = Layout::of(fb);
        let threads = Threads {
            // The program's thread keeps one core busy meanwhile.
            start: self.threads - 1,
            most: self.threads,
        };
        let handoff = Arc::new(Handoff {
            job: Mutex::new(Some(Job {
                batch,
                planes: fb.detach_planes(),
            })),
            done: Mutex::new(None),
            finished: Condvar::new(),
            waiting: AtomicBool::new(false),
        });
        *lock(&OUTSTANDING) += 1;
        match self.worker() {
            Some(worker) => {
                worker.send((Arc::clone(&handoff), layout, threads));
                self.in_flight = Some(InFlight {
                    handoff,
                    pid: std::process::id(),
                    layout,
                })
            }
            None => {
                // No worker: shade here, as a synchronous flush does.
                settle();
                if let Some(Job { batch, planes }) = lock(&handoff.job).take() {
                    fb.attach_planes(planes);
                    self.spare = Some(std::mem::replace(&mut self.batch, batch));
                    self.flush(fb);
                }
            }
        }
    }

    /// Waits for the batch being shaded beside the program, if any, and
    /// puts `fb`'s planes back. The program's thread lends its core to the
    /// batch while it waits.
    pub fn wait(&mut self, fb: &mut Framebuffer) {
        if self.in_flight.is_none() {
            return;
        }
        let Some((job, panicked)) = self.finish_in_flight() else {
            // Lost in a fork (see `finish_in_flight`): fresh planes, so
            // that the framebuffer stays usable.
            let (w, h) = (fb.width, fb.height);
            fb.resize(0, 0);
            fb.resize(w, h);
            return;
        };
        fb.attach_planes(job.planes);
        let mut batch = job.batch;
        batch.clear();
        self.spare = Some(batch);
        if panicked {
            report_worker_panic();
        }
    }

    /// This process's worker, started if need be; `None` when the system
    /// refuses a thread.
    fn worker(&mut self) -> Option<&Worker> {
        // A forked child: the worker is the parent's.
        if let Some(parents) = self.worker.take_if(|w| w.pid != std::process::id()) {
            parents.stop();
        }
        if self.worker.is_none() {
            self.worker = Worker::start();
        }
        self.worker.as_ref()
    }

    /// The finished job of the batch in flight.
    fn finish_in_flight(&mut self) -> Option<(Job, bool)> {
        let InFlight { handoff, pid, layout } = self.in_flight.take()?;
        if pid == std::process::id()
            && let Some(mut job) = lock(&handoff.job).take()
        {
            // The worker has not taken it yet (it waits for a core): shade
            // the batch here rather than wait for it to be scheduled (the
            // worker finds the order empty).
            let threads = Threads {
                start: self.threads,
                most: self.threads,
            };
            let shaded = catch_unwind(AssertUnwindSafe(|| {
                shade_batch(
                    &job.batch,
                    &mut job.planes,
                    layout,
                    threads,
                    &AtomicBool::new(false),
                    None,
                )
            }));
            return Some((job, shaded.is_err()));
        }
        handoff.waiting.store(true, Ordering::Relaxed);
        let mut done = lock(&handoff.done);
        if pid != std::process::id() {
            // A forked child: it has no worker. The fork handler waited for
            // the batch, so it is done.
            let finished = done.take();
            if finished.is_none() {
                eprintln!("softgl: a batch of triangles was being shaded when the process forked; it is lost");
            }
            return finished;
        }
        while done.is_none() {
            done = handoff.finished.wait(done).unwrap_or_else(|e| e.into_inner());
        }
        done.take()
    }

    /// Shades every binned triangle into `fb` before returning (after the
    /// batch in flight, if any).
    pub fn flush(&mut self, fb: &mut Framebuffer) {
        self.flush_then(fb, None);
    }

    /// [`Self::flush`], calling `done` with each band's rows of the front
    /// buffer once they are final (see [`BandDone`]): every band's, when
    /// this returns true; false when there was nothing to shade and `done`
    /// was not called.
    pub fn flush_presenting(&mut self, fb: &mut Framebuffer, done: BandDone<'_>) -> bool {
        self.flush_then(fb, Some(done))
    }

    /// [`Self::flush`], with `done` for the bands shaded (true if there were).
    fn flush_then(&mut self, fb: &mut Framebuffer, done: Option<BandDone<'_>>) -> bool {
        self.wait(fb);
        self.fragment_serial += 1;
        self.limit = FIRST_TRIANGLES;
        let batch = &mut self.batch;
        if batch.is_empty() && batch.clears.is_empty() {
            // Fragment indices start again (and name other states).
            batch.fragments.clear();
            batch.last_span = None;
            return false;
        }
        let threads = if batch.work >= self.parallel_work {
            self.threads
        } else {
            1
        };
        let layout = Layout::of(fb);
        let mut planes = fb.detach_planes();
        // The planes go back into `fb` even if shading panics.
        let shaded = catch_unwind(AssertUnwindSafe(|| {
            shade_batch(
                batch,
                &mut planes,
                layout,
                Threads {
                    start: threads,
                    most: threads,
                },
                &AtomicBool::new(false),
                done,
            )
        }));
        fb.attach_planes(planes);
        batch.clear();
        if let Err(panic) = shaded {
            resume_unwind(panic);
        }
        true
    }

    /// Forgets the bands (the framebuffer changed size); nothing may be binned.
    pub fn reset(&mut self) {
        debug_assert!(self.batch.is_empty() && self.batch.clears.is_empty() && self.in_flight.is_none());
        self.batch.bands.clear();
        self.spare = None;
        self.fragment_serial += 1;
    }
}

/// One fewer batch outstanding in the process.
fn settle() {
    let mut n = lock(&OUTSTANDING);
    *n = n.saturating_sub(1);
    SETTLED.notify_all();
}

/// The worker: shades the job and hands it back, the planes kept whole even
/// if shading panics.
fn work(handoff: &Handoff, layout: Layout, threads: Threads) {
    let Some(mut job) = lock(&handoff.job).take() else {
        settle();
        return;
    };
    let shaded = catch_unwind(AssertUnwindSafe(|| {
        shade_batch(&job.batch, &mut job.planes, layout, threads, &handoff.waiting, None)
    }));
    *lock(&handoff.done) = Some((job, shaded.is_err()));
    handoff.finished.notify_all();
    settle();
}

/// Clears a band's rows as the batch recorded, then shades its triangles,
/// in the order they were drawn, into its rows.
fn shade_band(job: BandJob<'_>, batch: &Batch, width: usize, double: bool) {
    let Batch {
        triangles,
        pending,
        lines,
        side_planes,
        fragments,
        clears,
        ..
    } = batch;
    let BandJob { rows, list, mut planes } = job;
    for clear in clears {
        clear.apply(width, rows.0, planes.front, planes.back, planes.depth);
    }
    // One span for the band's triangles without side planes (see
    // `TriangleSetup::shade_rows_reusing`).
    let mut plain = Span::default();
    let (y0, y1) = (rows.0 as i32, rows.1 as i32);
    for &i in list {
        if i & LINE != 0 {
            let line = &lines[(i & !LINE) as usize];
            line.shade(rows, &mut planes.targets(line.targets, double, width, rows.0));
            continue;
        }
        let held = (i & PENDING != 0).then(|| &pending[(i & !PENDING) as usize]);
        let fragment = match held {
            Some(tri) => tri.fragment,
            None => triangles[i as usize].fragment,
        };
        let frag = &fragments[fragment as usize];
        let mut t = planes.targets(frag.targets, double, width, rows.0);
        // A pixel or two: no span (the same bytes); a pending one is set
        // up only when it covers a pixel.
        let pixels = FusedPixel::takes(frag);
        match held {
            Some(tri) if pixels && tri.is_small() => tri.shade_small(y0, y1, &mut t, frag),
            // Set up here, by each band it touches (most touch one), and
            // shaded from where it was made (not copied).
            Some(tri) => tri
                .setup()
                .shade_rows_reusing(&mut plain, y0, y1, &mut t, frag, side_planes),
            None => {
                let tri = &triangles[i as usize];
                if pixels && tri.is_small() {
                    tri.shade_small(y0, y1, &mut t, frag);
                } else {
                    tri.shade_rows_reusing(&mut plain, y0, y1, &mut t, frag, side_planes);
                }
            }
        }
    }
}

impl BandPlanes<'_> {
    /// The band's colour buffers `which` names (as `raster::targets`
    /// picks them) and its depth and stencil rows; its first row is `y0`.
    #[inline(always)]
    fn targets(&mut self, which: DrawTargets, double: bool, width: usize, y0: usize) -> Targets<'_> {
        let (color, color2): (&mut [u32], Option<&mut [u32]>) = match which {
            DrawTargets::Back if double => (&mut *self.back, None),
            DrawTargets::FrontAndBack if double => (&mut *self.front, Some(&mut *self.back)),
            _ => (&mut *self.front, None),
        };
        Targets {
            width,
            y0,
            color,
            color2,
            depth: &mut *self.depth,
            stencil: &mut *self.stencil,
        }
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
        let mut planes = fb.detach_planes();
        let bands = band_planes(&mut planes, (3, 5), 2, 3);
        let sizes: Vec<_> = bands
            .iter()
            .map(|b| (b.front.len(), b.back.len(), b.depth.len()))
            .collect();
        // Rows 0–1, 2–3, 4; no back buffer.
        assert_eq!(sizes, vec![(6, 0, 6), (6, 0, 6), (3, 0, 3)]);
    }

    #[test]
    fn a_panicking_worker_hands_the_planes_back() {
        let mut fb = Framebuffer::new(crate::framebuffer::BufferConfig::default());
        fb.resize(4, 4);
        fb.front.fill(7);
        let mut scene = Scene::with_threads(2);
        // A band naming a triangle the batch does not hold: shading it
        // panics on the worker.
        scene.batch.bands = vec![vec![5]];
        (scene.batch.band_height, scene.batch.band_shift) = (4, 2);
        scene.batch.work = u64::MAX / 2;
        scene.submit(&mut fb);
        assert!(scene.in_flight() && fb.front.is_empty());
        scene.wait(&mut fb);
        assert!(!scene.in_flight());
        assert_eq!(fb.front, vec![7; 16], "the planes are back, as they were");
        // The scene goes on working.
        scene.flush(&mut fb);
        assert!(scene.is_empty());
    }

    #[test]
    fn one_worker_shades_every_batch_of_a_scene() {
        let mut fb = Framebuffer::new(crate::framebuffer::BufferConfig::default());
        fb.resize(4, 4);
        let mut scene = Scene::with_threads(2);
        let mut workers = Vec::new();
        for _ in 0..5 {
            scene.batch.work = u64::MAX / 2;
            scene.submit(&mut fb);
            assert!(scene.in_flight() && fb.front.is_empty());
            workers.push(scene.worker.as_ref().map(|w| w.thread.thread().id()));
            scene.wait(&mut fb);
            assert!(!scene.in_flight() && fb.front.len() == 16);
        }
        assert!(workers[0].is_some() && workers.iter().all(|w| *w == workers[0]));
        // Dropping the scene stops and joins its worker.
        drop(scene);
    }

    #[test]
    fn recorded_clears_are_done_by_the_bands_in_order() {
        let mut fb = Framebuffer::new(crate::framebuffer::BufferConfig {
            depth: true,
            ..Default::default()
        });
        // Bands of 32 rows: the rectangle crosses three of them.
        fb.resize(512, 100);
        let rect = Rect {
            x0: 3,
            y0: 20,
            x1: 500,
            y1: 70,
        };
        let color = |value, keep| ColorClear {
            value,
            keep,
            front: true,
            back: false,
        };
        let mut scene = Scene::with_threads(2);
        let first = Clear {
            rect,
            color: Some(color(0x1122_3344, 0)),
            depth: Some(9.0),
        };
        let second = Clear {
            color: Some(color(0xffff_ffff, 0xff00_00ff)),
            depth: None,
            ..first
        };
        let before = (fb.front.clone(), fb.depth.clone());
        assert!(scene.record_clear(first, &fb) && scene.record_clear(second, &fb));
        assert!(
            !scene.is_empty() && (&fb.front, &fb.depth) == (&before.0, &before.1),
            "nothing written yet"
        );
        scene.flush(&mut fb);
        assert!(scene.is_empty());
        for y in 0..100 {
            for x in 0..512 {
                let i = y * 512 + x;
                let inside = rect.contains(x as i64, y as i64);
                let (c, d) = if inside {
                    (0x11ff_ff44, 9.0)
                } else {
                    (before.0[i], before.1[i])
                };
                assert_eq!((fb.front[i], fb.depth[i]), (c, d), "at {x}, {y}");
            }
        }
        // Beyond MAX_CLEARS, a clear is the caller's.
        for _ in 0..MAX_CLEARS {
            assert!(scene.record_clear(first, &fb));
        }
        assert!(!scene.record_clear(first, &fb));
        scene.flush(&mut fb);
    }

    #[test]
    fn thread_count_is_at_least_one() {
        assert_eq!(Scene::with_threads(0).threads(), 1);
        assert_eq!(Scene::with_threads(3).threads(), 3);
        assert!(configured_threads() >= 1);
    }
}
