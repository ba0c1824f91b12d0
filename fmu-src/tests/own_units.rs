//! A model's own units (`FmuModel::units`) beside the catalogue: ampere, volt and watt
//! for a small DC motor, and a non-SI unit with a factor. They reach the description
//! with their exponents, factors and display units, in a stable order after the
//! catalogue's; malformed ones are packaging errors, and without them the unit grammar
//! reads the same names to the same definitions.
use crate::test_model;
use fmu_src::describe::describe;
use fmu_src::model_description::units::{BaseUnit, DisplayUnitDef, UnitDef};
use fmu_src::model_description::{rules, ModelDescription};
use fmu_src::{FmuModel, Log, ModelError, ModelInfo, StepEnd, TableCache, Variable, VariableTable};
use serde::{Deserialize, Serialize};

const fn base(kg: i32, m: i32, s: i32, a: i32) -> BaseUnit {
    BaseUnit::si(kg, m, s, a, 0, 0)
}

static MOTOR_UNITS: &[UnitDef] = &[
    UnitDef {
        name: "A",
        base: base(0, 0, 0, 1),
        display: &[DisplayUnitDef {
            name: "mA",
            factor: 1000.0,
            offset: 0.0,
        }],
    },
    UnitDef {
        name: "V",
        base: base(1, 2, -3, -1),
        display: &[],
    },
    UnitDef {
        name: "W",
        base: base(1, 2, -3, 0),
        display: &[DisplayUnitDef {
            name: "kW",
            factor: 1e-3,
            offset: 0.0,
        }],
    },
    // a non-SI unit: 1 bar = 1e5 Pa
    UnitDef {
        name: "bar",
        base: BaseUnit {
            factor: 1e5,
            ..base(1, -1, -2, 0)
        },
        display: &[],
    },
];

#[derive(Debug, Clone, Serialize, Deserialize)]
struct Motor<const UNITS: usize> {
    i: f64,
    u: f64,
    p_oil: f64,
    x: f64,
}

static INFO: ModelInfo = test_model::info("Motor", "a DC motor");

/// The unit sets the tests try: 0 the motor's, 1 none, 2 a duplicate, 3 a zero factor.
fn unit_set(k: usize) -> &'static [UnitDef] {
    static DUP: &[UnitDef] = &[
        UnitDef {
            name: "A",
            base: base(0, 0, 0, 1),
            display: &[],
        },
        UnitDef {
            name: "A",
            base: base(0, 0, 0, 1),
            display: &[],
        },
    ];
    static ZERO: &[UnitDef] = &[UnitDef {
        name: "A",
        base: BaseUnit {
            factor: 0.0,
            ..base(0, 0, 0, 1)
        },
        display: &[],
    }];
    match k {
        0 => MOTOR_UNITS,
        1 => &[],
        2 => DUP,
        _ => ZERO,
    }
}

impl<const UNITS: usize> FmuModel for Motor<UNITS> {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn units() -> &'static [UnitDef] {
        unit_set(UNITS)
    }
    fn build_table() -> VariableTable<Self> {
        type V<const K: usize> = Variable<Motor<K>>;
        VariableTable::new(vec![
            V::<UNITS>::real(1, "i", |m| m.i)
                .set_real(|m, x| m.i = x)
                .input()
                .units("A", "mA"),
            V::<UNITS>::real(2, "u", |m| m.u).output().unit("V"),
            V::<UNITS>::real(3, "power", |m| m.u * m.i)
                .output()
                .units("W", "kW"),
            V::<UNITS>::real(4, "p_oil", |m| m.p_oil)
                .set_real(|m, x| m.p_oil = x)
                .fixed()
                .unit("bar"),
            V::<UNITS>::real(5, "x", |m| m.x).output().units("m", "mm"),
        ])
        .expect("table")
    }
    fn table_cache() -> &'static TableCache<Self> {
        test_model::leaked_cache()
    }
    fn new() -> Self {
        Motor {
            i: 2.0,
            u: 12.0,
            p_oil: 3.0,
            x: 0.0,
        }
    }
    fn initialize(&mut self, _t0: f64, _log: &mut Log) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, h: f64, _log: &mut Log) -> Result<StepEnd, ModelError> {
        self.x += 1e-3 * self.i * h;
        Ok(StepEnd::Continue)
    }
}

