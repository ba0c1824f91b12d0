//! Model Exchange declared on the struct alone: `#[fmu(state)]`, `#[fmu(derivative_of = …)]`
//! and `depends_on`, with no value reference repeated and none of the state methods
//! written: an oscillator x'' = −ω²x whose state is an array, integrated by a host loop
//! here (classical Runge–Kutta through the glue's Model Exchange calls) against its closed
//! form.
use crate::test_model;
use fmu_src::describe::describe;
use fmu_src::lifecycle::FmiState;
use fmu_src::{
    Block, FmuModel, Instance, Log, ModelError, ModelInfo, Parameters, Status, StepEnd, TableCache,
    VariableTable,
};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Serialize, Deserialize, Parameters)]
struct Osc {
    /// Angular frequency
    #[fmu(vr = 1, unit = "rad/s", min = 0.0)]
    w: f64,
    /// Position and velocity
    #[fmu(vr = 10, output, state, name = "x[{}]")]
    x: [f64; 2],
    /// Their time derivatives
    #[fmu(vr = 20, name = "der(x[{}])", derivative_of = x, depends_on = [x])]
    dx: [f64; 2],
}

static INFO: ModelInfo = test_model::info("Osc", "an oscillator");

impl FmuModel for Osc {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn build_table() -> VariableTable<Self> {
        VariableTable::new(Osc::variables(&Block::new("", 0, |m| m, |m| m))).expect("table")
    }
    fn table_cache() -> &'static TableCache<Self> {
        static C: TableCache<Osc> = TableCache::new();
        &C
    }
    fn new() -> Self {
        Osc {
            w: 2.0,
            x: [1.0, 0.0],
            dx: [0.0, -4.0],
        }
    }
    fn initialize(&mut self, _t0: f64, _log: &mut Log) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64, _log: &mut Log) -> Result<StepEnd, ModelError> {
        Err(ModelError::Invalid("Model Exchange only".into()))
    }
    const MODEL_EXCHANGE: bool = true;
    fn evaluate(&mut self, _t: f64, _log: &mut Log) -> Result<(), ModelError> {
        self.dx = [self.x[1], -self.w * self.w * self.x[0]];
        Ok(())
    }
}

#[test]
fn the_description_pairs_each_derivative_with_its_state() {
    let md = describe::<Osc>().unwrap();
    let errs = fmu_src::model_description::rules::check(&md);
    assert!(errs.is_empty(), "{errs:?}");
    let vars = &md.model_variables.variables;
    let index = |n: &str| 1 + vars.iter().position(|v| v.name == n).unwrap() as u32;
    let xml = md.to_xml().unwrap();
    for (d, s) in [("der(x[1])", "x[1]"), ("der(x[2])", "x[2]")] {
        let line = xml
            .lines()
            .skip_while(|l| !l.contains(&format!("name=\"{d}\"")))
            .take(3)
            .collect::<String>();
        assert!(
            line.contains(&format!("derivative=\"{}\"", index(s))),
            "{d}: {line}"
        );
    }
    let der = md.model_structure.derivatives.as_ref().unwrap();
    let deps = format!("{} {}", index("x[1]"), index("x[2]"));
    assert_eq!(der.unknowns.len(), 2);
    for u in &der.unknowns {
        assert_eq!(u.dependencies.as_deref(), Some(deps.as_str()));
    }
}

#[test]
fn a_host_integrates_the_oscillator_through_the_default_state_methods() {
    let md = describe::<Osc>().unwrap();
    let mut i =
        Instance::<Osc>::new("osc", &md.guid, false, None, false, Box::new(|_, _, _| {})).unwrap();
    let mut n = [0.0; 2];
    assert_eq!(i.get_nominals(&mut n), Status::Ok);
    assert_eq!(n, [1.0, 1.0]);
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert!(!i.new_discrete_states().unwrap().new_discrete_states_needed);
    assert_eq!(i.enter_continuous_time_mode(), Status::Ok);
    assert_eq!(i.state(), FmiState::ContinuousTimeMode);
    let w = 2.0f64;
    let (dt, steps) = (1e-3, 3000);
    let f = |i: &mut Instance<Osc>, t: f64, x: [f64; 2]| {
        assert_eq!(i.set_time(t), Status::Ok);
        assert_eq!(i.set_continuous_states(&x), Status::Ok);
        let mut d = [0.0; 2];
        assert_eq!(i.get_derivatives(&mut d), Status::Ok);
        d
    };
    let mut x = [0.0; 2];
    assert_eq!(i.get_continuous_states(&mut x), Status::Ok);
    assert_eq!(x, [1.0, 0.0], "the start values, read through the table");
    let mut t = 0.0;
    for _ in 0..steps {
        let k1 = f(&mut i, t, x);
        let k2 = f(
            &mut i,
            t + dt / 2.0,
            [x[0] + dt / 2.0 * k1[0], x[1] + dt / 2.0 * k1[1]],
        );
        let k3 = f(
            &mut i,
            t + dt / 2.0,
            [x[0] + dt / 2.0 * k2[0], x[1] + dt / 2.0 * k2[1]],
        );
        let k4 = f(&mut i, t + dt, [x[0] + dt * k3[0], x[1] + dt * k3[1]]);
        for k in 0..2 {
            x[k] += dt / 6.0 * (k1[k] + 2.0 * k2[k] + 2.0 * k3[k] + k4[k]);
        }
        t += dt;
        assert_eq!(i.set_time(t), Status::Ok);
        assert_eq!(i.set_continuous_states(&x), Status::Ok);
        assert!(i.completed_integrator_step().is_ok());
    }
    // the states set are the states read, and the output x[1] is the state
    let mut back = [0.0; 2];
    assert_eq!(i.get_continuous_states(&mut back), Status::Ok);
    assert_eq!(back, x);
    let mut y = [0.0; 3];
    assert_eq!(
        i.get_real(&[Osc::VR_X, Osc::VR_DX + 1, Osc::VR_W], &mut y),
        Status::Ok
    );
    assert_eq!(y[0], x[0]);
    assert_eq!(
        y[1],
        -w * w * x[0],
        "der(x[2]) evaluated at the last states"
    );
    assert_eq!(y[2], w);
    // against the closed form x = cos(ωt), v = −ω sin(ωt) (RK4 at ω·dt = 2e-3: ~1e-12)
    assert!((x[0] - (w * t).cos()).abs() < 1e-10, "{x:?} at {t}");
    assert!((x[1] + w * (w * t).sin()).abs() < 1e-10, "{x:?} at {t}");
    // a state is no input: fmi2SetReal refuses it though the glue sets it through its setter
    assert_eq!(i.set_real(&[Osc::VR_X], &[0.0]), Status::Error);
}
