//! The FMI 3.0 modelDescription.xml: checked-in copy == generated, and structural rules of the
//! FMI 3.0 schema and text checked on the parsed XML, independently of the generator, plus its
//! correspondence with the FMI 2.0 description (same scalars, grouped into arrays).
//!
//! Regenerate the checked-in file with
//! `OMEGA_UPDATE_MODEL_DESCRIPTION=1 cargo test --test fmi3_model_description`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;

use omega_cable::fmi::cable::CableFmu;
use omega_cable::fmi::cable::guid;
use omega_cable::fmi::fmi3::model_description::{render_of, token_of};
use quick_xml::Reader;
use quick_xml::events::Event;

fn checked_in_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("modelDescription/fmi3/OmegaCable.xml")
}

#[test]
fn checked_in_fmi3_model_description_equals_generated() {
    let generated = render_of::<CableFmu>();
    let path = checked_in_path();
    if std::env::var_os("OMEGA_UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::write(&path, &generated).unwrap();
    }
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        on_disk == generated,
        "{} differs from fmi::fmi3::model_description::render_of::<CableFmu>(); regenerate it \
         with `OMEGA_UPDATE_MODEL_DESCRIPTION=1 cargo test --test fmi3_model_description` and \
         commit it",
        path.display()
    );
}

/// OmegaEnvironment's FMI 3.0 description from the same generic layer, checked in too.
#[test]
fn checked_in_environment_fmi3_model_description_equals_generated() {
    use omega_cable::fmi::environment::EnvironmentFmu;
    let generated = render_of::<EnvironmentFmu>();
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("modelDescription/fmi3/OmegaEnvironment.xml");
    if std::env::var_os("OMEGA_UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::write(&path, &generated).unwrap();
    }
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        on_disk == generated,
        "{} differs from render_of::<EnvironmentFmu>(); regenerate it with \
         `OMEGA_UPDATE_MODEL_DESCRIPTION=1 cargo test --test fmi3_model_description`",
        path.display()
    );
    let els = parse(&generated);
    assert_eq!(els[0].attrs["fmiVersion"], "3.0");
    let vars = variables(&els);
    let elements: usize = vars.iter().map(|v| v.dimension.unwrap_or(1)).sum();
    use omega_cable::fmi::tables::Fmu;
    assert_eq!(elements, EnvironmentFmu::table().variables().len());
    for name in ["externalForce", "externalTorque"] {
        let v = vars.iter().find(|v| v.attrs["name"] == name).unwrap();
        assert_eq!(v.dimension, Some(3), "{name}");
        assert_eq!(v.attrs["causality"], "output");
    }
}

#[derive(Debug, Clone)]
struct El {
    name: String,
    attrs: BTreeMap<String, String>,
    path: Vec<String>,
    /// `Dimension/@start` of a variable element (filled after parsing).
    dimension: Option<usize>,
}

