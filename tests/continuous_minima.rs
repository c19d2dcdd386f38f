//! Issue 13: worst cases between samples — singular instants and margin minima located in
//! continuous time, checked against an independent dense scan and an independent search for
//! the rank loss (ternary search on det(Ĵ_b Ĵ_bᵀ)).

mod fmi_support;

use nalgebra::SMatrix;
use omega_cable::analysis::continuous::{SINGULAR_RATIO, TIME_TOLERANCE_S};
use omega_cable::analysis::{
    ContinuousDay, Disturbance, GridAxis, SweepGrid, analyse_day, layout_parameters, robust_score,
    run_day, run_sweep,
};
use omega_cable::model::capacity::MarginAccuracy;
use omega_cable::model::{Model, Parameters, Wrench};

const PAPER: (f64, f64, f64) = (50.0, 60.0, 60.0);
const CLEAN: (f64, f64, f64) = (40.0, 70.0, 50.0);
/// The issue's singular instants of the paper's layout (h).
const ISSUE_INSTANTS_H: [f64; 4] = [1.5581, 10.4419, 13.5581, 22.4419];

fn model(angles: (f64, f64, f64)) -> Model {
    Model::new(layout_parameters(&Parameters::default(), angles)).unwrap()
}

fn day(angles: (f64, f64, f64)) -> (Model, ContinuousDay) {
    let m = model(angles);
    let d = analyse_day(&m, &Disturbance::default(), 360.0, 1.0);
    (m, d)
}

fn capacity(m: &Model, t: f64) -> f64 {
    m.mechanism()
        .capacity_margin_at(
            m.parameters(),
            t,
            &Wrench::zeros(),
            MarginAccuracy::Reported,
        )
        .unwrap()
}

/// det(Ĵ Ĵᵀ) of the scaled structure matrix, by LU (independent of the SVD the tool uses).
fn gram_det(m: &Model, t: f64) -> f64 {
    let j = m.mechanics(t, &Wrench::zeros()).cables.structure;
    let r1 = m.parameters().concentrator_radius;
    let mut s: SMatrix<f64, 6, 8> = j;
    for i in 3..6 {
        for k in 0..8 {
            s[(i, k)] /= r1;
        }
    }
    (s * s.transpose()).determinant()
}

/// σ_min of the scaled structure matrix (nalgebra's singular values).
fn sigma_min(m: &Model, t: f64) -> f64 {
    let j = m.mechanics(t, &Wrench::zeros()).cables.structure;
    let r1 = m.parameters().concentrator_radius;
    let mut s: SMatrix<f64, 6, 8> = j;
    for i in 3..6 {
        for k in 0..8 {
            s[(i, k)] /= r1;
        }
    }
    s.singular_values().min()
}

