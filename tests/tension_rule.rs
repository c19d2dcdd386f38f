//! The one rank test, the one equality rule and the exact allocator's post-solve KKT check
//! (`tension::verify`):
//! - the KKT check passes on the allocator's answers and fails on deliberately perturbed ones
//!   (a tension moved along ker J_b, a multiplier with the wrong sign, a tension moved off the
//!   equality, a bound violated);
//! - `Optimal` ⇔ the KKT check ran and passed;
//! - the equality rule is relative to the wrench with a floor at ~1e3 × the achieved residual,
//!   checked against an independently recomputed residual;
//! - at the four J_b singular instants of the paper's layout (SPEC §6), ±0.01 s, a force of
//!   1e-5 N along X_b is reported infeasible by the exact allocator (rank-5 system, the force is
//!   not carried), and Clarabel (unreduced problem) reports it feasible only when it really
//!   carries it, residual below the floor; W = 0 stays feasible.

use omega_test_support::tension_support;

use nalgebra::{DMatrix, SMatrix, SVector};
use omega_cable::model::tension::{
    AllocationStatus, ClarabelAllocator, EQUALITY_FLOOR, ExactAllocator, TensionAllocator,
    TensionBounds, equality_check, is_feasible, solve_exact, structure_rank, verify_kkt,
};
use omega_cable::model::{Model, Parameters, Wrench};
use tension_support::*;

/// An orthonormal basis vector of ker J from nalgebra's SVD (independent of the allocator's QR).
fn null_vector<const M: usize>(j: &SMatrix<f64, 6, M>) -> SVector<f64, M> {
    let mut a = DMatrix::<f64>::zeros(M, M);
    for c in 0..M {
        for i in 0..6 {
            a[(i, c)] = j[(i, c)];
        }
    }
    let svd = a.svd(false, true);
    let vt = svd.v_t.expect("v_t");
    let (k, _) = svd
        .singular_values
        .iter()
        .enumerate()
        .min_by(|x, y| x.1.total_cmp(y.1))
        .expect("non-empty");
    SVector::<f64, M>::from_fn(|r, _| vt[(k, r)])
}

#[test]
fn kkt_check_passes_on_answers_and_fails_on_perturbed_solutions() {
    let mut rng = Rng::new(0x4B4B);
    let (mut with_active, mut checked) = (0, 0);
    for case in 0..400 {
        let j = random_structure::<8>(&mut rng);
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, [0.0, 0.9][case % 2]);
        let (s, d) = solve_exact(&j, &w, &b);
        let what = format!("case {case}");
        assert_eq!(s.status, AllocationStatus::Optimal, "{what}");
        let kkt = d.kkt.expect("KKT report on the feasible path");
        assert!(kkt.verified(), "{what}: {kkt:?}");
        // The public check agrees (it refactors J_b itself).
        let again = verify_kkt(&j, &w, &b, &s.tensions, &d.bound_multipliers);
        assert!(again.verified(), "{what}: {again:?}");
        checked += 1;

        // 1. Move a free cable's tension along ker J_b: J F = W still holds exactly, the bounds
        //    hold, but the point is no longer the optimum (stationarity fails).
        let n = null_vector(&j);
        let step = 1e-3 * (b.max - b.min);
        let mut moved = s.tensions;
        for k in 0..8 {
            moved[k] += step * n[k];
        }
        if moved.iter().all(|&f| f > b.min && f < b.max) {
            let r = verify_kkt(&j, &w, &b, &moved, &d.bound_multipliers);
            assert!(r.equality.holds(), "{what}: null-space move keeps J F = W");
            assert!(
                !r.verified(),
                "{what}: null-space move must fail stationarity: {r:?}"
            );
            assert!(r.stationarity > r.stationarity_tolerance, "{what}");
        }

        // 2. A multiplier with the wrong sign (or on a cable not at that bound).
        if let Some(k) = (0..8).find(|&k| d.bound_multipliers[k] != 0.0) {
            with_active += 1;
            let mut mu = d.bound_multipliers;
            mu[k] = -mu[k];
            let r = verify_kkt(&j, &w, &b, &s.tensions, &mu);
            assert!(!r.multipliers_consistent && !r.verified(), "{what}: {r:?}");
        }

        // 3. A tension moved off the equality by 1e-4 N: the primal residual fails.
        let mut off = s.tensions;
        let k = (0..8)
            .max_by(|&x, &y| {
                let mid = 0.5 * (b.min + b.max);
                (s.tensions[y] - mid)
                    .abs()
                    .total_cmp(&(s.tensions[x] - mid).abs())
            })
            .expect("8 cables");
        off[k] += 1e-4;
        let r = verify_kkt(&j, &w, &b, &off, &d.bound_multipliers);
        assert!(!r.equality.holds() && !r.verified(), "{what}: {r:?}");

        // 4. A bound violated by one ulp-scale step.
        let mut out = s.tensions;
        out[0] = b.max + 1e-9 * b.max;
        let r = verify_kkt(&j, &w, &b, &out, &d.bound_multipliers);
        assert!(!r.bounds_hold && !r.verified(), "{what}");
    }
    assert!(
        checked == 400 && with_active > 50,
        "{checked} / {with_active}"
    );
}

