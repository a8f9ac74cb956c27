//! The one path every export takes into softgl: find the calling thread's
//! current context, keep panics from unwinding into C, and turn misuse
//! (no context, re-entry, a call illegal between `glBegin` and `glEnd`) into
//! the GL's answer instead of a crash.

use std::cell::Cell;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicPtr, AtomicUsize, Ordering};
use std::thread::{self, ThreadId};

use super::osmesa::osmesa_context as OsMesaContext;

use crate::gl::lists::{Compiled, attribute_or_record, run_or_record};
use crate::gl::{Context, GlError, GlResult, diagnostics};

/// The calling thread's current context, and whether a call is inside
/// softgl right now: a re-entrant call, which would alias the context, is
/// refused instead. One thread-local with no destructor, so an entry point
/// looks it up once and cheaply.
struct CurrentSlot {
    context: Cell<*mut OsMesaContext>,
    busy: AtomicBool,
}

/// Releases the thread's current context in the registry when the thread
/// ends, so another thread can make it current (a separate thread-local:
/// having a destructor makes every access dearer). The slot itself keeps the
/// context: the main thread's thread-local destructors run before the C
/// program's `atexit` handlers, which may still draw.
struct ReleaseAtExit;

impl Drop for ReleaseAtExit {
    fn drop(&mut self) {
        let p = CURRENT.with(|c| c.context.get());
        if !p.is_null() {
            release_in_registry(p);
        }
        fast::release();
    }
}

thread_local! {
    static CURRENT: CurrentSlot = const { CurrentSlot { context: Cell::new(ptr::null_mut()), busy: AtomicBool::new(false) } };
    static RELEASE_AT_EXIT: ReleaseAtExit = const { ReleaseAtExit };
}

/// A live context and the thread it is current on.
struct Registered {
    addr: usize,
    current_on: Option<ThreadId>,
}

/// Every context created and not yet destroyed.
static CONTEXTS: Mutex<Vec<Registered>> = Mutex::new(Vec::new());

fn registry() -> std::sync::MutexGuard<'static, Vec<Registered>> {
    CONTEXTS.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

pub fn register(ctx: *mut OsMesaContext) {
    wait_for_batches_before_fork();
    registry().push(Registered {
        addr: ctx as usize,
        current_on: None,
    });
}

/// A context shades batches of triangles on a worker thread, with its
/// framebuffer's planes (see `pipeline::raster::scene`). A child of `fork`
/// has only the forking thread, so before the host forks, the batches in
/// flight are waited for: the child's contexts then hold their planes.
fn wait_for_batches_before_fork() {
    static REGISTERED: std::sync::Once = std::sync::Once::new();
    extern "C" fn prepare() {
        // Nothing may unwind out of a fork handler.
        let _ = catch_unwind(crate::pipeline::raster::scene::wait_for_all_batches);
    }
    REGISTERED.call_once(|| {
        // SAFETY: registers a function of this library taking nothing, run
        // before fork in the forking thread (the library stays mapped).
        unsafe {
            libc::pthread_atfork(Some(prepare), None, None);
        }
    });
}

/// Whether `ctx` is a live context handle.
pub fn is_registered(ctx: *mut OsMesaContext) -> bool {
    registry().iter().any(|r| r.addr == ctx as usize)
}

/// Why a context cannot be destroyed or made current.
#[derive(Debug, PartialEq, Eq)]
pub enum HandleError {
    Unknown,
    CurrentElsewhere,
}

/// Removes `ctx` from the registry before it is freed; it must not be
/// current on another thread.
pub fn unregister(ctx: *mut OsMesaContext) -> Result<(), HandleError> {
    let me = thread::current().id();
    let mut reg = registry();
    let i = reg
        .iter()
        .position(|r| r.addr == ctx as usize)
        .ok_or(HandleError::Unknown)?;
    if reg[i].current_on.is_some_and(|t| t != me) {
        return Err(HandleError::CurrentElsewhere);
    }
    reg.remove(i);
    drop(reg);
    CURRENT.with(|c| {
        if c.context.get() == ctx {
            c.context.set(ptr::null_mut());
            fast::mirror(ptr::null_mut());
        }
    });
    Ok(())
}

