//! The plant's discrete state: the motors' and the joint bearings' dry-friction modes and the
//! encoders' counts, their switching functions and the rule for the next modes at an event.
use super::{act, slot, ArmTerms, Command, Inputs, Plant, Y};
use hydraulics::actuator::{friction_torque, stribeck_level};
use hydraulics::{ActuatorInput, Friction};
use manipulator::{Mat5, Vec5};
use serde::{Deserialize, Serialize};

/// The plant's discrete state, changed only at the located zeros of its switching functions
/// ([`Plant::switching`]): each motor's and each joint bearing's dry-friction mode and the
/// count each servo's encoder reads. Untracked (`tracked = false`, [`REGULARISED`]): the motors on the regularised
/// friction law and the encoders read at every evaluation, for integrations that cannot
/// locate events (a fixed-step reference).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Modes {
    pub tracked: bool,
    /// Each motor's dry-friction mode ([`Friction::Regularised`] for a motor without).
    pub friction: [Friction; 5],
    /// The count each encoder reads: the servo sees count × `encoder_resolution` (0 for an
    /// ideal encoder, read continuously).
    pub counts: [i64; 5],
    /// Each joint bearing's dry-friction mode ([`Friction::Regularised`] for a bearing
    /// without): a stuck bearing holds its link still (q̇ = 0, q̈ = 0).
    #[serde(default = "no_bearing_modes")]
    pub bearing: [Friction; 5],
    /// The valve command each sampled servo holds since its last sample (0 for a continuous
    /// servo).
    #[serde(default)]
    pub held: [f64; 5],
    /// The index k of each sampled servo's last sample, at k·`sample_period` (its next is
    /// k + 1: counted, so that a sample at a communication point is taken once, whatever the
    /// rounding of the two times).
    #[serde(default)]
    pub sampled_at: [i64; 5],
}

fn no_bearing_modes() -> [Friction; 5] {
    [Friction::Regularised; 5]
}

/// Switching functions: one per motor's friction, one per encoder, one per joint bearing.
pub const SWITCHES: usize = 15;

/// Offset of the bearings' switching functions.
const BEARINGS: usize = 10;

/// Nothing tracked: the regularised friction and the encoders read at every evaluation.
pub const REGULARISED: Modes = Modes {
    tracked: false,
    friction: [Friction::Regularised; 5],
    counts: [0; 5],
    bearing: [Friction::Regularised; 5],
    held: [0.0; 5],
    sampled_at: [0; 5],
};

/// [`REGULARISED`], for serde defaults.
pub fn regularised() -> Modes {
    REGULARISED
}

/// The encoder count an angle `theta` at an edge of count `n` (step `r`) crosses into: up at
/// or past (n + ½)·r, down at or past (n − ½)·r (at least one count, more if it crossed
/// several), else `n`.
pub fn next_count(theta: f64, n: i64, r: f64) -> i64 {
    let c = n as f64;
    if theta >= (c + 0.5) * r {
        ((theta / r + 0.5).floor() as i64).max(n + 1)
    } else if theta <= (c - 0.5) * r {
        ((theta / r - 0.5).ceil() as i64).min(n - 1)
    } else {
        n
    }
}

impl Plant {
    /// Whether joint j's motor friction is a tracked mode (hydraulics, dry friction).
    fn friction_tracked(&self, j: usize) -> bool {
        self.hydraulics && self.actuators[j].has_dry_friction()
    }

    /// Whether anything switches: a motor or bearing with dry friction, an encoder read in
    /// counts, a sampled servo (the paper preset has none, and its steps look for no event).
    pub fn has_modes(&self) -> bool {
        (0..5).any(|j| {
            self.friction_tracked(j)
                || self.bearing_tracked(j)
                || self.encoder_tracked(j)
                || self.sampled(j)
        })
    }

    /// Whether joint j's bearing friction is a tracked mode (a Coulomb or breakaway level).
    fn bearing_tracked(&self, j: usize) -> bool {
        let (fc, fs) = self.bearing[j];
        fc > 0.0 || fs > 0.0
    }

    /// Joint j's bearing friction at link rate q̇ (the torque opposing it, N·m) and its slope
    /// in q̇, under `modes`: sliding, the Stribeck level against the mode's direction; stuck,
    /// none (the bearing holds what the link needs, [`Plant::link_accelerations`]); untracked,
    /// the regularised law, with the Stribeck and regularisation velocities of the joint's
    /// actuator.
    pub fn bearing_in(&self, j: usize, qd: f64, modes: &Modes) -> (f64, f64) {
        let (fc, fs) = self.bearing[j];
        let a = &self.actuators[j].params;
        match (modes.tracked, modes.bearing[j]) {
            (true, Friction::Stick) => (0.0, 0.0),
            (true, m @ (Friction::Forward | Friction::Backward)) => {
                let (level, slope) = stribeck_level(qd, fc, fs, a.stribeck_velocity);
                (m.direction() * level, m.direction() * slope)
            }
            _ => friction_torque(qd, fc, fs, a.stribeck_velocity, a.stick_velocity),
        }
    }

