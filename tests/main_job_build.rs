//! The main job (`scripts/paper-day.sh`, through `scripts/build-fmus.sh`) compiles each
//! dependency once: it builds fmu-build and paper_day for the FMUs' target into the same
//! directory as the FMU cdylibs, so cargo reuses a dependency between the two builds only when both give it the same features. This test fails
//! when a crate the FMUs link (or a proc-macro they use) gets other features in the main job's
//! build, e.g. after a new dependency of paper-day or fmu-build; declare the missing features in
//! `omega-cable-fmu/Cargo.toml` (no new crate is linked by that). See docs/performance.md,
//! "Main job time".

use std::collections::BTreeMap;
use std::process::Command;

const TARGET: &str = "x86_64-unknown-linux-gnu";

/// `package version -> features` of every non-workspace crate in the graph of `args`.
fn graph(args: &[&str]) -> BTreeMap<String, String> {
    let out = Command::new(env!("CARGO"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args([
            "tree",
            "--offline",
            "-q",
            "--target",
            TARGET,
            "-e",
            "normal,build",
        ])
        .args(["--prefix", "none", "-f", "{p}|{f}"])
        .args(args)
        .output()
        .expect("cargo tree runs");
    assert!(
        out.status.success(),
        "cargo tree {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .filter(|l| !l.contains("(/")) // workspace crates: path sources
        .filter_map(|l| {
            let l = l.replace(" (*)", "").replace(" (proc-macro)", "");
            let (p, f) = l.split_once('|')?;
            Some((p.trim().to_string(), f.trim().to_string()))
        })
        .collect()
}

#[test]
fn the_fmu_build_and_the_main_job_build_give_each_shared_crate_the_same_features() {
    let fmus = graph(&[
        "-p",
        "omega-cable-fmu",
        "-p",
        "omega-environment-fmu",
        "-p",
        "omega-cable-fmu3",
        "-p",
        "omega-environment-fmu3",
        "--no-default-features",
    ]);
    let main_job = graph(&["-p", "fmu-build", "-p", "paper-day"]);
    assert!(fmus.len() > 20, "{fmus:?}");
    let differ: Vec<String> = fmus
        .iter()
        .filter(|(p, f)| main_job.get(*p) != Some(f))
        .map(|(p, f)| format!("{p}: FMUs [{f}], main job [{:?}]", main_job.get(p)))
        .collect();
    assert!(
        differ.is_empty(),
        "compiled twice by scripts/build-fmus.sh (features differ):\n{}",
        differ.join("\n")
    );
}
