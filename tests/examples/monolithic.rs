//! The monolithic reference of the robot + clog coupling (`integration_tests::monolithic`):
//! contact and breakthrough times, peak force, at RK4 steps h and h/2 (their difference is
//! the reference's own convergence), and the force history around the event; writes the key
//! figures and the h/2 history (every 10 ms from 9 s) to
//! `models/clog-contact/tests/reference/robot_clog_monolithic.json`, which the tests read.
//! `cargo run --release -p integration-tests --example monolithic [h_s]`
use integration_tests::monolithic;
use std::time::Instant;

fn main() {
    let h: f64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(2e-5);
    let stop = 10.5;
    let mut runs = vec![];
    for step in [h, h / 2.0] {
        let t = Instant::now();
        let r = monolithic::run(stop, step, 1e-3);
        println!(
            "RK4 h = {step:e} s: contact at {:.6} s, breakthrough at {:.6} s (tip {:.3} mm/s), peak |F| {:.6} N, {} steps, {:.1} s",
            r.contact_time,
            r.breakthrough_time,
            r.breakthrough_velocity * 1e3,
            r.peak_force,
            r.steps,
            t.elapsed().as_secs_f64()
        );
        runs.push(r);
    }
    println!(
        "convergence: breakthrough time {:.2e} s, contact time {:.2e} s between h and h/2",
        (runs[0].breakthrough_time - runs[1].breakthrough_time).abs(),
        (runs[0].contact_time - runs[1].contact_time).abs()
    );
    let r = &runs[1];
    let convergence = (runs[0].breakthrough_time - runs[1].breakthrough_time).abs();
    let rows: Vec<String> = r
        .history
        .iter()
        .filter(|row| {
            row[0] >= 9.0 - 1e-9 && ((row[0] * 100.0).round() - row[0] * 100.0).abs() < 1e-6
        })
        .map(|row| {
            format!(
                "[{:.2}, {:.9}, {:.9}, {:.6}]",
                row[0], row[1], row[2], row[3]
            )
        })
        .collect();
    let json = format!(
        "{{\n  \"what\": \"LeachateRobot (compensation 3) + ClogContact (x_clog {x}) as one system, RK4 at {h2:e} s; convergence: breakthrough time changes by {convergence:.2e} s from RK4 at {h:e} s\",\n  \"h\": {h2:e},\n  \"convergence_s\": {convergence:e},\n  \"contact_time\": {ct:.9},\n  \"breakthrough_time\": {bt:.9},\n  \"breakthrough_velocity\": {bv:.9},\n  \"peak_force\": {pf:.9},\n  \"history_columns\": [\"t_s\", \"tcp_x_m\", \"tcp_velocity_x_m_s\", \"F_contact_x_N\"],\n  \"history\": [\n    {}\n  ]\n}}\n",
        rows.join(",\n    "),
        x = monolithic::X_CLOG,
        h2 = h / 2.0,
        ct = r.contact_time,
        bt = r.breakthrough_time,
        bv = r.breakthrough_velocity,
        pf = r.peak_force,
    );
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../models/clog-contact/tests/reference/robot_clog_monolithic.json");
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(&path, json).unwrap();
    println!("wrote {}", path.display());
    println!("force history around the breakthrough (t s, tcp.x mm, v mm/s, F N):");
    for row in r
        .history
        .iter()
        .filter(|row| (row[0] - r.breakthrough_time).abs() < 0.02)
        .step_by(2)
    {
        println!(
            "  {:.5} {:.4} {:.4} {:.3}",
            row[0],
            row[1] * 1e3,
            row[2] * 1e3,
            row[3]
        );
    }
}
