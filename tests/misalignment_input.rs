//! The run-time misalignment input `mesh_misalignment_input`: it adds to `mesh_misalignment`, and a
//! change beyond `mesh_misalignment_tolerance` solves the LTCA tables again. Checked against a
//! simulation built with the same total misalignment and against the closed form of
//! tests/misalignment.rs (ISO 6336-1: the face load of a linear separation F on an elastic mesh
//! of stiffness c per face width falls along the face with slope c·F·cos β_b/w_m).
use gearwear::{Params, Simulation};
use std::time::Instant;

fn params(sets: &[(&str, f64)]) -> Params {
    let mut p = Params::preset("yuan2025").unwrap();
    for (n, v) in [
        ("mesh_positions", 24.0),
        ("load_levels", 6.0),
        ("n_face", 16.0),
        ("n_profile", 12.0),
        ("wear.enabled", 0.0),
    ] {
        p.set(n, v).unwrap();
    }
    for &(n, v) in sets {
        p.set(n, v).unwrap();
    }
    p
}

/// Load per slice over one mesh cycle of the tables at the nominal force, normalised to its mean.
fn face_profile(s: &Simulation) -> Vec<f64> {
    let t = s.tables();
    let f = s.static_force();
    let mut out = vec![0.0; t.pairs * t.slices];
    let mut prof = vec![0.0; t.slices];
    for i in 0..t.positions {
        t.point_loads(i as f64 / t.positions as f64, f, &mut out);
        for p in 0..t.pairs {
            for k in 0..t.slices {
                prof[k] += out[p * t.slices + k];
            }
        }
    }
    let mean = prof.iter().sum::<f64>() / t.slices as f64;
    prof.iter().map(|v| v / mean).collect()
}

fn slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

#[test]
fn input_misalignment_equals_the_parameter_and_follows_the_closed_form() {
    let aligned = Simulation::new(params(&[])).unwrap();
    let base = face_profile(&aligned);
    let g = aligned.geometry();
    let b = g.face_width;
    let f = aligned.static_force();
    let w_m = f / b;
    let c = aligned.tables().mean_stiffness(f) / b;
    let cos_bb = g.base_helix_angle.cos();
    let n = base.len();
    let face: Vec<f64> = (0..n).map(|k| 0.5 - (k as f64 + 0.5) / n as f64).collect();
    let mut run = Simulation::new(params(&[("mesh_misalignment", 4e-6)])).unwrap();
    for input in [4e-6, 12e-6, 20e-6, -2e-6] {
        let t0 = Instant::now();
        run.set_tunable("mesh_misalignment_input", input).unwrap();
        let cost = t0.elapsed().as_secs_f64();
        let total = 4e-6 + input;
        assert_eq!(run.tables_misalignment(), total);
        let built = Simulation::new(params(&[("mesh_misalignment", total)])).unwrap();
        let (pr, pb) = (face_profile(&run), face_profile(&built));
        let d = pr
            .iter()
            .zip(&pb)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let rel: Vec<f64> = pr.iter().zip(&base).map(|(a, b)| a / b).collect();
        let s = slope(&face, &rel);
        let s_ref = c * total * cos_bb / w_m;
        let k_hb = rel.iter().cloned().fold(f64::MIN, f64::max);
        println!(
            "f_ma 4 um + input {:5.1} um: face-load slope {s:.4} (closed form {s_ref:.4}, ratio {:.3}), K_Hbeta {k_hb:.3}; vs built with the total: max diff {d:.1e}; re-solve {cost:.2} s",
            input * 1e6,
            s / s_ref
        );
        assert!(d < 1e-9, "input and parameter give the same tables: {d:e}");
        if total.abs() > 5e-6 {
            assert!((s / s_ref - 1.0).abs() < 0.15, "{s} vs {s_ref}");
        }
    }
}

#[test]
fn changes_within_the_tolerance_keep_the_tables() {
    let mut run = Simulation::new(params(&[("mesh_misalignment_tolerance", 1e-6)])).unwrap();
    let before = run.tables().clone();
    run.set_tunable("mesh_misalignment_input", 0.8e-6).unwrap();
    assert_eq!(run.tables_misalignment(), 0.0);
    assert!(run.tables() == &before, "no re-solve within the tolerance");
    run.set_tunable("mesh_misalignment_input", 1.5e-6).unwrap();
    assert_eq!(run.tables_misalignment(), 1.5e-6);
    assert!(run.tables() != &before, "re-solved beyond it");
    // the simulation runs on with the new tables
    run.advance(1e-3).unwrap();
    assert!(run.outputs().mesh_force > 0.0);
    // out of range: refused with the parameter's name, state unchanged
    let e = run
        .set_tunable("mesh_misalignment_input", 1e-2)
        .unwrap_err()
        .to_string();
    assert!(e.contains("mesh_misalignment_input"), "{e}");
    assert_eq!(run.tables_misalignment(), 1.5e-6);
}

