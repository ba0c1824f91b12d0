//! The compensator's belief: the truth scaled (`comp.stiffness_scale`, `comp.mass_scale`,
//! `comp.length_scale`, `comp.lash_scale`), with a joint's own stiffness and play
//! (`comp.stiffness[i]`, `comp.lash[i]`) in place of the scaled truth where they are set:
//! what an identification of the real arm gives the compensator.
use crate::config::Config;
use manipulator::compensator::CompensatorBelief;
use manipulator::Vec5;

/// The belief of the resolved configuration `c` (its effect parameters resolved by its
/// preset): the stiffnesses and the model, and the backlash of each joint (rad).
pub fn of(c: &Config) -> Result<(CompensatorBelief, Vec5), String> {
    let mut belief = CompensatorBelief::new(
        &c.robot,
        c.comp_stiffness_scale,
        c.comp_mass_scale,
        c.comp_length_scale,
    )
    .map_err(|e| e.to_string())?;
    for (j, &k) in c.comp_stiffness.iter().enumerate() {
        if !(k.is_finite() && k >= 0.0) {
            return Err(format!(
                "comp.stiffness[{}] = {k} N·m/rad: must be positive (0: the truth's × comp.stiffness_scale)",
                j + 1
            ));
        }
        if k > 0.0 {
            belief.stiffness[j] = k;
        }
    }
    if !(c.comp_lash_scale.is_finite() && (0.0..=2.0).contains(&c.comp_lash_scale)) {
        return Err(format!(
            "comp.lash_scale = {}: must be in [0, 2]",
            c.comp_lash_scale
        ));
    }
    let mut lash = Vec5::from_column_slice(&c.joint_lash) * c.comp_lash_scale;
    for (j, &b) in c.comp_lash.iter().enumerate() {
        if !(b.is_finite() && b <= 0.1) {
            return Err(format!(
                "comp.lash[{}] = {b} rad: must be at most 0.1 (negative: comp.lash_scale × joint[{}].lash)",
                j + 1,
                j + 1
            ));
        }
        if b >= 0.0 {
            lash[j] = b;
        }
    }
    Ok((belief, lash))
}

#[cfg(test)]
mod tests {
    use crate::config::Config;
    use crate::plant::Plant;
    use manipulator::{Vec3, Vec5};

    #[test]
    fn a_joint_stiffness_belief_replaces_the_scaled_truth_for_that_joint_only() {
        let mut c = Config::default();
        let theta = Vec5::new(0.3, 0.6, 1.3, 0.2, -1.1);
        let f = Vec3::new(0.0, 250.0, 0.0);
        let exact = Plant::new(&c, 21e6).unwrap().set_point(&theta, &f).0;
        let k3 = c.robot.stiffness_nominal()[2];
        c.comp_stiffness[2] = 0.5 * k3;
        let half = Plant::new(&c, 21e6).unwrap().set_point(&theta, &f).0;
        for j in 0..5 {
            let want = if j == 2 { 2.0 * exact[j] } else { exact[j] };
            assert!(
                (half[j] - want).abs() <= 1e-12 * want.abs(),
                "J{}: {half} vs {exact}",
                j + 1
            );
        }
        assert!(exact[2].abs() > 1e-5, "J3 carries gravity: {exact}");
        // it wins over comp.stiffness_scale, which still scales the others
        c.comp_stiffness_scale = 2.0;
        let both = Plant::new(&c, 21e6).unwrap().set_point(&theta, &f).0;
        assert!((both[2] - half[2]).abs() <= 1e-12 * half[2].abs());
        assert!((both[1] - 0.5 * exact[1]).abs() <= 1e-12 * exact[1].abs());
        for bad in [-1.0, f64::NAN, f64::INFINITY] {
            c.comp_stiffness[0] = bad;
            let e = Plant::new(&c, 21e6).expect_err("refused");
            assert!(e.contains("comp.stiffness[1]"), "{e}");
        }
    }

    #[test]
    fn a_joint_lash_belief_replaces_the_scaled_truth_for_that_joint_only() {
        let mut c = Config {
            preset: 1,
            comp_lash_scale: 1.0,
            ..Config::default()
        };
        let truth = Plant::new(&c, 21e6).unwrap();
        assert!(truth.lash_belief[1] > 0.0);
        c.comp_lash[1] = 0.0;
        c.comp_lash[4] = 1e-3;
        let own = Plant::new(&c, 21e6).unwrap();
        assert_eq!(own.lash_belief[1], 0.0);
        assert_eq!(own.lash_belief[4], 1e-3);
        assert_eq!(own.lash_belief[2], truth.lash_belief[2]);
        c.comp_lash[0] = f64::NAN;
        let e = Plant::new(&c, 21e6).expect_err("refused");
        assert!(e.contains("comp.lash[1]"), "{e}");
    }
}
