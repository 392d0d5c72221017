//! Loaded tooth contact analysis by the slice method, Eqs. (1)–(3):
//! λ_G F + u_L(F) + ε − ξ·I − d = 0,  H F = P,  F_i > 0 ⇒ d_i = 0,  F_i = 0 ⇒ d_i > 0.
//!
//! Contact points: the contact line of every tooth-pair slot crossing every slice, kept where it
//! lies on the active profile of both gears (A ≤ g ≤ E). λ_G is block diagonal over tooth pairs;
//! each block is the sum of the pinion and wheel tooth flexibility matrices over the slices of that
//! pair (full matrices: Pasternak coupling between slices, see `compliance`). Teeth of different
//! pairs are not coupled (body/rim coupling between adjacent teeth is neglected).
//! The nonlinear contact term u_L is Weber–Banaschek (load-dependent).
//! Solver: active-set iteration on the complementarity conditions with a Newton loop for u_L,
//! each Newton step solving the block system by a small dense Cholesky kernel and eliminating ξ
//! with the load balance (Schur complement on the single unknown ξ), so Σ F = P holds to rounding
//! (Σ c·F = P with the lever factors c of contacts off the line of action, see `position`).

use crate::compliance::{
    ComplianceTable, SliceCoupling, slice_coupling, tooth_flexibility_coupled,
};
use crate::contact::{
    contact_modulus, equivalent_radius, half_width, max_pressure, weber_banaschek_constants,
    weber_banaschek_logs,
};
use crate::edge::{EdgeTable, arc_turn, blended_radius};
use crate::geometry::PairGeometry;
use crate::params::Params;
use crate::surface::{Gear, Surfaces, slice_positions};
use std::cell::Cell;
use std::fmt;
use std::sync::{Arc, OnceLock};

/// LTCA failure (no contact, no convergence).
#[derive(Clone, Debug, PartialEq)]
pub struct LtcaError(pub String);

impl fmt::Display for LtcaError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "LTCA: {}", self.0)
    }
}
impl std::error::Error for LtcaError {}

/// One contact point of an engagement position.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactPoint {
    pub pair: usize,
    pub slice: usize,
    /// LoA position g [m] and face position z [m].
    pub g: f64,
    pub face: f64,
    /// Load [N].
    pub load: f64,
    /// Initial clearance ε [m].
    pub clearance: f64,
    /// Residual clearance d after loading [m].
    pub residual: f64,
    /// Hertz maximum pressure [Pa] and half-width [m].
    pub stress: f64,
    pub half_width: f64,
    /// Effective face length carrying the load [m] (slice width, or the part of it inside the
    /// zone for a contact line entering/leaving a sharp-edged zone): line load w = F·cos β_b/length.
    /// Stored in the tables so that wear and every stress output use the LTCA's line load.
    pub length: f64,
    /// Equivalent normal radius of curvature used by Hertz [m] (involute–involute, or the tip edge
    /// arc against the mating involute for contacts on a rounded tip edge).
    pub radius: f64,
    /// Lever factor c in the approach and the torque balance Σ c·F = P (1 except for a pinion tip
    /// edge against the wheel flank after E, see `edge`).
    pub lever: f64,
    /// Lever factor c₂ of the point in the wheel torque, T₂ = r_b2·Σ c₂·F (h₂/r_b2 for a wheel tip
    /// edge against the pinion flank before A, else 1; see `edge`).
    pub wheel_lever: f64,
}

/// Solution at one engagement position.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    pub points: Vec<ContactPoint>,
    /// Loaded transmission error ξ [m] (normal approach).
    pub te: f64,
    /// Newton iterations in total.
    pub iterations: usize,
}

impl Solution {
    /// Load carried by each tooth-pair slot.
    pub fn pair_loads(&self, pairs: usize) -> Vec<f64> {
        let mut v = vec![0.0; pairs];
        for p in &self.points {
            v[p.pair] += p.load;
        }
        v
    }
}

/// Geometry of the contact points at one engagement position (independent of the load).
#[derive(Clone, Debug)]
pub struct Position {
    pub phase: f64,
    pair: Vec<usize>,
    slice: Vec<usize>,
    g: Vec<f64>,
    clearance: Vec<f64>,
    /// Half thickness of pinion and wheel teeth at the point (Weber–Banaschek).
    h1: Vec<f64>,
    h2: Vec<f64>,
    /// Equivalent normal radius of curvature (wear-reduced, Eq. 16).
    radius: Vec<f64>,
    /// Length of face (slice width × fraction of the slice's contact line inside the active zone):
    /// a contact line entering or leaving the zone carries load on a growing/shrinking part of
    /// its slice, which keeps loads continuous in the mesh phase.
    width: Vec<f64>,
    /// Lever factor c of the point in the approach (gap closes by c·ξ) and the torque balance
    /// (Σ c·F = P): 1 on the line of action and for contacts on the pinion flank; h₁/r_b1 for a
    /// pinion tip edge against the wheel flank (see `edge`).
    lever: Vec<f64>,
    /// Lever factor of the point in the wheel torque (h₂/r_b2 for a wheel tip edge against the
    /// pinion flank, else 1; see `edge`).
    wheel_lever: Vec<f64>,
    /// Blocks: (start, len, flexibility len×len row-major).
    blocks: Vec<(usize, usize, Vec<f64>)>,
    /// Per point, for the contact term: dw/dF = cos β_b/length, 4R/(πE*) (a² = that·w, Hertz),
    /// ln 2h₁ and ln 2h₂ (Weber–Banaschek).
    dwdf: Vec<f64>,
    hertz: Vec<f64>,
    ln_2h1: Vec<f64>,
    ln_2h2: Vec<f64>,
}

impl Position {
    /// λ_ii: the diagonal entry of the flexibility of point i.
    fn self_flexibility(&self, i: usize) -> f64 {
        let (start, m, blk) = self
            .blocks
            .iter()
            .find(|(s, m, _)| i >= *s && i < s + m)
            .expect("every point lies in a block");
        let k = i - start;
        blk[k * m + k]
    }

    pub fn len(&self) -> usize {
        self.g.len()
    }
    pub fn is_empty(&self) -> bool {
        self.g.is_empty()
    }
}

/// Fraction of each of `n` slices of the face [0, b] inside [c, b − c] (face-end chamfers of width c).
pub fn face_fractions(face_width: f64, n: usize, chamfer: f64) -> Vec<f64> {
    let dz = face_width / n as f64;
    if chamfer <= 0.0 {
        return vec![1.0; n];
    }
    (0..n)
        .map(|k| {
            let (lo, hi) = (k as f64 * dz, (k + 1) as f64 * dz);
            ((hi.min(face_width - chamfer) - lo.max(chamfer)) / dz).clamp(0.0, 1.0)
        })
        .collect()
}

