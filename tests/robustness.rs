//! Untrusted input never reaches a panic: parameter sets that pass validation build a model (the
//! slice compliance must stay positive) and
//! deserialized FMU states are validated field by field (targeted and random mutations with the
//! checksum recomputed).
use gearwear::Simulation;
use gearwear::fmi::variables::{Interface, VarTable};
use gearwear::fmi::*;
use gearwear::params::{PRESETS, ParamKind, Params, Variability, params_table};
use proptest::prelude::*;
use serde_json::Value;
use sha2::{Digest, Sha256};
use std::ffi::c_int;
use std::ptr::null_mut;

mod common;
use common::fmi3::{instantiate, last_error};
use common::log::Msgs;

fn step(inst: fmi3Instance, t: f64, h: f64) -> c_int {
    let (mut a, mut b, mut c, mut last) = (false, false, false, 0.0);
    unsafe { fmi3DoStep(inst, t, h, true, &mut a, &mut b, &mut c, &mut last) }
}

/// The Sainsot fillet-foundation fit goes negative for thin root sections: 345 pinion teeth or
/// 400 wheel teeth (inside the tooth-count range) are refused at validation, naming the parameter.
#[test]
fn too_many_teeth_are_refused_at_validation() {
    for (name, z) in [("pinion.teeth", 345.0), ("wheel.teeth", 400.0)] {
        let mut p = Params::preset("yuan2025").unwrap();
        p.set(name, z).unwrap();
        let e = p.validate().unwrap_err();
        assert_eq!(e.name, name, "{e}");
        assert!(e.reason.contains("largest accepted"), "{e}");
        // the stated largest accepted count is accepted and builds its tables
        let zmax: f64 = e
            .reason
            .split(&format!("accepted {name} is "))
            .nth(1)
            .unwrap()
            .split(';')
            .next()
            .unwrap()
            .split_whitespace()
            .next()
            .unwrap()
            .parse()
            .unwrap();
        let mut q = Params::preset("yuan2025").unwrap();
        q.set(name, zmax).unwrap();
        q.validate().unwrap();
        q.set(name, zmax + 1.0).unwrap();
        assert!(q.validate().is_err());
        // CLI: exit status 2 and the parameter named
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_gearwear"))
            .args([
                "ltca",
                "--preset",
                "yuan2025",
                "--set",
                &format!("{name}={z}"),
            ])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&out.stderr).contains(name));
        // FMU: Error (not Fatal) at fmi3ExitInitializationMode, naming the parameter
        let msgs = Msgs::default();
        let inst = instantiate(&msgs);
        let vr = VarTable::for_interface(Interface::Rig).vr(name);
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
                OK
            );
            let v = z as i32;
            let st = fmi3SetInt32(inst, &vr, 1, &v, 1);
            if st == OK {
                assert_eq!(fmi3ExitInitializationMode(inst), ERROR);
            } else {
                assert_eq!(st, ERROR);
            }
            assert!(last_error(&msgs).contains(name), "{}", last_error(&msgs));
            fmi3FreeInstance(inst);
        }
    }
}

/// Resolution parameters kept small so that one case builds its tables quickly.
const SMALL: [(&str, f64); 5] = [
    ("n_profile", 8.0),
    ("n_face", 4.0),
    ("mesh_positions", 8.0),
    ("load_levels", 2.0),
    ("steps_per_mesh", 16.0),
];

fn small(mut p: Params) -> Params {
    for (n, v) in SMALL {
        p.set(n, v).unwrap();
    }
    p
}

/// Geometry, LTCA tables and a few steps of a parameter set that passed validation: none of them
/// may fail or panic.
fn builds(p: Params) -> Result<(), String> {
    let mut sim = Simulation::new(p.clone()).map_err(|e| format!("{e:?}"))?;
    sim.advance(3.0 * sim.internal_step())
        .map_err(|e| format!("{e:?}"))?;
    Ok(())
}

