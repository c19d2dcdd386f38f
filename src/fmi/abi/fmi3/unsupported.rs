//! What this FMU does not provide in FMI 3.0, each exported so that importers resolving every
//! symbol load the binary: every function logs and returns `fmi3Error` (after the guard's
//! state check, so an illegal call is reported as such). None reads its array arguments.

use super::{Fmi3Boolean, Fmi3Instance, Fmi3ValueReference, guard3};
use crate::fmi::abi::guard::reject;
use crate::fmi::fmi3::state::Function;
use crate::fmi::status::Status;
use crate::fmi::tables::Fmu;

/// Log `reason` and return `fmi3Error`, unless the guard refuses the call first.
///
/// # Safety
/// `instance` NULL or live.
unsafe fn not_provided<M: Fmu>(
    instance: Fmi3Instance,
    f: Function,
    reason: &'static str,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { guard3::<M, _>(instance, f, |_inst| Err(reject(reason))) }
}

macro_rules! stub {
    ($fname:ident, $func:ident, $reason:expr $(, $arg:ident : $ty:ty)*) => {
        /// Not provided: logs and returns `fmi3Error`.
        ///
        /// # Safety
        /// `instance` NULL or live (other arguments are not read).
        #[allow(clippy::too_many_arguments)] // the signature of fmi3FunctionTypes.h
        pub unsafe fn $fname<M: Fmu>(instance: Fmi3Instance $(, $arg: $ty)*) -> Status {
            $(let _ = $arg;)*
            // SAFETY: forwarded caller contract.
            unsafe { not_provided::<M>(instance, Function::$func, $reason) }
        }
    };
}

const NO_EVENT_MODE: &str =
    "Event Mode is not supported (hasEventMode = false, eventModeUsed = false)";
const NO_CLOCKS: &str = "this FMU has no clocks";
const NO_STRUCTURAL: &str =
    "this FMU has no structural parameters, so Configuration Mode must not be entered";
const ME: &str = "Model Exchange is not supported";

stub!(fmi3EnterEventMode, EnterEventMode, NO_EVENT_MODE);
stub!(fmi3GetClock, GetClock, NO_CLOCKS, vr: *const Fmi3ValueReference, nvr: usize, values: *mut Fmi3Boolean);
stub!(fmi3SetClock, SetClock, NO_CLOCKS, vr: *const Fmi3ValueReference, nvr: usize, values: *const Fmi3Boolean);
stub!(
    fmi3GetNumberOfVariableDependencies,
    GetNumberOfVariableDependencies,
    "not provided: the dependencies are declared in modelDescription.xml (ModelStructure)",
    vr: Fmi3ValueReference,
    nDependencies: *mut usize
);
stub!(
    fmi3GetVariableDependencies,
    GetVariableDependencies,
    "not provided: the dependencies are declared in modelDescription.xml (ModelStructure)",
    dependent: Fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut Fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut i32,
    nDependencies: usize
);
stub!(
    fmi3GetAdjointDerivative,
    GetAdjointDerivative,
    "adjoint derivatives are not provided (providesAdjointDerivatives = false)",
    unknowns: *const Fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const Fmi3ValueReference,
    nKnowns: usize,
    seed: *const f64,
    nSeed: usize,
    sensitivity: *mut f64,
    nSensitivity: usize
);
stub!(
    fmi3EnterConfigurationMode,
    EnterConfigurationMode,
    NO_STRUCTURAL
);
stub!(
    fmi3ExitConfigurationMode,
    ExitConfigurationMode,
    NO_STRUCTURAL
);
stub!(fmi3GetIntervalDecimal, GetIntervalDecimal, NO_CLOCKS, vr: *const Fmi3ValueReference, nvr: usize, intervals: *mut f64, qualifiers: *mut i32);
stub!(fmi3GetIntervalFraction, GetIntervalFraction, NO_CLOCKS, vr: *const Fmi3ValueReference, nvr: usize, counters: *mut u64, resolutions: *mut u64, qualifiers: *mut i32);
stub!(fmi3GetShiftDecimal, GetShiftDecimal, NO_CLOCKS, vr: *const Fmi3ValueReference, nvr: usize, shifts: *mut f64);
stub!(fmi3GetShiftFraction, GetShiftFraction, NO_CLOCKS, vr: *const Fmi3ValueReference, nvr: usize, counters: *mut u64, resolutions: *mut u64);
stub!(fmi3SetIntervalDecimal, SetIntervalDecimal, NO_CLOCKS, vr: *const Fmi3ValueReference, nvr: usize, intervals: *const f64);
stub!(fmi3SetIntervalFraction, SetIntervalFraction, NO_CLOCKS, vr: *const Fmi3ValueReference, nvr: usize, counters: *const u64, resolutions: *const u64);
stub!(fmi3SetShiftDecimal, SetShiftDecimal, NO_CLOCKS, vr: *const Fmi3ValueReference, nvr: usize, shifts: *const f64);
stub!(fmi3SetShiftFraction, SetShiftFraction, NO_CLOCKS, vr: *const Fmi3ValueReference, nvr: usize, counters: *const u64, resolutions: *const u64);
stub!(
    fmi3EvaluateDiscreteStates,
    EvaluateDiscreteStates,
    NO_EVENT_MODE
);
stub!(
    fmi3UpdateDiscreteStates,
    UpdateDiscreteStates,
    NO_EVENT_MODE,
    discreteStatesNeedUpdate: *mut Fmi3Boolean,
    terminateSimulation: *mut Fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut Fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut Fmi3Boolean,
    nextEventTimeDefined: *mut Fmi3Boolean,
    nextEventTime: *mut f64
);
stub!(fmi3EnterContinuousTimeMode, EnterContinuousTimeMode, ME);
stub!(
    fmi3CompletedIntegratorStep,
    CompletedIntegratorStep,
    ME,
    noSetFMUStatePriorToCurrentPoint: Fmi3Boolean,
    enterEventMode: *mut Fmi3Boolean,
    terminateSimulation: *mut Fmi3Boolean
);
stub!(fmi3SetTime, SetTime, ME, time: f64);
stub!(fmi3SetContinuousStates, SetContinuousStates, ME, x: *const f64, nx: usize);
stub!(fmi3GetContinuousStateDerivatives, GetContinuousStateDerivatives, ME, x: *mut f64, nx: usize);
stub!(fmi3GetEventIndicators, GetEventIndicators, ME, z: *mut f64, nz: usize);
stub!(fmi3GetContinuousStates, GetContinuousStates, ME, x: *mut f64, nx: usize);
stub!(fmi3GetNominalsOfContinuousStates, GetNominalsOfContinuousStates, ME, x: *mut f64, nx: usize);
stub!(fmi3GetNumberOfEventIndicators, GetNumberOfEventIndicators, ME, n: *mut usize);
stub!(fmi3GetNumberOfContinuousStates, GetNumberOfContinuousStates, ME, n: *mut usize);
stub!(fmi3EnterStepMode, EnterStepMode, NO_EVENT_MODE);
stub!(
    fmi3GetOutputDerivatives,
    GetOutputDerivatives,
    "output derivatives are not provided (maxOutputDerivativeOrder = 0)",
    vr: *const Fmi3ValueReference,
    nvr: usize,
    orders: *const i32,
    values: *mut f64,
    nValues: usize
);
stub!(
    fmi3ActivateModelPartition,
    ActivateModelPartition,
    "Scheduled Execution is not supported",
    clockReference: Fmi3ValueReference,
    activationTime: f64
);
