//! FMU states: get, set, free, serialize and deserialize through raw handles and byte buffers.

use super::*;

/// The saved state behind a handle this instance issued, or `None`.
///
/// # Safety
/// Sound for any `state`: only addresses registered by this instance are dereferenced.
unsafe fn owned_state<'a, M: Fmi2Model>(
    inst: &Instance<M>,
    state: FmuState,
) -> Option<&'a mut SavedState<M>> {
    if state.is_null() || !inst.owns_state(state as usize) {
        return None;
    }
    // SAFETY: registered addresses are live Box<SavedState<M>> allocations of this instance.
    Some(unsafe { &mut *(state as *mut SavedState<M>) })
}

/// Hands a new saved state to the importer and registers its handle.
fn issue_state<M: Fmi2Model>(inst: &mut Instance<M>, saved: Box<SavedState<M>>) -> FmuState {
    let ptr = Box::into_raw(saved) as FmuState;
    inst.register_state(ptr as usize);
    ptr
}

/// `fmi2GetFMUstate`: a new state, or the importer's existing one overwritten.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_fmu_state<M: Fmi2Model>(c: Component, state: *mut FmuState) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::GetFMUstate, |inst| {
            if state.is_null() {
                return inst.refuse_call(Call::GetFMUstate, "FMUstate is NULL");
            }
            if let Some(existing) = owned_state(inst, *state) {
                return inst.overwrite_fmu_state(existing);
            }
            match inst.get_fmu_state() {
                Ok(saved) => {
                    *state = issue_state(inst, saved);
                    Status::Ok
                }
                Err(status) => status,
            }
        })
    }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_fmu_state<M: Fmi2Model>(c: Component, state: FmuState) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::SetFMUstate, |inst| {
            match owned_state(inst, state) {
                Some(saved) => inst.set_fmu_state(saved),
                None => inst.refuse_call(
                    Call::SetFMUstate,
                    "FMUstate is not a live state of this instance",
                ),
            }
        })
    }
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn free_fmu_state<M: Fmi2Model>(c: Component, state: *mut FmuState) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::FreeFMUstate, |inst| {
            if !inst.admit_state_call(Call::FreeFMUstate) {
                return Status::Error;
            }
            if state.is_null() {
                return inst.refuse_call(Call::FreeFMUstate, "FMUstate is NULL");
            }
            if (*state).is_null() {
                return Status::Ok;
            }
            if !inst.unregister_state(*state as usize) {
                return inst.refuse_call(
                    Call::FreeFMUstate,
                    "FMUstate is not a live state of this instance",
                );
            }
            drop(Box::from_raw(*state as *mut SavedState<M>));
            *state = std::ptr::null_mut();
            Status::Ok
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn serialized_fmu_state_size<M: Fmi2Model>(
    c: Component,
    state: FmuState,
    size: *mut usize,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::SerializedFMUstateSize, |inst| {
            if !inst.admit_state_call(Call::SerializedFMUstateSize) {
                return Status::Error;
            }
            let Some(saved) = owned_state(inst, state) else {
                return inst.refuse_call(
                    Call::SerializedFMUstateSize,
                    "FMUstate is not a live state of this instance",
                );
            };
            match inst.serialize_state(saved) {
                Ok(bytes) if put(size, bytes.len()) => Status::Ok,
                Ok(_) => inst.refuse_call(Call::SerializedFMUstateSize, "size is NULL"),
                Err(status) => status,
            }
        })
    }
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn serialize_fmu_state<M: Fmi2Model>(
    c: Component,
    state: FmuState,
    bytes: *mut c_char,
    size: usize,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::SerializeFMUstate, |inst| {
            if !inst.admit_state_call(Call::SerializeFMUstate) {
                return Status::Error;
            }
            let Some(saved) = owned_state(inst, state) else {
                return inst.refuse_call(
                    Call::SerializeFMUstate,
                    "FMUstate is not a live state of this instance",
                );
            };
            let data = match inst.serialize_state(saved) {
                Ok(d) => d,
                Err(status) => return status,
            };
            if size < data.len() {
                return inst.refuse_call(
                    Call::SerializeFMUstate,
                    &format!(
                        "buffer of {size} bytes is smaller than the state ({} bytes)",
                        data.len()
                    ),
                );
            }
            match slice_mut(bytes as *mut u8, data.len(), "serializedState[]") {
                Ok(out) => {
                    out.copy_from_slice(&data);
                    Status::Ok
                }
                Err(why) => inst.refuse_call(Call::SerializeFMUstate, &why),
            }
        })
    }
}

/// `fmi2DeSerializeFMUstate`: into the importer's existing state if it gives one.
///
/// # Safety
/// See the module documentation.
pub unsafe fn deserialize_fmu_state<M: Fmi2Model>(
    c: Component,
    bytes: *const c_char,
    size: usize,
    state: *mut FmuState,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::DeSerializeFMUstate, |inst| {
            if !inst.admit_state_call(Call::DeSerializeFMUstate) {
                return Status::Error;
            }
            if state.is_null() {
                return inst.refuse_call(Call::DeSerializeFMUstate, "FMUstate is NULL");
            }
            let data = match slice(bytes as *const u8, size, "serializedState[]") {
                Ok(d) => d,
                Err(why) => return inst.refuse_call(Call::DeSerializeFMUstate, &why),
            };
            let saved = match inst.deserialize_state(data) {
                Ok(s) => s,
                Err(status) => return status,
            };
            match owned_state(inst, *state) {
                Some(existing) => *existing = saved,
                None => *state = issue_state(inst, Box::new(saved)),
            }
            Status::Ok
        })
    }
}
