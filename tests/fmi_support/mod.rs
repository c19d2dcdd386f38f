//! Shared helpers of the `fmi_*` tests: a thin wrapper that calls the exported `extern "C"`
//! functions of the rlib directly, logging into the importer crate's [`LogSink`] (the
//! packaged-.fmu harness is tests/fmu_harness.rs).
#![allow(dead_code)]

use std::ffi::{CString, c_int};

pub use fmi_importer::LogSink;
use omega_cable::fmi::abi::*;
use omega_cable::fmi::cable::by_name;
use omega_cable::fmi::cable::guid;

/// The FMU's `fmi2CallbackFunctions` with the importer crate's logger, collecting into `sink`.
pub fn callbacks(sink: &LogSink) -> CallbackFunctions {
    CallbackFunctions {
        logger: Some(fmi_importer::logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: sink.env_ptr(),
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
        Self::try_new_as(name, logging_on, FmuType::CoSimulation)
    }

    /// A Model Exchange instance (same binary, same instance core).
    pub fn new_me(name: &str) -> Fmu {
        Self::try_new_as(name, false, FmuType::ModelExchange)
            .expect("fmi2Instantiate returned NULL")
    }

    /// Model Exchange: instantiated → initialization → event mode at t = 0.
    pub fn initialized_me(name: &str) -> Fmu {
        let f = Fmu::new_me(name);
        assert_eq!(f.setup(0.0, None), Status::Ok);
        assert_eq!(f.enter_init(), Status::Ok);
        assert_eq!(f.exit_init(), Status::Ok, "{:?}", f.sink.messages());
        f
    }

    pub fn try_new_as(name: &str, logging_on: bool, fmu_type: FmuType) -> Option<Fmu> {
        let sink = Box::new(LogSink::new(false));
        let cb = callbacks(&sink);
        let name = CString::new(name).unwrap();
        let g = CString::new(guid()).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmu_type as c_int,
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
        assert_eq!(f.setup(0.0, None), Status::Ok);
        assert_eq!(f.enter_init(), Status::Ok);
        assert_eq!(f.exit_init(), Status::Ok, "{:?}", f.sink.messages());
        f
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> Status {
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
    pub fn enter_init(&self) -> Status {
        unsafe { fmi2EnterInitializationMode(self.c) }
    }
    pub fn exit_init(&self) -> Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    pub fn do_step(&self, t: f64, h: f64) -> Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }
    pub fn terminate(&self) -> Status {
        unsafe { fmi2Terminate(self.c) }
    }
    pub fn reset(&self) -> Status {
        unsafe { fmi2Reset(self.c) }
    }
    pub fn get_reals(&self, vrs: &[u32]) -> (Status, Vec<f64>) {
        let mut v = vec![f64::NAN; vrs.len()];
        let s = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn get_real(&self, name: &str) -> f64 {
        let (s, v) = self.get_reals(&[vr(name)]);
        assert_eq!(
            s,
            Status::Ok,
            "fmi2GetReal({name}): {:?}",
            self.sink.messages()
        );
        v[0]
    }
    pub fn set_real(&self, name: &str, x: f64) -> Status {
        let r = vr(name);
        unsafe { fmi2SetReal(self.c, &r, 1, &x) }
    }
    pub fn set_integer(&self, name: &str, x: c_int) -> Status {
        let r = vr(name);
        unsafe { fmi2SetInteger(self.c, &r, 1, &x) }
    }
    pub fn set_boolean(&self, name: &str, x: bool) -> Status {
        let r = vr(name);
        let x = c_int::from(x);
        unsafe { fmi2SetBoolean(self.c, &r, 1, &x) }
    }
    pub fn get_boolean(&self, name: &str) -> bool {
        let r = vr(name);
        let mut x: c_int = -1;
        let s = unsafe { fmi2GetBoolean(self.c, &r, 1, &mut x) };
        assert_eq!(s, Status::Ok, "{:?}", self.sink.messages());
        x != 0
    }
    /// Every Real variable, in table order (bit patterns).
    pub fn all_reals(&self) -> Vec<u64> {
        let vrs: Vec<u32> = omega_cable::fmi::cable::variables()
            .iter()
            .filter(|v| v.var_type == omega_cable::fmi::variables::VarType::Real)
            .map(|v| v.vr)
            .collect();
        let (s, v) = self.get_reals(&vrs);
        assert!(s == Status::Ok, "{:?}", self.sink.messages());
        v.into_iter().map(f64::to_bits).collect()
    }
    pub fn state(&self) -> omega_cable::fmi::state::State {
        unsafe {
            omega_cable::fmi::abi::testing::state::<omega_cable::fmi::cable::CableFmu>(self.c)
        }
        .expect("live instance")
    }
    pub fn serialize(&self) -> Vec<u8> {
        unsafe {
            let mut st: Fmi2FmuState = std::ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(self.c, &mut st), Status::Ok);
            let mut size = 0usize;
            assert_eq!(
                fmi2SerializedFMUstateSize(self.c, st, &mut size),
                Status::Ok
            );
            let mut buf = vec![0u8; size];
            assert_eq!(
                fmi2SerializeFMUstate(self.c, st, buf.as_mut_ptr(), size),
                Status::Ok
            );
            assert_eq!(fmi2FreeFMUstate(self.c, &mut st), Status::Ok);
            assert!(st.is_null());
            buf
        }
    }
    /// Deserialize into a state and set it; returns the first non-OK status.
    pub fn restore(&self, bytes: &[u8]) -> Status {
        unsafe {
            let mut st: Fmi2FmuState = std::ptr::null_mut();
            let s = fmi2DeSerializeFMUstate(self.c, bytes.as_ptr(), bytes.len(), &mut st);
            if s != Status::Ok {
                assert!(st.is_null());
                return s;
            }
            let s = fmi2SetFMUstate(self.c, st);
            assert_eq!(fmi2FreeFMUstate(self.c, &mut st), Status::Ok);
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
        assert!(
            s == Status::Ok || s == Status::Warning,
            "{:?}",
            f.sink.messages()
        );
        t += h;
        out.push(f.all_reals());
    }
    out
}
