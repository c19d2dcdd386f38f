//! The allocators on the actual OMEGA layout (SPEC §3, default φ = 50°, θ = λ = 60°): structure
//! matrices and required wrenches from the physics `Model` at random times of the day and with
//! random external wrenches; exact vs Clarabel, KKT, statuses, and the SPEC §6 note (a force
//! along X_b near t = 0 h / 12 h is expensive: 1 N costs ≈ 53 N of tension, so moderate forces
//! make the problem infeasible there while they are carried at 6 h; measured with the default
//! bounds: the largest feasible X_b force is ≈ 15.2 N at 0 h and 12 h, ≈ 72.8 N at 6 h).

use omega_test_support::tension_support;

use omega_cable::model::tension::{
    AllocationStatus, ClarabelAllocator, ExactAllocator, SolvePath, TensionAllocator,
};
use omega_cable::model::{Model, Parameters, Wrench};
use tension_support::*;

const DAY: f64 = 86_400.0;

fn model() -> Model {
    Model::new(Parameters::default()).expect("default parameters are valid")
}

#[test]
fn omega_layout_random_times_and_external_wrenches() {
    let model = model();
    let b = model.tension_bounds();
    let mut rng = Rng::new(0x03E6A);
    let mut exact = ExactAllocator::default();
    let mut clarabel = ClarabelAllocator::default();
    let (mut optimal, mut infeasible) = (0, 0);
    for case in 0..600 {
        let t = rng.range(0.0, DAY);
        // Magnitudes from 0 to a few hundred N / N·m: both feasible and infeasible cases.
        let mag = [0.0, 1.0, 10.0, 100.0, 500.0][case % 5];
        let ext = Wrench::from_fn(|_, _| rng.range(-1.0, 1.0) * mag);
        let m = model.mechanics(t, &ext);
        let (j, w) = (m.cables.structure, m.wrench);
        let what = format!("OMEGA case={case} t={t:.1} s |ext|={:.1}", ext.norm());
        let e = exact.allocate(&j, &w, &b);
        assert_eq!(exact.last_solve().rank, 6, "{what}: rank");
        let c = clarabel.allocate(&j, &w, &b);
        assert_eq!(
            e.status, c.status,
            "{what}: exact {:?} vs clarabel {:?}",
            e, c
        );
        assert_bounded(&e, &b, &what);
        let scale = residual_scale(&j, &w, &b);
        match e.status {
            AllocationStatus::Optimal => {
                optimal += 1;
                assert_eq!(
                    exact.last_solve().path,
                    SolvePath::NullSpacePolygon,
                    "{what}"
                );
                assert!(
                    e.residual < 1e-9 * scale,
                    "{what}: residual {:e}",
                    e.residual
                );
                for k in 0..8 {
                    assert!(
                        (e.tensions[k] - c.tensions[k]).abs() <= 1e-4,
                        "{what}: cable {k}: exact {} vs clarabel {}",
                        e.tensions[k],
                        c.tensions[k]
                    );
                }
                assert_kkt(&j, &b, &e, &what);
            }
            AllocationStatus::Infeasible => {
                infeasible += 1;
                // The exact answer is certified by the bounded least-squares KKT conditions;
                // it must be at least as good as Clarabel's (whose interior-point answer on
                // this badly scaled layout, cond(J_b) ≈ 1e4, is sometimes less accurate).
                assert_bounded_least_squares(&j, &w, &b, &e, &what);
                assert!(
                    e.residual <= c.residual + 1e-6 * scale,
                    "{what}: residual exact {:e} vs clarabel {:e}",
                    e.residual,
                    c.residual
                );
                assert_kkt(&j, &b, &e, &what);
            }
            AllocationStatus::Degenerate => panic!("{what}: degenerate on a rank-6 layout"),
        }
    }
    assert!(
        optimal > 200 && infeasible > 50,
        "optimal {optimal}, infeasible {infeasible}"
    );
}

