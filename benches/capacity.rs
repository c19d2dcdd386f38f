//! Capacity margin per instant (SPEC §11) against its brute-force references, same run.
//!
//! Sets: `random8` — 256 seeded random 8-cable problems (inside, near the boundary and outside,
//! as in `tests/capacity_margin.rs`); `omega` — the 241 instants of the paper's day at 360 s
//! (default layout, W = 0, ℓ = R_1).
//!
//! Timed per instant: `WrenchZonotope::new` + `margin` (what a sweep pays per instant), and
//! `margins` with four directions (±X_b-type axes and the Sun) in the same facet walk.
//! References (`tests/capacity_support`, no shared code): cofactor normals + enumeration of the
//! 2^8 corners; one Clarabel LP per facet direction (112 LPs). A summary prints the median time
//! per instant and the ratios. Targets: margin ≤ 5 µs for 8 cables, ≥ 100× the brute force.

#[path = "../tests/capacity_support/mod.rs"]
mod capacity_support;
#[path = "../tests/tension_support/mod.rs"]
mod tension_support;

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group};
use nalgebra::{SMatrix, Vector3};
use omega_cable::model::capacity::{WrenchNorm, WrenchZonotope};
use omega_cable::model::{Model, Parameters, Wrench};
use tension_support::*;

struct Problem {
    j: SMatrix<f64, 6, 8>,
    w: Wrench,
    min: f64,
    max: f64,
    ell: f64,
}

fn random8(count: usize) -> Vec<Problem> {
    let mut rng = Rng::new(0xCA9B);
    (0..count)
        .map(|case| {
            let j = random_structure::<8>(&mut rng);
            let b = random_bounds(&mut rng);
            let w = match case % 3 {
                0 => feasible_wrench(&mut rng, &j, &b, 0.0),
                1 => feasible_wrench(&mut rng, &j, &b, 1.0),
                _ => feasible_wrench(&mut rng, &j, &b, 0.5) * rng.range(1.0, 3.0),
            };
            Problem {
                j,
                w,
                min: b.min,
                max: b.max,
                ell: 1.0,
            }
        })
        .collect()
}

fn omega_day() -> Vec<Problem> {
    let model = Model::new(Parameters::default()).expect("defaults");
    let b = model.tension_bounds();
    let ell = model.parameters().concentrator_radius;
    (0..=240)
        .map(|k| {
            let m = model.mechanics(k as f64 * 360.0, &Wrench::zeros());
            Problem {
                j: m.cables.structure,
                w: m.wrench,
                min: b.min,
                max: b.max,
                ell,
            }
        })
        .collect()
}

fn margin_all(set: &[Problem]) -> f64 {
    let mut acc = 0.0;
    for p in set {
        let z = WrenchZonotope::new(
            black_box(&p.j),
            p.min,
            p.max,
            WrenchNorm::new(p.ell).expect("ℓ > 0"),
        )
        .expect("valid");
        acc += z.margin(black_box(&p.w)).expect("finite").value;
    }
    acc
}

const DIRS: [Vector3<f64>; 4] = [
    Vector3::new(1.0, 0.0, 0.0),
    Vector3::new(0.0, 1.0, 0.0),
    Vector3::new(0.0, 0.0, 1.0),
    Vector3::new(-0.36, 0.4, -0.84),
];

fn margins4_all(set: &[Problem]) -> f64 {
    let mut acc = 0.0;
    for p in set {
        let z = WrenchZonotope::new(&p.j, p.min, p.max, WrenchNorm::new(p.ell).expect("ℓ"))
            .expect("valid");
        let (m, d) = z.margins(black_box(&p.w), &DIRS).expect("finite");
        acc += m.value + d[3].sigma;
    }
    acc
}

fn corners_all(set: &[Problem]) -> f64 {
    set.iter()
        .map(|p| capacity_support::corner_margin(&p.j, &p.w, p.min, p.max, p.ell))
        .sum()
}

fn lp_all(set: &[Problem]) -> f64 {
    set.iter()
        .map(|p| capacity_support::lp_margin(&p.j, &p.w, p.min, p.max, p.ell))
        .sum()
}

/// Median over `rounds` of (time for the set) / set size.
fn median_per_instant(f: impl Fn(&[Problem]) -> f64, set: &[Problem], rounds: usize) -> Duration {
    black_box(f(set));
    let mut v: Vec<Duration> = (0..rounds)
        .map(|_| {
            let t0 = Instant::now();
            black_box(f(set));
            t0.elapsed() / set.len() as u32
        })
        .collect();
    v.sort();
    v[v.len() / 2]
}

fn bench_capacity(c: &mut Criterion) {
    let random = random8(256);
    let omega = omega_day();
    let small: Vec<Problem> = random8(8);

    let mut g = c.benchmark_group("capacity");
    g.sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    g.bench_function("margin/random8 (256 instants)", |b| {
        b.iter(|| margin_all(&random))
    });
    g.bench_function("margin/omega (241 instants)", |b| {
        b.iter(|| margin_all(&omega))
    });
    g.bench_function("margin+4 directions/omega (241 instants)", |b| {
        b.iter(|| margins4_all(&omega))
    });
    g.bench_function("brute force corners/random8 (8 instants)", |b| {
        b.iter(|| corners_all(&small))
    });
    g.finish();

    let m_r = median_per_instant(margin_all, &random, 200);
    let m_o = median_per_instant(margin_all, &omega, 200);
    let m4_o = median_per_instant(margins4_all, &omega, 200);
    let c_r = median_per_instant(corners_all, &random[..32], 5);
    let c_o = median_per_instant(corners_all, &omega[..32], 5);
    let lp_r = median_per_instant(lp_all, &small, 3);
    let lp_o = median_per_instant(lp_all, &omega[..8], 3);
    let us = |d: Duration| d.as_secs_f64() * 1e6;
    println!("\ncapacity margin, median time per instant (same run):");
    println!(
        "{:<8} {:>12} {:>14} {:>16} {:>10} {:>14} {:>10}",
        "set", "margin", "margin+4 dirs", "corners (2^8)", "ratio", "LP per dir", "ratio"
    );
    println!(
        "{:<8} {:>9.2} µs {:>14} {:>13.1} µs {:>9.0}× {:>11.0} µs {:>9.0}×",
        "random8",
        us(m_r),
        "—",
        us(c_r),
        us(c_r) / us(m_r),
        us(lp_r),
        us(lp_r) / us(m_r)
    );
    println!(
        "{:<8} {:>9.2} µs {:>11.2} µs {:>13.1} µs {:>9.0}× {:>11.0} µs {:>9.0}×",
        "omega",
        us(m_o),
        us(m4_o),
        us(c_o),
        us(c_o) / us(m_o),
        us(lp_o),
        us(lp_o) / us(m_o)
    );
    println!("target: margin ≤ 5 µs per instant (8 cables), ≥ 100× the brute-force reference");
}

criterion_group!(benches, bench_capacity);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
}
