//! Gravity compensators: `θ_cmd = θ_d + K̂⁻¹·τ̂(θ_d)` (the paper's Eq. 1–2).
//!
//! The compensator has its own belief of the robot ([`CompensatorBelief`]): the true
//! robot with stiffness, masses and lengths scaled, so model error can be studied as
//! in the paper's Table 7. Because the springs are linear, the full model with a
//! correct belief is exact: the link then sits at q = θ_d.
use crate::dynamics::{gravity_from, tool_force_torque};
use crate::kinematics::{forward, Kinematics};
use crate::robot::{Model, Robot, RobotError};
use crate::{Vec3, Vec5};
use serde::{Deserialize, Serialize};

/// Which compensator runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Compensation {
    /// None: θ_cmd = θ_d.
    Off,
    /// The paper's: J2 and J3 only, lumped planar gravity model (Eqs. 3–4).
    PaperLumped,
    /// All five joints, full gravity model.
    Full,
    /// Full, plus K̂⁻¹·Jᵀ·F for a known or measured tool force.
    FullToolForce,
}

impl Compensation {
    /// From the FMU's integer code (0 off, 1 paper, 2 full, 3 full + tool force).
    pub fn from_code(c: i32) -> Option<Compensation> {
        match c {
            0 => Some(Compensation::Off),
            1 => Some(Compensation::PaperLumped),
            2 => Some(Compensation::Full),
            3 => Some(Compensation::FullToolForce),
            _ => None,
        }
    }
}

/// What the compensator believes the robot is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CompensatorBelief {
    pub model: Model,
    /// Believed stiffnesses K̂ (N·m/rad).
    pub stiffness: Vec5,
}

/// The admissible range of each belief scale (stiffness, mass, length): the FMU's
/// variable table declares it and [`CompensatorBelief::new`] enforces it, from here.
pub const BELIEF_SCALE_RANGE: (f64, f64) = (0.1, 10.0);

impl CompensatorBelief {
    /// The truth scaled: `stiffness_scale`, `mass_scale`, `length_scale` (1 = exact),
    /// each inside [`BELIEF_SCALE_RANGE`].
    pub fn new(
        truth: &Robot,
        stiffness_scale: f64,
        mass_scale: f64,
        length_scale: f64,
    ) -> Result<Self, RobotError> {
        for (name, v) in [
            ("comp.stiffness_scale", stiffness_scale),
            ("comp.mass_scale", mass_scale),
            ("comp.length_scale", length_scale),
        ] {
            let (lo, hi) = BELIEF_SCALE_RANGE;
            if !(v.is_finite() && (lo..=hi).contains(&v)) {
                return Err(RobotError::Invalid {
                    name: name.into(),
                    value: v,
                    why: "must lie in the belief-scale range [0.1, 10]",
                });
            }
        }
        let model = Model::new(truth.scaled(mass_scale, length_scale, stiffness_scale))?;
        let stiffness = model.robot.stiffness_nominal();
        Ok(CompensatorBelief { model, stiffness })
    }

    pub fn exact(truth: &Robot) -> Result<Self, RobotError> {
        Self::new(truth, 1.0, 1.0, 1.0)
    }
}

/// The paper's lumped model (Eqs. 3–4): τ̂2 and τ̂3 from the masses of links 2 and 3
/// and their actuators in the arm plane, with everything beyond the wrist lumped as
/// a force at J5 (its weight) and a moment (the tool's weight on its lever along the
/// drill). Only joints 2 and 3; the rest are zero.
pub fn lumped_gravity(m: &Model, q: &Vec5) -> Vec5 {
    let k = forward(m, q);
    let r = &m.robot;
    let g = r.gravity;
    let radial = Vec3::new(libm::cos(q[0]), libm::sin(q[0]), 0.0);
    let (c2, c3) = (libm::cos(q[1]), -libm::cos(q[1] + q[2]));
    // horizontal distance from J2 of each lumped mass
    let mut tau2 = 0.0;
    let mut tau3 = 0.0;
    let x_j3 = r.l2 * c2;
    for e in &r.masses {
        let s = e.position[0];
        match e.body {
            2 => tau2 += e.mass * g * s * c2,
            3 => {
                let x = x_j3 + s * c3;
                tau2 += e.mass * g * x;
                tau3 += e.mass * g * (x - x_j3);
            }
            _ => {}
        }
    }
    // wrist and tool: force at W plus the moment of their offset from W
    let x_w = x_j3 + r.l3 * c3;
    let (mut f_w, mut moment) = (0.0, 0.0);
    for b in 3..5 {
        let body = &m.bodies[b];
        let offset = (k.rot[b] * body.com).dot(&radial);
        f_w += body.mass * g;
        moment += body.mass * g * offset;
    }
    tau2 += f_w * x_w + moment;
    tau3 += f_w * (x_w - x_j3) + moment;
    Vec5::new(0.0, tau2, tau3, 0.0, 0.0)
}

