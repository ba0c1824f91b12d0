#![allow(clippy::needless_range_loop)]
use super::*;
use crate::defaults;
use crate::valve::orifice_flow;

const PS: f64 = 21e6;

fn j2() -> Actuator {
    Actuator::new(defaults::joint(2)).unwrap()
}

/// J2 with the realistic preset's motor friction, seal friction and underlap.
fn j2_realistic() -> Actuator {
    Actuator::new(defaults::realistic(2)).unwrap()
}

fn state(spool: f64, p_a: f64, p_b: f64, omega: f64) -> ActuatorState {
    ActuatorState {
        spool,
        p_a,
        p_b,
        omega,
        theta: 0.4,
    }
}

fn input(command: f64, tau_load: f64) -> ActuatorInput {
    ActuatorInput {
        command,
        p_supply: PS,
        tau_load,
        friction: Friction::Regularised,
    }
}

/// States that visit every branch: either valve direction, a land with its drop
/// reversed, relief open either way, make-up open, the friction in its regularised
/// band and saturated, motoring and back-driven.
fn branch_states() -> Vec<(ActuatorState, ActuatorInput)> {
    vec![
        (state(0.2, 13e6, 8e6, 0.05), input(0.3, 900.0)),
        (state(-0.6, 9e6, 12e6, -0.1), input(-0.5, -500.0)),
        (state(0.9, 21.3e6, 0.5e6, 2e-4), input(0.95, 2500.0)),
        (state(0.3, 25.5e6, 0.2e6, -0.02), input(0.2, 4200.0)),
        (state(-0.1, 0.15e6, 24.9e6, 0.01), input(0.0, -4000.0)),
        (state(1e-3, 11e6, 10e6, 5e-4), input(0.0, 300.0)),
        (state(-0.4, 0.1e6, 0.12e6, -3e-4), input(-0.2, 10.0)),
        // back-driven: the load's torque at the motor exceeds the pressure's
        (state(0.1, 10e6, 10.2e6, 0.03), input(0.1, 2000.0)),
        // inside the dry friction's regularisation (ω_d = 1e-4 rad/s), either way
        (state(0.05, 12e6, 9e6, 3e-5), input(0.1, 1500.0)),
        (state(-0.02, 8e6, 11e6, -6e-5), input(-0.1, -800.0)),
    ]
}

/// Each case in every friction mode its state allows: regularised, sliding in the direction
/// of ω (both at ω = 0), and stuck with ω = 0.
fn in_every_mode(
    cases: Vec<(ActuatorState, ActuatorInput)>,
) -> Vec<(ActuatorState, ActuatorInput)> {
    let mut out = vec![];
    for (s, i) in cases {
        let with = |friction| ActuatorInput { friction, ..i };
        out.push((s, with(Friction::Regularised)));
        out.push((
            s,
            with(if s.omega >= 0.0 {
                Friction::Forward
            } else {
                Friction::Backward
            }),
        ));
        let rest = ActuatorState { omega: 0.0, ..s };
        for m in [Friction::Stick, Friction::Forward, Friction::Backward] {
            out.push((rest, with(m)));
        }
    }
    out
}

#[test]
fn command_column_matches_finite_differences_including_zero_command() {
    for db in [0.0, 0.015] {
        let mut p = defaults::joint(2);
        p.deadband = db;
        let a = Actuator::new(p).unwrap();
        let s = state(0.01, 12e6, 8e6, 0.0);
        for u in [0.0, 1e-3, -0.2, 0.5, 0.014, 0.016, -0.99] {
            let (_, jac) = a.derivative_and_jacobian(&s, &input(u, 0.0));
            let h = 1e-7;
            let fd = (a.derivative(&s, &input(u + h, 0.0))[0]
                - a.derivative(&s, &input(u - h, 0.0))[0])
                / (2.0 * h);
            let an = jac.d_command[0];
            assert!(
                (fd - an).abs() <= 1e-6 * fd.abs().max(1.0),
                "db {db}, u {u}: FD {fd} vs {an}"
            );
            for r in 1..NS {
                assert_eq!(jac.d_command[r], 0.0);
            }
        }
    }
}

#[test]
fn jacobian_matches_finite_differences_on_every_branch() {
    for a in [j2(), j2_realistic()] {
        jacobian_matches_finite_differences(&a);
    }
}

