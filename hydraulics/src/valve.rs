//! Servo-valve numerics: deadband + saturation of the command, and the critical-centre
//! 4-way orifice flow with a regularised square root.

/// Command after saturation to [−1, 1] and a deadband of half-width `db` (fraction of
/// full command). Outside the band the characteristic is rescaled so a full command
/// still opens the valve fully: `u_eff = sgn(u)·(|u| − db)/(1 − db)`.
pub fn deadband(u: f64, db: f64) -> f64 {
    let u = u.clamp(-1.0, 1.0);
    let a = u.abs();
    if a <= db {
        0.0
    } else {
        u.signum() * (a - db) / (1.0 - db)
    }
}

/// Slope of [`deadband`] (0 inside the band and beyond saturation; without a band the
/// slope at u = 0 is 1, not 0).
pub fn deadband_slope(u: f64, db: f64) -> f64 {
    let a = u.abs();
    if (db > 0.0 && a <= db) || a >= 1.0 {
        0.0
    } else {
        1.0 / (1.0 - db)
    }
}

/// The C¹ ramp of width ε at x: 0 for x ≤ 0, x²/2ε up to ε, x − ε/2 beyond. It is what a
/// valve passes past its setting (relief, make-up: nothing below it, so its loss is never
/// negative) and the rounded flank of a reducer's backlash.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ramp {
    pub value: f64,
    /// d/dx, d²/dx² and ∫₀ˣ of the ramp.
    pub slope: f64,
    pub curvature: f64,
    pub integral: f64,
}

impl Ramp {
    pub fn value_and_slope(&self) -> (f64, f64) {
        (self.value, self.slope)
    }
}

/// The [`Ramp`] of width `eps` at `x`.
pub fn ramp(x: f64, eps: f64) -> Ramp {
    if x <= 0.0 {
        Ramp {
            value: 0.0,
            slope: 0.0,
            curvature: 0.0,
            integral: 0.0,
        }
    } else if x < eps {
        Ramp {
            value: 0.5 * x * x / eps,
            slope: x / eps,
            curvature: 1.0 / eps,
            integral: x * x * x / (6.0 * eps),
        }
    } else {
        Ramp {
            value: x - 0.5 * eps,
            slope: 1.0,
            curvature: 0.0,
            integral: 0.5 * x * x - 0.5 * eps * x + eps * eps / 6.0,
        }
    }
}

/// The x > 0 at which the ramp of width `eps` takes the value `y` > 0.
pub fn ramp_inverse(y: f64, eps: f64) -> f64 {
    if y < 0.5 * eps {
        (2.0 * eps * y).sqrt()
    } else {
        y + 0.5 * eps
    }
}

/// `Δp/(Δp² + δ²)^¼`: equals `sgn(Δp)·sqrt|Δp|` for |Δp| ≫ δ, is odd, smooth and has
/// the bounded slope `δ^(−½)` at zero, so the right-hand side stays Lipschitz when the
/// pressure drop across an orifice vanishes or reverses.
pub fn regularized_sqrt(dp: f64, delta: f64) -> f64 {
    dp / (dp * dp + delta * delta).sqrt().sqrt()
}

/// d/dΔp of [`regularized_sqrt`]: `(Δp²/2 + δ²)·(Δp² + δ²)^(−5/4)`.
pub fn regularized_sqrt_slope(dp: f64, delta: f64) -> f64 {
    let s = dp * dp + delta * delta;
    (0.5 * dp * dp + delta * delta) / (s * s.sqrt().sqrt())
}

/// Load flow of a critical-centre 4-way valve (m³/s):
/// `Q_L = Q_N·x·rsqrt((p_s − p_t − sgn(x)·p_L)/Δp_N)`.
/// Zero at zero opening, odd in the opening (with p_L mirrored), continuous through a
/// vanishing or reversed pressure drop (the flow then reverses: the load pushes oil
/// back into the supply, so p_L cannot climb past the supply physically).
pub fn orifice_flow(x: f64, p_l: f64, p_s: f64, p_t: f64, q_n: f64, dp_n: f64, delta: f64) -> f64 {
    if x == 0.0 {
        return 0.0;
    }
    let dp = p_s - p_t - x.signum() * p_l;
    q_n * x * regularized_sqrt(dp, delta) / dp_n.sqrt()
}

