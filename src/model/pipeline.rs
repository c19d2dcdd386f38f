//! [`Model`]: everything at time t for one parameter set, without heap allocation per call.
//!
//! One evaluation at time t (SPEC §2–§6):
//! 1. attitude `A^(1b)`, `A^(2b)`, Euler angles with exact derivatives, relative rates
//!    ([`AttitudeModel`]);
//! 2. cable kinematics L_j, l_j, J_b and L̇ = −J_bᵀ q̇ with q̇ = [0 ; ω_1/b] (the concentrator
//!    centre stays at O_b) ([`CableState`]);
//! 3. the required wrench W = [F; T] − W_ext ([`WrenchModel`]);
//! 4. the tensions of Eq. 29 from the allocator selected by [`Parameters::allocator`].
//!
//! 5. the disturbance margins of SPEC §11 ([`Mechanism::margins`], module
//!    [`super::margins`]), the running design criteria (Eqs. 30–33) with the running minima of
//!    the margins, the winch energies, and the output record with the winch commands and power
//!    of SPEC §12 ([`Mechanism::step`], [`super::winch`]).
//!
//! Steps 1 and 3 do not depend on the cable layout: [`Mechanism::shared_mechanics`] computes
//! them, [`Mechanism::evaluate_with`] runs steps 2 and 4 on them, and [`Mechanism::evaluate`]
//! is the two in a row (a design sweep shares steps 1 and 3 across layouts). [`time_grid`] is
//! the one rule for the instants of a run.
//!
//! This is the one evaluation pipeline: the FMU, the `day` command and the sweep all go
//! through [`Mechanism::evaluate`] / [`Mechanism::step`]. [`Mechanism`] holds what does not
//! depend on time and is built from the *fixed* parameters; the tunable ones (tension bounds,
//! δ1, δ2) are read from the [`Parameters`] passed to every call, so they live in one place
//! (the caller's parameter set: [`Model`]'s, or the FMU instance's).
//!
//! Steps 1–3 and the default [`ExactAllocator`] do not allocate. The
//! [`ClarabelAllocator`] (reference solver) builds its sparse problem on the heap on every call;
//! use it for cross-checks, not in hard real-time loops.

use nalgebra::Vector6;

use super::attitude::{Attitude, AttitudeModel};
use super::criteria::CriteriaMonitor;
use super::dynamics::WrenchModel;
use super::geometry::CableGeometry;
use super::kinematics::{CableState, StructureMatrix};
use super::record::DayRecord;
use super::tension::{
    ClarabelAllocator, ExactAllocator, RATE_LIMIT_REFERENCE_STEP, Strategy, StrategyAllocator,
    TensionAllocator, TensionBounds, TensionSolution, solve_rate_limited,
};
use super::{AllocatorKind, CABLE_COUNT, Inputs, ParameterError, Parameters, Wrench};

mod margins_at;

pub use super::sample::Sample;

/// Attitude, cable kinematics and required wrench at one instant (steps 1–3 of an
/// evaluation, without the tension allocation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mechanics {
    /// Time t (s).
    pub time: f64,
    /// Attitudes and rates (SPEC §2).
    pub attitude: Attitude,
    /// Cable state (SPEC §4).
    pub cables: CableState,
    /// L̇_j (m/s).
    pub length_rates: [f64; CABLE_COUNT],
    /// W = [F; T] − W_ext (SPEC §5).
    pub wrench: Wrench,
}

/// The layout-independent part of an evaluation at one instant (steps 1 and 3):
/// [`Model::shared_mechanics`], consumed by [`Model::evaluate_with`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SharedMechanics {
    /// Time t (s).
    pub time: f64,
    /// Attitudes and rates (SPEC §2).
    pub attitude: Attitude,
    /// W = [F; T] − W_ext (SPEC §5).
    pub wrench: Wrench,
}

