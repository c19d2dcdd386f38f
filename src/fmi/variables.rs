//! The FMU's variable table, **derived** from the model's tables: [`PARAMETERS`](crate::model::PARAMETERS),
//! [`INPUTS`](crate::model::INPUTS) and [`OUTPUTS`](crate::model::OUTPUTS). Nothing about a variable is declared here; this module only
//! maps each table entry to FMI attributes (causality, variability, initial, value reference,
//! type, unit, range). Value references, get/set dispatch and `modelDescription.xml` all
//! follow from [`VariableTable`].
//!
//! Value references are globally unique and stable (not only per base type, FMI 2.0 §2.2.7),
//! taken from the tables: `0` time, `1..` parameters, `100..105` inputs, `200..` outputs.
//! Start values are not written here: they are read from a freshly instantiated instance, so
//! the XML start values are by construction the values the binary has after `fmi2Instantiate`
//! (fmi2-rules M18).
//!
//! Dependencies (ModelStructure), documented choice:
//! - `Outputs` (communication points): outputs whose table entry depends on the wrench
//!   ([`Influence::Wrench`]) list the six external-wrench inputs; attitude, length and
//!   length-rate outputs and `reservedCableLength` depend on time only and list none.
//! - `InitialUnknowns` (initialization mode, parameters are knowns too): the same inputs plus
//!   every parameter whose [`Influence`] reaches the output (attitude ⊂ geometry ⊂ wrench) —
//!   an honest over-approximation at that granularity.

use std::sync::OnceLock;

