//! What an input moving at every communication point does to the integration, natively
//! (no FMI host): the paper line (hydraulics on, compensation 2) at 0.01 s steps with
//! `p_supply`, `F_tool.x` or `temperature` held, or moved every step by a seeded random
//! walk; internal steps, rejected steps, full restarts and the median wall time of 5.
//! `cargo run --release -p leachate-robot --example moving_inputs`
use fmu_src::FmuModel;
use leachate_robot::{LeachateRobot, Simulator};
use std::time::Instant;

/// A seeded uniform generator on [-1, 1) (xorshift64*).
struct Walk(u64);
impl Walk {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let r = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
        r as f64 / (1u64 << 52) as f64 - 1.0
    }
}

fn main() {
    let cases: [(&str, f64); 7] = [
        ("held", 0.0),
        ("p_supply ± 2 kPa", 2e3),
        ("p_supply ± 2 Pa", 2.0),
        ("F_tool.x ± 1 N", 1.0),
        ("temperature ± 0.01 K", 0.01),
        ("F_tool.x 300 N at 6 s", 300.0),
        ("p_supply 15 MPa at 10 s", 15e6),
    ];
    let comm = 0.01;
    let n = (40.0 / comm) as usize;
    // an argument picks one case by its index (for profiling)
    let only: Option<usize> = std::env::args().nth(1).and_then(|a| a.parse().ok());
    for (i, (name, amp)) in cases.iter().enumerate() {
        if only.is_some_and(|o| o != i) {
            continue;
        }
        let mut times = vec![];
        let mut last = (0, 0, 0, 0);
        let mut tcp = Default::default();
        for _ in 0..5 {
            let m = LeachateRobot::new();
            let mut inp = m.inputs;
            let mut sim = Simulator::new(&m.config, &inp, 0.0).unwrap();
            let mut g = Walk(7);
            let base = inp;
            let t0 = Instant::now();
            for k in 0..n {
                let d = amp * g.next();
                match i {
                    1 | 2 => inp.p_supply = base.p_supply + d,
                    3 => inp.force.x = base.force.x + d,
                    4 => inp.temperature = base.temperature + d,
                    5 if k == 600 => inp.force.x = *amp,
                    6 if k == 1000 => inp.p_supply = *amp,
                    _ => {}
                }
                sim.step(k as f64 * comm, comm, &inp).unwrap();
            }
            times.push(t0.elapsed().as_secs_f64());
            last = (sim.steps, sim.rejected, sim.full_restarts, sim.absorbed);
            tcp = sim.out.tcp;
        }
        times.sort_by(f64::total_cmp);
        println!(
            "{name:>24}: median {:.4} s of 5, {} steps, {} rejected, {} full restarts, {} absorbed, tcp {:.6?} m",
            times[2], last.0, last.1, last.2, last.3, tcp.as_slice()
        );
    }
}
