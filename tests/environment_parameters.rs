//! Environment parameters as data: the tables agree with the struct defaults, every rule
//! rejects what it should with the parameter's name, and the tables' setters round-trip.

use std::collections::HashSet;
use std::f64::consts::PI;

use omega_cable::environment::{
    BOOLEAN_PARAMETERS, Bound, EnvironmentModel, EnvironmentParameterError, EnvironmentParameters,
    INTEGER_PARAMETERS, Optics, REAL_PARAMETERS, Range, ReactionMode, ShadowModel,
};
use omega_cable::model::Parameters;

fn rejected(p: &EnvironmentParameters) -> EnvironmentParameterError {
    let e = p.validate().expect_err("must be rejected");
    // EnvironmentModel::new applies the same rules (compared as text: NaN != NaN).
    let via_model = EnvironmentModel::new(&Parameters::default(), p).unwrap_err();
    assert_eq!(via_model.to_string(), e.to_string());
    e
}

#[test]
fn defaults_are_valid_and_equal_the_tables() {
    let d = EnvironmentParameters::default();
    d.validate().unwrap();
    EnvironmentModel::new(&Parameters::default(), &d).unwrap();
    for row in REAL_PARAMETERS {
        assert_eq!((row.get)(&d), row.default, "{}", row.name);
        assert!(row.range.contains(row.default), "{}", row.name);
    }
    for row in INTEGER_PARAMETERS {
        assert_eq!((row.get)(&d), row.default, "{}", row.name);
    }
    for row in BOOLEAN_PARAMETERS {
        assert_eq!((row.get)(&d), row.default, "{}", row.name);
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
    let mut rust = HashSet::new();
    let mut fmi = HashSet::new();
    let names = REAL_PARAMETERS
        .iter()
        .map(|r| (r.name, r.fmi_name))
        .chain(INTEGER_PARAMETERS.iter().map(|r| (r.name, r.fmi_name)))
        .chain(BOOLEAN_PARAMETERS.iter().map(|r| (r.name, r.fmi_name)));
    for (r, f) in names {
        assert!(rust.insert(r), "duplicate {r}");
        assert!(fmi.insert(f), "duplicate {f}");
        assert!(
            f.chars().next().unwrap().is_ascii_lowercase() && !f.contains('_'),
            "{f}"
        );
    }
    for (k, row) in REAL_PARAMETERS.iter().enumerate() {
        let mut p = EnvironmentParameters::default();
        let value = 0.125 + k as f64;
        (row.set)(&mut p, value);
        for (j, other) in REAL_PARAMETERS.iter().enumerate() {
            let want = if j == k { value } else { other.default };
            assert_eq!(
                (other.get)(&p),
                want,
                "setting {} changed {}",
                row.name,
                other.name
            );
        }
    }
    let mut p = EnvironmentParameters::default();
    (INTEGER_PARAMETERS[0].set)(&mut p, 2).unwrap();
    (INTEGER_PARAMETERS[1].set)(&mut p, 1).unwrap();
    (BOOLEAN_PARAMETERS[0].set)(&mut p, false);
    assert_eq!(p.shadow_model, ShadowModel::Conical);
    assert_eq!(p.reaction_mode, ReactionMode::FreeFlying);
    assert!(!p.annual_motion);
    for row in INTEGER_PARAMETERS {
        for bad in [row.min - 1, row.max + 1] {
            let e = (row.set)(&mut p, bad).unwrap_err();
            assert_eq!(e.name(), row.name);
            assert!(matches!(e, EnvironmentParameterError::InvalidCode { .. }));
        }
    }
}

#[test]
fn negative_area_nan_epoch_and_infinite_pressure_are_named() {
    let d = EnvironmentParameters::default();
    let e = rejected(&EnvironmentParameters {
        antenna_area: -1.0,
        ..d
    });
    assert_eq!(e.name(), "antenna_area");
    assert!(matches!(e, EnvironmentParameterError::OutOfRange { .. }));
    assert!(
        e.to_string().contains("antenna_area") && e.to_string().contains("[0, inf)"),
        "{e}"
    );

    let e = rejected(&EnvironmentParameters {
        sun_longitude_epoch: f64::NAN,
        ..d
    });
    assert_eq!(e.name(), "sun_longitude_epoch");
    assert!(matches!(e, EnvironmentParameterError::NonFinite { .. }));

    let e = rejected(&EnvironmentParameters {
        solar_pressure: f64::INFINITY,
        ..d
    });
    assert_eq!(e.name(), "solar_pressure");
    let e = rejected(&EnvironmentParameters {
        earth_radius: 0.0,
        ..d
    });
    assert!(e.to_string().contains("(0, inf)"), "{e}");
    let e = rejected(&EnvironmentParameters {
        antenna_mass: -5.0,
        ..d
    });
    assert_eq!(e.name(), "antenna_mass");
    let e = rejected(&EnvironmentParameters {
        pressure_centre: [0.0, f64::NAN, 0.0],
        ..d
    });
    assert_eq!(e.name(), "pressure_centre[1]");
    // Zero areas and zero pressure are admissible (closed ends).
    EnvironmentParameters {
        antenna_area: 0.0,
        solar_pressure: 0.0,
        antenna_mass: 0.0,
        ..d
    }
    .validate()
    .unwrap();
}

#[test]
fn optical_fractions_must_each_lie_in_0_1_and_sum_to_1() {
    let d = EnvironmentParameters::default();
    let e = rejected(&EnvironmentParameters {
        antenna_optics: Optics {
            absorbed: 0.5,
            specular: 0.3,
            diffuse: 0.3,
        },
        ..d
    });
    match &e {
        EnvironmentParameterError::OpticsSum {
            names,
            sum,
            tolerance,
        } => {
            assert_eq!(names[0], "antenna_optics.absorbed");
            assert!((sum - 1.1).abs() < 1e-12 && *tolerance == 1e-9);
        }
        other => panic!("{other:?}"),
    }
    assert!(e.to_string().contains("antenna_optics.specular"), "{e}");
    let e = rejected(&EnvironmentParameters {
        pv_optics: Optics {
            absorbed: 1.5,
            specular: -0.5,
            diffuse: 0.0,
        },
        ..d
    });
    assert_eq!(e.name(), "pv_optics.absorbed");
    // Decimal fractions that sum to 1 in exact arithmetic pass (round-off ≪ 1e-9).
    EnvironmentParameters {
        concentrator_optics: Optics {
            absorbed: 0.7,
            specular: 0.2,
            diffuse: 0.1,
        },
        ..d
    }
    .validate()
    .unwrap();
    let off = 1.0 + 2e-9;
    let e = rejected(&EnvironmentParameters {
        concentrator_optics: Optics {
            absorbed: off,
            specular: 0.0,
            diffuse: 0.0,
        },
        ..d
    });
    assert_eq!(e.name(), "concentrator_optics.absorbed");
}

#[test]
fn cross_checks_and_shared_model_parameters() {
    let e = EnvironmentModel::new(
        &Parameters::default(),
        &EnvironmentParameters {
            earth_radius: 5.0e7,
            ..EnvironmentParameters::default()
        },
    )
    .unwrap_err();
    assert_eq!(e.name(), "earth_radius");
    assert!(matches!(
        e,
        EnvironmentParameterError::EarthRadiusAboveOrbit { .. }
    ));
    let e = EnvironmentModel::new(
        &Parameters {
            orbit_rate: f64::NAN,
            ..Parameters::default()
        },
        &EnvironmentParameters::default(),
    )
    .unwrap_err();
    assert_eq!(e.name(), "orbit_rate");
    assert!(matches!(e, EnvironmentParameterError::Model(_)));
}

#[test]
fn range_display_and_bounds() {
    let r = Range {
        min: Bound::Open(0.0),
        max: Bound::Closed(1.0),
    };
    assert_eq!(r.to_string(), "(0, 1]");
    assert!(!r.contains(0.0) && r.contains(1.0) && !r.contains(f64::NAN));
    assert_eq!(Range::FINITE.to_string(), "(-inf, inf)");
    assert!(!Range::FINITE.contains(f64::INFINITY));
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
    assert!((env.evaluate(0.0).external_force.norm() - 4.56e-6 * PI * 1.0e6).abs() < 1e-12);
    // Mass share of reaction mode 1: (M_1 + M_2)/(M_1 + M_2 + m_antenna).
    assert!((env.assembly_mass_share() - 5.54e6 / 6.54e6).abs() < 1e-15);
    assert!((env.orbit_radius() - 42_241_095.674).abs() < 1e-2);
}