fn parse(xml: &str) -> Vec<El> {
    let mut reader = Reader::from_str(xml);
    let mut stack: Vec<String> = Vec::new();
    let mut out: Vec<El> = Vec::new();
    let el = |e: &quick_xml::events::BytesStart<'_>, stack: &[String]| El {
        name: e.name().into_inner().to_string(),
        attrs: e
            .attributes()
            .map(|a| {
                let a = a.unwrap();
                (
                    a.key.into_inner().to_string(),
                    a.value
                        .replace("&lt;", "<")
                        .replace("&gt;", ">")
                        .replace("&quot;", "\"")
                        .replace("&apos;", "'")
                        .replace("&amp;", "&"),
                )
            })
            .collect(),
        path: stack.to_vec(),
        dimension: None,
    };
    loop {
        match reader.read_event().unwrap() {
            Event::Start(e) => {
                let x = el(&e, &stack);
                stack.push(x.name.clone());
                out.push(x);
            }
            Event::Empty(e) => {
                let x = el(&e, &stack);
                if x.name == "Dimension" {
                    let n = x.attrs["start"].parse().unwrap();
                    let parent = out
                        .iter_mut()
                        .rev()
                        .find(|p| p.path.last().map(String::as_str) == Some("ModelVariables"))
                        .unwrap();
                    parent.dimension = Some(n);
                }
                out.push(x);
            }
            Event::End(_) => {
                stack.pop();
            }
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

fn variables(els: &[El]) -> Vec<El> {
    els.iter()
        .filter(|e| e.path.last().map(String::as_str) == Some("ModelVariables"))
        .cloned()
        .collect()
}

#[test]
fn fmi3_description_follows_the_standard() {
    let xml = render_of::<CableFmu>();
    let els = parse(&xml);
    let root = &els[0];
    assert_eq!(root.name, "fmiModelDescription");
    assert_eq!(root.attrs["fmiVersion"], "3.0");
    assert_eq!(root.attrs["instantiationToken"], token_of::<CableFmu>());
    assert_ne!(
        token_of::<CableFmu>(),
        guid(),
        "FMI 2.0 GUID and FMI 3.0 token must differ"
    );
    let cs = els.iter().find(|e| e.name == "CoSimulation").unwrap();
    assert_eq!(cs.attrs["modelIdentifier"], "OmegaCable");
    for (k, v) in [
        ("canGetAndSetFMUState", "true"),
        ("canSerializeFMUState", "true"),
        ("providesDirectionalDerivatives", "true"),
        ("hasEventMode", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("mightReturnEarlyFromDoStep", "false"),
    ] {
        assert_eq!(cs.attrs[k], v, "CoSimulation/@{k}");
    }
    let vars = variables(&els);
    let types: BTreeSet<&str> = vars.iter().map(|v| v.name.as_str()).collect();
    assert!(
        types.is_subset(&BTreeSet::from([
            "Float64",
            "Int32",
            "Enumeration",
            "Boolean"
        ])),
        "{types:?}"
    );
    // the choice parameters are Enumerations of declared types with their items
    let declared: BTreeSet<String> = els
        .iter()
        .filter(|e| e.name == "EnumerationType")
        .map(|e| e.attrs["name"].clone())
        .collect();
    for (name, ty) in [("allocator", "Allocator"), ("gravityModel", "GravityModel")] {
        let v = vars.iter().find(|v| v.attrs["name"] == name).unwrap();
        assert_eq!(v.name, "Enumeration", "{name}");
        assert_eq!(v.attrs["declaredType"], ty);
        assert!(declared.contains(ty), "{ty} declared");
    }
    let items = els
        .iter()
        .filter(|e| {
            e.name == "Item" && e.path.last().map(String::as_str) == Some("EnumerationType")
        })
        .count();
    assert!(items >= 4, "items of the two enumerations: {items}");
    // unique names and value references
    let mut names = BTreeSet::new();
    let mut vrs = BTreeMap::new();
    for v in &vars {
        assert!(
            names.insert(v.attrs["name"].clone()),
            "name {} twice",
            v.attrs["name"]
        );
        let vr: u32 = v.attrs["valueReference"].parse().unwrap();
        assert!(
            vrs.insert(vr, v.clone()).is_none(),
            "valueReference {vr} twice"
        );
        // start: one value per element
        if let Some(start) = v.attrs.get("start") {
            let n = start.split_whitespace().count();
            assert_eq!(n, v.dimension.unwrap_or(1), "start of {}", v.attrs["name"]);
        }
        let causality = v.attrs["causality"].as_str();
        assert!(
            ["parameter", "input", "output", "independent"].contains(&causality),
            "{causality}"
        );
        if causality == "independent" {
            assert!(!v.attrs.contains_key("initial") && !v.attrs.contains_key("start"));
        }
        if causality == "parameter" || causality == "input" {
            assert!(
                v.attrs.contains_key("start"),
                "{} needs a start",
                v.attrs["name"]
            );
        }
    }
    // per-cable quantities are arrays of 8, vectors arrays of 3
    for (name, n) in [
        ("cable.length", 8),
        ("cable.tension", 8),
        ("cable.winchPower", 8),
        ("cableTemperature", 8),
        ("externalForce", 3),
        ("externalTorque", 3),
        ("wrench.force", 3),
    ] {
        let v = vars
            .iter()
            .find(|v| v.attrs["name"] == name)
            .unwrap_or_else(|| panic!("{name}"));
        assert_eq!(v.dimension, Some(n), "{name}");
    }
    // the same scalars as the FMI 2.0 description
    let fmi2 = omega_cable::fmi::cable::variables().len();
    let elements: usize = vars.iter().map(|v| v.dimension.unwrap_or(1)).sum();
    assert_eq!(elements, fmi2, "FMI 3.0 elements vs FMI 2.0 scalars");
    // ModelStructure: every output once, in order; dependencies name inputs / parameters
    let outputs: Vec<u32> = vars
        .iter()
        .filter(|v| v.attrs["causality"] == "output")
        .map(|v| v.attrs["valueReference"].parse().unwrap())
        .collect();
    let listed: Vec<u32> = els
        .iter()
        .filter(|e| e.name == "Output")
        .map(|e| e.attrs["valueReference"].parse().unwrap())
        .collect();
    assert_eq!(listed, outputs);
    let initial: Vec<u32> = els
        .iter()
        .filter(|e| e.name == "InitialUnknown")
        .map(|e| e.attrs["valueReference"].parse().unwrap())
        .collect();
    assert_eq!(initial, outputs, "every output is initial=calculated");
    let tension = els
        .iter()
        .find(|e| {
            e.name == "Output"
                && vrs[&e.attrs["valueReference"].parse::<u32>().unwrap()].attrs["name"]
                    == "cable.tension"
        })
        .unwrap();
    let deps: Vec<&str> = tension.attrs["dependencies"]
        .split_whitespace()
        .map(|d| vrs[&d.parse::<u32>().unwrap()].attrs["name"].as_str())
        .collect();
    assert_eq!(deps, ["externalForce", "externalTorque"]);
    for e in els
        .iter()
        .filter(|e| e.name == "Output" || e.name == "InitialUnknown")
    {
        for d in e.attrs["dependencies"].split_whitespace() {
            let known = &vrs[&d.parse::<u32>().unwrap()];
            let c = known.attrs["causality"].as_str();
            assert!(
                c == "input" || (e.name == "InitialUnknown" && c == "parameter"),
                "{} depends on {} ({c})",
                e.attrs["valueReference"],
                known.attrs["name"]
            );
        }
    }
    let length = vrs
        .values()
        .find(|v| v.attrs["name"] == "cable.length")
        .unwrap();
    let length_vr = &length.attrs["valueReference"];
    let out = els
        .iter()
        .find(|e| e.name == "Output" && &e.attrs["valueReference"] == length_vr)
        .unwrap();
    assert_eq!(out.attrs["dependencies"], "", "lengths depend on no input");
}
