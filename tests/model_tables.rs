//! The parameter and output tables are the single source of truth: the record type, the
//! tables of docs/variables.md, the config template and the unstretched-length output follow from them.

use omega_cable::model::parameters::{ParameterKind, Value, markdown_table};
use omega_cable::model::record::{self, csv_order, fmi_order};
use omega_cable::model::{
    CriteriaMonitor, DayRecord, Model, OUTPUTS, PARAMETERS, Parameters, Vocabulary, Wrench,
};
use serde_json::Value as Json;

/// Visit every numeric / boolean leaf of a JSON value in order.
fn leaves(v: &mut Json, f: &mut dyn FnMut(&mut Json)) {
    match v {
        Json::Array(a) => a.iter_mut().for_each(|x| leaves(x, f)),
        Json::Object(o) => o.values_mut().for_each(|x| leaves(x, f)),
        Json::Number(_) | Json::Bool(_) => f(v),
        _ => {}
    }
}

#[test]
fn every_record_scalar_is_read_by_exactly_one_output_entry() {
    // Give every numeric leaf of a DayRecord a distinct value 1, 2, 3, … (time is leaf 0).
    let mut json = serde_json::to_value(DayRecord::default()).unwrap();
    let (mut numbers, mut booleans) = (0usize, 0usize);
    leaves(&mut json, &mut |x| match x {
        Json::Number(_) => {
            *x = Json::from(numbers as f64);
            numbers += 1;
        }
        _ => booleans += 1,
    });
    let record: DayRecord = serde_json::from_value(json.clone()).unwrap();
    let mut seen: Vec<f64> = fmi_order()
        .iter()
        .filter(|c| c.spec.kind == record::OutputKind::Real)
        .map(|c| c.spec.read(&record, c.index))
        .collect();
    seen.push(record.time);
    seen.sort_by(f64::total_cmp);
    let expected: Vec<f64> = (0..numbers).map(|i| i as f64).collect();
    assert_eq!(
        seen, expected,
        "Real outputs must read each record number once"
    );
    // Booleans: toggling each boolean leaf changes exactly one Boolean output.
    let bool_outputs: Vec<_> = fmi_order()
        .into_iter()
        .filter(|c| c.spec.kind == record::OutputKind::Boolean)
        .collect();
    assert_eq!(bool_outputs.len(), booleans);
    for b in 0..booleans {
        let mut toggled = json.clone();
        let mut i = 0;
        leaves(&mut toggled, &mut |x| {
            if let Json::Bool(v) = x {
                if i == b {
                    *v = !*v;
                }
                i += 1;
            }
        });
        let t: DayRecord = serde_json::from_value(toggled).unwrap();
        let changed = bool_outputs
            .iter()
            .filter(|c| c.spec.read(&t, c.index) != c.spec.read(&record, c.index))
            .count();
        assert_eq!(changed, 1, "boolean leaf {b}");
    }
    // CSV and FMI order list the same components.
    assert_eq!(csv_order().count(), fmi_order().len());
}

/// The text between `<!-- name:begin -->` and `<!-- name:end -->` in docs/variables.md.
fn marked_section(readme: &str, name: &str) -> Option<(usize, usize)> {
    let begin = format!("<!-- {name}:begin -->\n");
    let end = format!("<!-- {name}:end -->");
    let a = readme.find(&begin)? + begin.len();
    let b = readme[a..].find(&end)? + a;
    Some((a, b))
}

#[test]
fn docs_variable_tables_are_generated_from_the_tables() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/variables.md");
    let mut readme = std::fs::read_to_string(path).unwrap();
    // OMEGA_UPDATE_README: the name from when these tables were in the README.
    let update = std::env::var_os("OMEGA_UPDATE_DOCS").is_some()
        || std::env::var_os("OMEGA_UPDATE_README").is_some();
    for (name, text) in [
        ("parameters", markdown_table()),
        ("outputs", record::markdown_table()),
        ("inputs", omega_cable::model::inputs::markdown_table()),
    ] {
        let (a, b) = marked_section(&readme, name).unwrap_or_else(|| {
            panic!("docs/variables.md lacks the <!-- {name}:begin/end --> markers")
        });
        if update {
            readme.replace_range(a..b, &text);
        } else {
            assert_eq!(
                &readme[a..b],
                text,
                "docs/variables.md's {name} table differs from the table in the code; regenerate with \
                 OMEGA_UPDATE_DOCS=1 cargo test --test model_tables"
            );
        }
    }
    if update {
        std::fs::write(path, readme).unwrap();
    }
}

