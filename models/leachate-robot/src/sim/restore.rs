//! What a restored FMU state must satisfy before the simulator steps from it.
use super::{settings_of, Simulator, ANALYSIS_EVERY, MAX_ANALYSIS_PIECES};
use crate::config::Config;
use crate::plant::Plant;
use manipulator::Vec5;

impl Simulator {
    /// Checks a restored simulator (from an FMU state anyone can forge) against the
    /// parameters it must follow from, before it replaces a live one: the plant is the
    /// one `config` builds for its tuned supply, the settings and interpolation flag
    /// those `config` asks for, the step-size control, clock and interpolation window
    /// consistent with `time` (the instance's). Finiteness of every number is checked
    /// by the caller.
    pub fn check_restored(
        &self,
        config: &Config,
        experiment_tolerance: Option<f64>,
        time: f64,
    ) -> Result<(), String> {
        let p = &self.plant;
        let (lo, hi) = crate::config::SUPPLY_RANGE;
        if !(lo..=hi).contains(&p.tuned_supply) {
            return Err(format!(
                "the servo gains are tuned for a supply of {} Pa, outside [{lo}, {hi}]",
                p.tuned_supply
            ));
        }
        let max = crate::config::MAX_TEACH_IN_OFFSET;
        if !config.calibration && p.offsets != Vec5::zeros() {
            return Err("teach-in offsets without calibration".into());
        }
        if let Some(o) = p.offsets.iter().find(|o| o.abs() > max) {
            return Err(format!("a teach-in offset of {o} rad (at most {max} rad)"));
        }
        let mut rebuilt = Plant::new(config, p.tuned_supply)?;
        rebuilt.offsets = p.offsets;
        if rebuilt != **p {
            return Err(
                "the plant's derived data (gains, beliefs, geometry) do not follow from its parameters"
                    .into(),
            );
        }
        if self.settings != settings_of(config, experiment_tolerance)? {
            return Err("the integrator settings do not follow from the solver parameters".into());
        }
        if self.sample_period != config.error_sample_period {
            return Err("the error sample period differs from tcp_error.sample_period".into());
        }
        if self.interpolate != config.interpolate {
            return Err("the interpolation flag differs from solver.interpolate".into());
        }
        if (self.time - time).abs() > 1e-9 * time.abs().max(1.0) {
            return Err(format!(
                "the simulator's time {} differs from the instance's {time}",
                self.time
            ));
        }
        if let Some(h) = self.integrator.h_next {
            if h <= 0.0 {
                return Err(format!("a proposed integration step of {h} s"));
            }
        }
        if let Some(a) = &self.ahead {
            if !(a.t0 < a.t1 && a.t0 <= self.time && self.time <= a.t1) {
                return Err(format!(
                    "an interpolation window [{}, {}] that does not hold the time {}",
                    a.t0, a.t1, self.time
                ));
            }
        }
        if self.max_error.iter().any(|e| *e < 0.0) {
            return Err("a negative running maximum of the TCP error".into());
        }
        if !(self.stored0.is_finite() && self.input_work.is_finite())
            || self.k_used.iter().any(|k| !(k.is_finite() && *k > 0.0))
        {
            return Err("energy books that are not finite, or a non-positive stiffness".into());
        }
        if (self.stops_hit | self.stops_warned) >> 10 != 0 {
            return Err(format!(
                "end-stop flags {:#x}/{:#x} name joints that do not exist",
                self.stops_hit, self.stops_warned
            ));
        }
        if !self.modes.tracked {
            return Err("untracked friction modes and encoder counts".into());
        }
        for (j, u) in self.modes.held.iter().enumerate() {
            let sampled = p.hydraulics && p.servos[j].params.sample_period > 0.0;
            if u.is_nan() || u.abs() > 1.0 || (!sampled && *u != 0.0) {
                return Err(format!("J{}'s servo holds a valve command of {u}", j + 1));
            }
            if sampled {
                let ts = p.servos[j].params.sample_period;
                let next = (self.modes.sampled_at[j] + 1) as f64 * ts;
                let eps = 1e-9 * time.abs().max(1.0);
                if !(next >= time - eps && next <= time + ts + eps) {
                    return Err(format!(
                        "J{}'s servo's next sample at {next} s is not the one after {time} s",
                        j + 1
                    ));
                }
            }
        }
        for (j, m) in self.modes.bearing.iter().enumerate() {
            let (fc, fs) = p.bearing[j];
            if (fc > 0.0 || fs > 0.0) == (*m == hydraulics::Friction::Regularised) {
                return Err(format!(
                    "J{}'s bearing mode {m:?} does not follow from its parameters",
                    j + 1
                ));
            }
            if *m == hydraulics::Friction::Stick && self.y[5 + j] != 0.0 {
                return Err(format!(
                    "J{}'s bearing is stuck at {} rad/s",
                    j + 1,
                    self.y[5 + j]
                ));
            }
        }
        for (j, m) in self.modes.friction.iter().enumerate() {
            let tracked = p.hydraulics && p.actuators[j].has_dry_friction();
            let omega = self.y[crate::plant::act(j) + crate::plant::slot::OMEGA];
            let r = p.servos[j].params.encoder_resolution;
            if (!p.hydraulics || r == 0.0) && self.modes.counts[j] != 0 {
                return Err(format!("J{}'s ideal encoder reads a count", j + 1));
            }
            let theta = self.y[crate::plant::act(j) + crate::plant::slot::THETA];
            if r > 0.0 && (theta - self.modes.counts[j] as f64 * r).abs() > 1.5 * r {
                return Err(format!(
                    "J{}'s encoder reads count {} more than a step from its angle",
                    j + 1,
                    self.modes.counts[j]
                ));
            }
            if tracked == (*m == hydraulics::Friction::Regularised) {
                return Err(format!(
                    "J{}'s friction mode {m:?} does not follow from its parameters",
                    j + 1
                ));
            }
            if *m == hydraulics::Friction::Stick && omega != 0.0 {
                return Err(format!("J{}'s motor is stuck at {omega} rad/s", j + 1));
            }
        }
        if let Some(a) = &self.anchor {
            if a.since_analysis >= ANALYSIS_EVERY {
                return Err(format!(
                    "{} Jacobians since the last eigen-analysis (at most {})",
                    a.since_analysis,
                    ANALYSIS_EVERY - 1
                ));
            }
            if a.pending.is_some_and(|p| p > MAX_ANALYSIS_PIECES) {
                return Err(format!(
                    "an eigen-analysis {} pieces into its work (at most {MAX_ANALYSIS_PIECES})",
                    a.pending.unwrap_or(0)
                ));
            }
            if let Some(l) = a.step_limit {
                if l <= 0.0 {
                    return Err(format!("an unstable-mode step limit of {l} s"));
                }
            }
        }
        Ok(())
    }
}
