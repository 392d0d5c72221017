//! One FMU instance: state machine, logging, parameter/input/output access and FMU states.
//! Everything an instance needs lives in it (no globals): instances are independent.

use super::variables::{Binding, Causality, Dims, FmiType, FmiVariability, VarTable};
use super::xml::LOG_CATEGORIES;
use crate::params::Params;
use crate::simulation::Simulation;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::ffi::{CString, c_char, c_int, c_void};

/// fmi3Status values.
pub type Status = c_int;
pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;

/// `fmi3LogMessageCallback`.
pub type LogCallback = Option<
    unsafe extern "C" fn(
        env: *mut c_void,
        status: Status,
        category: *const c_char,
        message: *const c_char,
    ),
>;

/// `fmi2CallbackLogger` (variadic: the message is a printf format, so `%` is escaped).
pub type Fmi2LogCallback = Option<
    unsafe extern "C" fn(
        env: *mut c_void,
        instance_name: *const c_char,
        status: Status,
        category: *const c_char,
        message: *const c_char,
        ...
    ),
>;

/// Which FMI C API created an instance (the same [`Instance`] serves both).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Api {
    Fmi3,
    Fmi2,
}

impl Api {
    /// Function name prefix: `fmi3` or `fmi2`.
    pub fn prefix(self) -> &'static str {
        match self {
            Api::Fmi3 => "fmi3",
            Api::Fmi2 => "fmi2",
        }
    }
}

/// The importer's log callback, FMI 3 or FMI 2 flavour.
#[derive(Clone, Copy)]
pub enum Logger {
    Fmi3(LogCallback),
    Fmi2(Fmi2LogCallback),
}

impl Logger {
    /// Send one message (no-op without a callback).
    pub(crate) fn emit(
        self,
        env: *mut c_void,
        name: &str,
        status: Status,
        category: &str,
        msg: &str,
    ) {
        match self {
            Logger::Fmi3(cb) => log_to(cb, env, status, category, &format!("[{name}] {msg}")),
            Logger::Fmi2(Some(cb)) => {
                let n = CString::new(name.replace('\0', " ")).unwrap_or_default();
                let c = CString::new(category.replace('\0', " ")).unwrap_or_default();
                // the FMI 2 logger formats the message printf-style: escape '%'
                let m = CString::new(msg.replace('\0', " ").replace('%', "%%")).unwrap_or_default();
                // SAFETY: the importer guarantees the callback is valid for the instance's lifetime.
                unsafe { cb(env, n.as_ptr(), status, c.as_ptr(), m.as_ptr()) };
            }
            Logger::Fmi2(None) => {}
        }
    }
}

pub use super::variables::{ValueRef, wrong_type};

/// Marks a live instance (checked on every call; cleared on free).
pub const INSTANCE_MAGIC: u64 = 0x4745_4152_5745_4152; // "GEARWEAR"
pub const STATE_MAGIC: u64 = 0x4757_5354_4154_4531; // "GWSTATE1"

/// Magic prefix of a serialized FMU state.
pub const SERIAL_MAGIC: &[u8; 16] = b"GEARWEAR-FMUST\x00\x01";
/// 3: deflated JSON, derivable parts rebuilt on restore (`state_check`).
pub const SERIAL_FORMAT_VERSION: u32 = 3;

/// Tolerance for comparing the communication point with the FMU's time.
pub fn time_tolerance(t: f64, h: f64) -> f64 {
    1e-9 * (1.0 + t.abs()).max(h.abs())
}

/// State machine of a Co-Simulation instance (FMI 3.0, no event mode).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    Instantiated,
    ConfigurationMode,
    InitializationMode,
    StepMode,
    Terminated,
    /// After a panic inside the FMU: only fmi3FreeInstance is allowed.
    Fatal,
}

/// Category index in [`LOG_CATEGORIES`].
#[derive(Clone, Copy)]
pub enum Cat {
    Events = 0,
    Warning = 1,
    Error = 2,
    Calls = 3,
}

/// Everything that an FMU state snapshot holds.
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot {
    pub mode: Mode,
    pub params: Params,
    pub sim: Option<Simulation>,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
}

