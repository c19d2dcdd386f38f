//! A minimal FMI 2.0 co-simulation importer over `libloading`, used by the harness
//! (`tests/fmu_*.rs`) and the examples exactly like an importer uses an FMU: unzip the `.fmu`,
//! read `modelDescription.xml`, `dlopen` `binaries/linux64/<modelIdentifier>.so`, resolve the FMI
//! functions by name, and call them through the C ABI. Value references are looked up by name in
//! the XML, never hard-coded.
//!
//! The logger is declared with the five fixed parameters of `fmi2CallbackLogger` (stable Rust
//! cannot define a C-variadic function); this is sound on x86_64/aarch64 as long as the FMU passes
//! no variadic arguments, which FMI-rules L3 requires of it.
#![allow(dead_code)]

#[path = "../../fmu-build/src/model_description.rs"]
pub mod model_description;

#[path = "../../fmu-build/src/fmi2_functions.rs"]
mod fmi2_functions;
#[allow(unused_imports)] // not every example uses them
pub use fmi2_functions::{COMMON_FUNCTIONS, CS_FUNCTIONS, ME_FUNCTIONS};

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

pub use model_description::ModelDescription;

/// `fmi2Status` values.
pub const FMI2_OK: c_int = 0;
/// `fmi2Warning`.
pub const FMI2_WARNING: c_int = 1;
/// `fmi2Discard`.
pub const FMI2_DISCARD: c_int = 2;
/// `fmi2Error`.
pub const FMI2_ERROR: c_int = 3;
/// `fmi2Fatal`.
pub const FMI2_FATAL: c_int = 4;
/// `fmi2CoSimulation` (fmi2Type).
pub const FMI2_COSIMULATION: c_int = 1;

type Component = *mut c_void;
/// `fmi2CallbackLogger` with its five fixed parameters.
pub type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

/// `fmi2CallbackFunctions` (field order of fmi2FunctionTypes.h).
#[repr(C)]
pub struct CallbackFunctions {
    /// `logger`.
    pub logger: Option<Logger>,
    /// `allocateMemory` (calloc).
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// `freeMemory` (free).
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

/// One message received by the logger callback.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    /// The `componentEnvironment` pointer the FMU passed back.
    pub environment: usize,
    /// `instanceName` as received.
    pub instance_name: String,
    /// `status`.
    pub status: c_int,
    /// `category` (empty if NULL).
    pub category: String,
    /// `message`.
    pub message: String,
}

/// The component environment: where the logger stores messages.
#[derive(Debug, Default)]
pub struct Environment {
    /// Received messages.
    pub records: Mutex<Vec<LogRecord>>,
    /// Print each message to stderr.
    pub echo: bool,
}

