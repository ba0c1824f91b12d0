//! The FMI 3.0 front end's safe part: how the model's table appears in FMI 3.0 (scalars,
//! and arrays for the families `name[1]…name[n]`), FMI 3.0's one table of allowed states
//! per function, and `modelDescription.xml` for FMI 3.0. The version-neutral core
//! ([`crate::instance::Instance`]) does the work; [`crate::ffi::fmi3`] is the C ABI.
//!
//! What FMI 3.0 adds and this front end answers "not supported" (with the matching flags):
//! Scheduled Execution (`fmi3InstantiateScheduledExecution` returns NULL), clocks, structural
//! parameters and configuration mode, per-element dependencies
//! (`fmi3GetVariableDependencies`), `fmi3EvaluateDiscreteStates`
//! (`providesEvaluateDiscreteStates="false"`). Types without variables here (Float32,
//! the 8/16/64-bit integers, UInt32, Binary) are refused as for any unknown reference.
//!
//! Output derivatives follow the model: `maxOutputDerivativeOrder` is
//! [`FmuModel::MAX_OUTPUT_DERIVATIVE_ORDER`] and fmi3GetOutputDerivatives answers what
//! fmi2GetRealOutputDerivatives does, a value per element of an array.
//!
//! Early return and intermediate update follow the model: `mightReturnEarlyFromDoStep` with
//! [`FmuModel::RETURNS_EARLY_AT_EVENTS`] (or intermediate update), `providesIntermediateUpdate`
//! and `canReturnEarlyAfterIntermediateUpdate` with [`FmuModel::PROVIDES_INTERMEDIATE_UPDATE`],
//! `intermediateUpdate="true"` on the variables [`FmuModel::is_intermediate`] names. In
//! Intermediate Update Mode (the core's `StepInProgress`) only fmi3GetFloat64 and
//! fmi3SetFloat64 are allowed, on the variables the host registered.
use crate::describe::{describe_unsigned, guid_of_text};
use crate::error::GlueError;
use crate::instance::{Fmi2Fn, FmiState, Interface};
use crate::model::FmuModel;
use crate::variables::{Variable, VariableTable};
use model_description::*;
use std::collections::BTreeMap;
use std::fmt::Write;

/// The value reference of the independent variable `time` in FMI 3.0 (which requires one).
pub const TIME_VR: u32 = 0xFFFF_FF00;
/// Array variables get `ARRAY_VR_BASE` + the value reference of their first element.
pub const ARRAY_VR_BASE: u32 = 0x4000_0000;

/// One FMI 3.0 variable: a scalar of the table, or an array of its scalars.
#[derive(Debug, Clone, PartialEq)]
pub struct Var3 {
    pub vr: u32,
    pub name: String,
    /// The table's value references behind it (one for a scalar).
    pub elements: Vec<u32>,
    pub array: bool,
}

/// The FMI 3.0 view of a table: its variables and, per FMI 3.0 value reference, the
/// scalars it stands for.
#[derive(Debug, Clone, Default)]
pub struct Layout {
    pub vars: Vec<Var3>,
    by_vr: BTreeMap<u32, usize>,
    /// Table value reference → the FMI 3.0 variable it belongs to.
    owner: BTreeMap<u32, u32>,
}

impl Layout {
    /// The scalars behind FMI 3.0 value reference `vr` (the time variable: none).
    pub fn elements(&self, vr: u32) -> Option<&[u32]> {
        self.by_vr
            .get(&vr)
            .map(|&i| self.vars[i].elements.as_slice())
    }
    /// The FMI 3.0 variable a table scalar appears in.
    pub fn owner(&self, scalar: u32) -> Option<u32> {
        self.owner.get(&scalar).copied()
    }
}

/// `name[k]` → (`name`, k).
fn element_of(name: &str) -> Option<(&str, usize)> {
    let open = name.rfind('[')?;
    let inner = name.strip_suffix(']')?.get(open + 1..)?;
    let k: usize = inner.parse().ok()?;
    let base = &name[..open];
    (!base.is_empty() && !base.contains('[') && !base.contains('(')).then_some((base, k))
}

