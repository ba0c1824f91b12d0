//! Runs every row of docs/bad-input.md against LeachateRobot.fmu (FMI 2.0 Co-Simulation and
//! Model Exchange, and its FMI 3.0 twin): status and message as documented, and (where the row says "no effect") the instance unchanged and usable.
use integration_tests::*;
use std::ffi::{c_char, CString};
use std::ptr::{null, null_mut};

struct Row {
    case: String,
    status: Option<Status>,
    message: String,
    /// What must hold afterwards (the table's last column), checked by [`run`].
    then: String,
}

/// The unsampled huge step (s, ≈ 4 months): at rest the error control takes steps of
/// about an hour (the reducer friction's regularised band and the chambers' slow common
/// mode bound them), so 1e9 s would need more than the 100 000 steps a doStep may take.
const HUGE_UNSAMPLED: f64 = 1e7;

fn rows() -> Vec<Row> {
    let text =
        std::fs::read_to_string(root().join("docs/bad-input.md")).expect("docs/bad-input.md");
    text.lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| case") && !l.starts_with("|---"))
        .map(|l| {
            let cells: Vec<String> = l.split('|').map(|c| c.trim().to_string()).collect();
            let status = match cells[3].as_str() {
                "fmi2OK" | "fmi3OK" => Some(OK),
                "fmi2Warning" | "fmi3Warning" => Some(WARNING),
                "fmi2Discard" | "fmi3Discard" => Some(DISCARD),
                "fmi2Error" | "fmi3Error" => Some(ERROR),
                "fmi2Fatal" | "fmi3Fatal" => Some(FATAL),
                _ => None, // a NULL component or instance
            };
            Row {
                case: cells[1].clone(),
                status,
                message: cells[4].clone(),
                then: cells[5].clone(),
            }
        })
        .collect()
}

/// `blob` with every 8-byte copy of `old` in its payload replaced by `new`, the SHA-256
/// recomputed: a forged state only validation can refuse.
fn forge(blob: &[u8], old: f64, new: f64) -> Vec<u8> {
    let (start, end) = state_blob::payload_span(blob);
    let mut b = blob.to_vec();
    let (o, n) = (old.to_le_bytes(), new.to_le_bytes());
    let mut copies = 0;
    let mut i = start;
    while i + 8 <= end {
        if b[i..i + 8] == o {
            b[i..i + 8].copy_from_slice(&n);
            copies += 1;
            i += 8;
        } else {
            i += 1;
        }
    }
    assert!(copies > 0, "{old} is not in the payload");
    state_blob::reseal(b)
}

