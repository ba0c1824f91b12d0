//! Robot parameters: geometry, distributed masses, joint stiffnesses and ranges.
//! Defaults are the reconstructed reference robot (`docs/paper.md`).
use crate::{Mat3, Vec3, Vec5};
use serde::{Deserialize, Serialize};
use std::fmt;

/// One joint's stiffness (N·m/rad) and admissible range (rad). As an FMU parameter block
/// (value references are offsets from the block's base):
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, fmu_params::Parameters)]
pub struct Joint {
    /// Torsional stiffness at 20 °C
    #[fmu(vr = 0, unit = "N.m/rad", display = "N.m/deg", min = 1.0)]
    pub stiffness: f64,
    /// Lower joint limit
    #[fmu(vr = 2, unit = "rad", display = "deg")]
    pub min: f64,
    /// Upper joint limit
    #[fmu(vr = 3, unit = "rad", display = "deg")]
    pub max: f64,
    /// Stiffness of the end stops beyond the joint limits
    #[fmu(vr = 4, unit = "N.m/rad", display = "N.m/deg", min = 1.0)]
    pub stop_stiffness: f64,
    /// Hunt–Crossley damping of the end stops (per rad/s of penetration rate)
    #[fmu(vr = 5, unit = "s/rad", min = 0.0)]
    pub stop_damping: f64,
    /// Inertia turning with the joint about its own axis (output flange, bearing, the parts
    /// the link masses leave out)
    #[fmu(vr = 6, unit = "kg.m2", min = 0.0)]
    pub armature: f64,
}

/// What an end stop does to its joint at (q, q̇).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StopForce {
    /// Torque on the link (N·m).
    pub torque: f64,
    /// ∂torque/∂q, ∂torque/∂q̇.
    pub d_q: f64,
    pub d_qd: f64,
    /// Power dissipated (W, never negative).
    pub loss: f64,
    /// Elastic energy stored in the stop (J).
    pub energy: f64,
}

impl Joint {
    /// The end stops, a Hunt–Crossley contact beyond each limit: with penetration δ and its
    /// rate δ̇, the stop pushes back with F = max(0, k_s·δ·(1 + α·δ̇)) (k_s `stop_stiffness`,
    /// α `stop_damping`). The force is continuous at contact (no impact jump) and never pulls;
    /// its loss k_s·α·δ·δ̇² (or, while it is clamped at 0, the released spring energy) is never
    /// negative.
    pub fn end_stop(&self, q: f64, qd: f64) -> StopForce {
        let (k, a) = (self.stop_stiffness, self.stop_damping);
        // δ and δ̇ = s·q̇ with s = +1 beyond the upper limit, −1 below the lower
        let (delta, s) = if q > self.max {
            (q - self.max, 1.0)
        } else if q < self.min {
            (self.min - q, -1.0)
        } else {
            return StopForce::default();
        };
        let rate = s * qd;
        let raw = k * delta * (1.0 + a * rate);
        let energy = 0.5 * k * delta * delta;
        if raw <= 0.0 {
            // leaving faster than 1/α: the stop lets go; its spring energy is released
            return StopForce {
                loss: -k * delta * rate,
                energy,
                ..StopForce::default()
            };
        }
        StopForce {
            torque: -s * raw,
            // ∂δ/∂q = s, ∂δ̇/∂q̇ = s
            d_q: -k * (1.0 + a * rate),
            d_qd: -k * delta * a,
            loss: k * a * delta * rate * rate,
            energy,
        }
    }
}

/// A mass fixed to one body: a point, or a slender rod along the body's x axis
/// centred at `position` (its inertia m·L²/12 about the two transverse axes).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MassElement {
    pub name: String,
    /// The body it rides on, 1…5 (body i moves with joint i).
    pub body: usize,
    /// Position of its centre of mass in the body frame (m).
    pub position: [f64; 3],
    /// Mass (kg).
    pub mass: f64,
    /// Rod length along the body's x axis (m); 0 for a point mass.
    #[serde(default)]
    pub rod_length: f64,
}

