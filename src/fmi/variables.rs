//! The FMU's variable table: the single source of truth for value references, names,
//! causality/variability/initial, units, ranges, get/set dispatch and `modelDescription.xml`.
//!
//! Value references are globally unique and stable (not only per base type, FMI 2.0 §2.2.7):
//! `0` time, `1..=25` parameters, `100..=105` inputs, `200..` outputs. Start values are not
//! written here: they are read through the accessor from a freshly instantiated instance, so the
//! XML start values are by construction the values the binary has after `fmi2Instantiate`
//! (fmi2-rules M18).
//!
//! Dependencies (ModelStructure), documented choice:
//! - `Outputs` (communication points): outputs computed from the required wrench — `wrench.*`,
//!   `cable[j].tension`, `tensionFeasible`, `tensionResidual`, `maxTensionStep`,
//!   `maxTensionSecondDifference`, `tensionContinuous` — list the six external-wrench inputs;
//!   attitude, length and length-rate outputs and `reservedCableLength` depend on time only and
//!   list none (`dependencies=""`).
//! - `InitialUnknowns` (initialization mode, where parameters are knowns too): the same inputs
//!   plus the exact parameters each output is computed from ([`DependencyClass`]); this is an
//!   honest over-approximation at the granularity attitude / geometry / everything.

use super::instance::{InstanceData, OutputId, ParameterId};

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

impl VarType {
    /// The XML element name.
    pub fn xml_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        }
    }
}

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Independent,
}

impl Causality {
    pub fn xml_name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Independent => "independent",
        }
    }
}

/// FMI 2.0 variability (always written explicitly, fmi2-rules M7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn xml_name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI 2.0 `initial` attribute (`None` where the standard forbids it: inputs, independent).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

impl Initial {
    pub fn xml_name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// How the FMI layer reads/writes a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Accessor {
    /// The independent variable (read only).
    Time,
    /// A model parameter.
    Parameter(ParameterId),
    /// `externalForce[i+1]` (i = 0..3) or `externalTorque[i-2]` (i = 3..6): W_ext component i.
    ExternalWrench(usize),
    /// An output.
    Output(OutputId),
}

/// Which knowns an initial unknown depends on (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DependencyClass {
    /// Attitude: orbitRate, obliquity.
    Attitude,
    /// Cable lengths and rates: attitude + layout parameters.
    Geometry,
    /// Everything computed from the required wrench: all parameters and the inputs.
    Wrench,
}

/// One scalar variable of the FMU.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    pub name: &'static str,
    pub vr: u32,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    /// Unit name (must be declared in the unit table of `model_description`).
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
    pub accessor: Accessor,
    /// For outputs: dependency class (ModelStructure).
    pub dependencies: Option<DependencyClass>,
}

impl Variable {
    /// True if the XML carries a start value (initial exact, or an input).
    pub fn has_start(&self) -> bool {
        matches!(self.initial, Some(Initial::Exact)) || self.causality == Causality::Input
    }
}

const fn base(name: &'static str, vr: u32, accessor: Accessor) -> Variable {
    Variable {
        name,
        vr,
        var_type: VarType::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: Some(Initial::Calculated),
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        description: "",
        accessor,
        dependencies: None,
    }
}

const HALF_PI: f64 = std::f64::consts::FRAC_PI_2;

/// A parameter; `tunable` selects the variability.
#[allow(clippy::too_many_arguments)]
const fn param(
    name: &'static str,
    vr: u32,
    id: ParameterId,
    var_type: VarType,
    tunable: bool,
    unit: Option<&'static str>,
    display_unit: Option<&'static str>,
    min: Option<f64>,
    max: Option<f64>,
    description: &'static str,
) -> Variable {
    let mut v = base(name, vr, Accessor::Parameter(id));
    v.var_type = var_type;
    v.causality = Causality::Parameter;
    v.variability = if tunable {
        Variability::Tunable
    } else {
        Variability::Fixed
    };
    v.initial = Some(Initial::Exact);
    v.unit = unit;
    v.display_unit = display_unit;
    v.min = min;
    v.max = max;
    v.description = description;
    v
}

const fn input(
    name: &'static str,
    vr: u32,
    i: usize,
    unit: &'static str,
    d: &'static str,
) -> Variable {
    let mut v = base(name, vr, Accessor::ExternalWrench(i));
    v.causality = Causality::Input;
    v.initial = None;
    v.unit = Some(unit);
    v.description = d;
    v
}

