//! Tension allocation: exact allocator vs Clarabel on the same problems, side by side.
//!
//! Sets (seeded, random 3-D layouts as in `tests/tension_random.rs`):
//! - `feasible8`: 256 feasible 8-cable problems (mixed: about half with active bounds);
//! - `active8`: the subset of feasible 8-cable problems whose optimum has ≥ 1 active bound;
//! - `fallback10`: 256 feasible 10-cable problems (4-D null space, general active set).
//!
//! Besides Criterion's own estimates, a summary is printed: the median over rounds of the
//! time per solve (each round solves the whole set once, time / set size), for both
//! allocators, and the ratio Clarabel / exact. Target: exact ≤ 0.5 µs, ≥ 100× faster.

use omega_test_support::tension_support;

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group};
use nalgebra::SMatrix;
use omega_cable::model::Wrench;
use omega_cable::model::tension::{
    ActiveBound, ClarabelAllocator, ExactAllocator, Strategy, StrategyAllocator, TensionAllocator,
    TensionBounds, solve_exact, solve_rate_limited,
};
use tension_support::*;

type Problem<const M: usize> = (SMatrix<f64, 6, M>, Wrench, TensionBounds);

fn problems<const M: usize>(seed: u64, count: usize, need_active: bool) -> Vec<Problem<M>> {
    let mut rng = Rng::new(seed);
    let mut exact = ExactAllocator::default();
    let mut out = Vec::with_capacity(count);
    let mut case = 0usize;
    while out.len() < count {
        let j = random_structure::<M>(&mut rng);
        let b = random_bounds(&mut rng);
        let bias = [0.0, 0.5, 0.9][case % 3];
        case += 1;
        let w = feasible_wrench(&mut rng, &j, &b, bias);
        if need_active {
            let s = exact.allocate(&j, &w, &b);
            if s.active.iter().all(|a| *a == ActiveBound::Free) {
                continue;
            }
        }
        out.push((j, w, b));
    }
    out
}

fn solve_all<A: TensionAllocator, const M: usize>(alloc: &mut A, set: &[Problem<M>]) -> f64 {
    let mut acc = 0.0;
    for (j, w, b) in set {
        let s = alloc.allocate(black_box(j), black_box(w), black_box(b));
        acc += s.tensions[0];
    }
    acc
}

/// Median over `rounds` of (time to solve the set once) / set size.
fn median_per_solve<A: TensionAllocator, const M: usize>(
    alloc: &mut A,
    set: &[Problem<M>],
    rounds: usize,
) -> Duration {
    black_box(solve_all(alloc, set)); // warm-up
    let mut samples: Vec<Duration> = (0..rounds)
        .map(|_| {
            let t0 = Instant::now();
            black_box(solve_all(alloc, set));
            t0.elapsed() / set.len() as u32
        })
        .collect();
    samples.sort();
    samples[samples.len() / 2]
}

