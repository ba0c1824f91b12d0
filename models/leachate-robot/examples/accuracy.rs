//! The accuracy table: max |tcp − tcp_reference| per scenario and communication step,
//! natively (the FMU's own stepping without the C ABI), against the stored RK4
//! references of `tests/reference/` (made by the `reference` example). Also prints the
//! compute time and the integrator's work.
//!
//! `cargo run --release -p leachate-robot --example accuracy [tolerance] [scenario ...]`
//! (environment: `METHOD=1` for ROS2, `MAX_STEP=s` for a step limit, `COMM=a,b` for the
//! communication steps, `ATOL_SCALE=f` to scale every absolute tolerance)
use leachate_robot::scenarios::{self, Reference, Scenario};
use std::time::Instant;

/// Runs a scenario at communication step `comm`; returns (max deviation from the
/// reference at the common 10 ms points, compute s, steps, rejected).
fn run(sc: &Scenario, comm: f64, tol: Option<f64>, reference: &[[f64; 3]]) -> (f64, f64, u64, u64) {
    let every = ((0.01 / comm).round() as usize).max(1);
    let stride = ((comm / 0.01).round() as usize).max(1);
    let mut dev: f64 = 0.0;
    let t0 = Instant::now();
    let edit = |m: &mut leachate_robot::LeachateRobot| {
        if let Some(t) = tol {
            m.config.tolerance = t;
        }
        if let Some(h) = std::env::var("MAX_STEP").ok().and_then(|v| v.parse().ok()) {
            m.config.max_step = h;
        }
        if let Some(f) = std::env::var("ATOL_SCALE")
            .ok()
            .and_then(|v| v.parse::<f64>().ok())
        {
            m.config.atol_angle *= f;
            m.config.atol_rate *= f;
            m.config.atol_pressure *= f;
            m.config.atol_spool *= f;
        }
        if let Some(k) = std::env::var("METHOD").ok().and_then(|v| v.parse().ok()) {
            m.config.method = k;
        }
    };
    let sim = sc
        .simulate(comm, edit, |k, sim| {
            if (k + 1) % every == 0 {
                let r = reference[(k + 1) / every * stride];
                let e = sim.out.tcp - sim.out.tcp_ref;
                for a in 0..3 {
                    dev = dev.max((e[a] - r[a]).abs());
                }
            }
        })
        .unwrap();
    (dev, t0.elapsed().as_secs_f64(), sim.steps, sim.rejected)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let tol = args.first().and_then(|a| a.parse::<f64>().ok());
    let names: Vec<&String> = args.iter().filter(|a| a.parse::<f64>().is_err()).collect();
    println!(
        "relative tolerance {:e}",
        tol.unwrap_or(leachate_robot::config::DEFAULT_TOLERANCE)
    );
    println!(
        "{:<18} {:>9} {:>12} {:>10} {:>9} {:>9}",
        "scenario", "comm s", "max dev um", "wall ms", "steps", "rejected"
    );
    for sc in scenarios::all() {
        if !names.is_empty() && !names.iter().any(|n| *n == sc.name) {
            continue;
        }
        let reference = Reference::read(sc.name).unwrap().rows;
        let comms: Vec<f64> = match std::env::var("COMM") {
            Ok(v) => v.split(',').filter_map(|x| x.parse().ok()).collect(),
            Err(_) => vec![1e-4, 1e-3, 1e-2, 1e-1],
        };
        for &comm in &comms {
            let (dev, wall, steps, rej) = run(&sc, comm, tol, &reference);
            println!(
                "{:<18} {:>9} {:>12.4} {:>10.1} {:>9} {:>9}",
                sc.name,
                comm,
                dev * 1e6,
                wall * 1e3,
                steps,
                rej
            );
        }
    }
}