    /// The stuck bearings of `modes`.
    fn stuck(modes: &Modes) -> [bool; 5] {
        std::array::from_fn(|j| modes.tracked && modes.bearing[j] == Friction::Stick)
    }

    /// The links' accelerations from the joint torques `rhs` (everything but the stuck
    /// bearings' friction), with every stuck bearing's link held (q̈_j = 0), and the torque
    /// each stuck bearing holds, rhs_j − (M·q̈)_j (0 for the others).
    pub fn link_accelerations(&self, arm: &ArmTerms, rhs: &Vec5, modes: &Modes) -> (Vec5, Vec5) {
        let stuck = Self::stuck(modes);
        if !stuck.iter().any(|s| *s) {
            let qdd = arm
                .chol
                .as_ref()
                .map(|c| c.solve(rhs))
                .unwrap_or_else(|| Vec5::repeat(f64::NAN));
            return (qdd, Vec5::zeros());
        }
        let qdd = held_inverse(&arm.mm, &stuck)
            .map(|m| m * rhs)
            .unwrap_or_else(|| Vec5::repeat(f64::NAN));
        let m_qdd = arm.mm * qdd;
        let held = Vec5::from_fn(|j, _| if stuck[j] { rhs[j] - m_qdd[j] } else { 0.0 });
        (qdd, held)
    }

    /// M⁻¹ with the stuck bearings' links held: the inverse of M's free block, zero in the
    /// rows and columns of the held links (their accelerations are 0 whatever the torque).
    pub fn held_mass_inverse(&self, mm: &Mat5, modes: &Modes) -> Option<Mat5> {
        held_inverse(mm, &Self::stuck(modes))
    }

    /// The torques on the links in state `y` and the bearing friction under `modes`: (the
    /// joint torques but the stuck bearings', the bearings' (torque, slope)).
    fn link_torques(
        &self,
        arm: &ArmTerms,
        y: &Y,
        cmd: &Command,
        k_spring: &Vec5,
        modes: &Modes,
    ) -> Vec5 {
        let tau = self.spring_torques(y, cmd, k_spring);
        let stops = self.stops(&arm.q, &arm.qd);
        tau + arm.load
            + Vec5::from_fn(|j, _| stops[j].torque - self.bearing_in(j, arm.qd[j], modes).0)
    }

    /// Whether joint j's encoder count is tracked (hydraulics, a finite resolution, a
    /// continuous servo: a sampled one reads its encoder at its samples only).
    fn encoder_tracked(&self, j: usize) -> bool {
        self.hydraulics && self.servos[j].params.encoder_resolution > 0.0 && !self.sampled(j)
    }

    /// Whether joint j's servo is sampled (hydraulics, a positive sample period).
    pub fn sampled(&self, j: usize) -> bool {
        self.hydraulics && self.servos[j].params.sample_period > 0.0
    }

    /// The next sample of the sampled servos under `modes`: its instant and which servos
    /// sample then (each at (k + 1)·period after its last, k).
    pub fn next_sample(&self, modes: &Modes) -> Option<(f64, [bool; 5])> {
        let at: [f64; 5] = std::array::from_fn(|j| {
            if self.sampled(j) {
                (modes.sampled_at[j] + 1) as f64 * self.servos[j].params.sample_period
            } else {
                f64::INFINITY
            }
        });
        let first = at.iter().copied().fold(f64::INFINITY, f64::min);
        first.is_finite().then(|| {
            (
                first,
                std::array::from_fn(|j| at[j] <= first * (1.0 + 1e-12)),
            )
        })
    }

    /// The index of the last sample at or before `t` of each sampled servo (at start).
    pub fn samples_before(&self, t: f64) -> [i64; 5] {
        std::array::from_fn(|j| {
            if self.sampled(j) {
                let ts = self.servos[j].params.sample_period;
                (t / ts + 1e-9).floor() as i64
            } else {
                0
            }
        })
    }

