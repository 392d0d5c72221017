//! The one simulation engine driven by both the CLI and the FMU: dynamics (Eqs. 4–7) + wear
//! (Eqs. 8–16) advancing in time.
//!
//! Time stepping: fixed internal Newmark steps Δt = T_mesh/steps_per_mesh, T_mesh = 2π/(z₁ω_p) at
//! the current input speed, so the mesh phase advances by exactly 1/steps_per_mesh per step (it is
//! kept as an integer step index). `advance(dt)` runs the whole internal steps that fit into the
//! carried remainder + dt and carries the new remainder exactly to the next call. Speed and torque
//! may change between calls. The excitations k_m, e_m come from the LTCA tables at the static mesh
//! force of the current input torque; the contact point loads for the wear at the current dynamic
//! mesh force (no LTCA solve inside a step). A surface update (Eq. 16) rebuilds the tables.
//!
//! Drivetrain couplings ([`crate::drivetrain`]): the rig above is [`Coupling::Rig`]. In
//! [`Coupling::Compliant`] and [`Coupling::Mixed`] the torsional angles are absolute states
//! (shaft spring-dampers to the flanges, no rigid-mode removal), the mesh phase comes from the
//! pinion angle, Φ = z₁·θ_p/2π (tables interpolated in phase at any speed; the phase used by a
//! step is predicted from the speed at its start), the internal step from the current speed
//! ([`crate::drivetrain::coupled_step`]), and the wear from the angle swept and the actual speeds
//! ([`WearModel::accumulate_sweep`]). The table load level of a coupled run is the mesh force
//! averaged over ten nominal mesh periods (first-order filter). All couplings have two-sided
//! contact with backlash and coast-flank tables and wear (built when first needed in the rig).

use crate::drivetrain::{self, Coupling, Flanges, Shafts};
use crate::dynamics::{self, CoastMesh, Newmark, State, StepInput, Structure};
use crate::excitation::{self, MeshTables, StepExcitation, phase_fraction};
use crate::friction::{self, FrictionTable};
use crate::geometry::PairGeometry;
use crate::ltca::LtcaModel;
use crate::params::{ParamError, ParamSpec, Params, Variability};
use crate::surface::{Gear, Surfaces};
use crate::surface_update::PendingUpdate;
use crate::wear::{self, WearModel};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::sync::Arc;

/// Largest number of internal steps one `advance` call may run, for every interface: the bound of
/// the coupled interfaces ([`drivetrain::MAX_COUPLED_STEPS_PER_CALL`], about 1 s of simulated time
/// at the nominal speed and tens of ms of wall time), so that no `doStep` runs unbounded; a larger
/// step is refused at once with the largest allowed step.
pub const MAX_STEPS_PER_CALL: f64 = drivetrain::MAX_COUPLED_STEPS_PER_CALL;

/// Simulation failure.
#[derive(Clone, Debug, PartialEq)]
pub struct SimError(pub String);
impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for SimError {}
impl From<ParamError> for SimError {
    fn from(e: ParamError) -> Self {
        SimError(e.to_string())
    }
}

/// Scalar outputs (SI).
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Outputs {
    pub mesh_force: f64,
    pub transmission_error: f64,
    pub static_transmission_error: f64,
    pub mesh_stiffness: f64,
    pub mesh_error: f64,
    pub contact_stress_max: f64,
    pub output_speed: f64,
    pub output_torque: f64,
    pub pinion_x: f64,
    pub pinion_y: f64,
    pub pinion_z: f64,
    pub wheel_x: f64,
    pub wheel_y: f64,
    pub wheel_z: f64,
    pub pinion_wear_depth_max: f64,
    pub wheel_wear_depth_max: f64,
    pub wear_cycles: f64,
    pub surface_updates: f64,
    /// Torque the gearbox applies to the component at flange a / b [N m] (coupled interfaces).
    pub flange_a_tau: f64,
    pub flange_b_tau: f64,
    /// Input flange angle [rad] and speed [rad/s] (mixed interface: the pinion shaft's).
    pub flange_a_phi: f64,
    pub flange_a_w: f64,
    pub pinion_coast_wear_depth_max: f64,
    pub wheel_coast_wear_depth_max: f64,
    /// Output flange angle [rad] and speed [rad/s] (torque interface: the wheel shaft's).
    pub flange_b_phi: f64,
    pub flange_b_w: f64,
    /// Mesh friction loss power [W] and efficiency [-] ([`crate::friction`]).
    pub mesh_power_loss: f64,
    pub mesh_efficiency: f64,
}

/// The coast flanks: their own surfaces (modifications and wear), LTCA tables and wear model.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CoastFlank {
    params: Params,
    surfaces: Surfaces,
    tables: MeshTables,
    wear: WearModel,
    /// Slot loads at the current coast phase (index p·nf + k) and the next step's buffer, and
    /// the points' effective face lengths (same layout).
    loads: Vec<f64>,
    loads_next: Vec<f64>,
    lengths: Vec<f64>,
    lengths_next: Vec<f64>,
    /// True while `loads` are all zero (coast flanks not in contact).
    unloaded: bool,
    /// The coast flanks' surface-independent LTCA model (rebuilt when needed after a restore).
    #[serde(skip)]
    model: Option<Arc<LtcaModel>>,
    /// Some(t): `tables` are `MeshTables::build` of `params` at |torque| t and `surfaces`, bit
    /// for bit (a serialized state then stores t instead of the tables).
    #[serde(default, skip_serializing)]
    tables_torque: Option<f64>,
    /// Friction-loss table of the coast tables.
    #[serde(default)]
    friction: FrictionTable,
}

/// Complete, serializable simulation state.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Simulation {
    params: Params,
    geo: PairGeometry,
    surfaces: Surfaces,
    /// Shared with clones (a view of the simulation, a state copy) until replaced.
    tables: Arc<MeshTables>,
    structure: Structure,
    newmark: Newmark,
    state: State,
    wear: WearModel,
    time: f64,
    /// Simulated time not yet integrated (less than one internal step).
    pending: f64,
    /// Step index within the mesh period (phase = step_in_mesh / steps_per_mesh).
    step_in_mesh: usize,
    steps: u64,
    /// Contact point loads at the current state (index p * slices + k), and the next step's buffer.
    loads: Vec<f64>,
    loads_next: Vec<f64>,
    /// Effective face lengths of the contact points (same layout as `loads`).
    lengths: Vec<f64>,
    lengths_next: Vec<f64>,
    loads_valid: bool,
    /// Mesh damping and the static force it was computed for.
    c_mesh: f64,
    c_mesh_force: f64,
    wear_cycles: f64,
    surface_updates: u64,
    coupling: Coupling,
    flanges: Flanges,
    shafts: Shafts,
    /// Normal backlash along the line of action [m].
    backlash: f64,
    coast: Option<Box<CoastFlank>>,
    /// Coast mirror phase: φ_c = coast_mirror − φ (`drivetrain::coast_mirror_phase`).
    coast_mirror: f64,
    /// |input_torque| the tables are built for (the last nonzero one).
    design_torque: f64,
    /// Coupled interfaces: mesh-period averaged |mesh force| (table load level) [N].
    p_op: f64,
    /// Zero map returned for the coast wear before the coast flanks exist.
    zero_map: Vec<f64>,
    /// A lagged surface update in flight (`wear.update_lag` > 0, [`crate::surface_update`]).
    #[serde(default)]
    pending_update: Option<PendingUpdate>,
    /// The drive flanks' surface-independent LTCA model, shared by every table build of this
    /// simulation (rebuilt when needed after a restore).
    #[serde(skip)]
    ltca_model: Option<Arc<LtcaModel>>,
    /// Some(t): `tables` are `MeshTables::build` of `params` at |torque| t and `surfaces`, bit for
    /// bit (a serialized state then stores t instead of the tables; see `fmi::state_check`).
    #[serde(default, skip_serializing)]
    tables_torque: Option<f64>,
    /// Friction-loss table of the drive tables ([`crate::friction`]).
    #[serde(default)]
    friction: FrictionTable,
    /// The `mesh_misalignment_input` the surfaces and tables are built for [m] (within
    /// mesh_misalignment_tolerance of the current input).
    #[serde(default)]
    tables_misalignment_input: f64,
    /// True if the last lagged update applied a wear model and friction table prepared off the
    /// step path (a diagnostic; false after a restore).
    #[serde(skip)]
    last_update_prepared: bool,
    /// Some((t, n)): the drive tables hold the lowest n load levels of the tables for |torque| t
    /// only ([`MeshTables::build_levels`]); they read the full tables' values up to
    /// [`Simulation::exact_table_force`], and a force beyond it gets more levels before any
    /// look-up (rig interface). None: the full tables.
    #[serde(default)]
    drive_partial: Option<(f64, usize)>,
    /// The rig's (k_m, e_m, κ) per step index at the static force (derived data, refilled on use).
    #[serde(skip)]
    step_excitation: StepExcitation,
}

/// The drive tables of the rig cover this multiple of the largest force they were built or
/// extended for (static force, dynamic mesh force): the rig's dynamic force stays within ±11 %
/// of the static one up to 5000 r/min (yuan2025, `examples/speed_targets forces`), so the tables
/// hold about half of the levels.
pub const TABLE_FORCE_MARGIN: f64 = 1.25;

impl Simulation {
    /// Validate the parameters, build geometry, surfaces and LTCA tables, start from static equilibrium.
    pub fn new(params: Params) -> Result<Simulation, SimError> {
        Simulation::new_for(params, Coupling::Rig)
    }

    /// [`Simulation::new`] for the interface `coupling`: the rig's drive tables hold the load
    /// levels up to [`TABLE_FORCE_MARGIN`] × the static force (more on demand), a coupled
    /// interface's all levels.
    fn new_for(params: Params, coupling: Coupling) -> Result<Simulation, SimError> {
        params.validate()?;
        let geo = PairGeometry::new(&params)?;
        let surfaces = Surfaces::new(&params, &geo)?;
        // the tables' load range comes from |input_torque| (negative = reversed torque)
        let mut tp = params.clone();
        tp.input_torque = params.input_torque.abs();
        let levels = if coupling == Coupling::Rig {
            let p = geo.mesh_force_from_torque(tp.input_torque);
            excitation::levels_covering(&tp, &geo, TABLE_FORCE_MARGIN * p)
        } else {
            usize::MAX
        };
        let model = Arc::new(LtcaModel::new(&params, &geo));
        let parallel = params.threads == 1;
        let tables =
            MeshTables::build_levels(&tp, &geo, &surfaces, model.clone(), parallel, levels)
                .map_err(|e| SimError(e.to_string()))?;
        // from_parts sets up the simulation from the tables; then their torque and levels
        let partial = partial_of(&tp, tp.input_torque, &tables);
        let mut sim = Simulation::from_parts(params, geo, surfaces, tables)?;
        sim.ltca_model = Some(model);
        sim.tables_torque = Some(tp.input_torque);
        sim.drive_partial = partial;
        Ok(sim)
    }

