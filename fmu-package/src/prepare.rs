//! What packaging computes by running the model itself, through the glue's safe instance
//! API (the code the C functions call): the check of what the description promises about
//! initialisation, the HTML documentation of the variable table, and the reference results
//! of the default experiment (FMI-LS-REF).
use fmu_src::model_description::kinds::{initial_rules, needs_start};
use fmu_src::model_description::*;
use fmu_src::{Access, FmuModel, Instance};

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
) -> Result<(Instance<M>, LastMessage), String> {
    use fmu_src::Status;
    let said = LastMessage::default();
    let sink_said = said.clone();
    let sink = Box::new(move |st: Status, _: &str, msg: &str| {
        if st >= Status::Warning {
            *sink_said.0.lock().unwrap_or_else(|p| p.into_inner()) = msg.to_string();
        }
    });
    let i = Instance::<M>::new(name, &md.guid, true, None, false, sink)?;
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
    use fmu_src::Status;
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

/// A trial run before an FMU is packaged, so that no interface it declares is packaged
/// without having worked once: Co-Simulation initialises and takes three steps of the
/// default experiment's step size; Model Exchange (when declared) initialises and takes
/// three explicit Euler steps through fmi2GetDerivatives, fmi2SetContinuousStates and
/// fmi2CompletedIntegratorStep with finite derivatives, and a model whose Co-Simulation
/// outputs move over those steps must declare something that moves them in Model
/// Exchange (a continuous state, an event indicator or a time event). A model that panics
/// fails with the call it panicked in.
pub fn check_trial_run<M: FmuModel>(md: &ModelDescription) -> Result<(), String> {
    use fmu_src::Status;
    let id = M::info().model_identifier;
    let de = M::info().default_experiment;
    let start = de.map_or(0.0, |d| d.start_time);
    let h = de
        .and_then(|d| {
            if d.step_size > 0.0 {
                Some(d.step_size)
            } else {
                (d.stop_time > d.start_time).then(|| (d.stop_time - d.start_time) / 100.0)
            }
        })
        .unwrap_or(0.01);
    let ok = |s: Status| s <= Status::Warning;
    // a panic is caught here (in an FMU the export layer turns it into fmi2Fatal)
    fn guarded<T>(call: &str, f: impl FnOnce() -> T) -> Result<T, String> {
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).map_err(|p| {
            let m = p
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            format!("the model panicked in {call}: {m}")
        })
    }
    let fail = |what: String| format!("{id}: the trial run before packaging failed: {what}");
    // Co-Simulation
    let (mut i, said) = packaging_instance::<M>(md, "trial run")?;
    let init = guarded("initialisation", || {
        ok(i.setup_experiment(None, start, None))
            && ok(i.enter_initialization_mode())
            && ok(i.exit_initialization_mode())
    })
    .map_err(fail)?;
    if !init {
        return Err(fail(format!("initialisation: {}", said.last())));
    }
    // the outputs' values, to see whether the model moves by itself
    let outputs = |i: &Instance<M>| -> Vec<String> {
        M::build_table()
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| v.access.text(i.model()))
            .collect()
    };
    let before = outputs(&i);
    for k in 0..3 {
        let t = start + k as f64 * h;
        let st = guarded("fmi2DoStep", || i.do_step(t, h)).map_err(fail)?;
        if !ok(st) {
            return Err(fail(format!(
                "fmi2DoStep from t = {t} s over {h} s: {}",
                said.last()
            )));
        }
    }
    if !M::MODEL_EXCHANGE {
        return Ok(());
    }
    let moved = outputs(&i) != before;
    // Model Exchange
    let said = LastMessage::default();
    let sink_said = said.clone();
    let sink = Box::new(move |st: Status, _: &str, msg: &str| {
        if st >= Status::Warning {
            *sink_said.0.lock().unwrap_or_else(|p| p.into_inner()) = msg.to_string();
        }
    });
    let mut i = Instance::<M>::new("trial run (ME)", &md.guid, false, None, false, sink)?;
    let n = i.state_count();
    let me = |s: Status, call: &str| {
        if ok(s) {
            Ok(())
        } else {
            Err(fail(format!("{call}: {}", said.last())))
        }
    };
    let st = guarded("initialisation", || {
        ok(i.setup_experiment(None, start, None))
            && ok(i.enter_initialization_mode())
            && ok(i.exit_initialization_mode())
    })
    .map_err(fail)?;
    me(
        if st { Status::Ok } else { Status::Error },
        "initialisation (Model Exchange)",
    )?;
    let upd = guarded("fmi2NewDiscreteStates", || i.new_discrete_states())
        .map_err(fail)?
        .map_err(|_| fail(format!("fmi2NewDiscreteStates: {}", said.last())))?;
    if n == 0 && M::EVENT_INDICATORS == 0 && upd.next_event_time.is_none() && moved {
        return Err(fail(
            "its outputs move over time in Co-Simulation, but for Model Exchange \
             (MODEL_EXCHANGE = true) it declares no continuous state, event indicator or time \
             event that could move them, so a Model Exchange host would see them frozen: \
             declare its states and their derivatives, or set MODEL_EXCHANGE = false"
                .into(),
        ));
    }
    me(
        guarded("fmi2EnterContinuousTimeMode", || {
            i.enter_continuous_time_mode()
        })
        .map_err(fail)?,
        "fmi2EnterContinuousTimeMode",
    )?;
    let (mut x, mut dx) = (vec![0.0; n], vec![0.0; n]);
    me(
        guarded("fmi2GetContinuousStates", || {
            i.get_continuous_states(&mut x)
        })
        .map_err(fail)?,
        "fmi2GetContinuousStates",
    )?;
    for k in 0..3 {
        let t = start + k as f64 * h;
        me(
            guarded("fmi2GetDerivatives", || i.get_derivatives(&mut dx)).map_err(fail)?,
            "fmi2GetDerivatives",
        )?;
        if let Some(j) = dx.iter().position(|d| !d.is_finite()) {
            return Err(fail(format!(
                "fmi2GetDerivatives at t = {t} s: derivative {j} of {n} is {}",
                dx[j]
            )));
        }
        for (xi, di) in x.iter_mut().zip(&dx) {
            *xi += h * di;
        }
        me(
            guarded("fmi2SetTime", || i.set_time(t + h)).map_err(fail)?,
            "fmi2SetTime",
        )?;
        me(
            guarded("fmi2SetContinuousStates", || i.set_continuous_states(&x)).map_err(fail)?,
            "fmi2SetContinuousStates",
        )?;
        let done = guarded("fmi2CompletedIntegratorStep", || {
            i.completed_integrator_step()
        })
        .map_err(fail)?;
        if done.is_err() {
            return Err(fail(format!(
                "fmi2CompletedIntegratorStep at t = {} s: {}",
                t + h,
                said.last()
            )));
        }
    }
    Ok(())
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

/// Runs the model's reference experiment through the glue ([`fmu_src::Instance`], the code
/// the C ABI calls) and writes its reference results; `Ok(None)` for a model without one.
/// Errors: no default experiment, outputs or inputs that are not Real outputs or inputs
/// (or more than 10 outputs), and a run that fails (with the model's message).
pub fn reference_results<M: FmuModel>(
    md: &ModelDescription,
) -> Result<Option<ReferenceResults>, String> {
    use fmu_src::Status;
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
