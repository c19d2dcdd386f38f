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

/// One entry of [`OUTPUTS`].
pub type OutputSpec = super::table::OutputSpec<DayRecord>;
/// One component of an entry of [`OUTPUTS`].
pub type OutputComponent = super::table::OutputComponent<DayRecord>;
pub use super::table::{Layout, OutputKind, component_text};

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
            description: concat!($who, $desc),
            read: |r, _| motion(r, $b).$field[$k],
            write: |r, _, x| motion_mut(r, $b).$field[$k] = x,
        }
    };
}

const CONCENTRATOR_OUTPUTS: [OutputSpec; 9] =
    euler_outputs!("concentrator", 0, "Concentrator x-y-z", 200);
const PV_OUTPUTS: [OutputSpec; 9] = euler_outputs!("pv", 1, "PV array z-x-y", 210);

#[allow(clippy::too_many_arguments)]
const fn real(
    fmi_name: &'static str,
    csv_column: &'static str,
    layout: Layout,
    unit: Unit,
    display: Option<DisplayUnit>,
    min: Option<f64>,
    discrete: bool,
    depends_on: Influence,
    value_reference: u32,
    vr_stride: u32,
    description: &'static str,
    (read, write): Access,
) -> OutputSpec {
    OutputSpec {
        fmi_name,
        csv_column,
        layout,
        kind: OutputKind::Real,
        unit,
        display,
        min,
        discrete,
        depends_on,
        value_reference,
        vr_stride,
        description,
        read,
        write,
    }
}

/// How an entry reads and writes its components in a [`DayRecord`].
type Access = (fn(&DayRecord, usize) -> f64, fn(&mut DayRecord, usize, f64));

