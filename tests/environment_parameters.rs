//! Environment parameters as data, in the shared table machinery (`ParameterSpec`): the table
//! agrees with the struct defaults, every rule rejects what it should naming the FMI variable,
//! and the table's setters round-trip and touch only their field.

use std::collections::HashSet;
use std::f64::consts::PI;

use omega_cable::environment::{
    ENVIRONMENT_PARAMETERS, EnvironmentModel, EnvironmentParameterError, EnvironmentParameters,
    Optics, ReactionMode, ShadowModel,
};
use omega_cable::model::Parameters;
use omega_cable::model::table::{ParameterError, Value};

fn rejected(p: &EnvironmentParameters) -> EnvironmentParameterError {
    let e = p.validate().expect_err("must be rejected");
    // EnvironmentModel::new applies the same rules (compared as text: NaN != NaN).
    let via_model = EnvironmentModel::new(&Parameters::default(), p).unwrap_err();
    assert_eq!(via_model.to_string(), e.to_string());
    e
}

#[test]
fn defaults_are_valid_and_equal_the_table() {
    let d = EnvironmentParameters::default();
    d.validate().unwrap();
    EnvironmentModel::new(&Parameters::default(), &d).unwrap();
    for spec in &ENVIRONMENT_PARAMETERS {
        for k in 0..spec.len() {
            assert_eq!(spec.get(&d, k), spec.defaults[k], "{}", spec.fmi_name);
        }
        spec.check_all(&d).unwrap();
    }
    assert_eq!(d.sun_longitude_epoch, PI / 2.0);
    assert_eq!(d.concentrator_area, PI * 1500.0 * 1500.0);
    assert_eq!(d.antenna_area, PI * 500.0 * 500.0);
    assert_eq!(d.reaction_mode, ReactionMode::AntennaStationKeeping);
    assert_eq!(d.shadow_model, ShadowModel::Cylindrical);
    assert_eq!(d.antenna_mass, 1.0e6);
    assert_eq!(d.solar_pressure, 4.56e-6);
    assert_eq!(d.earth_radius, 6_378_137.0);
}

#[test]
fn names_are_unique_and_setters_touch_only_their_field() {
    let mut fmi = HashSet::new();
    let mut vrs = HashSet::new();
    for spec in &ENVIRONMENT_PARAMETERS {
        assert!(fmi.insert(spec.fmi_name), "duplicate {}", spec.fmi_name);
        for k in 0..spec.len() {
            assert!(
                vrs.insert(spec.value_reference + k as u32),
                "{}",
                spec.fmi_name
            );
        }
        let f = spec.fmi_name;
        assert!(
            f.chars().next().unwrap().is_ascii_lowercase() && !f.contains('_'),
            "{f}"
        );
    }
    let d = EnvironmentParameters::default();
    for (i, spec) in ENVIRONMENT_PARAMETERS.iter().enumerate() {
        for k in 0..spec.len() {
            let mut p = d;
            let value = match spec.defaults[k] {
                Value::Real(_) => Value::Real(0.125 + i as f64),
                Value::Integer(c) => Value::Integer(3 - c),
                Value::Boolean(b) => Value::Boolean(!b),
            };
            spec.set(&mut p, k, value);
            for other in &ENVIRONMENT_PARAMETERS {
                for j in 0..other.len() {
                    let same = std::ptr::eq(other, spec) && j == k;
                    let want = if same { value } else { other.defaults[j] };
                    assert_eq!(
                        other.get(&p, j),
                        want,
                        "{} changed {}",
                        spec.fmi_name,
                        other.fmi_name
                    );
                }
            }
        }
    }
    // unknown choices are refused by the table check (the setter ignores them)
    let shadow = ENVIRONMENT_PARAMETERS
        .iter()
        .find(|s| s.fmi_name == "shadowModel")
        .unwrap();
    assert!(matches!(
        shadow.check(0, Value::Integer(3)),
        Err(ParameterError::UnknownChoice { .. })
    ));
    let mut p = d;
    shadow.set(&mut p, 0, Value::Integer(3));
    assert_eq!(p.shadow_model, ShadowModel::Cylindrical);
}

