//! `OmegaEnvironment`: the environment model ([`crate::environment`], SPEC §10: Sun direction,
//! Earth's shadow, solar-radiation pressure) as an [`FmuModel`], through the same C ABI,
//! tables and packaging as OmegaCable.
//!
//! - **Parameters**: the six the environment shares with the cable model, under OmegaCable's
//!   names and value references (`orbitRate`, `obliquity`, `mu`, `timeOrigin`,
//!   `concentratorMass`, `pvMass`: one value for both FMUs in a system), then
//!   [`ENVIRONMENT_PARAMETERS`]. Bad values fail at `fmi2ExitInitializationMode` with a
//!   message naming the variable (table rules, then the optics sums, then R_E < R).
//! - **No inputs**; the outputs ([`OUTPUTS`]) depend on time and parameters only.
//! - **Outputs** named so they connect name to name: `externalForce[1..3]`,
//!   `externalTorque[1..3]` are W_ext of the selected reaction mode in the sign convention of
//!   OmegaCable's inputs of the same names (SPEC §5, §9, §10).

use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use super::model::{FmuModel, InvalidParameter, Outcome, invalid_parameter};
use crate::environment::{
    ENVIRONMENT_PARAMETERS, EnvironmentModel, EnvironmentParameterError, EnvironmentParameters,
    EnvironmentSample,
};
use crate::model::record::InputSpec;
use crate::model::table::{
    Derivative, Influence, Layout, OutputKind, OutputSpec, ParameterInfo, ParameterSpec, Value,
};
use crate::model::units::{DisplayUnit, Unit};
use crate::model::{PARAMETERS, Parameters};

/// The environment FMU's parameters: the shared cable-model parameters (only the six exposed
/// ones are ever changed; the others keep their defaults) and the environment's own.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct EnvironmentFmuParameters {
    pub shared: Parameters,
    pub environment: EnvironmentParameters,
}

/// FMI names of the cable-model parameters the environment FMU exposes, with the influence
/// they have on the environment's outputs.
pub const SHARED_PARAMETERS: [(&str, Influence); 6] = [
    ("orbitRate", Influence::Attitude),
    ("obliquity", Influence::Attitude),
    ("timeOrigin", Influence::Attitude),
    ("mu", Influence::Geometry),
    ("concentratorMass", Influence::Wrench),
    ("pvMass", Influence::Wrench),
];

fn cable_spec(name: &str) -> Option<&'static crate::model::parameters::ParameterSpec> {
    PARAMETERS.iter().find(|s| s.fmi_name == name)
}

/// One shared entry: the cable table's entry read and written on `shared`.
macro_rules! shared {
    ($k:literal) => {
        cable_spec(SHARED_PARAMETERS[$k].0).map(|spec| ParameterSpec {
            info: ParameterInfo {
                influence: SHARED_PARAMETERS[$k].1,
                ..spec.info
            },
            get: |p: &EnvironmentFmuParameters, k| {
                cable_spec(SHARED_PARAMETERS[$k].0)
                    .map_or(Value::Real(f64::NAN), |s| s.get(&p.shared, k))
            },
            set: |p: &mut EnvironmentFmuParameters, k, v| {
                if let Some(s) = cable_spec(SHARED_PARAMETERS[$k].0) {
                    s.set(&mut p.shared, k, v);
                }
            },
        })
    };
}

/// One environment entry read and written on `environment`.
macro_rules! own {
    ($i:literal) => {
        ParameterSpec {
            info: ENVIRONMENT_PARAMETERS[$i].info,
            get: |p: &EnvironmentFmuParameters, k| {
                ENVIRONMENT_PARAMETERS[$i].get(&p.environment, k)
            },
            set: |p: &mut EnvironmentFmuParameters, k, v| {
                ENVIRONMENT_PARAMETERS[$i].set(&mut p.environment, k, v)
            },
        }
    };
}

