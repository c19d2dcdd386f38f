//! Winch commands and power (SPEC §12): unstretched length with Hooke and thermal strain, its
//! rate, winch power and the running energies — against independent computations, through
//! the pipeline and through the FMU (state round trip, variable communication steps).

mod fmi_support;

use fmi_support::*;
use omega_cable::fmi::abi::*;
use omega_cable::model::{
    CABLE_COUNT, CriteriaMonitor, DayRecord, GravityModel, Inputs, Model, Parameters, Wrench,
    time_grid,
};

/// A day run through [`Model::step_with`] at the instants `times`, inputs from `inputs(t)`.
fn run(
    p: Parameters,
    times: &[f64],
    inputs: impl Fn(&Parameters, f64) -> Inputs,
) -> Vec<DayRecord> {
    let mut model = Model::new(p).unwrap();
    let mut monitor = CriteriaMonitor::new();
    times
        .iter()
        .map(|&t| {
            let i = inputs(&p, t);
            model.step_with(t, &i, &mut monitor).0
        })
        .collect()
}

fn reference(p: &Parameters, _t: f64) -> Inputs {
    Inputs::at_reference(p, Wrench::zeros())
}

/// Cable temperatures that differ per cable and ramp in time (K).
fn ramp(_p: &Parameters, t: f64) -> Inputs {
    Inputs {
        external: Wrench::zeros(),
        cable_temperatures: std::array::from_fn(|j| 250.0 + 10.0 * j as f64 + 1e-3 * t),
    }
}

fn day(step: f64) -> Vec<f64> {
    time_grid(0.0, 86400.0, step).collect()
}

#[test]
fn rigid_cable_at_the_reference_temperature_pays_out_exactly_the_geometric_length() {
    let records = run(Parameters::default(), &day(360.0), reference);
    for r in &records {
        assert_eq!(r.unstretched_lengths, r.lengths, "t = {}", r.time);
        for j in 0..CABLE_COUNT {
            if r.length_rates[j] != 0.0 {
                assert_eq!(r.unstretched_length_rates[j], r.length_rates[j]);
            }
        }
    }
    // also with a nonzero α_T as long as T = T_ref
    let p = Parameters {
        thermal_expansion: 1.2e-5,
        ..Parameters::default()
    };
    for r in run(p, &day(3600.0), reference) {
        assert_eq!(r.unstretched_lengths, r.lengths);
    }
}

#[test]
fn hooke_and_thermal_strain_against_an_independent_computation() {
    let (ea, alpha, t_ref) = (5.0e4, -1.2e-5, 450.0); // soft cable, UHMWPE-like α_T
    let p = Parameters {
        cable_stiffness: ea,
        thermal_expansion: alpha,
        reference_temperature: t_ref,
        ..Parameters::default()
    };
    for r in run(p, &day(3600.0), ramp) {
        let temps = ramp(&p, r.time).cable_temperatures;
        for (j, temp) in temps.iter().enumerate() {
            let (l, f, l0) = (r.lengths[j], r.tensions[j], r.unstretched_lengths[j]);
            // stretched length = L0 (1 + ε_mech + ε_th + ε_mech ε_th) with the two strains
            let (e_mech, e_th) = (f / ea, alpha * (temp - t_ref));
            let stretched = l0 + l0 * e_mech + l0 * e_th + l0 * e_mech * e_th;
            assert!((stretched - l).abs() < 1e-12 * l, "{stretched} vs {l}");
            assert!(
                e_mech > 0.0 && e_th > 0.0,
                "T < T_ref and α < 0: thermal strain > 0"
            );
        }
    }
}

