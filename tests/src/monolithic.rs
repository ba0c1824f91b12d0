//! The robot pushing its drill into the clog, integrated as **one system**: the monolithic
//! reference that co-simulations of LeachateRobot.fmu and ClogContact.fmu are judged by.
//!
//! State: the robot plant's 40 states y. The clog force is a function of the state, not an
//! input held over a step: at every stage F = clog(tcp.x(y), tcp_velocity.x(y)), and the robot
//! (compensation 3) feeds the same F forward in its command, as it does with the `F_tool.x` it
//! is given in a co-simulation. The breakthrough is an event: the step in which |F| reaches
//! the breakthrough force is cut at the crossing (bisection on the RK4 step to machine
//! precision) and the clog breaks there, so the force never exceeds it.
//!
//! Integration: classical RK4 at a fixed step, sharing no code with the production
//! integrator (only the two models' right-hand side, command, outputs and contact law).
//! The set-up is the coupling study's (`leachate-studies clog`): compensation 3, the clog
//! face at x = 2.70 m.
use clog_contact::ClogContact;
use fmu_src::FmuModel;
use leachate_robot::plant::{Command, Inputs, Plant, Y};
use leachate_robot::{LeachateRobot, Simulator};

/// The coupling study's clog face (m): 44 mm past B, reached at about 9 s.
pub const X_CLOG: f64 = 2.70;

/// What the monolithic run found.
#[derive(Debug, Clone)]
pub struct Monolithic {
    /// First contact: the tip reaches the clog face (s; linear between steps).
    pub contact_time: f64,
    /// The instant |F| reaches the breakthrough force (s).
    pub breakthrough_time: f64,
    /// The largest |F| of the run (N).
    pub peak_force: f64,
    /// The tip's velocity along X at breakthrough (m/s).
    pub breakthrough_velocity: f64,
    /// (t, tcp.x, tcp_velocity.x, F_contact.x) every `record` seconds, and at the event.
    pub history: Vec<[f64; 4]>,
    /// RK4 steps taken.
    pub steps: u64,
}

struct System {
    plant: std::sync::Arc<Plant>,
    held: manipulator::Vec5,
    inputs: Inputs,
    k: manipulator::Vec5,
    clog: ClogContact,
}

impl System {
    /// tcp.x, tcp_velocity.x and the contact force at (t, y).
    fn contact(&self, y: &Y, broken: bool) -> (f64, f64, f64) {
        let o = self.plant.outputs(y, &Command::default(), &self.inputs);
        let mut c = self.clog.clone();
        c.x = o.tcp.x;
        c.v = o.tcp_velocity.x;
        c.broken = broken;
        (o.tcp.x, o.tcp_velocity.x, c.contact_force())
    }

    fn rhs(&self, t: f64, y: &Y, broken: bool) -> Y {
        let (_, _, f) = self.contact(y, broken);
        let mut inp = self.inputs;
        inp.force.x = f;
        let cmd = self.plant.command(t, &self.held, &inp).expect("command");
        self.plant
            .rhs(y, &cmd, &inp, &self.k, &leachate_robot::plant::REGULARISED)
    }

    fn rk4(&self, t: f64, y: &Y, h: f64, broken: bool) -> Y {
        let k1 = self.rhs(t, y, broken);
        let k2 = self.rhs(t + 0.5 * h, &(y + k1 * (0.5 * h)), broken);
        let k3 = self.rhs(t + 0.5 * h, &(y + k2 * (0.5 * h)), broken);
        let k4 = self.rhs(t + h, &(y + k3 * h), broken);
        y + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0)
    }
}

/// The coupled set-up: the robot's start values and the clog's.
pub fn models() -> (LeachateRobot, ClogContact) {
    let mut robot = LeachateRobot::new();
    robot.config.compensation = 3;
    let mut clog = ClogContact::new();
    clog.x_clog = X_CLOG;
    (robot, clog)
}

/// Integrates from 0 to `stop` by RK4 at step `h`, recording every `record` seconds.
pub fn run(stop: f64, h: f64, record: f64) -> Monolithic {
    let (robot, clog) = models();
    let sim = Simulator::new(&robot.config, &robot.inputs, 0.0).expect("initialisation");
    let sys = System {
        k: sim.plant.stiffness(robot.inputs.temperature),
        plant: sim.plant.clone(),
        held: sim.held,
        inputs: robot.inputs,
        clog,
    };
    let f_b = sys.clog.breakthrough_force;
    let mut y = sim.y;
    let mut t = 0.0;
    let mut broken = false;
    let (mut contact_time, mut breakthrough_time) = (f64::NAN, f64::NAN);
    let (mut peak, mut v_b) = (0.0f64, f64::NAN);
    let every = (record / h).round().max(1.0) as u64;
    let (x0, v0, f0) = sys.contact(&y, false);
    let mut history = vec![[0.0, x0, v0, f0]];
    let mut prev_x = x0;
    let mut steps = 0u64;
    let mut k = 0u64;
    while t < stop - 1e-12 {
        let hs = h.min(stop - t);
        let mut y1 = sys.rk4(t, &y, hs, broken);
        let mut t1 = t + hs;
        let (mut x1, mut v1, mut f1) = sys.contact(&y1, broken);
        if !broken && f1.abs() >= f_b {
            // the crossing inside this step: bisection on the step length
            let (mut lo, mut hi) = (0.0, hs);
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                let ym = sys.rk4(t, &y, mid, false);
                if sys.contact(&ym, false).2.abs() >= f_b {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            y1 = sys.rk4(t, &y, hi, false);
            t1 = t + hi;
            (x1, v1, f1) = sys.contact(&y1, false);
            breakthrough_time = t1;
            v_b = v1;
            peak = peak.max(f1.abs());
            history.push([t1, x1, v1, f1]);
            broken = true;
            // the rest of the step with the clog broken: back on the grid
            if hs - hi > 0.0 {
                y1 = sys.rk4(t1, &y1, hs - hi, true);
                t1 = t + hs;
            }
            (x1, v1, f1) = sys.contact(&y1, true);
        }
        if contact_time.is_nan() && x1 > X_CLOG {
            contact_time = t + hs * (X_CLOG - prev_x) / (x1 - prev_x);
        }
        assert!(y1.iter().all(|v| v.is_finite()), "RK4 diverged at t = {t}");
        peak = peak.max(f1.abs());
        prev_x = x1;
        y = y1;
        t = t1;
        steps += 1;
        k += 1;
        if k.is_multiple_of(every) {
            history.push([t, x1, v1, f1]);
        }
    }
    Monolithic {
        contact_time,
        breakthrough_time,
        peak_force: peak,
        breakthrough_velocity: v_b,
        history,
        steps,
    }
}