/// Whether two scalars can be elements of one array: same type, causality, variability,
/// initial, unit, display unit, quantity, range and nominal, and neither in the state vector.
fn same_kind<M>(a: &Variable<M>, b: &Variable<M>) -> bool {
    a.base_type() == b.base_type()
        && a.causality == b.causality
        && a.variability == b.variability
        && a.initial == b.initial
        && a.unit == b.unit
        && a.display_unit == b.display_unit
        && a.quantity == b.quantity
        && a.min == b.min
        && a.max == b.max
        && a.nominal == b.nominal
        && a.description == b.description
}

/// The FMI 3.0 layout of `table`: runs of `name[1]…name[n]` (n ≥ 2, consecutive in the
/// table, of one kind, none a state or derivative) become the array `name`; everything else
/// stays a scalar of the same name and value reference.
pub fn layout<M>(table: &VariableTable<M>) -> Layout {
    let vars: Vec<&Variable<M>> = table.iter().collect();
    let in_state_vector = |v: &Variable<M>| {
        table.state_index(v.vr).is_some() || table.derivative_index(v.vr).is_some()
    };
    let mut out = Layout::default();
    let mut i = 0;
    while i < vars.len() {
        let v = vars[i];
        let mut run = 1;
        if let (Some((base, 1)), false) = (element_of(&v.name), in_state_vector(v)) {
            while i + run < vars.len() {
                let w = vars[i + run];
                match element_of(&w.name) {
                    Some((b, k))
                        if b == base && k == run + 1 && same_kind(v, w) && !in_state_vector(w) =>
                    {
                        run += 1
                    }
                    _ => break,
                }
            }
            if run >= 2 {
                let base = base.to_string();
                let elements: Vec<u32> = vars[i..i + run].iter().map(|w| w.vr).collect();
                let vr = ARRAY_VR_BASE + v.vr;
                for e in &elements {
                    out.owner.insert(*e, vr);
                }
                out.by_vr.insert(vr, out.vars.len());
                out.vars.push(Var3 {
                    vr,
                    name: base,
                    elements,
                    array: true,
                });
                i += run;
                continue;
            }
        }
        out.owner.insert(v.vr, v.vr);
        out.by_vr.insert(v.vr, out.vars.len());
        out.vars.push(Var3 {
            vr: v.vr,
            name: v.name.clone(),
            elements: vec![v.vr],
            array: false,
        });
        i += 1;
    }
    out
}

/// One cell is wider than the standard's lists on purpose: the counts
/// (fmi3GetNumberOfContinuousStates, fmi3GetNumberOfEventIndicators; Model Exchange only)
/// are listed for Instantiated and Event Mode, but fmi-rs's Model Exchange loop asks for
/// them in Continuous-Time Mode, so they are answered in every state but Fatal.
///
/// The FMI 3.0 functions whose allowed states the glue checks, and FMI 3.0's one table of
/// those states per interface (the "Allowed Function Calls" of each state in FMI 3.0 §2.3,
/// §3.2 and §4.2, for an FMU without clocks or configuration mode). An instance in the
/// core's Error state allows what Terminated allows (FMI 3.0: a call returning fmi3Error
/// leads to Terminated). The FMI 3.0 front end checks against this table, through
/// [`Fmi3Fn::of`] for the calls it hands to the core; fmu-check's FMI 3.0 sequences check it
/// against a table written separately from the standard's text.
macro_rules! fmi3_functions {
    ($($variant:ident $name:literal $cs:ident $me:ident,)*) => {
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Fmi3Fn {
            $($variant,)*
        }

        impl Fmi3Fn {
            pub const ALL: &'static [Fmi3Fn] = &[$(Fmi3Fn::$variant,)*];

            pub const fn name(self) -> &'static str {
                match self {
                    $(Fmi3Fn::$variant => $name,)*
                }
            }

            /// The states of `interface` it is allowed in (0: not one of its functions).
            pub const fn states_in(self, interface: Interface) -> u16 {
                match (self, interface) {
                    $((Fmi3Fn::$variant, Interface::CoSimulation) => m3::$cs,)*
                    $((Fmi3Fn::$variant, Interface::ModelExchange) => m3::$me,)*
                }
            }
        }
    };
}

