//! The current context is per thread: a call finds the calling thread's
//! context and no other, whichever way the boundary looks it up. The first
//! thread of a process to make a context current has the fast lookup
//! (outside thread-local storage); these checks run in one test of their
//! own process so that this thread is the one that has it, then repeat
//! them for threads that take the thread-local path, and after the owning
//! thread has exited (its thread pointer is then reused by new threads).

mod scenes;

use std::ptr;

use scenes::Current;
use softgl::abi::gl::*;
use softgl::ffi::gl::query::{glGetError, glGetFloatv};
use softgl::ffi::gl::state::glClearColor;
use softgl::ffi::osmesa::{OSMesaContext, OSMesaDestroyContext, OSMesaGetCurrentContext, OSMesaMakeCurrent};

const SIZE: usize = 4;

/// `GL_COLOR_CLEAR_VALUE` of the current context; the sentinel -1s when
/// there is none (nothing is written then).
fn clear_color() -> [f32; 4] {
    let mut c = [-1.0f32; 4];
    // SAFETY: room for the 4 values GL_COLOR_CLEAR_VALUE has.
    unsafe { glGetFloatv(GL_COLOR_CLEAR_VALUE, c.as_mut_ptr()) };
    c
}

/// On a thread with no current context: calls do nothing and read nothing.
fn check_no_context() {
    assert!(OSMesaGetCurrentContext().is_null());
    glClearColor(0.25, 0.25, 0.25, 0.25);
    assert_eq!(clear_color(), [-1.0; 4]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

/// A context of this thread's own: its state is its own.
fn check_own_context(value: f32) {
    let c = Current::new(SIZE, 0);
    assert_eq!(OSMesaGetCurrentContext(), c.ctx());
    assert_eq!(clear_color(), [0.0; 4]);
    glClearColor(value, value, value, value);
    assert_eq!(clear_color(), [value; 4]);
}

#[test]
fn each_thread_sees_only_its_own_current_context() {
    // The first thread to make a context current owns the fast lookup;
    // it exits with its context current. Threads started afterwards (which
    // get the same thread control block back from the C library's cache)
    // must not find that context.
    let ended = std::thread::spawn(|| {
        let c = Current::new(SIZE, 0);
        glClearColor(0.75, 0.75, 0.75, 0.75);
        let handle = c.ctx() as usize;
        std::mem::forget(c);
        handle
    })
    .join()
    .unwrap();
    for _ in 0..8 {
        std::thread::spawn(check_no_context).join().unwrap();
    }

    // This thread takes the fast lookup over, now free.
    let main = Current::new(SIZE, 0);
    glClearColor(0.5, 0.5, 0.5, 0.5);
    std::thread::scope(|s| {
        // Threads that take the thread-local path while the owner lives.
        for i in 0..4 {
            s.spawn(move || {
                check_no_context();
                check_own_context(i as f32 / 8.0);
                check_no_context();
            });
        }
    });
    assert_eq!(OSMesaGetCurrentContext(), main.ctx());
    assert_eq!(clear_color(), [0.5; 4]);

    // A destroyed context is gone from the fast lookup too.
    drop(main);
    check_no_context();

    // The context of the thread that ended survives it and can be made
    // current here.
    let mut buffer = vec![0u8; SIZE * SIZE * 4];
    let ctx = ended as OSMesaContext;
    let ok = OSMesaMakeCurrent(
        ctx,
        buffer.as_mut_ptr().cast(),
        GL_UNSIGNED_BYTE,
        SIZE as i32,
        SIZE as i32,
    );
    assert_eq!(ok, GL_TRUE);
    assert_eq!(clear_color(), [0.75; 4]);
    OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    check_no_context();
}
