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
    DefaultExperiment, FmuModel, Log, ModelError, ModelInfo, ReferenceExperiment, StepEnd,
    TableCache, Variable, VariableTable,
};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Cylinder {
    // parameters (14 Real)
    pub area: f64,
    pub mass: f64,
    pub damping: f64,
    pub stroke: f64,
    pub bulk_modulus: f64,
    pub volume: f64,
    pub leakage: f64,
    pub rated_flow: f64,
    pub rated_drop: f64,
    pub supply: f64,
    pub stop_stiffness: f64,
    pub stop_damping: f64,
    pub x0: f64,
    pub force_limit: f64,
    // an Integer, a Boolean and a String parameter
    pub substeps: i32,
    pub end_stops: bool,
    pub label: String,
    // inputs
    pub u: f64,
    pub f_ext: f64,
    // states
    pub x: f64,
    pub v: f64,
    pub p: f64,
    // outputs kept by the step
    pub dp: f64,
    pub at_stop: bool,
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
        type V = Variable<Cylinder>;
        let par = |vr: u32, name: &str, g: fn(&Cylinder) -> f64, s: fn(&mut Cylinder, f64)| {
            V::real(vr, name, g).set_real(s).fixed()
        };
        VariableTable::new(vec![
            par(1, "area", |m| m.area, |m, x| m.area = x)
                .unit("m2")
                .min(1e-6)
                .describe("Piston area"),
            par(2, "mass", |m| m.mass, |m, x| m.mass = x)
                .unit("kg")
                .min(1e-3)
                .describe("Moving mass"),
            par(3, "damping", |m| m.damping, |m, x| m.damping = x)
                .unit("N.s/m")
                .min(0.0)
                .describe("Viscous friction"),
            par(4, "stroke", |m| m.stroke, |m, x| m.stroke = x)
                .units("m", "mm")
                .min(1e-3)
                .describe("Stroke"),
            par(
                5,
                "bulk_modulus",
                |m| m.bulk_modulus,
                |m, x| m.bulk_modulus = x,
            )
            .units("Pa", "MPa")
            .min(1e6)
            .describe("Oil bulk modulus"),
            par(6, "volume", |m| m.volume, |m, x| m.volume = x)
                .unit("m3")
                .min(1e-7)
                .describe("Total oil volume of both chambers and lines"),
            par(7, "leakage", |m| m.leakage, |m, x| m.leakage = x)
                .unit("m3/(s.Pa)")
                .min(0.0)
                .describe("Internal leakage coefficient"),
            par(8, "rated_flow", |m| m.rated_flow, |m, x| m.rated_flow = x)
                .unit("m3/s")
                .min(0.0)
                .describe("Valve flow at full opening and the rated drop"),
            par(9, "rated_drop", |m| m.rated_drop, |m, x| m.rated_drop = x)
                .units("Pa", "MPa")
                .min(1.0)
                .describe("Rated pressure drop of the valve"),
            par(10, "supply", |m| m.supply, |m, x| m.supply = x)
                .units("Pa", "MPa")
                .min(0.0)
                .describe("Supply pressure"),
            par(
                11,
                "stop_stiffness",
                |m| m.stop_stiffness,
                |m, x| m.stop_stiffness = x,
            )
            .unit("N/m")
            .min(0.0)
            .describe("End-stop stiffness"),
            par(
                12,
                "stop_damping",
                |m| m.stop_damping,
                |m, x| m.stop_damping = x,
            )
            .unit("N.s/m")
            .min(0.0)
            .describe("End-stop damping"),
            par(13, "x0", |m| m.x0, |m, x| m.x0 = x)
                .units("m", "mm")
                .describe("Initial piston position"),
            par(
                14,
                "force_limit",
                |m| m.force_limit,
                |m, x| m.force_limit = x,
            )
            .unit("N")
            .min(1.0)
            .describe("Largest net force (structural limit)"),
            V::integer(15, "substeps", |m| m.substeps)
                .set_integer(|m, n| m.substeps = n)
                .fixed()
                .range(1.0, 10_000.0)
                .describe("RK4 steps per communication step"),
            V::boolean(16, "end_stops", |m| m.end_stops)
                .set_boolean(|m, b| m.end_stops = b)
                .fixed()
                .describe("Model the end stops"),
            V::string(17, "label", |m| m.label.clone())
                .set_string(|m, s| m.label = s)
                .fixed()
                .describe("A name for the cylinder"),
            V::real(20, "u", |m| m.u)
                .set_real(|m, x| m.u = x)
                .input()
                .range(-1.0, 1.0)
                .describe("Valve opening"),
            V::real(21, "F_ext", |m| m.f_ext)
                .set_real(|m, x| m.f_ext = x)
                .input()
                .unit("N")
                .describe("External load force against extension"),
            V::real(30, "x", |m| m.x)
                .output()
                .units("m", "mm")
                .describe("Piston position"),
            V::real(31, "v", |m| m.v)
                .output()
                .unit("m/s")
                .describe("Piston velocity"),
            V::real(32, "p_L", |m| m.p)
                .output()
                .units("Pa", "MPa")
                .describe("Load pressure p_A − p_B"),
            V::real(33, "dp_L", |m| m.dp)
                .output()
                .unit("Pa/s")
                .describe("Rate of the load pressure"),
            V::boolean(34, "at_stop", |m| m.at_stop)
                .output()
                .describe("The piston is against an end stop"),
            V::integer(35, "stop_hits", |m| m.stop_hits)
                .output()
                .describe("End-stop contacts since the start"),
        ])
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
