//! The FMI 2.0 call contract, checked through the raw C ABI as a C master would call it.
use integration_tests::*;
use std::ffi::{c_char, CString};
use std::ptr::{null, null_mut};

fn probe() -> (Unpacked, Api) {
    let u = Unpacked::from_file(&test_fmu_path("GlueProbe"), "GlueProbe");
    let api = Api::load(&u.library());
    (u, api)
}

fn clog() -> (Unpacked, Api) {
    let u = Unpacked::new("ClogContact");
    let api = Api::load(&u.library());
    (u, api)
}

#[test]
fn version_and_platform() {
    let (_u, api) = probe();
    // SAFETY: static strings from the library.
    unsafe {
        assert_eq!(
            std::ffi::CStr::from_ptr((api.get_version)())
                .to_str()
                .unwrap(),
            "2.0"
        );
        assert_eq!(
            std::ffi::CStr::from_ptr((api.get_types_platform)())
                .to_str()
                .unwrap(),
            "default"
        );
    }
}

#[test]
fn instantiate_refuses_bad_arguments_with_a_message() {
    let (u, api) = probe();
    let guid = u.guid();
    let err = Inst::new(
        &api,
        "p",
        "{00000000-0000-0000-0000-000000000000}",
        "",
        false,
    )
    .err()
    .expect("wrong GUID refused");
    assert!(
        err.iter().any(|l| l.3.contains("does not match")),
        "{err:?}"
    );
    let err = Inst::new(&api, "", &guid, "", false)
        .err()
        .expect("empty name refused");
    assert!(err.iter().any(|l| l.3.contains("instanceName")), "{err:?}");
    // NULL callbacks, NULL logger: NULL without a crash.
    let name = CString::new("p").unwrap();
    let g = CString::new(guid.clone()).unwrap();
    // SAFETY: deliberately NULL callback pointer; the FMU must not dereference it.
    let c = unsafe { (api.instantiate)(name.as_ptr(), 1, g.as_ptr(), null(), null(), 0, 0) };
    assert!(c.is_null());
    let cb = CallbackFunctions {
        logger: null(),
        allocate: null(),
        free: null(),
        step_finished: null(),
        env: null_mut(),
    };
    // SAFETY: callback struct with a NULL logger.
    let c = unsafe { (api.instantiate)(name.as_ptr(), 1, g.as_ptr(), null(), &cb, 0, 0) };
    assert!(c.is_null());
    // Model Exchange is refused.
    let log = LogBox::new();
    // SAFETY: valid arguments except fmuType = ModelExchange.
    let c =
        unsafe { (api.instantiate)(name.as_ptr(), 0, g.as_ptr(), null(), &*log.callbacks, 0, 0) };
    assert!(c.is_null());
    assert!(log.messages.contains("Co-Simulation only"));
    // NULL instance name / GUID.
    // SAFETY: NULL strings, valid callbacks.
    let c = unsafe { (api.instantiate)(null(), 1, g.as_ptr(), null(), &*log.callbacks, 0, 0) };
    assert!(c.is_null());
    // SAFETY: as above.
    let c = unsafe { (api.instantiate)(name.as_ptr(), 1, null(), null(), &*log.callbacks, 0, 0) };
    assert!(c.is_null());
}

#[test]
fn logger_gets_our_environment_and_the_copied_name_and_percent_survives() {
    let (u, api) = probe();
    let name = "probe %s %n %d 100%";
    let i = Inst::new(&api, name, &u.guid(), "", true).unwrap();
    // Trigger an error message: illegal call sequence.
    assert_eq!(i.step(0.0, 0.1), ERROR);
    let all = i.log.messages.all();
    let last = all.last().unwrap();
    assert_eq!(
        last.0, name,
        "the logger must receive the instance name unformatted"
    );
    assert_eq!(last.1, ERROR);
    assert!(
        last.3.contains("fmi2DoStep: Illegal call sequence"),
        "{last:?}"
    );
}

