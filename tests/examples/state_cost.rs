//! What restoring an FMU state costs with its validation, through the safe instance API
//! the C ABI wraps: fmi2GetFMUstate (a snapshot), the validation alone
//! (`check_snapshot`), fmi2SetFMUstate (validation + restore), serialisation and
//! deserialisation (decode + validation), and a restore followed by one 0.01 s doStep
//! for scale. Medians of
//! 2000 runs each, LeachateRobot at t = 0.5 s on the paper line and ClogContact in contact.
//! `cargo run --release -p integration-tests --example state_cost`
use clog_contact::ClogContact;
use fmu_src::{describe, state, FmuModel, Instance, Status};
use leachate_robot::fmu::LeachateRobot;
use std::time::Instant;

fn median_us(mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..2000)
        .map(|_| {
            let t0 = Instant::now();
            f();
            t0.elapsed().as_secs_f64() * 1e6
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn report<M: FmuModel>(name: &str, prepare: impl Fn(&mut Instance<M>) -> f64) {
    let md = describe::describe::<M>().expect("description");
    let mut i = Instance::<M>::new(name, &md.guid, true, None, false, Box::new(|_, _, _| {}))
        .expect("instance");
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    let t = prepare(&mut i);
    let snap = i.snapshot();
    let blob = state::serialize(&snap, i.guid()).expect("serialise");
    let get = median_us(|| drop(std::hint::black_box(i.snapshot())));
    let check = median_us(|| i.check_snapshot(&snap).expect("valid"));
    let set = median_us(|| i.restore(&snap).expect("valid"));
    let ser = median_us(|| drop(state::serialize(&snap, i.guid()).expect("serialise")));
    let de = median_us(|| {
        let s = state::deserialize::<M>(&blob, i.guid()).expect("decode");
        i.check_snapshot(&s).expect("valid");
    });
    let restore_and_step = median_us(|| {
        i.restore(&snap).expect("valid");
        assert_eq!(i.do_step(t, 0.01), Status::Ok);
    });
    println!("{name} (state blob {} bytes)", blob.len());
    println!("  fmi2GetFMUstate              {get:8.2} µs");
    println!("  validation alone             {check:8.2} µs");
    println!("  fmi2SetFMUstate (validated)  {set:8.2} µs");
    println!("  fmi2SerializeFMUstate        {ser:8.2} µs");
    println!("  fmi2DeSerializeFMUstate      {de:8.2} µs  (decode + validation)");
    println!("  SetFMUstate + one 0.01 s doStep {restore_and_step:6.2} µs  (for scale)");
}

fn main() {
    report::<LeachateRobot>("LeachateRobot", |i| {
        let mut t = 0.0;
        for _ in 0..50 {
            assert_eq!(i.do_step(t, 0.01), Status::Ok);
            t += 0.01;
        }
        t
    });
    report::<ClogContact>("ClogContact", |i| {
        let x = i.model().x_clog + 0.5e-3;
        assert_eq!(i.set_real(&[clog_contact::VR_X], &[x]), Status::Ok);
        assert_eq!(i.do_step(0.0, 0.01), Status::Ok);
        0.01
    });
}
