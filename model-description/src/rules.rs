//! The structural rules validators enforce, checked before a description is packaged.
//! Each problem is reported as a sentence naming the variable and the rule.
use crate::kinds::{initial_rules, needs_start, Causality, Initial, Variability};
use crate::xml::{ModelDescription, ScalarVariable, VariableKind};
use std::collections::{HashMap, HashSet};

/// Whether `name` parses under `variableNamingConvention="structured"`:
/// `ident ('[' int (',' int)* ']')? ('.' ...)*`, identifiers `[A-Za-z_][A-Za-z0-9_]*`
/// or quoted `'...'`, or `der(name)` / `der(name, n)`.
pub fn is_structured_name(name: &str) -> bool {
    if let Some(inner) = name.strip_prefix("der(").and_then(|r| r.strip_suffix(')')) {
        // der(name) or der(name, order)
        let n = match inner.rsplit_once(',') {
            Some((n, o)) if o.trim().parse::<u32>().is_ok() => n,
            _ => inner,
        };
        return is_structured_name(n.trim());
    }
    let b = name.as_bytes();
    let mut i = 0;
    loop {
        // one identifier
        if i >= b.len() {
            return false;
        }
        if b[i] == b'\'' {
            i += 1;
            let start = i;
            while i < b.len() && b[i] != b'\'' {
                i += 1;
            }
            if i >= b.len() || i == start {
                return false;
            }
            i += 1;
        } else if b[i].is_ascii_alphabetic() || b[i] == b'_' {
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
                i += 1;
            }
        } else {
            return false;
        }
        // optional array subscripts
        if i < b.len() && b[i] == b'[' {
            i += 1;
            loop {
                let start = i;
                while i < b.len() && b[i].is_ascii_digit() {
                    i += 1;
                }
                if i == start {
                    return false;
                }
                if i < b.len() && b[i] == b',' {
                    i += 1;
                    continue;
                }
                break;
            }
            if i >= b.len() || b[i] != b']' {
                return false;
            }
            i += 1;
        }
        if i == b.len() {
            return true;
        }
        if b[i] != b'.' {
            return false;
        }
        i += 1;
    }
}

