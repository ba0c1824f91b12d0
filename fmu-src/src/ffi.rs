//! The FMI 2.0 C ABI. The only module with `unsafe`.
#![deny(clippy::undocumented_unsafe_blocks)]
//!
//! [`export_fmu!`](crate::export_fmu) expands, in a `cdylib` crate, to the 34 FMI 2.0
//! Co-Simulation symbols; each is a thin shell around one of the generic functions here.
//! Each of those: checks the component pointer, runs the call inside `catch_unwind`
//! (a panic poisons the instance and returns fmi2Fatal, never unwinds into the host),
//! checks the call is allowed in the current state, handles `n == 0` before touching a
//! pointer, refuses NULL arrays with a message, and only then builds slices.
#![allow(
    non_camel_case_types,
    non_snake_case,
    non_upper_case_globals,
    clippy::missing_safety_doc
)]

use crate::instance::{
    Fmi2Fn, Instance, MAX_NAME_BYTES, MAX_RESOURCE_LOCATION_BYTES, MAX_STRING_BYTES,
};
use crate::model::{FmuModel, Status};
use crate::state::{self, Snapshot};
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2String = *const c_char;
pub type fmi2Byte = c_char;
pub type fmi2Status = c_int;
pub type fmi2Type = c_int;
pub type fmi2StatusKind = c_int;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;
const FMI2_COSIMULATION: fmi2Type = 1;
/// Counts above this are refused as implausible (no model has 16 M variables).
const MAX_COUNT: usize = 1 << 24;

/// The host's logger function (the standard's fmi2CallbackLogger, when given).
pub type fmi2LoggerFn = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);
pub type fmi2CallbackLogger = Option<fmi2LoggerFn>;

#[repr(C)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub freeMemory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub stepFinished: Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

const FMI_ERROR: fmi2Status = Status::Error as fmi2Status;
const FMI_FATAL: fmi2Status = Status::Fatal as fmi2Status;

/// Text safe for a C string and for hosts that run it through printf again: no NUL,
/// at most 1000 bytes (fmpy formats into a 2048-byte buffer).
fn c_text(s: &str) -> CString {
    let mut t: String = s.chars().map(|c| if c == '\0' { ' ' } else { c }).collect();
    if t.len() > 1000 {
        let mut cut = 1000;
        while !t.is_char_boundary(cut) {
            cut -= 1;
        }
        t.truncate(cut);
        t.push('…');
    }
    CString::new(t).unwrap_or_default()
}

/// Calls the host's variadic logger with `"%s"` as the format and the message as its
/// argument, so a `%` in a message or name cannot be read as a conversion.
///
/// # Safety
/// `logger` must be the host's fmi2CallbackLogger and `env` its componentEnvironment.
unsafe fn call_logger(
    logger: fmi2LoggerFn,
    env: fmi2ComponentEnvironment,
    name: &CStr,
    status: Status,
    category: &str,
    msg: &str,
) {
    let cat = c_text(category);
    let text = c_text(msg);
    // SAFETY: every pointer is a live NUL-terminated string for the duration of the call;
    // the format "%s" consumes exactly the one variadic argument passed.
    unsafe {
        logger(
            env,
            name.as_ptr(),
            status as fmi2Status,
            cat.as_ptr(),
            c"%s".as_ptr(),
            text.as_ptr(),
        );
    }
}

/// # Safety
/// `p` is NULL or a NUL-terminated string.
unsafe fn opt_str<'a>(p: *const c_char) -> Option<&'a CStr> {
    if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL and NUL-terminated per the caller's contract (FMI strings).
        Some(unsafe { CStr::from_ptr(p) })
    }
}

