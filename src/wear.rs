//! Dynamic wear of both flanks, Eqs. (8)–(16), on the flank-deviation grids of the surfaces.
//!
//! Representative tooth per gear (all teeth identical). In every internal time step each contact
//! point (pair slot p, slice k) moves along the line of action from g_old to g_new. Every flank
//! grid node of slice k that it crosses (g_old < g_node ≤ g_new, the pinion node at g = ρ₁, the
//! wheel node at g = L − ρ₂) receives the wear of one passage, Eq. (8) h = k(λ)·σ_H·s, evaluated
//! with the point load linearly interpolated to the crossing moment (dynamic load from the LTCA
//! tables at the dynamic mesh force of both step ends).
//!
//! Passage counting: over one mesh period the pair slots together sweep every flank point once.
//! A pinion revolution has z₁ mesh periods, so each crossing is 1/z₁ of a passage of the
//! representative pinion tooth and 1/z₂ of one of the wheel tooth; with the wear acceleration A
//! (physical revolutions per simulated one) the weights are A/z₁ and A/z₂. After N pinion
//! revolutions every pinion point has N passages and every wheel point N·z₁/z₂.
//!
//! Per node constants (recomputed at each surface update, Eq. 16) make a crossing O(1) with one
//! powf: σ_H = c_p·√w, a = c_a·√w (Hertz), s = 2aλ_slide (Eqs. 9–12 with R = ρ − e),
//! film ratio λ = c_f·ω_p^0.7·w^−0.13 (Eqs. 14–15; ω_p^0.7 once per step), k(λ) by Eq. (13).
//! Any motion (coupled interfaces, reversed torque): [`WearModel::accumulate_sweep`] counts the
//! passages from the angle swept (forward, backward, none at standstill) and takes the sliding from
//! the actual speeds. The rig's forward drive keeps the precomputed schedule below.
//! Simplification (rig schedule): the velocities of Eq. (11) use the nominal input speed (the vibratory speed is
//! neglected); the entrainment speed is u = (v_p + v_g)/2 with the transverse profile velocities of
//! Eq. (11), as in the paper.

use crate::geometry::PairGeometry;
use crate::params::Params;
use crate::surface::{FlankGrid, Surfaces};
use crate::tribology as tri;
use crate::wear_edge::{
    EdgeEvent, EdgeStep, EdgeZone, LatestFields, PlannedStep, PointMotion, book_all,
};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Per-node constants and the latest-passage fields of one gear's flank grid.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct GearNodes {
    /// Nodes in ascending LoA coordinate: g_j = g_lo + j·dg. Profile index i = j (pinion) or
    /// n − 1 − j (wheel).
    pub g_lo: f64,
    pub dg: f64,
    pub reversed: bool,
    pub n_profile: usize,
    pub n_face: usize,
    /// Teeth of this gear (passage weight A/z).
    pub teeth: f64,
    /// Sliding coefficient λ_p or λ_g (Eq. 10) per node at the kinematic speed ratio.
    pub slide: Vec<f64>,
    /// Ratio R_mate/R_own of the transverse curvature radii R = ρ − e at the node (Eq. 12), for
    /// the sliding coefficient at the actual speeds ([`WearModel::accumulate_sweep`]).
    #[serde(default)]
    pub radius_ratio: Vec<f64>,
    /// σ_H = c_p·√w and a = c_a·√w.
    pub c_p: Vec<f64>,
    pub c_a: Vec<f64>,
    /// Film ratio λ = c_f·ω_p^0.7·w^−0.13.
    pub c_f: Vec<f64>,
    /// c_f^(1/0.13): λ < ½ ⟺ w > c_w·(2ω_p^0.7)^(1/0.13), λ ≥ 4 ⟺ w ≤ c_w·(ω_p^0.7/4)^(1/0.13)
    /// (lets a crossing in the boundary or full-film regime skip the powf; exact).
    pub c_w: Vec<f64>,
    /// Contact stress [Pa], sliding distance [m] and wear coefficient [m²/N] of the latest passage.
    pub stress: Vec<f64>,
    pub sliding: Vec<f64>,
    pub coefficient: Vec<f64>,
    /// LoA range [A′, E′] of the contacts on both involutes [m]: only nodes inside it are passed
    /// by a contact on the line of action (beyond it the contact is on a tip edge and is booked
    /// where it is, `wear_edge`).
    #[serde(default = "unbounded")]
    pub involute: [f64; 2],
}

fn unbounded() -> [f64; 2] {
    [f64::NEG_INFINITY, f64::INFINITY]
}

/// One precomputed node crossing of the periodic schedule: in the step starting at step index s,
/// the contact point with load index `old` (start of step) / `new` (end of step; the slot shifts
/// at the wrap, index `m` = zero slot if it left) crosses node `node` of `gear` (0 pinion, 1 wheel)
/// at fraction `frac` of the step.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Crossing {
    pub old: u32,
    pub new: u32,
    pub node: u32,
    pub gear: u8,
    pub frac: f64,
}

/// Wear model state (constants + latest-passage fields for both gears).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct WearModel {
    pub pinion: GearNodes,
    pub wheel: GearNodes,
    /// Slice width Δb and cos β_b (line load w = F cos β_b / Δb).
    pub slice_width: f64,
    pub cos_bb: f64,
    /// LoA position of slot 0 at step 0 for each slice: g = g0[k] + m·dg_step, m = step + p·spm.
    pub g0: Vec<f64>,
    pub dg_step: f64,
    pub steps_per_mesh: usize,
    /// Crossings counted since construction (diagnostics and tests).
    pub crossings: u64,
    /// Crossing schedule of each step index within the mesh period (the geometry of the sweep is
    /// periodic with the mesh period, so it is precomputed once).
    pub schedule: Vec<Vec<Crossing>>,
    /// nf zeros: the load/length row of a slot outside the tables (`accumulate_sweep`).
    zero_row: Vec<f64>,
    /// The tip edge contacts (pinion edge after E′, wheel edge before A′), booked where they are.
    #[serde(default)]
    pub edges: Vec<EdgeZone>,
    /// The speed powers of the last speed seen (not state: recomputed after a restore).
    #[serde(skip)]
    powers: PowersCache,
    /// The load-independent part of the tip edge bookings of every step index (derived from the
    /// zones and the grids: built by [`WearModel::new`], rebuilt after a restore).
    #[serde(skip)]
    edge_plan: EdgePlanCache,
    /// The `schedule` with the crossings of both gears' nodes at the same moment of the same
    /// point merged (derived from `schedule`: built by [`WearModel::new`], rebuilt after a
    /// restore).
    #[serde(skip)]
    twin_plan: TwinPlanCache,
    /// The contact stress constants of every step index's contact points
    /// ([`WearModel::stress_max`]; derived from the zones and the applied wear, which change only
    /// with a new model: built on first use).
    #[serde(skip)]
    stress_plan: StressPlanCache,
}

/// Crossings of a pinion and a wheel node by one point at one moment (the same `old`, `new` and
/// `frac` bit for bit): the load, length and line load are interpolated once for both.
#[derive(Clone, Copy, Debug, PartialEq)]
struct TwinCrossing {
    old: u32,
    new: u32,
    frac: f64,
    /// The pinion and the wheel node.
    node: [PlannedNode; 2],
}

/// A crossed node's field index and constants, copied from its [`GearNodes`] into the plan so
/// that a step reads them in sequence (the same values: the plan is rebuilt with the constants).
#[derive(Clone, Copy, Debug, PartialEq)]
struct PlannedNode {
    c_w: f64,
    c_p: f64,
    c_a: f64,
    c_f: f64,
    slide: f64,
    idx: u32,
}

impl PlannedNode {
    fn of(nodes: &GearNodes, idx: u32) -> PlannedNode {
        let i = idx as usize;
        PlannedNode {
            c_w: nodes.c_w[i],
            c_p: nodes.c_p[i],
            c_a: nodes.c_a[i],
            c_f: nodes.c_f[i],
            slide: nodes.slide[i],
            idx,
        }
    }
}

/// A crossing without a twin: [`Crossing`] with its node's constants.
#[derive(Clone, Copy, Debug, PartialEq)]
struct SingleCrossing {
    old: u32,
    new: u32,
    frac: f64,
    gear: u8,
    node: PlannedNode,
}

/// The crossings of each step index as twins and single crossings. Within a step every node is
/// crossed at most once (checked when built; otherwise all crossings stay single, in the
/// schedule's order), so the order of the bookings does not change any value.
#[derive(Clone, Debug, PartialEq)]
struct TwinPlan {
    /// Step s: `twins[steps[s][0]..steps[s][1]]`, `singles[steps[s][2]..steps[s][3]]`.
    steps: Vec<[u32; 4]>,
    twins: Vec<TwinCrossing>,
    singles: Vec<SingleCrossing>,
    /// 1 + the largest load slot index (old or new) and node index (pinion, wheel) of any
    /// crossing: the fields a step reads must be at least this long (checked once per step).
    slots_needed: usize,
    nodes_needed: [usize; 2],
}

