//! A reference model of the FMI 2.0 Co-Simulation life-cycle, written from the standard
//! (FMI 2.0.4 §4.2.4, the state machine and its table of allowed calls) and from
//! docs/bad-input.md, sharing no code with the glue. It predicts the status of every call
//! the fuzzer makes from the call's argument class; where the outcome depends on the
//! model (a value out of its range, a step the model discards) it allows each outcome
//! and follows the one observed. Its state is a set of possible life-cycle
//! configurations, narrowed by every observed status.
use crate::host::{Status, DISCARD, ERROR, FATAL, OK};

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Ls {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

/// The FMI functions, grouped by their row of the standard's table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Func {
    SetDebugLogging,
    SetupExperiment,
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    Get,
    Set,
    DoStep,
    CancelStep,
    State,
    DirectionalDerivative,
    SetInputDerivatives,
    GetOutputDerivatives,
    Status,
}

/// The standard's table: where a function may be called (Co-Simulation columns;
/// StepInProgress and StepCanceled never occur: this FMU's steps are synchronous).
pub fn allowed(f: Func, s: Ls) -> bool {
    use Ls::*;
    let any_but_fatal = s != Fatal;
    match f {
        Func::SetDebugLogging | Func::Reset => any_but_fatal,
        Func::SetupExperiment | Func::EnterInit => s == Instantiated,
        Func::ExitInit => s == Init,
        Func::Terminate => matches!(s, StepComplete | StepFailed | Error),
        Func::Get | Func::DirectionalDerivative => {
            matches!(s, Init | StepComplete | StepFailed | Terminated | Error)
        }
        Func::Set | Func::SetInputDerivatives => matches!(s, Instantiated | Init | StepComplete),
        Func::DoStep => s == StepComplete,
        Func::CancelStep => false,
        Func::State => any_but_fatal,
        Func::GetOutputDerivatives => matches!(s, StepComplete | StepFailed | Terminated | Error),
        Func::Status => matches!(s, StepComplete | StepFailed | Terminated),
    }
}

/// The Model Exchange states (FMI 2.0.4 §3.2.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MeLs {
    Instantiated,
    Init,
    Event,
    Continuous,
    Terminated,
    Error,
    Fatal,
}

impl MeLs {
    /// The state's name in FMI 2.0.4 §3.2.3.
    pub fn name(self) -> &'static str {
        match self {
            MeLs::Instantiated => "instantiated",
            MeLs::Init => "initializationMode",
            MeLs::Event => "eventMode",
            MeLs::Continuous => "continuousTimeMode",
            MeLs::Terminated => "terminated",
            MeLs::Error => "error",
            MeLs::Fatal => "fatal",
        }
    }
}

/// The functions of the Model Exchange table, grouped by row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MeFunc {
    SetDebugLogging,
    SetupExperiment,
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    Get,
    SetReal,
    /// fmi2SetInteger, fmi2SetBoolean, fmi2SetString
    SetOther,
    State,
    DirectionalDerivative,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    /// fmi2GetEventIndicators, fmi2GetContinuousStates
    GetStatesOrIndicators,
    GetDerivatives,
    GetNominals,
    /// Co-Simulation's own functions (doStep, the status queries, the input and
    /// output derivatives): never allowed in a Model Exchange instance.
    CoSimulationOnly,
}

/// The standard's Model Exchange table of allowed calls (FMI 2.0.4 §3.2.3).
pub fn allowed_me(f: MeFunc, s: MeLs) -> bool {
    use MeLs::*;
    let after_init = matches!(s, Event | Continuous | Terminated | Error);
    match f {
        MeFunc::SetDebugLogging | MeFunc::Reset => s != Fatal,
        MeFunc::SetupExperiment | MeFunc::EnterInit => s == Instantiated,
        MeFunc::ExitInit => s == Init,
        MeFunc::Terminate => matches!(s, Event | Continuous | Error),
        MeFunc::Get | MeFunc::DirectionalDerivative | MeFunc::GetStatesOrIndicators => {
            s == Init || after_init
        }
        MeFunc::SetReal => matches!(s, Instantiated | Init | Event | Continuous),
        MeFunc::SetOther => matches!(s, Instantiated | Init | Event),
        MeFunc::State => s != Fatal,
        MeFunc::EnterEventMode | MeFunc::SetTime => matches!(s, Event | Continuous),
        MeFunc::NewDiscreteStates | MeFunc::EnterContinuousTimeMode => s == Event,
        MeFunc::CompletedIntegratorStep | MeFunc::SetContinuousStates => s == Continuous,
        MeFunc::GetDerivatives => after_init,
        MeFunc::GetNominals => s == Instantiated || after_init,
        MeFunc::CoSimulationOnly => false,
    }
}