/// The robot: everything the mechanics need, SI units (lengths m). As an FMU parameter
/// block: `robot.*` and `joint[i].*` at the value references given (absolute when the
/// block's base is 0); the masses are a list, which a model's table adds by hand.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, fmu_params::Parameters)]
pub struct Robot {
    /// Gravitational acceleration along −Z
    #[fmu(vr = 20, name = "robot.gravity", unit = "m/s2", min = 0.0, max = 30.0)]
    pub gravity: f64,
    /// Relative joint-stiffness change per kelvin from 20 °C
    #[fmu(vr = 21, name = "robot.stiffness_temp_coeff", unit = "1/K", min = -0.01, max = 0.01)]
    pub stiffness_temp_coeff: f64,
    /// J2 axis forward of the J1 axis
    #[fmu(vr = 30, name = "robot.a1", unit = "m", display = "mm")]
    pub a1: f64,
    /// J2 axis above the J1 foot
    #[fmu(vr = 31, name = "robot.h1", unit = "m", display = "mm")]
    pub h1: f64,
    /// Link 2, J2 → J3
    #[fmu(vr = 32, name = "robot.L2", unit = "m", display = "mm", min = 1e-3)]
    pub l2: f64,
    /// Link 3, J3 → wrist centre
    #[fmu(vr = 33, name = "robot.L3", unit = "m", display = "mm", min = 1e-3)]
    pub l3: f64,
    /// Wrist centre → TCP along the drill
    #[fmu(vr = 34, name = "robot.L5", unit = "m", display = "mm", min = 1e-3)]
    pub l5: f64,
    #[fmu(group, vr = 1100, stride = 100, prefix = "joint[{}].")]
    pub joints: [Joint; 5],
    #[fmu(skip)]
    pub masses: Vec<MassElement>,
}

/// A body's lumped inertial properties in its own frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Body {
    pub mass: f64,
    /// Centre of mass in the body frame (m).
    pub com: Vec3,
    /// Inertia about the centre of mass, body frame (kg·m²).
    pub inertia: Mat3,
}

#[derive(Debug, Clone, PartialEq)]
pub enum RobotError {
    /// A value outside what physics allows, named.
    Invalid {
        name: String,
        value: f64,
        why: &'static str,
    },
    /// A joint range with min ≥ max.
    Range { joint: usize, min: f64, max: f64 },
    /// A mass element on a body that does not exist.
    Body { name: String, body: usize },
    /// The file cannot be read or parsed.
    File(String),
}

