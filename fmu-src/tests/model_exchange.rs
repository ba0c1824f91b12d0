//! Model Exchange through the glue's safe instance API: a bouncing ball (two states, one
//! event indicator, a state jump at each bounce, a tunable restitution, a discrete input)
//! integrated by a host loop written here, against the closed-form bounce times; and the
//! life cycle's refusals, each of which must leave the instance as it was.
use fmu_src::describe::describe;
use fmu_src::lifecycle::{FmiState, Interface};
use fmu_src::{
    DefaultExperiment, EventUpdate, FmuModel, Instance, Log, ModelError, ModelInfo, Status,
    StepEnd, TableCache, Variable, VariableTable,
};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Serialize, Deserialize)]
struct Ball {
    g: f64,
    e: f64,
    /// discrete input: the ball is held at its height while set
    hold: i32,
    h: f64,
    v: f64,
    bounces: i32,
    time: f64,
}

static INFO: ModelInfo = ModelInfo {
    model_name: "Ball",
    model_identifier: "Ball",
    description: "a bouncing ball",
    author: "fmu-src tests",
    version: "1.0",
    license: "MIT",
    default_experiment: Some(DefaultExperiment {
        start_time: 0.0,
        stop_time: 3.0,
        tolerance: None,
        step_size: 0.01,
    }),
    log_categories: &[],
};

const G: u32 = 1;
const E: u32 = 2;
const HOLD: u32 = 3;
const H: u32 = 10;
const V: u32 = 11;
const DER_H: u32 = 12;
const DER_V: u32 = 13;
const BOUNCES: u32 = 14;

impl FmuModel for Ball {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn build_table() -> VariableTable<Self> {
        type Var = Variable<Ball>;
        VariableTable::new(vec![
            Var::real(G, "g", |m| m.g)
                .set_real(|m, x| m.g = x)
                .fixed()
                .unit("m/s2"),
            Var::real(E, "e", |m| m.e)
                .set_real(|m, x| m.e = x)
                .tunable()
                .range(0.0, 1.0),
            Var::integer(HOLD, "hold", |m| m.hold)
                .set_integer(|m, x| m.hold = x)
                .input()
                .range(0.0, 1.0),
            Var::real(H, "h", |m| m.h)
                .output()
                .depends_on(&[H])
                .unit("m"),
            Var::real(V, "v", |m| m.v).state().unit("m/s"),
            Var::real(DER_H, "der(h)", |m| if m.hold != 0 { 0.0 } else { m.v })
                .local()
                .derivative_of(H)
                .depends_on(&[V, HOLD]),
            Var::real(DER_V, "der(v)", |m| if m.hold != 0 { 0.0 } else { -m.g })
                .local()
                .derivative_of(V)
                .depends_on(&[HOLD]),
            Var::integer(BOUNCES, "bounces", |m| m.bounces).output(),
        ])
        .expect("a consistent table")
    }
    fn table_cache() -> &'static TableCache<Self> {
        static C: TableCache<Ball> = TableCache::new();
        &C
    }
    fn new() -> Self {
        Ball {
            g: 9.81,
            e: 0.5,
            hold: 0,
            h: 1.0,
            v: 0.0,
            bounces: 0,
            time: 0.0,
        }
    }
    fn initialize(&mut self, t0: f64, _log: &mut Log) -> Result<(), ModelError> {
        self.time = t0;
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64, _log: &mut Log) -> Result<StepEnd, ModelError> {
        Err(ModelError::Failed(
            "this test model is for Model Exchange".into(),
        ))
    }

    const MODEL_EXCHANGE: bool = true;
    const EVENT_INDICATORS: usize = 1;
    const PROVIDES_STATE_JACOBIAN: bool = true;

    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(&[self.h, self.v]);
    }
    fn set_continuous_states(&mut self, x: &[f64]) {
        self.h = x[0];
        self.v = x[1];
    }
    fn nominals_of_continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(&[1.0, 5.0]);
    }
    fn evaluate(&mut self, t: f64, _log: &mut Log) -> Result<(), ModelError> {
        if self.h < -1.0 {
            return Err(ModelError::Failed(format!(
                "h = {} m: the ball is under the floor",
                self.h
            )));
        }
        self.time = t;
        Ok(())
    }
    fn derivatives(&self, dx: &mut [f64]) {
        if self.hold != 0 {
            dx.fill(0.0);
        } else {
            dx.copy_from_slice(&[self.v, -self.g]);
        }
    }
    fn event_indicators(&self, z: &mut [f64]) {
        z[0] = self.h;
    }
    fn state_jacobian(&self) -> Option<Vec<f64>> {
        let on = if self.hold != 0 { 0.0 } else { 1.0 };
        Some(vec![0.0, on, 0.0, 0.0])
    }
    fn event_update(&mut self, _t: f64, _log: &mut Log) -> Result<EventUpdate, ModelError> {
        if self.h <= 0.0 && self.v < 0.0 {
            self.h = 0.0;
            self.v *= -self.e;
            self.bounces += 1;
            return Ok(EventUpdate {
                values_of_continuous_states_changed: true,
                ..Default::default()
            });
        }
        Ok(EventUpdate::default())
    }
}