#[test]
fn every_preset_builds_at_the_range_ends_of_each_parameter() {
    // each numeric parameter at its min and max (one at a time) on every preset
    let mut tried = 0;
    let mut refused = 0;
    for (preset, _) in PRESETS {
        for spec in params_table() {
            if SMALL.iter().any(|(n, _)| *n == spec.name)
                || spec.variability == Variability::Tunable && spec.name.starts_with("flange")
            {
                continue;
            }
            for v in [spec.min, spec.max] {
                let mut p = small(Params::preset(preset).unwrap());
                p.set(spec.name, v).unwrap();
                tried += 1;
                if p.validate().is_err() {
                    refused += 1;
                    continue;
                }
                if let Err(e) = builds(p) {
                    panic!(
                        "{preset}: {} = {v} passes validation but does not build: {e}",
                        spec.name
                    );
                }
            }
        }
    }
    eprintln!("range ends: {tried} sets, {refused} refused at validation, the rest built");
}

fn combination() -> impl Strategy<Value = (usize, Vec<(usize, f64)>)> {
    let specs: Vec<_> = params_table().collect();
    let n = specs.len();
    (
        0..PRESETS.len(),
        prop::collection::vec((0..n, 0.0f64..=1.0), 1..5),
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, failure_persistence: None, ..ProptestConfig::default() })]
    /// Random combinations of up to four parameters anywhere in their ranges: validation refuses
    /// the set or it builds.
    #[test]
    fn random_combinations_validate_or_build((preset, picks) in combination()) {
        let specs: Vec<_> = params_table().collect();
        let mut p = small(Params::preset(PRESETS[preset].0).unwrap());
        for (i, u) in picks {
            let s = specs[i];
            if SMALL.iter().any(|(n, _)| *n == s.name) {
                continue;
            }
            let mut v = s.min + u * (s.max - s.min);
            if s.kind == ParamKind::Integer {
                v = v.round();
            }
            p.set(s.name, v).unwrap();
        }
        if p.validate().is_ok() {
            prop_assert!(builds(p.clone()).is_ok(), "{:?}", builds(p));
        }
    }
}

// ------------------------------------------------------------------ FMU states

const HEAD: usize = 16 + 32;

fn serialize(inst: fmi3Instance) -> Vec<u8> {
    unsafe { common::fmi3::serialize_state(inst) }
}

fn inflate(buf: &[u8]) -> Value {
    use std::io::Read;
    let mut out = Vec::new();
    flate2::read::DeflateDecoder::new(&buf[HEAD..])
        .read_to_end(&mut out)
        .unwrap();
    serde_json::from_slice(&out).unwrap()
}

fn envelope(json: &Value, magic: &[u8]) -> Vec<u8> {
    use std::io::Write;
    let mut e = flate2::write::DeflateEncoder::new(Vec::new(), flate2::Compression::new(6));
    e.write_all(&serde_json::to_vec(json).unwrap()).unwrap();
    let body = e.finish().unwrap();
    let mut out = magic[..16].to_vec();
    out.extend_from_slice(&Sha256::digest(&body));
    out.extend_from_slice(&body);
    out
}

/// Deserialize, and if accepted set the state and step: returns the statuses.
fn try_state(inst: fmi3Instance, buf: &[u8], time: f64) -> (c_int, c_int) {
    unsafe {
        let mut s: fmi3FMUState = null_mut();
        let st = fmi3DeserializeFMUState(inst, buf.as_ptr(), buf.len(), &mut s);
        if st != OK {
            assert!(s.is_null());
            return (st, OK);
        }
        let mut worst = fmi3SetFMUState(inst, s);
        if worst == OK {
            for k in 0..3 {
                let r = step(inst, time + k as f64 * 1e-4, 1e-4);
                worst = worst.max(r);
                if r != OK {
                    break;
                }
            }
        }
        assert_eq!(fmi3FreeFMUState(inst, &mut s), OK);
        (st, worst)
    }
}

fn set_path(v: &mut Value, path: &[&str], x: Value) {
    let mut cur = v;
    for k in &path[..path.len() - 1] {
        cur = cur.get_mut(*k).unwrap();
    }
    *cur.get_mut(path[path.len() - 1]).unwrap() = x;
}

