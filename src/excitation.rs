//! Mesh excitations over one mesh cycle, tabulated from the LTCA (Sect. 2.1.1) in phase and load.
//!
//! Definitions used by the dynamics (write-down required by the design):
//! - loaded static transmission error ξ(φ, P): the LTCA approach of Eq. (1) at mesh force P;
//! - mesh stiffness k_m(φ, P) = ∂P/∂ξ, the tangent stiffness, from central differences between the
//!   tabulated load levels;
//! - composite mesh error e_m(φ, P) = ξ(φ, P) − P / k_m(φ, P),
//!   so that k_m·(ξ − e_m) = P exactly at the LTCA solution, and the linearised mesh force about the
//!   operating point is k_m·(δ − e_m).
//! The dynamics read k_m and e_m at the current static mesh force (from the input torque).
//!
//! Tables are indexed by phase i ∈ [0, N) (φ = i/N of a base pitch), load level j, tooth-pair slot p
//! and slice k. Slot p at phase 1 is slot p + 1 at phase 0 (see `PairGeometry::contact_position`).

use crate::geometry::PairGeometry;
use crate::ltca::{Ltca, LtcaError, LtcaModel};
use crate::params::Params;
use crate::surface::Surfaces;
use serde::{Deserialize, Serialize};
use std::sync::{Arc, Weak};

/// LTCA results tabulated over one mesh cycle.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
#[serde(from = "MeshTablesWire", into = "MeshTablesWire")]
pub struct MeshTables {
    /// Engagement positions per mesh cycle N.
    pub positions: usize,
    /// Tooth pair slots.
    pub pairs: usize,
    /// Slices.
    pub slices: usize,
    /// Tabulated mesh forces P_j [N], ascending, all > 0.
    pub load_levels: Vec<f64>,
    /// Loaded transmission error ξ [m], index `i * L + j`.
    pub te: Vec<f64>,
    /// Mesh stiffness k_m [N/m], index `i * L + j`.
    pub stiffness: Vec<f64>,
    /// Composite mesh error e_m [m], index `i * L + j`.
    pub mesh_error: Vec<f64>,
    /// Largest contact stress at each (i, j) [Pa].
    pub stress_max: Vec<f64>,
    /// Contact point loads [N], index `((i * L + j) * pairs + p) * slices + k`.
    pub loads: Vec<f64>,
    /// Effective face length of each contact point [m], index `(i * pairs + p) * slices + k`:
    /// the LTCA's line load is w = F·cos β_b/length. It is the geometry of the position (the same
    /// at every load level), so it is stored once per position. 0 where the point is not a
    /// contact candidate. Tables built by `from_parts` use the full slice width; empty (tables
    /// serialized before the edge-contact model): the full slice width.
    pub lengths: Vec<f64>,
    /// Lever factor c of each contact point per position (`positions × pairs × slices`, layout
    /// of one load level of `loads`): the share of a point's normal force in the mesh force of the
    /// torque balance Σ c·F = P (1 on the line of action and on the pinion flank, h₁/r_b1 for a
    /// pinion tip edge on the wheel flank after E, `ltca::ContactPoint::lever`). Empty when every
    /// c is 1 (then Σ c·F = Σ F), also for tables serialised before it.
    #[serde(default)]
    pub levers: Vec<f64>,
    /// LoA position of contact point (p, k) at phase 0 [m], index `p * slices + k`;
    /// at phase φ it is `point_g0 + φ·base_pitch`.
    pub point_g0: Vec<f64>,
    pub base_pitch: f64,
    /// Active zone A..E on the line of action [m].
    pub contact_start: f64,
    pub contact_end: f64,
    /// LoA extent of the contact line within one slice, Δb·tan β_b [m].
    pub slice_span: f64,
    /// Slice width Δb [m].
    pub slice_width: f64,
    /// LoA range of the contact candidates [m]: A..E for sharp tip edges, wider when rounded tip
    /// edges make contact before A / after E (extended contact). 0, 0 = A..E.
    pub candidate_start: f64,
    pub candidate_end: f64,
    /// Wheel lever factor κ = Σ c₂·F / Σ c₁·F at each (i, j), index `i * L + j`: the wheel torque
    /// of the mesh force P is r_b2·κ·P (c₂ = h₂/r_b2 of wheel tip edge contacts on the pinion
    /// flank, `edge`). Empty (κ = 1) for tables without it.
    #[serde(default)]
    pub wheel_lever: Vec<f64>,
    /// The points with a lever factor c ≠ 1 at each position (derived from `levers` on first
    /// use; not part of the value: tables are not modified in place after they are used).
    pub live: LiveCache,
}

/// The live points of the tables (see [`LivePoints`]), built once on first use.
#[derive(Clone, Debug, Default)]
pub struct LiveCache(std::sync::OnceLock<LivePoints>);

impl PartialEq for LiveCache {
    /// Derived data: any two compare equal (the tables' value is in their other fields).
    fn eq(&self, _: &LiveCache) -> bool {
        true
    }
}

/// Per position i, the ascending point indices idx = p·slices + k with a lever factor c ≠ 1
/// (the only points in [`MeshTables::lever_deficit`]'s sum): `levered[start[i]..start[i + 1]]`.
#[derive(Clone, Debug, Default)]
pub struct LivePoints {
    levered_start: Vec<u32>,
    levered: Vec<u32>,
}

impl LivePoints {
    fn of(t: &MeshTables) -> LivePoints {
        let (n, m) = (t.positions, t.pairs * t.slices);
        let levers_ok = t.levers.len() == n * m;
        let levered = |i: usize, idx: usize| levers_ok && t.levers[i * m + idx] != 1.0;
        // the exact size first (no growth of the buffer)
        let count = (0..n)
            .map(|i| (0..m).filter(|&idx| levered(i, idx)).count())
            .sum();
        let mut lp = LivePoints {
            levered_start: Vec::with_capacity(n + 1),
            levered: Vec::with_capacity(count),
        };
        lp.levered_start.push(0);
        for i in 0..n {
            lp.levered
                .extend((0..m).filter(|&idx| levered(i, idx)).map(|idx| idx as u32));
            lp.levered_start.push(lp.levered.len() as u32);
        }
        lp
    }

    #[inline]
    fn levered_at(&self, i: usize) -> &[u32] {
        &self.levered[self.levered_start[i] as usize..self.levered_start[i + 1] as usize]
    }
}

/// The serialized form of [`MeshTables`]: the same fields, `lengths` with the index of `loads`
/// (one copy per load level, as written by earlier versions).
#[derive(Serialize, Deserialize)]
struct MeshTablesWire {
    positions: usize,
    pairs: usize,
    slices: usize,
    load_levels: Vec<f64>,
    te: Vec<f64>,
    stiffness: Vec<f64>,
    mesh_error: Vec<f64>,
    stress_max: Vec<f64>,
    loads: Vec<f64>,
    #[serde(default)]
    lengths: Vec<f64>,
    point_g0: Vec<f64>,
    base_pitch: f64,
    contact_start: f64,
    contact_end: f64,
    slice_span: f64,
    #[serde(default)]
    slice_width: f64,
    #[serde(default)]
    candidate_start: f64,
    #[serde(default)]
    candidate_end: f64,
    #[serde(default)]
    levers: Vec<f64>,
    #[serde(default)]
    wheel_lever: Vec<f64>,
}

