//! The rig's drive tables hold only the lowest load levels that cover 1.25 × the forces looked up
//! (`Simulation::drive_partial`, `MeshTables::build_levels`); a force beyond their exact range
//! gets more levels before it is looked up. The claim checked here follows from that definition:
//! a simulation runs bit for bit as one with the full tables, through surface updates (on the
//! step path and lagged), a torque step that needs more levels, and a state restore.
use gearwear::excitation::MeshTables;
use gearwear::fmi::*;
use gearwear::geometry::PairGeometry;
use gearwear::surface::Surfaces;
use gearwear::{Params, Simulation};

mod common;
use common::fingerprint;

fn params(lag: u32) -> Params {
    let mut p = Params::preset("yuan2025").unwrap();
    for (n, v) in common::model::SMALL_GRID.into_iter().chain([
        ("wear.enabled", 1.0),
        ("wear.acceleration", 4e5),
        ("wear.update_lag", lag as f64),
    ]) {
        p.set(n, v).unwrap();
    }
    p
}

/// The same simulation with all the tables' load levels: built from its parts (tables of
/// `MeshTables::build`), which keeps the full tables through its surface updates.
fn with_full_tables(p: &Params) -> Simulation {
    let geo = PairGeometry::new(p).unwrap();
    let s = Surfaces::new(p, &geo).unwrap();
    let t = MeshTables::build(p, &geo, &s).unwrap();
    Simulation::from_parts(p.clone(), geo, s, t).unwrap()
}

#[test]
fn lowest_levels_run_as_the_full_tables() {
    for lag in [0, 2] {
        let p = params(lag);
        let mut part = Simulation::new(p.clone()).unwrap();
        let mut full = with_full_tables(&p);
        let (_, n0) = part
            .drive_partial()
            .expect("the rig holds the lowest levels");
        assert!(n0 < 12, "{n0} of 12 levels");
        assert!(full.drive_partial().is_none());
        let torque = p.input_torque;
        for k in 0..400 {
            if k == 200 {
                // 1.6 × the torque: the static force leaves the tables' exact range
                part.set_input_torque(1.6 * torque).unwrap();
                full.set_input_torque(1.6 * torque).unwrap();
                assert!(part.drive_partial().is_none_or(|(_, n)| n > n0));
            } else if k > 200 && k % 23 == 0 {
                // torque changes during lags too: an update's levels, chosen when its build
                // started, may not cover the force at the step it applies
                let x = [1.0, 1.4, 1.9, 1.2][(k / 23) % 4] * torque;
                part.set_input_torque(x).unwrap();
                full.set_input_torque(x).unwrap();
            }
            part.advance(1e-3).unwrap();
            full.advance(1e-3).unwrap();
            assert!(
                fingerprint(&part) == fingerprint(&full),
                "lag {lag}: step {k} differs"
            );
        }
        assert!(
            part.surface_updates() >= 3,
            "{} updates",
            part.surface_updates()
        );
        assert_eq!(part.surface_updates(), full.surface_updates());
        println!(
            "lag {lag}: {} surface updates, levels {n0} -> {:?} of 12",
            part.surface_updates(),
            part.drive_partial().map(|x| x.1)
        );
    }
}

/// A state saved with partial tables (the default rig FMU's) restores them (the same levels)
/// and continues bit for bit.
#[test]
fn partial_tables_restore_bit_identically() {
    let msgs = common::log::Msgs::default();
    unsafe {
        let inst = common::fmi3::instantiate(&msgs);
        assert_eq!(
            fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(inst), OK);
        let step = |k: usize| common::fmi3::do_step(inst, k as f64 * 1e-3, 1e-3);
        for k in 0..20 {
            assert_eq!(step(k), OK);
        }
        let buf = common::fmi3::serialize_state(inst);
        let read = |inst| {
            let t = gearwear::fmi::variables::VarTable::new();
            ["mesh_force", "transmission_error", "contact_stress_max"]
                .map(|n| {
                    let vr = t.vr(n);
                    let mut v = 0.0;
                    assert_eq!(fmi3GetFloat64(inst, &vr, 1, &mut v, 1), OK);
                    v.to_bits()
                })
                .to_vec()
        };
        common::fmi3::replay_after_restore(inst, &msgs, &buf, 20..60, || read(inst));
        fmi3FreeInstance(inst);
    }
}

/// A torque step during a lag: the update's tables hold the levels chosen when its build
/// started, which do not cover the new static force at the step that applies them; the tables
/// get more levels in that step, before its point loads and mesh damping read them.
#[test]
fn an_update_applied_after_a_torque_step_gets_the_levels_it_needs() {
    let p = params(8);
    let mut part = Simulation::new(p.clone()).unwrap();
    let mut full = with_full_tables(&p);
    let torque = p.input_torque;
    let mut raised = 0;
    let mut x = torque;
    for k in 0..3000 {
        part.run_steps(1).unwrap();
        full.run_steps(1).unwrap();
        if part.surface_update_pending() && x == torque {
            // a build has started: raise the torque while it is in flight
            x = 1.8 * torque;
            raised += 1;
            part.set_input_torque(x).unwrap();
            full.set_input_torque(x).unwrap();
        } else if !part.surface_update_pending() && x != torque {
            x = torque;
            part.set_input_torque(x).unwrap();
            full.set_input_torque(x).unwrap();
        }
        assert!(fingerprint(&part) == fingerprint(&full), "step {k} differs");
    }
    assert!(
        raised >= 2,
        "{raised} updates with a torque step in their lag"
    );
}
