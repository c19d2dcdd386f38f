//! The station `target/systems/OmegaStation.ssp` (SSP 1.0): `SystemStructure.ssd`, the
//! environment's parameter set as an external `.ssv`, and the two FMI 2.0 FMUs just built.

use std::fmt::Write as _;

use omega_cable::fmi::cable::CableFmu;
use omega_cable::fmi::environment::EnvironmentFmu;
use omega_cable::fmi::model::FmuModel;

use crate::archive::{Entry, write_zip};
use crate::paths::Paths;
use crate::{Error, esc};

/// Connectors of a component in the SSD: (name, kind, SSP type element, unit).
type SsdConnector = (String, &'static str, &'static str, Option<&'static str>);

fn vec3(base: &str, kind: &'static str, unit: &'static str) -> Vec<SsdConnector> {
    (1..=3)
        .map(|k| (format!("{base}[{k}]"), kind, "Real", Some(unit)))
        .collect()
}

/// `SystemStructure.ssd` (SSP 1.0) of the station: OmegaEnvironment's W_ext outputs connected
/// name to name to OmegaCable's inputs, units declared, OMSimulator's fixed-step master
/// annotation (360 s), and the reaction mode as a parameter binding whose `source` is the
/// external SSV file [`station_ssv_path`] (written by [`station_ssv`] into the same archive).
/// That layout is the one OMSimulator 3.0 exports and reads without "Wrong/deprecated content"
/// (it warns about an inline `<ssv:ParameterSet>` in `<ssd:ParameterValues>`), and libcosim
/// (applies it by default) and Ecos (applies it when the set is named, e.g. `--parameterSet
/// reactionMode2`) read it relative to the archive root, as SSP 1.0 resolves a relative URI
/// against the SSD's (tests/test_engines.py checks both engines on a mode-1 archive).
pub fn station_ssd(reaction_mode: i32) -> String {
    let mut env: Vec<SsdConnector> = Vec::new();
    env.extend(vec3("externalForce", "output", "N"));
    env.extend(vec3("externalTorque", "output", "N.m"));
    env.push(("illuminatedFraction".into(), "output", "Real", None));
    env.push(("eclipse".into(), "output", "Boolean", None));
    env.extend(vec3("srp.assemblyForce", "output", "N"));
    env.push(("reactionMode".into(), "parameter", "Integer", None));
    let mut cable: Vec<SsdConnector> = Vec::new();
    cable.extend(vec3("externalForce", "input", "N"));
    cable.extend(vec3("externalTorque", "input", "N.m"));
    for j in 1..=8 {
        cable.push((format!("cable[{j}].tension"), "output", "Real", Some("N")));
    }
    for j in 1..=8 {
        cable.push((format!("cable[{j}].length"), "output", "Real", Some("m")));
        cable.push((
            format!("cable[{j}].lengthRate"),
            "output",
            "Real",
            Some("m/s"),
        ));
    }
    cable.push(("tensionFeasible".into(), "output", "Boolean", None));
    cable.push(("tensionResidual".into(), "output", "Real", Some("N")));
    let connectors = |list: &[SsdConnector]| -> String {
        let mut out = String::new();
        for (name, kind, ty, unit) in list {
            let unit = unit.map_or(String::new(), |u| format!(" unit=\"{u}\""));
            let _ = writeln!(
                out,
                "          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:{ty}{unit}/></ssd:Connector>",
                esc(name)
            );
        }
        out
    };
    let mut connections = String::new();
    for base in ["externalForce", "externalTorque"] {
        for k in 1..=3 {
            let _ = writeln!(
                connections,
                "      <ssd:Connection startElement=\"environment\" startConnector=\"{base}[{k}]\" endElement=\"cable\" endConnector=\"{base}[{k}]\"/>"
            );
        }
    }
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" xmlns:oms="https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd" name="OmegaStation" version="1.0" generationTool="fmu-build {version}">
  <ssd:System name="root" description="OMEGA station: the environment's solar-radiation-pressure wrench on the cable mechanism (SPEC 10)">
    <ssd:Elements>
      <ssd:Component name="environment" type="application/x-fmu-sharedlibrary" source="resources/OmegaEnvironment.fmu">
        <ssd:Connectors>
{env_connectors}        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="{ssv}"/>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="cable" type="application/x-fmu-sharedlibrary" source="resources/OmegaCable.fmu">
        <ssd:Connectors>
{cable_connectors}        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
{connections}    </ssd:Connections>
    <ssd:Annotations>
      <ssc:Annotation type="org.openmodelica">
        <oms:Annotations>
          <oms:SimulationInformation>
            <oms:FixedStepMaster description="oms-ma" stepSize="360" absoluteTolerance="0.0001" relativeTolerance="0.0001"/>
          </oms:SimulationInformation>
        </oms:Annotations>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:System>
  <ssd:Units>
    <ssc:Unit name="N"><ssc:BaseUnit kg="1" m="1" s="-2"/></ssc:Unit>
    <ssc:Unit name="N.m"><ssc:BaseUnit kg="1" m="2" s="-2"/></ssc:Unit>
    <ssc:Unit name="m"><ssc:BaseUnit m="1"/></ssc:Unit>
    <ssc:Unit name="m/s"><ssc:BaseUnit m="1" s="-1"/></ssc:Unit>
  </ssd:Units>
  <ssd:DefaultExperiment startTime="0" stopTime="86400"/>
</ssd:SystemStructureDescription>
"#,
        version = env!("CARGO_PKG_VERSION"),
        env_connectors = connectors(&env),
        cable_connectors = connectors(&cable),
        ssv = station_ssv_path(reaction_mode),
    )
}