/// The allocator instance selected by [`Parameters::allocator`], kept inside the model so that
/// evaluations reuse it.
///
/// The rate-limited allocator keeps the time and tensions of its previous evaluation (the
/// previous communication point): [`Mechanism::step`] sets them from the criteria monitor
/// before each evaluation (so the FMU state, which serialises the monitor, carries them, and a
/// fresh monitor resets them); the sweep and [`Model::run`] evaluate in time order and use the
/// allocator's own memory. Rule for the step: `δ = δ1 · Δt / 360 s` with `Δt = t − t_prev`;
/// no limit (unlimited optimum, flag true) at the first instant or when `Δt ≤ 0`.
#[derive(Debug, Clone)]
enum Allocator {
    Exact(ExactAllocator),
    Clarabel(ClarabelAllocator),
    Strategy(StrategyAllocator),
    RateLimited {
        previous: Option<(f64, [f64; CABLE_COUNT])>,
    },
}

impl Allocator {
    fn new(kind: AllocatorKind) -> Self {
        let strategy = |s| Self::Strategy(StrategyAllocator::new(s));
        match kind {
            AllocatorKind::Exact => Self::Exact(ExactAllocator::default()),
            AllocatorKind::Clarabel => Self::Clarabel(ClarabelAllocator::default()),
            AllocatorKind::MinNorm => strategy(Strategy::MinNorm),
            AllocatorKind::Centroid => strategy(Strategy::Centroid),
            AllocatorKind::Chebyshev => strategy(Strategy::Chebyshev),
            AllocatorKind::FourNorm => strategy(Strategy::PNorm4),
            AllocatorKind::RateLimited => Self::RateLimited { previous: None },
        }
    }

    /// Set the previous communication point of the rate-limited allocator (no-op otherwise).
    fn set_previous(&mut self, previous: Option<(f64, [f64; CABLE_COUNT])>) {
        if let Self::RateLimited { previous: p } = self {
            *p = previous;
        }
    }

    fn allocate(
        &mut self,
        structure: &StructureMatrix,
        wrench: &Wrench,
        bounds: &TensionBounds,
        time: f64,
        delta1: f64,
    ) -> (TensionSolution<CABLE_COUNT>, bool) {
        match self {
            Self::Exact(a) => (a.allocate(structure, wrench, bounds), true),
            Self::Clarabel(a) => (a.allocate(structure, wrench, bounds), true),
            Self::Strategy(a) => (a.allocate(structure, wrench, bounds), true),
            Self::RateLimited { previous } => {
                let limit = previous.as_ref().and_then(|(t0, f0)| {
                    let dt = time - t0;
                    (dt > 0.0).then(|| (f0, delta1 * dt / RATE_LIMIT_REFERENCE_STEP))
                });
                let r = match limit {
                    Some((f0, d)) => solve_rate_limited(structure, wrench, bounds, Some(f0), d),
                    None => solve_rate_limited(structure, wrench, bounds, None, 0.0),
                };
                *previous = Some((time, r.solution.tensions));
                (r.solution, r.held)
            }
        }
    }
}

/// The tension bounds and target of a parameter set (N).
pub fn tension_bounds(parameters: &Parameters) -> TensionBounds {
    TensionBounds {
        min: parameters.tension_min,
        target: parameters.tension_target,
        max: parameters.tension_max,
    }
}

/// What does not depend on time for one validated set of fixed parameters: attitude law,
/// cable layout, multibody equations and the allocator instance (SPEC §2–§6).
#[derive(Debug, Clone)]
pub struct Mechanism {
    attitude: AttitudeModel,
    geometry: CableGeometry,
    dynamics: WrenchModel,
    allocator: Allocator,
    /// Torque length of the margins' wrench norm, R_1 (SPEC §11).
    margin_length: f64,
}