/// One life-cycle configuration: state, time, stop time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cfg {
    pub ls: Ls,
    pub t: f64,
    pub stop: Option<f64>,
}

/// A call as the oracle sees it: the function and the class of its arguments.
#[derive(Debug, Clone)]
pub enum Call {
    /// `valid`: no category, or a known one through a non-NULL array.
    SetDebugLogging {
        valid: bool,
    },
    Setup {
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    /// `n`: the count; `args_ok`: arrays non-NULL and every reference of the right type.
    Get {
        n: usize,
        args_ok: bool,
    },
    /// `verdict`: what the standard and the description say of the whole call in
    /// `Instantiated`, `Init` and `StepComplete` ([`Settable`]).
    Set {
        n: usize,
        args_ok: bool,
        verdict: [SetVerdict; 3],
    },
    DoStep {
        cp: f64,
        h: f64,
    },
    CancelStep,
    GetState {
        null: bool,
    },
    /// `from`: the configurations recorded with the state, `None` for a NULL state.
    SetState {
        from: Option<Vec<Cfg>>,
    },
    FreeState,
    /// SerializedFMUstateSize + SerializeFMUstate + DeSerializeFMUstate of one state;
    /// `intact`: a state exists, the buffer has its full size and no byte was flipped;
    /// `size_refused`: the FMU refused the size of a state it made (the round trip stopped
    /// there), a valid call under this project's contract.
    SerialRoundTrip {
        intact: bool,
        size_refused: bool,
    },
    DirectionalDerivative {
        args_ok: bool,
    },
    /// `supported`: the FMU states canInterpolateInputs (resp. maxOutputDerivativeOrder ≥ 1),
    /// so an allowed call may succeed, or be refused for its arguments with no effect.
    SetInputDerivatives {
        supported: bool,
    },
    GetOutputDerivatives {
        supported: bool,
    },
    /// `which`: 0 GetStatus, 1 Real, 2 Integer, 3 Boolean, 4 String.
    Status {
        which: u8,
        kind: i32,
        null: bool,
    },
    HugeCount,
}

impl Call {
    /// Whether the standard and the description leave open if the call is valid in `ls` (a
    /// set whose [`SetVerdict`] there is not `Valid`): its refusal needs no reason.
    pub fn open_in(&self, ls: Ls) -> bool {
        match self {
            Call::Set { verdict, .. } => {
                settable_state(ls).is_none_or(|k| verdict[k] != SetVerdict::Valid)
            }
            _ => false,
        }
    }

