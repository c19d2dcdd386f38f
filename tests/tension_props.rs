//! Property tests (proptest) of the allocator invariants, for both allocators where cheap:
//! - never NaN, whatever the (finite or not) input;
//! - bounds always respected exactly when F_min ≤ F_max;
//! - status Optimal ⇒ tiny relative residual;
//! - continuity: when Optimal, a small perturbation δW of the wrench moves the tensions by at
//!   most L·|δW| with a finite, problem-dependent Lipschitz bound (checked as: the response to
//!   δW and to δW/10 scale linearly, i.e. no jump).

use omega_test_support::tension_support;

use nalgebra::SMatrix;
use omega_cable::model::Wrench;
use omega_cable::model::tension::{
    AllocationStatus, ClarabelAllocator, ExactAllocator, TensionAllocator, TensionBounds,
};
use proptest::prelude::*;
use tension_support::*;

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -1e3..1e3f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => -1e300..1e300f64,
        1 => Just(0.0),
    ]
}

fn layout_and_bounds() -> impl Strategy<Value = (SMatrix<f64, 6, 8>, TensionBounds, u64)> {
    (any::<u64>(), 0.0..50.0f64, 10.0..1000.0f64, 0.0..1.0f64).prop_map(|(seed, min, width, tf)| {
        let mut rng = tension_support::Rng::new(seed);
        let j = random_structure::<8>(&mut rng);
        let b = TensionBounds {
            min,
            target: min + tf * width,
            max: min + width,
        };
        (j, b, seed)
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn never_nan_on_arbitrary_input(
        jv in proptest::collection::vec(any_f64(), 48),
        wv in proptest::collection::vec(any_f64(), 6),
        bv in proptest::collection::vec(any_f64(), 3),
    ) {
        let j = SMatrix::<f64, 6, 8>::from_column_slice(&jv);
        let w = Wrench::from_column_slice(&wv);
        let b = TensionBounds { min: bv[0], target: bv[1], max: bv[2] };
        let e = ExactAllocator::default().allocate(&j, &w, &b);
        prop_assert!(e.tensions.iter().all(|f| f.is_finite()), "{:?}", e);
        prop_assert!(!e.residual.is_nan());
        if b.min.is_finite() && b.max.is_finite() && b.target.is_finite() && b.min <= b.max {
            prop_assert!(e.tensions.iter().all(|&f| f >= b.min && f <= b.max), "{:?}", e);
        }
    }

    #[test]
    fn bounds_hold_and_optimal_means_tiny_residual(
        (j, b, seed) in layout_and_bounds(),
        wscale in 0.0..3000.0f64,
    ) {
        let mut rng = tension_support::Rng::new(seed ^ 0xABCD);
        let w = Wrench::from_fn(|_, _| rng.range(-1.0, 1.0)) * wscale;
        let e = ExactAllocator::default().allocate(&j, &w, &b);
        for &f in &e.tensions {
            prop_assert!(f.is_finite() && f >= b.min && f <= b.max, "{:?}", e);
        }
        if e.status == AllocationStatus::Optimal {
            prop_assert!(e.residual < 1e-9 * residual_scale(&j, &w, &b), "{:?}", e);
        } else {
            prop_assert_eq!(e.status, AllocationStatus::Infeasible);
            prop_assert!(e.residual > 0.0);
        }
    }

    #[test]
    fn clarabel_bounds_hold(
        (j, b, seed) in layout_and_bounds(),
        wscale in 0.0..3000.0f64,
    ) {
        let mut rng = tension_support::Rng::new(seed ^ 0x1234);
        let w = Wrench::from_fn(|_, _| rng.range(-1.0, 1.0)) * wscale;
        let c = ClarabelAllocator::default().allocate(&j, &w, &b);
        for &f in &c.tensions {
            prop_assert!(f.is_finite() && f >= b.min && f <= b.max, "{:?}", c);
        }
    }

    #[test]
    fn optimal_solution_is_continuous_in_the_wrench(
        (j, b, seed) in layout_and_bounds(),
        bias in 0.0..0.9f64,
    ) {
        let mut rng = tension_support::Rng::new(seed ^ 0x5EED);
        let w = feasible_wrench(&mut rng, &j, &b, bias);
        let mut exact = ExactAllocator::default();
        let s0 = exact.allocate(&j, &w, &b);
        prop_assume!(s0.status == AllocationStatus::Optimal);
        let dir = Wrench::from_fn(|_, _| rng.range(-1.0, 1.0)).normalize();
        // Steps of 1e-6 and 1e-7 of the wrench scale.
        let h = 1e-6 * (w.norm() + b.max);
        let s1 = exact.allocate(&j, &(w + dir * h), &b);
        let s2 = exact.allocate(&j, &(w + dir * (h / 10.0)), &b);
        prop_assume!(s1.status == AllocationStatus::Optimal && s2.status == AllocationStatus::Optimal);
        let d1: f64 = s0.tensions.iter().zip(&s1.tensions).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt();
        let d2: f64 = s0.tensions.iter().zip(&s2.tensions).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt();
        // Lipschitz with a generous constant for these layouts (|J⁺| ≲ 1e3 here) …
        prop_assert!(d1 <= 1e4 * h, "jump: |ΔF| = {d1:e} for |ΔW| = {h:e}");
        // … and no jump: a 10× smaller step gives a ≥ ~10× smaller change (piecewise linear
        // response; slack for a kink between the two steps and round-off).
        prop_assert!(d2 <= 0.5 * d1 + 1e-9 * b.max, "no scaling: {d2:e} vs {d1:e}");
    }
}
