//! freeglut 3.4's `glut*FuncUcall` entry points (`GL/freeglut_ucall.h`):
//! each registers a callback that is called with the user-data pointer given
//! here as its last argument. They share the plain functions' state, so a
//! Ucall registration replaces a plain one and the other way round; the
//! callbacks of devices a headless GLUT never has are accepted and never
//! called, as with the plain functions.
#![allow(non_snake_case)]

use core::ffi::{c_char, c_int, c_uchar, c_uint, c_void};

use super::glut::{device_callback, entry, null_callback, va_list};
use crate::client::callbacks::Handler;
use crate::glut::menu::MenuStatusKind;
use crate::glut::with;

/// The stored form of a Ucall registration.
fn user<F, U>(callback: Option<U>, data: *mut c_void) -> Option<Handler<F, U>> {
    callback.map(|f| Handler::User(f, data as usize))
}

// ---- window callbacks -------------------------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn glutDisplayFuncUcall(callback: Option<unsafe extern "C" fn(*mut c_void)>, user_data: *mut c_void) {
    entry((), || {
        with(|g| {
            g.require_init("glutDisplayFuncUcall")?;
            if callback.is_none() {
                return Err(null_callback("display"));
            }
            g.set_callback("glutDisplayFuncUcall", |c| c.display = user(callback, user_data))
        })
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutReshapeFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| g.set_callback("glutReshapeFuncUcall", |c| c.reshape = user(callback, user_data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutKeyboardFuncUcall(
    callback: Option<unsafe extern "C" fn(c_uchar, c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| g.set_callback("glutKeyboardFuncUcall", |c| c.keyboard = user(callback, user_data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutKeyboardUpFuncUcall(
    callback: Option<unsafe extern "C" fn(c_uchar, c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| g.set_callback("glutKeyboardUpFuncUcall", |c| c.keyboard_up = user(callback, user_data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSpecialFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| g.set_callback("glutSpecialFuncUcall", |c| c.special = user(callback, user_data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSpecialUpFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| g.set_callback("glutSpecialUpFuncUcall", |c| c.special_up = user(callback, user_data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMouseFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| g.set_callback("glutMouseFuncUcall", |c| c.mouse = user(callback, user_data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMotionFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| g.set_callback("glutMotionFuncUcall", |c| c.motion = user(callback, user_data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutPassiveMotionFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| {
            g.set_callback("glutPassiveMotionFuncUcall", |c| {
                c.passive_motion = user(callback, user_data)
            })
        })
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutEntryFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| g.set_callback("glutEntryFuncUcall", |c| c.entry = user(callback, user_data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutVisibilityFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| g.set_callback("glutVisibilityFuncUcall", |c| c.visibility = user(callback, user_data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWindowStatusFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| {
            g.set_callback("glutWindowStatusFuncUcall", |c| {
                c.window_status = user(callback, user_data)
            })
        })
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutCloseFuncUcall(callback: Option<unsafe extern "C" fn(*mut c_void)>, user_data: *mut c_void) {
    entry((), || {
        with(|g| g.set_callback("glutCloseFuncUcall", |c| c.close = user(callback, user_data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWMCloseFuncUcall(callback: Option<unsafe extern "C" fn(*mut c_void)>, user_data: *mut c_void) {
    entry((), || {
        with(|g| g.set_callback("glutWMCloseFuncUcall", |c| c.close = user(callback, user_data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMouseWheelFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| g.set_callback("glutMouseWheelFuncUcall", |c| c.mouse_wheel = user(callback, user_data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutPositionFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| g.set_callback("glutPositionFuncUcall", |c| c.position = user(callback, user_data)))
    })
}

// ---- global callbacks -------------------------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn glutIdleFuncUcall(callback: Option<unsafe extern "C" fn(*mut c_void)>, user_data: *mut c_void) {
    entry((), || with(|g| g.set_idle(user(callback, user_data))))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutTimerFuncUcall(
    time: c_uint,
    callback: Option<unsafe extern "C" fn(c_int, *mut c_void)>,
    value: c_int,
    user_data: *mut c_void,
) {
    entry((), || with(|g| g.add_timer(time, user(callback, user_data), value)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMenuStatusFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| g.set_menu_status(user(callback, user_data), None, MenuStatusKind::Status))
    })
}

/// `callback` is `void (*)(const char *fmt, va_list ap, void *user_data)`.
#[unsafe(no_mangle)]
pub extern "C" fn glutInitErrorFuncUcall(
    callback: Option<unsafe extern "C" fn(fmt: *const c_char, ap: va_list, user_data: *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| g.error_fn = user(callback, user_data));
        Ok(())
    })
}

/// `callback` is `void (*)(const char *fmt, va_list ap, void *user_data)`.
#[unsafe(no_mangle)]
pub extern "C" fn glutInitWarningFuncUcall(
    callback: Option<unsafe extern "C" fn(fmt: *const c_char, ap: va_list, user_data: *mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || {
        with(|g| g.warning_fn = user(callback, user_data));
        Ok(())
    })
}

// ---- menus ------------------------------------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn glutCreateMenuUcall(
    callback: Option<unsafe extern "C" fn(c_int, *mut c_void)>,
    user_data: *mut c_void,
) -> c_int {
    entry(0, || with(|g| g.create_menu(user(callback, user_data))))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMenuDestroyFuncUcall(
    callback: Option<unsafe extern "C" fn(*mut c_void)>,
    user_data: *mut c_void,
) {
    entry((), || with(|g| g.set_menu_destroy_func(user(callback, user_data))))
}

// ---- devices a headless GLUT never has ----------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn glutOverlayDisplayFuncUcall(
    callback: Option<unsafe extern "C" fn(*mut c_void)>,
    user_data: *mut c_void,
) {
    let _ = (callback, user_data);
    device_callback("glutOverlayDisplayFuncUcall");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSpaceballMotionFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    let _ = (callback, user_data);
    device_callback("glutSpaceballMotionFuncUcall");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSpaceballRotateFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    let _ = (callback, user_data);
    device_callback("glutSpaceballRotateFuncUcall");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSpaceballButtonFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    let _ = (callback, user_data);
    device_callback("glutSpaceballButtonFuncUcall");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutButtonBoxFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    let _ = (callback, user_data);
    device_callback("glutButtonBoxFuncUcall");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutDialsFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    let _ = (callback, user_data);
    device_callback("glutDialsFuncUcall");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutTabletMotionFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    let _ = (callback, user_data);
    device_callback("glutTabletMotionFuncUcall");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutTabletButtonFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    let _ = (callback, user_data);
    device_callback("glutTabletButtonFuncUcall");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiEntryFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    let _ = (callback, user_data);
    device_callback("glutMultiEntryFuncUcall");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiButtonFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    let _ = (callback, user_data);
    device_callback("glutMultiButtonFuncUcall");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiMotionFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    let _ = (callback, user_data);
    device_callback("glutMultiMotionFuncUcall");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiPassiveFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, c_int, c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    let _ = (callback, user_data);
    device_callback("glutMultiPassiveFuncUcall");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutInitContextFuncUcall(
    callback: Option<unsafe extern "C" fn(*mut c_void)>,
    user_data: *mut c_void,
) {
    let _ = (callback, user_data);
    device_callback("glutInitContextFuncUcall");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutAppStatusFuncUcall(
    callback: Option<unsafe extern "C" fn(c_int, *mut c_void)>,
    user_data: *mut c_void,
) {
    let _ = (callback, user_data);
    device_callback("glutAppStatusFuncUcall");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutJoystickFuncUcall(
    callback: Option<unsafe extern "C" fn(c_uint, c_int, c_int, c_int, *mut c_void)>,
    poll_interval: c_int,
    user_data: *mut c_void,
) {
    let _ = (callback, poll_interval, user_data);
    device_callback("glutJoystickFuncUcall");
}
