//! Mesh friction losses from the LTCA contact points.
//!
//! At every contact point i of every LTCA table entry (engagement position, load level) the local
//! coefficient of friction μ_i follows Schlenk's formula of ISO/TR 14179-2
//! ([`tri::schlenk_friction`]) with the point's own quantities in place of the standard's
//! pitch-point values: line load w_i (normal load per contact-line length), sum velocity
//! v_Σ,i = ω₁ρ₁ + ω₂ρ₂, normal radius of relative curvature ρ_red,i = ρ₁ρ₂/((ρ₁ + ρ₂) cos β_b)
//! (ρ₁ = g, ρ₂ = L − g the roll distances), the viscosity at the oil temperature and the flanks'
//! roughness. (At the pitch point of a spur pair in single contact this is the standard's
//! formula.) Or a constant coefficient (`friction.coefficient` > 0).
//!
//! Loss power: P = Σ μ_i F_i v_g,i with the sliding velocity v_g = |ω₁ρ₁ − ω₂ρ₂| at the kinematic
//! speed ratio ω₁/ω₂ = u (the vibratory speeds are neglected in μ and v_g). With v_Σ = ω₁·s_Σ and
//! v_g = ω₂·|uρ₁ − ρ₂|, the loss as a torque on the wheel is
//! T_loss = P/ω₂ = ω₁^−0.2·η^−0.05·G(φ, F), G = Σ c_i·F_i·w_i^0.2·|uρ₁ − ρ₂| (c_i the rest of
//! Schlenk's factors), so G is tabulated once per table entry (built with the LTCA tables and
//! interpolated in phase and load like them); a step costs one look-up and one powf.
//! Outside the tabulated load range G scales with F^1.2 (Schlenk: μ ∝ w^0.2) or F (constant μ).
//!
//! In the dynamics ([`crate::simulation`]) the loss is one torque T_loss on the wheel that opposes
//! its rotation and dissipates P. Simplification: the friction forces themselves (along the
//! profile, off the line of action) and their moments on the pinion and on the bearings are left
//! out of the dynamics; only their power (and so the steady-state torque ratio i·η) is kept.
//! The surface wear's change of the roll distances (R = ρ − e) is neglected here.

use crate::excitation::{MeshTables, phase_bracket};
use crate::geometry::PairGeometry;
use crate::params::Params;
use crate::tribology as tri;
use serde::{Deserialize, Serialize};

/// Smallest sum velocity v_Σ [m/s] the Schlenk formula is evaluated at (below it μ is held):
/// the bottom of the speed range the formula was fitted in, and a bound on μ ∝ v_Σ^−0.2 at
/// standstill.
pub const MIN_SUM_VELOCITY: f64 = 1.0;

/// Friction-loss table of one flank's LTCA tables.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct FrictionTable {
    /// Engagement positions and load levels (those of the LTCA tables; 0 positions = empty).
    pub positions: usize,
    pub load_levels: Vec<f64>,
    /// G per (position i, level j), index i·L + j: the wheel loss torque [N m] is
    /// G·ω₁^−0.2·η_term (Schlenk) or G (constant μ, which G includes).
    pub g: Vec<f64>,
    /// True: constant μ (G is the torque); false: Schlenk (G per ω₁^−0.2 η^−0.05).
    pub constant: bool,
    /// Exponent of F outside the load range (1.2 Schlenk, 1 constant μ).
    pub load_exponent: f64,
    /// Pinion speed [rad/s] below which μ is held (v_Σ at the pitch point = MIN_SUM_VELOCITY).
    pub omega_min: f64,
    /// (η [mPa s])^−0.05 at the current oil temperature (Schlenk).
    pub eta_term: f64,
    /// Mesh power per unit |F|·|ω₁|: r_b1·cos β_b [m].
    pub power_arm: f64,
}

/// Line-of-action length, gear ratio and cos β_b of the contact points' kinematics.
struct PointGeometry {
    loa: f64,
    u: f64,
    cos_bb: f64,
}

