//! The paper scenario in three hosts — a C master compiled here against the FMI 2.0
//! headers, fmi-rs's simulation loop, and the raw host of this crate — agree to 1e-12.
//! (fmpy is compared with the same C master in tests/python/test_hosts.py.)
use fmi_rs::fmi2::builder::FMU2Builder;
use fmi_rs::fmi2::types::fmi2Status;
use integration_tests::*;

const OUTPUTS: [&str; 4] = ["tcp_error.x", "tcp_error.y", "tcp_error.z", "p_load[2]"];

fn c_master_rows(u: &Unpacked, stop: f64) -> Vec<Vec<f64>> {
    let vrs: Vec<String> = OUTPUTS.iter().map(|n| u.vr(n).to_string()).collect();
    let out = std::process::Command::new(c_master())
        .arg(u.dir.path())
        .arg("LeachateRobot")
        .arg(u.guid())
        .args(["run", &stop.to_string(), "0.01", &vrs.join(",")])
        .output()
        .expect("run c_master");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| l.split(',').map(|x| x.parse::<f64>().unwrap()).collect())
        .collect()
}

/// The C master's Model Exchange loop (explicit Euler, the FMU's time events, event
/// iteration) against its Co-Simulation run of the same FMU: the robot in ME from a C host.
#[test]
fn the_c_master_integrates_the_robot_in_model_exchange() {
    let u = Unpacked::new("LeachateRobot");
    let (stop, interval) = (0.2, 0.01);
    let vrs: Vec<String> = OUTPUTS.iter().map(|n| u.vr(n).to_string()).collect();
    let started = std::time::Instant::now();
    let out = std::process::Command::new(c_master())
        .arg(u.dir.path())
        .arg("LeachateRobot")
        .arg(u.guid())
        .args([
            "me",
            &stop.to_string(),
            &interval.to_string(),
            "1e-6",
            "51",
            &vrs.join(","),
        ])
        .output()
        .expect("run c_master me");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let me: Vec<Vec<f64>> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| l.split(',').map(|x| x.parse::<f64>().unwrap()).collect())
        .collect();
    let cs = c_master_rows(&u, stop);
    assert_eq!(me.len(), cs.len());
    let mut worst: f64 = 0.0;
    for (a, b) in me.iter().zip(&cs) {
        assert!((a[0] - b[0]).abs() < 1e-9, "time {} vs {}", a[0], b[0]);
        // the TCP errors (m); p_load[2] (Pa) relative
        for i in 1..4 {
            worst = worst.max((a[i] - b[i]).abs());
        }
        assert!(
            (a[4] - b[4]).abs() <= 1e-3 * b[4].abs().max(1e5),
            "p_load[2]: {} vs {}",
            a[4],
            b[4]
        );
    }
    eprintln!(
        "C master, Model Exchange (Euler 1 µs) vs Co-Simulation: {worst:.3e} m over {stop} s ({:.1} s)",
        started.elapsed().as_secs_f64()
    );
    assert!(worst < 1e-7, "{worst:e} m");
}

#[test]
fn c_master_fmi_rs_and_raw_host_agree() {
    let stop = 40.0;
    let u = Unpacked::new("LeachateRobot");
    let c_rows = c_master_rows(&u, stop);
    assert_eq!(c_rows.len(), 4001);

    // fmi-rs import
    let b = FMU2Builder::new(&fmu_path("LeachateRobot")).unwrap();
    let vrs: Vec<u32> = OUTPUTS
        .iter()
        .map(|n| {
            b.model_description
                .variable_by_name(n)
                .unwrap()
                .valueReference
        })
        .collect();
    let fmu = b.instantiate_cs("fmi-rs").unwrap();
    assert_eq!(fmu.setupExperiment(None, 0.0, Some(stop)), fmi2Status::Ok);
    assert_eq!(fmu.enterInitializationMode(), fmi2Status::Ok);
    assert_eq!(fmu.exitInitializationMode(), fmi2Status::Ok);
    // raw host
    let api = Api::load(&u.library());
    let raw = Inst::new(&api, "raw", &u.guid(), "", false).unwrap();
    raw.init(0.0, Some(stop));

    let mut worst: f64 = 0.0;
    let mut out = vec![0.0; vrs.len()];
    for k in 0..4000usize {
        let t = k as f64 * 0.01;
        assert_eq!(fmu.doStep(t, 0.01, 1), fmi2Status::Ok);
        assert_eq!(fmu.getReal(&vrs, &mut out), fmi2Status::Ok);
        assert_eq!(raw.step(t, 0.01), OK);
        let (_, r) = raw.get_reals(&vrs);
        for i in 0..vrs.len() {
            worst = worst
                .max((out[i] - c_rows[k + 1][i + 1]).abs())
                .max((r[i] - c_rows[k + 1][i + 1]).abs());
        }
    }
    assert!(worst <= 1e-12, "hosts disagree by {worst:e}");
}
