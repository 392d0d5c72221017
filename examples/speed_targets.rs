//! Engine-side figures of the speed targets (a benchmark, not a test), yuan2025 at 1000 r/min and
//! 3200 N m, wear on:
//! - `table`: wall time of one LTCA mesh-cycle table build (mesh_positions × load_levels) on the
//!   calling thread, COUNT builds (median and min);
//! - `steps`: `Simulation::advance(1 ms)` STEPS times at wear acceleration ACCEL for each lag in
//!   LAGS (mesh periods) with `threads` 0 and 1: µs per call (mean), median and worst call, the
//!   worst call that applied a surface update, and the number of updates. This is the engine
//!   without an importer's overhead (the fmpy figures: `python -m gearwearpy.bench_updates`);
//! - `state`: the FMI 3 C API in this process: 100 doSteps of 1 ms, then the serialized FMU state's
//!   size, the time of `fmi3GetFMUState` + `fmi3SerializeFMUState` and of `fmi3DeserializeFMUState`
//!   (validation + table rebuild, rayon), COUNT times each (median).
//!
//! - `fmi`: the FMI 3 C API in this process, as an importer's loop drives it: STEPS doSteps of
//!   1 ms at wear acceleration ACCEL with `wear.sample_interval` M (`wear.update_lag` 1000,
//!   `threads` 0), each followed by a get of every scalar output and one of `surface_updates`:
//!   µs per step (mean). Under callgrind, `--toggle-collect=*fmi_loop*` counts the loop alone.
//! - `forces`: the rig's dynamic mesh force against its static one (min and max of the ratio
//!   over 20,000 internal steps after the start from static equilibrium) at RPM... r/min, and the
//!   load levels its tables hold (`Simulation::drive_partial`).
//!
//! Run: `cargo run --release --example speed_targets -- [table [COUNT]] [steps [STEPS [ACCEL [LAGS...]]]] [state [COUNT]] [fmi [STEPS [ACCEL [M]]]] [forces [RPM...]]`
//! (no arguments: `table 5 steps 2000 1e5 0 16 64 state 5`). One core for the table: `RAYON_NUM_THREADS=1`
//! is not needed (the build runs on the calling thread).
use gearwear::{
    Params, Simulation, excitation::MeshTables, geometry::PairGeometry, surface::Surfaces,
};
use std::time::Instant;

// the FMI 3 instance helpers of the integration tests (yuan2025, a recording logger)
#[path = "../tests/common/mod.rs"]
mod common;

fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(|a, b| a.partial_cmp(b).unwrap());
    s[s.len() / 2]
}

fn table(count: usize) {
    let p = Params::preset("yuan2025").unwrap();
    let geo = PairGeometry::new(&p).unwrap();
    let s = Surfaces::new(&p, &geo).unwrap();
    let mut ms = Vec::new();
    for _ in 0..count {
        let t = Instant::now();
        let tab = MeshTables::build_with(&p, &geo, &s, false).unwrap();
        ms.push(t.elapsed().as_secs_f64() * 1e3);
        std::hint::black_box(tab);
    }
    let min = ms.iter().cloned().fold(f64::INFINITY, f64::min);
    println!(
        "table build {} x {} on one thread: median {:.1} ms, min {:.1} ms ({count} builds)",
        p.mesh_positions,
        p.load_levels,
        median(&ms),
        min
    );
}

