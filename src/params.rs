//! One parameter namespace for everything: TOML files, `--set name=value`, FMU variables.
//!
//! Every numeric parameter has an entry in [`PARAMS`]: its dotted name, SI unit, display unit,
//! allowed range and accessors. The table is the single source of truth used by the config loader,
//! the CLI, validation and the FMU's variable table.
//!
//! Unit rule (one rule, everywhere): a value is a plain number in SI units (m, rad, N m, rad/s, Pa),
//! or a string `"<number> <unit>"` with a unit of the same dimension, e.g. `"15 deg"`, `"5 mm"`,
//! `"20 um"`, `"1000 rpm"`, `"210 GPa"`. Angles are radians unless a unit string says otherwise.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;

/// A parameter that failed validation: names the parameter, its value and why.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    pub name: String,
    pub value: String,
    pub reason: String,
}

impl ParamError {
    pub fn new(name: &str, value: impl fmt::Display, reason: impl Into<String>) -> Self {
        ParamError {
            name: name.to_string(),
            value: value.to_string(),
            reason: reason.into(),
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "invalid parameter `{}` = {}: {}",
            self.name, self.value, self.reason
        )
    }
}

impl std::error::Error for ParamError {}

/// Per-gear parameters (`pinion.*`, `wheel.*`). The pinion is the driving gear.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct GearParams {
    /// Number of teeth z.
    pub teeth: u32,
    /// Profile shift coefficient x (ISO 21771).
    pub profile_shift: f64,
    /// Tip diameter d_a [m]; 0 = ISO 21771 value with tip alteration k·m_n.
    pub tip_diameter: f64,
    /// Bore (rim inner) diameter [m] for the Sainsot fillet-foundation term; 0 = 0.5·root diameter.
    pub bore_diameter: f64,
    /// RMS roughness R_q [m] (Eq. 14).
    pub roughness_rq: f64,
    /// Tip relief amount at the tip [m].
    pub tip_relief_amount: f64,
    /// Tip relief roll length measured from the tip along the line of action [m].
    pub tip_relief_length: f64,
    /// Tip relief curve exponent (1 = linear, 2 = parabolic).
    pub tip_relief_exponent: f64,
    /// Lead crown amount at the face ends [m] (parabolic across the face).
    pub lead_crown: f64,
    /// Bias modification amount at the mesh-in/mesh-out corners [m].
    pub bias_amount: f64,
    /// Tip edge rounding radius [m] (circular arc tangent to the involute and the tip circle in the
    /// transverse plane); 0 = sharp tip edge (no contact off the line of action).
    #[serde(default)]
    pub tip_edge_radius: f64,
    /// Face-end edge chamfer (45°) width [m] at both face ends; 0 = sharp face ends.
    #[serde(default)]
    pub face_edge_chamfer: f64,
    /// Helix slope deviation f_Hβ [m] (ISO 1328-1): a linear lead deviation over the face width,
    /// measured in the plane of action (transverse, tangent to the base circle); positive opens the
    /// clearance toward the face end z = b. 0 = ideal lead.
    #[serde(default)]
    pub helix_slope_deviation: f64,
    /// Mass [kg]; 0 = steel disc of the reference diameter and face width.
    pub mass: f64,
    /// Polar moment of inertia [kg m²]; 0 = disc value m r²/2.
    pub inertia: f64,
    /// Support (bearing) stiffness along x, y, z [N/m].
    pub support_stiffness_x: f64,
    pub support_stiffness_y: f64,
    pub support_stiffness_z: f64,
    /// Optional measured deviation map (CSV: roll_distance_m, face_position_m, deviation_m).
    /// TOML/CLI only; not an FMU variable.
    #[serde(default)]
    pub deviation_file: Option<String>,
}

/// Lubricant (`lubricant.*`).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct LubricantParams {
    /// Pressure-viscosity coefficient α₀ [1/Pa] (Eq. 15).
    pub pressure_viscosity: f64,
    /// Dynamic viscosity η₀ [Pa s] (Eq. 15) at `reference_temperature`; 0 = from the viscosity
    /// line (ISO VG grade or the two reference viscosities) alone.
    pub dynamic_viscosity: f64,
    /// Temperature [K] at which `dynamic_viscosity` and `pressure_viscosity` hold.
    #[serde(default = "default_reference_temperature")]
    pub reference_temperature: f64,
    /// ISO VG grade (ISO 3448); 0 = the two reference viscosities below.
    #[serde(default = "default_viscosity_grade")]
    pub viscosity_grade: f64,
    /// Kinematic viscosities at 40 °C and 100 °C [m²/s] (ASTM D341 line); 0 = from the grade.
    #[serde(default)]
    pub viscosity_40: f64,
    #[serde(default)]
    pub viscosity_100: f64,
    /// Density at 15 °C [kg/m³].
    #[serde(default = "default_oil_density")]
    pub density: f64,
    /// Exponent t of α(T) = α_ref·(η(T)/η_ref)^t.
    #[serde(default = "default_alpha_exponent")]
    pub pressure_viscosity_exponent: f64,
}

fn default_alpha_exponent() -> f64 {
    0.1348
}

/// Temperature of the paper's η₀ = 6.5 mPa s for the default ISO VG 46 mineral oil (docs/model.md).
pub const DEFAULT_REFERENCE_TEMPERATURE: f64 = 367.15;
fn default_reference_temperature() -> f64 {
    DEFAULT_REFERENCE_TEMPERATURE
}
fn default_viscosity_grade() -> f64 {
    46.0
}
fn default_oil_density() -> f64 {
    880.0
}

/// Mesh friction (`friction.*`, [`crate::friction`]).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct FrictionParams {
    /// Constant coefficient of friction; 0 = local coefficient after Schlenk (ISO/TR 14179-2).
    pub coefficient: f64,
    /// Lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil); 0 = lossless mesh.
    pub lubricant_factor: f64,
    /// 1 = the rig's output_torque carries the loss (i·η·T); 0 = lossless output_torque.
    pub rig_torque_loss: u32,
}

impl Default for FrictionParams {
    fn default() -> Self {
        FrictionParams {
            coefficient: 0.0,
            lubricant_factor: 1.0,
            rig_torque_loss: 0,
        }
    }
}

fn default_oil_temperature() -> f64 {
    DEFAULT_REFERENCE_TEMPERATURE
}
fn default_misalignment_tolerance() -> f64 {
    0.5e-6
}

/// Wear model (`wear.*`).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct WearParams {
    /// Boundary-lubrication wear coefficient k₀ [m²/N] (Eq. 13).
    pub boundary_coefficient: f64,
    /// Physical pinion revolutions represented by one simulated revolution.
    pub acceleration: f64,
    /// Wear depth accumulated between surface updates [m] (Eq. 16, paper: 1 µm).
    pub update_threshold: f64,
    /// 0 = wear accumulation off, 1 = on.
    pub enabled: u32,
    /// Mesh periods between the step at which the wear reaches the update threshold and the step
    /// from which the updated surfaces and LTCA tables apply (0 = that same step, the tables
    /// built on the step path). See docs/surface_updates.md.
    #[serde(default)]
    pub update_lag: u32,
    /// Mesh cycles per booked mesh cycle m: the wear of one mesh cycle in m is booked with
    /// weight m ([`crate::wear::sampled_cycle`]), the others are not booked (1 = every cycle,
    /// the paper's method). See docs/surface_updates.md, "Wear sampling".
    #[serde(default = "default_sample_interval")]
    pub sample_interval: u32,
}

fn default_sample_interval() -> u32 {
    1
}

fn default_threads() -> u32 {
    1
}

