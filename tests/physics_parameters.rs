//! Parameter and geometry validation (SPEC §3, §9): random valid layouts are accepted, any
//! single invalid field is rejected with an error naming that field and carrying its value.

use omega_cable::model::geometry::CableGeometry;
use omega_cable::model::tension::TensionBounds;
use omega_cable::model::{Model, ParameterError, Parameters};
use proptest::prelude::*;

const HALF_PI: f64 = std::f64::consts::FRAC_PI_2;

fn error_name(e: &ParameterError) -> &'static str {
    match e {
        ParameterError::NonFinite { name, .. } | ParameterError::OutOfRange { name, .. } => name,
        ParameterError::InconsistentTensionBounds { .. } => "tension bounds",
        ParameterError::UnknownChoice { name, .. } | ParameterError::WrongKind { name, .. } => name,
    }
}

fn error_value(e: &ParameterError) -> f64 {
    match e {
        ParameterError::NonFinite { value, .. } | ParameterError::OutOfRange { value, .. } => {
            *value
        }
        ParameterError::InconsistentTensionBounds { min, .. } => *min,
        ParameterError::UnknownChoice { code, .. } => f64::from(*code),
        ParameterError::WrongKind { .. } => f64::NAN,
    }
}

/// Angles strictly inside (0, π/2).
fn open_angle() -> impl Strategy<Value = f64> {
    (1e-6f64..HALF_PI - 1e-6).prop_filter("open interval", |a| *a > 0.0 && *a < HALF_PI)
}

/// Angles outside the open interval (0, π/2), or not finite.
fn bad_angle() -> impl Strategy<Value = f64> {
    prop_oneof![
        -10.0f64..=0.0,
        HALF_PI..10.0,
        Just(HALF_PI),
        Just(0.0),
        Just(-0.0),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
    ]
}

fn bad_radius() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1e4f64..=0.0,
        Just(0.0),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
    ]
}

fn same_bits_or_nan(a: f64, b: f64) -> bool {
    (a.is_nan() && b.is_nan()) || a == b
}

proptest! {
    #[test]
    fn valid_geometry_is_accepted(
        phi in open_angle(), theta in open_angle(), lat in open_angle(),
        r1 in 1.0f64..1e5, rb in 1.0f64..1e5,
    ) {
        let g = CableGeometry::new(phi, theta, lat, r1, rb);
        prop_assert!(g.is_ok(), "{g:?}");
        let p = Parameters {
            phi, theta, latitude: lat, concentrator_radius: r1, antenna_radius: rb,
            ..Parameters::default()
        };
        prop_assert!(p.validate().is_ok());
        prop_assert!(Model::new(p).is_ok());
    }

    #[test]
    fn invalid_geometry_names_the_field(
        field in 0usize..5, bad_a in bad_angle(), bad_r in bad_radius(),
        phi in open_angle(), theta in open_angle(), lat in open_angle(),
        r1 in 1.0f64..1e5, rb in 1.0f64..1e5,
    ) {
        let mut args = [phi, theta, lat, r1, rb];
        let names = ["phi", "theta", "latitude", "concentrator_radius", "antenna_radius"];
        let bad = if field < 3 { bad_a } else { bad_r };
        args[field] = bad;
        let err = CableGeometry::new(args[0], args[1], args[2], args[3], args[4]).unwrap_err();
        prop_assert_eq!(error_name(&err), names[field]);
        prop_assert!(same_bits_or_nan(error_value(&err), bad));
        prop_assert!(err.to_string().contains(names[field]));
        if bad.is_finite() {
            let is_out_of_range = matches!(err, ParameterError::OutOfRange { .. });
            prop_assert!(is_out_of_range);
        } else {
            let is_non_finite = matches!(err, ParameterError::NonFinite { .. });
            prop_assert!(is_non_finite);
        }
        // The same through Parameters::validate and Model::new.
        let p = Parameters {
            phi: args[0], theta: args[1], latitude: args[2],
            concentrator_radius: args[3], antenna_radius: args[4],
            ..Parameters::default()
        };
        let err = Model::new(p).unwrap_err();
        prop_assert_eq!(error_name(&err), names[field]);
    }
}

/// Every scalar parameter: (field name, setter).
type Setter = fn(&mut Parameters, f64);

fn scalar_fields() -> Vec<(&'static str, Setter)> {
    vec![
        ("phi", |p, v| p.phi = v),
        ("theta", |p, v| p.theta = v),
        ("latitude", |p, v| p.latitude = v),
        ("concentrator_radius", |p, v| p.concentrator_radius = v),
        ("antenna_radius", |p, v| p.antenna_radius = v),
        ("concentrator.mass", |p, v| p.concentrator.mass = v),
        ("concentrator.inertia[0]", |p, v| {
            p.concentrator.inertia[0] = v
        }),
        ("concentrator.inertia[1]", |p, v| {
            p.concentrator.inertia[1] = v
        }),
        ("concentrator.inertia[2]", |p, v| {
            p.concentrator.inertia[2] = v
        }),
        ("pv.mass", |p, v| p.pv.mass = v),
        ("pv.inertia[0]", |p, v| p.pv.inertia[0] = v),
        ("pv.inertia[1]", |p, v| p.pv.inertia[1] = v),
        ("pv.inertia[2]", |p, v| p.pv.inertia[2] = v),
        ("pv_offset", |p, v| p.pv_offset = v),
        ("orbit_rate", |p, v| p.orbit_rate = v),
        ("obliquity", |p, v| p.obliquity = v),
        ("time_origin", |p, v| p.time_origin = v),
        ("mu", |p, v| p.mu = v),
        ("tension_min", |p, v| p.tension_min = v),
        ("tension_target", |p, v| p.tension_target = v),
        ("tension_max", |p, v| p.tension_max = v),
        ("delta1", |p, v| p.delta1 = v),
        ("delta2", |p, v| p.delta2 = v),
    ]
}

