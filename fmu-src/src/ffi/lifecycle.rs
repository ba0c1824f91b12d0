//! Life cycle: instantiate, free, logging, experiment set-up, the mode changes, doStep.
use super::*;
use crate::error::GlueError;

/// # Safety
/// FMI 2.0 fmi2Instantiate contract.
pub unsafe fn instantiate<M: FmuModel>(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    quiet_panics();
    // SAFETY: NULL or the host's callback struct, valid for the instance's life.
    let host = unsafe { host_logger(functions) };
    let r = catch_unwind(AssertUnwindSafe(|| {
        let Some((logger, env)) = host else {
            return std::ptr::null_mut();
        };
        if instanceName.is_null() {
            // SAFETY: logger and env come from the host's callback struct.
            unsafe {
                call_logger(
                    logger,
                    env,
                    c"",
                    Status::Error,
                    "logStatusError",
                    "fmi2Instantiate: instanceName is NULL or empty",
                )
            };
            return std::ptr::null_mut();
        }
        // SAFETY: FMI strings are NUL-terminated; the read stops after MAX_NAME_BYTES.
        let Ok(name) = (unsafe { bounded_str(instanceName, MAX_NAME_BYTES) }) else {
            // SAFETY: call_logger needs the host's logger and environment: `logger`
            // and `env` come from `functions` via host_logger, the fmi2CallbackFunctions that the
            // fmi2Instantiate contract makes valid.
            unsafe {
                call_logger(logger, env, c"", Status::Error, "logStatusError", &format!("fmi2Instantiate: instanceName is longer than the {MAX_NAME_BYTES} bytes accepted"))
            };
            return std::ptr::null_mut();
        };
        let name = Some(name.to_string_lossy().into_owned());
        let log_now = |name: &str, msg: &str| {
            let n = c_text(name);
            // SAFETY: logger and env come from the host's callback struct.
            unsafe { call_logger(logger, env, &n, Status::Error, "logStatusError", msg) };
        };
        let Some(name) = name.filter(|n| !n.is_empty()) else {
            log_now("", "fmi2Instantiate: instanceName is NULL or empty");
            return std::ptr::null_mut();
        };
        // SAFETY: opt_str dereferences `fmuGUID` only when non-NULL, and the
        // fmi2Instantiate contract makes it NULL or a NUL-terminated string (NULL refused below).
        let Some(guid) = (unsafe { opt_str(fmuGUID) }) else {
            log_now(&name, "fmi2Instantiate: fmuGUID is NULL");
            return std::ptr::null_mut();
        };
        let resources = if fmuResourceLocation.is_null() {
            None
        } else {
            // SAFETY: as above; the read stops after MAX_RESOURCE_LOCATION_BYTES.
            match unsafe { bounded_str(fmuResourceLocation, MAX_RESOURCE_LOCATION_BYTES) } {
                Ok(r) => Some(r.to_string_lossy().into_owned()),
                Err(()) => {
                    log_now(&name, &format!("fmi2Instantiate: fmuResourceLocation is longer than the {MAX_RESOURCE_LOCATION_BYTES} bytes accepted"));
                    return std::ptr::null_mut();
                }
            }
        };
        if fmuType != FMI2_COSIMULATION && fmuType != FMI2_MODEL_EXCHANGE {
            log_now(&name, &format!("fmi2Instantiate: fmuType {fmuType} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"));
            return std::ptr::null_mut();
        }
        let cname = c_text(&name);
        let sink = Box::new(move |st: Status, cat: &str, msg: &str| {
            // SAFETY: the host keeps its logger and environment valid while the instance lives.
            unsafe { call_logger(logger, env, &cname, st, cat, msg) }
        });
        match Instance::<M>::new(
            &name,
            &guid.to_string_lossy(),
            fmuType == FMI2_COSIMULATION,
            resources,
            loggingOn != fmi2False,
            sink,
        ) {
            Ok(inst) => Box::into_raw(Box::new(inst)) as fmi2Component,
            Err(msg) => {
                log_now(&name, &msg);
                std::ptr::null_mut()
            }
        }
    }));
    r.unwrap_or_else(|p| {
        // a panic while building the variable table or the model's start state: say so
        // (a table that panics was shipped with a description it no longer matches)
        let what = panic_text(&*p);
        let _ = catch_unwind(AssertUnwindSafe(|| {
            if let Some((logger, env)) = host {
                let msg = format!(
                    "fmi2Instantiate: {} could not be instantiated: the model panicked while building its variable table or start state ({what})",
                    M::info().model_identifier
                );
                // SAFETY: logger and env come from the host's callback struct.
                unsafe {
                    call_logger(logger, env, c"", Status::Fatal, "logStatusFatal", &msg)
                };
            }
        }));
        std::ptr::null_mut()
    })
}