/// FMI 3.0's masks over the core's states (StepComplete is Step Mode, StepFailed the state
/// after a discarded step).
mod m3 {
    pub use crate::instance::mask::*;
    use crate::instance::FmiState as S;
    pub const TERMINATED: u16 = S::Terminated as u16;
    pub const ERROR: u16 = S::Error as u16;
    pub const STEP_FAILED: u16 = S::StepFailed as u16;
    pub const CS_GET: u16 = INIT | EVENT | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;
    pub const ME_GET3: u16 = INIT | EVENT | CONTINUOUS | TERMINATED | ERROR;
    /// fmi3Get{VariableType} in Instantiated too: the start values or those set (FMI 3.0).
    pub const CS_GET_VALUES: u16 = INSTANTIATED | CS_GET;
    /// fmi3GetFloat64 and fmi3SetFloat64 in Intermediate Update Mode too (StepInProgress),
    /// for the intermediate variables the host registered (checked per variable).
    pub const CS_GET_FLOAT: u16 = CS_GET_VALUES | STEP_IN_PROGRESS;
    pub const CS_SET_FLOAT: u16 = CS_SET | STEP_IN_PROGRESS;
    /// fmi3Reset: not from inside a step's intermediate update.
    pub const NOT_FATAL_NOT_INTERMEDIATE: u16 = NOT_FATAL & !STEP_IN_PROGRESS;
    pub const ME_GET_VALUES: u16 = INSTANTIATED | ME_GET3;
    pub const CS_SET: u16 = INSTANTIATED | INIT | EVENT | STEP_COMPLETE;
    pub const ME_SET_FLOAT: u16 = INSTANTIATED | INIT | EVENT | CONTINUOUS;
    pub const ME_SET_OTHER: u16 = INSTANTIATED | INIT | EVENT;
    /// The super state Initialized; not after an error (FMI 3.0: an error is Terminated).
    pub const CS_TERMINATE: u16 = EVENT | STEP_COMPLETE | STEP_FAILED;
    pub const ME_TERMINATE3: u16 = EVENT | CONTINUOUS;
    pub const CS_STATE: u16 = INSTANTIATED | CS_GET;
    pub const ME_STATE3: u16 = INSTANTIATED | ME_GET3;
    /// Step Mode and Intermediate Update Mode (the registered outputs only).
    pub const CS_OUTPUT_DERIVATIVES: u16 =
        STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR | STEP_IN_PROGRESS;
    pub const ME_DERIVATIVES: u16 = INIT | EVENT | CONTINUOUS | TERMINATED | ERROR;
    pub const CONFIGURATION_CS: u16 = INSTANTIATED | STEP_COMPLETE;
    pub const CONFIGURATION_ME: u16 = INSTANTIATED | EVENT;
}

