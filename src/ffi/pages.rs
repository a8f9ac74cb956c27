//! The library's allocator: the C library's `malloc` for everything but
//! large blocks (framebuffer planes, a window's pixels, the frame kept for
//! its PNG, long display lists), which get a mapping of their own in 2 MiB
//! steps, aligned to 2 MiB and marked for transparent huge pages.
//!
//! Why: a fresh 4 KiB page costs a fault, and on this project's machine a
//! fault costs about 1.9 µs (`touch` of 4 MiB, 1024 faults, 2.0 ms of CPU);
//! a 500×500 window's start to PNG touched about five fresh 1 MB buffers,
//! 1250 faults, a quarter of its run. A huge page is one fault for 512 pages
//! (the same 4 MiB: 0.1 ms). Where the system has no huge page to give
//! (`transparent_hugepage` set to `never`, or no free 2 MiB page), the
//! mapping is plain anonymous memory, faulted page by page as before.
//!
//! The cost is memory: a touched huge page is resident as a whole, so a
//! 1 MB buffer holds 2 MiB. Blocks under [`LARGE`] (textures, vertex and
//! scratch buffers of every size a frame uses) stay with `malloc`.
//!
//! `realloc` of a large block moves its pages with `mremap` instead of
//! copying them (as glibc does for its own mapped blocks), so a display list
//! growing by doubling never holds two copies at once.
//!
//! `SOFTGL_HUGE_PAGES=0` leaves every block to `malloc`, for the tools that
//! watch `malloc` (valgrind's leak check, AddressSanitizer's bounds checks)
//! and for measuring the difference.

use core::alloc::{GlobalAlloc, Layout};
use core::sync::atomic::{AtomicU8, Ordering};
use std::alloc::System;
use std::ptr;

/// Blocks of at least this many bytes get their own mapping.
pub const LARGE: usize = 512 << 10;
/// The size (and alignment) of a transparent huge page on x86-64.
const HUGE: usize = 2 << 20;

pub struct Allocator;

#[global_allocator]
static ALLOCATOR: Allocator = Allocator;

/// Whether `layout` is served by a mapping of its own (a mapping is aligned
/// to [`HUGE`], so any alignment up to that is met).
fn is_large(layout: Layout) -> bool {
    layout.size() >= LARGE && layout.align() <= HUGE && mappings_on()
}

/// `SOFTGL_HUGE_PAGES` as first read: 0 unread, 1 on, 2 off. Read once, so
/// that a block is freed the way it was allocated.
static MAPPINGS: AtomicU8 = AtomicU8::new(0);

fn mappings_on() -> bool {
    match MAPPINGS.load(Ordering::Relaxed) {
        1 => true,
        2 => false,
        _ => {
            // SAFETY: getenv reads the environment without allocating (an
            // allocator must not allocate); the name is NUL-terminated and
            // the result is only read, at once.
            let off = unsafe {
                let v = libc::getenv(c"SOFTGL_HUGE_PAGES".as_ptr());
                !v.is_null() && *v == b'0' as libc::c_char
            };
            // The first answer stands for the whole process, whichever
            // thread stored it.
            let mine = if off { 2 } else { 1 };
            match MAPPINGS.compare_exchange(0, mine, Ordering::Relaxed, Ordering::Relaxed) {
                Ok(_) => mine == 1,
                Err(first) => first == 1,
            }
        }
    }
}

/// The length of the mapping for a large block of `size` bytes.
fn mapped_len(size: usize) -> Option<usize> {
    size.checked_add(HUGE - 1).map(|s| s & !(HUGE - 1))
}

/// A fresh zeroed mapping of `len` bytes (a multiple of [`HUGE`]) at a
/// [`HUGE`]-aligned address, marked for huge pages; null on failure.
fn map(len: usize) -> *mut u8 {
    let Some(reserve) = len.checked_add(HUGE) else {
        return ptr::null_mut();
    };
    // SAFETY: a new private anonymous mapping; no existing memory is named.
    let base = unsafe {
        libc::mmap(
            ptr::null_mut(),
            reserve,
            libc::PROT_READ | libc::PROT_WRITE,
            libc::MAP_PRIVATE | libc::MAP_ANONYMOUS,
            -1,
            0,
        )
    };
    if base == libc::MAP_FAILED {
        return ptr::null_mut();
    }
    let start = (base as usize).next_multiple_of(HUGE);
    let head = start - base as usize;
    let tail = reserve - head - len;
    // SAFETY: the head and the tail are the parts of the mapping just made
    // that lie outside [start, start + len); nothing refers to them.
    unsafe {
        if head > 0 {
            libc::munmap(base, head);
        }
        if tail > 0 {
            libc::munmap((start + len) as *mut libc::c_void, tail);
        }
    }
    advise(start as *mut u8, len);
    start as *mut u8
}

/// Marks `len` bytes at `p` (a mapping of this allocator) for huge pages.
/// Refused (a kernel without transparent huge pages), the memory simply
/// stays in small pages.
fn advise(p: *mut u8, len: usize) {
    // SAFETY: madvise with MADV_HUGEPAGE changes no contents, only how the
    // kernel backs this allocator's own mapping.
    unsafe {
        libc::madvise(p.cast(), len, libc::MADV_HUGEPAGE);
    }
}