fn jacobian_matches_finite_differences(a: &Actuator) {
    let scale = [1e-7, 1.0, 1.0, 1e-8, 1e-6];
    for (s, inp) in in_every_mode(branch_states()) {
        let (d0, jac) = a.derivative_and_jacobian(&s, &inp);
        assert_eq!(d0, a.derivative(&s, &inp));
        for k in 0..NS {
            let h = scale[k];
            let bump = |e: f64| {
                let mut v = [s.spool, s.p_a, s.p_b, s.omega, s.theta];
                v[k] += e;
                ActuatorState {
                    spool: v[0],
                    p_a: v[1],
                    p_b: v[2],
                    omega: v[3],
                    theta: v[4],
                }
            };
            let (dp, dm) = (a.derivative(&bump(h), &inp), a.derivative(&bump(-h), &inp));
            for r in 0..NS {
                let fd = (dp[r] - dm[r]) / (2.0 * h);
                let an = jac.d_state[r][k];
                assert!(
                    (fd - an).abs() <= 1e-5 * an.abs().max(fd.abs()).max(1e-6),
                    "{s:?}: ∂f{r}/∂s{k}: FD {fd} vs {an}"
                );
            }
        }
        let h = 1e-3;
        let tp = a.derivative(
            &s,
            &ActuatorInput {
                tau_load: inp.tau_load + h,
                ..inp
            },
        );
        let tm = a.derivative(
            &s,
            &ActuatorInput {
                tau_load: inp.tau_load - h,
                ..inp
            },
        );
        let fd = (tp[3] - tm[3]) / (2.0 * h);
        assert!(
            (fd - jac.d_tau_load[3]).abs() <= 1e-6 * fd.abs(),
            "∂ω̇/∂τ: {fd} vs {}",
            jac.d_tau_load[3]
        );
    }
}

#[test]
fn power_books_balance_exactly_and_no_loss_is_negative() {
    // supply = losses + power to the load + rates of stored energy, on every branch and
    // on a spread of pseudo-random states (a fixed linear congruential sequence), with
    // and without the realistic friction and underlap
    for a in [j2(), j2_realistic()] {
        power_books_balance(&a);
    }
}

