//! Model Exchange: the modes, time and states, derivatives, event indicators, nominals.
use super::*;
use crate::error::GlueError;
use crate::lifecycle::Standard;

fn flag(b: bool) -> fmi2Boolean {
    if b {
        fmi2True
    } else {
        fmi2False
    }
}

/// # Safety
/// FMI 2.0 contract: `eventInfo` points to a writable fmi2EventInfo.
pub unsafe fn new_discrete_states<M: FmuModel>(
    c: fmi2Component,
    eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    // SAFETY: forwarded contract; the struct is written only when non-NULL.
    unsafe {
        guard::<M>(c, "fmi2NewDiscreteStates", |inst| {
            if let Err(s) = inst.allowed(Op::NewDiscreteStates) {
                return s;
            }
            if eventInfo.is_null() {
                return inst.report(GlueError::invalid(
                    Op::NewDiscreteStates,
                    "'eventInfo' is NULL",
                ));
            }
            match inst.new_discrete_states() {
                Err(s) => s,
                Ok(u) => {
                    let e = &mut *eventInfo;
                    e.newDiscreteStatesNeeded = flag(u.new_discrete_states_needed);
                    e.terminateSimulation = flag(u.terminate_simulation);
                    e.nominalsOfContinuousStatesChanged =
                        flag(u.nominals_of_continuous_states_changed);
                    e.valuesOfContinuousStatesChanged = flag(u.values_of_continuous_states_changed);
                    e.nextEventTimeDefined = flag(u.next_event_time.is_some());
                    e.nextEventTime = u.next_event_time.unwrap_or(0.0);
                    Status::Ok
                }
            }
        })
    }
}

/// # Safety
/// FMI 2.0 contract: the two flags point to writable fmi2Booleans.
pub unsafe fn completed_integrator_step<M: FmuModel>(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract; the flags are written only when non-NULL.
    unsafe {
        guard::<M>(c, "fmi2CompletedIntegratorStep", |inst| {
            if let Err(s) = inst.allowed(Op::CompletedIntegratorStep) {
                return s;
            }
            for (name, null) in [
                ("enterEventMode", enterEventMode.is_null()),
                ("terminateSimulation", terminateSimulation.is_null()),
            ] {
                if null {
                    return inst.report(GlueError::invalid(
                        Op::CompletedIntegratorStep,
                        format!("'{name}' is NULL"),
                    ));
                }
            }
            match inst.completed_integrator_step() {
                Err(s) => s,
                Ok((event, terminate)) => {
                    *enterEventMode = flag(event);
                    *terminateSimulation = flag(terminate);
                    Status::Ok
                }
            }
        })
    }
}

/// # Safety
/// `c` as in [`guard`].
pub unsafe fn set_time<M: FmuModel>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    // SAFETY: guard NULL-checks `c` and derefs it as the live instance # Safety requires; `time` is
    // a plain value and the closure reads no pointer.
    unsafe { guard::<M>(c, "fmi2SetTime", |inst| inst.set_time(time)) }
}

/// # Safety
/// FMI 2.0 contract: `x` holds `nx` values when `nx > 0`.
pub unsafe fn set_continuous_states<M: FmuModel>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract; the slice is built only for nx > 0 and a non-NULL pointer.
    unsafe {
        guard::<M>(c, "fmi2SetContinuousStates", |inst| {
            let arg = match inst.standard() {
                Standard::Fmi2 => "x",
                Standard::Fmi3 => "continuousStates",
            };
            match array_args(inst, Op::SetContinuousStates, nx, &[(arg, x.is_null())]) {
                Err(s) => s,
                Ok(false) => inst.set_continuous_states(&[]),
                Ok(true) => inst.set_continuous_states(std::slice::from_raw_parts(x, nx)),
            }
        })
    }
}

/// The Model Exchange array getters: checks, then the instance fills a scratch vector
/// that is copied out only on success.
macro_rules! me_getter {
    ($fn:ident, $f:ident, $arg:literal, $arg3:literal, $method:ident) => {
        /// # Safety
        /// FMI 2.0 contract: the array holds `n` values when `n > 0`.
        pub unsafe fn $fn<M: FmuModel>(
            c: fmi2Component,
            out: *mut fmi2Real,
            n: usize,
        ) -> fmi2Status {
            // SAFETY: forwarded contract; the slice is built only for n > 0 and a non-NULL
            // pointer.
            unsafe {
                guard::<M>(c, Op::$f.fmi2_name(), |inst| {
                    // the argument as the instance's standard names it
                    let arg = match inst.standard() {
                        Standard::Fmi2 => $arg,
                        Standard::Fmi3 => $arg3,
                    };
                    let any = match array_args(inst, Op::$f, n, &[(arg, out.is_null())]) {
                        Err(s) => return s,
                        Ok(any) => any,
                    };
                    let mut tmp = vec![0.0; n];
                    let s = inst.$method(&mut tmp);
                    if s == Status::Ok && any {
                        std::slice::from_raw_parts_mut(out, n).copy_from_slice(&tmp);
                    }
                    s
                })
            }
        }
    };
}

me_getter!(
    get_derivatives,
    GetDerivatives,
    "derivatives",
    "derivatives",
    get_derivatives
);
me_getter!(
    get_event_indicators,
    GetEventIndicators,
    "eventIndicators",
    "eventIndicators",
    get_event_indicators
);
me_getter!(
    get_continuous_states,
    GetContinuousStates,
    "x",
    "continuousStates",
    get_continuous_states
);
me_getter!(
    get_nominals_of_continuous_states,
    GetNominalsOfContinuousStates,
    "x_nominal",
    "nominals",
    get_nominals
);