#[test]
fn every_function_checks_its_state() {
    let (u, api) = probe();
    let i = Inst::new(&api, "p", &u.guid(), "", false).unwrap();
    let x = u.vr("x");
    // Instantiated: no step, no get, no exit, no terminate.
    assert_eq!(i.step(0.0, 0.1), ERROR);
    assert_eq!(i.get_reals(&[x]).0, ERROR);
    assert_eq!(i.exit_init(), ERROR);
    // SAFETY: live component.
    unsafe {
        assert_eq!((api.terminate)(i.c), ERROR);
        assert_eq!((api.cancel_step)(i.c), ERROR);
    }
    assert!(i.log.messages.last().contains("Illegal call sequence"));
    i.init(0.0, Some(1.0));
    // StepComplete: no setup, no enter.
    assert_eq!(i.setup(0.0, None), ERROR);
    assert_eq!(i.enter_init(), ERROR);
    assert_eq!(i.step(0.0, 0.1), OK);
    // SAFETY: live component.
    unsafe {
        assert_eq!((api.terminate)(i.c), OK);
    }
    // Terminated: no step, no set; get allowed.
    assert_eq!(i.step(0.1, 0.1), ERROR);
    assert_eq!(i.set_real(u.vr("u"), 1.0), ERROR);
    assert_eq!(i.get_reals(&[x]).0, OK);
    // Reset: back to Instantiated with start values.
    // SAFETY: live component.
    unsafe { assert_eq!((api.reset)(i.c), OK) };
    i.init(0.0, Some(1.0));
    assert_eq!(i.get_real(x), 0.0);
}

#[test]
fn null_pointers_and_zero_counts() {
    let (u, api) = probe();
    let i = Inst::new(&api, "p", &u.guid(), "", false).unwrap();
    i.init(0.0, None);
    // SAFETY: NULL arrays with zero counts must not be touched; with non-zero counts refused.
    unsafe {
        assert_eq!((api.get_real)(i.c, null(), 0, null_mut()), OK);
        assert_eq!((api.set_real)(i.c, null(), 0, null()), OK);
        assert_eq!((api.get_integer)(i.c, null(), 0, null_mut()), OK);
        assert_eq!((api.get_real)(i.c, null(), 2, null_mut()), ERROR);
        assert!(i.log.messages.last().contains("NULL"));
        let vr = [u.vr("x")];
        assert_eq!((api.get_real)(i.c, vr.as_ptr(), 1, null_mut()), ERROR);
        assert_eq!((api.set_string)(i.c, vr.as_ptr(), 1, null()), ERROR);
        let s: [*const c_char; 1] = [null()];
        assert_eq!((api.set_string)(i.c, vr.as_ptr(), 1, s.as_ptr()), ERROR);
        // NULL component everywhere: fmi2Error, no crash.
        assert_eq!((api.do_step)(null_mut(), 0.0, 0.1, 1), ERROR);
        assert_eq!(
            (api.get_real)(null_mut(), vr.as_ptr(), 1, null_mut()),
            ERROR
        );
        assert_eq!((api.reset)(null_mut()), ERROR);
        (api.free_instance)(null_mut());
        // Huge count.
        assert_eq!(
            (api.get_real)(i.c, vr.as_ptr(), usize::MAX, null_mut()),
            ERROR
        );
        // NULL status pointers.
        assert_eq!((api.get_real_status)(i.c, 2, null_mut()), ERROR);
        assert_eq!((api.get_fmu_state)(i.c, null_mut()), ERROR);
        assert_eq!((api.set_fmu_state)(i.c, null_mut()), ERROR);
        let mut n = 0usize;
        assert_eq!(
            (api.serialized_fmu_state_size)(i.c, null_mut(), &mut n),
            ERROR
        );
        let cats: [*const c_char; 1] = [null()];
        assert_eq!((api.set_debug_logging)(i.c, 1, 1, cats.as_ptr()), ERROR);
        assert_eq!((api.set_debug_logging)(i.c, 1, 1, null()), ERROR);
        assert_eq!((api.set_debug_logging)(i.c, 1, 0, null()), OK);
    }
}