    fn func(&self) -> Func {
        match self {
            Call::SetDebugLogging { .. } => Func::SetDebugLogging,
            Call::Setup { .. } => Func::SetupExperiment,
            Call::EnterInit => Func::EnterInit,
            Call::ExitInit => Func::ExitInit,
            Call::Terminate => Func::Terminate,
            Call::Reset => Func::Reset,
            Call::Get { .. } | Call::HugeCount => Func::Get,
            Call::Set { .. } => Func::Set,
            Call::DoStep { .. } => Func::DoStep,
            Call::CancelStep => Func::CancelStep,
            Call::GetState { .. }
            | Call::SetState { .. }
            | Call::FreeState
            | Call::SerialRoundTrip { .. } => Func::State,
            Call::DirectionalDerivative { .. } => Func::DirectionalDerivative,
            Call::SetInputDerivatives { .. } => Func::SetInputDerivatives,
            Call::GetOutputDerivatives { .. } => Func::GetOutputDerivatives,
            Call::Status { .. } => Func::Status,
        }
    }
}

/// The communication-point tolerance docs/bad-input.md promises (relative 1e-6 of the
/// step, plus 8 ulps of the time).
pub(crate) fn cp_matches(cp: f64, t: f64, h: f64) -> bool {
    cp.is_finite() && (cp - t).abs() <= 1e-6 * h.abs() + 8.0 * f64::EPSILON * t.abs().max(1.0)
}

/// Every (status, next configuration) the standard and the documented behaviour allow
/// for `call` in `c`.
///
/// `strict` (this project's contract): a set the standard or the description rules out must be
/// refused; without it the model decides.
pub fn outcomes(c: Cfg, call: &Call, strict: bool) -> Vec<(Status, Cfg)> {
    let same = |s: Status| (s, c);
    let with = |s: Status, ls: Ls| (s, Cfg { ls, ..c });
    if !allowed(call.func(), c.ls) {
        return vec![same(ERROR)];
    }
    match call {
        Call::SetDebugLogging { valid } => vec![same(if *valid { OK } else { ERROR })],
        Call::Setup {
            tolerance,
            start,
            stop,
        } => {
            let ok = start.is_finite()
                && stop.is_none_or(|s| !s.is_nan() && s >= *start)
                && tolerance.is_none_or(|t| t.is_finite() && t > 0.0);
            if ok {
                vec![(
                    OK,
                    Cfg {
                        t: *start,
                        stop: *stop,
                        ..c
                    },
                )]
            } else {
                vec![same(ERROR)]
            }
        }
        Call::EnterInit => vec![with(OK, Ls::Init)],
        // the model may refuse its parameters (stays in initialisation mode)
        Call::ExitInit => vec![with(OK, Ls::StepComplete), same(ERROR)],
        // after fmi2Error the standard's ways on are fmi2Reset, fmi2FreeInstance and
        // fmi2SetFMUstate: an FMU may refuse fmi2Terminate there (the Reference FMUs do)
        Call::Terminate if c.ls == Ls::Error => vec![with(OK, Ls::Terminated), same(ERROR)],
        Call::Terminate => vec![with(OK, Ls::Terminated)],
        Call::Reset => vec![(
            OK,
            Cfg {
                ls: Ls::Instantiated,
                t: 0.0,
                stop: None,
            },
        )],
        Call::Get { n, args_ok } => match (n, args_ok) {
            (0, _) => vec![same(OK)],
            (_, false) => vec![same(ERROR)],
            // in initialisation mode a read first initialises, which the model may refuse
            _ if c.ls == Ls::Init => vec![same(OK), same(ERROR)],
            _ => vec![same(OK)],
        },
        Call::HugeCount => vec![same(ERROR)],
        Call::Set {
            n,
            args_ok,
            verdict,
        } => match (n, args_ok) {
            (0, _) => vec![same(OK)],
            (_, false) => vec![same(ERROR)],
            // this project's contract: a variable the state does not let be set, a value
            // outside its range or not finite, is refused
            _ if strict
                && settable_state(c.ls).is_some_and(|k| verdict[k] == SetVerdict::Invalid) =>
            {
                vec![same(ERROR)]
            }
            // otherwise the model's table decides (a refusal of a valid set must say why)
            _ => vec![same(OK), same(ERROR)],
        },
        Call::DoStep { cp, h } => {
            let h = *h;
            if !(h.is_finite() && h > 0.0 && cp_matches(*cp, c.t, h)) {
                return vec![same(ERROR)];
            }
            let tol = 1e-6 * h + 8.0 * f64::EPSILON * c.t.abs().max(1.0);
            if c.stop.is_some_and(|s| c.t + h > s + tol) {
                return vec![same(ERROR)];
            }
            let t1 = c.t + h;
            vec![
                (
                    OK,
                    Cfg {
                        ls: Ls::StepComplete,
                        t: t1,
                        ..c
                    },
                ),
                // a discarded step, or the model ending the run (time advanced)
                with(DISCARD, Ls::StepFailed),
                (
                    DISCARD,
                    Cfg {
                        ls: Ls::StepFailed,
                        t: t1,
                        ..c
                    },
                ),
                // a refused input (no effect) or a failed step (error state)
                same(ERROR),
                with(ERROR, Ls::Error),
                with(FATAL, Ls::Fatal),
            ]
        }
        Call::CancelStep => vec![same(ERROR)],
        Call::GetState { null } => vec![same(if *null { ERROR } else { OK })],
        Call::SetState { from } => match from {
            None => vec![same(ERROR)],
            Some(cfgs) => cfgs.iter().map(|k| (OK, *k)).collect(),
        },
        Call::FreeState => vec![same(OK)],
        Call::SerialRoundTrip {
            size_refused: true, ..
        } if strict => vec![same(OK), same(ERROR)],
        Call::SerialRoundTrip { intact, .. } => vec![same(if *intact { OK } else { ERROR })],
        Call::DirectionalDerivative { args_ok } => {
            if *args_ok {
                vec![same(OK), same(ERROR)]
            } else {
                vec![same(ERROR)]
            }
        }
        Call::SetInputDerivatives { supported } | Call::GetOutputDerivatives { supported } => {
            if *supported {
                vec![same(OK), same(ERROR)]
            } else {
                vec![same(ERROR)]
            }
        }
        // "If a status is required which cannot be retrieved by the slave it returns
        // fmi2Discard" (FMI 2.0.4 §4.2.3): any status may be unavailable; a kind that is
        // none of fmi2StatusKind's may also be refused
        Call::Status { which, kind, null } => {
            let supported = matches!((which, kind), (1, 2) | (3, 3));
            let invalid = !(0..=3).contains(kind);
            if invalid {
                vec![same(DISCARD), same(ERROR)]
            } else if !supported {
                vec![same(DISCARD)]
            } else if *null {
                vec![same(ERROR), same(DISCARD)]
            } else {
                vec![same(OK), same(DISCARD)]
            }
        }
    }
}

/// The rule of this project's contract (`--strict`), in the words findings cite.
pub const REFUSAL_RULE: &str =
    "this project's contract, --strict: a valid call succeeds, or the FMU says why it refuses it";

/// The strict oracle: a call the reference holds `valid` (it predicts success for it in every
/// working state the instance may be in, from the call and the state alone, never from the
/// FMU's answer) must succeed. A model may still refuse one for reasons of its own (a step it
/// discards, parameters that contradict each other at initialisation, an evaluation that
/// fails), but it must say why: a refusal of a valid call without a message of its own is a
/// finding, whatever the debug logging (FMI 3.0 Discards with logging off excepted, which
/// the standard keeps silent: the caller judges those as unexplainable and passes
/// `explained = true`).
pub fn unexplained_refusal(valid: bool, status: Status, explained: bool) -> bool {
    valid && status != OK && !explained
}

/// What the description and the standard say of setting a variable to a value in one state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SetVerdict {
    /// Allowed, and the value is one the variable takes: under this project's contract the
    /// set succeeds, or the model says why it refuses it (a combination of parameters).
    Valid,
    /// Not allowed in the state, or a finite value outside the declared range: under this
    /// project's contract the set is refused (docs/bad-input.md); the standard's reading
    /// leaves it to the model.
    Invalid,
    /// The standard's text leaves it open (an input before initialisation: FMI 2.0.4's
    /// table leaves inputs out of Instantiated, where hosts set them and FMI 3.0 allows it),
    /// or the description does not state the range in full (a declared type, whose range
    /// fmu-check does not read), a value that is not finite (the standard does not forbid
    /// one where no range is declared), or a Boolean that is neither fmi2True nor fmi2False.
    Open,
}

