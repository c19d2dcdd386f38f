//! 1000 instantiate/step/free cycles of the packaged FMU (and 300 of the FMI 3.0 archive,
//! examples/cycles3.rs) under
//! `valgrind --error-exitcode=1 --leak-check=full` (examples/cycles.rs). Fails if valgrind is
//! missing, reports an error, or finds a definite/indirect leak; prints valgrind's summary.

use std::path::{Path, PathBuf};
use std::process::Command;

fn example_binary(name: &str) -> PathBuf {
    let exe = std::env::current_exe().unwrap_or_default();
    let profile_dir = exe
        .parent()
        .and_then(Path::parent)
        .map(Path::to_path_buf)
        .unwrap_or_default();
    let path = profile_dir.join("examples").join(name);
    assert!(
        path.exists(),
        "{} not found: build the examples with `cargo build --examples` (cargo test --workspace does)",
        path.display()
    );
    path
}

#[test]
fn thousand_cycles_under_valgrind_are_clean() {
    cycles_under_valgrind(
        "cycles",
        &["OmegaCable.fmu"],
        "OMEGA_VALGRIND_CYCLES",
        "1000",
        "valgrind-summary.txt",
    );
}

/// The FMI 3.0 archive: instantiate/step/state/array-get/free cycles (examples/cycles3.rs).
#[test]
fn fmi3_cycles_under_valgrind_are_clean() {
    cycles_under_valgrind(
        "cycles3",
        &["fmi3", "OmegaCable.fmu"],
        "OMEGA_VALGRIND_CYCLES3",
        "300",
        "valgrind-summary-fmi3.txt",
    );
}

fn cycles_under_valgrind(
    example: &str,
    fmu_path: &[&str],
    env: &str,
    default: &str,
    summary_file: &str,
) {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"));
    let fmu = fmu_path.iter().fold(target.join("fmu"), |p, s| p.join(s));
    assert!(
        fmu.exists(),
        "{} not found: run `cargo run --release -p fmu-build` first",
        fmu.display()
    );
    let version = Command::new("valgrind").arg("--version").output();
    assert!(
        version.as_ref().is_ok_and(|o| o.status.success()),
        "valgrind not found: apt-get install valgrind"
    );
    let cycles = std::env::var(env).unwrap_or_else(|_| default.into());
    let out = Command::new("valgrind")
        .args([
            "--error-exitcode=1",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,indirect",
            "--show-leak-kinds=definite,indirect",
        ])
        .arg(example_binary(example))
        .arg(&fmu)
        .arg(&cycles)
        .output();
    let out = match out {
        Ok(o) => o,
        Err(e) => panic!("cannot run valgrind: {e}"),
    };
    let stderr = String::from_utf8_lossy(&out.stderr);
    let summary: Vec<&str> = stderr
        .lines()
        .filter(|l| {
            l.contains("ERROR SUMMARY")
                || l.contains("definitely lost")
                || l.contains("indirectly lost")
                || l.contains("possibly lost")
                || l.contains("still reachable")
                || l.contains("total heap usage")
        })
        .collect();
    eprintln!("valgrind summary:\n{}", summary.join("\n"));
    // scripts/test.sh prints this file at the end (test output is captured by cargo).
    let _ = std::fs::write(
        target.join(summary_file),
        format!("{example}: {cycles} cycles:\n{}\n", summary.join("\n")),
    );
    eprintln!("{}", String::from_utf8_lossy(&out.stdout));
    assert!(
        out.status.success(),
        "valgrind failed ({}):\n{stderr}",
        out.status
    );
    assert!(
        String::from_utf8_lossy(&out.stdout).contains(&format!(
            "{example}: {cycles} instantiate/step/free cycles done"
        )),
        "cycles example did not finish"
    );
}
