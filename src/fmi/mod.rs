//! FMI 3.0 Co-Simulation adapter over [`crate::simulation::Simulation`].
//!
//! Every `fmi3*` function of the FMI 3.0 API is exported from the cdylib. Each one catches panics
//! (a panic becomes `fmi3Fatal` plus a log message; the instance then only accepts
//! `fmi3FreeInstance`), checks every pointer, checks the call against the state machine
//! (Instantiated → [ConfigurationMode →] InitializationMode → StepMode → Terminated) and checks value
//! references and `nValues`. Argument and sequence errors are detected before anything changes, so
//! an `fmi3Error` leaves the instance as it was. Model Exchange and Scheduled Execution are not
//! provided; functions that belong to them (or to event mode, clocks, derivatives) log
//! "not supported" and return `fmi3Error`.
//!
//! Instances carry all their state (no globals): many instances, on many threads, are independent.

#![allow(
    non_snake_case,
    non_camel_case_types,
    clippy::missing_safety_doc,
    clippy::too_many_arguments
)]

pub mod fmi2;
pub mod instance;
pub mod state_check;
pub mod variables;
pub mod xml;

use crate::params::Params;
use instance::{
    Api, Cat, FmuState, Instance, LogCallback, Logger, Mode, STATE_MAGIC, Snapshot, Status, log_to,
};
pub use instance::{DISCARD, ERROR, FATAL, OK, WARNING};
use std::ffi::{CStr, c_char, c_void};
use std::panic::AssertUnwindSafe;
use std::path::PathBuf;
pub use variables::Interface;
use variables::{FmiType, VarTable};

pub type fmi3Instance = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3String = *const c_char;
pub type fmi3Status = Status;

/// Name of the bundled parameter file inside `resources/`.
pub const CONFIG_FILE: &str = "config.toml";

/// `modelDescription.xml` for a configuration (rig interface).
pub fn model_description_xml(params: &Params) -> String {
    model_description_xml_for(Interface::Rig, params)
}

/// FMI 2.0 `modelDescription.xml` for a configuration (rig interface; arrays as structured scalar
/// variables).
pub fn fmi2_model_description_xml(params: &Params) -> String {
    fmi2_model_description_xml_for(Interface::Rig, params)
}

/// FMI 2.0 `modelDescription.xml` of an interface for a configuration.
pub fn fmi2_model_description_xml_for(iface: Interface, params: &Params) -> String {
    fmi2::xml::model_description(&VarTable::for_interface(iface), params)
}

/// GUID of the FMI 2.0 FMU exported for a configuration (rig interface).
pub fn fmi2_guid(params: &Params) -> String {
    fmi2_guid_for(Interface::Rig, params)
}

/// GUID of an interface's FMI 2.0 FMU for a configuration.
pub fn fmi2_guid_for(iface: Interface, params: &Params) -> String {
    fmi2::variables::Fmi2Table::guid_of(&VarTable::for_interface(iface), params)
}

/// Instantiation token of the FMU exported for a configuration (rig interface).
pub fn instantiation_token(params: &Params) -> String {
    instantiation_token_for(Interface::Rig, params)
}

/// `modelDescription.xml` of an interface for a configuration.
pub fn model_description_xml_for(iface: Interface, params: &Params) -> String {
    xml::model_description(&VarTable::for_interface(iface), params)
}

/// Instantiation token of an interface's FMU for a configuration.
pub fn instantiation_token_for(iface: Interface, params: &Params) -> String {
    VarTable::for_interface(iface).instantiation_token(params)
}

/// Key of the bundled `config.toml` that selects the interface (absent = rig).
pub const INTERFACE_KEY: &str = "interface";

/// The bundled configuration text for an interface: `interface = "NAME"` (not for the rig, whose
/// file stays as before) followed by the parameters.
pub fn config_text(iface: Interface, params: &Params) -> String {
    let body = params.to_toml_string();
    match iface {
        Interface::Rig => body,
        i => format!("{INTERFACE_KEY} = \"{}\"\n{body}", i.name()),
    }
}

