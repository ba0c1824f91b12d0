//! `modelDescription.xml` and the GUID, generated from the model's variable table and
//! [`ModelInfo`](crate::ModelInfo) (the HTML documentation, the initialisation check and the
//! reference results, which packaging computes, are `fmu-package`'s).
use crate::logging::categories;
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

/// The Model Exchange flags this exporter states for a model with a continuous-time form.
/// Its directional derivatives: the model's own partials (the state Jacobian, outputs by
/// inputs), the other declared pairs by central differences of the model.
pub fn model_exchange_capabilities(model_identifier: &str, directional: bool) -> ModelExchange {
    ModelExchange {
        model_identifier: model_identifier.to_string(),
        needs_execution_tool: false,
        completed_integrator_step_not_needed: false,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: directional,
    }
}

/// The FMI 2.0 description of `M` with the GUID field left empty (also what the FMI 3.0
/// description is written from).
pub fn describe_unsigned<M: FmuModel>(
    table: &VariableTable<M>,
) -> Result<ModelDescription, String> {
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

    // Units: every unit used — the catalogue's in catalogue order, then the model's own in
    // their order, then those read by the unit grammar in the order of first use — each with
    // its display units (all of a catalogue or own unit's, and those the variables name).
    // Every unit error of the table is said at once.
    let own = M::units();
    check_own_units(own)?;
    let mut used: Vec<(usize, units::Resolved)> = Vec::new();
    let mut errors: Vec<String> = Vec::new();
    for v in table.iter() {
        let Some(u) = v.unit else {
            if v.display_unit.is_some() {
                errors.push(format!("'{}': a display unit needs a unit", v.name));
            }
            continue;
        };
        let k = match used.iter().position(|r| r.1.name == u) {
            Some(k) => k,
            None => {
                let found = match own.iter().position(|d| d.name == u) {
                    Some(i) => Ok((units::CATALOGUE.len() + i, units::Resolved::of(&own[i]))),
                    None => units::resolve(u).map(|r| {
                        let rank = match units::CATALOGUE.iter().position(|d| d.name == u) {
                            Some(i) => i,
                            None => units::CATALOGUE.len() + own.len() + used.len(),
                        };
                        (rank, r)
                    }),
                };
                match found {
                    Ok(r) => {
                        used.push(r);
                        used.len() - 1
                    }
                    Err(e) => {
                        errors.push(format!(
                            "'{}': {e} (nor one of the model's own, FmuModel::units)",
                            v.name
                        ));
                        continue;
                    }
                }
            }
        };
        if let Some(du) = v.display_unit {
            if let Err(e) = used[k].1.add_display(du) {
                errors.push(format!("'{}': {e}", v.name));
            }
        }
    }
    match errors.len() {
        0 => {}
        1 => return Err(errors.remove(0)),
        n => return Err(format!("{n} unit errors:\n  {}", errors.join("\n  "))),
    }
    used.sort_by_key(|u| u.0);
    let unit_definitions = (!used.is_empty()).then(|| UnitDefinitions {
        units: used
            .iter()
            .map(|(_, u)| Unit {
                name: u.name.clone(),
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
                    .map(|(name, factor, offset)| DisplayUnit {
                        name: name.clone(),
                        factor: Some(XsDouble(*factor)),
                        offset: (*offset != 0.0).then_some(XsDouble(*offset)),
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
                real: Some(RealType {
                    quantity: Some(q.to_string()),
                    unit: u.map(str::to_string),
                    display_unit: du.map(str::to_string),
                }),
                ..SimpleType::default()
            })
            .collect(),
    });

    let me = M::MODEL_EXCHANGE;
    if !me && (table.state_count() > 0 || M::EVENT_INDICATORS > 0) {
        return Err(
            "the table declares continuous states, or the model event indicators, but FmuModel::MODEL_EXCHANGE is false"
                .into(),
        );
    }
    let in_state_vector = |vr: u32| table.state_index(vr).or(table.derivative_index(vr));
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
        let mut sv = scalar_variable(v, &fresh, with_start);
        if let (Some(state), VariableKind::Real(r)) = (v.derivative_of, &mut sv.kind) {
            r.derivative = index.get(&state).copied();
        }
        variables.push(sv);
        let idx = i as u32 + 1;
        if v.causality == Causality::Output {
            // in Model Exchange an output depends on states besides the inputs it feeds
            // through; Co-Simulation hosts read the inputs among them
            let deps = match (me && table.state_count() > 0, &v.output_deps, &v.state_deps) {
                (false, d, _) => d.clone(),
                (true, Deps::Only(a), Some(Deps::Only(b))) => {
                    Deps::Only(a.iter().chain(b).copied().collect())
                }
                (true, _, _) => Deps::All,
            };
            outputs.push(Unknown {
                index: idx,
                dependencies: deps_text(&v.name, &dedup(deps))?,
                dependencies_kind: None,
            });
        }
        let is_initial_unknown = (v.causality == Causality::Output
            && matches!(initial, Some(Initial::Approx) | Some(Initial::Calculated)))
            || v.causality == Causality::CalculatedParameter
            || (in_state_vector(v.vr).is_some()
                && matches!(initial, Some(Initial::Approx) | Some(Initial::Calculated)));
        if is_initial_unknown {
            initial_unknowns.push(Unknown {
                index: idx,
                dependencies: deps_text(&v.name, &v.initial_deps)?,
                dependencies_kind: None,
            });
        }
    }

    let mut derivatives = Vec::with_capacity(table.state_count());
    for (_, d) in table.states() {
        derivatives.push(Unknown {
            index: index[&d.vr],
            dependencies: deps_text(&d.name, &dedup(d.state_deps.clone().unwrap_or(Deps::All)))?,
            dependencies_kind: None,
        });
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
        number_of_event_indicators: Some(M::EVENT_INDICATORS as u32),
        model_exchange: me.then(|| {
            // the glue completes what the model does not give by differences of it
            model_exchange_capabilities(
                info.model_identifier,
                M::PROVIDES_STATE_JACOBIAN || M::PROVIDES_DIRECTIONAL_DERIVATIVE,
            )
        }),
        co_simulation: CoSimulation {
            can_interpolate_inputs: M::INTERPOLATES_INPUTS,
            max_output_derivative_order: M::MAX_OUTPUT_DERIVATIVE_ORDER,
            ..capabilities(info.model_identifier, M::PROVIDES_DIRECTIONAL_DERIVATIVE)
        },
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
            derivatives: (!derivatives.is_empty()).then_some(UnknownList {
                unknowns: derivatives,
            }),
            initial_unknowns: (!initial_unknowns.is_empty()).then_some(UnknownList {
                unknowns: initial_unknowns,
            }),
        },
    })
}

/// A dependency list without repeats (sorted when written).
fn dedup(d: Deps) -> Deps {
    match d {
        Deps::All => Deps::All,
        Deps::Only(mut v) => {
            v.sort_unstable();
            v.dedup();
            Deps::Only(v)
        }
    }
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
            derivative: None,
        }),
        Access::Integer(get, _) => VariableKind::Integer(IntegerVariable {
            declared_type: None,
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
    guid_of_text(&text)
}

/// The first 128 bits of the SHA-256 of `text`, as `{8-4-4-4-12}` hex digits: the GUID of
/// an FMI 2.0 description and the instantiation token of an FMI 3.0 one.
pub fn guid_of_text(text: &str) -> String {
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
