//! Bad arguments and bad config files: clear messages naming the flag or key, non-zero exit.

use assert_cmd::Command;
use predicates::prelude::*;

fn omega() -> Command {
    Command::cargo_bin("omega-cable").expect("the omega-cable binary is built by cargo test")
}

fn day_with_config(name: &str, text: &str) -> assert_cmd::assert::Assert {
    let dir = tempfile::tempdir().unwrap();
    let cfg = dir.path().join(name);
    std::fs::write(&cfg, text).unwrap();
    let a = omega()
        .args(["--quiet", "day", "--step", "3600", "--no-plots", "--config"])
        .arg(&cfg)
        .arg("--out")
        .arg(dir.path().join("out"))
        .assert();
    drop(dir);
    a
}

#[test]
fn unknown_config_key_is_named() {
    day_with_config("c.toml", "phi_deg = 50.0\nphi_dge = 50.0\n")
        .code(1)
        .stderr(predicate::str::contains("phi_dge").and(predicate::str::contains("unknown field")));
    day_with_config("c.json", r#"{"theta_deg": 60, "thetta_deg": 61}"#)
        .code(1)
        .stderr(predicate::str::contains("thetta_deg"));
}

#[test]
fn wrongly_typed_config_value_names_the_key() {
    day_with_config("c.toml", "phi_deg = \"fifty\"\n")
        .code(1)
        .stderr(predicate::str::contains("key `phi_deg`"));
    day_with_config("c.json", r#"{"pv_inertia_kg_m2": [1, 2]}"#)
        .code(1)
        .stderr(predicate::str::contains("pv_inertia_kg_m2"));
    day_with_config("c.toml", "gravity = \"lunar\"\n")
        .code(1)
        .stderr(predicate::str::contains("gravity").and(predicate::str::contains("uniform")));
}

#[test]
fn out_of_range_config_value_names_the_key() {
    day_with_config("c.toml", "phi_deg = 95.0\n")
        .code(1)
        .stderr(predicate::str::contains("phi_deg"));
    day_with_config("c.toml", "concentrator_radius_m = -1.0\n")
        .code(1)
        .stderr(predicate::str::contains("concentrator_radius_m"));
}

#[test]
fn unreadable_or_unknown_format_config_is_an_error() {
    day_with_config("c.yaml", "phi_deg: 50\n")
        .code(1)
        .stderr(predicate::str::contains(".toml or .json"));
    omega()
        .args([
            "day",
            "--config",
            "/nonexistent/model.toml",
            "--out",
            "/tmp/never",
        ])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("/nonexistent/model.toml"));
}

#[test]
fn bad_flags_fail_with_the_flag_named() {
    omega()
        .args(["day", "--phi", "abc", "--out", "/tmp/never"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--phi"));
    omega()
        .args(["day", "--phi", "120", "--out", "/tmp/never-omega"])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("--phi"));
    omega()
        .args(["day", "--step", "-5", "--out", "/tmp/never-omega"])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("--step"));
    omega()
        .args([
            "sweep",
            "--phi",
            "10:20",
            "--theta",
            "30",
            "--out",
            "/tmp/never",
        ])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--phi").and(predicate::str::contains("A:B:STEP")));
    omega()
        .args([
            "sweep",
            "--phi",
            "10:20:0",
            "--theta",
            "30",
            "--out",
            "/tmp/never",
        ])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("STEP > 0"));
    omega()
        .args(["day"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--out"));
    omega()
        .args(["day", "--gravity", "lunar", "--out", "/tmp/never"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("uniform"));
    omega().args(["frobnicate"]).assert().code(2);
}
