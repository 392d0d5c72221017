//! Surface updates (Eq. 16) off the step path: the LTCA tables of the updated surfaces are built
//! while the simulation goes on, and apply at a step fixed when the update starts.
//!
//! When the live wear reaches the update threshold at internal step N and `wear.update_lag` = L
//! mesh periods is > 0, the live wear of both gears at step N is taken as the new applied wear
//! (a snapshot) and everything the update applies is prepared from the surfaces with that applied
//! wear over the lag, in units ([`Build`]): the wear model, the tables' positions, their assembly
//! and the friction-loss table in chunks. After the k-th of the lag's L·steps_per_mesh internal
//! steps the step path makes sure that the units claimed cover k/(L·steps_per_mesh) of the
//! build's estimated cost ([`quota`], [`unit_costs`]), doing those nobody has claimed yet; with
//! `threads` = 1 a worker thread builds the wear model and claims units ahead of it (one thread,
//! so that the step path keeps a core). A step thus does one unit, or several that cost less
//! than 1/(L·steps_per_mesh) of the build together, threads or not, and waits at most for the
//! worker's unit in flight. Steps N+1 … N+L·steps_per_mesh keep the old tables and node
//! constants; after step N + L·steps_per_mesh the snapshot becomes the applied wear and the
//! prepared tables, node constants and friction table are swapped in (exactly what an update at
//! that step does, with the wear of step N: Eq. 16's rebuild from the same inputs). The wear accumulated meanwhile
//! stays live wear. Threshold crossings during the lag start no second update. The result depends
//! only on the step count, never on thread timing: the job's input is fixed at step N, the step it
//! applies at is fixed at step N, every unit is computed independently (the same values whoever
//! does it), and a late worker is waited for. L = 0 is the update on the step path at step N.

use crate::excitation::{MeshTables, PositionTable, TablePlan};
use crate::friction::FrictionTable;
use crate::geometry::PairGeometry;
use crate::ltca::{Ltca, LtcaModel};
use crate::params::Params;
use crate::surface::Surfaces;
use crate::wear::WearModel;
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;

/// A lagged surface update in flight (serialized with the simulation state; the build is not,
/// a restored state starts it again from the snapshot).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PendingUpdate {
    /// Internal step count after which the update applies.
    pub apply_at: u64,
    /// Live wear of the pinion and the wheel at the step the threshold was reached [m].
    pub pinion_wear: Vec<f64>,
    pub wheel_wear: Vec<f64>,
    /// Live wear of the pinion's and the wheel's tip edge arcs at that step [m].
    #[serde(default)]
    pub pinion_arc_wear: Vec<f64>,
    #[serde(default)]
    pub wheel_arc_wear: Vec<f64>,
    /// |input_torque| the tables are built for (the design torque at that step).
    pub design_torque: f64,
    /// The lowest load levels the tables hold (`MeshTables::build_levels`; 0: all, as in states
    /// of earlier versions).
    #[serde(default)]
    pub levels: usize,
    #[serde(skip)]
    job: Option<Job>,
}

/// Chunks the friction-loss table of an update is built in (a chunk ≈ a quarter of a position's
/// LTCA solves for yuan2025).
const FRICTION_CHUNKS: usize = 4;

/// The unit that builds the wear model's node constants and tip edge zones, and the one that
/// completes the model with its crossing plans (the first two: with a worker thread, the
/// worker's own).
const WEAR_UNIT: usize = 0;
const PLANS_UNIT: usize = 1;
/// The first position's unit.
const FIRST_POSITION: usize = 2;

/// What the step that applies an update swaps in, prepared off the step path from the snapshot:
/// the tables, and — when the parameters and the flank grids at the apply step are those the
/// job was started with (`Prepared::wear`/`friction` None otherwise) — the fresh wear model of
/// the updated surfaces (`WearModel::new`, to be adopted with [`WearModel::adopt_constants`]) and
/// the friction-loss table of the tables.
pub struct Prepared {
    pub tables: MeshTables,
    pub wear: Option<WearModel>,
    pub friction: Option<FrictionTable>,
}

/// Results of the units of a build (see [`Build`]).
struct Slots {
    done: Vec<bool>,
    positions: Vec<Option<Result<PositionTable, String>>>,
    wear: Option<Result<WearModel, String>>,
    tables: Option<Result<Arc<MeshTables>, String>>,
    friction: Vec<Option<Vec<f64>>>,
}

