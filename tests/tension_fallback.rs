//! The general (non-2-D) null-space path against Clarabel: other cable counts (M = 7, 9, 10,
//! 12: null spaces of dimension 1, 3, 4, 6) and rank-deficient structure matrices (duplicate
//! columns, a zero column, M = 8 with rank 5).
//!
//! Checks: same tensions as Clarabel to 1e-4 N, exact bounds, relative residual < 1e-9
//! (relative to |W| + F_max |J|_F), independent KKT certificate, status and solve path.

use omega_test_support::tension_support;

use omega_cable::model::Wrench;
use omega_cable::model::tension::{
    AllocationStatus, ClarabelAllocator, ExactAllocator, SolvePath, TensionAllocator,
};
use tension_support::*;

fn random_cases<const M: usize>(seed: u64, count: usize) {
    let mut rng = Rng::new(seed);
    for case in 0..count {
        let j = random_structure::<M>(&mut rng);
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, [0.0, 0.5, 0.9][case % 3]);
        let what = format!("M={M} case={case}");
        check_against_clarabel(
            &j,
            &w,
            &b,
            AllocationStatus::Optimal,
            SolvePath::NullSpaceGeneral,
            &what,
        );
    }
}

#[test]
fn seven_cables_one_dimensional_null_space() {
    random_cases::<7>(7, 300);
}

#[test]
fn nine_cables() {
    random_cases::<9>(9, 300);
}

#[test]
fn ten_cables() {
    random_cases::<10>(10, 300);
}

#[test]
fn twelve_cables() {
    random_cases::<12>(12, 300);
}

#[test]
fn six_cables_unique_solution() {
    // Null space {0}: the only solution is J⁻¹W, optimal iff within the box.
    let mut rng = Rng::new(6);
    for case in 0..100 {
        let j = random_structure::<6>(&mut rng);
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, 0.0);
        let what = format!("M=6 case={case}");
        check_against_clarabel(
            &j,
            &w,
            &b,
            AllocationStatus::Optimal,
            SolvePath::NullSpaceGeneral,
            &what,
        );
    }
}

#[test]
fn duplicate_columns_rank_deficient() {
    // Cables 7 and 8 duplicate cables 1 and 2, and cable 6 duplicates cable 5: rank 5.
    let mut rng = Rng::new(0xD0B1);
    for case in 0..150 {
        let mut j = random_structure::<8>(&mut rng);
        for i in 0..6 {
            j[(i, 6)] = j[(i, 0)];
            j[(i, 7)] = j[(i, 1)];
            j[(i, 5)] = j[(i, 4)];
        }
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, [0.0, 0.5][case % 2]);
        let what = format!("duplicate columns case={case}");
        check_against_clarabel(
            &j,
            &w,
            &b,
            AllocationStatus::Degenerate,
            SolvePath::NullSpaceGeneral,
            &what,
        );
        // Duplicated cables carry equal tension (the optimum is symmetric).
        let e = ExactAllocator::default().allocate(&j, &w, &b);
        assert!(
            (e.tensions[0] - e.tensions[6]).abs() < 1e-9 * b.max,
            "{what}"
        );
        assert!(
            (e.tensions[1] - e.tensions[7]).abs() < 1e-9 * b.max,
            "{what}"
        );
        assert!(
            (e.tensions[4] - e.tensions[5]).abs() < 1e-9 * b.max,
            "{what}"
        );
    }
}

#[test]
fn one_duplicate_column_keeps_rank_six() {
    // Seven distinct columns still span R⁶: the 2-D polygon path applies.
    let mut rng = Rng::new(0xD0B2);
    for case in 0..150 {
        let mut j = random_structure::<8>(&mut rng);
        for i in 0..6 {
            j[(i, 7)] = j[(i, 2)];
        }
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, [0.0, 0.5][case % 2]);
        let what = format!("one duplicate case={case}");
        check_against_clarabel(
            &j,
            &w,
            &b,
            AllocationStatus::Optimal,
            SolvePath::NullSpacePolygon,
            &what,
        );
    }
}