/// The parts of the LTCA model that depend on the parameters and the geometry only, not on the
/// surfaces (wear) or the design torque: tooth compliance tables, slice coupling, edge-contact
/// tables. Built once and shared (`Arc`) by every table build of a simulation (surface updates,
/// lagged builds), which gives the same model bit for bit as building it again.
#[derive(Clone, Debug)]
pub struct LtcaModel {
    pinion: ComplianceTable,
    wheel: ComplianceTable,
    faces: Vec<f64>,
    /// Fraction of each slice's width outside the face-end chamfers (45°, their gap is far beyond
    /// any deflection: the chamfered face carries no load).
    face_fraction: Vec<f64>,
    dz: f64,
    /// Slice coupling of the pinion's and the wheel's teeth (their acute face ends differ).
    coupling: [SliceCoupling; 2],
    e_star: f64,
    /// Edge contacts of the pinion [0] and wheel [1] edges tabulated over their zones.
    edge_tables: [EdgeTable; 2],
    /// cos β_b (line load w = F·cos β_b/length), computed once.
    cos_bb: f64,
    /// Weber–Banaschek constants (c, κ), computed once.
    wb: (f64, f64),
    /// Turning angle and arc length of the pinion's and the wheel's tip edge arcs.
    arc_extent: [(f64, f64); 2],
    /// Flexibility blocks λ_G of the table positions i/N (N = `mesh_positions`), one per loaded
    /// tooth pair: they depend on the geometry only (tooth compliances along the contact lines,
    /// slice coupling), so each is computed by the first table build that needs it and reused by
    /// every later build with this model (the same values bit for bit).
    flex_blocks: Vec<OnceLock<Vec<FlexBlock>>>,
}

/// A cached flexibility block: its lower triangle row by row when the block is exactly symmetric
/// (half the memory), else the whole m×m block.
#[derive(Clone, Debug)]
struct FlexBlock {
    m: usize,
    packed: bool,
    v: Vec<f64>,
}

impl FlexBlock {
    fn new(block: &[f64], m: usize) -> FlexBlock {
        let symmetric = (0..m).all(|i| (0..i).all(|j| block[i * m + j] == block[j * m + i]));
        if symmetric {
            let mut v = Vec::with_capacity(m * (m + 1) / 2);
            for i in 0..m {
                v.extend_from_slice(&block[i * m..i * m + i + 1]);
            }
            FlexBlock { m, packed: true, v }
        } else {
            FlexBlock {
                m,
                packed: false,
                v: block.to_vec(),
            }
        }
    }

    /// The m×m block, the same values bit for bit as the block it was made from.
    fn block(&self) -> Vec<f64> {
        if !self.packed {
            return self.v.clone();
        }
        let m = self.m;
        let mut b = vec![0.0; m * m];
        let mut k = 0;
        for i in 0..m {
            for j in 0..=i {
                b[i * m + j] = self.v[k];
                b[j * m + i] = self.v[k];
                k += 1;
            }
        }
        b
    }
}

impl LtcaModel {
    /// The surface-independent part of the model for `params` and `geo` (`input_torque` is not
    /// used).
    pub fn new(params: &Params, geo: &PairGeometry) -> LtcaModel {
        let n = params.n_face as usize;
        // edge zones on the LoA, widened by a slice's LoA half-extent (segment sampling)
        let (zs, ze) = geo.candidates();
        let reach = 0.5 * geo.face_width / n as f64 * geo.contact_line_slope() + 1e-4;
        let edge_tables = [
            EdgeTable::new(
                &geo.edge,
                0,
                geo.contact_end_involute() - reach,
                ze + reach,
                1024,
            ),
            EdgeTable::new(
                &geo.edge,
                1,
                zs - reach,
                geo.contact_start_involute() + reach,
                1024,
            ),
        ];
        LtcaModel {
            pinion: ComplianceTable::new(&geo.pinion, geo, params, 96),
            wheel: ComplianceTable::new(&geo.wheel, geo, params, 96),
            faces: slice_positions(geo.face_width, n),
            face_fraction: face_fractions(
                geo.face_width,
                n,
                params
                    .pinion
                    .face_edge_chamfer
                    .max(params.wheel.face_edge_chamfer),
            ),
            dz: geo.face_width / n as f64,
            coupling: [
                slice_coupling(params, Gear::Pinion),
                slice_coupling(params, Gear::Wheel),
            ],
            e_star: contact_modulus(params.young_modulus, params.poisson_ratio),
            edge_tables,
            cos_bb: geo.base_helix_angle.cos(),

            wb: weber_banaschek_constants(params.young_modulus, params.poisson_ratio),
            arc_extent: [geo.edge.arc_extent(0), geo.edge.arc_extent(1)],
            flex_blocks: (0..params.mesh_positions)
                .map(|_| OnceLock::new())
                .collect(),
        }
    }

    /// An empty flexibility cache (after the compliances changed).
    fn clear_flex_cache(&mut self) {
        self.flex_blocks = (0..self.flex_blocks.len())
            .map(|_| OnceLock::new())
            .collect();
    }
}

/// Prepared LTCA model for one surface state.
pub struct Ltca<'a> {
    pub params: &'a Params,
    pub geo: &'a PairGeometry,
    pub surfaces: &'a Surfaces,
    /// The surface-independent part (shared between builds).
    m: Arc<LtcaModel>,
    /// Nominal line load P_nom·cos β_b/b [N/m] (sets the contact width of edge contacts).
    w_nominal: f64,
}

impl<'a> Ltca<'a> {
    pub fn new(
        params: &'a Params,
        geo: &'a PairGeometry,
        surfaces: &'a Surfaces,
    ) -> Result<Self, LtcaError> {
        Ltca::with_model(params, geo, surfaces, Arc::new(LtcaModel::new(params, geo)))
    }

    /// The model with a prepared surface-independent part (`LtcaModel::new(params, geo)`, e.g.
    /// kept from an earlier build of the same simulation).
    pub fn with_model(
        params: &'a Params,
        geo: &'a PairGeometry,
        surfaces: &'a Surfaces,
        model: Arc<LtcaModel>,
    ) -> Result<Self, LtcaError> {
        Ok(Ltca {
            params,
            geo,
            surfaces,
            m: model,
            w_nominal: geo.mesh_force_from_torque(params.input_torque) * geo.base_helix_angle.cos()
                / geo.face_width,
        })
    }

    /// The same model with the pinion and wheel tooth compliances (bending + shear + axial +
    /// foundation, not the contact term) multiplied by the given factors (FE-level comparison,
    /// tests/mesh_stiffness_fe.rs).
    pub fn with_tooth_compliance_factors(mut self, pinion: f64, wheel: f64) -> Self {
        let m = Arc::make_mut(&mut self.m);
        m.pinion = m.pinion.clone().scaled(pinion);
        m.wheel = m.wheel.clone().scaled(wheel);
        m.clear_flex_cache();
        self
    }

    /// Contact points and flexibility blocks at mesh phase `phase` ∈ [0, 1).
    ///
    /// Candidates: every slice of every slot whose contact line lies in the candidate zone
    /// (`PairGeometry::candidates`: A..E for sharp tip edges, extended before A / after E for
    /// rounded ones). Where a gear's LoA roll exceeds its edge arc start ρ_c the contact is the
    /// rounded tip edge against the mating involute, off the line of action (`edge`): clearance =
    /// the exact transverse gap × cos β_b plus both flank deviations (mating flank at the contact
    /// roll, edge gear at ρ_c), Hertz radius from the edge radius and the mating flank's radius,
    /// lever factor for the approach and the torque balance. The edge contact is a line contact
    /// along the tip edge (the slice's contact length), with the arc's own curvature: its Hertz
    /// width (≈ 0.1 mm at r_e = 0.5 mm) is far below the slice length, so the line formula holds.
    /// Compliances there are taken at the nearest point of the active profile (A or E).
    /// Face-end chamfers shorten the end slices' contact length to the unchamfered face.
    pub fn position(&self, phase: f64) -> Position {
        self.position_with(phase, None)
    }

