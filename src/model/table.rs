//! The machinery of the parameter tables, shared by every model of this crate (the cable
//! mechanism's [`super::parameters::PARAMETERS`], the environment's table): an entry
//! ([`ParameterSpec`] over the parameter struct it reads and writes, its [`ParameterInfo`]),
//! admissible [`Range`]s with open/closed ends, the value kinds, the one error type
//! [`ParameterError`] and its messages in each caller's [`Vocabulary`]; and the output
//! tables' entries ([`OutputSpec`] over the record type it reads).
//!
//! Longer than 600 lines because it is the whole vocabulary of the tables in one place
//! (entries, ranges, kinds, errors and their messages for both parameters and outputs); split
//! it only when a third kind of table appears.

use super::CABLE_COUNT;
use super::units::{DisplayUnit, EdgeUnit, Unit};

/// One end of an admissible range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// No bound (any finite value).
    Unbounded,
    /// The value itself is admissible.
    Closed(f64),
    /// The value itself is not admissible.
    Open(f64),
}

/// The admissible values of a Real parameter (always finite).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub min: Bound,
    pub max: Bound,
}

impl Range {
    /// Any finite value.
    pub const ANY: Range = Range {
        min: Bound::Unbounded,
        max: Bound::Unbounded,
    };
    /// (0, ∞).
    pub const POSITIVE: Range = Range {
        min: Bound::Open(0.0),
        max: Bound::Unbounded,
    };
    /// (0, π/2).
    pub const OPEN_QUARTER_TURN: Range = Range {
        min: Bound::Open(0.0),
        max: Bound::Open(std::f64::consts::FRAC_PI_2),
    };

    /// Is the (finite) `x` admissible?
    pub fn contains(&self, x: f64) -> bool {
        let above = match self.min {
            Bound::Unbounded => true,
            Bound::Closed(a) => x >= a,
            Bound::Open(a) => x > a,
        };
        let below = match self.max {
            Bound::Unbounded => true,
            Bound::Closed(b) => x <= b,
            Bound::Open(b) => x < b,
        };
        x.is_finite() && above && below
    }

    /// The smallest admissible double (for the FMI `min`, which is inclusive): the bound
    /// itself when closed, the next double above it when open.
    pub fn inclusive_min(&self) -> Option<f64> {
        match self.min {
            Bound::Unbounded => None,
            Bound::Closed(a) => Some(a),
            Bound::Open(a) => Some(a.next_up()),
        }
    }

    /// The largest admissible double (for the FMI `max`).
    pub fn inclusive_max(&self) -> Option<f64> {
        match self.max {
            Bound::Unbounded => None,
            Bound::Closed(b) => Some(b),
            Bound::Open(b) => Some(b.next_down()),
        }
    }

    /// Interval notation in the unit `edge` (`(0, 90) deg`, `[0, inf) N`, `any finite m`).
    pub fn text(&self, edge: EdgeUnit) -> String {
        let unit = match edge.display {
            Some(d) => d.fmi_name(),
            None => edge.unit.fmi_name().unwrap_or(""),
        };
        let shown = |x: f64| format!("{}", edge.to_edge(x));
        let lo = match self.min {
            Bound::Unbounded => "(-inf".to_string(),
            Bound::Closed(a) => format!("[{}", shown(a)),
            Bound::Open(a) => format!("({}", shown(a)),
        };
        let hi = match self.max {
            Bound::Unbounded => "inf)".to_string(),
            Bound::Closed(b) => format!("{}]", shown(b)),
            Bound::Open(b) => format!("{})", shown(b)),
        };
        if self.min == Bound::Unbounded && self.max == Bound::Unbounded {
            format!("any finite value {unit}").trim_end().to_string()
        } else {
            format!("in {lo}, {hi} {unit}").trim_end().to_string()
        }
    }
}

pub(crate) use super::choice::choice_enum;
pub use super::choice::{Choice, ChoiceEnum};

