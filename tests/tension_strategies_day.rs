//! The strategies over the OMEGA day (issue 14, item 3): every instant feasible and checked
//! against its independent reference where cheap, continuity by step refinement (360 s → 1 s),
//! and the rate-limited allocator through the FMU-state path (criteria monitor).

use omega_cable::model::tension::{
    AllocationStatus, Strategy, solve_clarabel, solve_rate_limited, solve_strategy,
};
use omega_cable::model::{AllocatorKind, CriteriaMonitor, Model, Parameters, Wrench};

fn model(kind: AllocatorKind) -> Model {
    Model::new(Parameters {
        allocator: kind,
        ..Parameters::default()
    })
    .unwrap()
}

fn max_step(a: &[f64; 8], b: &[f64; 8]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn rate_limited_day_holds_where_possible_and_never_exceeds_when_held() {
    for target in [200.0, 60.0] {
        rate_limited_day(target);
    }
}

fn rate_limited_day(target: f64) {
    let mut m = Model::new(Parameters {
        allocator: AllocatorKind::RateLimited,
        tension_target: target,
        ..Parameters::default()
    })
    .unwrap();
    let p = *m.parameters();
    let mut monitor = CriteriaMonitor::new();
    let mut prev: Option<[f64; 8]> = None;
    let (mut held, mut not_held) = (0, 0);
    for k in 0..=240 {
        let t = k as f64 * 360.0;
        let (record, s) = m.step(t, &Wrench::zeros(), &mut monitor);
        assert!(record.feasible, "t={t}");
        if let Some(f0) = prev {
            if record.rate_limit_held {
                held += 1;
                assert!(max_step(&s.tensions, &f0) <= p.delta1, "t={t}");
                // Same answer as the stand-alone solver.
                let r = solve_rate_limited(
                    &s.structure,
                    &s.wrench,
                    &m.tension_bounds(),
                    Some(&f0),
                    p.delta1,
                );
                assert_eq!(r.solution.tensions, s.tensions, "t={t}");
            } else {
                not_held += 1;
            }
        }
        prev = Some(s.tensions);
    }
    eprintln!("rate-limited day, F* = {target} N: held at {held} steps, not held at {not_held}");
    if target <= 60.0 {
        assert_eq!(not_held, 0, "F* = {target} N");
        assert!(monitor.is_continuous(p.delta1, p.delta2));
    }
}

/// Largest step of the 360 s path and the largest 1 s sub-step inside the six largest
/// 360 s steps (×360 refinement), per strategy. A continuous path has sub-steps ≈ jump/360;
/// a jump keeps a sub-step of the size of the jump.
#[test]
fn continuity_by_step_refinement() {
    let m = model(AllocatorKind::Exact);
    let b = m.tension_bounds();
    let solve = |st: Strategy, t: f64| {
        let x = m.mechanics(t, &Wrench::zeros());
        let (s, _) = solve_strategy(st, &x.cables.structure, &x.wrench, &b);
        assert_eq!(s.status, AllocationStatus::Optimal, "{st:?} t={t}");
        s.tensions
    };
    for st in [
        Strategy::MinVariance,
        Strategy::MinNorm,
        Strategy::Centroid,
        Strategy::Chebyshev,
        Strategy::PNorm4,
    ] {
        let path: Vec<[f64; 8]> = (0..=240).map(|k| solve(st, k as f64 * 360.0)).collect();
        let mut steps: Vec<(f64, usize)> = (0..240)
            .map(|k| (max_step(&path[k], &path[k + 1]), k))
            .collect();
        steps.sort_by(|a, c| c.0.total_cmp(&a.0));
        let mut worst_ratio = 0.0_f64;
        let mut worst_sub = 0.0_f64;
        for &(jump, k) in steps.iter().take(6) {
            let t0 = k as f64 * 360.0;
            let mut prev = path[k];
            let mut largest = 0.0_f64;
            for i in 1..=360 {
                let cur = solve(st, t0 + i as f64);
                largest = largest.max(max_step(&prev, &cur));
                prev = cur;
            }
            worst_sub = worst_sub.max(largest);
            worst_ratio = worst_ratio.max(largest / jump);
        }
        eprintln!(
            "{st:?}: largest 360 s step {:.3} N; largest 1 s sub-step in the 6 largest steps {:.4} N (ratio {:.4})",
            steps[0].0, worst_sub, worst_ratio
        );
        // Continuous: a 1 s sub-step is far below half the 360 s step.
        assert!(worst_ratio < 0.5, "{st:?}: jump (ratio {worst_ratio})");
    }
}

/// Every instant of the day against the independent reference where one is at hand
/// (minimum 2-norm: Clarabel with target 0).
#[test]
fn min_norm_day_matches_clarabel() {
    let m = model(AllocatorKind::Exact);
    let b = m.tension_bounds();
    for k in 0..=240 {
        let x = m.mechanics(k as f64 * 360.0, &Wrench::zeros());
        let (s, _) = solve_strategy(Strategy::MinNorm, &x.cables.structure, &x.wrench, &b);
        let c = solve_clarabel(
            &x.cables.structure,
            &x.wrench,
            &omega_cable::model::tension::TensionBounds { target: 0.0, ..b },
        );
        let fs: f64 = s.tensions.iter().map(|f| f * f).sum();
        let fc: f64 = c.tensions.iter().map(|f| f * f).sum();
        assert!(((fs - fc) / fc).abs() < 1e-6, "k={k}: {fs} vs {fc}");
    }
}

/// The comparison tables of docs/design.md are the output of the comparison for the default
/// parameters and for F* = 80 N.
#[test]
fn docs_comparison_tables_are_current() {
    use omega_cable::analysis::compare::compare_strategies;
    use omega_cable::report::compare::markdown_table;
    let rows = compare_strategies(&Parameters::default(), 360.0, 1.0).unwrap();
    let table = markdown_table(&rows);
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/design.md")).unwrap();
    assert!(
        readme.contains(&table),
        "docs/design.md's comparison table is stale; expected:\n{table}"
    );
    let p = Parameters {
        tension_target: 80.0,
        ..Default::default()
    };
    let rows = compare_strategies(&p, 360.0, 1.0).unwrap();
    assert!(
        readme.contains(&markdown_table(&rows)),
        "docs/design.md's F* = 80 N table is stale"
    );
}

/// Bad input: δ1 ≤ 0 or non-finite and allocator codes outside 1…7 are rejected with the
/// parameter named; every code 1…7 is accepted and round-trips.
#[test]
fn bad_rate_limit_and_allocator_values_are_rejected_by_name() {
    use omega_cable::model::table::Value;
    use omega_cable::model::{PARAMETERS, ParameterError};
    for d in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let p = Parameters {
            allocator: AllocatorKind::RateLimited,
            delta1: d,
            ..Parameters::default()
        };
        let e = Model::new(p).unwrap_err();
        assert!(format!("{e}").contains("delta1"), "δ1 = {d}: {e}");
    }
    let spec = PARAMETERS
        .iter()
        .find(|s| s.info.fmi_name == "allocator")
        .unwrap();
    for code in [0, 8, -1, 99] {
        let e = spec.check(0, Value::Integer(code)).unwrap_err();
        assert!(
            matches!(
                e,
                ParameterError::UnknownChoice {
                    name: "allocator",
                    ..
                }
            ),
            "{code}: {e}"
        );
    }
    for code in 1..=7 {
        spec.check(0, Value::Integer(code)).unwrap();
        let mut p = Parameters::default();
        (spec.set)(&mut p, 0, Value::Integer(code));
        assert_eq!((spec.get)(&p, 0), Value::Integer(code));
        Model::new(p).unwrap();
    }
}

