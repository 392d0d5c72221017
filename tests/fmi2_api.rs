//! The FMI 2.0 Co-Simulation C API called directly through the rlib (the same extern "C" functions
//! the cdylib exports): model description in sync, call sequence, hostile arguments, FMU states,
//! and bit-identical results with the FMI 3.0 API of the same engine.
use gearwear::Params;
use gearwear::fmi::fmi2::variables::{Fmi2Table, VR_ELEMENT_BASE};
use gearwear::fmi::fmi2::*;
use gearwear::fmi::variables::VarTable;
use gearwear::fmi::*;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::ptr::{null, null_mut};

mod common;
use common::log::Msgs;

/// Non-variadic logger passed as the variadic fmi2CallbackLogger (what fmpy and every ctypes-based
/// importer do; on x86_64 the calling conventions agree for these arguments).
unsafe extern "C" fn logger(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    cat: *const c_char,
    msg: *const c_char,
) {
    unsafe { common::log::record(env, status, cat, msg) }
}

fn callbacks(msgs: &Msgs) -> fmi2CallbackFunctions {
    type Plain =
        unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
    fmi2CallbackFunctions {
        // SAFETY: see `logger`.
        logger: Some(unsafe {
            std::mem::transmute::<
                Plain,
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    c_int,
                    *const c_char,
                    *const c_char,
                    ...
                ),
            >(logger)
        }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: msgs as *const Msgs as *mut c_void,
    }
}

fn guid() -> CString {
    CString::new(fmi2_guid(&Params::preset("yuan2025").unwrap())).unwrap()
}

fn instantiate(cb: &fmi2CallbackFunctions, guid: &CStr, logging_on: bool) -> fmi2Component {
    unsafe {
        fmi2Instantiate(
            c"t2".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            cb,
            fmi2False,
            logging_on as c_int,
        )
    }
}

/// An FMI 3 instance of the default FMU (no logger).
fn instantiate3() -> fmi3Instance {
    let tok = CString::new(instantiation_token(&Params::preset("yuan2025").unwrap())).unwrap();
    unsafe {
        fmi3InstantiateCoSimulation(
            c"t3".as_ptr(),
            tok.as_ptr(),
            null(),
            false,
            false,
            false,
            false,
            null(),
            0,
            null_mut(),
            None,
            null(),
        )
    }
}

