//! `fmi2GetDirectionalDerivative` on the packaged FMU through the C ABI (libloading via the
//! `fmi-importer` crate), against central finite differences through the same C ABI: at
//! communication points over the day, for both interfaces, every Real output with respect to
//! every input (the direct feedthrough re-evaluates the current point with the perturbed
//! input), and `tensionTarget` in initialization mode; the misuse rules (errors name function,
//! variable, expected vs actual; the instance is unchanged).
//!
//! Run `cargo run --release -p fmu-build` first (scripts/test.sh does); a missing FMU fails.

use fmi_importer::{Fmu, Instance, Status, packaged_fmu};
use omega_cable::fmi::cable::MODEL_IDENTIFIER;
use omega_cable::model::record::{Derivative, OutputKind};

fn load() -> Fmu {
    match Fmu::load(&packaged_fmu(MODEL_IDENTIFIER)) {
        Ok(f) => f,
        Err(e) => panic!("{e}"),
    }
}

fn ok<T>(r: fmi_importer::Result<T>) -> T {
    r.unwrap_or_else(|e| panic!("{e}"))
}

/// Variables by (name, value reference).
type Named = Vec<(String, u32)>;

/// The FMI names of the output components whose table entry declares no derivative
/// ([`Derivative::Refused`]: the SPEC §11 margins, refused by the FMU —
/// `margins_and_other_allocators_are_refused_by_name`).
fn refused() -> Vec<String> {
    omega_cable::model::OUTPUTS
        .iter()
        .filter(|s| s.kind == OutputKind::Real && matches!(s.derivative, Derivative::Refused(_)))
        .flat_map(|s| (0..s.len()).map(move |k| s.fmi_component_name(k)))
        .collect()
}

/// Real outputs (names, vrs) that declare a derivative, and the inputs (names, vrs) of the
/// XML.
fn variables(fmu: &Fmu) -> (Named, Named) {
    let refused = refused();
    let outputs = fmu
        .md
        .variables
        .iter()
        .filter(|v| v.causality == "output" && v.var_type.as_str() == "Real")
        .filter(|v| !refused.contains(&v.name))
        .map(|v| (v.name.clone(), v.value_reference))
        .collect();
    let inputs = fmu
        .md
        .variables
        .iter()
        .filter(|v| v.causality == "input")
        .map(|v| (v.name.clone(), v.value_reference))
        .collect();
    (outputs, inputs)
}

/// Compare the exact derivative of every Real output along input `k` with the central
/// difference at the current point. Returns the number of compared values.
fn compare_at(
    inst: &Instance<'_>,
    outputs: &[(String, u32)],
    inputs: &[(String, u32)],
    x: &[f64],
    what: &str,
) -> usize {
    let out_vrs: Vec<u32> = outputs.iter().map(|o| o.1).collect();
    let in_vrs: Vec<u32> = inputs.iter().map(|i| i.1).collect();
    let mut n = 0;
    for (k, (name, vr)) in inputs.iter().enumerate() {
        let exact = ok(inst.directional_derivative(&out_vrs, &[*vr], &[1.0]));
        let h = if name.starts_with("externalTorque") {
            1e-1
        } else if name.starts_with("externalForce") {
            1e-4
        } else {
            1e-3
        };
        let mut xp = x.to_vec();
        xp[k] += h;
        ok(inst.set_reals_vr(&in_vrs, &xp));
        let yp = ok(inst.get_reals(&out_vrs));
        let mut xm = x.to_vec();
        xm[k] -= h;
        ok(inst.set_reals_vr(&in_vrs, &xm));
        let ym = ok(inst.get_reals(&out_vrs));
        ok(inst.set_reals_vr(&in_vrs, x));
        let y0 = ok(inst.get_reals(&out_vrs));
        for (i, (out, _)) in outputs.iter().enumerate() {
            let fd = (yp[i] - ym[i]) / (2.0 * h);
            let (fwd, bwd) = ((yp[i] - y0[i]) / h, (y0[i] - ym[i]) / h);
            let scale = if out.contains("ension") || out.starts_with("winch") {
                1e3
            } else {
                1.0
            };
            let floor = 1e-13 * yp[i].abs().max(ym[i].abs()).max(scale) / h;
            if out == "tensionResidual" {
                assert_eq!(exact[i], 0.0, "{what}: d residual");
                continue;
            }
            if (fwd - bwd).abs() > 1e-3 * fwd.abs().max(bwd.abs()) + 2.0 * floor {
                continue; // a kink between x − h and x + h
            }
            let err = (fd - exact[i]).abs();
            assert!(
                err <= 1e-6 * fd.abs().max(exact[i].abs()) + floor,
                "{what}: d {out} / d {name}: fmi2GetDirectionalDerivative {:e}, central \
                 difference through the C ABI {fd:e}",
                exact[i]
            );
            n += 1;
        }
    }
    n
}

