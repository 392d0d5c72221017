//! Rig regression pin: a short run of the `rig` interface through the FMI 3.0 C API (the functions
//! the cdylib exports) with the configuration tests/data/rig_pin.toml, compared bit for bit with
//! tests/data/rig_pin.json.
//!
//! The pinned values are a regression guard for the rig interface, not a physics reference. They
//! were first pinned from commit 9adccc8 (before issue 8; the drivetrain branch reproduced them bit
//! for bit, commits c66d2a6..88d10bb) and re-pinned from main whenever a merged issue changed the
//! rig's physics on purpose: 0322af2 (issue 9: edge contact, per-point contact lengths), 13b4b87
//! (issue 10: compliance defaults), 8e76551 (issue 10: plate-strip coupling calibrated on converged FE data); b118e73 (LTCA small Cholesky kernel in place of faer's: the same model, other rounding; every pinned value moved by at most 1.3e-14 relative, the update count and steps unchanged); fbf4b4c (on purpose, three model changes together: the slice model's tooth compliance at the gear-body FE level with the tables balanced on Σ c·F = P and the coast phase from the tooth thicknesses; the tip edge contacts booked on the flank points they touch, the wear of the tip edge arcs, corner contact of sharp edges and the wheel lever of wheel-edge contacts; the mesh friction loss outputs, which leave the rig's pinned outputs unchanged at the defaults; plus the extrapolated Newton starts of the table build, ≤ 1.3e-11 relative on their own); 81d58f9 (the table build's gap-extrapolated level starts and ISO 6336-1 first active set: the same solution within the solver's tolerances, every pinned value moved by at most 8.1e-10 relative (one contact stress value; all others ≤ 2e-11), the update count and steps unchanged). Re-pin only on purpose, from the commit whose rig is the reference:
//! `GEARWEAR_REPIN=<commit> cargo test --release --test rig_regression` (say why in the commit).
use gearwear::Params;
use gearwear::fmi::variables::VarTable;
use gearwear::fmi::*;
use serde_json::{Value, json};
use std::ffi::{CString, c_char, c_int, c_void};
use std::ptr::null;

unsafe extern "C" fn quiet(_: *mut c_void, _: c_int, _: *const c_char, _: *const c_char) {}

const SCALARS: [&str; 12] = [
    "mesh_force",
    "transmission_error",
    "static_transmission_error",
    "mesh_stiffness",
    "mesh_error",
    "contact_stress_max",
    "output_speed",
    "output_torque",
    "pinion.wear_depth_max",
    "wheel.wear_depth_max",
    "wear_cycles",
    "surface_updates",
];
const ARRAYS: [&str; 4] = [
    "pinion.wear_depth",
    "wheel.wear_depth",
    "pinion.contact_stress",
    "wheel.contact_stress",
];

fn data_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data")
}

