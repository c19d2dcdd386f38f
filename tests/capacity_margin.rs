//! The capacity margin (SPEC §11, `model::capacity`) against brute-force references that share
//! no code with it (`tests/capacity_support`: cofactor normals, 2^m corner enumeration, one
//! Clarabel LP per direction), on seeded random problems, other cable counts, degenerate
//! layouts and the OMEGA day; its agreement with the allocator's feasibility; bad input.

use omega_test_support::capacity_support;
use omega_test_support::tension_support;

use capacity_support::*;
use nalgebra::{DMatrix, SMatrix, SVector, Vector3};
use omega_cable::model::capacity::{CapacityError, WrenchNorm, WrenchZonotope, capacity_margin};
use omega_cable::model::tension::{ExactAllocator, TensionAllocator, TensionBounds};
use omega_cable::model::{Model, Parameters, Wrench};
use tension_support::*;

/// Relative agreement required with the references: 1e-6 of |s_ref|, with an absolute floor of
/// 1e-9 × F_max (N) for margins near zero.
fn close(s: f64, s_ref: f64, fmax: f64) -> bool {
    (s - s_ref).abs() <= 1e-6 * s_ref.abs() + 1e-9 * fmax
}

/// A wrench inside (W = J F0, F0 in the box), near the boundary, or outside.
fn random_wrench<const M: usize>(
    rng: &mut Rng,
    j: &SMatrix<f64, 6, M>,
    b: &TensionBounds,
    kind: usize,
) -> Wrench {
    match kind % 3 {
        0 => feasible_wrench(rng, j, b, 0.0),
        1 => feasible_wrench(rng, j, b, 1.0),
        _ => feasible_wrench(rng, j, b, 0.5) * rng.range(1.0, 3.0),
    }
}

fn random_problems<const M: usize>(seed: u64, count: usize) -> (f64, usize, usize) {
    let mut rng = Rng::new(seed);
    let mut worst: f64 = 0.0;
    let (mut inside, mut outside) = (0, 0);
    for case in 0..count {
        let j = random_structure::<M>(&mut rng);
        let b = random_bounds(&mut rng);
        let ell = [1.0, 0.5, rng.range(0.1, 3.0)][case % 3];
        let w = random_wrench(&mut rng, &j, &b, case);
        let z = WrenchZonotope::new(&j, b.min, b.max, WrenchNorm::new(ell).unwrap()).unwrap();
        let m = z.margin(&w).unwrap();
        let s_ref = corner_margin(&j, &w, b.min, b.max, ell);
        assert!(
            close(m.value, s_ref, b.max),
            "M={M} case {case}: margin {} vs brute force {s_ref}",
            m.value
        );
        worst = worst.max((m.value - s_ref).abs() / s_ref.abs().max(1e-300));
        assert_eq!(m.rank, 6);
        assert_eq!(m.facets + m.degenerate_subsets, binom(M, 5));
        if m.value >= 0.0 {
            inside += 1;
        } else {
            outside += 1;
        }
        // The limiting facet: ŵ + s n lies on its hyperplane (support value by corners).
        let f = m.limiting.expect("a facet");
        let n = nalgebra::Vector6::from_column_slice(&f.normal);
        assert!((n.norm() - 1.0).abs() < 1e-12);
        let js = scaled(&j, ell);
        let h = corners(&js, b.min, b.max)
            .iter()
            .map(|c| n.dot(c))
            .fold(f64::NEG_INFINITY, f64::max);
        let on = scaled_wrench(&w, ell) + n * m.value;
        assert!(
            (h - n.dot(&on)).abs() <= 1e-9 * b.max * js.norm(),
            "case {case}"
        );
    }
    (worst, inside, outside)
}

fn binom(n: usize, k: usize) -> usize {
    (0..k).fold(1, |c, i| c * (n - i) / (i + 1))
}

