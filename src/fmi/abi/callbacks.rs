//! `fmi2CallbackFunctions` (the FMU's side of the C layout) and the one call of the importer's
//! logger callback, behind the safe [`MessageSink`] of `logging`.

use std::ffi::{CStr, c_char, c_int, c_void};

use crate::fmi::logging::MessageSink;
use crate::fmi::status::Status;

/// `fmi2CallbackLogger` without the trailing varargs: the message is preformatted (see
/// `logging`), so no variadic argument is ever passed.
pub type LoggerFn = unsafe extern "C" fn(
    component_environment: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
);

/// `fmi2CallbackFunctions` (field order of `fmi2FunctionTypes.h`).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct CallbackFunctions {
    pub logger: Option<LoggerFn>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    pub component_environment: *mut c_void,
}

/// The importer's logger and its `componentEnvironment`, copied at instantiation.
pub(super) struct CLogger {
    pub(super) callback: LoggerFn,
    pub(super) environment: *mut c_void,
}

impl MessageSink for CLogger {
    fn deliver(&self, instance_name: &CStr, status: Status, category: &CStr, message: &CStr) {
        // SAFETY: the callback was supplied by the importer in fmi2Instantiate (non-NULL,
        // checked there) and must stay callable for the lifetime of the instance (FMI 2.0
        // §2.1.5); all pointer arguments are valid NUL-terminated strings borrowed for the
        // duration of the call, and the environment pointer is passed back unchanged.
        unsafe {
            (self.callback)(
                self.environment,
                instance_name.as_ptr(),
                status as c_int,
                category.as_ptr(),
                message.as_ptr(),
            );
        }
    }
}
