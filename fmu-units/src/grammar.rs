//! The unit grammar: a recursive-descent parser over the string (see the crate's docs).

use crate::BaseUnit;
use std::f64::consts::PI;

/// Why a string is not a unit, with where in it.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitError {
    /// The string parsed.
    pub unit: String,
    /// The byte offset in it where the problem is.
    pub at: usize,
    pub why: String,
}

impl std::fmt::Display for UnitError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "'{}' is not a unit", self.unit)?;
        if self.at > 0 && self.at < self.unit.len() {
            write!(f, " (at '{}')", &self.unit[self.at..])?;
        }
        write!(f, ": {}", self.why)
    }
}

impl std::error::Error for UnitError {}

/// One unit symbol: its name, exponents (kg, m, s, A, K, mol, cd, rad), the size of one of
/// it in SI, whether SI prefixes apply to it, and its offset (only `degC`, `degF`).
pub struct Symbol {
    pub name: &'static str,
    pub dim: [i32; 8],
    pub size: f64,
    pub prefixes: bool,
    pub offset: f64,
}

const fn sym(name: &'static str, dim: [i32; 8], size: f64, prefixes: bool) -> Symbol {
    Symbol {
        name,
        dim,
        size,
        prefixes,
        offset: 0.0,
    }
}

/// The symbols the grammar knows.
pub const SYMBOLS: &[Symbol] = &[
    // the base units (kg through its gram), and rad and sr, which FMI counts
    sym("g", [1, 0, 0, 0, 0, 0, 0, 0], 1e-3, true),
    sym("m", [0, 1, 0, 0, 0, 0, 0, 0], 1.0, true),
    sym("s", [0, 0, 1, 0, 0, 0, 0, 0], 1.0, true),
    sym("A", [0, 0, 0, 1, 0, 0, 0, 0], 1.0, true),
    sym("K", [0, 0, 0, 0, 1, 0, 0, 0], 1.0, true),
    sym("mol", [0, 0, 0, 0, 0, 1, 0, 0], 1.0, true),
    sym("cd", [0, 0, 0, 0, 0, 0, 1, 0], 1.0, true),
    sym("rad", [0, 0, 0, 0, 0, 0, 0, 1], 1.0, true),
    sym("sr", [0, 0, 0, 0, 0, 0, 0, 2], 1.0, false),
    // the named derived units
    sym("Hz", [0, 0, -1, 0, 0, 0, 0, 0], 1.0, true),
    sym("N", [1, 1, -2, 0, 0, 0, 0, 0], 1.0, true),
    sym("Pa", [1, -1, -2, 0, 0, 0, 0, 0], 1.0, true),
    sym("J", [1, 2, -2, 0, 0, 0, 0, 0], 1.0, true),
    sym("W", [1, 2, -3, 0, 0, 0, 0, 0], 1.0, true),
    sym("C", [0, 0, 1, 1, 0, 0, 0, 0], 1.0, true),
    sym("V", [1, 2, -3, -1, 0, 0, 0, 0], 1.0, true),
    sym("F", [-1, -2, 4, 2, 0, 0, 0, 0], 1.0, true),
    sym("Ohm", [1, 2, -3, -2, 0, 0, 0, 0], 1.0, true),
    sym("S", [-1, -2, 3, 2, 0, 0, 0, 0], 1.0, true),
    sym("Wb", [1, 2, -2, -1, 0, 0, 0, 0], 1.0, true),
    sym("T", [1, 0, -2, -1, 0, 0, 0, 0], 1.0, true),
    sym("H", [1, 2, -2, -2, 0, 0, 0, 0], 1.0, true),
    sym("lm", [0, 0, 0, 0, 0, 0, 1, 2], 1.0, true),
    sym("lx", [0, -2, 0, 0, 0, 0, 1, 2], 1.0, true),
    sym("Bq", [0, 0, -1, 0, 0, 0, 0, 0], 1.0, true),
    sym("Gy", [0, 2, -2, 0, 0, 0, 0, 0], 1.0, true),
    sym("Sv", [0, 2, -2, 0, 0, 0, 0, 0], 1.0, true),
    sym("kat", [0, 0, -1, 0, 0, 1, 0, 0], 1.0, false),
    // customary units a display needs
    sym("min", [0, 0, 1, 0, 0, 0, 0, 0], 60.0, false),
    sym("h", [0, 0, 1, 0, 0, 0, 0, 0], 3600.0, false),
    sym("d", [0, 0, 1, 0, 0, 0, 0, 0], 86400.0, false),
    sym("L", [0, 3, 0, 0, 0, 0, 0, 0], 1e-3, true),
    sym("l", [0, 3, 0, 0, 0, 0, 0, 0], 1e-3, true),
    sym("t", [1, 0, 0, 0, 0, 0, 0, 0], 1e3, false),
    sym("bar", [1, -1, -2, 0, 0, 0, 0, 0], 1e5, true),
    sym("deg", [0, 0, 0, 0, 0, 0, 0, 1], PI / 180.0, false),
    sym("rev", [0, 0, 0, 0, 0, 0, 0, 1], 2.0 * PI, false),
    sym("rpm", [0, 0, -1, 0, 0, 0, 0, 1], 2.0 * PI / 60.0, false),
    sym("%", [0; 8], 1e-2, false),
    sym("ppm", [0; 8], 1e-6, false),
    Symbol {
        name: "degC",
        dim: [0, 0, 0, 0, 1, 0, 0, 0],
        size: 1.0,
        prefixes: false,
        offset: 273.15,
    },
    Symbol {
        name: "degF",
        dim: [0, 0, 0, 0, 1, 0, 0, 0],
        size: 5.0 / 9.0,
        prefixes: false,
        offset: 459.67 * 5.0 / 9.0,
    },
];

