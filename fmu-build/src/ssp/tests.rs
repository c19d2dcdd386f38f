use omega_cable::fmi::model_description::render_of;

use super::*;

/// The two model descriptions as rendered (what the archives carry).
fn rendered() -> (ModelDescription, ModelDescription) {
    let parse = |xml: String| ModelDescription::parse(&xml).unwrap();
    (
        parse(render_of::<EnvironmentFmu>()),
        parse(render_of::<CableFmu>()),
    )
}

fn ssd_of(env: &ModelDescription, cable: &ModelDescription, mode: i32) -> Result<String, Error> {
    let environment = Component {
        name: "environment",
        id: EnvironmentFmu::MODEL_IDENTIFIER,
        md: env,
    };
    let cable = Component {
        name: "cable",
        id: CableFmu::MODEL_IDENTIFIER,
        md: cable,
    };
    station_ssd(&environment, &cable, mode)
}

/// `(component, name, kind, type element)` of every connector of `ssd`.
fn connectors(ssd: &str) -> Vec<(String, String, String, String)> {
    let mut out = Vec::new();
    let mut component = String::new();
    for line in ssd.lines() {
        let attr = |key: &str| {
            line.split(&format!("{key}=\""))
                .nth(1)
                .and_then(|s| s.split('"').next())
                .unwrap_or_default()
                .to_string()
        };
        if line.contains("<ssd:Component ") {
            component = attr("name");
        }
        if line.contains("<ssd:Connector ") {
            let ty = line.split("<ssc:").nth(1).map_or(String::new(), |s| {
                format!("<ssc:{}", s.split("/>").next().unwrap())
            });
            out.push((component.clone(), attr("name"), attr("kind"), ty));
        }
    }
    out
}

#[test]
fn station_parameter_set_is_an_external_named_ssv() {
    let (env, cable) = rendered();
    for mode in [1, 2] {
        let ssd = ssd_of(&env, &cable, mode).unwrap();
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

/// Every connector is a variable of its FMU with the XML's causality, type and unit; every
/// output is one, an input only when connected; every connector's unit is declared once.
#[test]
fn connectors_are_the_fmus_variables() {
    let (env, cable) = rendered();
    let ssd = ssd_of(&env, &cable, 2).unwrap();
    let list = connectors(&ssd);
    let connected: BTreeSet<&str> = env
        .variables
        .iter()
        .filter(|v| v.causality == "output")
        .map(|v| v.name.as_str())
        .collect();
    for (component, md) in [("environment", &env), ("cable", &cable)] {
        let mine: Vec<_> = list.iter().filter(|c| c.0 == component).collect();
        for (_, name, kind, ty) in &mine {
            let v = md.variables.iter().find(|v| &v.name == name).unwrap();
            assert_eq!(kind, &v.causality, "{name}");
            let unit = if v.unit.is_empty() {
                String::new()
            } else {
                format!(" unit=\"{}\"", v.unit)
            };
            assert_eq!(ty, &format!("<ssc:{}{unit}", v.var_type.as_str()), "{name}");
        }
        let names: BTreeSet<&str> = mine.iter().map(|c| c.1.as_str()).collect();
        for v in &md.variables {
            let expected = match v.causality.as_str() {
                "output" => true,
                "input" => connected.contains(v.name.as_str()),
                "parameter" => component == "environment" && v.name == STATION_PARAMETER,
                _ => false,
            };
            assert_eq!(
                names.contains(v.name.as_str()),
                expected,
                "{component}.{}",
                v.name
            );
        }
    }
    let units: BTreeSet<&str> = env
        .variables
        .iter()
        .chain(&cable.variables)
        .filter(|v| names_of(&list).contains(v.name.as_str()) && !v.unit.is_empty())
        .map(|v| v.unit.as_str())
        .collect();
    for u in &units {
        assert_eq!(
            ssd.matches(&format!("<ssc:Unit name=\"{u}\">")).count(),
            1,
            "{u}"
        );
    }
    assert_eq!(ssd.matches("<ssc:Unit ").count(), units.len(), "{ssd}");
    assert!(
        ssd.contains("<ssc:Unit name=\"N\"><ssc:BaseUnit kg=\"1\" m=\"1\" s=\"-2\"/></ssc:Unit>")
    );
}

fn names_of(list: &[(String, String, String, String)]) -> BTreeSet<&str> {
    list.iter().map(|c| c.1.as_str()).collect()
}

/// The connections are the environment outputs that are cable inputs (today W_ext), in the
/// environment's order, and nothing else.
#[test]
fn connections_join_equal_names() {
    let (env, cable) = rendered();
    let ssd = ssd_of(&env, &cable, 2).unwrap();
    let wires: Vec<&str> = ssd
        .lines()
        .filter(|l| l.contains("<ssd:Connection "))
        .map(|l| {
            l.split("startConnector=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap()
        })
        .collect();
    let inputs: BTreeSet<&str> = cable
        .variables
        .iter()
        .filter(|v| v.causality == "input")
        .map(|v| v.name.as_str())
        .collect();
    let expected: Vec<&str> = env
        .variables
        .iter()
        .filter(|v| v.causality == "output" && inputs.contains(v.name.as_str()))
        .map(|v| v.name.as_str())
        .collect();
    assert_eq!(wires, expected);
    assert_eq!(wires.len(), 6, "W_ext: 3 force + 3 torque components");
    for l in ssd.lines().filter(|l| l.contains("<ssd:Connection ")) {
        let end = l
            .split("endConnector=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap();
        let start = l
            .split("startConnector=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap();
        assert_eq!(start, end, "{l}");
    }
}

/// A model change reaches the SSD with no edit of this module: one more output (as a tenth
/// cable would add) is a connector; a type clash on a connection is refused.
#[test]
fn a_new_variable_needs_no_edit_here() {
    let (env, mut cable) = rendered();
    let mut extra = cable
        .variables
        .iter()
        .find(|v| v.causality == "output" && v.unit == "N")
        .unwrap()
        .clone();
    extra.name = "cable[9].tension".into();
    extra.value_reference = 9999;
    cable.variables.push(extra);
    let ssd = ssd_of(&env, &cable, 2).unwrap();
    assert!(ssd.contains(
        "<ssd:Connector name=\"cable[9].tension\" kind=\"output\"><ssc:Real unit=\"N\"/></ssd:Connector>"
    ));
    let input = cable
        .variables
        .iter_mut()
        .find(|v| v.causality == "input" && v.unit == "N")
        .unwrap();
    input.unit = "N.m".into();
    let e = ssd_of(&env, &cable, 2).map_err(|e| e.to_string());
    assert!(e.is_err_and(|m| m.contains("same type and unit")));
}

#[test]
fn the_experiment_is_the_fmus_default_experiment() {
    let (env, cable) = rendered();
    let ssd = ssd_of(&env, &cable, 2).unwrap();
    let de = &cable.default_experiment;
    assert!(ssd.contains(&format!(
        "<ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\"/>",
        de["startTime"], de["stopTime"]
    )));
    assert!(ssd.contains(&format!("stepSize=\"{}\"", de["stepSize"])));
    let mut other = env.clone();
    other
        .default_experiment
        .insert("stepSize".into(), "1".into());
    assert!(ssd_of(&other, &cable, 2).is_err());
}