#[test]
fn unstretched_length_rate_against_finite_differences() {
    // Soft cable so the tension term matters (L Ḟ/EA ~ 1e-3 m/s next to L̇ ~ 1e-2 m/s), and a
    // temperature ramp. 1 s communication steps: the rate uses analytic L̇ and backward
    // differences of F and T; the reference is the central difference of the L0 outputs.
    let (ea, alpha) = (1.0e4, 8.0e-4);
    let p = Parameters {
        cable_stiffness: ea,
        thermal_expansion: alpha,
        ..Parameters::default()
    };
    let mut worst_tension_term = 0.0f64;
    for t0 in [5000.0, 20000.0, 30000.0, 60000.0, 80000.0] {
        let times: Vec<f64> = (0..=4).map(|k| t0 + k as f64).collect();
        let r = run(p, &times, ramp);
        for k in 2..=3 {
            for j in 0..CABLE_COUNT {
                let fd = (r[k + 1].unstretched_lengths[j] - r[k - 1].unstretched_lengths[j]) / 2.0;
                let rate = r[k].unstretched_length_rates[j];
                assert!(
                    (rate - fd).abs() < 1e-6,
                    "t {} cable {}: rate {rate} vs central difference {fd}",
                    r[k].time,
                    j + 1
                );
                let term = r[k].lengths[j] * (r[k].tensions[j] - r[k - 1].tensions[j]) / ea;
                worst_tension_term = worst_tension_term.max(term.abs());
            }
        }
    }
    assert!(
        worst_tension_term > 1e-4,
        "the test exercises the tension term"
    );
}

#[test]
fn winch_power_is_minus_tension_times_length_rate_and_sums_to_the_wrench_power() {
    // Σ P_j = −Σ F_j L̇_j = (J_b F)·q̇ = W·q̇ with q̇ = [0; ω^b]: zero to round-off under
    // uniform gravity (W ≡ 0); under gradient gravity W ≠ 0 and the identity is a physics check.
    for gravity in [GravityModel::Uniform, GravityModel::Gradient] {
        let p = Parameters {
            gravity,
            ..Parameters::default()
        };
        let mut model = Model::new(p).unwrap();
        let mut monitor = CriteriaMonitor::new();
        for t in day(1800.0) {
            let (r, _) = model.step(t, &Wrench::zeros(), &mut monitor);
            let mech = model.mechanics(t, &Wrench::zeros());
            let w = mech.attitude.concentrator_rate;
            let wrench_power = r.wrench[3] * w.x + r.wrench[4] * w.y + r.wrench[5] * w.z;
            let scale: f64 = (0..CABLE_COUNT)
                .map(|j| (r.tensions[j] * r.length_rates[j]).abs())
                .sum();
            for j in 0..CABLE_COUNT {
                assert_eq!(r.winch_powers[j], -r.tensions[j] * r.length_rates[j]);
            }
            assert!(
                (r.winch_power - wrench_power).abs() < 1e-9 * scale.max(1.0),
                "{gravity:?} t {t}: {} vs W·q̇ {wrench_power}",
                r.winch_power
            );
            let drawn: f64 = r.winch_powers.iter().map(|x| x.max(0.0)).sum();
            assert_eq!(r.winch_power_drawn, drawn);
        }
    }
}