/// The same FMI 2 and FMI 3 instances side by side: wear acceleration `acc` (value reference
/// `vr_acc`) set on both, then both initialized.
unsafe fn initialize_pair(c2: fmi2Component, c3: fmi3Instance, vr_acc: u32, acc: f64) {
    unsafe {
        assert_eq!(fmi2SetReal(c2, &vr_acc, 1, &acc), OK);
        assert_eq!(fmi3SetFloat64(c3, &vr_acc, 1, &acc, 1), OK);
        assert_eq!(fmi2EnterInitializationMode(c2), OK);
        assert_eq!(fmi2ExitInitializationMode(c2), OK);
        assert_eq!(
            fmi3EnterInitializationMode(c3, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(c3), OK);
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

fn get1(c: fmi2Component, vr: u32) -> f64 {
    let mut v = 0.0;
    assert_eq!(unsafe { fmi2GetReal(c, &vr, 1, &mut v) }, OK);
    v
}

fn view() -> Fmi2Table {
    let p = Params::preset("yuan2025").unwrap();
    Fmi2Table::new(&VarTable::new(), p.n_profile as usize, p.n_face as usize)
}

#[test]
fn checked_in_fmi2_model_description_is_generated() {
    let p = Params::preset("yuan2025").unwrap();
    let generated = fmi2_model_description_xml(&p);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/fmu/modelDescription-fmi2.xml");
    let checked_in = std::fs::read_to_string(path).expect("fmu/modelDescription-fmi2.xml");
    assert!(
        checked_in == generated,
        "fmu/modelDescription-fmi2.xml is stale: regenerate with \
         `gearwear model-description --fmi-version 2 --output fmu/modelDescription-fmi2.xml`"
    );
}

#[test]
fn scalar_view_names_and_value_references() {
    let v = view();
    let (np, nf) = (30usize, 24usize);
    let names: Vec<&str> = v.variables().iter().map(|s| s.name.as_str()).collect();
    let mut uniq = names.clone();
    uniq.sort();
    uniq.dedup();
    assert_eq!(uniq.len(), names.len(), "unique names");
    let mut vrs: Vec<u32> = v.variables().iter().map(|s| s.vr).collect();
    vrs.sort();
    vrs.dedup();
    assert_eq!(vrs.len(), names.len(), "unique value references");
    // 1-based structured names, profile index first, row-major value references
    assert!(names.contains(&"pinion.wear_depth[1,1]"));
    assert!(names.contains(&"pinion.wear_depth[30,24]"));
    assert!(!names.contains(&"pinion.wear_depth[0,0]"));
    assert!(!names.contains(&"pinion.wear_depth[31,1]"));
    assert_eq!(v.vr("pinion.wear_depth[1,1]"), VR_ELEMENT_BASE);
    assert_eq!(
        v.vr("pinion.wear_depth[3,12]"),
        VR_ELEMENT_BASE + 2 * 24 + 11
    );
    assert_eq!(v.vr("face_position[24]"), 7 * VR_ELEMENT_BASE + 23);
    for a in [
        "pinion.wear_depth",
        "wheel.wear_depth",
        "pinion.contact_stress",
        "wheel.contact_stress",
    ] {
        let n = names
            .iter()
            .filter(|n| n.starts_with(&format!("{a}[")))
            .count();
        assert_eq!(n, np * nf, "{a}");
    }
    assert_eq!(
        names
            .iter()
            .filter(|n| n.starts_with("face_position["))
            .count(),
        nf
    );
    // scalars keep their FMI 3 name and value reference
    let t = VarTable::new();
    for name in [
        "input_speed",
        "mesh_force",
        "wear.acceleration",
        "pinion.teeth",
        "n_profile",
    ] {
        assert_eq!(v.vr(name), t.vr(name), "{name}");
    }
    let np_var = v
        .variables()
        .iter()
        .find(|s| s.name == "n_profile")
        .unwrap();
    assert_eq!(
        (np_var.causality, np_var.variability),
        ("local", "constant")
    );
}

#[test]
fn instantiation_checks() {
    let msgs = Msgs::default();
    let cb = callbacks(&msgs);
    let g = guid();
    unsafe {
        // NULL callbacks: no crash, NULL
        assert!(
            fmi2Instantiate(
                c"x".as_ptr(),
                fmi2CoSimulation,
                g.as_ptr(),
                null(),
                null(),
                0,
                0
            )
            .is_null()
        );
        // Model Exchange refused with a message
        assert!(
            fmi2Instantiate(
                c"x".as_ptr(),
                fmi2ModelExchange,
                g.as_ptr(),
                null(),
                &cb,
                0,
                0
            )
            .is_null()
        );
        assert!(
            last_error(&msgs).contains("Co-Simulation only"),
            "{}",
            last_error(&msgs)
        );
        // wrong / NULL GUID, NULL name
        assert!(
            fmi2Instantiate(
                c"x".as_ptr(),
                fmi2CoSimulation,
                c"{nope}".as_ptr(),
                null(),
                &cb,
                0,
                0
            )
            .is_null()
        );
        assert!(last_error(&msgs).contains("GUID mismatch"));
        assert!(
            fmi2Instantiate(c"x".as_ptr(), fmi2CoSimulation, null(), null(), &cb, 0, 0).is_null()
        );
        assert!(last_error(&msgs).contains("fmuGUID is NULL"));
        assert!(fmi2Instantiate(null(), fmi2CoSimulation, g.as_ptr(), null(), &cb, 0, 0).is_null());
        // the FMI 3 token is not the FMI 2 GUID
        let tok3 = CString::new(instantiation_token(&Params::preset("yuan2025").unwrap())).unwrap();
        assert!(instantiate(&cb, &tok3, false).is_null());
        // a resource URI with percent-encoding and a custom configuration
        let dir = std::env::temp_dir().join(format!("gearwear fmi2 test {}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut p = Params::preset("yuan2025").unwrap();
        p.set("input_torque", 2345.0).unwrap();
        std::fs::write(dir.join(CONFIG_FILE), p.to_toml_string()).unwrap();
        let uri = format!("file://{}/", dir.display()).replace(' ', "%20");
        let uri = CString::new(uri).unwrap();
        let g2 = CString::new(fmi2_guid(&p)).unwrap();
        let c = fmi2Instantiate(
            c"r".as_ptr(),
            fmi2CoSimulation,
            g2.as_ptr(),
            uri.as_ptr(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null(), "{}", last_error(&msgs));
        assert_eq!(get1(c, VarTable::new().vr("input_torque")), 2345.0);
        fmi2FreeInstance(c);
        let bad = CString::new("http://example.com/resources").unwrap();
        assert!(
            fmi2Instantiate(
                c"r".as_ptr(),
                fmi2CoSimulation,
                g2.as_ptr(),
                bad.as_ptr(),
                &cb,
                0,
                0
            )
            .is_null()
        );
        assert!(last_error(&msgs).contains("not a file URI"));
        // NULL logger: works, reports nothing
        let quiet = fmi2CallbackFunctions {
            logger: None,
            ..callbacks(&msgs)
        };
        let c = instantiate(&quiet, &g, true);
        assert!(!c.is_null());
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, fmi2True), ERROR);
        fmi2FreeInstance(c);
        fmi2FreeInstance(null_mut());
    }
    assert_eq!(
        resource_uri_to_path("file:///a%20b/c/").unwrap(),
        std::path::PathBuf::from("/a b/c/")
    );
    assert_eq!(
        resource_uri_to_path("file:/a/b").unwrap(),
        std::path::PathBuf::from("/a/b")
    );
    assert_eq!(
        resource_uri_to_path("file://localhost/a").unwrap(),
        std::path::PathBuf::from("/a")
    );
    assert!(resource_uri_to_path("file://host/a").is_err());
    assert!(resource_uri_to_path("file:///a%zz").is_err());
}

#[test]
fn call_sequence_and_hostile_arguments() {
    let msgs = Msgs::default();
    let cb = callbacks(&msgs);
    let t = VarTable::new();
    let v = view();
    let c = instantiate(&cb, &guid(), false);
    assert!(!c.is_null());
    unsafe {
        // illegal sequences
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, fmi2True), ERROR);
        assert!(
            last_error(&msgs).contains("illegal call sequence"),
            "{}",
            last_error(&msgs)
        );
        assert_eq!(fmi2ExitInitializationMode(c), ERROR);
        assert_eq!(fmi2Terminate(c), ERROR);
        let mut x = 0.0;
        assert_eq!(fmi2GetReal(c, &t.vr("mesh_force"), 1, &mut x), ERROR);
        assert!(last_error(&msgs).contains("fmi2EnterInitializationMode"));
        // bad value references and types
        assert_eq!(fmi2GetReal(c, &999_999, 1, &mut x), ERROR);
        assert!(last_error(&msgs).contains("unknown value reference 999999"));
        assert_eq!(fmi2GetReal(c, &t.vr("pinion.teeth"), 1, &mut x), ERROR);
        assert!(last_error(&msgs).contains("Integer"));
        let mut z = 0;
        assert_eq!(fmi2GetInteger(c, &t.vr("pinion.teeth"), 1, &mut z), OK);
        assert_eq!(z, 37);
        assert_eq!(fmi2GetInteger(c, &t.vr("n_profile"), 1, &mut z), OK);
        assert_eq!(z, 30);
        // the array variables themselves do not exist in FMI 2
        assert_eq!(fmi2GetReal(c, &t.vr("pinion.wear_depth"), 1, &mut x), ERROR);
        // NULL arrays
        assert_eq!(fmi2GetReal(c, null(), 1, &mut x), ERROR);
        assert_eq!(fmi2GetReal(c, &t.vr("face_width"), 1, null_mut()), ERROR);
        assert!(last_error(&msgs).contains("NULL"));
        assert_eq!(
            fmi2GetReal(c, null(), 0, null_mut()),
            OK,
            "nvr = 0 with NULL is fine"
        );
        assert_eq!(
            fmi2GetReal(null_mut(), &t.vr("face_width"), 1, &mut x),
            ERROR
        );
        // no Boolean / String variables
        let mut b = 0;
        assert_eq!(fmi2GetBoolean(c, &t.vr("wear.enabled"), 1, &mut b), ERROR);
        assert!(last_error(&msgs).contains("no Boolean variables"));
        let mut sp: fmi2String = null();
        assert_eq!(fmi2GetString(c, &1, 1, &mut sp), ERROR);
        // out of range, atomic
        let vrs = [t.vr("face_width"), t.vr("helix_angle")];
        assert_eq!(fmi2SetReal(c, vrs.as_ptr(), 2, [0.05, 9.0].as_ptr()), ERROR);
        assert!(last_error(&msgs).contains("helix_angle"));
        assert_eq!(
            get1(c, t.vr("face_width")),
            Params::preset("yuan2025").unwrap().face_width
        );
        // array sizes are constants of the FMI 2 FMU
        assert_eq!(fmi2SetInteger(c, &t.vr("n_profile"), 1, &12), ERROR);
        assert!(last_error(&msgs).contains("constant of the FMI 2.0 FMU"));
        // an output cannot be set
        assert_eq!(fmi2SetReal(c, &t.vr("mesh_force"), 1, &1.0), ERROR);
        // '%' in a message is escaped for the printf-style FMI 2 logger
        let cats = [c"%s%n".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(c, fmi2True, 1, cats.as_ptr()), ERROR);
        assert!(
            last_error(&msgs).contains("`%%s%%n`"),
            "{}",
            last_error(&msgs)
        );

        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, f64::NAN, 0, 0.0), ERROR);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, fmi2True, -1.0), ERROR);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, fmi2True, 1.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, fmi2False, 0.0),
            ERROR,
            "setup after init"
        );
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        // steps: negative, NaN, infinite, huge, wrong time, past stopTime
        assert_eq!(fmi2DoStep(c, 0.0, -1.0, fmi2True), ERROR);
        assert_eq!(fmi2DoStep(c, 0.0, f64::NAN, fmi2True), ERROR);
        assert_eq!(fmi2DoStep(c, 0.0, f64::INFINITY, fmi2True), ERROR);
        assert_eq!(fmi2DoStep(c, 0.0, 2.0, fmi2True), ERROR, "past stopTime");
        assert_eq!(fmi2DoStep(c, 0.5, 1e-3, fmi2True), ERROR);
        assert!(last_error(&msgs).contains("does not match"));
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, fmi2True), OK);
        assert_eq!(
            fmi2DoStep(c, 1e-3, 2e-3, fmi2True),
            OK,
            "variable step sizes"
        );
        assert_eq!(
            fmi2GetReal(c, &0, 1, &mut x),
            ERROR,
            "time is implicit in FMI 2"
        );
        let mut last = 0.0;
        assert_eq!(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut last), OK);
        assert_eq!(last, 3e-3);
        assert_eq!(fmi2GetRealStatus(c, fmi2DoStepStatus, &mut last), ERROR);
        let mut term = 1;
        assert_eq!(fmi2GetBooleanStatus(c, fmi2Terminated, &mut term), OK);
        assert_eq!(term, fmi2False);
        let mut st = 0;
        assert_eq!(fmi2GetStatus(c, fmi2DoStepStatus, &mut st), ERROR);
        assert_eq!(fmi2GetStatus(c, fmi2DoStepStatus, null_mut()), ERROR);
        assert_eq!(fmi2CancelStep(c), ERROR);
        // array elements readable; NaN input rejected, value unchanged
        let e = v.vr("pinion.contact_stress[15,12]");
        assert!(get1(c, e).is_finite());
        let speed = get1(c, t.vr("input_speed"));
        assert_eq!(fmi2SetReal(c, &t.vr("input_speed"), 1, &f64::NAN), ERROR);
        assert_eq!(get1(c, t.vr("input_speed")), speed);
        assert_eq!(fmi2SetReal(c, &t.vr("input_speed"), 1, &50.0), OK);
        assert_eq!(
            fmi2SetReal(c, &t.vr("face_width"), 1, &0.05),
            ERROR,
            "fixed in step mode"
        );
        assert!(last_error(&msgs).contains("fmi2ExitInitializationMode"));
        assert_eq!(
            fmi2SetReal(c, &t.vr("wear.acceleration"), 1, &100.0),
            OK,
            "tunable"
        );
        // not provided
        let (mut dv, k) = (0.0, 1.0);
        assert_eq!(
            fmi2GetDirectionalDerivative(
                c,
                &t.vr("mesh_force"),
                1,
                &t.vr("input_torque"),
                1,
                &k,
                &mut dv
            ),
            ERROR
        );
        assert!(last_error(&msgs).contains("providesDirectionalDerivative"));
        assert_eq!(
            fmi2SetRealInputDerivatives(c, &t.vr("input_speed"), 1, &1, &1.0),
            ERROR
        );
        assert_eq!(fmi2EnterEventMode(c), ERROR);
        // the FMI 3 API refuses an FMI 2 instance
        assert_eq!(fmi3Terminate(c), ERROR);
        assert!(last_error(&msgs).contains("created by the fmi2 API"));
        fmi3FreeInstance(c); // ignored: not an FMI 3 instance
        assert_eq!(fmi2Terminate(c), OK);
        assert_eq!(fmi2DoStep(c, 3e-3, 1e-3, fmi2True), ERROR);
        assert_eq!(fmi2Reset(c), OK);
        assert_eq!(
            get1(c, t.vr("input_speed")),
            Params::preset("yuan2025").unwrap().input_speed
        );
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, fmi2False, 0.0),
            OK,
            "usable after reset"
        );
        fmi2FreeInstance(c);
    }
}

