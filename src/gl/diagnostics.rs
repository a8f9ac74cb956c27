//! The misuse report for course code: with `SOFTGL_DEBUG=1` (which
//! `softgl run --check` sets), softgl notes what a program does that is
//! probably a mistake and, when the process exits, prints a numbered list in
//! words a student understands:
//!
//! * every GL error, with the function that raised it and how often (the
//!   GL keeps only the first until `glGetError` reads it; this counts all);
//! * matrix stacks not back at depth 1 when a frame ends (a glPushMatrix
//!   without its glPopMatrix), and how deep they grew;
//! * drawing with GL_LIGHTING on and no light enabled;
//! * lit vertices whose normals are not unit length after the modelview
//!   (non-unit normals, or a glScale) with GL_NORMALIZE and
//!   GL_RESCALE_NORMAL off;
//! * a glBegin without glEnd when a frame ends;
//! * GL calls made before any context existed (before glutCreateWindow);
//! * GL_DEPTH_TEST on without a depth buffer (no GLUT_DEPTH);
//! * glEnable/glDisable of a client array (glEnableClientState's job);
//! * calls to softgl's stand-ins for what it does not implement yet.
//!
//! A frame ends when GLUT says so (`softglEndFrame`, at each buffer swap or
//! the end of a single-buffered display).
//!
//! Off by default, and then free: every hook first asks [`enabled`], one
//! relaxed atomic load and a branch that always goes the same way.

use std::cell::Cell;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::sync::atomic::{AtomicBool, AtomicU8, Ordering};
use std::sync::{Mutex, MutexGuard};

use glam::{Mat3, Vec3};

use super::context::Context;
use super::error::GlError;
use super::matrix::MatrixMode;
use crate::abi::gl::*;
use crate::abi::types::GLenum;

const UNKNOWN: u8 = 0;
const OFF: u8 = 1;
const ON: u8 = 2;

static MODE: AtomicU8 = AtomicU8::new(UNKNOWN);

/// Set when `SOFTGL_DEBUG` turned the report on, until the C boundary has
/// arranged for [`print_at_exit`] to run when the process exits.
static PRINT_AT_EXIT: AtomicBool = AtomicBool::new(false);

/// Whether the misuse report is on (`SOFTGL_DEBUG` set to anything but
/// empty or 0). Read once; the hooks call this first.
#[inline]
pub fn enabled() -> bool {
    match MODE.load(Ordering::Relaxed) {
        OFF => false,
        ON => true,
        _ => init(),
    }
}

/// Whether the report is known to be off (false while `SOFTGL_DEBUG` has
/// not been read yet): one load and no call, for the entry points' fast
/// path, which leaves the other cases to the full path.
#[inline(always)]
pub fn known_off() -> bool {
    MODE.load(Ordering::Relaxed) == OFF
}

#[cold]
fn init() -> bool {
    let on = std::env::var_os("SOFTGL_DEBUG").is_some_and(|v| !v.is_empty() && v != "0");
    if MODE
        .compare_exchange(UNKNOWN, if on { ON } else { OFF }, Ordering::Relaxed, Ordering::Relaxed)
        .is_ok()
        && on
    {
        PRINT_AT_EXIT.store(true, Ordering::Relaxed);
    }
    MODE.load(Ordering::Relaxed) == ON
}

/// Whether the report still needs [`print_at_exit`] registered (true once,
/// after `SOFTGL_DEBUG` turned it on).
pub fn take_print_at_exit() -> bool {
    PRINT_AT_EXIT.load(Ordering::Relaxed) && PRINT_AT_EXIT.swap(false, Ordering::Relaxed)
}

/// Turns the report on or off for this process (tests).
pub fn set_enabled(on: bool) {
    MODE.store(if on { ON } else { OFF }, Ordering::Relaxed);
}