/// The build of everything an update applies, in units claimed in order from a shared counter:
/// the wear model's node constants and tip edge zones of the updated surfaces (unit 0) and its
/// crossing schedule and plans (unit 1, waits for unit 0; both the worker's own when there is
/// one), the N positions of the tables (units 2..=N+1, each solved on its own), the assembly of
/// the tables (waits for the positions) and the friction-loss table in `FRICTION_CHUNKS` chunks
/// of positions (each waits for the assembly). Whoever claims a unit
/// (the step path or the worker thread) does it; the results are the same bit for bit whoever
/// did which.
struct Build {
    plan: TablePlan,
    /// Table parameters (the simulation's at the design torque of the update).
    params: Params,
    /// The simulation's parameters when the build started (wear model, friction table).
    sim_params: Params,
    geo: PairGeometry,
    surfaces: Surfaces,
    model: Arc<LtcaModel>,
    /// Estimated cost of each unit ([`unit_costs`]).
    costs: Vec<f64>,
    /// Next unit not yet claimed.
    next: AtomicUsize,
    /// Set when the owning update is dropped: the worker claims no further unit.
    stop: AtomicBool,
    slots: Mutex<Slots>,
    ready: Condvar,
}

/// `f` with a panic turned into an error.
fn caught<T>(what: &str, f: impl FnOnce() -> Result<T, String>) -> Result<T, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f))
        .unwrap_or_else(|_| Err(format!("surface update: the {what} panicked")))
}