/// Independent integration: composite Simpson on an `h`-second grid of the instantaneous
/// −F_j L̇_j recomputed from the samples (not the records' power outputs).
fn simpson_energy(p: Parameters, h: f64) -> (f64, f64) {
    let mut model = Model::new(p).unwrap();
    let samples: Vec<_> = model.run(0.0, 86400.0, h).collect();
    let power = |s: &omega_cable::model::Sample| {
        let mut total = 0.0;
        let mut drawn = 0.0;
        for j in 0..CABLE_COUNT {
            let pj = -s.tensions[j] * s.length_rates[j];
            total += pj;
            drawn += pj.max(0.0);
        }
        (total, drawn)
    };
    let n = samples.len() - 1; // 86400/h, even
    let (mut e, mut d) = (0.0, 0.0);
    for (k, s) in samples.iter().enumerate() {
        let w = if k == 0 || k == n {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let (pt, pd) = power(s);
        e += w * pt;
        d += w * pd;
    }
    (e * h / 3.0, d * h / 3.0)
}

#[test]
fn trapezoid_energies_at_360_s_match_an_independent_1_s_integration() {
    // 1 s reference for the paper's case, 4 s for gradient gravity (keeps the debug test short)
    for (gravity, h) in [(GravityModel::Uniform, 1.0), (GravityModel::Gradient, 4.0)] {
        let p = Parameters {
            gravity,
            ..Parameters::default()
        };
        let (e_ref, d_ref) = simpson_energy(p, h);
        let records = run(p, &day(360.0), reference);
        let last = records.last().unwrap();
        // drawn energy within 0.5 % (trapezoid on the clipped power at 360 s); signed energy
        // within 0.5 % of the drawn energy (it is a small difference of large terms)
        assert!(
            (last.winch_energy_drawn - d_ref).abs() < 5e-3 * d_ref,
            "{gravity:?}: drawn {} J vs 1 s Simpson {d_ref} J",
            last.winch_energy_drawn
        );
        assert!(
            (last.winch_energy - e_ref).abs() < 5e-3 * d_ref,
            "{gravity:?}: signed {} J vs 1 s Simpson {e_ref} J",
            last.winch_energy
        );
        // signs: the drawn energy never decreases and bounds the signed one
        let mut prev = 0.0;
        for r in &records {
            assert!(r.winch_energy_drawn >= prev);
            assert!(r.winch_energy <= r.winch_energy_drawn + 1e-9);
            prev = r.winch_energy_drawn;
        }
        assert!(last.winch_energy_drawn > 0.0);
        println!(
            "{gravity:?}: 360 s trapezoid signed {:e} J, drawn {:.3} J; {h} s Simpson signed {e_ref:e} J, drawn {d_ref:.3} J",
            last.winch_energy, last.winch_energy_drawn
        );
    }
}

#[test]
fn energy_signs_all_reeling_in_and_all_paying_out() {
    use omega_cable::model::Sample;
    let mut model = Model::new(Parameters::default()).unwrap();
    let base: Sample = model.evaluate(0.0, &Wrench::zeros());
    for (rate, sign) in [(-0.01, 1.0), (0.01, -1.0)] {
        let mut m = CriteriaMonitor::new();
        for k in 0..3 {
            let mut s = base;
            s.time = 100.0 * k as f64;
            s.tensions = [100.0; CABLE_COUNT];
            s.length_rates = [rate; CABLE_COUNT];
            m.push_sample(&s);
        }
        // P_total = 8 · 100 N · 0.01 m/s = 8 W for 200 s
        assert!(
            (m.winch_energy() - sign * 1600.0).abs() < 1e-9,
            "{}",
            m.winch_energy()
        );
        let drawn = if sign > 0.0 { 1600.0 } else { 0.0 };
        assert!((m.winch_energy_drawn() - drawn).abs() < 1e-9);
    }
}

#[test]
fn variable_communication_steps_integrate_over_the_actual_times() {
    let p = Parameters::default();
    let (_, d_ref) = simpson_energy(p, 4.0);
    // irregular steps between 7 s and 900 s covering the day
    let mut times = vec![0.0];
    let mut k = 0u32;
    while *times.last().unwrap() < 86400.0 {
        let h = 7.0 + f64::from((k * 7919) % 894);
        times.push((times.last().unwrap() + h).min(86400.0));
        k += 1;
    }
    let records = run(p, &times, reference);
    // exactly the trapezoid over the records' own power outputs
    let mut e = 0.0;
    let mut d = 0.0;
    for w in records.windows(2) {
        let dt = w[1].time - w[0].time;
        e += 0.5 * dt * (w[0].winch_power + w[1].winch_power);
        d += 0.5 * dt * (w[0].winch_power_drawn + w[1].winch_power_drawn);
        assert!((w[1].winch_energy - e).abs() <= 1e-9 * d.max(1.0));
        assert!((w[1].winch_energy_drawn - d).abs() <= 1e-9 * d.max(1.0));
    }
    let last = records.last().unwrap();
    assert!((last.winch_energy_drawn - d_ref).abs() < 1e-2 * d_ref);
}

fn winch_reals(f: &Fmu) -> Vec<f64> {
    [
        "winchPower",
        "winchPowerDrawn",
        "winchEnergy",
        "winchEnergyDrawn",
    ]
    .iter()
    .map(|n| f.get_real(n))
    .chain((1..=CABLE_COUNT).map(|j| f.get_real(&format!("cable[{j}].unstretchedLengthRate"))))
    .collect()
}

fn configured() -> Fmu {
    let f = Fmu::new("winch");
    assert_eq!(f.setup(0.0, None), Status::Ok);
    assert_eq!(f.set_real("cableStiffness", 2.0e4), Status::Ok);
    assert_eq!(f.set_real("thermalExpansion", 1.0e-4), Status::Ok);
    assert_eq!(f.enter_init(), Status::Ok);
    assert_eq!(f.exit_init(), Status::Ok, "{:?}", f.sink.messages());
    f
}

/// Step with a temperature that changes at each communication point.
fn steps(f: &Fmu, t0: f64, hs: &[f64]) -> Vec<Vec<f64>> {
    let mut t = t0;
    hs.iter()
        .map(|&h| {
            for j in 1..=CABLE_COUNT {
                let temp = 280.0 + j as f64 + 1e-3 * t;
                assert_eq!(
                    f.set_real(&format!("cableTemperature[{j}]"), temp),
                    Status::Ok
                );
            }
            let s = f.do_step(t, h);
            assert!(
                s == Status::Ok || s == Status::Warning,
                "{:?}",
                f.sink.messages()
            );
            t += h;
            winch_reals(f)
        })
        .collect()
}

#[test]
fn fmu_state_round_trip_keeps_energies_and_rates() {
    let hs = [360.0, 100.0, 900.0, 17.0, 360.0, 3600.0];
    let f = configured();
    steps(&f, 0.0, &hs);
    let t1: f64 = hs.iter().sum();
    let bytes = f.serialize();
    let mut s: Fmi2FmuState = std::ptr::null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(f.c, &mut s), Status::Ok) };
    let first = steps(&f, t1, &hs);
    assert!(first.last().unwrap()[3] > 0.0, "drawn energy accumulates");
    unsafe {
        assert_eq!(fmi2SetFMUstate(f.c, s), Status::Ok);
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), Status::Ok);
    }
    assert_eq!(steps(&f, t1, &hs), first, "get/set state");
    let g = Fmu::new("fresh");
    assert_eq!(g.restore(&bytes), Status::Ok, "{:?}", g.sink.messages());
    assert_eq!(
        steps(&g, t1, &hs),
        first,
        "serialized state in a fresh instance"
    );
}

