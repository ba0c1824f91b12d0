//! Rosenbrock-W tableaus in the standard (α, Γ, b, b̂) form and their transformation to
//! the form that needs no matrix–vector product with the Jacobian.
//!
//! A Rosenbrock-W step of an s-stage method for y' = f(t, y) with an arbitrary matrix A
//! (the problem's Jacobian, exact, approximate or stale) is (Hairer & Wanner, *Solving
//! Ordinary Differential Equations II*, 2nd ed., Springer 1996, §IV.7, eq. (7.4)):
//!
//! ```text
//! k_i = h·f(t + α_i·h, y + Σ_{j<i} α_ij·k_j) + h·A·Σ_{j≤i} γ_ij·k_j + γ_i·h²·f_t
//! y₁  = y + Σ b_j·k_j          (order p)
//! ŷ₁  = y + Σ b̂_j·k_j          (embedded, order p − 1: the error estimate is y₁ − ŷ₁)
//! α_i = Σ_{j<i} α_ij,  γ_i = Σ_{j≤i} γ_ij,  γ_ii = γ
//! ```
//! With U = Γ·k the stages become linear systems with one matrix W = I − hγA
//! (eq. (7.4'), the form implemented in [`crate::Integrator`]):
//!
//! ```text
//! (I/(hγ) − A)·U_i = f(t + α_i·h, y + Σ_{j<i} a_ij·U_j) + Σ_{j<i} (c_ij/h)·U_j + γ_i·h·f_t
//! y₁ = y + Σ m_j·U_j,   y₁ − ŷ₁ = Σ e_j·U_j
//! a = α·Γ⁻¹,  c = diag(1/γ) − Γ⁻¹,  m = bᵀ·Γ⁻¹,  e = (b − b̂)ᵀ·Γ⁻¹
//! ```
//! A *W-method* satisfies its order conditions for every A, so the Jacobian may be
//! approximate and kept over many steps, and the time column of A (the f_t term) may be
//! any fixed vector over a step, zero included.

// The coefficients are written with every digit the sources print.
#![allow(clippy::excessive_precision)]

/// An s-stage Rosenbrock-W method with an embedded solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tableau<const S: usize> {
    pub name: &'static str,
    /// Order of the solution y₁ (the embedded one has order − 1).
    pub order: u32,
    /// The diagonal γ_ii = γ.
    pub gamma: f64,
    /// α_ij, strictly lower triangular.
    pub alpha: [[f64; S]; S],
    /// γ_ij below the diagonal (the diagonal is `gamma`).
    pub gamma_ij: [[f64; S]; S],
    pub b: [f64; S],
    pub b_hat: [f64; S],
    /// Where the coefficients come from.
    pub source: &'static str,
}

/// ROS34PW2 of Rang & Angermann: 4 stages, order 3 with an embedded order-2 solution,
/// a W-method (order 3 for any A), L-stable and stiffly accurate (y₁ is the last
/// stage's value, so stiff components are damped to their quasi-steady state).
pub const ROS34PW2: Tableau<4> = Tableau {
    name: "ROS34PW2",
    order: 3,
    gamma: 4.358_665_215_084_590e-1,
    alpha: [
        [0.0, 0.0, 0.0, 0.0],
        [8.717_330_430_169_180_1e-1, 0.0, 0.0, 0.0],
        [8.445_706_001_536_942_3e-1, -1.129_906_423_648_418_5e-1, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ],
    gamma_ij: [
        [0.0, 0.0, 0.0, 0.0],
        [-8.717_330_430_169_180_1e-1, 0.0, 0.0, 0.0],
        [-9.033_805_701_304_408_2e-1, 5.418_067_238_809_532_6e-2, 0.0, 0.0],
        [
            2.421_238_070_609_534_6e-1,
            -1.223_250_583_904_514_7,
            5.452_602_553_351_021_4e-1,
            0.0,
        ],
    ],
    b: [
        2.421_238_070_609_534_6e-1,
        -1.223_250_583_904_514_7,
        1.545_260_255_335_102_0,
        4.358_665_215_084_590e-1,
    ],
    b_hat: [
        3.781_090_314_581_936_9e-1,
        -9.604_229_221_242_317_8e-2,
        0.5,
        2.179_332_607_542_295_0e-1,
    ],
    source: "J. Rang, L. Angermann, New Rosenbrock W-methods of order 3 for partial differential algebraic equations of index 1, BIT Numer. Math. 45 (2005) 761-787, Table 4.2",
};

/// ROS2 of Verwer et al.: 2 stages, order 2 for any A, L-stable, γ = 1 + 1/√2; the
/// embedded solution is the linearly implicit Euler step y + h·k₁ (order 1).
pub const ROS2: Tableau<2> = Tableau {
    name: "ROS2",
    order: 2,
    gamma: 1.0 + std::f64::consts::FRAC_1_SQRT_2,
    alpha: [[0.0, 0.0], [1.0, 0.0]],
    gamma_ij: [
        [0.0, 0.0],
        [-2.0 * (1.0 + std::f64::consts::FRAC_1_SQRT_2), 0.0],
    ],
    b: [0.5, 0.5],
    b_hat: [1.0, 0.0],
    source: "J.G. Verwer, E.J. Spee, J.G. Blom, W. Hundsdorfer, A second-order Rosenbrock method applied to photochemical dispersion problems, SIAM J. Sci. Comput. 20 (1999) 1456-1480",
};

/// The coefficients of the implemented form (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transformed<const S: usize> {
    pub gamma: f64,
    pub a: [[f64; S]; S],
    pub c: [[f64; S]; S],
    pub m: [f64; S],
    pub e: [f64; S],
    /// α_i: stage i is evaluated at t + α_i·h.
    pub alpha_sum: [f64; S],
    /// γ_i: the weight of h·f_t in stage i.
    pub gamma_sum: [f64; S],
    /// Order of the error estimate's leading term minus one (the embedded order).
    pub embedded_order: u32,
}