/// Declares the [`ParameterSpec`] of a [`ChoiceEnum`] field: kind, default and get/set follow
/// from the enum's declaration.
macro_rules! choice_parameter {
    (fmi: $fmi:literal, field: $field:ident, choice: $ty:ty, config: $config:literal,
     exposure: $exposure:expr, influence: $influence:expr, vr: $vr:literal, $description:literal) => {
        $crate::model::table::ParameterSpec {
            info: $crate::model::table::ParameterInfo {
                fmi_name: $fmi,
                fields: &[stringify!($field)],
                config_key: $config,
                symbol: "",
                kind: $crate::model::table::ParameterKind::Choice(
                    <$ty as $crate::model::choice::ChoiceEnum>::CHOICES,
                ),
                defaults: &[$crate::model::table::Value::Integer(
                    <$ty as $crate::model::choice::ChoiceEnum>::DEFAULT as i32,
                )],
                tunable: false,
                exposure: $exposure,
                influence: $influence,
                value_reference: $vr,
                description: $description,
            },
            get: |p, _| {
                $crate::model::table::Value::Integer($crate::model::choice::ChoiceEnum::code(
                    p.$field,
                ))
            },
            set: |p, _, v| {
                if let $crate::model::table::Value::Integer(code) = v
                    && let Some(c) = <$ty as $crate::model::choice::ChoiceEnum>::from_code(code)
                {
                    p.$field = c;
                }
            },
        }
    };
}
pub(crate) use choice_parameter;

/// What kind of value a parameter holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ParameterKind {
    /// A Real in `unit` (SI), shown in `display` at the edges, admissible in `range`.
    Real {
        unit: Unit,
        display: Option<DisplayUnit>,
        range: Range,
    },
    /// One of a list (FMI Integer with min/max of the codes, config label string).
    Choice(&'static [Choice]),
    /// On/off (FMI Boolean, config bool).
    Flag,
}

/// A parameter value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// Which outputs a parameter can change (for the FMI `InitialUnknowns` dependencies, an honest
/// over-approximation at this granularity).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Influence {
    /// Changes the attitude law (and so everything).
    Attitude,
    /// Changes the cable layout (lengths and everything computed from them).
    Geometry,
    /// Changes only the wrench, the tensions and what is computed from them.
    Wrench,
    /// Changes only the winch commands: the unstretched lengths and their rates (SPEC §12).
    /// An output at this level depends on the tensions and on the cable temperatures.
    Temperature,
    /// Changes no output (FMU behaviour only).
    Nothing,
}

/// Where a parameter is exposed beyond the Rust API.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exposure {
    /// FMU variable and config key.
    Everywhere,
    /// FMU variable only (behaviour of the FMU, meaningless for the command line).
    FmuOnly,
}

/// What a parameter table entry says about its parameter (everything but the accessors).
#[derive(Debug, Clone, Copy)]
pub struct ParameterInfo {
    /// FMI variable name (scalar), or its base name for a vector (`concentratorInertia`
    /// gives `concentratorInertia[1..3]`).
    pub fmi_name: &'static str,
    /// Rust field path of each component (`concentrator.inertia[0]` …). In the description,
    /// `@` stands for the component's label ([`component_label`]: `xx`, `yy`, `zz`).
    pub fields: &'static [&'static str],
    /// Config-file key, unit in the name; a vector is one array-valued key.
    pub config_key: &'static str,
    /// Symbol in the paper / SPEC (for documentation).
    pub symbol: &'static str,
    pub kind: ParameterKind,
    /// Default of each component (SI).
    pub defaults: &'static [Value],
    /// Tunable (may change between communication points) rather than fixed.
    pub tunable: bool,
    pub exposure: Exposure,
    pub influence: Influence,
    /// First value reference of the FMI variable(s); components take consecutive ones.
    pub value_reference: u32,
    pub description: &'static str,
}

/// One entry of a parameter table over the parameter struct `P`: the [`ParameterInfo`] and how
/// component `k` is read and written.
#[derive(Debug, Clone, Copy)]
pub struct ParameterSpec<P: 'static> {
    pub info: ParameterInfo,
    pub get: fn(&P, usize) -> Value,
    pub set: fn(&mut P, usize, Value),
}

impl<P> std::ops::Deref for ParameterSpec<P> {
    type Target = ParameterInfo;
    fn deref(&self) -> &ParameterInfo {
        &self.info
    }
}