    /// [`Ltca::position`] at table position i of n (phase i/n), its flexibility blocks taken from
    /// the model's cache when n is the model's `mesh_positions` (the same position bit for bit).
    pub fn table_position(&self, i: usize, n: usize) -> Position {
        let phase = i as f64 / n as f64;
        match self.m.flex_blocks.get(i) {
            Some(slot) if n == self.m.flex_blocks.len() => self.position_with(phase, Some(slot)),
            _ => self.position_with(phase, None),
        }
    }

    fn position_with(&self, phase: f64, cache: Option<&OnceLock<Vec<FlexBlock>>>) -> Position {
        let cached = cache.and_then(|c| c.get());
        let mut computed: Vec<FlexBlock> = Vec::new();
        let geo = self.geo;
        let n = self.m.faces.len();
        let (a, e) = (geo.contact_start, geo.contact_end);
        let (zs, ze) = geo.candidates();
        let tol = 1e-12;
        let l_loa = geo.line_of_action_length;
        let mut pos = Position {
            phase,
            pair: vec![],
            slice: vec![],
            g: vec![],
            clearance: vec![],
            h1: vec![],
            h2: vec![],
            radius: vec![],
            width: vec![],
            lever: vec![],
            wheel_lever: vec![],
            blocks: vec![],
            dwdf: vec![],
            hertz: vec![],
            ln_2h1: vec![],
            ln_2h2: vec![],
        };
        let mut c1 = vec![0.0; n];
        let mut c2 = vec![0.0; n];
        let (mut t1, mut t2) = (vec![0.0; n], vec![0.0; n]);
        let mut l1 = vec![0.0; n * n];
        let mut l2 = vec![0.0; n * n];
        // half the LoA extent of a contact line within one slice
        let half_span = 0.5 * self.m.dz * geo.contact_line_slope();
        for p in 0..geo.pair_slots() {
            let gs: Vec<f64> = self
                .m
                .faces
                .iter()
                .map(|&z| geo.contact_position(phase, p, z))
                .collect();
            // fraction of each slice's contact line inside the candidate zone and the middle of
            // that part
            let part: Vec<(f64, f64)> = gs
                .iter()
                .map(|&g| {
                    if half_span <= 0.0 {
                        if g >= zs - tol && g <= ze + tol {
                            (1.0, g.clamp(zs, ze))
                        } else {
                            (0.0, g)
                        }
                    } else {
                        let lo = (g - half_span).max(zs);
                        let hi = (g + half_span).min(ze);
                        if hi > lo {
                            ((hi - lo) / (2.0 * half_span), 0.5 * (lo + hi))
                        } else {
                            (0.0, g)
                        }
                    }
                })
                .collect();
            let active: Vec<usize> = (0..n)
                .filter(|&k| part[k].0 > 1e-3 && self.m.face_fraction[k] > 0.0)
                .collect();
            if active.is_empty() {
                continue;
            }
            let start = pos.g.len();
            let m = active.len();
            let block = match cached {
                Some(blocks) => blocks[pos.blocks.len()].block(),
                None => {
                    // local slice compliances along the whole tooth (clamped to the active
                    // profile outside it)
                    for k in 0..n {
                        let g = gs[k].clamp(a, e);
                        let (r1, r2) = (geo.pinion_roll(g), geo.wheel_roll(g));
                        c1[k] = self.m.pinion.per_width(r1) / self.m.dz;
                        c2[k] = self.m.wheel.per_width(r2) / self.m.dz;
                        // chordal tooth thickness at the load point (bending length of the coupling)
                        t1[k] = 2.0 * self.m.pinion.half_thickness(r1);
                        t2[k] = 2.0 * self.m.wheel.half_thickness(r2);
                    }
                    tooth_flexibility_coupled(&c1, &t1, self.m.dz, &self.m.coupling[0], &mut l1);
                    tooth_flexibility_coupled(&c2, &t2, self.m.dz, &self.m.coupling[1], &mut l2);
                    let mut block = vec![0.0; m * m];
                    for (ii, &ki) in active.iter().enumerate() {
                        for (jj, &kj) in active.iter().enumerate() {
                            block[ii * m + jj] = l1[ki * n + kj] + l2[ki * n + kj];
                        }
                    }
                    if cache.is_some() {
                        computed.push(FlexBlock::new(&block, m));
                    }
                    block
                }
            };
            for &ki in &active {
                let (frac, g) = part[ki];
                // reach of the edge influence beyond the junctions A', E' along the LoA: the
                // curvature blending extends a contact half-width (≈ 0.04 m_n) in arc length there
                let margin = 0.3 * geo.normal_module;
                let (ja, je) = (geo.contact_start_involute(), geo.contact_end_involute());
                let near_edge =
                    g - frac * half_span < ja + margin || g + frac * half_span > je - margin;
                let (r1, r2, clearance, lever, rad, wheel_lever) = if half_span > 0.0 && near_edge {
                    // the slice's contact line reaches onto a rounded edge: the gap varies along
                    // it, so average the contact geometry over 5 points of the segment (gap,
                    // lever, curvature; rolls of the middle point) — slice-count convergence
                    let mut acc = (0.0, 0.0, 0.0, 0.0);
                    for j in 0..5 {
                        let gj = g + (j as f64 - 2.0) * 0.4 * frac * half_span;
                        let (_, _, c, l, r, l2) = self.contact_geometry(gj, ki);
                        acc = (
                            acc.0 + c / 5.0,
                            acc.1 + l / 5.0,
                            acc.2 + 1.0 / (5.0 * r),
                            acc.3 + l2 / 5.0,
                        );
                    }
                    let (r1, r2, _, _, _, _) = self.contact_geometry(g, ki);
                    (r1, r2, acc.0, acc.1, 1.0 / acc.2, acc.3)
                } else {
                    self.contact_geometry(g, ki)
                };
                let (r1c, r2c) = (r1.clamp(a, e), r2.clamp(l_loa - e, l_loa - a));
                pos.pair.push(p);
                pos.slice.push(ki);
                pos.g.push(g);
                pos.clearance.push(clearance);
                pos.h1.push(self.m.pinion.half_thickness(r1c));
                pos.h2.push(self.m.wheel.half_thickness(r2c));
                pos.radius.push(rad);
                pos.width.push(self.m.dz * frac * self.m.face_fraction[ki]);
                pos.lever.push(lever);
                pos.wheel_lever.push(wheel_lever);
            }
            pos.blocks.push((start, m, block));
        }
        for i in 0..pos.len() {
            pos.dwdf.push(self.m.cos_bb / pos.width[i]);
            pos.hertz
                .push(4.0 * pos.radius[i] / (std::f64::consts::PI * self.m.e_star));
            pos.ln_2h1.push((2.0 * pos.h1[i]).ln());
            pos.ln_2h2.push((2.0 * pos.h2[i]).ln());
        }
        if let (Some(c), None) = (cache, cached) {
            // another thread may have filled the slot meanwhile: the same blocks
            let _ = c.set(computed);
        }
        pos
    }