/// All parameters of a gear pair simulation. SI units throughout.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Params {
    pub normal_module: f64,
    pub transverse_pressure_angle: f64,
    pub helix_angle: f64,
    pub face_width: f64,
    /// Working centre distance [m]; 0 = zero-backlash value from the profile shifts.
    pub centre_distance: f64,
    pub addendum_coefficient: f64,
    pub bottom_clearance_coefficient: f64,
    pub young_modulus: f64,
    pub poisson_ratio: f64,
    pub density: f64,
    /// Input (pinion) torque [N m]; also the FMU input's start value.
    pub input_torque: f64,
    /// Input (pinion) speed [rad/s]; also the FMU input's start value.
    pub input_speed: f64,
    /// Installation angle ψ [rad] (Eq. 6).
    pub installation_angle: f64,
    /// Mesh damping ratio ζ: c_m = 2ζ·sqrt(k̄_m·m_e).
    pub mesh_damping_ratio: f64,
    /// Support damping ratio per direction: c = 2ζ·sqrt(k·m).
    pub support_damping_ratio: f64,
    /// Decay length of the Pasternak slice coupling [m]; 0 = automatic (FE calibration, see
    /// `compliance::slice_coupling`); an explicit value is a uniform layer (the former model).
    pub slice_coupling_length: f64,
    /// Mesh misalignment f_ma [m] (ISO 6336-1): the separation of the mating flanks across the face
    /// width from shaft and housing deviations, in the plane of action; positive opens the clearance
    /// toward the face end z = b. 0 = aligned.
    #[serde(default)]
    pub mesh_misalignment: f64,
    /// Factor on the potential-energy tooth compliance (bending + shear + axial) of the slice
    /// model; 0 = automatic: the level of the gear-body FE (`compliance::FE_LEVEL_TOOTH`,
    /// docs/calibration.md); 1 = the uncalibrated potential-energy level.
    #[serde(default)]
    pub tooth_compliance_factor: f64,
    /// Factor on the fillet-foundation compliance (Sainsot et al. 2004) of the slice model;
    /// 0 = automatic: the level of the gear-body FE (`compliance::FE_LEVEL_FOUNDATION`);
    /// 1 = the uncalibrated Sainsot level.
    #[serde(default)]
    pub foundation_compliance_factor: f64,
    /// ISO 6336-1 correction factor C_M (theoretical → measured single stiffness of real gears):
    /// the tooth compliances are divided by it. 1 (the default) = off; ISO 6336-1 uses 0.8 for
    /// solid disc gears. Off by default because the model carries the system compliance the factor
    /// stands for in its shafts and supports.
    #[serde(default = "one")]
    pub real_gear_factor: f64,
    /// Run-time part of the mesh misalignment [m] (FMU input), added to `mesh_misalignment`.
    #[serde(default)]
    pub mesh_misalignment_input: f64,
    /// Change of the total misalignment [m] that triggers a new LTCA solve.
    #[serde(default = "default_misalignment_tolerance")]
    pub mesh_misalignment_tolerance: f64,
    /// Oil (inlet/bulk) temperature [K] (FMU input): the viscosity and the film follow it.
    #[serde(default = "default_oil_temperature")]
    pub oil_temperature: f64,
    /// Mesh friction.
    #[serde(default)]
    pub friction: FrictionParams,
    pub pinion: GearParams,
    pub wheel: GearParams,
    pub lubricant: LubricantParams,
    pub wear: WearParams,
    /// Flank grid points along the profile.
    pub n_profile: u32,
    /// Slices across the face width (LTCA slices and flank grid columns).
    pub n_face: u32,
    /// LTCA engagement positions per mesh cycle.
    pub mesh_positions: u32,
    /// Newmark steps per mesh period.
    pub steps_per_mesh: u32,
    /// Load levels of the LTCA tables (interpolation in load).
    pub load_levels: u32,
    /// Highest tabulated mesh force as a multiple of the nominal static mesh force.
    pub load_max_factor: f64,
    /// Drivetrain coupling parameters (`crate::drivetrain`).
    #[serde(default)]
    pub drive: DriveParams,
    /// 1 = worker threads build the LTCA tables, 0 = none (same results).
    #[serde(default = "default_threads")]
    pub threads: u32,
    /// Which flanks these parameters describe (set by `drivetrain::coast_params`; not a table
    /// parameter): the acute and obtuse face-end corners of a helical flank swap between the two.
    /// Serialized with the FMU state (a restored coast flank stays a coast flank).
    #[serde(default)]
    pub flank: Flank,
}

/// Drive or coast flank of the teeth.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Flank {
    #[default]
    Drive,
    Coast,
}

/// Drivetrain coupling: backlash, shafts, attached inertia, flange start values, coast-flank
/// modifications (see `crate::drivetrain`).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct DriveParams {
    /// Normal backlash along the line of action [m]; 0 = automatic (`drivetrain::default_backlash`).
    pub backlash: f64,
    /// Torsional stiffness [N m/rad] / damping [N m s/rad] of the input and output shafts;
    /// 0 = automatic (`drivetrain::shaft_stiffness`, `drivetrain::shaft_damping`).
    pub input_shaft_stiffness: f64,
    pub input_shaft_damping: f64,
    pub output_shaft_stiffness: f64,
    pub output_shaft_damping: f64,
    /// Inertia attached to the pinion shaft in the `mixed` interface [kg m²].
    pub input_inertia: f64,
    /// Start values of the flange inputs.
    pub flange_a_phi: f64,
    pub flange_a_w: f64,
    pub flange_a_tau: f64,
    pub flange_b_phi: f64,
    pub flange_b_w: f64,
    /// Inertia attached to the wheel shaft in the `torque` interface [kg m²].
    #[serde(default)]
    pub output_inertia: f64,
    /// Start value of the torque input at flange_b (`torque` interface) [N m].
    #[serde(default)]
    pub flange_b_tau: f64,
    /// Inertias of the neighbours the master connects at flange_a / flange_b [kg m²]
    /// (0 = not given): the stable communication step of the coupled interfaces is checked
    /// against them (`crate::drivetrain::stable_step`).
    #[serde(default)]
    pub neighbour_input_inertia: f64,
    #[serde(default)]
    pub neighbour_output_inertia: f64,
    /// Pinion speed at the start of the `torque` interface [rad/s] (its flange speeds are outputs).
    #[serde(default)]
    pub start_speed: f64,
    /// Coast-flank modifications per gear; −1 = as the drive flank.
    pub pinion_coast: CoastMods,
    pub wheel_coast: CoastMods,
}

/// Coast-flank modifications of one gear (−1 = the drive flank's value).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CoastMods {
    pub tip_relief_amount: f64,
    pub tip_relief_length: f64,
    pub lead_crown: f64,
    pub bias_amount: f64,
}

/// Sentinel of the `*.coast_*` parameters: use the drive flank's value.
pub const AS_DRIVE_FLANK: f64 = -1.0;

impl Default for CoastMods {
    fn default() -> Self {
        CoastMods {
            tip_relief_amount: AS_DRIVE_FLANK,
            tip_relief_length: AS_DRIVE_FLANK,
            lead_crown: AS_DRIVE_FLANK,
            bias_amount: AS_DRIVE_FLANK,
        }
    }
}

impl Default for DriveParams {
    fn default() -> Self {
        DriveParams {
            backlash: 0.0,
            input_shaft_stiffness: 0.0,
            input_shaft_damping: 0.0,
            output_shaft_stiffness: 0.0,
            output_shaft_damping: 0.0,
            input_inertia: 0.0,
            flange_a_phi: 0.0,
            flange_a_w: 0.0,
            flange_a_tau: 0.0,
            flange_b_phi: 0.0,
            flange_b_w: 0.0,
            output_inertia: 0.0,
            flange_b_tau: 0.0,
            neighbour_input_inertia: 0.0,
            neighbour_output_inertia: 0.0,
            start_speed: 0.0,
            pinion_coast: CoastMods::default(),
            wheel_coast: CoastMods::default(),
        }
    }
}

/// Scalar type of a parameter in the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamKind {
    Real,
    Integer,
}