/// The previous tensions of the rate limit live in the criteria monitor: a monitor saved
/// mid-day (serialised and restored, as the FMU state does) continues the rate-limited run
/// bit-identically in a fresh model; a fresh monitor (reset) starts without a limit.
#[test]
fn rate_limit_state_is_carried_by_the_criteria_monitor() {
    let params = Parameters {
        allocator: AllocatorKind::RateLimited,
        tension_target: 80.0,
        ..Parameters::default()
    };
    let mut a = Model::new(params).unwrap();
    let mut monitor = CriteriaMonitor::new();
    for k in 0..=100 {
        a.step(k as f64 * 360.0, &Wrench::zeros(), &mut monitor);
    }
    let saved = serde_json::to_string(&monitor).unwrap();
    let mut restored: CriteriaMonitor = serde_json::from_str(&saved).unwrap();
    assert_eq!(restored, monitor);
    let mut b = Model::new(params).unwrap(); // fresh allocator memory
    for k in 101..=240 {
        let t = k as f64 * 360.0;
        let (ra, sa) = a.step(t, &Wrench::zeros(), &mut monitor);
        let (rb, sb) = b.step(t, &Wrench::zeros(), &mut restored);
        assert_eq!(sa.tensions, sb.tensions, "t={t}");
        assert_eq!(ra, rb, "t={t}");
    }
    // Reset: a fresh monitor has no previous tensions, so the first step is unlimited.
    let mut fresh = CriteriaMonitor::new();
    let (r, s) = b.step(3600.0, &Wrench::zeros(), &mut fresh);
    let mut exact = Model::new(Parameters {
        allocator: AllocatorKind::Exact,
        ..params
    })
    .unwrap();
    assert!(r.rate_limit_held);
    assert_eq!(
        s.tensions,
        exact.evaluate(3600.0, &Wrench::zeros()).tensions
    );
}
