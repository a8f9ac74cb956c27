//! The program's callbacks: their C types, and the one place that calls them.
//!
//! GLUT state is never locked while a callback runs (a callback calls GLUT
//! again), so the main loop first copies the function pointer and its
//! arguments into a [`Call`] and runs it afterwards.

use core::ffi::{c_char, c_int, c_uchar, c_void};

pub type VoidFn = unsafe extern "C" fn();
pub type IntFn = unsafe extern "C" fn(c_int);
pub type Int2Fn = unsafe extern "C" fn(c_int, c_int);
pub type Int3Fn = unsafe extern "C" fn(c_int, c_int, c_int);
pub type Int4Fn = unsafe extern "C" fn(c_int, c_int, c_int, c_int);
pub type KeyFn = unsafe extern "C" fn(c_uchar, c_int, c_int);
/// `void (*)(const char *fmt, va_list ap)` of glutInitErrorFunc/WarningFunc;
/// a `va_list` parameter is passed as a pointer on x86_64.
pub type MessageFn = unsafe extern "C" fn(*const c_char, *mut c_void);

/// A callback with its arguments, ready to run.
#[derive(Clone, Copy, Debug)]
pub enum Call {
    Void(VoidFn),
    Int(IntFn, c_int),
    Int2(Int2Fn, c_int, c_int),
    Int3(Int3Fn, c_int, c_int, c_int),
    Int4(Int4Fn, c_int, c_int, c_int, c_int),
    Key(KeyFn, c_uchar, c_int, c_int),
}

impl Call {
    /// Runs the callback (with no GLUT lock held).
    pub fn run(self) {
        // SAFETY: each pointer was registered by the program through the
        // glut*Func entry point whose C prototype has exactly this type, and
        // is called with plain integer arguments.
        unsafe {
            match self {
                Call::Void(f) => f(),
                Call::Int(f, a) => f(a),
                Call::Int2(f, a, b) => f(a, b),
                Call::Int3(f, a, b, c) => f(a, b, c),
                Call::Int4(f, a, b, c, d) => f(a, b, c, d),
                Call::Key(f, k, x, y) => f(k, x, y),
            }
        }
    }
}

/// Calls a glutInitErrorFunc/glutInitWarningFunc handler with the format
/// `"%s"` and a `va_list` holding `message`, as if GLUT had called it with a
/// printf-style message. Returns false where softgl cannot build a `va_list`
/// (then the caller prints the message itself).
pub fn call_message_fn(f: MessageFn, message: &str) -> bool {
    let Ok(text) = std::ffi::CString::new(message.replace('\0', " ")) else {
        return false;
    };
    call_with_va_list(f, &text)
}

#[cfg(all(target_arch = "x86_64", not(target_os = "windows")))]
fn call_with_va_list(f: MessageFn, text: &std::ffi::CStr) -> bool {
    /// The System V x86_64 `va_list` element.
    #[repr(C)]
    struct VaListTag {
        gp_offset: u32,
        fp_offset: u32,
        overflow_arg_area: *mut c_void,
        reg_save_area: *mut c_void,
    }
    // One pointer argument, for "%s", in the stack area; the offsets say all
    // six integer and eight vector registers were used up, so va_arg reads
    // from the stack area only and never touches reg_save_area.
    let mut stack_args: [u64; 2] = [text.as_ptr() as u64, 0];
    let mut ap = VaListTag {
        gp_offset: 48,
        fp_offset: 48 + 8 * 16,
        overflow_arg_area: stack_args.as_mut_ptr() as *mut c_void,
        reg_save_area: std::ptr::null_mut(),
    };
    // SAFETY: `f` has the C type `void (*)(const char *, va_list)`, which on
    // this ABI receives a pointer to one VaListTag; the format and the
    // argument it names outlive the call.
    unsafe { f(c"%s".as_ptr(), &mut ap as *mut VaListTag as *mut c_void) };
    true
}

#[cfg(not(all(target_arch = "x86_64", not(target_os = "windows"))))]
fn call_with_va_list(_f: MessageFn, _text: &std::ffi::CStr) -> bool {
    false
}