    /// The largest |force| at which the drive tables read the full tables' values (+∞ for the
    /// full tables; see `drive_partial`).
    pub fn exact_table_force(&self) -> f64 {
        match self.drive_partial {
            Some(_) => self
                .tables
                .exact_force_limit(self.params.load_levels as usize),
            None => f64::INFINITY,
        }
    }

    /// The drive tables' load levels: Some((t, n)) for the lowest n levels of the tables for
    /// |torque| t, None for all (what a restore rebuilds).
    pub fn drive_partial(&self) -> Option<(f64, usize)> {
        self.drive_partial
    }

    /// The load levels a drive table build for |torque| `torque` holds: those covering
    /// [`TABLE_FORCE_MARGIN`] × the largest of the static and the dynamic mesh force (rig; all
    /// levels otherwise or for tables that are not partial).
    fn drive_levels_for(&self, torque: f64) -> usize {
        if self.coupling != Coupling::Rig || self.drive_partial.is_none() {
            return usize::MAX;
        }
        let mut tp = self.params.clone();
        tp.input_torque = torque;
        let f = self.static_force().abs().max(self.state.force.abs());
        excitation::levels_covering(&tp, &self.geo, TABLE_FORCE_MARGIN * f)
    }

    /// A force beyond the drive tables' exact range (`exact_table_force`) is about to be looked
    /// up: rebuild them with the levels that cover it (the same surfaces, torque and model: the
    /// values read so far stay what they were, bit for bit).
    #[inline(never)]
    fn cover_force(&mut self, force: f64) -> Result<(), SimError> {
        let Some((torque, n)) = self.drive_partial else {
            return Ok(());
        };
        let mut tp = self.params.clone();
        tp.input_torque = torque;
        let want = excitation::levels_covering(&tp, &self.geo, TABLE_FORCE_MARGIN * force).max(n);
        let tables = self
            .drive_tables(torque, want)
            .map_err(|e| SimError(format!("LTCA tables for a mesh force of {force:.1} N: {e}")))?;
        self.set_drive_tables(torque, tables);
        self.friction = FrictionTable::build(&self.params, &self.geo, &self.tables);
        Ok(())
    }

    /// Make `tables`, built by [`Simulation::drive_tables`] for |torque| `torque`, the drive
    /// tables: their torque and the load levels they hold (`tables_torque`, `drive_partial`).
    fn set_drive_tables(&mut self, torque: f64, tables: MeshTables) {
        self.drive_partial = partial_of(&self.params, torque, &tables);
        self.tables = Arc::new(tables);
        self.tables_torque = Some(torque);
    }

    /// The drive tables of the current surfaces for |torque| `torque`, the lowest `levels` load
    /// levels ([`MeshTables::build_levels`]), with the simulation's LTCA model.
    fn drive_tables(
        &mut self,
        torque: f64,
        levels: usize,
    ) -> Result<MeshTables, crate::ltca::LtcaError> {
        flank_tables(
            &self.params,
            torque,
            &self.geo,
            &self.surfaces,
            &mut self.ltca_model,
            self.params.threads == 1,
            levels,
        )
    }

    /// The drive flanks' surface-independent LTCA model (built on first use).
    fn drive_model(&mut self) -> Arc<LtcaModel> {
        let (p, g) = (&self.params, &self.geo);
        self.ltca_model
            .get_or_insert_with(|| Arc::new(LtcaModel::new(p, g)))
            .clone()
    }

    /// Install tables rebuilt for a restored state (`fmi::state_check`): each with the torque it
    /// was built for by `MeshTables::build` from the stored parameters and surfaces, and the
    /// surface-independent LTCA model it was built with (kept for the next table builds).
    pub fn install_rebuilt_tables(
        &mut self,
        drive: Option<(MeshTables, f64, Arc<LtcaModel>)>,
        coast: Option<(MeshTables, f64, Arc<LtcaModel>)>,
    ) {
        if let Some((t, torque, model)) = drive {
            self.tables = Arc::new(t);
            self.tables_torque = Some(torque);
            self.ltca_model = Some(model);
        }
        if let (Some((t, torque, model)), Some(c)) = (coast, self.coast.as_mut()) {
            c.tables = t;
            c.tables_torque = Some(torque);
            c.model = Some(model);
        }
    }

    /// The drive and coast flanks' surface-independent LTCA models built so far, each with the
    /// parameters it is for (a restore reuses them for a state with the same parameters).
    #[allow(clippy::type_complexity)]
    pub fn ltca_models(
        &self,
    ) -> (
        Option<(&Params, Arc<LtcaModel>)>,
        Option<(&Params, Arc<LtcaModel>)>,
    ) {
        (
            self.ltca_model.clone().map(|m| (&self.params, m)),
            self.coast
                .as_ref()
                .and_then(|c| c.model.clone().map(|m| (&c.params, m))),
        )
    }

    /// Replace the tables marked as the plain rebuild for the design torque (see
    /// [`Simulation::tables_torques`]) by empty ones, keeping the marks: for a copy that is
    /// serialized as a compact state only (the compaction writes the torque instead of such
    /// tables).
    pub fn drop_rebuildable_tables(&mut self) {
        let (drive, coast) = self.tables_torques();
        if drive.is_some() {
            self.tables = Arc::default();
        }
        if let Some(c) = self.coast.as_mut().filter(|_| coast.is_some()) {
            c.tables = MeshTables::default();
        }
    }

    /// The torques the drive and coast tables are the plain rebuild for (`MeshTables::build` of
    /// the parameters at that |torque| and the current surfaces, bit for bit), where that torque
    /// is the design torque (the torque a restore rebuilds them for); None otherwise.
    pub fn tables_torques(&self) -> (Option<f64>, Option<f64>) {
        let d = self.design_torque.to_bits();
        let current = |t: Option<f64>| t.filter(|t| t.to_bits() == d);
        (
            current(self.tables_torque),
            current(self.coast.as_ref().and_then(|c| c.tables_torque)),
        )
    }

    /// Build from given surfaces and mesh tables (e.g. synthetic tables in tests, or tables shared
    /// between the runs of a speed sweep). Starts from static equilibrium.
    pub fn from_parts(
        params: Params,
        geo: PairGeometry,
        surfaces: Surfaces,
        tables: MeshTables,
    ) -> Result<Simulation, SimError> {
        params.validate()?;
        let np = surfaces.pinion.n_profile();
        let nf = surfaces.pinion.n_face();
        if np != params.n_profile as usize || nf != params.n_face as usize || tables.slices != nf {
            return Err(SimError(format!(
                "surface grid {np}x{nf} / table slices {} do not match n_profile = {}, n_face = {}",
                tables.slices, params.n_profile, params.n_face
            )));
        }
        let structure = Structure::new(&params, &geo);
        let dt = internal_dt(&params, &geo);
        let shafts = Shafts::new(&params, &geo);
        let backlash = drivetrain::backlash(&params, &geo);
        let coast_mirror = drivetrain::coast_mirror_phase(&geo, backlash);
        let design_torque = params.input_torque.abs();
        let newmark = Newmark::new(&structure, dt);
        let wear = WearModel::new(&params, &geo, &surfaces);
        let friction = FrictionTable::build(&params, &geo, &tables);
        let tables_misalignment_input = params.mesh_misalignment_input;
        // one trailing zero entry: the load of a slot that left (see WearModel::accumulate_step)
        let m = tables.pairs * tables.slices + 1;
        let mut sim = Simulation {
            params,
            geo,
            surfaces,
            tables: Arc::new(tables),
            structure,
            newmark,
            state: State::default(),
            wear,
            time: 0.0,
            pending: 0.0,
            step_in_mesh: 0,
            steps: 0,
            loads: vec![0.0; m],
            loads_next: vec![0.0; m],
            lengths: vec![0.0; m],
            lengths_next: vec![0.0; m],
            loads_valid: false,
            c_mesh: 0.0,
            c_mesh_force: f64::NAN,
            wear_cycles: 0.0,
            surface_updates: 0,
            coupling: Coupling::Rig,
            flanges: Flanges::default(),
            shafts,
            backlash,
            coast: None,
            coast_mirror,
            design_torque,
            p_op: 0.0,
            zero_map: vec![0.0; np * nf],
            pending_update: None,
            ltca_model: None,
            tables_torque: None,
            friction,
            tables_misalignment_input,
            last_update_prepared: false,
            step_excitation: StepExcitation::default(),
            drive_partial: None,
        };
        sim.update_mesh_damping();
        sim.reset_to_static_equilibrium()?;
        Ok(sim)
    }

    /// A simulation with the given drivetrain coupling. Coupled interfaces start at the flange
    /// start values (`flange_*` parameters) with the gears just touching on the drive flank
    /// without load (the wheel angle is corrected by the mesh's static clearance); the mixed
    /// interface's pinion (outputs `flange_a.phi/w`) starts at the load flange's rigid kinematics
    /// (`flange_a_phi`/`flange_a_w` are not used there).
    pub fn with_coupling(params: Params, coupling: Coupling) -> Result<Simulation, SimError> {
        let mut sim = Simulation::new_for(params, coupling)?;
        if coupling != Coupling::Rig {
            sim.set_coupling(coupling)?;
        }
        Ok(sim)
    }

    fn set_coupling(&mut self, coupling: Coupling) -> Result<(), SimError> {
        self.coupling = coupling;
        self.check_neighbours()?;
        self.structure = self.build_structure();
        self.flanges = Flanges::from_params(&self.params, self.time);
        self.ensure_coast()?;
        let f = &self.flanges;
        self.p_op = if matches!(coupling, Coupling::Mixed | Coupling::Torque) {
            self.geo.mesh_force_from_torque(f.tau_a.abs())
        } else {
            0.0
        };
        let mut st = State::default();
        st.q[3] = f.phi_a;
        st.v[3] = f.w_a;
        if coupling == Coupling::Torque {
            // flange speeds are outputs: start at `start_speed`, the wheel at the rigid kinematics
            let (i, w0) = (self.geo.ratio(), self.params.drive.start_speed);
            st.v[3] = w0;
            st.q[7] = -f.phi_a / i;
            st.v[7] = -w0 / i;
        } else {
            st.q[7] = -f.phi_b;
            st.v[7] = -f.w_b;
        }
        if coupling == Coupling::Mixed {
            // flange_a.phi/w are outputs (calculated): the pinion starts at the rigid kinematics
            // of the load flange, φ_a = i·φ_b, ω_a = i·ω_b (MSL IdealGear). A pinion at rest
            // against a moving load flange is an impact through the output shaft (docs/coupling.md)
            let i = self.geo.ratio();
            st.q[3] = i * f.phi_b;
            st.v[3] = i * f.w_b;
        }
        let (k, e) = self.tables.excitation(self.phase(), self.p_op);
        let v = &self.structure.v;
        let delta0 = v[3] * st.q[3] + v[7] * st.q[7];
        st.q[7] += (e - delta0) / v[7];
        st.delta = e;
        st.delta_dot = v[3] * st.v[3] + v[7] * st.v[7];
        st.k_m = k;
        st.e_m = e;
        st.in_contact = true;
        st.flank = 1;
        self.state = st;
        self.newmark = Newmark::new(&self.structure, self.internal_step());
        self.c_mesh_force = f64::NAN;
        self.update_mesh_damping();
        self.refresh_loads();
        self.refresh_coast_loads();
        Ok(())
    }