#[allow(clippy::too_many_arguments)]
const fn output(
    name: &'static str,
    vr: u32,
    id: OutputId,
    var_type: VarType,
    unit: Option<&'static str>,
    display_unit: Option<&'static str>,
    min: Option<f64>,
    dependencies: DependencyClass,
    description: &'static str,
) -> Variable {
    let mut v = base(name, vr, Accessor::Output(id));
    v.var_type = var_type;
    v.variability = match (var_type, id) {
        (VarType::Real, OutputId::MaxTensionStep)
        | (VarType::Real, OutputId::MaxTensionSecondDifference)
        | (VarType::Real, OutputId::ReservedCableLength) => Variability::Discrete,
        (VarType::Real, _) => Variability::Continuous,
        _ => Variability::Discrete,
    };
    v.unit = unit;
    v.display_unit = display_unit;
    v.min = min;
    v.dependencies = Some(dependencies);
    v.description = description;
    v
}

use DependencyClass as D;
use OutputId as O;
use ParameterId as P;
use VarType::{Boolean, Integer, Real};

const RAD: Option<&str> = Some("rad");
const DEG: Option<&str> = Some("deg");
const RAD_S: Option<&str> = Some("rad/s");
const DEG_H: Option<&str> = Some("deg/h");
const RAD_S2: Option<&str> = Some("rad/s2");
const DEG_H2: Option<&str> = Some("deg/h2");

macro_rules! euler {
    ($body:literal, $which:expr, $vr:expr, $desc:literal) => {
        [
            output(
                concat!($body, ".alpha"),
                $vr,
                O::Angle($which, 0),
                Real,
                RAD,
                DEG,
                None,
                D::Attitude,
                concat!($desc, " Euler angle alpha relative to the body frame b"),
            ),
            output(
                concat!($body, ".beta"),
                $vr + 1,
                O::Angle($which, 1),
                Real,
                RAD,
                DEG,
                None,
                D::Attitude,
                concat!($desc, " Euler angle beta relative to the body frame b"),
            ),
            output(
                concat!($body, ".gamma"),
                $vr + 2,
                O::Angle($which, 2),
                Real,
                RAD,
                DEG,
                None,
                D::Attitude,
                concat!($desc, " Euler angle gamma relative to the body frame b"),
            ),
            output(
                concat!($body, ".alphaRate"),
                $vr + 3,
                O::Rate($which, 0),
                Real,
                RAD_S,
                DEG_H,
                None,
                D::Attitude,
                "Time derivative of alpha",
            ),
            output(
                concat!($body, ".betaRate"),
                $vr + 4,
                O::Rate($which, 1),
                Real,
                RAD_S,
                DEG_H,
                None,
                D::Attitude,
                "Time derivative of beta",
            ),
            output(
                concat!($body, ".gammaRate"),
                $vr + 5,
                O::Rate($which, 2),
                Real,
                RAD_S,
                DEG_H,
                None,
                D::Attitude,
                "Time derivative of gamma",
            ),
            output(
                concat!($body, ".alphaAcc"),
                $vr + 6,
                O::Acc($which, 0),
                Real,
                RAD_S2,
                DEG_H2,
                None,
                D::Attitude,
                "Second time derivative of alpha",
            ),
            output(
                concat!($body, ".betaAcc"),
                $vr + 7,
                O::Acc($which, 1),
                Real,
                RAD_S2,
                DEG_H2,
                None,
                D::Attitude,
                "Second time derivative of beta",
            ),
            output(
                concat!($body, ".gammaAcc"),
                $vr + 8,
                O::Acc($which, 2),
                Real,
                RAD_S2,
                DEG_H2,
                None,
                D::Attitude,
                "Second time derivative of gamma",
            ),
        ]
    };
}

macro_rules! cable {
    ($j:literal) => {
        [
            output(
                concat!("cable[", stringify!($j), "].length"),
                300 + 10 * ($j - 1),
                O::Length($j - 1),
                Real,
                Some("m"),
                None,
                Some(0.0),
                D::Geometry,
                concat!(
                    "Length L_",
                    stringify!($j),
                    " of cable ",
                    stringify!($j),
                    " (Eq. 17)"
                ),
            ),
            output(
                concat!("cable[", stringify!($j), "].lengthRate"),
                301 + 10 * ($j - 1),
                O::LengthRate($j - 1),
                Real,
                Some("m/s"),
                Some("m/h"),
                None,
                D::Geometry,
                concat!(
                    "Length rate of cable ",
                    stringify!($j),
                    " (Eq. 23 corrected)"
                ),
            ),
            output(
                concat!("cable[", stringify!($j), "].tension"),
                302 + 10 * ($j - 1),
                O::Tension($j - 1),
                Real,
                Some("N"),
                None,
                Some(0.0),
                D::Wrench,
                concat!(
                    "Tension F_",
                    stringify!($j),
                    " of cable ",
                    stringify!($j),
                    " (Eq. 29)"
                ),
            ),
        ]
    };
}

