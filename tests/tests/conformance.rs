//! Robustness through the C ABI: seeded random call sequences mixing valid and invalid
//! calls of every FMI 2.0 CS function, 8 instances on 2 threads, state round trips at
//! random points, and the valgrind leak check.
//!
//! `CONFORMANCE_SEQUENCES=n` changes the number of sequences (default 10 000);
//! `CONFORMANCE_SEED=s` replays one failing sequence.
use integration_tests::*;
use std::ffi::{c_char, c_int, CString};
use std::ptr::{null, null_mut};

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len() as u64) as usize]
    }
    fn real(&mut self) -> f64 {
        self.pick(&[
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            1e-310,
            -1e-310,
            1e300,
            -1e300,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            2.7,
            21e6,
            293.15,
        ])
    }
}

struct Fmu {
    u: Unpacked,
    api: Api,
    reals: Vec<u32>,
    ints: Vec<u32>,
    bools: Vec<u32>,
    strings: Vec<u32>,
}

fn load(id: &str, test: bool) -> Fmu {
    let u = if test {
        Unpacked::from_file(&test_fmu_path(id), id)
    } else {
        Unpacked::new(id)
    };
    let api = Api::load(&u.library());
    let md = u.description();
    let by = |k: &str| -> Vec<u32> {
        md.model_variables
            .variables
            .iter()
            .filter(|v| {
                matches!(
                    (&v.kind, k),
                    (model_description::VariableKind::Real(_), "r")
                        | (model_description::VariableKind::Integer(_), "i")
                        | (model_description::VariableKind::Boolean(_), "b")
                        | (model_description::VariableKind::String(_), "s")
                )
            })
            .map(|v| v.value_reference)
            .collect()
    };
    let (reals, ints, bools, strings) = (by("r"), by("i"), by("b"), by("s"));
    Fmu {
        u,
        api,
        reals,
        ints,
        bools,
        strings,
    }
}

