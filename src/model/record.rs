//! [`DayRecord`] — the model's outputs at one communication point — and **the one output
//! table** ([`OUTPUTS`]) and input table ([`INPUTS`]).
//!
//! Every output is declared once, in [`OUTPUTS`]: FMI name, CSV column, unit and display unit,
//! description, how it is read from a [`DayRecord`], and what it depends on. The FMU's output
//! variables (`crate::fmi::variables`), the day CSV (`crate::report`) and the output tables of
//! the documentation follow from it. A test (`tests/model_tables.rs`) checks that every scalar
//! of [`DayRecord`] is read by exactly one table entry, so the record and the table cannot
//! drift apart.
//!
//! Adding an output: a field of [`DayRecord`], its [`OutputSpec`] entry, and the line of
//! [`DayRecord::from_sample`] that fills it.

use serde::{Deserialize, Serialize};

use super::attitude::EulerMotion;
use super::criteria::CriteriaMonitor;
use super::margins::DisturbanceMargins;
use super::parameters::{Influence, Parameters};
use super::units::{DisplayUnit, Unit};
use super::{CABLE_COUNT, Sample};

/// One row of a run: what the FMU outputs at a communication point (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct DayRecord {
    /// Time (s).
    pub time: f64,
    /// Concentrator Euler angles, rates, accelerations (rad, rad/s, rad/s²).
    pub concentrator: EulerMotion,
    /// PV Euler angles, rates, accelerations (rad, rad/s, rad/s²).
    pub pv: EulerMotion,
    /// Cable lengths (m).
    pub lengths: [f64; CABLE_COUNT],
    /// Cable length rates (m/s).
    pub length_rates: [f64; CABLE_COUNT],
    /// Cable tensions (N).
    pub tensions: [f64; CABLE_COUNT],
    /// Unstretched lengths L0_j = L_j / ((1 + F_j/EA)(1 + α_T (T_j − T_ref))) each winch must
    /// pay out (m, SPEC §12, [`super::winch`]).
    pub unstretched_lengths: [f64; CABLE_COUNT],
    /// dL0_j/dt (m/s): analytic L̇_j, backward differences of F_j and T_j ([`super::winch`]).
    pub unstretched_length_rates: [f64; CABLE_COUNT],
    /// Winch power P_j = −F_j L̇_j (W), positive when winch j reels in against the tension.
    pub winch_powers: [f64; CABLE_COUNT],
    /// Required wrench [F; T] (N, N·m).
    pub wrench: [f64; 6],
    /// Tension problem feasible.
    pub feasible: bool,
    /// |J_b F − W| (N); a residual beyond the doubles (a wrench near f64::MAX, where the
    /// allocator's is +inf) is recorded as f64::MAX, so the output is never ±inf.
    pub residual: f64,
    /// Running Eq. 30 figure at this point (N).
    pub max_tension_step: f64,
    /// Running Eq. 31 figure at this point (N).
    pub max_tension_second_difference: f64,
    /// Eq. 32 holds so far.
    pub tension_continuous: bool,
    /// Running Eq. 33 figure (m).
    pub reserved_cable_length: f64,
    /// Σ_j P_j (W).
    pub winch_power: f64,
    /// Σ_j max(P_j, 0) (W).
    pub winch_power_drawn: f64,
    /// Running ∫ Σ_j P_j dt since the start, trapezoid rule over communication points (J).
    pub winch_energy: f64,
    /// Running ∫ Σ_j max(P_j, 0) dt (J).
    pub winch_energy_drawn: f64,
    /// SPEC §11 margins of this instant (N; [`crate::model::margins`]): the last valid ones
    /// when they could not be computed.
    pub margins: DisturbanceMargins,
    /// Running minima of the margins since the start (N).
    pub min_margins: DisturbanceMargins,
    /// The rate limit of the rate-limited allocator held at this step (see
    /// [`Sample::rate_limit_held`]).
    pub rate_limit_held: bool,
    /// Continuous-time minimum of the capacity margin over the interval since the previous
    /// sample (N; [`super::interval`]).
    pub interval_min_capacity_margin: f64,
    /// This sample's interval starts a pass below `marginWarningForce` (the FMU logs a Warning;
    /// not an output, not serialised).
    #[serde(skip)]
    pub margin_warning: bool,
}