#[test]
fn eight_cables_match_the_corner_brute_force_on_1000_problems() {
    let (worst, inside, outside) = random_problems::<8>(0xCA9A, 1000);
    println!("M=8: worst relative error {worst:e}, {inside} inside, {outside} outside");
    assert!(inside > 300 && outside > 200, "{inside} / {outside}");
}

#[test]
fn other_cable_counts_match_the_corner_brute_force() {
    random_problems::<6>(6, 200);
    random_problems::<7>(7, 200);
    random_problems::<9>(9, 100);
    random_problems::<10>(10, 40);
}

#[test]
fn one_lp_per_direction_reference_agrees() {
    let mut rng = Rng::new(0x19);
    for case in 0..30 {
        let j = random_structure::<8>(&mut rng);
        let b = random_bounds(&mut rng);
        let w = random_wrench(&mut rng, &j, &b, case);
        let s = capacity_margin(&j, &w, b.min, b.max, 1.0).unwrap().value;
        let s_lp = lp_margin(&j, &w, b.min, b.max, 1.0);
        // Clarabel's LP optimum is accurate to its tolerances (1e-11 relative gap).
        assert!(
            (s - s_lp).abs() <= 1e-6 * s_lp.abs() + 1e-7 * b.max,
            "case {case}: {s} vs LP {s_lp}"
        );
    }
}

#[test]
fn directional_margin_matches_the_lp() {
    let mut rng = Rng::new(0xD1);
    let mut checked = 0;
    for case in 0..150 {
        let j = random_structure::<8>(&mut rng);
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, 0.0);
        let d = rng.vec3(1.0);
        let z = WrenchZonotope::new(&j, b.min, b.max, WrenchNorm::new(1.0).unwrap()).unwrap();
        let dm = z.directional_margin(&w, &d).unwrap();
        assert!(dm.wrench_available, "case {case}");
        let lp = lp_directional(&j, &w, &d, b.min, b.max, 1.0).expect("W inside: LP feasible");
        assert!(
            (dm.sigma - lp).abs() <= 1e-6 * lp.abs() + 1e-7 * b.max,
            "case {case}: σ = {} vs LP {lp}",
            dm.sigma
        );
        // And the exact allocator carries W + σ(1 − 1e-6) d but not W + σ(1 + 1e-3) d + 1e-6 N.
        let dn = d.normalize();
        let push = |s: f64| w + Wrench::new(s * dn[0], s * dn[1], s * dn[2], 0.0, 0.0, 0.0);
        let mut alloc = ExactAllocator::default();
        let ok = push(dm.sigma * (1.0 - 1e-6));
        assert!(
            alloc.allocate(&j, &ok, &b).is_feasible(&j, &ok),
            "case {case}"
        );
        let bad = push(dm.sigma * (1.0 + 1e-3) + 1e-6);
        assert!(
            !alloc.allocate(&j, &bad, &b).is_feasible(&j, &bad),
            "case {case}"
        );
        checked += 1;
    }
    assert_eq!(checked, 150);
}

#[test]
fn margin_sign_agrees_with_the_allocator() {
    // s ≥ 0 ⇒ feasible; s < −τ ⇒ infeasible; feasible ⇒ s ≥ −τ (τ = the equality rule's
    // tolerance in the scaled norm, `CapacityMargin::tolerance`).
    let mut rng = Rng::new(0xA6);
    let mut alloc = ExactAllocator::default();
    let (mut yes, mut no) = (0, 0);
    for case in 0..1500 {
        let j = random_structure::<8>(&mut rng);
        let b = random_bounds(&mut rng);
        let w = random_wrench(&mut rng, &j, &b, case);
        let m = capacity_margin(&j, &w, b.min, b.max, 1.0).unwrap();
        let feasible = alloc.allocate(&j, &w, &b).is_feasible(&j, &w);
        if m.value >= 0.0 {
            assert!(feasible, "case {case}: s = {} but infeasible", m.value);
        }
        if m.value < -m.tolerance {
            assert!(!feasible, "case {case}: s = {} < −τ but feasible", m.value);
        }
        assert_eq!(
            m.is_available(),
            feasible,
            "case {case}: s = {}, τ = {}",
            m.value,
            m.tolerance
        );
        if feasible { yes += 1 } else { no += 1 }
    }
    assert!(yes > 400 && no > 400, "{yes} / {no}");
}

