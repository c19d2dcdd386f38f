//! FMI 3.0 co-simulation: [`Fmu3::load`] unzips an archive, reads its FMI 3.0
//! `modelDescription.xml` ([`ModelDescription3`]: root, `CoSimulation`, variables with their
//! `<Dimension>`), `dlopen`s `binaries/<x86_64-linux|…>/<modelIdentifier>.<ext>` and resolves the
//! `fmi3*` functions this importer calls ([`Functions3`]); [`Instance3`] wraps the calls
//! (`fmi3InstantiateCoSimulation` with this crate's `logMessage` → [`LogSink`], initialization,
//! `fmi3DoStep`, `fmi3Get/SetFloat64/Int32/Boolean` by name with array sizes from the XML, FMU
//! state and serialization). Knows only the standard.

use std::ffi::{CString, c_char, c_int, c_void};
use std::path::{Path, PathBuf};

use crate::log::logger3;
use crate::{Error, LogRecord, LogSink, Result, Status};

mod model_description;

pub use model_description::{ModelDescription3, Variable3};

/// The FMI 3.0 platform directory of this host (`x86_64-linux`, `aarch64-darwin`, …).
pub fn platform3() -> String {
    let arch = std::env::consts::ARCH;
    let os = match std::env::consts::OS {
        "macos" => "darwin",
        os => os,
    };
    format!("{arch}-{os}")
}

type I = *mut c_void;
type B = u8;

/// `fmi3LogMessageCallback`.
pub type LogMessageFn3 = unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char);

