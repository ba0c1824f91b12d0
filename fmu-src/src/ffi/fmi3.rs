//! The FMI 3.0 C ABI: thin shells over the same core as FMI 2.0's, with FMI 3.0's
//! arguments (arrays of values per reference, `bool` booleans, the non-variadic logger),
//! its table of allowed states and its names in every message ([`crate::fmi3`]).
use super::*;
use crate::error::GlueError;
use crate::fmi3::{Fmi3Fn, IntermediateCall, IntermediateUpdate};
use crate::lifecycle::{FmiState, Interface};
use std::rc::Rc;

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Boolean = bool;
pub type fmi3String = *const c_char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const u8;
pub type fmi3Status = c_int;
/// fmi3LogMessageCallback (non-variadic in FMI 3.0).
pub type fmi3LogMessageFn =
    unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);
pub type fmi3LogMessageCallback = Option<fmi3LogMessageFn>;

/// fmi3IntermediateUpdateCallback.
/// The two results are written by the host as C `bool`s: taken as bytes here.
pub type fmi3IntermediateUpdateFn = unsafe extern "C" fn(
    fmi3InstanceEnvironment,
    f64,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *mut u8,
    *mut f64,
);

pub type fmi3IntermediateUpdateCallback = Option<fmi3IntermediateUpdateFn>;

/// The Co-Simulation arguments of fmi3InstantiateCoSimulation, read and checked by
/// [`instantiate_cs3`] before the instance exists.
pub struct CsArguments {
    event_mode_used: bool,
    early_return_allowed: bool,
    hook: Option<IntermediateUpdate>,
    required: Vec<u32>,
}

/// # Safety
/// `logger` is the host's fmi3LogMessageCallback, `env` its instanceEnvironment.
unsafe fn call_logger3(
    logger: fmi3LogMessageFn,
    env: fmi3InstanceEnvironment,
    status: Status,
    category: &str,
    msg: &str,
) {
    let cat = c_text(category);
    let text = c_text(msg);
    // SAFETY: both are live NUL-terminated strings for the duration of the call.
    unsafe { logger(env, status as fmi3Status, cat.as_ptr(), text.as_ptr()) }
}

/// Logs `msg` to the host's logger, if it gave one, where no instance exists (a refused
/// instantiation); a panic in the host's logger stays on this side.
fn log_without_instance(
    logger: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    status: Status,
    msg: &str,
) {
    let Some(l) = logger else { return };
    let category = if status == Status::Fatal {
        "logStatusFatal"
    } else {
        "logStatusError"
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the host's logger and environment, valid for the call.
        unsafe { call_logger3(l, env, status, category, msg) }
    }));
}

pub extern "C" fn get_version3() -> *const c_char {
    c"3.0".as_ptr()
}

