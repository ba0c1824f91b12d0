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
    // inputs
    pub x: f64,
    pub v: f64,
    // state
    pub broken: bool,
    pub breakthroughs: i32,
    pub breakthrough_time: f64,
    pub peak_force: f64,
    pub time: f64,
}

impl ClogContact {
    /// Penetration of the tip into the clog (m), negative before contact.
    pub fn penetration(&self) -> f64 {
        self.x - self.x_clog
    }

    /// Force on the tool along X (N) for the current inputs and latch.
    pub fn contact_force(&self) -> f64 {
        let d = self.penetration();
        if d <= 0.0 {
            return 0.0;
        }
        if !self.broken {
            -(self.stiffness * d + self.damping * self.v).max(0.0)
        } else if d < self.length {
            -self.friction_force * (self.v / self.friction_velocity).tanh()
        } else {
            0.0
        }
    }

    /// (∂F/∂x_tip, ∂F/∂v_tip) of [`ClogContact::contact_force`] (N/m, N·s/m).
    pub fn contact_force_partials(&self) -> (f64, f64) {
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
            let th = (self.v / self.friction_velocity).tanh();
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
            self.broken = true;
            self.breakthroughs += 1;
            self.breakthrough_time = self.time;
            log.info(
                "logContact",
                format!(
                    "{}: breakthrough at t = {} s, force {:.1} N, penetration {:.3} mm",
                    self.label,
                    self.time,
                    f,
                    self.penetration() * 1e3
                ),
            );
        }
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
        V::real(VR_X, "x_tip", |m| m.x)
            .set_real(|m, x| m.x = x)
            .input()
            .units("m", "mm")
            .describe("Drill-tip position along X"),
        V::real(VR_V, "v_tip", |m| m.v)
            .set_real(|m, x| m.v = x)
            .input()
            .units("m/s", "mm/s")
            .describe("Drill-tip velocity along X"),
        V::real(20, "F_contact.x", |m| m.contact_force())
            .output()
            .unit("N")
            .feedthrough(&[VR_X, VR_V])
            .initial_depends_on(&[1, 2, 3, VR_X, VR_V])
            .describe("Force of the clog on the tool along X (negative: pushes the drill back)"),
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
            .describe("Largest contact force magnitude seen at a communication point (Model Exchange: at the host's completed steps and events)"),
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
            x: 2.656,
            v: 0.0,
            broken: false,
            breakthroughs: 0,
            breakthrough_time: -1.0,
            peak_force: 0.0,
            time: 0.0,
        }
    }

    fn initialize(&mut self, start_time: f64, _log: &mut Log) -> Result<(), ModelError> {
        self.check()?;
        self.time = start_time;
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
            (20, VR_X) => Some(self.contact_force_partials().0),
            (20, VR_V) => Some(self.contact_force_partials().1),
            (21, VR_X) => Some(1.0),
            _ => None,
        }
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut Log) -> Result<StepEnd, ModelError> {
        self.time = t + h;
        self.latch(self.breakthrough_force, log);
        Ok(StepEnd::Continue)
    }

    // Model Exchange: no continuous states (the clog is a function of the tip's position
    // and velocity and of its latch); the breakthrough is a state event the host locates.
    const MODEL_EXCHANGE: bool = true;
    const EVENT_INDICATORS: usize = 3;

    fn set_time(&mut self, t: f64) {
        self.time = t;
    }

    fn evaluate(&mut self, t: f64, _log: &mut Log) -> Result<(), ModelError> {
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
    fn event_update(&mut self, _t: f64, log: &mut Log) -> Result<fmu_src::EventUpdate, ModelError> {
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
}
