//! Rigid-body terms of the arm: potential energy, generalised gravity, RNEA, the mass
//! matrix and the joint torques of a force at the tool.
//!
//! Sign convention: `M(q)q̈ + C(q,q̇)q̇ + g(q) = τ`, with `g = ∂V/∂q` the torque each
//! joint must deliver to hold the arm (V = Σ m·g0·z_com).
use crate::kinematics::{forward, Kinematics};
use crate::robot::Model;
use crate::{Mat5, Vec3, Vec5};

/// World positions of the five body centres of mass.
pub fn body_coms(m: &Model, k: &Kinematics) -> [Vec3; 5] {
    std::array::from_fn(|b| k.pos[b] + k.rot[b] * m.bodies[b].com)
}

/// Potential energy V(q) = Σ m_b·g0·z_b (J).
pub fn potential_energy(m: &Model, q: &Vec5) -> f64 {
    potential_energy_from(m, &forward(m, q))
}

/// [`potential_energy`] from a computed forward pass.
pub fn potential_energy_from(m: &Model, k: &Kinematics) -> f64 {
    let c = body_coms(m, k);
    (0..5)
        .map(|b| m.bodies[b].mass * m.robot.gravity * c[b].z)
        .sum()
}

/// Generalised gravity g(q) = ∂V/∂q from a computed forward pass (N·m).
///
/// `g_i = g0·[a_i × Σ_{b≥i} m_b (c_b − p_i)]_z`, with suffix sums of mass and first
/// moment so the whole vector costs one pass.
pub fn gravity_from(m: &Model, k: &Kinematics) -> Vec5 {
    let c = body_coms(m, k);
    let mut g = Vec5::zeros();
    let mut mass = 0.0;
    let mut moment = Vec3::zeros();
    for i in (0..5).rev() {
        mass += m.bodies[i].mass;
        moment += c[i] * m.bodies[i].mass;
        let arm = moment - k.pos[i] * mass;
        let a = &k.axis[i];
        g[i] = m.robot.gravity * (a.x * arm.y - a.y * arm.x);
    }
    g
}

/// Generalised gravity g(q) (N·m).
pub fn generalized_gravity(m: &Model, q: &Vec5) -> Vec5 {
    gravity_from(m, &forward(m, q))
}

/// Recursive Newton–Euler: the joint torques for motion (q, q̇, q̈) under gravity,
/// `M q̈ + C q̇ + g` (N·m). `with_gravity = false` drops g.
pub fn rnea(m: &Model, q: &Vec5, qd: &Vec5, qdd: &Vec5, with_gravity: bool) -> Vec5 {
    rnea_from(m, &forward(m, q), qd, qdd, with_gravity)
}

/// [`rnea`] from a computed forward pass.
pub fn rnea_from(m: &Model, k: &Kinematics, qd: &Vec5, qdd: &Vec5, with_gravity: bool) -> Vec5 {
    rnea_with(m, k, &BodyFrames::new(m, k), qd, qdd, with_gravity)
}

/// Each body's centre of mass and inertia in world axes at one configuration: what the
/// mass matrix and the RNEA share (formed once per configuration).
#[derive(Debug, Clone)]
pub struct BodyFrames {
    pub com: [Vec3; 5],
    pub inertia: [crate::Mat3; 5],
}

impl BodyFrames {
    pub fn new(m: &Model, k: &Kinematics) -> Self {
        BodyFrames {
            com: body_coms(m, k),
            inertia: std::array::from_fn(|b| k.rot[b] * m.bodies[b].inertia * k.rot[b].transpose()),
        }
    }
}