    /// Contact geometry at LoA position g, slice k: flank rolls (r₁, r₂) at the contact, initial
    /// clearance ε, lever factor and equivalent normal Hertz radius. On the involutes, or on a
    /// rounded tip edge (wheel edge near A, pinion edge near E) against the mating involute.
    fn contact_geometry(&self, g: f64, ki: usize) -> (f64, f64, f64, f64, f64, f64) {
        let geo = self.geo;
        let cb = geo.base_helix_angle.cos();
        let edge = self.m.edge_tables[1]
            .at(&geo.edge, g)
            .map(|c| (1usize, c))
            .or_else(|| self.m.edge_tables[0].at(&geo.edge, g).map(|c| (0usize, c)));
        match edge {
            None => {
                let (r1, r2) = (geo.pinion_roll(g), geo.wheel_roll(g));
                // Eq. (12)/(16): radii of curvature reduced by the applied wear
                let w1 = self.surfaces.pinion.applied_wear_at(r1, ki);
                let w2 = self.surfaces.wheel.applied_wear_at(r2, ki);
                let (mut n1, mut n2) = (((r1 - w1) / cb).max(1e-6), ((r2 - w2) / cb).max(1e-6));
                // an involute contact within a contact width of a rounded edge's junction sees part
                // of the arc's curvature (signed arc length s < 0 before the junction, involute arc
                // length ρ²/(2r_b)), continuous with the edge contact beyond it
                // (a sharp edge: its corner, the limit of small radii)
                for (gear, rho) in [(0usize, r1), (1usize, r2)] {
                    let e = &geo.edge;
                    let rb = e.base_radius[gear];
                    let sj = -(e.arc_roll[gear].powi(2) - rho * rho) / (2.0 * rb);
                    let (own, mate) = if gear == 0 { (n1, n2) } else { (n2, n1) };
                    let r = self.edge_blend(gear, sj, own, 0.0, mate);
                    if gear == 0 { n1 = r } else { n2 = r }
                }
                (
                    r1,
                    r2,
                    self.surfaces.clearance(geo, g, ki),
                    1.0,
                    equivalent_radius(n1, n2),
                    1.0,
                )
            }
            Some((gear, c)) => {
                let rc = geo.edge.arc_roll[gear];
                let (r1, r2) = if gear == 1 {
                    (c.mate_roll, rc)
                } else {
                    (rc, c.mate_roll)
                };
                let dev = self.surfaces.pinion.deviation_at(r1, ki)
                    + self.surfaces.wheel.deviation_at(r2, ki);
                let (mate_wear, own) = if gear == 1 {
                    (
                        self.surfaces.pinion.applied_wear_at(r1, ki),
                        &self.surfaces.wheel,
                    )
                } else {
                    (
                        self.surfaces.wheel.applied_wear_at(r2, ki),
                        &self.surfaces.pinion,
                    )
                };
                // wear of the edge arc at the contact opens the gap by its depth (first order:
                // the gap is the minimum distance over the arc, so a small normal offset of the
                // arc moves it by the offset at the minimum)
                let arc_wear = own.arc_applied_wear_at(c.arc_length, ki);
                // normal-plane radii as for the involutes (transverse radius / cos β_b)
                let r_mate = ((c.mate_roll - mate_wear) / cb).max(1e-6);
                let r_own = self.edge_blend(gear, c.arc_length, rc / cb, arc_wear, r_mate);
                (
                    r1,
                    r2,
                    c.gap * cb + dev + arc_wear,
                    c.lever,
                    equivalent_radius(r_own, r_mate),
                    c.wheel_lever,
                )
            }
        }
    }

    /// Normal radius of gear `gear`'s profile at signed arc length s from its involute–arc
    /// junction at the nominal line load (`edge::blended_radius`), its arc worn by `arc_wear`.
    fn edge_blend(&self, gear: usize, s: f64, r_inv: f64, arc_wear: f64, r_mate: f64) -> f64 {
        let (psi, s_end) = self.m.arc_extent[gear];
        let turn = arc_turn(
            self.geo.edge.edge_radius[gear],
            arc_wear,
            s_end,
            psi,
            self.m.cos_bb,
        );
        blended_radius(s, r_inv, s_end, turn, r_mate, self.w_nominal, self.m.e_star)
    }

    /// Line load w [N/m] of a point load F on face length `width`: the contact line there is
    /// width/cos β_b long.
    #[inline]
    fn line_load(&self, f: f64, width: f64) -> f64 {
        f * self.m.cos_bb / width
    }

    /// Contact approach u_L and its derivative with respect to the point load F.
    #[inline(always)]
    fn contact_term(&self, pos: &Position, i: usize, f: f64, f_floor: f64) -> (f64, f64) {
        let dwdf = pos.dwdf[i];
        let ff = f.max(f_floor);
        let w = ff * dwdf;
        // Hertz half-width a = sqrt(4wR/(πE*)): ln(2h/a) = ln 2h − ½·ln(4wR/(πE*)), one
        // logarithm for both bodies
        let ln_a = 0.5 * (pos.hertz[i] * w).ln();
        let (c, kappa) = self.m.wb;
        let (u, du) = weber_banaschek_logs(w, pos.ln_2h1[i] - ln_a, pos.ln_2h2[i] - ln_a, c, kappa);
        let dudf = du * dwdf;
        if f >= f_floor {
            (u, dudf)
        } else {
            (u + dudf * (f - f_floor), dudf)
        }
    }

    /// Solve Eqs. (1)–(3) at mesh phase `phase` ∈ [0,1) for mesh force `force` [N].
    pub fn solve(&self, phase: f64, force: f64) -> Result<Solution, LtcaError> {
        let pos = self.position(phase);
        self.solve_at(&pos, force)
    }

    /// Solve at a prepared position.
    pub fn solve_at(&self, pos: &Position, force: f64) -> Result<Solution, LtcaError> {
        self.solve_from(pos, force, None)
    }

    /// Solve at a prepared position starting from a solution at the same position for another
    /// force (its loaded set and loads scaled to `force`): the table build steps through the load
    /// levels this way. Same solution as a cold start (the complementarity problem has one).
    pub fn solve_from(
        &self,
        pos: &Position,
        force: f64,
        start: Option<&Solution>,
    ) -> Result<Solution, LtcaError> {
        self.solve_predicted(pos, force, start, None)
    }

