//! **The one input table** ([`INPUTS`]) and the [`Inputs`] a model evaluation consumes.
//!
//! The FMU's inputs, in the order of the flat input vector the FMI instance stores
//! (`[externalForce; externalTorque; cableTemperature]`, [`INPUT_COUNT`] values):
//! - W_ext = [`externalForce[1..3]`; `externalTorque[1..3]`] (N, N·m), body frame b, about
//!   O_b, acting on the concentrator + PV system (SPEC §5, §9); start 0;
//! - `cableTemperature[1..8]` (K): the temperature T_j of each cable (SPEC §12), **one value
//!   per cable** so a thermal model can heat the sunlit cables and not the shaded ones (connect
//!   one signal to all eight for a common temperature); start 293.15 K, the default reference
//!   temperature `referenceTemperature`, so an unconnected input leaves ΔT = 0 at the default
//!   parameters. The temperatures enter only the unstretched lengths (and their rates); the
//!   tensions do not depend on them. Admissible: (0, 1000] K
//!   ([`super::parameters::TEMPERATURE_RANGE`], checked by `fmi2SetReal`).
//!
//! Adding an input: one [`InputSpec`] entry (offset = the previous entry's offset + length), a
//! field of [`Inputs`] filled in [`Inputs::from_vector`], and its use in the pipeline.

use super::parameters::{Influence, Parameters, Range, TEMPERATURE_RANGE};
use super::units::Unit;
use super::{CABLE_COUNT, Wrench};

/// One entry of the input table.
#[derive(Debug, Clone, Copy)]
pub struct InputSpec {
    /// FMI name; `#` = 1-based component.
    pub fmi_name: &'static str,
    pub unit: Unit,
    /// Offset of the first component in the flat input vector.
    pub offset: usize,
    pub len: usize,
    pub value_reference: u32,
    /// Start value of every component (the value after `fmi2Instantiate`).
    pub start: f64,
    /// Admissible values (FMI `min`/`max`; `fmi2SetReal` rejects others).
    pub range: Range,
    /// The lowest output level it reaches: `Wrench` (the tensions and everything after them)
    /// or `Temperature` (only the unstretched lengths and their rates). See [`input_reaches`].
    pub influence: Influence,
    /// Description; `@` = body axis, `#` = 1-based component.
    pub description: &'static str,
}

/// Number of scalar inputs (length of the flat input vector).
pub const INPUT_COUNT: usize = 6 + CABLE_COUNT;

/// Every input, in FMI `ModelVariables` order. **The one declaration of each input.**
pub static INPUTS: [InputSpec; 3] = [
    InputSpec {
        fmi_name: "externalForce[#]",
        unit: Unit::Newton,
        offset: 0,
        len: 3,
        value_reference: 100,
        start: 0.0,
        range: Range::ANY,
        influence: Influence::Wrench,
        description: "External force on concentrator + PV, @ component",
    },
    InputSpec {
        fmi_name: "externalTorque[#]",
        unit: Unit::NewtonMetre,
        offset: 3,
        len: 3,
        value_reference: 103,
        start: 0.0,
        range: Range::ANY,
        influence: Influence::Wrench,
        description: "External torque about O_b, @ component",
    },
    InputSpec {
        fmi_name: "cableTemperature[#]",
        unit: Unit::Kelvin,
        offset: 6,
        len: CABLE_COUNT,
        value_reference: 106,
        start: 293.15,
        range: TEMPERATURE_RANGE,
        influence: Influence::Temperature,
        description: "Temperature T_# of cable # for its thermal strain alpha_T (T_# - T_ref) (SPEC 12)",
    },
];

/// The input table entry and component of flat input index `i`.
pub fn input_component(i: usize) -> Option<(&'static InputSpec, usize)> {
    INPUTS
        .iter()
        .find(|s| (s.offset..s.offset + s.len).contains(&i))
        .map(|s| (s, i - s.offset))
}

