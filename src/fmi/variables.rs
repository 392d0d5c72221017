//! The FMU's variable table: the single source of truth for value references, names, causality,
//! variability, units, descriptions, start values, get/set access and the generated
//! `modelDescription.xml` (see [`crate::fmi::xml`]).
//!
//! Parameters come from [`crate::params::params_table`] under the same dotted names; its
//! `Variability::Input` rows become the FMU inputs, its `Variability::Structural` rows the
//! structural parameters that size the arrays.

pub use crate::drivetrain::Coupling as Interface;
use crate::params::{ParamKind, ParamSpec, Params, Variability as PVar, params_table};
use crate::simulation::{Outputs, Simulation};
use crate::surface::Gear;
use sha2::{Digest, Sha256};
use std::collections::HashMap;

/// Value reference of the independent variable `time`.
pub const VR_TIME: u32 = 0;
/// First value reference of the parameters and inputs (in parameter-table order).
pub const VR_PARAM_BASE: u32 = 1;
/// First value reference of the scalar outputs.
pub const VR_OUTPUT_BASE: u32 = 1001;
/// First value reference of the array outputs.
pub const VR_ARRAY_BASE: u32 = 2001;

/// FMI data type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiType {
    Float64,
    Int32,
    UInt64,
}

impl FmiType {
    pub fn name(self) -> &'static str {
        match self {
            FmiType::Float64 => "Float64",
            FmiType::Int32 => "Int32",
            FmiType::UInt64 => "UInt64",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Independent,
    StructuralParameter,
    Parameter,
    Input,
    Output,
}

impl Causality {
    pub fn name(self) -> &'static str {
        match self {
            Causality::Independent => "independent",
            Causality::StructuralParameter => "structuralParameter",
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiVariability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl FmiVariability {
    pub fn name(self) -> &'static str {
        match self {
            FmiVariability::Fixed => "fixed",
            FmiVariability::Tunable => "tunable",
            FmiVariability::Discrete => "discrete",
            FmiVariability::Continuous => "continuous",
        }
    }
}

/// Shape of an array variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dims {
    Scalar,
    /// n_profile
    Profile,
    /// n_face
    Face,
    /// n_profile × n_face, row-major, profile index first
    ProfileFace,
}

/// Scalar output accessor.
pub type OutputGet = fn(&Outputs) -> f64;
/// Array output accessor.
pub type ArrayGet = fn(&Simulation) -> &[f64];

/// What a variable is bound to.
#[derive(Clone, Copy)]
pub enum Binding {
    Time,
    Param(&'static ParamSpec),
    Output(OutputGet),
    Array(ArrayGet),
}

/// One row of the variable table.
#[derive(Clone)]
pub struct Variable {
    pub vr: u32,
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: FmiVariability,
    pub ty: FmiType,
    /// SI unit (FMI spelling), "" = dimensionless.
    pub unit: &'static str,
    /// Display unit, "" = none.
    pub display_unit: &'static str,
    pub dims: Dims,
    pub binding: Binding,
}

impl Variable {
    /// The parameter row, if this variable is a parameter or input.
    pub fn param(&self) -> Option<&'static ParamSpec> {
        match self.binding {
            Binding::Param(s) => Some(s),
            _ => None,
        }
    }
    /// Number of values this variable has for grid sizes (n_profile, n_face).
    pub fn len(&self, n_profile: usize, n_face: usize) -> usize {
        match self.dims {
            Dims::Scalar => 1,
            Dims::Profile => n_profile,
            Dims::Face => n_face,
            Dims::ProfileFace => n_profile * n_face,
        }
    }
    /// Start value of a parameter/input for a configuration.
    pub fn start(&self, p: &Params) -> Option<f64> {
        self.param().map(|s| (s.get)(p))
    }
}

macro_rules! out {
    ($vr:expr, $name:literal, $field:ident, $unit:literal, $disp:literal, $var:ident, $desc:literal) => {
        Variable {
            vr: $vr,
            name: $name,
            description: $desc,
            causality: Causality::Output,
            variability: FmiVariability::$var,
            ty: FmiType::Float64,
            unit: $unit,
            display_unit: $disp,
            dims: Dims::Scalar,
            binding: Binding::Output(|o: &Outputs| o.$field),
        }
    };
}

macro_rules! arr {
    ($vr:expr, $name:literal, $dims:ident, $unit:literal, $disp:literal, $var:ident, $desc:literal, |$s:ident| $e:expr) => {
        Variable {
            vr: $vr,
            name: $name,
            description: $desc,
            causality: Causality::Output,
            variability: FmiVariability::$var,
            ty: FmiType::Float64,
            unit: $unit,
            display_unit: $disp,
            dims: Dims::$dims,
            binding: Binding::Array(|$s: &Simulation| $e),
        }
    };
}

fn scalar_outputs() -> Vec<Variable> {
    let b = VR_OUTPUT_BASE;
    vec![
        out!(
            b,
            "mesh_force",
            mesh_force,
            "N",
            "",
            Continuous,
            "dynamic mesh force along the line of action"
        ),
        out!(
            b + 1,
            "transmission_error",
            transmission_error,
            "m",
            "um",
            Continuous,
            "dynamic transmission error along the line of action"
        ),
        out!(
            b + 2,
            "static_transmission_error",
            static_transmission_error,
            "m",
            "um",
            Continuous,
            "loaded static transmission error (LTCA) at the current mesh position"
        ),
        out!(
            b + 3,
            "mesh_stiffness",
            mesh_stiffness,
            "N/m",
            "N/um",
            Continuous,
            "time-varying mesh stiffness at the current mesh position and load"
        ),
        out!(
            b + 4,
            "mesh_error",
            mesh_error,
            "m",
            "um",
            Continuous,
            "mesh error excitation (modifications, deviations and wear) at the current mesh position"
        ),
        out!(
            b + 5,
            "contact_stress_max",
            contact_stress_max,
            "Pa",
            "MPa",
            Continuous,
            "largest contact stress on the flanks at the current mesh position"
        ),
        out!(
            b + 6,
            "output_speed",
            output_speed,
            "rad/s",
            "rpm",
            Continuous,
            "wheel (output) angular speed"
        ),
        out!(
            b + 7,
            "output_torque",
            output_torque,
            "N.m",
            "",
            Continuous,
            "torque transmitted to the wheel (output) by the mesh force"
        ),
        out!(
            b + 8,
            "pinion.x",
            pinion_x,
            "m",
            "um",
            Continuous,
            "pinion vibration displacement along x"
        ),
        out!(
            b + 9,
            "pinion.y",
            pinion_y,
            "m",
            "um",
            Continuous,
            "pinion vibration displacement along y"
        ),
        out!(
            b + 10,
            "pinion.z",
            pinion_z,
            "m",
            "um",
            Continuous,
            "pinion vibration displacement along z (axial)"
        ),
        out!(
            b + 11,
            "wheel.x",
            wheel_x,
            "m",
            "um",
            Continuous,
            "wheel vibration displacement along x"
        ),
        out!(
            b + 12,
            "wheel.y",
            wheel_y,
            "m",
            "um",
            Continuous,
            "wheel vibration displacement along y"
        ),
        out!(
            b + 13,
            "wheel.z",
            wheel_z,
            "m",
            "um",
            Continuous,
            "wheel vibration displacement along z (axial)"
        ),
        out!(
            b + 14,
            "pinion.wear_depth_max",
            pinion_wear_depth_max,
            "m",
            "um",
            Continuous,
            "largest accumulated wear depth on the pinion flank"
        ),
        out!(
            b + 15,
            "wheel.wear_depth_max",
            wheel_wear_depth_max,
            "m",
            "um",
            Continuous,
            "largest accumulated wear depth on the wheel flank"
        ),
        out!(
            b + 16,
            "wear_cycles",
            wear_cycles,
            "",
            "",
            Continuous,
            "physical pinion revolutions accounted for by the wear model (simulated revolutions x wear.acceleration)"
        ),
        out!(
            b + 17,
            "surface_updates",
            surface_updates,
            "",
            "",
            Discrete,
            "number of tooth surface updates (Eq. 16) so far (drive and coast flanks)"
        ),
        out!(
            b + 18,
            "pinion.coast_wear_depth_max",
            pinion_coast_wear_depth_max,
            "m",
            "um",
            Continuous,
            "largest accumulated wear depth on the pinion coast flank"
        ),
        out!(
            b + 19,
            "wheel.coast_wear_depth_max",
            wheel_coast_wear_depth_max,
            "m",
            "um",
            Continuous,
            "largest accumulated wear depth on the wheel coast flank"
        ),
        out!(
            b + 20,
            "flange_a.tau",
            flange_a_tau,
            "N.m",
            "",
            Continuous,
            "torque the gearbox applies to the component at flange_a (driving: < 0)"
        ),
        out!(
            b + 21,
            "flange_b.tau",
            flange_b_tau,
            "N.m",
            "",
            Continuous,
            "torque the gearbox applies to the component at flange_b (driving: > 0; steady state -i * flange_a.tau)"
        ),
        out!(
            b + 22,
            "flange_a.phi",
            flange_a_phi,
            "rad",
            "",
            Continuous,
            "absolute angle of the input flange (pinion shaft)"
        ),
        out!(
            b + 23,
            "flange_a.w",
            flange_a_w,
            "rad/s",
            "rpm",
            Continuous,
            "angular speed of the input flange (pinion shaft)"
        ),
        out!(
            b + 24,
            "flange_b.phi",
            flange_b_phi,
            "rad",
            "",
            Continuous,
            "absolute angle of the output flange (wheel shaft)"
        ),
        out!(
            b + 25,
            "flange_b.w",
            flange_b_w,
            "rad/s",
            "rpm",
            Continuous,
            "angular speed of the output flange (wheel shaft)"
        ),
        out!(
            b + 26,
            "mesh_power_loss",
            mesh_power_loss,
            "W",
            "",
            Continuous,
            "mesh friction loss power: local coefficient of friction at every LTCA contact point (Schlenk, ISO/TR 14179-2) times normal load times sliding speed"
        ),
        out!(
            b + 27,
            "mesh_efficiency",
            mesh_efficiency,
            "",
            "",
            Continuous,
            "mesh efficiency P_out/P_in (1 without load); the coupled interfaces' torque balance carries it (steady state flange_b.tau = -i eta flange_a.tau)"
        ),
    ]
}

fn array_outputs() -> Vec<Variable> {
    let b = VR_ARRAY_BASE;
    vec![
        arr!(
            b,
            "pinion.wear_depth",
            ProfileFace,
            "m",
            "um",
            Continuous,
            "pinion wear depth map, n_profile x n_face, row-major (profile index first)",
            |s| s.wear_depth(Gear::Pinion)
        ),
        arr!(
            b + 1,
            "wheel.wear_depth",
            ProfileFace,
            "m",
            "um",
            Continuous,
            "wheel wear depth map, n_profile x n_face, row-major (profile index first)",
            |s| s.wear_depth(Gear::Wheel)
        ),
        arr!(
            b + 2,
            "pinion.contact_stress",
            ProfileFace,
            "Pa",
            "MPa",
            Continuous,
            "pinion contact stress map of the latest mesh passage, n_profile x n_face, row-major (profile index first)",
            |s| s.contact_stress(Gear::Pinion)
        ),
        arr!(
            b + 3,
            "wheel.contact_stress",
            ProfileFace,
            "Pa",
            "MPa",
            Continuous,
            "wheel contact stress map of the latest mesh passage, n_profile x n_face, row-major (profile index first)",
            |s| s.contact_stress(Gear::Wheel)
        ),
        arr!(
            b + 4,
            "pinion.profile_roll",
            Profile,
            "m",
            "mm",
            Discrete,
            "roll distance (radius of curvature sqrt(r^2 - r_b^2)) of each pinion profile grid point",
            |s| s.profile_roll(Gear::Pinion)
        ),
        arr!(
            b + 5,
            "wheel.profile_roll",
            Profile,
            "m",
            "mm",
            Discrete,
            "roll distance (radius of curvature sqrt(r^2 - r_b^2)) of each wheel profile grid point",
            |s| s.profile_roll(Gear::Wheel)
        ),
        arr!(
            b + 6,
            "face_position",
            Face,
            "m",
            "mm",
            Discrete,
            "face position of each slice centre across the face width",
            |s| s.face_position()
        ),
        arr!(
            b + 7,
            "pinion.coast_wear_depth",
            ProfileFace,
            "m",
            "um",
            Continuous,
            "pinion coast-flank wear depth map, n_profile x n_face, row-major (profile index first)",
            |s| s.coast_wear_depth(Gear::Pinion)
        ),
        arr!(
            b + 8,
            "wheel.coast_wear_depth",
            ProfileFace,
            "m",
            "um",
            Continuous,
            "wheel coast-flank wear depth map, n_profile x n_face, row-major (profile index first)",
            |s| s.coast_wear_depth(Gear::Wheel)
        ),
    ]
}

/// Which variables an interface has, and their causality (None = not in this interface).
/// Parameters and outputs not named here are in every interface with their default causality.
fn interface_causality(iface: Interface, name: &str, default: Causality) -> Option<Causality> {
    use Causality::*;
    use Interface::*;
    let c = match (iface, name) {
        // the rig's prescribed inputs; in the coupled interfaces the nominal operating point
        // (table load range, bound of the internal step)
        (Rig, "input_speed" | "input_torque") => Input,
        (_, "input_speed" | "input_torque") => Parameter,
        (Rig, "output_speed" | "output_torque") => Output,
        (_, "output_speed" | "output_torque") => return None,
        (Compliant, "flange_a.phi" | "flange_a.w") if default == Input => Input,
        (Mixed | Torque, "flange_a.phi" | "flange_a.w") if default == Output => Output,
        (Mixed | Torque, "flange_a.tau") if default == Input => Input,
        (Compliant, "flange_a.tau") if default == Output => Output,
        (Compliant | Mixed, "flange_b.phi" | "flange_b.w") if default == Input => Input,
        (Compliant | Mixed, "flange_b.tau") if default == Output => Output,
        (Torque, "flange_b.phi" | "flange_b.w") if default == Output => Output,
        (Torque, "flange_b.tau") if default == Input => Input,
        (Compliant, "input_shaft.stiffness" | "input_shaft.damping") => Parameter,
        (Compliant | Mixed, "output_shaft.stiffness" | "output_shaft.damping") => Parameter,
        (Mixed | Torque, "input_inertia") => Parameter,
        (Torque, "output_inertia" | "start_speed") => Parameter,
        (Compliant, "neighbour.input_inertia") => Parameter,
        (Compliant | Mixed, "neighbour.output_inertia") => Parameter,
        (
            _,
            "flange_a.phi"
            | "flange_a.w"
            | "flange_a.tau"
            | "flange_b.phi"
            | "flange_b.w"
            | "flange_b.tau"
            | "input_shaft.stiffness"
            | "input_shaft.damping"
            | "output_shaft.stiffness"
            | "output_shaft.damping"
            | "input_inertia"
            | "output_inertia"
            | "start_speed"
            | "neighbour.input_inertia"
            | "neighbour.output_inertia",
        ) => return None,
        _ => default,
    };
    Some(c)
}

/// Description of a variable in an interface (the coupled interfaces use input_speed and
/// input_torque as the nominal operating point).
fn interface_description(iface: Interface, name: &str, default: &'static str) -> &'static str {
    match (iface, name) {
        (Interface::Rig, _) => default,
        (_, "input_speed") => {
            "nominal pinion speed: the internal step is T_mesh/steps_per_mesh at this speed or shorter (at higher actual speeds)"
        }
        (_, "input_torque") => {
            "nominal pinion torque: sets the load range of the LTCA tables (load_max_factor x its mesh force)"
        }
        // the mixed interface's flange_a.tau is the driving torque on the gearbox (input)
        (Interface::Mixed, "flange_b.tau") => {
            "torque the gearbox applies to the component at flange_b (driving: > 0; steady state i * flange_a.tau, flange_a.tau being the driving torque input)"
        }
        _ => default,
    }
}

/// Marks a value reference without a variable in [`VarTable`]'s index.
const NO_VARIABLE: u32 = u32::MAX;

/// The complete variable table with value-reference lookup.
pub struct VarTable {
    iface: Interface,
    vars: Vec<Variable>,
    /// Position in `vars` of each value reference (they are dense, below a few thousand);
    /// `NO_VARIABLE` where none.
    by_vr: Vec<u32>,
    by_name: HashMap<&'static str, usize>,
}

impl Default for VarTable {
    fn default() -> Self {
        VarTable::new()
    }
}

impl VarTable {
    /// The rig interface's table (today's HelicalGearWear.fmu).
    pub fn new() -> VarTable {
        VarTable::for_interface(Interface::Rig)
    }

    /// The variable table of one interface: the same rows, filtered, with the interface's
    /// causalities (see `interface_causality`). Value references are the same in every interface
    /// where a variable exists with the same causality kind (parameter/input vs output).
    pub fn for_interface(iface: Interface) -> VarTable {
        let mut vars = vec![Variable {
            vr: VR_TIME,
            name: "time",
            description: "simulation time",
            causality: Causality::Independent,
            variability: FmiVariability::Continuous,
            ty: FmiType::Float64,
            unit: "s",
            display_unit: "",
            dims: Dims::Scalar,
            binding: Binding::Time,
        }];
        for (i, spec) in params_table().enumerate() {
            let (causality, variability) = match spec.variability {
                PVar::Fixed => (Causality::Parameter, FmiVariability::Fixed),
                PVar::Tunable => (Causality::Parameter, FmiVariability::Tunable),
                PVar::Structural => (Causality::StructuralParameter, FmiVariability::Fixed),
                PVar::Input => (Causality::Input, FmiVariability::Continuous),
            };
            let Some(c) = interface_causality(iface, spec.name, causality) else {
                continue;
            };
            let (causality, variability) = if c == causality {
                (causality, variability)
            } else {
                (c, FmiVariability::Fixed)
            };
            let ty = match (spec.variability, spec.kind) {
                (PVar::Structural, _) => FmiType::UInt64,
                (_, ParamKind::Integer) => FmiType::Int32,
                (_, ParamKind::Real) => FmiType::Float64,
            };
            vars.push(Variable {
                vr: VR_PARAM_BASE + i as u32,
                name: spec.name,
                description: interface_description(iface, spec.name, spec.description),
                causality,
                variability,
                ty,
                unit: spec.unit,
                display_unit: spec.display_unit,
                dims: Dims::Scalar,
                binding: Binding::Param(spec),
            });
        }
        vars.extend(
            scalar_outputs()
                .into_iter()
                .chain(array_outputs())
                .filter(|v| interface_causality(iface, v.name, v.causality).is_some())
                .map(|mut v| {
                    v.description = interface_description(iface, v.name, v.description);
                    v
                }),
        );
        let top = vars.iter().map(|v| v.vr as usize + 1).max().unwrap_or(0);
        let mut by_vr = vec![NO_VARIABLE; top];
        for (i, v) in vars.iter().enumerate() {
            by_vr[v.vr as usize] = i as u32;
        }
        let by_name = vars.iter().enumerate().map(|(i, v)| (v.name, i)).collect();
        VarTable {
            iface,
            vars,
            by_vr,
            by_name,
        }
    }

    /// The interface this table describes.
    pub fn interface(&self) -> Interface {
        self.iface
    }

    /// Direct feedthrough of an output (FMI `<Output dependencies>`): the inputs it depends on
    /// directly and the kind (`constant`: linear with constant coefficients). Outputs computed
    /// from the state only have none.
    pub fn output_dependencies(&self, name: &str) -> Vec<&'static str> {
        match (self.iface, name) {
            (Interface::Rig, "output_speed") => vec!["input_speed"],
            (Interface::Rig, "output_torque") => vec!["input_torque"],
            (Interface::Compliant, "flange_a.tau") => vec!["flange_a.phi", "flange_a.w"],
            (Interface::Compliant | Interface::Mixed, "flange_b.tau") => {
                vec!["flange_b.phi", "flange_b.w"]
            }
            _ => vec![],
        }
    }

    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }
    pub fn by_vr(&self, vr: u32) -> Option<&Variable> {
        self.index_of_vr(vr).map(|i| &self.vars[i])
    }
    /// Position of a value reference in [`VarTable::variables`].
    #[inline]
    pub fn index_of_vr(&self, vr: u32) -> Option<usize> {
        match self.by_vr.get(vr as usize) {
            Some(&i) if i != NO_VARIABLE => Some(i as usize),
            _ => None,
        }
    }
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.by_name.get(name).map(|&i| &self.vars[i])
    }
    /// Value reference of a named variable (panics if unknown: for tests and the XML).
    pub fn vr(&self, name: &str) -> u32 {
        self.by_name(name)
            .unwrap_or_else(|| panic!("no FMU variable `{name}`"))
            .vr
    }

    /// Instantiation token: a hash of the variable table (everything that defines the interface)
    /// and of the configuration (the bundled parameter file).
    pub fn instantiation_token(&self, params: &Params) -> String {
        let mut h = Sha256::new();
        h.update(b"gearwear-fmu-interface-v1\n");
        if self.iface != Interface::Rig {
            h.update(format!("interface {}\n", self.iface.name()).as_bytes());
        }
        for v in &self.vars {
            h.update(
                format!(
                    "{}|{}|{}|{}|{}|{}|{}|{:?}|{}\n",
                    v.vr,
                    v.name,
                    v.causality.name(),
                    v.variability.name(),
                    v.ty.name(),
                    v.unit,
                    v.display_unit,
                    v.dims,
                    v.description
                )
                .as_bytes(),
            );
        }
        h.update(b"configuration\n");
        h.update(params.to_toml_string().as_bytes());
        let d = h.finalize();
        guid_string(&d)
    }
}

