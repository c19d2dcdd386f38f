//! [`Disturbance`]: the external wrench a sweep or a continuous-time refinement applies at
//! every instant. Its own module so that [`super::sweep`] and [`super::continuous`] both use it
//! and neither the other's.

use crate::environment::{
    EnvironmentModel, EnvironmentParameterError, EnvironmentParameters, ReactionMode,
};
use crate::model::{Parameters, Wrench};

/// An external wrench applied at every instant of a sweep (body frame, about O_b, acting on
/// concentrator + PV, like the FMU's inputs): a constant force plus, optionally, the
/// solar-radiation pressure of the environment model (SPEC §10) with the paper's fixed Sun
/// (λ_s0 = 90°, annual motion off, so it follows the same ŝ^b as the margins) and the given
/// reaction mode; every other environment parameter at its default for the model.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Disturbance {
    /// Constant force (N, body frame).
    pub force: [f64; 3],
    /// SRP model, when selected.
    pub srp: Option<EnvironmentModel>,
}

impl Disturbance {
    /// A constant `force` (N) and, with `srp`, the SRP wrench of that reaction mode.
    pub fn new(
        base: &Parameters,
        force: [f64; 3],
        srp: Option<ReactionMode>,
    ) -> Result<Self, EnvironmentParameterError> {
        let srp = match srp {
            None => None,
            Some(mode) => {
                let env = EnvironmentParameters {
                    annual_motion: false,
                    sun_longitude_epoch: std::f64::consts::FRAC_PI_2,
                    reaction_mode: mode,
                    ..EnvironmentParameters::for_model(base)
                };
                Some(EnvironmentModel::new(base, &env)?)
            }
        };
        Ok(Self { force, srp })
    }
    /// W_ext(t).
    pub fn external(&self, t: f64) -> Wrench {
        let mut w = Wrench::new(self.force[0], self.force[1], self.force[2], 0.0, 0.0, 0.0);
        if let Some(env) = &self.srp {
            w += env.evaluate(t).external_wrench();
        }
        w
    }
    /// No disturbance at all.
    pub fn is_none(&self) -> bool {
        self.srp.is_none() && self.force == [0.0; 3]
    }
}
