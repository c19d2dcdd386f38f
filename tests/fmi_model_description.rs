//! modelDescription.xml: checked-in file == generated, and the static rules of fmi2-rules §3.2
//! (M1–M18) checked on the parsed XML, independently of the generator's data structures.
//!
//! Regenerate the checked-in file with
//! `OMEGA_UPDATE_MODEL_DESCRIPTION=1 cargo test --test fmi_model_description`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;

use omega_cable::fmi::cable::{MODEL_IDENTIFIER, guid, render};
use quick_xml::Reader;
use quick_xml::events::Event;
use sha2::{Digest, Sha256};

fn checked_in_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("modelDescription/modelDescription.xml")
}

#[test]
fn checked_in_model_description_equals_generated() {
    let generated = render();
    let path = checked_in_path();
    if std::env::var_os("OMEGA_UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::write(&path, &generated).unwrap();
    }
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        on_disk == generated,
        "{} differs from fmi::cable::render(); regenerate it with \
         `OMEGA_UPDATE_MODEL_DESCRIPTION=1 cargo test --test fmi_model_description` \
         (or `cargo run -p fmu-build`) and commit it",
        path.display()
    );
}

/// A parsed element: name + attributes.
#[derive(Debug, Clone)]
struct El {
    name: String,
    attrs: BTreeMap<String, String>,
    /// names of enclosing elements
    path: Vec<String>,
}

fn element(e: &quick_xml::events::BytesStart<'_>, path: &[String]) -> El {
    let name: &str = e.name().into_inner();
    let attrs = e
        .attributes()
        .map(|a| {
            let a = a.unwrap();
            let key: &str = a.key.into_inner();
            let value = a
                .value
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&quot;", "\"")
                .replace("&apos;", "'")
                .replace("&amp;", "&");
            (key.to_string(), value)
        })
        .collect();
    El {
        name: name.to_string(),
        attrs,
        path: path.to_vec(),
    }
}