/// # Safety
/// FMI 3.0 fmi3Instantiate{ModelExchange,CoSimulation} contract.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate3<M: FmuModel>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    interface: Interface,
    cs: Option<CsArguments>,
) -> fmi3Instance {
    quiet_panics();
    let event_mode_used = cs.as_ref().is_some_and(|c| c.event_mode_used);
    let func = match interface {
        Interface::CoSimulation => "fmi3InstantiateCoSimulation",
        Interface::ModelExchange => "fmi3InstantiateModelExchange",
    };
    let r = catch_unwind(AssertUnwindSafe(|| {
        let say =
            |msg: &str| log_without_instance(logMessage, instanceEnvironment, Status::Error, msg);
        if instanceName.is_null() {
            say(&format!("{func}: instanceName is NULL"));
            return std::ptr::null_mut();
        }
        // SAFETY: FMI strings are NUL-terminated; the reads stop at the bounds.
        let Ok(name) = (unsafe { bounded_str(instanceName, MAX_NAME_BYTES) }) else {
            say(&format!(
                "{func}: instanceName is longer than the {MAX_NAME_BYTES} bytes accepted"
            ));
            return std::ptr::null_mut();
        };
        let name = name.to_string_lossy().into_owned();
        if name.is_empty() {
            say(&format!("{func}: instanceName is empty"));
            return std::ptr::null_mut();
        }
        // SAFETY: opt_str dereferences `instantiationToken` only when non-NULL; the fmi3Instantiate
        // contract (# Safety) makes it NULL or a NUL-terminated string, as opt_str requires.
        let Some(token) = (unsafe { opt_str(instantiationToken) }) else {
            say(&format!("{func}: instantiationToken is NULL"));
            return std::ptr::null_mut();
        };
        let resources = if resourcePath.is_null() {
            None
        } else {
            // SAFETY: `resourcePath` is non-NULL (tested just above) and NUL-terminated
            // by the FMI 3.0 contract, as bounded_str requires, which reads at most
            // MAX_RESOURCE_LOCATION_BYTES + 1 bytes of it.
            match unsafe { bounded_str(resourcePath, MAX_RESOURCE_LOCATION_BYTES) } {
                Ok(r) => Some(r.to_string_lossy().into_owned()),
                Err(()) => {
                    say(&format!("{func}: resourcePath is longer than the {MAX_RESOURCE_LOCATION_BYTES} bytes accepted"));
                    return std::ptr::null_mut();
                }
            }
        };
        let env = instanceEnvironment;
        let sink: crate::logging::LogSink = match logMessage {
            Some(l) => Box::new(move |st: Status, cat: &str, msg: &str| {
                // SAFETY: the host keeps its logger and environment valid while the instance lives.
                unsafe { call_logger3(l, env, st, cat, msg) }
            }),
            None => Box::new(|_, _, _| {}),
        };
        match Instance::<M>::new3(
            &name,
            &token.to_string_lossy(),
            interface,
            event_mode_used,
            resources,
            loggingOn,
            sink,
        )
        .and_then(|mut inst| {
            if let Some(cs) = cs {
                inst.take_cs_arguments(cs.early_return_allowed, cs.hook, &cs.required)?;
            }
            Ok(inst)
        }) {
            Ok(inst) => Box::into_raw(Box::new(inst)) as fmi3Instance,
            Err(msg) => {
                say(&msg);
                std::ptr::null_mut()
            }
        }
    }));
    r.unwrap_or_else(|p| {
        let msg = format!(
            "{func}: {} could not be instantiated: the model panicked while building its variable table or start state ({})",
            M::info().model_identifier,
            panic_text(&*p)
        );
        log_without_instance(logMessage, instanceEnvironment, Status::Fatal, &msg);
        std::ptr::null_mut()
    })
}

/// # Safety
/// FMI 3.0 fmi3InstantiateScheduledExecution contract: refused (not supported).
pub unsafe fn instantiate_scheduled_execution3<M: FmuModel>(
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let msg = format!(
        "fmi3InstantiateScheduledExecution: {} does not support Scheduled Execution (no <ScheduledExecution> in its description)",
        M::info().model_identifier
    );
    log_without_instance(logMessage, instanceEnvironment, Status::Error, &msg);
    std::ptr::null_mut()
}

/// # Safety
/// FMI 3.0 contract: `categories` holds `n` strings when `n > 0`.
pub unsafe fn set_debug_logging3<M: FmuModel>(
    c: fmi3Instance,
    on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: forwarded contract (the FMI 2.0 function reads the same arguments).
    unsafe { set_debug_logging::<M>(c, on as fmi2Boolean, n, categories) }
}

/// # Safety
/// `c` as in [`guard`].
pub unsafe fn enter_initialization_mode3<M: FmuModel>(
    c: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: f64,
    startTime: f64,
    stopTimeDefined: fmi3Boolean,
    stopTime: f64,
) -> fmi3Status {
    // SAFETY: only guard's NULL check and dereference of `c`, which # Safety requires to be NULL or
    // a live instance; `tolerance`, `startTime` and `stopTime` are plain values.
    unsafe {
        guard::<M>(c, "fmi3EnterInitializationMode", |inst| {
            let s = inst.setup_experiment(
                toleranceDefined.then_some(tolerance),
                startTime,
                stopTimeDefined.then_some(stopTime),
            );
            if s != Status::Ok {
                return s;
            }
            inst.enter_initialization_mode()
        })
    }
}

