//! The table build's decomposition into independent positions, which the lagged surface updates
//! rely on (positions solved in any order, by any thread, give the same tables bit for bit), the
//! step quota of a lagged build, and the serialized layout of the tables.
mod common;
use common::model::{Model, preset, with};
use gearwear::excitation::{MeshTables, TablePlan};
use gearwear::ltca::{Ltca, LtcaModel};
use gearwear::surface_update::{quota, unit_costs};
use std::sync::Arc;

fn small() -> Model {
    Model::new(with(
        preset("yuan2025"),
        &[
            ("n_profile", 8.0),
            ("n_face", 6.0),
            ("mesh_positions", 12.0),
            ("load_levels", 4.0),
        ],
    ))
}

fn bits(t: &MeshTables) -> Vec<u64> {
    [
        &t.te,
        &t.stiffness,
        &t.mesh_error,
        &t.stress_max,
        &t.loads,
        &t.lengths,
    ]
    .iter()
    .flat_map(|v| v.iter().map(|x| x.to_bits()))
    .collect()
}

/// Positions solved in reverse order and assembled, the sequential build, the rayon build and a
/// build with a shared surface-independent model give the same tables bit for bit; so do the
/// later builds with that model, which take the positions' flexibility blocks from its cache
/// (filled by the first).
#[test]
fn positions_solved_in_any_order_give_the_same_tables() {
    let m = small();
    let seq = MeshTables::build_with(&m.p, &m.geo, &m.surf, false).unwrap();
    let par = MeshTables::build_with(&m.p, &m.geo, &m.surf, true).unwrap();
    let model = Arc::new(LtcaModel::new(&m.p, &m.geo));
    let shared = MeshTables::build_with_model(&m.p, &m.geo, &m.surf, model.clone(), false).unwrap();
    let cached = MeshTables::build_with_model(&m.p, &m.geo, &m.surf, model.clone(), true).unwrap();
    let plan = TablePlan::new(&m.p, &m.geo);
    let ltca = Ltca::with_model(&m.p, &m.geo, &m.surf, model).unwrap();
    let mut parts: Vec<_> = (0..plan.positions)
        .rev()
        .map(|i| (i, plan.solve_position(&ltca, i).unwrap()))
        .collect();
    parts.sort_by_key(|p| p.0);
    let assembled = plan.assemble(&m.geo, parts.into_iter().map(|p| p.1).collect());
    for (name, t) in [
        ("rayon", &par),
        ("shared model", &shared),
        ("shared model, filled cache", &cached),
        ("reversed", &assembled),
    ] {
        assert!(
            bits(t) == bits(&seq),
            "{name} differs from the sequential build"
        );
        assert_eq!(t, &seq, "{name}");
    }
    // a cold LTCA solve at a table position gives the table's value (the table warm-starts each
    // level from the previous one: the same solution to the Newton tolerance, not bit for bit)
    let direct = ltca.solve(0.0, seq.load_levels[1]).unwrap();
    assert!((direct.te - seq.te[1]).abs() <= 1e-12 * seq.te[1].abs());
}

/// Serialized tables keep the layout of earlier versions (`lengths` indexed like `loads`, one
/// copy per load level) and deserialize to the same tables bit for bit; the lengths are the
/// same at every load level.
#[test]
fn tables_serialize_in_the_per_level_layout_and_round_trip() {
    let m = small();
    let t = m.tables();
    let v = serde_json::to_value(&t).unwrap();
    let (nl, pm) = (t.load_levels.len(), t.pairs * t.slices);
    let lengths = v["lengths"].as_array().unwrap();
    assert_eq!(lengths.len(), t.loads.len());
    assert_eq!(t.lengths.len(), t.positions * pm);
    for i in 0..t.positions {
        for j in 0..nl {
            for k in 0..pm {
                assert_eq!(
                    lengths[(i * nl + j) * pm + k].as_f64().unwrap().to_bits(),
                    t.lengths[i * pm + k].to_bits()
                );
            }
        }
    }
    assert!(t.lengths.iter().any(|&x| x > 0.0));
    let back: MeshTables = serde_json::from_value(v).unwrap();
    assert!(bits(&back) == bits(&t));
    assert_eq!(back, t);
}

