//! `omega-cable compare` (issue 14, item 4): the day table is the analysis' own, the tension
//! plot is a real PNG with one panel per strategy, and the per-strategy sweep counts what the
//! sweep itself classifies — with one physical cross-check: whether a wrench can be carried
//! within the bounds is a property of the wrench-feasible set, not of the strategy, so every
//! strategy finds the same layouts feasible all day.

use std::path::Path;

use assert_cmd::Command;
use omega_cable::analysis::compare::{compare_strategies, compared};
use omega_cable::analysis::{GridAxis, LayoutClass, SweepGrid, run_sweep};
use omega_cable::model::Parameters;
use omega_cable::report::compare::markdown_table;

fn omega() -> Command {
    Command::cargo_bin("omega-cable").expect("the omega-cable binary is built by cargo test")
}

fn png_size(path: &Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .unwrap();
    let info = reader.info();
    (info.width, info.height)
}

#[test]
fn compare_writes_the_table_the_plot_and_the_per_strategy_sweep() {
    let dir = tempfile::tempdir().unwrap();
    omega()
        .args([
            "--quiet",
            "compare",
            "--step",
            "1800",
            "--sweep-phi",
            "40:60:10",
            "--sweep-theta",
            "50:70:10",
        ])
        .arg("--out")
        .arg(dir.path())
        .assert()
        .success();
    let rows = compare_strategies(&Parameters::default(), 1800.0, 1.0).unwrap();
    let md = std::fs::read_to_string(dir.path().join("compare.md")).unwrap();
    assert_eq!(md, markdown_table(&rows));
    // One 380-px panel per strategy below a title band.
    let (w, h) = png_size(&dir.path().join("compare_tensions.png"));
    assert_eq!((w, h), (1200, 380 * compared().len() as u32 + 50));

    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("compare_sweep.json")).unwrap())
            .unwrap();
    let sweeps = json.as_array().unwrap();
    assert_eq!(sweeps.len(), compared().len());
    let grid = SweepGrid::new(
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
    let mut feasible_counts = Vec::new();
    for (s, (kind, label)) in sweeps.iter().zip(compared()) {
        assert_eq!(s["strategy"], label);
        assert_eq!(s["layouts"], 9);
        let p = Parameters {
            allocator: kind,
            ..Parameters::default()
        };
        let layouts = run_sweep(&p, &grid, 1800.0, 1.0, &|| {});
        let feasible = layouts
            .iter()
            .filter(|l| matches!(l.class, LayoutClass::Feasible | LayoutClass::MeetsEq32))
            .count();
        let meets = layouts
            .iter()
            .filter(|l| l.class == LayoutClass::MeetsEq32)
            .count();
        assert_eq!(s["feasible"], feasible, "{label}");
        assert_eq!(s["meets_eq32"], meets, "{label}");
        feasible_counts.push(feasible);
    }
    assert!(
        feasible_counts.iter().all(|&n| n == feasible_counts[0]),
        "feasibility must not depend on the strategy: {feasible_counts:?}"
    );
    assert!(feasible_counts[0] > 0, "the grid has feasible layouts");
    assert!(
        std::fs::read_to_string(dir.path().join("compare_sweep.md"))
            .unwrap()
            .contains("| rate-limited | 9 |")
    );
}
