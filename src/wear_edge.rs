//! Wear of the tip edge contacts, booked where they are (Eqs. 8–16 off the line of action).
//!
//! Before A′ = L − ρ_c2 the contact is the wheel's tip edge against the pinion flank, after
//! E′ = ρ_c1 the pinion's tip edge against the wheel flank (`edge`). Such a contact at mesh
//! position g sits at the roll ρ_m(g) of the mating flank (not at g or L − g) and at the arc length
//! s(g) of the edge arc. Each zone tabulates over g: ρ_m, s, the sliding coefficients of both
//! surfaces from the contact's own kinematics (`EdgeGeometry::edge_kinematics`: the rates at which
//! the contact moves over each surface and the sliding velocity, rigid rotations at the kinematic
//! speed ratio), and per slice the Hertz and film factors with the blended edge radius of the LTCA
//! (`edge::blended_radius`) and the applied wear of both surfaces (Eq. 16).
//!
//! A contact point moving from g_a to g_b through a zone crosses the mating flank's profile nodes
//! between ρ_m(g_a) and ρ_m(g_b) (ρ_m is not monotone in g: the wheel edge sweeps a band of the
//! pinion flank a second time in every mesh). Each crossing books one passage (weight A/z of the
//! gear, as on the line of action) with the point's load and length interpolated to the crossing
//! and Archard's h = k·σ_H·s, s = 2a·λ (Eqs. 8–9) with the mating flank's λ. On the edge arc the
//! contact travels only tens of µm, less than its own width 2a: an arc node is not swept by the
//! whole width once but lies inside the contact for most of the edge phase, so it wears at the
//! rate k·σ_H·|v_slide| while inside it (Eq. 8 with the sliding distance of that time; on an
//! involute this integral is the 2a·λ of a passage).
//!
//! Simplifications: the kinematics use the kinematic speed ratio (the vibratory part is
//! neglected, as in the rig schedule of `wear`); a sharp edge (radius 0) books the wear of the
//! mating flank but none on its corner (the corner has no extent to carry a wear depth).

use crate::contact::{contact_modulus, equivalent_radius, half_width, max_pressure};
use crate::edge::{arc_turn, blended_radius};
use crate::geometry::PairGeometry;
use crate::params::Params;
use crate::surface::{FlankGrid, Surfaces};
use crate::tribology as tri;
use serde::{Deserialize, Serialize};

/// Constants of one passage at a point: sliding coefficient, Hertz and film factors (the meaning
/// of `wear::EdgeConstants`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeConstants {
    pub slide: f64,
    pub c_p: f64,
    pub c_a: f64,
    pub c_f: f64,
}

/// One passage at line load w (Eqs. 8, 9, 13–15): σ_H, sliding distance, k and the depth h.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgePassage {
    pub stress: f64,
    pub sliding: f64,
    pub coefficient: f64,
    pub depth: f64,
}

/// [`EdgePassage`] of constants `c` at line load w (ω_p^0.7 and k₀ given).
pub fn edge_passage(c: &EdgeConstants, w: f64, omega07: f64, k0: f64) -> EdgePassage {
    let sw = w.sqrt();
    let stress = c.c_p * sw;
    let sliding = tri::sliding_distance(c.c_a * sw, c.slide);
    let coefficient = tri::priest_taylor(c.c_f * omega07 * w.powf(-0.13), k0);
    EdgePassage {
        stress,
        sliding,
        coefficient,
        depth: tri::archard_depth(coefficient, stress, sliding),
    }
}

/// Latest-passage fields of a flank grid's nodes (stress, sliding, coefficient; index i·n_face + k).
pub struct LatestFields<'a> {
    pub stress: &'a mut [f64],
    pub sliding: &'a mut [f64],
    pub coefficient: &'a mut [f64],
}

/// Table points of an edge zone over g.
const ZONE_POINTS: usize = 256;

