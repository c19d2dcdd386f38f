//! The FMU's variable table, **derived** from the model's tables: [`PARAMETERS`],
//! [`INPUTS`] and [`OUTPUTS`]. Nothing about a variable is declared here; this module only
//! maps each table entry to FMI attributes (causality, variability, initial, value reference,
//! type, unit, range). Value references, get/set dispatch and `modelDescription.xml` all
//! follow from [`variables`].
//!
//! Value references are globally unique and stable (not only per base type, FMI 2.0 §2.2.7),
//! taken from the tables: `0` time, `1..` parameters, `100..` inputs (`100..105` external
//! wrench, `106..113` cable temperatures), `200..` outputs.
//! Start values are not written here: they are read from a freshly instantiated instance, so
//! the XML start values are by construction the values the binary has after `fmi2Instantiate`
//! (fmi2-rules M18).
//!
//! Dependencies (ModelStructure), documented choice:
//! - `Outputs` (communication points): outputs whose table entry depends on the wrench
//!   ([`Influence::Wrench`]) list the six external-wrench inputs; the unstretched lengths and
//!   their rates ([`Influence::Temperature`]) list those and the eight cable temperatures
//!   (`crate::model::inputs::input_reaches`); attitude, length and length-rate outputs and
//!   `reservedCableLength` depend on time only and list none.
//! - `InitialUnknowns` (initialization mode, parameters are knowns too): the same inputs plus
//!   every parameter whose [`Influence`] reaches the output (attitude ⊂ geometry ⊂ wrench) —
//!   an honest over-approximation at that granularity.

use std::sync::OnceLock;

use crate::model::inputs::input_reaches;
use crate::model::parameters::{Influence, ParameterKind, ParameterSpec, Value};
use crate::model::record::{InputSpec, OutputKind, OutputSpec, fmi_order};
use crate::model::{INPUTS, PARAMETERS};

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

/// Where a variable's value lives.
#[derive(Debug, Clone, Copy)]
pub enum Accessor {
    /// The independent variable (read only).
    Time,
    /// Component `k` of a parameter.
    Parameter(&'static ParameterSpec, usize),
    /// Component `i` of the flat input vector (`crate::model::inputs::INPUTS` layout).
    Input(usize),
    /// Component `k` of an output.
    Output(&'static OutputSpec, usize),
}

/// One scalar variable of the FMU.
#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    /// Unit name (declared in `UnitDefinitions`).
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: String,
    pub accessor: Accessor,
    /// For outputs: what it depends on (ModelStructure).
    pub depends_on: Option<Influence>,
}

impl Variable {
    /// True if the XML carries a start value (initial exact, or an input).
    pub fn has_start(&self) -> bool {
        matches!(self.initial, Some(Initial::Exact)) || self.causality == Causality::Input
    }
}

fn parameter_variables(spec: &'static ParameterSpec) -> impl Iterator<Item = Variable> {
    (0..spec.len()).map(move |k| {
        let (var_type, unit, display_unit, min, max) = match spec.kind {
            ParameterKind::Real {
                unit,
                display,
                range,
            } => (
                VarType::Real,
                unit.fmi_name(),
                display.map(|d| d.fmi_name()),
                range.inclusive_min(),
                range.inclusive_max(),
            ),
            ParameterKind::Choice(choices) => (
                VarType::Integer,
                None,
                None,
                choices.iter().map(|c| f64::from(c.code)).reduce(f64::min),
                choices.iter().map(|c| f64::from(c.code)).reduce(f64::max),
            ),
            ParameterKind::Flag => (VarType::Boolean, None, None, None, None),
        };
        Variable {
            name: spec.fmi_component_name(k),
            vr: spec.value_reference + k as u32,
            var_type,
            causality: Causality::Parameter,
            variability: if spec.tunable {
                Variability::Tunable
            } else {
                Variability::Fixed
            },
            initial: Some(Initial::Exact),
            unit,
            display_unit,
            min,
            max,
            description: spec.component_description(k),
            accessor: Accessor::Parameter(spec, k),
            depends_on: None,
        }
    })
}

fn input_variables(spec: &'static InputSpec) -> impl Iterator<Item = Variable> {
    (0..spec.len).map(move |k| Variable {
        name: spec.fmi_name.replace('#', &(k + 1).to_string()),
        vr: spec.value_reference + k as u32,
        var_type: VarType::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        unit: spec.unit.fmi_name(),
        display_unit: None,
        min: spec.range.inclusive_min(),
        max: spec.range.inclusive_max(),
        description: crate::model::record::component_text(spec.description, k),
        accessor: Accessor::Input(spec.offset + k),
        depends_on: None,
    })
}

fn output_variable(spec: &'static OutputSpec, k: usize) -> Variable {
    let var_type = match spec.kind {
        OutputKind::Real => VarType::Real,
        OutputKind::Boolean => VarType::Boolean,
    };
    Variable {
        name: spec.fmi_component_name(k),
        vr: spec.component_value_reference(k),
        var_type,
        causality: Causality::Output,
        variability: if var_type == VarType::Real && !spec.discrete {
            Variability::Continuous
        } else {
            Variability::Discrete
        },
        initial: Some(Initial::Calculated),
        unit: spec.unit.fmi_name(),
        display_unit: spec.display.map(|d| d.fmi_name()),
        min: spec.min,
        max: None,
        description: spec.component_description(k),
        accessor: Accessor::Output(spec, k),
        depends_on: Some(spec.depends_on),
    }
}

struct Table {
    variables: Vec<Variable>,
    /// Position in `variables` by value reference (dense; `u16::MAX` = none).
    by_vr: Vec<u16>,
}

fn table() -> &'static Table {
    static TABLE: OnceLock<Table> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut variables = vec![Variable {
            name: "time".to_string(),
            vr: 0,
            var_type: VarType::Real,
            causality: Causality::Independent,
            variability: Variability::Continuous,
            initial: None,
            unit: Some("s"),
            display_unit: None,
            min: None,
            max: None,
            description: "Simulation time t".to_string(),
            accessor: Accessor::Time,
            depends_on: None,
        }];
        variables.extend(PARAMETERS.iter().flat_map(parameter_variables));
        variables.extend(INPUTS.iter().flat_map(input_variables));
        variables.extend(
            fmi_order()
                .into_iter()
                .map(|c| output_variable(c.spec, c.index)),
        );
        let top = variables.iter().map(|v| v.vr).max().unwrap_or(0) as usize;
        let mut by_vr = vec![u16::MAX; top + 1];
        for (i, v) in variables.iter().enumerate() {
            by_vr[v.vr as usize] = i as u16;
        }
        Table { variables, by_vr }
    })
}

