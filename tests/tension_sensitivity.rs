//! Exact derivatives of the tension allocation and of every output (model layer,
//! `model::tension::sensitivity`, `model::tangent`) against central differences.
//!
//! - ≥ 1 000 seeded random 8-cable problems (random layouts, bounds, wrenches with and
//!   without active bounds), away from kinks (the active set is the same at ±h): ∂F/∂W and
//!   ∂F/∂F* equal central differences to 1e-6 relative;
//! - the OMEGA day (360 s points, elastic and thermal cables, an external wrench, gradient
//!   gravity): the directional derivative of every Real output along every input and the
//!   target equals the central difference of `Mechanism::step` to 1e-6 relative.

use omega_test_support::tension_support::*;

use omega_cable::model::table::OutputKind;
use omega_cable::model::tangent::Seed;
use omega_cable::model::tension::{
    ActiveBound, AllocationStatus, TensionBounds, solve_exact, tension_sensitivity,
};
use omega_cable::model::{
    CABLE_COUNT, CriteriaMonitor, GravityModel, INPUT_COUNT, Inputs, Mechanism, OUTPUTS,
    Parameters, Wrench,
};

fn solve(
    j: &nalgebra::SMatrix<f64, 6, 8>,
    w: &Wrench,
    b: &TensionBounds,
) -> omega_cable::model::tension::TensionSolution<8> {
    solve_exact(j, w, b).0
}

#[test]
fn allocation_derivatives_match_central_differences_on_random_problems() {
    let mut rng = Rng::new(0x5E75_2026);
    let (mut checked, mut with_active, mut kinks, mut not_diff) = (0, 0, 0, 0);
    let mut worst: f64 = 0.0;
    for case in 0..4000 {
        let j = random_structure::<8>(&mut rng);
        let b = random_bounds(&mut rng);
        let bias = [0.0, 0.5, 0.9][case % 3];
        let w = feasible_wrench(&mut rng, &j, &b, bias);
        let sol = solve(&j, &w, &b);
        let Ok(s) = tension_sensitivity(&j, &sol, &b) else {
            not_diff += 1;
            continue;
        };
        let h = 1e-6 * residual_scale(&j, &w, &b);
        let scale = s.wrench.abs().max().max(1e-300);
        let mut kink = false;
        let mut err: f64 = 0.0;
        for k in 0..6 {
            let mut dw = Wrench::zeros();
            dw[k] = h;
            let (p, m) = (solve(&j, &(w + dw), &b), solve(&j, &(w - dw), &b));
            if p.active != sol.active || m.active != sol.active {
                kink = true;
                break;
            }
            for c in 0..8 {
                let fd = (p.tensions[c] - m.tensions[c]) / (2.0 * h);
                err = err.max((fd - s.wrench[(c, k)]).abs() / scale);
            }
        }
        // ∂F/∂F*: move the target inside the box
        let ht = 1e-6 * (b.max - b.min);
        if !kink && b.target - ht > b.min && b.target + ht < b.max {
            let bp = TensionBounds {
                target: b.target + ht,
                ..b
            };
            let bm = TensionBounds {
                target: b.target - ht,
                ..b
            };
            let (p, m) = (solve(&j, &w, &bp), solve(&j, &w, &bm));
            if p.active != sol.active || m.active != sol.active {
                kink = true;
            } else {
                let tscale = s.target.iter().fold(1.0_f64, |a, x| a.max(x.abs()));
                for c in 0..8 {
                    let fd = (p.tensions[c] - m.tensions[c]) / (2.0 * ht);
                    err = err.max((fd - s.target[c]).abs() / tscale);
                }
            }
        }
        if kink {
            kinks += 1;
            continue;
        }
        assert!(
            err <= 1e-6,
            "case {case}: derivative off by {err:e} relative (active {:?})",
            sol.active
        );
        worst = worst.max(err);
        checked += 1;
        if sol.active.iter().any(|a| *a != ActiveBound::Free) {
            with_active += 1;
        }
    }
    println!(
        "{checked} problems checked ({with_active} with active bounds), {kinks} near kinks, \
         {not_diff} not differentiable; worst relative error {worst:e}"
    );
    assert!(checked >= 1000, "only {checked} problems away from kinks");
    assert!(with_active >= 300, "only {with_active} with active bounds");
}