fn stepped_instance(msgs: &Msgs, steps: usize) -> (fmi3Instance, Vec<u8>) {
    let inst = instantiate(msgs);
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(inst), OK);
    }
    for k in 0..steps {
        assert_eq!(step(inst, k as f64 * 1e-3, 1e-3), OK);
    }
    let buf = serialize(inst);
    (inst, buf)
}

/// The serialized state after 100 steps stays below 200 kB (derivable parts rebuilt on restore);
/// the restore time is printed (a figure, not asserted).
#[test]
fn compact_state_after_100_steps() {
    let msgs = Msgs::default();
    let (inst, buf) = stepped_instance(&msgs, 100);
    let t0 = std::time::Instant::now();
    let n = 5;
    for _ in 0..n {
        let mut s: fmi3FMUState = null_mut();
        assert_eq!(
            unsafe { fmi3DeserializeFMUState(inst, buf.as_ptr(), buf.len(), &mut s) },
            OK
        );
        assert_eq!(unsafe { fmi3FreeFMUState(inst, &mut s) }, OK);
    }
    let restore = t0.elapsed().as_secs_f64() * 1e3 / n as f64;
    // the part of it that is one LTCA table build (the same build the restore does)
    let p = Params::preset("yuan2025").unwrap();
    let geo = gearwear::geometry::PairGeometry::new(&p).unwrap();
    let surf = gearwear::surface::Surfaces::new(&p, &geo).unwrap();
    let t1 = std::time::Instant::now();
    for _ in 0..n {
        gearwear::excitation::MeshTables::build(&p, &geo, &surf).unwrap();
    }
    let build = t1.elapsed().as_secs_f64() * 1e3 / n as f64;
    eprintln!(
        "serialized state after 100 steps: {} bytes; deserialize (validate + rebuild): {restore:.1} ms, \
         of which one LTCA table build {build:.1} ms",
        buf.len()
    );
    assert!(buf.len() <= 200_000, "{} bytes", buf.len());
    assert!(
        inflate(&buf)["state"]["sim"]["tables"]
            .get("rebuild_for_torque")
            .is_some(),
        "the tables were stored, not rebuilt"
    );
    unsafe { fmi3FreeInstance(inst) };
}

