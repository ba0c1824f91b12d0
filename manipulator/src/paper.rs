//! The paper's static study (Table 6, Fig 11, Fig 13) on the compliant statics.
//!
//! For each sample p along B → C: θ_d = IK(p); θ_cmd = θ_d + Δθ_comp (+ a teach-in
//! offset when calibrated); the arm settles at q = equilibrium(θ_cmd); the error is
//! e = FK(q) − p. Teach-in calibration at pose A records the joint offsets that put the
//! loaded TCP exactly on A and applies them along the whole line.
use crate::compensator::{compensation_angles, Compensation, CompensatorBelief};
use crate::dynamics::gravity_from;
use crate::kinematics::{forward, inverse};
use crate::robot::Model;
use crate::statics::compliant_equilibrium;
use crate::trajectory::{pose_a, PaperLine};
use crate::{Vec3, Vec5};

/// Errors along the line: distance from B (m) and TCP error (m).
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    pub distance: Vec<f64>,
    pub error: Vec<Vec3>,
}

impl Curve {
    /// max |e| per axis (m).
    pub fn max_abs(&self) -> [f64; 3] {
        let mut m = [0.0f64; 3];
        for e in &self.error {
            for i in 0..3 {
                m[i] = m[i].max(e[i].abs());
            }
        }
        m
    }
}

/// Joint offsets a teach-in at pose A records: the ones that put the loaded TCP on A
/// when added to the compensated command there.
pub fn teach_in_offsets(
    m: &Model,
    comp: Compensation,
    belief: &CompensatorBelief,
    k: &Vec5,
) -> Result<Vec5, String> {
    let qa = inverse(m, &pose_a()).map_err(|e| e.to_string())?;
    let theta_a = qa + compensation_angles(comp, belief, &qa, &Vec3::zeros());
    // with no tool force the loaded TCP is on A when the springs carry gravity there
    let needed = qa + gravity_from(m, &forward(m, &qa)).component_div(k);
    Ok(needed - theta_a)
}

/// The static TCP error along `line` at `samples + 1` evenly spaced points.
#[allow(clippy::too_many_arguments)]
pub fn static_errors(
    m: &Model,
    line: &PaperLine,
    comp: Compensation,
    belief: &CompensatorBelief,
    offsets: &Vec5,
    force: &Vec3,
    k: &Vec5,
    samples: usize,
) -> Result<Curve, String> {
    let mut c = Curve {
        distance: Vec::with_capacity(samples + 1),
        error: Vec::with_capacity(samples + 1),
    };
    let dir = (line.end - line.start) / line.length();
    for i in 0..=samples {
        let s = line.length() * i as f64 / samples as f64;
        let p = line.start + dir * s;
        let qd = inverse(m, &p).map_err(|e| e.to_string())?;
        let theta = qd + compensation_angles(comp, belief, &qd, force) + offsets;
        let q = compliant_equilibrium(m, &theta, force, k).map_err(|e| e.to_string())?;
        c.distance.push(s);
        c.error.push(forward(m, &q).tcp - p);
    }
    Ok(c)
}

/// η = (e_unc − e_comp)/e_unc per axis (%).
pub fn reduction(unc: [f64; 3], comp: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| {
        if unc[i] > 0.0 {
            100.0 * (unc[i] - comp[i]) / unc[i]
        } else {
            0.0
        }
    })
}

/// One row of Table 6.
#[derive(Debug, Clone)]
pub struct Row {
    pub label: &'static str,
    pub curve: Curve,
}

