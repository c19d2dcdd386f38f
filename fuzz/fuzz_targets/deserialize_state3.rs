//! Fuzz `fmi3DeserializeFMUState` through the FMI 3.0 C ABI (same layout as
//! `deserialize_state`: the first byte selects raw bytes (even) or a payload wrapped in a valid
//! header with the FMI 3.0 token hash (odd)). An accepted state is set, stepped and read; none
//! of this may crash, statuses must be valid `fmi3Status` values.
#![no_main]

use std::ffi::{CString, c_char, c_int, c_void};

use libfuzzer_sys::fuzz_target;
use omega_cable::fmi::abi::Status;
use omega_cable::fmi::abi::fmi3::*;
use omega_cable::fmi::cable::CableFmu;
use omega_cable::fmi::fmi3::model_description::token_of;
use omega_cable::fmi::cable::MAGIC;
use omega_cable::fmi::fmu_state::{FORMAT_VERSION, fnv1a64};

unsafe extern "C" fn quiet(_env: *mut c_void, _s: c_int, _c: *const c_char, _m: *const c_char) {}

fn wrap(payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(40 + payload.len());
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&0u32.to_le_bytes());
    out.extend_from_slice(&fnv1a64(token_of::<CableFmu>().as_bytes()).to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&fnv1a64(payload).to_le_bytes());
    out.extend_from_slice(payload);
    out
}

fuzz_target!(|data: &[u8]| {
    let Some((&mode, rest)) = data.split_first() else {
        return;
    };
    let bytes = if mode % 2 == 1 { wrap(rest) } else { rest.to_vec() };
    let token = CString::new(token_of::<CableFmu>()).unwrap_or_default();
    // SAFETY: valid NUL-terminated strings; a callback that ignores its arguments.
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            c"fuzz".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            0,
            0,
            0,
            0,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            Some(quiet),
            std::ptr::null_mut(),
        )
    };
    assert!(!c.is_null());
    // SAFETY: `c` is live; buffers are valid for their lengths; states are freed below.
    unsafe {
        let mut s: Fmi3FmuState = std::ptr::null_mut();
        let st = fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), &mut s);
        assert!(st == Status::Ok || st == Status::Error);
        if st == Status::Ok {
            assert!(!s.is_null());
            let st = fmi3SetFMUState(c, s);
            assert!(st <= Status::Fatal, "{st}");
            let r = 0u32;
            let mut t = 0.0;
            let _ = fmi3GetFloat64(c, &r, 1, &mut t, 1);
            let (mut a, mut b, mut e, mut last) = (0u8, 0u8, 0u8, 0.0);
            let st = fmi3DoStep(c, t, 360.0, 1, &mut a, &mut b, &mut e, &mut last);
            assert!(st <= Status::Fatal, "{st}");
            let table = <omega_cable::fmi::cable::CableFmu as omega_cable::fmi::tables::Fmu>::table3();
            let _: &omega_cable::fmi::fmi3::variables::Table3<CableFmu> = table;
            for v in table.variables() {
                if v.type_name() == "Float64" {
                    let mut out = vec![0.0; v.len()];
                    let _ = fmi3GetFloat64(c, &v.vr, 1, out.as_mut_ptr(), out.len());
                }
            }
            let mut size = 0usize;
            if fmi3SerializedFMUStateSize(c, s, &mut size) == Status::Ok {
                let mut buf = vec![0u8; size];
                assert_eq!(fmi3SerializeFMUState(c, s, buf.as_mut_ptr(), size), Status::Ok);
                let mut again: Fmi3FmuState = std::ptr::null_mut();
                assert_eq!(fmi3DeserializeFMUState(c, buf.as_ptr(), size, &mut again), Status::Ok);
                assert_eq!(fmi3FreeFMUState(c, &mut again), Status::Ok);
            }
            assert_eq!(fmi3FreeFMUState(c, &mut s), Status::Ok);
        }
        fmi3FreeInstance(c);
    }
});
