//! Oil temperature: viscosity by ASTM D341 (Walther), pressure–viscosity coefficient after Gold
//! et al. (2001), and the film and wear coefficient (Eqs. 13–15) that follow them.
//!
//! References:
//! - ISO 3448: an ISO VG grade has ν(40 °C) = grade mm²/s within ±10 %.
//! - VG 220 mineral gear oil data sheets: ν(100 °C) = 19.0 mm²/s (Mobilgear 600 XP 220), 19.4
//!   mm²/s (Shell Omala S2 G 220); band 18–20.5 mm²/s.
//! - Stachowiak & Batchelor, Engineering Tribology (Table 2.3, "dynamic viscosity and
//!   pressure-viscosity coefficients of some commonly used lubricants"): two heavy machine oils
//!   with η and α measured at 30, 60 and 100 °C: η = 153 / 34 / 9.1 mPa s, α = 23.7 / 20.5 / 15.8
//!   GPa⁻¹ and η = 250 / 50.5 / 12.6 mPa s, α = 25.0 / 21.3 / 17.6 GPa⁻¹.
use gearwear::params::LubricantParams;
use gearwear::tribology::{Lubricant, film_lubricant_factor, oil_density};
use gearwear::{Params, Simulation};

const C0: f64 = 273.15;

fn lub(f: impl FnOnce(&mut LubricantParams)) -> LubricantParams {
    let mut l = Params::default().lubricant;
    f(&mut l);
    l
}

#[test]
fn iso_vg_220_at_40_and_100_degc() {
    let l = Lubricant::new(&lub(|l| {
        l.viscosity_grade = 220.0;
        l.dynamic_viscosity = 0.0;
    }));
    let (n40, n100) = (
        l.kinematic_line(C0 + 40.0) * 1e6,
        l.kinematic_line(C0 + 100.0) * 1e6,
    );
    println!("ISO VG 220: nu(40 degC) = {n40:.2} mm2/s, nu(100 degC) = {n100:.2} mm2/s");
    for c in [20.0, 40.0, 60.0, 80.0, 94.0, 100.0, 120.0] {
        println!(
            "  {c:5.1} degC: nu {:8.2} mm2/s, eta {:8.2} mPa s, alpha {:.3e} 1/Pa",
            l.kinematic_line(C0 + c) * 1e6,
            l.dynamic(C0 + c) * 1e3,
            l.pressure_viscosity(C0 + c)
        );
    }
    assert!((n40 / 220.0 - 1.0).abs() <= 0.10, "ISO 3448 band: {n40}");
    assert!((18.0..=20.5).contains(&n100), "VG 220 data sheets: {n100}");
    // monotonic and positive over the input range
    let mut prev = f64::INFINITY;
    for k in 0..=34 {
        let t = 253.15 + 5.0 * k as f64;
        let v = l.kinematic_line(t);
        assert!(v > 0.0 && v < prev, "{t} K: {v}");
        prev = v;
    }
}

/// The Walther line through the 30 and 100 °C values predicts the 60 °C value of the measured
/// oils within 10 %, and α ∝ η^0.1348 (Gold et al.) the measured α at 60 and 100 °C from the 30 °C
/// one within 10 %.
#[test]
fn walther_and_gold_against_measured_oils() {
    let rho15 = 880.0;
    for (eta, alpha) in [
        ([153.0, 34.0, 9.1], [23.7, 20.5, 15.8]),
        ([250.0, 50.5, 12.6], [25.0, 21.3, 17.6]),
    ] {
        let nu = |i: usize, c: f64| eta[i] * 1e-3 / oil_density(rho15, C0 + c);
        let l = Lubricant::new(&lub(|l| {
            l.viscosity_grade = 0.0;
            l.dynamic_viscosity = 0.0;
            l.density = rho15;
            // the line through 30 and 100 degC, given as its 40 and 100 degC points
            let (a, b) = gearwear::tribology::walther_line(
                C0 + 30.0,
                nu(0, 30.0) * 1e6,
                C0 + 100.0,
                nu(2, 100.0) * 1e6,
            );
            l.viscosity_40 = gearwear::tribology::walther_viscosity(a, b, C0 + 40.0) * 1e-6;
            l.viscosity_100 = nu(2, 100.0);
            l.reference_temperature = C0 + 30.0;
            l.pressure_viscosity = alpha[0] * 1e-9;
        }));
        let eta60 = l.dynamic(C0 + 60.0) * 1e3;
        let a60 = l.pressure_viscosity(C0 + 60.0) * 1e9;
        let a100 = l.pressure_viscosity(C0 + 100.0) * 1e9;
        println!(
            "eta 60 degC: {eta60:.2} mPa s (measured {}); alpha 60 degC {a60:.2} (measured {}), 100 degC {a100:.2} (measured {}) 1/GPa",
            eta[1], alpha[1], alpha[2]
        );
        assert!((eta60 / eta[1] - 1.0).abs() < 0.10);
        assert!((a60 / alpha[1] - 1.0).abs() < 0.10);
        assert!((a100 / alpha[2] - 1.0).abs() < 0.10);
    }
}