thread_local! {
    /// The entry point being executed on this thread (set by the boundary
    /// while the report is on), to name the function an error came from.
    static ENTRY: Cell<&'static str> = const { Cell::new("") };
    /// Set while GLUT makes its own GL calls, which are not the program's.
    static QUIET: Cell<bool> = const { Cell::new(false) };
}

/// The boundary calls this as every entry point starts (report on only).
pub fn enter(name: &'static str) {
    ENTRY.with(|e| e.set(name));
}

/// Runs `f` (GLUT's own GL calls) without noting anything it does.
pub fn quietly<R>(f: impl FnOnce() -> R) -> R {
    let before = QUIET.with(|q| q.replace(true));
    let r = f();
    QUIET.with(|q| q.set(before));
    r
}

fn quiet() -> bool {
    QUIET.with(Cell::get)
}

fn entry() -> &'static str {
    ENTRY.with(Cell::get)
}

/// How often something happened, and the frame it first happened in.
#[derive(Clone, Copy, Debug, Default)]
struct Seen {
    count: u64,
    first_frame: u64,
}

impl Seen {
    fn note(&mut self, frame: u64) {
        if self.count == 0 {
            self.first_frame = frame;
        }
        self.count += 1;
    }
}

/// A matrix stack left deeper than 1 at the end of frames.
#[derive(Clone, Copy, Debug, Default)]
struct StackNote {
    frames: u64,
    first_frame: u64,
    first_depth: usize,
    deepest: usize,
    last_frame: u64,
    /// The stack's capacity.
    max: usize,
}

/// Normals of a wrong length under lighting.
#[derive(Clone, Copy, Debug)]
struct NormalNote {
    seen: Seen,
    shortest: f32,
    longest: f32,
    /// The modelview itself scales normals (glScale).
    by_modelview: bool,
    /// The program gave normals that are not unit length.
    given: bool,
}

#[derive(Default)]
struct Notes {
    /// Frames ended so far (frame numbers count from 1).
    frames: u64,
    any_context: bool,
    errors: BTreeMap<(&'static str, GLenum, &'static str), Seen>,
    before_context: BTreeMap<&'static str, u64>,
    /// (feature, the entry point that used it) → calls.
    unimplemented: BTreeMap<(&'static str, &'static str), u64>,
    stacks: [StackNote; 3],
    open_begin: Seen,
    no_light: Seen,
    normals: Option<NormalNote>,
    no_depth_buffer: Seen,
    /// glEnable / glDisable (true / false) of a client array, by array.
    client_array_enables: BTreeMap<(bool, GLenum), u64>,
    /// The normal matrix of the primitive being drawn (set at glBegin).
    normal_matrix: Option<Mat3>,
}

static NOTES: Mutex<Option<Notes>> = Mutex::new(None);

fn notes() -> MutexGuard<'static, Option<Notes>> {
    NOTES.lock().unwrap_or_else(|e| e.into_inner())
}

fn with_notes<R>(f: impl FnOnce(&mut Notes) -> R) -> R {
    let mut guard = notes();
    f(guard.get_or_insert_with(Notes::default))
}

/// Forgets everything noted (tests).
pub fn reset() {
    *notes() = None;
}

// ---- hooks ------------------------------------------------------------------

/// A context was created: calls from now on are not "before a context".
pub fn context_created() {
    with_notes(|n| n.any_context = true);
}

/// A GL call with no current context.
pub fn no_context(name: &'static str) {
    if quiet() {
        return;
    }
    with_notes(|n| {
        if !n.any_context {
            *n.before_context.entry(name).or_default() += 1;
        }
    });
}

/// A GL error raised by the entry point running now.
pub fn gl_error(ctx: &Context, e: GlError) {
    if quiet() {
        return;
    }
    let name = entry();
    let detail = if ctx.in_begin_end() && name != "glBegin" && name != "glEnd" {
        "inside"
    } else if matches!(e, GlError::StackOverflow | GlError::StackUnderflow) {
        match ctx.state().matrices.mode {
            MatrixMode::Modelview => "modelview",
            MatrixMode::Projection => "projection",
            MatrixMode::Texture => "texture",
        }
    } else {
        ""
    };
    with_notes(|n| {
        let frame = n.frames + 1;
        n.errors.entry((name, e.code(), detail)).or_default().note(frame);
    });
}