impl From<MeshTablesWire> for MeshTables {
    /// Lengths with the index of `loads` are kept once per position (their load level 0; every
    /// table this code builds has the same lengths at every level). Other sizes are kept as they
    /// are (a state check refuses them; the interpolation then uses the full slice width).
    fn from(w: MeshTablesWire) -> MeshTables {
        let (n, nl, m) = (w.positions, w.load_levels.len(), w.pairs * w.slices);
        let per_level = n * nl * m;
        let lengths = if per_level > 0 && w.lengths.len() == per_level && w.loads.len() == per_level
        {
            (0..n)
                .flat_map(|i| w.lengths[i * nl * m..i * nl * m + m].iter().copied())
                .collect()
        } else {
            w.lengths
        };
        MeshTables {
            positions: w.positions,
            pairs: w.pairs,
            slices: w.slices,
            load_levels: w.load_levels,
            te: w.te,
            stiffness: w.stiffness,
            mesh_error: w.mesh_error,
            stress_max: w.stress_max,
            loads: w.loads,
            lengths,
            point_g0: w.point_g0,
            base_pitch: w.base_pitch,
            contact_start: w.contact_start,
            contact_end: w.contact_end,
            slice_span: w.slice_span,
            slice_width: w.slice_width,
            candidate_start: w.candidate_start,
            candidate_end: w.candidate_end,
            levers: w.levers,
            wheel_lever: w.wheel_lever,
            live: LiveCache::default(),
        }
    }
}

impl From<MeshTables> for MeshTablesWire {
    /// Lengths per position written once per load level (the serialized layout).
    fn from(t: MeshTables) -> MeshTablesWire {
        let (n, nl, m) = (t.positions, t.load_levels.len(), t.pairs * t.slices);
        let lengths = if t.has_position_lengths() {
            (0..n)
                .flat_map(|i| {
                    let row = &t.lengths[i * m..(i + 1) * m];
                    (0..nl).flat_map(move |_| row.iter().copied())
                })
                .collect()
        } else {
            t.lengths
        };
        MeshTablesWire {
            positions: t.positions,
            pairs: t.pairs,
            slices: t.slices,
            load_levels: t.load_levels,
            te: t.te,
            stiffness: t.stiffness,
            mesh_error: t.mesh_error,
            stress_max: t.stress_max,
            loads: t.loads,
            lengths,
            point_g0: t.point_g0,
            base_pitch: t.base_pitch,
            contact_start: t.contact_start,
            contact_end: t.contact_end,
            slice_span: t.slice_span,
            slice_width: t.slice_width,
            candidate_start: t.candidate_start,
            candidate_end: t.candidate_end,
            levers: t.levers,
            wheel_lever: t.wheel_lever,
        }
    }
}

/// `x.rem_euclid(1.0)` without the fmod loop (its cost grows with |x|, e.g. an unwrapped phase of
/// many revolutions): x − ⌊x⌋ is the same single rounding of the same exact value; a zero result
/// takes the sign of x as fmod's does. Identical for every x, including ±0, NaN and ±∞.
#[inline]
pub fn phase_fraction(x: f64) -> f64 {
    if (0.0..1.0).contains(&x) {
        // already a fraction (also −0.0, which rem_euclid keeps too)
        return x;
    }
    let r = x - x.floor();
    if r == 0.0 { 0.0f64.copysign(x) } else { r }
}

/// The rig's excitation at its step phases φ = s/spm for one static force, filled on first use:
/// (k_m, e_m) of [`MeshTables::excitation`] and κ of [`MeshTables::wheel_lever_at`], the same calls
/// with the same arguments, so the same values. Keyed on the tables (held weakly, so that no new
/// table set can take a live key's address), the force and spm; NaN marks an entry not yet
/// evaluated.
#[derive(Clone, Debug, Default)]
pub struct StepExcitation {
    tables: Weak<MeshTables>,
    force: f64,
    /// Per step index: k_m, e_m, κ.
    values: Vec<[f64; 3]>,
}

impl StepExcitation {
    fn entry(
        &mut self,
        tables: &Arc<MeshTables>,
        s: usize,
        spm: usize,
        force: f64,
    ) -> &mut [f64; 3] {
        if !std::ptr::eq(self.tables.as_ptr(), Arc::as_ptr(tables))
            || self.force.to_bits() != force.to_bits()
            || self.values.len() != spm
        {
            self.tables = Arc::downgrade(tables);
            self.force = force;
            self.values.clear();
            self.values.resize(spm, [f64::NAN; 3]);
        }
        &mut self.values[s]
    }

    /// (k_m, e_m) at φ = s/spm for the static force `force`: `tables.excitation(s/spm, force)`.
    #[inline]
    pub fn excitation(
        &mut self,
        tables: &Arc<MeshTables>,
        s: usize,
        spm: usize,
        force: f64,
    ) -> (f64, f64) {
        let e = self.entry(tables, s, spm, force);
        if e[0].is_nan() || e[1].is_nan() {
            let (k, m) = tables.excitation(s as f64 / spm as f64, force);
            (e[0], e[1]) = (k, m);
        }
        (e[0], e[1])
    }

    /// κ at φ = s/spm for the static force `force`: `tables.wheel_lever_at(s/spm, force)`.
    #[inline]
    pub fn wheel_lever(
        &mut self,
        tables: &Arc<MeshTables>,
        s: usize,
        spm: usize,
        force: f64,
    ) -> f64 {
        let e = self.entry(tables, s, spm, force);
        if e[2].is_nan() {
            e[2] = tables.wheel_lever_at(s as f64 / spm as f64, force);
        }
        e[2]
    }
}

/// Index and weight of the phase bracket: value = v[i]·(1−t) + v[next]·t; `wrap` is true when
/// next is position 0 of the following cycle (pair slots shift by one).
#[inline]
pub fn phase_bracket(positions: usize, phase: f64) -> (usize, usize, f64, bool) {
    let u = phase_fraction(phase) * positions as f64;
    let i = (u as usize).min(positions - 1);
    let t = u - i as f64;
    if i + 1 == positions {
        (i, 0, t, true)
    } else {
        (i, i + 1, t, false)
    }
}

/// Load level j of the tables of `params`: P_j = (j+1)/L · load_max_factor · P_nom, P_nom the
/// static mesh force of `input_torque`.
fn load_level(params: &Params, geo: &PairGeometry, j: usize) -> f64 {
    let nl = params.load_levels as usize;
    let p_max = params.load_max_factor * geo.mesh_force_from_torque(params.input_torque);
    p_max * (j + 1) as f64 / nl as f64
}

/// The number of load levels ([`TablePlan::with_levels`]) whose table reads the full table's
/// values at every force up to `force`: the smallest n with P_(n−2) ≥ force (at least 3, at most
/// L; L if no level reaches `force`).
pub fn levels_covering(params: &Params, geo: &PairGeometry, force: f64) -> usize {
    let nl = params.load_levels as usize;
    (1..nl)
        .find(|&j| load_level(params, geo, j) >= force)
        .map_or(nl, |j| (j + 2).max(3).min(nl))
}