/// Interface and parameters from a bundled configuration text.
pub fn parse_config(text: &str) -> Result<(Interface, Params), String> {
    let table: toml::Table = text
        .parse()
        .map_err(|e: toml::de::Error| crate::params::toml_error(&e, text))?;
    let iface = match table.get(INTERFACE_KEY) {
        None => Interface::Rig,
        Some(toml::Value::String(n)) => Interface::from_name(n).ok_or_else(|| {
            format!("`{INTERFACE_KEY}` = {n:?}: unknown interface (rig, compliant, mixed)")
        })?,
        Some(v) => return Err(format!("`{INTERFACE_KEY}` = {v}: must be a string")),
    };
    let params = Params::from_toml_str(text).map_err(|e| e.to_string())?;
    Ok((iface, params))
}

thread_local! {
    /// Depth of `catch_unwind` calls of this thread inside FMI entry points.
    static IN_FMI: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
}
/// Number of FMI entry points running on any thread (panics on rayon workers they started are
/// silenced too; their payload reaches the calling thread).
static FMI_CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
/// "message at file:line" of the last silenced panic, for the log message.
static LAST_PANIC: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

/// `catch_unwind` for FMI entry points: a panic inside never reaches the importer's stderr (the
/// process-wide panic hook is wrapped once so that it stays silent inside FMI calls and keeps the
/// previous behaviour everywhere else); its message and location go to the FMI logger instead
/// (`panic_message`).
pub(crate) fn catch_unwind<R>(
    f: impl FnOnce() -> R + std::panic::UnwindSafe,
) -> std::thread::Result<R> {
    use std::sync::atomic::Ordering::SeqCst;
    static HOOK: std::sync::Once = std::sync::Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            let inside = IN_FMI.with(|d| d.get() > 0)
                || (FMI_CALLS.load(SeqCst) > 0 && rayon::current_thread_index().is_some());
            if inside {
                let msg = payload_message(info.payload());
                let at = info
                    .location()
                    .map(|l| format!(" at {}:{}", l.file(), l.line()))
                    .unwrap_or_default();
                if let Ok(mut g) = LAST_PANIC.lock() {
                    *g = Some(format!("{msg}{at}"));
                }
            } else {
                previous(info)
            }
        }));
    });
    IN_FMI.with(|d| d.set(d.get() + 1));
    FMI_CALLS.fetch_add(1, SeqCst);
    let r = std::panic::catch_unwind(f);
    FMI_CALLS.fetch_sub(1, SeqCst);
    IN_FMI.with(|d| d.set(d.get() - 1));
    r
}

/// Message of a caught panic: the hook's "message at file:line" when recorded, else the payload.
pub(crate) fn panic_message(e: &(dyn std::any::Any + Send)) -> String {
    if let Some(m) = LAST_PANIC.lock().ok().and_then(|mut g| g.take()) {
        return m;
    }
    payload_message(e)
}

fn payload_message(e: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = e.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = e.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Run `f` on a live FMI 3 instance (see [`guard`]).
fn with_instance(
    instance: fmi3Instance,
    fname: &str,
    f: impl FnOnce(&mut Instance) -> Result<Status, String>,
) -> Status {
    guard(instance, Api::Fmi3, fname, f)
}

/// The one guard of every FMI 3 and FMI 2 entry point that takes an instance: NULL/magic check,
/// API check (an FMI 2 instance is refused by fmi3 functions and vice versa), fatal-state check,
/// panic → Fatal, `Err(message)` → logged Error. FMI 2 and FMI 3 status codes 0–4 coincide.
pub(crate) fn guard(
    instance: *mut c_void,
    api: Api,
    fname: &str,
    f: impl FnOnce(&mut Instance) -> Result<Status, String>,
) -> Status {
    if instance.is_null() {
        return ERROR;
    }
    let p = instance as *mut Instance;
    // SAFETY: the importer passes a pointer returned by an instantiate function and not yet freed.
    if unsafe { (*p).magic } != instance::INSTANCE_MAGIC {
        return ERROR;
    }
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: see above; one call at a time per instance (FMI rule).
        let inst = unsafe { &mut *p };
        if inst.api != api {
            return Err(format!(
                "{fname}: this instance was created by the {} API; call {} functions on it",
                inst.api.prefix(),
                inst.api.prefix()
            ));
        }
        if inst.mode == Mode::Fatal {
            return Err(format!(
                "{fname}: the instance is in the fatal state after an internal error; only {} is allowed",
                inst.fname("FreeInstance")
            ));
        }
        inst.log(OK, Cat::Calls, fname);
        if !instance::VALUE_GETTERS.contains(&fname) {
            // the call may change the simulation: its outputs are evaluated anew
            inst.outputs_memo = None;
        }
        f(inst).map_err(|m| format!("{fname}: {m}"))
    }));
    // SAFETY: as above; the closure's borrow has ended.
    let inst = unsafe { &mut *p };
    match r {
        Ok(Ok(s)) => s,
        Ok(Err(msg)) => {
            inst.log(ERROR, Cat::Error, &msg);
            ERROR
        }
        Err(e) => {
            inst.mode = Mode::Fatal;
            let msg = format!(
                "{fname}: internal error (panic): {}",
                panic_message(e.as_ref())
            );
            let _ = catch_unwind(AssertUnwindSafe(|| inst.log(FATAL, Cat::Error, &msg)));
            FATAL
        }
    }
}

