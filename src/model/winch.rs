//! Winch commands and power (SPEC §12): what each of the eight winches must pay out, and the
//! mechanical power it delivers.
//!
//! # Unstretched length (the winch command)
//! A cable of unstretched length L0_j (measured at the reference temperature T_ref, no load)
//! spans the geometric length L_j (Eq. 17) under tension F_j and temperature T_j when
//!
//! L_j = L0_j (1 + F_j/EA) (1 + α_T (T_j − T_ref)),
//!
//! Hooke's law with axial stiffness EA (N, parameter `cableStiffness`, one value for every
//! cable; the default, the largest finite double, is a rigid cable) times the thermal strain
//! with expansion coefficient α_T (1/K, `thermalExpansion`, default 0) about T_ref
//! (`referenceTemperature`, default 293.15 K); T_j is the input `cableTemperature[j]`. So
//!
//! L0_j = L_j / (s_E s_T),  s_E = 1 + F_j/EA,  s_T = 1 + α_T (T_j − T_ref)
//!
//! (`cable[j].unstretchedLength`). With the defaults s_E = 1 and s_T = 1 exactly (F/EA is
//! below half an ulp of 1), so L0_j = L_j bit for bit.
//!
//! # Its rate
//! dL0_j/dt = L̇_j/(s_E s_T) − L0_j [ (Ḟ_j/EA)/s_E + α_T Ṫ_j/s_T ]
//! (`cable[j].unstretchedLengthRate`), where
//! - L̇_j is the **analytic** length rate (Eq. 23 corrected, exact at the instant);
//! - Ḟ_j is the **backward difference between communication points**,
//!   (F_j(t_k) − F_j(t_{k−1}))/(t_k − t_{k−1}): the allocation (Eq. 29) is only piecewise
//!   smooth in time (active tension bounds switch), so no analytic rate exists in general;
//! - Ṫ_j is the backward difference of the temperature inputs between communication points
//!   (an FMI 2.0 co-simulation FMU is not given input derivatives).
//!
//! Both differences are 0 at the first communication point. They lag by half a step, which
//! matters little: at the paper's day F changes by at most 5.25 N per 360 s, so with a
//! realistic EA ≈ 1e7 N the tension term is ~1e-4 of L̇. With the defaults (EA = f64::MAX,
//! α_T = 0) the rate is L̇_j exactly: Ḟ/EA would be subnormal and is taken as 0
//! (`elastic_strain_rate`). The differences live in [`super::CriteriaMonitor`] (they survive FMU state
//! save/restore).
//!
//! # Winch power
//! P_j = −F_j L̇_j (`cable[j].winchPower`, W): **positive when the winch reels in against the
//! tension** (L̇_j < 0, the winch does work on the cable), negative when it pays out and the
//! tension drives it (braking, regeneration possible). L̇_j is the geometric rate of SPEC §12
//! (for an elastic cable the drum speed differs by the elastic stretch rate, a second-order
//! term not included). Totals: `winchPower` = Σ_j P_j and `winchPowerDrawn` = Σ_j max(P_j, 0)
//! (motors without regeneration). Since L̇ = −J_bᵀ q̇, Σ_j P_j = (J_b F)·q̇ = W·q̇: under the
//! default uniform gravity W ≡ 0, so the total is zero to round-off — the winches only pass
//! energy between each other — while the drawn power is not.
//!
//! # Energies
//! Running since the start of the run (the first communication point), trapezoid rule over the
//! communication points, any spacing: E_k = E_{k−1} + (t_k − t_{k−1})(P_{k−1} + P_k)/2 for
//! `winchEnergy` (∫ Σ_j P_j dt, signed) and the same on Σ_j max(P_j, 0) for
//! `winchEnergyDrawn` (≥ 0, ≥ the signed energy). Kept in [`super::CriteriaMonitor`].

use super::CABLE_COUNT;
use super::parameters::Parameters;

/// Hooke factor s_E = 1 + F/EA.
pub fn elastic_factor(parameters: &Parameters, tension: f64) -> f64 {
    1.0 + tension / parameters.cable_stiffness
}

