//! FMI 3.0 Co-Simulation's part of an instance and its step driver: fmi3DoStep in pieces
//! between intermediate updates, with early return, as safe code. The C shell
//! (`ffi::fmi3::do_step3`) only loops around the host's callback:
//!
//! ```text
//! begin_step3 → ( step_piece → [host's callback] → after_callback )* → finish_step3
//! ```
//!
//! Each call borrows the instance for itself alone, so the host can call the instance back
//! from inside its callback (Intermediate Update Mode, the core's `StepInProgress`).
use crate::error::GlueError;
use crate::instance::cs3::{IntermediateCall, IntermediateUpdate};
use crate::instance::Instance;
use crate::lifecycle::{Clock, FmiState};
use crate::model::{FmuModel, Status};
use crate::ops::fmi3::Fmi3Fn;
use model_description::Causality;
use std::any::Any;

/// One fmi3DoStep in progress: what its pieces need to know, from its checks on.
pub struct Step3 {
    h: f64,
    /// The clock at the step's start, and the model there when the step runs in pieces.
    start: Clock,
    start_model: Option<Box<dyn Any>>,
    hook: Option<IntermediateUpdate>,
    may_return_early: bool,
    /// The model had asked to end the run before this step.
    was_ending: bool,
    /// The host may set something in its callbacks (an input registered).
    sets_inputs: bool,
    /// The step's end: the whole step, or the time the host asked to return at.
    t_end: f64,
    /// Where the step ends early, when it does at a time the host asked for.
    landing: Option<f64>,
    early: bool,
    /// The last piece's start, to take it again up to an earlier time the host asks for.
    back: Option<(Box<dyn Any>, Clock)>,
    /// The time of the intermediate update in progress.
    paused_at: f64,
    worst: Status,
}

impl Step3 {
    /// Takes the status of one of the step's calls; false when the step cannot go on.
    pub fn note(&mut self, s: Status) -> bool {
        self.worst = self.worst.max(s);
        self.worst <= Status::Warning
    }
    /// The worst status the step's calls returned.
    pub fn worst(&self) -> Status {
        self.worst
    }
}

/// What fmi3DoStep writes through its output arguments.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutcome {
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

impl<M: FmuModel> Instance<M> {
    /// fmi3DoStep's checks: allowed now, none of the output arguments NULL (`nulls` names
    /// each with whether it is), a valid step. `Err`: the call's status, nothing changed.
    pub fn begin_step3(
        &mut self,
        current: f64,
        h: f64,
        nulls: &[(&str, bool)],
    ) -> Result<Step3, Status> {
        self.allowed3(Fmi3Fn::DoStep)?;
        if let Some((name, _)) = nulls.iter().find(|(_, null)| *null) {
            return Err(self.report(GlueError::invalid(
                Fmi3Fn::DoStep,
                format!("'{name}' is NULL"),
            )));
        }
        self.check_step(current, h)?;
        let (hook, may_return_early) = match &self.cs3 {
            Some(c) => (c.hook.clone(), c.early_return_allowed),
            None => (None, false),
        };
        let sets_inputs = self.intermediate_vrs().iter().any(|vr| {
            self.table
                .get(*vr)
                .is_some_and(|v| v.causality == Causality::Input)
        });
        let start = self.clock();
        Ok(Step3 {
            h,
            start,
            start_model: hook.as_ref().map(|_| self.sub_checkpoint().0),
            hook,
            may_return_early,
            was_ending: self.terminate_requested,
            sets_inputs,
            t_end: start.time + h,
            landing: None,
            early: false,
            back: None,
            paused_at: start.time,
            worst: Status::Ok,
        })
    }