/// Checks the counts and pointers of an FMI 3.0 array call; `Ok(vrs)` with the references.
///
/// # Safety
/// `vr` holds `nvr` references when `nvr > 0` and is non-NULL.
unsafe fn args3<'a, M: FmuModel>(
    inst: &mut Instance<M>,
    f2: Op,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values_null: bool,
    n_values: usize,
) -> Result<&'a [u32], Status> {
    let any = array_args(inst, f2, nvr, &[("valueReferences", vr.is_null())])?;
    if n_values > 0 && values_null {
        return Err(inst.report(GlueError::invalid(
            f2,
            format!("'values' is NULL while nValues is {n_values}"),
        )));
    }
    if n_values > (1 << 24) {
        return Err(inst.report(GlueError::invalid(
            f2,
            format!("nValues {n_values} is implausibly large"),
        )));
    }
    Ok(if any {
        // SAFETY: non-NULL and `nvr` long per the contract (checked above for nvr > 0).
        unsafe { std::slice::from_raw_parts(vr, nvr) }
    } else {
        &[]
    })
}

/// The FMI 3.0 getters of the types this FMU has: (vrs, nvr, values, nValues).
macro_rules! array_get3 {
    ($fn:ident, $f:ident, $f2:ident, $cty:ty, $rty:ty, $zero:expr, $method:ident, $conv:expr) => {
        /// # Safety
        /// FMI 3.0 contract: `vr` holds `nvr` references and `value` `n_values` values when
        /// those counts are non-zero.
        pub unsafe fn $fn<M: FmuModel>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            value: *mut $cty,
            n_values: usize,
        ) -> fmi3Status {
            // SAFETY: forwarded contract; slices are built only for non-zero counts and
            // non-NULL pointers.
            unsafe {
                guard::<M>(c, Fmi3Fn::$f.name(), |inst| {
                    let vrs = match args3(inst, Op::$f2, vr, nvr, value.is_null(), n_values) {
                        Ok(v) => v,
                        Err(s) => return s,
                    };
                    let mut tmp: Vec<$rty> = vec![$zero; n_values];
                    let s = inst.$method(vrs, &mut tmp);
                    if s == Status::Ok && n_values > 0 {
                        let out = std::slice::from_raw_parts_mut(value, n_values);
                        for (o, t) in out.iter_mut().zip(tmp) {
                            *o = $conv(t);
                        }
                    }
                    s
                })
            }
        }
    };
}

array_get3!(
    get_float64_3,
    GetFloat64,
    GetReal,
    f64,
    f64,
    0.0,
    get_float64,
    |x| x
);
array_get3!(
    get_int32_3,
    GetInt32,
    GetInteger,
    i32,
    i32,
    0,
    get_int32,
    |x| x
);
array_get3!(
    get_boolean_3,
    GetBoolean,
    GetBoolean,
    bool,
    bool,
    false,
    get_boolean3,
    |x| x
);

/// # Safety
/// FMI 3.0 contract: `vr` and `orders` hold `nvr` entries and `value` `n_values` values
/// when those counts are non-zero.
pub unsafe fn get_output_derivatives3<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    orders: *const i32,
    value: *mut f64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract; slices are built only for non-zero counts and non-NULL
    // pointers.
    unsafe {
        guard::<M>(c, Fmi3Fn::GetOutputDerivatives.name(), |inst| {
            let vrs = match args3(
                inst,
                Op::GetRealOutputDerivatives,
                vr,
                nvr,
                value.is_null(),
                n_values,
            ) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if nvr > 0 && orders.is_null() {
                return inst.report(GlueError::invalid(
                    Fmi3Fn::GetOutputDerivatives,
                    format!("'orders' is NULL while nValueReferences is {nvr}"),
                ));
            }
            let orders: &[i32] = if nvr > 0 {
                std::slice::from_raw_parts(orders, nvr)
            } else {
                &[]
            };
            let mut tmp = vec![0.0; n_values];
            let s = inst.output_derivatives3(vrs, orders, &mut tmp);
            if s == Status::Ok && n_values > 0 {
                std::slice::from_raw_parts_mut(value, n_values).copy_from_slice(&tmp);
            }
            s
        })
    }
}