/// A stand-in for something not implemented yet was called: counted for the
/// report (when on), and named in `SOFTGL_UNIMPLEMENTED_FILE` (when set).
/// `name` is a function (`glAccum`), an enum (`GL_TEXTURE_2D`) or a feature
/// in words (`evaluators`).
pub fn unimplemented(name: &'static str) {
    if quiet() {
        return;
    }
    unimplemented_file::note(name);
    if enabled() {
        with_notes(|n| *n.unimplemented.entry((name, entry())).or_default() += 1);
    }
}

/// `SOFTGL_UNIMPLEMENTED_FILE=PATH`: every unimplemented feature the program
/// uses is appended to PATH, one name a line, once per process (as it
/// happens, so a crash later loses nothing). `softgl run --strict` reads it.
mod unimplemented_file {
    use std::collections::BTreeSet;
    use std::io::Write as _;
    use std::sync::{Mutex, OnceLock};

    static PATH: OnceLock<Option<std::path::PathBuf>> = OnceLock::new();
    static WRITTEN: Mutex<BTreeSet<&'static str>> = Mutex::new(BTreeSet::new());

    pub fn note(name: &'static str) {
        let path = PATH.get_or_init(|| {
            std::env::var_os("SOFTGL_UNIMPLEMENTED_FILE")
                .filter(|p| !p.is_empty())
                .map(Into::into)
        });
        let Some(path) = path else { return };
        let mut written = WRITTEN.lock().unwrap_or_else(|e| e.into_inner());
        if !written.insert(name) {
            return;
        }
        let file = std::fs::OpenOptions::new().create(true).append(true).open(path);
        if let Ok(mut file) = file {
            let _ = writeln!(file, "{name}");
        }
    }
}

/// `glEnable(GL_VERTEX_ARRAY)` and the like: accepted, but a mistake.
pub fn client_array_enable(cap: GLenum, on: bool) {
    if quiet() {
        return;
    }
    with_notes(|n| *n.client_array_enables.entry((on, cap)).or_default() += 1);
}

/// The name of a client array capability.
fn client_array_name(cap: GLenum) -> &'static str {
    match cap {
        GL_VERTEX_ARRAY => "GL_VERTEX_ARRAY",
        GL_NORMAL_ARRAY => "GL_NORMAL_ARRAY",
        GL_COLOR_ARRAY => "GL_COLOR_ARRAY",
        GL_INDEX_ARRAY => "GL_INDEX_ARRAY",
        GL_TEXTURE_COORD_ARRAY => "GL_TEXTURE_COORD_ARRAY",
        GL_EDGE_FLAG_ARRAY => "GL_EDGE_FLAG_ARRAY",
        _ => "a client array",
    }
}

/// The normal matrix's (inverse transpose of the modelview) effect on
/// lengths, when the lighting uses unnormalised normals.
fn unnormalised_normal_matrix(ctx: &Context) -> Option<Mat3> {
    let l = &ctx.state().lighting;
    if !l.enabled || l.normalize || l.rescale_normal {
        return None;
    }
    let mv = Mat3::from_mat4(*ctx.state().matrices.modelview.top());
    Some(mv.inverse().transpose())
}

/// A primitive starts (glBegin, glRect): checks the state it is drawn with.
pub fn on_begin(ctx: &Context) {
    let s = ctx.state();
    let no_light = s.lighting.enabled && !s.lighting.lights.iter().any(|l| l.enabled);
    let no_depth = s.depth.test && !ctx.framebuffer().config.depth;
    let nm = unnormalised_normal_matrix(ctx);
    with_notes(|n| {
        let frame = n.frames + 1;
        if no_light {
            n.no_light.note(frame);
        }
        if no_depth {
            n.no_depth_buffer.note(frame);
        }
        n.normal_matrix = nm;
    });
}

