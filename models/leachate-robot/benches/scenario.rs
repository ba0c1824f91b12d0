//! The paper's 40 s scenario (hydraulics on, full compensator, 0.01 s communication
//! steps) natively, every accuracy scenario at 0.01 s, and the parts of a step:
//! right-hand side, Jacobian, factorisation, command.
use criterion::{criterion_group, criterion_main, Criterion};
use fmu_src::FmuModel;
use leachate_robot::scenarios::{self, Scenario};
use leachate_robot::solver::Factored;
use leachate_robot::{LeachateRobot, Simulator};
use std::hint::black_box;
use std::time::Duration;

fn run(sc: &Scenario, h: f64) -> f64 {
    sc.simulate(h, |_| {}, |_, _| {}).unwrap().max_error.z
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("scenario");
    g.sample_size(10).measurement_time(Duration::from_secs(6));
    for sc in scenarios::all() {
        g.bench_function(
            format!("{} ({} s), 0.01 s steps", sc.name, sc.duration),
            |b| b.iter(|| run(black_box(&sc), 0.01)),
        );
    }
    g.finish();

    let m = LeachateRobot::new();
    let sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
    let k = sim.plant.stiffness(m.inputs.temperature);
    c.bench_function("plant rhs (40 states)", |b| {
        b.iter(|| {
            sim.plant
                .rhs(black_box(&sim.y), &sim.cmd, &m.inputs, &k, &sim.modes)
        })
    });
    c.bench_function("plant jacobian", |b| {
        b.iter(|| {
            sim.plant
                .jacobian(black_box(&sim.y), &sim.cmd, &m.inputs, &k, &sim.modes)
        })
    });
    let a = sim
        .plant
        .jacobian(&sim.y, &sim.cmd, &m.inputs, &k, &sim.modes);
    c.bench_function("LU of W (40x40, block)", |b| {
        b.iter(|| Factored::new(black_box(&a), 4e-3))
    });
    let w = Factored::new(&a, 4e-3).unwrap();
    c.bench_function("solve with W", |b| b.iter(|| w.solve(black_box(&sim.y))));
    c.bench_function("command (IK + compensator, with rate)", |b| {
        b.iter(|| {
            sim.plant
                .command(black_box(12.3), &sim.held, &m.inputs)
                .unwrap()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
