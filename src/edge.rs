//! Rounded tip edges and contact off the line of action, in the transverse plane.
//!
//! A tip edge rounding of radius r_e is a circular arc tangent to the involute and to the tip
//! circle. Its centre lies at radius r_a − r_e and at the normal distance r_e inside the involute;
//! the offset of an involute along its normal is an involute of the same base circle, so the arc
//! touches the involute at the roll distance ρ_c = r_e + sqrt((r_a − r_e)² − r_b²) < ρ_a.
//! Beyond ρ_c the flank is the arc.
//!
//! Gap to the mating flank, exact: the normals of an involute are the tangents of its base circle
//! (its evolute), so the signed normal distance of a point X from an involute is the length of
//! X's base-circle tangent minus the involute's roll distance on that tangent. For a mesh position
//! g (the LoA point where the two involutes, extended, would touch) the gap of an edge against the
//! mating flank is the minimum of that distance over the arc; where it is attained the contact
//! sits, off the line of action, with the mating flank's roll distance there and the arc radius as
//! curvature radii. Sign: positive = clearance.
//!
//! Approach: the mesh approach ξ is the pinion rotation times r_b1 with the wheel held. A contact
//! on the pinion flank (wheel tip edge, before A / near A) has a pinion base tangent as normal, so
//! the gap closes by ξ and the contact force has the lever r_b1, as on the line of action (lever
//! factor 1). A contact on the wheel flank (pinion tip edge, near E / after E) has a wheel base
//! tangent as normal, at the distance h₁ from the pinion centre: the gap closes by ξ·h₁/r_b1 and
//! the force enters the pinion torque balance with h₁ (lever factor h₁/r_b1 in Eqs. 1–2).
//!
//! Frame: pinion centre O₁ = 0, wheel centre O₂ = (a, 0), T₁ = r_b1(cos α_wt, sin α_wt), the line
//! of action runs from T₁ to T₂ along t = (sin α_wt, −cos α_wt).

use serde::{Deserialize, Serialize};
use std::sync::{Arc, Mutex};

type V = [f64; 2];

#[inline]
fn rot(v: V, phi: f64) -> V {
    let (s, c) = phi.sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}
#[inline]
fn add(a: V, b: V) -> V {
    [a[0] + b[0], a[1] + b[1]]
}
#[inline]
fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1]]
}
#[inline]
fn scale(a: V, k: f64) -> V {
    [a[0] * k, a[1] * k]
}
#[inline]
fn norm(a: V) -> f64 {
    a[0].hypot(a[1])
}
#[inline]
fn cross(a: V, b: V) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
#[inline]
fn wrap(a: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    let x = (a + std::f64::consts::PI).rem_euclid(tau);
    x - std::f64::consts::PI
}

/// Roll distance where a tip edge arc of radius r_e touches the involute (ρ_a for r_e = 0).
pub fn arc_tangent_roll(base_radius: f64, tip_radius: f64, edge_radius: f64) -> f64 {
    edge_radius
        + ((tip_radius - edge_radius).powi(2) - base_radius.powi(2))
            .max(0.0)
            .sqrt()
}

/// One gear's involute flank in the fixed frame, placed so that its roll distance `roll_on_loa`
/// lies on the line of action.
#[derive(Clone, Copy, Debug)]
struct Flank {
    centre: V,
    /// Tangent point on the line of action relative to the centre, and the string direction there.
    t_rel: V,
    dir: V,
    base_radius: f64,
    /// Sense of rotation that moves the tangent point along the string direction (shortening the
    /// string: dρ/dφ = −sense·r_b).
    sense: f64,
    roll_on_loa: f64,
}

impl Flank {
    /// Frame rotated about the centre so that roll distance ρ is at the new tangent point.
    #[inline]
    fn angle_of(&self, roll: f64) -> f64 {
        -self.sense * (roll - self.roll_on_loa) / self.base_radius
    }
    /// Point at roll distance `roll` moved `offset` back along the string (offset 0: the involute).
    fn point(&self, roll: f64, offset: f64) -> V {
        let phi = self.angle_of(roll);
        add(
            self.centre,
            rot(add(self.t_rel, scale(self.dir, roll - offset)), phi),
        )
    }
    /// Outward normal (string direction) at roll distance ρ.
    fn normal(&self, roll: f64) -> V {
        rot(self.dir, self.angle_of(roll))
    }
    /// Signed normal distance of X from the flank (positive outside the material) and the flank's
    /// roll distance at the foot point, with the normal direction there.
    fn distance(&self, x: V) -> (f64, f64, V) {
        let rx = sub(x, self.centre);
        let r = norm(rx);
        let rb = self.base_radius;
        let l = (r * r - rb * rb).max(0.0).sqrt();
        // X = B + l·(string direction at B): angle(X) = angle(B) + sense·atan(l/r_b)
        let ang_b = rx[1].atan2(rx[0]) - self.sense * (l / rb).atan();
        let ang_t = self.t_rel[1].atan2(self.t_rel[0]);
        let phi = wrap(ang_b - ang_t);
        let roll = self.roll_on_loa - self.sense * phi * rb;
        (l - roll, roll, rot(self.dir, phi))
    }
}

