//! The measurement behind the solver choice: explicit RK4 at fixed steps against the
//! ROS2 W-method, on the 40 s paper run with hydraulics (comp 2, 0.01 s communication
//! steps). Reports stability, max |tcp_error − reference| and compute time.
//! `cargo run --release -p leachate-robot --example rk4_vs_ros2`
use fmu_src::FmuModel;
use leachate_robot::plant::Y;
use leachate_robot::{LeachateRobot, Simulator};
use std::time::Instant;

fn reference(m: &LeachateRobot) -> Vec<f64> {
    let mut r = m.clone();
    r.config.max_step = 2.5e-5;
    let mut sim = Simulator::new(&r.config, &r.inputs, 0.0).unwrap();
    let mut out = vec![];
    for k in 0..4000 {
        sim.step(k as f64 * 0.01, 0.01, &r.inputs).unwrap();
        if (k + 1) % 10 == 0 {
            out.push((sim.out.tcp - sim.out.tcp_ref).amax());
        }
    }
    out
}

fn main() {
    let m = LeachateRobot::new();
    let reference = reference(&m);
    println!(
        "{:<8} {:>10} {:>12} {:>16}",
        "method", "step ms", "wall ms", "max dev um"
    );
    for h in [2e-4f64, 5e-4, 1e-3, 2e-3] {
        let t0 = Instant::now();
        let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
        let plant = sim.plant.clone();
        let k = plant.stiffness(m.inputs.temperature);
        let mut y: Y = sim.y;
        let held = sim.held;
        let n = (0.01 / h).round() as usize;
        let mut dev: f64 = 0.0;
        let mut ok = true;
        'outer: for s in 0..4000 {
            for i in 0..n {
                let t = s as f64 * 0.01 + i as f64 * h;
                let c0 = plant.command(t, &held, &m.inputs).unwrap();
                let ch = plant.command(t + h / 2.0, &held, &m.inputs).unwrap();
                let c1 = plant.command(t + h, &held, &m.inputs).unwrap();
                let k1 = plant.rhs(&y, &c0, &m.inputs, &k);
                let k2 = plant.rhs(&(y + k1 * (h / 2.0)), &ch, &m.inputs, &k);
                let k3 = plant.rhs(&(y + k2 * (h / 2.0)), &ch, &m.inputs, &k);
                let k4 = plant.rhs(&(y + k3 * h), &c1, &m.inputs, &k);
                y += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
                if !y.iter().all(|v| v.is_finite()) || y.amax() > 1e9 {
                    ok = false;
                    break 'outer;
                }
            }
            if (s + 1) % 10 == 0 {
                let c = plant
                    .command((s + 1) as f64 * 0.01, &held, &m.inputs)
                    .unwrap();
                let o = plant.outputs(&y, &c, &m.inputs);
                dev = dev.max(((o.tcp - o.tcp_ref).amax() - reference[s / 10]).abs());
            }
        }
        let wall = t0.elapsed().as_secs_f64() * 1e3;
        if ok {
            println!(
                "{:<8} {:>10.2} {:>12.1} {:>16.4}",
                "RK4",
                h * 1e3,
                wall,
                dev * 1e6
            );
        } else {
            println!(
                "{:<8} {:>10.2} {:>12.1} {:>16}",
                "RK4",
                h * 1e3,
                wall,
                "unstable"
            );
        }
        sim.y = y;
    }
    for ms in [5e-3f64, 2e-3] {
        let mut c = m.clone();
        c.config.max_step = ms;
        let t0 = Instant::now();
        let mut sim = Simulator::new(&c.config, &c.inputs, 0.0).unwrap();
        let mut dev: f64 = 0.0;
        for s in 0..4000 {
            sim.step(s as f64 * 0.01, 0.01, &c.inputs).unwrap();
            if (s + 1) % 10 == 0 {
                dev = dev.max(((sim.out.tcp - sim.out.tcp_ref).amax() - reference[s / 10]).abs());
            }
        }
        println!(
            "{:<8} {:>10.2} {:>12.1} {:>16.4}",
            "ROS2",
            ms * 1e3,
            t0.elapsed().as_secs_f64() * 1e3,
            dev * 1e6
        );
    }
}
