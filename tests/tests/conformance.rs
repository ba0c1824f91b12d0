//! Robustness through the C ABI: seeded random call sequences mixing valid and invalid
//! calls of every FMI 2.0 CS function, 8 instances on 2 threads, state round trips at
//! random points, and the valgrind leak check.
//!
//! Every call's status is checked against an independent reference model of the FMI 2.0
//! CS life-cycle (`oracle/mod.rs`); a failing sequence is shrunk to a minimal reproducer.
//!
//! `CONFORMANCE_SEQUENCES=n` changes the number of sequences (default 10 000;
//! `make conformance-full` runs 100 000); `CONFORMANCE_SEED=s` replays one sequence.
use integration_tests::fuzz::{sequence, shrink, Fmu, Rng};
use integration_tests::*;

#[test]
fn random_call_sequences_never_crash_and_always_explain() {
    let fmus = [
        Fmu::new(Unpacked::from_file(
            &test_fmu_path("GlueProbe"),
            "GlueProbe",
        )),
        Fmu::new(Unpacked::new("ClogContact")),
        Fmu::new(Unpacked::new("LeachateRobot")),
    ];
    let only: Option<u64> = std::env::var("CONFORMANCE_SEED")
        .ok()
        .and_then(|s| s.parse().ok());
    let n: u64 = std::env::var("CONFORMANCE_SEQUENCES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000);
    let seeds: Vec<u64> = match only {
        Some(s) => vec![s],
        None => (0..n).collect(),
    };
    const CALLS: usize = 40;
    for &seed in &seeds {
        let f = &fmus[(seed % 3) as usize];
        if let Err(e) = sequence(f, seed, CALLS, &[false; CALLS]) {
            let min = shrink(f, seed, CALLS, &e);
            panic!(
                "{} seed {seed}, call {}: {}\nminimal reproducer ({} calls; CONFORMANCE_SEED={seed}):\n  {}",
                f.u.description().model_name,
                min.step,
                min.message,
                min.trace.len(),
                min.trace.join("\n  ")
            );
        }
    }
    eprintln!(
        "{} random sequences of {CALLS} calls, every status as the oracle predicted",
        seeds.len()
    );
}

/// The same for Model Exchange: random ME call sequences on both shipped FMUs, every status
/// one the reference model of the ME life cycle allows (fmu_check::fuzz_me).
#[test]
fn random_model_exchange_sequences_follow_the_reference() {
    use fmu_check::fuzz_me::{sequence_me, MeFmu};
    let fmus = [
        MeFmu::new(Unpacked::new("ClogContact")).expect("ClogContact has ME"),
        MeFmu::new(Unpacked::new("LeachateRobot")).expect("LeachateRobot has ME"),
    ];
    let n: u64 = std::env::var("CONFORMANCE_ME_SEQUENCES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2_000);
    const CALLS: usize = 40;
    for seed in 0..n {
        let f = &fmus[(seed % 2) as usize];
        if let Err(fmu_check::fuzz::Failure {
            step,
            message: msg,
            trace,
        }) = sequence_me(f, seed, CALLS)
        {
            panic!(
                "{} seed {seed}, call {step}: {msg}\n  {}",
                f.u.description().model_name,
                trace.join("\n  ")
            );
        }
    }
    eprintln!("{n} random Model Exchange sequences of {CALLS} calls, every status as the reference allows");
}

/// The same for FMI 3.0: random FMI 3.0 call sequences on both shipped FMI 3.0 FMUs, in
/// Co-Simulation without and with event mode and in Model Exchange, every status one the
/// reference model of FMI 3.0's life cycle allows (fmu_check::fuzz3, table
/// fmu_check::oracle::allowed3). `CONFORMANCE_FMI3_SEQUENCES=n` changes the number.
#[test]
fn random_fmi3_sequences_follow_the_reference() {
    use fmu_check::fuzz3::{sequence3, Fmu3};
    let fmus: Vec<Fmu3> = ["ClogContact", "LeachateRobot"]
        .iter()
        .map(|id| {
            Fmu3::open(&integration_tests::root().join(format!("target/fmu/fmi3/{id}.fmu")))
                .unwrap_or_else(|e| panic!("{id}: {e}"))
        })
        .collect();
    let n: u64 = std::env::var("CONFORMANCE_FMI3_SEQUENCES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3_000);
    const CALLS: usize = 40;
    let mut per_kind = std::collections::BTreeMap::new();
    for seed in 0..n {
        let f = &fmus[(seed % 2) as usize];
        let kinds = f.fuzz_kinds();
        assert_eq!(
            kinds.len(),
            4,
            "CS, CS with event mode, ME, CS with event mode and early return"
        );
        let kind = kinds[((seed / 2) % 4) as usize];
        *per_kind.entry(format!("{kind:?}")).or_insert(0u64) += 1;
        if let Err(fmu_check::fuzz::Failure {
            step,
            message: msg,
            trace,
        }) = sequence3(f, kind, seed, CALLS)
        {
            panic!(
                "{} seed {seed}, call {step}: {msg}\n  {}",
                f.u.md.model_name,
                trace.join("\n  ")
            );
        }
    }
    eprintln!("{n} random FMI 3.0 sequences of {CALLS} calls ({per_kind:?}), every status as the reference allows");
}

fn paper_run(u: &Unpacked, api: &Api, name: &str, steps: u32) -> Vec<u64> {
    let vrs: Vec<u32> = ["tcp_error.x", "tcp_error.z", "p_load[2]"]
        .iter()
        .map(|n| u.vr(n))
        .collect();
    let i = Inst::new(api, name, &u.guid(), "", false).unwrap();
    i.init(0.0, None);
    let mut out = vec![];
    for k in 0..steps {
        assert_eq!(i.step(k as f64 * 0.01, 0.01), OK);
        out.extend(i.get_reals(&vrs).1.iter().map(|x| x.to_bits()));
    }
    out
}

#[test]
fn eight_instances_on_two_threads_equal_serial_runs() {
    let u = Unpacked::new("LeachateRobot");
    let api = Api::load(&u.library());
    let steps = 600;
    let serial = paper_run(&u, &api, "serial", steps);
    let vrs: Vec<u32> = ["tcp_error.x", "tcp_error.z", "p_load[2]"]
        .iter()
        .map(|n| u.vr(n))
        .collect();
    let results: Vec<Vec<Vec<u64>>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..2)
            .map(|th| {
                let (u, api, vrs) = (&u, &api, &vrs);
                s.spawn(move || {
                    // four instances per thread, stepped interleaved
                    let insts: Vec<Inst> = (0..4)
                        .map(|k| {
                            Inst::new(api, &format!("t{th}i{k}"), &u.guid(), "", false).unwrap()
                        })
                        .collect();
                    for i in &insts {
                        i.init(0.0, None);
                    }
                    let mut outs = vec![vec![]; 4];
                    for k in 0..steps {
                        for (j, i) in insts.iter().enumerate() {
                            assert_eq!(i.step(k as f64 * 0.01, 0.01), OK);
                            outs[j].extend(i.get_reals(vrs).1.iter().map(|x| x.to_bits()));
                        }
                    }
                    outs
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (th, outs) in results.iter().enumerate() {
        for (j, o) in outs.iter().enumerate() {
            assert!(
                o == &serial,
                "thread {th} instance {j} differs from the serial run"
            );
        }
    }
}

#[test]
fn state_round_trips_at_twenty_random_points_continue_bit_identically() {
    let u = Unpacked::new("LeachateRobot");
    let api = Api::load(&u.library());
    let vrs: Vec<u32> = [
        "tcp_error.x",
        "tcp_error.y",
        "tcp_error.z",
        "spool[2]",
        "p_load[3]",
    ]
    .iter()
    .map(|n| u.vr(n))
    .collect();
    let i = Inst::new(&api, "main", &u.guid(), "", false).unwrap();
    i.init(0.0, Some(40.0));
    let mut rng = Rng(2024);
    let mut points: Vec<u32> = (0..20).map(|_| 1 + rng.below(3900) as u32).collect();
    points.sort_unstable();
    let mut saved = vec![];
    let mut trace = vec![];
    let mut next = 0;
    for k in 0..4000u32 {
        if next < points.len() && points[next] == k {
            let s = i.get_state();
            saved.push((k, i.serialize(s)));
            i.free_state(s);
            while next < points.len() && points[next] == k {
                next += 1;
            }
        }
        assert_eq!(i.step(k as f64 * 0.01, 0.01), OK);
        trace.push(
            i.get_reals(&vrs)
                .1
                .iter()
                .map(|x| x.to_bits())
                .collect::<Vec<_>>(),
        );
    }
    let j = Inst::new(&api, "restored", &u.guid(), "", false).unwrap();
    for (k, blob) in &saved {
        let (st, s) = j.deserialize(blob);
        assert_eq!(st, OK);
        assert_eq!(j.set_state(s), OK);
        j.free_state(s);
        for m in *k..(*k + 200).min(4000) {
            assert_eq!(j.step(m as f64 * 0.01, 0.01), OK);
            let got: Vec<u64> = j.get_reals(&vrs).1.iter().map(|x| x.to_bits()).collect();
            assert_eq!(
                got, trace[m as usize],
                "restored at step {k}, differs at step {m}"
            );
        }
    }
    assert_eq!(saved.len(), 20);
}

#[test]
fn valgrind_finds_no_errors_and_no_leaks_over_instantiate_step_free_cycles() {
    if std::process::Command::new("valgrind")
        .arg("--version")
        .output()
        .is_err()
    {
        panic!("valgrind is not installed (it is on every machine of this project's kind)");
    }
    let cycles = std::env::var("MEMCHECK_CYCLES").unwrap_or_else(|_| "100".into());
    for id in &integration_tests::shipped() {
        let u = Unpacked::new(id);
        let out = std::process::Command::new("valgrind")
            .args([
                "--leak-check=full",
                "--errors-for-leak-kinds=definite",
                "--error-exitcode=9",
                "-q",
            ])
            .arg(c_master())
            .arg(u.dir.path())
            .arg(id)
            .arg(u.guid())
            .args(["cycles", &cycles, "10"])
            .output()
            .expect("run valgrind");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.success(),
            "{id}: valgrind reported errors or leaks:\n{err}"
        );
        assert!(String::from_utf8_lossy(&out.stdout).contains("cycles done"));
    }
}
