//! The SPEC §11 margins of the [`Mechanism`] at a sample or at any instant (what the
//! continuous-time refinements of [`crate::model::interval`] and
//! [`crate::analysis::continuous`] evaluate between samples), and the paper's Sun they use.

use super::super::capacity::{CapacityError, MarginAccuracy, WrenchNorm, WrenchZonotope};
use super::super::margins::{DisturbanceMargins, disturbance_margins};
use super::super::{CABLE_COUNT, Parameters, Wrench};
use super::{Mechanism, Sample};

impl Mechanism {
    /// ŝ^b(t): the unit vector to the Sun of the paper's case in body coordinates (SPEC §2,
    /// §10: λ_s = 90° fixed, ŝ^b = (sC, −S, cC) with c, s of ω_E (t − t_0)) — the Sun the PV
    /// array points at.
    pub fn sun_direction(&self, t: f64) -> nalgebra::Vector3<f64> {
        let a = &self.attitude;
        let e = a.obliquity();
        super::super::attitude::sun_direction_body(
            a.orbit_rate() * (t - a.time_origin()),
            std::f64::consts::FRAC_PI_2,
            e.cos(),
            e.sin(),
        )
    }
    /// The SPEC §11 margins of `sample` ([`crate::model::margins`]) with the tension bounds of
    /// `parameters`, the torque length R_1 and the paper's Sun at the sample's time.
    /// Allocation free.
    pub fn margins(
        &self,
        parameters: &Parameters,
        sample: &Sample,
    ) -> Result<DisturbanceMargins, CapacityError> {
        self.margins_with_sun(parameters, sample, &self.sun_direction(sample.time))
    }
    /// [`Mechanism::margins`] with the Sun direction `sun` (ŝ^b) given (a sweep computes it
    /// once per instant).
    pub fn margins_with_sun(
        &self,
        parameters: &Parameters,
        sample: &Sample,
        sun: &nalgebra::Vector3<f64>,
    ) -> Result<DisturbanceMargins, CapacityError> {
        disturbance_margins(
            &sample.structure,
            &sample.wrench,
            parameters.tension_min,
            parameters.tension_max,
            self.margin_length,
            sun,
        )
    }
    /// The SPEC §11 margins at any instant `t` (s) with the external wrench `external`, without
    /// the tension allocation (the margins depend only on J_b, W and the bounds): what a
    /// continuous-time refinement ([`crate::analysis::continuous`]) evaluates between samples.
    /// Equal to [`Mechanism::margins`] of [`Mechanism::evaluate`]`(t)`. Allocation free.
    pub fn margins_at(
        &self,
        parameters: &Parameters,
        t: f64,
        external: &Wrench,
    ) -> Result<DisturbanceMargins, CapacityError> {
        let m = self.mechanics(t, external);
        disturbance_margins(
            &m.cables.structure,
            &m.wrench,
            parameters.tension_min,
            parameters.tension_max,
            self.margin_length,
            &self.sun_direction(t),
        )
    }
    /// The SPEC §11 capacity margin alone at any instant `t` (s) (cheaper than
    /// [`Mechanism::margins_at`]: no directional query), at `accuracy`
    /// ([`MarginAccuracy::Search`] only to locate a minimum). Allocation free.
    pub fn capacity_margin_at(
        &self,
        parameters: &Parameters,
        t: f64,
        external: &Wrench,
        accuracy: MarginAccuracy,
    ) -> Result<f64, CapacityError> {
        let (z, wrench) = self.zonotope_at(parameters, t, external, accuracy)?;
        Ok(z.margin(&wrench)?.value)
    }
    /// The margin along the Sun-following solar pressure (`e = −ŝ^b`, [`crate::model::margins`])
    /// alone at any instant `t` (s). Allocation free.
    pub fn solar_pressure_margin_at(
        &self,
        parameters: &Parameters,
        t: f64,
        external: &Wrench,
    ) -> Result<f64, CapacityError> {
        let (z, wrench) = self.zonotope_at(parameters, t, external, MarginAccuracy::Reported)?;
        // External force along e = −ŝ: the cables supply −e = +ŝ more.
        let (_, dir) = z.margins(&wrench, &[self.sun_direction(t)])?;
        Ok(dir[0].sigma)
    }
    /// The available wrench set at `t` (tension bounds of `parameters`, torque length R_1) and
    /// the wrench the cables must supply there.
    fn zonotope_at(
        &self,
        parameters: &Parameters,
        t: f64,
        external: &Wrench,
        accuracy: MarginAccuracy,
    ) -> Result<(WrenchZonotope<CABLE_COUNT>, Wrench), CapacityError> {
        let m = self.mechanics(t, external);
        let z = WrenchZonotope::with_accuracy(
            &m.cables.structure,
            parameters.tension_min,
            parameters.tension_max,
            WrenchNorm::new(self.margin_length)?,
            accuracy,
        )?;
        Ok((z, m.wrench))
    }
    /// The torque length of the margins' scaled wrench (SPEC §11: R_1, m).
    pub fn margin_length(&self) -> f64 {
        self.margin_length
    }
}
