//! The station `target/systems/OmegaStation.ssp` (SSP 1.0): `SystemStructure.ssd`, the
//! environment's parameter set as an external `.ssv`, and the two FMI 2.0 FMUs just built.
//!
//! The SSD is derived from the FMUs' own variable tables, as their `modelDescription.xml`
//! declares them (read out of the very archives the SSP embeds): connector names, types and
//! units are the FMI variables', the `ssd:Units` block holds the unit definitions of the units
//! the connectors use, the connections join every environment output to the cable input of the
//! same name (W_ext), and the default experiment and master step are the FMUs' own
//! `DefaultExperiment`. A new output, input or cable count changes the FMUs' XML and, through
//! it, the SSD: nothing here names a variable of either model.
//!
//! **Which connectors the SSD exposes** is decided in one place, [`exposed`], by the role of a
//! variable:
//! - every output of both FMUs;
//! - an input only where a connection feeds it: fmpy's `simulate_ssp` writes every input
//!   connector at each step, 0 where nothing is connected, which would override an input's
//!   start value (the cable temperatures, for instance);
//! - the parameters the station's parameter set assigns ([`STATION_PARAMETER`]).

use std::collections::BTreeSet;
use std::fmt::Write as _;
use std::io::Read;

use fmi_importer::ModelDescription;
use fmi_importer::model_description::{ScalarVariable, UnitDefinition, VariableType};
use omega_cable::fmi::cable::CableFmu;
use omega_cable::fmi::environment::EnvironmentFmu;
use omega_cable::fmi::model::FmuModel;

use crate::archive::{Entry, write_zip};
use crate::paths::Paths;
use crate::{Error, esc};

/// The environment parameter the station's parameter sets assign (one set per value, the
/// SSV [`station_ssv`]): the reaction mode of the rest of the station (SPEC 10).
pub const STATION_PARAMETER: &str = "reactionMode";

/// One component of the station: its name in the SSD, its `modelIdentifier` and its FMI 2.0
/// model description.
pub struct Component<'a> {
    pub name: &'static str,
    pub id: &'static str,
    pub md: &'a ModelDescription,
}

/// The connectors of `c` in the SSD, in `ModelVariables` order (see the module documentation):
/// its outputs, its inputs in `connected_inputs`, its parameters in `parameters`.
pub fn exposed<'a>(
    c: &Component<'a>,
    connected_inputs: &BTreeSet<&str>,
    parameters: &[&str],
) -> Vec<&'a ScalarVariable> {
    c.md.variables
        .iter()
        .filter(|v| match v.causality.as_str() {
            "output" => true,
            "input" => connected_inputs.contains(v.name.as_str()),
            "parameter" => parameters.contains(&v.name.as_str()),
            _ => false,
        })
        .collect()
}

/// The connections `from` → `to`, name to name: every output of `from` whose name is an input
/// of `to` (same type and unit, else an error), in `from`'s order.
pub fn connections<'a>(from: &Component<'a>, to: &Component<'_>) -> Result<Vec<&'a str>, Error> {
    let mut out = Vec::new();
    for o in from.md.variables.iter().filter(|v| v.causality == "output") {
        let Some(i) = to
            .md
            .variables
            .iter()
            .find(|v| v.causality == "input" && v.name == o.name)
        else {
            continue;
        };
        if (o.var_type, &o.unit) != (i.var_type, &i.unit) {
            return Err(format!(
                "SSD: {}.{} ({} {:?}) cannot feed {}.{} ({} {:?}): expected the same type and unit",
                from.name,
                o.name,
                o.var_type.as_str(),
                o.unit,
                to.name,
                i.name,
                i.var_type.as_str(),
                i.unit
            )
            .into());
        }
        out.push(o.name.as_str());
    }
    if out.is_empty() {
        return Err(format!(
            "SSD: no output of {} is an input of {} (expected the external wrench to connect \
             name to name)",
            from.id, to.id
        )
        .into());
    }
    Ok(out)
}

/// `<ssd:Connector>` of one variable.
fn connector(v: &ScalarVariable) -> Result<String, Error> {
    let ty = match v.var_type {
        VariableType::Real if !v.unit.is_empty() => {
            format!("<ssc:Real unit=\"{}\"/>", esc(&v.unit))
        }
        VariableType::Real => "<ssc:Real/>".to_string(),
        VariableType::Integer => "<ssc:Integer/>".to_string(),
        VariableType::Boolean => "<ssc:Boolean/>".to_string(),
        VariableType::String => "<ssc:String/>".to_string(),
        VariableType::Enumeration => {
            return Err(format!(
                "SSD: {} is an Enumeration; expected Real, Integer, Boolean or String (an \
                 enumeration connector needs an ssc:Enumeration declaration)",
                v.name
            )
            .into());
        }
    };
    Ok(format!(
        "          <ssd:Connector name=\"{}\" kind=\"{}\">{ty}</ssd:Connector>\n",
        esc(&v.name),
        esc(&v.causality)
    ))
}

