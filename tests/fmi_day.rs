//! One day through the C ABI at the DefaultExperiment step (360 s), checked against the
//! SPEC §8 reference figures (tolerances of SPEC §8). This proves the FMI layer maps every
//! output to the right model quantity (names, order α/β/γ, units, cable indices).

mod fmi_support;

use fmi_support::*;
use omega_cable::fmi::abi::Status;

#[test]
fn a_day_at_360_s_reproduces_the_spec_figures() {
    let f = Fmu::initialized("day");
    let deg = 180.0 / std::f64::consts::PI;
    let names: Vec<String> = (1..=8)
        .flat_map(|j| {
            [
                format!("cable[{j}].length"),
                format!("cable[{j}].lengthRate"),
                format!("cable[{j}].tension"),
            ]
        })
        .chain(
            [
                "concentrator.alpha",
                "concentrator.beta",
                "concentrator.gamma",
                "concentrator.alphaRate",
                "concentrator.betaRate",
                "concentrator.alphaAcc",
                "pv.alphaRate",
                "pv.betaRate",
                "pv.gammaRate",
                "pv.gamma",
            ]
            .map(String::from),
        )
        .collect();
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let idx = |n: &str| names.iter().position(|m| m == n).unwrap();
    let mut rows = Vec::new();
    let mut t = 0.0;
    for k in 0..=240 {
        let (s, v) = f.get_reals(&vrs);
        assert_eq!(s, Status::Ok);
        rows.push(v);
        if k < 240 {
            assert_eq!(f.do_step(t, 360.0), Status::Ok, "{:?}", f.sink.messages());
            t += 360.0;
        }
    }
    let col = |n: &str| rows.iter().map(|r| r[idx(n)]).collect::<Vec<f64>>();
    let max_abs = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let max = |v: &[f64]| v.iter().cloned().fold(f64::MIN, f64::max);
    let min = |v: &[f64]| v.iter().cloned().fold(f64::MAX, f64::min);

    let near = |what: &str, got: f64, want: f64, tol: f64| {
        assert!(
            (got - want).abs() <= tol,
            "{what}: expected {want} ± {tol} but was {got}"
        );
    };
    near(
        "alpha1 amplitude (deg)",
        max_abs(&col("concentrator.alpha")) * deg,
        23.4333,
        0.01,
    );
    near(
        "gamma1 amplitude (deg)",
        max_abs(&col("concentrator.gamma")) * deg,
        23.4333,
        0.01,
    );
    near(
        "beta1 amplitude (deg)",
        max_abs(&col("concentrator.beta")) * deg,
        2.3635,
        0.01,
    );
    near(
        "max |alpha1'| (deg/h)",
        max_abs(&col("concentrator.alphaRate")) * deg * 3600.0,
        5.9652,
        0.01,
    );
    near(
        "max |beta1'| (deg/h)",
        max_abs(&col("concentrator.betaRate")) * deg * 3600.0,
        1.2371,
        0.01,
    );
    near(
        "max |alpha1''| (deg/h2)",
        max_abs(&col("concentrator.alphaAcc")) * deg * 3600.0 * 3600.0,
        1.6905,
        0.01,
    );
    near(
        "PV max |alpha2'| (deg/h)",
        max_abs(&col("pv.alphaRate")) * deg * 3600.0,
        6.5014,
        0.01,
    );
    near(
        "PV max |beta2'| (deg/h)",
        max_abs(&col("pv.betaRate")) * deg * 3600.0,
        5.9652,
        0.01,
    );
    let g2 = col("pv.gammaRate");
    near(
        "PV min gamma2' (deg/h)",
        min(&g2) * deg * 3600.0,
        13.7629,
        0.01,
    );
    near(
        "PV max gamma2' (deg/h)",
        max(&g2) * deg * 3600.0,
        16.3484,
        0.01,
    );
    near(
        "PV gamma2 unwrapped at 24 h (deg)",
        col("pv.gamma")[240] * deg,
        360.0,
        0.01,
    );

    let mut lengths = Vec::new();
    let mut tensions = Vec::new();
    let mut rates = Vec::new();
    for j in 1..=8 {
        lengths.extend(col(&format!("cable[{j}].length")));
        tensions.extend(col(&format!("cable[{j}].tension")));
        rates.extend(col(&format!("cable[{j}].lengthRate")));
        if j <= 4 {
            // point-reflected down cables behave the same (SPEC §3)
            for q in ["length", "tension"] {
                let a = col(&format!("cable[{j}].{q}"));
                let b = col(&format!("cable[{}].{q}", j + 4));
                for (x, y) in a.iter().zip(&b) {
                    assert!(
                        (x - y).abs() < 1e-6 * x.abs().max(1.0),
                        "cable {j} vs {} {q}",
                        j + 4
                    );
                }
            }
        }
    }
    near("max cable length (m)", max(&lengths), 1339.02, 0.1);
    near("min cable length (m)", min(&lengths), 1049.93, 0.1);
    near("max |L'| (m/h)", max_abs(&rates) * 3600.0, 42.51, 0.05);
    near("min tension (N)", min(&tensions), 16.37, 0.05);
    near("max tension (N)", max(&tensions), 289.30, 0.05);

    near(
        "maxTensionStep (N)",
        f.get_real("maxTensionStep"),
        5.25,
        0.05,
    );
    near(
        "maxTensionSecondDifference (N)",
        f.get_real("maxTensionSecondDifference"),
        0.214,
        0.05,
    );
    assert!(
        !f.get_boolean("tensionContinuous"),
        "no layout meets delta1 = 2 N (SPEC §7)"
    );
    assert!(f.get_boolean("tensionFeasible"));
    let per_cable_max: f64 = (1..=8)
        .map(|j| max(&col(&format!("cable[{j}].length"))))
        .sum();
    near(
        "reservedCableLength (m)",
        f.get_real("reservedCableLength"),
        per_cable_max,
        1e-9,
    );
    // uniform gravity: W == 0 to round-off (SPEC §5)
    for k in 1..=3 {
        assert!(f.get_real(&format!("wrench.force[{k}]")).abs() < 1e-3);
    }
}
