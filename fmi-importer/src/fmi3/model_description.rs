//! A small reader of FMI 3.0 `modelDescription.xml` (quick-xml): root attributes,
//! `CoSimulation`, default experiment, log categories and the variables with their
//! `<Dimension>`s (fixed sizes only).

use std::collections::BTreeMap;

use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};

use crate::{Error, Result};

/// One FMI 3.0 variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable3 {
    /// The type element (`Float64`, `Int32`, `Boolean`, …).
    pub type_name: String,
    pub name: String,
    pub value_reference: u32,
    pub causality: String,
    pub variability: String,
    pub initial: String,
    pub start: String,
    pub unit: String,
    pub display_unit: String,
    pub min: String,
    pub max: String,
    pub description: String,
    /// Product of the `<Dimension start>`s (1 for a scalar).
    pub len: usize,
    /// Has a `<Dimension>`.
    pub array: bool,
}

/// The parts of an FMI 3.0 `modelDescription.xml` this importer reads.
#[derive(Debug, Clone, Default)]
pub struct ModelDescription3 {
    pub root: BTreeMap<String, String>,
    pub co_simulation: Option<BTreeMap<String, String>>,
    pub default_experiment: BTreeMap<String, String>,
    pub log_categories: Vec<String>,
    pub variables: Vec<Variable3>,
}

fn attrs(e: &BytesStart<'_>) -> Result<BTreeMap<String, String>> {
    let mut out = BTreeMap::new();
    for a in e.attributes() {
        let a = a.map_err(|x| Error::new(format!("modelDescription.xml: {x}")))?;
        let key = a.key.as_ref().to_string();
        let value = a
            .value
            .replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&quot;", "\"")
            .replace("&apos;", "'")
            .replace("&amp;", "&");
        out.insert(key, value);
    }
    Ok(out)
}

const TYPES: [&str; 14] = [
    "Float32",
    "Float64",
    "Int8",
    "UInt8",
    "Int16",
    "UInt16",
    "Int32",
    "UInt32",
    "Int64",
    "UInt64",
    "Boolean",
    "String",
    "Binary",
    "Enumeration",
];

impl ModelDescription3 {
    /// Parse an FMI 3.0 model description (`fmiVersion` must start with `3.`).
    pub fn parse(xml: &str) -> Result<ModelDescription3> {
        let mut md = ModelDescription3::default();
        let mut reader = Reader::from_str(xml);
        let mut stack: Vec<String> = Vec::new();
        loop {
            let event = reader
                .read_event()
                .map_err(|e| Error::new(format!("modelDescription.xml: {e}")))?;
            let (e, empty) = match &event {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(_) => {
                    stack.pop();
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let name = e.name().as_ref().to_string();
            let a = attrs(e)?;
            let parent = stack.last().map(String::as_str);
            let get = |k: &str| a.get(k).cloned().unwrap_or_default();
            match (parent, name.as_str()) {
                (None, "fmiModelDescription") => md.root = a.clone(),
                (Some("fmiModelDescription"), "CoSimulation") => md.co_simulation = Some(a.clone()),
                (Some("fmiModelDescription"), "DefaultExperiment") => {
                    md.default_experiment = a.clone()
                }
                (Some("LogCategories"), "Category") => md.log_categories.push(get("name")),
                (Some("ModelVariables"), t) if TYPES.contains(&t) => md.variables.push(Variable3 {
                    type_name: t.to_string(),
                    name: get("name"),
                    value_reference: get("valueReference").parse().map_err(|_| {
                        Error::new(format!("variable {}: bad valueReference", get("name")))
                    })?,
                    causality: a.get("causality").cloned().unwrap_or("local".into()),
                    variability: get("variability"),
                    initial: get("initial"),
                    start: get("start"),
                    unit: get("unit"),
                    display_unit: get("displayUnit"),
                    min: get("min"),
                    max: get("max"),
                    description: get("description"),
                    len: 1,
                    array: false,
                }),
                (Some(t), "Dimension") if TYPES.contains(&t) => {
                    let n: usize = get("start").parse().map_err(|_| {
                        Error::new("Dimension without a fixed start (structural parameters are not supported)")
                    })?;
                    if let Some(v) = md.variables.last_mut() {
                        v.len = if v.array { v.len * n } else { n };
                        v.array = true;
                    }
                }
                _ => {}
            }
            if !empty {
                stack.push(name);
            }
        }
        let version = md.root.get("fmiVersion").cloned().unwrap_or_default();
        if !version.starts_with("3.") {
            return Err(Error::new(format!(
                "modelDescription.xml: expected fmiVersion 3.x but was {version:?}"
            )));
        }
        Ok(md)
    }

    /// `instantiationToken`.
    pub fn token(&self) -> &str {
        self.root
            .get("instantiationToken")
            .map_or("", String::as_str)
    }

    /// `CoSimulation/@modelIdentifier`.
    pub fn model_identifier(&self) -> Option<&str> {
        self.co_simulation
            .as_ref()
            .and_then(|c| c.get("modelIdentifier"))
            .map(String::as_str)
    }

    /// The variable of a name.
    pub fn variable(&self, name: &str) -> Option<&Variable3> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The outputs, in `ModelVariables` order.
    pub fn outputs(&self) -> impl Iterator<Item = &Variable3> {
        self.variables.iter().filter(|v| v.causality == "output")
    }
}