/// Runs `f` through the same guard as every exported function (tests use it to check that a panic
/// becomes fmi3Fatal with a log message and leaves the instance freeable).
#[doc(hidden)]
pub fn guarded_call(
    instance: fmi3Instance,
    fname: &str,
    f: impl FnOnce(&mut Instance) -> Result<Status, String>,
) -> Status {
    with_instance(instance, fname, f)
}

/// Slice from a C array, with the NULL check (NULL allowed only for length 0).
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL but its length is {n}"));
    }
    // SAFETY: the importer guarantees p points to n elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

pub(crate) unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL but its length is {n}"));
    }
    // SAFETY: the importer guarantees p points to n writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

pub(crate) unsafe fn cstr(p: *const c_char, what: &str) -> Result<String, String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: the importer passes a NUL-terminated string.
    Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

// ==================================================================== inquire version, logging

#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: bool,
    nCategories: usize,
    categories: *const fmi3String,
) -> Status {
    with_instance(instance, "fmi3SetDebugLogging", |inst| {
        let cats = unsafe { slice(categories, nCategories, "categories")? };
        let mut names = Vec::with_capacity(cats.len());
        for &c in cats {
            names.push(unsafe { cstr(c, "a category name")? });
        }
        inst.set_debug_logging(loggingOn, &names)
    })
}

// ==================================================================== instantiation

fn instantiate_cs(
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    logging_on: bool,
    event_mode_used: bool,
    n_required_intermediate: usize,
    env: *mut c_void,
    log: LogCallback,
) -> Result<Box<Instance>, String> {
    let name = unsafe { cstr(instance_name, "instanceName")? };
    let token = unsafe { cstr(token, "instantiationToken")? };
    if event_mode_used {
        return Err(
            "eventModeUsed = true, but this FMU has no event mode (hasEventMode = false)".into(),
        );
    }
    if n_required_intermediate > 0 {
        log_to(
            log,
            env,
            WARNING,
            "logStatusWarning",
            &format!(
                "[{name}] requiredIntermediateVariables ignored: this FMU provides no intermediate updates"
            ),
        );
    }
    let dir = if resource_path.is_null() {
        None
    } else {
        let dir = unsafe { cstr(resource_path, "resourcePath")? };
        Some(PathBuf::from(dir.strip_prefix("file://").unwrap_or(&dir)))
    };
    let logger = Logger::Fmi3(log);
    let (iface, params) = load_config(dir.as_deref(), |m| {
        logger.emit(env, &name, WARNING, "logStatusWarning", m)
    })?;
    let table = VarTable::for_interface(iface);
    let own = table.instantiation_token(&params);
    if own != token {
        return Err(format!(
            "instantiation token mismatch: the importer passed {token}, but this FMU's binary and resources have {own} \
             (modelDescription.xml does not belong to this binary/configuration)"
        ));
    }
    Ok(Box::new(Instance::new(
        name, token, params, env, logger, logging_on, table,
    )))
}

