//! The paper's static study (Table 6, Fig 11, Fig 13) on the compliant statics.
//!
//! For each sample p along B → C: θ_d = IK(p); θ_cmd = θ_d + Δθ_comp (+ a teach-in
//! offset when calibrated); the arm settles at q = equilibrium(θ_cmd); the error is
//! e = FK(q) − p. Teach-in calibration at pose A records the joint offsets that put the
//! loaded TCP exactly on A and applies them along the whole line.
use crate::compensator::{compensation_angles, Compensation, CompensatorBelief};
use crate::dynamics::{gravity_from, tool_force_torque};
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
    let kin = forward(m, &qa);
    let needed =
        qa + (gravity_from(m, &kin) - tool_force_torque(&kin, &Vec3::zeros())).component_div(k);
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
            let phi3 = t2 + t3 - std::f64::consts::PI;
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

    #[test]
    fn table6_matches_the_reference_check_within_five_percent() {
        let m = Model::reference();
        let rows = table6(&m, 200).unwrap();
        let unc = rows[0].curve.max_abs();
        let paper = rows[2].curve.max_abs();
        let full = rows[3].curve.max_abs();
        let near = |got: f64, want: f64| (got - want).abs() <= 0.05 * want;
        assert!(near(unc[0] * 1e3, 0.631), "X {}", unc[0] * 1e3);
        assert!(near(unc[2] * 1e3, 1.641), "Z {}", unc[2] * 1e3);
        assert!(near(paper[2] * 1e3, 0.080), "paper Z {}", paper[2] * 1e3);
        assert!(full.iter().all(|e| e * 1e3 < 1e-6), "{full:?}");
        // teach-in at A: zero at A (mid-line), grows toward the ends, well below the sag
        let cal = &rows[1].curve;
        assert!(cal.error[100].norm() < 1e-12);
        assert!(cal.max_abs()[2] < 0.2 * unc[2]);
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
