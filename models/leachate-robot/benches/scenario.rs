//! The paper's 40 s scenario (hydraulics on, full compensator, 0.01 s communication
//! steps) natively, and its parts: right-hand side, Jacobian, factorisation, command.
use criterion::{criterion_group, criterion_main, Criterion};
use fmu_src::FmuModel;
use leachate_robot::solver::Factored;
use leachate_robot::{LeachateRobot, Simulator};
use std::hint::black_box;
use std::time::Duration;

fn run(m: &LeachateRobot, h: f64) -> f64 {
    let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
    let n = (40.0 / h).round() as usize;
    for k in 0..n {
        sim.step(k as f64 * h, h, &m.inputs).unwrap();
    }
    sim.max_error.z
}

fn bench(c: &mut Criterion) {
    let m = LeachateRobot::new();
    let mut g = c.benchmark_group("scenario");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    g.bench_function("40 s paper run, hydraulics, comp 2, 0.01 s steps", |b| {
        b.iter(|| run(black_box(&m), 0.01))
    });
    let mut ideal = LeachateRobot::new();
    ideal.config.hydraulics = false;
    g.bench_function(
        "40 s paper run, ideal actuators, comp 2, 0.01 s steps",
        |b| b.iter(|| run(black_box(&ideal), 0.01)),
    );
    g.finish();

    let sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
    let k = sim.plant.stiffness(m.inputs.temperature);
    c.bench_function("plant rhs (35 states)", |b| {
        b.iter(|| sim.plant.rhs(black_box(&sim.y), &sim.cmd, &m.inputs, &k))
    });
    c.bench_function("plant jacobian", |b| {
        b.iter(|| {
            sim.plant
                .jacobian(black_box(&sim.y), &sim.cmd, &m.inputs, &k)
        })
    });
    let a = sim.plant.jacobian(&sim.y, &sim.cmd, &m.inputs, &k);
    c.bench_function("LU of W (35x35)", |b| {
        b.iter(|| Factored::new(black_box(&a), 4e-3))
    });
    let w = Factored::new(&a, 5e-3).unwrap();
    let f1 = sim.plant.rhs(&sim.y, &sim.cmd, &m.inputs, &k);
    c.bench_function("one ROS2 sub-step", |b| {
        b.iter(|| {
            leachate_robot::solver::ros2_step(&w, 1.0, 5e-3, black_box(&sim.y), &f1, &f1, |_, y| {
                sim.plant.rhs(y, &sim.cmd, &m.inputs, &k)
            })
        })
    });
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
