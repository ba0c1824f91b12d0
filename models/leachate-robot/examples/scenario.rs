//! The paper's 40 s run natively (no FMI), for each compensator with ideal actuators
//! and with hydraulics: max |e| per axis and compute time.
//! `cargo run --release -p leachate-robot --example scenario [comm_step] [tolerance]`
use fmu_src::FmuModel;
use leachate_robot::{LeachateRobot, Simulator};
use std::time::Instant;

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let h = args.first().copied().unwrap_or(0.01);
    let tol = args.get(1).copied();
    println!(
        "comm step {h} s, relative tolerance {:e}",
        tol.unwrap_or(leachate_robot::config::DEFAULT_TOLERANCE)
    );
    println!(
        "{:<12} {:<6} {:>9} {:>9} {:>9} {:>9} {:>10}",
        "actuators", "comp", "X mm", "Y mm", "Z mm", "ms", "steps"
    );
    for hydraulics in [false, true] {
        for comp in [0, 1, 2] {
            let mut m = LeachateRobot::new();
            m.config.hydraulics = hydraulics;
            m.config.compensation = comp;
            if let Some(t) = tol {
                m.config.tolerance = t;
            }
            let t0 = Instant::now();
            let mut sim = match Simulator::new(&m.config, &m.inputs, 0.0) {
                Ok(s) => s,
                Err(e) => {
                    println!("init failed: {e}");
                    continue;
                }
            };
            let n = (40.0 / h).round() as usize;
            for k in 0..n {
                if let Err(e) = sim.step(k as f64 * h, h, &m.inputs) {
                    println!("step {k}: {e}");
                    break;
                }
            }
            let dt = t0.elapsed().as_secs_f64() * 1e3;
            let e = sim.max_error * 1e3;
            println!(
                "{:<12} {:<6} {:9.4} {:9.4} {:9.4} {:9.1} {:>10}",
                if hydraulics { "hydraulic" } else { "ideal" },
                comp,
                e[0],
                e[1],
                e[2],
                dt,
                sim.steps
            );
        }
    }
}