impl SetVerdict {
    /// The verdict on a call that sets several variables: invalid if one is, else open if one
    /// is, else valid.
    pub fn all(verdicts: impl IntoIterator<Item = SetVerdict>) -> SetVerdict {
        verdicts
            .into_iter()
            .fold(SetVerdict::Valid, |a, b| match (a, b) {
                (SetVerdict::Invalid, _) | (_, SetVerdict::Invalid) => SetVerdict::Invalid,
                (SetVerdict::Open, _) | (_, SetVerdict::Open) => SetVerdict::Open,
                _ => SetVerdict::Valid,
            })
    }
}

/// When FMI 2.0 lets a variable be set (FMI 2.0.4 §4.2.4, the table of the Co-Simulation
/// state machine, and the defaults of `initial` in §2.2.7), written from the standard's text,
/// not from the exporter's rules: in Instantiated a variable that is not a constant and has
/// initial = exact or approx; in Initialization Mode one that is not a constant and has
/// initial = exact, or an input; in Step Complete an input or a tunable parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settable {
    /// In Instantiated, Init and StepComplete ([`settable_state`]).
    pub in_state: [SetVerdict; 3],
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The description states the variable's range in full (no declared type).
    pub range_known: bool,
    pub boolean: bool,
}

/// The index of `ls` in [`Settable::in_state`] (none for the states that set nothing).
pub fn settable_state(ls: Ls) -> Option<usize> {
    match ls {
        Ls::Instantiated => Some(0),
        Ls::Init => Some(1),
        Ls::StepComplete => Some(2),
        _ => None,
    }
}