/// The NUL-terminated string at `p`, read no further than `max` bytes: `Err(())` when
/// no NUL comes within them, so an overlong string is refused without being scanned
/// to its end.
///
/// # Safety
/// `p` is non-NULL and points to a NUL-terminated string (FMI strings).
unsafe fn bounded_str<'a>(p: *const c_char, max: usize) -> Result<&'a CStr, ()> {
    let mut n = 0;
    // SAFETY: reading byte by byte up to and including the terminating NUL, which the
    // caller's contract guarantees exists; the loop stops at the NUL or after `max`.
    unsafe {
        while *p.add(n) != 0 {
            if n == max {
                return Err(());
            }
            n += 1;
        }
        Ok(CStr::from_bytes_with_nul_unchecked(
            std::slice::from_raw_parts(p as *const u8, n + 1),
        ))
    }
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `f` on the instance behind `c` inside the panic firewall.
///
/// # Safety
/// `c` is NULL or a component returned by this library's fmi2Instantiate and not freed.
unsafe fn guard<M: FmuModel>(
    c: fmi2Component,
    func: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> fmi2Status {
    if c.is_null() {
        return FMI_ERROR;
    }
    // SAFETY: per the contract, a live Box<Instance<M>> leaked by instantiate; the host
    // calls one instance from one thread at a time (FMI 2.0 §2.1.3).
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    match catch_unwind(AssertUnwindSafe(|| {
        let s = f(&mut *inst);
        inst.trace(|| format!("{func} -> {s:?}"));
        s
    })) {
        Ok(s) => s as fmi2Status,
        Err(p) => {
            let what = panic_text(&*p);
            let _ = catch_unwind(AssertUnwindSafe(|| inst.poison(func, &what)));
            FMI_FATAL
        }
    }
}

/// Checks state, count and pointers of an array call; `Ok(None)` for a zero count.
fn array_args<M: FmuModel>(
    inst: &mut Instance<M>,
    f: Fmi2Fn,
    n: usize,
    ptrs: &[(&str, bool)],
) -> Result<bool, Status> {
    inst.allowed(f)?;
    let func = f.name();
    if n == 0 {
        return Ok(false);
    }
    if n > MAX_COUNT {
        return Err(inst.fail(
            Status::Error,
            &format!("{func}: count {n} is implausibly large"),
        ));
    }
    for (name, is_null) in ptrs {
        if *is_null {
            return Err(inst.fail(
                Status::Error,
                &format!("{func}: '{name}' is NULL while the count is {n}"),
            ));
        }
    }
    Ok(true)
}

pub extern "C" fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub extern "C" fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// Panics inside this library are reported through the host's logger (by the guard),
/// not printed on the host's stderr: the library's own panic hook is silenced once.
/// The hook belongs to this library's copy of std, so the host's panics are untouched.
fn quiet_panics() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| std::panic::set_hook(Box::new(|_| {})));
}

