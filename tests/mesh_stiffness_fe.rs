//! Mean mesh stiffness three ways (issue 10): the slice model with the calibrated coupling, ISO
//! 6336-1:2006 method B (c_γα with the material factor E/E_st, E_st = 206 000 N/mm², evaluated in
//! this file from the standard's formulas), and the slice model at the FE compliance level (tooth
//! compliances × κ = FE/slice, the level ratios measured in tests/compliance_fe.rs from the FE data
//! tests/data/fe_*.csv; the FZG C wheel has no FE run, it takes the pinion's κ).
//!
//! Directions as in tests/ltca_references.rs: our k = ∂P/∂ξ is normal; ISO is transverse per unit
//! face width, k_t = k_n·cos² β_b. Kept separate from tests/ltca_references.rs (branch `edge`
//! edits that file).

use gearwear::Params;
use gearwear::geometry::PairGeometry;
use gearwear::ltca::Ltca;
use gearwear::surface::Surfaces;

mod common;
use common::iso6336::{ISO_E_ST, iso6336_stiffness};

/// ISO 6336-1 method B c_γα [N/(mm·µm)] incl. E/E_st (the shared reference of
/// tests/common/iso6336.rs), and the theoretical value (C_M = 1, no C_B, no load correction).
fn iso_c_gamma_alpha(p: &Params, eps_alpha: f64) -> (f64, f64) {
    let s = iso6336_stiffness(p, eps_alpha);
    let c_th_ga =
        s.c_th * p.helix_angle.cos() * (p.young_modulus / ISO_E_ST) * (0.75 * eps_alpha + 0.25);
    (s.c_gamma_alpha, c_th_ga)
}

/// Mean over the mesh cycle of the tangent stiffness ∂P/∂ξ (central difference ±1 %) [N/m].
fn mean_tangent_stiffness(l: &Ltca, force: f64, positions: usize) -> f64 {
    let h = 0.01 * force;
    (0..positions)
        .map(|i| {
            let ph = i as f64 / positions as f64;
            let a = l.solve(ph, force - h).unwrap();
            let b = l.solve(ph, force + h).unwrap();
            2.0 * h / (b.te - a.te)
        })
        .sum::<f64>()
        / positions as f64
}

/// FE level ratios (FE/slice per-width compliance under a uniform line load, mean over the five
/// profile positions; scripts/fe_calibrate.py prints them per position from tests/data/fe_*.csv,
/// tests/compliance_fe.rs `level_ratio_is_as_documented` guards their range). The FZG C wheel
/// has no FE run and takes the pinion's value.
const KAPPA: [(&str, f64, f64); 2] = [("flodin-spur", 0.685, 0.685), ("yuan2025", 0.592, 0.560)];

#[test]
fn mesh_stiffness_calibrated_vs_iso_vs_fe_level() {
    for (name, kp, kw) in KAPPA {
        let p = Params::preset(name).unwrap();
        let geo = PairGeometry::new(&p).unwrap();
        let surf = Surfaces::new(&p, &geo).unwrap();
        let f = geo.mesh_force_from_torque(p.input_torque);
        let n = 48;
        let cb2 = geo.base_helix_angle.cos().powi(2);
        let b = p.face_width;
        let per = |k: f64| k * cb2 / (b * 1e3) * 1e-6;
        let cal = mean_tangent_stiffness(&Ltca::new(&p, &geo, &surf).unwrap(), f, n);
        let fe = mean_tangent_stiffness(
            &Ltca::new(&p, &geo, &surf)
                .unwrap()
                .with_tooth_compliance_factors(kp, kw),
            f,
            n,
        );
        let (iso, iso_th) = iso_c_gamma_alpha(&p, geo.transverse_contact_ratio);
        let mut p0 = p.clone();
        p0.set(
            "slice_coupling_length",
            gearwear::compliance::whole_depth(&p),
        )
        .unwrap();
        let former = mean_tangent_stiffness(&Ltca::new(&p0, &geo, &surf).unwrap(), f, n);
        println!(
            "{name}: mean mesh stiffness [N/(mm·µm), transverse per width]: calibrated {:.2}, former default {:.2}, FE level (κ {kp}/{kw}) {:.2}, ISO 6336-1 B c_γα·E/E_st {iso:.2} (theoretical c'_th-based {iso_th:.2})",
            per(cal),
            per(former),
            per(fe)
        );
        // ISO method B is an empirical fit with about ±20 % spread of measured stiffnesses
        // (tests/ltca_references.rs): the calibrated model stays within ±25 % of it.
        let r = per(cal) / iso;
        assert!(
            (0.75..=1.25).contains(&r),
            "{name}: calibrated/ISO = {r:.3}"
        );
        // the FE level is stiffer than the slice model (κ < 1), and then close to ISO's
        // theoretical (elastic, C_M = 1) value
        assert!(fe > cal);
        let r_th = per(fe) / iso_th;
        assert!(
            (0.8..=1.2).contains(&r_th),
            "{name}: FE-level/ISO theoretical = {r_th:.3}"
        );
    }
}