fmi3_functions! {
    SetDebugLogging "fmi3SetDebugLogging" NOT_FATAL NOT_FATAL,
    EnterInitializationMode "fmi3EnterInitializationMode" INSTANTIATED INSTANTIATED,
    ExitInitializationMode "fmi3ExitInitializationMode" INIT INIT,
    EnterEventMode "fmi3EnterEventMode" STEP_COMPLETE CONTINUOUS,
    Terminate "fmi3Terminate" CS_TERMINATE ME_TERMINATE3,
    Reset "fmi3Reset" NOT_FATAL_NOT_INTERMEDIATE NOT_FATAL,
    GetFloat64 "fmi3GetFloat64" CS_GET_FLOAT ME_GET_VALUES,
    GetInt32 "fmi3GetInt32" CS_GET_VALUES ME_GET_VALUES,
    GetBoolean "fmi3GetBoolean" CS_GET_VALUES ME_GET_VALUES,
    GetString "fmi3GetString" CS_GET_VALUES ME_GET_VALUES,
    GetOther "fmi3Get" CS_GET_VALUES ME_GET_VALUES,
    SetFloat64 "fmi3SetFloat64" CS_SET_FLOAT ME_SET_FLOAT,
    SetInt32 "fmi3SetInt32" CS_SET ME_SET_OTHER,
    SetBoolean "fmi3SetBoolean" CS_SET ME_SET_OTHER,
    SetString "fmi3SetString" CS_SET ME_SET_OTHER,
    SetOther "fmi3Set" CS_SET ME_SET_OTHER,
    GetClock "fmi3GetClock" NONE NONE,
    SetClock "fmi3SetClock" NONE NONE,
    GetNumberOfVariableDependencies "fmi3GetNumberOfVariableDependencies" CS_STATE ME_STATE3,
    GetVariableDependencies "fmi3GetVariableDependencies" CS_STATE ME_STATE3,
    GetFmuState "fmi3GetFMUState" CS_STATE ME_STATE3,
    SetFmuState "fmi3SetFMUState" CS_STATE ME_STATE3,
    FreeFmuState "fmi3FreeFMUState" CS_STATE ME_STATE3,
    SerializedFmuStateSize "fmi3SerializedFMUStateSize" CS_STATE ME_STATE3,
    SerializeFmuState "fmi3SerializeFMUState" CS_STATE ME_STATE3,
    DeserializeFmuState "fmi3DeserializeFMUState" CS_STATE ME_STATE3,
    GetDirectionalDerivative "fmi3GetDirectionalDerivative" CS_GET ME_GET3,
    GetAdjointDerivative "fmi3GetAdjointDerivative" CS_GET ME_GET3,
    EnterConfigurationMode "fmi3EnterConfigurationMode" CONFIGURATION_CS CONFIGURATION_ME,
    ExitConfigurationMode "fmi3ExitConfigurationMode" NONE NONE,
    IntervalsAndShifts "fmi3Get/Set Interval/Shift" NONE NONE,
    EvaluateDiscreteStates "fmi3EvaluateDiscreteStates" NONE EVENT,
    UpdateDiscreteStates "fmi3UpdateDiscreteStates" EVENT EVENT,
    EnterContinuousTimeMode "fmi3EnterContinuousTimeMode" NONE EVENT,
    CompletedIntegratorStep "fmi3CompletedIntegratorStep" NONE CONTINUOUS,
    SetTime "fmi3SetTime" NONE CONTINUOUS,
    SetContinuousStates "fmi3SetContinuousStates" NONE CONTINUOUS,
    GetContinuousStateDerivatives "fmi3GetContinuousStateDerivatives" NONE ME_DERIVATIVES,
    GetEventIndicators "fmi3GetEventIndicators" NONE ME_DERIVATIVES,
    GetContinuousStates "fmi3GetContinuousStates" NONE ME_DERIVATIVES,
    GetNominalsOfContinuousStates "fmi3GetNominalsOfContinuousStates" NONE ME_DERIVATIVES,
    GetNumberOfEventIndicators "fmi3GetNumberOfEventIndicators" NONE NOT_FATAL,
    GetNumberOfContinuousStates "fmi3GetNumberOfContinuousStates" NONE NOT_FATAL,
    EnterStepMode "fmi3EnterStepMode" EVENT NONE,
    GetOutputDerivatives "fmi3GetOutputDerivatives" CS_OUTPUT_DERIVATIVES NONE,
    DoStep "fmi3DoStep" STEP_COMPLETE NONE,
    ActivateModelPartition "fmi3ActivateModelPartition" NONE NONE,
}