/// Every rule violation in `md`; empty when it is valid.
pub fn check(md: &ModelDescription) -> Vec<String> {
    let mut errs = Vec::new();
    let vars = &md.model_variables.variables;
    let structured = md.variable_naming_convention.as_deref() == Some("structured");

    let mut units: HashMap<&str, HashSet<&str>> = HashMap::new();
    if let Some(ud) = &md.unit_definitions {
        for u in &ud.units {
            let set = units.entry(u.name.as_str()).or_default();
            for du in &u.display_units {
                set.insert(du.name.as_str());
            }
        }
    }
    let mut types: HashMap<&str, &crate::xml::RealType> = HashMap::new();
    let mut enumerations: HashMap<&str, &crate::xml::EnumerationType> = HashMap::new();
    let mut type_names: HashSet<&str> = HashSet::new();
    if let Some(td) = &md.type_definitions {
        for t in &td.simple_types {
            if !type_names.insert(t.name.as_str()) {
                errs.push(format!("type '{}' is defined twice", t.name));
            }
            let bases = [
                t.real.is_some(),
                t.integer.is_some(),
                t.boolean.is_some(),
                t.string.is_some(),
                t.enumeration.is_some(),
            ];
            if bases.iter().filter(|b| **b).count() != 1 {
                errs.push(format!(
                    "type '{}' must have exactly one base type (Real, Integer, Boolean, String or Enumeration)",
                    t.name
                ));
            }
            if let Some(e) = &t.enumeration {
                enumerations.insert(t.name.as_str(), e);
                if e.items.is_empty() {
                    errs.push(format!("enumeration type '{}' has no items", t.name));
                }
                let mut values = HashSet::new();
                let mut item_names = HashSet::new();
                for it in &e.items {
                    if !values.insert(it.value) {
                        errs.push(format!(
                            "enumeration type '{}': the value {} is used twice",
                            t.name, it.value
                        ));
                    }
                    if !item_names.insert(it.name.as_str()) {
                        errs.push(format!(
                            "enumeration type '{}': the item name '{}' is used twice",
                            t.name, it.name
                        ));
                    }
                }
            }
            let Some(real) = &t.real else { continue };
            types.insert(t.name.as_str(), real);
            check_unit(
                &mut errs,
                &units,
                &format!("type '{}'", t.name),
                real.unit.as_deref(),
                real.display_unit.as_deref(),
            );
        }
    }

    let mut names = HashSet::new();
    let mut vrs = HashSet::new();
    for v in vars {
        let who = format!("variable '{}'", v.name);
        if !names.insert(v.name.as_str()) {
            errs.push(format!("{who}: the name is used twice"));
        }
        if !vrs.insert(v.value_reference) {
            errs.push(format!(
                "{who}: value reference {} is used twice",
                v.value_reference
            ));
        }
        if structured && !is_structured_name(&v.name) {
            errs.push(format!("{who}: not a structured name"));
        }
        check_variable(
            &mut errs,
            &who,
            v,
            &units,
            &types,
            &enumerations,
            &type_names,
        );
    }

    // ModelStructure
    let index_of = |i: u32| vars.get((i as usize).wrapping_sub(1));
    let expected_outputs: Vec<u32> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality() == Causality::Output)
        .map(|(i, _)| i as u32 + 1)
        .collect();
    let got_outputs: Vec<u32> = md
        .model_structure
        .outputs
        .as_ref()
        .map(|o| o.unknowns.iter().map(|u| u.index).collect())
        .unwrap_or_default();
    if got_outputs != expected_outputs {
        errs.push(format!(
            "ModelStructure/Outputs lists {got_outputs:?}, the outputs are {expected_outputs:?}"
        ));
    }
    if md
        .model_structure
        .outputs
        .as_ref()
        .is_some_and(|o| o.unknowns.is_empty())
    {
        errs.push("ModelStructure/Outputs is present but empty".into());
    }
    // state derivatives (a `derivative` attribute) and the states they name
    let derivative_of = |v: &ScalarVariable| match &v.kind {
        VariableKind::Real(r) => r.derivative,
        _ => None,
    };
    let mut states = HashSet::new();
    let mut expected_derivatives = Vec::new();
    for (i, v) in vars.iter().enumerate() {
        if let Some(s) = derivative_of(v) {
            expected_derivatives.push(i as u32 + 1);
            match index_of(s) {
                Some(sv)
                    if matches!(sv.kind, VariableKind::Real(_))
                        && sv.variability() == Variability::Continuous =>
                {
                    if !states.insert(s) {
                        errs.push(format!(
                            "variable '{}': state {s} has a second derivative variable",
                            v.name
                        ));
                    }
                }
                _ => errs.push(format!(
                    "variable '{}': derivative = {s} is not a continuous Real variable",
                    v.name
                )),
            }
        }
    }
    let got_derivatives: Vec<u32> = md
        .model_structure
        .derivatives
        .as_ref()
        .map(|o| o.unknowns.iter().map(|u| u.index).collect())
        .unwrap_or_default();
    if got_derivatives != expected_derivatives {
        errs.push(format!(
            "ModelStructure/Derivatives lists {got_derivatives:?}, the state derivatives are {expected_derivatives:?}"
        ));
    }
    if !expected_derivatives.is_empty() && md.model_exchange.is_none() {
        errs.push("state derivatives are declared but there is no <ModelExchange>".into());
    }
    let expected_initial: Vec<u32> = vars
        .iter()
        .enumerate()
        .filter(|(i, v)| {
            let init = effective_initial(v);
            let approx_or_calculated =
                matches!(init, Some(Initial::Approx) | Some(Initial::Calculated));
            let in_state_vector = derivative_of(v).is_some() || states.contains(&(*i as u32 + 1));
            (v.causality() == Causality::Output && approx_or_calculated)
                || v.causality() == Causality::CalculatedParameter
                || (in_state_vector && approx_or_calculated)
        })
        .map(|(i, _)| i as u32 + 1)
        .collect();
    let got_initial: Vec<u32> = md
        .model_structure
        .initial_unknowns
        .as_ref()
        .map(|o| o.unknowns.iter().map(|u| u.index).collect())
        .unwrap_or_default();
    if got_initial != expected_initial {
        errs.push(format!(
            "ModelStructure/InitialUnknowns lists {got_initial:?}, expected {expected_initial:?}"
        ));
    }
    if md
        .model_structure
        .initial_unknowns
        .as_ref()
        .is_some_and(|o| o.unknowns.is_empty())
    {
        errs.push("ModelStructure/InitialUnknowns is present but empty".into());
    }
    let lists = [
        ("Outputs", &md.model_structure.outputs),
        ("Derivatives", &md.model_structure.derivatives),
        ("InitialUnknowns", &md.model_structure.initial_unknowns),
    ];
    for (list_name, list) in lists {
        for u in list.iter().flat_map(|l| l.unknowns.iter()) {
            match u.dependency_indices() {
                Err(e) => errs.push(format!("{list_name} index {}: {e}", u.index)),
                Ok(Some(deps)) => {
                    for d in deps {
                        match index_of(d) {
                            None => errs.push(format!(
                                "{list_name} index {}: dependency {d} is not a variable",
                                u.index
                            )),
                            Some(dv) => {
                                let ok = match list_name {
                                    "Outputs" | "Derivatives" => {
                                        matches!(dv.causality(), Causality::Input)
                                            || dv.causality() == Causality::Local
                                            || states.contains(&d)
                                    }
                                    _ => {
                                        matches!(
                                            dv.causality(),
                                            Causality::Input
                                                | Causality::Parameter
                                                | Causality::Independent
                                        ) || effective_initial(dv) == Some(Initial::Exact)
                                    }
                                };
                                if !ok {
                                    errs.push(format!("{list_name} index {}: dependency '{}' is not a known of that phase", u.index, dv.name));
                                }
                            }
                        }
                    }
                }
                Ok(None) => {}
            }
        }
    }

    if let Some(lc) = &md.log_categories {
        let mut seen = HashSet::new();
        for c in &lc.categories {
            if !seen.insert(c.name.as_str()) {
                errs.push(format!("log category '{}' is declared twice", c.name));
            }
        }
    }
    if let Some(de) = &md.default_experiment {
        if let (Some(a), Some(b)) = (de.start_time, de.stop_time) {
            if b.0 < a.0 {
                errs.push("DefaultExperiment: stopTime before startTime".into());
            }
        }
        if de
            .step_size
            .is_some_and(|h| h.0.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater))
        {
            errs.push("DefaultExperiment: stepSize must be positive".into());
        }
    }
    errs
}

