//! # fmi_importer — a small FMI 2.0 co-simulation importer
//!
//! Loads an FMU the way every importer does and knows nothing but the FMI 2.0 standard (it does
//! not depend on the FMU it loads, so it loads any co-simulation FMU):
//!
//! 1. [`Fmu::load`] unzips the `.fmu` into a temporary directory, parses `modelDescription.xml`
//!    ([`ModelDescription`]) and `dlopen`s `binaries/<platform>/<modelIdentifier>.<ext>`
//!    ([`Binary`]), resolving the FMI functions by name ([`Functions`]).
//! 2. [`Fmu::instantiate`] creates an [`Instance`] with this crate's logger callback, whose
//!    messages are collected in a [`LogSink`] (the `componentEnvironment`).
//! 3. [`Instance`] wraps the calls (`fmi2SetupExperiment` … `fmi2DoStep` …, FMU state and its
//!    serialization); value references are looked up by name in the XML, never hard-coded.
//! 4. [`OutputReader`] reads every output declared in the XML at a communication point as one
//!    [`Sample`]; [`run_fixed`] steps with a fixed communication step size.
//!
//! [`functions`] holds the one list of FMI 2.0 function names (also used by `fmu-build` to check
//! the exported symbols of a binary).
//!
//! The importer's side of the C ABI ([`CallbackFunctions`], [`LoggerFn`]) is declared here with
//! the layout of `fmi2FunctionTypes.h`. The logger is declared with the five fixed parameters of
//! `fmi2CallbackLogger` (stable Rust cannot define a C-variadic function); this is sound on
//! x86_64/aarch64 as long as the FMU passes no variadic arguments (it must preformat its
//! messages, as FMI logging rules require).
#![deny(unsafe_op_in_unsafe_fn)]

pub mod functions;
pub mod model_description;

use std::collections::HashMap;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

pub use model_description::{ModelDescription, ScalarVariable, VariableType};

/// `fmi2Status` as the importer sees it (the FMU returns a C `int`; see [`Status::from_raw`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    /// `fmi2OK`
    Ok = 0,
    /// `fmi2Warning`
    Warning = 1,
    /// `fmi2Discard`
    Discard = 2,
    /// `fmi2Error`
    Error = 3,
    /// `fmi2Fatal`
    Fatal = 4,
    /// `fmi2Pending`
    Pending = 5,
}

impl Status {
    /// The status for a returned C `int` (`None` for a value outside the enum).
    pub fn from_raw(raw: c_int) -> Option<Status> {
        Some(match raw {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            _ => return None,
        })
    }
}

/// `fmi2Type`: `fmi2CoSimulation`.
pub const FMI2_COSIMULATION: c_int = 1;

/// `fmi2Component`.
pub type Component = *mut c_void;

/// `fmi2CallbackLogger` with its five fixed parameters (see the crate docs).
pub type LoggerFn = unsafe extern "C" fn(
    component_environment: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
);

/// `fmi2CallbackFunctions` (field order of `fmi2FunctionTypes.h`), the importer's side.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct CallbackFunctions {
    /// `logger`.
    pub logger: Option<LoggerFn>,
    /// `allocateMemory` (calloc semantics).
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// `freeMemory` (free semantics).
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// `stepFinished` (NULL: no asynchronous stepping).
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    /// `componentEnvironment`.
    pub component_environment: *mut c_void,
}

