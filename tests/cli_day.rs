//! `omega-cable day`: CSV against the physics core evaluated directly, SPEC §8 figures through
//! the CLI, plots written and decodable.

use std::collections::HashMap;
use std::path::Path;

use assert_cmd::Command;
use omega_cable::analysis::{DayFigures, spec8};
use omega_cable::model::{Model, Parameters, Wrench};

fn omega() -> Command {
    Command::cargo_bin("omega-cable").expect("the omega-cable binary is built by cargo test")
}

fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(String::from).collect())
        .collect();
    (header, rows)
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * (1.0 + a.abs().max(b.abs()))
}

#[test]
fn day_csv_matches_model_evaluate() {
    let dir = tempfile::tempdir().unwrap();
    omega()
        .args([
            "--quiet", "day", "--phi", "45", "--theta", "65", "--step", "1800",
        ])
        .arg("--no-plots")
        .arg("--out")
        .arg(dir.path())
        .assert()
        .success();
    let (header, rows) = read_csv(&dir.path().join("day.csv"));
    assert_eq!(rows.len(), 49, "0..86400 s in 1800 s steps");
    let col: HashMap<&str, usize> = header
        .iter()
        .enumerate()
        .map(|(i, h)| (h.as_str(), i))
        .collect();
    let p = Parameters {
        phi: 45f64.to_radians(),
        theta: 65f64.to_radians(),
        ..Parameters::default()
    };
    let mut model = Model::new(p).unwrap();
    let zero = Wrench::zeros();
    let deg = 180.0 / std::f64::consts::PI;
    for row in &rows {
        let get = |name: &str| -> f64 { row[col[name]].parse().unwrap() };
        let t = get("time_s");
        let s = model.evaluate(t, &zero);
        for k in 0..3 {
            let n = ["alpha", "beta", "gamma"][k];
            assert!(close(
                get(&format!("concentrator_{n}_deg")),
                s.concentrator.angles[k] * deg,
                1e-12
            ));
            assert!(close(
                get(&format!("pv_{n}_deg")),
                s.pv.angles[k] * deg,
                1e-12
            ));
            assert!(close(
                get(&format!("concentrator_{n}_rate_deg_per_h")),
                s.concentrator.rates[k] * deg * 3600.0,
                1e-12
            ));
            assert!(close(
                get(&format!("pv_{n}_acc_deg_per_h2")),
                s.pv.accelerations[k] * deg * 3600.0 * 3600.0,
                1e-12
            ));
        }
        for j in 0..8 {
            let c = j + 1;
            assert!(
                close(get(&format!("cable{c}_length_m")), s.lengths[j], 1e-13),
                "t {t} cable {c}"
            );
            assert!(close(
                get(&format!("cable{c}_length_rate_m_per_h")),
                s.length_rates[j] * 3600.0,
                1e-12
            ));
            assert!(
                close(get(&format!("cable{c}_tension_N")), s.tensions[j], 1e-12),
                "t {t} cable {c}"
            );
        }
        for (k, name) in [
            "wrench_fx_N",
            "wrench_fy_N",
            "wrench_fz_N",
            "wrench_tx_Nm",
            "wrench_ty_Nm",
            "wrench_tz_Nm",
        ]
        .iter()
        .enumerate()
        {
            assert!(close(get(name), s.wrench[k], 1e-12));
        }
        assert!(close(get("residual_N"), s.residual, 1e-12));
    }
}

