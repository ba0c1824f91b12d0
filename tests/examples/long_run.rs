//! One simulated hour of LeachateRobot at 0.01 s communication steps with hydraulics on,
//! through the C ABI: checks the time grid does not drift, no output is NaN, and the
//! process memory stays flat. `cargo run --release -p integration-tests --example long_run [hours]`
use integration_tests::*;

fn rss_kib() -> u64 {
    let s = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    s.split_whitespace()
        .nth(1)
        .and_then(|p| p.parse::<u64>().ok())
        .unwrap_or(0)
        * 4
}

fn main() {
    let hours: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.0);
    let u = Unpacked::new("LeachateRobot");
    let api = Api::load(&u.library());
    let i = Inst::new(&api, "long", &u.guid(), "", false).unwrap();
    i.init(0.0, None);
    let names = [
        "tcp.x",
        "tcp.y",
        "tcp.z",
        "tcp_error.x",
        "tcp_error.z",
        "p_load[2]",
        "spool[3]",
        "Q_supply",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| u.vr(n)).collect();
    let n = (hours * 3600.0 / 0.01).round() as u64;
    let t0 = std::time::Instant::now();
    let mut rss = vec![];
    for k in 0..n {
        let t = k as f64 * 0.01;
        assert_eq!(i.step(t, 0.01), OK, "step {k}: {}", i.log.messages.last());
        let (s, v) = i.get_reals(&vrs);
        assert_eq!(s, OK);
        assert!(v.iter().all(|x| x.is_finite()), "NaN at t = {t}: {v:?}");
        if k % (n / 10).max(1) == 0 {
            rss.push(rss_kib());
        }
    }
    let mut last = 0.0;
    // SAFETY: live component, writable output.
    unsafe { assert_eq!((api.get_real_status)(i.c, 2, &mut last), OK) };
    let want = n as f64 * 0.01;
    println!(
        "{n} steps ({hours} h simulated) in {:.1} s wall; last successful time {last} s (grid {want} s, drift {:e} s)",
        t0.elapsed().as_secs_f64(),
        last - want
    );
    println!("resident memory at each tenth: {rss:?} KiB");
    assert!((last - want).abs() < 1e-9, "time grid drifted");
    let growth = rss
        .last()
        .unwrap_or(&0)
        .saturating_sub(rss[1.min(rss.len() - 1)]);
    assert!(growth < 1024, "memory grew by {growth} KiB");
    println!("ok: no drift, no NaN, memory flat (growth {growth} KiB after the first tenth)");
}
