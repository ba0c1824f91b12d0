//! Forward and inverse kinematics and the geometric Jacobian.
//!
//! Frames (world: X toward the grid, Y along the rail, Z up; origin on the J1 axis at
//! the carriage):
//!
//! ```text
//! R1 = Rz(θ1)                 p1 = 0                       a1 = e_z
//! R2 = R1·Ry(−θ2)             p2 = R1·(a1, 0, h1)          a2 = R1·(−e_y)
//! R3 = R2·Ry(π − θ3)          p3 = p2 + R2·(L2, 0, 0)      a3 = R2·(−e_y)
//! R4 = R3·Rx(θ4)              p4 = W = p3 + R3·(L3, 0, 0)  a4 = R3·e_x
//! R5 = R4·Ry(θ5)              p5 = W                       a5 = R4·e_y
//! TCP = W + L5·R5·e_x,  drill = R5·e_x
//! ```
//! `Ry(−α)` raises the x axis by α, so R3 = R1·Ry(−φ3) with φ3 = θ2 + θ3 − π.
use crate::robot::Model;
use crate::{Jac, Mat3, Vec3, Vec5};
use std::fmt;

/// Everything forward kinematics computes for one configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    /// Body rotations (world ← body).
    pub rot: [Mat3; 5],
    /// Joint positions (points on each joint axis, m).
    pub pos: [Vec3; 5],
    /// Joint axes (unit, world).
    pub axis: [Vec3; 5],
    /// Tool-centre point (m).
    pub tcp: Vec3,
    /// Drill direction (unit).
    pub drill: Vec3,
}

fn rot_x(a: f64) -> Mat3 {
    let (s, c) = libm::sincos(a);
    Mat3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}
fn rot_y(a: f64) -> Mat3 {
    let (s, c) = libm::sincos(a);
    Mat3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}
fn rot_z(a: f64) -> Mat3 {
    let (s, c) = libm::sincos(a);
    Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Whether [`forward`] gives the same result for both models: it reads only these
/// lengths, so a pass made with one serves the other (a compensator whose belief scales
/// masses or stiffnesses but not lengths shares the plant's pass).
pub fn same_geometry(a: &Model, b: &Model) -> bool {
    let (a, b) = (&a.robot, &b.robot);
    (a.a1, a.h1, a.l2, a.l3, a.l5) == (b.a1, b.h1, b.l2, b.l3, b.l5)
}

/// Forward kinematics of configuration `q` (rad).
pub fn forward(m: &Model, q: &Vec5) -> Kinematics {
    let r = &m.robot;
    let r1 = rot_z(q[0]);
    let r2 = r1 * rot_y(-q[1]);
    let r3 = r2 * rot_y(std::f64::consts::PI - q[2]);
    let r4 = r3 * rot_x(q[3]);
    let r5 = r4 * rot_y(q[4]);
    let p1 = Vec3::zeros();
    let p2 = r1 * Vec3::new(r.a1, 0.0, r.h1);
    let p3 = p2 + r2 * Vec3::new(r.l2, 0.0, 0.0);
    let w = p3 + r3 * Vec3::new(r.l3, 0.0, 0.0);
    let ex = Vec3::x();
    let ey = Vec3::y();
    let drill = r5 * ex;
    Kinematics {
        rot: [r1, r2, r3, r4, r5],
        pos: [p1, p2, p3, w, w],
        axis: [Vec3::z(), -(r1 * ey), -(r2 * ey), r3 * ex, r4 * ey],
        tcp: w + drill * r.l5,
        drill,
    }
}

/// Geometric Jacobian of a world point `p` that moves with body `body` (1…5): the
/// columns of joints after `body` are zero.
pub fn jacobian_point(k: &Kinematics, p: &Vec3, body: usize) -> Jac {
    let mut j = Jac::zeros();
    for i in 0..body.min(5) {
        let lin = k.axis[i].cross(&(p - k.pos[i]));
        j.fixed_view_mut::<3, 1>(0, i).copy_from(&lin);
        j.fixed_view_mut::<3, 1>(3, i).copy_from(&k.axis[i]);
    }
    j
}

/// Geometric Jacobian of the TCP (linear rows 0–2, angular rows 3–5).
pub fn jacobian_tcp(k: &Kinematics) -> Jac {
    jacobian_point(k, &k.tcp, 5)
}

#[derive(Debug, Clone, PartialEq)]
pub enum IkError {
    /// The wrist centre is out of reach of links 2 and 3.
    Unreachable {
        target: [f64; 3],
        distance: f64,
        min: f64,
        max: f64,
    },
    /// A solution exists but needs a joint outside its range.
    JointRange {
        target: [f64; 3],
        joint: usize,
        value: f64,
        min: f64,
        max: f64,
    },
    /// The target is not finite.
    NonFinite { target: [f64; 3] },
}

impl fmt::Display for IkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mm = |t: &[f64; 3]| {
            format!(
                "({:.1}, {:.1}, {:.1}) mm",
                t[0] * 1e3,
                t[1] * 1e3,
                t[2] * 1e3
            )
        };
        match self {
            IkError::Unreachable { target, distance, min, max } => write!(
                f,
                "TCP target {} is unreachable: the wrist would be {distance:.4} m from J2, links 2 and 3 reach {min:.4}…{max:.4} m",
                mm(target)
            ),
            IkError::JointRange { target, joint, value, min, max } => write!(
                f,
                "TCP target {} needs joint {joint} at {:.3}°, outside its range {:.1}°…{:.1}°",
                mm(target),
                value.to_degrees(),
                min.to_degrees(),
                max.to_degrees()
            ),
            IkError::NonFinite { target } => write!(f, "TCP target {target:?} is not finite"),
        }
    }
}