/// A SHA-256 digest as a GUID-shaped string `{8-4-4-4-12}` (its first 16 bytes, hex).
pub fn guid_string(digest: &[u8]) -> String {
    let hex: String = digest.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// Format an f64 so that it parses back to the identical value (shortest round-trip form).
pub fn fmt_f64(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || (1e-4..1e7).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// Base-unit exponents (kg, m, s, rad) of the SI units used by the table.
pub fn base_units(unit: &str) -> Option<&'static [(&'static str, i32)]> {
    Some(match unit {
        "s" => &[("s", 1)],
        "m" => &[("m", 1)],
        "rad" => &[("rad", 1)],
        "rad/s" => &[("rad", 1), ("s", -1)],
        "N" => &[("kg", 1), ("m", 1), ("s", -2)],
        "N.m" => &[("kg", 1), ("m", 2), ("s", -2)],
        "Pa" => &[("kg", 1), ("m", -1), ("s", -2)],
        "1/Pa" => &[("kg", -1), ("m", 1), ("s", 2)],
        "Pa.s" => &[("kg", 1), ("m", -1), ("s", -1)],
        "kg" => &[("kg", 1)],
        "kg.m2" => &[("kg", 1), ("m", 2)],
        "N/m" => &[("kg", 1), ("s", -2)],
        "m2/N" => &[("kg", -1), ("m", 1), ("s", 2)],
        "kg/m3" => &[("kg", 1), ("m", -3)],
        "m2/s" => &[("m", 2), ("s", -1)],
        "K" => &[("K", 1)],
        "W" => &[("kg", 1), ("m", 2), ("s", -3)],
        "N.m/rad" => &[("kg", 1), ("m", 2), ("s", -2), ("rad", -1)],
        "N.m.s/rad" => &[("kg", 1), ("m", 2), ("s", -1), ("rad", -1)],
        _ => return None,
    })
}

