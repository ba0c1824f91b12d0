//! Reference solutions of the accuracy scenarios ([`leachate_robot::scenarios`]) by a
//! classical explicit RK4 at fixed steps, written to `tests/reference/<scenario>.csv`
//! (tcp_error every 10 ms, µm). It shares no code with the production integrator:
//! only the model (right-hand side, command, outputs) and the initial equilibrium.
//! Each scenario is run at h and h/2; the file keeps the h/2 solution and records the
//! largest difference between the two as its convergence bound; a scenario whose two
//! solutions differ by more than 0.01 µm (0.1 µm for the K_v limit cycles) is not written.
//!
//! `cargo run --release -p leachate-robot --example reference [h_s] [scenario ...]` (without
//! h_s, each scenario's [`default_step`])
use leachate_robot::plant::{Inputs, Y};
use leachate_robot::scenarios::{self, Scenario};
use leachate_robot::Simulator;
use std::time::Instant;

/// tcp_error (m) every 10 ms from t = 0, by RK4 at step h.
fn rk4(sc: &Scenario, h: f64) -> Vec<[f64; 3]> {
    let mut m = sc.model().expect("scenario start values");
    let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).expect("initialisation");
    let plant = sim.plant.clone();
    let n = (sc.duration / h).round() as u64;
    let every = (0.01 / h).round() as u64;
    let mut y: Y = sim.y;
    let e0 = sim.out.tcp - sim.out.tcp_ref;
    let mut out = vec![[e0.x, e0.y, e0.z]];
    let mut ev = 0;
    let mut inp: Inputs = m.inputs;
    let mut c0 = None;
    for i in 0..n {
        let t = i as f64 * h;
        if sc.apply_due(&mut m, t, h, &mut ev).expect("input") {
            inp = m.inputs;
            sim.update_target(&inp);
            c0 = None;
        }
        let k = plant.stiffness(inp.temperature);
        let held = sim.held;
        let cmd = |t: f64| plant.command(t, &held, &inp).expect("command");
        let ca = c0.unwrap_or_else(|| cmd(t));
        let cm = cmd(t + 0.5 * h);
        let cb = cmd(t + h);
        let k1 = plant.rhs(&y, &ca, &inp, &k, &leachate_robot::plant::REGULARISED);
        let k2 = plant.rhs(
            &(y + k1 * (0.5 * h)),
            &cm,
            &inp,
            &k,
            &leachate_robot::plant::REGULARISED,
        );
        let k3 = plant.rhs(
            &(y + k2 * (0.5 * h)),
            &cm,
            &inp,
            &k,
            &leachate_robot::plant::REGULARISED,
        );
        let k4 = plant.rhs(
            &(y + k3 * h),
            &cb,
            &inp,
            &k,
            &leachate_robot::plant::REGULARISED,
        );
        y += (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0);
        assert!(
            y.iter().all(|v| v.is_finite()),
            "{}: RK4 diverged at t = {t}",
            sc.name
        );
        c0 = Some(cb);
        if (i + 1) % every == 0 {
            let o = plant.outputs(&y, &cb, &inp);
            let e = o.tcp - o.tcp_ref;
            out.push([e.x, e.y, e.z]);
        }
    }
    out
}

/// The coarser of the two RK4 steps for a scenario (s): 20 µs, less where the solution
/// converges more slowly (the random inputs switch relief, make-up valves and friction bands;
/// the J3 limit cycle's phase is sensitive), so that halving it moves each reference by less
/// than the bound `main` asserts (the stored headers record at most 0.002 µm, the two limit
/// cycles 0.0044 and 0.017 µm).
fn default_step(name: &str) -> f64 {
    match name {
        "random_inputs" => 5e-6,
        "kv50_j3" => 1e-5,
        _ => 2e-5,
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let given: Option<f64> = args.first().and_then(|a| a.parse().ok());
    let names: Vec<&String> = args.iter().filter(|a| a.parse::<f64>().is_err()).collect();
    let chosen: Vec<Scenario> = scenarios::all()
        .into_iter()
        .filter(|s| names.is_empty() || names.iter().any(|n| *n == s.name))
        .collect();
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/reference");
    std::fs::create_dir_all(&dir).expect("reference dir");
    let t0 = Instant::now();
    // two scenarios at a time (two cores)
    let jobs = std::sync::Mutex::new(chosen.into_iter());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                let Some(sc) = jobs.lock().unwrap().next() else {
                    break;
                };
                let t = Instant::now();
                let h = given.unwrap_or_else(|| default_step(sc.name));
                let coarse = rk4(&sc, h);
                let fine = rk4(&sc, 0.5 * h);
                let diff = coarse
                    .iter()
                    .zip(&fine)
                    .map(|(a, b)| (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max))
                    .fold(0.0, f64::max);
                // a limit cycle's phase follows the rounding: its reference converges only to
                // a few hundredths of a µm (its amplitude to far better than that)
                let bound = if sc.name.starts_with("kv") { 0.1e-6 } else { 0.01e-6 };
                assert!(
                    diff < bound,
                    "{}: RK4 at {h:e} s and {:e} s differ by {:.4} um (more than {:.2} um): not written; \
                     give a smaller step",
                    sc.name,
                    0.5 * h,
                    diff * 1e6,
                    bound * 1e6
                );
                let mut text = format!(
                    "# {}: {}\n# RK4 at {:e} s; max |difference| to the RK4 solution at {:e} s: {:.6} um\n# t_s,ex_um,ey_um,ez_um\n",
                    sc.name,
                    sc.description,
                    0.5 * h,
                    h,
                    diff * 1e6
                );
                for (i, e) in fine.iter().enumerate() {
                    text.push_str(&format!(
                        "{:.2},{:.5},{:.5},{:.5}\n",
                        i as f64 * 0.01,
                        e[0] * 1e6,
                        e[1] * 1e6,
                        e[2] * 1e6
                    ));
                }
                std::fs::write(dir.join(format!("{}.csv", sc.name)), text).expect("write");
                println!(
                    "{:<18} converged to {:.5} um (h {:e} vs {:e}), {:.0} s",
                    sc.name,
                    diff * 1e6,
                    h,
                    0.5 * h,
                    t.elapsed().as_secs_f64()
                );
            });
        }
    });
    println!("all in {:.0} s", t0.elapsed().as_secs_f64());
}
