//! The eigenvalues of a real square matrix in pieces of bounded work: the reduction to upper
//! Hessenberg form by stabilised elimination, one column a piece, then the Francis
//! double-shift QR iteration on the Hessenberg matrix without its Schur vectors, one sweep
//! or one deflation a piece (the classical EISPACK `elmhes` + `hqr` pair, as in Wilkinson &
//! Reinsch, *Handbook for Automatic Computation* II, 1971). A step of the integrator can then
//! spend a few microseconds on an analysis instead of one step spending a whole one.
//!
//! Deterministic: the same matrix gives the same eigenvalues, however the work is split.

/// Where an analysis stands.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Stage {
    /// Eliminating below the subdiagonal of this column.
    Hessenberg(usize),
    /// QR iteration on the active block ending at row `nn`; `its` sweeps on it so far; `t`
    /// the accumulated exceptional shift.
    Qr {
        nn: isize,
        its: u32,
        t: f64,
    },
    Done,
    /// The iteration did not converge within its sweep limit.
    Failed,
}

/// Sweeps allowed on one eigenvalue (or pair) before the analysis gives up.
pub const MAX_SWEEPS: u32 = 60;

/// An eigenvalue computation of an N×N matrix in progress.
#[derive(Debug, Clone)]
pub struct Eigen<const N: usize> {
    a: Box<[[f64; N]; N]>,
    wr: [f64; N],
    wi: [f64; N],
    stage: Stage,
    anorm: f64,
    /// Pieces of work done so far.
    pub pieces: u32,
}

