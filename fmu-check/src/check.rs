//! The checks and their report. Each check runs inside `catch_unwind`, so a failed
//! expectation (or a Rust-side panic it causes) becomes a finding, not an abort. A
//! crash inside the FMU's own code still ends the process: that is a finding too, and
//! the last check named on stderr is the one that caused it.
use crate::child::{fuzz, is_fmi3, Fuzzer};
use crate::host::*;
use crate::report::{finding, run, run_robustness};
pub use crate::report::{Class, Finding, Options, Report};
use model_description::{Causality, ModelDescription, VariableKind};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;

fn expect(what: &str, got: Status, want: Status, i: &Inst) -> Result<(), String> {
    if got == want {
        Ok(())
    } else {
        Err(format!(
            "{what} returned {}, expected {} (the FMU's last message: '{}')",
            crate::report::status_name(got, false),
            crate::report::status_name(want, false),
            i.log.messages.last()
        ))
    }
}

/// A NULL instance as a finding, with what the FMU logged.
fn null_instance(said: Vec<Line>) -> String {
    let said: Vec<String> = said.into_iter().map(|l| l.3).collect();
    format!(
        "fmi2Instantiate returned NULL for a valid call (FMI 2.0.4 §2.1.5); the FMU said {}",
        crate::report::said_text(&said)
    )
}

/// The Real outputs' value references.
fn outputs(md: &ModelDescription) -> Vec<u32> {
    md.model_variables
        .variables
        .iter()
        .filter(|v| v.causality() == Causality::Output && matches!(v.kind, VariableKind::Real(_)))
        .map(|v| v.value_reference)
        .collect()
}

struct Experiment {
    start: f64,
    h: f64,
}

fn experiment(md: &ModelDescription) -> Experiment {
    let de = md.default_experiment.as_ref();
    let start = de.and_then(|d| d.start_time.map(|x| x.0)).unwrap_or(0.0);
    let h = de
        .and_then(|d| d.step_size.map(|x| x.0))
        .filter(|h| *h > 0.0)
        .unwrap_or(0.01);
    Experiment { start, h }
}

/// Instantiates, initialises and runs `steps` steps; the output bits after each.
fn trajectory(
    api: &Api,
    guid: &str,
    res: &str,
    e: &Experiment,
    outs: &[u32],
    steps: usize,
) -> Result<Vec<u64>, String> {
    let i = Inst::new(api, "run", guid, res, false).map_err(null_instance)?;
    init(&i, e)?;
    steps_from(&i, e, 0, steps, outs)
}

fn init(i: &Inst, e: &Experiment) -> Result<(), String> {
    expect("fmi2SetupExperiment", i.setup(e.start, None), OK, i)?;
    expect("fmi2EnterInitializationMode", i.enter_init(), OK, i)?;
    expect("fmi2ExitInitializationMode", i.exit_init(), OK, i)
}

fn steps_from(
    i: &Inst,
    e: &Experiment,
    from: usize,
    n: usize,
    outs: &[u32],
) -> Result<Vec<u64>, String> {
    let mut bits = Vec::new();
    for k in from..from + n {
        let t = e.start + k as f64 * e.h;
        expect(&format!("fmi2DoStep at t = {t}"), i.step(t, e.h), OK, i)?;
        let (s, v) = i.get_reals(outs);
        expect("fmi2GetReal of the outputs", s, OK, i)?;
        bits.extend(v.iter().map(|x| x.to_bits()));
    }
    Ok(bits)
}

/// The number of steps after which the FMU ends the run itself (fmi2DoStep returns
/// fmi2Discard and fmi2GetBooleanStatus(fmi2Terminated) says true), if it does within `n`.
/// Any other failure is left to the checks to report.
fn ends_after(api: &Api, guid: &str, res: &str, e: &Experiment, n: usize) -> Option<usize> {
    let i = Inst::new(api, "probe", guid, res, false).ok()?;
    init(&i, e).ok()?;
    for k in 0..n {
        match i.step(e.start + k as f64 * e.h, e.h) {
            OK | WARNING => {}
            DISCARD => return (i.terminated() == (OK, 1)).then_some(k),
            _ => return None,
        }
    }
    None
}