/// Contact of a rounded tip edge with the mating flank at one mesh position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeContact {
    /// Transverse gap [m] (≥ 0 up to rounding).
    pub gap: f64,
    /// Roll distance of the mating flank at the contact [m] (its transverse curvature radius).
    pub mate_roll: f64,
    /// Lever factor of the contact in the pinion torque balance and the approach (1 on the pinion
    /// flank; h₁/r_b1 on the wheel flank).
    pub lever: f64,
    /// Edge arc radius [m].
    pub edge_radius: f64,
    /// Arc length from the involute–arc tangent point to the contact [m].
    pub arc_length: f64,
    /// Contact point in the pair frame [m] and the mating flank's outward unit normal there.
    pub point: [f64; 2],
    pub normal: [f64; 2],
    /// Lever factor of the contact in the wheel torque: the normal's distance from the wheel
    /// centre over r_b2 (h₂/r_b2 on the pinion flank, wheel edge before A; 1 on the wheel flank).
    pub wheel_lever: f64,
}

/// Kinematics of an edge contact per unit advance of the mesh position g (multiply by
/// ġ = r_b1·ω_p for velocities): rates at which the contact moves over each surface and the
/// sliding velocity, all along the common tangent τ (signed, the same sense for both).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeKinematics {
    pub contact: EdgeContact,
    /// Rate of the contact over the pinion and the wheel surface [m per m of g].
    pub v_surface: [f64; 2],
    /// Sliding velocity (pinion minus wheel material velocity) [m per m of g].
    pub v_slide: f64,
}

impl EdgeKinematics {
    /// Sliding coefficient λ of gear i (Eq. 9: sliding distance per passage s = 2a·λ):
    /// |v_slide| over the rate of the contact over gear i's surface.
    pub fn slide(&self, gear: usize) -> f64 {
        self.v_slide.abs() / self.v_surface[gear].abs().max(1e-12)
    }
    /// Entrainment speed per unit pinion speed, (v₁ + v₂)/2 · r_b1 [m] (Eq. 15 with ω_p factored out).
    pub fn entrainment(&self, base_radius_pinion: f64) -> f64 {
        0.5 * (self.v_surface[0] + self.v_surface[1]).abs() * base_radius_pinion
    }
}

/// Curvature of the edge gear's profile averaged over the contact width [s − a, s + a] around the
/// contact at arc length s from the involute–arc junction: the involute curvature κ_inv before the
/// junction, the arc's turning over the part of the arc [0, s_end] inside the width, nothing on the
/// tip land beyond the arc end (simplification: the land turns away from the mate). Hertz needs a
/// constant curvature across the contact; at the junction the pressure spreads over both parts, so
/// the Hertz radius of an edge contact is taken from this average (it tends to the arc radius once
/// the contact lies a half-width onto the arc, and to the involute value at the junction, which
/// keeps the stress continuous where a contact moves onto the edge). `turn` is the arc's whole
/// turning angle (normal plane: κ_arc·s_end); a sharp corner (s_end = 0) turns by it at one point,
/// which makes radius 0 the limit of small radii (the average stays finite).
pub fn blended_curvature(
    arc_length: f64,
    half_width: f64,
    kappa_involute: f64,
    arc_end: f64,
    turn: f64,
) -> f64 {
    let a = half_width.max(1e-12);
    let (lo, hi) = (arc_length - a, arc_length + a);
    let on_involute = (hi.min(0.0) - lo).clamp(0.0, 2.0 * a);
    let arc_turn = if arc_end > 0.0 {
        turn * ((hi.min(arc_end) - lo.max(0.0)).max(0.0) / arc_end)
    } else if lo <= 0.0 && hi >= 0.0 {
        turn
    } else {
        0.0
    };
    (arc_turn + on_involute * kappa_involute) / (2.0 * a)
}

