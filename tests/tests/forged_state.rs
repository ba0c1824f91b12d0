//! Forged FMU states, as a hostile host would make them: valid blobs of both shipped
//! FMUs, taken at several points of a run, with payload bytes flipped or overwritten
//! (NaN, ±Inf, −1, 0, ±1e300, random bytes) and the SHA-256 recomputed, so that only
//! validation stands between the bytes and the instance. Each mutant is decoded,
//! restored, read back and stepped.
//!
//! Asserted: no restored instance holds a value a set would refuse (a non-finite Real;
//! an input or parameter outside its declared [min, max]; a String above the limit);
//! no call returns fmi2Fatal (no panic reaches the host); a refused restore leaves the
//! instance stepping bit-identically like an untouched twin.
//!
//! `FORGED_MUTANTS=n` mutants per model (default 3000; `make forged-states` runs 20 000);
//! `FORGED_SEED=s` changes the seed.
use fmu_src::MAX_STRING_BYTES;
use integration_tests::fuzz::Rng;
use integration_tests::state_blob::{payload_span, reseal};
use integration_tests::*;
use model_description::{Causality, VariableKind};
use std::ffi::{c_char, c_int, CStr};

const SPECIALS: [f64; 9] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    -1.0,
    0.0,
    1e300,
    -1e300,
    1.0,
    -1e-300,
];

/// One mutant of `blob`: which kind of damage, and the damaged, re-sealed blob.
fn mutate(blob: &[u8], rng: &mut Rng) -> (&'static str, Vec<u8>) {
    let (a, b) = payload_span(blob);
    let n = b - a;
    let mut m = blob.to_vec();
    let kind = match rng.below(6) {
        0 => {
            let i = a + rng.below(n as u64) as usize;
            m[i] ^= 1 << rng.below(8);
            "bit flip"
        }
        1 | 2 => {
            // overwrite 8 bytes that read as an ordinary float (a likely f64 field)
            let plausible: Vec<usize> = (a..b.saturating_sub(8))
                .filter(|&i| {
                    let x = f64::from_le_bytes(m[i..i + 8].try_into().unwrap());
                    x.is_finite() && x != 0.0 && (1e-12..1e12).contains(&x.abs())
                })
                .collect();
            let i = if plausible.is_empty() || rng.below(4) == 0 {
                a + rng.below(n.saturating_sub(8).max(1) as u64) as usize
            } else {
                plausible[rng.below(plausible.len() as u64) as usize]
            };
            let x = SPECIALS[rng.below(SPECIALS.len() as u64) as usize];
            let end = (i + 8).min(b);
            m[i..end].copy_from_slice(&x.to_le_bytes()[..end - i]);
            "float overwritten"
        }
        3 => {
            let i = a + rng.below(n as u64) as usize;
            m[i] = [0u8, 1, 2, 0x7f, 0x80, 0xff][rng.below(6) as usize];
            "byte overwritten"
        }
        4 => {
            let i = a + rng.below(n as u64) as usize;
            m[i] = rng.next_u64() as u8;
            "random byte"
        }
        _ => {
            // a few random bytes inserted or removed
            let i = a + rng.below(n as u64) as usize;
            if rng.below(2) == 0 {
                m.remove(i);
            } else {
                m.insert(i, rng.next_u64() as u8);
            }
            "length changed"
        }
    };
    (kind, reseal(m))
}

struct Model {
    id: &'static str,
    u: Unpacked,
}

/// A variable of the description, with whether a host may set it (input or parameter).
struct Var {
    vr: u32,
    name: String,
    kind: VariableKind,
    settable: bool,
}

fn variables(u: &Unpacked) -> Vec<Var> {
    u.description()
        .model_variables
        .variables
        .iter()
        .map(|v| Var {
            vr: v.value_reference,
            name: v.name.clone(),
            kind: v.kind.clone(),
            settable: matches!(v.causality(), Causality::Input | Causality::Parameter),
        })
        .collect()
}