#[test]
fn huge_step_is_an_error_not_a_crash() {
    let msgs = Msgs::default();
    let cb = callbacks(&msgs);
    let c = instantiate(&cb, &guid(), false);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 1e6, fmi2True), ERROR);
        assert!(
            last_error(&msgs).contains("internal steps"),
            "{}",
            last_error(&msgs)
        );
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, fmi2True), OK, "still usable");
        fmi2FreeInstance(c);
    }
}

#[test]
fn fmu_state_round_trip_and_corruption() {
    let msgs = Msgs::default();
    let cb = callbacks(&msgs);
    let t = VarTable::new();
    let c = instantiate(&cb, &guid(), false);
    let outs: Vec<u32> = (gearwear::fmi::variables::VR_OUTPUT_BASE
        ..gearwear::fmi::variables::VR_OUTPUT_BASE + 18)
        .chain([view().vr("wheel.wear_depth[10,5]")])
        .collect();
    let read = |c| {
        let mut v = vec![0.0; outs.len()];
        assert_eq!(
            unsafe { fmi2GetReal(c, outs.as_ptr(), outs.len(), v.as_mut_ptr()) },
            OK
        );
        v.iter().map(|x: &f64| x.to_bits()).collect::<Vec<u64>>()
    };
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        for k in 0..3 {
            assert_eq!(fmi2DoStep(c, k as f64 * 1e-3, 1e-3, fmi2True), OK);
        }
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), OK);
        let mut buf = vec![0 as c_char; size];
        assert_eq!(fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size), OK);
        assert_eq!(
            fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size + 1),
            ERROR
        );
        let run = |c| {
            (3..6)
                .map(|k| {
                    assert_eq!(fmi2DoStep(c, k as f64 * 1e-3, 1e-3, fmi2True), OK);
                    read(c)
                })
                .collect::<Vec<_>>()
        };
        let a = run(c);
        assert_eq!(fmi2SetFMUstate(c, s), OK);
        assert_eq!(run(c), a);
        let mut s2: fmi2FMUstate = null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut s2), OK);
        assert_eq!(fmi2SetFMUstate(c, s2), OK);
        assert_eq!(run(c), a);
        for pos in [0, 20, size / 2, size - 1] {
            let mut bad = buf.clone();
            bad[pos] ^= 0x10;
            let mut s3: fmi2FMUstate = null_mut();
            assert_eq!(
                fmi2DeSerializeFMUstate(c, bad.as_ptr(), size, &mut s3),
                ERROR
            );
            assert!(s3.is_null());
        }
        assert_eq!(fmi2SetFMUstate(c, null_mut()), ERROR);
        assert_eq!(fmi2GetFMUstate(c, null_mut()), ERROR);
        // a state of an FMI 3 instance (other token) is refused
        let i3 = instantiate3();
        let mut s3: fmi3FMUState = null_mut();
        assert_eq!(fmi3GetFMUState(i3, &mut s3), OK);
        assert_eq!(fmi2SetFMUstate(c, s3), ERROR);
        assert!(last_error(&msgs).contains("another FMU"));
        assert_eq!(fmi3FreeFMUState(i3, &mut s3), OK);
        fmi3FreeInstance(i3);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
        assert!(s.is_null());
        assert_eq!(fmi2FreeFMUstate(c, &mut s2), OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), OK, "freeing NULL is a no-op");
        let _ = t;
        fmi2FreeInstance(c);
    }
}

