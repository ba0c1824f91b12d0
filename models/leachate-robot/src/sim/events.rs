//! The located events of the modes (friction, encoder counts): their location inside an
//! accepted step, the switch at them, and Model Exchange's event indicators and update.
use super::{Simulator, Stepper, Y};
use crate::plant::{act, slot, Inputs, Modes, Plant, SWITCHES};
use hydraulics::Friction;
use integrator::{Problem, Stats};

/// Two stretches of one doStep's integration as one (an event splits it).
pub(super) fn merged(a: Stats, b: Stats) -> Stats {
    let h_min = match (a.accepted, b.accepted) {
        (0, _) => b.h_min,
        (_, 0) => a.h_min,
        _ => a.h_min.min(b.h_min),
    };
    Stats {
        accepted: a.accepted + b.accepted,
        rejected: a.rejected + b.rejected,
        h_min,
        h_max: a.h_max.max(b.h_max),
        rhs_evaluations: a.rhs_evaluations + b.rhs_evaluations,
        jacobians: a.jacobians + b.jacobians,
        factorizations: a.factorizations + b.factorizations,
        restarted: a.restarted || b.restarted,
        event: b.event.or(a.event),
    }
}

impl Stepper<'_> {
    /// The first zero of a mode's switching function inside the accepted step from (t0, y0)
    /// to (t1, y1), located on the step's Hermite interpolant, and the state there.
    pub(super) fn locate(
        &mut self,
        t0: f64,
        y0: &Y,
        t1: f64,
        y1: &Y,
    ) -> Result<Option<(f64, Y)>, String> {
        if !self.modes.tracked || !self.plant.has_modes() {
            return Ok(None);
        }
        // a sample of a digital servo inside the step: a time event, at its instant
        let sample = self
            .plant
            .next_sample(&self.modes)
            .map(|(ts, _)| ts.max(t0))
            .filter(|ts| *ts <= t1);
        let (c0, c1) = (self.command(t0)?, self.command(t1)?);
        let (i0, i1) = (self.inputs_at(t0), self.inputs_at(t1));
        let g1 = self.plant.switching(y1, &c1, &self.k, &i1, &self.modes);
        if g1.iter().all(|g| *g > 0.0) && sample.is_none() {
            return Ok(None);
        }
        let g0 = self.plant.switching(y0, &c0, &self.k, &i0, &self.modes);
        let (f0, f1) = (self.rhs(t0, y0)?, self.rhs(t1, y1)?);
        let at = |t: f64| integrator::hermite((t0, y0, &f0), (t1, y1, &f1), t);
        let tol = 1e-12 * t1.abs().max(1.0);
        let (plant, k, modes, held) = (self.plant, self.k, self.modes, *self.held);
        let (rates, inp0, from) = (self.rates, *self.inp, self.t0);
        let mut first: Option<f64> = sample;
        for j in 0..crate::plant::SWITCHES {
            // a mode entered at its switching function's zero (a motor that has just
            // broken loose) ends only when the function turns negative
            if !(g1[j] < 0.0 || (g1[j] == 0.0 && g0[j] > 0.0)) {
                continue;
            }
            let before = if g0[j] > 0.0 {
                g0[j]
            } else {
                f64::MIN_POSITIVE
            };
            let te = integrator::first_crossing(
                |t| {
                    let inp = rates.at(&inp0, from, t);
                    match plant.command(t, &held, &inp) {
                        Ok(c) => plant.switching(&at(t), &c, &k, &inp, &modes)[j],
                        Err(_) => f64::NAN,
                    }
                },
                (t0, before),
                (t1, g1[j]),
                tol,
            );
            first = Some(first.map_or(te, |f| f.min(te)));
        }
        Ok(first.map(|te| (te, at(te))))
    }

    /// At an event located at `te` (state `y` there): each mode whose switching function is
    /// not positive changes ([`Plant::next_modes`]); a motor or a link that stops has its
    /// speed, zero to the location's accuracy, set to 0.
    /// Returns whether a friction mode changed (the Jacobian then changes with it). A digital
    /// servo whose sample falls at `te` samples there.
    pub(super) fn switch_modes(&mut self, te: f64, y: &mut Y) -> Result<bool, String> {
        let c = self.command(te)?;
        let inp = self.inputs_at(te);
        let g = self.plant.switching(y, &c, &self.k, &inp, &self.modes);
        stop_what_stopped(y, &self.modes, &g, |_| true);
        let mut next = self.plant.next_modes(y, &c, &self.k, &inp, &self.modes, &g);
        // samples due at te (the sample located this event, or one at the same instant)
        let eps = 1e-9 * te.abs().max(1.0);
        if let Some((ts, which)) = self.plant.next_sample(&self.modes) {
            if ts <= te + eps {
                self.plant.sample(y, &c, &mut next, &which);
            }
        }
        let structural = next.friction != self.modes.friction || next.bearing != self.modes.bearing;
        self.changes += changes(&self.modes, &next);
        self.modes = next;
        Ok(structural)
    }
}

impl Simulator {
    /// Model Exchange: the event indicators at the last [`Simulator::me_evaluate`], the
    /// switching functions of the modes ([`Plant::switching`]) raised by a hair
    /// ([`Simulator::hairs`]): a mode entered at its function's zero (a motor or link just
    /// broken loose starts sliding at zero speed, a count just entered at its edge) shows a
    /// host a positive indicator, whose crossing it can detect, not a zero it cannot.
    pub fn me_indicators(&self, inp: &Inputs) -> [f64; SWITCHES] {
        let g = self
            .plant
            .switching(&self.y, &self.cmd, &self.k_used, inp, &self.modes);
        let h = self.hairs();
        std::array::from_fn(|k| g[k] + h[k])
    }