/// [`rnea_from`] with the body frames given.
pub fn rnea_with(
    m: &Model,
    k: &Kinematics,
    fr: &BodyFrames,
    qd: &Vec5,
    qdd: &Vec5,
    with_gravity: bool,
) -> Vec5 {
    let c = &fr.com;
    let mut w = Vec3::zeros();
    let mut wd = Vec3::zeros();
    // acceleration of the current joint point; gravity enters as a base acceleration
    let mut ap = if with_gravity {
        Vec3::new(0.0, 0.0, m.robot.gravity)
    } else {
        Vec3::zeros()
    };
    let mut f_com = [Vec3::zeros(); 5];
    let mut n_com = [Vec3::zeros(); 5];
    for i in 0..5 {
        if i > 0 {
            let d = k.pos[i] - k.pos[i - 1];
            ap += wd.cross(&d) + w.cross(&w.cross(&d));
        }
        let a = k.axis[i];
        let w_prev = w;
        w += a * qd[i];
        wd += a * qdd[i] + w_prev.cross(&(a * qd[i]));
        let r = c[i] - k.pos[i];
        let ac = ap + wd.cross(&r) + w.cross(&w.cross(&r));
        let b = &m.bodies[i];
        let iw = fr.inertia[i];
        f_com[i] = ac * b.mass;
        n_com[i] = iw * wd + w.cross(&(iw * w));
    }
    let mut tau = Vec5::zeros();
    let mut f = Vec3::zeros();
    let mut n = Vec3::zeros();
    for i in (0..5).rev() {
        // moment about p_i of everything from body i outward
        let next = if i < 4 {
            k.pos[i + 1] - k.pos[i]
        } else {
            Vec3::zeros()
        };
        n = n_com[i] + (c[i] - k.pos[i]).cross(&f_com[i]) + n + next.cross(&f);
        f += f_com[i];
        // plus the joint's armature (rotor, flange) turning with q̇_i about its own axis
        tau[i] = k.axis[i].dot(&n) + m.robot.joints[i].armature * qdd[i];
    }
    tau
}

/// Joint-space mass matrix M(q) = Σ_b m_b·J_vbᵀJ_vb + J_ωbᵀ·I_b·J_ωb (kg·m²).
pub fn mass_matrix_from(m: &Model, k: &Kinematics) -> Mat5 {
    mass_matrix_with(m, k, &BodyFrames::new(m, k))
}

/// [`mass_matrix_from`] with the body frames given.
pub fn mass_matrix_with(m: &Model, k: &Kinematics, fr: &BodyFrames) -> Mat5 {
    let c = &fr.com;
    let mut mm = Mat5::zeros();
    for b in 0..5 {
        let body = &m.bodies[b];
        if body.mass == 0.0 {
            continue;
        }
        let iw = fr.inertia[b];
        let mut jv = [Vec3::zeros(); 5];
        let mut iwa = [Vec3::zeros(); 5];
        for i in 0..=b {
            jv[i] = k.axis[i].cross(&(c[b] - k.pos[i]));
            iwa[i] = iw * k.axis[i];
        }
        for i in 0..=b {
            for j in i..=b {
                let v = body.mass * jv[i].dot(&jv[j]) + k.axis[i].dot(&iwa[j]);
                mm[(i, j)] += v;
            }
        }
    }
    for i in 0..5 {
        mm[(i, i)] += m.robot.joints[i].armature;
        for j in 0..i {
            mm[(i, j)] = mm[(j, i)];
        }
    }
    mm
}

pub fn mass_matrix(m: &Model, q: &Vec5) -> Mat5 {
    mass_matrix_from(m, &forward(m, q))
}

