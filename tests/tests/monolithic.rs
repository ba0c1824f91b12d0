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
    // converged: RK4 at twice the step finds the same instants (its error falls as h⁴, so
    // the difference is 15/16 of the error at 4e-5 s and 15 times the error at 2e-5 s)
    let coarse = monolithic::run(10.5, 4e-5, 1e-3);
    assert!(
        (coarse.breakthrough_time - r.breakthrough_time).abs() < 1e-6
            && (coarse.contact_time - r.contact_time).abs() < 1e-6,
        "{coarse:?} vs {r:?}"
    );
    assert!(
        (r.breakthrough_time - num("breakthrough_time")).abs() < 1e-6,
        "{r:?}"
    );
    assert!((r.contact_time - num("contact_time")).abs() < 1e-6);
    // the contact lasts 0.4 s
    let (_, clog) = monolithic::models();
    assert!(r.breakthrough_time - r.contact_time > 0.3);
    // every recorded force is the documented contact law of the recorded tip position and
    // velocity, written here apart from ClogContact's code: nothing before the face;
    // F = −max(k·d + c·v, 0) with d = x − x_clog while intact; after the break, friction
    // −F_s·tanh(v/v_f) inside the clog's length
    let (k, c) = (clog.stiffness, clog.damping);
    let (fs, vf) = (clog.friction_force, clog.friction_velocity);
    let x_clog = monolithic::X_CLOG;
    let mut in_contact = 0;
    for row in &r.history {
        let (t, x, v, f) = (row[0], row[1], row[2], row[3]);
        let d = x - x_clog;
        let law = if d <= 0.0 {
            0.0
        } else if t <= r.breakthrough_time + 1e-12 {
            in_contact += 1;
            -(k * d + c * v).max(0.0)
        } else if d < clog.length {
            -fs * (v / vf).tanh()
        } else {
            0.0
        };
        assert!(
            (f - law).abs() <= 1e-9 * (1.0 + law.abs()),
            "{row:?}: law {law}"
        );
        assert!(
            f.abs() <= clog.breakthrough_force * (1.0 + 1e-12),
            "{row:?}"
        );
    }
    assert!(in_contact > 300, "{in_contact} rows in contact");
    // the break: the row at the breakthrough instant has the law's force at the threshold
    let at = r
        .history
        .iter()
        .find(|row| row[0] == r.breakthrough_time)
        .expect("a row at the breakthrough");
    let force = k * (at[1] - x_clog) + c * at[2];
    assert!(
        (force - clog.breakthrough_force).abs() < 1e-6,
        "k·d + c·v = {force} N at the break"
    );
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
