//! Seeded random FMI 2.0 Model Exchange call sequences: every ME function and the common
//! ones, valid and invalid (NULL arrays, wrong counts, NaN states and times, calls in every
//! state, Co-Simulation's functions, state round trips), each status checked against a
//! reference model of the ME life cycle written from the standard (FMI 2.0.4 §3.2.3, the
//! table in [`crate::oracle::allowed_me`]) and docs/bad-input.md. Where the outcome depends
//! on the model (a value out of range, an evaluation the model refuses) every documented
//! outcome is allowed and the one observed is followed.
use crate::fuzz::{call_rng, Failure};
use crate::host::*;
use crate::oracle::{
    allowed_me, unexplained_refusal, MeFunc, MeLs, SetVerdict, Settable, REFUSAL_RULE,
};
use crate::report::{robustness, status_name, status_names, unexpected_is_robustness};
use std::ptr::{null, null_mut};

/// One configuration of the ME life cycle: state, time, start time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeCfg {
    pub ls: MeLs,
    pub t: f64,
    pub start: f64,
}

/// A loaded FMU with Model Exchange: its counts and value references.
pub struct MeFmu {
    pub u: Unpacked,
    pub api: Api,
    pub nx: usize,
    pub nz: usize,
    pub reals: Vec<u32>,
    pub inputs: Vec<u32>,
    /// The inputs' ranges as the description states them ([`Settable`]), and whether each
    /// is discrete.
    pub input_rules: std::collections::HashMap<u32, (Settable, bool)>,
    /// This project's contract (`--strict`, the default here): a refused call leaves the
    /// instance as it was, and a call the reference holds valid (it predicts success for
    /// it) succeeds, or the FMU says why it refused it (a message from that call; see
    /// `oracle::unexplained_refusal`). `false` is the standard's reading: the reference may
    /// also move the instance to its error state after any refusal it predicts, and a valid call
    /// may be refused silently.
    pub strict: bool,
}

impl MeFmu {
    pub fn new(u: Unpacked) -> Option<MeFmu> {
        let api = Api::load(&u.library());
        api.me.as_ref()?;
        let md = u.description();
        md.model_exchange.as_ref()?;
        let nx = md
            .model_structure
            .derivatives
            .as_ref()
            .map_or(0, |d| d.unknowns.len());
        let nz = md.number_of_event_indicators.unwrap_or(0) as usize;
        let vars = &md.model_variables.variables;
        let real = |v: &&model_description::ScalarVariable| {
            matches!(v.kind, model_description::VariableKind::Real(_))
        };
        let reals = vars
            .iter()
            .filter(real)
            .map(|v| v.value_reference)
            .collect();
        let inputs: Vec<u32> = vars
            .iter()
            .filter(real)
            .filter(|v| v.causality() == model_description::Causality::Input)
            .map(|v| v.value_reference)
            .collect();
        // the inputs' ranges, where the variable states them in full (no declared type)
        let input_rules = vars
            .iter()
            .filter_map(|v| match &v.kind {
                model_description::VariableKind::Real(r)
                    if r.declared_type.is_none() && inputs.contains(&v.value_reference) =>
                {
                    Some((
                        v.value_reference,
                        (
                            Settable::new(
                                "input",
                                v.variability().as_str(),
                                None,
                                r.min.map(|x| x.0),
                                r.max.map(|x| x.0),
                            ),
                            v.variability() == model_description::Variability::Discrete,
                        ),
                    ))
                }
                _ => None,
            })
            .collect();
        Some(MeFmu {
            u,
            api,
            nx,
            nz,
            reals,
            inputs,
            input_rules,
            strict: true,
        })
    }
}

/// The function each random draw calls (for the crash trace).
const ME_CALLS: [&str; 19] = [
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetContinuousStates",
    "fmi2GetEventIndicators",
    "fmi2GetNominalsOfContinuousStates",
    "fmi2GetReal",
    "fmi2SetReal",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2DoStep (a Co-Simulation function)",
    "fmi2GetFMUstate or fmi2SetFMUstate",
];

