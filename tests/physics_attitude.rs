//! Attitude (SPEC §1–2) against independent computations: orthogonality of every DCM, Euler
//! extraction round trips, analytic Euler-angle derivatives and relative angular velocities
//! against central finite differences.

use nalgebra::{Matrix3, Vector3};
use omega_cable::model::Parameters;
use omega_cable::model::attitude::{
    AttitudeModel, concentrator_dcm_from_euler, concentrator_euler_angles, pv_dcm_from_euler,
    pv_euler_angles, rot_x, rot_y, rot_z,
};
use proptest::prelude::*;

fn model() -> AttitudeModel {
    AttitudeModel::from_parameters(&Parameters::default())
}

/// Times over two days, not on the 360 s grid.
fn times() -> impl Iterator<Item = f64> {
    (0..=480).map(|k| k as f64 * 360.0 + 17.3)
}

#[track_caller]
fn assert_rotation(a: &Matrix3<f64>, what: &str) {
    let orthogonality = (a * a.transpose() - Matrix3::identity()).norm();
    assert!(
        orthogonality < 1e-14,
        "{what}: |A Aᵀ − I| = {orthogonality}"
    );
    let det = a.determinant();
    assert!((det - 1.0).abs() < 1e-14, "{what}: det = {det}");
}

#[test]
fn every_dcm_is_a_proper_rotation() {
    let m = model();
    for t in times() {
        let a = m.evaluate(t);
        assert_rotation(&a.concentrator_dcm, &format!("A^(1b)({t})"));
        assert_rotation(&a.pv_dcm, &format!("A^(2b)({t})"));
        assert_eq!(a.concentrator_dcm, m.concentrator_dcm(t));
        assert_eq!(a.pv_dcm, m.pv_dcm(t));
    }
    for angle in [-2.0, 0.3, 1.4, 3.1] {
        assert_rotation(&rot_x(angle), "rot_x");
        assert_rotation(&rot_y(angle), "rot_y");
        assert_rotation(&rot_z(angle), "rot_z");
    }
}

/// SPEC §2: `A^(1b)` is a rotation by exactly ε about the body axis (c, 0, −s).
#[test]
fn concentrator_dcm_is_rotation_by_obliquity_about_c_0_minus_s() {
    let p = Parameters::default();
    let m = model();
    for t in times() {
        let (s, c) = (p.orbit_rate * t).sin_cos();
        let axis = Vector3::new(c, 0.0, -s);
        let a = m.concentrator_dcm(t);
        // Passive DCM of a rotation by ε about `axis`: fixes the axis, rotation angle ε.
        assert!((a * axis - axis).norm() < 1e-14);
        let angle = ((a.trace() - 1.0) / 2.0).clamp(-1.0, 1.0).acos();
        assert!(
            (angle - p.obliquity).abs() < 1e-7,
            "angle {angle} at t = {t}"
        );
    }
}

/// Eq. 6/7 and Eq. 15/16 round trips: the angles extracted from the model's DCMs rebuild them,
/// and random angles survive build → extract.
#[test]
fn euler_extraction_round_trips_along_the_day() {
    let m = model();
    for t in times() {
        let a = m.evaluate(t);
        let rebuilt = concentrator_dcm_from_euler(&a.concentrator.angles);
        assert!(
            (rebuilt - a.concentrator_dcm).norm() < 1e-14,
            "A^(1b) at t = {t}"
        );
        let rebuilt = pv_dcm_from_euler(&a.pv.angles);
        assert!((rebuilt - a.pv_dcm).norm() < 1e-14, "A^(2b) at t = {t}");
        let wrapped = pv_euler_angles(&a.pv_dcm);
        let tau = std::f64::consts::TAU;
        let turns = (a.pv.angles[2] - wrapped[2]) / tau;
        assert!((turns - turns.round()).abs() < 1e-12);
    }
}