/// The point-load and length rows at a tabulated position (phase weight t = 0) of
/// [`MeshTables::point_loads_lengths`]: the load bracket's two rows, the position's length row
/// and the candidate zone [a, e] that a point's g = g0 + g_phase must lie in.
struct OnPosition<'a> {
    g0: &'a [f64],
    g_phase: f64,
    zone: (f64, f64),
    /// Load weight s of the upper level.
    s: f64,
    loads: (&'a [f64], &'a [f64]),
    lengths: &'a [f64],
}

impl OnPosition<'_> {
    /// loads_i = (1−s)·l0_i + s·l1_i + 0, lengths_i = (1−s)·e_i + s·e_i + 0 inside the zone, +0
    /// outside. Where the CPU has AVX the same expressions run four points to a register (no
    /// fused multiply-add: the same values bit for bit, `avx_interpolation_is_bit_identical`).
    #[inline]
    fn interpolate(&self, loads: &mut [f64], lengths: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx") {
            // SAFETY: the CPU supports AVX (checked above)
            unsafe { self.interpolate_avx(loads, lengths) };
            return;
        }
        self.interpolate_impl(loads, lengths);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    unsafe fn interpolate_avx(&self, loads: &mut [f64], lengths: &mut [f64]) {
        self.interpolate_impl(loads, lengths);
    }

    /// Branch-free: the zone test is a bit mask (NaN counts as inside, as `!(g < a || g > e)`).
    #[inline(always)]
    fn interpolate_impl(&self, loads: &mut [f64], lengths: &mut [f64]) {
        let m = loads.len().min(lengths.len());
        let (g0, l0, l1, e0) = (
            &self.g0[..m],
            &self.loads.0[..m],
            &self.loads.1[..m],
            &self.lengths[..m],
        );
        let (loads, lengths) = (&mut loads[..m], &mut lengths[..m]);
        let (a, e) = self.zone;
        let (s, g_phase) = (self.s, self.g_phase);
        for idx in 0..m {
            let g = g0[idx] + g_phase;
            let keep = (!(g < a || g > e) as u64).wrapping_neg();
            let x = ((1.0 - s) * l0[idx] + s * l1[idx]) + 0.0;
            let y = ((1.0 - s) * e0[idx] + s * e0[idx]) + 0.0;
            loads[idx] = f64::from_bits(x.to_bits() & keep);
            lengths[idx] = f64::from_bits(y.to_bits() & keep);
        }
    }
}

/// Calls `f(idx)` once for every index of the ascending lists `a` and `b − shift` (the entries
/// of `b` below `shift` dropped), in ascending order.
#[inline(always)]
fn for_each_union(a: &[u32], b: &[u32], shift: usize, mut f: impl FnMut(usize)) {
    let shift = shift as u32;
    let b = &b[b.partition_point(|&x| x < shift)..];
    let (mut i, mut j) = (0, 0);
    while i < a.len() || j < b.len() {
        let x = a.get(i).copied().unwrap_or(u32::MAX);
        let y = b.get(j).map_or(u32::MAX, |&y| y - shift);
        let idx = x.min(y);
        i += (x == idx) as usize;
        j += (y == idx) as usize;
        f(idx as usize);
    }
}

/// The LTCA results of one engagement position over all load levels (part of a table build).
#[derive(Clone, Debug)]
pub struct PositionTable {
    te: Vec<f64>,
    stress_max: Vec<f64>,
    loads: Vec<f64>,
    lengths: Vec<f64>,
    levers: Vec<f64>,
    wheel_lever: Vec<f64>,
    /// Newton iterations spent on the position (all levels; a cost figure, not a result).
    iterations: usize,
}

impl PositionTable {
    /// Newton iterations spent on this position over all load levels (benchmark figure).
    pub fn newton_iterations(&self) -> usize {
        self.iterations
    }
}

/// Dimensions and load levels of a table build: the positions are solved independently
/// ([`TablePlan::solve_position`], in any order, on any thread) and then assembled
/// ([`TablePlan::assemble`]); the tables are the same bit for bit however the positions were
/// distributed.
#[derive(Clone, Debug)]
pub struct TablePlan {
    /// Engagement positions N.
    pub positions: usize,
    load_levels: Vec<f64>,
    pairs: usize,
    slices: usize,
}

impl TablePlan {
    /// Levels: P_j = (j+1)/L · load_max_factor · P_nom, with P_nom the static mesh force of the
    /// parameter `input_torque`.
    pub fn new(params: &Params, geo: &PairGeometry) -> TablePlan {
        TablePlan::with_levels(params, geo, usize::MAX)
    }

    /// [`TablePlan::new`] with the lowest `levels` of its L load levels only (at least three, at
    /// most L): the same levels, each solved as in the full plan (the levels are solved upwards,
    /// a level's start depends on the levels below it only), so every value of the table is
    /// that of the full table except the mesh stiffness and mesh error of the top level (a
    /// one-sided difference instead of the central one). Lookups at forces up to
    /// [`MeshTables::exact_force_limit`] read the full table's values.
    pub fn with_levels(params: &Params, geo: &PairGeometry, levels: usize) -> TablePlan {
        let nl = params.load_levels as usize;
        let built = levels.max(3).min(nl);
        TablePlan {
            positions: params.mesh_positions as usize,
            load_levels: (0..built).map(|j| load_level(params, geo, j)).collect(),
            pairs: geo.pair_slots(),
            slices: params.n_face as usize,
        }
    }

    /// Solve position i (phase i/N) at every load level, each warm-started from the linear
    /// extrapolation of the two previous levels (the same solution within the Newton tolerance,
    /// fewer iterations; the chain runs within one position, so positions stay independent).
    pub fn solve_position(&self, ltca: &Ltca, i: usize) -> Result<PositionTable, LtcaError> {
        let (nl, pm) = (self.load_levels.len(), self.pairs * self.slices);
        let mut r = PositionTable {
            te: vec![0.0; nl],
            stress_max: vec![0.0; nl],
            loads: vec![0.0; nl * pm],
            lengths: vec![0.0; pm],
            levers: vec![1.0; pm],
            wheel_lever: vec![1.0; nl],
            iterations: 0,
        };
        r.iterations = self.solve_position_into(
            ltca,
            i,
            &mut r.te,
            &mut r.stress_max,
            &mut r.loads,
            (&mut r.lengths, &mut r.levers, &mut r.wheel_lever),
        )?;
        Ok(r)
    }

