//! FMU states behind C pointers, written once for both standards: a state pointer is a boxed
//! [`Snapshot`] (tag + deep copy of the [`InstanceData`], see [`crate::fmi::fmu_state`])
//! recognised by its tag. The `fmi2*FMUstate*` and `fmi3*FMUState*` functions run these bodies
//! inside their guard; a [`States`] says what differs: the tag, the argument's C name and the
//! serialization (header token, FMI 3.0 state in the payload).

use std::ffi::c_void;

use super::guard::{Failure, c_slice, c_slice_mut, reject, tagged, write_out};
use crate::fmi::fmu_state::Snapshot;
use crate::fmi::instance::InstanceData;
use crate::fmi::tables::Fmu;

/// What the FMU-state functions of one standard need.
pub(super) struct States<M: Fmu> {
    /// Tag of a live snapshot of this standard and model.
    pub tag: u64,
    /// The C name of the state argument (`FMUstate`, `FMUState`).
    pub arg: &'static str,
    /// The function that reports the serialized size (for the size mismatch message).
    pub size_function: &'static str,
    /// Serialize a state.
    pub encode: fn(&InstanceData<M>) -> Result<Vec<u8>, String>,
    /// Parse and validate a serialized state.
    pub decode: fn(&[u8]) -> Result<InstanceData<M>, String>,
}

impl<M: Fmu> States<M> {
    /// The snapshot behind a state pointer, checked by its tag.
    ///
    /// # Safety
    /// `s` NULL or a pointer from this standard's get/deserialize functions, not yet freed.
    pub(super) unsafe fn snapshot<'a>(
        &self,
        s: *mut c_void,
    ) -> Result<&'a mut Snapshot<M>, Failure> {
        if s.is_null() {
            return Err(reject(format!("{} is NULL", self.arg)));
        }
        // SAFETY: forwarded caller contract (a snapshot's first field is its tag).
        unsafe { tagged::<Snapshot<M>>(s, self.tag) }.ok_or_else(|| {
            reject(format!(
                "{} is not a state of this FMU (or was freed)",
                self.arg
            ))
        })
    }

    /// Store `data` into `*out`: reuse the state it points to, or allocate one.
    ///
    /// # Safety
    /// `out` NULL or valid for reads and writes; `*out` NULL or a live state of this FMU.
    pub(super) unsafe fn store(
        &self,
        out: *mut *mut c_void,
        data: InstanceData<M>,
    ) -> Result<(), Failure> {
        if out.is_null() {
            return Err(reject(format!("{} is NULL", self.arg)));
        }
        // SAFETY: non-NULL and valid for reads (caller contract).
        let existing = unsafe { *out };
        if existing.is_null() {
            let snap = Box::new(Snapshot {
                tag: self.tag,
                data,
            });
            // SAFETY: non-NULL and valid for writes (caller contract).
            unsafe { *out = Box::into_raw(snap).cast::<c_void>() };
        } else {
            // SAFETY: `existing` is a live state (caller contract), checked by tag.
            let snap = unsafe { self.snapshot(existing)? };
            snap.data = data;
        }
        Ok(())
    }

    /// Free `*state` (NULL or `*state == NULL`: nothing) and set it to NULL.
    ///
    /// # Safety
    /// `state` NULL or valid; `*state` NULL or a live state of this FMU, not used afterwards.
    pub(super) unsafe fn free(&self, state: *mut *mut c_void) -> Result<(), Failure> {
        // SAFETY: caller contract.
        if state.is_null() || unsafe { *state }.is_null() {
            return Ok(());
        }
        // SAFETY: caller contract: a live state.
        let snap = unsafe { self.snapshot(*state)? };
        snap.tag = 0;
        // SAFETY: allocated by Box::into_raw in `store`; not used after this.
        unsafe {
            drop(Box::from_raw((*state).cast::<Snapshot<M>>()));
            *state = std::ptr::null_mut();
        }
        Ok(())
    }

    /// Write the serialized size of `state` to `size`.
    ///
    /// # Safety
    /// `state` NULL or a live state; `size` NULL or valid for a write.
    pub(super) unsafe fn size(&self, state: *mut c_void, size: *mut usize) -> Result<(), Failure> {
        // SAFETY: caller contract.
        let snap = unsafe { self.snapshot(state)? };
        if size.is_null() {
            return Err(reject("size is NULL"));
        }
        let bytes = (self.encode)(&snap.data).map_err(reject)?;
        // SAFETY: non-NULL, valid per the caller contract.
        unsafe { write_out(size, bytes.len(), "size") }
    }

    /// Serialize `state` into the `size` bytes at `out` (`size` must be the serialized size).
    ///
    /// # Safety
    /// `state` NULL or a live state; `out` NULL or `size` writable bytes.
    pub(super) unsafe fn serialize(
        &self,
        state: *mut c_void,
        out: *mut u8,
        size: usize,
    ) -> Result<(), Failure> {
        // SAFETY: caller contract.
        let snap = unsafe { self.snapshot(state)? };
        let bytes = (self.encode)(&snap.data).map_err(reject)?;
        if size != bytes.len() {
            return Err(reject(format!(
                "expected size = {} ({}) but was {size}",
                bytes.len(),
                self.size_function
            )));
        }
        // SAFETY: caller contract on the buffer.
        let out = unsafe { c_slice_mut(out, size, "serializedState")? };
        out.copy_from_slice(&bytes);
        Ok(())
    }

    /// Parse the `size` bytes at `bytes` into `*state` (validated: magic, version, token,
    /// length, checksum, invariants).
    ///
    /// # Safety
    /// `bytes` NULL or `size` readable bytes; `state` NULL or valid, `*state` NULL or a live
    /// state.
    pub(super) unsafe fn deserialize(
        &self,
        bytes: *const u8,
        size: usize,
        state: *mut *mut c_void,
    ) -> Result<(), Failure> {
        if state.is_null() {
            return Err(reject(format!("{} is NULL", self.arg)));
        }
        if bytes.is_null() {
            return Err(reject("serializedState is NULL"));
        }
        // SAFETY: caller contract on the buffer.
        let bytes = unsafe { c_slice(bytes, size, "serializedState")? };
        let data = (self.decode)(bytes).map_err(reject)?;
        // SAFETY: non-NULL, caller contract on `*state`.
        unsafe { self.store(state, data) }
    }
}