unsafe extern "C" {
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

/// What went wrong: a message naming the call, and the FMI status if a call returned one.
#[derive(Debug, Clone, PartialEq)]
pub struct Error {
    /// The status the FMU returned (`None` for loading/lookup errors).
    pub status: Option<Status>,
    /// What failed and why (with the last log messages for FMI calls).
    pub message: String,
}

impl Error {
    fn new(message: impl Into<String>) -> Error {
        Error {
            status: None,
            message: message.into(),
        }
    }
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

/// The result of an importer call.
pub type Result<T> = std::result::Result<T, Error>;

// ---------------------------------------------------------------------------------------------
// Log sink

/// One message received by the logger callback.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    /// The `componentEnvironment` pointer the FMU passed back (as an address).
    pub environment: usize,
    /// The `instanceName` pointer as received (an FMU must pass its own copy).
    pub instance_name_ptr: usize,
    /// `instanceName` as received.
    pub instance_name: String,
    /// `status` as received.
    pub status: c_int,
    /// `category` (`<NULL>` if NULL).
    pub category: String,
    /// `message` (`<NULL>` if NULL).
    pub message: String,
}

/// Where [`logger`] stores messages: pass a `&LogSink` as `componentEnvironment`.
#[derive(Debug, Default)]
pub struct LogSink {
    records: Mutex<Vec<LogRecord>>,
    /// Print each message to stderr as it arrives.
    pub echo: bool,
}

impl LogSink {
    /// A sink that also prints each message to stderr when `echo`.
    pub fn new(echo: bool) -> LogSink {
        LogSink {
            records: Mutex::new(Vec::new()),
            echo,
        }
    }

    /// Every message received so far.
    pub fn records(&self) -> Vec<LogRecord> {
        self.records.lock().map(|r| r.clone()).unwrap_or_default()
    }

    /// The message texts received so far.
    pub fn messages(&self) -> Vec<String> {
        self.records().into_iter().map(|r| r.message).collect()
    }

    /// The last message received.
    pub fn last(&self) -> Option<LogRecord> {
        self.records.lock().ok().and_then(|r| r.last().cloned())
    }

    /// Did any message contain `needle`?
    pub fn contains(&self, needle: &str) -> bool {
        self.messages().iter().any(|m| m.contains(needle))
    }

    /// Forget the messages received so far.
    pub fn clear(&self) {
        if let Ok(mut r) = self.records.lock() {
            r.clear();
        }
    }

    /// The address passed as `componentEnvironment`.
    pub fn env_ptr(&self) -> *mut c_void {
        std::ptr::from_ref(self).cast_mut().cast()
    }

    /// Callbacks with [`logger`], calloc/free and this sink as `componentEnvironment`. The sink
    /// must outlive every instance created with them.
    pub fn callbacks(&self) -> CallbackFunctions {
        CallbackFunctions {
            logger: Some(logger),
            allocate_memory: Some(calloc),
            free_memory: Some(free),
            step_finished: None,
            component_environment: self.env_ptr(),
        }
    }
}

fn lossy(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".to_string()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings valid for the duration of the call.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The logger callback: stores each message in the [`LogSink`] that `env` points to (or prints
/// it to stderr if `env` is NULL).
///
/// # Safety
/// `env` must be NULL or point to a live [`LogSink`]; the strings NULL or NUL-terminated.
pub unsafe extern "C" fn logger(
    env: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let record = LogRecord {
        environment: env as usize,
        instance_name_ptr: instance_name as usize,
        instance_name: lossy(instance_name),
        status,
        category: lossy(category),
        message: lossy(message),
    };
    if env.is_null() {
        eprintln!("[FMU log, NULL environment] {record:?}");
        return;
    }
    // SAFETY: per the contract `env` points to a live LogSink.
    let sink = unsafe { &*env.cast::<LogSink>() };
    if sink.echo {
        eprintln!(
            "[{}] {} {}: {}",
            record.instance_name, record.status, record.category, record.message
        );
    }
    if let Ok(mut records) = sink.records.lock() {
        records.push(record);
    }
}

// ---------------------------------------------------------------------------------------------
// The binary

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

/// A loaded FMU binary (shared library) with its resolved functions.
pub struct Binary {
    /// The resolved FMI functions (valid while the binary is loaded).
    pub f: Functions,
    lib: libloading::Library,
}

impl Binary {
    /// `dlopen` a shared library and resolve the FMI 2.0 functions this importer calls.
    pub fn load(path: &Path) -> Result<Binary> {
        // SAFETY: loading an FMU binary runs its initialisers; that is what every importer does.
        let lib = unsafe { libloading::Library::new(path) }
            .map_err(|e| Error::new(format!("cannot load {}: {e}", path.display())))?;
        let f = Functions::resolve(&lib)?;
        Ok(Binary { f, lib })
    }

    /// The names in `names` that the binary does not export.
    pub fn missing_symbols<'n>(&self, names: impl IntoIterator<Item = &'n str>) -> Vec<String> {
        names
            .into_iter()
            .filter(|n| {
                // SAFETY: only the address is looked up, never called.
                unsafe { self.lib.get::<*const c_void>(format!("{n}\0").as_bytes()) }.is_err()
            })
            .map(str::to_string)
            .collect()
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
        let sink = Box::new(LogSink::new(echo));
        let callbacks = Box::new(sink.callbacks());
        let cstr = |s: &str| CString::new(s).map_err(|e| Error::new(format!("{s:?}: {e}")));
        let (c_name, c_guid, c_uri) = (cstr(name)?, cstr(guid)?, cstr(resource_uri)?);
        // SAFETY: all strings are NUL-terminated and outlive the call; callbacks and sink are
        // boxed and kept alive by the Instance until after fmi2FreeInstance.
        let component = unsafe {
            (self.f.instantiate)(
                c_name.as_ptr(),
                FMI2_COSIMULATION,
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

// ---------------------------------------------------------------------------------------------
// The archive

/// A loaded FMU: the extracted archive, its model description and the loaded binary.
pub struct Fmu {
    /// Where the archive was extracted (removed on drop).
    pub dir: tempfile::TempDir,
    /// The parsed `modelDescription.xml`.
    pub md: ModelDescription,
    /// The raw XML text.
    pub xml: String,
    /// The binary `binaries/<platform>/<modelIdentifier>.<ext>`.
    pub binary: Binary,
}

/// `$CARGO_TARGET_DIR/fmu/<model_identifier>.fmu` if that variable is set, else
/// `<this workspace>/target/fmu/<model_identifier>.fmu`: where `fmu-build` writes the FMUs of
/// this workspace.
pub fn packaged_fmu(model_identifier: &str) -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../target"));
    target.join("fmu").join(format!("{model_identifier}.fmu"))
}

impl Fmu {
    /// Unzip `path`, read its `modelDescription.xml` and load the co-simulation binary named by
    /// `CoSimulation/@modelIdentifier`.
    pub fn load(path: &Path) -> Result<Fmu> {
        if !path.exists() {
            return Err(Error::new(format!(
                "{} not found: run `cargo run --release -p fmu-build` first",
                path.display()
            )));
        }
        let dir = tempfile::tempdir().map_err(|e| Error::new(format!("tempdir: {e}")))?;
        let file = std::fs::File::open(path)
            .map_err(|e| Error::new(format!("{}: {e}", path.display())))?;
        let mut archive = zip::ZipArchive::new(file)
            .map_err(|e| Error::new(format!("{}: not a ZIP archive: {e}", path.display())))?;
        archive
            .extract(dir.path())
            .map_err(|e| Error::new(format!("cannot extract {}: {e}", path.display())))?;
        let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
            .map_err(|e| Error::new(format!("{}: modelDescription.xml: {e}", path.display())))?;
        let md = ModelDescription::parse(&xml).map_err(|e| Error::new(e.to_string()))?;
        let id = md.model_identifier().ok_or_else(|| {
            Error::new(
                "modelDescription.xml: expected CoSimulation/@modelIdentifier but found none",
            )
        })?;
        let so = dir
            .path()
            .join("binaries")
            .join(platform())
            .join(format!("{id}{}", std::env::consts::DLL_SUFFIX));
        let binary = Binary::load(&so)?;
        Ok(Fmu {
            dir,
            md,
            xml,
            binary,
        })
    }

    /// The value reference of a variable by name.
    pub fn vr(&self, name: &str) -> Result<u32> {
        self.md.value_reference(name).ok_or_else(|| {
            Error::new(format!(
                "modelDescription.xml has no variable named {name:?}"
            ))
        })
    }

    /// The resource location URI of the extracted archive.
    pub fn resource_uri(&self) -> String {
        format!("file://{}/resources", self.dir.path().display())
    }

    /// Instantiate a co-simulation instance with `loggingOn = true`.
    pub fn instantiate(&self, name: &str) -> Result<Instance<'_>> {
        self.instantiate_with(name, true, false)
    }

    /// Instantiate with the XML's GUID, explicit `loggingOn` and stderr echo of the log.
    pub fn instantiate_with(
        &self,
        name: &str,
        logging_on: bool,
        echo: bool,
    ) -> Result<Instance<'_>> {
        let mut inst = self.binary.instantiate(
            name,
            self.md.guid(),
            &self.resource_uri(),
            logging_on,
            echo,
        )?;
        inst.md = Some(&self.md);
        Ok(inst)
    }

    /// See [`Binary::keep_loaded`].
    pub fn keep_loaded(self) {
        self.binary.keep_loaded();
    }
}

// ---------------------------------------------------------------------------------------------
// An instance

/// An `fmi2FMUstate` of an instance (opaque; release it with [`Instance::free_state`] of the
/// same instance, or it leaks).
#[derive(Debug)]
pub struct FmuState(*mut c_void);

/// An instance; `fmi2FreeInstance` on drop.
pub struct Instance<'a> {
    /// The functions of its binary.
    pub f: &'a Functions,
    md: Option<&'a ModelDescription>,
    /// The `fmi2Component`.
    pub component: Component,
    /// Where the logger stores messages (the `componentEnvironment`).
    pub sink: Box<LogSink>,
    _callbacks: Box<CallbackFunctions>,
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: component came from fmi2Instantiate of this binary and is freed exactly once.
        unsafe { (self.f.free_instance)(self.component) };
    }
}