#[test]
fn zero_external_wrench_is_pure_internal_force_and_symmetric() {
    // Uniform gravity: W ≡ 0, tensions fixed by geometry and bounds; cables j and j+4 are point
    // reflections of each other (SPEC §3), so the unique optimum has F_{j+4} = F_j.
    let model = model();
    let b = model.tension_bounds();
    let mut exact = ExactAllocator::default();
    for k in 0..48 {
        let t = k as f64 * DAY / 48.0;
        let m = model.mechanics(t, &Wrench::zeros());
        let s = exact.allocate(&m.cables.structure, &m.wrench, &b);
        assert_eq!(s.status, AllocationStatus::Optimal, "t={t}");
        for j in 0..4 {
            assert!(
                (s.tensions[j] - s.tensions[j + 4]).abs() <= 1e-9 * b.max,
                "t={t}: F{} = {} vs F{} = {}",
                j + 1,
                s.tensions[j],
                j + 5,
                s.tensions[j + 4]
            );
        }
    }
}

#[test]
fn force_along_xb_is_infeasible_near_0h_and_12h_but_not_at_6h() {
    let model = model();
    let b = model.tension_bounds();
    let mut exact = ExactAllocator::default();
    let mut clarabel = ClarabelAllocator::default();
    let ext = Wrench::new(40.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for (t, feasible) in [(0.0, false), (DAY / 2.0, false), (DAY / 4.0, true)] {
        let m = model.mechanics(t, &ext);
        let e = exact.allocate(&m.cables.structure, &m.wrench, &b);
        let c = clarabel.allocate(&m.cables.structure, &m.wrench, &b);
        let expected = if feasible {
            AllocationStatus::Optimal
        } else {
            AllocationStatus::Infeasible
        };
        assert_eq!(
            e.status,
            expected,
            "t={t}: exact {e:?} ({:?})",
            exact.last_solve()
        );
        assert_eq!(c.status, expected, "t={t}: clarabel {c:?}");
        if !feasible {
            let (j, w) = (&m.cables.structure, &m.wrench);
            assert!(e.residual > 0.0);
            assert_bounded_least_squares(j, w, &b, &e, &format!("t={t}"));
            assert!(e.residual <= c.residual + 1e-6 * residual_scale(j, w, &b));
        }
    }
}

#[test]
fn tension_path_over_a_day_has_no_jumps() {
    // Method of the tension-allocation notes: sample the day every 360 s, then re-sample the
    // largest steps 64× finer; a confirmed discontinuity would leave a sub-step larger than
    // half the step. W ≡ 0 (uniform gravity, no external wrench): the tension path comes from
    // the geometry alone. (With an external wrench the day is not feasible throughout: J_b is
    // nearly singular — pivot ratio ≈ 1e-8 — near t ≈ 22.44 h, where even 0.05 N is too much.)
    let model = model();
    let b = model.tension_bounds();
    let mut exact = ExactAllocator::default();
    {
        let ext = Wrench::zeros();
        let mut solve = |t: f64| {
            let m = model.mechanics(t, &ext);
            let s = exact.allocate(&m.cables.structure, &m.wrench, &b);
            assert_eq!(s.status, AllocationStatus::Optimal, "t={t} ext={ext:?}");
            s.tensions
        };
        let dt = 360.0;
        let path: Vec<[f64; 8]> = (0..=240).map(|k| solve(k as f64 * dt)).collect();
        let step = |a: &[f64; 8], c: &[f64; 8]| {
            a.iter()
                .zip(c)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max)
        };
        let mut steps: Vec<(f64, usize)> = (0..240)
            .map(|k| (step(&path[k], &path[k + 1]), k))
            .collect();
        steps.sort_by(|a, c| c.0.total_cmp(&a.0));
        for &(jump, k) in steps.iter().take(6) {
            let t0 = k as f64 * dt;
            let mut prev = path[k];
            let mut largest = 0.0f64;
            for i in 1..=64 {
                let cur = solve(t0 + dt * i as f64 / 64.0);
                largest = largest.max(step(&prev, &cur));
                prev = cur;
            }
            assert!(
                largest <= 0.5 * jump,
                "ext={ext:?}: step at t={t0} s of {jump} N has a sub-step of {largest} N"
            );
        }
    }
}
