//! Every Real output declares its directional derivative with its table entry
//! ([`Derivative`], issue 20 item 4): the tangent record gives a finite value for each
//! component of an output that declares [`Derivative::Exact`] — 0 where the output depends on
//! no input — and NaN (the FMI layer refuses it with the declared reason) for each one that
//! declares [`Derivative::Refused`]. A new output added to the table without its derivative
//! written in `model::tangent` stays NaN and fails here; it never gets a silent 0.

use omega_cable::model::record::{Derivative, OutputKind};
use omega_cable::model::table::Influence;
use omega_cable::model::tangent::Seed;
use omega_cable::model::{CriteriaMonitor, INPUT_COUNT, Inputs, Mechanism, OUTPUTS, Parameters};

#[test]
fn every_real_output_has_its_declared_derivative() {
    let p = Parameters {
        cable_stiffness: 1e7,
        thermal_expansion: 2e-5,
        ..Parameters::default()
    };
    let mut mechanism = Mechanism::new(&p).unwrap();
    let mut inputs = [0.0; INPUT_COUNT];
    inputs[0] = 0.3;
    inputs[6..].fill(300.0);
    let inputs = Inputs::from_vector(&inputs);
    let mut before = CriteriaMonitor::new();
    let mut checked = 0;
    // a few instants away from the singular ones, with a history for the running criteria
    for (i, t) in [3600.0, 7200.0, 30_000.0].into_iter().enumerate() {
        let lin = mechanism
            .linearize(&p, t, &inputs)
            .unwrap_or_else(|e| panic!("t = {t}: {e}"));
        let mut seed = Seed::default();
        seed.inputs[i] = 1.0;
        seed.inputs[6 + i] = 1.0;
        seed.tension_target = 0.5;
        let tangent = lin.tangent(&p, &inputs, &before, &seed);
        for spec in OUTPUTS.iter().filter(|s| s.kind == OutputKind::Real) {
            for k in 0..spec.len() {
                let d = spec.read(&tangent, k);
                let name = spec.fmi_component_name(k);
                match spec.derivative {
                    Derivative::Exact => {
                        assert!(
                            d.is_finite(),
                            "t = {t}: {name} declares Exact but its derivative is {d}"
                        );
                        if matches!(spec.depends_on, Influence::Attitude | Influence::Geometry) {
                            assert_eq!(d, 0.0, "{name} depends on no input");
                        }
                    }
                    Derivative::Refused(reason) => {
                        assert!(
                            d.is_nan(),
                            "{name} declares no derivative ({reason}) but gave {d}"
                        );
                        assert!(!reason.is_empty());
                    }
                }
                checked += 1;
            }
        }
        let (record, _) = mechanism.step(&p, t, &inputs, &mut before);
        assert!(record.feasible);
    }
    assert!(checked > 3 * 90, "{checked}");
    // the tensions' derivative is not trivially zero along this seed
    let lin = mechanism.linearize(&p, 3600.0, &inputs).unwrap();
    let mut seed = Seed::default();
    seed.inputs[0] = 1.0;
    let tangent = lin.tangent(&p, &inputs, &CriteriaMonitor::new(), &seed);
    assert!(tangent.tensions.iter().any(|d| d.abs() > 1e-6));
}