fn ball(interface: Interface) -> Instance<Ball> {
    let md = describe::<Ball>().unwrap();
    Instance::<Ball>::new(
        "ball",
        &md.guid,
        interface == Interface::CoSimulation,
        None,
        false,
        Box::new(|_, _, _| {}),
    )
    .unwrap()
}

/// Into continuous-time mode at t = 0.
fn running() -> Instance<Ball> {
    let mut i = ball(Interface::ModelExchange);
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.state(), FmiState::EventMode);
    let u = i.new_discrete_states().unwrap();
    assert!(!u.new_discrete_states_needed);
    assert_eq!(i.enter_continuous_time_mode(), Status::Ok);
    i
}

#[test]
fn the_description_has_model_exchange_and_its_structure() {
    let md = describe::<Ball>().unwrap();
    let xml = md.to_xml().unwrap();
    assert!(
        xml.contains("<ModelExchange modelIdentifier=\"Ball\""),
        "{xml}"
    );
    assert!(xml.contains("numberOfEventIndicators=\"1\""));
    // der(h) (index 6) is the derivative of h (index 4), der(v) (7) of v (5)
    assert!(xml.contains("derivative=\"4\""));
    assert!(xml.contains("derivative=\"5\""));
    let d = md.model_structure.derivatives.as_ref().unwrap();
    let idx: Vec<u32> = d.unknowns.iter().map(|u| u.index).collect();
    assert_eq!(idx, [6, 7]);
    assert_eq!(d.unknowns[0].dependencies.as_deref(), Some("3 5"));
    // the output h depends on its state in Model Exchange
    let o = md.model_structure.outputs.as_ref().unwrap();
    assert_eq!(o.unknowns[0].dependencies.as_deref(), Some("4"));
    // states and derivatives are initial unknowns
    let iu: Vec<u32> = md
        .model_structure
        .initial_unknowns
        .as_ref()
        .unwrap()
        .unknowns
        .iter()
        .map(|u| u.index)
        .collect();
    assert_eq!(iu, [4, 5, 6, 7, 8]);
    let errs = fmu_src::model_description::rules::check(&md);
    assert!(errs.is_empty(), "{errs:?}");
}