impl<P> ParameterSpec<P> {
    /// Component `k` of `p`.
    pub fn get(&self, p: &P, k: usize) -> Value {
        (self.get)(p, k)
    }
    /// Store component `k` without checking (see [`ParameterInfo::check`]). A value of the
    /// wrong kind is ignored.
    pub fn set(&self, p: &mut P, k: usize, value: Value) {
        (self.set)(p, k, value)
    }
    /// Check every component of `p` against this entry.
    pub fn check_all(&'static self, p: &P) -> Result<(), ParameterError> {
        for k in 0..self.len() {
            self.info.check(k, self.get(p, k))?;
        }
        Ok(())
    }
}

impl ParameterInfo {
    /// Number of scalar components (1, or 3 for inertias).
    pub fn len(&self) -> usize {
        self.fields.len()
    }
    /// True if the parameter has no component (never: every entry has at least one).
    pub fn is_empty(&self) -> bool {
        self.fields.is_empty()
    }
    /// The FMI name of component `k` (`concentratorInertia[k+1]` for vectors).
    pub fn fmi_component_name(&self, k: usize) -> String {
        if self.len() == 1 {
            self.fmi_name.to_string()
        } else {
            format!("{}[{}]", self.fmi_name, k + 1)
        }
    }
    /// The config name of component `k` (`concentrator_inertia_kg_m2[k]` for vectors).
    pub fn config_component_name(&self, k: usize) -> String {
        if self.len() == 1 {
            self.config_key.to_string()
        } else {
            format!("{}[{k}]", self.config_key)
        }
    }
    /// Unit at the edges (display unit if any), for Real parameters.
    pub fn edge_unit(&self) -> Option<EdgeUnit> {
        match self.kind {
            ParameterKind::Real { unit, display, .. } => Some(EdgeUnit { unit, display }),
            _ => None,
        }
    }
    /// Unit of the config key: degrees for angles (the command line's promise), SI
    /// otherwise. The key's name ends with this unit's suffix (tested).
    pub fn config_unit(&self) -> Option<EdgeUnit> {
        self.edge_unit().map(|e| match e.unit {
            Unit::Radian => e,
            _ => EdgeUnit { display: None, ..e },
        })
    }
    /// Check one component value against this entry (kind, finiteness, range, choice).
    pub fn check(&'static self, k: usize, value: Value) -> Result<(), ParameterError> {
        let name = self.fields.get(k).copied().unwrap_or(self.fmi_name);
        match (self.kind, value) {
            (ParameterKind::Real { range, .. }, Value::Real(x)) => {
                if !x.is_finite() {
                    Err(ParameterError::NonFinite {
                        name,
                        value: x,
                        spec: self,
                        index: k,
                    })
                } else if !range.contains(x) {
                    Err(ParameterError::OutOfRange {
                        name,
                        value: x,
                        range,
                        spec: self,
                        index: k,
                    })
                } else {
                    Ok(())
                }
            }
            (ParameterKind::Choice(choices), Value::Integer(code)) => {
                if choices.iter().any(|c| c.code == code) {
                    Ok(())
                } else {
                    Err(ParameterError::UnknownChoice {
                        name,
                        code,
                        spec: self,
                    })
                }
            }
            (ParameterKind::Flag, Value::Boolean(_)) => Ok(()),
            _ => Err(ParameterError::WrongKind { name, spec: self }),
        }
    }
}

/// Label of component `k` of a 3-vector parameter (principal axes `xx`, `yy`, `zz`).
pub fn component_label(k: usize) -> &'static str {
    ["xx", "yy", "zz"].get(k).copied().unwrap_or("?")
}

impl ParameterInfo {
    /// Description of component `k` (`@` replaced by [`component_label`]).
    pub fn component_description(&self, k: usize) -> String {
        let text = self.description.replace('@', component_label(k));
        match self.kind {
            ParameterKind::Choice(choices) => {
                let list: Vec<String> = choices
                    .iter()
                    .map(|c| format!("{} {} ({})", c.code, c.label, c.description))
                    .collect();
                format!("{text}: {}", list.join(", "))
            }
            _ => text,
        }
    }
}

/// In whose terms a parameter is named in a message.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Vocabulary {
    /// Rust field paths, SI values (`concentrator.inertia[0]`).
    Rust,
    /// FMU variable names, SI values (`concentratorInertia[1]`).
    Fmi,
    /// Config-file keys, values in the key's unit (`concentrator_inertia_kg_m2[0]`, `phi_deg`).
    Config,
}

