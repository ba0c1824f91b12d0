//! # ClogContact
//!
//! A clog of leachate sludge in a grid aperture, as the drill tip meets it along X.
//!
//! With tip position `x` (m) and velocity `v` (m/s), the clog face at `x_c` and
//! penetration `δ = x − x_c`:
//!
//! * intact clog, `δ > 0`: the force on the tool is `F = −max(0, k·δ + d·v)` (N);
//!   it pushes back only (no adhesion);
//! * when `|F|` reaches the breakthrough force `F_b` (200 N by default) at the end of a
//!   step, the clog breaks; from then on the drill slides through with a friction
//!   `F = −F_s·tanh(v / v_s)` while `0 < δ < L` (clog length), and `F = 0` beyond.
//!
//! The force is a direct function of the inputs (direct feedthrough), so a host that
//! sets the inputs and reads `F_contact.x` gets the force for those inputs at once;
//! the breakthrough latch changes only in `doStep`.
#![forbid(unsafe_code)]

use fmu_src::{
    DefaultExperiment, FmuModel, Log, ModelError, ModelInfo, ReferenceExperiment, StepEnd,
    TableCache, Variable, VariableTable,
};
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
enum Phase {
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
    fn tip(&self) -> f64 {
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
    fn end_penetration(&self) -> f64 {
        self.tip() - self.x_clog
    }

    /// The clog's own stiffness behind the line: k stiffened by the line's compliance C
    /// (1/k_c = 1/k − C), so that line and clog in series have the stiffness k.
    fn port_stiffness(&self) -> f64 {
        1.0 / (1.0 / self.stiffness - self.line_compliance)
    }

    /// The phase at penetration `d` with the wave `c` held.
    fn phase(&self, d: f64, c: f64) -> Phase {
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
    fn slide_velocity(&self, c: f64) -> f64 {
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
    fn port_state(&self, phase: Phase, d: f64, c: f64) -> (f64, f64) {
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
    fn latch(&mut self, limit: f64, log: &mut Log) {
        let f = self.contact_force().abs();
        self.peak_force = self.peak_force.max(f);
        if !self.broken && f >= limit {
            self.break_through(self.time, f, log);
        }
    }

    /// A step that stops at the break, at `time` with the force `f`: in Event Mode the break
    /// waits for [`FmuModel::event_update`] (the left limit), else it is made here. The time
    /// the step stopped at.
    fn stop_at_break(&mut self, time: f64, f: f64, event_mode: bool, log: &mut Log) -> f64 {
        self.time = time;
        if event_mode {
            self.break_pending = true;
        } else {
            self.break_through(time, f, log);
        }
        time
    }

    fn break_through(&mut self, time: f64, f: f64, log: &mut Log) {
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
    fn step_interpolated(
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
    fn step_port(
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
    fn step(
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

    fn check(&self) -> Result<(), ModelError> {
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

pub const VR_X: u32 = 10;
pub const VR_V: u32 = 11;
pub const VR_C: u32 = 12;

static INFO: ModelInfo = ModelInfo {
    model_name: "ClogContact",
    model_identifier: "ClogContact",
    description: "Clog in a leachate-grid aperture as seen by the drill: spring-damper contact that breaks through at a force limit, then slides with friction",
    author: "leachate-robot project",
    version: "0.1.0",
    license: "MIT OR Apache-2.0",
    default_experiment: Some(DefaultExperiment { start_time: 0.0, stop_time: 10.0, tolerance: None, step_size: 0.01 }),
    log_categories: &[("logContact", "Contact events: first touch, breakthrough")],
};

fn table() -> VariableTable<ClogContact> {
    type V = Variable<ClogContact>;
    let vars = vec![
        V::real(1, "x_clog", |m| m.x_clog)
            .set_real(|m, x| m.x_clog = x)
            .fixed()
            .units("m", "mm")
            .describe("Position of the clog face along X"),
        V::real(2, "stiffness", |m| m.stiffness)
            .set_real(|m, x| m.stiffness = x)
            .tunable()
            .units("N/m", "N/mm")
            .min(1e-3)
            .describe("Contact stiffness of the intact clog"),
        V::real(3, "damping", |m| m.damping)
            .set_real(|m, x| m.damping = x)
            .tunable()
            .unit("N.s/m")
            .min(0.0)
            .describe("Contact damping of the intact clog"),
        V::real(4, "breakthrough_force", |m| m.breakthrough_force)
            .set_real(|m, x| m.breakthrough_force = x)
            .tunable()
            .unit("N")
            .min(1e-6)
            .describe("Contact force at which the clog breaks"),
        V::real(5, "friction_force", |m| m.friction_force)
            .set_real(|m, x| m.friction_force = x)
            .tunable()
            .unit("N")
            .min(0.0)
            .describe("Sliding friction after breakthrough"),
        V::real(6, "friction_velocity", |m| m.friction_velocity)
            .set_real(|m, x| m.friction_velocity = x)
            .tunable()
            .units("m/s", "mm/s")
            .min(1e-9)
            .describe("Velocity scale of the smoothed friction sign, tanh(v/v_s)"),
        V::real(7, "length", |m| m.length)
            .set_real(|m, x| m.length = x)
            .fixed()
            .units("m", "mm")
            .min(1e-6)
            .describe("Clog length along X; no force beyond it"),
        V::string(8, "label", |m| m.label.clone())
            .set_string(|m, s| m.label = s)
            .fixed()
            .describe("Free text naming the clog (reported in log messages)"),
        V::real(9, "impedance", |m| m.impedance)
            .set_real(|m, x| m.impedance = x)
            .fixed()
            .unit("N.s/m")
            .min(0.0)
            .describe("Characteristic impedance Z_c of the TLM port (0: no port; the force follows x_tip and v_tip)"),
        V::integer(13, "round_trip", |m| m.round_trip)
            .set_integer(|m, x| m.round_trip = x)
            .fixed()
            .min(0.0)
            .max(2.0)
            .describe("TLM port: communication steps a wave takes robot → clog → robot in the master, 2 for Jacobi (fmpy's SSP simulator, libcosim), 1 for Gauss-Seidel; the clog's own spring is stiffened by the line's static compliance round_trip·h/(2·Z_c), so that line and clog in series have the stiffness k (0: no correction)"),
        V::real(VR_C, "tlm.c", |m| m.wave_in)
            .set_real(|m, x| m.wave_in = x)
            .input()
            .unit("N")
            .describe("TLM port: the wave arriving from the robot's end of the line (the robot's tlm.wave)"),
        V::real(VR_X, "x_tip", |m| m.x)
            .set_real(|m, x| m.x = x)
            .input()
            .units("m", "mm")
            .describe("Drill-tip position along X (with the TLM port: read at initialisation only, as the line's start)"),
        V::real(VR_V, "v_tip", |m| m.v)
            .set_real(|m, x| m.v = x)
            .input()
            .units("m/s", "mm/s")
            .describe("Drill-tip velocity along X (not used with the TLM port)"),
        V::real(20, "F_contact.x", |m| m.contact_force())
            .output()
            .unit("N")
            .feedthrough(&[VR_X, VR_V, VR_C])
            .initial_depends_on(&[1, 2, 3, 9, VR_X, VR_V, VR_C])
            .describe("Force of the clog on the tool along X (negative: pushes the drill back); with the TLM port, at the line's end for the wave tlm.c"),
        V::real(21, "penetration", |m| m.penetration())
            .output()
            .units("m", "mm")
            .feedthrough(&[VR_X])
            .initial_depends_on(&[1, VR_X])
            .describe("Tip position past the clog face"),
        V::boolean(22, "broken", |m| m.broken)
            .output()
            .initial_depends_on(&[])
            .describe("The clog has broken through"),
        V::integer(23, "breakthroughs", |m| m.breakthroughs)
            .output()
            .initial_depends_on(&[])
            .describe("Number of breakthroughs so far (0 or 1)"),
        V::real(24, "breakthrough_time", |m| m.breakthrough_time)
            .output()
            .discrete()
            .unit("s")
            .initial_depends_on(&[])
            .describe("Time of the breakthrough (−1 before it)"),
        V::real(26, "tlm.wave", |m| m.wave_out)
            .output()
            .unit("N")
            .initial_depends_on(&[])
            .describe("TLM port: the wave sent back to the robot (its tlm.c), c − 2·Z_c·u with u the line end's mean velocity over the last step (0 at the start: the line at rest)"),
        V::real(27, "tlm.Zc", |m| m.impedance)
            .output()
            .unit("N.s/m")
            .initial_depends_on(&[9])
            .describe("TLM port: the impedance, for the robot's tlm.Zc"),
        V::real(28, "x_end", |m| m.x_end)
            .output()
            .units("m", "mm")
            .initial_depends_on(&[VR_X])
            .describe("TLM port: the clog's end of the line, where the clog meets the tool (x_tip at the start)"),
        V::real(29, "work", |m| m.work)
            .output()
            .unit("J")
            .initial_depends_on(&[])
            .describe("Work done on the clog by the tool: without the port, the held force times v_tip·h per step; with it, exact at the line's end (the line's own energy is in its waves: docs/coupling.md)"),
        V::real(30, "z.touch", |m| m.indicators()[0])
            .local()
            .units("m", "mm")
            .describe("Event indicator: penetration δ (contact begins or ends at 0)"),
        V::real(31, "z.end", |m| m.indicators()[1])
            .local()
            .units("m", "mm")
            .describe("Event indicator: L − δ (the tip leaves the clog at 0)"),
        V::real(32, "z.breakthrough", |m| m.indicators()[2])
            .local()
            .unit("N")
            .describe(
                "Event indicator: F_b − |F| while intact (the clog breaks at 0), 1 N once broken",
            ),
        // continuous (a running maximum, non-smooth): Model Exchange raises it at every
        // completed integrator step, not only at events
        V::real(25, "peak_force", |m| m.peak_force)
            .output()
            .unit("N")
            .initial_depends_on(&[1, 2, 3, VR_X, VR_V])
.describe("Largest contact force magnitude seen at a communication point (with the TLM port: at any instant; Model Exchange: at the host's completed steps and events)"),
    ];
    VariableTable::new(vars).expect("ClogContact variable table")
}

impl FmuModel for ClogContact {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn build_table() -> VariableTable<Self> {
        table()
    }

    fn table_cache() -> &'static TableCache<Self> {
        static C: TableCache<ClogContact> = TableCache::new();
        &C
    }

    fn new() -> Self {
        ClogContact {
            x_clog: 2.756,
            stiffness: 2.0e5,
            damping: 500.0,
            breakthrough_force: 200.0,
            friction_force: 20.0,
            friction_velocity: 1e-3,
            length: 0.05,
            label: "clog".into(),
            impedance: 0.0,
            round_trip: 2,
            x: 2.656,
            v: 0.0,
            wave_in: 0.0,
            x_rate: 0.0,
            v_rate: 0.0,
            x_end: 2.656,
            wave_out: 0.0,
            work: 0.0,
            line_compliance: 0.0,
            broken: false,
            break_pending: false,
            breakthroughs: 0,
            breakthrough_time: -1.0,
            peak_force: 0.0,
            time: 0.0,
        }
    }

    fn initialize(&mut self, start_time: f64, _log: &mut Log) -> Result<(), ModelError> {
        self.check()?;
        self.time = start_time;
        // the line starts at the tip, at rest and unloaded
        self.x_end = self.x;
        self.wave_out = 0.0;
        self.work = 0.0;
        self.line_compliance = 0.0;
        self.peak_force = self.contact_force().abs();
        Ok(())
    }

    fn parameters_changed(&mut self, _log: &mut Log) -> Result<(), ModelError> {
        self.check()
    }

    fn check_restored(&self, time: Option<f64>) -> Result<(), ModelError> {
        // before initialisation (and in initialisation mode) the peak force and the
        // clock are computed again by `initialize`: not looked at
        let skip: &[&str] = if time.is_some() {
            &[]
        } else {
            &["peak_force", "time"]
        };
        if let Some((name, value)) = fmu_src::first_non_finite_skipping(self, skip) {
            return Err(ModelError::NonFinite { name, value });
        }
        if time.is_some() {
            self.check()?;
        }
        // before initialisation no step has been taken: the clog is intact; after it, a
        // breakthrough happened at a communication point up to now (the model sums t + h
        // as the host sends it, the instance's clock with compensation: ulps apart)
        if self.break_pending && (self.broken || time.is_none()) {
            return Err(ModelError::Invalid(
                "break_pending = true: only an intact clog, after initialisation, has a breakthrough waiting".into(),
            ));
        }
        let latch_ok = match (self.broken, self.breakthroughs, time) {
            (false, 0, _) => self.breakthrough_time == -1.0,
            (true, 1, Some(t)) => self.breakthrough_time <= t + 1e-9 * t.abs().max(1.0),
            _ => false,
        };
        if !latch_ok {
            return Err(ModelError::Invalid(format!(
                "broken = {}, breakthroughs = {}, breakthrough_time = {} do not describe one breakthrough",
                self.broken, self.breakthroughs, self.breakthrough_time
            )));
        }
        if time.is_some() && self.peak_force < 0.0 {
            return Err(ModelError::OutOfRange {
                name: "peak_force".into(),
                value: self.peak_force,
                min: 0.0,
                max: f64::INFINITY,
            });
        }
        if let Some(t) = time {
            if (self.time - t).abs() > 1e-9 * t.abs().max(1.0) {
                return Err(ModelError::Invalid(format!(
                    "the model's time {} differs from the instance's {t}",
                    self.time
                )));
            }
        }
        Ok(())
    }

    const PROVIDES_DIRECTIONAL_DERIVATIVE: bool = true;

    fn directional_derivative(&self, unknown: u32, known: u32) -> Option<f64> {
        match (unknown, known) {
            (20, VR_C) => Some(if self.port() {
                self.contact_force_wave_partial()
            } else {
                0.0
            }),
            (20, VR_X) => Some(self.contact_force_partials().0),
            (20, VR_V) => Some(self.contact_force_partials().1),
            (21, VR_X) => Some(1.0),
            _ => None,
        }
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut Log) -> Result<StepEnd, ModelError> {
        self.step(t, h, None, log)?;
        Ok(StepEnd::Continue)
    }

    /// FMI 3.0 with early return: the step ends at the breakthrough, inside it (TLM port,
    /// interpolated inputs) or at its start (held inputs already at F_b).
    const RETURNS_EARLY_AT_EVENTS: bool = true;

    fn do_step_early(
        &mut self,
        t: f64,
        h: f64,
        event_mode: bool,
        log: &mut Log,
    ) -> Result<fmu_src::EarlyStep, ModelError> {
        let stopped_at = self.step(t, h, Some(event_mode), log)?;
        Ok(fmu_src::EarlyStep {
            end: StepEnd::Continue,
            stopped_at,
        })
    }

    fn event_pending(&self) -> bool {
        self.break_pending
    }

    const INTERPOLATES_INPUTS: bool = true;

    fn input_derivative_refused(&self, vr: u32, _value: f64) -> Option<String> {
        match vr {
            VR_C => Some(
                "the TLM wave is held over a step: it is the line's delayed value by design".into(),
            ),
            VR_X | VR_V if self.port() => {
                Some("x_tip and v_tip are not used with the TLM port".into())
            }
            _ => None,
        }
    }

    fn set_input_derivative(&mut self, vr: u32, value: f64) {
        match vr {
            VR_X => self.x_rate = value,
            VR_V => self.v_rate = value,
            _ => {}
        }
    }

    const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 1;

    /// Plain coupling: through the contact law's partials and the inputs' derivatives. TLM
    /// port: along the line end's motion with the wave held.
    fn output_derivative(&self, vr: u32) -> Result<f64, String> {
        let (df, dpen, dend, dwork) = if self.port() {
            let d = self.end_penetration();
            let phase = self.phase(d, self.wave_in);
            let (u, f) = self.port_state(phase, d, self.wave_in);
            let k = self.port_stiffness();
            let df2 = if phase == Phase::Contact {
                k * self.impedance * u / (self.impedance + self.damping)
            } else {
                0.0
            };
            (-df2, u + self.line_compliance * df2, u, f * u)
        } else {
            let (fx, fv) = self.contact_force_partials();
            (
                fx * self.x_rate + fv * self.v_rate,
                self.x_rate,
                0.0,
                -self.contact_force() * self.v,
            )
        };
        match vr {
            20 => Ok(df),
            21 => Ok(dpen),
            27 => Ok(0.0),
            28 => Ok(dend),
            29 => Ok(dwork),
            _ => Err("a latch, a running maximum or a step's value: no time derivative".into()),
        }
    }

    // Model Exchange: no continuous states (the clog is a function of the tip's position
    // and velocity and of its latch); the breakthrough is a state event the host locates.
    const MODEL_EXCHANGE: bool = true;
    const EVENT_INDICATORS: usize = 3;

    fn set_time(&mut self, t: f64) {
        self.time = t;
    }

    fn evaluate(&mut self, t: f64, _log: &mut Log) -> Result<(), ModelError> {
        if self.port() {
            return Err(ModelError::Invalid(format!(
                "{}: the TLM port (impedance = {} N.s/m) needs Co-Simulation, where the clog integrates its end of the line; in Model Exchange the host's solver couples the contact directly: set impedance = 0",
                self.label, self.impedance
            )));
        }
        self.time = t;
        Ok(())
    }

    /// `[δ, L − δ, F_b − |F|]` ([`ClogContact::indicators`]).
    fn event_indicators(&self, z: &mut [f64]) {
        z.copy_from_slice(&self.indicators());
    }

    fn event_indicator_vrs() -> &'static [u32] {
        &[30, 31, 32]
    }

    fn completed_integrator_step(
        &mut self,
        _t: f64,
        _log: &mut Log,
    ) -> Result<StepEnd, ModelError> {
        self.peak_force = self.peak_force.max(self.contact_force().abs());
        Ok(StepEnd::Continue)
    }

    /// The breakthrough latch at an event: the host locates the indicator's zero to within
    /// its tolerance, on either side, so a force within 1 ppm of F_b breaks the clog.
    /// Co-Simulation with Event Mode: the break a step stopped at ([`ClogContact::break_pending`]).
    fn event_update(&mut self, t: f64, log: &mut Log) -> Result<fmu_src::EventUpdate, ModelError> {
        if self.break_pending {
            self.break_pending = false;
            let f = self.contact_force().abs();
            self.break_through(t, f, log);
            return Ok(fmu_src::EventUpdate::default());
        }
        self.latch(self.breakthrough_force * (1.0 - 1e-6), log);
        Ok(fmu_src::EventUpdate::default())
    }

    fn documentation() -> String {
        "<h2>Equations</h2><p>Penetration δ = x_tip − x_clog. Intact: F = −max(0, k·δ + d·v). \
         Breaks when |F| ≥ F_b at a communication point (Co-Simulation) or at the state event \
         F_b − |F| = 0 (Model Exchange); then F = −F_s·tanh(v/v_s) for 0 &lt; δ &lt; L, else 0. \
         Couple <code>F_contact.x</code> to the robot's <code>F_tool.x</code> and the robot's <code>tcp.x</code> (and velocity) to <code>x_tip</code>/<code>v_tip</code>.</p>"
            .into()
    }

    /// The drill tip driven into the clog at 0.5 mm/s from 1 mm before its face: contact at
    /// 2 s, breakthrough at 200 N about 1 mm later, then sliding friction.
    fn reference_experiment() -> Option<ReferenceExperiment> {
        Some(ReferenceExperiment {
            outputs: &["F_contact.x", "penetration", "peak_force"],
            inputs: &["x_tip", "v_tip"],
            input_values: |t| {
                let face = ClogContact::new().x_clog;
                vec![face - 1e-3 + REFERENCE_SPEED * t, REFERENCE_SPEED]
            },
        })
    }
}

/// The drill speed of the reference experiment (m/s).
pub const REFERENCE_SPEED: f64 = 5e-4;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn force_pushes_back_then_breaks_then_slides() {
        let mut m = ClogContact::new();
        let mut log = Log::default();
        m.initialize(0.0, &mut log).unwrap();
        m.x = m.x_clog - 1e-3;
        assert_eq!(m.contact_force(), 0.0);
        m.x = m.x_clog + 0.5e-3;
        m.v = 0.0;
        assert!((m.contact_force() + 100.0).abs() < 1e-9);
        m.do_step(0.0, 0.01, &mut log).unwrap();
        assert!(!m.broken);
        m.x = m.x_clog + 1.01e-3; // 202 N
        m.do_step(0.01, 0.01, &mut log).unwrap();
        assert!(m.broken);
        assert_eq!(m.breakthroughs, 1);
        m.v = 5e-3;
        assert!((m.contact_force() + 20.0 * (5.0f64).tanh()).abs() < 1e-9);
        m.x = m.x_clog + 0.06;
        assert_eq!(m.contact_force(), 0.0);
    }

    #[test]
    fn a_breakthrough_time_ulps_after_the_clock_is_a_valid_restored_state() {
        let mut m = ClogContact::new();
        m.broken = true;
        m.breakthroughs = 1;
        // six steps of 0.01 summed plainly (the model) and with compensation (the clock)
        m.breakthrough_time = 0.060000000000000005;
        m.time = 0.060000000000000005;
        assert_eq!(m.check_restored(Some(0.06)), Ok(()));
        // but before initialisation the clog cannot have broken
        assert!(m.check_restored(None).is_err());
        m.breakthrough_time = 0.5;
        assert!(
            m.check_restored(Some(0.06)).is_err(),
            "a breakthrough in the future"
        );
    }

    #[test]
    fn invalid_parameters_are_named() {
        let mut m = ClogContact::new();
        m.friction_force = 500.0;
        let e = m.initialize(0.0, &mut Log::default()).unwrap_err();
        assert!(e.to_string().contains("friction_force"));
    }

    /// A clog with its TLM port on, the line starting at `x0`.
    fn with_port(z: f64, round_trip: i32, x0: f64) -> ClogContact {
        let mut m = ClogContact::new();
        m.impedance = z;
        m.round_trip = round_trip;
        m.x = x0;
        m.initialize(0.0, &mut Log::default()).unwrap();
        m
    }

    #[test]
    fn the_line_end_moves_as_an_independent_integration_of_its_law_says() {
        // one step with a wave that presses hard: the end enters the clog, the force rises
        // through F_b inside the step, the clog breaks there and slides on. Reference: the
        // end's law c − Z_c·u = F(δ, u) solved for u and integrated by RK4 at 1 µs, the
        // crossing located between two of its steps
        let (z, h, c) = (2e4, 0.02, 2000.0);
        let mut m = with_port(z, 0, 2.70 - 0.2e-3);
        m.x_clog = 2.70;
        m.wave_in = c;
        let (k, d, fb) = (m.stiffness, m.damping, m.breakthrough_force);
        let u_of = |delta: f64| -> f64 {
            if delta <= 0.0 {
                c / z
            } else {
                (c - k * delta) / (z + d)
            }
        };
        let (mut delta, mut t, dt) = (-0.2e-3, 0.0, 1e-6);
        let force = |delta: f64| {
            if delta > 0.0 {
                k * delta + d * u_of(delta)
            } else {
                0.0
            }
        };
        while force(delta) < fb {
            let k1 = u_of(delta);
            let k2 = u_of(delta + 0.5 * dt * k1);
            let k3 = u_of(delta + 0.5 * dt * k2);
            let k4 = u_of(delta + dt * k3);
            delta += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            t += dt;
        }
        let mut log = Log::default();
        m.do_step(0.0, h, &mut log).unwrap();
        assert!(m.broken && m.breakthroughs == 1);
        assert!(
            (m.breakthrough_time - t).abs() < 2e-6,
            "{} vs {t}",
            m.breakthrough_time
        );
        assert!(m.breakthrough_time > 0.0 && m.breakthrough_time < h);
        assert!((m.peak_force - fb).abs() < 1e-9 * fb, "{}", m.peak_force);
        // then sliding: the friction force against c − Z_c·u, inside the clog
        let f = -m.contact_force();
        assert!(f > 0.0 && f <= m.friction_force, "{f}");
        let u = m.slide_velocity(c);
        assert!((c - z * u - f).abs() < 1e-9 * c);
        // the wave sent back is the step's mean: c − 2·Z_c·Δx/h
        let dx = m.x_end - (2.70 - 0.2e-3);
        assert!((m.wave_out - (c - 2.0 * z * dx / h)).abs() < 1e-9 * c);
    }

    #[test]
    fn a_velocity_source_through_the_line_breaks_the_clog_where_a_rigid_tool_would() {
        // the other end of the line driven at V (a rigid tool on an ideal motion), a Jacobi
        // exchange of the waves every h: against the rigid contact's F = k·V·(t − t_touch)
        // + d·V the clog breaks within one step of its time, at exactly F_b, having never
        // lost the contact; the source's work, the clog's and the line's own energy balance
        // to well below 1 %, and the line takes energy (passive), never gives it
        for (h, z) in [(0.01, 1e4), (0.001, 1e4), (0.01, 5e3)] {
            let v = 3e-3;
            let x0 = 2.70 - 0.1;
            let mut m = with_port(z, 2, x0);
            m.x_clog = 2.70;
            let (k, d, fb) = (m.stiffness, m.damping, m.breakthrough_force);
            let t_touch = 0.1 / v;
            let t_break = t_touch + (fb - d * v) / (k * v);
            let mut log = Log::default();
            let mut w_src = 0.0; // the wave out of the source's end
            let (mut w_source_work, mut touched, mut lost) = (0.0, false, 0);
            let (mut w0, mut drift) = (0.0, 0.0);
            let n = ((t_break + 0.5) / h) as usize;
            for i in 0..n {
                let t = i as f64 * h;
                let c_clog = w_src;
                let w_clog = m.wave_out;
                // Jacobi: both ends step on the other's wave of the last step
                m.wave_in = c_clog;
                let c_src = w_clog;
                let f_src = c_src + z * v;
                m.do_step(t, h, &mut log).unwrap();
                w_source_work += f_src * v * h;
                w_src = c_src + 2.0 * z * v;
                let f = -m.contact_force();
                if !m.broken {
                    if f > 0.0 {
                        touched = true;
                    } else if touched {
                        lost += 1;
                    }
                    // the line's energy: both waves in flight, h·w²/(4·Z_c) each
                    let e_line = h * (w_src * w_src + m.wave_out * m.wave_out) / (4.0 * z);
                    let balance = w_source_work - m.work - e_line;
                    if !touched {
                        w0 = balance;
                    } else {
                        drift = balance - w0;
                        assert!(drift >= -1e-12, "h {h}, Z_c {z}: the line gave {drift} J");
                    }
                }
            }
            assert_eq!(m.breakthroughs, 1, "h {h}, Z_c {z}");
            assert_eq!(lost, 0, "h {h}, Z_c {z}");
            // over the whole episode, up to the last point before the breakthrough
            assert!(
                drift < 0.01 * fb * fb / (2.0 * k),
                "h {h}, Z_c {z}: drift {drift} J"
            );
            assert!(
                (m.breakthrough_time - t_break).abs() <= h,
                "h {h}, Z_c {z}: {} vs {t_break}",
                m.breakthrough_time
            );
            assert!((m.peak_force - fb).abs() < 1e-9 * fb, "{}", m.peak_force);
        }
    }

    #[test]
    fn the_wave_partial_matches_finite_differences_in_every_phase() {
        for (x_end, broken) in [(2.70 + 0.4e-3, false), (2.70 + 2e-3, true), (2.69, false)] {
            let mut m = with_port(1e4, 2, 2.69);
            m.x_clog = 2.70;
            m.x_end = x_end;
            m.broken = broken;
            m.line_compliance = 0.01 / 1e4;
            m.wave_in = 90.0;
            let an = m.contact_force_wave_partial();
            let eps = 1e-4;
            let f = |c: f64| {
                let mut n = m.clone();
                n.wave_in = c;
                n.contact_force()
            };
            let fd = (f(90.0 + eps) - f(90.0 - eps)) / (2.0 * eps);
            assert!(
                (an - fd).abs() < 1e-6,
                "δ {x_end}, broken {broken}: {an} vs {fd}"
            );
        }
    }

    #[test]
    fn the_port_is_refused_in_model_exchange_and_below_the_clogs_stiffness() {
        let mut m = with_port(1e4, 2, 2.6);
        let e = m.evaluate(0.0, &mut Log::default()).unwrap_err();
        assert!(e.to_string().contains("Co-Simulation"), "{e}");
        // a line softer than half the clog at this step: named, with the impedance to use
        let mut m = with_port(1e3, 2, 2.6);
        let e = m.do_step(0.0, 0.01, &mut Log::default()).unwrap_err();
        assert!(
            e.to_string().contains("raise the impedance above 4000"),
            "{e}"
        );
    }

    /// An initialised clog whose tip is `gap` before the face, moving in at `v`, with its
    /// position interpolated over the steps (ẋ = v).
    fn entering(gap: f64, v: f64) -> ClogContact {
        let mut m = ClogContact::new();
        m.initialize(0.0, &mut Log::default()).unwrap();
        m.x = m.x_clog - gap;
        m.v = v;
        m.set_input_derivative(VR_X, v);
        m
    }

    #[test]
    fn interpolated_inputs_break_the_clog_at_its_instant_inside_the_step() {
        // the tip enters at 0.2 m/s from 0.1 mm before the face: F = k·δ + d·v reaches
        // 200 N 3 ms into the step (δ = 0.5 mm); held inputs see no contact in this step
        let mut log = Log::default();
        let mut m = entering(1e-4, 0.2);
        let (xc, k, d) = (m.x_clog, m.stiffness, m.damping);
        let mut held = m.clone();
        held.set_input_derivative(VR_X, 0.0);
        m.do_step(0.0, 0.01, &mut log).unwrap();
        let s_b = (m.breakthrough_force - d * 0.2 + k * 1e-4) / (k * 0.2);
        assert!((s_b - 3e-3).abs() < 1e-12);
        assert!(
            m.broken && (m.breakthrough_time - s_b).abs() < 1e-12,
            "{}",
            m.breakthrough_time
        );
        assert!(
            (m.peak_force - m.breakthrough_force).abs() < 1e-9,
            "{}",
            m.peak_force
        );
        assert!((m.x - (xc - 1e-4 + 0.2 * 0.01)).abs() < 1e-15);
        // the work, exactly: the spring-damper from the touch to the break, then friction
        let (s0, fs) = (5e-4, m.friction_force * (0.2 / m.friction_velocity).tanh());
        let intact = 0.2 * (0.5 * k * 0.2 * (s_b - s0).powi(2) + d * 0.2 * (s_b - s0));
        let sliding = fs * 0.2 * (0.01 - s_b);
        assert!(
            (m.work - (intact + sliding)).abs() < 1e-9 * m.work,
            "{} vs {}",
            m.work,
            intact + sliding
        );
        held.do_step(0.0, 0.01, &mut log).unwrap();
        assert!(!held.broken && held.peak_force == 0.0);
    }

    #[test]
    fn output_derivatives_match_finite_differences_plain_and_through_the_line() {
        // plain: the contact law along the inputs' derivatives
        let mut m = ClogContact::new();
        m.initialize(0.0, &mut Log::default()).unwrap();
        m.x = m.x_clog + 4e-4;
        m.v = 3e-3;
        m.set_input_derivative(VR_X, 3e-3);
        m.set_input_derivative(VR_V, -0.02);
        let e = 1e-6;
        let moved = |s: f64| {
            let mut c = m.clone();
            c.x += 3e-3 * s;
            c.v += -0.02 * s;
            c
        };
        let fd = (moved(e).contact_force() - moved(-e).contact_force()) / (2.0 * e);
        let an = m.output_derivative(20).unwrap();
        assert!((an - fd).abs() < 1e-6 * fd.abs(), "{an} vs {fd}");
        assert_eq!(m.output_derivative(21), Ok(3e-3));
        assert!(
            m.output_derivative(25).is_err(),
            "peak_force is a running maximum"
        );
        // through the line: the end's motion over a short step, the wave held (round_trip 0:
        // a step's length sets the line's compliance otherwise, and the short step's differs)
        let mut p = with_port(1e4, 0, 2.70 - 1e-4);
        p.x_clog = 2.70;
        p.wave_in = 300.0;
        p.do_step(0.0, 0.01, &mut Log::default()).unwrap();
        assert!(p.contact_force() < 0.0, "in contact");
        let (f0, pen0, x0) = (p.contact_force(), p.penetration(), p.x_end);
        let (df, dpen, dx) = (
            p.output_derivative(20).unwrap(),
            p.output_derivative(21).unwrap(),
            p.output_derivative(28).unwrap(),
        );
        let mut q = p.clone();
        let dt = 1e-7;
        q.do_step(0.01, dt, &mut Log::default()).unwrap();
        for (name, an, fd) in [
            ("F_contact.x", df, (q.contact_force() - f0) / dt),
            ("penetration", dpen, (q.penetration() - pen0) / dt),
            ("x_end", dx, (q.x_end - x0) / dt),
        ] {
            assert!(
                (an - fd).abs() < 1e-4 * fd.abs().max(1e-9),
                "{name}: {an} vs {fd}"
            );
        }
    }

    #[test]
    fn an_interpolated_tip_fast_enough_breaks_the_clog_at_the_touch_once() {
        // at 0.5 m/s the damper alone (d·v = 250 N) exceeds F_b at the touch: the clog breaks
        // there, once, with the force it met; a break falling on the step's end counts once
        let mut log = Log::default();
        let mut m = entering(1e-3, 0.5);
        m.do_step(0.0, 0.01, &mut log).unwrap();
        assert_eq!(m.breakthroughs, 1);
        assert!(
            (m.breakthrough_time - 2e-3).abs() < 1e-12,
            "{}",
            m.breakthrough_time
        );
        assert!((m.peak_force - 250.0).abs() < 1e-9, "{}", m.peak_force);
        // a break on the step's end: F = 80 N + 4·10⁴ N/s · s reaches 200 N at 3 ms; steps
        // ending a few ulps either side of it break once at most, and at F_b
        for h in [
            0.003 - 4e-18,
            0.003 - 1e-18,
            0.003,
            0.003 + 1e-18,
            0.003 + 4e-18,
        ] {
            let mut m = entering(1e-4, 0.2);
            m.do_step(0.0, h, &mut log).unwrap();
            assert!(m.breakthroughs <= 1, "{h}");
            assert!((m.peak_force - 200.0).abs() < 1e-6, "{h}: {}", m.peak_force);
            assert_eq!(m.check_restored(Some(h)), Ok(()), "{h}");
        }
    }
}