fn release_in_registry(ctx: *mut OsMesaContext) {
    if let Some(r) = registry().iter_mut().find(|r| r.addr == ctx as usize) {
        r.current_on = None;
    }
}

/// Makes `ctx` (or nothing, for null) current on this thread. A context
/// can be current on one thread at a time.
pub fn set_current(ctx: *mut OsMesaContext) -> Result<(), HandleError> {
    let me = thread::current().id();
    let old = CURRENT.with(|c| c.context.get());
    if !ctx.is_null() {
        let mut reg = registry();
        let r = reg
            .iter_mut()
            .find(|r| r.addr == ctx as usize)
            .ok_or(HandleError::Unknown)?;
        if r.current_on.is_some_and(|t| t != me) {
            return Err(HandleError::CurrentElsewhere);
        }
        r.current_on = Some(me);
    }
    if !old.is_null() && old != ctx {
        release_in_registry(old);
    }
    CURRENT.with(|c| c.context.set(ctx));
    // Registers the release at thread exit (the first time only; not
    // possible once the thread's destructors are running, when there is
    // nothing left to release). The fast slot is only for a thread whose
    // exit will release it.
    if RELEASE_AT_EXIT.try_with(|_| ()).is_ok() && !CURRENT.with(|c| c.busy.load(Ordering::Relaxed)) {
        fast::mirror(ctx);
    }
    Ok(())
}

/// The current context's handle (null when none).
pub fn current_handle() -> *mut OsMesaContext {
    CURRENT.with(|c| c.context.get())
}

/// Runs `f` on the calling thread's current context; returns `default`
/// when there is none, when called re-entrantly, or when `f` panics.
/// Always inlined, so that a per-vertex entry point's arguments reach `f`
/// in registers (through a call they were stored and read back at once).
///
/// The primitives the context holds in its vertex batch after their
/// `glEnd` are drawn first: any command may depend on them or change what
/// they are drawn with (only `glBegin`, `glEnd` and the per-vertex
/// attributes keep them, through [`with_current_holding`]).
#[inline(always)]
pub fn with_current<R>(name: &'static str, default: R, f: impl FnOnce(&mut OsMesaContext) -> R) -> R {
    with_current_holding(name, default, |os| {
        os.gl.end_held_primitives();
        f(os)
    })
}

/// [`with_current`] leaving the held primitives held.
#[inline(always)]
fn with_current_holding<R>(name: &'static str, default: R, f: impl FnOnce(&mut OsMesaContext) -> R) -> R {
    if let Some((p, busy)) = fast::lookup() {
        return enter::<true, R>(name, p, busy, default, f);
    }
    with_thread_local(name, default, f)
}

/// [`with_current`] for a thread that does not own the fast slot: out of
/// line, so that the entry points' fast path keeps its arguments in
/// registers (for this path they were stored to the stack up front).
#[cold]
#[inline(never)]
fn with_thread_local<R>(name: &'static str, default: R, f: impl FnOnce(&mut OsMesaContext) -> R) -> R {
    CURRENT.with(|slot| enter::<false, R>(name, slot.context.get(), &slot.busy, default, f))
}