impl Build {
    fn units(&self) -> usize {
        debug_assert_eq!(self.costs.len(), unit_count(self.plan.positions));
        unit_count(self.plan.positions)
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Slots> {
        self.slots.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Wait until `f` of the slots holds; returns the guard.
    fn wait_for(&self, f: impl Fn(&Slots) -> bool) -> std::sync::MutexGuard<'_, Slots> {
        let mut g = self.lock();
        while !f(&g) {
            g = self.ready.wait(g).unwrap_or_else(|e| e.into_inner());
        }
        g
    }

    fn solve(&self, i: usize) -> Result<PositionTable, String> {
        caught("table build", || {
            Ltca::with_model(&self.params, &self.geo, &self.surfaces, self.model.clone())
                .and_then(|ltca| self.plan.solve_position(&ltca, i))
                .map_err(|e| format!("surface update: {e}"))
        })
    }

    /// Positions [`FrictionTable::rows`] chunk `k` covers.
    fn chunk(&self, k: usize) -> std::ops::Range<usize> {
        let n = self.plan.positions;
        n * k / FRICTION_CHUNKS..n * (k + 1) / FRICTION_CHUNKS
    }

    /// Do unit `i` (see [`Build`]) and store its result.
    fn run_unit(&self, i: usize) {
        let n = self.plan.positions;
        if i == WEAR_UNIT {
            let w = caught("wear model", || {
                Ok(WearModel::new_constants(
                    &self.sim_params,
                    &self.geo,
                    &self.surfaces,
                ))
            });
            self.lock().wear = Some(w);
        } else if i == PLANS_UNIT {
            // the wear model's crossing plans: taken out of its slot while they are built (no
            // other unit reads it; `prepared` waits for every unit)
            let taken = self.wait_for(|s| s.done[WEAR_UNIT]).wear.take();
            let w = taken.map(|w| {
                w.and_then(|mut w| {
                    caught("wear plans", || {
                        w.plan_crossings(&self.surfaces, &self.geo);
                        Ok(())
                    })
                    .map(|()| w)
                })
            });
            self.lock().wear = w;
        } else if i < FIRST_POSITION + n {
            let j = i - FIRST_POSITION;
            let r = self.solve(j);
            self.lock().positions[j] = Some(r);
        } else if i == FIRST_POSITION + n {
            let per: Result<Vec<PositionTable>, String> = {
                let mut g = self.wait_for(|s| {
                    s.done[FIRST_POSITION..FIRST_POSITION + n]
                        .iter()
                        .all(|&d| d)
                });
                g.positions
                    .iter_mut()
                    .map(|r| r.take().expect("solved"))
                    .collect()
            };
            let t = per.and_then(|per| {
                caught("table assembly", || Ok(self.plan.assemble(&self.geo, per)))
            });
            self.lock().tables = Some(t.map(Arc::new));
        } else {
            let k = i - FIRST_POSITION - n - 1;
            let t = self
                .wait_for(|s| s.done[FIRST_POSITION + n])
                .tables
                .as_ref()
                .and_then(|t| t.as_ref().ok().cloned());
            // an error of the tables is the update's error: no rows needed
            let rows = t.map(|t| {
                let range = self.chunk(k);
                caught("friction table", || {
                    Ok(FrictionTable::rows(&self.sim_params, &self.geo, &t, range))
                })
            });
            self.lock().friction[k] = rows.and_then(Result::ok);
        }
        self.lock().done[i] = true;
        self.ready.notify_all();
    }

    /// Claim and do the next unclaimed unit; false when all are claimed.
    #[inline(never)]
    fn claim_one(&self) -> bool {
        let i = self.next.fetch_add(1, Ordering::SeqCst);
        if i >= self.units() {
            return false;
        }
        self.run_unit(i);
        true
    }

    /// Claim units on the calling thread until at least `count` are claimed.
    fn claim_until(&self, count: usize) {
        while self.next.load(Ordering::SeqCst) < count.min(self.units()) {
            if !self.claim_one() {
                break;
            }
        }
    }

    /// Every unit done (the remaining ones here, then waiting for those in flight): the prepared
    /// parts (`take`: moved out of the slots, the build is not shared; cloned otherwise).
    fn prepared(&self, take: bool) -> Result<Prepared, String> {
        self.claim_until(self.units());
        let mut g = self.wait_for(|s| s.done.iter().all(|&d| d));
        let tables = match g.tables.take().expect("assembled") {
            Ok(t) => {
                g.tables = Some(Ok(t.clone()));
                t
            }
            Err(e) => {
                g.tables = Some(Err(e.clone()));
                return Err(e);
            }
        };
        let wear = match g.wear.as_ref().expect("built") {
            Ok(_) if take => g.wear.take().and_then(Result::ok),
            Ok(w) => Some(w.clone()),
            Err(e) => return Err(e.clone()),
        };
        let friction = if g.friction.iter().all(Option::is_some) {
            let mut rows = Vec::with_capacity(tables.positions * tables.load_levels.len());
            for r in g.friction.iter() {
                rows.extend_from_slice(r.as_ref().expect("built"));
            }
            Some(FrictionTable::from_rows(
                &self.sim_params,
                &self.geo,
                &tables,
                rows,
            ))
        } else {
            None
        };
        if take {
            g.tables = None;
        }
        drop(g);
        let tables = Arc::try_unwrap(tables).unwrap_or_else(|t| (*t).clone());
        Ok(Prepared {
            tables,
            wear,
            friction,
        })
    }

    /// True if the wear model and friction table prepared from the build's inputs are those of
    /// the simulation's parameters `params` and surfaces `surfaces` (the snapshot applied): the
    /// same parameters up to `input_speed` (which neither reads; `input_torque` scales the tip
    /// edge zones) and the same flank grids (only the live wear differs, which neither reads).
    fn matches(&self, params: &Params, surfaces: &Surfaces) -> bool {
        let mut p = params.clone();
        p.input_speed = self.sim_params.input_speed;
        let same = |a: &crate::surface::FlankGrid, b: &crate::surface::FlankGrid| {
            a.roll == b.roll
                && a.face == b.face
                && a.modification == b.modification
                && a.wear_applied == b.wear_applied
                && a.arc == b.arc
                && a.arc_wear_applied == b.arc_wear_applied
        };
        self.sim_params == p
            && same(&self.surfaces.pinion, &surfaces.pinion)
            && same(&self.surfaces.wheel, &surfaces.wheel)
    }
}

/// A started build (and its worker thread, if any). Clones share the build; only the original
/// joins the thread.
struct Job {
    build: Arc<Build>,
    handle: Option<JoinHandle<()>>,
}

impl Clone for Job {
    fn clone(&self) -> Job {
        Job {
            build: self.build.clone(),
            handle: None,
        }
    }
}

impl std::fmt::Debug for Job {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Job")
    }
}

impl Drop for Job {
    /// Stop the worker and wait for it (at most the position it is solving), so that no thread
    /// outlives the instance (an importer may unload the library after freeing it). Clones
    /// sharing the build solve the positions left on their step path.
    fn drop(&mut self) {
        if let Some(h) = self.handle.take() {
            self.build.stop.store(true, Ordering::SeqCst);
            let _ = h.join();
        }
    }
}

