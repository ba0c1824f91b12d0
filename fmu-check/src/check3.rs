//! The battery for an FMI 3.0 FMU: its description read, a wrong instantiation token
//! refused, a run in each interface it has (Co-Simulation without and with event mode;
//! Model Exchange with a fixed-step Euler loop that handles the step events
//! fmi3CompletedIntegratorStep asks for, but locates no time or state events), the same
//! outputs from a second fresh instance, an FMU state restored half-way continuing like
//! the original, and the oracle-checked random FMI 3.0 sequences ([`crate::fuzz3`]).
//! Limits: binaries for x86_64-linux, Float64 variables with fixed array sizes.
use crate::fuzz3::Fmu3;
use crate::host3::*;
use crate::report::{run, Finding, Options};
use std::path::Path;

fn expect(what: &str, got: Status, i: &Inst3) -> Result<(), String> {
    if got == OK {
        Ok(())
    } else {
        Err(format!(
            "{what} returned {}, expected fmi3OK (the FMU's last message: '{}')",
            crate::report::status_name(got, true),
            i.log.last()
        ))
    }
}

/// The value references of the Float64 outputs and their number of values.
fn outputs(f: &Fmu3) -> (Vec<u32>, usize) {
    let outs: Vec<&Float64> =
        f.u.md
            .floats
            .iter()
            .filter(|v| v.causality == "output")
            .collect();
    (
        outs.iter().map(|v| v.vr).collect(),
        outs.iter().map(|v| v.n).sum(),
    )
}

/// The communication step of the Co-Simulation runs, unless the FMU declares a
/// `fixedInternalStepSize` (then the smallest multiple of it that is at least this).
const H: f64 = 1e-3;

/// The communication step of the Co-Simulation runs of `f`.
fn cs_step(f: &Fmu3) -> f64 {
    match f.u.md.fixed_step {
        Some(fixed) => fixed * (H / fixed - 1e-9).ceil().max(1.0),
        None => H,
    }
}
/// The Euler step of the Model Exchange runs: small, because explicit Euler on a stiff
/// model (the robot's oil volumes) is only stable at small steps.
const H_ME: f64 = 1e-5;

/// The event iteration; whether the FMU asked to end the run (terminateSimulation).
fn event_iteration(i: &Inst3) -> Result<bool, String> {
    for _ in 0..100 {
        let (s, flags, _) = i.update_discrete_states();
        expect("fmi3UpdateDiscreteStates", s, i)?;
        if flags.iter().any(|&b| b > 1) {
            return Err(format!("fmi3UpdateDiscreteStates wrote flags {flags:?}"));
        }
        if flags[1] == 1 {
            return Ok(true);
        }
        if flags[0] == 0 {
            return Ok(false);
        }
    }
    Err("the event iteration did not converge in 100 calls".into())
}

/// A new instance of `kind`, initialised at the default start time and, after the event
/// iteration where there is one, in Step Mode or Continuous-Time Mode.
fn start3(f: &Fmu3, kind: Kind3) -> Result<Inst3<'_>, String> {
    start3_logging(f, kind, true)
}

/// [`start3`] with `loggingOn` as given.
fn start3_logging(f: &Fmu3, kind: Kind3, logging_on: bool) -> Result<Inst3<'_>, String> {
    let i = Inst3::with_logging(&f.api, &f.u, kind, &f.u.md.token, logging_on).map_err(|said| {
        format!(
            "{}: instantiation returned NULL, though the description has this interface (FMI 3.0 §2.3.1); the FMU said {}",
            kind.name(),
            crate::report::said_text(&said)
        )
    })?;
    let start = f.u.md.start.unwrap_or(0.0);
    expect(
        "fmi3EnterInitializationMode",
        i.enter_init(None, start, None),
        &i,
    )?;
    expect(
        "fmi3ExitInitializationMode",
        i.call(f.api.exit_initialization_mode),
        &i,
    )?;
    match kind {
        Kind3::ModelExchange => {
            event_iteration(&i)?;
            expect(
                "fmi3EnterContinuousTimeMode",
                i.call(f.api.enter_continuous_time_mode),
                &i,
            )?;
        }
        Kind3::CoSimulation { event_mode: true } | Kind3::CoSimulationEarlyReturn => {
            event_iteration(&i)?;
            expect("fmi3EnterStepMode", i.call(f.api.enter_step_mode), &i)?;
        }
        Kind3::CoSimulation { event_mode: false } => {}
    }
    Ok(i)
}

