//! Issue 13 item 4: what the continuous-time interval minimum ([`omega_cable::model::interval`],
//! the FMU output `intervalMinCapacityMargin`) adds to a 360 s FMU step, averaged over a day
//! (the rare Brent refinements at the singular passes included), against the whole step
//! (`Model::step`: evaluation, margins, criteria, record — which includes the rule) measured
//! in the same run. Target: ≤ 2 µs added on average. `cargo bench --bench interval`.

use std::hint::black_box;

use omega_test_support::timing::per_call;

use criterion::{Criterion, criterion_group, criterion_main};
use omega_cable::analysis::layout_parameters;
use omega_cable::model::capacity::MarginAccuracy;
use omega_cable::model::interval::IntervalMinimum;
use omega_cable::model::{CriteriaMonitor, Model, Parameters, Wrench, time_grid};

const STEP: f64 = 360.0;
const TARGET_S: f64 = 2.0e-6;

struct Day {
    name: &'static str,
    model: Model,
    times: Vec<f64>,
    capacity: Vec<f64>,
}

impl Day {
    fn new(name: &'static str, angles: (f64, f64, f64)) -> Self {
        let model =
            Model::new(layout_parameters(&Parameters::default(), angles)).expect("a valid layout");
        let times: Vec<f64> = time_grid(0.0, 86400.0, STEP).collect();
        let capacity = times
            .iter()
            .map(|&t| {
                model
                    .mechanism()
                    .capacity_margin_at(
                        model.parameters(),
                        t,
                        &Wrench::zeros(),
                        MarginAccuracy::Reported,
                    )
                    .expect("margin")
            })
            .collect();
        Self {
            name,
            model,
            times,
            capacity,
        }
    }
    /// The interval rule over the day's samples; returns the refinements.
    fn rule(&self) -> u64 {
        let mut m = IntervalMinimum::default();
        let (mech, p) = (self.model.mechanism(), self.model.parameters());
        for (&t, &s) in self.times.iter().zip(&self.capacity) {
            black_box(m.push(
                t,
                Some(s),
                |tau, accuracy| {
                    mech.capacity_margin_at(p, tau, &Wrench::zeros(), accuracy)
                        .unwrap_or(f64::INFINITY)
                },
                p.margin_warning_force,
            ));
        }
        m.refined()
    }
    /// The whole pipeline over the day.
    fn steps(&mut self) {
        let mut monitor = CriteriaMonitor::new();
        for &t in &self.times {
            black_box(self.model.step(t, &Wrench::zeros(), &mut monitor));
        }
    }
}

fn benches(c: &mut Criterion) {
    let mut days = [
        Day::new(
            "paper (50°, 60°, λ 60°): 4 singular passes",
            (50.0, 60.0, 60.0),
        ),
        Day::new("(40°, 70°, λ 50°): no singular pass", (40.0, 70.0, 50.0)),
    ];
    for d in &mut days {
        let name = d.name;
        c.bench_function(
            &format!("interval rule, one day at 360 s — {name}"),
            |b| b.iter(|| d.rule()),
        );
        c.bench_function(&format!("Model::step, one day at 360 s — {name}"), |b| {
            b.iter(|| d.steps())
        });
    }
    println!("\ninterval summary (best of 5 × 200 days, per 360 s step; 240 intervals a day):");
    for d in &mut days {
        let refined = d.rule();
        let (mut rule, mut step) = (f64::INFINITY, f64::INFINITY);
        for _ in 0..5 {
            rule = rule.min(per_call(200, || {
                black_box(d.rule());
            }));
            step = step.min(per_call(200, || d.steps()));
        }
        let n = (d.times.len() - 1) as f64;
        let (rule, step) = (rule / n, step / (n + 1.0));
        println!(
            "  {}: interval rule adds {:.3} µs per step on average ({} intervals refined by Brent) — target ≤ {:.1} µs: {}; the whole step {:.3} µs (the rule is {:.0} % of it)",
            d.name,
            rule * 1e6,
            refined,
            TARGET_S * 1e6,
            if rule <= TARGET_S { "met" } else { "MISSED" },
            step * 1e6,
            rule / step * 100.0
        );
    }
}

criterion_group! {
    name = group;
    config = Criterion::default().sample_size(20);
    targets = benches
}
criterion_main!(group);