/// The environment FMU's parameter table (shared entries first, then the environment's).
pub fn parameters() -> &'static [ParameterSpec<EnvironmentFmuParameters>] {
    static TABLE: OnceLock<Vec<ParameterSpec<EnvironmentFmuParameters>>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t: Vec<_> = [
            shared!(0),
            shared!(1),
            shared!(2),
            shared!(3),
            shared!(4),
            shared!(5),
        ]
        .into_iter()
        .flatten()
        .collect();
        t.extend([
            own!(0),
            own!(1),
            own!(2),
            own!(3),
            own!(4),
            own!(5),
            own!(6),
            own!(7),
            own!(8),
            own!(9),
            own!(10),
            own!(11),
            own!(12),
            own!(13),
            own!(14),
            own!(15),
            own!(16),
            own!(17),
            own!(18),
            own!(19),
        ]);
        t
    })
}

type Access = (
    fn(&EnvironmentSample, usize) -> f64,
    fn(&mut EnvironmentSample, usize, f64),
);

#[allow(clippy::too_many_arguments)]
const fn output(
    fmi_name: &'static str,
    csv_column: &'static str,
    layout: Layout,
    kind: OutputKind,
    unit: Unit,
    display: Option<DisplayUnit>,
    min: Option<f64>,
    depends_on: Influence,
    value_reference: u32,
    description: &'static str,
    (read, write): Access,
) -> OutputSpec<EnvironmentSample> {
    OutputSpec {
        fmi_name,
        csv_column,
        layout,
        kind,
        unit,
        display,
        min,
        discrete: matches!(kind, OutputKind::Boolean),
        depends_on,
        value_reference,
        vr_stride: 1,
        derivative: Derivative::Refused("OmegaEnvironment provides no directional derivatives"),
        description,
        read,
        write,
    }
}

/// Component `k` of a 3-vector (NaN-free: 0 outside).
fn at(v: &nalgebra::Vector3<f64>, k: usize) -> f64 {
    v.get(k).copied().unwrap_or(0.0)
}

fn put(v: &mut nalgebra::Vector3<f64>, k: usize, x: f64) {
    if let Some(slot) = v.get_mut(k) {
        *slot = x;
    }
}

use Influence::{Attitude, Geometry, Wrench};
use Layout::{Scalar, Vector};
use OutputKind::{Boolean, Real};

/// The environment FMU's outputs, in `ModelVariables` order. **The one declaration of each.**
#[rustfmt::skip]
pub static OUTPUTS: [OutputSpec<EnvironmentSample>; 9] = [
    output("sunDirection[#]", "sun_direction_%", Vector(3), Real, Unit::One, None, None, Attitude, 200,
        "Unit vector from the Earth's centre to the Sun, @ component (SPEC 10)",
        (|r, k| at(&r.sun_direction_b, k), |r, k, x| put(&mut r.sun_direction_b, k, x))),
    output("sunLongitude", "sun_longitude", Scalar, Real, Unit::Radian, Some(DisplayUnit::Degree), Some(0.0), Attitude, 203,
        "Ecliptic longitude of the Sun lambda_s(t), wrapped to [0, 2 pi)",
        (|r, _| r.sun_longitude, |r, _, x| r.sun_longitude = x)),
    output("eclipse", "eclipse", Scalar, Boolean, Unit::One, None, None, Geometry, 204,
        "The station is (partly) in the Earth's shadow: illuminatedFraction < 1",
        (|r, _| if r.eclipse { 1.0 } else { 0.0 }, |r, _, x| r.eclipse = x != 0.0)),
    output("illuminatedFraction", "illuminated_fraction", Scalar, Real, Unit::One, None, Some(0.0), Geometry, 205,
        "Visible fraction nu of the solar disc (0 or 1 for the cylindrical shadow)",
        (|r, _| r.illuminated_fraction, |r, _, x| r.illuminated_fraction = x)),
    output("srp.assemblyForce[#]", "srp_assembly_f%", Vector(3), Real, Unit::Newton, None, None, Wrench, 206,
        "SRP force on the concentrator-PV assembly F_a, @ component",
        (|r, k| at(&r.srp_force_assembly, k), |r, k, x| put(&mut r.srp_force_assembly, k, x))),
    output("srp.assemblyTorque[#]", "srp_assembly_t%", Vector(3), Real, Unit::NewtonMetre, None, None, Wrench, 209,
        "SRP torque on the assembly about O_b T_a, @ component",
        (|r, k| at(&r.srp_torque_assembly, k), |r, k, x| put(&mut r.srp_torque_assembly, k, x))),
    output("srp.antennaForce[#]", "srp_antenna_f%", Vector(3), Real, Unit::Newton, None, None, Wrench, 212,
        "SRP force on the antenna plate, @ component",
        (|r, k| at(&r.srp_force_antenna, k), |r, k, x| put(&mut r.srp_force_antenna, k, x))),
    output("externalForce[#]", "external_f%", Vector(3), Real, Unit::Newton, None, None, Wrench, 215,
        "External force W_ext on concentrator + PV for the reaction mode, @ component (connects to OmegaCable's input of the same name)",
        (|r, k| at(&r.external_force, k), |r, k, x| put(&mut r.external_force, k, x))),
    output("externalTorque[#]", "external_t%", Vector(3), Real, Unit::NewtonMetre, None, None, Wrench, 218,
        "External torque W_ext about O_b, @ component (connects to OmegaCable's input of the same name)",
        (|r, k| at(&r.external_torque, k), |r, k, x| put(&mut r.external_torque, k, x))),
];