#[test]
fn set_checks_causality_variability_type_and_value_and_loses_nothing() {
    let (u, api) = clog();
    let i = Inst::new(&api, "c", &u.guid(), "", false).unwrap();
    let (x_clog, stiffness, x_tip, force) = (
        u.vr("x_clog"),
        u.vr("stiffness"),
        u.vr("x_tip"),
        u.vr("F_contact.x"),
    );
    assert_eq!(i.set_real(x_clog, 2.8), OK);
    i.init(0.0, None);
    assert_eq!(i.get_real(x_clog), 2.8);
    // Fixed parameter after initialisation.
    assert_eq!(i.set_real(x_clog, 2.9), ERROR);
    assert!(
        i.log.messages.last().contains("fixed parameter"),
        "{}",
        i.log.messages.last()
    );
    assert_eq!(i.get_real(x_clog), 2.8);
    // Output cannot be set.
    assert_eq!(i.set_real(force, 1.0), ERROR);
    assert!(i.log.messages.last().contains("output"));
    // Tunable parameter between steps is fine; NaN and out-of-range are refused.
    assert_eq!(i.set_real(stiffness, 1e5), OK);
    assert_eq!(i.set_real(stiffness, f64::NAN), ERROR);
    assert!(i.log.messages.last().contains("not finite"));
    assert_eq!(i.set_real(stiffness, -1.0), ERROR);
    assert!(i.log.messages.last().contains("outside"));
    assert_eq!(i.get_real(stiffness), 1e5);
    // Unknown vr, wrong type.
    assert_eq!(i.set_real(9999, 1.0), ERROR);
    assert!(i
        .log
        .messages
        .last()
        .contains("unknown value reference 9999"));
    assert_eq!(i.set_integer(x_tip, 1), ERROR);
    assert!(i.log.messages.last().contains("is a Real, not an Integer"));
    // A batch with one bad value changes nothing.
    let vrs = [x_tip, stiffness];
    let vals = [2.9, f64::INFINITY];
    // SAFETY: arrays of length 2.
    assert_eq!(
        unsafe { (api.set_real)(i.c, vrs.as_ptr(), 2, vals.as_ptr()) },
        ERROR
    );
    assert_eq!(i.get_real(x_tip), 2.656);
}

#[test]
fn do_step_checks_time_and_tolerates_real_hosts() {
    let (u, api) = probe();
    let i = Inst::new(&api, "p", &u.guid(), "", false).unwrap();
    i.init(0.0, Some(1.0));
    let x = u.vr("x");
    assert_eq!(i.step(0.0, 0.0), ERROR);
    assert_eq!(i.step(0.0, -0.1), ERROR);
    assert_eq!(i.step(0.0, f64::NAN), ERROR);
    assert_eq!(i.step(0.5, 0.1), ERROR);
    assert!(i.log.messages.last().contains("does not match"));
    assert_eq!(i.step(0.0, 1.5), ERROR);
    assert!(i.log.messages.last().contains("stop time"));
    // Uneven steps a la fmpy/libcosim (0.09999999999999) and a host's time drift.
    let mut t = 0.0;
    for k in 0..9 {
        let h = if k % 2 == 0 { 0.1 - 1e-14 } else { 0.1 + 1e-14 };
        assert_eq!(i.step(t, h), OK, "{:?}", i.log.messages.all());
        t += h;
    }
    // Final step of the remaining time lands on the stop time; a tiny extra step
    // (OMSimulator's ~4e-11 s) just inside the tolerance is still accepted.
    assert_eq!(i.step(t - 4e-13, 1.0 - t), OK);
    assert!((i.get_real(x) - 1.0).abs() < 1e-12);
    let mut last = 0.0;
    // SAFETY: live component.
    unsafe { assert_eq!((api.get_real_status)(i.c, 2, &mut last), OK) };
    assert!((last - 1.0).abs() < 1e-12);
}