/// `<ssc:Unit>`: the FMI unit definition's base-unit exponents (SSC uses the same attributes).
fn unit_element(u: &UnitDefinition) -> String {
    let attrs: String = u
        .base_unit
        .split_whitespace()
        .filter_map(|kv| kv.split_once('='))
        .map(|(k, v)| format!(" {k}=\"{}\"", esc(v)))
        .collect();
    format!(
        "    <ssc:Unit name=\"{}\"><ssc:BaseUnit{attrs}/></ssc:Unit>\n",
        esc(&u.name)
    )
}

/// The unit definitions of the units `connectors` use, in order of first use; a unit the
/// components define differently is an error.
fn units_used<'a>(
    connectors: &[(&Component<'a>, Vec<&'a ScalarVariable>)],
) -> Result<Vec<&'a UnitDefinition>, Error> {
    let mut out: Vec<&UnitDefinition> = Vec::new();
    for (c, vars) in connectors {
        for v in vars.iter().filter(|v| !v.unit.is_empty()) {
            let def =
                c.md.units
                    .iter()
                    .find(|u| u.name == v.unit)
                    .ok_or_else(|| {
                        format!(
                            "SSD: {}.{} has unit {:?}, which its UnitDefinitions do not define",
                            c.name, v.name, v.unit
                        )
                    })?;
            match out.iter().find(|u| u.name == def.name) {
                None => out.push(def),
                Some(seen) if seen.base_unit == def.base_unit => {}
                Some(seen) => {
                    return Err(format!(
                        "SSD: unit {:?} defined as {:?} and as {:?} by the two FMUs",
                        def.name, seen.base_unit, def.base_unit
                    )
                    .into());
                }
            }
        }
    }
    Ok(out)
}

/// A `DefaultExperiment` attribute both FMUs agree on.
fn experiment<'a>(components: &[&Component<'a>], key: &str) -> Result<&'a str, Error> {
    let values: BTreeSet<&str> = components
        .iter()
        .map(|c| c.md.default_experiment.get(key).map_or("", String::as_str))
        .collect();
    match values.into_iter().collect::<Vec<_>>()[..] {
        [v] if !v.is_empty() => Ok(v),
        ref v => Err(format!(
            "SSD: expected one DefaultExperiment/@{key} for the station but the FMUs declare {v:?}"
        )
        .into()),
    }
}

/// `SystemStructure.ssd` (SSP 1.0) of the station, from the FMUs' model descriptions (see the
/// module documentation): `environment`'s outputs connected name to name to `cable`'s inputs,
/// units declared, OMSimulator's fixed-step master annotation (the FMUs' default step), and the
/// reaction mode as a parameter binding whose `source` is the external SSV file
/// [`station_ssv_path`] (written by [`station_ssv`] into the same archive). That layout is the
/// one OMSimulator 3.0 exports and reads without "Wrong/deprecated content" (it warns about an
/// inline `<ssv:ParameterSet>` in `<ssd:ParameterValues>`), and libcosim (applies it by
/// default) and Ecos (applies it when the set is named, e.g. `--parameterSet reactionMode2`)
/// read it relative to the archive root, as SSP 1.0 resolves a relative URI against the SSD's
/// (tests/test_engines.py checks both engines on a mode-1 archive).
pub fn station_ssd(
    environment: &Component<'_>,
    cable: &Component<'_>,
    reaction_mode: i32,
) -> Result<String, Error> {
    let parameter = environment
        .md
        .variables
        .iter()
        .find(|v| v.name == STATION_PARAMETER && v.causality == "parameter");
    if parameter.is_none_or(|v| v.var_type != VariableType::Integer) {
        return Err(format!(
            "SSD: expected an Integer parameter {STATION_PARAMETER:?} in {} for the station's \
             parameter set",
            environment.id
        )
        .into());
    }
    let wires = connections(environment, cable)?;
    let fed: BTreeSet<&str> = wires.iter().copied().collect();
    let exposed = [
        (
            environment,
            exposed(environment, &BTreeSet::new(), &[STATION_PARAMETER]),
        ),
        (cable, exposed(cable, &fed, &[])),
    ];
    let mut elements = [String::new(), String::new()];
    for (out, (_, vars)) in elements.iter_mut().zip(&exposed) {
        for v in vars {
            out.push_str(&connector(v)?);
        }
    }
    let [env_connectors, cable_connectors] = elements;
    let mut connection_list = String::new();
    for name in &wires {
        let _ = writeln!(
            connection_list,
            "      <ssd:Connection startElement=\"{}\" startConnector=\"{n}\" endElement=\"{}\" endConnector=\"{n}\"/>",
            environment.name,
            cable.name,
            n = esc(name)
        );
    }
    let units: String = units_used(&exposed)?
        .into_iter()
        .map(unit_element)
        .collect();
    let both = [environment, cable];
    Ok(format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" xmlns:oms="https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd" name="OmegaStation" version="1.0" generationTool="fmu-build {version}">
  <ssd:System name="root" description="OMEGA station: the environment's solar-radiation-pressure wrench on the cable mechanism (SPEC 10)">
    <ssd:Elements>
      <ssd:Component name="{env}" type="application/x-fmu-sharedlibrary" source="resources/{env_id}.fmu">
        <ssd:Connectors>
{env_connectors}        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="{ssv}"/>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="{cable}" type="application/x-fmu-sharedlibrary" source="resources/{cable_id}.fmu">
        <ssd:Connectors>
{cable_connectors}        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
{connection_list}    </ssd:Connections>
    <ssd:Annotations>
      <ssc:Annotation type="org.openmodelica">
        <oms:Annotations>
          <oms:SimulationInformation>
            <oms:FixedStepMaster description="oms-ma" stepSize="{step}" absoluteTolerance="0.0001" relativeTolerance="0.0001"/>
          </oms:SimulationInformation>
        </oms:Annotations>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:System>
  <ssd:Units>
{units}  </ssd:Units>
  <ssd:DefaultExperiment startTime="{start}" stopTime="{stop}"/>
</ssd:SystemStructureDescription>
"#,
        version = env!("CARGO_PKG_VERSION"),
        env = environment.name,
        env_id = environment.id,
        cable = cable.name,
        cable_id = cable.id,
        ssv = station_ssv_path(reaction_mode),
        step = esc(experiment(&both, "stepSize")?),
        start = esc(experiment(&both, "startTime")?),
        stop = esc(experiment(&both, "stopTime")?),
    ))
}

