//! What the motors' stick/slip modes do over the realistic paper line (hydraulics,
//! compensation 2, ideal encoders unless `ENCODER=1`): per 2 s window the integration
//! steps, the friction mode changes and the modes at the window's end
//! (S stuck, + forward, − backward, r regularised), at communication step 0.01 s.
//! `cargo run --release -p leachate-robot --example friction_modes`
use hydraulics::Friction;
use leachate_robot::scenarios::{self, Scenario, Value};

fn main() {
    let sc = scenarios::by_name("paper_line").unwrap();
    let encoder = std::env::var("ENCODER").is_ok_and(|v| v == "1");
    let comm = 0.01f64;
    let window: f64 = std::env::var("WINDOW").map_or(2.0, |w| w.parse().unwrap());
    let per_window = (window / comm).round() as usize;
    let (mut steps, mut changes) = (0u64, 0u64);
    let t = std::time::Instant::now();
    println!("{:>10} {:>8} {:>8}  modes", "window s", "steps", "changes");
    let sim = sc
        .simulate(
            comm,
            |m| {
                Scenario::set(m, "preset", Value::Integer(1)).unwrap();
                if let Ok(b) = std::env::var("BELIEF") {
                    for j in 1..=5 {
                        let n = format!("servo[{j}].deadband_belief");
                        Scenario::set(m, &n, Value::Real(b.parse().unwrap())).unwrap();
                    }
                }
                if let Ok(ts) = std::env::var("SAMPLE") {
                    for j in 1..=5 {
                        let n = format!("servo[{j}].sample_period");
                        Scenario::set(m, &n, Value::Real(ts.parse().unwrap())).unwrap();
                    }
                }
                if std::env::var("NOFRICTION").is_ok() {
                    for j in 1..=5 {
                        for n in ["tau_coulomb", "tau_stiction", "seal_friction"] {
                            let n = format!("actuator[{j}].{n}");
                            Scenario::set(m, &n, Value::Real(0.0)).unwrap();
                        }
                    }
                }
                if !encoder {
                    for j in 1..=5 {
                        let n = format!("servo[{j}].encoder_resolution");
                        Scenario::set(m, &n, Value::Real(0.0)).unwrap();
                    }
                }
            },
            |k, sim| {
                if (k + 1) % per_window == 0 {
                    let t0 = (k + 1 - per_window) as f64 * comm;
                    let modes: String = sim
                        .modes
                        .friction
                        .iter()
                        .map(|m| match m {
                            Friction::Stick => 'S',
                            Friction::Forward => '+',
                            Friction::Backward => '-',
                            Friction::Regularised => 'r',
                        })
                        .collect();
                    println!(
                        "{:>5.2}–{:<6.2} {:>8} {:>8}  {modes}",
                        t0,
                        t0 + window,
                        sim.steps - steps,
                        sim.mode_changes - changes
                    );
                    (steps, changes) = (sim.steps, sim.mode_changes);
                }
            },
        )
        .unwrap();
    println!(
        "{} steps, {} mode changes, {:.3} s",
        sim.steps,
        sim.mode_changes,
        t.elapsed().as_secs_f64()
    );
}