/// Serialized envelope (JSON, after the magic and a SHA-256 of the JSON).
#[derive(Serialize, Deserialize)]
struct Envelope {
    format_version: u32,
    token: String,
    state: Snapshot,
}

/// An `fmi3FMUState`.
pub struct FmuState {
    pub magic: u64,
    pub token: String,
    pub snap: Snapshot,
    /// Serialized form, computed by fmi3SerializedFMUStateSize and reused by fmi3SerializeFMUState.
    pub serialized: Option<Vec<u8>>,
}

pub struct Instance {
    pub magic: u64,
    /// The C API this instance belongs to (calls through the other API are refused).
    pub api: Api,
    pub name: String,
    pub env: *mut c_void,
    pub logger: Logger,
    pub categories: [bool; LOG_CATEGORIES.len()],
    pub token: String,
    pub table: VarTable,
    /// The FMI 2 scalar view of `table` (FMI 2 instances only).
    pub fmi2: Option<super::fmi2::variables::Fmi2Table>,
    /// Parameters as loaded from the bundled configuration (start values; fmi3Reset returns here).
    pub start_params: Params,
    /// Current parameter values until the simulation exists.
    pub params: Params,
    pub sim: Option<Simulation>,
    pub mode: Mode,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    warned_array: bool,
    /// The simulation's scalar outputs as last evaluated: kept across value getter calls only
    /// ([`super::guard`] clears it before any other call), so that the reads of one
    /// communication point evaluate them once.
    pub outputs_memo: Option<crate::simulation::Outputs>,
    /// Reused buffer of the value references a get resolves (no allocation per call).
    refs_scratch: Vec<ValueRef>,
}

/// The FMI functions that only read values: the outputs memo outlives them (every other call
/// may change the simulation and clears it).
pub const VALUE_GETTERS: [&str; 5] = [
    "fmi3GetFloat64",
    "fmi3GetInt32",
    "fmi3GetUInt64",
    "fmi2GetReal",
    "fmi2GetInteger",
];

impl Instance {
    pub fn new(
        name: String,
        token: String,
        params: Params,
        env: *mut c_void,
        logger: Logger,
        logging_on: bool,
        table: VarTable,
    ) -> Instance {
        let mut categories = [true; LOG_CATEGORIES.len()];
        categories[Cat::Events as usize] = logging_on;
        categories[Cat::Calls as usize] = logging_on;
        Instance {
            magic: INSTANCE_MAGIC,
            api: match logger {
                Logger::Fmi3(_) => Api::Fmi3,
                Logger::Fmi2(_) => Api::Fmi2,
            },
            name,
            env,
            logger,
            categories,
            token,
            table,
            fmi2: None,
            start_params: params.clone(),
            params,
            sim: None,
            mode: Mode::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            warned_array: false,
            outputs_memo: None,
            refs_scratch: Vec::new(),
        }
    }

    /// Send a message through the importer's callback (if any and if the category is enabled).
    pub fn log(&self, status: Status, cat: Cat, msg: &str) {
        if !self.categories[cat as usize] {
            return;
        }
        self.logger.emit(
            self.env,
            &self.name,
            status,
            LOG_CATEGORIES[cat as usize].0,
            msg,
        );
    }

    /// Name of an FMI function of this instance's API (`fmi3DoStep` / `fmi2DoStep`).
    pub fn fname(&self, base: &str) -> String {
        format!("{}{base}", self.api.prefix())
    }
    pub fn log_event(&self, msg: &str) {
        self.log(OK, Cat::Events, msg);
    }