/// The units of the environment FMU's `UnitDefinitions`, in order.
pub const ALL_UNITS: [Unit; 10] = [
    Unit::Second,
    Unit::Metre,
    Unit::Kilogram,
    Unit::Newton,
    Unit::NewtonMetre,
    Unit::Metre3PerSecond2,
    Unit::Radian,
    Unit::RadianPerSecond,
    Unit::Metre2,
    Unit::NewtonPerMetre2,
];

fn invalid(e: &EnvironmentParameterError) -> InvalidParameter {
    match e {
        EnvironmentParameterError::Parameter(p) => invalid_parameter(p),
        other => InvalidParameter {
            variable: other.fmi_variables(),
            message: other.fmi_message(),
        },
    }
}

/// The OmegaEnvironment FMU (`modelIdentifier="OmegaEnvironment"`).
#[derive(Debug, Clone, Copy)]
pub struct EnvironmentFmu;

crate::fmu_tables!(EnvironmentFmu);

impl FmuModel for EnvironmentFmu {
    type Parameters = EnvironmentFmuParameters;
    type Record = EnvironmentSample;
    type Running = ();
    type Cache = EnvironmentModel;
    type Inputs = [f64; 0];

    const MODEL_IDENTIFIER: &'static str = "OmegaEnvironment";
    const MODEL_NAME: &'static str = "OmegaEnvironment";
    const DESCRIPTION: &'static str = "SSPS-OMEGA environment at GEO: Sun direction, Earth's shadow and the \
         solar-radiation-pressure wrench on the concentrator + PV (SPEC.md 10)";
    const INSTANCE_TAG: u64 = 0x4f4d_4547_4145_4e56; // "OMEGAENV"
    const STATE_MAGIC: [u8; 8] = *b"OMGENVIR";

    fn parameters() -> &'static [ParameterSpec<EnvironmentFmuParameters>] {
        parameters()
    }
    fn inputs() -> &'static [InputSpec] {
        &[]
    }
    fn outputs() -> &'static [OutputSpec<EnvironmentSample>] {
        &OUTPUTS
    }
    fn units() -> &'static [Unit] {
        &ALL_UNITS
    }
    fn validate(p: &EnvironmentFmuParameters) -> Result<(), InvalidParameter> {
        Self::build(p).map(|_| ())
    }
    fn validate_tunables(_p: &EnvironmentFmuParameters) -> Result<(), InvalidParameter> {
        Ok(())
    }
    fn build(p: &EnvironmentFmuParameters) -> Result<EnvironmentModel, InvalidParameter> {
        EnvironmentModel::new(&p.shared, &p.environment).map_err(|e| invalid(&e))
    }
    fn evaluate(
        cache: &mut EnvironmentModel,
        _p: &EnvironmentFmuParameters,
        t: f64,
        _inputs: &[f64; 0],
        _running: &mut (),
    ) -> (EnvironmentSample, Outcome) {
        (cache.evaluate(t), Outcome::Ok)
    }
    fn check_running(_running: &()) -> Result<(), &'static str> {
        Ok(())
    }
}