/// The compensation angles Δθ = θ_cmd − θ_d for desired link angles `theta_d` and the
/// tool force `force` (N, world) the compensator knows of.
pub fn compensation_angles(
    c: Compensation,
    belief: &CompensatorBelief,
    theta_d: &Vec5,
    force: &Vec3,
) -> Vec5 {
    compensation_angles_from(c, belief, theta_d, None, force)
}

/// [`compensation_angles`] reusing `kin`, a forward pass of `theta_d` made with a model
/// of the belief's geometry ([`same_geometry`](crate::kinematics::same_geometry)); `None` computes it when needed.
pub fn compensation_angles_from(
    c: Compensation,
    belief: &CompensatorBelief,
    theta_d: &Vec5,
    kin: Option<&Kinematics>,
    force: &Vec3,
) -> Vec5 {
    let m = &belief.model;
    let pass = || kin.copied().unwrap_or_else(|| forward(m, theta_d));
    let tau = match c {
        Compensation::Off => return Vec5::zeros(),
        Compensation::PaperLumped => lumped_gravity(m, theta_d),
        Compensation::Full => gravity_from(m, &pass()),
        Compensation::FullToolForce => {
            let k = pass();
            gravity_from(m, &k) - tool_force_torque(&k, force)
        }
    };
    tau.component_div(&belief.stiffness)
}

/// Whether [`compensation_angles`] makes a forward pass of θ_d.
pub fn needs_forward_pass(c: Compensation) -> bool {
    matches!(c, Compensation::Full | Compensation::FullToolForce)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::generalized_gravity;
    use crate::kinematics::inverse;
    use crate::statics::compliant_equilibrium;

    /// `needs_forward_pass` says which compensators read a forward pass handed to
    /// `compensation_angles_from`: given a pass of another pose, those give another answer,
    /// the others the answer without one.
    #[test]
    fn the_forward_pass_is_needed_exactly_where_it_is_read() {
        let belief = CompensatorBelief::exact(&Robot::reference()).unwrap();
        let q = Vec5::new(0.1, 0.5, 2.2, 0.2, -0.3);
        let other = forward(&belief.model, &Vec5::new(0.4, 0.9, 1.9, -0.2, 0.3));
        let f = Vec3::new(30.0, -20.0, 80.0);
        for c in [
            Compensation::Off,
            Compensation::PaperLumped,
            Compensation::Full,
            Compensation::FullToolForce,
        ] {
            let plain = compensation_angles(c, &belief, &q, &f);
            let fed = compensation_angles_from(c, &belief, &q, Some(&other), &f);
            assert_eq!(needs_forward_pass(c), plain != fed, "{c:?}");
        }
    }

    /// The FMU's compensation codes, and nothing else.
    #[test]
    fn compensation_codes_are_the_documented_four() {
        use Compensation::*;
        let want = [(0, Off), (1, PaperLumped), (2, Full), (3, FullToolForce)];
        for (c, w) in want {
            assert_eq!(Compensation::from_code(c), Some(w));
        }
        for c in [-1, 4, i32::MAX] {
            assert_eq!(Compensation::from_code(c), None);
        }
    }

    #[test]
    fn lumped_model_equals_the_full_model_on_joints_2_and_3() {
        let m = Model::reference();
        for i in 0..=20 {
            let p = Vec3::new(
                2.3 + 0.03 * i as f64,
                -0.3 + 0.03 * i as f64,
                0.1 + 0.04 * i as f64,
            );
            let q = inverse(&m, &p).unwrap();
            let (l, f) = (lumped_gravity(&m, &q), generalized_gravity(&m, &q));
            assert!(
                (l[1] - f[1]).abs() < 1e-9 * f[1].abs(),
                "{} vs {}",
                l[1],
                f[1]
            );
            assert!(
                (l[2] - f[2]).abs() < 1e-9 * f[2].abs().max(1.0),
                "{} vs {}",
                l[2],
                f[2]
            );
        }
    }

    #[test]
    fn full_compensation_with_an_exact_belief_puts_the_link_on_target() {
        let m = Model::reference();
        let b = CompensatorBelief::exact(&m.robot).unwrap();
        let f = Vec3::new(-200.0, 0.0, 0.0);
        let qd = inverse(&m, &Vec3::new(2.7, 0.15, 0.389)).unwrap();
        let k = m.robot.stiffness_nominal();
        let theta = qd + compensation_angles(Compensation::FullToolForce, &b, &qd, &f);
        let q = compliant_equilibrium(&m, &theta, &f, &k).unwrap();
        assert!((q - qd).amax() < 1e-13, "{}", (q - qd).amax());
    }

    #[test]
    fn bad_scales_are_named() {
        let r = Robot::reference();
        let e = CompensatorBelief::new(&r, 0.0, 1.0, 1.0).unwrap_err();
        assert!(e.to_string().contains("comp.stiffness_scale"));
    }
}
