//! The tension-strategy comparison of [`crate::analysis::compare`] as text: the Markdown
//! tables of docs/design.md and `omega-cable compare`, the per-instant tension
//! CSV.

use crate::analysis::compare::{StrategyFigures, StrategySweep};

/// The comparison as a Markdown table (docs/design.md).
pub fn markdown_table(rows: &[StrategyFigures]) -> String {
    let mut s = String::from(
        "| strategy | max \\|ΔF\\| (N) | max 2nd diff. (N) | tension range (N) | max \\|F − F*\\| (N) | RMS F − F* (N) | min headroom (N) | worst capacity margin (N) | all feasible | Eq. 32 | rate limit not held |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        s.push_str(&format!(
            "| {} | {:.3} | {:.3} | {:.2} – {:.2} | {:.2} | {:.2} | {:.2} | {} | {} | {} | {} |\n",
            r.strategy,
            r.max_step,
            r.max_second_difference,
            r.tension_min,
            r.tension_max,
            r.max_deviation,
            r.rms_deviation,
            r.min_headroom,
            r.worst_capacity_margin
                .map_or("n/a".to_string(), |m| format!("{m:.3}")),
            if r.all_feasible { "yes" } else { "no" },
            if r.eq32 { "**met**" } else { "no" },
            r.rate_limit_failures,
        ));
    }
    s
}

/// Per-instant tensions of every strategy as CSV: `time_s,<strategy>_cable<j>,…`.
pub fn tensions_csv(rows: &[StrategyFigures]) -> String {
    let mut s = String::from("time_s");
    for r in rows {
        for j in 1..=8 {
            s.push_str(&format!(",{}_cable{j}", r.strategy));
        }
    }
    s.push('\n');
    let n = rows.first().map_or(0, |r| r.times.len());
    for k in 0..n {
        s.push_str(&format!("{}", rows[0].times[k]));
        for r in rows {
            for x in &r.tensions[k] {
                s.push_str(&format!(",{x}"));
            }
        }
        s.push('\n');
    }
    s
}

/// The per-strategy sweeps as a Markdown table.
pub fn sweep_markdown_table(rows: &[StrategySweep]) -> String {
    let mut s = String::from(
        "| strategy | layouts | feasible all day | meet Eq. 32 | smoothest feasible layout (φ, θ, λ) | its max \\|ΔF\\| (N) | sweep time (s) |\n|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let (layout, step) = match r.smoothest {
            Some((phi, theta, lat, step)) => (
                format!("{phi:.2}°, {theta:.2}°, {lat:.2}°"),
                format!("{step:.3}"),
            ),
            None => ("none".to_string(), "n/a".to_string()),
        };
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {:.2} |\n",
            r.strategy, r.layouts, r.feasible, r.meets_eq32, layout, step, r.seconds
        ));
    }
    s
}