impl Settable {
    /// From the attributes as the description writes them (`initial` as given, or None).
    pub fn new(
        causality: &str,
        variability: &str,
        initial: Option<&str>,
        min: Option<f64>,
        max: Option<f64>,
    ) -> Settable {
        use SetVerdict::*;
        // the default of initial (FMI 2.0.4 §2.2.7, the table of causality × variability)
        let initial = initial.unwrap_or(match (causality, variability) {
            ("parameter", _) => "exact",
            ("output" | "local", "constant") => "exact",
            ("input" | "independent", _) => "",
            _ => "calculated",
        });
        let constant = variability == "constant";
        let input = causality == "input";
        let yes = |b: bool| if b { Valid } else { Invalid };
        Settable {
            in_state: [
                if input {
                    Open
                } else {
                    yes(!constant && matches!(initial, "exact" | "approx"))
                },
                yes(!constant && initial == "exact" || input),
                yes(input || (causality == "parameter" && variability == "tunable")),
            ],
            min,
            max,
            range_known: true,
            boolean: false,
        }
    }

    /// What setting the variable to `value` in state `k` ([`settable_state`]) is.
    pub fn verdict(&self, k: usize, value: f64) -> SetVerdict {
        let in_range = self.min.is_none_or(|m| value >= m) && self.max.is_none_or(|m| value <= m);
        let value_verdict = if self.boolean {
            if value == 0.0 || value == 1.0 {
                SetVerdict::Valid
            } else {
                SetVerdict::Open
            }
        } else if !value.is_finite() || !self.range_known {
            SetVerdict::Open
        } else if in_range {
            SetVerdict::Valid
        } else {
            SetVerdict::Invalid
        };
        SetVerdict::all([self.in_state[k], value_verdict])
    }

    /// Whether `value` is finite and inside the declared range (an input's value that the
    /// description admits, for the Model Exchange sequences).
    pub fn admits(&self, value: f64) -> bool {
        self.range_known && value.is_finite() && self.verdict(2, value) == SetVerdict::Valid
    }
}

impl Ls {
    /// The state's name in FMI 2.0.4 §4.2.4.
    pub fn name(self) -> &'static str {
        match self {
            Ls::Instantiated => "instantiated",
            Ls::Init => "initializationMode",
            Ls::StepComplete => "stepComplete",
            Ls::StepFailed => "stepFailed",
            Ls::Terminated => "terminated",
            Ls::Error => "error",
            Ls::Fatal => "fatal",
        }
    }
}

/// The states the configurations `cfgs` may be in, by name ("instantiated or error").
pub fn states(cfgs: &[Cfg]) -> String {
    format!(
        "state {}",
        crate::report::either(cfgs.iter().map(|c| c.ls.name()))
    )
}

