//! 8-DOF lumped-parameter dynamics of the helical gear pair, Eqs. (4)–(7), integrated with the
//! Newmark average-acceleration method (β = 1/4, γ = 1/2).
//!
//! q = {x_p, y_p, z_p, θ_p, x_g, y_g, z_g, θ_g} (Eq. 4), δ = V·q (Eq. 5), V of Eq. (6) with
//! φ = α_wt − ψ (working transverse pressure angle minus installation angle) and r_p, r_g the base
//! radii. M is diagonal, the supports are diagonal (translations only; the torsional DOFs are
//! unsupported), and the mesh couples the DOFs through the rank-one terms k_m VᵀV and c_m VᵀV.
//! The effective Newmark stiffness is therefore diagonal + rank one and every step is solved by
//! Sherman–Morrison in O(8) with no allocation and no factorisation.
//!
//! Mesh force (Eq. 7): F = k_m(δ − e_m) + c_m δ̇ while the teeth are in contact. Contact loss:
//! when the step solved with the mesh term gives δ − e_m < 0, the step is re-solved without the mesh
//! coupling (F = 0). Two-sided contact with backlash ([`State::step_sided`]): drive flank while
//! δ − e_m ≥ 0, coast flank while δ ≤ −b − e_c (F = k_c(δ + b + e_c) + c_m δ̇ < 0), free flight
//! in between; impacts follow from the dynamics.
//!
//! The torsional rigid-body mode (θ_p = 1/r_p, θ_g = −1/r_g; V·r = 0) is unforced because the output
//! torque T_g = T_p·r_g/r_p balances the mean mesh force; its component (in the M inner product) is
//! removed after every step so that the angles do not drift. This is exact: the mode is decoupled
//! from all others and does not enter δ.

//!
//! # Support stiffness defaults (presets)
//! The paper gives no masses or supports; it shows the primary resonance of `yuan2025` near
//! 3800 r/min and the second-harmonic one near 1900 r/min (Fig. 6), i.e. a mesh-dominant mode near
//! 37·3800/60 = 2343 Hz. Masses and inertias are the solid steel blanks (automatic). The mean LTCA
//! mesh stiffness at 3200 N m is k̄_m = 1.56e9 N/m. Scanning the eigenvalues of (M, K_s + k̄_m VᵀV)
//! ([`Structure::modes`], [`tune_support_stiffness`]) shows: soft supports (≤ 1e9 N/m) give a
//! clean mesh mode at ≈ 4410–4580 r/min (translations add mobility), rigid supports the torsional
//! limit ≈ 3530 r/min, and in between the mesh energy splits over two modes; 3800 r/min itself is not
//! reachable with a clean (> 90 % mesh energy) mode at these inertias. Chosen: pinion radial
//! 1e11 N/m, wheel radial 1e10 N/m, both axial 1e8 N/m (soft axial location): mesh-dominant mode
//! 2265 Hz with 94 % of its strain energy in the mesh → primary resonance 3674 r/min, second
//! harmonic 1837 r/min (3.4 % below the paper's values). The `flodin-*` presets keep a generic
//! 5e8 N/m (no resonance target).

// index loops over the fixed 8-DOF arrays are the clearest form of these formulas
#![allow(clippy::needless_range_loop)]

use crate::geometry::PairGeometry;
use crate::params::Params;
use serde::{Deserialize, Serialize};

/// Number of degrees of freedom.
pub const NDOF: usize = 8;

/// Newmark parameters of the average-acceleration (trapezoidal) rule.
pub const NEWMARK_BETA: f64 = 0.25;
pub const NEWMARK_GAMMA: f64 = 0.5;

/// Projection vector V of Eq. (6).
pub fn projection_vector(beta_b: f64, phi: f64, rp: f64, rg: f64) -> [f64; NDOF] {
    let (cb, sb) = (beta_b.cos(), beta_b.sin());
    let (cp, sp) = (phi.cos(), phi.sin());
    [
        cb * sp,
        cb * cp,
        -sb,
        rp * cb,
        -cb * sp,
        -cb * cp,
        sb,
        rg * cb,
    ]
}

