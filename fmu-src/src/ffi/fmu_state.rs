//! FMU state: get, set, free, serialise and deserialise (every restored state validated).
use super::*;
use crate::error::GlueError;

/// # Safety
/// `state` is NULL, or points to NULL or to a state this library made.
pub unsafe fn get_fmu_state<M: FmuModel>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: guard derefs `c`, live by the FMI contract. `state` is dereferenced only after its
    // is_null test; `*state` is NULL (a new Box is stored) or, by # Safety, a state this library
    // made: its 16-byte tag is read as bytes and compared before it is taken as a Snapshot<M>.
    unsafe {
        guard::<M>(c, "fmi2GetFMUstate", |inst| {
            if let Err(s) = inst.allowed(Op::GetFmuState) {
                return s;
            }
            if state.is_null() {
                return inst.report(GlueError::invalid(Op::GetFmuState, "FMUstate is NULL"));
            }
            let snap = inst.snapshot();
            if (*state).is_null() {
                *state = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
            } else {
                // the tag first, read as bytes (the first field of every exporter's repr(C)
                // Snapshot): a state of another FMU is never taken as one of this model
                let tag = *(*state as *const [u8; 16]);
                if tag != inst.tag() {
                    return inst.report(GlueError::invalid(
                        Op::GetFmuState,
                        "*FMUstate is a state of another FMU",
                    ));
                }
                *(*state as *mut Snapshot<M>) = snap;
            }
            Status::Ok
        })
    }
}

/// Borrows a state made by this library, checking its tag.
///
/// # Safety
/// `state` is NULL or a state from fmi2GetFMUstate / fmi2DeSerializeFMUstate of an FMU
/// made by this exporter (all share the `repr(C)` layout with the tag first).
unsafe fn borrow_state<'a, M: FmuModel>(
    inst: &mut Instance<M>,
    func: &'static str,
    state: fmi2FMUstate,
) -> Result<&'a Snapshot<M>, Status> {
    let func = inst.name_of(func);
    if state.is_null() {
        return Err(inst.fail(Status::Error, &format!("{func}: FMUstate is NULL")));
    }
    // SAFETY: the tag is the first field of every exporter's repr(C) Snapshot.
    let tag = unsafe { *(state as *const [u8; 16]) };
    if tag != inst.tag() {
        return Err(inst.fail(
            Status::Error,
            &format!("{func}: the FMUstate belongs to another FMU or interface version"),
        ));
    }
    // SAFETY: same tag, hence same model type and layout.
    Ok(unsafe { &*(state as *const Snapshot<M>) })
}

/// # Safety
/// See [`borrow_state`].
pub unsafe fn set_fmu_state<M: FmuModel>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: guard derefs `c`, live by the FMI contract; `state` is read only through
    // borrow_state, which refuses NULL, checks the tag, and shares this function's # Safety.
    unsafe {
        guard::<M>(c, "fmi2SetFMUstate", |inst| {
            if let Err(s) = inst.allowed(Op::SetFmuState) {
                return s;
            }
            match borrow_state::<M>(inst, "fmi2SetFMUstate", state) {
                Err(s) => s,
                Ok(snap) => {
                    let snap = snap.clone();
                    match inst.restore(&snap) {
                        Ok(()) => Status::Ok,
                        Err(m) => inst.report(GlueError::invalid(
                            Op::SetFmuState,
                            format!("the state is refused and the instance is unchanged: {m}"),
                        )),
                    }
                }
            }
        })
    }
}

/// # Safety
/// `state` is NULL, or points to NULL or to a state made by this library.
pub unsafe fn free_fmu_state<M: FmuModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: guard derefs `c`, live by the FMI contract; `state`, `*state` are NULL-tested
    // first, borrow_state checks the tag, and by # Safety `*state` is a Box this library leaked,
    // freed here once and set to NULL, so a second fmi2FreeFMUstate is a no-op.
    unsafe {
        guard::<M>(c, "fmi2FreeFMUstate", |inst| {
            if let Err(s) = inst.allowed(Op::FreeFmuState) {
                return s;
            }
            if state.is_null() || (*state).is_null() {
                return Status::Ok;
            }
            if borrow_state::<M>(inst, "fmi2FreeFMUstate", *state).is_err() {
                return Status::Error;
            }
            drop(Box::from_raw(*state as *mut Snapshot<M>));
            *state = std::ptr::null_mut();
            Status::Ok
        })
    }
}

