//! The realistic preset's answer converges where its modes are well posed: the arm holding its
//! start pose (trajectory 0) through a 300 N and a 2000 N step on `F_tool.x` and a supply
//! failure, each at 1 s. Its motors and bearings stick and break loose and its encoders count
//! (hundreds of located events), yet the default settings at communication steps of 1 ms,
//! 10 ms and 100 ms stay within 1.5 µm of a tight run (1 ms steps, tolerance 1e-9,
//! `solver.max_step` 1e-4 s), and the tight run within 0.1 µm of a tighter one (1e-10,
//! 5e-5 s). (The paper line's stick–slip hunting is another matter: models/leachate-robot/
//! README.md, and the `realistic_convergence` example.)
use leachate_robot::scenarios::{self, Scenario, Value};
use manipulator::Vec3;

/// The TCP every 0.1 s of `sc` stepped at `comm`, tight settings if given.
fn tcp(sc: &Scenario, comm: f64, tight: Option<(f64, f64)>) -> (Vec<Vec3>, u64) {
    let every = (0.1 / comm).round() as usize;
    let mut out = vec![];
    let sim = sc
        .simulate(
            comm,
            |m| {
                Scenario::set(m, "preset", Value::Integer(1)).unwrap();
                Scenario::set(m, "trajectory", Value::Integer(0)).unwrap();
                if let Some((tol, h)) = tight {
                    m.config.tolerance = tol;
                    m.config.max_step = h;
                }
            },
            |k, s| {
                if (k + 1) % every == 0 {
                    out.push(s.out.tcp);
                }
            },
        )
        .unwrap();
    (out, sim.mode_changes)
}

fn gap(a: &[Vec3], b: &[Vec3]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).norm())
        .fold(0.0, f64::max)
}

#[test]
fn the_held_pose_converges_through_steps_and_a_supply_failure() {
    let base = scenarios::by_name("paper_line").unwrap();
    for (input, value, min_changes) in [
        ("F_tool.x", 300.0, 100),
        ("F_tool.x", 2000.0, 400),
        ("p_supply", 0.0, 1000),
    ] {
        let sc = Scenario {
            duration: 3.0,
            events: vec![(1.0, input, value)],
            ..base.clone()
        };
        let (tight, changes) = tcp(&sc, 1e-3, Some((1e-9, 1e-4)));
        let (tighter, _) = tcp(&sc, 1e-3, Some((1e-10, 5e-5)));
        assert!(
            changes >= min_changes,
            "{input} = {value}: {changes} mode changes"
        );
        let reference = gap(&tight, &tighter);
        assert!(
            reference <= 1e-7,
            "{input} = {value}: tight–tighter {:.3} µm",
            reference * 1e6
        );
        for comm in [1e-3, 1e-2, 1e-1] {
            let (default, _) = tcp(&sc, comm, None);
            let d = gap(&default, &tight);
            assert!(
                d <= 1.5e-6,
                "{input} = {value}, communication step {comm}: default–tight {:.3} µm",
                d * 1e6
            );
        }
    }
}
