//! The process's pool of helper threads for
//! [`crate::pipeline::raster::pool::run`]: started as tasks first need
//! them (none while flushes use one thread), parked on a condition variable
//! between tasks, stopped and joined when the last context is destroyed (a
//! program that destroys its contexts is left with its own threads only). It lives here because a parked thread runs
//! a task borrowed from its caller, a lifetime the compiler cannot check
//! (see the `SAFETY` note in [`run`]); everything else about it is safe.
//!
//! One task runs at a time: a second caller meanwhile (another context's
//! flush on another thread) runs its task alone, as does a forked child
//! whose parent was running one. A forked child has none of its parent's
//! threads: it leaves the parent's pool be and starts its own.

use std::any::Any;
use std::panic::{AssertUnwindSafe, catch_unwind, resume_unwind};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard, TryLockError};
use std::thread::JoinHandle;

/// The most helpers the pool starts (a flush uses at most 64 threads).
const MAX_HELPERS: usize = 63;

/// A task as the helpers see it (see the `SAFETY` note in [`run`]).
type Task = &'static (dyn Fn() + Sync);

#[derive(Default)]
struct State {
    /// The task being run, while its caller waits for it.
    task: Option<Task>,
    /// Helpers that may still join the task.
    wanted: usize,
    /// Helpers running it.
    active: usize,
    /// The first panic of a helper in it.
    panic: Option<Box<dyn Any + Send>>,
    /// The helpers are to return.
    stop: bool,
}

#[derive(Default)]
struct Shared {
    state: Mutex<State>,
    /// A task was posted.
    wake: Condvar,
    /// The last helper running a task returned from it.
    done: Condvar,
}

struct Pool {
    shared: Arc<Shared>,
    helpers: Vec<JoinHandle<()>>,
    /// The process that started the helpers.
    pid: u32,
}

/// The pool, locked by a caller for the whole of its task.
static POOL: Mutex<Option<Pool>> = Mutex::new(None);

/// The contexts alive (see [`enter`] and [`leave`]).
static CONTEXTS: AtomicUsize = AtomicUsize::new(0);

/// A context was made: flushes and presents run their threads on the pool.
pub fn enter() {
    CONTEXTS.fetch_add(1, Ordering::Relaxed);
    crate::pipeline::raster::pool::install(run);
}

