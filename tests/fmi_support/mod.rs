//! Shared helpers of the `fmi_*` tests: a capturing logger and a thin wrapper that calls the
//! exported `extern "C"` functions of the rlib directly (the packaged-.fmu libloading harness
//! is the package helper's).
#![allow(dead_code)]

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::sync::Mutex;

use omega_cable::fmi::abi::*;
use omega_cable::fmi::model_description::guid;
use omega_cable::fmi::variables::by_name;

/// One logger call.
#[derive(Debug, Clone)]
pub struct LogRecord {
    pub environment: *mut c_void,
    pub instance_name_ptr: *const c_char,
    pub instance_name: String,
    pub status: c_int,
    pub category: String,
    pub message: String,
}

unsafe impl Send for LogRecord {}

/// Where the logger writes (the componentEnvironment points here).
#[derive(Debug, Default)]
pub struct LogSink {
    pub records: Mutex<Vec<LogRecord>>,
}

impl LogSink {
    pub fn messages(&self) -> Vec<String> {
        self.records
            .lock()
            .unwrap()
            .iter()
            .map(|r| r.message.clone())
            .collect()
    }
    pub fn last(&self) -> Option<LogRecord> {
        self.records.lock().unwrap().last().cloned()
    }
    pub fn clear(&self) {
        self.records.lock().unwrap().clear();
    }
    pub fn contains(&self, needle: &str) -> bool {
        self.messages().iter().any(|m| m.contains(needle))
    }
}