fn steps(n: usize, accel: f64, lags: &[f64]) {
    println!(
        "advance(1 ms) x {n}, wear acceleration {accel:e}: lag threads | us/call  median ms  max ms  max update ms  updates"
    );
    for &lag in lags {
        for threads in [0.0, 1.0] {
            let mut p = Params::preset("yuan2025").unwrap();
            p.set("input_speed", 1000.0 * std::f64::consts::PI / 30.0)
                .unwrap();
            p.set("wear.enabled", 1.0).unwrap();
            p.set("wear.acceleration", accel).unwrap();
            p.set("wear.update_lag", lag).unwrap();
            p.set("threads", threads).unwrap();
            let mut sim = Simulation::new(p).unwrap();
            let mut ms = Vec::with_capacity(n);
            let mut upd: f64 = 0.0;
            let t_all = Instant::now();
            for _ in 0..n {
                let before = sim.surface_updates();
                let t = Instant::now();
                sim.advance(1e-3).unwrap();
                let dt = t.elapsed().as_secs_f64() * 1e3;
                ms.push(dt);
                if sim.surface_updates() != before {
                    upd = upd.max(dt);
                }
            }
            let wall = t_all.elapsed().as_secs_f64();
            let max = ms.iter().cloned().fold(0.0, f64::max);
            println!(
                "{lag:>4} {threads:>2} | {:8.1} {:10.3} {:7.2} {:14.2} {:8}",
                wall * 1e6 / n as f64,
                median(&ms),
                max,
                upd,
                sim.surface_updates()
            );
        }
    }
}

fn state(count: usize) {
    use gearwear::fmi::*;
    use std::ptr::null_mut;
    let msgs = common::log::Msgs::default();
    unsafe {
        let inst = common::fmi3::instantiate(&msgs);
        assert!(!inst.is_null());
        assert_eq!(
            fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(inst), OK);
        for k in 0..100 {
            assert_eq!(common::fmi3::do_step(inst, k as f64 * 1e-3, 1e-3), OK);
        }
        let (mut ser, mut de) = (Vec::new(), Vec::new());
        let mut buf = Vec::new();
        for _ in 0..count {
            let t = Instant::now();
            buf = common::fmi3::serialize_state(inst);
            ser.push(t.elapsed().as_secs_f64() * 1e3);
            let t = Instant::now();
            let mut s: fmi3FMUState = null_mut();
            assert_eq!(
                fmi3DeserializeFMUState(inst, buf.as_ptr(), buf.len(), &mut s),
                OK
            );
            de.push(t.elapsed().as_secs_f64() * 1e3);
            assert_eq!(fmi3SetFMUState(inst, s), OK);
            assert_eq!(fmi3FreeFMUState(inst, &mut s), OK);
        }
        fmi3FreeInstance(inst);
        println!(
            "FMU state after 100 steps: {} bytes; get + serialize median {:.1} ms; deserialize median {:.1} ms ({count} each)",
            buf.len(),
            median(&ser),
            median(&de)
        );
    }
}

fn forces(rpms: &[f64]) {
    for &rpm in rpms {
        let mut p = Params::preset("yuan2025").unwrap();
        p.set("input_speed", rpm * std::f64::consts::PI / 30.0)
            .unwrap();
        let mut sim = Simulation::new(p).unwrap();
        let ps = sim.static_force();
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for _ in 0..20000 {
            sim.run_steps(1).unwrap();
            let f = sim.outputs().mesh_force / ps;
            (lo, hi) = (lo.min(f), hi.max(f));
        }
        println!(
            "{rpm} r/min: dynamic / static mesh force {lo:.3} .. {hi:.3}; load levels held {:?}",
            sim.drive_partial().map(|x| x.1)
        );
    }
}

/// The importer's loop of `fmi` (not inlined: callgrind's toggle).
#[inline(never)]
unsafe fn fmi_loop(inst: gearwear::fmi::fmi3Instance, n: usize, outs: &[u32], watched: u32) {
    use gearwear::fmi::*;
    let mut v = vec![0.0; outs.len()];
    let mut u = 0.0;
    for k in 0..n {
        unsafe {
            assert_eq!(common::fmi3::do_step(inst, k as f64 * 1e-3, 1e-3), OK);
            assert_eq!(
                fmi3GetFloat64(inst, outs.as_ptr(), outs.len(), v.as_mut_ptr(), v.len()),
                OK
            );
            assert_eq!(fmi3GetFloat64(inst, &watched, 1, &mut u, 1), OK);
        }
        std::hint::black_box((&v, u));
    }
}

