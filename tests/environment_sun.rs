//! Sun direction of the environment model (SPEC §10) against the explicit frame chain
//! A^(bE) A^(ES) ŝ^S, the paper's Sun (SPEC §2) and the PV attitude of `model::attitude`.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use nalgebra::{Matrix3, Vector3};
use omega_cable::environment::{
    EnvironmentModel, EnvironmentParameters, SUN_MEAN_MOTION, day_of_year_from_sun_longitude,
    sun_longitude_from_day_of_year,
};
use omega_cable::model::{AttitudeModel, Parameters};

fn frozen(longitude: f64) -> EnvironmentParameters {
    EnvironmentParameters {
        sun_longitude_epoch: longitude,
        annual_motion: false,
        ..EnvironmentParameters::default()
    }
}

/// SPEC §2: A^(ES) = [[1,0,0],[0,C,−S],[0,S,C]], A^(bE) = [[c,s,0],[0,0,−1],[−s,c,0]].
fn sun_by_matrices(phase: f64, longitude: f64, obliquity: f64) -> Vector3<f64> {
    let (s, c) = phase.sin_cos();
    let (big_s, big_c) = obliquity.sin_cos();
    let a_es = Matrix3::new(1.0, 0.0, 0.0, 0.0, big_c, -big_s, 0.0, big_s, big_c);
    let a_be = Matrix3::new(c, s, 0.0, 0.0, 0.0, -1.0, -s, c, 0.0);
    a_be * a_es * Vector3::new(longitude.cos(), longitude.sin(), 0.0)
}

#[test]
fn sun_direction_equals_the_frame_chain_for_any_time_and_longitude() {
    let params = Parameters::default();
    let mut worst: f64 = 0.0;
    for k in 0..50 {
        let longitude = -3.0 + 0.173 * k as f64; // −172° … 314°, not wrapped
        let env = EnvironmentModel::new(&params, &frozen(longitude)).unwrap();
        for j in 0..50 {
            let t = -40_000.0 + 3_917.3 * j as f64;
            let got = env.evaluate(t).sun_direction_b;
            let want = sun_by_matrices(params.orbit_rate * t, longitude, params.obliquity);
            worst = worst.max((got - want).norm());
            assert!((got.norm() - 1.0).abs() < 1e-15);
        }
    }
    assert!(worst < 1e-15, "worst difference {worst}");
}

#[test]
fn june_solstice_frozen_is_the_papers_sun_and_the_pv_axis_points_at_it() {
    // SPEC §10: λ_s = 90° gives ŝ^b = (sC, −S, cC). SPEC §2: the PV's Z_2 axis (third row of
    // A^(2b)) is the Sun direction, i.e. anti-parallel to the light, which travels along −ŝ.
    for time_origin in [0.0, 12_345.6] {
        let params = Parameters {
            time_origin,
            ..Parameters::default()
        };
        let env = EnvironmentModel::new(&params, &frozen(FRAC_PI_2)).unwrap();
        let attitude = AttitudeModel::from_parameters(&params);
        let (big_s, big_c) = params.obliquity.sin_cos();
        for k in 0..=240 {
            let t = k as f64 * 360.0;
            let (s, c) = (params.orbit_rate * (t - time_origin)).sin_cos();
            let sun = env.evaluate(t).sun_direction_b;
            let paper = Vector3::new(s * big_c, -big_s, c * big_c);
            assert!((sun - paper).norm() < 1e-15, "t = {t}: {sun} vs {paper}");
            let pv_z = attitude.pv_dcm(t).row(2).transpose();
            assert!((sun - pv_z).norm() < 1e-14, "t = {t}: PV axis {pv_z}");
        }
    }
}

#[test]
fn declination_is_the_suns_height_above_the_orbit_plane() {
    // −Y_b is the orbit normal (SPEC §1), so −ŝ_y = sin δ = sin ε sin λ_s at every time.
    let params = Parameters::default();
    for longitude_deg in [0.0, 30.0, 90.0, 180.0, 250.0] {
        let lambda = longitude_deg * PI / 180.0;
        let env = EnvironmentModel::new(&params, &frozen(lambda)).unwrap();
        for t in [0.0, 5_000.0, 43_200.0, 80_000.0] {
            let sun = env.evaluate(t).sun_direction_b;
            assert!((-sun.y - params.obliquity.sin() * lambda.sin()).abs() < 1e-15);
        }
    }
}

#[test]
fn annual_motion_advances_the_longitude_at_the_mean_rate() {
    let params = Parameters::default();
    let env = EnvironmentModel::new(&params, &EnvironmentParameters::default()).unwrap();
    let day = 86_400.0;
    // n_s = 2π/(365.2422 · 86400 s) = 1.991e-7 rad/s, 0.98565°/day.
    assert!((SUN_MEAN_MOTION - 2.0 * PI / (365.2422 * day)).abs() < 1e-22);
    let per_day = env.sun_longitude(day) - env.sun_longitude(0.0);
    assert!((per_day.to_degrees() - 360.0 / 365.2422).abs() < 1e-12);
    // One tropical year later the longitude is back (wrapped output).
    let year = 365.2422 * day;
    let wrapped = env.evaluate(year).sun_longitude;
    assert!((wrapped - FRAC_PI_2).abs() < 1e-9, "{wrapped}");
    // At t = 0 the annual Sun is the paper's Sun; a day later it has moved by ~0.99°.
    let frozen_env = EnvironmentModel::new(&params, &frozen(FRAC_PI_2)).unwrap();
    assert_eq!(
        env.evaluate(0.0).sun_direction_b,
        frozen_env.evaluate(0.0).sun_direction_b
    );
    let drift = env
        .evaluate(day)
        .sun_direction_b
        .angle(&frozen_env.evaluate(day).sun_direction_b);
    assert!(
        drift.to_degrees() > 0.85 && drift.to_degrees() < 1.0,
        "{}",
        drift.to_degrees()
    );
}

#[test]
fn day_of_year_helper() {
    // d = 172 (21 June) ↦ 90°; a quarter year later 180°; the mean March equinox is d ≈ 80.69.
    assert_eq!(sun_longitude_from_day_of_year(172.0), FRAC_PI_2);
    assert!((sun_longitude_from_day_of_year(172.0 + 365.2422 / 4.0) - PI).abs() < 1e-15);
    let march = day_of_year_from_sun_longitude(0.0);
    assert!((march - (172.0 - 365.2422 / 4.0)).abs() < 1e-12);
    assert!((march - 80.69).abs() < 0.01, "{march}");
    let september = day_of_year_from_sun_longitude(PI);
    assert!((september - 263.31).abs() < 0.01, "{september}");
    for d in [1.0, 79.5, 172.0, 200.25, 300.0, 365.0] {
        let back = day_of_year_from_sun_longitude(sun_longitude_from_day_of_year(d));
        let lambda = sun_longitude_from_day_of_year(d).rem_euclid(TAU);
        assert!(lambda >= 0.0);
        let diff = (back - d).rem_euclid(365.2422);
        assert!(diff < 1e-9 || 365.2422 - diff < 1e-9, "{d} {back}");
    }
}
