//! `omega-cable sweep --rank robust --srp … --disturbance-force … --carry …` and `day`'s margin
//! columns, end to end through the binary.

use assert_cmd::Command;
use serde_json::Value;

fn omega() -> Command {
    Command::cargo_bin("omega-cable").expect("the omega-cable binary is built by cargo test")
}

const GRID: [&str; 4] = ["--phi", "40:60:10", "--theta", "60:80:10"];

fn sweep(out: &std::path::Path, extra: &[&str]) -> Value {
    omega()
        .args(["--quiet", "sweep", "--step", "3600", "--no-plots"])
        .args(GRID)
        .args(extra)
        .arg("--out")
        .arg(out)
        .assert()
        .success();
    serde_json::from_str(&std::fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap()
}

#[test]
fn robust_ranking_carry_and_csv_columns() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("robust");
    let r = sweep(&out, &["--rank", "robust", "--carry", "20", "--top", "3"]);
    assert_eq!(r["rank_by"], "robust");
    let layouts = r["layouts"].as_array().unwrap();
    let score = |i: usize| {
        let f = &layouts[i]["figures"];
        // The robust score uses the continuous-time minimum (issue 13), never above the sampled.
        let sampled = f["margins"]["min_capacity_margin_n"].as_f64().unwrap();
        let continuous = f["margins"]["continuous"]["min_capacity_margin_n"]
            .as_f64()
            .unwrap();
        assert!(continuous <= sampled);
        continuous / f["reserved_cable_length_m"].as_f64().unwrap()
    };
    let ranking: Vec<usize> = r["ranking"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap() as usize)
        .collect();
    assert!(ranking.windows(2).all(|w| score(w[0]) >= score(w[1])));
    assert!(!r["robust_pareto_front"].as_array().unwrap().is_empty());
    // --carry: the top 3 plus the paper's layout
    let needs = r["tension_max_needs"].as_array().unwrap();
    assert_eq!(needs.len(), 4);
    assert_eq!(r["carry_force_n"], 20.0);
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    for col in [
        "min_capacity_margin_N",
        "min_solar_pressure_margin_N",
        "min_axis_margin_negative_z_N",
        "robust_score_N_per_m",
        "robust_rank",
        "continuous_min_capacity_margin_N",
        "singular_passes",
    ] {
        assert!(header.contains(col), "{col} missing from {header}");
    }
}

#[test]
fn srp_and_constant_disturbance_reduce_the_margins() {
    let dir = tempfile::tempdir().unwrap();
    let plain = sweep(&dir.path().join("plain"), &[]);
    let srp = sweep(
        &dir.path().join("srp"),
        &["--srp", "antenna-station-keeping"],
    );
    let push = sweep(
        &dir.path().join("force"),
        &["--disturbance-force", "0,0,-3"],
    );
    assert_eq!(srp["disturbance_srp_mode"], 2);
    assert_eq!(push["disturbance_force_n"][2], -3.0);
    let m = |r: &Value, i: usize, key: &str| {
        r["layouts"][i]["figures"]["margins"][key].as_f64().unwrap()
    };
    for i in 0..9 {
        if r_feasible(&srp, i) {
            let p_srp = 4.56e-6 * std::f64::consts::PI * 1500.0f64.powi(2);
            let left = m(&plain, i, "min_solar_pressure_margin_n") - p_srp;
            assert!(
                (m(&srp, i, "min_solar_pressure_margin_n") - left).abs() < 1e-3,
                "layout {i}"
            );
        }
        if r_feasible(&push, i) {
            // 3 N along −Z_b already applied: 3 N less is left along −Z_b
            let before = plain["layouts"][i]["figures"]["margins"]["min_axis_margin_negative_n"][2]
                .as_f64()
                .unwrap();
            let after = push["layouts"][i]["figures"]["margins"]["min_axis_margin_negative_n"][2]
                .as_f64()
                .unwrap();
            assert!(
                (after - (before - 3.0)).abs() < 1e-6,
                "layout {i}: {after} vs {before}"
            );
        }
    }
}

fn r_feasible(r: &Value, i: usize) -> bool {
    r["layouts"][i]["figures"]["feasible"].as_bool().unwrap()
}

#[test]
fn bad_disturbance_and_carry_are_errors_naming_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    for (args, flag) in [
        (vec!["--disturbance-force", "1,2"], "--disturbance-force"),
        (
            vec!["--disturbance-force", "1,nan,2"],
            "--disturbance-force",
        ),
        (vec!["--carry", "-1"], "--carry"),
    ] {
        let out = omega()
            .args(["--quiet", "sweep", "--step", "3600", "--no-plots"])
            .args(GRID)
            .args(&args)
            .arg("--out")
            .arg(dir.path().join("bad"))
            .assert()
            .code(1)
            .get_output()
            .clone();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(flag), "{err}");
    }
}

#[test]
fn day_csv_has_the_margin_columns() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("day");
    omega()
        .args(["--quiet", "day", "--step", "3600", "--no-plots", "--out"])
        .arg(&out)
        .assert()
        .success();
    let csv = std::fs::read_to_string(out.join("day.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (c, m) = (col("capacity_margin_N"), col("min_capacity_margin_N"));
    let mut running = f64::INFINITY;
    for line in lines {
        let v: Vec<f64> = line
            .split(',')
            .map(|x| x.parse().unwrap_or(f64::NAN))
            .collect();
        running = running.min(v[c]);
        assert!(v[c].is_finite());
        assert_eq!(v[m], running);
    }
}