/// (∂Q/∂x, ∂Q/∂p_L, ∂Q/∂p_s) of [`orifice_flow`].
pub fn orifice_flow_partials(
    x: f64,
    p_l: f64,
    p_s: f64,
    p_t: f64,
    q_n: f64,
    dp_n: f64,
    delta: f64,
) -> (f64, f64, f64) {
    let s = if x >= 0.0 { 1.0 } else { -1.0 };
    let dp = p_s - p_t - s * p_l;
    let k = q_n / dp_n.sqrt();
    let slope = regularized_sqrt_slope(dp, delta);
    (
        k * regularized_sqrt(dp, delta),
        -k * x.abs() * slope,
        k * x * slope,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const QN: f64 = 10.0 / 60000.0;
    const DPN: f64 = 7e6;
    const D: f64 = 1e4;

    #[test]
    fn zero_opening_gives_zero_flow_and_flow_is_odd() {
        for p in [-15e6, -1e6, 0.0, 3e6, 20e6] {
            assert_eq!(orifice_flow(0.0, p, 21e6, 0.3e6, QN, DPN, D), 0.0);
            for x in [0.01, 0.3, 1.0] {
                let a = orifice_flow(x, p, 21e6, 0.3e6, QN, DPN, D);
                let b = orifice_flow(-x, -p, 21e6, 0.3e6, QN, DPN, D);
                assert_eq!(a, -b, "x {x} p {p}");
            }
        }
        // rated flow at the rated drop
        let q = orifice_flow(1.0, 0.0, DPN, 0.0, QN, DPN, D);
        // the regularisation changes the root by δ²/(4Δp²) ≈ 5e-7 here
        assert!((q / QN - 1.0).abs() < 1e-6);
    }

    #[test]
    fn flow_is_continuous_through_zero_pressure_drop() {
        let (ps, pt) = (21e6, 0.3e6);
        let p0 = ps - pt; // Δp = 0 for x > 0
        let mut prev = orifice_flow(0.5, p0 - 1e5, ps, pt, QN, DPN, D);
        let mut max_jump: f64 = 0.0;
        for i in 1..=2000 {
            let p = p0 - 1e5 + 1e2 * i as f64;
            let q = orifice_flow(0.5, p, ps, pt, QN, DPN, D);
            max_jump = max_jump.max((q - prev).abs());
            prev = q;
        }
        // slope bounded by Q_N·x/sqrt(Δp_N·δ) per Pa
        let bound = QN * 0.5 / (DPN * D).sqrt() * 1e2 * 1.01;
        assert!(max_jump <= bound, "{max_jump} > {bound}");
        assert!(
            orifice_flow(0.5, p0 + 1e6, ps, pt, QN, DPN, D) < 0.0,
            "reverses past the supply"
        );
    }

    #[test]
    fn partials_match_finite_differences() {
        for (x, p) in [(0.3, 5e6), (-0.7, -2e6), (0.9, 20.65e6), (0.01, 20.7e6)] {
            let f = |x: f64, p: f64, s: f64| orifice_flow(x, p, s, 0.3e6, QN, DPN, D);
            let (dx, dp, ds) = orifice_flow_partials(x, p, 21e6, 0.3e6, QN, DPN, D);
            let hx = 1e-7;
            let hp = 1.0;
            let fx = (f(x + hx, p, 21e6) - f(x - hx, p, 21e6)) / (2.0 * hx);
            let fp = (f(x, p + hp, 21e6) - f(x, p - hp, 21e6)) / (2.0 * hp);
            let fs = (f(x, p, 21e6 + hp) - f(x, p, 21e6 - hp)) / (2.0 * hp);
            assert!((fx - dx).abs() <= 1e-6 * dx.abs().max(1e-12), "{fx} {dx}");
            assert!((fp - dp).abs() <= 1e-5 * dp.abs().max(1e-18), "{fp} {dp}");
            assert!((fs - ds).abs() <= 1e-5 * ds.abs().max(1e-18), "{fs} {ds}");
        }
    }

    #[test]
    fn the_ramp_is_c1_its_integral_and_inverse_hold() {
        let eps = 0.3;
        let h = 1e-7;
        for i in -10..=40 {
            let x = 0.0123 + 0.02 * i as f64;
            let r = ramp(x, eps);
            let fd =
                |f: fn(&Ramp) -> f64| (f(&ramp(x + h, eps)) - f(&ramp(x - h, eps))) / (2.0 * h);
            assert!((fd(|r| r.value) - r.slope).abs() < 1e-6, "slope at {x}");
            assert!(
                (fd(|r| r.integral) - r.value).abs() < 1e-6,
                "integral at {x}"
            );
            if x > 0.0 && (x - eps).abs() > 1e-3 {
                assert!(
                    (fd(|r| r.slope) - r.curvature).abs() < 1e-5,
                    "curvature at {x}"
                );
                assert!(
                    (ramp_inverse(r.value, eps) - x).abs() < 1e-12,
                    "inverse at {x}"
                );
            }
        }
        // continuous value and slope where the pieces meet
        for at in [0.0, eps] {
            let (a, b) = (ramp(at - 1e-12, eps), ramp(at + 1e-12, eps));
            assert!((a.value - b.value).abs() < 1e-11 && (a.slope - b.slope).abs() < 1e-10);
        }
    }

    #[test]
    fn deadband_and_saturation() {
        assert_eq!(deadband(0.01, 0.015), 0.0);
        assert_eq!(deadband(-0.015, 0.015), 0.0);
        assert_eq!(deadband(2.0, 0.015), 1.0);
        assert_eq!(deadband(-1.0, 0.015), -1.0);
        assert!((deadband(0.5075, 0.015) - 0.5).abs() < 1e-12);
    }

    /// The ramp's value, slope, curvature and integral are each other's derivatives on
    /// every branch, all continuous at 0 and ε (the curvature excepted), and the integral
    /// starts at 0; `ramp_inverse` undoes the value.
    #[test]
    fn ramp_terms_are_derivatives_of_each_other_and_continuous() {
        let eps = 1e4;
        for x in [-3e3, 2e3, 7e3, 1.5e4, 4e4] {
            let r = ramp(x, eps);
            let h = 1e-3;
            let (p, m) = (ramp(x + h, eps), ramp(x - h, eps));
            let d = |a: f64, b: f64| (a - b) / (2.0 * h);
            assert!(
                (d(p.integral, m.integral) - r.value).abs() < 1e-6 * r.value.max(1.0),
                "{x}"
            );
            assert!((d(p.value, m.value) - r.slope).abs() < 1e-6, "{x}");
            assert!((d(p.slope, m.slope) - r.curvature).abs() < 1e-9, "{x}");
        }
        for edge in [0.0, eps] {
            let (a, b) = (ramp(edge - 1e-9, eps), ramp(edge + 1e-9, eps));
            assert!((a.value - b.value).abs() < 1e-8);
            assert!((a.slope - b.slope).abs() < 1e-9);
            assert!(
                (a.integral - b.integral).abs() < 1e-4,
                "{edge}: {} vs {}",
                a.integral,
                b.integral
            );
        }
        assert_eq!(ramp(0.0, eps).integral, 0.0);
        for y in [10.0, 4e3, 5e3, 2e4] {
            assert!(
                (ramp(ramp_inverse(y, eps), eps).value - y).abs() < 1e-9 * y,
                "{y}"
            );
        }
    }
}
