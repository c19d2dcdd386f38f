//! `omega-cable sweep`: ranking consistent with per-layout `day` runs, identical results with
//! 1 and 2 threads, rejected layouts reported, heat maps written.

use std::path::Path;

use assert_cmd::Command;
use omega_cable::analysis::{FigureId, spec8};
use serde_json::Value;

fn omega() -> Command {
    Command::cargo_bin("omega-cable").expect("the omega-cable binary is built by cargo test")
}

fn sweep(out: &Path, extra: &[&str], threads: &str) -> Value {
    omega()
        .env("RAYON_NUM_THREADS", threads)
        .args(["--quiet", "sweep", "--step", "3600"])
        .args(extra)
        .arg("--out")
        .arg(out)
        .assert()
        .success();
    serde_json::from_str(&std::fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap()
}

#[test]
fn ranking_is_consistent_with_per_layout_day_runs() {
    let dir = tempfile::tempdir().unwrap();
    let report = sweep(
        &dir.path().join("sweep"),
        &["--phi", "40:60:10", "--theta", "50:70:10", "--no-plots"],
        "2",
    );
    let layouts = report["layouts"].as_array().unwrap();
    assert_eq!(layouts.len(), 9);
    // Independent figures: one `day` run per layout, measured by DayFigures from the records.
    let mut day = Vec::new();
    for (i, l) in layouts.iter().enumerate() {
        let (phi, theta) = (
            l["phi_deg"].as_f64().unwrap(),
            l["theta_deg"].as_f64().unwrap(),
        );
        assert_eq!(
            (phi, theta),
            (40.0 + 10.0 * (i / 3) as f64, 50.0 + 10.0 * (i % 3) as f64)
        );
        let out = dir.path().join(format!("day{i}"));
        omega()
            .args(["--quiet", "day", "--step", "3600", "--no-plots", "--phi"])
            .arg(phi.to_string())
            .arg("--theta")
            .arg(theta.to_string())
            .arg("--out")
            .arg(&out)
            .assert()
            .success();
        let f: Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("figures.json")).unwrap())
                .unwrap();
        let s = &l["figures"];
        for (sweep_key, day_key) in [
            ("reserved_cable_length_m", "reserved_cable_length_m"),
            ("max_tension_step_n", "max_tension_step_n"),
            (
                "max_tension_second_difference_n",
                "max_tension_second_difference_n",
            ),
            ("min_tension_n", "min_tension_n"),
            ("max_tension_n", "max_tension_n"),
            ("infeasible_steps", "infeasible_samples"),
        ] {
            let (a, b) = (s[sweep_key].as_f64().unwrap(), f[day_key].as_f64().unwrap());
            // Bit-identical in memory (src/analysis/sweep.rs); reading JSON may round by an ulp.
            assert!(
                (a - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(b.abs()),
                "layout {i} {sweep_key}: sweep {a} vs day {b}"
            );
        }
        let infeasible = f["infeasible_samples"].as_f64().unwrap() > 0.0;
        let continuous = f["max_tension_step_n"].as_f64().unwrap() <= 2.0
            && f["max_tension_second_difference_n"].as_f64().unwrap() <= 2.0;
        let class = if infeasible {
            2
        } else if continuous {
            0
        } else {
            1
        };
        day.push((
            class,
            f["reserved_cable_length_m"].as_f64().unwrap(),
            f["max_tension_step_n"].as_f64().unwrap(),
            i,
        ));
    }
    day.sort_by(|a, b| {
        a.0.cmp(&b.0)
            .then(a.1.total_cmp(&b.1))
            .then(a.2.total_cmp(&b.2))
            .then(a.3.cmp(&b.3))
    });
    let expected: Vec<u64> = day.iter().map(|d| d.3 as u64).collect();
    let ranking: Vec<u64> = report["ranking"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap())
        .collect();
    assert_eq!(ranking, expected);
    let meeting = day.iter().filter(|d| d.0 == 0).count() as u64;
    assert_eq!(report["layouts_meeting_eq32"].as_u64(), Some(meeting));
    // SPEC §7: no layout meets δ1 = 2 N.
    assert_eq!(meeting, 0);
    // The paper's layout (index 4) is on the grid and its rank is reported.
    let paper = report["paper_layout"].as_array().unwrap();
    assert_eq!(paper[0].as_u64(), Some(4));
    let rank = ranking.iter().position(|&i| i == 4).unwrap() + 1;
    assert_eq!(paper[1].as_u64(), Some(rank as u64));
    // Pareto front: feasible, mutually non-dominated, and every feasible layout is dominated
    // by (or equal to) a front member.
    let front: Vec<usize> = report["pareto_front"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap() as usize)
        .collect();
    assert!(!front.is_empty());
    for (k, &(class, len, step, i)) in day.iter().enumerate() {
        let _ = k;
        if class == 2 {
            assert!(!front.contains(&i));
            continue;
        }
        let dominated_or_on = front.iter().any(|&j| {
            let d = day.iter().find(|d| d.3 == j).unwrap();
            d.1 <= len && d.2 <= step
        });
        assert!(
            dominated_or_on,
            "layout {i} neither on nor behind the front"
        );
    }
}