    /// [`Ltca::solve_from`] starting from the linear extrapolation in force of two solutions at
    /// the same position (`start` at force P_b, `older` at P_a ≠ P_b; the forces are their
    /// Σ c·F): F⁰ = F_b + (P − P_b)/(P_b − P_a)·(F_b − F_a), points predicted in tension left
    /// unloaded, scaled to Σ c·F⁰ = P. The table build steps through its equally spaced load
    /// levels this way. Same solution as a cold start (within the Newton tolerance).
    pub fn solve_predicted(
        &self,
        pos: &Position,
        force: f64,
        start: Option<&Solution>,
        older: Option<&Solution>,
    ) -> Result<Solution, LtcaError> {
        if !(force > 0.0 && force.is_finite()) {
            return Err(LtcaError(format!(
                "mesh force must be > 0 and finite, got {force}"
            )));
        }
        let n = pos.len();
        if n == 0 {
            return Err(LtcaError(format!(
                "no contact point at phase {}",
                pos.phase
            )));
        }
        let f_floor = 1e-9 * force / n as f64;
        let mut active = vec![true; n];
        let mut f = vec![0.0; n];
        let total = |s: &Solution| s.points.iter().map(|c| c.lever * c.load).sum::<f64>();
        match (start, older) {
            (Some(b), Some(a))
                if b.points.len() == n
                    && a.points.len() == n
                    && (total(b) - total(a)).abs() > 1e-6 * force =>
            {
                let (pb, pa) = (total(b), total(a));
                let t = (force - pb) / (pb - pa);
                let mut sum = 0.0;
                // extrapolate the signed gap s = d − λ_ii·F (the residual gap d of an unloaded
                // point, −λ_ii·F of a loaded one): linear in the force across a point's entry
                // into contact, where its load has a kink; a point starts loaded with F = −s/λ_ii
                // where s < 0 (for a point loaded at both forces: the linear extrapolation of F)
                for (i, (cb, ca)) in b.points.iter().zip(&a.points).enumerate() {
                    let lam = pos.self_flexibility(i);
                    let signed = |c: &ContactPoint| {
                        if c.load > 0.0 {
                            -lam * c.load
                        } else {
                            c.residual
                        }
                    };
                    let s_pred = signed(cb) + t * (signed(cb) - signed(ca));
                    active[i] = s_pred < 0.0;
                    if active[i] {
                        f[i] = if cb.load > 0.0 && ca.load > 0.0 {
                            cb.load + t * (cb.load - ca.load)
                        } else {
                            (-s_pred / lam).max(f_floor)
                        };
                        sum += cb.lever * f[i];
                    }
                }
                if sum > 0.0 {
                    f.iter_mut().for_each(|v| *v *= force / sum);
                } else {
                    return self.solve_predicted(pos, force, start, None);
                }
            }
            (Some(s), _) if s.points.len() == n && s.points.iter().any(|c| c.load > 0.0) => {
                // loaded points: their loads scaled to the force; unloaded ones: the residual
                // gap extrapolated linearly from the unloaded mesh (gap ε − c·ξ₀ at first
                // contact ξ₀ = min ε/c), loaded as above where it closes
                let pb: f64 = total(s);
                let t = (force - pb) / pb;
                let xi0 = (0..n)
                    .map(|i| pos.clearance[i] / pos.lever[i])
                    .fold(f64::INFINITY, f64::min);
                let mut sum = 0.0;
                for (i, c) in s.points.iter().enumerate() {
                    if c.load > 0.0 {
                        active[i] = true;
                        f[i] = c.load;
                    } else {
                        let r0 = pos.clearance[i] - pos.lever[i] * xi0;
                        let s_pred = c.residual + t * (c.residual - r0);
                        active[i] = s_pred < 0.0;
                        if active[i] {
                            f[i] = (-s_pred / pos.self_flexibility(i) / (1.0 + t)).max(f_floor);
                        }
                    }
                    if active[i] {
                        sum += c.lever * f[i];
                    }
                }
                f.iter_mut().for_each(|v| *v *= force / sum);
            }
            _ => {
                // start: points whose clearance is within the expected approach of the first
                // contact carry the load; the approach estimated from the mesh stiffness of
                // ISO 6336-1 (c_γα = c′·(0.75 ε_α + 0.25), c′ ≈ 14 N/(mm·µm) for solid steel
                // gears; an estimate for the start only: the active-set iteration corrects it)
                let eps_min = pos.clearance.iter().cloned().fold(f64::INFINITY, f64::min);
                let c_gamma = 14e9 * (0.75 * self.geo.transverse_contact_ratio + 0.25);
                let reach = (force / (c_gamma * self.geo.face_width)).min(50e-6);
                for i in 0..n {
                    active[i] = pos.clearance[i] <= eps_min + reach;
                }
                let n_act = active.iter().filter(|a| **a).count() as f64;
                for i in 0..n {
                    if active[i] {
                        f[i] = force / n_act;
                    }
                }
            }
        }
        let mut xi;
        let mut iterations = 0usize;
        let tol_d = 1e-12 + 1e-9 * 1e-6;
        let mut lam_f = vec![0.0; n];
        for _outer in 0..200 {
            xi = self.newton(pos, force, &active, &mut f, f_floor, &mut iterations)?;
            // remove points in tension
            let mut changed = false;
            for i in 0..n {
                if active[i] && f[i] < 0.0 {
                    active[i] = false;
                    f[i] = 0.0;
                    changed = true;
                }
            }
            if changed {
                continue;
            }
            // add the most penetrating unloaded point(s)
            self.flex_times(pos, &f, &mut lam_f);
            let mut worst = 0.0;
            let mut add = Vec::new();
            for i in 0..n {
                if !active[i] {
                    let d = lam_f[i] + pos.clearance[i] - pos.lever[i] * xi;
                    if d < -tol_d {
                        add.push(i);
                        if d < worst {
                            worst = d;
                        }
                    }
                }
            }
            if add.is_empty() {
                return Ok(self.finish(pos, &f, xi, iterations, &lam_f, f_floor));
            }
            for i in add {
                active[i] = true;
                f[i] = f_floor;
            }
        }
        Err(LtcaError(format!(
            "active-set iteration did not converge at phase {} (force {force} N)",
            pos.phase
        )))
    }

    /// y = λ_G F (block diagonal).
    fn flex_times(&self, pos: &Position, f: &[f64], y: &mut [f64]) {
        for (start, m, blk) in &pos.blocks {
            for ii in 0..*m {
                let mut s = 0.0;
                for jj in 0..*m {
                    s += blk[ii * m + jj] * f[start + jj];
                }
                y[start + ii] = s;
            }
        }
    }

