//! Interpolation inside an internal step that passes a communication point, and the
//! error samples of one doStep.
use crate::plant::{Command, Modes, Plant, Y};
use manipulator::{Vec3, Vec5};
use serde::{Deserialize, Serialize};

/// An internal step that ends after the current communication point: the values at
/// points inside it are interpolated (cubic Hermite from the values and derivatives at
/// both ends, third order like the method).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Ahead {
    pub t0: f64,
    pub y0: Y,
    pub f0: Y,
    pub t1: f64,
    pub y1: Y,
    pub f1: Y,
    /// The command at t1 (the next step starts there).
    pub cmd1: Command,
    /// The modes the next step starts with, and the state it starts from, when a mode changes
    /// at t1 (an event located at the step's end: a stopped motor's speed set to 0, a sample's
    /// integral); until then the simulator's modes and this step's own end are in force.
    #[serde(default)]
    pub next: Option<(Modes, Y)>,
}

impl Ahead {
    /// The state at t in [t0, t1].
    pub fn at(&self, t: f64) -> Y {
        hermite(
            (self.t0, &self.y0, &self.f0),
            (self.t1, &self.y1, &self.f1),
            t,
        )
    }
}

/// The cubic Hermite interpolant of a step from (t0, y0, f0) to (t1, y1, f1) at t
/// (clamped to the step; [`integrator::hermite`]).
pub(super) fn hermite(a: (f64, &Y, &Y), b: (f64, &Y, &Y), t: f64) -> Y {
    integrator::hermite(a, b, t)
}

/// Error samples one doStep may take ([`Config::error_sample_period`]); a longer
/// doStep is refused before anything changes (about 4 s of compute).
///
/// [`Config::error_sample_period`]: crate::config::Config::error_sample_period
pub const MAX_ERROR_SAMPLES: f64 = 1e7;

/// The error samples of one doStep from t to t1: the instants k·period strictly inside
/// (t, t1) (the communication points at either end are tracked when they are reached;
/// a margin of 1e-9 relative keeps an instant that is the host's next time in its last
/// bits from being taken twice), and the running maximum of |tcp − tcp_ref| over them.
#[derive(Debug, Clone, Copy)]
pub(super) struct Sampler {
    pub(super) period: f64,
    pub(super) lo: f64,
    pub(super) hi: f64,
    pub(super) max: Vec3,
}

impl Sampler {
    pub(super) fn new(period: f64, t: f64, t1: f64) -> Option<Sampler> {
        (period > 0.0).then(|| {
            let eps = 1e-9 * t1.abs().max(1.0);
            Sampler {
                period,
                lo: t + eps,
                hi: t1 - eps,
                max: Vec3::zeros(),
            }
        })
    }

    /// The sample instants in (a, b] inside the window.
    pub(super) fn instants(&self, a: f64, b: f64) -> impl Iterator<Item = f64> {
        let (from, to, hi, period) = (a.max(self.lo), b, self.hi, self.period);
        let k0 = (from / period).floor();
        (0u64..)
            .map(move |i| (k0 + i as f64) * period)
            .skip_while(move |ts| *ts <= from)
            .take_while(move |ts| *ts <= to && *ts < hi)
    }

    /// Samples a step from (t0, y0, f0) to (t1, y1, f1); `f` gives f0 and f1 when the
    /// step holds a sample (they cost two right-hand sides).
    pub(super) fn sample(
        &mut self,
        plant: &Plant,
        held: &Vec5,
        (t0, y0): (f64, &Y),
        (t1, y1): (f64, &Y),
        f: impl FnOnce() -> Result<(Y, Y), String>,
    ) -> Result<(), String> {
        let mut it = self.instants(t0, t1).peekable();
        if it.peek().is_none() {
            return Ok(());
        }
        let (f0, f1) = f()?;
        for ts in it {
            let y = hermite((t0, y0, &f0), (t1, y1, &f1), ts);
            self.max = self.max.sup(&plant.tcp_error(ts, &y, held)?);
        }
        Ok(())
    }
}
