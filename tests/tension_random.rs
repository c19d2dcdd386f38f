//! Exact allocator vs Clarabel on thousands of random feasible problems (random 3-D layouts of
//! 8 cables, random bounds/targets, random wrenches with and without active bounds).
//!
//! Checks per problem: same tensions as Clarabel to 1e-4 N; equality residual
//! `|J F − W| < 1e-9 (|W| + F_max |J|_F)`; bounds hold exactly; KKT conditions (independent
//! least-squares multipliers: stationarity, signs, complementarity); status `Optimal`.

use omega_test_support::tension_support;

use omega_cable::model::tension::{AllocationStatus, SolvePath, solve_exact};
use tension_support::*;

fn compare_random<const M: usize>(seed: u64, count: usize, expected_path: SolvePath) -> usize {
    let mut rng = Rng::new(seed);
    let mut with_active = 0;
    for case in 0..count {
        let j = random_structure::<M>(&mut rng);
        let b = random_bounds(&mut rng);
        let bias = [0.0, 0.5, 0.9][case % 3];
        let w = feasible_wrench(&mut rng, &j, &b, bias);
        let what = format!("M={M} seed={seed} case={case}");
        let e = check_against_clarabel(&j, &w, &b, AllocationStatus::Optimal, expected_path, &what);
        // The allocator's own multipliers agree in sign with the flagged bounds.
        let (_, d) = solve_exact(&j, &w, &b);
        for k in 0..M {
            let mu = d.bound_multipliers[k];
            if mu > 0.0 {
                assert_eq!(
                    e.tensions[k], b.min,
                    "{what}: μ>0 but cable {k} not at F_min"
                );
            } else if mu < 0.0 {
                assert_eq!(
                    e.tensions[k], b.max,
                    "{what}: μ<0 but cable {k} not at F_max"
                );
            }
        }
        if e.active
            .iter()
            .any(|a| *a != omega_cable::model::tension::ActiveBound::Free)
        {
            with_active += 1;
        }
    }
    with_active
}

#[test]
fn exact_matches_clarabel_on_random_8_cable_problems() {
    let n = 3000;
    let active = compare_random::<8>(0x0E6A_2026, n, SolvePath::NullSpacePolygon);
    // The generator must really exercise the inequality handling.
    assert!(
        active > n / 3,
        "only {active} of {n} problems had an active bound"
    );
}