    /// Newton iteration on the active set; returns ξ. Inactive loads stay 0. The small dense
    /// block systems (about 14 loaded points) are factorized by [`cholesky_small`] in buffers
    /// allocated once per call (faer's general factorization costs several times more there).
    fn newton(
        &self,
        pos: &Position,
        force: f64,
        active: &[bool],
        f: &mut [f64],
        f_floor: f64,
        iterations: &mut usize,
    ) -> Result<f64, LtcaError> {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx") {
            return NEWTON_SCRATCH.with(|cell| {
                let mut s = cell.take();
                // SAFETY: the CPU supports AVX (checked above)
                let r =
                    unsafe { self.newton_avx(pos, force, active, f, f_floor, iterations, &mut s) };
                cell.set(s);
                r
            });
        }
        NEWTON_SCRATCH.with(|cell| {
            let mut s = cell.take();
            let r = self.newton_impl::<false>(pos, force, active, f, f_floor, iterations, &mut s);
            cell.set(s);
            r
        })
    }

    /// [`Ltca::newton`] compiled for AVX, its Cholesky kernel's dot products in 256-bit registers
    /// ([`dot_avx`], [`dot2_avx`]: the four partial sums in one register). The same operations in
    /// the same order (AVX adds no fused multiply-add, floating-point sums are not reassociated):
    /// the same values bit for bit as the baseline x86-64 code, `tests` in `kernel_tests`.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    #[allow(clippy::too_many_arguments)] // newton's arguments and its work buffers
    unsafe fn newton_avx(
        &self,
        pos: &Position,
        force: f64,
        active: &[bool],
        f: &mut [f64],
        f_floor: f64,
        iterations: &mut usize,
        scratch: &mut NewtonScratch,
    ) -> Result<f64, LtcaError> {
        self.newton_impl::<true>(pos, force, active, f, f_floor, iterations, scratch)
    }

    /// The Newton loop; `AVX`: the Cholesky kernel uses the AVX dot products (only where the
    /// caller is compiled for AVX, i.e. from [`Ltca::newton_avx`]).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)] // newton's arguments and its work buffers
    fn newton_impl<const AVX: bool>(
        &self,
        pos: &Position,
        force: f64,
        active: &[bool],
        f: &mut [f64],
        f_floor: f64,
        iterations: &mut usize,
        scratch: &mut NewtonScratch,
    ) -> Result<f64, LtcaError> {
        let mut xi = 0.0;
        // the active points of every block and their dense flexibility sub-block, gathered once
        // (the active set is fixed during the Newton loop): (block start, first index into
        // `idx`, count, offset into `sub`)
        let NewtonScratch {
            idx,
            groups,
            sub,
            x1: x1_act,
            xr: xr_act,
            jac,
            rhs,
            fa,
        } = scratch;
        idx.clear();
        groups.clear();
        sub.clear();
        let mut na_max = 0;
        for (start, m, blk) in &pos.blocks {
            let first = idx.len();
            idx.extend((0..*m).filter(|&j| active[start + j]));
            let na = idx.len() - first;
            if na == 0 {
                continue;
            }
            let off = sub.len();
            for &ii in &idx[first..] {
                let row = &blk[ii * m..(ii + 1) * m];
                sub.extend(idx[first..].iter().map(|&jj| row[jj]));
            }
            groups.push((*start, first, na, off));
            na_max = na_max.max(na);
        }
        // J⁻¹c and J⁻¹r of the active points, in the order of `idx` (the points' loads are
        // updated through `idx`: no pass over the inactive points per iteration)
        // (grown, never cleared: every entry is written before it is read in each iteration)
        grow(x1_act, idx.len(), 0.0);
        grow(xr_act, idx.len(), 0.0);
        grow(jac, na_max * na_max, 0.0);
        grow(rhs, na_max, [0.0; 2]);
        grow(fa, na_max, 0.0);
        let mut dmax_prev = f64::INFINITY;
        for it in 0..100 {
            *iterations += 1;
            let mut s1 = 0.0;
            let mut sr = 0.0;
            let mut sum_f = 0.0;
            for &(start, first, na, off) in groups.iter() {
                let ids = &idx[first..first + na];
                let sb = &sub[off..off + na * na];
                let jac = &mut jac[..na * na];
                let rhs = &mut rhs[..na];
                let fa = &mut fa[..na];
                for (v, &jj) in fa.iter_mut().zip(ids) {
                    *v = f[start + jj];
                }
                // the factorization reads (and overwrites) the lower triangle only
                jac.copy_from_slice(sb);
                for (a_, &ii) in ids.iter().enumerate() {
                    let gi = start + ii;
                    let (u, du) = self.contact_term(pos, gi, f[gi], f_floor);
                    let row = &sb[a_ * na..(a_ + 1) * na];
                    let mut lf = 0.0;
                    for (v, x) in row.iter().zip(fa.iter()) {
                        lf += v * x;
                    }
                    jac[a_ * na + a_] += du;
                    let c = pos.lever[gi];
                    rhs[a_] = [c, lf + u + pos.clearance[gi] - c * xi];
                    sum_f += c * f[gi];
                }
                if !cholesky_small::<AVX>(jac, na) {
                    return Err(LtcaError(format!(
                        "contact Jacobian not positive definite at phase {}",
                        pos.phase
                    )));
                }
                cholesky_solve2(jac, na, rhs);
                for (a_, &ii) in ids.iter().enumerate() {
                    let c = pos.lever[start + ii];
                    x1_act[first + a_] = rhs[a_][0];
                    xr_act[first + a_] = rhs[a_][1];
                    s1 += c * rhs[a_][0];
                    sr += c * rhs[a_][1];
                }
            }
            // load balance: Σ c ΔF = P − Σ c F with ΔF = Δξ·J⁻¹c − J⁻¹r (c: lever factors)
            let dxi = (force - sum_f + sr) / s1;
            // after many iterations damp the step (guards against cycling far outside the usual
            // load range); the damped step still keeps Σ F = P since both parts scale together
            let damping = if it < 25 { 1.0 } else { 0.5 };
            let mut dmax: f64 = 0.0;
            for &(start, first, na, _) in groups.iter() {
                let ids = &idx[first..first + na];
                let (x1, xr) = (&x1_act[first..first + na], &xr_act[first..first + na]);
                for ((&ii, &a1), &ar) in ids.iter().zip(x1).zip(xr) {
                    let df = damping * (dxi * a1 - ar);
                    f[start + ii] += df;
                    dmax = dmax.max(df.abs());
                }
            }
            xi += damping * dxi;
            // converged: the step is below the tolerance, or (exact Jacobian, quadratic
            // convergence e_{k+1} ≈ e_k²·s_k/s_{k−1}², s: step sizes) the error left after this
            // step is estimated below it; the first step already fixes ξ for the updated loads
            // (the balance is linear in ξ), so a converged start needs no second step
            if dmax <= 1e-11 * force
                || (it > 0
                    && it < 25
                    && dmax <= 1e-6 * force
                    && dmax * dmax * dmax <= 1e-11 * force * dmax_prev * dmax_prev)
            {
                return Ok(xi);
            }
            dmax_prev = dmax;
        }
        Err(LtcaError(format!(
            "Newton iteration for the contact deformation did not converge at phase {}",
            pos.phase
        )))
    }

    fn finish(
        &self,
        pos: &Position,
        f: &[f64],
        xi: f64,
        iterations: usize,
        lam_f: &[f64],
        f_floor: f64,
    ) -> Solution {
        let mut points = Vec::with_capacity(pos.len());
        for i in 0..pos.len() {
            let load = f[i].max(0.0);
            let u = if load > 0.0 {
                self.contact_term(pos, i, load, f_floor).0
            } else {
                0.0
            };
            let residual = lam_f[i] + u + pos.clearance[i] - pos.lever[i] * xi;
            let w = self.line_load(load, pos.width[i]);
            points.push(ContactPoint {
                pair: pos.pair[i],
                slice: pos.slice[i],
                g: pos.g[i],
                face: self.m.faces[pos.slice[i]],
                load,
                clearance: pos.clearance[i],
                residual: if load > 0.0 {
                    residual
                } else {
                    residual.max(0.0)
                },
                stress: max_pressure(w, pos.radius[i], self.m.e_star),
                half_width: half_width(w, pos.radius[i], self.m.e_star),
                length: pos.width[i],
                radius: pos.radius[i],
                lever: pos.lever[i],
                wheel_lever: pos.wheel_lever[i],
            });
        }
        Solution {
            points,
            te: xi,
            iterations,
        }
    }
}

/// Work buffers of the Newton loop, one set per thread reused by every call (nothing carries
/// over: a call overwrites every entry it reads). Saves the loop's allocations per call.
#[derive(Default)]
struct NewtonScratch {
    idx: Vec<usize>,
    groups: Vec<(usize, usize, usize, usize)>,
    sub: Vec<f64>,
    x1: Vec<f64>,
    xr: Vec<f64>,
    jac: Vec<f64>,
    rhs: Vec<[f64; 2]>,
    fa: Vec<f64>,
}