impl DayRecord {
    /// A record from the value of every output component (e.g. read back from an FMU by its
    /// FMI name), `time` set separately. The inverse of [`OutputSpec::read`].
    pub fn from_outputs(time: f64, mut value: impl FnMut(&OutputSpec, usize) -> f64) -> Self {
        let mut r = Self {
            time,
            ..Self::default()
        };
        for c in csv_order() {
            let x = value(c.spec, c.index);
            c.spec.write(&mut r, c.index, x);
        }
        r
    }

    /// The record of `sample` with the cable temperatures `temperatures` (K), with the running
    /// criteria of `monitor` *after* `sample` was pushed into it
    /// ([`CriteriaMonitor::push_point`]), judged against the δ1, δ2 of `parameters` (the one
    /// place tunables live), and the margins ([`CriteriaMonitor::push_margins`]).
    /// `feasible` is [`Sample::is_feasible`]; `rate_limit_held` is [`Sample::rate_limit_held`].
    pub fn from_sample(
        sample: &Sample,
        temperatures: &[f64; CABLE_COUNT],
        monitor: &CriteriaMonitor,
        parameters: &Parameters,
    ) -> Self {
        use super::winch;
        let mut wrench = [0.0; 6];
        wrench.copy_from_slice(sample.wrench.as_slice());
        let unstretched_lengths = std::array::from_fn(|j| {
            winch::unstretched_length(
                parameters,
                sample.lengths[j],
                sample.tensions[j],
                temperatures[j],
            )
        });
        let unstretched_length_rates = std::array::from_fn(|j| {
            winch::unstretched_length_rate(
                parameters,
                (sample.lengths[j], sample.length_rates[j]),
                (sample.tensions[j], monitor.tension_rates()[j]),
                (temperatures[j], monitor.temperature_rates()[j]),
            )
        });
        let winch_powers = winch::winch_powers(&sample.tensions, &sample.length_rates);
        let (winch_power, winch_power_drawn) = winch::power_totals(&winch_powers);
        Self {
            time: sample.time,
            concentrator: sample.concentrator,
            pv: sample.pv,
            lengths: sample.lengths,
            length_rates: sample.length_rates,
            tensions: sample.tensions,
            unstretched_lengths,
            unstretched_length_rates,
            winch_powers,
            wrench,
            feasible: sample.is_feasible(),
            residual: sample.residual.min(f64::MAX),
            max_tension_step: monitor.max_tension_step(),
            max_tension_second_difference: monitor.max_tension_second_difference(),
            tension_continuous: monitor.is_continuous(parameters.delta1, parameters.delta2),
            reserved_cable_length: monitor.reserved_cable_length(),
            winch_power,
            winch_power_drawn,
            winch_energy: monitor.winch_energy(),
            winch_energy_drawn: monitor.winch_energy_drawn(),
            margins: *monitor.margins(),
            min_margins: *monitor.min_margins(),
            rate_limit_held: sample.rate_limit_held,
            interval_min_capacity_margin: monitor.interval().min(),
            margin_warning: false,
        }
    }
}

