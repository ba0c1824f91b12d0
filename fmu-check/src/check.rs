//! The checks and their report. Each check runs inside `catch_unwind`, so a failed
//! expectation (or a Rust-side panic it causes) becomes a finding, not an abort. A
//! crash inside the FMU's own code still ends the process: that is a finding too, and
//! the last check named on stderr is the one that caused it.
use crate::fuzz::{self, Fmu};
use crate::host::*;
use model_description::{Causality, ModelDescription, VariableKind};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;

/// One result: which check, whether the FMU behaved as the standard asks, and what it did.
#[derive(Debug, Clone)]
pub struct Finding {
    pub check: String,
    /// The check passed (`class == Class::Pass`).
    pub passed: bool,
    pub class: Class,
    pub detail: String,
}

/// How a check ended.
///
/// A *deviation* breaks a rule the standard sets for an FMU that is used as the standard
/// says: a valid call refused, a wrong flag, a wrong or unrepeatable result, a crash. A
/// *robustness* finding is the FMU's answer to a use the standard itself calls wrong and
/// whose outcome it leaves open: a call accepted in a state the standard does not allow it
/// in, a bad argument taken, an instance that stays in its error state after an error (FMI
/// 2.0 §2.1.3 and FMI 3.0 §2.3.1 let it: the host must reset or free it), a refusal without
/// a message. This project's own FMUs are held to both (`Report::problems`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Class {
    Pass,
    Deviation,
    Robustness,
    /// The FMU uses a feature fmu-check cannot exercise: nothing was checked.
    NotChecked,
}

/// Marks a check's failure detail as a robustness finding ([`Class::Robustness`]).
pub(crate) const ROBUSTNESS: &str = "[robustness] ";
/// Marks a check's failure detail as [`Class::NotChecked`].
pub(crate) const NOT_CHECKED: &str = "[not checked] ";

/// `detail` marked as a robustness finding (once).
pub(crate) fn robustness(detail: impl Into<String>) -> String {
    let d = detail.into();
    if d.starts_with(ROBUSTNESS) {
        d
    } else {
        format!("{ROBUSTNESS}{d}")
    }
}

/// The failures of several sequences as one detail: a robustness finding when every one
/// of them is, else a deviation (each entry keeps its own mark).
pub(crate) fn joined(failures: &[String]) -> String {
    let all_robust = failures.iter().all(|f| f.starts_with(ROBUSTNESS));
    let text = failures.join(" | ");
    if all_robust {
        robustness(text)
    } else {
        text
    }
}

/// One failed sequence as a detail, its mark (if any) kept in front.
pub(crate) fn at_seed(seed: u64, step: usize, msg: &str, trace: &[String]) -> String {
    let (robust, rest) = match msg.strip_prefix(ROBUSTNESS) {
        Some(r) => (true, r),
        None => (false, msg),
    };
    let s = format!(
        "seed {seed}, call {step}: {rest} (calls: {})",
        trace.join(", ")
    );
    if robust {
        robustness(s)
    } else {
        s
    }
}

/// How a status the reference life cycle did not predict is classed: taking a call that
/// is wrong in every state the instance may be in (`expected` holds only errors), or
/// refusing one after an earlier call of the sequence failed (`errored`, passed only under
/// this project's contract, where the reference does not model the error state the
/// standard allows), is the FMU's answer to wrong use; anything else is a deviation.
pub(crate) fn unexpected_is_robustness(status: Status, expected: &[Status], errored: bool) -> bool {
    let only_errors = !expected.is_empty() && expected.iter().all(|&s| s == ERROR || s == FATAL);
    (only_errors && (status == OK || status == WARNING)) || (status == ERROR && errored)
}

/// What to run.
#[derive(Debug, Clone)]
pub struct Options {
    /// Random call sequences (40 calls each).
    pub sequences: u64,
    pub seed: u64,
    /// Steps of the life-cycle and round-trip runs.
    pub steps: usize,
    /// Run the random sequences in a child process of this executable (`fmu-check
    /// --fuzz-child`), so an FMU that crashes the process is reported, with the call
    /// that crashed it, instead of ending the check.
    pub isolate: Option<std::path::PathBuf>,
    /// Libraries the child must preload (see [`crate::host::preload`]).
    pub preload: Vec<std::path::PathBuf>,
    /// Hold the FMU to this project's contract: a refused call leaves the instance as it
    /// was (without: it may also enter its error state, as the standard allows).
    pub strict: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            sequences: 1000,
            seed: 0,
            steps: 50,
            isolate: None,
            preload: Vec::new(),
            strict: false,
        }
    }
}