/// # Safety
/// FMI 3.0 contract; the returned strings stay valid until the next fmi3GetString.
pub unsafe fn get_string_3<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: guard derefs `c`, live by the FMI contract; args3 refuses NULL `vr` for
    // nvr > 0 and NULL `value` for n_values > 0, so lend_strings writes n_values pointers to
    // `value` only when the contract gives it room for them (none for n_values == 0).
    unsafe {
        guard::<M>(c, "fmi3GetString", |inst| {
            let vrs = match args3(inst, Op::GetString, vr, nvr, value.is_null(), n_values) {
                Ok(v) => v,
                Err(s) => return s,
            };
            let mut tmp = vec![String::new(); n_values];
            let s = inst.get_string3(vrs, &mut tmp);
            if s == Status::Ok {
                lend_strings(inst, &tmp, value);
            }
            s
        })
    }
}

/// The FMI 3.0 setters of the types this FMU has.
macro_rules! array_set3 {
    ($fn:ident, $f:ident, $f2:ident, $cty:ty, $method:ident, $conv:expr) => {
        /// # Safety
        /// FMI 3.0 contract: `vr` holds `nvr` references and `value` `n_values` values when
        /// those counts are non-zero.
        pub unsafe fn $fn<M: FmuModel>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            value: *const $cty,
            n_values: usize,
        ) -> fmi3Status {
            // SAFETY: forwarded contract; slices are built only for non-zero counts and
            // non-NULL pointers.
            unsafe {
                guard::<M>(c, Fmi3Fn::$f.name(), |inst| {
                    let vrs = match args3(inst, Op::$f2, vr, nvr, value.is_null(), n_values) {
                        Ok(v) => v,
                        Err(s) => return s,
                    };
                    let vals: Vec<_> = if n_values > 0 {
                        std::slice::from_raw_parts(value, n_values)
                            .iter()
                            .map($conv)
                            .collect()
                    } else {
                        Vec::new()
                    };
                    inst.$method(vrs, &vals)
                })
            }
        }
    };
}

array_set3!(
    set_float64_3,
    SetFloat64,
    SetReal,
    f64,
    set_float64,
    |x: &f64| *x
);
array_set3!(
    set_int32_3,
    SetInt32,
    SetInteger,
    i32,
    set_int32,
    |x: &i32| *x
);
// host booleans are read as bytes (any non-zero is true): a byte other than 0 or 1 read
// as a Rust bool would be undefined behaviour
array_set3!(
    set_boolean_3,
    SetBoolean,
    SetBoolean,
    u8,
    set_boolean3,
    |x: &u8| *x != 0
);

/// # Safety
/// FMI 3.0 contract: `vr` and `value` hold their counts when those are non-zero.
pub unsafe fn set_string_3<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: guard derefs `c`, live by the FMI contract; args3 refuses NULL `vr`/`value`
    // for non-zero nvr/n_values, so read_host_strings reads n_values pointers from `value` only
    // where the contract promises them, and refuses NULL or overlong strings among them.
    unsafe {
        guard::<M>(c, "fmi3SetString", |inst| {
            let vrs = match args3(inst, Op::SetString, vr, nvr, value.is_null(), n_values) {
                Ok(v) => v,
                Err(s) => return s,
            };
            match read_host_strings(value, n_values) {
                Ok(vals) => inst.set_string3(vrs, &vals),
                Err(why) => inst.report(GlueError::invalid(Op::SetString, why)),
            }
        })
    }
}

/// # Safety
/// FMI 3.0 contract: `vr` holds `nvr` references when `nvr > 0`.
pub unsafe fn no_variables3<M: FmuModel>(
    c: fmi3Instance,
    f: Fmi3Fn,
    type_name: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract; the slice is built only for nvr > 0 and non-NULL.
    unsafe {
        guard::<M>(c, f.name(), |inst| {
            if nvr > (1 << 24) {
                if let Err(s) = inst.allowed3(f) {
                    return s;
                }
                return inst.fail(
                    Status::Error,
                    &format!("{}{type_name}: count {nvr} is implausibly large", f.name()),
                );
            }
            if nvr > 0 && vr.is_null() {
                if let Err(s) = inst.allowed3(f) {
                    return s;
                }
                return inst.fail(
                    Status::Error,
                    &format!(
                        "{}{type_name}: 'valueReferences' is NULL while the count is {nvr}",
                        f.name()
                    ),
                );
            }
            let vrs: &[u32] = if nvr > 0 {
                std::slice::from_raw_parts(vr, nvr)
            } else {
                &[]
            };
            inst.no_variables_of(f, type_name, vrs)
        })
    }
}

