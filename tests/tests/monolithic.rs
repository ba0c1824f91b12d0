//! The monolithic robot + clog reference (`integration_tests::monolithic`, RK4 on the two
//! models as one system) against its stored key figures
//! (`models/clog-contact/tests/reference/robot_clog_monolithic.json`, written by the
//! `monolithic` example at half this test's step), and against the contact law itself.
use integration_tests::monolithic;

fn stored() -> serde_json::Value {
    let p = integration_tests::root()
        .join("models/clog-contact/tests/reference/robot_clog_monolithic.json");
    serde_json::from_str(&std::fs::read_to_string(&p).expect("the stored reference")).unwrap()
}

#[test]
fn the_monolithic_run_reproduces_its_stored_figures_and_obeys_the_contact_law() {
    let s = stored();
    let r = monolithic::run(10.5, 2e-5, 1e-3);
    let num = |k: &str| s[k].as_f64().unwrap();
    // the stored run is converged (RK4 at h and h/2 agree to 2e-8 s on the event)
    assert!(num("convergence_s") < 1e-6, "{}", num("convergence_s"));
    assert!(
        (r.breakthrough_time - num("breakthrough_time")).abs() < 1e-6,
        "{r:?}"
    );
    assert!((r.contact_time - num("contact_time")).abs() < 1e-6);
    // the contact lasts 0.4 s and the clog breaks at exactly its force, never above it
    let (_, clog) = monolithic::models();
    assert!(r.breakthrough_time - r.contact_time > 0.3);
    assert!(
        (r.peak_force - clog.breakthrough_force).abs() < 1e-6,
        "{}",
        r.peak_force
    );
    for row in &r.history {
        let (t, f) = (row[0], row[3]);
        assert!(f.abs() <= clog.breakthrough_force + 1e-9, "{row:?}");
        if t <= r.breakthrough_time + 1e-9 {
            assert!(f <= 0.0, "the intact clog only pushes back: {row:?}");
        }
        if t < r.contact_time - 1e-9 {
            assert_eq!(f, 0.0, "a force before contact at {t}");
        }
        if t > r.breakthrough_time + 1e-9 {
            // broken: only friction, bounded by F_s and against the motion (an intact clog
            // would push back with k·δ, hundreds of newtons here)
            assert!(
                f.abs() <= clog.friction_force + 1e-9 && f * row[2] <= 0.0,
                "{row:?}"
            );
        }
    }
    // the trajectory every 10 ms
    let hist = s["history"].as_array().unwrap();
    assert!(hist.len() > 100);
    for h in hist {
        let h: Vec<f64> = h
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let mine = r
            .history
            .iter()
            .find(|row| (row[0] - h[0]).abs() < 1e-9)
            .unwrap_or_else(|| panic!("no row at {}", h[0]));
        assert!((mine[1] - h[1]).abs() < 1e-7, "{mine:?} vs {h:?}");
        assert!((mine[3] - h[3]).abs() < 0.05, "{mine:?} vs {h:?}");
    }
}
