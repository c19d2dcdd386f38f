//! The system story of the main job: the station (OmegaEnvironment → OmegaCable, both packaged
//! FMUs through the importer crate) over the paper's day, once per reaction mode, next to the
//! cable mechanism without solar pressure.
//!
//! Coupling: at each communication point the environment steps first and its W_ext at the new
//! time is set into OmegaCable before OmegaCable's step (with the direct feedthrough of the
//! inputs, the tensions at t carry the solar pressure at t, no step of lag).
//!
//! Winch figures are OmegaCable's own outputs (SPEC §12): `winchPowerDrawn` = Σ_j max(P_j, 0)
//! with P_j = −F_j L̇_j (what motors without regeneration draw) and its running integral
//! `winchEnergyDrawn` (trapezoid rule over the communication points), read at the end of the
//! day.

use fmi_importer::Fmu;
use std::path::Path;

/// One day of the station at 360 s steps.
pub struct StationDay {
    pub label: String,
    /// (φ, θ) in degrees when not OmegaCable's default layout.
    pub layout_deg: Option<(f64, f64)>,
    pub times: Vec<f64>,
    pub tensions: Vec<[f64; 8]>,
    pub eclipse: Vec<bool>,
    pub feasible: Vec<bool>,
    /// |externalForce| the cables carry (N).
    pub srp_force: Vec<f64>,
    /// `winchPowerDrawn` (W).
    pub winch_power: Vec<f64>,
    /// `winchEnergyDrawn` at the last communication point (J).
    pub winch_energy: f64,
}

const WRENCH: [&str; 6] = [
    "externalForce[1]",
    "externalForce[2]",
    "externalForce[3]",
    "externalTorque[1]",
    "externalTorque[2]",
    "externalTorque[3]",
];

/// Run the day; `mode` None = OmegaCable alone (no SRP); `layout` (φ, θ in rad) overrides
/// OmegaCable's default attachment angles.
pub fn run_station(
    env_path: &Path,
    cable_path: &Path,
    mode: Option<i32>,
    layout: Option<(f64, f64)>,
    day: f64,
    step: f64,
) -> Result<StationDay, Box<dyn std::error::Error>> {
    let cable_fmu = Fmu::load(cable_path)?;
    let env_fmu = Fmu::load(env_path)?;
    let cable = cable_fmu.instantiate_with("cable", false, false)?;
    let env = env_fmu.instantiate_with("environment", false, false)?;
    env.setup_experiment(0.0, Some(day))?;
    if let Some(m) = mode {
        env.set_integer("reactionMode", m)?;
    }
    env.enter_initialization_mode()?;
    env.exit_initialization_mode()?;
    if let Some((phi, theta)) = layout {
        cable.set_reals(&["phi", "theta"], &[phi, theta])?;
    }
    cable.initialize(0.0, Some(day))?;
    let wrench_vrs: Vec<u32> = WRENCH.iter().map(|n| env.vr(n)).collect::<Result<_, _>>()?;
    let eclipse_vr = [env.vr("eclipse")?];
    let names = |q: &'static str| (1..=8).map(move |j| format!("cable[{j}].{q}"));
    let tension_vrs: Vec<u32> = names("tension")
        .map(|n| cable.vr(&n))
        .collect::<Result<_, _>>()?;
    let winch_vrs = [cable.vr("winchPowerDrawn")?, cable.vr("winchEnergyDrawn")?];
    let feasible_vr = [cable.vr("tensionFeasible")?];
    let mut out = StationDay {
        label: match mode {
            None => "without SRP".to_string(),
            Some(1) => "mode 1 (free-flying station)".to_string(),
            Some(_) => "mode 2 (antenna station keeping)".to_string(),
        },
        layout_deg: layout.map(|(p, t)| (p.to_degrees(), t.to_degrees())),
        times: Vec::new(),
        tensions: Vec::new(),
        eclipse: Vec::new(),
        feasible: Vec::new(),
        srp_force: Vec::new(),
        winch_power: Vec::new(),
        winch_energy: 0.0,
    };
    let n = (day / step).round() as usize;
    for i in 0..=n {
        let t = i as f64 * step;
        if i > 0 {
            env.do_step(t - step, step)?;
        }
        let w = if mode.is_some() {
            env.get_reals(&wrench_vrs)?
        } else {
            vec![0.0; 6]
        };
        cable.set_reals(&WRENCH, &w)?;
        if i > 0 {
            cable.do_step(t - step, step)?;
        }
        let f = cable.get_reals(&tension_vrs)?;
        let winch = cable.get_reals(&winch_vrs)?;
        let mut ft = [0.0; 8];
        ft.copy_from_slice(&f);
        out.times.push(t);
        out.tensions.push(ft);
        out.eclipse
            .push(mode.is_some() && env.get_booleans(&eclipse_vr)?.first() == Some(&true));
        out.feasible
            .push(cable.get_booleans(&feasible_vr)?.first() == Some(&true));
        out.srp_force
            .push(w[..3].iter().map(|x| x * x).sum::<f64>().sqrt());
        out.winch_power.push(winch[0]);
        out.winch_energy = winch[1];
    }
    Ok(out)
}

impl StationDay {
    /// Peak SRP force (N), % of the day feasible, peak tension (N), peak drawn winch power
    /// (W), daily drawn winch energy (kJ).
    pub fn line(&self) -> String {
        let max = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
        let feasible = 100.0 * self.feasible.iter().filter(|f| **f).count() as f64
            / self.feasible.len().max(1) as f64;
        let peak_tension = self
            .tensions
            .iter()
            .flat_map(|f| f.iter().copied())
            .fold(0.0, f64::max);
        let label = match self.layout_deg {
            Some((phi, theta)) => format!("({phi:.0}°, {theta:.0}°) {}", self.label),
            None => self.label.clone(),
        };
        format!(
            "{:<44} peak SRP force {:>7.3} N | feasible {:>5.1} % of the day | peak tension {:>8.2} N | \
             peak winch power drawn {:>7.3} W | daily winch energy drawn {:>8.2} kJ",
            label,
            max(&self.srp_force),
            feasible,
            peak_tension,
            max(&self.winch_power),
            self.winch_energy / 1e3
        )
    }
}
