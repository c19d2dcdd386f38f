//! Reading every output declared in `modelDescription.xml` ([`OutputReader`], [`Sample`])
//! and fixed-step runs ([`run_fixed`]).

use std::collections::HashMap;
use std::sync::Arc;

use crate::{Instance, ModelDescription, Result, VariableType};

#[derive(Debug)]
struct OutputNames {
    reals: Vec<String>,
    booleans: Vec<String>,
    index: HashMap<String, usize>,
}

/// Reads every Real and Boolean output declared in `modelDescription.xml` (document order).
#[derive(Debug, Clone)]
pub struct OutputReader {
    real_vrs: Vec<u32>,
    boolean_vrs: Vec<u32>,
    names: Arc<OutputNames>,
}

/// The outputs at one communication point.
#[derive(Debug, Clone)]
pub struct Sample {
    /// The communication point (s).
    pub time: f64,
    /// Real outputs in the order of [`Sample::real_names`].
    pub reals: Vec<f64>,
    /// Boolean outputs in the order of [`Sample::boolean_names`].
    pub booleans: Vec<bool>,
    names: Arc<OutputNames>,
}

impl PartialEq for Sample {
    fn eq(&self, other: &Sample) -> bool {
        self.time.to_bits() == other.time.to_bits()
            && self.reals.len() == other.reals.len()
            && self
                .reals
                .iter()
                .zip(&other.reals)
                .all(|(a, b)| a.to_bits() == b.to_bits())
            && self.booleans == other.booleans
            && self.names.reals == other.names.reals
            && self.names.booleans == other.names.booleans
    }
}

impl Sample {
    /// A Real output by name.
    pub fn real(&self, name: &str) -> Option<f64> {
        let &i = self.names.index.get(name)?;
        self.names
            .reals
            .get(i)
            .filter(|n| *n == name)
            .and_then(|_| self.reals.get(i).copied())
    }

    /// A Boolean output by name.
    pub fn boolean(&self, name: &str) -> Option<bool> {
        let &i = self.names.index.get(name)?;
        self.names
            .booleans
            .get(i)
            .filter(|n| *n == name)
            .and_then(|_| self.booleans.get(i).copied())
    }

    /// Names of the Real outputs, in the order of [`Sample::reals`].
    pub fn real_names(&self) -> &[String] {
        &self.names.reals
    }

    /// Names of the Boolean outputs, in the order of [`Sample::booleans`].
    pub fn boolean_names(&self) -> &[String] {
        &self.names.booleans
    }
}

impl OutputReader {
    /// The Real and Boolean outputs of this model description.
    pub fn new(md: &ModelDescription) -> OutputReader {
        let (mut real_vrs, mut boolean_vrs) = (Vec::new(), Vec::new());
        let mut names = OutputNames {
            reals: Vec::new(),
            booleans: Vec::new(),
            index: HashMap::new(),
        };
        for v in md.outputs() {
            let (vrs, list) = match v.var_type {
                VariableType::Real => (&mut real_vrs, &mut names.reals),
                VariableType::Boolean => (&mut boolean_vrs, &mut names.booleans),
                _ => continue,
            };
            names.index.insert(v.name.clone(), list.len());
            vrs.push(v.value_reference);
            list.push(v.name.clone());
        }
        OutputReader {
            real_vrs,
            boolean_vrs,
            names: Arc::new(names),
        }
    }

    /// Names of the Real outputs read.
    pub fn real_names(&self) -> &[String] {
        &self.names.reals
    }

    /// Read the outputs of `inst` at communication point `time`.
    pub fn read(&self, inst: &Instance<'_>, time: f64) -> Result<Sample> {
        Ok(Sample {
            time,
            reals: inst.get_reals(&self.real_vrs)?,
            booleans: inst.get_booleans(&self.boolean_vrs)?,
            names: Arc::clone(&self.names),
        })
    }
}

/// Run `[t0, t0 + n h]` with fixed steps from an initialized instance: the outputs at every
/// communication point including `t0`.
pub fn run_fixed(
    inst: &Instance<'_>,
    reader: &OutputReader,
    t0: f64,
    h: f64,
    n: usize,
) -> Result<Vec<Sample>> {
    let mut out = Vec::with_capacity(n + 1);
    out.push(reader.read(inst, t0)?);
    for k in 0..n {
        let t = t0 + k as f64 * h;
        inst.do_step(t, h)?;
        out.push(reader.read(inst, t0 + (k + 1) as f64 * h)?);
    }
    Ok(out)
}

/// Run a Model Exchange instance without continuous states, initialized by
/// [`Instance::initialize_model_exchange`], over `[t0, t0 + n h]`: at every point
/// `fmi2SetTime`, `fmi2CompletedIntegratorStep` ([`Instance::me_step`]), then the outputs; the
/// first sample is at `t0`. This importer does not integrate: an FMU with continuous states
/// rejects the empty state vectors.
pub fn run_model_exchange(
    inst: &Instance<'_>,
    reader: &OutputReader,
    t0: f64,
    h: f64,
    n: usize,
) -> Result<Vec<Sample>> {
    // nx = 0 and nz = 0: the state and indicator vectors are empty (and the FMU checks it)
    inst.continuous_states(0)?;
    inst.event_indicators(0)?;
    let mut out = Vec::with_capacity(n + 1);
    out.push(reader.read(inst, t0)?);
    for k in 1..=n {
        let t = t0 + k as f64 * h;
        inst.derivatives(0)?;
        inst.set_continuous_states(&[])?;
        inst.me_step(t)?;
        out.push(reader.read(inst, t)?);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tests::XML;

    #[test]
    fn output_reader_splits_reals_and_booleans_by_name() {
        let md = ModelDescription::parse(XML).unwrap();
        let reader = OutputReader::new(&md);
        assert_eq!(reader.real_vrs, [3]);
        assert_eq!(reader.boolean_vrs, [4]);
        let s = Sample {
            time: 1.0,
            reals: vec![2.5],
            booleans: vec![true],
            names: Arc::clone(&reader.names),
        };
        assert_eq!(s.real("y"), Some(2.5));
        assert_eq!(s.boolean("ok"), Some(true));
        assert_eq!(s.real("ok"), None, "a Boolean is not a Real");
        assert_eq!(s.boolean("y"), None);
        assert_eq!(s.real("p"), None, "parameters are not outputs");
    }
}
