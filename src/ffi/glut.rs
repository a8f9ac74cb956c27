//! The GLUT entry points, with freeglut's C prototypes (`GL/freeglut_std.h`
//! and `GL/freeglut_ext.h`).
//!
//! Each one converts its arguments, contains panics, and calls the safe
//! GLUT in [`crate::glut`]. Errors are reported as freeglut does: a message
//! and exit(1), or the program's glutInitErrorFunc handler.
#![allow(non_snake_case)]

use core::ffi::{c_char, c_int, c_uchar, c_uint, c_void};
use std::ffi::CStr;
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::abi::types::{GLenum, GLint};
use crate::glut::menu::EntryKind;
use crate::glut::menu::MenuStatusKind;
use crate::glut::window::FullScreen;
use crate::glut::{self, GlutError, GlutResult, mainloop, with};

/// `va_list` as a parameter: on the platforms softgl supports it is passed
/// as a pointer (the header uses `<stdarg.h>`'s own type).
#[allow(non_camel_case_types)]
pub type va_list = *mut c_void;
/// `typedef void (*GLUTproc)();`
pub type GLUTproc = Option<unsafe extern "C" fn()>;

/// The boundary every entry point goes through.
pub(super) fn entry<R>(default: R, f: impl FnOnce() -> GlutResult<R>) -> R {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(v)) => v,
        Ok(Err(e)) => {
            glut::report_error(e);
            default
        }
        Err(_) => {
            eprintln!("softgl: internal error in GLUT; the call was ignored");
            default
        }
    }
}

/// A C string argument as Rust text (`None` for a null pointer).
///
/// # Safety
/// `p` must be null or point to a NUL-terminated string.
unsafe fn text(p: *const c_char) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the caller passes a NUL-terminated string, as the C prototype requires.
    Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

pub(super) fn null_callback(what: &str) -> GlutError {
    GlutError::new(format!(
        "Fatal error in program.  NULL {what} callback not permitted in GLUT 3.0+ or freeglut 2.0.1+"
    ))
}

// ---- initialisation ---------------------------------------------------------