proptest! {
    #[test]
    fn concentrator_euler_round_trip(
        alpha in -3.1f64..3.1, beta in -1.55f64..1.55, gamma in -3.1f64..3.1,
    ) {
        let angles = Vector3::new(alpha, beta, gamma);
        let dcm = concentrator_dcm_from_euler(&angles);
        let back = concentrator_euler_angles(&dcm);
        prop_assert!((back - angles).norm() < 1e-9, "{angles:?} -> {back:?}");
    }

    #[test]
    fn pv_euler_round_trip(
        alpha in -3.1f64..3.1, beta in -1.55f64..1.55, gamma in -3.1f64..3.1,
    ) {
        let angles = Vector3::new(alpha, beta, gamma);
        let dcm = pv_dcm_from_euler(&angles);
        let back = pv_euler_angles(&dcm);
        prop_assert!((back - angles).norm() < 1e-9, "{angles:?} -> {back:?}");
    }
}

/// Analytic (dual-number) Euler rates and accelerations against central differences of the
/// angles and of the rates. Step h = 5e-5/ω_E (0.69 s for the default rate): truncation error
/// ~ (ω_E h)² × (higher harmonics) ≤ 1e-8 relative (measured: error ∝ h²), round-off ≈ 1e-12, so
/// the tolerance is 1e-7 of the scale ω_E (rates) and ω_E² (accelerations); 1e-5 for the
/// plain second difference of the angles.
#[test]
fn euler_derivatives_match_central_differences() {
    for (orbit_rate, obliquity) in [(2.0 * std::f64::consts::PI / 86400.0, 0.409), (1e-4, 0.9)] {
        let m = AttitudeModel::new(orbit_rate, obliquity);
        let h = 5e-5 / orbit_rate;
        for t in times() {
            let (before, now, after) = (m.evaluate(t - h), m.evaluate(t), m.evaluate(t + h));
            for (name, prev, cur, next) in [
                (
                    "concentrator",
                    before.concentrator,
                    now.concentrator,
                    after.concentrator,
                ),
                ("pv", before.pv, now.pv, after.pv),
            ] {
                let rate_fd = (next.angles - prev.angles) / (2.0 * h);
                let acc_fd = (next.rates - prev.rates) / (2.0 * h);
                let acc_fd2 = (next.angles - 2.0 * cur.angles + prev.angles) / (h * h);
                let e1 = (rate_fd - cur.rates).norm() / orbit_rate;
                let e2 = (acc_fd - cur.accelerations).norm() / (orbit_rate * orbit_rate);
                let e3 = (acc_fd2 - cur.accelerations).norm() / (orbit_rate * orbit_rate);
                assert!(e1 < 1e-7, "{name} rates at t = {t}: relative error {e1}");
                assert!(
                    e2 < 1e-7,
                    "{name} accelerations at t = {t}: relative error {e2}"
                );
                assert!(
                    e3 < 1e-5,
                    "{name} accelerations (2nd diff) at t = {t}: {e3}"
                );
            }
        }
    }
}

/// Extract ω from Ȧ^(bi) = ω̃ A^(bi) (body coordinates), Ȧ by central differences.
fn rate_from_dcm(dcm: impl Fn(f64) -> Matrix3<f64>, t: f64, h: f64) -> Vector3<f64> {
    let a_dot = (dcm(t + h).transpose() - dcm(t - h).transpose()) / (2.0 * h);
    let skew = a_dot * dcm(t); // ω̃ = Ȧ^(bi) A^(ib)
    let asym = (skew - skew.transpose()) / 2.0;
    // Ȧ^(bi) A^(ib) is exactly skew; its finite-difference estimate only to O((ω h)²).
    assert!((skew - asym).norm() <= 1e-6 * skew.norm());
    Vector3::new(asym[(2, 1)], asym[(0, 2)], asym[(1, 0)])
}

