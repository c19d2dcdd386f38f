//! A loaded FMU binary ([`Binary`]) and the FMI functions resolved from it ([`Functions`]).

use std::ffi::{CString, c_char, c_int, c_void};
use std::path::Path;

use crate::{CallbackFunctions, Component, Error, FMI2_COSIMULATION, Instance, LogSink, Result};

/// `fmi2Type` of an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmuType {
    /// `fmi2ModelExchange` (0).
    ModelExchange,
    /// `fmi2CoSimulation` (1).
    CoSimulation,
}

impl FmuType {
    /// The C value.
    pub fn raw(self) -> c_int {
        match self {
            FmuType::ModelExchange => crate::FMI2_MODEL_EXCHANGE,
            FmuType::CoSimulation => FMI2_COSIMULATION,
        }
    }
}

macro_rules! fmi_functions {
    ($($field:ident : $name:literal : $ty:ty;)*) => {
        /// The FMI 2.0 functions this importer calls, resolved by name (`fmi2FunctionTypes.h`
        /// signatures; statuses as C `int`).
        #[derive(Debug, Clone, Copy)]
        pub struct Functions { $(#[doc = $name] pub $field: $ty,)* }
        impl Functions {
            fn resolve(lib: &libloading::Library) -> Result<Self> {
                // SAFETY: the symbol types are those of fmi2FunctionTypes.h.
                unsafe {
                    Ok(Functions {
                        $($field: *lib.get::<$ty>(concat!($name, "\0").as_bytes())
                            .map_err(|e| Error::new(format!("Symbol {} is missing: {e}", $name)))?,)*
                    })
                }
            }
        }
    };
}

fmi_functions! {
    get_types_platform: "fmi2GetTypesPlatform": unsafe extern "C" fn() -> *const c_char;
    get_version: "fmi2GetVersion": unsafe extern "C" fn() -> *const c_char;
    set_debug_logging: "fmi2SetDebugLogging": unsafe extern "C" fn(Component, c_int, usize, *const *const c_char) -> c_int;
    instantiate: "fmi2Instantiate": unsafe extern "C" fn(*const c_char, c_int, *const c_char, *const c_char, *const CallbackFunctions, c_int, c_int) -> Component;
    free_instance: "fmi2FreeInstance": unsafe extern "C" fn(Component);
    setup_experiment: "fmi2SetupExperiment": unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> c_int;
    enter_initialization_mode: "fmi2EnterInitializationMode": unsafe extern "C" fn(Component) -> c_int;
    exit_initialization_mode: "fmi2ExitInitializationMode": unsafe extern "C" fn(Component) -> c_int;
    terminate: "fmi2Terminate": unsafe extern "C" fn(Component) -> c_int;
    reset: "fmi2Reset": unsafe extern "C" fn(Component) -> c_int;
    get_real: "fmi2GetReal": unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> c_int;
    get_integer: "fmi2GetInteger": unsafe extern "C" fn(Component, *const u32, usize, *mut c_int) -> c_int;
    get_boolean: "fmi2GetBoolean": unsafe extern "C" fn(Component, *const u32, usize, *mut c_int) -> c_int;
    set_real: "fmi2SetReal": unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> c_int;
    set_integer: "fmi2SetInteger": unsafe extern "C" fn(Component, *const u32, usize, *const c_int) -> c_int;
    set_boolean: "fmi2SetBoolean": unsafe extern "C" fn(Component, *const u32, usize, *const c_int) -> c_int;
    get_fmu_state: "fmi2GetFMUstate": unsafe extern "C" fn(Component, *mut *mut c_void) -> c_int;
    set_fmu_state: "fmi2SetFMUstate": unsafe extern "C" fn(Component, *mut c_void) -> c_int;
    free_fmu_state: "fmi2FreeFMUstate": unsafe extern "C" fn(Component, *mut *mut c_void) -> c_int;
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize": unsafe extern "C" fn(Component, *mut c_void, *mut usize) -> c_int;
    serialize_fmu_state: "fmi2SerializeFMUstate": unsafe extern "C" fn(Component, *mut c_void, *mut c_char, usize) -> c_int;
    deserialize_fmu_state: "fmi2DeSerializeFMUstate": unsafe extern "C" fn(Component, *const c_char, usize, *mut *mut c_void) -> c_int;
    do_step: "fmi2DoStep": unsafe extern "C" fn(Component, f64, f64, c_int) -> c_int;
    get_status: "fmi2GetStatus": unsafe extern "C" fn(Component, c_int, *mut c_int) -> c_int;
    get_real_status: "fmi2GetRealStatus": unsafe extern "C" fn(Component, c_int, *mut f64) -> c_int;
    get_directional_derivative: "fmi2GetDirectionalDerivative": unsafe extern "C" fn(Component, *const u32, usize, *const u32, usize, *const f64, *mut f64) -> c_int;
    enter_event_mode: "fmi2EnterEventMode": unsafe extern "C" fn(Component) -> c_int;
    new_discrete_states: "fmi2NewDiscreteStates": unsafe extern "C" fn(Component, *mut crate::EventInfo) -> c_int;
    enter_continuous_time_mode: "fmi2EnterContinuousTimeMode": unsafe extern "C" fn(Component) -> c_int;
    completed_integrator_step: "fmi2CompletedIntegratorStep": unsafe extern "C" fn(Component, c_int, *mut c_int, *mut c_int) -> c_int;
    set_time: "fmi2SetTime": unsafe extern "C" fn(Component, f64) -> c_int;
    set_continuous_states: "fmi2SetContinuousStates": unsafe extern "C" fn(Component, *const f64, usize) -> c_int;
    get_derivatives: "fmi2GetDerivatives": unsafe extern "C" fn(Component, *mut f64, usize) -> c_int;
    get_event_indicators: "fmi2GetEventIndicators": unsafe extern "C" fn(Component, *mut f64, usize) -> c_int;
    get_continuous_states: "fmi2GetContinuousStates": unsafe extern "C" fn(Component, *mut f64, usize) -> c_int;
    get_nominals_of_continuous_states: "fmi2GetNominalsOfContinuousStates": unsafe extern "C" fn(Component, *mut f64, usize) -> c_int;
}

/// The FMI 2 platform directory of this host (`linux64`, `darwin64`, `win64`, …).
pub fn platform() -> &'static str {
    match (std::env::consts::OS, cfg!(target_pointer_width = "64")) {
        ("linux", true) => "linux64",
        ("linux", false) => "linux32",
        ("macos", _) => "darwin64",
        ("windows", true) => "win64",
        ("windows", false) => "win32",
        (os, _) => os,
    }
}

/// `dlopen` an FMU binary (any FMI version).
pub(crate) fn open_library(path: &Path) -> Result<libloading::Library> {
    // SAFETY: loading an FMU binary runs its initialisers; that is what every importer does.
    unsafe { libloading::Library::new(path) }
        .map_err(|e| Error::new(format!("cannot load {}: {e}", path.display())))
}

/// The names in `names` that `lib` does not export.
pub(crate) fn missing_symbols<'n>(
    lib: &libloading::Library,
    names: impl IntoIterator<Item = &'n str>,
) -> Vec<String> {
    names
        .into_iter()
        .filter(|n| {
            // SAFETY: only the address is looked up, never called.
            unsafe { lib.get::<*const c_void>(format!("{n}\0").as_bytes()) }.is_err()
        })
        .map(str::to_string)
        .collect()
}