impl Fmi3Fn {
    /// The FMI 3.0 function through which a host reaches the core operation `f` (the
    /// core's checks and messages name the FMI 3.0 function and use this table); `None`
    /// for FMI 2.0 functions FMI 3.0 does not have (the asynchronous status queries,
    /// fmi2CancelStep, fmi2SetRealInputDerivatives), which no FMI 3.0 instance reaches.
    pub const fn of(f: Fmi2Fn) -> Option<Fmi3Fn> {
        use Fmi2Fn as F;
        Some(match f {
            F::SetDebugLogging => Fmi3Fn::SetDebugLogging,
            F::SetupExperiment | F::EnterInitializationMode => Fmi3Fn::EnterInitializationMode,
            F::ExitInitializationMode => Fmi3Fn::ExitInitializationMode,
            F::Terminate => Fmi3Fn::Terminate,
            F::Reset => Fmi3Fn::Reset,
            F::GetReal => Fmi3Fn::GetFloat64,
            F::GetInteger => Fmi3Fn::GetInt32,
            F::GetBoolean => Fmi3Fn::GetBoolean,
            F::GetString => Fmi3Fn::GetString,
            F::SetReal => Fmi3Fn::SetFloat64,
            F::SetInteger => Fmi3Fn::SetInt32,
            F::SetBoolean => Fmi3Fn::SetBoolean,
            F::SetString => Fmi3Fn::SetString,
            F::GetFmuState => Fmi3Fn::GetFmuState,
            F::SetFmuState => Fmi3Fn::SetFmuState,
            F::FreeFmuState => Fmi3Fn::FreeFmuState,
            F::SerializedFmuStateSize => Fmi3Fn::SerializedFmuStateSize,
            F::SerializeFmuState => Fmi3Fn::SerializeFmuState,
            F::DeSerializeFmuState => Fmi3Fn::DeserializeFmuState,
            F::GetDirectionalDerivative => Fmi3Fn::GetDirectionalDerivative,
            F::SetRealInputDerivatives
            | F::CancelStep
            | F::GetStatus
            | F::GetRealStatus
            | F::GetIntegerStatus
            | F::GetBooleanStatus
            | F::GetStringStatus => return None,
            F::GetRealOutputDerivatives => Fmi3Fn::GetOutputDerivatives,
            F::DoStep => Fmi3Fn::DoStep,
            F::EnterEventMode => Fmi3Fn::EnterEventMode,
            F::NewDiscreteStates => Fmi3Fn::UpdateDiscreteStates,
            F::EnterContinuousTimeMode => Fmi3Fn::EnterContinuousTimeMode,
            F::CompletedIntegratorStep => Fmi3Fn::CompletedIntegratorStep,
            F::SetTime => Fmi3Fn::SetTime,
            F::SetContinuousStates => Fmi3Fn::SetContinuousStates,
            F::GetEventIndicators => Fmi3Fn::GetEventIndicators,
            F::GetContinuousStates => Fmi3Fn::GetContinuousStates,
            F::GetDerivatives => Fmi3Fn::GetContinuousStateDerivatives,
            F::GetNominalsOfContinuousStates => Fmi3Fn::GetNominalsOfContinuousStates,
        })
    }
}

/// The states FmiState can be in, as the FMI 3.0 state names (for messages).
pub fn state_name(s: FmiState) -> &'static str {
    match s {
        FmiState::Instantiated => "Instantiated",
        FmiState::InitializationMode => "Initialization Mode",
        FmiState::StepComplete => "Step Mode",
        FmiState::StepFailed => "Step Mode after a discarded step",
        FmiState::EventMode => "Event Mode",
        FmiState::ContinuousTimeMode => "Continuous-Time Mode",
        FmiState::Terminated => "Terminated",
        FmiState::Error => "Error",
        FmiState::Fatal => "Fatal",
        FmiState::StepInProgress => "Intermediate Update Mode",
        FmiState::StepCanceled => "Step Mode",
    }
}

// --- modelDescription.xml (FMI 3.0) -------------------------------------------------------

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

// --- the core's operations with FMI 3.0's arguments ----------------------------------------

use crate::instance::Instance;
use crate::model::Status;

impl<M: FmuModel> Instance<M> {
    /// Takes fmi3InstantiateCoSimulation's early-return and intermediate-update arguments:
    /// each of `required` (FMI 3.0 references) must be a variable with
    /// `intermediateUpdate="true"`; `Err` names the first that is not. A callback from a host
    /// is kept only when the model provides intermediate updates.
    pub(crate) fn take_cs_arguments(
        &mut self,
        early_return_allowed: bool,
        hook: Option<crate::ffi::fmi3::IntermediateHook>,
        required: &[u32],
    ) -> Result<(), String> {
        let lay = self.layout3();
        let mut scalars = Vec::new();
        for &vr in required {
            let Some(els) = lay.elements(vr) else {
                return Err(format!(
                    "fmi3InstantiateCoSimulation: requiredIntermediateVariables names {vr}, which is not a variable of this FMU"
                ));
            };
            for &e in els {
                match self.table.get(e) {
                    Some(v) if M::is_intermediate(v) => scalars.push(e),
                    Some(v) => {
                        return Err(format!(
                            "fmi3InstantiateCoSimulation: requiredIntermediateVariables names '{}', which has no intermediateUpdate=\"true\" (the host may get or set only continuous Real inputs and outputs in Intermediate Update Mode{})",
                            v.name,
                            if M::PROVIDES_INTERMEDIATE_UPDATE { "" } else { ", and this FMU provides no intermediate update" }
                        ))
                    }
                    None => unreachable!("the layout's elements are the table's"),
                }
            }
        }
        self.early_return_allowed = early_return_allowed;
        self.intermediate_hook = hook.filter(|_| M::PROVIDES_INTERMEDIATE_UPDATE);
        self.intermediate_vrs = scalars;
        Ok(())
    }