#[test]
fn negative_area_nan_epoch_and_infinite_pressure_are_named() {
    let d = EnvironmentParameters::default();
    let e = rejected(&EnvironmentParameters {
        antenna_area: -1.0,
        ..d
    });
    assert_eq!(e.fmi_variables(), "antennaArea");
    assert!(matches!(
        e,
        EnvironmentParameterError::Parameter(ParameterError::OutOfRange { .. })
    ));
    assert!(
        e.fmi_message().contains("antennaArea") && e.fmi_message().contains("[0, inf)"),
        "{e}"
    );

    let e = rejected(&EnvironmentParameters {
        sun_longitude_epoch: f64::NAN,
        ..d
    });
    assert_eq!(e.fmi_variables(), "sunLongitudeEpoch");
    assert!(matches!(
        e,
        EnvironmentParameterError::Parameter(ParameterError::NonFinite { .. })
    ));

    let e = rejected(&EnvironmentParameters {
        solar_pressure: f64::INFINITY,
        ..d
    });
    assert_eq!(e.fmi_variables(), "solarPressure");
    let e = rejected(&EnvironmentParameters {
        pressure_centre: [0.0, f64::NAN, 0.0],
        ..d
    });
    assert_eq!(e.fmi_variables(), "pressureCentre[2]");
}

#[test]
fn optical_fractions_must_each_lie_in_0_1_and_sum_to_1() {
    let d = EnvironmentParameters::default();
    let e = rejected(&EnvironmentParameters {
        antenna_optics: Optics {
            absorbed: 1.0,
            specular: 0.1,
            diffuse: 0.0,
        },
        ..d
    });
    match &e {
        EnvironmentParameterError::OpticsSum {
            names,
            sum,
            tolerance,
        } => {
            assert_eq!(names[0], "antennaAbsorbed");
            assert!((sum - 1.1).abs() < 1e-12 && *tolerance == 1e-9);
        }
        other => panic!("{other:?}"),
    }
    assert!(e.fmi_message().contains("antennaSpecular"), "{e}");
    let e = rejected(&EnvironmentParameters {
        pv_optics: Optics {
            absorbed: 1.5,
            specular: -0.5,
            diffuse: 0.0,
        },
        ..d
    });
    assert_eq!(e.fmi_variables(), "pvAbsorbed");
    let ok = EnvironmentParameters {
        concentrator_optics: Optics {
            absorbed: 0.5,
            specular: 0.25,
            diffuse: 0.25,
        },
        ..d
    };
    ok.validate().unwrap();
}

#[test]
fn cross_checks_and_shared_model_parameters() {
    let d = EnvironmentParameters::default();
    let e = EnvironmentModel::new(
        &Parameters::default(),
        &EnvironmentParameters {
            earth_radius: 5.0e7,
            ..d
        },
    )
    .unwrap_err();
    assert_eq!(e.fmi_variables(), "earthRadius");
    assert!(matches!(
        e,
        EnvironmentParameterError::EarthRadiusAboveOrbit { .. }
    ));
    let bad = Parameters {
        orbit_rate: -1.0,
        ..Parameters::default()
    };
    let e = EnvironmentModel::new(&bad, &d).unwrap_err();
    assert_eq!(e.fmi_variables(), "orbitRate");
}

#[test]
fn areas_follow_the_cable_model_radii() {
    let model = Parameters {
        concentrator_radius: 1000.0,
        antenna_radius: 200.0,
        ..Parameters::default()
    };
    let p = EnvironmentParameters::for_model(&model);
    assert_eq!(p.concentrator_area, PI * 1.0e6);
    assert_eq!(p.antenna_area, PI * 4.0e4);
    let env = EnvironmentModel::new(&model, &p).unwrap();
    let lit = (0..240)
        .map(|i| env.evaluate(i as f64 * 360.0))
        .find(|s| !s.eclipse)
        .unwrap();
    assert!((lit.external_force.norm() - 4.56e-6 * PI * 1.0e6).abs() < 1e-12);
    let env =
        EnvironmentModel::new(&Parameters::default(), &EnvironmentParameters::default()).unwrap();
    assert!((env.assembly_mass_share() - 5.54e6 / 6.54e6).abs() < 1e-15);
    assert!((env.orbit_radius() - 42_241_095.674).abs() < 1e-2);
}