    /// One piece of the step: to the model's next intermediate point, or to the step's end.
    /// `Some`: the host's callback is due with these arguments (the instance is in
    /// Intermediate Update Mode until [`Instance::after_callback`]).
    pub fn step_piece(
        &mut self,
        d: &mut Step3,
    ) -> (Status, Option<(IntermediateUpdate, IntermediateCall)>) {
        let t = self.time();
        let mut piece = d.t_end - t;
        if d.hook.is_some() {
            let p = self.model().next_intermediate_point(t, d.t_end);
            if p.is_finite() && p > t && p < d.t_end - self.clock().tolerance(d.h) {
                piece = p - t;
            }
            if d.may_return_early {
                d.back = Some(self.sub_checkpoint());
            }
        }
        let (st, stopped) = self.advance(piece, self.returns_early());
        if st > Status::Warning {
            return (st, None);
        }
        if stopped.is_some() || (self.terminate_requested && !d.was_ending) {
            // the model stopped at an event, or ended the run: the step ends where it is
            d.early = true;
            d.landing = None;
            return (st, None);
        }
        let Some(hook) = d.hook.clone() else {
            return (st, None);
        };
        // after every piece, the last too: the host may still ask for an earlier end
        let t_now = self.time();
        if let Some(c) = self.cs3.as_mut() {
            c.intermediate_access = (true, d.sets_inputs);
        }
        self.state = FmiState::StepInProgress;
        d.paused_at = t_now;
        let call = IntermediateCall {
            time: t_now,
            may_set_inputs: d.sets_inputs,
            may_return_early: d.may_return_early,
        };
        (st, Some((hook, call)))
    }

    /// After the host's callback answered (`requested`, `at`): back to Step Mode, and the
    /// step's end moved to where the host asked, if it may. The flag: the step is over.
    pub fn after_callback(&mut self, d: &mut Step3, requested: bool, at: f64) -> (Status, bool) {
        const NAME: &str = "fmi3DoStep";
        let t_now = d.paused_at;
        match self.state() {
            FmiState::StepInProgress => {}
            // a panic in a call the host made from the callback
            FmiState::Fatal => return (Status::Fatal, false),
            _ => {
                let msg = format!(
                    "{NAME}: the instance failed during the intermediate update at {t_now} s"
                );
                return (self.fail(Status::Error, &msg), false);
            }
        }
        self.state = FmiState::StepComplete;
        if let Some(c) = self.cs3.as_mut() {
            c.intermediate_access = (false, false);
        }
        if !(requested && d.may_return_early) {
            return (Status::Ok, self.reached(d.t_end, d.h));
        }
        d.early = true;
        if !at.is_finite() || at > t_now {
            // later than here: compute up to it (no later than the step's end)
            if at.is_finite() && at < d.t_end {
                d.t_end = at;
                d.landing = Some(at);
            }
            return (Status::Ok, self.reached(d.t_end, d.h));
        }
        let tol = self.clock().tolerance(d.h);
        if at >= t_now - tol {
            d.landing = Some(t_now);
            return (Status::Ok, true);
        }
        // before here: take the last piece again, from its start to that time, the inputs
        // the host set last kept
        if let Some(b) = d.back.take() {
            self.sub_restore(b, true);
        }
        let t = self.time();
        if at > t + tol {
            d.landing = None;
            let (st, stopped) = self.advance(at - t, self.returns_early());
            if st <= Status::Warning && stopped.is_none() && !self.terminate_requested {
                d.landing = Some(at);
            }
            return (st, true);
        }
        d.landing = Some(t);
        if at < t - tol {
            let msg = format!(
                "{NAME}: earlyReturnTime {at} s lies before the intermediate update at {t} s, which the host accepted: the step returns there"
            );
            self.log(Status::Warning, "logStatusWarning", &msg);
            return (Status::Warning, true);
        }
        (Status::Ok, true)
    }

    /// The step's end: where the clock lands, and what fmi3DoStep reports. A failed step
    /// goes back whole (a discarded step leaves the FMU as it was before the call).
    pub fn finish_step3(&mut self, d: Step3) -> StepOutcome {
        if d.worst > Status::Warning {
            if d.hook.is_some() && self.state() != FmiState::Fatal {
                if let Some(m) = d.start_model {
                    self.sub_restore((m, d.start), false);
                }
            }
            return StepOutcome {
                event_handling_needed: false,
                terminate_simulation: self.terminate_requested,
                early_return: false,
                last_successful_time: self.time(),
            };
        }
        let tol = self.clock().tolerance(d.h);
        let whole = d.start.time + d.h;
        if self.reached(whole, d.h) {
            self.land_step(d.start, d.h);
        } else if let Some(t) = d.landing.filter(|t| (self.time() - t).abs() <= tol) {
            self.land_at(t);
        }
        StepOutcome {
            event_handling_needed: d.early
                && self.event_mode_used()
                && self.model().event_pending(),
            early_return: d.early && d.may_return_early && !self.reached(whole, d.h),
            terminate_simulation: self.terminate_requested,
            last_successful_time: self.time(),
        }
    }
}