/// The edge contacts of one gear's tip edge, tabulated over their LoA zone, and the
/// latest-passage fields of its arc nodes.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct EdgeZone {
    /// Edge gear: 0 pinion tip edge (after E′, on the wheel flank), 1 wheel tip edge (before A′,
    /// on the pinion flank).
    pub gear: usize,
    /// Table points g_j = g_lo + j·dg.
    pub g_lo: f64,
    pub dg: f64,
    /// Roll of the mating flank at the contact [m] and arc length on the edge arc [m].
    pub mate_roll: Vec<f64>,
    pub arc_length: Vec<f64>,
    /// Sliding coefficients λ (s = 2aλ) of the edge arc and of the mating flank.
    pub slide_own: Vec<f64>,
    pub slide_mate: Vec<f64>,
    /// Sliding distance per unit advance of g, |v_slide| [m/m] (wear of the arc nodes, below).
    #[serde(default)]
    pub slip: Vec<f64>,
    /// σ_H = c_p·√w, a = c_a·√w, film ratio λ = c_f·ω_p^0.7·w^−0.13 per (table point, slice),
    /// index j·n_face + k.
    pub c_p: Vec<f64>,
    pub c_a: Vec<f64>,
    pub c_f: Vec<f64>,
    pub n_face: usize,
    /// Contact stress [Pa], sliding distance [m] and wear coefficient [m²/N] at each arc node in the
    /// latest table cell it lay inside a contact (index i·n_face + k, the layout of
    /// `FlankGrid::arc_wear`; the sliding is that of the cell).
    pub stress: Vec<f64>,
    pub sliding: Vec<f64>,
    pub coefficient: Vec<f64>,
}

/// Per-call constants of a booking: ω_p^0.7, k₀, threshold, passage weights A/z₁, A/z₂, cos β_b.
#[derive(Clone, Copy, Debug)]
pub struct EdgeStep {
    pub omega07: f64,
    pub k0: f64,
    pub threshold: f64,
    pub weights: [f64; 2],
    pub cos_bb: f64,
}

/// One contact point's motion over a step: slice, LoA positions at both ends, load and effective
/// length at both ends (interpolated linearly in between).
#[derive(Clone, Copy, Debug)]
pub struct PointMotion {
    pub slice: usize,
    pub g: [f64; 2],
    pub load: [f64; 2],
    pub length: [f64; 2],
}

impl EdgeZone {
    /// The zone of gear `gear`'s tip edge (None where the geometry has no contact off the line of
    /// action on that side).
    pub fn new(p: &Params, geo: &PairGeometry, s: &Surfaces, gear: usize) -> Option<EdgeZone> {
        let e = &geo.edge;
        let nf = s.pinion.n_face();
        let (zs, ze) = geo.candidates();
        let reach = 0.5 * geo.face_width / nf as f64 * geo.contact_line_slope();
        let (lo, hi) = if gear == 1 {
            (zs - reach, geo.contact_start_involute())
        } else {
            (geo.contact_end_involute(), ze + reach)
        };
        if !(hi - lo > 1e-9) {
            return None;
        }
        let n = ZONE_POINTS;
        let dg = (hi - lo) / n as f64;
        // the contact at the junction itself is on the involutes: sampled just inside the zone
        let kin = e.zone_kinematics(gear, lo, hi, n);
        if kin.iter().all(|k| k.is_none()) {
            return None;
        }
        // fill points without an edge contact (rounding at the zone ends) from the nearest one
        let first = kin.iter().position(|k| k.is_some())?;
        let mut last = kin[first]?;
        let kin: Vec<_> = kin
            .iter()
            .map(|&k| {
                if let Some(k) = k {
                    last = k;
                }
                last
            })
            .collect();
        let cb = geo.base_helix_angle.cos();
        let e_star = contact_modulus(p.young_modulus, p.poisson_ratio);
        let e_prime = tri::dowson_modulus(p.young_modulus, p.poisson_ratio);
        let w_nominal = geo.mesh_force_from_torque(p.input_torque) * cb / geo.face_width;
        let (own, mate): (&FlankGrid, &FlankGrid) = if gear == 0 {
            (&s.pinion, &s.wheel)
        } else {
            (&s.wheel, &s.pinion)
        };
        let (psi, s_end) = e.arc_extent(gear);
        let rc = e.arc_roll[gear];
        let mut z = EdgeZone {
            gear,
            g_lo: lo,
            dg,
            mate_roll: kin.iter().map(|k| k.contact.mate_roll).collect(),
            arc_length: kin.iter().map(|k| k.contact.arc_length).collect(),
            slide_own: kin.iter().map(|k| k.slide(gear)).collect(),
            slide_mate: kin.iter().map(|k| k.slide(1 - gear)).collect(),
            slip: kin.iter().map(|k| k.v_slide.abs()).collect(),
            c_p: vec![0.0; (n + 1) * nf],
            c_a: vec![0.0; (n + 1) * nf],
            c_f: vec![0.0; (n + 1) * nf],
            n_face: nf,
            stress: vec![0.0; own.arc.len() * nf],
            sliding: vec![0.0; own.arc.len() * nf],
            coefficient: vec![0.0; own.arc.len() * nf],
        };
        // η, α at the oil temperature, as for the flank nodes (`wear::node_constants`)
        let lub = tri::Lubricant::new(&p.lubricant);
        let (alpha, eta) = (
            lub.pressure_viscosity(p.oil_temperature),
            lub.dynamic(p.oil_temperature),
        );
        for (j, k) in kin.iter().enumerate() {
            let (rm, sa) = (k.contact.mate_roll, k.contact.arc_length);
            let u_rel = k.entrainment(e.base_radius[0]);
            for kk in 0..nf {
                let r_mate = ((rm - mate.applied_wear_at(rm, kk)) / cb).max(1e-6);
                let hw = own.arc_applied_wear_at(sa, kk);
                let turn = arc_turn(e.edge_radius[gear], hw, s_end, psi, cb);
                let r_own = blended_radius(sa, rc / cb, s_end, turn, r_mate, w_nominal, e_star);
                let r_n = equivalent_radius(r_own, r_mate);
                let idx = j * nf + kk;
                z.c_p[idx] = max_pressure(1.0, r_n, e_star);
                z.c_a[idx] = half_width(1.0, r_n, e_star);
                let h1 = tri::film_thickness(alpha, eta, u_rel, e_prime, r_n, 1.0);
                z.c_f[idx] = tri::film_ratio(h1, p.pinion.roughness_rq, p.wheel.roughness_rq);
            }
        }
        Some(z)
    }