macro_rules! fmi3_functions {
    ($($field:ident : $name:literal : $ty:ty;)*) => {
        /// The FMI 3.0 functions this importer calls (`fmi3FunctionTypes.h`; statuses as C `int`).
        #[derive(Debug, Clone, Copy)]
        pub struct Functions3 { $(#[doc = $name] pub $field: $ty,)* }
        impl Functions3 {
            fn resolve(lib: &libloading::Library) -> Result<Self> {
                // SAFETY: the symbol types are those of fmi3FunctionTypes.h.
                unsafe {
                    Ok(Functions3 {
                        $($field: *lib.get::<$ty>(concat!($name, "\0").as_bytes())
                            .map_err(|e| Error::new(format!("Symbol {} is missing: {e}", $name)))?,)*
                    })
                }
            }
        }
    };
}

fmi3_functions! {
    get_version: "fmi3GetVersion": unsafe extern "C" fn() -> *const c_char;
    instantiate_co_simulation: "fmi3InstantiateCoSimulation": unsafe extern "C" fn(*const c_char, *const c_char, *const c_char, B, B, B, B, *const u32, usize, *mut c_void, Option<LogMessageFn3>, *mut c_void) -> I;
    free_instance: "fmi3FreeInstance": unsafe extern "C" fn(I);
    enter_initialization_mode: "fmi3EnterInitializationMode": unsafe extern "C" fn(I, B, f64, f64, B, f64) -> c_int;
    exit_initialization_mode: "fmi3ExitInitializationMode": unsafe extern "C" fn(I) -> c_int;
    terminate: "fmi3Terminate": unsafe extern "C" fn(I) -> c_int;
    reset: "fmi3Reset": unsafe extern "C" fn(I) -> c_int;
    get_float64: "fmi3GetFloat64": unsafe extern "C" fn(I, *const u32, usize, *mut f64, usize) -> c_int;
    set_float64: "fmi3SetFloat64": unsafe extern "C" fn(I, *const u32, usize, *const f64, usize) -> c_int;
    get_int32: "fmi3GetInt32": unsafe extern "C" fn(I, *const u32, usize, *mut i32, usize) -> c_int;
    set_int32: "fmi3SetInt32": unsafe extern "C" fn(I, *const u32, usize, *const i32, usize) -> c_int;
    get_int64: "fmi3GetInt64": unsafe extern "C" fn(I, *const u32, usize, *mut i64, usize) -> c_int;
    set_int64: "fmi3SetInt64": unsafe extern "C" fn(I, *const u32, usize, *const i64, usize) -> c_int;
    get_boolean: "fmi3GetBoolean": unsafe extern "C" fn(I, *const u32, usize, *mut B, usize) -> c_int;
    set_boolean: "fmi3SetBoolean": unsafe extern "C" fn(I, *const u32, usize, *const B, usize) -> c_int;
    get_fmu_state: "fmi3GetFMUState": unsafe extern "C" fn(I, *mut *mut c_void) -> c_int;
    set_fmu_state: "fmi3SetFMUState": unsafe extern "C" fn(I, *mut c_void) -> c_int;
    free_fmu_state: "fmi3FreeFMUState": unsafe extern "C" fn(I, *mut *mut c_void) -> c_int;
    serialized_fmu_state_size: "fmi3SerializedFMUStateSize": unsafe extern "C" fn(I, *mut c_void, *mut usize) -> c_int;
    serialize_fmu_state: "fmi3SerializeFMUState": unsafe extern "C" fn(I, *mut c_void, *mut u8, usize) -> c_int;
    deserialize_fmu_state: "fmi3DeserializeFMUState": unsafe extern "C" fn(I, *const u8, usize, *mut *mut c_void) -> c_int;
    do_step: "fmi3DoStep": unsafe extern "C" fn(I, f64, f64, B, *mut B, *mut B, *mut B, *mut f64) -> c_int;
}

/// A loaded FMI 3.0 binary.
pub struct Binary3 {
    pub f: Functions3,
    lib: libloading::Library,
}

impl Binary3 {
    /// `dlopen` and resolve the FMI 3.0 functions this importer calls.
    pub fn load(path: &Path) -> Result<Binary3> {
        let lib = crate::binary::open_library(path)?;
        let f = Functions3::resolve(&lib)?;
        Ok(Binary3 { f, lib })
    }

    /// The names in `names` that the binary does not export.
    pub fn missing_symbols<'n>(&self, names: impl IntoIterator<Item = &'n str>) -> Vec<String> {
        crate::binary::missing_symbols(&self.lib, names)
    }

    /// `fmi3InstantiateCoSimulation` (no event mode, no early return, no intermediate
    /// variables) with a fresh [`LogSink`] as `instanceEnvironment`; NULL → `Err` with the log.
    pub fn instantiate(
        &self,
        name: &str,
        token: &str,
        resource_path: &str,
        logging_on: bool,
    ) -> Result<Instance3<'_>> {
        let sink = Box::new(LogSink::new(false));
        let cstr = |s: &str| CString::new(s).map_err(|e| Error::new(format!("{s:?}: {e}")));
        let (c_name, c_token, c_path) = (cstr(name)?, cstr(token)?, cstr(resource_path)?);
        // SAFETY: all strings are NUL-terminated and outlive the call; the sink is boxed and
        // kept alive by the Instance3 until after fmi3FreeInstance.
        let instance = unsafe {
            (self.f.instantiate_co_simulation)(
                c_name.as_ptr(),
                c_token.as_ptr(),
                c_path.as_ptr(),
                0,
                B::from(logging_on),
                0,
                0,
                std::ptr::null(),
                0,
                sink.env_ptr(),
                Some(logger3),
                std::ptr::null_mut(),
            )
        };
        if instance.is_null() {
            return Err(Error::new(format!(
                "fmi3InstantiateCoSimulation({name}) returned NULL; log: {:?}",
                sink.messages()
            )));
        }
        Ok(Instance3 {
            f: &self.f,
            md: None,
            instance,
            sink,
        })
    }

    /// Keep the library mapped until the process exits (see [`crate::Binary::keep_loaded`]).
    pub fn keep_loaded(self) {
        std::mem::forget(self.lib);
    }
}

/// An extracted FMI 3.0 archive.
pub struct Fmu3 {
    pub dir: tempfile::TempDir,
    pub md: ModelDescription3,
    pub xml: String,
    pub binary: Binary3,
}