/// The same run through the FMI 2 and the FMI 3 API gives bit-identical outputs (one engine).
#[test]
fn fmi2_and_fmi3_agree_to_the_bit() {
    let msgs = Msgs::default();
    let cb = callbacks(&msgs);
    let t = VarTable::new();
    let v = view();
    let p = Params::preset("yuan2025").unwrap();
    let scalars: Vec<u32> = (gearwear::fmi::variables::VR_OUTPUT_BASE
        ..gearwear::fmi::variables::VR_OUTPUT_BASE + 18)
        .collect();
    let map3 = t.vr("pinion.wear_depth");
    let n = (p.n_profile * p.n_face) as usize;
    let map2: Vec<u32> = (0..n as u32).map(|e| VR_ELEMENT_BASE + e).collect();
    unsafe {
        let c2 = instantiate(&cb, &guid(), false);
        let c3 = instantiate3();
        let acc = 1e6;
        initialize_pair(c2, c3, t.vr("wear.acceleration"), acc);
        let (mut a, mut b, mut e, mut last) = (false, false, false, 0.0);
        let mut time = 0.0;
        for k in 0..40 {
            let h = if k % 3 == 0 { 2e-3 } else { 5e-4 };
            if k == 20 {
                assert_eq!(fmi2SetReal(c2, &t.vr("input_torque"), 1, &2000.0), OK);
                assert_eq!(fmi3SetFloat64(c3, &t.vr("input_torque"), 1, &2000.0, 1), OK);
            }
            assert_eq!(fmi2DoStep(c2, time, h, fmi2True), OK);
            assert_eq!(
                fmi3DoStep(c3, time, h, true, &mut a, &mut b, &mut e, &mut last),
                OK
            );
            time += h;
            let mut o2 = vec![0.0; scalars.len()];
            let mut o3 = vec![0.0; scalars.len()];
            assert_eq!(
                fmi2GetReal(c2, scalars.as_ptr(), scalars.len(), o2.as_mut_ptr()),
                OK
            );
            assert_eq!(
                fmi3GetFloat64(
                    c3,
                    scalars.as_ptr(),
                    scalars.len(),
                    o3.as_mut_ptr(),
                    o3.len()
                ),
                OK
            );
            assert_eq!(o2, o3, "step {k}");
        }
        let mut m2 = vec![0.0; n];
        let mut m3 = vec![0.0; n];
        assert_eq!(fmi2GetReal(c2, map2.as_ptr(), n, m2.as_mut_ptr()), OK);
        assert_eq!(fmi3GetFloat64(c3, &map3, 1, m3.as_mut_ptr(), n), OK);
        assert_eq!(m2, m3);
        assert!(m2.iter().any(|&w| w > 0.0), "wear accumulated");
        assert_eq!(get1(c2, v.vr("pinion.wear_depth[3,12]")), m3[2 * 24 + 11]);
        fmi2FreeInstance(c2);
        fmi3FreeInstance(c3);
    }
}