/// Thermal factor s_T = 1 + α_T (T − T_ref).
pub fn thermal_factor(parameters: &Parameters, temperature: f64) -> f64 {
    1.0 + parameters.thermal_expansion * (temperature - parameters.reference_temperature)
}

/// L0 = L / ((1 + F/EA)(1 + α_T (T − T_ref))) (m).
pub fn unstretched_length(
    parameters: &Parameters,
    length: f64,
    tension: f64,
    temperature: f64,
) -> f64 {
    length / (elastic_factor(parameters, tension) * thermal_factor(parameters, temperature))
}

/// dL0/dt from L, L̇ (m, m/s), F, Ḟ (N, N/s), T, Ṫ (K, K/s).
pub fn unstretched_length_rate(
    parameters: &Parameters,
    (length, length_rate): (f64, f64),
    (tension, tension_rate): (f64, f64),
    (temperature, temperature_rate): (f64, f64),
) -> f64 {
    let s_e = elastic_factor(parameters, tension);
    let s_t = thermal_factor(parameters, temperature);
    let l0 = length / (s_e * s_t);
    length_rate / (s_e * s_t)
        - l0 * (elastic_strain_rate(parameters, tension_rate) / s_e
            + parameters.thermal_expansion * temperature_rate / s_t)
}

/// Ḟ/EA (1/s), or exactly 0 when that quotient is below the smallest normal double (as with
/// the rigid default EA = f64::MAX, where |Ḟ| < 4 N/s gives a subnormal): the term is then
/// below 2.3e-308 L0 m/s, nothing next to L̇, and subnormal arithmetic costs ≈ 100× the
/// normal one (it was a tenth of the FMU step).
fn elastic_strain_rate(parameters: &Parameters, tension_rate: f64) -> f64 {
    let stiffness = parameters.cable_stiffness;
    if tension_rate.abs() < f64::MIN_POSITIVE * stiffness {
        0.0
    } else {
        tension_rate / stiffness
    }
}

/// P_j = −F_j L̇_j (W), positive when winch j reels in against the tension.
pub fn winch_powers(
    tensions: &[f64; CABLE_COUNT],
    length_rates: &[f64; CABLE_COUNT],
) -> [f64; CABLE_COUNT] {
    std::array::from_fn(|j| -tensions[j] * length_rates[j])
}

/// (Σ_j P_j, Σ_j max(P_j, 0)) (W).
pub fn power_totals(powers: &[f64; CABLE_COUNT]) -> (f64, f64) {
    (powers.iter().sum(), powers.iter().map(|p| p.max(0.0)).sum())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_leave_the_length_and_its_rate_untouched() {
        let p = Parameters::default();
        for (l, ld, f, fd) in [(1339.02, -0.0118, 289.3, 0.0146), (1049.9, 0.0, 1.0, -3.0)] {
            assert_eq!(unstretched_length(&p, l, f, 293.15), l);
            // Ḟ/EA would be subnormal with EA = f64::MAX: taken as 0, so the rate is L̇ bit
            // for bit, L̇ = 0 included
            let rate = unstretched_length_rate(&p, (l, ld), (f, fd), (293.15, 0.5));
            assert_eq!(rate, ld);
        }
        // From |Ḟ| ≥ 4 N/s the quotient is a normal double again and is kept.
        assert_eq!(elastic_strain_rate(&p, 3.9), 0.0);
        assert_eq!(elastic_strain_rate(&p, 4.0), 4.0 / f64::MAX);
        let stiff = Parameters {
            cable_stiffness: 1e7,
            ..p
        };
        assert_eq!(elastic_strain_rate(&stiff, 1e-3), 1e-10);
    }

    #[test]
    fn power_sign_reeling_in_against_tension_is_positive() {
        let mut f = [4.0; CABLE_COUNT];
        let mut ld = [-0.25; CABLE_COUNT]; // every cable shortening
        let p = winch_powers(&f, &ld);
        assert!(p.iter().all(|&x| x == 1.0));
        ld[0] = 0.5; // cable 1 pays out: the tension drives its winch
        f[0] = 2.0;
        let p = winch_powers(&f, &ld);
        assert_eq!(p[0], -1.0);
        assert_eq!(power_totals(&p), (6.0, 7.0));
    }
}