impl FrictionTable {
    /// Build from the LTCA tables of one flank with the parameters (oil temperature, roughness,
    /// friction model).
    pub fn build(p: &Params, geo: &PairGeometry, t: &MeshTables) -> FrictionTable {
        let g = FrictionTable::rows(p, geo, t, 0..t.positions);
        FrictionTable::from_rows(p, geo, t, g)
    }

    /// G of the engagement positions `range` of `t` (index (i − range.start)·L + j): the rows of
    /// [`FrictionTable::build`], each position computed on its own, so a table assembled from
    /// rows built in any split ([`FrictionTable::from_rows`]) is the same bit for bit.
    pub fn rows(
        p: &Params,
        geo: &PairGeometry,
        t: &MeshTables,
        range: std::ops::Range<usize>,
    ) -> Vec<f64> {
        let constant = p.friction.coefficient > 0.0;
        let u = geo.ratio();
        let cos_bb = geo.base_helix_angle.cos();
        let pg = PointGeometry {
            loa: geo.line_of_action_length,
            u,
            cos_bb,
        };
        let ra =
            0.5 * (tri::ra_from_rq(p.pinion.roughness_rq) + tri::ra_from_rq(p.wheel.roughness_rq));
        let x_l = p.friction.lubricant_factor;
        let (nl, np, nf) = (t.load_levels.len(), t.pairs, t.slices);
        let range = range.start.min(t.positions)..range.end.min(t.positions);
        let mut g = vec![0.0; range.len() * nl];
        let have_lengths = t.lengths.len() == t.loads.len();
        // X_L = 0: a lossless mesh (both models)
        if !(x_l > 0.0) {
            return g;
        }
        for (r, i) in range.clone().enumerate() {
            let phase = i as f64 / t.positions as f64;
            for (j, &level) in t.load_levels.iter().enumerate() {
                let base = (i * nl + j) * np * nf;
                let pts = &t.loads[base..base + np * nf];
                let sum: f64 = pts.iter().sum();
                if !(sum > 0.0) {
                    continue;
                }
                let scale = level / sum;
                let mut acc = 0.0;
                for (idx, &f0) in pts.iter().enumerate() {
                    let f = f0 * scale;
                    let len = if have_lengths {
                        t.lengths[base + idx]
                    } else {
                        t.slice_width
                    };
                    if !(f > 0.0 && len > 0.0) {
                        continue;
                    }
                    let gpos = t.point_g0[idx] + phase * t.base_pitch;
                    let (r1, r2) = (gpos, pg.loa - gpos);
                    if !(r1 > 0.0 && r2 > 0.0) {
                        continue;
                    }
                    let arm = (pg.u * r1 - r2).abs();
                    acc += if constant {
                        p.friction.coefficient * f * arm
                    } else {
                        // Schlenk at ω₁ = 1 rad/s and η = 1 mPa s (the runtime factors scale it)
                        let w = f * pg.cos_bb / len;
                        let s_sum = r1 + r2 / pg.u;
                        let rho_red = r1 * r2 / ((r1 + r2) * pg.cos_bb);
                        tri::schlenk_friction(w, s_sum, rho_red, 1e-3, ra, x_l) * f * arm
                    };
                }
                g[r * nl + j] = acc;
            }
        }
        g
    }