/// How an FMU may treat a parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialization (changes geometry or tables).
    Fixed,
    /// May change between steps.
    Tunable,
    /// Structural: changes array sizes (n_profile, n_face).
    Structural,
    /// Start value of an FMU input (input_speed, input_torque).
    Input,
}

/// A TOML syntax error as "TOML syntax error at line L, column C: message (near `excerpt`)", with
/// at most 60 characters of the input quoted (the parser's own message echoes the whole line).
pub fn toml_error(e: &toml::de::Error, text: &str) -> String {
    let Some(span) = e.span() else {
        return format!("TOML syntax error: {}", e.message().trim());
    };
    let start = span.start.min(text.len());
    let before = &text.as_bytes()[..start];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let col = start
        - before
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |i| i + 1)
        + 1;
    let excerpt: String = text[text.floor_char_boundary(start)..]
        .chars()
        .take_while(|&c| c != '\n')
        .take(60)
        .collect();
    format!(
        "TOML syntax error at line {line}, column {col}: {} (near `{excerpt}`)",
        e.message().trim()
    )
}

/// One row of the parameter table.
pub struct ParamSpec {
    pub name: &'static str,
    /// SI unit, FMI-style spelling ("m", "rad", "N.m", "rad/s", "Pa", "1/Pa", "Pa.s", "kg", "kg.m2",
    /// "N/m", "m2/N", "kg/m3", "" for dimensionless).
    pub unit: &'static str,
    /// Display unit for humans ("mm", "um", "deg", "rpm", "GPa"), or "" if none.
    pub display_unit: &'static str,
    pub description: &'static str,
    pub kind: ParamKind,
    pub variability: Variability,
    /// Allowed range, inclusive.
    pub min: f64,
    pub max: f64,
    /// If true, the value 0 is also allowed and means "automatic".
    pub zero_is_auto: bool,
    pub get: fn(&Params) -> f64,
    pub set: fn(&mut Params, f64),
}

impl ParamSpec {
    /// Check one value against this row's range and kind.
    pub fn check(&self, v: f64) -> Result<(), ParamError> {
        if !v.is_finite() {
            return Err(ParamError::new(self.name, v, "must be a finite number"));
        }
        if self.zero_is_auto && v == 0.0 {
            return Ok(());
        }
        if self.kind == ParamKind::Integer && v.fract() != 0.0 {
            return Err(ParamError::new(self.name, v, "must be an integer"));
        }
        // Rounding slack: a bound given in display units (e.g. "44.9 deg") converts to SI with a
        // different rounding than the table's `44.9 * PI / 180.0`; accept it.
        let slack = 1e-12 * self.min.abs().max(self.max.abs());
        if v < self.min - slack || v > self.max + slack {
            let auto = if self.zero_is_auto {
                " (or 0 = automatic)"
            } else {
                ""
            };
            return Err(ParamError::new(
                self.name,
                v,
                format!(
                    "must be in [{}, {}] {}{}",
                    self.min, self.max, self.unit, auto
                ),
            ));
        }
        Ok(())
    }
}

macro_rules! p {
    ($name:expr, $unit:literal, $disp:literal, $kind:ident, $var:ident, $min:expr, $max:expr, $auto:expr, $desc:literal, |$p:ident| $field:expr) => {
        ParamSpec {
            name: $name,
            unit: $unit,
            display_unit: $disp,
            description: $desc,
            kind: ParamKind::$kind,
            variability: Variability::$var,
            min: $min,
            max: $max,
            zero_is_auto: $auto,
            get: |$p: &Params| p!(@get $kind, $field),
            set: |$p: &mut Params, v: f64| p!(@set $kind, $field, v),
        }
    };
    (@get Real, $field:expr) => { $field };
    (@get Integer, $field:expr) => { $field as f64 };
    (@set Real, $field:expr, $v:ident) => { $field = $v };
    (@set Integer, $field:expr, $v:ident) => { $field = $v as u32 };
}

macro_rules! gear_params {
    ($g:ident, $gs:literal) => {
        [
            p!(concat!($gs, ".teeth"), "", "", Integer, Fixed, 6.0, 400.0, false, "number of teeth", |p| p.$g.teeth),
            p!(concat!($gs, ".profile_shift"), "", "", Real, Fixed, -1.5, 1.5, false, "profile shift coefficient x (ISO 21771)", |p| p.$g.profile_shift),
            p!(concat!($gs, ".tip_diameter"), "m", "mm", Real, Fixed, 1e-3, 10.0, true, "tip diameter (0 = ISO 21771 with tip alteration)", |p| p.$g.tip_diameter),
            p!(concat!($gs, ".bore_diameter"), "m", "mm", Real, Fixed, 1e-4, 10.0, true, "bore (rim inner) diameter for the fillet-foundation term (0 = half the root diameter)", |p| p.$g.bore_diameter),
            p!(concat!($gs, ".roughness_rq"), "m", "um", Real, Fixed, 1e-9, 1e-5, false, "RMS surface roughness Rq (Eq. 14)", |p| p.$g.roughness_rq),
            p!(concat!($gs, ".tip_relief_amount"), "m", "um", Real, Fixed, 0.0, 5e-4, false, "tip relief amount at the tip", |p| p.$g.tip_relief_amount),
            p!(concat!($gs, ".tip_relief_length"), "m", "mm", Real, Fixed, 0.0, 0.5, false, "tip relief roll length from the tip along the line of action", |p| p.$g.tip_relief_length),
            p!(concat!($gs, ".tip_relief_exponent"), "", "", Real, Fixed, 1.0, 4.0, false, "tip relief curve exponent (1 linear, 2 parabolic)", |p| p.$g.tip_relief_exponent),
            p!(concat!($gs, ".lead_crown"), "m", "um", Real, Fixed, 0.0, 5e-4, false, "lead crown amount at the face ends (parabolic)", |p| p.$g.lead_crown),
            p!(concat!($gs, ".bias_amount"), "m", "um", Real, Fixed, 0.0, 5e-4, false, "bias modification amount at the mesh-in/mesh-out corners (parabolic along the contact-line normal)", |p| p.$g.bias_amount),
            p!(concat!($gs, ".mass"), "kg", "", Real, Fixed, 1e-3, 1e5, true, "mass (0 = steel disc of reference diameter x face width)", |p| p.$g.mass),
            p!(concat!($gs, ".inertia"), "kg.m2", "", Real, Fixed, 1e-9, 1e5, true, "polar moment of inertia (0 = disc m r^2/2)", |p| p.$g.inertia),
            p!(concat!($gs, ".support_stiffness_x"), "N/m", "", Real, Fixed, 1e5, 1e13, false, "support stiffness along x", |p| p.$g.support_stiffness_x),
            p!(concat!($gs, ".support_stiffness_y"), "N/m", "", Real, Fixed, 1e5, 1e13, false, "support stiffness along y", |p| p.$g.support_stiffness_y),
            p!(concat!($gs, ".support_stiffness_z"), "N/m", "", Real, Fixed, 1e5, 1e13, false, "support stiffness along z (axial)", |p| p.$g.support_stiffness_z),
        ]
    };
}

const PI: f64 = std::f64::consts::PI;

