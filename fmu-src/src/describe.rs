//! `modelDescription.xml`, the GUID and `documentation/index.html`, all generated from
//! the model's variable table and [`ModelInfo`](crate::ModelInfo).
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

/// The last warning or error message an instance logged (what a packaging failure quotes).
#[derive(Clone, Default)]
struct LastMessage(std::sync::Arc<std::sync::Mutex<String>>);

impl LastMessage {
    fn last(&self) -> String {
        self.0.lock().unwrap_or_else(|p| p.into_inner()).clone()
    }
}

/// An instance the packaging runs the model in (the glue the C functions call), with the
/// last message it logged.
fn packaging_instance<M: FmuModel>(
    md: &ModelDescription,
    name: &str,
) -> Result<(crate::instance::Instance<M>, LastMessage), String> {
    use crate::model::Status;
    let said = LastMessage::default();
    let sink_said = said.clone();
    let sink = Box::new(move |st: Status, _: &str, msg: &str| {
        if st >= Status::Warning {
            *sink_said.0.lock().unwrap_or_else(|p| p.into_inner()) = msg.to_string();
        }
    });
    let i = crate::instance::Instance::<M>::new(name, &md.guid, true, None, false, sink)?;
    Ok((i, said))
}

/// Checks, before an FMU is packaged, what its description promises about
/// initialisation (the packager runs it; a failure is a packaging error naming the
/// variable): the model initialises from its own start values over its default
/// experiment, and every value the description states as `exact` (parameters, exact
/// outputs and locals) and every input keeps its start value through
/// fmi2ExitInitializationMode. A value that initialisation computes must be declared
/// `calculated` (or `approx`), or a host that trusts the start value is misled.
pub fn check_initialisation<M: FmuModel>(md: &ModelDescription) -> Result<(), String> {
    use crate::model::Status;
    let id = M::info().model_identifier;
    let (mut i, said) = packaging_instance::<M>(md, "packaging check")?;
    let (start, stop) = M::info()
        .default_experiment
        .map_or((0.0, None), |d| (d.start_time, Some(d.stop_time)));
    let ok = i.setup_experiment(None, start, stop) == Status::Ok
        && i.enter_initialization_mode() == Status::Ok
        && i.exit_initialization_mode() == Status::Ok;
    if !ok {
        return Err(format!(
            "{id} does not initialise from its own start values: {}",
            said.last()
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

/// A model's reference results ([`FmuModel::reference_experiment`]): the files the packager
/// puts into `extra/org.fmi-standard.fmi-ls-ref/` and into an FMI cross-check folder.
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceResults {
    /// `<id>_ref.csv`: `"time"` and the outputs at every communication point.
    pub ref_csv: String,
    /// `<id>_in.csv`: the inputs at every communication point, if the experiment sets any.
    pub in_csv: Option<String>,
    /// `<id>_ref.opt`: start, stop, step and relative tolerance (FMI cross-check rules).
    pub ref_opt: String,
    /// `fmi-ls-manifest.xml` of FMI-LS-REF, listing the CSV files.
    pub manifest: String,
}

/// The FMI-LS-REF folder inside an FMU.
pub const LS_REF_DIR: &str = "extra/org.fmi-standard.fmi-ls-ref";

/// A time for the CSV files: 13 significant digits, so 0.03 is not 0.030000000000000002.
fn csv_time(t: f64) -> String {
    format!("{}", format!("{t:.12e}").parse::<f64>().unwrap_or(t))
}

fn push_row(csv: &mut String, t: f64, values: &[f64]) {
    csv.push_str(&csv_time(t));
    for x in values {
        csv.push_str(&format!(",{x:?}")); // shortest round-trip form, with an exponent when shorter
    }
    csv.push('\n');
}

fn csv_header(names: &[&str]) -> String {
    std::iter::once("time")
        .chain(names.iter().copied())
        .map(|n| format!("\"{n}\""))
        .collect::<Vec<_>>()
        .join(",")
        + "\n"
}

/// Runs the model's reference experiment through the glue ([`crate::Instance`], the code
/// the C ABI calls) and writes its reference results; `Ok(None)` for a model without one.
/// Errors: no default experiment, outputs or inputs that are not Real outputs or inputs
/// (or more than 10 outputs), and a run that fails (with the model's message).
pub fn reference_results<M: FmuModel>(
    md: &ModelDescription,
) -> Result<Option<ReferenceResults>, String> {
    use crate::model::Status;
    let Some(spec) = M::reference_experiment() else {
        return Ok(None);
    };
    let id = M::info().model_identifier;
    let de = M::info()
        .default_experiment
        .ok_or_else(|| format!("{id}: a reference experiment needs a DefaultExperiment"))?;
    if spec.outputs.is_empty() || spec.outputs.len() > 10 {
        return Err(format!(
            "{id}: a reference experiment records 1 to 10 outputs, not {}",
            spec.outputs.len()
        ));
    }
    if !(de.step_size > 0.0 && de.stop_time > de.start_time) {
        return Err(format!(
            "{id}: the DefaultExperiment needs stopTime > startTime and a stepSize"
        ));
    }
    let table = M::build_table();
    let find = |name: &str, want: Causality| -> Result<u32, String> {
        match table.by_name(name) {
            Some(v) if v.causality == want && matches!(v.access, Access::Real(..)) => Ok(v.vr),
            Some(_) => Err(format!(
                "{id}: reference variable '{name}' is not a Real {}",
                want.as_str()
            )),
            None => Err(format!("{id}: reference variable '{name}' does not exist")),
        }
    };
    let outs = spec
        .outputs
        .iter()
        .map(|n| find(n, Causality::Output))
        .collect::<Result<Vec<_>, _>>()?;
    let ins = spec
        .inputs
        .iter()
        .map(|n| find(n, Causality::Input))
        .collect::<Result<Vec<_>, _>>()?;
    let (mut inst, said) = packaging_instance::<M>(md, "reference results")?;
    let why = |what: &str| {
        format!(
            "{id}: the reference experiment failed at {what}: {}",
            said.last()
        )
    };
    let ok = |s: Status| s <= Status::Warning;
    if !(ok(inst.setup_experiment(de.tolerance, de.start_time, Some(de.stop_time)))
        && ok(inst.enter_initialization_mode()))
    {
        return Err(why("initialisation"));
    }
    let n = ((de.stop_time - de.start_time) / de.step_size).round() as usize;
    let mut ref_csv = csv_header(spec.outputs);
    let mut in_csv = (!ins.is_empty()).then(|| csv_header(spec.inputs));
    let mut y = vec![0.0; outs.len()];
    // The order of fmpy's co-simulation loop: inputs at t_k, outputs at t_k, step to t_k+1;
    // so an output fed through from an input is recorded at t_k+1 with the input of t_k.
    for k in 0..=n {
        let t = de.start_time + k as f64 * de.step_size;
        if k > 0 {
            if !ok(inst.get_real(&outs, &mut y)) {
                return Err(why(&format!("reading the outputs at t = {}", csv_time(t))));
            }
            push_row(&mut ref_csv, t, &y);
        }
        if k == n {
            break;
        }
        if let Some(csv) = in_csv.as_mut() {
            let u = (spec.input_values)(t);
            if u.len() != ins.len() {
                return Err(format!(
                    "{id}: input_values gives {} values for {} inputs",
                    u.len(),
                    ins.len()
                ));
            }
            if !ok(inst.set_real(&ins, &u)) {
                return Err(why(&format!("setting the inputs at t = {}", csv_time(t))));
            }
            push_row(csv, t, &u);
        }
        if k == 0 {
            if !ok(inst.exit_initialization_mode()) {
                return Err(why("initialisation"));
            }
            if !ok(inst.get_real(&outs, &mut y)) {
                return Err(why(&format!("reading the outputs at t = {}", csv_time(t))));
            }
            push_row(&mut ref_csv, t, &y);
        }
        if !ok(inst.do_step(t, de.step_size)) {
            return Err(why(&format!("the step from t = {}", csv_time(t))));
        }
    }
    if let Some(csv) = in_csv.as_mut() {
        // the inputs at the stop time too, so a host interpolates over the whole run
        let t = de.start_time + n as f64 * de.step_size;
        push_row(csv, t, &(spec.input_values)(t));
    }
    let ref_opt = format!(
        "StartTime,{}\nStopTime,{}\nStepSize,{}\nRelTol,{}\n",
        de.start_time,
        de.stop_time,
        de.step_size,
        de.tolerance.unwrap_or(1e-4)
    );
    let mut related = format!(
        "  <Related type=\"text/csv\" source=\"{id}_ref.csv\" role=\"result\" \
         description=\"Outputs of the default experiment ({} s to {} s, communication step {} s{}) \
         at every communication point, read after each step (before the next inputs are set)\"/>\n",
        de.start_time,
        de.stop_time,
        de.step_size,
        if ins.is_empty() {
            ""
        } else {
            ", inputs from the _in.csv"
        }
    );
    if !ins.is_empty() {
        related.push_str(&format!(
            "  <Related type=\"text/csv\" source=\"{id}_in.csv\" role=\"input\" \
             description=\"Inputs of the default experiment, set at every communication point\"/>\n"
        ));
    }
    let manifest = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <fmiReferences xmlns:fmi-ls=\"http://fmi-standard.org/fmi-ls-manifest\" \
         fmi-ls:fmi-ls-name=\"org.fmi-standard.fmi-ls-ref\" fmi-ls:fmi-ls-version=\"1.0.0-alpha.1\" \
         fmi-ls:fmi-ls-description=\"Reference results of {id}, written by the packager from a run of the model\">\n\
         {related}</fmiReferences>\n"
    );
    Ok(Some(ReferenceResults {
        ref_csv,
        in_csv,
        ref_opt,
        manifest,
    }))
}