/// Reads every variable and returns what a set would refuse (an input or parameter out
/// of range or not finite; with `outputs`, any Real not finite), or `Ok(false)` when the
/// instance cannot be read in its state. Outputs are only judged after a completed
/// initialisation: in initialisation mode they are computed from the accepted values, and
/// fmi2ExitInitializationMode refuses non-finite ones, as for an instance never restored.
fn forbidden_value(i: &Inst, vars: &[Var], outputs: bool) -> Result<bool, String> {
    for v in vars {
        match &v.kind {
            VariableKind::Real(r) => {
                let (s, x) = i.get_reals(&[v.vr]);
                if s != OK {
                    return Ok(false);
                }
                let x = x[0];
                if (v.settable || outputs) && !x.is_finite() {
                    return Err(format!("{} = {x}", v.name));
                }
                let lo = r.min.as_ref().map_or(f64::NEG_INFINITY, |m| m.0);
                let hi = r.max.as_ref().map_or(f64::INFINITY, |m| m.0);
                if v.settable && !(lo..=hi).contains(&x) {
                    return Err(format!("{} = {x} outside [{lo}, {hi}]", v.name));
                }
            }
            VariableKind::Integer(n) => {
                let mut x: c_int = 0;
                // SAFETY: arrays of length 1.
                let s = unsafe { (i.api.get_integer)(i.c, &v.vr, 1, &mut x) };
                if s != OK {
                    return Ok(false);
                }
                let lo = n.min.unwrap_or(i32::MIN);
                let hi = n.max.unwrap_or(i32::MAX);
                if v.settable && !(lo..=hi).contains(&x) {
                    return Err(format!("{} = {x} outside [{lo}, {hi}]", v.name));
                }
            }
            VariableKind::String(_) => {
                let mut p: *const c_char = std::ptr::null();
                // SAFETY: arrays of length 1; the string stays valid until the next call.
                let s = unsafe { (i.api.get_string)(i.c, &v.vr, 1, &mut p) };
                if s != OK {
                    return Ok(false);
                }
                // SAFETY: a NUL-terminated string from the FMU.
                let len = unsafe { CStr::from_ptr(p) }.to_bytes().len();
                if len > MAX_STRING_BYTES {
                    return Err(format!("{}: a String of {len} bytes", v.name));
                }
            }
            // the shipped FMUs have none (the exporter writes no Enumeration)
            VariableKind::Boolean(_) | VariableKind::Enumeration(_) => {}
        }
    }
    Ok(true)
}

/// Every Real's bits, for twin comparisons.
fn all_reals(i: &Inst, vars: &[Var]) -> Vec<u64> {
    let vrs: Vec<u32> = vars
        .iter()
        .filter(|v| matches!(v.kind, VariableKind::Real(_)))
        .map(|v| v.vr)
        .collect();
    let (s, x) = i.get_reals(&vrs);
    assert_eq!(s, OK, "{}", i.log.messages.last());
    x.iter().map(|v| v.to_bits()).collect()
}

fn last_time(i: &Inst) -> Option<f64> {
    let mut t = 0.0;
    // SAFETY: live component, writable f64 (kind 2 = fmi2LastSuccessfulTime).
    (unsafe { (i.api.get_real_status)(i.c, 2, &mut t) } == OK).then_some(t)
}

/// Valid blobs of `m` at several points of a run, each with the time it was taken at
/// (`None`: before initialisation).
fn base_points(m: &Model, api: &Api) -> Vec<(String, Vec<u8>, Option<f64>)> {
    let i = Inst::new(api, "base", &m.u.guid(), "", false).unwrap();
    let mut out = Vec::new();
    let mut take = |label: &str, t: Option<f64>| {
        let s = i.get_state();
        out.push((label.to_string(), i.serialize(s), t));
        i.free_state(s);
    };
    take("instantiated", None);
    i.init(0.0, None);
    take("t = 0", Some(0.0));
    let h = 0.01;
    let mut t = 0.0;
    let run_to = |i: &Inst, t_end: f64, t: &mut f64| {
        while *t < t_end - 1e-9 {
            assert_eq!(i.step(*t, h), OK, "{}", i.log.messages.last());
            *t += h;
        }
    };
    match m.id {
        "LeachateRobot" => {
            run_to(&i, 0.5, &mut t);
            take("t = 0.5 s", Some(t));
            assert_eq!(i.set_real(m.u.vr("F_tool.x"), 200.0), OK);
            run_to(&i, 2.0, &mut t);
            take("t = 2 s, 200 N on the tool", Some(t));
        }
        _ => {
            let x_clog = i.get_real(m.u.vr("x_clog"));
            assert_eq!(i.set_real(m.u.vr("x_tip"), x_clog + 0.5e-3), OK);
            run_to(&i, 0.3, &mut t);
            take("in contact", Some(t));
            assert_eq!(i.set_real(m.u.vr("x_tip"), x_clog + 2e-3), OK);
            run_to(&i, 0.6, &mut t);
            assert!(i.get_real(m.u.vr("breakthrough_time")) > 0.0, "not broken");
            take("broken through", Some(t));
        }
    }
    out
}

#[derive(Default, Debug)]
struct Tally {
    refused_decoding: usize,
    refused_validation: usize,
    refused_restore: usize,
    accepted_step_ok: usize,
    accepted_step_refused: usize,
    accepted_unreadable: usize,
}

