//! The packaged FMUs through fmi-rs, the FMI library behind fmusim: its model
//! description validation, its import (FMU2Builder) and its Co-Simulation driver.
use fmi_rs::fmi2::builder::FMU2Builder;
use fmi_rs::fmi2::types::fmi2Status;
use fmi_rs::model_description::fmi2::{Causality, ModelDescription};
use fmi_rs::sim::fmi2::cs::simulate;
use fmi_rs::sim::fmi2::recorder::Recorder;
use fmi_rs::sim::fmi2::{SimulationSettings, Trajectories, VariableValue};
use fmi_rs::sim::solver::ForwardEulerFactory;
use integration_tests::{fmu_path, Unpacked, UnpackedExt};
use std::sync::Arc;

#[test]
fn fmi_rs_validation_reports_nothing() {
    for id in &integration_tests::shipped() {
        let u = Unpacked::new(id);
        let md = ModelDescription::from_path(&u.dir.path().join("modelDescription.xml"))
            .expect("fmi-rs reads it");
        let problems: Vec<String> = md.validate().into_iter().map(|p| p.message).collect();
        assert!(problems.is_empty(), "{id}: {problems:?}");
    }
}

#[test]
fn fmi_rs_imports_and_steps_the_clog() {
    let b = FMU2Builder::new(&fmu_path("ClogContact")).expect("fmi-rs opens the FMU");
    let vr = |n: &str| {
        b.model_description
            .variable_by_name(n)
            .unwrap()
            .valueReference
    };
    let (x_tip, force, broken, peak_vr) = (
        vr("x_tip"),
        vr("F_contact.x"),
        vr("broken"),
        vr("peak_force"),
    );
    let fmu = b.instantiate_cs("clog").expect("instantiate");
    assert_eq!(fmu.setupExperiment(None, 0.0, Some(1.0)), fmi2Status::Ok);
    assert_eq!(fmu.enterInitializationMode(), fmi2Status::Ok);
    assert_eq!(fmu.exitInitializationMode(), fmi2Status::Ok);
    let mut f = [0.0];
    let mut peak: f64 = 0.0;
    for k in 0..100 {
        let t = k as f64 * 0.01;
        assert_eq!(
            fmu.setReal(&[x_tip], &[2.756 + 0.00002 * k as f64]),
            fmi2Status::Ok
        );
        assert_eq!(fmu.doStep(t, 0.01, 1), fmi2Status::Ok);
        assert_eq!(fmu.getReal(&[force], &mut f), fmi2Status::Ok);
        peak = peak.max(-f[0]);
    }
    let mut b_out = [0];
    assert_eq!(fmu.getBoolean(&[broken], &mut b_out), fmi2Status::Ok);
    assert_eq!(b_out[0], 1, "the clog breaks at 200 N (peak {peak} N)");
    // The latch flips at the end of the step whose force reached 200 N.
    let mut p = [0.0];
    assert_eq!(fmu.getReal(&[peak_vr], &mut p), fmi2Status::Ok);
    assert!((200.0 - 1e-9..205.0).contains(&p[0]), "{p:?}");
    assert!(peak < 200.0 + 1e-9 && peak > 190.0, "{peak}");
    assert_eq!(fmu.terminate(), fmi2Status::Ok);
}

/// fmi-rs's Model Exchange loop (fmusim's, with its forward-Euler solver) on `path`.
fn fmi_rs_simulate_me(
    id: &str,
    stop: f64,
    interval: f64,
    euler_step: f64,
    start_values: Vec<(String, String)>,
) -> Trajectories {
    let b = FMU2Builder::new(&fmu_path(id)).expect("open");
    let unzipdir = b.unzipdir;
    let md = Arc::new(b.model_description);
    assert!(md.modelExchange.is_some(), "{id}: no <ModelExchange>");
    let settings = SimulationSettings {
        unzipdir: unzipdir.as_ref().to_path_buf(),
        model_description: md.clone(),
        start_time: 0.0,
        stop_time: stop,
        logging_on: false,
        set_stop_time: true,
        output_interval: interval,
        log_time_scale: false,
        tolerance: 1e-8,
        set_tolerance: false,
        start_values,
        log_fmi_calls: false,
        input_file: None,
        early_return_allowed: false,
        event_mode_used: false,
        log_file: None,
        initial_fmu_state_file: None,
        final_fmu_state_file: None,
    };
    let outputs = md
        .modelVariables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i)
        .collect();
    #[allow(clippy::arc_with_non_send_sync)]
    let recorder = Arc::new(Recorder::new(Trajectories::new(md, outputs)));
    let euler = ForwardEulerFactory {
        fixed_step_size: euler_step,
    };
    fmi_rs::sim::fmi2::me::simulate(&settings, &euler, None, recorder.clone())
        .expect("fmi-rs ME simulate");
    Arc::try_unwrap(recorder)
        .unwrap_or_else(|_| panic!("recorder still shared"))
        .into_trajectories()
}

fn last_real(traj: &Trajectories, name: &str) -> f64 {
    let md = &traj.model_description;
    let col = traj
        .variable_indices
        .iter()
        .position(|&i| md.modelVariables[i].name == name)
        .unwrap_or_else(|| panic!("{name} is not recorded"));
    match &traj.rows.last().unwrap()[col] {
        VariableValue::Real(x) => *x,
        VariableValue::Boolean(b) => *b as f64,
        other => panic!("{other:?}"),
    }
}