/// The whole report.
#[derive(Debug, Clone)]
pub struct Report {
    pub fmu: String,
    pub model_name: String,
    pub guid: String,
    pub findings: Vec<Finding>,
}

impl Report {
    fn count(&self, class: Class) -> usize {
        self.findings.iter().filter(|f| f.class == class).count()
    }
    /// Findings of class [`Class::Deviation`].
    pub fn deviations(&self) -> usize {
        self.count(Class::Deviation)
    }
    /// Findings of class [`Class::Robustness`].
    pub fn robustness_findings(&self) -> usize {
        self.count(Class::Robustness)
    }
    /// Checks that did not pass, whatever their class (the bar for this project's FMUs).
    pub fn problems(&self) -> usize {
        self.findings.iter().filter(|f| !f.passed).count()
    }

    pub fn text(&self) -> String {
        let mut s = format!(
            "fmu-check {}: {} ({})\n",
            self.fmu, self.model_name, self.guid
        );
        for f in &self.findings {
            s.push_str(&format!(
                "{} {:<28} {}\n",
                match f.class {
                    Class::Pass => "PASS",
                    Class::Deviation => "FAIL",
                    Class::Robustness => "WARN",
                    Class::NotChecked => "SKIP",
                },
                f.check,
                f.detail
            ));
        }
        s.push_str(&format!(
            "{} checks, {} deviations from the standard, {} robustness findings (wrong use the standard leaves open), {} not checked\n",
            self.findings.len(),
            self.deviations(),
            self.robustness_findings(),
            self.count(Class::NotChecked)
        ));
        s
    }

    pub fn json(&self) -> String {
        let findings: Vec<serde_json::Value> = self
            .findings
            .iter()
            .map(|f| {
                let class = match f.class {
                    Class::Pass => "pass",
                    Class::Deviation => "deviation",
                    Class::Robustness => "robustness",
                    Class::NotChecked => "not checked",
                };
                serde_json::json!({"check": f.check, "passed": f.passed, "class": class, "detail": f.detail})
            })
            .collect();
        serde_json::to_string_pretty(&serde_json::json!({
            "fmu": self.fmu,
            "modelName": self.model_name,
            "guid": self.guid,
            "deviations": self.deviations(),
            "robustness": self.robustness_findings(),
            "findings": findings,
        }))
        .unwrap_or_default()
    }
}

/// A check's outcome: `Ok(detail)` passed, `Err(detail)` a deviation.
pub(crate) type Outcome = Result<String, String>;

pub(crate) fn run(findings: &mut Vec<Finding>, name: &str, f: impl FnOnce() -> Outcome) {
    eprintln!("fmu-check: running {name}");
    let r = catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|p| {
        let what = p
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_else(|| "panic".into());
        Err(what)
    });
    let finding = finding(name, r);
    // as it happens, so a crash of the FMU later still leaves these on record
    eprintln!(
        "fmu-check: {} {name}: {}",
        if finding.passed { "PASS" } else { "FAIL" },
        finding.detail
    );
    findings.push(finding);
}

/// [`run`] for a check of wrong use (the standard leaves the FMU's answer open): its
/// failures are robustness findings.
pub(crate) fn run_robustness(findings: &mut Vec<Finding>, name: &str, f: impl FnOnce() -> Outcome) {
    run(findings, name, || f().map_err(robustness))
}

/// A check's outcome as a finding, its class read from the detail's mark.
pub(crate) fn finding(name: &str, r: Outcome) -> Finding {
    let (class, detail) = match r {
        Ok(d) => (Class::Pass, d),
        Err(d) => match (d.strip_prefix(ROBUSTNESS), d.strip_prefix(NOT_CHECKED)) {
            (Some(rest), _) => (Class::Robustness, rest.to_string()),
            (_, Some(rest)) => (Class::NotChecked, rest.to_string()),
            _ => (Class::Deviation, d),
        },
    };
    Finding {
        check: name.to_string(),
        passed: class == Class::Pass,
        class,
        detail,
    }
}

