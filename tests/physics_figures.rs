//! SPEC §8: every reference figure of the default layout (φ = 50°, θ = λ = 60°, 360 s steps,
//! uniform gravity, F_min = 1 N) reproduced within the test tolerance of
//! `reference/spec8.toml` (one unit in SPEC's last printed digit). Measured here directly on
//! the model's samples, independently of `analysis::DayFigures`. "Exact" attitude figures use
//! the analytic derivatives, both on the 360 s samples and on a 10 s grid (the continuous
//! extremum: the 10 s grid is within 1e-7 of it); the "forward difference" ones difference the
//! 360 s samples of the angles themselves.

use omega_cable::analysis::{FigureId, spec8};
use omega_cable::model::{EulerMotion, Model, Parameters, Sample};

const DEG: f64 = 180.0 / std::f64::consts::PI;
const STEP: f64 = 360.0;
/// rad/s → °/h.
const DEG_PER_H: f64 = DEG * 3600.0;
/// rad/s² → °/h².
const DEG_PER_H2: f64 = DEG * 3600.0 * 3600.0;

fn day() -> Vec<Sample> {
    let mut model = Model::new(Parameters::default()).expect("default parameters are valid");
    model.run(0.0, 86400.0, STEP).collect()
}

/// (concentrator, PV) Euler motion every 10 s over the day.
fn fine_attitude() -> Vec<(EulerMotion, EulerMotion)> {
    let model = Model::new(Parameters::default()).expect("default parameters are valid");
    (0..=8640)
        .map(|k| {
            let a = model.attitude_model().evaluate(k as f64 * 10.0);
            (a.concentrator, a.pv)
        })
        .collect()
}

fn max_abs(values: impl Iterator<Item = f64>) -> f64 {
    values.fold(0.0, |m, v| m.max(v.abs()))
}

fn min_max(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    })
}

/// `measured` against the exact value of figure `id` in reference/spec8.toml.
#[track_caller]
fn check(id: FigureId, measured: f64) {
    let r = spec8().get(id);
    println!(
        "{:<40} measured {measured:>12.6}  SPEC {:>10}  |Δ| {:.1e} (±{})",
        r.label(),
        r.format(r.exact),
        (measured - r.exact).abs(),
        r.tolerance
    );
    r.check(measured).unwrap_or_else(|e| panic!("{e}"));
}

/// `measured` against the 360 s forward-difference value of figure `id`.
#[track_caller]
fn check_fd(id: FigureId, measured: f64) {
    let r = spec8().get(id);
    let fd = r
        .forward_difference
        .expect("SPEC gives a forward difference");
    println!(
        "{:<40} measured {measured:>12.6}  SPEC {:>10}  |Δ| {:.1e} (±{}) fwd diff",
        r.label(),
        r.format(fd),
        (measured - fd).abs(),
        r.tolerance
    );
    r.check_forward_difference(measured)
        .unwrap_or_else(|e| panic!("{e}"));
}

/// Tolerance of the closed-form checks below, in the printed unit (° or °/h): measured
/// deviations are 0 and 4.4e-16 (rounding), so about 100× that.
const TIGHT: f64 = 5e-14;

/// `measured` against an independent closed form, to `tolerance`.
#[track_caller]
fn check_closed_form(what: &str, measured: f64, expected: f64, tolerance: f64) {
    println!(
        "{what:<40} measured {measured:>12.6}  closed form {expected:>12.6}  |Δ| {:.1e}",
        (measured - expected).abs()
    );
    assert!(
        (measured - expected).abs() <= tolerance,
        "{what}: expected {expected} ± {tolerance} but was {measured}"
    );
}

/// Max over the day of |x(t+Δt) − x(t)|/Δt, scaled.
fn forward_rate(samples: &[Sample], f: impl Fn(&Sample) -> f64, scale: f64) -> f64 {
    max_abs(
        samples
            .windows(2)
            .map(|w| (f(&w[1]) - f(&w[0])) / STEP * scale),
    )
}

/// Max over the day of |x(t+Δt) − 2x(t) + x(t−Δt)|/Δt², scaled.
fn forward_acceleration(samples: &[Sample], f: impl Fn(&Sample) -> f64, scale: f64) -> f64 {
    max_abs(
        samples
            .windows(3)
            .map(|w| (f(&w[2]) - 2.0 * f(&w[1]) + f(&w[0])) / (STEP * STEP) * scale),
    )
}

