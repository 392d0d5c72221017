//! Validation of a deserialized FMU state before it is trusted (`fmi3DeSerializeFMUState`,
//! `fmi2DeSerializeFMUstate`). The SHA-256 in the envelope guards integrity only; this checks
//! validity, like parameters are checked: the parameters in the state pass `Params::validate`; every
//! part of the simulation that is derivable from the parameters and indexes arrays (geometry, grid
//! coordinates, wear node layout and crossing schedule) equals what the parameters give; every array
//! has the size the structure implies (compared with freshly built reference parts); every number is
//! finite and bounded; integer indices and the carried-over time are in range. A state that passes
//! cannot make a later call panic through a wrong size or an out-of-range index.
//!
//! The same reference parts make the state compact: `compact` drops every part that equals what
//! is rebuilt from the stored parameters and surfaces (geometry, the wear model's constants and
//! crossing schedule, and the LTCA tables, replaced by the torque they were built for), and
//! `check_snapshot` puts the rebuilt parts back before validating. A part is dropped only if the
//! rebuild reproduces it bit for bit when the state is serialized, so a restore is bit-identical.

use crate::drivetrain::{Flanges, Shafts, coast_params};
use crate::dynamics::{Newmark, State, Structure};
use crate::excitation::MeshTables;
use crate::geometry::PairGeometry;
use crate::ltca::LtcaModel;
use crate::params::Params;
use crate::simulation::internal_dt;
use crate::surface::Surfaces;
use crate::wear::WearModel;
use serde_json::Value;
use std::sync::Arc;

/// Largest magnitude accepted for any number in a state (far above any physical value in SI).
const MAX_ABS: f64 = 1e100;

fn err(path: &str, what: impl std::fmt::Display) -> String {
    format!("the serialized FMU state is invalid: field `{path}` {what}")
}

fn get<'a>(v: &'a Value, path: &str, key: &str) -> Result<&'a Value, String> {
    v.get(key)
        .ok_or_else(|| err(&format!("{path}.{key}"), "is missing"))
}

fn to_json<T: serde::Serialize>(x: &T) -> Value {
    serde_json::to_value(x).unwrap_or(Value::Null)
}

/// Every number finite (serde writes NaN as null) and |x| ≤ MAX_ABS.
fn check_numbers(v: &Value, path: &mut String) -> Result<(), String> {
    match v {
        Value::Number(n) => {
            let x = n.as_f64().unwrap_or(f64::INFINITY);
            if !x.is_finite() || x.abs() > MAX_ABS {
                return Err(err(
                    path,
                    format!("= {n}: must be a finite number of magnitude <= {MAX_ABS:e}"),
                ));
            }
        }
        Value::Array(a) => {
            for (i, e) in a.iter().enumerate() {
                // numbers inline (the bulk of a state): the path is written only for an error
                if let Value::Number(n) = e {
                    let x = n.as_f64().unwrap_or(f64::INFINITY);
                    if x.is_finite() && x.abs() <= MAX_ABS {
                        continue;
                    }
                }
                let l = path.len();
                path.push_str(&format!("[{i}]"));
                check_numbers(e, path)?;
                path.truncate(l);
            }
        }
        Value::Object(o) => {
            for (k, e) in o {
                let l = path.len();
                path.push('.');
                path.push_str(k);
                check_numbers(e, path)?;
                path.truncate(l);
            }
        }
        _ => {}
    }
    Ok(())
}

/// A field's path in a state, written out only for an error message.
#[derive(Clone, Copy)]
enum Path<'a> {
    Root(&'a str),
    Key(&'a Path<'a>, &'a str),
    Index(&'a Path<'a>, usize),
}

impl std::fmt::Display for Path<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Path::Root(r) => f.write_str(r),
            Path::Key(p, k) => write!(f, "{p}.{k}"),
            Path::Index(p, i) => write!(f, "{p}[{i}]"),
        }
    }
}

/// Same shape as the reference: same object keys, same array lengths, same kinds of leaves
/// (null and a number match each other: a NaN is written as null).
fn same_shape(reference: &Value, v: &Value, path: &str) -> Result<(), String> {
    shape_at(reference, v, &Path::Root(path))
}