/// A vertex (between glBegin and glEnd): checks the current normal's
/// length after the modelview when lighting uses it as it is.
pub fn on_vertex(ctx: &Context) {
    if !ctx.in_begin_end() {
        return;
    }
    let given = ctx.current.normal;
    with_notes(|n| {
        let Some(nm) = n.normal_matrix else { return };
        let len = (nm * given).length();
        if !len.is_finite() || (len - 1.0).abs() <= 1e-3 {
            return;
        }
        let frame = n.frames + 1;
        let by_modelview = ((nm * Vec3::X).length() - 1.0).abs() > 1e-3
            || ((nm * Vec3::Y).length() - 1.0).abs() > 1e-3
            || ((nm * Vec3::Z).length() - 1.0).abs() > 1e-3;
        let given_bad = (given.length() - 1.0).abs() > 1e-3;
        let note = n.normals.get_or_insert(NormalNote {
            seen: Seen::default(),
            shortest: len,
            longest: len,
            by_modelview: false,
            given: false,
        });
        note.seen.note(frame);
        note.shortest = note.shortest.min(len);
        note.longest = note.longest.max(len);
        note.by_modelview |= by_modelview;
        note.given |= given_bad;
    });
}

/// GLUT ended a frame (a swap, or the end of a single-buffered display).
pub fn frame_ended(ctx: &Context) {
    let m = &ctx.state().matrices;
    let stacks = [MatrixMode::Modelview, MatrixMode::Projection, MatrixMode::Texture].map(|s| m.stack(s));
    let depths = stacks.map(|s| (s.depth(), s.max_depth()));
    let open = ctx.in_begin_end();
    with_notes(|n| {
        n.frames += 1;
        let frame = n.frames;
        for (note, (depth, max)) in n.stacks.iter_mut().zip(depths) {
            note.max = max;
            if depth > 1 {
                if note.frames == 0 {
                    note.first_frame = frame;
                    note.first_depth = depth;
                }
                note.frames += 1;
                note.deepest = note.deepest.max(depth);
                note.last_frame = frame;
            }
        }
        if open {
            n.open_begin.note(frame);
        }
    });
}

// ---- the report -------------------------------------------------------------

fn times(n: u64) -> String {
    if n == 1 { "once".into() } else { format!("{n} times") }
}

fn shapes(n: u64) -> String {
    if n == 1 {
        "1 shape".into()
    } else {
        format!("{n} shapes")
    }
}

fn error_words(code: GLenum, name: &str, detail: &str) -> String {
    match (code, detail) {
        (_, "inside") => format!(
            "{name} was called between glBegin and glEnd, where only glVertex, glColor, glNormal, \
             glTexCoord, glMaterial and glEdgeFlag are allowed (GL_INVALID_OPERATION)"
        ),
        (GL_STACK_OVERFLOW, stack) => format!(
            "{name} found the {stack} matrix stack full (GL_STACK_OVERFLOW): more glPushMatrix \
             than glPopMatrix calls"
        ),
        (GL_STACK_UNDERFLOW, stack) => format!(
            "{name} found the {stack} matrix stack empty (GL_STACK_UNDERFLOW): more glPopMatrix \
             than glPushMatrix calls"
        ),
        (GL_INVALID_ENUM, _) => {
            format!("{name} was given a GL_ constant it does not accept (GL_INVALID_ENUM)")
        }
        (GL_INVALID_VALUE, _) => format!("{name} was given a number out of its range (GL_INVALID_VALUE)"),
        (GL_INVALID_OPERATION, _) => {
            format!("{name} was called where it is not allowed (GL_INVALID_OPERATION)")
        }
        (GL_OUT_OF_MEMORY, _) => format!("{name} ran out of memory (GL_OUT_OF_MEMORY)"),
        _ => format!("{name} raised GL error 0x{code:04x}"),
    }
}

