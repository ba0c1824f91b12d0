//! Solver accuracy: max |tcp_error − reference| over the paper run, sampled every 0.1 s,
//! for communication steps 1e-4…1e-1 s and several internal step limits. The reference
//! uses 1e-4 s communication steps and 2.5e-5 s internal steps.
//! `cargo run --release -p leachate-robot --example convergence [hydraulics 0|1]`
use fmu_src::FmuModel;
use leachate_robot::{LeachateRobot, Simulator};
use manipulator::Vec3;
use std::time::Instant;

fn run(m: &LeachateRobot, comm: f64) -> (Vec<Vec3>, f64) {
    let t0 = Instant::now();
    let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
    let n = (40.0 / comm).round() as usize;
    let every = (0.1 / comm).round() as usize;
    let mut out = vec![sim.out.tcp - sim.out.tcp_ref];
    for k in 0..n {
        sim.step(k as f64 * comm, comm, &m.inputs).unwrap();
        if (k + 1) % every == 0 {
            out.push(sim.out.tcp - sim.out.tcp_ref);
        }
    }
    (out, t0.elapsed().as_secs_f64())
}

fn main() {
    let hyd = std::env::args().nth(1).map(|s| s == "1").unwrap_or(true);
    let mut m = LeachateRobot::new();
    m.config.hydraulics = hyd;
    let mut r = m.clone();
    r.config.max_step = 2.5e-5;
    let (reference, t) = run(&r, 1e-4);
    println!("hydraulics {hyd}: reference in {t:.1} s");
    println!(
        "{:>10} {:>10} {:>14} {:>10}",
        "comm s", "max_step", "max dev um", "wall ms"
    );
    for max_step in [1e-2, 5e-3, 4e-3, 2e-3] {
        for comm in [1e-4, 1e-3, 1e-2, 1e-1] {
            let mut c = m.clone();
            c.config.max_step = max_step;
            let (e, t) = run(&c, comm);
            let dev = e
                .iter()
                .zip(&reference)
                .map(|(a, b)| (a - b).amax())
                .fold(0.0, f64::max);
            println!(
                "{comm:>10} {max_step:>10} {:>14.4} {:>10.1}",
                dev * 1e6,
                t * 1e3
            );
        }
    }
}