impl TwinPlan {
    /// The plan of `schedule` with the constants of the `gears`' nodes (pinion, wheel).
    fn of(schedule: &[Vec<Crossing>], gears: [&GearNodes; 2]) -> TwinPlan {
        let n: usize = schedule.iter().map(Vec::len).sum();
        let longest = schedule.iter().map(Vec::len).max().unwrap_or(0);
        // the twins of each step (indices into it), then exact buffers
        let mut twins_of: Vec<Vec<(usize, usize)>> = Vec::with_capacity(schedule.len());
        let mut nodes: Vec<(u8, u32)> = Vec::with_capacity(longest);
        let mut wheel: Vec<(u32, u32, u64, usize)> = Vec::with_capacity(longest);
        let mut pinion: Vec<(u32, u32, u64, usize)> = Vec::with_capacity(longest);
        let mut n_twins = 0;
        for cs in schedule {
            let key = |c: &Crossing| (c.old, c.new, c.frac.to_bits());
            nodes.clear();
            nodes.extend(cs.iter().map(|c| (c.gear, c.node)));
            nodes.sort_unstable();
            let unique = nodes.windows(2).all(|w| w[0] != w[1]);
            // one gear's crossings of the step by key, with their index in it
            let by_key =
                |gear: u8, out: &mut Vec<(u32, u32, u64, usize)>| {
                    out.clear();
                    out.extend(cs.iter().enumerate().filter(|(_, c)| c.gear == gear).map(
                        |(i, c)| {
                            let (a, b, f) = key(c);
                            (a, b, f, i)
                        },
                    ));
                    out.sort_unstable();
                };
            by_key(1, &mut wheel);
            by_key(0, &mut pinion);
            // a point crosses a node once: keys repeat within a gear only if two nodes share a
            // position (then nothing is paired)
            let keys_unique = |v: &[(u32, u32, u64, usize)]| {
                v.windows(2)
                    .all(|w| (w[0].0, w[0].1, w[0].2) != (w[1].0, w[1].1, w[1].2))
            };
            let wheel_keys_unique = keys_unique(&wheel) && keys_unique(&pinion);
            let mut twins = Vec::new();
            if unique && wheel_keys_unique {
                for (i, c) in cs.iter().enumerate().filter(|(_, c)| c.gear == 0) {
                    let (a, b, f) = key(c);
                    let at = wheel.partition_point(|w| (w.0, w.1, w.2) < (a, b, f));
                    if let Some(&(wa, wb, wf, wi)) = wheel.get(at) {
                        if (wa, wb, wf) == (a, b, f) {
                            twins.push((i, wi));
                        }
                    }
                }
            }
            n_twins += twins.len();
            twins_of.push(twins);
        }
        let mut plan = TwinPlan {
            steps: Vec::with_capacity(schedule.len()),
            twins: Vec::with_capacity(n_twins),
            singles: Vec::with_capacity(n - 2 * n_twins),
            slots_needed: 0,
            nodes_needed: [0; 2],
        };
        for c in schedule.iter().flatten() {
            plan.slots_needed = plan.slots_needed.max(c.old.max(c.new) as usize + 1);
            let g = &mut plan.nodes_needed[(c.gear as usize).min(1)];
            *g = (*g).max(c.node as usize + 1);
        }
        let mut used = Vec::with_capacity(longest);
        for (cs, twins) in schedule.iter().zip(&twins_of) {
            let (t0, s0) = (plan.twins.len() as u32, plan.singles.len() as u32);
            used.clear();
            used.resize(cs.len(), false);
            for &(i, wi) in twins {
                used[i] = true;
                used[wi] = true;
                let c = &cs[i];
                plan.twins.push(TwinCrossing {
                    old: c.old,
                    new: c.new,
                    frac: c.frac,
                    node: [
                        PlannedNode::of(gears[0], c.node),
                        PlannedNode::of(gears[1], cs[wi].node),
                    ],
                });
            }
            plan.singles
                .extend(
                    cs.iter()
                        .zip(&used)
                        .filter(|(_, u)| !**u)
                        .map(|(c, _)| SingleCrossing {
                            old: c.old,
                            new: c.new,
                            frac: c.frac,
                            gear: c.gear,
                            node: PlannedNode::of(gears[c.gear as usize], c.node),
                        }),
                );
            plan.steps
                .push([t0, plan.twins.len() as u32, s0, plan.singles.len() as u32]);
        }
        plan
    }
}

/// What the contact stress of a point is at a step index ([`StressPlan`]).
#[derive(Clone, Copy, Debug, PartialEq)]
enum StressKind {
    /// Outside the flanks' radii (no contact stress).
    None,
    /// On a tip edge zone: σ = c_p·√w.
    Edge,
    /// On the line of action: Hertz on the normal radius r_n.
    Flank,
}

/// The load-independent part of [`WearModel::stress_max`] for every step index s of the mesh
/// period and contact point (pair slot p, slice k; index (s·pairs + p)·nf + k): the kind and its
/// constant (c_p of the edge zone, or r_n), computed with the expressions of
/// [`WearModel::stress_max_with`].
#[derive(Debug)]
struct StressPlan {
    pairs: usize,
    kind: Vec<StressKind>,
    value: Vec<f64>,
}

/// The cached [`StressPlan`] (derived data: any two compare equal).
#[derive(Clone, Debug, Default)]
struct StressPlanCache(std::sync::OnceLock<Arc<StressPlan>>);

impl PartialEq for StressPlanCache {
    fn eq(&self, _: &StressPlanCache) -> bool {
        true
    }
}

/// The cached [`TwinPlan`] (derived data: any two compare equal).
#[derive(Clone, Debug, Default)]
struct TwinPlanCache(Option<Arc<TwinPlan>>);

impl PartialEq for TwinPlanCache {
    fn eq(&self, _: &TwinPlanCache) -> bool {
        true
    }
}

/// One contact point's planned edge booking in one zone (see [`EdgePlan`]).
#[derive(Clone, Copy, Debug, PartialEq)]
struct EdgePoint {
    /// Load/length indices at the start and the end of the step (the slot shifts at the wrap).
    old: u32,
    new: u32,
    zone: u32,
    slice: u32,
    /// Its events `events[start..end]`.
    start: u32,
    end: u32,
}

/// The tip edge bookings of the rig's forward drive, precomputed per step index within the mesh
/// period: for each step the points (slot, slice) whose motion reaches a zone, in the order the
/// direct evaluation books them (points by slot and slice, zones in order), and their
/// [`EdgeEvent`]s. Only the load and length interpolation, the powers of w and the booking are
/// left to the step.
#[derive(Clone, Debug, PartialEq)]
struct EdgePlan {
    /// Slots the plan was built for.
    pairs: usize,
    /// Points of step index s: `points[steps[s].0..steps[s].1]`.
    steps: Vec<(u32, u32)>,
    points: Vec<EdgePoint>,
    events: Vec<EdgeEvent>,
    /// (ds, arc nodes) of each zone's edge arc ([`EdgeZone::arc_of`]).
    arcs: Vec<(f64, usize)>,
}

/// The cached [`EdgePlan`] (derived data: not part of the model's value, any two compare equal).
#[derive(Clone, Debug, Default)]
struct EdgePlanCache(Option<Arc<EdgePlan>>);

impl PartialEq for EdgePlanCache {
    fn eq(&self, _: &EdgePlanCache) -> bool {
        true
    }
}

/// The cached [`SpeedPowers`]: not part of the model's value (any two compare equal).
#[derive(Clone, Copy, Debug, Default)]
struct PowersCache(Option<SpeedPowers>);

impl PartialEq for PowersCache {
    fn eq(&self, _: &PowersCache) -> bool {
        true
    }
}

/// ω^0.7 (Eq. 15) and the film-regime limits in w per unit c_w (see [`GearNodes::c_w`]) at one
/// speed: three powf, kept for the last speed (it changes only with the input speed in the rig).
#[derive(Clone, Copy, Debug)]
struct SpeedPowers {
    omega: f64,
    omega07: f64,
    w_boundary: f64,
    w_full_film: f64,
}

impl SpeedPowers {
    fn new(omega: f64) -> SpeedPowers {
        let omega07 = omega.powf(0.7);
        SpeedPowers {
            omega,
            omega07,
            w_boundary: (2.0 * omega07).powf(1.0 / 0.13),
            w_full_film: (omega07 / 4.0).powf(1.0 / 0.13),
        }
    }
}

/// Node constants at one flank point. `own`/`other` are the transverse curvature radii R = ρ − e of
/// the observed gear and its mate, `ratio` = ω_other/ω_own.
#[derive(Clone, Copy, Debug)]
pub struct NodeConstants {
    pub slide: f64,
    pub c_p: f64,
    pub c_a: f64,
    pub c_f: f64,
}

/// Wear sampling (`wear.sample_interval` = m): true if mesh cycle `cycle` is booked. One cycle of
/// each block of m consecutive cycles (cycles b·m … b·m + m − 1) is booked, with weight m, at a
/// place in the block drawn from the block index b by a fixed hash (stratified sampling): so the
/// booked cycles stand for all cycles without bias also when the load repeats every m cycles or
/// the start of the run differs from the rest, and the result depends on the cycle count only.
/// m = 1: every cycle.
pub fn sampled_cycle(cycle: i64, m: u32) -> bool {
    if m <= 1 {
        return true;
    }
    let m = m as i64;
    let block = cycle.div_euclid(m);
    cycle.rem_euclid(m) == (splitmix64(block as u64) % m as u64) as i64
}

/// SplitMix64 (Steele, Lea & Flood 2014): a fixed, well-mixed hash of `x`.
fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Per-node constants (pure): sliding coefficient (Eqs. 10–12), Hertz factors and film factor
/// (Eqs. 14–15) for transverse radii R_own, R_other, speeds ω_own = ω_own_rel·ω_p.
pub fn node_constants(
    p: &Params,
    cos_bb: f64,
    r_own: f64,
    r_other: f64,
    w_own_rel: f64,
    w_other_rel: f64,
) -> NodeConstants {
    let v_own = w_own_rel * r_own;
    let v_other = w_other_rel * r_other;
    let (slide, _) = tri::sliding_coefficients(v_own, v_other);
    let r_n = crate::contact::equivalent_radius(r_own, r_other) / cos_bb;
    let e_star = crate::contact::contact_modulus(p.young_modulus, p.poisson_ratio);
    let e_prime = tri::dowson_modulus(p.young_modulus, p.poisson_ratio);
    let c_p = crate::contact::max_pressure(1.0, r_n, e_star);
    let c_a = crate::contact::half_width(1.0, r_n, e_star);
    // film per unit ω_p^0.7 and unit W^-0.13
    let u_rel = 0.5 * (v_own + v_other);
    // η, α at the oil temperature (exactly the parameters' values at the reference temperature)
    let lub = tri::Lubricant::new(&p.lubricant);
    let h1 = tri::film_thickness(
        lub.pressure_viscosity(p.oil_temperature),
        lub.dynamic(p.oil_temperature),
        u_rel,
        e_prime,
        r_n,
        1.0,
    );
    let c_f = tri::film_ratio(h1, p.pinion.roughness_rq, p.wheel.roughness_rq);
    NodeConstants {
        slide,
        c_p,
        c_a,
        c_f,
    }
}

impl WearModel {
    /// Rescale the film factors of every node by `r` (a new oil temperature: the film of Eq. 15
    /// scales with α^0.54·η^0.7, [`tri::film_lubricant_factor`]); c_w follows as r^(1/0.13).
    /// O(nodes), off the step path.
    pub fn scale_film(&mut self, r: f64) {
        let rw = r.powf(1.0 / 0.13);
        for g in [&mut self.pinion, &mut self.wheel] {
            g.c_f.iter_mut().for_each(|c| *c *= r);
            g.c_w.iter_mut().for_each(|c| *c *= rw);
        }
        // the tip edge contacts' film too, and the edge plan's copies of it
        for z in &mut self.edges {
            z.c_f.iter_mut().for_each(|c| *c *= r);
        }
        if let Some(plan) = self.edge_plan.0.as_mut() {
            for e in &mut Arc::make_mut(plan).events {
                e.c_f *= r;
                e.c_w *= rw;
            }
        }
        // the plan carries the node constants
        self.twin_plan = TwinPlanCache(Some(Arc::new(self.new_twin_plan())));
    }

    /// The [`TwinPlan`] of the schedule with the current node constants.
    fn new_twin_plan(&self) -> TwinPlan {
        TwinPlan::of(&self.schedule, [&self.pinion, &self.wheel])
    }
}

/// Result of one passage at a node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Passage {
    pub stress: f64,
    pub sliding: f64,
    pub coefficient: f64,
    /// Wear depth of one full passage [m].
    pub depth: f64,
}