impl std::error::Error for IkError {}

/// Whether `x` lies outside [lo, hi] (NaN does).
fn outside(x: f64, lo: f64, hi: f64) -> bool {
    !(lo..=hi).contains(&x)
}

/// Inverse kinematics: the configuration that puts the TCP at `tcp` with the drill
/// along +X, elbow up. Fails with the target named when it is out of reach or needs a
/// joint outside its range.
pub fn inverse(m: &Model, tcp: &Vec3) -> Result<Vec5, IkError> {
    let r = &m.robot;
    let target = [tcp.x, tcp.y, tcp.z];
    if !(tcp.x.is_finite() && tcp.y.is_finite() && tcp.z.is_finite()) {
        return Err(IkError::NonFinite { target });
    }
    let w = tcp - Vec3::x() * r.l5;
    let th1 = libm::atan2(w.y, w.x);
    // lengths in metres: no overflow for sqrt to guard against (hypot costs three times more)
    let rxy = (w.x * w.x + w.y * w.y).sqrt();
    let rad = rxy - r.a1;
    let z = w.z - r.h1;
    let d = (rad * rad + z * z).sqrt();
    let (dmin, dmax) = ((r.l2 - r.l3).abs(), r.l2 + r.l3);
    if outside(d, dmin, dmax) || d == 0.0 {
        return Err(IkError::Unreachable {
            target,
            distance: d,
            min: dmin,
            max: dmax,
        });
    }
    let (l2, l3) = (r.l2, r.l3);
    let c3 = ((l2 * l2 + l3 * l3 - d * d) / (2.0 * l2 * l3)).clamp(-1.0, 1.0);
    let th3 = libm::acos(c3);
    let cb = ((l2 * l2 + d * d - l3 * l3) / (2.0 * l2 * d)).clamp(-1.0, 1.0);
    let th2 = libm::atan2(z, rad) + libm::acos(cb);
    // The sines and cosines below come from the triangle's sides, not from sin_cos of
    // the angles just found (three calls saved): acos lies in [0, π], so its sine is the
    // positive root; θ2 = α + β with α = atan2(z, rad), β = acos(cb); φ3 = θ2 + θ3 − π.
    let (s3, sb) = ((1.0 - c3 * c3).sqrt(), (1.0 - cb * cb).sqrt());
    let (sa, ca) = (z / d, rad / d);
    let (s2, c2) = (sa * cb + ca * sb, ca * cb - sa * sb);
    let (sp, cp) = (-(s2 * c3 + c2 * s3), -(c2 * c3 - s2 * s3));
    // Drill along +X: solve Rx(θ4)·Ry(θ5)·e_x = Ry(φ3)·Rz(−θ1)·e_x =: v.
    let (s1, c1) = if rxy > 0.0 {
        (w.y / rxy, w.x / rxy)
    } else {
        libm::sincos(th1)
    };
    let v = Vec3::new(c1 * cp, -s1, -c1 * sp);
    let vx = v.x.clamp(-1.0, 1.0);
    let th5 = -libm::acos(vx);
    // |sin θ5| = sqrt(1 − vx²) (sin θ5 ≤ 0: dividing (v.y, −v.z) by it only flips both
    // signs, so atan2 needs neither); at the singularity J4 takes 0
    let s5 = (1.0 - vx * vx).sqrt();
    let th4 = if s5 < 1e-12 {
        0.0
    } else {
        libm::atan2(-v.y, v.z)
    };
    let q = Vec5::new(th1, th2, th3, th4, th5);
    for i in 0..5 {
        let j = &r.joints[i];
        if outside(q[i], j.min, j.max) {
            return Err(IkError::JointRange {
                target,
                joint: i + 1,
                value: q[i],
                min: j.min,
                max: j.max,
            });
        }
    }
    Ok(q)
}