/// Archive path of the station's parameter set for `reaction_mode` (relative to the SSD).
pub fn station_ssv_path(reaction_mode: i32) -> String {
    format!("resources/reactionMode{reaction_mode}.ssv")
}

/// The SSV file (SSP 1.0 `SystemStructureParameterValues`) the SSD binds to the environment:
/// one named set, `reactionMode<mode>`, holding `reactionMode`.
pub fn station_ssv(reaction_mode: i32) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="reactionMode{reaction_mode}">
  <ssv:Parameters>
    <ssv:Parameter name="reactionMode"><ssv:Integer value="{reaction_mode}"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#
    )
}

/// `target/systems/OmegaStation.ssp`: the SSD and the two FMUs just built (never a stale copy).
pub fn write_station_ssp(paths: &Paths) -> Result<(), Error> {
    let fmu_dir = paths.target.join("fmu");
    let mode = 2;
    let mut entries: Vec<Entry> = vec![
        (
            "SystemStructure.ssd".into(),
            station_ssd(mode).into_bytes(),
            0o644,
        ),
        (
            station_ssv_path(mode),
            station_ssv(mode).into_bytes(),
            0o644,
        ),
    ];
    for id in [EnvironmentFmu::MODEL_IDENTIFIER, CableFmu::MODEL_IDENTIFIER] {
        let fmu = std::fs::read(fmu_dir.join(format!("{id}.fmu")))?;
        entries.push((format!("resources/{id}.fmu"), fmu, 0o644));
    }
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
mod tests {
    use super::*;

    #[test]
    fn station_parameter_set_is_an_external_named_ssv() {
        for mode in [1, 2] {
            let ssd = station_ssd(mode);
            assert!(
                !ssd.contains("<ssd:ParameterValues"),
                "no inline set (OMSimulator: deprecated)"
            );
            let binding = format!(
                "<ssd:ParameterBinding source=\"{}\"/>",
                station_ssv_path(mode)
            );
            assert_eq!(ssd.matches(&binding).count(), 1, "{ssd}");
            let ssv = station_ssv(mode);
            assert!(ssv.contains(&format!("name=\"reactionMode{mode}\"")));
            assert!(ssv.contains(&format!(
                "<ssv:Parameter name=\"reactionMode\"><ssv:Integer value=\"{mode}\"/>"
            )));
        }
    }
}
