//! Tensions along the default day through `Model` (SPEC §6, §8):
//! - continuity at 1 s resolution: no step larger than what the 360 s figures imply (the
//!   largest 360 s step plus one second difference, spread over 360 s) — no spurious branch
//!   switching of the exact allocator between the 360 s samples;
//! - the exact allocator against the closed-form optimum (no bound is active on this day) and
//!   against the Clarabel reference selected through `Parameters::allocator`.

use nalgebra::SVector;
use omega_cable::model::{AllocatorKind, Model, Parameters, Wrench};

#[test]
fn exact_tensions_are_continuous_at_one_second_resolution() {
    let mut model = Model::new(Parameters::default()).unwrap();
    let coarse: Vec<_> = model.run(0.0, 86400.0, 360.0).collect();
    let mut monitor = omega_cable::model::CriteriaMonitor::new();
    for s in &coarse {
        monitor.push_sample(s);
    }
    let bound = (monitor.max_tension_step() + monitor.max_tension_second_difference()) / 360.0;
    let mut previous: Option<[f64; 8]> = None;
    let mut worst: f64 = 0.0;
    for s in model.run(0.0, 86400.0, 1.0) {
        assert!(s.is_feasible(), "t = {}: {:?}", s.time, s.status);
        if let Some(prev) = previous {
            for (j, (now, before)) in s.tensions.iter().zip(prev).enumerate() {
                let step = (now - before).abs();
                worst = worst.max(step);
                assert!(
                    step <= bound,
                    "cable {} jumps by {step} N at t = {} s (bound {bound} N from the 360 s figures)",
                    j + 1,
                    s.time
                );
            }
        }
        previous = Some(s.tensions);
    }
    println!("max 1 s tension step {worst} N, bound {bound} N");
    assert!(worst > 0.0);
}

/// With no bound active (true along the default day: 16.4…289.3 N inside 1…1000 N) the QP
/// optimum is the closed form F = F* 1 + J_b⁺ (W − J_b F* 1) (pseudo-inverse, independent of
/// both allocators). Checked every 360 s for the exact allocator: |J_b F − W| to 2e-11 and
/// |F − F_closed| to 2e-12 of Σ|F_j| (measured: 2.4e-13 and 2.8e-14).
#[test]
fn exact_allocator_matches_closed_form_when_no_bound_is_active() {
    let mut model = Model::new(Parameters::default()).unwrap();
    let target = SVector::<f64, 8>::repeat(model.parameters().tension_target);
    for s in model.run(0.0, 86400.0, 360.0) {
        let j = s.structure;
        let y = (j * j.transpose())
            .cholesky()
            .expect("J_b has full row rank along the default day")
            .solve(&(s.wrench - j * target));
        let closed = target + j.transpose() * y;
        let scale: f64 = s.tensions.iter().map(|f| f.abs()).sum();
        assert!(
            s.residual <= 2e-11 * scale,
            "t = {}: residual {}",
            s.time,
            s.residual
        );
        for (k, f) in s.tensions.iter().enumerate() {
            assert!(*f > 1.0 && *f < 1000.0, "bound active at t = {}", s.time);
            let d = (f - closed[k]).abs();
            assert!(
                d <= 2e-12 * scale,
                "t = {}, cable {}: {f} vs {}",
                s.time,
                k + 1,
                closed[k]
            );
        }
    }
}