#[test]
fn hostile_state_fields_are_refused_naming_the_field() {
    let msgs = Msgs::default();
    let (inst, buf) = stepped_instance(&msgs, 5);
    let json = inflate(&buf);
    let t = json["state"]["time"].as_f64().unwrap();
    // the unmodified state (re-enveloped) is accepted
    assert_eq!(try_state(inst, &envelope(&json, &buf), t), (OK, OK));
    let cases: Vec<(Vec<&str>, Value, &str)> = vec![
        (
            vec!["state", "sim", "params", "wear", "update_threshold"],
            0.0.into(),
            "update_threshold",
        ),
        (
            vec!["state", "params", "wear", "update_threshold"],
            0.0.into(),
            "update_threshold",
        ),
        (
            vec!["state", "sim", "params", "n_profile"],
            100000000.into(),
            "n_profile",
        ),
        (
            vec!["state", "sim", "params", "steps_per_mesh"],
            0.into(),
            "steps_per_mesh",
        ),
        (vec!["state", "sim", "pending"], 1e300.into(), "pending"),
        (vec!["state", "sim", "pending"], 1.0.into(), "pending"),
        (
            vec!["state", "sim", "step_in_mesh"],
            100000.into(),
            "step_in_mesh",
        ),
        (
            vec!["state", "sim", "tables", "rebuild_for_torque"],
            1e300.into(),
            "tables.rebuild_for_torque",
        ),
        (
            vec!["state", "sim", "tables", "rebuild_for_torque"],
            (-5.0).into(),
            "tables.rebuild_for_torque",
        ),
        (
            vec!["state", "sim", "surfaces", "wheel", "wear_applied"],
            Value::Array(vec![1.0.into(); 3]),
            "wheel.wear_applied",
        ),
        (
            vec!["state", "sim", "loads"],
            Value::Array(vec![1.0.into()]),
            "sim.loads",
        ),
        (
            vec!["state", "sim", "surfaces", "pinion", "wear"],
            Value::Array(vec![]),
            "surfaces.pinion.wear",
        ),
        (
            vec!["state", "sim", "wear", "crossings"],
            (-3).into(),
            "wear.crossings",
        ),
        (vec!["state", "sim", "state", "flank"], 7.into(), "flank"),
    ];
    // stored tables (as when a rebuild would not reproduce them) are checked against the structure
    let mut full = json.clone();
    let tables = gearwear::excitation::MeshTables::build(
        &{
            let mut p = Params::preset("yuan2025").unwrap();
            p.input_torque = p.input_torque.abs();
            p
        },
        &gearwear::geometry::PairGeometry::new(&Params::preset("yuan2025").unwrap()).unwrap(),
        &serde_json::from_value(json["state"]["sim"]["surfaces"].clone()).unwrap(),
    )
    .unwrap();
    full["state"]["sim"]["tables"] = serde_json::to_value(&tables).unwrap();
    assert_eq!(try_state(inst, &envelope(&full, &buf), t), (OK, OK));
    for (path, x, field) in [
        (
            vec!["state", "sim", "tables", "positions"],
            Value::from(7),
            "tables.positions",
        ),
        (
            vec!["state", "sim", "tables", "loads"],
            Value::Array(vec![]),
            "tables.loads",
        ),
        (
            vec!["state", "sim", "tables", "pairs"],
            Value::from(1_000_000_000u64),
            "tables.pairs",
        ),
    ] {
        let mut j = full.clone();
        set_path(&mut j, &path, x.clone());
        assert_eq!(
            try_state(inst, &envelope(&j, &buf), t).0,
            ERROR,
            "{path:?} = {x} accepted"
        );
        assert!(
            last_error(&msgs).contains(field),
            "{path:?}: {}",
            last_error(&msgs)
        );
    }
    for (path, x, field) in cases {
        let mut j = json.clone();
        set_path(&mut j, &path, x.clone());
        let (st, _) = try_state(inst, &envelope(&j, &buf), t);
        assert_eq!(st, ERROR, "{path:?} = {x} accepted");
        let m = last_error(&msgs);
        assert!(m.contains(field), "{path:?}: {m}");
    }
    unsafe { fmi3FreeInstance(inst) };
}

/// xorshift64*: a fixed, dependency-free random sequence for the mutations.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545F4914F6CDD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Every value's path in the JSON tree (object keys and array indices).
fn paths(v: &Value, cur: &mut Vec<Value>, out: &mut Vec<Vec<Value>>) {
    out.push(cur.clone());
    match v {
        Value::Object(o) => {
            for (k, e) in o {
                cur.push(k.clone().into());
                paths(e, cur, out);
                cur.pop();
            }
        }
        Value::Array(a) => {
            // a few elements of long arrays are enough (the checks are per array)
            for i in [0, a.len() / 2, a.len().saturating_sub(1)] {
                if i < a.len()
                    && !out
                        .last()
                        .is_some_and(|p| p.last() == Some(&Value::from(i)))
                {
                    cur.push(i.into());
                    paths(&a[i], cur, out);
                    cur.pop();
                }
            }
        }
        _ => {}
    }
}

/// The value at `path`, if it still exists (an earlier mutation of the same state may have
/// removed or shortened one of its parents).
fn at<'a>(v: &'a mut Value, path: &[Value]) -> Option<&'a mut Value> {
    let mut cur = v;
    for k in path {
        cur = match k {
            Value::String(s) => cur.get_mut(s.as_str())?,
            Value::Number(n) => cur.get_mut(n.as_u64()? as usize)?,
            _ => unreachable!(),
        };
    }
    Some(cur)
}