    /// LoA range of the zone.
    pub fn range(&self) -> (f64, f64) {
        (
            self.g_lo,
            self.g_lo + (self.mate_roll.len() - 1) as f64 * self.dg,
        )
    }

    /// Table cell and weight at g (clamped).
    #[inline]
    fn cell(&self, g: f64) -> (usize, f64) {
        let n = self.mate_roll.len() - 1;
        let u = ((g - self.g_lo) / self.dg).clamp(0.0, n as f64);
        let i = (u as usize).min(n - 1);
        (i, u - i as f64)
    }

    /// Mate roll and arc length at g (linear in the table).
    pub fn position_at(&self, g: f64) -> (f64, f64) {
        let (i, t) = self.cell(g);
        let l = |v: &[f64]| v[i] + (v[i + 1] - v[i]) * t;
        (l(&self.mate_roll), l(&self.arc_length))
    }

    /// Node constants at g, slice k, for the edge arc (`own`) or the mating flank.
    pub fn constants_at(&self, g: f64, k: usize, own: bool) -> EdgeConstants {
        let (i, t) = self.cell(g);
        let nf = self.n_face;
        let l = |v: &[f64]| v[i * nf + k] + (v[(i + 1) * nf + k] - v[i * nf + k]) * t;
        let sl = if own {
            &self.slide_own
        } else {
            &self.slide_mate
        };
        EdgeConstants {
            slide: sl[i] + (sl[i + 1] - sl[i]) * t,
            c_p: l(&self.c_p),
            c_a: l(&self.c_a),
            c_f: l(&self.c_f),
        }
    }

    /// Hertz stress of an edge contact at g, slice k, line load w (None outside the zone).
    pub fn stress_at(&self, g: f64, k: usize, w: f64) -> Option<f64> {
        let (lo, hi) = self.range();
        if g < lo || g > hi {
            return None;
        }
        Some(self.constants_at(g, k, true).c_p * w.sqrt())
    }

