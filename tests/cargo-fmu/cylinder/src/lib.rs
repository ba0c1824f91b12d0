//! A valve-controlled double-acting hydraulic cylinder with end stops, exported as an FMU by
//! `cargo fmu build`, from outside the exporter's workspace.
//!
//! States: piston position x, velocity v, load pressure p_L = p_A − p_B.
//!   ẋ = v
//!   m v̇ = A p_L − b v − F_ext − F_stop(x, v)
//!   (V_t / 4β) ṗ_L = Q − A v − C_l p_L,   Q = Q_n u √(|p_s − sign(u) p_L| / Δp_n) sign(p_s − sign(u) p_L)
//! F_stop: a spring-damper beyond 0 and the stroke. RK4 with `substeps` steps per doStep.
#![allow(non_snake_case)] // the FMI functions `export_fmu!` defines are named fmi2…

use fmu_src::model_description::units::{BaseUnit, UnitDef};
use fmu_src::{
    Block, DefaultExperiment, FmuModel, Log, ModelError, ModelInfo, Parameters,
    ReferenceExperiment, StepEnd, TableCache, VariableTable,
};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Serialize, Deserialize, Parameters)]
pub struct Cylinder {
    // parameters (14 Real)
    /// Piston area
    #[fmu(vr = 1, unit = "m2", min = 1e-6)]
    pub area: f64,
    /// Moving mass
    #[fmu(vr = 2, unit = "kg", min = 1e-3)]
    pub mass: f64,
    /// Viscous friction
    #[fmu(vr = 3, unit = "N.s/m", min = 0.0)]
    pub damping: f64,
    /// Stroke
    #[fmu(vr = 4, unit = "m", display = "mm", min = 1e-3)]
    pub stroke: f64,
    /// Oil bulk modulus
    #[fmu(vr = 5, unit = "Pa", display = "MPa", min = 1e6)]
    pub bulk_modulus: f64,
    /// Total oil volume of both chambers and lines
    #[fmu(vr = 6, unit = "m3", min = 1e-7)]
    pub volume: f64,
    /// Internal leakage coefficient
    #[fmu(vr = 7, unit = "m3/(s.Pa)", min = 0.0)]
    pub leakage: f64,
    /// Valve flow at full opening and the rated drop
    #[fmu(vr = 8, unit = "m3/s", min = 0.0)]
    pub rated_flow: f64,
    /// Rated pressure drop of the valve
    #[fmu(vr = 9, unit = "Pa", display = "MPa", min = 1.0)]
    pub rated_drop: f64,
    /// Supply pressure
    #[fmu(vr = 10, unit = "Pa", display = "MPa", min = 0.0)]
    pub supply: f64,
    /// End-stop stiffness
    #[fmu(vr = 11, unit = "N/m", min = 0.0)]
    pub stop_stiffness: f64,
    /// End-stop damping
    #[fmu(vr = 12, unit = "N.s/m", min = 0.0)]
    pub stop_damping: f64,
    /// Initial piston position
    #[fmu(vr = 13, unit = "m", display = "mm")]
    pub x0: f64,
    /// Largest net force (structural limit)
    #[fmu(vr = 14, unit = "N", min = 1.0)]
    pub force_limit: f64,
    // an Integer, a Boolean and a String parameter
    /// RK4 steps per communication step
    #[fmu(vr = 15, min = 1, max = 10_000)]
    pub substeps: i32,
    /// Model the end stops
    #[fmu(vr = 16)]
    pub end_stops: bool,
    /// A name for the cylinder
    #[fmu(vr = 17)]
    pub label: String,
    // inputs
    /// Valve opening
    #[fmu(vr = 20, input, min = -1.0, max = 1.0)]
    pub u: f64,
    /// External load force against extension
    #[fmu(vr = 21, name = "F_ext", input, unit = "N")]
    pub f_ext: f64,
    // states
    /// Piston position
    #[fmu(vr = 30, output, unit = "m", display = "mm")]
    pub x: f64,
    /// Piston velocity
    #[fmu(vr = 31, output, unit = "m/s")]
    pub v: f64,
    /// Load pressure p_A − p_B
    #[fmu(vr = 32, name = "p_L", output, unit = "Pa", display = "MPa")]
    pub p: f64,
    // outputs kept by the step
    /// Rate of the load pressure
    #[fmu(vr = 33, name = "dp_L", output, unit = "Pa/s")]
    pub dp: f64,
    /// The piston is against an end stop
    #[fmu(vr = 34, output)]
    pub at_stop: bool,
    /// End-stop contacts since the start
    #[fmu(vr = 35, output)]
    pub stop_hits: i32,
}

