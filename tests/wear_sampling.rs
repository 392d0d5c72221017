//! Wear sampling (`wear.sample_interval` = m): the wear of one mesh cycle in m is booked with
//! weight m, the others are not booked. Checked here:
//! - exactly that, against the same simulation booking every cycle (m = 1): the dynamics do not
//!   depend on the wear until a surface update, so a booked cycle books m times the increments of
//!   the full booking's same cycle (to rounding) and an unbooked one books nothing; one cycle of
//!   each block of m is booked, anywhere in the block;
//! - that sampling converges to the full booking where the paper's method is the reference: the
//!   wear fields after several surface updates, on the rig and on a coupled interface;
//! - that it depends on the cycle count only: a threaded and an unthreaded lagged run are the same
//!   bit for bit, and an FMU state saved mid-cycle restores and continues bit for bit;
//! - the parameter's range check (and that the FMU refuses it after initialization).
use gearwear::drivetrain::Coupling;
use gearwear::surface::Gear;
use gearwear::wear::sampled_cycle;
use gearwear::{Params, Simulation};

mod common;

fn params(sets: &[(&str, f64)]) -> Params {
    let p = Params::preset("yuan2025").unwrap();
    let grid = common::model::SMALL_GRID
        .into_iter()
        .chain([("wear.enabled", 1.0)]);
    common::model::with(common::model::with(p, &grid.collect::<Vec<_>>()), sets)
}

fn wear(sim: &Simulation) -> Vec<f64> {
    let mut w = sim.wear_depth(Gear::Pinion).to_vec();
    w.extend_from_slice(sim.wear_depth(Gear::Wheel));
    w
}

/// One mesh period of the rig (`steps_per_mesh` internal steps).
fn mesh_period(sim: &Simulation, p: &Params) -> f64 {
    sim.internal_step() * p.steps_per_mesh as f64
}

#[test]
fn booked_cycles_carry_m_times_the_wear_and_the_others_none() {
    let m = 2;
    let full_p = params(&[("wear.acceleration", 1.0)]);
    let samp_p = params(&[
        ("wear.acceleration", 1.0),
        ("wear.sample_interval", m as f64),
    ]);
    let mut full = Simulation::new(full_p.clone()).unwrap();
    let mut samp = Simulation::new(samp_p).unwrap();
    let t = mesh_period(&full, &full_p);
    let (mut w_full, mut w_samp) = (vec![wear(&full)], vec![wear(&samp)]);
    let cycles = 6;
    for _ in 0..cycles {
        full.advance(t).unwrap();
        samp.advance(t).unwrap();
        w_full.push(wear(&full));
        w_samp.push(wear(&samp));
    }
    assert_eq!(full.surface_updates(), 0);
    let scale = w_full[cycles].iter().cloned().fold(0.0, f64::max);
    assert!(scale > 0.0);
    let mut booked = 0;
    for c in 1..=cycles {
        let (before, after) = (&w_samp[c - 1], &w_samp[c]);
        if !sampled_cycle(c as i64 - 1, m) {
            assert_eq!(after, before, "cycle {} is not booked", c - 1);
            continue;
        }
        booked += 1;
        // the dynamics do not depend on the wear here: m times the full booking's increments
        let mut worst: f64 = 0.0;
        for k in 0..after.len() {
            let want = before[k] + m as f64 * (w_full[c][k] - w_full[c - 1][k]);
            worst = worst.max((after[k] - want).abs());
        }
        assert!(
            worst <= 1e-12 * scale,
            "cycle {}: {worst:e} of {scale:e}",
            c - 1
        );
        assert!(after != before, "cycle {} books wear", c - 1);
    }
    assert_eq!(booked, cycles / m as usize, "one cycle in m");
}

/// One cycle of every block of m is booked, at a place that varies from block to block and is
/// spread evenly over the block (stratified sampling), also for negative cycle counts.
#[test]
fn one_cycle_in_each_block_of_m_is_booked_anywhere_in_the_block() {
    assert!((-50..50).all(|c| sampled_cycle(c, 1)));
    for m in [2u32, 3, 8, 16] {
        let blocks = 4000i64;
        let mut at = vec![0usize; m as usize];
        for b in -blocks / 2..blocks / 2 {
            let hits: Vec<i64> = (0..m as i64)
                .filter(|&r| sampled_cycle(b * m as i64 + r, m))
                .collect();
            assert_eq!(hits.len(), 1, "m {m} block {b}: {hits:?}");
            at[hits[0] as usize] += 1;
        }
        let mean = blocks as f64 / m as f64;
        for (r, &n) in at.iter().enumerate() {
            // binomial spread: 5 standard deviations
            let sd = (blocks as f64 * (1.0 / m as f64) * (1.0 - 1.0 / m as f64)).sqrt();
            assert!(
                (n as f64 - mean).abs() < 5.0 * sd,
                "m {m}: place {r} drawn {n} times of {blocks}"
            );
        }
    }
}

/// Largest |a − b| over the fields, relative to the largest |a|.
fn field_error(a: &[f64], b: &[f64]) -> f64 {
    let scale = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let d = a
        .iter()
        .zip(b)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
    d / scale
}

