//! The catalogue: the units this exporter offers display units for out of the box, each
//! with its SI definition (checked against the grammar's reading of its name, and against
//! an independent parser in model-description's tests).

use crate::{BaseUnit, DisplayUnitDef, UnitDef};

const fn b(kg: i32, m: i32, s: i32, k: i32, rad: i32) -> BaseUnit {
    BaseUnit::si(kg, m, s, 0, k, rad)
}

const fn d(name: &'static str, factor: f64, offset: f64) -> DisplayUnitDef {
    DisplayUnitDef {
        name,
        factor,
        offset,
    }
}

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// All units known to the exporter.
pub const CATALOGUE: &[UnitDef] = &[
    UnitDef {
        name: "m",
        base: b(0, 1, 0, 0, 0),
        display: &[d("mm", 1e3, 0.0), d("um", 1e6, 0.0)],
    },
    UnitDef {
        name: "m2",
        base: b(0, 2, 0, 0, 0),
        display: &[d("cm2", 1e4, 0.0)],
    },
    UnitDef {
        name: "m/s",
        base: b(0, 1, -1, 0, 0),
        display: &[d("mm/s", 1e3, 0.0)],
    },
    UnitDef {
        name: "m/s2",
        base: b(0, 1, -2, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "m3",
        base: b(0, 3, 0, 0, 0),
        display: &[d("L", 1e3, 0.0), d("cm3", 1e6, 0.0)],
    },
    UnitDef {
        name: "m3/s",
        base: b(0, 3, -1, 0, 0),
        display: &[d("L/min", 6e4, 0.0)],
    },
    UnitDef {
        name: "m3/rad",
        base: b(0, 3, 0, 0, -1),
        display: &[d("cm3/rev", 1e6 * 2.0 * std::f64::consts::PI, 0.0)],
    },
    UnitDef {
        name: "m3/(s.Pa)",
        base: b(-1, 4, 1, 0, 0),
        display: &[d("L/(min.bar)", 6e4 * 1e5, 0.0)],
    },
    UnitDef {
        name: "rad",
        base: b(0, 0, 0, 0, 1),
        display: &[d("deg", DEG, 0.0)],
    },
    UnitDef {
        name: "rad/s",
        base: b(0, 0, -1, 0, 1),
        display: &[
            d("deg/s", DEG, 0.0),
            d("rpm", 60.0 / (2.0 * std::f64::consts::PI), 0.0),
        ],
    },
    UnitDef {
        name: "rad/s2",
        base: b(0, 0, -2, 0, 1),
        display: &[d("deg/s2", DEG, 0.0)],
    },
    UnitDef {
        name: "s",
        base: b(0, 0, 1, 0, 0),
        display: &[d("ms", 1e3, 0.0)],
    },
    UnitDef {
        name: "1/s",
        base: b(0, 0, -1, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "Hz",
        base: b(0, 0, -1, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "kg",
        base: b(1, 0, 0, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "kg.m2",
        base: b(1, 2, 0, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "N",
        base: b(1, 1, -2, 0, 0),
        display: &[d("kN", 1e-3, 0.0)],
    },
    UnitDef {
        name: "N/m",
        base: b(1, 0, -2, 0, 0),
        display: &[d("N/mm", 1e-3, 0.0)],
    },
    UnitDef {
        name: "N.s/m",
        base: b(1, 0, -1, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "N.m",
        base: b(1, 2, -2, 0, 0),
        display: &[d("kN.m", 1e-3, 0.0)],
    },
    UnitDef {
        name: "N.m/rad",
        base: b(1, 2, -2, 0, -1),
        display: &[d("N.m/deg", 1.0 / DEG, 0.0)],
    },
    UnitDef {
        name: "N.m.s/rad",
        base: b(1, 2, -1, 0, -1),
        display: &[],
    },
    UnitDef {
        name: "Pa",
        base: b(1, -1, -2, 0, 0),
        display: &[d("MPa", 1e-6, 0.0), d("bar", 1e-5, 0.0)],
    },
    UnitDef {
        name: "K",
        base: b(0, 0, 0, 1, 0),
        display: &[d("degC", 1.0, -273.15)],
    },
    UnitDef {
        name: "1/K",
        base: b(0, 0, 0, -1, 0),
        display: &[],
    },
    UnitDef {
        name: "1",
        base: b(0, 0, 0, 0, 0),
        display: &[d("%", 100.0, 0.0)],
    },
    UnitDef {
        name: "J",
        base: b(1, 2, -2, 0, 0),
        display: &[d("kJ", 1e-3, 0.0)],
    },
    UnitDef {
        name: "W",
        base: b(1, 2, -3, 0, 0),
        display: &[d("kW", 1e-3, 0.0)],
    },
];

/// The definition of `name`, or `None` when the catalogue does not know it.
pub fn lookup(name: &str) -> Option<&'static UnitDef> {
    CATALOGUE.iter().find(|u| u.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_names_are_unique_and_display_units_unique_per_unit() {
        for (i, u) in CATALOGUE.iter().enumerate() {
            assert!(
                CATALOGUE[i + 1..].iter().all(|o| o.name != u.name),
                "{}",
                u.name
            );
            for (j, du) in u.display.iter().enumerate() {
                assert!(u.display[j + 1..].iter().all(|o| o.name != du.name));
                assert!(du.factor.is_finite() && du.factor != 0.0);
            }
        }
    }

    #[test]
    fn display_factors_convert_as_named() {
        let mm = lookup("m").unwrap().display[0];
        assert_eq!(mm.factor * 0.0025, 2.5);
        let degc = lookup("K").unwrap().display[0];
        assert!((degc.factor * 293.15 + degc.offset - 20.0).abs() < 1e-12);
        let lpm = lookup("m3/s").unwrap().display[0];
        assert!((lpm.factor * (10.0 / 60000.0) - 10.0).abs() < 1e-12);
        assert!(lookup("furlong").is_none());
    }
}