/// Equivalent (torsional) mass of the mesh m_e = 1/((r_p cos β_b)²/I_p + (r_g cos β_b)²/I_g).
pub fn equivalent_mass(beta_b: f64, rp: f64, rg: f64, ip: f64, ig: f64) -> f64 {
    let cb = beta_b.cos();
    1.0 / ((rp * cb).powi(2) / ip + (rg * cb).powi(2) / ig)
}

/// Viscous damping of a spring-mass pair for damping ratio ζ: c = 2ζ·sqrt(k·m).
pub fn damping_coefficient(zeta: f64, k: f64, m: f64) -> f64 {
    2.0 * zeta * (k * m).sqrt()
}

#[inline]
fn dot(a: &[f64; NDOF], b: &[f64; NDOF]) -> f64 {
    let mut s = 0.0;
    for i in 0..NDOF {
        s += a[i] * b[i];
    }
    s
}

/// Linear structural part of the model: diagonal mass, support stiffness and damping, mesh
/// projection vector and the torsional rigid-body mode.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Structure {
    pub mass: [f64; NDOF],
    pub stiffness: [f64; NDOF],
    pub damping: [f64; NDOF],
    pub v: [f64; NDOF],
    /// Rigid-body mode r (V·r = 0, K_s r = 0).
    pub rigid: [f64; NDOF],
}

impl Structure {
    /// Build M, K_s, C_s and V from the parameters and the geometry (masses/inertias resolved by the
    /// geometry from the blanks unless given).
    pub fn new(p: &Params, geo: &PairGeometry) -> Structure {
        let (pg, wg) = (&geo.pinion, &geo.wheel);
        let mass = [
            pg.mass, pg.mass, pg.mass, pg.inertia, wg.mass, wg.mass, wg.mass, wg.inertia,
        ];
        let stiffness = [
            p.pinion.support_stiffness_x,
            p.pinion.support_stiffness_y,
            p.pinion.support_stiffness_z,
            0.0,
            p.wheel.support_stiffness_x,
            p.wheel.support_stiffness_y,
            p.wheel.support_stiffness_z,
            0.0,
        ];
        let mut damping = [0.0; NDOF];
        for i in 0..NDOF {
            damping[i] = damping_coefficient(p.support_damping_ratio, stiffness[i], mass[i]);
        }
        let phi = geo.working_pressure_angle - p.installation_angle;
        let (rp, rg) = (pg.base_radius, wg.base_radius);
        let v = projection_vector(geo.base_helix_angle, phi, rp, rg);
        let rigid = [0.0, 0.0, 0.0, 1.0 / rp, 0.0, 0.0, 0.0, -1.0 / rg];
        Structure {
            mass,
            stiffness,
            damping,
            v,
            rigid,
        }
    }

    /// Generic constructor (tests, other models): any diagonal M, K, C and mesh vector V;
    /// `rigid` = None if the structure has no rigid-body mode to remove.
    pub fn from_parts(
        mass: [f64; NDOF],
        stiffness: [f64; NDOF],
        damping: [f64; NDOF],
        v: [f64; NDOF],
        rigid: Option<[f64; NDOF]>,
    ) -> Structure {
        Structure {
            mass,
            stiffness,
            damping,
            v,
            rigid: rigid.unwrap_or([0.0; NDOF]),
        }
    }

    /// Equivalent mesh mass m_e built from the torsional entries.
    pub fn equivalent_mass(&self) -> f64 {
        let s = self.v[3] * self.v[3] / self.mass[3] + self.v[7] * self.v[7] / self.mass[7];
        1.0 / s
    }

    /// Full stiffness matrix K_s + k_m VᵀV.
    pub fn stiffness_matrix(&self, k_mesh: f64) -> nalgebra::DMatrix<f64> {
        let mut k = nalgebra::DMatrix::<f64>::zeros(NDOF, NDOF);
        for i in 0..NDOF {
            k[(i, i)] = self.stiffness[i];
            for j in 0..NDOF {
                k[(i, j)] += k_mesh * self.v[i] * self.v[j];
            }
        }
        k
    }