/// Display unit factor: display value = factor · SI value.
pub fn display_factor(display: &str) -> Option<f64> {
    Some(match display {
        "mm" => 1e3,
        "um" => 1e6,
        "deg" => 180.0 / std::f64::consts::PI,
        "rpm" => 30.0 / std::f64::consts::PI,
        "MPa" => 1e-6,
        "GPa" => 1e-9,
        "N/um" => 1e-6,
        "kN.m" => 1e-3,
        "1/GPa" => 1e9,
        "mPa.s" => 1e3,
        "mm2/s" => 1e6,
        "degC" => 1.0,
        _ => return None,
    })
}

/// Display unit offset: display value = factor · SI value + offset (FMI `DisplayUnit` offset;
/// 0 for every unit but °C).
pub fn display_offset(display: &str) -> f64 {
    match display {
        "degC" => -273.15,
        _ => 0.0,
    }
}

/// One value an FMI call reads or writes: variable `index` of the [`VarTable`] and, for a single
/// element of an array (FMI 2 scalar variables), its flat row-major index.
#[derive(Clone, Copy, Debug)]
pub struct ValueRef {
    pub index: usize,
    pub element: Option<usize>,
}

/// The error for a value reference used with the wrong type's get/set function.
pub fn wrong_type(name: &str, vr: u32, is: &str, wanted: &str) -> String {
    format!("variable `{name}` (value reference {vr}) is of type {is}, not {wanted}")
}

/// Which FMI version an FMU is exported for (both from the same cdylib).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FmiVersion {
    #[default]
    V3,
    V2,
}

impl FmiVersion {
    pub fn label(self) -> &'static str {
        match self {
            FmiVersion::V3 => "FMI 3.0",
            FmiVersion::V2 => "FMI 2.0",
        }
    }
}