/// Table 6: uncompensated, uncompensated + teach-in at A, paper compensator, full.
pub fn table6(m: &Model, samples: usize) -> Result<Vec<Row>, String> {
    let line = PaperLine::default();
    let belief = CompensatorBelief::exact(&m.robot).map_err(|e| e.to_string())?;
    let k = m.robot.stiffness_nominal();
    let zero = Vec5::zeros();
    let f = Vec3::zeros();
    let calib = teach_in_offsets(m, Compensation::Off, &belief, &k)?;
    let cases: [(&'static str, Compensation, Vec5); 4] = [
        ("uncompensated, no calibration", Compensation::Off, zero),
        ("uncompensated, teach-in at A", Compensation::Off, calib),
        (
            "paper compensator (J2+J3, lumped)",
            Compensation::PaperLumped,
            zero,
        ),
        ("full compensator (all joints)", Compensation::Full, zero),
    ];
    cases
        .into_iter()
        .map(|(label, comp, off)| {
            Ok(Row {
                label,
                curve: static_errors(m, &line, comp, &belief, &off, &f, &k, samples)?,
            })
        })
        .collect()
}

/// Fig 11: τ2 and τ3 (N·m) over the J2 × J3 ranges with J1 = J4 = 0 and the drill
/// level; rows of (θ2, θ3, τ2, τ3) in rad and N·m.
pub fn torque_map(m: &Model, n2: usize, n3: usize) -> Vec<[f64; 4]> {
    let (j2, j3) = (&m.robot.joints[1], &m.robot.joints[2]);
    let mut out = Vec::with_capacity(n2 * n3);
    for i in 0..n2 {
        let t2 = j2.min + (j2.max - j2.min) * i as f64 / (n2 - 1).max(1) as f64;
        for j in 0..n3 {
            let t3 = j3.min + (j3.max - j3.min) * j as f64 / (n3 - 1).max(1) as f64;
            // the drill level: J5 = θ2 + θ3 − π
            let phi3 = t2 - (std::f64::consts::PI - t3);
            let q = Vec5::new(0.0, t2, t3, 0.0, phi3);
            let g = gravity_from(m, &forward(m, &q));
            out.push([t2, t3, g[1], g[2]]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reduction of each axis, and 0 where there was nothing to reduce.
    #[test]
    fn reduction_is_the_share_of_the_error_removed() {
        let r = reduction([2.0, 0.5, 0.0], [0.5, 0.75, 0.3]);
        assert_eq!(r, [75.0, -50.0, 0.0]);
    }

    /// The teach-in offsets put the loaded TCP on A (by the compliant statics, which share
    /// nothing with the offsets' formula); with the exact full compensator they vanish.
    #[test]
    fn teach_in_offsets_put_the_tcp_on_a() {
        let m = Model::reference();
        let belief = CompensatorBelief::exact(&m.robot).unwrap();
        let k = m.robot.stiffness_nominal();
        let qa = inverse(&m, &pose_a()).unwrap();
        for comp in [Compensation::Off, Compensation::PaperLumped] {
            let off = teach_in_offsets(&m, comp, &belief, &k).unwrap();
            let theta = qa + compensation_angles(comp, &belief, &qa, &Vec3::zeros()) + off;
            let q = compliant_equilibrium(&m, &theta, &Vec3::zeros(), &k).unwrap();
            let e = (forward(&m, &q).tcp - pose_a()).norm();
            assert!(e < 1e-9, "{comp:?}: {e:e} m off A");
            assert!(off.norm() > 1e-6, "{comp:?}");
        }
        let full = teach_in_offsets(&m, Compensation::Full, &belief, &k).unwrap();
        assert!(full.norm() < 1e-12, "{full}");
    }

    /// Fig 11's grid: n2 × n3 points from each joint's lower limit to its upper, J2 the
    /// slow index, and at each the gravity torques of the pose with the drill level.
    #[test]
    fn torque_map_spans_the_ranges_with_the_drill_level() {
        let m = Model::reference();
        let (j2, j3) = (&m.robot.joints[1], &m.robot.joints[2]);
        let map = torque_map(&m, 4, 3);
        assert_eq!(map.len(), 12);
        assert_eq!((map[0][0], map[0][1]), (j2.min, j3.min));
        assert!((map[11][0] - j2.max).abs() < 1e-15 && (map[11][1] - j3.max).abs() < 1e-15);
        assert!((map[1][1] - 0.5 * (j3.min + j3.max)).abs() < 1e-12);
        assert!((map[3][0] - (j2.min + (j2.max - j2.min) / 3.0)).abs() < 1e-12);
        for row in &map {
            let q = Vec5::new(
                0.0,
                row[0],
                row[1],
                0.0,
                row[0] + row[1] - std::f64::consts::PI,
            );
            let k = forward(&m, &q);
            // the drill (the TCP frame's x axis) stays horizontal
            assert!(k.rot[4].column(0).z.abs() < 1e-12, "{row:?}");
            let g = gravity_from(&m, &k);
            assert!((row[2] - g[1]).abs() < 1e-9 && (row[3] - g[2]).abs() < 1e-9);
        }
        assert_eq!(torque_map(&m, 1, 1).len(), 1);
    }

    #[test]
    fn table6_reproduces_the_quoted_and_the_papers_figures() {
        let m = Model::reference();
        let rows = table6(&m, 200).unwrap();
        let unc = rows[0].curve.max_abs();
        let paper = rows[2].curve.max_abs();
        let full = rows[3].curve.max_abs();
        // the figures docs/paper.md and the README quote, to their printed digits
        let printed = |got: f64, want: f64| (got * 1e3 - want).abs() <= 0.0005;
        assert!(printed(unc[0], 0.631), "X {}", unc[0] * 1e3);
        assert!(printed(unc[2], 1.641), "Z {}", unc[2] * 1e3);
        assert!(printed(paper[2], 0.080), "paper Z {}", paper[2] * 1e3);
        // the paper's own figures (X ≈ 0.598, Z ≈ 1.557, compensated Z 0.0803 mm) within 6 %
        let near = |got: f64, want: f64| (got * 1e3 - want).abs() <= 0.06 * want;
        assert!(near(unc[0], 0.598) && near(unc[2], 1.557) && near(paper[2], 0.0803));
        assert!(full.iter().all(|e| e * 1e3 < 1e-6), "{full:?}");
        // teach-in at A: zero at A (mid-line), grows toward the ends, well below the sag
        let cal = &rows[1].curve;
        assert!(cal.error[100].norm() < 1e-12);
        assert!(cal.max_abs()[2] < 0.2 * unc[2]);
    }

    /// The equilibrium as the minimum of the total potential energy
    /// W(q) = ½ Σ k_i (θ_i − q_i)² + V(q), by Newton's method on central differences of
    /// `potential_energy` alone: no analytic gravity, no fixed-point iteration.
    fn energy_minimum(m: &Model, theta: &Vec5, k: &Vec5) -> Vec5 {
        use crate::dynamics::potential_energy;
        use crate::Mat5;
        let v = |q: &Vec5| potential_energy(m, q);
        let e = |i: usize| Vec5::from_fn(|r, _| if r == i { 1.0 } else { 0.0 });
        let (hg, hh) = (1e-5, 1e-4);
        let mut q = *theta;
        for _ in 0..30 {
            let grad = Vec5::from_fn(|i, _| {
                k[i] * (q[i] - theta[i]) + (v(&(q + e(i) * hg)) - v(&(q - e(i) * hg))) / (2.0 * hg)
            });
            let hess = Mat5::from_fn(|i, j| {
                let (a, b) = (e(i) * hh, e(j) * hh);
                let d2 = (v(&(q + a + b)) - v(&(q + a - b)) - v(&(q - a + b)) + v(&(q - a - b)))
                    / (4.0 * hh * hh);
                d2 + if i == j { k[i] } else { 0.0 }
            });
            let step = hess.lu().solve(&grad).unwrap();
            q -= step;
            if step.amax() < 1e-14 {
                break;
            }
        }
        q
    }

    #[test]
    fn uncompensated_sag_along_the_line_is_the_potential_energy_minimum() {
        let m = Model::reference();
        let k = m.robot.stiffness_nominal();
        let line = PaperLine::default();
        let samples = 40;
        let rows = table6(&m, samples).unwrap();
        let unc = &rows[0].curve;
        let dir = (line.end - line.start) / line.length();
        let mut worst_z = 0.0f64;
        for i in 0..=samples {
            let p = line.start + dir * (line.length() * i as f64 / samples as f64);
            let theta = inverse(&m, &p).unwrap();
            let e = forward(&m, &energy_minimum(&m, &theta, &k)).tcp - p;
            assert!(
                (e - unc.error[i]).amax() < 1e-9,
                "sample {i}: {e} vs {}",
                unc.error[i]
            );
            worst_z = worst_z.max(e.z.abs());
        }
        // the sag is millimetres, not a rounding error, and the line's worst Z is the quoted one
        assert!((worst_z * 1e3 - 1.641).abs() < 0.002, "{}", worst_z * 1e3);
    }

    #[test]
    fn statics_agree_with_a_long_dynamic_settle() {
        // Integrate M q̈ = K(θ − q) − D q̇ − g(q) with heavy damping until it settles.
        use crate::dynamics::{mass_matrix_from, rnea};
        let m = Model::reference();
        let theta = inverse(&m, &pose_a()).unwrap();
        let k = m.robot.stiffness_nominal();
        let qs = compliant_equilibrium(&m, &theta, &Vec3::zeros(), &k).unwrap();
        let mut q = theta;
        let mut qd = Vec5::zeros();
        let h = 2e-4;
        for _ in 0..40000 {
            let kin = forward(&m, &q);
            let mm = mass_matrix_from(&m, &kin);
            let damping = mm * 400.0; // ζ ≈ 1 for the ~100 Hz joint modes
            let bias = rnea(&m, &q, &qd, &Vec5::zeros(), true);
            let tau = (theta - q).component_mul(&k) - damping * qd - bias;
            let qdd = mm.cholesky().unwrap().solve(&tau);
            qd += qdd * h;
            q += qd * h;
        }
        assert!((q - qs).amax() < 1e-10, "{}", (q - qs).amax());
    }
}
