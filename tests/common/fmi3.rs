//! An FMI 3 instance of the default preset with a recording logger, for the C-API tests.
use super::log::{Msgs, record};
use gearwear::Params;
use gearwear::fmi::{
    ERROR, OK, fmi3DeserializeFMUState, fmi3DoStep, fmi3FMUState, fmi3FreeFMUState,
    fmi3GetFMUState, fmi3Instance, fmi3InstantiateCoSimulation, fmi3SerializeFMUState,
    fmi3SerializedFMUStateSize, fmi3SetFMUState, instantiation_token,
};
use std::ffi::{CString, c_char, c_int, c_void};
use std::ptr::null;

unsafe extern "C" fn logger(
    env: *mut c_void,
    status: c_int,
    cat: *const c_char,
    msg: *const c_char,
) {
    unsafe { record(env, status, cat, msg) }
}

/// A Co-Simulation instance of yuan2025 whose logger records into `msgs`.
pub fn instantiate(msgs: &Msgs) -> fmi3Instance {
    let tok = CString::new(instantiation_token(&Params::preset("yuan2025").unwrap())).unwrap();
    unsafe {
        fmi3InstantiateCoSimulation(
            c"test".as_ptr(),
            tok.as_ptr(),
            null(),
            false,
            false,
            false,
            false,
            null(),
            0,
            msgs as *const Msgs as *mut c_void,
            Some(logger),
            null(),
        )
    }
}

/// The last message of status Error or worse.
pub fn last_error(msgs: &Msgs) -> String {
    msgs.lock()
        .unwrap()
        .iter()
        .rev()
        .find(|m| m.0 >= ERROR)
        .map(|m| m.2.clone())
        .unwrap_or_default()
}

/// The instance's current state serialized (`fmi3GetFMUState` + `fmi3SerializeFMUState`; the
/// state is freed again).
///
/// # Safety
/// `inst` must be a live instance.
pub unsafe fn serialize_state(inst: fmi3Instance) -> Vec<u8> {
    unsafe {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(inst, &mut s), OK);
        let mut size = 0usize;
        assert_eq!(fmi3SerializedFMUStateSize(inst, s, &mut size), OK);
        let mut buf = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(inst, s, buf.as_mut_ptr(), size), OK);
        assert_eq!(fmi3FreeFMUState(inst, &mut s), OK);
        buf
    }
}

/// `fmi3DoStep` from `t` by `h` (no early return requested), its status.
///
/// # Safety
/// `inst` must be a live instance.
pub unsafe fn do_step(inst: fmi3Instance, t: f64, h: f64) -> c_int {
    let (mut a, mut b, mut c, mut last) = (false, false, false, 0.0);
    unsafe { fmi3DoStep(inst, t, h, true, &mut a, &mut b, &mut c, &mut last) }
}

/// The 1 ms doSteps `steps` (step k from k ms), `read` after each; then the serialized state
/// `buf` restored and the same steps again: every read must be the same. Returns the reads.
///
/// # Safety
/// `inst` must be a live instance whose state `buf` was saved at the first of `steps`.
pub unsafe fn replay_after_restore<R: PartialEq + std::fmt::Debug>(
    inst: fmi3Instance,
    msgs: &Msgs,
    buf: &[u8],
    steps: std::ops::Range<usize>,
    read: impl Fn() -> R,
) -> Vec<R> {
    unsafe {
        let step = |k: usize| do_step(inst, k as f64 * 1e-3, 1e-3);
        let mut before = Vec::new();
        for k in steps.clone() {
            assert_eq!(step(k), OK);
            before.push(read());
        }
        let mut r: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(inst, buf.as_ptr(), buf.len(), &mut r),
            OK,
            "{}",
            last_error(msgs)
        );
        assert_eq!(fmi3SetFMUState(inst, r), OK);
        for (i, k) in steps.enumerate() {
            assert_eq!(step(k), OK);
            assert_eq!(read(), before[i], "step {k} after the restore");
        }
        assert_eq!(fmi3FreeFMUState(inst, &mut r), OK);
        before
    }
}