fn power_books_balance(a: &Actuator) {
    let mut cases = branch_states();
    let mut r: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = || {
        r = r
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (r >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..2000 {
        let s = state(
            2.0 * next() - 1.0,
            30e6 * next(),
            30e6 * next(),
            0.2 * (next() - 0.5),
        );
        let inp = ActuatorInput {
            command: 2.0 * next() - 1.0,
            p_supply: 25e6 * next(),
            tau_load: 8000.0 * (next() - 0.5),
            friction: Friction::Regularised,
        };
        cases.push((s, inp));
    }
    for (s, inp) in in_every_mode(cases) {
        let w = a.power(&s, &inp);
        let rest = w.losses() + w.to_load + w.oil_rate + w.kinetic_rate;
        let size = w.supply.abs() + w.losses() + w.to_load.abs() + w.oil_rate.abs();
        assert!(
            (w.supply - rest).abs() <= 1e-9 * size.max(1e-9),
            "{s:?} {inp:?}: {w:?}"
        );
        for (name, v) in [
            ("throttling", w.throttling),
            ("leakage", w.leakage),
            ("relief", w.relief),
            ("makeup", w.makeup),
            ("mesh friction", w.mesh_friction),
            ("viscous", w.viscous),
            ("friction", w.friction),
        ] {
            assert!(v >= 0.0, "{name} = {v} W in {s:?} {inp:?}");
        }
    }
}

#[test]
fn stored_energy_rates_are_the_derivatives_of_the_stored_energies() {
    let a = j2();
    for (s, inp) in branch_states() {
        let d = a.derivative(&s, &inp);
        let w = a.power(&s, &inp);
        let h = 1e-6;
        let at = |k: f64| ActuatorState {
            p_a: s.p_a + k * d[1],
            p_b: s.p_b + k * d[2],
            omega: s.omega + k * d[3],
            ..s
        };
        let oil = (a.oil_energy(&at(h)) - a.oil_energy(&at(-h))) / (2.0 * h);
        let kin = (a.kinetic_energy(&at(h)) - a.kinetic_energy(&at(-h))) / (2.0 * h);
        assert!((oil - w.oil_rate).abs() <= 1e-6 * w.oil_rate.abs().max(1e-3));
        assert!((kin - w.kinetic_rate).abs() <= 1e-6 * w.kinetic_rate.abs().max(1e-6));
    }
}

#[test]
fn symmetric_chambers_obey_the_single_pressure_model() {
    // with p_A + p_B = p_s + p_t, ṗ_L = (4β/V_t)(Q_L − D·N·ω − C·p_L) with the textbook
    // load flow of the whole valve, and the matched lands keep the sum constant
    let a = j2();
    let p = &a.params;
    for (x, pl, w) in [(0.3, 5e6, 0.02), (-0.7, -3e6, -0.05), (0.9, 19e6, 0.0)] {
        let s = ActuatorState {
            spool: x,
            omega: w,
            ..ActuatorState::with_load(pl, PS, p.tank_pressure)
        };
        let d = a.derivative(&s, &input(0.0, 0.0));
        let q_l = orifice_flow(
            x,
            pl,
            PS,
            p.tank_pressure,
            p.rated_flow,
            p.rated_pressure_drop,
            p.regularization,
        );
        let want =
            4.0 * p.bulk_modulus / p.volume * (q_l - p.displacement * p.ratio * w - p.leakage * pl);
        assert!(
            (d[1] - d[2] - want).abs() <= 1e-9 * want.abs(),
            "{} vs {want}",
            d[1] - d[2]
        );
        assert!(
            (d[1] + d[2]).abs() <= 1e-9 * want.abs(),
            "sum drifts: {}",
            d[1] + d[2]
        );
        assert!((a.load_flow(&s, PS) - q_l).abs() <= 1e-12 * q_l.abs());
    }
}

#[test]
fn efficiency_applies_on_the_side_that_receives_the_power() {
    // at a steady speed well outside the friction band, ω̇ = 0 fixes the torque balance
    let a = j2();
    let p = &a.params;
    let n = p.ratio;
    let pl = 10e6;
    let w = 100.0 * p.friction_velocity;
    let sw = w / (w * w + p.friction_velocity.powi(2)).sqrt();
    let balance = |tau: f64, omega: f64| {
        let s = ActuatorState {
            omega,
            ..ActuatorState::with_load(pl, PS, p.tank_pressure)
        };
        a.derivative(&s, &input(0.0, tau))[3]
    };
    let viscous = p.motor_viscous * n * w * n;
    // motoring (ω > 0 with p_L > 0): the joint receives N·η_eff·D·p_L
    let motoring = n * p.displacement * pl * (1.0 - (1.0 - p.efficiency) * sw) - viscous;
    assert!(
        balance(motoring, w).abs() < 1e-6,
        "{}",
        balance(motoring, w)
    );
    assert!(((motoring + viscous) / a.joint_torque(pl) - 1.0).abs() < 1e-4);
    // back-driven (ω < 0): the load must exceed N·D·p_L by the mesh loss of its own torque
    // (the viscous friction resists the motion too)
    let back = (n * p.displacement * pl + viscous) / (1.0 - (1.0 - p.efficiency) * sw);
    assert!(balance(back, -w).abs() < 1e-6, "{}", balance(back, -w));
    assert!((back / a.backdriven_torque(pl + viscous / (n * p.displacement)) - 1.0).abs() < 1e-4);
    // the mesh loss is positive in both cases
    for (tau, omega) in [(motoring, w), (back, -w)] {
        let s = ActuatorState {
            omega,
            ..ActuatorState::with_load(pl, PS, p.tank_pressure)
        };
        assert!(a.power(&s, &input(0.0, tau)).mesh_friction > 0.0);
    }
}

#[test]
fn underlap_leaks_at_the_null_and_doubles_the_flow_gain() {
    let (a, r) = (j2(), j2_realistic());
    let pt = a.params.tank_pressure;
    let s = ActuatorState::with_load(0.0, PS, pt);
    // critical centre: nothing passes at the null
    let f = a.flows(&s, &input(0.0, 0.0));
    assert_eq!((f.supply, f.tank, f.load), (0.0, 0.0, 0.0));
    // underlapped: P→A→T and P→B→T each pass K·x_u·sqrt(Δp/2), but no load flow
    let f = r.flows(&s, &input(0.0, 0.0));
    let xu = r.params.underlap;
    let k = r.params.rated_flow * (2.0 / r.params.rated_pressure_drop).sqrt();
    let want = 2.0 * k * xu * (0.5 * (PS - pt)).sqrt();
    assert!(
        (f.supply / want - 1.0).abs() < 1e-6,
        "{} vs {want}",
        f.supply
    );
    assert!((f.tank / f.supply - 1.0).abs() < 1e-12);
    assert!(f.load.abs() < 1e-12 * want);
    assert!(f.throttling > 0.0);
    // inside the underlap the load flow gain is twice the critical centre's; outside it
    // the two valves agree once the spool has passed x_u
    let x = 0.5 * xu;
    let gain = |act: &Actuator, x: f64| {
        act.flows(&ActuatorState { spool: x, ..s }, &input(0.0, 0.0))
            .load
            / x
    };
    assert!((gain(&r, x) / gain(&a, x) - 2.0).abs() < 1e-6);
    let far = 0.5;
    let shifted = a
        .flows(
            &ActuatorState {
                spool: far + xu,
                ..s
            },
            &input(0.0, 0.0),
        )
        .load;
    let under = r
        .flows(&ActuatorState { spool: far, ..s }, &input(0.0, 0.0))
        .load;
    assert!((under / shifted - 1.0).abs() < 1e-9, "{under} vs {shifted}");
}

#[test]
fn dry_friction_peaks_at_breakaway_and_always_opposes_the_motion() {
    let (fc, fs, vst, vs) = (1.0, 1.5, 0.01, 2e-3);
    // well past the regularisation the level starts at the breakaway value and decays to
    // the Coulomb value past the Stribeck velocity
    let at = |v: f64| friction_torque(v, fc, fs, vst, vs).0;
    let v = 0.2 * vst;
    let level = fc + (fs - fc) * (-0.04f64).exp();
    assert!((at(v) - level * v / (v * v + vs * vs).sqrt()).abs() < 1e-12);
    let sw = v / (v * v + vs * vs).sqrt();
    assert!(
        at(v) / sw > 1.45,
        "near breakaway at a fifth of the Stribeck velocity"
    );
    assert!((at(1.0) - fc).abs() < 1e-4);
    assert!(at(0.012) > at(0.1), "the Stribeck dip");
    for i in -200..=200 {
        let v = 1e-4 * i as f64;
        let (t, d) = friction_torque(v, fc, fs, vst, vs);
        assert!(t * v >= 0.0, "never drives: v {v}, τ {t}");
        let h = 1e-9;
        let fd = (at(v + h) - at(v - h)) / (2.0 * h);
        assert!(
            (fd - d).abs() <= 1e-5 * d.abs().max(1.0),
            "v {v}: FD {fd} vs {d}"
        );
    }
    assert_eq!(friction_torque(0.3, 0.0, 0.0, vst, vs), (0.0, 0.0));
    assert_eq!(at(0.0), 0.0);
}

#[test]
fn motor_friction_costs_the_torque_it_states() {
    // at a steady speed well past the Stribeck velocity, ω̇ = 0 needs the pressure torque
    // to cover F_c + f_s·D·(p_A + p_B) more than without it
    // (either chamber the higher one: the seals feel the sum)
    let (a, r) = (j2(), j2_realistic());
    let p = &r.params;
    for (load, tau, w) in [(8e6, 3000.0, 50.0), (-6e6, -2000.0, -50.0)] {
        let w = w * p.stribeck_velocity;
        let s = ActuatorState {
            omega: w,
            ..ActuatorState::with_load(load, PS, p.tank_pressure)
        };
        let d0 = a.derivative(&s, &input(0.0, tau))[3];
        let d1 = r.derivative(&s, &input(0.0, tau))[3];
        let sw = w / (w * w + p.stick_velocity.powi(2)).sqrt();
        let want = (p.coulomb_torque + p.seal_friction * p.displacement * (s.p_a + s.p_b)) * sw;
        let got = (d0 - d1) * p.motor_inertia * p.ratio;
        assert!((got / want - 1.0).abs() < 1e-6, "{got} vs {want}");
        assert!(r.power(&s, &input(0.0, tau)).friction > 0.0);
    }
    // a (non-physical) negative pressure sum loads no seal: Coulomb friction alone
    let w = 50.0 * p.stribeck_velocity;
    let s = state(0.0, -2e5, 1e5, w);
    let got = (a.derivative(&s, &input(0.0, 0.0))[3] - r.derivative(&s, &input(0.0, 0.0))[3])
        * p.motor_inertia
        * p.ratio;
    let want = p.coulomb_torque * w / (w * w + p.stick_velocity.powi(2)).sqrt();
    assert!((got / want - 1.0).abs() < 1e-6, "{got} vs {want}");
    // and no seal slope there either: ∂ω̇/∂p_A is the pressure torque's alone
    let (_, jac) = r.derivative_and_jacobian(&s, &input(0.0, 0.0));
    let h = 1.0;
    let bump = |e: f64| {
        r.derivative(
            &ActuatorState {
                p_a: s.p_a + e,
                ..s
            },
            &input(0.0, 0.0),
        )[3]
    };
    let fd = (bump(h) - bump(-h)) / (2.0 * h);
    assert!(
        (jac.d_state[3][1] - fd).abs() <= 1e-6 * fd.abs(),
        "{} vs {fd}",
        jac.d_state[3][1]
    );
}

#[test]
fn relief_and_makeup_valves_bound_the_chambers() {
    let a = j2();
    let p = &a.params;
    // at rated relief flow the load pressure sits at setting + override (+ half the
    // ramp's rounding)
    let eps = p.regularization;
    let s = ActuatorState {
        p_a: p.tank_pressure + p.relief_pressure + p.relief_override + 0.5 * eps,
        p_b: p.tank_pressure,
        ..Default::default()
    };
    let f = a.flows(&s, &input(0.0, 0.0));
    assert!(
        (f.relief / p.rated_flow - 1.0).abs() < 1e-12,
        "{}",
        f.relief
    );
    // closed below the setting, in both directions
    let s = ActuatorState::with_load(0.99 * p.relief_pressure, PS, p.tank_pressure);
    assert_eq!(a.flows(&s, &input(0.0, 0.0)).relief, 0.0);
    let s = ActuatorState::with_load(-0.99 * p.relief_pressure, PS, p.tank_pressure);
    assert_eq!(a.flows(&s, &input(0.0, 0.0)).relief, 0.0);
    // the make-up valve feeds a chamber below tank and nothing above
    let s = ActuatorState {
        p_a: p.tank_pressure - p.makeup_drop - 0.5 * eps,
        p_b: p.tank_pressure + 1e3,
        ..Default::default()
    };
    let f = a.flows(&s, &input(0.0, 0.0));
    assert!((f.makeup[0] / p.rated_flow - 1.0).abs() < 1e-12);
    assert_eq!(f.makeup[1], 0.0);
    assert!(f.tank < 0.0, "make-up flow is drawn from the tank");
}

#[test]
fn a_failed_supply_leaves_the_ports_at_tank_pressure() {
    // the valve wide open on a supply of 0: the P port sits at tank pressure, so the
    // chambers at tank see no drop and the tank's pressure drives nothing
    let a = j2();
    let pt = a.params.tank_pressure;
    assert_eq!(a.supply_port(0.0), pt);
    assert_eq!(a.supply_port(21e6), 21e6);
    for x in [-1.0, 1.0] {
        let s = ActuatorState {
            spool: x,
            p_a: pt,
            p_b: pt,
            ..Default::default()
        };
        let inp = ActuatorInput {
            command: x,
            p_supply: 0.0,
            tau_load: 0.0,
            friction: Friction::Regularised,
        };
        let f = a.flows(&s, &inp);
        assert_eq!((f.supply, f.tank), (0.0, 0.0), "{f:?}");
        let d = a.derivative(&s, &inp);
        assert_eq!((d[1], d[2], d[3]), (0.0, 0.0, 0.0));
    }
}

#[test]
fn flows_are_signed() {
    let a = j2();
    let p = &a.params;
    // opening towards a chamber above the supply pushes oil back into it
    let s = ActuatorState {
        spool: 0.5,
        p_a: PS + 2e6,
        p_b: 5e6,
        ..Default::default()
    };
    let f = a.flows(&s, &input(0.5, 0.0));
    assert!(f.supply < 0.0 && f.tank > 0.0, "{f:?}");
    // normal operation: drawn from the supply, returned to the tank, equal when the
    // chambers are symmetric
    let s = ActuatorState {
        spool: -0.5,
        ..ActuatorState::with_load(-4e6, PS, p.tank_pressure)
    };
    let f = a.flows(&s, &input(-0.5, 0.0));
    assert!(
        f.supply > 0.0 && (f.tank / f.supply - 1.0).abs() < 1e-12,
        "{f:?}"
    );
}

#[test]
fn linearised_hydraulic_frequency_matches_the_formula() {
    // motor alone, unloaded, at rest: the mesh friction vanishes with the torques and
    // the (p_A, p_B, ω) system oscillates at sqrt(4βD²/(V_t·J))
    let a = j2();
    let s = ActuatorState::with_load(0.0, PS, a.params.tank_pressure);
    let (_, j) = a.derivative_and_jacobian(&s, &input(0.0, 0.0));
    // the load-pressure mode: ṗ_L row = row A − row B acting on (p_L, ω)
    let dpl_dpl = 0.5 * (j.d_state[1][1] - j.d_state[1][2] - j.d_state[2][1] + j.d_state[2][2]);
    let dpl_dw = j.d_state[1][3] - j.d_state[2][3];
    let dw_dpl = j.d_state[3][1];
    let dw_dw = j.d_state[3][3];
    let det = dpl_dpl * dw_dw - dpl_dw * dw_dpl;
    let wn = det.sqrt();
    let want = a.natural_frequency(a.params.motor_inertia);
    assert!((wn / want - 1.0).abs() < 0.02, "ω_n {wn} vs {want}");
}

#[test]
fn spool_step_response_has_the_configured_time_constant() {
    let a = j2();
    let tau = a.params.spool_time_constant;
    let db = a.params.deadband;
    let u = 0.5 * (1.0 - db) + db; // opens to 0.5 after the deadband
    let mut s = ActuatorState::default();
    let inp = input(u, 0.0);
    let h = tau / 1000.0;
    let (mut t, mut t63) = (0.0, None);
    while t < 5.0 * tau {
        let f = |x: f64| a.derivative(&ActuatorState { spool: x, ..s }, &inp)[0];
        let x = s.spool;
        let k1 = f(x);
        let k2 = f(x + 0.5 * h * k1);
        let k3 = f(x + 0.5 * h * k2);
        let k4 = f(x + h * k3);
        s.spool = x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        t += h;
        if t63.is_none() && s.spool >= 0.5 * (1.0 - (-1.0f64).exp()) {
            t63 = Some(t);
        }
    }
    let t63 = t63.expect("reaches 63 %");
    assert!(
        (t63 / tau - 1.0).abs() < 0.01,
        "63 % at {t63} s, τ_v = {tau} s"
    );
    assert!((s.spool - 0.5).abs() < 0.01);
}

#[test]
fn bad_parameters_are_named() {
    let mut p = defaults::joint(2);
    p.volume = -1e-4;
    assert_eq!(Actuator::new(p).unwrap_err().name, "volume");
    let mut p = defaults::joint(2);
    p.bulk_modulus = 0.0;
    assert_eq!(Actuator::new(p).unwrap_err().name, "bulk_modulus");
    let mut p = defaults::joint(2);
    p.spool_time_constant = 0.0;
    assert_eq!(Actuator::new(p).unwrap_err().name, "spool_time_constant");
    let mut p = defaults::joint(2);
    p.relief_pressure = f64::NAN;
    assert_eq!(Actuator::new(p).unwrap_err().name, "relief_pressure");
    let mut p = defaults::joint(2);
    p.friction_velocity = 0.0;
    assert_eq!(Actuator::new(p).unwrap_err().name, "friction_velocity");
    let a = j2();
    assert!(
        a.check_supply(0.0).is_ok(),
        "a failed supply is a state, not an error"
    );
    for bad in [-1.0, f64::NAN, f64::INFINITY] {
        let e = a.check_supply(bad).unwrap_err();
        assert_eq!(e.name, "p_supply");
    }
}

#[test]
fn holding_4000_newton_metres_needs_about_7_9_mpa() {
    let a = j2();
    let p = a.holding_pressure(4000.0);
    assert!((p / 1e6 - 7.86).abs() < 0.02, "{}", p / 1e6);
    // at rest the friction is zero: ω̇ = 0 at that pressure
    let s = ActuatorState::with_load(p, PS, a.params.tank_pressure);
    assert!(a.derivative(&s, &input(0.0, 4000.0))[3].abs() < 1e-9);
}

/// Every limit `validate` states, at its boundary: the value on the boundary's legal side
/// passes, the first one past it (and NaN, ±∞ where they are not excluded by a range
/// anyway) is refused, naming the parameter, the value and the rule.
#[test]
fn parameters_are_refused_past_each_limit_and_named() {
    type Set = fn(&mut ActuatorParams, f64);
    let cases: &[(&str, Set, &[f64], &[f64])] = &[
        (
            "displacement",
            |p, x| p.displacement = x,
            &[1e-9],
            &[0.0, -1e-6, f64::NAN, f64::INFINITY],
        ),
        (
            "leakage",
            |p, x| p.leakage = x,
            &[0.0, 1e-12],
            &[-1e-20, f64::NAN, f64::INFINITY],
        ),
        (
            "deadband",
            |p, x| p.deadband = x,
            &[0.0, 0.499],
            &[0.5, 0.6, -1e-9, f64::NAN, f64::INFINITY],
        ),
        (
            "underlap",
            |p, x| p.underlap = x,
            &[0.0, 0.2],
            &[0.2000001, 1.0, -1e-9, f64::INFINITY],
        ),
        (
            "seal_friction",
            |p, x| p.seal_friction = x,
            &[0.0, 0.5],
            &[0.5000001, 2.0, f64::INFINITY],
        ),
        (
            "efficiency",
            |p, x| p.efficiency = x,
            &[1e-3, 1.0],
            &[0.0, -0.5, 1.0000001, 1.5, f64::NAN, f64::INFINITY],
        ),
    ];
    for (name, set, good, bad) in cases {
        for &x in *good {
            let mut p = defaults::joint(2);
            set(&mut p, x);
            assert_eq!(p.validate(), Ok(()), "{name} = {x} is legal");
        }
        for &x in *bad {
            let mut p = defaults::joint(2);
            set(&mut p, x);
            let e = p.validate().expect_err(&format!("{name} = {x} passed"));
            assert_eq!(e.name, *name, "{name} = {x}: {e}");
            assert!(e.value == x || x.is_nan() && e.value.is_nan());
        }
    }
    // breakaway at least Coulomb: equal passes, below is refused
    let mut p = defaults::realistic(2);
    p.stiction_torque = p.coulomb_torque;
    assert_eq!(p.validate(), Ok(()));
    p.stiction_torque = 0.99 * p.coulomb_torque;
    assert_eq!(p.validate().unwrap_err().name, "stiction_torque");
    // the message a user reads
    let mut p = defaults::joint(2);
    p.efficiency = 1.5;
    let e = Actuator::new(p).unwrap_err();
    assert_eq!(e.to_string(), "efficiency = 1.5: must be in (0, 1]");
}

/// A critical-centre valve at its null (x = 0, no underlap) belongs to its P→A side: the
/// spool column of the Jacobian is the one-sided slope towards positive openings, not the
/// sum of both sides' slopes.
#[test]
fn a_critical_centre_at_its_null_takes_the_p_to_a_slope() {
    let a = j2();
    assert_eq!(a.params.underlap, 0.0);
    let s = state(0.0, 12e6, 8e6, 0.0);
    let inp = input(0.0, 0.0);
    let (d0, jac) = a.derivative_and_jacobian(&s, &inp);
    let h = 1e-9;
    let dp = a.derivative(&ActuatorState { spool: h, ..s }, &inp);
    for r in [1, 2] {
        let fd = (dp[r] - d0[r]) / h;
        let an = jac.d_state[r][0];
        assert!(fd.abs() > 1e9, "row {r}: the P→A land moves the pressure");
        assert!(
            (fd - an).abs() <= 1e-5 * fd.abs(),
            "row {r}: FD {fd} vs {an}"
        );
    }
}

#[test]
fn a_sliding_motor_feels_the_stribeck_level_against_its_mode() {
    // Forward and backward: F_c + (F_s − F_c)·exp(−(ω/ω_st)²) + f_s·D_m·(p_A + p_B), with the
    // mode's sign and no regularisation, read through ω̇ against the frictionless motor
    let a = j2_realistic();
    let p = &a.params;
    for (w, mode) in [
        (0.0, Friction::Forward),
        (0.0, Friction::Backward),
        (3e-5, Friction::Forward),
        (0.02, Friction::Forward),
        (-0.01, Friction::Backward),
    ] {
        let s = state(0.1, 12e6, 9e6, w);
        let i = ActuatorInput {
            friction: mode,
            ..input(0.1, 800.0)
        };
        let mut bare = a.clone();
        bare.params.coulomb_torque = 0.0;
        bare.params.stiction_torque = 0.0;
        bare.params.seal_friction = 0.0;
        let jm = p.motor_inertia * p.ratio;
        let felt = (bare.derivative(&s, &i)[3] - a.derivative(&s, &i)[3]) * jm;
        let level = p.coulomb_torque
            + (p.stiction_torque - p.coulomb_torque) * (-(w / p.stribeck_velocity).powi(2)).exp()
            + p.seal_friction * p.displacement * (s.p_a + s.p_b);
        let want = mode.direction() * level;
        assert!(
            (felt - want).abs() <= 1e-9 * level,
            "ω {w} {mode:?}: {felt} N·m vs {want}"
        );
    }
}

#[test]
fn a_stuck_motor_stands_still_and_its_pressures_move_on() {
    let a = j2_realistic();
    let s = state(0.3, 14e6, 7e6, 0.0);
    let stuck = ActuatorInput {
        friction: Friction::Stick,
        ..input(0.4, 2500.0)
    };
    let d = a.derivative(&s, &stuck);
    assert_eq!((d[3], d[4]), (0.0, 0.0));
    // the valve and the chambers as for any motor at rest
    let free = a.derivative(
        &s,
        &ActuatorInput {
            friction: Friction::Forward,
            ..stuck
        },
    );
    assert_eq!(d[..3], free[..3]);
    assert!(free[3] != 0.0);
}

#[test]
fn karnopps_rule_sticks_below_breakaway_and_slides_the_way_the_drive_pushes() {
    let a = j2_realistic();
    let p = a.params.clone();
    let s = state(0.0, 12e6, 9e6, 0.0);
    let cap = a.breakaway(&s);
    let want_cap = p.stiction_torque + p.seal_friction * p.displacement * 21e6;
    assert!((cap - want_cap).abs() <= 1e-12 * cap, "{cap} vs {want_cap}");
    // the load torque at which the drive D_m·p_L − τ/N is ±cap
    let tau_at = |drive: f64| p.ratio * (p.displacement * s.p_load() - drive);
    let rule = |tau: f64, omega: f64| a.next_friction(&ActuatorState { omega, ..s }, tau);
    assert_eq!(rule(tau_at(0.0), 0.0), Friction::Stick);
    assert_eq!(rule(tau_at(0.999 * cap), 0.0), Friction::Stick);
    assert_eq!(rule(tau_at(-0.999 * cap), 0.0), Friction::Stick);
    assert_eq!(rule(tau_at(1.001 * cap), 0.0), Friction::Forward);
    assert_eq!(rule(tau_at(-1.001 * cap), 0.0), Friction::Backward);
    // a turning motor slides its own way, whatever drives it
    assert_eq!(rule(tau_at(0.0), 1e-9), Friction::Forward);
    assert_eq!(rule(tau_at(2.0 * cap), -1e-9), Friction::Backward);
    // the switching functions: positive while the mode holds, zero where it ends
    let at = |tau: f64, omega: f64, friction| {
        a.switching(
            &ActuatorState { omega, ..s },
            &ActuatorInput {
                friction,
                ..input(0.0, tau)
            },
        )
    };
    assert!((at(tau_at(cap), 0.0, Friction::Stick)).abs() <= 1e-9 * cap);
    assert!(at(tau_at(0.5 * cap), 0.0, Friction::Stick) > 0.0);
    assert!(at(tau_at(-1.5 * cap), 0.0, Friction::Stick) < 0.0);
    assert_eq!(at(0.0, 0.02, Friction::Forward), 0.02);
    assert_eq!(at(0.0, 0.02, Friction::Backward), -0.02);
    assert_eq!(at(0.0, 0.02, Friction::Regularised), 1.0);
    // no dry friction: no modes
    assert_eq!(j2().next_friction(&s, tau_at(0.0)), Friction::Regularised);
    for m in [
        Friction::Regularised,
        Friction::Stick,
        Friction::Forward,
        Friction::Backward,
    ] {
        assert_eq!(Friction::from_code(m.code()), Some(m));
    }
    assert_eq!(Friction::from_code(4), None);
}