    /// Undamped modes of (M, K_s + k_m VᵀV), ascending: (frequency [Hz], fraction of the modal strain
    /// energy stored in the mesh spring). The rigid-body mode (frequency 0) is included.
    pub fn modes(&self, k_mesh: f64) -> Vec<Mode> {
        let k = self.stiffness_matrix(k_mesh);
        let mut a = k.clone();
        for i in 0..NDOF {
            for j in 0..NDOF {
                a[(i, j)] /= (self.mass[i] * self.mass[j]).sqrt();
            }
        }
        let eig = nalgebra::SymmetricEigen::new(a);
        let mut out: Vec<Mode> = (0..NDOF)
            .map(|m| {
                let lam = eig.eigenvalues[m].max(0.0);
                let mut shape = [0.0; NDOF];
                for i in 0..NDOF {
                    shape[i] = eig.eigenvectors[(i, m)] / self.mass[i].sqrt();
                }
                let vs = dot(&self.v, &shape);
                let mesh_energy = k_mesh * vs * vs;
                let mut total = 0.0;
                for i in 0..NDOF {
                    for j in 0..NDOF {
                        total += shape[i] * k[(i, j)] * shape[j];
                    }
                }
                let frac = if total > 0.0 {
                    mesh_energy / total
                } else {
                    0.0
                };
                Mode {
                    frequency: lam.sqrt() / (2.0 * std::f64::consts::PI),
                    mesh_energy_fraction: frac,
                    shape,
                }
            })
            .collect();
        out.sort_by(|a, b| a.frequency.partial_cmp(&b.frequency).unwrap());
        out
    }
}

/// One undamped mode.
#[derive(Clone, Debug)]
pub struct Mode {
    pub frequency: f64,
    pub mesh_energy_fraction: f64,
    /// Mode shape in q (not normalised).
    pub shape: [f64; NDOF],
}

/// The mesh-dominant mode: the elastic mode with the largest share of its strain energy in the mesh.
pub fn mesh_dominant_mode(modes: &[Mode]) -> &Mode {
    modes
        .iter()
        .filter(|m| m.frequency > 1e-6)
        .max_by(|a, b| {
            a.mesh_energy_fraction
                .partial_cmp(&b.mesh_energy_fraction)
                .unwrap()
        })
        .expect("at least one elastic mode")
}

/// Input speed [rpm] at which the mesh frequency z₁·n/60 equals the natural frequency f [Hz]
/// divided by `harmonic` (harmonic 1 = primary resonance, 2 = second-harmonic resonance).
pub fn resonance_speed_rpm(f: f64, z1: u32, harmonic: u32) -> f64 {
    60.0 * f / (z1 as f64 * harmonic as f64)
}

/// Support stiffness (the same in every direction and for both gears) that puts the mesh-dominant
/// mode of (M, K_s + k̄_m VᵀV) at `target_hz`, by bisection in log k over [1e6, 1e13] N/m. Returns
/// None if the target is not reachable (above the rigid-support torsional frequency
/// sqrt(k̄_m/m_e)/2π or below what the softest support gives). Used to choose the preset defaults.
pub fn tune_support_stiffness(
    p: &Params,
    geo: &PairGeometry,
    k_mesh: f64,
    target_hz: f64,
) -> Option<f64> {
    let f_of = |k: f64| {
        let mut q = p.clone();
        for g in [&mut q.pinion, &mut q.wheel] {
            g.support_stiffness_x = k;
            g.support_stiffness_y = k;
            g.support_stiffness_z = k;
        }
        let s = Structure::new(&q, geo);
        mesh_dominant_mode(&s.modes(k_mesh)).frequency
    };
    let (mut lo, mut hi) = (6.0f64, 13.0f64);
    let (flo, fhi) = (f_of(10f64.powf(lo)), f_of(10f64.powf(hi)));
    if !(flo <= target_hz && target_hz <= fhi) {
        return None;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if f_of(10f64.powf(mid)) < target_hz {
            lo = mid
        } else {
            hi = mid
        }
    }
    Some(10f64.powf(0.5 * (lo + hi)))
}

