//! Seeded random FMI 3.0 call sequences, for Co-Simulation (with and without event mode)
//! and Model Exchange: valid and invalid calls (NaN, zero and negative steps, wrong
//! communication points and counts, NaN states and times, invalid experiments, every
//! function in every state, the other interface's functions, FMU state round trips), each
//! status checked against a reference
//! model of FMI 3.0's life cycle ([`crate::oracle::allowed3`], written from the standard's
//! state descriptions) and docs/bad-input.md. Where the outcome depends on the model (a
//! value out of range, an evaluation the model refuses, a step it discards) every
//! documented outcome is allowed and the one observed is followed. Every fmi3Boolean the
//! FMU writes must be 0 or 1, every fmi3Error must come with a message, and no message may
//! name an FMI 2.0 function.
use crate::fuzz::{call_rng, Failure};
use crate::host3::*;
use crate::oracle::{
    allowed3, cp_matches, unexplained_refusal, Func3, Ls3, SetVerdict, REFUSAL_RULE,
};
use crate::report::{robustness, said_text, status_name, status_names, unexpected_is_robustness};

/// One configuration of the FMI 3.0 life cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cfg3 {
    pub ls: Ls3,
    pub t: f64,
    pub start: f64,
    pub stop: Option<f64>,
    /// A step returned early with eventHandlingNeeded: the event waits for Event Mode
    /// (fmi3UpdateDiscreteStates), and fmi3DoStep is refused until then.
    pub pending: bool,
}

/// A loaded FMI 3.0 FMU: its description, library and what the sequences pick from.
pub struct Fmu3 {
    pub u: Unpacked3,
    pub api: Api3,
    /// (value reference, number of values) of every Float64 variable.
    pub floats: Vec<(u32, usize)>,
    /// The same for the continuous Float64 inputs, with whether a value is one the
    /// description says the input takes ([`crate::host3::Float64::admits`]).
    pub inputs: Vec<(u32, usize)>,
    pub input_vars: Vec<crate::host3::Float64>,
    /// This project's contract (`--strict`, the default here): a refused call leaves the
    /// instance as it was, and a call the reference holds valid (it predicts success for
    /// it) succeeds, or the FMU says why it refused it (a message from that call; see
    /// `oracle::unexplained_refusal`). `false` is the standard's reading: the reference may
    /// also move the instance to its Terminated state (FMI 3.0 §2.3.1) after any refusal it predicts, and a valid call
    /// may be refused silently.
    pub strict: bool,
}

impl Fmu3 {
    pub fn open(path: &std::path::Path) -> Result<Fmu3, String> {
        Self::from_unpacked(Unpacked3::open(path)?)
    }

    /// Loads the library of an FMU already unpacked. A Scheduled-Execution-only FMU is
    /// legal (FMI 3.0 §2.4.1 asks for one of the three interfaces) but not checked here.
    pub fn from_unpacked(u: Unpacked3) -> Result<Fmu3, String> {
        let id = match (u.md.cs_id.clone().or_else(|| u.md.me_id.clone()), &u.md.se_id) {
            (Some(id), _) => id,
            (None, Some(_)) => {
                return Err(format!(
                    "{}the FMU has only the Scheduled Execution interface (legal: FMI 3.0 §2.4.1 asks for at least one of <ModelExchange>, <CoSimulation> and <ScheduledExecution>); fmu-check exercises Co-Simulation and Model Exchange only",
                    crate::report::NOT_CHECKED
                ))
            }
            (None, None) => {
                return Err("the description has none of <ModelExchange>, <CoSimulation> and <ScheduledExecution> (FMI 3.0 §2.4.1: at least one must be present)".into())
            }
        };
        let api = Api3::load(&u.library(&id))?;
        let floats = u.md.floats.iter().map(|f| (f.vr, f.n)).collect();
        let input_vars: Vec<crate::host3::Float64> =
            u.md.floats
                .iter()
                .filter(|f| f.causality == "input")
                .cloned()
                .collect();
        let inputs = input_vars.iter().map(|f| (f.vr, f.n)).collect();
        Ok(Fmu3 {
            u,
            api,
            floats,
            inputs,
            input_vars,
            strict: true,
        })
    }