impl Mechanism {
    /// Validate `parameters` and precompute what does not depend on time.
    pub fn new(parameters: &Parameters) -> Result<Self, ParameterError> {
        parameters.validate()?;
        Ok(Self {
            attitude: AttitudeModel::from_parameters(parameters),
            geometry: CableGeometry::from_parameters(parameters)?,
            dynamics: WrenchModel::from_parameters(parameters),
            allocator: Allocator::new(parameters.allocator),
            margin_length: parameters.concentrator_radius,
        })
    }
    /// The attitude law.
    pub fn attitude_model(&self) -> &AttitudeModel {
        &self.attitude
    }
    /// The cable layout.
    pub fn geometry(&self) -> &CableGeometry {
        &self.geometry
    }
    /// The multibody equations.
    pub fn wrench_model(&self) -> &WrenchModel {
        &self.dynamics
    }
    /// Attitude, kinematics and required wrench at `t` (s) with the external wrench `external`
    /// (body frame, about O_b) — steps 1–3, everything except the tensions. Allocation free.
    pub fn mechanics(&self, t: f64, external: &Wrench) -> Mechanics {
        let shared = self.shared_mechanics(t, external);
        let (cables, length_rates) = self.cable_kinematics(&shared.attitude);
        Mechanics {
            time: t,
            attitude: shared.attitude,
            cables,
            length_rates,
            wrench: shared.wrench,
        }
    }
    /// Steps 1 and 3 at `t` (s): attitude and required wrench W = [F; T] − W_ext, the part of
    /// an evaluation that does not depend on the cable layout (φ, θ, λ, R_1, R_B). A sweep
    /// computes it once per instant and hands it to [`Mechanism::evaluate_with`] of every
    /// layout.
    pub fn shared_mechanics(&self, t: f64, external: &Wrench) -> SharedMechanics {
        let attitude = self.attitude.evaluate(t);
        let wrench = self.dynamics.required_wrench(&attitude, external);
        SharedMechanics {
            time: t,
            attitude,
            wrench,
        }
    }
    /// Steps 2 and 4 on `shared` (from [`Mechanism::shared_mechanics`] of a mechanism whose
    /// parameters differ from this one's at most in the layout φ, θ, λ, R_1, R_B): cable
    /// kinematics (Eqs. 17–23, 26) and the tensions of Eq. 29 with the tension bounds of
    /// `parameters`. [`Mechanism::evaluate`] is exactly
    /// `evaluate_with(parameters, &shared_mechanics(t, external))`.
    pub fn evaluate_with(&mut self, parameters: &Parameters, shared: &SharedMechanics) -> Sample {
        let (cables, length_rates) = self.cable_kinematics(&shared.attitude);
        let bounds = tension_bounds(parameters);
        let (solution, rate_limit_held) = self.allocator.allocate(
            &cables.structure,
            &shared.wrench,
            &bounds,
            shared.time,
            parameters.delta1,
        );
        Sample {
            time: shared.time,
            concentrator: shared.attitude.concentrator,
            pv: shared.attitude.pv,
            lengths: cables.lengths,
            length_rates,
            structure: cables.structure,
            wrench: shared.wrench,
            tensions: solution.tensions,
            status: solution.status,
            residual: solution.residual,
            rate_limit_held,
        }
    }
    /// Step 2: L_j, l_j, J_b (Eqs. 17, 26) and L̇ = −J_bᵀ q̇ with q̇ = [0 ; ω_1/b] (the
    /// concentrator centre stays at O_b: r_1 = 0, ṙ_1 = 0).
    fn cable_kinematics(&self, attitude: &Attitude) -> (CableState, [f64; CABLE_COUNT]) {
        let cables = CableState::new(
            &self.geometry,
            &attitude.concentrator_dcm,
            &nalgebra::Vector3::zeros(),
        );
        let w = attitude.concentrator_rate;
        let twist = Vector6::new(0.0, 0.0, 0.0, w.x, w.y, w.z);
        let length_rates = cables.length_rates(&twist);
        (cables, length_rates)
    }
    /// Steps 1–4 at time `t` (s) with the external wrench `external` (body frame, about O_b)
    /// acting on concentrator + PV; tension bounds from `parameters`.
    ///
    /// `t` and `external` must be finite (the FMI layer checks its inputs); the model itself
    /// does not validate them per call.
    pub fn evaluate(&mut self, parameters: &Parameters, t: f64, external: &Wrench) -> Sample {
        let shared = self.shared_mechanics(t, external);
        self.evaluate_with(parameters, &shared)
    }
    /// Steps 1–5: evaluate at `t` with `inputs.external`, compute the margins, push the
    /// sample, the cable temperatures and the margins into the running criteria `monitor`
    /// (design criteria, winch energies, backward differences, margin minima) and return the
    /// output record (with δ1, δ2 from `parameters`; unstretched lengths and winch power of
    /// SPEC §12, [`super::winch`]), plus the sample. When the margins cannot be computed (bad
    /// input: [`super::capacity::CapacityError`]) the record keeps the last valid margins and the monitor counts
    /// the error ([`CriteriaMonitor::margin_counts`]); never NaN. The continuous-time minimum
    /// of the capacity margin since the previous sample ([`super::interval`], inputs held over
    /// the interval) is in the record, and [`DayRecord::margin_warning`] says that it starts a
    /// pass below `marginWarningForce`.
    pub fn step(
        &mut self,
        parameters: &Parameters,
        t: f64,
        inputs: &Inputs,
        monitor: &mut CriteriaMonitor,
    ) -> (DayRecord, Sample) {
        self.allocator.set_previous(monitor.previous());
        let sample = self.evaluate(parameters, t, &inputs.external);
        let margins = self.margins(parameters, &sample);
        let warn = monitor.interval_mut().push(
            t,
            margins.ok().map(|m| m.capacity),
            |tau, accuracy| {
                self.capacity_margin_at(parameters, tau, &inputs.external, accuracy)
                    .unwrap_or(f64::INFINITY)
            },
            parameters.margin_warning_force,
        );
        monitor.push_point(&sample, &inputs.cable_temperatures);
        let _ = monitor.push_margins(margins);
        let mut record =
            DayRecord::from_sample(&sample, &inputs.cable_temperatures, monitor, parameters);
        record.margin_warning = warn;
        (record, sample)
    }
}

