//! A one-joint test rig: actuator + servo driving a link of inertia I through the joint
//! spring (k, d) against a constant gravity torque. Used by the tests and the example
//! to check holding, droop and speed figures of one joint in isolation.
//!
//! ```text
//! τ_s = k(θ − q) + d(ω − q̇),   I·q̈ = τ_s − τ_g,   actuator driven by τ_load = τ_s
//! ```
use crate::actuator::{Actuator, ActuatorInput, ActuatorState, Friction};
use crate::servo::{Servo, ServoState};

#[derive(Debug, Clone)]
pub struct Rig {
    pub actuator: Actuator,
    pub servo: Servo,
    pub stiffness: f64,
    pub damping: f64,
    pub inertia: f64,
    pub gravity_torque: f64,
    pub p_supply: f64,
}

#[derive(Debug, Clone, Copy, Default)]
pub struct RigState {
    pub act: ActuatorState,
    pub servo: ServoState,
    pub q: f64,
    pub qd: f64,
}

/// Where the rig's command comes from: (θ_cmd, ω_cmd) at time t, or a fixed valve command.
pub enum Drive<'a> {
    Position(&'a dyn Fn(f64) -> (f64, f64)),
    OpenLoop(f64),
}

impl Rig {
    /// J2 of the reference robot at pose A: the default J2 actuator at 21 MPa, k2 = 2·10⁶
    /// N·m/rad, joint damping 2000 N·m·s/rad, link inertia 183 kg·m², and `gravity_torque`
    /// (973 N·m at A).
    pub fn reference_j2(servo: crate::servo::ServoParams, gravity_torque: f64) -> Rig {
        let actuator =
            Actuator::new(crate::defaults::joint(2)).expect("the default J2 actuator is valid");
        let p_supply = crate::defaults::SUPPLY_PRESSURE;
        let servo = Servo::new(servo, &actuator, p_supply);
        Rig {
            actuator,
            servo,
            stiffness: 2.0e6,
            damping: 2000.0,
            inertia: 183.0,
            gravity_torque,
            p_supply,
        }
    }

    /// The state at rest holding the gravity torque at motor angle θ (servo at steady state
    /// with zero error, load pressure and spool where the leakage needs them).
    pub fn at_rest(&self, theta: f64) -> RigState {
        let tau = self.gravity_torque;
        let p_l = self.actuator.holding_pressure(tau);
        let mut s = RigState {
            q: theta - tau / self.stiffness,
            ..Default::default()
        };
        s.act = ActuatorState {
            theta,
            ..ActuatorState::with_load(p_l, self.p_supply, self.actuator.params.tank_pressure)
        };
        s
    }

    fn deriv(&self, t: f64, s: &RigState, drive: &Drive) -> (RigState, f64) {
        let tau_s = self.stiffness * (s.act.theta - s.q) + self.damping * (s.act.omega - s.qd);
        let (u, dz) = match drive {
            Drive::Position(f) => {
                let (th, w) = f(t);
                self.servo.command(&s.servo, th, w, &s.act)
            }
            Drive::OpenLoop(u) => (*u, 0.0),
        };
        let d = self.actuator.derivative(
            &s.act,
            &ActuatorInput {
                command: u,
                p_supply: self.p_supply,
                tau_load: tau_s,
                friction: Friction::Regularised,
            },
        );
        let ds = RigState {
            act: ActuatorState {
                spool: d[0],
                p_a: d[1],
                p_b: d[2],
                omega: d[3],
                theta: d[4],
            },
            servo: ServoState { integral: dz },
            q: s.qd,
            qd: (tau_s - self.gravity_torque) / self.inertia,
        };
        (ds, u)
    }

    /// Integrates from t0 for `duration` with classical RK4 at step `h`; calls `probe`
    /// after every step with the time, the state and the valve command.
    pub fn run(
        &self,
        s0: RigState,
        t0: f64,
        duration: f64,
        h: f64,
        drive: &Drive,
        mut probe: impl FnMut(f64, &RigState, f64),
    ) -> RigState {
        let n = (duration / h).round() as usize;
        let mut y = s0.to_array();
        let f = |t: f64, y: &[f64; 8]| {
            let (d, u) = self.deriv(t, &RigState::from_array(y), drive);
            (d.to_array(), u)
        };
        for i in 0..n {
            let t = t0 + i as f64 * h;
            let u;
            (y, u) = rk4_step(&f, t, &y, h);
            probe(t + h, &RigState::from_array(&y), u);
        }
        RigState::from_array(&y)
    }
}

/// One classical Runge–Kutta step of `y' = f(t, y)` from `t` by `h`, with the side value
/// `f` returns at the step's start (the rig's valve command).
fn rk4_step<const N: usize, S>(
    f: &impl Fn(f64, &[f64; N]) -> ([f64; N], S),
    t: f64,
    y: &[f64; N],
    h: f64,
) -> ([f64; N], S) {
    let axpy = |b: &[f64; N], k: f64| -> [f64; N] { std::array::from_fn(|i| y[i] + k * b[i]) };
    let (k1, side) = f(t, y);
    let (k2, _) = f(t + h / 2.0, &axpy(&k1, h / 2.0));
    let (k3, _) = f(t + h / 2.0, &axpy(&k2, h / 2.0));
    let (k4, _) = f(t + h, &axpy(&k3, h));
    let y1 = std::array::from_fn(|j| y[j] + h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]));
    (y1, side)
}

