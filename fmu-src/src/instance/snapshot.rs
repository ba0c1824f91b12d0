//! FMU states: snapshots, the checks a restored state passes before it replaces anything.
use super::values::{check_integer, check_real, check_string};
use super::*;

impl<M: FmuModel> Instance<M> {
    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            tag: self.tag,
            model: self.model.clone(),
            clock: self.clock,
            state: self.state,
            init_dirty: self.init_dirty,
            terminate_requested: self.terminate_requested,
        }
    }

    pub fn guid(&self) -> &str {
        &self.guid
    }

    pub fn tag(&self) -> [u8; 16] {
        self.tag
    }

    /// Checks a snapshot as untrusted input, before it replaces anything: its life-cycle
    /// state and clock agree with each other, every variable holds a value a set would
    /// accept (inputs and parameters: type, range, finiteness; every Real finite once
    /// initialised; Strings within [`MAX_STRING_BYTES`]), and the model's own check passes
    /// ([`FmuModel::check_restored`]; by default [`FmuModel::parameters_changed`] on a
    /// copy once initialised). `Err` says which value failed.
    pub fn check_snapshot(&self, s: &Snapshot<M>) -> Result<(), String> {
        if s.tag != self.tag {
            return Err("the state belongs to another model or interface version".into());
        }
        let initialised = match s.state {
            FmiState::Instantiated if !s.init_dirty => {
                return Err(
                    "life-cycle state Instantiated with the model marked initialised".into(),
                )
            }
            FmiState::Instantiated => false,
            // restored in initialisation mode, the model is initialised again from its
            // (checked) parameters and inputs before anything is read: what it computed
            // there (possibly non-finite, which fmi2ExitInitializationMode refuses) is
            // not trusted
            FmiState::InitializationMode => false,
            FmiState::StepComplete | FmiState::StepFailed
                if self.interface == Interface::ModelExchange =>
            {
                return Err(format!(
                    "life-cycle state {:?} is Co-Simulation's; this instance is Model Exchange",
                    s.state
                ))
            }
            FmiState::ContinuousTimeMode if self.interface == Interface::CoSimulation => {
                return Err(format!(
                    "life-cycle state {:?} is Model Exchange's; this instance is Co-Simulation",
                    s.state
                ))
            }
            FmiState::EventMode
                if self.interface == Interface::CoSimulation && !self.event_mode_used() =>
            {
                return Err(format!(
                    "life-cycle state {:?} is Model Exchange's; this instance is Co-Simulation",
                    s.state
                ))
            }
            FmiState::StepComplete
            | FmiState::StepFailed
            | FmiState::EventMode
            | FmiState::ContinuousTimeMode
            | FmiState::Terminated
            | FmiState::Error => {
                if s.init_dirty {
                    return Err(format!(
                        "life-cycle state {:?} with the model marked uninitialised",
                        s.state
                    ));
                }
                true
            }
            other => {
                return Err(format!(
                    "life-cycle state {other:?}, which a saved state of this FMU never has"
                ))
            }
        };
        let cs = self.interface == Interface::CoSimulation;
        // FMI 2.0 ends a run in StepFailed (fmi2Discard); FMI 3.0 stays in Step Mode
        // with terminateSimulation; both may have terminated since
        let ends = s.state == FmiState::StepFailed
            || (s.state == FmiState::Terminated && cs)
            || (s.state == FmiState::StepComplete && cs && self.standard == Standard::Fmi3);
        if s.terminate_requested && !ends {
            return Err(format!(
                "a requested termination in life-cycle state {:?}",
                s.state
            ));
        }
        check_clock(&s.clock, s.state, self.interface)?;
        // an event a step stopped at waits for Event Mode: only an instance with Event Mode
        // can go on from it (another could neither step nor enter Event Mode)
        if s.model.event_pending() && !(cs && self.event_mode_used()) {
            return Err(
                "the state holds an event waiting for Event Mode, and this instance was instantiated without eventModeUsed"
                    .into(),
            );
        }
        let table = self.table.shared();
        for v in table.iter() {
            check_restored_value(v, &s.model, initialised)?;
        }
        let time = initialised.then_some(s.clock.time);
        s.model
            .check_restored(time)
            .map_err(|e| format!("the model refuses it: {e}"))
    }

    /// Replaces the instance's state by `s` after [`Instance::check_snapshot`]; a refused
    /// snapshot leaves the instance as it was.
    pub fn restore(&mut self, s: &Snapshot<M>) -> Result<(), String> {
        self.check_snapshot(s)?;
        self.model = s.model.clone();
        self.clock = s.clock;
        self.state = s.state;
        self.init_dirty = s.init_dirty || s.state == FmiState::InitializationMode;
        self.terminate_requested = s.terminate_requested;
        self.me_dirty = true;
        Ok(())
    }
}

/// The value of `v` in a restored model, checked as a set would check it (inputs and
/// parameters) or for finiteness (other Reals, once initialised).
pub(super) fn check_restored_value<M>(
    v: &Variable<M>,
    m: &M,
    initialised: bool,
) -> Result<(), String> {
    let settable = matches!(v.causality, Causality::Input | Causality::Parameter);
    match &v.access {
        Access::Real(g, _) => {
            let x = g(m);
            if settable {
                check_real(v, x)
            } else if initialised && !x.is_finite() {
                Err(format!("'{}' = {x} is not finite", v.name))
            } else {
                Ok(())
            }
        }
        Access::Integer(g, _) if settable => check_integer(v, g(m)),
        Access::String(g, _) => check_string(v, &g(m)),
        _ => Ok(()),
    }
}

/// A restored clock: times finite and ordered, the compensation term a rounding error,
/// and no time passed before initialisation.
pub(super) fn check_clock(c: &Clock, st: FmiState, interface: Interface) -> Result<(), String> {
    let bad = |what: String| Err(format!("the clock is inconsistent: {what}"));
    if !c.start.is_finite() {
        return bad(format!("start time {} is not finite", c.start));
    }
    if let Some(stop) = c.stop {
        if stop.is_nan() || stop < c.start {
            return bad(format!("stop time {stop} is before start time {}", c.start));
        }
    }
    if !(c.time.is_finite() && c.time >= c.start) {
        return bad(format!("time {} is before start time {}", c.time, c.start));
    }
    if let (Some(stop), Interface::CoSimulation) = (c.stop, interface) {
        // fmi2DoStep lets the last step pass the stop time by STEP_TOL of its size (at most
        // the whole run) plus rounding
        let slack = c.tolerance(c.time - c.start);
        if c.time > stop + slack {
            return bad(format!("time {} is after stop time {stop}", c.time));
        }
    }
    let rounding = 4.0 * f64::EPSILON * c.time.abs().max(1.0);
    if !c.compensation.is_finite() || c.compensation.abs() > rounding {
        return bad(format!(
            "summation compensation {} is not a rounding error of {}",
            c.compensation, c.time
        ));
    }
    if st == FmiState::Instantiated && (c.time != c.start || c.compensation != 0.0) {
        return bad(format!(
            "time {} differs from start time {} before initialisation",
            c.time, c.start
        ));
    }
    Ok(())
}