/// `initial` as written, or the FMI default for the variable's combination.
pub fn effective_initial(v: &ScalarVariable) -> Option<Initial> {
    v.initial
        .or_else(|| initial_rules(v.causality(), v.variability()).and_then(|(d, _)| d))
}

fn check_unit(
    errs: &mut Vec<String>,
    units: &HashMap<&str, HashSet<&str>>,
    who: &str,
    unit: Option<&str>,
    display: Option<&str>,
) {
    if let Some(u) = unit {
        match units.get(u) {
            None => errs.push(format!("{who}: unit '{u}' is not in UnitDefinitions")),
            Some(dus) => {
                if let Some(du) = display {
                    if !dus.contains(du) {
                        errs.push(format!(
                            "{who}: display unit '{du}' is not defined for unit '{u}'"
                        ));
                    }
                }
            }
        }
    } else if display.is_some() {
        errs.push(format!("{who}: displayUnit without unit"));
    }
}

/// An Integer's or an Enumeration's min ≤ max and start within them.
fn integer_range_rules(
    errs: &mut Vec<String>,
    who: &str,
    min: Option<i32>,
    max: Option<i32>,
    start: Option<i32>,
) {
    if let (Some(lo), Some(hi)) = (min, max) {
        if lo > hi {
            errs.push(format!("{who}: min {lo} > max {hi}"));
        }
    }
    if let Some(s) = start {
        if min.is_some_and(|lo| s < lo) || max.is_some_and(|hi| s > hi) {
            errs.push(format!("{who}: start {s} outside [min, max]"));
        }
    }
}

