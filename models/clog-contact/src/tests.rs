use super::*;
use fmu_src::{FmuModel, Log};

#[test]
fn force_pushes_back_then_breaks_then_slides() {
    let mut m = ClogContact::new();
    let mut log = Log::default();
    m.initialize(0.0, &mut log).unwrap();
    m.x = m.x_clog - 1e-3;
    assert_eq!(m.contact_force(), 0.0);
    m.x = m.x_clog + 0.5e-3;
    m.v = 0.0;
    assert!((m.contact_force() + 100.0).abs() < 1e-9);
    m.do_step(0.0, 0.01, &mut log).unwrap();
    assert!(!m.broken);
    m.x = m.x_clog + 1.01e-3; // 202 N
    m.do_step(0.01, 0.01, &mut log).unwrap();
    assert!(m.broken);
    assert_eq!(m.breakthroughs, 1);
    m.v = 5e-3;
    assert!((m.contact_force() + 20.0 * (5.0f64).tanh()).abs() < 1e-9);
    m.x = m.x_clog + 0.06;
    assert_eq!(m.contact_force(), 0.0);
}

#[test]
fn a_breakthrough_time_ulps_after_the_clock_is_a_valid_restored_state() {
    let mut m = ClogContact::new();
    m.broken = true;
    m.breakthroughs = 1;
    // six steps of 0.01 summed plainly (the model) and with compensation (the clock)
    m.breakthrough_time = 0.060000000000000005;
    m.time = 0.060000000000000005;
    assert_eq!(m.check_restored(Some(0.06)), Ok(()));
    // but before initialisation the clog cannot have broken
    assert!(m.check_restored(None).is_err());
    m.breakthrough_time = 0.5;
    assert!(
        m.check_restored(Some(0.06)).is_err(),
        "a breakthrough in the future"
    );
}

#[test]
fn invalid_parameters_are_named() {
    let mut m = ClogContact::new();
    m.friction_force = 500.0;
    let e = m.initialize(0.0, &mut Log::default()).unwrap_err();
    assert!(e.to_string().contains("friction_force"));
}

/// A clog with its TLM port on, the line starting at `x0`.
fn with_port(z: f64, round_trip: i32, x0: f64) -> ClogContact {
    let mut m = ClogContact::new();
    m.impedance = z;
    m.round_trip = round_trip;
    m.x = x0;
    m.initialize(0.0, &mut Log::default()).unwrap();
    m
}

#[test]
fn the_line_end_moves_as_an_independent_integration_of_its_law_says() {
    // one step with a wave that presses hard: the end enters the clog, the force rises
    // through F_b inside the step, the clog breaks there and slides on. Reference: the
    // end's law c − Z_c·u = F(δ, u) solved for u and integrated by RK4 at 1 µs, the
    // crossing located between two of its steps
    let (z, h, c) = (2e4, 0.02, 2000.0);
    let mut m = with_port(z, 0, 2.70 - 0.2e-3);
    m.x_clog = 2.70;
    m.wave_in = c;
    let (k, d, fb) = (m.stiffness, m.damping, m.breakthrough_force);
    let u_of = |delta: f64| -> f64 {
        if delta <= 0.0 {
            c / z
        } else {
            (c - k * delta) / (z + d)
        }
    };
    let (mut delta, mut t, dt) = (-0.2e-3, 0.0, 1e-6);
    let force = |delta: f64| {
        if delta > 0.0 {
            k * delta + d * u_of(delta)
        } else {
            0.0
        }
    };
    while force(delta) < fb {
        let k1 = u_of(delta);
        let k2 = u_of(delta + 0.5 * dt * k1);
        let k3 = u_of(delta + 0.5 * dt * k2);
        let k4 = u_of(delta + dt * k3);
        delta += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        t += dt;
    }
    let mut log = Log::default();
    m.do_step(0.0, h, &mut log).unwrap();
    assert!(m.broken && m.breakthroughs == 1);
    assert!(
        (m.breakthrough_time - t).abs() < 2e-6,
        "{} vs {t}",
        m.breakthrough_time
    );
    assert!(m.breakthrough_time > 0.0 && m.breakthrough_time < h);
    assert!((m.peak_force - fb).abs() < 1e-9 * fb, "{}", m.peak_force);
    // then sliding: the friction force against c − Z_c·u, inside the clog
    let f = -m.contact_force();
    assert!(f > 0.0 && f <= m.friction_force, "{f}");
    let u = m.slide_velocity(c);
    assert!((c - z * u - f).abs() < 1e-9 * c);
    // the wave sent back is the step's mean: c − 2·Z_c·Δx/h
    let dx = m.x_end - (2.70 - 0.2e-3);
    assert!((m.wave_out - (c - 2.0 * z * dx / h)).abs() < 1e-9 * c);
}

