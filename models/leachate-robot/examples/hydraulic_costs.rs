//! What valve deadband, leakage and the servo design cost at the tool, per compensator:
//! max |tcp_error| per axis along the paper line (hydraulics on, 0.01 s steps).
//! `cargo run --release -p leachate-robot --example hydraulic_costs`
use fmu_src::FmuModel;
use leachate_robot::{LeachateRobot, Simulator};

fn run(m: &LeachateRobot) -> [f64; 3] {
    let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
    for k in 0..4000 {
        sim.step(k as f64 * 0.01, 0.01, &m.inputs).unwrap();
    }
    [
        sim.max_error.x * 1e3,
        sim.max_error.y * 1e3,
        sim.max_error.z * 1e3,
    ]
}

fn main() {
    type Variant = (&'static str, fn(&mut LeachateRobot));
    let variants: [Variant; 6] = [
        ("ideal actuators (paper)", |m| m.config.hydraulics = false),
        ("hydraulics: PI + deadband compensation (default)", |_| {}),
        ("  no deadband compensation", |m| {
            m.config
                .servos
                .iter_mut()
                .for_each(|s| s.deadband_compensation = false)
        }),
        ("  zero-deadband valve, no compensation", |m| {
            m.config
                .servos
                .iter_mut()
                .for_each(|s| s.deadband_compensation = false);
            m.config.actuators.iter_mut().for_each(|a| a.deadband = 0.0);
        }),
        ("  no leakage", |m| {
            m.config.actuators.iter_mut().for_each(|a| a.leakage = 0.0)
        }),
        (
            "  P-only servo (no integrator, no deadband compensation)",
            |m| {
                m.config.servos.iter_mut().for_each(|s| {
                    s.integral_time = 0.0;
                    s.deadband_compensation = false;
                })
            },
        ),
    ];
    println!(
        "{:<58} {:>5} {:>9} {:>9} {:>9}",
        "configuration", "comp", "X mm", "Y mm", "Z mm"
    );
    for (name, f) in variants {
        for comp in [0, 1, 2] {
            let mut m = LeachateRobot::new();
            m.config.compensation = comp;
            f(&mut m);
            let e = run(&m);
            println!(
                "{name:<58} {comp:>5} {:9.4} {:9.4} {:9.4}",
                e[0], e[1], e[2]
            );
        }
    }
}
