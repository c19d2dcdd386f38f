//! FMI 3.0 co-simulation per-step cost against FMI 2.0, both through `dlopen` of the packaged
//! archives (fmi-importer), measured in the same run: one `fmi3DoStep` of 360 s plus one
//! `fmi3GetFloat64` of every Float64 output (arrays: one value reference per variable, 144
//! values) against one `fmi2DoStep` plus one `fmi2GetReal` of every Real output (one value
//! reference per scalar). Target (issue 11): FMI 3.0 within 10 % of FMI 2.0. Needs both
//! archives: `cargo run --release -p fmu-build`.

use std::hint::black_box;

use omega_test_support::timing::per_call;

use criterion::{Criterion, criterion_group, criterion_main};
use fmi_importer::fmi3::{Fmu3, packaged_fmu3};
use fmi_importer::{Fmu, VariableType, packaged_fmu};

const TARGET_RATIO: f64 = 1.10;
const STEP: f64 = 360.0;

fn benches(c: &mut Criterion) {
    let hint = "build both archives with `cargo run --release -p fmu-build`";
    let fmu2 = Fmu::load(&packaged_fmu("OmegaCable")).unwrap_or_else(|e| panic!("{e}; {hint}"));
    let fmu3 = Fmu3::load(&packaged_fmu3("OmegaCable")).unwrap_or_else(|e| panic!("{e}; {hint}"));
    let i2 = fmu2
        .instantiate_with("bench2", false, false)
        .expect("fmi2Instantiate");
    i2.initialize(0.0, None).expect("FMI 2.0 initialization");
    let i3 = fmu3
        .instantiate("bench3", false)
        .expect("fmi3InstantiateCoSimulation");
    i3.initialize(0.0, None).expect("FMI 3.0 initialization");

    let vrs2: Vec<u32> = fmu2
        .md
        .outputs()
        .filter(|v| matches!(v.var_type, VariableType::Real))
        .map(|v| v.value_reference)
        .collect();
    let outs3: Vec<_> = fmu3
        .md
        .outputs()
        .filter(|v| v.type_name == "Float64")
        .collect();
    let vrs3: Vec<u32> = outs3.iter().map(|v| v.value_reference).collect();
    let n3: usize = outs3.iter().map(|v| v.len).sum();
    assert_eq!(n3, vrs2.len(), "the same Real outputs in both interfaces");
    let mut buf2 = vec![0.0; vrs2.len()];
    let mut buf3 = vec![0.0; n3];

    let (do_step2, get_real, comp) = (i2.f.do_step, i2.f.get_real, i2.component);
    let (do_step3, get_f64, inst) = (i3.f.do_step, i3.f.get_float64, i3.instance);
    let (t2, t3) = (std::cell::Cell::new(0.0), std::cell::Cell::new(0.0));
    let mut fmi2 = || {
        // SAFETY: a live, initialized component; `vrs2` and `buf2` have the same length.
        let s = unsafe { do_step2(comp, t2.get(), STEP, 1) };
        let g = unsafe { get_real(comp, vrs2.as_ptr(), vrs2.len(), buf2.as_mut_ptr()) };
        assert!(s <= 1 && g == 0, "fmi2DoStep/fmi2GetReal failed: {s} {g}");
        t2.set(t2.get() + STEP);
        black_box(&buf2);
    };
    let mut fmi3 = || {
        let (mut a, mut b, mut e, mut last) = (0u8, 0u8, 0u8, 0.0);
        // SAFETY: a live, initialized instance; valid out pointers; `buf3` has n3 values.
        let s = unsafe { do_step3(inst, t3.get(), STEP, 1, &mut a, &mut b, &mut e, &mut last) };
        let g = unsafe {
            get_f64(
                inst,
                vrs3.as_ptr(),
                vrs3.len(),
                buf3.as_mut_ptr(),
                buf3.len(),
            )
        };
        assert!(
            s <= 1 && g == 0,
            "fmi3DoStep/fmi3GetFloat64 failed: {s} {g}"
        );
        t3.set(t3.get() + STEP);
        black_box(&buf3);
    };
    // the gets alone (outputs valid: no re-evaluation)
    let mut get2 = vec![0.0; vrs2.len()];
    let mut get3 = vec![0.0; n3];
    let mut get_only2 = || {
        // SAFETY: as above.
        let g = unsafe { get_real(comp, vrs2.as_ptr(), vrs2.len(), get2.as_mut_ptr()) };
        assert!(g == 0, "fmi2GetReal failed: {g}");
        black_box(&get2);
    };
    let mut get_only3 = || {
        // SAFETY: as above.
        let g = unsafe {
            get_f64(
                inst,
                vrs3.as_ptr(),
                vrs3.len(),
                get3.as_mut_ptr(),
                get3.len(),
            )
        };
        assert!(g == 0, "fmi3GetFloat64 failed: {g}");
        black_box(&get3);
    };
    c.bench_function("fmu/fmi2DoStep + fmi2GetReal(all Real outputs)", |b| {
        b.iter(&mut fmi2)
    });
    c.bench_function(
        "fmu/fmi3DoStep + fmi3GetFloat64(all Float64 outputs)",
        |b| b.iter(&mut fmi3),
    );

    // Summary measured in the same run: many short rounds, alternating which interface goes
    // first, so both see the same machine load; best per interface and the median of the
    // per-round ratios.
    let (rounds, n) = (41, 20_000);
    let (mut a, mut b) = (f64::INFINITY, f64::INFINITY);
    let mut ratios = Vec::with_capacity(rounds);
    for r in 0..rounds {
        let (x, y) = if r % 2 == 0 {
            let x = per_call(n, &mut fmi2);
            (x, per_call(n, &mut fmi3))
        } else {
            let y = per_call(n, &mut fmi3);
            (per_call(n, &mut fmi2), y)
        };
        a = a.min(x);
        b = b.min(y);
        ratios.push(y / x);
    }
    ratios.sort_by(f64::total_cmp);
    let (mut g2, mut g3) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..15 {
        g2 = g2.min(per_call(n, &mut get_only2));
        g3 = g3.min(per_call(n, &mut get_only3));
    }
    let median = ratios[rounds / 2];
    println!(
        "\nfmu3_step summary ({rounds} alternating rounds × {n} calls; {} Real outputs = {} FMI 3.0 variables):",
        vrs2.len(),
        vrs3.len()
    );
    println!(
        "  fmi2DoStep + fmi2GetReal(all)     {:8.3} µs (best round)",
        a * 1e6
    );
    println!(
        "  fmi3DoStep + fmi3GetFloat64(all)  {:8.3} µs (best round)",
        b * 1e6
    );
    println!(
        "  ratio FMI 3.0 / FMI 2.0           {:8.3}× best-to-best, {:.3}× median of rounds   target ≤ {TARGET_RATIO}×",
        b / a,
        median
    );
    println!(
        "    of which the get of all outputs: fmi2GetReal {:.3} µs, fmi3GetFloat64 {:.3} µs",
        g2 * 1e6,
        g3 * 1e6
    );
}

criterion_group! {
    name = group;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = benches
}
criterion_main!(group);