#[test]
fn concentrator_attitude_figures() {
    let s = day();
    assert_eq!(s.len(), 241);
    let alpha = |x: &Sample| x.concentrator.angles[0];
    let beta = |x: &Sample| x.concentrator.angles[1];
    let gamma = |x: &Sample| x.concentrator.angles[2];
    check(
        FigureId::ConcentratorAlphaAmplitude,
        max_abs(s.iter().map(alpha)) * DEG,
    );
    check(
        FigureId::ConcentratorGammaAmplitude,
        max_abs(s.iter().map(gamma)) * DEG,
    );
    let p = Parameters::default();
    let beta_amplitude = max_abs(s.iter().map(beta)) * DEG;
    check(FigureId::ConcentratorBetaAmplitude, beta_amplitude);
    check_closed_form(
        "alpha1 amplitude = obliquity (deg)",
        max_abs(s.iter().map(alpha)) * DEG,
        p.obliquity * DEG,
        TIGHT,
    );
    check_closed_form(
        "beta1 amplitude = asin((1-C)/2) (deg)",
        beta_amplitude,
        ((1.0 - p.obliquity.cos()) / 2.0).asin() * DEG,
        TIGHT,
    );
    // Periods and lag: alpha1(t) = gamma1(t − 6 h); period 24 h; beta1 period 12 h.
    // 6 h = 60 steps, 12 h = 120 steps.
    for k in 0..s.len() {
        let lagged = (k + 240 - 60) % 240;
        assert!(
            (alpha(&s[k]) - gamma(&s[lagged])).abs() < 1e-12,
            "alpha1 lag at step {k}"
        );
        let half_day = (k + 120) % 240;
        assert!(
            (beta(&s[k]) - beta(&s[half_day])).abs() < 1e-12,
            "beta1 period at step {k}"
        );
    }
    assert!((alpha(&s[0]) - alpha(&s[240])).abs() < 1e-12);
    let argmax_h = |f: &dyn Fn(&Sample) -> f64| {
        s.iter()
            .max_by(|a, b| f(a).total_cmp(&f(b)))
            .map(|x| x.time / 3600.0)
            .unwrap()
    };
    let lag = (argmax_h(&alpha) - argmax_h(&gamma)).rem_euclid(24.0);
    check(FigureId::Alpha1LagBehindGamma1, lag);
    // beta1 is not 6 h periodic (its period really is 12 h, not less).
    assert!((beta(&s[0]) - beta(&s[30])).abs() > 1e-3);

    // Exact figures on the 360 s samples and on the 10 s grid.
    let fine = fine_attitude();
    let rate_ids = [
        FigureId::ConcentratorMaxRateAlpha,
        FigureId::ConcentratorMaxRateBeta,
        FigureId::ConcentratorMaxRateGamma,
    ];
    let acc_ids = [
        FigureId::ConcentratorMaxAccAlpha,
        FigureId::ConcentratorMaxAccBeta,
        FigureId::ConcentratorMaxAccGamma,
    ];
    for i in 0..3 {
        check(
            rate_ids[i],
            max_abs(s.iter().map(|x| x.concentrator.rates[i])) * DEG_PER_H,
        );
        check(
            rate_ids[i],
            max_abs(fine.iter().map(|x| x.0.rates[i])) * DEG_PER_H,
        );
        check(
            acc_ids[i],
            max_abs(s.iter().map(|x| x.concentrator.accelerations[i])) * DEG_PER_H2,
        );
        check(
            acc_ids[i],
            max_abs(fine.iter().map(|x| x.0.accelerations[i])) * DEG_PER_H2,
        );
    }
    check_closed_form(
        "max |alpha1'| = omega_E S (deg/h)",
        max_abs(s.iter().map(|x| x.concentrator.rates[0])) * DEG_PER_H,
        p.orbit_rate * p.obliquity.sin() * DEG_PER_H,
        TIGHT,
    );

    let angle = [alpha, beta, gamma];
    for i in 0..3 {
        check_fd(rate_ids[i], forward_rate(&s, angle[i], DEG_PER_H));
        check_fd(acc_ids[i], forward_acceleration(&s, angle[i], DEG_PER_H2));
    }
}

