//! The FMI 3.0 variable table, **derived** from the FMI 2.0 one ([`crate::fmi::variables`]),
//! which itself derives from the model's parameter, input and output tables: every table entry
//! is ONE FMI 3.0 variable; an entry with several components (a per-cable quantity, a 3-vector,
//! the cable temperatures) is an array with `<Dimension start="n"/>` (`cable.length[8]`,
//! `externalForce[3]`, `concentratorInertia[3]`), a one-component entry a scalar.
//!
//! Nothing is declared here: names come from the tables (`cable[#].length` → `cable.length`,
//! `externalForce[#]` → `externalForce`), the value reference of a variable is the FMI 2.0
//! value reference of its first element (so scalars keep theirs), the element order is the
//! component order, and every attribute (type, causality, variability, unit, range, start) is
//! the one of the FMI 2.0 elements. Get/set go through the elements' FMI 2.0 accessors
//! ([`Variable3::elements`]), so both interfaces read and write the same instance data the same
//! way. FMI 2.0 Real/Integer/Boolean become Float64/Int32/Boolean.
//!
//! `ModelStructure` dependencies are the FMI 2.0 ones mapped to the FMI 3.0 variables that
//! contain them (a dependency on any element of an input array is a dependency on the array).

use std::sync::OnceLock;

use crate::fmi::model::FmuModel;
use crate::fmi::variables::{
    Accessor, Causality, Indexed, Initial, Keyed, VarType, Variability, Variable, VariableTable,
};
use crate::model::parameters::ParameterKind;
use crate::model::table::Choice;

/// The FMI 3.0 type of a variable: FMI 2.0 Real → `Float64`, Boolean → `Boolean`, an Integer
/// parameter with named choices (allocator, gravity model) → `Enumeration` (accessed with
/// `fmi3Get/SetInt64`, FMI 3.0 §2.4.7.4), any other Integer → `Int32`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type3 {
    Float64,
    Int32,
    Enumeration,
    Boolean,
}

impl Type3 {
    /// The XML element name.
    pub fn xml_name(self) -> &'static str {
        match self {
            Type3::Float64 => "Float64",
            Type3::Int32 => "Int32",
            Type3::Enumeration => "Enumeration",
            Type3::Boolean => "Boolean",
        }
    }
}

/// An `<EnumerationType>` of `<TypeDefinitions>`: its name and items.
#[derive(Debug, Clone, Copy)]
pub struct EnumerationType {
    pub name: &'static str,
    pub choices: &'static [Choice],
}

/// One FMI 3.0 variable (scalar or array).
#[derive(Debug)]
pub struct Variable3<M: FmuModel + 'static> {
    pub name: String,
    pub vr: u32,
    pub var_type: VarType,
    /// The FMI 3.0 type.
    pub type3: Type3,
    /// `declaredType` of an `Enumeration`.
    pub enumeration: Option<EnumerationType>,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: String,
    /// `<Dimension start="elements.len()"/>` (false for scalars).
    pub array: bool,
    /// The FMI 2.0 scalar variable of each element, in element order.
    pub elements: Vec<&'static Variable<M>>,
}

impl<M: FmuModel> Keyed for Variable3<M> {
    fn key(&self) -> (&str, u32) {
        (&self.name, self.vr)
    }
}

impl<M: FmuModel> Variable3<M> {
    /// Number of scalar values (1 for a scalar).
    pub fn len(&self) -> usize {
        self.elements.len()
    }
    /// Never true (every variable has at least one element).
    pub fn is_empty(&self) -> bool {
        self.elements.is_empty()
    }
    /// The FMI 3.0 type name (`Float64`, `Int32`, `Enumeration`, `Boolean`).
    pub fn type_name(&self) -> &'static str {
        self.type3.xml_name()
    }
}

/// The declared type name of a choice parameter: its FMI name capitalized
/// (`allocator` → `Allocator`).
fn type_name_of(fmi_name: &'static str) -> &'static str {
    let mut c = fmi_name.chars();
    let name = match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    };
    Box::leak(name.into_boxed_str())
}

/// The FMI 3.0 variables of a model (built once per process, see `tables::Fmu::table3`).
pub struct Table3<M: FmuModel + 'static> {
    variables: Indexed<Variable3<M>>,
    /// Position in `variables` of the variable holding an FMI 2.0 value reference.
    owner: Vec<u16>,
    /// The FMI 2.0 table the variables are grouped from.
    table2: &'static VariableTable<M>,
    pub(crate) token: OnceLock<String>,
}

fn array_text(description: &str, parameter: bool) -> String {
    if parameter {
        description.replace('@', "xx/yy/zz")
    } else {
        description.replace('#', "j").replace('@', "X_b/Y_b/Z_b")
    }
}

