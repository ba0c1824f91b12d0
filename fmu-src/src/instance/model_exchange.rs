//! Model Exchange: event and continuous-time modes, time, states, derivatives, event
//! indicators and nominals.
use super::*;

impl<M: FmuModel> Instance<M> {
    /// The number of continuous states (Model Exchange).
    pub fn state_count(&self) -> usize {
        self.table.state_count()
    }

    /// Checks that an array call of Model Exchange passes exactly `expected` elements.
    pub(super) fn me_count(
        &mut self,
        func: Op,
        what: &str,
        n: usize,
        expected: usize,
    ) -> Result<(), Res> {
        if n == expected {
            Ok(())
        } else {
            Err(self.report(GlueError::invalid(
                func,
                format!("{n} {what} given, the model has {expected}"),
            )))
        }
    }

    pub fn enter_event_mode(&mut self) -> Res {
        if let Err(s) = self.allowed(Op::EnterEventMode) {
            return s;
        }
        if self.interface == Interface::CoSimulation && !self.event_mode_used() {
            return self.report(GlueError::invalid(
                Op::EnterEventMode,
                "the importer instantiated this FMU with eventModeUsed = false",
            ));
        }
        self.state = FmiState::EventMode;
        Status::Ok
    }

    /// fmi3EnterStepMode (FMI 3.0 Co-Simulation with event mode): from Event Mode into
    /// Step Mode (the table allows it in Event Mode only, which an instance without event
    /// mode never reaches).
    pub fn enter_step_mode(&mut self) -> Res {
        if let Err(s) = self.allowed3(crate::ops::fmi3::Fmi3Fn::EnterStepMode) {
            return s;
        }
        self.state = FmiState::StepComplete;
        Status::Ok
    }

    pub fn enter_continuous_time_mode(&mut self) -> Res {
        if let Err(s) = self.allowed(Op::EnterContinuousTimeMode) {
            return s;
        }
        self.state = FmiState::ContinuousTimeMode;
        Status::Ok
    }

    /// fmi2NewDiscreteStates: one event iteration at the current time.
    pub fn new_discrete_states(&mut self) -> Result<EventUpdate, Res> {
        const F: Op = Op::NewDiscreteStates;
        self.allowed(Op::NewDiscreteStates)?;
        self.me_fresh(F)?;
        let before = self.model.step_checkpoint();
        let mut log = self.new_log();
        let r = self.model.event_update(self.clock.time, &mut log);
        self.flush(log);
        match r {
            Ok(mut u) => {
                self.me_dirty = true;
                if let Some(t) = u.next_event_time {
                    if !(t.is_finite() && t > self.clock.time) {
                        u.next_event_time = None;
                    }
                }
                Ok(u)
            }
            Err(e) => {
                self.model.undo_step(before);
                Err(self.model_failed(F, &e, true))
            }
        }
    }

    /// fmi2CompletedIntegratorStep: `(enterEventMode, terminateSimulation)`.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), Res> {
        const F: Op = Op::CompletedIntegratorStep;
        self.allowed(Op::CompletedIntegratorStep)?;
        self.me_fresh(F)?;
        let before = self.model.step_checkpoint();
        let mut log = self.new_log();
        let r = self
            .model
            .completed_integrator_step(self.clock.time, &mut log);
        self.flush(log);
        match r {
            Ok(StepEnd::Continue) => Ok((false, false)),
            Ok(StepEnd::Terminate(why)) => {
                let name = Func::from(F).name(self.standard);
                self.log(
                    Status::Ok,
                    "logEvents",
                    &format!("{name}: the model ended the simulation: {why}"),
                );
                Ok((false, true))
            }
            Err(e) => {
                self.model.undo_step(before);
                Err(self.model_failed(F, &e, true))
            }
        }
    }

    /// fmi2SetTime: any finite time from the start time on (an integrator may go back
    /// inside a step it rejects).
    pub fn set_time(&mut self, t: f64) -> Res {
        self.trace_call(Op::SetTime, || format!("time = {t}"));
        if let Err(s) = self.allowed(Op::SetTime) {
            return s;
        }
        if !(t.is_finite() && t >= self.clock.start) {
            return self.report(GlueError::invalid(
                Op::SetTime,
                format!(
                    "time {t} is not a finite time from the start time {} on",
                    self.clock.start
                ),
            ));
        }
        if t != self.clock.time {
            self.clock.time = t;
            self.clock.compensation = 0.0;
            self.me_dirty = true;
            self.model.set_time(t);
        }
        Status::Ok
    }

    /// fmi2SetContinuousStates: all of them, each finite, or nothing changes.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Res {
        const F: Op = Op::SetContinuousStates;
        if let Err(s) = self.allowed(Op::SetContinuousStates) {
            return s;
        }
        if let Err(s) = self.me_count(F, "states", x.len(), self.table.state_count()) {
            return s;
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            let name = self.table.states().nth(i).map(|(s, _)| s.name.clone());
            return self.report(GlueError::invalid(
                F,
                format!(
                    "state {i} ('{}') = {} is not finite; nothing changed",
                    name.unwrap_or_default(),
                    x[i]
                ),
            ));
        }
        self.model.set_continuous_states(x);
        self.me_dirty = true;
        Status::Ok
    }

    /// Runs `read` on the model after evaluating, for the Model Exchange getters.
    pub(super) fn me_read(
        &mut self,
        func: Op,
        what: &str,
        out: &mut [f64],
        expected: usize,
        read: impl FnOnce(&M, &mut [f64]),
    ) -> Res {
        if let Err(s) = self.allowed(func) {
            return s;
        }
        if let Err(s) = self.me_count(func, what, out.len(), expected) {
            return s;
        }
        if expected == 0 {
            return Status::Ok;
        }
        if let Err(s) = self.me_fresh(func) {
            return s;
        }
        read(&self.model, out);
        if let Some(i) = out.iter().position(|v| !v.is_finite()) {
            if self.state != FmiState::InitializationMode {
                self.state = FmiState::Error;
            }
            return self.report(GlueError::invalid(
                func,
                format!("{what} {i} = {} is not finite", out[i]),
            ));
        }
        Status::Ok
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Res {
        let n = self.table.state_count();
        self.me_read(Op::GetDerivatives, "derivatives", dx, n, |m, o| {
            m.derivatives(o)
        })
    }

    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> Res {
        self.me_read(
            Op::GetEventIndicators,
            "event indicators",
            z,
            M::EVENT_INDICATORS,
            |m, o| m.event_indicators(o),
        )
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Res {
        let n = self.table.state_count();
        self.me_read(Op::GetContinuousStates, "states", x, n, |m, o| {
            m.continuous_states(o)
        })
    }

    /// The nominals need no evaluation (they are fixed): FMI 2.0 allows them before
    /// initialisation too, FMI 3.0 from Initialization Mode on (each standard's table).
    pub fn get_nominals(&mut self, x: &mut [f64]) -> Res {
        const F: Op = Op::GetNominalsOfContinuousStates;
        if let Err(s) = self.allowed(Op::GetNominalsOfContinuousStates) {
            return s;
        }
        if let Err(s) = self.me_count(F, "nominals", x.len(), self.table.state_count()) {
            return s;
        }
        self.model.nominals_of_continuous_states(x);
        if let Some(i) = x.iter().position(|v| !(v.is_finite() && *v > 0.0)) {
            return self.report(GlueError::invalid(
                F,
                format!("nominal {i} = {} is not positive and finite", x[i]),
            ));
        }
        Status::Ok
    }
}
