//! PNG plots: the paper's Figs. 7–11 for a day run, heat maps for sweeps.
//!
//! Rendering uses plotters' bitmap backend with the `ab_glyph` text renderer and the bundled
//! DejaVu Sans font (`fonts/DejaVuSans.ttf`, Bitstream Vera licence, `fonts/LICENSE-DejaVu.txt`),
//! so no system font or library is needed.
//!
//! Longer than 600 lines because every plot of the report (Figs. 7–11, heat maps, the system
//! and strategy panels) shares the private panel, series, palette and font helpers here.

use std::error::Error;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::prelude::*;
use plotters::style::FontStyle;

use super::{ACC_DEG_PER_H2, DEG, DayRecord, M_PER_H, RATE_DEG_PER_H};

pub(super) const FONT: &str = "sans-serif";
static FONT_BYTES: &[u8] = include_bytes!("fonts/DejaVuSans.ttf");

pub(super) fn register_font() -> Result<(), Box<dyn Error>> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            plotters::style::register_font(FONT, FontStyle::Normal, FONT_BYTES)
                .map_err(|_| "plot: the bundled DejaVu Sans font could not be parsed".to_string())
        })
        .clone()
        .map_err(Into::into)
}

type Fallible<T = ()> = Result<T, Box<dyn Error>>;

/// Draw `title` centred in a band at the top of `root` and return the area below it
/// (plotters' `titled` clips the ascenders of ab_glyph text at the very top edge).
fn titled<'a>(
    root: &DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>,
    title: &str,
    size: u32,
) -> Fallible<DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>> {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let band = size + 24;
    let (top, rest) = root.split_vertically(band);
    let (w, _) = top.dim_in_pixel();
    let style = TextStyle::from((FONT, size).into_font())
        .color(&BLACK)
        .pos(Pos::new(HPos::Center, VPos::Center));
    top.draw(&Text::new(
        title.to_string(),
        ((w / 2) as i32, (band / 2) as i32),
        style,
    ))?;
    Ok(rest)
}

/// A named series of (time h, value) points.
struct Series {
    label: String,
    color: RGBColor,
    points: Vec<(f64, f64)>,
}

const PALETTE: [RGBColor; 4] = [
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];

fn value_range<'a>(series: impl Iterator<Item = &'a Series>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for s in series {
        for &(_, v) in &s.points {
            if v.is_finite() {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
    }
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    let pad = if span > 1e-12 * hi.abs().max(lo.abs()).max(1e-300) {
        0.06 * span
    } else {
        0.5 * lo.abs().max(1.0)
    };
    (lo - pad, hi + pad)
}

fn time_range(records: &[DayRecord]) -> std::ops::Range<f64> {
    let t0 = records.first().map_or(0.0, |r| r.time / 3600.0);
    let t1 = records.last().map_or(24.0, |r| r.time / 3600.0);
    if t1 > t0 { t0..t1 } else { t0..t0 + 1.0 }
}

/// One panel: several series against time (h), optional secondary-axis series.
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    caption: &str,
    x: std::ops::Range<f64>,
    y_desc: &str,
    series: &[Series],
    secondary: Option<(&str, &[Series])>,
) -> Fallible
where
    DB::ErrorType: 'static,
{
    let (ylo, yhi) = value_range(series.iter());
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(caption, (FONT, 22))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(80);
    if secondary.is_some() {
        builder.right_y_label_area_size(80);
    }
    let base = builder.build_cartesian_2d(x.clone(), ylo..yhi)?;
    let (y2lo, y2hi) = secondary.map_or((0.0, 1.0), |(_, s)| value_range(s.iter()));
    let mut chart = base.set_secondary_coord(x, y2lo..y2hi);
    chart
        .configure_mesh()
        .x_desc("time (h)")
        .y_desc(y_desc)
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    for s in series {
        let color = s.color;
        chart
            .draw_series(LineSeries::new(
                s.points.iter().copied(),
                color.stroke_width(2),
            ))?
            .label(s.label.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
            });
    }
    if let Some((desc, sec)) = secondary {
        chart
            .configure_secondary_axes()
            .y_desc(desc)
            .label_style((FONT, 15))
            .axis_desc_style((FONT, 17))
            .draw()?;
        for s in sec {
            let color = s.color;
            chart
                .draw_secondary_series(LineSeries::new(
                    s.points.iter().copied(),
                    color.stroke_width(2),
                ))?
                .label(format!("{} (right axis)", s.label))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
                });
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 15))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

