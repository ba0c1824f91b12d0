use fmu_src::FmuModel;
use leachate_robot::scenarios;
use std::time::Instant;
fn main() {
    let sc = scenarios::all().into_iter().next().unwrap();
    println!("{}", sc.name);
    let mut jac = 0; let mut steps = 0;
    let t0 = Instant::now();
    sc.simulate(0.01, |_| {}, |_, s| { jac += s.last.jacobians; steps += s.last.accepted; }).unwrap();
    println!("{:?} jacobians {jac} steps {steps}", t0.elapsed());
    let m = leachate_robot::LeachateRobot::new();
    let sim = leachate_robot::Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
    let k = sim.plant.stiffness(m.inputs.temperature);
    let j = sim.plant.jacobian(&sim.y, &sim.cmd, &m.inputs, &k);
    let t0 = Instant::now();
    let mut x = 0.0;
    for _ in 0..200 { x += leachate_robot::sim::unstable_step_limit(&j); }
    println!("schur {:?} each ({x})", t0.elapsed() / 200);
    let t0 = Instant::now();
    for _ in 0..200 { x += j.complex_eigenvalues()[0].re; }
    println!("complex_eigenvalues {:?} each ({x})", t0.elapsed() / 200);
}
