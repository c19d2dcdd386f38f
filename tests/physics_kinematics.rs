//! Cable kinematics (SPEC §3–4) against finite differences: L̇ = −J_bᵀ q̇ against central
//! differences of L along the day, the columns of J_b against −∂L_j/∂q by perturbing the
//! concentrator pose (virtual work), and the point-reflection symmetry L_{j+4} ≡ L_j,
//! F_{j+4} ≡ F_j.

use nalgebra::{Matrix3, Vector3, Vector6};
use omega_cable::model::attitude::{rot_x, rot_y, rot_z};
use omega_cable::model::geometry::CableGeometry;
use omega_cable::model::kinematics::CableState;
use omega_cable::model::{Model, Parameters, Wrench};

fn layouts() -> Vec<Parameters> {
    let deg = std::f64::consts::PI / 180.0;
    let mut out = vec![Parameters::default()];
    for (phi, theta, lat) in [(30.0, 45.0, 20.0), (70.0, 15.0, 80.0), (10.0, 85.0, 45.0)] {
        out.push(Parameters {
            phi: phi * deg,
            theta: theta * deg,
            latitude: lat * deg,
            ..Parameters::default()
        });
    }
    out
}

/// L̇_j from the Jacobian (Eq. 23 corrected) against central differences of L_j(t),
/// h = 1 s: relative error ≤ 1e-7 (of max(|L̇_j|, 1e-3 m/s)).
#[test]
fn length_rates_match_finite_differences_of_lengths() {
    let zero = Wrench::zeros();
    for p in layouts() {
        let model = Model::new(p).unwrap();
        let h = 1.0;
        for k in 0..=240 {
            let t = k as f64 * 360.0 + 3.7;
            let now = model.mechanics(t, &zero);
            let before = model.mechanics(t - h, &zero);
            let after = model.mechanics(t + h, &zero);
            for j in 0..8 {
                let fd = (after.cables.lengths[j] - before.cables.lengths[j]) / (2.0 * h);
                let exact = now.length_rates[j];
                let err = (fd - exact).abs() / exact.abs().max(1e-3);
                assert!(
                    err <= 1e-7,
                    "cable {j} at t = {t}: L' {exact} vs fd {fd} ({err})"
                );
            }
        }
    }
}

/// Perturb the concentrator pose by δq = [δr; δθ] (translation of its centre, small active
/// rotation about a body axis) and compare δL_j with −J_bᵀ δq: column j of J_b = −∂L_j/∂q.
/// Central differences with δr = 1 mm, δθ = 1e-6 rad; tolerance 1e-6 relative.
#[test]
fn structure_matrix_columns_are_minus_length_gradients() {
    let p = Parameters::default();
    let model = Model::new(p).unwrap();
    for layout in layouts() {
        let geometry = CableGeometry::from_parameters(&layout).unwrap();
        for k in 0..24 {
            let t = k as f64 * 3600.0 + 11.0;
            let a1b = model.attitude_model().concentrator_dcm(t);
            let r0 = Vector3::new(3.0, -2.0, 5.0); // also off O_b
            let base = CableState::new(&geometry, &a1b, &r0);
            let mut gradient = nalgebra::SMatrix::<f64, 6, 8>::zeros();
            for axis in 0..3 {
                let dr = 1e-3;
                let mut e = Vector3::zeros();
                e[axis] = dr;
                let plus = CableState::new(&geometry, &a1b, &(r0 + e));
                let minus = CableState::new(&geometry, &a1b, &(r0 - e));
                for j in 0..8 {
                    gradient[(axis, j)] = (plus.lengths[j] - minus.lengths[j]) / (2.0 * dr);
                }
                // Active rotation of the whole concentrator by δθ about a body axis through
                // O_b (J_b takes moments about O_b): A^(b1)' = R A^(b1), r_1' = R r_1, i.e.
                // A^(1b)' = A^(1b) Rᵀ, and Rᵀ is the passive elementary rotation.
                let dth = 1e-6;
                let rot = |angle: f64| -> Matrix3<f64> {
                    match axis {
                        0 => rot_x(angle),
                        1 => rot_y(angle),
                        _ => rot_z(angle),
                    }
                };
                let turned = |angle: f64| {
                    let r = rot(angle);
                    CableState::new(&geometry, &(a1b * r), &(r.transpose() * r0))
                };
                let (plus, minus) = (turned(dth), turned(-dth));
                for j in 0..8 {
                    gradient[(3 + axis, j)] = (plus.lengths[j] - minus.lengths[j]) / (2.0 * dth);
                }
            }
            let err = (base.structure + gradient).norm() / base.structure.norm();
            assert!(err < 1e-6, "t = {t}: |J_b + dL/dq| relative {err}");
            // Moments about O_b: rotation columns scale with the lever arm (≈ 1.5 km).
            assert!(base.structure.fixed_rows::<3>(3).norm() > 100.0);
            // Unit vectors.
            for l in &base.unit_vectors {
                assert!((l.norm() - 1.0).abs() < 1e-14);
            }
        }
    }
}

/// Twist of an arbitrary rigid motion: L̇ = −J_bᵀ q̇ against the time derivative of
/// L(r(t), A(t)) with r, A moving linearly/rotating about a fixed axis.
#[test]
fn length_rates_for_a_general_twist() {
    let geometry = CableGeometry::from_parameters(&Parameters::default()).unwrap();
    let v = Vector3::new(0.3, -0.2, 0.5);
    let w = Vector3::new(1e-3, -2e-3, 0.5e-3);
    let a0 = rot_x(0.3) * rot_y(-0.2);
    let pose = |t: f64| {
        // Active rotation exp(t ω̃) applied to A^(b1): A^(1b)(t) = A0 exp(t ω̃)ᵀ.
        let rot = nalgebra::Rotation3::new(w * t).into_inner();
        (a0 * rot.transpose(), v * t)
    };
    let (a, r) = pose(0.0);
    let state = CableState::new(&geometry, &a, &r);
    let rates = state.length_rates(&Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z));
    let h = 1e-3;
    let (ap, rp) = pose(h);
    let (am, rm) = pose(-h);
    let plus = CableState::new(&geometry, &ap, &rp);
    let minus = CableState::new(&geometry, &am, &rm);
    for (j, rate) in rates.iter().enumerate() {
        let fd = (plus.lengths[j] - minus.lengths[j]) / (2.0 * h);
        assert!(
            (fd - rate).abs() <= 1e-7 * rate.abs().max(1e-3),
            "cable {j}"
        );
    }
}

/// SPEC §3: down cables are point reflections, so L_{j+4} ≡ L_j, L̇_{j+4} ≡ L̇_j and
/// F_{j+4} ≡ F_j along the day.
#[test]
fn down_cables_mirror_up_cables() {
    for p in layouts() {
        let mut model = Model::new(p).unwrap();
        for s in model.run(0.0, 86400.0, 360.0) {
            for j in 0..4 {
                let dl = (s.lengths[j + 4] - s.lengths[j]).abs();
                assert!(
                    dl < 1e-9,
                    "L_{} vs L_{} at t = {}: {dl}",
                    j + 5,
                    j + 1,
                    s.time
                );
                let dr = (s.length_rates[j + 4] - s.length_rates[j]).abs();
                assert!(dr < 1e-12, "L'_{} at t = {}", j + 5, s.time);
                let df = (s.tensions[j + 4] - s.tensions[j]).abs();
                assert!(
                    df < 1e-6,
                    "F_{} vs F_{} at t = {}: {df}",
                    j + 5,
                    j + 1,
                    s.time
                );
            }
        }
    }
}
