//! The FMU adapter: the clog's model information and its `FmuModel` implementation.
use crate::physics::Phase;
use crate::variables::*;
use crate::ClogContact;
use fmu_src::{
    DefaultExperiment, FmuModel, Log, ModelError, ModelInfo, ReferenceExperiment, StepEnd,
    TableCache, VariableTable,
};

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
            (VR_F_CONTACT, VR_C) => Some(if self.port() {
                self.contact_force_wave_partial()
            } else {
                0.0
            }),
            (VR_F_CONTACT, VR_X) => Some(self.contact_force_partials().0),
            (VR_F_CONTACT, VR_V) => Some(self.contact_force_partials().1),
            (VR_PENETRATION, VR_X) => Some(1.0),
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
            VR_F_CONTACT => Ok(df),
            VR_PENETRATION => Ok(dpen),
            VR_TLM_ZC => Ok(0.0),
            VR_X_END => Ok(dend),
            VR_WORK => Ok(dwork),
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
