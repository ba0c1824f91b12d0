//! Input changes at communication points: taken at the next internal step, a restart
//! that carries the step size and the Jacobian, or a full restart.
use super::{Simulator, NY};
use crate::plant::{Command, Inputs};

/// The largest d of `Simulator::input_change` over which the step size and the
/// Jacobian carry.
pub const CARRY_OVER: f64 = 1e3;

/// The largest d of `Simulator::input_change` (the input change's effect over the rest
/// of the step, as a multiple of the error tolerance) taken at the next internal step
/// rather than at the communication point.
pub const ABSORB: f64 = 1.0;

/// What an input change does to the integration ([`Simulator::input_change`]).
pub(super) enum Change {
    /// Taken at the next internal step: the step already taken past the point stands.
    Absorb,
    /// A restart at the point with the step size and the Jacobian carried over; `past`:
    /// the steps may run past the next point; `cmd`: the command at the point, if made.
    Carry { cmd: Option<Command>, past: bool },
    /// A full restart (the command at the point, if made).
    Restart(Option<Command>),
}

impl Simulator {
    /// What an input change at the communication point `t` (a discontinuity of the
    /// right-hand side there) does to the integration, judged by the jump Δf it makes in
    /// the state derivative over the step it falls into, d = ‖H·Δf‖ in the integrator's
    /// weighted RMS norm (over atol + rtol·|y|, the energy books included). H is the rest
    /// of the step already taken past `t` (`ahead`), else the carried step size:
    ///
    /// * d ≤ [`ABSORB`], with hydraulics on, the temperature and target unchanged (no work on
    ///   the springs: `p_supply`, `F_tool`) and no mode's switching function moved by the
    ///   change ([`crate::plant::Plant::switching`]): the change moves the state by less
    ///   than the error tolerance before the next internal step, so it is taken there —
    ///   the step already taken stands, the next runs with the inputs then current, and
    ///   steps after a restart may again run past communication points;
    /// * d ≤ [`CARRY_OVER`]: the integration starts again at `t` from the current state,
    ///   with the step size, the Jacobian and its eigen-analysis carried over;
    /// * larger, or after interpolated inputs: a full restart (step estimated anew, fresh
    ///   Jacobian, new eigen-analysis).
    ///
    /// docs/coupling.md has the measurements behind the limits.
    pub(super) fn input_change(&self, t: f64, inp: &Inputs, ramped: bool) -> Change {
        let (Some(h), Some((before, held))) = (self.integrator.h_next, self.last_inputs) else {
            return Change::Restart(None);
        };
        if ramped || self.anchor.is_none() {
            return Change::Restart(None);
        }
        let p = &self.plant;
        // the horizon: the rest of the step taken past t, else the carried step
        let ahead = self
            .ahead
            .as_ref()
            .filter(|a| self.interpolate && a.t0 <= t && t < a.t1);
        let horizon = ahead.map_or(h, |a| a.t1 - t);
        let same_force = before.command_force() == inp.command_force();
        // the command under each: equal when the force the compensator feeds forward is
        // (the command reads no other input), and then the one at hand serves both
        let (c0, c1) = if same_force && held == self.held {
            (self.cmd, None)
        } else {
            match (p.command(t, &held, &before), p.command(t, &self.held, inp)) {
                (Ok(c0), Ok(c1)) => (c0, Some(c1)),
                (_, c1) => return Change::Restart(c1.ok()),
            }
        };
        let c1v = c1.unwrap_or(c0);
        let k1 = p.stiffness(inp.temperature);
        let f0 = p.rhs(&self.y, &c0, &before, &self.k_used, &self.modes);
        let f1 = p.rhs(&self.y, &c1v, inp, &k1, &self.modes);
        let s = &self.settings;
        let mut sum = 0.0;
        for i in 0..NY {
            let w = s.atol[i] + s.rtol * self.y[i].abs();
            sum += (horizon * (f1[i] - f0[i]) / w).powi(2);
        }
        let d = (sum / NY as f64).sqrt();
        if !d.is_finite() {
            return Change::Restart(c1);
        }
        // absorbable: no work on the springs (stiffness and, with hydraulics, the motor
        // side are continuous), no jump of the target, and no switching function moved (a
        // tool force changes what a stuck bearing holds though no stuck link's acceleration,
        // and may break it loose before the next internal step: a 300 N step on an arm at
        // rest, absorbed into its 1 s steps, was taken up to a second late)
        let switches_moved = self.modes.tracked
            && p.has_modes()
            && p.switching(&self.y, &c0, &self.k_used, &before, &self.modes)
                != p.switching(&self.y, &c1v, &k1, inp, &self.modes);
        let absorbable = p.hydraulics && k1 == self.k_used && held == self.held && !switches_moved;
        if d <= ABSORB && absorbable && ahead.is_some() {
            Change::Absorb
        } else if d <= CARRY_OVER {
            Change::Carry {
                cmd: c1,
                past: d <= ABSORB && absorbable,
            }
        } else {
            Change::Restart(c1)
        }
    }
}