/// Step `k` (from t = start + k·H to the next): a communication step, or in Model Exchange
/// an explicit Euler step with the event handling a host does; the outputs' bits after it,
/// and whether the FMU asked to end the run there (a host stops: [`ends_after3`]).
fn advance(f: &Fmu3, kind: Kind3, i: &Inst3, k: usize) -> Result<(Vec<u64>, bool), String> {
    let mut ended: bool;
    let me = kind == Kind3::ModelExchange;
    let h = if me { H_ME } else { cs_step(f) };
    let t = f.u.md.start.unwrap_or(0.0) + k as f64 * h;
    let (nx, nz) = (f.u.md.states, f.u.md.event_indicators);
    if me {
        let (s, x) = i.read(f.api.get_continuous_states, nx);
        expect("fmi3GetContinuousStates", s, i)?;
        let (s, dx) = i.read(f.api.get_derivatives, nx);
        expect("fmi3GetContinuousStateDerivatives", s, i)?;
        expect("fmi3SetTime", i.set_time(t + h), i)?;
        let x1: Vec<f64> = x.iter().zip(&dx).map(|(x, d)| x + h * d).collect();
        expect("fmi3SetContinuousStates", i.set_states(&x1), i)?;
        let (s, z) = i.read(f.api.get_event_indicators, nz);
        expect("fmi3GetEventIndicators", s, i)?;
        if z.iter().any(|v| !v.is_finite()) {
            return Err(format!("event indicators {z:?} at t = {}", t + h));
        }
        let (s, flags) = i.completed_integrator_step();
        expect("fmi3CompletedIntegratorStep", s, i)?;
        if flags.iter().any(|&b| b > 1) {
            return Err(format!("fmi3CompletedIntegratorStep wrote flags {flags:?}"));
        }
        ended = flags[1] == 1;
        if flags[0] == 1 && !ended {
            expect("fmi3EnterEventMode", i.call(f.api.enter_event_mode), i)?;
            ended = event_iteration(i)?;
            if !ended {
                expect(
                    "fmi3EnterContinuousTimeMode",
                    i.call(f.api.enter_continuous_time_mode),
                    i,
                )?;
            }
        }
    } else {
        let (s, flags, last) = i.do_step(t, h);
        expect(&format!("fmi3DoStep at t = {t}"), s, i)?;
        if flags.iter().any(|&b| b > 1) {
            return Err(format!("fmi3DoStep wrote flags {flags:?}"));
        }
        // lastSuccessfulTime may differ from t + h after a full step (FMI 3.0 §4.2.1: a
        // fixed-step integrator need not land on it); it is the FMU's time in the step
        if !(last.is_finite() && last >= t - 1e-9 * (1.0 + t.abs())) {
            return Err(format!(
                "fmi3DoStep at t = {t}: lastSuccessfulTime {last} (FMI 3.0 §4.2.1: the FMU's internal time when fmi3DoStep returns)"
            ));
        }
        ended = flags[1] == 1;
        if flags[0] == 1 && !ended && kind == (Kind3::CoSimulation { event_mode: true }) {
            expect("fmi3EnterEventMode", i.call(f.api.enter_event_mode), i)?;
            ended = event_iteration(i)?;
            if !ended {
                expect("fmi3EnterStepMode", i.call(f.api.enter_step_mode), i)?;
            }
        }
    }
    let (outs, n_out) = outputs(f);
    let (s, v) = i.get_float64(&outs, n_out);
    expect("fmi3GetFloat64 of the outputs", s, i)?;
    if let Some(bad) = v.iter().position(|x| !x.is_finite()) {
        return Err(format!("output value {bad} is {} at t = {}", v[bad], t + h));
    }
    Ok((v.iter().map(|x| x.to_bits()).collect(), ended))
}

/// The number of steps after which the FMU of `kind` ends the run itself
/// (terminateSimulation), if it does within `n`.
fn ends_after3(f: &Fmu3, kind: Kind3, n: usize) -> Result<Option<usize>, String> {
    let i = start3(f, kind)?;
    for k in 0..n {
        if advance(f, kind, &i, k)?.1 {
            return Ok(Some(k + 1));
        }
    }
    Ok(None)
}

/// The outputs' bits after each of steps `from..to` of `i`.
fn advance_range(
    f: &Fmu3,
    kind: Kind3,
    i: &Inst3,
    from: usize,
    to: usize,
) -> Result<Vec<u64>, String> {
    let mut bits = Vec::new();
    for k in from..to {
        bits.extend(advance(f, kind, i, k)?.0);
    }
    Ok(bits)
}