/// The sampled run (wear fields `b`, `nb` surface updates) follows the full booking's (`a`, `na`,
/// at least `min_updates`): about the same updates, fields within `tol` of the largest depth, and
/// not the same fields (the sampling is on).
fn assert_follows(full: (Vec<f64>, u64), sampled: (Vec<f64>, u64), min_updates: u64, tol: f64) {
    let ((a, na), (b, nb)) = (full, sampled);
    assert!(na >= min_updates, "{na} surface updates");
    assert!(nb.abs_diff(na) <= 1, "{nb} against {na} surface updates");
    let e = field_error(&a, &b);
    assert!(
        e < tol,
        "wear fields differ by {:.2} % of the largest",
        100.0 * e
    );
    assert!(a != b, "m > 1 books otherwise than m = 1");
}

#[test]
fn sampled_wear_follows_the_full_booking_through_surface_updates() {
    let run = |m: f64| {
        let mut sim = Simulation::new(params(&[
            ("wear.acceleration", 2e5),
            ("wear.sample_interval", m),
        ]))
        .unwrap();
        for _ in 0..300 {
            sim.advance(1e-3).unwrap();
        }
        (wear(&sim), sim.surface_updates())
    };
    // docs/surface_updates.md, "Wear sampling": 0.3 % at m = 4 on the full grid
    assert_follows(run(1.0), run(4.0), 3, 0.02);
}

#[test]
fn coupled_interfaces_sample_the_mesh_cycles_too() {
    // compliant interface driven at constant speed with the input flange leading by the windup
    // that transmits about the preset torque (as tests/drivetrain_coupling.rs)
    let run = |m: f64| {
        let mut p = params(&[("wear.acceleration", 2e5), ("wear.sample_interval", m)]);
        let probe = Simulation::new(p.clone()).unwrap();
        let g = probe.geometry();
        let (i, torque) = (g.ratio(), p.input_torque);
        let sh = *probe.shafts();
        let xi = probe.tables().static_te(0.3, probe.static_force());
        let rb = g.pinion.base_radius * g.base_helix_angle.cos();
        let w = p.input_speed;
        p.drive.flange_a_phi = torque / sh.k_in + i * i * torque / sh.k_out + xi / rb;
        p.drive.flange_a_w = w;
        p.drive.flange_b_w = w / i;
        let mut sim = Simulation::with_coupling(p, Coupling::Compliant).unwrap();
        for _ in 0..200 {
            sim.advance(1e-3).unwrap();
        }
        (wear(&sim), sim.surface_updates())
    };
    assert_follows(run(1.0), run(4.0), 2, 0.03);
}

#[test]
fn the_sample_interval_is_range_checked() {
    let mut p = Params::preset("yuan2025").unwrap();
    for bad in [0.0, 1.5, 1001.0, f64::NAN] {
        let e = p.set("wear.sample_interval", bad).unwrap_err().to_string();
        assert!(e.contains("wear.sample_interval"), "{e}");
    }
    p.set("wear.sample_interval", 1000.0).unwrap();
    assert_eq!(p.wear.sample_interval, 1000);
}

/// Sampling depends on the cycle count only: with a lagged update, a run with the worker thread
/// and one without give the same results bit for bit.
#[test]
fn sampled_runs_do_not_depend_on_the_thread() {
    let run = |threads: f64| {
        let mut sim = Simulation::new(params(&[
            ("wear.acceleration", 2e5),
            ("wear.sample_interval", 4.0),
            ("wear.update_lag", 2.0),
            ("threads", threads),
        ]))
        .unwrap();
        let mut prints = Vec::new();
        for _ in 0..120 {
            sim.advance(1e-3).unwrap();
            prints.push(common::fingerprint(&sim));
        }
        assert!(sim.surface_updates() >= 1, "no update in the run");
        prints
    };
    assert!(run(0.0) == run(1.0));
}

/// An FMU state saved in a sampled run restores and continues bit for bit (the sampling is a
/// function of the saved step count).
#[test]
fn a_sampled_run_restores_bit_for_bit() {
    use gearwear::fmi::variables::VarTable;
    use gearwear::fmi::*;
    let msgs = common::log::Msgs::default();
    let t = VarTable::new();
    unsafe {
        let inst = common::fmi3::instantiate(&msgs);
        let set_i = |name: &str, x: i32| fmi3SetInt32(inst, &t.vr(name), 1, &x, 1);
        assert_eq!(set_i("wear.enabled", 1), OK);
        assert_eq!(set_i("wear.sample_interval", 4), OK);
        let acc = 1e5;
        assert_eq!(
            fmi3SetFloat64(inst, &t.vr("wear.acceleration"), 1, &acc, 1),
            OK
        );
        assert_eq!(
            fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(inst), OK);
        // a fixed parameter: refused after initialization, naming it
        assert_eq!(set_i("wear.sample_interval", 2), ERROR);
        assert!(common::fmi3::last_error(&msgs).contains("wear.sample_interval"));
        let step = |k: usize| common::fmi3::do_step(inst, k as f64 * 1e-3, 1e-3);
        // mid-cycle: 1 ms is about 20 of the 32 steps of a mesh period
        for k in 0..7 {
            assert_eq!(step(k), OK);
        }
        let buf = common::fmi3::serialize_state(inst);
        let read = || {
            [
                "pinion.wear_depth_max",
                "wheel.wear_depth_max",
                "contact_stress_max",
                "mesh_force",
            ]
            .map(|n| {
                let mut v = 0.0;
                assert_eq!(fmi3GetFloat64(inst, &t.vr(n), 1, &mut v, 1), OK);
                v.to_bits()
            })
        };
        let after = common::fmi3::replay_after_restore(inst, &msgs, &buf, 7..40, read);
        assert!(
            after.last().unwrap()[0] != after[0][0],
            "the run books wear"
        );
        fmi3FreeInstance(inst);
    }
}