/// One passage at line load w (Eqs. 8, 9, 13): σ_H, s, k and h. One powf.
#[inline]
pub fn passage(c: &NodeConstants, w: f64, omega07: f64, k0: f64) -> Passage {
    let lambda = c.c_f * omega07 * w.powf(-0.13);
    passage_with_coefficient(c, w, tri::priest_taylor(lambda, k0))
}

/// One passage with a known wear coefficient k.
#[inline]
pub fn passage_with_coefficient(c: &NodeConstants, w: f64, coefficient: f64) -> Passage {
    let sw = w.sqrt();
    let stress = c.c_p * sw;
    let sliding = tri::sliding_distance(c.c_a * sw, c.slide);
    Passage {
        stress,
        sliding,
        coefficient,
        depth: tri::archard_depth(coefficient, stress, sliding),
    }
}

/// First candidate node of a point leaving u_old (node coordinates u = (g − g_lo)/dg): the
/// smallest integer > u_old moving forward, the largest < u_old moving backward.
#[inline(always)]
fn first_candidate<const FORWARD: bool>(u_old: f64) -> i64 {
    if FORWARD {
        fast_floor(u_old) + 1
    } else {
        -fast_floor(-u_old) - 1
    }
}

/// True if the point moving to u_new reaches its first candidate node `first`.
#[inline(always)]
fn reaches<const FORWARD: bool>(first: i64, u_new: f64) -> bool {
    if FORWARD {
        first as f64 <= u_new
    } else {
        first as f64 >= u_new
    }
}

/// Node index range j ∈ [lo, hi] of a grid of n nodes reached by a point moving from u_old to
/// u_new, whose first candidate `first` it reaches: u_old < j ≤ u_new forward, u_new ≤ j < u_old
/// backward (empty: lo > hi).
#[inline(always)]
fn reached_range<const FORWARD: bool>(first: i64, u_new: f64, nodes: (i64, i64)) -> (i64, i64) {
    let (lo, hi) = if FORWARD {
        (first, fast_floor(u_new))
    } else {
        (-fast_floor(-u_new), first)
    };
    (lo.max(nodes.0), hi.min(nodes.1))
}

/// Row p (n values) of a slot table `l` (index p·n + k), `zero` (n zeros) outside the `pairs`
/// slots.
#[inline]
fn slot_row<'a>(l: &'a [f64], zero: &'a [f64], p: i64, pairs: usize, n: usize) -> &'a [f64] {
    if p >= 0 && (p as usize) < pairs {
        &l[p as usize * n..(p as usize + 1) * n]
    } else {
        zero
    }
}

/// floor(x) for |x| < 2^62 without the libm call (exact).
#[inline]
fn fast_floor(x: f64) -> i64 {
    let t = x as i64;
    if (t as f64) > x { t - 1 } else { t }
}

impl GearNodes {
    #[inline]
    fn profile_index(&self, j: usize) -> usize {
        if self.reversed {
            self.n_profile - 1 - j
        } else {
            j
        }
    }
    /// Nodes j_min..=j_max inside the involute contact range [A′, E′] (all for older states).
    #[inline]
    fn involute_nodes(&self) -> (i64, i64) {
        let n = self.n_profile as i64;
        let u = |g: f64| (g - self.g_lo) / self.dg;
        let lo = if self.involute[0].is_finite() {
            ((u(self.involute[0]) - 1e-9).ceil() as i64).max(0)
        } else {
            0
        };
        let hi = if self.involute[1].is_finite() {
            ((u(self.involute[1]) + 1e-9).floor() as i64).min(n - 1)
        } else {
            n - 1
        };
        (lo, hi)
    }

    /// Node index range j ∈ [lo, hi] crossed by (g_old, g_new] (nodes in the involute range).
    #[inline]
    fn crossed(&self, g_old: f64, g_new: f64) -> (usize, usize) {
        let (jl, jh) = self.involute_nodes();
        let lo = (((g_old - self.g_lo) / self.dg).floor() + 1.0).max(jl as f64);
        let hi = ((g_new - self.g_lo) / self.dg).floor().min(jh as f64);
        if hi < lo || hi < 0.0 {
            (1, 0)
        } else {
            (lo as usize, hi as usize)
        }
    }
}

impl WearModel {
    /// Build the per-node constants from the current surfaces (applied wear reduces the curvature
    /// radii, Eq. 16), the crossing schedule and its plans.
    pub fn new(p: &Params, geo: &PairGeometry, s: &Surfaces) -> WearModel {
        let mut w = WearModel::new_constants(p, geo, s);
        w.plan_crossings(s, geo);
        w
    }

    /// The first part of [`WearModel::new`]: the node constants and the tip edge zones, without
    /// the crossing schedule and its plans ([`WearModel::plan_crossings`] completes it; a lagged
    /// update builds the two parts as two units).
    pub fn new_constants(p: &Params, geo: &PairGeometry, s: &Surfaces) -> WearModel {
        let nf = s.pinion.n_face();
        let np = s.pinion.n_profile();
        let l = geo.line_of_action_length;
        let cos_bb = geo.base_helix_angle.cos();
        let ratio = geo.pinion.teeth as f64 / geo.wheel.teeth as f64; // ω_g/ω_p
        let mk = |grid: &FlankGrid, mate: &FlankGrid, pinion: bool| -> GearNodes {
            let n = np * nf;
            let (mut slide, mut c_p, mut c_a, mut c_f, mut c_w) = (
                vec![0.0; n],
                vec![0.0; n],
                vec![0.0; n],
                vec![0.0; n],
                vec![0.0; n],
            );
            let mut radius_ratio = vec![0.0; n];
            for i in 0..np {
                let rho = grid.roll[i];
                let rho_mate = l - rho;
                for k in 0..nf {
                    let idx = i * nf + k;
                    let r_own = rho - grid.wear_applied[idx];
                    let r_other = rho_mate - mate.applied_wear_at(rho_mate, k);
                    let (wo, wm) = if pinion { (1.0, ratio) } else { (ratio, 1.0) };
                    let c = node_constants(p, cos_bb, r_own, r_other, wo, wm);
                    radius_ratio[idx] = r_other / r_own;
                    slide[idx] = c.slide;
                    c_p[idx] = c.c_p;
                    c_a[idx] = c.c_a;
                    c_f[idx] = c.c_f;
                    c_w[idx] = c.c_f.powf(1.0 / 0.13);
                }
            }
            let dr = (grid.roll[np - 1] - grid.roll[0]) / (np - 1) as f64;
            let g_lo = if pinion {
                grid.roll[0]
            } else {
                l - grid.roll[np - 1]
            };
            GearNodes {
                g_lo,
                dg: dr,
                reversed: !pinion,
                n_profile: np,
                n_face: nf,
                teeth: if pinion {
                    geo.pinion.teeth as f64
                } else {
                    geo.wheel.teeth as f64
                },
                slide,
                radius_ratio,
                c_p,
                c_a,
                c_f,
                c_w,
                stress: vec![0.0; n],
                sliding: vec![0.0; n],
                coefficient: vec![0.0; n],
                involute: [geo.contact_start_involute(), geo.contact_end_involute()],
            }
        };
        let spm = p.steps_per_mesh as usize;
        let g0: Vec<f64> = s
            .pinion
            .face
            .iter()
            .map(|&z| geo.contact_position(0.0, 0, z))
            .collect();
        let zero_row = vec![0.0; g0.len()];
        WearModel {
            pinion: mk(&s.pinion, &s.wheel, true),
            wheel: mk(&s.wheel, &s.pinion, false),
            slice_width: geo.face_width / nf as f64,
            cos_bb,
            g0,
            dg_step: geo.base_pitch / spm as f64,
            steps_per_mesh: spm,
            crossings: 0,
            schedule: Vec::new(),
            zero_row,
            powers: PowersCache(None),
            edge_plan: EdgePlanCache(None),
            twin_plan: TwinPlanCache(None),
            stress_plan: StressPlanCache::default(),
            edges: [1usize, 0]
                .into_iter()
                .filter_map(|g| EdgeZone::new(p, geo, s, g))
                .collect(),
        }
    }

    /// The second part of [`WearModel::new`]: the crossing schedule of every step index and its
    /// twin and tip edge plans, from the model's nodes and zones and the surfaces `s`.
    pub fn plan_crossings(&mut self, s: &Surfaces, geo: &PairGeometry) {
        self.schedule = (0..self.steps_per_mesh)
            .map(|k| self.build_schedule(k, geo.pair_slots()))
            .collect();
        self.twin_plan = TwinPlanCache(Some(Arc::new(self.new_twin_plan())));
        if !self.edges.is_empty() {
            let plan = self.build_edge_plan(s, geo.pair_slots());
            self.edge_plan = EdgePlanCache(Some(Arc::new(plan)));
        }
    }

    /// The [`EdgePlan`] of every step index for `pairs` slots (pure in the zones, the slot
    /// positions and the grids' node layout).
    fn build_edge_plan(&self, s: &Surfaces, pairs: usize) -> EdgePlan {
        let nf = self.g0.len();
        let spm = self.steps_per_mesh;
        let zero = pairs * nf;
        let dg = self.dg_step;
        let grids = |z: &EdgeZone| {
            if z.gear == 0 {
                (&s.pinion, &s.wheel)
            } else {
                (&s.wheel, &s.pinion)
            }
        };
        // two passes: count, then fill buffers of the exact size (no growth, no shrinking copy)
        let (mut n_points, mut n_events) = (0, 0);
        let (mut steps, mut points, mut events) = (Vec::new(), Vec::new(), Vec::new());
        for pass in 0..2 {
            if pass == 1 {
                steps = Vec::with_capacity(spm);
                points = Vec::with_capacity(n_points);
                events = Vec::with_capacity(n_events);
            }
            let mut scratch = Vec::new();
            for s_old in 0..spm {
                let wrap = s_old + 1 == spm;
                let first = points.len() as u32;
                for p in 0..pairs {
                    for k in 0..nf {
                        let old = p * nf + k;
                        let new = if !wrap {
                            old
                        } else if p + 1 < pairs {
                            old + nf
                        } else {
                            zero
                        };
                        let g = self.position(s_old, p, k);
                        let g = [g, g + dg];
                        let (lo, hi) = (g[0].min(g[1]), g[0].max(g[1]));
                        for (zi, z) in self.edges.iter().enumerate() {
                            let (zlo, zhi) = z.range();
                            if hi < zlo || lo > zhi {
                                continue;
                            }
                            let (own, mate) = grids(z);
                            let out = if pass == 0 {
                                scratch.clear();
                                &mut scratch
                            } else {
                                &mut events
                            };
                            let start = out.len();
                            z.plan(own, mate, k, g, out);
                            let end = out.len();
                            if end == start {
                                continue;
                            }
                            if pass == 0 {
                                n_points += 1;
                                n_events += end - start;
                                continue;
                            }
                            points.push(EdgePoint {
                                old: old as u32,
                                new: new as u32,
                                zone: zi as u32,
                                slice: k as u32,
                                start: start as u32,
                                end: end as u32,
                            });
                        }
                    }
                }
                steps.push((first, points.len() as u32));
            }
        }
        let arcs = self
            .edges
            .iter()
            .map(|z| {
                let (_, ds, na) = z.arc_of(grids(z).0);
                (ds, na)
            })
            .collect();
        EdgePlan {
            pairs,
            steps,
            points,
            events,
            arcs,
        }
    }