/// Runs `steps` steps on a new instance, then terminates it; the outputs' bits.
fn run3(f: &Fmu3, kind: Kind3, steps: usize) -> Result<Vec<u64>, String> {
    let i = start3(f, kind)?;
    let bits = advance_range(f, kind, &i, 0, steps)?;
    expect("fmi3Terminate", i.call(f.api.terminate), &i)?;
    Ok(bits)
}

/// Every check on the FMI 3.0 FMU at `path`, into `findings`; the model name and token.
pub fn check3(path: &Path, o: &Options, findings: &mut Vec<Finding>) -> (String, String) {
    let mut f = match Fmu3::open(path) {
        Ok(f) => f,
        Err(e) => {
            findings.push(crate::report::finding("FMI 3.0 FMU loads", Err(e)));
            return (String::new(), String::new());
        }
    };
    f.strict = o.strict;
    let md = &f.u.md;
    let kinds = f.kinds();
    run(findings, "FMI 3.0 description", || {
        if md.token.is_empty() {
            return Err("no instantiationToken".into());
        }
        Ok(format!(
            "{} Float64 variables ({} values), {} states, {} event indicators; interfaces: {}",
            md.floats.len(),
            md.floats.iter().map(|v| v.n).sum::<usize>(),
            md.states,
            md.event_indicators,
            kinds
                .iter()
                .map(|k| k.name())
                .collect::<Vec<_>>()
                .join(", ")
        ))
    });
    run(findings, "FMI 3.0 wrong token refused", || {
        for &kind in &kinds {
            if Inst3::new(&f.api, &f.u, kind, "{00000000-0000-0000-0000-000000000000}").is_some() {
                return Err(format!(
                    "{}: an instance with a wrong token was made",
                    kind.name()
                ));
            }
        }
        Ok("NULL for a wrong instantiation token in every interface".into())
    });
    for &kind in &kinds {
        run(
            findings,
            &format!("FMI 3.0 debug logging off, {}", kind.name()),
            || {
                // FMI 3.0 §2.3.1: loggingOn = fmi3False, no logMessage (3.0.2: but for errors)
                let i = start3_logging(&f, kind, false)?;
                let steps = o.steps.clamp(2, 10);
                for k in 0..steps {
                    if advance(&f, kind, &i, k)?.1 {
                        break;
                    }
                }
                expect("fmi3Terminate", i.call(f.api.terminate), &i)?;
                let said = i.log.since(0);
                if said.is_empty() {
                    Ok(format!(
                    "instantiated with loggingOn = fmi3False, initialised, {steps} steps, terminated: logMessage never called"
                ))
                } else {
                    Err(format!(
                    "with loggingOn = fmi3False the FMU called logMessage {} times on calls that succeeded, the first '{}' (FMI 3.0 §2.3.1: logging is off, logMessage must not be called)",
                    said.len(),
                    said[0]
                ))
                }
            },
        );
        run(findings, &format!("FMI 3.0 run {}", kind.name()), || {
            // an FMU that ends the run itself is run to its end only
            let ends = ends_after3(&f, kind, o.steps.max(2))?;
            let steps = ends.unwrap_or(o.steps).min(o.steps).max(2);
            let a = run3(&f, kind, steps)?;
            let b = run3(&f, kind, steps)?;
            if a != b {
                return Err("two fresh instances gave different outputs".into());
            }
            // save half-way, run on, restore, run the second half again
            let half = steps / 2;
            let i = start3(&f, kind)?;
            advance_range(&f, kind, &i, 0, half)?;
            let (s, st) = i.get_state();
            expect("fmi3GetFMUState", s, &i)?;
            let first = advance_range(&f, kind, &i, half, steps)?;
            expect("fmi3SetFMUState", i.set_state(st), &i)?;
            expect("fmi3FreeFMUState", i.free_state(st), &i)?;
            let again = advance_range(&f, kind, &i, half, steps)?;
            let tail = &a[a.len() - first.len()..];
            if first != tail || again != first {
                return Err(
                    "an FMU state restored mid-run does not continue like the original".into(),
                );
            }
            Ok(format!(
                "{steps} steps (CS {} s, ME Euler 10 µs), outputs finite, repeatable, and the same after a state restored at step {}{}",
                cs_step(&f),
                steps / 2,
                ends.map(|k| format!(" (it ends the run itself after {k} steps)")).unwrap_or_default()
            ))
        });
    }
    if o.sequences > 0 {
        let dir = f.u.dir.path();
        run(findings, "FMI 3.0 random call sequences", || {
            crate::child::fuzz(path, dir, o, crate::child::Fuzzer::Fmi3)
        });
    }
    (md.model_name.clone(), md.token.clone())
}