const PREFIXES: &[(&str, f64)] = &[
    ("da", 1e1),
    ("Y", 1e24),
    ("Z", 1e21),
    ("E", 1e18),
    ("P", 1e15),
    ("T", 1e12),
    ("G", 1e9),
    ("M", 1e6),
    ("k", 1e3),
    ("h", 1e2),
    ("d", 1e-1),
    ("c", 1e-2),
    ("m", 1e-3),
    ("u", 1e-6),
    ("µ", 1e-6),
    ("n", 1e-9),
    ("p", 1e-12),
    ("f", 1e-15),
    ("a", 1e-18),
];

/// A quantity being built: exponents and size (offsets are handled apart).
#[derive(Clone, Copy)]
struct Q {
    dim: [i32; 8],
    size: f64,
}

impl Q {
    const ONE: Q = Q {
        dim: [0; 8],
        size: 1.0,
    };
    fn mul(self, o: Q) -> Q {
        let mut dim = self.dim;
        for (d, e) in dim.iter_mut().zip(o.dim) {
            *d += e;
        }
        Q {
            dim,
            size: self.size * o.size,
        }
    }
    fn pow(self, n: i32) -> Q {
        Q {
            dim: self.dim.map(|d| d * n),
            size: self.size.powi(n),
        }
    }
}

/// Parses a unit string into its base unit (exponents, factor, offset).
pub fn parse(unit: &str) -> Result<BaseUnit, UnitError> {
    let err = |at: usize, why: String| UnitError {
        unit: unit.to_string(),
        at,
        why,
    };
    if unit.trim().is_empty() {
        return Err(err(0, "an empty unit (leave the unit out instead)".into()));
    }
    if unit.trim() != unit {
        return Err(err(0, "spaces around it".into()));
    }
    // the symbols with an offset stand alone
    if let Some(s) = SYMBOLS.iter().find(|s| s.name == unit && s.offset != 0.0) {
        return Ok(base(
            Q {
                dim: s.dim,
                size: s.size,
            },
            s.offset,
        ));
    }
    let mut p = Parser { s: unit, at: 0 };
    let q = p.unit().map_err(|(at, why)| err(at, why))?;
    if p.at < unit.len() {
        return Err(err(p.at, p.unexpected()));
    }
    if !(q.size.is_finite() && q.size > 0.0) {
        return Err(err(0, format!("its factor {} is out of range", q.size)));
    }
    Ok(base(q, 0.0))
}

fn base(q: Q, offset: f64) -> BaseUnit {
    let [kg, m, s, a, k, mol, cd, rad] = q.dim;
    BaseUnit {
        kg,
        m,
        s,
        a,
        k,
        mol,
        cd,
        rad,
        factor: q.size,
        offset,
    }
}

struct Parser<'a> {
    s: &'a str,
    at: usize,
}