/// Interface and parameters of the bundled configuration (`interface = "..."` in config.toml,
/// absent = rig; no resource location: the rig with the default preset).
pub(crate) fn load_config(
    resource_dir: Option<&std::path::Path>,
    warn: impl Fn(&str),
) -> Result<(Interface, Params), String> {
    match resource_dir {
        None => {
            warn(&format!(
                "no resource location given: using the built-in preset {}",
                crate::params::DEFAULT_PRESET
            ));
            Params::preset(crate::params::DEFAULT_PRESET)
                .map(|p| (Interface::Rig, p))
                .map_err(|e| e.to_string())
        }
        Some(dir) => {
            let path = dir.join(CONFIG_FILE);
            std::fs::read_to_string(&path)
                .map_err(|e| e.to_string())
                .and_then(|t| parse_config(&t))
                .map_err(|e| format!("cannot load the bundled parameters {}: {e}", path.display()))
        }
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: bool,
    loggingOn: bool,
    eventModeUsed: bool,
    _earlyReturnAllowed: bool,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: *mut c_void,
    logMessage: LogCallback,
    _intermediateUpdate: *const c_void,
) -> fmi3Instance {
    let r = catch_unwind(AssertUnwindSafe(|| {
        instantiate_cs(
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            eventModeUsed,
            nRequiredIntermediateVariables,
            instanceEnvironment,
            logMessage,
        )
    }));
    let msg = match r {
        Ok(Ok(inst)) => {
            inst.log_event("instantiated (Co-Simulation)");
            return Box::into_raw(inst) as fmi3Instance;
        }
        Ok(Err(m)) => format!("fmi3InstantiateCoSimulation: {m}"),
        Err(e) => format!(
            "fmi3InstantiateCoSimulation: internal error (panic): {}",
            panic_message(e.as_ref())
        ),
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        log_to(
            logMessage,
            instanceEnvironment,
            ERROR,
            "logStatusError",
            &msg,
        )
    }));
    std::ptr::null_mut()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: bool,
    _loggingOn: bool,
    instanceEnvironment: *mut c_void,
    logMessage: LogCallback,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        log_to(
            logMessage,
            instanceEnvironment,
            ERROR,
            "logStatusError",
            "fmi3InstantiateModelExchange: Model Exchange is not supported by HelicalGearWear (Co-Simulation only)",
        )
    }));
    std::ptr::null_mut()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: bool,
    _loggingOn: bool,
    instanceEnvironment: *mut c_void,
    logMessage: LogCallback,
    _clockUpdate: *const c_void,
    _lockPreemption: *const c_void,
    _unlockPreemption: *const c_void,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        log_to(
            logMessage,
            instanceEnvironment,
            ERROR,
            "logStatusError",
            "fmi3InstantiateScheduledExecution: Scheduled Execution is not supported by HelicalGearWear (Co-Simulation only)",
        )
    }));
    std::ptr::null_mut()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    free_instance(instance, Api::Fmi3)
}

/// Free an instance of `api` (NULL, foreign or already freed pointers are ignored).
pub(crate) fn free_instance(instance: *mut c_void, api: Api) {
    if instance.is_null() {
        return;
    }
    let p = instance as *mut Instance;
    // SAFETY: pointer from an instantiate function, freed at most once (magic cleared below).
    if unsafe { (*p).magic } != instance::INSTANCE_MAGIC || unsafe { (*p).api } != api {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let mut b = unsafe { Box::from_raw(p) };
        b.log_event("freed");
        b.magic = 0;
        drop(b);
    }));
}