/// # Safety
/// `c` is NULL or a live component of this library; it is invalid afterwards.
pub unsafe fn free_instance<M: FmuModel>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: a Box<Instance<M>> leaked by instantiate, freed exactly once (host contract).
    let b = unsafe { Box::from_raw(c as *mut Instance<M>) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(b)));
}

/// # Safety
/// FMI 2.0 contract: `categories` holds `n` strings when `n > 0`.
pub unsafe fn set_debug_logging<M: FmuModel>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: guard derefs `c`, live by the FMI contract; array_args returns unless n > 0 and
    // `categories` is non-NULL, so `categories` is read as the n strings # Safety promises, each
    // given to opt_str, which refuses NULL and relies on the others being NUL-terminated.
    unsafe {
        guard::<M>(c, "fmi2SetDebugLogging", |inst| {
            match array_args(
                inst,
                Op::SetDebugLogging,
                n,
                &[("categories", categories.is_null())],
            ) {
                Err(s) => return s,
                Ok(false) => return inst.set_debug_logging(on != fmi2False, &[]),
                Ok(true) => {}
            }
            let ptrs = std::slice::from_raw_parts(categories, n);
            let mut names = Vec::with_capacity(n);
            for (i, &p) in ptrs.iter().enumerate() {
                match opt_str(p) {
                    None => {
                        return inst.report(GlueError::invalid(
                            Op::SetDebugLogging,
                            format!("category {i} is NULL"),
                        ))
                    }
                    Some(s) => names.push(s.to_string_lossy().into_owned()),
                }
            }
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            inst.set_debug_logging(on != fmi2False, &refs)
        })
    }
}

/// # Safety
/// `c` as in [`guard`].
pub unsafe fn setup_experiment<M: FmuModel>(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    // SAFETY: guard's NULL check and dereference of `c` is the only unsafe step; # Safety demands
    // `c` be NULL or a live instance, and `tolerance`, `startTime`, `stopTime` are passed by value.
    unsafe {
        guard::<M>(c, "fmi2SetupExperiment", |inst| {
            inst.setup_experiment(
                (toleranceDefined != fmi2False).then_some(tolerance),
                startTime,
                (stopTimeDefined != fmi2False).then_some(stopTime),
            )
        })
    }
}

/// # Safety
/// `c` as in [`guard`].
pub unsafe fn simple<M: FmuModel>(
    c: fmi2Component,
    func: &'static str,
    f: fn(&mut Instance<M>) -> Status,
) -> fmi2Status {
    // SAFETY: guard NULL-checks and derefs `c` (NULL or a live instance per # Safety) and runs the
    // safe fn `f` on it; no other pointer is involved.
    unsafe { guard::<M>(c, func, f) }
}

/// # Safety
/// `c` as in [`guard`].
pub unsafe fn do_step<M: FmuModel>(
    c: fmi2Component,
    cp: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: guard NULL-checks and derefs `c` (NULL or a live instance per # Safety); `cp` and
    // `h` are plain values and the closure reads no host pointer.
    unsafe { guard::<M>(c, "fmi2DoStep", |inst| inst.do_step(cp, h)) }
}