fn series(
    records: &[DayRecord],
    label: impl Into<String>,
    color: RGBColor,
    f: impl Fn(&DayRecord) -> f64,
) -> Series {
    Series {
        label: label.into(),
        color,
        points: records.iter().map(|r| (r.time / 3600.0, f(r))).collect(),
    }
}

fn save_stacked(
    path: &Path,
    title: &str,
    panels: usize,
    draw: impl Fn(usize, &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>) -> Fallible,
) -> Fallible {
    let root = BitMapBackend::new(path, (1200, 380 * panels as u32 + 50)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = titled(&root, title, 26)?;
    for (k, area) in root.split_evenly((panels, 1)).iter().enumerate() {
        draw(k, area)?;
    }
    root.present()?;
    Ok(())
}

/// Write PNG plots reproducing the paper's Figs. 7–11 into `dir` (created if missing);
/// returns the files written:
/// `fig07_concentrator_attitude.png`, `fig08_pv_attitude.png`, `fig09_cable_lengths.png`,
/// `fig10_cable_length_rates.png`, `fig11_cable_tensions.png`.
///
/// Attitude plots show the Euler angles (°), their first (°/h) and second (°/h²) time
/// derivatives; PV γ2 (unwrapped, 0…360° a day) is drawn on a right-hand axis. Cable plots have
/// an up-cable (1–4) and a down-cable (5–8) panel.
pub fn plot_day(dir: &Path, records: &[DayRecord]) -> Result<Vec<PathBuf>, Box<dyn Error>> {
    register_font()?;
    std::fs::create_dir_all(dir)?;
    let x = time_range(records);
    let mut written = Vec::new();
    let names = ["α", "β", "γ"];

    for (file, title, body, about) in [
        (
            "fig07_concentrator_attitude.png",
            "Fig. 7 — concentrator attitude relative to the body frame (x-y-z Euler angles)",
            1usize,
            ["X_b", "Y_b", "Z_b"],
        ),
        (
            "fig08_pv_attitude.png",
            "Fig. 8 — PV array attitude relative to the body frame (z-x-y Euler angles)",
            2usize,
            ["Z_b", "X_b", "Y_b"],
        ),
    ] {
        let path = dir.join(file);
        let motion = move |r: &DayRecord| if body == 1 { r.concentrator } else { r.pv };
        save_stacked(&path, title, 3, |k, area| {
            let (caption, unit, scale) = match k {
                0 => ("(a) angular displacement", "angle (°)", DEG),
                1 => (
                    "(b) angular velocity (Euler-angle rates)",
                    "rate (°/h)",
                    RATE_DEG_PER_H,
                ),
                _ => (
                    "(c) angular acceleration",
                    "acceleration (°/h²)",
                    ACC_DEG_PER_H2,
                ),
            };
            let prefix = match k {
                0 => "",
                1 => "d",
                _ => "d²",
            };
            let suffix = match k {
                0 => "",
                1 => "/dt",
                _ => "/dt²",
            };
            let all: Vec<Series> = (0..3)
                .map(|i| {
                    series(
                        records,
                        format!("{prefix}{}{body}{suffix} about {}", names[i], about[i]),
                        PALETTE[i],
                        |r| {
                            let m = motion(r);
                            scale
                                * match k {
                                    0 => m.angles[i],
                                    1 => m.rates[i],
                                    _ => m.accelerations[i],
                                }
                        },
                    )
                })
                .collect();
            if body == 2 && k == 0 {
                let (main, sec) = all.split_at(2);
                draw_panel(area, caption, x.clone(), unit, main, Some(("γ2 (°)", sec)))
            } else {
                draw_panel(area, caption, x.clone(), unit, &all, None)
            }
        })?;
        written.push(path);
    }

    for (file, title, unit, what) in [
        (
            "fig09_cable_lengths.png",
            "Fig. 9 — cable lengths",
            "length (m)",
            0usize,
        ),
        (
            "fig10_cable_length_rates.png",
            "Fig. 10 — cable length rates",
            "length rate (m/h)",
            1,
        ),
        (
            "fig11_cable_tensions.png",
            "Fig. 11 — cable tensions",
            "tension (N)",
            2,
        ),
    ] {
        let path = dir.join(file);
        save_stacked(&path, title, 2, |k, area| {
            let caption = if k == 0 {
                "(a) up cables 1–4"
            } else {
                "(b) down cables 5–8"
            };
            let all: Vec<Series> = (0..4)
                .map(|i| {
                    let j = 4 * k + i;
                    series(
                        records,
                        format!("cable {}", j + 1),
                        PALETTE[i],
                        move |r| match what {
                            0 => r.lengths[j],
                            1 => r.length_rates[j] * M_PER_H,
                            _ => r.tensions[j],
                        },
                    )
                })
                .collect();
            draw_panel(area, caption, x.clone(), unit, &all, None)
        })?;
        written.push(path);
    }
    Ok(written)
}

/// One cell of a heat map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HeatCell {
    /// A measured value, optionally marked (drawn with a cross: e.g. infeasible somewhere).
    Value { value: f64, marked: bool },
    /// Value not meaningful (e.g. a tension figure of a layout infeasible at some step): drawn
    /// light grey with a cross, left out of the colour scale.
    Excluded,
    /// No value (layout rejected by the model): drawn dark grey.
    Missing,
}