const TOP_PARAMS: [ParamSpec; 28] = [
    p!(
        "normal_module",
        "m",
        "mm",
        Real,
        Fixed,
        1e-4,
        0.1,
        false,
        "normal module m_n",
        |p| p.normal_module
    ),
    p!(
        "transverse_pressure_angle",
        "rad",
        "deg",
        Real,
        Fixed,
        10.0 * PI / 180.0,
        35.0 * PI / 180.0,
        false,
        "transverse pressure angle alpha_t at the reference circle",
        |p| p.transverse_pressure_angle
    ),
    p!(
        "helix_angle",
        "rad",
        "deg",
        Real,
        Fixed,
        -44.9 * PI / 180.0,
        44.9 * PI / 180.0,
        false,
        "reference helix angle beta (0 = spur; > 0 right hand, < 0 left hand: mirrors the face coordinate and the axial force)",
        |p| p.helix_angle
    ),
    p!(
        "face_width",
        "m",
        "mm",
        Real,
        Fixed,
        1e-3,
        2.0,
        false,
        "face width b",
        |p| p.face_width
    ),
    p!(
        "centre_distance",
        "m",
        "mm",
        Real,
        Fixed,
        1e-3,
        20.0,
        true,
        "working centre distance (0 = zero-backlash value from the profile shifts)",
        |p| p.centre_distance
    ),
    p!(
        "addendum_coefficient",
        "",
        "",
        Real,
        Fixed,
        0.5,
        1.5,
        false,
        "addendum coefficient h_a*",
        |p| p.addendum_coefficient
    ),
    p!(
        "bottom_clearance_coefficient",
        "",
        "",
        Real,
        Fixed,
        0.1,
        0.5,
        false,
        "bottom clearance coefficient c*",
        |p| p.bottom_clearance_coefficient
    ),
    p!(
        "young_modulus",
        "Pa",
        "GPa",
        Real,
        Fixed,
        1e9,
        1e12,
        false,
        "Young's modulus of both gears",
        |p| p.young_modulus
    ),
    p!(
        "poisson_ratio",
        "",
        "",
        Real,
        Fixed,
        0.0,
        0.49,
        false,
        "Poisson's ratio of both gears",
        |p| p.poisson_ratio
    ),
    p!(
        "density",
        "kg/m3",
        "",
        Real,
        Fixed,
        100.0,
        30000.0,
        false,
        "density of the gear blanks",
        |p| p.density
    ),
    p!(
        "input_torque",
        "N.m",
        "",
        Real,
        Input,
        -1e7,
        1e7,
        false,
        "input (pinion) torque (< 0: reversed torque, the coast flanks carry the load; its absolute value (>= 1e-3 at initialization) sets the LTCA load range)",
        |p| p.input_torque
    ),
    p!(
        "input_speed",
        "rad/s",
        "rpm",
        Real,
        Input,
        1e-3,
        5000.0,
        false,
        "input (pinion) speed",
        |p| p.input_speed
    ),
    p!(
        "installation_angle",
        "rad",
        "deg",
        Real,
        Fixed,
        -2.0 * PI,
        2.0 * PI,
        false,
        "installation angle psi (Eq. 6)",
        |p| p.installation_angle
    ),
    p!(
        "mesh_damping_ratio",
        "",
        "",
        Real,
        Tunable,
        0.0,
        0.5,
        false,
        "mesh damping ratio zeta: c_m = 2 zeta sqrt(k_m m_e)",
        |p| p.mesh_damping_ratio
    ),
    p!(
        "support_damping_ratio",
        "",
        "",
        Real,
        Tunable,
        0.0,
        0.5,
        false,
        "support damping ratio per direction: c = 2 zeta sqrt(k m)",
        |p| p.support_damping_ratio
    ),
    p!(
        "slice_coupling_length",
        "m",
        "mm",
        Real,
        Fixed,
        1e-5,
        1.0,
        true,
        "decay length of the Pasternak coupling between slices (0 = automatic: FE-calibrated plate-strip coupling, shear + bending with the helical face-end compliance, fitted in the whole depth, tooth thickness and helix angle, docs/calibration.md)",
        |p| p.slice_coupling_length
    ),
    p!(
        "lubricant.pressure_viscosity",
        "1/Pa",
        "",
        Real,
        Fixed,
        1e-10,
        1e-6,
        false,
        "pressure-viscosity coefficient alpha_0 (Eq. 15) at lubricant.reference_temperature",
        |p| p.lubricant.pressure_viscosity
    ),
    p!(
        "lubricant.dynamic_viscosity",
        "Pa.s",
        "",
        Real,
        Fixed,
        1e-5,
        10.0,
        true,
        "dynamic viscosity eta_0 (Eq. 15) at lubricant.reference_temperature (0 = from the viscosity line of lubricant.viscosity_grade or _40/_100 alone)",
        |p| p.lubricant.dynamic_viscosity
    ),
    p!(
        "wear.boundary_coefficient",
        "m2/N",
        "",
        Real,
        Tunable,
        0.0,
        1e-12,
        false,
        "boundary-lubrication wear coefficient k_0 (Eq. 13)",
        |p| p.wear.boundary_coefficient
    ),
    p!(
        "wear.acceleration",
        "",
        "",
        Real,
        Tunable,
        1.0,
        1e9,
        false,
        "physical pinion revolutions represented by one simulated revolution",
        |p| p.wear.acceleration
    ),
    p!(
        "wear.update_threshold",
        "m",
        "um",
        Real,
        Tunable,
        1e-9,
        1e-4,
        false,
        "wear depth between tooth-surface updates (Eq. 16)",
        |p| p.wear.update_threshold
    ),
    p!(
        "wear.enabled",
        "",
        "",
        Integer,
        Tunable,
        0.0,
        1.0,
        false,
        "wear accumulation on (1) or off (0)",
        |p| p.wear.enabled
    ),
    p!(
        "n_profile",
        "",
        "",
        Integer,
        Structural,
        4.0,
        200.0,
        false,
        "flank grid points along the profile",
        |p| p.n_profile
    ),
    p!(
        "n_face",
        "",
        "",
        Integer,
        Structural,
        2.0,
        200.0,
        false,
        "slices across the face width (LTCA slices and flank grid columns)",
        |p| p.n_face
    ),
    p!(
        "mesh_positions",
        "",
        "",
        Integer,
        Fixed,
        4.0,
        512.0,
        false,
        "LTCA engagement positions per mesh cycle",
        |p| p.mesh_positions
    ),
    p!(
        "steps_per_mesh",
        "",
        "",
        Integer,
        Fixed,
        8.0,
        1024.0,
        false,
        "Newmark steps per mesh period",
        |p| p.steps_per_mesh
    ),
    p!(
        "load_levels",
        "",
        "",
        Integer,
        Fixed,
        2.0,
        64.0,
        false,
        "load levels of the LTCA tables",
        |p| p.load_levels
    ),
    p!(
        "load_max_factor",
        "",
        "",
        Real,
        Fixed,
        1.0,
        20.0,
        false,
        "highest tabulated mesh force / nominal static mesh force",
        |p| p.load_max_factor
    ),
];

const PINION_PARAMS: [ParamSpec; 15] = gear_params!(pinion, "pinion");

macro_rules! coast_params {
    ($g:ident, $gs:literal) => {
        [
            p!(
                concat!($gs, ".coast_tip_relief_amount"),
                "m",
                "um",
                Real,
                Fixed,
                -1.0,
                5e-4,
                false,
                "coast-flank tip relief amount (-1 = as the drive flank)",
                |p| p.drive.$g.tip_relief_amount
            ),
            p!(
                concat!($gs, ".coast_tip_relief_length"),
                "m",
                "mm",
                Real,
                Fixed,
                -1.0,
                0.5,
                false,
                "coast-flank tip relief roll length (-1 = as the drive flank)",
                |p| p.drive.$g.tip_relief_length
            ),
            p!(
                concat!($gs, ".coast_lead_crown"),
                "m",
                "um",
                Real,
                Fixed,
                -1.0,
                5e-4,
                false,
                "coast-flank lead crown (-1 = as the drive flank)",
                |p| p.drive.$g.lead_crown
            ),
            p!(
                concat!($gs, ".coast_bias_amount"),
                "m",
                "um",
                Real,
                Fixed,
                -1.0,
                5e-4,
                false,
                "coast-flank bias modification (-1 = as the drive flank)",
                |p| p.drive.$g.bias_amount
            ),
        ]
    };
}