#[test]
fn every_parameter_appears_once_in_the_docs_table() {
    let table = markdown_table();
    for spec in PARAMETERS.iter() {
        let rows = table
            .lines()
            .filter(|l| l.starts_with(&format!("| `{}", spec.fmi_name)))
            .filter(|l| {
                let name = l.split('`').nth(1).unwrap_or("");
                name == spec.fmi_name || name.starts_with(&format!("{}[", spec.fmi_name))
            })
            .count();
        assert_eq!(rows, 1, "{}", spec.fmi_name);
    }
    assert_eq!(OUTPUTS.len(), record::markdown_table().lines().count() - 2);
}

#[test]
fn range_edges_are_enforced_exactly_as_declared() {
    // Independent of the table: the admissible sets SPEC §3/§6/§9 state for a few parameters.
    let half_pi = std::f64::consts::FRAC_PI_2;
    let check = |set: fn(&mut Parameters, f64), x: f64| {
        let mut p = Parameters::default();
        set(&mut p, x);
        p.validate().is_ok()
    };
    for (name, set, ok, bad) in [
        (
            "phi",
            (|p, x| p.phi = x) as fn(&mut Parameters, f64),
            vec![1e-9, 1.0, half_pi - 1e-9],
            vec![0.0, half_pi, -0.1, 2.0],
        ),
        (
            "obliquity",
            |p, x| p.obliquity = x,
            vec![0.0, 0.4],
            vec![-1e-9, half_pi],
        ),
        (
            "pv_offset",
            |p, x| p.pv_offset = x,
            vec![-10.0, 0.0, 10.0],
            vec![f64::NAN],
        ),
        (
            "tension_min",
            |p, x| p.tension_min = x,
            vec![1e-9, 200.0],
            vec![0.0, 200.1],
        ),
        (
            "cable_stiffness",
            |p, x| p.cable_stiffness = x,
            vec![1.0, f64::MAX],
            vec![0.0, -1.0, f64::INFINITY],
        ),
    ] {
        for x in ok {
            assert!(check(set, x), "{name} = {x} must be accepted");
        }
        for x in bad {
            assert!(!check(set, x), "{name} = {x} must be rejected");
        }
    }
    // And the FMI/XML bounds derived from the table admit exactly the validated values.
    for spec in PARAMETERS.iter() {
        if let ParameterKind::Real { range, .. } = spec.kind {
            for bound in [range.inclusive_min(), range.inclusive_max()]
                .into_iter()
                .flatten()
            {
                let mut p = Parameters::default();
                spec.set(&mut p, 0, Value::Real(bound));
                // the tension rule may reject an extreme bound for reasons of order only
                let e = spec.check(0, Value::Real(bound));
                assert!(e.is_ok(), "{} bound {bound}: {e:?}", spec.fmi_name);
            }
            if let Some(lo) = range.inclusive_min() {
                assert!(
                    spec.check(0, Value::Real(lo.next_down())).is_err(),
                    "{}",
                    spec.fmi_name
                );
            }
            if let Some(hi) = range.inclusive_max() {
                assert!(
                    spec.check(0, Value::Real(hi.next_up())).is_err(),
                    "{}",
                    spec.fmi_name
                );
            }
        }
    }
}