    /// M, K, C of the coupling: the rig's structure; coupled interfaces add the shafts on the
    /// torsional DOFs (diagonal, so the Sherman–Morrison step is unchanged) and have no rigid mode.
    fn build_structure(&self) -> Structure {
        let mut s = Structure::new(&self.params, &self.geo);
        match self.coupling {
            Coupling::Rig => return s,
            Coupling::Compliant => {
                s.stiffness[3] = self.shafts.k_in;
                s.damping[3] = self.shafts.c_in;
            }
            Coupling::Mixed => s.mass[3] += self.params.drive.input_inertia,
            Coupling::Torque => {
                // flange inertias rigidly on the gears, no shaft springs (torque-driven flanges)
                s.mass[3] += self.params.drive.input_inertia;
                s.mass[7] += self.params.drive.output_inertia;
                s.rigid = [0.0; dynamics::NDOF];
                return s;
            }
        }
        s.stiffness[7] = self.shafts.k_out;
        s.damping[7] = self.shafts.c_out;
        s.rigid = [0.0; dynamics::NDOF];
        s
    }

    pub fn coupling(&self) -> Coupling {
        self.coupling
    }
    /// Resolved normal backlash [m].
    pub fn backlash(&self) -> f64 {
        self.backlash
    }
    /// Resolved shaft spring-dampers.
    pub fn shafts(&self) -> &Shafts {
        &self.shafts
    }
    /// The coast flanks (None until first needed in the rig).
    pub fn coast_surfaces(&self) -> Option<&Surfaces> {
        self.coast.as_ref().map(|c| &c.surfaces)
    }
    pub fn coast_tables(&self) -> Option<&MeshTables> {
        self.coast.as_ref().map(|c| &c.tables)
    }
    /// Coast phase φ_c ∈ [0, 1) for drive phase φ (see [`drivetrain::coast_mirror_phase`]).
    #[inline]
    pub fn coast_phase(&self, phase: f64) -> f64 {
        phase_fraction(self.coast_mirror - phase)
    }
    /// Unwrapped mesh phase [base pitches]: rig from the step index, coupled from the pinion angle.
    pub fn mesh_phase_unwrapped(&self) -> f64 {
        match self.coupling {
            Coupling::Rig => self.phase(),
            _ => self.state.q[3] * self.geo.pinion.teeth as f64 / (2.0 * std::f64::consts::PI),
        }
    }

    /// Parameters with `input_torque` = the design torque (tables' load range).
    fn table_params(&self, base: &Params) -> Params {
        let mut p = base.clone();
        p.input_torque = self.design_torque;
        p
    }

    /// Build the coast flanks (surfaces, LTCA tables, wear model) if they do not exist yet.
    pub fn ensure_coast(&mut self) -> Result<(), SimError> {
        if self.coast.is_some() {
            return Ok(());
        }
        let cp = drivetrain::coast_params(&self.params);
        // the surfaces of the misalignment the drive tables are built for
        let mut cps = cp.clone();
        cps.mesh_misalignment_input = self.tables_misalignment_input;
        let surfaces = Surfaces::new(&cps, &self.geo)?;
        let mut model = None;
        let torque = self.design_torque;
        let tables = flank_tables(
            &cp,
            torque,
            &self.geo,
            &surfaces,
            &mut model,
            self.params.threads == 1,
            usize::MAX,
        )
        .map_err(|e| SimError(format!("coast flank LTCA: {e}")))?;
        let wear = WearModel::new(&cp, &self.geo, &surfaces);
        let m = tables.pairs * tables.slices + 1;
        let friction = FrictionTable::build(&cp, &self.geo, &tables);
        self.coast = Some(Box::new(CoastFlank {
            friction,
            params: cp,
            surfaces,
            tables,
            wear,
            loads: vec![0.0; m],
            loads_next: vec![0.0; m],
            lengths: vec![0.0; m],
            lengths_next: vec![0.0; m],
            unloaded: false,
            model,
            tables_torque: Some(torque),
        }));
        self.refresh_coast_loads();
        Ok(())
    }

    fn refresh_coast_loads(&mut self) {
        let ph = self.coast_phase(self.phase());
        let f = -self.state.force;
        if let Some(c) = self.coast.as_mut() {
            c.tables
                .point_loads_lengths(ph, f, &mut c.loads, &mut c.lengths);
            c.unloaded = !(f > 0.0);
        }
    }

    /// Coast mesh term at drive phase φ and load level p (> 0), if the coast flanks exist.
    #[inline]
    fn coast_mesh(&self, phase: f64, p: f64) -> Option<CoastMesh> {
        coast_mesh_of(&self.coast, self.coast_mirror, self.backlash, phase, p)
    }

    /// Put the dynamic state into static equilibrium at the current phase and input torque
    /// (velocities and accelerations zero); keeps the surfaces and the wear. A negative torque
    /// loads the coast flanks (built here if needed).
    pub fn reset_to_static_equilibrium(&mut self) -> Result<(), SimError> {
        let p = self.static_force();
        let (k, e) = if p < 0.0 {
            self.ensure_coast()?;
            let c = self.coast_mesh(self.phase(), -p).expect("coast built");
            (c.k, c.e)
        } else {
            self.tables.excitation(self.phase(), p)
        };
        self.state = State::static_equilibrium(&self.structure, k, e, p);
        self.refresh_loads();
        self.refresh_coast_loads();
        Ok(())
    }

    pub fn params(&self) -> &Params {
        &self.params
    }
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn geometry(&self) -> &PairGeometry {
        &self.geo
    }
    pub fn surfaces(&self) -> &Surfaces {
        &self.surfaces
    }
    pub fn tables(&self) -> &MeshTables {
        &self.tables
    }
    pub fn structure(&self) -> &Structure {
        &self.structure
    }
    pub fn dynamic_state(&self) -> &State {
        &self.state
    }
    pub fn wear_model(&self) -> &WearModel {
        &self.wear
    }
    /// Internal steps taken so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Current mesh phase ∈ [0, 1) of a base pitch.
    pub fn phase(&self) -> f64 {
        match self.coupling {
            Coupling::Rig => self.step_in_mesh as f64 / self.params.steps_per_mesh as f64,
            _ => phase_fraction(self.mesh_phase_unwrapped()),
        }
    }
    /// Internal step size [s]: rig at the current input speed; coupled from the current pinion
    /// speed ([`drivetrain::coupled_step`]).
    pub fn internal_step(&self) -> f64 {
        let h = internal_dt(&self.params, &self.geo);
        match self.coupling {
            Coupling::Rig => h,
            _ => drivetrain::coupled_step(h, self.params.input_speed, self.state.v[3]),
        }
    }
    /// Static mesh force of the current input torque, P = T_p/(r_b1 cos β_b) [N] (rig; < 0 on
    /// the coast flanks); coupled interfaces: the averaged |mesh force| (table load level).
    pub fn static_force(&self) -> f64 {
        match self.coupling {
            Coupling::Rig => self.geo.mesh_force_from_torque(self.params.input_torque),
            _ => self.p_op,
        }
    }
    /// Mesh damping c_m = 2ζ·sqrt(k̄_m·m_e) [N s/m].
    pub fn mesh_damping(&self) -> f64 {
        self.c_mesh
    }
    /// Undamped modes of M and K_s + k̄_m VᵀV at the current static force.
    pub fn modes(&self) -> Vec<dynamics::Mode> {
        self.structure
            .modes(self.tables.mean_stiffness(self.static_force()))
    }

    /// Set the input speed [rad/s] (takes effect from the next step).
    pub fn set_input_speed(&mut self, w: f64) -> Result<(), ParamError> {
        self.params.set("input_speed", w)
    }
    /// Set the input torque [N m] (takes effect from the next step; negative = reversed).
    pub fn set_input_torque(&mut self, t: f64) -> Result<(), ParamError> {
        let old = self.params.input_torque;
        self.params.set("input_torque", t)?;
        if let Err(e) = self.cover_static_force() {
            self.params.input_torque = old;
            return Err(ParamError::new("input_torque", t, e.0));
        }
        if t.abs() >= 1e-3 {
            self.design_torque = t.abs();
        }
        Ok(())
    }

    /// The static force of a new input torque within the drive tables' exact range (read by the
    /// outputs before the next step).
    fn cover_static_force(&mut self) -> Result<(), SimError> {
        let p = self.static_force().abs();
        if self.coupling == Coupling::Rig && p > self.exact_table_force() {
            self.cover_force(p)?;
        }
        Ok(())
    }
    /// Set a flange input (`flange_a.phi`, `flange_a.w`, `flange_a.tau`, `flange_b.phi`,
    /// `flange_b.w`) at the current time; angles are extrapolated with the speeds from here.
    pub fn set_flange(&mut self, name: &str, v: f64) -> Result<(), ParamError> {
        let spec = crate::params::find_param(name)
            .ok_or_else(|| ParamError::new(name, v, "unknown parameter"))?;
        self.set_flange_param(spec, v)
    }
    /// [`Simulation::set_flange`] with the parameter's table entry at hand (the FMI layer's path:
    /// no look-up by name at every communication step).
    pub fn set_flange_param(&mut self, spec: &'static ParamSpec, v: f64) -> Result<(), ParamError> {
        let name = spec.name;
        spec.check(v)?;
        let t = self.time;
        let f = &mut self.flanges;
        f.phi_a = f.phi_a_at(t);
        f.phi_b = f.phi_b_at(t);
        f.t0 = t;
        match name {
            "flange_a.phi" => f.phi_a = v,
            "flange_a.w" => f.w_a = v,
            "flange_a.tau" => f.tau_a = v,
            "flange_b.tau" => f.tau_b = v,
            "flange_b.phi" => f.phi_b = v,
            "flange_b.w" => f.w_b = v,
            _ => return Err(ParamError::new(name, v, "not a flange input")),
        }
        (spec.set)(&mut self.params, v);
        Ok(())
    }
    /// Change a tunable parameter during the simulation (variability Tunable or Input; parameters
    /// that change the geometry, the tables or array sizes are refused).
    pub fn set_tunable(&mut self, name: &str, v: f64) -> Result<(), ParamError> {
        let spec = crate::params::find_param(name)
            .ok_or_else(|| ParamError::new(name, v, "unknown parameter"))?;
        if !matches!(spec.variability, Variability::Tunable | Variability::Input) {
            return Err(ParamError::new(
                name,
                v,
                "not tunable during a simulation (fixed after initialization)",
            ));
        }
        let old = self.params.clone();
        self.params.set(name, v)?;
        // the tunable parameters of today do not enter the LTCA; any other one would make the
        // tables differ from their plain rebuild
        const NOT_IN_LTCA: [&str; 7] = [
            "mesh_damping_ratio",
            "support_damping_ratio",
            "wear.boundary_coefficient",
            "wear.acceleration",
            "wear.update_threshold",
            "wear.enabled",
            "oil_temperature",
        ];
        if !NOT_IN_LTCA.contains(&name) {
            self.tables_torque = None;
            if let Some(c) = self.coast.as_mut() {
                c.tables_torque = None;
            }
        }
        match name {
            "oil_temperature" => self.oil_temperature_changed(&old),
            "input_torque" => {
                if let Err(e) = self.cover_static_force() {
                    self.params = old;
                    return Err(ParamError::new(name, v, e.0));
                }
            }
            "mesh_misalignment_input" => {
                if let Some(c) = self.coast.as_mut() {
                    c.params.mesh_misalignment_input = v;
                }
                if let Err(e) = self.misalignment_changed() {
                    if let Some(c) = self.coast.as_mut() {
                        c.params.mesh_misalignment_input = old.mesh_misalignment_input;
                    }
                    self.params = old;
                    return Err(ParamError::new(name, v, e.0));
                }
            }
            _ => {}
        }
        if name == "support_damping_ratio" {
            self.structure = self.build_structure();
            self.newmark = Newmark::new(&self.structure, self.internal_step());
        }
        if name == "mesh_damping_ratio" {
            self.c_mesh_force = f64::NAN;
            self.update_mesh_damping();
        }
        Ok(())
    }