    /// Book the passages of one point's motion through the zone: on the mating flank's profile
    /// nodes (`mate`, its latest-passage fields `mate_nodes`) and the edge arc's nodes (`own`).
    /// The motion is split into sub-steps of at most [`SUB_STEP`] of g (ρ_m and s linear within
    /// each). Returns (threshold reached, crossings).
    pub fn book(
        &mut self,
        own: &mut FlankGrid,
        mate: &mut FlankGrid,
        mate_nodes: &mut LatestFields<'_>,
        m: &PointMotion,
        st: &EdgeStep,
    ) -> (bool, u64) {
        let (zlo, zhi) = self.range();
        let [ga, gb] = m.g;
        let (lo, hi) = (ga.min(gb).max(zlo), ga.max(gb).min(zhi));
        if !(hi > lo) || !(m.load[0] > 0.0 || m.load[1] > 0.0) {
            return (false, 0);
        }
        let forward = gb > ga;
        let nf = self.n_face;
        let np = mate.roll.len();
        let roll0 = mate.roll[0];
        let inv_droll = (np - 1) as f64 / (mate.roll[np - 1] - roll0);
        let na = own.arc.len();
        let ds = if na >= 2 {
            own.arc[na - 1] / (na - 1) as f64
        } else {
            0.0
        };
        let arc_on = ds > 0.0 && own.arc_wear.len() == na * nf;
        let (w_own, w_mate) = (st.weights[self.gear], st.weights[1 - self.gear]);
        let mut reached = false;
        let mut crossings = 0u64;
        let h = sub_step_length(lo, hi);
        // load, line load at g (None without load)
        let line_load = |g: f64| {
            let frac = ((g - ga) / (gb - ga)).clamp(0.0, 1.0);
            let f = m.load[0] + (m.load[1] - m.load[0]) * frac;
            let len = m.length[0] + (m.length[1] - m.length[0]) * frac;
            if f > 0.0 && len > 0.0 {
                Some(f * st.cos_bb / len)
            } else {
                None
            }
        };
        for (gs, ge) in sub_steps(lo, hi, forward) {
            let (rs, ss) = self.position_at(gs);
            let (re, se) = self.position_at(ge);
            let (us, ue) = ((rs - roll0) * inv_droll, (re - roll0) * inv_droll);
            mate_crossings(gs, ge, us, ue, np, |j, gc| {
                if let Some(w) = line_load(gc) {
                    let c = self.constants_at(gc, m.slice, false);
                    let ps = edge_passage(&c, w, st.omega07, st.k0);
                    let idx = j * nf + m.slice;
                    mate.wear[idx] += ps.depth * w_mate;
                    reached |= mate.wear[idx] - mate.wear_applied[idx] >= st.threshold;
                    mate_nodes.stress[idx] = ps.stress;
                    mate_nodes.sliding[idx] = ps.sliding;
                    mate_nodes.coefficient[idx] = ps.coefficient;
                    crossings += 1;
                }
            });
            // arc nodes: the contact moves over the arc far slower than its width (its whole
            // travel, tens of µm, is below the Hertz width 2a), so a node is not passed once by
            // the whole width as on the involutes: it wears while it lies inside the contact,
            // dh = k·σ_H·|v_slide|·dt (Eq. 8 with the sliding of that time), booked per sub-step
            // at its middle
            if !arc_on {
                continue;
            }
            let gm = 0.5 * (gs + ge);
            let Some(w) = line_load(gm) else { continue };
            let c = self.constants_at(gm, m.slice, true);
            let (i0, t0) = self.cell(gm);
            let sw = w.sqrt();
            let (stress, a) = (c.c_p * sw, c.c_a * sw);
            let coefficient = tri::priest_taylor(c.c_f * st.omega07 * w.powf(-0.13), st.k0);
            let slip = self.slip[i0] + (self.slip[i0 + 1] - self.slip[i0]) * t0;
            let sliding = slip * h;
            let depth = tri::archard_depth(coefficient, stress, sliding) * w_own;
            let sm = 0.5 * (ss + se);
            let j0 = ((sm - a) / ds).ceil().max(0.0);
            let j1 = ((sm + a) / ds).floor().min(na as f64 - 1.0);
            let mut j = j0;
            while j <= j1 {
                let idx = j as usize * nf + m.slice;
                own.arc_wear[idx] += depth;
                reached |= own.arc_wear[idx] - own.arc_wear_applied[idx] >= st.threshold;
                self.stress[idx] = stress;
                self.sliding[idx] = sliding;
                self.coefficient[idx] = coefficient;
                crossings += 1;
                j += 1.0;
            }
        }
        (reached, crossings)
    }
}

