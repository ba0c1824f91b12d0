//! The hydraulic oil's temperature laws: what the leakage, the motors' viscous friction and
//! the oil stiffness do when the oil is colder or warmer than its 40 °C reference.
//!
//! * **Viscosity**: the Walther equation of ASTM D341, `log₁₀ log₁₀(ν + 0.7) = A − B·log₁₀ T`
//!   (ν in mm²/s, T in K), through the two points that define an ISO VG 46 mineral oil of
//!   viscosity index ≈ 100: ν = 46 mm²/s at 40 °C and 6.8 mm²/s at 100 °C. It gives
//!   ≈ 134 mm²/s at 20 °C and ≈ 577 mm²/s at 0 °C (the test below). The dynamic viscosity μ = ρ·ν adds the
//!   oil's thermal expansion, ρ = ρ₄₀·(1 − α·(T − T₄₀)) with α = 6.5·10⁻⁴ K⁻¹.
//! * **Leakage** through the motors' clearances is laminar: C_tm ∝ 1/μ.
//! * **Viscous friction** in the motors is shear in oil films: b_m ∝ μ.
//! * **Bulk modulus**: β = β₄₀·exp(−k_β·(T − T₄₀)) with k_β = 0.005 K⁻¹, the order of the
//!   decrease (0.4–0.6 % per kelvin) that handbooks tabulate for mineral oils free of air;
//!   an assumed coefficient, not a fit to one oil.
//!
//! The actuator parameters `beta`, `C_tm` and `b_m` are the values at 40 °C; [`at`] gives
//! them at another oil temperature.
use crate::actuator::ActuatorParams;

/// The reference temperature of the oil data (K): 40 °C.
pub const REFERENCE_TEMPERATURE: f64 = 313.15;
/// ISO VG 46 kinematic viscosities (mm²/s) at 40 °C and 100 °C.
pub const NU_40: f64 = 46.0;
pub const NU_100: f64 = 6.8;
/// Thermal expansion coefficient of the density (1/K).
pub const EXPANSION: f64 = 6.5e-4;
/// Relative decrease of the bulk modulus per kelvin.
pub const BULK_MODULUS_COEFFICIENT: f64 = 0.005;

fn walther(nu: f64) -> f64 {
    libm::log10(libm::log10(nu + 0.7))
}

/// Kinematic viscosity at `t` kelvin (mm²/s), ASTM D341 through the ISO VG 46 points.
pub fn kinematic_viscosity(t: f64) -> f64 {
    let (t40, t100) = (REFERENCE_TEMPERATURE, REFERENCE_TEMPERATURE + 60.0);
    let b = (walther(NU_40) - walther(NU_100)) / (libm::log10(t100) - libm::log10(t40));
    let a = walther(NU_40) + b * libm::log10(t40);
    libm::pow(10.0, libm::pow(10.0, a - b * libm::log10(t))) - 0.7
}

/// Dynamic viscosity relative to 40 °C, μ(T)/μ₄₀.
pub fn viscosity_ratio(t: f64) -> f64 {
    let dt = t - REFERENCE_TEMPERATURE;
    kinematic_viscosity(t) / NU_40 * (1.0 - EXPANSION * dt)
}

/// Bulk modulus relative to 40 °C, β(T)/β₄₀.
pub fn bulk_modulus_ratio(t: f64) -> f64 {
    libm::exp(-BULK_MODULUS_COEFFICIENT * (t - REFERENCE_TEMPERATURE))
}

/// The actuator parameters (given at 40 °C) at oil temperature `t` (K): leakage, viscous
/// friction and bulk modulus moved by the laws above; exactly the parameters at 40 °C.
pub fn at(p: &ActuatorParams, t: f64) -> ActuatorParams {
    if t == REFERENCE_TEMPERATURE {
        return p.clone();
    }
    let mu = viscosity_ratio(t);
    ActuatorParams {
        leakage: p.leakage / mu,
        motor_viscous: p.motor_viscous * mu,
        bulk_modulus: p.bulk_modulus * bulk_modulus_ratio(t),
        ..p.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn walther_passes_its_points_and_gives_the_iso_vg_46_viscosity_at_20_celsius() {
        assert!((kinematic_viscosity(313.15) - 46.0).abs() < 1e-9);
        assert!((kinematic_viscosity(373.15) - 6.8).abs() < 1e-9);
        // ISO VG 46 oils of VI ≈ 100 list about 130 mm²/s at 20 °C and 550–600 at 0 °C
        let nu20 = kinematic_viscosity(293.15);
        assert!((120.0..140.0).contains(&nu20), "{nu20}");
        let nu0 = kinematic_viscosity(273.15);
        assert!((550.0..600.0).contains(&nu0), "{nu0}");
        assert!((viscosity_ratio(REFERENCE_TEMPERATURE) - 1.0).abs() < 1e-12);
        println!("ν(20 °C) = {nu20:.1} mm²/s, ν(0 °C) = {nu0:.1} mm²/s");
    }

    /// The laws as hydraulics/README.md states them: μ/μ₄₀ = (ν/ν₄₀)·(1 − α(T − T₄₀)) with
    /// α = 6.5·10⁻⁴ /K, leakage ÷ μ/μ₄₀, viscous friction × μ/μ₄₀, β × exp(−0.005 (T − T₄₀)).
    #[test]
    fn the_parameters_move_by_the_documented_laws() {
        let p = crate::defaults::joint(3);
        for t in [263.15, 293.15, 353.15] {
            let dt = t - 313.15;
            let mu = kinematic_viscosity(t) / 46.0 * (1.0 - 6.5e-4 * dt);
            assert!((viscosity_ratio(t) / mu - 1.0).abs() < 1e-14, "{t}");
            let q = at(&p, t);
            assert!((q.leakage * mu / p.leakage - 1.0).abs() < 1e-14);
            assert!((q.motor_viscous / (p.motor_viscous * mu) - 1.0).abs() < 1e-14);
            let beta = p.bulk_modulus * (-0.005 * dt).exp();
            assert!((q.bulk_modulus / beta - 1.0).abs() < 1e-14);
            assert_eq!((q.displacement, q.volume), (p.displacement, p.volume));
        }
    }

    #[test]
    fn cold_oil_leaks_less_rubs_more_and_is_stiffer() {
        let p = crate::defaults::joint(2);
        assert_eq!(at(&p, REFERENCE_TEMPERATURE), p);
        let cold = at(&p, 273.15);
        assert!(cold.leakage < p.leakage / 5.0);
        assert!(cold.motor_viscous > 5.0 * p.motor_viscous);
        assert!((cold.bulk_modulus / p.bulk_modulus - (0.2f64).exp()).abs() < 1e-12);
        let hot = at(&p, 343.15);
        assert!(hot.leakage > p.leakage && hot.bulk_modulus < p.bulk_modulus);
    }
}
