//! The status queries of a (never asynchronous) Co-Simulation step.
use super::*;
use crate::error::GlueError;

/// # Safety
/// `c` as in [`guard`]; `value` NULL or writable.
pub unsafe fn get_real_status<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: guard derefs `c`, live by the FMI contract; `*value` is written only in the arm after
    // the `value.is_null()` refusal, and # Safety makes a non-NULL `value` writable.
    unsafe {
        guard::<M>(c, "fmi2GetRealStatus", |inst| {
            match inst.get_real_status(kind) {
                Err(s) => s,
                Ok(_) if value.is_null() => {
                    inst.report(GlueError::invalid(Op::GetRealStatus, "value is NULL"))
                }
                Ok(v) => {
                    *value = v;
                    Status::Ok
                }
            }
        })
    }
}

/// # Safety
/// `c` as in [`guard`]; `value` NULL or writable.
pub unsafe fn get_boolean_status<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: as for get_real_status: guard derefs `c`, and the fmi2Boolean `*value`
    // is written only after the `value.is_null()` arm refused NULL (# Safety: NULL or writable).
    unsafe {
        guard::<M>(c, "fmi2GetBooleanStatus", |inst| {
            match inst.get_boolean_status(kind) {
                Err(s) => s,
                Ok(_) if value.is_null() => {
                    inst.report(GlueError::invalid(Op::GetBooleanStatus, "value is NULL"))
                }
                Ok(v) => {
                    *value = v as fmi2Boolean;
                    Status::Ok
                }
            }
        })
    }
}

/// # Safety
/// `c` as in [`guard`].
pub unsafe fn get_status_unsupported<M: FmuModel>(
    c: fmi2Component,
    f: Op,
    kind: fmi2StatusKind,
) -> fmi2Status {
    // SAFETY: guard NULL-checks and derefs `c` (# Safety: as in guard); `kind` is an integer and
    // the closure only reports that status kind as unsupported.
    unsafe {
        guard::<M>(c, f.fmi2_name(), |inst| {
            inst.get_status_unsupported(f, kind)
        })
    }
}