/// A loaded FMU binary (shared library) with its resolved functions.
pub struct Binary {
    /// The resolved FMI functions (valid while the binary is loaded).
    pub f: Functions,
    lib: libloading::Library,
}

impl Binary {
    /// `dlopen` a shared library and resolve the FMI 2.0 functions this importer calls.
    pub fn load(path: &Path) -> Result<Binary> {
        let lib = open_library(path)?;
        let f = Functions::resolve(&lib)?;
        Ok(Binary { f, lib })
    }

    /// The names in `names` that the binary does not export.
    pub fn missing_symbols<'n>(&self, names: impl IntoIterator<Item = &'n str>) -> Vec<String> {
        missing_symbols(&self.lib, names)
    }

    /// `fmi2Instantiate` (co-simulation) with a fresh [`LogSink`] (NULL → `Err` with the log).
    pub fn instantiate(
        &self,
        name: &str,
        guid: &str,
        resource_uri: &str,
        logging_on: bool,
        echo: bool,
    ) -> Result<Instance<'_>> {
        self.instantiate_as(
            FmuType::CoSimulation,
            name,
            guid,
            resource_uri,
            logging_on,
            echo,
        )
    }

    /// `fmi2Instantiate` for `fmu_type` with a fresh [`LogSink`] (NULL → `Err` with the log).
    pub fn instantiate_as(
        &self,
        fmu_type: FmuType,
        name: &str,
        guid: &str,
        resource_uri: &str,
        logging_on: bool,
        echo: bool,
    ) -> Result<Instance<'_>> {
        let sink = Box::new(LogSink::new(echo));
        let callbacks = Box::new(sink.callbacks());
        let cstr = |s: &str| CString::new(s).map_err(|e| Error::new(format!("{s:?}: {e}")));
        let (c_name, c_guid, c_uri) = (cstr(name)?, cstr(guid)?, cstr(resource_uri)?);
        // SAFETY: all strings are NUL-terminated and outlive the call; callbacks and sink are
        // boxed and kept alive by the Instance until after fmi2FreeInstance.
        let component = unsafe {
            (self.f.instantiate)(
                c_name.as_ptr(),
                fmu_type.raw(),
                c_guid.as_ptr(),
                c_uri.as_ptr(),
                &*callbacks,
                0,
                c_int::from(logging_on),
            )
        };
        if component.is_null() {
            return Err(Error::new(format!(
                "fmi2Instantiate({name}) returned NULL; log: {:?}",
                sink.messages()
            )));
        }
        Ok(Instance {
            f: &self.f,
            md: None,
            component,
            sink,
            _callbacks: callbacks,
        })
    }

    /// Keep the library mapped until the process exits (no `dlclose`), as most importers do.
    /// Under valgrind the FMU's one-time statics then stay reachable instead of being reported
    /// as lost when the library is unmapped.
    pub fn keep_loaded(self) {
        std::mem::forget(self.lib);
    }
}