#[test]
fn optimal_means_kkt_verified() {
    let mut rng = Rng::new(0x0B7);
    let mut exact = ExactAllocator::default();
    let mut seen = [0usize; 3];
    for case in 0..600 {
        let j = random_structure::<8>(&mut rng);
        let b = random_bounds(&mut rng);
        let mut w = feasible_wrench(&mut rng, &j, &b, 0.5);
        if case % 3 == 0 {
            w *= 3.0; // often infeasible
        }
        let s = exact.allocate(&j, &w, &b);
        let last = exact.last_solve();
        match s.status {
            AllocationStatus::Optimal => {
                seen[0] += 1;
                assert!(last.kkt_verified, "case {case}");
            }
            AllocationStatus::Infeasible => {
                seen[1] += 1;
                assert!(!last.kkt_verified, "case {case}");
            }
            AllocationStatus::Degenerate => seen[2] += 1,
        }
    }
    assert!(seen[0] > 300 && seen[1] > 50 && seen[2] == 0, "{seen:?}");
}

#[test]
fn equality_rule_is_relative_to_the_wrench_with_a_round_off_floor() {
    let mut rng = Rng::new(0xE9);
    let j = random_structure::<8>(&mut rng);
    let b = TensionBounds {
        min: 1.0,
        target: 200.0,
        max: 1000.0,
    };
    let w = feasible_wrench(&mut rng, &j, &b, 0.0);
    let s = ExactAllocator::default().allocate(&j, &w, &b);
    let f = SVector::<f64, 8>::from(s.tensions);
    // Independent residual and floor.
    let r = j * f - w;
    let fs = s.tensions.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let jf = j.fixed_rows::<3>(0).norm();
    let jt = j.fixed_rows::<3>(3).norm();
    let floor_f = EQUALITY_FLOOR * jf * fs;
    let floor_t = EQUALITY_FLOOR * jt * fs;
    let c = equality_check(&j, &w, &s.tensions);
    assert!((c.force_residual - r.fixed_rows::<3>(0).norm()).abs() <= 1e-15 * fs);
    assert!((c.floor[0] - floor_f).abs() <= 1e-12 * floor_f);
    assert!((c.floor[1] - floor_t).abs() <= 1e-12 * floor_t);
    // Achieved residual is far below the floor (≥ 100×), so the floor is not what passes it.
    assert!(r.fixed_rows::<3>(0).norm() < 1e-2 * floor_f, "{c:?}");
    // A residual of 2× the tolerance on the force block fails, 0.5× passes.
    for (factor, holds) in [(0.5, true), (2.0, false)] {
        let mut w2 = w;
        let tol = 1e-9 * w.fixed_rows::<3>(0).norm() + floor_f;
        w2[0] += factor * tol;
        let c2 = equality_check(&j, &w2, &s.tensions);
        // The tolerance moves with |F_W| by at most 1e-9 × the shift: negligible.
        assert_eq!(c2.holds(), holds, "factor {factor}: {c2:?}");
        assert_eq!(
            is_feasible(AllocationStatus::Optimal, s.residual, &s.tensions, &j, &w2),
            holds
        );
    }
}