#[test]
fn pv_attitude_figures() {
    let s = day();
    let fine = fine_attitude();
    let alpha = |x: &Sample| x.pv.angles[0];
    let beta = |x: &Sample| x.pv.angles[1];
    let gamma = |x: &Sample| x.pv.angles[2];
    // (figure, Euler angle index, rate or acceleration)
    let exact = [
        (FigureId::PvMaxRateAlpha, 0, false),
        (FigureId::PvMaxRateBeta, 1, false),
        (FigureId::PvMaxAccAlpha, 0, true),
        (FigureId::PvMaxAccBeta, 1, true),
        (FigureId::PvMaxAccGamma, 2, true),
    ];
    for (id, i, acceleration) in exact {
        let pick = |m: &EulerMotion| {
            if acceleration {
                m.accelerations[i] * DEG_PER_H2
            } else {
                m.rates[i] * DEG_PER_H
            }
        };
        check(id, max_abs(s.iter().map(|x| pick(&x.pv))));
        check(id, max_abs(fine.iter().map(|x| pick(&x.1))));
    }
    check_fd(FigureId::PvMaxRateAlpha, forward_rate(&s, alpha, DEG_PER_H));
    check_fd(FigureId::PvMaxRateBeta, forward_rate(&s, beta, DEG_PER_H));
    for (lo, hi) in [
        min_max(s.iter().map(|x| x.pv.rates[2] * DEG_PER_H)),
        min_max(fine.iter().map(|x| x.1.rates[2] * DEG_PER_H)),
    ] {
        check(FigureId::PvMinRateGamma, lo);
        check(FigureId::PvMaxRateGamma, hi);
    }
    // gamma2' has a 12 h period.
    for k in 0..240 {
        let a = s[k].pv.rates[2];
        let b = s[(k + 120) % 240].pv.rates[2];
        assert!((a - b).abs() < 1e-15, "gamma2' period at step {k}");
    }
    // gamma2 unwrapped: continuous, 0 → 2π over the day.
    assert!(gamma(&s[0]).abs() < 1e-12);
    check_closed_form("PV gamma2(24 h) (deg)", gamma(&s[240]) * DEG, 360.0, TIGHT);
    for w in s.windows(2) {
        let step = gamma(&w[1]) - gamma(&w[0]);
        assert!(
            step > 0.0 && step < 0.03,
            "gamma2 jumps by {step} rad at t = {}",
            w[1].time
        );
    }
}

#[test]
fn cable_length_figures() {
    let s = day();
    let (min, max) = min_max(s.iter().flat_map(|x| x.lengths));
    check(FigureId::MaxCableLength, max);
    check(FigureId::MinCableLength, min);
    let change = (0..8)
        .map(|j| {
            let (lo, hi) = min_max(s.iter().map(|x| x.lengths[j]));
            hi - lo
        })
        .fold(0.0, f64::max);
    check(FigureId::MaxLengthChange, change);
    let rate = max_abs(s.iter().flat_map(|x| x.length_rates)) * 3600.0;
    check(FigureId::MaxLengthRate, rate);
}

#[test]
fn tension_figures() {
    let s = day();
    let mut worst: f64 = 0.0;
    for x in &s {
        assert!(
            x.is_feasible(),
            "infeasible at t = {}: {:?}",
            x.time,
            x.status
        );
        let scale = x
            .wrench
            .norm()
            .max(x.tensions.iter().map(|f| f.abs()).sum::<f64>());
        worst = worst.max(x.residual / scale);
    }
    // SPEC §8 asks for |J_b F − W| < 1e-9 relative; measured 2.4e-13 of max(|W|, Σ|F_j|).
    println!("max relative residual {worst:.1e}");
    assert!(worst <= 2e-11, "|J F - W| up to {worst:e} relative");
    let (min, max) = min_max(s.iter().flat_map(|x| x.tensions));
    check(FigureId::MinTension, min);
    check(FigureId::MaxTension, max);
    let mut monitor = omega_cable::model::CriteriaMonitor::new();
    for x in &s {
        monitor.push_sample(x);
    }
    check(FigureId::MaxTensionStep, monitor.max_tension_step());
    check(
        FigureId::MaxTensionSecondDifference,
        monitor.max_tension_second_difference(),
    );
    // SPEC §7: no layout meets δ1 = 2 N; the default one does not either.
    assert!(!monitor.is_continuous(2.0, 2.0));
    let reserved: f64 = (0..8)
        .map(|j| min_max(s.iter().map(|x| x.lengths[j])).1)
        .sum();
    assert!((monitor.reserved_cable_length() - reserved).abs() < 1e-9);
}

/// Every figure of the data file is checked by a test above.
#[test]
fn every_reference_figure_has_a_check() {
    let source = include_str!("physics_figures.rs");
    for r in &spec8().figures {
        let name = format!("{:?}", r.id);
        assert!(
            source.matches(&format!("FigureId::{name}")).count() >= 1,
            "{name} is not checked here"
        );
    }
}
