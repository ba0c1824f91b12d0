//! The linear algebra of the integrator inside doStep: W = I − hγ·A for the plant's
//! approximate Jacobian A, factorised by its block structure. The method and the step
//! control live in the `integrator` crate (ROS34PW2 by default); see `crate::sim`.
use crate::plant::{Jmat, BLOCK, EN, NY, Y};

/// States of the five joint blocks together.
const NA: usize = 5 * BLOCK;
type MB = nalgebra::SMatrix<f64, BLOCK, BLOCK>;
type VB = nalgebra::SVector<f64, BLOCK>;
type V10 = nalgebra::SVector<f64, 10>;

/// W = I − hγ·A for one value of hγ, factorised by its structure (the energy integrals at the
/// end are an identity block): the arm block
/// (q, q̇: 10 states) couples to each joint's block (actuator and servo, `BLOCK` states)
/// only through that joint, so W = [[W11, W12], [W21, W22]] with W22 block-diagonal. We
/// keep LU factors of the five joint blocks and of the 10×10 Schur complement
/// S = W11 − W12·W22⁻¹·W21; a solve then costs about a third of a dense one.
pub struct Factored {
    blocks: [nalgebra::LU<f64, nalgebra::Const<BLOCK>, nalgebra::Const<BLOCK>>; 5],
    /// W12 (10×NA).
    w12: nalgebra::SMatrix<f64, 10, NA>,
    /// W22⁻¹·W21 (NA×10).
    h: nalgebra::SMatrix<f64, NA, 10>,
    schur: nalgebra::LU<f64, nalgebra::Const<10>, nalgebra::Const<10>>,
}

impl Factored {
    pub fn new(a: &Jmat, h_gamma: f64) -> Option<Factored> {
        let w = Jmat::identity() - a * h_gamma;
        // the energy integrals: nothing depends on them and their rows are left out of the
        // Jacobian, so W is the identity there; refuse anything else rather than drop it
        for r in 0..NY {
            for c in EN..NY {
                if w[(r, c)] != if r == c { 1.0 } else { 0.0 } {
                    return None;
                }
            }
        }
        for r in EN..NY {
            if (0..EN).any(|c| w[(r, c)] != 0.0) {
                return None;
            }
        }
        let w11 = w.fixed_view::<10, 10>(0, 0).into_owned();
        let w12 = w.fixed_view::<10, NA>(0, 10).into_owned();
        let w21 = w.fixed_view::<NA, 10>(10, 0).into_owned();
        let mut blocks = Vec::with_capacity(5);
        let mut hm = nalgebra::SMatrix::<f64, NA, 10>::zeros();
        for j in 0..5 {
            let o = 10 + BLOCK * j;
            let b: MB = w.fixed_view::<BLOCK, BLOCK>(o, o).into_owned();
            // any coupling outside the block structure would be silently dropped: refuse it
            for r in 0..BLOCK {
                for c in 0..NA {
                    if c / BLOCK != j && w[(o + r, 10 + c)] != 0.0 {
                        return None;
                    }
                }
            }
            let lu = b.lu();
            if !lu.is_invertible() {
                return None;
            }
            for c in 0..10 {
                let col: VB = w21.fixed_view::<BLOCK, 1>(BLOCK * j, c).into_owned();
                let x = lu.solve(&col)?;
                hm.fixed_view_mut::<BLOCK, 1>(BLOCK * j, c).copy_from(&x);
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

    pub fn solve(&self, b: &Y) -> Y {
        let mut c = nalgebra::SVector::<f64, NA>::zeros();
        for j in 0..5 {
            let bj: VB = b.fixed_rows::<BLOCK>(10 + BLOCK * j).into_owned();
            match self.blocks[j].solve(&bj) {
                Some(x) => c.fixed_rows_mut::<BLOCK>(BLOCK * j).copy_from(&x),
                None => return Y::repeat(f64::NAN),
            }
        }
        let b1: V10 = b.fixed_rows::<10>(0).into_owned();
        let Some(x1) = self.schur.solve(&(b1 - self.w12 * c)) else {
            return Y::repeat(f64::NAN);
        };
        let x2 = c - self.h * x1;
        let mut x = *b; // the energy integrals: W = I
        x.fixed_rows_mut::<10>(0).copy_from(&x1);
        x.fixed_rows_mut::<NA>(10).copy_from(&x2);
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn block_solve_equals_a_dense_solve() {
        // a matrix with the plant's structure: dense arm block, arm↔joint couplings
        let mut a = Jmat::zeros();
        let mut seed = 99u64;
        let mut rnd = || manipulator::lcg(&mut seed) - 0.5;
        for r in 0..10 {
            for c in 0..10 {
                a[(r, c)] = 100.0 * rnd();
            }
            for j in 0..5 {
                a[(r, 10 + BLOCK * j + 3)] = 50.0 * rnd();
                a[(r, 10 + BLOCK * j + 4)] = 50.0 * rnd();
            }
        }
        for j in 0..5 {
            for r in 0..BLOCK {
                for c in 0..BLOCK {
                    a[(10 + BLOCK * j + r, 10 + BLOCK * j + c)] = 300.0 * rnd();
                }
                a[(10 + BLOCK * j + r, j)] = 20.0 * rnd();
                a[(10 + BLOCK * j + r, 5 + j)] = 20.0 * rnd();
            }
        }
        let h = 5e-3 * 0.435_866_521_508_459;
        let f = Factored::new(&a, h).unwrap();
        let b = Y::from_fn(|i, _| (i as f64 * 0.37).sin());
        let dense = (Jmat::identity() - a * h).lu().solve(&b).unwrap();
        let x = f.solve(&b);
        assert!(
            (x - dense).amax() < 1e-12 * dense.amax().max(1.0),
            "{}",
            (x - dense).amax()
        );
        // a coupling outside the structure is refused, not dropped
        a[(12, 10 + 2 * BLOCK + 1)] = 1.0;
        assert!(Factored::new(&a, h).is_none());
    }
}
