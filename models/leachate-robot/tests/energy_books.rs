//! The plant's energy books against the gradient of the stored energy: along the right-hand
//! side, d/dt (kinetic + potential + elastic + oil) = supplied + external − losses, at every
//! state (random states, states of a supply failure, against the end stops), to the
//! precision of a central difference. A term left out of the books or of the dynamics (a
//! force without its power, a loss counted twice) breaks it.
use fmu_src::FmuModel;
use leachate_robot::plant::{energy as e, EN, Y};
use leachate_robot::scenarios::Scenario;
use leachate_robot::{LeachateRobot, Simulator};

/// (d stored/dt along f, sources − losses) at y.
fn rates(sim: &Simulator, y: &Y, inp: &leachate_robot::plant::Inputs) -> (f64, f64) {
    let p = &sim.plant;
    let k = p.stiffness(inp.temperature);
    let cmd = p.command(sim.time, &sim.held, inp).unwrap();
    // the friction modes the state is in (Karnopp's rule: a turning motor slides)
    let modes = p.modes_at(y, &cmd, &k, inp);
    let f = p.rhs(y, &cmd, inp, &k, &modes);
    let h = 1e-7;
    let (yp, ym) = (y + f * h, y - f * h);
    // the command moves with time too (ideal actuators): evaluate it at t ± h
    let cp = p.command(sim.time + h, &sim.held, inp).unwrap();
    let cm = p.command(sim.time - h, &sim.held, inp).unwrap();
    let ds = (p.stored(&yp, &cp, &k).total() - p.stored(&ym, &cm, &k).total()) / (2.0 * h);
    let losses: f64 = e::LOSSES.iter().map(|&i| f[EN + i]).sum();
    (ds, f[EN + e::SUPPLIED] + f[EN + e::EXTERNAL] - losses)
}

fn check(sim: &Simulator, y: &Y, inp: &leachate_robot::plant::Inputs, label: &str) {
    let (ds, net) = rates(sim, y, inp);
    let (cmd, k) = (
        sim.plant.command(sim.time, &sim.held, inp).unwrap(),
        sim.plant.stiffness(inp.temperature),
    );
    let modes = sim.plant.modes_at(y, &cmd, &k, inp);
    let f = sim.plant.rhs(y, &cmd, inp, &k, &modes);
    let scale = (0..e::N).map(|i| f[EN + i].abs()).fold(ds.abs(), f64::max);
    assert!(
        (ds - net).abs() <= 1e-5 * scale + 1e-6,
        "{label}: d(stored)/dt {ds:e} W vs sources − losses {net:e} W"
    );
}

#[test]
fn the_books_are_the_gradient_of_the_stored_energy() {
    for preset in [0, 1] {
        books_are_the_gradient(preset);
    }
}

/// With `preset` 1 the books also carry the dry friction, the underlap's null leakage and
/// the backlash (the spring's energy and its damper's loss in contact only).
fn books_are_the_gradient(preset: i32) {
    let mut m = LeachateRobot::new();
    m.config.preset = preset;
    let sim = Simulator::new(&m.config, &m.inputs, 5.0).unwrap();
    let mut seed = 11u64;
    let mut rnd = || manipulator::lcg(&mut seed) - 0.5;
    let mut inp = m.inputs;
    inp.force = manipulator::Vec3::new(300.0, -50.0, 120.0);
    for n in 0..20 {
        let mut y = sim.y;
        for i in 0..5 {
            y[5 + i] += 0.05 * rnd();
            y[i] += 0.01 * rnd();
        }
        for j in 0..5 {
            let o = leachate_robot::plant::act(j);
            y[o] += 0.5 * rnd();
            y[o + 1] += 3e6 * rnd();
            y[o + 2] += 3e6 * rnd();
            y[o + 3] += 0.05 * rnd();
        }
        check(
            &sim,
            &y,
            &inp,
            &format!("preset {preset}, random state {n}"),
        );
    }
    // against the end stops, moving into them
    let mut y = sim.y;
    let r = &sim.plant.model.robot;
    y[1] = r.joints[1].min - 0.001;
    y[6] = -0.05;
    check(&sim, &y, &inp, "end stop");
    // inside the backlash and at its edge (the realistic preset's play; none in the paper's)
    for play in [0.2, 0.6, 1.5] {
        let mut y = sim.y;
        for j in 0..5 {
            let o = leachate_robot::plant::act(j);
            y[o + 4] = y[j] + play * sim.plant.lash[j];
            y[5 + j] = 0.01 * (j as f64 - 2.0);
        }
        check(&sim, &y, &inp, &format!("preset {preset}, play {play}"));
    }
}

#[test]
fn the_books_hold_through_a_supply_failure_and_with_ideal_actuators() {
    let sc = Scenario {
        name: "supply failure",
        description: "",
        duration: 30.0,
        start: vec![],
        events: vec![(10.0, "p_supply", 0.0)],
    };
    let mut states = vec![];
    sc.simulate(
        0.01,
        |_| {},
        |k, s| {
            if k % 250 == 0 {
                states.push(s.clone());
            }
        },
    )
    .unwrap();
    for s in &states {
        let mut inp = LeachateRobot::new().inputs;
        if s.time >= 10.0 {
            inp.p_supply = 0.0;
        }
        check(s, &s.y, &inp, &format!("supply failure, t = {}", s.time));
    }
    let mut ideal = LeachateRobot::new();
    ideal.config.hydraulics = false;
    let sim = Simulator::new(&ideal.config, &ideal.inputs, 7.0).unwrap();
    check(&sim, &sim.y, &ideal.inputs, "ideal actuators");
}

#[test]
fn the_stored_energy_read_twice_is_the_state_s_and_follows_it() {
    // Simulator::stored_now caches the last state's stored energy for the four outputs that
    // read it: it must be the plant's for the current state after every step, and a new
    // plant (a tunable parameter changed) must not see the old one's
    let m = LeachateRobot::new();
    let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
    let fresh = |s: &Simulator| s.plant.stored(&s.y, &s.cmd, &s.k_used);
    let mut t = 0.0;
    for _ in 0..5 {
        sim.step(t, 0.5, &m.inputs).unwrap();
        t += 0.5;
        assert_eq!(sim.stored_now(), fresh(&sim));
        assert_eq!(sim.stored_now(), fresh(&sim), "read again");
    }
    let before = sim.stored_now();
    let mut heavier = m.config.clone();
    heavier.robot.masses[5].mass *= 2.0;
    let mut plant = leachate_robot::plant::Plant::new(&heavier, sim.plant.tuned_supply).unwrap();
    plant.offsets = sim.plant.offsets;
    sim.set_plant(plant);
    assert_eq!(sim.stored_now(), fresh(&sim));
    assert_ne!(sim.stored_now().potential, before.potential);
}