#[test]
fn symmetric_bounds_give_the_same_margin_for_minus_w() {
    let mut rng = Rng::new(0x5E);
    for case in 0..300 {
        let j = random_structure::<8>(&mut rng);
        let a = rng.range(10.0, 1000.0);
        let w = Wrench::from_fn(|_, _| rng.range(-1.0, 1.0) * a);
        let p = capacity_margin(&j, &w, -a, a, 1.0).unwrap().value;
        let m = capacity_margin(&j, &(-w), -a, a, 1.0).unwrap().value;
        assert!(
            (p - m).abs() <= 1e-12 * a * j.norm(),
            "case {case}: {p} vs {m}"
        );
        // General bounds: Z is symmetric about ĉ = J F_mid 1, so W ↦ 2ĉ − W keeps the margin.
        let b = random_bounds(&mut rng);
        let c = j * SVector::<f64, 8>::repeat(0.5 * (b.min + b.max));
        let p = capacity_margin(&j, &w, b.min, b.max, 1.0).unwrap().value;
        let m = capacity_margin(&j, &(2.0 * c - w), b.min, b.max, 1.0)
            .unwrap()
            .value;
        assert!(
            (p - m).abs() <= 1e-12 * b.max * j.norm(),
            "case {case}: {p} vs {m}"
        );
    }
}

#[test]
fn parallel_cables_and_zero_columns_never_nan() {
    let mut rng = Rng::new(0x9A);
    for case in 0..200 {
        let mut j = random_structure::<8>(&mut rng);
        match case % 3 {
            0 => {
                // Two pairs of parallel cables (same column): rank stays 6.
                let c = j.column(0).into_owned();
                j.set_column(5, &c);
                let c = j.column(1).into_owned() * 0.5;
                j.set_column(6, &c);
            }
            1 => j.set_column(7, &SVector::<f64, 6>::zeros()),
            _ => {
                let c = j.column(2).into_owned() * -1.0; // antiparallel
                j.set_column(4, &c);
            }
        }
        let b = random_bounds(&mut rng);
        let w = random_wrench(&mut rng, &j, &b, case);
        let m = capacity_margin(&j, &w, b.min, b.max, 1.0).unwrap();
        assert!(m.value.is_finite() && m.tolerance.is_finite());
        assert!(m.degenerate_subsets > 0, "case {case}");
        let s_ref = corner_margin(&j, &w, b.min, b.max, 1.0);
        assert!(
            close(m.value, s_ref, b.max),
            "case {case}: {} vs {s_ref}",
            m.value
        );
    }
}

#[test]
fn rank_deficient_structure_is_a_flat_zonotope() {
    // Equal moment rows 5 and 6: rank 5. A wrench in the range and inside has margin 0 (no
    // interior), one off the range has −|P_⊥ ŵ|.
    let mut rng = Rng::new(0xF1A7);
    for case in 0..100 {
        let mut j = random_structure::<8>(&mut rng);
        for c in 0..8 {
            j[(5, c)] = j[(4, c)];
        }
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, 0.0);
        let m = capacity_margin(&j, &w, b.min, b.max, 1.0).unwrap();
        assert_eq!(m.rank, 5);
        assert!(
            m.value <= 0.0 && m.value >= -m.tolerance,
            "case {case}: {m:?}"
        );
        assert!(m.is_available());
        let mut off = w;
        let gap = rng.range(0.1, 10.0);
        off[5] += gap; // T_z ≠ T_y: off the range by gap/√2 (scaled, ℓ = 1)
        let m = capacity_margin(&j, &off, b.min, b.max, 1.0).unwrap();
        assert!(
            (m.off_range - gap / 2f64.sqrt()).abs() <= 1e-9 * gap,
            "case {case}: {}",
            m.off_range
        );
        assert!(m.value <= -m.off_range * (1.0 - 1e-12) && !m.is_available());
        let e = ExactAllocator::default().allocate(&j, &off, &b);
        assert!(!e.is_feasible(&j, &off));
    }
}