#[test]
fn defaults_are_valid() {
    assert_eq!(Parameters::default().validate(), Ok(()));
}

#[test]
fn every_non_finite_parameter_is_named() {
    for (name, set) in scalar_fields() {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut p = Parameters::default();
            set(&mut p, bad);
            match p.validate() {
                Err(ParameterError::NonFinite { name: n, value, .. }) => {
                    assert_eq!(n, name);
                    assert!(same_bits_or_nan(value, bad));
                }
                other => panic!("{name} = {bad}: expected NonFinite, got {other:?}"),
            }
        }
    }
}

#[test]
fn every_out_of_range_parameter_is_named() {
    let deg = std::f64::consts::PI / 180.0;
    let cases: Vec<(&str, f64)> = vec![
        ("phi", 0.0),
        ("phi", 90.0 * deg),
        ("theta", -deg),
        ("latitude", 95.0 * deg),
        ("concentrator_radius", 0.0),
        ("antenna_radius", -5.0),
        ("concentrator.mass", 0.0),
        ("concentrator.inertia[1]", -1.0),
        ("pv.mass", -2.0),
        ("pv.inertia[2]", 0.0),
        ("orbit_rate", 0.0),
        ("obliquity", -0.1),
        ("obliquity", 90.0 * deg),
        ("mu", 0.0),
        ("delta1", 0.0),
        ("delta2", -1.0),
    ];
    let fields = scalar_fields();
    for (name, bad) in cases {
        let set = fields.iter().find(|(n, _)| *n == name).unwrap().1;
        let mut p = Parameters::default();
        set(&mut p, bad);
        match p.validate() {
            Err(ParameterError::OutOfRange { name: n, value, .. }) => {
                assert_eq!(n, name);
                assert_eq!(value, bad);
            }
            other => panic!("{name} = {bad}: expected OutOfRange, got {other:?}"),
        }
    }
    // Allowed edge values: ε = 0, d2 of either sign.
    for (name, ok) in [
        ("obliquity", 0.0),
        ("pv_offset", -50.0),
        ("pv_offset", 50.0),
    ] {
        let set = fields.iter().find(|(n, _)| *n == name).unwrap().1;
        let mut p = Parameters::default();
        set(&mut p, ok);
        assert_eq!(p.validate(), Ok(()), "{name} = {ok}");
    }
}

#[test]
fn tension_bounds_must_be_ordered() {
    for (min, target, max) in [
        (0.0, 200.0, 1000.0),
        (-1.0, 200.0, 1000.0),
        (300.0, 200.0, 1000.0),
        (1.0, 2000.0, 1000.0),
    ] {
        let p = Parameters {
            tension_min: min,
            tension_target: target,
            tension_max: max,
            ..Parameters::default()
        };
        // F_min ≤ 0 is outside tensionMin's own range (0, ∞); the others break the order
        let expected = if min <= 0.0 {
            matches!(
                p.validate(),
                Err(ParameterError::OutOfRange {
                    name: "tension_min",
                    ..
                })
            )
        } else {
            matches!(p.validate(), Err(ParameterError::InconsistentTensionBounds { min: a, target: b, max: c, .. })
                if (a, b, c) == (min, target, max))
        };
        assert!(expected, "{min} {target} {max}: {:?}", p.validate());
    }
    let mut model = Model::new(Parameters::default()).unwrap();
    let bad = TensionBounds {
        min: 5.0,
        target: 4.0,
        max: 10.0,
    };
    assert!(model.set_tension_bounds(bad).is_err());
    assert_eq!(
        model.parameters().tension_target,
        200.0,
        "rejected bounds must not be applied"
    );
    let good = TensionBounds {
        min: 5.0,
        target: 150.0,
        max: 900.0,
    };
    model.set_tension_bounds(good).unwrap();
    assert_eq!(model.tension_bounds(), good);
    assert_eq!(model.parameters().tension_min, 5.0);
    // Equal bounds are allowed (0 < F_min = F* = F_max).
    let equal = TensionBounds {
        min: 7.0,
        target: 7.0,
        max: 7.0,
    };
    assert!(model.set_tension_bounds(equal).is_ok());
    let nan = TensionBounds {
        min: f64::NAN,
        target: 7.0,
        max: 7.0,
    };
    assert!(matches!(
        model.set_tension_bounds(nan),
        Err(ParameterError::NonFinite {
            name: "tension_min",
            ..
        })
    ));
}
