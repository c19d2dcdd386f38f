//! `cycles <fmu> <n>`: n instantiate → initialise → step (with inputs) → directional
//! derivative → state get/serialize/free → terminate → free cycles on the packaged FMU, each
//! with a co-simulation and a Model Exchange instance (set time, completed integrator steps,
//! an event iteration, a directional derivative, FMU state). Run under
//! `valgrind --error-exitcode=1 --leak-check=full` by `tests/fmu_valgrind.rs`.

use fmi_importer::{Fmu, OutputReader};

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [fmu_path, n] = args.as_slice() else {
        return Err("usage: cycles <fmu> <n>".into());
    };
    let n: usize = n.parse().map_err(|e| format!("{n:?}: {e}"))?;
    let fmu = Fmu::load(std::path::Path::new(fmu_path))?;
    let reader = OutputReader::new(&fmu.md);
    let mut checksum = 0.0;
    for cycle in 0..n {
        let inst = fmu.instantiate(&format!("cycle{cycle}"))?;
        inst.initialize(0.0, Some(86_400.0))?;
        for k in 0..3 {
            let f = 0.01 * (cycle % 7) as f64;
            inst.set_reals(&["externalForce[2]"], &[f])?;
            inst.do_step(k as f64 * 360.0, 360.0)?;
        }
        let state = inst.get_state()?;
        let bytes = inst.serialize(&state)?;
        inst.free_state(state)?;
        let restored = inst.deserialize(&bytes)?;
        inst.set_state(&restored)?;
        inst.free_state(restored)?;
        checksum += reader
            .read(&inst, 1080.0)?
            .real("cable[1].tension")
            .ok_or("no output cable[1].tension")?;
        let tension = fmu.vr("cable[1].tension")?;
        let force = fmu.vr("externalForce[2]")?;
        checksum += inst.directional_derivative(&[tension], &[force], &[1.0])?[0];
        inst.terminate()?;

        let me = fmu.instantiate_model_exchange(&format!("me{cycle}"))?;
        me.initialize_model_exchange(0.0, None)?;
        for k in 1..=3 {
            me.set_reals(&["externalForce[2]"], &[0.01 * (cycle % 5) as f64])?;
            me.me_step(k as f64 * 360.0)?;
        }
        me.enter_event_mode()?;
        me.event_iteration()?;
        me.enter_continuous_time_mode()?;
        let state = me.get_state()?;
        me.me_step(1440.0)?;
        me.set_state(&state)?;
        me.free_state(state)?;
        checksum += me.directional_derivative(&[tension], &[force], &[1.0])?[0];
        me.terminate()?;
    }
    drop(reader);
    // Keep the binary mapped until exit (see Fmu::keep_loaded) so that valgrind separates the
    // FMU's one-time statics from per-instance leaks.
    fmu.keep_loaded();
    println!("cycles: {n} instantiate/step/free cycles done, checksum {checksum:.6}");
    Ok(())
}

fn main() -> std::process::ExitCode {
    match run() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cycles: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