    /// fmi3SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, cats: &[String]) -> Result<Status, String> {
        if cats.is_empty() {
            self.categories = [on; LOG_CATEGORIES.len()];
            return Ok(OK);
        }
        let mut idx = Vec::new();
        for c in cats {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(i) => idx.push(i),
                None => {
                    let names: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return Err(format!(
                        "unknown log category `{c}`; declared: {}",
                        names.join(", ")
                    ));
                }
            }
        }
        for i in idx {
            self.categories[i] = on;
        }
        Ok(OK)
    }

    /// Current parameter set (the simulation's once it exists).
    pub fn current_params(&self) -> &Params {
        match &self.sim {
            Some(s) => s.params(),
            None => &self.params,
        }
    }

    pub fn grid(&self) -> (usize, usize) {
        let p = self.current_params();
        (p.n_profile as usize, p.n_face as usize)
    }

    /// Build the simulation from the current parameters if it does not exist yet.
    pub fn ensure_sim(&mut self) -> Result<(), String> {
        if self.sim.is_none() {
            let sim = Simulation::with_coupling(self.params.clone(), self.table.interface())
                .map_err(|e| format!("cannot initialize the simulation: {e}"))?;
            self.sim = Some(sim);
        }
        Ok(())
    }

    // ---------------------------------------------------------------- state machine

    pub fn enter_initialization_mode(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<Status, String> {
        self.require(
            &[Mode::Instantiated],
            &self.fname("EnterInitializationMode"),
        )?;
        self.set_times(start_time, stop_time)?;
        self.mode = Mode::InitializationMode;
        self.log_event(&format!(
            "entered Initialization Mode at t = {start_time} s"
        ));
        Ok(OK)
    }

    /// fmi2SetupExperiment: start and stop time, taken by the following EnterInitializationMode.
    pub fn setup_experiment(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<Status, String> {
        self.require(&[Mode::Instantiated], &self.fname("SetupExperiment"))?;
        self.set_times(start_time, stop_time)?;
        Ok(OK)
    }

    /// Check and take the start and stop time.
    fn set_times(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<(), String> {
        if !start_time.is_finite() {
            return Err(format!("startTime = {start_time} must be finite"));
        }
        if let Some(t) = stop_time
            && !(t.is_finite() && t >= start_time)
        {
            return Err(format!(
                "stopTime = {t} must be finite and >= startTime = {start_time}"
            ));
        }
        self.start_time = start_time;
        self.time = start_time;
        self.stop_time = stop_time;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<Status, String> {
        self.require(
            &[Mode::InitializationMode],
            &self.fname("ExitInitializationMode"),
        )?;
        self.ensure_sim()?;
        self.mode = Mode::StepMode;
        self.log_event("entered Step Mode");
        Ok(OK)
    }

    pub fn enter_configuration_mode(&mut self) -> Result<Status, String> {
        self.require(&[Mode::Instantiated], &self.fname("EnterConfigurationMode"))?;
        self.mode = Mode::ConfigurationMode;
        self.log_event("entered Configuration Mode");
        Ok(OK)
    }

    pub fn exit_configuration_mode(&mut self) -> Result<Status, String> {
        self.require(
            &[Mode::ConfigurationMode],
            &self.fname("ExitConfigurationMode"),
        )?;
        self.mode = Mode::Instantiated;
        self.log_event("left Configuration Mode");
        Ok(OK)
    }

    pub fn terminate(&mut self) -> Result<Status, String> {
        self.require(&[Mode::StepMode], &self.fname("Terminate"))?;
        self.mode = Mode::Terminated;
        self.log_event(&format!("terminated at t = {} s", self.time));
        Ok(OK)
    }

    pub fn reset(&mut self) -> Result<Status, String> {
        self.params = self.start_params.clone();
        self.sim = None;
        self.mode = Mode::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.warned_array = false;
        self.log_event("reset: Instantiated, parameters at their start values");
        Ok(OK)
    }

    pub fn require(&self, modes: &[Mode], what: &str) -> Result<(), String> {
        if modes.contains(&self.mode) {
            Ok(())
        } else {
            let allowed: Vec<String> = modes.iter().map(|m| format!("{m:?}")).collect();
            Err(format!(
                "illegal call sequence: {what} is not allowed in state {:?} (allowed in: {})",
                self.mode,
                allowed.join(", ")
            ))
        }
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Status, String> {
        self.require(&[Mode::StepMode], &self.fname("DoStep"))?;
        if !(h > 0.0 && h.is_finite()) {
            return Err(format!(
                "communicationStepSize = {h} must be > 0 and finite"
            ));
        }
        if !t.is_finite() || (t - self.time).abs() > time_tolerance(self.time, h) {
            return Err(format!(
                "currentCommunicationPoint = {t} s does not match the FMU's time {} s (tolerance {:e} s); the step was not taken",
                self.time,
                time_tolerance(self.time, h)
            ));
        }
        if let Some(stop) = self.stop_time
            && t + h > stop + time_tolerance(stop, h)
        {
            return Err(format!(
                "step to {} s would pass the stopTime {stop} s",
                t + h
            ));
        }
        let sim = self
            .sim
            .as_mut()
            .ok_or("internal: no simulation in Step Mode")?;
        let updates_before = sim.surface_updates();
        sim.advance(h)
            .map_err(|e| format!("step from t = {t} s by {h} s failed: {e}"))?;
        self.time = t + h;
        if sim.surface_updates() != updates_before && self.categories[Cat::Events as usize] {
            let o = sim.outputs();
            self.log_event(&format!(
                "surface update #{} at t = {} s (max wear pinion {:e} m, wheel {:e} m)",
                o.surface_updates, self.time, o.pinion_wear_depth_max, o.wheel_wear_depth_max
            ));
        }
        Ok(OK)
    }

    // ---------------------------------------------------------------- get / set

    fn resolve(&self, vr: u32, ty: FmiType) -> Result<ValueRef, String> {
        let index = self
            .table
            .index_of_vr(vr)
            .ok_or_else(|| format!("unknown value reference {vr}"))?;
        let v = &self.table.variables()[index];
        if v.ty != ty {
            return Err(wrong_type(v.name, vr, v.ty.name(), ty.name()));
        }
        Ok(ValueRef {
            index,
            element: None,
        })
    }

    /// Get values of type `ty` as f64 (converted by the caller): FMI 3 value references, whole
    /// arrays.
    pub fn get(
        &mut self,
        vrs: &[u32],
        ty: FmiType,
        n_values: usize,
    ) -> Result<(Vec<f64>, Status), String> {
        let mut refs = std::mem::take(&mut self.refs_scratch);
        refs.clear();
        let r = vrs
            .iter()
            .try_for_each(|&vr| {
                refs.push(self.resolve(vr, ty)?);
                Ok(())
            })
            .and_then(|()| self.read(&refs, n_values));
        self.refs_scratch = refs;
        r
    }

    /// Directional derivative of outputs (unknowns) along inputs (knowns) at the current state:
    /// sensitivity_i = Σ_j ∂y_i/∂u_j · seed_j ([`crate::Simulation::output_input_derivative`]).
    /// Unknowns must be scalar Float64 outputs, knowns scalar Float64 inputs of this interface.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<Vec<f64>, String> {
        if self.table.interface() == crate::drivetrain::Coupling::Rig {
            return Err(
                "not supported by the rig interface: no directional derivatives (providesDirectionalDerivative(s) = false); the coupled interfaces provide them"
                    .into(),
            );
        }
        if seed.len() != knowns.len() {
            return Err(format!(
                "nSeed = {} must equal nKnowns = {}",
                seed.len(),
                knowns.len()
            ));
        }
        if matches!(
            self.mode,
            Mode::Instantiated | Mode::ConfigurationMode | Mode::Terminated | Mode::Fatal
        ) {
            return Err(format!(
                "directional derivatives are not available in state {:?}",
                self.mode
            ));
        }
        let name_of = |vr: u32, want: Causality, what: &str| -> Result<&'static str, String> {
            match self.table.by_vr(vr) {
                Some(v) if v.causality == want && matches!(v.dims, Dims::Scalar) => Ok(v.name),
                Some(v) => Err(format!(
                    "{what} `{}` (value reference {vr}) is not a scalar {}",
                    v.name,
                    want.name()
                )),
                None => Err(format!("{what}: unknown value reference {vr}")),
            }
        };
        let outs = unknowns
            .iter()
            .map(|&vr| name_of(vr, Causality::Output, "unknown"))
            .collect::<Result<Vec<_>, _>>()?;
        let ins = knowns
            .iter()
            .map(|&vr| name_of(vr, Causality::Input, "known"))
            .collect::<Result<Vec<_>, _>>()?;
        self.ensure_sim()?;
        let sim = self.sim.as_ref().ok_or("internal: no simulation")?;
        Ok(outs
            .iter()
            .map(|o| {
                ins.iter()
                    .zip(seed)
                    .map(|(i, s)| sim.output_input_derivative(o, i) * s)
                    .sum()
            })
            .collect())
    }

    /// Read resolved values (whole variables or single array elements) as f64.
    pub fn read(
        &mut self,
        refs: &[ValueRef],
        n_values: usize,
    ) -> Result<(Vec<f64>, Status), String> {
        let (np, nf) = self.grid();
        let mut total = 0usize;
        let mut needs_sim = false;
        let mut wants_scalars = false;
        for r in refs {
            let v = &self.table.variables()[r.index];
            if matches!(v.binding, Binding::Output(_) | Binding::Array(_)) {
                if matches!(self.mode, Mode::Instantiated | Mode::ConfigurationMode) {
                    return Err(format!(
                        "output `{}` cannot be read in state {:?}: call {} first",
                        v.name,
                        self.mode,
                        self.fname("EnterInitializationMode")
                    ));
                }
                needs_sim = true;
                // outputs() evaluates the stress maxima: only when a scalar output is requested
                wants_scalars |= matches!(v.binding, Binding::Output(_));
            }
            total += match r.element {
                None => v.len(np, nf),
                Some(e) if e < v.len(np, nf) => 1,
                Some(e) => {
                    return Err(format!(
                        "element {e} of `{}` does not exist (the grid has {} values)",
                        v.name,
                        v.len(np, nf)
                    ));
                }
            };
        }
        if total != n_values {
            return Err(format!(
                "nValues = {n_values}, but the {} value reference(s) have {total} value(s)",
                refs.len()
            ));
        }
        if needs_sim {
            self.ensure_sim()?;
        }
        let mut out = Vec::with_capacity(total);
        let mut status = OK;
        let outputs = match (&self.sim, wants_scalars) {
            (Some(sim), true) => Some(
                self.outputs_memo
                    .get_or_insert_with(|| sim.outputs())
                    .clone(),
            ),
            _ => None,
        };
        let mut short = Vec::new();
        for r in refs {
            let v = &self.table.variables()[r.index];
            match v.binding {
                Binding::Time => out.push(self.time),
                Binding::Param(spec) => out.push((spec.get)(self.current_params())),
                Binding::Output(get) => out.push(get(outputs.as_ref().expect("simulation built"))),
                Binding::Array(get) => {
                    let sim = self.sim.as_ref().expect("simulation built");
                    let want = v.len(np, nf);
                    let data = get(sim);
                    let (lo, hi) = match r.element {
                        None => (0, want),
                        Some(e) => (e, e + 1),
                    };
                    if data.len() == want {
                        out.extend_from_slice(&data[lo..hi]);
                    } else {
                        // the engine has not (yet) provided this map: report it, never read past it
                        for k in lo..hi {
                            out.push(data.get(k).copied().unwrap_or(0.0));
                        }
                        short.push(format!("`{}` has {} of {want} values", v.name, data.len()));
                        status = WARNING;
                    }
                }
            }
        }
        if !short.is_empty() && !self.warned_array {
            self.warned_array = true;
            self.log(
                WARNING,
                Cat::Warning,
                &format!(
                    "the engine returned short arrays ({}); missing values are 0",
                    short.join(", ")
                ),
            );
        }
        Ok((out, status))
    }

    /// Set scalar values (already converted to f64) by FMI 3 value references.
    pub fn set(&mut self, vrs: &[u32], ty: FmiType, values: &[f64]) -> Result<Status, String> {
        if vrs.len() != values.len() {
            return Err(format!(
                "nValues = {}, but the {} value reference(s) are scalars and need {} value(s)",
                values.len(),
                vrs.len(),
                vrs.len()
            ));
        }
        let refs = vrs
            .iter()
            .map(|&vr| self.resolve(vr, ty))
            .collect::<Result<Vec<_>, _>>()?;
        self.write(&refs, values)
    }

    /// Write resolved scalar values. Checks everything before changing anything.
    pub fn write(&mut self, refs: &[ValueRef], values: &[f64]) -> Result<Status, String> {
        if refs.len() != values.len() {
            return Err(format!(
                "{} values for {} value references",
                values.len(),
                refs.len()
            ));
        }
        let mut plan = Vec::with_capacity(refs.len());
        for (r, &x) in refs.iter().zip(values) {
            let v = &self.table.variables()[r.index];
            let vr = v.vr;
            let spec = match (v.causality, v.param(), r.element) {
                (
                    Causality::Parameter | Causality::StructuralParameter | Causality::Input,
                    Some(s),
                    None,
                ) => s,
                _ => {
                    return Err(format!(
                        "variable `{}` (value reference {vr}) has causality {} and cannot be set",
                        v.name,
                        v.causality.name()
                    ));
                }
            };
            if self.api == Api::Fmi2 && v.causality == Causality::StructuralParameter {
                return Err(format!(
                    "`{}` sizes the arrays and is a constant of the FMI 2.0 FMU (FMI 2 has no arrays); \
                     export the FMU with --set {}=N to change it",
                    v.name, v.name
                ));
            }
            let allowed = match self.mode {
                Mode::Instantiated => true,
                Mode::ConfigurationMode => v.causality == Causality::StructuralParameter,
                Mode::InitializationMode => v.causality != Causality::StructuralParameter,
                Mode::StepMode => {
                    v.causality == Causality::Input
                        || (v.causality == Causality::Parameter
                            && v.variability == FmiVariability::Tunable)
                }
                Mode::Terminated | Mode::Fatal => false,
            };
            if !allowed {
                let what = match v.causality {
                    Causality::StructuralParameter => {
                        "a structural parameter (settable in Instantiated and Configuration Mode only)"
                            .to_string()
                    }
                    Causality::Input => "an input".to_string(),
                    _ if v.variability == FmiVariability::Fixed => format!(
                        "a fixed parameter (settable before {} only)",
                        self.fname("ExitInitializationMode")
                    ),
                    _ => "a tunable parameter".to_string(),
                };
                return Err(format!(
                    "illegal call sequence: `{}` is {what} and cannot be set in state {:?}",
                    v.name, self.mode
                ));
            }
            spec.check(x).map_err(|e| e.to_string())?;
            plan.push((spec, x));
        }
        for (spec, x) in plan {
            match self.sim.as_mut() {
                Some(sim) if self.mode == Mode::StepMode => {
                    let r = match spec.name {
                        "input_speed" => sim.set_input_speed(x),
                        "input_torque" => sim.set_input_torque(x),
                        n if n.starts_with("flange_") => sim.set_flange_param(spec, x),
                        n => sim.set_tunable(n, x),
                    };
                    r.map_err(|e| e.to_string())?;
                }
                _ => {
                    self.params.set(spec.name, x).map_err(|e| e.to_string())?;
                    // parameters changed: a simulation built for reading initial outputs is stale
                    self.sim = None;
                }
            }
        }
        Ok(OK)
    }

    // ---------------------------------------------------------------- FMU states

    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            mode: self.mode,
            params: self.params.clone(),
            sim: self.sim.clone(),
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
        }
    }

    pub fn restore(&mut self, s: &Snapshot) {
        self.mode = s.mode;
        self.params = s.params.clone();
        self.sim = s.sim.clone();
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
    }

    pub fn serialize_state(&self, st: &FmuState) -> Result<Vec<u8>, String> {
        let torques = st
            .snap
            .sim
            .as_ref()
            .map_or((None, None), |s| s.tables_torques());
        let mut snap = st.snap.clone();
        // tables marked as the plain rebuild are not written (a restore rebuilds them): skip
        // their JSON
        if let Some(sim) = snap.sim.as_mut() {
            sim.drop_rebuildable_tables();
        }
        let env = Envelope {
            format_version: SERIAL_FORMAT_VERSION,
            token: st.token.clone(),
            state: snap,
        };
        let mut value = serde_json::to_value(&env)
            .map_err(|e| format!("cannot serialize the FMU state: {e}"))?;
        // drop what a restore rebuilds bit-identically (geometry, wear constants, LTCA tables)
        super::state_check::compact(&mut value["state"], torques)?;
        let json = serde_json::to_vec(&value)
            .map_err(|e| format!("cannot serialize the FMU state: {e}"))?;
        let body = deflate(&json);
        let mut out = Vec::with_capacity(SERIAL_MAGIC.len() + 32 + body.len());
        out.extend_from_slice(SERIAL_MAGIC);
        out.extend_from_slice(&Sha256::digest(&body));
        out.extend_from_slice(&body);
        Ok(out)
    }

    pub fn deserialize_state(&self, buf: &[u8]) -> Result<Snapshot, String> {
        let head = SERIAL_MAGIC.len() + 32;
        if buf.len() < head || &buf[..SERIAL_MAGIC.len()] != SERIAL_MAGIC {
            return Err(
                "the buffer is not a serialized HelicalGearWear FMU state (bad magic)".into(),
            );
        }
        let (sum, body) = buf[SERIAL_MAGIC.len()..].split_at(32);
        if Sha256::digest(body).as_slice() != sum {
            return Err("the serialized FMU state is corrupted (checksum mismatch)".into());
        }
        let json = inflate(body)?;
        let mut value: serde_json::Value = serde_json::from_slice(&json)
            .map_err(|e| format!("the serialized FMU state is invalid: {e}"))?;
        // version and token first (cheap), then the validation (rebuilds the derivable parts)
        let version = value.get("format_version").and_then(|v| v.as_u64());
        if version != Some(SERIAL_FORMAT_VERSION as u64) {
            return Err(format!(
                "serialized FMU state has format version {}, this FMU reads version {SERIAL_FORMAT_VERSION}",
                version.map_or("?".into(), |v| v.to_string())
            ));
        }
        if let Some(t) = value.get("token").and_then(|v| v.as_str())
            && t != self.token
        {
            return Err(format!(
                "the serialized FMU state belongs to another FMU (instantiation token {t}, this FMU {})",
                self.token
            ));
        }
        let rebuilt = match value.get_mut("state") {
            Some(state) => {
                // the instance's LTCA models, where the state's parameters are theirs
                let models = self.sim.as_ref().map_or_else(Default::default, |s| {
                    let (drive, coast) = s.ltca_models();
                    super::state_check::Models { drive, coast }
                });
                super::state_check::check_snapshot_rebuilt(state, &models)?
            }
            None => Default::default(),
        };
        let mut env: Envelope = serde_json::from_value(value)
            .map_err(|e| format!("the serialized FMU state is invalid: {e}"))?;
        if let Some(sim) = env.state.sim.as_mut() {
            rebuilt.install(sim);
        }
        if env.format_version != SERIAL_FORMAT_VERSION {
            return Err(format!(
                "serialized FMU state has format version {}, this FMU reads version {SERIAL_FORMAT_VERSION}",
                env.format_version
            ));
        }
        if env.token != self.token {
            return Err(format!(
                "the serialized FMU state belongs to another FMU (instantiation token {}, this FMU {})",
                env.token, self.token
            ));
        }
        Ok(env.state)
    }
}