/// One load-independent part of an edge booking, precomputed by [`EdgeZone::plan`]: a crossing
/// of a mating flank node or the arc booking of one sub-step, with the fraction of the step at
/// which the point's load and length are interpolated and the interpolated zone constants (the
/// values [`EdgeZone::book`] computes, with the same expressions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeEvent {
    /// ((g − g_a)/(g_b − g_a)) clamped to [0, 1] at the crossing (mate) or sub-step middle (arc).
    pub frac: f64,
    pub c_p: f64,
    pub c_a: f64,
    pub c_f: f64,
    /// c_f^(1/0.13): the film regime without the powf where it is certain (see [`edge_coefficient`]).
    pub c_w: f64,
    /// Mate crossing: the mating flank's sliding coefficient λ. Arc: the sub-step's sliding
    /// distance |v_slide|·h [m].
    pub x: f64,
    /// Arc: arc length s_m of the contact centre at the sub-step middle [m] (mate: 0).
    pub sm: f64,
    /// Mate crossing: field index j·n_face + k of the mating flank node; [`ARC_EVENT`] for an arc
    /// booking.
    pub idx: u32,
}

/// [`EdgeEvent::idx`] of an arc booking.
pub const ARC_EVENT: u32 = u32::MAX;

/// Per-call constants of a planned booking ([`EdgeZone::book_planned`]): [`EdgeStep`] and the
/// film-regime limits in w per unit c_w, widened by a relative margin (see [`edge_coefficient`]).
#[derive(Clone, Copy, Debug)]
pub struct PlannedStep {
    pub step: EdgeStep,
    /// (2ω_p^0.7)^(1/0.13)·(1 + 1e-9) and (ω_p^0.7/4)^(1/0.13)·(1 − 1e-9).
    pub w_boundary: f64,
    pub w_full_film: f64,
}

impl PlannedStep {
    /// The limits from the unwidened ones of `wear::SpeedPowers`.
    pub fn new(step: EdgeStep, w_boundary: f64, w_full_film: f64) -> PlannedStep {
        PlannedStep {
            step,
            w_boundary: w_boundary * (1.0 + 1e-9),
            w_full_film: w_full_film * (1.0 - 1e-9),
        }
    }
}

/// Wear coefficient k(λ) (Eq. 13) of a passage at line load w, λ = c_f·ω_p^0.7·w^−0.13 (Eq. 15):
/// the value of `priest_taylor(c_f·ω07·w.powf(−0.13), k₀)` bit for bit. The powf is skipped
/// where the regime is certain: λ < ½ ⟺ w > c_w·(2ω^0.7)^(1/0.13); the limits carry a relative
/// margin of 1e-9 in w (1.3e-10 in λ), far above the few ulps of rounding in λ, so a shortcut
/// never decides a case the direct evaluation would decide otherwise.
#[inline(always)]
pub fn edge_coefficient(e: &EdgeEvent, w: f64, st: &PlannedStep) -> f64 {
    if w > e.c_w * st.w_boundary {
        st.step.k0
    } else if w < e.c_w * st.w_full_film {
        0.0
    } else {
        tri::priest_taylor(e.c_f * st.step.omega07 * w.powf(-0.13), st.step.k0)
    }
}

impl EdgeZone {
    /// The load-independent parts of [`EdgeZone::book`] for a point of slice `slice` moving from
    /// g[0] to g[1], appended to `out` in the order `book` books them (same sub-steps, mating
    /// nodes, fractions and zone constants, computed with the same expressions).
    pub fn plan(
        &self,
        own: &FlankGrid,
        mate: &FlankGrid,
        slice: usize,
        g: [f64; 2],
        out: &mut Vec<EdgeEvent>,
    ) {
        let (zlo, zhi) = self.range();
        let [ga, gb] = g;
        let (lo, hi) = (ga.min(gb).max(zlo), ga.max(gb).min(zhi));
        if !(hi > lo) {
            return;
        }
        let forward = gb > ga;
        let nf = self.n_face;
        let np = mate.roll.len();
        let roll0 = mate.roll[0];
        let inv_droll = (np - 1) as f64 / (mate.roll[np - 1] - roll0);
        let (arc_on, _, _) = self.arc_of(own);
        let h = sub_step_length(lo, hi);
        let frac_at = |g: f64| ((g - ga) / (gb - ga)).clamp(0.0, 1.0);
        let event = |frac: f64, c: &EdgeConstants, x: f64, sm: f64, idx: u32| EdgeEvent {
            frac,
            c_p: c.c_p,
            c_a: c.c_a,
            c_f: c.c_f,
            c_w: c.c_f.powf(1.0 / 0.13),
            x,
            sm,
            idx,
        };
        for (gs, ge) in sub_steps(lo, hi, forward) {
            let (rs, ss) = self.position_at(gs);
            let (re, se) = self.position_at(ge);
            let (us, ue) = ((rs - roll0) * inv_droll, (re - roll0) * inv_droll);
            mate_crossings(gs, ge, us, ue, np, |j, gc| {
                let c = self.constants_at(gc, slice, false);
                let idx = (j * nf + slice) as u32;
                out.push(event(frac_at(gc), &c, c.slide, 0.0, idx));
            });
            if !arc_on {
                continue;
            }
            let gm = 0.5 * (gs + ge);
            let c = self.constants_at(gm, slice, true);
            let (i0, t0) = self.cell(gm);
            let slip = self.slip[i0] + (self.slip[i0 + 1] - self.slip[i0]) * t0;
            let sm = 0.5 * (ss + se);
            out.push(event(frac_at(gm), &c, slip * h, sm, ARC_EVENT));
        }
    }