/// ", first in frame N" (nothing for programs without frames).
fn in_frame(frame: u64, frames: u64) -> String {
    if frames == 0 {
        String::new()
    } else {
        format!(", first in frame {frame}")
    }
}

/// The report, or `None` when nothing was noted.
pub fn report() -> Option<String> {
    let guard = notes();
    let n = guard.as_ref()?;
    let mut items: Vec<String> = Vec::new();
    let frames = n.frames;
    for (&(name, code, detail), seen) in &n.errors {
        items.push(format!(
            "{}. It happened {}{}; each time the GL ignored the call (glGetError() would have said so).",
            error_words(code, name, detail),
            times(seen.count),
            in_frame(seen.first_frame, frames)
        ));
    }
    for (i, s) in n.stacks.iter().enumerate() {
        if s.frames == 0 {
            continue;
        }
        let stack = ["modelview", "projection", "texture"][i];
        let mut t = format!(
            "Frame {} ended with the {stack} matrix stack {} deep; it should be back at 1: a \
             glPushMatrix has no matching glPopMatrix.",
            s.first_frame, s.first_depth
        );
        if s.deepest > s.first_depth {
            let _ = write!(
                t,
                " It kept growing, to {} by frame {}; at {} glPushMatrix fails.",
                s.deepest, s.last_frame, s.max
            );
        }
        items.push(t);
    }
    if n.open_begin.count > 0 {
        items.push(format!(
            "A glBegin had no glEnd when frame {} ended ({}): the shape was never finished, and GL \
             calls after it fail until glEnd.",
            n.open_begin.first_frame,
            times(n.open_begin.count)
        ));
    }
    if n.no_light.count > 0 {
        items.push(format!(
            "GL_LIGHTING was on while drawing ({}{}) but no light was enabled: lit objects show only \
             their emission and the ambient light, so they look dark and flat. Enable one with \
             glEnable(GL_LIGHT0).",
            shapes(n.no_light.count),
            in_frame(n.no_light.first_frame, frames)
        ));
    }
    if let Some(nn) = &n.normals {
        let cause = match (nn.by_modelview, nn.given) {
            (true, true) => "the modelview scales them (glScale) and some normals given are not unit length",
            (true, false) => "the modelview matrix scales them (glScale)",
            _ => "the normals given with glNormal are not unit length",
        };
        let range = if (nn.longest - nn.shortest).abs() < 1e-3 {
            format!("{:.3}", nn.shortest)
        } else {
            format!("{:.3} to {:.3}", nn.shortest, nn.longest)
        };
        items.push(format!(
            "With lighting on, normals had length {range} instead of 1 ({} vertices{}): {cause}, and \
             GL_NORMALIZE and GL_RESCALE_NORMAL are off, so the shading is too dark or too bright. \
             Add glEnable(GL_NORMALIZE).",
            nn.seen.count,
            in_frame(nn.seen.first_frame, frames)
        ));
    }
    if n.no_depth_buffer.count > 0 {
        items.push(format!(
            "GL_DEPTH_TEST was on while drawing ({}{}), but the window has no depth buffer: hidden \
             surfaces are not removed. Ask for one: glutInitDisplayMode(... | GLUT_DEPTH).",
            shapes(n.no_depth_buffer.count),
            in_frame(n.no_depth_buffer.first_frame, frames)
        ));
    }
    for (&(on, cap), count) in &n.client_array_enables {
        let (call, right) = if on {
            ("glEnable", "glEnableClientState")
        } else {
            ("glDisable", "glDisableClientState")
        };
        let array = client_array_name(cap);
        items.push(format!(
            "{call}({array}) was called ({}): {array} is a client-side array, switched with \
             {right}({array}). softgl, like most drivers, takes it as that, but by the OpenGL spec it \
             is an error (GL_INVALID_ENUM) and another OpenGL may ignore it.",
            times(*count)
        ));
    }
    for (name, count) in &n.before_context {
        items.push(format!(
            "{name} was called before any window or GL context existed ({}): it did nothing. Make GL \
             calls after glutCreateWindow (in an init function called after it, or in display).",
            times(*count)
        ));
    }
    let mistakes = items.len();
    for (&(name, entry), &count) in &n.unimplemented {
        items.push(unimplemented_words(name, entry, count));
    }
    if items.is_empty() {
        return None;
    }
    let missing = items.len() - mistakes;
    let things = |n: usize| {
        if n == 1 {
            "1 thing".to_string()
        } else {
            format!("{n} things")
        }
    };
    let mut out = match (mistakes, missing) {
        (m, 0) => format!(
            "softgl --check: {} in this program {} probably a mistake:\n",
            things(m),
            if m == 1 { "is" } else { "are" }
        ),
        (0, u) => format!(
            "softgl --check: nothing in this program looks like a mistake, but it uses {} softgl does not implement yet:\n",
            things(u)
        ),
        (m, u) => format!(
            "softgl --check: {} in this program {} probably a mistake, and it uses {} softgl does not implement yet:\n",
            things(m),
            if m == 1 { "is" } else { "are" },
            things(u)
        ),
    };
    for (i, item) in items.iter().enumerate() {
        if i == 0 && mistakes > 0 {
            out.push_str("\nYour program's mistakes (with any OpenGL):\n");
        }
        if i == mistakes {
            out.push_str(
                "\nWhat softgl does not implement yet (not mistakes of your program; a full OpenGL would draw them):\n",
            );
        }
        let _ = writeln!(out, "\n{:>2}. {}", i + 1, wrap(item, 76, 4));
    }
    Some(out)
}