    fn layout3(&self) -> std::sync::Arc<Layout> {
        self.layout
            .clone()
            .unwrap_or_else(|| std::sync::Arc::new(layout(&self.table)))
    }

    /// The table's scalars behind FMI 3.0 value references `vrs` (the time variable as
    /// `None` where `with_time`), checked against the host's `n_values`.
    fn expand3(
        &mut self,
        f: Fmi2Fn,
        vrs: &[u32],
        n_values: usize,
        with_time: bool,
    ) -> Result<Vec<Option<u32>>, Status> {
        self.allowed(f)?;
        let lay = self.layout3();
        let mut out = Vec::with_capacity(n_values);
        for &vr in vrs {
            if vr == TIME_VR && with_time {
                out.push(None);
                continue;
            }
            match lay.elements(vr) {
                Some(e) => out.extend(e.iter().map(|x| Some(*x))),
                None if vr == TIME_VR => {
                    return Err(self.report(GlueError::invalid(
                        f,
                        "'time' is the independent variable and cannot be set",
                    )))
                }
                None => {
                    return Err(self.report(GlueError::invalid(
                        f,
                        format!("unknown value reference {vr}"),
                    )))
                }
            }
        }
        if out.len() != n_values {
            return Err(self.report(GlueError::invalid(
                f,
                format!(
                    "nValues = {n_values}, but the {} value references hold {} values",
                    vrs.len(),
                    out.len()
                ),
            )));
        }
        Ok(out)
    }

    /// The table's scalars behind FMI 3.0 value references `vrs` (no `time`), checked
    /// against the host's `n_values`.
    fn scalars3(&mut self, f: Fmi2Fn, vrs: &[u32], n_values: usize) -> Result<Vec<u32>, Status> {
        Ok(self
            .expand3(f, vrs, n_values, false)?
            .into_iter()
            .flatten()
            .collect())
    }