/// Drivetrain coupling parameters, after the gear and edge tables so that the older
/// value references stay.
const DRIVE_PARAMS: [ParamSpec; 11] = [
    p!(
        "backlash",
        "m",
        "um",
        Real,
        Fixed,
        1e-9,
        1e-2,
        true,
        "normal backlash along the line of action (0 = automatic: ISO/TR 10064-2 minimum for industrial drives, (2/3)(0.06 mm + 0.0005 a + 0.03 m_n), as a tooth thickness allowance per ISO 21771)",
        |p| p.drive.backlash
    ),
    p!(
        "input_shaft.stiffness",
        "N.m/rad",
        "",
        Real,
        Fixed,
        1.0,
        1e12,
        true,
        "torsional stiffness of the input shaft between flange_a and the pinion (0 = solid steel shaft of the pinion bore diameter, length 0.25 m)",
        |p| p.drive.input_shaft_stiffness
    ),
    p!(
        "input_shaft.damping",
        "N.m.s/rad",
        "",
        Real,
        Fixed,
        1e-9,
        1e9,
        true,
        "torsional damping of the input shaft (0 = damping ratio 0.02 of the shaft on the pinion inertia)",
        |p| p.drive.input_shaft_damping
    ),
    p!(
        "output_shaft.stiffness",
        "N.m/rad",
        "",
        Real,
        Fixed,
        1.0,
        1e12,
        true,
        "torsional stiffness of the output shaft between the wheel and flange_b (0 = solid steel shaft of the wheel bore diameter, length 0.25 m)",
        |p| p.drive.output_shaft_stiffness
    ),
    p!(
        "output_shaft.damping",
        "N.m.s/rad",
        "",
        Real,
        Fixed,
        1e-9,
        1e9,
        true,
        "torsional damping of the output shaft (0 = damping ratio 0.02 of the shaft on the wheel inertia)",
        |p| p.drive.output_shaft_damping
    ),
    p!(
        "input_inertia",
        "kg.m2",
        "",
        Real,
        Fixed,
        0.0,
        1e5,
        false,
        "inertia attached to the pinion shaft (mixed and torque interfaces: integrated with the pinion)",
        |p| p.drive.input_inertia
    ),
    p!(
        "flange_a.phi",
        "rad",
        "",
        Real,
        Input,
        -1e12,
        1e12,
        false,
        "absolute angle of the input flange",
        |p| p.drive.flange_a_phi
    ),
    p!(
        "flange_a.w",
        "rad/s",
        "rpm",
        Real,
        Input,
        -1e5,
        1e5,
        false,
        "angular speed of the input flange",
        |p| p.drive.flange_a_w
    ),
    p!(
        "flange_a.tau",
        "N.m",
        "",
        Real,
        Input,
        -1e8,
        1e8,
        false,
        "torque applied to the gearbox at flange_a (mixed and torque interfaces; driving: > 0)",
        |p| p.drive.flange_a_tau
    ),
    p!(
        "flange_b.phi",
        "rad",
        "",
        Real,
        Input,
        -1e12,
        1e12,
        false,
        "absolute angle of the output flange",
        |p| p.drive.flange_b_phi
    ),
    p!(
        "flange_b.w",
        "rad/s",
        "rpm",
        Real,
        Input,
        -1e5,
        1e5,
        false,
        "angular speed of the output flange",
        |p| p.drive.flange_b_w
    ),
];
const PINION_COAST: [ParamSpec; 4] = coast_params!(pinion_coast, "pinion");
const WHEEL_COAST: [ParamSpec; 4] = coast_params!(wheel_coast, "wheel");
const WHEEL_PARAMS: [ParamSpec; 15] = gear_params!(wheel, "wheel");

macro_rules! edge_params {
    ($g:ident, $gs:literal) => {
        [
            p!(concat!($gs, ".tip_edge_radius"), "m", "mm", Real, Fixed, 0.0, 0.01, false, "tip edge rounding radius (transverse arc tangent to involute and tip circle; 0 = sharp edge, no contact off the line of action)", |p| p.$g.tip_edge_radius),
            p!(concat!($gs, ".face_edge_chamfer"), "m", "mm", Real, Fixed, 0.0, 0.01, false, "45 deg chamfer width at both face ends (0 = sharp face ends)", |p| p.$g.face_edge_chamfer),
        ]
    };
}

/// Edge geometry, appended after the older rows so that their FMU value references stay.
const EDGE_PARAMS: [[ParamSpec; 2]; 2] =
    [edge_params!(pinion, "pinion"), edge_params!(wheel, "wheel")];

/// Alignment of the mesh: mesh misalignment and the gears' helix slope deviations, appended after
/// the older rows so that their FMU value references stay. Each is a linear separation of the
/// flanks across the face (`modification::lead_slope`).
const ALIGNMENT_PARAMS: [ParamSpec; 3] = [
    p!(
        "mesh_misalignment",
        "m",
        "um",
        Real,
        Fixed,
        -5e-4,
        5e-4,
        false,
        "mesh misalignment f_ma (ISO 6336-1): linear separation of the flanks across the face in the plane of action; > 0 opens the clearance toward z = b",
        |p| p.mesh_misalignment
    ),
    p!(
        "pinion.helix_slope_deviation",
        "m",
        "um",
        Real,
        Fixed,
        -5e-4,
        5e-4,
        false,
        "pinion helix slope deviation f_Hbeta (ISO 1328-1) over the face, in the plane of action; > 0 opens the clearance toward z = b",
        |p| p.pinion.helix_slope_deviation
    ),
    p!(
        "wheel.helix_slope_deviation",
        "m",
        "um",
        Real,
        Fixed,
        -5e-4,
        5e-4,
        false,
        "wheel helix slope deviation f_Hbeta (ISO 1328-1) over the face, in the plane of action; > 0 opens the clearance toward z = b",
        |p| p.wheel.helix_slope_deviation
    ),
];

/// Surface updates off the step path (`crate::simulation`, docs/surface_updates.md), appended
/// last so that the older value references stay.
const UPDATE_PARAMS: [ParamSpec; 2] = [
    p!(
        "wear.update_lag",
        "",
        "",
        Integer,
        Fixed,
        0.0,
        100000.0,
        false,
        "mesh periods from the step at which the wear reaches the update threshold to the step from which the updated surfaces and LTCA tables apply (0 = that step, tables built on the step path; > 0 = built off the step path, results independent of thread timing)",
        |p| p.wear.update_lag
    ),
    p!(
        "threads",
        "",
        "",
        Integer,
        Fixed,
        0.0,
        1.0,
        false,
        "1 = worker threads build the LTCA tables (positions in parallel; lagged surface updates in a background thread), 0 = no threads, for importers that forbid them (same results)",
        |p| p.threads
    ),
];

/// Coupling parameters added later (the `torque` interface, neighbour inertias), appended after
/// the older rows so that their FMU value references stay.
const COUPLING_PARAMS: [ParamSpec; 5] = [
    p!(
        "output_inertia",
        "kg.m2",
        "",
        Real,
        Fixed,
        0.0,
        1e5,
        false,
        "inertia attached to the wheel shaft (torque interface: integrated with the wheel)",
        |p| p.drive.output_inertia
    ),
    p!(
        "flange_b.tau",
        "N.m",
        "",
        Real,
        Input,
        -1e9,
        1e9,
        false,
        "torque the load applies to the gearbox at flange_b (torque interface; driving: < 0)",
        |p| p.drive.flange_b_tau
    ),
    p!(
        "neighbour.input_inertia",
        "kg.m2",
        "",
        Real,
        Fixed,
        0.0,
        1e5,
        false,
        "inertia of the component the master connects at flange_a (compliant: 0 = not given; a given value bounds the communication step to the stable step of the shaft coupling)",
        |p| p.drive.neighbour_input_inertia
    ),
    p!(
        "neighbour.output_inertia",
        "kg.m2",
        "",
        Real,
        Fixed,
        0.0,
        1e5,
        false,
        "inertia of the component the master connects at flange_b (compliant, mixed: 0 = not given; a given value bounds the communication step to the stable step of the shaft coupling)",
        |p| p.drive.neighbour_output_inertia
    ),
    p!(
        "start_speed",
        "rad/s",
        "rpm",
        Real,
        Fixed,
        -1e4,
        1e4,
        false,
        "pinion speed at the start (torque interface; the wheel starts at start_speed / i)",
        |p| p.drive.start_speed
    ),
];

