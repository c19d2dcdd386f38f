//! FMI 3.0 co-simulation over the SAME instance core as FMI 2.0 ([`crate::fmi::instance`]:
//! parameters, inputs, time, outputs, running criteria, direct feedthrough; its FMU state
//! serialization [`crate::fmi::fmu_state`]). This module holds what is specific to FMI 3.0,
//! all safe code:
//!
//! - [`state`]: the FMI 3.0 state machine and the one table of allowed calls;
//! - [`variables`]: the FMI 3.0 variables (arrays for per-cable quantities) derived from the
//!   FMI 2.0 variable table, i.e. from the parameter/input/output tables;
//! - [`model_description`]: the FMI 3.0 `modelDescription.xml` and `instantiationToken`;
//! - [`fmu_state`]: the serialized FMU state of an FMI 3.0 instance (the FMI 2.0 format with
//!   the FMI 3.0 state added to the payload and the instantiation token in the header).
//!
//! The `fmi3*` C functions are in `abi::fmi3` (the only place with `unsafe`), exported per
//! cdylib by [`crate::export_fmi3!`]: `omega-cable-fmu3` builds the binary of
//! `target/fmu/fmi3/OmegaCable.fmu` (a separate archive and binary: the FMI 2.0 archive and
//! its exported symbol set stay exactly as they were).
//!
//! Semantics are the FMI 2.0 layer's (see [`crate::fmi`]): outputs at a communication point
//! are the model at that time with the inputs current then, direct feedthrough after a set,
//! tunables applied at the next step, inputs range-checked, time tolerance 1e-9 s + 1e-9·|t|.
//! FMI 3.0 specifics: `fmi3EnterInitializationMode` carries the experiment (start, stop,
//! tolerance); `fmi3DoStep` never returns early (`earlyReturn = false`,
//! `eventHandlingNeeded = false`, `terminateSimulation = false`, `lastSuccessfulTime` = the
//! FMU's time after the call); `nValues` must equal the sum of the element counts of the
//! referenced variables; log messages go to `logMessage(instanceEnvironment, status,
//! category, message)` (`#` doubled as the variable-reference escape of FMI 3.0, no printf
//! formatting); `providesDirectionalDerivatives` as the model declares it
//! (`fmi3GetDirectionalDerivative` runs the FMI 2.0 implementation on the scalar elements of
//! the array variables, `crate::fmi::abi::fmi3`'s `derivatives`).

#[forbid(unsafe_code)]
pub mod fmu_state;
#[forbid(unsafe_code)]
pub mod model_description;
#[forbid(unsafe_code)]
pub mod state;
#[forbid(unsafe_code)]
pub mod variables;
