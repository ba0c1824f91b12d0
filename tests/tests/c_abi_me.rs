//! FMI 2.0 Model Exchange through the raw C ABI, as a C master would call it: the
//! fmuType check, every ME function's state check and NULL/count handling, refusals that
//! change nothing, the robot's directional derivatives against differences of its own
//! fmi2GetDerivatives, the clog's event indicators and event iteration, and FMU states
//! that do not cross from one interface to the other.
use integration_tests::*;
use std::ptr::{null, null_mut};

const NX: usize = 51;

fn robot() -> (Unpacked, Api) {
    let u = Unpacked::new("LeachateRobot");
    let api = Api::load(&u.library());
    (u, api)
}

fn clog() -> (Unpacked, Api) {
    let u = Unpacked::new("ClogContact");
    let api = Api::load(&u.library());
    (u, api)
}

#[test]
fn instantiate_takes_both_interfaces_and_refuses_other_types() {
    let (u, api) = robot();
    assert!(Inst::new_me(&api, "me", &u.guid(), "", false).is_ok());
    assert!(Inst::new(&api, "cs", &u.guid(), "", false).is_ok());
    let err = Inst::new_as(&api, "x", &u.guid(), "", false, 7)
        .err()
        .expect("fmuType 7 refused");
    assert!(err.iter().any(|l| l.3.contains("fmuType 7")), "{err:?}");
    // a Co-Simulation-only FMU refuses Model Exchange with a message
    let p = Unpacked::from_file(&test_fmu_path("GlueProbe"), "GlueProbe");
    let papi = Api::load(&p.library());
    let err = Inst::new_me(&papi, "p", &p.guid(), "", false)
        .err()
        .expect("refused");
    assert!(
        err.iter().any(|l| l.3.contains("Co-Simulation only")),
        "{err:?}"
    );
}

#[test]
fn every_model_exchange_function_checks_its_state() {
    let (u, api) = robot();
    let i = Inst::new_me(&api, "me", &u.guid(), "", false).unwrap();
    // instantiated: only the nominals are available
    assert_eq!(i.get_nominals(NX).0, OK);
    assert_eq!(i.get_states(NX).0, ERROR);
    assert_eq!(i.get_derivatives(NX).0, ERROR);
    assert_eq!(i.set_time(1.0), ERROR);
    assert_eq!(i.enter_event_mode(), ERROR);
    assert_eq!(i.enter_continuous_time_mode(), ERROR);
    assert_eq!(i.new_discrete_states().0, ERROR);
    assert_eq!(i.completed_integrator_step().0, ERROR);
    assert!(i.log.messages.contains("Illegal call sequence"));
    // Co-Simulation's functions are refused in a Model Exchange instance, with the reason
    i.init(0.0, None);
    i.log.messages.clear();
    assert_eq!(i.step(0.0, 0.01), ERROR);
    assert!(i.log.messages.contains("not a function of Model Exchange"));
    // event mode after initialisation
    assert_eq!(
        i.set_states(&[0.0; NX]),
        ERROR,
        "states only in continuous time"
    );
    assert_eq!(i.completed_integrator_step().0, ERROR);
    let (s, e) = i.new_discrete_states();
    assert_eq!(s, OK);
    assert_eq!(e.new_discrete_states_needed, 0);
    assert_eq!(
        e.next_event_time_defined, 1,
        "the paper line's first ramp ends"
    );
    assert_eq!(e.next_event_time, 1.0);
    assert_eq!(i.enter_continuous_time_mode(), OK);
    assert_eq!(i.new_discrete_states().0, ERROR);
    let (s, ev, term) = i.completed_integrator_step();
    assert_eq!((s, ev, term), (OK, false, false));
    // and a Co-Simulation instance refuses Model Exchange's functions
    let c = Inst::new(&api, "cs", &u.guid(), "", false).unwrap();
    c.init(0.0, None);
    assert_eq!(c.set_time(0.5), ERROR);
    assert_eq!(c.get_derivatives(NX).0, ERROR);
    assert!(c.log.messages.contains("not a function of Co-Simulation"));
}