impl Call {
    /// The call's arguments as the reference classes them, in words.
    pub fn args(&self) -> String {
        let opt = |x: &Option<f64>| x.map_or("undefined".to_string(), |v| v.to_string());
        match self {
            Call::SetDebugLogging { valid: true } => "(no category, or known ones)".into(),
            Call::SetDebugLogging { valid: false } => {
                "(a category not in <LogCategories>, or a NULL array)".into()
            }
            Call::Setup {
                tolerance,
                start,
                stop,
            } => format!(
                "(tolerance {}, start {start}, stop {})",
                opt(tolerance),
                opt(stop)
            ),
            Call::Get { n, args_ok } | Call::Set { n, args_ok, .. } => format!(
                "({n} values{})",
                if *args_ok || *n == 0 {
                    ""
                } else {
                    ", an unknown or mistyped reference or a NULL array"
                }
            ),
            Call::DoStep { cp, h } => format!("(currentCommunicationPoint {cp}, step {h})"),
            Call::GetState { null: true } => "(a NULL FMUstate pointer)".into(),
            Call::SetState { from: None } => "(a NULL FMUstate)".into(),
            Call::SetState { from: Some(_) } => "(a state saved before)".into(),
            Call::SerialRoundTrip { intact: false, .. } => {
                "(no state, a short buffer or a flipped byte)".into()
            }
            Call::DirectionalDerivative { args_ok: false }
            | Call::SetInputDerivatives { supported: false }
            | Call::GetOutputDerivatives { supported: false } => {
                "(not provided by the FMU, or an unknown reference)".into()
            }
            Call::Status { kind, null, .. } => format!(
                "(status kind {kind}{})",
                if *null { ", a NULL value pointer" } else { "" }
            ),
            Call::HugeCount => "(2^30 values)".into(),
            _ => String::new(),
        }
    }
}

/// The oracle: the set of configurations the instance may be in.
pub struct Oracle {
    pub now: Vec<Cfg>,
    /// This project's contract (`--strict`): a refused call leaves the instance as it was,
    /// and a valid call succeeds or is refused with a reason ([`unexplained_refusal`]).
    /// Without it, the instance may also enter the error state after any fmi2Error, as the
    /// standard lets it (only the error state's calls are then allowed: reads, FMU states,
    /// Reset).
    pub strict: bool,
}

impl Default for Oracle {
    /// A freshly instantiated FMU.
    fn default() -> Self {
        Oracle {
            now: vec![Cfg {
                ls: Ls::Instantiated,
                t: 0.0,
                stop: None,
            }],
            strict: true,
        }
    }
}

impl Oracle {
    pub fn new() -> Self {
        Self::default()
    }

    /// Moves the reference on by `call`'s observed `status`; when no configuration allows
    /// it, or under `strict` a call the reference holds valid is refused without a reason
    /// ([`unexplained_refusal`]), says so ([`Unexpected`]) and stays where it was.
    ///
    /// `explained`: the FMU logged a message of status Warning or worse during the call.
    pub fn observe(
        &mut self,
        call: &Call,
        status: Status,
        explained: bool,
    ) -> Result<(), Unexpected> {
        // valid: every configuration the instance may be in is a working one (not the error
        // or fatal state) and predicts success
        // a status query's Discard ("not available") and a step's Discard (a partial step,
        // or the model ending the run, FMI 2.0.4 §4.2.3) are answers, not refusals
        let answer = matches!(call, Call::Status { .. })
            || (matches!(call, Call::DoStep { .. }) && status == DISCARD);
        let valid = !answer
            && self.now.iter().all(|c| {
                !matches!(c.ls, Ls::Error | Ls::Fatal)
                    && !call.open_in(c.ls)
                    && outcomes(*c, call, self.strict).iter().any(|o| o.0 == OK)
            });
        let mut next: Vec<Cfg> = Vec::new();
        let mut predicted: Vec<Status> = Vec::new();
        for c in &self.now {
            for (s, n) in outcomes(*c, call, self.strict) {
                if !predicted.contains(&s) {
                    predicted.push(s);
                }
                if s == status && !next.contains(&n) {
                    next.push(n);
                }
                // a refusal the reference predicts may also put the instance in the error
                // state (never one it does not predict)
                let e = Cfg { ls: Ls::Error, ..n };
                if s == status
                    && s == ERROR
                    && !self.strict
                    && !matches!(n.ls, Ls::Error | Ls::Fatal)
                    && !next.contains(&e)
                {
                    next.push(e);
                }
            }
        }
        if next.is_empty() {
            return Err(Unexpected {
                message: format!(
                    "returned {} in {}, where the reference allows {}",
                    crate::report::status_name(status, false),
                    states(&self.now),
                    crate::report::status_names(&predicted, false)
                ),
                predicted,
                silent_refusal: false,
            });
        }
        if self.strict && unexplained_refusal(valid, status, explained) {
            return Err(Unexpected {
                message: format!(
                    "refused with {} in {}, where the reference holds the call valid, and the FMU did not say why ({REFUSAL_RULE})",
                    crate::report::status_name(status, false),
                    states(&self.now),
                ),
                predicted,
                silent_refusal: true,
            });
        }
        self.now = next;
        Ok(())
    }

