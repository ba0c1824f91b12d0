//! Compliant statics: the link angles q where the joint springs hold gravity and the
//! tool force, `K(θ − q) = g(q) − Jᵀ(q)·F`, for motor-side angles θ.
//!
//! Solved by the fixed point `q ← θ − K⁻¹(g(q) − Jᵀ(q)F)`; it contracts with factor
//! ‖K⁻¹·∂(g − JᵀF)/∂q‖ ≈ 1e-3 for this robot, so a few iterations reach machine
//! precision. The solver checks the contraction and reports when it fails.
use crate::dynamics::{gravity_from, tool_force_torque};
use crate::kinematics::forward;
use crate::robot::Model;
use crate::{Vec3, Vec5};
use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum StaticsError {
    /// No convergence: the springs are too soft for the load (or the input is bad).
    NoConvergence {
        iterations: usize,
        residual: f64,
    },
    NonFinite,
}

impl fmt::Display for StaticsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StaticsError::NoConvergence { iterations, residual } => write!(
                f,
                "compliant statics did not converge in {iterations} iterations (last correction {residual:e} rad): the joints are too soft for the load"
            ),
            StaticsError::NonFinite => f.write_str("compliant statics: non-finite input"),
        }
    }
}

impl std::error::Error for StaticsError {}

/// Equilibrium link angles for motor-side angles `theta`, tool force `force` (N,
/// world, at the TCP) and joint stiffnesses `k` (N·m/rad).
pub fn compliant_equilibrium(
    m: &Model,
    theta: &Vec5,
    force: &Vec3,
    k: &Vec5,
) -> Result<Vec5, StaticsError> {
    if theta
        .iter()
        .chain(force.iter())
        .chain(k.iter())
        .any(|x| !x.is_finite())
    {
        return Err(StaticsError::NonFinite);
    }
    let mut q = *theta;
    let mut last = f64::INFINITY;
    for it in 1..=50 {
        let kin = forward(m, &q);
        let load = gravity_from(m, &kin) - tool_force_torque(&kin, force);
        let next = theta - load.component_div(k);
        let step = (next - q).amax();
        q = next;
        if step <= 1e-15 * (1.0 + q.amax()) {
            return Ok(q);
        }
        if it > 3 && step > 0.5 * last {
            return Err(StaticsError::NoConvergence {
                iterations: it,
                residual: step,
            });
        }
        last = step;
    }
    Err(StaticsError::NoConvergence {
        iterations: 50,
        residual: last,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::generalized_gravity;
    use crate::kinematics::inverse;

    #[test]
    fn equilibrium_satisfies_the_spring_balance() {
        let m = Model::reference();
        let theta = inverse(&m, &Vec3::new(2.756, 0.15, 0.389)).unwrap();
        let k = m.robot.stiffness_nominal();
        let f = Vec3::new(-200.0, 0.0, 0.0);
        let q = compliant_equilibrium(&m, &theta, &f, &k).unwrap();
        let kin = forward(&m, &q);
        let resid = (theta - q).component_mul(&k) - generalized_gravity(&m, &q)
            + tool_force_torque(&kin, &f);
        assert!(resid.amax() < 1e-8, "{resid}");
        // the arm sags: J2 link angle below the motor angle
        assert!(q[1] < theta[1]);
    }

    /// Where the fixed-point iteration stops contracting by half per step, it gives up at
    /// its fourth iteration (the first it judges) instead of running on; just stiffer, it
    /// converges to the spring balance. (At pose A, 0.13 % and 0.15 % of the nominal
    /// stiffnesses.)
    #[test]
    fn the_iteration_gives_up_at_the_first_step_that_does_not_halve() {
        let m = Model::reference();
        let theta = inverse(&m, &Vec3::new(2.756, 0.15, 0.389)).unwrap();
        let soft = m.robot.stiffness_nominal() * 0.0013;
        match compliant_equilibrium(&m, &theta, &Vec3::zeros(), &soft) {
            Err(StaticsError::NoConvergence {
                iterations,
                residual,
            }) => {
                assert_eq!(iterations, 4);
                assert!(residual > 1e-3, "{residual}");
            }
            other => panic!("{other:?}"),
        }
        let k = m.robot.stiffness_nominal() * 0.0015;
        let q = compliant_equilibrium(&m, &theta, &Vec3::zeros(), &k).unwrap();
        let resid = (theta - q).component_mul(&k) - generalized_gravity(&m, &q);
        assert!(resid.amax() < 1e-8, "{resid}");
    }

    #[test]
    fn too_soft_joints_are_reported() {
        let m = Model::reference();
        let theta = inverse(&m, &Vec3::new(2.756, 0.15, 0.389)).unwrap();
        let k = Vec5::repeat(100.0);
        let e = compliant_equilibrium(&m, &theta, &Vec3::zeros(), &k).unwrap_err();
        assert!(matches!(e, StaticsError::NoConvergence { .. }));
        assert!(
            e.to_string()
                .contains("the joints are too soft for the load"),
            "{e}"
        );
        let nan = compliant_equilibrium(&m, &theta, &Vec3::new(f64::NAN, 0.0, 0.0), &k);
        assert_eq!(
            nan.unwrap_err().to_string(),
            "compliant statics: non-finite input"
        );
    }
}