fn shape_at(reference: &Value, v: &Value, path: &Path) -> Result<(), String> {
    match (reference, v) {
        (Value::Object(r), Value::Object(o)) => {
            for k in r.keys() {
                if !o.contains_key(k) {
                    return Err(err(&format!("{path}.{k}"), "is missing"));
                }
            }
            for (k, e) in o {
                let Some(re) = r.get(k) else {
                    return Err(err(&format!("{path}.{k}"), "is not part of the state"));
                };
                shape_at(re, e, &Path::Key(path, k))?;
            }
            Ok(())
        }
        (Value::Array(r), Value::Array(a)) => {
            if r.len() != a.len() {
                return Err(err(
                    &path.to_string(),
                    format!("has {} entries, the parameters give {}", a.len(), r.len()),
                ));
            }
            for (i, (re, e)) in r.iter().zip(a).enumerate() {
                shape_at(re, e, &Path::Index(path, i))?;
            }
            Ok(())
        }
        (Value::Number(_) | Value::Null, Value::Number(_) | Value::Null) => Ok(()),
        (Value::Bool(_), Value::Bool(_)) | (Value::String(_), Value::String(_)) => Ok(()),
        // an Option that is None in the reference: nothing to compare here
        (Value::Null, _) => Ok(()),
        _ => Err(err(&path.to_string(), "has the wrong type")),
    }
}

fn equal(reference: &Value, v: &Value, path: &str) -> Result<(), String> {
    if reference != v {
        return Err(err(
            path,
            "does not match what the parameters in the state give",
        ));
    }
    Ok(())
}

fn params_at(v: &Value, path: &str) -> Result<Params, String> {
    let p: Params = serde_json::from_value(v.clone())
        .map_err(|e| err(path, format!("is not a parameter set: {e}")))?;
    p.validate().map_err(|e| err(path, e))?;
    Ok(p)
}

fn usize_at(v: &Value, path: &str, key: &str) -> Result<usize, String> {
    get(v, path, key)?
        .as_u64()
        .map(|x| x as usize)
        .ok_or_else(|| err(&format!("{path}.{key}"), "must be a non-negative integer"))
}

fn f64_at(v: &Value, path: &str, key: &str) -> Result<f64, String> {
    get(v, path, key)?
        .as_f64()
        .ok_or_else(|| err(&format!("{path}.{key}"), "must be a number"))
}

fn len_is(v: &Value, path: &str, key: &str, n: usize) -> Result<(), String> {
    let a = get(v, path, key)?
        .as_array()
        .ok_or_else(|| err(&format!("{path}.{key}"), "must be an array"))?;
    if a.len() != n {
        return Err(err(
            &format!("{path}.{key}"),
            format!("has {} entries, the structure gives {n}", a.len()),
        ));
    }
    Ok(())
}

/// Mesh tables: dimensions from the parameters and the geometry, all arrays sized accordingly,
/// load levels positive and ascending. Returns the number of pair slots.
fn check_tables(v: &Value, path: &str, p: &Params, geo: &PairGeometry) -> Result<usize, String> {
    let t: MeshTables = serde_json::from_value(v.clone())
        .map_err(|e| err(path, format!("is not a mesh table: {e}")))?;
    let want = [
        ("positions", t.positions, p.mesh_positions as usize),
        ("pairs", t.pairs, geo.pair_slots()),
        ("slices", t.slices, p.n_face as usize),
    ];
    for (k, is, should) in want {
        if is != should {
            return Err(err(
                &format!("{path}.{k}"),
                format!("= {is}: the parameters give {should}"),
            ));
        }
    }
    // the lowest levels only, or all (`Simulation::drive_partial`)
    let nl = t.load_levels.len();
    let all = p.load_levels as usize;
    if !(all.min(3)..=all).contains(&nl) {
        return Err(err(
            &format!("{path}.load_levels"),
            format!(
                "has {nl} entries: the parameters give {all} (or the lowest 3 or more of them)"
            ),
        ));
    }
    if !t.load_levels.windows(2).all(|w| w[0] < w[1])
        || t.load_levels.first().is_none_or(|&x| x <= 0.0)
    {
        return Err(err(
            &format!("{path}.load_levels"),
            "must be positive and ascending",
        ));
    }
    let pl = t.positions * nl;
    for k in ["te", "stiffness", "mesh_error", "stress_max"] {
        len_is(v, path, k, pl)?;
    }
    let pts = pl * t.pairs * t.slices;
    len_is(v, path, "loads", pts)?;
    if !t.lengths.is_empty() {
        len_is(v, path, "lengths", pts)?;
    }
    len_is(v, path, "point_g0", t.pairs * t.slices)?;
    if t.loads.iter().chain(&t.lengths).any(|&x| x < 0.0) {
        return Err(err(
            &format!("{path}.loads"),
            "has negative entries (loads and lengths are >= 0)",
        ));
    }
    if t.base_pitch <= 0.0 {
        return Err(err(&format!("{path}.base_pitch"), "must be positive"));
    }
    Ok(t.pairs)
}