impl fmt::Display for RobotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RobotError::Invalid { name, value, why } => write!(f, "{name} = {value}: {why}"),
            RobotError::Range { joint, min, max } => {
                write!(
                    f,
                    "joint {joint}: range [{min}, {max}] rad is empty (min must be below max)"
                )
            }
            RobotError::Body { name, body } => {
                write!(f, "mass '{name}' is on body {body}; bodies are 1…5")
            }
            RobotError::File(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for RobotError {}

const DEG: f64 = std::f64::consts::PI / 180.0;

impl Default for Robot {
    fn default() -> Self {
        Robot::reference()
    }
}

impl Robot {
    /// The reconstructed reference robot of `docs/paper.md`.
    pub fn reference() -> Robot {
        // end stops as stiff as the joint, damped to a coefficient of restitution of about
        // 0.5 at 0.4 rad/s (Hunt–Crossley: e ≈ 1 − ⅔·α·v)
        let j = |k: f64, lo: f64, hi: f64, armature: f64| Joint {
            stiffness: k,
            min: lo * DEG,
            max: hi * DEG,
            stop_stiffness: k,
            stop_damping: 2.0,
            armature,
        };
        let (l2, l3) = (1.50, 1.65);
        let m = |name: &str, body: usize, x: f64, mass: f64, rod: f64| MassElement {
            name: name.into(),
            body,
            position: [x, 0.0, 0.0],
            mass,
            rod_length: rod,
        };
        Robot {
            a1: 0.25,
            h1: 1.10,
            l2,
            l3,
            l5: 0.70,
            joints: [
                // The wrist's point masses give J4 no inertia about its axis when q5 = 0
                // (the drill then lies along it) and the mass matrix becomes singular. As
                // bodies: the drill a 0.05 m-radius cylinder about that axis (½·m·r² =
                // 0.016 kg·m²) and the J5 motor a 0.08 m one across it (≈ 0.014): J4
                // 0.03 kg·m²; J5 the J5 motor about its own axis (½·5·0.08² = 0.016).
                j(2.00e6, -170.0, 170.0, 0.0),
                j(2.00e6, 20.0, 100.0, 0.0),
                j(1.20e6, 60.0, 180.0, 0.0),
                j(0.60e6, -180.0, 180.0, 0.03),
                j(0.111e6, -135.0, 135.0, 0.016),
            ],
            masses: vec![
                m("link 2", 2, 0.45 * l2, 18.0, l2),
                m("J3 actuator", 2, l2, 15.0, 0.0),
                m("link 3", 3, 0.45 * l3, 15.0, l3),
                m("J4 actuator", 3, l3 - 0.15, 8.0, 0.0),
                m("J5 motor", 4, 0.0, 5.0, 0.0),
                m("drill assembly", 5, 0.10, 13.0, 0.0),
            ],
            stiffness_temp_coeff: -1.25e-3,
            gravity: crate::G0,
        }
    }

    /// Checks every value; the error names the first one that is wrong.
    pub fn validate(&self) -> Result<(), RobotError> {
        let positive = |name: &str, v: f64| -> Result<(), RobotError> {
            if !(v.is_finite() && v > 0.0) {
                return Err(RobotError::Invalid {
                    name: name.into(),
                    value: v,
                    why: "must be positive and finite",
                });
            }
            Ok(())
        };
        let finite = |name: &str, v: f64| -> Result<(), RobotError> {
            if !v.is_finite() {
                return Err(RobotError::Invalid {
                    name: name.into(),
                    value: v,
                    why: "must be finite",
                });
            }
            Ok(())
        };
        finite("a1", self.a1)?;
        finite("h1", self.h1)?;
        positive("l2", self.l2)?;
        positive("l3", self.l3)?;
        positive("l5", self.l5)?;
        finite("gravity", self.gravity)?;
        finite("stiffness_temp_coeff", self.stiffness_temp_coeff)?;
        for (i, j) in self.joints.iter().enumerate() {
            positive(&format!("joints[{}].stiffness", i + 1), j.stiffness)?;
            finite(&format!("joints[{}].min", i + 1), j.min)?;
            finite(&format!("joints[{}].max", i + 1), j.max)?;
            positive(
                &format!("joints[{}].stop_stiffness", i + 1),
                j.stop_stiffness,
            )?;
            if !(j.armature.is_finite() && j.armature >= 0.0) {
                return Err(RobotError::Invalid {
                    name: format!("joints[{}].armature", i + 1),
                    value: j.armature,
                    why: "must be ≥ 0 and finite",
                });
            }
            if !(j.stop_damping.is_finite() && j.stop_damping >= 0.0) {
                return Err(RobotError::Invalid {
                    name: format!("joints[{}].stop_damping", i + 1),
                    value: j.stop_damping,
                    why: "must be ≥ 0 and finite",
                });
            }
            if j.min >= j.max {
                return Err(RobotError::Range {
                    joint: i + 1,
                    min: j.min,
                    max: j.max,
                });
            }
        }
        for m in &self.masses {
            if !(1..=5).contains(&m.body) {
                return Err(RobotError::Body {
                    name: m.name.clone(),
                    body: m.body,
                });
            }
            if !(m.mass.is_finite() && m.mass >= 0.0) {
                return Err(RobotError::Invalid {
                    name: format!("mass '{}'", m.name),
                    value: m.mass,
                    why: "must be ≥ 0 and finite",
                });
            }
            if !(m.rod_length.is_finite() && m.rod_length >= 0.0) {
                return Err(RobotError::Invalid {
                    name: format!("rod_length of '{}'", m.name),
                    value: m.rod_length,
                    why: "must be ≥ 0 and finite",
                });
            }
            for (k, p) in m.position.iter().enumerate() {
                finite(&format!("position[{k}] of '{}'", m.name), *p)?;
            }
        }
        Ok(())
    }

    /// Reads a robot from a `.json` or `.toml` file and validates it.
    pub fn from_file(path: &std::path::Path) -> Result<Robot, RobotError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| RobotError::File(format!("{}: {e}", path.display())))?;
        let r: Robot = match path.extension().and_then(|e| e.to_str()) {
            Some("json") => serde_json::from_str(&text)
                .map_err(|e| RobotError::File(format!("{}: {e}", path.display())))?,
            Some("toml") => toml::from_str(&text)
                .map_err(|e| RobotError::File(format!("{}: {e}", path.display())))?,
            _ => {
                return Err(RobotError::File(format!(
                    "{}: expected a .json or .toml file",
                    path.display()
                )))
            }
        };
        r.validate()?;
        Ok(r)
    }

    /// Joint stiffnesses at temperature `t_kelvin` (N·m/rad).
    pub fn stiffness(&self, t_kelvin: f64) -> Vec5 {
        let f = 1.0 + self.stiffness_temp_coeff * (t_kelvin - 293.15);
        Vec5::from_fn(|i, _| self.joints[i].stiffness * f)
    }

    /// Nominal stiffnesses (20 °C).
    pub fn stiffness_nominal(&self) -> Vec5 {
        Vec5::from_fn(|i, _| self.joints[i].stiffness)
    }

    /// The robot as a model with every mass, every length and every stiffness scaled.
    pub fn scaled(&self, mass: f64, length: f64, stiffness: f64) -> Robot {
        let mut r = self.clone();
        r.a1 *= length;
        r.h1 *= length;
        r.l2 *= length;
        r.l3 *= length;
        r.l5 *= length;
        for m in &mut r.masses {
            m.mass *= mass;
            m.rod_length *= length;
            m.position.iter_mut().for_each(|p| *p *= length);
        }
        for j in &mut r.joints {
            j.stiffness *= stiffness;
        }
        r
    }

    /// The five bodies' inertial properties, lumped from the mass elements.
    pub fn bodies(&self) -> [Body; 5] {
        let mut out = [Body {
            mass: 0.0,
            com: Vec3::zeros(),
            inertia: Mat3::zeros(),
        }; 5];
        for (b, body) in out.iter_mut().enumerate() {
            let elems: Vec<&MassElement> = self.masses.iter().filter(|m| m.body == b + 1).collect();
            let mass: f64 = elems.iter().map(|m| m.mass).sum();
            if mass <= 0.0 {
                continue;
            }
            let com = elems.iter().fold(Vec3::zeros(), |acc, m| {
                acc + Vec3::from(m.position) * m.mass
            }) / mass;
            let mut inertia = Mat3::zeros();
            for m in &elems {
                let r = Vec3::from(m.position) - com;
                // parallel axis: I += m (|r|² 1 − r rᵀ)
                inertia += (Mat3::identity() * r.norm_squared() - r * r.transpose()) * m.mass;
                let rod = m.mass * m.rod_length * m.rod_length / 12.0;
                inertia += Mat3::from_diagonal(&Vec3::new(0.0, rod, rod));
            }
            *body = Body { mass, com, inertia };
        }
        out
    }

    pub fn total_mass(&self) -> f64 {
        self.masses.iter().map(|m| m.mass).sum()
    }

    /// The joint ranges as (min, max) vectors (rad).
    pub fn limits(&self) -> (Vec5, Vec5) {
        (
            Vec5::from_fn(|i, _| self.joints[i].min),
            Vec5::from_fn(|i, _| self.joints[i].max),
        )
    }
}