/// The quota of a lagged build: non-decreasing, none at the start and all units at the last step
/// of the lag; after every step the units claimed cover that step's share of the estimated cost,
/// and the last of them was needed for it (no unit claimed ahead of its cost).
#[test]
fn lagged_build_quota_follows_the_units_cost_over_the_lag() {
    for (n, lag) in [
        (96usize, 2048u64),
        (96, 512),
        (96, 64),
        (96, 7),
        (5, 1),
        (1, 100),
    ] {
        let costs = unit_costs(n);
        assert_eq!(
            costs.len(),
            n + 7,
            "wear constants, wear plans, positions, assembly, 4 friction chunks"
        );
        let total: f64 = costs.iter().sum();
        let mut last = 0;
        for k in 1..=lag {
            let q = quota(&costs, k, lag);
            let share = total * k as f64 / lag as f64;
            let claimed: f64 = costs[..q].iter().sum();
            assert!(q >= last, "n {n} lag {lag} step {k}: {last} -> {q}");
            assert!(claimed >= share * (1.0 - 1e-12), "n {n} lag {lag} step {k}");
            assert!(
                q == 0 || claimed - costs[q - 1] < share,
                "n {n} lag {lag} step {k}"
            );
            last = q;
        }
        assert_eq!(last, costs.len());
        assert_eq!(quota(&costs, 0, lag), 0);
    }
    // the costly wear constants (unit 0) take a step of their own at yuan2025's L = 16, S = 32
    let costs = unit_costs(96);
    assert_eq!(quota(&costs, 1, 512), 1);
    assert_eq!(quota(&costs, 2, 512), 1);
}

/// Every table entry of the yuan2025 preset (96 × 16), whose load levels after the first two are
/// started from the linear extrapolation of the two previous levels and whose Newton loop stops on
/// its quadratic-convergence error estimate, is the cold-started LTCA solution (the unique
/// solution of the complementarity problem, Eqs. (1)–(3)) to the solver tolerance, which the cold
/// solve meets only to the same tolerance (measured: te 1.3e-9 relative, loads 1.1e-7 of the mean
/// load): te within 1e-8 relative, every point load within 1e-6 of the mean loaded point load,
/// four orders below the 1 % interpolation bound of tests/excitation_interpolation.rs. Every 7th
/// position.
#[test]
fn extrapolated_level_starts_give_the_cold_solution() {
    let m = Model::new(preset("yuan2025"));
    let tables = m.tables();
    let ltca = m.ltca();
    let (nl, pm) = (tables.load_levels.len(), tables.pairs * tables.slices);
    let (mut worst_te, mut worst_load): (f64, f64) = (0.0, 0.0);
    for i in (0..tables.positions).step_by(7) {
        let pos = ltca.position(i as f64 / tables.positions as f64);
        for (j, &force) in tables.load_levels.iter().enumerate() {
            let cold = ltca.solve_at(&pos, force).unwrap();
            let te = tables.te[i * nl + j];
            worst_te = worst_te.max((te - cold.te).abs() / cold.te.abs());
            let loaded: Vec<f64> = cold
                .points
                .iter()
                .map(|c| c.load)
                .filter(|f| *f > 0.0)
                .collect();
            let mean = loaded.iter().sum::<f64>() / loaded.len() as f64;
            let mut table = vec![0.0; pm];
            table.copy_from_slice(&tables.loads[(i * nl + j) * pm..(i * nl + j + 1) * pm]);
            for c in &cold.points {
                let d = (table[c.pair * tables.slices + c.slice] - c.load).abs() / mean;
                worst_load = worst_load.max(d);
            }
        }
    }
    println!(
        "table against cold LTCA: te {worst_te:.2e} relative, loads {worst_load:.2e} of the mean load"
    );
    assert!(
        worst_te <= 1e-8,
        "te differs from the cold solve by {worst_te:e}"
    );
    assert!(
        worst_load <= 1e-6,
        "a load differs from the cold solve by {worst_load:e} of the mean"
    );
}