#[test]
fn fmi2_platform_directories() {
    use gearwear::export::{FmiVersion, binary_dir};
    for (tuple, fmi2) in [
        ("x86_64-linux", "linux64"),
        ("x86-linux", "linux32"),
        ("x86_64-windows", "win64"),
        ("x86-windows", "win32"),
        ("x86_64-darwin", "darwin64"),
    ] {
        assert_eq!(binary_dir(tuple, FmiVersion::V2).unwrap(), fmi2);
        assert_eq!(binary_dir(tuple, FmiVersion::V3).unwrap(), tuple);
    }
    let e = binary_dir("aarch64-linux", FmiVersion::V2).unwrap_err();
    assert!(
        e.to_string().contains("FMI 2.0 defines binaries only"),
        "{e}"
    );
    assert!(binary_dir("aarch64-linux", FmiVersion::V3).is_ok());
    assert!(FmiVersion::parse("2.0").is_ok() && FmiVersion::parse("1").is_err());
}

#[test]
fn panic_becomes_fatal_and_instance_stays_freeable() {
    let msgs = Msgs::default();
    let cb = callbacks(&msgs);
    let c = instantiate(&cb, &guid(), false);
    assert_eq!(
        guarded_call_fmi2(c, "fmi2Test", |_| panic!("boom %s")),
        FATAL
    );
    assert!(
        msgs.lock()
            .unwrap()
            .iter()
            .any(|m| m.0 == FATAL && m.2.contains("boom %%s"))
    );
    assert_eq!(unsafe { fmi2EnterInitializationMode(c) }, ERROR);
    assert!(last_error(&msgs).contains("only fmi2FreeInstance is allowed"));
    unsafe { fmi2FreeInstance(c) };
}