    /// Crossings of the step starting at step index `s_old` (see [`Crossing`]).
    fn build_schedule(&self, s_old: usize, pairs: usize) -> Vec<Crossing> {
        let nf = self.g0.len();
        let wrap = s_old + 1 == self.steps_per_mesh;
        let zero = (pairs * nf) as u32;
        let mut out = Vec::new();
        for (gear, nodes) in [(0u8, &self.pinion), (1u8, &self.wheel)] {
            for p in 0..pairs {
                for k in 0..nf {
                    let m = s_old + p * self.steps_per_mesh;
                    let go = self.g0[k] + m as f64 * self.dg_step;
                    let gn = self.g0[k] + (m + 1) as f64 * self.dg_step;
                    let (lo, hi) = nodes.crossed(go, gn);
                    if lo > hi {
                        continue;
                    }
                    let new = if wrap {
                        if p + 1 < pairs {
                            ((p + 1) * nf + k) as u32
                        } else {
                            zero
                        }
                    } else {
                        (p * nf + k) as u32
                    };
                    for j in lo..=hi {
                        let gj = nodes.g_lo + j as f64 * nodes.dg;
                        out.push(Crossing {
                            old: (p * nf + k) as u32,
                            new,
                            node: (nodes.profile_index(j) * nf + k) as u32,
                            gear,
                            frac: (gj - go) / (gn - go),
                        });
                    }
                }
            }
        }
        out.sort_by_key(|c| (c.gear, c.node));
        out
    }

    /// [`SpeedPowers`] at ω (bit for bit those of `SpeedPowers::new(ω)`), cached for the last ω.
    #[inline]
    fn speed_powers(&mut self, omega: f64) -> SpeedPowers {
        match self.powers.0 {
            Some(p) if p.omega.to_bits() == omega.to_bits() => p,
            _ => {
                let p = SpeedPowers::new(omega);
                self.powers = PowersCache(Some(p));
                p
            }
        }
    }

    /// Rebuild the node constants after a surface update, keeping the latest-passage fields.
    pub fn rebuild(&mut self, p: &Params, geo: &PairGeometry, s: &Surfaces) {
        // the derived plans are rebuilt: free the old ones first (lower peak memory)
        self.edge_plan = EdgePlanCache(None);
        self.twin_plan = TwinPlanCache(None);
        self.adopt_constants(WearModel::new(p, geo, s));
    }

    /// [`WearModel::rebuild`] with the fresh model `WearModel::new(p, geo, s)` built beforehand
    /// (off the step path, `crate::surface_update`): its constants and derived plans, this model's
    /// latest-passage fields and crossing count.
    pub fn adopt_constants(&mut self, mut fresh: WearModel) {
        std::mem::swap(&mut fresh.pinion.stress, &mut self.pinion.stress);
        std::mem::swap(&mut fresh.pinion.sliding, &mut self.pinion.sliding);
        std::mem::swap(&mut fresh.pinion.coefficient, &mut self.pinion.coefficient);
        std::mem::swap(&mut fresh.wheel.stress, &mut self.wheel.stress);
        std::mem::swap(&mut fresh.wheel.sliding, &mut self.wheel.sliding);
        std::mem::swap(&mut fresh.wheel.coefficient, &mut self.wheel.coefficient);
        for (f, o) in fresh.edges.iter_mut().zip(self.edges.iter_mut()) {
            if f.gear == o.gear && f.stress.len() == o.stress.len() {
                std::mem::swap(&mut f.stress, &mut o.stress);
                std::mem::swap(&mut f.sliding, &mut o.sliding);
                std::mem::swap(&mut f.coefficient, &mut o.coefficient);
            }
        }
        fresh.crossings = self.crossings;
        *self = fresh;
    }

    /// LoA position of slot p, slice k at internal step index s within the mesh period.
    #[inline]
    pub fn position(&self, step_in_mesh: usize, pair: usize, k: usize) -> f64 {
        self.g0[k] + (step_in_mesh + pair * self.steps_per_mesh) as f64 * self.dg_step
    }

    /// Accumulate the wear of one internal step from step index `s_old` (within the mesh period) to
    /// the next. `loads_old` are the point loads at the start of the step (indexed by the slots of
    /// phase s_old), `loads_new` at its end (slots of the new phase); both have one extra trailing
    /// zero entry (the slot that left). `lengths_old`/`lengths_new` are the points' effective face
    /// lengths from the LTCA tables (same layout; `MeshTables::point_lengths`), so that the line
    /// load w = F·cos β_b/length is the LTCA's. Returns true if the live wear since the last
    /// surface update reached `threshold` somewhere.
    #[allow(clippy::too_many_arguments)]
    pub fn accumulate_step(
        &mut self,
        surfaces: &mut Surfaces,
        s_old: usize,
        loads_old: &[f64],
        loads_new: &[f64],
        lengths_old: &[f64],
        lengths_new: &[f64],
        omega_p: f64,
        k0: f64,
        acceleration: f64,
        threshold: f64,
    ) -> bool {
        // regime limits in w per unit c_w (see GearNodes::c_w)
        let SpeedPowers {
            omega07,
            w_boundary,
            w_full_film,
            ..
        } = self.speed_powers(omega_p);
        let weights = [
            acceleration / self.pinion.teeth,
            acceleration / self.wheel.teeth,
        ];
        if self.twin_plan.0.is_none() {
            // after a restore (the plan is derived data, not state)
            self.twin_plan = TwinPlanCache(Some(Arc::new(self.new_twin_plan())));
        }
        let st = NodeStep {
            omega07,
            w_boundary,
            w_full_film,
            k0,
            threshold,
        };
        let plan = self.twin_plan.0.as_deref().expect("built above");
        let [t0, t1, s0, s1] = plan.steps[s_old];
        let mut gears = [
            GearBook::new(&mut self.pinion, &mut surfaces.pinion, weights[0]),
            GearBook::new(&mut self.wheel, &mut surfaces.wheel, weights[1]),
        ];
        // every index of the plan within the fields: checked here once, not per crossing
        let rows = [loads_old, loads_new, lengths_old, lengths_new];
        assert!(
            rows.iter().all(|r| r.len() >= plan.slots_needed)
                && gears[0].n >= plan.nodes_needed[0]
                && gears[1].n >= plan.nodes_needed[1],
            "internal: the wear plan does not fit the step's load rows or node fields"
        );
        let cos_bb = self.cos_bb;
        // line load of the LTCA at the crossing: the point's load and effective length
        // interpolated alike; None without load (a crossing is counted if the load is > 0)
        let line_load = |old: u32, new: u32, frac: f64, crossings: &mut u64, n: u64| {
            let (old, new) = (old as usize, new as usize);
            // SAFETY: old, new < slots_needed <= every row's length (asserted above)
            let (l0, l1) =
                unsafe { (*loads_old.get_unchecked(old), *loads_new.get_unchecked(new)) };
            let f = l0 + (l1 - l0) * frac;
            if !(f > 0.0) {
                return None;
            }
            *crossings += n;
            // SAFETY: as above
            let (b0, b1) = unsafe {
                (
                    *lengths_old.get_unchecked(old),
                    *lengths_new.get_unchecked(new),
                )
            };
            let len = b0 + (b1 - b0) * frac;
            if !(len > 0.0) {
                return None;
            }
            Some(f * cos_bb / len)
        };
        let mut reached = false;
        let mut crossings = 0u64;
        for c in &plan.twins[t0 as usize..t1 as usize] {
            let Some(w) = line_load(c.old, c.new, c.frac, &mut crossings, 2) else {
                continue;
            };
            let sw = w.sqrt();
            let mut film = f64::NAN;
            for (g, node) in gears.iter_mut().zip(&c.node) {
                reached |= g.book(node, w, sw, &mut film, &st);
            }
        }
        for c in &plan.singles[s0 as usize..s1 as usize] {
            let Some(w) = line_load(c.old, c.new, c.frac, &mut crossings, 1) else {
                continue;
            };
            let mut film = f64::NAN;
            reached |= gears[c.gear as usize].book(&c.node, w, w.sqrt(), &mut film, &st);
        }
        self.crossings += crossings;
        if !self.edges.is_empty() {
            // the tip edge contacts of the step, booked where they are, from the edge plan
            let nf = self.g0.len();
            let pairs = (loads_old.len() - 1) / nf;
            if !self
                .edge_plan
                .0
                .as_ref()
                .is_some_and(|pl| pl.pairs == pairs)
            {
                // after a restore (the plan is derived data, not state)
                let plan = self.build_edge_plan(surfaces, pairs);
                self.edge_plan = EdgePlanCache(Some(Arc::new(plan)));
            }
            let st = PlannedStep::new(
                EdgeStep {
                    omega07,
                    k0,
                    threshold,
                    weights,
                    cos_bb: self.cos_bb,
                },
                w_boundary,
                w_full_film,
            );

            reached |= self.book_edges_planned(surfaces, s_old, rows, &st);
        }
        reached
    }

    /// The tip edge bookings of the step from step index `s_old` ([`EdgePlan`]); `rows` = loads
    /// at both step ends, lengths at both step ends. True if the threshold was reached.
    fn book_edges_planned(
        &mut self,
        surfaces: &mut Surfaces,
        s_old: usize,
        rows: [&[f64]; 4],
        st: &PlannedStep,
    ) -> bool {
        let WearModel {
            pinion,
            wheel,
            edges,
            edge_plan,
            crossings,
            ..
        } = self;
        let Some(plan) = edge_plan.0.as_deref() else {
            return false;
        };
        let [loads_old, loads_new, lengths_old, lengths_new] = rows;
        let mut pn = LatestFields {
            stress: &mut pinion.stress,
            sliding: &mut pinion.sliding,
            coefficient: &mut pinion.coefficient,
        };
        let mut wn = LatestFields {
            stress: &mut wheel.stress,
            sliding: &mut wheel.sliding,
            coefficient: &mut wheel.coefficient,
        };
        let (a, b) = plan.steps[s_old];
        let mut reached = false;
        for pt in &plan.points[a as usize..b as usize] {
            let (old, new) = (pt.old as usize, pt.new as usize);
            let load = [loads_old[old], loads_new[new]];
            if !(load[0] > 0.0 || load[1] > 0.0) {
                continue;
            }
            let length = [lengths_old[old], lengths_new[new]];
            let z = &mut edges[pt.zone as usize];
            let ev = &plan.events[pt.start as usize..pt.end as usize];
            let arc = plan.arcs[pt.zone as usize];
            let k = pt.slice as usize;
            let (r, c) = if z.gear == 0 {
                let (own, mate) = (&mut surfaces.pinion, &mut surfaces.wheel);
                z.book_planned(own, mate, &mut wn, ev, k, load, length, arc, st)
            } else {
                let (own, mate) = (&mut surfaces.wheel, &mut surfaces.pinion);
                z.book_planned(own, mate, &mut pn, ev, k, load, length, arc, st)
            };
            reached |= r;
            *crossings += c;
        }
        reached
    }

