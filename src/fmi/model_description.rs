//! modelDescription.xml generated from the variable table ([`super::variables::VariableTable`]).
//!
//! Written with quick-xml's `Writer` (no string concatenation of markup). The GUID is derived
//! from the content: SHA-256 of the canonical XML rendered with an empty `guid`, formatted as a
//! UUID (version nibble 8, "custom"), so it changes whenever the interface changes. The output
//! is deterministic (no generation date) so the checked-in `modelDescription/modelDescription.xml`
//! can be compared byte for byte; regenerate it with
//! `OMEGA_UPDATE_MODEL_DESCRIPTION=1 cargo test --test fmi_model_description`.

use std::io;
use std::sync::OnceLock;

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use sha2::{Digest, Sha256};

use super::instance::InstanceData;
use super::tables::Fmu;
use super::variables::{Causality, Initial, Variability, Variable, VariableTable, format_real};

/// Log categories (standard names first, then project ones) with descriptions.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusWarning",
        "Messages of calls returning fmi2Warning",
    ),
    (
        "logStatusDiscard",
        "Messages of calls returning fmi2Discard",
    ),
    (
        "logStatusError",
        "Messages of calls returning fmi2Error (always reported)",
    ),
    (
        "logStatusFatal",
        "Messages of calls returning fmi2Fatal (always reported)",
    ),
    ("logAll", "Enables every category"),
    ("logFmiCalls", "Trace of FMI function calls"),
    (
        "logTension",
        "Tension allocation diagnostics (degenerate problems solved by a fallback)",
    ),
    (
        "logConditions",
        "Infeasible tension problems and capacity margins below marginWarningForce, when conditionStatus = 1 (OK)",
    ),
];

/// DefaultExperiment: start, stop, step (SPEC §9).
pub const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 86400.0, 360.0);

/// The `DefaultExperiment` element of [`DEFAULT_EXPERIMENT`] (the same in FMI 2.0 and 3.0).
pub(crate) fn write_default_experiment(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let (start, stop, step) = DEFAULT_EXPERIMENT;
    let (s0, s1, s2) = (format_real(start), format_real(stop), format_real(step));
    w.create_element("DefaultExperiment")
        .with_attribute(("startTime", s0.as_str()))
        .with_attribute(("stopTime", s1.as_str()))
        .with_attribute(("tolerance", "1E-6"))
        .with_attribute(("stepSize", s2.as_str()))
        .write_empty()?;
    Ok(())
}

/// The GUID of model `M`, derived from its variable table (content hash of the XML without
/// the GUID).
pub fn guid_of<M: Fmu>() -> &'static str {
    content_id(&M::table().guid, render_with_guid::<M>)
}

/// The identity of a model description (FMI 2.0 GUID, FMI 3.0 instantiation token), cached
/// in `cell`: the UUID of the XML `render`ed with an empty identity.
pub(crate) fn content_id(
    cell: &'static OnceLock<String>,
    render: fn(&str) -> io::Result<String>,
) -> &'static str {
    cell.get_or_init(|| uuid_of_text(&render("").unwrap_or_default()))
}

/// A whole modelDescription.xml: the declaration, the `fmiModelDescription` root of
/// `fmi_version` with the identity attribute `id` and `extra` attributes, `content` inside it.
pub(crate) fn render_document<M: Fmu>(
    fmi_version: &str,
    id: (&str, &str),
    extra: &[(&str, &str)],
    content: impl FnOnce(&mut Writer<Vec<u8>>) -> io::Result<()>,
) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    model_description_root::<M>(&mut w, fmi_version, id)
        .with_attributes(extra.iter().copied())
        .write_inner_content(|w| content(w))?;
    let mut text = String::from_utf8(w.into_inner()).map_err(io::Error::other)?;
    text.push('\n');
    Ok(text)
}

/// The attributes of a variable element both versions write, in order: `name`,
/// `valueReference`, `description` (when not empty), `declaredType` (FMI 3.0 enumerations),
/// `causality`, `variability` (explicit everywhere, M7), `initial`.
pub(crate) fn variable_attributes<'a>(
    name: &'a str,
    vr: &'a str,
    description: &'a str,
    declared_type: Option<&'a str>,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
) -> Vec<(&'a str, &'a str)> {
    let mut a = vec![("name", name), ("valueReference", vr)];
    if !description.is_empty() {
        a.push(("description", description));
    }
    a.extend(declared_type.map(|t| ("declaredType", t)));
    a.push(("causality", causality.xml_name()));
    a.push(("variability", variability.xml_name()));
    a.extend(initial.map(|i| ("initial", i.xml_name())));
    a
}