#[test]
fn time_does_not_drift_over_many_steps() {
    let (u, api) = probe();
    let i = Inst::new(&api, "p", &u.guid(), "", false).unwrap();
    i.init(0.0, None);
    // 100 000 steps of 0.01 s computed as k*h by the host: the FMU's clock must agree.
    for k in 0..100_000u32 {
        let t = k as f64 * 0.01;
        assert_eq!(i.step(t, 0.01), OK, "step {k}: {}", i.log.messages.last());
    }
    let mut last = 0.0;
    // SAFETY: live component.
    unsafe { assert_eq!((api.get_real_status)(i.c, 2, &mut last), OK) };
    assert!((last - 1000.0).abs() < 1e-9, "{last}");
}

#[test]
fn a_panic_in_the_model_returns_fatal_and_the_host_survives() {
    let (u, api) = probe();
    let i = Inst::new(&api, "p", &u.guid(), "", false).unwrap();
    i.init(0.0, None);
    assert_eq!(i.set_integer(u.vr("mode"), 1), OK);
    assert_eq!(i.step(0.0, 0.1), FATAL);
    assert!(
        i.log.messages.contains("panic"),
        "{:?}",
        i.log.messages.all()
    );
    assert!(i.log.messages.contains("100% on purpose"));
    // Only FreeInstance is allowed now.
    assert_eq!(i.step(0.0, 0.1), ERROR);
    // SAFETY: live component.
    unsafe { assert_eq!((api.reset)(i.c), ERROR) };
    // Another instance of the same library still works.
    let j = Inst::new(&api, "q", &u.guid(), "", false).unwrap();
    j.init(0.0, None);
    assert_eq!(j.step(0.0, 0.1), OK);
}

#[test]
fn model_errors_roll_the_step_back() {
    let (u, api) = probe();
    let i = Inst::new(&api, "p", &u.guid(), "", false).unwrap();
    i.init(0.0, None);
    let (x, mode, steps) = (u.vr("x"), u.vr("mode"), u.vr("steps"));
    assert_eq!(i.step(0.0, 0.1), OK);
    // NaN output: Error, state before the step kept.
    assert_eq!(i.set_integer(mode, 3), OK);
    assert_eq!(i.step(0.1, 0.1), ERROR);
    assert!(
        i.log.messages.last().contains("'x' = NaN"),
        "{}",
        i.log.messages.last()
    );
    assert!((i.get_real(x) - 0.1).abs() < 1e-15);
    let mut n = [0i32];
    // SAFETY: arrays of length 1.
    unsafe { assert_eq!((api.get_integer)(i.c, &steps, 1, n.as_mut_ptr()), OK) };
    assert_eq!(n[0], 1);
    // Error state: step refused, reset works.
    assert_eq!(i.step(0.1, 0.1), ERROR);
    // SAFETY: live component.
    unsafe { assert_eq!((api.reset)(i.c), OK) };
    i.init(0.0, None);
    // Discard: StepFailed, last successful time reported, termination queried.
    assert_eq!(i.set_integer(mode, 4), OK);
    assert_eq!(i.step(0.0, 0.1), DISCARD);
    let mut last = -1.0;
    let mut term = 7;
    // SAFETY: live component, writable outputs.
    unsafe {
        assert_eq!((api.get_real_status)(i.c, 2, &mut last), OK);
        assert_eq!((api.get_boolean_status)(i.c, 3, &mut term), OK);
    }
    assert_eq!(last, 0.0);
    assert_eq!(term, 0);
    // Model asks to terminate.
    // SAFETY: live component.
    unsafe { assert_eq!((api.reset)(i.c), OK) };
    i.init(0.0, None);
    assert_eq!(i.set_integer(mode, 5), OK);
    assert_eq!(i.step(0.0, 0.1), DISCARD);
    // SAFETY: live component.
    unsafe { assert_eq!((api.get_boolean_status)(i.c, 3, &mut term), OK) };
    assert_eq!(term, 1);
}