    /// The rig schedule's crossings of step `s_old` booked one by one in the schedule's order
    /// (the evaluation the twin plan replaces): the reference of [`TwinPlan`] in the tests.
    #[cfg(test)]
    #[allow(clippy::too_many_arguments)]
    fn book_schedule_direct(
        &mut self,
        surfaces: &mut Surfaces,
        s_old: usize,
        rows: [&[f64]; 4],
        sp: &SpeedPowers,
        k0: f64,
        weights: [f64; 2],
        threshold: f64,
    ) -> bool {
        let [loads_old, loads_new, lengths_old, lengths_new] = rows;
        let mut reached = false;
        for c in &self.schedule[s_old] {
            let l0 = loads_old[c.old as usize];
            let l1 = loads_new[c.new as usize];
            let f = l0 + (l1 - l0) * c.frac;
            if !(f > 0.0) {
                continue;
            }
            self.crossings += 1;
            let idx = c.node as usize;
            let (nodes, grid) = if c.gear == 0 {
                (&mut self.pinion, &mut surfaces.pinion)
            } else {
                (&mut self.wheel, &mut surfaces.wheel)
            };
            let (b0, b1) = (lengths_old[c.old as usize], lengths_new[c.new as usize]);
            let len = b0 + (b1 - b0) * c.frac;
            if !(len > 0.0) {
                continue;
            }
            let w = f * self.cos_bb / len;
            let cw = nodes.c_w[idx];
            let nc = NodeConstants {
                slide: nodes.slide[idx],
                c_p: nodes.c_p[idx],
                c_a: nodes.c_a[idx],
                c_f: nodes.c_f[idx],
            };
            let ps = if w > cw * sp.w_boundary {
                passage_with_coefficient(&nc, w, k0)
            } else if w <= cw * sp.w_full_film {
                passage_with_coefficient(&nc, w, 0.0)
            } else {
                passage(&nc, w, sp.omega07, k0)
            };
            nodes.stress[idx] = ps.stress;
            nodes.sliding[idx] = ps.sliding;
            nodes.coefficient[idx] = ps.coefficient;
            let wv = grid.wear[idx] + ps.depth * weights[c.gear as usize];
            grid.wear[idx] = wv;
            reached |= wv - grid.wear_applied[idx] >= threshold;
        }
        reached
    }

    /// The tip edge bookings of the step from `s_old` evaluated directly ([`EdgeZone::book`] of
    /// each point's motion): the reference of [`EdgePlan`] in the tests.
    #[cfg(test)]
    fn book_edges_direct(
        &mut self,
        surfaces: &mut Surfaces,
        s_old: usize,
        rows: [&[f64]; 4],
        st: &EdgeStep,
    ) -> bool {
        let [loads_old, loads_new, lengths_old, lengths_new] = rows;
        let nf = self.g0.len();
        let pairs = (loads_old.len() - 1) / nf;
        let wrap = s_old + 1 == self.steps_per_mesh;
        let zero = pairs * nf;
        let dg = self.dg_step;
        let mut motions = Vec::new();
        for p in 0..pairs {
            for k in 0..nf {
                let old = p * nf + k;
                let new = if !wrap {
                    old
                } else if p + 1 < pairs {
                    old + nf
                } else {
                    zero
                };
                let g = self.position(s_old, p, k);
                motions.push(PointMotion {
                    slice: k,
                    g: [g, g + dg],
                    load: [loads_old[old], loads_new[new]],
                    length: [lengths_old[old], lengths_new[new]],
                });
            }
        }
        self.book_edges(surfaces, motions.into_iter(), st)
    }

    /// Book the tip edge contacts of `motions` (`wear_edge`); true if the threshold was reached.
    fn book_edges(
        &mut self,
        surfaces: &mut Surfaces,
        motions: impl Iterator<Item = PointMotion>,
        st: &EdgeStep,
    ) -> bool {
        let latest = |n: &'_ mut GearNodes| -> (Vec<f64>, Vec<f64>, Vec<f64>) {
            (
                std::mem::take(&mut n.stress),
                std::mem::take(&mut n.sliding),
                std::mem::take(&mut n.coefficient),
            )
        };
        let (mut ps, mut pl, mut pc) = latest(&mut self.pinion);
        let (mut ws, mut wl, mut wc) = latest(&mut self.wheel);
        let (reached, crossings) = book_all(
            &mut self.edges,
            surfaces,
            &mut LatestFields {
                stress: &mut ps,
                sliding: &mut pl,
                coefficient: &mut pc,
            },
            &mut LatestFields {
                stress: &mut ws,
                sliding: &mut wl,
                coefficient: &mut wc,
            },
            motions,
            st,
        );
        (
            self.pinion.stress,
            self.pinion.sliding,
            self.pinion.coefficient,
        ) = (ps, pl, pc);
        (
            self.wheel.stress,
            self.wheel.sliding,
            self.wheel.coefficient,
        ) = (ws, wl, wc);
        self.crossings += crossings;
        reached
    }

    /// Contact stress of the current dynamic load distribution: max Hertz pressure over the contact
    /// points (loads `out[p*nf+k]` at step index s, effective lengths `lengths[p*nf+k]` from the
    /// LTCA tables), with the wear-reduced curvature radii.
    pub fn stress_max(
        &self,
        p: &Params,
        geo: &PairGeometry,
        s: &Surfaces,
        step_in_mesh: usize,
        pairs: usize,
        loads: &[f64],
        lengths: &[f64],
    ) -> f64 {
        let plan = self
            .stress_plan
            .0
            .get_or_init(|| Arc::new(self.stress_plan_of(geo, s, pairs)));
        let nf = self.g0.len();
        let m = pairs * nf;
        if plan.pairs != pairs || step_in_mesh >= self.steps_per_mesh || loads.len() < m {
            return self.stress_max_with(p, geo, s, pairs, loads, lengths, |pp, k| {
                self.position(step_in_mesh, pp, k)
            });
        }
        // the same values in the same order as `stress_max_with`, its geometry from the plan
        let e_star = crate::contact::contact_modulus(p.young_modulus, p.poisson_ratio);
        let cb = geo.base_helix_angle.cos();
        let r = step_in_mesh * m..(step_in_mesh + 1) * m;
        let (kind, value) = (&plan.kind[r.clone()], &plan.value[r]);
        let mut smax: f64 = 0.0;
        for (idx, (&kd, &v)) in kind.iter().zip(value).enumerate() {
            let f = loads[idx];
            if !(f > 0.0) || kd == StressKind::None {
                continue;
            }
            let len = lengths[idx];
            if !(len > 0.0) {
                continue;
            }
            let w = tri::line_load_cos(f, len, cb);
            smax = smax.max(if kd == StressKind::Edge {
                v * w.sqrt()
            } else {
                crate::contact::max_pressure(w, v, e_star)
            });
        }
        smax
    }

    /// The [`StressPlan`] of this model's step indices on the surfaces `s` (their applied wear).
    fn stress_plan_of(&self, geo: &PairGeometry, s: &Surfaces, pairs: usize) -> StressPlan {
        let nf = self.g0.len();
        let l = geo.line_of_action_length;
        let n = self.steps_per_mesh * pairs * nf;
        let (mut kind, mut value) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for step in 0..self.steps_per_mesh {
            for pp in 0..pairs {
                for k in 0..nf {
                    let g = self.position(step, pp, k);
                    if let Some(z) = self.edges.iter().find(|z| {
                        let (lo, hi) = z.range();
                        !(g < lo || g > hi)
                    }) {
                        // `EdgeZone::stress_at`: c_p·√w
                        kind.push(StressKind::Edge);
                        value.push(z.constants_at(g, k, true).c_p);
                        continue;
                    }
                    let r1 = g - s.pinion.applied_wear_at(g, k);
                    let r2 = (l - g) - s.wheel.applied_wear_at(l - g, k);
                    if !(r1 > 0.0 && r2 > 0.0) {
                        kind.push(StressKind::None);
                        value.push(0.0);
                        continue;
                    }
                    kind.push(StressKind::Flank);
                    value.push(crate::contact::equivalent_radius(r1, r2) / self.cos_bb);
                }
            }
        }
        StressPlan { pairs, kind, value }
    }

    /// [`WearModel::stress_max`] at a mesh phase φ ∈ [0, 1) (position g = g0 + (φ + p)·p_bt).
    #[allow(clippy::too_many_arguments)]
    pub fn stress_max_at_phase(
        &self,
        p: &Params,
        geo: &PairGeometry,
        s: &Surfaces,
        phase: f64,
        pairs: usize,
        loads: &[f64],
        lengths: &[f64],
    ) -> f64 {
        let pitch = self.dg_step * self.steps_per_mesh as f64;
        self.stress_max_with(p, geo, s, pairs, loads, lengths, |pp, k| {
            self.g0[k] + (phase + pp as f64) * pitch
        })
    }

    fn stress_max_with(
        &self,
        p: &Params,
        geo: &PairGeometry,
        s: &Surfaces,
        pairs: usize,
        loads: &[f64],
        lengths: &[f64],
        position: impl Fn(usize, usize) -> f64,
    ) -> f64 {
        let nf = self.g0.len();
        let l = geo.line_of_action_length;
        let e_star = crate::contact::contact_modulus(p.young_modulus, p.poisson_ratio);
        let mut smax: f64 = 0.0;
        let cb = geo.base_helix_angle.cos();
        for pp in 0..pairs {
            for k in 0..nf {
                let f = loads[pp * nf + k];
                if !(f > 0.0) {
                    continue;
                }
                let g = position(pp, k);
                let len = lengths[pp * nf + k];
                if let Some(sz) = self.edges.iter().find_map(|z| {
                    if len > 0.0 {
                        z.stress_at(g, k, tri::line_load_cos(f, len, cb))
                    } else {
                        None
                    }
                }) {
                    // a tip edge contact: Hertz on its own radii (`wear_edge`)
                    smax = smax.max(sz);
                    continue;
                }
                let r1 = g - s.pinion.applied_wear_at(g, k);
                let r2 = (l - g) - s.wheel.applied_wear_at(l - g, k);
                if !(r1 > 0.0 && r2 > 0.0) {
                    continue;
                }
                let r_n = crate::contact::equivalent_radius(r1, r2) / self.cos_bb;
                let len = lengths[pp * nf + k];
                if !(len > 0.0) {
                    continue;
                }
                let w = tri::line_load_cos(f, len, cb);
                smax = smax.max(crate::contact::max_pressure(w, r_n, e_star));
            }
        }
        smax
    }

    /// Wear of one internal step for any motion of the mesh (variable speed, standstill, reversal):
    /// the mesh phase goes from `phase_old` to `phase_new` (unwrapped, in base pitches, |Δ| < 1;
    /// a point of tooth pair n is at g = g0 + (Φ − n)·p_bt, so slot p at phase frac(Φ) is pair
    /// floor(Φ) − p). Every grid node a contact point reaches (forward: g_old < g_j ≤ g_new,
    /// backward: g_new ≤ g_j < g_old) gets one passage (weight A/z) with the load interpolated
    /// linearly in g between the step ends. `loads` = [old, new] are the slot loads at the two
    /// phases (index p·nf + k, length ≥ pairs·nf), `lengths` the points' effective face lengths
    /// (`MeshTables::point_lengths`, interpolated alike: line load w = F·cos β_b/length). Sliding (Eqs. 10–11) from the actual speeds
    /// ω_p, ω_g (magnitudes of the wheel speed in the kinematic sense, ω_g ≈ ω_p·z₁/z₂); the film
    /// (Eqs. 14–15) from |ω_p| with the kinematic entrainment ratio (simplification: the vibratory
    /// speed ratio changes the entrainment speed by < 0.1 %). No motion, no passage. Returns true if
    /// the live wear reached `threshold` somewhere.
    #[allow(clippy::too_many_arguments)]
    pub fn accumulate_sweep(
        &mut self,
        surfaces: &mut Surfaces,
        pairs: usize,
        phase_old: f64,
        phase_new: f64,
        loads: [&[f64]; 2],
        lengths: [&[f64]; 2],
        omega_p: f64,
        omega_g: f64,
        k0: f64,
        acceleration: f64,
        threshold: f64,
    ) -> bool {
        if phase_new == phase_old {
            return false;
        }
        let nf = self.g0.len();
        let pitch = self.dg_step * self.steps_per_mesh as f64;
        let (m_old, m_new) = (phase_old.floor(), phase_new.floor());
        let f_old = phase_old - m_old;
        let shift = (m_new - m_old) as i64;
        let sp = self.speed_powers(omega_p.abs());
        let st = SweepStep {
            omega07: sp.omega07,
            // regime limits in w per unit c_w (see GearNodes::c_w; exact shortcuts of the powf)
            w_boundary: sp.w_boundary,
            w_full_film: sp.w_full_film,
            k0,
            threshold,
        };
        // speed ratio mate/own of each gear (Eq. 10: λ = |1 − ω_mate R_mate/(ω_own R_own)|)
        let (ratio_p, ratio_w) = (omega_g / omega_p, omega_p / omega_g);
        let (weight_p, weight_w) = (
            acceleration / self.pinion.teeth,
            acceleration / self.wheel.teeth,
        );
        let rows = SweepRows {
            g0: &self.g0,
            loads,
            lengths,
            zero_row: &self.zero_row[..nf],
            pairs,
            shift,
            // slots with a table row at either end (others carry no load)
            p_first: (-shift).min(0),
            p_last: (pairs as i64 - 1).max(pairs as i64 - 1 - shift),
            g_shift: f_old * pitch,
            pitch,
            dphi: phase_new - phase_old,
            cos_bb: self.cos_bb,
        };
        // both gears' nodes lie at the same LoA positions g_lo + j·dg (the wheel's in reverse
        // profile order): find the crossings once per slot and apply them to both flanks
        let (pn, wn) = (&self.pinion, &self.wheel);
        let shared = pn.n_profile == wn.n_profile
            && (pn.g_lo - wn.g_lo).abs() <= 1e-12 * pn.g_lo.abs().max(1.0)
            && (pn.dg - wn.dg).abs() <= 1e-12 * pn.dg;
        let pinion = NodeView::new(&mut self.pinion, &mut surfaces.pinion, ratio_p, weight_p);
        let wheel = NodeView::new(&mut self.wheel, &mut surfaces.wheel, ratio_w, weight_w);
        let (reached, crossings) = if shared {
            rows.sweep([pinion, wheel], &st)
        } else {
            let (rp, cp) = rows.sweep([pinion], &st);
            let (rw, cw) = rows.sweep([wheel], &st);
            (rp || rw, cp + cw)
        };
        self.crossings += crossings;
        if self.edges.is_empty() {
            return reached;
        }
        // the tip edge contacts of the step, booked where they are (kinematic speed ratio)
        let motions: Vec<PointMotion> = (rows.p_first..=rows.p_last)
            .flat_map(|p_old| {
                let rows = &rows;
                let p_new = p_old + rows.shift;
                (0..nf).map(move |k| {
                    let row = |l, p| slot_row(l, rows.zero_row, p, rows.pairs, nf);
                    let g = rows.g0[k] + rows.g_shift + p_old as f64 * rows.pitch;
                    PointMotion {
                        slice: k,
                        g: [g, g + rows.dphi * rows.pitch],
                        load: [row(rows.loads[0], p_old)[k], row(rows.loads[1], p_new)[k]],
                        length: [
                            row(rows.lengths[0], p_old)[k],
                            row(rows.lengths[1], p_new)[k],
                        ],
                    }
                })
            })
            .collect();
        let est = EdgeStep {
            omega07: st.omega07,
            k0,
            threshold,
            weights: [weight_p, weight_w],
            cos_bb: self.cos_bb,
        };
        reached | self.book_edges(surfaces, motions.into_iter(), &est)
    }
}