/// # Safety
/// `c` as in [`guard`].
pub unsafe fn unsupported3<M: FmuModel>(
    c: fmi3Instance,
    f: Fmi3Fn,
    why: &'static str,
) -> fmi3Status {
    // SAFETY: guard NULL-checks and derefs `c`, NULL or a live FMI 3.0 instance by # Safety; the
    // closure only checks the state and reports, touching no host pointer.
    unsafe {
        guard::<M>(c, f.name(), |inst| {
            if let Err(s) = inst.allowed3(f) {
                return s;
            }
            inst.report(GlueError::Unsupported {
                func: f.into(),
                why: why.into(),
            })
        })
    }
}

/// # Safety
/// FMI 3.0 contract: the arrays hold their counts when those are non-zero.
#[allow(clippy::too_many_arguments)]
pub unsafe fn derivative3<M: FmuModel>(
    c: fmi3Instance,
    adjoint: bool,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const f64,
    n_seed: usize,
    sensitivity: *mut f64,
    n_sensitivity: usize,
) -> fmi3Status {
    let f = if adjoint {
        Fmi3Fn::GetAdjointDerivative
    } else {
        Fmi3Fn::GetDirectionalDerivative
    };
    // SAFETY: forwarded contract; slices are built only for non-zero counts and non-NULL
    // pointers.
    unsafe {
        guard::<M>(c, f.name(), |inst| {
            if let Err(s) = inst.allowed3(f) {
                return s;
            }
            if !inst.provides_directional_derivative() {
                return inst.fail(
                    Status::Error,
                    &format!("{} is not supported: providesDirectionalDerivative=\"false\" for this model", f.name()),
                );
            }
            for (name, n, null) in [
                ("unknowns", n_unknowns, unknowns.is_null()),
                ("knowns", n_knowns, knowns.is_null()),
                ("seed", n_seed, seed.is_null()),
                ("sensitivity", n_sensitivity, sensitivity.is_null()),
            ] {
                if n > 0 && null {
                    return inst.fail(
                        Status::Error,
                        &format!("{}: '{name}' is NULL while its count is {n}", f.name()),
                    );
                }
                if n > (1 << 24) {
                    return inst.fail(
                        Status::Error,
                        &format!("{}: count {n} of '{name}' is implausibly large", f.name()),
                    );
                }
            }
            let sl = |p: *const u32, n: usize| {
                if n > 0 {
                    std::slice::from_raw_parts(p, n)
                } else {
                    &[][..]
                }
            };
            let (u, k) = (sl(unknowns, n_unknowns), sl(knowns, n_knowns));
            let sd: &[f64] = if n_seed > 0 {
                std::slice::from_raw_parts(seed, n_seed)
            } else {
                &[]
            };
            let mut out = vec![0.0; n_sensitivity];
            let s = if adjoint {
                inst.adjoint3(u, k, sd, &mut out)
            } else {
                inst.directional3(u, k, sd, &mut out)
            };
            if s == Status::Ok && n_sensitivity > 0 {
                std::slice::from_raw_parts_mut(sensitivity, n_sensitivity).copy_from_slice(&out);
            }
            s
        })
    }
}

/// # Safety
/// FMI 3.0 contract: the flags and the time point to writable values.
#[allow(clippy::too_many_arguments)]
pub unsafe fn update_discrete_states3<M: FmuModel>(
    c: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut f64,
) -> fmi3Status {
    // SAFETY: forwarded contract; every pointer is checked before it is written.
    unsafe {
        guard::<M>(c, "fmi3UpdateDiscreteStates", |inst| {
            if let Err(s) = inst.allowed3(Fmi3Fn::UpdateDiscreteStates) {
                return s;
            }
            for (name, null) in [
                (
                    "discreteStatesNeedUpdate",
                    discreteStatesNeedUpdate.is_null(),
                ),
                ("terminateSimulation", terminateSimulation.is_null()),
                (
                    "nominalsOfContinuousStatesChanged",
                    nominalsOfContinuousStatesChanged.is_null(),
                ),
                (
                    "valuesOfContinuousStatesChanged",
                    valuesOfContinuousStatesChanged.is_null(),
                ),
                ("nextEventTimeDefined", nextEventTimeDefined.is_null()),
                ("nextEventTime", nextEventTime.is_null()),
            ] {
                if null {
                    return inst.report(GlueError::invalid(
                        crate::fmi3::Fmi3Fn::UpdateDiscreteStates,
                        format!("'{name}' is NULL"),
                    ));
                }
            }
            match inst.new_discrete_states() {
                Err(s) => s,
                Ok(u) => {
                    *discreteStatesNeedUpdate = u.new_discrete_states_needed;
                    *terminateSimulation = u.terminate_simulation;
                    *nominalsOfContinuousStatesChanged = u.nominals_of_continuous_states_changed;
                    *valuesOfContinuousStatesChanged = u.values_of_continuous_states_changed;
                    *nextEventTimeDefined = u.next_event_time.is_some();
                    *nextEventTime = u.next_event_time.unwrap_or(0.0);
                    Status::Ok
                }
            }
        })
    }
}

