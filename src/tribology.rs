//! Contact mechanics and lubrication formulas of the wear model (Sect. 2.2), as small pure functions.
//! SI units throughout.
//!
//! - Hertz line contact for a load per unit contact length w [N/m] and reduced normal radius R:
//!   a = sqrt(4wR/(πE*)), p_max = sqrt(wE*/(πR)), with 1/E* = (1−ν₁²)/E₁ + (1−ν₂²)/E₂
//!   (identical materials: E* = E/(2(1−ν²))). Note p_max·2a = 4w/π.
//! - Film thickness Eq. (15) (Dowson): in its dimensional form the equivalent modulus is the
//!   plane-strain modulus E' = 2/((1−ν₁²)/E₁ + (1−ν₂²)/E₂) = E/(1−ν²) = 2E*, R the reduced radius
//!   of curvature in the normal plane, W the load per unit contact length [N/m], u the mean
//!   rolling (entrainment) speed [m/s].
//! The Hertz formulas themselves live in [`crate::contact`] (shared with the LTCA).
//! - The lubricant's viscosity at the oil temperature ([`Lubricant`]: ASTM D341, Gold et al.) and
//!   the friction coefficient of the mesh ([`schlenk_friction`], ISO/TR 14179-2).

use crate::params::ParamError;

/// Plane-strain (Dowson) equivalent modulus E' for identical materials: E/(1−ν²).
pub fn dowson_modulus(e: f64, nu: f64) -> f64 {
    e / (1.0 - nu * nu)
}

/// Line load of a slice: load F on a slice of face width Δb has the contact line length Δb/cos β_b,
/// so w = F·cos β_b/Δb.
pub fn line_load(force: f64, slice_width: f64, beta_b: f64) -> f64 {
    line_load_cos(force, slice_width, beta_b.cos())
}

/// [`line_load`] with cos β_b given (the same value, for loops over many points).
#[inline]
pub fn line_load_cos(force: f64, slice_width: f64, cos_beta_b: f64) -> f64 {
    force * cos_beta_b / slice_width
}

/// Sliding coefficients of Eq. (10): λ_p = |1 − v_g/v_p|, λ_g = |1 − v_p/v_g|.
pub fn sliding_coefficients(v_p: f64, v_g: f64) -> (f64, f64) {
    ((1.0 - v_g / v_p).abs(), (1.0 - v_p / v_g).abs())
}

/// Tangential (profile) velocities of Eq. (11): v = ω·R with the curvature radius of Eq. (12),
/// R = ρ − e. (The paper prints R = sqrt(r² + r_b²) − e; the radius of curvature of an involute at
/// radius r is sqrt(r² − r_b²) = ρ, the roll distance — an obvious typo.)
pub fn profile_velocity(omega: f64, roll: f64, wear: f64) -> f64 {
    omega * (roll - wear)
}

/// Single-point-observation sliding distance, Eq. (9): s = 2a·λ, as printed, also for helical
/// gears: the surface velocities ω·ρ slide along the transverse profile tangent, which is
/// perpendicular to the plane of action and hence to the (inclined) contact line; the Hertz width
/// 2a (normal radius ρ/cos β_b, load per contact-line length) is measured in that very direction.
/// 2aλ/cos β_b would count the band width along the transverse path of contact, which is not the
/// direction of sliding (README, "Edge contact").
pub fn sliding_distance(half_width: f64, slide: f64) -> f64 {
    2.0 * half_width * slide
}

/// Minimum film thickness, Eq. (15) (Dowson): h = 2.65 α^0.54 (η u)^0.7 E'^−0.03 R^0.43 W^−0.13.
pub fn film_thickness(alpha: f64, eta: f64, u: f64, e_prime: f64, r: f64, w: f64) -> f64 {
    2.65 * alpha.powf(0.54)
        * (eta * u).powf(0.7)
        * e_prime.powf(-0.03)
        * r.powf(0.43)
        * w.powf(-0.13)
}

/// Film thickness ratio, Eq. (14): λ = h_min / sqrt(R_q1² + R_q2²).
pub fn film_ratio(h_min: f64, rq1: f64, rq2: f64) -> f64 {
    h_min / (rq1 * rq1 + rq2 * rq2).sqrt()
}