fn bench_tension(c: &mut Criterion) {
    let feasible8 = problems::<8>(0xBE4C_0001, 256, false);
    let active8 = problems::<8>(0xBE4C_0002, 256, true);
    let fallback10 = problems::<10>(0xBE4C_0003, 256, false);

    let mut g = c.benchmark_group("tension");
    g.sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    g.bench_function("exact/feasible8 (256 solves)", |bch| {
        let mut a = ExactAllocator::default();
        bch.iter(|| solve_all(&mut a, &feasible8))
    });
    g.bench_function("clarabel/feasible8 (256 solves)", |bch| {
        let mut a = ClarabelAllocator::default();
        bch.iter(|| solve_all(&mut a, &feasible8))
    });
    g.bench_function("exact/active8 (256 solves)", |bch| {
        let mut a = ExactAllocator::default();
        bch.iter(|| solve_all(&mut a, &active8))
    });
    g.bench_function("exact/fallback10 (256 solves)", |bch| {
        let mut a = ExactAllocator::default();
        bch.iter(|| solve_all(&mut a, &fallback10))
    });
    for st in [
        Strategy::MinNorm,
        Strategy::Centroid,
        Strategy::Chebyshev,
        Strategy::PNorm4,
    ] {
        g.bench_function(format!("{st:?}/feasible8 (256 solves)"), |bch| {
            let mut a = StrategyAllocator::new(st);
            bch.iter(|| solve_all(&mut a, &feasible8))
        });
    }
    g.finish();

    // Side-by-side summary on the same problems.
    let mut exact = ExactAllocator::default();
    let mut clarabel = ClarabelAllocator::default();
    let rows: [(&str, Duration, Duration); 3] = [
        (
            "feasible8",
            median_per_solve(&mut exact, &feasible8, 400),
            median_per_solve(&mut clarabel, &feasible8, 15),
        ),
        (
            "active8",
            median_per_solve(&mut exact, &active8, 400),
            median_per_solve(&mut clarabel, &active8, 15),
        ),
        (
            "fallback10",
            median_per_solve(&mut exact, &fallback10, 400),
            median_per_solve(&mut clarabel, &fallback10, 15),
        ),
    ];
    println!("\ntension allocation, median time per solve (same problems, same run):");
    println!(
        "{:<12} {:>14} {:>16} {:>14}",
        "set", "exact", "clarabel", "ratio"
    );
    for (name, e, cl) in rows {
        println!(
            "{:<12} {:>11.1} ns {:>13.1} µs {:>13.0}×",
            name,
            e.as_secs_f64() * 1e9,
            cl.as_secs_f64() * 1e6,
            cl.as_secs_f64() / e.as_secs_f64()
        );
    }
    println!("target: exact ≤ 500 ns on feasible8, ratio ≥ 100×");

    // Strategies (issue 14): same feasible8 problems, same run, against Clarabel.
    let clarabel_t = rows[0].2;
    println!(
        "\nstrategies on feasible8, median time per solve (target ≤ 2 µs; rate-limited ≤ 1 µs):"
    );
    println!(
        "{:<14} {:>12} {:>18}",
        "strategy", "time", "clarabel / this"
    );
    for st in [
        Strategy::MinVariance,
        Strategy::MinNorm,
        Strategy::Centroid,
        Strategy::Chebyshev,
        Strategy::PNorm4,
    ] {
        let mut a = StrategyAllocator::new(st);
        let t = median_per_solve(&mut a, &feasible8, 400);
        println!(
            "{:<14} {:>9.1} ns {:>17.0}×",
            format!("{st:?}"),
            t.as_secs_f64() * 1e9,
            clarabel_t.as_secs_f64() / t.as_secs_f64()
        );
    }
    // Rate-limited: previous tensions = optimum of a perturbed wrench, δ = 5 N.
    let prevs: Vec<[f64; 8]> = feasible8
        .iter()
        .enumerate()
        .map(|(k, (j, w, b))| {
            let mut w2 = *w;
            w2[k % 6] += 3.0;
            solve_exact(j, &w2, b).0.tensions
        })
        .collect();
    let run = || {
        let mut acc = 0.0;
        for ((j, w, b), p) in feasible8.iter().zip(&prevs) {
            let r = solve_rate_limited(black_box(j), black_box(w), black_box(b), Some(p), 5.0);
            acc += r.solution.tensions[0] + f64::from(u8::from(r.held));
        }
        acc
    };
    black_box(run());
    let mut samples: Vec<Duration> = (0..400)
        .map(|_| {
            let t0 = Instant::now();
            black_box(run());
            t0.elapsed() / feasible8.len() as u32
        })
        .collect();
    samples.sort();
    let t = samples[samples.len() / 2];
    println!(
        "{:<14} {:>9.1} ns {:>17.0}×",
        "RateLimited",
        t.as_secs_f64() * 1e9,
        clarabel_t.as_secs_f64() / t.as_secs_f64()
    );
}

/// Profiling aid: `TENSION_PROFILE=1 cargo bench --bench tension` runs only the exact allocator
/// on `feasible8` (2000 rounds) and exits, e.g. under `perf stat -e cycles:u`.
fn profile_only() -> bool {
    if std::env::var_os("TENSION_PROFILE").is_none() {
        return false;
    }
    let set = problems::<8>(0xBE4C_0001, 256, false);
    let mut exact = ExactAllocator::default();
    let t = median_per_solve(&mut exact, &set, 2000);
    println!(
        "exact/feasible8 median per solve: {:.1} ns",
        t.as_secs_f64() * 1e9
    );
    true
}

criterion_group!(benches, bench_tension);

fn main() {
    if profile_only() {
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