/// One flank's surfaces: grid coordinates and modifications equal the rebuilt ones, wear arrays sized.
fn check_surfaces(v: &Value, path: &str, reference: &Surfaces) -> Result<(), String> {
    let r = to_json(reference);
    same_shape(&r, v, path)?;
    for g in ["pinion", "wheel"] {
        let gp = format!("{path}.{g}");
        for k in ["roll", "face", "modification", "arc"] {
            equal(&r[g][k], &v[g][k], &format!("{gp}.{k}"))?;
        }
    }
    Ok(())
}

/// Wear model: the node layout and the crossing schedule (indices) equal the rebuilt ones.
fn check_wear(v: &Value, path: &str, r: &Value) -> Result<(), String> {
    same_shape(r, v, path)?;
    for k in [
        "schedule",
        "g0",
        "steps_per_mesh",
        "dg_step",
        "zero_row",
        "slice_width",
    ] {
        equal(&r[k], &v[k], &format!("{path}.{k}"))?;
    }
    for g in ["pinion", "wheel"] {
        for k in [
            "g_lo",
            "dg",
            "reversed",
            "n_profile",
            "n_face",
            "teeth",
            "involute",
        ] {
            equal(&r[g][k], &v[g][k], &format!("{path}.{g}.{k}"))?;
        }
    }
    Ok(())
}

/// Largest |wear| or |applied wear| accepted at a flank node [m] (worn-out flanks are mm at most).
const MAX_WEAR: f64 = 0.01;

/// Wear fields of stored surfaces bounded, then the surfaces as a value.
fn stored_surfaces(v: &Value, path: &str) -> Result<Surfaces, String> {
    for g in ["pinion", "wheel"] {
        for k in ["wear", "wear_applied", "arc_wear", "arc_wear_applied"] {
            if k.starts_with("arc") && v[g].get(k).is_none() {
                continue;
            }
            let a = v[g][k]
                .as_array()
                .ok_or_else(|| err(&format!("{path}.{g}.{k}"), "must be an array"))?;
            if a.iter()
                .any(|x| x.as_f64().is_none_or(|x| x.abs() > MAX_WEAR))
            {
                return Err(err(
                    &format!("{path}.{g}.{k}"),
                    format!("must hold depths within ±{MAX_WEAR} m"),
                ));
            }
        }
    }
    serde_json::from_value(v.clone()).map_err(|e| err(path, format!("is not a surface grid: {e}")))
}

/// Wear-model fields that evolve with the simulation (all others are rebuilt from the surfaces).
const WEAR_LIVE: [&str; 3] = ["pinion", "wheel", "crossings"];
const NODES_LIVE: [&str; 3] = ["stress", "sliding", "coefficient"];

/// Live fields of a tip edge zone (`wear_edge::EdgeZone`); the rest is rebuilt from the surfaces.
const EDGE_LIVE: [&str; 3] = ["stress", "sliding", "coefficient"];

/// The tip edge zones of `v` rebuilt from `reference`, keeping only their live fields.
fn expand_edges(v: &mut Value, reference: &Value) {
    let Some(r) = reference.get("edges").and_then(Value::as_array) else {
        return;
    };
    let stored = v.get("edges").and_then(Value::as_array).cloned();
    let mut out = r.clone();
    if let Some(stored) = stored {
        if stored.len() != r.len() {
            // a different zone count fails the shape check
            v["edges"] = Value::Array(stored);
            return;
        }
        for (o, st) in out.iter_mut().zip(stored) {
            for k in EDGE_LIVE {
                if let (Some(oo), Some(x)) = (o.as_object_mut(), st.get(k)) {
                    oo.insert(k.to_string(), x.clone());
                }
            }
        }
    }
    v["edges"] = Value::Array(out);
}