/// Largest inflated size of a serialized state accepted (a state with uncompacted tables of the
/// largest resolutions stays far below).
const MAX_STATE_JSON: u64 = 1 << 30;

/// Deflate (RFC 1951) of the state's JSON.
fn deflate(json: &[u8]) -> Vec<u8> {
    use std::io::Write;
    let mut e = flate2::write::DeflateEncoder::new(Vec::new(), flate2::Compression::new(6));
    e.write_all(json).expect("writing to a Vec cannot fail");
    e.finish().expect("writing to a Vec cannot fail")
}

/// Inflate a state body, refusing more than `MAX_STATE_JSON` bytes.
fn inflate(body: &[u8]) -> Result<Vec<u8>, String> {
    use std::io::Read;
    let mut out = Vec::new();
    flate2::read::DeflateDecoder::new(body)
        .take(MAX_STATE_JSON + 1)
        .read_to_end(&mut out)
        .map_err(|e| format!("the serialized FMU state is invalid (deflate stream: {e})"))?;
    if out.len() as u64 > MAX_STATE_JSON {
        return Err(format!(
            "the serialized FMU state inflates to more than {MAX_STATE_JSON} bytes"
        ));
    }
    Ok(out)
}

/// Send one message through a log callback (used before an instance exists too).
pub(crate) fn log_to(cb: LogCallback, env: *mut c_void, status: Status, category: &str, msg: &str) {
    let Some(cb) = cb else { return };
    let c = CString::new(category.replace('\0', " ")).unwrap_or_default();
    let m = CString::new(msg.replace('\0', " ")).unwrap_or_default();
    // SAFETY: the importer guarantees the callback is valid for the instance's lifetime.
    unsafe { cb(env, status, c.as_ptr(), m.as_ptr()) };
}