impl RigState {
    fn to_array(self) -> [f64; 8] {
        [
            self.act.spool,
            self.act.p_a,
            self.act.p_b,
            self.act.omega,
            self.act.theta,
            self.servo.integral,
            self.q,
            self.qd,
        ]
    }
    fn from_array(y: &[f64; 8]) -> RigState {
        RigState {
            act: ActuatorState {
                spool: y[0],
                p_a: y[1],
                p_b: y[2],
                omega: y[3],
                theta: y[4],
            },
            servo: ServoState { integral: y[5] },
            q: y[6],
            qd: y[7],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::defaults::{self, SUPPLY_PRESSURE};
    use crate::servo::ServoParams;

    /// Inside RK4's stability limit for the stiffest term, the reducer's regularised mesh
    /// friction (≈ 7·10⁴ s⁻¹ at J2 holding 4000 N·m).
    const RK4_STEP: f64 = 2e-5;

    fn j2_rig(servo: ServoParams, gravity_torque: f64) -> Rig {
        Rig::reference_j2(servo, gravity_torque)
    }

    fn settle(rig: &Rig, theta: f64, seconds: f64) -> (RigState, f64) {
        let target = move |_t: f64| (theta, 0.0);
        let mut worst_late: f64 = 0.0;
        let s0 = rig.at_rest(theta - 1e-3);
        let s = rig.run(
            s0,
            0.0,
            seconds,
            RK4_STEP,
            &Drive::Position(&target),
            |t, s, _| {
                if t > seconds - 1.0 {
                    worst_late = worst_late.max((theta - s.act.theta).abs());
                }
            },
        );
        (s, worst_late)
    }

    #[test]
    fn holding_4000_nm_settles_near_7_9_mpa_inside_supply() {
        let rig = j2_rig(ServoParams::default(), 4000.0);
        let (s, _) = settle(&rig, 0.6, 6.0);
        let p_l = s.act.p_load();
        assert!((p_l / 1e6 - 7.86).abs() < 0.05, "{} MPa", p_l / 1e6);
        assert!(p_l < SUPPLY_PRESSURE - defaults::TANK_PRESSURE);
        // the matched valve keeps the chambers about the mean of supply and tank
        let mean = 0.5 * (SUPPLY_PRESSURE + defaults::TANK_PRESSURE);
        assert!((0.5 * (s.act.p_a + s.act.p_b) / mean - 1.0).abs() < 1e-3);
    }

    #[test]
    fn j2_reaches_10_degrees_per_second_under_1000_nm() {
        let rig = j2_rig(ServoParams::default(), 1000.0);
        let s0 = rig.at_rest(0.6);
        let mut top: f64 = 0.0;
        rig.run(s0, 0.0, 1.0, RK4_STEP, &Drive::OpenLoop(1.0), |_, s, _| {
            top = top.max(s.act.omega)
        });
        assert!(top.to_degrees() >= 10.0, "{} deg/s", top.to_degrees());
    }

    #[test]
    fn p_only_servo_droops_and_pi_removes_it() {
        let tau = 973.0;
        let p_only = ServoParams {
            integral_time: 0.0,
            deadband_compensation: false,
            ..ServoParams::default()
        };
        let rig = j2_rig(p_only, tau);
        let (s, _) = settle(&rig, 0.6, 8.0);
        let droop = 0.6 - s.act.theta;
        // the valve must stay open by the leakage flow plus the deadband: e = u/kp
        let a = &rig.actuator;
        let p_l = a.holding_pressure(tau);
        let q_leak = a.params.leakage * p_l;
        let x = q_leak
            / a.load_flow(
                &ActuatorState {
                    spool: 1.0,
                    ..ActuatorState::with_load(p_l, SUPPLY_PRESSURE, a.params.tank_pressure)
                },
                SUPPLY_PRESSURE,
            );
        let u = a.params.deadband + x * (1.0 - a.params.deadband);
        let want = u / rig.servo.kp;
        assert!(
            (droop / want - 1.0).abs() < 0.02,
            "droop {droop:e} rad vs {want:e}"
        );
        // at the 2.7 m arm: leakage alone ≈ 0.8 mm, with the deadband ≈ 3.6 mm
        assert!(droop * 2.7 > 2e-3, "{} mm", droop * 2.7e3);

        let rig = j2_rig(ServoParams::default(), tau);
        let (_, worst) = settle(&rig, 0.6, 8.0);
        assert!(worst <= 1e-6, "PI steady-state error {worst:e} rad");
    }

    /// The rig's equations as the module states them, at a moving state.
    #[test]
    fn the_rig_is_its_documented_equations() {
        let rig = j2_rig(ServoParams::default(), 973.0);
        let s = RigState {
            act: ActuatorState {
                spool: 0.1,
                p_a: 12e6,
                p_b: 7e6,
                omega: 0.03,
                theta: 0.6,
            },
            servo: ServoState { integral: 1e-4 },
            q: 0.6 - 6e-4,
            qd: 0.02,
        };
        let drive = |t: f64| (0.6 + 0.01 * t, 0.01);
        let (d, u) = rig.deriv(0.5, &s, &Drive::Position(&drive));
        let tau_s = 2.0e6 * (0.6 - s.q) + 2000.0 * (0.03 - 0.02);
        assert!(
            (d.qd - (tau_s - 973.0) / 183.0).abs() < 1e-9 * d.qd.abs(),
            "{}",
            d.qd
        );
        assert_eq!(d.q, 0.02);
        let (u_want, dz) = rig.servo.command(&s.servo, 0.605, 0.01, &s.act);
        assert_eq!((u, d.servo.integral), (u_want, dz));
        let da = rig.actuator.derivative(
            &s.act,
            &ActuatorInput {
                command: u_want,
                p_supply: SUPPLY_PRESSURE,
                tau_load: tau_s,
                friction: Friction::Regularised,
            },
        );
        let got = [d.act.spool, d.act.p_a, d.act.p_b, d.act.omega, d.act.theta];
        for k in 0..5 {
            assert!(
                (got[k] - da[k]).abs() <= 1e-9 * da[k].abs().max(1e-9),
                "{k}"
            );
        }
        // open loop: the command is the drive's, the integrator holds
        let (d, u) = rig.deriv(0.0, &s, &Drive::OpenLoop(0.4));
        assert_eq!((u, d.servo.integral), (0.4, 0.0));
    }

    /// `at_rest` is a rest: the spring carries the gravity torque and the pressure the
    /// spring, nothing accelerates.
    #[test]
    fn at_rest_is_at_rest() {
        let rig = j2_rig(ServoParams::default(), 973.0);
        let s = rig.at_rest(0.6);
        assert_eq!(s.act.theta, 0.6);
        assert!((rig.stiffness * (s.act.theta - s.q) - 973.0).abs() < 1e-9);
        let (d, _) = rig.deriv(0.0, &s, &Drive::OpenLoop(0.0));
        assert!(d.qd.abs() < 1e-9, "{}", d.qd);
        // the motor sees the spring's torque through the reducer and its efficiency
        assert!(
            (d.act.omega).abs() * rig.actuator.params.motor_inertia < 1e-3,
            "{}",
            d.act.omega
        );
    }

    /// `rk4_step` is classical RK4: on a forced oscillator y₀' = y₁, y₁' = −y₀ + cos 2t
    /// (solution A cos t + B sin t − cos(2t)/3), the error of one step against the closed
    /// form falls as h⁵ (a wrong weight, stage time or increment leaves a lower order).
    #[test]
    fn rk4_step_is_fifth_order_locally() {
        let f = |t: f64, y: &[f64; 2]| ([y[1], -y[0] + (2.0 * t).cos()], t);
        let (a, b, t0) = (0.7, -0.2, 0.3);
        let exact = |t: f64| {
            [
                a * t.cos() + b * t.sin() - (2.0 * t).cos() / 3.0,
                -a * t.sin() + b * t.cos() + 2.0 * (2.0 * t).sin() / 3.0,
            ]
        };
        let err = |h: f64| {
            let (y, side) = rk4_step(&f, t0, &exact(t0), h);
            assert_eq!(side, t0, "the side value is the step start's");
            let e = exact(t0 + h);
            (y[0] - e[0]).abs().max((y[1] - e[1]).abs())
        };
        let ratio = err(0.1) / err(0.05);
        assert!((26.0..38.0).contains(&ratio), "local error ratio {ratio}");
    }

    /// `run` steps from t0 at h, calls the probe at every step's end, and ends at the
    /// RK4 solution of the rig.
    #[test]
    fn run_steps_from_its_start_and_probes_every_step() {
        let rig = j2_rig(ServoParams::default(), 973.0);
        let drive = |t: f64| (0.6 + 0.05 * (3.0 * t).sin(), 0.15 * (3.0 * t).cos());
        let s0 = rig.at_rest(0.6);
        let mut times = Vec::new();
        let end = rig.run(s0, 0.1, 1e-4, 2e-5, &Drive::Position(&drive), |t, _, _| {
            times.push(t)
        });
        let want: Vec<f64> = (1..=5).map(|i| 0.1 + i as f64 * 2e-5).collect();
        assert_eq!(times.len(), 5);
        for (t, w) in times.iter().zip(&want) {
            assert!((t - w).abs() < 1e-15, "{t} vs {w}");
        }
        // by hand: five rk4_steps of the same right-hand side
        let f = |t: f64, y: &[f64; 8]| {
            let (d, u) = rig.deriv(t, &RigState::from_array(y), &Drive::Position(&drive));
            (d.to_array(), u)
        };
        let mut y = s0.to_array();
        for i in 0..5 {
            y = rk4_step(&f, 0.1 + i as f64 * 2e-5, &y, 2e-5).0;
        }
        assert_eq!(end.to_array(), y);
    }
}