    /// fmi3GetFloat64 (arrays expanded, `time` answered from the clock).
    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        let scalars = match self.expand3(Fmi2Fn::GetReal, vrs, out.len(), true) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let known: Vec<u32> = scalars.iter().flatten().copied().collect();
        let mut tmp = vec![0.0; known.len()];
        if !known.is_empty() {
            let s = self.get_real(&known, &mut tmp);
            if s != Status::Ok {
                return s;
            }
        }
        let mut it = tmp.into_iter();
        for (o, sc) in out.iter_mut().zip(&scalars) {
            *o = match sc {
                Some(_) => it.next().unwrap_or(f64::NAN),
                None => self.clock.time,
            };
        }
        Status::Ok
    }

    /// fmi3GetOutputDerivatives: one order per reference, a value per element (arrays
    /// expanded), from [`Instance::output_derivatives`].
    pub fn output_derivatives3(&mut self, vrs: &[u32], orders: &[i32], out: &mut [f64]) -> Status {
        let scalars = match self.expand3(Fmi2Fn::GetRealOutputDerivatives, vrs, out.len(), false) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let lay = self.layout3();
        let per_element: Vec<i32> = vrs
            .iter()
            .zip(orders)
            .flat_map(|(vr, o)| std::iter::repeat_n(*o, lay.elements(*vr).map_or(0, |e| e.len())))
            .collect();
        let scalars: Vec<u32> = scalars.into_iter().flatten().collect();
        self.output_derivatives(&scalars, &per_element, out)
    }

    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        match self.scalars3(Fmi2Fn::SetReal, vrs, values.len()) {
            Ok(scalars) => self.set_real(&scalars, values),
            Err(s) => s,
        }
    }

    pub fn get_int32(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        match self.scalars3(Fmi2Fn::GetInteger, vrs, out.len()) {
            Ok(scalars) => self.get_integer(&scalars, out),
            Err(s) => s,
        }
    }

    pub fn set_int32(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        match self.scalars3(Fmi2Fn::SetInteger, vrs, values.len()) {
            Ok(scalars) => self.set_integer(&scalars, values),
            Err(s) => s,
        }
    }

    pub fn get_boolean3(&mut self, vrs: &[u32], out: &mut [bool]) -> Status {
        match self.scalars3(Fmi2Fn::GetBoolean, vrs, out.len()) {
            Ok(scalars) => self.get_boolean(&scalars, out),
            Err(s) => s,
        }
    }

    pub fn set_boolean3(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        match self.scalars3(Fmi2Fn::SetBoolean, vrs, values.len()) {
            Ok(scalars) => self.set_boolean(&scalars, values),
            Err(s) => s,
        }
    }

    pub fn get_string3(&mut self, vrs: &[u32], out: &mut [String]) -> Status {
        match self.scalars3(Fmi2Fn::GetString, vrs, out.len()) {
            Ok(scalars) => self.get_string(&scalars, out),
            Err(s) => s,
        }
    }

    pub fn set_string3(&mut self, vrs: &[u32], values: &[&str]) -> Status {
        match self.scalars3(Fmi2Fn::SetString, vrs, values.len()) {
            Ok(scalars) => self.set_string(&scalars, values),
            Err(s) => s,
        }
    }

    /// A getter or setter of a type this FMU has no variables of: fine for no references,
    /// otherwise each reference is unknown for that type.
    pub fn no_variables_of(&mut self, f: Fmi3Fn, type_name: &str, vrs: &[u32]) -> Status {
        if let Err(s) = self.allowed3(f) {
            return s;
        }
        match vrs.first() {
            None => Status::Ok,
            Some(vr) => self.fail(
                Status::Error,
                &format!(
                    "fmi3{}{type_name}: value reference {vr} is not a {type_name} variable (this model has none)",
                    if f == Fmi3Fn::GetOther { "Get" } else { "Set" }
                ),
            ),
        }
    }

    /// fmi3GetDirectionalDerivative: arrays expanded; one seed per known scalar, one
    /// sensitivity per unknown scalar.
    pub fn directional3(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        let u = match self.scalars3(Fmi2Fn::GetDirectionalDerivative, unknowns, out.len()) {
            Ok(u) => u,
            Err(s) => return s,
        };
        let k = match self.scalars3(Fmi2Fn::GetDirectionalDerivative, knowns, seed.len()) {
            Ok(k) => k,
            Err(s) => return s,
        };
        self.directional_derivative(&u, &k, seed, out)
    }

    /// fmi3GetAdjointDerivative: sensitivity_k = Σ_u seed_u·∂u/∂k, column by column of the
    /// directional derivatives.
    pub fn adjoint3(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        if let Err(s) = self.allowed3(Fmi3Fn::GetAdjointDerivative) {
            return s;
        }
        let u = match self.scalars3(Fmi2Fn::GetDirectionalDerivative, unknowns, seed.len()) {
            Ok(u) => u,
            Err(s) => return s,
        };
        let k = match self.scalars3(Fmi2Fn::GetDirectionalDerivative, knowns, out.len()) {
            Ok(k) => k,
            Err(s) => return s,
        };
        let mut result = vec![0.0; k.len()];
        let mut column = vec![0.0; u.len()];
        for (r, &kv) in result.iter_mut().zip(&k) {
            let s = self.directional_derivative(&u, &[kv], &[1.0], &mut column);
            if s != Status::Ok {
                return s;
            }
            *r = column.iter().zip(seed).map(|(c, w)| c * w).sum();
        }
        out.copy_from_slice(&result);
        Status::Ok
    }
}
