//! Rust-only hooks for the FMI 3.0 tests (cargo feature `test-hooks`, never in a shipped
//! binary): panic injection in `fmi3DoStep`, the state of an instance, forced states.

use super::{Fmi3Instance, instance3};
use crate::fmi::fmi3::state::State;
use crate::fmi::tables::Fmu;

/// Make the next `fmi3DoStep` of an instance of `M` panic inside the guard.
///
/// # Safety
/// `c` NULL or a live FMI 3.0 instance, not used concurrently.
pub unsafe fn arm_panic_in_next_step<M: Fmu>(c: Fmi3Instance) -> bool {
    // SAFETY: caller contract.
    match unsafe { instance3::<M>(c) } {
        Some(inst) => {
            inst.panic_in_next_step = true;
            true
        }
        None => false,
    }
}

/// The FMI 3.0 state of an instance of `M` (`None` for NULL / foreign pointers).
///
/// # Safety
/// `c` NULL or a live FMI 3.0 instance, not used concurrently.
pub unsafe fn state<M: Fmu>(c: Fmi3Instance) -> Option<State> {
    // SAFETY: caller contract.
    unsafe { instance3::<M>(c) }.map(|inst| inst.state3())
}

/// Force the FMI 3.0 state (the core phase follows), to test the call table in every state.
///
/// # Safety
/// `c` NULL or a live FMI 3.0 instance, not used concurrently.
pub unsafe fn force_state<M: Fmu>(c: Fmi3Instance, state: State) {
    // SAFETY: caller contract.
    if let Some(inst) = unsafe { instance3::<M>(c) } {
        inst.set_state3(state);
    }
}

/// The resource path copied at instantiation.
///
/// # Safety
/// `c` NULL or a live FMI 3.0 instance, not used concurrently.
pub unsafe fn resource_path<M: Fmu>(c: Fmi3Instance) -> Option<String> {
    // SAFETY: caller contract.
    unsafe { instance3::<M>(c) }.and_then(|inst| {
        inst.resource_location
            .as_ref()
            .map(|s| s.to_string_lossy().into_owned())
    })
}