#[cfg(test)]
mod tests {

    #[test]
    fn end_stops_push_back_continuously_never_pull_and_balance_their_energy() {
        let j = Robot::reference().joints[1];
        // inside the range: nothing
        assert_eq!(j.end_stop(0.5 * (j.min + j.max), 3.0), StopForce::default());
        // continuous at contact
        assert_eq!(j.end_stop(j.max, 1.0).torque, 0.0);
        assert!(j.end_stop(j.max + 1e-12, 1.0).torque.abs() < 1e-4);
        let mut r: u64 = 7;
        let mut next = || crate::lcg(&mut r) - 0.5;
        for _ in 0..2000 {
            let side = if next() > 0.0 { j.max } else { j.min };
            let q = side + 0.02 * next();
            let qd = 2.0 * next();
            let f = j.end_stop(q, qd);
            let upper = q > j.max;
            // pushes back into the range, never pulls
            assert!(
                if upper {
                    f.torque <= 0.0
                } else {
                    f.torque >= 0.0
                },
                "{q} {qd}: {f:?}"
            );
            assert!(f.loss >= 0.0, "{q} {qd}: {f:?}");
            // power into the link + rate of stored energy + loss = 0 along q̇
            let h = 1e-7;
            let de =
                (j.end_stop(q + h * qd, qd).energy - j.end_stop(q - h * qd, qd).energy) / (2.0 * h);
            let balance = f.torque * qd + de + f.loss;
            assert!(
                balance.abs() <= 1e-6 * (f.loss + de.abs() + 1.0),
                "{q} {qd}: {balance}"
            );
            // the partials
            if f.torque != 0.0 {
                let hq = 1e-8;
                let fq =
                    (j.end_stop(q + hq, qd).torque - j.end_stop(q - hq, qd).torque) / (2.0 * hq);
                let fv =
                    (j.end_stop(q, qd + hq).torque - j.end_stop(q, qd - hq).torque) / (2.0 * hq);
                assert!(
                    (fq - f.d_q).abs() <= 1e-5 * f.d_q.abs() + 1e-3,
                    "{fq} {}",
                    f.d_q
                );
                assert!(
                    (fv - f.d_qd).abs() <= 1e-5 * f.d_qd.abs() + 1e-3,
                    "{fv} {}",
                    f.d_qd
                );
            }
        }
        // the static stop is a spring of the joint's stiffness, at either end
        let f = j.end_stop(j.min - 1e-3, 0.0);
        assert!((f.torque / (j.stop_stiffness * 1e-3) - 1.0).abs() < 1e-12);
        assert_eq!(f.loss, 0.0);
        let f = j.end_stop(j.max + 1e-3, 0.0);
        assert!((f.torque / (-j.stop_stiffness * 1e-3) - 1.0).abs() < 1e-12);
        assert!((f.energy - 0.5 * j.stop_stiffness * 1e-6).abs() < 1e-9 * f.energy);
    }