/// Per-step constants of the rig schedule's passages ([`WearModel::accumulate_step`]).
struct NodeStep {
    omega07: f64,
    /// Regime limits in w per unit c_w (see [`GearNodes::c_w`]).
    w_boundary: f64,
    w_full_film: f64,
    k0: f64,
    threshold: f64,
}

/// One gear's node constants, latest-passage fields and wear for the schedule's bookings.
struct GearBook<'a> {
    /// Length of every field below.
    n: usize,
    stress: &'a mut [f64],
    sliding: &'a mut [f64],
    coefficient: &'a mut [f64],
    wear: &'a mut [f64],
    applied: &'a [f64],
    /// Passage weight A/z.
    weight: f64,
}

impl<'a> GearBook<'a> {
    fn new(nodes: &'a mut GearNodes, grid: &'a mut FlankGrid, weight: f64) -> GearBook<'a> {
        // fields of one length (one bounds check per booking)
        let n = [
            nodes.stress.len(),
            nodes.sliding.len(),
            nodes.coefficient.len(),
            grid.wear.len(),
            grid.wear_applied.len(),
        ]
        .into_iter()
        .min()
        .unwrap_or(0);
        GearBook {
            n,
            stress: &mut nodes.stress[..n],
            sliding: &mut nodes.sliding[..n],
            coefficient: &mut nodes.coefficient[..n],
            wear: &mut grid.wear[..n],
            applied: &grid.wear_applied[..n],
            weight,
        }
    }

    /// One passage at `node` with line load w, √w = `sw` (Eqs. 8–15: [`passage`], or
    /// [`passage_with_coefficient`] where the c_w limits decide the regime); `film` caches
    /// w^−0.13 (NaN until computed). Returns true if the live wear reached the threshold.
    #[inline(always)]
    fn book(&mut self, node: &PlannedNode, w: f64, sw: f64, film: &mut f64, st: &NodeStep) -> bool {
        let cw = node.c_w;
        let coefficient = if w > cw * st.w_boundary {
            st.k0
        } else if w <= cw * st.w_full_film {
            0.0
        } else {
            if film.is_nan() {
                *film = film_load_factor(w);
            }
            tri::priest_taylor(node.c_f * st.omega07 * *film, st.k0)
        };
        let stress = node.c_p * sw;
        let sliding = tri::sliding_distance(node.c_a * sw, node.slide);
        let depth = tri::archard_depth(coefficient, stress, sliding);
        let idx = node.idx as usize;
        debug_assert!(idx < self.n);
        // SAFETY: idx < nodes_needed <= n, the length of every field (asserted per step by
        // `accumulate_step`, the only caller)
        unsafe {
            *self.stress.get_unchecked_mut(idx) = stress;
            *self.sliding.get_unchecked_mut(idx) = sliding;
            *self.coefficient.get_unchecked_mut(idx) = coefficient;
            let wv = *self.wear.get_unchecked(idx) + depth * self.weight;
            *self.wear.get_unchecked_mut(idx) = wv;
            wv - *self.applied.get_unchecked(idx) >= st.threshold
        }
    }
}

/// W^−0.13 of the film thickness (Eq. 15). Not inlined: keeps the powf behind its branch.
#[inline(never)]
fn film_load_factor(w: f64) -> f64 {
    w.powf(-0.13)
}

/// Per-call constants of the passages of [`WearModel::accumulate_sweep`].
struct SweepStep {
    omega07: f64,
    /// Regime limits in w per unit c_w (see [`GearNodes::c_w`]).
    w_boundary: f64,
    w_full_film: f64,
    k0: f64,
    threshold: f64,
}

/// Film regime of a crossing from the exact c_w shortcuts of [`GearNodes::c_w`].
#[derive(Clone, Copy, PartialEq)]
enum Regime {
    /// λ < ½: k = k₀.
    Boundary,
    /// λ ≥ 4: k = 0.
    FullFilm,
    /// ½ ≤ λ < 4: λ from w^−0.13 (Eq. 15).
    Mixed,
}

/// Film regime at line load w of a node with regime factor c_w.
#[inline(always)]
fn regime(w: f64, cw: f64, st: &SweepStep) -> Regime {
    if w > cw * st.w_boundary {
        Regime::Boundary
    } else if w <= cw * st.w_full_film {
        Regime::FullFilm
    } else {
        Regime::Mixed
    }
}

/// One gear's node fields and live wear for a sweep: slices of one length n_profile·n_face (one
/// bounds check per crossing), the speed ratio mate/own and the passage weight A/z.
struct NodeView<'a> {
    c_w: &'a [f64],
    c_p: &'a [f64],
    c_a: &'a [f64],
    c_f: &'a [f64],
    radius_ratio: &'a [f64],
    stress: &'a mut [f64],
    sliding: &'a mut [f64],
    coefficient: &'a mut [f64],
    wear: &'a mut [f64],
    applied: &'a [f64],
    /// Grid of the nodes: g_j = g_lo + j·dg, 1/dg.
    g_lo: f64,
    inv_dg: f64,
    reversed: bool,
    n_profile: usize,
    n_face: usize,
    /// Nodes inside the involute contact range (see [`GearNodes::involute`]).
    involute: (i64, i64),
    speed_ratio: f64,
    weight: f64,
}

