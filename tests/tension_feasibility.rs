//! The one feasibility rule (`tension::is_feasible`, used by the FMU's `tensionFeasible`, the
//! day records and the sweep): `Infeasible` never, `Optimal` and `Degenerate` only when
//! J_b F = W holds by the equality rule (relative to W, with a round-off floor; see
//! `tests/tension_rule.rs`) — checked on answers of the real allocator, with the residual
//! recomputed here from J_b and F.

use omega_test_support::tension_support;

use omega_cable::model::Wrench;
use omega_cable::model::tension::{
    AllocationStatus, EQUALITY_TOLERANCE, ExactAllocator, TensionAllocator, TensionBounds,
};
use tension_support::*;

fn bounds() -> TensionBounds {
    TensionBounds {
        min: 1.0,
        target: 200.0,
        max: 1000.0,
    }
}

#[test]
fn rank_deficient_but_consistent_is_feasible() {
    let mut rng = Rng::new(7);
    let mut j = random_structure::<8>(&mut rng);
    // Three duplicate columns: rank 5, a consistent wrench is still met exactly.
    for k in 5..8 {
        let c = j.column(0).into_owned();
        j.set_column(k, &c);
    }
    let w = feasible_wrench(&mut rng, &j, &bounds(), 0.3);
    let s = ExactAllocator::default().allocate(&j, &w, &bounds());
    assert_eq!(s.status, AllocationStatus::Degenerate);
    let f = nalgebra::SVector::<f64, 8>::from(s.tensions);
    let residual = (j * f - w).norm();
    assert!(
        residual <= EQUALITY_TOLERANCE * (w.norm() + j.norm() * 1000.0),
        "{residual:e}"
    );
    assert!(
        s.is_feasible(&j, &w),
        "consistent degenerate problem must count as feasible"
    );
}

#[test]
fn degenerate_with_unusable_input_is_not_feasible() {
    let mut rng = Rng::new(11);
    let j = random_structure::<8>(&mut rng);
    let w = Wrench::new(f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0);
    let s = ExactAllocator::default().allocate(&j, &w, &bounds());
    assert!(s.tensions.iter().all(|f| f.is_finite()));
    assert_eq!(s.status, AllocationStatus::Degenerate);
    assert!(
        !s.is_feasible(&j, &w),
        "NaN wrench: residual {:e} must not pass",
        s.residual
    );
}

#[test]
fn infeasible_and_optimal_follow_the_status() {
    let mut rng = Rng::new(13);
    let j = random_structure::<8>(&mut rng);
    let ok = feasible_wrench(&mut rng, &j, &bounds(), 0.0);
    let s = ExactAllocator::default().allocate(&j, &ok, &bounds());
    assert_eq!(s.status, AllocationStatus::Optimal);
    assert!(s.is_feasible(&j, &ok));
    let huge = ok * 1e9 + Wrench::repeat(1e9);
    let s = ExactAllocator::default().allocate(&j, &huge, &bounds());
    assert_eq!(s.status, AllocationStatus::Infeasible);
    assert!(!s.is_feasible(&j, &huge));
}