#[test]
fn day_at_paper_layout_reproduces_spec_figures() {
    let dir = tempfile::tempdir().unwrap();
    let out = omega()
        .args(["day", "--no-plots", "--out"])
        .arg(dir.path())
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let stdout = String::from_utf8(out).unwrap();
    assert!(stdout.contains("SPEC exact"), "{stdout}");
    assert!(stdout.contains("Eq. 32 not met"), "{stdout}");
    let f: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("figures.json")).unwrap())
            .unwrap();
    let v = |k: &str| {
        f[k].as_f64()
            .unwrap_or_else(|| panic!("figures.json lacks {k}"))
    };
    // Every SPEC §8 figure of reference/spec8.toml within its tolerance, in figures.json and
    // in the printed table's verdict column.
    assert_eq!(v("samples"), 241.0);
    let figures: DayFigures = serde_json::from_value(f.clone()).unwrap();
    for r in &spec8().figures {
        r.check(figures.value(r.id)).unwrap();
        if r.forward_difference.is_some() {
            let fd = figures
                .forward_difference(r.id)
                .expect("a forward-difference reading");
            r.check_forward_difference(fd).unwrap();
        }
        let row = stdout
            .lines()
            .find(|l| l.starts_with(&r.label()))
            .unwrap_or_else(|| panic!("no row for {}:\n{stdout}", r.label()));
        assert_eq!(
            row.rsplit(" | ").next().map(str::trim),
            Some("yes"),
            "{row}"
        );
    }
    assert_eq!(v("infeasible_samples"), 0.0);
    // The CSV's running criteria (from the core's CriteriaMonitor) agree with the figures
    // recomputed from the tensions.
    let (header, rows) = read_csv(&dir.path().join("day.csv"));
    let last = rows.last().unwrap();
    let get = |n: &str| -> f64 {
        last[header.iter().position(|h| h == n).unwrap()]
            .parse()
            .unwrap()
    };
    assert!((get("max_tension_step_N") - v("max_tension_step_n")).abs() < 1e-9);
    assert!(
        (get("max_tension_second_difference_N") - v("max_tension_second_difference_n")).abs()
            < 1e-9
    );
    assert!((get("reserved_cable_length_m") - v("reserved_cable_length_m")).abs() < 1e-6);
    assert_eq!(
        &last[header
            .iter()
            .position(|h| h == "tension_continuous")
            .unwrap()],
        "false"
    );
}

fn assert_png(path: &Path) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        bytes.len() > 20_000,
        "{} is only {} bytes",
        path.display(),
        bytes.len()
    );
    assert_eq!(
        &bytes[..8],
        b"\x89PNG\r\n\x1a\n",
        "{} lacks the PNG signature",
        path.display()
    );
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert!(
        info.width >= 800 && info.height >= 600,
        "{}: {}x{}",
        path.display(),
        info.width,
        info.height
    );
    let distinct: std::collections::HashSet<&[u8]> = buf.chunks(3).collect();
    assert!(distinct.len() > 20, "{} looks blank", path.display());
}

#[test]
fn day_writes_the_five_figure_pngs() {
    let dir = tempfile::tempdir().unwrap();
    omega()
        .args(["--quiet", "day", "--step", "3600", "--out"])
        .arg(dir.path())
        .assert()
        .success()
        .stdout("");
    for f in [
        "fig07_concentrator_attitude.png",
        "fig08_pv_attitude.png",
        "fig09_cable_lengths.png",
        "fig10_cable_length_rates.png",
        "fig11_cable_tensions.png",
    ] {
        assert_png(&dir.path().join(f));
    }
}

#[test]
fn config_file_values_are_used_and_flags_override_them() {
    let dir = tempfile::tempdir().unwrap();
    let cfg = dir.path().join("model.toml");
    std::fs::write(
        &cfg,
        "phi_deg = 40.0\ntheta_deg = 70.0\ntension_target_n = 150.0\n",
    )
    .unwrap();
    let run = |extra: &[&str], out: &str| {
        omega()
            .args(["--quiet", "day", "--step", "3600", "--no-plots", "--config"])
            .arg(&cfg)
            .args(extra)
            .arg("--out")
            .arg(dir.path().join(out))
            .assert()
            .success();
        read_csv(&dir.path().join(out).join("day.csv")).1
    };
    let from_file = run(&[], "a");
    let overridden = run(&["--phi", "50"], "b");
    let tension =
        |rows: &[Vec<String>]| -> f64 { rows[3][csv_col("cable1_tension_N")].parse().unwrap() };
    let length =
        |rows: &[Vec<String>]| -> f64 { rows[3][csv_col("cable1_length_m")].parse().unwrap() };
    let expect = |phi: f64| {
        let p = Parameters {
            phi: phi.to_radians(),
            theta: 70f64.to_radians(),
            tension_target: 150.0,
            ..Parameters::default()
        };
        Model::new(p)
            .unwrap()
            .evaluate(3.0 * 3600.0, &Wrench::zeros())
    };
    let a = expect(40.0);
    let b = expect(50.0);
    assert!(close(tension(&from_file), a.tensions[0], 1e-12));
    assert!(close(length(&from_file), a.lengths[0], 1e-12));
    assert!(close(tension(&overridden), b.tensions[0], 1e-12));
    assert!(close(length(&overridden), b.lengths[0], 1e-12));
}

fn csv_col(name: &str) -> usize {
    omega_cable::report::csv_header()
        .iter()
        .position(|h| h == name)
        .unwrap()
}