/// The OMEGA cable mechanism for one validated parameter set: the parameters (the one place
/// the tunables live) and the [`Mechanism`] built from them.
///
/// ```
/// use omega_cable::model::{CriteriaMonitor, Model, Parameters, Wrench};
///
/// let mut model = Model::new(Parameters::default())?;
/// // One instant, no external wrench.
/// let sample = model.evaluate(3600.0, &Wrench::zeros());
/// assert!(sample.is_feasible());
/// // The paper's day: 0 … 24 h at 360 s, with the running design criteria (Eqs. 30–33).
/// let mut criteria = CriteriaMonitor::new();
/// for s in model.run(0.0, 86400.0, 360.0) {
///     criteria.push_sample(&s);
/// }
/// assert!(criteria.max_tension_step() > 5.0); // SPEC §8: 5.25 N, so δ1 = 2 N is not met
/// # Ok::<(), omega_cable::model::ParameterError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Model {
    parameters: Parameters,
    mechanism: Mechanism,
}

impl Model {
    /// Validate `parameters` and precompute what does not depend on time.
    pub fn new(parameters: Parameters) -> Result<Self, ParameterError> {
        Ok(Self {
            mechanism: Mechanism::new(&parameters)?,
            parameters,
        })
    }
    /// The parameters this model was built from (with the current tunable values).
    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }
    /// The time-independent part.
    pub fn mechanism(&self) -> &Mechanism {
        &self.mechanism
    }
    /// The attitude law.
    pub fn attitude_model(&self) -> &AttitudeModel {
        self.mechanism.attitude_model()
    }
    /// The cable layout.
    pub fn geometry(&self) -> &CableGeometry {
        self.mechanism.geometry()
    }
    /// The multibody equations.
    pub fn wrench_model(&self) -> &WrenchModel {
        self.mechanism.wrench_model()
    }
    /// The current tension bounds and target (N).
    pub fn tension_bounds(&self) -> TensionBounds {
        tension_bounds(&self.parameters)
    }
    /// Change the tunable tension bounds/target (validated like in [`Model::new`]).
    pub fn set_tension_bounds(&mut self, bounds: TensionBounds) -> Result<(), ParameterError> {
        let mut p = self.parameters;
        p.tension_min = bounds.min;
        p.tension_target = bounds.target;
        p.tension_max = bounds.max;
        p.tension_bounds_consistent()?;
        self.parameters = p;
        Ok(())
    }
    /// Change the tunable continuity bounds δ1, δ2 (N, validated like in [`Model::new`]).
    pub fn set_continuity_bounds(
        &mut self,
        delta1: f64,
        delta2: f64,
    ) -> Result<(), ParameterError> {
        let mut p = self.parameters;
        p.delta1 = delta1;
        p.delta2 = delta2;
        p.validate_tunables()?;
        self.parameters = p;
        Ok(())
    }
    /// Steps 1–3 at `t` (see [`Mechanism::mechanics`]).
    pub fn mechanics(&self, t: f64, external: &Wrench) -> Mechanics {
        self.mechanism.mechanics(t, external)
    }
    /// Steps 1 and 3 at `t` (see [`Mechanism::shared_mechanics`]).
    pub fn shared_mechanics(&self, t: f64, external: &Wrench) -> SharedMechanics {
        self.mechanism.shared_mechanics(t, external)
    }
    /// Steps 2 and 4 on `shared` (see [`Mechanism::evaluate_with`]).
    pub fn evaluate_with(&mut self, shared: &SharedMechanics) -> Sample {
        self.mechanism.evaluate_with(&self.parameters, shared)
    }
    /// Steps 1–4 at `t` (see [`Mechanism::evaluate`]).
    pub fn evaluate(&mut self, t: f64, external: &Wrench) -> Sample {
        self.mechanism.evaluate(&self.parameters, t, external)
    }
    /// Steps 1–5 at `t` with the external wrench `external` and every cable at the reference
    /// temperature (see [`Mechanism::step`]).
    pub fn step(
        &mut self,
        t: f64,
        external: &Wrench,
        monitor: &mut CriteriaMonitor,
    ) -> (DayRecord, Sample) {
        let inputs = Inputs::at_reference(&self.parameters, *external);
        self.step_with(t, &inputs, monitor)
    }
    /// Steps 1–5 at `t` with all inputs, the cable temperatures included (see
    /// [`Mechanism::step`]).
    pub fn step_with(
        &mut self,
        t: f64,
        inputs: &Inputs,
        monitor: &mut CriteriaMonitor,
    ) -> (DayRecord, Sample) {
        self.mechanism.step(&self.parameters, t, inputs, monitor)
    }
    /// Evaluate at the instants of [`time_grid`]`(start, stop, step)`, no external wrench. The default
    /// day is `run(0.0, 86400.0, 360.0)` (241 samples).
    pub fn run(&mut self, start: f64, stop: f64, step: f64) -> impl Iterator<Item = Sample> + '_ {
        self.run_with(start, stop, step, |_| Wrench::zeros())
    }
    /// Like [`Model::run`], with the external wrench `external(t)` (body frame, about O_b)
    /// applied at every sample time.
    pub fn run_with<'a, F>(
        &'a mut self,
        start: f64,
        stop: f64,
        step: f64,
        mut external: F,
    ) -> impl Iterator<Item = Sample> + 'a
    where
        F: FnMut(f64) -> Wrench + 'a,
    {
        time_grid(start, stop, step).map(move |t| {
            let w = external(t);
            self.evaluate(t, &w)
        })
    }
}