/// Brute force in the 5-D range of a structure whose rows 4 and 5 are equal (ℓ = 1): range
/// coordinates `(x0, x1, x2, x3, (x4 + x5)/√2)`, normals of every 4-subset by 5-D cofactors,
/// support values by the 2^8 corners. Returns the in-range margin of `w` and its directional
/// margin along the force direction `d` (unit; `None` when `w` is outside).
fn flat_brute_force(
    j: &SMatrix<f64, 6, 8>,
    w: &Wrench,
    b: &TensionBounds,
    d: &Vector3<f64>,
) -> (f64, Option<f64>) {
    let coords =
        |x: &[f64]| nalgebra::Vector5::new(x[0], x[1], x[2], x[3], (x[4] + x[5]) / 2f64.sqrt());
    let cols: Vec<_> = (0..8).map(|c| coords(j.column(c).as_slice())).collect();
    let corners: Vec<_> = (0..256usize)
        .map(|mask| {
            (0..8).fold(nalgebra::Vector5::zeros(), |acc, c| {
                acc + cols[c] * if mask >> c & 1 == 1 { b.max } else { b.min }
            })
        })
        .collect();
    let wh = coords(w.as_slice());
    let dh = coords(&[d[0], d[1], d[2], 0.0, 0.0, 0.0]);
    let (mut s, mut sigma) = (f64::INFINITY, f64::INFINITY);
    for a in 0..8 {
        for bb in a + 1..8 {
            for c in bb + 1..8 {
                for e in c + 1..8 {
                    let subset = [a, bb, c, e];
                    let mut n = nalgebra::Vector5::zeros();
                    for k in 0..5 {
                        let minor = DMatrix::from_fn(4, 4, |r, q| {
                            cols[subset[q]][if r < k { r } else { r + 1 }]
                        });
                        n[k] = if k % 2 == 0 { 1.0 } else { -1.0 } * minor.determinant();
                    }
                    let vol: f64 = subset.iter().map(|&q| cols[q].norm()).product();
                    if n.norm() <= 1e-10 * vol {
                        continue;
                    }
                    for u in [n.normalize(), -n.normalize()] {
                        let h = corners
                            .iter()
                            .map(|x| u.dot(x))
                            .fold(f64::NEG_INFINITY, f64::max);
                        s = s.min(h - u.dot(&wh));
                        if u.dot(&dh) > 0.0 {
                            sigma = sigma.min((h - u.dot(&wh)) / u.dot(&dh));
                        }
                    }
                }
            }
        }
    }
    (s, (s >= 0.0).then_some(sigma))
}

#[test]
fn flat_zonotope_margins_match_a_brute_force_in_its_range() {
    // Rank 5 (rows 4 and 5 equal), wrenches in the range inside and outside the flat Z: the
    // margin is min(s_in, 0) (s_in from the brute force in range coordinates) and the
    // directional margin along an in-range force direction is the brute force's.
    let mut rng = Rng::new(0xF1A8);
    let (mut outside, mut inside) = (0, 0);
    for case in 0..60 {
        let mut j = random_structure::<8>(&mut rng);
        for c in 0..8 {
            j[(5, c)] = j[(4, c)];
        }
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, 0.5) * [0.5, 1.0, 2.5][case % 3];
        let d = Vector3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        )
        .normalize();
        let z = WrenchZonotope::new(&j, b.min, b.max, WrenchNorm::new(1.0).unwrap()).unwrap();
        assert_eq!(z.rank(), 5);
        let (m, [dm]) = z.margins(&w, &[d]).unwrap();
        assert_eq!(m.facets + m.degenerate_subsets, 70);
        let (s_in, sigma) = flat_brute_force(&j, &w, &b, &d);
        assert!(
            close(m.value, s_in.min(0.0), b.max),
            "case {case}: margin {} vs brute force min(s_in, 0) = {}",
            m.value,
            s_in.min(0.0)
        );
        if let Some(sigma) = sigma {
            inside += 1;
            assert!(
                close(dm.sigma, sigma, b.max),
                "case {case}: directional {} vs brute force {sigma}",
                dm.sigma
            );
        } else {
            outside += 1;
        }
    }
    assert!(
        inside > 10 && outside > 10,
        "{inside} inside, {outside} outside"
    );
}