/// One unimplemented feature in words: a function, an enum (and the entry
/// point it was given to), or a feature named in words.
fn unimplemented_words(name: &str, entry: &str, count: u64) -> String {
    let calls = if count == 1 {
        "1 call".to_string()
    } else {
        format!("{count} calls")
    };
    let ignored = "was ignored, so the picture may differ from what a full OpenGL draws.";
    if name.starts_with("GL_") {
        let given = if entry.is_empty() {
            String::new()
        } else {
            format!("given to {entry}, ")
        };
        format!("{name} is an enum softgl does not implement yet ({given}{calls}); it {ignored}")
    } else if name.starts_with("gl") || name.starts_with("OSMesa") {
        format!("{name} is a function softgl does not implement yet ({calls}); each call {ignored}")
    } else {
        let by = if entry.is_empty() {
            String::new()
        } else {
            format!(", by {entry}")
        };
        format!("{name}: softgl does not implement this yet (used in {calls}{by}); it {ignored}")
    }
}

/// Wraps `text` at `width` columns, indenting continuation lines.
fn wrap(text: &str, width: usize, indent: usize) -> String {
    let mut out = String::new();
    let mut col = indent;
    for word in text.split_whitespace() {
        if col > indent && col + 1 + word.len() > width {
            out.push('\n');
            out.push_str(&" ".repeat(indent));
            col = indent;
        } else if col > indent {
            out.push(' ');
            col += 1;
        }
        out.push_str(word);
        col += word.len();
    }
    out
}

/// Prints the report (an `atexit` handler).
pub extern "C" fn print_at_exit() {
    let _ = std::panic::catch_unwind(|| {
        let text = report().unwrap_or_else(|| "softgl --check: nothing in this program looks like a mistake.\n".into());
        eprint!("\n{text}");
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapping_keeps_words_and_indents() {
        let w = wrap("aaa bbb ccc ddd", 12, 2);
        assert_eq!(w, "aaa bbb\n  ccc ddd");
    }

    #[test]
    fn times_reads_naturally() {
        assert_eq!(times(1), "once");
        assert_eq!(times(3), "3 times");
    }
}