impl<'a> NodeView<'a> {
    #[inline(always)]
    fn new(
        nodes: &'a mut GearNodes,
        grid: &'a mut FlankGrid,
        speed_ratio: f64,
        weight: f64,
    ) -> NodeView<'a> {
        let n = nodes.n_profile * nodes.n_face;
        let involute = nodes.involute_nodes();
        NodeView {
            c_w: &nodes.c_w[..n],
            c_p: &nodes.c_p[..n],
            c_a: &nodes.c_a[..n],
            c_f: &nodes.c_f[..n],
            radius_ratio: &nodes.radius_ratio[..n],
            stress: &mut nodes.stress[..n],
            sliding: &mut nodes.sliding[..n],
            coefficient: &mut nodes.coefficient[..n],
            wear: &mut grid.wear[..n],
            applied: &grid.wear_applied[..n],
            g_lo: nodes.g_lo,
            inv_dg: 1.0 / nodes.dg,
            reversed: nodes.reversed,
            n_profile: nodes.n_profile,
            n_face: nodes.n_face,
            involute,
            speed_ratio,
            weight,
        }
    }

    /// Field index of node j (ascending LoA order) of slice k.
    #[inline(always)]
    fn index(&self, j: usize, k: usize) -> usize {
        let i = if self.reversed {
            self.n_profile - 1 - j
        } else {
            j
        };
        i * self.n_face + k
    }

    /// Wear coefficient k at node `idx` (Eq. 13) in `regime`; `w_film` = w^−0.13 when mixed.
    #[inline(always)]
    fn wear_coefficient(&self, idx: usize, w_film: f64, regime: Regime, st: &SweepStep) -> f64 {
        match regime {
            Regime::Boundary => st.k0,
            Regime::FullFilm => 0.0,
            Regime::Mixed => tri::priest_taylor(self.c_f[idx] * st.omega07 * w_film, st.k0),
        }
    }

    /// One passage at node `idx` with line load w and wear coefficient k (Eqs. 8–12), sliding
    /// from the actual speeds. Returns true if the live wear reached the threshold.
    #[inline(always)]
    fn pass(&mut self, idx: usize, w: f64, coefficient: f64, st: &SweepStep) -> bool {
        let c = NodeConstants {
            slide: (1.0 - self.speed_ratio * self.radius_ratio[idx]).abs(),
            c_p: self.c_p[idx],
            c_a: self.c_a[idx],
            c_f: self.c_f[idx],
        };
        let ps = passage_with_coefficient(&c, w, coefficient);
        self.stress[idx] = ps.stress;
        self.sliding[idx] = ps.sliding;
        self.coefficient[idx] = ps.coefficient;
        let wv = self.wear[idx] + ps.depth * self.weight;
        self.wear[idx] = wv;
        wv - self.applied[idx] >= st.threshold
    }
}