#[test]
fn null_pointers_wrong_counts_and_bad_values_change_nothing() {
    let (u, api) = robot();
    let i = Inst::new_me(&api, "me", &u.guid(), "", false).unwrap();
    i.init_me(0.0);
    let (_, x0) = i.get_states(NX);
    let me = i.me();
    // SAFETY: NULL arrays with non-zero counts are what is being refused.
    unsafe {
        assert_eq!((me.set_continuous_states)(i.c, null(), NX), ERROR);
        assert_eq!((me.get_derivatives)(i.c, null_mut(), NX), ERROR);
        assert_eq!((me.get_continuous_states)(i.c, null_mut(), NX), ERROR);
        assert_eq!((me.new_discrete_states)(i.c, null_mut()), ERROR);
        let mut flag = 0;
        assert_eq!(
            (me.completed_integrator_step)(i.c, 1, null_mut(), &mut flag),
            ERROR
        );
    }
    assert!(i.log.messages.contains("is NULL"));
    assert_eq!(i.get_states(NX - 1).0, ERROR);
    assert_eq!(i.get_derivatives(NX + 1).0, ERROR);
    assert_eq!(i.set_states(&x0[..10]), ERROR);
    let mut bad = x0.clone();
    bad[7] = f64::NAN;
    assert_eq!(i.set_states(&bad), ERROR);
    assert!(i.log.messages.contains("x.qd[3]"), "the state is named");
    assert_eq!(i.set_time(f64::INFINITY), ERROR);
    assert_eq!(i.set_time(-1.0), ERROR);
    // a discrete parameter in continuous time
    assert_eq!(i.set_integer(u.vr("compensation"), 1), ERROR);
    let (s, x1) = i.get_states(NX);
    assert_eq!(s, OK);
    assert_eq!(x0, x1, "a refused call changed the states");
    // the instance goes on
    assert_eq!(i.set_time(0.01), OK);
    assert_eq!(i.get_derivatives(NX).0, OK);
}

#[test]
fn the_robot_directional_derivatives_match_differences_of_its_derivatives() {
    let (u, api) = robot();
    let i = Inst::new_me(&api, "me", &u.guid(), "", false).unwrap();
    i.init_me(0.0);
    assert_eq!(i.set_time(5.0), OK);
    let (_, x0) = i.get_states(NX);
    let (_, nominal) = i.get_nominals(NX);
    let md = u.description();
    let vr_of = |name: &str| u.vr(name);
    let states: Vec<u32> = (0..NX).map(|k| 3000 + k as u32).collect();
    let ders: Vec<u32> = (0..NX).map(|k| 3100 + k as u32).collect();
    assert_eq!(vr_of("x.q[1]"), states[0]);
    assert_eq!(vr_of("der(x.energy.friction)"), ders[NX - 1]);
    assert!(md.model_exchange.unwrap().provides_directional_derivative);
    // a seed over several states at once, scaled by the nominals
    let seed: Vec<f64> = (0..NX)
        .map(|k| nominal[k] * ((k * 7 % 5) as f64 - 2.0) * 1e-3)
        .collect();
    let (s, jv) = i.directional_derivative(&ders, &states, &seed);
    assert_eq!(s, OK, "{:?}", i.log.messages.all());
    let h = 1e-3;
    let shifted = |sign: f64| {
        let x: Vec<f64> = x0
            .iter()
            .zip(&seed)
            .map(|(x, d)| x + sign * h * d)
            .collect();
        assert_eq!(i.set_states(&x), OK);
        i.get_derivatives(NX).1
    };
    let (up, down) = (shifted(1.0), shifted(-1.0));
    assert_eq!(i.set_states(&x0), OK);
    for k in 0..NX {
        let fd = (up[k] - down[k]) / (2.0 * h);
        // relative, and absolute at a millionth of the state's nominal per second (the
        // books' loss rates at rest are µW: the kinks of |ω| at zero speed)
        let scale = jv[k].abs().max(fd.abs());
        assert!(
            (jv[k] - fd).abs() <= 1e-4 * scale + 1e-6 * nominal[k],
            "der {k}: directional {} vs differences {fd}",
            jv[k]
        );
    }
    // an output by a state (the tool's x by J2's angle), by the glue's differences
    let (s, d) = i.directional_derivative(&[vr_of("tcp.x")], &[states[1]], &[1.0]);
    assert_eq!(s, OK, "{:?}", i.log.messages.all());
    assert!(d[0].abs() > 0.1, "a metre-scale lever: {}", d[0]);
    let (_, x_after) = i.get_states(NX);
    assert_eq!(x_after, x0, "the differences ran on a copy");
}

