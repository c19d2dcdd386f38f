//! Required wrench (SPEC §5) against independent computations.
//!
//! - Uniform gravity: W ≡ 0 to round-off (concentrator spins about its symmetry axis, PV is
//!   inertially fixed), also with a PV offset d2 ≠ 0 (its centre is then inertially at rest
//!   relative to O_b); the external wrench is subtracted.
//! - Gradient gravity: the gravity-gradient contribution equals a direct sum over a cloud of
//!   point masses that reproduces each body's mass, centre and inertia tensor.
//! - Newton–Euler check: for bodies tumbling about non-principal axes, F and T equal the
//!   rates of linear and angular momentum from central differences of inertial positions and
//!   of H(t).

use nalgebra::{Matrix3, Rotation3, Vector3};
use omega_cable::model::attitude::{Attitude, rot_y};
use omega_cable::model::{GravityModel, Model, Parameters, Wrench};

fn times() -> impl Iterator<Item = f64> {
    (0..=96).map(|k| k as f64 * 900.0 + 5.0)
}

/// Size of the individual inertial torque terms |I ω̇|, |ω × Iω| (N·m) for scale.
fn torque_scale(p: &Parameters) -> f64 {
    let w2 = p.orbit_rate * p.orbit_rate;
    p.concentrator.inertia.iter().fold(0.0f64, |m, &i| m.max(i)) * w2
}

#[test]
fn uniform_gravity_wrench_vanishes() {
    for pv_offset in [0.0, 120.0, -40.0] {
        let p = Parameters {
            pv_offset,
            ..Parameters::default()
        };
        let model = Model::new(p).unwrap();
        // Round-off scale: the cancelling terms M_i a_i and F_gi are ~ M ω_E² R each.
        let radius = model.wrench_model().orbit_radius();
        let force_scale = (p.concentrator.mass + p.pv.mass) * p.orbit_rate.powi(2) * radius;
        for t in times() {
            let w = model.mechanics(t, &Wrench::zeros()).wrench;
            let f = w.fixed_rows::<3>(0).norm();
            let tq = w.fixed_rows::<3>(3).norm();
            assert!(
                f <= 1e-14 * force_scale,
                "d2 = {pv_offset}, t = {t}: |F| = {f}"
            );
            assert!(
                tq <= 1e-11 * torque_scale(&p),
                "d2 = {pv_offset}, t = {t}: |T| = {tq}"
            );
        }
    }
}

#[test]
fn external_wrench_is_subtracted() {
    let model = Model::new(Parameters::default()).unwrap();
    let external = Wrench::new(1.0, -2.0, 3.0, 40.0, -50.0, 60.0);
    for t in times() {
        let with = model.mechanics(t, &external).wrench;
        let without = model.mechanics(t, &Wrench::zeros()).wrench;
        assert!((with - (without - external)).norm() < 1e-9);
    }
}

/// A synthetic attitude in which both bodies tumble relative to b about fixed, non-principal
/// axes: A^(b1)(t) = Rot(n1, Ω1 t) A0, A^(b2)(t) = Rot(n2, Ω2 t) B0 (active rotations), so
/// ω_i/b = Ω_i n_i exactly and ω̇_i/b = 0.
fn tumbling(t: f64) -> Attitude {
    let n1 = Vector3::new(0.3, 0.8, -0.5).normalize();
    let n2 = Vector3::new(-0.6, 0.2, 0.7).normalize();
    let (w1, w2) = (3e-4, -5e-4);
    let a0 = Rotation3::from_euler_angles(0.2, -0.4, 1.1).into_inner();
    let b0 = Rotation3::from_euler_angles(-0.7, 0.3, 0.5).into_inner();
    let a_b1 = Rotation3::new(n1 * (w1 * t)).into_inner() * a0;
    let a_b2 = Rotation3::new(n2 * (w2 * t)).into_inner() * b0;
    Attitude {
        concentrator_dcm: a_b1.transpose(),
        pv_dcm: a_b2.transpose(),
        concentrator: Default::default(),
        pv: Default::default(),
        concentrator_rate: n1 * w1,
        concentrator_rate_derivative: Vector3::zeros(),
        pv_rate: n2 * w2,
        pv_rate_derivative: Vector3::zeros(),
    }
}