fn expect(what: &str, got: Status, want: Status, i: &Inst) -> Result<(), String> {
    if got == want {
        Ok(())
    } else {
        Err(format!(
            "{what} returned {got}, expected {want} (last message: '{}')",
            i.log.messages.last()
        ))
    }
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
    let i = Inst::new(api, "run", guid, res, false).map_err(|m| format!("{m:?}"))?;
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

    run(findings, "description rules", || {
        let problems = model_description::rules::check(&md);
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
    // an FMU that ends the run itself (fmi2Discard with fmi2Terminated) is run to its end
    // only: every check that steps twice as far fits before it
    // (not under the project's contract: its own FMUs never end a run early, and one that
    // started to would only shorten the checks)
    let ends_after = if o.strict {
        None
    } else {
        ends_after(api, &guid, &res, &e, 2 * o.steps)
    };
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
        let i = Inst::new(api, "life", &guid, &res, false).map_err(|m| format!("{m:?}"))?;
        init(&i, &e)?;
        steps_from(&i, &e, 0, steps, &outs)?;
        // SAFETY: live component.
        expect("fmi2Terminate", unsafe { (api.terminate)(i.c) }, OK, &i)?;
        Ok(format!(
            "instantiate, initialise, {steps} steps of {} s, terminate{ends}",
            e.h
        ))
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
        let i = Inst::new(api, "early", &guid, &res, false).map_err(|m| format!("{m:?}"))?;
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
        let i = Inst::new(api, "bad", &guid, &res, false).map_err(|m| format!("{m:?}"))?;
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
    if !real_inputs.is_empty() {
        run_robustness(findings, "non-finite inputs", || {
            let r = reference.clone()?;
            let i = Inst::new(api, "nan", &guid, &res, false).map_err(|m| format!("{m:?}"))?;
            init(&i, &e)?;
            let mut refused = 0;
            for (vr, name) in real_inputs.iter().take(50) {
                for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    i.log.messages.clear();
                    let s = i.set_real(*vr, x);
                    if s == OK {
                        // accepted: the FMU must then not step on silently with NaN outputs
                        let st = i.step(e.start, e.h);
                        let (_, y) = i.get_reals(&outs);
                        return if st == OK && y.iter().any(|y| !y.is_finite()) {
                            Err(format!(
                                "fmi2SetReal({name} = {x}) returned fmi2OK, and so did the next fmi2DoStep, with a non-finite output"
                            ))
                        } else {
                            Ok(format!(
                                "fmi2SetReal({name} = {x}) is accepted; the next fmi2DoStep returned {st} and no non-finite output"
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
                            "fmi2DoStep at t = {} returned {ERROR}",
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
        let i = Inst::new(api, "reset", &guid, &res, false).map_err(|m| format!("{m:?}"))?;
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
            let i = Inst::new(api, "state", &guid, &res, false).map_err(|m| format!("{m:?}"))?;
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
            let i = Inst::new(api, "ser", &guid, &res, false).map_err(|m| format!("{m:?}"))?;
            init(&i, &e)?;
            steps_from(&i, &e, 0, steps, &outs)?;
            let s = i.get_state();
            let blob = i.serialize(s);
            i.free_state(s);
            let j = Inst::new(api, "fresh", &guid, &res, false).map_err(|m| format!("{m:?}"))?;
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
        let a = Inst::new(api, "a", &guid, &res, false).map_err(|m| format!("{m:?}"))?;
        let b = Inst::new(api, "b", &guid, &res, false).map_err(|m| format!("{m:?}"))?;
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
        run(findings, "random call sequences", || match &o.isolate {
            Some(exe) => fuzz_in_child(exe, path, o),
            None => fuzz_here(path, o),
        });
        if let Some(mut me) = crate::fuzz_me::MeFmu::new(u) {
            me.keeps_state_after_error = o.strict;
            run(findings, "Model Exchange random call sequences", || {
                let calls = 40;
                let mut failures = Vec::new();
                for seed in o.seed..o.seed + o.sequences {
                    if let Err((step, msg, trace)) = crate::fuzz_me::sequence_me(&me, seed, calls) {
                        failures.push(at_seed(seed, step, &msg, &trace));
                        if failures.len() >= 8 {
                            break;
                        }
                    }
                }
                if !failures.is_empty() {
                    return Err(joined(&failures));
                }
                Ok(format!(
                    "{} sequences of {calls} calls, every status as the FMI 2.0 Model Exchange life cycle predicts",
                    o.sequences
                ))
            });
        }
    }
    report
}

/// Whether the FMU at `path` is an FMI 3.0 FMU (read from its modelDescription.xml only).
pub fn is_fmi3(path: &Path) -> bool {
    let read = || -> Option<String> {
        let f = std::fs::File::open(path).ok()?;
        let mut z = zip::ZipArchive::new(f).ok()?;
        let mut e = z.by_name("modelDescription.xml").ok()?;
        let mut s = String::new();
        std::io::Read::read_to_string(&mut e, &mut s).ok()?;
        Some(s)
    };
    read().is_some_and(|xml| crate::host3::Description3::is_fmi3(&xml))
}

/// The child's side: the sequences of `o`, each announced on stdout before it runs (and
/// each call on stderr with `FMU_CHECK_TRACE`), the outcome on the last line.
pub fn fuzz_child(path: &Path, o: &Options) -> i32 {
    let r = catch_unwind(AssertUnwindSafe(|| fuzz_here(path, o)))
        .unwrap_or_else(|_| Err("panic in the checker".into()));
    match r {
        Ok(d) => {
            println!("RESULT PASS {d}");
            0
        }
        Err(d) => {
            println!("RESULT FAIL {d}");
            1
        }
    }
}

pub(crate) fn fuzz_in_child(exe: &Path, path: &Path, o: &Options) -> Outcome {
    let child = |trace: Option<u64>| {
        let mut c = std::process::Command::new(exe);
        c.arg("--fuzz-child").arg(path);
        for p in &o.preload {
            c.arg("--preload").arg(p);
        }
        if o.strict {
            c.arg("--strict");
        }
        match trace {
            Some(seed) => c.args(["--seed", &seed.to_string(), "--sequences", "1"]),
            None => c.args([
                "--seed",
                &o.seed.to_string(),
                "--sequences",
                &o.sequences.to_string(),
            ]),
        };
        if trace.is_some() {
            c.env("FMU_CHECK_TRACE", "1");
        }
        c.output()
            .map_err(|e| format!("cannot run {}: {e}", exe.display()))
    };
    let out = child(None)?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    if let Some(line) = stdout.lines().find_map(|l| l.strip_prefix("RESULT ")) {
        return match line.split_once(' ') {
            Some(("PASS", d)) => Ok(d.to_string()),
            Some((_, d)) => Err(d.to_string()),
            None => Err(line.to_string()),
        };
    }
    // no result: the FMU took the process down; find the sequence and the call
    let seed = stdout
        .lines()
        .rev()
        .find_map(|l| l.strip_prefix("SEQ "))
        .and_then(|s| s.trim().parse::<u64>().ok());
    let how = match out.status.code() {
        Some(c) => format!("exit code {c}"),
        None => {
            use std::os::unix::process::ExitStatusExt;
            format!("signal {}", out.status.signal().unwrap_or(0))
        }
    };
    let Some(seed) = seed else {
        return Err(format!(
            "the FMU crashed the checking process ({how}) before a sequence ran"
        ));
    };
    let traced = child(Some(seed))?;
    let stderr = String::from_utf8_lossy(&traced.stderr);
    let calls: Vec<&str> = stderr.lines().filter(|l| l.starts_with("CALL ")).collect();
    let last = calls.last().copied().unwrap_or("(no call traced)");
    let m = format!(
        "the FMU crashed the process ({how}) in sequence seed {seed} at {last} (after {} calls: {})",
        calls.len().saturating_sub(1),
        calls.iter().rev().skip(1).take(6).rev().copied().collect::<Vec<_>>().join(", ")
    );
    // a crash on a NULL the standard forbids is the FMU's answer to wrong use
    if last.ends_with(fuzz::NULL_MARK) {
        Err(robustness(m))
    } else {
        Err(m)
    }
}

fn fuzz_here(path: &Path, o: &Options) -> Outcome {
    if is_fmi3(path) {
        let mut f = crate::fuzz3::Fmu3::open(path)?;
        f.keeps_state_after_error = o.strict;
        return crate::check3::fuzz3_here(&f, o);
    }
    {
        let mut f = Fmu::new(Unpacked::open(path)?);
        f.keeps_state_after_error = o.strict;
        {
            let mut failures: Vec<String> = Vec::new();
            let calls = 40;
            for seed in o.seed..o.seed + o.sequences {
                if o.isolate.is_none() && std::env::var_os("FMU_CHECK_CHILD").is_some() {
                    use std::io::Write;
                    println!("SEQ {seed}");
                    let _ = std::io::stdout().flush();
                }
                if let Err(e) = fuzz::sequence(&f, seed, calls, &vec![false; calls]) {
                    let min = fuzz::shrink(&f, seed, calls, &e);
                    let key = min
                        .message
                        .split("; last message")
                        .next()
                        .unwrap_or("")
                        .to_string();
                    if !failures.iter().any(|x| x.starts_with(&key)) {
                        failures.push(format!(
                            "{key} (seed {seed}; minimal reproducer: {})",
                            min.trace.join(", ")
                        ));
                    }
                    if failures.len() >= 8 {
                        break;
                    }
                }
            }
            if failures.is_empty() {
                Ok(format!(
                    "{} sequences of {calls} calls, every status as the FMI 2.0 life-cycle predicts",
                    o.sequences
                ))
            } else {
                Err(joined(&failures))
            }
        }
    }
}
