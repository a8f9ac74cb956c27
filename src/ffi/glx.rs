//! GLX: `glXGetProcAddress`, and stand-ins for the rest of GLX 1.4.
//!
//! softgl has no X server to talk to. Programs that were linked against a
//! GLX libGL still reference these names; the stand-ins let such binaries
//! load (also with `LD_BIND_NOW=1`) and fail softly if they really call
//! them: "no visual", "no context", `False`.

use core::ffi::{c_char, c_int, c_uchar, c_ulong, c_void};
use std::ffi::CStr;
use std::ptr;

use super::boundary::contained;
use super::procs;

type Display = c_void;
type XVisualInfo = c_void;
type GLXContext = *mut c_void;
type GLXFBConfig = *mut c_void;
type GLXDrawable = c_ulong;
type Bool = c_int;
/// `typedef void (*__GLXextFuncPtr)(void);`
type GlxProc = Option<unsafe extern "C" fn()>;

/// # Safety
/// `procName` must be null or point to a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetProcAddress(procName: *const c_uchar) -> GlxProc {
    if procName.is_null() {
        return None;
    }
    // SAFETY: the caller passes a NUL-terminated function name.
    let name = unsafe { CStr::from_ptr(procName.cast::<c_char>()) };
    contained("glXGetProcAddress", None, || procs::lookup_proc(name))
}