/// Why a parameter set was rejected. `name` is the Rust field path of the offending component;
/// [`ParameterError::describe`] names it in the caller's vocabulary.
#[derive(Debug, Clone, PartialEq)]
pub enum ParameterError {
    /// A value is NaN or infinite.
    NonFinite {
        name: &'static str,
        value: f64,
        spec: &'static ParameterInfo,
        index: usize,
    },
    /// A value lies outside its admissible range.
    OutOfRange {
        name: &'static str,
        value: f64,
        range: Range,
        spec: &'static ParameterInfo,
        index: usize,
    },
    /// An Integer parameter has no such choice.
    UnknownChoice {
        name: &'static str,
        code: i32,
        spec: &'static ParameterInfo,
    },
    /// A value of the wrong kind (e.g. a Real for a Boolean parameter).
    WrongKind {
        name: &'static str,
        spec: &'static ParameterInfo,
    },
    /// The tension bounds are inconsistent (need 0 < F_min ≤ F* ≤ F_max); `specs` are the
    /// table entries of F_min, F*, F_max (the rule's owner, `Parameters`, names them).
    InconsistentTensionBounds {
        min: f64,
        target: f64,
        max: f64,
        specs: [&'static ParameterInfo; 3],
    },
}

impl std::fmt::Display for ParameterError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "parameter {}", self.describe(Vocabulary::Rust))
    }
}

impl std::error::Error for ParameterError {}

impl PartialEq for ParameterInfo {
    fn eq(&self, other: &Self) -> bool {
        self.fmi_name == other.fmi_name
    }
}

const SI_ONE: EdgeUnit = EdgeUnit {
    unit: Unit::One,
    display: None,
};

impl ParameterError {
    /// The message in `vocabulary`: the parameter's name there, the expected range and the
    /// value (config: in the key's unit, e.g. degrees).
    pub fn describe(&self, vocabulary: Vocabulary) -> String {
        let name_of = |spec: &ParameterInfo, k: usize, rust: &str| match vocabulary {
            Vocabulary::Rust => rust.to_string(),
            Vocabulary::Fmi => spec.fmi_component_name(k),
            Vocabulary::Config => spec.config_component_name(k),
        };
        let edge = |spec: &ParameterInfo| match vocabulary {
            Vocabulary::Config => spec.config_unit().unwrap_or(SI_ONE),
            _ => EdgeUnit {
                display: None,
                ..spec.edge_unit().unwrap_or(SI_ONE)
            },
        };
        let unit_name = |e: EdgeUnit| match e.display {
            Some(d) => format!(" {}", d.fmi_name()),
            None => e
                .unit
                .fmi_name()
                .map(|u| format!(" {u}"))
                .unwrap_or_default(),
        };
        match self {
            ParameterError::NonFinite {
                name,
                value,
                spec,
                index,
            } => format!(
                "{}: expected a finite value but was {value}",
                name_of(spec, *index, name)
            ),
            ParameterError::OutOfRange {
                name,
                value,
                range,
                spec,
                index,
            } => {
                let e = edge(spec);
                format!(
                    "{}: expected a value {} but was {}{}",
                    name_of(spec, *index, name),
                    range.text(e),
                    e.to_edge(*value),
                    unit_name(e)
                )
            }
            ParameterError::UnknownChoice { name, code, spec } => {
                let choices = match spec.kind {
                    ParameterKind::Choice(c) => c,
                    _ => &[],
                };
                let listed: Vec<String> = choices
                    .iter()
                    .map(|c| match vocabulary {
                        Vocabulary::Config => format!("\"{}\"", c.label),
                        _ => format!("{} ({})", c.code, c.label),
                    })
                    .collect();
                format!(
                    "{}: expected one of {} but was {code}",
                    name_of(spec, 0, name),
                    listed.join(", ")
                )
            }
            ParameterError::WrongKind { name, spec } => {
                format!("{}: value of the wrong type", name_of(spec, 0, name))
            }
            ParameterError::InconsistentTensionBounds {
                min,
                target,
                max,
                specs,
            } => {
                let [a, b, c] = specs.map(|s| name_of(s, 0, s.fields[0]));
                format!(
                    "{a}, {b}, {c}: expected 0 < {a} <= {b} <= {c} but was {min} <= {target} <= {max}"
                )
            }
        }
    }

