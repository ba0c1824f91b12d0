//! Variable access: get and set per type, directional derivatives, the derivative
//! functions this FMU declines.
use super::*;
use crate::error::GlueError;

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
                guard::<M>(c, Op::$f.fmi2_name(), |inst| {
                    match array_args(
                        inst,
                        Op::$f,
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
    // SAFETY: guard NULL-checks and derefs `c`, live by the FMI contract; array_args returns unless
    // nvr > 0 and `vr`, `value` are non-NULL, so the read of `vr` and lend_strings' write of nvr
    // pointers to `value` use only the nvr elements the host's arrays hold.
    unsafe {
        guard::<M>(c, "fmi2GetString", |inst| {
            match array_args(
                inst,
                Op::GetString,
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
                lend_strings(inst, &tmp, value);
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
                guard::<M>(c, Op::$f.fmi2_name(), |inst| {
                    match array_args(
                        inst,
                        Op::$f,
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
    // SAFETY: guard NULL-checks and derefs `c`, live by the FMI contract; array_args returns unless
    // nvr > 0 and `vr`, `value` are non-NULL, so `vr` and read_host_strings' read of `value` stay
    // within the nvr elements # Safety promises (each string NULL-tested and length-bounded).
    unsafe {
        guard::<M>(c, "fmi2SetString", |inst| {
            match array_args(
                inst,
                Op::SetString,
                nvr,
                &[("vr", vr.is_null()), ("value", value.is_null())],
            ) {
                Err(s) => return s,
                Ok(false) => return Status::Ok,
                Ok(true) => {}
            }
            let vrs = std::slice::from_raw_parts(vr, nvr);
            match read_host_strings(value, nvr) {
                Ok(vals) => inst.set_string(vrs, &vals),
                Err(why) => inst.report(GlueError::invalid(Op::SetString, why)),
            }
        })
    }
}

/// # Safety
/// `c` as in [`guard`].
pub unsafe fn unsupported<M: FmuModel>(c: fmi2Component, f: Op, why: &'static str) -> fmi2Status {
    // SAFETY: the only unsafe step is guard's NULL check and dereference of `c`, which # Safety
    // requires to be NULL or a live instance; the closure reads no host pointer.
    unsafe { guard::<M>(c, f.fmi2_name(), |inst| inst.unsupported(f, why)) }
}

/// The `vr` and `order` arrays of fmi2Set/GetReal…Derivatives, checked as every array
/// argument is (`value`: whether the values' pointer is NULL); empty for a count of 0.
///
/// # Safety
/// FMI 2.0 contract: `vr` and `order` hold `n` elements when `n` > 0.
unsafe fn derivative_args<'a, M: FmuModel>(
    inst: &mut Instance<M>,
    f: Op,
    n: usize,
    vr: *const fmi2ValueReference,
    order: *const fmi2Integer,
    value_null: bool,
) -> Result<(&'a [u32], &'a [i32]), Status> {
    let ptrs = [
        ("vr", vr.is_null()),
        ("order", order.is_null()),
        ("value", value_null),
    ];
    if !array_args(inst, f, n, &ptrs)? {
        return Ok((&[], &[]));
    }
    // SAFETY: n > 0 and neither pointer is NULL (array_args); the host's arrays hold n
    // elements by the contract.
    unsafe {
        Ok((
            std::slice::from_raw_parts(vr, n),
            std::slice::from_raw_parts(order, n),
        ))
    }
}

/// # Safety
/// FMI 2.0 contract: `vr`, `order` and `value` hold `n` elements when `n` > 0.
pub unsafe fn set_real_input_derivatives<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: Op = Op::SetRealInputDerivatives;
    // SAFETY: forwarded contract; the values are read only for a non-zero count and
    // non-NULL pointers (derivative_args).
    unsafe {
        guard::<M>(c, F.fmi2_name(), |inst| {
            match derivative_args(inst, F, n, vr, order, value.is_null()) {
                Err(s) => s,
                Ok((v, o)) => {
                    let x = if v.is_empty() {
                        &[]
                    } else {
                        std::slice::from_raw_parts(value, n)
                    };
                    inst.set_input_derivatives(v, o, x)
                }
            }
        })
    }
}

/// # Safety
/// FMI 2.0 contract: `vr` and `order` hold `n` elements, `value` room for `n`, when `n` > 0.
pub unsafe fn get_real_output_derivatives<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: Op = Op::GetRealOutputDerivatives;
    // SAFETY: forwarded contract; the values are written only for a non-zero count and
    // non-NULL pointers (derivative_args).
    unsafe {
        guard::<M>(c, F.fmi2_name(), |inst| {
            match derivative_args(inst, F, n, vr, order, value.is_null()) {
                Err(s) => s,
                Ok((v, o)) => {
                    let x: &mut [f64] = if v.is_empty() {
                        &mut []
                    } else {
                        std::slice::from_raw_parts_mut(value, n)
                    };
                    inst.output_derivatives(v, o, x)
                }
            }
        })
    }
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
    // SAFETY: forwarded contract; slices are built only for non-zero counts and non-NULL pointers.
    unsafe {
        guard::<M>(c, F, |inst| {
            if !inst.provides_directional_derivative() {
                return inst.unsupported(
                    Op::GetDirectionalDerivative,
                    &format!(
                        "providesDirectionalDerivative=\"false\" for this model in {}",
                        inst.interface().name()
                    ),
                );
            }
            let unk = match array_args(
                inst,
                Op::GetDirectionalDerivative,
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
                Op::GetDirectionalDerivative,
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
