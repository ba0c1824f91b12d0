//! The FMI 2.0 causality × variability table (§2.2.7, Table "combinations"), written out
//! here from the standard as text, against `kinds::initial_rules` and `needs_start`.
use model_description::kinds::{initial_rules, needs_start};
use model_description::{Causality, Initial, Variability};

const C: [Causality; 6] = [
    Causality::Parameter,
    Causality::CalculatedParameter,
    Causality::Input,
    Causality::Output,
    Causality::Local,
    Causality::Independent,
];
const V: [Variability; 5] = [
    Variability::Constant,
    Variability::Fixed,
    Variability::Tunable,
    Variability::Discrete,
    Variability::Continuous,
];

/// Rows: causality; columns: constant, fixed, tunable, discrete, continuous.
/// `-` illegal; otherwise `default/allowed` with e exact, a approx, c calculated,
/// `n` no initial allowed.
const TABLE: [[&str; 5]; 6] = [
    ["-", "e/e", "e/e", "-", "-"],             // parameter
    ["-", "c/ac", "c/ac", "-", "-"],           // calculatedParameter
    ["-", "-", "-", "n", "n"],                 // input
    ["e/e", "-", "-", "c/eac", "c/eac"],       // output
    ["e/e", "c/ac", "c/ac", "c/eac", "c/eac"], // local
    ["-", "-", "-", "-", "n"],                 // independent
];

fn initial(ch: char) -> Initial {
    match ch {
        'e' => Initial::Exact,
        'a' => Initial::Approx,
        _ => Initial::Calculated,
    }
}

#[test]
fn every_causality_variability_combination_follows_the_standard() {
    for (ci, c) in C.iter().enumerate() {
        for (vi, v) in V.iter().enumerate() {
            let cell = TABLE[ci][vi];
            let got = initial_rules(*c, *v);
            match cell {
                "-" => assert!(got.is_none(), "{c:?}/{v:?} should be illegal"),
                "n" => assert_eq!(got, Some((None, &[][..])), "{c:?}/{v:?}"),
                _ => {
                    let (d, allowed) = cell.split_once('/').unwrap();
                    let want: Vec<Initial> = allowed.chars().map(initial).collect();
                    let (gd, ga) = got.unwrap_or_else(|| panic!("{c:?}/{v:?} should be legal"));
                    assert_eq!(gd, Some(initial(d.chars().next().unwrap())), "{c:?}/{v:?}");
                    assert_eq!(ga, &want[..], "{c:?}/{v:?}");
                }
            }
        }
    }
}

#[test]
fn start_values_are_needed_where_the_standard_says() {
    let inits = [
        None,
        Some(Initial::Exact),
        Some(Initial::Approx),
        Some(Initial::Calculated),
    ];
    for c in C {
        for i in inits {
            let want = match c {
                Causality::Input => true,
                Causality::Independent => false,
                _ => matches!(i, Some(Initial::Exact | Initial::Approx)),
            };
            assert_eq!(needs_start(c, i), want, "{c:?} {i:?}");
        }
    }
}

#[test]
fn structured_names_edge_cases() {
    use model_description::rules::is_structured_name as ok;
    for good in ["der(x, 2)", "der(a.b[1])", "'a'", "'a b'.c[1,2]", "x_1.y_2"] {
        assert!(ok(good), "{good}");
    }
    for bad in [
        "''",
        "'abc",
        "der(x, y)",
        "a[1,]",
        "a[,1]",
        "a]",
        "a.'",
        "der()",
        "a[1]b",
    ] {
        assert!(!ok(bad), "{bad}");
    }
}
