//! FMU states (`fmi2GetFMUstate` & co.) and their serialized form.
//!
//! A state is a boxed [`Snapshot`]: a tag plus a deep copy of the [`InstanceData`] (model
//! data, inputs, parameters, time, state-machine state, running criteria). The serialized
//! form is pointer-free and versioned:
//!
//! | offset | size | field |
//! |---|---|---|
//! | 0 | 8 | magic `b"OMGCABLE"` |
//! | 8 | 4 | format version, u32 little endian ([`FORMAT_VERSION`]) |
//! | 12 | 4 | reserved, 0 |
//! | 16 | 8 | FNV-1a-64 of the GUID string, u64 LE |
//! | 24 | 8 | payload length in bytes, u64 LE |
//! | 32 | 8 | FNV-1a-64 of the payload, u64 LE |
//! | 40 | n | payload: `InstanceData` encoded with postcard (serde) |
//!
//! FNV-1a-64 (offset basis 0xcbf29ce484222325, prime 0x100000001b3) is a tiny documented hash;
//! it detects truncation and random corruption, it is not a cryptographic signature.

use super::instance::InstanceData;
use super::model_description::guid_of;
use super::tables::Fmu;

/// Version of the serialized layout and payload schema.
/// 2: parameter table (time origin, cable stiffness, failOnInfeasible inside the parameters),
/// criteria monitor without thresholds, unstretched lengths in the record.
/// 3: the running criteria before the current sample (direct feedthrough).
/// 4: SPEC §11 margins and their running minima in the record and the criteria monitor.
/// 5: rateLimitHeld in the record (allocator strategies).
/// 6: the interval rule's state in the criteria monitor (last capacity margin, its slope, the
/// interval minimum, the warning pass flag and counts; `model::interval`) and
/// `marginWarningForce` in the parameters.
/// 7: `conditionStatus` in the parameters, in place of `failOnInfeasible`.
pub const FORMAT_VERSION: u32 = 7;
/// Header length in bytes.
pub const HEADER_LEN: usize = 40;

/// Tag marking a live [`Snapshot`] (detects foreign or freed pointers on a best-effort basis).
pub const SNAPSHOT_TAG: u64 = 0x4f4d_4547_4153_5441; // "OMEGASTA"

/// What `fmi2FMUstate` points to.
#[derive(Debug, Clone)]
#[repr(C)]
pub struct Snapshot<M: Fmu> {
    pub tag: u64,
    pub data: InstanceData<M>,
}

/// FNV-1a, 64 bit.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Serialize instance data (header + payload).
pub fn encode<M: Fmu>(data: &InstanceData<M>) -> Result<Vec<u8>, String> {
    encode_with::<M, _>(data, guid_of::<M>())
}

/// Serialize any payload of model `M` under the header of an FMU state of the interface
/// whose GUID / instantiation token is `token` (FMI 2.0: [`encode`]; FMI 3.0:
/// `fmi3::fmu_state`).
pub fn encode_with<M: Fmu, T: serde::Serialize>(
    payload: &T,
    token: &str,
) -> Result<Vec<u8>, String> {
    let payload =
        postcard::to_stdvec(payload).map_err(|e| format!("cannot encode the FMU state: {e}"))?;
    let mut out = Vec::with_capacity(HEADER_LEN + payload.len());
    out.extend_from_slice(&M::STATE_MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&0u32.to_le_bytes());
    out.extend_from_slice(&fnv1a64(token.as_bytes()).to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&fnv1a64(&payload).to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(out)
}

fn u64_at(bytes: &[u8], at: usize) -> u64 {
    let mut b = [0u8; 8];
    if let Some(s) = bytes.get(at..at + 8) {
        b.copy_from_slice(s);
    }
    u64::from_le_bytes(b)
}

/// Parse and validate a serialized state. Never panics on any input.
pub fn decode<M: Fmu>(bytes: &[u8]) -> Result<InstanceData<M>, String> {
    let data: InstanceData<M> = decode_with::<M, _>(bytes, guid_of::<M>())?;
    check_data(&data)?;
    Ok(data)
}

/// Check the header (magic, version, token hash, length, checksum) of a serialized state of
/// the interface with GUID / instantiation token `token` and decode its payload. Never panics.
pub fn decode_with<M: Fmu, T: serde::de::DeserializeOwned>(
    bytes: &[u8],
    token: &str,
) -> Result<T, String> {
    if bytes.len() < HEADER_LEN {
        return Err(format!(
            "truncated state: expected at least {HEADER_LEN} bytes but was {}",
            bytes.len()
        ));
    }
    if bytes[..8] != M::STATE_MAGIC {
        return Err(format!(
            "not an {} FMU state (bad magic)",
            M::MODEL_IDENTIFIER
        ));
    }
    let mut v = [0u8; 4];
    v.copy_from_slice(&bytes[8..12]);
    let version = u32::from_le_bytes(v);
    if version != FORMAT_VERSION {
        return Err(format!(
            "unsupported state format: expected version {FORMAT_VERSION} but was {version}"
        ));
    }
    let expected_guid = fnv1a64(token.as_bytes());
    let guid_hash = u64_at(bytes, 16);
    if guid_hash != expected_guid {
        return Err(format!(
            "state was saved by a different FMU (GUID hash: expected {expected_guid:#018x} but was {guid_hash:#018x})"
        ));
    }
    let len = u64_at(bytes, 24);
    let actual = (bytes.len() - HEADER_LEN) as u64;
    if len != actual {
        return Err(format!(
            "wrong state size: expected {} bytes (header + payload) but was {}",
            (HEADER_LEN as u64).saturating_add(len),
            bytes.len()
        ));
    }
    let payload = &bytes[HEADER_LEN..];
    let checksum = u64_at(bytes, 32);
    if fnv1a64(payload) != checksum {
        return Err("corrupted state: payload checksum mismatch".to_string());
    }
    let (data, rest): (T, &[u8]) = postcard::take_from_bytes(payload)
        .map_err(|e| format!("corrupted state: cannot decode the payload: {e}"))?;
    if !rest.is_empty() {
        return Err(format!(
            "corrupted state: {} trailing bytes after the payload",
            rest.len()
        ));
    }
    Ok(data)
}

/// Invariants every state produced by this FMU satisfies (either interface), see
/// [`InstanceData::check_plausible`].
pub fn check_data<M: Fmu>(data: &InstanceData<M>) -> Result<(), String> {
    data.check_plausible()
}
