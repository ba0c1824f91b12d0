//! The energy books of a few runs, natively: what the sources put in, where it went, what is
//! stored, and how far the balance is from zero.
//!
//! `cargo run --release -p leachate-robot --example energy` (`TOL=1e-7`: another relative
//! tolerance; `ENERGY_SCALE=10`: another `solver.energy_scale`, J)
use leachate_robot::plant::energy as e;
use leachate_robot::scenarios::{Scenario, Value};
use std::time::Instant;

fn run(
    name: &'static str,
    start: Vec<(&'static str, Value)>,
    events: Vec<(f64, &'static str, f64)>,
    duration: f64,
) {
    let sc = Scenario {
        name,
        description: "",
        duration,
        start,
        events,
    };
    let mut worst_loss_drop: f64 = 0.0;
    let mut prev = [0.0f64; e::N];
    let t0 = Instant::now();
    let sim = sc
        .simulate(
            0.01,
            |m| {
                if let Some(t) = std::env::var("TOL").ok().and_then(|v| v.parse().ok()) {
                    m.config.tolerance = t;
                }
                if let Some(a) = std::env::var("ENERGY_SCALE")
                    .ok()
                    .and_then(|v| v.parse().ok())
                {
                    m.config.energy_scale = a;
                }
            },
            |_, s| {
                let b = s.energy();
                for &i in e::LOSSES.iter() {
                    worst_loss_drop = worst_loss_drop.max(prev[i] - b.integrals[i]);
                }
                prev = b.integrals;
            },
        )
        .expect("runs");
    let wall = t0.elapsed().as_secs_f64() * 1e3;
    let b = sim.energy();
    let names = [
        "supplied",
        "external",
        "throttling",
        "leakage",
        "relief",
        "makeup",
        "reducer",
        "motor visc",
        "joint damp",
        "end stops",
        "friction",
    ];
    println!("{name} ({duration} s, {wall:.0} ms)");
    for (i, n) in names.iter().enumerate() {
        println!("  {n:<11} {:>14.6} J", b.integrals[i]);
    }
    println!(
        "  stored: kinetic {:.6}, potential {:.6}, elastic {:.6}, oil {:.6} J (Δ from start {:.6} J); input steps {:.6} J",
        b.stored.kinetic,
        b.stored.potential,
        b.stored.elastic,
        b.stored.oil,
        b.stored.total() - sim.stored0,
        b.input_work
    );
    println!(
        "  balance {:+.3e} J = {:+.2e} of the supplied energy; largest drop of a loss integral {:.1e} J",
        b.balance,
        b.balance / b.integrals[e::SUPPLIED].abs().max(1e-300),
        worst_loss_drop
    );
}

fn main() {
    run("paper line", vec![], vec![], 40.0);
    run(
        "paper line, ideal actuators",
        vec![("hydraulics", Value::Boolean(false))],
        vec![],
        40.0,
    );
    run(
        "2000 N on X",
        vec![],
        vec![(10.0, "F_tool.x", 2000.0)],
        20.0,
    );
    run(
        "supply failure",
        vec![],
        vec![(10.0, "p_supply", 0.0)],
        60.0,
    );
    let realistic = || vec![("preset", Value::Integer(1))];
    run("paper line, realistic preset", realistic(), vec![], 40.0);
    run(
        "2000 N on X, realistic preset",
        realistic(),
        vec![(10.0, "F_tool.x", 2000.0)],
        20.0,
    );
    run(
        "supply failure, realistic preset",
        realistic(),
        vec![(10.0, "p_supply", 0.0)],
        60.0,
    );
    run(
        "temperature step",
        vec![],
        vec![(10.0, "temperature", 333.0)],
        15.0,
    );
}