fn day_points(me: bool) -> usize {
    let fmu = load();
    let (outputs, inputs) = variables(&fmu);
    let inst = if me {
        ok(fmu.instantiate_model_exchange("dd-me"))
    } else {
        ok(fmu.instantiate("dd-cs"))
    };
    ok(inst.set_real_parameter("cableStiffness", 2e6));
    ok(inst.set_real_parameter("thermalExpansion", 2e-5));
    if me {
        ok(inst.initialize_model_exchange(0.0, Some(86400.0)));
    } else {
        ok(inst.initialize(0.0, Some(86400.0)));
    }
    let in_vrs: Vec<u32> = inputs.iter().map(|i| i.1).collect();
    let mut n = 0;
    for k in 0..=24 {
        let t = 3600.0 * k as f64;
        if k > 0 {
            if me {
                ok(inst.me_step(t));
            } else {
                ok(inst.do_step(t - 3600.0, 3600.0));
            }
        }
        // a small external wrench and non-reference temperatures (all 14 inputs)
        let mut x = vec![0.0; inputs.len()];
        x[1] = 0.02 * (t / 7200.0).sin();
        x[2] = 0.01;
        x[5] = 0.5 * (t / 5000.0).cos();
        for (j, xj) in x.iter_mut().enumerate().skip(6) {
            *xj = 280.0 + 20.0 * (t / 10000.0 + j as f64).sin();
        }
        ok(inst.set_reals_vr(&in_vrs, &x));
        let what = format!("{} t = {t}", if me { "ME" } else { "CS" });
        // singular instants have no derivative (an error naming the reason): skip those
        let probe = inst.directional_derivative(&[outputs[0].1], &[in_vrs[0]], &[1.0]);
        if let Err(e) = probe {
            assert!(e.message.contains("no derivative"), "{what}: {e}");
            continue;
        }
        n += compare_at(&inst, &outputs, &inputs, &x, &what);
    }
    n
}

trait SetParameter {
    fn set_real_parameter(&self, name: &str, value: f64) -> fmi_importer::Result<Status>;
}

impl SetParameter for Instance<'_> {
    fn set_real_parameter(&self, name: &str, value: f64) -> fmi_importer::Result<Status> {
        self.set_reals(&[name], &[value])
    }
}

#[test]
fn co_simulation_derivatives_equal_central_differences_through_the_c_abi() {
    let n = day_points(false);
    println!("CS: {n} derivatives checked through the C ABI");
    assert!(n > 5000, "only {n}");
}

#[test]
fn model_exchange_derivatives_equal_central_differences_through_the_c_abi() {
    let n = day_points(true);
    println!("ME: {n} derivatives checked through the C ABI");
    assert!(n > 5000, "only {n}");
}

#[test]
fn tension_target_derivative_in_initialization_mode() {
    let fmu = load();
    let (outputs, _) = variables(&fmu);
    let vrs: Vec<u32> = outputs.iter().map(|o| o.1).collect();
    let target = ok(fmu.vr("tensionTarget"));
    let at = |f: f64| {
        let inst = ok(fmu.instantiate("target"));
        ok(inst.setup_experiment(0.0, None));
        ok(inst.enter_initialization_mode());
        ok(inst.set_reals(&["tensionTarget"], &[f]));
        let y = ok(inst.get_reals(&vrs));
        let d = ok(inst.directional_derivative(&vrs, &[target], &[1.0]));
        (y, d)
    };
    let h = 1e-3;
    let (_, exact) = at(200.0);
    let (yp, _) = at(200.0 + h);
    let (ym, _) = at(200.0 - h);
    let (mut checked, mut moved) = (0, 0.0);
    for (i, (name, _)) in outputs.iter().enumerate() {
        let fd = (yp[i] - ym[i]) / (2.0 * h);
        let floor = 1e-13 * yp[i].abs().max(1e3) / h;
        assert!(
            (fd - exact[i]).abs() <= 1e-6 * fd.abs().max(exact[i].abs()) + floor,
            "d {name} / d tensionTarget: {:e} vs {fd:e}",
            exact[i]
        );
        if name.ends_with(".tension") {
            moved += exact[i].abs();
            checked += 1;
        }
    }
    assert_eq!(checked, 8);
    assert!(
        moved > 0.5,
        "the target moves the free cables: Σ|dF/dF*| = {moved}"
    );
}