/// A host loop: explicit Euler with step dt, event indicators checked after each step,
/// the crossing located by bisection on the step (states interpolated linearly).
#[test]
fn a_host_integrates_the_bounces_at_the_right_times() {
    let mut i = running();
    let (g, e) = (9.81f64, 0.5f64);
    // closed form: first impact at sqrt(2h/g), then each flight 2·v_k/g with v_k = e^k·v0
    let v0 = (2.0 * g * 1.0).sqrt();
    let mut expected = vec![v0 / g];
    for k in 1..4 {
        let prev = expected[k - 1];
        expected.push(prev + 2.0 * e.powi(k as i32) * v0 / g);
    }
    let mut x = [0.0; 2];
    let mut dx = [0.0; 2];
    let mut z = [0.0; 1];
    let mut t = 0.0;
    let dt = 1e-4;
    let mut events = vec![];
    assert_eq!(i.get_event_indicators(&mut z), Status::Ok);
    let mut z_prev = z[0];
    while t < expected[3] + 0.01 {
        assert_eq!(i.get_continuous_states(&mut x), Status::Ok);
        assert_eq!(i.get_derivatives(&mut dx), Status::Ok);
        // exact over a step: the ball's motion is a parabola, so use it for the states
        let xn = [x[0] + dx[0] * dt + 0.5 * dx[1] * dt * dt, x[1] + dx[1] * dt];
        t += dt;
        assert_eq!(i.set_time(t), Status::Ok);
        assert_eq!(i.set_continuous_states(&xn), Status::Ok);
        assert_eq!(i.get_event_indicators(&mut z), Status::Ok);
        if z_prev > 0.0 && z[0] <= 0.0 {
            // locate: the parabola's root inside the step
            let (h0, v) = (x[0], x[1]);
            let a = 0.5 * dx[1];
            let tau = (-v - (v * v - 4.0 * a * h0).sqrt()) / (2.0 * a);
            let te = t - dt + tau;
            assert_eq!(i.set_time(te), Status::Ok);
            let at = [0.0, v + dx[1] * tau];
            assert_eq!(i.set_continuous_states(&at), Status::Ok);
            assert_eq!(i.enter_event_mode(), Status::Ok);
            let u = i.new_discrete_states().unwrap();
            assert!(u.values_of_continuous_states_changed);
            assert_eq!(i.enter_continuous_time_mode(), Status::Ok);
            events.push(te);
            t = te;
            assert_eq!(i.get_event_indicators(&mut z), Status::Ok);
        } else {
            assert_eq!(i.completed_integrator_step(), Ok((false, false)));
        }
        z_prev = z[0];
    }
    assert_eq!(events.len(), 4, "{events:?}");
    for (got, want) in events.iter().zip(&expected) {
        assert!((got - want).abs() < 1e-9, "{got} vs {want}");
    }
    let mut b = [0];
    assert_eq!(i.get_integer(&[BOUNCES], &mut b), Status::Ok);
    assert_eq!(b[0], 4);
    // the outputs follow the states the host set
    assert_eq!(i.set_continuous_states(&[0.25, -1.0]), Status::Ok);
    let mut h = [0.0];
    assert_eq!(i.get_real(&[H, DER_H], &mut [0.0, 0.0]), Status::Ok);
    assert_eq!(i.get_real(&[H], &mut h), Status::Ok);
    assert_eq!(h[0], 0.25);
    let mut d = [0.0];
    assert_eq!(i.get_real(&[DER_H], &mut d), Status::Ok);
    assert_eq!(d[0], -1.0);
}

#[test]
fn directional_derivatives_come_from_the_state_jacobian() {
    let mut i = running();
    let mut out = [0.0; 2];
    // ∂der/∂x · [1, 2] = [2, 0]
    assert_eq!(
        i.directional_derivative(&[DER_H, DER_V], &[H, V], &[1.0, 2.0], &mut out),
        Status::Ok
    );
    assert_eq!(out, [2.0, 0.0]);
    // the output h by its state, by differences of the model (h = x₀ exactly)
    let mut dh = [0.0];
    assert_eq!(
        i.directional_derivative(&[H], &[H, V], &[3.0, 1.0], &mut dh),
        Status::Ok
    );
    assert!((dh[0] - 3.0).abs() < 1e-9, "{}", dh[0]);
    // a parameter the derivative does not declare is a structural zero
    let mut z = [1.0];
    assert_eq!(
        i.directional_derivative(&[DER_V], &[E], &[1.0], &mut z),
        Status::Ok
    );
    assert_eq!(z[0], 0.0);
    // the instance is untouched by the differences
    let mut x = [0.0; 2];
    assert_eq!(i.get_continuous_states(&mut x), Status::Ok);
    assert_eq!(x, [1.0, 0.0]);
    // a local that is neither an output nor a derivative is refused
    let mut one = [0.0];
    assert_eq!(
        i.directional_derivative(&[BOUNCES + 100], &[H], &[1.0], &mut one),
        Status::Error
    );
    assert_eq!(
        i.directional_derivative(&[H], &[DER_H], &[1.0], &mut one),
        Status::Error,
        "a derivative is no known"
    );
}

