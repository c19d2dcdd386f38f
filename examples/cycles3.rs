//! `cycles3 <fmi3 fmu> <n>`: n instantiate → initialise → step (with array inputs) → FMU state
//! get/serialize/deserialize/set/free → array gets → terminate → free cycles on the packaged
//! FMI 3.0 archive. Run under `valgrind --error-exitcode=1 --leak-check=full` by
//! `tests/fmu_valgrind.rs`.

use fmi_importer::fmi3::Fmu3;

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [fmu_path, n] = args.as_slice() else {
        return Err("usage: cycles3 <fmi3 fmu> <n>".into());
    };
    let n: usize = n.parse().map_err(|e| format!("{n:?}: {e}"))?;
    let fmu = Fmu3::load(std::path::Path::new(fmu_path))?;
    let mut checksum = 0.0;
    for cycle in 0..n {
        let inst = fmu.instantiate(&format!("cycle{cycle}"), cycle % 2 == 0)?;
        inst.initialize(0.0, Some(86_400.0))?;
        for k in 0..3 {
            let f = 0.01 * (cycle % 7) as f64;
            inst.set_float64("externalForce", &[0.0, f, 0.0])?;
            inst.do_step(k as f64 * 360.0, 360.0)?;
        }
        // a rejected call (logged) on the way
        let _ = inst.set_float64("externalForce", &[f64::NAN, 0.0, 0.0]);
        let state = inst.get_state()?;
        let bytes = inst.serialize(&state)?;
        inst.free_state(state)?;
        let restored = inst.deserialize(&bytes)?;
        inst.set_state(&restored)?;
        inst.free_state(restored)?;
        checksum += inst.get_float64("cable.tension")?[0];
        let _ = inst.get_boolean("tensionFeasible")?;
        inst.terminate()?;
    }
    fmu.binary.keep_loaded();
    println!("cycles3: {n} instantiate/step/free cycles done, checksum {checksum:.6}");
    Ok(())
}

fn main() -> std::process::ExitCode {
    match run() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cycles3: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