const fn concat_tables<const N: usize>(parts: &[&[Variable]]) -> [Variable; N] {
    let mut out = [base("", 0, Accessor::Time); N];
    let mut k = 0;
    let mut p = 0;
    while p < parts.len() {
        let mut i = 0;
        while i < parts[p].len() {
            out[k] = parts[p][i];
            k += 1;
            i += 1;
        }
        p += 1;
    }
    assert!(k == N, "variable table length mismatch");
    out
}

const TIME: [Variable; 1] = [{
    let mut v = base("time", 0, Accessor::Time);
    v.causality = Causality::Independent;
    v.initial = None;
    v.unit = Some("s");
    v.description = "Simulation time t";
    v
}];

#[rustfmt::skip]
const PARAMETERS: [Variable; 25] = [
    param("phi", 1, P::Phi, Real, false, RAD, DEG, Some(0.0), Some(HALF_PI), "Antenna attachment angle phi from +Y_b (SPEC 3)"),
    param("theta", 2, P::Theta, Real, false, RAD, DEG, Some(0.0), Some(HALF_PI), "Concentrator attachment azimuth theta (SPEC 3)"),
    param("latitude", 3, P::Latitude, Real, false, RAD, DEG, Some(0.0), Some(HALF_PI), "Concentrator attachment latitude lambda (SPEC 3)"),
    param("concentratorRadius", 4, P::ConcentratorRadius, Real, false, Some("m"), None, Some(0.0), None, "Concentrator sphere radius R_1"),
    param("antennaRadius", 5, P::AntennaRadius, Real, false, Some("m"), None, Some(0.0), None, "Antenna disc radius R_B"),
    param("concentratorMass", 6, P::ConcentratorMass, Real, false, Some("kg"), None, Some(0.0), None, "Concentrator mass M_1 (Table 1)"),
    param("concentratorInertia[1]", 7, P::ConcentratorInertia(0), Real, false, Some("kg.m2"), None, Some(0.0), None, "Concentrator principal inertia I_xx in frame 1"),
    param("concentratorInertia[2]", 8, P::ConcentratorInertia(1), Real, false, Some("kg.m2"), None, Some(0.0), None, "Concentrator principal inertia I_yy in frame 1"),
    param("concentratorInertia[3]", 9, P::ConcentratorInertia(2), Real, false, Some("kg.m2"), None, Some(0.0), None, "Concentrator principal inertia I_zz in frame 1"),
    param("pvMass", 10, P::PvMass, Real, false, Some("kg"), None, Some(0.0), None, "PV array mass M_2 (Table 1)"),
    param("pvInertia[1]", 11, P::PvInertia(0), Real, false, Some("kg.m2"), None, Some(0.0), None, "PV array principal inertia I_xx in frame 2"),
    param("pvInertia[2]", 12, P::PvInertia(1), Real, false, Some("kg.m2"), None, Some(0.0), None, "PV array principal inertia I_yy in frame 2"),
    param("pvInertia[3]", 13, P::PvInertia(2), Real, false, Some("kg.m2"), None, Some(0.0), None, "PV array principal inertia I_zz in frame 2"),
    param("pvOffset", 14, P::PvOffset, Real, false, Some("m"), None, None, None, "Offset d2 of the PV centre of mass along -Z_2"),
    param("orbitRate", 15, P::OrbitRate, Real, false, RAD_S, DEG_H, Some(0.0), None, "Orbit (= Earth rotation) rate omega_E"),
    param("obliquity", 16, P::Obliquity, Real, false, RAD, DEG, None, None, "Obliquity of the ecliptic epsilon"),
    param("mu", 17, P::Mu, Real, false, Some("m3/s2"), None, Some(0.0), None, "Gravitational parameter mu of the Earth"),
    param("gravityModel", 18, P::GravityModel, Integer, false, None, None, Some(1.0), Some(2.0), "Gravity model: 1 uniform, 2 gradient (SPEC 5)"),
    param("allocator", 19, P::Allocator, Integer, false, None, None, Some(1.0), Some(2.0), "Tension allocator: 1 exact 2-D QP, 2 Clarabel (SPEC 6)"),
    param("failOnInfeasible", 20, P::FailOnInfeasible, Boolean, false, None, None, None, None, "Return fmi2Error instead of fmi2Warning when the tension problem is infeasible"),
    param("tensionTarget", 21, P::TensionTarget, Real, true, Some("N"), None, Some(0.0), None, "Target tension F* (Eq. 29)"),
    param("tensionMin", 22, P::TensionMin, Real, true, Some("N"), None, Some(0.0), None, "Minimum tension F_min (pretension, Eq. 28)"),
    param("tensionMax", 23, P::TensionMax, Real, true, Some("N"), None, Some(0.0), None, "Maximum tension F_max (Eq. 28)"),
    param("delta1", 24, P::Delta1, Real, true, Some("N"), None, Some(0.0), None, "Bound delta1 on the tension step (Eq. 32)"),
    param("delta2", 25, P::Delta2, Real, true, Some("N"), None, Some(0.0), None, "Bound delta2 on the tension second difference (Eq. 32)"),
];

