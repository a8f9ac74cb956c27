//! Running one task on several threads at once: the calling thread and up
//! to `helpers` others, for the bands of a flush ([`super::scene`]) and the
//! rows of the present copy. [`run`] returns once every thread has returned
//! from the task, so the task may borrow the caller's data.
//!
//! Starting a thread costs tens of microseconds, and its fresh stack costs
//! the kernel a zeroed huge page when transparent huge pages are on: a
//! program with one flush a frame paid both every frame. The C boundary
//! installs a pool of threads started once and parked between tasks
//! (`ffi::pool`; keeping them requires handing a borrowed task to a thread
//! that outlives the borrow, which is `unsafe` and so lives there). Without
//! it (Rust callers that never made an OSMesa context) each call starts
//! scoped threads, as flushes always did.
//!
//! Whatever runs the task, the work must not depend on how many threads
//! take part: a task takes its pieces from a shared queue, and a thread
//! that is refused (by the system, or because the pool is busy with another
//! caller's task) leaves its pieces to the others.

use std::sync::OnceLock;

/// Runs `task` on the calling thread and on up to `helpers` other threads,
/// returning when every one of them has returned from it; a panic in any
/// of them is resumed on the caller after that.
pub type RunFn = fn(helpers: usize, task: &(dyn Fn() + Sync));

static POOLED: OnceLock<RunFn> = OnceLock::new();

/// Makes [`run`] use `pooled` from now on (the first one installed stays).
pub fn install(pooled: RunFn) {
    let _ = POOLED.set(pooled);
}

/// Runs `task` on the calling thread and on up to `helpers` other threads
/// (see [`RunFn`]); with no helpers, on the calling thread only.
pub fn run(helpers: usize, task: &(dyn Fn() + Sync)) {
    if helpers == 0 {
        task();
        return;
    }
    match POOLED.get() {
        Some(pooled) => pooled(helpers, task),
        None => run_scoped(helpers, task),
    }
}

/// [`run`] on threads started for this call.
pub fn run_scoped(helpers: usize, task: &(dyn Fn() + Sync)) {
    std::thread::scope(|s| {
        for _ in 0..helpers {
            // A thread the system refuses leaves its share to the others.
            if std::thread::Builder::new().spawn_scoped(s, task).is_err() {
                break;
            }
        }
        task();
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[test]
    fn every_piece_is_taken_once_whatever_the_helpers() {
        for helpers in 0..4 {
            let queue = Mutex::new((0..100).collect::<Vec<usize>>());
            let sum = AtomicUsize::new(0);
            let task = || {
                while let Some(i) = queue.lock().unwrap().pop() {
                    sum.fetch_add(i, Ordering::Relaxed);
                }
            };
            run_scoped(helpers, &task);
            assert_eq!(sum.load(Ordering::Relaxed), 4950, "{helpers} helpers");
        }
    }
}