    use super::*;

    /// Each body's inertia about its centre of mass, against the perpendicular-distance form
    /// nᵀIn = Σ m·|r × n|² + Σ (m L²/12)·|x × n|² (rods along the body's x axis) for a few
    /// axes n; the masses and centres against their sums.
    #[test]
    fn body_inertias_are_the_sum_of_their_elements() {
        let r = Robot::reference();
        let bodies = r.bodies();
        let axes = [
            Vec3::x(),
            Vec3::y(),
            Vec3::z(),
            Vec3::new(1.0, 2.0, -0.5).normalize(),
        ];
        for (b, body) in bodies.iter().enumerate() {
            let elems: Vec<&MassElement> = r.masses.iter().filter(|m| m.body == b + 1).collect();
            let mass: f64 = elems.iter().map(|m| m.mass).sum();
            assert!((body.mass - mass).abs() < 1e-12);
            if mass == 0.0 {
                continue;
            }
            let com = elems
                .iter()
                .map(|m| Vec3::from(m.position) * m.mass)
                .sum::<Vec3>()
                / mass;
            assert!((body.com - com).norm() < 1e-12);
            for n in axes {
                let want: f64 = elems
                    .iter()
                    .map(|m| {
                        let d = (Vec3::from(m.position) - com).cross(&n).norm_squared();
                        m.mass * d
                            + m.mass * m.rod_length.powi(2) / 12.0
                                * Vec3::x().cross(&n).norm_squared()
                    })
                    .sum();
                let got = n.dot(&(body.inertia * n));
                assert!(
                    (got - want).abs() <= 1e-12 * want.max(1.0),
                    "body {}: {got} vs {want}",
                    b + 1
                );
            }
        }
        let (lo, hi) = r.limits();
        for i in 0..5 {
            assert_eq!((lo[i], hi[i]), (r.joints[i].min, r.joints[i].max));
        }
    }