#[test]
fn fatal_model_error_makes_the_instance_unusable() {
    let (u, api) = probe();
    let i = Inst::new(&api, "p", &u.guid(), "", false).unwrap();
    i.init(0.0, None);
    assert_eq!(i.set_integer(u.vr("mode"), 2), OK);
    assert_eq!(i.step(0.0, 0.1), FATAL);
    assert!(i.log.messages.last().contains("fatally"));
    assert_eq!(i.get_reals(&[u.vr("x")]).0, ERROR);
}

#[test]
fn unsupported_functions_say_so() {
    let (u, api) = probe();
    let i = Inst::new(&api, "p", &u.guid(), "", false).unwrap();
    i.init(0.0, None);
    let vr = [u.vr("x")];
    let mut out = [0.0];
    let order = [1];
    // SAFETY: valid arrays.
    unsafe {
        assert_eq!(
            (api.get_directional_derivative)(
                i.c,
                vr.as_ptr(),
                1,
                vr.as_ptr(),
                1,
                out.as_ptr(),
                out.as_mut_ptr()
            ),
            ERROR
        );
        assert!(i
            .log
            .messages
            .last()
            .contains("providesDirectionalDerivative"));
        assert_eq!(
            (api.set_real_input_derivatives)(i.c, vr.as_ptr(), 1, order.as_ptr(), out.as_ptr()),
            ERROR
        );
        assert!(i.log.messages.last().contains("canInterpolateInputs"));
        assert_eq!(
            (api.get_real_output_derivatives)(
                i.c,
                vr.as_ptr(),
                1,
                order.as_ptr(),
                out.as_mut_ptr()
            ),
            ERROR
        );
        assert!(i.log.messages.last().contains("maxOutputDerivativeOrder"));
        let mut st = 0;
        assert_eq!((api.get_status)(i.c, 0, &mut st), DISCARD);
        assert_eq!((api.get_integer_status)(i.c, 0, &mut st), DISCARD);
        let mut s: *const c_char = null();
        assert_eq!((api.get_string_status)(i.c, 1, &mut s), DISCARD);
    }
}

#[test]
fn debug_logging_categories() {
    let (u, api) = probe();
    let i = Inst::new(&api, "p", &u.guid(), "", false).unwrap();
    let good = CString::new("logCalls").unwrap();
    let bad = CString::new("logNonsense").unwrap();
    let cats = [good.as_ptr()];
    // SAFETY: arrays of length 1.
    unsafe {
        assert_eq!((api.set_debug_logging)(i.c, 1, 1, cats.as_ptr()), OK);
        let cats = [bad.as_ptr()];
        assert_eq!((api.set_debug_logging)(i.c, 1, 1, cats.as_ptr()), ERROR);
    }
    // (the call trace of logCalls follows the error message)
    assert!(
        i.log
            .messages
            .all()
            .iter()
            .any(|l| l.3.contains("logNonsense") && l.3.contains("logStatusError")),
        "{:?}",
        i.log.messages.all()
    );
}

