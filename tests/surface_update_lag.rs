//! Lagged surface updates (`wear.update_lag`, `threads`; src/surface_update.rs): the tables of an
//! update are built off the step path and apply at a step fixed when the threshold is reached.
//! The claims checked here follow from that definition, not from pinned output:
//! - the results never depend on thread timing: two threaded runs and a run without threads are
//!   bit for bit the same;
//! - until the first threshold crossing a lagged run is the update-on-the-step-path run
//!   (`update_lag` = 0, today's behaviour, pinned by tests/rig_regression.rs); its first update
//!   applies exactly `update_lag`·steps_per_mesh steps after that crossing, with the tables the
//!   lag-0 run built at the crossing (same applied wear);
//! - a state serialized while an update is in flight and restored continues bit for bit;
//! - the wear model and friction table the applying step swaps in (built off the step path) are
//!   `WearModel::rebuild` and `FrictionTable::build` of the state at that step, bit for bit, also
//!   when a tunable parameter changed during the lag (then they are rebuilt in that step).
use gearwear::friction::FrictionTable;
use gearwear::surface::Gear;
use gearwear::{Params, Simulation};
mod common;
use common::fingerprint;

/// A small, fast configuration with frequent surface updates (the rig pin's discretisation).
fn params(lag: u32, threads: u32) -> Params {
    let mut p = Params::preset("yuan2025").unwrap();
    for (n, v) in [
        ("mesh_positions", 48.0),
        ("load_levels", 8.0),
        ("n_profile", 20.0),
        ("n_face", 12.0),
        ("wear.acceleration", 4e5),
        ("wear.update_lag", lag as f64),
        ("threads", threads as f64),
    ] {
        p.set(n, v).unwrap();
    }
    p
}

/// 1 ms communication steps; the fingerprint after each.
fn run(p: Params, steps: usize) -> (Vec<Vec<u64>>, u64) {
    let mut sim = Simulation::new(p).unwrap();
    let mut out = Vec::new();
    for _ in 0..steps {
        sim.advance(1e-3).unwrap();
        out.push(fingerprint(&sim));
    }
    (out, sim.surface_updates())
}

#[test]
fn thread_timing_does_not_change_results() {
    let (a, ua) = run(params(2, 1), 300);
    let (b, _) = run(params(2, 1), 300);
    let (c, uc) = run(params(2, 0), 300);
    assert!(ua >= 2, "the run must contain lagged updates ({ua})");
    assert_eq!(ua, uc);
    for (k, ((x, y), z)) in a.iter().zip(&b).zip(&c).enumerate() {
        assert!(x == y, "two threaded runs differ after step {k}");
        assert!(x == z, "threaded and unthreaded runs differ after step {k}");
    }
}

#[test]
fn lagged_update_applies_at_the_fixed_step_with_the_crossing_step_tables() {
    let lag = 3u32;
    let mut s0 = Simulation::new(params(0, 1)).unwrap();
    let mut sl = Simulation::new(params(lag, 1)).unwrap();
    // step by step up to the first update of the lag-0 run: both runs are the same until then
    while s0.surface_updates() == 0 {
        s0.run_steps(1).unwrap();
        sl.run_steps(1).unwrap();
        assert!(s0.steps() < 2_000_000, "no surface update");
        if s0.surface_updates() == 0 {
            assert_eq!(fingerprint(&s0), fingerprint(&sl), "step {}", s0.steps());
        }
    }
    let n0 = sl.steps();
    assert!(sl.surface_update_pending() && sl.surface_updates() == 0);
    let spm = sl.params().steps_per_mesh as u64;
    while sl.surface_updates() == 0 {
        sl.run_steps(1).unwrap();
        assert!(sl.steps() <= n0 + lag as u64 * spm, "update late");
    }
    assert_eq!(sl.steps(), n0 + lag as u64 * spm);
    assert!(!sl.surface_update_pending());
    // same applied wear as the lag-0 run's update, hence the same tables
    assert!(
        sl.tables() == s0.tables(),
        "tables differ from the crossing step's"
    );
    for g in [Gear::Pinion, Gear::Wheel] {
        assert_eq!(
            sl.surfaces().gear(g).wear_applied,
            s0.surfaces().gear(g).wear_applied
        );
    }
}

#[test]
fn state_restored_during_a_pending_update_continues_bit_for_bit() {
    let mut a = Simulation::new(params(4, 1)).unwrap();
    while !a.surface_update_pending() {
        a.run_steps(1).unwrap();
    }
    a.run_steps(10).unwrap();
    let json = serde_json::to_string(&a).unwrap();
    // the restored state has no worker: it starts one again from the serialized snapshot
    let mut b: Simulation = serde_json::from_str(&json).unwrap();
    assert!(b.surface_update_pending());
    for _ in 0..40 {
        b.advance(1e-3).unwrap();
        a.advance(1e-3).unwrap();
        assert_eq!(fingerprint(&b), fingerprint(&a));
    }
    assert!(b.surface_updates() >= 1);
}

/// The state's wear model and friction table equal their rebuild from its parameters, geometry,
/// surfaces and tables.
fn assert_derived_parts_are_the_rebuild(s: &Simulation, what: &str) {
    let mut w = s.wear_model().clone();
    w.rebuild(s.params(), s.geometry(), s.surfaces());
    assert!(
        w == *s.wear_model(),
        "{what}: wear model differs from its rebuild"
    );
    let f = FrictionTable::build(s.params(), s.geometry(), s.tables());
    assert!(
        f == *s.friction_table(),
        "{what}: friction table differs from its rebuild"
    );
}

#[test]
fn prepared_wear_model_and_friction_table_are_the_rebuild_at_the_apply_step() {
    for threads in [0, 1] {
        let mut s = Simulation::new(params(2, threads)).unwrap();
        while s.surface_updates() < 2 {
            s.run_steps(1).unwrap();
            assert!(s.steps() < 2_000_000, "no surface update");
        }
        assert!(s.last_update_prepared(), "threads {threads}: not prepared");
        assert_derived_parts_are_the_rebuild(&s, &format!("threads {threads}"));
    }
    // the input speed changed during the lag (neither the wear model nor the friction table
    // reads it): still prepared, and still the rebuild
    let mut s = Simulation::new(params(2, 0)).unwrap();
    while !s.surface_update_pending() {
        s.run_steps(1).unwrap();
    }
    let w = s.params().input_speed;
    s.set_input_speed(0.9 * w).unwrap();
    while s.surface_update_pending() {
        s.run_steps(1).unwrap();
    }
    assert!(
        s.last_update_prepared(),
        "input speed changed: not prepared"
    );
    assert_derived_parts_are_the_rebuild(&s, "input speed changed");
    // a tunable parameter changed during the lag: rebuilt in the applying step
    let mut s = Simulation::new(params(2, 0)).unwrap();
    while !s.surface_update_pending() {
        s.run_steps(1).unwrap();
    }
    let t = s.params().oil_temperature;
    s.set_tunable("oil_temperature", t + 5.0).unwrap();
    while s.surface_update_pending() {
        s.run_steps(1).unwrap();
    }
    assert!(!s.last_update_prepared());
    assert_derived_parts_are_the_rebuild(&s, "oil temperature changed");
}