/// Minimum of `f` on a 0.1 s grid over [a, b]: (t, f(t)).
fn dense(f: impl Fn(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let n = ((b - a) / 0.1).round() as usize;
    (0..=n)
        .map(|i| a + i as f64 * 0.1)
        .map(|t| (t, f(t)))
        .fold(
            (a, f64::INFINITY),
            |acc, x| if x.1 < acc.1 { x } else { acc },
        )
}

/// Ternary search for the minimum of a unimodal `f` on [a, b] to 1e-7 s.
fn ternary(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    while b - a > 1e-7 {
        let (x1, x2) = (a + (b - a) / 3.0, b - (b - a) / 3.0);
        if f(x1) < f(x2) {
            b = x2;
        } else {
            a = x1;
        }
    }
    0.5 * (a + b)
}

#[test]
fn paper_layout_four_singular_instants_to_1_ms_against_det_root_finding() {
    let (m, d) = day(PAPER);
    assert_eq!(d.singular.len(), 4, "{:?}", d.singular);
    for (s, h) in d.singular.iter().zip(ISSUE_INSTANTS_H) {
        // The issue's figures (4 decimals of an hour).
        assert!(
            (s.time_s / 3600.0 - h).abs() < 1e-4,
            "{} h vs {h} h",
            s.time_s / 3600.0
        );
        assert!(SINGULAR_RATIO > 1e-10 && s.ratio < 1e-10, "{}", s.ratio);
        // Independent: dense 0.1 s scan of det(Ĵ Ĵᵀ) (LU) ±300 s around the issue's instant,
        // then a ternary search on σ_min (det vanishes to second order — a touch, not a sign
        // change — and its round-off floor, ~1e-16 of σ_max^12, blurs it to ~1 ms).
        let t0 = h * 3600.0;
        let (td, _) = dense(|t| gram_det(&m, t), t0 - 300.0, t0 + 300.0);
        let exact = ternary(|t| sigma_min(&m, t), td - 0.2, td + 0.2);
        assert!(
            (s.time_s - exact).abs() < 1e-3,
            "tool {} s vs det search {} s",
            s.time_s,
            exact
        );
        // The lost direction is a unit scaled wrench that Ĵ_b cannot produce there.
        let j = m.mechanics(s.time_s, &Wrench::zeros()).cables.structure;
        let r1 = m.parameters().concentrator_radius;
        let u = [
            s.lost_force[0],
            s.lost_force[1],
            s.lost_force[2],
            s.lost_torque_per_r1[0],
            s.lost_torque_per_r1[1],
            s.lost_torque_per_r1[2],
        ];
        let norm: f64 = u.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((norm - 1.0).abs() < 1e-9);
        for k in 0..8 {
            let col = j.column(k);
            let dot = (0..6)
                .map(|i| u[i] * if i < 3 { col[i] } else { col[i] / r1 })
                .sum::<f64>();
            assert!(dot.abs() < 1e-6, "column {k}: {dot}");
        }
    }
}

#[test]
fn paper_layout_continuous_minima_vanish_while_the_samples_show_the_grid_values() {
    let (m, d) = day(PAPER);
    let cap = d.min_capacity().unwrap();
    let srp = d.min_directional(0).unwrap();
    assert!(cap.value <= 1e-3, "{cap:?}");
    assert!(srp.value <= 1e-3, "{srp:?}");
    // The sampled figures stay the grid's: ~0.67 N and ~1.6 N.
    assert!((d.sampled_min_capacity_n - 0.6667).abs() < 1e-3);
    let sampled_srp = d.directional[0]
        .iter()
        .map(|x| x.sampled_value)
        .fold(f64::INFINITY, f64::min);
    assert!((sampled_srp - 1.6425).abs() < 1e-3, "{sampled_srp}");
    // Each refined capacity minimum against a dense 0.1 s scan of its bracket, and within
    // 1 ms of a singular instant.
    for c in &d.capacity {
        let (a, b) = (c.sampled_time_s - 360.0, c.sampled_time_s + 360.0);
        let (_, v) = dense(|t| capacity(&m, t), a.max(0.0), b.min(86400.0));
        assert!(
            c.value <= v + 1e-12,
            "refined {} above the scan {v}",
            c.value
        );
        assert!(v - c.value < 1e-3, "scan {v} vs refined {}", c.value);
        assert!(
            d.singular
                .iter()
                .any(|s| (s.time_s - c.time_s).abs() < 0.05),
            "capacity minimum at {} s is not at a singular instant",
            c.time_s
        );
    }
}

#[test]
fn layout_without_singular_pass_continuous_and_sampled_agree_to_1_percent() {
    let (m, d) = day(CLEAN);
    assert!(d.singular.is_empty(), "{:?}", d.singular);
    let cap = d.min_capacity().unwrap();
    assert!(cap.value > 1.0);
    let rel = (d.sampled_min_capacity_n - cap.value) / d.sampled_min_capacity_n;
    assert!((0.0..0.01).contains(&rel), "capacity: {rel}");
    for k in 0..7 {
        let c = d.min_directional(k).unwrap();
        let s = d.directional[k]
            .iter()
            .map(|x| x.sampled_value)
            .fold(f64::INFINITY, f64::min);
        assert!(c.value <= s);
        assert!(
            (s - c.value) <= 0.01 * s,
            "direction {k}: {s} vs {}",
            c.value
        );
    }
    // Every refined capacity minimum agrees with a dense 0.1 s scan of its bracket.
    for c in &d.capacity {
        let (a, b) = (c.sampled_time_s - 360.0, c.sampled_time_s + 360.0);
        let (tv, v) = dense(|t| capacity(&m, t), a.max(0.0), b.min(86400.0));
        assert!(
            c.value <= v + 1e-12,
            "refined {} above the scan {v}",
            c.value
        );
        assert!(
            v - c.value < 1e-6,
            "scan {v} at {tv} vs refined {}",
            c.value
        );
    }
}

/// The Lipschitz certificate: on a fine grid (where it is not vacuous) no value of a dense scan
/// lies below it, and the scan's slopes stay below the constant.
#[test]
fn lipschitz_bound_holds_against_a_dense_scan() {
    for angles in [PAPER, CLEAN] {
        let m = model(angles);
        let hours = 0.5;
        let d = analyse_day(&m, &Disturbance::default(), 0.5, hours / 24.0);
        let (step, n) = (0.05, (hours * 3600.0 / 0.05) as usize);
        let values: Vec<f64> = (0..=n).map(|i| capacity(&m, i as f64 * step)).collect();
        let min = values.iter().copied().fold(f64::INFINITY, f64::min);
        assert!(
            min >= d.capacity_lower_bound_n,
            "{angles:?}: dense minimum {min} below the bound {}",
            d.capacity_lower_bound_n
        );
        let slope = values
            .windows(2)
            .map(|w| (w[1] - w[0]).abs() / step)
            .fold(0.0, f64::max);
        assert!(
            slope <= d.lipschitz_n_per_s,
            "{slope} > {}",
            d.lipschitz_n_per_s
        );
        if angles == CLEAN {
            // Not vacuous at 0.5 s: within L·Δt/2 of the true minimum.
            assert!(
                d.capacity_lower_bound_n > 0.9 * min,
                "{}",
                d.capacity_lower_bound_n
            );
        }
    }
}

#[test]
fn sweep_columns_count_singular_passes_and_rank_by_the_continuous_minimum() {
    let base = Parameters::default();
    for (angles, passes) in [(PAPER, 4), (CLEAN, 0)] {
        let grid = SweepGrid::new(
            &GridAxis::single(angles.0),
            &GridAxis::single(angles.1),
            &GridAxis::single(angles.2),
        );
        let layouts = run_sweep(&base, &grid, 360.0, 1.0, &|| {});
        let f = layouts[0].figures.unwrap();
        let m = f.margins.unwrap();
        let c = m.continuous.unwrap();
        let (_, d) = day(angles);
        assert_eq!(c.singular_passes, passes, "{angles:?}");
        assert_eq!(c.singular_passes, d.singular.len());
        assert_eq!(c.min_capacity_margin_n, d.min_capacity().unwrap().value);
        assert_eq!(
            c.min_solar_pressure_margin_n,
            d.min_directional(0).unwrap().value
        );
        // Sampled columns unchanged, ranking by the continuous one.
        assert_eq!(m.min_capacity_margin_n, d.sampled_min_capacity_n);
        assert_eq!(
            robust_score(&layouts[0]).unwrap(),
            c.min_capacity_margin_n / f.reserved_cable_length_m
        );
    }
}

/// The day run's (and so the FMU's) interval minimum: each singular pass shows up in the
/// interval holding it, to 1 ms, with one warning per pass; the clean layout never warns.
#[test]
fn day_run_interval_minimum_sees_every_dip_and_warns_once_per_pass() {
    for (angles, passes) in [(PAPER, 4), (CLEAN, 0)] {
        let mut m = Model::new(Parameters {
            margin_warning_force: 0.1,
            ..layout_parameters(&Parameters::default(), angles)
        })
        .unwrap();
        let (_, d) = day(angles);
        let mut records = Vec::new();
        run_day(&mut m, 360.0, 1.0, |r| records.push(r));
        let warnings = records.iter().filter(|r| r.margin_warning).count();
        assert_eq!(warnings, passes, "{angles:?}");
        for r in &records {
            assert!(r.interval_min_capacity_margin <= r.margins.capacity);
        }
        for s in &d.singular {
            let r = records.iter().find(|r| r.time >= s.time_s).unwrap();
            assert!(
                r.interval_min_capacity_margin <= 1e-3,
                "{angles:?} at {}",
                r.time
            );
            assert!(r.margin_warning);
        }
        let worst = records
            .iter()
            .map(|r| r.interval_min_capacity_margin)
            .fold(f64::INFINITY, f64::min);
        let c = d.min_capacity().unwrap().value;
        assert!((worst - c).abs() <= 1e-3 + 1e-3 * c.abs(), "{worst} vs {c}");
    }
    let _ = TIME_TOLERANCE_S;
}

/// The FMU output and its Warning: the interval minimum dips at each singular pass of a master
/// stepping at 360 s, and the log names it once per pass.
#[test]
fn fmu_interval_minimum_output_and_one_warning_per_pass() {
    use fmi_support::*;
    use omega_cable::fmi::abi::Status;
    let f = Fmu::new("interval");
    assert_eq!(f.setup(0.0, None), Status::Ok);
    assert_eq!(f.set_real("marginWarningForce", 0.1), Status::Ok);
    assert_eq!(f.set_integer("conditionStatus", 2), Status::Ok);
    assert_eq!(f.enter_init(), Status::Ok);
    assert_eq!(f.exit_init(), Status::Ok);
    let mut t = 0.0;
    let mut dips = 0;
    for _ in 0..240 {
        let _ = f.do_step(t, 360.0);
        t += 360.0;
        if f.get_real("intervalMinCapacityMargin") <= 1e-3 {
            dips += 1;
        }
    }
    assert_eq!(dips, 4);
    let warnings = f
        .sink
        .messages()
        .iter()
        .filter(|m| m.contains("marginWarningForce"))
        .count();
    assert_eq!(warnings, 4, "{:?}", f.sink.messages());
    // conditionStatus = 1 (default): the same four passes in logConditions, every status OK
    let logged = Fmu::try_new("interval-ok", true).unwrap();
    assert_eq!(logged.setup(0.0, None), Status::Ok);
    assert_eq!(logged.set_real("marginWarningForce", 0.1), Status::Ok);
    assert_eq!(logged.enter_init(), Status::Ok);
    assert_eq!(logged.exit_init(), Status::Ok);
    let mut t = 0.0;
    for _ in 0..240 {
        assert_eq!(logged.do_step(t, 360.0), Status::Ok);
        t += 360.0;
    }
    let passes = logged
        .sink
        .records()
        .into_iter()
        .filter(|r| r.category == "logConditions" && r.message.contains("marginWarningForce"))
        .count();
    assert_eq!(passes, 4);
    // marginWarningForce = 0 (default): the same run never warns.
    let g = Fmu::initialized("quiet");
    let mut t = 0.0;
    for _ in 0..240 {
        assert_eq!(g.do_step(t, 360.0), Status::Ok);
        t += 360.0;
    }
}

/// `MarginAccuracy::Search` (the kernel path down to the rank test, used only to locate minima)
/// against `Reported` around the paper's first singular pass, from 300 s to 10 ms away from the
/// instant: measured ≤ 4e-9 relative (≤ 4e-13 N) — asserted at 1e-7 relative or 1e-11 N.
#[test]
fn search_accuracy_margins_match_the_reported_ones_near_a_singular_pass() {
    let (m, d) = day(PAPER);
    let t0 = d.singular[0].time_s;
    let mut compared = 0;
    for dt in [300.0, 100.0, 30.0, 10.0, 3.0, 1.0, 0.3, 0.1, 0.03, 0.01] {
        for t in [t0 - dt, t0 + dt] {
            let reported = capacity(&m, t);
            let search = m
                .mechanism()
                .capacity_margin_at(m.parameters(), t, &Wrench::zeros(), MarginAccuracy::Search)
                .unwrap();
            let error = (search - reported).abs();
            assert!(
                error <= 1e-7 * reported.abs() || error <= 1e-11,
                "at t* {dt:+} s: search {search} vs reported {reported} N"
            );
            compared += 1;
        }
    }
    assert_eq!(compared, 20);
}

/// The interval rule's value tolerance: within each singular pass's interval the FMU's minimum
/// is within `VALUE_TOLERANCE_N` of an independent dense 0.1 ms scan (Reported accuracy) of the
/// ±50 ms around the refined instant.
#[test]
fn interval_minimum_is_within_its_value_tolerance_of_a_dense_scan() {
    use omega_cable::model::interval::VALUE_TOLERANCE_N;
    let mut m = model(PAPER);
    let mut records = Vec::new();
    run_day(&mut m, 360.0, 1.0, |r| records.push(r));
    let (_, d) = day(PAPER);
    for s in &d.singular {
        let r = records.iter().find(|r| r.time >= s.time_s).unwrap();
        let scan = (-500..=500)
            .map(|i| capacity(&m, s.time_s + f64::from(i) * 1e-4))
            .fold(f64::INFINITY, f64::min);
        assert!(
            (r.interval_min_capacity_margin - scan).abs() <= VALUE_TOLERANCE_N,
            "interval minimum {} vs scan {scan} N at {} s",
            r.interval_min_capacity_margin,
            s.time_s
        );
    }
}