mod common;
use common::fmi3::{instantiate, last_error};
use common::log::Msgs;
use gearwear::fmi::variables::VarTable;
use gearwear::fmi::*;
use std::ptr::null_mut;

unsafe fn step(inst: fmi3Instance, t: f64) -> std::ffi::c_int {
    let (mut a, mut b, mut c, mut last) = (false, false, false, 0.0);
    unsafe { fmi3DoStep(inst, t, 1e-3, true, &mut a, &mut b, &mut c, &mut last) }
}

unsafe fn set(inst: fmi3Instance, name: &str, v: f64) -> std::ffi::c_int {
    let vr = VarTable::new().vr(name);
    unsafe { fmi3SetFloat64(inst, &vr, 1, &v, 1) }
}

unsafe fn get(inst: fmi3Instance, names: &[&str]) -> Vec<f64> {
    let t = VarTable::new();
    let vrs: Vec<u32> = names.iter().map(|n| t.vr(n)).collect();
    let mut out = vec![0.0; names.len()];
    assert_eq!(
        unsafe { fmi3GetFloat64(inst, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) },
        OK
    );
    out
}

/// Through the FMI 3 C API: the inputs change the run (re-solve, new viscosity), and a serialized
/// state taken after a re-solve and after a change within the tolerance restores bit for bit.
#[test]
fn fmu_inputs_and_state_restore_after_a_resolve() {
    let msgs = Msgs::default();
    let names = [
        "mesh_force",
        "contact_stress_max",
        "mesh_power_loss",
        "mesh_efficiency",
        "pinion.wear_depth_max",
    ];
    unsafe {
        let inst = instantiate(&msgs);
        assert_eq!(
            fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(inst), OK);
        let mut t = 0.0;
        for _ in 0..5 {
            assert_eq!(step(inst, t), OK);
            t += 1e-3;
        }
        let before = get(inst, &names);
        assert_eq!(set(inst, "mesh_misalignment_input", 20e-6), OK);
        assert_eq!(set(inst, "oil_temperature", 333.15), OK);
        for _ in 0..5 {
            assert_eq!(step(inst, t), OK);
            t += 1e-3;
        }
        // within the tolerance (0.5 um): no re-solve, but the input value changed
        assert_eq!(set(inst, "mesh_misalignment_input", 20.3e-6), OK);
        let after = get(inst, &names);
        println!("before {before:?}\nafter  {after:?}");
        assert!(
            after[1] > 1.05 * before[1],
            "stress rises with the misalignment"
        );
        assert!(
            after[2] < before[2],
            "less loss in the colder (more viscous) oil"
        );
        // out of range: an error naming the input
        assert_eq!(set(inst, "mesh_misalignment_input", 1.0), ERROR);
        assert!(last_error(&msgs).contains("mesh_misalignment_input"));
        // serialize, restore into a fresh instance, continue both
        let buf = common::fmi3::serialize_state(inst);
        let msgs2 = Msgs::default();
        let other = instantiate(&msgs2);
        assert_eq!(
            fmi3EnterInitializationMode(other, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(other), OK);
        let mut s2: fmi3FMUState = null_mut();
        let st = fmi3DeserializeFMUState(other, buf.as_ptr(), buf.len(), &mut s2);
        assert_eq!(st, OK, "{}", last_error(&msgs2));
        assert_eq!(fmi3SetFMUState(other, s2), OK);
        assert_eq!(fmi3FreeFMUState(other, &mut s2), OK);
        for _ in 0..5 {
            assert_eq!(step(inst, t), OK);
            assert_eq!(step(other, t), OK);
            t += 1e-3;
        }
        let (a, b) = (get(inst, &names), get(other, &names));
        for k in 0..names.len() {
            assert_eq!(a[k].to_bits(), b[k].to_bits(), "{}", names[k]);
        }
        fmi3FreeInstance(inst);
        fmi3FreeInstance(other);
    }
}
