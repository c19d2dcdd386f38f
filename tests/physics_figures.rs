//! SPEC §8: every reference figure of the default layout (φ = 50°, θ = λ = 60°, 360 s steps,
//! uniform gravity, F_min = 1 N) reproduced within the SPEC tolerance: ±0.01 in the printed
//! unit for Sec. 3 (attitude), ±0.1 m and ±0.05 m/h for Sec. 4.1 (cables), ±0.05 N for the
//! tension figures. "Exact" figures use the analytic derivatives sampled every 360 s; the
//! "forward difference" ones difference the 360 s samples of the angles themselves.

use omega_cable::model::{Model, Parameters, Sample};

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

fn max_abs(values: impl Iterator<Item = f64>) -> f64 {
    values.fold(0.0, |m, v| m.max(v.abs()))
}

#[track_caller]
fn check(what: &str, measured: f64, expected: f64, tolerance: f64) {
    println!("{what:<40} measured {measured:>12.5}  SPEC {expected:>10.4}  (±{tolerance})");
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
        "alpha1 amplitude (deg)",
        max_abs(s.iter().map(alpha)) * DEG,
        23.4333,
        0.01,
    );
    check(
        "gamma1 amplitude (deg)",
        max_abs(s.iter().map(gamma)) * DEG,
        23.4333,
        0.01,
    );
    let c = Parameters::default().obliquity.cos();
    let beta_amplitude = max_abs(s.iter().map(beta)) * DEG;
    check("beta1 amplitude (deg)", beta_amplitude, 2.3635, 0.01);
    check(
        "beta1 amplitude = asin((1-C)/2) (deg)",
        beta_amplitude,
        ((1.0 - c) / 2.0).asin() * DEG,
        0.01,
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
    // beta1 is not 6 h periodic (its period really is 12 h, not less).
    assert!((beta(&s[0]) - beta(&s[30])).abs() > 1e-3);

    let rates = |i: usize| max_abs(s.iter().map(|x| x.concentrator.rates[i])) * DEG_PER_H;
    let accs = |i: usize| max_abs(s.iter().map(|x| x.concentrator.accelerations[i])) * DEG_PER_H2;
    check("max |alpha1'| exact (deg/h)", rates(0), 5.9652, 0.01);
    check("max |gamma1'| exact (deg/h)", rates(2), 5.9652, 0.01);
    check("max |beta1'| exact (deg/h)", rates(1), 1.2371, 0.01);
    check("max |alpha1''| exact (deg/h2)", accs(0), 1.6905, 0.01);
    check("max |gamma1''| exact (deg/h2)", accs(2), 1.6905, 0.01);
    check("max |beta1''| exact (deg/h2)", accs(1), 0.6483, 0.01);
    let omega_s = Parameters::default().orbit_rate * Parameters::default().obliquity.sin();
    check(
        "max |alpha1'| = omega_E S (deg/h)",
        rates(0),
        omega_s * DEG_PER_H,
        0.01,
    );

    check(
        "max |alpha1'| 360 s fwd (deg/h)",
        forward_rate(&s, alpha, DEG_PER_H),
        5.9647,
        0.01,
    );
    check(
        "max |gamma1'| 360 s fwd (deg/h)",
        forward_rate(&s, gamma, DEG_PER_H),
        5.9647,
        0.01,
    );
    check(
        "max |beta1'| 360 s fwd (deg/h)",
        forward_rate(&s, beta, DEG_PER_H),
        1.2366,
        0.01,
    );
    check(
        "max |alpha1''| 360 s fwd (deg/h2)",
        forward_acceleration(&s, alpha, DEG_PER_H2),
        1.6904,
        0.01,
    );
    check(
        "max |beta1''| 360 s fwd (deg/h2)",
        forward_acceleration(&s, beta, DEG_PER_H2),
        0.6482,
        0.01,
    );
}

