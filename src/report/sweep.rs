//! A finished sweep as files and text: `sweep.csv` ([`write_sweep_csv`]), the heat maps of
//! every criterion ([`sweep_heat_maps`]) and the summary printed by `omega-cable sweep`
//! ([`sweep_summary`]). The sweep itself and its ranking are [`crate::analysis`]'s.

use std::path::{Path, PathBuf};

use super::{HeatCell, plot_heat_map};
use crate::analysis::columns::{Cell, SWEEP_COLUMNS, SweepRow, places};
use crate::analysis::{
    LayoutClass, LayoutFigures, LayoutSummary, RankBy, SweepReport, TensionMaxNeed, instant_count,
};

/// Write one row per layout in grid order, the columns of
/// [`crate::analysis::SWEEP_COLUMNS`] (rejected layouts have empty figure cells and the reason
/// in `rejected`; the margin columns are empty when the sweep did not compute margins).
pub fn write_sweep_csv(path: &std::path::Path, report: &SweepReport) -> std::io::Result<()> {
    let n = report.layouts.len();
    let rank = places(&report.ranking, n);
    let robust_rank = places(&report.robust_ranking, n);
    let to_io = |e: csv::Error| std::io::Error::other(e.to_string());
    let mut w = csv::Writer::from_path(path).map_err(to_io)?;
    w.write_record(SWEEP_COLUMNS.iter().map(|c| c.name))
        .map_err(to_io)?;
    for (i, layout) in report.layouts.iter().enumerate() {
        let row = SweepRow {
            layout,
            rank: rank[i],
            robust_rank: robust_rank[i],
        };
        w.write_record(SWEEP_COLUMNS.iter().map(|c| match (c.cell)(&row) {
            Cell::Count(x) => x.to_string(),
            Cell::Real(x) => x.to_string(),
            Cell::Flag(x) => x.to_string(),
            Cell::Class(x) => x.label().to_string(),
            Cell::Text(x) => x.to_string(),
            Cell::Empty => String::new(),
        }))
        .map_err(to_io)?;
    }
    w.flush()
}

/// One line describing layout `s`: angles, class, Eq. 33, Eq. 30, Eq. 31, tension range.
pub fn describe_layout(s: &LayoutSummary) -> String {
    match (&s.figures, &s.rejected) {
        (Some(f), _) => format!(
            "φ = {:>6.2}°  θ = {:>6.2}°  λ = {:>6.2}°  {:<10}  Eq.33 {:>9.2} m  Eq.30 {:>8.4} N  Eq.31 {:>8.4} N  F {:>7.2}…{:>7.2} N{}{}",
            s.phi_deg,
            s.theta_deg,
            s.latitude_deg,
            match s.class {
                LayoutClass::MeetsEq32 => "meets32",
                LayoutClass::Feasible => "feasible",
                LayoutClass::Infeasible => "INFEAS.",
                LayoutClass::Rejected => "rejected",
            },
            f.reserved_cable_length_m,
            f.max_tension_step_n,
            f.max_tension_second_difference_n,
            f.min_tension_n,
            f.max_tension_n,
            match f.margins {
                Some(m) => format!(
                    "  margin {:>8.3} N  SRP {:>8.3} N  axis {:>7.3} N  ρ {:.3e} N/m",
                    m.min_capacity_margin_n,
                    m.min_solar_pressure_margin_n,
                    m.min_axis_margin_n(),
                    m.min_capacity_margin_n / f.reserved_cable_length_m
                ),
                None => String::new(),
            },
            if f.infeasible_steps > 0 {
                format!("  ({} infeasible steps)", f.infeasible_steps)
            } else {
                String::new()
            }
        ),
        (None, reason) => format!(
            "φ = {:>6.2}°  θ = {:>6.2}°  λ = {:>6.2}°  rejected: {}",
            s.phi_deg,
            s.theta_deg,
            s.latitude_deg,
            reason.as_deref().unwrap_or("?")
        ),
    }
}