    /// (arc nodes booked, arc node spacing ds, arc node count) of the edge arc `own`.
    pub fn arc_of(&self, own: &FlankGrid) -> (bool, f64, usize) {
        let na = own.arc.len();
        let ds = if na >= 2 {
            own.arc[na - 1] / (na - 1) as f64
        } else {
            0.0
        };
        (ds > 0.0 && own.arc_wear.len() == na * self.n_face, ds, na)
    }

    /// Book a point's motion from its [`EdgeZone::plan`] `events`: the same passages, values and
    /// order as [`EdgeZone::book`] of that motion (`load`, `length` at both step ends; `arc` =
    /// (ds, arc nodes) of [`EdgeZone::arc_of`]). Returns (threshold reached, crossings).
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub fn book_planned(
        &mut self,
        own: &mut FlankGrid,
        mate: &mut FlankGrid,
        mate_nodes: &mut LatestFields<'_>,
        events: &[EdgeEvent],
        slice: usize,
        load: [f64; 2],
        length: [f64; 2],
        arc: (f64, usize),
        st: &PlannedStep,
    ) -> (bool, u64) {
        let (w_own, w_mate) = (st.step.weights[self.gear], st.step.weights[1 - self.gear]);
        let (ds, na) = arc;
        let nf = self.n_face;
        // the arc node indices of the bookings stay below na·nf: every arc field is that long
        let arc_fields = na * nf;
        assert!(
            slice < nf
                && [
                    own.arc_wear.len(),
                    own.arc_wear_applied.len(),
                    self.stress.len(),
                    self.sliding.len(),
                    self.coefficient.len(),
                ]
                .iter()
                .all(|&l| l >= arc_fields),
            "internal: the edge arc fields are shorter than the arc's nodes"
        );
        let threshold = st.step.threshold;
        let mut reached = false;
        let mut crossings = 0u64;
        for e in events {
            let f = load[0] + (load[1] - load[0]) * e.frac;
            let len = length[0] + (length[1] - length[0]) * e.frac;
            if !(f > 0.0 && len > 0.0) {
                continue;
            }
            let w = f * st.step.cos_bb / len;
            let sw = w.sqrt();
            let stress = e.c_p * sw;
            let coefficient = edge_coefficient(e, w, st);
            if e.idx != ARC_EVENT {
                let sliding = tri::sliding_distance(e.c_a * sw, e.x);
                let depth = tri::archard_depth(coefficient, stress, sliding);
                let idx = e.idx as usize;
                mate.wear[idx] += depth * w_mate;
                reached |= mate.wear[idx] - mate.wear_applied[idx] >= threshold;
                mate_nodes.stress[idx] = stress;
                mate_nodes.sliding[idx] = sliding;
                mate_nodes.coefficient[idx] = coefficient;
                crossings += 1;
                continue;
            }
            let a = e.c_a * sw;
            let sliding = e.x;
            let depth = tri::archard_depth(coefficient, stress, sliding) * w_own;
            // ceil/floor as in `book` (exact for the arc's small node coordinates)
            let j0 = (-fast_floor(-((e.sm - a) / ds))).max(0);
            let j1 = fast_floor((e.sm + a) / ds).min(na as i64 - 1);
            if j1 < j0 {
                continue;
            }
            // arc nodes j0..=j1 of the slice: indices j·nf + slice
            let mut i = j0 as usize * nf + slice;
            let end = j1 as usize * nf + slice;
            debug_assert!(end < arc_fields);
            while i <= end {
                // SAFETY: i ≤ (na − 1)·nf + slice < na·nf ≤ every arc field's length (asserted
                // above; 0 ≤ j0 ≤ j1 ≤ na − 1, slice < nf)
                unsafe {
                    let h = own.arc_wear.get_unchecked_mut(i);
                    *h += depth;
                    reached |= *h - *own.arc_wear_applied.get_unchecked(i) >= threshold;
                    *self.stress.get_unchecked_mut(i) = stress;
                    *self.sliding.get_unchecked_mut(i) = sliding;
                    *self.coefficient.get_unchecked_mut(i) = coefficient;
                }
                i += nf;
            }
            crossings += (j1 - j0 + 1) as u64;
        }
        (reached, crossings)
    }
}

