//! A day run: the model over [`time_grid`] with the running design criteria (Eqs. 30–33), one
//! [`DayRecord`] per instant — what the FMU reports at its communication points.

use crate::model::{DayRecord, Model, time_grid};

/// Seconds per day.
pub const DAY_S: f64 = 86400.0;

/// The number of instants of a run of `days` days at `step` seconds
/// ([`time_grid`]`(0, days · 86 400 s, step)`; 241 for one day at 360 s).
pub fn instant_count(step: f64, days: f64) -> usize {
    time_grid(0.0, days * DAY_S, step).len()
}

/// Run `model` over [`time_grid`]`(0, days · 86 400 s, step)` with zero external wrench
/// ([`Model::run`]), push every sample into a criteria monitor with the model's δ1, δ2 and hand
/// each record, with the running criteria after it, to `on_record` in time order.
pub fn run_day(model: &mut Model, step: f64, days: f64, mut on_record: impl FnMut(DayRecord)) {
    let mut monitor = model.criteria_monitor();
    for sample in model.run(0.0, days * DAY_S, step) {
        monitor.push_sample(&sample);
        on_record(DayRecord::from_sample(&sample, &monitor));
    }
}