/// A resources directory holding the bundled configuration of `iface` (as `gearwear export` writes
/// it) and its path as an FMI 2 resource URI and as an FMI 3 resource path.
fn resources_for(iface: Interface, p: &Params, tag: &str) -> (CString, CString) {
    let dir = std::env::temp_dir().join(format!(
        "gearwear-fmi2-{tag}-{}-{}",
        iface.name(),
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(CONFIG_FILE), config_text(iface, p)).unwrap();
    (
        CString::new(format!("file://{}/", dir.display())).unwrap(),
        CString::new(format!("{}/", dir.display())).unwrap(),
    )
}

/// FMI 2 compliant instance and FMI 3 compliant instance of the same bundled configuration, driven
/// with the same flange motions (speed ramp, a torque-transmitting windup, an input change
/// mid-run, variable step sizes) give bit-identical outputs: the FMI 2 layer selects the interface
/// from config.toml exactly as fmi3InstantiateCoSimulation does.
#[test]
fn fmi2_compliant_and_fmi3_compliant_agree_to_the_bit() {
    let iface = Interface::Compliant;
    let msgs = Msgs::default();
    let cb = callbacks(&msgs);
    let p = Params::preset("yuan2025").unwrap();
    let t = VarTable::for_interface(iface);
    let v2 = Fmi2Table::new(&t, p.n_profile as usize, p.n_face as usize);
    let (uri, path) = resources_for(iface, &p, "bit");
    let guid = CString::new(fmi2_guid_for(iface, &p)).unwrap();
    let tok = CString::new(instantiation_token_for(iface, &p)).unwrap();
    assert_ne!(guid, self::guid(), "the compliant FMU has its own GUID");
    // every scalar output of the interface, and the pinion wear map
    let outs: Vec<u32> = t
        .variables()
        .iter()
        .filter(|v| {
            v.causality == gearwear::fmi::variables::Causality::Output
                && v.dims == gearwear::fmi::variables::Dims::Scalar
                && v.ty == gearwear::fmi::variables::FmiType::Float64
        })
        .map(|v| v.vr)
        .collect();
    assert!(outs.contains(&t.vr("flange_a.tau")) && outs.contains(&t.vr("flange_b.tau")));
    let n = (p.n_profile * p.n_face) as usize;
    let map2: Vec<u32> = (1..=p.n_profile)
        .flat_map(|i| (1..=p.n_face).map(move |k| (i, k)))
        .map(|(i, k)| v2.vr(&format!("pinion.wear_depth[{i},{k}]")))
        .collect();
    let ins = [
        t.vr("flange_a.phi"),
        t.vr("flange_a.w"),
        t.vr("flange_b.phi"),
        t.vr("flange_b.w"),
    ];
    unsafe {
        // the rig GUID does not open the compliant configuration
        let wrong = fmi2Instantiate(
            c"t2".as_ptr(),
            fmi2CoSimulation,
            self::guid().as_ptr(),
            uri.as_ptr(),
            &cb,
            fmi2False,
            fmi2False,
        );
        assert!(wrong.is_null() && last_error(&msgs).contains("GUID mismatch"));
        let c2 = fmi2Instantiate(
            c"t2".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb,
            fmi2False,
            fmi2False,
        );
        assert!(!c2.is_null(), "{}", last_error(&msgs));
        let c3 = fmi3InstantiateCoSimulation(
            c"t3".as_ptr(),
            tok.as_ptr(),
            path.as_ptr(),
            false,
            false,
            false,
            false,
            null(),
            0,
            null_mut(),
            None,
            null(),
        );
        assert!(!c3.is_null());
        // a rig-only variable does not exist in the FMI 2 compliant FMU
        assert_eq!(
            fmi2SetReal(c2, &VarTable::new().vr("output_speed"), 1, &1.0),
            ERROR
        );
        let acc = 1e6;
        initialize_pair(c2, c3, t.vr("wear.acceleration"), acc);
        // flange_b speed / flange_a speed: the rigid kinematics φ_b = φ_a/i, i = z₂/z₁
        let ratio = p.pinion.teeth as f64 / p.wheel.teeth as f64;
        let (mut a, mut b, mut e, mut last) = (false, false, false, 0.0);
        let (mut time, mut phi_a) = (0.0, 0.0);
        let mut saw_torque = false;
        for k in 0..40 {
            let h = if k % 3 == 0 { 2e-3 } else { 5e-4 };
            // ramp to 100 rad/s over 20 ms, then a windup step of 0.02 rad at the input flange
            let w_a = 100.0 * (time / 0.02_f64).min(1.0);
            phi_a += w_a * h;
            let lead = if k >= 20 { 0.02 } else { 0.0 };
            let u = [phi_a + lead, w_a, phi_a * ratio, w_a * ratio];
            assert_eq!(fmi2SetReal(c2, ins.as_ptr(), 4, u.as_ptr()), OK);
            assert_eq!(fmi3SetFloat64(c3, ins.as_ptr(), 4, u.as_ptr(), 4), OK);
            assert_eq!(fmi2DoStep(c2, time, h, fmi2True), OK);
            assert_eq!(
                fmi3DoStep(c3, time, h, true, &mut a, &mut b, &mut e, &mut last),
                OK
            );
            time += h;
            let mut o2 = vec![0.0; outs.len()];
            let mut o3 = vec![0.0; outs.len()];
            assert_eq!(
                fmi2GetReal(c2, outs.as_ptr(), outs.len(), o2.as_mut_ptr()),
                OK
            );
            assert_eq!(
                fmi3GetFloat64(c3, outs.as_ptr(), outs.len(), o3.as_mut_ptr(), o3.len()),
                OK
            );
            // compare the bit patterns (also equal NaNs, if any)
            let bits = |o: &[f64]| o.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&o2), bits(&o3), "step {k}");
            saw_torque |= get1(c2, t.vr("flange_a.tau")) != 0.0;
        }
        assert!(saw_torque, "the flanges transmitted torque");
        let mut m2 = vec![0.0; n];
        let mut m3 = vec![0.0; n];
        assert_eq!(fmi2GetReal(c2, map2.as_ptr(), n, m2.as_mut_ptr()), OK);
        let map3 = t.vr("pinion.wear_depth");
        assert_eq!(fmi3GetFloat64(c3, &map3, 1, m3.as_mut_ptr(), n), OK);
        assert_eq!(m2, m3);
        fmi2FreeInstance(c2);
        fmi3FreeInstance(c3);
    }
}

