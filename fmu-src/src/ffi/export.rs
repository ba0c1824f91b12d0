//! `export_fmu!`: the 44 FMI 2.0 symbols of a `cdylib` (34 of Co-Simulation and the common
//! functions, 10 of Model Exchange): a table of one line per function, its C signature and
//! the generic function of [`crate::ffi`] it calls, made `#[no_mangle]` shells by
//! [`crate::__fmi_shells!`] as FMI 3.0's are.
/// Exports the FMI 2.0 C API, Co-Simulation and Model Exchange, for model type `$M`. Use
/// once, in a `cdylib`. A model without a continuous-time form refuses fmi2ModelExchange at
/// fmi2Instantiate.
#[macro_export]
macro_rules! export_fmu {
    ($M:ty) => {
        $crate::export_fmi3!($M);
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
            $crate::__fmi_shells! {
                fmi2SetDebugLogging(c: fmi2Component, on: fmi2Boolean, n: usize, cats: *const fmi2String) -> fmi2Status => set_debug_logging::<$M>(c, on, n, cats);
                fmi2Instantiate(name: fmi2String, ty: fmi2Type, guid: fmi2String, res: fmi2String, f: *const fmi2CallbackFunctions, visible: fmi2Boolean, logging: fmi2Boolean) -> fmi2Component => instantiate::<$M>(name, ty, guid, res, f, visible, logging);
                fmi2FreeInstance(c: fmi2Component) => free_instance::<$M>(c);
                fmi2SetupExperiment(c: fmi2Component, td: fmi2Boolean, tol: fmi2Real, t0: fmi2Real, sd: fmi2Boolean, t1: fmi2Real) -> fmi2Status => setup_experiment::<$M>(c, td, tol, t0, sd, t1);
                fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status => simple::<$M>(c, "fmi2EnterInitializationMode", |i| i.enter_initialization_mode());
                fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status => simple::<$M>(c, "fmi2ExitInitializationMode", |i| i.exit_initialization_mode());
                fmi2Terminate(c: fmi2Component) -> fmi2Status => simple::<$M>(c, "fmi2Terminate", |i| i.terminate());
                fmi2Reset(c: fmi2Component) -> fmi2Status => simple::<$M>(c, "fmi2Reset", |i| i.reset());
                fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2Real) -> fmi2Status => get_real::<$M>(c, vr, n, v);
                fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2Integer) -> fmi2Status => get_integer::<$M>(c, vr, n, v);
                fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2Boolean) -> fmi2Status => get_boolean::<$M>(c, vr, n, v);
                fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2String) -> fmi2Status => get_string::<$M>(c, vr, n, v);
                fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2Real) -> fmi2Status => set_real::<$M>(c, vr, n, v);
                fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2Integer) -> fmi2Status => set_integer::<$M>(c, vr, n, v);
                fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2Boolean) -> fmi2Status => set_boolean::<$M>(c, vr, n, v);
                fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2String) -> fmi2Status => set_string::<$M>(c, vr, n, v);
                fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status => get_fmu_state::<$M>(c, s);
                fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status => set_fmu_state::<$M>(c, s);
                fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status => free_fmu_state::<$M>(c, s);
                fmi2SerializedFMUstateSize(c: fmi2Component, s: fmi2FMUstate, size: *mut usize) -> fmi2Status => serialized_fmu_state_size::<$M>(c, s, size);
                fmi2SerializeFMUstate(c: fmi2Component, s: fmi2FMUstate, b: *mut fmi2Byte, size: usize) -> fmi2Status => serialize_fmu_state::<$M>(c, s, b, size);
                fmi2DeSerializeFMUstate(c: fmi2Component, b: *const fmi2Byte, size: usize, s: *mut fmi2FMUstate) -> fmi2Status => deserialize_fmu_state::<$M>(c, b, size, s);
                fmi2GetDirectionalDerivative(c: fmi2Component, u: *const fmi2ValueReference, nu: usize, k: *const fmi2ValueReference, nk: usize, dk: *const fmi2Real, du: *mut fmi2Real) -> fmi2Status => get_directional_derivative::<$M>(c, u, nu, k, nk, dk, du);
                fmi2SetRealInputDerivatives(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, v: *const fmi2Real) -> fmi2Status => set_real_input_derivatives::<$M>(c, vr, n, order, v);
                fmi2GetRealOutputDerivatives(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, v: *mut fmi2Real) -> fmi2Status => get_real_output_derivatives::<$M>(c, vr, n, order, v);
                fmi2DoStep(c: fmi2Component, t: fmi2Real, h: fmi2Real, nsp: fmi2Boolean) -> fmi2Status => do_step::<$M>(c, t, h, nsp);
                fmi2CancelStep(c: fmi2Component) -> fmi2Status => simple::<$M>(c, "fmi2CancelStep", |i| i.cancel_step());
                fmi2GetStatus(c: fmi2Component, k: fmi2StatusKind, _v: *mut fmi2Status) -> fmi2Status => get_status_unsupported::<$M>(c, $crate::ops::Op::GetStatus, k);
                fmi2GetRealStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Real) -> fmi2Status => get_real_status::<$M>(c, k, v);
                fmi2GetIntegerStatus(c: fmi2Component, k: fmi2StatusKind, _v: *mut fmi2Integer) -> fmi2Status => get_status_unsupported::<$M>(c, $crate::ops::Op::GetIntegerStatus, k);
                fmi2GetBooleanStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Boolean) -> fmi2Status => get_boolean_status::<$M>(c, k, v);
                fmi2GetStringStatus(c: fmi2Component, k: fmi2StatusKind, _v: *mut fmi2String) -> fmi2Status => get_status_unsupported::<$M>(c, $crate::ops::Op::GetStringStatus, k);
                fmi2EnterEventMode(c: fmi2Component) -> fmi2Status => simple::<$M>(c, "fmi2EnterEventMode", |i| i.enter_event_mode());
                fmi2NewDiscreteStates(c: fmi2Component, e: *mut fmi2EventInfo) -> fmi2Status => new_discrete_states::<$M>(c, e);
                fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status => simple::<$M>(c, "fmi2EnterContinuousTimeMode", |i| i.enter_continuous_time_mode());
                fmi2CompletedIntegratorStep(c: fmi2Component, nsp: fmi2Boolean, ev: *mut fmi2Boolean, term: *mut fmi2Boolean) -> fmi2Status => completed_integrator_step::<$M>(c, nsp, ev, term);
                fmi2SetTime(c: fmi2Component, t: fmi2Real) -> fmi2Status => set_time::<$M>(c, t);
                fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status => set_continuous_states::<$M>(c, x, nx);
                fmi2GetDerivatives(c: fmi2Component, dx: *mut fmi2Real, nx: usize) -> fmi2Status => get_derivatives::<$M>(c, dx, nx);
                fmi2GetEventIndicators(c: fmi2Component, z: *mut fmi2Real, ni: usize) -> fmi2Status => get_event_indicators::<$M>(c, z, ni);
                fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status => get_continuous_states::<$M>(c, x, nx);
                fmi2GetNominalsOfContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status => get_nominals_of_continuous_states::<$M>(c, x, nx);
            }
        };
    };
}