const fn boolean(
    fmi_name: &'static str,
    csv_column: &'static str,
    value_reference: u32,
    description: &'static str,
    (read, write): Access,
) -> OutputSpec {
    OutputSpec {
        fmi_name,
        csv_column,
        layout: Layout::Scalar,
        kind: OutputKind::Boolean,
        unit: Unit::One,
        display: None,
        min: None,
        discrete: true,
        depends_on: Influence::Wrench,
        value_reference,
        vr_stride: 1,
        description,
        read,
        write,
    }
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
    real("cable[#].length", "cable#_length", Layout::PerCable, Unit::Metre, None, Some(0.0), false, Geometry, 300, 10,
        "Length L_# of cable # (Eq. 17)", (|r, j| at(&r.lengths, j), |r, j, x| put(&mut r.lengths, j, x))),
    real("cable[#].lengthRate", "cable#_length_rate", Layout::PerCable, Unit::MetrePerSecond, Some(DisplayUnit::MetrePerHour), None, false, Geometry, 301, 10,
        "Length rate of cable # (Eq. 23 corrected)", (|r, j| at(&r.length_rates, j), |r, j, x| put(&mut r.length_rates, j, x))),
    real("cable[#].tension", "cable#_tension", Layout::PerCable, Unit::Newton, None, Some(0.0), false, Wrench, 302, 10,
        "Tension F_# of cable # (Eq. 29)", (|r, j| at(&r.tensions, j), |r, j, x| put(&mut r.tensions, j, x))),
    real("cable[#].unstretchedLength", "cable#_unstretched_length", Layout::PerCable, Unit::Metre, None, Some(0.0), false, Temperature, 303, 10,
        "Unstretched length L0 = L/((1 + F/EA)(1 + alpha_T (T_# - T_ref))) winch # must pay out (SPEC 12)", (|r, j| at(&r.unstretched_lengths, j), |r, j, x| put(&mut r.unstretched_lengths, j, x))),
    real("cable[#].unstretchedLengthRate", "cable#_unstretched_length_rate", Layout::PerCable, Unit::MetrePerSecond, Some(DisplayUnit::MetrePerHour), None, false, Temperature, 304, 10,
        "Rate of L0 of cable #: analytic dL/dt, backward differences of F and T between communication points (SPEC 12)", (|r, j| at(&r.unstretched_length_rates, j), |r, j, x| put(&mut r.unstretched_length_rates, j, x))),
    real("cable[#].winchPower", "cable#_winch_power", Layout::PerCable, Unit::Watt, None, None, false, Wrench, 305, 10,
        "Mechanical power P = -F dL/dt of winch #: positive when it reels in against the tension (SPEC 12)", (|r, j| at(&r.winch_powers, j), |r, j, x| put(&mut r.winch_powers, j, x))),
    real("wrench.force[#]", "wrench_f%", Layout::Vector(3), Unit::Newton, None, None, false, Wrench, 400, 1,
        "Force the cables must supply, @ (external input subtracted)", (|r, k| at(&r.wrench[..3], k), |r, k, x| put(&mut r.wrench[..3], k, x))),
    real("wrench.torque[#]", "wrench_t%", Layout::Vector(3), Unit::NewtonMetre, None, None, false, Wrench, 403, 1,
        "Torque about O_b the cables must supply, @", (|r, k| at(&r.wrench[3..], k), |r, k, x| put(&mut r.wrench[3..], k, x))),
    boolean("tensionFeasible", "feasible", 410,
        "A tension within the bounds supplies the required wrench", (|r, _| bool_value(r.feasible), |r, _, x| r.feasible = x != 0.0)),
    real("tensionResidual", "residual", Layout::Scalar, Unit::Newton, None, Some(0.0), false, Wrench, 411, 1,
        "Equality residual |J_b F - W|", (|r, _| r.residual, |r, _, x| r.residual = x)),
    real("maxTensionStep", "max_tension_step", Layout::Scalar, Unit::Newton, None, Some(0.0), true, Wrench, 412, 1,
        "Running max |F_j(t+dt) - F_j(t)| over communication points (Eq. 30)", (|r, _| r.max_tension_step, |r, _, x| r.max_tension_step = x)),
    real("maxTensionSecondDifference", "max_tension_second_difference", Layout::Scalar, Unit::Newton, None, Some(0.0), true, Wrench, 413, 1,
        "Running max |F_j(t+dt) - 2F_j(t) + F_j(t-dt)| (Eq. 31)", (|r, _| r.max_tension_second_difference, |r, _, x| r.max_tension_second_difference = x)),
    boolean("tensionContinuous", "tension_continuous", 414,
        "Eq. 32 holds so far (steps <= delta1, second differences <= delta2)", (|r, _| bool_value(r.tension_continuous), |r, _, x| r.tension_continuous = x != 0.0)),
    real("reservedCableLength", "reserved_cable_length", Layout::Scalar, Unit::Metre, None, Some(0.0), true, Geometry, 415, 1,
        "Running sum over cables of max_t L_j (Eq. 33)", (|r, _| r.reserved_cable_length, |r, _, x| r.reserved_cable_length = x)),
    real("winchPower", "winch_power", Layout::Scalar, Unit::Watt, None, None, false, Wrench, 416, 1,
        "Total winch power sum_j P_j, P_j = -F_j dL_j/dt (positive: the winches do work on the cables; 0 to round-off when W = 0)", (|r, _| r.winch_power, |r, _, x| r.winch_power = x)),
    real("winchPowerDrawn", "winch_power_drawn", Layout::Scalar, Unit::Watt, None, Some(0.0), false, Wrench, 417, 1,
        "Power drawn by winch motors without regeneration, sum_j max(P_j, 0)", (|r, _| r.winch_power_drawn, |r, _, x| r.winch_power_drawn = x)),
    real("winchEnergy", "winch_energy", Layout::Scalar, Unit::Joule, None, None, true, Wrench, 418, 1,
        "Running signed winch energy, integral of sum_j P_j dt since the start (trapezoid rule over communication points)", (|r, _| r.winch_energy, |r, _, x| r.winch_energy = x)),
    real("winchEnergyDrawn", "winch_energy_drawn", Layout::Scalar, Unit::Joule, None, Some(0.0), true, Wrench, 419, 1,
        "Running drawn winch energy, integral of sum_j max(P_j, 0) dt since the start (trapezoid rule over communication points)", (|r, _| r.winch_energy_drawn, |r, _, x| r.winch_energy_drawn = x)),
    real("capacityMargin", "capacity_margin", Layout::Scalar, Unit::Newton, None, None, false, Wrench, 420, 1,
        "SPEC 11 capacity margin of the required wrench in the norm |(F, T/R_1)|: distance to the boundary of the available wrench set, negative outside", (|r, _| r.margins.capacity, |r, _, x| r.margins.capacity = x)),
    real("solarPressureMargin", "solar_pressure_margin", Layout::Scalar, Unit::Newton, None, Some(0.0), false, Wrench, 421, 1,
        "Largest additional external force along -s (away from the paper's Sun, SPEC 10) the cables carry", (|r, _| r.margins.solar_pressure, |r, _, x| r.margins.solar_pressure = x)),
    real("axisMarginPositive[#]", "axis_margin_positive_%", Layout::Vector(3), Unit::Newton, None, Some(0.0), false, Wrench, 422, 1,
        "Largest additional external force along +@ the cables carry", (|r, k| at(&r.margins.axis_plus, k), |r, k, x| put(&mut r.margins.axis_plus, k, x))),
    real("axisMarginNegative[#]", "axis_margin_negative_%", Layout::Vector(3), Unit::Newton, None, Some(0.0), false, Wrench, 425, 1,
        "Largest additional external force along -@ the cables carry", (|r, k| at(&r.margins.axis_minus, k), |r, k, x| put(&mut r.margins.axis_minus, k, x))),
    real("minCapacityMargin", "min_capacity_margin", Layout::Scalar, Unit::Newton, None, None, true, Wrench, 430, 1,
        "Running min of capacityMargin over communication points", (|r, _| r.min_margins.capacity, |r, _, x| r.min_margins.capacity = x)),
    real("minSolarPressureMargin", "min_solar_pressure_margin", Layout::Scalar, Unit::Newton, None, Some(0.0), true, Wrench, 431, 1,
        "Running min of solarPressureMargin: largest constant Sun-following force carried at every communication point so far", (|r, _| r.min_margins.solar_pressure, |r, _, x| r.min_margins.solar_pressure = x)),
    real("minAxisMarginPositive[#]", "min_axis_margin_positive_%", Layout::Vector(3), Unit::Newton, None, Some(0.0), true, Wrench, 432, 1,
        "Running min of axisMarginPositive: largest constant force along +@ carried so far", (|r, k| at(&r.min_margins.axis_plus, k), |r, k, x| put(&mut r.min_margins.axis_plus, k, x))),
    real("minAxisMarginNegative[#]", "min_axis_margin_negative_%", Layout::Vector(3), Unit::Newton, None, Some(0.0), true, Wrench, 435, 1,
        "Running min of axisMarginNegative: largest constant force along -@ carried so far", (|r, k| at(&r.min_margins.axis_minus, k), |r, k, x| put(&mut r.min_margins.axis_minus, k, x))),
    boolean("rateLimitHeld", "rate_limit_held", 438,
        "Rate-limited allocator: |F_j(t) - F_j(t_prev)| <= delta1 dt/360 s held at this step (always true for the other allocators)", (|r, _| bool_value(r.rate_limit_held), |r, _, x| r.rate_limit_held = x != 0.0)),
    real("intervalMinCapacityMargin", "interval_min_capacity_margin", Layout::Scalar, Unit::Newton, None, None, true, Wrench, 440, 1,
        "Continuous-time minimum of capacityMargin over the last communication interval (refined between the points to 1e-4 N or 1 ms, inputs held; a pass below marginWarningForce is reported once, with the status conditionStatus chooses)", (|r, _| r.interval_min_capacity_margin, |r, _, x| r.interval_min_capacity_margin = x)),
];

pub use super::inputs::{INPUTS, InputSpec};

/// The output table as Markdown (README and documentation): FMI name, CSV column, unit
/// (display), depends on, description. Generated; a test compares the README's copy.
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