/// Priest–Taylor dynamic wear coefficient, Eq. (13): k₀ for λ < ½, (2/7)k₀(4 − λ) for ½ ≤ λ < 4,
/// 0 for λ ≥ 4 (continuous at both ends).
#[inline]
pub fn priest_taylor(lambda: f64, k0: f64) -> f64 {
    if lambda < 0.5 {
        k0
    } else if lambda < 4.0 {
        2.0 / 7.0 * k0 * (4.0 - lambda)
    } else {
        0.0
    }
}

/// Archard, Eq. (8): h = k·σ_H·s.
#[inline]
pub fn archard_depth(k: f64, stress: f64, sliding: f64) -> f64 {
    k * stress * sliding
}

// ---------------------------------------------------------------------------------------------
// Lubricant: viscosity and pressure-viscosity coefficient at the oil temperature.
// ---------------------------------------------------------------------------------------------

/// ISO VG grades (ISO 3448: ν₄₀ = grade mm²/s, midpoint of a ±10 % band) with the typical
/// kinematic viscosity at 100 °C [mm²/s] of mineral industrial gear oils of viscosity index
/// 95–100 (rounded values of manufacturer data sheets, e.g. Mobilgear 600 XP 220: 19.0 mm²/s,
/// Shell Omala S2 G(X) 220: 19.4 mm²/s at 100 °C).
pub const ISO_VG_NU100: [(f64, f64); 10] = [
    (22.0, 4.3),
    (32.0, 5.4),
    (46.0, 6.8),
    (68.0, 8.7),
    (100.0, 11.2),
    (150.0, 14.7),
    (220.0, 19.0),
    (320.0, 24.1),
    (460.0, 30.6),
    (680.0, 38.8),
];

/// Thermal expansion coefficient of mineral oil density [1/K]: ρ(T) = ρ₁₅(1 − 6.5e-4 (T − 288.15 K))
/// (a typical value of the ASTM D1250 / ISO 91 tables for oils of 850–900 kg/m³; simplification:
/// one constant).
pub const OIL_EXPANSION: f64 = 6.5e-4;

/// Walther line of ASTM D341: log₁₀ log₁₀(ν + 0.7) = A − B log₁₀ T (ν in mm²/s, T in K), through
/// two points (T₁, ν₁), (T₂, ν₂). Returns (A, B). Valid for ν ≥ 2 mm²/s (the 0.7 constant).
pub fn walther_line(t1: f64, nu1: f64, t2: f64, nu2: f64) -> (f64, f64) {
    let y = |nu: f64| (nu + 0.7).log10().log10();
    let b = (y(nu1) - y(nu2)) / (t2.log10() - t1.log10());
    (y(nu1) + b * t1.log10(), b)
}

/// Kinematic viscosity [mm²/s] at T [K] on the Walther line (A, B) of ASTM D341.
pub fn walther_viscosity(a: f64, b: f64, t: f64) -> f64 {
    10f64.powf(10f64.powf(a - b * t.log10())) - 0.7
}

/// Oil density [kg/m³] at T [K] from the density at 15 °C ([`OIL_EXPANSION`]).
pub fn oil_density(rho15: f64, t: f64) -> f64 {
    rho15 * (1.0 - OIL_EXPANSION * (t - 288.15))
}

/// The lubricant's viscosity–temperature behaviour ([`crate::params::LubricantParams`]):
/// - kinematic viscosity by ASTM D341 (Walther) through ν₄₀, ν₁₀₀ (given, or from the ISO VG grade,
///   [`ISO_VG_NU100`]); dynamic viscosity η = ρ(T)·ν(T);
/// - if `dynamic_viscosity` η_ref > 0 it is the value at `reference_temperature` T_ref and the line
///   gives the temperature dependence: η(T) = η_ref·ρν(T)/ρν(T_ref) (η(T_ref) = η_ref exactly);
/// - pressure–viscosity coefficient α(T) = α_ref·(η(T)/η(T_ref))^t, after Gold et al. (2001),
///   "The temperature and pressure dependence of the pressure–viscosity coefficient", J. Synthetic
///   Lubrication 18(1): α = s·η^t with t = 0.1348 for mineral oils (the power law ISO/TS 6336-22
///   uses); the paper's α₀ holds at T_ref.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lubricant {
    a: f64,
    b: f64,
    rho15: f64,
    eta_ref: f64,
    t_ref: f64,
    alpha_ref: f64,
    alpha_exp: f64,
}