#[test]
fn refusals_change_nothing() {
    let mut i = running();
    let mut x = [0.0; 2];
    assert_eq!(i.get_continuous_states(&mut x), Status::Ok);
    // wrong counts
    assert_eq!(i.set_continuous_states(&[1.0]), Status::Error);
    assert_eq!(i.get_derivatives(&mut [0.0; 3]), Status::Error);
    assert_eq!(i.get_event_indicators(&mut [0.0; 2]), Status::Error);
    assert_eq!(i.get_nominals(&mut [0.0; 1]), Status::Error);
    // a NaN state: refused before anything changes
    assert_eq!(i.set_continuous_states(&[f64::NAN, 0.0]), Status::Error);
    assert_eq!(
        i.set_continuous_states(&[0.5, f64::INFINITY]),
        Status::Error
    );
    // a time before the start, or not a number
    assert_eq!(i.set_time(-1.0), Status::Error);
    assert_eq!(i.set_time(f64::NAN), Status::Error);
    // Co-Simulation's functions
    assert_eq!(i.do_step(0.0, 0.1), Status::Error);
    // a discrete input and a parameter in continuous-time mode
    assert_eq!(i.set_integer(&[HOLD], &[1]), Status::Error);
    assert_eq!(i.set_real(&[E], &[0.9]), Status::Error);
    // mode functions out of place
    assert_eq!(i.enter_continuous_time_mode(), Status::Error);
    assert!(i.new_discrete_states().is_err());
    assert_eq!(i.state(), FmiState::ContinuousTimeMode);
    let mut after = [0.0; 2];
    assert_eq!(i.get_continuous_states(&mut after), Status::Ok);
    assert_eq!(x, after);
    // in event mode the tunable restitution and the discrete input may change
    assert_eq!(i.enter_event_mode(), Status::Ok);
    assert_eq!(i.set_real(&[E], &[0.9]), Status::Ok);
    assert_eq!(i.set_integer(&[HOLD], &[1]), Status::Ok);
    assert_eq!(i.set_real(&[G], &[1.0]), Status::Error, "fixed");
    assert_eq!(i.completed_integrator_step(), Err(Status::Error));
    assert_eq!(i.enter_continuous_time_mode(), Status::Ok);
    let mut dx = [1.0; 2];
    assert_eq!(i.get_derivatives(&mut dx), Status::Ok);
    assert_eq!(dx, [0.0, 0.0], "held");
    // the nominals are there before initialisation
    let mut fresh = ball(Interface::ModelExchange);
    let mut n = [0.0; 2];
    assert_eq!(fresh.get_nominals(&mut n), Status::Ok);
    assert_eq!(n, [1.0, 5.0]);
    assert_eq!(fresh.get_derivatives(&mut n), Status::Error);
}

#[test]
fn a_failed_evaluation_is_the_error_state_and_a_snapshot_recovers() {
    let mut i = running();
    let snap = i.snapshot();
    assert_eq!(i.set_continuous_states(&[-5.0, 0.0]), Status::Ok);
    let mut dx = [0.0; 2];
    assert_eq!(i.get_derivatives(&mut dx), Status::Error);
    assert_eq!(i.state(), FmiState::Error);
    i.restore(&snap).unwrap();
    assert_eq!(i.state(), FmiState::ContinuousTimeMode);
    let mut x = [0.0; 2];
    assert_eq!(i.get_continuous_states(&mut x), Status::Ok);
    assert_eq!(x, [1.0, 0.0]);
    assert_eq!(i.get_derivatives(&mut dx), Status::Ok);
    // a Model Exchange snapshot does not go into a Co-Simulation instance, nor back
    let mut cs = ball(Interface::CoSimulation);
    assert!(cs.restore(&snap).is_err());
    assert_eq!(cs.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(cs.enter_initialization_mode(), Status::Ok);
    assert_eq!(cs.exit_initialization_mode(), Status::Ok);
    let cs_snap = cs.snapshot();
    assert!(i.restore(&cs_snap).is_err());
    // and Model Exchange's functions are refused in Co-Simulation
    assert_eq!(cs.set_time(0.5), Status::Error);
    assert_eq!(cs.get_derivatives(&mut dx), Status::Error);
}