#[test]
fn a_velocity_source_through_the_line_breaks_the_clog_where_a_rigid_tool_would() {
    // the other end of the line driven at V (a rigid tool on an ideal motion), a Jacobi
    // exchange of the waves every h: against the rigid contact's F = k·V·(t − t_touch)
    // + d·V the clog breaks within one step of its time, at exactly F_b, having never
    // lost the contact; the source's work, the clog's and the line's own energy balance
    // to well below 1 %, and the line takes energy (passive), never gives it
    for (h, z) in [(0.01, 1e4), (0.001, 1e4), (0.01, 5e3)] {
        let v = 3e-3;
        let x0 = 2.70 - 0.1;
        let mut m = with_port(z, 2, x0);
        m.x_clog = 2.70;
        let (k, d, fb) = (m.stiffness, m.damping, m.breakthrough_force);
        let t_touch = 0.1 / v;
        let t_break = t_touch + (fb - d * v) / (k * v);
        let mut log = Log::default();
        let mut w_src = 0.0; // the wave out of the source's end
        let (mut w_source_work, mut touched, mut lost) = (0.0, false, 0);
        let (mut w0, mut drift) = (0.0, 0.0);
        let n = ((t_break + 0.5) / h) as usize;
        for i in 0..n {
            let t = i as f64 * h;
            let c_clog = w_src;
            let w_clog = m.wave_out;
            // Jacobi: both ends step on the other's wave of the last step
            m.wave_in = c_clog;
            let c_src = w_clog;
            let f_src = c_src + z * v;
            m.do_step(t, h, &mut log).unwrap();
            w_source_work += f_src * v * h;
            w_src = c_src + 2.0 * z * v;
            let f = -m.contact_force();
            if !m.broken {
                if f > 0.0 {
                    touched = true;
                } else if touched {
                    lost += 1;
                }
                // the line's energy: both waves in flight, h·w²/(4·Z_c) each
                let e_line = h * (w_src * w_src + m.wave_out * m.wave_out) / (4.0 * z);
                let balance = w_source_work - m.work - e_line;
                if !touched {
                    w0 = balance;
                } else {
                    drift = balance - w0;
                    assert!(drift >= -1e-12, "h {h}, Z_c {z}: the line gave {drift} J");
                }
            }
        }
        assert_eq!(m.breakthroughs, 1, "h {h}, Z_c {z}");
        assert_eq!(lost, 0, "h {h}, Z_c {z}");
        // over the whole episode, up to the last point before the breakthrough
        assert!(
            drift < 0.01 * fb * fb / (2.0 * k),
            "h {h}, Z_c {z}: drift {drift} J"
        );
        assert!(
            (m.breakthrough_time - t_break).abs() <= h,
            "h {h}, Z_c {z}: {} vs {t_break}",
            m.breakthrough_time
        );
        assert!((m.peak_force - fb).abs() < 1e-9 * fb, "{}", m.peak_force);
    }
}

#[test]
fn the_wave_partial_matches_finite_differences_in_every_phase() {
    for (x_end, broken) in [(2.70 + 0.4e-3, false), (2.70 + 2e-3, true), (2.69, false)] {
        let mut m = with_port(1e4, 2, 2.69);
        m.x_clog = 2.70;
        m.x_end = x_end;
        m.broken = broken;
        m.line_compliance = 0.01 / 1e4;
        m.wave_in = 90.0;
        let an = m.contact_force_wave_partial();
        let eps = 1e-4;
        let f = |c: f64| {
            let mut n = m.clone();
            n.wave_in = c;
            n.contact_force()
        };
        let fd = (f(90.0 + eps) - f(90.0 - eps)) / (2.0 * eps);
        assert!(
            (an - fd).abs() < 1e-6,
            "δ {x_end}, broken {broken}: {an} vs {fd}"
        );
    }
}

#[test]
fn the_port_is_refused_in_model_exchange_and_below_the_clogs_stiffness() {
    let mut m = with_port(1e4, 2, 2.6);
    let e = m.evaluate(0.0, &mut Log::default()).unwrap_err();
    assert!(e.to_string().contains("Co-Simulation"), "{e}");
    // a line softer than half the clog at this step: named, with the impedance to use
    let mut m = with_port(1e3, 2, 2.6);
    let e = m.do_step(0.0, 0.01, &mut Log::default()).unwrap_err();
    assert!(
        e.to_string().contains("raise the impedance above 4000"),
        "{e}"
    );
}

/// An initialised clog whose tip is `gap` before the face, moving in at `v`, with its
/// position interpolated over the steps (ẋ = v).
fn entering(gap: f64, v: f64) -> ClogContact {
    let mut m = ClogContact::new();
    m.initialize(0.0, &mut Log::default()).unwrap();
    m.x = m.x_clog - gap;
    m.v = v;
    m.set_input_derivative(VR_X, v);
    m
}