/// The default reproduces the paper's values exactly at its reference temperature, and the
/// default oil line (ISO VG 46) has the paper's η₀ = 6.5 mPa s at that temperature within 3 %.
#[test]
fn default_is_the_papers_viscosity_at_the_reference_temperature() {
    let p = Params::default();
    let l = Lubricant::new(&p.lubricant);
    assert_eq!(p.oil_temperature, p.lubricant.reference_temperature);
    assert_eq!(l.dynamic(p.oil_temperature), 6.5e-3);
    assert_eq!(l.pressure_viscosity(p.oil_temperature), 1.2e-8);
    let line = Lubricant::new(&lub(|l| l.dynamic_viscosity = 0.0));
    let eta = line.dynamic(p.lubricant.reference_temperature);
    println!(
        "ISO VG 46 line at {:.2} degC: eta {:.3} mPa s",
        p.lubricant.reference_temperature - C0,
        eta * 1e3
    );
    assert!((eta / 6.5e-3 - 1.0).abs() < 0.03, "{eta}");
}

fn small(sets: &[(&str, f64)]) -> Params {
    let mut p = Params::preset("yuan2025").unwrap();
    for (n, v) in [
        ("mesh_positions", 24.0),
        ("load_levels", 4.0),
        ("n_face", 8.0),
        ("n_profile", 12.0),
    ] {
        p.set(n, v).unwrap();
    }
    for &(n, v) in sets {
        p.set(n, v).unwrap();
    }
    p
}

/// A run-time change of oil_temperature rescales the cached film factors to what a simulation
/// built at that temperature has; the factor follows α^0.54·η^0.7 (Eq. 15), so the film ratio λ
/// and with it the wear coefficient k(λ) (Eqs. 13–14) follow the viscosity.
#[test]
fn film_factors_follow_the_oil_temperature() {
    let t1 = C0 + 60.0;
    let mut run = Simulation::new(small(&[])).unwrap();
    let c0 = run.wear_model().pinion.c_f.clone();
    run.set_tunable("oil_temperature", t1).unwrap();
    let built = Simulation::new(small(&[("oil_temperature", t1)])).unwrap();
    let l = Lubricant::new(&run.params().lubricant);
    let t0 = run.params().lubricant.reference_temperature;
    let r = film_lubricant_factor(l.pressure_viscosity(t1), l.dynamic(t1))
        / film_lubricant_factor(l.pressure_viscosity(t0), l.dynamic(t0));
    println!(
        "60 degC: eta {:.2} mPa s, alpha {:.3e}: film factor x{r:.4} (lambda grows by it)",
        l.dynamic(t1) * 1e3,
        l.pressure_viscosity(t1)
    );
    assert!(r > 2.0, "a colder oil has a thicker film: {r}");
    for (gr, gb) in [
        (&run.wear_model().pinion, &built.wear_model().pinion),
        (&run.wear_model().wheel, &built.wear_model().wheel),
    ] {
        for k in 0..gr.c_f.len() {
            assert!((gr.c_f[k] / gb.c_f[k] - 1.0).abs() < 1e-12);
            assert!((gr.c_w[k] / gb.c_w[k] - 1.0).abs() < 1e-10);
        }
    }
    for k in 0..c0.len() {
        assert!((run.wear_model().pinion.c_f[k] / c0[k] / r - 1.0).abs() < 1e-12);
    }
    // the tip edge contacts' film factors too (built at the oil temperature, rescaled with it)
    let (er, eb) = (&run.wear_model().edges, &built.wear_model().edges);
    assert!(!er.is_empty() && er.len() == eb.len(), "rounded tip edges");
    for (zr, zb) in er.iter().zip(eb) {
        for k in 0..zr.c_f.len() {
            assert!(
                (zr.c_f[k] / zb.c_f[k] - 1.0).abs() < 1e-12,
                "edge film factor {} against {} built at 60 degC",
                zr.c_f[k],
                zb.c_f[k]
            );
        }
    }
    // the friction's viscosity term follows too
    assert_eq!(
        run.friction_table().eta_term,
        built.friction_table().eta_term
    );
}