#[test]
fn a_cable_on_a_bound_stays_there_and_kinks_are_one_sided() {
    // Find a problem with an active bound; along a direction that pushes the cable further
    // onto its bound the derivative is exact, and the derivative holds the cable there.
    let mut rng = Rng::new(0x0C1D_2026);
    for _ in 0..200 {
        let j = random_structure::<8>(&mut rng);
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, 0.9);
        let sol = solve(&j, &w, &b);
        let Ok(s) = tension_sensitivity(&j, &sol, &b) else {
            continue;
        };
        for c in 0..8 {
            if sol.active[c] != ActiveBound::Free {
                assert!((0..6).all(|k| s.wrench[(c, k)] == 0.0));
                assert_eq!(s.target[c], 0.0);
            }
        }
    }
    // Non-optimal allocations have no derivative.
    let j = random_structure::<8>(&mut rng);
    let b = TensionBounds {
        min: 1.0,
        target: 2.0,
        max: 3.0,
    };
    let far = Wrench::from_element(1e6);
    let sol = solve(&j, &far, &b);
    assert_eq!(sol.status, AllocationStatus::Infeasible);
    assert!(tension_sensitivity(&j, &sol, &b).is_err());
}

/// Every Real output component with a derivative: (name, read). The SPEC §11 margins have
/// none (NaN in the tangent record: checked here, refused by the FMU).
fn real_components() -> Vec<(String, &'static omega_cable::model::OutputSpec, usize)> {
    let mut v = Vec::new();
    for spec in OUTPUTS.iter() {
        if spec.kind != OutputKind::Real {
            continue;
        }
        if spec.fmi_name.contains("Margin") {
            continue;
        }
        for k in 0..spec.len() {
            v.push((spec.fmi_component_name(k), spec, k));
        }
    }
    v
}