    /// The interfaces this FMU has: Co-Simulation without and, if it has event mode, with
    /// event mode; Model Exchange.
    pub fn kinds(&self) -> Vec<Kind3> {
        let mut k = Vec::new();
        if self.u.md.cs_id.is_some() {
            k.push(Kind3::CoSimulation { event_mode: false });
            if self.u.md.has_event_mode {
                k.push(Kind3::CoSimulation { event_mode: true });
            }
        }
        if self.u.md.me_id.is_some() {
            k.push(Kind3::ModelExchange);
        }
        k
    }

    /// [`Fmu3::kinds`], and Co-Simulation with event mode and early return allowed for an FMU
    /// that might return early: the interfaces the random sequences run in.
    pub fn fuzz_kinds(&self) -> Vec<Kind3> {
        let mut k = self.kinds();
        if self.u.md.cs_id.is_some() && self.u.md.has_event_mode && self.u.md.might_return_early {
            k.push(Kind3::CoSimulationEarlyReturn);
        }
        k
    }
}

/// The function each random draw calls (for the crash trace).
const CALL_NAMES: [&str; 20] = [
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3EnterStepMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetContinuousStates",
    "fmi3GetEventIndicators",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetFloat64",
    "fmi3SetFloat64",
    "fmi3DoStep",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3SetDebugLogging",
    "fmi3GetFMUState or fmi3SetFMUState",
];

/// Runs one sequence of `calls` random calls on a new instance of `kind`.
pub fn sequence3(f: &Fmu3, kind: Kind3, seed: u64, calls: usize) -> Result<(), Failure> {
    sequence3_skipping(f, kind, seed, calls, &[])
}

/// [`sequence3`] with the calls marked in `skip` left out (for shrinking).
pub fn sequence3_skipping(
    f: &Fmu3,
    kind: Kind3,
    seed: u64,
    calls: usize,
    skip: &[bool],
) -> Result<(), Failure> {
    run3(f, kind, seed, calls, skip).map_err(Failure::from)
}