fn fuzz(id: &'static str, mutants: usize, seed: u64) -> Tally {
    let m = Model {
        id,
        u: Unpacked::new(id),
    };
    let api = Api::load(&m.u.library());
    let vars = variables(&m.u);
    let points = base_points(&m, &api);
    let victim = Inst::new(&api, "victim", &m.u.guid(), "", false).unwrap();
    let twin = Inst::new(&api, "twin", &m.u.guid(), "", false).unwrap();
    let mut rng = Rng(seed);
    let mut tally = Tally::default();
    for (p, (label, blob, t)) in points.iter().enumerate() {
        // the untouched twin: restored from the valid blob, stepped once
        let (st, base) = twin.deserialize(blob);
        assert_eq!(st, OK, "{id} {label}: {}", twin.log.messages.last());
        let twin_after = t.map(|t| {
            assert_eq!(twin.set_state(base), OK, "{}", twin.log.messages.last());
            assert_eq!(twin.step(t, 0.01), OK, "{}", twin.log.messages.last());
            all_reals(&twin, &vars)
        });
        let (st, victim_base) = victim.deserialize(blob);
        assert_eq!(st, OK);
        let share = mutants / points.len() + usize::from(p < mutants % points.len());
        for k in 0..share {
            let (kind, forged) = mutate(blob, &mut rng);
            assert_eq!(victim.set_state(victim_base), OK, "{id} {label}");
            let (ds, s) = victim.deserialize(&forged);
            assert_ne!(
                ds,
                FATAL,
                "{id} {label} mutant {k} ({kind}): {}",
                victim.log.messages.last()
            );
            let restored = if ds == OK {
                let rs = victim.set_state(s);
                victim.free_state(s);
                assert_ne!(rs, FATAL, "{id} {label} mutant {k} ({kind})");
                if rs != OK {
                    tally.refused_restore += 1;
                }
                rs == OK
            } else {
                let msg = victim.log.messages.last();
                assert!(
                    msg.contains("fmi2DeSerializeFMUstate"),
                    "{id}: a refusal without a message"
                );
                if msg.contains("the state is refused") {
                    tally.refused_validation += 1;
                } else {
                    tally.refused_decoding += 1;
                }
                false
            };
            if restored {
                // a state before initialisation is read in initialisation mode
                let initialised = last_time(&victim).is_some();
                let mut readable = forbidden_value(&victim, &vars, initialised);
                if readable == Ok(false) && victim.enter_init() == OK {
                    readable = forbidden_value(&victim, &vars, false);
                }
                match readable {
                    Err(what) => panic!(
                        "{id} {label} mutant {k} ({kind}): a forged state was accepted holding {what}"
                    ),
                    Ok(false) => tally.accepted_unreadable += 1,
                    Ok(true) => {
                        let s = match last_time(&victim) {
                            Some(t) => victim.step(t, 0.01),
                            None => victim.step(t.unwrap_or(0.0), 0.01),
                        };
                        assert_ne!(s, FATAL, "{id} {label} mutant {k} ({kind}): {}", victim.log.messages.last());
                        if s == OK {
                            tally.accepted_step_ok += 1;
                            assert_eq!(forbidden_value(&victim, &vars, true), Ok(true));
                        } else {
                            tally.accepted_step_refused += 1;
                        }
                    }
                }
            } else if let (Some(t), Some(expected)) = (t, &twin_after) {
                // refused: the victim is what it was, and steps like the twin
                assert_eq!(
                    victim.step(*t, 0.01),
                    OK,
                    "{id} {label}: {}",
                    victim.log.messages.last()
                );
                assert_eq!(
                    &all_reals(&victim, &vars),
                    expected,
                    "{id} {label} mutant {k} ({kind}): a refused restore changed the instance"
                );
            }
        }
        victim.free_state(victim_base);
        twin.free_state(base);
    }
    tally
}

fn settings() -> (usize, u64) {
    let n = std::env::var("FORGED_MUTANTS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3000);
    let seed = std::env::var("FORGED_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x5eed);
    (n, seed)
}

fn check(id: &'static str) {
    let (n, seed) = settings();
    let t0 = std::time::Instant::now();
    let tally = fuzz(id, n, seed);
    eprintln!(
        "{id}: {n} forged states in {:.1} s: {tally:?}",
        t0.elapsed().as_secs_f64()
    );
    let total = tally.refused_decoding
        + tally.refused_validation
        + tally.refused_restore
        + tally.accepted_step_ok
        + tally.accepted_step_refused
        + tally.accepted_unreadable;
    assert_eq!(total, n);
    // the mutants must reach validation, not only the decoder, or the test proves little
    assert!(
        tally.refused_validation + tally.refused_restore + tally.accepted_step_ok > n / 10,
        "{id}: too few mutants decoded: {tally:?}"
    );
}

#[test]
fn forged_robot_states_never_put_a_refused_value_into_an_instance() {
    check("LeachateRobot");
}

#[test]
fn forged_clog_states_never_put_a_refused_value_into_an_instance() {
    check("ClogContact");
}