/// The contact points of one [`WearModel::accumulate_sweep`] call: slot rows at both step ends and
/// the motion of the mesh.
struct SweepRows<'a> {
    g0: &'a [f64],
    loads: [&'a [f64]; 2],
    lengths: [&'a [f64]; 2],
    zero_row: &'a [f64],
    pairs: usize,
    /// Slot p at the start is slot p + shift at the end.
    shift: i64,
    p_first: i64,
    p_last: i64,
    /// frac(Φ_old)·p_bt [m].
    g_shift: f64,
    pitch: f64,
    dphi: f64,
    cos_bb: f64,
}

impl SweepRows<'_> {
    /// Passages of every node the contact points reach, on the N gears whose nodes share the LoA
    /// positions of `views[0]` (grid g_lo, dg of that gear). Returns (threshold reached,
    /// crossings).
    #[inline(always)]
    fn sweep<const N: usize>(&self, views: [NodeView<'_>; N], st: &SweepStep) -> (bool, u64) {
        // node coordinate u = (g − g_lo)/dg of slot p: u_old = u0 + p·su, u_new = u_old + du;
        // all points move the same way (u_new ≥ u_old ⟺ du ≥ 0, and where rounding makes
        // u_new = u_old both directions reach no node)
        let du = self.dphi * self.pitch * views[0].inv_dg;
        if du >= 0.0 {
            self.sweep_dir::<N, true>(views, st)
        } else {
            self.sweep_dir::<N, false>(views, st)
        }
    }

    /// [`SweepRows::sweep`] in one direction (FORWARD: nodes u_old < j ≤ u_new, else
    /// u_new ≤ j < u_old; see [`reached_range`]).
    #[inline(always)]
    fn sweep_dir<const N: usize, const FORWARD: bool>(
        &self,
        mut views: [NodeView<'_>; N],
        st: &SweepStep,
    ) -> (bool, u64) {
        let nf = self.g0.len();
        let (g_lo, inv) = (views[0].g_lo, views[0].inv_dg);
        let j_range = views[0].involute;
        let su = self.pitch * inv;
        let du = self.dphi * su;
        let inv_du = 1.0 / du;
        let row = |l, p| slot_row(l, self.zero_row, p, self.pairs, nf);
        let [loads_old, loads_new] = self.loads;
        let [lengths_old, lengths_new] = self.lengths;
        let mut reached = false;
        let mut crossings = 0u64;
        // hits of one chunk (written before they are read)
        let mut hit_k = [0usize; SWEEP_CHUNK];
        let mut hit_u = [0.0f64; SWEEP_CHUNK];
        let mut hit_first = [0i64; SWEEP_CHUNK];
        // each (slot, slice) reaches its own nodes (|Δ| < 1 pitch): the order of the loops
        // does not change any sum; the node ranges alone decide which nodes are crossed
        for p_old in self.p_first..=self.p_last {
            let p_new = p_old + self.shift;
            let (lo_old, lo_new) = (row(loads_old, p_old), row(loads_new, p_new));
            // a slot without load at both ends (all entries +0.0: no bit set) reaches nothing
            let bits = |r: &[f64]| r.iter().fold(0u64, |a, x| a | x.to_bits());
            if bits(lo_old) | bits(lo_new) == 0 {
                continue;
            }
            let (le_old, le_new) = (row(lengths_old, p_old), row(lengths_new, p_new));
            let u_slot = p_old as f64 * su;
            for c0 in (0..nf).step_by(SWEEP_CHUNK) {
                let c1 = (c0 + SWEEP_CHUNK).min(nf);
                // pass 1: the loaded points that reach their first candidate node, collected
                // without a branch on that outcome (about half of them, in no order a branch
                // predictor learns)
                let mut n_hits = 0;
                for k in c0..c1 {
                    if !(lo_old[k] > 0.0 || lo_new[k] > 0.0) {
                        continue;
                    }
                    let u_old = (self.g0[k] + self.g_shift - g_lo) * inv + u_slot;
                    let u_new = u_old + du;
                    let first = first_candidate::<FORWARD>(u_old);
                    let slot = n_hits & (SWEEP_CHUNK - 1);
                    hit_k[slot] = k;
                    hit_u[slot] = u_old;
                    hit_first[slot] = first;
                    n_hits += reaches::<FORWARD>(first, u_new) as usize;
                }
                // pass 2: their passages
                for h in 0..n_hits {
                    let (k, u_old, first) = (hit_k[h], hit_u[h], hit_first[h]);
                    let (lo, hi) = reached_range::<FORWARD>(first, u_old + du, j_range);
                    let (l0, l1, b0, b1) = (lo_old[k], lo_new[k], le_old[k], le_new[k]);
                    for j in lo..hi + 1 {
                        let j = j as usize;
                        // load and length interpolated at the crossing: fraction (u_j − u_old)/du
                        let frac = (j as f64 - u_old) * inv_du;
                        let f = l0 + (l1 - l0) * frac;
                        let len = b0 + (b1 - b0) * frac;
                        if !(f > 0.0 && len > 0.0) {
                            continue;
                        }
                        let w = f * self.cos_bb / len;
                        reached |= cross_node(&mut views, j, k, w, st);
                        crossings += N as u64;
                    }
                }
            }
        }
        (reached, crossings)
    }
}

/// One crossing of node j of slice k at line load w on the N gears of `views` (Eqs. 8–16).
/// Returns true if the live wear reached the threshold.
#[inline(always)]
fn cross_node<const N: usize>(
    views: &mut [NodeView<'_>; N],
    j: usize,
    k: usize,
    w: f64,
    st: &SweepStep,
) -> bool {
    let mut reached = false;
    let idx: [usize; N] = std::array::from_fn(|s| views[s].index(j, k));
    let cw: [f64; N] = std::array::from_fn(|s| views[s].c_w[idx[s]]);
    if cw.iter().all(|&c| w > c * st.w_boundary) {
        // the common case: boundary lubrication (λ < ½) at every gear's node
        for (s, view) in views.iter_mut().enumerate() {
            reached |= view.pass(idx[s], w, st.k0, st);
        }
    } else {
        let regime: [Regime; N] = std::array::from_fn(|s| regime(w, cw[s], st));
        // W^-0.13 of the film (Eq. 15) only if a gear's node is in the mixed regime: evaluated
        // once per crossing, not speculatively per gear
        let w_film = if regime.contains(&Regime::Mixed) {
            film_load_factor(w)
        } else {
            f64::NAN
        };
        for (s, view) in views.iter_mut().enumerate() {
            let c = view.wear_coefficient(idx[s], w_film, regime[s], st);
            reached |= view.pass(idx[s], w, c, st);
        }
    }
    reached
}

/// Slices per pass of [`SweepRows::sweep_dir`] (hit buffers on the stack; a power of two).
const SWEEP_CHUNK: usize = 64;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::PairGeometry;
    use crate::params::Params;
    use crate::surface::Surfaces;

    /// The edge plan books what the direct evaluation of every point's motion books
    /// ([`EdgeZone::book`]), bit for bit: wear on both flanks and arcs, latest-passage fields and
    /// crossing counts, for every step index of the mesh period, with loads that vanish at one or
    /// both step ends and speeds in the boundary, mixed and full-film regimes.
    #[test]
    fn edge_plan_books_what_the_direct_evaluation_books() {
        let mut p = Params::preset("yuan2025").unwrap();
        for (n, v) in [
            ("n_profile", 30.0),
            ("n_face", 8.0),
            ("steps_per_mesh", 32.0),
        ] {
            p.set(n, v).unwrap();
        }
        let geo = PairGeometry::new(&p).unwrap();
        let mut surfaces = Surfaces::new(&p, &geo).unwrap();
        // some applied wear: the zone constants differ from node to node
        for (i, w) in surfaces.pinion.wear_applied.iter_mut().enumerate() {
            *w = 1e-7 * ((i * 7919) % 13) as f64;
        }
        let model = WearModel::new(&p, &geo, &surfaces);
        assert!(!model.edges.is_empty(), "the preset has tip edge contacts");
        let nf = model.g0.len();
        let pairs = geo.pair_slots();
        let m = pairs * nf + 1;
        let mut x = 0.4142f64;
        let mut rand = move || {
            x = (x * 997.0 + 0.1234).fract();
            x
        };
        let (mut a, mut b) = (model.clone(), model.clone());
        let (mut sa, mut sb) = (surfaces.clone(), surfaces.clone());
        let mut booked = 0;
        for (round, omega) in [1.0, 30.0, 104.7, 3e3, 1e5, 1e7].into_iter().enumerate() {
            for s_old in 0..model.steps_per_mesh {
                let mut row = |zero: f64| -> Vec<f64> {
                    let mut v: Vec<f64> = (0..m).map(|_| 2e3 * rand()).collect();
                    v.iter_mut().for_each(|x| {
                        if rand() < zero {
                            *x = 0.0
                        }
                    });
                    v[m - 1] = 0.0;
                    v
                };
                let (lo, ln) = (row(0.3), row(0.3));
                let (eo, en) = (row(0.1), row(0.1));
                let eo: Vec<f64> = eo.iter().map(|v| v * 1e-6).collect();
                let en: Vec<f64> = en.iter().map(|v| v * 1e-6).collect();
                let step = EdgeStep {
                    omega07: f64::powf(omega, 0.7),
                    k0: p.wear.boundary_coefficient,
                    threshold: 1e-9,
                    weights: [1e3 / model.pinion.teeth, 1e3 / model.wheel.teeth],
                    cos_bb: model.cos_bb,
                };
                let sp = SpeedPowers::new(omega);
                let planned = PlannedStep::new(step, sp.w_boundary, sp.w_full_film);
                let rows = [&lo[..], &ln[..], &eo[..], &en[..]];
                let ra = a.book_edges_planned(&mut sa, s_old, rows, &planned);
                let rb = b.book_edges_direct(&mut sb, s_old, rows, &step);
                assert_eq!(ra, rb, "round {round}, step {s_old}");
            }
            assert_eq!(a.crossings, b.crossings);
            // JSON keeps every bit of every number (and the sign of zeros)
            let same = serde_json::to_string(&(&a, &sa)).unwrap()
                == serde_json::to_string(&(&b, &sb)).unwrap();
            assert!(
                same,
                "round {round}: the planned and direct bookings differ"
            );
            booked = a.crossings;
        }
        assert!(booked > 1000, "{booked} edge bookings");
        let plan = a.edge_plan.0.as_deref().unwrap();
        assert_eq!(plan.pairs, pairs);
        assert!(
            plan.events
                .iter()
                .any(|e| e.idx == crate::wear_edge::ARC_EVENT)
        );
    }

    /// A whole rig step from the plans ([`WearModel::accumulate_step`]: twin plan and edge plan)
    /// books what the schedule booked crossing by crossing plus the direct edge evaluation, bit
    /// for bit, in every regime of the film (speeds from 1 to 1e7 rad/s).
    /// The contact stress maximum from the stress plan is the direct evaluation's bit for bit, at
    /// every step index, on worn surfaces (applied wear) and with tip edge contacts.
    #[test]
    fn stress_plan_gives_the_direct_stress_maximum() {
        let p = Params::preset("yuan2025").unwrap();
        let geo = PairGeometry::new(&p).unwrap();
        let mut surfaces = Surfaces::new(&p, &geo).unwrap();
        let mut x = 0.377f64;
        let mut rand = move || {
            x = (x * 997.0 + 0.4321).fract();
            x
        };
        for g in [&mut surfaces.pinion, &mut surfaces.wheel] {
            for w in g.wear_applied.iter_mut() {
                *w = 20e-6 * rand();
            }
        }
        let model = WearModel::new(&p, &geo, &surfaces);
        assert!(!model.edges.is_empty());
        let pairs = geo.pair_slots();
        let m = pairs * model.g0.len();
        let (mut edge, mut flank) = (0, 0);
        for step in 0..model.steps_per_mesh {
            for _ in 0..3 {
                let loads: Vec<f64> = (0..=m)
                    .map(|_| if rand() < 0.3 { 0.0 } else { 3e3 * rand() })
                    .collect();
                let lengths: Vec<f64> = (0..=m)
                    .map(|_| if rand() < 0.05 { 0.0 } else { 3e-3 * rand() })
                    .collect();
                let got = model.stress_max(&p, &geo, &surfaces, step, pairs, &loads, &lengths);
                let want =
                    model.stress_max_with(&p, &geo, &surfaces, pairs, &loads, &lengths, |pp, k| {
                        model.position(step, pp, k)
                    });
                assert_eq!(got.to_bits(), want.to_bits(), "step {step}");
                assert!(got > 0.0);
            }
            let plan = model.stress_plan.0.get().unwrap();
            for kd in &plan.kind[step * m..(step + 1) * m] {
                edge += (*kd == StressKind::Edge) as usize;
                flank += (*kd == StressKind::Flank) as usize;
            }
        }
        assert!(
            edge > 0 && flank > 0,
            "{edge} edge and {flank} flank points"
        );
    }

    /// The twin plan carries its nodes' constants, also after a new oil temperature rescaled
    /// the film factors ([`WearModel::scale_film`]).
    #[test]
    fn twin_plan_carries_the_node_constants() {
        let p = Params::preset("yuan2025").unwrap();
        let geo = PairGeometry::new(&p).unwrap();
        let surfaces = Surfaces::new(&p, &geo).unwrap();
        let mut model = WearModel::new(&p, &geo, &surfaces);
        for r in [1.0, 0.73] {
            model.scale_film(r);
            let plan = model.twin_plan.0.as_deref().unwrap();
            let gears = [&model.pinion, &model.wheel];
            let nodes = plan
                .twins
                .iter()
                .flat_map(|t| [(0, t.node[0]), (1, t.node[1])])
                .chain(plan.singles.iter().map(|c| (c.gear as usize, c.node)));
            let mut n = 0;
            for (g, node) in nodes {
                assert_eq!(node, PlannedNode::of(gears[g], node.idx), "film factor {r}");
                n += 1;
            }
            assert!(n > 1000, "{n} planned crossings");
        }
    }

    #[test]
    fn rig_step_from_the_plans_books_what_the_schedule_books() {
        let mut p = Params::preset("yuan2025").unwrap();
        for (n, v) in [
            ("n_profile", 30.0),
            ("n_face", 8.0),
            ("steps_per_mesh", 32.0),
        ] {
            p.set(n, v).unwrap();
        }
        let geo = PairGeometry::new(&p).unwrap();
        let surfaces = Surfaces::new(&p, &geo).unwrap();
        let model = WearModel::new(&p, &geo, &surfaces);
        let plan = model.twin_plan.0.as_deref().unwrap();
        assert!(
            !plan.twins.is_empty(),
            "the preset's pinion and wheel nodes pair up"
        );
        let nf = model.g0.len();
        let m = geo.pair_slots() * nf + 1;
        let mut x = 0.1732f64;
        let mut rand = move || {
            x = (x * 997.0 + 0.4321).fract();
            x
        };
        let (mut a, mut b) = (model.clone(), model.clone());
        let (mut sa, mut sb) = (surfaces.clone(), surfaces.clone());
        let (k0, acc, threshold) = (p.wear.boundary_coefficient, 1e3, 1e-9);
        let weights = [acc / model.pinion.teeth, acc / model.wheel.teeth];
        for omega in [1.0, 30.0, 104.7, 3e3, 1e5, 1e7] {
            for s_old in 0..model.steps_per_mesh {
                let mut row = |scale: f64, zero: f64| -> Vec<f64> {
                    let mut v: Vec<f64> = (0..m)
                        .map(|_| if rand() < zero { 0.0 } else { scale * rand() })
                        .collect();
                    v[m - 1] = 0.0;
                    v
                };
                let (lo, ln) = (row(2e3, 0.3), row(2e3, 0.3));
                let (eo, en) = (row(2e-3, 0.1), row(2e-3, 0.1));
                let ra = a.accumulate_step(
                    &mut sa, s_old, &lo, &ln, &eo, &en, omega, k0, acc, threshold,
                );
                let sp = SpeedPowers::new(omega);
                let rows = [&lo[..], &ln[..], &eo[..], &en[..]];
                let mut rb =
                    b.book_schedule_direct(&mut sb, s_old, rows, &sp, k0, weights, threshold);
                let est = EdgeStep {
                    omega07: sp.omega07,
                    k0,
                    threshold,
                    weights,
                    cos_bb: b.cos_bb,
                };
                rb |= b.book_edges_direct(&mut sb, s_old, rows, &est);
                assert_eq!(ra, rb, "omega {omega}, step {s_old}");
            }
            let same = serde_json::to_string(&(&a, &sa)).unwrap()
                == serde_json::to_string(&(&b, &sb)).unwrap();
            assert!(
                same,
                "omega {omega}: the plans and the schedule book differently"
            );
        }
        assert!(a.crossings > 10_000, "{} crossings", a.crossings);
    }

    /// The nodes the two passes of the sweep visit for one point.
    fn sweep_nodes<const FORWARD: bool>(u_old: f64, u_new: f64, n: usize) -> Vec<i64> {
        let first = first_candidate::<FORWARD>(u_old);
        if !reaches::<FORWARD>(first, u_new) {
            return vec![];
        }
        let (lo, hi) = reached_range::<FORWARD>(first, u_new, (0, n as i64 - 1));
        (lo..=hi).collect()
    }

    /// The two-pass node ranges of the sweep against the definition (every integer node j of the
    /// grid with u_old < j ≤ u_new forward, u_new ≤ j < u_old backward), including points on
    /// nodes, off the grid and steps longer than a node spacing.
    #[test]
    fn sweep_node_ranges_are_the_reached_nodes() {
        let n = 7usize;
        let mut us: Vec<f64> = vec![-3.0, -1.0, -0.5, 0.0, 1e-300, 0.5, 1.0, 2.0, 6.0, 6.5, 9.0];
        let mut x = 0.3183;
        for _ in 0..300 {
            us.push(x * 12.0 - 3.0);
            x = (x * 3.7 + 0.11) % 1.0;
        }
        for &u_old in &us {
            for du in [
                0.0, 1e-17, 0.25, 0.5, 1.0, 1.75, 3.0, -1e-17, -0.25, -1.0, -2.5,
            ] {
                let u_new = u_old + du;
                let want: Vec<i64> = (0..n as i64)
                    .filter(|&j| {
                        let j = j as f64;
                        if du >= 0.0 {
                            u_old < j && j <= u_new
                        } else {
                            u_new <= j && j < u_old
                        }
                    })
                    .collect();
                let got = if du >= 0.0 {
                    sweep_nodes::<true>(u_old, u_new, n)
                } else {
                    sweep_nodes::<false>(u_old, u_new, n)
                };
                assert_eq!(got, want, "u_old {u_old}, du {du}");
            }
        }
    }
}