#[test]
fn the_clog_event_indicators_and_its_event_iteration() {
    let (u, api) = clog();
    let i = Inst::new_me(&api, "clog", &u.guid(), "", false).unwrap();
    let (x_tip, v_tip) = (u.vr("x_tip"), u.vr("v_tip"));
    i.init_me(0.0);
    assert_eq!(i.get_states(0).0, OK, "no states");
    assert_eq!(i.get_derivatives(0).0, OK);
    let face = 2.756;
    // 0.5 mm in at rest: 100 N, intact
    assert_eq!(i.set_real(x_tip, face + 0.5e-3), OK);
    assert_eq!(i.set_real(v_tip, 0.0), OK);
    let (s, z) = i.get_event_indicators(3);
    assert_eq!(s, OK);
    assert!(
        (z[0] - 0.5e-3).abs() < 1e-12 && (z[2] - 100.0).abs() < 1e-6,
        "{z:?}"
    );
    assert_eq!(i.get_event_indicators(2).0, ERROR, "wrong count");
    // past F_b: the indicator has changed sign; the host enters event mode and the clog breaks
    assert_eq!(i.set_time(1.0), OK);
    assert_eq!(i.set_real(x_tip, face + 1.1e-3), OK);
    assert!(i.get_event_indicators(3).1[2] < 0.0);
    assert_eq!(i.enter_event_mode(), OK);
    let (s, e) = i.new_discrete_states();
    assert_eq!((s, e.values_of_continuous_states_changed), (OK, 0));
    assert_eq!(i.get_boolean(u.vr("broken")), (OK, 1));
    assert_eq!(i.get_real(u.vr("breakthrough_time")), 1.0);
    assert_eq!(i.get_event_indicators(3).1[2], 1.0, "no more breakthroughs");
    assert_eq!(i.enter_continuous_time_mode(), OK);
}

#[test]
fn states_of_one_interface_do_not_restore_into_the_other() {
    let (u, api) = robot();
    let me = Inst::new_me(&api, "me", &u.guid(), "", false).unwrap();
    me.init_me(0.0);
    assert_eq!(me.set_time(0.5), OK);
    let (_, x0) = me.get_states(NX);
    let s = me.get_state();
    let blob = me.serialize(s);
    // change, then restore: the states and the time come back
    let mut x = x0.clone();
    x[0] += 1e-3;
    assert_eq!(me.set_states(&x), OK);
    assert_eq!(me.set_state(s), OK);
    assert_eq!(me.get_states(NX).1, x0);
    me.free_state(s);
    let cs = Inst::new(&api, "cs", &u.guid(), "", false).unwrap();
    cs.init(0.0, None);
    let (st, _) = cs.deserialize(&blob);
    assert_eq!(st, ERROR, "validated like a set before it is accepted");
    assert!(
        cs.log.messages.contains("Model Exchange"),
        "{:?}",
        cs.log.messages.all()
    );
    assert_eq!(cs.step(0.0, 0.01), OK, "the instance is as it was");
    // and a Co-Simulation state does not go into a Model Exchange instance
    let c = cs.get_state();
    let cs_blob = cs.serialize(c);
    cs.free_state(c);
    assert_eq!(me.deserialize(&cs_blob).0, ERROR);
}
