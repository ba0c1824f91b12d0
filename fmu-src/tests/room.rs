//! The walk-through model of docs/exporting.md, compiled and checked here: a heated room
//! with units of its own (J/K, W/K, K/s, displayed as kJ/K, degC, K/h) read by the unit
//! grammar, and a Model Exchange interface declared on the struct. Its description carries
//! the units' SI definitions, and its Model Exchange run (explicit Euler through the glue's
//! calls at 1 s) meets the closed form of C·T' = P − G·(T − T_out).
use crate::test_model;
use fmu_src::describe::describe;
use fmu_src::{
    Block, FmuModel, Instance, Log, ModelError, ModelInfo, Parameters, Status, StepEnd, TableCache,
    VariableTable,
};
use serde::{Deserialize, Serialize};

// docs:start (docs/exporting.md quotes from here to docs:end; a test keeps them alike)
#[derive(Debug, Clone, Serialize, Deserialize, Parameters)]
pub struct Room {
    /// Heat capacity of the air and furniture
    #[fmu(vr = 1, tunable, unit = "J/K", display = "kJ/K", min = 1.0)]
    pub c: f64,
    /// Conductance through the walls
    #[fmu(vr = 2, tunable, unit = "W/K", min = 0.0)]
    pub g: f64,
    /// Heater power
    #[fmu(vr = 3, input, unit = "W", display = "kW", min = 0.0)]
    pub p: f64,
    /// Outside temperature
    #[fmu(vr = 4, input, unit = "K", display = "degC")]
    pub t_out: f64,
    /// Room temperature, the continuous state
    #[fmu(vr = 5, output, state, unit = "K", display = "degC")]
    pub t: f64,
    /// Its rate of change
    #[fmu(vr = 6, name = "der(t)", derivative_of = t, depends_on = [t, p, t_out], unit = "K/s", display = "K/h")]
    pub der_t: f64,
}
// docs:end

static INFO: ModelInfo = test_model::info("Room", "a heated room");

impl Room {
    fn rate(&self) -> f64 {
        (self.p - self.g * (self.t - self.t_out)) / self.c
    }
}

impl FmuModel for Room {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn build_table() -> VariableTable<Self> {
        VariableTable::new(Room::variables(&Block::new("", 0, |m| m, |m| m))).expect("table")
    }
    fn table_cache() -> &'static TableCache<Self> {
        static C: TableCache<Room> = TableCache::new();
        &C
    }
    fn new() -> Self {
        Room {
            c: 2e5,
            g: 50.0,
            p: 1000.0,
            t_out: 263.15,
            t: 293.15,
            der_t: 0.0,
        }
    }
    fn initialize(&mut self, _t0: f64, _log: &mut Log) -> Result<(), ModelError> {
        self.der_t = self.rate();
        Ok(())
    }
    // Co-Simulation: the exact solution over the step
    fn do_step(&mut self, _t: f64, h: f64, _log: &mut Log) -> Result<StepEnd, ModelError> {
        let steady = self.t_out + self.p / self.g;
        self.t = steady + (self.t - steady) * (-self.g * h / self.c).exp();
        self.der_t = self.rate();
        Ok(StepEnd::Continue)
    }
    // Model Exchange: the host integrates `t`; the model keeps `der_t` up to date
    const MODEL_EXCHANGE: bool = true;
    fn evaluate(&mut self, _t: f64, _log: &mut Log) -> Result<(), ModelError> {
        self.der_t = self.rate();
        Ok(())
    }
}

#[test]
fn the_rooms_units_are_defined_from_their_strings() {
    let md = describe::<Room>().unwrap();
    assert!(fmu_src::model_description::rules::check(&md).is_empty());
    let units = md.unit_definitions.unwrap().units;
    let unit = |n: &str| {
        units
            .iter()
            .find(|u| u.name == n)
            .unwrap_or_else(|| panic!("{n}"))
    };
    let jk = unit("J/K").base_unit.clone().unwrap();
    assert_eq!((jk.kg, jk.m, jk.s, jk.k), (1, 2, -2, -1));
    assert_eq!(unit("J/K").display_units[0].name, "kJ/K");
    assert_eq!(unit("J/K").display_units[0].factor.map(|f| f.0), Some(1e-3));
    let ks = unit("K/s");
    assert_eq!(ks.display_units[0].name, "K/h");
    assert_eq!(ks.display_units[0].factor.map(|f| f.0), Some(3600.0));
    let wk = unit("W/K").base_unit.clone().unwrap();
    assert_eq!((wk.kg, wk.m, wk.s, wk.k), (1, 2, -3, -1));
    // K keeps the catalogue's degC: display = K − 273.15
    let k = unit("K");
    let degc = k.display_units.iter().find(|d| d.name == "degC").unwrap();
    assert_eq!(degc.offset.map(|o| o.0), Some(-273.15));
}

#[test]
fn the_rooms_model_exchange_meets_its_closed_form() {
    let md = describe::<Room>().unwrap();
    let mut i = Instance::<Room>::new("room", &md.guid, false, None, false, Box::new(|_, _, _| {}))
        .unwrap();
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert!(!i.new_discrete_states().unwrap().new_discrete_states_needed);
    assert_eq!(i.enter_continuous_time_mode(), Status::Ok);
    let (mut x, mut dx) = ([0.0], [0.0]);
    let h = 1.0;
    for k in 0..3600 {
        assert_eq!(i.get_continuous_states(&mut x), Status::Ok);
        assert_eq!(i.get_derivatives(&mut dx), Status::Ok);
        x[0] += h * dx[0];
        assert_eq!(i.set_time((k + 1) as f64 * h), Status::Ok);
        assert_eq!(i.set_continuous_states(&x), Status::Ok);
        assert!(i.completed_integrator_step().is_ok());
    }
    // T(t) = T∞ + (T0 − T∞)·e^(−t/τ), T∞ = T_out + P/G = 283.15 K, τ = C/G = 4000 s; the
    // Euler steps give T∞ + (T0 − T∞)·(1 − h/τ)^n exactly, within h/(2τ)·(t/τ) ≈ 1e-4 of it
    let (steady, t0, tau) = (263.15 + 1000.0 / 50.0, 293.15, 2e5 / 50.0);
    let euler = steady + (t0 - steady) * (1.0 - h / tau).powi(3600);
    let exact = steady + (t0 - steady) * (-3600.0f64 / tau).exp();
    assert!((x[0] - euler).abs() < 1e-9, "{} vs {euler}", x[0]);
    assert!((x[0] - exact).abs() < 1e-3, "{} vs {exact}", x[0]);
    assert!(x[0] < t0 - 5.0, "it cooled: {}", x[0]);
}

#[test]
fn docs_exporting_md_quotes_this_model() {
    let me = include_str!("room.rs");
    let start = me.find("// docs:start").unwrap();
    let body = &me[me[start..].find('\n').unwrap() + start + 1..me.find("// docs:end").unwrap()];
    let docs = include_str!("../../docs/exporting.md");
    assert!(
        docs.contains(body),
        "docs/exporting.md no longer quotes:\n{body}"
    );
}
