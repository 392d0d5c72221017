//! The FMI 3.0 C API called directly through the rlib (the same extern "C" functions the cdylib
//! exports): state machine, argument checks, logging, FMU states, panics never escape.
use gearwear::Params;
use gearwear::fmi::variables::VarTable;
use gearwear::fmi::*;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::ptr::{null, null_mut};

mod common;
use common::log::Msgs;

unsafe extern "C" fn logger(
    env: *mut c_void,
    status: c_int,
    cat: *const c_char,
    msg: *const c_char,
) {
    unsafe { common::log::record(env, status, cat, msg) }
}

fn token() -> CString {
    CString::new(instantiation_token(&Params::preset("yuan2025").unwrap())).unwrap()
}

fn instantiate(msgs: &Msgs, logging_on: bool, resource: Option<&CStr>, tok: &CStr) -> fmi3Instance {
    unsafe {
        fmi3InstantiateCoSimulation(
            c"test".as_ptr(),
            tok.as_ptr(),
            resource.map_or(null(), |r| r.as_ptr()),
            false,
            logging_on,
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

fn last_error(msgs: &Msgs) -> String {
    msgs.lock()
        .unwrap()
        .iter()
        .rev()
        .find(|m| m.0 >= ERROR)
        .map(|m| m.2.clone())
        .unwrap_or_default()
}

fn step(inst: fmi3Instance, t: f64, h: f64) -> c_int {
    let (mut a, mut b, mut c, mut last) = (false, false, false, 0.0);
    unsafe { fmi3DoStep(inst, t, h, true, &mut a, &mut b, &mut c, &mut last) }
}

fn get1(inst: fmi3Instance, vr: u32) -> f64 {
    let mut v = 0.0;
    assert_eq!(unsafe { fmi3GetFloat64(inst, &vr, 1, &mut v, 1) }, OK);
    v
}

#[test]
fn lifecycle_and_checks() {
    let msgs = Msgs::default();
    let tok = token();
    let t = VarTable::new();
    let inst = instantiate(&msgs, false, None, &tok);
    assert!(!inst.is_null());
    unsafe {
        // illegal sequence
        assert_eq!(step(inst, 0.0, 1e-3), ERROR);
        assert!(
            last_error(&msgs).contains("illegal call sequence"),
            "{}",
            last_error(&msgs)
        );
        assert_eq!(fmi3ExitInitializationMode(inst), ERROR);
        // parameters settable, range-checked, atomic
        let vrs = [t.vr("face_width"), t.vr("helix_angle")];
        assert_eq!(
            fmi3SetFloat64(inst, vrs.as_ptr(), 2, [0.05, 9.0].as_ptr(), 2),
            ERROR
        );
        assert!(last_error(&msgs).contains("helix_angle"));
        assert_eq!(
            get1(inst, t.vr("face_width")),
            Params::preset("yuan2025").unwrap().face_width,
            "a failed set changes nothing"
        );
        // NULL pointers
        assert_eq!(fmi3SetFloat64(inst, null(), 1, [0.05].as_ptr(), 1), ERROR);
        assert!(last_error(&msgs).contains("NULL"));
        assert_eq!(
            fmi3GetFloat64(null_mut(), vrs.as_ptr(), 1, null_mut(), 1),
            ERROR
        );
        assert_eq!(
            fmi3DoStep(
                inst,
                0.0,
                1e-3,
                true,
                null_mut(),
                null_mut(),
                null_mut(),
                null_mut()
            ),
            ERROR
        );
        // Int32 / UInt64 typed access
        let teeth = t.vr("pinion.teeth");
        let mut z = 0i32;
        assert_eq!(fmi3GetInt32(inst, &teeth, 1, &mut z, 1), OK);
        assert_eq!(z, 37);
        let mut np = 0u64;
        assert_eq!(fmi3GetUInt64(inst, &t.vr("n_profile"), 1, &mut np, 1), OK);
        assert_eq!(np, 30);
        let mut x = 0.0;
        assert_eq!(fmi3GetFloat64(inst, &teeth, 1, &mut x, 1), ERROR);
        assert!(last_error(&msgs).contains("Int32"));

        assert_eq!(
            fmi3EnterInitializationMode(inst, false, 0.0, 0.0, true, 1.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(inst), OK);
        assert_eq!(step(inst, 0.0, -1.0), ERROR);
        assert_eq!(step(inst, 0.0, f64::NAN), ERROR);
        assert_eq!(step(inst, 0.0, f64::INFINITY), ERROR);
        assert_eq!(step(inst, 0.1, 1e-3), ERROR);
        assert!(last_error(&msgs).contains("does not match"));
        assert_eq!(step(inst, 0.0, 2.0), ERROR, "past stopTime");
        assert_eq!(step(inst, 0.0, 1e-3), OK);
        assert_eq!(step(inst, 1e-3, 2e-3), OK, "variable step sizes");
        assert_eq!(get1(inst, 0), 3e-3);
        // NaN input rejected, inputs accepted
        assert_eq!(
            fmi3SetFloat64(inst, &t.vr("input_speed"), 1, &f64::NAN, 1),
            ERROR
        );
        assert_eq!(fmi3SetFloat64(inst, &t.vr("input_speed"), 1, &50.0, 1), OK);
        assert_eq!(get1(inst, t.vr("input_speed")), 50.0);
        // fixed parameter frozen, tunable settable
        assert_eq!(
            fmi3SetFloat64(inst, &t.vr("face_width"), 1, &0.05, 1),
            ERROR
        );
        assert_eq!(
            fmi3SetFloat64(inst, &t.vr("wear.acceleration"), 1, &100.0, 1),
            OK
        );
        assert_eq!(get1(inst, t.vr("wear.acceleration")), 100.0);
        // unsupported functions
        assert_eq!(fmi3EnterEventMode(inst), ERROR);
        assert!(last_error(&msgs).contains("not supported"));
        assert_eq!(fmi3Terminate(inst), OK);
        assert_eq!(step(inst, 3e-3, 1e-3), ERROR);
        assert_eq!(fmi3Reset(inst), OK);
        assert_eq!(
            get1(inst, t.vr("input_speed")),
            Params::preset("yuan2025").unwrap().input_speed
        );
        assert_eq!(get1(inst, t.vr("wear.acceleration")), 1.0);
        fmi3FreeInstance(inst);
    }
}

#[test]
fn token_resources_and_model_exchange() {
    let msgs = Msgs::default();
    let bad = CString::new("{wrong}").unwrap();
    assert!(instantiate(&msgs, false, None, &bad).is_null());
    assert!(last_error(&msgs).contains("instantiation token mismatch"));
    // a custom configuration in a resources directory, with its own token
    let dir = std::env::temp_dir().join(format!("gearwear-fmi-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut p = Params::preset("yuan2025").unwrap();
    p.set("input_torque", 1234.0).unwrap();
    std::fs::write(dir.join(CONFIG_FILE), p.to_toml_string()).unwrap();
    let res = CString::new(format!("{}/", dir.display())).unwrap();
    assert!(
        instantiate(&msgs, false, Some(&res), &token()).is_null(),
        "default token, custom configuration"
    );
    let tok = CString::new(instantiation_token(&p)).unwrap();
    let inst = instantiate(&msgs, false, Some(&res), &tok);
    assert!(!inst.is_null());
    assert_eq!(get1(inst, VarTable::new().vr("input_torque")), 1234.0);
    unsafe { fmi3FreeInstance(inst) };
    let missing = CString::new("/nonexistent/resources/").unwrap();
    assert!(instantiate(&msgs, false, Some(&missing), &tok).is_null());
    assert!(last_error(&msgs).contains("cannot load the bundled parameters"));
    let me = unsafe {
        fmi3InstantiateModelExchange(
            c"me".as_ptr(),
            tok.as_ptr(),
            null(),
            false,
            false,
            null_mut(),
            None,
        )
    };
    assert!(
        me.is_null(),
        "Model Exchange → NULL (and a NULL logger is fine)"
    );
}

#[test]
fn logging_categories_and_null_logger() {
    let msgs = Msgs::default();
    let tok = token();
    let inst = instantiate(&msgs, false, None, &tok);
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert!(msgs.lock().unwrap().iter().all(|m| m.1 != "logEvents"));
        let cats = [c"logEvents".as_ptr()];
        assert_eq!(fmi3SetDebugLogging(inst, true, 1, cats.as_ptr()), OK);
        assert_eq!(fmi3ExitInitializationMode(inst), OK);
        assert!(
            msgs.lock()
                .unwrap()
                .iter()
                .any(|m| m.1 == "logEvents" && m.2.contains("Step Mode"))
        );
        let bad = [c"nope".as_ptr()];
        assert_eq!(fmi3SetDebugLogging(inst, true, 1, bad.as_ptr()), ERROR);
        assert_eq!(fmi3SetDebugLogging(inst, true, 1, null()), ERROR);
        fmi3FreeInstance(inst);
        // NULL logMessage: errors are just not reported
        let quiet = fmi3InstantiateCoSimulation(
            c"q".as_ptr(),
            tok.as_ptr(),
            null(),
            false,
            true,
            false,
            false,
            null(),
            0,
            null_mut(),
            None,
            null(),
        );
        assert!(!quiet.is_null());
        assert_eq!(step(quiet, 0.0, 1e-3), ERROR);
        fmi3FreeInstance(quiet);
    }
}

#[test]
fn fmu_state_round_trip_and_corruption() {
    let msgs = Msgs::default();
    let tok = token();
    let inst = instantiate(&msgs, false, None, &tok);
    let outs: Vec<u32> = (variables::VR_OUTPUT_BASE..variables::VR_OUTPUT_BASE + 18)
        .chain([0])
        .collect();
    let read = |i| {
        let mut v = vec![0.0; outs.len()];
        assert_eq!(
            unsafe { fmi3GetFloat64(i, outs.as_ptr(), outs.len(), v.as_mut_ptr(), v.len()) },
            OK
        );
        v.iter().map(|x: &f64| x.to_bits()).collect::<Vec<u64>>()
    };
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(inst), OK);
        for k in 0..3 {
            assert_eq!(step(inst, k as f64 * 1e-3, 1e-3), OK);
        }
        let mut s: fmi3FMUState = null_mut();
        assert_eq!(fmi3GetFMUState(inst, &mut s), OK);
        let mut size = 0usize;
        assert_eq!(fmi3SerializedFMUStateSize(inst, s, &mut size), OK);
        let mut buf = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(inst, s, buf.as_mut_ptr(), size), OK);
        assert_eq!(
            fmi3SerializeFMUState(inst, s, buf.as_mut_ptr(), size - 1),
            ERROR
        );
        let mut a = Vec::new();
        for k in 3..6 {
            assert_eq!(step(inst, k as f64 * 1e-3, 1e-3), OK);
            a.push(read(inst));
        }
        assert_eq!(fmi3SetFMUState(inst, s), OK);
        let mut s2: fmi3FMUState = null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(inst, buf.as_ptr(), size, &mut s2),
            OK
        );
        let mut b = Vec::new();
        for k in 3..6 {
            assert_eq!(step(inst, k as f64 * 1e-3, 1e-3), OK);
            b.push(read(inst));
        }
        assert_eq!(a, b);
        assert_eq!(fmi3SetFMUState(inst, s2), OK);
        let mut c = Vec::new();
        for k in 3..6 {
            assert_eq!(step(inst, k as f64 * 1e-3, 1e-3), OK);
            c.push(read(inst));
        }
        assert_eq!(a, c);
        // corruption anywhere is detected
        for pos in [0, 20, size / 2, size - 1] {
            let mut bad = buf.clone();
            bad[pos] ^= 0x10;
            let mut s3: fmi3FMUState = null_mut();
            assert_eq!(
                fmi3DeserializeFMUState(inst, bad.as_ptr(), size, &mut s3),
                ERROR
            );
            assert!(s3.is_null());
        }
        assert!(last_error(&msgs).contains("corrupted"));
        assert_eq!(fmi3SetFMUState(inst, null_mut()), ERROR);
        assert_eq!(fmi3FreeFMUState(inst, &mut s), OK);
        assert!(s.is_null());
        assert_eq!(fmi3FreeFMUState(inst, &mut s2), OK);
        assert_eq!(
            fmi3FreeFMUState(inst, &mut s),
            OK,
            "freeing NULL is a no-op"
        );
        fmi3FreeInstance(inst);
    }
}

#[test]
fn threads_are_independent_and_deterministic() {
    let tok = token();
    let run = |torque: f64| {
        let msgs = Msgs::default();
        let inst = instantiate(&msgs, false, None, &tok);
        let t = VarTable::new();
        let mut out = Vec::new();
        unsafe {
            assert_eq!(
                fmi3SetFloat64(inst, &t.vr("input_torque"), 1, &torque, 1),
                OK
            );
            assert_eq!(
                fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
                OK
            );
            assert_eq!(fmi3ExitInitializationMode(inst), OK);
            for k in 0..20 {
                assert_eq!(step(inst, k as f64 * 1e-3, 1e-3), OK);
                out.push(get1(inst, t.vr("mesh_force")).to_bits());
                out.push(get1(inst, t.vr("input_torque")).to_bits());
            }
            fmi3FreeInstance(inst);
        }
        out
    };
    let results: Vec<Vec<u64>> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..8)
            .map(|k| s.spawn(move || run(1000.0 + (k % 2) as f64)))
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (k, r) in results.iter().enumerate() {
        assert_eq!(r, &results[k % 2]);
        assert_eq!(r, &run(1000.0 + (k % 2) as f64));
    }
    assert_ne!(results[0], results[1]);
}