/// Joint rates that move the TCP at `v` (m/s) while the drill keeps its direction along
/// +X (ω_y = ω_z = 0; the roll about the drill is J4/J5's free combination, fixed by
/// the 5 × 5 system). `None` at a singular configuration.
pub fn inverse_rate(k: &Kinematics, v: &Vec3) -> Option<Vec5> {
    let j = jacobian_tcp(k);
    let a = nalgebra::SMatrix::<f64, 5, 5>::from_fn(|r, c| j[(if r < 3 { r } else { r + 1 }, c)]);
    a.lu().solve(&Vec5::new(v.x, v.y, v.z, 0.0, 0.0))
}

#[cfg(test)]
mod tests {

    /// A model scaled in masses or stiffnesses has the same geometry, and its forward pass
    /// is the same; changing any one of the five lengths makes it another.
    #[test]
    fn same_geometry_is_what_forward_reads() {
        use crate::robot::Robot;
        let truth = Model::reference();
        let heavy = Model::new(Robot::reference().scaled(1.3, 1.0, 0.7)).unwrap();
        assert!(same_geometry(&truth, &heavy));
        let q = Vec5::new(0.2, 0.6, 2.1, -0.3, 0.4);
        assert_eq!(forward(&truth, &q).tcp, forward(&heavy, &q).tcp);
        type Length = fn(&mut Robot) -> &mut f64;
        let lengths: [Length; 5] = [
            |r| &mut r.a1,
            |r| &mut r.h1,
            |r| &mut r.l2,
            |r| &mut r.l3,
            |r| &mut r.l5,
        ];
        for (k, length) in lengths.iter().enumerate() {
            let mut r = Robot::reference();
            *length(&mut r) *= 1.01;
            let other = Model::new(r).unwrap();
            assert!(!same_geometry(&truth, &other), "length {k}");
            assert!(
                forward(&truth, &q).tcp != forward(&other, &q).tcp,
                "length {k}"
            );
        }
    }

    use super::*;

    const DEG: f64 = std::f64::consts::PI / 180.0;

    #[test]
    fn pose_a_matches_the_reference_angles() {
        let r = Model::reference();
        let q = inverse(&r, &Vec3::new(2.756, 0.150, 0.389)).unwrap();
        let want = [4.17, 33.98, 76.14, 4.44, -69.94];
        for i in 0..5 {
            assert!(
                (q[i] / DEG - want[i]).abs() < 0.01,
                "joint {}: {} vs {}",
                i + 1,
                q[i] / DEG,
                want[i]
            );
        }
        let k = forward(&r, &q);
        assert!((k.drill - Vec3::x()).norm() < 1e-12);
    }