#[test]
fn the_models_units_reach_the_description_after_the_catalogues() {
    let md = describe::<Motor<0>>().unwrap();
    assert!(rules::check(&md).is_empty(), "{:?}", rules::check(&md));
    let xml = md.to_xml().unwrap();
    let back = ModelDescription::from_xml(&xml).unwrap();
    let units = back.unit_definitions.unwrap().units;
    let names: Vec<&str> = units.iter().map(|u| u.name.as_str()).collect();
    // the catalogue's "m" first, then the model's own in its order (those used)
    assert_eq!(names, ["m", "A", "V", "W", "bar"]);
    let unit = |n: &str| units.iter().find(|u| u.name == n).unwrap().clone();
    let a = unit("A");
    let b = a.base_unit.unwrap();
    assert_eq!((b.a, b.kg, b.m, b.s), (1, 0, 0, 0));
    assert_eq!(a.display_units[0].name, "mA");
    assert_eq!(a.display_units[0].factor.map(|f| f.0), Some(1000.0));
    let v = unit("V").base_unit.unwrap();
    assert_eq!((v.kg, v.m, v.s, v.a), (1, 2, -3, -1));
    let bar = unit("bar").base_unit.unwrap();
    assert_eq!(
        bar.factor.map(|f| f.0),
        Some(1e5),
        "a non-SI factor is written"
    );
    assert_eq!(bar.offset, None);
    assert_eq!(unit("W").display_units[0].factor.map(|f| f.0), Some(1e-3));
    let compact: String = xml.split_whitespace().collect();
    assert!(
        compact.contains(
            r#"<Unitname="A"><BaseUnitA="1"/><DisplayUnitname="mA"factor="1000"/></Unit>"#
        ),
        "{xml}"
    );
}

#[test]
fn without_its_own_units_the_grammar_reads_them_alike() {
    // A, mA, V, W, kW and bar are unit expressions: without FmuModel::units the grammar
    // defines them, to the same exponents and factors as the hand-written definitions
    let own = describe::<Motor<0>>()
        .unwrap()
        .unit_definitions
        .unwrap()
        .units;
    let read = describe::<Motor<1>>()
        .unwrap()
        .unit_definitions
        .unwrap()
        .units;
    assert_eq!(read.len(), own.len());
    for u in &own {
        let r = read.iter().find(|r| r.name == u.name).unwrap();
        let (a, b) = (u.base_unit.clone().unwrap(), r.base_unit.clone().unwrap());
        assert_eq!(
            (a.kg, a.m, a.s, a.a, a.k, a.rad),
            (b.kg, b.m, b.s, b.a, b.k, b.rad),
            "{}",
            u.name
        );
        assert_eq!(a.factor.map(|f| f.0), b.factor.map(|f| f.0), "{}", u.name);
        for d in &u.display_units {
            let rd = r.display_units.iter().find(|x| x.name == d.name).unwrap();
            let (f, g) = (d.factor.unwrap().0, rd.factor.unwrap().0);
            assert!((f - g).abs() <= 1e-15 * f.abs(), "{}: {f} vs {g}", d.name);
        }
    }
}

#[test]
fn malformed_units_are_refused_with_their_name() {
    let e = describe::<Motor<2>>().unwrap_err();
    assert!(e.contains("model unit 'A': declared twice"), "{e}");
    let e = describe::<Motor<3>>().unwrap_err();
    assert!(
        e.contains("model unit 'A': factor 0 and offset 0 must be finite, the factor non-zero"),
        "{e}"
    );
}
