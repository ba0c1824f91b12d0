//! The clog's contact law: spring-damper until breakthrough, then sliding friction; the
//! breakthrough latch; the TLM port's end of the line.
use fmu_src::{Log, ModelError};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClogContact {
    // parameters
    pub x_clog: f64,
    pub stiffness: f64,
    pub damping: f64,
    pub breakthrough_force: f64,
    pub friction_force: f64,
    pub friction_velocity: f64,
    pub length: f64,
    pub label: String,
    /// Characteristic impedance Z_c of the TLM port (N·s/m); 0: no port, the plain
    /// x_tip/v_tip inputs.
    pub impedance: f64,
    /// Steps a wave takes robot → clog → robot in the host's master: 2 Jacobi, 1
    /// Gauss-Seidel, 0 no correction of the line's compliance.
    pub round_trip: i32,
    // inputs
    pub x: f64,
    pub v: f64,
    /// The wave arriving at the port from the robot's end of the line (N).
    pub wave_in: f64,
    /// First derivatives of x_tip and v_tip over the steps to come
    /// (fmi2SetRealInputDerivatives; 0: held).
    #[serde(default)]
    pub x_rate: f64,
    #[serde(default)]
    pub v_rate: f64,
    // state
    /// The clog's end of the TLM line (m): where the clog meets the tool with the port.
    pub x_end: f64,
    /// The wave the port sent over the last step (N).
    pub wave_out: f64,
    /// Work done on the clog by the tool (J).
    pub work: f64,
    /// The line's static compliance round_trip·h/(2·Z_c) at the last step (m/N).
    pub line_compliance: f64,
    pub broken: bool,
    /// FMI 3.0 with Event Mode: a step stopped at the instant the force reached F_b, and the
    /// break waits for fmi3UpdateDiscreteStates (the outputs show the intact clog at F_b).
    #[serde(default)]
    pub break_pending: bool,
    pub breakthroughs: i32,
    pub breakthrough_time: f64,
    pub peak_force: f64,
    pub time: f64,
}

/// What the clog does at its end of a TLM line with the wave `c` arriving: how fast the end
/// moves (m/s, +X into the clog) and the compression it carries (N, ≥ 0 while intact).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Phase {
    /// No force: the end moves with the wave alone, u = c/Z_c.
    Free,
    /// Intact spring-damper in contact: F = k·δ + d·u = c − Z_c·u.
    Contact,
    /// Broken, inside the clog: F = F_s·tanh(u/v_s) = c − Z_c·u, u constant.
    Slide,
}

impl ClogContact {
    /// The TLM port is on.
    pub fn port(&self) -> bool {
        self.impedance > 0.0
    }

    /// Where the clog meets the tool: the tip (plain coupling) or the line's end (TLM).
    pub(crate) fn tip(&self) -> f64 {
        if self.port() {
            self.x_end
        } else {
            self.x
        }
    }

    /// Penetration of the tip into the clog (m), negative before contact: with the TLM
    /// port, the line end's and the line's compression F·C (the tool's, quasi-statically).
    pub fn penetration(&self) -> f64 {
        let d = self.end_penetration();
        if self.port() {
            d + self.contact_force().abs() * self.line_compliance
        } else {
            d
        }
    }

    /// Penetration of the clog's end of the line (the tip without the port).
    pub(crate) fn end_penetration(&self) -> f64 {
        self.tip() - self.x_clog
    }

    /// The clog's own stiffness behind the line: k stiffened by the line's compliance C
    /// (1/k_c = 1/k − C), so that line and clog in series have the stiffness k.
    pub(crate) fn port_stiffness(&self) -> f64 {
        1.0 / (1.0 / self.stiffness - self.line_compliance)
    }

    /// The phase at penetration `d` with the wave `c` held.
    pub(crate) fn phase(&self, d: f64, c: f64) -> Phase {
        let (k, z, dm) = (self.port_stiffness(), self.impedance, self.damping);
        if !self.broken {
            if (d > 0.0 && k * z * d + dm * c > 0.0) || (d == 0.0 && c > 0.0) {
                Phase::Contact
            } else {
                Phase::Free
            }
        } else {
            let u = self.slide_velocity(c);
            if (d > 0.0 && d < self.length)
                || (d == 0.0 && u > 0.0)
                || (d == self.length && u < 0.0)
            {
                Phase::Slide
            } else {
                Phase::Free
            }
        }
    }

