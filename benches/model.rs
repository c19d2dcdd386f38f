//! Model benchmarks: one full evaluation (attitude + kinematics + wrench + exact allocation,
//! target ≤ 1.5 µs), its parts, and one simulated day at 360 s steps.
//!
//! Criterion reports each figure; a summary measured in the same run then prints the
//! per-evaluation times, the ratio of the full evaluation to the 1.5 µs target, and each part's
//! share of the full evaluation. Figures are printed, not asserted.

use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector3;
use omega_cable::model::kinematics::CableState;
use omega_cable::model::tension::{ExactAllocator, TensionAllocator};
use omega_cable::model::{Model, Parameters, Wrench};

/// Target for one full evaluation (s).
const TARGET: f64 = 1.5e-6;

/// Times spread over the day so that every evaluation sees a different attitude.
fn time(k: u64) -> f64 {
    (k % 240) as f64 * 360.0 + 0.5
}

fn benches(c: &mut Criterion) {
    let mut model = Model::new(Parameters::default()).expect("default parameters are valid");
    let zero = Wrench::zeros();
    let mut k = 0u64;
    c.bench_function(
        "model/evaluate (attitude+kinematics+wrench+exact allocation)",
        |b| {
            b.iter(|| {
                k += 1;
                black_box(model.evaluate(black_box(time(k)), &zero))
            })
        },
    );
    let attitude = *model.attitude_model();
    c.bench_function("model/attitude", |b| {
        b.iter(|| {
            k += 1;
            black_box(attitude.evaluate(black_box(time(k))))
        })
    });
    let geometry = *model.geometry();
    let dcms: Vec<_> = (0..240)
        .map(|i| attitude.concentrator_dcm(time(i)))
        .collect();
    c.bench_function("model/kinematics (L, l, J_b)", |b| {
        b.iter(|| {
            k += 1;
            let dcm = &dcms[(k % 240) as usize];
            black_box(CableState::new(
                &geometry,
                black_box(dcm),
                &Vector3::zeros(),
            ))
        })
    });
    c.bench_function("model/day at 360 s (241 evaluations)", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for s in model.run(0.0, 86400.0, 360.0) {
                sum += s.tensions[0];
            }
            black_box(sum)
        })
    });
}

/// Mean seconds per call of `f` over batches; the median batch mean is returned.
fn per_call(mut f: impl FnMut(u64)) -> f64 {
    const BATCH: u64 = 20_000;
    let mut means: Vec<f64> = (0..15)
        .map(|b| {
            let start = Instant::now();
            for i in 0..BATCH {
                f(b * BATCH + i);
            }
            start.elapsed().as_secs_f64() / BATCH as f64
        })
        .collect();
    means.sort_by(f64::total_cmp);
    means[means.len() / 2]
}

fn summary(_: &mut Criterion) {
    let mut model = Model::new(Parameters::default()).expect("default parameters are valid");
    let zero = Wrench::zeros();
    let attitude = *model.attitude_model();
    let geometry = *model.geometry();
    let bounds = model.tension_bounds();
    let samples: Vec<_> = (0..240).map(|i| model.evaluate(time(i), &zero)).collect();
    let dcms: Vec<_> = (0..240)
        .map(|i| attitude.concentrator_dcm(time(i)))
        .collect();
    let mut allocator = ExactAllocator::default();

    let full = per_call(|i| {
        black_box(model.evaluate(black_box(time(i)), &zero));
    });
    let att = per_call(|i| {
        black_box(attitude.evaluate(black_box(time(i))));
    });
    let kin = per_call(|i| {
        let dcm = &dcms[(i % 240) as usize];
        black_box(CableState::new(
            &geometry,
            black_box(dcm),
            &Vector3::zeros(),
        ));
    });
    let attitudes: Vec<_> = (0..240).map(|i| attitude.evaluate(time(i))).collect();
    let wrench_model = *model.wrench_model();
    let wrench = per_call(|i| {
        let a = &attitudes[(i % 240) as usize];
        black_box(wrench_model.required_wrench(black_box(a), &zero));
    });
    let cumulative_ak = per_call(|i| {
        let a = attitude.evaluate(black_box(time(i)));
        black_box(CableState::new(
            &geometry,
            &a.concentrator_dcm,
            &Vector3::zeros(),
        ));
    });
    let cumulative_akw = per_call(|i| {
        let a = attitude.evaluate(black_box(time(i)));
        let c = CableState::new(&geometry, &a.concentrator_dcm, &Vector3::zeros());
        let w = a.concentrator_rate;
        let r = c.length_rates(&nalgebra::Vector6::new(0.0, 0.0, 0.0, w.x, w.y, w.z));
        black_box((c, r, wrench_model.required_wrench(&a, &zero)));
    });
    let mech = per_call(|i| {
        black_box(model.mechanics(black_box(time(i)), &zero));
    });
    let alloc = per_call(|i| {
        let s = &samples[(i % 240) as usize];
        black_box(allocator.allocate(black_box(&s.structure), &s.wrench, &bounds));
    });
    let start = Instant::now();
    let days = 200;
    for _ in 0..days {
        let mut sum = 0.0;
        for s in model.run(0.0, 86400.0, 360.0) {
            sum += s.tensions[0];
        }
        black_box(sum);
    }
    let day = start.elapsed().as_secs_f64() / days as f64;

    let us = |s: f64| s * 1e6;
    println!("\nsummary (same run, median of 15 batches of 20 000 calls)");
    println!("{:<52} {:>10} {:>12}", "part", "time", "share/ratio");
    println!(
        "{:<52} {:>8.3} µs {:>11.2}x target ({} µs)",
        "full evaluation",
        us(full),
        full / TARGET,
        us(TARGET)
    );
    for (name, t) in [
        ("attitude (DCMs, Euler angles + exact derivatives)", att),
        ("kinematics (L, l, J_b)", kin),
        ("required wrench (SPEC §5)", wrench),
        ("attitude + kinematics (by hand)", cumulative_ak),
        (
            "attitude + kinematics + L' + wrench (by hand)",
            cumulative_akw,
        ),
        ("attitude + kinematics + wrench (Model::mechanics)", mech),
        ("exact allocation alone", alloc),
    ] {
        println!(
            "{:<52} {:>8.3} µs {:>10.1} % of full",
            name,
            us(t),
            100.0 * t / full
        );
    }
    println!(
        "{:<52} {:>8.1} µs {:>11.2}x 241 full evaluations",
        "day at 360 s (241 evaluations)",
        us(day),
        day / (241.0 * full)
    );
}

criterion_group!(model_benches, benches, summary);
criterion_main!(model_benches);