    /// `scaled` multiplies every length (the five link lengths, the mass elements' positions
    /// and rod lengths), every mass and every joint stiffness by its factor, and nothing else.
    #[test]
    fn scaled_scales_every_length_mass_and_stiffness() {
        let r = Robot::reference();
        let s = r.scaled(2.0, 3.0, 5.0);
        for (a, b) in [
            (r.a1, s.a1),
            (r.h1, s.h1),
            (r.l2, s.l2),
            (r.l3, s.l3),
            (r.l5, s.l5),
        ] {
            assert_eq!(b, 3.0 * a);
        }
        for (m, n) in r.masses.iter().zip(&s.masses) {
            assert_eq!(n.mass, 2.0 * m.mass);
            assert_eq!(n.rod_length, 3.0 * m.rod_length);
            for k in 0..3 {
                assert_eq!(n.position[k], 3.0 * m.position[k]);
            }
            assert_eq!((&n.name, n.body), (&m.name, m.body));
        }
        for (j, k) in r.joints.iter().zip(&s.joints) {
            assert_eq!(k.stiffness, 5.0 * j.stiffness);
            assert_eq!((k.min, k.max, k.armature), (j.min, j.max, j.armature));
        }
        assert_eq!(s.gravity, r.gravity);
        assert!(
            r.masses.iter().any(|m| m.rod_length > 0.0),
            "a rod to scale"
        );
    }

    /// Non-finite armature, stop damping and rod length are refused, by name.
    #[test]
    fn infinite_parameters_are_refused_by_name() {
        type Set = fn(&mut Robot);
        let cases: [(&str, Set); 3] = [
            ("joints[2].armature", |r| {
                r.joints[1].armature = f64::INFINITY
            }),
            ("joints[3].stop_damping", |r| {
                r.joints[2].stop_damping = f64::INFINITY
            }),
            ("rod_length of", |r| r.masses[0].rod_length = f64::INFINITY),
        ];
        for (name, set) in cases {
            let mut r = Robot::reference();
            set(&mut r);
            let e = r.validate().unwrap_err().to_string();
            assert!(e.contains(name), "{name}: {e}");
        }
    }

    /// The numbers that stand just before `unit` in the `row` of the robot table of
    /// docs/paper.md, in order ("18 kg" → 18 for " kg").
    fn documented(row: &str, unit: &str) -> Vec<f64> {
        let doc = include_str!("../../docs/paper.md");
        let line = doc
            .lines()
            .find(|l| l.starts_with(&format!("| {row} |")))
            .unwrap_or_else(|| panic!("docs/paper.md has no '{row}' row"));
        line.split(unit)
            .filter_map(|part| part.rsplit(' ').next()?.parse().ok())
            .collect()
    }

