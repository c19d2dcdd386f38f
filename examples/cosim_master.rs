//! A minimal FMI 2.0 co-simulation master in Rust: loads the packaged FMU with libloading and
//! couples it with a simple disturbance model — solar-radiation pressure (SRP) on the
//! concentrator — fed into `externalForce[1..3]` at a **variable** communication step size.
//!
//! Disturbance model (documented assumptions, not from the paper): the Sun direction in the body
//! frame follows SPEC §1–2 (Sun at +Y_S, its daily motion neglected):
//! ŝ_b = A^(bE) A^(ES) (0, 1, 0) = (sin ω t · cos ε, −sin ε, cos ω t · cos ε). The SRP force is
//! F = −P · A_eff · ŝ_b with P = 4.56e-6 N/m² (1 AU, absorbing) and A_eff = η π R_1², η = 1e-4 the
//! fraction of the concentrator's cross-section that intercepts light (it is a sparse reflector
//! mesh); this gives about 3 mN. The step size is 120 s within 1.5 h of 0 h, 12 h and 24 h, where
//! the structure matrix is badly conditioned for forces along X_b (SPEC §6), and 720 s elsewhere.
//!
//! Prints the tension extremes with and without the disturbance and the communication-step
//! statistics; exits non-zero on any FMI error or if the disturbance had no effect.
//!
//! `cargo run --example cosim_master [-- <fmu>]`

use fmi_importer::{Fmu, OutputReader, Sample, packaged_fmu};
use omega_cable::fmi::cable::MODEL_IDENTIFIER;
use std::f64::consts::PI;
use std::path::PathBuf;

const DAY: f64 = 86_400.0;
const SOLAR_PRESSURE: f64 = 4.56e-6;
const INTERCEPT_FRACTION: f64 = 1e-4;

/// The SRP disturbance model (body frame, N).
struct SolarRadiationPressure {
    orbit_rate: f64,
    obliquity: f64,
    area: f64,
}

impl SolarRadiationPressure {
    fn force(&self, t: f64) -> [f64; 3] {
        let (s, c) = (self.orbit_rate * t).sin_cos();
        let (se, ce) = self.obliquity.sin_cos();
        let sun = [s * ce, -se, c * ce];
        sun.map(|x| -SOLAR_PRESSURE * self.area * x)
    }
}

/// The variable communication step size (s) at time t.
fn step_size(t: f64) -> f64 {
    let hours = (t / 3600.0) % 12.0;
    if !(1.5..=10.5).contains(&hours) {
        120.0
    } else {
        720.0
    }
}

/// The tension of cable j (1-based) at a communication point.
fn tension(s: &Sample, j: usize) -> Result<f64, String> {
    let name = format!("cable[{j}].tension");
    s.real(&name).ok_or(format!("no output {name}"))
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let fmu_path = std::env::args()
        .nth(1)
        .map_or_else(|| packaged_fmu(MODEL_IDENTIFIER), PathBuf::from);
    let fmu = Fmu::load(&fmu_path)?;
    let reader = OutputReader::new(&fmu.md);
    let disturbed = fmu.instantiate_with("srpCoupled", false, true)?;
    let reference = fmu.instantiate_with("undisturbed", false, true)?;
    disturbed.initialize(0.0, Some(DAY))?;
    reference.initialize(0.0, Some(DAY))?;
    // Parameters are read from the FMU so the disturbance uses the same orbit and geometry.
    let srp = SolarRadiationPressure {
        orbit_rate: disturbed.real("orbitRate")?,
        obliquity: disturbed.real("obliquity")?,
        area: INTERCEPT_FRACTION * PI * disturbed.real("concentratorRadius")?.powi(2),
    };
    let names = ["externalForce[1]", "externalForce[2]", "externalForce[3]"];
    let (mut t, mut steps, mut h_min, mut h_max) = (0.0, 0usize, f64::INFINITY, 0.0f64);
    let (mut max_diff, mut f_min, mut f_max, mut infeasible) =
        (0.0f64, f64::INFINITY, 0.0f64, 0usize);
    while t < DAY - 1e-9 {
        let h = step_size(t).min(DAY - t);
        disturbed.set_reals(&names, &srp.force(t))?;
        disturbed.do_step(t, h)?;
        reference.do_step(t, h)?;
        t += h;
        steps += 1;
        h_min = h_min.min(h);
        h_max = h_max.max(h);
        let (a, b) = (reader.read(&disturbed, t)?, reader.read(&reference, t)?);
        infeasible += usize::from(!a.boolean("tensionFeasible").ok_or("no tensionFeasible")?);
        for j in 1..=8 {
            let (fa, fb) = (tension(&a, j)?, tension(&b, j)?);
            max_diff = max_diff.max((fa - fb).abs());
            f_min = f_min.min(fa);
            f_max = f_max.max(fa);
        }
    }
    disturbed.terminate()?;
    reference.terminate()?;
    let peak = (0..=240)
        .map(|k| srp.force(k as f64 * 360.0))
        .map(|f| f.iter().map(|x| x * x).sum::<f64>().sqrt())
        .fold(0.0, f64::max);
    println!(
        "cosim_master: {steps} variable steps ({h_min} … {h_max} s) over one day; SRP force {:.3e} N",
        peak
    );
    println!(
        "cosim_master: tensions with SRP {f_min:.4} … {f_max:.4} N; max change vs undisturbed {max_diff:.3e} N; infeasible points {infeasible}"
    );
    if max_diff <= 0.0 {
        return Err("the SRP input had no effect on the tensions".into());
    }
    Ok(())
}

fn main() -> std::process::ExitCode {
    match run() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cosim_master: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