#[rustfmt::skip]
const INPUTS: [Variable; 6] = [
    input("externalForce[1]", 100, 0, "N", "External force on concentrator + PV, X_b component"),
    input("externalForce[2]", 101, 1, "N", "External force on concentrator + PV, Y_b component"),
    input("externalForce[3]", 102, 2, "N", "External force on concentrator + PV, Z_b component"),
    input("externalTorque[1]", 103, 3, "N.m", "External torque about O_b, X_b component"),
    input("externalTorque[2]", 104, 4, "N.m", "External torque about O_b, Y_b component"),
    input("externalTorque[3]", 105, 5, "N.m", "External torque about O_b, Z_b component"),
];

const CONCENTRATOR: [Variable; 9] = euler!("concentrator", 0, 200, "Concentrator x-y-z");
const PV: [Variable; 9] = euler!("pv", 1, 210, "PV array z-x-y");
const CABLES: [[Variable; 3]; 8] = [
    cable!(1),
    cable!(2),
    cable!(3),
    cable!(4),
    cable!(5),
    cable!(6),
    cable!(7),
    cable!(8),
];

#[rustfmt::skip]
const SUMMARY: [Variable; 12] = [
    output("wrench.force[1]", 400, O::Wrench(0), Real, Some("N"), None, None, D::Wrench, "Force the cables must supply, X_b (external input subtracted)"),
    output("wrench.force[2]", 401, O::Wrench(1), Real, Some("N"), None, None, D::Wrench, "Force the cables must supply, Y_b (external input subtracted)"),
    output("wrench.force[3]", 402, O::Wrench(2), Real, Some("N"), None, None, D::Wrench, "Force the cables must supply, Z_b (external input subtracted)"),
    output("wrench.torque[1]", 403, O::Wrench(3), Real, Some("N.m"), None, None, D::Wrench, "Torque about O_b the cables must supply, X_b"),
    output("wrench.torque[2]", 404, O::Wrench(4), Real, Some("N.m"), None, None, D::Wrench, "Torque about O_b the cables must supply, Y_b"),
    output("wrench.torque[3]", 405, O::Wrench(5), Real, Some("N.m"), None, None, D::Wrench, "Torque about O_b the cables must supply, Z_b"),
    output("tensionFeasible", 410, O::TensionFeasible, Boolean, None, None, None, D::Wrench, "A tension within the bounds supplies the required wrench"),
    output("tensionResidual", 411, O::TensionResidual, Real, Some("N"), None, Some(0.0), D::Wrench, "Equality residual |J_b F - W|"),
    output("maxTensionStep", 412, O::MaxTensionStep, Real, Some("N"), None, Some(0.0), D::Wrench, "Running max |F_j(t+dt) - F_j(t)| over communication points (Eq. 30)"),
    output("maxTensionSecondDifference", 413, O::MaxTensionSecondDifference, Real, Some("N"), None, Some(0.0), D::Wrench, "Running max |F_j(t+dt) - 2F_j(t) + F_j(t-dt)| (Eq. 31)"),
    output("tensionContinuous", 414, O::TensionContinuous, Boolean, None, None, None, D::Wrench, "Eq. 32 holds so far (steps <= delta1, second differences <= delta2)"),
    output("reservedCableLength", 415, O::ReservedCableLength, Real, Some("m"), None, Some(0.0), D::Geometry, "Running sum over cables of max_t L_j (Eq. 33)"),
];

