//! Line contact between the flanks: Hertz (1882) stress and half-width, and the nonlinear,
//! load-dependent contact approach after Weber & Banaschek (1953).
//! Identical materials: 1/E* = 2(1 − ν²)/E.

use std::f64::consts::PI;

/// Contact modulus E* for two bodies of the same material: E/(2(1 − ν²)).
pub fn contact_modulus(e: f64, nu: f64) -> f64 {
    e / (2.0 * (1.0 - nu * nu))
}

/// Equivalent radius 1/R = 1/R₁ + 1/R₂ (convex–convex).
pub fn equivalent_radius(r1: f64, r2: f64) -> f64 {
    r1 * r2 / (r1 + r2)
}

/// Hertz half-width of a line contact: a = sqrt(4wR/(πE*)), w = load per unit length.
pub fn half_width(w: f64, r: f64, e_star: f64) -> f64 {
    (4.0 * w.max(0.0) * r / (PI * e_star)).sqrt()
}

/// Hertz maximum pressure of a line contact: p₀ = sqrt(wE*/(πR)).
pub fn max_pressure(w: f64, r: f64, e_star: f64) -> f64 {
    (w.max(0.0) * e_star / (PI * r)).sqrt()
}

/// Weber–Banaschek approach of a line contact for both bodies together:
/// u = Σᵢ 2w(1−ν²)/(πE)·[ln(2hᵢ/a) − ν/(2(1−ν))], hᵢ the distance from the contact to the tooth
/// centreline (taken as the half tooth thickness at the contact point). Returns (u, du/dw).
/// The formula assumes a ≪ h; each logarithm y = ln(2h/a) is replaced by a smooth maximum of y and 1
/// (differs from y by < 0.3 % for y > 3) so that u stays smooth and monotone in w when a short
/// contact segment carries a large line load, outside the formula's range.
pub fn weber_banaschek(w: f64, a: f64, h1: f64, h2: f64, e: f64, nu: f64) -> (f64, f64) {
    let (c, kappa) = weber_banaschek_constants(e, nu);
    weber_banaschek_with(w, a, h1, h2, c, kappa)
}

/// The material constants of [`weber_banaschek`]: c = 2(1−ν²)/(πE) and κ = ν/(2(1−ν)).
#[inline]
pub fn weber_banaschek_constants(e: f64, nu: f64) -> (f64, f64) {
    (2.0 * (1.0 - nu * nu) / (PI * e), nu / (2.0 * (1.0 - nu)))
}

/// [`weber_banaschek`] with its constants (c, κ) from [`weber_banaschek_constants`] computed once
/// (the same values bit for bit).
#[inline]
pub fn weber_banaschek_with(w: f64, a: f64, h1: f64, h2: f64, c: f64, kappa: f64) -> (f64, f64) {
    weber_banaschek_logs(w, (2.0 * h1 / a).ln(), (2.0 * h2 / a).ln(), c, kappa)
}

/// [`weber_banaschek_with`] from the two logarithms yᵢ = ln(2hᵢ/a) (a caller that keeps ln(2hᵢ)
/// needs one logarithm, ln a, per evaluation).
#[inline]
pub fn weber_banaschek_logs(w: f64, y1: f64, y2: f64, c: f64, kappa: f64) -> (f64, f64) {
    // smooth max(y, 1) and its derivative with respect to y
    let smax = |y: f64| {
        let r = ((y - 1.0).powi(2) + 0.01).sqrt();
        (0.5 * (y + 1.0 + r), 0.5 * (1.0 + (y - 1.0) / r))
    };
    let (l1, d1) = smax(y1);
    let (l2, d2) = smax(y2);
    let l = l1 + l2 - 2.0 * kappa;
    // a ∝ sqrt(w): dy/dw = −1/(2w), so d/dw [w·L(y)] = L(y) − L'(y)/2
    (c * w * l, c * (l - 0.5 * (d1 + d2)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hertz_identity_p_times_2a() {
        // p₀·2a = 4w/π for any line contact (Johnson, Contact Mechanics, Eq. 4.45)
        let (w, r, es) = (3.0e5, 0.02, 1.15e11);
        let p = max_pressure(w, r, es);
        let a = half_width(w, r, es);
        assert!((p * 2.0 * a - 4.0 * w / PI).abs() / (4.0 * w / PI) < 1e-12);
    }

    #[test]
    fn weber_banaschek_derivative() {
        let (e, nu, h1, h2, r) = (2.1e11, 0.3, 4e-3, 5e-3, 0.02);
        let es = contact_modulus(e, nu);
        let u = |w: f64| weber_banaschek(w, half_width(w, r, es), h1, h2, e, nu).0;
        let w = 2e5;
        let (_, d) = weber_banaschek(w, half_width(w, r, es), h1, h2, e, nu);
        let fd = (u(w * 1.0001) - u(w * 0.9999)) / (w * 0.0002);
        assert!((d - fd).abs() / fd < 1e-6, "{d} {fd}");
        // hand evaluation of the closed form: a = 0.210 mm, ln(2h/a) = 3.64 + 3.86, κ = 0.214,
        // c = 2.76e-12 m²/N → u = 2.76e-12 · 2e5 · 7.07 = 3.90 µm
        assert!((u(w) - 3.90e-6).abs() < 0.02e-6, "{}", u(w));
        // ln(2h/a) = ln 2h − ln a: the same approach to rounding
        let a = half_width(w, r, es);
        let (c, kappa) = weber_banaschek_constants(e, nu);
        let (ul, dl) = weber_banaschek_logs(
            w,
            (2.0 * h1).ln() - a.ln(),
            (2.0 * h2).ln() - a.ln(),
            c,
            kappa,
        );
        assert!((ul - u(w)).abs() <= 1e-14 * u(w) && (dl - d).abs() <= 1e-14 * d);
    }
}
