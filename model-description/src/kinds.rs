//! Causality, variability and initial, with the combination table of FMI 2.0 §2.2.7.
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

impl Initial {
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// The FMI 2.0 table of legal causality × variability combinations and, for a legal
/// one, the default `initial` and the `initial` values allowed (FMI 2.0 §2.2.7).
/// `None` means the combination itself is illegal; an empty allowed list means
/// `initial` must not be given.
pub fn initial_rules(
    c: Causality,
    v: Variability,
) -> Option<(Option<Initial>, &'static [Initial])> {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    match (c, v) {
        (C::Parameter, V::Fixed | V::Tunable) => Some((Some(I::Exact), &[I::Exact])),
        (C::CalculatedParameter, V::Fixed | V::Tunable) => {
            Some((Some(I::Calculated), &[I::Approx, I::Calculated]))
        }
        (C::Input, V::Discrete | V::Continuous) => Some((None, &[])),
        (C::Output, V::Constant) => Some((Some(I::Exact), &[I::Exact])),
        (C::Output, V::Discrete | V::Continuous) => {
            Some((Some(I::Calculated), &[I::Exact, I::Approx, I::Calculated]))
        }
        (C::Local, V::Constant) => Some((Some(I::Exact), &[I::Exact])),
        (C::Local, V::Fixed | V::Tunable) => {
            Some((Some(I::Calculated), &[I::Approx, I::Calculated]))
        }
        (C::Local, V::Discrete | V::Continuous) => {
            Some((Some(I::Calculated), &[I::Exact, I::Approx, I::Calculated]))
        }
        (C::Independent, V::Continuous) => Some((None, &[])),
        _ => None,
    }
}

/// Whether a variable with this causality and effective initial carries a start value.
/// Inputs always need one; `calculated` never has one; `independent` never has one.
pub fn needs_start(c: Causality, initial: Option<Initial>) -> bool {
    match c {
        Causality::Input => true,
        Causality::Independent => false,
        _ => matches!(initial, Some(Initial::Exact) | Some(Initial::Approx)),
    }
}