    /// The end's velocity while sliding: the root of Z_c·u + F_s·tanh(u/v_s) = c, increasing
    /// in u, between (c − F_s)/Z_c and (c + F_s)/Z_c (bisection to the last bit).
    pub(crate) fn slide_velocity(&self, c: f64) -> f64 {
        let (z, fs, vs) = (self.impedance, self.friction_force, self.friction_velocity);
        let g = |u: f64| z * u + fs * libm::tanh(u / vs) - c;
        let (mut lo, mut hi) = ((c - fs) / z, (c + fs) / z);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if g(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// The end's velocity u and the compression F at penetration `d` in `phase` (c held).
    pub(crate) fn port_state(&self, phase: Phase, d: f64, c: f64) -> (f64, f64) {
        let (k, z, dm) = (self.port_stiffness(), self.impedance, self.damping);
        match phase {
            Phase::Free => (c / z, 0.0),
            Phase::Contact => ((c - k * d) / (z + dm), (k * z * d + dm * c) / (z + dm)),
            Phase::Slide => {
                let u = self.slide_velocity(c);
                (u, c - z * u)
            }
        }
    }

    /// Force on the tool along X (N) for the current inputs and latch.
    pub fn contact_force(&self) -> f64 {
        if self.port() {
            let d = self.end_penetration();
            return -self
                .port_state(self.phase(d, self.wave_in), d, self.wave_in)
                .1;
        }
        let d = self.penetration();
        if d <= 0.0 {
            return 0.0;
        }
        if !self.broken {
            -(self.stiffness * d + self.damping * self.v).max(0.0)
        } else if d < self.length {
            -self.friction_force * libm::tanh(self.v / self.friction_velocity)
        } else {
            0.0
        }
    }

    /// ∂F/∂tlm.c of [`ClogContact::contact_force`] with the TLM port (1).
    pub fn contact_force_wave_partial(&self) -> f64 {
        let d = self.end_penetration();
        let (z, dm) = (self.impedance, self.damping);
        match self.phase(d, self.wave_in) {
            Phase::Free => 0.0,
            Phase::Contact => -dm / (z + dm),
            Phase::Slide => {
                // F = c − Z_c·u(c), u'(c) = 1/(Z_c + F_s/v_s·sech²(u/v_s))
                let u = self.slide_velocity(self.wave_in);
                let th = libm::tanh(u / self.friction_velocity);
                let slope = self.friction_force / self.friction_velocity * (1.0 - th * th);
                -(1.0 - z / (z + slope))
            }
        }
    }

    /// (∂F/∂x_tip, ∂F/∂v_tip) of [`ClogContact::contact_force`] (N/m, N·s/m); zero with
    /// the TLM port, where the force follows the line's end, not the inputs.
    pub fn contact_force_partials(&self) -> (f64, f64) {
        if self.port() {
            return (0.0, 0.0);
        }
        let d = self.penetration();
        if d <= 0.0 {
            (0.0, 0.0)
        } else if !self.broken {
            if self.stiffness * d + self.damping * self.v > 0.0 {
                (-self.stiffness, -self.damping)
            } else {
                (0.0, 0.0)
            }
        } else if d < self.length {
            let th = libm::tanh(self.v / self.friction_velocity);
            (
                0.0,
                -self.friction_force / self.friction_velocity * (1.0 - th * th),
            )
        } else {
            (0.0, 0.0)
        }
    }

    /// The event indicators `[δ, L − δ, F_b − |F|]`: first touch and release, the end of the
    /// clog, and (intact clog only; 1 N once broken) the breakthrough.
    pub fn indicators(&self) -> [f64; 3] {
        let d = self.penetration();
        let z = if self.broken {
            1.0
        } else {
            self.breakthrough_force - self.contact_force().abs()
        };
        [d, self.length - d, z]
    }

    /// Records the force now in the peak and breaks the clog if it reaches `limit`.
    pub(crate) fn latch(&mut self, limit: f64, log: &mut Log) {
        let f = self.contact_force().abs();
        self.peak_force = self.peak_force.max(f);
        if !self.broken && f >= limit {
            self.break_through(self.time, f, log);
        }
    }

    /// A step that stops at the break, at `time` with the force `f`: in Event Mode the break
    /// waits for [`FmuModel::event_update`] (the left limit), else it is made here. The time
    /// the step stopped at.
    pub(crate) fn stop_at_break(
        &mut self,
        time: f64,
        f: f64,
        event_mode: bool,
        log: &mut Log,
    ) -> f64 {
        self.time = time;
        if event_mode {
            self.break_pending = true;
        } else {
            self.break_through(time, f, log);
        }
        time
    }

    pub(crate) fn break_through(&mut self, time: f64, f: f64, log: &mut Log) {
        self.broken = true;
        self.breakthroughs += 1;
        self.breakthrough_time = time;
        log.info(
            "logContact",
            format!(
                "{}: breakthrough at t = {} s, force {:.1} N, penetration {:.3} mm",
                self.label,
                time,
                f,
                self.penetration() * 1e3
            ),
        );
    }

    /// A plain step with x_tip and v_tip interpolated from their derivatives: the intact
    /// clog's force k·δ + d·v is linear in time, so the breakthrough is found at its instant;
    /// the work by Gauss–Legendre quadrature on each piece between the touch, the break and
    /// the clog's end.
    /// `stop`: FMI 3.0 early return, `Some(event_mode)`: the step ends at the break, with
    /// the break made (or, in Event Mode, left pending); the time it ends at comes back.
    pub(crate) fn step_interpolated(
        &mut self,
        t: f64,
        h: f64,
        stop: Option<bool>,
        log: &mut Log,
    ) -> Option<f64> {
        let (x0, v0, xr, vr) = (self.x, self.v, self.x_rate, self.v_rate);
        let (k, d, fb) = (self.stiffness, self.damping, self.breakthrough_force);
        let at = |m: &ClogContact, s: f64| {
            let mut c = m.clone();
            c.x = x0 + xr * s;
            c.v = v0 + vr * s;
            c
        };
        let power = |m: &ClogContact, s: f64| {
            let c = at(m, s);
            -c.contact_force() * c.v
        };
        // two-point Gauss–Legendre: exact for the intact clog's quadratic power, and it never
        // evaluates a piece's ends, where the damper's force jumps at the touch
        let gauss = |m: &ClogContact, a: f64, b: f64| {
            let (c, r) = (0.5 * (a + b), 0.5 * (b - a) / 3f64.sqrt());
            0.5 * (b - a) * (power(m, c - r) + power(m, c + r))
        };
        self.peak_force = self.peak_force.max(self.contact_force().abs());
        // the break: the first instant in contact, δ(s) = δ₀ + ẋ·s > 0, where the intact force
        // G(s) = k·δ(s) + d·v(s), linear in s, reaches F_b (at the touch itself when the
        // damper's d·v already does)
        let (mut s_break, mut f_break) = (None, fb);
        let d0 = x0 - self.x_clog;
        let contact = if xr > 0.0 {
            Some(((-d0 / xr).max(0.0), h))
        } else if d0 > 0.0 {
            Some((0.0, if xr < 0.0 { (-d0 / xr).min(h) } else { h }))
        } else {
            None
        };
        if let (false, Some((lo, hi))) = (self.broken, contact) {
            let g = k * xr + d * vr;
            let g_lo = k * (d0 + xr * lo).max(0.0) + d * (v0 + vr * lo);
            if lo <= hi && g_lo >= fb {
                (s_break, f_break) = (Some(lo), g_lo);
            } else if lo <= hi && g > 0.0 && lo + (fb - g_lo) / g <= hi {
                s_break = Some(lo + (fb - g_lo) / g);
            }
        }
        // pieces without a kink: split at the face, the clog's end and the break (a kink
        // where k·δ + d·v crosses 0 is left in: the damper pulling out of a receding clog)
        let mut cuts: Vec<f64> = [self.x_clog, self.x_clog + self.length]
            .iter()
            .filter(|_| xr != 0.0)
            .map(|xc| (xc - x0) / xr)
            .filter(|s| *s > 0.0 && *s < h)
            .collect();
        cuts.extend(s_break);
        cuts.push(h);
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        let mut a = 0.0;
        for b in cuts {
            self.work += gauss(self, a, b);
            if s_break == Some(b) && !self.broken {
                *self = at(self, b);
                self.peak_force = self.peak_force.max(f_break);
                if b < h {
                    if let Some(event_mode) = stop {
                        // early return at the break: the inputs as they are there
                        return Some(self.stop_at_break(t + b, f_break, event_mode, log));
                    }
                }
                self.break_through(t + b, f_break, log);
            }
            a = b;
        }
        (self.x, self.v) = (x0 + xr * h, v0 + vr * h);
        self.time = t + h;
        // and, as without interpolation, the latch at the step's end
        self.latch(fb, log);
        None
    }

    /// One communication step at the clog's end of the TLM line, the arriving wave c held:
    /// the end's motion is exact piece by piece (linear while free or sliding, an
    /// exponential approach to δ = c/k in contact), and the clog breaks at the instant the
    /// force reaches F_b inside the step. The wave sent back is the step's mean,
    /// c − 2·Z_c·Δx/h.
    ///
    /// `stop`: as for [`ClogContact::step_interpolated`]; the wave sent is then the mean over
    /// the part of the step taken (the end's own value when the break is at its start).
    pub(crate) fn step_port(
        &mut self,
        t: f64,
        h: f64,
        stop: Option<bool>,
        log: &mut Log,
    ) -> Result<Option<f64>, ModelError> {
        let c = self.wave_in;
        self.line_compliance = f64::from(self.round_trip) * h / (2.0 * self.impedance);
        if self.line_compliance * self.stiffness >= 0.5 {
            return Err(ModelError::Invalid(format!(
                "{}: the TLM line (impedance {} N.s/m, compliance {:.3e} m/N at the step {h} s, round trip {}) is at least half as soft as the clog (stiffness {} N/m): raise the impedance above {} N.s/m or shorten the step",
                self.label,
                self.impedance,
                self.line_compliance,
                self.round_trip,
                self.stiffness,
                f64::from(self.round_trip) * h * self.stiffness
            )));
        }
        let (k, z, dm, fb, len) = (
            self.port_stiffness(),
            self.impedance,
            self.damping,
            self.breakthrough_force,
            self.length,
        );
        let x0 = self.x_end;
        let mut d = self.end_penetration();
        let mut s = 0.0;
        let mut pieces = 0;
        // set where the force fell to zero: the next piece is free whatever round-off says
        let mut separated = false;
        while s < h {
            pieces += 1;
            if pieces > 16 {
                return Err(ModelError::Failed(format!(
                    "{}: the contact switched phase more than 16 times in the step from t = {t} s",
                    self.label
                )));
            }
            let rest = h - s;
            let phase = if separated {
                Phase::Free
            } else {
                self.phase(d, c)
            };
            let (u, f0) = self.port_state(phase, d, c);
            self.peak_force = self.peak_force.max(f0.abs());
            // the piece: its length, the penetration at its end, a breakthrough at its end
            let (dt, d1, breaks, sep) = match phase {
                Phase::Free | Phase::Slide => {
                    // linear; boundaries: the face from outside, the clog's end (broken)
                    let slide = phase == Phase::Slide;
                    let b = if (u > 0.0 && d < 0.0) || (u < 0.0 && slide) {
                        Some(0.0)
                    } else if (u > 0.0 && slide) || (u < 0.0 && self.broken && d > len) {
                        Some(len)
                    } else {
                        None
                    };
                    match b.map(|b| (b, (b - d) / u)).filter(|(_, st)| *st < rest) {
                        Some((b, st)) => (st, b, false, false),
                        None => (rest, d + u * rest, false, separated),
                    }
                }
                Phase::Contact => {
                    let (d_inf, tau) = (c / k, (z + dm) / k);
                    let d_break = (fb * (z + dm) - dm * c) / (k * z);
                    let d_sep = -dm * c / (k * z);
                    let target = if d >= d_break {
                        Some((d, true))
                    } else if d_inf > d_break {
                        Some((d_break, true))
                    } else if c < 0.0 && d_inf < d_sep && d > d_sep {
                        Some((d_sep, false))
                    } else {
                        None
                    };
                    let hit = target
                        .map(|(b, br)| {
                            (b, br, (tau * libm::log((d - d_inf) / (b - d_inf))).max(0.0))
                        })
                        .filter(|(_, _, st)| *st < rest);
                    match hit {
                        Some((b, br, st)) => (st, b, br, !br),
                        None => (
                            rest,
                            d_inf + (d - d_inf) * libm::exp(-rest / tau),
                            false,
                            false,
                        ),
                    }
                }
            };
            let f1 = self.port_state(phase, d1, c).1;
            self.work += match phase {
                Phase::Free => 0.0,
                Phase::Slide => f0 * u * dt,
                // ∫F dδ with F = (k·Z_c·δ + d·c)/(Z_c + d)
                Phase::Contact => (0.5 * k * z * (d1 * d1 - d * d) + dm * c * (d1 - d)) / (z + dm),
            };
            self.peak_force = self.peak_force.max(f1.abs());
            d = d1;
            self.x_end = self.x_clog + d;
            s = if dt >= rest { h } else { s + dt };
            separated = sep;
            if breaks {
                if let (Some(event_mode), true) = (stop, s < h) {
                    self.wave_out = if s > 0.0 {
                        c - 2.0 * z * (self.x_end - x0) / s
                    } else {
                        c - 2.0 * z * u
                    };
                    return Ok(Some(self.stop_at_break(t + s, f1.abs(), event_mode, log)));
                }
                self.break_through(t + s, f1.abs(), log);
            }
        }
        self.wave_out = c - 2.0 * z * (self.x_end - x0) / h;
        if !(self.x_end.is_finite() && self.wave_out.is_finite()) {
            return Err(ModelError::Failed(format!(
                "{}: the line's end left the finite range (impedance {} N.s/m for the wave {c} N)",
                self.label, self.impedance
            )));
        }
        Ok(None)
    }

    /// A step that stops at the break (`stop`, see [`ClogContact::step_interpolated`]) or
    /// runs to its end (`None`).
    pub(crate) fn step(
        &mut self,
        t: f64,
        h: f64,
        stop: Option<bool>,
        log: &mut Log,
    ) -> Result<Option<f64>, ModelError> {
        if self.port() {
            let at = self.step_port(t, h, stop, log)?;
            if at.is_none() {
                self.time = t + h;
            }
            return Ok(at);
        }
        if self.x_rate != 0.0 || self.v_rate != 0.0 {
            return Ok(self.step_interpolated(t, h, stop, log));
        }
        // held inputs: the force is the same over the step; one at F_b breaks the clog at the
        // step's start, where an early return stops
        if let Some(event_mode) = stop {
            let f = self.contact_force().abs();
            if !self.broken && f >= self.breakthrough_force {
                self.peak_force = self.peak_force.max(f);
                return Ok(Some(self.stop_at_break(t, f, event_mode, log)));
            }
        }
        // the force for the inputs the host holds over the step, times the tip's travel
        self.work += -self.contact_force() * self.v * h;
        self.time = t + h;
        self.latch(self.breakthrough_force, log);
        Ok(None)
    }

    pub(crate) fn check(&self) -> Result<(), ModelError> {
        let positive = [
            ("stiffness", self.stiffness),
            ("breakthrough_force", self.breakthrough_force),
            ("friction_velocity", self.friction_velocity),
            ("length", self.length),
        ];
        for (name, value) in positive {
            if value <= 0.0 {
                return Err(ModelError::OutOfRange {
                    name: name.into(),
                    value,
                    min: f64::MIN_POSITIVE,
                    max: f64::INFINITY,
                });
            }
        }
        if !(0..=2).contains(&self.round_trip) {
            return Err(ModelError::Invalid(format!(
                "round_trip {} is not 0, 1 or 2",
                self.round_trip
            )));
        }
        if self.line_compliance < 0.0
            || (self.port() && self.line_compliance * self.stiffness >= 0.5)
        {
            return Err(ModelError::Invalid(format!(
                "stiffness {} N/m with the TLM line's compliance {:.3e} m/N of the last step: the line is at least half as soft as the clog",
                self.stiffness, self.line_compliance
            )));
        }
        if self.impedance < 0.0 {
            return Err(ModelError::OutOfRange {
                name: "impedance".into(),
                value: self.impedance,
                min: 0.0,
                max: f64::INFINITY,
            });
        }
        if self.friction_force > self.breakthrough_force {
            return Err(ModelError::Invalid(format!(
                "friction_force {} N exceeds breakthrough_force {} N: the clog would hold more after breaking than before",
                self.friction_force, self.breakthrough_force
            )));
        }
        Ok(())
    }
}
