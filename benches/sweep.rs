//! Sweep benchmark (`cargo bench --bench sweep`; harness = false: one timed run each, printed,
//! not asserted).
//!
//! 1. The full 1° grid φ, θ ∈ [1°, 89°] (7 921 layouts × 241 steps of 360 s, λ = 60°) through
//!    [`run_sweep_with`] without the SPEC §11 margins on all cores — target under 5 s on the
//!    2-core reference machine; then the same grid **with** the margins (the default of
//!    `omega-cable sweep`) — target ≤ 15 s — and the ratio of the two, measured in the same
//!    run. Wall and process CPU time are printed with the load average (the machine may be
//!    shared: CPU time / threads is what an idle machine would take). Then (issue 13) the grid
//!    with the margins sampled only against the default, margins plus their continuous-time
//!    refinement ([`omega_cable::analysis::continuous`]): the refinement's added cost, target
//!    ≤ +50 %.
//! 2. A 3 × 3 sub-grid (φ ∈ {40, 50, 60}°, θ ∈ {50, 60, 70}°) through the same sweep code on a
//!    one-thread pool, and the same sub-grid by the Python/numpy + Clarabel reference
//!    (`benches/python/sweep_reference.py`) in the same run: per-layout ratio, target ≥ 200×. The
//!    reference's figures are compared with ours (an independent implementation of SPEC §1–§7).
//!
//! The Python reference needs a venv with its pinned requirements:
//! ```text
//! python3 -m venv .venv-bench && .venv-bench/bin/pip install -r benches/python/requirements.txt
//! ```
//! (or set `OMEGA_BENCH_PYTHON` to an interpreter that has them). Without it the bench prints how
//! to get it and exits with failure after the Rust figures: the ratio is never silently skipped.

use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

use omega_cable::analysis::{
    GridAxis, LayoutFigures, SweepGrid, SweepOptions, SweepReport, run_sweep_with,
};
use omega_cable::model::Parameters;

const STEP: f64 = 360.0;