/// Where `fmu-build` writes the FMI 3.0 archive of `model_identifier`:
/// `<target>/fmu/fmi3/<model_identifier>.fmu`.
pub fn packaged_fmu3(model_identifier: &str) -> PathBuf {
    let fmi2 = crate::packaged_fmu(model_identifier);
    let dir = fmi2.parent().map(Path::to_path_buf).unwrap_or_default();
    dir.join("fmi3").join(format!("{model_identifier}.fmu"))
}

impl Fmu3 {
    /// Unzip `path`, read its FMI 3.0 `modelDescription.xml` and load the co-simulation binary.
    pub fn load(path: &Path) -> Result<Fmu3> {
        let (dir, xml) = crate::fmu::unpack(path)?;
        let md = ModelDescription3::parse(&xml)?;
        let so = crate::fmu::binary_path(dir.path(), md.model_identifier(), &platform3())?;
        let binary = Binary3::load(&so)?;
        Ok(Fmu3 {
            dir,
            md,
            xml,
            binary,
        })
    }

    /// Instantiate (co-simulation) with the XML's token.
    pub fn instantiate(&self, name: &str, logging_on: bool) -> Result<Instance3<'_>> {
        let path = format!("{}/resources/", self.dir.path().display());
        let mut inst = self
            .binary
            .instantiate(name, self.md.token(), &path, logging_on)?;
        inst.md = Some(&self.md);
        Ok(inst)
    }
}

/// An `fmi3FMUState` of an instance (release with [`Instance3::free_state`]).
#[derive(Debug)]
pub struct FmuState3(*mut c_void);

/// What `fmi3DoStep` returned besides its status.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepResult {
    pub status: Status,
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

/// An FMI 3.0 instance; `fmi3FreeInstance` on drop.
pub struct Instance3<'a> {
    pub f: &'a Functions3,
    md: Option<&'a ModelDescription3>,
    /// The `fmi3Instance`.
    pub instance: *mut c_void,
    /// Where `logMessage` stores messages (the `instanceEnvironment`).
    pub sink: Box<LogSink>,
}

impl Drop for Instance3<'_> {
    fn drop(&mut self) {
        // SAFETY: from fmi3InstantiateCoSimulation of this binary, freed exactly once.
        unsafe { (self.f.free_instance)(self.instance) };
    }
}