/// Put the rebuilt wear-model parts missing from `v` back (from `reference`).
fn expand_wear(v: &mut Value, reference: &Value) {
    if v.is_object() {
        expand_edges(v, reference);
    }
    let (Some(o), Some(r)) = (v.as_object_mut(), reference.as_object()) else {
        return;
    };
    for (k, rv) in r {
        if !WEAR_LIVE.contains(&k.as_str()) && !o.contains_key(k) {
            o.insert(k.clone(), rv.clone());
        }
    }
    for g in ["pinion", "wheel"] {
        let (Some(go), Some(gr)) = (
            o.get_mut(g).and_then(Value::as_object_mut),
            r.get(g).and_then(Value::as_object),
        ) else {
            continue;
        };
        for (k, rv) in gr {
            if !NODES_LIVE.contains(&k.as_str()) && !go.contains_key(k) {
                go.insert(k.clone(), rv.clone());
            }
        }
    }
}

/// Drop the wear-model parts of `v` that equal `reference` (of the tip edge zones all but the
/// live fields, which `expand_edges` rebuilds).
fn compact_wear(v: &mut Value, reference: &Value) {
    if let (Some(e), Some(re)) = (
        v.get_mut("edges").and_then(Value::as_array_mut),
        reference.get("edges").and_then(Value::as_array),
    ) {
        if e.len() == re.len() {
            for z in e.iter_mut() {
                if let Some(o) = z.as_object_mut() {
                    o.retain(|k, _| EDGE_LIVE.contains(&k.as_str()));
                }
            }
        }
    }
    let (Some(o), Some(r)) = (v.as_object_mut(), reference.as_object()) else {
        return;
    };
    for (k, rv) in r {
        if !WEAR_LIVE.contains(&k.as_str()) && o.get(k) == Some(rv) {
            o.remove(k);
        }
    }
    for g in ["pinion", "wheel"] {
        let (Some(go), Some(gr)) = (
            o.get_mut(g).and_then(Value::as_object_mut),
            r.get(g).and_then(Value::as_object),
        ) else {
            continue;
        };
        for (k, rv) in gr {
            if !NODES_LIVE.contains(&k.as_str()) && go.get(k) == Some(rv) {
                go.remove(k);
            }
        }
    }
}

/// Key of a table replaced by the torque it is rebuilt for.
const REBUILD: &str = "rebuild_for_torque";

/// The LTCA tables of a flank with parameters `p`, built for |torque| `t` (as the simulation does).
fn build_tables(p: &Params, t: f64, geo: &PairGeometry, s: &Surfaces) -> Result<Value, String> {
    let mut tp = p.clone();
    tp.input_torque = t;
    MeshTables::build(&tp, geo, s)
        .map(|t| to_json(&t))
        .map_err(|e| format!("cannot rebuild the LTCA tables of the FMU state: {e}"))
}

/// Rebuild a table given as `{REBUILD: torque}` (after the surfaces were validated): the tables,
/// their torque and the surface-independent LTCA model they were built with (`model`, if given:
/// one for the same parameters, e.g. the instance's; built here otherwise). `parallel`: the
/// positions solved with rayon (`threads` = 1), else on the calling thread. The JSON gets an
/// empty placeholder table (the caller installs the rebuilt tables after deserializing, see
/// [`RebuiltTables`]; no round trip of the tables through JSON).
#[allow(clippy::too_many_arguments)]
fn expand_tables(
    v: &mut Value,
    path: &str,
    p: &Params,
    geo: &PairGeometry,
    s: &Surfaces,
    model: Option<Arc<LtcaModel>>,
    levels: usize,
) -> Result<Option<Rebuilt>, String> {
    let Some(t) = v.get(REBUILD) else {
        return Ok(None);
    };
    let t = t.as_f64().unwrap_or(f64::NAN);
    let spec = crate::params::find_param("input_torque").expect("input_torque is a parameter");
    if !(t >= 1e-3 && t <= spec.max.abs().max(spec.min.abs())) {
        return Err(err(
            &format!("{path}.{REBUILD}"),
            format!("= {t}: must be a torque in [1e-3, {}] N.m", spec.max),
        ));
    }
    let mut tp = p.clone();
    tp.input_torque = t;
    // the same tables bit for bit with a shared model ([`LtcaModel`] is surface-independent)
    let model = model.unwrap_or_else(|| Arc::new(LtcaModel::new(&tp, geo)));
    let tables = MeshTables::build_levels(&tp, geo, s, model.clone(), p.threads == 1, levels)
        .map_err(|e| format!("cannot rebuild the LTCA tables of the FMU state: {e}"))?;
    *v = to_json(&MeshTables::default());
    Ok(Some(Rebuilt {
        tables,
        torque: t,
        model,
    }))
}