    /// A new oil temperature: rescale the wear model's film factors (Eq. 15: ∝ α^0.54·η^0.7) and
    /// the friction tables' viscosity term; nothing is recomputed per step.
    fn oil_temperature_changed(&mut self, old: &Params) {
        let lub = crate::tribology::Lubricant::new(&self.params.lubricant);
        let factor = |t: f64| {
            crate::tribology::film_lubricant_factor(lub.pressure_viscosity(t), lub.dynamic(t))
        };
        let (t0, t1) = (old.oil_temperature, self.params.oil_temperature);
        if t0 == t1 {
            return;
        }
        let r = factor(t1) / factor(t0);
        let eta = lub.dynamic(t1);
        self.wear.scale_film(r);
        self.friction.set_viscosity(eta);
        if let Some(c) = self.coast.as_mut() {
            c.wear.scale_film(r);
            c.friction.set_viscosity(eta);
            c.params.oil_temperature = t1;
        }
    }

    /// A new run-time misalignment: if mesh_misalignment_input moved by more than
    /// mesh_misalignment_tolerance from the one the tables are built for, rebuild the flank fields
    /// with the new linear separation (keeping the wear) and solve the LTCA tables again (drive and
    /// coast flanks; the cost of a surface update, once per such change, in the call that sets the
    /// input, never inside a step).
    fn misalignment_changed(&mut self) -> Result<(), SimError> {
        let input = self.params.mesh_misalignment_input;
        if !((input - self.tables_misalignment_input).abs()
            > self.params.mesh_misalignment_tolerance)
        {
            return Ok(());
        }
        let mut surfaces = Surfaces::new(&self.params, &self.geo)?;
        surfaces.take_wear(&self.surfaces);
        let tp = self.table_params(&self.params);
        let tables = MeshTables::build_with(&tp, &self.geo, &surfaces, self.params.threads == 1)
            .map_err(|e| SimError(format!("misalignment update: {e}")))?;
        let dt = self.design_torque;
        let coast = match self.coast.as_ref() {
            Some(c) => {
                let mut cs = Surfaces::new(&c.params, &self.geo)?;
                cs.take_wear(&c.surfaces);
                let mut p = c.params.clone();
                p.input_torque = dt;
                let ct = MeshTables::build_with(&p, &self.geo, &cs, self.params.threads == 1)
                    .map_err(|e| SimError(format!("coast misalignment update: {e}")))?;
                Some((cs, ct))
            }
            None => None,
        };
        // all built: commit
        self.surfaces = surfaces;
        self.tables = Arc::new(tables);
        self.drive_partial = None;
        self.friction = FrictionTable::build(&self.params, &self.geo, &self.tables);
        if let (Some(c), Some((cs, ct))) = (self.coast.as_mut(), coast) {
            c.surfaces = cs;
            c.tables = ct;
            c.friction = FrictionTable::build(&c.params, &self.geo, &c.tables);
        }
        self.tables_misalignment_input = input;
        self.c_mesh_force = f64::NAN;
        self.update_mesh_damping();
        self.refresh_loads();
        self.refresh_coast_loads();
        Ok(())
    }

    /// Misalignment the LTCA tables are built for [m] (mesh_misalignment + the input, within
    /// mesh_misalignment_tolerance of the current total).
    pub fn tables_misalignment(&self) -> f64 {
        self.params.mesh_misalignment + self.tables_misalignment_input
    }

    /// Friction loss torque on the wheel [N m] (≥ 0) at drive phase φ, mesh force F (< 0: the
    /// coast flanks) and pinion speed ω₁.
    fn loss_torque(&self, phase: f64, force: f64, omega_p: f64) -> f64 {
        if force >= 0.0 {
            self.friction.wheel_torque(phase, force, omega_p)
        } else {
            self.coast.as_ref().map_or(0.0, |c| {
                c.friction
                    .wheel_torque(self.coast_phase(phase), -force, omega_p)
            })
        }
    }

    /// Loss of the mesh at the current state ([`friction::mesh_loss`]): the rig at its nominal
    /// speeds, the coupled interfaces at the actual ones.
    pub fn mesh_loss(&self) -> friction::MeshLoss {
        let st = &self.state;
        let (w_p, w_g) = match self.coupling {
            Coupling::Rig => (
                self.params.input_speed,
                self.params.input_speed / self.geo.ratio(),
            ),
            _ => (st.v[3], -st.v[7]),
        };
        let t = self.loss_torque(self.phase(), st.force, w_p);
        friction::mesh_loss(t, st.force, w_p, w_g, self.friction.power_arm)
    }

    /// Friction-loss tables of the drive flanks.
    pub fn friction_table(&self) -> &FrictionTable {
        &self.friction
    }

    /// Advance by `dt` seconds (> 0, finite). Internal Newmark steps of fixed size; the
    /// remainder is carried to the next call. Returns an error (state unchanged) if dt is invalid or
    /// would need more internal steps than allowed in one call. An error while rebuilding the LTCA
    /// tables at a surface update is returned too; the state is then consistent up to that step.
    pub fn advance(&mut self, dt: f64) -> Result<(), SimError> {
        if !(dt > 0.0 && dt.is_finite()) {
            return Err(SimError(format!("step size {dt} must be > 0 and finite")));
        }
        if self.coupling != Coupling::Rig {
            return self.advance_coupled(dt);
        }
        let h = self.internal_step();
        let total = self.pending + dt;
        let n = (total / h * (1.0 + 1e-12)).floor();
        if n > MAX_STEPS_PER_CALL {
            return Err(SimError(format!(
                "communication step {dt} s needs {n:.3e} internal steps of {h:.3e} s (limit {MAX_STEPS_PER_CALL:.0e} per call): the largest allowed step is {:.4e} s",
                MAX_STEPS_PER_CALL * h - self.pending
            )));
        }
        if self.newmark.dt != h {
            self.newmark = Newmark::new(&self.structure, h);
        }
        let n = n as u64;
        // the input torque holds through the call: its static force once, not per step
        let (p_static, cos_bb) = (self.static_force(), self.geo.base_helix_angle.cos());
        for i in 0..n {
            if let Err(e) = self.step_once(p_static, cos_bb) {
                // keep time consistent with the steps actually taken
                self.time += (i + 1) as f64 * h - self.pending;
                self.pending = 0.0;
                return Err(e);
            }
        }
        if self.params.wear.enabled == 1 && !self.loads_valid {
            // the last step was not booked (wear sampling): the loads the outputs read
            self.refresh_step_loads();
        }
        self.pending = (total - n as f64 * h).max(0.0);
        self.time += dt;
        Ok(())
    }

    /// Coupled interfaces: internal steps of the speed-dependent size while they fit into the
    /// carried remainder + dt (the remainder is carried to the next call).
    fn advance_coupled(&mut self, dt: f64) -> Result<(), SimError> {
        let total = self.pending + dt;
        let h0 = self.internal_step();
        let limit = drivetrain::MAX_COUPLED_STEPS_PER_CALL;
        if total / h0 > limit {
            return Err(SimError(format!(
                "communication step {dt} s needs about {:.3e} internal steps of {h0:.3e} s (limit {limit:.0e} per call): the largest allowed step is {:.4e} s at the current speed",
                total / h0,
                limit * h0 - self.pending
            )));
        }
        let (j_a, j_b) = (
            self.params.drive.neighbour_input_inertia,
            self.params.drive.neighbour_output_inertia,
        );
        let dt_int = internal_dt(&self.params, &self.geo);
        let h_stable = drivetrain::stable_step(self.coupling, &self.shafts, j_a, j_b, dt_int);
        if (j_a > 0.0 || j_b > 0.0) && dt > h_stable {
            return Err(SimError(format!(
                "communication step {dt} s exceeds the stable step {h_stable:.3e} s of the {} interface's shaft coupling with the given neighbour inertias (neighbour.input_inertia = {j_a}, neighbour.output_inertia = {j_b} kg m2; {}); use smaller steps, softer or more damped shafts, or the torque interface",
                self.coupling.name(),
                self.stable_step_text()
            )));
        }
        let t_start = self.time - self.pending;
        let mut done = 0.0;
        let mut n = 0.0;
        loop {
            let h = self.internal_step();
            if done + h > total * (1.0 + 1e-12) {
                break;
            }
            let t_end = t_start + done + h;
            let r = self.step_coupled(h, t_end).and_then(|_| {
                n += 1.0;
                self.check_envelope(n, dt, t_end)
            });
            if let Err(e) = r {
                self.time = t_end;
                self.pending = 0.0;
                return Err(e);
            }
            done += h;
        }
        self.pending = (total - done).max(0.0);
        self.time += dt;
        Ok(())
    }

