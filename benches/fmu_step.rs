//! The FMU's hot path through `dlopen` (fmi-importer, as any importer calls it): one
//! `fmi2DoStep` of 360 s plus one `fmi2GetReal` of every Real output, against the model
//! alone (`Model::evaluate`, and the whole pipeline `Model::step` with criteria and record)
//! measured in the same run. Targets (issue 8): step + get-all ≤ 1.0 µs and ≤ 1.4× the
//! evaluation alone. Needs the packaged FMU: `cargo run --release -p fmu-build`.

use std::hint::black_box;

use omega_test_support::timing::per_call;

use criterion::{Criterion, criterion_group, criterion_main};
use fmi_importer::{Fmu, VariableType, packaged_fmu};
use omega_cable::fmi::cable::MODEL_IDENTIFIER;
use omega_cable::model::{CriteriaMonitor, Model, Parameters, Wrench};

/// Target for step + get-all (s) and for its ratio to the evaluation alone.
const TARGET: f64 = 1.0e-6;
const TARGET_RATIO: f64 = 1.4;
const STEP: f64 = 360.0;

/// The packaged FMU (a missing archive's error says to run `fmu-build`).
fn load() -> Fmu {
    Fmu::load(&packaged_fmu(MODEL_IDENTIFIER))
        .unwrap_or_else(|e| panic!("benches/fmu_step.rs: {e}"))
}

fn benches(c: &mut Criterion) {
    let fmu = load();
    // loggingOn = false, as an importer runs in production (with it, logFmiCalls traces
    // every call through the logger callback)
    let inst = fmu
        .instantiate_with("bench", false, false)
        .expect("fmi2Instantiate");
    inst.initialize(0.0, None).expect("initialization");
    let vrs: Vec<u32> = fmu
        .md
        .outputs()
        .filter(|v| matches!(v.var_type, VariableType::Real))
        .map(|v| v.value_reference)
        .collect();
    let mut buffer = vec![0.0; vrs.len()];
    let mut buffer_get = vec![0.0; vrs.len()];
    let (do_step, get_real, component) = (inst.f.do_step, inst.f.get_real, inst.component);
    let t = std::cell::Cell::new(0.0);
    let mut fmu_step = || {
        // SAFETY: a live, initialized component of this binary; `vrs` and `buffer` have the
        // same length.
        let s = unsafe { do_step(component, t.get(), STEP, 1) };
        let g = unsafe { get_real(component, vrs.as_ptr(), vrs.len(), buffer.as_mut_ptr()) };
        assert!(s <= 1 && g == 0, "fmi2DoStep/fmi2GetReal failed: {s} {g}");
        t.set(t.get() + STEP);
        black_box(&buffer);
    };
    c.bench_function("fmu/fmi2DoStep + fmi2GetReal(all Real outputs)", |b| {
        b.iter(&mut fmu_step)
    });

    let mut model = Model::new(Parameters::default()).expect("default parameters");
    let zero = Wrench::zeros();
    let mut k = 0u64;
    let mut evaluate = || {
        k += 1;
        black_box(model.evaluate(black_box(k as f64 * STEP), &zero));
    };
    c.bench_function("model/evaluate", |b| b.iter(&mut evaluate));
    let mut model2 = Model::new(Parameters::default()).expect("default parameters");
    let mut monitor = CriteriaMonitor::new();
    let mut j = 0u64;
    let mut pipeline = || {
        j += 1;
        black_box(model2.step(black_box(j as f64 * STEP), &zero, &mut monitor));
    };
    c.bench_function("model/step (evaluate + criteria + record)", |b| {
        b.iter(&mut pipeline)
    });

    // The two halves of the FMU call on their own.
    let mut step_only = || {
        // SAFETY: as above.
        let s = unsafe { do_step(component, t.get(), STEP, 1) };
        assert!(s <= 1, "fmi2DoStep failed: {s}");
        t.set(t.get() + STEP);
    };
    let mut get_only = || {
        // SAFETY: as above.
        let g = unsafe { get_real(component, vrs.as_ptr(), vrs.len(), buffer_get.as_mut_ptr()) };
        assert!(g == 0, "fmi2GetReal failed: {g}");
        black_box(&buffer_get);
    };

    // The FMI layer's instance data in process (no C boundary): what fmi2DoStep does inside.
    let mut data =
        omega_cable::fmi::instance::InstanceData::<omega_cable::fmi::cable::CableFmu>::instantiated(
        );
    data.compute_initial_outputs().expect("initial outputs");
    let mut t3 = 0.0;
    let mut advance = || {
        t3 += STEP;
        black_box(data.advance(t3).expect("advance"));
    };

    // Summary measured in the same run, interleaved to share the machine's load.
    let n = 200_000;
    let (mut f, mut e, mut p) = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    let (mut so, mut go, mut ad) = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    for _ in 0..5 {
        f = f.min(per_call(n, &mut fmu_step));
        e = e.min(per_call(n, &mut evaluate));
        p = p.min(per_call(n, &mut pipeline));
        so = so.min(per_call(n, &mut step_only));
        go = go.min(per_call(n, &mut get_only));
        ad = ad.min(per_call(n, &mut advance));
    }
    println!(
        "\nfmu_step summary ({} Real outputs per get, best of 5 × {n} calls):",
        vrs.len()
    );
    println!(
        "  fmi2DoStep + fmi2GetReal(all)  {:8.3} µs   target ≤ {:.1} µs  ({:.2}× target)",
        f * 1e6,
        TARGET * 1e6,
        f / TARGET
    );
    println!(
        "    of which fmi2DoStep          {:8.3} µs, fmi2GetReal(all) {:.3} µs",
        so * 1e6,
        go * 1e6
    );
    println!(
        "  InstanceData::advance          {:8.3} µs (in process)",
        ad * 1e6
    );
    println!("  Model::evaluate alone          {:8.3} µs", e * 1e6);
    println!(
        "  Model::step (pipeline)         {:8.3} µs   ({:.2}× evaluate)",
        p * 1e6,
        p / e
    );
    println!(
        "  ratio FMU / evaluate           {:8.2}×    target ≤ {TARGET_RATIO}×",
        f / e
    );
    // What the FMU computes per step is the whole pipeline (the margins and the interval rule
    // included), so the shell's own cost is the ratio to Model::step.
    println!(
        "  ratio FMU / Model::step        {:8.2}×    (the FMI shell and the get: {:.3} µs a step)",
        f / p,
        (f - p) * 1e6
    );
}

criterion_group! {
    name = group;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = benches
}
criterion_main!(group);