/// Every (status, next configuration) allowed for a call of row `f` in `c`; `ok` is what a
/// valid call leads to, and `model` whether the model may also refuse (an error that
/// changes nothing) or fail its evaluation (the error state).
fn outcomes(c: MeCfg, f: MeFunc, valid: bool, ok: MeCfg, model: bool) -> Vec<(Status, MeCfg)> {
    if !allowed_me(f, c.ls) || !valid {
        return vec![(ERROR, c)];
    }
    let mut v = vec![(OK, ok)];
    if model {
        v.push((ERROR, c));
        // a failed evaluation puts the instance in the error state (not in initialisation)
        if c.ls != MeLs::Init {
            v.push((
                ERROR,
                MeCfg {
                    ls: MeLs::Error,
                    ..c
                },
            ));
        }
    }
    v
}

/// Runs one sequence of `calls` random calls; a [`Failure`] when a
/// status is not one the reference model allows, or the FMU crashed the call's contract.
pub fn sequence_me(f: &MeFmu, seed: u64, calls: usize) -> Result<(), Failure> {
    sequence_me_skipping(f, seed, calls, &[])
}

/// [`sequence_me`] with the calls marked in `skip` left out (for shrinking).
pub fn sequence_me_skipping(
    f: &MeFmu,
    seed: u64,
    calls: usize,
    skip: &[bool],
) -> Result<(), Failure> {
    run_me(f, seed, calls, skip).map_err(Failure::from)
}

