//! What one 0.01 s doStep costs through the glue (the safe `Instance` API the C ABI wraps)
//! against the model's own step, for ClogContact (a few arithmetic operations: the glue's
//! floor) and LeachateRobot on the paper line: median of 7 runs of 4000 steps each; and the
//! part of it the robot's end-of-step derivative takes.
//! `cargo run --release -p integration-tests --example step_cost`
use clog_contact::ClogContact;
use fmu_src::{describe, FmuModel, Instance, Status};
use leachate_robot::fmu::LeachateRobot;
use leachate_robot::Simulator;
use std::time::Instant;

fn median_ms(mut run: impl FnMut() -> f64) -> f64 {
    let mut t: Vec<f64> = (0..7).map(|_| run()).collect();
    t.sort_by(f64::total_cmp);
    t[3]
}

fn through_glue<M: FmuModel>(set: impl Fn(&mut Instance<M>)) -> f64 {
    let md = describe::describe::<M>().expect("description");
    median_ms(|| {
        let mut i = Instance::<M>::new("cost", &md.guid, true, None, false, Box::new(|_, _, _| {}))
            .expect("instance");
        set(&mut i);
        assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        let t0 = Instant::now();
        for k in 0..4000 {
            assert_eq!(i.do_step(k as f64 * 0.01, 0.01), Status::Ok);
        }
        t0.elapsed().as_secs_f64() * 1e3
    })
}

fn main() {
    let clog = through_glue::<ClogContact>(|_| {});
    println!(
        "ClogContact, 4000 doSteps through the glue: {clog:.2} ms ({:.2} µs a step)",
        clog / 4.0
    );
    let robot = through_glue::<LeachateRobot>(|_| {});
    let m = LeachateRobot::new();
    let native = median_ms(|| {
        let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).expect("init");
        let t0 = Instant::now();
        for k in 0..4000 {
            sim.step(k as f64 * 0.01, 0.01, &m.inputs).expect("step");
        }
        t0.elapsed().as_secs_f64() * 1e3
    });
    println!(
        "LeachateRobot paper run: {robot:.2} ms through the glue, {native:.2} ms the simulator alone \
         (glue {:.2} µs a step)",
        (robot - native) / 4.0
    );
    // part of the glue's share: the model's end-of-step derivative (the der(x.*) locals,
    // computed in every doStep so that the finiteness check covers them)
    let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).expect("init");
    for k in 0..400 {
        sim.step(k as f64 * 0.01, 0.01, &m.inputs).expect("step");
    }
    let derivative = median_ms(|| {
        let t0 = Instant::now();
        let mut acc = 0.0;
        for _ in 0..4000 {
            acc += std::hint::black_box(sim.derivative_now(&m.inputs))[0];
        }
        std::hint::black_box(acc);
        t0.elapsed().as_secs_f64() * 1e3
    });
    println!(
        "  of which the end-of-step derivative: {:.2} µs a step ({:.1} % of a doStep through the glue)",
        derivative / 4.0,
        100.0 * derivative / robot
    );
}