/// The parameter table: top-level, pinion, wheel, edge geometry of both gears, drivetrain coupling,
/// the coast-flank modifications, the mesh alignment, the surface-update scheduling and the
/// coupling of the torque interface.
pub fn params_table() -> impl Iterator<Item = &'static ParamSpec> {
    TOP_PARAMS
        .iter()
        .chain(PINION_PARAMS.iter())
        .chain(WHEEL_PARAMS.iter())
        .chain(EDGE_PARAMS.iter().flatten())
        .chain(DRIVE_PARAMS.iter())
        .chain(PINION_COAST.iter())
        .chain(WHEEL_COAST.iter())
        .chain(ALIGNMENT_PARAMS.iter())
        .chain(UPDATE_PARAMS.iter())
        .chain(COUPLING_PARAMS.iter())
        .chain(LEVEL_PARAMS.iter())
        .chain(LOSS_PARAMS.iter())
        .chain(SAMPLING_PARAMS.iter())
}

/// Wear sampling, appended after the older rows so that their FMU value references stay.
const SAMPLING_PARAMS: [ParamSpec; 1] = [p!(
    "wear.sample_interval",
    "",
    "",
    Integer,
    Fixed,
    1.0,
    1000.0,
    false,
    "mesh cycles per booked mesh cycle m: the wear of one mesh cycle in each block of m (its place drawn by a fixed hash of the block) is booked with weight m (1 = every cycle, the paper's method; > 1 = faster, a sampling of the mesh cycles whose error docs/surface_updates.md measures)",
    |p| p.wear.sample_interval
)];

/// Level of the tooth compliance (FE calibration factors and ISO 6336-1's C_M), appended after
/// the older rows so that their FMU value references stay.
const LEVEL_PARAMS: [ParamSpec; 3] = [
    p!(
        "tooth_compliance_factor",
        "",
        "",
        Real,
        Fixed,
        0.1,
        10.0,
        true,
        "factor on the potential-energy tooth compliance (bending + shear + axial) of the slices (0 = automatic: the gear-body FE level, docs/calibration.md; 1 = uncalibrated)",
        |p| p.tooth_compliance_factor
    ),
    p!(
        "foundation_compliance_factor",
        "",
        "",
        Real,
        Fixed,
        0.1,
        10.0,
        true,
        "factor on the fillet-foundation compliance (Sainsot 2004) of the slices (0 = automatic: the gear-body FE level, docs/calibration.md; 1 = uncalibrated)",
        |p| p.foundation_compliance_factor
    ),
    p!(
        "real_gear_factor",
        "",
        "",
        Real,
        Fixed,
        0.5,
        1.0,
        false,
        "ISO 6336-1 correction factor C_M: tooth compliances / C_M (1 = off, the default; ISO 6336-1 takes 0.8 for solid disc gears)",
        |p| p.real_gear_factor
    ),
];

/// Mesh losses, oil temperature and the run-time misalignment, appended last so that the older
/// value references stay.
const LOSS_PARAMS: [ParamSpec; 12] = [
    p!(
        "oil_temperature",
        "K",
        "degC",
        Real,
        Input,
        253.15,
        423.15,
        false,
        "oil (inlet) temperature: viscosity (ASTM D341), pressure-viscosity coefficient, film thickness (Eq. 15), wear coefficient (Eq. 13) and mesh friction follow it",
        |p| p.oil_temperature
    ),
    p!(
        "lubricant.reference_temperature",
        "K",
        "degC",
        Real,
        Fixed,
        253.15,
        423.15,
        false,
        "temperature at which lubricant.dynamic_viscosity and lubricant.pressure_viscosity hold (default: 94 degC, where an ISO VG 46 mineral oil has the paper's 6.5 mPa s)",
        |p| p.lubricant.reference_temperature
    ),
    p!(
        "lubricant.viscosity_grade",
        "",
        "",
        Real,
        Fixed,
        22.0,
        680.0,
        true,
        "ISO VG grade (ISO 3448: 22, 32, 46, 68, 100, 150, 220, 320, 460, 680) of a mineral oil: nu_40 = grade mm2/s, nu_100 typical of VI 95-100 (0 = lubricant.viscosity_40 and _100)",
        |p| p.lubricant.viscosity_grade
    ),
    p!(
        "lubricant.viscosity_40",
        "m2/s",
        "mm2/s",
        Real,
        Fixed,
        1e-6,
        1e-2,
        true,
        "kinematic viscosity at 40 degC (ASTM D341 line; 0 = from lubricant.viscosity_grade)",
        |p| p.lubricant.viscosity_40
    ),
    p!(
        "lubricant.viscosity_100",
        "m2/s",
        "mm2/s",
        Real,
        Fixed,
        1e-6,
        1e-3,
        true,
        "kinematic viscosity at 100 degC (ASTM D341 line; 0 = from lubricant.viscosity_grade)",
        |p| p.lubricant.viscosity_100
    ),
    p!(
        "lubricant.density",
        "kg/m3",
        "",
        Real,
        Fixed,
        700.0,
        1200.0,
        false,
        "oil density at 15 degC (thermal expansion 6.5e-4 1/K)",
        |p| p.lubricant.density
    ),
    p!(
        "friction.coefficient",
        "",
        "",
        Real,
        Fixed,
        1e-4,
        0.3,
        true,
        "constant mesh coefficient of friction (0 = local coefficient at every LTCA contact point after Schlenk, ISO/TR 14179-2)",
        |p| p.friction.coefficient
    ),
    p!(
        "friction.lubricant_factor",
        "",
        "",
        Real,
        Fixed,
        0.0,
        2.0,
        false,
        "lubricant factor X_L of the friction coefficient (ISO/TR 14179-2: 1 mineral oil; 0 = lossless mesh)",
        |p| p.friction.lubricant_factor
    ),
    p!(
        "friction.rig_torque_loss",
        "",
        "",
        Integer,
        Fixed,
        0.0,
        1.0,
        false,
        "rig interface: 1 = output_torque carries the mesh loss (i eta T), 0 = lossless output_torque (the loss outputs are computed either way; the coupled interfaces always carry it)",
        |p| p.friction.rig_torque_loss
    ),
    p!(
        "mesh_misalignment_input",
        "m",
        "um",
        Real,
        Input,
        -5e-4,
        5e-4,
        false,
        "run-time (load-dependent) mesh misalignment added to mesh_misalignment; the LTCA is solved again when the total changes by more than mesh_misalignment_tolerance",
        |p| p.mesh_misalignment_input
    ),
    p!(
        "mesh_misalignment_tolerance",
        "m",
        "um",
        Real,
        Fixed,
        1e-9,
        1e-4,
        false,
        "change of mesh_misalignment + mesh_misalignment_input that makes the LTCA tables be solved again",
        |p| p.mesh_misalignment_tolerance
    ),
    p!(
        "lubricant.pressure_viscosity_exponent",
        "",
        "",
        Real,
        Fixed,
        0.0,
        0.5,
        false,
        "exponent t of alpha(T) = alpha_ref (eta(T)/eta_ref)^t (Gold et al. 2001, mineral oils: 0.1348)",
        |p| p.lubricant.pressure_viscosity_exponent
    ),
];