#[test]
fn errors_name_the_parameter_in_each_vocabulary() {
    let mut p = Parameters::default();
    p.pv.inertia[1] = -1.0;
    let e = p.validate().unwrap_err();
    assert!(
        e.describe(Vocabulary::Fmi).starts_with("pvInertia[2]: "),
        "{}",
        e.describe(Vocabulary::Fmi)
    );
    assert!(
        e.describe(Vocabulary::Config)
            .starts_with("pv_inertia_kg_m2[1]: ")
    );
    assert!(e.to_string().contains("pv.inertia[1]"));
    let p = Parameters {
        phi: 100f64.to_radians(),
        ..Default::default()
    };
    let e = p.validate().unwrap_err();
    let config = e.describe(Vocabulary::Config);
    assert!(
        config.contains("phi_deg") && config.contains("(0, 90) deg") && config.contains("100"),
        "{config}"
    );
    let fmi = e.describe(Vocabulary::Fmi);
    assert!(fmi.starts_with("phi: ") && fmi.contains(" rad"), "{fmi}");
}

#[test]
fn unstretched_length_follows_hookes_law_and_is_the_length_for_rigid_cables() {
    let zero = Wrench::zeros();
    for ea in [f64::MAX, 2.0e6, 5.0e4] {
        let p = Parameters {
            cable_stiffness: ea,
            ..Parameters::default()
        };
        let mut model = Model::new(p).unwrap();
        let mut monitor = CriteriaMonitor::new();
        for t in [0.0, 3600.0, 40000.0] {
            let (r, s) = model.step(t, &zero, &mut monitor);
            for j in 0..8 {
                if ea == f64::MAX {
                    assert_eq!(r.unstretched_lengths[j], s.lengths[j], "rigid cable");
                } else {
                    // elastic cable: stretched length = L0 (1 + F/EA), strain F/EA
                    let stretch = s.lengths[j] - r.unstretched_lengths[j];
                    let strain = stretch / r.unstretched_lengths[j];
                    assert!(
                        (strain - s.tensions[j] / ea).abs() < 1e-12,
                        "EA {ea}: {strain}"
                    );
                    assert!(stretch > 0.0);
                }
            }
        }
    }
}

#[test]
fn config_template_round_trips_every_parameter() {
    use omega_cable::cli::config::ConfigFile;
    let mut p = Parameters {
        phi: 0.7,
        ..Default::default()
    };
    p.pv.inertia = [1.0, 2.0, 3.0];
    p.gravity = omega_cable::model::GravityModel::Gradient;
    p.time_origin = 1234.5;
    let text = toml::to_string(&ConfigFile::from_parameters(&p)).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("c.toml");
    std::fs::write(&path, &text).unwrap();
    let mut q = Parameters::default();
    ConfigFile::load(&path).unwrap().apply(&mut q);
    // angles (in degrees at the edge) to 1e-12 relative; everything else exact
    for (a, b) in [
        (&mut q.phi, p.phi),
        (&mut q.theta, p.theta),
        (&mut q.latitude, p.latitude),
        (&mut q.obliquity, p.obliquity),
    ] {
        assert!((*a - b).abs() <= 1e-12 * b.abs(), "{text}");
        *a = b;
    }
    assert_eq!(q, p, "{text}");
    for spec in PARAMETERS.iter() {
        let listed = text
            .lines()
            .any(|l| l.starts_with(&format!("{} = ", spec.config_key)));
        let expected = spec.exposure == omega_cable::model::parameters::Exposure::Everywhere;
        assert_eq!(listed, expected, "{}", spec.config_key);
    }
}

#[test]
fn write_is_the_inverse_of_read_for_every_output_component() {
    let mut k = 0.0;
    let record = DayRecord::from_outputs(-1.0, |spec, _| {
        k += 1.0;
        if spec.kind == record::OutputKind::Boolean {
            1.0
        } else {
            k
        }
    });
    let mut expected = 0.0;
    for c in csv_order() {
        expected += 1.0;
        let want = if c.spec.kind == record::OutputKind::Boolean {
            1.0
        } else {
            expected
        };
        assert_eq!(
            c.spec.read(&record, c.index),
            want,
            "{}",
            c.spec.fmi_component_name(c.index)
        );
    }
    assert_eq!(record.time, -1.0);
}