/// Newmark coefficients for one step size, including the Sherman–Morrison precomputation of the
/// diagonal part D = K_s + a0·M + a1·C_s.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Newmark {
    pub dt: f64,
    pub a0: f64,
    pub a1: f64,
    pub a2: f64,
    pub a3: f64,
    pub a4: f64,
    pub a5: f64,
    /// D⁻¹ (diagonal).
    pub d_inv: [f64; NDOF],
    /// D⁻¹ V and V·D⁻¹V.
    pub dv: [f64; NDOF],
    pub vdv: f64,
}

impl Newmark {
    pub fn new(s: &Structure, dt: f64) -> Newmark {
        let (b, g) = (NEWMARK_BETA, NEWMARK_GAMMA);
        let a0 = 1.0 / (b * dt * dt);
        let a1 = g / (b * dt);
        let a2 = 1.0 / (b * dt);
        let a3 = 1.0 / (2.0 * b) - 1.0;
        let a4 = g / b - 1.0;
        let a5 = dt / 2.0 * (g / b - 2.0);
        let mut d_inv = [0.0; NDOF];
        let mut dv = [0.0; NDOF];
        for i in 0..NDOF {
            d_inv[i] = 1.0 / (s.stiffness[i] + a0 * s.mass[i] + a1 * s.damping[i]);
            dv[i] = d_inv[i] * s.v[i];
        }
        let vdv = dot(&s.v, &dv);
        Newmark {
            dt,
            a0,
            a1,
            a2,
            a3,
            a4,
            a5,
            d_inv,
            dv,
            vdv,
        }
    }
}

/// Dynamic state: displacements, velocities, accelerations and the mesh quantities of the last step.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct State {
    pub q: [f64; NDOF],
    pub v: [f64; NDOF],
    pub a: [f64; NDOF],
    /// Dynamic transmission error δ = V·q [m] and its rate.
    pub delta: f64,
    pub delta_dot: f64,
    /// Mesh force F [N] (0 during contact loss).
    pub force: f64,
    pub k_m: f64,
    pub e_m: f64,
    pub in_contact: bool,
    /// Flank in contact after the last step: 1 drive, −1 coast, 0 none.
    #[serde(default)]
    pub flank: i8,
}

/// Coast-flank mesh term of the two-sided contact, in the drive-side coordinate δ:
/// F = k(δ − e) + c_m δ̇ with e = −backlash − e_c (e_c the coast composite mesh error), in
/// contact while δ − e ≤ 0.
#[derive(Clone, Copy, Debug)]
pub struct CoastMesh {
    pub k: f64,
    pub e: f64,
}

/// Mesh excitation and loading at the end of a step.
#[derive(Clone, Copy, Debug)]
pub struct StepInput {
    /// Tangent mesh stiffness k_m [N/m] and composite mesh error e_m [m].
    pub k_m: f64,
    pub e_m: f64,
    /// Mesh damping c_m [N s/m].
    pub c_m: f64,
    /// External generalized forces on the torsional DOFs: T_p, T_g [N m].
    pub t_p: f64,
    pub t_g: f64,
}

impl State {
    /// Static equilibrium under mesh force P = k_m(ξ − e_m): translations from the support equations
    /// k_i q_i = −V_i P, the pinion angle so that δ = ξ = e_m + P/k_m; rigid-body component removed.
    pub fn static_equilibrium(s: &Structure, k_m: f64, e_m: f64, force: f64) -> State {
        let mut q = [0.0; NDOF];
        let mut trans = 0.0;
        for i in 0..NDOF {
            if s.stiffness[i] > 0.0 {
                q[i] = -s.v[i] * force / s.stiffness[i];
                trans += s.v[i] * q[i];
            }
        }
        let xi = e_m + force / k_m;
        q[3] = (xi - trans) / s.v[3];
        let mut st = State {
            q,
            k_m,
            e_m,
            in_contact: true,
            flank: if force < 0.0 { -1 } else { 1 },
            force,
            ..State::default()
        };
        st.remove_rigid(s);
        st.delta = dot(&s.v, &st.q);
        st
    }