#[test]
fn every_output_derivative_matches_central_differences_over_the_omega_day() {
    let p = Parameters {
        gravity: GravityModel::Gradient,
        cable_stiffness: 2e6,
        thermal_expansion: 2e-5,
        ..Parameters::default()
    };
    let mut mech = Mechanism::new(&p).unwrap();
    let components = real_components();
    let mut monitor = CriteriaMonitor::new();
    let (mut checked, mut skipped) = (0usize, 0usize);
    let mut worst: f64 = 0.0;
    let mut worst_at = String::new();
    for (step, t) in omega_cable::model::time_grid(0.0, 86400.0, 360.0).enumerate() {
        let mut x = [0.0; INPUT_COUNT];
        // a small external wrench and cable temperatures varying over the day
        x[1] = 0.02 * (t / 7200.0).sin();
        x[2] = 0.01;
        x[5] = 0.5 * (t / 5000.0).cos();
        for c in 0..CABLE_COUNT {
            x[6 + c] = 280.0 + 20.0 * ((t / 10000.0) + c as f64).sin();
        }
        let inputs = Inputs::from_vector(&x);
        let before = monitor.clone();
        let lin = mech.linearize(&p, t, &inputs);
        let (_, sample) = mech.step(&p, t, &inputs, &mut monitor);
        let Ok(lin) = lin else {
            skipped += 1;
            continue;
        };
        assert_eq!(lin.sample.tensions, sample.tensions, "t = {t}");
        // directions: each input, and the target
        for dir in 0..=INPUT_COUNT {
            // torques act through ~1500 m lever arms: a larger step for the same tension change
            let h = match dir {
                0..3 => 1e-4,
                3..6 => 1e-1,
                _ => 1e-3,
            };
            let mut seed = Seed::default();
            let mut pp = p;
            let mut pm = p;
            let (mut xp, mut xm) = (x, x);
            if dir < INPUT_COUNT {
                seed.inputs[dir] = 1.0;
                xp[dir] += h;
                xm[dir] -= h;
            } else {
                seed.tension_target = 1.0;
                pp.tension_target += h;
                pm.tension_target -= h;
            }
            let tangent = lin.tangent(&p, &inputs, &before, &seed);
            assert!(
                tangent.margins.capacity.is_nan() && tangent.min_margins.solar_pressure.is_nan(),
                "margins have no derivative: marked NaN"
            );
            let (mut mp, mut mm) = (before.clone(), before.clone());
            let (rp, sp) = mech.step(&pp, t, &Inputs::from_vector(&xp), &mut mp);
            let (rm, sm) = mech.step(&pm, t, &Inputs::from_vector(&xm), &mut mm);
            let mut m0 = before.clone();
            let (r0, _) = mech.step(&p, t, &inputs, &mut m0);
            let active = |s: &omega_cable::model::Sample| {
                s.tensions.map(|f| f <= p.tension_min || f >= p.tension_max)
            };
            if active(&sp) != active(&sample) || active(&sm) != active(&sample) {
                skipped += 1;
                continue;
            }
            for (name, spec, k) in &components {
                let (yp, ym) = (spec.read(&rp, *k), spec.read(&rm, *k));
                let fd = (yp - ym) / (2.0 * h);
                let an = spec.read(&tangent, *k);
                if name == "tensionResidual" {
                    // 0 on the branch (J_b F = W holds); the difference quotient is round-off
                    assert_eq!(an, 0.0);
                    assert!(
                        yp.max(ym) <= 1e-9 * p.tension_max,
                        "t = {t}: residual {yp:e}"
                    );
                    continue;
                }
                // round-off of the difference quotient (winch power and energy totals cancel
                // terms of the size of the drawn power)
                let y0 = spec.read(&r0, *k);
                let terms = if name.starts_with("winch") {
                    2.0 * r0.winch_power_drawn.max(r0.winch_energy_drawn / 360.0) * 360.0
                } else if name.contains("ension") {
                    // the allocation's round-off is relative to the tension bounds
                    p.tension_max
                } else {
                    0.0
                };
                let floor = 1e-13 * yp.abs().max(ym.abs()).max(terms).max(1.0) / h;
                // a kink of a running maximum (another cable or an earlier point takes over)
                let (fwd, bwd) = ((yp - y0) / h, (y0 - ym) / h);
                if (fwd - bwd).abs() > 1e-3 * fwd.abs().max(bwd.abs()) + 2.0 * floor {
                    skipped += 1;
                    continue;
                }
                let err = (fd - an).abs();
                let tol = 1e-6 * fd.abs().max(an.abs()) + floor;
                assert!(
                    err <= tol,
                    "t = {t} (step {step}), d {name} / d input {dir}: exact {an:e}, central \
                     difference {fd:e}"
                );
                if fd.abs().max(an.abs()) > 1e3 * floor && err / fd.abs().max(an.abs()) > worst {
                    worst = err / fd.abs().max(an.abs());
                    worst_at = format!("t = {t}, d {name} / d {dir}: {an:e} vs {fd:e}");
                }
                checked += 1;
            }
        }
    }
    println!(
        "{checked} derivatives checked over the day, {skipped} skipped (kinks); worst relative (above round-off) {worst:e} at {worst_at}"
    );
    assert!(checked > 100_000, "only {checked} checked");
}

/// Only the minimum-variance allocators are differentiated.
#[test]
fn other_strategies_are_not_differentiated() {
    use omega_cable::model::AllocatorKind;
    for (kind, ok) in [
        (AllocatorKind::Exact, true),
        (AllocatorKind::Clarabel, true),
        (AllocatorKind::MinNorm, false),
        (AllocatorKind::Centroid, false),
        (AllocatorKind::RateLimited, false),
    ] {
        let p = Parameters {
            allocator: kind,
            ..Parameters::default()
        };
        let mech = Mechanism::new(&p).unwrap();
        let inputs = Inputs::at_reference(&p, Wrench::zeros());
        let r = mech.linearize(&p, 3600.0, &inputs);
        assert_eq!(r.is_ok(), ok, "{kind:?}");
        if !ok {
            assert!(r.unwrap_err().to_string().contains("minimum-variance"));
        }
    }
}