/// The parameter table as Markdown (name, unit, display unit, range, variability, description);
/// `docs/parameters.md` is this text (a test keeps it in sync).
pub fn parameters_markdown() -> String {
    let mut out = String::from(
        "# Parameters\n\nGenerated by `gearwear params` from the parameter table in `src/params.rs` (do not edit).\n\
         Values are SI; a config value may also be a string `\"<number> <unit>\"` (e.g. `\"15 deg\"`, `\"5 mm\"`,\n\
         `\"20 um\"`, `\"1000 rpm\"`). The same dotted names are used in TOML files, `--set NAME=VALUE` and the FMU.\n\n\
         | name | SI unit | display unit | allowed range | variability | description |\n|---|---|---|---|---|---|\n",
    );
    for s in params_table() {
        let mut range = if s.zero_is_auto {
            format!("0 (auto) or [{}, {}]", s.min, s.max)
        } else {
            format!("[{}, {}]", s.min, s.max)
        };
        if s.display_unit == "deg" {
            range = format!(
                "[{:.4}, {:.4}] (= [{}°, {}°])",
                s.min,
                s.max,
                (s.min.to_degrees() * 1e6).round() / 1e6,
                (s.max.to_degrees() * 1e6).round() / 1e6
            );
        }
        let var = match s.variability {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Structural => "structural",
            Variability::Input => "input",
        };
        let unit = if s.unit.is_empty() { "1" } else { s.unit };
        out.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} |\n",
            s.name, unit, s.display_unit, range, var, s.description
        ));
    }
    out.push_str("| `pinion.deviation_file`, `wheel.deviation_file` | path | | CSV file or empty | fixed (TOML/CLI only) | measured deviation map: columns roll_distance_m, face_position_m, deviation_m on a full rectangular grid |\n");
    out
}

/// Look a parameter up by its dotted name.
pub fn find_param(name: &str) -> Option<&'static ParamSpec> {
    params_table().find(|s| s.name == name)
}

/// Names of the built-in presets (TOML files under `presets/`, compiled in).
pub const PRESETS: [(&str, &str); 3] = [
    ("yuan2025", include_str!("../presets/yuan2025.toml")),
    ("flodin-spur", include_str!("../presets/flodin-spur.toml")),
    (
        "flodin-helical",
        include_str!("../presets/flodin-helical.toml"),
    ),
];

/// The default preset: the paper's Table 2 pair.
pub const DEFAULT_PRESET: &str = "yuan2025";

/// (unit spelling, SI unit it converts to, factor to SI)
const UNIT_CONVERSIONS: &[(&str, &str, f64)] = &[
    ("m", "m", 1.0),
    ("mm", "m", 1e-3),
    ("um", "m", 1e-6),
    ("µm", "m", 1e-6),
    ("rad", "rad", 1.0),
    ("deg", "rad", PI / 180.0),
    ("°", "rad", PI / 180.0),
    ("rad/s", "rad/s", 1.0),
    ("rpm", "rad/s", PI / 30.0),
    ("r/min", "rad/s", PI / 30.0),
    ("N.m", "N.m", 1.0),
    ("Nm", "N.m", 1.0),
    ("N m", "N.m", 1.0),
    ("kN.m", "N.m", 1e3),
    ("Pa", "Pa", 1.0),
    ("MPa", "Pa", 1e6),
    ("GPa", "Pa", 1e9),
    ("1/Pa", "1/Pa", 1.0),
    ("1/GPa", "1/Pa", 1e-9),
    ("Pa.s", "Pa.s", 1.0),
    ("Pa s", "Pa.s", 1.0),
    ("mPa.s", "Pa.s", 1e-3),
    ("kg", "kg", 1.0),
    ("kg.m2", "kg.m2", 1.0),
    ("N/m", "N/m", 1.0),
    ("N/um", "N/m", 1e6),
    ("m2/N", "m2/N", 1.0),
    ("kg/m3", "kg/m3", 1.0),
    ("m2/s", "m2/s", 1.0),
    ("mm2/s", "m2/s", 1e-6),
    ("cSt", "m2/s", 1e-6),
    ("K", "K", 1.0),
    ("N.m/rad", "N.m/rad", 1.0),
    ("N.m.s/rad", "N.m.s/rad", 1.0),
];