#[test]
fn fmu_inputs_come_from_the_table_and_temperatures_are_range_checked() {
    let f = Fmu::new("inputs");
    assert_eq!(f.set_real("cableTemperature[3]", 0.0), Status::Error);
    let f = configured();
    assert_eq!(f.get_real("cableTemperature[1]"), 293.15);
    assert_eq!(f.get_real("cableTemperature[8]"), 293.15);
    assert_eq!(f.set_real("cableTemperature[8]", 1000.5), Status::Error);
    assert_eq!(f.set_real("cableTemperature[8]", 393.15), Status::Ok);
    assert_eq!(f.do_step(0.0, 360.0), Status::Ok);
    // cable 8 is 100 K above T_ref with α_T = 1e-4: 1 % thermal strain; cable 4 ≡ cable 8
    // geometrically and in tension (SPEC §3), so their L0 differ by exactly that factor
    let l0_4 = f.get_real("cable[4].unstretchedLength");
    let l0_8 = f.get_real("cable[8].unstretchedLength");
    assert!((l0_4 / l0_8 - 1.01).abs() < 1e-9, "{l0_4} {l0_8}");
}

#[test]
fn paper_day_winch_figures_quoted_in_the_docs() {
    // φ = 50°, θ = λ = 60°, 360 s steps, uniform gravity, rigid cables at T_ref: the figures
    // of the "Winch commands and power" section of docs/variables.md (also printed by the main job).
    let records = run(Parameters::default(), &day(360.0), reference);
    let f = omega_cable::analysis::DayFigures::from_records(&records);
    println!(
        "paper day: peak |sum P_j| {:e} W, peak drawn {:.4} W, peak |P_j| {:.4} W, signed energy {:e} J, drawn energy {:.4} kJ",
        f.peak_winch_power_w,
        f.peak_winch_power_drawn_w,
        f.peak_cable_winch_power_w,
        f.winch_energy_j,
        f.winch_energy_drawn_j / 1e3
    );
    assert!(
        f.peak_winch_power_w < 1e-9,
        "W = 0: the winches only exchange energy"
    );
    assert!(f.winch_energy_j.abs() < 1e-6);
    assert!((f.peak_winch_power_drawn_w - 4.957).abs() < 1e-3);
    assert!((f.peak_cable_winch_power_w - 2.355).abs() < 1e-3);
    assert!((f.winch_energy_drawn_j / 1e3 - 319.41).abs() < 1e-2);
}
