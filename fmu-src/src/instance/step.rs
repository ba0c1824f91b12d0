//! Co-Simulation's step: its checks, the advance of the model and the clock, the pieces
//! of an early-returning step, input and output derivatives, cancel and the status getters.
use super::values::lookup;
use super::*;

impl<M: FmuModel> Instance<M> {
    pub fn do_step(&mut self, current: f64, h: f64) -> Res {
        if let Err(s) = self.check_step(current, h) {
            return s;
        }
        self.advance(h, false).0
    }

    /// The checks of a doStep before anything moves: the state, a positive finite step
    /// from the FMU's own time, not past the stop time, no event waiting for Event Mode.
    pub(crate) fn check_step(&mut self, current: f64, h: f64) -> Result<(), Res> {
        self.trace_call(Op::DoStep, || {
            format!("currentCommunicationPoint = {current}, communicationStepSize = {h}")
        });
        self.allowed(Op::DoStep)?;
        if !(h.is_finite() && h > 0.0) {
            return Err(self.report(GlueError::invalid(
                Op::DoStep,
                format!("communicationStepSize {h} must be positive and finite"),
            )));
        }
        let t = self.clock.time;
        let tol = self.clock.tolerance(h);
        if !current.is_finite() || (current - t).abs() > tol {
            return Err(self.report(GlueError::invalid(
                Op::DoStep,
                format!("currentCommunicationPoint {current} does not match the FMU's time {t}"),
            )));
        }
        if let Some(stop) = self.clock.stop {
            if t + h > stop + tol {
                return Err(self.report(GlueError::invalid(
                    Op::DoStep,
                    format!("a step of {h} s from {t} s passes the stop time {stop} s"),
                )));
            }
        }
        if self.model.event_pending() {
            return Err(self.report(GlueError::invalid(
                Op::DoStep,
                format!(
                    "the last step returned early at {t} s with eventHandlingNeeded: call fmi3EnterEventMode and fmi3UpdateDiscreteStates before the next step"
                ),
            )));
        }
        Ok(())
    }

    /// The step's end within the clock's tolerance of `t_end` (a sub-step ending there is the
    /// last one).
    pub(crate) fn reached(&self, t_end: f64, h: f64) -> bool {
        self.clock.time >= t_end - self.clock.tolerance(h)
    }

    /// Advances the model by `h` from the current time (after [`Instance::check_step`]);
    /// `early`: the FMI 3.0 host allows early return, so the model may stop at an event
    /// inside the step (the time it stopped at comes back). A failed step leaves model and
    /// clock as they were.
    pub(crate) fn advance(&mut self, h: f64, early: bool) -> (Res, Option<f64>) {
        let t = self.clock.time;
        let tol = self.clock.tolerance(h);
        let before = self.model.step_checkpoint();
        let mut log = self.new_log();
        let r = if early {
            self.model
                .do_step_early(t, h, self.event_mode_used(), &mut log)
                .and_then(|e| match e.stopped_at {
                    Some(s) if !(s.is_finite() && s >= t && s <= t + h + tol) => {
                        Err(ModelError::Failed(format!(
                            "the model stopped its step at {s} s, outside [{t}, {}] s",
                            t + h
                        )))
                    }
                    _ => Ok(e),
                })
        } else {
            self.model.do_step(t, h, &mut log).map(|end| EarlyStep {
                end,
                stopped_at: None,
            })
        };
        self.flush(log);
        let r = r.and_then(
            |end| match first_non_finite_output(&self.table, &self.model) {
                Some(bad) => Err(ModelError::Failed(format!(
                    "the step produced {bad}; the state before the step is kept"
                ))),
                None => Ok(end),
            },
        );
        match r {
            Ok(EarlyStep { end, stopped_at }) => {
                match stopped_at {
                    // an event within round-off of the step's end: the step's end, the event kept
                    Some(s) if s >= t + h - tol => self.clock.advance(h),
                    Some(s) => {
                        self.clock.time = s;
                        self.clock.compensation = 0.0;
                        let name = Func::from(Op::DoStep).name(self.standard);
                        self.trace(|| format!("{name}: returns early at {s} s (an event)"));
                    }
                    None => self.clock.advance(h),
                }
                if let StepEnd::Terminate(why) = end {
                    self.terminate_requested = true;
                    let why = format!("the model ended the simulation: {why}");
                    let s = match self.standard {
                        // FMI 2.0: fmi2Discard, and fmi2Terminated answers true
                        Standard::Fmi2 => {
                            self.state = FmiState::StepFailed;
                            self.report(GlueError::Ended {
                                func: Op::DoStep.into(),
                                why,
                            })
                        }
                        // FMI 3.0: fmi3OK with terminateSimulation, still in Step Mode
                        // until the importer calls fmi3Terminate (a discard would leave
                        // the outputs undefined)
                        Standard::Fmi3 => {
                            let name = Func::from(Op::DoStep).name(self.standard);
                            self.log(Status::Ok, "logEvents", &format!("{name}: {why}"));
                            Status::Ok
                        }
                    };
                    return (s, stopped_at);
                }
                (Status::Ok, stopped_at)
            }
            Err(e) => {
                self.model.undo_step(before);
                (self.model_failed(Op::DoStep, &e, true), None)
            }
        }
    }