/// Newton–Euler check with independent kinematics: for the tumbling attitude under uniform
/// gravity, F = M_2 × (inertial acceleration of the PV centre relative to O_b) and
/// T = dH/dt with H = Σ [I_i ω_i + M_i r_i × v_i] about O_b (inertial axes, velocities
/// relative to O_b), both by central differences of inertial positions / momenta
/// (h = 2 s, tolerance 1e-6 relative).
#[test]
fn wrench_equals_rate_of_momentum_for_tumbling_bodies() {
    let mut p = Parameters {
        pv_offset: 75.0,
        ..Parameters::default()
    };
    p.concentrator.inertia = [1.2e13, 1.96e13, 2.1e13];
    p.pv.inertia = [3.0e6, 5.0e6, 7.5e6];
    let model = Model::new(p).unwrap();
    let wm = model.wrench_model();
    let w = p.orbit_rate;
    let wb = Vector3::new(0.0, -w, 0.0);
    // Passive A^(bI)(t) for the body frame turning at ω_b = (0, −ω_E, 0): rot_y(−ω_E t).
    let a_bi = |t: f64| rot_y(-w * t);
    let pv_position_inertial = |t: f64| a_bi(t).transpose() * wm.pv_centre(&tumbling(t));
    let momentum_inertial = |t: f64| -> Vector3<f64> {
        let a = tumbling(t);
        let mut h = Vector3::zeros();
        for (dcm, body, rel) in [
            (a.concentrator_dcm, p.concentrator, a.concentrator_rate),
            (a.pv_dcm, p.pv, a.pv_rate),
        ] {
            let inertia = dcm.transpose() * Matrix3::from_diagonal(&body.inertia.into()) * dcm;
            h += inertia * (wb + rel);
        }
        let r2 = wm.pv_centre(&a);
        let v2 = a.pv_rate.cross(&r2) + wb.cross(&r2);
        h += p.pv.mass * r2.cross(&v2);
        a_bi(t).transpose() * h
    };
    let step = 2.0;
    for t in times() {
        let wrench = wm.system_wrench(&tumbling(t));
        let x = |dt: f64| pv_position_inertial(t + dt);
        let acc = a_bi(t) * ((x(step) - 2.0 * x(0.0) + x(-step)) / (step * step));
        let force = wrench.fixed_rows::<3>(0).into_owned();
        let expected = p.pv.mass * acc;
        assert!(
            (force - expected).norm() <= 1e-6 * expected.norm(),
            "t = {t}: F {force:?} vs M a {expected:?}"
        );
        let dh = (momentum_inertial(t + step) - momentum_inertial(t - step)) / (2.0 * step);
        let torque = wrench.fixed_rows::<3>(3).into_owned();
        let expected = a_bi(t) * dh;
        assert!(
            (torque - expected).norm() <= 1e-6 * expected.norm(),
            "t = {t}: T {torque:?} vs dH/dt {expected:?}"
        );
        assert!(
            expected.norm() > 1e3,
            "the tumbling case must need a torque"
        );
    }
}

/// Point masses (position in the body's own frame, mass) with the body's total mass, centre
/// at the origin and principal inertia `inertia`: a central mass plus ± pairs on each axis.
fn point_cloud(mass: f64, inertia: [f64; 3]) -> Vec<(Vector3<f64>, f64)> {
    let total: f64 = inertia.iter().sum();
    let pair_mass = mass / 10.0;
    let mut cloud = vec![(Vector3::zeros(), mass - 6.0 * pair_mass)];
    for k in 0..3 {
        // Second moment along axis k: J_kk = (I_sum / 2 − I_kk) = 2 m a².
        let second = total / 2.0 - inertia[k];
        assert!(second > 0.0);
        let a = (second / (2.0 * pair_mass)).sqrt();
        let mut e = Vector3::zeros();
        e[k] = a;
        cloud.push((e, pair_mass));
        cloud.push((-e, pair_mass));
    }
    cloud
}

