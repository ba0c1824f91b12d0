//! `Plant::jacobian` against central finite differences of `Plant::rhs`, at random
//! states around the equilibrium and at states where every servo command is exactly
//! zero (the point where the valve slope used to drop out of the Jacobian).
use fmu_src::FmuModel;
use leachate_robot::plant::{act, slot, BLOCK, EN, NY, Y};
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
    } else {
        match (i - 10) % BLOCK {
            slot::SPOOL => 0.3,
            slot::P_A | slot::P_B => 2e6,
            slot::OMEGA => 0.05,
            _ => 1e-3,
        }
    }
}

fn check(sim: &Simulator, y: &Y, label: &str) {
    check_with(sim, y, label, true)
}

/// `configuration`: check the arm rows' q columns too, whose left-out gravity and M(q)
/// terms the springs' terms bound only while every reducer is in contact.
fn check_with(sim: &Simulator, y: &Y, label: &str, configuration: bool) {
    let plant = &sim.plant;
    let inp = LeachateRobot::new().inputs;
    let k = plant.stiffness(inp.temperature);
    let jac = plant.jacobian(y, &sim.cmd, &inp, &k, &sim.modes);
    for r in 0..NY {
        for c in EN..NY {
            assert_eq!(
                jac[(r, c)],
                0.0,
                "{label}: something depends on energy integral {c}"
            );
        }
    }
    let f = plant.rhs(y, &sim.cmd, &inp, &k, &sim.modes);
    let mut shifted = *y;
    for c in EN..NY {
        shifted[c] += 1e3;
    }
    assert_eq!(
        plant.rhs(&shifted, &sim.cmd, &inp, &k, &sim.modes),
        f,
        "{label}: the dynamics read an energy integral"
    );
    for c in 0..NY {
        let h = 1e-6 * scale(c);
        let (mut yp, mut ym) = (*y, *y);
        yp[c] += h;
        ym[c] -= h;
        let fd = (plant.rhs(&yp, &sim.cmd, &inp, &k, &sim.modes)
            - plant.rhs(&ym, &sim.cmd, &inp, &k, &sim.modes))
            / (2.0 * h);
        // the energy integrals' rows are left out of the Jacobian (documented): nothing
        // depends on them, so the W-method needs no more
        for r in 0..EN {
            let row_scale = (0..NY).map(|j| jac[(r, j)].abs()).fold(0.0, f64::max);
            let (an, num) = (jac[(r, c)], fd[r]);
            // The arm rows leave out gravity's, Coriolis' and M(q)'s dependence on the
            // configuration (documented): bounded by 2 % of the row's spring terms, and
            // by 3 % of the largest rate term in the rate columns.
            if !configuration && (5..10).contains(&r) && c < 5 {
                continue;
            }
            let tol = if (5..10).contains(&r) && c < 5 {
                0.02 * row_scale
            } else if (5..10).contains(&r) && c < 10 {
                // ∂q̈/∂q̇ leaves out only the Coriolis terms, small at these speeds next to
                // the joint dampers' (2000 N·m·s/rad) that dominate these columns
                let rates = (5..10).map(|j| jac[(r, j)].abs()).fold(0.0, f64::max);
                0.03 * rates
            } else {
                1e-5 * num.abs().max(an.abs()) + 1e-7 * row_scale
            };
            assert!(
                (an - num).abs() <= tol,
                "{label}: ∂f{r}/∂y{c}: analytic {an:e}, finite differences {num:e}"
            );
        }
    }
}

