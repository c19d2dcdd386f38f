//! The SPEC §8 reference figures, read from the one data file `reference/spec8.toml` (compiled
//! in): the paper's printed value, SPEC's exact and 360 s forward-difference values, the test
//! tolerance and the unit of every figure. Used by the figure table of a day run
//! (`DayFigures::table` in the report module), the tests and the docs/figures.md table check.

use std::sync::OnceLock;

use serde::Deserialize;

/// The data file, as checked in.
pub const SPEC8_TOML: &str = include_str!("../../reference/spec8.toml");

/// Which figure an entry of the data file is (`id`, snake_case in the file).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum FigureId {
    ConcentratorAlphaAmplitude,
    ConcentratorGammaAmplitude,
    Alpha1LagBehindGamma1,
    ConcentratorBetaAmplitude,
    ConcentratorMaxRateAlpha,
    ConcentratorMaxRateGamma,
    ConcentratorMaxAccAlpha,
    ConcentratorMaxAccGamma,
    ConcentratorMaxRateBeta,
    ConcentratorMaxAccBeta,
    PvMaxRateAlpha,
    PvMaxRateBeta,
    PvMaxAccBeta,
    PvMaxAccAlpha,
    PvMinRateGamma,
    PvMaxRateGamma,
    PvMaxAccGamma,
    MaxCableLength,
    MinCableLength,
    MaxLengthChange,
    MaxLengthRate,
    MinTension,
    MaxTension,
    MaxTensionStep,
    MaxTensionSecondDifference,
}

/// One figure of SPEC §8.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceFigure {
    /// Which figure.
    pub id: FigureId,
    /// Label, without the unit.
    pub quantity: String,
    /// Unit of `exact`, `forward_difference` and `tolerance` (°, °/h, °/h², h, m, m/h, N).
    pub unit: String,
    /// The paper's printed value (text: a value, a bound such as "≤ 2", or "—").
    pub paper: String,
    /// SPEC §8 exact value.
    pub exact: f64,
    /// SPEC §8 360 s forward-difference value, where SPEC gives one.
    pub forward_difference: Option<f64>,
    /// Digits after the point as SPEC prints the values.
    pub decimals: usize,
    /// Test tolerance (in `unit`).
    pub tolerance: f64,
    /// What SPEC says besides the value.
    pub note: Option<String>,
}

impl ReferenceFigure {
    /// `quantity (unit)`.
    pub fn label(&self) -> String {
        format!("{} ({})", self.quantity, self.unit)
    }
    /// `value` with this figure's printed digits.
    pub fn format(&self, value: f64) -> String {
        format!("{value:.*}", self.decimals)
    }
    /// `Err` with a message naming the figure when `measured` is farther than the tolerance
    /// from the exact value.
    pub fn check(&self, measured: f64) -> Result<(), String> {
        within(&self.label(), measured, self.exact, self.tolerance)
    }
    /// Like [`ReferenceFigure::check`] for the forward-difference value (`Err` when SPEC gives
    /// none).
    pub fn check_forward_difference(&self, measured: f64) -> Result<(), String> {
        match self.forward_difference {
            Some(fd) => within(
                &format!("{} forward difference", self.label()),
                measured,
                fd,
                self.tolerance,
            ),
            None => Err(format!(
                "{}: SPEC gives no forward difference",
                self.label()
            )),
        }
    }
}

fn within(what: &str, measured: f64, expected: f64, tolerance: f64) -> Result<(), String> {
    if (measured - expected).abs() <= tolerance {
        Ok(())
    } else {
        Err(format!(
            "{what}: expected {expected} ± {tolerance} but was {measured}"
        ))
    }
}

/// The parsed data file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Reference {
    /// The case the figures hold for (layout, step, gravity, F_min).
    pub case: String,
    /// Every figure, in the order of SPEC §8.
    #[serde(rename = "figure")]
    pub figures: Vec<ReferenceFigure>,
}

impl Reference {
    /// Parse a data file in the format of `reference/spec8.toml`.
    pub fn parse(text: &str) -> Result<Self, String> {
        toml::from_str(text).map_err(|e| e.to_string())
    }
    /// The entry of `id`.
    ///
    /// # Panics
    /// If the data file has no entry for `id` (a test checks it has one for every id).
    pub fn get(&self, id: FigureId) -> &ReferenceFigure {
        self.figures
            .iter()
            .find(|f| f.id == id)
            .unwrap_or_else(|| panic!("reference/spec8.toml has no figure {id:?}"))
    }
}

/// The SPEC §8 figures of `reference/spec8.toml`, parsed once.
///
/// # Panics
/// If the compiled-in data file does not parse (a unit test parses it).
pub fn spec8() -> &'static Reference {
    static REFERENCE: OnceLock<Reference> = OnceLock::new();
    REFERENCE.get_or_init(|| {
        Reference::parse(SPEC8_TOML).unwrap_or_else(|e| panic!("reference/spec8.toml: {e}"))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_data_file_parses_and_has_each_figure_once() {
        let r = spec8();
        for (i, f) in r.figures.iter().enumerate() {
            assert!(
                r.figures[i + 1..].iter().all(|g| g.id != f.id),
                "{:?} twice",
                f.id
            );
            assert!(f.tolerance > 0.0 && f.exact.is_finite(), "{f:?}");
        }
        assert_eq!(r.figures.len(), 25);
        assert_eq!(r.get(FigureId::PvMaxAccGamma).exact, 0.6819);
    }
}