/// # Safety
/// `pargc` must be null or point to the program's `argc`, and `argv` be null or hold `*pargc` C strings (as `main` receives them).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutInit(pargc: *mut c_int, argv: *mut *mut c_char) {
    entry((), || {
        // SAFETY: a non-null pargc points to the program's argc.
        let argc = if pargc.is_null() {
            0
        } else {
            unsafe { *pargc }.max(0) as usize
        };
        let argc = if argv.is_null() { 0 } else { argc };
        let pointers: Vec<*mut c_char> = (0..argc)
            // SAFETY: argv holds argc entries (C's main guarantees argc+1).
            .map(|i| unsafe { *argv.add(i) })
            .collect();
        // SAFETY: argv's entries are the program's C strings (or null).
        let args: Vec<String> = pointers
            .iter()
            .map(|&p| unsafe { text(p) }.unwrap_or_default())
            .collect();
        let kept = with(|g| g.glut_init(&args))?;
        if argc > 0 {
            for (slot, &index) in kept.iter().enumerate() {
                // SAFETY: slot <= index < argc, inside the program's argv.
                unsafe { *argv.add(slot) = pointers[index] };
            }
            for slot in kept.len()..argc {
                // SAFETY: slot < argc; the entries freed by removed options are cleared.
                unsafe { *argv.add(slot) = std::ptr::null_mut() };
            }
            // SAFETY: pargc is non-null when argc > 0.
            unsafe { *pargc = kept.len() as c_int };
        }
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutInitWindowPosition(x: c_int, y: c_int) {
    entry((), || {
        with(|g| g.init_window_position(x, y));
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutInitWindowSize(width: c_int, height: c_int) {
    entry((), || {
        with(|g| g.init_window_size(width, height));
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutInitDisplayMode(displayMode: c_uint) {
    entry((), || {
        with(|g| g.init.mode = displayMode);
        Ok(())
    })
}

/// # Safety
/// `displayMode` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutInitDisplayString(displayMode: *const c_char) {
    entry((), || {
        // SAFETY: `displayMode` is null or a C string (this function's contract).
        let s = unsafe { text(displayMode) }.unwrap_or_default();
        with(|g| g.init_display_string(&s));
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutInitContextVersion(majorVersion: c_int, minorVersion: c_int) {
    entry((), || {
        with(|g| {
            g.init.context.major = majorVersion;
            g.init.context.minor = minorVersion;
        });
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutInitContextFlags(flags: c_int) {
    entry((), || {
        with(|g| g.init.context_flags = flags);
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutInitContextProfile(profile: c_int) {
    entry((), || {
        with(|g| g.init.context.profile = profile);
        Ok(())
    })
}

/// `callback` is `void (*)(const char *fmt, va_list ap)`.
#[unsafe(no_mangle)]
pub extern "C" fn glutInitErrorFunc(callback: Option<unsafe extern "C" fn(fmt: *const c_char, ap: va_list)>) {
    entry((), || {
        with(|g| g.error_fn = callback.map(Into::into));
        Ok(())
    })
}

/// `callback` is `void (*)(const char *fmt, va_list ap)`.
#[unsafe(no_mangle)]
pub extern "C" fn glutInitWarningFunc(callback: Option<unsafe extern "C" fn(fmt: *const c_char, ap: va_list)>) {
    entry((), || {
        with(|g| g.warning_fn = callback.map(Into::into));
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetOption(option_flag: GLenum, value: c_int) {
    entry((), || with(|g| g.set_option(option_flag as c_int, value)))
}

// ---- main loop --------------------------------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn glutMainLoop() {
    entry((), mainloop::main_loop)
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMainLoopEvent() {
    entry((), mainloop::main_loop_event)
}

#[unsafe(no_mangle)]
pub extern "C" fn glutLeaveMainLoop() {
    entry((), || with(|g| g.leave_main_loop()))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutExit() {
    entry((), mainloop::glut_exit)
}

// ---- windows ----------------------------------------------------------------

/// # Safety
/// `title` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutCreateWindow(title: *const c_char) -> c_int {
    entry(0, || {
        // SAFETY: `title` is null or a C string (this function's contract).
        let title = unsafe { text(title) }.unwrap_or_default();
        with(|g| g.create_window(&title))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutCreateSubWindow(window: c_int, x: c_int, y: c_int, width: c_int, height: c_int) -> c_int {
    entry(0, || with(|g| g.create_sub_window(window, x, y, width, height)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutDestroyWindow(window: c_int) {
    entry((), || {
        with(|g| g.require_init("glutDestroyWindow"))?;
        mainloop::destroy_window(window);
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetWindow(window: c_int) {
    entry((), || with(|g| g.set_window(window)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutGetWindow() -> c_int {
    entry(0, || with(|g| g.get_window()))
}

/// # Safety
/// `title` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutSetWindowTitle(title: *const c_char) {
    entry((), || {
        // SAFETY: `title` is null or a C string (this function's contract).
        let title = unsafe { text(title) }.unwrap_or_default();
        with(|g| g.set_title("glutSetWindowTitle", &title, false))
    })
}

/// # Safety
/// `title` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutSetIconTitle(title: *const c_char) {
    entry((), || {
        // SAFETY: `title` is null or a C string (this function's contract).
        let title = unsafe { text(title) }.unwrap_or_default();
        with(|g| g.set_title("glutSetIconTitle", &title, true))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutReshapeWindow(width: c_int, height: c_int) {
    entry((), || with(|g| g.reshape_window(width, height)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutPositionWindow(x: c_int, y: c_int) {
    entry((), || with(|g| g.position_window(x, y)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutShowWindow() {
    entry((), || with(|g| g.show_window("glutShowWindow", true)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutHideWindow() {
    entry((), || with(|g| g.show_window("glutHideWindow", false)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutIconifyWindow() {
    entry((), || with(|g| g.show_window("glutIconifyWindow", false)))
}

/// Stacking order has no meaning without a screen.
#[unsafe(no_mangle)]
pub extern "C" fn glutPushWindow() {
    entry((), || with(|g| g.window_mut("glutPushWindow").map(|_| ())))
}

/// Stacking order has no meaning without a screen.
#[unsafe(no_mangle)]
pub extern "C" fn glutPopWindow() {
    entry((), || with(|g| g.window_mut("glutPopWindow").map(|_| ())))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutFullScreen() {
    entry((), || with(|g| g.full_screen("glutFullScreen", FullScreen::Enter)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutLeaveFullScreen() {
    entry((), || with(|g| g.full_screen("glutLeaveFullScreen", FullScreen::Leave)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutFullScreenToggle() {
    entry((), || {
        with(|g| g.full_screen("glutFullScreenToggle", FullScreen::Toggle))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutPostRedisplay() {
    entry((), || with(|g| g.post_redisplay(None)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutPostWindowRedisplay(window: c_int) {
    entry((), || with(|g| g.post_redisplay(Some(window))))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSwapBuffers() {
    entry((), || {
        with(|g| g.swap_buffers())?;
        glut::mainloop::after_swap();
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWarpPointer(x: c_int, y: c_int) {
    entry((), || with(|g| g.warp_pointer(x, y)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetCursor(cursor: c_int) {
    entry((), || with(|g| g.set_cursor(cursor)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetWindowData(data: *mut c_void) {
    entry((), || with(|g| g.set_window_data(data as usize)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutGetWindowData() -> *mut c_void {
    entry(std::ptr::null_mut(), || {
        with(|g| g.window_data()).map(|d| d as *mut c_void)
    })
}

// ---- window callbacks -------------------------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn glutDisplayFunc(callback: Option<unsafe extern "C" fn()>) {
    entry((), || {
        with(|g| {
            g.require_init("glutDisplayFunc")?;
            if callback.is_none() {
                return Err(null_callback("display"));
            }
            g.set_callback("glutDisplayFunc", |c| c.display = callback.map(Into::into))
        })
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutReshapeFunc(callback: Option<unsafe extern "C" fn(c_int, c_int)>) {
    entry((), || {
        with(|g| g.set_callback("glutReshapeFunc", |c| c.reshape = callback.map(Into::into)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutKeyboardFunc(callback: Option<unsafe extern "C" fn(c_uchar, c_int, c_int)>) {
    entry((), || {
        with(|g| g.set_callback("glutKeyboardFunc", |c| c.keyboard = callback.map(Into::into)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutKeyboardUpFunc(callback: Option<unsafe extern "C" fn(c_uchar, c_int, c_int)>) {
    entry((), || {
        with(|g| g.set_callback("glutKeyboardUpFunc", |c| c.keyboard_up = callback.map(Into::into)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSpecialFunc(callback: Option<unsafe extern "C" fn(c_int, c_int, c_int)>) {
    entry((), || {
        with(|g| g.set_callback("glutSpecialFunc", |c| c.special = callback.map(Into::into)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSpecialUpFunc(callback: Option<unsafe extern "C" fn(c_int, c_int, c_int)>) {
    entry((), || {
        with(|g| g.set_callback("glutSpecialUpFunc", |c| c.special_up = callback.map(Into::into)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMouseFunc(callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int)>) {
    entry((), || {
        with(|g| g.set_callback("glutMouseFunc", |c| c.mouse = callback.map(Into::into)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMotionFunc(callback: Option<unsafe extern "C" fn(c_int, c_int)>) {
    entry((), || {
        with(|g| g.set_callback("glutMotionFunc", |c| c.motion = callback.map(Into::into)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutPassiveMotionFunc(callback: Option<unsafe extern "C" fn(c_int, c_int)>) {
    entry((), || {
        with(|g| g.set_callback("glutPassiveMotionFunc", |c| c.passive_motion = callback.map(Into::into)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutEntryFunc(callback: Option<unsafe extern "C" fn(c_int)>) {
    entry((), || {
        with(|g| g.set_callback("glutEntryFunc", |c| c.entry = callback.map(Into::into)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutVisibilityFunc(callback: Option<unsafe extern "C" fn(c_int)>) {
    entry((), || {
        with(|g| g.set_callback("glutVisibilityFunc", |c| c.visibility = callback.map(Into::into)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWindowStatusFunc(callback: Option<unsafe extern "C" fn(c_int)>) {
    entry((), || {
        with(|g| g.set_callback("glutWindowStatusFunc", |c| c.window_status = callback.map(Into::into)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutCloseFunc(callback: Option<unsafe extern "C" fn()>) {
    entry((), || {
        with(|g| g.set_callback("glutCloseFunc", |c| c.close = callback.map(Into::into)))
    })
}

/// The older name of glutCloseFunc.
#[unsafe(no_mangle)]
pub extern "C" fn glutWMCloseFunc(callback: Option<unsafe extern "C" fn()>) {
    entry((), || {
        with(|g| g.set_callback("glutWMCloseFunc", |c| c.close = callback.map(Into::into)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMouseWheelFunc(callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int)>) {
    entry((), || {
        with(|g| g.set_callback("glutMouseWheelFunc", |c| c.mouse_wheel = callback.map(Into::into)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutPositionFunc(callback: Option<unsafe extern "C" fn(c_int, c_int)>) {
    entry((), || {
        with(|g| g.set_callback("glutPositionFunc", |c| c.position = callback.map(Into::into)))
    })
}

// ---- global callbacks -------------------------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn glutIdleFunc(callback: Option<unsafe extern "C" fn()>) {
    entry((), || with(|g| g.set_idle(callback.map(Into::into))))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutTimerFunc(time: c_uint, callback: Option<unsafe extern "C" fn(c_int)>, value: c_int) {
    entry((), || with(|g| g.add_timer(time, callback.map(Into::into), value)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMenuStatusFunc(callback: Option<unsafe extern "C" fn(c_int, c_int, c_int)>) {
    entry((), || {
        with(|g| g.set_menu_status(callback.map(Into::into), None, MenuStatusKind::Status))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMenuStateFunc(callback: Option<unsafe extern "C" fn(c_int)>) {
    entry((), || {
        with(|g| g.set_menu_status(None, callback.map(Into::into), MenuStatusKind::State))
    })
}

// ---- state ------------------------------------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn glutGet(query: GLenum) -> c_int {
    entry(-1, || with(|g| g.get(query as c_int)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutDeviceGet(query: GLenum) -> c_int {
    entry(-1, || with(|g| g.device_get(query as c_int)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutGetModifiers() -> c_int {
    entry(0, || with(|g| g.get_modifiers()))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutIgnoreKeyRepeat(ignore: c_int) {
    entry((), || {
        with(|g| {
            // freeglut keeps this per window: it needs a current one.
            g.window_mut("glutIgnoreKeyRepeat")?;
            g.ignore_key_repeat = ignore != 0;
            Ok(())
        })
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetKeyRepeat(repeatMode: c_int) {
    entry((), || {
        with(|g| {
            g.require_init("glutSetKeyRepeat")?;
            match repeatMode {
                crate::abi::glut::GLUT_KEY_REPEAT_OFF | crate::abi::glut::GLUT_KEY_REPEAT_ON => {
                    g.key_repeat = repeatMode;
                }
                crate::abi::glut::GLUT_KEY_REPEAT_DEFAULT => g.key_repeat = crate::abi::glut::GLUT_KEY_REPEAT_ON,
                _ => {
                    return Err(GlutError::new(format!("Invalid glutSetKeyRepeat mode: {repeatMode}")));
                }
            }
            Ok(())
        })
    })
}

/// # Safety
/// `extension` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutExtensionSupported(extension: *const c_char) -> c_int {
    entry(0, || {
        // SAFETY: `extension` is null or a C string (this function's contract).
        let name = unsafe { text(extension) }.unwrap_or_default();
        with(|g| g.extension_supported(&name))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutReportErrors() {
    entry((), || with(|g| g.report_gl_errors()))
}

/// The address of a GL, GLU, OSMesa or GLUT function, or NULL.
///
/// # Safety
/// `procName` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutGetProcAddress(procName: *const c_char) -> GLUTproc {
    entry(None, || {
        with(|g| g.require_init("glutGetProcAddress"))?;
        // SAFETY: `procName` is null or a C string (this function's contract).
        let Some(name) = (unsafe { text(procName) }) else {
            return Ok(None);
        };
        Ok(crate::client::symbol(&name).map(|p| {
            // SAFETY: a non-null address of a function (GLUTproc is the
            // generic function-pointer type the caller casts back).
            unsafe { std::mem::transmute::<*const c_void, unsafe extern "C" fn()>(p) }
        }))
    })
}

// ---- menus ------------------------------------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn glutCreateMenu(callback: Option<unsafe extern "C" fn(c_int)>) -> c_int {
    entry(0, || with(|g| g.create_menu(callback.map(Into::into))))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutDestroyMenu(menu: c_int) {
    entry((), || {
        let destroy = with(|g| g.destroy_menu(menu))?;
        if let Some(f) = destroy {
            crate::client::callbacks::Call::Void(f).run();
        }
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutGetMenu() -> c_int {
    entry(0, || with(|g| g.get_menu()))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetMenu(menu: c_int) {
    entry((), || with(|g| g.set_menu(menu)))
}

/// # Safety
/// `label` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutAddMenuEntry(label: *const c_char, value: c_int) {
    entry((), || {
        // SAFETY: `label` is null or a C string (this function's contract).
        let label = unsafe { text(label) }.unwrap_or_default();
        with(|g| g.add_menu_entry("glutAddMenuEntry", &label, EntryKind::Value(value)))
    })
}

/// # Safety
/// `label` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutAddSubMenu(label: *const c_char, subMenu: c_int) {
    entry((), || {
        // SAFETY: `label` is null or a C string (this function's contract).
        let label = unsafe { text(label) }.unwrap_or_default();
        with(|g| g.add_menu_entry("glutAddSubMenu", &label, EntryKind::SubMenu(subMenu)))
    })
}

/// # Safety
/// `label` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutChangeToMenuEntry(item: c_int, label: *const c_char, value: c_int) {
    entry((), || {
        // SAFETY: `label` is null or a C string (this function's contract).
        let label = unsafe { text(label) }.unwrap_or_default();
        with(|g| g.change_menu_item("glutChangeToMenuEntry", item, &label, EntryKind::Value(value)))
    })
}

/// # Safety
/// `label` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutChangeToSubMenu(item: c_int, label: *const c_char, value: c_int) {
    entry((), || {
        // SAFETY: `label` is null or a C string (this function's contract).
        let label = unsafe { text(label) }.unwrap_or_default();
        with(|g| g.change_menu_item("glutChangeToSubMenu", item, &label, EntryKind::SubMenu(value)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutRemoveMenuItem(item: c_int) {
    entry((), || with(|g| g.remove_menu_item(item)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutAttachMenu(button: c_int) {
    entry((), || with(|g| g.attach_menu(button, true)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutDetachMenu(button: c_int) {
    entry((), || with(|g| g.attach_menu(button, false)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetMenuData(data: *mut c_void) {
    entry((), || with(|g| g.set_menu_data(data as usize)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutGetMenuData() -> *mut c_void {
    entry(std::ptr::null_mut(), || {
        with(|g| g.menu_data()).map(|d| d as *mut c_void)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMenuDestroyFunc(callback: Option<unsafe extern "C" fn()>) {
    entry((), || with(|g| g.set_menu_destroy_func(callback.map(Into::into))))
}

/// Menus are never drawn headless, so their font does not matter.
#[unsafe(no_mangle)]
pub extern "C" fn glutSetMenuFont(menuID: c_int, font: *mut c_void) {
    let _ = (menuID, font);
    entry((), || with(|g| g.require_init("glutSetMenuFont")))
}

// ---- geometric shapes ---------------------------------------------------------

use crate::glut::shapes::{self, Mesh, ShapeResult};
use crate::glut::teapot::{self, Piece};

/// Draws a shape after freeglut's FREEGLUT_EXIT_IF_NOT_INITIALISED check.
fn draw_shape(function: &'static str, make: impl FnOnce() -> ShapeResult) {
    entry((), || {
        let show_normals = with(|g| g.require_init(function).map(|()| g.options.visualize_normals != 0))?;
        let mesh = make().map_err(|e| GlutError::new(e.message()))?;
        if mesh.vertices.len() > 65535 {
            with(|g| {
                g.warn(format!(
                    "{function}: too many slices or stacks requested, indices will wrap"
                ))
            });
        }
        shapes::draw(&mesh, show_normals);
        Ok(())
    })
}

fn draw_mesh(function: &'static str, make: impl FnOnce() -> Mesh) {
    draw_shape(function, || Ok(make()));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSolidSphere(radius: f64, slices: GLint, stacks: GLint) {
    draw_shape("glutSolidSphere", || shapes::sphere(radius, slices, stacks, false));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWireSphere(radius: f64, slices: GLint, stacks: GLint) {
    draw_shape("glutWireSphere", || shapes::sphere(radius, slices, stacks, true));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSolidCone(base: f64, height: f64, slices: GLint, stacks: GLint) {
    draw_shape("glutSolidCone", || shapes::cone(base, height, slices, stacks, false));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWireCone(base: f64, height: f64, slices: GLint, stacks: GLint) {
    draw_shape("glutWireCone", || shapes::cone(base, height, slices, stacks, true));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSolidCylinder(radius: f64, height: f64, slices: GLint, stacks: GLint) {
    draw_shape("glutSolidCylinder", || {
        shapes::cylinder(radius, height, slices, stacks, false)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWireCylinder(radius: f64, height: f64, slices: GLint, stacks: GLint) {
    draw_shape("glutWireCylinder", || {
        shapes::cylinder(radius, height, slices, stacks, true)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTorus(innerRadius: f64, outerRadius: f64, sides: GLint, rings: GLint) {
    draw_shape("glutSolidTorus", || {
        shapes::torus(innerRadius, outerRadius, sides, rings, false)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWireTorus(innerRadius: f64, outerRadius: f64, sides: GLint, rings: GLint) {
    draw_shape("glutWireTorus", || {
        shapes::torus(innerRadius, outerRadius, sides, rings, true)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSolidCube(size: f64) {
    draw_mesh("glutSolidCube", || shapes::cube(size, false));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWireCube(size: f64) {
    draw_mesh("glutWireCube", || shapes::cube(size, true));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTetrahedron() {
    draw_mesh("glutSolidTetrahedron", || shapes::tetrahedron(false));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWireTetrahedron() {
    draw_mesh("glutWireTetrahedron", || shapes::tetrahedron(true));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSolidOctahedron() {
    draw_mesh("glutSolidOctahedron", || shapes::octahedron(false));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWireOctahedron() {
    draw_mesh("glutWireOctahedron", || shapes::octahedron(true));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSolidDodecahedron() {
    draw_mesh("glutSolidDodecahedron", || shapes::dodecahedron(false));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWireDodecahedron() {
    draw_mesh("glutWireDodecahedron", || shapes::dodecahedron(true));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSolidIcosahedron() {
    draw_mesh("glutSolidIcosahedron", || shapes::icosahedron(false));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWireIcosahedron() {
    draw_mesh("glutWireIcosahedron", || shapes::icosahedron(true));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSolidRhombicDodecahedron() {
    draw_mesh("glutSolidRhombicDodecahedron", || shapes::rhombic_dodecahedron(false));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWireRhombicDodecahedron() {
    draw_mesh("glutWireRhombicDodecahedron", || shapes::rhombic_dodecahedron(true));
}

/// Reads a sponge's offset (a null pointer is taken as the origin, where
/// freeglut would crash).
///
/// # Safety
/// `offset` must be null or point to three doubles.
unsafe fn sponge_offset(offset: *mut f64) -> [f64; 3] {
    if offset.is_null() {
        return [0.0; 3];
    }
    // SAFETY: the prototype takes `double offset[3]`: three readable doubles.
    unsafe { std::ptr::read_unaligned(offset.cast::<[f64; 3]>()) }
}

/// # Safety
/// `offset` must be null or point to three doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutSolidSierpinskiSponge(num_levels: c_int, offset: *mut f64, scale: f64) {
    // SAFETY: `offset` is null or three doubles (this function's contract).
    let offset = unsafe { sponge_offset(offset) };
    draw_mesh("glutSolidSierpinskiSponge", || {
        shapes::sierpinski_sponge(num_levels, offset, scale, false)
    });
}

/// # Safety
/// `offset` must be null or point to three doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutWireSierpinskiSponge(num_levels: c_int, offset: *mut f64, scale: f64) {
    // SAFETY: `offset` is null or three doubles (this function's contract).
    let offset = unsafe { sponge_offset(offset) };
    draw_mesh("glutWireSierpinskiSponge", || {
        shapes::sierpinski_sponge(num_levels, offset, scale, true)
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTeapot(size: f64) {
    draw_mesh("glutSolidTeapot", || teapot::teaset(Piece::Teapot, size, false));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWireTeapot(size: f64) {
    draw_mesh("glutWireTeapot", || teapot::teaset(Piece::Teapot, size, true));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTeacup(size: f64) {
    draw_mesh("glutSolidTeacup", || teapot::teaset(Piece::Teacup, size, false));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWireTeacup(size: f64) {
    draw_mesh("glutWireTeacup", || teapot::teaset(Piece::Teacup, size, true));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTeaspoon(size: f64) {
    draw_mesh("glutSolidTeaspoon", || teapot::teaset(Piece::Teaspoon, size, false));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWireTeaspoon(size: f64) {
    draw_mesh("glutWireTeaspoon", || teapot::teaset(Piece::Teaspoon, size, true));
}

// ---- fonts ----------------------------------------------------------------------
//
// A font handle is the address of one of these data symbols (freeglut's
// `GLUT_BITMAP_HELVETICA_18` is `((void *) &glutBitmapHelvetica18)`); their
// contents are never used. A program linked against them may hold its own
// copy of a symbol (a copy relocation), so a handle is compared both with
// softgl's address and with the one the dynamic linker gives the name.

use crate::abi::types::GLfloat;
use crate::glut::fonts::{self, FontId};

#[unsafe(no_mangle)]
pub static mut glutStrokeRoman: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
pub static mut glutStrokeMonoRoman: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
pub static mut glutBitmap9By15: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
pub static mut glutBitmap8By13: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
pub static mut glutBitmapTimesRoman10: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
pub static mut glutBitmapTimesRoman24: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
pub static mut glutBitmapHelvetica10: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
pub static mut glutBitmapHelvetica12: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
pub static mut glutBitmapHelvetica18: *mut c_void = std::ptr::null_mut();

/// Every address that names a font.
fn font_handles() -> &'static [(usize, FontId)] {
    static HANDLES: std::sync::OnceLock<Vec<(usize, FontId)>> = std::sync::OnceLock::new();
    HANDLES.get_or_init(|| {
        let own: [(&str, *const *mut c_void, FontId); 9] = [
            ("glutBitmap8By13", &raw const glutBitmap8By13, FontId::Bitmap(0)),
            ("glutBitmap9By15", &raw const glutBitmap9By15, FontId::Bitmap(1)),
            (
                "glutBitmapTimesRoman10",
                &raw const glutBitmapTimesRoman10,
                FontId::Bitmap(2),
            ),
            (
                "glutBitmapTimesRoman24",
                &raw const glutBitmapTimesRoman24,
                FontId::Bitmap(3),
            ),
            (
                "glutBitmapHelvetica10",
                &raw const glutBitmapHelvetica10,
                FontId::Bitmap(4),
            ),
            (
                "glutBitmapHelvetica12",
                &raw const glutBitmapHelvetica12,
                FontId::Bitmap(5),
            ),
            (
                "glutBitmapHelvetica18",
                &raw const glutBitmapHelvetica18,
                FontId::Bitmap(6),
            ),
            ("glutStrokeRoman", &raw const glutStrokeRoman, FontId::Stroke(0)),
            ("glutStrokeMonoRoman", &raw const glutStrokeMonoRoman, FontId::Stroke(1)),
        ];
        let mut handles = Vec::new();
        for (name, address, id) in own {
            handles.push((address as usize, id));
            if let Some(p) = crate::client::symbol(name) {
                handles.push((p as usize, id));
            }
        }
        handles
    })
}

fn font_by_handle(font: *mut c_void) -> Option<FontId> {
    font_handles()
        .iter()
        .find(|&&(address, _)| address == font as usize)
        .map(|&(_, id)| id)
}

/// The bitmap font of a handle, or freeglut's warning.
fn bitmap_font(function: &str, font: *mut c_void) -> GlutResult<Option<&'static fonts::BitmapFont>> {
    with(|g| g.require_init(function))?;
    match font_by_handle(font) {
        Some(FontId::Bitmap(i)) => Ok(Some(&fonts::bitmap_fonts()[i])),
        _ => {
            with(|g| {
                g.warn(format!(
                    "{function}: bitmap font 0x{:08x} not found. Make sure you're not passing a stroke font.",
                    font as usize as u32
                ))
            });
            Ok(None)
        }
    }
}

/// The stroke font of a handle, or freeglut's warning.
fn stroke_font(function: &str, font: *mut c_void) -> GlutResult<Option<&'static fonts::StrokeFont>> {
    with(|g| g.require_init(function))?;
    match font_by_handle(font) {
        Some(FontId::Stroke(i)) => Ok(Some(&fonts::stroke_fonts()[i])),
        _ => {
            with(|g| {
                g.warn(format!(
                    "{function}: stroke font 0x{:08x} not found. Make sure you're not passing a bitmap font.",
                    font as usize as u32
                ))
            });
            Ok(None)
        }
    }
}

/// A C string argument as bytes (empty for a null pointer).
///
/// # Safety
/// `p` must be null or point to a NUL-terminated string that outlives `'a`.
unsafe fn bytes<'a>(p: *const c_uchar) -> &'a [u8] {
    if p.is_null() {
        return &[];
    }
    // SAFETY: the caller passes a NUL-terminated string, as the C prototype requires.
    unsafe { CStr::from_ptr(p.cast::<c_char>()) }.to_bytes()
}

#[unsafe(no_mangle)]
pub extern "C" fn glutBitmapCharacter(font: *mut c_void, character: c_int) {
    entry((), || {
        if let Some(f) = bitmap_font("glutBitmapCharacter", font)? {
            fonts::bitmap_character(f, character);
        }
        Ok(())
    })
}

/// # Safety
/// `string` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutBitmapString(font: *mut c_void, string: *const c_uchar) {
    // SAFETY: `string` is null or a C string (this function's contract).
    let string = unsafe { bytes(string) };
    entry((), || {
        if let Some(f) = bitmap_font("glutBitmapString", font)? {
            fonts::bitmap_string(f, string);
        }
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutBitmapWidth(font: *mut c_void, character: c_int) -> c_int {
    entry(0, || {
        with(|g| g.require_init("glutBitmapWidth"))?;
        if !(1..256).contains(&character) {
            return Ok(0);
        }
        Ok(bitmap_font("glutBitmapWidth", font)?.map_or(0, |f| fonts::bitmap_width(f, character)))
    })
}

/// # Safety
/// `string` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutBitmapLength(font: *mut c_void, string: *const c_uchar) -> c_int {
    // SAFETY: `string` is null or a C string (this function's contract).
    let string = unsafe { bytes(string) };
    entry(0, || {
        Ok(bitmap_font("glutBitmapLength", font)?.map_or(0, |f| fonts::bitmap_length(f, string)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutBitmapHeight(font: *mut c_void) -> c_int {
    entry(0, || Ok(bitmap_font("glutBitmapHeight", font)?.map_or(0, |f| f.height)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutStrokeCharacter(font: *mut c_void, character: c_int) {
    entry((), || {
        if let Some(f) = stroke_font("glutStrokeCharacter", font)? {
            let join_dots = with(|g| g.options.stroke_join_dots != 0);
            fonts::stroke_character(f, character, join_dots);
        }
        Ok(())
    })
}

/// # Safety
/// `string` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutStrokeString(font: *mut c_void, string: *const c_uchar) {
    // SAFETY: `string` is null or a C string (this function's contract).
    let string = unsafe { bytes(string) };
    entry((), || {
        if let Some(f) = stroke_font("glutStrokeString", font)? {
            fonts::stroke_string(f, string);
        }
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutStrokeWidthf(font: *mut c_void, character: c_int) -> GLfloat {
    entry(0.0, || {
        Ok(stroke_font("glutStrokeWidth", font)?.map_or(0.0, |f| fonts::stroke_width(f, character)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutStrokeWidth(font: *mut c_void, character: c_int) -> c_int {
    fonts::round_width(glutStrokeWidthf(font, character))
}

/// # Safety
/// `string` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutStrokeLengthf(font: *mut c_void, string: *const c_uchar) -> GLfloat {
    // SAFETY: `string` is null or a C string (this function's contract).
    let string = unsafe { bytes(string) };
    entry(0.0, || {
        Ok(stroke_font("glutStrokeLength", font)?.map_or(0.0, |f| fonts::stroke_length(f, string)))
    })
}

/// # Safety
/// `string` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutStrokeLength(font: *mut c_void, string: *const c_uchar) -> c_int {
    // SAFETY: the same contract as this function's.
    fonts::round_width(unsafe { glutStrokeLengthf(font, string) })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutStrokeHeight(font: *mut c_void) -> GLfloat {
    entry(0.0, || {
        Ok(stroke_font("glutStrokeHeight", font)?.map_or(0.0, |f| f.height))
    })
}

// ---- freeglut functions for what a headless GLUT does not have ----------
//
// Colour-index colormaps, overlays, input devices other than keyboard and
// mouse, video resizing, mobile-platform lifecycle callbacks and GL 2+
// shader attribute locations for the shapes. Each behaves as freeglut 3.4
// does on an X11 RGBA window without such devices: callbacks are accepted
// but never called (glutDeviceGet reports no such device), queries answer
// "not possible". Game mode makes a window of the asked size. Like
// freeglut, the overlay, video-resize and vertex-attribute functions do not
// check for glutInit (tests/errors_table.rs compares them all with freeglut).

/// The check every one of them starts with (freeglut's
/// FREEGLUT_EXIT_IF_NOT_INITIALISED).
fn initialised(function: &'static str) -> GlutResult<()> {
    with(|g| g.require_init(function))
}

/// glutSetColor: a window of softgl is RGBA, with no colormap to change
/// (freeglut on an RGBA window changes nothing either).
#[unsafe(no_mangle)]
pub extern "C" fn glutSetColor(color: c_int, red: GLfloat, green: GLfloat, blue: GLfloat) {
    let _ = (color, red, green, blue);
    entry((), || initialised("glutSetColor"))
}

/// glutGetColor: -1 for every cell, as freeglut answers on an RGBA window.
#[unsafe(no_mangle)]
pub extern "C" fn glutGetColor(color: c_int, component: c_int) -> GLfloat {
    let _ = (color, component);
    entry(-1.0, || initialised("glutGetColor").map(|()| -1.0))
}

/// glutCopyColormap: there are no colormaps to copy; says so, as freeglut
/// does on X11.
#[unsafe(no_mangle)]
pub extern "C" fn glutCopyColormap(window: c_int) {
    let _ = window;
    entry((), || {
        initialised("glutCopyColormap")?;
        with(|g| g.warn("glutCopyColormap not implemented yet"));
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutEstablishOverlay() {
    entry((), || Ok(()))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutRemoveOverlay() {
    entry((), || Ok(()))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutUseLayer(layer: GLenum) {
    let _ = layer;
    entry((), || Ok(()))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutPostOverlayRedisplay() {
    entry((), || Ok(()))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutPostWindowOverlayRedisplay(window: c_int) {
    let _ = window;
    entry((), || Ok(()))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutShowOverlay() {
    entry((), || Ok(()))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutHideOverlay() {
    entry((), || Ok(()))
}

/// glutLayerGet: no overlay is possible; the normal layer is in use.
#[unsafe(no_mangle)]
pub extern "C" fn glutLayerGet(query: GLenum) -> c_int {
    use crate::abi::glut as g;
    entry(-1, || {
        initialised("glutLayerGet")?;
        Ok(match query as c_int {
            g::GLUT_OVERLAY_POSSIBLE | g::GLUT_HAS_OVERLAY | g::GLUT_TRANSPARENT_INDEX => 0,
            g::GLUT_LAYER_IN_USE => g::GLUT_NORMAL,
            g::GLUT_NORMAL_DAMAGED => 0,
            g::GLUT_OVERLAY_DAMAGED => -1,
            other => {
                with(|g| g.warn(format!("glutLayerGet(): missing enum handle {other}")));
                -1
            }
        })
    })
}

/// Registers a callback for a device a headless GLUT never has: accepted,
/// never called.
pub(super) fn device_callback(function: &'static str) {
    entry((), || initialised(function))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutOverlayDisplayFunc(callback: Option<unsafe extern "C" fn()>) {
    let _ = callback;
    device_callback("glutOverlayDisplayFunc");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSpaceballMotionFunc(callback: Option<unsafe extern "C" fn(c_int, c_int, c_int)>) {
    let _ = callback;
    device_callback("glutSpaceballMotionFunc");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSpaceballRotateFunc(callback: Option<unsafe extern "C" fn(c_int, c_int, c_int)>) {
    let _ = callback;
    device_callback("glutSpaceballRotateFunc");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSpaceballButtonFunc(callback: Option<unsafe extern "C" fn(c_int, c_int)>) {
    let _ = callback;
    device_callback("glutSpaceballButtonFunc");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutButtonBoxFunc(callback: Option<unsafe extern "C" fn(c_int, c_int)>) {
    let _ = callback;
    device_callback("glutButtonBoxFunc");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutDialsFunc(callback: Option<unsafe extern "C" fn(c_int, c_int)>) {
    let _ = callback;
    device_callback("glutDialsFunc");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutTabletMotionFunc(callback: Option<unsafe extern "C" fn(c_int, c_int)>) {
    let _ = callback;
    device_callback("glutTabletMotionFunc");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutTabletButtonFunc(callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int)>) {
    let _ = callback;
    device_callback("glutTabletButtonFunc");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutJoystickFunc(
    callback: Option<unsafe extern "C" fn(c_uint, c_int, c_int, c_int)>,
    poll_interval: c_int,
) {
    let _ = (callback, poll_interval);
    device_callback("glutJoystickFunc");
}

/// glutForceJoystickFunc: there is no joystick to poll.
#[unsafe(no_mangle)]
pub extern "C" fn glutForceJoystickFunc() {
    device_callback("glutForceJoystickFunc");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiEntryFunc(callback: Option<unsafe extern "C" fn(c_int, c_int)>) {
    let _ = callback;
    device_callback("glutMultiEntryFunc");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiButtonFunc(callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int, c_int)>) {
    let _ = callback;
    device_callback("glutMultiButtonFunc");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiMotionFunc(callback: Option<unsafe extern "C" fn(c_int, c_int, c_int)>) {
    let _ = callback;
    device_callback("glutMultiMotionFunc");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiPassiveFunc(callback: Option<unsafe extern "C" fn(c_int, c_int, c_int)>) {
    let _ = callback;
    device_callback("glutMultiPassiveFunc");
}

/// glutInitContextFunc and glutAppStatusFunc: the lifecycle callbacks of
/// mobile platforms, which a desktop freeglut never calls either.
#[unsafe(no_mangle)]
pub extern "C" fn glutInitContextFunc(callback: Option<unsafe extern "C" fn()>) {
    let _ = callback;
    device_callback("glutInitContextFunc");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutAppStatusFunc(callback: Option<unsafe extern "C" fn(c_int)>) {
    let _ = callback;
    device_callback("glutAppStatusFunc");
}

/// glutSetVertexAttrib*: attribute locations for the shapes under GL 2+
/// shaders; softgl's shapes draw with fixed-function GL 1.x, which ignores
/// them (as freeglut does while no location is set).
#[unsafe(no_mangle)]
pub extern "C" fn glutSetVertexAttribCoord3(attrib: GLint) {
    let _ = attrib;
    entry((), || Ok(()));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetVertexAttribNormal(attrib: GLint) {
    let _ = attrib;
    entry((), || Ok(()));
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetVertexAttribTexCoord2(attrib: GLint) {
    let _ = attrib;
    entry((), || Ok(()));
}

/// glutGetModeValues: no display mode has alternatives here (no
/// multisampling, no aux buffers): `*size` = 0 and no array.
///
/// # Safety
/// `size` must be null or point to a writable `int`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutGetModeValues(mode: GLenum, size: *mut c_int) -> *mut c_int {
    let _ = mode;
    entry(std::ptr::null_mut(), || {
        initialised("glutGetModeValues")?;
        if !size.is_null() {
            // SAFETY: a non-null `size` points at the caller's int, as the
            // freeglut API requires.
            unsafe { size.write(0) };
        }
        Ok(std::ptr::null_mut())
    })
}

/// glutVideoResizeGet: video resizing is not possible (0 for every query).
#[unsafe(no_mangle)]
pub extern "C" fn glutVideoResizeGet(query: GLenum) -> c_int {
    let _ = query;
    entry(0, || Ok(0))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetupVideoResizing() {
    entry((), || Ok(()))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutStopVideoResizing() {
    entry((), || Ok(()))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutVideoResize(x: c_int, y: c_int, width: c_int, height: c_int) {
    let _ = (x, y, width, height);
    entry((), || Ok(()))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutVideoPan(x: c_int, y: c_int, width: c_int, height: c_int) {
    let _ = (x, y, width, height);
    entry((), || Ok(()))
}

/// glutGameModeString: `[WxH][:BITS][@HZ]`.
///
/// # Safety
/// `string` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutGameModeString(string: *const c_char) {
    entry((), || {
        initialised("glutGameModeString")?;
        // SAFETY: `string` is null or a C string (this function's contract).
        let spec = unsafe { text(string) }.unwrap_or_default();
        match glut::state::GameMode::parse(&spec) {
            Some(mode) => with(|g| {
                g.game_mode = glut::state::GameMode {
                    window: g.game_mode.window,
                    ..mode
                }
            }),
            None => with(|g| {
                g.warn(format!(
                    // freeglut's words
                    "unable to parse game mode string `{spec}'"
                ))
            }),
        }
        Ok(())
    })
}

/// glutEnterGameMode: a window of the game mode's size (the screen's when
/// none was asked for), drawn and captured like any other. (freeglut changes
/// the screen's resolution for it, and refuses where it cannot, as on Xvfb;
/// a headless screen has any size.)
#[unsafe(no_mangle)]
pub extern "C" fn glutEnterGameMode() -> c_int {
    entry(0, || {
        initialised("glutEnterGameMode")?;
        if let Some(old) = with(|g| g.game_mode.window.take()) {
            mainloop::destroy_window(old);
        }
        with(|g| {
            let (w, h) = g
                .game_mode
                .size
                .unwrap_or((glut::query::SCREEN_WIDTH, glut::query::SCREEN_HEIGHT));
            let saved = g.init.size;
            g.init_window_size(w, h);
            let id = g.create_window("FREEGLUT");
            g.init.size = saved;
            let id = id?;
            g.game_mode.window = Some(id);
            Ok(id)
        })
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutLeaveGameMode() {
    entry((), || {
        initialised("glutLeaveGameMode")?;
        if let Some(id) = with(|g| g.game_mode.window.take()) {
            mainloop::destroy_window(id);
        }
        Ok(())
    })
}

/// glutGameModeGet: what was asked for (-1 where nothing was), as freeglut.
#[unsafe(no_mangle)]
pub extern "C" fn glutGameModeGet(query: GLenum) -> c_int {
    use crate::abi::glut as g;
    entry(-1, || {
        initialised("glutGameModeGet")?;
        with(|gl| {
            let mode = gl.game_mode;
            let active = mode.window.is_some_and(|id| gl.windows.contains_key(&id));
            Ok(match query as c_int {
                g::GLUT_GAME_MODE_ACTIVE => active as c_int,
                g::GLUT_GAME_MODE_POSSIBLE => mode.size.is_some() as c_int,
                g::GLUT_GAME_MODE_WIDTH => mode.size.map_or(-1, |s| s.0),
                g::GLUT_GAME_MODE_HEIGHT => mode.size.map_or(-1, |s| s.1),
                g::GLUT_GAME_MODE_PIXEL_DEPTH => mode.depth.unwrap_or(-1),
                g::GLUT_GAME_MODE_REFRESH_RATE => mode.rate.unwrap_or(-1),
                // the screen is never switched to another mode
                g::GLUT_GAME_MODE_DISPLAY_CHANGED => 0,
                other => {
                    gl.warn(format!("glutGameModeGet(): missing enum handle {other}"));
                    -1
                }
            })
        })
    })
}
