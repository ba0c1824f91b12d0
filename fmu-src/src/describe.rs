//! `modelDescription.xml`, the GUID and `documentation/index.html`, all generated from
//! the model's variable table and [`ModelInfo`](crate::ModelInfo).
use crate::instance::categories;
use crate::model::FmuModel;
use crate::variables::{Access, Deps, Variable, VariableTable};
use model_description::kinds::{initial_rules, needs_start};
use model_description::units;
use model_description::*;
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;

/// The capability flags this exporter states for every FMU (and honours).
pub fn capabilities(model_identifier: &str, directional_derivatives: bool) -> CoSimulation {
    CoSimulation {
        model_identifier: model_identifier.to_string(),
        needs_execution_tool: false,
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: false,
        max_output_derivative_order: 0,
        can_run_asynchronuously: false,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: directional_derivatives,
    }
}

/// The description of `M` with the GUID field left empty.
fn describe_unsigned<M: FmuModel>(table: &VariableTable<M>) -> Result<ModelDescription, String> {
    let info = M::info();
    let fresh = M::new();
    let index: BTreeMap<u32, u32> = table
        .iter()
        .enumerate()
        .map(|(i, v)| (v.vr, i as u32 + 1))
        .collect();
    let deps_text = |who: &str, d: &Deps| -> Result<Option<String>, String> {
        match d {
            Deps::All => Ok(None),
            Deps::Only(vrs) => {
                let mut idx = Vec::with_capacity(vrs.len());
                for vr in vrs {
                    idx.push(*index.get(vr).ok_or_else(|| {
                        format!("'{who}' depends on unknown value reference {vr}")
                    })?);
                }
                idx.sort_unstable();
                Ok(Some(
                    idx.iter()
                        .map(|i| i.to_string())
                        .collect::<Vec<_>>()
                        .join(" "),
                ))
            }
        }
    };

    // Units: every unit used, the catalogue's in catalogue order, then the model's own
    // in their order, each with all its display units.
    let own = M::units();
    check_own_units(own)?;
    let lookup = |u: &str| {
        own.iter()
            .position(|d| d.name == u)
            .map(|i| (units::CATALOGUE.len() + i, &own[i]))
            .or_else(|| {
                units::CATALOGUE
                    .iter()
                    .position(|d| d.name == u)
                    .map(|i| (i, &units::CATALOGUE[i]))
            })
    };
    let mut used_units: Vec<(usize, &'static units::UnitDef)> = Vec::new();
    for v in table.iter() {
        if let Some(u) = v.unit {
            let (rank, def) = lookup(u).ok_or_else(|| {
                format!(
                    "'{}': unit '{u}' is neither the model's own (FmuModel::units) nor in the unit catalogue",
                    v.name
                )
            })?;
            if let Some(du) = v.display_unit {
                if !def.display.iter().any(|d| d.name == du) {
                    return Err(format!(
                        "'{}': display unit '{du}' is not defined for '{u}'",
                        v.name
                    ));
                }
            }
            if !used_units.iter().any(|d| d.1.name == u) {
                used_units.push((rank, def));
            }
        } else if v.display_unit.is_some() {
            return Err(format!("'{}': a display unit needs a unit", v.name));
        }
    }
    used_units.sort_by_key(|u| u.0);
    let unit_definitions = (!used_units.is_empty()).then(|| UnitDefinitions {
        units: used_units
            .iter()
            .map(|(_, u)| Unit {
                name: u.name.to_string(),
                base_unit: Some(BaseUnitXml {
                    kg: u.base.kg,
                    m: u.base.m,
                    s: u.base.s,
                    a: u.base.a,
                    k: u.base.k,
                    mol: u.base.mol,
                    cd: u.base.cd,
                    rad: u.base.rad,
                    factor: (u.base.factor != 1.0).then_some(XsDouble(u.base.factor)),
                    offset: (u.base.offset != 0.0).then_some(XsDouble(u.base.offset)),
                }),
                display_units: u
                    .display
                    .iter()
                    .map(|d| DisplayUnit {
                        name: d.name.to_string(),
                        factor: Some(XsDouble(d.factor)),
                        offset: (d.offset != 0.0).then_some(XsDouble(d.offset)),
                    })
                    .collect(),
            })
            .collect(),
    });

    // Type definitions: one SimpleType per physical quantity.
    let mut types: BTreeMap<&str, (Option<&str>, Option<&str>)> = BTreeMap::new();
    for v in table.iter() {
        if let (Some(q), Access::Real(..)) = (v.quantity, &v.access) {
            let entry = types.entry(q).or_insert((v.unit, v.display_unit));
            if entry.0 != v.unit {
                return Err(format!(
                    "quantity '{q}' is used with units {:?} and {:?}",
                    entry.0, v.unit
                ));
            }
        }
    }
    let type_definitions = (!types.is_empty()).then(|| TypeDefinitions {
        simple_types: types
            .iter()
            .map(|(q, (u, du))| SimpleType {
                name: q.to_string(),
                description: None,
                real: RealType {
                    quantity: Some(q.to_string()),
                    unit: u.map(str::to_string),
                    display_unit: du.map(str::to_string),
                },
            })
            .collect(),
    });

    let mut variables = Vec::with_capacity(table.len());
    let mut outputs = Vec::new();
    let mut initial_unknowns = Vec::new();
    for (i, v) in table.iter().enumerate() {
        let (default_initial, _) = initial_rules(v.causality, v.variability).ok_or_else(|| {
            format!(
                "'{}': {} with {} is illegal",
                v.name,
                v.causality.as_str(),
                v.variability.as_str()
            )
        })?;
        let initial = v.initial.or(default_initial);
        let with_start = needs_start(v.causality, initial);
        variables.push(scalar_variable(v, &fresh, with_start));
        let idx = i as u32 + 1;
        if v.causality == Causality::Output {
            outputs.push(Unknown {
                index: idx,
                dependencies: deps_text(&v.name, &v.output_deps)?,
                dependencies_kind: None,
            });
        }
        let is_initial_unknown = (v.causality == Causality::Output
            && matches!(initial, Some(Initial::Approx) | Some(Initial::Calculated)))
            || v.causality == Causality::CalculatedParameter;
        if is_initial_unknown {
            initial_unknowns.push(Unknown {
                index: idx,
                dependencies: deps_text(&v.name, &v.initial_deps)?,
                dependencies_kind: None,
            });
        }
    }

    Ok(ModelDescription {
        fmi_version: "2.0".into(),
        model_name: info.model_name.into(),
        guid: String::new(),
        description: Some(info.description.into()),
        author: Some(info.author.into()),
        version: Some(info.version.into()),
        copyright: None,
        license: Some(info.license.into()),
        generation_tool: Some(format!(
            "fmu-src {} (Rust FMI 2.0 exporter)",
            env!("CARGO_PKG_VERSION")
        )),
        variable_naming_convention: Some("structured".into()),
        number_of_event_indicators: Some(0),
        co_simulation: capabilities(info.model_identifier, M::PROVIDES_DIRECTIONAL_DERIVATIVE),
        unit_definitions,
        type_definitions,
        log_categories: Some(LogCategories {
            categories: categories::<M>()
                .into_iter()
                .map(|(n, d)| Category {
                    name: n.into(),
                    description: Some(d.into()),
                })
                .collect(),
        }),
        default_experiment: info
            .default_experiment
            .map(|d| model_description::DefaultExperiment {
                start_time: Some(XsDouble(d.start_time)),
                stop_time: Some(XsDouble(d.stop_time)),
                tolerance: d.tolerance.map(XsDouble),
                step_size: Some(XsDouble(d.step_size)),
            }),
        model_variables: ModelVariables { variables },
        model_structure: ModelStructure {
            outputs: (!outputs.is_empty()).then_some(UnknownList { unknowns: outputs }),
            derivatives: None,
            initial_unknowns: (!initial_unknowns.is_empty()).then_some(UnknownList {
                unknowns: initial_unknowns,
            }),
        },
    })
}

fn scalar_variable<M>(v: &Variable<M>, fresh: &M, with_start: bool) -> ScalarVariable {
    let kind = match &v.access {
        Access::Real(get, _) => VariableKind::Real(RealVariable {
            declared_type: v.quantity.map(str::to_string),
            quantity: None,
            unit: v.unit.map(str::to_string),
            display_unit: v.display_unit.map(str::to_string),
            min: v.min.map(XsDouble),
            max: v.max.map(XsDouble),
            nominal: v.nominal.map(XsDouble),
            start: with_start.then(|| XsDouble(get(fresh))),
        }),
        Access::Integer(get, _) => VariableKind::Integer(IntegerVariable {
            quantity: None,
            min: v.min.map(|x| x as i32),
            max: v.max.map(|x| x as i32),
            start: with_start.then(|| get(fresh)),
        }),
        Access::Boolean(get, _) => VariableKind::Boolean(BooleanVariable {
            start: with_start.then(|| get(fresh)),
        }),
        Access::String(get, _) => VariableKind::String(StringVariable {
            start: with_start.then(|| get(fresh)),
        }),
    };
    ScalarVariable {
        name: v.name.clone(),
        value_reference: v.vr,
        description: (!v.description.is_empty()).then(|| v.description.clone()),
        causality: Some(v.causality),
        variability: Some(v.variability),
        initial: v.initial,
        kind,
    }
}

/// A model's own units must be well formed: names unique and non-empty, factors finite
/// and non-zero, offsets finite.
fn check_own_units(own: &[units::UnitDef]) -> Result<(), String> {
    for (i, u) in own.iter().enumerate() {
        let bad = |why: String| Err(format!("model unit '{}': {why}", u.name));
        if u.name.is_empty() {
            return Err(format!("model unit {i}: an empty name"));
        }
        if own[..i].iter().any(|o| o.name == u.name) {
            return bad("declared twice".into());
        }
        let fine = |f: f64| f.is_finite() && f != 0.0;
        if !fine(u.base.factor) || !u.base.offset.is_finite() {
            return bad(format!(
                "factor {} and offset {} must be finite, the factor non-zero",
                u.base.factor, u.base.offset
            ));
        }
        for (j, d) in u.display.iter().enumerate() {
            if d.name.is_empty() || u.display[..j].iter().any(|o| o.name == d.name) {
                return bad(format!(
                    "display unit '{}' is empty or declared twice",
                    d.name
                ));
            }
            if !fine(d.factor) || !d.offset.is_finite() {
                return bad(format!(
                    "display unit '{}': factor {} and offset {} must be finite, the factor non-zero",
                    d.name, d.factor, d.offset
                ));
            }
        }
    }
    Ok(())
}

/// The GUID: the SHA-256 of the bytes of `modelDescription.xml` as the packager writes it,
/// with the guid attribute's value empty (`guid=""`), shaped as a UUID. It depends on the
/// description's text alone (not on the toolchain that built the exporter), and any
/// interface change (a variable, a unit, a start value, a flag) changes it, so a stale
/// modelDescription.xml fails fmi2Instantiate. Anyone can recompute it from the file.
pub fn guid<M: FmuModel>() -> String {
    guid_with::<M>(&M::build_table())
}

/// [`guid`] from an already built table.
pub fn guid_with<M: FmuModel>(table: &VariableTable<M>) -> String {
    let text = match describe_unsigned::<M>(table).map(|md| md.to_xml()) {
        Ok(Ok(xml)) => xml,
        Ok(Err(e)) => format!("unwritable description: {e:?}"),
        Err(e) => format!("invalid description: {e}"),
    };
    let h = Sha256::digest(text.as_bytes());
    let x: String = h.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &x[0..8],
        &x[8..12],
        &x[12..16],
        &x[16..20],
        &x[20..32]
    )
}