/// [`sequence_me`], its failure as (call index, message, calls made).
fn run_me(
    f: &MeFmu,
    seed: u64,
    calls: usize,
    skip: &[bool],
) -> Result<(), (usize, String, Vec<String>)> {
    let guid = f.u.guid();
    // debug logging on for half the sequences
    let logging_on = seed.is_multiple_of(2);
    let inst = Inst::new_me(&f.api, "fuzz-me", &guid, "", logging_on).map_err(|m| {
        let said: Vec<String> = m.iter().map(|l| l.3.clone()).collect();
        (
            0,
            format!(
                "fmi2Instantiate(fmi2ModelExchange) returned NULL, though the description has <ModelExchange>; the FMU said {}",
                crate::report::said_text(&said)
            ),
            vec![],
        )
    })?;
    let me = inst.me();
    let mut cfgs = vec![MeCfg {
        ls: MeLs::Instantiated,
        t: 0.0,
        start: 0.0,
    }];
    let mut trace = Vec::new();
    let mut saved: Option<(FmuState, Vec<MeCfg>)> = None;
    let mut last_x = vec![0.0; f.nx];
    // an earlier call of this sequence returned fmi2Error: the FMU may keep its error state
    let mut errored = false;
    for step in 0..calls {
        if skip.get(step) == Some(&true) {
            continue;
        }
        // each call its own generator, so leaving one out changes no other
        let mut rng = call_rng(seed, 0x5EED_0F4E, step);
        let logged = inst.log.messages.all().len();
        let k = rng.below(19);
        // before the call, so a crash is reported with the call that caused it (the two
        // kinds that may pass a NULL say so themselves)
        let tracing = std::env::var_os("FMU_CHECK_TRACE").is_some();
        if tracing && !matches!(k, 4 | 8) {
            eprintln!("CALL {step}: {}", ME_CALLS[k as usize]);
        }
        let mut predicted: Vec<(Status, MeCfg)> = Vec::new();
        // a call whose validity the standard and the description leave open (an input set to
        // a value its range does not settle): its refusal needs no reason
        let mut open_call = false;
        let status: Status;
        let what: String;
        macro_rules! each {
            ($f:expr, $valid:expr, $ok:expr, $model:expr) => {
                for &c in &cfgs {
                    let ok: MeCfg = $ok(c);
                    predicted.extend(outcomes(c, $f, $valid, ok, $model));
                }
            };
        }
        match k {
            0 => {
                let start = rng.pick(&[0.0, 1.0, f64::NAN, -2.0]);
                what = format!("fmi2SetupExperiment(start = {start})");
                status = inst.setup(start, None);
                each!(
                    MeFunc::SetupExperiment,
                    start.is_finite(),
                    |c: MeCfg| MeCfg {
                        t: start,
                        start,
                        ..c
                    },
                    false
                );
            }
            1 => {
                what = "fmi2EnterInitializationMode".into();
                status = inst.enter_init();
                each!(
                    MeFunc::EnterInit,
                    true,
                    |c: MeCfg| MeCfg {
                        ls: MeLs::Init,
                        ..c
                    },
                    false
                );
            }
            2 => {
                what = "fmi2ExitInitializationMode".into();
                status = inst.exit_init();
                // the model may refuse its parameters: stays in initialisation mode
                each!(
                    MeFunc::ExitInit,
                    true,
                    |c: MeCfg| MeCfg {
                        ls: MeLs::Event,
                        ..c
                    },
                    true
                );
            }
            3 => {
                what = "fmi2EnterEventMode".into();
                status = inst.enter_event_mode();
                each!(
                    MeFunc::EnterEventMode,
                    true,
                    |c: MeCfg| MeCfg {
                        ls: MeLs::Event,
                        ..c
                    },
                    false
                );
            }
            4 => {
                let null_info = rng.below(5) == 0;
                if tracing {
                    let null = if null_info {
                        crate::fuzz::NULL_MARK
                    } else {
                        ""
                    };
                    eprintln!("CALL {step}: fmi2NewDiscreteStates{null}");
                }
                what = format!(
                    "fmi2NewDiscreteStates(eventInfo {})",
                    if null_info { "NULL" } else { "valid" }
                );
                // SAFETY: a live instance; NULL is a case under test.
                status = if null_info {
                    unsafe { (me.new_discrete_states)(inst.c, null_mut()) }
                } else {
                    inst.new_discrete_states().0
                };
                each!(MeFunc::NewDiscreteStates, !null_info, |c: MeCfg| c, true);
            }
            5 => {
                what = "fmi2EnterContinuousTimeMode".into();
                status = inst.enter_continuous_time_mode();
                each!(
                    MeFunc::EnterContinuousTimeMode,
                    true,
                    |c: MeCfg| MeCfg {
                        ls: MeLs::Continuous,
                        ..c
                    },
                    false
                );
            }
            6 => {
                what = "fmi2CompletedIntegratorStep".into();
                status = inst.completed_integrator_step().0;
                each!(MeFunc::CompletedIntegratorStep, true, |c: MeCfg| c, true);
            }
            7 => {
                let dt = rng.pick(&[0.0, 1e-3, 0.1, 5.0, -1.0, f64::NAN, f64::INFINITY, 1e-300]);
                let base = cfgs[0].t;
                let t = base + dt;
                what = format!("fmi2SetTime({t})");
                status = inst.set_time(t);
                for &c in &cfgs {
                    let valid = t.is_finite() && t >= c.start;
                    predicted.extend(outcomes(c, MeFunc::SetTime, valid, MeCfg { t, ..c }, false));
                }
            }
            8 => {
                let kind = rng.below(5);
                if tracing {
                    let null = if kind == 1 && f.nx > 0 {
                        crate::fuzz::NULL_MARK
                    } else {
                        ""
                    };
                    eprintln!("CALL {step}: fmi2SetContinuousStates{null}");
                }
                // the last states read by a checked call (no untracked call is made)
                let mut x = last_x.clone();
                let (valid, s) = match kind {
                    0 if f.nx > 0 => {
                        x[rng.below(f.nx as u64) as usize] = f64::NAN;
                        (false, inst.set_states(&x))
                    }
                    // SAFETY: a NULL array with a count is what is refused.
                    1 if f.nx > 0 => (false, unsafe {
                        (me.set_continuous_states)(inst.c, null(), f.nx)
                    }),
                    2 => (false, inst.set_states(&vec![0.0; f.nx + 1])),
                    _ => {
                        for v in &mut x {
                            *v *= 1.0 + 1e-6 * (rng.below(3) as f64 - 1.0);
                        }
                        (true, inst.set_states(&x))
                    }
                };
                what = format!("fmi2SetContinuousStates(kind {kind})");
                status = s;
                each!(MeFunc::SetContinuousStates, valid, |c: MeCfg| c, false);
            }
            9..=12 => {
                let (func, n, name) = match k {
                    9 => (MeFunc::GetDerivatives, f.nx, "fmi2GetDerivatives"),
                    10 => (
                        MeFunc::GetStatesOrIndicators,
                        f.nx,
                        "fmi2GetContinuousStates",
                    ),
                    11 => (
                        MeFunc::GetStatesOrIndicators,
                        f.nz,
                        "fmi2GetEventIndicators",
                    ),
                    _ => (
                        MeFunc::GetNominals,
                        f.nx,
                        "fmi2GetNominalsOfContinuousStates",
                    ),
                };
                let wrong = rng.below(4) == 0;
                let count = if wrong { n + 1 } else { n };
                what = format!("{name}({count})");
                status = match k {
                    9 => inst.get_derivatives(count).0,
                    10 => {
                        let (s, x) = inst.get_states(count);
                        if s == OK && count == f.nx {
                            last_x = x;
                        }
                        s
                    }
                    11 => inst.get_event_indicators(count).0,
                    _ => inst.get_nominals(count).0,
                };
                // an evaluation may fail (garbage states): the error state; nominals never
                let model = k != 12 && count > 0;
                each!(func, !wrong, |c: MeCfg| c, model);
            }
            13 => {
                let n = 1 + rng.below(3) as usize;
                let vrs: Vec<u32> = (0..n)
                    .map(|_| f.reals[rng.below(f.reals.len() as u64) as usize])
                    .collect();
                what = format!("fmi2GetReal({vrs:?})");
                status = inst.get_reals(&vrs).0;
                each!(MeFunc::Get, true, |c: MeCfg| c, true);
            }
            14 if !f.inputs.is_empty() => {
                let vr = f.inputs[rng.below(f.inputs.len() as u64) as usize];
                let x = rng.real();
                what = format!("fmi2SetReal({vr} = {x})");
                status = inst.set_real(vr, x);
                // range and finiteness: the table decides (no effect when refused). Under this
                // project's contract a finite value outside the declared range is refused, and
                // a refusal of a value the description admits must say why; an input before
                // initialisation, or a discrete one in Continuous-Time Mode, is left open
                let verdict = |ls: MeLs| match f.input_rules.get(&vr) {
                    Some((rule, discrete)) if f.strict => match ls {
                        MeLs::Instantiated => SetVerdict::Open,
                        MeLs::Continuous if *discrete => SetVerdict::Open,
                        _ => rule.verdict(2, x),
                    },
                    _ => SetVerdict::Open,
                };
                open_call = cfgs.iter().any(|c| verdict(c.ls) != SetVerdict::Valid);
                for &c in &cfgs {
                    if allowed_me(MeFunc::SetReal, c.ls) && verdict(c.ls) != SetVerdict::Invalid {
                        predicted.push((OK, c));
                    }
                    predicted.push((ERROR, c));
                }
            }
            15 => {
                what = "fmi2Terminate".into();
                status = inst.terminate();
                each!(
                    MeFunc::Terminate,
                    true,
                    |c: MeCfg| MeCfg {
                        ls: MeLs::Terminated,
                        ..c
                    },
                    false
                );
                // after fmi2Error the standard's ways on are fmi2Reset, fmi2FreeInstance and
                // fmi2SetFMUstate: an FMU may refuse fmi2Terminate there (the Reference FMUs do)
                for &c in &cfgs {
                    if c.ls == MeLs::Error {
                        predicted.push((ERROR, c));
                    }
                }
            }
            16 => {
                what = "fmi2Reset".into();
                status = inst.reset();
                each!(
                    MeFunc::Reset,
                    true,
                    |_c: MeCfg| MeCfg {
                        ls: MeLs::Instantiated,
                        t: 0.0,
                        start: 0.0
                    },
                    false
                );
            }
            17 => {
                what = "fmi2DoStep (a Co-Simulation function)".into();
                status = inst.step(cfgs[0].t, 0.01);
                each!(MeFunc::CoSimulationOnly, true, |c: MeCfg| c, false);
            }
            _ => {
                // save, or restore what was saved
                match saved.take() {
                    None => {
                        let mut s: FmuState = null_mut();
                        // SAFETY: a live instance, a writable state pointer.
                        status = unsafe { (f.api.get_fmu_state)(inst.c, &mut s) };
                        what = "fmi2GetFMUstate".into();
                        each!(MeFunc::State, true, |c: MeCfg| c, false);
                        if status == OK {
                            saved = Some((s, cfgs.clone()));
                        }
                    }
                    Some((s, from)) => {
                        what = "fmi2SetFMUstate (a saved one)".into();
                        status = inst.set_state(s);
                        for &c in &cfgs {
                            if allowed_me(MeFunc::State, c.ls) {
                                for &k in &from {
                                    predicted.push((
                                        OK,
                                        MeCfg {
                                            start: k.start,
                                            ..k
                                        },
                                    ));
                                }
                            } else {
                                predicted.push((ERROR, c));
                            }
                        }
                        inst.free_state(s);
                    }
                }
            }
        }
        trace.push(format!("{what} -> {}", status_name(status, false)));
        let said: Vec<String> = inst.log.messages.all()[logged..]
            .iter()
            .map(|l| l.3.clone())
            .collect();
        let said = crate::report::said_text(&said);
        let mut next: Vec<MeCfg> = predicted
            .iter()
            .filter(|(s, _)| *s == status)
            .map(|(_, c)| *c)
            .collect();
        // a predicted refusal may also leave the instance in its error state (the standard)
        if status == ERROR && !f.strict {
            let errs: Vec<MeCfg> = next
                .iter()
                .filter(|c| !matches!(c.ls, MeLs::Error | MeLs::Fatal))
                .map(|c| MeCfg {
                    ls: MeLs::Error,
                    ..*c
                })
                .collect();
            next.extend(errs);
        }
        if next.is_empty() {
            let expected: Vec<Status> = predicted.iter().map(|(s, _)| *s).collect();
            let m = format!(
                "{what} returned {} in state {}, where the reference allows {}; the FMU said {said}",
                status_name(status, false),
                crate::report::either(cfgs.iter().map(|c| c.ls.name())),
                status_names(&expected, false)
            );
            let robust = unexpected_is_robustness(status, &expected, errored && f.strict);
            return Err((step, if robust { robustness(m) } else { m }, trace));
        }
        // this project's contract: a valid call succeeds, or the FMU says why it refuses it
        let valid = !open_call
            && predicted.iter().any(|(s, _)| *s == OK)
            && cfgs
                .iter()
                .all(|c| !matches!(c.ls, MeLs::Error | MeLs::Fatal));
        // a reason is a message of status Warning or worse from the call
        let explained = inst.log.messages.all()[logged..]
            .iter()
            .any(|l| l.1 >= WARNING);
        if f.strict && unexplained_refusal(valid, status, explained) {
            let m = format!(
                "{what} returned {} in state {}, where the reference holds the call valid, and the FMU did not say why ({REFUSAL_RULE})",
                status_name(status, false),
                crate::report::either(cfgs.iter().map(|c| c.ls.name())),
            );
            return Err((step, robustness(m), trace));
        }
        let mut dedup: Vec<MeCfg> = Vec::new();
        for c in next {
            if !dedup.contains(&c) {
                dedup.push(c);
            }
        }
        cfgs = dedup;
        // a refusal must say why
        if status == ERROR && inst.log.messages.all().len() == logged && logging_on {
            return Err((
                step,
                robustness(format!(
                    "{what}: fmi2Error without a message, with debug logging on (FMI 2.0.4 §2.1.3: the logger should say why)"
                )),
                trace,
            ));
        }
        errored |= status == ERROR;
    }
    if let Some((s, _)) = saved {
        inst.free_state(s);
    }
    Ok(())
}