impl Instance3<'_> {
    /// Messages received so far.
    pub fn log(&self) -> Vec<LogRecord> {
        self.sink.records()
    }

    /// `Ok(status)` for OK/Warning, else an [`Error`] with the last log messages.
    pub fn check(&self, what: &str, raw: c_int) -> Result<Status> {
        crate::states::check(&self.sink, what, raw)
    }

    /// The value reference and element count of a variable by name.
    pub fn var(&self, name: &str) -> Result<(u32, usize)> {
        let md = self.md.ok_or_else(|| {
            Error::new(format!("no modelDescription.xml: cannot look up {name:?}"))
        })?;
        md.variable(name)
            .map(|v| (v.value_reference, v.len))
            .ok_or_else(|| {
                Error::new(format!(
                    "modelDescription.xml has no variable named {name:?}"
                ))
            })
    }

    /// `fmi3EnterInitializationMode` (tolerance undefined) + `fmi3ExitInitializationMode`.
    pub fn initialize(&self, start: f64, stop: Option<f64>) -> Result<Status> {
        // SAFETY: a live instance of this binary.
        let s = unsafe {
            (self.f.enter_initialization_mode)(
                self.instance,
                0,
                0.0,
                start,
                B::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi3EnterInitializationMode", s)?;
        // SAFETY: as above.
        let s = unsafe { (self.f.exit_initialization_mode)(self.instance) };
        self.check("fmi3ExitInitializationMode", s)
    }

    /// `fmi3DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)`.
    pub fn do_step_raw(&self, t: f64, h: f64) -> (c_int, StepResult) {
        let (mut event, mut terminate, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        // SAFETY: a live instance; all out pointers are valid.
        let s = unsafe {
            (self.f.do_step)(
                self.instance,
                t,
                h,
                1,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        let r = StepResult {
            status: Status::from_raw(s).unwrap_or(Status::Fatal),
            event_handling_needed: event != 0,
            terminate_simulation: terminate != 0,
            early_return: early != 0,
            last_successful_time: last,
        };
        (s, r)
    }

    /// `fmi3DoStep`; OK or Warning accepted.
    pub fn do_step(&self, t: f64, h: f64) -> Result<StepResult> {
        let (s, r) = self.do_step_raw(t, h);
        self.check("fmi3DoStep", s)?;
        Ok(r)
    }

    /// `fmi3Terminate`.
    pub fn terminate(&self) -> Result<Status> {
        // SAFETY: a live instance.
        let s = unsafe { (self.f.terminate)(self.instance) };
        self.check("fmi3Terminate", s)
    }

    /// `fmi3Reset`.
    pub fn reset(&self) -> Result<Status> {
        // SAFETY: a live instance.
        let s = unsafe { (self.f.reset)(self.instance) };
        self.check("fmi3Reset", s)
    }

    /// `fmi3GetFloat64` of value references with `n_values` values in total.
    pub fn get_float64_vr(&self, vrs: &[u32], n_values: usize) -> Result<Vec<f64>> {
        let mut out = vec![f64::NAN; n_values];
        // SAFETY: arrays of the given lengths.
        let s = unsafe {
            (self.f.get_float64)(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                out.as_mut_ptr(),
                n_values,
            )
        };
        self.check("fmi3GetFloat64", s)?;
        Ok(out)
    }

    /// `fmi3GetFloat64` into a buffer (no allocation; the bench's path).
    pub fn get_float64_into(&self, vrs: &[u32], out: &mut [f64]) -> Result<Status> {
        // SAFETY: arrays of the given lengths.
        let s = unsafe {
            (self.f.get_float64)(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        };
        self.check("fmi3GetFloat64", s)
    }

    /// `fmi3GetFloat64` of one variable (all its elements) by name.
    pub fn get_float64(&self, name: &str) -> Result<Vec<f64>> {
        let (vr, n) = self.var(name)?;
        self.get_float64_vr(&[vr], n)
    }

    /// `fmi3SetFloat64` of value references with all their values.
    pub fn set_float64_vr(&self, vrs: &[u32], values: &[f64]) -> Result<Status> {
        // SAFETY: arrays of the given lengths.
        let s = unsafe {
            (self.f.set_float64)(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        };
        self.check("fmi3SetFloat64", s)
    }

    /// `fmi3SetFloat64` of one variable by name.
    pub fn set_float64(&self, name: &str, values: &[f64]) -> Result<Status> {
        let (vr, _) = self.var(name)?;
        self.set_float64_vr(&[vr], values)
    }

    /// `fmi3GetInt32` of one variable by name.
    pub fn get_int32(&self, name: &str) -> Result<Vec<i32>> {
        let (vr, n) = self.var(name)?;
        let mut out = vec![0; n];
        // SAFETY: arrays of the given lengths.
        let s = unsafe { (self.f.get_int32)(self.instance, &vr, 1, out.as_mut_ptr(), n) };
        self.check("fmi3GetInt32", s)?;
        Ok(out)
    }

    /// `fmi3SetInt32` of one variable by name.
    pub fn set_int32(&self, name: &str, values: &[i32]) -> Result<Status> {
        let (vr, _) = self.var(name)?;
        // SAFETY: arrays of the given lengths.
        let s = unsafe { (self.f.set_int32)(self.instance, &vr, 1, values.as_ptr(), values.len()) };
        self.check("fmi3SetInt32", s)
    }

    /// `fmi3GetInt64` of one variable by name (also an `Enumeration`).
    pub fn get_int64(&self, name: &str) -> Result<Vec<i64>> {
        let (vr, n) = self.var(name)?;
        let mut out = vec![0; n];
        // SAFETY: arrays of the given lengths.
        let s = unsafe { (self.f.get_int64)(self.instance, &vr, 1, out.as_mut_ptr(), n) };
        self.check("fmi3GetInt64", s)?;
        Ok(out)
    }

    /// `fmi3SetInt64` of one variable by name (also an `Enumeration`).
    pub fn set_int64(&self, name: &str, values: &[i64]) -> Result<Status> {
        let (vr, _) = self.var(name)?;
        // SAFETY: arrays of the given lengths.
        let s = unsafe { (self.f.set_int64)(self.instance, &vr, 1, values.as_ptr(), values.len()) };
        self.check("fmi3SetInt64", s)
    }

    /// `fmi3GetBoolean` of one variable by name.
    pub fn get_boolean(&self, name: &str) -> Result<Vec<bool>> {
        let (vr, n) = self.var(name)?;
        let mut out = vec![0u8; n];
        // SAFETY: arrays of the given lengths.
        let s = unsafe { (self.f.get_boolean)(self.instance, &vr, 1, out.as_mut_ptr(), n) };
        self.check("fmi3GetBoolean", s)?;
        Ok(out.into_iter().map(|b| b != 0).collect())
    }

    /// `fmi3SetBoolean` of one variable by name.
    pub fn set_boolean(&self, name: &str, values: &[bool]) -> Result<Status> {
        let (vr, _) = self.var(name)?;
        let v: Vec<u8> = values.iter().map(|&b| u8::from(b)).collect();
        // SAFETY: arrays of the given lengths.
        let s = unsafe { (self.f.set_boolean)(self.instance, &vr, 1, v.as_ptr(), v.len()) };
        self.check("fmi3SetBoolean", s)
    }

    /// `fmi3GetFMUState` into a new state.
    pub fn get_state(&self) -> Result<FmuState3> {
        // SAFETY: a valid out pointer (NULL → the FMU allocates).
        crate::states::get(&self.sink, "fmi3GetFMUState", |out| unsafe {
            (self.f.get_fmu_state)(self.instance, out)
        })
        .map(FmuState3)
    }

    /// `fmi3SetFMUState`.
    pub fn set_state(&self, state: &FmuState3) -> Result<Status> {
        // SAFETY: a live state of this binary.
        let s = unsafe { (self.f.set_fmu_state)(self.instance, state.0) };
        self.check("fmi3SetFMUState", s)
    }

    /// `fmi3FreeFMUState`.
    pub fn free_state(&self, state: FmuState3) -> Result<Status> {
        let mut p = state.0;
        // SAFETY: a live state, freed exactly once (consumed).
        let s = unsafe { (self.f.free_fmu_state)(self.instance, &mut p) };
        self.check("fmi3FreeFMUState", s)
    }

    /// `fmi3SerializedFMUStateSize` + `fmi3SerializeFMUState`.
    pub fn serialize(&self, state: &FmuState3) -> Result<Vec<u8>> {
        crate::states::serialize(
            &self.sink,
            ("fmi3SerializedFMUStateSize", "fmi3SerializeFMUState"),
            // SAFETY: a live state of this binary; a valid out pointer.
            |n| unsafe { (self.f.serialized_fmu_state_size)(self.instance, state.0, n) },
            // SAFETY: as above; the buffer has its length.
            |b| unsafe {
                (self.f.serialize_fmu_state)(self.instance, state.0, b.as_mut_ptr(), b.len())
            },
        )
    }

    /// `fmi3DeserializeFMUState` into a new state.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<FmuState3> {
        // SAFETY: a buffer of bytes.len() bytes; a valid out pointer.
        crate::states::get(&self.sink, "fmi3DeserializeFMUState", |out| unsafe {
            (self.f.deserialize_fmu_state)(self.instance, bytes.as_ptr(), bytes.len(), out)
        })
        .map(FmuState3)
    }
}