#[test]
fn random_state_mutations_never_panic() {
    let msgs = Msgs::default();
    let (inst, buf) = stepped_instance(&msgs, 100);
    eprintln!("serialized state after 100 steps: {} bytes", buf.len());
    if let Ok(path) = std::env::var("GEARWEAR_DUMP_STATE") {
        std::fs::write(path, &buf).unwrap();
    }
    let json = inflate(&buf);
    let t = json["state"]["time"].as_f64().unwrap();
    let mut all = Vec::new();
    paths(&json, &mut Vec::new(), &mut all);
    let hostile = [
        0.0,
        -1.0,
        1.0,
        0.5,
        1e300,
        -1e300,
        1e8,
        4294967296.0,
        1e-300,
        3.0,
    ];
    let mut rng = Rng(0x9E3779B97F4A7C15);
    let (mut accepted, mut refused) = (0, 0);
    let n: usize = std::env::var("GEARWEAR_MUTATIONS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(400);
    for _ in 0..n {
        let mut j = json.clone();
        for _ in 0..1 + rng.below(2) {
            let p = &all[rng.below(all.len())];
            if p.is_empty() {
                continue;
            }
            let Some(target) = at(&mut j, p) else {
                continue;
            };
            *target = match target.clone() {
                Value::Number(x) => {
                    let h = hostile[rng.below(hostile.len())];
                    let x = x.as_f64().unwrap();
                    let y = [h, -x, 2.0 * x, x + 1.0, x - 1.0][rng.below(5)];
                    if y.fract() == 0.0 && y.abs() < 1e15 && rng.below(2) == 0 {
                        Value::from(y as i64)
                    } else {
                        Value::from(y)
                    }
                }
                Value::Bool(b) => Value::Bool(!b),
                Value::Array(mut a) => {
                    match rng.below(3) {
                        0 => a.truncate(rng.below(a.len() + 1)),
                        1 if !a.is_empty() => a.push(a[0].clone()),
                        _ => a.clear(),
                    }
                    Value::Array(a)
                }
                Value::Object(mut o) => {
                    if let Some(k) = o.keys().nth(rng.below(o.len().max(1))).cloned() {
                        o.remove(&k);
                    }
                    Value::Object(o)
                }
                Value::String(_) => Value::from("Bogus"),
                Value::Null => Value::from(1.0),
            };
        }
        let (st, run) = try_state(inst, &envelope(&j, &buf), t);
        assert_ne!(st, FATAL, "deserialize went fatal: {}", last_error(&msgs));
        assert_ne!(
            run,
            FATAL,
            "an accepted state went fatal: {}",
            last_error(&msgs)
        );
        if st == OK {
            accepted += 1
        } else {
            refused += 1
        }
    }
    eprintln!(
        "{n} mutated states: {accepted} accepted (set + 3 steps without Fatal), {refused} refused"
    );
    unsafe { fmi3FreeInstance(inst) };
}

// ------------------------------------------------------------------ SSV and TOML files

fn ssv(params: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="x">
  <ssv:Parameters>{params}</ssv:Parameters>
</ssv:ParameterSet>"#
    )
}

