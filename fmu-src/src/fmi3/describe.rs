//! `modelDescription.xml` for FMI 3.0 and its instantiation token, from the one table.
use crate::describe::{describe_unsigned, guid_of_text};
use crate::model::FmuModel;
use crate::variables::arrays::{layout, TIME_VR};
use crate::variables::VariableTable;
use model_description::*;
use std::collections::BTreeMap;
use std::fmt::Write;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\n', "&#10;")
}

fn num(x: f64) -> String {
    XsDouble(x).to_string()
}

/// The FMI 3.0 description of `M` with the token left empty (what the token hashes).
pub fn describe3_unsigned<M: FmuModel>(table: &VariableTable<M>) -> Result<String, String> {
    let md = describe_unsigned::<M>(table)?;
    if M::event_indicator_vrs().len() != M::EVENT_INDICATORS {
        return Err(format!(
            "FmuModel::event_indicator_vrs names {} variables for {} event indicators",
            M::event_indicator_vrs().len(),
            M::EVENT_INDICATORS
        ));
    }
    for vr in M::event_indicator_vrs() {
        if !matches!(
            table.get(*vr).map(|v| v.base_type()),
            Some(crate::BaseType::Real)
        ) {
            return Err(format!(
                "event indicator value reference {vr} is not a Real of the table"
            ));
        }
    }
    let lay = layout(table);
    let info = M::info();
    let index_vr: Vec<u32> = md
        .model_variables
        .variables
        .iter()
        .map(|v| v.value_reference)
        .collect();
    let by_vr: BTreeMap<u32, &ScalarVariable> = md
        .model_variables
        .variables
        .iter()
        .map(|v| (v.value_reference, v))
        .collect();
    // an FMI 2.0 dependency list (1-based indices) as FMI 3.0 value references
    let deps3 = |d: &Option<String>| -> Option<String> {
        d.as_ref().map(|d| {
            let mut vrs: Vec<u32> = d
                .split_whitespace()
                .filter_map(|t| t.parse::<usize>().ok())
                .filter_map(|i| index_vr.get(i - 1))
                .filter_map(|vr| lay.owner(*vr))
                .collect();
            vrs.sort_unstable();
            vrs.dedup();
            vrs.iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(" ")
        })
    };
    let mut x = String::new();
    let w = &mut x;
    let _ = writeln!(w, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        w,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{}\" instantiationToken=\"\" description=\"{}\" author=\"{}\" version=\"{}\" license=\"{}\" generationTool=\"fmu-src {} (Rust FMI exporter)\" variableNamingConvention=\"flat\">",
        esc(info.model_name),
        esc(info.description),
        esc(info.author),
        esc(info.version),
        esc(info.license),
        env!("CARGO_PKG_VERSION")
    );
    let dd = M::PROVIDES_DIRECTIONAL_DERIVATIVE;
    if let Some(me) = &md.model_exchange {
        let _ = writeln!(
            w,
            "  <ModelExchange modelIdentifier=\"{}\" needsCompletedIntegratorStep=\"true\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivative=\"{}\" providesAdjointDerivatives=\"{}\" providesEvaluateDiscreteStates=\"false\"/>",
            esc(&me.model_identifier),
            me.provides_directional_derivative,
            me.provides_directional_derivative
        );
    }
    let _ = writeln!(
        w,
        "  <CoSimulation modelIdentifier=\"{}\" canHandleVariableCommunicationStepSize=\"true\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivative=\"{dd}\" providesAdjointDerivatives=\"{dd}\" maxOutputDerivativeOrder=\"{order}\" providesIntermediateUpdate=\"{iu}\" mightReturnEarlyFromDoStep=\"{early}\" canReturnEarlyAfterIntermediateUpdate=\"{iu}\" hasEventMode=\"true\" providesEvaluateDiscreteStates=\"false\"/>",
        esc(info.model_identifier),
        iu = M::PROVIDES_INTERMEDIATE_UPDATE,
        order = M::MAX_OUTPUT_DERIVATIVE_ORDER,
        early = M::RETURNS_EARLY_AT_EVENTS || M::PROVIDES_INTERMEDIATE_UPDATE,
    );
    if let Some(ud) = &md.unit_definitions {
        let _ = writeln!(w, "  <UnitDefinitions>");
        for u in &ud.units {
            let _ = writeln!(w, "    <Unit name=\"{}\">", esc(&u.name));
            if let Some(b) = &u.base_unit {
                let mut a = String::new();
                for (n, e) in [
                    ("kg", b.kg),
                    ("m", b.m),
                    ("s", b.s),
                    ("A", b.a),
                    ("K", b.k),
                    ("mol", b.mol),
                    ("cd", b.cd),
                    ("rad", b.rad),
                ] {
                    if e != 0 {
                        let _ = write!(a, " {n}=\"{e}\"");
                    }
                }
                if let Some(f) = b.factor {
                    let _ = write!(a, " factor=\"{}\"", num(f.0));
                }
                if let Some(o) = b.offset {
                    let _ = write!(a, " offset=\"{}\"", num(o.0));
                }
                let _ = writeln!(w, "      <BaseUnit{a}/>");
            }
            for d in &u.display_units {
                let mut a = String::new();
                if let Some(f) = d.factor {
                    let _ = write!(a, " factor=\"{}\"", num(f.0));
                }
                if let Some(o) = d.offset {
                    let _ = write!(a, " offset=\"{}\"", num(o.0));
                }
                let _ = writeln!(w, "      <DisplayUnit name=\"{}\"{a}/>", esc(&d.name));
            }
            let _ = writeln!(w, "    </Unit>");
        }
        let _ = writeln!(w, "  </UnitDefinitions>");
    }
    if let Some(td) = &md.type_definitions {
        let _ = writeln!(w, "  <TypeDefinitions>");
        // the glue's own description: Real types only
        for (t, real) in td
            .simple_types
            .iter()
            .filter_map(|t| t.real.as_ref().map(|r| (t, r)))
        {
            let mut a = format!(" name=\"{}\"", esc(&t.name));
            if let Some(q) = &real.quantity {
                let _ = write!(a, " quantity=\"{}\"", esc(q));
            }
            if let Some(u) = &real.unit {
                let _ = write!(a, " unit=\"{}\"", esc(u));
            }
            if let Some(d) = &real.display_unit {
                let _ = write!(a, " displayUnit=\"{}\"", esc(d));
            }
            let _ = writeln!(w, "    <Float64Type{a}/>");
        }
        let _ = writeln!(w, "  </TypeDefinitions>");
    }
    if let Some(lc) = &md.log_categories {
        let _ = writeln!(w, "  <LogCategories>");
        // FMI 3.0 has no pending status; the descriptions name FMI 3.0's statuses
        for c in lc
            .categories
            .iter()
            .filter(|c| c.name != "logStatusPending")
        {
            let d = c
                .description
                .as_deref()
                .map(|d| format!(" description=\"{}\"", esc(&d.replace("fmi2", "fmi3"))))
                .unwrap_or_default();
            let _ = writeln!(w, "    <Category name=\"{}\"{d}/>", esc(&c.name));
        }
        let _ = writeln!(w, "  </LogCategories>");
    }
    if let Some(de) = &md.default_experiment {
        let mut a = String::new();
        for (n, v) in [
            ("startTime", de.start_time),
            ("stopTime", de.stop_time),
            ("tolerance", de.tolerance),
            ("stepSize", de.step_size),
        ] {
            if let Some(v) = v {
                let _ = write!(a, " {n}=\"{}\"", num(v.0));
            }
        }
        let _ = writeln!(w, "  <DefaultExperiment{a}/>");
    }
    let _ = writeln!(w, "  <ModelVariables>");
    let _ = writeln!(
        w,
        "    <Float64 name=\"time\" valueReference=\"{TIME_VR}\" causality=\"independent\" variability=\"continuous\" description=\"Simulation time\"/>"
    );
    for v3 in &lay.vars {
        let first = by_vr[&v3.elements[0]];
        let elems: Vec<&ScalarVariable> = v3.elements.iter().map(|e| by_vr[e]).collect();
        let (tag, mut attrs) = match &first.kind {
            VariableKind::Real(_) => ("Float64", String::new()),
            // the glue makes no Enumeration variables; one read from elsewhere is written
            // as the Int32 it is
            VariableKind::Integer(_) | VariableKind::Enumeration(_) => ("Int32", String::new()),
            VariableKind::Boolean(_) => ("Boolean", String::new()),
            VariableKind::String(_) => ("String", String::new()),
        };
        let _ = write!(
            attrs,
            " name=\"{}\" valueReference=\"{}\"",
            esc(&v3.name),
            v3.vr
        );
        if let Some(d) = &first.description {
            let _ = write!(attrs, " description=\"{}\"", esc(d));
        }
        if let Some(c) = first.causality {
            let _ = write!(attrs, " causality=\"{}\"", c.as_str());
        }
        if let Some(v) = first.variability {
            let _ = write!(attrs, " variability=\"{}\"", v.as_str());
        }
        if let Some(i) = first.initial {
            let _ = write!(attrs, " initial=\"{}\"", i.as_str());
        }
        if table.get(v3.elements[0]).is_some_and(M::is_intermediate) {
            let _ = write!(attrs, " intermediateUpdate=\"true\"");
        }
        let starts: Vec<String> = elems.iter().filter_map(|e| e.start_text()).collect();
        let mut children = String::new();
        match &first.kind {
            VariableKind::Real(r) => {
                for (n, s) in [
                    ("declaredType", &r.declared_type),
                    ("quantity", &r.quantity),
                    ("unit", &r.unit),
                    ("displayUnit", &r.display_unit),
                ] {
                    if let Some(s) = s {
                        let _ = write!(attrs, " {n}=\"{}\"", esc(s));
                    }
                }
                for (n, s) in [("min", r.min), ("max", r.max), ("nominal", r.nominal)] {
                    if let Some(s) = s {
                        let _ = write!(attrs, " {n}=\"{}\"", num(s.0));
                    }
                }
                if let Some(d) = r.derivative {
                    let _ = write!(attrs, " derivative=\"{}\"", index_vr[d as usize - 1]);
                }
                if starts.len() == elems.len() && !starts.is_empty() {
                    let s: Vec<String> = elems
                        .iter()
                        .map(|e| match &e.kind {
                            VariableKind::Real(r) => r.start.map(|x| num(x.0)).unwrap_or_default(),
                            _ => String::new(),
                        })
                        .collect();
                    let _ = write!(attrs, " start=\"{}\"", s.join(" "));
                }
            }
            VariableKind::Integer(_) | VariableKind::Enumeration(_) => {
                let (min, max, _) = first.kind.integer_range().unwrap_or_default();
                if let Some(m) = min {
                    let _ = write!(attrs, " min=\"{m}\"");
                }
                if let Some(m) = max {
                    let _ = write!(attrs, " max=\"{m}\"");
                }
                if starts.len() == elems.len() && !starts.is_empty() {
                    let _ = write!(attrs, " start=\"{}\"", starts.join(" "));
                }
            }
            VariableKind::Boolean(_) => {
                if starts.len() == elems.len() && !starts.is_empty() {
                    let _ = write!(attrs, " start=\"{}\"", starts.join(" "));
                }
            }
            VariableKind::String(_) => {
                for s in &starts {
                    let _ = write!(children, "<Start value=\"{}\"/>", esc(s));
                }
            }
        }
        if v3.array {
            let _ = write!(children, "<Dimension start=\"{}\"/>", v3.elements.len());
        }
        if children.is_empty() {
            let _ = writeln!(w, "    <{tag}{attrs}/>");
        } else {
            let _ = writeln!(w, "    <{tag}{attrs}>{children}</{tag}>");
        }
    }
    let _ = writeln!(w, "  </ModelVariables>");
    let _ = writeln!(w, "  <ModelStructure>");
    let ms = &md.model_structure;
    let unknown = |w: &mut String, tag: &str, list: &Option<UnknownList>, seen: &mut Vec<u32>| {
        // several scalars of one array are one unknown: their dependencies united
        let mut merged: Vec<(u32, Option<Vec<String>>)> = Vec::new();
        for u in list.iter().flat_map(|l| &l.unknowns) {
            let vr = lay.owner(index_vr[u.index as usize - 1]).unwrap_or(0);
            let d = deps3(&u.dependencies).map(|s| {
                s.split(' ')
                    .filter(|t| !t.is_empty())
                    .map(String::from)
                    .collect::<Vec<_>>()
            });
            match merged.iter_mut().find(|m| m.0 == vr) {
                Some(m) => {
                    m.1 = match (m.1.take(), d) {
                        (Some(mut a), Some(b)) => {
                            a.extend(b);
                            Some(a)
                        }
                        _ => None,
                    }
                }
                None => merged.push((vr, d)),
            }
        }
        for (vr, d) in merged {
            seen.push(vr);
            let deps = match d {
                None => String::new(),
                Some(mut d) => {
                    d.sort_by_key(|t| t.parse::<u64>().unwrap_or(0));
                    d.dedup();
                    format!(" dependencies=\"{}\"", d.join(" "))
                }
            };
            let _ = writeln!(w, "    <{tag} valueReference=\"{vr}\"{deps}/>");
        }
    };
    let mut seen = Vec::new();
    unknown(w, "Output", &ms.outputs, &mut seen);
    unknown(w, "ContinuousStateDerivative", &ms.derivatives, &mut seen);
    unknown(w, "InitialUnknown", &ms.initial_unknowns, &mut seen);
    for vr in M::event_indicator_vrs() {
        let _ = writeln!(w, "    <EventIndicator valueReference=\"{vr}\"/>");
    }
    let _ = writeln!(w, "  </ModelStructure>");
    let _ = writeln!(w, "</fmiModelDescription>");
    Ok(x)
}

/// The instantiation token: like the FMI 2.0 GUID, the SHA-256 of the description's own
/// bytes with the token left empty, so anyone can recompute it.
pub fn token_with<M: FmuModel>(table: &VariableTable<M>) -> String {
    let text =
        describe3_unsigned::<M>(table).unwrap_or_else(|e| format!("invalid description: {e}"));
    guid_of_text(&text)
}

/// The FMI 3.0 `modelDescription.xml` of `M`, signed with its token.
pub fn describe3<M: FmuModel>() -> Result<String, String> {
    let table = crate::variables::TableHandle::acquire(M::table_cache(), M::build_table);
    let text = describe3_unsigned::<M>(&table)?;
    let token = token_with::<M>(&table);
    Ok(text.replacen(
        "instantiationToken=\"\"",
        &format!("instantiationToken=\"{token}\""),
        1,
    ))
}