    /// Stable communication steps of the shafts (formula of [`drivetrain::shaft_stable_step`]).
    pub fn stable_step_text(&self) -> String {
        let sh = &self.shafts;
        let d = &self.params.drive;
        let dt = internal_dt(&self.params, &self.geo);
        let fmt = |h: f64| {
            if h > 0.0 {
                format!("{h:.3e} s")
            } else {
                "none (2c/k below the internal step)".to_string()
            }
        };
        let a = fmt(drivetrain::shaft_stable_step(
            sh.k_in,
            sh.c_in,
            d.neighbour_input_inertia,
            dt,
        ));
        let b = fmt(drivetrain::shaft_stable_step(
            sh.k_out,
            sh.c_out,
            d.neighbour_output_inertia,
            dt,
        ));
        match self.coupling {
            Coupling::Rig => "rig: no flange coupling".to_string(),
            Coupling::Torque => "torque interface: no spring across the FMU boundary".to_string(),
            Coupling::Compliant => format!(
                "stable step min(2c/k, 2J_n/c) if 2c/k > internal step {dt:.3e} s: input shaft {a} (k = {:.3e} N m/rad, c = {:.3e} N m s/rad), output shaft {b} (k = {:.3e}, c = {:.3e})",
                sh.k_in, sh.c_in, sh.k_out, sh.c_out
            ),
            Coupling::Mixed => format!(
                "stable step min(2c/k, 2J_n/c) if 2c/k > internal step {dt:.3e} s: output shaft {b} (k = {:.3e} N m/rad, c = {:.3e} N m s/rad)",
                sh.k_out, sh.c_out
            ),
        }
    }

    /// Direct feedthrough ∂(output)/∂(input) at the current state (the partial derivatives an
    /// implicit master needs; 0 where an output does not depend directly on the input). The flange
    /// torques are τ = ∓[k(φ(t_s) − θ) + c(w − ω)] with φ(t_s) = φ + w·(t_s − t_0) extrapolated to
    /// the state's time t_s = time − pending ([`Simulation::outputs`]), so ∂τ/∂φ = ∓k and
    /// ∂τ/∂w = ∓(c + k·(t_s − t_0)). The torque interface's outputs (angles, speeds) are states.
    pub fn output_input_derivative(&self, output: &str, input: &str) -> f64 {
        let sh = &self.shafts;
        let lag = self.time - self.pending - self.flanges.t0;
        match (self.coupling, output, input) {
            (Coupling::Compliant, "flange_a.tau", "flange_a.phi") => -sh.k_in,
            (Coupling::Compliant, "flange_a.tau", "flange_a.w") => -(sh.c_in + sh.k_in * lag),
            (Coupling::Compliant | Coupling::Mixed, "flange_b.tau", "flange_b.phi") => -sh.k_out,
            (Coupling::Compliant | Coupling::Mixed, "flange_b.tau", "flange_b.w") => {
                -(sh.c_out + sh.k_out * lag)
            }
            _ => 0.0,
        }
    }

    /// Refuse given neighbour inertias for which a shaft across the FMU boundary has no stable
    /// communication step under a plain Jacobi master ([`drivetrain::shaft_stable_step`] = 0).
    fn check_neighbours(&self) -> Result<(), SimError> {
        let (sh, d) = (&self.shafts, &self.params.drive);
        let dt = internal_dt(&self.params, &self.geo);
        let mut across = vec![(
            "neighbour.output_inertia",
            d.neighbour_output_inertia,
            "output_shaft",
            sh.k_out,
            sh.c_out,
        )];
        match self.coupling {
            Coupling::Compliant => across.push((
                "neighbour.input_inertia",
                d.neighbour_input_inertia,
                "input_shaft",
                sh.k_in,
                sh.c_in,
            )),
            Coupling::Mixed => {}
            Coupling::Rig | Coupling::Torque => return Ok(()),
        }
        for (name, j, shaft, k, c) in across {
            if j > 0.0 && drivetrain::shaft_stable_step(k, c, j, dt) == 0.0 {
                return Err(SimError(format!(
                    "{name} = {j} kg m2 is given, but the {} interface has no stable communication step for it under a plain Jacobi master: {shaft}.stiffness k = {k:.4e} N m/rad and {shaft}.damping c = {c:.4e} N m s/rad give 2c/k = {:.3e} s, below the internal step {dt:.3e} s (a stable step needs 2c/k above it: a softer or more damped shaft); or use the torque interface",
                    self.coupling.name(),
                    2.0 * c / k
                )));
            }
        }
        Ok(())
    }

    /// Physical envelope of a coupled run (after `n` internal steps of a communication step dt):
    /// speed, mesh force and the internal step count per call; crossing it is divergence.
    fn check_envelope(&self, n: f64, dt: f64, t: f64) -> Result<(), SimError> {
        let w_nom = self.params.input_speed;
        let w_p = self.state.v[3];
        let f_nom = self
            .geo
            .mesh_force_from_torque(self.params.input_torque.abs())
            .max(self.geo.mesh_force_from_torque(self.flanges.tau_a.abs()));
        let f = self.state.force;
        let why = if !(w_p.abs() <= drivetrain::SPEED_ENVELOPE * w_nom) {
            format!(
                "pinion speed {w_p:.4e} rad/s is beyond {}x the nominal input_speed {w_nom:.4e} rad/s",
                drivetrain::SPEED_ENVELOPE
            )
        } else if !(f.abs() <= drivetrain::FORCE_ENVELOPE * f_nom) {
            format!(
                "mesh force {f:.4e} N is beyond {}x the nominal mesh force {f_nom:.4e} N",
                drivetrain::FORCE_ENVELOPE
            )
        } else if n > drivetrain::MAX_COUPLED_STEPS_PER_CALL {
            format!(
                "{n:.0} internal steps in one communication step (limit {:.0e}; pinion speed {w_p:.4e} rad/s)",
                drivetrain::MAX_COUPLED_STEPS_PER_CALL
            )
        } else {
            return Ok(());
        };
        Err(SimError(format!(
            "motion left the physical envelope at t = {t:.6} s: {why}. Likely cause: the co-simulation coupling is unstable at the communication step {dt} s ({}); reduce the step, use softer shafts or the torque interface",
            self.stable_step_text()
        )))
    }

    /// Run exactly `n` internal steps (no remainder bookkeeping beyond the time).
    pub fn run_steps(&mut self, n: u64) -> Result<(), SimError> {
        if self.coupling != Coupling::Rig {
            for _ in 0..n {
                let h = self.internal_step();
                let t_end = self.time - self.pending + h;
                self.step_coupled(h, t_end)?;
                self.time += h;
            }
            return Ok(());
        }
        let h = self.internal_step();
        if self.newmark.dt != h {
            self.newmark = Newmark::new(&self.structure, h);
        }
        let (p_static, cos_bb) = (self.static_force(), self.geo.base_helix_angle.cos());
        for i in 0..n {
            if let Err(e) = self.step_once(p_static, cos_bb) {
                self.time += (i + 1) as f64 * h;
                return Err(e);
            }
        }
        self.time += n as f64 * h;
        Ok(())
    }

    /// One Newmark step of the two-sided mesh (Eqs. 4–7) with the excitation k_m, e_m and the
    /// shaft torques of either coupling; refreshes the wear's point loads first if they are stale.
    /// The coast mesh term (drive phase `phase`, load level `p`) is looked up only if the drive
    /// flank leaves contact. `kappa`: the wheel lever κ at (`phase`, `p`), read when
    /// `state.flank` = 1; `book`: the step's wear is booked (wear on, a sampled mesh cycle).
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn integrate_mesh(
        &mut self,
        k_m: f64,
        e_m: f64,
        t_p: f64,
        t_g: f64,
        phase: f64,
        p: f64,
        kappa: f64,
        cos_bb: f64,
        book: bool,
    ) {
        // wheel tip edge contacts on the pinion flank act on the wheel with the lever h₂ ≠ r_b2:
        // the wheel's mesh torque is r_b2·cos β_b·κ·F (`MeshTables::wheel_lever`). Simplification:
        // the part (κ − 1) enters as a wheel torque from the mesh force of the previous step (the
        // mesh projection vector of the Newmark step keeps r_b2).
        let t_g = if self.state.flank == 1 {
            t_g - (kappa - 1.0) * self.state.force * self.geo.wheel.base_radius * cos_bb
        } else {
            // κ = 1: no lever term
            t_g
        };
        let inp = StepInput {
            k_m,
            e_m,
            c_m: self.c_mesh,
            t_p,
            t_g,
        };
        if book && !self.loads_valid {
            // the first booked step after unbooked ones (wear off, or between sampled mesh
            // cycles): the loads at the step start
            self.refresh_step_loads();
        }
        let (coast, mirror, backlash) = (&self.coast, self.coast_mirror, self.backlash);
        self.state
            .step_sided_with(&self.structure, &self.newmark, &inp, || {
                coast_mesh_of(coast, mirror, backlash, phase, p)
            });
    }

    /// One internal Newmark step plus the wear of that step. `p_static`: [`Self::static_force`],
    /// `cos_bb`: cos β_b (the caller's, constant over its steps).
    #[inline]
    fn step_once(&mut self, p_static: f64, cos_bb: f64) -> Result<(), SimError> {
        if p_static.abs() > self.exact_table_force() {
            // (after a torque change) the static force beyond the tables' exact range
            self.cover_force(p_static.abs())?;
        }
        if p_static != self.c_mesh_force {
            self.update_mesh_damping();
        }
        let spm = self.params.steps_per_mesh as usize;
        let s_old = self.step_in_mesh;
        let s_new = if s_old + 1 == spm { 0 } else { s_old + 1 };
        let phase_new = s_new as f64 / spm as f64;
        let p_abs = p_static.abs();
        let (k_m, e_m) = self
            .step_excitation
            .excitation(&self.tables, s_new, spm, p_abs);
        let t_p = self.params.input_torque;
        let t_g = t_p * self.geo.wheel.base_radius / self.geo.pinion.base_radius;
        // wear sampling: one mesh cycle in m is booked (the rig's steps tile the cycles)
        let book =
            self.params.wear.enabled == 1 && self.wear_sampled((self.steps / spm as u64) as i64);
        let kappa = if self.state.flank == 1 {
            self.step_excitation
                .wheel_lever(&self.tables, s_new, spm, p_abs)
        } else {
            1.0
        };
        self.integrate_mesh(k_m, e_m, t_p, t_g, phase_new, p_abs, kappa, cos_bb, book);
        if self.state.flank == 0 && self.coast.is_none() && self.state.delta < -0.5 * self.backlash
        {
            // approaching the coast flanks: build them (used from the next step on)
            self.ensure_coast()?;
        }
        let accel = self.params.wear.acceleration;
        let weight = accel * self.params.wear.sample_interval as f64;
        if self.state.force.abs() > self.exact_table_force() {
            // the dynamic force left the tables' exact range: more levels before its look-ups
            self.cover_force(self.state.force.abs())?;
        }
        if book {
            self.tables.point_loads_lengths(
                phase_new,
                self.state.force,
                &mut self.loads_next,
                &mut self.lengths_next,
            );
            let reached = if p_static > 0.0 {
                // the rig's forward drive: precomputed crossing schedule
                self.wear.accumulate_step(
                    &mut self.surfaces,
                    s_old,
                    &self.loads,
                    &self.loads_next,
                    &self.lengths,
                    &self.lengths_next,
                    self.params.input_speed,
                    self.params.wear.boundary_coefficient,
                    weight,
                    self.params.wear.update_threshold,
                )
            } else {
                let w = self.params.input_speed;
                let ph_old = s_old as f64 / spm as f64;
                self.wear.accumulate_sweep(
                    &mut self.surfaces,
                    self.tables.pairs,
                    ph_old,
                    ph_old + 1.0 / spm as f64,
                    [&self.loads, &self.loads_next],
                    [&self.lengths, &self.lengths_next],
                    w,
                    w / self.geo.ratio(),
                    self.params.wear.boundary_coefficient,
                    weight,
                    self.params.wear.update_threshold,
                )
            };
            std::mem::swap(&mut self.loads, &mut self.loads_next);
            std::mem::swap(&mut self.lengths, &mut self.lengths_next);
            let s_old_phase = s_old as f64 / spm as f64;
            let w = self.params.input_speed;
            let coast_reached = self.coast_wear(
                s_old_phase,
                s_old_phase + 1.0 / spm as f64,
                w,
                w / self.geo.ratio(),
                weight,
            );
            self.step_in_mesh = s_new;
            self.steps += 1;
            self.wear_cycles += accel / (spm as f64 * self.geo.pinion.teeth as f64);
            self.schedule_surface_update(reached)?;
            if coast_reached {
                self.coast_surface_update()?;
            }
        } else {
            self.loads_valid = false;
            self.step_in_mesh = s_new;
            self.steps += 1;
            self.wear_cycles += accel / (spm as f64 * self.geo.pinion.teeth as f64);
            self.schedule_surface_update(false)?;
        }
        Ok(())
    }