/// [`with_current`] once the context `p` (null when none) and the thread's
/// re-entry flag are found (`FAST`: those of the fast slot, whose quick
/// context, see [`quick`], is withdrawn during the call and found again
/// after it).
#[inline(always)]
fn enter<const FAST: bool, R>(
    name: &'static str,
    p: *mut OsMesaContext,
    busy: &AtomicBool,
    default: R,
    f: impl FnOnce(&mut OsMesaContext) -> R,
) -> R {
    if diagnostics::enabled() {
        report_entry(name, p.is_null());
    }
    // The flag is only ever touched by this thread (it is this thread's
    // slot, or the fast slot this thread owns): relaxed is enough.
    if p.is_null() || busy.load(Ordering::Relaxed) {
        return default;
    }
    busy.store(true, Ordering::Relaxed);
    if FAST {
        fast::withdraw_quick();
    }
    // SAFETY: `p` came from Box::into_raw in OSMesaCreateContext* and is
    // registered as current on this thread, so no other thread uses it and
    // OSMesaDestroyContext clears it from this thread (and from the fast
    // slot) before freeing it; the busy flag makes this the only reference
    // for the duration of `f`.
    let ctx = unsafe { &mut *p };
    let result = catch_unwind(AssertUnwindSafe(|| f(ctx)));
    busy.store(false, Ordering::Relaxed);
    if FAST {
        fast::refresh_quick();
    }
    match result {
        Ok(r) => r,
        Err(_) => {
            internal_error(name);
            default
        }
    }
}

/// Says that a panic was contained in `name`. Out of line, with the name
/// by value: formatted in place, the name was stored to the stack at every
/// call of every entry point, for this path. Writing to a closed stderr is
/// ignored (`eprintln!` would panic, here outside the guard).
#[cold]
#[inline(never)]
fn internal_error(name: &'static str) {
    use std::io::Write;
    let _ = writeln!(
        std::io::stderr(),
        "softgl: internal error in {name}; the call was ignored"
    );
}

/// What the misuse report notes as an entry point starts, out of line: the
/// report is off in the common case, and inlined, its calls made every
/// entry point keep its arguments on the stack.
#[cold]
#[inline(never)]
fn report_entry(name: &'static str, no_context: bool) {
    if report_on() {
        diagnostics::enter(name);
        if no_context {
            diagnostics::no_context(name);
        }
    }
}

/// The current context of one thread kept outside thread-local storage.
///
/// In a shared library every thread-local access is a call into the
/// dynamic loader (`__tls_get_addr`), which was a sixth of the time of a
/// `glVertex`. The first thread to make a context current owns this slot
/// until it exits; it recognises itself by its thread pointer (one
/// register read), and finds its context and re-entry flag in statics.
/// Other threads take the thread-local path. While a thread owns the slot,
/// the slot's context equals that thread's [`CurrentSlot::context`] and
/// only that thread writes the slot's context and its re-entry flag, so
/// their loads and stores need no ordering beyond this thread's own
/// program order.
mod fast {
    use super::*;

    /// The slot, in one static: an entry point finds its address once (in
    /// a shared library through one global-offset-table load, not three).
    struct Slot {
        /// The owner's thread pointer; 0 while no thread owns the slot.
        owner: AtomicUsize,
        context: AtomicPtr<OsMesaContext>,
        busy: AtomicBool,
        /// The context again while the per-vertex commands may take their
        /// fast path on it (see [`super::quick`]), else null: set only at
        /// the end of a call through the slot ([`refresh_quick`]), when
        /// no call is in progress, the report is known to be off and no
        /// list is being compiled; cleared as a call starts and whenever
        /// the context changes. (`diagnostics::set_enabled`, for tests,
        /// applies to the per-vertex commands from the next other call.)
        quick: AtomicPtr<OsMesaContext>,
    }

    static SLOT: Slot = Slot {
        owner: AtomicUsize::new(0),
        context: AtomicPtr::new(ptr::null_mut()),
        busy: AtomicBool::new(false),
        quick: AtomicPtr::new(ptr::null_mut()),
    };

    /// The calling thread's thread pointer: distinct for every live thread,
    /// 0 where softgl does not know how to read it (no fast slot then).
    #[inline(always)]
    fn thread_pointer() -> usize {
        #[cfg(all(target_arch = "x86_64", target_os = "linux"))]
        {
            let tp: usize;
            // SAFETY: on x86-64 Linux the fs base is the thread pointer, and
            // the ELF TLS ABI (variant II) puts the thread pointer itself in
            // the first word it points at: one always-mapped word of this
            // thread's control block is read, nothing is written.
            unsafe {
                std::arch::asm!("mov {}, qword ptr fs:[0]", out(reg) tp, options(nostack, readonly, preserves_flags, pure));
            }
            tp
        }
        #[cfg(all(target_arch = "aarch64", target_os = "linux"))]
        {
            let tp: usize;
            // SAFETY: reads this thread's thread-pointer register; no memory
            // is touched.
            unsafe {
                std::arch::asm!("mrs {}, tpidr_el0", out(reg) tp, options(nostack, nomem, preserves_flags, pure));
            }
            tp
        }
        #[cfg(not(all(any(target_arch = "x86_64", target_arch = "aarch64"), target_os = "linux")))]
        {
            0
        }
    }

