//! The robot's continuous-time form (Model Exchange): the Jacobian behind its directional
//! derivatives against five-point finite differences of the right-hand side, the declared
//! ModelStructure/Derivatives against every dependence those differences find (states and
//! inputs, both presets, ideal and hydraulic actuators), and the time events of the line.
use fmu_src::FmuModel;
use leachate_robot::fmu::{derivative_dependencies, vr};
use leachate_robot::plant::{slot, Inputs, BLOCK, EN, NY, Y};
use leachate_robot::{LeachateRobot, Simulator};

fn lcg(seed: &mut u64) -> f64 {
    manipulator::lcg(seed) - 0.5
}

/// Per-state perturbation scales: angles, rates, spool, pressure, motor, integrator.
fn scale(i: usize) -> f64 {
    if i < 5 {
        1e-3
    } else if i < 10 {
        0.05
    } else if i < EN {
        match (i - 10) % BLOCK {
            slot::SPOOL => 0.3,
            slot::P_A | slot::P_B => 2e6,
            slot::OMEGA => 0.05,
            _ => 1e-3,
        }
    } else {
        10.0
    }
}

/// A simulator of `preset` (ideal encoder: a staircase has no derivative) and whether the
/// actuators are hydraulic, at t = 5 s on the paper line.
fn simulator(preset: i32, hydraulics: bool) -> (Simulator, Inputs) {
    let mut m = LeachateRobot::new();
    m.config.preset = preset;
    m.config.hydraulics = hydraulics;
    for s in &mut m.config.servos {
        s.encoder_resolution = 0.0;
    }
    (Simulator::new(&m.config, &m.inputs, 5.0).unwrap(), m.inputs)
}

/// ∂f/∂y_c by the five-point stencil with step h.
fn five_point(sim: &Simulator, inp: &Inputs, c: usize, h: f64) -> Y {
    let p = &sim.plant;
    let f = |d: f64| {
        let mut y = sim.y;
        y[c] += d;
        p.rhs(&y, &sim.cmd, inp, &sim.k_used, &sim.modes)
    };
    (f(-2.0 * h) - f(2.0 * h) + (f(h) - f(-h)) * 8.0) / (12.0 * h)
}

fn random_states(sim: &Simulator, n: usize, seed: u64) -> Vec<Y> {
    let mut seed = seed;
    (0..n)
        .map(|_| {
            let mut y = sim.y;
            for i in 0..EN {
                y[i] += 0.2 * scale(i) * lcg(&mut seed);
            }
            y
        })
        .collect()
}

#[test]
fn the_model_exchange_jacobian_matches_five_point_differences() {
    for preset in [0, 1] {
        let (mut sim, inp) = simulator(preset, true);
        for (n, y) in random_states(&sim, 4, 77).into_iter().enumerate() {
            sim.y = y;
            sim.me_evaluate(5.0, &inp).unwrap();
            let jac = sim.me_jacobian(&inp);
            for c in 0..NY {
                let fd = five_point(&sim, &inp, c, 1e-4 * scale(c));
                for r in 0..NY {
                    let row = (0..NY).map(|j| jac[(r, j)].abs()).fold(0.0, f64::max);
                    let (an, num) = (jac[(r, c)], fd[r]);
                    assert!(
                        (an - num).abs() <= 1e-5 * an.abs().max(num.abs()) + 1e-8 * row,
                        "preset {preset}, state {n}: ∂f{r}/∂y{c}: {an:e} vs {num:e}"
                    );
                }
            }
        }
    }
}

#[test]
fn the_declared_derivative_structure_covers_every_dependence() {
    for (preset, hydraulics) in [(0, true), (1, true), (0, false)] {
        let (mut sim, inp) = simulator(preset, hydraulics);
        let deps: Vec<Vec<u32>> = (0..NY).map(derivative_dependencies).collect();
        for (n, y) in random_states(&sim, 3, 5).into_iter().enumerate() {
            sim.y = y;
            sim.me_evaluate(5.0, &inp).unwrap();
            let f0 = sim.derivative_now(&inp);
            for c in 0..NY {
                let fd = five_point(&sim, &inp, c, 1e-4 * scale(c));
                for r in 0..NY {
                    if fd[r] != 0.0 && fd[r].abs() > 1e-9 * f0[r].abs().max(1e-12) {
                        assert!(
                            deps[r].contains(&(vr::STATES + c as u32)),
                            "preset {preset}, hydraulics {hydraulics}, state {n}: der {r} depends on state {c} ({:e}) but does not declare it",
                            fd[r]
                        );
                    }
                }
            }
        }
        // the inputs: every derivative but the angles' (q̇ is a state) declares them all
        let inputs_only: Vec<u32> = deps[0].clone();
        assert_eq!(inputs_only, [vr::STATES + 5]);
        let mut bumped = inp;
        bumped.force[0] += 50.0;
        bumped.p_supply *= 0.9;
        bumped.temperature += 10.0;
        let f1 = sim.plant.rhs(
            &sim.y,
            &sim.plant.command(5.0, &sim.held, &bumped).unwrap(),
            &bumped,
            &sim.plant.stiffness(bumped.temperature),
            &sim.modes,
        );
        let f0 = sim.derivative_now(&inp);
        for r in 0..5 {
            assert_eq!(f1[r], f0[r], "q̇ does not read the inputs");
        }
        assert!((5..NY).any(|r| f1[r] != f0[r]), "the inputs reach the arm");
    }
}

#[test]
fn the_line_reports_its_pieces_as_time_events() {
    let (sim, _) = simulator(0, true);
    // 40 s line with 1 s ramps: 0, 1, 39, 40
    assert_eq!(sim.next_time_event(-0.5), Some(0.0));
    assert_eq!(sim.next_time_event(0.0), Some(1.0));
    assert_eq!(sim.next_time_event(5.0), Some(39.0));
    assert_eq!(sim.next_time_event(39.0), Some(40.0));
    assert_eq!(sim.next_time_event(40.0), None);
}

#[test]
fn input_steps_in_model_exchange_book_their_work() {
    // a step of the structure temperature changes the joint stiffness, and with it the
    // springs' energy at the same state: the books take it as input work
    let (mut sim, mut inp) = simulator(0, true);
    sim.me_evaluate(5.0, &inp).unwrap();
    let before = sim.input_work;
    let old = sim.plant.elastic(&sim.y, &sim.cmd, &sim.k_used);
    inp.temperature += 30.0;
    sim.me_evaluate(5.0, &inp).unwrap();
    let new = sim.plant.elastic(&sim.y, &sim.cmd, &sim.k_used);
    assert!(
        (new - old).abs() > 1e-6,
        "the step does work: {old} → {new}"
    );
    assert!(((sim.input_work - before) - (new - old)).abs() <= 1e-12 * new.abs().max(1.0));
    // evaluating again at another time with the same inputs books nothing
    let w = sim.input_work;
    sim.me_evaluate(5.1, &inp).unwrap();
    assert_eq!(sim.input_work, w);
}