/// Archive path of the station's parameter set for `reaction_mode` (relative to the SSD).
pub fn station_ssv_path(reaction_mode: i32) -> String {
    format!("resources/{STATION_PARAMETER}{reaction_mode}.ssv")
}

/// The SSV file (SSP 1.0 `SystemStructureParameterValues`) the SSD binds to the environment:
/// one named set, `reactionMode<mode>`, holding [`STATION_PARAMETER`].
pub fn station_ssv(reaction_mode: i32) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="{STATION_PARAMETER}{reaction_mode}">
  <ssv:Parameters>
    <ssv:Parameter name="{STATION_PARAMETER}"><ssv:Integer value="{reaction_mode}"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#
    )
}

/// The `modelDescription.xml` inside an FMU archive.
fn model_description_in(fmu: &[u8], id: &str) -> Result<ModelDescription, Error> {
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(fmu))?;
    let mut xml = String::new();
    archive
        .by_name("modelDescription.xml")
        .map_err(|e| format!("{id}.fmu: modelDescription.xml: {e}"))?
        .read_to_string(&mut xml)?;
    Ok(ModelDescription::parse(&xml)?)
}

/// `target/systems/OmegaStation.ssp`: the SSD and the two FMUs just built (never a stale copy),
/// the SSD derived from the model descriptions in those archives.
pub fn write_station_ssp(paths: &Paths) -> Result<(), Error> {
    let fmu_dir = paths.target.join("fmu");
    let mode = 2;
    let read = |id: &str| -> Result<(Vec<u8>, ModelDescription), Error> {
        let fmu = std::fs::read(fmu_dir.join(format!("{id}.fmu")))?;
        let md = model_description_in(&fmu, id)?;
        Ok((fmu, md))
    };
    let (env_fmu, env_md) = read(EnvironmentFmu::MODEL_IDENTIFIER)?;
    let (cable_fmu, cable_md) = read(CableFmu::MODEL_IDENTIFIER)?;
    let environment = Component {
        name: "environment",
        id: EnvironmentFmu::MODEL_IDENTIFIER,
        md: &env_md,
    };
    let cable = Component {
        name: "cable",
        id: CableFmu::MODEL_IDENTIFIER,
        md: &cable_md,
    };
    let entries: Vec<Entry> = vec![
        (
            "SystemStructure.ssd".into(),
            station_ssd(&environment, &cable, mode)?.into_bytes(),
            0o644,
        ),
        (
            station_ssv_path(mode),
            station_ssv(mode).into_bytes(),
            0o644,
        ),
        (format!("resources/{}.fmu", environment.id), env_fmu, 0o644),
        (format!("resources/{}.fmu", cable.id), cable_fmu, 0o644),
    ];
    let dir = paths.target.join("systems");
    std::fs::create_dir_all(&dir)?;
    let path = dir.join("OmegaStation.ssp");
    write_zip(&path, &entries)?;
    println!(
        "fmu-build: wrote {} (SSP 1.0: environment -> cable, reaction mode {mode} in {})",
        path.display(),
        station_ssv_path(mode)
    );
    Ok(())
}

#[cfg(test)]
mod tests;