/// The ClogContact rows: (status, messages), with "no effect" checked.
fn run_clog(case: &str) -> (Option<Status>, Vec<String>) {
    let u = Unpacked::new("ClogContact");
    let api = Api::load(&u.library());
    let i = Inst::new(&api, "c", &u.guid(), "", false).unwrap();
    let twin = Inst::new(&api, "twin", &u.guid(), "", false).unwrap();
    let label = u.vr("label");
    let x_tip = u.vr("x_tip");
    for inst in [&i, &twin] {
        inst.init(0.0, None);
        assert_eq!(inst.set_real(x_tip, 2.7565), OK);
        assert_eq!(inst.step(0.0, 0.01), OK);
    }
    let get_label = |inst: &Inst| {
        let mut p: *const c_char = null();
        // SAFETY: arrays of length 1; the string is read before the next call.
        unsafe {
            assert_eq!((api.get_string)(inst.c, &label, 1, &mut p), OK);
            std::ffi::CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    let friction = u.vr("friction_force");
    let s = match case {
        "refused-tunable-clog" => i.set_real(friction, 300.0),
        "oversized-string" => {
            let big = CString::new(vec![b'x'; 100_000]).unwrap();
            let p = [big.as_ptr()];
            // SAFETY: arrays of length 1, a NUL-terminated string.
            unsafe { (api.set_string)(i.c, &label, 1, p.as_ptr()) }
        }
        other => panic!("no ClogContact case '{other}'"),
    };
    let msgs = i.log.messages.all().into_iter().map(|l| l.3).collect();
    // then: nothing changed, and the instance steps exactly like its twin
    assert_eq!(i.get_real(friction), 20.0, "{case}");
    assert_eq!(get_label(&i), "clog", "{case}");
    for k in 1..50 {
        assert_eq!(i.step(k as f64 * 0.01, 0.01), OK, "{case}");
        assert_eq!(twin.step(k as f64 * 0.01, 0.01), OK);
    }
    let probe = [
        u.vr("F_contact.x"),
        u.vr("peak_force"),
        u.vr("breakthrough_time"),
    ];
    assert_eq!(i.get_reals(&probe), twin.get_reals(&probe), "{case}");
    (Some(s), msgs)
}

/// Runs `case`; returns (status, all messages) and checks what the "then" column says.
/// The Model Exchange rows: on LeachateRobot in continuous-time mode (unless the row says
/// otherwise); "no effect" checks the states read back and the derivatives evaluate.
fn run_me(case: &str, then: &str) -> (Option<Status>, Vec<String>) {
    const NX: usize = 51;
    let u = Unpacked::new("LeachateRobot");
    let api = Api::load(&u.library());
    let guid = u.guid();
    if case == "me-bad-fmu-type" {
        let e = Inst::new_as(&api, "r", &guid, "", false, 7)
            .err()
            .expect("refused");
        return (None, e.into_iter().map(|l| l.3).collect());
    }
    let i = Inst::new_me(&api, "r", &guid, "", false).unwrap();
    if case == "me-derivatives-before-init" {
        let s = i.get_derivatives(NX).0;
        let msgs = i.log.messages.all().into_iter().map(|l| l.3).collect();
        i.init_me(0.0);
        assert_eq!(i.get_derivatives(NX).0, OK, "{case}: usable after");
        return (Some(s), msgs);
    }
    i.init_me(0.0);
    assert_eq!(i.set_time(0.5), OK);
    let (_, x0) = i.get_states(NX);
    let me = i.me();
    let s = match case {
        "me-nan-state" => {
            let mut x = x0.clone();
            x[7] = f64::NAN;
            i.set_states(&x)
        }
        "me-short-states" => i.set_states(&x0[..NX - 1]),
        // SAFETY: a NULL array with a count is what is refused.
        "me-null-states" => unsafe { (me.get_derivatives)(i.c, null_mut(), NX) },
        "me-null-event-info" => {
            assert_eq!(i.enter_event_mode(), OK);
            // SAFETY: a NULL struct pointer is what is refused.
            let s = unsafe { (me.new_discrete_states)(i.c, null_mut()) };
            assert_eq!(
                i.new_discrete_states().0,
                OK,
                "{case}: the iteration goes on"
            );
            assert_eq!(i.enter_continuous_time_mode(), OK);
            s
        }
        "me-time-before-start" => i.set_time(-1.0),
        "me-time-nan" => i.set_time(f64::NAN),
        "me-integer-in-continuous-time" => i.set_integer(u.vr("compensation"), 1),
        "me-parameter-in-continuous-time" => i.set_real(u.vr("comp.stiffness_scale"), 1.1),
        "me-do-step" => i.step(0.5, 0.01),
        other => panic!("no Model Exchange case '{other}'"),
    };
    let msgs: Vec<String> = i.log.messages.all().into_iter().map(|l| l.3).collect();
    assert_eq!(then, "no effect", "{case}");
    assert_eq!(i.get_states(NX), (OK, x0), "{case}: the states changed");
    let (st, dx) = i.get_derivatives(NX);
    assert!(
        st == OK && dx.iter().all(|d| d.is_finite()),
        "{case}: not usable after"
    );
    (Some(s), msgs)
}

/// The FMI 3.0 rows, on the FMI 3.0 twin of LeachateRobot through fmu-check's FMI 3.0 host:
/// "no effect" compares one more step's outputs with a twin that never had the bad call.
fn run_fmi3(case: &str, then: &str) -> (Option<Status>, Vec<String>) {
    use fmu_check::fuzz3::Fmu3;
    use fmu_check::host3::{Inst3, Kind3};
    let f = Fmu3::open(&root().join("target/fmu/fmi3/LeachateRobot.fmu")).expect("FMI 3.0 FMU");
    let api = &f.api;
    let msgs = |i: &Inst3| i.log.since(0);
    let vr = |name: &str| {
        f.u.md
            .floats
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no Float64 {name}"))
            .vr
    };
    let cs = Kind3::CoSimulation { event_mode: false };
    if case == "fmi3-wrong-token" {
        let token = "{00000000-0000-0000-0000-000000000000}";
        return match Inst3::instantiate(api, &f.u, cs, token) {
            Err(logged) => (None, logged),
            Ok(_) => panic!("{case}: an instance with a wrong token was made"),
        };
    }
    let kind = match case {
        "fmi3-step-in-event-mode" => Kind3::CoSimulation { event_mode: true },
        "fmi3-me-set-time-in-event-mode" | "fmi3-me-do-step" | "fmi3-me-null-states" => {
            Kind3::ModelExchange
        }
        _ => cs,
    };
    let start = |kind: Kind3| {
        let i = Inst3::new(api, &f.u, kind, &f.u.md.token).expect("instance");
        assert_eq!(i.enter_init(None, 0.0, None), OK);
        assert_eq!(i.call(api.exit_initialization_mode), OK);
        if kind == cs {
            assert_eq!(i.do_step(0.0, 0.01).0, OK);
        }
        i
    };
    let (i, twin) = (start(kind), start(kind));
    let q = vr("q");
    let s = match case {
        "fmi3-nan-input" => i.set_float64(&[vr("F_tool.x")], &[f64::NAN]),
        "fmi3-wrong-nvalues" => i.get_float64(&[q], 4).0,
        "fmi3-set-time" => i.set_float64(&[0xFFFF_FF00], &[1.0]),
        "fmi3-negative-step" => i.do_step(0.01, -0.01).0,
        "fmi3-null-flag" => {
            let (mut b, mut last) = ([0u8; 2], 0.0);
            let p = b.as_mut_ptr();
            // SAFETY: a live instance; the NULL first flag is what is refused, the rest
            // are writable.
            unsafe {
                (api.do_step)(
                    i.c,
                    0.01,
                    0.01,
                    false,
                    std::ptr::null_mut(),
                    p,
                    p.add(1),
                    &mut last,
                )
            }
        }
        "fmi3-event-mode-not-used" => i.call(api.enter_event_mode),
        "fmi3-step-in-event-mode" => i.do_step(0.0, 0.01).0,
        "fmi3-me-set-time-in-event-mode" => i.set_time(0.5),
        "fmi3-me-do-step" => i.do_step(0.0, 0.01).0,
        // SAFETY: a live instance; the NULL array with a count is what is refused.
        "fmi3-me-null-states" => unsafe {
            (api.get_continuous_states)(i.c, std::ptr::null_mut(), f.u.md.states)
        },
        other => panic!("no FMI 3.0 case '{other}'"),
    };
    let messages = msgs(&i);
    assert_eq!(then, "no effect", "{case}");
    // one more step (or, in Event Mode, leaving it and a step of the interface) on both
    let (outs, n): (Vec<u32>, usize) = {
        let o: Vec<_> =
            f.u.md
                .floats
                .iter()
                .filter(|v| v.causality == "output")
                .collect();
        (
            o.iter().map(|v| v.vr).collect(),
            o.iter().map(|v| v.n).sum(),
        )
    };
    let after = |j: &Inst3| -> Vec<u64> {
        match kind {
            Kind3::ModelExchange => {
                assert_eq!(j.update_discrete_states().0, OK, "{case}");
                assert_eq!(j.call(api.enter_continuous_time_mode), OK, "{case}");
                assert_eq!(j.set_time(0.001), OK, "{case}");
            }
            Kind3::CoSimulation { event_mode: true } => {
                assert_eq!(j.update_discrete_states().0, OK, "{case}");
                assert_eq!(j.call(api.enter_step_mode), OK, "{case}");
                assert_eq!(j.do_step(0.0, 0.01).0, OK, "{case}");
            }
            _ => assert_eq!(j.do_step(0.01, 0.01).0, OK, "{case}: not usable after"),
        }
        let (st, v) = j.get_float64(&outs, n);
        assert_eq!(st, OK, "{case}");
        v.iter().map(|x| x.to_bits()).collect()
    };
    assert_eq!(
        after(&i),
        after(&twin),
        "{case}: the bad call changed something"
    );
    (Some(s), messages)
}

fn run(case: &str, then: &str) -> (Option<Status>, Vec<String>) {
    if case.starts_with("me-") {
        return run_me(case, then);
    }
    if case.starts_with("fmi3-") {
        return run_fmi3(case, then);
    }
    if matches!(case, "refused-tunable-clog" | "oversized-string") {
        assert!(then.starts_with("no effect"), "{case}");
        return run_clog(case);
    }
    let u = Unpacked::new("LeachateRobot");
    let api = Api::load(&u.library());
    let guid = u.guid();
    let msgs = |i: &Inst| {
        i.log
            .messages
            .all()
            .into_iter()
            .map(|l| l.3)
            .collect::<Vec<_>>()
    };
    if case == "wrong-guid" {
        let e = Inst::new(
            &api,
            "r",
            "{00000000-0000-0000-0000-000000000000}",
            "",
            false,
        )
        .err()
        .expect("refused");
        return (None, e.into_iter().map(|l| l.3).collect());
    }
    if case == "oversized-name" {
        let e = Inst::new(&api, &"r".repeat(5000), &guid, "", false)
            .err()
            .expect("refused");
        return (None, e.into_iter().map(|l| l.3).collect());
    }
    let i = Inst::new(&api, "r", &guid, "", false).unwrap();
    let vr = |n: &str| u.vr(n);
    // cases before initialisation
    let pre: Option<Status> = match case {
        "neg-inf-parameter" => Some(i.set_real(vr("robot.L2"), f64::NEG_INFINITY)),
        "illegal-sequence" => Some(i.step(0.0, 0.01)),
        "supply-below-load-at-init" => {
            assert_eq!(i.set_real(vr("p_supply"), 1.5e6), OK);
            assert_eq!(i.setup(0.0, None), OK);
            assert_eq!(i.enter_init(), OK);
            Some(i.exit_init())
        }
        "unreachable-tcp-target" => {
            assert_eq!(i.set_integer(vr("trajectory"), 1), OK);
            None
        }
        "joint-target-out-of-range" => {
            assert_eq!(i.set_integer(vr("trajectory"), 0), OK);
            None
        }
        "huge-step-unsampled" => {
            assert_eq!(i.set_real(vr("tcp_error.sample_period"), 0.0), OK);
            None
        }
        _ => None,
    };
    if let Some(s) = pre {
        let m = msgs(&i);
        match then {
            "stays in initialisation mode" => {
                // still in initialisation mode: a supply that holds the load is taken
                // and initialisation then completes
                assert_eq!(i.set_real(vr("p_supply"), 21e6), OK, "{case}");
                assert_eq!(i.exit_init(), OK, "{case}: {}", i.log.messages.last());
                assert_eq!(i.step(0.0, 0.01), OK, "{case}");
            }
            "no effect" => {
                // refused before initialisation: initialisation then runs normally
                i.init(0.0, None);
                assert_eq!(i.step(0.0, 0.01), OK, "{case}: {}", i.log.messages.last());
            }
            other => panic!("{case}: no check for then = '{other}'"),
        }
        return (Some(s), m);
    }
    i.init(
        0.0,
        if case == "past-stop-time" {
            Some(1.0)
        } else {
            None
        },
    );
    assert_eq!(i.step(0.0, 0.01), OK);
    let probe = [
        vr("tcp_error.x"),
        vr("tcp_error.z"),
        vr("F_tool.x"),
        vr("p_supply"),
    ];
    let before = i.get_reals(&probe).1;
    let theta_d: Vec<u32> = (1..=5).map(|k| vr(&format!("theta_d[{k}]"))).collect();
    let command_before = i.get_reals(&theta_d).1;
    let t = 0.01;
    // SAFETY: pointers are NULL or valid for the counts passed, as each row says.
    let s = unsafe {
        match case {
            "nan-input" => i.set_real(vr("F_tool.x"), f64::NAN),
            "inf-input" => i.set_real(vr("F_tool.x"), f64::INFINITY),
            "huge-input" => i.set_real(vr("F_tool.x"), 1e300),
            "denormal-input" => i.set_real(vr("F_tool.x"), 1e-310),
            "negative-step" => i.step(t, -0.01),
            "zero-step" => i.step(t, 0.0),
            "nan-step" => i.step(t, f64::NAN),
            "denormal-step" => i.step(t, 1e-310),
            "huge-step" => i.step(t, 1e9),
            "huge-step-unsampled" => i.step(t, HUGE_UNSAMPLED),
            "wrong-communication-point" => i.step(5.0, 0.01),
            "past-stop-time" => i.step(t, 2.0),
            "unknown-vr" => i.set_real(999_999, 1.0),
            "wrong-type" => i.set_integer(vr("F_tool.x"), 1),
            "null-vr" => {
                let mut out = [0.0; 2];
                (api.get_real)(i.c, null(), 2, out.as_mut_ptr())
            }
            "null-value" => {
                let v = [vr("F_tool.x")];
                (api.set_real)(i.c, v.as_ptr(), 1, null())
            }
            "zero-count-null" => (api.get_real)(i.c, null(), 0, null_mut()),
            "huge-count" => {
                let v = [vr("F_tool.x")];
                let mut out = [0.0];
                (api.get_real)(i.c, v.as_ptr(), 1 << 30, out.as_mut_ptr())
            }
            "fixed-after-init" => i.set_boolean(vr("hydraulics"), false),
            "tunable-out-of-range" => i.set_integer(vr("compensation"), 7),
            "output-set" => i.set_real(vr("tcp.x"), 1.0),
            "input-derivative-order" | "input-derivative-held" | "input-derivative-null" => {
                let name = if case == "input-derivative-held" {
                    "q_target[1]"
                } else {
                    "F_tool.x"
                };
                let (v, value) = ([vr(name)], [1.0]);
                let order = [if case == "input-derivative-order" {
                    2
                } else {
                    1
                }];
                let order_ptr = if case == "input-derivative-null" {
                    null()
                } else {
                    order.as_ptr()
                };
                (api.set_real_input_derivatives)(i.c, v.as_ptr(), 1, order_ptr, value.as_ptr())
            }
            "output-derivative-order" => {
                let (v, order, mut out) = ([vr("tcp.x")], [2], [0.0]);
                (api.get_real_output_derivatives)(
                    i.c,
                    v.as_ptr(),
                    1,
                    order.as_ptr(),
                    out.as_mut_ptr(),
                )
            }
            "unreachable-tcp-target" => {
                assert_eq!(i.set_real(vr("tcp_target.x"), 9.0), OK);
                i.step(t, 0.01)
            }
            "joint-target-out-of-range" => {
                assert_eq!(i.set_real(vr("q_target[2]"), 3.0), OK);
                i.step(t, 0.01)
            }
            "supply-below-load" | "supply-failure" => {
                let p = if case == "supply-failure" { 0.0 } else { 1.5e6 };
                assert_eq!(i.set_real(vr("p_supply"), p), OK);
                let mut s = OK;
                for k in 1..50 {
                    s = s.max(i.step(k as f64 * 0.01, 0.01));
                }
                s
            }
            "foreign-state" | "old-format-state" | "corrupt-state" => {
                let blob = if case == "foreign-state" {
                    let c = Unpacked::new("ClogContact");
                    let capi = Api::load(&c.library());
                    let ci = Inst::new(&capi, "c", &c.guid(), "", false).unwrap();
                    let s = ci.get_state();
                    let b = ci.serialize(s);
                    ci.free_state(s);
                    b
                } else {
                    let s = i.get_state();
                    let mut b = i.serialize(s);
                    i.free_state(s);
                    if case == "old-format-state" {
                        b[8..12].copy_from_slice(&0u32.to_le_bytes());
                    } else {
                        let k = b.len() / 3;
                        b[k] ^= 0x10;
                    }
                    b
                };
                i.deserialize(&blob).0
            }
            "refused-tunable" => {
                let tol = vr("solver.tolerance");
                let old = i.get_real(tol);
                let s = i.set_real(tol, 1e-13);
                assert_eq!(i.get_real(tol), old, "refused-tunable: the value changed");
                s
            }
            "forged-state-range"
            | "forged-state-nan"
            | "forged-state-internal"
            | "forged-state-clock"
            | "oversized-state" => {
                let s = i.get_state();
                let blob = i.serialize(s);
                i.free_state(s);
                let forged = match case {
                    "forged-state-range" => forge(&blob, i.get_real(vr("actuator[5].beta")), -1.0),
                    "forged-state-nan" => forge(&blob, i.get_real(vr("robot.L3")), f64::NAN),
                    "forged-state-internal" => forge(&blob, 21e6, 20e6),
                    "forged-state-clock" => {
                        // the clock closes the payload: time and compensation, then
                        // the life-cycle state and two flags
                        let mut b = blob.clone();
                        let end = b.len() - 32;
                        let at = end - 3 - 16;
                        assert_eq!(f64::from_le_bytes(b[at..at + 8].try_into().unwrap()), t);
                        b[at..at + 8].copy_from_slice(&(-5.0f64).to_le_bytes());
                        state_blob::reseal(b)
                    }
                    _ => vec![0u8; 17 * 1024 * 1024],
                };
                let (st, state) = i.deserialize(&forged);
                assert!(state.is_null(), "{case}: a state was created");
                st
            }
            "unknown-log-category" => {
                let c = CString::new("logNonsense").unwrap();
                let p: [*const c_char; 1] = [c.as_ptr()];
                (api.set_debug_logging)(i.c, 1, 1, p.as_ptr())
            }
            other => panic!("docs/bad-input.md names case '{other}' that this test does not know"),
        }
    };
    let after_msgs = msgs(&i);
    let last_time = || {
        let mut x = f64::NAN;
        // SAFETY: live component, writable f64 (kind 2 = fmi2LastSuccessfulTime).
        assert_eq!(unsafe { (api.get_real_status)(i.c, 2, &mut x) }, OK);
        x
    };
    let command_valid = || {
        let v = vr("command_valid");
        let mut b = 1;
        // SAFETY: arrays of length 1.
        assert_eq!(unsafe { (api.get_boolean)(i.c, &v, 1, &mut b) }, OK);
        b != 0
    };
    match then {
        t_ if t_.starts_with("no effect") => {
            assert_eq!(s, ERROR, "{case}: 'no effect' is for refusals");
            // values unchanged and the instance steps on
            assert_eq!(i.get_reals(&probe).1, before, "{case}: values changed");
            assert_eq!(
                i.step(t, 0.01),
                OK,
                "{case}: not usable after the refused call: {}",
                i.log.messages.last()
            );
        }
        "accepted (finite, in range)" => assert_eq!(i.get_real(vr("F_tool.x")), 1e-310),
        "a step of 1e-310 s" => {
            // 0.01 + 1e-310 rounds to 0.01: the next step starts where the host expects
            assert_eq!(last_time(), t + 1e-310);
            assert_eq!(i.step(t, 0.01), OK, "{case}");
        }
        t_ if t_.starts_with("served") => {
            assert_eq!(last_time(), t + HUGE_UNSAMPLED, "{case}")
        }
        "nothing read" | "no pointer read" => {
            // the call touched no pointer (NULL, or a count beyond the buffers) and the
            // instance steps on
            assert_eq!(i.step(t, 0.01), OK, "{case}");
        }
        "last valid command held" | "last valid command held, `command_valid = false`" => {
            assert_eq!(
                i.get_reals(&theta_d).1,
                command_before,
                "{case}: the command moved"
            );
            assert_eq!(i.step(t + 0.01, 0.01), OK, "{case}");
            assert_eq!(i.get_reals(&theta_d).1, command_before, "{case}: not held");
            if then.contains("command_valid = false") {
                assert!(!command_valid(), "{case}: command_valid is true");
            }
        }
        "the arm sags (physics), warned once per joint" => {
            let warned: Vec<&String> = after_msgs
                .iter()
                .filter(|m| m.contains("cannot hold its load"))
                .collect();
            assert!(!warned.is_empty(), "{case}: no warning");
            for j in 1..=5 {
                let n = warned
                    .iter()
                    .filter(|m| m.starts_with(&format!("J{j}:")))
                    .count();
                assert!(n <= 1, "{case}: J{j} warned {n} times: {warned:?}");
            }
            let sag = i.get_real(vr("tcp_error.z"));
            assert!(sag < -1e-3, "{case}: the arm did not sag ({sag} m)");
        }
        other => panic!("{case}: no check for then = '{other}'"),
    }
    (Some(s), after_msgs)
}

#[test]
fn every_row_of_the_bad_input_matrix_holds() {
    let rows = rows();
    assert!(rows.len() >= 30, "only {} rows", rows.len());
    for r in rows {
        let (status, messages) = if r.status.is_none() {
            // no component was created: nothing can follow
            assert_eq!(r.then, "nothing created", "{}", r.case);
            run(&r.case, "")
        } else {
            run(&r.case, &r.then)
        };
        assert_eq!(status, r.status, "{}: status", r.case);
        if !r.message.is_empty() {
            assert!(
                messages.iter().any(|m| m.contains(&r.message)),
                "{}: no message containing '{}' in {messages:?}",
                r.case,
                r.message
            );
        }
    }
}
