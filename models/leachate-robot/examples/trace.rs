//! Prints tcp_error over time for one configuration (debugging aid and example).
//! `cargo run --release -p leachate-robot --example trace <hydraulics 0|1> <comp> [every_s]`
use fmu_src::FmuModel;
use leachate_robot::{LeachateRobot, Simulator};

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let mut m = LeachateRobot::new();
    m.config.hydraulics = a.first().map(|s| s == "1").unwrap_or(true);
    m.config.compensation = a.get(1).and_then(|s| s.parse().ok()).unwrap_or(2);
    let every: f64 = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let h = 0.01;
    let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).expect("init");
    let n = (40.0 / h) as usize;
    let stride = (every / h).round() as usize;
    for k in 0..=n {
        if k % stride == 0 {
            let e = (sim.out.tcp - sim.out.tcp_ref) * 1e6;
            let d = (sim.out.theta - sim.cmd.theta_cmd) * 1e6;
            println!(
                "t {:6.2}  e [{:8.2} {:8.2} {:8.2}] um  servo err [{:7.2} {:7.2} {:7.2} {:7.2} {:7.2}] urad  pL2 {:.3} MPa",
                sim.time, e.x, e.y, e.z, d[0], d[1], d[2], d[3], d[4], sim.out.p_load[1] / 1e6
            );
        }
        if k < n {
            sim.step(k as f64 * h, h, &m.inputs).unwrap();
        }
    }
}