    /// [`TablePlan::solve_position`] written into the position's parts of the tables (`te`,
    /// `smax`: L entries; `loads`: L·pairs·slices entries, `lengths`: pairs·slices entries (the same
    /// at every level), zero on entry; `levers`: pairs·slices lever factors, one on entry;
    /// `kappa`: L wheel lever factors κ = Σ c₂·F / Σ c₁·F, one on entry).
    fn solve_position_into(
        &self,
        ltca: &Ltca,
        i: usize,
        te: &mut [f64],
        smax: &mut [f64],
        loads: &mut [f64],
        (lengths, levers, kappa): (&mut [f64], &mut [f64], &mut [f64]),
    ) -> Result<usize, LtcaError> {
        let mut iterations = 0;
        let (pairs, slices) = (self.pairs, self.slices);
        let pos = ltca.table_position(i, self.positions);
        let mut prev: Option<crate::ltca::Solution> = None;
        let mut older: Option<crate::ltca::Solution> = None;
        for (j, &p) in self.load_levels.iter().enumerate() {
            let sol = ltca.solve_predicted(&pos, p, prev.as_ref(), older.as_ref())?;
            te[j] = sol.te;
            let (c1f, c2f) = sol.points.iter().fold((0.0, 0.0), |a, c| {
                (a.0 + c.lever * c.load, a.1 + c.wheel_lever * c.load)
            });
            if c1f > 0.0 {
                kappa[j] = c2f / c1f;
            }
            let base = j * pairs * slices;
            for pt in &sol.points {
                loads[base + pt.pair * slices + pt.slice] = pt.load;
                // the position's geometry: the same at every level
                lengths[pt.pair * slices + pt.slice] = pt.length;
                levers[pt.pair * slices + pt.slice] = pt.lever;
                smax[j] = f64::max(smax[j], pt.stress);
            }
            iterations += sol.iterations;
            older = prev.replace(sol);
        }
        Ok(iterations)
    }

    /// Solve every position into tables (`parallel`: positions distributed by rayon; the same
    /// tables bit for bit), written in place (no per-position copies).
    pub fn solve_all(
        &self,
        geo: &PairGeometry,
        ltca: &Ltca,
        parallel: bool,
    ) -> Result<MeshTables, LtcaError> {
        let (n, nl, pm) = (
            self.positions,
            self.load_levels.len(),
            self.pairs * self.slices,
        );
        let mut te = vec![0.0; n * nl];
        let mut smax = vec![0.0; n * nl];
        let mut loads = vec![0.0; n * nl * pm];
        let mut lengths = vec![0.0; n * pm];
        let mut levers = vec![1.0; n * pm];
        let mut kappa = vec![1.0; n * nl];
        if parallel {
            use rayon::prelude::*;
            te.par_chunks_mut(nl)
                .zip(smax.par_chunks_mut(nl))
                .zip(loads.par_chunks_mut(nl * pm))
                .zip(lengths.par_chunks_mut(pm))
                .zip(levers.par_chunks_mut(pm))
                .zip(kappa.par_chunks_mut(nl))
                .enumerate()
                .try_for_each(|(i, (((((t, s), l), w), c), kp))| {
                    self.solve_position_into(ltca, i, t, s, l, (w, c, kp))
                        .map(|_| ())
                })?;
        } else {
            for (i, (((((t, s), l), w), c), kp)) in te
                .chunks_mut(nl)
                .zip(smax.chunks_mut(nl))
                .zip(loads.chunks_mut(nl * pm))
                .zip(lengths.chunks_mut(pm))
                .zip(levers.chunks_mut(pm))
                .zip(kappa.chunks_mut(nl))
                .enumerate()
            {
                self.solve_position_into(ltca, i, t, s, l, (w, c, kp))?;
            }
        }
        Ok(self.assemble_parts(geo, te, smax, loads, (lengths, levers, kappa)))
    }

    /// The tables from the results of positions 0..N in order (stiffness and mesh error from
    /// central differences between the load levels, see the module doc).
    pub fn assemble(&self, geo: &PairGeometry, per_position: Vec<PositionTable>) -> MeshTables {
        let (n, nl, pairs, slices) = (
            self.positions,
            self.load_levels.len(),
            self.pairs,
            self.slices,
        );
        assert_eq!(per_position.len(), n, "one result per position");
        let mut te = Vec::with_capacity(n * nl);
        let mut stress_max = Vec::with_capacity(n * nl);
        let mut loads = Vec::with_capacity(n * nl * pairs * slices);
        let mut lengths = Vec::with_capacity(n * pairs * slices);
        let mut levers = Vec::with_capacity(n * pairs * slices);
        let mut kappa = Vec::with_capacity(n * nl);
        for r in per_position {
            te.extend(r.te);
            stress_max.extend(r.stress_max);
            loads.extend(r.loads);
            lengths.extend(r.lengths);
            levers.extend(r.levers);
            kappa.extend(r.wheel_lever);
        }
        self.assemble_parts(geo, te, stress_max, loads, (lengths, levers, kappa))
    }

    /// The tables from the solved parts (layout as in the [`MeshTables`] field docs).
    fn assemble_parts(
        &self,
        geo: &PairGeometry,
        te: Vec<f64>,
        stress_max: Vec<f64>,
        loads: Vec<f64>,
        (lengths, mut levers, kappa): (Vec<f64>, Vec<f64>, Vec<f64>),
    ) -> MeshTables {
        let (n, nl, slices) = (self.positions, self.load_levels.len(), self.slices);
        let load_levels = self.load_levels.clone();
        let mut stiffness = vec![0.0; n * nl];
        let mut mesh_error = vec![0.0; n * nl];
        for i in 0..n {
            for j in 0..nl {
                let (lo, hi) = if nl == 1 {
                    (0, 0)
                } else if j == 0 {
                    (0, 1)
                } else if j == nl - 1 {
                    (nl - 2, nl - 1)
                } else {
                    (j - 1, j + 1)
                };
                let k = if lo == hi {
                    load_levels[0] / te[i * nl].max(1e-15)
                } else {
                    (load_levels[hi] - load_levels[lo]) / (te[i * nl + hi] - te[i * nl + lo])
                };
                stiffness[i * nl + j] = k;
                mesh_error[i * nl + j] = te[i * nl + j] - load_levels[j] / k;
            }
        }
        if levers.iter().all(|&c| c == 1.0) {
            levers.clear(); // every point on the line of action: Σ c·F = Σ F
        }
        let mut tables = MeshTables::from_parts_with_lengths(
            geo,
            n,
            slices,
            load_levels,
            te,
            stiffness,
            mesh_error,
            stress_max,
            loads,
            Some(lengths),
        );
        tables.levers = levers;
        tables.wheel_lever = kappa;
        tables
    }
}

impl MeshTables {
    /// Run the LTCA at every engagement position and load level.
    /// Levels: P_j = (j+1)/L · load_max_factor · P_nom, with P_nom the static mesh force of the
    /// parameter `input_torque`.
    pub fn build(
        params: &Params,
        geo: &PairGeometry,
        surfaces: &Surfaces,
    ) -> Result<MeshTables, LtcaError> {
        MeshTables::build_with(params, geo, surfaces, true)
    }

    /// [`MeshTables::build`] with the positions solved in parallel (rayon) or, `parallel` false,
    /// one after another on the calling thread (no threads; the same tables bit for bit: every
    /// position is solved independently).
    pub fn build_with(
        params: &Params,
        geo: &PairGeometry,
        surfaces: &Surfaces,
        parallel: bool,
    ) -> Result<MeshTables, LtcaError> {
        MeshTables::build_with_model(
            params,
            geo,
            surfaces,
            Arc::new(LtcaModel::new(params, geo)),
            parallel,
        )
    }

    /// [`MeshTables::build_with`] with a prepared surface-independent LTCA model (the same tables
    /// bit for bit as building the model again: see [`LtcaModel`]).
    pub fn build_with_model(
        params: &Params,
        geo: &PairGeometry,
        surfaces: &Surfaces,
        model: Arc<LtcaModel>,
        parallel: bool,
    ) -> Result<MeshTables, LtcaError> {
        MeshTables::build_levels(params, geo, surfaces, model, parallel, usize::MAX)
    }

