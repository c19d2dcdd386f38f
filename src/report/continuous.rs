//! Text of the continuous-time worst cases of a day ([`crate::analysis::continuous`]), printed
//! by `omega-cable day`.

use crate::analysis::continuous::{ContinuousDay, SINGULAR_RATIO};

fn hours(t: f64) -> f64 {
    t / 3600.0
}

/// The summary lines: the continuous worst capacity and Sun-following margins next to the
/// sampled ones, the certified lower bound, and one line per singular instant with its lost
/// wrench direction.
pub fn continuous_summary(day: &ContinuousDay) -> String {
    let mut s = String::new();
    if let Some(c) = day.min_capacity() {
        s.push_str(&format!(
            "Between the steps (located to 1 ms): worst capacity margin {:.3e} N at t = {:.4} h (sampled minimum {:.4} N)",
            c.value,
            hours(c.time_s),
            day.sampled_min_capacity_n
        ));
        if let Some(srp) = day.min_directional(0) {
            let sampled = day.directional[0]
                .iter()
                .map(|m| m.sampled_value)
                .fold(f64::INFINITY, f64::min);
            s.push_str(&format!(
                "; largest Sun-following force carried at every instant {:.3e} N at t = {:.4} h (sampled {:.4} N)",
                srp.value,
                hours(srp.time_s),
                sampled
            ));
        }
        s.push_str(&format!(
            ".\n  Lipschitz bound: the capacity margin changes by at most {:.3} N/s, so no minimum the bracketing missed lies below {:.3} N on this grid.\n",
            day.lipschitz_n_per_s, day.capacity_lower_bound_n
        ));
    }
    if day.singular.is_empty() {
        s.push_str(&format!(
            "Singular instants (σ_min/σ_max of the scaled J_b < {SINGULAR_RATIO:e}): none.\n"
        ));
    } else {
        s.push_str(&format!(
            "Singular instants (σ_min/σ_max of the scaled J_b < {SINGULAR_RATIO:e}), lost wrench direction (F, T/R_1):\n"
        ));
        for i in &day.singular {
            let f = i.lost_force;
            let t = i.lost_torque_per_r1;
            s.push_str(&format!(
                "  t = {:.6} h ({:.3} s): σ_min/σ_max {:.2e}, F ({:+.4}, {:+.4}, {:+.4}), T/R_1 ({:+.4}, {:+.4}, {:+.4})\n",
                hours(i.time_s),
                i.time_s,
                i.ratio,
                f[0],
                f[1],
                f[2],
                t[0],
                t[1],
                t[2]
            ));
        }
    }
    s
}

/// The curves of [`plot_dip`]: the capacity and Sun-following margins (N) at fine instants
/// and at the samples, and the refined minima `(t s, value N)`.
#[derive(Debug, Clone, Default)]
pub struct DipProfile {
    /// `(t s, capacity N, Sun-following N)` at fine instants.
    pub fine: Vec<(f64, f64, f64)>,
    /// The same at the samples of the run's grid.
    pub samples: Vec<(f64, f64, f64)>,
    /// Refined minima of the capacity margin in the window.
    pub minima: Vec<(f64, f64)>,
}

/// PNG of the margins over a window near a singular instant: the continuous curves, the
/// samples marked (what a run at its step sees), the refined minima.
pub fn plot_dip(
    path: &std::path::Path,
    title: &str,
    profile: &DipProfile,
) -> Result<(), Box<dyn std::error::Error>> {
    use super::plot::{FONT, register_font};
    use plotters::prelude::*;
    register_font()?;
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let h = |t: f64| t / 3600.0;
    let (x0, x1) = match (profile.fine.first(), profile.fine.last()) {
        (Some(a), Some(b)) if b.0 > a.0 => (h(a.0), h(b.0)),
        _ => (0.0, 1.0),
    };
    let ymax = profile
        .fine
        .iter()
        .map(|p| p.1.max(p.2))
        .fold(0.0_f64, f64::max)
        * 1.08;
    let root = BitMapBackend::new(path, (1100, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FONT, 20))
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, 0.0..ymax.max(1e-3))?;
    chart
        .configure_mesh()
        .x_desc("time (h)")
        .y_desc("margin (N)")
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    let red = RGBColor(214, 39, 40);
    let blue = RGBColor(31, 119, 180);
    for (label, color, pick) in [
        ("capacity margin s(t), continuous", red, 0),
        ("Sun-following SRP margin, continuous", blue, 1),
    ] {
        let value = move |p: &(f64, f64, f64)| if pick == 0 { p.1 } else { p.2 };
        chart
            .draw_series(LineSeries::new(
                profile.fine.iter().map(|p| (h(p.0), value(p))),
                color.stroke_width(2),
            ))?
            .label(label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
            });
        chart
            .draw_series(
                profile
                    .samples
                    .iter()
                    .map(|p| Circle::new((h(p.0), value(p)), 6, color.filled())),
            )?
            .label(if pick == 0 {
                "samples of the run (360 s)"
            } else {
                "samples (SRP)"
            })
            .legend(move |(x, y)| Circle::new((x + 12, y), 5, color.filled()));
    }
    chart
        .draw_series(
            profile
                .minima
                .iter()
                .map(|&(t, v)| TriangleMarker::new((h(t), v.max(0.0)), 9, BLACK.filled())),
        )?
        .label("refined minimum (Brent, 1 ms)")
        .legend(|(x, y)| TriangleMarker::new((x + 12, y), 6, BLACK.filled()));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 14))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}