#[test]
fn state_save_restore_and_serialisation_continue_bit_identically() {
    let (u, api) = clog();
    let i = Inst::new(&api, "c", &u.guid(), "", false).unwrap();
    i.init(0.0, None);
    let (x_tip, v_tip, f) = (u.vr("x_tip"), u.vr("v_tip"), u.vr("F_contact.x"));
    let drive = |inst: &Inst, k0: u32, k1: u32| -> Vec<u64> {
        let mut out = vec![];
        for k in k0..k1 {
            let t = k as f64 * 0.01;
            assert_eq!(inst.set_real(x_tip, 2.750 + 0.0005 * t), OK);
            assert_eq!(inst.set_real(v_tip, 0.0005), OK);
            assert_eq!(inst.step(t, 0.01), OK);
            out.push(inst.get_real(f).to_bits());
        }
        out
    };
    drive(&i, 0, 500);
    let s = i.get_state();
    let blob = i.serialize(s);
    let a = drive(&i, 500, 2000);
    assert_eq!(i.set_state(s), OK);
    let b = drive(&i, 500, 2000);
    assert_eq!(a, b);
    i.free_state(s);
    // Into a fresh instance through the serialised blob.
    let j = Inst::new(&api, "d", &u.guid(), "", false).unwrap();
    let (st, s2) = j.deserialize(&blob);
    assert_eq!(st, OK, "{:?}", j.log.messages.all());
    assert_eq!(j.set_state(s2), OK);
    assert_eq!(drive(&j, 500, 2000), a);
    j.free_state(s2);
    // Corrupt, truncated and foreign blobs are refused with a message.
    let mut bad = blob.clone();
    let mid = bad.len() / 2;
    bad[mid] ^= 0x55;
    assert_eq!(j.deserialize(&bad).0, ERROR);
    assert!(
        j.log.messages.last().contains("checksum"),
        "{}",
        j.log.messages.last()
    );
    assert_eq!(j.deserialize(&blob[..blob.len() - 3]).0, ERROR);
    let mut old = blob.clone();
    old[8] = 0; // format version 0
    assert_eq!(j.deserialize(&old).0, ERROR);
    assert!(j.log.messages.last().contains("format version"));
    let (pu, papi) = probe();
    let p = Inst::new(&papi, "p", &pu.guid(), "", false).unwrap();
    assert_eq!(p.deserialize(&blob).0, ERROR);
    assert!(
        p.log.messages.last().contains("another model"),
        "{}",
        p.log.messages.last()
    );
    // An in-memory state of another FMU is refused too.
    let ps = p.get_state();
    assert_eq!(j.set_state(ps), ERROR);
    p.free_state(ps);
}

#[test]
fn string_variables_round_trip() {
    let (u, api) = clog();
    let i = Inst::new(&api, "c", &u.guid(), "", false).unwrap();
    let label = u.vr("label");
    let text = CString::new("grid 7 / aperture 3 — 100%").unwrap();
    let vals = [text.as_ptr()];
    // SAFETY: arrays of length 1.
    unsafe { assert_eq!((api.set_string)(i.c, &label, 1, vals.as_ptr()), OK) };
    i.init(0.0, None);
    let mut out: [*const c_char; 1] = [null()];
    // SAFETY: arrays of length 1; the returned string is valid until the next call.
    unsafe {
        assert_eq!((api.get_string)(i.c, &label, 1, out.as_mut_ptr()), OK);
        assert_eq!(
            std::ffi::CStr::from_ptr(out[0]).to_str().unwrap(),
            "grid 7 / aperture 3 — 100%"
        );
    }
}

#[test]
fn log_calls_traces_every_call_when_asked_for() {
    let (u, api) = probe();
    let i = Inst::new(&api, "p", &u.guid(), "", true).unwrap();
    let cat = CString::new("logCalls").unwrap();
    let cats = [cat.as_ptr()];
    // SAFETY: arrays of length 1.
    unsafe { assert_eq!((api.set_debug_logging)(i.c, 1, 1, cats.as_ptr()), OK) };
    i.init(0.0, None);
    assert_eq!(i.step(0.0, 0.1), OK);
    let calls: Vec<_> = i
        .log
        .messages
        .all()
        .into_iter()
        .filter(|l| l.2 == "logCalls")
        .map(|l| l.3)
        .collect();
    assert!(
        calls
            .iter()
            .any(|c| c.starts_with("fmi2DoStep(currentCommunicationPoint = 0")),
        "{calls:?}"
    );
    assert!(
        calls
            .iter()
            .any(|c| c == "fmi2ExitInitializationMode -> Ok"),
        "{calls:?}"
    );
    // without the category nothing is traced
    let j = Inst::new(&api, "q", &u.guid(), "", true).unwrap();
    j.init(0.0, None);
    assert!(j.log.messages.all().iter().all(|l| l.2 != "logCalls"));
}

