//! J2's actuator on the one-joint rig: holding pressure, top speed, servo droop.
//! `cargo run --release -p hydraulics --example j2_rig`
use hydraulics::rig::{Drive, Rig};
use hydraulics::ServoParams;

fn rig(servo: ServoParams, tau: f64) -> Rig {
    Rig::reference_j2(servo, tau)
}

fn settle(r: &Rig, theta: f64) -> f64 {
    let target = move |_t: f64| (theta, 0.0);
    let s = r.run(
        r.at_rest(theta - 1e-3),
        0.0,
        8.0,
        2e-5,
        &Drive::Position(&target),
        |_, _, _| {},
    );
    theta - s.act.theta
}

fn main() {
    let r = rig(ServoParams::default(), 4000.0);
    let s = r.run(
        r.at_rest(0.6 - 1e-3),
        0.0,
        6.0,
        2e-5,
        &Drive::Position(&|_| (0.6, 0.0)),
        |_, _, _| {},
    );
    println!(
        "J2 holding 4000 N·m: p_L = {:.3} MPa (supply 21 MPa)",
        s.act.p_load() / 1e6
    );
    let r = rig(ServoParams::default(), 1000.0);
    let mut top: f64 = 0.0;
    r.run(
        r.at_rest(0.6),
        0.0,
        1.0,
        2e-5,
        &Drive::OpenLoop(1.0),
        |_, s, _| top = top.max(s.act.omega),
    );
    println!(
        "J2 under 1000 N·m, valve fully open: {:.2} °/s",
        top.to_degrees()
    );
    let p_only = ServoParams {
        integral_time: 0.0,
        deadband_compensation: false,
        ..ServoParams::default()
    };
    let d = settle(&rig(p_only, 973.0), 0.6);
    println!(
        "P-only servo (K_v 8/s) holding 973 N·m: droop {d:.3e} rad = {:.2} mm at 2.7 m",
        d * 2.7e3
    );
    let p_only_db_comp = ServoParams {
        integral_time: 0.0,
        ..ServoParams::default()
    };
    let d = settle(&rig(p_only_db_comp, 973.0), 0.6);
    println!("P-only servo with deadband compensation (leakage alone): droop {d:.3e} rad = {:.2} mm at 2.7 m", d * 2.7e3);
    let d = settle(&rig(ServoParams::default(), 973.0), 0.6);
    println!(
        "PI servo (T_i 0.25 s) holding 973 N·m: steady error {:.1e} rad",
        d.abs()
    );
}