#[test]
fn panic_becomes_fatal_and_instance_stays_freeable() {
    let msgs = Msgs::default();
    let inst = instantiate(&msgs, false, None, &token());
    let st = guarded_call(inst, "fmi3Test", |_| panic!("boom"));
    assert_eq!(st, FATAL);
    assert!(
        msgs.lock()
            .unwrap()
            .iter()
            .any(|m| m.0 == FATAL && m.2.contains("boom"))
    );
    assert_eq!(
        unsafe { fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0) },
        ERROR
    );
    assert!(last_error(&msgs).contains("fatal state"));
    unsafe { fmi3FreeInstance(inst) };
}

/// The scalar outputs are evaluated once per communication point and kept across value getter
/// calls only: a setter, a step or a state restore in between is seen by the next read.
#[test]
fn outputs_follow_every_call_that_changes_the_simulation() {
    let msgs = Msgs::default();
    let inst = instantiate(&msgs, false, None, &token());
    let t = VarTable::new();
    let (torque, out_torque, force) = (
        t.vr("input_torque"),
        t.vr("output_torque"),
        t.vr("mesh_force"),
    );
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(inst), OK);
        assert_eq!(step(inst, 0.0, 1e-3), OK);
        let (a, f) = (get1(inst, out_torque), get1(inst, force));
        assert_eq!(get1(inst, out_torque), a, "a second read of the same point");
        let mut s: fmi3FMUState = null_mut();
        assert_eq!(fmi3GetFMUState(inst, &mut s), OK);
        // a setter between two reads
        let v = 1600.0;
        assert_eq!(fmi3SetFloat64(inst, &torque, 1, &v, 1), OK);
        let b = get1(inst, out_torque);
        assert!((b / a - 0.5).abs() < 1e-9, "output torque {a} -> {b} N m");
        assert_eq!(
            get1(inst, force),
            f,
            "the mesh force moves only with a step"
        );
        // a step between two reads
        assert_eq!(step(inst, 1e-3, 1e-3), OK);
        let f2 = get1(inst, force);
        assert!(
            f2 < 0.9 * f,
            "mesh force {f} -> {f2} N after the torque step"
        );
        // a state restore between two reads
        assert_eq!(fmi3SetFMUState(inst, s), OK);
        assert_eq!(get1(inst, out_torque), a);
        assert_eq!(get1(inst, force), f);
        assert_eq!(fmi3FreeFMUState(inst, &mut s), OK);
        fmi3FreeInstance(inst);
    }
}