    /// [`MeshTables::build_with_model`] of the lowest `levels` load levels only
    /// ([`TablePlan::with_levels`]).
    pub fn build_levels(
        params: &Params,
        geo: &PairGeometry,
        surfaces: &Surfaces,
        model: Arc<LtcaModel>,
        parallel: bool,
        levels: usize,
    ) -> Result<MeshTables, LtcaError> {
        let plan = TablePlan::with_levels(params, geo, levels);
        let ltca = Ltca::with_model(params, geo, surfaces, model)?;
        plan.solve_all(geo, &ltca, parallel)
    }

    /// The largest force at which these tables, built with the lowest n of the `ladder` load
    /// levels of their parameters, read what the full tables read: P_(n−2) (the top level's
    /// stiffness is a one-sided difference); +∞ for the full tables (n = `ladder`).
    pub fn exact_force_limit(&self, ladder: usize) -> f64 {
        let n = self.load_levels.len();
        if n >= ladder || n < 2 {
            f64::INFINITY
        } else {
            self.load_levels[n - 2]
        }
    }

    /// Assemble tables from tabulated values (layout as in the field docs); the contact point
    /// positions and zone limits come from the geometry.
    #[allow(clippy::too_many_arguments)]
    pub fn from_parts(
        geo: &PairGeometry,
        positions: usize,
        slices: usize,
        load_levels: Vec<f64>,
        te: Vec<f64>,
        stiffness: Vec<f64>,
        mesh_error: Vec<f64>,
        stress_max: Vec<f64>,
        loads: Vec<f64>,
    ) -> MeshTables {
        MeshTables::from_parts_with_lengths(
            geo,
            positions,
            slices,
            load_levels,
            te,
            stiffness,
            mesh_error,
            stress_max,
            loads,
            None,
        )
    }

    /// [`MeshTables::from_parts`] with the effective face lengths (None: the full slice width).
    #[allow(clippy::too_many_arguments)]
    fn from_parts_with_lengths(
        geo: &PairGeometry,
        positions: usize,
        slices: usize,
        load_levels: Vec<f64>,
        te: Vec<f64>,
        stiffness: Vec<f64>,
        mesh_error: Vec<f64>,
        stress_max: Vec<f64>,
        loads: Vec<f64>,
        lengths: Option<Vec<f64>>,
    ) -> MeshTables {
        let pairs = geo.pair_slots();
        let faces = crate::surface::slice_positions(geo.face_width, slices);
        let point_g0 = (0..pairs * slices)
            .map(|idx| geo.contact_position(0.0, idx / slices, faces[idx % slices]))
            .collect();
        let lengths = lengths
            .unwrap_or_else(|| vec![geo.face_width / slices as f64; positions * pairs * slices]);
        MeshTables {
            positions,
            pairs,
            slices,
            load_levels,
            te,
            stiffness,
            mesh_error,
            stress_max,
            loads,
            lengths,
            levers: vec![],
            point_g0,
            base_pitch: geo.base_pitch,
            contact_start: geo.contact_start,
            contact_end: geo.contact_end,
            slice_span: geo.face_width / slices as f64 * geo.contact_line_slope(),
            slice_width: geo.face_width / slices as f64,
            candidate_start: geo.candidates().0,
            candidate_end: geo.candidates().1,
            wheel_lever: vec![],
            live: LiveCache::default(),
        }
    }

    /// Wheel lever factor κ(φ, P) (linear in phase and force, clamped in force; 1 without the
    /// table): the wheel torque of the mesh force is r_b2·κ·P.
    pub fn wheel_lever_at(&self, phase: f64, force: f64) -> f64 {
        if self.wheel_lever.len() != self.positions * self.load_levels.len() {
            return 1.0;
        }
        let f = force.clamp(self.load_levels[0], *self.load_levels.last().unwrap());
        self.interp_ij(&self.wheel_lever, phase, f)
    }

    /// Load levels j, j1 = j + 1 (clamped) and the weight s of j1 for `force`, clamped to the
    /// tabulated range (below the lowest level: level 0; above the highest: the top level).
    fn clamped_load_bracket(&self, force: f64) -> (usize, f64, usize) {
        let nl = self.load_levels.len();
        let (j, s) = if force <= self.load_levels[0] {
            (0, 0.0)
        } else if force >= self.load_levels[nl - 1] {
            (nl.saturating_sub(2), if nl > 1 { 1.0 } else { 0.0 })
        } else {
            self.load_bracket(force)
        };
        (j, s, (j + 1).min(nl - 1))
    }

    /// Load bracket: (j, j+1, t) with linear weight t; below the first level (j=0, t<0 means scale).
    #[inline]
    fn load_bracket(&self, force: f64) -> (usize, f64) {
        let l = &self.load_levels;
        let nl = l.len();
        if nl == 1 || force <= l[0] {
            return (0, 0.0);
        }
        if force >= l[nl - 1] {
            return (nl - 2, 1.0);
        }
        let dp = l[1] - l[0];
        let u = (force - l[0]) / dp;
        let j = (u as usize).min(nl - 2);
        (j, u - j as f64)
    }

    /// Interpolate a per-(i, j) table at phase and force (linear in both, clamped in force).
    #[inline]
    fn interp_ij(&self, v: &[f64], phase: f64, force: f64) -> f64 {
        let nl = self.load_levels.len();
        let (i0, i1, t, _) = phase_bracket(self.positions, phase);
        let (j, s) = self.load_bracket(force);
        let j1 = (j + 1).min(nl - 1);
        let at = |i: usize| v[i * nl + j] * (1.0 - s) + v[i * nl + j1] * s;
        at(i0) * (1.0 - t) + at(i1) * t
    }

    /// (k_m, e_m) at phase φ for the static mesh force `static_force`.
    #[inline]
    pub fn excitation(&self, phase: f64, static_force: f64) -> (f64, f64) {
        (
            self.interp_ij(&self.stiffness, phase, static_force),
            self.interp_ij(&self.mesh_error, phase, static_force),
        )
    }

    /// Loaded static transmission error ξ(φ, P) (linear in P below the first level).
    pub fn static_te(&self, phase: f64, force: f64) -> f64 {
        if force < self.load_levels[0] {
            // below the first level: ξ = e_m + P/k_m with the first level's excitation
            let (k, e) = self.excitation(phase, self.load_levels[0]);
            return e + force / k;
        }
        self.interp_ij(&self.te, phase, force)
    }

    /// Largest contact stress at (φ, P) from the tables (Hertz stress scales with sqrt(load) outside).
    pub fn stress_max_at(&self, phase: f64, force: f64) -> f64 {
        let l0 = self.load_levels[0];
        let ltop = *self.load_levels.last().unwrap();
        if force < l0 {
            return self.interp_ij(&self.stress_max, phase, l0) * (force.max(0.0) / l0).sqrt();
        }
        if force > ltop {
            return self.interp_ij(&self.stress_max, phase, ltop) * (force / ltop).sqrt();
        }
        self.interp_ij(&self.stress_max, phase, force)
    }