#[test]
fn interpolated_inputs_break_the_clog_at_its_instant_inside_the_step() {
    // the tip enters at 0.2 m/s from 0.1 mm before the face: F = k·δ + d·v reaches
    // 200 N 3 ms into the step (δ = 0.5 mm); held inputs see no contact in this step
    let mut log = Log::default();
    let mut m = entering(1e-4, 0.2);
    let (xc, k, d) = (m.x_clog, m.stiffness, m.damping);
    let mut held = m.clone();
    held.set_input_derivative(VR_X, 0.0);
    m.do_step(0.0, 0.01, &mut log).unwrap();
    let s_b = (m.breakthrough_force - d * 0.2 + k * 1e-4) / (k * 0.2);
    assert!((s_b - 3e-3).abs() < 1e-12);
    assert!(
        m.broken && (m.breakthrough_time - s_b).abs() < 1e-12,
        "{}",
        m.breakthrough_time
    );
    assert!(
        (m.peak_force - m.breakthrough_force).abs() < 1e-9,
        "{}",
        m.peak_force
    );
    assert!((m.x - (xc - 1e-4 + 0.2 * 0.01)).abs() < 1e-15);
    // the work, exactly: the spring-damper from the touch to the break, then friction
    let (s0, fs) = (5e-4, m.friction_force * (0.2 / m.friction_velocity).tanh());
    let intact = 0.2 * (0.5 * k * 0.2 * (s_b - s0).powi(2) + d * 0.2 * (s_b - s0));
    let sliding = fs * 0.2 * (0.01 - s_b);
    assert!(
        (m.work - (intact + sliding)).abs() < 1e-9 * m.work,
        "{} vs {}",
        m.work,
        intact + sliding
    );
    held.do_step(0.0, 0.01, &mut log).unwrap();
    assert!(!held.broken && held.peak_force == 0.0);
}

#[test]
fn output_derivatives_match_finite_differences_plain_and_through_the_line() {
    // plain: the contact law along the inputs' derivatives
    let mut m = ClogContact::new();
    m.initialize(0.0, &mut Log::default()).unwrap();
    m.x = m.x_clog + 4e-4;
    m.v = 3e-3;
    m.set_input_derivative(VR_X, 3e-3);
    m.set_input_derivative(VR_V, -0.02);
    let e = 1e-6;
    let moved = |s: f64| {
        let mut c = m.clone();
        c.x += 3e-3 * s;
        c.v += -0.02 * s;
        c
    };
    let fd = (moved(e).contact_force() - moved(-e).contact_force()) / (2.0 * e);
    let an = m.output_derivative(20).unwrap();
    assert!((an - fd).abs() < 1e-6 * fd.abs(), "{an} vs {fd}");
    assert_eq!(m.output_derivative(21), Ok(3e-3));
    assert!(
        m.output_derivative(25).is_err(),
        "peak_force is a running maximum"
    );
    // through the line: the end's motion over a short step, the wave held (round_trip 0:
    // a step's length sets the line's compliance otherwise, and the short step's differs)
    let mut p = with_port(1e4, 0, 2.70 - 1e-4);
    p.x_clog = 2.70;
    p.wave_in = 300.0;
    p.do_step(0.0, 0.01, &mut Log::default()).unwrap();
    assert!(p.contact_force() < 0.0, "in contact");
    let (f0, pen0, x0) = (p.contact_force(), p.penetration(), p.x_end);
    let (df, dpen, dx) = (
        p.output_derivative(20).unwrap(),
        p.output_derivative(21).unwrap(),
        p.output_derivative(28).unwrap(),
    );
    let mut q = p.clone();
    let dt = 1e-7;
    q.do_step(0.01, dt, &mut Log::default()).unwrap();
    for (name, an, fd) in [
        ("F_contact.x", df, (q.contact_force() - f0) / dt),
        ("penetration", dpen, (q.penetration() - pen0) / dt),
        ("x_end", dx, (q.x_end - x0) / dt),
    ] {
        assert!(
            (an - fd).abs() < 1e-4 * fd.abs().max(1e-9),
            "{name}: {an} vs {fd}"
        );
    }
}

#[test]
fn an_interpolated_tip_fast_enough_breaks_the_clog_at_the_touch_once() {
    // at 0.5 m/s the damper alone (d·v = 250 N) exceeds F_b at the touch: the clog breaks
    // there, once, with the force it met; a break falling on the step's end counts once
    let mut log = Log::default();
    let mut m = entering(1e-3, 0.5);
    m.do_step(0.0, 0.01, &mut log).unwrap();
    assert_eq!(m.breakthroughs, 1);
    assert!(
        (m.breakthrough_time - 2e-3).abs() < 1e-12,
        "{}",
        m.breakthrough_time
    );
    assert!((m.peak_force - 250.0).abs() < 1e-9, "{}", m.peak_force);
    // a break on the step's end: F = 80 N + 4·10⁴ N/s · s reaches 200 N at 3 ms; steps
    // ending a few ulps either side of it break once at most, and at F_b
    for h in [
        0.003 - 4e-18,
        0.003 - 1e-18,
        0.003,
        0.003 + 1e-18,
        0.003 + 4e-18,
    ] {
        let mut m = entering(1e-4, 0.2);
        m.do_step(0.0, h, &mut log).unwrap();
        assert!(m.breakthroughs <= 1, "{h}");
        assert!((m.peak_force - 200.0).abs() < 1e-6, "{h}: {}", m.peak_force);
        assert_eq!(m.check_restored(Some(h)), Ok(()), "{h}");
    }
}
