//! Infeasible and ill-posed problems: detection by both allocators, the bounded least-squares
//! answer, and the "never NaN" rule.
//!
//! For an infeasible problem the answer must (i) minimise |J F − W| over the box — checked by the
//! KKT conditions of that bounded least-squares problem (gradient `g = Jᵀ(W − J F)`: 0 on free
//! cables, ≤ 0 on cables at F_min, ≥ 0 at F_max) and against Clarabel's independent solution of
//! the same problem (residuals equal to 1e-6 relative) — and (ii) be, among all minimisers, the
//! one closest to the target — checked by the KKT conditions of Eq. 29 with W replaced by J F.

use omega_test_support::tension_support;

use nalgebra::SMatrix;
use omega_cable::model::Wrench;
use omega_cable::model::tension::{
    AllocationStatus, ClarabelAllocator, ExactAllocator, SolvePath, TensionAllocator, TensionBounds,
};
use tension_support::*;

fn infeasible_case<const M: usize>(
    j: &SMatrix<f64, 6, M>,
    w: &Wrench,
    b: &TensionBounds,
    what: &str,
) {
    let mut exact = ExactAllocator::default();
    let e = exact.allocate(j, w, b);
    let c = ClarabelAllocator::default().allocate(j, w, b);
    assert_eq!(
        e.status,
        AllocationStatus::Infeasible,
        "{what}: exact status"
    );
    assert_eq!(
        c.status,
        AllocationStatus::Infeasible,
        "{what}: clarabel status"
    );
    assert_eq!(
        exact.last_solve().path,
        SolvePath::BoundedLeastSquares,
        "{what}"
    );
    assert_bounded(&e, b, what);
    assert_bounded(&c, b, what);
    assert!(e.residual > 0.0, "{what}: infeasible but zero residual");
    let scale = residual_scale(j, w, b);
    assert!(
        (e.residual - c.residual).abs() <= 1e-6 * scale,
        "{what}: min residual exact {:e} vs clarabel {:e}",
        e.residual,
        c.residual
    );
    assert!(
        e.residual <= c.residual + 1e-9 * scale,
        "{what}: exact residual not minimal"
    );
    assert_bounded_least_squares(j, w, b, &e, what);
    // Closest to the target among the minimisers: KKT of Eq. 29 with W := J F.
    assert_kkt(j, b, &e, what);
}

#[test]
fn huge_wrenches_are_infeasible_and_least_squares() {
    let mut rng = Rng::new(0x1F);
    let mut done = 0;
    let mut case = 0;
    while done < 400 {
        case += 1;
        let j = random_structure::<8>(&mut rng);
        let b = random_bounds(&mut rng);
        // A wrench several times larger than anything the box can produce.
        let dir = Wrench::from_fn(|_, _| rng.range(-1.0, 1.0)).normalize();
        let w = dir * b.max * j.norm() * rng.range(2.0, 20.0);
        infeasible_case(&j, &w, &b, &format!("huge wrench case={case}"));
        done += 1;
    }
}

#[test]
fn moderately_infeasible_wrenches() {
    // W = J F0 with F0 partly outside the box: just beyond the feasible set.
    let mut rng = Rng::new(0x2F);
    let mut infeasible = 0;
    for case in 0..600 {
        let j = random_structure::<8>(&mut rng);
        let b = random_bounds(&mut rng);
        let f0 = nalgebra::SVector::<f64, 8>::from_fn(|_, _| {
            rng.range(b.min - 0.5 * (b.max - b.min), b.max + 0.5 * (b.max - b.min))
        });
        let w = j * f0;
        let what = format!("moderate case={case}");
        let e = ExactAllocator::default().allocate(&j, &w, &b);
        let c = ClarabelAllocator::default().allocate(&j, &w, &b);
        assert_eq!(
            e.status, c.status,
            "{what}: exact and clarabel disagree on feasibility"
        );
        if e.status == AllocationStatus::Infeasible {
            infeasible_case(&j, &w, &b, &what);
            infeasible += 1;
        } else {
            assert_kkt(&j, &b, &e, &what);
        }
    }
    assert!(
        infeasible > 100,
        "only {infeasible} infeasible cases generated"
    );
}