/// Tables of the lowest n of the L load levels read what the full tables read at every force up
/// to their exact limit P_(n−2): the same levels, te, loads, lengths, levers, wheel levers and
/// stresses, the same stiffness and mesh error below the top level, and the same excitation,
/// point loads and lengths, static te, wheel lever and friction at any phase and force up to
/// the limit (the lookups a simulation makes); a force above it is covered by more levels.
#[test]
fn lowest_levels_read_what_the_full_tables_read() {
    use gearwear::excitation::levels_covering;
    use gearwear::friction::FrictionTable;
    let m = Model::new(with(
        preset("yuan2025"),
        &[
            ("n_profile", 8.0),
            ("n_face", 6.0),
            ("mesh_positions", 12.0),
            ("load_levels", 10.0),
        ],
    ));
    let model = Arc::new(LtcaModel::new(&m.p, &m.geo));
    let full = MeshTables::build_with_model(&m.p, &m.geo, &m.surf, model.clone(), true).unwrap();
    let nl = full.load_levels.len();
    let p_nom = m.nominal_force();
    assert_eq!(nl, 10);
    // P_j = (j + 1)·0.3·P_nom: 1.2 P_nom is level 3, so 5 levels cover it
    assert_eq!(levels_covering(&m.p, &m.geo, 1.2 * p_nom), 5);
    assert_eq!(levels_covering(&m.p, &m.geo, 0.1 * p_nom), 3);
    assert_eq!(levels_covering(&m.p, &m.geo, 10.0 * p_nom), nl);
    let ff = FrictionTable::build(&m.p, &m.geo, &full);
    let pm = full.pairs * full.slices;
    for n in [3, 5, nl] {
        let t = MeshTables::build_levels(&m.p, &m.geo, &m.surf, model.clone(), false, n).unwrap();
        assert_eq!(t.load_levels[..], full.load_levels[..n]);
        let limit = t.exact_force_limit(nl);
        if n == nl {
            assert!(limit.is_infinite() && t == full);
            continue;
        }
        assert_eq!(limit, full.load_levels[n - 2]);
        assert!(levels_covering(&m.p, &m.geo, limit) <= n);
        for i in 0..t.positions {
            let (a, b) = (i * n, i * nl);
            assert_eq!(t.te[a..a + n], full.te[b..b + n]);
            assert_eq!(t.stress_max[a..a + n], full.stress_max[b..b + n]);
            assert_eq!(t.wheel_lever[a..a + n], full.wheel_lever[b..b + n]);
            assert_eq!(t.stiffness[a..a + n - 1], full.stiffness[b..b + n - 1]);
            assert_eq!(t.mesh_error[a..a + n - 1], full.mesh_error[b..b + n - 1]);
            assert_eq!(
                t.loads[a * pm..(a + n) * pm],
                full.loads[b * pm..(b + n) * pm]
            );
        }
        assert_eq!(t.lengths, full.lengths);
        assert_eq!(t.levers, full.levers);
        let ft = FrictionTable::build(&m.p, &m.geo, &t);
        let (mut l1, mut b1) = (vec![0.0; pm + 1], vec![0.0; pm + 1]);
        let (mut l2, mut b2) = (vec![0.0; pm + 1], vec![0.0; pm + 1]);
        let mut compared = 0;
        for k in 0..97 {
            let phase = k as f64 / 97.0 + if k % 4 == 0 { 0.0 } else { 0.003 };
            for force in [0.05, 0.4, 0.77, 1.0].map(|x| x * limit) {
                let same = |x: f64, y: f64| x.to_bits() == y.to_bits();
                assert!(same(
                    t.excitation(phase, force).0,
                    full.excitation(phase, force).0
                ));
                assert!(same(
                    t.excitation(phase, force).1,
                    full.excitation(phase, force).1
                ));
                assert!(same(
                    t.static_te(phase, force),
                    full.static_te(phase, force)
                ));
                assert!(same(
                    t.wheel_lever_at(phase, force),
                    full.wheel_lever_at(phase, force)
                ));
                assert!(same(
                    t.stress_max_at(phase, force),
                    full.stress_max_at(phase, force)
                ));
                assert!(same(
                    ft.wheel_torque(phase, force, 100.0),
                    ff.wheel_torque(phase, force, 100.0)
                ));
                t.point_loads_lengths(phase, force, &mut l1, &mut b1);
                full.point_loads_lengths(phase, force, &mut l2, &mut b2);
                assert_eq!((&l1, &b1), (&l2, &b2), "phase {phase}, force {force}");
                compared += 1;
            }
        }
        assert_eq!(compared, 4 * 97);
        // beyond the limit the top level's one-sided stiffness is read: not the full table's
        let above = 0.5 * (limit + t.load_levels[n - 1]);
        assert!((0..t.positions).any(|i| {
            let ph = i as f64 / t.positions as f64;
            t.excitation(ph, above) != full.excitation(ph, above)
        }));
    }
}
