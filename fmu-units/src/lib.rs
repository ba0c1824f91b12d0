//! Units as FMI writes them: a unit string parsed into the exponents of the SI base units
//! (and rad, which FMI counts as one) and the factor and offset that take a value in it to
//! SI (`SI value = factor · value + offset`, as the `<BaseUnit>` of FMI 2.0 and 3.0 defines).
//!
//! The grammar is the unit-expression syntax of the Modelica language, which FMUs from
//! Modelica tools use:
//!
//! ```text
//! unit       := "1" | factors [ "/" factor ]       "N.m/rad", "1/s", "J/(kg.K)"
//! factors    := factor { "." factor }              a product is written with "."
//! factor     := operand [ exponent ]               "m2", "s-2", "cm3"
//! operand    := [prefix] symbol | "(" unit ")"     "kPa", "mm", "(kg.m)"
//! ```
//!
//! with the SI prefixes (`Y` … `a`, `u` or `µ` for micro, `da` for deca) and the symbols of
//! [`SYMBOLS`]: the base units (`kg`, with the prefixes on `g`), the named derived units, and
//! the customary ones a display needs (`min`, `h`, `d`, `L`, `bar`, `deg`, `rev`, `rpm`, `%`,
//! `ppm`). A whole symbol is matched before a prefix is split off, so `cd` is the candela,
//! `min` the minute and `Pa` the pascal, while `ms` is a millisecond (a product is never
//! written without its dot). `degC` and `degF`, which have an offset, stand only on their own.
//!
//! [`CATALOGUE`] holds the units this exporter offers display units for out of the box (`Pa`
//! with `MPa` and `bar`, `K` with `degC`, …); [`resolve`] takes a unit from it by its name,
//! and any other from the grammar. This crate has no dependencies, so the derive checks a
//! literal unit at compile time with the same code the packager runs.
#![forbid(unsafe_code)]

mod catalogue;
mod grammar;

pub use catalogue::{lookup, CATALOGUE};
pub use grammar::{parse, UnitError, SYMBOLS};

/// Exponents of the SI base units (kg, m, s, A, K, mol, cd) plus rad, and the factor and
/// offset that take a value in the unit to SI: `SI = factor · value + offset`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
    pub factor: f64,
    pub offset: f64,
}

/// A display unit of a unit: `display value = factor · value + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnitDef {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// A unit with its base-unit definition and the display units it offers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitDef {
    pub name: &'static str,
    pub base: BaseUnit,
    pub display: &'static [DisplayUnitDef],
}

impl BaseUnit {
    /// The coherent SI unit kg^kg·m^m·s^s·A^a·K^k·rad^rad (factor 1, offset 0; mol and cd
    /// 0). [`parse`] says the same from a string: `parse("W/K")`.
    pub const fn si(kg: i32, m: i32, s: i32, a: i32, k: i32, rad: i32) -> Self {
        BaseUnit {
            kg,
            m,
            s,
            a,
            k,
            mol: 0,
            cd: 0,
            rad,
            factor: 1.0,
            offset: 0.0,
        }
    }

    /// The eight exponents, in the order kg, m, s, A, K, mol, cd, rad.
    pub fn dimension(&self) -> [i32; 8] {
        [
            self.kg, self.m, self.s, self.a, self.k, self.mol, self.cd, self.rad,
        ]
    }

    /// Whether `other` measures the same quantity (the same exponents).
    pub fn same_dimension(&self, other: &BaseUnit) -> bool {
        self.dimension() == other.dimension()
    }

    /// The dimension as a unit string of base units, `kg.m2.s-3.K-1` (`1` for none).
    pub fn dimension_text(&self) -> String {
        const NAMES: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];
        let parts: Vec<String> = NAMES
            .iter()
            .zip(self.dimension())
            .filter(|(_, e)| *e != 0)
            .map(|(n, e)| {
                if e == 1 {
                    n.to_string()
                } else {
                    format!("{n}{e}")
                }
            })
            .collect();
        if parts.is_empty() {
            "1".into()
        } else {
            parts.join(".")
        }
    }

    /// The display unit `display` of this unit: its factor and offset (`display value =
    /// factor · value + offset`), or why it is none.
    pub fn display_in(&self, display: &BaseUnit) -> Option<(f64, f64)> {
        if !self.same_dimension(display) {
            return None;
        }
        // SI = f_u · v + o_u = f_d · w + o_d  ⇒  w = (f_u / f_d) · v + (o_u − o_d) / f_d
        Some((
            self.factor / display.factor,
            (self.offset - display.offset) / display.factor,
        ))
    }
}

/// A unit as a description needs it: its name, base unit and display units (owned, as a
/// unit from the grammar is made at run time).
#[derive(Debug, Clone, PartialEq)]
pub struct Resolved {
    pub name: String,
    pub base: BaseUnit,
    /// (name, factor, offset), `display value = factor · value + offset`
    pub display: Vec<(String, f64, f64)>,
    /// Whether the unit is defined by hand ([`CATALOGUE`] or a model's own), else read by the
    /// grammar.
    pub catalogued: bool,
}

/// The unit `name`: the catalogue's entry of that name with its display units, else the
/// grammar's reading of it with none.
pub fn resolve(name: &str) -> Result<Resolved, UnitError> {
    if let Some(u) = lookup(name) {
        return Ok(Resolved::of(u));
    }
    Ok(Resolved {
        name: name.into(),
        base: parse(name)?,
        display: Vec::new(),
        catalogued: false,
    })
}

impl Resolved {
    /// A unit defined by hand (the catalogue's, or a model's own), with its display units.
    pub fn of(u: &UnitDef) -> Resolved {
        Resolved {
            name: u.name.into(),
            base: u.base,
            display: u
                .display
                .iter()
                .map(|d| (d.name.to_string(), d.factor, d.offset))
                .collect(),
            catalogued: true,
        }
    }

    /// Adds the display unit `display` (from the grammar) unless the unit has it already;
    /// the error says why it is not a display unit of this one and which are.
    pub fn add_display(&mut self, display: &str) -> Result<(), String> {
        if self.display.iter().any(|d| d.0 == display) {
            return Ok(());
        }
        let fail = |why: String| {
            let offered: Vec<&str> = self.display.iter().map(|d| d.0.as_str()).collect();
            let offered = if offered.is_empty() {
                String::new()
            } else {
                format!("'{}', or ", offered.join("', '"))
            };
            format!(
                "display unit '{display}' of '{}': {why}; valid are {offered}any unit of dimension {}",
                self.name,
                self.base.dimension_text()
            )
        };
        let d = parse(display).map_err(|e| fail(e.to_string()))?;
        let (factor, offset) = self.base.display_in(&d).ok_or_else(|| {
            fail(format!(
                "its dimension is {}, not {}",
                d.dimension_text(),
                self.base.dimension_text()
            ))
        })?;
        self.display.push((display.to_string(), factor, offset));
        Ok(())
    }
}