    /// The samples of the servos `which` at time t in state `y`: each holds the command its
    /// law gives for the encoder read now and advances its integral in `y` by period × error.
    pub fn sample(&self, y: &mut Y, cmd: &Command, modes: &mut Modes, which: &[bool; 5]) {
        for j in 0..5 {
            if !which[j] {
                continue;
            }
            let s = Self::actuator_state(y, j);
            let zi = act(j) + slot::INTEGRAL;
            let z = hydraulics::ServoState { integral: y[zi] };
            let (u, z1) = self.servos[j].sample(&z, cmd.theta_cmd[j], cmd.omega_cmd[j], &s);
            modes.held[j] = u;
            modes.sampled_at[j] += 1;
            y[zi] = z1;
        }
    }

    /// The modes of state `y`, tracked: each motor's by Karnopp's rule
    /// ([`Actuator::next_friction`], under the joint springs' torques), each encoder's
    /// count the nearest to its angle, each bearing's by the same rule: sliding the way its
    /// link turns; at rest stuck while the torque it must hold (with every bearing at rest
    /// held) is within its breakaway level, else sliding the way that torque pushes.
    pub fn modes_at(&self, y: &Y, cmd: &Command, k_spring: &Vec5, inp: &Inputs) -> Modes {
        let tau = self.spring_torques(y, cmd, k_spring);
        let mut m = Modes {
            tracked: true,
            ..REGULARISED
        };
        for j in 0..5 {
            if self.bearing_tracked(j) {
                m.bearing[j] = match y[5 + j] {
                    v if v > 0.0 => Friction::Forward,
                    v if v < 0.0 => Friction::Backward,
                    _ => Friction::Stick,
                };
            }
        }
        if m.bearing.contains(&Friction::Stick) {
            let arm = self.arm_terms(y, inp);
            let rhs = self.link_torques(&arm, y, cmd, k_spring, &m);
            let (_, held) = self.link_accelerations(&arm, &rhs, &m);
            for j in 0..5 {
                if m.bearing[j] == Friction::Stick && held[j].abs() > self.bearing[j].1 {
                    m.bearing[j] = if held[j] > 0.0 {
                        Friction::Forward
                    } else {
                        Friction::Backward
                    };
                }
            }
        }
        for j in 0..5 {
            if self.friction_tracked(j) {
                m.friction[j] =
                    self.actuators[j].next_friction(&Self::actuator_state(y, j), tau[j]);
            }
            if self.encoder_tracked(j) {
                let r = self.servos[j].params.encoder_resolution;
                m.counts[j] = (y[act(j) + slot::THETA] / r).round() as i64;
            }
            if self.sampled(j) {
                // what a sample now would hold
                let z = hydraulics::ServoState {
                    integral: y[act(j) + slot::INTEGRAL],
                };
                let s = Self::actuator_state(y, j);
                m.held[j] = self.servos[j]
                    .command(&z, cmd.theta_cmd[j], cmd.omega_cmd[j], &s)
                    .0;
            }
        }
        m
    }

    /// The modes after an event in state `y` with switching functions `g`: each mode whose
    /// function is not positive changes, the others stay. A stuck motor breaks loose the way
    /// its drive pushes; a sliding one (stopped: its speed is 0 in `y`) takes Karnopp's rule;
    /// an encoder's count moves by one step, or more if the angle crossed several.
    pub fn next_modes(
        &self,
        y: &Y,
        cmd: &Command,
        k_spring: &Vec5,
        inp: &Inputs,
        modes: &Modes,
        g: &[f64; SWITCHES],
    ) -> Modes {
        let at = self.modes_at(y, cmd, k_spring, inp);
        let tau = self.spring_torques(y, cmd, k_spring);
        let mut m = *modes;
        for j in 0..5 {
            if g[j] <= 0.0 {
                m.friction[j] = match modes.friction[j] {
                    Friction::Stick => {
                        let drive =
                            self.actuators[j].drive_at_rest(&Self::actuator_state(y, j), tau[j]);
                        if drive >= 0.0 {
                            Friction::Forward
                        } else {
                            Friction::Backward
                        }
                    }
                    _ => at.friction[j],
                };
            }
            if g[5 + j] <= 0.0 {
                let r = self.servos[j].params.encoder_resolution;
                m.counts[j] = next_count(y[act(j) + slot::THETA], m.counts[j], r);
            }
            if g[BEARINGS + j] <= 0.0 && modes.bearing[j] != Friction::Stick {
                m.bearing[j] = at.bearing[j];
            }
        }
        // stuck bearings at their breakaway break loose one at a time, the one furthest past
        // it first, each then sliding with its breakaway level against its motion: the links
        // are coupled through M, so one that slides changes what the others must hold (two
        // joints breaking loose at once at the torques they held together would be the
        // wrong answer where one's release unloads the other). At least the one whose event
        // this is changes.
        let candidates: Vec<usize> = (0..5)
            .filter(|&j| g[BEARINGS + j] <= 0.0 && modes.bearing[j] == Friction::Stick)
            .collect();
        if !candidates.is_empty() {
            let arm = self.arm_terms(y, inp);
            let mut first = true;
            loop {
                let rhs = self.link_torques(&arm, y, cmd, k_spring, &m);
                let (_, held) = self.link_accelerations(&arm, &rhs, &m);
                let worst = candidates
                    .iter()
                    .filter(|&&j| m.bearing[j] == Friction::Stick)
                    .map(|&j| (j, held[j].abs() - self.bearing[j].1))
                    .max_by(|a, b| a.1.total_cmp(&b.1));
                match worst {
                    Some((j, excess)) if excess >= 0.0 || first => {
                        m.bearing[j] = if held[j] >= 0.0 {
                            Friction::Forward
                        } else {
                            Friction::Backward
                        };
                        first = false;
                    }
                    _ => break,
                }
            }
        }
        m
    }