/// The exact allocator against the Clarabel reference selected through
/// `Parameters::allocator`, every 15 min, including the near-singular instants 0 h and 12 h
/// (σ_min(J_b) ≈ 0.019): to 5e-9 N (measured 6.9e-11 N; SPEC §8 asks for 1e-4 N).
#[test]
fn exact_allocator_matches_clarabel_reference() {
    let mut exact = Model::new(Parameters::default()).unwrap();
    let mut reference = Model::new(Parameters {
        allocator: AllocatorKind::Clarabel,
        ..Parameters::default()
    })
    .unwrap();
    let zero = Wrench::zeros();
    let mut worst: (f64, f64) = (0.0, 0.0);
    for k in 0..=96 {
        let t = k as f64 * 900.0;
        let a = exact.evaluate(t, &zero);
        let b = reference.evaluate(t, &zero);
        assert!(a.is_feasible() && b.is_feasible(), "t = {t}");
        for j in 0..8 {
            let d = (a.tensions[j] - b.tensions[j]).abs();
            if d > worst.0 {
                worst = (d, t);
            }
            assert!(
                d <= 5e-9,
                "t = {t}, cable {}: {} vs {}",
                j + 1,
                a.tensions[j],
                b.tensions[j]
            );
        }
    }
    println!(
        "max |F_exact - F_clarabel| = {} N at t = {} s",
        worst.0, worst.1
    );
}

/// An external wrench (here a small constant torque and force) is carried by the cables:
/// W = −W_ext under uniform gravity (to 2e-9 N, measured 2.2e-11 N), J_b F = W to 1e-11 of
/// Σ|F_j| (measured 1.2e-13), tensions change.
#[test]
fn external_wrench_is_carried_by_the_cables() {
    let external = Wrench::new(0.0, 0.5, 0.2, 100.0, -50.0, 30.0);
    let mut loaded = Model::new(Parameters::default()).unwrap();
    let mut free = Model::new(Parameters::default()).unwrap();
    let free_day: Vec<_> = free.run(0.0, 86400.0, 3600.0).collect();
    for (s, f) in loaded
        .run_with(0.0, 86400.0, 3600.0, move |_| external)
        .zip(&free_day)
    {
        assert!((s.wrench + external).norm() < 2e-9, "t = {}", s.time);
        assert!(s.is_feasible(), "t = {}: {:?}", s.time, s.status);
        let jf = s.structure * nalgebra::SVector::<f64, 8>::from(s.tensions);
        let scale: f64 = s.tensions.iter().map(|f| f.abs()).sum();
        assert!((jf - s.wrench).norm() <= 1e-11 * scale, "t = {}", s.time);
        let change: f64 = (0..8).map(|j| (s.tensions[j] - f.tensions[j]).abs()).sum();
        assert!(change > 1e-3, "t = {}: tensions unchanged", s.time);
    }
}

/// The layout passes through a singularity of J_b at t ≈ 5609.18 s (and 80790.82 s; found by
/// an independent SVD of J_b, README). There the allocator falls back (`Degenerate`), the zero
/// wrench is still met exactly, the sample counts as feasible, and the tensions join those a
/// second away continuously; an external force along X_b cannot be carried nearby.
#[test]
fn singular_instants_stay_feasible_and_continuous_with_zero_wrench() {
    let mut model = Model::new(Parameters::default()).unwrap();
    for t in [5609.18, 80790.82] {
        let s = model.evaluate(t, &Wrench::zeros());
        assert_eq!(
            s.status,
            omega_cable::model::tension::AllocationStatus::Degenerate,
            "t = {t}"
        );
        assert!(s.is_feasible(), "t = {t}: residual {:e}", s.residual);
        let f = SVector::<f64, 8>::from(s.tensions);
        // Measured 1.7e-16 and 5.0e-17 of |J_b| max|F_j|.
        assert!(
            (s.structure * f).norm() < 1e-14 * s.structure.norm() * f.amax(),
            "t = {t}"
        );
        for dt in [-1.0, 1.0] {
            let n = model.evaluate(t + dt, &Wrench::zeros());
            assert!(n.is_feasible());
            for j in 0..8 {
                assert!(
                    // Measured 0.0073 N.
                    (n.tensions[j] - s.tensions[j]).abs() < 0.02,
                    "t = {t}, cable {j}"
                );
            }
        }
        let pushed = model.evaluate(t, &Wrench::new(0.05, 0.0, 0.0, 0.0, 0.0, 0.0));
        assert!(
            !pushed.is_feasible(),
            "t = {t}: 0.05 N along X_b at a singular instant"
        );
    }
}
