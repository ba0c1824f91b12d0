//! What the step limit's eigen-analysis costs: the robot's Jacobian (the paper line,
//! hydraulics on) at several instants, analysed by nalgebra's Schur decomposition and by the
//! pieced Hessenberg QR of `sim::eigen`, whole and piece by piece. Median of repeats.
//!
//! `cargo run --release -p leachate-robot --example eigen_cost`
use fmu_src::FmuModel;
use leachate_robot::plant::EN;
use leachate_robot::sim::eigen::Eigen;
use leachate_robot::{LeachateRobot, Simulator};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let m = LeachateRobot::new();
    let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).expect("initialisation");
    for t_stop in [0.0, 0.6, 5.3, 20.0] {
        while sim.time < t_stop - 1e-9 {
            let t = sim.time;
            sim.step(t, 0.01, &m.inputs)
                .map_err(|e| format!("{e:?}"))
                .expect("step");
        }
        let k = sim.plant.stiffness(m.inputs.temperature);
        let cmd = sim
            .plant
            .command(sim.time, &sim.held, &m.inputs)
            .expect("command");
        let jac = sim.plant.jacobian(&sim.y, &cmd, &m.inputs, &k, &sim.modes);
        let dynamic = jac.fixed_view::<EN, EN>(0, 0).into_owned();
        let reps = 200;
        let mut schur = Vec::new();
        let mut whole = Vec::new();
        let mut worst_piece = Vec::new();
        let mut pieces = 0;
        for _ in 0..reps {
            let t0 = Instant::now();
            let s = nalgebra::Schur::try_new(dynamic, f64::EPSILON, 1000).expect("schur");
            std::hint::black_box(s.complex_eigenvalues());
            schur.push(t0.elapsed().as_secs_f64());
            let t0 = Instant::now();
            let mut e = Eigen::<EN>::new(|i, j| dynamic[(i, j)]);
            e.finish();
            std::hint::black_box(e.eigenvalues().map(|v| v.count()));
            whole.push(t0.elapsed().as_secs_f64());
            let mut e = Eigen::<EN>::new(|i, j| dynamic[(i, j)]);
            let mut w = 0.0f64;
            loop {
                let t0 = Instant::now();
                let done = e.advance(1);
                w = w.max(t0.elapsed().as_secs_f64());
                if done {
                    break;
                }
            }
            pieces = e.pieces;
            worst_piece.push(w);
        }
        println!(
            "t = {:5.2} s: Schur {:6.1} µs, pieced QR whole {:6.1} µs in {pieces} pieces, slowest piece {:5.1} µs (medians of {reps})",
            sim.time,
            median(schur) * 1e6,
            median(whole) * 1e6,
            median(worst_piece) * 1e6
        );
    }
}