    /// The FMI variable name(s) of the offending parameter(s): the component for a range
    /// error, every parameter of a cross-parameter rule.
    pub fn fmi_variables(&self) -> String {
        match self {
            ParameterError::NonFinite { spec, index, .. }
            | ParameterError::OutOfRange { spec, index, .. } => spec.fmi_component_name(*index),
            _ => self
                .parameters()
                .iter()
                .map(|s| s.fmi_name)
                .collect::<Vec<_>>()
                .join(", "),
        }
    }

    /// The table entries of the parameters involved.
    pub fn parameters(&self) -> Vec<&'static ParameterInfo> {
        match self {
            ParameterError::NonFinite { spec, .. }
            | ParameterError::OutOfRange { spec, .. }
            | ParameterError::UnknownChoice { spec, .. }
            | ParameterError::WrongKind { spec, .. } => vec![*spec],
            ParameterError::InconsistentTensionBounds { specs, .. } => specs.to_vec(),
        }
    }
}

/// Text of a parameter value at the edge (display unit, shortest round trip).
pub fn edge_value_text(spec: &ParameterInfo, v: Value) -> String {
    match (spec.kind, v) {
        (ParameterKind::Real { unit, display, .. }, Value::Real(x)) => match display {
            Some(_) => tidy_text(EdgeUnit { unit, display }.to_edge(x)),
            None => shortest_text(x),
        },
        (ParameterKind::Choice(c), Value::Integer(code)) => c
            .iter()
            .find(|c| c.code == code)
            .map_or_else(|| code.to_string(), |c| format!("{code} ({})", c.label)),
        (_, Value::Boolean(b)) => b.to_string(),
        (_, Value::Integer(i)) => i.to_string(),
        (_, Value::Real(x)) => x.to_string(),
    }
}

/// A display value rounded to 12 significant decimals when that is exact to 1e-12 relative
/// (60 rather than 59.99999999999999), else the shortest round trip.
pub fn tidy(x: f64) -> f64 {
    let r: f64 = format!("{x:.12e}").parse().unwrap_or(x);
    if (r - x).abs() <= 1e-12 * x.abs() {
        r
    } else {
        x
    }
}

fn tidy_text(x: f64) -> String {
    shortest_text(tidy(x))
}

pub(crate) fn shortest_text(x: f64) -> String {
    let (plain, sci) = (format!("{x}"), format!("{x:e}"));
    if sci.len() < plain.len() { sci } else { plain }
}

// --- outputs ---

/// Value type of an output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputKind {
    Real,
    Boolean,
}

/// How an output's components are laid out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// A scalar.
    Scalar,
    /// A 3-vector or 6-vector (`name[1..n]`).
    Vector(usize),
    /// One value per cable j = 1…8. Consecutive per-cable entries form a block: the FMI
    /// variables list them cable by cable (`cable[1].length`, `cable[1].lengthRate`, …), the
    /// CSV quantity by quantity.
    PerCable,
}

impl Layout {
    /// Number of scalar components.
    pub const fn len(self) -> usize {
        match self {
            Layout::Scalar => 1,
            Layout::Vector(n) => n,
            Layout::PerCable => CABLE_COUNT,
        }
    }
    /// True for a layout without components (never).
    pub const fn is_empty(self) -> bool {
        self.len() == 0
    }
}

/// The directional derivative an output declares ([`OutputSpec::derivative`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Derivative {
    /// Exact, w.r.t. every known the model provides derivatives for (0 for an output that
    /// depends on no input).
    Exact,
    /// None, for the reason given (an FMI call asking for it is refused with it).
    Refused(&'static str),
}