fn main() {
    let base = Parameters::default();

    // 1. Full grid, all cores.
    let axis = GridAxis {
        start: 1.0,
        stop: 89.0,
        step: 1.0,
    };
    let grid = SweepGrid::new(&axis, &axis, &GridAxis::single(60.0));
    let plain = SweepOptions {
        margins: false,
        ..SweepOptions::default()
    };
    let with_margins = SweepOptions::default();
    let cpu0 = process_cpu_seconds();
    let start = Instant::now();
    let layouts = run_sweep_with(&base, &grid, STEP, 1.0, &plain, &|| {});
    let full = start.elapsed().as_secs_f64();
    let cpu = process_cpu_seconds().zip(cpu0).map(|(a, b)| a - b);
    let n = layouts.len();
    let report = SweepReport::new(base, STEP, 1.0, grid.clone(), layouts);
    println!(
        "full sweep: {n} layouts × 241 steps in {full:.3} s on {} threads ({:.1} µs per layout, {:.2} µs per step) — target < 5 s: {}",
        rayon::current_num_threads(),
        full / n as f64 * 1e6,
        full / (n * 241) as f64 * 1e6,
        if full < 5.0 { "met" } else { "MISSED" }
    );
    if let Some(cpu) = cpu {
        println!(
            "  process CPU time {cpu:.3} s = {:.1} µs per layout-thread; on {} idle cores that is {:.3} s wall (load average now {})",
            cpu / n as f64 * 1e6,
            rayon::current_num_threads(),
            cpu / rayon::current_num_threads() as f64,
            std::fs::read_to_string("/proc/loadavg")
                .unwrap_or_default()
                .split_whitespace()
                .next()
                .unwrap_or("?")
        );
    }
    println!(
        "  feasible at every step {}, meeting Eq. 32 {}, rejected {}; smallest Eq. 30 of a feasible layout {:?} N",
        report.layouts_feasible,
        report.layouts_meeting_eq32,
        report.layouts_rejected,
        report.smallest_feasible_max_tension_step_n
    );
    for (rank, &i) in report.ranking.iter().take(3).enumerate() {
        let s = &report.layouts[i];
        let f = s.figures.expect("ranked first layouts were evaluated");
        println!(
            "  rank {}: φ {}° θ {}°  Eq.33 {:.2} m  Eq.30 {:.4} N",
            rank + 1,
            s.phi_deg,
            s.theta_deg,
            f.reserved_cable_length_m,
            f.max_tension_step_n
        );
    }
    if let Some((i, rank)) = report.paper_layout {
        let f = report.layouts[i].figures.expect("paper layout evaluated");
        println!(
            "  paper (50°, 60°): rank {rank} of {n}, Eq.33 {:.2} m, Eq.30 {:.4} N, Pareto front: {}",
            f.reserved_cable_length_m,
            f.max_tension_step_n,
            report.pareto_front.contains(&i)
        );
    }

    // 1b. The same grid with the SPEC §11 margins at every instant.
    let cpu1 = process_cpu_seconds();
    let start = Instant::now();
    let margin_layouts = run_sweep_with(&base, &grid, STEP, 1.0, &with_margins, &|| {});
    let with_m = start.elapsed().as_secs_f64();
    let cpu_m = process_cpu_seconds().zip(cpu1).map(|(a, b)| a - b);
    println!(
        "full sweep WITH margins (capacity + 7 directional, every step): {with_m:.3} s wall on {} threads — target ≤ 15 s: {}; ratio to the sweep without margins (same run): {:.2}×",
        rayon::current_num_threads(),
        if with_m <= 15.0 { "met" } else { "MISSED" },
        with_m / full
    );
    if let (Some(c), Some(c0)) = (cpu_m, cpu) {
        println!(
            "  process CPU time {c:.3} s (without margins {c0:.3} s, ratio {:.2}×) = {:.3} s wall on {} idle cores; load average now {}",
            c / c0,
            c / rayon::current_num_threads() as f64,
            rayon::current_num_threads(),
            std::fs::read_to_string("/proc/loadavg")
                .unwrap_or_default()
                .trim()
        );
    }
    let margin_grid = grid.clone();
    let margin_report = SweepReport::new(base, STEP, 1.0, grid, margin_layouts);
    if let Some((i, f)) = margin_report.largest_solar_pressure_carried {
        let s = &margin_report.layouts[i];
        println!(
            "  largest Sun-following SRP carried all day: {f:.3} N by (φ {}°, θ {}°); robust rank 1: {:?}",
            s.phi_deg,
            s.theta_deg,
            margin_report.robust_ranking.first().map(|&i| (
                margin_report.layouts[i].phi_deg,
                margin_report.layouts[i].theta_deg
            ))
        );
    }
    drop(margin_report);

    // 1c. Issue 13: the same grid with the margins AND their continuous-time refinement (the
    // default of `omega-cable sweep`) against the margins sampled only, in the same run.
    let sampled_only = SweepOptions {
        continuous: false,
        ..SweepOptions::default()
    };
    let cpu2 = process_cpu_seconds();
    let start = Instant::now();
    let sampled_layouts = run_sweep_with(&base, &margin_grid, STEP, 1.0, &sampled_only, &|| {});
    let sampled_wall = start.elapsed().as_secs_f64();
    let cpu_sampled = process_cpu_seconds().zip(cpu2).map(|(a, b)| a - b);
    let cpu3 = process_cpu_seconds();
    let start = Instant::now();
    let refined_layouts = run_sweep_with(&base, &margin_grid, STEP, 1.0, &with_margins, &|| {});
    let refined_wall = start.elapsed().as_secs_f64();
    let cpu_refined = process_cpu_seconds().zip(cpu3).map(|(a, b)| a - b);
    let evaluations: usize = refined_layouts
        .iter()
        .filter_map(|s| s.figures?.margins?.continuous.map(|c| c.evaluations))
        .sum();
    let passes = refined_layouts
        .iter()
        .filter(|s| {
            s.figures
                .and_then(|f| f.margins?.continuous)
                .is_some_and(|c| c.singular_passes > 0)
        })
        .count();
    println!(
        "full sweep with margins, sampled only: {sampled_wall:.3} s wall; with the continuous-time refinement (issue 13): {refined_wall:.3} s wall — added {:+.1} % wall (target ≤ +50 %: {})",
        (refined_wall / sampled_wall - 1.0) * 100.0,
        if refined_wall <= 1.5 * sampled_wall {
            "met"
        } else {
            "MISSED"
        }
    );
    if let (Some(a), Some(b)) = (cpu_sampled, cpu_refined) {
        println!(
            "  process CPU {a:.3} s → {b:.3} s: added {:+.1} % CPU (target ≤ +50 %: {}); {:.1} refinement evaluations per layout; {passes} of {} layouts pass through a singularity; load average now {}",
            (b / a - 1.0) * 100.0,
            if b <= 1.5 * a { "met" } else { "MISSED" },
            evaluations as f64 / refined_layouts.len() as f64,
            refined_layouts.len(),
            std::fs::read_to_string("/proc/loadavg")
                .unwrap_or_default()
                .trim()
        );
    }
    drop((sampled_layouts, refined_layouts));

    // 2. Sub-grid, the same sweep code (without margins, like the reference) on a one-thread
    // pool.
    let sub_grid = SweepGrid::new(
        &GridAxis {
            start: 40.0,
            stop: 60.0,
            step: 10.0,
        },
        &GridAxis {
            start: 50.0,
            stop: 70.0,
            step: 10.0,
        },
        &GridAxis::single(60.0),
    );
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a one-thread pool");
    let repeats = 20;
    let mut ours: Vec<LayoutFigures> = Vec::new();
    let start = Instant::now();
    for r in 0..repeats {
        let layouts = pool.install(|| run_sweep_with(&base, &sub_grid, STEP, 1.0, &plain, &|| {}));
        if r == 0 {
            ours = layouts
                .iter()
                .map(|s| s.figures.expect("sub-grid layouts are valid"))
                .collect();
        }
    }
    let sub_len = sub_grid.len();
    let rust_per_layout = start.elapsed().as_secs_f64() / (repeats * sub_len) as f64;
    println!(
        "sub-grid 3×3, one thread: {:.1} µs per layout",
        rust_per_layout * 1e6
    );

    let python = std::env::var_os("OMEGA_BENCH_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".venv-bench/bin/python")
        });
    let script =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("benches/python/sweep_reference.py");
    if !python.exists() {
        eprintln!(
            "Python reference NOT MEASURED: {} not found. Create it with\n  python3 -m venv .venv-bench && .venv-bench/bin/pip install -r benches/python/requirements.txt\n(or set OMEGA_BENCH_PYTHON).",
            python.display()
        );
        std::process::exit(1);
    }
    let json =
        std::env::temp_dir().join(format!("omega-sweep-reference-{}.json", std::process::id()));
    let status = Command::new(&python)
        .arg(&script)
        .args([
            "--phi",
            "40:60:10",
            "--theta",
            "50:70:10",
            "--latitude",
            "60",
            "--step",
            "360",
            "--json",
        ])
        .arg(&json)
        .stdout(std::process::Stdio::null())
        .status();
    match status {
        Ok(s) if s.success() => {}
        other => {
            eprintln!(
                "Python reference FAILED ({other:?}): run {} {} by hand to see why (requirements: benches/python/requirements.txt)",
                python.display(),
                script.display()
            );
            std::process::exit(1);
        }
    }
    let doc: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(&json).expect("the reference wrote its JSON"),
    )
    .expect("the reference JSON parses");
    let _ = std::fs::remove_file(&json);
    let py_per_layout = doc["seconds_per_layout"].as_f64().unwrap_or(f64::NAN);
    let mut worst = [0.0f64; 4];
    let mut compared = 0;
    let mut feasibility_agrees = 0;
    for (k, l) in doc["layouts"].as_array().into_iter().flatten().enumerate() {
        let f = &ours[k];
        if l["feasible"].as_bool() == Some(f.feasible) {
            feasibility_agrees += 1;
        }
        // Infeasible instants have solver-specific fallbacks (bounded least squares here,
        // a clipped interior-point iterate there): compare figures on feasible layouts only.
        if !(f.feasible && l["feasible"].as_bool() == Some(true)) {
            continue;
        }
        compared += 1;
        let d = |key: &str, v: f64| (l[key].as_f64().unwrap_or(f64::NAN) - v).abs();
        worst[0] = worst[0].max(d("max_tension_step_n", f.max_tension_step_n));
        worst[1] = worst[1].max(d(
            "max_tension_second_difference_n",
            f.max_tension_second_difference_n,
        ));
        worst[2] = worst[2].max(d("reserved_cable_length_m", f.reserved_cable_length_m));
        worst[3] = worst[3].max(d("max_tension_n", f.max_tension_n));
    }
    println!(
        "Python/numpy + Clarabel reference ({}, numpy {}, clarabel {}): {:.1} ms per layout",
        doc["versions"]["python"].as_str().unwrap_or("?"),
        doc["versions"]["numpy"].as_str().unwrap_or("?"),
        doc["versions"]["clarabel"].as_str().unwrap_or("?"),
        py_per_layout * 1e3
    );
    println!(
        "  per-layout ratio Python / Rust (one thread each): {:.0}× — target ≥ 200×: {}",
        py_per_layout / rust_per_layout,
        if py_per_layout / rust_per_layout >= 200.0 {
            "met"
        } else {
            "MISSED"
        }
    );
    println!(
        "  per-layout ratio Python / Rust full-sweep throughput ({} threads): {:.0}×",
        rayon::current_num_threads(),
        py_per_layout / (full / n as f64)
    );
    println!(
        "  agreement with the reference: feasibility on {feasibility_agrees}/{} layouts; on the {compared} feasible ones max |Δ| Eq.30 {:.2e} N, Eq.31 {:.2e} N, Eq.33 {:.2e} m, max F {:.2e} N",
        sub_len, worst[0], worst[1], worst[2], worst[3]
    );
}

/// User + system CPU time of this process (s), from /proc/self/stat (Linux); None elsewhere.
fn process_cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name; utime and stime are fields 14 and 15.
    let rest = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0) // USER_HZ is 100 on Linux
}