    /// Contact point loads at phase φ and (dynamic) mesh force P, written to `out[p * slices + k]`.
    /// Linear in load and phase (the LTCA makes loads continuous in phase, see `ltca::Position`).
    /// The result is scaled so that Σ c·F = P (the torque balance of Eqs. 1–2 the LTCA solves, c
    /// the lever factors of `levers`, interpolated with the loads: Σ interp(c·F)). Outside the
    /// tabulated load range the nearest level's distribution is scaled to P (contact pattern
    /// frozen there; documented).
    pub fn point_loads(&self, phase: f64, force: f64, out: &mut [f64]) {
        let m = self.pairs * self.slices;
        if !(force > 0.0) {
            out[..m].iter_mut().for_each(|v| *v = 0.0);
            return;
        }
        let sum = self.interp_points(&self.loads, phase, force, out);
        let sum = sum - self.lever_deficit(phase, force, out);
        if sum > 0.0 {
            let scale = force / sum;
            out[..m].iter_mut().for_each(|v| *v *= scale);
        }
    }

    /// Effective face length [m] of each contact point at phase φ and mesh force P, interpolated
    /// like the loads (`out[p * slices + k]`, 0 where no candidate): the line load of a point is
    /// F·cos β_b/length with F and length interpolated alike (a point leaving the zone keeps its
    /// line load while both go to 0).
    pub fn point_lengths(&self, phase: f64, force: f64, out: &mut [f64]) {
        let m = self.pairs * self.slices;
        if !self.has_position_lengths() {
            // tables without lengths (serialised before the edge-contact model): the full slice width
            out[..m].iter_mut().for_each(|v| *v = self.slice_width);
            return;
        }
        self.interp_points_of(
            &self.lengths,
            false,
            phase,
            force.max(self.load_levels[0]),
            out,
        );
    }

    /// [`MeshTables::point_loads`] and [`MeshTables::point_lengths`] in one pass over the points
    /// (the same values bit for bit: both use one load bracket, since the lengths' force
    /// max(P, P₀) brackets like P).
    pub fn point_loads_lengths(
        &self,
        phase: f64,
        force: f64,
        loads: &mut [f64],
        lengths: &mut [f64],
    ) {
        let m = self.pairs * self.slices;
        if !(force > 0.0) || !self.has_position_lengths() {
            self.point_loads(phase, force, loads);
            self.point_lengths(phase, force, lengths);
            return;
        }
        let sum = self.interp_points2(phase, force, loads, lengths);
        let sum = sum - self.lever_deficit(phase, force, loads);
        if sum > 0.0 {
            let scale = force / sum;
            loads[..m].iter_mut().for_each(|v| *v *= scale);
        }
    }