impl Lubricant {
    /// From the (validated) lubricant parameters.
    pub fn new(lp: &crate::params::LubricantParams) -> Lubricant {
        let (nu40, nu100) = reference_viscosities(lp);
        let (a, b) = walther_line(313.15, nu40 * 1e6, 373.15, nu100 * 1e6);
        Lubricant {
            a,
            b,
            rho15: lp.density,
            eta_ref: lp.dynamic_viscosity,
            t_ref: lp.reference_temperature,
            alpha_ref: lp.pressure_viscosity,
            alpha_exp: lp.pressure_viscosity_exponent,
        }
    }
    /// Kinematic viscosity [m²/s] of the Walther line at T [K].
    pub fn kinematic_line(&self, t: f64) -> f64 {
        walther_viscosity(self.a, self.b, t) * 1e-6
    }
    /// ρ(T)·ν(T) [Pa s] of the line.
    fn line_dynamic(&self, t: f64) -> f64 {
        oil_density(self.rho15, t) * self.kinematic_line(t)
    }
    /// Dynamic viscosity η(T) [Pa s] (exactly η_ref at T_ref when η_ref is given).
    pub fn dynamic(&self, t: f64) -> f64 {
        if self.eta_ref > 0.0 {
            if t == self.t_ref {
                return self.eta_ref;
            }
            return self.eta_ref * self.line_dynamic(t) / self.line_dynamic(self.t_ref);
        }
        self.line_dynamic(t)
    }
    /// Pressure–viscosity coefficient α(T) [1/Pa] (exactly α_ref at T_ref).
    pub fn pressure_viscosity(&self, t: f64) -> f64 {
        if t == self.t_ref {
            return self.alpha_ref;
        }
        self.alpha_ref * (self.line_dynamic(t) / self.line_dynamic(self.t_ref)).powf(self.alpha_exp)
    }
}

/// (ν₄₀, ν₁₀₀) [m²/s]: given, or of the ISO VG grade.
pub fn reference_viscosities(lp: &crate::params::LubricantParams) -> (f64, f64) {
    if lp.viscosity_grade > 0.0 {
        let nu100 = ISO_VG_NU100
            .iter()
            .find(|(g, _)| *g == lp.viscosity_grade)
            .map_or(f64::NAN, |(_, n)| *n);
        (lp.viscosity_grade * 1e-6, nu100 * 1e-6)
    } else {
        (lp.viscosity_40, lp.viscosity_100)
    }
}

/// Checks between the lubricant parameters (the ranges are checked by the parameter table).
pub fn validate_lubricant(lp: &crate::params::LubricantParams) -> Result<(), ParamError> {
    let grades: Vec<String> = ISO_VG_NU100.iter().map(|(g, _)| format!("{g}")).collect();
    if lp.viscosity_grade > 0.0 {
        if !ISO_VG_NU100.iter().any(|(g, _)| *g == lp.viscosity_grade) {
            return Err(ParamError::new(
                "lubricant.viscosity_grade",
                lp.viscosity_grade,
                format!(
                    "must be one of the ISO VG grades {} (or 0 = lubricant.viscosity_40 and lubricant.viscosity_100)",
                    grades.join(", ")
                ),
            ));
        }
        if lp.viscosity_40 > 0.0 || lp.viscosity_100 > 0.0 {
            return Err(ParamError::new(
                "lubricant.viscosity_grade",
                lp.viscosity_grade,
                "give either an ISO VG grade or lubricant.viscosity_40 and lubricant.viscosity_100 (set the grade to 0 to use the two viscosities)",
            ));
        }
    } else if !(lp.viscosity_40 > 0.0 && lp.viscosity_100 > 0.0) {
        return Err(ParamError::new(
            "lubricant.viscosity_40",
            lp.viscosity_40,
            "lubricant.viscosity_grade = 0 needs both lubricant.viscosity_40 and lubricant.viscosity_100 (> 0, in m2/s)",
        ));
    } else if lp.viscosity_100 >= lp.viscosity_40 {
        return Err(ParamError::new(
            "lubricant.viscosity_100",
            lp.viscosity_100,
            format!(
                "must be below lubricant.viscosity_40 = {} m2/s (viscosity falls with temperature)",
                lp.viscosity_40
            ),
        ));
    } else if lp.viscosity_100 < 2e-6 {
        return Err(ParamError::new(
            "lubricant.viscosity_100",
            lp.viscosity_100,
            "must be >= 2e-6 m2/s (2 mm2/s: the validity limit of the ASTM D341 Walther line)",
        ));
    }
    Ok(())
}

