//! Whether the realistic preset's answer converges as the tolerance shrinks: the TCP of a
//! default run (communication step `COMM`, default 0.01 s; default tolerance), of a tight run
//! (communication step 1 ms, tolerance 1e-9, `solver.max_step` 1e-4 s) and of a tighter one
//! (1e-10, 5e-5 s), compared every 10 ms over the first `SECONDS` (default 12) s: the largest
//! distance default–tight and tight–tighter. Scenarios: the paper line and a 300 N step on
//! `F_tool.x` at 6 s (`SCENARIO=line|step300|step2000|supply`); `SAMPLE=T` samples the servos
//! every T s; `HOLD=1` holds the start pose instead of running the line; `TIGHTER_TOL`, `TIGHTER_STEP` replace the tighter run's tolerance and step limit
//! (the same as the tight run's but for a rounding, the sensitivity of the answer itself).
//! `cargo run --release -p leachate-robot --example realistic_convergence`
use leachate_robot::scenarios::{self, Scenario, Value};
use manipulator::Vec3;

fn env(name: &str, default: f64) -> f64 {
    std::env::var(name).map_or(default, |v| v.parse().unwrap())
}

fn run(sc: &Scenario, comm: f64, tight: Option<(f64, f64)>) -> (Vec<Vec3>, u64, u64, f64) {
    let every = (0.01 / comm).round() as usize;
    let mut tcp = vec![];
    let t = std::time::Instant::now();
    let sim = sc
        .simulate(
            comm,
            |m| {
                Scenario::set(m, "preset", Value::Integer(1)).unwrap();
                if std::env::var("HOLD").is_ok() {
                    // the start pose held (trajectory 0) instead of the line
                    Scenario::set(m, "trajectory", Value::Integer(0)).unwrap();
                }
                if let Ok(ts) = std::env::var("SAMPLE") {
                    for j in 1..=5 {
                        let n = format!("servo[{j}].sample_period");
                        Scenario::set(m, &n, Value::Real(ts.parse().unwrap())).unwrap();
                    }
                }
                if let Some((tol, h)) = tight {
                    m.config.tolerance = tol;
                    m.config.max_step = h;
                }
            },
            |k, sim| {
                if (k + 1) % every == 0 {
                    tcp.push(sim.out.tcp);
                }
            },
        )
        .unwrap();
    (tcp, sim.steps, sim.mode_changes, t.elapsed().as_secs_f64())
}

fn main() {
    let seconds = env("SECONDS", 12.0);
    let comm = env("COMM", 0.01);
    let which = std::env::var("SCENARIO").unwrap_or_else(|_| "line".into());
    let events = match which.as_str() {
        "line" => vec![],
        "step300" => vec![(env("AT", 6.0), "F_tool.x", 300.0)],
        "step2000" => vec![(env("AT", 6.0), "F_tool.x", 2000.0)],
        "supply" => vec![(env("AT", 6.0), "p_supply", 0.0)],
        w => panic!("unknown scenario {w}"),
    };
    let mut sc = scenarios::by_name("paper_line").unwrap();
    sc.duration = seconds;
    sc.events = events;
    let runs = [
        ("default", run(&sc, comm, None)),
        ("tight", run(&sc, 1e-3, Some((1e-9, 1e-4)))),
        (
            "tighter",
            run(
                &sc,
                1e-3,
                Some((env("TIGHTER_TOL", 1e-10), env("TIGHTER_STEP", 5e-5))),
            ),
        ),
    ];
    for (name, (_, steps, changes, secs)) in &runs {
        println!("{name:8} {steps:8} steps {changes:6} mode changes {secs:8.2} s");
    }
    let gap = |a: &[Vec3], b: &[Vec3]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).norm())
            .fold(0.0f64, f64::max)
    };
    if std::env::var("TRACE").is_ok() {
        for (i, ((a, b), c)) in runs[0]
            .1
             .0
            .iter()
            .zip(&runs[1].1 .0)
            .zip(&runs[2].1 .0)
            .enumerate()
        {
            if i % 10 == 9 {
                println!(
                    "{:5.2} {:10.4} {:10.4}",
                    (i + 1) as f64 * 0.01,
                    (a - b).norm() * 1e6,
                    (b - c).norm() * 1e6
                );
            }
        }
    }
    for (a, b, label) in [(0, 1, "default–tight"), (1, 2, "tight–tighter")] {
        let (x, y) = (&runs[a].1 .0, &runs[b].1 .0);
        for bound in [1e-7, 1e-6, 1e-5] {
            if let Some(i) = x.iter().zip(y).position(|(p, q)| (p - q).norm() > bound) {
                println!(
                    "{label}: first above {:.1} µm at {:.2} s",
                    bound * 1e6,
                    (i + 1) as f64 * 0.01
                );
            }
        }
    }
    println!(
        "{which}, {seconds} s, communication step {comm} s: default–tight {:.3} µm, tight–tighter {:.3} µm",
        gap(&runs[0].1 .0, &runs[1].1 .0) * 1e6,
        gap(&runs[1].1 .0, &runs[2].1 .0) * 1e6
    );
}