/// Normal radius of the edge gear's profile at signed arc length s from the involute–arc junction:
/// the curvature averaged over the Hertz contact width at line load `w` ([`blended_curvature`];
/// two fixed-point passes for the width). `r_inv`, `r_mate` are normal-plane radii, `turn` the
/// arc's normal-plane turning (see [`blended_curvature`]), `e_star` the contact modulus.
pub fn blended_radius(
    s: f64,
    r_inv: f64,
    arc_end: f64,
    turn: f64,
    r_mate: f64,
    w: f64,
    e_star: f64,
) -> f64 {
    use crate::contact::{equivalent_radius, half_width};
    let mut r_own = r_inv;
    for _ in 0..2 {
        let a_w = half_width(w, equivalent_radius(r_own, r_mate), e_star);
        if s < -a_w && r_own == r_inv {
            return r_inv;
        }
        r_own = 1.0 / blended_curvature(s, a_w, 1.0 / r_inv, arc_end, turn);
    }
    r_own
}

/// Normal-plane turning of a tip edge arc of radius r_e worn by h (offset radius r_e − h, Eq. 16's
/// convention for the involutes) with arc length s_end and turning angle ψ_end: κ·s_end; ψ_end·cos β_b
/// for a sharp corner.
pub fn arc_turn(edge_radius: f64, wear: f64, arc_end: f64, psi_end: f64, cos_bb: f64) -> f64 {
    if arc_end > 0.0 {
        cos_bb * arc_end / (edge_radius - wear).max(1e-3 * edge_radius)
    } else {
        cos_bb * psi_end
    }
}

/// Inputs of [`EdgeGeometry::zone_kinematics`], bit for bit.
#[derive(PartialEq)]
struct ZoneKey([u64; 16]);

impl ZoneKey {
    fn new(e: &EdgeGeometry, edge: usize, lo: f64, hi: f64, n: usize) -> ZoneKey {
        let v = [
            e.centre_distance,
            e.working_pressure_angle,
            e.base_radius[0],
            e.base_radius[1],
            e.tip_radius[0],
            e.tip_radius[1],
            e.edge_radius[0],
            e.edge_radius[1],
            e.arc_roll[0],
            e.arc_roll[1],
            e.loa,
            lo,
            hi,
        ];
        let mut k = [0u64; 16];
        for (a, b) in k.iter_mut().zip(v) {
            *a = b.to_bits();
        }
        (k[13], k[14]) = (edge as u64, n as u64);
        ZoneKey(k)
    }
}

/// Memo of the zone kinematics: a pure function of its key, shared by the instances of a process
/// (a few entries: each simulation has two zones).
static ZONE_MEMO: Mutex<Vec<(ZoneKey, Arc<[Option<EdgeKinematics>]>)>> = Mutex::new(Vec::new());
const ZONE_MEMO_ENTRIES: usize = 16;

fn zone_memo_get(key: &ZoneKey) -> Option<Arc<[Option<EdgeKinematics>]>> {
    let memo = ZONE_MEMO.lock().unwrap_or_else(|e| e.into_inner());
    memo.iter().find(|(k, _)| k == key).map(|(_, v)| v.clone())
}

fn zone_memo_put(key: ZoneKey, kin: Arc<[Option<EdgeKinematics>]>) {
    let mut memo = ZONE_MEMO.lock().unwrap_or_else(|e| e.into_inner());
    if memo.len() >= ZONE_MEMO_ENTRIES {
        memo.remove(0);
    }
    memo.push((key, kin));
}

/// Transverse data of the pair for the edge contacts.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct EdgeGeometry {
    pub centre_distance: f64,
    pub working_pressure_angle: f64,
    pub base_radius: [f64; 2],
    pub tip_radius: [f64; 2],
    /// Tip edge radius of pinion and wheel [m].
    pub edge_radius: [f64; 2],
    /// Roll distances where the edge arcs start (ρ_c), pinion and wheel [m].
    pub arc_roll: [f64; 2],
    /// Length T₁T₂ [m].
    pub loa: f64,
}

