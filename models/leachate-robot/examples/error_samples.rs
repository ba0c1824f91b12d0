//! tcp_error_max at several communication steps, with and without error samples,
//! against the maximum of the stored RK4 reference's |tcp_error| (10 ms grid), and the
//! compute time (median of 5 runs).
//! `cargo run --release -p leachate-robot --example error_samples`
use leachate_robot::scenarios::{self, Reference};

fn main() {
    println!(
        "{:<18} {:>8} {:>8} {:>28} {:>10}",
        "scenario", "comm s", "period", "tcp_error_max - ref max, um", "ms"
    );
    for name in [
        "paper_line",
        "force_step",
        "supply_drop",
        "kv50_j3",
        "temperature_step",
    ] {
        let sc = scenarios::by_name(name).unwrap();
        let r = Reference::read(name).unwrap();
        let mut rmax = [0.0f64; 3];
        for row in &r.rows {
            for i in 0..3 {
                rmax[i] = rmax[i].max(row[i].abs());
            }
        }
        let comms: &[f64] = if name == "paper_line" {
            &[0.01, 0.1, 1.0, 2.0, 40.0]
        } else {
            &[0.01, 0.1, 1.0, 2.0]
        };
        for &comm in comms {
            for period in [0.01, 0.0] {
                let mut times = vec![];
                let mut sim = None;
                for _ in 0..5 {
                    let t = std::time::Instant::now();
                    sim = Some(
                        sc.simulate(comm, |m| m.config.error_sample_period = period, |_, _| {})
                            .unwrap(),
                    );
                    times.push(t.elapsed().as_secs_f64() * 1e3);
                }
                times.sort_by(f64::total_cmp);
                let (sim, ms) = (sim.unwrap(), times[2]);
                let d: Vec<String> = (0..3)
                    .map(|i| format!("{:+9.3}", (sim.max_error[i] - rmax[i]) * 1e6))
                    .collect();
                println!(
                    "{name:<18} {comm:>8} {period:>8} {:>28} {ms:>10.1}",
                    d.join(" ")
                );
            }
        }
    }
}