    /// The owner's context and re-entry flag, when the calling thread owns
    /// the slot.
    #[inline(always)]
    pub fn lookup() -> Option<(*mut OsMesaContext, &'static AtomicBool)> {
        let me = thread_pointer();
        // Only this thread stores its own pointer into the owner, so reading it
        // back means this thread owns the slot.
        (me != 0 && SLOT.owner.load(Ordering::Relaxed) == me)
            .then(|| (SLOT.context.load(Ordering::Relaxed), &SLOT.busy))
    }

    /// The quick context, when the calling thread owns the slot. Without
    /// [`lookup`]'s test of the thread pointer: where it is not known (0),
    /// this finds the slot's quick context only while no thread owns the
    /// slot, when it is null.
    #[inline(always)]
    pub fn quick_context() -> Option<*mut OsMesaContext> {
        if SLOT.owner.load(Ordering::Relaxed) != thread_pointer() {
            return None;
        }
        let p = SLOT.quick.load(Ordering::Relaxed);
        (!p.is_null()).then_some(p)
    }

    /// Clears the quick context (a call through the slot begins).
    #[inline(always)]
    pub fn withdraw_quick() {
        SLOT.quick.store(ptr::null_mut(), Ordering::Relaxed);
    }

    /// Sets the quick context when the per-vertex commands may take their
    /// fast path on the slot's context, once a call through the slot has
    /// ended (only the owner calls through the slot).
    #[inline(always)]
    pub fn refresh_quick() {
        let p = SLOT.context.load(Ordering::Relaxed);
        // SAFETY: a non-null slot context is the owner's (this thread's)
        // current context, live until it is released, which nulls the slot;
        // no call is in progress, so nothing else refers to it.
        let quick = !p.is_null() && diagnostics::known_off() && unsafe { (*p).gl.lists().compiling().is_none() };
        SLOT.quick
            .store(if quick { p } else { ptr::null_mut() }, Ordering::Relaxed);
    }

    /// Called when the calling thread's current context becomes `ctx`:
    /// keeps the slot equal to it when this thread owns the slot, and
    /// takes the slot for a context when no thread owns it.
    pub fn mirror(ctx: *mut OsMesaContext) {
        let me = thread_pointer();
        if me == 0 {
            return;
        }
        let owner = SLOT.owner.load(Ordering::Acquire);
        if owner == me {
            SLOT.quick.store(ptr::null_mut(), Ordering::Relaxed);
            SLOT.context.store(ctx, Ordering::Relaxed);
        } else if owner == 0
            && !ctx.is_null()
            && SLOT
                .owner
                .compare_exchange(0, me, Ordering::AcqRel, Ordering::Acquire)
                .is_ok()
        {
            SLOT.quick.store(ptr::null_mut(), Ordering::Relaxed);
            SLOT.context.store(ctx, Ordering::Relaxed);
            SLOT.busy.store(false, Ordering::Relaxed);
            forget_in_forked_children();
        }
    }

    /// Gives the slot up when its owner's thread ends, so that a later
    /// thread with the same thread pointer does not find this context.
    pub fn release() {
        let me = thread_pointer();
        if me != 0 && SLOT.owner.load(Ordering::Relaxed) == me {
            SLOT.quick.store(ptr::null_mut(), Ordering::Relaxed);
            SLOT.context.store(ptr::null_mut(), Ordering::Relaxed);
            SLOT.owner.store(0, Ordering::Release);
        }
    }