    #[test]
    fn the_reference_robot_is_the_one_docs_paper_md_describes() {
        let r = Robot::reference();
        r.validate().unwrap();
        let kg = documented("masses", " kg");
        let ours: Vec<f64> = r.masses.iter().map(|m| m.mass).collect();
        assert_eq!(kg, ours);
        assert!((r.total_mass() - kg.iter().sum::<f64>()).abs() < 1e-12);
        assert_eq!(documented("links", " m"), vec![r.l2, r.l3, r.l5]);
        assert_eq!(documented("J2 axis", " m"), vec![r.a1, r.h1]);
        let k: Vec<f64> = documented("stiffnesses", "·10⁶")
            .iter()
            .map(|x| x * 1e6)
            .collect();
        let ours: Vec<f64> = r.joints.iter().map(|j| j.stiffness).collect();
        assert_eq!(k.len(), 5);
        for (d, o) in k.iter().zip(&ours) {
            assert!((d - o).abs() <= 1e-9 * o, "{k:?} vs {ours:?}");
        }
        let armatures: Vec<f64> = r.joints[3..].iter().map(|j| j.armature).collect();
        assert_eq!(documented("armatures", " kg·m²"), armatures);
        assert!(r.joints[..3].iter().all(|j| j.armature == 0.0));
        assert!(r
            .joints
            .iter()
            .all(|j| j.stop_stiffness == j.stiffness && j.stop_damping == 2.0));
    }

    #[test]
    fn invalid_values_are_named() {
        let mut r = Robot::reference();
        r.masses[2].mass = -1.0;
        assert!(r.validate().unwrap_err().to_string().contains("link 3"));
        let mut r = Robot::reference();
        r.joints[2].stiffness = 0.0;
        assert!(r
            .validate()
            .unwrap_err()
            .to_string()
            .contains("joints[3].stiffness"));
        let mut r = Robot::reference();
        r.joints[1].min = r.joints[1].max;
        assert!(matches!(
            r.validate(),
            Err(RobotError::Range { joint: 2, .. })
        ));
        let mut r = Robot::reference();
        r.masses[0].body = 7;
        assert!(r.validate().unwrap_err().to_string().contains("body 7"));
    }

    #[test]
    fn robot_round_trips_through_json_and_toml_files() {
        let dir = std::env::temp_dir().join(format!("robot-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let r = Robot::reference();
        let j = dir.join("r.json");
        std::fs::write(&j, serde_json::to_string_pretty(&r).unwrap()).unwrap();
        assert_eq!(Robot::from_file(&j).unwrap(), r);
        let t = dir.join("r.toml");
        std::fs::write(&t, toml::to_string(&r).unwrap()).unwrap();
        assert_eq!(Robot::from_file(&t).unwrap(), r);
        let mut bad = r.clone();
        bad.l2 = -1.0;
        std::fs::write(&j, serde_json::to_string(&bad).unwrap()).unwrap();
        assert!(Robot::from_file(&j).unwrap_err().to_string().contains("l2"));
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn temperature_drift_is_five_percent_at_60_celsius() {
        let r = Robot::reference();
        let k60 = r.stiffness(333.15)[1];
        assert!((k60 / 2.0e6 - 0.95).abs() < 1e-12);
    }
}

/// A validated robot with its bodies lumped: what the algorithms take (built once,
/// immutable; one Model serves any number of computations).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Model {
    pub robot: Robot,
    pub bodies: [Body; 5],
}

impl Model {
    pub fn new(robot: Robot) -> Result<Model, RobotError> {
        robot.validate()?;
        let bodies = robot.bodies();
        Ok(Model { robot, bodies })
    }

    /// The reference robot, compiled.
    pub fn reference() -> Model {
        Model::new(Robot::reference()).expect("the reference robot is valid")
    }
}
