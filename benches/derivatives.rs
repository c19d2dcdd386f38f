//! `fmi2GetDirectionalDerivative` through `dlopen` (fmi-importer, as any importer calls it):
//! the directional derivative of all 8 cable tensions w.r.t. the 6 external-wrench inputs (one
//! call, a seed over the 6 inputs) at a communication point, against what a master without it
//! pays — central finite differences through the same C ABI (set the inputs ±h, get the 8
//! tensions; direct feedthrough re-evaluates the point each time) — measured in the same run,
//! for the directional derivative (2 re-evaluations) and the full 8 × 6 Jacobian (6 calls vs
//! 12 re-evaluations). Also the first derivative at a new point (linearisation not yet cached:
//! the allocation at the point is solved again and differentiated). Target (issue 11): the
//! directional derivative ≤ 2 µs. Needs the packaged FMU: `cargo run --release -p fmu-build`.

use std::hint::black_box;

use omega_test_support::timing::per_call;

use criterion::{Criterion, criterion_group, criterion_main};
use fmi_importer::{Fmu, packaged_fmu};
use omega_cable::fmi::cable::MODEL_IDENTIFIER;

const TARGET: f64 = 2.0e-6;

/// The packaged FMU (a missing archive's error says to run `fmu-build`).
fn load() -> Fmu {
    Fmu::load(&packaged_fmu(MODEL_IDENTIFIER))
        .unwrap_or_else(|e| panic!("benches/derivatives.rs: {e}"))
}