    /// The time the host should pass as the communication point (all configurations
    /// agree on it in these sequences).
    pub fn time(&self) -> f64 {
        self.now[0].t
    }
}

/// An answer the reference does not allow ([`Oracle::observe`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Unexpected {
    /// What was answered, in which states, and what the reference allows there.
    pub message: String,
    /// The statuses the reference predicted for the call.
    pub predicted: Vec<Status>,
    /// The answer was allowed, but refuses a valid call without a reason: it breaks this
    /// project's contract (`strict`), not the standard.
    pub silent_refusal: bool,
}

/// The FMI 3.0 states an instance of an FMU without clocks or configuration mode can be
/// in (FMI 3.0 §2.3, §3.2, §4.2), plus `Error` after a call failed (FMI 3.0: "the FMU
/// enters state Terminated", so it allows what Terminated allows). A discarded fmi3DoStep
/// leaves the FMU "in the same state as before the call": Step Mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Ls3 {
    Instantiated,
    Init,
    Event,
    Step,
    Continuous,
    Terminated,
    Error,
    Fatal,
}

impl Ls3 {
    /// The state's name in FMI 3.0 §2.3 ("Error" is the Terminated an error leads to).
    pub fn name(self) -> &'static str {
        match self {
            Ls3::Instantiated => "Instantiated",
            Ls3::Init => "Initialization Mode",
            Ls3::Event => "Event Mode",
            Ls3::Step => "Step Mode",
            Ls3::Continuous => "Continuous-Time Mode",
            Ls3::Terminated => "Terminated",
            Ls3::Error => "Terminated (after an fmi3Error)",
            Ls3::Fatal => "the fatal state",
        }
    }
}

/// The FMI 3.0 functions the FMI 3.0 sequences call, grouped where the standard's lists
/// treat them alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Func3 {
    SetDebugLogging,
    Reset,
    /// fmi3GetFMUState, fmi3SetFMUState, fmi3FreeFMUState
    State,
    EnterInit,
    ExitInit,
    Terminate,
    GetFloat64,
    SetFloat64,
    EnterEventMode,
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    EnterStepMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    /// fmi3GetContinuousStateDerivatives, fmi3GetContinuousStates, fmi3GetEventIndicators
    GetStates,
    GetNominals,
    DoStep,
}

/// FMI 3.0's allowed calls for `f` in `s`, for Model Exchange (`me`) or Co-Simulation
/// with or without event mode (`event_mode`), written from the "Allowed Function Calls"
/// of each state in FMI 3.0 §2.3.2–§2.3.8 (common states), §3.2.1 (Continuous-Time Mode)
/// and §4.2.1 (Step Mode), and the super states FMU State Settable and Initialized.
pub fn allowed3(f: Func3, s: Ls3, me: bool, event_mode: bool) -> bool {
    use Ls3::*;
    // an error leads to Terminated; FMI 3.0 allows there what it allows in Terminated
    let terminated = matches!(s, Terminated | Error);
    let cs = !me;
    match f {
        Func3::SetDebugLogging | Func3::Reset | Func3::State => s != Fatal,
        Func3::EnterInit => s == Instantiated,
        Func3::ExitInit => s == Init,
        // the super state Initialized: Event Mode, Step Mode, Continuous-Time Mode
        Func3::Terminate => matches!(s, Event | Step | Continuous),
        Func3::GetFloat64 => s != Fatal,
        Func3::SetFloat64 => matches!(s, Instantiated | Init | Event | Step | Continuous),
        Func3::EnterEventMode if me => s == Continuous,
        Func3::EnterEventMode => event_mode && s == Step,
        Func3::UpdateDiscreteStates => (me || event_mode) && s == Event,
        Func3::EnterContinuousTimeMode => me && s == Event,
        Func3::EnterStepMode => cs && event_mode && s == Event,
        Func3::CompletedIntegratorStep | Func3::SetTime | Func3::SetContinuousStates => {
            me && s == Continuous
        }
        Func3::GetStates | Func3::GetNominals => {
            me && (matches!(s, Init | Event | Continuous) || terminated)
        }
        Func3::DoStep => cs && s == Step,
    }
}