/// Does flat input `i` reach an output whose table entry `depends_on` `level`? The external
/// wrench reaches the `Wrench` and `Temperature` outputs, the cable temperatures only the
/// `Temperature` ones (the unstretched lengths and rates); `Attitude`/`Geometry` outputs
/// depend on no input.
pub fn input_reaches(i: usize, level: Influence) -> bool {
    matches!(level, Influence::Wrench | Influence::Temperature)
        && input_component(i).is_some_and(|(s, _)| s.influence <= level)
}

/// Is `x` admissible for flat input `i`? (finite and in the entry's range).
pub fn input_admissible(i: usize, x: f64) -> bool {
    input_component(i).is_some_and(|(s, _)| s.range.contains(x))
}

/// The flat input vector after `fmi2Instantiate`: every component at its start value.
pub fn start_vector() -> [f64; INPUT_COUNT] {
    let mut v = [0.0; INPUT_COUNT];
    for spec in INPUTS.iter() {
        for slot in v.iter_mut().skip(spec.offset).take(spec.len) {
            *slot = spec.start;
        }
    }
    v
}

/// What one evaluation consumes besides time: the external wrench and the cable temperatures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// W_ext = [F_ext; T_ext] (N, N·m), body frame, about O_b.
    pub external: Wrench,
    /// T_j (K), cable by cable.
    pub cable_temperatures: [f64; CABLE_COUNT],
}

impl Inputs {
    /// `external` with every cable at the reference temperature of `parameters` (ΔT = 0).
    pub fn at_reference(parameters: &Parameters, external: Wrench) -> Self {
        Self {
            external,
            cable_temperatures: [parameters.reference_temperature; CABLE_COUNT],
        }
    }
    /// From the flat input vector (the layout of [`INPUTS`]).
    pub fn from_vector(v: &[f64; INPUT_COUNT]) -> Self {
        let mut cable_temperatures = [0.0; CABLE_COUNT];
        cable_temperatures.copy_from_slice(&v[6..]);
        Self {
            external: Wrench::from_column_slice(&v[..6]),
            cable_temperatures,
        }
    }
}

/// The input table as Markdown (docs/variables.md): FMI name, unit, start, range, description.
/// Generated; a test compares docs/variables.md's copy.
pub fn markdown_table() -> String {
    let mut out =
        String::from("| FMI name | unit | start | range | description |\n|---|---|---|---|---|\n");
    for spec in INPUTS.iter() {
        let edge = super::units::EdgeUnit {
            unit: spec.unit,
            display: None,
        };
        let range = spec.range.text(edge).replace("in ", "");
        out.push_str(&format!(
            "| `{}` | {} | {} | {} | {} |\n",
            spec.fmi_name.replace('#', &format!("1..{}", spec.len)),
            spec.unit.symbol(),
            spec.start,
            range,
            spec.description
                .replace('#', "j")
                .replace('@', "X_b/Y_b/Z_b")
                .replace('|', "\\|"),
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_tile_the_input_vector_and_value_references_are_consecutive() {
        let mut next = 0;
        let mut vr = INPUTS[0].value_reference;
        for s in INPUTS.iter() {
            assert_eq!(s.offset, next, "{}", s.fmi_name);
            assert_eq!(s.value_reference, vr, "{}", s.fmi_name);
            next += s.len;
            vr += s.len as u32;
        }
        assert_eq!(next, INPUT_COUNT);
        let p = Parameters::default();
        assert_eq!(
            Inputs::from_vector(&start_vector()),
            Inputs::at_reference(&p, Wrench::zeros()),
            "start values: no wrench, every cable at the default T_ref"
        );
        assert!(input_admissible(6, 1000.0) && !input_admissible(6, 0.0));
        assert!(!input_admissible(13, 1000.1) && !input_admissible(INPUT_COUNT, 1.0));
        assert!(input_admissible(0, -1e9) && !input_admissible(0, f64::NAN));
    }
}