/// One random sequence; returns the calls made, or panics naming the seed.
fn sequence(f: &Fmu, seed: u64, calls: usize) {
    let mut r = Rng(seed);
    let guid = f.u.guid();
    let mut inst = Inst::new(&f.api, "fuzz %s", &guid, "", r.below(2) == 0).unwrap();
    let mut t = 0.0f64;
    let mut states: Vec<FmuState> = vec![];
    let api = &f.api;
    let vr_of = |r: &mut Rng, own: &[u32], all: &[&[u32]]| -> u32 {
        match r.below(10) {
            0 => 999_999,
            1 => {
                let other = r.pick(all);
                if other.is_empty() {
                    999_998
                } else {
                    r.pick(other)
                }
            }
            _ => {
                if own.is_empty() {
                    999_997
                } else {
                    r.pick(own)
                }
            }
        }
    };
    let all: [&[u32]; 4] = [&f.reals, &f.ints, &f.bools, &f.strings];
    for step in 0..calls {
        let before = inst.log.messages.all().len();
        let what = r.below(24);
        let n = r.pick(&[0usize, 1, 2, 3]);
        let null_arrays = r.below(8) == 0;
        // SAFETY: every pointer passed is NULL or valid for the count passed (or the
        // count is above the FMU's plausibility limit, which it refuses before reading).
        let status: c_int = unsafe {
            match what {
                0 => {
                    let cats =
                        [
                            CString::new(r.pick(&["logAll", "logCalls", "logEvents", "bogus"]))
                                .unwrap(),
                        ];
                    let ptrs: Vec<*const c_char> = cats.iter().map(|c| c.as_ptr()).collect();
                    let k = r.below(2) as usize;
                    (api.set_debug_logging)(
                        inst.c,
                        r.below(2) as c_int,
                        k,
                        if null_arrays && k > 0 {
                            null()
                        } else {
                            ptrs.as_ptr()
                        },
                    )
                }
                1 => {
                    let start = r.pick(&[0.0, 0.0, 1.0, f64::NAN, -5.0]);
                    let stop = r.pick(&[10.0, 100.0, 0.5, f64::NAN, -1.0]);
                    let s = (api.setup_experiment)(
                        inst.c,
                        r.below(2) as c_int,
                        r.real(),
                        start,
                        r.below(2) as c_int,
                        stop,
                    );
                    if s == OK {
                        t = start;
                    }
                    s
                }
                2 => (api.enter_initialization_mode)(inst.c),
                3 => (api.exit_initialization_mode)(inst.c),
                4 => (api.terminate)(inst.c),
                5 => {
                    let s = (api.reset)(inst.c);
                    if s == OK {
                        t = 0.0;
                    }
                    s
                }
                6 | 7 => {
                    let vrs: Vec<u32> = (0..n).map(|_| vr_of(&mut r, &f.reals, &all)).collect();
                    let mut out = vec![0.0; n];
                    (api.get_real)(
                        inst.c,
                        if null_arrays { null() } else { vrs.as_ptr() },
                        n,
                        if null_arrays {
                            null_mut()
                        } else {
                            out.as_mut_ptr()
                        },
                    )
                }
                8 | 9 => {
                    let vrs: Vec<u32> = (0..n).map(|_| vr_of(&mut r, &f.reals, &all)).collect();
                    let vals: Vec<f64> = (0..n).map(|_| r.real()).collect();
                    (api.set_real)(
                        inst.c,
                        vrs.as_ptr(),
                        n,
                        if null_arrays { null() } else { vals.as_ptr() },
                    )
                }
                10 => {
                    let vrs: Vec<u32> = (0..n).map(|_| vr_of(&mut r, &f.ints, &all)).collect();
                    let vals: Vec<c_int> = (0..n)
                        .map(|_| r.pick(&[0, 1, 2, 3, -1, i32::MAX, i32::MIN]))
                        .collect();
                    if r.below(2) == 0 {
                        (api.set_integer)(inst.c, vrs.as_ptr(), n, vals.as_ptr())
                    } else {
                        let mut out = vec![0; n];
                        (api.get_integer)(inst.c, vrs.as_ptr(), n, out.as_mut_ptr())
                    }
                }
                11 => {
                    let vrs: Vec<u32> = (0..n).map(|_| vr_of(&mut r, &f.bools, &all)).collect();
                    let vals: Vec<c_int> = (0..n).map(|_| r.pick(&[0, 1, 7])).collect();
                    if r.below(2) == 0 {
                        (api.set_boolean)(inst.c, vrs.as_ptr(), n, vals.as_ptr())
                    } else {
                        let mut out = vec![0; n];
                        (api.get_boolean)(inst.c, vrs.as_ptr(), n, out.as_mut_ptr())
                    }
                }
                12 => {
                    let vrs: Vec<u32> = (0..n).map(|_| vr_of(&mut r, &f.strings, &all)).collect();
                    let texts: Vec<CString> = (0..n)
                        .map(|_| CString::new(r.pick(&["", "a %s %n", "ok"])).unwrap())
                        .collect();
                    let mut ptrs: Vec<*const c_char> = texts.iter().map(|c| c.as_ptr()).collect();
                    if n > 0 && r.below(4) == 0 {
                        ptrs[0] = null();
                    }
                    if r.below(2) == 0 {
                        (api.set_string)(inst.c, vrs.as_ptr(), n, ptrs.as_ptr())
                    } else {
                        let mut out = vec![null(); n];
                        (api.get_string)(inst.c, vrs.as_ptr(), n, out.as_mut_ptr())
                    }
                }
                13..=15 => {
                    let h = r.pick(&[
                        0.01,
                        0.01,
                        0.1,
                        1e-9,
                        0.0,
                        -0.01,
                        f64::NAN,
                        f64::INFINITY,
                        1e-310,
                        1e9,
                    ]);
                    let cp = if r.below(6) == 0 {
                        t + r.pick(&[1.0, -1.0, f64::NAN])
                    } else {
                        t
                    };
                    let s = (api.do_step)(inst.c, cp, h, 1);
                    if s == OK {
                        t += h;
                    }
                    s
                }
                16 => (api.cancel_step)(inst.c),
                17 => {
                    let mut s: FmuState = null_mut();
                    let st =
                        (api.get_fmu_state)(inst.c, if null_arrays { null_mut() } else { &mut s });
                    if st == OK {
                        states.push(s);
                    }
                    st
                }
                18 => {
                    let s = if states.is_empty() || r.below(5) == 0 {
                        null_mut()
                    } else {
                        states[r.below(states.len() as u64) as usize]
                    };
                    (api.set_fmu_state)(inst.c, s)
                }
                19 => {
                    if states.is_empty() {
                        let mut none: FmuState = null_mut();
                        (api.free_fmu_state)(inst.c, &mut none)
                    } else {
                        let i = r.below(states.len() as u64) as usize;
                        let mut s = states.swap_remove(i);
                        (api.free_fmu_state)(inst.c, &mut s)
                    }
                }
                20 => {
                    if states.is_empty() {
                        let mut size = 0usize;
                        (api.serialized_fmu_state_size)(inst.c, null_mut(), &mut size)
                    } else {
                        let s = states[r.below(states.len() as u64) as usize];
                        let mut size = 0usize;
                        let st = (api.serialized_fmu_state_size)(inst.c, s, &mut size);
                        if st != OK {
                            st
                        } else {
                            let mut buf = vec![0u8; size];
                            let st = (api.serialize_fmu_state)(
                                inst.c,
                                s,
                                buf.as_mut_ptr() as *mut c_char,
                                if r.below(5) == 0 { size / 2 } else { size },
                            );
                            if st == OK && !buf.is_empty() && r.below(2) == 0 {
                                let k = r.below(buf.len() as u64) as usize;
                                buf[k] ^= 1 << r.below(8);
                            }
                            let mut s2: FmuState = null_mut();
                            let st2 = (api.deserialize_fmu_state)(
                                inst.c,
                                buf.as_ptr() as *const c_char,
                                buf.len(),
                                &mut s2,
                            );
                            if st2 == OK {
                                states.push(s2);
                            }
                            st.max(st2)
                        }
                    }
                }
                21 => {
                    let vrs = [vr_of(&mut r, &f.reals, &all)];
                    let mut out = [0.0];
                    let order = [1];
                    match r.below(3) {
                        0 => (api.get_directional_derivative)(
                            inst.c,
                            vrs.as_ptr(),
                            1,
                            vrs.as_ptr(),
                            1,
                            out.as_ptr(),
                            out.as_mut_ptr(),
                        ),
                        1 => (api.set_real_input_derivatives)(
                            inst.c,
                            vrs.as_ptr(),
                            1,
                            order.as_ptr(),
                            out.as_ptr(),
                        ),
                        _ => (api.get_real_output_derivatives)(
                            inst.c,
                            vrs.as_ptr(),
                            1,
                            order.as_ptr(),
                            out.as_mut_ptr(),
                        ),
                    }
                }
                22 => {
                    let kind = r.pick(&[0, 1, 2, 3, 9, -1]);
                    let mut rv = 0.0;
                    let mut iv = 0;
                    let mut sv: *const c_char = null();
                    match r.below(5) {
                        0 => (api.get_status)(
                            inst.c,
                            kind,
                            if null_arrays { null_mut() } else { &mut iv },
                        ),
                        1 => (api.get_real_status)(
                            inst.c,
                            kind,
                            if null_arrays { null_mut() } else { &mut rv },
                        ),
                        2 => (api.get_integer_status)(inst.c, kind, &mut iv),
                        3 => (api.get_boolean_status)(
                            inst.c,
                            kind,
                            if null_arrays { null_mut() } else { &mut iv },
                        ),
                        _ => (api.get_string_status)(inst.c, kind, &mut sv),
                    }
                }
                _ => {
                    // huge count: must be refused before any pointer is read
                    let vr = [0u32];
                    let mut out = [0.0];
                    (api.get_real)(inst.c, vr.as_ptr(), 1 << 30, out.as_mut_ptr())
                }
            }
        };
        assert!(
            (0..=5).contains(&status),
            "seed {seed}, call {step} (kind {what}): status {status}"
        );
        if status >= WARNING {
            let after = inst.log.messages.all().len();
            assert!(
                after > before,
                "seed {seed}, call {step} (kind {what}): status {status} without a log line"
            );
        }
    }
    // The instance stays usable after Reset (or, after a panic or fatal error, a new one is).
    // SAFETY: live component; states made by it.
    unsafe {
        for mut s in states.drain(..) {
            (api.free_fmu_state)(inst.c, &mut s);
        }
        if (api.reset)(inst.c) != OK {
            inst = Inst::new(&f.api, "after fatal", &guid, "", false).unwrap();
        }
    }
    inst.init(0.0, None);
    assert_eq!(
        inst.step(0.0, 0.01),
        OK,
        "seed {seed}: not usable after Reset: {}",
        inst.log.messages.last()
    );
}

#[test]
fn random_call_sequences_never_crash_and_always_explain() {
    let fmus = [
        load("GlueProbe", true),
        load("ClogContact", false),
        load("LeachateRobot", false),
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
    for &seed in &seeds {
        let f = &fmus[(seed % 3) as usize];
        sequence(f, seed, 40);
    }
    eprintln!("{} random sequences of 40 calls passed", seeds.len());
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
    for id in ["LeachateRobot", "ClogContact"] {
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