/// # Safety
/// `procName` must be null or point to a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetProcAddressARB(procName: *const c_uchar) -> GlxProc {
    // SAFETY: same contract as glXGetProcAddress.
    unsafe { glXGetProcAddress(procName) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glXChooseVisual(dpy: *mut Display, screen: c_int, attribList: *mut c_int) -> *mut XVisualInfo {
    let _ = (dpy, screen, attribList);
    ptr::null_mut()
}

#[unsafe(no_mangle)]
pub extern "C" fn glXCreateContext(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    shareList: GLXContext,
    direct: Bool,
) -> GLXContext {
    let _ = (dpy, vis, shareList, direct);
    ptr::null_mut()
}

#[unsafe(no_mangle)]
pub extern "C" fn glXDestroyContext(dpy: *mut Display, ctx: GLXContext) {
    let _ = (dpy, ctx);
}

#[unsafe(no_mangle)]
pub extern "C" fn glXMakeCurrent(dpy: *mut Display, drawable: GLXDrawable, ctx: GLXContext) -> Bool {
    let _ = (dpy, drawable, ctx);
    0
}

#[unsafe(no_mangle)]
pub extern "C" fn glXCopyContext(dpy: *mut Display, src: GLXContext, dst: GLXContext, mask: c_ulong) {
    let _ = (dpy, src, dst, mask);
}

#[unsafe(no_mangle)]
pub extern "C" fn glXSwapBuffers(dpy: *mut Display, drawable: GLXDrawable) {
    let _ = (dpy, drawable);
}

#[unsafe(no_mangle)]
pub extern "C" fn glXCreateGLXPixmap(dpy: *mut Display, visual: *mut XVisualInfo, pixmap: c_ulong) -> GLXDrawable {
    let _ = (dpy, visual, pixmap);
    0
}

#[unsafe(no_mangle)]
pub extern "C" fn glXDestroyGLXPixmap(dpy: *mut Display, pixmap: GLXDrawable) {
    let _ = (dpy, pixmap);
}

#[unsafe(no_mangle)]
pub extern "C" fn glXQueryExtension(dpy: *mut Display, errorb: *mut c_int, event: *mut c_int) -> Bool {
    let _ = (dpy, errorb, event);
    0
}

#[unsafe(no_mangle)]
pub extern "C" fn glXQueryVersion(dpy: *mut Display, maj: *mut c_int, min: *mut c_int) -> Bool {
    let _ = (dpy, maj, min);
    0
}

#[unsafe(no_mangle)]
pub extern "C" fn glXIsDirect(dpy: *mut Display, ctx: GLXContext) -> Bool {
    let _ = (dpy, ctx);
    0
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetConfig(dpy: *mut Display, visual: *mut XVisualInfo, attrib: c_int, value: *mut c_int) -> c_int {
    let _ = (dpy, visual, attrib, value);
    // GLX_NO_EXTENSION: there is no GLX server.
    3
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetCurrentContext() -> GLXContext {
    ptr::null_mut()
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetCurrentDrawable() -> GLXDrawable {
    0
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetCurrentReadDrawable() -> GLXDrawable {
    0
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetCurrentDisplay() -> *mut Display {
    ptr::null_mut()
}

#[unsafe(no_mangle)]
pub extern "C" fn glXWaitGL() {}

#[unsafe(no_mangle)]
pub extern "C" fn glXWaitX() {}

#[unsafe(no_mangle)]
pub extern "C" fn glXUseXFont(font: c_ulong, first: c_int, count: c_int, list: c_int) {
    let _ = (font, first, count, list);
}

#[unsafe(no_mangle)]
pub extern "C" fn glXQueryExtensionsString(dpy: *mut Display, screen: c_int) -> *const c_char {
    let _ = (dpy, screen);
    c"".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn glXQueryServerString(dpy: *mut Display, screen: c_int, name: c_int) -> *const c_char {
    let _ = (dpy, screen, name);
    ptr::null()
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetClientString(dpy: *mut Display, name: c_int) -> *const c_char {
    let _ = (dpy, name);
    c"softgl".as_ptr()
}

/// # Safety
/// `nitems` must be null or have room for one `int`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXChooseFBConfig(
    dpy: *mut Display,
    screen: c_int,
    attribList: *const c_int,
    nitems: *mut c_int,
) -> *mut GLXFBConfig {
    let _ = (dpy, screen, attribList);
    if !nitems.is_null() {
        // SAFETY: nitems points to one int (GLX API); null is checked.
        unsafe { nitems.write_unaligned(0) };
    }
    ptr::null_mut()
}

/// # Safety
/// `nelements` must be null or have room for one `int`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetFBConfigs(dpy: *mut Display, screen: c_int, nelements: *mut c_int) -> *mut GLXFBConfig {
    // SAFETY: the caller's guarantee for `nelements` is the one needed for `nitems`.
    unsafe { glXChooseFBConfig(dpy, screen, ptr::null(), nelements) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetFBConfigAttrib(
    dpy: *mut Display,
    config: GLXFBConfig,
    attribute: c_int,
    value: *mut c_int,
) -> c_int {
    let _ = (dpy, config, attribute, value);
    3
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetVisualFromFBConfig(dpy: *mut Display, config: GLXFBConfig) -> *mut XVisualInfo {
    let _ = (dpy, config);
    ptr::null_mut()
}

#[unsafe(no_mangle)]
pub extern "C" fn glXCreateWindow(
    dpy: *mut Display,
    config: GLXFBConfig,
    win: c_ulong,
    attribList: *const c_int,
) -> GLXDrawable {
    let _ = (dpy, config, win, attribList);
    0
}

#[unsafe(no_mangle)]
pub extern "C" fn glXDestroyWindow(dpy: *mut Display, window: GLXDrawable) {
    let _ = (dpy, window);
}

#[unsafe(no_mangle)]
pub extern "C" fn glXCreatePixmap(
    dpy: *mut Display,
    config: GLXFBConfig,
    pixmap: c_ulong,
    attribList: *const c_int,
) -> GLXDrawable {
    let _ = (dpy, config, pixmap, attribList);
    0
}

#[unsafe(no_mangle)]
pub extern "C" fn glXDestroyPixmap(dpy: *mut Display, pixmap: GLXDrawable) {
    let _ = (dpy, pixmap);
}

#[unsafe(no_mangle)]
pub extern "C" fn glXCreatePbuffer(dpy: *mut Display, config: GLXFBConfig, attribList: *const c_int) -> GLXDrawable {
    let _ = (dpy, config, attribList);
    0
}

#[unsafe(no_mangle)]
pub extern "C" fn glXDestroyPbuffer(dpy: *mut Display, pbuf: GLXDrawable) {
    let _ = (dpy, pbuf);
}

#[unsafe(no_mangle)]
pub extern "C" fn glXQueryDrawable(dpy: *mut Display, draw: GLXDrawable, attribute: c_int, value: *mut u32) {
    let _ = (dpy, draw, attribute, value);
}

#[unsafe(no_mangle)]
pub extern "C" fn glXCreateNewContext(
    dpy: *mut Display,
    config: GLXFBConfig,
    renderType: c_int,
    shareList: GLXContext,
    direct: Bool,
) -> GLXContext {
    let _ = (dpy, config, renderType, shareList, direct);
    ptr::null_mut()
}

#[unsafe(no_mangle)]
pub extern "C" fn glXMakeContextCurrent(
    dpy: *mut Display,
    draw: GLXDrawable,
    read: GLXDrawable,
    ctx: GLXContext,
) -> Bool {
    let _ = (dpy, draw, read, ctx);
    0
}

#[unsafe(no_mangle)]
pub extern "C" fn glXQueryContext(dpy: *mut Display, ctx: GLXContext, attribute: c_int, value: *mut c_int) -> c_int {
    let _ = (dpy, ctx, attribute, value);
    3
}

#[unsafe(no_mangle)]
pub extern "C" fn glXSelectEvent(dpy: *mut Display, draw: GLXDrawable, event_mask: c_ulong) {
    let _ = (dpy, draw, event_mask);
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetSelectedEvent(dpy: *mut Display, draw: GLXDrawable, event_mask: *mut c_ulong) {
    let _ = (dpy, draw, event_mask);
}