#[test]
fn misuse_is_rejected_naming_the_variable_and_leaves_the_instance_unchanged() {
    let fmu = load();
    let inst = ok(fmu.instantiate("misuse"));
    ok(inst.initialize(0.0, None));
    let tension = ok(fmu.vr("cable[1].tension"));
    let force = ok(fmu.vr("externalForce[1]"));
    let before = ok(inst.get_reals(&[tension]));
    type Case<'a> = (Vec<u32>, Vec<u32>, Vec<f64>, &'a str);
    let cases: Vec<Case> = vec![
        (
            vec![tension],
            vec![999_999],
            vec![1.0],
            "unknown value reference 999999",
        ),
        (
            vec![999_998],
            vec![force],
            vec![1.0],
            "unknown value reference 999998",
        ),
        (
            vec![force],
            vec![force],
            vec![1.0],
            "must be a Real output but is a Real input",
        ),
        (
            vec![tension],
            vec![tension],
            vec![1.0],
            "must be a Real input or parameter but is a Real output",
        ),
        (
            vec![ok(fmu.vr("tensionFeasible"))],
            vec![force],
            vec![1.0],
            "must be a Real output but is a Boolean output",
        ),
        (
            vec![tension],
            vec![force],
            vec![f64::NAN],
            "seed of externalForce[1] (vr = ",
        ),
        (
            vec![tension],
            vec![ok(fmu.vr("phi"))],
            vec![1.0],
            "no derivative with respect to phi",
        ),
    ];
    for (unknowns, knowns, seed, message) in cases {
        let r = inst.directional_derivative(&unknowns, &knowns, &seed);
        let e = r.expect_err(message);
        assert_eq!(e.status, Some(Status::Error), "{message}");
        let log = inst.log();
        let last = log.last().map(|r| r.message.clone()).unwrap_or_default();
        assert!(
            last.starts_with("fmi2GetDirectionalDerivative: ") && last.contains(message),
            "expected a message containing {message:?} but was {last:?}"
        );
    }
    // NULL arrays with a non-zero length
    // SAFETY: a live component; the NULL pointers are what is tested.
    let s = unsafe {
        (inst.f.get_directional_derivative)(
            inst.component,
            std::ptr::null(),
            1,
            &force,
            1,
            &1.0,
            &mut 0.0,
        )
    };
    assert_eq!(s, Status::Error as i32);
    assert!(
        inst.log()
            .last()
            .unwrap()
            .message
            .contains("vUnknown_ref is NULL")
    );
    // unchanged: same outputs, still stepping
    assert_eq!(ok(inst.get_reals(&[tension])), before);
    ok(inst.do_step(0.0, 360.0));
}

#[test]
fn the_environment_fmu_says_not_provided() {
    let fmu = match Fmu::load(&packaged_fmu("OmegaEnvironment")) {
        Ok(f) => f,
        Err(e) => panic!("{e}"),
    };
    let me = fmu.md.model_exchange.as_ref().unwrap();
    assert_eq!(me["providesDirectionalDerivative"], "false");
    let inst = ok(fmu.instantiate("env"));
    ok(inst.initialize(0.0, None));
    let out = fmu.md.outputs().next().unwrap().value_reference;
    let input = fmu
        .md
        .variables
        .iter()
        .find(|v| v.causality == "parameter" && v.var_type.as_str() == "Real")
        .unwrap()
        .value_reference;
    let e = inst
        .directional_derivative(&[out], &[input], &[1.0])
        .expect_err("not provided");
    assert_eq!(e.status, Some(Status::Error));
    assert!(
        inst.log()
            .last()
            .unwrap()
            .message
            .contains("directional derivatives are not provided")
    );
}

/// No derivative is claimed where none is computed: the SPEC §11 margin outputs, and every
/// output under an allocator other than the minimum-variance ones. Refused by name, the
/// sensitivity untouched.
#[test]
fn margins_and_other_allocators_are_refused_by_name() {
    let fmu = load();
    let inst = ok(fmu.instantiate("no-derivative"));
    ok(inst.initialize(0.0, None));
    let force = ok(fmu.vr("externalForce[1]"));
    let tension = ok(fmu.vr("cable[1].tension"));
    let refused = refused();
    assert!(refused.len() >= 16, "{refused:?}");
    for name in &refused {
        let e = inst
            .directional_derivative(&[tension, ok(fmu.vr(name))], &[force], &[1.0])
            .expect_err(name);
        assert_eq!(e.status, Some(Status::Error));
        let last = inst
            .log()
            .last()
            .map(|r| r.message.clone())
            .unwrap_or_default();
        assert!(
            last.contains(&format!("no derivative of {name}")) && last.contains("facets"),
            "{name}: {last}"
        );
    }
    let centroid = ok(fmu.instantiate("centroid"));
    ok(centroid.setup_experiment(0.0, None));
    ok(centroid.set_integer("allocator", 4));
    ok(centroid.enter_initialization_mode());
    ok(centroid.exit_initialization_mode());
    let e = centroid
        .directional_derivative(&[tension], &[force], &[1.0])
        .expect_err("centroid");
    assert_eq!(e.status, Some(Status::Error));
    let last = centroid
        .log()
        .last()
        .map(|r| r.message.clone())
        .unwrap_or_default();
    assert!(last.contains("allocator Centroid"), "{last}");
    ok(centroid.do_step(0.0, 360.0));
}