/// fmi-rs imports both FMUs as Model Exchange and runs its own ME loop: the clog (no
/// states, a tip already past the breakthrough force: broken at the first event
/// iteration), and the robot with ideal actuators on the paper line, whose forward-Euler
/// trajectory (10 µs steps) must stay within 0.1 µm of the FMU's own Co-Simulation (measured:
/// 2 nm).
#[test]
fn fmi_rs_runs_both_fmus_in_model_exchange() {
    let clog = fmi_rs_simulate_me(
        "ClogContact",
        1.0,
        0.01,
        1e-3,
        vec![("x_tip".into(), "2.758".into())],
    );
    assert_eq!(last_real(&clog, "broken"), 1.0);
    assert_eq!(last_real(&clog, "breakthrough_time"), 0.0);
    let sv = || vec![("hydraulics".to_string(), "false".to_string())];
    let me = fmi_rs_simulate_me("LeachateRobot", 0.5, 0.05, 1e-5, sv());
    let cs = fmi_rs_simulate("LeachateRobot", 0.5, 0.05, sv());
    assert_eq!(me.time.len(), cs.time.len());
    for name in ["tcp.x", "tcp.y", "tcp.z"] {
        let (a, b) = (last_real(&me, name), last_real(&cs, name));
        eprintln!("{name}: fmi-rs ME (Euler 10 µs) − CS = {:.3e} m", a - b);
        assert!((a - b).abs() < 1e-7, "{name}: ME {a} vs CS {b}");
    }
    assert!(last_real(&me, "tcp_ref.x") > 2.656, "the line has started");
}

/// Runs fmi-rs's own CS simulation loop (the fmusim engine) and returns the output rows.
pub fn fmi_rs_simulate(
    id: &str,
    stop: f64,
    step: f64,
    start_values: Vec<(String, String)>,
) -> Trajectories {
    fmi_rs_simulate_file(&fmu_path(id), stop, step, start_values)
}

/// [`fmi_rs_simulate`] of the FMU at `path`.
pub fn fmi_rs_simulate_file(
    path: &std::path::Path,
    stop: f64,
    step: f64,
    start_values: Vec<(String, String)>,
) -> Trajectories {
    let b = FMU2Builder::new(&path.to_path_buf()).expect("open");
    let unzipdir = b.unzipdir;
    let md = Arc::new(b.model_description);
    let settings = SimulationSettings {
        unzipdir: unzipdir.as_ref().to_path_buf(),
        model_description: md.clone(),
        start_time: 0.0,
        stop_time: stop,
        logging_on: false,
        set_stop_time: true,
        output_interval: step,
        log_time_scale: false,
        tolerance: 0.0,
        set_tolerance: false,
        start_values,
        log_fmi_calls: false,
        input_file: None,
        early_return_allowed: false,
        event_mode_used: false,
        log_file: None,
        initial_fmu_state_file: None,
        final_fmu_state_file: None,
    };
    let outputs = md
        .modelVariables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i)
        .collect();
    // fmi-rs's simulate takes an Arc<Recorder>, which is not Sync; one thread only here.
    #[allow(clippy::arc_with_non_send_sync)]
    let recorder = Arc::new(Recorder::new(Trajectories::new(md, outputs)));
    simulate(&settings, None, recorder.clone()).expect("fmi-rs simulate");
    Arc::try_unwrap(recorder)
        .unwrap_or_else(|_| panic!("recorder still shared"))
        .into_trajectories()
}

#[test]
fn fmi_rs_simulation_loop_runs_the_default_experiment() {
    let traj = fmi_rs_simulate(
        "ClogContact",
        10.0,
        0.01,
        vec![("x_tip".into(), "2.757".into())],
    );
    assert_eq!(traj.time.len(), 1001);
    let last = traj.rows.last().unwrap();
    let md = &traj.model_description;
    let idx = traj
        .variable_indices
        .iter()
        .position(|&i| md.modelVariables[i].name == "broken")
        .unwrap();
    assert_eq!(last[idx], VariableValue::Boolean(1));
    assert!((traj.time.last().unwrap() - 10.0).abs() < 1e-9);
}

/// The crate outside the workspace that `make fmu` exports with `cargo fmu build`
/// (tests/cargo-fmu/cylinder): fmi-rs validates its description and runs it.
#[test]
fn fmi_rs_validates_and_runs_the_cylinder_cargo_fmu_exported() {
    let fmu =
        integration_tests::root().join("tests/cargo-fmu/cylinder/target/fmu/HydraulicCylinder.fmu");
    assert!(fmu.exists(), "{} is missing: run `make fmu`", fmu.display());
    let u = Unpacked::from_file(&fmu, "HydraulicCylinder");
    let md = ModelDescription::from_path(&u.dir.path().join("modelDescription.xml"))
        .expect("fmi-rs reads it");
    let problems: Vec<String> = md.validate().into_iter().map(|p| p.message).collect();
    assert!(problems.is_empty(), "{problems:?}");
    // valve at +20 %: the piston extends at Q/A, the load pressure carries the damping
    let traj = fmi_rs_simulate_file(&fmu, 1.0, 0.01, vec![("u".into(), "0.2".into())]);
    let md = &traj.model_description;
    let col = |name: &str| {
        traj.variable_indices
            .iter()
            .position(|&i| md.modelVariables[i].name == name)
            .unwrap()
    };
    let real = |v: &VariableValue| match v {
        VariableValue::Real(x) => *x,
        other => panic!("{other:?}"),
    };
    let last = traj.rows.last().unwrap();
    let (v, p) = (real(&last[col("v")]), real(&last[col("p_L")]));
    // steady state with the defaults: A·v = Q_n·u·√((p_s − p_L)/Δp_n) − C_l·p_L, p_L = b·v/A
    let want_v = (1e-4 * 0.2 * ((2.1e7 - p) / 3.5e6_f64).sqrt() - 1e-12 * p) / 2e-3;
    assert!((v - want_v).abs() < 1e-6 * want_v, "{v} vs {want_v}");
    assert!((p - 2000.0 * v / 2e-3).abs() < 1e-3 * p, "{p}");
}
