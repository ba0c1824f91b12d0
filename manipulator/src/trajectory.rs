//! The paper's trajectory: the straight line B → C with the drill along +X, with
//! smooth (raised-cosine) velocity ramps at both ends, and the Scenario A ripple.
//!
//! With duration T, ramp time T_r and length L, the cruise speed is L/(T − T_r), so the
//! line is covered in exactly T (5.13 mm/s for the paper's 200 mm in 40 s with 1 s
//! ramps; the paper's 5 mm/s has no ramps).
use crate::Vec3;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The paper's straight line B → C with raised-cosine velocity ramps, and Scenario A's
/// velocity ripple. As an FMU parameter block (value references absolute when the block's
/// base is 0):
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, fmu_params::Parameters)]
pub struct PaperLine {
    /// Scenario A: velocity ripple amplitude A added to the ripple joint, ω + A·sin(2πft)
    #[fmu(
        vr = 8,
        tunable,
        unit = "rad/s",
        display = "deg/s",
        min = 0.0,
        max = 1.0
    )]
    pub ripple_amplitude: f64,
    /// Scenario A: ripple frequency f
    #[fmu(vr = 9, tunable, unit = "Hz", min = 0.0, max = 100.0)]
    pub ripple_frequency: f64,
    /// The joint that carries the ripple
    #[fmu(vr = 10, min = 1, max = 5)]
    pub ripple_joint: usize,
    /// Raised-cosine velocity ramp at each end of the line (the line still takes traj.duration)
    #[fmu(vr = 11, name = "ramp_time", unit = "s", min = 0.0, max = 20.0)]
    pub ramp: f64,
    /// Time to travel B→C
    #[fmu(vr = 12, unit = "s", min = 0.1)]
    pub duration: f64,
    /// Start B of the line
    #[fmu(vr = 13, name = "start.{xyz}", unit = "m", display = "mm")]
    pub start: Vec3,
    /// End C of the line
    #[fmu(vr = 16, name = "end.{xyz}", unit = "m", display = "mm")]
    pub end: Vec3,
}

impl Default for PaperLine {
    fn default() -> Self {
        PaperLine {
            start: Vec3::new(2.656, 0.150, 0.389),
            end: Vec3::new(2.856, 0.150, 0.389),
            duration: 40.0,
            ramp: 1.0,
            ripple_amplitude: 0.0,
            ripple_frequency: 2.0,
            ripple_joint: 2,
        }
    }
}

/// The paper's reference / calibration pose A (m).
pub fn pose_a() -> Vec3 {
    Vec3::new(2.756, 0.150, 0.389)
}

impl PaperLine {
    pub fn length(&self) -> f64 {
        (self.end - self.start).norm()
    }

    /// Cruise speed (m/s).
    pub fn cruise_speed(&self) -> f64 {
        self.length() / (self.duration - self.ramp)
    }

    /// Distance travelled at time t (m), clamped to [0, L]. (With no ramp, t < T_r and
    /// t > T − T_r cannot hold inside (0, T).)
    pub fn distance(&self, t: f64) -> f64 {
        let (tr, tt) = (self.ramp.max(0.0), self.duration);
        let v = self.cruise_speed();
        if t <= 0.0 {
            0.0
        } else if t >= tt {
            self.length()
        } else if t < tr {
            // ∫ v (1 − cos(π τ/T_r))/2 dτ
            v * 0.5 * (t - tr / PI * libm::sin(PI * t / tr))
        } else if t > tt - tr {
            self.length() - self.distance(tt - t)
        } else {
            v * (t - 0.5 * tr)
        }
    }

    /// Speed along the line (m/s).
    pub fn speed(&self, t: f64) -> f64 {
        let (tr, tt) = (self.ramp.max(0.0), self.duration);
        let v = self.cruise_speed();
        if t <= 0.0 || t >= tt {
            0.0
        } else if t < tr {
            v * 0.5 * (1.0 - libm::cos(PI * t / tr))
        } else if t > tt - tr {
            self.speed(tt - t)
        } else {
            v
        }
    }

    /// TCP target at time t (m).
    pub fn position(&self, t: f64) -> Vec3 {
        let l = self.length();
        let dir = if l > 0.0 {
            (self.end - self.start) / l
        } else {
            Vec3::zeros()
        };
        self.start + dir * self.distance(t)
    }

    /// TCP velocity at time t (m/s).
    pub fn velocity(&self, t: f64) -> Vec3 {
        let l = self.length();
        let dir = if l > 0.0 {
            (self.end - self.start) / l
        } else {
            Vec3::zeros()
        };
        dir * self.speed(t)
    }

    /// The ripple's rate A·sin(2πf t) (rad/s).
    pub fn ripple_rate(&self, t: f64) -> f64 {
        if self.ripple_amplitude == 0.0 || self.ripple_frequency <= 0.0 || t <= 0.0 {
            return 0.0;
        }
        self.ripple_amplitude * libm::sin(2.0 * PI * self.ripple_frequency * t)
    }