/// [`sequence3`], its failure as (call index, message, calls made).
fn run3(
    f: &Fmu3,
    kind: Kind3,
    seed: u64,
    calls: usize,
    skip: &[bool],
) -> Result<(), (usize, String, Vec<String>)> {
    let me = kind == Kind3::ModelExchange;
    let event_mode = kind.event_mode();
    let early = kind == Kind3::CoSimulationEarlyReturn;
    let nx = if me { f.u.md.states } else { 0 };
    let nz = if me { f.u.md.event_indicators } else { 0 };
    // debug logging on or off from the start (half the sequences each), as the host set it
    let mut logging: Option<bool> = Some(seed % 4 < 2);
    let inst = Inst3::with_logging(&f.api, &f.u, kind, &f.u.md.token, logging == Some(true))
        .map_err(|said| {
            let n = kind.name();
            (
                0,
                format!(
                    "{n}: instantiation returned NULL, though the description has this interface; the FMU said {}",
                    said_text(&said)
                ),
                vec![],
            )
        })?;
    // the call whose acceptance made the reference drop the possibility that an earlier
    // refusal had put the instance in Terminated (for the finding if it had)
    let mut narrowed: Option<String> = None;
    let api = &f.api;
    let fresh = Cfg3 {
        ls: Ls3::Instantiated,
        t: 0.0,
        start: 0.0,
        stop: None,
        pending: false,
    };
    let mut cfgs = vec![fresh];
    let mut trace = Vec::new();
    if early {
        // the early-return sequences start in Step Mode, where the steps that may stop at an
        // event are (a random walk there from Instantiated is rare)
        let prefix = [
            (
                "fmi3EnterInitializationMode",
                inst.enter_init(None, 0.0, None),
            ),
            (
                "fmi3ExitInitializationMode",
                inst.call(api.exit_initialization_mode),
            ),
            ("fmi3UpdateDiscreteStates", inst.update_discrete_states().0),
            ("fmi3EnterStepMode", inst.call(api.enter_step_mode)),
        ];
        for (what, s) in prefix {
            trace.push(format!("{what} -> {}", status_name(s, true)));
            if s != OK {
                return Err((
                    0,
                    format!(
                        "{}: {what} returned {} on the way to Step Mode; the FMU said {}",
                        kind.name(),
                        status_name(s, true),
                        said_text(&inst.log.since(0))
                    ),
                    trace,
                ));
            }
        }
        cfgs = vec![Cfg3 {
            ls: Ls3::Step,
            ..fresh
        }];
    }
    let mut saved: Option<(FmuState, Vec<Cfg3>)> = None;
    let mut last_x = vec![0.0; nx];
    let mut bad_flags: Option<String> = None;
    let flags_ok = |b: &[u8]| b.iter().all(|&x| x <= 1);
    let tracing = std::env::var_os("FMU_CHECK_TRACE").is_some();
    // an earlier call of this sequence returned fmi3Error: the FMU may keep its error state
    let mut errored = false;
    for step in 0..calls {
        if skip.get(step) == Some(&true) {
            continue;
        }
        // each call its own generator, so leaving one out changes no other
        let mut rng = call_rng(seed, 0xF3F3_0003, step);
        let logged = inst.log.len();
        let k = rng.below(20);
        if tracing {
            // before the call, so a crash is reported with the call that caused it
            eprintln!("CALL {}", CALL_NAMES[k as usize]);
        }
        let mut predicted: Vec<(Status, Cfg3)> = Vec::new();
        // a call whose validity the standard and the description leave open (an input set to
        // a value its range does not settle): its refusal needs no reason
        let mut open_call = false;
        let status: Status;
        let what: String;
        // predicted outcomes for every configuration the instance may be in: refused
        // (error, nothing changes) unless allowed and valid; then `ok`, and where the model
        // decides (`model`), also a refusal or, after initialisation, the error state
        let called: Func3;
        macro_rules! each {
            ($f:expr, $valid:expr, $ok:expr, $model:expr) => {
                called = $f;
                for &c in &cfgs {
                    if !allowed3($f, c.ls, me, event_mode) || !$valid(c) {
                        predicted.push((ERROR, c));
                        continue;
                    }
                    let ok: Cfg3 = $ok(c);
                    predicted.push((OK, ok));
                    if $model {
                        predicted.push((ERROR, c));
                        if c.ls != Ls3::Init {
                            predicted.push((
                                ERROR,
                                Cfg3 {
                                    ls: Ls3::Error,
                                    ..c
                                },
                            ));
                        }
                    }
                }
            };
        }
        let always = |_c: Cfg3| true;
        let same = |c: Cfg3| c;
        match k {
            0 => {
                let start = rng.pick(&[0.0, 0.0, 1.0, f64::NAN, -2.0]);
                let stop = rng.pick(&[None, Some(100.0), Some(start - 1.0), Some(f64::NAN)]);
                let tol = rng.pick(&[None, Some(1e-6), Some(-1.0), Some(f64::NAN)]);
                what = format!(
                    "fmi3EnterInitializationMode(tol {tol:?}, start {start}, stop {stop:?})"
                );
                status = inst.enter_init(tol, start, stop);
                let valid = start.is_finite()
                    && stop.is_none_or(|s| s >= start)
                    && tol.is_none_or(|t| t.is_finite() && t > 0.0);
                each!(
                    Func3::EnterInit,
                    |_c: Cfg3| valid,
                    |_c: Cfg3| Cfg3 {
                        ls: Ls3::Init,
                        t: start,
                        start,
                        stop,
                        pending: false,
                    },
                    false
                );
            }
            1 => {
                what = "fmi3ExitInitializationMode".into();
                status = inst.call(api.exit_initialization_mode);
                let next = if me || event_mode {
                    Ls3::Event
                } else {
                    Ls3::Step
                };
                each!(
                    Func3::ExitInit,
                    always,
                    |c: Cfg3| Cfg3 { ls: next, ..c },
                    true
                );
            }
            2 => {
                what = "fmi3EnterEventMode".into();
                status = inst.call(api.enter_event_mode);
                each!(
                    Func3::EnterEventMode,
                    always,
                    |c: Cfg3| Cfg3 {
                        ls: Ls3::Event,
                        ..c
                    },
                    false
                );
            }
            3 => {
                what = "fmi3UpdateDiscreteStates".into();
                let (s, flags, _) = inst.update_discrete_states();
                status = s;
                if s == OK && !flags_ok(&flags) {
                    bad_flags = Some(format!("{what} wrote flags {flags:?}"));
                }
                // the event a step stopped at is handled here
                each!(
                    Func3::UpdateDiscreteStates,
                    always,
                    |c: Cfg3| Cfg3 {
                        pending: false,
                        ..c
                    },
                    true
                );
            }
            4 => {
                what = "fmi3EnterContinuousTimeMode".into();
                status = inst.call(api.enter_continuous_time_mode);
                each!(
                    Func3::EnterContinuousTimeMode,
                    always,
                    |c: Cfg3| Cfg3 {
                        ls: Ls3::Continuous,
                        ..c
                    },
                    false
                );
            }
            5 => {
                what = "fmi3EnterStepMode".into();
                status = inst.call(api.enter_step_mode);
                each!(
                    Func3::EnterStepMode,
                    always,
                    |c: Cfg3| Cfg3 { ls: Ls3::Step, ..c },
                    false
                );
            }
            6 => {
                what = "fmi3CompletedIntegratorStep".into();
                let (s, flags) = inst.completed_integrator_step();
                status = s;
                if s == OK && !flags_ok(&flags) {
                    bad_flags = Some(format!("{what} wrote flags {flags:?}"));
                }
                each!(Func3::CompletedIntegratorStep, always, same, true);
            }
            7 => {
                let dt = rng.pick(&[0.0, 1e-3, 0.1, 5.0, -1.0, f64::NAN, f64::INFINITY]);
                let t = cfgs[0].t + dt;
                what = format!("fmi3SetTime({t})");
                status = inst.set_time(t);
                each!(
                    Func3::SetTime,
                    |c: Cfg3| t.is_finite() && t >= c.start,
                    |c: Cfg3| Cfg3 { t, ..c },
                    false
                );
            }
            8 => {
                let kind = rng.below(4);
                let mut x = last_x.clone();
                let (valid, s) = match kind {
                    0 if nx > 0 => {
                        x[rng.below(nx as u64) as usize] = f64::NAN;
                        (false, inst.set_states(&x))
                    }
                    1 => (false, inst.set_states(&vec![0.0; nx + 1])),
                    _ => {
                        for v in &mut x {
                            *v *= 1.0 + 1e-6 * (rng.below(3) as f64 - 1.0);
                        }
                        (true, inst.set_states(&x))
                    }
                };
                what = format!("fmi3SetContinuousStates(kind {kind})");
                status = s;
                each!(Func3::SetContinuousStates, |_c: Cfg3| valid, same, false);
            }
            9..=12 => {
                let (func, n, name, fp) = match k {
                    9 => (
                        Func3::GetStates,
                        nx,
                        "fmi3GetContinuousStateDerivatives",
                        api.get_derivatives,
                    ),
                    10 => (
                        Func3::GetStates,
                        nx,
                        "fmi3GetContinuousStates",
                        api.get_continuous_states,
                    ),
                    11 => (
                        Func3::GetStates,
                        nz,
                        "fmi3GetEventIndicators",
                        api.get_event_indicators,
                    ),
                    _ => (
                        Func3::GetNominals,
                        nx,
                        "fmi3GetNominalsOfContinuousStates",
                        api.get_nominals,
                    ),
                };
                let wrong = rng.below(4) == 0;
                let count = if wrong { n + 1 } else { n };
                what = format!("{name}({count})");
                let (s, x) = inst.read(fp, count);
                status = s;
                if k == 10 && s == OK && count == nx {
                    last_x = x.clone();
                }
                if k == 12 && s == OK && x.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
                    bad_flags = Some(format!("{what} returned nominals {x:?} (must be > 0)"));
                }
                // evaluations may fail (garbage states); nominals never evaluate
                let model = k != 12 && count > 0;
                each!(func, |_c: Cfg3| !wrong, same, model);
            }
            13 => {
                let n = 1 + rng.below(3) as usize;
                let picked: Vec<(u32, usize)> = (0..n)
                    .map(|_| f.floats[rng.below(f.floats.len() as u64) as usize])
                    .collect();
                let vrs: Vec<u32> = picked.iter().map(|p| p.0).collect();
                let total: usize = picked.iter().map(|p| p.1).sum();
                let wrong = rng.below(5) == 0;
                let n_values = if wrong { total + 1 } else { total };
                what = format!("fmi3GetFloat64({vrs:?}, nValues {n_values})");
                status = inst.get_float64(&vrs, n_values).0;
                each!(Func3::GetFloat64, |_c: Cfg3| !wrong, same, true);
            }
            14 if !f.inputs.is_empty() => {
                let pick = rng.below(f.inputs.len() as u64) as usize;
                let (vr, n) = f.inputs[pick];
                // the early-return sequences push inputs far half the time, so that a model
                // meets its events (a clog pushed in, a limit crossed) inside their steps
                let x = if early && rng.below(2) == 0 {
                    rng.pick(&[21e6, -21e6, 1e3, -1e3, 3.0])
                } else {
                    rng.real()
                };
                what = format!("fmi3SetFloat64({vr} = {x} ×{n})");
                status = inst.set_float64(&[vr], &vec![x; n]);
                // range and finiteness: the description decides (nothing changes if refused).
                // Under this project's contract a finite value outside the declared range is
                // refused, and a refusal of a value the description admits must say why; a
                // discrete input in Continuous-Time Mode is left open
                called = Func3::SetFloat64;
                let var = &f.input_vars[pick];
                let verdict = |ls: Ls3| {
                    if !f.strict || (ls == Ls3::Continuous && var.variability == "discrete") {
                        SetVerdict::Open
                    } else {
                        var.verdict(x)
                    }
                };
                open_call = cfgs.iter().any(|c| verdict(c.ls) != SetVerdict::Valid);
                for &c in &cfgs {
                    if allowed3(Func3::SetFloat64, c.ls, me, event_mode)
                        && verdict(c.ls) != SetVerdict::Invalid
                    {
                        predicted.push((OK, c));
                    }
                    predicted.push((ERROR, c));
                }
            }
            15 => {
                let h = rng.pick(&[0.01, 0.01, 0.1, 1e-3, 0.0, -0.01, f64::NAN]);
                let off = rng.pick(&[0.0, 0.0, 0.0, 0.5]);
                let cp = cfgs[0].t + off;
                what = format!("fmi3DoStep({cp}, {h})");
                let (s, flags, last) = inst.do_step(cp, h);
                status = s;
                if (s == OK || s == DISCARD) && !flags_ok(&flags) {
                    bad_flags = Some(format!("{what} wrote flags {flags:?}"));
                }
                // after a full step lastSuccessfulTime may differ from cp + h (FMI 3.0 §4.2.1:
                // a fixed-step integrator need not land on it), but it is a time of the step
                if s == OK
                    && flags[2] == 0
                    && !(last.is_finite() && last >= cp - 1e-9 * (1.0 + cp.abs()))
                {
                    bad_flags = Some(format!(
                        "{what}: lastSuccessfulTime {last} after a full step (FMI 3.0 §4.2.1: the FMU's internal time when fmi3DoStep returns)"
                    ));
                }
                // eventHandlingNeeded only to a host with Event Mode, earlyReturn only to
                // one that allows it, and an early return inside the step
                if s == OK && ((flags[0] == 1 && !event_mode) || (flags[2] == 1 && !early)) {
                    bad_flags = Some(format!(
                        "{what} wrote flags {flags:?} to a host with event mode {event_mode}, early return {early}"
                    ));
                }
                if s == OK && flags[2] == 1 && !(last >= cp - 1e-9 && last <= cp + h) {
                    bad_flags = Some(format!(
                        "{what}: returned early at {last}, outside the step"
                    ));
                }
                let pending = s == OK && flags[0] == 1;
                called = Func3::DoStep;
                for &c in &cfgs {
                    let valid = h.is_finite()
                        && h > 0.0
                        && cp_matches(cp, c.t, h)
                        && c.stop.is_none_or(|stop| c.t + h <= stop + 1e-6 * h);
                    if !allowed3(Func3::DoStep, c.ls, me, event_mode) || !valid || c.pending {
                        predicted.push((ERROR, c));
                        continue;
                    }
                    // returned early: at the time it says; else the whole step
                    let reached = if flags[2] == 1 { last } else { c.t + h };
                    predicted.push((
                        OK,
                        Cfg3 {
                            t: reached,
                            pending,
                            ..c
                        },
                    ));
                    // discarded: rolled back, still in Step Mode (FMI 3.0); refused by the
                    // model: nothing changed
                    predicted.push((DISCARD, c));
                    predicted.push((ERROR, c));
                    predicted.push((
                        ERROR,
                        Cfg3 {
                            ls: Ls3::Error,
                            ..c
                        },
                    ));
                }
            }
            16 => {
                what = "fmi3Terminate".into();
                status = inst.call(api.terminate);
                each!(
                    Func3::Terminate,
                    always,
                    |c: Cfg3| Cfg3 {
                        ls: Ls3::Terminated,
                        ..c
                    },
                    false
                );
            }
            17 => {
                what = "fmi3Reset".into();
                status = inst.call(api.reset);
                each!(Func3::Reset, always, |_c: Cfg3| fresh, false);
            }
            18 => {
                let on = rng.below(2) == 0;
                what = format!("fmi3SetDebugLogging(loggingOn = {on}, every category)");
                // SAFETY: a live instance; no categories.
                status = unsafe { (api.set_debug_logging)(inst.c, on, 0, std::ptr::null()) };
                if status == OK {
                    logging = Some(on);
                }
                each!(Func3::SetDebugLogging, always, same, false);
            }
            _ => match saved.take() {
                None => {
                    let (s, st) = inst.get_state();
                    what = "fmi3GetFMUState".into();
                    status = s;
                    each!(Func3::State, always, same, false);
                    if s == OK {
                        saved = Some((st, cfgs.clone()));
                    }
                }
                Some((st, from)) => {
                    what = "fmi3SetFMUState (a saved one)".into();
                    status = inst.set_state(st);
                    called = Func3::State;
                    for &c in &cfgs {
                        if allowed3(Func3::State, c.ls, me, event_mode) {
                            predicted.extend(from.iter().map(|&k| (OK, k)));
                        } else {
                            predicted.push((ERROR, c));
                        }
                    }
                    inst.free_state(st);
                }
            },
        }
        trace.push(format!("{what} -> {}", status_name(status, true)));
        let said = said_text(&inst.log.since(logged));
        let mut next: Vec<Cfg3> = Vec::new();
        for (_, c) in predicted.iter().filter(|(s, _)| *s == status) {
            if !next.contains(c) {
                next.push(*c);
            }
            // FMI 3.0 §2.3.1: after a (predicted) fmi3Error the FMU enters Terminated
            let e = Cfg3 {
                ls: Ls3::Error,
                ..*c
            };
            if status == ERROR
                && !f.strict
                && !matches!(c.ls, Ls3::Error | Ls3::Fatal)
                && !next.contains(&e)
            {
                next.push(e);
            }
        }
        let states = |cs: &[Cfg3]| crate::report::either(cs.iter().map(|c| c.ls.name()));
        // a refusal as out of sequence, after the reference ruled out (on an earlier call
        // the FMU accepted, `narrowed`) that an error had put the FMU in Terminated: it had,
        // and that earlier call was accepted in Terminated
        let out_of_sequence = status == ERROR && {
            let m = inst.log.since(logged).join(" / ");
            m.contains("Illegal call sequence") || m.contains("not supported in")
        };
        let taken_in_terminated = |n: &str| {
            format!(
                "{}: {n} returned fmi3OK, but the FMU was in Terminated after an earlier fmi3Error (its later answer to {what}: {said}) (FMI 3.0.1 §2.2.4: a function called in a state where it is not allowed must return fmi3Error)",
                kind.name()
            )
        };
        if out_of_sequence && next.iter().all(|c| c.ls != Ls3::Error) {
            if let Some(n) = &narrowed {
                return Err((step, taken_in_terminated(n), trace));
            }
        }
        if next.is_empty() {
            let expected: Vec<Status> = predicted.iter().map(|(s, _)| *s).collect();
            let m = format!(
                "{}: {what} returned {} in {}, where the reference allows {}; the FMU said {said}",
                kind.name(),
                status_name(status, true),
                states(&cfgs),
                status_names(&expected, true)
            );
            // a call in a state that does not allow it must be refused (FMI 3.0.1 §2.2.4:
            // "the FMU must return fmi3Error"): a deviation; an illegal argument taken is
            // the FMU's answer to wrong use
            let wrong_state = cfgs.iter().all(|c| !allowed3(called, c.ls, me, event_mode));
            if wrong_state && status != ERROR && status != FATAL {
                let m = format!("{m} (FMI 3.0.1 §2.2.4: a function called in a state where it is not allowed must return fmi3Error)");
                return Err((step, m, trace));
            }
            let robust = unexpected_is_robustness(status, &expected, errored && f.strict);
            return Err((step, if robust { robustness(m) } else { m }, trace));
        }
        if let Some(b) = bad_flags.take() {
            return Err((step, b, trace));
        }
        // this project's contract: a valid call succeeds, or the FMU says why it refuses it
        // (a Discard with logging off cannot say it: FMI 3.0 §2.3.1 keeps it silent)
        let valid = !open_call
            && predicted.iter().any(|(s, _)| *s == OK)
            && cfgs
                .iter()
                .all(|c| !matches!(c.ls, Ls3::Error | Ls3::Fatal));
        // a reason is a message of status Warning or worse from the call; a Discard is
        // judged only with logging on, and a step's Discard never (a partial step, or the
        // end of the run, is the standard's own answer)
        let explained = inst.log.since_status(logged, WARNING)
            || (status == DISCARD && (logging != Some(true) || called == Func3::DoStep));
        if f.strict && unexplained_refusal(valid, status, explained) {
            let m = format!(
                "{}: {what} returned {} in {}, where the reference holds the call valid, and the FMU did not say why ({REFUSAL_RULE})",
                kind.name(),
                status_name(status, true),
                states(&cfgs)
            );
            return Err((step, robustness(m), trace));
        }
        // with debug logging off, FMI 3.0 lets the FMU log errors only (§2.3.1, as 3.0.2
        // words it; 3.0.1 allows no message at all)
        if logging == Some(false) && status != ERROR && status != FATAL && inst.log.len() > logged {
            return Err((
                step,
                format!(
                    "{what} returned {} and called logMessage with debug logging off: {said} (FMI 3.0 §2.3.1: with loggingOn = fmi3False the FMU must not call logMessage, except for fmi3Error and fmi3Fatal)",
                    status_name(status, true)
                ),
                trace,
            ));
        }
        // an accepted call that rules out the Terminated an earlier refusal may have led to
        if !f.strict
            && cfgs.iter().any(|c| c.ls == Ls3::Error)
            && !next.iter().any(|c| c.ls == Ls3::Error)
        {
            narrowed = Some(format!("{what} (call {step})"));
        }
        let before = std::mem::replace(&mut cfgs, next);
        if status == ERROR && inst.log.len() == logged && logging == Some(true) {
            return Err((
                step,
                robustness(format!(
                    "{what}: fmi3Error without a message, with debug logging on (FMI 3.0.1 §2.2.4: logMessage should say why)"
                )),
                trace,
            ));
        }
        // a call FMI 3.0 allows in every state the instance may be in must not be refused
        // as out of sequence (the model may still refuse it for its own reasons)
        if status == ERROR {
            // (judged in the states before the call: the reference's error state after it
            // allows less)
            if out_of_sequence
                && before
                    .iter()
                    .all(|c| allowed3(called, c.ls, me, event_mode))
            {
                let m = match &narrowed {
                    // the FMU is in Terminated after all: the call that said otherwise was
                    // taken in a state that does not allow it
                    Some(n) => taken_in_terminated(n),
                    None => format!(
                        "{what} refused as out of sequence in {}, which allows it: {said}",
                        states(&before)
                    ),
                };
                let robust = errored && f.strict;
                return Err((step, if robust { robustness(m) } else { m }, trace));
            }
            errored = true;
        }
        // an FMI 3.0 instance speaks FMI 3.0: no FMI 2.0 function names in its messages
        if let Some(m) = inst
            .log
            .since(logged)
            .into_iter()
            .find(|m| m.contains("fmi2"))
        {
            return Err((
                step,
                robustness(format!("{what} logged FMI 2.0 names: {m}")),
                trace,
            ));
        }
    }
    if let Some((s, _)) = saved {
        inst.free_state(s);
    }
    Ok(())
}