/// Write a heat map PNG of `cells` over the grid `x` × `y` (cells in x-major order:
/// `cells[ix * y.len() + iy]`), with a colour bar labelled `value_desc`, marked cells crossed,
/// missing cells grey, and `highlights` drawn as labelled circles at (x, y).
#[allow(clippy::too_many_arguments)]
pub fn plot_heat_map(
    path: &Path,
    title: &str,
    x_desc: &str,
    y_desc: &str,
    x: &[f64],
    y: &[f64],
    cells: &[HeatCell],
    value_desc: &str,
    highlights: &[(f64, f64, String)],
) -> Fallible {
    register_font()?;
    if cells.len() != x.len() * y.len() || x.is_empty() || y.is_empty() {
        return Err(format!(
            "plot_heat_map: expected {} × {} = {} cells but got {}",
            x.len(),
            y.len(),
            x.len() * y.len(),
            cells.len()
        )
        .into());
    }
    let step = |v: &[f64]| {
        if v.len() > 1 {
            (v[v.len() - 1] - v[0]) / (v.len() - 1) as f64
        } else {
            1.0
        }
    };
    let (dx, dy) = (step(x), step(y));
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for c in cells {
        if let HeatCell::Value { value, .. } = *c
            && value.is_finite()
        {
            lo = lo.min(value);
            hi = hi.max(value);
        }
    }
    if !lo.is_finite() {
        (lo, hi) = (0.0, 1.0);
    }
    if hi - lo <= 1e-12 * hi.abs().max(1.0) {
        hi = lo + 1.0;
    }
    let norm = |v: f64| ((v - lo) / (hi - lo)).clamp(0.0, 1.0);

    let root = BitMapBackend::new(path, (1100, 900)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = titled(&root, title, 24)?;
    let (main, bar) = root.split_horizontally(930);
    let mut chart = ChartBuilder::on(&main)
        .margin(15)
        .x_label_area_size(50)
        .y_label_area_size(60)
        .build_cartesian_2d(
            (x[0] - dx / 2.0)..(x[x.len() - 1] + dx / 2.0),
            (y[0] - dy / 2.0)..(y[y.len() - 1] + dy / 2.0),
        )?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 18))
        .draw()?;
    let rects = x
        .iter()
        .enumerate()
        .flat_map(|(ix, &xv)| y.iter().enumerate().map(move |(iy, &yv)| (ix, iy, xv, yv)));
    chart.draw_series(rects.clone().map(|(ix, iy, xv, yv)| {
        let color = match cells[ix * y.len() + iy] {
            HeatCell::Value { value, .. } if value.is_finite() => {
                let c = ViridisRGB::get_color_normalized(norm(value), 0.0, 1.0);
                RGBColor(c.0, c.1, c.2)
            }
            HeatCell::Excluded => RGBColor(215, 215, 215),
            _ => RGBColor(110, 110, 110),
        };
        Rectangle::new(
            [
                (xv - dx / 2.0, yv - dy / 2.0),
                (xv + dx / 2.0, yv + dy / 2.0),
            ],
            color.filled(),
        )
    }))?;
    let kind = |ix: usize, iy: usize| cells[ix * y.len() + iy];
    let marked: Vec<(f64, f64)> = rects
        .clone()
        .filter(|&(ix, iy, _, _)| matches!(kind(ix, iy), HeatCell::Value { marked: true, .. }))
        .map(|(_, _, xv, yv)| (xv, yv))
        .collect();
    let excluded: Vec<(f64, f64)> = rects
        .filter(|&(ix, iy, _, _)| kind(ix, iy) == HeatCell::Excluded)
        .map(|(_, _, xv, yv)| (xv, yv))
        .collect();
    let marker_px = ((800.0 / x.len().max(y.len()) as f64) * 0.35).clamp(2.0, 9.0) as i32;
    if !marked.is_empty() {
        // Infeasible somewhere: the value's colour washed out, crossed on coarse grids.
        let (hx, hy) = (dx / 2.0, dy / 2.0);
        chart.draw_series(marked.iter().map(|&(px, py)| {
            Rectangle::new(
                [(px - hx, py - hy), (px + hx, py + hy)],
                WHITE.mix(0.55).filled(),
            )
        }))?;
        let crosses = x.len().max(y.len()) <= 24;
        chart
            .draw_series(
                marked
                    .iter()
                    .filter(|_| crosses)
                    .map(|&p| Cross::new(p, marker_px, RGBColor(60, 60, 60).stroke_width(2))),
            )?
            .label("infeasible at some step (washed out)")
            .legend(|(x, y)| {
                EmptyElement::at((x, y))
                    + Rectangle::new([(0, -7), (20, 7)], RGBColor(150, 150, 200).filled())
                    + Rectangle::new([(0, -7), (20, 7)], WHITE.mix(0.55).filled())
            });
    }
    if !excluded.is_empty() {
        let grey = RGBColor(215, 215, 215);
        let dark = RGBColor(120, 120, 120);
        chart
            .draw_series(
                excluded
                    .iter()
                    .map(|&p| Cross::new(p, marker_px, dark.stroke_width(2))),
            )?
            .label("infeasible at some step (figure not meaningful)")
            .legend(move |(x, y)| {
                EmptyElement::at((x, y))
                    + Rectangle::new([(0, -7), (20, 7)], grey.filled())
                    + Cross::new((10, 0), 5, dark.stroke_width(2))
            });
    }
    for (k, (hx, hy, label)) in highlights.iter().enumerate() {
        let color = if k == 0 { RED } else { RGBColor(255, 140, 0) };
        chart
            .draw_series(std::iter::once(Circle::new(
                (*hx, *hy),
                10,
                color.stroke_width(3),
            )))?
            .label(label.clone())
            .legend(move |(x, y)| Circle::new((x + 10, y), 6, color.stroke_width(3)));
    }
    if cells.iter().any(|c| matches!(c, HeatCell::Missing)) {
        chart
            .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())?
            .label("rejected by the model")
            .legend(|(x, y)| {
                Rectangle::new(
                    [(x, y - 6), (x + 20, y + 6)],
                    RGBColor(110, 110, 110).filled(),
                )
            });
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 15))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()?;

    let mut bar_chart = ChartBuilder::on(&bar)
        .margin_top(15)
        .margin_bottom(65)
        .margin_right(10)
        .y_label_area_size(100)
        .build_cartesian_2d(0.0..1.0, lo..hi)?;
    bar_chart
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(value_desc)
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 16))
        .draw()?;
    let n = 200;
    bar_chart.draw_series((0..n).map(|k| {
        let a = lo + (hi - lo) * k as f64 / n as f64;
        let b = lo + (hi - lo) * (k + 1) as f64 / n as f64;
        let c = ViridisRGB::get_color_normalized(k as f64 / (n - 1) as f64, 0.0, 1.0);
        Rectangle::new([(0.0, a), (1.0, b)], RGBColor(c.0, c.1, c.2).filled())
    }))?;
    root.present()?;
    Ok(())
}