/// A table rebuilt while validating a compact state, the torque it was built for and the LTCA
/// model it was built with.
pub struct Rebuilt {
    pub tables: MeshTables,
    pub torque: f64,
    pub model: Arc<LtcaModel>,
}

/// Tables rebuilt while validating a compact state (drive flanks, coast flanks);
/// [`RebuiltTables::install`] puts them into the deserialized simulation.
#[derive(Default)]
pub struct RebuiltTables {
    pub drive: Option<Rebuilt>,
    pub coast: Option<Rebuilt>,
}

impl RebuiltTables {
    /// Put the rebuilt tables (and their LTCA models, so that the next surface update need not
    /// build them) into the simulation deserialized from the validated JSON (whose tables are
    /// placeholders where a table was rebuilt).
    pub fn install(self, sim: &mut crate::simulation::Simulation) {
        let parts = |r: Option<Rebuilt>| r.map(|r| (r.tables, r.torque, r.model));
        sim.install_rebuilt_tables(parts(self.drive), parts(self.coast));
    }
}

/// LTCA models a restore may reuse instead of building them (an instance's current ones), each
/// with the parameters it was built for: used where those equal the state's (`input_torque`
/// aside, which [`LtcaModel::new`] does not read).
#[derive(Default)]
pub struct Models<'a> {
    pub drive: Option<(&'a Params, Arc<LtcaModel>)>,
    pub coast: Option<(&'a Params, Arc<LtcaModel>)>,
}

/// `m`'s model if its parameters are `p` (up to `input_torque`).
fn reuse(m: &Option<(&Params, Arc<LtcaModel>)>, p: &Params) -> Option<Arc<LtcaModel>> {
    let (mp, model) = m.as_ref()?;
    let mut a = (*mp).clone();
    a.input_torque = p.input_torque;
    (a == *p).then(|| model.clone())
}

/// The key of the simulation's mark of plain-rebuild tables (never serialized; a state carrying it
/// has it removed: only tables rebuilt here are marked, by [`RebuiltTables::install`]).
const TABLES_TORQUE: &str = "tables_torque";

fn check_sim(s: &mut Value, models: &Models) -> Result<RebuiltTables, String> {
    let mut rebuilt = RebuiltTables::default();
    let path = "state.sim";
    if !s.is_object() {
        return Err(err(path, "must be an object"));
    }
    let sp = params_at(get(s, path, "params")?, "state.sim.params")?;
    let geo = PairGeometry::new(&sp).map_err(|e| err("state.sim.params", e))?;
    if let Some(o) = s.as_object_mut() {
        o.remove(TABLES_TORQUE);
    }
    if s.get("geo").is_none() {
        s["geo"] = to_json(&geo);
    }
    equal(&to_json(&geo), get(s, path, "geo")?, "state.sim.geo")?;
    // the flank fields are those of the misalignment input the tables were last built for
    let built_input = match s.get("tables_misalignment_input") {
        None => 0.0,
        Some(v) => v.as_f64().filter(|x| x.abs() <= 5e-4).ok_or_else(|| {
            err(
                "state.sim.tables_misalignment_input",
                "must be a number in [-5e-4, 5e-4] m",
            )
        })?,
    };
    let mut sp_built = sp.clone();
    sp_built.mesh_misalignment_input = built_input;
    let surfaces = Surfaces::new(&sp_built, &geo).map_err(|e| err("state.sim.params", e))?;
    check_surfaces(get(s, path, "surfaces")?, "state.sim.surfaces", &surfaces)?;
    let stored = stored_surfaces(get(s, path, "surfaces")?, "state.sim.surfaces")?;
    // one wear model for both: its node layout and crossing schedule (what `check_wear`
    // compares) depend on the parameters, the geometry and the grid coordinates only, and the
    // stored grid coordinates equal the rebuilt ones (`check_surfaces`); the applied wear the
    // stored surfaces add enters the node constants only
    let wear_ref = to_json(&WearModel::new(&sp, &geo, &stored));
    expand_wear(&mut s["wear"], &wear_ref);
    check_wear(get(s, path, "wear")?, "state.sim.wear", &wear_ref)?;
    let pairs = if s["tables"].get(REBUILD).is_some() {
        geo.pair_slots()
    } else {
        check_tables(get(s, path, "tables")?, "state.sim.tables", &sp, &geo)?
    };
    let structure = Structure::new(&sp, &geo);
    let h = internal_dt(&sp, &geo);
    same_shape(
        &to_json(&structure),
        get(s, path, "structure")?,
        "state.sim.structure",
    )?;
    same_shape(
        &to_json(&Newmark::new(&structure, h)),
        get(s, path, "newmark")?,
        "state.sim.newmark",
    )?;
    same_shape(
        &to_json(&State::default()),
        get(s, path, "state")?,
        "state.sim.state",
    )?;
    same_shape(
        &to_json(&Flanges::default()),
        get(s, path, "flanges")?,
        "state.sim.flanges",
    )?;
    same_shape(
        &to_json(&Shafts::new(&sp, &geo)),
        get(s, path, "shafts")?,
        "state.sim.shafts",
    )?;
    let m = pairs * sp.n_face as usize + 1;
    for k in ["loads", "loads_next", "lengths", "lengths_next"] {
        len_is(s, path, k, m)?;
    }
    len_is(s, path, "zero_map", (sp.n_profile * sp.n_face) as usize)?;
    let spm = sp.steps_per_mesh as usize;
    let sim_step = usize_at(s, path, "step_in_mesh")?;
    if sim_step >= spm {
        return Err(err(
            "state.sim.step_in_mesh",
            format!("= {sim_step}: must be < steps_per_mesh = {spm}"),
        ));
    }
    usize_at(s, path, "steps")?;
    usize_at(get(s, path, "wear")?, "state.sim.wear", "crossings")?;
    usize_at(s, path, "surface_updates")?;
    let pending = f64_at(s, path, "pending")?;
    // less than one internal step is carried over; coupled steps may differ from the nominal one
    if !(0.0..=10.0 * h).contains(&pending) {
        return Err(err(
            "state.sim.pending",
            format!(
                "= {pending:e}: must be in [0, {:e}] s (about one internal step)",
                10.0 * h
            ),
        ));
    }
    let flank = get(get(s, path, "state")?, "state.sim.state", "flank")?.as_i64();
    if !matches!(flank, Some(-1..=1)) {
        return Err(err("state.sim.state.flank", "must be -1, 0 or 1"));
    }
    if f64_at(s, path, "wear_cycles")? < 0.0 {
        return Err(err("state.sim.wear_cycles", "must be >= 0"));
    }
    let design = f64_at(s, path, "design_torque")?;
    if !(design >= 1e-3) {
        return Err(err("state.sim.design_torque", "must be >= 1e-3 N.m"));
    }
    // the costly part last: the tables are rebuilt only for a state that passed everything else
    let coast = get(s, path, "coast")?.clone();
    if !coast.is_null() {
        let mut coast = coast;
        let cpath = "state.sim.coast";
        if !coast.is_object() {
            return Err(err(cpath, "must be an object or null"));
        }
        let cp = coast_params(&sp);
        equal(
            &to_json(&cp),
            get(&coast, cpath, "params")?,
            "state.sim.coast.params",
        )?;
        let mut cp_built = cp.clone();
        cp_built.mesh_misalignment_input = built_input;
        let cs = Surfaces::new(&cp_built, &geo).map_err(|e| err("state.sim.coast.params", e))?;
        if let Some(o) = coast.as_object_mut() {
            o.remove(TABLES_TORQUE);
        }
        check_surfaces(
            get(&coast, cpath, "surfaces")?,
            "state.sim.coast.surfaces",
            &cs,
        )?;
        let cstored = stored_surfaces(get(&coast, cpath, "surfaces")?, "state.sim.coast.surfaces")?;
        // one wear model for both (see the drive flanks)
        let cwear_ref = to_json(&WearModel::new(&cp, &geo, &cstored));
        expand_wear(&mut coast["wear"], &cwear_ref);
        check_wear(
            get(&coast, cpath, "wear")?,
            "state.sim.coast.wear",
            &cwear_ref,
        )?;
        rebuilt.coast = expand_tables(
            &mut coast["tables"],
            "state.sim.coast.tables",
            &cp,
            &geo,
            &cstored,
            reuse(&models.coast, &cp),
            usize::MAX,
        )?;
        let cpairs = if rebuilt.coast.is_some() {
            geo.pair_slots()
        } else {
            check_tables(
                get(&coast, cpath, "tables")?,
                "state.sim.coast.tables",
                &cp,
                &geo,
            )?
        };
        let cm = cpairs * cp.n_face as usize + 1;
        for k in ["loads", "loads_next", "lengths", "lengths_next"] {
            len_is(&coast, cpath, k, cm)?;
        }
        coast["friction"] = match &rebuilt.coast {
            Some(r) => friction_table(&r.tables, &cp, &geo),
            None => friction_of(&coast["tables"], &cp, &geo)?,
        };
        s["coast"] = coast;
    }
    let (partial_torque, levels) = drive_levels(s, &sp)?;
    rebuilt.drive = expand_tables(
        &mut s["tables"],
        "state.sim.tables",
        &sp,
        &geo,
        &stored,
        reuse(&models.drive, &sp),
        levels,
    )?;
    if let Some(r) = &rebuilt.drive
        && levels != usize::MAX
        && r.torque.to_bits() != partial_torque.to_bits()
    {
        return Err(err(
            "state.sim.drive_partial",
            format!(
                "torque {partial_torque} differs from the tables' {REBUILD} = {}",
                r.torque
            ),
        ));
    }
    s["friction"] = match &rebuilt.drive {
        Some(r) => friction_table(&r.tables, &sp, &geo),
        None => friction_of(&s["tables"], &sp, &geo)?,
    };
    Ok(rebuilt)
}

/// The load levels the drive tables of a simulation's JSON hold (`Simulation::drive_partial`:
/// null or absent for all; [torque, n] with 3 ≤ n < L, torque the one the compact state
/// rebuilds them for, checked against it after the rebuild): (torque, n), (NaN, usize::MAX) for all.
fn drive_levels(s: &Value, p: &Params) -> Result<(f64, usize), String> {
    let v = &s["drive_partial"];
    if v.is_null() {
        return Ok((f64::NAN, usize::MAX));
    }
    let path = "state.sim.drive_partial";
    let pair = v.as_array().filter(|a| a.len() == 2);
    let (t, n) = match pair {
        Some(a) => (a[0].as_f64(), a[1].as_u64()),
        None => (None, None),
    };
    let nl = p.load_levels as usize;
    let (Some(t), Some(n)) = (t, n) else {
        return Err(err(path, "must be null or [torque, levels]"));
    };
    let n = n as usize;
    if !(3..nl).contains(&n) {
        return Err(err(
            path,
            format!("= {n} levels: must be in [3, {}]", nl - 1),
        ));
    }
    if !(t > 0.0 && t.is_finite()) {
        return Err(err(path, format!("torque {t}: must be positive")));
    }
    Ok((t, n))
}

/// The friction-loss table of validated LTCA tables: derived state, always rebuilt (the same
/// function and inputs as in the simulation, so bit-identical).
fn friction_of(tables: &Value, p: &Params, geo: &PairGeometry) -> Result<Value, String> {
    let t: MeshTables = serde_json::from_value(tables.clone())
        .map_err(|e| format!("cannot read the LTCA tables of the FMU state: {e}"))?;
    Ok(friction_table(&t, p, geo))
}

/// The friction-loss table of LTCA tables `t`, as JSON (`threads` = 1: its two halves of
/// positions in parallel, rayon; the same table bit for bit, every position is computed on its own).
fn friction_table(t: &MeshTables, p: &Params, geo: &PairGeometry) -> Value {
    use crate::friction::FrictionTable;
    let n = t.positions;
    let g = if p.threads == 1 {
        let (mut a, b) = rayon::join(
            || FrictionTable::rows(p, geo, t, 0..n / 2),
            || FrictionTable::rows(p, geo, t, n / 2..n),
        );
        a.extend_from_slice(&b);
        a
    } else {
        FrictionTable::rows(p, geo, t, 0..n)
    };
    to_json(&FrictionTable::from_rows(p, geo, t, g))
}

/// Drop from a simulation's JSON what `check_snapshot` rebuilds bit-identically (see the module
/// doc): the geometry, the wear model's constants and schedule, and the LTCA tables (replaced by
/// the torque they are rebuilt for) when a rebuild reproduces them exactly. `torques`: the
/// simulation's `tables_torques()`; tables marked as the plain rebuild for the design torque are
/// dropped without rebuilding them to compare, others only if a rebuild equals them.
fn compact_sim(s: &mut Value, torques: (Option<f64>, Option<f64>)) -> Result<(), String> {
    let sp: Params = serde_json::from_value(s["params"].clone()).map_err(|e| e.to_string())?;
    let geo = PairGeometry::new(&sp).map_err(|e| e.to_string())?;
    if s["geo"] == to_json(&geo) {
        s.as_object_mut().map(|o| o.remove("geo"));
    }
    let design = s["design_torque"].as_f64().unwrap_or(f64::NAN);
    let stored: Surfaces =
        serde_json::from_value(s["surfaces"].clone()).map_err(|e| e.to_string())?;
    compact_wear(
        &mut s["wear"],
        &to_json(&WearModel::new(&sp, &geo, &stored)),
    );
    let marked = |t: Option<f64>| t.is_some_and(|t| t.to_bits() == design.to_bits());
    if marked(torques.0) || build_tables(&sp, design, &geo, &stored).is_ok_and(|t| t == s["tables"])
    {
        s["tables"] = serde_json::json!({ REBUILD: design });
    }
    // the friction tables are always rebuilt from the LTCA tables
    s.as_object_mut().map(|o| o.remove("friction"));
    if !s["coast"].is_null() {
        let c = &mut s["coast"];
        let cp: Params = serde_json::from_value(c["params"].clone()).map_err(|e| e.to_string())?;
        let cs: Surfaces =
            serde_json::from_value(c["surfaces"].clone()).map_err(|e| e.to_string())?;
        compact_wear(&mut c["wear"], &to_json(&WearModel::new(&cp, &geo, &cs)));
        if marked(torques.1) || build_tables(&cp, design, &geo, &cs).is_ok_and(|t| t == c["tables"])
        {
            c["tables"] = serde_json::json!({ REBUILD: design });
        }
        c.as_object_mut().map(|o| o.remove("friction"));
    }
    Ok(())
}

/// Compact the `state` (a `Snapshot`'s JSON) of an envelope in place (see `compact_sim`;
/// `torques`: the snapshot's `Simulation::tables_torques`).
pub fn compact(state: &mut Value, torques: (Option<f64>, Option<f64>)) -> Result<(), String> {
    if let Some(sim) = state.get_mut("sim").filter(|s| !s.is_null()) {
        compact_sim(sim, torques)?;
    }
    Ok(())
}

/// Validate the JSON of a state envelope's `state` (a `Snapshot`) before deserializing it, putting
/// back the parts `compact` dropped (the rebuilt tables as JSON).
pub fn check_snapshot(state: &mut Value) -> Result<(), String> {
    let rebuilt = check_snapshot_rebuilt(state, &Models::default())?;
    if let Some(r) = rebuilt.drive {
        state["sim"]["tables"] = to_json(&r.tables);
    }
    if let Some(r) = rebuilt.coast {
        state["sim"]["coast"]["tables"] = to_json(&r.tables);
    }
    Ok(())
}

/// [`check_snapshot`] with the rebuilt tables returned instead of written into the JSON (their
/// places hold placeholders): deserialize the state, then [`RebuiltTables::install`]. `models`:
/// LTCA models to reuse for the rebuild where their parameters are the state's.
pub fn check_snapshot_rebuilt(state: &mut Value, models: &Models) -> Result<RebuiltTables, String> {
    if !state.is_object() {
        return Err(err("state", "must be an object"));
    }
    check_numbers(state, &mut String::from("state"))?;
    params_at(get(state, "state", "params")?, "state.params")?;
    for k in ["time", "start_time"] {
        f64_at(state, "state", k)?;
    }
    let mode = get(state, "state", "mode")?
        .as_str()
        .unwrap_or("")
        .to_string();
    let sim = &mut state["sim"];
    if sim.is_null() {
        if matches!(mode.as_str(), "StepMode" | "Terminated") {
            return Err(err(
                "state.sim",
                format!("is missing, but mode {mode} needs a simulation"),
            ));
        }
        return Ok(RebuiltTables::default());
    }
    check_sim(sim, models)
}