#[test]
fn both_allocators_share_the_rank_test() {
    let mut rng = Rng::new(0x4A);
    for case in 0..60 {
        let mut j = random_structure::<8>(&mut rng);
        if case % 2 == 0 {
            for i in 0..6 {
                j[(i, 7)] = j[(i, 0)];
                j[(i, 6)] = j[(i, 1)];
                j[(i, 5)] = j[(i, 2)];
            }
        }
        // Independent rank by SVD.
        let svd_rank = DMatrix::from_column_slice(6, 8, j.as_slice())
            .svd(false, false)
            .rank(1e-10 * j.norm());
        let r = structure_rank(&j);
        assert_eq!(r.rank, svd_rank, "case {case}");
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, 0.0);
        let mut exact = ExactAllocator::default();
        let e = exact.allocate(&j, &w, &b);
        assert_eq!(exact.last_solve().rank, r.rank);
        let c = ClarabelAllocator::default().allocate(&j, &w, &b);
        let want = if r.rank == 6 {
            AllocationStatus::Optimal
        } else {
            AllocationStatus::Degenerate
        };
        assert_eq!((e.status, c.status), (want, want), "case {case}");
        assert!(
            e.is_feasible(&j, &w) && c.is_feasible(&j, &w),
            "case {case}"
        );
    }
}

/// The four singular instants of the (50°, 60°, 60°) layout (README / SPEC §6), s.
const SINGULAR: [f64; 4] = [5609.18, 37590.82, 48809.18, 80790.82];

#[test]
fn singular_instants_cannot_carry_a_tiny_force_along_xb() {
    let model = Model::new(Parameters::default()).expect("defaults");
    let b = model.tension_bounds();
    let mut exact = ExactAllocator::default();
    let mut clarabel = ClarabelAllocator::default();
    for t0 in SINGULAR {
        // The instant is singular: the smallest singular value of J_b is tiny (independent SVD).
        let m = model.mechanics(t0, &Wrench::zeros());
        let sv = DMatrix::from_column_slice(6, 8, m.cables.structure.as_slice())
            .svd(false, false)
            .singular_values;
        assert!(sv.min() < 1e-7 * sv.max(), "t0 = {t0}: {sv}");
        for dt in [-0.01, -0.005, 0.0, 0.005, 0.01] {
            let t = t0 + dt;
            let zero = model.mechanics(t, &Wrench::zeros());
            let s = exact.allocate(&zero.cables.structure, &zero.wrench, &b);
            assert!(
                s.is_feasible(&zero.cables.structure, &zero.wrench),
                "t = {t}: W = 0 must stay feasible ({:?})",
                s.status
            );
            let ext = Wrench::new(-1e-5, 0.0, 0.0, 0.0, 0.0, 0.0); // W = −W_ext: +1e-5 N along X_b
            let m = model.mechanics(t, &ext);
            let (j, w) = (&m.cables.structure, &m.wrench);
            let e = exact.allocate(j, w, &b);
            assert_eq!(exact.last_solve().rank, 5, "t = {t}: numerically rank 5");
            // The exact allocator works in the rank-5 system: the force is not carried, and it
            // says so; its bounded least-squares answer leaves at most the 1e-5 N unbalanced.
            assert_eq!(e.status, AllocationStatus::Infeasible, "t = {t}");
            assert!(!e.is_feasible(j, w), "t = {t}");
            let r = j * SVector::<f64, 8>::from(e.tensions) - w;
            assert!(r.norm() <= 1.1e-5, "t = {t}: residual {:e}", r.norm());
            // Clarabel solves the unreduced problem: it may carry the force (σ_min/σ_max ≈ 1e-11
            // here, so at the cost of tension swings of O(100 N)); then only with a residual
            // below the floor, recomputed here.
            let c = clarabel.allocate(j, w, &b);
            let r = j * SVector::<f64, 8>::from(c.tensions) - w;
            if c.is_feasible(j, w) {
                assert_eq!(c.status, AllocationStatus::Degenerate, "t = {t}");
                assert!(
                    r.fixed_rows::<3>(0).norm() < 1e-9 && r.fixed_rows::<3>(3).norm() < 1e-6,
                    "clarabel t = {t}: feasible with residual {r:?}"
                );
            } else {
                assert!(r.fixed_rows::<3>(0).norm() > 1e-9, "t = {t}: {r:?}");
            }
        }
    }
}
