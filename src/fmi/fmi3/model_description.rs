//! The FMI 3.0 `modelDescription.xml`, generated from the FMI 3.0 variable table
//! ([`super::variables::Table3`], itself derived from the parameter/input/output tables) with
//! quick-xml's `Writer`, like the FMI 2.0 one ([`crate::fmi::model_description`], whose unit
//! definitions, log categories and default experiment it shares). The `instantiationToken` is
//! the content hash of the XML rendered with an empty token, so it changes whenever the
//! interface changes and differs from the FMI 2.0 GUID (an FMU state of one interface is
//! refused by the other). Deterministic; the checked-in copy is
//! `modelDescription/fmi3/<modelIdentifier>.xml`, regenerate it with
//! `OMEGA_UPDATE_MODEL_DESCRIPTION=1 cargo test --test fmi3_model_description`.

use std::io;

use quick_xml::Writer;
use quick_xml::events::{BytesText, Event};

use super::variables::Variable3;
use crate::fmi::instance::InstanceData;
use crate::fmi::model_description::{
    content_id, render_document, type_attributes, variable_attributes, write_default_experiment,
    write_log_categories, write_unit_definitions,
};
use crate::fmi::tables::Fmu;
use crate::fmi::variables::{Causality, Initial, format_real};

/// The instantiation token of model `M` (content hash of its FMI 3.0 XML without the token).
pub fn token_of<M: Fmu>() -> &'static str {
    content_id(&M::table3().token, render_with_token::<M>)
}

/// The complete FMI 3.0 modelDescription.xml text of model `M`.
pub fn render_of<M: Fmu>() -> String {
    render_with_token::<M>(token_of::<M>()).unwrap_or_default()
}

fn vr_list(vrs: &[u32]) -> String {
    vrs.iter()
        .map(|v| v.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// The start attribute: the elements' start values, space separated (FMI 3.0 arrays).
fn start_text<M: Fmu>(v: &Variable3<M>, defaults: &InstanceData<M>) -> Option<String> {
    let parts: Option<Vec<String>> = v
        .elements
        .iter()
        .map(|e| defaults.start_value_text(e))
        .collect();
    parts.map(|p| p.join(" "))
}

fn write_variable<M: Fmu>(
    w: &mut Writer<Vec<u8>>,
    v: &Variable3<M>,
    defaults: &InstanceData<M>,
) -> io::Result<()> {
    let vr = v.vr.to_string();
    let (min, max) = (v.min.map(format_real), v.max.map(format_real));
    let start = start_text(v, defaults);
    let e = w
        .create_element(v.type_name())
        .with_attributes(variable_attributes(
            &v.name,
            &vr,
            &v.description,
            v.enumeration.map(|t| t.name),
            v.causality,
            v.variability,
            v.initial,
        ))
        .with_attributes(type_attributes(
            v.unit,
            v.display_unit,
            min.as_deref(),
            max.as_deref(),
            start.as_deref(),
        ));
    if v.array {
        let n = v.len().to_string();
        e.write_inner_content(|w| {
            w.create_element("Dimension")
                .with_attribute(("start", n.as_str()))
                .write_empty()?;
            Ok(())
        })?;
    } else {
        e.write_empty()?;
    }
    Ok(())
}

fn write_unknown(w: &mut Writer<Vec<u8>>, element: &str, vr: u32, deps: &[u32]) -> io::Result<()> {
    let (vr, deps) = (vr.to_string(), vr_list(deps));
    w.create_element(element)
        .with_attribute(("valueReference", vr.as_str()))
        .with_attribute(("dependencies", deps.as_str()))
        .write_empty()?;
    Ok(())
}

fn render_with_token<M: Fmu>(token: &str) -> io::Result<String> {
    let defaults = InstanceData::<M>::instantiated();
    let table = M::table3();
    render_document::<M>("3.0", ("instantiationToken", token), &[], |w| {
        w.create_element("CoSimulation")
            .with_attribute(("modelIdentifier", M::MODEL_IDENTIFIER))
            .with_attribute(("needsExecutionTool", "false"))
            .with_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"))
            .with_attribute(("canGetAndSetFMUState", "true"))
            .with_attribute(("canSerializeFMUState", "true"))
            .with_attribute((
                "providesDirectionalDerivatives",
                if M::PROVIDES_DIRECTIONAL_DERIVATIVE {
                    "true"
                } else {
                    "false"
                },
            ))
            .with_attribute(("providesAdjointDerivatives", "false"))
            .with_attribute(("canHandleVariableCommunicationStepSize", "true"))
            .with_attribute(("maxOutputDerivativeOrder", "0"))
            .with_attribute(("providesIntermediateUpdate", "false"))
            .with_attribute(("mightReturnEarlyFromDoStep", "false"))
            .with_attribute(("canReturnEarlyAfterIntermediateUpdate", "false"))
            .with_attribute(("hasEventMode", "false"))
            .write_empty()?;
        write_unit_definitions::<M>(w)?;
        let enums = table.enumeration_types();
        if !enums.is_empty() {
            w.create_element("TypeDefinitions")
                .write_inner_content(|w| {
                    for t in &enums {
                        w.create_element("EnumerationType")
                            .with_attribute(("name", t.name))
                            .write_inner_content(|w| {
                                for c in t.choices {
                                    let value = c.code.to_string();
                                    w.create_element("Item")
                                        .with_attribute(("name", c.label))
                                        .with_attribute(("value", value.as_str()))
                                        .with_attribute(("description", c.description))
                                        .write_empty()?;
                                }
                                Ok(())
                            })?;
                    }
                    Ok(())
                })?;
        }
        write_log_categories(w, true)?;
        write_default_experiment(w)?;
        w.create_element("ModelVariables")
            .write_inner_content(|w| {
                for v in table.variables() {
                    if v.array {
                        w.write_event(Event::Comment(BytesText::new(&format!(
                            " {}[{}] ",
                            v.name,
                            v.len()
                        ))))?;
                    }
                    write_variable(w, v, &defaults)?;
                }
                Ok(())
            })?;
        w.create_element("ModelStructure")
            .write_inner_content(|w| {
                let outputs: Vec<&Variable3<M>> = table
                    .variables()
                    .iter()
                    .filter(|v| v.causality == Causality::Output)
                    .collect();
                for v in &outputs {
                    write_unknown(w, "Output", v.vr, &table.output_dependencies(v))?;
                }
                for v in outputs
                    .iter()
                    .filter(|v| v.initial == Some(Initial::Calculated))
                {
                    write_unknown(w, "InitialUnknown", v.vr, &table.initial_dependencies(v))?;
                }
                Ok(())
            })?;
        Ok(())
    })
}