#[test]
fn bad_input_gives_typed_errors() {
    let mut rng = Rng::new(1);
    let j = random_structure::<8>(&mut rng);
    let norm = WrenchNorm::new(1.0).unwrap();
    assert_eq!(
        WrenchZonotope::new(&j, 10.0, 5.0, norm).err(),
        Some(CapacityError::InvertedBounds {
            min: 10.0,
            max: 5.0
        })
    );
    assert!(matches!(
        WrenchZonotope::new(&j, f64::NAN, 5.0, norm),
        Err(CapacityError::NonFiniteBounds { .. })
    ));
    let j5 = random_structure::<5>(&mut rng);
    assert_eq!(
        WrenchZonotope::new(&j5, 1.0, 5.0, norm).err(),
        Some(CapacityError::TooFewCables { cables: 5 })
    );
    let mut jn = j;
    jn[(3, 2)] = f64::INFINITY;
    assert!(matches!(
        WrenchZonotope::new(&jn, 1.0, 5.0, norm),
        Err(CapacityError::NonFiniteStructure {
            row: 3,
            column: 2,
            ..
        })
    ));
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            WrenchNorm::new(bad),
            Err(CapacityError::InvalidLength { .. })
        ));
    }
    let z = WrenchZonotope::new(&j, 1.0, 500.0, norm).unwrap();
    let mut w = Wrench::zeros();
    w[4] = f64::NAN;
    assert!(matches!(
        z.margin(&w),
        Err(CapacityError::NonFiniteWrench { index: 4, .. })
    ));
    assert!(matches!(
        z.directional_margin(&Wrench::zeros(), &Vector3::new(0.0, f64::NEG_INFINITY, 0.0)),
        Err(CapacityError::NonFiniteDirection { index: 1, .. })
    ));
    assert_eq!(
        z.directional_margin(&Wrench::zeros(), &Vector3::zeros())
            .err(),
        Some(CapacityError::ZeroDirection)
    );
    // Equal bounds: Z is the point ĉ; never NaN.
    let m = WrenchZonotope::new(&j, 3.0, 3.0, norm)
        .unwrap()
        .margin(&Wrench::zeros())
        .unwrap();
    assert!(m.value.is_finite() && m.value < 0.0);
}

const DAY: f64 = 86_400.0;
/// The four J_b singular instants of the paper's layout (SPEC §6), s.
const SINGULAR: [f64; 4] = [5609.18, 37590.82, 48809.18, 80790.82];