/// Joint torques Jᵀ·F of a force `f` (N, world) acting at the TCP.
pub fn tool_force_torque(k: &Kinematics, f: &Vec3) -> Vec5 {
    Vec5::from_fn(|i, _| k.axis[i].cross(&(k.tcp - k.pos[i])).dot(f))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{inverse, jacobian_tcp};

    fn random_configs(m: &Model, n: usize) -> Vec<Vec5> {
        crate::random_configs(m, n, 777, 2.5)
    }

    #[test]
    fn gravity_is_the_gradient_of_potential_energy() {
        let m = Model::reference();
        for q in random_configs(&m, 50) {
            let g = generalized_gravity(&m, &q);
            for i in 0..5 {
                let h = 1e-5;
                let (mut qp, mut qm) = (q, q);
                qp[i] += h;
                qm[i] -= h;
                let fd = (potential_energy(&m, &qp) - potential_energy(&m, &qm)) / (2.0 * h);
                let scale = g.norm().max(1.0);
                assert!(
                    (fd - g[i]).abs() / scale < 1e-7,
                    "joint {}: {fd} vs {}",
                    i + 1,
                    g[i]
                );
            }
            // RNEA at rest is the same gravity vector
            let z = Vec5::zeros();
            let r = rnea(&m, &q, &z, &z, true);
            assert!((r - g).norm() < 1e-9 * g.norm().max(1.0), "{r} vs {g}");
        }
    }

    #[test]
    fn mass_matrix_is_spd_and_matches_rnea_with_unit_accelerations() {
        let m = Model::reference();
        for q in random_configs(&m, 30) {
            let mm = mass_matrix(&m, &q);
            assert!((mm - mm.transpose()).norm() < 1e-12);
            assert!(mm.cholesky().is_some(), "not positive definite at {q}");
            let z = Vec5::zeros();
            for i in 0..5 {
                let e = Vec5::from_fn(|r, _| if r == i { 1.0 } else { 0.0 });
                let col = rnea(&m, &q, &z, &e, false);
                assert!(
                    (col - mm.column(i)).norm() < 1e-10 * mm.norm(),
                    "column {i}"
                );
            }
        }
    }

    #[test]
    fn coriolis_terms_conserve_energy() {
        // dE/dt = q̇ᵀ(τ − g) = q̇ᵀ M q̈ + ½ q̇ᵀ Ṁ q̇ must equal q̇ᵀ(M q̈ + C q̇): q̇ᵀ(Ṁ − 2C)q̇ = 0.
        let m = Model::reference();
        for q in random_configs(&m, 10) {
            let qd = Vec5::new(0.3, -0.2, 0.4, 0.5, -0.6);
            let z = Vec5::zeros();
            let cqd = rnea(&m, &q, &qd, &z, false);
            let h = 1e-6;
            let mdot =
                (mass_matrix(&m, &(q + qd * h)) - mass_matrix(&m, &(q - qd * h))) / (2.0 * h);
            let lhs = qd.dot(&(mdot * qd)) * 0.5;
            let rhs = qd.dot(&cqd);
            assert!(
                (lhs - rhs).abs() < 1e-6 * lhs.abs().max(1.0),
                "{lhs} vs {rhs}"
            );
        }
    }

    /// Lagrange's equations from the mass matrix alone: the velocity terms C(q, q̇)·q̇ that
    /// RNEA's recursion gives equal Ṁ·q̇ − ½·∂(q̇ᵀMq̇)/∂q, both by central differences of the
    /// mass matrix (which is built from the Jacobian columns, not from RNEA's recursion).
    /// The energy test above cannot see a wrong gyroscopic term (ωᵀ(ω × Iω) = 0); this one
    /// does.
    #[test]
    fn velocity_terms_follow_from_the_mass_matrix() {
        let m = Model::reference();
        let z = Vec5::zeros();
        for (n, q) in random_configs(&m, 10).into_iter().enumerate() {
            let qd = Vec5::new(0.3, -0.2, 0.4, 0.5, -0.6) * (1.0 + 0.2 * n as f64);
            let h = 1e-6;
            let mdot =
                (mass_matrix(&m, &(q + qd * h)) - mass_matrix(&m, &(q - qd * h))) / (2.0 * h);
            let grad = Vec5::from_fn(|i, _| {
                let e = Vec5::from_fn(|r, _| if r == i { h } else { 0.0 });
                let t = |q: Vec5| qd.dot(&(mass_matrix(&m, &q) * qd));
                (t(q + e) - t(q - e)) / (2.0 * h)
            });
            let want = mdot * qd - grad * 0.5;
            let got = rnea(&m, &q, &qd, &z, false);
            assert!(
                (got - want).norm() < 1e-6 * want.norm().max(1.0),
                "{got} vs {want}"
            );
        }
    }

    #[test]
    fn tool_force_torque_is_the_virtual_work_of_the_force() {
        // τ_i = f · ∂p_tcp/∂q_i, the derivative by central differences of the forward
        // kinematics alone (no axis or Jacobian formula)
        let m = Model::reference();
        let f = Vec3::new(-200.0, 10.0, 30.0);
        let h = 1e-6;
        for q in random_configs(&m, 10) {
            let k = forward(&m, &q);
            let tau = tool_force_torque(&k, &f);
            for i in 0..5 {
                let e = Vec5::from_fn(|r, _| if r == i { h } else { 0.0 });
                let dp = (forward(&m, &(q + e)).tcp - forward(&m, &(q - e)).tcp) / (2.0 * h);
                assert!(
                    (tau[i] - f.dot(&dp)).abs() < 1e-6 * f.norm(),
                    "joint {i} at {q}"
                );
            }
            // and the Jacobian the solver uses says the same
            let j = jacobian_tcp(&k);
            assert!((j.fixed_rows::<3>(0).transpose() * f - tau).norm() < 1e-9);
        }
    }

    #[test]
    fn pose_a_torques_and_inertia_match_the_reference_check() {
        let m = Model::reference();
        let q = inverse(&m, &Vec3::new(2.756, 0.15, 0.389)).unwrap();
        let g = generalized_gravity(&m, &q);
        assert!((g[1] - 973.0).abs() < 5.0, "τ2 = {}", g[1]);
        assert!((g[2] - 191.0).abs() < 3.0, "τ3 = {}", g[2]);
        let mm = mass_matrix(&m, &q);
        assert!(
            (mm[(1, 1)] - 183.0).abs() / 183.0 < 0.05,
            "I_J2 = {}",
            mm[(1, 1)]
        );
    }
}
