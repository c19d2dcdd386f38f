//! [`Model`]: everything at time t for one parameter set, without heap allocation per call.
//!
//! CONTRACT (skeleton): the physics-core owner implements; keep these public names/meanings.

use super::attitude::EulerMotion;
use super::kinematics::StructureMatrix;
use super::tension::{AllocationStatus, TensionBounds};
use super::{CABLE_COUNT, ParameterError, Parameters, Wrench};

/// The model evaluated at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time t (s).
    pub time: f64,
    /// Concentrator x-y-z Euler angles relative to b, with rates and accelerations.
    pub concentrator: EulerMotion,
    /// PV z-x-y Euler angles relative to b (γ2 unwrapped), with rates and accelerations.
    pub pv: EulerMotion,
    /// Cable lengths L_j (m), Eq. 17.
    pub lengths: [f64; CABLE_COUNT],
    /// Cable length rates L̇_j (m/s), Eq. 23 corrected.
    pub length_rates: [f64; CABLE_COUNT],
    /// Structure matrix J_b (Eq. 26).
    pub structure: StructureMatrix,
    /// Wrench the cables must supply, W = [F; T] − W_ext (N, N·m), body frame, about O_b.
    pub wrench: Wrench,
    /// Cable tensions F_j (N), Eq. 29.
    pub tensions: [f64; CABLE_COUNT],
    /// Allocation outcome.
    pub status: AllocationStatus,
    /// |J_b F − W| (N).
    pub residual: f64,
}

/// The OMEGA cable mechanism for one validated parameter set.
#[derive(Debug, Clone)]
pub struct Model {
    parameters: Parameters,
}

impl Model {
    /// Validate `parameters` and precompute what does not depend on time.
    pub fn new(parameters: Parameters) -> Result<Self, ParameterError> {
        parameters.validate()?;
        Ok(Self { parameters })
    }
    /// The parameters this model was built from.
    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }
    /// Change the tunable tension bounds/target (validated like in [`Model::new`]).
    pub fn set_tension_bounds(&mut self, bounds: TensionBounds) -> Result<(), ParameterError> {
        let _ = bounds;
        todo!()
    }
    /// Evaluate attitude, kinematics, wrench and tensions at time `t` (s) with the external
    /// wrench `external` (body frame, about O_b) acting on concentrator + PV.
    pub fn evaluate(&mut self, t: f64, external: &Wrench) -> Sample {
        let _ = (t, external);
        todo!()
    }
}
