//! Shared helpers of the FMI 3.0 tests that call the Rust-callable `fmi3*` functions of
//! OmegaCable directly (`omega_cable::fmi::abi::fmi3`): an instance with a log sink, its
//! state (test hooks), its serialized FMU state, and a dispatcher that calls any instance
//! function by name with NULL/zero arguments.
#![allow(dead_code)]

use std::ffi::{CString, c_void};

use fmi_importer::LogSink;
use fmi_importer::logger3;
use omega_cable::fmi::abi::fmi3;
use omega_cable::fmi::abi::fmi3::testing;
use omega_cable::fmi::cable::CableFmu;
use omega_cable::fmi::fmi3::model_description::token_of;
use omega_cable::fmi::fmi3::state::State;

/// An FMI 3.0 instance of OmegaCable with its log.
pub struct Fmu3 {
    pub c: *mut c_void,
    pub sink: Box<LogSink>,
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        // SAFETY: our live instance, freed once.
        unsafe { fmi3::fmi3FreeInstance(self.c) };
    }
}

/// Instantiate with a given token (NULL `c` on refusal), `loggingOn = true`.
pub fn instantiate_with(name: &str, token: &str, event_mode: u8, n_required: usize) -> Fmu3 {
    instantiate_logging(name, token, event_mode, n_required, true)
}

/// Instantiate with a given token and `loggingOn` (NULL `c` on refusal).
pub fn instantiate_logging(
    name: &str,
    token: &str,
    event_mode: u8,
    n_required: usize,
    logging_on: bool,
) -> Fmu3 {
    let sink = Box::new(LogSink::new(false));
    let (n, t, r) = (
        CString::new(name).unwrap(),
        CString::new(token).unwrap(),
        CString::new("file:///tmp/resources").unwrap(),
    );
    let required = [100u32];
    // SAFETY: valid strings, the sink outlives the instance.
    let c = unsafe {
        fmi3::fmi3InstantiateCoSimulation(
            n.as_ptr(),
            t.as_ptr(),
            r.as_ptr(),
            0,
            u8::from(logging_on),
            event_mode,
            0,
            required.as_ptr(),
            n_required,
            sink.env_ptr(),
            Some(logger3),
            std::ptr::null_mut(),
        )
    };
    Fmu3 { c, sink }
}