fn fmi(n: usize, accel: f64, sample_interval: f64) {
    use gearwear::fmi::variables::{Causality, Dims, VarTable};
    use gearwear::fmi::*;
    let t = VarTable::new();
    let outs: Vec<u32> = t
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && matches!(v.dims, Dims::Scalar))
        .map(|v| v.vr)
        .collect();
    let msgs = common::log::Msgs::default();
    unsafe {
        let inst = common::fmi3::instantiate(&msgs);
        assert!(!inst.is_null());
        let reals = [
            (t.vr("input_speed"), 1000.0 * std::f64::consts::PI / 30.0),
            (t.vr("wear.acceleration"), accel),
        ];
        for (vr, x) in reals {
            assert_eq!(fmi3SetFloat64(inst, &vr, 1, &x, 1), OK);
        }
        let ints = [
            ("wear.enabled", 1),
            ("wear.update_lag", 1000),
            ("threads", 0),
            ("wear.sample_interval", sample_interval as i32),
        ];
        for (name, x) in ints {
            assert_eq!(fmi3SetInt32(inst, &t.vr(name), 1, &x, 1), OK);
        }
        assert_eq!(
            fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(inst), OK);
        let tm = Instant::now();
        fmi_loop(inst, n, &outs, t.vr("surface_updates"));
        let us = tm.elapsed().as_secs_f64() * 1e6 / n as f64;
        fmi3FreeInstance(inst);
        println!(
            "FMI loop x {n} (1 ms doStep + {} scalar outputs), wear acceleration {accel:e}, wear.sample_interval {sample_interval}: {us:.1} us per step",
            outs.len()
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.is_empty() {
        table(5);
        steps(2000, 1e5, &[0.0, 16.0, 64.0]);
        state(5);
        return;
    }
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "table" => {
                let count = count_after(&args, &mut i);
                table(count);
            }
            "steps" => {
                let nums = numbers_after(&args, &mut i);
                let n = nums.first().map_or(2000, |&x| x as usize);
                let accel = nums.get(1).copied().unwrap_or(1e5);
                let lags = if nums.len() > 2 {
                    nums[2..].to_vec()
                } else {
                    vec![0.0, 16.0, 64.0]
                };
                steps(n, accel, &lags);
            }
            "state" => {
                let count = count_after(&args, &mut i);
                state(count);
            }
            "fmi" => {
                let nums = numbers_after(&args, &mut i);
                fmi(
                    nums.first().map_or(2000, |&x| x as usize),
                    nums.get(1).copied().unwrap_or(1e4),
                    nums.get(2).copied().unwrap_or(1.0),
                );
            }
            "forces" => {
                let rpms = numbers_after(&args, &mut i);
                forces(if rpms.is_empty() {
                    &[500.0, 1000.0, 1837.0, 3000.0, 3674.0, 5000.0]
                } else {
                    &rpms
                });
            }
            a => panic!(
                "unknown argument {a} (table [COUNT] | steps [STEPS [ACCEL [LAGS...]]] | state [COUNT] | fmi [STEPS [ACCEL [M]]] | forces [RPM...])"
            ),
        }
    }
}

/// The numbers after the word at `args[*i]` (up to the next word); advances `i` past them.
fn numbers_after(args: &[String], i: &mut usize) -> Vec<f64> {
    let nums: Vec<f64> = args[*i + 1..]
        .iter()
        .map_while(|a| a.parse::<f64>().ok())
        .collect();
    *i += 1 + nums.len();
    nums
}

/// The optional COUNT after the word at `args[*i]` (default 5); advances `i` past both.
fn count_after(args: &[String], i: &mut usize) -> usize {
    match args.get(*i + 1).and_then(|a| a.parse().ok()) {
        Some(n) => {
            *i += 2;
            n
        }
        None => {
            *i += 1;
            5
        }
    }
}
