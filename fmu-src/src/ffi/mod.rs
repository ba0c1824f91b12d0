//! The FMI 2.0 C ABI, Co-Simulation and Model Exchange. The only module with `unsafe`.
#![deny(clippy::undocumented_unsafe_blocks)]
//!
//! [`export_fmu!`](crate::export_fmu) expands, in a `cdylib` crate, to the 44 FMI 2.0 symbols
//! (Co-Simulation and Model Exchange) and, through `export_fmi3!`, the 75 of FMI 3.0; each is a
//! thin shell around one of the generic functions here.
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

use crate::error::name_in;
use crate::instance::{Instance, MAX_NAME_BYTES, MAX_RESOURCE_LOCATION_BYTES, MAX_STRING_BYTES};
use crate::model::{FmuModel, Status};
use crate::ops::Op;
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
const FMI2_MODEL_EXCHANGE: fmi2Type = 0;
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

/// What fmi2NewDiscreteStates reports (FMI 2.0 §3.2.2).
#[repr(C)]
pub struct fmi2EventInfo {
    pub newDiscreteStatesNeeded: fmi2Boolean,
    pub terminateSimulation: fmi2Boolean,
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    pub nextEventTimeDefined: fmi2Boolean,
    pub nextEventTime: fmi2Real,
}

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

/// The host's strings `ptrs[0..n]`, each checked: not NULL, at most [`MAX_STRING_BYTES`]
/// bytes, UTF-8. `Err` says which one is not, and why.
///
/// # Safety
/// `ptrs` holds `n` pointers when `n > 0`, each NULL or NUL-terminated.
unsafe fn read_host_strings<'a>(
    ptrs: *const *const c_char,
    n: usize,
) -> Result<Vec<&'a str>, String> {
    if n == 0 {
        return Ok(Vec::new());
    }
    let mut vals = Vec::with_capacity(n);
    // SAFETY: `ptrs` holds `n` pointers (the caller's contract, checked non-NULL).
    for (i, &p) in unsafe { std::slice::from_raw_parts(ptrs, n) }
        .iter()
        .enumerate()
    {
        if p.is_null() {
            return Err(format!("value {i} is NULL"));
        }
        // SAFETY: a non-NULL, NUL-terminated host string; the read stops at the bound.
        let Ok(text) = (unsafe { bounded_str(p, MAX_STRING_BYTES) }) else {
            return Err(format!(
                "value {i} is longer than the {MAX_STRING_BYTES} bytes a String may have"
            ));
        };
        match text.to_str() {
            Err(_) => return Err(format!("value {i} is not UTF-8")),
            Ok(s) => vals.push(s),
        }
    }
    Ok(vals)
}

/// Lends `values` to the host: copies them into the instance's string buffer (valid until
/// its next string read) and writes their pointers to `out[0..values.len()]`.
///
/// # Safety
/// `out` holds `values.len()` writable pointers when `values` is not empty.
unsafe fn lend_strings<M: FmuModel>(
    inst: &mut Instance<M>,
    values: &[String],
    out: *mut *const c_char,
) {
    if values.is_empty() {
        return;
    }
    inst.string_buffer = values.iter().map(|t| c_text(t)).collect();
    // SAFETY: the caller's contract: `out` holds `values.len()` pointers.
    let out = unsafe { std::slice::from_raw_parts_mut(out, values.len()) };
    for (o, t) in out.iter_mut().zip(&inst.string_buffer) {
        *o = t.as_ptr();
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
/// `c` is NULL or an instance returned by this library's fmi2Instantiate or fmi3Instantiate… of
/// model `M` and not freed.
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
        let standard = inst.standard();
        inst.trace(|| format!("{} -> {s:?}", name_in(func, standard)));
        s
    })) {
        Ok(s) => s as fmi2Status,
        Err(p) => {
            let what = panic_text(&*p);
            let _ = catch_unwind(AssertUnwindSafe(|| {
                let name = name_in(func, inst.standard());
                inst.poison(name, &what)
            }));
            FMI_FATAL
        }
    }
}

/// Checks state, count and pointers of an array call; `Ok(None)` for a zero count.
fn array_args<M: FmuModel>(
    inst: &mut Instance<M>,
    f: Op,
    n: usize,
    ptrs: &[(&str, bool)],
) -> Result<bool, Status> {
    inst.allowed(f)?;
    let func = crate::error::Func::from(f).name(inst.standard());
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

mod export;
mod export3;
pub mod fmi3;
mod fmu_state;
mod lifecycle;
mod model_exchange;
mod status;
mod values;

pub use fmu_state::*;
pub use lifecycle::*;
pub use model_exchange::*;
pub use status::*;
pub use values::*;