/// `surfaces` with the applied wear `pinion_wear`, `wheel_wear` (what `Surfaces::apply_wear`
/// makes of them when that was the live wear).
fn with_applied(surfaces: &Surfaces, u: &PendingUpdate) -> Surfaces {
    let mut s = surfaces.clone();
    s.pinion.wear_applied.copy_from_slice(&u.pinion_wear);
    s.wheel.wear_applied.copy_from_slice(&u.wheel_wear);
    // arc snapshots of the same length (a state without them keeps the current applied arc wear)
    if u.pinion_arc_wear.len() == s.pinion.arc_wear_applied.len() {
        s.pinion
            .arc_wear_applied
            .copy_from_slice(&u.pinion_arc_wear);
    }
    if u.wheel_arc_wear.len() == s.wheel.arc_wear_applied.len() {
        s.wheel.arc_wear_applied.copy_from_slice(&u.wheel_arc_wear);
    }
    s
}

/// Estimated cost of the units of a build with `positions` positions, in the order they are
/// claimed (see [`Build`]), in units of one position's LTCA solves. Scheduling estimates, from
/// callgrind on yuan2025 (one position 1.75 M instructions, the wear model's constants and edge
/// zones 7.5 M, its plans 5.2 M, the assembly 0.3 M, a friction chunk 1.9 M): a misestimate moves
/// work between the steps of the lag, never a result.
pub fn unit_costs(positions: usize) -> Vec<f64> {
    const WEAR_CONSTANTS: f64 = 4.3;
    const ASSEMBLY: f64 = 0.2;
    const FRICTION_CHUNK: f64 = 1.1;
    const WEAR_PLANS: f64 = 3.0;
    let mut c = vec![WEAR_CONSTANTS, WEAR_PLANS];
    c.extend(std::iter::repeat_n(1.0, positions));
    c.push(ASSEMBLY);
    c.extend(std::iter::repeat_n(FRICTION_CHUNK, FRICTION_CHUNKS));
    debug_assert_eq!(c.len(), unit_count(positions));
    c
}

/// Units of a build with `positions` positions: the wear model's constants and plans, the
/// positions, the assembly and the friction chunks.
fn unit_count(positions: usize) -> usize {
    FIRST_POSITION + positions + 1 + FRICTION_CHUNKS
}

/// Units of a build (estimated costs `costs`, in claim order) that must be claimed after `done`
/// of the `lag` steps of the lag: the fewest whose summed cost reaches done/lag of the total
/// (all at the last step). So a step claims more than one unit only where the units are cheaper
/// than 1/lag of the build, and the step path's work per step follows the cost, not the count.
pub fn quota(costs: &[f64], done: u64, lag: u64) -> usize {
    if lag == 0 || done >= lag {
        return costs.len();
    }
    let total: f64 = costs.iter().sum();
    let target = total * done as f64 / lag as f64;
    let mut sum = 0.0;
    let mut n = 0;
    while n < costs.len() && sum < target {
        sum += costs[n];
        n += 1;
    }
    n
}

impl PendingUpdate {
    /// An update applying after step `apply_at` with the current live wear of `surfaces` as the
    /// new applied wear, tables for `design_torque`. Starts no worker (see [`PendingUpdate::start`]).
    /// `levels`: the lowest load levels the tables hold (`usize::MAX`: all).
    pub fn new(
        apply_at: u64,
        surfaces: &Surfaces,
        design_torque: f64,
        levels: usize,
    ) -> PendingUpdate {
        PendingUpdate {
            apply_at,
            pinion_wear: surfaces.pinion.wear.clone(),
            wheel_wear: surfaces.wheel.wear.clone(),
            pinion_arc_wear: surfaces.pinion.arc_wear.clone(),
            wheel_arc_wear: surfaces.wheel.arc_wear.clone(),
            design_torque,
            levels: if levels == usize::MAX { 0 } else { levels },
            job: None,
        }
    }

    /// The load levels of the tables (`usize::MAX`: all).
    fn level_count(&self) -> usize {
        if self.levels == 0 {
            usize::MAX
        } else {
            self.levels
        }
    }

    /// True while no worker runs for this update.
    pub fn idle(&self) -> bool {
        self.job.is_none()
    }

