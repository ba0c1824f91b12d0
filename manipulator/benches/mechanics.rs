//! Mechanics benchmarks: one gravity evaluation, one mass matrix, one compliant static
//! solve, forward kinematics and IK, at configurations along the paper's line.
use criterion::{criterion_group, criterion_main, Criterion};
use manipulator::dynamics::{gravity_from, mass_matrix_from, rnea};
use manipulator::{
    compliant_equilibrium, forward, generalized_gravity, inverse, Model, Vec3, Vec5,
};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let m = Model::reference();
    let q = inverse(&m, &Vec3::new(2.756, 0.15, 0.389)).unwrap();
    let k = m.robot.stiffness_nominal();
    c.bench_function("forward kinematics", |b| {
        b.iter(|| forward(&m, black_box(&q)))
    });
    c.bench_function("gravity (FK + g)", |b| {
        b.iter(|| generalized_gravity(&m, black_box(&q)))
    });
    let kin = forward(&m, &q);
    c.bench_function("gravity (given FK)", |b| {
        b.iter(|| gravity_from(&m, black_box(&kin)))
    });
    c.bench_function("mass matrix (FK + M)", |b| {
        b.iter(|| mass_matrix_from(&m, &forward(&m, black_box(&q))))
    });
    c.bench_function("mass matrix (given FK)", |b| {
        b.iter(|| mass_matrix_from(&m, black_box(&kin)))
    });
    let qd = Vec5::repeat(0.1);
    c.bench_function("rnea", |b| {
        b.iter(|| rnea(&m, black_box(&q), &qd, &qd, true))
    });
    c.bench_function("compliant static solve", |b| {
        b.iter(|| compliant_equilibrium(&m, black_box(&q), &Vec3::zeros(), &k).unwrap())
    });
    c.bench_function("inverse kinematics", |b| {
        b.iter(|| inverse(&m, black_box(&Vec3::new(2.756, 0.15, 0.389))).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