fn check_variable(
    errs: &mut Vec<String>,
    who: &str,
    v: &ScalarVariable,
    units: &HashMap<&str, HashSet<&str>>,
    types: &HashMap<&str, &crate::xml::RealType>,
    enumerations: &HashMap<&str, &crate::xml::EnumerationType>,
    type_names: &HashSet<&str>,
) {
    let c = v.causality();
    let var = v.variability();
    let Some((_, allowed)) = initial_rules(c, var) else {
        errs.push(format!(
            "{who}: causality {} with variability {} is illegal",
            c.as_str(),
            var.as_str()
        ));
        return;
    };
    if let Some(i) = v.initial {
        if !allowed.contains(&i) {
            errs.push(format!(
                "{who}: initial={} is illegal for {}/{}",
                i.as_str(),
                c.as_str(),
                var.as_str()
            ));
        }
    }
    let init = effective_initial(v);
    let has_start = v.start_text().is_some();
    if needs_start(c, init) && !has_start {
        errs.push(format!("{who}: needs a start value"));
    }
    if !needs_start(c, init) && has_start && init == Some(Initial::Calculated) {
        errs.push(format!(
            "{who}: initial=calculated must not have a start value"
        ));
    }
    if c == Causality::Independent && has_start {
        errs.push(format!(
            "{who}: an independent variable must not have a start value"
        ));
    }
    match &v.kind {
        VariableKind::Real(r) => {
            let (mut unit, mut du) = (r.unit.as_deref(), r.display_unit.as_deref());
            if let Some(t) = &r.declared_type {
                match types.get(t.as_str()) {
                    None if type_names.contains(t.as_str()) => {
                        errs.push(format!("{who}: declaredType '{t}' is not a Real type"))
                    }
                    None => errs.push(format!("{who}: declaredType '{t}' is not defined")),
                    Some(rt) => {
                        unit = unit.or(rt.unit.as_deref());
                        du = du.or(rt.display_unit.as_deref());
                    }
                }
            }
            check_unit(errs, units, who, unit, du);
            if let (Some(lo), Some(hi)) = (r.min, r.max) {
                if lo.0 > hi.0 {
                    errs.push(format!("{who}: min {} > max {}", lo, hi));
                }
            }
            if let Some(s) = r.start {
                if s.0.is_nan() {
                    errs.push(format!("{who}: start is NaN"));
                }
                if r.min.is_some_and(|lo| s.0 < lo.0) || r.max.is_some_and(|hi| s.0 > hi.0) {
                    errs.push(format!("{who}: start {s} outside [min, max]"));
                }
            }
        }
        VariableKind::Integer(i) => {
            if matches!(var, crate::Variability::Continuous) {
                errs.push(format!("{who}: an Integer cannot be continuous"));
            }
            integer_range_rules(errs, who, i.min, i.max, i.start);
        }
        VariableKind::Enumeration(e) => {
            if matches!(var, crate::Variability::Continuous) {
                errs.push(format!("{who}: an Enumeration cannot be continuous"));
            }
            match enumerations.get(e.declared_type.as_str()) {
                None => errs.push(format!(
                    "{who}: declaredType '{}' is not an Enumeration type",
                    e.declared_type
                )),
                Some(t) => {
                    integer_range_rules(errs, who, e.min, e.max, e.start);
                    if let Some(s) = e.start {
                        if !t.items.iter().any(|it| it.value == s) {
                            errs.push(format!(
                                "{who}: start {s} is not an item of '{}'",
                                e.declared_type
                            ));
                        }
                    }
                }
            }
        }
        VariableKind::Boolean(_) | VariableKind::String(_) => {
            if matches!(var, crate::Variability::Continuous) {
                errs.push(format!("{who}: a Boolean or String cannot be continuous"));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn structured_names() {
        for ok in [
            "a",
            "tcp.x",
            "q[1]",
            "a.b[2,3].c",
            "'quoted name'.x",
            "der(x)",
            "_x1",
        ] {
            assert!(is_structured_name(ok), "{ok}");
        }
        for bad in ["", "1a", "a.", ".a", "q[]", "q[1", "a b", "q[a]", "a..b"] {
            assert!(!is_structured_name(bad), "{bad}");
        }
    }
}