/// A context was destroyed: the last one stops the helpers and joins them
/// (in the process that started them; a pool busy with a task, in another
/// thread or in a parent that forked meanwhile, is left be).
pub fn leave() {
    if CONTEXTS.fetch_sub(1, Ordering::Relaxed) != 1 {
        return;
    }
    let Ok(mut pool) = POOL.try_lock() else {
        return;
    };
    let Some(pool) = pool.take() else {
        return;
    };
    if pool.pid != std::process::id() {
        std::mem::forget(pool);
        return;
    }
    lock(&pool.shared.state).stop = true;
    pool.shared.wake.notify_all();
    for helper in pool.helpers {
        let _ = helper.join();
    }
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

impl Pool {
    fn new() -> Pool {
        Pool {
            shared: Arc::default(),
            helpers: Vec::new(),
            pid: std::process::id(),
        }
    }

    /// Starts helpers until there are `n`, or the system refuses one.
    fn grow(&mut self, n: usize) {
        while self.helpers.len() < n.min(MAX_HELPERS) {
            let shared = Arc::clone(&self.shared);
            let started = std::thread::Builder::new()
                .name("softgl-band".into())
                .spawn(move || serve(&shared));
            let Ok(helper) = started else {
                return;
            };
            self.helpers.push(helper);
        }
    }
}

/// [`crate::pipeline::raster::pool::RunFn`] on the pool.
fn run(helpers: usize, task: &(dyn Fn() + Sync)) {
    let mut pool = match POOL.try_lock() {
        Ok(pool) => pool,
        Err(TryLockError::Poisoned(e)) => e.into_inner(),
        // Busy with another caller's task: this one runs alone.
        Err(TryLockError::WouldBlock) => return task(),
    };
    if let Some(parents) = pool.take_if(|p| p.pid != std::process::id()) {
        // A forked child: the parent's helpers are not in this process,
        // and their lock may be held by one of them; leave it all be.
        std::mem::forget(parents);
    }
    let pool = pool.get_or_insert_with(Pool::new);
    pool.grow(helpers);
    let wanted = helpers.min(pool.helpers.len());
    if wanted == 0 {
        return task();
    }
    let shared = &pool.shared;
    // SAFETY: helpers call the task only between taking it from `state`
    // (counted in `active`) and counting themselves out, and this function
    // neither returns nor unwinds before `active` is back to 0 with the
    // task taken out of `state` (the caller's own run of it is caught
    // below), so every call ends while the borrow is live. The types
    // differ only in the lifetime.
    let erased: Task = unsafe { std::mem::transmute::<&(dyn Fn() + Sync), Task>(task) };
    {
        let mut state = lock(&shared.state);
        state.task = Some(erased);
        state.wanted = wanted;
    }
    shared.wake.notify_all();
    let mine = catch_unwind(AssertUnwindSafe(task));
    let theirs = {
        let mut state = lock(&shared.state);
        // The task returns when its pieces are all taken: a helper not yet
        // started would find none.
        state.wanted = 0;
        while state.active > 0 {
            state = shared.done.wait(state).unwrap_or_else(|e| e.into_inner());
        }
        state.task = None;
        state.panic.take()
    };
    if let Err(panic) = mine {
        resume_unwind(panic);
    }
    if let Some(panic) = theirs {
        resume_unwind(panic);
    }
}

/// A helper's loop: joins each task posted while it is wanted, until the
/// pool stops.
fn serve(shared: &Shared) {
    let mut state = lock(&shared.state);
    while !state.stop {
        match state.task {
            Some(task) if state.wanted > 0 => {
                state.wanted -= 1;
                state.active += 1;
                drop(state);
                let ran = catch_unwind(AssertUnwindSafe(task));
                state = lock(&shared.state);
                state.active -= 1;
                if let Err(panic) = ran {
                    state.panic.get_or_insert(panic);
                }
                if state.active == 0 {
                    shared.done.notify_all();
                }
            }
            _ => state = shared.wake.wait(state).unwrap_or_else(|e| e.into_inner()),
        }
    }
}

/// The helpers started in this process.
#[cfg(test)]
fn helpers() -> usize {
    lock(&POOL)
        .as_ref()
        .filter(|p| p.pid == std::process::id())
        .map_or(0, |p| p.helpers.len())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[test]
    fn tasks_run_on_the_pool_and_panics_reach_the_caller() {
        let queue = Mutex::new(Vec::new());
        let sum = AtomicUsize::new(0);
        let threads = Mutex::new(std::collections::HashSet::new());
        let task = || {
            threads.lock().unwrap().insert(std::thread::current().id());
            while let Some(i) = queue.lock().unwrap().pop() {
                sum.fetch_add(i, Ordering::Relaxed);
                // Long enough for the helpers to join.
                std::thread::sleep(std::time::Duration::from_micros(200));
            }
        };
        for round in 0..50 {
            *queue.lock().unwrap() = (0..40).collect();
            sum.store(0, Ordering::Relaxed);
            run(1 + round % 3, &task);
            assert_eq!(sum.load(Ordering::Relaxed), 780, "round {round}");
        }
        assert!(helpers() >= 3);
        assert!(threads.lock().unwrap().len() > 1, "helpers took part");
        // A helper's panic is resumed on the caller, after the others.
        let hits = AtomicUsize::new(0);
        let panicky = || {
            if std::thread::current().name() == Some("softgl-band") {
                hits.fetch_add(1, Ordering::Relaxed);
                panic!("a helper's panic");
            }
            std::thread::sleep(std::time::Duration::from_millis(20));
        };
        let caught = catch_unwind(AssertUnwindSafe(|| run(2, &panicky)));
        assert_eq!(caught.is_err(), hits.load(Ordering::Relaxed) > 0);
        // The pool goes on working.
        *queue.lock().unwrap() = (0..40).collect();
        sum.store(0, Ordering::Relaxed);
        run(3, &task);
        assert_eq!(sum.load(Ordering::Relaxed), 780);
    }
}