    /// The ripple's angle added to the ripple joint: ∫ A·sin(2πf t) dt (rad).
    pub fn ripple_angle(&self, t: f64) -> f64 {
        if self.ripple_amplitude == 0.0 || self.ripple_frequency <= 0.0 || t <= 0.0 {
            return 0.0;
        }
        let w = 2.0 * PI * self.ripple_frequency;
        self.ripple_amplitude / w * (1.0 - libm::cos(w * t))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_is_covered_in_its_duration_with_smooth_ends() {
        let l = PaperLine::default();
        assert!((l.position(0.0) - l.start).norm() < 1e-15);
        assert!((l.position(40.0) - l.end).norm() < 1e-15);
        assert!((l.distance(20.0) - 0.1).abs() < 1e-12);
        assert_eq!(l.speed(0.0), 0.0);
        assert!((l.speed(20.0) - 0.2 / 39.0).abs() < 1e-15);
        // distance is the integral of speed
        let n = 40000;
        let h = 40.0 / n as f64;
        let integral: f64 = (0..n).map(|i| l.speed((i as f64 + 0.5) * h) * h).sum();
        assert!((integral - 0.2).abs() < 1e-9, "{integral}");
        // continuity at the ramp joins
        for t in [1.0, 39.0] {
            assert!((l.distance(t - 1e-9) - l.distance(t + 1e-9)).abs() < 1e-10);
        }
    }

    /// The TCP target and its velocity: along the line by the distance, the velocity the
    /// position's derivative; a line of zero length stays at its start, at rest.
    #[test]
    fn position_and_velocity_follow_the_line() {
        let l = PaperLine::default();
        let dir = (l.end - l.start) / l.length();
        for t in [0.5, 1.0, 7.0, 39.5] {
            assert!((l.position(t) - (l.start + dir * l.distance(t))).norm() < 1e-15);
            let d = 1e-6;
            let fd = (l.position(t + d) - l.position(t - d)) / (2.0 * d);
            assert!(
                (fd - l.velocity(t)).norm() < 1e-9,
                "t {t}: {fd} vs {}",
                l.velocity(t)
            );
            assert!((l.velocity(t).norm() - l.speed(t)).abs() < 1e-15);
        }
        let still = PaperLine { end: l.start, ..l };
        assert_eq!(still.position(3.0), l.start);
        assert_eq!(still.velocity(3.0), Vec3::zeros());
    }

    /// Scenario A's ripple: A·sin(2πf t) from t = 0 on, none without an amplitude or a
    /// frequency; its angle is the integral of its rate.
    #[test]
    fn the_ripple_is_a_sine_and_its_angle_its_integral() {
        let l = PaperLine {
            ripple_amplitude: 0.02,
            ripple_frequency: 3.0,
            ..PaperLine::default()
        };
        for t in [0.01, 0.1, 0.37, 1.0] {
            let want = 0.02 * (2.0 * PI * 3.0 * t).sin();
            assert!((l.ripple_rate(t) - want).abs() < 1e-15, "{t}");
            let n = 100_000;
            let h = t / n as f64;
            let integral: f64 = (0..n)
                .map(|i| l.ripple_rate((i as f64 + 0.5) * h) * h)
                .sum();
            assert!((l.ripple_angle(t) - integral).abs() < 1e-12, "{t}");
        }
        assert!(l.ripple_angle(0.1) > 0.0);
        for t in [0.0, -0.5] {
            assert_eq!((l.ripple_rate(t), l.ripple_angle(t)), (0.0, 0.0));
        }
        for off in [
            PaperLine {
                ripple_amplitude: 0.0,
                ..l.clone()
            },
            PaperLine {
                ripple_frequency: 0.0,
                ..l.clone()
            },
            PaperLine {
                ripple_frequency: -1.0,
                ..l.clone()
            },
        ] {
            assert_eq!((off.ripple_rate(0.1), off.ripple_angle(0.1)), (0.0, 0.0));
        }
    }

    /// At every time, in both ramps and the cruise, with and without ramps, the distance is
    /// the integral of the speed up to then (midpoint rule), and the speed is the derivative
    /// of the distance; before the start and after the end both are clamped.
    #[test]
    fn distance_is_the_integral_of_speed_everywhere() {
        for ramp in [1.0, 0.0, 3.0] {
            let l = PaperLine {
                ramp,
                ..PaperLine::default()
            };
            for t in [0.3, 0.9, 1.0, 2.5, 5.0, 20.0, 37.5, 38.2, 39.2, 39.9] {
                let n = 100_000;
                let h = t / n as f64;
                let integral: f64 = (0..n).map(|i| l.speed((i as f64 + 0.5) * h) * h).sum();
                assert!(
                    (l.distance(t) - integral).abs() < 1e-10,
                    "ramp {ramp}, t {t}: {} vs {integral}",
                    l.distance(t)
                );
                let d = 1e-6;
                let rate = (l.distance(t + d) - l.distance(t - d)) / (2.0 * d);
                assert!((rate - l.speed(t)).abs() < 1e-9, "ramp {ramp}, t {t}");
            }
            assert_eq!(l.distance(-1.0), 0.0);
            assert_eq!(l.distance(41.0), l.length());
            assert_eq!((l.speed(-0.5), l.speed(40.5)), (0.0, 0.0));
        }
    }
}