/// The summary of `omega-cable sweep`: counts, the `top` best layouts, the Pareto front, where
/// the paper's layout stands, the files `written`. `threads` and `elapsed` describe the run.
pub fn sweep_summary(
    report: &SweepReport,
    elapsed: std::time::Duration,
    threads: usize,
    written: &[PathBuf],
    top: usize,
) -> String {
    let mut s = String::new();
    let delta1 = report.base_parameters.delta1;
    let delta2 = report.base_parameters.delta2;
    s.push_str(&format!(
        "omega-cable sweep: {} layouts ({} φ × {} θ × {} λ), {} steps of {} s each, {:.2} s on {} threads\n",
        report.layouts_total,
        report.grid.phi_deg.len(),
        report.grid.theta_deg.len(),
        report.grid.latitude_deg.len(),
        instant_count(report.step_s, report.days),
        report.step_s,
        elapsed.as_secs_f64(),
        threads
    ));
    s.push_str(&format!(
        "feasible at every step: {}; meeting Eq. 32 (δ1 = {delta1} N, δ2 = {delta2} N): {}; rejected by the model: {}\n",
        report.layouts_feasible, report.layouts_meeting_eq32, report.layouts_rejected
    ));
    if report.layouts_meeting_eq32 == 0 {
        match report.smallest_feasible_max_tension_step_n {
            Some(m) if m > delta1 => s.push_str(&format!(
                "No layout meets Eq. 32: the smallest max tension step (Eq. 30) of a layout feasible at every step is {m:.4} N > δ1 = {delta1} N; the ranking below is {}.\n",
                ranking_words(report.rank_by)
            )),
            Some(_) => s.push_str(&format!(
                "No layout meets Eq. 32: every layout feasible at every step with a max tension step ≤ δ1 = {delta1} N has a max second difference (Eq. 31) > δ2 = {delta2} N; the ranking below is {}.\n",
                ranking_words(report.rank_by)
            )),
            None => s.push_str("No layout is feasible at every step.\n"),
        }
    }
    if report.disturbance_force_n != [0.0; 3] || report.disturbance_srp_mode.is_some() {
        s.push_str(&format!(
            "disturbance at every step: constant force {:?} N{}; margins are on top of it\n",
            report.disturbance_force_n,
            match report.disturbance_srp_mode {
                Some(m) => format!(", SRP reaction mode {m} (paper's fixed Sun)"),
                None => String::new(),
            }
        ));
    }
    if let Some((i, f)) = report.largest_solar_pressure_carried {
        let l = &report.layouts[i];
        s.push_str(&format!(
            "largest constant Sun-following SRP force carried all day (min over the steps of the directional margin along −ŝ): {f:.3} N, by φ = {}°, θ = {}°, λ = {}°\n",
            l.phi_deg, l.theta_deg, l.latitude_deg
        ));
        let carrying = report
            .layouts
            .iter()
            .filter(|l| {
                l.figures.is_some_and(|x| {
                    x.feasible
                        && x.margins.is_some_and(|m| {
                            m.min_solar_pressure_margin_n >= SOLAR_PRESSURE_MODE2_N
                        })
                })
            })
            .count();
        s.push_str(&format!(
            "layouts carrying the 32.23 N solar pressure of SPEC §10 (mode 2) all day with F_min = {} N, F_max = {} N: {carrying}\n",
            report.base_parameters.tension_min, report.base_parameters.tension_max
        ));
    }
    s.push_str(&format!(
        "\ntop {} layouts ({}):\n",
        report.ranking.len().min(top),
        match report.rank_by {
            RankBy::Lightweight => "feasible and Eq. 32 first, then lightest by Eq. 33",
            RankBy::Robust => "robust: largest worst-case capacity margin per metre of cable, ρ = min_t s / Σ_j max_t L_j",
        }
    ));
    for (rank, &i) in report.ranking.iter().take(top).enumerate() {
        s.push_str(&format!(
            "  #{:<4} {}\n",
            rank + 1,
            describe_layout(&report.layouts[i])
        ));
    }
    s.push_str(&format!(
        "\nPareto front, continuity (Eq. 30) vs lightweight (Eq. 33), {} layouts{}:\n",
        report.pareto_front.len(),
        if report.pareto_front.len() > 10 {
            ", first 10"
        } else {
            ""
        }
    ));
    for &i in report.pareto_front.iter().take(10) {
        s.push_str(&format!("  {}\n", describe_layout(&report.layouts[i])));
    }
    if !report.robust_pareto_front.is_empty() {
        s.push_str(&format!(
            "\nPareto front, lightweight (Eq. 33) vs worst-case margin vs continuity (Eq. 30), {} layouts{}:\n",
            report.robust_pareto_front.len(),
            if report.robust_pareto_front.len() > 10 {
                ", first 10"
            } else {
                ""
            }
        ));
        for &i in report.robust_pareto_front.iter().take(10) {
            s.push_str(&format!("  {}\n", describe_layout(&report.layouts[i])));
        }
    }
    match report.paper_layout {
        Some((i, rank)) => s.push_str(&format!(
            "\nthe paper's layout (50°, 60°, λ 60°): rank {rank} of {}{}\n  {}\n",
            report.layouts_total,
            if report.pareto_front.contains(&i) {
                ", on the Pareto front"
            } else {
                ", not on the Pareto front"
            },
            describe_layout(&report.layouts[i])
        )),
        None => s.push_str("\nthe paper's layout (50°, 60°, λ 60°) is not on this grid.\n"),
    }
    s.push_str("\nwritten:\n");
    for w in written {
        s.push_str(&format!("  {}\n", w.display()));
    }
    s
}

fn ranking_words(rank_by: RankBy) -> &'static str {
    match rank_by {
        RankBy::Lightweight => "by feasibility, then lightweight (Eq. 33)",
        RankBy::Robust => "robust: by worst-case capacity margin per metre of cable",
    }
}