/// Runs every check on the FMU at `path`.
pub fn check(path: &Path, o: &Options) -> Report {
    let mut report = Report {
        fmu: path.display().to_string(),
        model_name: String::new(),
        guid: String::new(),
        findings: Vec::new(),
    };
    let fail = |report: &mut Report, check: &str, detail: String| {
        report.findings.push(finding(check, Err(detail)))
    };
    if is_fmi3(path) {
        let (name, token) = crate::check3::check3(path, o, &mut report.findings);
        report.model_name = name;
        report.guid = token;
        return report;
    }
    let u = match Unpacked::open(path) {
        Ok(u) => u,
        Err(e) => {
            fail(&mut report, "unpack", e);
            return report;
        }
    };
    let md = u.description();
    report.model_name = md.model_name.clone();
    report.guid = md.guid.clone();
    let guid = md.guid.clone();
    let res = u.resource_uri();
    let outs = outputs(&md);
    let e = experiment(&md);
    let findings = &mut report.findings;

    let xml = u.xml();
    run(findings, "description rules", || {
        // the exporter's rules, and the schema's nesting read from the standard here
        let mut problems = crate::schema::misplaced_elements(&xml);
        problems.extend(model_description::rules::check(&md));
        if problems.is_empty() {
            Ok(format!(
                "{} variables, no rule violated",
                md.model_variables.variables.len()
            ))
        } else {
            Err(problems.join("; "))
        }
    });
    // a missing or unloadable binary, or a missing function, ends the check here
    let api = match Api::try_load(&u.library()) {
        Ok(a) => a,
        Err(e) => {
            fail(&mut report, "binary", e);
            return report;
        }
    };
    let api = &api;
    // an FMU that ends the run itself (fmi2Discard with fmi2Terminated, FMI 2.0.4 §4.2.3)
    // is run to its end only: every check that steps twice as far fits before it (under
    // --strict too: ending a run is correct use, not a refusal)
    let ends_after = ends_after(api, &guid, &res, &e, 2 * o.steps);
    let steps = match ends_after {
        Some(k) => o.steps.min(k / 2).max(1),
        None => o.steps,
    };
    let ends = ends_after
        .map(|k| format!(" (it ends the run itself after {k} steps)"))
        .unwrap_or_default();

    run(findings, "version and platform", || {
        // SAFETY: both return static strings per the standard.
        let (v, p) = unsafe {
            (
                std::ffi::CStr::from_ptr((api.get_version)())
                    .to_string_lossy()
                    .into_owned(),
                std::ffi::CStr::from_ptr((api.get_types_platform)())
                    .to_string_lossy()
                    .into_owned(),
            )
        };
        if v == "2.0" && p == "default" {
            Ok(format!("fmi2GetVersion {v}, fmi2GetTypesPlatform {p}"))
        } else {
            Err(format!("fmi2GetVersion '{v}', fmi2GetTypesPlatform '{p}'"))
        }
    });
    run(findings, "life-cycle", || {
        let i = Inst::new(api, "life", &guid, &res, false).map_err(null_instance)?;
        init(&i, &e)?;
        steps_from(&i, &e, 0, steps, &outs)?;
        // SAFETY: live component.
        expect("fmi2Terminate", unsafe { (api.terminate)(i.c) }, OK, &i)?;
        Ok(format!(
            "instantiate, initialise, {steps} steps of {} s, terminate{ends}",
            e.h
        ))
    });
    run_robustness(findings, "debug logging off", || {
        let i = Inst::new(api, "quiet", &guid, &res, false).map_err(null_instance)?;
        init(&i, &e)?;
        steps_from(&i, &e, 0, steps.min(10), &outs)?;
        let said = i.log.messages.all();
        // messages with a status above fmi2OK may be shown by the host (FMI 2.0.4 §2.1.3)
        let info: Vec<String> = said
            .iter()
            .filter(|l| l.1 == OK)
            .map(|l| l.3.clone())
            .collect();
        if info.is_empty() {
            Ok(format!(
                "instantiated with loggingOn = fmi2False, initialised and stepped {} times: no information message",
                steps.min(10)
            ))
        } else {
            Err(format!(
                "with loggingOn = fmi2False the FMU logged {} information messages, the first '{}' (FMI 2.0.4 §2.1.5: the logger should only be called for the categories enabled)",
                info.len(),
                info[0]
            ))
        }
    });
    run(findings, "wrong GUID refused", || {
        match Inst::new(
            api,
            "wrong",
            "{00000000-0000-0000-0000-000000000000}",
            &res,
            false,
        ) {
            Ok(_) => Err("fmi2Instantiate accepted a GUID of another FMU".into()),
            Err(log) if log.is_empty() => Ok("NULL component (no message logged)".into()),
            Err(log) => Ok(format!("NULL component: '{}'", log[0].3)),
        }
    });
    run_robustness(findings, "illegal call sequence", || {
        let i = Inst::new(api, "early", &guid, &res, false).map_err(null_instance)?;
        expect(
            "fmi2DoStep before initialisation",
            i.step(e.start, e.h),
            ERROR,
            &i,
        )?;
        expect(
            "fmi2ExitInitializationMode before entering it",
            i.exit_init(),
            ERROR,
            &i,
        )?;
        Ok("doStep and exitInitializationMode before initialisation: fmi2Error".into())
    });
    run_robustness(findings, "bad arguments", || {
        let i = Inst::new(api, "bad", &guid, &res, false).map_err(null_instance)?;
        init(&i, &e)?;
        let unknown = md
            .model_variables
            .variables
            .iter()
            .map(|v| v.value_reference)
            .max()
            .unwrap_or(0)
            + 1000;
        let (s, _) = i.get_reals(&[unknown]);
        expect(
            &format!("fmi2GetReal(vr = {unknown}, unknown)"),
            s,
            ERROR,
            &i,
        )?;
        let mut out = [0.0; 2];
        // SAFETY: a NULL vr array with a count of 2: the FMU must refuse it unread.
        let s = unsafe { (api.get_real)(i.c, std::ptr::null(), 2, out.as_mut_ptr()) };
        expect("fmi2GetReal(vr = NULL, nvr = 2)", s, ERROR, &i)?;
        expect("fmi2DoStep(h = -h)", i.step(e.start, -e.h), ERROR, &i)?;
        expect("fmi2DoStep(h = NaN)", i.step(e.start, f64::NAN), ERROR, &i)?;
        if let Some(&y) = outs.first() {
            expect("fmi2SetReal on an output", i.set_real(y, 1.0), ERROR, &i)?;
            let mut n = 0;
            // SAFETY: arrays of length 1.
            let s = unsafe { (api.get_integer)(i.c, &y, 1, &mut n) };
            expect("fmi2GetInteger on a Real", s, ERROR, &i)?;
        }
        let s = i.step(e.start, e.h);
        if s == ERROR && !o.strict {
            // after fmi2Error the standard lets an instance keep its error state
            return Ok("unknown and mistyped references, NULL arrays, negative and NaN steps, outputs set: fmi2Error; the instance then keeps its error state (the standard allows it; --strict does not)".into());
        }
        expect("a valid step after the refusals", s, OK, &i)?;
        Ok("unknown and mistyped references, NULL arrays, negative and NaN steps, outputs set: fmi2Error, and the instance steps on".into())
    });
    let reference = catch_unwind(AssertUnwindSafe(|| {
        trajectory(api, &guid, &res, &e, &outs, 2 * steps)
    }))
    .unwrap_or_else(|_| Err("panic".into()));
    let real_inputs: Vec<(u32, String)> = md
        .model_variables
        .variables
        .iter()
        .filter(|v| v.causality() == Causality::Input && matches!(v.kind, VariableKind::Real(_)))
        .map(|v| (v.value_reference, v.name.clone()))
        .collect();
    // an input's start value (0 without one)
    let start_of = |vr: u32| -> f64 {
        md.model_variables
            .variables
            .iter()
            .find(|v| v.value_reference == vr)
            .and_then(|v| match &v.kind {
                VariableKind::Real(r) => r.start.map(|x| x.0),
                _ => None,
            })
            .unwrap_or(0.0)
    };
    if !real_inputs.is_empty() {
        run_robustness(findings, "non-finite inputs", || {
            let r = reference.clone()?;
            let i = Inst::new(api, "nan", &guid, &res, true).map_err(null_instance)?;
            init(&i, &e)?;
            let mut refused = 0;
            for (vr_in, name) in real_inputs.iter().take(50) {
                for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    i.log.messages.clear();
                    let s = i.set_real(*vr_in, x);
                    if s == OK {
                        // accepted: the FMU must then not step on silently with NaN outputs
                        let st = i.step(e.start, e.h);
                        let (_, y) = i.get_reals(&outs);
                        if !(st == OK && y.iter().any(|y| !y.is_finite())) {
                            return Ok(format!(
                                "fmi2SetReal({name} = {x}) is accepted; the next fmi2DoStep returned {} and no non-finite output",
                                crate::report::status_name(st, false)
                            ));
                        }
                        // a non-finite output may be the input itself (y = u is a model):
                        // with the input finite again, the outputs must be too, else the
                        // value went on silently into the model's state
                        let back = start_of(*vr_in);
                        let s2 = i.set_real(*vr_in, back);
                        let st2 = i.step(e.start + e.h, e.h);
                        let (_, y2) = i.get_reals(&outs);
                        return if s2 == OK && st2 == OK && y2.iter().any(|y| !y.is_finite()) {
                            Err(format!(
                                "fmi2SetReal({name} = {x}) returned fmi2OK, and so did the next fmi2DoStep, with a non-finite output; with {name} = {back} again the outputs stay non-finite: the value went into the model's state unchecked"
                            ))
                        } else {
                            Ok(format!(
                                "fmi2SetReal({name} = {x}) is accepted and passed to an output, which is finite again once {name} is"
                            ))
                        };
                    }
                    if i.log.messages.all().is_empty() {
                        return Err(format!(
                            "fmi2SetReal({name} = {x}) returned {s} without a log message"
                        ));
                    }
                    refused += 1;
                }
            }
            // every refusal must have changed nothing: the run equals a fresh one (or, as
            // the standard allows, the instance keeps its error state and refuses to step)
            let after = match steps_from(&i, &e, 0, 2 * steps, &outs) {
                Err(m)
                    if !o.strict
                        && m.starts_with(&format!(
                            "fmi2DoStep at t = {} returned fmi2Error",
                            e.start
                        )) =>
                {
                    return Ok(format!(
                        "{refused} non-finite input values refused with a message; the instance then keeps its error state (the standard allows it; --strict does not)"
                    ));
                }
                r => r?,
            };
            if after == r {
                Ok(format!(
                    "{refused} non-finite input values refused with a message; the run after them equals a fresh one bit for bit"
                ))
            } else {
                Err(
                    "refused non-finite inputs changed the run: it differs from a fresh instance's"
                        .into(),
                )
            }
        });
    }
    run(findings, "reset and rerun", || {
        let r = reference.clone()?;
        let i = Inst::new(api, "reset", &guid, &res, false).map_err(null_instance)?;
        init(&i, &e)?;
        steps_from(&i, &e, 0, steps, &outs)?;
        // SAFETY: live component.
        expect("fmi2Reset", unsafe { (api.reset)(i.c) }, OK, &i)?;
        init(&i, &e)?;
        let again = steps_from(&i, &e, 0, 2 * steps, &outs)?;
        if again == r {
            Ok(format!(
                "{} steps after fmi2Reset equal a fresh run bit for bit",
                2 * steps
            ))
        } else {
            Err("the run after fmi2Reset differs from a fresh instance's".into())
        }
    });
    if md.co_simulation.can_get_and_set_fmu_state {
        run(findings, "state save and restore", || {
            let r = reference.clone()?;
            let i = Inst::new(api, "state", &guid, &res, false).map_err(null_instance)?;
            init(&i, &e)?;
            steps_from(&i, &e, 0, steps, &outs)?;
            let s = i.get_state();
            let first = steps_from(&i, &e, steps, steps, &outs)?;
            expect("fmi2SetFMUstate", i.set_state(s), OK, &i)?;
            let second = steps_from(&i, &e, steps, steps, &outs)?;
            i.free_state(s);
            let tail = &r[r.len() / 2..];
            if first == second && first == tail {
                Ok(format!("{steps} steps after a restore repeat bit for bit"))
            } else {
                Err("the steps after fmi2SetFMUstate differ from those before it".into())
            }
        });
    }
    if md.co_simulation.can_serialize_fmu_state {
        run(findings, "state serialisation", || {
            let r = reference.clone()?;
            let i = Inst::new(api, "ser", &guid, &res, false).map_err(null_instance)?;
            init(&i, &e)?;
            steps_from(&i, &e, 0, steps, &outs)?;
            let s = i.get_state();
            let blob = i.serialize(s);
            i.free_state(s);
            let j = Inst::new(api, "fresh", &guid, &res, false).map_err(null_instance)?;
            init(&j, &e)?;
            let (st, s2) = j.deserialize(&blob);
            expect("fmi2DeSerializeFMUstate", st, OK, &j)?;
            expect("fmi2SetFMUstate (deserialised)", j.set_state(s2), OK, &j)?;
            let after = steps_from(&j, &e, steps, steps, &outs)?;
            j.free_state(s2);
            let mut damaged = blob.clone();
            let k = damaged.len() / 2;
            damaged[k] ^= 0x40;
            let (st, s3) = j.deserialize(&damaged);
            if st == OK {
                j.free_state(s3);
            }
            let refused = if st == OK {
                "; a blob with one flipped byte was accepted (no integrity check)"
            } else {
                ""
            };
            if after == r[r.len() / 2..] {
                Ok(format!(
                    "a {}-byte state continues bit for bit in another instance{refused}",
                    blob.len()
                ))
            } else {
                Err("a deserialised state does not continue like the original".into())
            }
        });
    }
    run(findings, "two interleaved instances", || {
        let r = reference.clone()?;
        let a = Inst::new(api, "a", &guid, &res, false).map_err(null_instance)?;
        let b = Inst::new(api, "b", &guid, &res, false).map_err(null_instance)?;
        init(&a, &e)?;
        init(&b, &e)?;
        let (mut ra, mut rb) = (Vec::new(), Vec::new());
        for k in 0..2 * steps {
            ra.extend(steps_from(&a, &e, k, 1, &outs)?);
            rb.extend(steps_from(&b, &e, k, 1, &outs)?);
        }
        if ra == r && rb == r {
            Ok("two instances stepped alternately each equal a lone run".into())
        } else {
            Err("instances stepped side by side influence each other".into())
        }
    });
    if !md.co_simulation.can_be_instantiated_only_once_per_process {
        run(findings, "one instance per thread", || {
            let r = reference.clone()?;
            let results: Vec<Result<Vec<u64>, String>> = std::thread::scope(|sc| {
                let hs: Vec<_> = (0..2)
                    .map(|_| sc.spawn(|| trajectory(api, &guid, &res, &e, &outs, 2 * steps)))
                    .collect();
                hs.into_iter()
                    .map(|h| h.join().unwrap_or_else(|_| Err("panic".into())))
                    .collect()
            });
            for x in results {
                if x? != r {
                    return Err("an instance on its own thread differs from a serial run".into());
                }
            }
            Ok("two threads, one instance each, equal the serial run".into())
        });
    }
    if o.sequences > 0 {
        let dir = u.dir.path();
        run(findings, "random call sequences", || {
            fuzz(path, dir, o, Fuzzer::Cs)
        });
        if md.model_exchange.is_some() && api.me.is_some() {
            run(findings, "Model Exchange random call sequences", || {
                fuzz(path, dir, o, Fuzzer::Me)
            });
        }
    }
    report
}