impl EdgeGeometry {
    pub fn new(
        centre_distance: f64,
        working_pressure_angle: f64,
        base_radius: [f64; 2],
        tip_radius: [f64; 2],
        edge_radius: [f64; 2],
    ) -> EdgeGeometry {
        let arc_roll =
            [0, 1].map(|i| arc_tangent_roll(base_radius[i], tip_radius[i], edge_radius[i]));
        EdgeGeometry {
            centre_distance,
            working_pressure_angle,
            base_radius,
            tip_radius,
            edge_radius,
            arc_roll,
            loa: centre_distance * working_pressure_angle.sin(),
        }
    }

    fn flanks(&self, g: f64) -> (Flank, Flank) {
        let (s, c) = self.working_pressure_angle.sin_cos();
        let t = [s, -c];
        let t1 = scale([c, s], self.base_radius[0]);
        let o2 = [self.centre_distance, 0.0];
        let t2_rel = scale([c, s], -self.base_radius[1]);
        (
            Flank {
                centre: [0.0, 0.0],
                t_rel: t1,
                dir: t,
                base_radius: self.base_radius[0],
                sense: cross(t1, t).signum(),
                roll_on_loa: g,
            },
            Flank {
                centre: o2,
                t_rel: t2_rel,
                dir: scale(t, -1.0),
                base_radius: self.base_radius[1],
                sense: cross(t2_rel, scale(t, -1.0)).signum(),
                roll_on_loa: self.loa - g,
            },
        )
    }

    /// Turning angle ψ_end of gear `gear`'s tip edge arc (from the involute normal at ρ_c to the
    /// radial direction at the tip circle) and its arc length s_end = r_e·ψ_end [m]. A sharp edge
    /// (r_e = 0) is a corner turning by ψ_end with s_end = 0.
    pub fn arc_extent(&self, gear: usize) -> (f64, f64) {
        let re = self.edge_radius[gear];
        let (f1, f2) = self.flanks(0.5 * self.loa);
        let own = if gear == 0 { f1 } else { f2 };
        let rc = self.arc_roll[gear];
        let centre = own.point(rc, re);
        let n0 = own.normal(rc);
        let v = sub(centre, own.centre);
        let radial = scale(v, 1.0 / norm(v));
        let psi = cross(n0, radial)
            .atan2(n0[0] * radial[0] + n0[1] * radial[1])
            .abs();
        (psi, re * psi)
    }

    /// [`EdgeGeometry::edge_kinematics`] at the n + 1 points g_j = lo + j·(hi − lo)/n of a tip-edge
    /// zone, each held 1 nm inside [lo, hi] (the contact at the junction itself is on the
    /// involutes). Geometry only, so the values are memoized per (geometry, edge, lo, hi, n): the
    /// wear model's zones are rebuilt at every surface update and restore with the same samples.
    pub fn zone_kinematics(
        &self,
        edge: usize,
        lo: f64,
        hi: f64,
        n: usize,
    ) -> Arc<[Option<EdgeKinematics>]> {
        let key = ZoneKey::new(self, edge, lo, hi, n);
        if let Some(hit) = zone_memo_get(&key) {
            return hit;
        }
        let dg = (hi - lo) / n as f64;
        let kin: Arc<[Option<EdgeKinematics>]> = (0..=n)
            .map(|j| {
                let g = lo + j as f64 * dg;
                let g = g.clamp(lo + 1e-9, hi - 1e-9);
                self.edge_kinematics(edge, g)
            })
            .collect();
        zone_memo_put(key, kin.clone());
        kin
    }

    /// Kinematics of the edge contact of gear `edge` at g (central differences of the contact
    /// point over ±10 µm of g, smooth against the search tolerance of the contact point; rigid
    /// rotations dφ₁/dg = 1/r_b1, dφ₂/dg = 1/r_b2 in their senses).
    pub fn edge_kinematics(&self, edge: usize, g: f64) -> Option<EdgeKinematics> {
        let c = self.edge_contact(edge, g)?;
        let h = 1e-5;
        let (xa, xb, span) = match (
            self.edge_contact(edge, g - h),
            self.edge_contact(edge, g + h),
        ) {
            (Some(a), Some(b)) => (a.point, b.point, 2.0 * h),
            (None, Some(b)) => (c.point, b.point, h),
            (Some(a), None) => (a.point, c.point, h),
            (None, None) => return None,
        };
        let vc = scale(sub(xb, xa), 1.0 / span);
        Some(self.kinematics_at(c, vc, g))
    }