/// The host's logger and its environment from the callback struct, if it gave one.
///
/// # Safety
/// `functions` is NULL or points to a valid `fmi2CallbackFunctions`.
unsafe fn host_logger(
    functions: *const fmi2CallbackFunctions,
) -> Option<(fmi2LoggerFn, fmi2ComponentEnvironment)> {
    if functions.is_null() {
        return None;
    }
    // SAFETY: non-NULL and valid per the contract.
    let cb = unsafe { &*functions };
    cb.logger.map(|l| (l, cb.componentEnvironment))
}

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
            // SAFETY: as above.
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
        // SAFETY: as above.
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
    // SAFETY: forwarded contract.
    unsafe {
        guard::<M>(c, "fmi2SetDebugLogging", |inst| {
            match array_args(
                inst,
                Fmi2Fn::SetDebugLogging,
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
                        return inst.fail(
                            Status::Error,
                            &format!("fmi2SetDebugLogging: category {i} is NULL"),
                        )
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
    // SAFETY: forwarded contract.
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
    // SAFETY: forwarded contract.
    unsafe { guard::<M>(c, func, f) }
}

macro_rules! getter {
    ($fn:ident, $f:ident, $cty:ty, $rty:ty, $zero:expr, $method:ident, $conv:expr) => {
        /// # Safety
        /// FMI 2.0 contract: `vr` and `value` hold `nvr` elements when `nvr > 0`.
        pub unsafe fn $fn<M: FmuModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $cty,
        ) -> fmi2Status {
            // SAFETY: forwarded contract; slices are built only for nvr > 0 and non-NULL pointers.
            unsafe {
                guard::<M>(c, Fmi2Fn::$f.name(), |inst| {
                    match array_args(
                        inst,
                        Fmi2Fn::$f,
                        nvr,
                        &[("vr", vr.is_null()), ("value", value.is_null())],
                    ) {
                        Err(s) => return s,
                        Ok(false) => return Status::Ok,
                        Ok(true) => {}
                    }
                    let vrs = std::slice::from_raw_parts(vr, nvr);
                    let mut tmp: Vec<$rty> = vec![$zero; nvr];
                    let s = inst.$method(vrs, &mut tmp);
                    if s == Status::Ok {
                        let out = std::slice::from_raw_parts_mut(value, nvr);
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

getter!(get_real, GetReal, fmi2Real, f64, 0.0, get_real, |x| x);
getter!(
    get_integer,
    GetInteger,
    fmi2Integer,
    i32,
    0,
    get_integer,
    |x| x
);
getter!(
    get_boolean,
    GetBoolean,
    fmi2Boolean,
    bool,
    false,
    get_boolean,
    |x: bool| x as fmi2Boolean
);

/// # Safety
/// FMI 2.0 contract; the returned strings stay valid until the next fmi2GetString.
pub unsafe fn get_string<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        guard::<M>(c, "fmi2GetString", |inst| {
            match array_args(
                inst,
                Fmi2Fn::GetString,
                nvr,
                &[("vr", vr.is_null()), ("value", value.is_null())],
            ) {
                Err(s) => return s,
                Ok(false) => return Status::Ok,
                Ok(true) => {}
            }
            let vrs = std::slice::from_raw_parts(vr, nvr);
            let mut tmp = vec![String::new(); nvr];
            let s = inst.get_string(vrs, &mut tmp);
            if s == Status::Ok {
                inst.string_buffer = tmp.iter().map(|t| c_text(t)).collect();
                let out = std::slice::from_raw_parts_mut(value, nvr);
                for (o, t) in out.iter_mut().zip(&inst.string_buffer) {
                    *o = t.as_ptr();
                }
            }
            s
        })
    }
}

macro_rules! setter {
    ($fn:ident, $f:ident, $cty:ty, $method:ident, $conv:expr) => {
        /// # Safety
        /// FMI 2.0 contract: `vr` and `value` hold `nvr` elements when `nvr > 0`.
        pub unsafe fn $fn<M: FmuModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $cty,
        ) -> fmi2Status {
            // SAFETY: forwarded contract; slices are built only for nvr > 0 and non-NULL pointers.
            unsafe {
                guard::<M>(c, Fmi2Fn::$f.name(), |inst| {
                    match array_args(
                        inst,
                        Fmi2Fn::$f,
                        nvr,
                        &[("vr", vr.is_null()), ("value", value.is_null())],
                    ) {
                        Err(s) => return s,
                        Ok(false) => return Status::Ok,
                        Ok(true) => {}
                    }
                    let vrs = std::slice::from_raw_parts(vr, nvr);
                    let vals: Vec<_> = std::slice::from_raw_parts(value, nvr)
                        .iter()
                        .map($conv)
                        .collect();
                    inst.$method(vrs, &vals)
                })
            }
        }
    };
}

setter!(set_real, SetReal, fmi2Real, set_real, |x: &f64| *x);
setter!(
    set_integer,
    SetInteger,
    fmi2Integer,
    set_integer,
    |x: &i32| *x
);
setter!(
    set_boolean,
    SetBoolean,
    fmi2Boolean,
    set_boolean,
    |x: &i32| *x != fmi2False
);

/// # Safety
/// FMI 2.0 contract: `vr` and `value` hold `nvr` elements when `nvr > 0`.
pub unsafe fn set_string<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        guard::<M>(c, "fmi2SetString", |inst| {
            match array_args(
                inst,
                Fmi2Fn::SetString,
                nvr,
                &[("vr", vr.is_null()), ("value", value.is_null())],
            ) {
                Err(s) => return s,
                Ok(false) => return Status::Ok,
                Ok(true) => {}
            }
            let vrs = std::slice::from_raw_parts(vr, nvr);
            let mut vals = Vec::with_capacity(nvr);
            for (i, &p) in std::slice::from_raw_parts(value, nvr).iter().enumerate() {
                if p.is_null() {
                    return inst.fail(Status::Error, &format!("fmi2SetString: value {i} is NULL"));
                }
                let Ok(text) = bounded_str(p, MAX_STRING_BYTES) else {
                    return inst.fail(
                        Status::Error,
                        &format!("fmi2SetString: value {i} is longer than the {MAX_STRING_BYTES} bytes a String may have"),
                    );
                };
                match text.to_str() {
                    Err(_) => {
                        return inst.fail(
                            Status::Error,
                            &format!("fmi2SetString: value {i} is not UTF-8"),
                        )
                    }
                    Ok(s) => vals.push(s),
                }
            }
            inst.set_string(vrs, &vals)
        })
    }
}

/// # Safety
/// `c` as in [`guard`].
pub unsafe fn do_step<M: FmuModel>(
    c: fmi2Component,
    cp: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { guard::<M>(c, "fmi2DoStep", |inst| inst.do_step(cp, h)) }
}

/// # Safety
/// `state` is NULL, or points to NULL or to a state this library made.
pub unsafe fn get_fmu_state<M: FmuModel>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        guard::<M>(c, "fmi2GetFMUstate", |inst| {
            if let Err(s) = inst.allowed(Fmi2Fn::GetFmuState) {
                return s;
            }
            if state.is_null() {
                return inst.fail(Status::Error, "fmi2GetFMUstate: FMUstate is NULL");
            }
            let snap = inst.snapshot();
            if (*state).is_null() {
                *state = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
            } else {
                let existing = &mut *(*state as *mut Snapshot<M>);
                if existing.tag != inst.tag() {
                    return inst.fail(
                        Status::Error,
                        "fmi2GetFMUstate: *FMUstate is a state of another FMU",
                    );
                }
                *existing = snap;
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
    func: &str,
    state: fmi2FMUstate,
) -> Result<&'a Snapshot<M>, Status> {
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
    // SAFETY: forwarded contract.
    unsafe {
        guard::<M>(c, "fmi2SetFMUstate", |inst| {
            if let Err(s) = inst.allowed(Fmi2Fn::SetFmuState) {
                return s;
            }
            match borrow_state::<M>(inst, "fmi2SetFMUstate", state) {
                Err(s) => s,
                Ok(snap) => {
                    let snap = snap.clone();
                    match inst.restore(&snap) {
                        Ok(()) => Status::Ok,
                        Err(m) => inst.fail(
                            Status::Error,
                            &format!("fmi2SetFMUstate: the state is refused and the instance is unchanged: {m}"),
                        ),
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
    // SAFETY: forwarded contract.
    unsafe {
        guard::<M>(c, "fmi2FreeFMUstate", |inst| {
            if let Err(s) = inst.allowed(Fmi2Fn::FreeFmuState) {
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
    // SAFETY: forwarded contract.
    unsafe {
        guard::<M>(c, "fmi2SerializedFMUstateSize", |inst| {
            if let Err(s) = inst.allowed(Fmi2Fn::SerializedFmuStateSize) {
                return s;
            }
            if size.is_null() {
                return inst.fail(Status::Error, "fmi2SerializedFMUstateSize: size is NULL");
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
                Err(m) => inst.fail(Status::Error, &format!("fmi2SerializedFMUstateSize: {m}")),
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
    // SAFETY: forwarded contract.
    unsafe {
        guard::<M>(c, "fmi2SerializeFMUstate", |inst| {
            if let Err(s) = inst.allowed(Fmi2Fn::SerializeFmuState) {
                return s;
            }
            let snap = match borrow_state::<M>(inst, "fmi2SerializeFMUstate", state) {
                Ok(s) => s,
                Err(s) => return s,
            };
            let blob = match state::serialize(snap, inst.guid()) {
                Ok(b) => b,
                Err(m) => return inst.fail(Status::Error, &format!("fmi2SerializeFMUstate: {m}")),
            };
            if bytes.is_null() {
                return inst.fail(
                    Status::Error,
                    "fmi2SerializeFMUstate: serializedState is NULL",
                );
            }
            if size < blob.len() {
                return inst.fail(
                    Status::Error,
                    &format!(
                        "fmi2SerializeFMUstate: buffer of {size} bytes, the state needs {}",
                        blob.len()
                    ),
                );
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
    // SAFETY: forwarded contract.
    unsafe {
        guard::<M>(c, "fmi2DeSerializeFMUstate", |inst| {
            if let Err(s) = inst.allowed(Fmi2Fn::DeSerializeFmuState) {
                return s;
            }
            if state.is_null() {
                return inst.fail(Status::Error, "fmi2DeSerializeFMUstate: FMUstate is NULL");
            }
            if bytes.is_null() || size == 0 {
                return inst.fail(
                    Status::Error,
                    "fmi2DeSerializeFMUstate: serializedState is NULL or empty",
                );
            }
            let blob = std::slice::from_raw_parts(bytes as *const u8, size);
            let snap = match state::deserialize::<M>(blob, inst.guid()) {
                Ok(s) => s,
                Err(m) => {
                    return inst.fail(Status::Error, &format!("fmi2DeSerializeFMUstate: {m}"))
                }
            };
            if let Err(m) = inst.check_snapshot(&snap) {
                return inst.fail(
                    Status::Error,
                    &format!("fmi2DeSerializeFMUstate: the state is refused: {m}"),
                );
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

/// # Safety
/// `c` as in [`guard`].
pub unsafe fn unsupported<M: FmuModel>(
    c: fmi2Component,
    f: Fmi2Fn,
    why: &'static str,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { guard::<M>(c, f.name(), |inst| inst.unsupported(f, why)) }
}

/// # Safety
/// FMI 2.0 contract: the arrays hold `nu` / `nk` elements when those are > 0.
pub unsafe fn get_directional_derivative<M: FmuModel>(
    c: fmi2Component,
    unknowns: *const fmi2ValueReference,
    nu: usize,
    knowns: *const fmi2ValueReference,
    nk: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    if !M::PROVIDES_DIRECTIONAL_DERIVATIVE {
        // SAFETY: forwarded contract.
        return unsafe {
            unsupported::<M>(
                c,
                Fmi2Fn::GetDirectionalDerivative,
                "providesDirectionalDerivative=\"false\" for this model",
            )
        };
    }
    // SAFETY: forwarded contract; slices are built only for non-zero counts and non-NULL pointers.
    unsafe {
        guard::<M>(c, F, |inst| {
            let unk = match array_args(
                inst,
                Fmi2Fn::GetDirectionalDerivative,
                nu,
                &[
                    ("vUnknown_ref", unknowns.is_null()),
                    ("dvUnknown", dv_unknown.is_null()),
                ],
            ) {
                Err(s) => return s,
                Ok(false) => return Status::Ok,
                Ok(true) => std::slice::from_raw_parts(unknowns, nu),
            };
            let (kn, dk): (&[u32], &[f64]) = match array_args(
                inst,
                Fmi2Fn::GetDirectionalDerivative,
                nk,
                &[
                    ("vKnown_ref", knowns.is_null()),
                    ("dvKnown", dv_known.is_null()),
                ],
            ) {
                Err(s) => return s,
                Ok(false) => (&[], &[]),
                Ok(true) => (
                    std::slice::from_raw_parts(knowns, nk),
                    std::slice::from_raw_parts(dv_known, nk),
                ),
            };
            let out = std::slice::from_raw_parts_mut(dv_unknown, nu);
            inst.directional_derivative(unk, kn, dk, out)
        })
    }
}

/// # Safety
/// `c` as in [`guard`]; `value` NULL or writable.
pub unsafe fn get_real_status<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        guard::<M>(c, "fmi2GetRealStatus", |inst| {
            match inst.get_real_status(kind) {
                Err(s) => s,
                Ok(_) if value.is_null() => {
                    inst.fail(Status::Error, "fmi2GetRealStatus: value is NULL")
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
    // SAFETY: forwarded contract.
    unsafe {
        guard::<M>(c, "fmi2GetBooleanStatus", |inst| {
            match inst.get_boolean_status(kind) {
                Err(s) => s,
                Ok(_) if value.is_null() => {
                    inst.fail(Status::Error, "fmi2GetBooleanStatus: value is NULL")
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
    f: Fmi2Fn,
    kind: fmi2StatusKind,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { guard::<M>(c, f.name(), |inst| inst.get_status_unsupported(f, kind)) }
}

/// Exports the FMI 2.0 Co-Simulation C API for model type `$M`. Use once, in a `cdylib`.
#[macro_export]
macro_rules! export_fmu {
    ($M:ty) => {
        const _: () = {
            use std::ffi::c_char;
            use $crate::ffi::*;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { set_debug_logging::<$M>(c, on, n, cats) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: fmi2Type,
                guid: fmi2String,
                res: fmi2String,
                f: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging: fmi2Boolean,
            ) -> fmi2Component {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { instantiate::<$M>(name, ty, guid, res, f, visible, logging) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { free_instance::<$M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                td: fmi2Boolean,
                tol: fmi2Real,
                t0: fmi2Real,
                sd: fmi2Boolean,
                t1: fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { setup_experiment::<$M>(c, td, tol, t0, sd, t1) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe {
                    simple::<$M>(c, "fmi2EnterInitializationMode", |i| {
                        i.enter_initialization_mode()
                    })
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe {
                    simple::<$M>(c, "fmi2ExitInitializationMode", |i| {
                        i.exit_initialization_mode()
                    })
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { simple::<$M>(c, "fmi2Terminate", |i| i.terminate()) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { simple::<$M>(c, "fmi2Reset", |i| i.reset()) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { get_real::<$M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { get_integer::<$M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { get_boolean::<$M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { get_string::<$M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { set_real::<$M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { set_integer::<$M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { set_boolean::<$M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { set_string::<$M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { get_fmu_state::<$M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { set_fmu_state::<$M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { free_fmu_state::<$M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { serialized_fmu_state_size::<$M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                b: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { serialize_fmu_state::<$M>(c, s, b, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                b: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { deserialize_fmu_state::<$M>(c, b, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                u: *const fmi2ValueReference,
                nu: usize,
                k: *const fmi2ValueReference,
                nk: usize,
                dk: *const fmi2Real,
                du: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { get_directional_derivative::<$M>(c, u, nu, k, nk, dk, du) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _v: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe {
                    unsupported::<$M>(
                        c,
                        $crate::instance::Fmi2Fn::SetRealInputDerivatives,
                        "canInterpolateInputs=\"false\": inputs are held constant over a step",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe {
                    unsupported::<$M>(
                        c,
                        $crate::instance::Fmi2Fn::GetRealOutputDerivatives,
                        "maxOutputDerivativeOrder=\"0\"",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                nsp: fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { do_step::<$M>(c, t, h, nsp) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { simple::<$M>(c, "fmi2CancelStep", |i| i.cancel_step()) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                _v: *mut fmi2Status,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { get_status_unsupported::<$M>(c, $crate::instance::Fmi2Fn::GetStatus, k) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { get_real_status::<$M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                _v: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe {
                    get_status_unsupported::<$M>(c, $crate::instance::Fmi2Fn::GetIntegerStatus, k)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { get_boolean_status::<$M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                _v: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe {
                    get_status_unsupported::<$M>(c, $crate::instance::Fmi2Fn::GetStringStatus, k)
                }
            }
        };
    };
}