impl Fmu3 {
    pub fn new(name: &str) -> Fmu3 {
        let f = instantiate_with(name, token_of::<CableFmu>(), 0, 0);
        assert!(
            !f.c.is_null(),
            "instantiation failed: {:?}",
            f.sink.messages()
        );
        f
    }
    pub fn state(&self) -> State {
        // SAFETY: live instance.
        unsafe { testing::state::<omega_cable::fmi::cable::CableFmu>(self.c) }.unwrap()
    }
    pub fn force(&self, s: State) {
        // SAFETY: live instance.
        unsafe { testing::force_state::<omega_cable::fmi::cable::CableFmu>(self.c, s) }
    }
    pub fn enter_init(&self) -> i32 {
        // SAFETY: live instance.
        unsafe { fmi3::fmi3EnterInitializationMode(self.c, 0, 0.0, 0.0, 1, 86400.0) as i32 }
    }
    pub fn exit_init(&self) -> i32 {
        // SAFETY: live instance.
        unsafe { fmi3::fmi3ExitInitializationMode(self.c) as i32 }
    }
    pub fn initialized(name: &str) -> Fmu3 {
        let f = Fmu3::new(name);
        assert_eq!(f.enter_init(), 0);
        assert_eq!(f.exit_init(), 0, "{:?}", f.sink.messages());
        f
    }
    pub fn do_step(&self, t: f64, h: f64) -> (i32, [u8; 3], f64) {
        let (mut a, mut b, mut e, mut last) = (7u8, 7u8, 7u8, f64::NAN);
        // SAFETY: live instance, valid out pointers.
        let s =
            unsafe { fmi3::fmi3DoStep(self.c, t, h, 1, &mut a, &mut b, &mut e, &mut last) } as i32;
        (s, [a, b, e], last)
    }
    pub fn get_f64(&self, vrs: &[u32], n: usize) -> (i32, Vec<f64>) {
        let mut out = vec![f64::NAN; n];
        // SAFETY: arrays of the given lengths.
        let s =
            unsafe { fmi3::fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) }
                as i32;
        (s, out)
    }
    pub fn set_f64(&self, vrs: &[u32], values: &[f64]) -> i32 {
        // SAFETY: arrays of the given lengths.
        unsafe {
            fmi3::fmi3SetFloat64(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            ) as i32
        }
    }
    /// The complete instance data as bytes (get + serialize + free FMU state).
    pub fn snapshot(&self) -> Vec<u8> {
        let mut st: *mut c_void = std::ptr::null_mut();
        // SAFETY: live instance, valid out pointers and buffers throughout.
        unsafe {
            assert_eq!(fmi3::fmi3GetFMUState(self.c, &mut st) as i32, 0);
            let mut size = 0usize;
            assert_eq!(
                fmi3::fmi3SerializedFMUStateSize(self.c, st, &mut size) as i32,
                0
            );
            let mut bytes = vec![0u8; size];
            assert_eq!(
                fmi3::fmi3SerializeFMUState(self.c, st, bytes.as_mut_ptr(), size) as i32,
                0
            );
            assert_eq!(fmi3::fmi3FreeFMUState(self.c, &mut st) as i32, 0);
            bytes
        }
    }
    pub fn messages(&self) -> Vec<String> {
        self.sink.messages()
    }
    pub fn last_message(&self) -> String {
        self.sink.last().map(|r| r.message).unwrap_or_default()
    }
}