// SAFETY: every block is either the system allocator's (small blocks, and
// alignments above a huge page, passed through untouched) or a mapping of
// its own of `mapped_len(size)` bytes, aligned to HUGE ≥ the layout's
// alignment; which one is decided by the layout alone (`is_large`), and Rust
// hands back the same layout to dealloc and realloc.
unsafe impl GlobalAlloc for Allocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if !is_large(layout) {
            // SAFETY: the caller's contract, passed on.
            return unsafe { System.alloc(layout) };
        }
        mapped_len(layout.size()).map_or(ptr::null_mut(), map)
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        if !is_large(layout) {
            // SAFETY: the caller's contract, passed on.
            return unsafe { System.alloc_zeroed(layout) };
        }
        // A fresh anonymous mapping reads as zeros.
        mapped_len(layout.size()).map_or(ptr::null_mut(), map)
    }

    unsafe fn dealloc(&self, p: *mut u8, layout: Layout) {
        if !is_large(layout) {
            // SAFETY: a small block came from System.alloc with this layout.
            return unsafe { System.dealloc(p, layout) };
        }
        if let Some(len) = mapped_len(layout.size()) {
            // SAFETY: a large block is a mapping of exactly `len` bytes at p,
            // and the caller gives it up.
            unsafe {
                libc::munmap(p.cast(), len);
            }
        }
    }

    unsafe fn realloc(&self, p: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let Ok(new_layout) = Layout::from_size_align(new_size, layout.align()) else {
            return ptr::null_mut();
        };
        match (is_large(layout), is_large(new_layout)) {
            // SAFETY: a small block stays small: the system's realloc.
            (false, false) => unsafe { System.realloc(p, layout, new_size) },
            (true, true) => {
                let (Some(old_len), Some(new_len)) = (mapped_len(layout.size()), mapped_len(new_size)) else {
                    return ptr::null_mut();
                };
                if new_len <= old_len {
                    if new_len < old_len {
                        // SAFETY: the tail [p + new_len, p + old_len) is part of
                        // this block's mapping and beyond the new size.
                        unsafe {
                            libc::munmap(p.add(new_len).cast(), old_len - new_len);
                        }
                    }
                    return p;
                }
                // Move the pages to a new aligned place without copying them:
                // reserve it, then let mremap replace the reservation.
                let to = map(new_len);
                if to.is_null() {
                    return ptr::null_mut();
                }
                // SAFETY: moves this block's own mapping (old_len bytes at p)
                // onto the mapping of new_len bytes just made at `to` (which
                // MREMAP_FIXED replaces); p is not used afterwards.
                let moved = unsafe {
                    libc::mremap(
                        p.cast(),
                        old_len,
                        new_len,
                        libc::MREMAP_MAYMOVE | libc::MREMAP_FIXED,
                        to.cast::<libc::c_void>(),
                    )
                };
                if moved == libc::MAP_FAILED {
                    // SAFETY: `to` is the fresh mapping of new_len bytes and
                    // p's block holds layout.size() ≤ new_size bytes; the old
                    // block is given back only after the copy.
                    unsafe {
                        ptr::copy_nonoverlapping(p, to, layout.size());
                        libc::munmap(p.cast(), old_len);
                    }
                    return to;
                }
                advise(to, new_len);
                to
            }
            _ => {
                // SAFETY: a block crossing LARGE: a new block of the new
                // layout, the bytes both hold copied, the old one freed.
                unsafe {
                    let to = self.alloc(new_layout);
                    if !to.is_null() {
                        ptr::copy_nonoverlapping(p, to, layout.size().min(new_size));
                        self.dealloc(p, layout);
                    }
                    to
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn large_blocks_are_aligned_zeroed_and_keep_their_bytes_when_moved() {
        let a = Allocator;
        let layout = Layout::from_size_align(LARGE + 3, 4).unwrap();
        // SAFETY: a valid non-zero layout; the block is used within its size
        // and freed with the layout it has.
        unsafe {
            let p = a.alloc_zeroed(layout);
            assert!(!p.is_null());
            assert_eq!(p as usize % HUGE, 0);
            assert!((0..layout.size()).all(|i| *p.add(i) == 0));
            for i in 0..layout.size() {
                *p.add(i) = i as u8;
            }
            // grow across a huge page, then shrink, then leave LARGE
            let grown = a.realloc(p, layout, 3 * HUGE + 5);
            assert!((0..layout.size()).all(|i| *grown.add(i) == i as u8));
            *grown.add(3 * HUGE + 4) = 7;
            let big = Layout::from_size_align(3 * HUGE + 5, 4).unwrap();
            let shrunk = a.realloc(grown, big, HUGE + 1);
            assert_eq!(shrunk, grown, "shrinking stays in place");
            let mid = Layout::from_size_align(HUGE + 1, 4).unwrap();
            let small = a.realloc(shrunk, mid, 100);
            assert!((0..100).all(|i| *small.add(i) == i as u8));
            a.dealloc(small, Layout::from_size_align(100, 4).unwrap());
        }
    }

    #[test]
    fn vectors_of_every_size_work() {
        for n in [1, LARGE - 1, LARGE, LARGE + 1, 3 * HUGE] {
            let mut v = vec![0u8; n];
            v[n - 1] = 9;
            v.extend_from_slice(&[1; 1000]);
            assert_eq!(v[n - 1], 9);
            assert_eq!(v.len(), n + 1000);
        }
    }
}
