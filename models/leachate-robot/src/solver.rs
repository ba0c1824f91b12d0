//! The integrator inside doStep: ROS2, the two-stage L-stable Rosenbrock-W method of
//! Verwer et al. (1999), γ = 1 + 1/√2:
//!
//! ```text
//! (I − γhA)·k1 = f(t, y)
//! (I − γhA)·k2 = f(t + h, y + h·k1) − 2·k1
//! y⁺ = y + h·(3/2·k1 + 1/2·k2)
//! ```
//! It is second order for *any* matrix A (a W-method), so A can be the plant's
//! approximate analytic Jacobian, frozen over a whole communication step: one LU
//! factorisation per doStep, two right-hand sides and two triangular solves per
//! sub-step. L-stability damps the unresolved stiff modes (oil columns near 160 Hz, the
//! direct-drive wrist near 500 Hz) instead of ringing on them.
//!
//! Why this method (measured, see the model's README): explicit RK4 needs ≤ 0.2 ms
//! sub-steps to stay stable with the hydraulic modes (200 000 steps for the paper run);
//! ROS2 at 4 ms sub-steps is stable and meets the 1 µm accuracy target.
use crate::plant::{Jmat, Y};

pub const GAMMA: f64 = 1.0 + std::f64::consts::FRAC_1_SQRT_2;

/// LU factors of W = I − γhA for one sub-step size h.
pub struct Factored {
    lu: nalgebra::LU<
        f64,
        nalgebra::Const<{ crate::plant::NY }>,
        nalgebra::Const<{ crate::plant::NY }>,
    >,
}

impl Factored {
    pub fn new(a: &Jmat, h: f64) -> Option<Factored> {
        let w = Jmat::identity() - a * (GAMMA * h);
        let lu = w.lu();
        if lu.is_invertible() {
            Some(Factored { lu })
        } else {
            None
        }
    }

    fn solve(&self, b: &Y) -> Y {
        self.lu.solve(b).unwrap_or_else(|| Y::repeat(f64::NAN))
    }
}

/// One ROS2 sub-step from t to t + h. `f(t, y)` is the right-hand side, `ft` its
/// partial derivative in time at (t, y) (the non-autonomous term: t treated as a state
/// with its own Jacobian column).
pub fn ros2_step(
    w: &Factored,
    t: f64,
    h: f64,
    y: &Y,
    f1: &Y,
    ft: &Y,
    mut f: impl FnMut(f64, &Y) -> Y,
) -> Y {
    let g = ft * (GAMMA * h);
    let k1 = w.solve(&(f1 + g));
    let y2 = y + k1 * h;
    let k2 = w.solve(&(f(t + h, &y2) - k1 * 2.0 - g));
    y + (k1 * 1.5 + k2 * 0.5) * h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ros2_is_second_order_even_with_a_wrong_jacobian() {
        // y' = −50·(y − cos t) − sin t, exact y = cos t; A deliberately 30 % off.
        let run = |h: f64| {
            let mut a = Jmat::zeros();
            a[(0, 0)] = -35.0;
            let w = Factored::new(&a, h).unwrap();
            let mut y = Y::zeros();
            y[0] = 1.0;
            let n = (1.0 / h).round() as usize;
            for i in 0..n {
                let t = i as f64 * h;
                let f = |t: f64, y: &Y| {
                    let mut d = Y::zeros();
                    d[0] = -50.0 * (y[0] - t.cos()) - t.sin();
                    d
                };
                let mut ft = Y::zeros();
                ft[0] = 50.0 * (-t.sin()) - t.cos();
                let f1 = f(t, &y);
                y = ros2_step(&w, t, h, &y, &f1, &ft, f);
            }
            (y[0] - 1f64.cos()).abs()
        };
        let (e1, e2) = (run(0.002), run(0.001));
        let order = (e1 / e2).log2();
        assert!(
            order > 1.8,
            "observed order {order} (errors {e1:e}, {e2:e})"
        );
    }
}