impl Instance<'_> {
    /// The `componentEnvironment` pointer given at instantiation.
    pub fn env_ptr(&self) -> usize {
        self.sink.env_ptr() as usize
    }

    /// Messages received so far.
    pub fn log(&self) -> Vec<LogRecord> {
        self.sink.records()
    }

    /// `Ok(status)` for fmi2OK/fmi2Warning, else an [`Error`] naming the call, the status and
    /// the last log messages.
    pub fn check(&self, what: &str, raw: c_int) -> Result<Status> {
        match Status::from_raw(raw) {
            Some(s @ (Status::Ok | Status::Warning)) => Ok(s),
            status => {
                let log = self.log();
                let last: Vec<&str> = log
                    .iter()
                    .rev()
                    .take(3)
                    .map(|r| r.message.as_str())
                    .collect();
                Err(Error {
                    status,
                    message: format!("{what} returned status {raw}; last log messages: {last:?}"),
                })
            }
        }
    }

    /// The value reference of a variable by name (from the model description).
    pub fn vr(&self, name: &str) -> Result<u32> {
        let md = self.md.ok_or_else(|| {
            Error::new(format!(
                "no modelDescription.xml for this instance: cannot look up {name:?}"
            ))
        })?;
        md.value_reference(name).ok_or_else(|| {
            Error::new(format!(
                "modelDescription.xml has no variable named {name:?}"
            ))
        })
    }

    fn vrs(&self, names: &[&str]) -> Result<Vec<u32>> {
        names.iter().map(|n| self.vr(n)).collect()
    }

    /// `fmi2SetupExperiment` (tolerance undefined; stop time defined if `Some`).
    pub fn setup_experiment(&self, start: f64, stop: Option<f64>) -> Result<Status> {
        // SAFETY: a live component of this binary.
        let s = unsafe {
            (self.f.setup_experiment)(
                self.component,
                0,
                0.0,
                start,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&self) -> Result<Status> {
        // SAFETY: a live component of this binary.
        let s = unsafe { (self.f.enter_initialization_mode)(self.component) };
        self.check("fmi2EnterInitializationMode", s)
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&self) -> Result<Status> {
        // SAFETY: a live component of this binary.
        let s = unsafe { (self.f.exit_initialization_mode)(self.component) };
        self.check("fmi2ExitInitializationMode", s)
    }

    /// Setup, enter and exit initialization (the usual importer sequence).
    pub fn initialize(&self, start: f64, stop: Option<f64>) -> Result<()> {
        self.setup_experiment(start, stop)?;
        self.enter_initialization_mode()?;
        self.exit_initialization_mode()?;
        Ok(())
    }

    /// `fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)`; the raw status.
    pub fn do_step_raw(&self, t: f64, h: f64) -> c_int {
        // SAFETY: a live component of this binary.
        unsafe { (self.f.do_step)(self.component, t, h, 1) }
    }

    /// `fmi2DoStep`; fmi2OK or fmi2Warning accepted.
    pub fn do_step(&self, t: f64, h: f64) -> Result<Status> {
        let s = self.do_step_raw(t, h);
        self.check("fmi2DoStep", s)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&self) -> Result<Status> {
        // SAFETY: a live component of this binary.
        let s = unsafe { (self.f.terminate)(self.component) };
        self.check("fmi2Terminate", s)
    }

    /// `fmi2Reset`.
    pub fn reset(&self) -> Result<Status> {
        // SAFETY: a live component of this binary.
        let s = unsafe { (self.f.reset)(self.component) };
        self.check("fmi2Reset", s)
    }

    /// `fmi2GetReal` for the given value references.
    pub fn get_reals(&self, vrs: &[u32]) -> Result<Vec<f64>> {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: both arrays have vrs.len() elements.
        let s =
            unsafe { (self.f.get_real)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", s)?;
        Ok(out)
    }

    /// `fmi2GetBoolean` for the given value references.
    pub fn get_booleans(&self, vrs: &[u32]) -> Result<Vec<bool>> {
        let mut out: Vec<c_int> = vec![-1; vrs.len()];
        // SAFETY: both arrays have vrs.len() elements.
        let s = unsafe {
            (self.f.get_boolean)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        self.check("fmi2GetBoolean", s)?;
        Ok(out.into_iter().map(|x| x != 0).collect())
    }

    /// `fmi2GetReal` of one variable by name.
    pub fn real(&self, name: &str) -> Result<f64> {
        Ok(self.get_reals(&[self.vr(name)?])?[0])
    }

    /// `fmi2GetBoolean` of one variable by name.
    pub fn boolean(&self, name: &str) -> Result<bool> {
        Ok(self.get_booleans(&[self.vr(name)?])?[0])
    }

    /// `fmi2GetInteger` of one variable by name.
    pub fn integer(&self, name: &str) -> Result<i32> {
        let vr = [self.vr(name)?];
        let mut out: c_int = -1;
        // SAFETY: one element each.
        let s = unsafe { (self.f.get_integer)(self.component, vr.as_ptr(), 1, &mut out) };
        self.check("fmi2GetInteger", s)?;
        Ok(out)
    }

    /// `fmi2SetReal` of variables by name (`names` and `values` of equal length).
    pub fn set_reals(&self, names: &[&str], values: &[f64]) -> Result<Status> {
        if names.len() != values.len() {
            return Err(Error::new(format!(
                "set_reals: expected as many values as names ({}) but got {}",
                names.len(),
                values.len()
            )));
        }
        let vrs = self.vrs(names)?;
        // SAFETY: both arrays have vrs.len() elements.
        let s =
            unsafe { (self.f.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetReal", s)
    }

    /// `fmi2SetInteger` of one variable by name.
    pub fn set_integer(&self, name: &str, value: i32) -> Result<Status> {
        let vr = [self.vr(name)?];
        // SAFETY: one element each.
        let s = unsafe { (self.f.set_integer)(self.component, vr.as_ptr(), 1, &value) };
        self.check("fmi2SetInteger", s)
    }

    /// `fmi2SetBoolean` of one variable by name.
    pub fn set_boolean(&self, name: &str, value: bool) -> Result<Status> {
        let vr = [self.vr(name)?];
        let value = c_int::from(value);
        // SAFETY: one element each.
        let s = unsafe { (self.f.set_boolean)(self.component, vr.as_ptr(), 1, &value) };
        self.check("fmi2SetBoolean", s)
    }

    /// `fmi2GetFMUstate` into a new state.
    pub fn get_state(&self) -> Result<FmuState> {
        let mut state: *mut c_void = std::ptr::null_mut();
        // SAFETY: state is a valid out pointer (NULL → the FMU allocates).
        let s = unsafe { (self.f.get_fmu_state)(self.component, &mut state) };
        self.check("fmi2GetFMUstate", s)?;
        Ok(FmuState(state))
    }

    /// `fmi2SetFMUstate`.
    pub fn set_state(&self, state: &FmuState) -> Result<Status> {
        // SAFETY: the state came from fmi2GetFMUstate/fmi2DeSerializeFMUstate of this binary
        // and was not freed (FmuState is consumed by free_state).
        let s = unsafe { (self.f.set_fmu_state)(self.component, state.0) };
        self.check("fmi2SetFMUstate", s)
    }

    /// `fmi2FreeFMUstate`.
    pub fn free_state(&self, state: FmuState) -> Result<Status> {
        let mut ptr = state.0;
        // SAFETY: as in set_state; freed exactly once (the FmuState is consumed).
        let s = unsafe { (self.f.free_fmu_state)(self.component, &mut ptr) };
        self.check("fmi2FreeFMUstate", s)
    }

    /// `fmi2SerializedFMUstateSize` + `fmi2SerializeFMUstate`.
    pub fn serialize(&self, state: &FmuState) -> Result<Vec<u8>> {
        let mut size = 0usize;
        // SAFETY: as in set_state; `size` is a valid out pointer.
        let s = unsafe { (self.f.serialized_fmu_state_size)(self.component, state.0, &mut size) };
        self.check("fmi2SerializedFMUstateSize", s)?;
        let mut bytes = vec![0u8; size];
        // SAFETY: as in set_state; the buffer has `size` bytes.
        let s = unsafe {
            (self.f.serialize_fmu_state)(self.component, state.0, bytes.as_mut_ptr().cast(), size)
        };
        self.check("fmi2SerializeFMUstate", s)?;
        Ok(bytes)
    }

    /// `fmi2DeSerializeFMUstate` into a new state.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<FmuState> {
        let mut state: *mut c_void = std::ptr::null_mut();
        // SAFETY: the buffer has bytes.len() bytes; state is a valid out pointer.
        let s = unsafe {
            (self.f.deserialize_fmu_state)(
                self.component,
                bytes.as_ptr().cast(),
                bytes.len(),
                &mut state,
            )
        };
        self.check("fmi2DeSerializeFMUstate", s)?;
        Ok(FmuState(state))
    }
}

// ---------------------------------------------------------------------------------------------
// Outputs

#[derive(Debug)]
struct OutputNames {
    reals: Vec<String>,
    booleans: Vec<String>,
    index: HashMap<String, usize>,
}

/// Reads every Real and Boolean output declared in `modelDescription.xml` (document order).
#[derive(Debug, Clone)]
pub struct OutputReader {
    real_vrs: Vec<u32>,
    boolean_vrs: Vec<u32>,
    names: Arc<OutputNames>,
}

/// The outputs at one communication point.
#[derive(Debug, Clone)]
pub struct Sample {
    /// The communication point (s).
    pub time: f64,
    /// Real outputs in the order of [`Sample::real_names`].
    pub reals: Vec<f64>,
    /// Boolean outputs in the order of [`Sample::boolean_names`].
    pub booleans: Vec<bool>,
    names: Arc<OutputNames>,
}

impl PartialEq for Sample {
    fn eq(&self, other: &Sample) -> bool {
        self.time.to_bits() == other.time.to_bits()
            && self.reals.len() == other.reals.len()
            && self
                .reals
                .iter()
                .zip(&other.reals)
                .all(|(a, b)| a.to_bits() == b.to_bits())
            && self.booleans == other.booleans
            && self.names.reals == other.names.reals
            && self.names.booleans == other.names.booleans
    }
}

impl Sample {
    /// A Real output by name.
    pub fn real(&self, name: &str) -> Option<f64> {
        let &i = self.names.index.get(name)?;
        self.names
            .reals
            .get(i)
            .filter(|n| *n == name)
            .and_then(|_| self.reals.get(i).copied())
    }

    /// A Boolean output by name.
    pub fn boolean(&self, name: &str) -> Option<bool> {
        let &i = self.names.index.get(name)?;
        self.names
            .booleans
            .get(i)
            .filter(|n| *n == name)
            .and_then(|_| self.booleans.get(i).copied())
    }

    /// Names of the Real outputs, in the order of [`Sample::reals`].
    pub fn real_names(&self) -> &[String] {
        &self.names.reals
    }

    /// Names of the Boolean outputs, in the order of [`Sample::booleans`].
    pub fn boolean_names(&self) -> &[String] {
        &self.names.booleans
    }
}

impl OutputReader {
    /// The Real and Boolean outputs of this model description.
    pub fn new(md: &ModelDescription) -> OutputReader {
        let (mut real_vrs, mut boolean_vrs) = (Vec::new(), Vec::new());
        let mut names = OutputNames {
            reals: Vec::new(),
            booleans: Vec::new(),
            index: HashMap::new(),
        };
        for v in md.outputs() {
            let (vrs, list) = match v.var_type {
                VariableType::Real => (&mut real_vrs, &mut names.reals),
                VariableType::Boolean => (&mut boolean_vrs, &mut names.booleans),
                _ => continue,
            };
            names.index.insert(v.name.clone(), list.len());
            vrs.push(v.value_reference);
            list.push(v.name.clone());
        }
        OutputReader {
            real_vrs,
            boolean_vrs,
            names: Arc::new(names),
        }
    }

    /// Names of the Real outputs read.
    pub fn real_names(&self) -> &[String] {
        &self.names.reals
    }

    /// Read the outputs of `inst` at communication point `time`.
    pub fn read(&self, inst: &Instance<'_>, time: f64) -> Result<Sample> {
        Ok(Sample {
            time,
            reals: inst.get_reals(&self.real_vrs)?,
            booleans: inst.get_booleans(&self.boolean_vrs)?,
            names: Arc::clone(&self.names),
        })
    }
}

/// Run `[t0, t0 + n h]` with fixed steps from an initialized instance: the outputs at every
/// communication point including `t0`.
pub fn run_fixed(
    inst: &Instance<'_>,
    reader: &OutputReader,
    t0: f64,
    h: f64,
    n: usize,
) -> Result<Vec<Sample>> {
    let mut out = Vec::with_capacity(n + 1);
    out.push(reader.read(inst, t0)?);
    for k in 0..n {
        let t = t0 + k as f64 * h;
        inst.do_step(t, h)?;
        out.push(reader.read(inst, t0 + (k + 1) as f64 * h)?);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}">
  <CoSimulation modelIdentifier="M_id"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent"><Real/></ScalarVariable>
    <ScalarVariable name="y" valueReference="3" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="ok" valueReference="4" causality="output" variability="discrete"><Boolean/></ScalarVariable>
    <ScalarVariable name="p" valueReference="5" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#;

    #[test]
    fn model_description_lookups() {
        let md = ModelDescription::parse(XML).unwrap();
        assert_eq!(md.model_identifier(), Some("M_id"));
        assert_eq!(md.guid(), "{g}");
        assert_eq!(md.value_reference("p"), Some(5));
        assert_eq!(md.value_reference("q"), None);
        let outputs: Vec<&str> = md.outputs().map(|v| v.name.as_str()).collect();
        assert_eq!(outputs, ["y", "ok"]);
    }

    #[test]
    fn output_reader_splits_reals_and_booleans_by_name() {
        let md = ModelDescription::parse(XML).unwrap();
        let reader = OutputReader::new(&md);
        assert_eq!(reader.real_vrs, [3]);
        assert_eq!(reader.boolean_vrs, [4]);
        let s = Sample {
            time: 1.0,
            reals: vec![2.5],
            booleans: vec![true],
            names: Arc::clone(&reader.names),
        };
        assert_eq!(s.real("y"), Some(2.5));
        assert_eq!(s.boolean("ok"), Some(true));
        assert_eq!(s.real("ok"), None, "a Boolean is not a Real");
        assert_eq!(s.boolean("y"), None);
        assert_eq!(s.real("p"), None, "parameters are not outputs");
    }

    #[test]
    fn logger_collects_into_the_sink() {
        let sink = LogSink::new(false);
        let cb = sink.callbacks();
        let log = cb.logger.unwrap();
        // SAFETY: the environment is the live sink; all strings are NUL-terminated.
        unsafe {
            log(
                cb.component_environment,
                c"inst".as_ptr(),
                3,
                c"logStatusError".as_ptr(),
                c"fmi2DoStep: bad".as_ptr(),
            )
        };
        let r = sink.last().unwrap();
        assert_eq!(r.environment, sink.env_ptr() as usize);
        assert_eq!(
            (r.instance_name.as_str(), r.status, r.category.as_str()),
            ("inst", 3, "logStatusError")
        );
        assert!(sink.contains("bad"));
        sink.clear();
        assert!(sink.messages().is_empty());
    }

    #[test]
    fn status_from_raw_maps_only_the_enum_values() {
        assert_eq!(Status::from_raw(0), Some(Status::Ok));
        assert_eq!(Status::from_raw(4), Some(Status::Fatal));
        assert_eq!(Status::from_raw(6), None);
        assert_eq!(Status::from_raw(-1), None);
    }

    #[test]
    fn every_fmi2_function_name_is_listed_once() {
        let names: Vec<&str> = functions::all().collect();
        assert_eq!(names.len(), 44);
        let unique: std::collections::BTreeSet<&str> = names.iter().copied().collect();
        assert_eq!(unique.len(), 44);
        assert!(names.iter().all(|n| n.starts_with("fmi2")));
    }
}