    #[test]
    fn ik_of_fk_is_the_identity_along_the_line_and_on_a_grid() {
        let r = Model::reference();
        let mut worst: f64 = 0.0;
        for i in 0..=200 {
            let p = Vec3::new(2.656 + 0.001 * i as f64, 0.150, 0.389);
            let q = inverse(&r, &p).unwrap();
            let k = forward(&r, &q);
            worst = worst
                .max((k.tcp - p).norm())
                .max((k.drill - Vec3::x()).norm());
        }
        let mut n = 0;
        for ix in 0..15 {
            for iy in 0..9 {
                for iz in 0..11 {
                    let p = Vec3::new(
                        1.6 + 0.1 * ix as f64,
                        -0.8 + 0.2 * iy as f64,
                        -0.5 + 0.2 * iz as f64,
                    );
                    if let Ok(q) = inverse(&r, &p) {
                        let k = forward(&r, &q);
                        worst = worst
                            .max((k.tcp - p).norm())
                            .max((k.drill - Vec3::x()).norm());
                        n += 1;
                    }
                }
            }
        }
        assert!(n > 300, "only {n} grid points reachable");
        assert!(worst < 1e-12, "worst IK∘FK error {worst:e} m");
    }

    #[test]
    fn unreachable_and_out_of_range_targets_are_named() {
        let r = Model::reference();
        let e = inverse(&r, &Vec3::new(5.0, 0.0, 0.4)).unwrap_err();
        assert!(matches!(e, IkError::Unreachable { .. }));
        assert!(e.to_string().contains("5000.0"), "{e}");
        // Straight up above the base: needs J2 beyond 100°.
        let e = inverse(&r, &Vec3::new(0.9, 0.0, 3.5)).unwrap_err();
        assert!(matches!(e, IkError::JointRange { .. }), "{e}");
        assert!(inverse(&r, &Vec3::new(f64::NAN, 0.0, 0.0)).is_err());
    }

    /// At the wrist's singularity (forearm level, θ5 = 0, where J4 and the drill's roll are
    /// one axis) the solution takes θ4 = 0, and it is the pose the target came from.
    #[test]
    fn the_straight_wrist_takes_j4_at_zero() {
        let m = Model::reference();
        for t2 in [0.5, 0.8, 1.1] {
            let q0 = Vec5::new(0.0, t2, std::f64::consts::PI - t2, 0.0, 0.0);
            let q = inverse(&m, &forward(&m, &q0).tcp).unwrap();
            assert_eq!(q[3], 0.0, "{q}");
            assert!((q - q0).amax() < 1e-7, "{q} vs {q0}");
        }
    }

    /// A wrist on J1's axis (reachable only with wider joint ranges than the reference's)
    /// leaves θ1 free: the solution takes θ1 = 0 and puts the TCP on the target.
    #[test]
    fn a_wrist_on_the_base_axis_is_solved_with_j1_at_zero() {
        let mut r = crate::robot::Robot::reference();
        for j in r.joints.iter_mut() {
            (j.min, j.max) = (-3.2, 3.2);
        }
        let m = Model::new(r).unwrap();
        let tcp = Vec3::new(m.robot.l5, 0.0, m.robot.h1 + 1.5);
        let q = inverse(&m, &tcp).unwrap();
        assert_eq!(q[0], 0.0);
        assert!((forward(&m, &q).tcp - tcp).norm() < 1e-9, "{q}");
    }

