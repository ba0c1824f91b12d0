//! What the step controller does over a run: accepted and rejected steps per second of
//! simulated time, in 2 s windows, and the step sizes, for the paper line and the
//! 200 N step at communication steps 0.01 and 0.1 s (default tolerance).
//! `cargo run --release -p leachate-robot --example step_profile`
use leachate_robot::scenarios;

fn main() {
    for name in ["paper_line", "force_step"] {
        let sc = scenarios::by_name(name).unwrap();
        for comm in [0.01f64, 0.1] {
            let per_window = (2.0 / comm).round() as usize;
            let (mut acc, mut rej, mut hmin, mut hmax) = (0u64, 0u64, f64::INFINITY, 0.0f64);
            println!("{name}, communication step {comm} s");
            println!(
                "{:>10} {:>12} {:>12} {:>12} {:>12}",
                "window s", "steps/s", "rejected/s", "min step ms", "max step ms"
            );
            sc.simulate(
                comm,
                |_| {},
                |k, sim| {
                    acc += sim.last.accepted;
                    rej += sim.last.rejected;
                    if sim.last.accepted > 0 {
                        hmin = hmin.min(sim.last.h_min);
                    }
                    hmax = hmax.max(sim.last.h_max);
                    if (k + 1) % per_window == 0 {
                        let t0 = (k + 1 - per_window) as f64 * comm;
                        println!(
                            "{:>4.0}–{:<5.0} {:>12.1} {:>12.1} {:>12.3} {:>12.3}",
                            t0,
                            t0 + 2.0,
                            acc as f64 / 2.0,
                            rej as f64 / 2.0,
                            if hmin.is_finite() { hmin * 1e3 } else { 0.0 },
                            hmax * 1e3
                        );
                        (acc, rej, hmin, hmax) = (0, 0, f64::INFINITY, 0.0);
                    }
                },
            )
            .unwrap();
        }
    }
}
