//! `export_fmi3!`: the FMI 3.0 symbols of a `cdylib` (Model Exchange and Co-Simulation;
//! Scheduled Execution is refused at instantiation): a table of one line per function, its
//! C signature and the generic function of [`crate::ffi::fmi3`] (or, where FMI 3.0's
//! arguments are FMI 2.0's, of the FMI 2.0 ABI) it calls; [`crate::__fmi_shells!`] makes each line a
//! `#[no_mangle]` shell.
/// Exports the FMI 3.0 C API for model type `$M`; [`crate::export_fmu!`] calls it.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi3 {
    ($M:ty) => {
        const _: () = {
            use std::ffi::{c_char, c_int};
            use $crate::ffi::fmi3::*;
            use $crate::ffi::*;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                get_version3()
            }
            $crate::__fmi_shells! {
                fmi3SetDebugLogging(c: fmi3Instance, on: bool, n: usize, cats: *const fmi3String) -> fmi3Status => set_debug_logging3::<$M>(c, on, n, cats);
                fmi3InstantiateModelExchange(name: fmi3String, token: fmi3String, res: fmi3String, _visible: bool, logging: bool, env: fmi3InstanceEnvironment, log: fmi3LogMessageCallback) -> fmi3Instance => instantiate3::<$M>(name, token, res, logging, env, log, $crate::lifecycle::Interface::ModelExchange, None);
                fmi3InstantiateCoSimulation(name: fmi3String, token: fmi3String, res: fmi3String, _visible: bool, logging: bool, event_mode_used: bool, early_return_allowed: bool, required: *const fmi3ValueReference, n_required: usize, env: fmi3InstanceEnvironment, log: fmi3LogMessageCallback, intermediate: fmi3IntermediateUpdateCallback) -> fmi3Instance => instantiate_cs3::<$M>(name, token, res, logging, event_mode_used, early_return_allowed, required, n_required, env, log, intermediate);
                fmi3InstantiateScheduledExecution(_name: fmi3String, _token: fmi3String, _res: fmi3String, _visible: bool, _logging: bool, env: fmi3InstanceEnvironment, log: fmi3LogMessageCallback, _clock_update: *const std::ffi::c_void, _lock: *const std::ffi::c_void, _unlock: *const std::ffi::c_void) -> fmi3Instance => instantiate_scheduled_execution3::<$M>(env, log);
                fmi3FreeInstance(c: fmi3Instance) => free_instance3::<$M>(c);
                fmi3EnterInitializationMode(c: fmi3Instance, td: bool, tol: f64, t0: f64, sd: bool, t1: f64) -> fmi3Status => enter_initialization_mode3::<$M>(c, td, tol, t0, sd, t1);
                fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status => simple::<$M>(c, "fmi3ExitInitializationMode", |i| i.exit_initialization_mode());
                fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status => simple::<$M>(c, "fmi3EnterEventMode", |i| i.enter_event_mode());
                fmi3Terminate(c: fmi3Instance) -> fmi3Status => simple::<$M>(c, "fmi3Terminate", |i| i.terminate());
                fmi3Reset(c: fmi3Instance) -> fmi3Status => simple::<$M>(c, "fmi3Reset", |i| i.reset());
                fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status => simple::<$M>(c, "fmi3EnterContinuousTimeMode", |i| i.enter_continuous_time_mode());
                fmi3GetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut f64, nv: usize) -> fmi3Status => get_float64_3::<$M>(c, vr, nvr, v, nv);
                fmi3GetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut i32, nv: usize) -> fmi3Status => get_int32_3::<$M>(c, vr, nvr, v, nv);
                fmi3GetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut bool, nv: usize) -> fmi3Status => get_boolean_3::<$M>(c, vr, nvr, v, nv);
                fmi3GetString(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3String, nv: usize) -> fmi3Status => get_string_3::<$M>(c, vr, nvr, v, nv);
                fmi3SetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const f64, nv: usize) -> fmi3Status => set_float64_3::<$M>(c, vr, nvr, v, nv);
                fmi3SetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const i32, nv: usize) -> fmi3Status => set_int32_3::<$M>(c, vr, nvr, v, nv);
                fmi3SetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const u8, nv: usize) -> fmi3Status => set_boolean_3::<$M>(c, vr, nvr, v, nv);
                fmi3SetString(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3String, nv: usize) -> fmi3Status => set_string_3::<$M>(c, vr, nvr, v, nv);
                fmi3GetFloat32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *mut f32, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::GetOther, "Float32", vr, nvr);
                fmi3SetFloat32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *const f32, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::SetOther, "Float32", vr, nvr);
                fmi3GetInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *mut i8, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::GetOther, "Int8", vr, nvr);
                fmi3SetInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *const i8, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::SetOther, "Int8", vr, nvr);
                fmi3GetUInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *mut u8, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::GetOther, "UInt8", vr, nvr);
                fmi3SetUInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *const u8, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::SetOther, "UInt8", vr, nvr);
                fmi3GetInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *mut i16, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::GetOther, "Int16", vr, nvr);
                fmi3SetInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *const i16, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::SetOther, "Int16", vr, nvr);
                fmi3GetUInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *mut u16, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::GetOther, "UInt16", vr, nvr);
                fmi3SetUInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *const u16, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::SetOther, "UInt16", vr, nvr);
                fmi3GetUInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *mut u32, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::GetOther, "UInt32", vr, nvr);
                fmi3SetUInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *const u32, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::SetOther, "UInt32", vr, nvr);
                fmi3GetInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *mut i64, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::GetOther, "Int64", vr, nvr);
                fmi3SetInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *const i64, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::SetOther, "Int64", vr, nvr);
                fmi3GetUInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *mut u64, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::GetOther, "UInt64", vr, nvr);
                fmi3SetUInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _v: *const u64, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::SetOther, "UInt64", vr, nvr);
                fmi3GetBinary(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _sizes: *mut usize, _v: *mut fmi3Binary, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::GetOther, "Binary", vr, nvr);
                fmi3SetBinary(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _sizes: *const usize, _v: *const fmi3Binary, _nv: usize) -> fmi3Status => no_variables3::<$M>(c, $crate::fmi3::Fmi3Fn::SetOther, "Binary", vr, nvr);
                fmi3GetClock(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: usize, _v: *mut bool) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::GetClock, "this model has no clocks");
                fmi3SetClock(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: usize, _v: *const bool) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::SetClock, "this model has no clocks");
                fmi3GetNumberOfVariableDependencies(c: fmi3Instance, _vr: fmi3ValueReference, _n: *mut usize) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::GetNumberOfVariableDependencies, "the dependencies are in the ModelStructure of modelDescription.xml");
                fmi3GetVariableDependencies(c: fmi3Instance, _dep: fmi3ValueReference, _e1: *mut usize, _ind: *mut fmi3ValueReference, _e2: *mut usize, _kinds: *mut c_int, _n: usize) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::GetVariableDependencies, "the dependencies are in the ModelStructure of modelDescription.xml");
                fmi3GetFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status => get_fmu_state::<$M>(c, s);
                fmi3SetFMUState(c: fmi3Instance, s: fmi3FMUState) -> fmi3Status => set_fmu_state::<$M>(c, s);
                fmi3FreeFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status => free_fmu_state::<$M>(c, s);
                fmi3SerializedFMUStateSize(c: fmi3Instance, s: fmi3FMUState, n: *mut usize) -> fmi3Status => serialized_fmu_state_size::<$M>(c, s, n);
                fmi3SerializeFMUState(c: fmi3Instance, s: fmi3FMUState, b: *mut fmi3Byte, n: usize) -> fmi3Status => serialize_fmu_state::<$M>(c, s, b as *mut fmi2Byte, n);
                fmi3DeserializeFMUState(c: fmi3Instance, b: *const fmi3Byte, n: usize, s: *mut fmi3FMUState) -> fmi3Status => deserialize_fmu_state::<$M>(c, b as *const fmi2Byte, n, s);
                fmi3GetDirectionalDerivative(c: fmi3Instance, u: *const fmi3ValueReference, nu: usize, k: *const fmi3ValueReference, nk: usize, seed: *const f64, ns: usize, sens: *mut f64, nsens: usize) -> fmi3Status => derivative3::<$M>(c, false, u, nu, k, nk, seed, ns, sens, nsens);
                fmi3GetAdjointDerivative(c: fmi3Instance, u: *const fmi3ValueReference, nu: usize, k: *const fmi3ValueReference, nk: usize, seed: *const f64, ns: usize, sens: *mut f64, nsens: usize) -> fmi3Status => derivative3::<$M>(c, true, u, nu, k, nk, seed, ns, sens, nsens);
                fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::EnterConfigurationMode, "this model has no structural parameters");
                fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::ExitConfigurationMode, "this model has no structural parameters");
                fmi3GetIntervalDecimal(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: usize, _i: *mut f64, _q: *mut c_int) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::IntervalsAndShifts, "this model has no clocks");
                fmi3GetIntervalFraction(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: usize, _counters: *mut u64, _r: *mut u64, _q: *mut c_int) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::IntervalsAndShifts, "this model has no clocks");
                fmi3GetShiftDecimal(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: usize, _s: *mut f64) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::IntervalsAndShifts, "this model has no clocks");
                fmi3GetShiftFraction(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: usize, _counters: *mut u64, _r: *mut u64) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::IntervalsAndShifts, "this model has no clocks");
                fmi3SetIntervalDecimal(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: usize, _i: *const f64) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::IntervalsAndShifts, "this model has no clocks");
                fmi3SetIntervalFraction(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: usize, _counters: *const u64, _r: *const u64) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::IntervalsAndShifts, "this model has no clocks");
                fmi3SetShiftDecimal(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: usize, _s: *const f64) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::IntervalsAndShifts, "this model has no clocks");
                fmi3SetShiftFraction(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: usize, _counters: *const u64, _r: *const u64) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::IntervalsAndShifts, "this model has no clocks");
                fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::EvaluateDiscreteStates, "providesEvaluateDiscreteStates=\"false\"");
                fmi3UpdateDiscreteStates(c: fmi3Instance, a: *mut bool, b: *mut bool, d: *mut bool, e: *mut bool, g: *mut bool, t: *mut f64) -> fmi3Status => update_discrete_states3::<$M>(c, a, b, d, e, g, t);
                fmi3CompletedIntegratorStep(c: fmi3Instance, nsp: bool, ev: *mut bool, term: *mut bool) -> fmi3Status => completed_integrator_step3::<$M>(c, nsp, ev, term);
                fmi3SetTime(c: fmi3Instance, t: f64) -> fmi3Status => set_time::<$M>(c, t);
                fmi3SetContinuousStates(c: fmi3Instance, x: *const f64, nx: usize) -> fmi3Status => set_continuous_states::<$M>(c, x, nx);
                fmi3GetContinuousStateDerivatives(c: fmi3Instance, dx: *mut f64, nx: usize) -> fmi3Status => get_derivatives::<$M>(c, dx, nx);
                fmi3GetEventIndicators(c: fmi3Instance, z: *mut f64, nz: usize) -> fmi3Status => get_event_indicators::<$M>(c, z, nz);
                fmi3GetContinuousStates(c: fmi3Instance, x: *mut f64, nx: usize) -> fmi3Status => get_continuous_states::<$M>(c, x, nx);
                fmi3GetNominalsOfContinuousStates(c: fmi3Instance, x: *mut f64, nx: usize) -> fmi3Status => get_nominals_of_continuous_states::<$M>(c, x, nx);
                fmi3GetNumberOfEventIndicators(c: fmi3Instance, n: *mut usize) -> fmi3Status => get_number3::<$M>(c, $crate::fmi3::Fmi3Fn::GetNumberOfEventIndicators, n);
                fmi3GetNumberOfContinuousStates(c: fmi3Instance, n: *mut usize) -> fmi3Status => get_number3::<$M>(c, $crate::fmi3::Fmi3Fn::GetNumberOfContinuousStates, n);
                fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status => simple::<$M>(c, "fmi3EnterStepMode", |i| i.enter_step_mode());
                fmi3GetOutputDerivatives(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, o: *const i32, v: *mut f64, nv: usize) -> fmi3Status => get_output_derivatives3::<$M>(c, vr, nvr, o, v, nv);
                fmi3DoStep(c: fmi3Instance, t: f64, h: f64, nsp: bool, ev: *mut bool, term: *mut bool, early: *mut bool, last: *mut f64) -> fmi3Status => do_step3::<$M>(c, t, h, nsp, ev, term, early, last);
                fmi3ActivateModelPartition(c: fmi3Instance, _clock: fmi3ValueReference, _t: f64) -> fmi3Status => unsupported3::<$M>(c, $crate::fmi3::Fmi3Fn::ActivateModelPartition, "Scheduled Execution is not supported");
            }

        };
    };
}

/// One `#[no_mangle]` shell per entry, `fmiName(arguments) -> type => call;` (both standards'
/// tables use it): each calls an `unsafe fn` of [`crate::ffi`] whose `# Safety` section is
/// the contract of the standard the host calls under, and which checks NULLs and counts
/// itself.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_shells {
    ($($name:ident($($a:ident: $t:ty),* $(,)?) $(-> $r:ty)? => $call:expr;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name($($a: $t),*) $(-> $r)? {
                // SAFETY: the host calls under its standard's contract (FMI 2.0 or 3.0, by
                // the function's name), which the `# Safety` section of the fmu_src::ffi
                // function called here states; that function checks NULLs and counts itself.
                unsafe { $call }
            }
        )*
    };
}