    /// [`MeshTables::interp_points`] of `loads` and `lengths` at once (bit for bit the same values;
    /// returns the sum of the loads). Where the phase lies on a tabulated position (t = 0, e.g.
    /// steps_per_mesh dividing mesh_positions) the next position is not read: (1−0)·v₀ + 0·v₁ =
    /// v₀ + 0 for the non-negative table values.
    fn interp_points2(
        &self,
        phase: f64,
        force: f64,
        loads: &mut [f64],
        lengths: &mut [f64],
    ) -> f64 {
        let nl = self.load_levels.len();
        let (ps, ns) = (self.pairs, self.slices);
        let m = ps * ns;
        let (lv, bv) = (&self.loads[..], &self.lengths[..]);
        let (loads, lengths) = (&mut loads[..m], &mut lengths[..m]);
        let phase = phase_fraction(phase);
        let (i0, i1, t, wrap) = phase_bracket(self.positions, phase);
        let (j, s, j1) = self.clamped_load_bracket(force);
        // the four table rows of the bracket (one bounds check each, not one per point)
        let row = |v: &'_ [f64], i: usize, jj: usize| -> (usize, usize) {
            let b = (i * nl + jj) * m;
            debug_assert!(b + m <= v.len());
            (b, b + m)
        };
        let (r00, r01, r10, r11) = (
            row(lv, i0, j),
            row(lv, i0, j1),
            row(lv, i1, j),
            row(lv, i1, j1),
        );
        let (l00, l01, l10, l11) = (
            &lv[r00.0..r00.1],
            &lv[r01.0..r01.1],
            &lv[r10.0..r10.1],
            &lv[r11.0..r11.1],
        );
        // the lengths are stored once per position (the same at every level): both levels of
        // the bracket read that row, so (1−s)·e + s·e is the value the per-level tables gave
        let (e0, e1) = (&bv[i0 * m..(i0 + 1) * m], &bv[i1 * m..(i1 + 1) * m]);
        let (e00, e01, e10, e11) = (e0, e0, e1, e1);
        let g0 = &self.point_g0[..m];
        let reach = 0.5 * self.slice_span;
        let (zs, ze) = self.candidate_zone();
        let (a, e) = (zs - reach, ze + reach);
        let g_phase = phase * self.base_pitch;
        if t == 0.0 {
            // on a tabulated position: a pass without branches, then the sum in index order
            // (an out-of-zone point's +0.0 adds nothing)
            let rows = OnPosition {
                g0,
                g_phase,
                zone: (a, e),
                s,
                loads: (l00, l01),
                lengths: e00,
            };
            rows.interpolate(loads, lengths);
            return loads.iter().fold(0.0, |sum, &x| sum + x);
        }
        let mut sum = 0.0;
        for p in 0..ps {
            let q = if wrap { p + 1 } else { p };
            for k in 0..ns {
                let idx = p * ns + k;
                let g = g0[idx] + g_phase;
                if g < a || g > e {
                    loads[idx] = 0.0;
                    lengths[idx] = 0.0;
                    continue;
                }
                let lo0 = (1.0 - s) * l00[idx] + s * l01[idx];
                let le0 = (1.0 - s) * e00[idx] + s * e01[idx];
                let (x, y) = if t == 0.0 {
                    (lo0 + 0.0, le0 + 0.0)
                } else {
                    let (lo1, le1) = if q < ps {
                        let jdx = q * ns + k;
                        (
                            (1.0 - s) * l10[jdx] + s * l11[jdx],
                            (1.0 - s) * e10[jdx] + s * e11[jdx],
                        )
                    } else {
                        (0.0, 0.0)
                    };
                    ((1.0 - t) * lo0 + t * lo1, (1.0 - t) * le0 + t * le1)
                };
                loads[idx] = x;
                lengths[idx] = y;
                sum += x;
            }
        }
        sum
    }

    /// Σ (1 − c)·F over the interpolated point loads `out` (Σ F − Σ c·F; c·F interpolated like the
    /// loads, from each position's own lever factors): 0 without `levers`. Only points with c ≠ 1
    /// (edge contacts) are visited beyond the lever comparison.
    fn lever_deficit(&self, phase: f64, force: f64, out: &[f64]) -> f64 {
        if self.levers.is_empty() {
            return 0.0;
        }
        let nl = self.load_levels.len();
        let (ps, ns) = (self.pairs, self.slices);
        let m = ps * ns;
        let (i0, i1, t, wrap) = phase_bracket(self.positions, phase_fraction(phase));
        let (j, s, j1) = self.clamped_load_bracket(force);
        let (c0, c1) = (
            &self.levers[i0 * m..(i0 + 1) * m],
            &self.levers[i1 * m..(i1 + 1) * m],
        );
        let v = &self.loads;
        let (b00, b01, b10, b11) = (
            (i0 * nl + j) * m,
            (i0 * nl + j1) * m,
            (i1 * nl + j) * m,
            (i1 * nl + j1) * m,
        );
        // only points with c ≠ 1 at either bracketing position contribute (d0 or d1 ≠ 0), in
        // ascending order as in a pass over all points
        let live = self.live_points();
        let shift = if wrap { ns } else { 0 };
        let mut deficit = 0.0;
        if t == 0.0 {
            // on a tabulated position the second position's term is 0·d1·lo1 = ±0, which adds
            // nothing to d0·lo0: only the points levered at the first position contribute
            for &idx in live.levered_at(i0) {
                let idx = idx as usize;
                if out[idx] == 0.0 {
                    continue;
                }
                let d0 = 1.0 - c0[idx];
                if d0 == 0.0 {
                    continue;
                }
                let lo0 = (1.0 - s) * v[b00 + idx] + s * v[b01 + idx];
                deficit += d0 * lo0;
            }
            return deficit;
        }
        for_each_union(live.levered_at(i0), live.levered_at(i1), shift, |idx| {
            if out[idx] == 0.0 {
                return; // outside the zone (or unloaded): no share in Σ F either
            }
            let jdx = idx + shift;
            let d0 = 1.0 - c0[idx];
            let d1 = if jdx < m { 1.0 - c1[jdx] } else { 0.0 };
            if d0 == 0.0 && d1 == 0.0 {
                return;
            }
            let lo0 = (1.0 - s) * v[b00 + idx] + s * v[b01 + idx];
            let lo1 = if jdx < m {
                (1.0 - s) * v[b10 + jdx] + s * v[b11 + jdx]
            } else {
                0.0
            };
            deficit += (1.0 - t) * d0 * lo0 + t * d1 * lo1;
        });
        deficit
    }

    /// Interpolate a per-point table (layout of `loads`) at phase φ and force P, linear in both
    /// (force clamped to the tabulated range); returns the sum of the written values.
    fn interp_points(&self, v: &[f64], phase: f64, force: f64, out: &mut [f64]) -> f64 {
        self.interp_points_of(v, true, phase, force, out)
    }

    /// [`MeshTables::interp_points`] of a table with one row per (position, level)
    /// (`per_level`) or one row per position (the lengths: both levels read that row).
    fn interp_points_of(
        &self,
        v: &[f64],
        per_level: bool,
        phase: f64,
        force: f64,
        out: &mut [f64],
    ) -> f64 {
        let nl = self.load_levels.len();
        let (ps, ns) = (self.pairs, self.slices);
        let m = ps * ns;
        debug_assert!(out.len() >= m);
        let phase = phase_fraction(phase);
        let (i0, i1, t, wrap) = phase_bracket(self.positions, phase);
        let (j, s, j1) = self.clamped_load_bracket(force);
        let (b00, b01, b10, b11) = if per_level {
            (
                (i0 * nl + j) * m,
                (i0 * nl + j1) * m,
                (i1 * nl + j) * m,
                (i1 * nl + j1) * m,
            )
        } else {
            (i0 * m, i0 * m, i1 * m, i1 * m)
        };
        // a point's slice segment reaches the candidate zone up to half a slice's LoA extent
        // beyond its centre
        let reach = 0.5 * self.slice_span;
        let (zs, ze) = self.candidate_zone();
        let (a, e) = (zs - reach, ze + reach);
        let mut sum = 0.0;
        for p in 0..ps {
            // at the wrap, slot p of the next position is slot p + 1 at position 0
            let q = if wrap { p + 1 } else { p };
            for k in 0..ns {
                let idx = p * ns + k;
                let g0 = self.point_g0[idx];
                let g = g0 + phase * self.base_pitch;
                if g < a || g > e {
                    out[idx] = 0.0;
                    continue;
                }
                let v0 = (1.0 - s) * v[b00 + idx] + s * v[b01 + idx];
                let v1 = if q < ps {
                    let jdx = q * ns + k;
                    (1.0 - s) * v[b10 + jdx] + s * v[b11 + jdx]
                } else {
                    0.0
                };
                let x = (1.0 - t) * v0 + t * v1;
                out[idx] = x;
                sum += x;
            }
        }
        sum
    }

    /// The live points of the tables ([`LivePoints`], built on the first call).
    #[inline]
    fn live_points(&self) -> &LivePoints {
        self.live.0.get_or_init(|| LivePoints::of(self))
    }

    /// True when `lengths` holds one row per position (not empty: tables serialized before the
    /// edge-contact model carry none).
    fn has_position_lengths(&self) -> bool {
        self.lengths.len() == self.positions * self.pairs * self.slices && !self.lengths.is_empty()
    }

    /// LoA range of the contact candidates (A..E, or wider with extended contact on rounded tip
    /// edges).
    pub fn candidate_zone(&self) -> (f64, f64) {
        if self.candidate_end > self.candidate_start {
            (self.candidate_start, self.candidate_end)
        } else {
            (self.contact_start, self.contact_end)
        }
    }

    /// Static TE over one mesh cycle at force P (N positions).
    pub fn te_curve(&self, force: f64) -> Vec<f64> {
        (0..self.positions)
            .map(|i| self.static_te(i as f64 / self.positions as f64, force))
            .collect()
    }

    /// Mesh stiffness over one mesh cycle at force P.
    pub fn stiffness_curve(&self, force: f64) -> Vec<f64> {
        (0..self.positions)
            .map(|i| self.excitation(i as f64 / self.positions as f64, force).0)
            .collect()
    }

    /// Mean mesh stiffness over the cycle at force P (no allocation: the dynamics call it when the
    /// input torque changes).
    pub fn mean_stiffness(&self, force: f64) -> f64 {
        let n = self.positions;
        (0..n)
            .map(|i| self.interp_ij(&self.stiffness, i as f64 / n as f64, force))
            .sum::<f64>()
            / n as f64
    }
}

/// Amplitudes of mesh harmonics 1..=count of a periodic curve sampled uniformly over one cycle (DFT).
pub fn harmonic_amplitudes(curve: &[f64], count: usize) -> Vec<f64> {
    let n = curve.len() as f64;
    (1..=count)
        .map(|h| {
            let (mut re, mut im) = (0.0, 0.0);
            for (i, v) in curve.iter().enumerate() {
                let a = 2.0 * std::f64::consts::PI * h as f64 * i as f64 / n;
                re += v * a.cos();
                im += v * a.sin();
            }
            2.0 * (re * re + im * im).sqrt() / n
        })
        .collect()
}

