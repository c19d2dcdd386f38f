//! Fuzz `fmi2DeSerializeFMUstate` through the C ABI.
//!
//! Input layout: the first byte selects the mode.
//! - even: the rest is handed to `fmi2DeSerializeFMUstate` as is (header checks);
//! - odd: the rest is a *payload*; the harness wraps it in a valid header (magic, version,
//!   GUID hash, length, checksum) so the payload decoder and the restored instance are
//!   exercised past the checksum.
//!
//! Whenever a state is accepted it is set into the instance, which is then stepped and read:
//! none of this may crash; statuses must be valid `fmi2Status` values.
#![no_main]

use std::ffi::{CString, c_char, c_int, c_void};

use libfuzzer_sys::fuzz_target;
use omega_cable::fmi::abi::*;
use omega_cable::fmi::cable::MAGIC;
use omega_cable::fmi::fmu_state::{FORMAT_VERSION, fnv1a64};
use omega_cable::fmi::cable::guid;

unsafe extern "C" fn quiet_logger(
    _env: *mut c_void,
    _name: *const c_char,
    _status: c_int,
    _category: *const c_char,
    _message: *const c_char,
) {
}

fn wrap(payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(40 + payload.len());
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&0u32.to_le_bytes());
    out.extend_from_slice(&fnv1a64(guid().as_bytes()).to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&fnv1a64(payload).to_le_bytes());
    out.extend_from_slice(payload);
    out
}

fuzz_target!(|data: &[u8]| {
    let Some((&mode, rest)) = data.split_first() else {
        return;
    };
    let bytes = if mode % 2 == 1 {
        wrap(rest)
    } else {
        rest.to_vec()
    };
    let cb = CallbackFunctions {
        logger: Some(quiet_logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let g = CString::new(guid()).unwrap_or_default();
    // SAFETY: valid NUL-terminated strings and callbacks for the duration of the call.
    let c = unsafe {
        fmi2Instantiate(
            c"fuzz".as_ptr(),
            FmuType::CoSimulation as c_int,
            g.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    // SAFETY: `c` is live; buffers are valid for their lengths; states are freed below.
    unsafe {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        let st = fmi2DeSerializeFMUstate(c, bytes.as_ptr(), bytes.len(), &mut s);
        assert!(st == Status::Ok || st == Status::Error);
        if st == Status::Ok {
            assert!(!s.is_null());
            let st = fmi2SetFMUstate(c, s);
            assert!(st <= Status::Fatal, "{st}");
            let r = 0u32; // time
            let mut t = 0.0;
            let _ = fmi2GetReal(c, &r, 1, &mut t);
            let st = fmi2DoStep(c, t, 360.0, 1);
            assert!(st <= Status::Fatal, "{st}");
            let vrs: Vec<u32> = omega_cable::fmi::cable::variables()
                .iter()
                .map(|v| v.vr)
                .collect();
            let mut out = vec![0.0; vrs.len()];
            let _ = fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
            let mut size = 0usize;
            if fmi2SerializedFMUstateSize(c, s, &mut size) == Status::Ok {
                let mut buf = vec![0u8; size];
                assert_eq!(
                    fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size),
                    Status::Ok
                );
                // what was accepted and re-serialized is accepted again
                let mut again: Fmi2FmuState = std::ptr::null_mut();
                assert_eq!(
                    fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut again),
                    Status::Ok
                );
                assert_eq!(fmi2FreeFMUstate(c, &mut again), Status::Ok);
            }
            assert_eq!(fmi2FreeFMUstate(c, &mut s), Status::Ok);
        }
        fmi2FreeInstance(c);
    }
});