const fn flatten_cables() -> [Variable; 24] {
    let mut out = [base("", 0, Accessor::Time); 24];
    let mut j = 0;
    while j < 8 {
        let mut k = 0;
        while k < 3 {
            out[3 * j + k] = CABLES[j][k];
            k += 1;
        }
        j += 1;
    }
    out
}
const CABLES_FLAT: [Variable; 24] = flatten_cables();

/// Number of scalar variables.
pub const VARIABLE_COUNT: usize = 1 + 25 + 6 + 9 + 9 + 24 + 12;

/// All variables in `ModelVariables` order (the XML index of `VARIABLES[i]` is `i + 1`).
pub static VARIABLES: [Variable; VARIABLE_COUNT] = concat_tables(&[
    &TIME,
    &PARAMETERS,
    &INPUTS,
    &CONCENTRATOR,
    &PV,
    &CABLES_FLAT,
    &SUMMARY,
]);

/// Look a variable up by value reference (all VRs are globally unique).
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.vr == vr)
}

/// Look a variable up by name.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.name == name)
}

/// 1-based `ModelVariables` index of a variable.
pub fn index_of(v: &Variable) -> usize {
    VARIABLES
        .iter()
        .position(|w| w.vr == v.vr)
        .map_or(0, |i| i + 1)
}

/// 1-based indices of the knowns an output depends on, at communication points (`Outputs`).
pub fn output_dependencies(v: &Variable) -> Vec<usize> {
    match v.dependencies {
        Some(D::Wrench) => inputs_indices(),
        _ => Vec::new(),
    }
}

/// 1-based indices of the knowns an output depends on in initialization mode (`InitialUnknowns`).
pub fn initial_dependencies(v: &Variable) -> Vec<usize> {
    let params: &[ParameterId] = match v.dependencies {
        Some(D::Attitude) => &[P::OrbitRate, P::Obliquity],
        Some(D::Geometry) => &[
            P::Phi,
            P::Theta,
            P::Latitude,
            P::ConcentratorRadius,
            P::AntennaRadius,
            P::OrbitRate,
            P::Obliquity,
        ],
        Some(D::Wrench) => {
            let mut all: Vec<usize> = VARIABLES
                .iter()
                .enumerate()
                .filter(|(_, w)| {
                    w.causality == Causality::Input
                        || (w.causality == Causality::Parameter
                            && w.accessor != Accessor::Parameter(P::FailOnInfeasible))
                })
                .map(|(i, _)| i + 1)
                .collect();
            all.sort_unstable();
            return all;
        }
        None => &[],
    };
    let mut idx: Vec<usize> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, w)| matches!(w.accessor, Accessor::Parameter(p) if params.contains(&p)))
        .map(|(i, _)| i + 1)
        .collect();
    idx.sort_unstable();
    idx
}

fn inputs_indices() -> Vec<usize> {
    VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, w)| w.causality == Causality::Input)
        .map(|(i, _)| i + 1)
        .collect()
}

/// Read a Real-typed view of a variable from instance data (Integer/Boolean as 1.0/0.0 etc.;
/// used for start values and the generic get path).
pub fn start_value_text(v: &Variable, data: &InstanceData) -> Option<String> {
    if !v.has_start() {
        return None;
    }
    match v.var_type {
        VarType::Real => data.get_real(v).ok().map(format_real),
        VarType::Integer => data.get_integer(v).ok().map(|i| i.to_string()),
        VarType::Boolean => data
            .get_boolean(v)
            .ok()
            .map(|b| if b { "true" } else { "false" }.to_string()),
    }
}

/// XML text of a Real: the shorter of Rust's plain and scientific shortest round-trip forms
/// (both are exact on round trip and valid `xs:double`); no NaN/INF ever reaches here.
pub fn format_real(x: f64) -> String {
    if x == 0.0 {
        // also maps -0.0 to "0": the XML carries no signed zero
        return "0".to_string();
    }
    let plain = format!("{x}");
    let sci = format!("{x:e}").replace('e', "E");
    if sci.len() < plain.len() { sci } else { plain }
}
