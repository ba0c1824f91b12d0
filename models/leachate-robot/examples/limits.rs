//! The actuators' physical limits, natively: a 2000 N tool force and a supply failure.
//! Prints the extreme chamber pressures, the joint angles reached and the solver's work.
//!
//! `cargo run --release -p leachate-robot --example limits`
use leachate_robot::plant::{act, slot};
use leachate_robot::scenarios::Scenario;
use std::time::Instant;

fn run(name: &'static str, events: Vec<(f64, &'static str, f64)>, duration: f64) {
    let sc = Scenario {
        name,
        description: "",
        duration,
        start: vec![],
        events,
    };
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut steps = 0u64;
    let t0 = Instant::now();
    let r = sc.simulate(
        0.01,
        |_| {},
        |_, sim| {
            steps += sim.last.accepted;
            for j in 0..5 {
                for k in [slot::P_A, slot::P_B] {
                    let p = sim.y[act(j) + k];
                    lo = lo.min(p);
                    hi = hi.max(p);
                }
            }
        },
    );
    let wall = t0.elapsed();
    match r {
        Ok(sim) => {
            let q: Vec<String> = (0..5)
                .map(|i| format!("{:.2}", sim.y[i].to_degrees()))
                .collect();
            let pl: Vec<String> = sim
                .out
                .p_load
                .iter()
                .map(|p| format!("{:.2}", p / 1e6))
                .collect();
            println!(
                "{name:<16} chambers {:.3} … {:.3} MPa; at the end q = [{}]°, p_L = [{}] MPa, max |e| {:.3} mm; {steps} steps, {:.0} ms",
                lo / 1e6,
                hi / 1e6,
                q.join(", "),
                pl.join(", "),
                sim.max_error.amax() * 1e3,
                wall.as_secs_f64() * 1e3
            );
        }
        Err(e) => println!("{name:<16} failed: {e}"),
    }
}

fn main() {
    run("paper line", vec![], 40.0);
    run("2000 N on X", vec![(10.0, "F_tool.x", 2000.0)], 20.0);
    run("supply 1 MPa", vec![(10.0, "p_supply", 1e6)], 20.0);
    run("supply 0 MPa", vec![(10.0, "p_supply", 0.0)], 20.0);
}