/// The tip edge wear of a run whose oil temperature changed is that of a run built at the new
/// temperature (the edge bookings' cached film factors follow the change).
#[test]
fn edge_wear_follows_the_oil_temperature() {
    // 20 °C at 3000 r/min: thick films, the edge contacts in the mixed regime
    let t1 = C0 + 20.0;
    let wear = [
        ("wear.enabled", 1.0),
        ("wear.acceleration", 1e3),
        ("input_speed", 3000.0 * std::f64::consts::PI / 30.0),
    ];
    let mut run = Simulation::new(small(&wear)).unwrap();
    run.run_steps(3).unwrap();
    run.set_tunable("oil_temperature", t1).unwrap();
    let mut at = [("oil_temperature", t1)].to_vec();
    at.extend(wear);
    let mut built = Simulation::new(small(&at)).unwrap();
    built.run_steps(3).unwrap();
    let base = Simulation::new(small(&wear)).unwrap();
    let n = 4 * run.params().steps_per_mesh as u64;
    let arc = |s: &Simulation| -> Vec<f64> {
        s.surfaces()
            .pinion
            .arc_wear
            .iter()
            .chain(&s.surfaces().wheel.arc_wear)
            .cloned()
            .collect()
    };
    let (a0, b0) = (arc(&run), arc(&built));
    run.run_steps(n).unwrap();
    built.run_steps(n).unwrap();
    let mut base = base;
    base.run_steps(3 + n).unwrap();
    let (a, b, c) = (arc(&run), arc(&built), arc(&base));
    let (mut worst, mut moved, mut total) = (0.0f64, 0.0f64, 0.0f64);
    for k in 0..a.len() {
        let (da, db) = (a[k] - a0[k], b[k] - b0[k]);
        worst = worst.max((da - db).abs());
        total = total.max(db.abs());
        moved = moved.max((c[k] - b[k]).abs());
    }
    assert!(total > 0.0, "the edge arcs wear");
    assert!(
        moved > 1e-3 * total,
        "20 degC changes the edge wear: {moved:e} of {total:e}"
    );
    assert!(
        worst <= 1e-9 * total,
        "edge wear {worst:e} off (of {total:e})"
    );
}

#[test]
fn lubricant_input_errors_name_the_parameter() {
    let bad = |sets: &[(&str, f64)], name: &str| {
        let mut p = Params::default();
        for &(n, v) in sets {
            if let Err(e) = p.set(n, v) {
                assert!(e.to_string().contains(name), "{e}");
                return;
            }
        }
        let e = Simulation::new(p).err().expect("refused").to_string();
        println!("{e}");
        assert!(e.contains(name), "{e}");
    };
    bad(
        &[("lubricant.viscosity_grade", 47.0)],
        "lubricant.viscosity_grade",
    );
    bad(
        &[
            ("lubricant.viscosity_40", 100e-6),
            ("lubricant.viscosity_100", 11e-6),
        ],
        "lubricant.viscosity_grade",
    );
    bad(
        &[
            ("lubricant.viscosity_grade", 0.0),
            ("lubricant.viscosity_40", 100e-6),
            ("lubricant.viscosity_100", 120e-6),
        ],
        "lubricant.viscosity_100",
    );
    bad(
        &[("lubricant.viscosity_grade", 0.0)],
        "lubricant.viscosity_40",
    );
    bad(&[("oil_temperature", 500.0)], "oil_temperature");
    // "<number> degC" converts with the offset
    let mut p = Params::default();
    p.set_str("oil_temperature=90 degC").unwrap();
    assert!((p.oil_temperature - 363.15).abs() < 1e-12);
}