impl<const S: usize> Tableau<S> {
    /// Γ⁻¹ of the lower-triangular Γ by forward substitution.
    fn gamma_inverse(&self) -> [[f64; S]; S] {
        let g = |i: usize, j: usize| {
            if i == j {
                self.gamma
            } else {
                self.gamma_ij[i][j]
            }
        };
        let mut inv = [[0.0; S]; S];
        for col in 0..S {
            for i in col..S {
                let mut s = if i == col { 1.0 } else { 0.0 };
                for (k, row) in inv.iter().enumerate().take(i).skip(col) {
                    s -= g(i, k) * row[col];
                }
                inv[i][col] = s / g(i, i);
            }
        }
        inv
    }

    pub fn transformed(&self) -> Transformed<S> {
        let gi = self.gamma_inverse();
        let mut a = [[0.0; S]; S];
        let mut c = [[0.0; S]; S];
        let mut m = [0.0; S];
        let mut e = [0.0; S];
        let mut alpha_sum = [0.0; S];
        let mut gamma_sum = [0.0; S];
        for i in 0..S {
            for j in 0..i {
                a[i][j] = (j..i).map(|k| self.alpha[i][k] * gi[k][j]).sum();
                c[i][j] = -gi[i][j];
                alpha_sum[i] += self.alpha[i][j];
                gamma_sum[i] += self.gamma_ij[i][j];
            }
            gamma_sum[i] += self.gamma;
            m[i] = (i..S).map(|k| self.b[k] * gi[k][i]).sum();
            e[i] = (i..S).map(|k| (self.b[k] - self.b_hat[k]) * gi[k][i]).sum();
        }
        Transformed {
            gamma: self.gamma,
            a,
            c,
            m,
            e,
            alpha_sum,
            gamma_sum,
            embedded_order: self.order - 1,
        }
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_method_is_one_order_lower() {
        assert_eq!(ROS34PW2.transformed().embedded_order, 2);
        assert_eq!(ROS2.transformed().embedded_order, 1);
    }

    #[test]
    fn gamma_inverse_is_an_inverse() {
        let t = ROS34PW2;
        let gi = t.gamma_inverse();
        for i in 0..4 {
            for j in 0..4 {
                let gij = |i: usize, k: usize| {
                    if i == k {
                        t.gamma
                    } else if k < i {
                        t.gamma_ij[i][k]
                    } else {
                        0.0
                    }
                };
                let p: f64 = (0..4).map(|k| gij(i, k) * gi[k][j]).sum();
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((p - want).abs() < 1e-14, "({i},{j}) {p}");
            }
        }
    }

    #[test]
    fn ros34pw2_is_stiffly_accurate_and_consistent() {
        // b_i = α_si + γ_si: y₁ is the last stage's argument plus U_s, so m = a_s + e_s
        let t = ROS34PW2;
        for j in 0..3 {
            assert!((t.b[j] - (t.alpha[3][j] + t.gamma_ij[3][j])).abs() < 1e-15);
        }
        assert_eq!(t.b[3], t.gamma);
        let tr = t.transformed();
        for j in 0..3 {
            assert!((tr.m[j] - tr.a[3][j]).abs() < 1e-13, "{j}");
        }
        assert!((tr.m[3] - 1.0).abs() < 1e-14);
        // Σb = Σb̂ = 1 (order 1 of both solutions); α_4 = 1
        assert!((t.b.iter().sum::<f64>() - 1.0).abs() < 1e-14);
        assert!((t.b_hat.iter().sum::<f64>() - 1.0).abs() < 1e-14);
        assert_eq!(tr.alpha_sum[3], 1.0);
        // order 2 of the W-method for any A: Σ b_j (α_j + γ_j... ) written as
        // Σ b_j β_j = 1/2 − γ with β_j = Σ_k (α_jk + γ_jk) (Hairer–Wanner Table 7.1)
        let beta: Vec<f64> = (0..4)
            .map(|j| (0..j).map(|k| t.alpha[j][k] + t.gamma_ij[j][k]).sum())
            .collect();
        let s: f64 = (0..4).map(|j| t.b[j] * beta[j]).sum();
        assert!((s - (0.5 - t.gamma)).abs() < 1e-13, "{s}");
        let s_hat: f64 = (0..4).map(|j| t.b_hat[j] * beta[j]).sum();
        assert!((s_hat - (0.5 - t.gamma)).abs() < 1e-13, "{s_hat}");
    }

    #[test]
    fn ros2_transformed_form_is_verwers() {
        // (I − γhA)k1 = f(y); (I − γhA)k2 = f(y + h k1) − 2k1; y1 = y + h(3/2 k1 + 1/2 k2)
        // with U_i = hγ·k_i: a21 = 1/γ, c21 = −2/γ, m = (3/2, 1/2)/γ, e = (1/2, 1/2)/γ
        let tr = ROS2.transformed();
        let g = ROS2.gamma;
        assert!((tr.a[1][0] - 1.0 / g).abs() < 1e-15);
        assert!((tr.c[1][0] + 2.0 / g).abs() < 1e-15);
        assert!((tr.m[0] - 1.5 / g).abs() < 1e-15);
        assert!((tr.m[1] - 0.5 / g).abs() < 1e-15);
        assert!((tr.e[0] - 0.5 / g).abs() < 1e-15);
        assert!((tr.e[1] - 0.5 / g).abs() < 1e-15);
        assert!((tr.gamma_sum[1] + g).abs() < 1e-15);
    }
}
