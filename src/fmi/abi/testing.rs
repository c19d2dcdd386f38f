//! Rust-only hooks for the tests, compiled only with the cargo feature `test-hooks` (which
//! `fmu-build` never enables; it checks the shipped binary for [`TEST_HOOKS_MARKER`]). Nothing here is
//! exported from the shared library (no `no_mangle`).

use super::guard::instance;
use super::{Fmi2Component, Instance, TEST_HOOKS_MARKER};
use crate::fmi::state::State;
use crate::fmi::tables::Fmu;

/// Panic if [`arm_panic_in_next_step`] was called (inside the guard of `fmi2DoStep`).
pub(super) fn panic_if_armed<M: Fmu>(inst: &mut Instance<M>) {
    if inst.panic_in_next_step {
        inst.panic_in_next_step = false;
        #[allow(clippy::panic)]
        {
            panic!("{TEST_HOOKS_MARKER}");
        }
    }
}

/// Make the next `fmi2DoStep` of `c` panic inside the guard (proves panic containment).
/// `false` for NULL or foreign pointers.
///
/// # Safety
/// `c` must be NULL or a live instance from `fmi2Instantiate`, not used concurrently.
pub unsafe fn arm_panic_in_next_step<M: Fmu>(c: Fmi2Component) -> bool {
    // SAFETY: caller contract.
    match unsafe { instance::<M>(c) } {
        Some(inst) => {
            inst.panic_in_next_step = true;
            true
        }
        None => false,
    }
}

/// The state-machine state of `c` (or `None` for NULL / foreign pointers).
///
/// # Safety
/// `c` must be NULL or a live instance, not used concurrently.
pub unsafe fn state<M: Fmu>(c: Fmi2Component) -> Option<State> {
    // SAFETY: caller contract.
    unsafe { instance::<M>(c) }.map(|inst| inst.data.state())
}

/// Force the state-machine state (to test the call table in states this synchronous FMU
/// never enters by itself: stepInProgress, stepFailed, stepCanceled).
///
/// # Safety
/// `c` must be NULL or a live instance, not used concurrently.
pub unsafe fn force_state<M: Fmu>(c: Fmi2Component, state: State) {
    // SAFETY: caller contract.
    if let Some(inst) = unsafe { instance::<M>(c) } {
        inst.data.enter(state);
    }
}

/// Size in bytes of one instance (bounded, no growth with simulated time).
pub fn instance_size<M: Fmu>() -> usize {
    std::mem::size_of::<Instance<M>>()
}

/// The resource location copied at instantiation.
///
/// # Safety
/// `c` must be NULL or a live instance, not used concurrently.
pub unsafe fn resource_location<M: Fmu>(c: Fmi2Component) -> Option<String> {
    // SAFETY: caller contract.
    unsafe { instance::<M>(c) }.and_then(|inst| {
        inst.resource_location
            .as_ref()
            .map(|s| s.to_string_lossy().into_owned())
    })
}
