//! One actuator right-hand side, and right-hand side plus analytic Jacobian.
use criterion::{criterion_group, criterion_main, Criterion};
use hydraulics::{defaults, Actuator, ActuatorInput, ActuatorState, Friction};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let a = Actuator::new(defaults::joint(2)).unwrap();
    let s = ActuatorState {
        spool: 0.2,
        p_a: 13e6,
        p_b: 8e6,
        omega: 0.05,
        theta: 0.6,
    };
    let i = ActuatorInput {
        command: 0.3,
        p_supply: 21e6,
        tau_load: 973.0,
        friction: Friction::Regularised,
    };
    c.bench_function("actuator rhs", |b| {
        b.iter(|| a.derivative(black_box(&s), black_box(&i)))
    });
    c.bench_function("actuator rhs + jacobian", |b| {
        b.iter(|| a.derivative_and_jacobian(black_box(&s), black_box(&i)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
