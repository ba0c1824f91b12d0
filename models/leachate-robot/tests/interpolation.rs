//! Interpolated inputs and output derivatives (FMI 2.0 Co-Simulation,
//! `canInterpolateInputs`, `maxOutputDerivativeOrder = 1`): a force ramp given as an input
//! and its derivative against the same ramp as a fine staircase of held inputs, and every
//! output derivative against central differences of the run itself.
use fmu_src::{Access, FmuModel, Log};
use leachate_robot::LeachateRobot;

fn model() -> LeachateRobot {
    let mut m = LeachateRobot::new();
    m.config.tolerance = 1e-10;
    m.initialize(0.0, &mut Log::default()).unwrap();
    m
}

fn run_to(m: &mut LeachateRobot, from: f64, to: f64, h: f64) {
    let n = ((to - from) / h).round() as usize;
    let mut log = Log::default();
    for k in 0..n {
        m.do_step(from + k as f64 * h, h, &mut log).unwrap();
    }
}

#[test]
fn a_force_ramp_with_its_derivative_follows_the_ramp_not_a_staircase() {
    // from 5 s, F_tool.x rises at 400 N/s for 0.5 s: given once with its derivative and
    // stepped at 0.1 s, against the same ramp held in 1 ms stairs (the reference) and held in
    // 0.1 s stairs (what a host without interpolation gets)
    let ramp = 400.0;
    let mut start = model();
    run_to(&mut start, 0.0, 5.0, 0.01);
    let tcp = |m: &LeachateRobot| m.sim.as_ref().unwrap().out.tcp;
    let mut interp = start.clone();
    interp.set_input_derivative(200, ramp);
    run_to(&mut interp, 5.0, 5.5, 0.1);
    assert!(
        (interp.inputs.force.x - 200.0).abs() < 1e-9,
        "{}",
        interp.inputs.force.x
    );
    let stairs = |h: f64| {
        let mut m = start.clone();
        let mut log = Log::default();
        let n = (0.5 / h).round() as usize;
        for k in 0..n {
            // the ramp's value at the middle of the stair: a staircase of its means
            m.inputs.force.x = ramp * (k as f64 + 0.5) * h;
            m.do_step(5.0 + k as f64 * h, h, &mut log).unwrap();
        }
        m
    };
    let (fine, coarse) = (stairs(1e-3), stairs(0.1));
    let (e_interp, e_coarse) = (
        (tcp(&interp) - tcp(&fine)).norm(),
        (tcp(&coarse) - tcp(&fine)).norm(),
    );
    // the held force pushes the tool by a fraction of a millimetre over the ramp
    let moved = (tcp(&fine) - tcp(&start)).norm();
    assert!(moved > 1e-5, "{moved}");
    // (1.2 nm against 437 µm; 0.23 µm while a step held past a communication point was
    // reused under a new derivative)
    assert!(
        e_interp < 1e-4 * e_coarse && e_interp < 1e-6 * moved,
        "interpolated {e_interp:e} m, 0.1 s stairs {e_coarse:e} m off the 1 ms stairs (moved {moved:e} m)"
    );
}

#[test]
fn every_output_derivative_matches_central_differences_of_the_run() {
    // at 5 s on the paper line, with a force ramp under way: d/dt of each Real output
    // against (y(t + δ) − y(t − δ))/2δ of the run itself, δ = 20 µs
    let mut m = model();
    run_to(&mut m, 0.0, 4.9, 0.01);
    m.set_input_derivative(200, 100.0);
    run_to(&mut m, 4.9, 5.0, 0.01);
    let d = 2e-5;
    let mut log = Log::default();
    // minus: the same run from 4.99 s to 5 − δ; plus: on from 5 s to 5 + δ
    let mut minus = model();
    run_to(&mut minus, 0.0, 4.9, 0.01);
    minus.set_input_derivative(200, 100.0);
    run_to(&mut minus, 4.9, 4.99, 0.01);
    minus.do_step(4.99, 0.01 - d, &mut log).unwrap();
    let mut plus = m.clone();
    plus.do_step(5.0, d, &mut log).unwrap();
    let table = LeachateRobot::build_table();
    let mut checked = 0;
    let mut bad = vec![];
    for v in table
        .iter()
        .filter(|v| v.causality == model_description::Causality::Output)
    {
        let Access::Real(get, _) = &v.access else {
            continue;
        };
        let Ok(an) = m.output_derivative(v.vr) else {
            continue;
        };
        let fd = (get(&plus) - get(&minus)) / (2.0 * d);
        let scale = get(&m).abs().max(1e-3);
        if (an - fd).abs() > 2e-3 * fd.abs().max(an.abs()) + 1e-7 * scale / d {
            bad.push(format!(
                "{}: d/dt {an:e}, central differences {fd:e}",
                v.name
            ));
        }
        checked += 1;
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
    assert!(checked > 80, "{checked}");
}
