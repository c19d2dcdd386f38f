//! A day run: the model over [`time_grid`] with the running design criteria (Eqs. 30–33), one
//! [`DayRecord`] per instant — what the FMU reports at its communication points.

use crate::model::{CriteriaMonitor, DayRecord, Model, Wrench, time_grid};

/// Seconds per day.
pub const DAY_S: f64 = 86400.0;

/// The number of instants of a run of `days` days at `step` seconds
/// ([`time_grid`]`(0, days · 86 400 s, step)`; 241 for one day at 360 s).
pub fn instant_count(step: f64, days: f64) -> usize {
    time_grid(0.0, days * DAY_S, step).len()
}

/// Run `model` over [`time_grid`]`(0, days · 86 400 s, step)` with zero external wrench
/// through the one pipeline ([`Model::step`]: evaluation, running criteria, record) and hand
/// each record, with the running criteria after it, to `on_record` in time order.
pub fn run_day(model: &mut Model, step: f64, days: f64, mut on_record: impl FnMut(DayRecord)) {
    let mut monitor = CriteriaMonitor::new();
    let zero = Wrench::zeros();
    for t in time_grid(0.0, days * DAY_S, step) {
        let (record, _) = model.step(t, &zero, &mut monitor);
        on_record(record);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Parameters;

    #[test]
    fn the_time_grid_rule() {
        let day: Vec<f64> = time_grid(0.0, DAY_S, 360.0).collect();
        assert_eq!(day.len(), 241);
        assert_eq!(instant_count(360.0, 1.0), 241);
        assert!(day.iter().enumerate().all(|(k, &t)| t == k as f64 * 360.0));
        assert_eq!(day[240], DAY_S);
        // `stop` a hair (< 1e-9 step) short of a grid point still includes it; more does not.
        assert_eq!(time_grid(0.0, 3.0 - 1e-10, 1.0).len(), 4);
        assert_eq!(time_grid(0.0, 3.0 - 1e-6, 1.0).len(), 3);
        let shifted: Vec<f64> = time_grid(0.1, 0.35, 0.1).collect();
        assert_eq!(shifted, [0.1, 0.1 + 0.1, 0.1 + 2.0 * 0.1]);
        for (start, stop, step) in [(0.0, 1.0, 0.0), (0.0, 1.0, -1.0), (2.0, 1.0, 1.0)] {
            assert_eq!(time_grid(start, stop, step).collect::<Vec<_>>(), [start]);
        }
        assert_eq!(time_grid(0.0, 1.0, f64::NAN).len(), 1);
    }

    #[test]
    fn a_day_run_is_the_model_run_with_running_criteria() {
        let mut model = Model::new(Parameters::default()).unwrap();
        let mut records = Vec::new();
        run_day(&mut model, 3600.0, 1.0, |r| records.push(r));
        let mut monitor = CriteriaMonitor::new();
        let p = *model.parameters();
        let samples: Vec<_> = model.run(0.0, DAY_S, 3600.0).collect();
        assert_eq!(records.len(), samples.len());
        for (r, s) in records.iter().zip(&samples) {
            let mech = model.mechanism();
            let warn = monitor.interval_mut().push(
                s.time,
                mech.margins(&p, s).ok().map(|m| m.capacity),
                |tau, accuracy| {
                    mech.capacity_margin_at(&p, tau, &Wrench::zeros(), accuracy)
                        .unwrap_or(f64::INFINITY)
                },
                p.margin_warning_force,
            );
            monitor.push_sample(s);
            monitor.push_margins(mech.margins(&p, s)).unwrap();
            let t_ref = [p.reference_temperature; crate::model::CABLE_COUNT];
            let mut expected = DayRecord::from_sample(s, &t_ref, &monitor, &p);
            expected.margin_warning = warn;
            assert_eq!(*r, expected);
        }
    }
}