/// One entry of an output table over the record type `R` it reads from and writes to.
#[derive(Debug, Clone, Copy)]
pub struct OutputSpec<R: 'static> {
    /// FMI name; `#` stands for the 1-based component index (`cable[#].tension`,
    /// `wrench.force[#]`).
    pub fmi_name: &'static str,
    /// CSV column without unit suffix; `#` as above, `%` = axis letter (`x`, `y`, `z`).
    pub csv_column: &'static str,
    pub layout: Layout,
    pub kind: OutputKind,
    pub unit: Unit,
    pub display: Option<DisplayUnit>,
    /// Lower bound of the value (FMI `min`), if any.
    pub min: Option<f64>,
    /// Running criterion: changes only at communication points (FMI `discrete`).
    pub discrete: bool,
    /// What the output depends on: `Attitude`/`Geometry` = time and parameters only,
    /// `Wrench` = also the external-wrench inputs, `Temperature` = also the cable temperatures.
    pub depends_on: Influence,
    /// First value reference; component k has `value_reference + k · vr_stride`.
    pub value_reference: u32,
    pub vr_stride: u32,
    /// Whether the output has a directional derivative: declared with the output, so that a
    /// new output cannot get a silent one (tests/output_derivatives.rs).
    pub derivative: Derivative,
    /// Description; `#` as above, `@` = body axis (`X_b`, …).
    pub description: &'static str,
    pub read: fn(&R, usize) -> f64,
    pub write: fn(&mut R, usize, f64),
}

impl<R> OutputSpec<R> {
    /// Number of scalar components.
    pub fn len(&self) -> usize {
        self.layout.len()
    }
    /// True for an entry without components (never).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Component `k` (0-based) of `record`, SI; Booleans as 1.0 / 0.0.
    pub fn read(&self, record: &R, k: usize) -> f64 {
        (self.read)(record, k)
    }
    /// Store component `k` (SI; Booleans: nonzero = true) into `record`.
    pub fn write(&self, record: &mut R, k: usize, value: f64) {
        (self.write)(record, k, value)
    }
    /// FMI name of component `k`.
    pub fn fmi_component_name(&self, k: usize) -> String {
        self.fmi_name.replace('#', &(k + 1).to_string())
    }
    /// Description of component `k`.
    pub fn component_description(&self, k: usize) -> String {
        component_text(self.description, k)
    }
    /// CSV column of component `k`, unit suffix appended (`cable3_tension_N`).
    pub fn csv_component_column(&self, k: usize) -> String {
        let axis = ["x", "y", "z"].get(k).copied().unwrap_or("?");
        let base = self
            .csv_column
            .replace('#', &(k + 1).to_string())
            .replace('%', axis);
        let suffix = self.edge_unit().suffix();
        if suffix.is_empty() || self.kind == OutputKind::Boolean {
            base
        } else {
            format!("{base}_{suffix}")
        }
    }
    /// Value reference of component `k`.
    pub fn component_value_reference(&self, k: usize) -> u32 {
        self.value_reference + k as u32 * self.vr_stride
    }
    /// Unit at the edges.
    pub fn edge_unit(&self) -> EdgeUnit {
        EdgeUnit {
            unit: self.unit,
            display: self.display,
        }
    }
}

/// One component of an output entry.
#[derive(Debug, Clone, Copy)]
pub struct OutputComponent<R: 'static> {
    pub spec: &'static OutputSpec<R>,
    pub index: usize,
}

/// Every output component of `OUTPUTS` in FMI `ModelVariables` order (per-cable blocks cable
/// by cable).
pub fn fmi_order_of<R>(outputs: &'static [OutputSpec<R>]) -> Vec<OutputComponent<R>> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < outputs.len() {
        if outputs[i].layout == Layout::PerCable {
            let block_end = (i..outputs.len())
                .find(|&e| outputs[e].layout != Layout::PerCable)
                .unwrap_or(outputs.len());
            for j in 0..CABLE_COUNT {
                for spec in &outputs[i..block_end] {
                    out.push(OutputComponent { spec, index: j });
                }
            }
            i = block_end;
        } else {
            let spec = &outputs[i];
            for k in 0..spec.len() {
                out.push(OutputComponent { spec, index: k });
            }
            i += 1;
        }
    }
    out
}

/// Every output component of `outputs` in CSV column order (entry by entry).
pub fn csv_order_of<R>(
    outputs: &'static [OutputSpec<R>],
) -> impl Iterator<Item = OutputComponent<R>> {
    outputs
        .iter()
        .flat_map(|spec| (0..spec.len()).map(move |index| OutputComponent { spec, index }))
}

/// `text` for component `k` (0-based): `#` → `k + 1`, `@` → body axis `X_b`/`Y_b`/`Z_b`.
pub fn component_text(text: &str, k: usize) -> String {
    let axis = ["X_b", "Y_b", "Z_b"].get(k).copied().unwrap_or("?");
    text.replace('#', &(k + 1).to_string()).replace('@', axis)
}