    /// Remove the rigid-body component (M inner product) from q, v and a.
    #[inline]
    pub fn remove_rigid(&mut self, s: &Structure) {
        let r = &s.rigid;
        let mut rmr = 0.0;
        let (mut cq, mut cv, mut ca) = (0.0, 0.0, 0.0);
        for i in 0..NDOF {
            let w = r[i] * s.mass[i];
            rmr += w * r[i];
            cq += w * self.q[i];
            cv += w * self.v[i];
            ca += w * self.a[i];
        }
        if rmr == 0.0 {
            return;
        }
        let (cq, cv, ca) = (cq / rmr, cv / rmr, ca / rmr);
        for i in 0..NDOF {
            self.q[i] -= cq * r[i];
            self.v[i] -= cv * r[i];
            self.a[i] -= ca * r[i];
        }
    }

    /// Total mechanical energy ½vᵀMv + ½qᵀ(K_s + k VᵀV)q (for tests of the undamped case).
    pub fn energy(&self, s: &Structure, k_mesh: f64) -> f64 {
        let mut e = 0.0;
        for i in 0..NDOF {
            e += 0.5 * s.mass[i] * self.v[i] * self.v[i]
                + 0.5 * s.stiffness[i] * self.q[i] * self.q[i];
        }
        let d = dot(&s.v, &self.q);
        e + 0.5 * k_mesh * d * d
    }

    /// One Newmark step (Eq. 7) with the excitation at the end of the step. O(8), no allocation.
    /// Single-sided contact (drive flank or free flight).
    #[inline]
    pub fn step(&mut self, s: &Structure, nm: &Newmark, inp: &StepInput) {
        self.step_sided(s, nm, inp, None)
    }

    /// One Newmark step with two-sided contact: the drive-flank solution if it stays in contact,
    /// else the coast-flank solution (if `coast` is given) if that is in contact, else free flight.
    #[inline]
    pub fn step_sided(
        &mut self,
        s: &Structure,
        nm: &Newmark,
        inp: &StepInput,
        coast: Option<&CoastMesh>,
    ) {
        self.step_sided_with(s, nm, inp, || coast.copied())
    }