fn lossy(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings valid for the duration of the call.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The logger callback (five fixed parameters, see the module docs).
///
/// # Safety
/// `env` must be the `Environment` given at instantiation (or NULL); strings NUL-terminated.
unsafe extern "C" fn logger(
    env: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let record = LogRecord {
        environment: env as usize,
        instance_name: lossy(instance_name),
        status,
        category: lossy(category),
        message: lossy(message),
    };
    if env.is_null() {
        eprintln!("[FMU log, NULL environment] {record:?}");
        return;
    }
    // SAFETY: env points to the Environment that outlives the instance (see Instance).
    let env = unsafe { &*(env as *const Environment) };
    if env.echo {
        eprintln!(
            "[{}] {} {}: {}",
            record.instance_name, record.status, record.category, record.message
        );
    }
    if let Ok(mut records) = env.records.lock() {
        records.push(record);
    }
}

macro_rules! fmi_functions {
    ($($field:ident : $name:literal : $ty:ty;)*) => {
        /// The FMI functions this importer calls, resolved by name.
        pub struct Functions { $(pub $field: $ty,)* }
        impl Functions {
            fn resolve(lib: &libloading::Library) -> Result<Self, String> {
                // SAFETY: the symbol types are those of fmi2FunctionTypes.h.
                unsafe {
                    Ok(Functions {
                        $($field: *lib.get::<$ty>(concat!($name, "\0").as_bytes())
                            .map_err(|e| format!("Symbol {} is missing: {e}", $name))?,)*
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

/// A loaded FMU: the extracted archive, its model description and the loaded binary.
pub struct Fmu {
    /// Where the archive was extracted (removed on drop).
    pub dir: tempfile::TempDir,
    /// The parsed `modelDescription.xml`.
    pub md: ModelDescription,
    /// The raw XML text.
    pub xml: String,
    /// The resolved functions.
    pub f: Functions,
    /// The loaded library (kept alive while `f` is used).
    pub lib: libloading::Library,
}

/// `target/fmu/OmegaCable.fmu` of this workspace (`$CARGO_TARGET_DIR/fmu/…` when that is set).
pub fn default_fmu_path() -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"));
    target.join("fmu").join("OmegaCable.fmu")
}

impl Fmu {
    /// Unzip and load an FMU. Fails with instructions if the archive is missing.
    pub fn load(path: &Path) -> Result<Fmu, String> {
        if !path.exists() {
            return Err(format!(
                "{} not found: run `cargo run --release -p fmu-build` first",
                path.display()
            ));
        }
        let dir = tempfile::tempdir().map_err(|e| format!("tempdir: {e}"))?;
        let file = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut archive = zip::ZipArchive::new(file).map_err(|e| format!("not a ZIP: {e}"))?;
        archive
            .extract(dir.path())
            .map_err(|e| format!("cannot extract {}: {e}", path.display()))?;
        let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
            .map_err(|e| format!("modelDescription.xml: {e}"))?;
        let md = ModelDescription::parse(&xml).map_err(|e| e.to_string())?;
        let id = md
            .co_simulation
            .as_ref()
            .and_then(|cs| cs.get("modelIdentifier"))
            .cloned()
            .ok_or("modelDescription.xml: no CoSimulation/@modelIdentifier")?;
        let so = dir
            .path()
            .join("binaries")
            .join("linux64")
            .join(format!("{id}.so"));
        // SAFETY: loading the FMU runs its initialisers; that is what every importer does.
        let lib = unsafe { libloading::Library::new(&so) }
            .map_err(|e| format!("cannot load {}: {e}", so.display()))?;
        let f = Functions::resolve(&lib)?;
        Ok(Fmu {
            dir,
            md,
            xml,
            f,
            lib,
        })
    }

    /// Drop everything but keep the binary mapped until the process exits (no `dlclose`), as
    /// most importers do. Used under valgrind: the FMU's one-time statics (e.g. a cached GUID)
    /// stay reachable instead of being reported as lost when the library is unmapped, so what
    /// valgrind reports is what instances leak.
    pub fn keep_loaded(self) {
        let Fmu { lib, .. } = self;
        std::mem::forget(lib);
    }

    /// Load `target/fmu/OmegaCable.fmu`.
    pub fn load_default() -> Result<Fmu, String> {
        Fmu::load(&default_fmu_path())
    }

    /// Names of FMI functions (from `names`) that the binary does not export.
    pub fn missing_symbols(&self, names: &[&str]) -> Vec<String> {
        names
            .iter()
            .filter(|n| {
                // SAFETY: only the address is looked up, never called.
                unsafe { self.lib.get::<*const c_void>(format!("{n}\0").as_bytes()) }.is_err()
            })
            .map(|n| n.to_string())
            .collect()
    }

    /// The value reference of a variable by name (panics with the name if absent: test code).
    pub fn vr(&self, name: &str) -> u32 {
        match self.md.variable(name) {
            Some(v) => v.value_reference,
            None => panic!("modelDescription.xml has no variable named {name:?}"),
        }
    }

    /// The resource location URI of the extracted archive.
    pub fn resource_uri(&self) -> String {
        format!("file://{}/resources", self.dir.path().display())
    }

    /// Instantiate a co-simulation instance with logging on.
    pub fn instantiate(&self, name: &str) -> Result<Instance<'_>, String> {
        self.instantiate_with(name, true, false)
    }

    /// Instantiate with explicit `loggingOn` and stderr echo.
    pub fn instantiate_with(
        &self,
        name: &str,
        logging_on: bool,
        echo: bool,
    ) -> Result<Instance<'_>, String> {
        let env = Box::new(Environment {
            records: Mutex::new(Vec::new()),
            echo,
        });
        let callbacks = Box::new(CallbackFunctions {
            logger: Some(logger),
            allocate_memory: Some(calloc),
            free_memory: Some(free),
            step_finished: None,
            component_environment: &*env as *const Environment as *mut c_void,
        });
        let c_name = CString::new(name).map_err(|e| e.to_string())?;
        let guid = CString::new(self.md.root_attr("guid")).map_err(|e| e.to_string())?;
        let uri = CString::new(self.resource_uri()).map_err(|e| e.to_string())?;
        // SAFETY: all strings are NUL-terminated and outlive the call; callbacks and env are
        // boxed and kept alive by the Instance until after fmi2FreeInstance.
        let component = unsafe {
            (self.f.instantiate)(
                c_name.as_ptr(),
                FMI2_COSIMULATION,
                guid.as_ptr(),
                uri.as_ptr(),
                &*callbacks,
                0,
                c_int::from(logging_on),
            )
        };
        if component.is_null() {
            return Err(format!(
                "fmi2Instantiate({name}) returned NULL; log: {:?}",
                env.records.lock().map(|r| r.clone()).unwrap_or_default()
            ));
        }
        Ok(Instance {
            fmu: self,
            component,
            env,
            _callbacks: callbacks,
        })
    }
}

/// An instance; freed on drop.
pub struct Instance<'a> {
    /// The FMU it belongs to.
    pub fmu: &'a Fmu,
    /// The `fmi2Component`.
    pub component: Component,
    /// Where the logger stores messages (the componentEnvironment).
    pub env: Box<Environment>,
    _callbacks: Box<CallbackFunctions>,
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: component came from fmi2Instantiate of this FMU and is freed exactly once.
        unsafe { (self.fmu.f.free_instance)(self.component) };
    }
}

/// A status that is not fmi2OK, with the messages logged meanwhile.
pub type FmiResult<T> = Result<T, String>;

impl<'a> Instance<'a> {
    /// The componentEnvironment pointer given at instantiation.
    pub fn env_ptr(&self) -> usize {
        &*self.env as *const Environment as usize
    }

    /// Messages received so far.
    pub fn log(&self) -> Vec<LogRecord> {
        self.env
            .records
            .lock()
            .map(|r| r.clone())
            .unwrap_or_default()
    }

    fn check(&self, what: &str, status: c_int) -> FmiResult<c_int> {
        if status == FMI2_OK || status == FMI2_WARNING {
            Ok(status)
        } else {
            let log = self.log();
            let last: Vec<&str> = log
                .iter()
                .rev()
                .take(3)
                .map(|r| r.message.as_str())
                .collect();
            Err(format!(
                "{what} returned status {status}; last log messages: {last:?}"
            ))
        }
    }

    /// `fmi2SetupExperiment(tol undefined, start, stop defined)`.
    pub fn setup_experiment(&self, start: f64, stop: Option<f64>) -> FmiResult<c_int> {
        // SAFETY: valid component.
        let s = unsafe {
            (self.fmu.f.setup_experiment)(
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
    pub fn enter_initialization_mode(&self) -> FmiResult<c_int> {
        // SAFETY: valid component.
        let s = unsafe { (self.fmu.f.enter_initialization_mode)(self.component) };
        self.check("fmi2EnterInitializationMode", s)
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&self) -> FmiResult<c_int> {
        // SAFETY: valid component.
        let s = unsafe { (self.fmu.f.exit_initialization_mode)(self.component) };
        self.check("fmi2ExitInitializationMode", s)
    }

    /// Setup, enter and exit initialisation (the usual importer sequence).
    pub fn initialize(&self, start: f64, stop: Option<f64>) -> FmiResult<()> {
        self.setup_experiment(start, stop)?;
        self.enter_initialization_mode()?;
        self.exit_initialization_mode()?;
        Ok(())
    }

    /// `fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)`; returns the raw status.
    pub fn do_step_raw(&self, t: f64, h: f64) -> c_int {
        // SAFETY: valid component.
        unsafe { (self.fmu.f.do_step)(self.component, t, h, 1) }
    }

    /// `fmi2DoStep`, OK or Warning accepted.
    pub fn do_step(&self, t: f64, h: f64) -> FmiResult<c_int> {
        let s = self.do_step_raw(t, h);
        self.check("fmi2DoStep", s)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&self) -> FmiResult<c_int> {
        // SAFETY: valid component.
        let s = unsafe { (self.fmu.f.terminate)(self.component) };
        self.check("fmi2Terminate", s)
    }

    /// `fmi2Reset`.
    pub fn reset(&self) -> FmiResult<c_int> {
        // SAFETY: valid component.
        let s = unsafe { (self.fmu.f.reset)(self.component) };
        self.check("fmi2Reset", s)
    }

    /// `fmi2GetReal` for the given VRs.
    pub fn get_reals(&self, vrs: &[u32]) -> FmiResult<Vec<f64>> {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: both arrays have vrs.len() elements.
        let s = unsafe {
            (self.fmu.f.get_real)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        self.check("fmi2GetReal", s)?;
        Ok(out)
    }

    /// `fmi2GetReal` of one variable by name.
    pub fn real(&self, name: &str) -> FmiResult<f64> {
        Ok(self.get_reals(&[self.fmu.vr(name)])?[0])
    }

    /// `fmi2GetBoolean` of one variable by name.
    pub fn boolean(&self, name: &str) -> FmiResult<bool> {
        let vr = [self.fmu.vr(name)];
        let mut out: c_int = -1;
        // SAFETY: one element each.
        let s = unsafe { (self.fmu.f.get_boolean)(self.component, vr.as_ptr(), 1, &mut out) };
        self.check("fmi2GetBoolean", s)?;
        Ok(out != 0)
    }

    /// `fmi2GetInteger` of one variable by name.
    pub fn integer(&self, name: &str) -> FmiResult<i32> {
        let vr = [self.fmu.vr(name)];
        let mut out: c_int = -1;
        // SAFETY: one element each.
        let s = unsafe { (self.fmu.f.get_integer)(self.component, vr.as_ptr(), 1, &mut out) };
        self.check("fmi2GetInteger", s)?;
        Ok(out)
    }

    /// `fmi2SetReal` of variables by name.
    pub fn set_reals(&self, names: &[&str], values: &[f64]) -> FmiResult<c_int> {
        let vrs: Vec<u32> = names.iter().map(|n| self.fmu.vr(n)).collect();
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both arrays have vrs.len() elements.
        let s = unsafe {
            (self.fmu.f.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.check("fmi2SetReal", s)
    }

    /// `fmi2SetInteger` of one variable by name.
    pub fn set_integer(&self, name: &str, value: i32) -> FmiResult<c_int> {
        let vr = [self.fmu.vr(name)];
        // SAFETY: one element each.
        let s = unsafe { (self.fmu.f.set_integer)(self.component, vr.as_ptr(), 1, &value) };
        self.check("fmi2SetInteger", s)
    }

    /// `fmi2GetFMUstate` into a new state.
    pub fn get_state(&self) -> FmiResult<*mut c_void> {
        let mut state: *mut c_void = std::ptr::null_mut();
        // SAFETY: state is a valid out pointer (NULL → the FMU allocates).
        let s = unsafe { (self.fmu.f.get_fmu_state)(self.component, &mut state) };
        self.check("fmi2GetFMUstate", s)?;
        Ok(state)
    }

    /// `fmi2SetFMUstate`.
    pub fn set_state(&self, state: *mut c_void) -> FmiResult<c_int> {
        // SAFETY: state came from this FMU.
        let s = unsafe { (self.fmu.f.set_fmu_state)(self.component, state) };
        self.check("fmi2SetFMUstate", s)
    }

    /// `fmi2FreeFMUstate`.
    pub fn free_state(&self, mut state: *mut c_void) -> FmiResult<c_int> {
        // SAFETY: state came from this FMU and is freed once.
        let s = unsafe { (self.fmu.f.free_fmu_state)(self.component, &mut state) };
        self.check("fmi2FreeFMUstate", s)
    }

    /// Size query + `fmi2SerializeFMUstate`.
    pub fn serialize(&self, state: *mut c_void) -> FmiResult<Vec<u8>> {
        let mut size = 0usize;
        // SAFETY: valid out pointer.
        let s = unsafe { (self.fmu.f.serialized_fmu_state_size)(self.component, state, &mut size) };
        self.check("fmi2SerializedFMUstateSize", s)?;
        let mut bytes = vec![0u8; size];
        // SAFETY: the buffer has `size` bytes.
        let s = unsafe {
            (self.fmu.f.serialize_fmu_state)(self.component, state, bytes.as_mut_ptr().cast(), size)
        };
        self.check("fmi2SerializeFMUstate", s)?;
        Ok(bytes)
    }

    /// `fmi2DeSerializeFMUstate` into a new state.
    pub fn deserialize(&self, bytes: &[u8]) -> FmiResult<*mut c_void> {
        let mut state: *mut c_void = std::ptr::null_mut();
        // SAFETY: the buffer has bytes.len() bytes; state is a valid out pointer.
        let s = unsafe {
            (self.fmu.f.deserialize_fmu_state)(
                self.component,
                bytes.as_ptr().cast(),
                bytes.len(),
                &mut state,
            )
        };
        self.check("fmi2DeSerializeFMUstate", s)?;
        Ok(state)
    }
}

/// Names of the outputs the examples and tests read each step, in a fixed order.
pub fn output_names() -> Vec<String> {
    let mut names = Vec::new();
    for body in ["concentrator", "pv"] {
        for angle in ["alpha", "beta", "gamma"] {
            for suffix in ["", "Rate", "Acc"] {
                names.push(format!("{body}.{angle}{suffix}"));
            }
        }
    }
    for j in 1..=8 {
        names.push(format!("cable[{j}].length"));
        names.push(format!("cable[{j}].lengthRate"));
        names.push(format!("cable[{j}].tension"));
        names.push(format!("cable[{j}].unstretchedLength"));
    }
    for i in 1..=3 {
        names.push(format!("wrench.force[{i}]"));
    }
    for i in 1..=3 {
        names.push(format!("wrench.torque[{i}]"));
    }
    for n in [
        "tensionResidual",
        "maxTensionStep",
        "maxTensionSecondDifference",
        "reservedCableLength",
    ] {
        names.push(n.to_string());
    }
    for prefix in ["", "min"] {
        let name = |base: &str| {
            if prefix.is_empty() {
                base.to_string()
            } else {
                format!("{prefix}{}{}", base[..1].to_ascii_uppercase(), &base[1..])
            }
        };
        names.push(name("capacityMargin"));
        names.push(name("solarPressureMargin"));
        for base in ["axisMarginPositive", "axisMarginNegative"] {
            for i in 1..=3 {
                names.push(format!("{}[{i}]", name(base)));
            }
        }
    }
    names
}

/// The outputs at one communication point (SI units), as read through fmi2GetReal/GetBoolean.
#[derive(Debug, Clone, PartialEq)]
pub struct Outputs {
    /// Time (s).
    pub time: f64,
    /// Real outputs in the order of [`output_names`].
    pub reals: Vec<f64>,
    /// `tensionFeasible`.
    pub feasible: bool,
    /// `tensionContinuous`.
    pub continuous: bool,
}

impl Outputs {
    /// A real output by name (index in [`output_names`]).
    pub fn get(&self, name: &str) -> f64 {
        match output_names().iter().position(|n| n == name) {
            Some(i) => self.reals[i],
            None => panic!("{name:?} is not in output_names()"),
        }
    }
    /// Tension of cable j (1-based).
    pub fn tension(&self, j: usize) -> f64 {
        self.reals[18 + 4 * (j - 1) + 2]
    }
    /// Length of cable j (1-based).
    pub fn length(&self, j: usize) -> f64 {
        self.reals[18 + 4 * (j - 1)]
    }
    /// Length rate of cable j (1-based).
    pub fn length_rate(&self, j: usize) -> f64 {
        self.reals[18 + 4 * (j - 1) + 1]
    }
}

/// Reads all outputs of [`output_names`] at once.
pub struct OutputReader {
    vrs: Vec<u32>,
}

impl OutputReader {
    /// Look the VRs up by name.
    pub fn new(fmu: &Fmu) -> Self {
        OutputReader {
            vrs: output_names().iter().map(|n| fmu.vr(n)).collect(),
        }
    }
    /// Read the outputs at time `time`.
    pub fn read(&self, inst: &Instance<'_>, time: f64) -> FmiResult<Outputs> {
        Ok(Outputs {
            time,
            reals: inst.get_reals(&self.vrs)?,
            feasible: inst.boolean("tensionFeasible")?,
            continuous: inst.boolean("tensionContinuous")?,
        })
    }
}

/// Run `[t0, t0 + n h]` with fixed steps from a fresh, initialised instance; outputs at every
/// communication point including t0.
pub fn run_fixed(
    inst: &Instance<'_>,
    reader: &OutputReader,
    t0: f64,
    h: f64,
    n: usize,
) -> FmiResult<Vec<Outputs>> {
    let mut out = Vec::with_capacity(n + 1);
    out.push(reader.read(inst, t0)?);
    for k in 0..n {
        let t = t0 + k as f64 * h;
        inst.do_step(t, h)?;
        out.push(reader.read(inst, t0 + (k + 1) as f64 * h)?);
    }
    Ok(out)
}