pub unsafe extern "C" fn capture_logger(
    env: *mut c_void,
    name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let sink = unsafe { &*(env as *const LogSink) };
    let s = |p: *const c_char| {
        if p.is_null() {
            "<NULL>".to_string()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    sink.records.lock().unwrap().push(LogRecord {
        environment: env,
        instance_name_ptr: name,
        instance_name: s(name),
        status,
        category: s(category),
        message: s(message),
    });
}

pub fn callbacks(sink: &LogSink) -> CallbackFunctions {
    CallbackFunctions {
        logger: Some(capture_logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: sink as *const LogSink as *mut c_void,
    }
}

pub fn vr(name: &str) -> u32 {
    by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// An instance with its own log sink; freed on drop.
pub struct Fmu {
    pub c: Fmi2Component,
    pub sink: Box<LogSink>,
}

unsafe impl Send for Fmu {}

impl Fmu {
    pub fn new(name: &str) -> Fmu {
        Self::try_new(name, false).expect("fmi2Instantiate returned NULL")
    }

    pub fn try_new(name: &str, logging_on: bool) -> Option<Fmu> {
        let sink = Box::new(LogSink::default());
        let cb = callbacks(&sink);
        let name = CString::new(name).unwrap();
        let g = CString::new(guid()).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                g.as_ptr(),
                c"file:///tmp/resources".as_ptr(),
                &cb,
                0,
                c_int::from(logging_on),
            )
        };
        (!c.is_null()).then_some(Fmu { c, sink })
    }

    /// Instantiated → initialization mode → stepComplete at t = 0 with default parameters.
    pub fn initialized(name: &str) -> Fmu {
        let f = Fmu::new(name);
        assert_eq!(f.setup(0.0, None), FMI2_OK);
        assert_eq!(f.enter_init(), FMI2_OK);
        assert_eq!(f.exit_init(), FMI2_OK, "{:?}", f.sink.messages());
        f
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> c_int {
        unsafe {
            fmi2SetupExperiment(
                self.c,
                0,
                0.0,
                start,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn enter_init(&self) -> c_int {
        unsafe { fmi2EnterInitializationMode(self.c) }
    }
    pub fn exit_init(&self) -> c_int {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    pub fn do_step(&self, t: f64, h: f64) -> c_int {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }
    pub fn terminate(&self) -> c_int {
        unsafe { fmi2Terminate(self.c) }
    }
    pub fn reset(&self) -> c_int {
        unsafe { fmi2Reset(self.c) }
    }
    pub fn get_reals(&self, vrs: &[u32]) -> (c_int, Vec<f64>) {
        let mut v = vec![f64::NAN; vrs.len()];
        let s = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn get_real(&self, name: &str) -> f64 {
        let (s, v) = self.get_reals(&[vr(name)]);
        assert_eq!(
            s,
            FMI2_OK,
            "fmi2GetReal({name}): {:?}",
            self.sink.messages()
        );
        v[0]
    }
    pub fn set_real(&self, name: &str, x: f64) -> c_int {
        let r = vr(name);
        unsafe { fmi2SetReal(self.c, &r, 1, &x) }
    }
    pub fn set_integer(&self, name: &str, x: c_int) -> c_int {
        let r = vr(name);
        unsafe { fmi2SetInteger(self.c, &r, 1, &x) }
    }
    pub fn set_boolean(&self, name: &str, x: bool) -> c_int {
        let r = vr(name);
        let x = c_int::from(x);
        unsafe { fmi2SetBoolean(self.c, &r, 1, &x) }
    }
    pub fn get_boolean(&self, name: &str) -> bool {
        let r = vr(name);
        let mut x: c_int = -1;
        let s = unsafe { fmi2GetBoolean(self.c, &r, 1, &mut x) };
        assert_eq!(s, FMI2_OK, "{:?}", self.sink.messages());
        x != 0
    }
    /// Every Real variable, in table order (bit patterns).
    pub fn all_reals(&self) -> Vec<u64> {
        let vrs: Vec<u32> = omega_cable::fmi::variables::variables()
            .iter()
            .filter(|v| v.var_type == omega_cable::fmi::variables::VarType::Real)
            .map(|v| v.vr)
            .collect();
        let (s, v) = self.get_reals(&vrs);
        assert!(s == FMI2_OK, "{:?}", self.sink.messages());
        v.into_iter().map(f64::to_bits).collect()
    }
    pub fn state(&self) -> omega_cable::fmi::state::State {
        unsafe { omega_cable::fmi::abi::testing::state(self.c) }.expect("live instance")
    }
    pub fn serialize(&self) -> Vec<u8> {
        unsafe {
            let mut st: Fmi2FmuState = std::ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(self.c, &mut st), FMI2_OK);
            let mut size = 0usize;
            assert_eq!(fmi2SerializedFMUstateSize(self.c, st, &mut size), FMI2_OK);
            let mut buf = vec![0u8; size];
            assert_eq!(
                fmi2SerializeFMUstate(self.c, st, buf.as_mut_ptr(), size),
                FMI2_OK
            );
            assert_eq!(fmi2FreeFMUstate(self.c, &mut st), FMI2_OK);
            assert!(st.is_null());
            buf
        }
    }
    /// Deserialize into a state and set it; returns the first non-OK status.
    pub fn restore(&self, bytes: &[u8]) -> c_int {
        unsafe {
            let mut st: Fmi2FmuState = std::ptr::null_mut();
            let s = fmi2DeSerializeFMUstate(self.c, bytes.as_ptr(), bytes.len(), &mut st);
            if s != FMI2_OK {
                assert!(st.is_null());
                return s;
            }
            let s = fmi2SetFMUstate(self.c, st);
            assert_eq!(fmi2FreeFMUstate(self.c, &mut st), FMI2_OK);
            s
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// Step a day in `n` steps of 86400/n s, returning the bit patterns of every Real at each
/// communication point.
pub fn run(f: &Fmu, n: usize) -> Vec<Vec<u64>> {
    let h = 86400.0 / n as f64;
    let mut out = vec![f.all_reals()];
    let mut t = 0.0;
    for _ in 0..n {
        let s = f.do_step(t, h);
        assert!(s == FMI2_OK || s == FMI2_WARNING, "{:?}", f.sink.messages());
        t += h;
        out.push(f.all_reals());
    }
    out
}