impl DayRecord {
    /// The start of every directional derivative ([`super::tangent`]): each Real output NaN —
    /// the FMI layer's "no derivative" — except those that depend on no input
    /// ([`Influence::Attitude`], [`Influence::Geometry`]) and declare [`Derivative::Exact`],
    /// whose derivative is 0. Built once from [`OUTPUTS`].
    pub fn tangent_template() -> &'static DayRecord {
        static TEMPLATE: std::sync::OnceLock<DayRecord> = std::sync::OnceLock::new();
        TEMPLATE.get_or_init(|| {
            let mut r = DayRecord::default();
            for spec in OUTPUTS.iter().filter(|s| s.kind == OutputKind::Real) {
                let constant = spec.derivative == Derivative::Exact
                    && matches!(spec.depends_on, Influence::Attitude | Influence::Geometry);
                for k in 0..spec.len() {
                    spec.write(&mut r, k, if constant { 0.0 } else { f64::NAN });
                }
            }
            r
        })
    }
}

/// One entry of [`OUTPUTS`].
pub type OutputSpec = super::table::OutputSpec<DayRecord>;
/// One component of an entry of [`OUTPUTS`].
pub type OutputComponent = super::table::OutputComponent<DayRecord>;
pub use super::table::{Derivative, Layout, OutputKind, component_text};

/// Every output component in FMI `ModelVariables` order (per-cable blocks cable by cable).
pub fn fmi_order() -> Vec<OutputComponent> {
    super::table::fmi_order_of(&OUTPUTS)
}

/// Every output component in CSV column order (entry by entry).
pub fn csv_order() -> impl Iterator<Item = OutputComponent> {
    super::table::csv_order_of(&OUTPUTS)
}

fn motion(r: &DayRecord, body: usize) -> &EulerMotion {
    if body == 0 { &r.concentrator } else { &r.pv }
}

fn motion_mut(r: &mut DayRecord, body: usize) -> &mut EulerMotion {
    if body == 0 {
        &mut r.concentrator
    } else {
        &mut r.pv
    }
}

fn put(values: &mut [f64], k: usize, x: f64) {
    if let Some(slot) = values.get_mut(k) {
        *slot = x;
    }
}