/// # Safety
/// FMI 3.0 contract: the flags point to writable values.
pub unsafe fn completed_integrator_step3<M: FmuModel>(
    c: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    // SAFETY: forwarded contract; the flags are written only when non-NULL.
    unsafe {
        guard::<M>(c, "fmi3CompletedIntegratorStep", |inst| {
            if let Err(s) = inst.allowed3(Fmi3Fn::CompletedIntegratorStep) {
                return s;
            }
            if enterEventMode.is_null() || terminateSimulation.is_null() {
                return inst.report(GlueError::invalid(
                    crate::fmi3::Fmi3Fn::CompletedIntegratorStep,
                    "a flag pointer is NULL",
                ));
            }
            match inst.completed_integrator_step() {
                Err(s) => s,
                Ok((event, terminate)) => {
                    *enterEventMode = event;
                    *terminateSimulation = terminate;
                    Status::Ok
                }
            }
        })
    }
}

/// # Safety
/// FMI 3.0 contract: `n` points to a writable size.
pub unsafe fn get_number3<M: FmuModel>(c: fmi3Instance, f: Fmi3Fn, n: *mut usize) -> fmi3Status {
    // SAFETY: forwarded contract; `n` is written only when non-NULL.
    unsafe {
        guard::<M>(c, f.name(), |inst| {
            if let Err(s) = inst.allowed3(f) {
                return s;
            }
            if n.is_null() {
                return inst.fail(
                    Status::Error,
                    &format!("{}: the count pointer is NULL", f.name()),
                );
            }
            *n = if f == Fmi3Fn::GetNumberOfContinuousStates {
                inst.state_count()
            } else {
                M::EVENT_INDICATORS
            };
            Status::Ok
        })
    }
}