/// `system_tensions_srp.png`: the four up-cable tensions (1–4; cables 5–8 behave the same)
/// over the day without SRP (thin) and with the environment's SRP wrench of each reaction
/// mode (one panel per mode), eclipse intervals shaded grey. `times` in s; `tensions[m][i]`
/// are the eight tensions at `times[i]` of run `m` (`labels[m]`; run 0 is the no-SRP
/// reference drawn in every panel); `eclipse[m][i]` whether run `m` is in shadow.
pub fn plot_system_tensions(
    dir: &Path,
    times: &[f64],
    labels: &[&str],
    tensions: &[Vec<[f64; 8]>],
    eclipse: &[Vec<bool>],
) -> Result<PathBuf, Box<dyn Error>> {
    register_font()?;
    std::fs::create_dir_all(dir)?;
    let path = dir.join("system_tensions_srp.png");
    let hours: Vec<f64> = times.iter().map(|t| t / 3600.0).collect();
    let x = match (hours.first(), hours.last()) {
        (Some(&a), Some(&b)) if b > a => a..b,
        _ => 0.0..24.0,
    };
    let panels = tensions.len().saturating_sub(1).max(1);
    save_stacked(
        &path,
        "Cable tensions with and without solar-radiation pressure (grey: eclipse)",
        panels,
        |k, area| {
            let run = k + 1;
            let mut all = Vec::new();
            for j in 0..4 {
                let pts = |m: usize| -> Vec<(f64, f64)> {
                    tensions
                        .get(m)
                        .map(|t| hours.iter().zip(t).map(|(&h, f)| (h, f[j])).collect())
                        .unwrap_or_default()
                };
                all.push(Series {
                    label: format!("F{} without SRP", j + 1),
                    color: lighten(PALETTE[j]),
                    points: pts(0),
                });
                all.push(Series {
                    label: format!("F{} {}", j + 1, labels.get(run).unwrap_or(&"")),
                    color: PALETTE[j],
                    points: pts(run),
                });
            }
            let (ylo, yhi) = value_range(all.iter());
            let mut chart = ChartBuilder::on(area)
                .caption(
                    format!(
                        "({}) {}",
                        (b'a' + k as u8) as char,
                        labels.get(run).unwrap_or(&"")
                    ),
                    (FONT, 22),
                )
                .margin(12)
                .x_label_area_size(42)
                .y_label_area_size(80)
                .build_cartesian_2d(x.clone(), ylo..yhi)?;
            chart
                .configure_mesh()
                .x_desc("time (h)")
                .y_desc("tension (N)")
                .label_style((FONT, 15))
                .axis_desc_style((FONT, 17))
                .light_line_style(RGBColor(235, 235, 235))
                .draw()?;
            let shade = eclipse.get(run).cloned().unwrap_or_default();
            let dt = hours.get(1).zip(hours.first()).map_or(0.1, |(b, a)| b - a);
            chart.draw_series(
                hours
                    .iter()
                    .zip(&shade)
                    .filter(|(_, e)| **e)
                    .map(|(&h, _)| {
                        Rectangle::new(
                            [(h - dt / 2.0, ylo), (h + dt / 2.0, yhi)],
                            RGBColor(200, 200, 200).filled(),
                        )
                    }),
            )?;
            for s in &all {
                let color = s.color;
                chart
                    .draw_series(LineSeries::new(
                        s.points.iter().copied(),
                        color.stroke_width(2),
                    ))?
                    .label(s.label.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
                    });
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .label_font((FONT, 13))
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()?;
            Ok(())
        },
    )?;
    Ok(path)
}

