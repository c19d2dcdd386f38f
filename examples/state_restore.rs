//! Restores a serialized FMU state in a fresh instance of this (separate) process and continues
//! the run; prints every output as f64 bit patterns so the harness can compare bit for bit.
//!
//! `state_restore <fmu> <state-file> <t> <h> <n>` (used by `tests/fmu_harness.rs`).

use fmi_importer::{Fmu, OutputReader};

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [fmu_path, state_file, t, h, n] = args.as_slice() else {
        return Err("usage: state_restore <fmu> <state-file> <t> <h> <n>".into());
    };
    let num = |s: &str| s.parse::<f64>().map_err(|e| format!("{s:?}: {e}"));
    let (t0, h, n) = (num(t)?, num(h)?, num(n)? as usize);
    let fmu = Fmu::load(std::path::Path::new(fmu_path))?;
    let bytes = std::fs::read(state_file).map_err(|e| format!("{state_file}: {e}"))?;
    let inst = fmu.instantiate("restored")?;
    inst.initialize(0.0, Some(86_400.0))?;
    let state = inst.deserialize(&bytes)?;
    inst.set_state(&state)?;
    inst.free_state(state)?;
    let reader = OutputReader::new(&fmu.md);
    for k in 0..n {
        inst.do_step(t0 + k as f64 * h, h)?;
        let o = reader.read(&inst, t0 + (k + 1) as f64 * h)?;
        for x in &o.reals {
            println!("{:016x}", x.to_bits());
        }
        let flag = |name: &str| o.boolean(name).ok_or(format!("no Boolean output {name}"));
        println!(
            "{} {}",
            flag("tensionFeasible")?,
            flag("tensionContinuous")?
        );
    }
    Ok(())
}

fn main() -> std::process::ExitCode {
    match run() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("state_restore: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