#[test]
fn inconsistent_rank_deficient_system() {
    // Moment rows 5 and 6 equal but W_5 ≠ W_6: no F at all satisfies J F = W.
    let mut rng = Rng::new(0x3F);
    for case in 0..100 {
        let mut j = random_structure::<8>(&mut rng);
        for c in 0..8 {
            j[(5, c)] = j[(4, c)];
        }
        let b = random_bounds(&mut rng);
        let mut w = feasible_wrench(&mut rng, &j, &b, 0.0);
        let gap = rng.range(1.0, 10.0);
        w[5] += gap;
        let what = format!("inconsistent case={case}");
        infeasible_case(&j, &w, &b, &what);
        // The unavoidable part of the residual is |gap|/√2.
        let e = ExactAllocator::default().allocate(&j, &w, &b);
        assert!(e.residual >= gap / 2f64.sqrt() * (1.0 - 1e-9), "{what}");
    }
}

#[test]
fn empty_box_is_infeasible_at_f_max() {
    let mut rng = Rng::new(0x4F);
    let j = random_structure::<8>(&mut rng);
    let b = TensionBounds {
        min: 500.0,
        target: 300.0,
        max: 100.0,
    };
    let w = Wrench::zeros();
    for s in [
        ExactAllocator::default().allocate(&j, &w, &b),
        ClarabelAllocator::default().allocate(&j, &w, &b),
    ] {
        assert_eq!(s.status, AllocationStatus::Infeasible);
        assert!(s.tensions.iter().all(|&f| f == 100.0), "{:?}", s.tensions);
        assert!(s.residual.is_finite());
    }
}

#[test]
fn non_finite_input_gives_finite_degenerate_answer() {
    let mut rng = Rng::new(0x5F);
    let j = random_structure::<8>(&mut rng);
    let b = TensionBounds {
        min: 1.0,
        target: 200.0,
        max: 1000.0,
    };
    let w = feasible_wrench(&mut rng, &j, &b, 0.0);
    let mut j_nan = j;
    j_nan[(2, 3)] = f64::NAN;
    let mut j_inf = j;
    j_inf[(0, 0)] = f64::INFINITY;
    let mut w_nan = w;
    w_nan[4] = f64::NAN;
    let mut w_inf = w;
    w_inf[1] = f64::NEG_INFINITY;
    let bad_bounds = [
        TensionBounds { min: f64::NAN, ..b },
        TensionBounds {
            max: f64::INFINITY,
            ..b
        },
        TensionBounds {
            target: f64::NAN,
            ..b
        },
    ];
    let mut cases: Vec<(SMatrix<f64, 6, 8>, Wrench, TensionBounds)> =
        vec![(j_nan, w, b), (j_inf, w, b), (j, w_nan, b), (j, w_inf, b)];
    for bb in bad_bounds {
        cases.push((j, w, bb));
    }
    for (k, (jj, ww, bb)) in cases.iter().enumerate() {
        for s in [
            ExactAllocator::default().allocate(jj, ww, bb),
            ClarabelAllocator::default().allocate(jj, ww, bb),
        ] {
            assert_eq!(s.status, AllocationStatus::Degenerate, "case {k}");
            assert!(
                s.tensions.iter().all(|f| f.is_finite()),
                "case {k}: {:?}",
                s.tensions
            );
            assert!(!s.residual.is_nan(), "case {k}");
            if bb.min.is_finite() && bb.max.is_finite() {
                assert!(
                    s.tensions.iter().all(|&f| f >= bb.min && f <= bb.max),
                    "case {k}"
                );
            }
        }
    }
}

#[test]
fn extreme_but_finite_inputs_never_nan() {
    let mut rng = Rng::new(0x6F);
    for case in 0..200 {
        let mut j = random_structure::<8>(&mut rng);
        let scale = 10f64.powi(rng.below(600) as i32 - 300);
        j *= scale;
        let b = random_bounds(&mut rng);
        let w =
            Wrench::from_fn(|_, _| rng.range(-1.0, 1.0) * 10f64.powi(rng.below(600) as i32 - 300));
        for s in [
            ExactAllocator::default().allocate(&j, &w, &b),
            ClarabelAllocator::default().allocate(&j, &w, &b),
        ] {
            assert_bounded(&s, &b, &format!("extreme case={case}"));
        }
    }
}