#[test]
fn omega_day_matches_the_brute_force_and_the_allocator() {
    let model = Model::new(Parameters::default()).unwrap();
    let b = model.tension_bounds();
    let r1 = model.parameters().concentrator_radius;
    let norm = WrenchNorm::new(r1).unwrap();
    let mut alloc = ExactAllocator::default();
    let mut worst = (f64::INFINITY, 0.0);
    for k in 0..=240 {
        let t = k as f64 * 360.0;
        for ext in [Wrench::zeros(), Wrench::new(2.0, -1.0, 0.5, 0.0, 0.0, 0.0)] {
            let m = model.mechanics(t, &ext);
            let (j, w) = (m.cables.structure, m.wrench);
            let z = WrenchZonotope::new(&j, b.min, b.max, norm).unwrap();
            let cm = z.margin(&w).unwrap();
            let s_ref = corner_margin(&j, &w, b.min, b.max, r1);
            assert!(
                close(cm.value, s_ref, b.max),
                "t = {t}: {} vs {s_ref}",
                cm.value
            );
            let feasible = alloc.allocate(&j, &w, &b).is_feasible(&j, &w);
            assert_eq!(cm.is_available(), feasible, "t = {t}: {cm:?}");
            if ext == Wrench::zeros() && cm.value < worst.0 {
                worst = (cm.value, t);
            }
        }
    }
    println!(
        "OMEGA day, W = 0, 360 s: min margin {:.6} N at t = {} s",
        worst.0, worst.1
    );
    assert!(worst.0 > 0.0, "the default day is feasible throughout");
    // Near the singular instants the margin collapses: W = 0 at the instants is on the
    // (flat) boundary, 1e-5 N along X_b is outside by about that much.
    for t in SINGULAR {
        let zero = model.mechanics(t, &Wrench::zeros());
        let z = WrenchZonotope::new(&zero.cables.structure, b.min, b.max, norm).unwrap();
        let m0 = z.margin(&zero.wrench).unwrap();
        let pushed = model.mechanics(t, &Wrench::new(-1e-5, 0.0, 0.0, 0.0, 0.0, 0.0));
        let m1 = z.margin(&pushed.wrench).unwrap();
        println!(
            "t = {t} s: rank {}, margin(W = 0) = {:e} N, margin(1e-5 N along X_b) = {:e} N (τ = {:e})",
            m0.rank, m0.value, m1.value, m1.tolerance
        );
        assert!(
            m0.is_available() && m0.value.abs() <= m0.tolerance,
            "t = {t}: {m0:?}"
        );
        assert!(!m1.is_available() && m1.value < -1e-6, "t = {t}: {m1:?}");
        let e = alloc.allocate(&pushed.cables.structure, &pushed.wrench, &b);
        assert!(!e.is_feasible(&pushed.cables.structure, &pushed.wrench));
    }
    let _ = DAY;
}

#[test]
fn omega_directional_margins_along_the_body_axes_and_the_sun() {
    let model = Model::new(Parameters::default()).unwrap();
    let b = model.tension_bounds();
    let r1 = model.parameters().concentrator_radius;
    let norm = WrenchNorm::new(r1).unwrap();
    for t in [0.0, 6.0 * 3600.0, 10.0 * 3600.0] {
        let m = model.mechanics(t, &Wrench::zeros());
        let (j, w) = (m.cables.structure, m.wrench);
        let z = WrenchZonotope::new(&j, b.min, b.max, norm).unwrap();
        let c = (DAY.recip() * 2.0 * std::f64::consts::PI * t).cos();
        let s = (DAY.recip() * 2.0 * std::f64::consts::PI * t).sin();
        let eps = 23.439_f64.to_radians();
        let sun = Vector3::new(s * eps.cos(), -eps.sin(), c * eps.cos()); // SPEC §10, λ_s = 90°
        let dirs = [Vector3::x(), Vector3::y(), Vector3::z(), -sun];
        let (_, dm) = z.margins(&w, &dirs).unwrap();
        for (d, m) in dirs.iter().zip(&dm) {
            let lp = lp_directional(&j, &w, d, b.min, b.max, r1).expect("LP");
            assert!(
                (m.sigma - lp).abs() <= 1e-6 * lp + 1e-6,
                "t = {t}, d = {d:?}: σ = {} vs LP {lp}",
                m.sigma
            );
        }
        println!(
            "t = {t} s: σ(+X_b) {:.3} N, σ(+Y_b) {:.3} N, σ(+Z_b) {:.3} N, σ(−ŝ) {:.3} N",
            dm[0].sigma, dm[1].sigma, dm[2].sigma, dm[3].sigma
        );
    }
    let _ = DMatrix::<f64>::zeros(1, 1);
}
