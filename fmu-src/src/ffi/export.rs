//! `export_fmu!`: the 44 FMI 2.0 symbols of a `cdylib` (34 of Co-Simulation and the common
//! functions, 10 of Model Exchange), each a shell around this module's
//! generic functions.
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
                vr: *const fmi2ValueReference,
                n: usize,
                order: *const fmi2Integer,
                v: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { set_real_input_derivatives::<$M>(c, vr, n, order, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                order: *const fmi2Integer,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { get_real_output_derivatives::<$M>(c, vr, n, order, v) }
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
                unsafe { get_status_unsupported::<$M>(c, $crate::ops::Op::GetStatus, k) }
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
                unsafe { get_status_unsupported::<$M>(c, $crate::ops::Op::GetIntegerStatus, k) }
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
                unsafe { get_status_unsupported::<$M>(c, $crate::ops::Op::GetStringStatus, k) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { simple::<$M>(c, "fmi2EnterEventMode", |i| i.enter_event_mode()) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                e: *mut fmi2EventInfo,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { new_discrete_states::<$M>(c, e) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe {
                    simple::<$M>(c, "fmi2EnterContinuousTimeMode", |i| {
                        i.enter_continuous_time_mode()
                    })
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                nsp: fmi2Boolean,
                ev: *mut fmi2Boolean,
                term: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { completed_integrator_step::<$M>(c, nsp, ev, term) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, t: fmi2Real) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { set_time::<$M>(c, t) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                x: *const fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { set_continuous_states::<$M>(c, x, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                dx: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { get_derivatives::<$M>(c, dx, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                z: *mut fmi2Real,
                ni: usize,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { get_event_indicators::<$M>(c, z, ni) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                x: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { get_continuous_states::<$M>(c, x, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                x: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                // SAFETY: the host calls under the FMI 2.0 contract, which the `# Safety` section of
                // the fmu_src::ffi function called here states; it checks NULLs and counts itself.
                unsafe { get_nominals_of_continuous_states::<$M>(c, x, nx) }
            }
        };
    };
}