#[test]
fn the_jacobian_matches_finite_differences_at_random_states() {
    // both presets: the realistic one adds the motors' dry and seal friction, the
    // underlapped valves, the joints' bearing friction and the reducers' backlash. (Its
    // encoder is left ideal here: a quantiser is a staircase whose slope is 0 almost
    // everywhere, and the Jacobian keeps the loop's slope through it on purpose.)
    for preset in [0, 1] {
        let mut m = LeachateRobot::new();
        m.config.preset = preset;
        for s in &mut m.config.servos {
            s.encoder_resolution = 0.0;
        }
        let sim = Simulator::new(&m.config, &m.inputs, 5.0).unwrap();
        let mut seed = 2024;
        for n in 0..6 {
            let mut y = sim.y;
            for i in 0..NY {
                y[i] += 0.2 * scale(i) * lcg(&mut seed);
            }
            check(&sim, &y, &format!("preset {preset}, random state {n}"));
        }
    }
}

#[test]
fn the_jacobian_holds_across_the_backlash_and_the_friction_band() {
    // realistic preset: each joint's deflection inside the play, in the rounding at its
    // edge, and in contact; link and motor rates inside the friction's regularisation and
    // at the Stribeck peak
    let mut m = LeachateRobot::new();
    m.config.preset = 1;
    for s in &mut m.config.servos {
        s.encoder_resolution = 0.0;
    }
    let sim = Simulator::new(&m.config, &m.inputs, 5.0).unwrap();
    let lash = sim.plant.lash;
    // (deflection in multiples of the play: inside it below 0.375, the rounding up to 0.625;
    // rates from inside the dry friction's 1e-4 rad/s regularisation to past its Stribeck peak)
    let cases: [(f64, f64); 5] = [
        (0.2, 1e-3),
        (0.55, 4e-3),
        (0.6, -0.012),
        (2.0, 0.03),
        (2.0, 5e-5),
    ];
    for (n, &(play, rate)) in cases.iter().enumerate() {
        let mut y = sim.y;
        for j in 0..4 {
            y[act(j) + slot::THETA] = y[j] + play * lash[j];
            y[5 + j] = rate;
            y[act(j) + slot::OMEGA] = -0.5 * rate;
        }
        // inside the play (case 0) the arm rows' q columns hold only left-out terms
        check_with(&sim, &y, &format!("backlash and friction case {n}"), n > 0);
    }
}

#[test]
fn the_jacobian_holds_against_the_end_stops() {
    // J2 pressed into its lower stop and moving further in, J3 beyond its upper one and
    // leaving it: the stops' spring and Hunt–Crossley damping terms in the arm rows
    let m = LeachateRobot::new();
    let sim = Simulator::new(&m.config, &m.inputs, 5.0).unwrap();
    let r = &sim.plant.model.robot;
    let mut y = sim.y;
    // (penetrations of a static hold: the left-out M(q) dependence grows with the torques)
    y[1] = r.joints[1].min - 0.001;
    y[6] = -0.05;
    y[2] = r.joints[2].max + 0.0005;
    y[7] = -0.1;
    // the motor sides where the springs carry the loads of a static hold (the left-out M(q)
    // dependence multiplies the spring torques)
    for j in [1, 2] {
        y[act(j) + slot::THETA] = y[j] + 1.5e-3;
    }
    let stops = sim
        .plant
        .stops(&y.fixed_rows::<5>(0).into(), &y.fixed_rows::<5>(5).into());
    assert_eq!(
        stops.iter().filter(|f| f.torque != 0.0).count(),
        2,
        "{stops:?}"
    );
    check(&sim, &y, "end stops");
}