/// Gravity gradient: W_uniform − W_gradient = Σ_points (f_p − m_p R̈_b) (force) and
/// Σ_points r_p × (f_p − m_p R̈_b) (torque about O_b), with the exact point-mass gravity
/// f_p = −μ m_p ρ_p/|ρ_p|³ at every cloud point. The model's T_gg is first order in the body
/// size a/R (≈ 1e-4); the cloud is exact, so the torque agrees to 1e-5 relative (odd terms
/// cancel for the symmetric cloud), the force to the quadrupole term g Σ tr(I_i)/R².
#[test]
fn gradient_gravity_matches_point_mass_cloud() {
    let p_uniform = Parameters {
        pv_offset: 300.0,
        ..Parameters::default()
    };
    let p_gradient = Parameters {
        gravity: GravityModel::Gradient,
        ..p_uniform
    };
    let uniform = Model::new(p_uniform).unwrap();
    let gradient = Model::new(p_gradient).unwrap();
    let wm = gradient.wrench_model();
    let rb = wm.orbit_position();
    let rb_ddot = wm.orbit_acceleration();
    let mu = p_gradient.mu;
    // Circular orbit at the rate ω_E: ω_E² R³ = μ (R ≈ 42 241 km for ω_E = 15°/h).
    let radius = wm.orbit_radius();
    assert!((p_gradient.orbit_rate.powi(2) * radius.powi(3) / mu - 1.0).abs() < 1e-12);
    assert!((radius - 4.2241e7).abs() < 1e4, "R = {radius}");
    assert!((rb_ddot.norm() - mu / radius.powi(2)).abs() < 1e-12 * rb_ddot.norm());
    let concentrator_cloud = point_cloud(
        p_gradient.concentrator.mass,
        p_gradient.concentrator.inertia,
    );
    let pv_cloud = point_cloud(p_gradient.pv.mass, p_gradient.pv.inertia);
    let mut max_torque: f64 = 0.0;
    for t in times() {
        let a = gradient.attitude_model().evaluate(t);
        let r2 = wm.pv_centre(&a);
        let mut force = Vector3::zeros();
        let mut torque = Vector3::zeros();
        for (cloud, dcm, centre) in [
            (&concentrator_cloud, a.concentrator_dcm, Vector3::zeros()),
            (&pv_cloud, a.pv_dcm, r2),
        ] {
            for &(x, m) in cloud.iter() {
                let r = centre + dcm.transpose() * x; // point in b, relative to O_b
                let rho = rb + r;
                let f = -mu * m / rho.norm().powi(3) * rho - m * rb_ddot;
                force += f;
                torque += r.cross(&f);
            }
        }
        let wu = uniform.mechanics(t, &Wrench::zeros()).wrench;
        let wg = gradient.mechanics(t, &Wrench::zeros()).wrench;
        let diff = wu - wg;
        let df = diff.fixed_rows::<3>(0).into_owned();
        let dt = diff.fixed_rows::<3>(3).into_owned();
        // The model applies each body's gravity at its centre; the cloud adds the quadrupole
        // force ~ M g (a/R)² with a² = tr(I)/M, i.e. ≤ g Σ tr(I_i) / R².
        let traces: f64 = [p_gradient.concentrator.inertia, p_gradient.pv.inertia]
            .iter()
            .flatten()
            .sum();
        let force_tol = rb_ddot.norm() * traces / radius.powi(2);
        assert!(
            (df - force).norm() <= force_tol,
            "t = {t}: force {df:?} vs cloud {force:?}"
        );
        assert!(
            (dt - torque).norm() <= 1e-5 * torque.norm(),
            "t = {t}: torque {dt:?} vs cloud {torque:?}"
        );
        max_torque = max_torque.max(wg.fixed_rows::<3>(3).norm());
    }
    // Non-zero: the gradient torque of the concentrator is ~3 ω² ΔI ≈ 1e4 N·m here.
    assert!(max_torque > 1e3, "gradient torque {max_torque}");
}