/// Film factor of Eq. (15) that depends on the lubricant: α^0.54·η^0.7.
pub fn film_lubricant_factor(alpha: f64, eta: f64) -> f64 {
    alpha.powf(0.54) * eta.powf(0.7)
}

// ---------------------------------------------------------------------------------------------
// Mesh friction.
// ---------------------------------------------------------------------------------------------

/// Coefficient of friction after Schlenk (1994), the mean mesh coefficient μ_mz of ISO/TR 14179-2
/// (and of Fernandes et al. 2015):
/// μ = 0.048·(F_bt/b / (v_Σ·ρ_red))^0.2 · η^−0.05 · Ra^0.25 · X_L,
/// in the formula's own units: line load [N/mm], sum velocity v_Σ [m/s], normal radius of relative
/// curvature ρ_red [mm], dynamic viscosity η at oil temperature [mPa s], Ra = (Ra₁ + Ra₂)/2 [µm],
/// lubricant factor X_L (1 mineral oil). Arguments here are SI (N/m, m/s, m, Pa s, m). The standard
/// evaluates it at the pitch point with the nominal load; [`crate::friction`] evaluates it locally.
/// Validity: the FZG test range it was fitted in (case-carburized steel gears, dip lubrication,
/// pitch-line speeds of about 1–40 m/s, mixed to full-film lubrication); below a sum velocity of
/// 1 m/s the caller holds v_Σ at 1 m/s ([`crate::friction::MIN_SUM_VELOCITY`]).
pub fn schlenk_friction(w: f64, v_sum: f64, rho_red: f64, eta: f64, ra: f64, x_l: f64) -> f64 {
    0.048
        * (w * 1e-3 / (v_sum * rho_red * 1e3)).powf(0.2)
        * (eta * 1e3).powf(-0.05)
        * (ra * 1e6).powf(0.25)
        * x_l
}

/// Arithmetic mean roughness Ra from the RMS roughness Rq of a Gaussian height distribution:
/// Ra = Rq·sqrt(2/π) (simplification: the flanks' Ra is not a separate parameter).
pub fn ra_from_rq(rq: f64) -> f64 {
    rq * (2.0 / std::f64::consts::PI).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn priest_taylor_continuous() {
        let k0 = 1e-17;
        assert_eq!(priest_taylor(0.2, k0), k0);
        assert!((priest_taylor(0.5, k0) - k0).abs() < 1e-30);
        assert!(priest_taylor(3.999999, k0) < 1e-22);
        assert_eq!(priest_taylor(4.0, k0), 0.0);
    }

    #[test]
    fn sliding_zero_at_equal_speeds() {
        assert_eq!(sliding_coefficients(2.0, 2.0), (0.0, 0.0));
        let (lp, lg) = sliding_coefficients(1.0, 2.0);
        assert_eq!((lp, lg), (1.0, 0.5));
    }

    #[test]
    fn dowson_dimensional_matches_dimensionless() {
        // H = 2.65 U^0.7 G^0.54 W^-0.13 with U = ηu/(E'R), G = αE', W = w/(E'R)
        let (al, eta, u, ep, r, w) = (1.2e-8, 6.5e-3, 5.0, 230e9, 0.02, 4e5);
        let h = film_thickness(al, eta, u, ep, r, w);
        let hd = r
            * 2.65
            * (eta * u / (ep * r)).powf(0.7)
            * (al * ep).powf(0.54)
            * (w / (ep * r)).powf(-0.13);
        assert!((h - hd).abs() < 1e-12 * hd);
    }
}
