//! LeachateRobot.fmu through the raw C ABI: state save/restore mid-run, bad input,
//! unreachable targets, parameter rules.
use integration_tests::*;
use std::ffi::c_int;

fn robot() -> (Unpacked, Api) {
    let u = Unpacked::new("LeachateRobot");
    let api = Api::load(&u.library());
    (u, api)
}

fn run(i: &Inst, from: u32, to: u32, vrs: &[u32]) -> Vec<u64> {
    let mut out = vec![];
    for k in from..to {
        assert_eq!(
            i.step(k as f64 * 0.01, 0.01),
            OK,
            "{}",
            i.log.messages.last()
        );
        let (s, v) = i.get_reals(vrs);
        assert_eq!(s, OK);
        out.extend(v.iter().map(|x| x.to_bits()));
    }
    out
}

#[test]
fn state_restore_mid_run_continues_bit_identically() {
    let (u, api) = robot();
    let vrs: Vec<u32> = [
        "tcp_error.x",
        "tcp_error.y",
        "tcp_error.z",
        "p_load[2]",
        "spool[3]",
        "q[5]",
    ]
    .iter()
    .map(|n| u.vr(n))
    .collect();
    let i = Inst::new(&api, "r", &u.guid(), "", false).unwrap();
    i.init(0.0, Some(40.0));
    run(&i, 0, 1000, &vrs);
    let s = i.get_state();
    let blob = i.serialize(s);
    let a = run(&i, 1000, 1500, &vrs);
    let st = i.set_state(s);
    assert_eq!(st, OK, "{}", i.log.messages.last());
    assert_eq!(run(&i, 1000, 1500, &vrs), a, "in-memory state");
    i.free_state(s);
    let j = Inst::new(&api, "fresh", &u.guid(), "", false).unwrap();
    let (st, s2) = j.deserialize(&blob);
    assert_eq!(st, OK, "{:?}", j.log.messages.all());
    assert_eq!(j.set_state(s2), OK);
    assert_eq!(
        run(&j, 1000, 1500, &vrs),
        a,
        "serialised state in a fresh instance"
    );
    j.free_state(s2);
    // a clog blob is refused by the robot
    let c = Unpacked::new("ClogContact");
    let capi = Api::load(&c.library());
    let ci = Inst::new(&capi, "c", &c.guid(), "", false).unwrap();
    let cs = ci.get_state();
    let cblob = ci.serialize(cs);
    ci.free_state(cs);
    assert_eq!(j.deserialize(&cblob).0, ERROR);
    assert!(
        j.log.messages.last().contains("another model"),
        "{}",
        j.log.messages.last()
    );
}

#[test]
fn bad_inputs_are_refused_and_lose_nothing() {
    let (u, api) = robot();
    let i = Inst::new(&api, "r", &u.guid(), "", false).unwrap();
    i.init(0.0, None);
    let (fx, ps, ex) = (u.vr("F_tool.x"), u.vr("p_supply"), u.vr("tcp_error.x"));
    run(&i, 0, 10, &[ex]);
    assert_eq!(i.set_real(fx, f64::NAN), ERROR);
    assert_eq!(i.set_real(fx, f64::INFINITY), ERROR);
    assert!(i.log.messages.last().contains("not finite"));
    // a failed supply is physics, not an error: the step is served, the joints that can no
    // longer hold their load say so; a negative pressure is refused and changes nothing
    assert_eq!(i.set_real(ps, 0.0), OK);
    assert_eq!(i.step(0.1, 0.01), OK, "{}", i.log.messages.last());
    assert!(
        i.log
            .messages
            .all()
            .iter()
            .any(|m| m.3.contains("cannot hold its load")),
        "{:?}",
        i.log.messages.all()
    );
    let before = i.get_real(ex);
    assert_eq!(i.set_real(ps, -1.0), ERROR);
    assert_eq!(i.get_real(ps), 0.0);
    assert_eq!(i.step(0.11, 0.01), OK);
    assert_ne!(i.get_real(ex), before, "the arm moves on under gravity");
    // fixed parameters cannot change after initialisation, tunable ones can
    let comp = u.vr("compensation");
    let hyd = u.vr("hydraulics");
    assert_eq!(i.set_boolean(hyd, false), ERROR);
    assert!(i.log.messages.last().contains("fixed parameter"));
    assert_eq!(i.set_integer(comp, 7), ERROR);
    assert!(i.log.messages.last().contains("outside"));
}

#[test]
fn unreachable_tcp_target_warns_and_holds() {
    let (u, api) = robot();
    let i = Inst::new(&api, "r", &u.guid(), "", false).unwrap();
    assert_eq!(i.set_integer(u.vr("trajectory"), 1), OK);
    i.init(0.0, None);
    let (tx, valid) = (u.vr("tcp_target.x"), u.vr("command_valid"));
    assert_eq!(i.step(0.0, 0.01), OK);
    assert_eq!(i.set_real(tx, 9.0), OK);
    assert_eq!(i.step(0.01, 0.01), OK);
    let w: Vec<_> = i
        .log
        .messages
        .all()
        .into_iter()
        .filter(|l| l.1 == WARNING)
        .collect();
    assert!(
        w.iter()
            .any(|l| l.3.contains("unreachable") && l.3.contains("holding")),
        "{w:?}"
    );
    let mut b: c_int = 1;
    // SAFETY: arrays of length 1.
    unsafe { assert_eq!((api.get_boolean)(i.c, &valid, 1, &mut b), OK) };
    assert_eq!(b, 0);
    let (s, v) = i.get_reals(&[u.vr("tcp.x"), u.vr("tcp.y"), u.vr("tcp.z")]);
    assert_eq!(s, OK);
    assert!(v.iter().all(|x| x.is_finite()));
    assert!((v[0] - 2.656).abs() < 1e-3, "held near B: {v:?}");
}

#[test]
fn restore_after_a_tunable_change_continues_bit_identically() {
    // Regression: the frozen Jacobian once outlived a plant rebuild, so a restored run
    // (which rebuilds the factorisation from the new plant) diverged in the last bits.
    let (u, api) = robot();
    let vrs: Vec<u32> = ["tcp_error.x", "tcp_error.z", "spool[2]"]
        .iter()
        .map(|n| u.vr(n))
        .collect();
    let i = Inst::new(&api, "r", &u.guid(), "", false).unwrap();
    i.init(0.0, None);
    // the Jacobian is refreshed at t = 3.00 s; change a gain one step later, save one after
    run(&i, 0, 301, &vrs);
    assert_eq!(i.set_real(u.vr("servo[2].K_v"), 6.0), OK);
    run(&i, 301, 302, &vrs);
    let s = i.get_state();
    let blob = i.serialize(s);
    i.free_state(s);
    let a = run(&i, 302, 700, &vrs);
    let j = Inst::new(&api, "fresh", &u.guid(), "", false).unwrap();
    let (st, s2) = j.deserialize(&blob);
    assert_eq!(st, OK);
    assert_eq!(j.set_state(s2), OK);
    j.free_state(s2);
    assert_eq!(run(&j, 302, 700, &vrs), a);
}