/// All variables in `ModelVariables` order (the XML index of `variables()[i]` is `i + 1`).
pub fn variables() -> &'static [Variable] {
    &table().variables
}

/// Look a variable up by value reference (all VRs are globally unique). O(1).
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    let t = table();
    let i = *t.by_vr.get(vr as usize)?;
    t.variables.get(usize::from(i))
}

/// Look a variable up by name.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    variables().iter().find(|v| v.name == name)
}

/// 1-based `ModelVariables` index of a variable.
pub fn index_of(v: &Variable) -> usize {
    table()
        .by_vr
        .get(v.vr as usize)
        .map_or(0, |&i| usize::from(i) + 1)
}

/// 1-based indices of the knowns an output depends on, at communication points (`Outputs`).
pub fn output_dependencies(v: &Variable) -> Vec<usize> {
    let Some(level) = v.depends_on else {
        return Vec::new();
    };
    indices(|w| matches!(w.accessor, Accessor::Input(i) if input_reaches(i, level)))
}

/// 1-based indices of the knowns an output depends on in initialization mode
/// (`InitialUnknowns`): the inputs (for wrench outputs) and every parameter whose influence
/// reaches the output.
pub fn initial_dependencies(v: &Variable) -> Vec<usize> {
    let Some(level) = v.depends_on else {
        return Vec::new();
    };
    indices(|w| match w.accessor {
        Accessor::Input(i) => input_reaches(i, level),
        Accessor::Parameter(spec, _) => {
            spec.influence != Influence::Nothing && spec.influence <= level
        }
        _ => false,
    })
}

fn indices(keep: impl Fn(&Variable) -> bool) -> Vec<usize> {
    variables()
        .iter()
        .enumerate()
        .filter(|(_, w)| keep(w))
        .map(|(i, _)| i + 1)
        .collect()
}

/// The XML start value text of a parameter or input component, from its value.
pub fn value_text(v: Value) -> String {
    match v {
        Value::Real(x) => format_real(x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => if b { "true" } else { "false" }.to_string(),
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