    /// Contact kinematics at a contact point moving with `vc` per unit g (any contact: on the
    /// line of action too, where it gives Eq. 10's λ).
    pub fn kinematics_at(&self, c: EdgeContact, vc: V, g: f64) -> EdgeKinematics {
        let (f1, f2) = self.flanks(g);
        let perp = |v: V| [-v[1], v[0]];
        let x = c.point;
        let u1 = scale(perp(sub(x, f1.centre)), f1.sense / f1.base_radius);
        let u2 = scale(perp(sub(x, f2.centre)), -f2.sense / f2.base_radius);
        let tau = perp(c.normal);
        let dot = |a: V, b: V| a[0] * b[0] + a[1] * b[1];
        EdgeKinematics {
            contact: c,
            v_surface: [dot(sub(vc, u1), tau), dot(sub(vc, u2), tau)],
            v_slide: dot(sub(u1, u2), tau),
        }
    }

    /// The involute contact at LoA position g as an [`EdgeContact`] (point on the line of action,
    /// normal along it), for [`EdgeGeometry::kinematics_at`].
    pub fn line_of_action_contact(&self, g: f64) -> (EdgeContact, V) {
        let (f1, _) = self.flanks(g);
        (
            EdgeContact {
                gap: 0.0,
                mate_roll: g,
                lever: 1.0,
                edge_radius: 0.0,
                arc_length: 0.0,
                point: f1.point(g, 0.0),
                normal: f1.dir,
                wheel_lever: 1.0,
            },
            f1.dir,
        )
    }

    /// Contact of gear `edge`'s (0 pinion, 1 wheel) tip edge with the mating flank at mesh
    /// position g, or None where the contact at g is on the two involutes (the edge gear's roll at
    /// g does not exceed ρ_c). A sharp edge (r_e = 0) is its corner: the arc shrunk to a point.
    pub fn edge_contact(&self, edge: usize, g: f64) -> Option<EdgeContact> {
        let re = self.edge_radius[edge].max(0.0);
        let (f1, f2) = self.flanks(g);
        let (own, mate) = if edge == 0 { (f1, f2) } else { (f2, f1) };
        let rc = self.arc_roll[edge];
        if own.roll_on_loa <= rc {
            return None;
        }
        let centre = own.point(rc, re);
        let n0 = own.normal(rc);
        let radial = {
            let v = sub(centre, own.centre);
            scale(v, 1.0 / norm(v))
        };
        // arc directions from the involute normal n0 (ψ = 0) to the radial direction (ψ = ψ_end)
        let psi_end = cross(n0, radial).atan2(n0[0] * radial[0] + n0[1] * radial[1]);
        let at = |psi: f64| -> (f64, f64, V, V) {
            let x = add(centre, scale(rot(n0, psi), re));
            let (d, roll, n) = mate.distance(x);
            (d, roll, n, x)
        };
        // golden-section search for the smallest gap along the arc (unimodal: convex arc against
        // a convex involute)
        let (mut lo, mut hi) = (0.0f64, psi_end);
        let gr = 0.5 * (5f64.sqrt() - 1.0);
        let mut x1 = hi - gr * (hi - lo);
        let mut x2 = lo + gr * (hi - lo);
        let mut d1 = at(x1).0;
        let mut d2 = at(x2).0;
        for _ in 0..32 {
            if d1 < d2 {
                hi = x2;
                x2 = x1;
                d2 = d1;
                x1 = hi - gr * (hi - lo);
                d1 = at(x1).0;
            } else {
                lo = x1;
                x1 = x2;
                d1 = d2;
                x2 = lo + gr * (hi - lo);
                d2 = at(x2).0;
            }
        }
        let psi = 0.5 * (lo + hi);
        let (gap, mate_roll, n, x) = at(psi);
        let (lever, wheel_lever) = if edge == 0 {
            // force along the wheel flank normal n through x: lever about the pinion centre
            (cross(x, n).abs() / self.base_radius[0], 1.0)
        } else {
            // force along the pinion flank normal: lever about the wheel centre
            (
                1.0,
                cross(sub(x, [self.centre_distance, 0.0]), n).abs() / self.base_radius[1],
            )
        };
        Some(EdgeContact {
            gap,
            mate_roll,
            lever,
            edge_radius: re,
            arc_length: re * psi.abs(),
            point: x,
            normal: n,
            wheel_lever,
        })
    }
}

