//! The Rust core's prediction, evaluated directly on [`omega_cable::model::Model`] (no FMU), for
//! the fmpy tests: prints CSV `time,feasible,cable[1].tension,…,cable[8].tension,wrench.force[1..3]`.
//!
//! `predict [stop=86400] [step=360] [force=fx,fy,fz] [torque=tx,ty,tz] [tensionTarget=N] [phi=deg]`
//! (force in N and torque in N·m, body frame b, about O_b, constant over the run).

use omega_cable::model::tension::AllocationStatus;
use omega_cable::model::{Model, Parameters, Wrench};

fn triple(s: &str) -> Result<[f64; 3], String> {
    let v: Result<Vec<f64>, _> = s.split(',').map(str::parse::<f64>).collect();
    match v.map_err(|e| format!("{s:?}: {e}"))?.as_slice() {
        [a, b, c] => Ok([*a, *b, *c]),
        _ => Err(format!(
            "expected three comma-separated numbers but got {s:?}"
        )),
    }
}

fn run() -> Result<(), String> {
    let mut parameters = Parameters::default();
    let (mut stop, mut step) = (86_400.0, 360.0);
    let (mut force, mut torque) = ([0.0; 3], [0.0; 3]);
    for arg in std::env::args().skip(1) {
        let (key, value) = arg
            .split_once('=')
            .ok_or_else(|| format!("expected key=value but got {arg:?}"))?;
        let num = || value.parse::<f64>().map_err(|e| format!("{key}: {e}"));
        match key {
            "stop" => stop = num()?,
            "step" => step = num()?,
            "force" => force = triple(value)?,
            "torque" => torque = triple(value)?,
            "tensionTarget" => parameters.tension_target = num()?,
            "phi" => parameters.phi = num()?.to_radians(),
            _ => return Err(format!("unknown key {key:?}")),
        }
    }
    let mut model = Model::new(parameters).map_err(|e| e.to_string())?;
    let external = Wrench::new(
        force[0], force[1], force[2], torque[0], torque[1], torque[2],
    );
    let mut header = String::from("time,feasible");
    for j in 1..=8 {
        header.push_str(&format!(",cable[{j}].tension"));
    }
    header.push_str(",wrench.force[1],wrench.force[2],wrench.force[3]");
    println!("{header}");
    let n = (stop / step).round() as usize;
    for k in 0..=n {
        let t = k as f64 * step;
        let s = model.evaluate(t, &external);
        let mut row = format!("{t},{}", u8::from(s.status != AllocationStatus::Infeasible));
        for f in s.tensions {
            row.push_str(&format!(",{f:.17e}"));
        }
        for i in 0..3 {
            row.push_str(&format!(",{:.17e}", s.wrench[i]));
        }
        println!("{row}");
    }
    Ok(())
}

fn main() -> std::process::ExitCode {
    match run() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("predict: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