use super::model::FmuModel;
use crate::model::parameters::{Influence, ParameterKind, Value};
use crate::model::record::InputSpec;
use crate::model::table::{OutputKind, OutputSpec, ParameterSpec, fmi_order_of};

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
#[derive(Debug)]
pub enum Accessor<M: FmuModel> {
    /// The independent variable (read only).
    Time,
    /// Component `k` of a parameter.
    Parameter(&'static ParameterSpec<M::Parameters>, usize),
    /// Component `i` of the input vector (OmegaCable: W_ext = [externalForce; externalTorque]).
    Input(usize),
    /// Component `k` of an output.
    Output(&'static OutputSpec<M::Record>, usize),
}

impl<M: FmuModel> Clone for Accessor<M> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<M: FmuModel> Copy for Accessor<M> {}

/// One scalar variable of the FMU.
#[derive(Debug, Clone)]
pub struct Variable<M: FmuModel> {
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
    pub accessor: Accessor<M>,
    /// For outputs: what it depends on (ModelStructure).
    pub depends_on: Option<Influence>,
}

impl<M: FmuModel> Variable<M> {
    /// True if the XML carries a start value (initial exact, or an input).
    pub fn has_start(&self) -> bool {
        matches!(self.initial, Some(Initial::Exact)) || self.causality == Causality::Input
    }
}

fn parameter_variables<M: FmuModel>(
    spec: &'static ParameterSpec<M::Parameters>,
) -> impl Iterator<Item = Variable<M>> {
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

fn input_variables<M: FmuModel>(spec: &'static InputSpec) -> impl Iterator<Item = Variable<M>> {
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
        description: crate::model::table::component_text(spec.description, k),
        accessor: Accessor::Input(spec.offset + k),
        depends_on: None,
    })
}

fn output_variable<M: FmuModel>(spec: &'static OutputSpec<M::Record>, k: usize) -> Variable<M> {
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

/// The variable table of a model (built once per process, see `tables::Fmu::table`) and its
/// GUID cache.
pub struct VariableTable<M: FmuModel> {
    variables: Indexed<Variable<M>>,
    pub(crate) guid: OnceLock<String>,
}

impl<M: FmuModel> VariableTable<M> {
    /// Build the table from the model's parameter, input and output tables.
    ///
    /// # Panics
    /// If two variables share a value reference or a name (a mistake in the model's tables,
    /// [`Self::from_variables`]): the table is built once, at its first use (every test,
    /// `fmu-build`), so such a table can never be shipped or silently resolve to one of them.
    #[allow(clippy::panic)] // a broken declaration must stop every use of the table
    pub fn build() -> Self {
        match Self::from_variables(Self::derived_variables()) {
            Ok(table) => table,
            Err(e) => panic!("{e}"),
        }
    }

    /// The variables derived from the model's tables, in `ModelVariables` order.
    fn derived_variables() -> Vec<Variable<M>> {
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
        variables.extend(M::parameters().iter().flat_map(parameter_variables::<M>));
        variables.extend(M::inputs().iter().flat_map(input_variables::<M>));
        variables.extend(
            fmi_order_of(M::outputs())
                .into_iter()
                .map(|c| output_variable::<M>(c.spec, c.index)),
        );
        variables
    }

    /// The table of `variables` (in `ModelVariables` order); refused when two of them share a
    /// value reference or a name (the message names both).
    pub fn from_variables(variables: Vec<Variable<M>>) -> Result<Self, String> {
        Ok(Self {
            variables: Indexed::new("VariableTable::build", variables)?,
            guid: OnceLock::new(),
        })
    }

    /// All variables in `ModelVariables` order (the XML index of `variables()[i]` is `i + 1`).
    pub fn variables(&self) -> &[Variable<M>] {
        self.variables.all()
    }

    /// Look a variable up by value reference (all VRs are globally unique). O(1).
    pub fn by_vr(&self, vr: u32) -> Option<&Variable<M>> {
        self.variables.by_vr(vr)
    }

    /// Look a variable up by name.
    pub fn by_name(&self, name: &str) -> Option<&Variable<M>> {
        self.variables.by_name(name)
    }

    /// 1-based `ModelVariables` index of a variable.
    pub fn index_of(&self, v: &Variable<M>) -> usize {
        self.variables.position(v.vr).map_or(0, |i| i + 1)
    }

    /// 1-based indices of the knowns an output depends on, at communication points
    /// (`Outputs`).
    pub fn output_dependencies(&self, v: &Variable<M>) -> Vec<usize> {
        let Some(level) = v.depends_on else {
            return Vec::new();
        };
        self.indices(|w| matches!(w.accessor, Accessor::Input(i) if input_reaches::<M>(i, level)))
    }

    /// 1-based indices of the knowns an output depends on in initialization mode
    /// (`InitialUnknowns`): the inputs (for wrench outputs) and every parameter whose
    /// influence reaches the output.
    pub fn initial_dependencies(&self, v: &Variable<M>) -> Vec<usize> {
        let Some(level) = v.depends_on else {
            return Vec::new();
        };
        self.indices(|w| match w.accessor {
            Accessor::Input(i) => input_reaches::<M>(i, level),
            Accessor::Parameter(spec, _) => {
                spec.influence != Influence::Nothing && spec.influence <= level
            }
            _ => false,
        })
    }

    fn indices(&self, keep: impl Fn(&Variable<M>) -> bool) -> Vec<usize> {
        self.variables
            .all()
            .iter()
            .enumerate()
            .filter(|(_, w)| keep(w))
            .map(|(i, _)| i + 1)
            .collect()
    }
}

/// Does flat input `i` reach outputs at `level`? Inputs reach the wrench outputs (and all
/// after them) or, for the cable temperatures, only the temperature-level outputs (the
/// unstretched lengths and their rates); see the input table's `influence`.
fn input_reaches<M: FmuModel>(i: usize, level: Influence) -> bool {
    matches!(level, Influence::Wrench | Influence::Temperature)
        && M::input_spec(i).is_some_and(|s| s.influence <= level)
}

/// A variable as [`Indexed`] sees it: its name and value reference.
pub trait Keyed {
    /// The variable's name and value reference.
    fn key(&self) -> (&str, u32);
}

impl<M: FmuModel> Keyed for Variable<M> {
    fn key(&self) -> (&str, u32) {
        (&self.name, self.vr)
    }
}

/// Variables in `ModelVariables` order with an O(1) index by value reference, built only
/// when their names and value references are unique ([`check_unique`]): the storage of both
/// variable tables (FMI 2.0 scalars, FMI 3.0 arrays).
#[derive(Debug)]
pub struct Indexed<V> {
    variables: Vec<V>,
    /// Position in `variables` by value reference (dense; `u16::MAX` = none).
    by_vr: Vec<u16>,
}

impl<V: Keyed> Indexed<V> {
    /// Index `variables`; refused (`what` names the builder in the message) when two share a
    /// value reference or a name, or when there are too many for the index.
    pub fn new(what: &str, variables: Vec<V>) -> Result<Self, String> {
        check_unique(what, variables.iter().map(Keyed::key))?;
        if variables.len() >= usize::from(u16::MAX) {
            return Err(format!(
                "{what}: expected fewer than {} variables but there are {}",
                u16::MAX,
                variables.len()
            ));
        }
        let top = variables.iter().map(|v| v.key().1).max().unwrap_or(0) as usize;
        let mut by_vr = vec![u16::MAX; top + 1];
        for (i, v) in variables.iter().enumerate() {
            by_vr[v.key().1 as usize] = i as u16;
        }
        Ok(Self { variables, by_vr })
    }

    /// All variables, in order.
    pub fn all(&self) -> &[V] {
        &self.variables
    }

    /// The position of the variable of value reference `vr`. O(1).
    pub fn position(&self, vr: u32) -> Option<usize> {
        let i = *self.by_vr.get(vr as usize)?;
        (usize::from(i) < self.variables.len()).then_some(usize::from(i))
    }

    /// The variable of value reference `vr`. O(1).
    pub fn by_vr(&self, vr: u32) -> Option<&V> {
        self.variables.get(self.position(vr)?)
    }

    /// The variable named `name`.
    pub fn by_name(&self, name: &str) -> Option<&V> {
        self.variables.iter().find(|v| v.key().0 == name)
    }
}

/// Refuse two variables with one value reference or one name: `Err` naming both (`what`
/// is the function building the table, for the message).
pub fn check_unique<'a>(
    what: &str,
    variables: impl Iterator<Item = (&'a str, u32)>,
) -> Result<(), String> {
    let mut by_vr: std::collections::HashMap<u32, &str> = std::collections::HashMap::new();
    let mut by_name: std::collections::HashMap<&str, u32> = std::collections::HashMap::new();
    for (name, vr) in variables {
        if let Some(first) = by_vr.insert(vr, name) {
            return Err(format!(
                "{what}: value reference {vr} is declared twice, by {first} and by {name} \
                 (expected one variable per value reference)"
            ));
        }
        if let Some(first) = by_name.insert(name, vr) {
            return Err(format!(
                "{what}: variable name {name} is declared twice, with value references {first} \
                 and {vr} (expected one variable per name)"
            ));
        }
    }
    Ok(())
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