#[test]
fn clog_directional_derivatives_match_finite_differences() {
    let (u, api) = clog();
    let i = Inst::new(&api, "c", &u.guid(), "", false).unwrap();
    let (x, v, f, pen) = (
        u.vr("x_tip"),
        u.vr("v_tip"),
        u.vr("F_contact.x"),
        u.vr("penetration"),
    );
    i.init(0.0, None);
    let dd = |unknowns: &[u32], knowns: &[u32], seed: &[f64]| {
        i.directional_derivative(unknowns, knowns, seed)
    };
    let fd = |vr: u32, at: f64, h: f64| -> f64 {
        assert_eq!(i.set_real(vr, at + h), OK);
        let a = i.get_real(f);
        assert_eq!(i.set_real(vr, at - h), OK);
        let b = i.get_real(f);
        assert_eq!(i.set_real(vr, at), OK);
        (a - b) / (2.0 * h)
    };
    // before contact, in contact (intact), then after breakthrough (friction on v)
    for (xt, vt, step_to_break) in [
        (2.750, 0.001, false),
        (2.7565, 0.002, false),
        (2.7565, 0.002, true),
    ] {
        assert_eq!(i.set_real(x, xt), OK);
        assert_eq!(i.set_real(v, vt), OK);
        if step_to_break {
            assert_eq!(i.set_real(x, 2.758), OK); // 400 N: breaks in this step
            assert_eq!(i.step(0.0, 0.01), OK);
            assert_eq!(i.set_real(x, xt), OK);
        }
        let (s, d) = dd(&[f, pen], &[x, v], &[1.0, 0.0]);
        assert_eq!(s, OK, "{}", i.log.messages.last());
        let want_x = fd(x, xt, 1e-7);
        assert!(
            (d[0] - want_x).abs() <= 1e-6 * want_x.abs().max(1.0),
            "∂F/∂x {} vs {want_x}",
            d[0]
        );
        assert_eq!(d[1], 1.0); // ∂penetration/∂x_tip
        let (_, dv) = dd(&[f], &[v], &[1.0]);
        let want_v = fd(v, vt, 1e-7);
        assert!(
            (dv[0] - want_v).abs() <= 1e-5 * want_v.abs().max(1.0),
            "∂F/∂v {} vs {want_v}",
            dv[0]
        );
    }
    // a linear combination of seeds
    let (_, both) = dd(&[f], &[x, v], &[2.0, 3.0]);
    let (_, ox) = dd(&[f], &[x], &[1.0]);
    let (_, ov) = dd(&[f], &[v], &[1.0]);
    assert!((both[0] - (2.0 * ox[0] + 3.0 * ov[0])).abs() < 1e-9);
    // wrong roles and NaN seeds are refused
    assert_eq!(dd(&[x], &[v], &[1.0]).0, ERROR);
    assert!(i.log.messages.last().contains("is not an output"));
    assert_eq!(dd(&[f], &[f], &[1.0]).0, ERROR);
    assert!(i
        .log
        .messages
        .last()
        .contains("is not an input or parameter"));
    assert_eq!(dd(&[f], &[x], &[f64::NAN]).0, ERROR);
    // SAFETY: NULL arrays with non-zero counts must be refused before any read.
    unsafe {
        assert_eq!(
            (api.get_directional_derivative)(i.c, null(), 1, null(), 0, null(), null_mut()),
            ERROR
        );
        assert_eq!(
            (api.get_directional_derivative)(i.c, null(), 0, null(), 0, null(), null_mut()),
            OK
        );
    }
}