/// Call the instance function `name` with NULL / zero arguments; the raw status.
///
/// # Safety
/// `c` a live FMI 3.0 instance (or NULL).
pub unsafe fn call(name: &str, c: *mut c_void) -> i32 {
    // SAFETY: every pointer argument is NULL with a zero length; the FMU must cope.
    unsafe {
        match name {
            "fmi3SetDebugLogging" => fmi3::fmi3SetDebugLogging(c, 0, 0, std::ptr::null()) as i32,
            "fmi3EnterInitializationMode" => {
                fmi3::fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0) as i32
            }
            "fmi3ExitInitializationMode" => fmi3::fmi3ExitInitializationMode(c) as i32,
            "fmi3EnterEventMode" => fmi3::fmi3EnterEventMode(c) as i32,
            "fmi3Terminate" => fmi3::fmi3Terminate(c) as i32,
            "fmi3Reset" => fmi3::fmi3Reset(c) as i32,
            "fmi3GetFloat32" => {
                fmi3::fmi3GetFloat32(c, std::ptr::null(), 0, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetFloat64" => {
                fmi3::fmi3GetFloat64(c, std::ptr::null(), 0, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetInt8" => {
                fmi3::fmi3GetInt8(c, std::ptr::null(), 0, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetUInt8" => {
                fmi3::fmi3GetUInt8(c, std::ptr::null(), 0, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetInt16" => {
                fmi3::fmi3GetInt16(c, std::ptr::null(), 0, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetUInt16" => {
                fmi3::fmi3GetUInt16(c, std::ptr::null(), 0, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetInt32" => {
                fmi3::fmi3GetInt32(c, std::ptr::null(), 0, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetUInt32" => {
                fmi3::fmi3GetUInt32(c, std::ptr::null(), 0, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetInt64" => {
                fmi3::fmi3GetInt64(c, std::ptr::null(), 0, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetUInt64" => {
                fmi3::fmi3GetUInt64(c, std::ptr::null(), 0, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetBoolean" => {
                fmi3::fmi3GetBoolean(c, std::ptr::null(), 0, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetString" => {
                fmi3::fmi3GetString(c, std::ptr::null(), 0, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetBinary" => fmi3::fmi3GetBinary(
                c,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                0,
            ) as i32,
            "fmi3GetClock" => {
                fmi3::fmi3GetClock(c, std::ptr::null(), 0, std::ptr::null_mut()) as i32
            }
            "fmi3SetFloat32" => {
                fmi3::fmi3SetFloat32(c, std::ptr::null(), 0, std::ptr::null(), 0) as i32
            }
            "fmi3SetFloat64" => {
                fmi3::fmi3SetFloat64(c, std::ptr::null(), 0, std::ptr::null(), 0) as i32
            }
            "fmi3SetInt8" => fmi3::fmi3SetInt8(c, std::ptr::null(), 0, std::ptr::null(), 0) as i32,
            "fmi3SetUInt8" => {
                fmi3::fmi3SetUInt8(c, std::ptr::null(), 0, std::ptr::null(), 0) as i32
            }
            "fmi3SetInt16" => {
                fmi3::fmi3SetInt16(c, std::ptr::null(), 0, std::ptr::null(), 0) as i32
            }
            "fmi3SetUInt16" => {
                fmi3::fmi3SetUInt16(c, std::ptr::null(), 0, std::ptr::null(), 0) as i32
            }
            "fmi3SetInt32" => {
                fmi3::fmi3SetInt32(c, std::ptr::null(), 0, std::ptr::null(), 0) as i32
            }
            "fmi3SetUInt32" => {
                fmi3::fmi3SetUInt32(c, std::ptr::null(), 0, std::ptr::null(), 0) as i32
            }
            "fmi3SetInt64" => {
                fmi3::fmi3SetInt64(c, std::ptr::null(), 0, std::ptr::null(), 0) as i32
            }
            "fmi3SetUInt64" => {
                fmi3::fmi3SetUInt64(c, std::ptr::null(), 0, std::ptr::null(), 0) as i32
            }
            "fmi3SetBoolean" => {
                fmi3::fmi3SetBoolean(c, std::ptr::null(), 0, std::ptr::null(), 0) as i32
            }
            "fmi3SetString" => {
                fmi3::fmi3SetString(c, std::ptr::null(), 0, std::ptr::null(), 0) as i32
            }
            "fmi3SetBinary" => fmi3::fmi3SetBinary(
                c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null(),
                0,
            ) as i32,
            "fmi3SetClock" => fmi3::fmi3SetClock(c, std::ptr::null(), 0, std::ptr::null()) as i32,
            "fmi3GetNumberOfVariableDependencies" => {
                fmi3::fmi3GetNumberOfVariableDependencies(c, 0, std::ptr::null_mut()) as i32
            }
            "fmi3GetVariableDependencies" => fmi3::fmi3GetVariableDependencies(
                c,
                0,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                0,
            ) as i32,
            "fmi3GetFMUState" => fmi3::fmi3GetFMUState(c, std::ptr::null_mut()) as i32,
            "fmi3SetFMUState" => fmi3::fmi3SetFMUState(c, std::ptr::null_mut()) as i32,
            "fmi3FreeFMUState" => fmi3::fmi3FreeFMUState(c, std::ptr::null_mut()) as i32,
            "fmi3SerializedFMUStateSize" => {
                fmi3::fmi3SerializedFMUStateSize(c, std::ptr::null_mut(), std::ptr::null_mut())
                    as i32
            }
            "fmi3SerializeFMUState" => {
                fmi3::fmi3SerializeFMUState(c, std::ptr::null_mut(), std::ptr::null_mut(), 0) as i32
            }
            "fmi3DeserializeFMUState" => {
                fmi3::fmi3DeserializeFMUState(c, std::ptr::null(), 0, std::ptr::null_mut()) as i32
            }
            "fmi3GetDirectionalDerivative" => fmi3::fmi3GetDirectionalDerivative(
                c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                0,
            ) as i32,
            "fmi3GetAdjointDerivative" => fmi3::fmi3GetAdjointDerivative(
                c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                0,
            ) as i32,
            "fmi3EnterConfigurationMode" => fmi3::fmi3EnterConfigurationMode(c) as i32,
            "fmi3ExitConfigurationMode" => fmi3::fmi3ExitConfigurationMode(c) as i32,
            "fmi3GetIntervalDecimal" => fmi3::fmi3GetIntervalDecimal(
                c,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
            ) as i32,
            "fmi3GetIntervalFraction" => fmi3::fmi3GetIntervalFraction(
                c,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
            ) as i32,
            "fmi3GetShiftDecimal" => {
                fmi3::fmi3GetShiftDecimal(c, std::ptr::null(), 0, std::ptr::null_mut()) as i32
            }
            "fmi3GetShiftFraction" => fmi3::fmi3GetShiftFraction(
                c,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
            ) as i32,
            "fmi3SetIntervalDecimal" => {
                fmi3::fmi3SetIntervalDecimal(c, std::ptr::null(), 0, std::ptr::null()) as i32
            }
            "fmi3SetIntervalFraction" => fmi3::fmi3SetIntervalFraction(
                c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null(),
            ) as i32,
            "fmi3SetShiftDecimal" => {
                fmi3::fmi3SetShiftDecimal(c, std::ptr::null(), 0, std::ptr::null()) as i32
            }
            "fmi3SetShiftFraction" => fmi3::fmi3SetShiftFraction(
                c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null(),
            ) as i32,
            "fmi3EvaluateDiscreteStates" => fmi3::fmi3EvaluateDiscreteStates(c) as i32,
            "fmi3UpdateDiscreteStates" => fmi3::fmi3UpdateDiscreteStates(
                c,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
            ) as i32,
            "fmi3EnterContinuousTimeMode" => fmi3::fmi3EnterContinuousTimeMode(c) as i32,
            "fmi3CompletedIntegratorStep" => {
                fmi3::fmi3CompletedIntegratorStep(c, 0, std::ptr::null_mut(), std::ptr::null_mut())
                    as i32
            }
            "fmi3SetTime" => fmi3::fmi3SetTime(c, 0.0) as i32,
            "fmi3SetContinuousStates" => {
                fmi3::fmi3SetContinuousStates(c, std::ptr::null(), 0) as i32
            }
            "fmi3GetContinuousStateDerivatives" => {
                fmi3::fmi3GetContinuousStateDerivatives(c, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetEventIndicators" => {
                fmi3::fmi3GetEventIndicators(c, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetContinuousStates" => {
                fmi3::fmi3GetContinuousStates(c, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetNominalsOfContinuousStates" => {
                fmi3::fmi3GetNominalsOfContinuousStates(c, std::ptr::null_mut(), 0) as i32
            }
            "fmi3GetNumberOfEventIndicators" => {
                fmi3::fmi3GetNumberOfEventIndicators(c, std::ptr::null_mut()) as i32
            }
            "fmi3GetNumberOfContinuousStates" => {
                fmi3::fmi3GetNumberOfContinuousStates(c, std::ptr::null_mut()) as i32
            }
            "fmi3EnterStepMode" => fmi3::fmi3EnterStepMode(c) as i32,
            "fmi3GetOutputDerivatives" => fmi3::fmi3GetOutputDerivatives(
                c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null_mut(),
                0,
            ) as i32,
            "fmi3DoStep" => fmi3::fmi3DoStep(
                c,
                0.0,
                0.0,
                0,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
            ) as i32,
            "fmi3ActivateModelPartition" => fmi3::fmi3ActivateModelPartition(c, 0, 0.0) as i32,
            other => panic!("no dispatcher entry for {other}"),
        }
    }
}