static INFO: ModelInfo = ModelInfo {
    model_name: "HydraulicCylinder",
    model_identifier: "HydraulicCylinder",
    description: "Valve-controlled double-acting hydraulic cylinder with end stops",
    author: "fmu-src tests",
    version: "0.1.0",
    license: "MIT OR Apache-2.0",
    default_experiment: Some(DefaultExperiment {
        start_time: 0.0,
        stop_time: 4.0,
        tolerance: None,
        step_size: 0.01,
    }),
    log_categories: &[],
};

/// The model's own unit: a pressure rate (the catalogue has none).
static UNITS: &[UnitDef] = &[UnitDef {
    name: "Pa/s",
    base: BaseUnit::si(1, -1, -3, 0, 0, 0),
    display: &[],
}];

type Y = [f64; 3];

impl Cylinder {
    fn flow(&self, u: f64, p: f64) -> f64 {
        let drop = self.supply - u.signum() * p;
        self.rated_flow * u * (drop.abs() / self.rated_drop).sqrt() * drop.signum()
    }

    fn stop_force(&self, x: f64, v: f64) -> f64 {
        if !self.end_stops {
            return 0.0;
        }
        let beyond = if x < 0.0 {
            x
        } else if x > self.stroke {
            x - self.stroke
        } else {
            return 0.0;
        };
        self.stop_stiffness * beyond + self.stop_damping * v
    }

    fn rhs(&self, y: &Y) -> Y {
        let [x, v, p] = *y;
        let f = (self.area * p - self.damping * v - self.f_ext - self.stop_force(x, v))
            .clamp(-self.force_limit, self.force_limit);
        let q = self.flow(self.u, p);
        [
            v,
            f / self.mass,
            4.0 * self.bulk_modulus / self.volume * (q - self.area * v - self.leakage * p),
        ]
    }
}

impl FmuModel for Cylinder {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn units() -> &'static [UnitDef] {
        UNITS
    }

    fn build_table() -> VariableTable<Self> {
        VariableTable::new(Cylinder::variables(&Block::new("", 0, |m| m, |m| m)))
            .expect("a consistent table")
    }

    fn table_cache() -> &'static TableCache<Self> {
        static C: TableCache<Cylinder> = TableCache::new();
        &C
    }

    fn new() -> Self {
        Cylinder {
            area: 2e-3,
            mass: 100.0,
            damping: 2000.0,
            stroke: 0.3,
            bulk_modulus: 1.4e9,
            volume: 1e-3,
            leakage: 1e-12,
            rated_flow: 1e-4,
            rated_drop: 3.5e6,
            supply: 2.1e7,
            stop_stiffness: 1e8,
            stop_damping: 1e5,
            x0: 0.1,
            force_limit: 1e6,
            substeps: 20,
            end_stops: true,
            label: "cylinder".into(),
            u: 0.0,
            f_ext: 0.0,
            x: 0.1,
            v: 0.0,
            p: 0.0,
            dp: 0.0,
            at_stop: false,
            stop_hits: 0,
        }
    }

    fn initialize(&mut self, _t0: f64, _log: &mut Log) -> Result<(), ModelError> {
        if !(0.0..=self.stroke).contains(&self.x0) {
            return Err(ModelError::Invalid(format!(
                "x0 = {} m is outside the stroke 0 … {} m",
                self.x0, self.stroke
            )));
        }
        self.x = self.x0;
        self.v = 0.0;
        self.p = 0.0;
        self.dp = self.rhs(&[self.x, self.v, self.p])[2];
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64, _log: &mut Log) -> Result<StepEnd, ModelError> {
        let n = self.substeps.max(1);
        let dt = h / f64::from(n);
        let mut y = [self.x, self.v, self.p];
        let add = |a: &Y, b: &Y, s: f64| [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]];
        for _ in 0..n {
            let k1 = self.rhs(&y);
            let k2 = self.rhs(&add(&y, &k1, dt / 2.0));
            let k3 = self.rhs(&add(&y, &k2, dt / 2.0));
            let k4 = self.rhs(&add(&y, &k3, dt));
            for i in 0..3 {
                y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        if y.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::Failed(format!(
                "the integration diverged (substeps {n}, step {h} s): more substeps?"
            )));
        }
        [self.x, self.v, self.p] = y;
        self.dp = self.rhs(&y)[2];
        let at_stop = self.end_stops && (self.x < 0.0 || self.x > self.stroke);
        if at_stop && !self.at_stop {
            self.stop_hits += 1;
        }
        self.at_stop = at_stop;
        Ok(StepEnd::Continue)
    }

    /// The valve opened to +30 % for a second, closed, then −50 % until the piston meets the
    /// lower stop.
    fn reference_experiment() -> Option<ReferenceExperiment> {
        Some(ReferenceExperiment {
            outputs: &["x", "v", "p_L"],
            inputs: &["u", "F_ext"],
            input_values: |t| {
                let u = if t < 1.0 {
                    0.3
                } else if t < 1.5 {
                    0.0
                } else {
                    -0.5
                };
                vec![u, 500.0]
            },
        })
    }
}

fmu_src::export_fmu!(Cylinder);