    /// Table parameters: `params` at the design torque of the update.
    fn table_params(&self, params: &Params) -> Params {
        let mut p = params.clone();
        p.input_torque = self.design_torque;
        p
    }

    /// Start the build of the tables (`surfaces`: the current ones; their applied wear is replaced
    /// by the snapshot; `model`: the simulation's surface-independent LTCA model). With `spawn`
    /// a worker thread solves positions ahead of the step path; without it (or if the thread
    /// cannot be spawned) the step path solves them all ([`PendingUpdate::progress`]).
    pub fn start(
        &mut self,
        params: &Params,
        geo: &PairGeometry,
        surfaces: &Surfaces,
        model: Arc<LtcaModel>,
        spawn: bool,
    ) {
        if self.job.is_some() {
            return;
        }
        let tp = self.table_params(params);
        let plan = TablePlan::with_levels(&tp, geo, self.level_count());
        let n = plan.positions;
        let build = Arc::new(Build {
            plan,
            params: tp,
            sim_params: params.clone(),
            geo: geo.clone(),
            surfaces: with_applied(surfaces, self),
            model,
            costs: unit_costs(n),
            next: AtomicUsize::new(0),
            stop: AtomicBool::new(false),
            slots: Mutex::new(Slots {
                done: vec![false; unit_count(n)],
                positions: (0..n).map(|_| None).collect(),
                wear: None,
                tables: None,
                friction: vec![None; FRICTION_CHUNKS],
            }),
            ready: Condvar::new(),
        });
        let handle = if spawn {
            // the worker does the wear model (its two units, the largest) before claiming from
            // the counter, so the step path never has to (it waits for it at most, at the apply
            // step)
            build.next.store(FIRST_POSITION, Ordering::SeqCst);
            let b = build.clone();
            let h = std::thread::Builder::new()
                .name("gearwear-surface-update".into())
                .spawn(move || {
                    // both always (the step path never claims them, a saved state may need them)
                    b.run_unit(WEAR_UNIT);
                    b.run_unit(PLANS_UNIT);
                    while !b.stop.load(Ordering::SeqCst) && b.claim_one() {}
                })
                .ok();
            if h.is_none() {
                // no thread: the step path claims every unit
                build.next.store(0, Ordering::SeqCst);
            }
            h
        } else {
            None
        };
        self.job = Some(Job { build, handle });
    }

    /// After internal step `steps` of the lag (`lag` internal steps in all, ending at
    /// `apply_at`): do on the calling thread the units the worker has not claimed yet, up to the
    /// quota of this step ([`quota`]).
    pub fn progress(&self, steps: u64, lag: u64) {
        if let Some(job) = &self.job {
            let done = lag.saturating_sub(self.apply_at.saturating_sub(steps));
            job.build.claim_until(quota(&job.build.costs, done, lag));
        }
    }

    /// What the update applies: the build's parts (the units left done here, waiting for the
    /// worker's unit in flight; moved out unless a saved state shares the build), with the wear
    /// model and friction table only if `params` and `surfaces` (the simulation's at the apply
    /// step, the snapshot applied) are those the build started from; or, if no build was
    /// started, the tables built here on the calling thread (`parallel`: with rayon).
    pub fn finish(
        mut self,
        params: &Params,
        geo: &PairGeometry,
        surfaces: &Surfaces,
        model: Arc<LtcaModel>,
        parallel: bool,
    ) -> Result<Prepared, String> {
        if let Some(mut job) = self.job.take() {
            let b = job.build.clone();
            b.claim_until(b.units());
            drop(b.wait_for(|s| s.done.iter().all(|&d| d)));
            // every unit is claimed: the worker is done, so joining it does not wait for work
            if let Some(h) = job.handle.take() {
                let _ = h.join();
            }
            drop(job);
            // the build is shared only with saved states (`fmi3GetFMUState`) then
            let take = Arc::strong_count(&b) == 1;
            let mut p = b.prepared(take)?;
            if !b.matches(params, surfaces) {
                p.wear = None;
                p.friction = None;
            }
            return Ok(p);
        }
        let s = with_applied(surfaces, &self);
        let tp = self.table_params(params);
        let tables = MeshTables::build_levels(&tp, geo, &s, model, parallel, self.level_count())
            .map_err(|e| format!("surface update: {e}"))?;
        Ok(Prepared {
            tables,
            wear: None,
            friction: None,
        })
    }
}