/// # Safety
/// See [`borrow_state`]; `size` is NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: guard derefs `c`, live by the FMI contract; `state` goes through borrow_state (NULL
    // and tag checked), and `*size` is written only after the `size.is_null()` test (# Safety: NULL
    // or writable).
    unsafe {
        guard::<M>(c, "fmi2SerializedFMUstateSize", |inst| {
            if let Err(s) = inst.allowed(Op::SerializedFmuStateSize) {
                return s;
            }
            if size.is_null() {
                return inst.report(GlueError::invalid(
                    Op::SerializedFmuStateSize,
                    "size is NULL",
                ));
            }
            let snap = match borrow_state::<M>(inst, "fmi2SerializedFMUstateSize", state) {
                Ok(s) => s,
                Err(s) => return s,
            };
            match state::serialize(snap, inst.guid()) {
                Ok(b) => {
                    *size = b.len();
                    Status::Ok
                }
                Err(m) => inst.report(GlueError::invalid(Op::SerializedFmuStateSize, m)),
            }
        })
    }
}

/// # Safety
/// See [`borrow_state`]; `bytes` holds `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: guard derefs `c`, live by the FMI contract; `state` goes through borrow_state;
    // blob.len() bytes are copied to `bytes` only after its NULL test and the `size < blob.len()`
    // refusal, and # Safety says `bytes` holds `size` writable bytes.
    unsafe {
        guard::<M>(c, "fmi2SerializeFMUstate", |inst| {
            if let Err(s) = inst.allowed(Op::SerializeFmuState) {
                return s;
            }
            let snap = match borrow_state::<M>(inst, "fmi2SerializeFMUstate", state) {
                Ok(s) => s,
                Err(s) => return s,
            };
            let blob = match state::serialize(snap, inst.guid()) {
                Ok(b) => b,
                Err(m) => return inst.report(GlueError::invalid(Op::SerializeFmuState, m)),
            };
            if bytes.is_null() {
                return inst.report(GlueError::invalid(
                    Op::SerializeFmuState,
                    "serializedState is NULL",
                ));
            }
            if size < blob.len() {
                return inst.report(GlueError::invalid(
                    Op::SerializeFmuState,
                    format!("buffer of {size} bytes, the state needs {}", blob.len()),
                ));
            }
            std::ptr::copy_nonoverlapping(blob.as_ptr(), bytes as *mut u8, blob.len());
            Status::Ok
        })
    }
}

/// # Safety
/// `bytes` holds `size` readable bytes; `state` is NULL, or points to NULL or to a state
/// made by this library.
pub unsafe fn deserialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: guard derefs `c`, live by the FMI contract; `bytes` is read as the `size` bytes of
    // # Safety only after the NULL/zero test; `state` is NULL-tested before `*state` is read, and a
    // non-NULL `*state` is tag-checked by borrow_state before the new snapshot is written over it.
    unsafe {
        guard::<M>(c, "fmi2DeSerializeFMUstate", |inst| {
            if let Err(s) = inst.allowed(Op::DeSerializeFmuState) {
                return s;
            }
            if state.is_null() {
                return inst.report(GlueError::invalid(
                    Op::DeSerializeFmuState,
                    "FMUstate is NULL",
                ));
            }
            if bytes.is_null() || size == 0 {
                return inst.report(GlueError::invalid(
                    Op::DeSerializeFmuState,
                    "serializedState is NULL or empty",
                ));
            }
            let blob = std::slice::from_raw_parts(bytes as *const u8, size);
            let snap = match state::deserialize::<M>(blob, inst.guid()) {
                Ok(s) => s,
                Err(m) => return inst.report(GlueError::invalid(Op::DeSerializeFmuState, m)),
            };
            if let Err(m) = inst.check_snapshot(&snap) {
                return inst.report(GlueError::invalid(
                    Op::DeSerializeFmuState,
                    format!("the state is refused: {m}"),
                ));
            }
            if (*state).is_null() {
                *state = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
            } else {
                match borrow_state::<M>(inst, "fmi2DeSerializeFMUstate", *state) {
                    Err(s) => return s,
                    Ok(_) => *(*state as *mut Snapshot<M>) = snap,
                }
            }
            Status::Ok
        })
    }
}