/// Peak-to-peak value of a curve.
pub fn peak_to_peak(curve: &[f64]) -> f64 {
    let mx = curve.iter().cloned().fold(f64::MIN, f64::max);
    let mn = curve.iter().cloned().fold(f64::MAX, f64::min);
    mx - mn
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The AVX copy of the on-position interpolation pass gives the baseline x86-64 pass's values
    /// bit for bit, also for the zone bounds, NaN positions and −0 table values, and the branchy
    /// form `if inside { x } else { 0 }` of the same expressions.
    #[test]
    fn avx_interpolation_is_bit_identical() {
        let m = 203;
        let mut x = 0.618f64;
        let mut rand = move || {
            x = (x * 997.0 + 0.4321).fract();
            x
        };
        let mut g0: Vec<f64> = (0..m).map(|_| 0.1 * rand() - 0.02).collect();
        g0[3] = f64::NAN;
        let (a, e) = (0.01, 0.05);
        g0[5] = a;
        g0[6] = e;
        let row = |r: &mut dyn FnMut() -> f64| -> Vec<f64> {
            (0..m)
                .map(|k| if k % 17 == 0 { -0.0 } else { 1e4 * r() })
                .collect()
        };
        let (l0, l1, len) = (row(&mut rand), row(&mut rand), row(&mut rand));
        for s in [0.0, 0.3, 0.999, 1.0] {
            let rows = OnPosition {
                g0: &g0,
                g_phase: 0.0,
                zone: (a, e),
                s,
                loads: (&l0, &l1),
                lengths: &len,
            };
            let (mut la, mut ea) = (vec![1.0; m], vec![1.0; m]);
            rows.interpolate_impl(&mut la, &mut ea);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            let (mut lr, mut er) = (vec![0.0; m], vec![0.0; m]);
            for k in 0..m {
                let inside = !(g0[k] < a || g0[k] > e);
                let xl = ((1.0 - s) * l0[k] + s * l1[k]) + 0.0;
                let xe = ((1.0 - s) * len[k] + s * len[k]) + 0.0;
                lr[k] = if inside { xl } else { 0.0 };
                er[k] = if inside { xe } else { 0.0 };
            }
            assert_eq!(bits(&la), bits(&lr), "s = {s}");
            assert_eq!(bits(&ea), bits(&er), "s = {s}");
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx") {
                let (mut lb, mut eb) = (vec![1.0; m], vec![1.0; m]);
                unsafe { rows.interpolate_avx(&mut lb, &mut eb) };
                assert_eq!(bits(&la), bits(&lb), "s = {s}");
                assert_eq!(bits(&ea), bits(&eb), "s = {s}");
            }
        }
    }

    /// Σ (1 − c)·F over every point, in index order: [`MeshTables::lever_deficit`] as a pass
    /// over all points (the reference of its per-position lever lists).
    fn lever_deficit_all_points(t: &MeshTables, phase: f64, force: f64, out: &[f64]) -> f64 {
        let nl = t.load_levels.len();
        let (ps, ns) = (t.pairs, t.slices);
        let m = ps * ns;
        let (i0, i1, tt, wrap) = phase_bracket(t.positions, phase_fraction(phase));
        let (j, s, j1) = t.clamped_load_bracket(force);
        let (c0, c1) = (
            &t.levers[i0 * m..(i0 + 1) * m],
            &t.levers[i1 * m..(i1 + 1) * m],
        );
        let v = &t.loads;
        let mut deficit = 0.0;
        for p in 0..ps {
            let q = if wrap { p + 1 } else { p };
            for k in 0..ns {
                let idx = p * ns + k;
                if out[idx] == 0.0 {
                    continue;
                }
                let jdx = q * ns + k;
                let d0 = 1.0 - c0[idx];
                let d1 = if q < ps { 1.0 - c1[jdx] } else { 0.0 };
                if d0 == 0.0 && d1 == 0.0 {
                    continue;
                }
                let lo0 = (1.0 - s) * v[(i0 * nl + j) * m + idx] + s * v[(i0 * nl + j1) * m + idx];
                let lo1 = if q < ps {
                    (1.0 - s) * v[(i1 * nl + j) * m + jdx] + s * v[(i1 * nl + j1) * m + jdx]
                } else {
                    0.0
                };
                deficit += (1.0 - tt) * d0 * lo0 + tt * d1 * lo1;
            }
        }
        deficit
    }

    /// The lever deficit from the per-position lists of points with c ≠ 1 is the pass over all
    /// points bit for bit, at phases on and between the positions (the wrap included) and forces
    /// below, inside and above the load levels.
    #[test]
    fn lever_lists_give_the_deficit_of_all_points() {
        let mut p = Params::preset("yuan2025").unwrap();
        for (n, v) in [
            ("n_profile", 30.0),
            ("n_face", 8.0),
            ("mesh_positions", 32.0),
            ("load_levels", 6.0),
        ] {
            p.set(n, v).unwrap();
        }
        let geo = PairGeometry::new(&p).unwrap();
        let surfaces = Surfaces::new(&p, &geo).unwrap();
        let t = MeshTables::build(&p, &geo, &surfaces).unwrap();
        assert!(
            !t.levers.is_empty(),
            "the preset has tip edge contacts with c ≠ 1"
        );
        let m = t.pairs * t.slices;
        let (mut loads, mut lengths) = (vec![0.0; m + 1], vec![0.0; m + 1]);
        let top = *t.load_levels.last().unwrap();
        let mut nonzero = 0;
        for i in 0..4 * t.positions {
            let phase = i as f64 / (4 * t.positions) as f64 + if i % 3 == 0 { 0.0 } else { 1e-3 };
            for force in [0.3 * t.load_levels[0], 0.5 * top, 0.77 * top, 1.3 * top] {
                t.point_loads_lengths(phase, force, &mut loads, &mut lengths);
                let got = t.lever_deficit(phase, force, &loads);
                let want = lever_deficit_all_points(&t, phase, force, &loads);
                assert_eq!(
                    got.to_bits(),
                    want.to_bits(),
                    "phase {phase}, force {force}"
                );
                nonzero += (got != 0.0) as usize;
            }
        }
        assert!(nonzero > 20, "{nonzero} non-zero deficits");
    }

    #[test]
    fn harmonics_of_pure_cosine() {
        let c: Vec<f64> = (0..64)
            .map(|i| 3.0 * (2.0 * std::f64::consts::PI * 2.0 * i as f64 / 64.0).cos())
            .collect();
        let h = harmonic_amplitudes(&c, 3);
        assert!(h[0].abs() < 1e-12 && (h[1] - 3.0).abs() < 1e-12 && h[2].abs() < 1e-12);
    }

    #[test]
    fn phase_fraction_is_rem_euclid_bit_for_bit() {
        let mut xs = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            -3.0,
            1e-300,
            -1e-300,
            -1e-17,
            -f64::EPSILON / 4.0,
            1.0 - f64::EPSILON / 2.0,
            -(1.0 - f64::EPSILON / 2.0),
            2f64.powi(52) + 1.0,
            -2f64.powi(60),
            f64::MAX,
            f64::MIN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        // unwrapped phases of many revolutions, both signs
        let mut x = 0.123456789;
        for _ in 0..2000 {
            xs.push(x);
            xs.push(-x);
            x = if x > 1e17 {
                x * 1e-17 + 0.3
            } else {
                x * 1.37 + 0.01
            };
        }
        for x in xs {
            let (a, b) = (phase_fraction(x), x.rem_euclid(1.0));
            assert!(
                a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
                "{x:e}: {a:e} vs {b:e}"
            );
        }
    }

    #[test]
    fn phase_bracket_wraps() {
        assert_eq!(phase_bracket(4, 0.9), (3, 0, 0.6000000000000001, true));
        let (i, j, _, w) = phase_bracket(4, 0.3);
        assert_eq!((i, j, w), (1, 2, false));
    }
}