/// SPEC §2 relative angular velocities ω_1/b = ω_E(−S s, 1 − C, −S c) and ω_2/b = (0, ω_E, 0)
/// against the angular velocity extracted from central differences of the DCMs
/// (h = 5e-5/ω_E, tolerance 1e-7 ω_E), and their body-frame derivatives against central differences.
#[test]
fn relative_angular_velocities_match_dcm_finite_differences() {
    for (orbit_rate, obliquity) in [(2.0 * std::f64::consts::PI / 86400.0, 0.409), (1e-4, 0.9)] {
        let m = AttitudeModel::new(orbit_rate, obliquity);
        let h = 5e-5 / orbit_rate;
        for t in times() {
            let a = m.evaluate(t);
            let w1 = rate_from_dcm(|t| m.concentrator_dcm(t), t, h);
            let w2 = rate_from_dcm(|t| m.pv_dcm(t), t, h);
            let e1 = (w1 - a.concentrator_rate).norm() / orbit_rate;
            let e2 = (w2 - a.pv_rate).norm() / orbit_rate;
            assert!(
                e1 < 1e-7,
                "ω_1/b at t = {t}: {w1:?} vs {:?}",
                a.concentrator_rate
            );
            assert!(e2 < 1e-7, "ω_2/b at t = {t}: {w2:?} vs {:?}", a.pv_rate);
            let d = (m.evaluate(t + h).concentrator_rate - m.evaluate(t - h).concentrator_rate)
                / (2.0 * h);
            let e3 = (d - a.concentrator_rate_derivative).norm() / (orbit_rate * orbit_rate);
            assert!(e3 < 1e-7, "dω_1/b/dt at t = {t}: relative error {e3}");
            assert_eq!(a.pv_rate_derivative, Vector3::zeros());
        }
    }
}

/// The PV is inertially non-rotating and the concentrator spins about its own axis Y_1:
/// ω_2 = ω_b + ω_2/b = 0 and ω_1 = ω_b + ω_1/b = −ω_E Y_1 (SPEC §5 physics note).
#[test]
fn inertial_rates_pv_fixed_concentrator_spinning_about_y1() {
    let m = model();
    for t in times() {
        let a = m.evaluate(t);
        assert!((m.body_rate() + a.pv_rate).norm() < 1e-20);
        let y1 = a.concentrator_dcm.row(1).transpose();
        let w1 = m.body_rate() + a.concentrator_rate;
        assert!((w1 + m.orbit_rate() * y1).norm() < 1e-18, "t = {t}");
    }
}

/// γ2 keeps growing on multi-day runs: γ2(t + 1 day) = γ2(t) + 2π.
#[test]
fn pv_gamma_unwraps_over_several_days() {
    let m = model();
    let day = 86400.0;
    for t in times() {
        let g0 = m.evaluate(t).pv.angles[2];
        let g3 = m.evaluate(t + 3.0 * day).pv.angles[2];
        assert!(
            (g3 - g0 - 3.0 * std::f64::consts::TAU).abs() < 1e-9,
            "t = {t}"
        );
    }
}

/// γ2 stays continuous (no 2π jumps from the stateless unwrapping) for every admissible
/// obliquity, up to 89.9°: steps of 60 s never exceed the largest exact rate times 60 s (+1%).
#[test]
fn pv_gamma_is_continuous_for_any_obliquity() {
    let deg = std::f64::consts::PI / 180.0;
    for eps_deg in [0.0, 10.0, 23.4333, 45.0, 60.0, 75.0, 85.0, 89.0, 89.9] {
        let m = AttitudeModel::new(2.0 * std::f64::consts::PI / 86400.0, eps_deg * deg);
        let day: Vec<_> = (0..=2 * 1440)
            .map(|k| m.evaluate(k as f64 * 60.0))
            .collect();
        let max_rate = day.iter().map(|a| a.pv.rates[2].abs()).fold(0.0, f64::max);
        for w in day.windows(2) {
            let step = (w[1].pv.angles[2] - w[0].pv.angles[2]).abs();
            assert!(
                step <= 1.01 * max_rate * 60.0 + 1e-12,
                "ε = {eps_deg}°: γ2 jumps by {step} rad (max rate {max_rate} rad/s)"
            );
        }
        let total = day[day.len() - 1].pv.angles[2] - day[0].pv.angles[2];
        assert!(
            (total - 2.0 * std::f64::consts::TAU).abs() < 1e-9,
            "ε = {eps_deg}°: {total}"
        );
    }
}