#[test]
fn pv_attitude_figures() {
    let s = day();
    let alpha = |x: &Sample| x.pv.angles[0];
    let beta = |x: &Sample| x.pv.angles[1];
    let gamma = |x: &Sample| x.pv.angles[2];
    let rates = |i: usize| max_abs(s.iter().map(|x| x.pv.rates[i])) * DEG_PER_H;
    let accs = |i: usize| max_abs(s.iter().map(|x| x.pv.accelerations[i])) * DEG_PER_H2;
    check(
        "PV max |alpha2'| (about Z_b) exact (deg/h)",
        rates(0),
        6.5014,
        0.01,
    );
    check(
        "PV max |beta2'| (about X_b) exact (deg/h)",
        rates(1),
        5.9652,
        0.01,
    );
    check(
        "PV max |alpha2'| 360 s fwd (deg/h)",
        forward_rate(&s, alpha, DEG_PER_H),
        6.5004,
        0.01,
    );
    check(
        "PV max |beta2'| 360 s fwd (deg/h)",
        forward_rate(&s, beta, DEG_PER_H),
        5.9647,
        0.01,
    );
    check(
        "PV max |beta2''| (about X_b) exact (deg/h2)",
        accs(1),
        1.7021,
        0.01,
    );
    check(
        "PV max |alpha2''| (about Z_b) exact (deg/h2)",
        accs(0),
        1.4329,
        0.01,
    );
    let gamma_rate = s.iter().map(|x| x.pv.rates[2] * DEG_PER_H);
    let (lo, hi) = gamma_rate.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    check("PV min gamma2' exact (deg/h)", lo, 13.7629, 0.01);
    check("PV max gamma2' exact (deg/h)", hi, 16.3484, 0.01);
    check("PV max |gamma2''| exact (deg/h2)", accs(2), 0.6819, 0.01);
    // gamma2' has a 12 h period.
    for k in 0..240 {
        let a = s[k].pv.rates[2];
        let b = s[(k + 120) % 240].pv.rates[2];
        assert!((a - b).abs() < 1e-15, "gamma2' period at step {k}");
    }
    // gamma2 unwrapped: continuous, 0 → 2π over the day.
    assert!(gamma(&s[0]).abs() < 1e-12);
    check("PV gamma2(24 h) (deg)", gamma(&s[240]) * DEG, 360.0, 1e-9);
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
    let lengths = s.iter().flat_map(|x| x.lengths);
    let max = lengths.clone().fold(f64::NEG_INFINITY, f64::max);
    let min = lengths.fold(f64::INFINITY, f64::min);
    check("max cable length (m)", max, 1339.02, 0.1);
    check("min cable length (m)", min, 1049.93, 0.1);
    let change = (0..8)
        .map(|j| {
            let l = s.iter().map(|x| x.lengths[j]);
            l.clone().fold(f64::NEG_INFINITY, f64::max) - l.fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max);
    check("max daily length change (m)", change, 289.09, 0.1);
    let rate = max_abs(s.iter().flat_map(|x| x.length_rates)) * 3600.0;
    check("max |L'| (m/h)", rate, 42.51, 0.05);
}

#[test]
fn tension_figures() {
    let s = day();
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
        assert!(
            x.residual <= 1e-9 * scale,
            "|J F - W| = {} at t = {} (scale {scale})",
            x.residual,
            x.time
        );
    }
    let tensions = s.iter().flat_map(|x| x.tensions);
    let max = tensions.clone().fold(f64::NEG_INFINITY, f64::max);
    let min = tensions.fold(f64::INFINITY, f64::min);
    check("min tension over 8 cables (N)", min, 16.37, 0.05);
    check("max tension over 8 cables (N)", max, 289.30, 0.05);
    let mut monitor = omega_cable::model::CriteriaMonitor::new();
    for x in &s {
        monitor.push_sample(x);
    }
    check(
        "max |dF| per 360 s step (N), Eq. 30",
        monitor.max_tension_step(),
        5.25,
        0.05,
    );
    check(
        "max 2nd difference (N), Eq. 31",
        monitor.max_tension_second_difference(),
        0.214,
        0.05,
    );
    // SPEC §7: no layout meets δ1 = 2 N; the default one does not either.
    assert!(!monitor.is_continuous(2.0, 2.0));
    let reserved: f64 = (0..8)
        .map(|j| {
            s.iter()
                .map(|x| x.lengths[j])
                .fold(f64::NEG_INFINITY, f64::max)
        })
        .sum();
    assert!((monitor.reserved_cable_length() - reserved).abs() < 1e-9);
}