impl<const N: usize> Eigen<N> {
    /// Starts the analysis of `m` (row-major accessor `m(i, j)`).
    pub fn new(m: impl Fn(usize, usize) -> f64) -> Self {
        let mut a = Box::new([[0.0; N]; N]);
        for (i, row) in a.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = m(i, j);
            }
        }
        let mut e = Eigen {
            a,
            wr: [0.0; N],
            wi: [0.0; N],
            stage: if N > 2 {
                Stage::Hessenberg(1)
            } else {
                Stage::Qr {
                    nn: N as isize - 1,
                    its: 0,
                    t: 0.0,
                }
            },
            anorm: 0.0,
            pieces: 0,
        };
        if N <= 2 {
            e.start_qr();
        }
        e
    }

    /// Whether the analysis has finished (converged or failed).
    pub fn finished(&self) -> bool {
        matches!(self.stage, Stage::Done | Stage::Failed)
    }

    /// The eigenvalues (re, im) once converged; `None` while running or after a failure.
    pub fn eigenvalues(&self) -> Option<impl Iterator<Item = (f64, f64)> + '_> {
        (self.stage == Stage::Done).then(|| self.wr.iter().copied().zip(self.wi.iter().copied()))
    }

    /// Does at most `pieces` pieces of work; returns whether the analysis has finished.
    pub fn advance(&mut self, pieces: u32) -> bool {
        for _ in 0..pieces {
            if self.finished() {
                break;
            }
            self.piece();
            self.pieces += 1;
        }
        self.finished()
    }

    /// The analysis to its end.
    pub fn finish(&mut self) {
        while !self.advance(u32::MAX) {}
    }

    fn piece(&mut self) {
        match self.stage {
            Stage::Hessenberg(m) => {
                self.eliminate(m);
                self.stage = if m + 1 < N - 1 {
                    Stage::Hessenberg(m + 1)
                } else {
                    self.start_qr();
                    Stage::Qr {
                        nn: N as isize - 1,
                        its: 0,
                        t: 0.0,
                    }
                };
            }
            Stage::Qr { nn, its, t } => self.stage = self.qr_piece(nn, its, t),
            Stage::Done | Stage::Failed => {}
        }
    }

    /// Gaussian elimination with the largest pivot below the subdiagonal of column m − 1,
    /// as a similarity transform (the multipliers are applied to the columns too).
    fn eliminate(&mut self, m: usize) {
        let a = &mut self.a;
        let mut x = 0.0;
        let mut i = m;
        for (j, row) in a.iter().enumerate().skip(m) {
            if row[m - 1].abs() > f64::abs(x) {
                x = row[m - 1];
                i = j;
            }
        }
        if i != m {
            a.swap(i, m);
            for row in a.iter_mut() {
                row.swap(i, m);
            }
        }
        if x != 0.0 {
            for i in m + 1..N {
                let y = a[i][m - 1] / x;
                if y != 0.0 {
                    a[i][m - 1] = 0.0;
                    let (top, bottom) = a.split_at_mut(i);
                    let (pivot, row) = (&top[m], &mut bottom[0]);
                    for j in m..N {
                        row[j] -= y * pivot[j];
                    }
                    for row in a.iter_mut() {
                        row[m] += y * row[i];
                    }
                }
            }
        }
    }

    fn start_qr(&mut self) {
        let a = &mut self.a;
        for (i, row) in a.iter_mut().enumerate() {
            for x in row.iter_mut().take(i.saturating_sub(1)) {
                *x = 0.0;
            }
        }
        self.anorm = a
            .iter()
            .enumerate()
            .map(|(i, row)| {
                row[i.saturating_sub(1)..]
                    .iter()
                    .map(|x| x.abs())
                    .sum::<f64>()
            })
            .sum();
    }

    /// One deflation or one double-shift sweep on the active block [l, nn].
    fn qr_piece(&mut self, nn: isize, its: u32, mut t: f64) -> Stage {
        if nn < 0 {
            return Stage::Done;
        }
        let a = &mut self.a;
        let n = nn as usize;
        // the smallest l with a negligible subdiagonal element a[l][l−1]
        let mut l = n;
        while l >= 1 {
            let mut s = a[l - 1][l - 1].abs() + a[l][l].abs();
            if s == 0.0 {
                s = self.anorm;
            }
            if a[l][l - 1].abs() + s == s {
                a[l][l - 1] = 0.0;
                break;
            }
            l -= 1;
        }
        let mut x = a[n][n];
        if l == n {
            // one real root
            self.wr[n] = x + t;
            self.wi[n] = 0.0;
            return Stage::Qr {
                nn: nn - 1,
                its: 0,
                t,
            };
        }
        let mut y = a[n - 1][n - 1];
        let mut w = a[n][n - 1] * a[n - 1][n];
        if l == n - 1 {
            // two roots of the trailing 2×2
            let p = 0.5 * (y - x);
            let q = p * p + w;
            let mut z = q.abs().sqrt();
            x += t;
            if q >= 0.0 {
                z = p + z.copysign(p);
                self.wr[n - 1] = x + z;
                self.wr[n] = if z != 0.0 { x - w / z } else { x + z };
                self.wi[n - 1] = 0.0;
                self.wi[n] = 0.0;
            } else {
                self.wr[n - 1] = x + p;
                self.wr[n] = x + p;
                self.wi[n - 1] = -z;
                self.wi[n] = z;
            }
            return Stage::Qr {
                nn: nn - 2,
                its: 0,
                t,
            };
        }
        if its >= MAX_SWEEPS {
            return Stage::Failed;
        }
        if its == 10 || its == 20 || its == 40 {
            // an exceptional shift
            t += x;
            for (i, row) in a.iter_mut().enumerate().take(n + 1) {
                row[i] -= x;
            }
            let s = a[n][n - 1].abs() + a[n - 1][n - 2].abs();
            x = 0.75 * s;
            y = x;
            w = -0.4375 * s * s;
        }
        // two consecutive small subdiagonal elements: where the sweep starts
        let mut m = n - 2;
        let (mut p, mut q, mut r);
        loop {
            let z = a[m][m];
            let r0 = x - z;
            let s0 = y - z;
            p = (r0 * s0 - w) / a[m + 1][m] + a[m][m + 1];
            q = a[m + 1][m + 1] - z - r0 - s0;
            r = a[m + 2][m + 1];
            let s = p.abs() + q.abs() + r.abs();
            p /= s;
            q /= s;
            r /= s;
            if m == l {
                break;
            }
            let u = a[m][m - 1].abs() * (q.abs() + r.abs());
            let v = p.abs() * (a[m - 1][m - 1].abs() + z.abs() + a[m + 1][m + 1].abs());
            if u + v == v {
                break;
            }
            m -= 1;
        }
        for i in m + 2..=n {
            a[i][i - 2] = 0.0;
            if i != m + 2 {
                a[i][i - 3] = 0.0;
            }
        }
        // the double QR step on rows and columns l..=n
        let mut k = m;
        while k < n {
            if k != m {
                p = a[k][k - 1];
                q = a[k + 1][k - 1];
                r = if k + 1 != n { a[k + 2][k - 1] } else { 0.0 };
                x = p.abs() + q.abs() + r.abs();
                if x != 0.0 {
                    p /= x;
                    q /= x;
                    r /= x;
                }
            }
            let s = (p * p + q * q + r * r).sqrt().copysign(p);
            if s != 0.0 {
                if k == m {
                    if l != m {
                        a[k][k - 1] = -a[k][k - 1];
                    }
                } else {
                    a[k][k - 1] = -s * x;
                }
                p += s;
                x = p / s;
                y = q / s;
                let z = r / s;
                q /= p;
                r /= p;
                for j in k..=n {
                    let mut pp = a[k][j] + q * a[k + 1][j];
                    if k + 1 != n {
                        pp += r * a[k + 2][j];
                        a[k + 2][j] -= pp * z;
                    }
                    a[k + 1][j] -= pp * y;
                    a[k][j] -= pp * x;
                }
                let mmin = n.min(k + 3);
                for row in a.iter_mut().take(mmin + 1).skip(l) {
                    let mut pp = x * row[k] + y * row[k + 1];
                    if k + 1 != n {
                        pp += z * row[k + 2];
                        row[k + 2] -= pp * r;
                    }
                    row[k + 1] -= pp * q;
                    row[k] -= pp;
                }
            }
            k += 1;
        }
        Stage::Qr {
            nn,
            its: its + 1,
            t,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sorted(mut v: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
        v.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        v
    }

    fn check<const N: usize>(m: &nalgebra::SMatrix<f64, N, N>, pieces: u32) {
        let mut e = Eigen::<N>::new(|i, j| m[(i, j)]);
        let mut calls = 0;
        while !e.advance(pieces) {
            calls += 1;
            assert!(calls < 100_000);
        }
        let mine = sorted(e.eigenvalues().expect("converged").collect());
        let schur = nalgebra::Schur::new(nalgebra::DMatrix::from_fn(N, N, |i, j| m[(i, j)]));
        let theirs = sorted(
            schur
                .complex_eigenvalues()
                .iter()
                .map(|c| (c.re, c.im))
                .collect(),
        );
        let scale = m.norm();
        for (a, b) in mine.iter().zip(&theirs) {
            assert!(
                (a.0 - b.0).abs() + (a.1 - b.1).abs() <= 1e-9 * scale,
                "{a:?} vs {b:?} (of {mine:?} / {theirs:?})"
            );
        }
    }

    #[test]
    fn the_eigenvalues_are_those_of_nalgebras_schur_decomposition_however_the_work_is_split() {
        // seeded random matrices: real and complex pairs, of several scales
        let mut s = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for scale in [1e-3, 1.0, 1e6] {
            let m = nalgebra::SMatrix::<f64, 40, 40>::from_fn(|_, _| scale * next());
            for pieces in [1, 7, u32::MAX] {
                check(&m, pieces);
            }
        }
        // a stiff, badly scaled one: a chain of fast and slow modes
        let m = nalgebra::SMatrix::<f64, 12, 12>::from_fn(|i, j| {
            if i == j {
                -(10f64).powi(i as i32 % 7)
            } else if j == i + 1 {
                3.0
            } else if i == j + 1 {
                -2.0
            } else {
                0.0
            }
        });
        check(&m, 3);
        // known roots: a rotation block and a real pair
        let m = nalgebra::Matrix4::new(
            0.0, -2.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -3.0,
        );
        let mut e = Eigen::<4>::new(|i, j| m[(i, j)]);
        e.finish();
        let got = sorted(e.eigenvalues().unwrap().collect());
        let want = [(-3.0, 0.0), (0.0, -2.0), (0.0, 2.0), (1.0, 0.0)];
        for (g, w) in got.iter().zip(&want) {
            assert!((g.0 - w.0).abs() + (g.1 - w.1).abs() < 1e-12, "{got:?}");
        }
    }
}