/// |W_ext| of SPEC §10 reaction mode 2 with the default optics: P π R_1² (N).
pub const SOLAR_PRESSURE_MODE2_N: f64 = 4.56e-6 * std::f64::consts::PI * 1500.0 * 1500.0;

/// The smallest F_max answers as text lines.
pub fn describe_tension_max_needs(needs: &[TensionMaxNeed], force: f64, min: f64) -> String {
    let mut s = format!(
        "\nsmallest tensionMax carrying a constant {force:.3} N Sun-following force all day (F_min = {min} N; the target F* plays no part in feasibility):\n"
    );
    for n in needs {
        let (p, t, l) = n.angles_deg;
        s.push_str(&format!(
            "  φ = {p:>6.2}°  θ = {t:>6.2}°  λ = {l:>6.2}°  {}\n",
            match n.tension_max_n {
                Some(x) => format!("tensionMax ≥ {x:.2} N"),
                None => "no tensionMax up to 1e9 N carries it".to_string(),
            }
        ));
    }
    s
}

/// One heat map per criterion (and per λ when the grid has several) in `out`; the paths
/// written, or the path that failed and why.
pub fn sweep_heat_maps(
    out: &Path,
    report: &SweepReport,
) -> Result<Vec<PathBuf>, (PathBuf, String)> {
    type Pick = fn(&LayoutFigures) -> f64;
    // (file stem, title, colour-bar label, value, meaningful for layouts infeasible somewhere)
    let mut criteria: Vec<(&str, &str, &str, Pick, bool)> = vec![
        (
            "lightweight",
            "lightweight (Eq. 33): reserved cable length",
            "Σ_j max_t L_j (m)",
            |f| f.reserved_cable_length_m,
            true,
        ),
        (
            "max_tension_step",
            "continuity (Eq. 30): max tension step",
            "max |ΔF| per step (N)",
            |f| f.max_tension_step_n,
            false,
        ),
        (
            "max_tension_second_difference",
            "continuity (Eq. 31): max tension second difference",
            "max |Δ²F| (N)",
            |f| f.max_tension_second_difference_n,
            false,
        ),
        (
            "max_tension",
            "largest tension over the day",
            "max F (N)",
            |f| f.max_tension_n,
            false,
        ),
        (
            "infeasible_steps",
            "tension feasibility: infeasible steps",
            "steps without a bounded solution",
            |f| f.infeasible_steps as f64,
            true,
        ),
    ];
    let has_margins = report
        .layouts
        .iter()
        .any(|s| s.figures.is_some_and(|f| f.margins.is_some()));
    if has_margins {
        criteria.push((
            "capacity_margin",
            "worst-case capacity margin (SPEC §11) over the day",
            "min_t s (N)",
            |f| f.margins.map_or(f64::NAN, |m| m.min_capacity_margin_n),
            true,
        ));
        criteria.push((
            "solar_pressure_margin",
            "largest Sun-following force carried all day",
            "min_t margin along −ŝ (N)",
            |f| {
                f.margins
                    .map_or(f64::NAN, |m| m.min_solar_pressure_margin_n)
            },
            false,
        ));
    }
    let g = &report.grid;
    let (nt, nl) = (g.theta_deg.len(), g.latitude_deg.len());
    let mut written = Vec::new();
    for (il, &lat) in g.latitude_deg.iter().enumerate() {
        // Best layout at this latitude.
        let best = report
            .ranking
            .iter()
            .copied()
            .find(|&i| i % nl == il && report.layouts[i].figures.is_some());
        for &(name, title, desc, pick, infeasible_meaningful) in &criteria {
            let file = if nl > 1 {
                format!("sweep_{name}_lat{lat}.png")
            } else {
                format!("sweep_{name}.png")
            };
            let path = out.join(file);
            let cells: Vec<HeatCell> = (0..g.phi_deg.len() * nt)
                .map(|k| {
                    let s = &report.layouts[k * nl + il];
                    match s.figures {
                        Some(f) if !f.feasible && !infeasible_meaningful => HeatCell::Excluded,
                        Some(f) => HeatCell::Value {
                            value: pick(&f),
                            marked: !f.feasible,
                        },
                        None => HeatCell::Missing,
                    }
                })
                .collect();
            let mut highlights = vec![(50.0, 60.0, "paper (φ 50°, θ 60°)".to_string())];
            if let Some(b) = best {
                let s = &report.layouts[b];
                highlights.push((
                    s.phi_deg,
                    s.theta_deg,
                    format!("rank 1 (φ {}°, θ {}°)", s.phi_deg, s.theta_deg),
                ));
            }
            let full_title = format!("{title} — λ = {lat}°, {} s steps", report.step_s);
            plot_heat_map(
                &path,
                &full_title,
                "φ: antenna attachment angle (°)",
                "θ: concentrator attachment azimuth (°)",
                &g.phi_deg,
                &g.theta_deg,
                &cells,
                desc,
                &highlights,
            )
            .map_err(|e| (path.clone(), e.to_string()))?;
            written.push(path);
        }
    }
    Ok(written)
}
