//! Report module on synthetic records with known closed-form figures (no physics needed).

use std::f64::consts::PI;

use nalgebra::Vector3;
use omega_cable::analysis::{FigureId, spec8};
use omega_cable::model::attitude::EulerMotion;
use omega_cable::report::{
    DayFigures, DayRecord, csv_header, plot_day, reference_markdown_table, write_csv,
};

const W: f64 = 2.0 * PI / 86400.0;
const DEG: f64 = PI / 180.0;

/// α = A sin ωt, β = B sin 2ωt, γ = A cos ωt; tensions ramp 100 + 3 k N (step 3 N, 2nd diff 0)
/// except cable 8 which has a single kink at k = 100 into a 5 N/step ramp; lengths
/// 1000 + 100 sin ωt. Record 7 is infeasible with residual 0.5 N.
fn synthetic(step: f64) -> Vec<DayRecord> {
    let (a, b) = (20.0 * DEG, 2.0 * DEG);
    let n = (86400.0 / step).round() as usize;
    (0..=n)
        .map(|k| {
            let t = k as f64 * step;
            let (s, c) = (W * t).sin_cos();
            let (s2, c2) = (2.0 * W * t).sin_cos();
            let motion = EulerMotion {
                angles: Vector3::new(a * s, b * s2, a * c),
                rates: Vector3::new(a * W * c, 2.0 * b * W * c2, -a * W * s),
                accelerations: Vector3::new(-a * W * W * s, -4.0 * b * W * W * s2, -a * W * W * c),
            };
            let mut tensions = [100.0 + 3.0 * k as f64; 8];
            tensions[7] = 50.0 + if k > 100 { 5.0 * (k - 100) as f64 } else { 0.0 };
            DayRecord {
                time: t,
                concentrator: motion,
                pv: motion,
                lengths: [1000.0 + 100.0 * s; 8],
                length_rates: [100.0 * W * c; 8],
                tensions,
                unstretched_lengths: [1000.0 + 100.0 * s; 8],
                wrench: [0.0; 6],
                feasible: k != 7,
                residual: if k == 7 { 0.5 } else { 0.0 },
                max_tension_step: 0.0,
                max_tension_second_difference: 0.0,
                tension_continuous: false,
                reserved_cable_length: 0.0,
                rate_limit_held: true,
                ..DayRecord::default()
            }
        })
        .collect()
}

#[test]
fn figures_match_closed_forms() {
    let rec = synthetic(360.0);
    let f = DayFigures::from_records(&rec);
    let per_h = 3600.0 / DEG; // rad/s -> deg/h
    assert_eq!(f.samples, 241);
    assert!((f.duration_h - 24.0).abs() < 1e-12);
    assert!((f.concentrator_alpha_amplitude_deg - 20.0).abs() < 1e-9);
    assert!((f.concentrator_beta_amplitude_deg - 2.0).abs() < 1e-9);
    // α peaks at 6 h, γ at 0 h -> α lags γ by 6 h.
    assert!(
        (f.alpha1_lag_behind_gamma1_h - 6.0).abs() < 1e-9,
        "{}",
        f.alpha1_lag_behind_gamma1_h
    );
    let rate = 20.0 * DEG * W * per_h;
    assert!((f.concentrator_max_rate_deg_per_h[0] - rate).abs() < 1e-9);
    // Forward difference = mean rate over a step; the rate peaks at a record (t = 0), so the
    // best step is [0, h]: smaller by sin(x)/x with x = ωh.
    let x = W * 360.0;
    let fd = rate * x.sin() / x;
    assert!(
        (f.concentrator_max_rate_fd_deg_per_h[0] - fd).abs() < 1e-6,
        "{} vs {fd}",
        f.concentrator_max_rate_fd_deg_per_h[0]
    );
    assert!(f.concentrator_max_rate_fd_deg_per_h[0] < f.concentrator_max_rate_deg_per_h[0]);
    let acc = 20.0 * DEG * W * W * 3600.0 * 3600.0 / DEG;
    assert!((f.concentrator_max_acc_deg_per_h2[0] - acc).abs() < 1e-9);
    assert!((f.concentrator_max_acc_fd_deg_per_h2[0] - acc).abs() < 1e-3 * acc);
    assert!((f.pv_gamma_rate_range_deg_per_h[0] + rate).abs() < 1e-9);
    assert!((f.pv_gamma_rate_range_deg_per_h[1] - rate).abs() < 1e-9);
    assert!((f.max_cable_length_m - 1100.0).abs() < 1e-9);
    assert!((f.min_cable_length_m - 900.0).abs() < 1e-9);
    assert!((f.max_length_change_m - 200.0).abs() < 1e-9);
    assert!((f.max_length_rate_m_per_h - 100.0 * W * 3600.0).abs() < 1e-9);
    assert!((f.reserved_cable_length_m - 8.0 * 1100.0).abs() < 1e-6);
    assert!((f.max_tension_step_n - 5.0).abs() < 1e-9);
    assert!((f.max_tension_second_difference_n - 5.0).abs() < 1e-9);
    assert!((f.min_tension_n - 50.0).abs() < 1e-9);
    assert!((f.max_tension_n - (100.0 + 3.0 * 240.0)).abs() < 1e-9);
    assert_eq!(f.infeasible_samples, 1);
    assert!((f.max_residual_n - 0.5).abs() < 1e-15);
}