    /// The table of `t` from its rows `g` (all positions in order, [`FrictionTable::rows`]).
    pub fn from_rows(p: &Params, geo: &PairGeometry, t: &MeshTables, g: Vec<f64>) -> FrictionTable {
        assert_eq!(
            g.len(),
            t.positions * t.load_levels.len(),
            "one row per position"
        );
        let constant = p.friction.coefficient > 0.0;
        let u = geo.ratio();
        let cos_bb = geo.base_helix_angle.cos();
        // pitch point: ρ₁ = r_b1 tan α_wt, ρ₂ = r_b2 tan α_wt; v_Σ,C = ω₁·2ρ₁
        let rho_c = geo.line_of_action_length / (1.0 + u);
        let lub = tri::Lubricant::new(&p.lubricant);
        FrictionTable {
            positions: t.positions,
            load_levels: t.load_levels.clone(),
            g,
            constant,
            load_exponent: if constant { 1.0 } else { 1.2 },
            omega_min: MIN_SUM_VELOCITY / (2.0 * rho_c),
            eta_term: eta_term(lub.dynamic(p.oil_temperature)),
            power_arm: geo.pinion.base_radius * cos_bb,
        }
    }

    /// True if built (a state restored from before the loss model has none).
    pub fn is_built(&self) -> bool {
        self.positions > 0
    }

    /// Set the viscosity term for a new oil temperature (dynamic viscosity η [Pa s]).
    pub fn set_viscosity(&mut self, eta: f64) {
        self.eta_term = eta_term(eta);
    }

    /// G at phase φ and mesh force |F| (interpolated; scaled by F^exponent outside the levels).
    fn g_at(&self, phase: f64, force: f64) -> f64 {
        let nl = self.load_levels.len();
        if !(force > 0.0) || self.positions == 0 || nl == 0 {
            return 0.0;
        }
        let (i0, i1, t, _) = phase_bracket(self.positions, phase);
        let at = |j: usize| self.g[i0 * nl + j] * (1.0 - t) + self.g[i1 * nl + j] * t;
        let (l0, ltop) = (self.load_levels[0], self.load_levels[nl - 1]);
        if force <= l0 {
            return at(0) * (force / l0).powf(self.load_exponent);
        }
        if force >= ltop {
            return at(nl - 1) * (force / ltop).powf(self.load_exponent);
        }
        let j = self
            .load_levels
            .partition_point(|&l| l <= force)
            .clamp(1, nl - 1)
            - 1;
        let s = (force - self.load_levels[j]) / (self.load_levels[j + 1] - self.load_levels[j]);
        at(j) * (1.0 - s) + at(j + 1) * s
    }

    /// Loss torque on the wheel [N m] (≥ 0, opposing its rotation) at phase φ, mesh force |F| and
    /// pinion speed |ω₁|.
    pub fn wheel_torque(&self, phase: f64, force: f64, omega_p: f64) -> f64 {
        let g = self.g_at(phase, force.abs());
        if self.constant {
            g
        } else {
            g * omega_p.abs().max(self.omega_min).powf(-0.2) * self.eta_term
        }
    }
}

/// (η [mPa s])^−0.05 of Schlenk's formula for η in Pa s.
fn eta_term(eta: f64) -> f64 {
    (eta * 1e3).powf(-0.05)
}

/// Loss power, efficiency and wheel loss torque of the mesh at one state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MeshLoss {
    /// Loss torque on the wheel [N m] (≥ 0).
    pub wheel_torque: f64,
    /// Loss power [W].
    pub power: f64,
    /// Efficiency P_out/P_in [-] (1 without load).
    pub efficiency: f64,
}

/// Loss of the mesh: wheel loss torque T, P = T·|ω₂|, efficiency 1 − P/P_in with the mesh power
/// P_mesh = |F|·r_b1·cos β_b·|ω₁| and P_in = P_mesh on the drive flank (the pinion drives),
/// P_mesh + P on the coast flank (the wheel drives).
pub fn mesh_loss(wheel_torque: f64, force: f64, omega_p: f64, omega_g: f64, arm: f64) -> MeshLoss {
    let power = wheel_torque * omega_g.abs();
    let p_mesh = force.abs() * arm * omega_p.abs();
    let p_in = if force >= 0.0 { p_mesh } else { p_mesh + power };
    let efficiency = if p_in > 0.0 { 1.0 - power / p_in } else { 1.0 };
    MeshLoss {
        wheel_torque,
        power,
        efficiency,
    }
}
