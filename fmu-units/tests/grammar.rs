//! The grammar against the hand-written catalogue (two independent readings of the same
//! names), against units worked out by hand, and on strings that are not units.
use fmu_units::{parse, resolve, BaseUnit, CATALOGUE};
use std::f64::consts::PI;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs())
}

#[test]
fn every_catalogue_unit_and_display_unit_reads_as_the_catalogue_defines_it() {
    for u in CATALOGUE {
        let p = parse(u.name).unwrap_or_else(|e| panic!("{e}"));
        assert!(
            p.same_dimension(&u.base),
            "{}: {p:?} vs {:?}",
            u.name,
            u.base
        );
        assert!(close(p.factor, u.base.factor), "{}", u.name);
        for d in u.display {
            let pd = parse(d.name).unwrap_or_else(|e| panic!("{}: {e}", u.name));
            let (f, o) = p
                .display_in(&pd)
                .unwrap_or_else(|| panic!("{} is no display unit of {}", d.name, u.name));
            assert!(
                close(f, d.factor),
                "{} of {}: {f} vs {}",
                d.name,
                u.name,
                d.factor
            );
            assert!((o - d.offset).abs() < 1e-9, "{} of {}", d.name, u.name);
        }
    }
}

fn dims(kg: i32, m: i32, s: i32, a: i32, k: i32, rad: i32) -> [i32; 8] {
    BaseUnit::si(kg, m, s, a, k, rad).dimension()
}

#[test]
fn the_units_a_thermal_model_needs_read_as_worked_out_by_hand() {
    let cases: [(&str, [i32; 8], f64); 12] = [
        ("J/K", dims(1, 2, -2, 0, -1, 0), 1.0),
        ("W/K", dims(1, 2, -3, 0, -1, 0), 1.0),
        ("K/s", dims(0, 0, -1, 0, 1, 0), 1.0),
        ("kg/h", dims(1, 0, -1, 0, 0, 0), 1.0 / 3600.0),
        ("J/(kg.K)", dims(0, 2, -2, 0, -1, 0), 1.0),
        ("W/(m2.K)", dims(1, 0, -3, 0, -1, 0), 1.0),
        ("ppm", dims(0, 0, 0, 0, 0, 0), 1e-6),
        ("m3/s", dims(0, 3, -1, 0, 0, 0), 1.0),
        ("L/min", dims(0, 3, -1, 0, 0, 0), 1e-3 / 60.0),
        ("kW.h", dims(1, 2, -2, 0, 0, 0), 3.6e6),
        ("cm3", dims(0, 3, 0, 0, 0, 0), 1e-6),
        ("(kg.m)2/s", dims(2, 2, -1, 0, 0, 0), 1.0),
    ];
    for (u, d, f) in cases {
        let p = parse(u).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(p.dimension(), d, "{u}");
        assert!(close(p.factor, f), "{u}: {} vs {f}", p.factor);
        assert_eq!(p.offset, 0.0);
    }
    // whole symbols before prefixes: the candela, the minute, the pascal, the hour, tesla
    for (u, d, f) in [
        ("cd", [0, 0, 0, 0, 0, 0, 1, 0], 1.0),
        ("min", dims(0, 0, 1, 0, 0, 0), 60.0),
        ("Pa", dims(1, -1, -2, 0, 0, 0), 1.0),
        ("hPa", dims(1, -1, -2, 0, 0, 0), 100.0),
        ("h", dims(0, 0, 1, 0, 0, 0), 3600.0),
        ("ms", dims(0, 0, 1, 0, 0, 0), 1e-3),
        ("T", dims(1, 0, -2, -1, 0, 0), 1.0),
        ("TJ", dims(1, 2, -2, 0, 0, 0), 1e12),
        ("µm", dims(0, 1, 0, 0, 0, 0), 1e-6),
        ("dam", dims(0, 1, 0, 0, 0, 0), 10.0),
        ("mmol/L", [0, -3, 0, 0, 0, 1, 0, 0], 1.0),
        ("rev/min", dims(0, 0, -1, 0, 0, 1), 2.0 * PI / 60.0),
    ] {
        let p = parse(u).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(p.dimension(), d, "{u}");
        assert!(close(p.factor, f), "{u}: {} vs {f}", p.factor);
    }
}

#[test]
fn display_units_convert_with_factor_and_offset() {
    let mut flow = resolve("kg/s").unwrap();
    assert!(!flow.catalogued && flow.display.is_empty());
    flow.add_display("kg/h").unwrap();
    assert_eq!(flow.display[0].0, "kg/h");
    assert!(close(flow.display[0].1, 3600.0));
    let mut t = resolve("K").unwrap();
    t.add_display("degF").unwrap();
    let (_, f, o) = t.display.iter().find(|d| d.0 == "degF").unwrap().clone();
    // 293.15 K = 68 °F
    assert!((f * 293.15 + o - 68.0).abs() < 1e-9, "{f} {o}");
    let mut one = resolve("1").unwrap();
    one.add_display("ppm").unwrap();
    assert!(close(
        one.display.iter().find(|d| d.0 == "ppm").unwrap().1,
        1e6
    ));
}

#[test]
fn a_wrong_display_unit_says_which_are_valid() {
    let mut p = resolve("Pa").unwrap();
    let e = p.add_display("N").unwrap_err();
    assert!(
        e.contains("'MPa', 'bar', or any unit of dimension kg.m-1.s-2"),
        "{e}"
    );
    assert!(e.contains("its dimension is kg.m.s-2"), "{e}");
    let mut q = resolve("W/K").unwrap();
    let e = q.add_display("kW/degC").unwrap_err();
    assert!(e.contains("offset"), "{e}");
    let e = q.add_display("kW").unwrap_err();
    assert!(
        e.contains("valid are any unit of dimension kg.m2.s-3.K-1"),
        "{e}"
    );
}

#[test]
fn strings_that_are_not_units_are_refused_with_where_and_why() {
    for (u, says) in [
        ("", "empty"),
        ("N m", "a product is written with '.'"),
        ("N*m", "a product is written with '.'"),
        ("m^2", "an exponent follows its symbol"),
        ("W/m2/K", "a second '/'"),
        ("kg/hr", "unknown unit symbol 'hr'"),
        ("Nm", "a product is written with '.'"),
        ("furlong", "unknown unit symbol 'furlong'"),
        ("degC.m", "stands only on its own"),
        ("J/(kg.K", "a ')' was expected"),
        ("m)", "a ')' without its '('"),
        ("m0", "an exponent of 0"),
        ("m-", "a sign with no exponent"),
        ("10/s", "a unit symbol was expected"),
        (" m", "spaces"),
        ("m2147483648", "too large"),
        ("Em99", "out of range"),
        ("kmin", "unknown unit symbol 'kmin'"),
    ] {
        let e = parse(u).expect_err(u).to_string();
        assert!(e.contains(says), "{u:?}: {e}");
    }
}