    /// Coast-flank wear of one step (drive phases φ_old → φ_new unwrapped): loads at the coast
    /// phases for the coast force −F, swept in the coast phase (running backwards when φ grows).
    /// Returns true if a coast surface update is due.
    /// `weight`: the wear acceleration times the sampling interval.
    fn coast_wear(
        &mut self,
        ph_old: f64,
        ph_new: f64,
        omega_p: f64,
        omega_g: f64,
        weight: f64,
    ) -> bool {
        let force = -self.state.force;
        let mirror = self.coast_mirror;
        let (k0, thr) = (
            self.params.wear.boundary_coefficient,
            self.params.wear.update_threshold,
        );
        let Some(c) = self.coast.as_mut() else {
            return false;
        };
        if !(force > 0.0) && c.unloaded {
            return false;
        }
        let (co, cn) = (mirror - ph_old, mirror - ph_new);
        let cn_f = phase_fraction(cn);
        c.tables
            .point_loads_lengths(cn_f, force, &mut c.loads_next, &mut c.lengths_next);
        let m = c.tables.pairs * c.tables.slices;
        let any =
            c.loads[..m].iter().any(|&v| v > 0.0) || c.loads_next[..m].iter().any(|&v| v > 0.0);
        // unwrap the coast phases consistently with their fractional parts
        let co_u = phase_fraction(co);
        let cn_u = co_u + (cn - co);
        let reached = any
            && c.wear.accumulate_sweep(
                &mut c.surfaces,
                c.tables.pairs,
                co_u,
                cn_u,
                [&c.loads, &c.loads_next],
                [&c.lengths, &c.lengths_next],
                omega_p,
                omega_g,
                k0,
                weight,
                thr,
            );
        std::mem::swap(&mut c.loads, &mut c.loads_next);
        std::mem::swap(&mut c.lengths, &mut c.lengths_next);
        c.unloaded = !(force > 0.0);
        reached
    }

    /// Eq. (16) on the coast flanks.
    pub fn coast_surface_update(&mut self) -> Result<(), SimError> {
        let tp = self.design_torque;
        if let Some(c) = self.coast.as_mut() {
            c.surfaces.apply_wear();
            c.tables_torque = None;
            c.tables = flank_tables(
                &c.params,
                tp,
                &self.geo,
                &c.surfaces,
                &mut c.model,
                self.params.threads == 1,
                usize::MAX,
            )
            .map_err(|e| SimError(format!("coast surface update: {e}")))?;
            c.tables_torque = Some(tp);
            c.wear.rebuild(&c.params, &self.geo, &c.surfaces);
            c.friction = FrictionTable::build(&c.params, &self.geo, &c.tables);
            self.surface_updates += 1;
        }
        self.refresh_coast_loads();
        Ok(())
    }

    /// One internal step of a coupled interface (step size h, ending at time t_end).
    fn step_coupled(&mut self, h: f64, t_end: f64) -> Result<(), SimError> {
        if self.newmark.dt != h {
            self.newmark = Newmark::new(&self.structure, h);
        }
        let p = self.p_op;
        if !(p >= self.c_mesh_force * 0.95 && p <= self.c_mesh_force * 1.05) {
            self.update_mesh_damping();
        }
        let z1 = self.geo.pinion.teeth as f64;
        let two_pi = 2.0 * std::f64::consts::PI;
        let ph_old = self.state.q[3] * z1 / two_pi;
        let ph_pred = (self.state.q[3] + self.state.v[3] * h) * z1 / two_pi;
        let phase = phase_fraction(ph_pred);
        let (k_m, e_m) = self.tables.excitation(phase, p);
        let f = &self.flanges;
        let sh = &self.shafts;
        let t_p = match self.coupling {
            Coupling::Mixed | Coupling::Torque => f.tau_a,
            _ => sh.k_in * f.phi_a_at(t_end) + sh.c_in * f.w_a,
        };
        let t_g = match self.coupling {
            // the load's torque on the wheel (positive in φ_w) acts on θ_g = −φ_w with minus sign
            Coupling::Torque => -f.tau_b,
            // output shaft on θ_g = −φ_w: −k(φ_b + θ_g) − c(w_b + θ̇_g)
            _ => -sh.k_out * f.phi_b_at(t_end) - sh.c_out * f.w_b,
        };
        // mesh friction ([`crate::friction`]): a torque on the wheel opposing its rotation
        // φ_w = −θ_g, from the state at the step start (explicit; the loss is ~1 % of the load)
        let t_loss = self.loss_torque(phase, self.state.force, self.state.v[3]);
        let w_g = -self.state.v[7];
        let w_eps = 1e-3 * self.params.input_speed / self.geo.ratio();
        let t_g = t_g + t_loss * (w_g / w_eps).clamp(-1.0, 1.0);
        // wear sampling: the steps that start in a sampled mesh cycle are booked
        let book = self.params.wear.enabled == 1 && self.wear_sampled(ph_old.floor() as i64);
        let kappa = if self.state.flank == 1 {
            self.tables.wheel_lever_at(phase, p)
        } else {
            1.0
        };
        let cos_bb = self.geo.base_helix_angle.cos();
        self.integrate_mesh(k_m, e_m, t_p, t_g, phase, p, kappa, cos_bb, book);
        // table load level: |F| averaged over ten nominal mesh periods (first-order filter)
        let tau = 10.0 * self.params.steps_per_mesh as f64 * internal_dt(&self.params, &self.geo);
        self.p_op += (self.state.force.abs() - self.p_op) * (h / tau).min(1.0);
        let ph_new = self.state.q[3] * z1 / two_pi;
        let accel = self.params.wear.acceleration;
        self.steps += 1;
        self.wear_cycles += accel * (ph_new - ph_old).abs() / z1;
        if !book {
            self.loads_valid = false;
            return self.schedule_surface_update(false);
        }
        let (w_p, w_g) = (self.state.v[3], -self.state.v[7]);
        let ph_new_f = phase_fraction(ph_new);
        self.tables.point_loads_lengths(
            ph_new_f,
            self.state.force,
            &mut self.loads_next,
            &mut self.lengths_next,
        );
        let ph_old_u = phase_fraction(ph_old);
        let weight = accel * self.params.wear.sample_interval as f64;
        let reached = self.wear.accumulate_sweep(
            &mut self.surfaces,
            self.tables.pairs,
            ph_old_u,
            ph_old_u + (ph_new - ph_old),
            [&self.loads, &self.loads_next],
            [&self.lengths, &self.lengths_next],
            w_p,
            w_g,
            self.params.wear.boundary_coefficient,
            weight,
            self.params.wear.update_threshold,
        );
        std::mem::swap(&mut self.loads, &mut self.loads_next);
        std::mem::swap(&mut self.lengths, &mut self.lengths_next);
        let coast_reached =
            self.coast_wear(ph_old_u, ph_old_u + (ph_new - ph_old), w_p, w_g, weight);
        self.schedule_surface_update(reached)?;
        if coast_reached {
            self.coast_surface_update()?;
        }
        Ok(())
    }

    /// Eq. (16): apply the live wear to the geometry (curvature radii, mesh error field), rebuild the
    /// LTCA tables and the wear node constants.
    pub fn surface_update(&mut self) -> Result<(), SimError> {
        self.surfaces.apply_wear();
        self.tables_torque = None;
        let tp = self.design_torque;
        let levels = self.drive_levels_for(tp);
        let tables = self
            .drive_tables(tp, levels)
            .map_err(|e| SimError(format!("surface update: {e}")))?;
        self.set_drive_tables(tp, tables);
        self.finish_surface_update();
        Ok(())
    }

    /// After new tables for the applied wear: node constants, mesh damping, point loads, count.
    fn finish_surface_update(&mut self) {
        self.wear.rebuild(&self.params, &self.geo, &self.surfaces);
        self.friction = FrictionTable::build(&self.params, &self.geo, &self.tables);
        self.finish_loads_and_count();
    }

    /// After new tables, node constants and friction table: mesh damping, point loads, count.
    fn finish_loads_and_count(&mut self) {
        self.c_mesh_force = f64::NAN;
        self.update_mesh_damping();
        self.refresh_loads();
        self.surface_updates += 1;
    }

    /// After every internal step (`reached`: the live wear reached the update threshold in it):
    /// a surface update on the step path (`wear.update_lag` = 0), or a lagged one started, or the
    /// one in flight applied once its step has come ([`crate::surface_update`]). Reaching the
    /// threshold while an update is in flight starts none.
    #[inline]
    fn schedule_surface_update(&mut self, reached: bool) -> Result<(), SimError> {
        match &self.pending_update {
            None if !reached => Ok(()),
            None => {
                let lag = self.params.wear.update_lag as u64 * self.params.steps_per_mesh as u64;
                if lag == 0 {
                    return self.surface_update();
                }
                let levels = self.drive_levels_for(self.design_torque);
                let u = PendingUpdate::new(
                    self.steps + lag,
                    &self.surfaces,
                    self.design_torque,
                    levels,
                );
                self.pending_update = Some(u);
                self.start_update_build();
                Ok(())
            }
            Some(u) if self.steps >= u.apply_at => self.apply_pending_update(),
            Some(u) => {
                let lag = self.params.wear.update_lag as u64 * self.params.steps_per_mesh as u64;
                if u.idle() {
                    // restored from a serialized state: start the build again
                    self.start_update_build();
                }
                let u = self.pending_update.as_ref().expect("pending");
                u.progress(self.steps, lag);
                Ok(())
            }
        }
    }