type Fail = (usize, String);

impl Parser<'_> {
    fn rest(&self) -> &str {
        &self.s[self.at..]
    }

    fn peek(&self) -> Option<char> {
        self.rest().chars().next()
    }

    fn unexpected(&self) -> String {
        match self.peek() {
            Some(' ') => "a space: a product is written with '.' (N.m), a quotient with '/'".into(),
            Some('*') => "'*': a product is written with '.' (N.m)".into(),
            Some('^') => "'^': an exponent follows its symbol directly (m2, s-2)".into(),
            Some('/') => "a second '/': put the denominator in parentheses (J/(kg.K))".into(),
            Some(')') => "a ')' without its '('".into(),
            Some(c) => format!("'{c}' is not expected here"),
            None => "the unit ends too early".into(),
        }
    }

    /// unit := "1" | factors [ "/" factor ]
    fn unit(&mut self) -> Result<Q, Fail> {
        let num = if self.rest().starts_with('1')
            && !self.rest()[1..].starts_with(|c: char| c.is_ascii_digit())
        {
            self.at += 1;
            Q::ONE
        } else {
            self.factors()?
        };
        if self.peek() == Some('/') {
            self.at += 1;
            let den = self.factor()?;
            return Ok(num.mul(den.pow(-1)));
        }
        Ok(num)
    }

    /// factors := factor { "." factor }
    fn factors(&mut self) -> Result<Q, Fail> {
        let mut q = self.factor()?;
        while self.peek() == Some('.') {
            self.at += 1;
            q = q.mul(self.factor()?);
        }
        Ok(q)
    }

    /// factor := operand [ exponent ]
    fn factor(&mut self) -> Result<Q, Fail> {
        let q = self.operand()?;
        let rest = self.rest();
        let sign = usize::from(rest.starts_with(['+', '-']));
        let digits = rest[sign..].bytes().take_while(u8::is_ascii_digit).count();
        if digits == 0 {
            if sign == 1 {
                return Err((self.at, "a sign with no exponent after it".into()));
            }
            return Ok(q);
        }
        let text = &rest[..sign + digits];
        let n: i32 = text
            .parse()
            .map_err(|_| (self.at, format!("the exponent {text} is too large")))?;
        if n == 0 {
            return Err((self.at, "an exponent of 0".into()));
        }
        self.at += sign + digits;
        Ok(q.pow(n))
    }

    /// operand := [prefix] symbol | "(" unit ")"
    fn operand(&mut self) -> Result<Q, Fail> {
        let start = self.at;
        if self.peek() == Some('(') {
            self.at += 1;
            let q = self.unit()?;
            if self.peek() != Some(')') {
                return Err((
                    self.at,
                    format!("{}; a ')' was expected", self.unexpected()),
                ));
            }
            self.at += 1;
            return Ok(q);
        }
        let word: String = self
            .rest()
            .chars()
            .take_while(|c| c.is_alphabetic() || *c == '%')
            .collect();
        if word.is_empty() {
            return Err((
                start,
                format!("{}; a unit symbol was expected", self.unexpected()),
            ));
        }
        self.at += word.len();
        symbol(&word).map_err(|why| (start, why))
    }
}

/// A symbol, or a prefix and a symbol that takes prefixes: the whole word first.
fn symbol(word: &str) -> Result<Q, String> {
    if let Some(s) = SYMBOLS.iter().find(|s| s.name == word) {
        if s.offset != 0.0 {
            return Err(format!(
                "'{word}' has an offset and stands only on its own (as a display unit of K)"
            ));
        }
        return Ok(Q {
            dim: s.dim,
            size: s.size,
        });
    }
    for (p, f) in PREFIXES {
        if let Some(rest) = word.strip_prefix(p) {
            if let Some(s) = SYMBOLS.iter().find(|s| s.name == rest && s.prefixes) {
                return Ok(Q {
                    dim: s.dim,
                    size: f * s.size,
                });
            }
        }
    }
    let hint = if word.len() > 1
        && word
            .char_indices()
            .skip(1)
            .any(|(i, _)| symbol(&word[..i]).is_ok() && symbol(&word[i..]).is_ok())
    {
        " (a product is written with '.': N.m, kW.h)"
    } else {
        ""
    };
    Err(format!("unknown unit symbol '{word}'{hint}"))
}
