//! The figure table of a day run: every SPEC §8 figure of `reference/spec8.toml` next to the
//! value measured on the run ([`DayFigures::table`]).

use std::fmt::Write as _;

use crate::analysis::{DayFigures, ReferenceFigure, spec8};

/// One line of [`DayFigures::table`].
#[derive(Debug, Clone, PartialEq)]
pub struct FigureRow {
    /// Quantity and unit.
    pub quantity: String,
    /// The paper's printed value (text, may be a bound or "—").
    pub paper: String,
    /// SPEC §8 exact value, as SPEC prints it ("—" when SPEC gives none).
    pub spec_exact: String,
    /// This run, analytic derivatives / direct measurement, formatted.
    pub this_run: String,
    /// SPEC §8 360 s forward-difference value, where SPEC lists one.
    pub spec_forward_difference: String,
    /// This run, forward differences, where SPEC lists a forward-difference figure.
    pub forward_difference: String,
    /// "yes" when this run's figures are within the test tolerance of SPEC's ("—" for rows
    /// without a reference).
    pub within_tolerance: String,
}

impl FigureRow {
    fn cells(&self) -> [&str; 7] {
        [
            &self.quantity,
            &self.paper,
            &self.spec_exact,
            &self.this_run,
            &self.spec_forward_difference,
            &self.forward_difference,
            &self.within_tolerance,
        ]
    }
}

fn reference_row(f: &ReferenceFigure, figures: &DayFigures) -> FigureRow {
    // Two digits more than SPEC prints.
    let measured = |v: f64| format!("{v:.*}", f.decimals + 2);
    let value = figures.value(f.id);
    let fd = f.forward_difference.and(figures.forward_difference(f.id));
    let within = f.check(value).is_ok() && fd.is_none_or(|v| f.check_forward_difference(v).is_ok());
    FigureRow {
        quantity: f.label(),
        paper: f.paper.clone(),
        spec_exact: f.format(f.exact),
        this_run: measured(value),
        spec_forward_difference: f
            .forward_difference
            .map(|v| f.format(v))
            .unwrap_or_default(),
        forward_difference: fd.map(measured).unwrap_or_default(),
        within_tolerance: if within { "yes" } else { "NO" }.to_string(),
    }
}

fn unreferenced_row(quantity: &str, this_run: String) -> FigureRow {
    FigureRow {
        quantity: quantity.to_string(),
        paper: "—".to_string(),
        spec_exact: "—".to_string(),
        this_run,
        spec_forward_difference: String::new(),
        forward_difference: String::new(),
        within_tolerance: "—".to_string(),
    }
}

impl DayFigures {
    /// The rows of [`DayFigures::table`]: one per figure of `reference/spec8.toml`, then the
    /// reserved cable length (Eq. 33), the infeasible steps, the largest residual and the
    /// winch power and energy figures (SPEC §12).
    pub fn rows(&self) -> Vec<FigureRow> {
        let mut rows: Vec<FigureRow> = spec8()
            .figures
            .iter()
            .map(|f| reference_row(f, self))
            .collect();
        rows.push(unreferenced_row(
            "reserved cable length, Eq. 33 (m)",
            format_figure(self.reserved_cable_length_m),
        ));
        rows.push(unreferenced_row(
            "infeasible steps",
            self.infeasible_samples.to_string(),
        ));
        rows.push(unreferenced_row(
            "max residual |J_b F − W| (N)",
            format_figure(self.max_residual_n),
        ));
        for (quantity, value) in [
            (
                "peak total winch power |Σ P_j| (W)",
                self.peak_winch_power_w,
            ),
            (
                "peak drawn winch power Σ max(P_j, 0) (W)",
                self.peak_winch_power_drawn_w,
            ),
            (
                "peak winch power of one cable |P_j| (W)",
                self.peak_cable_winch_power_w,
            ),
            ("winch energy ∫ Σ P_j dt (kJ)", self.winch_energy_j / 1e3),
            (
                "drawn winch energy ∫ Σ max(P_j, 0) dt (kJ)",
                self.winch_energy_drawn_j / 1e3,
            ),
        ] {
            rows.push(unreferenced_row(quantity, format_figure(value)));
        }
        rows
    }

    /// A plain-text table: quantity | paper | SPEC exact | this run | SPEC 360 s forward
    /// difference | this run's | within the test tolerance. The reference columns hold for the
    /// case of `reference/spec8.toml` (φ = 50°, θ = λ = 60°, 360 s steps, uniform gravity,
    /// F_min = 1 N).
    pub fn table(&self) -> String {
        let rows = self.rows();
        let headers = [
            "quantity",
            "paper",
            "SPEC exact",
            "this run",
            "SPEC fwd diff",
            "fwd diff",
            "within tol.",
        ];
        let mut width = headers.map(|h| h.chars().count());
        for r in &rows {
            for (w, s) in width.iter_mut().zip(r.cells()) {
                *w = (*w).max(s.chars().count());
            }
        }
        let mut out = String::new();
        let line = |out: &mut String, c: [&str; 7]| {
            let mut s = String::new();
            for (k, (cell, w)) in c.iter().zip(width).enumerate() {
                let pad = " ".repeat(w - cell.chars().count());
                if k == 0 {
                    let _ = write!(s, "{cell}{pad}");
                } else {
                    let _ = write!(s, " | {pad}{cell}");
                }
            }
            out.push_str(s.trim_end());
            out.push('\n');
        };
        line(&mut out, headers);
        let rule = width.map(|w| "-".repeat(w));
        line(&mut out, rule.each_ref().map(String::as_str));
        for r in &rows {
            line(&mut out, r.cells());
        }
        let _ = writeln!(
            out,
            "{} samples over {:.2} h; Eq. 32 (continuity) {}. Reference columns: {}.",
            self.samples,
            self.duration_h,
            if self.tension_continuous {
                "holds"
            } else {
                "does not hold"
            },
            spec8().case
        );
        out
    }
}

/// Four decimals for ordinary magnitudes, scientific for tiny or huge ones.
fn format_figure(v: f64) -> String {
    if v == 0.0 || (1e-3..1e6).contains(&v.abs()) {
        format!("{v:.4}")
    } else {
        format!("{v:.3e}")
    }
}

/// The SPEC §8 figures of `reference/spec8.toml` as the Markdown table of docs/figures.md's
/// "Reference figures" section (a test checks docs/figures.md holds exactly this text).
pub fn reference_markdown_table() -> String {
    let escape = |s: &str| s.replace('|', "\\|");
    let mut out = String::from(
        "| quantity | unit | paper | exact | 360 s forward difference | test tolerance | note |\n|---|---|---|---|---|---|---|\n",
    );
    for f in &spec8().figures {
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {} | ±{} | {} |",
            escape(&f.quantity),
            f.unit,
            escape(&f.paper),
            f.format(f.exact),
            f.forward_difference
                .map(|v| f.format(v))
                .unwrap_or_default(),
            f.format(f.tolerance),
            escape(f.note.as_deref().unwrap_or_default()),
        );
    }
    out
}