    /// Start (or restart, after a restore) the build of the lagged surface update in flight.
    fn start_update_build(&mut self) {
        let model = self.drive_model();
        let threads = self.params.threads == 1;
        if let Some(u) = self.pending_update.as_mut() {
            u.start(&self.params, &self.geo, &self.surfaces, model, threads);
        }
    }

    /// Apply the lagged surface update in flight: its snapshot of the live wear becomes the
    /// applied wear, its tables (waited for if the worker is late) the tables.
    #[inline(never)]
    fn apply_pending_update(&mut self) -> Result<(), SimError> {
        let u = self.pending_update.take().expect("pending update");
        let model = self.drive_model();
        let torque = u.design_torque;
        self.tables_torque = None;
        self.surfaces
            .pinion
            .wear_applied
            .copy_from_slice(&u.pinion_wear);
        self.surfaces
            .wheel
            .wear_applied
            .copy_from_slice(&u.wheel_wear);
        for (grid, snap) in [
            (&mut self.surfaces.pinion, &u.pinion_arc_wear),
            (&mut self.surfaces.wheel, &u.wheel_arc_wear),
        ] {
            if snap.len() == grid.arc_wear_applied.len() {
                grid.arc_wear_applied.copy_from_slice(snap);
            }
        }
        let prepared = u
            .finish(
                &self.params,
                &self.geo,
                &self.surfaces,
                model,
                self.params.threads == 1,
            )
            .map_err(SimError)?;
        self.set_drive_tables(torque, prepared.tables);
        // the levels were chosen at the step that started the build: the forces of this step
        // may need more (read below by the mesh damping and the point loads)
        let f = self.static_force().abs().max(self.state.force.abs());
        let covered = f <= self.exact_table_force();
        match (prepared.wear, prepared.friction) {
            // built off the step path from the same parameters and surfaces
            (Some(w), Some(f)) => {
                self.wear.adopt_constants(w);
                self.friction = f;
                self.last_update_prepared = true;
            }
            _ => {
                self.last_update_prepared = false;
                self.wear.rebuild(&self.params, &self.geo, &self.surfaces);
                self.friction = FrictionTable::build(&self.params, &self.geo, &self.tables);
            }
        }
        if !covered {
            self.cover_force(f)?;
        }
        self.finish_loads_and_count();
        Ok(())
    }

    /// True if the last lagged surface update applied the wear model and friction table prepared
    /// off the step path (false if they were rebuilt in the applying step because a parameter or
    /// the flank grids changed during the lag).
    pub fn last_update_prepared(&self) -> bool {
        self.last_update_prepared
    }

    /// True while a lagged surface update is in flight.
    pub fn surface_update_pending(&self) -> bool {
        self.pending_update.is_some()
    }

    /// Wear sampling: true if the wear of mesh cycle `cycle` is booked ([`wear::sampled_cycle`]).
    fn wear_sampled(&self, cycle: i64) -> bool {
        wear::sampled_cycle(cycle, self.params.wear.sample_interval)
    }

    /// The drive and coast flanks' point loads at the current state ([`Self::refresh_loads`],
    /// [`Self::refresh_coast_loads`]).
    fn refresh_step_loads(&mut self) {
        self.refresh_loads();
        self.refresh_coast_loads();
    }

    fn refresh_loads(&mut self) {
        let ph = phase_fraction(self.phase());
        self.tables
            .point_loads_lengths(ph, self.state.force, &mut self.loads, &mut self.lengths);
        self.loads_valid = true;
    }

    fn update_mesh_damping(&mut self) {
        let p = self.static_force();
        let kbar = self.tables.mean_stiffness(p);
        self.c_mesh = dynamics::damping_coefficient(
            self.params.mesh_damping_ratio,
            kbar,
            self.structure.equivalent_mass(),
        );
        self.c_mesh_force = p;
    }

    pub fn outputs(&self) -> Outputs {
        let p = self.static_force();
        let ph = self.phase();
        let st = &self.state;
        let rig_drive = self.coupling == Coupling::Rig && st.flank >= 0 && p > 0.0;
        let stress = if !rig_drive {
            self.stress_at_phase(ph)
        } else if self.loads_valid {
            self.wear.stress_max(
                &self.params,
                &self.geo,
                &self.surfaces,
                self.step_in_mesh,
                self.tables.pairs,
                &self.loads,
                &self.lengths,
            )
        } else {
            let mut l = vec![0.0; self.tables.pairs * self.tables.slices];
            let mut b = vec![0.0; self.tables.pairs * self.tables.slices];
            self.tables.point_loads(ph, st.force, &mut l);
            self.tables.point_lengths(ph, st.force, &mut b);
            self.wear.stress_max(
                &self.params,
                &self.geo,
                &self.surfaces,
                self.step_in_mesh,
                self.tables.pairs,
                &l,
                &b,
            )
        };
        let (rp, rg) = (self.geo.pinion.base_radius, self.geo.wheel.base_radius);
        let coast_side = if self.coupling == Coupling::Rig {
            p < 0.0
        } else {
            st.flank < 0
        };
        let static_te = match (&self.coast, coast_side) {
            (Some(c), true) => -self.backlash - c.tables.static_te(self.coast_phase(ph), p.abs()),
            _ => self.tables.static_te(ph, p.abs()),
        };
        let mesh_error = if st.flank < 0 {
            -st.e_m - self.backlash
        } else {
            st.e_m
        };
        let loss = self.mesh_loss();
        // rig: output_torque carries the loss only when asked (friction.rig_torque_loss)
        let rig_loss = if self.params.friction.rig_torque_loss == 1 {
            loss.wheel_torque
        } else {
            0.0
        };
        // flange quantities at the state's time (coupled interfaces)
        let ts = self.time - self.pending;
        let (f, sh) = (&self.flanges, &self.shafts);
        let (mut flange_b_phi, mut flange_b_w) = (0.0, 0.0);
        let (flange_a_tau, flange_b_tau, flange_a_phi, flange_a_w, output_speed, output_torque) =
            match self.coupling {
                // θ_g is positive against the wheel's rotation (δ = V·q grows with both angles)
                Coupling::Rig => (
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    self.params.input_speed * rp / rg - st.v[7],
                    self.params.input_torque * rg / rp - rig_loss,
                ),
                Coupling::Torque => {
                    // state angles extrapolated to the communication time
                    flange_b_phi = -(st.q[7] + st.v[7] * self.pending);
                    flange_b_w = -st.v[7];
                    let cb = self.geo.base_helix_angle.cos();
                    (
                        f.tau_a,
                        f.tau_b,
                        st.q[3] + st.v[3] * self.pending,
                        st.v[3],
                        -st.v[7],
                        // wheel lever of the wheel tip edge contacts (MeshTables::wheel_lever)
                        st.force
                            * rg
                            * cb
                            * self.tables.wheel_lever_at(self.phase(), st.force.abs()),
                    )
                }
                c => {
                    let tau_b_on_wheel = drivetrain::shaft_torque(
                        sh.k_out,
                        sh.c_out,
                        f.phi_b_at(ts),
                        f.w_b,
                        -st.q[7],
                        -st.v[7],
                    );
                    let (tau_a, phi_a, w_a) = if c == Coupling::Compliant {
                        let t = drivetrain::shaft_torque(
                            sh.k_in,
                            sh.c_in,
                            f.phi_a_at(ts),
                            f.w_a,
                            st.q[3],
                            st.v[3],
                        );
                        (-t, f.phi_a_at(self.time), f.w_a)
                    } else {
                        // mixed: the pinion shaft's angle, extrapolated to the communication time
                        (-f.tau_a, st.q[3] + st.v[3] * self.pending, st.v[3])
                    };
                    let cb = self.geo.base_helix_angle.cos();
                    (
                        tau_a,
                        -tau_b_on_wheel,
                        phi_a,
                        w_a,
                        -st.v[7],
                        // wheel lever of the wheel tip edge contacts (MeshTables::wheel_lever)
                        st.force
                            * rg
                            * cb
                            * self.tables.wheel_lever_at(self.phase(), st.force.abs()),
                    )
                }
            };
        let coast_max = |g: Gear| {
            self.coast
                .as_ref()
                .map_or(0.0, |c| c.surfaces.gear(g).wear_max())
        };
        Outputs {
            mesh_force: st.force,
            transmission_error: st.delta,
            static_transmission_error: static_te,
            mesh_stiffness: st.k_m,
            mesh_error,
            contact_stress_max: stress,
            output_speed,
            output_torque,
            flange_a_tau,
            flange_b_tau,
            flange_a_phi,
            flange_a_w,
            flange_b_phi,
            flange_b_w,
            pinion_coast_wear_depth_max: coast_max(Gear::Pinion),
            wheel_coast_wear_depth_max: coast_max(Gear::Wheel),
            pinion_x: st.q[0],
            pinion_y: st.q[1],
            pinion_z: st.q[2],
            wheel_x: st.q[4],
            wheel_y: st.q[5],
            wheel_z: st.q[6],
            pinion_wear_depth_max: self.surfaces.pinion.wear_max(),
            wheel_wear_depth_max: self.surfaces.wheel.wear_max(),
            wear_cycles: self.wear_cycles,
            surface_updates: self.surface_updates as f64,
            mesh_power_loss: loss.power,
            mesh_efficiency: loss.efficiency,
        }
    }
    pub fn n_profile(&self) -> usize {
        self.params.n_profile as usize
    }
    pub fn n_face(&self) -> usize {
        self.params.n_face as usize
    }
    /// Largest contact stress of the current dynamic load on the flank in contact at drive phase φ.
    fn stress_at_phase(&self, ph: f64) -> f64 {
        let force = self.state.force;
        let m = self.tables.pairs * self.tables.slices;
        // the loads are evaluated here unless the step's are at hand
        let fresh = !(force < 0.0) && self.coupling != Coupling::Rig && self.loads_valid;
        let (mut l, mut b) = if fresh {
            (Vec::new(), Vec::new())
        } else {
            (vec![0.0; m], vec![0.0; m])
        };
        if force < 0.0 {
            let Some(c) = &self.coast else { return 0.0 };
            let pc = self.coast_phase(ph);
            c.tables.point_loads(pc, -force, &mut l);
            c.tables.point_lengths(pc, -force, &mut b);
            c.wear.stress_max_at_phase(
                &c.params,
                &self.geo,
                &c.surfaces,
                pc,
                c.tables.pairs,
                &l,
                &b,
            )
        } else {
            // coupled, wear on: the step's point loads at (phase, force) are already at hand
            let (l, b) = if fresh {
                (&self.loads[..], &self.lengths[..])
            } else {
                self.tables.point_loads(ph, force, &mut l);
                self.tables.point_lengths(ph, force, &mut b);
                (&l[..], &b[..])
            };
            self.wear.stress_max_at_phase(
                &self.params,
                &self.geo,
                &self.surfaces,
                ph,
                self.tables.pairs,
                l,
                b,
            )
        }
    }
    /// Coast-flank wear depth maps [m], index i * n_face + k (zeros before the coast flanks exist).
    pub fn coast_wear_depth(&self, gear: Gear) -> &[f64] {
        match &self.coast {
            Some(c) => &c.surfaces.gear(gear).wear,
            None => &self.zero_map,
        }
    }
    /// Wear depth maps [m], index i * n_face + k.
    pub fn wear_depth(&self, gear: Gear) -> &[f64] {
        &self.surfaces.gear(gear).wear
    }
    /// Contact stress of the latest passage [Pa], index i * n_face + k.
    pub fn contact_stress(&self, gear: Gear) -> &[f64] {
        &self.nodes(gear).stress
    }
    /// Sliding distance of the latest passage [m], index i * n_face + k.
    pub fn sliding_distance(&self, gear: Gear) -> &[f64] {
        &self.nodes(gear).sliding
    }
    /// Wear coefficient of the latest passage [m²/N], index i * n_face + k.
    pub fn wear_coefficient(&self, gear: Gear) -> &[f64] {
        &self.nodes(gear).coefficient
    }
    /// The tip edge contacts at the static mesh force over the tabulated mesh cycle (current
    /// tables): (mean share, largest share of the mesh force carried by the points before A′ and
    /// after E′, their largest Hertz stress [Pa], the tables' largest stress [Pa]).
    pub fn edge_contact_summary(&self) -> (f64, f64, f64, f64) {
        let t = &self.tables;
        let force = self.static_force().abs();
        let m = t.pairs * t.slices;
        let (mut loads, mut lengths) = (vec![0.0; m], vec![0.0; m]);
        let (a1, e1) = (
            self.geo.contact_start_involute(),
            self.geo.contact_end_involute(),
        );
        let (mut mean, mut max_share, mut smax, mut ltca_max) = (0.0, 0.0f64, 0.0f64, 0.0f64);
        for i in 0..t.positions {
            let ph = i as f64 / t.positions as f64;
            t.point_loads_lengths(ph, force, &mut loads, &mut lengths);
            let mut edge = 0.0;
            for idx in 0..m {
                let g = t.point_g0[idx] + ph * t.base_pitch;
                let (f, len) = (loads[idx], lengths[idx]);
                if !(f > 0.0 && len > 0.0) || (g >= a1 && g <= e1) {
                    continue;
                }
                edge += f;
                let w = crate::tribology::line_load(f, len, self.geo.base_helix_angle);
                for z in &self.wear.edges {
                    if let Some(sz) = z.stress_at(g, idx % t.slices, w) {
                        smax = smax.max(sz);
                    }
                }
            }
            let share = edge / force;
            mean += share / t.positions as f64;
            max_share = max_share.max(share);
            ltca_max = ltca_max.max(t.stress_max_at(ph, force));
        }
        (mean, max_share, smax, ltca_max)
    }
    /// Zero the latest-passage fields (stress, sliding, coefficient) of the flank and arc nodes,
    /// so that the next mesh period refreshes exactly the nodes a contact reaches (snapshots).
    pub fn reset_latest_passage_fields(&mut self) {
        for n in [&mut self.wear.pinion, &mut self.wear.wheel] {
            for v in [&mut n.stress, &mut n.sliding, &mut n.coefficient] {
                v.iter_mut().for_each(|x| *x = 0.0);
            }
        }
        for z in &mut self.wear.edges {
            for v in [&mut z.stress, &mut z.sliding, &mut z.coefficient] {
                v.iter_mut().for_each(|x| *x = 0.0);
            }
        }
    }
    /// Arc length of each tip edge arc node from the involute–arc junction [m] (empty for a sharp
    /// edge).
    pub fn arc_length(&self, gear: Gear) -> &[f64] {
        &self.surfaces.gear(gear).arc
    }
    /// Wear depth of the tip edge arc [m], index i * n_face + k (arc node i).
    pub fn arc_wear_depth(&self, gear: Gear) -> &[f64] {
        &self.surfaces.gear(gear).arc_wear
    }
    /// Contact stress of the latest passage on the tip edge arc [Pa], index i * n_face + k.
    pub fn arc_contact_stress(&self, gear: Gear) -> &[f64] {
        let g = if gear == Gear::Pinion { 0 } else { 1 };
        self.wear
            .edges
            .iter()
            .find(|z| z.gear == g)
            .map_or(&self.zero_map[..0], |z| &z.stress[..])
    }
    /// Roll distance of each profile node [m].
    pub fn profile_roll(&self, gear: Gear) -> &[f64] {
        &self.surfaces.gear(gear).roll
    }
    /// Face position of each slice [m].
    pub fn face_position(&self) -> &[f64] {
        &self.surfaces.pinion.face
    }
    /// Physical pinion revolutions represented so far.
    pub fn wear_cycles(&self) -> f64 {
        self.wear_cycles
    }
    pub fn surface_updates(&self) -> u64 {
        self.surface_updates
    }
    fn nodes(&self, gear: Gear) -> &crate::wear::GearNodes {
        match gear {
            Gear::Pinion => &self.wear.pinion,
            Gear::Wheel => &self.wear.wheel,
        }
    }
}

