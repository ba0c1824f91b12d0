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
//! sub-step. L-stability damps the unresolved stiff modes (oil columns ≈ 160 Hz and the
//! direct-drive wrist ≈ 530 Hz, estimated from the linearised oil and joint springs)
//! instead of ringing on them.
//!
//! Why this method (measured by `examples/rk4_vs_ros2.rs`, paper run with hydraulics,
//! 0.01 s communication steps, against a 25 µs reference): explicit RK4 is unstable at
//! 1 ms and 2 ms steps and needs 0.5 ms (310 ms of compute); ROS2 at ≤ 5 ms sub-steps
//! stays within 0.37 µm of the reference in 25 ms. With 10 ms sub-steps the error grows to 1.25 µm, so 5 ms is
//! the default `solver.max_step`. The f_t term (t treated as a state) matters: without it
//! the stiff joints lag the moving set-point and the ideal-actuator run was 7.7 µm off.
//!
//! The Jacobian is frozen over [`crate::sim::JACOBIAN_REFRESH`] of simulated time (a
//! W-method keeps its order with any matrix), and the factorisation exploits the
//! arm/actuator block structure.
use crate::plant::{Jmat, Y};

pub const GAMMA: f64 = 1.0 + std::f64::consts::FRAC_1_SQRT_2;

type M5 = nalgebra::SMatrix<f64, 5, 5>;
type V5 = nalgebra::SVector<f64, 5>;
type V10 = nalgebra::SVector<f64, 10>;

/// W = I − γhA for one sub-step size h, factorised by its structure: the arm block
/// (q, q̇: 10 states) couples to each joint's actuator block (5 states) only through
/// that joint, so W = [[W11, W12], [W21, W22]] with W22 block-diagonal. We keep LU
/// factors of the five 5×5 blocks and of the 10×10 Schur complement
/// S = W11 − W12·W22⁻¹·W21; a solve then costs about a third of a dense 35×35 one.
pub struct Factored {
    blocks: [nalgebra::LU<f64, nalgebra::Const<5>, nalgebra::Const<5>>; 5],
    /// W12 (10×25).
    w12: nalgebra::SMatrix<f64, 10, 25>,
    /// W22⁻¹·W21 (25×10).
    h: nalgebra::SMatrix<f64, 25, 10>,
    schur: nalgebra::LU<f64, nalgebra::Const<10>, nalgebra::Const<10>>,
}

impl Factored {
    pub fn new(a: &Jmat, h: f64) -> Option<Factored> {
        let w = Jmat::identity() - a * (GAMMA * h);
        let w11 = w.fixed_view::<10, 10>(0, 0).into_owned();
        let w12 = w.fixed_view::<10, 25>(0, 10).into_owned();
        let w21 = w.fixed_view::<25, 10>(10, 0).into_owned();
        let mut blocks = Vec::with_capacity(5);
        let mut hm = nalgebra::SMatrix::<f64, 25, 10>::zeros();
        for j in 0..5 {
            let b: M5 = w.fixed_view::<5, 5>(10 + 5 * j, 10 + 5 * j).into_owned();
            // any coupling outside the block structure would be silently dropped: refuse it
            for r in 0..5 {
                for c in 0..25 {
                    if c / 5 != j && w[(10 + 5 * j + r, 10 + c)] != 0.0 {
                        return None;
                    }
                }
            }
            let lu = b.lu();
            if !lu.is_invertible() {
                return None;
            }
            for c in 0..10 {
                let col: V5 = w21.fixed_view::<5, 1>(5 * j, c).into_owned();
                let x = lu.solve(&col)?;
                hm.fixed_view_mut::<5, 1>(5 * j, c).copy_from(&x);
            }
            blocks.push(lu);
        }
        let schur = (w11 - w12 * hm).lu();
        if !schur.is_invertible() {
            return None;
        }
        Some(Factored {
            blocks: blocks.try_into().ok()?,
            w12,
            h: hm,
            schur,
        })
    }

    fn solve(&self, b: &Y) -> Y {
        let mut c = nalgebra::SVector::<f64, 25>::zeros();
        for j in 0..5 {
            let bj: V5 = b.fixed_rows::<5>(10 + 5 * j).into_owned();
            match self.blocks[j].solve(&bj) {
                Some(x) => c.fixed_rows_mut::<5>(5 * j).copy_from(&x),
                None => return Y::repeat(f64::NAN),
            }
        }
        let b1: V10 = b.fixed_rows::<10>(0).into_owned();
        let Some(x1) = self.schur.solve(&(b1 - self.w12 * c)) else {
            return Y::repeat(f64::NAN);
        };
        let x2 = c - self.h * x1;
        let mut x = Y::zeros();
        x.fixed_rows_mut::<10>(0).copy_from(&x1);
        x.fixed_rows_mut::<25>(10).copy_from(&x2);
        x
    }
}

/// One ROS2 sub-step from t to t + h. `f1` = f(t, y); `df_t` = h·∂f/∂t at (t, y), the
/// non-autonomous term (t treated as a state with its own Jacobian column), passed
/// already multiplied by h; `f(t, y)` evaluates the right-hand side.
pub fn ros2_step(
    w: &Factored,
    t: f64,
    h: f64,
    y: &Y,
    f1: &Y,
    df_t: &Y,
    mut f: impl FnMut(f64, &Y) -> Y,
) -> Y {
    let g = df_t * GAMMA;
    let k1 = w.solve(&(f1 + g));
    let y2 = y + k1 * h;
    let k2 = w.solve(&(f(t + h, &y2) - k1 * 2.0 - g));
    y + (k1 * 1.5 + k2 * 0.5) * h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn block_solve_equals_a_dense_solve() {
        // a matrix with the plant's structure: dense arm block, arm↔joint couplings
        let mut a = Jmat::zeros();
        let mut seed = 99u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for r in 0..10 {
            for c in 0..10 {
                a[(r, c)] = 100.0 * rnd();
            }
            for j in 0..5 {
                a[(r, 10 + 5 * j + 2)] = 50.0 * rnd();
                a[(r, 10 + 5 * j + 3)] = 50.0 * rnd();
            }
        }
        for j in 0..5 {
            for r in 0..5 {
                for c in 0..5 {
                    a[(10 + 5 * j + r, 10 + 5 * j + c)] = 300.0 * rnd();
                }
                a[(10 + 5 * j + r, j)] = 20.0 * rnd();
                a[(10 + 5 * j + r, 5 + j)] = 20.0 * rnd();
            }
        }
        let h = 5e-3;
        let f = Factored::new(&a, h).unwrap();
        let b = Y::from_fn(|i, _| (i as f64 * 0.37).sin());
        let dense = (Jmat::identity() - a * (GAMMA * h)).lu().solve(&b).unwrap();
        let x = f.solve(&b);
        assert!(
            (x - dense).amax() < 1e-12 * dense.amax().max(1.0),
            "{}",
            (x - dense).amax()
        );
        // a coupling outside the structure is refused, not dropped
        a[(12, 20)] = 1.0;
        assert!(Factored::new(&a, h).is_none());
    }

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
                y = ros2_step(&w, t, h, &y, &f1, &(ft * h), f);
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