/// `c` blended 65 % toward white (the reference curves).
fn lighten(c: RGBColor) -> RGBColor {
    let m = |x: u8| (f64::from(x) + 0.65 * (255.0 - f64::from(x))).round() as u8;
    RGBColor(m(c.0), m(c.1), m(c.2))
}

/// `compare_tensions.png`: one panel per tension-distribution strategy with the tensions of
/// the four up cables (1–4; the down cables mirror them) over the run, on a common tension
/// axis so the strategies' jumps and ranges compare at a glance. `times` in s;
/// `tensions[m][i]` are the eight tensions of strategy `labels[m]` at `times[i]`.
pub fn plot_strategy_tensions(
    dir: &Path,
    times: &[f64],
    labels: &[&str],
    tensions: &[Vec<[f64; 8]>],
) -> Result<PathBuf, Box<dyn Error>> {
    register_font()?;
    std::fs::create_dir_all(dir)?;
    let path = dir.join("compare_tensions.png");
    let hours: Vec<f64> = times.iter().map(|t| t / 3600.0).collect();
    let x = match (hours.first(), hours.last()) {
        (Some(&a), Some(&b)) if b > a => a..b,
        _ => 0.0..24.0,
    };
    let panel_series = |m: usize| -> Vec<Series> {
        (0..4)
            .map(|j| Series {
                label: format!("F{}", j + 1),
                color: PALETTE[j],
                points: hours
                    .iter()
                    .zip(tensions.get(m).map(Vec::as_slice).unwrap_or_default())
                    .map(|(&h, f)| (h, f[j]))
                    .collect(),
            })
            .collect()
    };
    save_stacked(
        &path,
        "Cable tensions per tension-distribution strategy",
        tensions.len().max(1),
        |k, area| {
            draw_panel(
                area,
                &format!(
                    "({}) {}",
                    (b'a' + (k % 26) as u8) as char,
                    labels.get(k).unwrap_or(&"")
                ),
                x.clone(),
                "tension (N)",
                &panel_series(k),
                None,
            )
        },
    )?;
    Ok(path)
}
