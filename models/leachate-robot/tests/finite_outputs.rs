//! `LeachateRobot::computed_reals_finite`, the promise that spares the glue its walk over every
//! output getter after each step, is checked against that walk: every field it reads, poisoned
//! with NaN in turn, breaks the promise and some getter; and every computed Real of the table
//! goes non-finite under at least one of those poisonings, so no output reads a field the
//! promise does not look at.
use fmu_src::{Access, FmuModel, Log};
use leachate_robot::{LeachateRobot, Simulator};

/// 50 steps of 10 ms in `preset` (the realistic one tracks friction modes and encoder
/// counts, whose event indicators read the state).
fn stepped_in(preset: i32) -> LeachateRobot {
    let mut m = LeachateRobot::new();
    m.config.preset = preset;
    let mut log = Log::default();
    m.initialize(0.0, &mut log).unwrap();
    for k in 0..50 {
        m.do_step(k as f64 * 0.01, 0.01, &mut log).unwrap();
    }
    m
}

fn stepped() -> LeachateRobot {
    stepped_in(0)
}

/// The names of the computed Reals whose getter is not finite in `m`.
fn walk(m: &LeachateRobot) -> Vec<String> {
    LeachateRobot::build_table()
        .computed_reals()
        .filter_map(|v| match &v.access {
            Access::Real(g, _) if !g(m).is_finite() => Some(v.name.clone()),
            _ => None,
        })
        .collect()
}

type Poison = (&'static str, fn(&mut Simulator, usize), usize);

/// The states the energy outputs read: q, q̇, every chamber pressure, motor rate and angle
/// (the spool and the servo integrator store no energy), and the energy integrals.
const READ: [usize; 30 + leachate_robot::plant::energy::N] = {
    use leachate_robot::plant::{act, energy, slot, EN};
    let mut r = [0; 30 + energy::N];
    let mut n = 0;
    while n < 10 {
        r[n] = n;
        n += 1;
    }
    let mut j = 0;
    while j < 5 {
        r[n] = act(j) + slot::P_A;
        r[n + 1] = act(j) + slot::P_B;
        r[n + 2] = act(j) + slot::OMEGA;
        r[n + 3] = act(j) + slot::THETA;
        n += 4;
        j += 1;
    }
    let mut e = 0;
    while e < energy::N {
        r[n] = EN + e;
        n += 1;
        e += 1;
    }
    r
};

/// One entry per field the promise reads: its name, how to poison element i, how many.
const POISONS: &[Poison] = &[
    ("out.tcp", |s, i| s.out.tcp[i] = f64::NAN, 3),
    (
        "out.tcp_velocity",
        |s, i| s.out.tcp_velocity[i] = f64::NAN,
        3,
    ),
    ("out.tcp_ref", |s, i| s.out.tcp_ref[i] = f64::NAN, 3),
    ("out.q", |s, i| s.out.q[i] = f64::NAN, 5),
    ("out.theta", |s, i| s.out.theta[i] = f64::NAN, 5),
    ("out.tau_gravity", |s, i| s.out.tau_gravity[i] = f64::NAN, 5),
    ("out.spool", |s, i| s.out.spool[i] = f64::NAN, 5),
    ("out.p_load", |s, i| s.out.p_load[i] = f64::NAN, 5),
    ("out.p_a", |s, i| s.out.p_a[i] = f64::NAN, 5),
    ("out.p_b", |s, i| s.out.p_b[i] = f64::NAN, 5),
    ("out.q_supply", |s, _| s.out.q_supply = f64::NAN, 1),
    ("out.q_return", |s, _| s.out.q_return = f64::NAN, 1),
    ("max_error", |s, i| s.max_error[i] = f64::NAN, 3),
    ("cmd.comp", |s, i| s.cmd.comp[i] = f64::NAN, 5),
    ("cmd.theta_cmd", |s, i| s.cmd.theta_cmd[i] = f64::NAN, 5),
    ("cmd.theta_d", |s, i| s.cmd.theta_d[i] = f64::NAN, 5),
    ("last.h_min", |s, _| s.last.h_min = f64::NAN, 1),
    // the energy books: their integrals in y, the start's stored energy, the input work and
    // the stiffnesses they are evaluated with
    (
        "y (what the books read)",
        |s, i| s.y[READ[i]] = f64::NAN,
        READ.len(),
    ),
    // every state, which the `x.…` locals of Model Exchange read
    ("y", |s, i| s.y[i] = f64::NAN, leachate_robot::plant::NY),
    ("stored0", |s, _| s.stored0 = f64::NAN, 1),
    ("input_work", |s, _| s.input_work = f64::NAN, 1),
    ("k_used", |s, i| s.k_used[i] = f64::NAN, 5),
    (
        "integrator.h_next",
        |s, _| s.integrator.h_next = Some(f64::NAN),
        1,
    ),
];

#[test]
fn the_promise_holds_on_a_run_and_agrees_with_the_walk() {
    let m = stepped();
    assert_eq!(m.computed_reals_finite(), Some(true));
    assert!(walk(&m).is_empty());
    // before initialisation there is nothing to promise: the glue walks
    assert_eq!(LeachateRobot::new().computed_reals_finite(), None);
}

#[test]
fn every_field_it_reads_breaks_it_and_every_output_is_covered() {
    let mut covered = std::collections::BTreeSet::new();
    for preset in [1, 0] {
        covered.extend(covered_in(preset));
    }
    let all: Vec<String> = LeachateRobot::build_table()
        .computed_reals()
        .map(|v| v.name.clone())
        .collect();
    let missed: Vec<&String> = all.iter().filter(|n| !covered.contains(*n)).collect();
    assert!(
        missed.is_empty(),
        "outputs the promise does not look at (add their fields to computed_reals_finite): {missed:?}"
    );
    assert_eq!(
        all.len(),
        108 + 2 * leachate_robot::plant::NY,
        "the table's computed Reals changed: review computed_reals_finite"
    );
}

/// The computed Reals that go non-finite under some poisoning of a field the promise reads,
/// each of which must break the promise, in `preset`.
fn covered_in(preset: i32) -> std::collections::BTreeSet<String> {
    let base = stepped_in(preset);
    let mut covered = std::collections::BTreeSet::new();
    for (field, poison, n) in POISONS {
        for i in 0..*n {
            let mut m = base.clone();
            poison(m.sim.as_mut().unwrap(), i);
            assert_eq!(m.computed_reals_finite(), Some(false), "{field}[{i}]");
            let bad = walk(&m);
            assert!(!bad.is_empty(), "{field}[{i}] reaches no output");
            covered.extend(bad);
        }
    }
    // the state derivative the `der(x.…)` locals read
    for i in 0..leachate_robot::plant::NY {
        let mut m = base.clone();
        m.derivative.as_mut().unwrap()[i] = f64::NAN;
        assert_eq!(m.computed_reals_finite(), Some(false), "derivative[{i}]");
        let bad = walk(&m);
        assert!(!bad.is_empty(), "derivative[{i}] reaches no output");
        covered.extend(bad);
    }
    // the TLM port's wave of the last step, which tlm.wave reads
    let mut m = base.clone();
    m.port_wave = Some(f64::NAN);
    assert_eq!(m.computed_reals_finite(), Some(false), "port_wave");
    assert_eq!(walk(&m), ["tlm.wave"]);
    covered
}