    /// What an early return requested after an intermediate update needs to go back: the
    /// model and the clock as they were.
    pub(crate) fn sub_checkpoint(&self) -> (Box<dyn std::any::Any>, Clock) {
        (self.model.step_checkpoint(), self.clock)
    }

    /// Puts back what [`Instance::sub_checkpoint`] kept. `keep_inputs`: the registered
    /// intermediate inputs keep the values the host set last (FMI 3.0: "the values set last
    /// remain"), the rest of the model goes back.
    pub(crate) fn sub_restore(
        &mut self,
        (m, c): (Box<dyn std::any::Any>, Clock),
        keep_inputs: bool,
    ) {
        let table = self.table.shared();
        let inputs: Vec<(&Variable<M>, f64)> = if keep_inputs {
            self.intermediate_vrs()
                .iter()
                .filter_map(|vr| table.get(*vr))
                .filter(|v| v.causality == Causality::Input)
                .filter_map(|v| match &v.access {
                    Access::Real(g, Some(_)) => Some((v, g(&self.model))),
                    _ => None,
                })
                .collect()
        } else {
            Vec::new()
        };
        self.model.undo_step(m);
        self.clock = c;
        for (v, x) in inputs {
            if let Access::Real(_, Some(set)) = &v.access {
                set(&mut self.model, x);
            }
        }
    }

    /// Ends a step early exactly at `at` (FMI 3.0: the time the host asked for, reached by
    /// the pieces within round-off).
    pub(crate) fn land_at(&mut self, at: f64) {
        self.clock.time = at;
        self.clock.compensation = 0.0;
    }

    /// Ends a whole step as one step of `h` from `start` would (the pieces' sum, within
    /// round-off of it, replaced by the compensated sum).
    pub(crate) fn land_step(&mut self, start: Clock, h: f64) {
        self.clock = start;
        self.clock.advance(h);
    }

    /// The clock, for a step's start ([`Instance::land_step`]).
    pub(crate) fn clock(&self) -> Clock {
        self.clock
    }

    /// The host handles events in Event Mode (FMI 3.0 Co-Simulation `eventModeUsed`).
    pub(crate) fn event_mode_used(&self) -> bool {
        self.cs3.as_ref().is_some_and(|c| c.event_mode_used)
    }

    /// The variables the host registered for Intermediate Update Mode.
    pub(crate) fn intermediate_vrs(&self) -> &[u32] {
        self.cs3.as_ref().map_or(&[], |c| &c.intermediate_vrs)
    }

    /// Whether the host asked for early return and the model can stop at events.
    pub(crate) fn returns_early(&self) -> bool {
        self.cs3.as_ref().is_some_and(|c| c.early_return_allowed) && M::RETURNS_EARLY_AT_EVENTS
    }

    /// fmi2SetRealInputDerivatives: first derivatives of Real inputs, every element checked
    /// (an input, order 1, finite, accepted by the model) before any is taken.
    pub fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Res {
        const F: Op = Op::SetRealInputDerivatives;
        self.trace_call(F, || {
            format!("vr = {vrs:?}, order = {orders:?}, value = {values:?}")
        });
        if !M::INTERPOLATES_INPUTS {
            return self.unsupported(
                F,
                "canInterpolateInputs=\"false\": inputs are held constant over a step",
            );
        }
        if let Err(s) = self.allowed(F) {
            return s;
        }
        let table = self.table.shared();
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let v = match lookup(&table, F, vr, BaseType::Real) {
                Ok(v) => v,
                Err(e) => return self.report(e),
            };
            let why = if v.causality != Causality::Input {
                Some(format!("'{}' is not an input", v.name))
            } else if order != 1 {
                Some(format!(
                    "order {order} for '{}': this FMU interpolates inputs linearly (order 1 only)",
                    v.name
                ))
            } else if !value.is_finite() {
                Some(format!("the derivative of '{}' is {value}", v.name))
            } else {
                self.model
                    .input_derivative_refused(vr, value)
                    .map(|w| format!("'{}': {w}", v.name))
            };
            if let Some(why) = why {
                return self.report(GlueError::invalid(F, why));
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            self.model.set_input_derivative(vr, value);
        }
        Status::Ok
    }