/// Parse a value for parameter `spec`: a number (SI) or `"<number> <unit>"`.
pub fn parse_value(spec: &ParamSpec, text: &str) -> Result<f64, ParamError> {
    let t = text.trim();
    if let Ok(v) = t.parse::<f64>() {
        return Ok(v);
    }
    let split = t
        .find(|c: char| {
            !(c.is_ascii_digit() || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')
        })
        .unwrap_or(t.len());
    let (num, unit) = t.split_at(split);
    let unit = unit.trim();
    let num: f64 = num.trim().parse().map_err(|_| {
        ParamError::new(
            spec.name,
            format!("{t:?}"),
            "expected a number or \"<number> <unit>\"",
        )
    })?;
    if matches!(unit, "degC" | "°C") && spec.unit == "K" {
        // the one unit with an offset: T [K] = θ [°C] + 273.15
        return Ok(num + 273.15);
    }
    let conv = UNIT_CONVERSIONS
        .iter()
        .find(|(u, _, _)| *u == unit)
        .ok_or_else(|| {
            ParamError::new(
                spec.name,
                format!("{t:?}"),
                format!("unknown unit `{unit}`"),
            )
        })?;
    if conv.1 != spec.unit {
        return Err(ParamError::new(
            spec.name,
            format!("{t:?}"),
            format!(
                "unit `{unit}` is not a unit of `{}`",
                if spec.unit.is_empty() { "1" } else { spec.unit }
            ),
        ));
    }
    Ok(num * conv.2)
}

impl Params {
    /// A built-in preset by name.
    pub fn preset(name: &str) -> Result<Params, ParamError> {
        let (_, text) = PRESETS.iter().find(|(n, _)| *n == name).ok_or_else(|| {
            let names: Vec<&str> = PRESETS.iter().map(|(n, _)| *n).collect();
            ParamError::new(
                "preset",
                name,
                format!("unknown preset; available: {}", names.join(", ")),
            )
        })?;
        Params::parse_toml(text, Params::unset())
    }

    /// Parse a complete configuration from TOML text (see the unit rule in the module doc).
    /// A config may start from a preset with `preset = "NAME"` and override single values.
    pub fn from_toml_str(text: &str) -> Result<Params, ParamError> {
        Params::parse_toml(text, Params::base())
    }

    fn parse_toml(text: &str, base: Params) -> Result<Params, ParamError> {
        let table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
            ParamError::new("config", "<toml>", toml_error(&e, text))
        })?;
        let mut p = match table.get("preset") {
            Some(toml::Value::String(name)) => Params::preset(name)?,
            Some(v) => return Err(ParamError::new("preset", v, "must be a string")),
            None => base,
        };
        let mut flat = Vec::new();
        flatten("", &table, &mut flat);
        for (name, value) in flat {
            // `interface` selects the FMU interface of a bundled configuration (crate::fmi)
            if name == "preset" || name == "interface" {
                continue;
            }
            p.apply_toml_value(&name, &value)?;
        }
        p.validate()?;
        Ok(p)
    }

    /// A configuration from named values on top of `base` (TOML values: numbers or
    /// `"<number> <unit>"` strings), with the TOML loader's checks (unknown names, units, ranges)
    /// and the final validation. Used for SSP parameter sets.
    pub fn from_values(
        base: Params,
        values: &[(String, toml::Value)],
    ) -> Result<Params, ParamError> {
        let mut p = base;
        for (name, value) in values {
            p.apply_toml_value(name, value)?;
        }
        p.validate()?;
        Ok(p)
    }

    /// Load a configuration file.
    pub fn from_toml_file(path: &Path) -> Result<Params, ParamError> {
        let text = std::fs::read_to_string(path).map_err(|e| {
            ParamError::new("config", path.display(), format!("cannot read file: {e}"))
        })?;
        Params::from_toml_str(&text)
    }

    fn apply_toml_value(&mut self, name: &str, value: &toml::Value) -> Result<(), ParamError> {
        if let Some(g) = name.strip_suffix(".deviation_file") {
            let s = match value {
                toml::Value::String(s) => s.clone(),
                v => return Err(ParamError::new(name, v, "must be a file path string")),
            };
            match g {
                "pinion" => self.pinion.deviation_file = if s.is_empty() { None } else { Some(s) },
                "wheel" => self.wheel.deviation_file = if s.is_empty() { None } else { Some(s) },
                _ => return Err(unknown(name)),
            }
            return Ok(());
        }
        let spec = find_param(name).ok_or_else(|| unknown(name))?;
        let v = match value {
            toml::Value::Integer(i) => *i as f64,
            toml::Value::Float(f) => *f,
            toml::Value::String(s) => parse_value(spec, s)?,
            v => {
                return Err(ParamError::new(
                    name,
                    v,
                    "must be a number or \"<number> <unit>\"",
                ));
            }
        };
        spec.check(v)?;
        (spec.set)(self, v);
        Ok(())
    }

    /// Apply `name=value` (CLI `--set`). Checks the single value's range; call
    /// [`Params::validate`] afterwards for the cross checks.
    pub fn set_str(&mut self, assignment: &str) -> Result<(), ParamError> {
        let (name, value) = assignment
            .split_once('=')
            .ok_or_else(|| ParamError::new("--set", assignment, "expected NAME=VALUE"))?;
        let name = name.trim();
        if name.ends_with(".deviation_file") {
            return self.apply_toml_value(name, &toml::Value::String(value.trim().to_string()));
        }
        let spec = find_param(name).ok_or_else(|| unknown(name))?;
        let v = parse_value(spec, value)?;
        self.set(name, v)
    }

    /// Set one numeric parameter by dotted name (SI value), with its range check.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        let spec = find_param(name).ok_or_else(|| unknown(name))?;
        spec.check(value)?;
        (spec.set)(self, value);
        Ok(())
    }

    /// Get one numeric parameter by dotted name (SI value).
    pub fn get(&self, name: &str) -> Option<f64> {
        find_param(name).map(|s| (s.get)(self))
    }

    /// Range checks of every parameter and the checks between parameters that need no geometry.
    /// [`Params::validate`] (in `crate::geometry`, which the geometry checks need) runs these first.
    pub fn validate_ranges(&self) -> Result<(), ParamError> {
        for spec in params_table() {
            spec.check((spec.get)(self))?;
        }
        if self.input_torque.abs() < 1e-3 {
            return Err(ParamError::new(
                "input_torque",
                self.input_torque,
                "|input_torque| must be >= 1e-3 N.m at initialization (it sets the load range of the LTCA tables; it may pass through 0 during the simulation)",
            ));
        }
        for spec in PINION_COAST.iter().chain(WHEEL_COAST.iter()) {
            let v = (spec.get)(self);
            if v < 0.0 && v != AS_DRIVE_FLANK {
                return Err(ParamError::new(
                    spec.name,
                    v,
                    format!(
                        "must be -1 (as the drive flank) or in [0, {}] {}",
                        spec.max, spec.unit
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Serialize to TOML: every parameter as a dotted key (SI values, shortest round-trip
    /// formatting, so `from_toml_str(to_toml_string())` reproduces the parameters exactly), plus the
    /// deviation map paths when set.
    pub fn to_toml_string(&self) -> String {
        let mut out = String::from(
            "# gearwear configuration (SI units), generated from the parameter table\n",
        );
        for spec in params_table() {
            let v = (spec.get)(self);
            match spec.kind {
                ParamKind::Integer => out.push_str(&format!("{} = {}\n", spec.name, v as i64)),
                ParamKind::Real => out.push_str(&format!("{} = {v:e}\n", spec.name)),
            }
        }
        for (g, gp) in [("pinion", &self.pinion), ("wheel", &self.wheel)] {
            if let Some(f) = &gp.deviation_file {
                out.push_str(&format!("{g}.deviation_file = {f:?}\n"));
            }
        }
        out
    }

    /// Every value unset (NaN / 0): presets must set all of them, which validation checks.
    fn unset() -> Params {
        let g = GearParams {
            teeth: 0,
            profile_shift: f64::NAN,
            tip_diameter: f64::NAN,
            bore_diameter: f64::NAN,
            roughness_rq: f64::NAN,
            tip_relief_amount: f64::NAN,
            tip_relief_length: f64::NAN,
            tip_relief_exponent: f64::NAN,
            lead_crown: f64::NAN,
            bias_amount: f64::NAN,
            tip_edge_radius: f64::NAN,
            face_edge_chamfer: f64::NAN,
            helix_slope_deviation: 0.0,
            mass: f64::NAN,
            inertia: f64::NAN,
            support_stiffness_x: f64::NAN,
            support_stiffness_y: f64::NAN,
            support_stiffness_z: f64::NAN,
            deviation_file: None,
        };
        let n = f64::NAN;
        Params {
            normal_module: n,
            transverse_pressure_angle: n,
            helix_angle: n,
            face_width: n,
            centre_distance: n,
            addendum_coefficient: n,
            bottom_clearance_coefficient: n,
            young_modulus: n,
            poisson_ratio: n,
            density: n,
            input_torque: n,
            input_speed: n,
            installation_angle: n,
            mesh_damping_ratio: n,
            support_damping_ratio: n,
            slice_coupling_length: n,
            mesh_misalignment: 0.0,
            tooth_compliance_factor: 0.0,
            foundation_compliance_factor: 0.0,
            real_gear_factor: 1.0,
            mesh_misalignment_input: 0.0,
            mesh_misalignment_tolerance: default_misalignment_tolerance(),
            oil_temperature: default_oil_temperature(),
            friction: FrictionParams::default(),
            pinion: g.clone(),
            wheel: g,
            lubricant: LubricantParams {
                pressure_viscosity: n,
                dynamic_viscosity: n,
                reference_temperature: default_reference_temperature(),
                viscosity_grade: default_viscosity_grade(),
                viscosity_40: 0.0,
                viscosity_100: 0.0,
                density: default_oil_density(),
                pressure_viscosity_exponent: default_alpha_exponent(),
            },
            wear: WearParams {
                boundary_coefficient: n,
                acceleration: n,
                update_threshold: n,
                enabled: 0,
                // not in the presets: today's update on the step path unless set
                update_lag: 0,
                // not in the presets: every mesh cycle booked unless set
                sample_interval: default_sample_interval(),
            },
            n_profile: 0,
            n_face: 0,
            mesh_positions: 0,
            steps_per_mesh: 0,
            load_levels: 0,
            load_max_factor: n,
            drive: DriveParams::default(),
            // not in the presets: threads on unless set
            threads: default_threads(),
            flank: Flank::Drive,
        }
    }

    /// Base values every config starts from when it names no preset (the default preset).
    fn base() -> Params {
        Params::preset(DEFAULT_PRESET).expect("built-in default preset is valid")
    }
}

impl Default for Params {
    fn default() -> Self {
        Params::base()
    }
}

/// The error for an unknown parameter name (with close names as suggestions).
pub(crate) fn unknown(name: &str) -> ParamError {
    let close: Vec<&str> = params_table()
        .map(|s| s.name)
        .filter(|n| {
            n.ends_with(name.rsplit('.').next().unwrap_or(name))
                || name.ends_with(n.rsplit('.').next().unwrap_or(n))
        })
        .take(3)
        .collect();
    let hint = if close.is_empty() {
        String::new()
    } else {
        format!("; did you mean {}?", close.join(", "))
    };
    ParamError::new(name, "-", format!("unknown parameter{hint}"))
}

fn flatten(prefix: &str, table: &toml::Table, out: &mut Vec<(String, toml::Value)>) {
    for (k, v) in table {
        let name = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            toml::Value::Table(t) => flatten(&name, t, out),
            other => out.push((name, other.clone())),
        }
    }
}

/// serde default of factors that are 1 when absent (`real_gear_factor`).
fn one() -> f64 {
    1.0
}