    /// [`State::step_sided`] with the coast mesh term evaluated only when the drive flank is not
    /// in contact (same result; saves the coast table look-up of every drive-flank step).
    #[inline]
    pub fn step_sided_with(
        &mut self,
        s: &Structure,
        nm: &Newmark,
        inp: &StepInput,
        coast: impl FnOnce() -> Option<CoastMesh>,
    ) {
        let mut b = [0.0; NDOF];
        let mut cpart = [0.0; NDOF];
        for i in 0..NDOF {
            let mp = nm.a0 * self.q[i] + nm.a2 * self.v[i] + nm.a3 * self.a[i];
            let cp = nm.a1 * self.q[i] + nm.a4 * self.v[i] + nm.a5 * self.a[i];
            cpart[i] = cp;
            b[i] = s.mass[i] * mp + s.damping[i] * cp;
        }
        b[3] += inp.t_p;
        b[7] += inp.t_g;
        // without mesh: x0 = D⁻¹ b
        let mut x = [0.0; NDOF];
        for i in 0..NDOF {
            x[i] = nm.d_inv[i] * b[i];
        }
        // with mesh: rhs += (k_m e_m + c_m V·cpart) V, matrix += (k_m + a1 c_m) VᵀV
        let vcp = dot(&s.v, &cpart);
        let bm = inp.k_m * inp.e_m + inp.c_m * vcp;
        let sk = inp.k_m + nm.a1 * inp.c_m;
        let vx0 = dot(&s.v, &x);
        // y = x0 + bm·dv;  x = y − sk·dv·(V·y)/(1 + sk·vdv)
        let vy = vx0 + bm * nm.vdv;
        let coef = bm - sk * vy / (1.0 + sk * nm.vdv);
        let delta_c = vx0 + coef * nm.vdv;
        let contact = delta_c - inp.e_m >= 0.0;
        let mut flank = 0i8;
        let (mut k_used, mut e_used) = (inp.k_m, inp.e_m);
        if contact {
            flank = 1;
            for i in 0..NDOF {
                x[i] += coef * nm.dv[i];
            }
        } else if let Some(c) = coast() {
            let bm_c = c.k * c.e + inp.c_m * vcp;
            let sk_c = c.k + nm.a1 * inp.c_m;
            let vy_c = vx0 + bm_c * nm.vdv;
            let coef_c = bm_c - sk_c * vy_c / (1.0 + sk_c * nm.vdv);
            if vx0 + coef_c * nm.vdv - c.e <= 0.0 {
                flank = -1;
                k_used = c.k;
                e_used = c.e;
                for i in 0..NDOF {
                    x[i] += coef_c * nm.dv[i];
                }
            }
        }
        for i in 0..NDOF {
            let a_new = nm.a0 * (x[i] - self.q[i]) - nm.a2 * self.v[i] - nm.a3 * self.a[i];
            self.v[i] += nm.dt * ((1.0 - NEWMARK_GAMMA) * self.a[i] + NEWMARK_GAMMA * a_new);
            self.a[i] = a_new;
            self.q[i] = x[i];
        }
        self.remove_rigid(s);
        self.delta = dot(&s.v, &self.q);
        self.delta_dot = dot(&s.v, &self.v);
        self.k_m = k_used;
        self.e_m = e_used;
        self.in_contact = flank != 0;
        self.flank = flank;
        self.force = if flank != 0 {
            k_used * (self.delta - e_used) + inp.c_m * self.delta_dot
        } else {
            0.0
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_mass() -> Structure {
        // two torsional inertias joined by the mesh, no supports
        let mut m = [1.0; NDOF];
        m[3] = 2.0;
        m[7] = 3.0;
        let k = [1e6, 1e6, 1e6, 0.0, 1e6, 1e6, 1e6, 0.0];
        let v = [0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.25];
        Structure::from_parts(
            m,
            k,
            [0.0; NDOF],
            v,
            Some([0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, -4.0]),
        )
    }

    #[test]
    fn sherman_morrison_matches_dense_solve() {
        let s = two_mass();
        let nm = Newmark::new(&s, 1e-4);
        let mut st = State::default();
        st.q[3] = 1e-3;
        st.v[7] = 0.1;
        let inp = StepInput {
            k_m: 5e5,
            e_m: -1e-4,
            c_m: 10.0,
            t_p: 1.0,
            t_g: 0.5,
        };
        let mut dense = st.clone();
        st.step(&s, &nm, &inp);
        // dense reference
        let mut keff = s.stiffness_matrix(inp.k_m + nm.a1 * inp.c_m);
        let mut rhs = nalgebra::DVector::<f64>::zeros(NDOF);
        let vc: f64 = (0..NDOF)
            .map(|i| s.v[i] * (nm.a1 * dense.q[i] + nm.a4 * dense.v[i] + nm.a5 * dense.a[i]))
            .sum();
        for i in 0..NDOF {
            keff[(i, i)] += nm.a0 * s.mass[i] + nm.a1 * s.damping[i];
            rhs[i] = s.mass[i] * (nm.a0 * dense.q[i] + nm.a2 * dense.v[i] + nm.a3 * dense.a[i])
                + s.damping[i] * (nm.a1 * dense.q[i] + nm.a4 * dense.v[i] + nm.a5 * dense.a[i])
                + (inp.k_m * inp.e_m + inp.c_m * vc) * s.v[i];
        }
        rhs[3] += inp.t_p;
        rhs[7] += inp.t_g;
        let x = keff.lu().solve(&rhs).unwrap();
        dense.q.copy_from_slice(x.as_slice());
        let mut rq = st.clone();
        rq.q = dense.q;
        rq.v = [0.0; NDOF];
        rq.a = [0.0; NDOF];
        rq.remove_rigid(&s);
        for i in 0..NDOF {
            assert!(
                (rq.q[i] - st.q[i]).abs() < 1e-12 * (1.0 + st.q[i].abs()),
                "{i}: {} vs {}",
                rq.q[i],
                st.q[i]
            );
        }
    }

    #[test]
    fn contact_loss_gives_zero_force() {
        let s = two_mass();
        let nm = Newmark::new(&s, 1e-4);
        let mut st = State::default();
        let inp = StepInput {
            k_m: 5e5,
            e_m: 1e-3,
            c_m: 0.0,
            t_p: 0.0,
            t_g: 0.0,
        };
        st.step(&s, &nm, &inp);
        assert!(!st.in_contact);
        assert_eq!(st.force, 0.0);
    }
}