    /// fmi2GetRealOutputDerivatives: first derivatives of Real outputs at the current
    /// communication point, from the model.
    pub fn output_derivatives(&mut self, vrs: &[u32], orders: &[i32], out: &mut [f64]) -> Res {
        const F: Op = Op::GetRealOutputDerivatives;
        self.trace_call(F, || format!("vr = {vrs:?}, order = {orders:?}"));
        if M::MAX_OUTPUT_DERIVATIVE_ORDER == 0 {
            return self.unsupported(F, "maxOutputDerivativeOrder=\"0\"");
        }
        if let Err(s) = self.allowed(F) {
            return s;
        }
        let table = self.table.shared();
        for (i, (&vr, &order)) in vrs.iter().zip(orders).enumerate() {
            let v = match lookup(&table, F, vr, BaseType::Real) {
                Ok(v) => v,
                Err(e) => return self.report(e),
            };
            if let Err(m) = self.intermediate_ok(v, false) {
                return self.report(GlueError::invalid(F, m));
            }
            let r = if v.causality != Causality::Output {
                Err(format!("'{}' is not an output", v.name))
            } else if order < 1 || order as u32 > M::MAX_OUTPUT_DERIVATIVE_ORDER {
                Err(format!(
                    "order {order} for '{}': maxOutputDerivativeOrder is {}",
                    v.name,
                    M::MAX_OUTPUT_DERIVATIVE_ORDER
                ))
            } else {
                self.model
                    .output_derivative(vr)
                    .map_err(|w| format!("'{}': {w}", v.name))
                    .and_then(|x| {
                        if x.is_finite() {
                            Ok(x)
                        } else {
                            Err(format!("the derivative of '{}' is {x}", v.name))
                        }
                    })
            };
            match r {
                Ok(x) => out[i] = x,
                Err(why) => return self.report(GlueError::invalid(F, why)),
            }
        }
        Status::Ok
    }

    pub fn cancel_step(&mut self) -> Res {
        // Steps are synchronous: there is never one to cancel.
        match self.allowed(Op::CancelStep) {
            Err(s) => s,
            Ok(()) => Status::Ok,
        }
    }

    /// fmi2LastSuccessfulTime (kind 2) is the only Real status.
    pub fn get_real_status(&mut self, kind: i32) -> Result<f64, Res> {
        self.allowed(Op::GetRealStatus)?;
        if kind == 2 {
            // a failed step leaves the time where it was: the time is the last success
            Ok(self.clock.time)
        } else {
            Err(self.report(GlueError::NoStatus {
                func: Op::GetRealStatus.into(),
                why: format!("status kind {kind} has no Real value (only fmi2LastSuccessfulTime)"),
            }))
        }
    }
    /// fmi2Terminated (kind 3) is the only Boolean status.
    pub fn get_boolean_status(&mut self, kind: i32) -> Result<bool, Res> {
        self.allowed(Op::GetBooleanStatus)?;
        if kind == 3 {
            Ok(self.terminate_requested)
        } else {
            Err(self.report(GlueError::NoStatus {
                func: Op::GetBooleanStatus.into(),
                why: format!("status kind {kind} has no Boolean value (only fmi2Terminated)"),
            }))
        }
    }
}

/// The first Real output or local that is not finite, described. A model that vouches for
/// all of them ([`FmuModel::computed_reals_finite`]) spares the walk over every getter.
pub(super) fn first_non_finite_output<M: FmuModel>(
    table: &VariableTable<M>,
    m: &M,
) -> Option<String> {
    if m.computed_reals_finite() == Some(true) {
        return None;
    }
    table.computed_reals().find_map(|v| match &v.access {
        Access::Real(g, _) => {
            let x = g(m);
            (!x.is_finite()).then(|| format!("'{}' = {x}", v.name))
        }
        _ => None,
    })
}