#[test]
fn zero_column_cable_sits_at_target_clamped() {
    // A cable with a zero column (no effect on the wrench) is free: it goes to the target.
    // Seven non-zero columns keep rank 6 (2-D polygon path).
    let mut rng = Rng::new(0x2E80);
    for case in 0..150 {
        let mut j = random_structure::<8>(&mut rng);
        for i in 0..6 {
            j[(i, 3)] = 0.0;
        }
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, 0.5);
        let what = format!("zero column case={case}");
        check_against_clarabel(
            &j,
            &w,
            &b,
            AllocationStatus::Optimal,
            SolvePath::NullSpacePolygon,
            &what,
        );
        let e = ExactAllocator::default().allocate(&j, &w, &b);
        assert!((e.tensions[3] - b.target).abs() < 1e-9 * b.max, "{what}");
    }
}

#[test]
fn three_zero_columns_rank_five() {
    let mut rng = Rng::new(0x2E81);
    for case in 0..150 {
        let mut j = random_structure::<8>(&mut rng);
        for c in [1, 4, 6] {
            for i in 0..6 {
                j[(i, c)] = 0.0;
            }
        }
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, 0.5);
        let what = format!("three zero columns case={case}");
        check_against_clarabel(
            &j,
            &w,
            &b,
            AllocationStatus::Degenerate,
            SolvePath::NullSpaceGeneral,
            &what,
        );
        let e = ExactAllocator::default().allocate(&j, &w, &b);
        for c in [1, 4, 6] {
            assert!((e.tensions[c] - b.target).abs() < 1e-9 * b.max, "{what}");
        }
    }
}

#[test]
fn rank_five_structure_is_degenerate_but_solved() {
    // Rows 5 and 6 equal (two identical moment equations): rank 5, consistent wrench.
    let mut rng = Rng::new(0x5A5);
    for case in 0..150 {
        let mut j = random_structure::<8>(&mut rng);
        for c in 0..8 {
            j[(5, c)] = j[(4, c)];
        }
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, [0.0, 0.5][case % 2]);
        let what = format!("rank 5 case={case}");
        check_against_clarabel(
            &j,
            &w,
            &b,
            AllocationStatus::Degenerate,
            SolvePath::NullSpaceGeneral,
            &what,
        );
        let mut exact = ExactAllocator::default();
        exact.allocate(&j, &w, &b);
        assert_eq!(exact.last_solve().rank, 5, "{what}");
    }
}

#[test]
fn fewer_cables_than_dof_never_panic() {
    // M < 6: J_b cannot have rank 6; a wrench in its range is solved (Degenerate), any other
    // is Infeasible with the bounded least-squares answer.
    fn run<const M: usize>(seed: u64) {
        let mut rng = Rng::new(seed);
        let mut exact = ExactAllocator::default();
        for case in 0..100 {
            let j = random_structure::<M>(&mut rng);
            let b = random_bounds(&mut rng);
            let w = if case % 2 == 0 {
                feasible_wrench(&mut rng, &j, &b, 0.3)
            } else {
                Wrench::from_fn(|_, _| rng.range(-100.0, 100.0))
            };
            let what = format!("M={M} case={case}");
            let e = exact.allocate(&j, &w, &b);
            assert_bounded(&e, &b, &what);
            let c = ClarabelAllocator::default().allocate(&j, &w, &b);
            assert_bounded(&c, &b, &what);
            if case % 2 == 0 {
                assert_eq!(e.status, AllocationStatus::Degenerate, "{what}");
                assert!(e.residual < 1e-9 * residual_scale(&j, &w, &b), "{what}");
                assert_kkt(&j, &b, &e, &what);
            } else {
                assert_eq!(e.status, AllocationStatus::Infeasible, "{what}");
                assert!(
                    e.residual <= c.residual + 1e-6 * residual_scale(&j, &w, &b),
                    "{what}"
                );
            }
        }
    }
    run::<1>(1);
    run::<3>(3);
    run::<4>(4);
    run::<5>(5);
}
