//! The realistic preset's discrete state: stuck motors and bearings stand exactly still, a
//! stuck bearing's held dynamics agree with Lagrange multipliers solved as one linear system
//! (an algorithm that shares nothing with the masked inverse), stiction holds the arm after a
//! supply failure, and the energy books stay closed through every mode change.
use fmu_src::FmuModel;
use hydraulics::Friction;
use leachate_robot::plant::{act, slot, Modes, REGULARISED};
use leachate_robot::scenarios::{self, Scenario, Value};
use leachate_robot::{LeachateRobot, Simulator};
use nalgebra::{DMatrix, DVector};

fn realistic(m: &mut LeachateRobot) {
    Scenario::set(m, "preset", Value::Integer(1)).unwrap();
}

#[test]
fn held_links_agree_with_lagrange_multipliers() {
    let mut m = LeachateRobot::new();
    m.config.preset = 1;
    let sim = Simulator::new(&m.config, &m.inputs, 3.0).unwrap();
    let p = &sim.plant;
    let mut seed = 7u64;
    let mut rnd = || manipulator::lcg(&mut seed) - 0.5;
    for case in 0..40 {
        let mut y = sim.y;
        for i in 0..5 {
            y[i] += 0.5 * rnd();
        }
        let arm = p.arm_terms(&y, &m.inputs);
        let rhs = manipulator::Vec5::from_fn(|_, _| 4000.0 * rnd());
        let stuck: Vec<usize> = (0..5).filter(|j| (case >> j) & 1 == 1).collect();
        let mut modes = Modes {
            tracked: true,
            ..REGULARISED
        };
        for &j in &stuck {
            modes.bearing[j] = Friction::Stick;
        }
        let (qdd, held) = p.link_accelerations(&arm, &rhs, &modes);
        // [M −Eᵀ; E 0]·[q̈; λ] = [rhs; 0]: the held links' accelerations are zero, λ the
        // torques the constraints must add, M·q̈ − rhs: the bearing holds h = −λ
        let n = 5 + stuck.len();
        let mut kkt = DMatrix::<f64>::zeros(n, n);
        let mut b = DVector::<f64>::zeros(n);
        for r in 0..5 {
            for c in 0..5 {
                kkt[(r, c)] = arm.mm[(r, c)];
            }
            b[r] = rhs[r];
        }
        for (k, &j) in stuck.iter().enumerate() {
            kkt[(5 + k, j)] = 1.0;
            kkt[(j, 5 + k)] = -1.0;
        }
        let x = kkt.lu().solve(&b).expect("a regular system");
        let scale = rhs.amax();
        for i in 0..5 {
            let want = if stuck.contains(&i) { 0.0 } else { x[i] };
            assert!(
                (qdd[i] - want).abs() <= 1e-9 * (x.amax() + 1.0),
                "case {case}: q̈{i} {} vs {want}",
                qdd[i]
            );
        }
        for (k, &j) in stuck.iter().enumerate() {
            let lambda = x[5 + k];
            assert!(
                (held[j] + lambda).abs() <= 1e-9 * scale,
                "case {case}: J{} holds {} vs λ = {lambda}",
                j + 1,
                held[j]
            );
        }
    }
}

#[test]
fn stiction_holds_the_arm_after_a_supply_failure() {
    let sc = Scenario {
        name: "supply failure",
        description: "",
        duration: 40.0,
        start: vec![],
        events: vec![(10.0, "p_supply", 0.0)],
    };
    let mut still = 0;
    let mut worst = 0.0f64;
    let sim = sc
        .simulate(0.01, realistic, |k, s| {
            let t = (k + 1) as f64 * 0.01;
            // a stuck motor's speed and a stuck link's rate are exactly zero, always
            for j in 0..5 {
                if s.modes.friction[j] == Friction::Stick {
                    assert_eq!(s.y[act(j) + slot::OMEGA], 0.0, "J{} at {t}", j + 1);
                }
                if s.modes.bearing[j] == Friction::Stick {
                    assert_eq!(s.y[5 + j], 0.0, "J{} at {t}", j + 1);
                }
            }
            if t > 30.0 {
                worst = worst.max(s.out.tcp_velocity.norm());
                still += usize::from(s.modes.friction.iter().all(|m| *m == Friction::Stick));
            }
        })
        .unwrap();
    assert!(worst <= 1e-6, "|v_tcp| up to {worst:e} m/s over 30–40 s");
    assert!(still > 900, "every motor stuck at {still} of 1000 points");
    assert!(sim.mode_changes > 20, "{} mode changes", sim.mode_changes);
}

#[test]
fn the_books_stay_closed_through_every_mode_change() {
    // the realistic paper line's first 6 s: J5's stick–slip at the start, every encoder count
    let mut sc = scenarios::by_name("paper_line").unwrap();
    sc.duration = 6.0;
    let sim = sc.simulate(0.01, realistic, |_, _| {}).unwrap();
    let e = sim.energy();
    let supplied = e.integrals[leachate_robot::plant::energy::SUPPLIED];
    assert!(sim.mode_changes > 300, "{} mode changes", sim.mode_changes);
    assert!(
        e.balance.abs() <= 1e-6 * supplied,
        "balance {} J of {supplied} J supplied",
        e.balance
    );
}

#[test]
fn a_digital_servo_holds_its_command_between_samples() {
    // sampled every 4 ms, watched every 1 ms: the held command and the integral change at the
    // samples only, and each sample holds the law's command for the state it read
    let mut sc = scenarios::by_name("paper_line").unwrap();
    sc.duration = 2.0;
    let mut held = vec![];
    sc.simulate(
        1e-3,
        |m| {
            realistic(m);
            for j in 1..=5 {
                let n = format!("servo[{j}].sample_period");
                Scenario::set(m, &n, Value::Real(4e-3)).unwrap();
            }
        },
        |k, s| {
            let z: Vec<f64> = (0..5).map(|j| s.y[act(j) + slot::INTEGRAL]).collect();
            held.push((k + 1, s.modes.held, z));
        },
    )
    .unwrap();
    let mut changed = 0;
    for w in held.windows(2) {
        let ((_, u0, z0), (k1, u1, z1)) = (&w[0], &w[1]);
        // (k1 − 1, k1] ms holds a sample when 4 divides k1, or k1 − 1 (a sample at a
        // communication point may fall either side of it by a rounding of its time)
        if k1 % 4 != 0 && (k1 - 1) % 4 != 0 {
            assert_eq!(u0, u1, "the command moved between samples at {k1} ms");
            // (to rounding: the integral's row solves through the block factorisation)
            for (a, b) in z0.iter().zip(z1) {
                assert!(
                    (a - b).abs() <= 1e-12 * a.abs(),
                    "the integral moved between samples at {k1} ms: {a} → {b}"
                );
            }
        } else {
            changed += usize::from(u0 != u1);
        }
    }
    assert!(
        changed > 400,
        "{changed} of 500 samples changed the command"
    );
}