/// The complete, signed description, checked against the validators' rules.
pub fn describe<M: FmuModel>() -> Result<ModelDescription, String> {
    let table = M::build_table();
    let mut md = describe_unsigned::<M>(&table)?;
    md.guid = guid_with::<M>(&table);
    let problems = model_description::rules::check(&md);
    if problems.is_empty() {
        Ok(md)
    } else {
        Err(problems.join("\n"))
    }
}

/// Checks, before an FMU is packaged, what its description promises about
/// initialisation (the packager runs it; a failure is a packaging error naming the
/// variable): the model initialises from its own start values over its default
/// experiment, and every value the description states as `exact` (parameters, exact
/// outputs and locals) and every input keeps its start value through
/// fmi2ExitInitializationMode. A value that initialisation computes must be declared
/// `calculated` (or `approx`), or a host that trusts the start value is misled.
pub fn check_initialisation<M: FmuModel>(md: &ModelDescription) -> Result<(), String> {
    use crate::instance::Instance;
    use crate::model::Status;
    use std::sync::{Arc, Mutex};
    let id = M::info().model_identifier;
    let said = Arc::new(Mutex::new(String::new()));
    let sink_said = said.clone();
    let sink = Box::new(move |st: Status, _: &str, msg: &str| {
        if st >= Status::Warning {
            *sink_said.lock().unwrap_or_else(|p| p.into_inner()) = msg.to_string();
        }
    });
    let mut i = Instance::<M>::new("packaging check", &md.guid, true, None, false, sink)?;
    let (start, stop) = M::info()
        .default_experiment
        .map_or((0.0, None), |d| (d.start_time, Some(d.stop_time)));
    let ok = i.setup_experiment(None, start, stop) == Status::Ok
        && i.enter_initialization_mode() == Status::Ok
        && i.exit_initialization_mode() == Status::Ok;
    if !ok {
        let why = said.lock().unwrap_or_else(|p| p.into_inner()).clone();
        return Err(format!(
            "{id} does not initialise from its own start values: {why}"
        ));
    }
    let fresh = M::new();
    let table = M::build_table();
    for v in table.iter() {
        let Some((default_initial, _)) = initial_rules(v.causality, v.variability) else {
            continue;
        };
        let initial = v.initial.or(default_initial);
        let kept = initial == Some(Initial::Exact) || v.causality == Causality::Input;
        if !(kept && needs_start(v.causality, initial)) {
            continue;
        }
        let (before, after) = (v.access.text(&fresh), v.access.text(i.model()));
        if before == after {
            continue;
        }
        let what = if v.causality == Causality::Input {
            "an input"
        } else {
            "declared initial=\"exact\""
        };
        return Err(format!(
            "{id}: '{}' is {what} with start {before}, but initialisation makes it {after}; \
             declare it calculated (or approx), or leave it unchanged",
            v.name
        ));
    }
    Ok(())
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `documentation/index.html`: what the model is, its variables with units, how to use it.
pub fn documentation_html<M: FmuModel>() -> String {
    let info = M::info();
    let fresh = M::new();
    let mut rows = String::new();
    for v in M::build_table().iter() {
        let start = v.access.text(&fresh);
        let range = match (v.min, v.max) {
            (None, None) => String::new(),
            (a, b) => format!(
                "[{}, {}]",
                a.map_or("-∞".into(), |x| x.to_string()),
                b.map_or("∞".into(), |x| x.to_string())
            ),
        };
        rows.push_str(&format!(
            "<tr><td>{}</td><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.vr,
            esc(&v.name),
            v.base_type().name(),
            v.causality.as_str(),
            v.variability.as_str(),
            esc(v.unit.unwrap_or("")),
            esc(v.display_unit.unwrap_or("")),
            esc(&start),
            esc(&format!("{range} {}", v.description)),
        ));
    }
    let de = info
        .default_experiment
        .map(|d| {
            format!(
                "<p>Default experiment: {} s to {} s, communication step {} s.</p>",
                d.start_time, d.stop_time, d.step_size
            )
        })
        .unwrap_or_default();
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{name}</title>\n<style>body{{font-family:sans-serif;max-width:70em;margin:auto}}td,th{{border:1px solid #ccc;padding:2px 6px;font-size:90%}}table{{border-collapse:collapse}}</style></head><body>\n<h1>{name}</h1>\n<p>{desc}</p>\n<p>FMI 2.0 Co-Simulation, model identifier <code>{id}</code>, version {ver}. Generated by fmu-src from the model's variable table: this page, modelDescription.xml and the binary's get/set dispatch share one declaration. Values are SI; display units are what a tool shows.</p>\n{de}\n{extra}\n<h2>Use from fmpy</h2>\n<pre>from fmpy import simulate_fmu\nresult = simulate_fmu('{id}.fmu')\nprint(result.dtype.names)</pre>\n<h2>Variables</h2>\n<table><tr><th>vr</th><th>name</th><th>type</th><th>causality</th><th>variability</th><th>unit</th><th>display</th><th>start</th><th>range, description</th></tr>\n{rows}</table>\n</body></html>\n",
        name = esc(info.model_name),
        desc = esc(info.description),
        id = esc(info.model_identifier),
        ver = esc(info.version),
        extra = M::documentation(),
    )
}
