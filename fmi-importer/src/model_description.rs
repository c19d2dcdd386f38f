//! A small reader of FMI 2.0 `modelDescription.xml` (quick-xml), used by `fmu-build` (to check
//! the generated XML and document the variables) and by [`crate::Fmu`] (to find the binary by
//! `modelIdentifier` and value references by name, exactly as an importer does).
//!
//! Only what packaging and importing need is read: the root attributes, the co-simulation
//! capabilities, the default experiment, the unit definitions and the scalar variables.

use std::collections::BTreeMap;

use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};

/// The type element of a scalar variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum VariableType {
    /// `<Real>`
    Real,
    /// `<Integer>`
    Integer,
    /// `<Boolean>`
    Boolean,
    /// `<String>`
    String,
    /// `<Enumeration>`
    Enumeration,
}

impl VariableType {
    /// The element name.
    pub fn as_str(self) -> &'static str {
        match self {
            VariableType::Real => "Real",
            VariableType::Integer => "Integer",
            VariableType::Boolean => "Boolean",
            VariableType::String => "String",
            VariableType::Enumeration => "Enumeration",
        }
    }
}

/// One `<ScalarVariable>`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    /// `name` (structured naming, e.g. `cable[1].tension`).
    pub name: String,
    /// `valueReference`.
    pub value_reference: u32,
    /// `description` (empty if absent).
    pub description: String,
    /// `causality` (default `local`).
    pub causality: String,
    /// `variability` (default `continuous`).
    pub variability: String,
    /// `initial` (empty if absent).
    pub initial: String,
    /// The type element.
    pub var_type: VariableType,
    /// `start` of the type element (empty if absent).
    pub start: String,
    /// `unit` of the type element (empty if absent).
    pub unit: String,
    /// `displayUnit` of the type element (empty if absent).
    pub display_unit: String,
    /// `min` of the type element (empty if absent).
    pub min: String,
    /// `max` of the type element (empty if absent).
    pub max: String,
}

/// A `<Unit>` of `<UnitDefinitions>`: name, base-unit exponents and display units.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct UnitDefinition {
    /// `name`.
    pub name: String,
    /// `BaseUnit` attributes as written (e.g. `kg=1 m=1 s=-2`).
    pub base_unit: String,
    /// Display units as `name (factor, offset)`.
    pub display_units: Vec<String>,
}

/// The parts of a modelDescription.xml that packaging and importing use.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelDescription {
    /// Root attributes of `<fmiModelDescription>` (fmiVersion, modelName, guid, …).
    pub root: BTreeMap<String, String>,
    /// Attributes of `<CoSimulation>` (modelIdentifier, capability flags); `None` if absent.
    pub co_simulation: Option<BTreeMap<String, String>>,
    /// Attributes of `<ModelExchange>`, if present.
    pub model_exchange: Option<BTreeMap<String, String>>,
    /// Attributes of `<DefaultExperiment>`.
    pub default_experiment: BTreeMap<String, String>,
    /// `<UnitDefinitions>`.
    pub units: Vec<UnitDefinition>,
    /// `<LogCategories>` names.
    pub log_categories: Vec<String>,
    /// `<ModelVariables>` in document order (index = position + 1).
    pub variables: Vec<ScalarVariable>,
}

/// Why a modelDescription.xml could not be read.
#[derive(Debug)]
pub struct ParseError(pub String);

impl std::fmt::Display for ParseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "modelDescription.xml: {}", self.0)
    }
}

impl std::error::Error for ParseError {}

fn attributes(e: &BytesStart<'_>) -> Result<BTreeMap<String, String>, ParseError> {
    let mut map = BTreeMap::new();
    for attr in e.attributes() {
        let attr = attr.map_err(|err| ParseError(format!("bad attribute: {err}")))?;
        let key = attr.key.into_inner().to_string();
        let value = attr
            .normalized_value(quick_xml::XmlVersion::Implicit1_0)
            .map_err(|err| ParseError(format!("bad attribute value of {key}: {err}")))?
            .into_owned();
        map.insert(key, value);
    }
    Ok(map)
}