impl<M: FmuModel> Table3<M> {
    /// Group the FMI 2.0 variables of `t2` (the table of `M`) by table entry.
    ///
    /// # Panics
    /// If two FMI 3.0 variables share a name or a value reference (an array name equal to
    /// another entry's, see `variables::check_unique`): built once, at the first use.
    #[allow(clippy::panic)] // a broken declaration must stop every use of the table
    pub fn build(t2: &'static VariableTable<M>) -> Self {
        let mut groups: Vec<(String, String, bool, Vec<u32>)> = Vec::new();
        groups.push(("time".into(), String::new(), false, vec![0]));
        for p in M::parameters() {
            let vrs = (0..p.len()).map(|k| p.value_reference + k as u32).collect();
            let array = p.len() > 1;
            let d = if array {
                array_text(p.description, true)
            } else {
                p.component_description(0)
            };
            groups.push((p.fmi_name.to_string(), d, array, vrs));
        }
        for i in M::inputs() {
            let vrs = (0..i.len).map(|k| i.value_reference + k as u32).collect();
            let array = i.fmi_name.contains('#');
            let d = if array {
                array_text(i.description, false)
            } else {
                crate::model::table::component_text(i.description, 0)
            };
            groups.push((i.fmi_name.replace("[#]", ""), d, array, vrs));
        }
        for o in M::outputs() {
            let vrs = (0..o.len())
                .map(|k| o.component_value_reference(k))
                .collect();
            let array = o.fmi_name.contains('#');
            let d = if array {
                array_text(o.description, false)
            } else {
                o.component_description(0)
            };
            groups.push((o.fmi_name.replace("[#]", ""), d, array, vrs));
        }
        let mut variables = Vec::with_capacity(groups.len());
        for (name, description, array, vrs) in groups {
            let elements: Vec<&'static Variable<M>> =
                vrs.iter().filter_map(|&vr| t2.by_vr(vr)).collect();
            let Some(first) = elements.first() else {
                continue;
            };
            // the tables' texts name FMI 2.0 statuses (`fmi2Error`); this interface's are fmi3*
            let description = if first.causality == Causality::Independent {
                first.description.clone()
            } else {
                description.replace("fmi2", "fmi3")
            };
            let enumeration = match first.accessor {
                Accessor::Parameter(spec, _) => match spec.kind {
                    ParameterKind::Choice(choices) => Some(EnumerationType {
                        name: type_name_of(spec.fmi_name),
                        choices,
                    }),
                    _ => None,
                },
                _ => None,
            };
            let type3 = match (first.var_type, enumeration) {
                (VarType::Real, _) => Type3::Float64,
                (VarType::Boolean, _) => Type3::Boolean,
                (VarType::Integer, Some(_)) => Type3::Enumeration,
                (VarType::Integer, None) => Type3::Int32,
            };
            variables.push(Variable3 {
                name,
                vr: first.vr,
                var_type: first.var_type,
                type3,
                enumeration,
                causality: first.causality,
                variability: first.variability,
                initial: first.initial,
                unit: first.unit,
                display_unit: first.display_unit,
                min: first.min,
                max: first.max,
                description,
                array,
                elements,
            });
        }
        let variables = match Indexed::new("Table3::build", variables) {
            Ok(v) => v,
            Err(e) => panic!("{e}"),
        };
        let top2 = t2.variables().iter().map(|v| v.vr).max().unwrap_or(0) as usize;
        let mut owner = vec![u16::MAX; top2 + 1];
        for (i, v) in variables.all().iter().enumerate() {
            for e in &v.elements {
                owner[e.vr as usize] = i as u16;
            }
        }
        Self {
            variables,
            owner,
            table2: t2,
            token: OnceLock::new(),
        }
    }

    /// All variables in `ModelVariables` order.
    pub fn variables(&self) -> &[Variable3<M>] {
        self.variables.all()
    }

    /// The variable of an FMI 3.0 value reference. O(1).
    pub fn by_vr(&self, vr: u32) -> Option<&Variable3<M>> {
        self.variables.by_vr(vr)
    }

    /// The enumeration types of the variables (`<TypeDefinitions>`), each once, in order.
    pub fn enumeration_types(&self) -> Vec<EnumerationType> {
        let mut out: Vec<EnumerationType> = Vec::new();
        for e in self.variables.all().iter().filter_map(|v| v.enumeration) {
            if !out.iter().any(|x| x.name == e.name) {
                out.push(e);
            }
        }
        out
    }

    /// The variable of a name.
    pub fn by_name(&self, name: &str) -> Option<&Variable3<M>> {
        self.variables.by_name(name)
    }

    /// The FMI 3.0 variable holding the FMI 2.0 variable `v`.
    fn owner_of(&self, v: &Variable<M>) -> Option<&Variable3<M>> {
        let i = *self.owner.get(v.vr as usize)?;
        self.variables.all().get(usize::from(i))
    }

    fn map_dependencies(
        &self,
        v: &Variable3<M>,
        f: fn(&VariableTable<M>, &Variable<M>) -> Vec<usize>,
    ) -> Vec<u32> {
        let t2 = self.table2;
        let mut out: Vec<u32> = Vec::new();
        for e in &v.elements {
            for index in f(t2, e) {
                let Some(dep) = t2.variables().get(index.wrapping_sub(1)) else {
                    continue;
                };
                if let Some(d3) = self.owner_of(dep)
                    && !out.contains(&d3.vr)
                {
                    out.push(d3.vr);
                }
            }
        }
        // ModelVariables order (the FMI 2.0 order of the first elements)
        out.sort_by_key(|vr| self.variables.position(*vr).unwrap_or(usize::MAX));
        out
    }

    /// Value references of the knowns an output depends on at communication points
    /// (`<Output dependencies>`).
    pub fn output_dependencies(&self, v: &Variable3<M>) -> Vec<u32> {
        self.map_dependencies(v, VariableTable::output_dependencies)
    }

    /// Value references of the knowns an output depends on in Initialization Mode
    /// (`<InitialUnknown dependencies>`).
    pub fn initial_dependencies(&self, v: &Variable3<M>) -> Vec<u32> {
        self.map_dependencies(v, VariableTable::initial_dependencies)
    }
}