/// The sub-steps of a motion over [lo, hi] of the LoA, [`SUB_STEP`] long at most, in the order of
/// motion (`forward`: from lo to hi): (g at the start, g at the end) of each.
fn sub_steps(lo: f64, hi: f64, forward: bool) -> impl Iterator<Item = (f64, f64)> {
    let nsub = ((hi - lo) / SUB_STEP).ceil().max(1.0) as usize;
    let h = (hi - lo) / nsub as f64;
    (0..nsub).map(move |q| {
        let (x0, x1) = (lo + q as f64 * h, lo + (q + 1) as f64 * h);
        if forward { (x0, x1) } else { (x1, x0) }
    })
}

/// The length of each of [`sub_steps`]`(lo, hi, …)`.
fn sub_step_length(lo: f64, hi: f64) -> f64 {
    let nsub = ((hi - lo) / SUB_STEP).ceil().max(1.0) as usize;
    (hi - lo) / nsub as f64
}

/// The mating flank's profile nodes j (of `np`) a contact crosses in a sub-step from g_s to g_e,
/// where it moves from node coordinate u_s to u_e (u_s < j ≤ u_e, or u_e ≤ j < u_s backwards),
/// in ascending j: `f(j, g)` with g where it crosses node j (linear in the sub-step).
#[inline(always)]
fn mate_crossings(gs: f64, ge: f64, us: f64, ue: f64, np: usize, mut f: impl FnMut(usize, f64)) {
    if ue == us {
        return;
    }
    let (a, b) = if ue > us {
        ((us.floor() + 1.0).max(0.0), ue.floor().min(np as f64 - 1.0))
    } else {
        (ue.ceil().max(0.0), (us.ceil() - 1.0).min(np as f64 - 1.0))
    };
    let mut j = a;
    while j <= b {
        f(j as usize, gs + (ge - gs) * ((j - us) / (ue - us)));
        j += 1.0;
    }
}

/// floor(x) for |x| < 2^62 without the libm call (exact).
#[inline(always)]
fn fast_floor(x: f64) -> i64 {
    let t = x as i64;
    if (t as f64) > x { t - 1 } else { t }
}

/// Longest sub-step of g in [`EdgeZone::book`] [m]: the contact moves ≈ 3 µm (half an arc node
/// spacing) over the arc and ≈ 0.15 mm over the mating flank in it (yuan2025: two sub-steps per
/// internal step at 32 steps per mesh).
pub const SUB_STEP: f64 = 0.25e-3;

/// Book the motions of the contact points on the zones (each zone sees the points that reach it).
pub fn book_all(
    zones: &mut [EdgeZone],
    surfaces: &mut Surfaces,
    pinion_nodes: &mut LatestFields<'_>,
    wheel_nodes: &mut LatestFields<'_>,
    motions: impl Iterator<Item = PointMotion>,
    st: &EdgeStep,
) -> (bool, u64) {
    let ranges: Vec<(f64, f64)> = zones.iter().map(|z| z.range()).collect();
    let mut reached = false;
    let mut crossings = 0;
    for m in motions {
        let (lo, hi) = (m.g[0].min(m.g[1]), m.g[0].max(m.g[1]));
        for (z, &(zlo, zhi)) in zones.iter_mut().zip(&ranges) {
            if hi < zlo || lo > zhi {
                continue;
            }
            let (r, c) = if z.gear == 0 {
                z.book(
                    &mut surfaces.pinion,
                    &mut surfaces.wheel,
                    wheel_nodes,
                    &m,
                    st,
                )
            } else {
                z.book(
                    &mut surfaces.wheel,
                    &mut surfaces.pinion,
                    pinion_nodes,
                    &m,
                    st,
                )
            };
            reached |= r;
            crossings += c;
        }
    }
    (reached, crossings)
}