/// The one time-grid rule of a run (used by [`Model::run`], the day run and the sweep):
/// t_k = start + k·step for k = 0 … n, n the largest integer with t_n ≤ stop to 1e-9 of a step
/// (so `stop` itself is included when it lies on the grid: 241 instants for
/// `time_grid(0.0, 86400.0, 360.0)`). Times are computed from k, not accumulated, and t_0 is
/// `start` exactly. A non-positive or non-finite `step`, or `stop < start`, gives only `start`.
pub fn time_grid(start: f64, stop: f64, step: f64) -> TimeGrid {
    let span = (stop - start) / step;
    let last = if step > 0.0 && span.is_finite() && span >= 0.0 {
        (span + 1e-9).floor() as u64
    } else {
        0
    };
    TimeGrid {
        start,
        step,
        next: 0,
        end: last.saturating_add(1),
    }
}

/// The instants of [`time_grid`], in order.
#[derive(Debug, Clone)]
pub struct TimeGrid {
    start: f64,
    step: f64,
    /// Index k of the next instant.
    next: u64,
    /// One past the last index.
    end: u64,
}

impl Iterator for TimeGrid {
    type Item = f64;
    fn next(&mut self) -> Option<f64> {
        if self.next >= self.end {
            return None;
        }
        let k = self.next;
        self.next += 1;
        Some(if k == 0 {
            self.start
        } else {
            self.start + k as f64 * self.step
        })
    }
    fn size_hint(&self) -> (usize, Option<usize>) {
        let n = usize::try_from(self.end - self.next).unwrap_or(usize::MAX);
        (n, Some(n))
    }
}

impl ExactSizeIterator for TimeGrid {}