/// Lengthen `v` to at least `len` (new entries `fill`); shorter requests leave it as it is.
#[inline]
fn grow<T: Copy>(v: &mut Vec<T>, len: usize, fill: T) {
    if v.len() < len {
        v.resize(len, fill);
    }
}

thread_local! {
    /// Taken out (`Cell::take`) for a call and put back after it: no borrow state, no panic.
    static NEWTON_SCRATCH: Cell<NewtonScratch> = Cell::new(NewtonScratch::default());
}

/// Σ x_k·y_k over the common length, four partial sums (independent chains; no bounds checks).
#[inline(always)]
fn dot(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len().min(y.len());
    let (x, y) = (&x[..n], &y[..n]);
    let mut acc = [0.0f64; 4];
    let (xc, yc) = (x.chunks_exact(4), y.chunks_exact(4));
    let (xr, yr) = (xc.remainder(), yc.remainder());
    for (a, b) in xc.zip(yc) {
        for l in 0..4 {
            acc[l] += a[l] * b[l];
        }
    }
    let mut tail = 0.0;
    for (a, b) in xr.iter().zip(yr) {
        tail += a * b;
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// [`dot`] of two vectors x1, x2 with the same y at once (each result bit for bit `dot`'s).
#[inline(always)]
fn dot2(x1: &[f64], x2: &[f64], y: &[f64]) -> (f64, f64) {
    let n = x1.len().min(x2.len()).min(y.len());
    let (x1, x2, y) = (&x1[..n], &x2[..n], &y[..n]);
    let mut acc1 = [0.0f64; 4];
    let mut acc2 = [0.0f64; 4];
    let (c1, c2, cy) = (x1.chunks_exact(4), x2.chunks_exact(4), y.chunks_exact(4));
    let (r1, r2, ry) = (c1.remainder(), c2.remainder(), cy.remainder());
    for ((a, b), c) in c1.zip(c2).zip(cy) {
        for l in 0..4 {
            acc1[l] += a[l] * c[l];
            acc2[l] += b[l] * c[l];
        }
    }
    let (mut t1, mut t2) = (0.0, 0.0);
    for ((a, b), c) in r1.iter().zip(r2).zip(ry) {
        t1 += a * c;
        t2 += b * c;
    }
    (
        (acc1[0] + acc1[1]) + (acc1[2] + acc1[3]) + t1,
        (acc2[0] + acc2[1]) + (acc2[2] + acc2[3]) + t2,
    )
}

/// In-place Cholesky factorization A = L·Lᵀ of a small dense symmetric positive definite matrix
/// (row-major n×n; the lower triangle is read and overwritten by L, row-oriented left-looking
/// variant with contiguous dot products, two rows per pass). Returns false if a pivot is not
/// positive. `AVX`: the dot products of [`dot_avx`]/[`dot2_avx`] (bit for bit those of
/// [`dot`]/[`dot2`]); only for callers compiled with AVX enabled.
#[inline(always)]
fn cholesky_small<const AVX: bool>(a: &mut [f64], n: usize) -> bool {
    #[inline(always)]
    fn d1<const AVX: bool>(x: &[f64], y: &[f64]) -> f64 {
        #[cfg(target_arch = "x86_64")]
        if AVX {
            // SAFETY: AVX = true only in code compiled for (and run on) a CPU with AVX
            return unsafe { dot_avx(x, y) };
        }
        dot(x, y)
    }
    #[inline(always)]
    fn d2<const AVX: bool>(x1: &[f64], x2: &[f64], y: &[f64]) -> (f64, f64) {
        #[cfg(target_arch = "x86_64")]
        if AVX {
            // SAFETY: as in d1
            return unsafe { dot2_avx(x1, x2, y) };
        }
        dot2(x1, x2, y)
    }
    let a = &mut a[..n * n];
    for j in 0..n {
        let (_, rest) = a.split_at_mut(j * n);
        let (row_j, below) = rest.split_at_mut(n);
        let d = row_j[j] - d1::<AVX>(&row_j[..j], &row_j[..j]);
        if !(d > 0.0) {
            return false;
        }
        let d = d.sqrt();
        row_j[j] = d;
        let lj = &row_j[..j];
        let mut pairs = below.chunks_exact_mut(2 * n);
        for two in &mut pairs {
            let (r1, r2) = two.split_at_mut(n);
            let (s1, s2) = d2::<AVX>(&r1[..j], &r2[..j], lj);
            r1[j] = (r1[j] - s1) / d;
            r2[j] = (r2[j] - s2) / d;
        }
        for row_i in pairs.into_remainder().chunks_exact_mut(n) {
            row_i[j] = (row_i[j] - d1::<AVX>(&row_i[..j], lj)) / d;
        }
    }
    true
}

/// [`dot`] with its four partial sums in one 256-bit register: lane l sums the products
/// x_k·y_k, k ≡ l (mod 4), in the same order, then (s₀ + s₁) + (s₂ + s₃) + tail as [`dot`]
/// does (bit for bit its value: no fused multiply-add, no reassociation).
///
/// # Safety
/// The CPU must support AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
#[inline]
unsafe fn dot_avx(x: &[f64], y: &[f64]) -> f64 {
    use std::arch::x86_64::*;
    let n = x.len().min(y.len());
    let m = n & !3;
    let (px, py) = (x.as_ptr(), y.as_ptr());
    let mut acc = _mm256_setzero_pd();
    let mut k = 0;
    while k < m {
        // SAFETY: k + 4 <= m <= n, within both slices
        let (a, b) = unsafe { (_mm256_loadu_pd(px.add(k)), _mm256_loadu_pd(py.add(k))) };
        acc = _mm256_add_pd(acc, _mm256_mul_pd(a, b));
        k += 4;
    }
    // [s0 + s1, s0 + s1, s2 + s3, s2 + s3], then the two halves added
    let h = _mm256_add_pd(acc, _mm256_permute_pd(acc, 0b0101));
    let s = _mm_add_sd(_mm256_castpd256_pd128(h), _mm256_extractf128_pd(h, 1));
    let mut tail = 0.0;
    for (a, b) in x[m..n].iter().zip(&y[m..n]) {
        tail += a * b;
    }
    _mm_cvtsd_f64(s) + tail
}

/// [`dot2`] with 256-bit registers as [`dot_avx`] (each result bit for bit [`dot`]'s).
///
/// # Safety
/// The CPU must support AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
#[inline]
unsafe fn dot2_avx(x1: &[f64], x2: &[f64], y: &[f64]) -> (f64, f64) {
    use std::arch::x86_64::*;
    let n = x1.len().min(x2.len()).min(y.len());
    let m = n & !3;
    let (p1, p2, py) = (x1.as_ptr(), x2.as_ptr(), y.as_ptr());
    let mut acc1 = _mm256_setzero_pd();
    let mut acc2 = _mm256_setzero_pd();
    let mut k = 0;
    while k < m {
        // SAFETY: k + 4 <= m <= n, within all three slices
        let (a, b, c) = unsafe {
            (
                _mm256_loadu_pd(p1.add(k)),
                _mm256_loadu_pd(p2.add(k)),
                _mm256_loadu_pd(py.add(k)),
            )
        };
        acc1 = _mm256_add_pd(acc1, _mm256_mul_pd(a, c));
        acc2 = _mm256_add_pd(acc2, _mm256_mul_pd(b, c));
        k += 4;
    }
    // [a0 + a1, b0 + b1, a2 + a3, b2 + b3], then the two halves added
    let h = _mm256_add_pd(
        _mm256_unpacklo_pd(acc1, acc2),
        _mm256_unpackhi_pd(acc1, acc2),
    );
    let s = _mm_add_pd(_mm256_castpd256_pd128(h), _mm256_extractf128_pd(h, 1));
    let (mut t1, mut t2) = (0.0, 0.0);
    for ((a, b), c) in x1[m..n].iter().zip(&x2[m..n]).zip(&y[m..n]) {
        t1 += a * c;
        t2 += b * c;
    }
    (
        _mm_cvtsd_f64(s) + t1,
        _mm_cvtsd_f64(_mm_unpackhi_pd(s, s)) + t2,
    )
}

/// Solve L·Lᵀ·x = b for two right-hand sides in place (L from [`cholesky_small`]).
#[inline(always)]
fn cholesky_solve2(l: &[f64], n: usize, b: &mut [[f64; 2]]) {
    let (l, b) = (&l[..n * n], &mut b[..n]);
    // L y = b (rows of L)
    for i in 0..n {
        let row = &l[i * n..i * n + i];
        let (mut s0, mut s1) = (0.0, 0.0);
        for (lik, bk) in row.iter().zip(b.iter()) {
            s0 += lik * bk[0];
            s1 += lik * bk[1];
        }
        let d = l[i * n + i];
        b[i] = [(b[i][0] - s0) / d, (b[i][1] - s1) / d];
    }
    // Lᵀ x = y (column i of Lᵀ is row i of L: eliminate x_i from the rows above)
    for i in (0..n).rev() {
        let d = l[i * n + i];
        let x = [b[i][0] / d, b[i][1] / d];
        b[i] = x;
        for (lik, bk) in l[i * n..i * n + i].iter().zip(b.iter_mut()) {
            bk[0] -= lik * x[0];
            bk[1] -= lik * x[1];
        }
    }
}

#[cfg(test)]
mod kernel_tests {
    use super::*;

    /// The AVX build of the Newton loop gives the baseline x86-64 build's loads and approach bit
    /// for bit (yuan2025, every 5th table position, from loads 10 % off a solution).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx_newton_is_bit_identical_to_the_baseline() {
        if !std::arch::is_x86_feature_detected!("avx") {
            return;
        }
        let p = Params::preset("yuan2025").unwrap();
        let geo = PairGeometry::new(&p).unwrap();
        let surf = Surfaces::new(&p, &geo).unwrap();
        let ltca = Ltca::new(&p, &geo, &surf).unwrap();
        let force = geo.mesh_force_from_torque(p.input_torque);
        let mut compared = 0;
        for i in (0..96).step_by(5) {
            let pos = ltca.table_position(i, 96);
            let sol = ltca.solve_at(&pos, force).unwrap();
            let active: Vec<bool> = sol.points.iter().map(|c| c.load > 0.0).collect();
            let start: Vec<f64> = sol
                .points
                .iter()
                .enumerate()
                .map(|(k, c)| c.load * if k % 2 == 0 { 1.1 } else { 0.9 })
                .collect();
            let f_floor = 1e-9 * force / pos.len() as f64;
            let (mut fa, mut fb) = (start.clone(), start);
            let (mut ia, mut ib) = (0, 0);
            let mut sa = NewtonScratch::default();
            let xa =
                ltca.newton_impl::<false>(&pos, force, &active, &mut fa, f_floor, &mut ia, &mut sa);
            let mut sb = NewtonScratch::default();
            let xb = unsafe {
                ltca.newton_avx(&pos, force, &active, &mut fb, f_floor, &mut ib, &mut sb)
            };
            let (xa, xb) = (xa.unwrap(), xb.unwrap());
            assert_eq!(xa.to_bits(), xb.to_bits(), "position {i}: approach");
            assert!(ia == ib && ia > 1, "position {i}: iterations {ia} {ib}");
            for (a, b) in fa.iter().zip(&fb) {
                assert_eq!(a.to_bits(), b.to_bits(), "position {i}: loads");
            }
            compared += 1;
        }
        assert!(compared > 10);
    }

    /// The small kernel solves SPD systems to rounding (residual against the matrix) and refuses
    /// an indefinite one.
    #[test]
    fn small_cholesky_solves_spd_systems() {
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for n in 1..24 {
            let g: Vec<f64> = (0..n * n).map(|_| rnd()).collect();
            // A = G Gᵀ + n I
            let mut a = vec![0.0; n * n];
            for i in 0..n {
                for j in 0..n {
                    a[i * n + j] = (0..n).map(|k| g[i * n + k] * g[j * n + k]).sum::<f64>()
                        + if i == j { n as f64 } else { 0.0 };
                }
            }
            let b: Vec<[f64; 2]> = (0..n).map(|_| [rnd(), rnd()]).collect();
            let mut l = a.clone();
            assert!(cholesky_small::<false>(&mut l, n));
            let mut x = b.clone();
            cholesky_solve2(&l, n, &mut x);
            for c in 0..2 {
                for i in 0..n {
                    let r: f64 = (0..n).map(|j| a[i * n + j] * x[j][c]).sum::<f64>() - b[i][c];
                    assert!(r.abs() < 1e-12, "n {n}: residual {r:e}");
                }
            }
        }
        let mut ind = vec![1.0, 2.0, 2.0, 1.0];
        assert!(!cholesky_small::<false>(&mut ind, 2));
    }

    /// The AVX dot products and the Cholesky factor built from them are bit for bit the
    /// baseline's, for every length (the 4-wide chunks and the tails).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx_dot_products_and_cholesky_are_bit_identical() {
        if !std::arch::is_x86_feature_detected!("avx") {
            return;
        }
        #[target_feature(enable = "avx")]
        unsafe fn chol_avx(a: &mut [f64], n: usize) -> bool {
            cholesky_small::<true>(a, n)
        }
        let mut seed = 987654321u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for n in 0..40 {
            let x: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let x2: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let y: Vec<f64> = (0..n).map(|_| rnd() * 1e-3).collect();
            let a = unsafe { dot_avx(&x, &y) };
            assert_eq!(a.to_bits(), dot(&x, &y).to_bits(), "dot, n {n}");
            let (b1, b2) = unsafe { dot2_avx(&x, &x2, &y) };
            let (c1, c2) = dot2(&x, &x2, &y);
            assert_eq!(
                (b1.to_bits(), b2.to_bits()),
                (c1.to_bits(), c2.to_bits()),
                "dot2, n {n}"
            );
        }
        for n in 1..24 {
            let g: Vec<f64> = (0..n * n).map(|_| rnd()).collect();
            let mut a = vec![0.0; n * n];
            for i in 0..n {
                for j in 0..n {
                    a[i * n + j] = (0..n).map(|k| g[i * n + k] * g[j * n + k]).sum::<f64>()
                        + if i == j { 0.1 } else { 0.0 };
                }
            }
            let (mut la, mut lb) = (a.clone(), a);
            assert!(cholesky_small::<false>(&mut la, n));
            assert!(unsafe { chol_avx(&mut lb, n) });
            for (p, q) in la.iter().zip(&lb) {
                assert_eq!(p.to_bits(), q.to_bits(), "cholesky, n {n}");
            }
        }
    }
}