/// The pinned run: 1 ms communication steps; 60 steps at the configuration's 1000 r/min / 3200 N m,
/// then 40 steps at 1200 r/min / 2500 N m (inputs changed between steps). Returns the recorded
/// outputs as JSON.
fn run_rig() -> Value {
    let text = std::fs::read_to_string(data_dir().join("rig_pin.toml")).unwrap();
    let params = Params::from_toml_str(&text).unwrap();
    let dir = std::env::temp_dir().join(format!("gearwear-rig-pin-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(CONFIG_FILE), params.to_toml_string()).unwrap();
    let res = CString::new(format!("{}/", dir.display())).unwrap();
    let tok = CString::new(instantiation_token(&params)).unwrap();
    let t = VarTable::new();
    let (np, nf) = (params.n_profile as usize, params.n_face as usize);
    let mut record = serde_json::Map::new();
    unsafe {
        let inst = fmi3InstantiateCoSimulation(
            c"pin".as_ptr(),
            tok.as_ptr(),
            res.as_ptr(),
            false,
            false,
            false,
            false,
            null(),
            0,
            std::ptr::null_mut(),
            Some(quiet),
            null(),
        );
        assert!(!inst.is_null());
        assert_eq!(
            fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(inst), OK);
        let get = |name: &str| -> f64 {
            let vr = t.vr(name);
            let mut v = 0.0;
            assert_eq!(fmi3GetFloat64(inst, &vr, 1, &mut v, 1), OK);
            v
        };
        let mut series = Vec::new();
        let h = 1e-3;
        for i in 0..100 {
            if i == 60 {
                let vrs = [t.vr("input_speed"), t.vr("input_torque")];
                let vals = [1200.0 * std::f64::consts::PI / 30.0, 2500.0];
                assert_eq!(fmi3SetFloat64(inst, vrs.as_ptr(), 2, vals.as_ptr(), 2), OK);
            }
            let (mut a, mut b, mut c, mut last) = (false, false, false, 0.0);
            assert_eq!(
                fmi3DoStep(
                    inst,
                    i as f64 * h,
                    h,
                    true,
                    &mut a,
                    &mut b,
                    &mut c,
                    &mut last
                ),
                OK
            );
            if i % 10 == 9 {
                let row: serde_json::Map<String, Value> = SCALARS
                    .iter()
                    .map(|n| (n.to_string(), json!(get(n))))
                    .collect();
                series.push(Value::Object(row));
            }
        }
        record.insert("series_every_10_steps".into(), Value::Array(series));
        for name in ARRAYS {
            let vr = t.vr(name);
            let mut v = vec![0.0; np * nf];
            assert_eq!(fmi3GetFloat64(inst, &vr, 1, v.as_mut_ptr(), np * nf), OK);
            record.insert(name.to_string(), json!(v));
        }
        fmi3FreeInstance(inst);
    }
    let _ = std::fs::remove_dir_all(&dir);
    Value::Object(record)
}

fn compare(path: &str, pinned: &Value, now: &Value, bad: &mut Vec<String>) {
    match (pinned, now) {
        (Value::Object(a), Value::Object(b)) => {
            for (k, va) in a {
                match b.get(k) {
                    Some(vb) => compare(&format!("{path}.{k}"), va, vb, bad),
                    None => bad.push(format!("{path}.{k}: missing")),
                }
            }
        }
        (Value::Array(a), Value::Array(b)) => {
            if a.len() != b.len() {
                bad.push(format!("{path}: length {} vs pinned {}", b.len(), a.len()));
                return;
            }
            for (i, (va, vb)) in a.iter().zip(b).enumerate() {
                compare(&format!("{path}[{i}]"), va, vb, bad);
            }
        }
        (Value::Number(a), Value::Number(b)) => {
            let (x, y) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            if x.to_bits() != y.to_bits() {
                bad.push(format!("{path}: {y:e} vs pinned {x:e}"));
            }
        }
        _ => bad.push(format!("{path}: type differs")),
    }
}

#[test]
fn rig_reproduces_the_pinned_run_bit_for_bit() {
    let now = run_rig();
    let file = data_dir().join("rig_pin.json");
    if let Some(commit) = std::env::var_os("GEARWEAR_REPIN") {
        let commit = commit.to_string_lossy();
        let doc = json!({
            "provenance": format!("pinned from commit {commit}, regression guard for the rig interface, not a physics reference"),
            "config": "tests/data/rig_pin.toml",
            "run": "tests/rig_regression.rs::run_rig",
            "values": now,
        });
        std::fs::write(&file, serde_json::to_string_pretty(&doc).unwrap() + "\n").unwrap();
        return;
    }
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    let pinned = &doc["values"];
    let w = pinned["pinion.wear_depth"].as_array().unwrap();
    assert!(
        w.iter().any(|v| v.as_f64().unwrap() > 0.0),
        "the pin has non-zero wear"
    );
    let mut bad = Vec::new();
    compare("", pinned, &now, &mut bad);
    assert!(
        bad.is_empty(),
        "{} values differ from the pin, first: {:?}",
        bad.len(),
        &bad[..bad.len().min(10)]
    );
}