#[test]
fn the_jacobian_keeps_the_servo_loops_at_exactly_zero_command() {
    // joint-target mode, motor side exactly at the set-point, integrators at zero, at
    // rest: every PI law outputs exactly 0, the deadband compensation sits on its jump.
    // (The spool is left slightly open: at exactly x_v = 0 with p_L ≠ 0 the lands
    // itself has a kink, where the Jacobian takes the x_v ≥ 0 side.)
    let mut m = LeachateRobot::new();
    m.config.trajectory = 0;
    let sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
    let mut y = sim.y;
    for j in 0..5 {
        let o = act(j);
        y[o + slot::SPOOL] = 1e-4;
        y[o + slot::OMEGA] = 0.0;
        y[o + slot::THETA] = sim.cmd.theta_cmd[j];
        y[o + slot::INTEGRAL] = 0.0;
    }
    check(&sim, &y, "zero command");
    // and the valve rows are not empty there: J1's loop is in the matrix
    let inp = m.inputs;
    let k = sim.plant.stiffness(inp.temperature);
    let jac = sim.plant.jacobian(&y, &sim.cmd, &inp, &k, &sim.modes);
    for j in 0..5 {
        let o = act(j);
        assert!(
            jac[(o, o + slot::THETA)] < 0.0,
            "J{}: ∂ẋ_v/∂θ = {}",
            j + 1,
            jac[(o, o + slot::THETA)]
        );
    }
}

#[test]
fn the_tlm_ports_damping_in_the_jacobian_matches_finite_differences() {
    // the port adds −a·(c + Z_c·a·q̇) to the joint torques (a: the TCP Jacobian's X row):
    // its part of ∂q̈/∂q̇, isolated as the difference between the port on and off (which
    // cancels the Coriolis terms the Jacobian leaves out), against the same difference of
    // central finite differences; and c enters the rates, not the Jacobian
    let m = LeachateRobot::new();
    let sim = Simulator::new(&m.config, &m.inputs, 5.0).unwrap();
    let plant = &sim.plant;
    let off = m.inputs;
    let mut on = off;
    on.port_c = 150.0;
    on.port_zc = 5e4;
    let k = plant.stiffness(off.temperature);
    let mut seed = 99;
    let mut y = sim.y;
    for i in 5..10 {
        y[i] += 0.02 * lcg(&mut seed);
    }
    let d_jac = plant.jacobian(&y, &sim.cmd, &on, &k, &sim.modes)
        - plant.jacobian(&y, &sim.cmd, &off, &k, &sim.modes);
    let mut largest = 0.0f64;
    for c in 5..10 {
        let h = 1e-7;
        let (mut yp, mut ym) = (y, y);
        yp[c] += h;
        ym[c] -= h;
        let fd = |inp| {
            (plant.rhs(&yp, &sim.cmd, inp, &k, &sim.modes)
                - plant.rhs(&ym, &sim.cmd, inp, &k, &sim.modes))
                / (2.0 * h)
        };
        let d_fd = fd(&on) - fd(&off);
        for r in 5..10 {
            largest = largest.max(d_jac[(r, c)].abs());
            assert!(
                (d_jac[(r, c)] - d_fd[r]).abs() <= 1e-5 * d_fd[r].abs() + 1e-3,
                "∂q̈{r}/∂q̇{c}: analytic {:e}, finite differences {:e}",
                d_jac[(r, c)],
                d_fd[r]
            );
        }
    }
    // the port's damping is no round-off: Z_c·a·aᵀ through M⁻¹ is tens of 1/s here
    assert!(largest > 1.0, "{largest}");
    // nothing else changes: the port enters the arm rows only
    for r in (0..5).chain(10..NY) {
        for c in 0..NY {
            assert_eq!(d_jac[(r, c)], 0.0, "∂f{r}/∂y{c}");
        }
    }
    // the port force at rest: −c along X at the tool, as F_tool.x = −c would be
    let mut plain = off;
    plain.force.x = -on.port_c;
    let mut rest = y;
    for i in 5..10 {
        rest[i] = 0.0;
    }
    let (a, b) = (
        plant.rhs(&rest, &sim.cmd, &on, &k, &sim.modes),
        plant.rhs(&rest, &sim.cmd, &plain, &k, &sim.modes),
    );
    for r in 5..10 {
        assert!(
            (a[r] - b[r]).abs() <= 1e-9 * b[r].abs().max(1.0),
            "{r}: {} vs {}",
            a[r],
            b[r]
        );
    }
}