/// Position (1-based) of each ScalarVariable of an FMI 2 model description, read from the XML.
fn scalar_positions(xml: &str) -> std::collections::HashMap<String, usize> {
    xml.split("<ScalarVariable")
        .skip(1)
        .enumerate()
        .map(|(i, chunk)| {
            let name = chunk
                .split("name=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap();
            (name.to_string(), i + 1)
        })
        .collect()
}

/// The FMI 2.0 model descriptions of the coupled interfaces: their own GUIDs, the interface's
/// variables and causalities, and `<Outputs><Unknown dependencies>` as the FMI 3 `<Output
/// dependencies>` (ScalarVariable indices, 1-based, FMI 2.0.5 §2.2.8); the rig keeps its
/// description (checked against the file by `checked_in_fmi2_model_description_is_generated`).
#[test]
fn fmi2_model_description_of_coupled_interfaces() {
    let p = Params::preset("yuan2025").unwrap();
    let rig = fmi2_model_description_xml(&p);
    assert_eq!(rig, fmi2_model_description_xml_for(Interface::Rig, &p));
    assert!(!rig.contains("dependencies="));
    for (iface, deps) in [
        (
            Interface::Compliant,
            vec![
                ("flange_a.tau", vec!["flange_a.phi", "flange_a.w"]),
                ("flange_b.tau", vec!["flange_b.phi", "flange_b.w"]),
            ],
        ),
        (
            Interface::Mixed,
            vec![
                ("flange_a.phi", vec![]),
                ("flange_a.w", vec![]),
                ("flange_b.tau", vec!["flange_b.phi", "flange_b.w"]),
            ],
        ),
    ] {
        let xml = fmi2_model_description_xml_for(iface, &p);
        let guid = fmi2_guid_for(iface, &p);
        assert!(xml.contains(&format!("guid=\"{guid}\"")));
        assert_ne!(guid, fmi2_guid(&p));
        assert!(
            !xml.contains("name=\"output_speed\"") && !xml.contains("name=\"input_torque[1]\"")
        );
        let pos = scalar_positions(&xml);
        let outputs = xml
            .split("<Outputs>")
            .nth(1)
            .unwrap()
            .split("</Outputs>")
            .next()
            .unwrap();
        let n_out = xml.matches("causality=\"output\"").count();
        assert_eq!(outputs.matches("<Unknown ").count(), n_out, "{iface:?}");
        for (out, ins) in deps {
            let idx: Vec<String> = ins.iter().map(|n| pos[*n].to_string()).collect();
            let kinds = vec!["constant"; ins.len()].join(" ");
            let want = if ins.is_empty() {
                format!("<Unknown index=\"{}\" dependencies=\"\"/>", pos[out])
            } else {
                format!(
                    "<Unknown index=\"{}\" dependencies=\"{}\" dependenciesKind=\"{kinds}\"/>",
                    pos[out],
                    idx.join(" ")
                )
            };
            assert!(
                outputs.contains(&want),
                "{iface:?}: {want} not in {outputs}"
            );
            for n in ins {
                assert!(
                    xml.contains(&format!("name=\"{n}\""))
                        && xml
                            .split(&format!("name=\"{n}\""))
                            .nth(1)
                            .unwrap()
                            .split('>')
                            .next()
                            .unwrap()
                            .contains("causality=\"input\""),
                    "{n} is an input"
                );
            }
        }
        // state-only outputs: no direct feedthrough
        let w = pos["pinion.wear_depth_max"];
        assert!(outputs.contains(&format!("<Unknown index=\"{w}\" dependencies=\"\"/>")));
    }
}