fn parse(xml: &str) -> Vec<El> {
    let mut reader = Reader::from_str(xml);
    let mut stack: Vec<String> = Vec::new();
    let mut out = Vec::new();
    loop {
        match reader.read_event().unwrap() {
            Event::Start(e) => {
                let el = element(&e, &stack);
                stack.push(el.name.clone());
                out.push(el);
            }
            Event::Empty(e) => out.push(element(&e, &stack)),
            Event::End(_) => {
                stack.pop();
            }
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

#[test]
fn model_description_satisfies_static_rules() {
    let xml = render();
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>"));
    for bad in ["\"NaN", "INF\"", "inf\"", "Infinity"] {
        assert!(!xml.contains(bad), "no NaN/INF literals (M2)");
    }
    let els = parse(&xml);
    let root = &els[0];
    assert_eq!(root.name, "fmiModelDescription");
    assert_eq!(root.attrs["fmiVersion"], "2.0");
    assert_eq!(root.attrs["guid"], guid());
    assert_eq!(root.attrs["variableNamingConvention"], "structured");

    // M1 element order of the root's children
    let top: Vec<&str> = els
        .iter()
        .filter(|e| e.path.len() == 1)
        .map(|e| e.name.as_str())
        .collect();
    assert_eq!(
        top,
        [
            "ModelExchange",
            "CoSimulation",
            "UnitDefinitions",
            "LogCategories",
            "DefaultExperiment",
            "ModelVariables",
            "ModelStructure"
        ]
    );
    let cs = els.iter().find(|e| e.name == "CoSimulation").unwrap();
    assert_eq!(cs.attrs["modelIdentifier"], MODEL_IDENTIFIER);
    for flag in [
        "canHandleVariableCommunicationStepSize",
        "canGetAndSetFMUstate",
        "canSerializeFMUstate",
        "canNotUseMemoryManagementFunctions",
    ] {
        assert_eq!(cs.attrs[flag], "true", "{flag} (SPEC §9)");
    }
    // Model Exchange beside co-simulation: same binary, zero states, exact derivatives
    let me = els.iter().find(|e| e.name == "ModelExchange").unwrap();
    assert_eq!(me.attrs["modelIdentifier"], MODEL_IDENTIFIER);
    assert_eq!(me.attrs["completedIntegratorStepNotNeeded"], "false");
    for flag in [
        "canGetAndSetFMUstate",
        "canSerializeFMUstate",
        "canNotUseMemoryManagementFunctions",
        "providesDirectionalDerivative",
    ] {
        assert_eq!(me.attrs[flag], "true", "ModelExchange {flag}");
    }
    assert_eq!(cs.attrs["providesDirectionalDerivative"], "true");
    assert_eq!(root.attrs["numberOfEventIndicators"], "0");
    assert!(
        !els.iter().any(|e| e.name == "Derivatives"),
        "no continuous states: no Derivatives"
    );
    let de = els.iter().find(|e| e.name == "DefaultExperiment").unwrap();
    assert_eq!(de.attrs["startTime"].parse::<f64>().unwrap(), 0.0);
    assert_eq!(de.attrs["stopTime"].parse::<f64>().unwrap(), 86400.0);
    assert_eq!(de.attrs["stepSize"].parse::<f64>().unwrap(), 360.0);

    // units and display units (M10)
    let mut units: BTreeMap<String, BTreeMap<String, f64>> = BTreeMap::new();
    let mut current = String::new();
    for e in &els {
        if e.name == "Unit" {
            current = e.attrs["name"].clone();
            units.insert(current.clone(), BTreeMap::new());
        }
        if e.name == "DisplayUnit" {
            units
                .get_mut(&current)
                .unwrap()
                .insert(e.attrs["name"].clone(), e.attrs["factor"].parse().unwrap());
        }
    }
    let deg = units["rad"]["deg"];
    assert!((deg - 180.0 / std::f64::consts::PI).abs() < 1e-12);
    assert!((units["rad/s"]["deg/h"] - deg * 3600.0).abs() < 1e-6);
    assert!((units["rad/s2"]["deg/h2"] - deg * 3600.0 * 3600.0).abs() < 1e-3);
    assert_eq!(units["m/s"]["m/h"], 3600.0);
    for u in ["N", "N.m", "kg", "kg.m2", "m3/s2", "s", "m"] {
        assert!(units.contains_key(u), "unit {u} declared");
    }

    // variables
    let svs: Vec<&El> = els.iter().filter(|e| e.name == "ScalarVariable").collect();
    let types: Vec<&El> = els
        .iter()
        .filter(|e| e.path.last().map(String::as_str) == Some("ScalarVariable"))
        .collect();
    assert_eq!(svs.len(), types.len());
    let mut names = BTreeSet::new();
    let mut vrs = BTreeSet::new();
    let mut independent = 0;
    for (sv, ty) in svs.iter().zip(&types) {
        let name = &sv.attrs["name"];
        assert!(names.insert(name.clone()), "duplicate name {name} (M5)");
        assert!(
            vrs.insert(sv.attrs["valueReference"].clone()),
            "duplicate vr (M6)"
        );
        let causality = sv.attrs["causality"].as_str();
        let variability = sv
            .attrs
            .get("variability")
            .expect("explicit variability (M7)");
        let initial = sv.attrs.get("initial").map(String::as_str);
        if ty.name != "Real" {
            assert_ne!(
                variability, "continuous",
                "{name}: only Real may be continuous (M7)"
            );
        }
        let legal = match causality {
            "parameter" => {
                matches!(variability.as_str(), "fixed" | "tunable") && initial == Some("exact")
            }
            "input" => {
                matches!(variability.as_str(), "discrete" | "continuous") && initial.is_none()
            }
            "output" => {
                matches!(variability.as_str(), "discrete" | "continuous")
                    && initial == Some("calculated")
            }
            "independent" => {
                independent += 1;
                variability == "continuous" && initial.is_none() && ty.name == "Real"
            }
            _ => false,
        };
        assert!(
            legal,
            "{name}: illegal combination {causality}/{variability}/{initial:?} (M8)"
        );
        let has_start = ty.attrs.contains_key("start");
        let needs_start = initial == Some("exact") || causality == "input";
        assert_eq!(has_start, needs_start, "{name}: start rules (M9)");
        if let Some(u) = ty.attrs.get("unit") {
            assert!(units.contains_key(u), "{name}: unit {u} declared (M10)");
            if let Some(d) = ty.attrs.get("displayUnit") {
                assert!(
                    units[u].contains_key(d),
                    "{name}: display unit {d} of {u} (M10)"
                );
            }
        }
        // structured names: identifier ('.' identifier | '[' int ']')*
        let ok = name.split('.').all(|part| {
            let (ident, rest) = part.split_once('[').unwrap_or((part, ""));
            !ident.is_empty()
                && ident.chars().next().unwrap().is_ascii_alphabetic()
                && ident.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
                && (rest.is_empty()
                    || (rest.ends_with(']')
                        && rest[..rest.len() - 1]
                            .parse::<usize>()
                            .is_ok_and(|i| i >= 1)))
        });
        assert!(ok, "{name}: structured name (M5)");
    }
    assert_eq!(independent, 1);
    assert_eq!(svs[0].attrs["name"], "time");
    assert_eq!(svs[0].attrs["valueReference"], "0");

    // SPEC §9 names present
    for n in [
        "phi",
        "theta",
        "latitude",
        "concentratorRadius",
        "antennaRadius",
        "concentratorMass",
        "concentratorInertia[3]",
        "pvMass",
        "pvInertia[1]",
        "pvOffset",
        "orbitRate",
        "obliquity",
        "mu",
        "gravityModel",
        "allocator",
        "conditionStatus",
        "tensionTarget",
        "tensionMin",
        "tensionMax",
        "delta1",
        "delta2",
        "externalForce[1]",
        "externalTorque[3]",
        "concentrator.alpha",
        "concentrator.betaRate",
        "concentrator.gammaAcc",
        "pv.gamma",
        "cable[1].length",
        "cable[8].lengthRate",
        "cable[3].tension",
        "wrench.force[1]",
        "wrench.torque[3]",
        "tensionFeasible",
        "tensionResidual",
        "maxTensionStep",
        "maxTensionSecondDifference",
        "tensionContinuous",
        "reservedCableLength",
    ] {
        assert!(names.contains(n), "variable {n} (SPEC §9)");
    }
    let tunable: BTreeSet<&str> = svs
        .iter()
        .filter(|s| s.attrs["variability"] == "tunable")
        .map(|s| s.attrs["name"].as_str())
        .collect();
    assert_eq!(
        tunable,
        BTreeSet::from([
            "marginWarningForce",
            "tensionTarget",
            "tensionMin",
            "tensionMax",
            "delta1",
            "delta2"
        ])
    );

    // ModelStructure (M11–M13)
    let index_of = |name: &str| svs.iter().position(|s| s.attrs["name"] == name).unwrap() + 1;
    let outputs: Vec<usize> = svs
        .iter()
        .enumerate()
        .filter(|(_, s)| s.attrs["causality"] == "output")
        .map(|(i, _)| i + 1)
        .collect();
    let unknowns = |section: &str| -> Vec<(usize, Vec<usize>)> {
        els.iter()
            .filter(|e| e.name == "Unknown" && e.path.last().map(String::as_str) == Some(section))
            .map(|e| {
                let deps = e.attrs.get("dependencies").expect("explicit dependencies");
                (
                    e.attrs["index"].parse().unwrap(),
                    deps.split_whitespace()
                        .map(|d| d.parse().unwrap())
                        .collect(),
                )
            })
            .collect()
    };
    let out = unknowns("Outputs");
    assert_eq!(out.iter().map(|u| u.0).collect::<Vec<_>>(), outputs, "M11");
    let init = unknowns("InitialUnknowns");
    assert_eq!(
        init.iter().map(|u| u.0).collect::<Vec<_>>(),
        outputs,
        "M12 exact set, ascending"
    );
    let inputs: Vec<usize> = (1..=6)
        .map(|k| {
            let n = if k <= 3 {
                format!("externalForce[{k}]")
            } else {
                format!("externalTorque[{}]", k - 3)
            };
            index_of(&n)
        })
        .collect();
    for (idx, deps) in out.iter().chain(&init) {
        assert!(deps.windows(2).all(|w| w[0] < w[1]), "sorted deps (M13)");
        for d in deps {
            assert!(*d >= 1 && *d <= svs.len(), "valid index (M13)");
            let c = svs[d - 1].attrs["causality"].as_str();
            assert!(c == "input" || c == "parameter", "deps are knowns");
        }
        let _ = idx;
    }
    let deps_of = |section: &[(usize, Vec<usize>)], name: &str| {
        section
            .iter()
            .find(|u| u.0 == index_of(name))
            .unwrap()
            .1
            .clone()
    };
    assert_eq!(deps_of(&out, "cable[3].tension"), inputs);
    assert_eq!(deps_of(&out, "wrench.torque[2]"), inputs);
    assert_eq!(deps_of(&out, "tensionFeasible"), inputs);
    assert!(deps_of(&out, "concentrator.alpha").is_empty());
    assert!(deps_of(&out, "cable[3].length").is_empty());
    // the winch commands also depend on the cable temperatures (SPEC 12); the tensions do not
    let with_temperatures: Vec<usize> = inputs
        .iter()
        .copied()
        .chain((1..=8).map(|j| index_of(&format!("cableTemperature[{j}]"))))
        .collect();
    assert_eq!(
        deps_of(&out, "cable[3].unstretchedLength"),
        with_temperatures
    );
    assert_eq!(
        deps_of(&out, "cable[8].unstretchedLengthRate"),
        with_temperatures
    );
    assert_eq!(deps_of(&out, "cable[2].winchPower"), inputs);
    assert_eq!(deps_of(&out, "winchEnergyDrawn"), inputs);
    let init_tension = deps_of(&init, "cable[3].tension");
    assert!(inputs.iter().all(|i| init_tension.contains(i)));
    assert!(init_tension.contains(&index_of("tensionTarget")));
    assert!(deps_of(&init, "cable[1].length").contains(&index_of("phi")));
}

#[test]
fn guid_is_the_content_hash_of_the_xml_without_guid() {
    let xml = render();
    let g = guid();
    let canonical = xml.replacen(&format!("guid=\"{g}\""), "guid=\"\"", 1);
    assert_ne!(canonical, xml);
    let digest = Sha256::digest(canonical.as_bytes());
    let hex: String = digest[..16].iter().map(|b| format!("{b:02x}")).collect();
    let plain = g.trim_matches(|c| c == '{' || c == '}').replace('-', "");
    assert_eq!(plain.len(), 32);
    // all nibbles except the version (12) and variant (16) ones come from the digest
    for (i, (a, b)) in plain.chars().zip(hex.chars()).enumerate() {
        if i != 12 && i != 16 {
            assert_eq!(a, b, "nibble {i} of the GUID");
        }
    }
    assert_eq!(&plain[12..13], "8");
}
