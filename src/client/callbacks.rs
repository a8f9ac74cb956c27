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

/// The same callbacks as freeglut 3.4's `glut*FuncUcall` functions register
/// them: the user data given at registration comes last.
pub type VoidUFn = unsafe extern "C" fn(*mut c_void);
pub type IntUFn = unsafe extern "C" fn(c_int, *mut c_void);
pub type Int2UFn = unsafe extern "C" fn(c_int, c_int, *mut c_void);
pub type Int3UFn = unsafe extern "C" fn(c_int, c_int, c_int, *mut c_void);
pub type Int4UFn = unsafe extern "C" fn(c_int, c_int, c_int, c_int, *mut c_void);
pub type KeyUFn = unsafe extern "C" fn(c_uchar, c_int, c_int, *mut c_void);
pub type MessageUFn = unsafe extern "C" fn(*const c_char, *mut c_void, *mut c_void);

/// A registered callback: a plain GLUT function, or a `*Ucall` one with the
/// user-data pointer it gets back (kept as an address: GLUT never reads it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Handler<F, U> {
    Plain(F),
    User(U, usize),
}

impl<F, U> From<F> for Handler<F, U> {
    fn from(f: F) -> Self {
        Handler::Plain(f)
    }
}

pub type VoidCb = Handler<VoidFn, VoidUFn>;
pub type IntCb = Handler<IntFn, IntUFn>;
pub type Int2Cb = Handler<Int2Fn, Int2UFn>;
pub type Int3Cb = Handler<Int3Fn, Int3UFn>;
pub type Int4Cb = Handler<Int4Fn, Int4UFn>;
pub type KeyCb = Handler<KeyFn, KeyUFn>;
pub type MessageCb = Handler<MessageFn, MessageUFn>;

/// A callback with its arguments, ready to run.
#[derive(Clone, Copy, Debug)]
pub enum Call {
    Void(VoidCb),
    Int(IntCb, c_int),
    Int2(Int2Cb, c_int, c_int),
    Int3(Int3Cb, c_int, c_int, c_int),
    Int4(Int4Cb, c_int, c_int, c_int, c_int),
    Key(KeyCb, c_uchar, c_int, c_int),
}

impl Call {
    /// Runs the callback (with no GLUT lock held).
    pub fn run(self) {
        use Handler::{Plain, User};
        crate::glut::present::note_program_code();
        let p = |d: usize| d as *mut c_void;
        // SAFETY: each pointer was registered by the program through the
        // glut*Func or glut*FuncUcall entry point whose C prototype has
        // exactly this type, and is called with plain integer arguments and,
        // for a Ucall one, the pointer the program registered with it.
        unsafe {
            match self {
                Call::Void(Plain(f)) => f(),
                Call::Void(User(f, d)) => f(p(d)),
                Call::Int(Plain(f), a) => f(a),
                Call::Int(User(f, d), a) => f(a, p(d)),
                Call::Int2(Plain(f), a, b) => f(a, b),
                Call::Int2(User(f, d), a, b) => f(a, b, p(d)),
                Call::Int3(Plain(f), a, b, c) => f(a, b, c),
                Call::Int3(User(f, d), a, b, c) => f(a, b, c, p(d)),
                Call::Int4(Plain(f), a, b, c, e) => f(a, b, c, e),
                Call::Int4(User(f, d), a, b, c, e) => f(a, b, c, e, p(d)),
                Call::Key(Plain(f), k, x, y) => f(k, x, y),
                Call::Key(User(f, d), k, x, y) => f(k, x, y, p(d)),
            }
        }
    }
}

/// Calls a glutInitErrorFunc/glutInitWarningFunc handler with the format
/// `"%s"` and a `va_list` holding `message`, as if GLUT had called it with a
/// printf-style message. Returns false where softgl cannot build a `va_list`
/// (then the caller prints the message itself).
pub fn call_message_fn(f: MessageCb, message: &str) -> bool {
    let Ok(text) = std::ffi::CString::new(message.replace('\0', " ")) else {
        return false;
    };
    call_with_va_list(f, &text)
}

#[cfg(all(target_arch = "x86_64", not(target_os = "windows")))]
fn call_with_va_list(f: MessageCb, text: &std::ffi::CStr) -> bool {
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
    let ap = &mut ap as *mut VaListTag as *mut c_void;
    // SAFETY: `f` has the C type `void (*)(const char *, va_list)` (with the
    // user data after it for a Ucall one), where a va_list on this ABI is a
    // pointer to one VaListTag; the format and the argument it names outlive
    // the call.
    unsafe {
        match f {
            Handler::Plain(f) => f(c"%s".as_ptr(), ap),
            Handler::User(f, d) => f(c"%s".as_ptr(), ap, d as *mut c_void),
        }
    }
    true
}

#[cfg(not(all(target_arch = "x86_64", not(target_os = "windows"))))]
fn call_with_va_list(_f: MessageCb, _text: &std::ffi::CStr) -> bool {
    false
}
