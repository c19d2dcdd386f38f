//! `CriteriaMonitor` (Eqs. 30–33) fed one sample at a time along the default day, against a
//! batch computation over the stored samples, and its serde round trip (the FMU keeps it in
//! its FMU state): a restored monitor continues exactly like the original.

use omega_cable::model::{CriteriaMonitor, Model, Parameters, Wrench};

#[test]
fn incremental_monitor_matches_batch_computation() {
    let mut model = Model::new(Parameters::default()).unwrap();
    let samples: Vec<_> = model.run(0.0, 86400.0, 360.0).collect();
    let mut monitor = omega_cable::model::CriteriaMonitor::new();
    let (mut step, mut second) = (0.0f64, 0.0f64);
    for (k, s) in samples.iter().enumerate() {
        monitor.push_sample(s);
        for j in 0..8 {
            if k >= 1 {
                step = step.max((s.tensions[j] - samples[k - 1].tensions[j]).abs());
            }
            if k >= 2 {
                let d2 =
                    s.tensions[j] - 2.0 * samples[k - 1].tensions[j] + samples[k - 2].tensions[j];
                second = second.max(d2.abs());
            }
        }
        assert_eq!(
            monitor.max_tension_step(),
            step,
            "Eq. 30 after {} samples",
            k + 1
        );
        assert_eq!(monitor.max_tension_second_difference(), second, "Eq. 31");
        let continuous = step <= 2.0 && second <= 2.0;
        assert_eq!(monitor.is_continuous(2.0, 2.0), continuous, "Eq. 32");
    }
    let reserved: f64 = (0..8)
        .map(|j| {
            samples
                .iter()
                .map(|s| s.lengths[j])
                .fold(f64::MIN, f64::max)
        })
        .sum();
    assert_eq!(monitor.reserved_cable_length(), reserved, "Eq. 33");
    // δ1 = 6 N would be met by the default layout (max step 5.25 N).
    assert!(monitor.is_continuous(6.0, 2.0));
}

#[test]
fn serde_round_trip_continues_identically() {
    let mut model = Model::new(Parameters::default()).unwrap();
    let zero = Wrench::zeros();
    let mut original = omega_cable::model::CriteriaMonitor::new();
    for k in 0..100 {
        original.push_sample(&model.evaluate(k as f64 * 360.0, &zero));
    }
    let json = serde_json::to_string(&original).unwrap();
    let mut restored: CriteriaMonitor = serde_json::from_str(&json).unwrap();
    assert_eq!(restored, original);
    for k in 100..=240 {
        let s = model.evaluate(k as f64 * 360.0, &zero);
        original.push_sample(&s);
        restored.push_sample(&s);
    }
    assert_eq!(restored, original);
    assert!(restored.max_tension_step() > 5.0);
}

#[test]
fn run_grid_includes_stop_only_when_on_the_grid() {
    let mut model = Model::new(Parameters::default()).unwrap();
    let times = |m: &mut Model, a: f64, b: f64, h: f64| -> Vec<f64> {
        m.run(a, b, h).map(|s| s.time).collect()
    };
    assert_eq!(times(&mut model, 0.0, 100.0, 40.0), vec![0.0, 40.0, 80.0]);
    assert_eq!(
        times(&mut model, 0.0, 120.0, 40.0),
        vec![0.0, 40.0, 80.0, 120.0]
    );
    assert_eq!(times(&mut model, 0.0, 0.3, 0.1).len(), 4);
    assert_eq!(times(&mut model, 10.0, 5.0, 1.0), vec![10.0]);
    assert_eq!(times(&mut model, 0.0, 5.0, 0.0), vec![0.0]);
    assert_eq!(times(&mut model, 0.0, 5.0, f64::NAN), vec![0.0]);
    assert_eq!(model.run(0.0, 86400.0, 360.0).count(), 241);
    let last = model.run(0.0, 86400.0, 360.0).last().unwrap().time;
    assert_eq!(last, 86400.0);
}