/// Edge contacts of one gear's rounded edge tabulated over an LoA interval (the gap depends on the
/// mesh position g only), interpolated linearly; exact evaluation outside the interval and in the
/// cell of the involute–arc junction.
#[derive(Clone, Debug)]
pub struct EdgeTable {
    gear: usize,
    g_lo: f64,
    dg: f64,
    values: Vec<Option<EdgeContact>>,
}

impl EdgeTable {
    /// Table of `edge.edge_contact(gear, ·)` on `n` + 1 points over [g_lo, g_hi].
    pub fn new(edge: &EdgeGeometry, gear: usize, g_lo: f64, g_hi: f64, n: usize) -> EdgeTable {
        let dg = (g_hi - g_lo).max(1e-12) / n as f64;
        let values = (0..=n)
            .map(|i| edge.edge_contact(gear, g_lo + i as f64 * dg))
            .collect();
        EdgeTable {
            gear,
            g_lo,
            dg,
            values,
        }
    }

    /// Interpolated edge contact at g (exact where the table does not cover it).
    pub fn at(&self, edge: &EdgeGeometry, g: f64) -> Option<EdgeContact> {
        let u = (g - self.g_lo) / self.dg;
        let n = self.values.len() - 1;
        if !(u >= 0.0 && u < n as f64) {
            return edge.edge_contact(self.gear, g);
        }
        let i = u as usize;
        let t = u - i as f64;
        match (&self.values[i], &self.values[i + 1]) {
            (Some(a), Some(b)) => {
                let l = |x: f64, y: f64| x + (y - x) * t;
                Some(EdgeContact {
                    gap: l(a.gap, b.gap),
                    mate_roll: l(a.mate_roll, b.mate_roll),
                    lever: l(a.lever, b.lever),
                    edge_radius: a.edge_radius,
                    arc_length: l(a.arc_length, b.arc_length),
                    point: [l(a.point[0], b.point[0]), l(a.point[1], b.point[1])],
                    normal: {
                        let n = [l(a.normal[0], b.normal[0]), l(a.normal[1], b.normal[1])];
                        scale(n, 1.0 / norm(n))
                    },
                    wheel_lever: l(a.wheel_lever, b.wheel_lever),
                })
            }
            (None, None) => None,
            _ => edge.edge_contact(self.gear, g),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pair() -> EdgeGeometry {
        // FZG C-like spur pair: m = 4.5 mm, z = 16/24, α = 20°, a = 91.5 mm
        let (m, a) = (4.5e-3, 91.5e-3);
        let at = 20f64.to_radians();
        let rb = [16.0 * m / 2.0 * at.cos(), 24.0 * m / 2.0 * at.cos()];
        let awt = ((rb[0] + rb[1]) / a).acos();
        let ra = [0.5 * 82.46e-3, 0.5 * 118.36e-3];
        EdgeGeometry::new(a, awt, rb, ra, [0.5e-3, 0.5e-3])
    }

    #[test]
    fn table_matches_exact_edge_contact() {
        let e = pair();
        let g_c = e.loa - e.arc_roll[1];
        let t = EdgeTable::new(&e, 1, g_c - 3e-3, g_c + 1e-3, 1024);
        for i in 0..200 {
            let g = g_c - 3e-3 + 4e-3 * (i as f64 + 0.37) / 200.0;
            match (t.at(&e, g), e.edge_contact(1, g)) {
                (Some(a), Some(b)) => {
                    assert!((a.gap - b.gap).abs() < 1e-9 + 1e-4 * b.gap, "{a:?} {b:?}");
                    assert!((a.mate_roll - b.mate_roll).abs() < 1e-7);
                }
                (None, None) => {}
                (a, b) => panic!("{a:?} vs {b:?} at {g}"),
            }
        }
    }

    /// On the line of action the contact kinematics give Eq. 10's sliding coefficients
    /// λ₁ = |1 − ω₂ρ₂/(ω₁ρ₁)|, λ₂ = |1 − ω₁ρ₁/(ω₂ρ₂)| (ω₂/ω₁ = r_b1/r_b2) and u = (ω₁ρ₁ + ω₂ρ₂)/2.
    #[test]
    fn line_of_action_kinematics_are_eq_10() {
        let e = pair();
        for f in [0.2, 0.45, 0.8] {
            let g = f * e.loa;
            let (c, vc) = e.line_of_action_contact(g);
            let k = e.kinematics_at(c, vc, g);
            let (r1, r2) = (g, e.loa - g);
            let w2 = e.base_radius[0] / e.base_radius[1];
            let l1 = (1.0 - w2 * r2 / r1).abs();
            let l2 = (1.0 - r1 / (w2 * r2)).abs();
            assert!((k.slide(0) - l1).abs() < 1e-12, "{} {l1}", k.slide(0));
            assert!((k.slide(1) - l2).abs() < 1e-12, "{} {l2}", k.slide(1));
            let u = 0.5 * (r1 + w2 * r2);
            assert!((k.entrainment(e.base_radius[0]) - u).abs() < 1e-12);
        }
    }

    /// A sharp edge is its corner: the contact beyond A has the corner's gap, continuous with small
    /// radii.
    #[test]
    fn sharp_corner_is_the_limit_of_small_edge_radii() {
        let mut e = pair();
        let g_a = e.loa - e.arc_roll[1];
        let at = |e: &EdgeGeometry| e.edge_contact(1, g_a - 0.5e-3).unwrap();
        let sharp = {
            let mut s = e.clone();
            s.edge_radius = [0.0; 2];
            s = EdgeGeometry::new(
                s.centre_distance,
                s.working_pressure_angle,
                s.base_radius,
                s.tip_radius,
                [0.0; 2],
            );
            at(&s)
        };
        e = EdgeGeometry::new(
            e.centre_distance,
            e.working_pressure_angle,
            e.base_radius,
            e.tip_radius,
            [1e-7; 2],
        );
        let small = at(&e);
        assert!(
            sharp.gap > 0.0 && (small.gap - sharp.gap).abs() < 1e-9,
            "{sharp:?} {small:?}"
        );
        assert!((small.mate_roll - sharp.mate_roll).abs() < 1e-6);
    }

    #[test]
    fn arc_touches_involute_inside_the_tip() {
        let (rb, ra, re): (f64, f64, f64) = (0.03, 0.04, 1e-3);
        let rc = arc_tangent_roll(rb, ra, re);
        assert!(rc < (ra * ra - rb * rb).sqrt());
        // the arc centre lies at r_a − r_e: radius of the offset involute point
        assert!((((rc - re).powi(2) + rb * rb).sqrt() - (ra - re)).abs() < 1e-15);
        assert_eq!(arc_tangent_roll(rb, ra, 0.0), (ra * ra - rb * rb).sqrt());
    }

    #[test]
    fn involute_distance_is_zero_on_the_flank_and_the_normal_offset_off_it() {
        let e = pair();
        let g = 0.5 * e.loa;
        let (f1, f2) = e.flanks(g);
        for f in [f1, f2] {
            for roll in [0.8 * f.roll_on_loa, f.roll_on_loa, 1.1 * f.roll_on_loa] {
                let x = f.point(roll, 0.0);
                let (d, r, _) = f.distance(x);
                assert!(
                    d.abs() < 1e-12 && (r - roll).abs() < 1e-12,
                    "{d} {r} {roll}"
                );
                // a point 10 µm out along the normal is 10 µm away
                let y = add(x, scale(f.normal(roll), 10e-6));
                assert!((f.distance(y).0 - 10e-6).abs() < 1e-12);
            }
        }
        // both flanks pass through the same LoA point
        assert!(norm(sub(f1.point(g, 0.0), f2.point(e.loa - g, 0.0))) < 1e-12);
    }

    #[test]
    fn edge_gap_grows_beyond_the_arc_start_and_vanishes_at_it() {
        let e = pair();
        // wheel edge: its roll at g is L − g; the arc starts where L − g = ρ_c2
        let g_c = e.loa - e.arc_roll[1];
        assert!(e.edge_contact(1, g_c + 1e-6).is_none());
        let mut prev = -1.0;
        for i in 1..20 {
            let g = g_c - i as f64 * 0.1e-3;
            let c = e.edge_contact(1, g).unwrap();
            assert!(c.gap > prev, "gap not growing: {} after {prev}", c.gap);
            assert_eq!(c.lever, 1.0);
            prev = c.gap;
        }
        let c0 = e.edge_contact(1, g_c - 1e-7).unwrap();
        assert!(c0.gap.abs() < 1e-9, "{}", c0.gap);
        // pinion edge beyond ρ_c1: lever close to 1
        let c = e.edge_contact(0, e.arc_roll[0] + 0.5e-3).unwrap();
        assert!(c.gap > 0.0 && (c.lever - 1.0).abs() < 0.05, "{c:?}");
    }
}
