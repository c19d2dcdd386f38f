//! Analyses over the model: day runs, the figures measured on them, design sweeps, their
//! ranking and Pareto front, and the SPEC §8 reference figures they are compared with.
//!
//! Everything here runs the model's own pipeline ([`Model::run`], [`Model::evaluate_with`] on
//! [`Model::shared_mechanics`], one [`time_grid`]) and returns data (SI records, figures in the
//! display units named in each field); formatting it — CSV, JSON, tables, plots — is the
//! [`crate::report`] module's job. Data flows one way: model → analysis → report → cli.
//!
//! | module | paper | what |
//! |---|---|---|
//! | [`day`] | Sec. 4.3 | [`run_day`]: one [`DayRecord`] per instant with the running criteria (Eqs. 30–33) |
//! | [`figures`] | SPEC §8 | [`DayFigures`]: every SPEC §8 figure and Eqs. 30, 31, 33 measured on a run |
//! | [`reference`](mod@reference) | SPEC §8 | [`spec8`]: the reference figures of `reference/spec8.toml` |
//! | [`sweep`] | Sec. 4.3, SPEC §7 | [`run_sweep`]: every layout of a (φ, θ, λ) grid over a day |
//! | [`ranking`](mod@ranking) | Sec. 4.3, SPEC §7, §11 | [`ranking()`], [`pareto_front`], [`robust_ranking`], [`robust_pareto_front`], [`SweepReport`] |
//! | [`columns`] | | [`SWEEP_COLUMNS`]: the one declaration of the per-layout columns (`sweep.csv`, the Python package) |
//! | [`continuous`] | SPEC §11 | [`analyse_day`]: margin minima and singular instants located between the samples (Brent to 1 ms) |
//! | [`robust`] | SPEC §11 | [`smallest_tension_max`]: the smallest F_max that carries a constant disturbance all day |
//!
//! [`Model::run`]: crate::model::Model::run
//! [`Model::evaluate_with`]: crate::model::Model::evaluate_with
//! [`Model::shared_mechanics`]: crate::model::Model::shared_mechanics
//! [`time_grid`]: crate::model::time_grid
//! [`DayRecord`]: crate::model::DayRecord

pub mod columns;
pub mod compare;
pub mod continuous;
pub mod day;
pub mod disturbance;
pub mod figures;
pub mod ranking;
pub mod reference;
pub mod robust;
pub mod sweep;

pub use columns::{Cell, ColumnKind, LAYOUT_CLASSES, SWEEP_COLUMNS, SweepColumn, SweepRow};
pub use continuous::{
    ContinuousDay, ContinuousFigures, ContinuousMinimum, SingularInstant, analyse_day,
    refine_sweep_layout,
};
pub use day::{DAY_S, instant_count, run_day};
pub use figures::DayFigures;
pub use ranking::{
    RankBy, SweepReport, pareto_front, ranking, robust_pareto_front, robust_ranking, robust_score,
};
pub use reference::{FigureId, Reference, ReferenceFigure, spec8};
pub use robust::{TensionMaxNeed, smallest_tension_max};
pub use sweep::{
    Disturbance, GridAxis, LayoutClass, LayoutFigures, LayoutSummary, MarginFigures,
    SharedTimeline, SweepGrid, SweepOptions, evaluate_layout, evaluate_layout_options,
    evaluate_layout_with, layout_parameters, run_sweep, run_sweep_with,
};