/// The type attributes both versions write, in order and when present: `unit`,
/// `displayUnit`, `min`, `max`, `start`.
pub(crate) fn type_attributes<'a>(
    unit: Option<&'a str>,
    display_unit: Option<&'a str>,
    min: Option<&'a str>,
    max: Option<&'a str>,
    start: Option<&'a str>,
) -> impl Iterator<Item = (&'a str, &'a str)> {
    let keys: [&'a str; 5] = ["unit", "displayUnit", "min", "max", "start"];
    keys.into_iter()
        .zip([unit, display_unit, min, max, start])
        .filter_map(|(k, v)| v.map(|v| (k, v)))
}

/// A UUID-formatted content hash of `text`: SHA-256, first 16 bytes, version nibble 8
/// ("custom") and the RFC 4122 variant (the GUID of FMI 2.0, the instantiation token of 3.0).
pub(crate) fn uuid_of_text(text: &str) -> String {
    let digest = Sha256::digest(text.as_bytes());
    let mut b = [0u8; 16];
    b.copy_from_slice(&digest[..16]);
    b[6] = (b[6] & 0x0f) | 0x80; // version 8 (custom)
    b[8] = (b[8] & 0x3f) | 0x80; // RFC 4122 variant
    let h =
        |r: std::ops::Range<usize>| -> String { b[r].iter().map(|x| format!("{x:02x}")).collect() };
    format!(
        "{{{}-{}-{}-{}-{}}}",
        h(0..4),
        h(4..6),
        h(6..8),
        h(8..10),
        h(10..16)
    )
}

/// The complete modelDescription.xml text of model `M`.
pub fn render_of<M: Fmu>() -> String {
    render_with_guid::<M>(guid_of::<M>()).unwrap_or_default()
}

fn attr_dependencies(deps: &[usize]) -> String {
    deps.iter()
        .map(|d| d.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// One `ModelStructure` list (`Outputs` or `InitialUnknowns`): an `Unknown` per variable with
/// its 1-based index and `dependencies` (M13).
fn write_unknowns<M: Fmu>(
    w: &mut Writer<Vec<u8>>,
    list: &str,
    table: &VariableTable<M>,
    unknowns: &[&Variable<M>],
    dependencies: fn(&VariableTable<M>, &Variable<M>) -> Vec<usize>,
) -> io::Result<()> {
    w.create_element(list).write_inner_content(|w| {
        for v in unknowns {
            let index = table.index_of(v).to_string();
            let deps = attr_dependencies(&dependencies(table, v));
            w.create_element("Unknown")
                .with_attribute(("index", index.as_str()))
                .with_attribute(("dependencies", deps.as_str()))
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_variable<M: Fmu>(
    w: &mut Writer<Vec<u8>>,
    v: &Variable<M>,
    defaults: &InstanceData<M>,
) -> io::Result<()> {
    let vr = v.vr.to_string();
    let attributes = variable_attributes(
        &v.name,
        &vr,
        &v.description,
        None,
        v.causality,
        v.variability,
        v.initial,
    );
    let start = defaults.start_value_text(v);
    let (min, max) = (v.min.map(format_real), v.max.map(format_real));
    w.create_element("ScalarVariable")
        .with_attributes(attributes)
        .write_inner_content(|w| {
            w.create_element(v.var_type.xml_name())
                .with_attributes(type_attributes(
                    v.unit,
                    v.display_unit,
                    min.as_deref(),
                    max.as_deref(),
                    start.as_deref(),
                ))
                .write_empty()?;
            Ok(())
        })?;
    Ok(())
}

/// `UnitDefinitions` from the model's units (the same element in FMI 2.0 and 3.0).
pub(crate) fn write_unit_definitions<M: Fmu>(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for u in M::units() {
                let Some(name) = u.fmi_name() else { continue };
                w.create_element("Unit")
                    .with_attribute(("name", name))
                    .write_inner_content(|w| {
                        let mut b = w.create_element("BaseUnit");
                        let exponents: Vec<(&str, String)> = crate::model::units::BASE_UNITS
                            .into_iter()
                            .zip(u.base_exponents())
                            .filter(|(_, e)| *e != 0)
                            .map(|(k, e)| (k, e.to_string()))
                            .collect();
                        for (k, e) in &exponents {
                            b = b.with_attribute((*k, e.as_str()));
                        }
                        b.write_empty()?;
                        for d in u.display_units() {
                            let f = format_real(d.factor());
                            w.create_element("DisplayUnit")
                                .with_attribute(("name", d.fmi_name()))
                                .with_attribute(("factor", f.as_str()))
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

/// `LogCategories` ([`LOG_CATEGORIES`]; the same element in FMI 2.0 and 3.0, whose
/// descriptions name `fmi3*` statuses when `fmi3`).
pub(crate) fn write_log_categories(w: &mut Writer<Vec<u8>>, fmi3: bool) -> io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for (name, description) in LOG_CATEGORIES {
            let description = if fmi3 {
                description.replace("fmi2", "fmi3")
            } else {
                description.to_string()
            };
            w.create_element("Category")
                .with_attribute(("name", *name))
                .with_attribute(("description", description.as_str()))
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

/// The `fmiModelDescription` element with the attributes both FMI versions share; `id` is
/// the version's identity attribute (`guid` in FMI 2.0, `instantiationToken` in FMI 3.0).
pub(crate) fn model_description_root<'w, M: Fmu>(
    w: &'w mut Writer<Vec<u8>>,
    fmi_version: &str,
    id: (&str, &str),
) -> quick_xml::writer::ElementWriter<'w, Vec<u8>> {
    w.create_element("fmiModelDescription")
        .with_attribute(("fmiVersion", fmi_version))
        .with_attribute(("modelName", M::MODEL_NAME))
        .with_attribute(id)
        .with_attribute(("description", M::DESCRIPTION))
        .with_attribute(("author", "omega-cable contributors"))
        .with_attribute(("version", env!("CARGO_PKG_VERSION")))
        .with_attribute(("copyright", "omega-cable contributors"))
        .with_attribute(("license", "MIT OR Apache-2.0"))
        .with_attribute((
            "generationTool",
            concat!("omega-cable ", env!("CARGO_PKG_VERSION")),
        ))
        .with_attribute(("variableNamingConvention", "structured"))
}

fn render_with_guid<M: Fmu>(guid: &str) -> io::Result<String> {
    let defaults = InstanceData::<M>::instantiated();
    let table = M::table();
    let derivatives = if M::PROVIDES_DIRECTIONAL_DERIVATIVE {
        "true"
    } else {
        "false"
    };
    let extra = [("numberOfEventIndicators", "0")];
    render_document::<M>("2.0", ("guid", guid), &extra, |w| {
        // Model Exchange and co-simulation from the same binary and instance core (zero
        // continuous states, zero event indicators: numberOfEventIndicators="0", no Derivatives)
        w.create_element("ModelExchange")
            .with_attribute(("modelIdentifier", M::MODEL_IDENTIFIER))
            .with_attribute(("needsExecutionTool", "false"))
            .with_attribute(("completedIntegratorStepNotNeeded", "false"))
            .with_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"))
            .with_attribute(("canNotUseMemoryManagementFunctions", "true"))
            .with_attribute(("canGetAndSetFMUstate", "true"))
            .with_attribute(("canSerializeFMUstate", "true"))
            .with_attribute(("providesDirectionalDerivative", derivatives))
            .write_empty()?;
        w.create_element("CoSimulation")
            .with_attribute(("modelIdentifier", M::MODEL_IDENTIFIER))
            .with_attribute(("needsExecutionTool", "false"))
            .with_attribute(("canHandleVariableCommunicationStepSize", "true"))
            .with_attribute(("canInterpolateInputs", "false"))
            .with_attribute(("maxOutputDerivativeOrder", "0"))
            .with_attribute(("canRunAsynchronuously", "false"))
            .with_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"))
            .with_attribute(("canNotUseMemoryManagementFunctions", "true"))
            .with_attribute(("canGetAndSetFMUstate", "true"))
            .with_attribute(("canSerializeFMUstate", "true"))
            .with_attribute(("providesDirectionalDerivative", derivatives))
            .write_empty()?;
        write_unit_definitions::<M>(w)?;
        write_log_categories(w, false)?;
        write_default_experiment(w)?;
        w.create_element("ModelVariables")
            .write_inner_content(|w| {
                for v in table.variables() {
                    let index = table.index_of(v).to_string();
                    w.write_event(Event::Comment(quick_xml::events::BytesText::new(&format!(
                        " index {index} "
                    ))))?;
                    write_variable(w, v, &defaults)?;
                }
                Ok(())
            })?;
        w.create_element("ModelStructure")
            .write_inner_content(|w| {
                let outputs: Vec<&Variable<M>> = table
                    .variables()
                    .iter()
                    .filter(|v| v.causality == Causality::Output)
                    .collect();
                write_unknowns(
                    w,
                    "Outputs",
                    table,
                    &outputs,
                    VariableTable::output_dependencies,
                )?;
                // InitialUnknowns = outputs with initial calculated (no calculatedParameters, no
                // Derivatives), ascending by index (M12)
                let mut initial: Vec<&Variable<M>> = outputs
                    .iter()
                    .copied()
                    .filter(|v| v.initial == Some(super::variables::Initial::Calculated))
                    .collect();
                initial.sort_by_key(|v| table.index_of(v));
                write_unknowns(
                    w,
                    "InitialUnknowns",
                    table,
                    &initial,
                    VariableTable::initial_dependencies,
                )?;
                Ok(())
            })?;
        Ok(())
    })
}