/// The LTCA tables of a flank (drive or coast) with parameters `p` at |torque| `torque` on
/// `surfaces`, the lowest `levels` load levels ([`MeshTables::build_levels`]; `usize::MAX`: all),
/// with the flank's surface-independent model (`model`, built from `p` on first use);
/// `parallel`: positions solved with rayon (`threads` = 1).
#[allow(clippy::too_many_arguments)]
fn flank_tables(
    p: &Params,
    torque: f64,
    geo: &PairGeometry,
    surfaces: &Surfaces,
    model: &mut Option<Arc<LtcaModel>>,
    parallel: bool,
    levels: usize,
) -> Result<MeshTables, crate::ltca::LtcaError> {
    let model = model
        .get_or_insert_with(|| Arc::new(LtcaModel::new(p, geo)))
        .clone();
    let mut tp = p.clone();
    tp.input_torque = torque;
    MeshTables::build_levels(&tp, geo, surfaces, model, parallel, levels)
}

/// `Simulation::drive_partial` of drive tables built for |torque| `torque` with parameters
/// `p`: Some((torque, n)) if they hold fewer than all levels.
fn partial_of(p: &Params, torque: f64, tables: &MeshTables) -> Option<(f64, usize)> {
    let n = tables.load_levels.len();
    (n < p.load_levels as usize).then_some((torque, n))
}

/// Coast mesh term at drive phase φ and load level p (> 0) of the coast flanks, if they exist
/// (mirror phase, see [`drivetrain::coast_mirror_phase`]).
#[inline]
fn coast_mesh_of(
    coast: &Option<Box<CoastFlank>>,
    mirror: f64,
    backlash: f64,
    phase: f64,
    p: f64,
) -> Option<CoastMesh> {
    coast.as_ref().map(|c| {
        let (k, e) = c.tables.excitation(phase_fraction(mirror - phase), p);
        CoastMesh {
            k,
            e: -backlash - e,
        }
    })
}

/// Internal step Δt = T_mesh/steps_per_mesh with T_mesh = 2π/(z₁ω_p).
pub fn internal_dt(p: &Params, geo: &PairGeometry) -> f64 {
    2.0 * std::f64::consts::PI / (geo.pinion.teeth as f64 * p.input_speed) / p.steps_per_mesh as f64
}

/// Analytical stand-in for the LTCA tables (tests and quick studies): every contact point in the
/// active zone A ≤ g ≤ E has the same stiffness `stiffness_per_length`·Δb/cos β_b (uniform line
/// stiffness, no modifications, no wear), so the points share the load equally, ξ = P/k_m and
/// e_m = 0. Same layout as [`MeshTables::build`].
pub fn uniform_tables(
    params: &Params,
    geo: &PairGeometry,
    stiffness_per_length: f64,
) -> MeshTables {
    let n = params.mesh_positions as usize;
    let nl = params.load_levels as usize;
    let nf = params.n_face as usize;
    let pairs = geo.pair_slots();
    let p_max = params.load_max_factor * geo.mesh_force_from_torque(params.input_torque.abs());
    let load_levels: Vec<f64> = (0..nl)
        .map(|j| p_max * (j + 1) as f64 / nl as f64)
        .collect();
    let face = crate::surface::slice_positions(geo.face_width, nf);
    let k_point = stiffness_per_length * geo.face_width / nf as f64 / geo.base_helix_angle.cos();
    let (mut te, mut stiffness, mut mesh_error, mut stress_max) = (
        vec![0.0; n * nl],
        vec![0.0; n * nl],
        vec![0.0; n * nl],
        vec![0.0; n * nl],
    );
    let mut loads = vec![0.0; n * nl * pairs * nf];
    let e_star = crate::contact::contact_modulus(params.young_modulus, params.poisson_ratio);
    for i in 0..n {
        let phase = i as f64 / n as f64;
        let mut inside = Vec::new();
        for p in 0..pairs {
            for (k, &z) in face.iter().enumerate() {
                let g = geo.contact_position(phase, p, z);
                if g >= geo.contact_start && g <= geo.contact_end {
                    inside.push((p, k, g));
                }
            }
        }
        let km = k_point * inside.len().max(1) as f64;
        for (j, &pl) in load_levels.iter().enumerate() {
            let ij = i * nl + j;
            te[ij] = pl / km;
            stiffness[ij] = km;
            mesh_error[ij] = 0.0;
            let f = pl / inside.len().max(1) as f64;
            let mut smax: f64 = 0.0;
            for &(p, k, g) in &inside {
                loads[(ij * pairs + p) * nf + k] = f;
                let (r1, r2) = geo.normal_curvature_radii(g);
                let w = crate::tribology::line_load(
                    f,
                    geo.face_width / nf as f64,
                    geo.base_helix_angle,
                );
                smax = smax.max(crate::contact::max_pressure(
                    w,
                    crate::contact::equivalent_radius(r1, r2),
                    e_star,
                ));
            }
            stress_max[ij] = smax;
        }
    }
    MeshTables::from_parts(
        geo,
        n,
        nf,
        load_levels,
        te,
        stiffness,
        mesh_error,
        stress_max,
        loads,
    )
}