/// # Safety
/// FMI 3.0 fmi3DoStep contract: `c` is NULL or a live instance; the four output pointers
/// are NULL (refused) or writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step3<M: FmuModel>(
    c: fmi3Instance,
    currentCommunicationPoint: f64,
    communicationStepSize: f64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut f64,
) -> fmi3Status {
    const NAME: &str = "fmi3DoStep";
    let nulls = [
        ("eventHandlingNeeded", eventHandlingNeeded.is_null()),
        ("terminateSimulation", terminateSimulation.is_null()),
        ("earlyReturn", earlyReturn.is_null()),
        ("lastSuccessfulTime", lastSuccessfulTime.is_null()),
    ];
    let mut step = None;
    // SAFETY: forwarded contract; each `guard` borrows the instance only for its own
    // closure, so the host's callback, called between them, may call the instance.
    let s = unsafe {
        guard::<M>(c, NAME, |inst| {
            match inst.begin_step3(currentCommunicationPoint, communicationStepSize, &nulls) {
                Ok(d) => {
                    step = Some(d);
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    };
    let Some(mut d) = step else {
        return s;
    };
    loop {
        let mut due = None;
        // SAFETY: as for the first guard: `c` stays live (the host can free it only inside
        // `hook`, where free_instance3 refuses in StepInProgress); no earlier borrow survives.
        let s = unsafe {
            guard::<M>(c, NAME, |inst| {
                let (s, call) = inst.step_piece(&mut d);
                due = call;
                s
            })
        };
        if !d.note(Status::from_c(s)) {
            break;
        }
        let Some((hook, call)) = due else { break };
        // the host's code, with no borrow of the instance alive
        let (requested, at) = hook(call);
        let mut over = false;
        // SAFETY: as for the first guard; `hook` has returned, any call the host made on `c`
        // inside it had its own guard, now ended, and free_instance3 refused to free `c` meanwhile.
        let s = unsafe {
            guard::<M>(c, NAME, |inst| {
                let (s, stop) = inst.after_callback(&mut d, requested, at);
                over = stop;
                s
            })
        };
        if !d.note(Status::from_c(s)) || over {
            break;
        }
    }
    let worst = d.worst();
    let mut outcome = None;
    // SAFETY: as for the first guard: the step's last borrow of `c`, taken after the loop's guards
    // ended; the closure only hands the local `d` to finish_step3 and stores its outcome.
    let s = unsafe {
        guard::<M>(c, NAME, |inst| {
            outcome = Some(inst.finish_step3(d));
            Status::Ok
        })
    };
    if let Some(o) = outcome {
        // SAFETY: each pointer was checked non-NULL by begin_step3 (the step would not
        // have begun otherwise) and is writable by the contract.
        unsafe {
            *eventHandlingNeeded = o.event_handling_needed;
            *earlyReturn = o.early_return;
            *terminateSimulation = o.terminate_simulation;
            *lastSuccessfulTime = o.last_successful_time;
        }
    }
    worst.max(Status::from_c(s)) as fmi3Status
}

/// # Safety
/// FMI 3.0 contract: `c` is NULL or a live instance. Refused (the instance is not freed)
/// from inside the intermediate-update callback of a step in progress, which goes on using it.
pub unsafe fn free_instance3<M: FmuModel>(c: fmi3Instance) {
    // SAFETY: forwarded contract; the guard's borrow ends before the instance is freed.
    unsafe {
        let busy = guard::<M>(c, "fmi3FreeInstance", |inst| {
            if inst.state() == FmiState::StepInProgress {
                inst.fail(
                    Status::Error,
                    "fmi3FreeInstance: called from inside the intermediate-update callback of a fmi3DoStep in progress; the instance is not freed (free it after fmi3DoStep returns)",
                )
            } else {
                Status::Ok
            }
        });
        if busy == Status::Ok as fmi3Status {
            free_instance::<M>(c);
        }
    }
}

/// # Safety
/// FMI 3.0 fmi3InstantiateCoSimulation contract: `required` holds `n_required` references
/// when `n_required > 0`.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_cs3<M: FmuModel>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    required: *const fmi3ValueReference,
    n_required: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let required = if n_required == 0 {
        Vec::new()
    } else if required.is_null() || n_required > MAX_COUNT {
        let msg = format!("fmi3InstantiateCoSimulation: requiredIntermediateVariables is NULL or implausibly long while nRequiredIntermediateVariables is {n_required}");
        log_without_instance(logMessage, instanceEnvironment, Status::Error, &msg);
        return std::ptr::null_mut();
    } else {
        // SAFETY: the contract: `n_required` references, checked non-NULL.
        unsafe { std::slice::from_raw_parts(required, n_required) }.to_vec()
    };
    let cs = CsArguments {
        event_mode_used: eventModeUsed,
        early_return_allowed: earlyReturnAllowed,
        hook: intermediateUpdate.map(|callback| {
            let env = instanceEnvironment;
            Rc::new(move |call: IntermediateCall| {
                // the host writes its booleans as C bytes: read as bytes, never as a Rust bool
                let (mut requested, mut at) = (0u8, call.time);
                // SAFETY: the host keeps its callback and environment valid while the
                // instance lives; the two results point to locals of this frame.
                unsafe {
                    callback(
                        env,
                        call.time,
                        call.may_set_inputs,
                        true,
                        true,
                        call.may_return_early,
                        &mut requested,
                        &mut at,
                    )
                };
                (requested != 0, at)
            }) as IntermediateUpdate
        }),
        required,
    };
    // SAFETY: instantiate3's # Safety is the fmi3InstantiateCoSimulation contract we run
    // under: `instanceName`, `instantiationToken`, `resourcePath` NULL or NUL-terminated, and
    // `logMessage`/`instanceEnvironment` the host's; `required` is already copied above.
    unsafe {
        instantiate3::<M>(
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            instanceEnvironment,
            logMessage,
            Interface::CoSimulation,
            Some(cs),
        )
    }
}