fn bool_value(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

fn at(values: &[f64], k: usize) -> f64 {
    values.get(k).copied().unwrap_or(f64::NAN)
}

/// The nine Euler outputs of one body (angles, rates, accelerations of α, β, γ).
macro_rules! euler_outputs {
    ($body:literal, $b:literal, $who:literal, $vr:literal) => {
        [
            euler_outputs!(@one $body, $b, "alpha", 0, angles, Radian, Degree, $who, " Euler angle alpha relative to the body frame b", "", "", $vr),
            euler_outputs!(@one $body, $b, "beta", 1, angles, Radian, Degree, $who, " Euler angle beta relative to the body frame b", "", "", $vr + 1),
            euler_outputs!(@one $body, $b, "gamma", 2, angles, Radian, Degree, $who, " Euler angle gamma relative to the body frame b", "", "", $vr + 2),
            euler_outputs!(@one $body, $b, "alpha", 0, rates, RadianPerSecond, DegreePerHour, "", "Time derivative of alpha", "Rate", "_rate", $vr + 3),
            euler_outputs!(@one $body, $b, "beta", 1, rates, RadianPerSecond, DegreePerHour, "", "Time derivative of beta", "Rate", "_rate", $vr + 4),
            euler_outputs!(@one $body, $b, "gamma", 2, rates, RadianPerSecond, DegreePerHour, "", "Time derivative of gamma", "Rate", "_rate", $vr + 5),
            euler_outputs!(@one $body, $b, "alpha", 0, accelerations, RadianPerSecond2, DegreePerHour2, "", "Second time derivative of alpha", "Acc", "_acc", $vr + 6),
            euler_outputs!(@one $body, $b, "beta", 1, accelerations, RadianPerSecond2, DegreePerHour2, "", "Second time derivative of beta", "Acc", "_acc", $vr + 7),
            euler_outputs!(@one $body, $b, "gamma", 2, accelerations, RadianPerSecond2, DegreePerHour2, "", "Second time derivative of gamma", "Acc", "_acc", $vr + 8),
        ]
    };
    (@one $body:literal, $b:literal, $angle:literal, $k:literal, $field:ident, $unit:ident, $display:ident,
     $who:literal, $desc:literal, $suffix:literal, $csv:literal, $vr:expr) => {
        OutputSpec {
            fmi_name: concat!($body, ".", $angle, $suffix),
            csv_column: concat!($body, "_", $angle, $csv),
            layout: Layout::Scalar,
            kind: OutputKind::Real,
            unit: Unit::$unit,
            display: Some(DisplayUnit::$display),
            min: None,
            discrete: false,
            depends_on: Influence::Attitude,
            value_reference: $vr,
            vr_stride: 1,
            derivative: Derivative::Exact,
            description: concat!($who, $desc),
            read: |r, _| motion(r, $b).$field[$k],
            write: |r, _, x| motion_mut(r, $b).$field[$k] = x,
        }
    };
}

const CONCENTRATOR_OUTPUTS: [OutputSpec; 9] =
    euler_outputs!("concentrator", 0, "Concentrator x-y-z", 200);
const PV_OUTPUTS: [OutputSpec; 9] = euler_outputs!("pv", 1, "PV array z-x-y", 210);

/// Why the SPEC §11 margins have no directional derivative (a [`Derivative::Refused`] reason).
const NO_MARGIN_DERIVATIVE: &str = "the SPEC 11 margins are minima over the facets of the \
                                    wrench zonotope, not differentiable where the minimising \
                                    facet changes; not provided";

/// A Real entry of [`OUTPUTS`], every field named.
macro_rules! real_output {
    (fmi: $fmi:literal, csv: $csv:literal, layout: $layout:expr, unit: $unit:ident,
     display: $display:expr, min: $min:expr, discrete: $discrete:literal, depends_on: $dep:ident,
     vr: $vr:literal, stride: $stride:literal, derivative: $derivative:expr, $description:literal,
     read: $read:expr, write: $write:expr) => {
        OutputSpec {
            fmi_name: $fmi,
            csv_column: $csv,
            layout: $layout,
            kind: OutputKind::Real,
            unit: Unit::$unit,
            display: $display,
            min: $min,
            discrete: $discrete,
            depends_on: $dep,
            value_reference: $vr,
            vr_stride: $stride,
            derivative: $derivative,
            description: $description,
            read: $read,
            write: $write,
        }
    };
}

/// A Boolean entry of [`OUTPUTS`] (scalar, discrete, depends on the external wrench, no
/// derivative: FMI derivatives are of Reals).
macro_rules! boolean_output {
    (fmi: $fmi:literal, csv: $csv:literal, vr: $vr:literal, $description:literal,
     read: $read:expr, write: $write:expr) => {
        OutputSpec {
            fmi_name: $fmi,
            csv_column: $csv,
            layout: Layout::Scalar,
            kind: OutputKind::Boolean,
            unit: Unit::One,
            display: None,
            min: None,
            discrete: true,
            depends_on: Influence::Wrench,
            value_reference: $vr,
            vr_stride: 1,
            derivative: Derivative::Refused("a Boolean has no derivative"),
            description: $description,
            read: $read,
            write: $write,
        }
    };
}

use Influence::{Geometry, Temperature, Wrench};

/// Every output, in FMI `ModelVariables` order. **The one declaration of each output.**
#[rustfmt::skip]
pub static OUTPUTS: [OutputSpec; 46] = [
    CONCENTRATOR_OUTPUTS[0], CONCENTRATOR_OUTPUTS[1], CONCENTRATOR_OUTPUTS[2],
    CONCENTRATOR_OUTPUTS[3], CONCENTRATOR_OUTPUTS[4], CONCENTRATOR_OUTPUTS[5],
    CONCENTRATOR_OUTPUTS[6], CONCENTRATOR_OUTPUTS[7], CONCENTRATOR_OUTPUTS[8],
    PV_OUTPUTS[0], PV_OUTPUTS[1], PV_OUTPUTS[2], PV_OUTPUTS[3], PV_OUTPUTS[4], PV_OUTPUTS[5],
    PV_OUTPUTS[6], PV_OUTPUTS[7], PV_OUTPUTS[8],
    real_output!(fmi: "cable[#].length", csv: "cable#_length", layout: Layout::PerCable, unit: Metre, display: None,
        min: Some(0.0), discrete: false, depends_on: Geometry, vr: 300, stride: 10, derivative: Derivative::Exact,
        "Length L_# of cable # (Eq. 17)",
        read: |r, j| at(&r.lengths, j),
        write: |r, j, x| put(&mut r.lengths, j, x)),
    real_output!(fmi: "cable[#].lengthRate", csv: "cable#_length_rate", layout: Layout::PerCable, unit: MetrePerSecond, display: Some(DisplayUnit::MetrePerHour),
        min: None, discrete: false, depends_on: Geometry, vr: 301, stride: 10, derivative: Derivative::Exact,
        "Length rate of cable # (Eq. 23 corrected)",
        read: |r, j| at(&r.length_rates, j),
        write: |r, j, x| put(&mut r.length_rates, j, x)),
    real_output!(fmi: "cable[#].tension", csv: "cable#_tension", layout: Layout::PerCable, unit: Newton, display: None,
        min: Some(0.0), discrete: false, depends_on: Wrench, vr: 302, stride: 10, derivative: Derivative::Exact,
        "Tension F_# of cable # (Eq. 29)",
        read: |r, j| at(&r.tensions, j),
        write: |r, j, x| put(&mut r.tensions, j, x)),
    real_output!(fmi: "cable[#].unstretchedLength", csv: "cable#_unstretched_length", layout: Layout::PerCable, unit: Metre, display: None,
        min: Some(0.0), discrete: false, depends_on: Temperature, vr: 303, stride: 10, derivative: Derivative::Exact,
        "Unstretched length L0 = L/((1 + F/EA)(1 + alpha_T (T_# - T_ref))) winch # must pay out (SPEC 12)",
        read: |r, j| at(&r.unstretched_lengths, j),
        write: |r, j, x| put(&mut r.unstretched_lengths, j, x)),
    real_output!(fmi: "cable[#].unstretchedLengthRate", csv: "cable#_unstretched_length_rate", layout: Layout::PerCable, unit: MetrePerSecond, display: Some(DisplayUnit::MetrePerHour),
        min: None, discrete: false, depends_on: Temperature, vr: 304, stride: 10, derivative: Derivative::Exact,
        "Rate of L0 of cable #: analytic dL/dt, backward differences of F and T between communication points (SPEC 12)",
        read: |r, j| at(&r.unstretched_length_rates, j),
        write: |r, j, x| put(&mut r.unstretched_length_rates, j, x)),
    real_output!(fmi: "cable[#].winchPower", csv: "cable#_winch_power", layout: Layout::PerCable, unit: Watt, display: None,
        min: None, discrete: false, depends_on: Wrench, vr: 305, stride: 10, derivative: Derivative::Exact,
        "Mechanical power P = -F dL/dt of winch #: positive when it reels in against the tension (SPEC 12)",
        read: |r, j| at(&r.winch_powers, j),
        write: |r, j, x| put(&mut r.winch_powers, j, x)),
    real_output!(fmi: "wrench.force[#]", csv: "wrench_f%", layout: Layout::Vector(3), unit: Newton, display: None,
        min: None, discrete: false, depends_on: Wrench, vr: 400, stride: 1, derivative: Derivative::Exact,
        "Force the cables must supply, @ (external input subtracted)",
        read: |r, k| at(&r.wrench[..3], k),
        write: |r, k, x| put(&mut r.wrench[..3], k, x)),
    real_output!(fmi: "wrench.torque[#]", csv: "wrench_t%", layout: Layout::Vector(3), unit: NewtonMetre, display: None,
        min: None, discrete: false, depends_on: Wrench, vr: 403, stride: 1, derivative: Derivative::Exact,
        "Torque about O_b the cables must supply, @",
        read: |r, k| at(&r.wrench[3..], k),
        write: |r, k, x| put(&mut r.wrench[3..], k, x)),
    boolean_output!(fmi: "tensionFeasible", csv: "feasible", vr: 410,
        "A tension within the bounds supplies the required wrench",
        read: |r, _| bool_value(r.feasible),
        write: |r, _, x| r.feasible = x != 0.0),
    real_output!(fmi: "tensionResidual", csv: "residual", layout: Layout::Scalar, unit: Newton, display: None,
        min: Some(0.0), discrete: false, depends_on: Wrench, vr: 411, stride: 1, derivative: Derivative::Exact,
        "Equality residual |J_b F - W|",
        read: |r, _| r.residual,
        write: |r, _, x| r.residual = x),
    real_output!(fmi: "maxTensionStep", csv: "max_tension_step", layout: Layout::Scalar, unit: Newton, display: None,
        min: Some(0.0), discrete: true, depends_on: Wrench, vr: 412, stride: 1, derivative: Derivative::Exact,
        "Running max |F_j(t+dt) - F_j(t)| over communication points (Eq. 30)",
        read: |r, _| r.max_tension_step,
        write: |r, _, x| r.max_tension_step = x),
    real_output!(fmi: "maxTensionSecondDifference", csv: "max_tension_second_difference", layout: Layout::Scalar, unit: Newton, display: None,
        min: Some(0.0), discrete: true, depends_on: Wrench, vr: 413, stride: 1, derivative: Derivative::Exact,
        "Running max |F_j(t+dt) - 2F_j(t) + F_j(t-dt)| (Eq. 31)",
        read: |r, _| r.max_tension_second_difference,
        write: |r, _, x| r.max_tension_second_difference = x),
    boolean_output!(fmi: "tensionContinuous", csv: "tension_continuous", vr: 414,
        "Eq. 32 holds so far (steps <= delta1, second differences <= delta2)",
        read: |r, _| bool_value(r.tension_continuous),
        write: |r, _, x| r.tension_continuous = x != 0.0),
    real_output!(fmi: "reservedCableLength", csv: "reserved_cable_length", layout: Layout::Scalar, unit: Metre, display: None,
        min: Some(0.0), discrete: true, depends_on: Geometry, vr: 415, stride: 1, derivative: Derivative::Exact,
        "Running sum over cables of max_t L_j (Eq. 33)",
        read: |r, _| r.reserved_cable_length,
        write: |r, _, x| r.reserved_cable_length = x),
    real_output!(fmi: "winchPower", csv: "winch_power", layout: Layout::Scalar, unit: Watt, display: None,
        min: None, discrete: false, depends_on: Wrench, vr: 416, stride: 1, derivative: Derivative::Exact,
        "Total winch power sum_j P_j, P_j = -F_j dL_j/dt (positive: the winches do work on the cables; 0 to round-off when W = 0)",
        read: |r, _| r.winch_power,
        write: |r, _, x| r.winch_power = x),
    real_output!(fmi: "winchPowerDrawn", csv: "winch_power_drawn", layout: Layout::Scalar, unit: Watt, display: None,
        min: Some(0.0), discrete: false, depends_on: Wrench, vr: 417, stride: 1, derivative: Derivative::Exact,
        "Power drawn by winch motors without regeneration, sum_j max(P_j, 0)",
        read: |r, _| r.winch_power_drawn,
        write: |r, _, x| r.winch_power_drawn = x),
    real_output!(fmi: "winchEnergy", csv: "winch_energy", layout: Layout::Scalar, unit: Joule, display: None,
        min: None, discrete: true, depends_on: Wrench, vr: 418, stride: 1, derivative: Derivative::Exact,
        "Running signed winch energy, integral of sum_j P_j dt since the start (trapezoid rule over communication points)",
        read: |r, _| r.winch_energy,
        write: |r, _, x| r.winch_energy = x),
    real_output!(fmi: "winchEnergyDrawn", csv: "winch_energy_drawn", layout: Layout::Scalar, unit: Joule, display: None,
        min: Some(0.0), discrete: true, depends_on: Wrench, vr: 419, stride: 1, derivative: Derivative::Exact,
        "Running drawn winch energy, integral of sum_j max(P_j, 0) dt since the start (trapezoid rule over communication points)",
        read: |r, _| r.winch_energy_drawn,
        write: |r, _, x| r.winch_energy_drawn = x),
    real_output!(fmi: "capacityMargin", csv: "capacity_margin", layout: Layout::Scalar, unit: Newton, display: None,
        min: None, discrete: false, depends_on: Wrench, vr: 420, stride: 1, derivative: Derivative::Refused(NO_MARGIN_DERIVATIVE),
        "SPEC 11 capacity margin of the required wrench in the norm |(F, T/R_1)|: distance to the boundary of the available wrench set, negative outside",
        read: |r, _| r.margins.capacity,
        write: |r, _, x| r.margins.capacity = x),
    real_output!(fmi: "solarPressureMargin", csv: "solar_pressure_margin", layout: Layout::Scalar, unit: Newton, display: None,
        min: Some(0.0), discrete: false, depends_on: Wrench, vr: 421, stride: 1, derivative: Derivative::Refused(NO_MARGIN_DERIVATIVE),
        "Largest additional external force along -s (away from the paper's Sun, SPEC 10) the cables carry",
        read: |r, _| r.margins.solar_pressure,
        write: |r, _, x| r.margins.solar_pressure = x),
    real_output!(fmi: "axisMarginPositive[#]", csv: "axis_margin_positive_%", layout: Layout::Vector(3), unit: Newton, display: None,
        min: Some(0.0), discrete: false, depends_on: Wrench, vr: 422, stride: 1, derivative: Derivative::Refused(NO_MARGIN_DERIVATIVE),
        "Largest additional external force along +@ the cables carry",
        read: |r, k| at(&r.margins.axis_plus, k),
        write: |r, k, x| put(&mut r.margins.axis_plus, k, x)),
    real_output!(fmi: "axisMarginNegative[#]", csv: "axis_margin_negative_%", layout: Layout::Vector(3), unit: Newton, display: None,
        min: Some(0.0), discrete: false, depends_on: Wrench, vr: 425, stride: 1, derivative: Derivative::Refused(NO_MARGIN_DERIVATIVE),
        "Largest additional external force along -@ the cables carry",
        read: |r, k| at(&r.margins.axis_minus, k),
        write: |r, k, x| put(&mut r.margins.axis_minus, k, x)),
    real_output!(fmi: "minCapacityMargin", csv: "min_capacity_margin", layout: Layout::Scalar, unit: Newton, display: None,
        min: None, discrete: true, depends_on: Wrench, vr: 430, stride: 1, derivative: Derivative::Refused(NO_MARGIN_DERIVATIVE),
        "Running min of capacityMargin over communication points",
        read: |r, _| r.min_margins.capacity,
        write: |r, _, x| r.min_margins.capacity = x),
    real_output!(fmi: "minSolarPressureMargin", csv: "min_solar_pressure_margin", layout: Layout::Scalar, unit: Newton, display: None,
        min: Some(0.0), discrete: true, depends_on: Wrench, vr: 431, stride: 1, derivative: Derivative::Refused(NO_MARGIN_DERIVATIVE),
        "Running min of solarPressureMargin: largest constant Sun-following force carried at every communication point so far",
        read: |r, _| r.min_margins.solar_pressure,
        write: |r, _, x| r.min_margins.solar_pressure = x),
    real_output!(fmi: "minAxisMarginPositive[#]", csv: "min_axis_margin_positive_%", layout: Layout::Vector(3), unit: Newton, display: None,
        min: Some(0.0), discrete: true, depends_on: Wrench, vr: 432, stride: 1, derivative: Derivative::Refused(NO_MARGIN_DERIVATIVE),
        "Running min of axisMarginPositive: largest constant force along +@ carried so far",
        read: |r, k| at(&r.min_margins.axis_plus, k),
        write: |r, k, x| put(&mut r.min_margins.axis_plus, k, x)),
    real_output!(fmi: "minAxisMarginNegative[#]", csv: "min_axis_margin_negative_%", layout: Layout::Vector(3), unit: Newton, display: None,
        min: Some(0.0), discrete: true, depends_on: Wrench, vr: 435, stride: 1, derivative: Derivative::Refused(NO_MARGIN_DERIVATIVE),
        "Running min of axisMarginNegative: largest constant force along -@ carried so far",
        read: |r, k| at(&r.min_margins.axis_minus, k),
        write: |r, k, x| put(&mut r.min_margins.axis_minus, k, x)),
    boolean_output!(fmi: "rateLimitHeld", csv: "rate_limit_held", vr: 438,
        "Rate-limited allocator: |F_j(t) - F_j(t_prev)| <= delta1 dt/360 s held at this step (always true for the other allocators)",
        read: |r, _| bool_value(r.rate_limit_held),
        write: |r, _, x| r.rate_limit_held = x != 0.0),
    real_output!(fmi: "intervalMinCapacityMargin", csv: "interval_min_capacity_margin", layout: Layout::Scalar, unit: Newton, display: None,
        min: None, discrete: true, depends_on: Wrench, vr: 440, stride: 1, derivative: Derivative::Refused(NO_MARGIN_DERIVATIVE),
        "Continuous-time minimum of capacityMargin over the last communication interval (refined between the points to 1e-4 N or 1 ms, inputs held; a pass below marginWarningForce is reported once, with the status conditionStatus chooses)",
        read: |r, _| r.interval_min_capacity_margin,
        write: |r, _, x| r.interval_min_capacity_margin = x),
];

pub use super::inputs::{INPUTS, InputSpec};

/// The output table as Markdown (docs/variables.md and the FMU documentation): FMI name, CSV column, unit
/// (display), depends on, description. Generated; a test compares docs/variables.md's copy.
pub fn markdown_table() -> String {
    let mut out = String::from(
        "| FMI name | CSV column | unit (display) | depends on inputs | description |\n\
         |---|---|---|---|---|\n",
    );
    for spec in OUTPUTS.iter() {
        let (name, column) = if spec.len() == 1 {
            (spec.fmi_name.to_string(), spec.csv_component_column(0))
        } else {
            let n = spec.len();
            (
                spec.fmi_name.replace('#', &format!("1..{n}")),
                spec.csv_column
                    .replace('#', &format!("{{1..{n}}}"))
                    .replace('%', "{x,y,z}")
                    + &match (spec.kind, spec.edge_unit().suffix()) {
                        (OutputKind::Boolean, _) | (_, "") => String::new(),
                        (_, s) => format!("_{s}"),
                    },
            )
        };
        let unit = match (spec.kind, spec.display) {
            (OutputKind::Boolean, _) => "Boolean".to_string(),
            (_, Some(d)) => format!("{} ({})", spec.unit.symbol(), d.symbol()),
            (_, None) => spec.unit.symbol().to_string(),
        };
        out.push_str(&format!(
            "| `{name}` | `{column}` | {unit} | {} | {} |\n",
            match spec.depends_on {
                Influence::Wrench => "external wrench",
                Influence::Temperature => "external wrench, cable temperatures",
                _ => "no",
            },
            spec.description
                .replace('#', "j")
                .replace('@', "X_b/Y_b/Z_b")
                .replace('|', "\\|"),
        ));
    }
    out
}