/// The closed forms against Eq. 3 solved from its factors as SPEC §2 prints them:
/// A^(1b) = A^(1S) (A^(bE) A^(ES))ᵀ with Eq. 1, Eq. 4 and the corrected Eq. 5, and
/// A^(2b) = A^(21) A^(1b) with A^(12) of Eq. 11 at Φ = ω_E t.
#[test]
fn closed_forms_match_eq3_and_eq14_products() {
    let p = Parameters::default();
    let m = model();
    let (big_c, big_s) = (p.obliquity.cos(), p.obliquity.sin());
    for t in times() {
        let (s, c) = (p.orbit_rate * t).sin_cos();
        let a_1s = Matrix3::new(c, s, 0.0, 0.0, 0.0, -1.0, -s, c, 0.0);
        let a_es = Matrix3::new(1.0, 0.0, 0.0, 0.0, big_c, -big_s, 0.0, big_s, big_c);
        let a_be = Matrix3::new(c, s, 0.0, 0.0, 0.0, -1.0, -s, c, 0.0);
        let a_1b = a_1s * (a_be * a_es).transpose();
        assert!(
            (a_1b - m.concentrator_dcm(t)).norm() < 1e-14,
            "A^(1b) at t = {t}"
        );
        let a_12 = Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c);
        let a_2b = a_12.transpose() * a_1b;
        assert!((a_2b - m.pv_dcm(t)).norm() < 1e-14, "A^(2b) at t = {t}");
        // Satellite position R(sin ω_E t, −cos ω_E t, 0) in E is (0, 0, −R) in b
        // (Z_b points to Earth's centre).
        let r_e = Vector3::new(s, -c, 0.0);
        assert!((a_be * r_e - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-15);
        // X_b along the orbital velocity (cos ω_E t, sin ω_E t, 0) in E.
        let v_e = Vector3::new(c, s, 0.0);
        assert!((a_be * v_e - Vector3::x()).norm() < 1e-15);
    }
}

/// Every angle, rate and acceleration is finite at every second of the day, including the
/// instants 6 h and 18 h where γ2 = ±90° and b33 = cos γ2 cos β2 vanishes.
#[test]
fn euler_motion_is_finite_every_second() {
    let m = model();
    for k in 0..=86400 {
        let a = m.evaluate(k as f64);
        for v in [a.concentrator, a.pv] {
            let all = v
                .angles
                .iter()
                .chain(v.rates.iter())
                .chain(v.accelerations.iter());
            assert!(all.clone().all(|x| x.is_finite()), "t = {k}: {v:?}");
        }
    }
    let six_hours = m.evaluate(21600.0);
    println!("b33(6 h) = {:e}", six_hours.pv_dcm[(2, 2)]);
}

/// The time origin t_0 shifts the whole model in time: a model with t_0 evaluated at t equals
/// the default model at t − t_0 (angles, rates, lengths, wrench, tensions).
#[test]
fn time_origin_shifts_the_model() {
    use omega_cable::model::{Model, Wrench};
    let t0 = 5000.0;
    let mut shifted = Model::new(Parameters {
        time_origin: t0,
        ..Parameters::default()
    })
    .unwrap();
    let mut plain = Model::new(Parameters::default()).unwrap();
    for k in 0..48 {
        let t = k as f64 * 1800.0 + 3.0;
        let a = shifted.evaluate(t, &Wrench::zeros());
        let b = plain.evaluate(t - t0, &Wrench::zeros());
        assert!((a.concentrator.angles - b.concentrator.angles).norm() < 1e-12);
        assert!((a.pv.angles - b.pv.angles).norm() < 1e-12);
        assert!((a.pv.rates - b.pv.rates).norm() < 1e-15);
        for j in 0..8 {
            assert!((a.lengths[j] - b.lengths[j]).abs() < 1e-9);
            assert!((a.tensions[j] - b.tensions[j]).abs() < 1e-9);
        }
    }
    // γ2 = 0 at t = t_0.
    assert!(shifted.evaluate(t0, &Wrench::zeros()).pv.angles[2].abs() < 1e-15);
}
