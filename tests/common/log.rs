//! Message recording for the FMI logger callbacks of the C-API tests (FMI 3 and FMI 2 loggers have
//! different signatures; both record here).
use std::ffi::{CStr, c_char, c_int, c_void};
use std::sync::Mutex;

/// Recorded (status, category, message) triples; the logger's environment pointer points at one.
pub type Msgs = Mutex<Vec<(c_int, String, String)>>;

/// Push one message into the `Msgs` behind `env`.
///
/// # Safety
/// `env` points at a live `Msgs`; `cat` and `msg` are NUL-terminated strings.
pub unsafe fn record(env: *mut c_void, status: c_int, cat: *const c_char, msg: *const c_char) {
    let msgs = unsafe { &*(env as *const Msgs) };
    let c = unsafe { CStr::from_ptr(cat) }
        .to_string_lossy()
        .into_owned();
    let m = unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .into_owned();
    msgs.lock().unwrap().push((status, c, m));
}