#[test]
fn results_identical_with_one_and_two_threads() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "--phi",
        "20:80:15",
        "--theta",
        "20:80:15",
        "--latitude",
        "50:60:10",
        "--no-plots",
    ];
    let one = dir.path().join("one");
    let two = dir.path().join("two");
    sweep(&one, &args, "1");
    sweep(&two, &args, "2");
    for f in ["sweep.json", "sweep.csv"] {
        let a = std::fs::read(one.join(f)).unwrap();
        let b = std::fs::read(two.join(f)).unwrap();
        assert!(a.len() > 1000);
        assert!(a == b, "{f} differs between 1 and 2 threads");
    }
}

#[test]
fn rejected_layouts_are_reported_not_fatal_and_heat_maps_are_pngs() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let report = sweep(&out, &["--phi", "0:90:45", "--theta", "30:60:30"], "2");
    let layouts = report["layouts"].as_array().unwrap();
    assert_eq!(layouts.len(), 6);
    let rejected: Vec<&Value> = layouts
        .iter()
        .filter(|l| l["class"] == "rejected")
        .collect();
    assert!(
        rejected.len() >= 2,
        "φ = 0° and 90° are outside (0°, 90°): {rejected:?}"
    );
    for r in &rejected {
        let reason = r["rejected"].as_str().unwrap();
        assert!(reason.contains("phi"), "{reason}");
    }
    assert_eq!(
        report["layouts_rejected"].as_u64(),
        Some(rejected.len() as u64)
    );
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    assert_eq!(csv.lines().count(), 7);
    assert!(csv.lines().filter(|l| l.contains(",rejected,")).count() == rejected.len());
    for name in [
        "lightweight",
        "max_tension_step",
        "max_tension_second_difference",
        "max_tension",
        "infeasible_steps",
    ] {
        let path = out.join(format!("sweep_{name}.png"));
        let bytes = std::fs::read(&path).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        assert!(
            bytes.len() > 10_000,
            "{} only {} bytes",
            path.display(),
            bytes.len()
        );
        let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
            .read_info()
            .unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert!(info.width >= 800 && info.height >= 600);
    }
}

#[test]
fn sweep_summary_is_honest_about_eq32() {
    let dir = tempfile::tempdir().unwrap();
    let out = omega()
        .args([
            "sweep",
            "--phi",
            "50",
            "--theta",
            "60",
            "--step",
            "3600",
            "--no-plots",
            "--out",
        ])
        .arg(dir.path())
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let s = String::from_utf8(out).unwrap();
    assert!(s.contains("No layout meets Eq. 32"), "{s}");
    assert!(
        s.contains("the paper's layout (50°, 60°, λ 60°): rank 1 of 1"),
        "{s}"
    );
}

/// The Eq. 32 sentence of the summary follows δ1, δ2 and the results (360 s steps at the paper's
/// layout: max step 5.25 N, max second difference 0.214 N, SPEC §8).
#[test]
fn sweep_summary_states_eq32_from_the_bounds_in_force() {
    let dir = tempfile::tempdir().unwrap();
    let summary = |delta1: f64, delta2: f64| {
        let config = dir.path().join(format!("d{delta1}_{delta2}.toml"));
        std::fs::write(
            &config,
            format!("delta1_n = {delta1}\ndelta2_n = {delta2}\n"),
        )
        .unwrap();
        let out = omega()
            .args([
                "sweep",
                "--phi",
                "50",
                "--theta",
                "60",
                "--no-plots",
                "--config",
            ])
            .arg(&config)
            .arg("--out")
            .arg(dir.path().join(format!("out{delta1}_{delta2}")))
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        String::from_utf8(out).unwrap()
    };
    let met = summary(6.0, 6.0);
    assert!(
        met.contains("meeting Eq. 32 (δ1 = 6 N, δ2 = 6 N): 1;"),
        "{met}"
    );
    assert!(!met.contains("No layout meets Eq. 32"), "{met}");
    let step = summary(2.0, 6.0);
    let eq30 = spec8().get(FigureId::MaxTensionStep);
    let stated: f64 = step
        .split("smallest max tension step (Eq. 30) of a layout feasible at every step is ")
        .nth(1)
        .and_then(|rest| rest.split(" N > δ1 = 2 N").next())
        .unwrap_or_else(|| panic!("no Eq. 30 sentence: {step}"))
        .parse()
        .unwrap();
    eq30.check(stated).unwrap();
    let second = summary(6.0, 0.1);
    assert!(
        second.contains("max second difference (Eq. 31) > δ2 = 0.1 N"),
        "{second}"
    );
}
