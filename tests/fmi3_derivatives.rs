//! `fmi3GetDirectionalDerivative` on the array variables: the exact derivative of the eight
//! tensions along each external-force component equals the central difference taken through
//! `fmi3SetFloat64`/`fmi3GetFloat64` (direct feedthrough) at several points of the day; wrong
//! element counts and the SPEC §11 margins are refused with a message and leave the instance
//! unchanged.

mod fmi3_support;

use fmi3_support::*;
use omega_cable::fmi::abi::fmi3;
use omega_cable::fmi::cable::CableFmu;
use omega_cable::fmi::tables::Fmu;

fn vr(name: &str) -> (u32, usize) {
    let v = CableFmu::table3().by_name(name).unwrap();
    (v.vr, v.len())
}

fn derivative(
    f: &Fmu3,
    unknowns: &[u32],
    knowns: &[u32],
    seed: &[f64],
    n: usize,
) -> (i32, Vec<f64>) {
    let mut out = vec![f64::NAN; n];
    // SAFETY: live instance, arrays of the given lengths.
    let s = unsafe {
        fmi3::fmi3GetDirectionalDerivative(
            f.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            seed.len(),
            out.as_mut_ptr(),
            n,
        )
    } as i32;
    (s, out)
}

#[test]
fn tension_derivatives_equal_central_differences_through_the_arrays() {
    let f = Fmu3::initialized("derivatives");
    let (tension, n) = vr("cable.tension");
    let (force, _) = vr("externalForce");
    assert_eq!(n, 8);
    let mut t = 0.0;
    let mut checked = 0;
    for _ in 0..6 {
        let (s, _, _) = f.do_step(t, 3600.0);
        assert_eq!(s, 0);
        t += 3600.0;
        for k in 0..3 {
            let mut seed = [0.0; 3];
            seed[k] = 1.0;
            let (s, exact) = derivative(&f, &[tension], &[force], &seed, 8);
            assert_eq!(s, 0, "{:?}", f.messages());
            let h = 1e-3;
            let mut x = [0.0; 3];
            x[k] = h;
            assert_eq!(f.set_f64(&[force], &x), 0);
            let (_, plus) = f.get_f64(&[tension], 8);
            x[k] = -h;
            assert_eq!(f.set_f64(&[force], &x), 0);
            let (_, minus) = f.get_f64(&[tension], 8);
            assert_eq!(f.set_f64(&[force], &[0.0; 3]), 0);
            for j in 0..8 {
                let fd = (plus[j] - minus[j]) / (2.0 * h);
                let scale = exact[j].abs().max(fd.abs()).max(1e-3);
                assert!(
                    (exact[j] - fd).abs() <= 1e-6 * scale,
                    "t = {t}, dF{}/dFext{}: exact {} vs central {fd}",
                    j + 1,
                    k + 1,
                    exact[j]
                );
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 6 * 3 * 8);
}

#[test]
fn wrong_counts_and_margins_are_refused_and_leave_the_instance_unchanged() {
    let f = Fmu3::initialized("derivative-misuse");
    let (s, _, _) = f.do_step(0.0, 360.0);
    assert_eq!(s, 0);
    let (tension, _) = vr("cable.tension");
    let (force, _) = vr("externalForce");
    let (margin, _) = vr("capacityMargin");
    let before = f.snapshot();
    let cases: [(&[u32], &[f64], usize, &str); 3] = [
        (&[tension], &[1.0], 8, "expected nSeed = 3"),
        (&[tension], &[1.0, 0.0, 0.0], 7, "expected nSensitivity = 8"),
        (
            &[margin],
            &[1.0, 0.0, 0.0],
            1,
            "no derivative of capacityMargin",
        ),
    ];
    for (unknowns, seed, n, needle) in cases {
        let (s, _) = derivative(&f, unknowns, &[force], seed, n);
        assert_eq!(s, 3, "{needle}");
        let msg = f.last_message();
        assert!(
            msg.starts_with("fmi3GetDirectionalDerivative: ") && msg.contains(needle),
            "{msg}"
        );
    }
    assert_eq!(f.snapshot(), before);
}
