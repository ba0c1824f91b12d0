//! Every unit of the catalogue against its own name: the SI dimensions and every display
//! unit's factor are computed here from the symbols (m, s, kg, K, rad, N, Pa, J, W, Hz and the
//! prefixed or customary ones: mm, L, min, bar, rev, ...), by a parser that shares no
//! code with the catalogue. A wrong exponent or a wrong factor in `units.rs` fails here.
use model_description::units::CATALOGUE;

/// (kg, m, s, K, rad) exponents and the size in SI of one of it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Q {
    dim: [i32; 5],
    size: f64,
}

fn atom(sym: &str) -> Q {
    let pi = std::f64::consts::PI;
    let (dim, size) = match sym {
        "1" => ([0, 0, 0, 0, 0], 1.0),
        "%" => ([0, 0, 0, 0, 0], 1e-2),
        "kg" => ([1, 0, 0, 0, 0], 1.0),
        "m" => ([0, 1, 0, 0, 0], 1.0),
        "cm" => ([0, 1, 0, 0, 0], 1e-2),
        "mm" => ([0, 1, 0, 0, 0], 1e-3),
        "um" => ([0, 1, 0, 0, 0], 1e-6),
        "L" => ([0, 3, 0, 0, 0], 1e-3),
        "s" => ([0, 0, 1, 0, 0], 1.0),
        "ms" => ([0, 0, 1, 0, 0], 1e-3),
        "min" => ([0, 0, 1, 0, 0], 60.0),
        "Hz" => ([0, 0, -1, 0, 0], 1.0),
        "K" => ([0, 0, 0, 1, 0], 1.0),
        "degC" => ([0, 0, 0, 1, 0], 1.0),
        "rad" => ([0, 0, 0, 0, 1], 1.0),
        "deg" => ([0, 0, 0, 0, 1], pi / 180.0),
        "rev" => ([0, 0, 0, 0, 1], 2.0 * pi),
        "rpm" => ([0, 0, -1, 0, 1], 2.0 * pi / 60.0),
        "N" => ([1, 1, -2, 0, 0], 1.0),
        "kN" => ([1, 1, -2, 0, 0], 1e3),
        "Pa" => ([1, -1, -2, 0, 0], 1.0),
        "MPa" => ([1, -1, -2, 0, 0], 1e6),
        "bar" => ([1, -1, -2, 0, 0], 1e5),
        "J" => ([1, 2, -2, 0, 0], 1.0),
        "kJ" => ([1, 2, -2, 0, 0], 1e3),
        "W" => ([1, 2, -3, 0, 0], 1.0),
        "kW" => ([1, 2, -3, 0, 0], 1e3),
        other => panic!("unknown symbol '{other}'"),
    };
    Q { dim, size }
}

fn pow(q: Q, n: i32) -> Q {
    Q {
        dim: q.dim.map(|d| d * n),
        size: q.size.powi(n),
    }
}

fn mul(a: Q, b: Q) -> Q {
    let mut dim = a.dim;
    for (d, e) in dim.iter_mut().zip(b.dim) {
        *d += e;
    }
    Q {
        dim,
        size: a.size * b.size,
    }
}

/// `term (('.' | '/') term)*`, a term a symbol with an optional integer power or a
/// parenthesised expression; '/' divides by the next term only.
fn parse(s: &str) -> Q {
    fn expr(b: &[u8], i: &mut usize) -> Q {
        let mut q = term(b, i);
        while *i < b.len() && b[*i] != b')' {
            let op = b[*i];
            *i += 1;
            let t = term(b, i);
            q = mul(q, if op == b'/' { pow(t, -1) } else { t });
        }
        q
    }
    fn term(b: &[u8], i: &mut usize) -> Q {
        if b[*i] == b'(' {
            *i += 1;
            let q = expr(b, i);
            *i += 1; // ')'
            return q;
        }
        let start = *i;
        while *i < b.len() && !matches!(b[*i], b'.' | b'/' | b')') {
            *i += 1;
        }
        let word = std::str::from_utf8(&b[start..*i]).unwrap();
        if word == "1" {
            return atom("1");
        }
        let digits = word.trim_end_matches(|c: char| c.is_ascii_digit());
        let n = word[digits.len()..].parse::<i32>().unwrap_or(1);
        pow(atom(digits), n)
    }
    let mut i = 0;
    expr(s.as_bytes(), &mut i)
}

#[test]
fn every_unit_has_the_dimensions_its_name_says() {
    for u in CATALOGUE {
        let q = parse(u.name);
        let b = &u.base;
        assert_eq!([b.kg, b.m, b.s, b.k, b.rad], q.dim, "{}", u.name);
        assert_eq!((b.a, b.mol, b.cd), (0, 0, 0), "{}", u.name);
        assert_eq!(q.size, 1.0, "{}: catalogue units are coherent SI", u.name);
    }
}

#[test]
fn every_display_unit_converts_as_its_name_says() {
    let mut n = 0;
    for u in CATALOGUE {
        let si = parse(u.name);
        for du in u.display {
            let q = parse(du.name);
            assert_eq!(q.dim, si.dim, "{} in {}", du.name, u.name);
            // value_display = factor · value_SI + offset
            let factor = si.size / q.size;
            assert!(
                (du.factor - factor).abs() <= 1e-12 * factor.abs(),
                "{} in {}: factor {} (expected {factor})",
                du.name,
                u.name,
                du.factor
            );
            let offset = if du.name == "degC" { -273.15 } else { 0.0 };
            assert_eq!(du.offset, offset, "{}", du.name);
            n += 1;
        }
    }
    assert!(n >= 20, "only {n} display units");
}
