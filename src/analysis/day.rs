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