fn benches(c: &mut Criterion) {
    let fmu = load();
    let inst = fmu
        .instantiate_with("bench", false, false)
        .expect("fmi2Instantiate");
    inst.initialize(0.0, None).expect("initialization");
    inst.do_step(0.0, 3600.0).expect("fmi2DoStep");
    let vr = |n: &str| fmu.vr(n).expect("variable");
    let tensions: Vec<u32> = (1..=8)
        .map(|j| vr(&format!("cable[{j}].tension")))
        .collect();
    let inputs: Vec<u32> = ["externalForce", "externalTorque"]
        .iter()
        .flat_map(|n| (1..=3).map(move |k| format!("{n}[{k}]")))
        .map(|n| vr(&n))
        .collect();
    let seed = [0.3, -0.2, 0.1, 0.05, 0.02, -0.04];
    let (dd, set_real, get_real, c_) = (
        inst.f.get_directional_derivative,
        inst.f.set_real,
        inst.f.get_real,
        inst.component,
    );
    let mut out = [0.0; 8];
    let mut directional = || {
        // SAFETY: a live, initialized component; the arrays have the lengths passed.
        let s = unsafe {
            dd(
                c_,
                tensions.as_ptr(),
                8,
                inputs.as_ptr(),
                6,
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        assert_eq!(s, 0, "fmi2GetDirectionalDerivative failed");
        black_box(&out);
    };
    c.bench_function("fmi2GetDirectionalDerivative(8 tensions, 6 inputs)", |b| {
        b.iter(&mut directional)
    });

    let mut jac = [[0.0; 8]; 6];
    let mut jacobian = || {
        for (k, col) in jac.iter_mut().enumerate() {
            // SAFETY: as above.
            let s = unsafe {
                dd(
                    c_,
                    tensions.as_ptr(),
                    8,
                    &inputs[k],
                    1,
                    &1.0,
                    col.as_mut_ptr(),
                )
            };
            assert_eq!(s, 0);
        }
        black_box(&jac);
    };

    // Central differences through the C ABI: inputs ±h, get the tensions, restore.
    let zero = [0.0; 6];
    let h = 1e-3;
    let (mut yp, mut ym) = ([0.0; 8], [0.0; 8]);
    let mut fd_directional = || {
        let xp: Vec<f64> = seed.iter().map(|s| h * s).collect();
        let xm: Vec<f64> = seed.iter().map(|s| -h * s).collect();
        // SAFETY: as above.
        unsafe {
            assert_eq!(set_real(c_, inputs.as_ptr(), 6, xp.as_ptr()), 0);
            assert_eq!(get_real(c_, tensions.as_ptr(), 8, yp.as_mut_ptr()), 0);
            assert_eq!(set_real(c_, inputs.as_ptr(), 6, xm.as_ptr()), 0);
            assert_eq!(get_real(c_, tensions.as_ptr(), 8, ym.as_mut_ptr()), 0);
            assert_eq!(set_real(c_, inputs.as_ptr(), 6, zero.as_ptr()), 0);
        }
        black_box((&yp, &ym));
    };
    let (mut jp, mut jm) = ([0.0; 8], [0.0; 8]);
    let mut fd_jacobian = || {
        for input in &inputs {
            // SAFETY: as above.
            unsafe {
                assert_eq!(set_real(c_, input, 1, &h), 0);
                assert_eq!(get_real(c_, tensions.as_ptr(), 8, jp.as_mut_ptr()), 0);
                assert_eq!(set_real(c_, input, 1, &-h), 0);
                assert_eq!(get_real(c_, tensions.as_ptr(), 8, jm.as_mut_ptr()), 0);
                assert_eq!(set_real(c_, input, 1, &0.0), 0);
            }
        }
        black_box((&jp, &jm));
    };
    // First derivative at a new point: change an input (re-evaluation on the get), then the
    // derivative (linearisation computed), minus the set + get alone.
    let mut flip = 0.0;
    let (mut fy, mut fo) = ([0.0; 8], [0.0; 8]);
    let mut fresh_point = || {
        flip = if flip == 0.0 { 1e-6 } else { 0.0 };
        // SAFETY: as above.
        unsafe {
            assert_eq!(set_real(c_, &inputs[0], 1, &flip), 0);
            assert_eq!(get_real(c_, tensions.as_ptr(), 8, fy.as_mut_ptr()), 0);
            let s = dd(
                c_,
                tensions.as_ptr(),
                8,
                inputs.as_ptr(),
                6,
                seed.as_ptr(),
                fo.as_mut_ptr(),
            );
            assert_eq!(s, 0);
        }
        black_box((&fy, &fo));
    };
    let mut flip2 = 0.0;
    let mut sy = [0.0; 8];
    let mut set_get = || {
        flip2 = if flip2 == 0.0 { 1e-6 } else { 0.0 };
        // SAFETY: as above.
        unsafe {
            assert_eq!(set_real(c_, &inputs[0], 1, &flip2), 0);
            assert_eq!(get_real(c_, tensions.as_ptr(), 8, sy.as_mut_ptr()), 0);
        }
        black_box(&sy);
    };

    // Reference of the machine's current speed: a plain fmi2GetReal of the 8 tensions.
    let mut gy = [0.0; 8];
    let mut get8 = || {
        // SAFETY: as above.
        let g = unsafe { get_real(c_, tensions.as_ptr(), 8, gy.as_mut_ptr()) };
        assert_eq!(g, 0);
        black_box(&gy);
    };
    // In process, without the C boundary: the FMI layer's instance data, and the model's
    // tangent alone (linearisation given).
    use omega_cable::fmi::cable::CableFmu;
    use omega_cable::fmi::instance::InstanceData;
    let mut data = InstanceData::<CableFmu>::instantiated();
    data.compute_initial_outputs().expect("initial outputs");
    data.advance(3600.0).expect("advance");
    let mut io = [0.0; 8];
    let mut in_process = || {
        data.directional_derivative(&tensions, &inputs, &seed, &mut io)
            .expect("derivative");
        black_box(&io);
    };
    let p = omega_cable::model::Parameters::default();
    let mech = omega_cable::model::Mechanism::new(&p).expect("mechanism");
    let ins = omega_cable::model::Inputs::at_reference(&p, omega_cable::model::Wrench::zeros());
    let lin = mech.linearize(&p, 3600.0, &ins).expect("linearisation");
    let mut monitor = omega_cable::model::CriteriaMonitor::new();
    let _ = mech.clone().step(&p, 0.0, &ins, &mut monitor);
    let mut dir = omega_cable::model::tangent::Seed::default();
    dir.inputs[..6].copy_from_slice(&seed);
    let mut tangent = || {
        black_box(lin.tangent(&p, &ins, &monitor, &dir));
    };
    let mut linearize = || {
        black_box(
            mech.linearize(&p, black_box(3600.0), &ins)
                .expect("linearisation"),
        );
    };

    let n = 100_000;
    let (mut d, mut j, mut fdd, mut fdj, mut fr, mut sg) = (
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
    );
    let (mut g8, mut ip, mut tg, mut li) =
        (f64::INFINITY, f64::INFINITY, f64::INFINITY, f64::INFINITY);
    for _ in 0..5 {
        g8 = g8.min(per_call(n, &mut get8));
        ip = ip.min(per_call(n, &mut in_process));
        tg = tg.min(per_call(n, &mut tangent));
        li = li.min(per_call(n / 4, &mut linearize));
        d = d.min(per_call(n, &mut directional));
        j = j.min(per_call(n / 4, &mut jacobian));
        fdd = fdd.min(per_call(n / 4, &mut fd_directional));
        fdj = fdj.min(per_call(n / 20, &mut fd_jacobian));
        fr = fr.min(per_call(n / 4, &mut fresh_point));
        sg = sg.min(per_call(n / 4, &mut set_get));
    }
    println!("\nderivatives summary (8 tensions w.r.t. 6 inputs, best of 5 runs):");
    println!(
        "  fmi2GetDirectionalDerivative          {:8.3} µs   target ≤ {:.1} µs  ({:.2}× target)",
        d * 1e6,
        TARGET * 1e6,
        d / TARGET
    );
    println!(
        "  central difference, same direction    {:8.3} µs   ({:.1}× the derivative)",
        fdd * 1e6,
        fdd / d
    );
    println!(
        "  full 8 × 6 Jacobian: 6 derivatives    {:8.3} µs; central differences {:.3} µs ({:.1}×)",
        j * 1e6,
        fdj * 1e6,
        fdj / j
    );
    println!(
        "  first derivative at a new point       {:8.3} µs   (set + get {:.3} µs + linearisation {:.3} µs)",
        fr * 1e6,
        sg * 1e6,
        (fr - sg) * 1e6
    );
    println!(
        "  in process: InstanceData::directional_derivative {:.3} µs, Linearization::tangent {:.3} µs, \
         Mechanism::linearize {:.3} µs",
        ip * 1e6,
        tg * 1e6,
        li * 1e6
    );
    println!(
        "  machine speed reference: fmi2GetReal(8 tensions) {:.3} µs; derivative / get = {:.1}×",
        g8 * 1e6,
        d / g8
    );
}

criterion_group! {
    name = group;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = benches
}
criterion_main!(group);