    /// Over a grid of targets around the workspace, every joint-range refusal names a joint
    /// whose range its value lies outside, with that joint's limits; some are below a lower
    /// limit, some above an upper one, and every solution found is inside every range.
    #[test]
    fn joint_range_refusals_name_the_joint_and_its_limits() {
        let m = Model::reference();
        let (mut below, mut above, mut solved) = (0, 0, 0);
        for ix in 0..=12 {
            for iz in 0..=12 {
                for iy in [-1.0, 0.0, 0.7] {
                    let p = Vec3::new(0.3 + 0.25 * ix as f64, iy, -1.5 + 0.35 * iz as f64);
                    match inverse(&m, &p) {
                        Ok(q) => {
                            solved += 1;
                            for (i, j) in m.robot.joints.iter().enumerate() {
                                assert!(
                                    (j.min..=j.max).contains(&q[i]),
                                    "{p}: q{} = {}",
                                    i + 1,
                                    q[i]
                                );
                            }
                        }
                        Err(IkError::JointRange {
                            joint,
                            value,
                            min,
                            max,
                            ..
                        }) => {
                            let j = &m.robot.joints[joint - 1];
                            assert_eq!((min, max), (j.min, j.max), "{p}");
                            if value < min {
                                below += 1;
                            } else {
                                assert!(value > max, "{p}: joint {joint} at {value} is inside");
                                above += 1;
                            }
                        }
                        Err(_) => {}
                    }
                }
            }
        }
        assert!(
            below > 0 && above > 0 && solved > 0,
            "{below} {above} {solved}"
        );
    }

    /// The reach of links 2 and 3 is |l2 − l3| … l2 + l3 from J2, at its ends: a wrist just
    /// past either end is refused with both limits named, one just inside is not refused
    /// for reach (a joint range may still refuse it).
    #[test]
    fn the_reach_is_refused_exactly_past_its_ends() {
        let m = Model::reference();
        let r = &m.robot;
        let (lo, hi) = ((r.l2 - r.l3).abs(), r.l2 + r.l3);
        assert!(lo > 0.0);
        // a wrist at distance d from J2, horizontally ahead of it
        let at = |d: f64| inverse(&m, &Vec3::new(r.a1 + d + r.l5, 0.0, r.h1));
        for d in [hi * (1.0 + 1e-9), lo * (1.0 - 1e-9), 0.5 * lo] {
            match at(d) {
                Err(IkError::Unreachable {
                    distance, min, max, ..
                }) => {
                    assert!(
                        (distance - d).abs() < 1e-12 && min == lo && max == hi,
                        "{d}"
                    );
                }
                other => panic!("d = {d}: {other:?}"),
            }
        }
        for d in [hi * (1.0 - 1e-9), lo * (1.0 + 1e-9)] {
            assert!(
                !matches!(at(d), Err(IkError::Unreachable { .. })),
                "{d}: {:?}",
                at(d)
            );
        }
    }

    #[test]
    fn inverse_rate_matches_differentiated_ik() {
        let r = Model::reference();
        let v = Vec3::new(0.005, 0.001, -0.002);
        for x in [2.66, 2.75, 2.85] {
            let p = Vec3::new(x, 0.15, 0.389);
            let h = 1e-6;
            let fd = (inverse(&r, &(p + v * h)).unwrap() - inverse(&r, &(p - v * h)).unwrap())
                / (2.0 * h);
            let q = inverse(&r, &p).unwrap();
            let an = inverse_rate(&forward(&r, &q), &v).unwrap();
            assert!((fd - an).amax() < 1e-8, "{fd} vs {an}");
        }
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let r = Model::reference();
        for q in crate::random_configs(&r, 20, 12345, 2.0) {
            let k = forward(&r, &q);
            let jac = jacobian_tcp(&k);
            for i in 0..5 {
                let h = 1e-6;
                let mut qp = q;
                let mut qm = q;
                qp[i] += h;
                qm[i] -= h;
                let (kp, km) = (forward(&r, &qp), forward(&r, &qm));
                let dp = (kp.tcp - km.tcp) / (2.0 * h);
                let dd = (kp.drill - km.drill) / (2.0 * h);
                let lin = jac.fixed_view::<3, 1>(0, i).into_owned();
                let ang = jac.fixed_view::<3, 1>(3, i).into_owned();
                assert!((dp - lin).norm() < 1e-8, "joint {i}: {dp} vs {lin}");
                // the drill direction turns with ω × d
                assert!((dd - ang.cross(&k.drill)).norm() < 1e-8);
            }
        }
    }
}
