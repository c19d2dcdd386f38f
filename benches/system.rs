//! Cost of one system step — OmegaEnvironment then OmegaCable, both packaged FMUs through the
//! importer crate (env `fmi2DoStep` + get W_ext, cable set W_ext + `fmi2DoStep` + get the
//! eight tensions) — next to OmegaCable alone fed the same W_ext sequence from memory (set +
//! `fmi2DoStep` + get), with the ratio. Needs `cargo run --release -p fmu-build` first.
//! Prints figures; asserts nothing (target: the environment adds ≤ 20 %).
//!
//! Instances with `loggingOn = false` (the `logFmiCalls` trace would dominate both figures).
//!
//! `cargo bench --bench system`

use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use fmi_importer::{Fmu, Instance, packaged_fmu};

const H: f64 = 360.0;
const WRENCH: [&str; 6] = [
    "externalForce[1]",
    "externalForce[2]",
    "externalForce[3]",
    "externalTorque[1]",
    "externalTorque[2]",
    "externalTorque[3]",
];

fn tension_vrs(cable: &Instance<'_>) -> Vec<u32> {
    (1..=8)
        .map(|j| cable.vr(&format!("cable[{j}].tension")).unwrap())
        .collect()
}

fn bench(c: &mut Criterion) {
    let env_fmu = Fmu::load(&packaged_fmu("OmegaEnvironment")).expect("run fmu-build first");
    let cable_fmu = Fmu::load(&packaged_fmu("OmegaCable")).expect("run fmu-build first");
    let env = env_fmu
        .instantiate_with("environment", false, false)
        .unwrap();
    env.initialize(0.0, None).unwrap();
    let env_vrs: Vec<u32> = WRENCH.iter().map(|n| env.vr(n).unwrap()).collect();
    // the W_ext sequence of one day, for the cable-alone run
    let table: Vec<Vec<f64>> = (0..240)
        .map(|i| {
            env.do_step(i as f64 * H, H).unwrap();
            env.get_reals(&env_vrs).unwrap()
        })
        .collect();
    env.reset().unwrap();
    env.initialize(0.0, None).unwrap();

    let alone = cable_fmu.instantiate_with("alone", false, false).unwrap();
    alone.initialize(0.0, None).unwrap();
    let alone_vrs = tension_vrs(&alone);
    let alone_in: Vec<u32> = WRENCH.iter().map(|n| alone.vr(n).unwrap()).collect();
    let mut t_alone = 0.0;
    let mut k = 0usize;
    let mut g = c.benchmark_group("system_step");
    g.bench_function("OmegaCable alone (set W_ext, doStep, get tensions)", |b| {
        b.iter_custom(|n| {
            let start = Instant::now();
            for _ in 0..n {
                alone
                    .set_reals_vr(&alone_in, &table[k % table.len()])
                    .unwrap();
                alone.do_step(t_alone, H).unwrap();
                std::hint::black_box(alone.get_reals(&alone_vrs).unwrap());
                t_alone += H;
                k += 1;
            }
            start.elapsed()
        })
    });

    let cable = cable_fmu.instantiate_with("cable", false, false).unwrap();
    cable.initialize(0.0, None).unwrap();
    let cable_vrs = tension_vrs(&cable);
    let cable_in: Vec<u32> = WRENCH.iter().map(|n| cable.vr(n).unwrap()).collect();
    let mut t = 0.0;
    g.bench_function("system (environment + cable)", |b| {
        b.iter_custom(|n| {
            let start = Instant::now();
            for _ in 0..n {
                env.do_step(t, H).unwrap();
                let w = env.get_reals(&env_vrs).unwrap();
                cable.set_reals_vr(&cable_in, &w).unwrap();
                cable.do_step(t, H).unwrap();
                std::hint::black_box(cable.get_reals(&cable_vrs).unwrap());
                t += H;
            }
            start.elapsed()
        })
    });
    g.finish();

    // the ratio from one long interleaved measurement (same load for both)
    let per_step = |f: &mut dyn FnMut()| {
        let n = 20_000;
        let start = Instant::now();
        for _ in 0..n {
            f();
        }
        start.elapsed().as_secs_f64() / f64::from(n) * 1e6
    };
    let mut best = (f64::INFINITY, f64::INFINITY);
    for _ in 0..5 {
        let a = per_step(&mut || {
            alone
                .set_reals_vr(&alone_in, &table[k % table.len()])
                .unwrap();
            alone.do_step(t_alone, H).unwrap();
            std::hint::black_box(alone.get_reals(&alone_vrs).unwrap());
            t_alone += H;
            k += 1;
        });
        let s = per_step(&mut || {
            env.do_step(t, H).unwrap();
            let w = env.get_reals(&env_vrs).unwrap();
            cable.set_reals_vr(&cable_in, &w).unwrap();
            cable.do_step(t, H).unwrap();
            std::hint::black_box(cable.get_reals(&cable_vrs).unwrap());
            t += H;
        });
        best = (best.0.min(a), best.1.min(s));
    }
    println!(
        "system step: OmegaCable alone {:.3} µs, system {:.3} µs per step -> the environment adds {:.1} % (target <= 20 %)",
        best.0,
        best.1,
        100.0 * (best.1 / best.0 - 1.0)
    );
    let _ = Duration::ZERO;
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