// ==================================================================== state machine

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    _toleranceDefined: bool,
    _tolerance: f64,
    startTime: f64,
    stopTimeDefined: bool,
    stopTime: f64,
) -> Status {
    with_instance(instance, "fmi3EnterInitializationMode", |inst| {
        inst.enter_initialization_mode(startTime, stopTimeDefined.then_some(stopTime))
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> Status {
    with_instance(instance, "fmi3ExitInitializationMode", |inst| {
        inst.exit_initialization_mode()
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> Status {
    with_instance(instance, "fmi3EnterConfigurationMode", |inst| {
        inst.enter_configuration_mode()
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> Status {
    with_instance(instance, "fmi3ExitConfigurationMode", |inst| {
        inst.exit_configuration_mode()
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> Status {
    with_instance(instance, "fmi3Terminate", |inst| inst.terminate())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> Status {
    with_instance(instance, "fmi3Reset", |inst| inst.reset())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: f64,
    communicationStepSize: f64,
    _noSetFMUStatePriorToCurrentPoint: bool,
    eventHandlingNeeded: *mut bool,
    terminateSimulation: *mut bool,
    earlyReturn: *mut bool,
    lastSuccessfulTime: *mut f64,
) -> Status {
    with_instance(instance, "fmi3DoStep", |inst| {
        if eventHandlingNeeded.is_null()
            || terminateSimulation.is_null()
            || earlyReturn.is_null()
            || lastSuccessfulTime.is_null()
        {
            return Err("eventHandlingNeeded, terminateSimulation, earlyReturn and lastSuccessfulTime must not be NULL".into());
        }
        // SAFETY: checked non-NULL; the importer provides writable locations.
        unsafe {
            *eventHandlingNeeded = false;
            *terminateSimulation = false;
            *earlyReturn = false;
        }
        let r = inst.do_step(currentCommunicationPoint, communicationStepSize);
        unsafe { *lastSuccessfulTime = inst.time };
        r
    })
}

// ==================================================================== get / set

fn get_typed<T>(
    instance: fmi3Instance,
    fname: &str,
    ty: FmiType,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *mut T,
    n_values: usize,
    conv: fn(f64) -> T,
) -> Status {
    with_instance(instance, fname, |inst| {
        let vrs = unsafe { slice(vrs, nvr, "valueReferences")? };
        let out = unsafe { slice_mut(values, n_values, "values")? };
        let (vals, status) = inst.get(vrs, ty, n_values)?;
        for (o, v) in out.iter_mut().zip(vals) {
            *o = conv(v);
        }
        Ok(status)
    })
}

fn set_typed<T: Copy>(
    instance: fmi3Instance,
    fname: &str,
    ty: FmiType,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *const T,
    n_values: usize,
    conv: fn(T) -> f64,
) -> Status {
    with_instance(instance, fname, |inst| {
        let vrs = unsafe { slice(vrs, nvr, "valueReferences")? };
        let vals = unsafe { slice(values, n_values, "values")? };
        let v: Vec<f64> = vals.iter().map(|&x| conv(x)).collect();
        inst.set(vrs, ty, &v)
    })
}

/// Get/Set of a type this FMU has no variables of: every value reference is wrong.
fn no_such_type(
    instance: fmi3Instance,
    fname: &str,
    tyname: &str,
    vrs: *const fmi3ValueReference,
    nvr: usize,
) -> Status {
    with_instance(instance, fname, |inst| {
        let vrs = unsafe { slice(vrs, nvr, "valueReferences")? };
        match vrs.first() {
            None => Ok(OK),
            Some(&vr) => match inst.table.by_vr(vr) {
                None => Err(format!("unknown value reference {vr}")),
                Some(v) => Err(format!(
                    "variable `{}` (value reference {vr}) is of type {}, not {tyname} (this FMU has no {tyname} variables)",
                    v.name,
                    v.ty.name()
                )),
            },
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut f64,
    nValues: usize,
) -> Status {
    get_typed(
        instance,
        "fmi3GetFloat64",
        FmiType::Float64,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |v| v,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut i32,
    nValues: usize,
) -> Status {
    get_typed(
        instance,
        "fmi3GetInt32",
        FmiType::Int32,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |v| v as i32,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut u64,
    nValues: usize,
) -> Status {
    get_typed(
        instance,
        "fmi3GetUInt64",
        FmiType::UInt64,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |v| v as u64,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const f64,
    nValues: usize,
) -> Status {
    set_typed(
        instance,
        "fmi3SetFloat64",
        FmiType::Float64,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |v| v,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const i32,
    nValues: usize,
) -> Status {
    set_typed(
        instance,
        "fmi3SetInt32",
        FmiType::Int32,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |v| v as f64,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const u64,
    nValues: usize,
) -> Status {
    set_typed(
        instance,
        "fmi3SetUInt64",
        FmiType::UInt64,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        |v| v as f64,
    )
}

macro_rules! no_such_type_fns {
    ($($get:ident, $set:ident, $t:ty, $tyname:literal;)*) => {$(
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *mut $t,
            _nValues: usize,
        ) -> Status {
            no_such_type(instance, stringify!($get), $tyname, valueReferences, nValueReferences)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *const $t,
            _nValues: usize,
        ) -> Status {
            no_such_type(instance, stringify!($set), $tyname, valueReferences, nValueReferences)
        }
    )*};
}

no_such_type_fns! {
    fmi3GetFloat32, fmi3SetFloat32, f32, "Float32";
    fmi3GetInt8, fmi3SetInt8, i8, "Int8";
    fmi3GetUInt8, fmi3SetUInt8, u8, "UInt8";
    fmi3GetInt16, fmi3SetInt16, i16, "Int16";
    fmi3GetUInt16, fmi3SetUInt16, u16, "UInt16";
    fmi3GetUInt32, fmi3SetUInt32, u32, "UInt32";
    fmi3GetInt64, fmi3SetInt64, i64, "Int64";
    fmi3GetBoolean, fmi3SetBoolean, bool, "Boolean";
    fmi3GetString, fmi3SetString, fmi3String, "String";
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    _values: *mut *const u8,
    _nValues: usize,
) -> Status {
    no_such_type(
        instance,
        "fmi3GetBinary",
        "Binary",
        valueReferences,
        nValueReferences,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    _values: *const *const u8,
    _nValues: usize,
) -> Status {
    no_such_type(
        instance,
        "fmi3SetBinary",
        "Binary",
        valueReferences,
        nValueReferences,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut bool,
) -> Status {
    no_such_type(
        instance,
        "fmi3GetClock",
        "Clock",
        valueReferences,
        nValueReferences,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const bool,
) -> Status {
    no_such_type(
        instance,
        "fmi3SetClock",
        "Clock",
        valueReferences,
        nValueReferences,
    )
}

// ==================================================================== FMU state

/// Validate an fmi3FMUState pointer.
unsafe fn state_ref<'a>(s: fmi3FMUState) -> Result<&'a mut FmuState, String> {
    if s.is_null() {
        return Err("FMUState is NULL".into());
    }
    let st = s as *mut FmuState;
    // SAFETY: pointer created by fmi3GetFMUState/fmi3DeserializeFMUState (magic checked).
    if unsafe { (*st).magic } != STATE_MAGIC {
        return Err("FMUState is not a state of this FMU (or was already freed)".into());
    }
    Ok(unsafe { &mut *st })
}

/// Store `snap` into the state handle `*target` (`cur` is its current value): a fresh state when
/// NULL, otherwise the existing one is overwritten (fmi3GetFMUState / fmi3DeSerializeFMUState).
unsafe fn store_state(
    target: *mut fmi3FMUState,
    cur: fmi3FMUState,
    token: &str,
    snap: Snapshot,
) -> Result<(), String> {
    if cur.is_null() {
        let b = Box::new(FmuState {
            magic: STATE_MAGIC,
            token: token.to_string(),
            snap,
            serialized: None,
        });
        unsafe { *target = Box::into_raw(b) as fmi3FMUState };
    } else {
        let st = unsafe { state_ref(cur)? };
        st.token = token.to_string();
        st.snap = snap;
        st.serialized = None;
    }
    Ok(())
}

/// Get FMU state into `*target` (fresh state when NULL, else overwritten).
pub(crate) unsafe fn state_get(
    inst: &mut Instance,
    target: *mut *mut c_void,
) -> Result<Status, String> {
    if target.is_null() {
        return Err("FMUState (pointer to the state handle) is NULL".into());
    }
    let snap = inst.snapshot();
    // SAFETY: checked non-NULL.
    let cur = unsafe { *target };
    // SAFETY: target checked non-NULL above; *target is NULL or a state made by this FMU.
    unsafe { store_state(target, cur, &inst.token, snap)? };
    Ok(OK)
}

/// Restore an FMU state.
pub(crate) unsafe fn state_set(inst: &mut Instance, state: *mut c_void) -> Result<Status, String> {
    let st = unsafe { state_ref(state)? };
    if st.token != inst.token {
        return Err(format!(
            "FMUState belongs to another FMU (token {}, this FMU {})",
            st.token, inst.token
        ));
    }
    inst.restore(&st.snap);
    Ok(OK)
}

/// Free the state `*target` (NULL: no-op) and set the handle to NULL.
pub(crate) unsafe fn state_free(target: *mut *mut c_void) -> Result<Status, String> {
    if target.is_null() {
        return Err("FMUState (pointer to the state handle) is NULL".into());
    }
    let cur = unsafe { *target };
    if cur.is_null() {
        return Ok(OK);
    }
    let st = unsafe { state_ref(cur)? };
    st.magic = 0;
    drop(unsafe { Box::from_raw(st as *mut FmuState) });
    unsafe { *target = std::ptr::null_mut() };
    Ok(OK)
}

/// The serialized bytes of a state (computed once, cached in the state).
unsafe fn serialized<'a>(inst: &Instance, state: *mut c_void) -> Result<&'a [u8], String> {
    let st = unsafe { state_ref(state)? };
    if st.serialized.is_none() {
        st.serialized = Some(inst.serialize_state(st)?);
    }
    Ok(st.serialized.as_deref().expect("just set"))
}

pub(crate) unsafe fn state_size(
    inst: &mut Instance,
    state: *mut c_void,
    size: *mut usize,
) -> Result<Status, String> {
    if size.is_null() {
        return Err("size is NULL".into());
    }
    let n = unsafe { serialized(inst, state)? }.len();
    unsafe { *size = n };
    Ok(OK)
}

pub(crate) unsafe fn state_serialize(
    inst: &mut Instance,
    state: *mut c_void,
    out: *mut u8,
    size: usize,
) -> Result<Status, String> {
    let bytes = unsafe { serialized(inst, state)? };
    if size != bytes.len() {
        return Err(format!(
            "size = {size}, but the serialized state has {} bytes (see {})",
            bytes.len(),
            inst.fname("SerializedFMUStateSize")
        ));
    }
    let out = unsafe { slice_mut(out, size, "serializedState")? };
    out.copy_from_slice(bytes);
    Ok(OK)
}

pub(crate) unsafe fn state_deserialize(
    inst: &mut Instance,
    buf: *const u8,
    size: usize,
    target: *mut *mut c_void,
) -> Result<Status, String> {
    if target.is_null() {
        return Err("FMUState (pointer to the state handle) is NULL".into());
    }
    let buf = unsafe { slice(buf, size, "serializedState")? };
    let snap = inst.deserialize_state(buf)?;
    let cur = unsafe { *target };
    // SAFETY: target checked non-NULL above; *target is NULL or a state made by this FMU.
    unsafe { store_state(target, cur, &inst.token, snap)? };
    Ok(OK)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> Status {
    with_instance(instance, "fmi3GetFMUState", |inst| unsafe {
        state_get(inst, FMUState)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> Status {
    with_instance(instance, "fmi3SetFMUState", |inst| unsafe {
        state_set(inst, FMUState)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> Status {
    with_instance(instance, "fmi3FreeFMUState", |_inst| unsafe {
        state_free(FMUState)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> Status {
    with_instance(instance, "fmi3SerializedFMUStateSize", |inst| unsafe {
        state_size(inst, FMUState, size)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut u8,
    size: usize,
) -> Status {
    with_instance(instance, "fmi3SerializeFMUState", |inst| unsafe {
        state_serialize(inst, FMUState, serializedState, size)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const u8,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> Status {
    with_instance(instance, "fmi3DeserializeFMUState", |inst| unsafe {
        state_deserialize(inst, serializedState, size, FMUState)
    })
}

// ==================================================================== directional derivatives

/// ∂(outputs)/∂(inputs) at the current state times the seed (coupled interfaces: the flange
/// torques' direct feedthrough; see `Instance::directional_derivative`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const f64,
    nSeed: usize,
    sensitivity: *mut f64,
    nSensitivity: usize,
) -> Status {
    with_instance(instance, "fmi3GetDirectionalDerivative", |inst| unsafe {
        let u = slice(unknowns, nUnknowns, "unknowns")?;
        let k = slice(knowns, nKnowns, "knowns")?;
        let sd = slice(seed, nSeed, "seed")?;
        if nSensitivity != nUnknowns {
            return Err(format!(
                "nSensitivity = {nSensitivity} must equal nUnknowns = {nUnknowns} (scalar unknowns)"
            ));
        }
        let out = slice_mut(sensitivity, nSensitivity, "sensitivity")?;
        let d = inst.directional_derivative(u, k, sd)?;
        out.copy_from_slice(&d);
        Ok(OK)
    })
}

// ==================================================================== not supported

macro_rules! not_supported {
    ($($name:ident ( $($arg:ident : $t:ty),* $(,)? );)*) => {$(
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance $(, $arg: $t)*) -> Status {
            $(let _ = $arg;)*
            with_instance(instance, stringify!($name), |_| {
                Err("not supported by HelicalGearWear (Co-Simulation without event mode, clocks or derivatives)".into())
            })
        }
    )*};
}

not_supported! {
    fmi3EnterEventMode();
    fmi3EnterStepMode();
    fmi3GetNumberOfVariableDependencies(valueReference: fmi3ValueReference, nDependencies: *mut usize);
    fmi3GetVariableDependencies(
        dependent: fmi3ValueReference,
        elementIndicesOfDependent: *mut usize,
        independents: *mut fmi3ValueReference,
        elementIndicesOfIndependents: *mut usize,
        dependencyKinds: *mut i32,
        nDependencies: usize,
    );
    fmi3GetAdjointDerivative(
        unknowns: *const fmi3ValueReference, nUnknowns: usize,
        knowns: *const fmi3ValueReference, nKnowns: usize,
        seed: *const f64, nSeed: usize,
        sensitivity: *mut f64, nSensitivity: usize,
    );
    fmi3GetIntervalDecimal(vrs: *const fmi3ValueReference, n: usize, intervals: *mut f64, qualifiers: *mut i32);
    fmi3GetIntervalFraction(vrs: *const fmi3ValueReference, n: usize, counters: *mut u64, resolutions: *mut u64, qualifiers: *mut i32);
    fmi3GetShiftDecimal(vrs: *const fmi3ValueReference, n: usize, shifts: *mut f64);
    fmi3GetShiftFraction(vrs: *const fmi3ValueReference, n: usize, counters: *mut u64, resolutions: *mut u64);
    fmi3SetIntervalDecimal(vrs: *const fmi3ValueReference, n: usize, intervals: *const f64);
    fmi3SetIntervalFraction(vrs: *const fmi3ValueReference, n: usize, counters: *const u64, resolutions: *const u64);
    fmi3SetShiftDecimal(vrs: *const fmi3ValueReference, n: usize, shifts: *const f64);
    fmi3SetShiftFraction(vrs: *const fmi3ValueReference, n: usize, counters: *const u64, resolutions: *const u64);
    fmi3EvaluateDiscreteStates();
    fmi3UpdateDiscreteStates(
        discreteStatesNeedUpdate: *mut bool,
        terminateSimulation: *mut bool,
        nominalsOfContinuousStatesChanged: *mut bool,
        valuesOfContinuousStatesChanged: *mut bool,
        nextEventTimeDefined: *mut bool,
        nextEventTime: *mut f64,
    );
    fmi3EnterContinuousTimeMode();
    fmi3CompletedIntegratorStep(noSetFMUStatePriorToCurrentPoint: bool, enterEventMode: *mut bool, terminateSimulation: *mut bool);
    fmi3SetTime(time: f64);
    fmi3SetContinuousStates(continuousStates: *const f64, nContinuousStates: usize);
    fmi3GetContinuousStateDerivatives(derivatives: *mut f64, nContinuousStates: usize);
    fmi3GetEventIndicators(eventIndicators: *mut f64, nEventIndicators: usize);
    fmi3GetContinuousStates(continuousStates: *mut f64, nContinuousStates: usize);
    fmi3GetNominalsOfContinuousStates(nominals: *mut f64, nContinuousStates: usize);
    fmi3GetNumberOfEventIndicators(nEventIndicators: *mut usize);
    fmi3GetNumberOfContinuousStates(nContinuousStates: *mut usize);
    fmi3GetOutputDerivatives(
        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
        orders: *const i32, values: *mut f64, nValues: usize,
    );
    fmi3ActivateModelPartition(clockReference: fmi3ValueReference, activationTime: f64);
}