#[test]
fn table_lists_every_spec_figure_with_reference_and_measured_columns() {
    let f = DayFigures::from_records(&synthetic(360.0));
    let table = f.table();
    for needle in [
        "quantity",
        "paper",
        "SPEC exact",
        "this run",
        "fwd diff",
        "Eq. 33",
    ] {
        assert!(table.contains(needle), "table lacks {needle:?}:\n{table}");
    }
    // One row per figure of the data file, with SPEC's values as the file prints them and
    // this run's figure and whether it is within the tolerance.
    let reference = spec8();
    for r in &reference.figures {
        let line = table
            .lines()
            .find(|l| l.starts_with(&r.label()))
            .unwrap_or_else(|| panic!("no row for {}:\n{table}", r.label()));
        let cells: Vec<&str> = line.split(" | ").map(str::trim).collect();
        assert_eq!(cells[1], r.paper, "{line}");
        assert_eq!(cells[2], r.format(r.exact), "{line}");
        let measured: f64 = cells[3].parse().unwrap();
        assert!((measured - f.value(r.id)).abs() <= 10f64.powi(-(r.decimals as i32 + 2)));
        match r.forward_difference {
            Some(fd) => assert_eq!(cells[4], r.format(fd), "{line}"),
            None => assert_eq!(cells[4], "", "{line}"),
        }
        // Only the lag (6 h by construction) is the paper's.
        let expected = if r.id == FigureId::Alpha1LagBehindGamma1 {
            "yes"
        } else {
            "NO"
        };
        assert_eq!(cells[6], expected, "{line}");
    }
    assert_eq!(f.rows().len() + 3, table.lines().count());
    // A figure equal to SPEC's is marked within tolerance.
    let mut at_reference = f.clone();
    at_reference.max_tension_step_n = reference.get(FigureId::MaxTensionStep).exact;
    let row = at_reference
        .rows()
        .into_iter()
        .find(|r| r.quantity.starts_with("max |ΔF| per step"))
        .unwrap();
    assert_eq!(row.within_tolerance, "yes");
}

#[test]
fn docs_reference_table_is_the_data_file() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/figures.md"))
        .expect("docs/figures.md");
    let (begin, end) = ("<!-- spec8-table:begin -->\n", "<!-- spec8-table:end -->");
    let start = readme
        .find(begin)
        .expect("docs/figures.md has the spec8-table:begin marker")
        + begin.len();
    let stop = readme[start..]
        .find(end)
        .expect("docs/figures.md has the spec8-table:end marker")
        + start;
    assert_eq!(
        &readme[start..stop],
        reference_markdown_table(),
        "docs/figures.md's SPEC §8 table differs from reference/spec8.toml: replace the text between the \
         markers with omega_cable::report::reference_markdown_table()"
    );
}

#[test]
fn csv_has_units_in_header_and_one_row_per_record() {
    let rec = synthetic(3600.0);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("day.csv");
    write_csv(&path, &rec).unwrap();
    let mut reader = csv::Reader::from_path(&path).unwrap();
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(header, csv_header());
    for name in [
        "time_s",
        "concentrator_alpha_deg",
        "pv_gamma_rate_deg_per_h",
        "cable1_length_m",
        "cable8_tension_N",
        "wrench_fx_N",
        "wrench_tz_Nm",
        "feasible",
        "residual_N",
        "max_tension_step_N",
    ] {
        assert!(header.iter().any(|h| h == name), "missing column {name}");
    }
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), rec.len());
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    let r6 = &rows[6];
    let alpha: f64 = r6[col("concentrator_alpha_deg")].parse().unwrap();
    assert!((alpha - 20.0 * (W * 6.0 * 3600.0).sin()).abs() < 1e-12);
    let rate: f64 = r6[col("concentrator_gamma_rate_deg_per_h")]
        .parse()
        .unwrap();
    assert!((rate - rec[6].concentrator.rates[2] * 3600.0 / DEG).abs() < 1e-12);
    assert_eq!(&r6[col("feasible")], "true");
    assert_eq!(&rows[7][col("feasible")], "false");
    assert_eq!(
        r6[col("cable8_tension_N")].parse::<f64>().unwrap(),
        rec[6].tensions[7]
    );
}

#[test]
fn plots_are_valid_pngs() {
    let rec = synthetic(360.0);
    let dir = tempfile::tempdir().unwrap();
    let files = plot_day(dir.path(), &rec).unwrap();
    if let Ok(keep) = std::env::var("OMEGA_KEEP_PLOTS") {
        for f in &files {
            std::fs::copy(f, std::path::Path::new(&keep).join(f.file_name().unwrap())).unwrap();
        }
    }
    assert_eq!(files.len(), 5);
    for f in files {
        let bytes = std::fs::read(&f).unwrap();
        assert!(
            bytes.len() > 20_000,
            "{} only {} bytes",
            f.display(),
            bytes.len()
        );
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        let mut reader = decoder.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert!(info.width >= 800 && info.height >= 600);
        let distinct: std::collections::HashSet<&[u8]> = buf.chunks(3).collect();
        assert!(distinct.len() > 20, "{} looks blank", f.display());
    }
}
