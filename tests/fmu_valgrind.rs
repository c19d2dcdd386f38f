//! 1000 instantiate/step/free cycles of the packaged FMU under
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
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"));
    let fmu = target.join("fmu").join("OmegaCable.fmu");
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
    let cycles = std::env::var("OMEGA_VALGRIND_CYCLES").unwrap_or_else(|_| "1000".into());
    let out = Command::new("valgrind")
        .args([
            "--error-exitcode=1",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,indirect",
            "--show-leak-kinds=definite,indirect",
        ])
        .arg(example_binary("cycles"))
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
        target.join("valgrind-summary.txt"),
        format!("{cycles} cycles:\n{}\n", summary.join("\n")),
    );
    eprintln!("{}", String::from_utf8_lossy(&out.stdout));
    assert!(
        out.status.success(),
        "valgrind failed ({}):\n{stderr}",
        out.status
    );
    assert!(
        String::from_utf8_lossy(&out.stdout)
            .contains(&format!("{cycles} instantiate/step/free cycles done")),
        "cycles example did not finish"
    );
}