    /// The switching functions of `modes` in state `y`, each positive while its mode holds:
    /// the motors' friction ([`Actuator::switching`]), then the encoders' distance to the
    /// nearer edge of the count they read, min(θ − (n − ½)r, (n + ½)r − θ), then the
    /// bearings' (sliding: q̇ in the mode's direction; stuck: the breakaway level less the
    /// torque held). An untracked mode's is 1.
    pub fn switching(
        &self,
        y: &Y,
        cmd: &Command,
        k_spring: &Vec5,
        inp: &Inputs,
        modes: &Modes,
    ) -> [f64; SWITCHES] {
        let mut g = [1.0; SWITCHES];
        if !modes.tracked {
            return g;
        }
        if modes.bearing.iter().any(|b| *b != Friction::Regularised) {
            let held = if modes.bearing.contains(&Friction::Stick) {
                let arm = self.arm_terms(y, inp);
                let rhs = self.link_torques(&arm, y, cmd, k_spring, modes);
                self.link_accelerations(&arm, &rhs, modes).1
            } else {
                Vec5::zeros()
            };
            for j in 0..5 {
                g[BEARINGS + j] = match modes.bearing[j] {
                    Friction::Regularised => 1.0,
                    Friction::Stick => self.bearing[j].1 - held[j].abs(),
                    m => m.direction() * y[5 + j],
                };
            }
        }
        let tau = self.spring_torques(y, cmd, k_spring);
        for j in 0..5 {
            let s = Self::actuator_state(y, j);
            if self.friction_tracked(j) {
                g[j] = self.actuators[j].switching(
                    &s,
                    &ActuatorInput {
                        command: 0.0,
                        p_supply: 0.0,
                        tau_load: tau[j],
                        friction: modes.friction[j],
                    },
                );
            }
            if self.encoder_tracked(j) {
                let r = self.servos[j].params.encoder_resolution;
                let c = modes.counts[j] as f64;
                g[5 + j] = (s.theta - (c - 0.5) * r).min((c + 0.5) * r - s.theta);
            }
        }
        g
    }

    /// What joint j's servo reads: the tracked count's angle, else the encoder now.
    pub(super) fn reading(&self, j: usize, theta: f64, modes: &Modes) -> f64 {
        if modes.tracked && self.encoder_tracked(j) {
            modes.counts[j] as f64 * self.servos[j].params.encoder_resolution
        } else {
            self.servos[j].measure(theta)
        }
    }

    /// The friction law joint j's motor follows under `modes`.
    pub(super) fn friction_of(&self, j: usize, modes: &Modes) -> Friction {
        if modes.tracked {
            modes.friction[j]
        } else {
            Friction::Regularised
        }
    }

    pub(super) fn spring_torques(&self, y: &Y, cmd: &Command, k_spring: &Vec5) -> Vec5 {
        let q = Vec5::from_fn(|i, _| y[i]);
        let qd = Vec5::from_fn(|i, _| y[5 + i]);
        let (theta, omega) = self.motor_side(y, cmd);
        let springs = self.springs(&q, &qd, &theta, &omega, k_spring);
        Vec5::from_fn(|j, _| springs[j].torque)
    }
}

/// The inverse of `mm`'s block of the links not `held`, zero in the held rows and columns
/// (`None` if that block is not invertible).
fn held_inverse(mm: &Mat5, held: &[bool; 5]) -> Option<Mat5> {
    let mut m = *mm;
    for j in 0..5 {
        if held[j] {
            for i in 0..5 {
                m[(i, j)] = 0.0;
                m[(j, i)] = 0.0;
            }
            m[(j, j)] = 1.0;
        }
    }
    let mut inv = m.cholesky()?.inverse();
    for j in 0..5 {
        if held[j] {
            inv[(j, j)] = 0.0;
        }
    }
    Some(inv)
}