#[test]
fn strict_ssv_files() {
    use gearwear::ssp::{params_from_file, params_from_ssv_str};
    // duplicated parameter
    let e = params_from_ssv_str(&ssv(
        r#"<ssv:Parameter name="face_width"><ssv:Real value="0.05"/></ssv:Parameter>
           <ssv:Parameter name="face_width"><ssv:Real value="0.06"/></ssv:Parameter>"#,
    ))
    .unwrap_err();
    assert!(e.name == "face_width" && e.reason.contains("twice"), "{e}");
    // ssv:Integer for a real parameter, ssv:Real for an integer one
    let e = params_from_ssv_str(&ssv(
        r#"<ssv:Parameter name="face_width"><ssv:Integer value="1"/></ssv:Parameter>"#,
    ))
    .unwrap_err();
    assert!(
        e.name == "face_width" && e.reason.contains("ssv:Integer") && e.reason.contains("ssv:Real"),
        "{e}"
    );
    let e = params_from_ssv_str(&ssv(
        r#"<ssv:Parameter name="pinion.teeth"><ssv:Real value="31"/></ssv:Parameter>"#,
    ))
    .unwrap_err();
    assert!(
        e.name == "pinion.teeth" && e.reason.contains("ssv:Integer"),
        "{e}"
    );
    // malformed XML: the file and the line are named
    let dir = std::env::temp_dir().join(format!("gearwear-ssv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("bad.ssv");
    let text = ssv(
        r#"<ssv:Parameter name="face_width"><ssv:Real value="0.05"/></ssv:Parameter>
           <ssv:Parameter name="helix_angle"><ssv:Real value="0.2"></ssv:Parameter>"#,
    );
    std::fs::write(&f, &text).unwrap();
    let e = params_from_file(&f).unwrap_err().to_string();
    assert!(e.contains("bad.ssv") && e.contains("line 5"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn toml_errors_quote_a_short_excerpt() {
    let deep = format!("a = {}1{}\n", "[".repeat(2_000_000), "]".repeat(2_000_000));
    let e = Params::from_toml_str(&deep).unwrap_err().to_string();
    assert!(
        e.len() < 400,
        "{} bytes: {}",
        e.len(),
        &e[..400.min(e.len())]
    );
    assert!(e.contains("line 1"), "{e}");
    let e = Params::from_toml_str("face_width = 0.05\nhelix_angle = = 3\n")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("line 2") && e.contains("helix_angle") || e.contains("line 2"),
        "{e}"
    );
}

/// Compaction and restore are exact for every interface, with the coast flanks (their own surfaces,
/// wear model and tables) present and worn: the restored simulation serializes to the same JSON
/// as the original, bit for bit.
#[test]
fn compact_state_restores_bit_identically_with_coast_flanks() {
    use gearwear::drivetrain::Coupling;
    use gearwear::fmi::state_check::{check_snapshot, compact};
    let cases = [
        (Coupling::Rig, 0.0),
        (Coupling::Compliant, 0.0),
        (Coupling::Mixed, 0.0),
        // lagged updates, built position by position on the step path
        (Coupling::Rig, 1.0),
    ];
    for (coupling, lag) in cases {
        let mut p = small(Params::preset("yuan2025").unwrap());
        p.set("wear.acceleration", 1e9).unwrap();
        p.set("wear.update_threshold", 1e-9).unwrap();
        p.set("wear.update_lag", lag).unwrap();
        p.set("threads", 0.0).unwrap();
        let mut sim = Simulation::with_coupling(p.clone(), coupling).unwrap();
        sim.ensure_coast().unwrap();
        for _ in 0..40 {
            sim.advance(sim.internal_step()).unwrap();
        }
        let full = serde_json::json!({
            "mode": "StepMode", "params": p, "sim": serde_json::to_value(&sim).unwrap(),
            "time": 0.0, "start_time": 0.0, "stop_time": null,
        });
        // the simulation marks its tables as the plain rebuild (no proving rebuild when
        // serializing); the restore below rebuilds them and must give the stored ones bit for bit
        let torques = sim.tables_torques();
        assert!(
            torques.0.is_some() && torques.1.is_some(),
            "{coupling:?}: {torques:?}"
        );
        let mut v = full.clone();
        compact(&mut v, torques).unwrap();
        // the same as the compaction that proves every drop by a rebuild
        let mut proved = full.clone();
        compact(&mut proved, (None, None)).unwrap();
        assert_eq!(v, proved, "{coupling:?}");
        assert!(
            v["sim"]["tables"].get("rebuild_for_torque").is_some(),
            "{coupling:?}: main tables kept"
        );
        assert!(
            v["sim"]["coast"]["tables"]
                .get("rebuild_for_torque")
                .is_some(),
            "{coupling:?}: coast tables kept"
        );
        assert!(v["sim"].get("geo").is_none());
        check_snapshot(&mut v).unwrap();
        let back: Simulation = serde_json::from_value(v["sim"].clone()).unwrap();
        assert_eq!(
            serde_json::to_value(&back).unwrap(),
            full["sim"],
            "{coupling:?}"
        );
        if coupling == Coupling::Rig {
            assert!(full["sim"]["surface_updates"].as_u64().unwrap() > 0);
        }
        eprintln!(
            "{coupling:?}, lag {lag}: {} surface updates; restored bit-identically",
            full["sim"]["surface_updates"]
        );
    }
}