    /// How far below zero a switching function may be found at a host's located event, and
    /// above it still count as crossed (10⁻⁹ of its scale: the breakaway level, the encoder
    /// step, 1 rad/s); 0 for what is not tracked.
    fn hairs(&self) -> [f64; SWITCHES] {
        let p = &self.plant;
        let mut h = [0.0; SWITCHES];
        for j in 0..5 {
            let s = Plant::actuator_state(&self.y, j);
            h[j] = match self.modes.friction[j] {
                Friction::Stick => 1e-9 * p.actuators[j].breakaway(&s),
                Friction::Regularised => 0.0,
                _ => 1e-9,
            };
            h[5 + j] = 1e-9 * p.servos[j].params.encoder_resolution;
            h[10 + j] = match self.modes.bearing[j] {
                Friction::Stick => 1e-9 * p.bearing[j].1,
                Friction::Regularised => 0.0,
                _ => 1e-9,
            };
        }
        h
    }

    /// Model Exchange, at an event: the modes whose switching function the host's located
    /// zero left at or below a hair above zero (10⁻⁹ of its scale: the breakaway level, the
    /// encoder step, 10⁻⁹ rad/s) change, as at a located event of Co-Simulation, and so do
    /// modes the state the host set contradicts (a stuck motor or bearing turning, a sliding
    /// one turning against its mode by more than 10⁻⁸ rad/s): those take the rule at the
    /// state. A motor or link that stops (within 10⁻⁸ rad/s, ten hairs: a host locates a stop
    /// at minus a hair, and a threshold at the hair itself let a stop on its border chatter
    /// between the two directions for ever) has its speed set to 0. Returns whether a
    /// continuous state changed.
    pub fn me_event_update(&mut self, inp: &Inputs) -> bool {
        if !self.modes.tracked {
            return false;
        }
        let p = self.plant.clone();
        let mut g = p.switching(&self.y, &self.cmd, &self.k_used, inp, &self.modes);
        let hair = self.hairs();
        let contradicted = |m: Friction, v: f64| match m {
            Friction::Stick => v != 0.0,
            Friction::Regularised => false,
            sliding => sliding.direction() * v < -1e-8,
        };
        let mut reset = self.modes;
        for j in 0..5 {
            let s = Plant::actuator_state(&self.y, j);
            if g[j] <= hair[j] {
                g[j] = 0.0;
            }
            if contradicted(self.modes.friction[j], s.omega) {
                g[j] = 1.0;
                reset.friction[j] = Friction::Regularised;
            }
            if g[5 + j] <= hair[5 + j] {
                g[5 + j] = 0.0;
            }
            let b = 10 + j;
            if g[b] <= hair[b] {
                g[b] = 0.0;
            }
            if contradicted(self.modes.bearing[j], self.y[5 + j]) {
                g[b] = 1.0;
                reset.bearing[j] = Friction::Regularised;
            }
        }
        let before = self.y;
        stop_what_stopped(&mut self.y, &self.modes, &g, |v| v.abs() <= 1e-8);
        let at = p.modes_at(&self.y, &self.cmd, &self.k_used, inp);
        let mut next = p.next_modes(&self.y, &self.cmd, &self.k_used, inp, &self.modes, &g);
        for j in 0..5 {
            if reset.friction[j] != self.modes.friction[j] {
                next.friction[j] = at.friction[j];
            }
            if reset.bearing[j] != self.modes.bearing[j] {
                next.bearing[j] = at.bearing[j];
            }
            // an encoder the host moved by more than a count reads where it is
            let r = p.servos[j].params.encoder_resolution;
            if r > 0.0 && g[5 + j] < -r {
                next.counts[j] = at.counts[j];
            }
        }
        // the digital servos due to sample now (a time event)
        let eps = 1e-9 * self.time.abs().max(1.0);
        if let Some((ts, which)) = p.next_sample(&self.modes) {
            if ts <= self.time + eps {
                p.sample(&mut self.y, &self.cmd, &mut next, &which);
            }
        }
        self.mode_changes += changes(&self.modes, &next);
        self.modes = next;
        self.y != before
    }
}

/// Sets to 0 the speed of each motor and link whose sliding mode ends at the switching
/// functions `g` (its speed is zero to the location's accuracy), where `small` says so.
fn stop_what_stopped(y: &mut Y, modes: &Modes, g: &[f64; SWITCHES], small: impl Fn(f64) -> bool) {
    for j in 0..5 {
        let w = act(j) + slot::OMEGA;
        if g[j] <= 0.0 && modes.friction[j].direction() != 0.0 && small(y[w]) {
            y[w] = 0.0;
        }
        if g[10 + j] <= 0.0 && modes.bearing[j].direction() != 0.0 && small(y[5 + j]) {
            y[5 + j] = 0.0;
        }
    }
}

/// The modes that differ between `a` and `b`.
fn changes(a: &Modes, b: &Modes) -> u64 {
    let mut n = 0;
    for j in 0..5 {
        n += u64::from(a.friction[j] != b.friction[j]);
        n += u64::from(a.counts[j] != b.counts[j]);
        n += u64::from(a.bearing[j] != b.bearing[j]);
    }
    n
}