    /// A child of `fork` has only the forking thread: when another thread
    /// owned the slot, its thread pointer may be reused by the child's
    /// next thread, so the child drops the slot.
    fn forget_in_forked_children() {
        static REGISTERED: std::sync::Once = std::sync::Once::new();
        extern "C" fn in_child() {
            let me = thread_pointer();
            if SLOT.owner.load(Ordering::Relaxed) != me {
                SLOT.quick.store(ptr::null_mut(), Ordering::Relaxed);
                SLOT.context.store(ptr::null_mut(), Ordering::Relaxed);
                SLOT.owner.store(0, Ordering::Release);
            }
        }
        REGISTERED.call_once(|| {
            // SAFETY: registers a function of this library taking nothing, run
            // in the child after fork (the library stays mapped).
            unsafe {
                libc::pthread_atfork(None, None, Some(in_child));
            }
        });
    }
}

/// Runs `f` with panics contained (for entry points that need no context).
pub fn contained<R>(name: &'static str, default: R, f: impl FnOnce() -> R) -> R {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(_) => {
            internal_error(name);
            default
        }
    }
}

/// Runs a GL command, or records it while a display list is compiling
/// (which the GL decides: [`run_or_record`]).
fn compilable<F>(name: &'static str, anywhere: bool, f: F)
where
    F: Fn(&mut Context) -> GlResult + Send + Sync + 'static,
{
    with_current(name, (), |os| run_or_record(&mut os.gl, name, anywhere, f))
}

/// A per-vertex command (`glVertex`, `glColor`, `glNormal`, `glTexCoord`):
/// legal anywhere, no errors of its own, compiled inline into a display
/// list ([`attribute_or_record`]). `immediate` is what the GL does with
/// `c()`, as a closure of its own so that each entry point's immediate path
/// is direct code.
///
/// Compiling is tested here and its work is out of line: inlined, the
/// building of the recorded command (an allocation) made the panic guard's
/// body too big to be inlined into `glVertex`, which then called it.
#[inline(always)]
pub fn attribute(name: &'static str, c: impl FnOnce() -> Compiled, immediate: impl FnOnce(&mut Context)) {
    // A current attribute is copied into the batch at each vertex: it
    // changes nothing the held primitives are drawn with.
    with_current_holding(name, (), |os| {
        let ctx = &mut os.gl;
        if ctx.lists().compiling().is_none() {
            immediate(ctx);
        } else {
            record_attribute(ctx, c, immediate);
        }
    })
}

/// The fast path of a per-vertex command: runs `f` on the context when
/// the calling thread owns the fast slot and its quick context is set (a
/// context is current, no call into softgl is in progress, the misuse
/// report is off and no display list is being compiled: one load tells);
/// false when it did not, or when `f` says it did nothing (the command then
/// takes its full path, [`attribute`]).
///
/// Neither the re-entry flag nor the panic guard is set up: `f` must only
/// store into the context, call nothing (so nothing can re-enter while it
/// runs) and be unable to panic (every index bounded by a mask or a checked
/// `get`, no arithmetic that can overflow). The guard was most of the cost:
/// the body behind it was not inlined (a call, and the arguments stored to
/// the stack and read back). `f` is a function, always inlined, with its
/// argument `a`: a closure here is one function shared by every entry
/// point that inlines its command's helper, too big to be inlined into
/// them (a call again).
#[inline(always)]
pub fn quick<A>(a: A, f: fn(&mut Context, A) -> bool) -> bool {
    let Some(p) = fast::quick_context() else {
        return false;
    };
    // SAFETY: the quick context is this thread's current context (the fast
    // slot this thread owns) while no call is in progress on this thread,
    // so no other reference to it exists; `f` makes no call that could take
    // one.
    let ctx = unsafe { &mut (*p).gl };
    f(ctx, a)
}

/// [`attribute`] while a display list is being compiled.
#[cold]
#[inline(never)]
fn record_attribute(ctx: &mut Context, c: impl FnOnce() -> Compiled, immediate: impl FnOnce(&mut Context)) {
    attribute_or_record(ctx, c, immediate);
}

/// `glBegin` or `glEnd`: `immediate` when called by the program (which
/// may hold or continue the primitives held in the vertex batch), `f`
/// recorded (and run, under `GL_COMPILE_AND_EXECUTE`) while a list is being
/// compiled, like [`command_anywhere`].
pub fn primitive_edge<F>(name: &'static str, immediate: impl FnOnce(&mut Context) -> GlResult, f: F)
where
    F: Fn(&mut Context) -> GlResult + Send + Sync + 'static,
{
    with_current_holding(name, (), |os| {
        let ctx = &mut os.gl;
        if ctx.lists().compiling().is_none() {
            if let Err(e) = immediate(ctx) {
                ctx.record_error(e);
            }
        } else {
            ctx.end_held_primitives();
            run_or_record(ctx, name, true, f);
        }
    })
}

/// A GL command that is illegal between `glBegin` and `glEnd` (most are):
/// there it raises `GL_INVALID_OPERATION`; its own errors are recorded.
/// Compiled into a display list while one is being defined.
pub fn command<F>(name: &'static str, f: F)
where
    F: Fn(&mut Context) -> GlResult + Send + Sync + 'static,
{
    compilable(name, false, f);
}

/// A GL command allowed between `glBegin` and `glEnd`; compiled like
/// [`command`].
pub fn command_anywhere<F>(name: &'static str, f: F)
where
    F: Fn(&mut Context) -> GlResult + Send + Sync + 'static,
{
    compilable(name, true, f);
}

/// A command the spec executes at once even while a list is compiling
/// (client state, pixel storage, reading pixels, list management).
pub fn command_immediate(name: &'static str, f: impl FnOnce(&mut Context) -> GlResult) {
    with_current(name, (), |os| {
        let ctx = &mut os.gl;
        let r = if ctx.in_begin_end() {
            Err(GlError::InvalidOperation)
        } else {
            f(ctx)
        };
        if let Err(e) = r {
            ctx.record_error(e);
        }
    })
}

/// A query: `default` when there is no context or on error.
pub fn query<R>(name: &'static str, default: R, f: impl FnOnce(&mut Context) -> GlResult<R>) -> R {
    with_current(name, None, |os| {
        let ctx = &mut os.gl;
        let r = if ctx.in_begin_end() {
            Err(GlError::InvalidOperation)
        } else {
            f(ctx)
        };
        match r {
            Ok(v) => Some(v),
            Err(e) => {
                ctx.record_error(e);
                None
            }
        }
    })
    .unwrap_or(default)
}

/// Reads `N` values from a C array; `None` for a null pointer.
///
/// # Safety
/// `p` must be null or point to `N` readable, initialised values.
pub unsafe fn array<T: Copy, const N: usize>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null, and the caller guarantees N readable values.
    Some(unsafe { ptr::read_unaligned(p.cast::<[T; N]>()) })
}

/// Writes `vals` to a C array; false for a null pointer.
///
/// # Safety
/// `p` must be null or point to room for `vals.len()` values.
pub unsafe fn write_array<T: Copy>(p: *mut T, vals: &[T]) -> bool {
    if p.is_null() {
        return false;
    }
    for (i, v) in vals.iter().enumerate() {
        // SAFETY: the caller guarantees room for vals.len() values.
        unsafe { ptr::write_unaligned(p.add(i), *v) };
    }
    true
}

/// Whether the misuse report is on ([`diagnostics::enabled`]); the first
/// time it is, its printing is registered to run at process exit.
#[inline]
pub fn report_on() -> bool {
    let on = diagnostics::enabled();
    if on && diagnostics::take_print_at_exit() {
        at_exit(diagnostics::print_at_exit);
    }
    on
}

/// Registers `f` to run when the process exits (the misuse report).
fn at_exit(f: extern "C" fn()) -> bool {
    // SAFETY: `f` is a function of this library taking nothing; the library
    // stays mapped until the process ends (libGL is not unloaded).
    unsafe { libc::atexit(f) == 0 }
}