impl ModelDescription {
    /// Parse the XML text (must be well formed).
    pub fn parse(xml: &str) -> Result<Self, ParseError> {
        let mut reader = Reader::from_str(xml);
        let mut md = ModelDescription::default();
        let mut stack: Vec<String> = Vec::new();
        let mut current: Option<ScalarVariable> = None;
        let mut saw_root = false;
        loop {
            let event = reader.read_event().map_err(|err| {
                ParseError(format!(
                    "not well formed at byte {}: {err}",
                    reader.buffer_position()
                ))
            })?;
            let (e, empty) = match &event {
                Event::Start(e) => (e.clone(), false),
                Event::Empty(e) => (e.clone(), true),
                Event::End(_) => {
                    let name = stack.pop().unwrap_or_default();
                    if name == "ScalarVariable" {
                        match current.take() {
                            Some(v) => md.variables.push(v),
                            None => return Err(ParseError("unbalanced ScalarVariable".into())),
                        }
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let name = e.name().into_inner().to_string();
            let attrs = attributes(&e)?;
            let parent = stack.last().map(String::as_str).unwrap_or("");
            match (parent, name.as_str()) {
                ("", "fmiModelDescription") => {
                    saw_root = true;
                    md.root = attrs;
                }
                ("fmiModelDescription", "CoSimulation") => md.co_simulation = Some(attrs),
                ("fmiModelDescription", "ModelExchange") => md.model_exchange = Some(attrs),
                ("fmiModelDescription", "DefaultExperiment") => md.default_experiment = attrs,
                ("UnitDefinitions", "Unit") => md.units.push(UnitDefinition {
                    name: attrs.get("name").cloned().unwrap_or_default(),
                    ..UnitDefinition::default()
                }),
                ("Unit", "BaseUnit") => {
                    if let Some(unit) = md.units.last_mut() {
                        unit.base_unit = attrs
                            .iter()
                            .map(|(k, v)| format!("{k}={v}"))
                            .collect::<Vec<_>>()
                            .join(" ");
                    }
                }
                ("Unit", "DisplayUnit") => {
                    if let Some(unit) = md.units.last_mut() {
                        let get = |k: &str| attrs.get(k).cloned().unwrap_or_default();
                        unit.display_units.push(format!(
                            "{} (factor {}, offset {})",
                            get("name"),
                            attrs.get("factor").map_or("1", String::as_str),
                            attrs.get("offset").map_or("0", String::as_str)
                        ));
                    }
                }
                ("LogCategories", "Category") => {
                    md.log_categories
                        .push(attrs.get("name").cloned().unwrap_or_default());
                }
                ("ModelVariables", "ScalarVariable") => {
                    let get = |k: &str| attrs.get(k).cloned().unwrap_or_default();
                    let vr = get("valueReference");
                    let value_reference = vr.parse::<u32>().map_err(|_| {
                        ParseError(format!(
                            "ScalarVariable {}: valueReference {vr:?} is not a u32",
                            get("name")
                        ))
                    })?;
                    current = Some(ScalarVariable {
                        name: get("name"),
                        value_reference,
                        description: get("description"),
                        causality: attrs
                            .get("causality")
                            .cloned()
                            .unwrap_or_else(|| "local".into()),
                        variability: attrs
                            .get("variability")
                            .cloned()
                            .unwrap_or_else(|| "continuous".into()),
                        initial: get("initial"),
                        var_type: VariableType::Real,
                        start: String::new(),
                        unit: String::new(),
                        display_unit: String::new(),
                        min: String::new(),
                        max: String::new(),
                    });
                }
                ("ScalarVariable", ty) => {
                    let var_type = match ty {
                        "Real" => VariableType::Real,
                        "Integer" => VariableType::Integer,
                        "Boolean" => VariableType::Boolean,
                        "String" => VariableType::String,
                        "Enumeration" => VariableType::Enumeration,
                        _ => {
                            return Err(ParseError(format!(
                                "unexpected element <{ty}> in ScalarVariable"
                            )));
                        }
                    };
                    if let Some(v) = current.as_mut() {
                        let get = |k: &str| attrs.get(k).cloned().unwrap_or_default();
                        v.var_type = var_type;
                        v.start = get("start");
                        v.unit = get("unit");
                        v.display_unit = get("displayUnit");
                        v.min = get("min");
                        v.max = get("max");
                    }
                }
                _ => {}
            }
            if empty {
                if name == "ScalarVariable" {
                    return Err(ParseError(
                        "ScalarVariable without a type element".to_string(),
                    ));
                }
            } else {
                stack.push(name);
            }
        }
        if !saw_root {
            return Err(ParseError("no <fmiModelDescription> root element".into()));
        }
        Ok(md)
    }

    /// The variable with this name.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// A root attribute (empty if absent).
    pub fn root_attr(&self, key: &str) -> &str {
        self.root.get(key).map_or("", String::as_str)
    }

    /// `guid` of the root element (empty if absent).
    pub fn guid(&self) -> &str {
        self.root_attr("guid")
    }

    /// `CoSimulation/@modelIdentifier` (else `ModelExchange/@modelIdentifier`): the base name
    /// of the binary this importer loads.
    pub fn model_identifier(&self) -> Option<&str> {
        self.co_simulation
            .as_ref()
            .or(self.model_exchange.as_ref())
            .and_then(|cs| cs.get("modelIdentifier"))
            .map(String::as_str)
    }

    /// `ModelExchange/@modelIdentifier`, if the FMU supports Model Exchange.
    pub fn model_exchange_identifier(&self) -> Option<&str> {
        self.model_exchange
            .as_ref()
            .and_then(|me| me.get("modelIdentifier"))
            .map(String::as_str)
    }

    /// The value reference of the variable with this name.
    pub fn value_reference(&self, name: &str) -> Option<u32> {
        self.variable(name).map(|v| v.value_reference)
    }

    /// The variables with `causality="output"`, in document order.
    pub fn outputs(&self) -> impl Iterator<Item = &ScalarVariable> {
        self.variables.iter().filter(|v| v.causality == "output")
    }
}
