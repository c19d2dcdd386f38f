//! The Rust master of the station system (`target/systems/OmegaStation.ssp`): OmegaEnvironment
//! → OmegaCable through the importer crate, with exactly the fixed-step schedule of fmpy's
//! `simulate_ssp` (per step, in SSD order: set inputs from the connections, `fmi2DoStep`, get
//! outputs; then the connections are applied, so the cable sees the environment's outputs of
//! the previous communication point; every connector starts at 0). Prints CSV: time (start of
//! the step, as fmpy stamps it), the environment's W_ext and the eight tensions after the step.
//!
//! `cargo run --example station_master -- [reactionMode] [stopTime] [stepSize]`

use fmi_importer::{Fmu, packaged_fmu};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mode: i32 = args.first().map_or(Ok(2), |s| s.parse())?;
    let stop: f64 = args.get(1).map_or(Ok(86400.0), |s| s.parse())?;
    let h: f64 = args.get(2).map_or(Ok(360.0), |s| s.parse())?;
    let env_fmu = Fmu::load(&packaged_fmu("OmegaEnvironment"))?;
    let cable_fmu = Fmu::load(&packaged_fmu("OmegaCable"))?;
    let env = env_fmu.instantiate("environment")?;
    let cable = cable_fmu.instantiate("cable")?;
    env.setup_experiment(0.0, None)?;
    env.set_integer("reactionMode", mode)?;
    env.enter_initialization_mode()?;
    env.exit_initialization_mode()?;
    cable.setup_experiment(0.0, None)?;
    cable.enter_initialization_mode()?;
    cable.exit_initialization_mode()?;
    let wrench = [
        "externalForce[1]",
        "externalForce[2]",
        "externalForce[3]",
        "externalTorque[1]",
        "externalTorque[2]",
        "externalTorque[3]",
    ];
    let env_vrs: Vec<u32> = wrench.iter().map(|n| env.vr(n)).collect::<Result<_, _>>()?;
    let tensions: Vec<String> = (1..=8).map(|j| format!("cable[{j}].tension")).collect();
    let cable_vrs: Vec<u32> = tensions
        .iter()
        .map(|n| cable.vr(n))
        .collect::<Result<_, _>>()?;
    let mut connected = [0.0; 6];
    let mut header = vec!["time".to_string()];
    header.extend(wrench.iter().map(|n| format!("environment.{n}")));
    header.extend(tensions.iter().map(|n| format!("cable.{n}")));
    println!("{}", header.join(","));
    let mut t = 0.0;
    while t < stop {
        env.do_step(t, h)?;
        let w = env.get_reals(&env_vrs)?;
        cable.set_reals(&wrench, &connected)?;
        cable.do_step(t, h)?;
        let f = cable.get_reals(&cable_vrs)?;
        connected.copy_from_slice(&w);
        let row: Vec<String> = std::iter::once(t)
            .chain(w.iter().copied())
            .chain(f.iter().copied())
            .map(|x| format!("{x:e}"))
            .collect();
        println!("{}", row.join(","));
        t += h;
    }
    Ok(())
}
