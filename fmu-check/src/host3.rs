//! A raw FMI 3.0 host: the FMI 3.0 functions fmu-check calls, loaded from an FMU's library
//! with libloading, a logger that keeps every message, and what the checks need from an
//! FMI 3.0 `modelDescription.xml` (read here directly: the description types of this
//! workspace are FMI 2.0's). Output flags are read as bytes, so an FMU writing a value that
//! is not 0 or 1 into an `fmi3Boolean` is seen, not undefined behaviour in the checker.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use libloading::Library;
use quick_xml::events::Event;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};
use std::sync::{Arc, Mutex};

pub type Instance = *mut c_void;
pub type FmuState = *mut c_void;
pub type Status = i32;
pub use crate::host::{DISCARD, ERROR, FATAL, OK, WARNING};

/// One Float64 variable of an FMI 3.0 description.
#[derive(Debug, Clone)]
pub struct Float64 {
    pub vr: u32,
    pub name: String,
    pub causality: String,
    pub variability: String,
    /// Its number of values (1 for a scalar, the product of fixed dimensions for an array).
    pub n: usize,
    /// Its range as the variable states it (`min`, `max`), and whether it names a declared
    /// type (which may state a range fmu-check does not read).
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub typed: bool,
}

impl Float64 {
    /// What the description says of setting this variable to `x` ([`SetVerdict`]): open for a
    /// value that is not finite or a variable with a declared type (whose range fmu-check
    /// does not read), invalid outside the range the variable states, valid inside it.
    pub fn verdict(&self, x: f64) -> crate::oracle::SetVerdict {
        use crate::oracle::SetVerdict;
        if self.typed || !x.is_finite() {
            SetVerdict::Open
        } else if self.min.is_none_or(|m| x >= m) && self.max.is_none_or(|m| x <= m) {
            SetVerdict::Valid
        } else {
            SetVerdict::Invalid
        }
    }
}

/// An xs:double attribute (FMI 3.0 writes INF, -INF and NaN as XML Schema does).
fn xs_double(s: &str) -> Option<f64> {
    match s.trim() {
        "INF" | "+INF" => Some(f64::INFINITY),
        "-INF" => Some(f64::NEG_INFINITY),
        "NaN" => Some(f64::NAN),
        t => t.parse().ok(),
    }
}

/// What fmu-check reads from an FMI 3.0 description.
#[derive(Debug, Clone, Default)]
pub struct Description3 {
    pub model_name: String,
    pub token: String,
    pub cs_id: Option<String>,
    pub me_id: Option<String>,
    /// `<ScheduledExecution>`: an interface fmu-check does not exercise.
    pub se_id: Option<String>,
    pub has_event_mode: bool,
    /// `mightReturnEarlyFromDoStep="true"` on `<CoSimulation>`.
    pub might_return_early: bool,
    /// `fixedInternalStepSize` on `<CoSimulation>`: an FMU with one may only advance in
    /// whole internal steps, so a host steps it in multiples of that.
    pub fixed_step: Option<f64>,
    pub floats: Vec<Float64>,
    /// `<ContinuousStateDerivative>` and `<EventIndicator>` entries of ModelStructure.
    pub states: usize,
    pub event_indicators: usize,
    pub start: Option<f64>,
    pub stop: Option<f64>,
}

impl Description3 {
    /// Whether `xml` is an FMI 3.0 description (its `fmiVersion` starts with "3.").
    pub fn is_fmi3(xml: &str) -> bool {
        let Some(at) = xml.find("<fmiModelDescription") else {
            return false;
        };
        let head = &xml[at..];
        let head = &head[..head.find('>').unwrap_or(head.len())];
        head.split("fmiVersion=\"")
            .nth(1)
            .is_some_and(|v| v.starts_with("3."))
    }

    pub fn parse(xml: &str) -> Result<Description3, String> {
        let mut r = quick_xml::Reader::from_str(xml);
        let mut d = Description3::default();
        let mut in_structure = false;
        let mut in_float: Option<Float64> = None;
        loop {
            let ev = r
                .read_event()
                .map_err(|e| format!("modelDescription.xml: {e}"))?;
            let (e, empty) = match &ev {
                Event::Start(e) => (e.clone(), false),
                Event::Empty(e) => (e.clone(), true),
                Event::End(e) => {
                    match e.name().into_inner() {
                        "ModelStructure" => in_structure = false,
                        "Float64" => d.floats.extend(in_float.take()),
                        _ => {}
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let attr = |k: &str| -> Option<String> {
                e.attributes()
                    .flatten()
                    .find_map(|a| (a.key.into_inner() == k).then(|| a.value.to_string()))
            };
            match e.name().into_inner() {
                "fmiModelDescription" => {
                    d.model_name = attr("modelName").unwrap_or_default();
                    d.token = attr("instantiationToken").unwrap_or_default();
                }
                "CoSimulation" => {
                    d.cs_id = attr("modelIdentifier");
                    d.has_event_mode = attr("hasEventMode").as_deref() == Some("true");
                    d.might_return_early =
                        attr("mightReturnEarlyFromDoStep").as_deref() == Some("true");
                    d.fixed_step = attr("fixedInternalStepSize")
                        .and_then(|s| s.parse::<f64>().ok())
                        .filter(|h| h.is_finite() && *h > 0.0);
                }
                "ModelExchange" => d.me_id = attr("modelIdentifier"),
                "ScheduledExecution" => d.se_id = attr("modelIdentifier"),
                "DefaultExperiment" => {
                    d.start = attr("startTime").and_then(|s| s.parse().ok());
                    d.stop = attr("stopTime").and_then(|s| s.parse().ok());
                }
                "ModelStructure" => in_structure = !empty,
                "ContinuousStateDerivative" if in_structure => d.states += 1,
                "EventIndicator" if in_structure => d.event_indicators += 1,
                "Float64" if !in_structure => {
                    let f = Float64 {
                        vr: attr("valueReference")
                            .and_then(|s| s.parse().ok())
                            .ok_or("a Float64 without a valueReference")?,
                        name: attr("name").unwrap_or_default(),
                        causality: attr("causality").unwrap_or_else(|| "local".into()),
                        variability: attr("variability").unwrap_or_else(|| "continuous".into()),
                        n: 1,
                        min: attr("min").and_then(|s| xs_double(&s)),
                        max: attr("max").and_then(|s| xs_double(&s)),
                        typed: attr("declaredType").is_some(),
                    };
                    if empty {
                        d.floats.push(f);
                    } else {
                        in_float = Some(f);
                    }
                }
                "Dimension" => {
                    if let Some(f) = in_float.as_mut() {
                        let n: usize = attr("start")
                            .and_then(|s| s.parse().ok())
                            .ok_or_else(|| {
                                format!(
                                    "{}'{}' has a dimension set by a structural parameter: fmu-check supports only fixed dimensions (start)",
                                    crate::report::NOT_CHECKED,
                                    f.name
                                )
                            })?;
                        f.n *= n;
                    }
                }
                _ => {}
            }
        }
        Ok(d)
    }
}

/// An FMI 3.0 FMU unpacked into a temporary directory, with its description.
pub struct Unpacked3 {
    pub dir: crate::host::Dir,
    pub md: Description3,
}

impl Unpacked3 {
    pub fn open(fmu: &Path) -> Result<Unpacked3, String> {
        let (dir, xml) = crate::host::unpack(fmu)?;
        Self::with(crate::host::Dir::Temp(dir), &xml)
    }

    /// The FMU already unpacked in `dir` (by another process, which removes it).
    pub fn at(dir: &Path) -> Result<Unpacked3, String> {
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))
            .map_err(|e| format!("modelDescription.xml: {e}"))?;
        Self::with(crate::host::Dir::At(dir.to_path_buf()), &xml)
    }

    fn with(dir: crate::host::Dir, xml: &str) -> Result<Unpacked3, String> {
        if !Description3::is_fmi3(xml) {
            return Err("not an FMI 3.0 FMU (fmiVersion is not 3.x)".into());
        }
        let md = Description3::parse(xml)?;
        Ok(Unpacked3 { dir, md })
    }

    /// The library of model identifier `id` for this platform (FMI 3.0 tuple).
    pub fn library(&self, id: &str) -> PathBuf {
        self.dir
            .path()
            .join("binaries/x86_64-linux")
            .join(format!("{id}.so"))
    }

    pub fn resource_path(&self) -> String {
        format!("{}/resources/", self.dir.path().display())
    }
}

type F0 = unsafe extern "C" fn(Instance) -> Status;
type FArr = unsafe extern "C" fn(Instance, *mut f64, usize) -> Status;
pub type LogMessage = unsafe extern "C" fn(*mut c_void, Status, *const c_char, *const c_char);

/// The FMI 3.0 functions fmu-check calls.
pub struct Api3 {
    _lib: Library,
    pub instantiate_me: unsafe extern "C" fn(
        *const c_char,
        *const c_char,
        *const c_char,
        bool,
        bool,
        *mut c_void,
        Option<LogMessage>,
    ) -> Instance,
    #[allow(clippy::type_complexity)]
    pub instantiate_cs: unsafe extern "C" fn(
        *const c_char,
        *const c_char,
        *const c_char,
        bool,
        bool,
        bool,
        bool,
        *const u32,
        usize,
        *mut c_void,
        Option<LogMessage>,
        *const c_void,
    ) -> Instance,
    pub free_instance: unsafe extern "C" fn(Instance),
    pub set_debug_logging:
        unsafe extern "C" fn(Instance, bool, usize, *const *const c_char) -> Status,
    pub enter_initialization_mode:
        unsafe extern "C" fn(Instance, bool, f64, f64, bool, f64) -> Status,
    pub exit_initialization_mode: F0,
    pub enter_event_mode: F0,
    pub terminate: F0,
    pub reset: F0,
    pub get_float64: unsafe extern "C" fn(Instance, *const u32, usize, *mut f64, usize) -> Status,
    pub set_float64: unsafe extern "C" fn(Instance, *const u32, usize, *const f64, usize) -> Status,
    pub get_fmu_state: unsafe extern "C" fn(Instance, *mut FmuState) -> Status,
    pub set_fmu_state: unsafe extern "C" fn(Instance, FmuState) -> Status,
    pub free_fmu_state: unsafe extern "C" fn(Instance, *mut FmuState) -> Status,
    #[allow(clippy::type_complexity)]
    pub update_discrete_states: unsafe extern "C" fn(
        Instance,
        *mut u8,
        *mut u8,
        *mut u8,
        *mut u8,
        *mut u8,
        *mut f64,
    ) -> Status,
    pub enter_continuous_time_mode: F0,
    pub completed_integrator_step: unsafe extern "C" fn(Instance, bool, *mut u8, *mut u8) -> Status,
    pub set_time: unsafe extern "C" fn(Instance, f64) -> Status,
    pub set_continuous_states: unsafe extern "C" fn(Instance, *const f64, usize) -> Status,
    pub get_derivatives: FArr,
    pub get_event_indicators: FArr,
    pub get_continuous_states: FArr,
    pub get_nominals: FArr,
    pub enter_step_mode: F0,
    #[allow(clippy::type_complexity)]
    pub do_step: unsafe extern "C" fn(
        Instance,
        f64,
        f64,
        bool,
        *mut u8,
        *mut u8,
        *mut u8,
        *mut f64,
    ) -> Status,
}

impl Api3 {
    /// Loads the FMI 3.0 functions of the library at `path`.
    pub fn load(path: &Path) -> Result<Api3, String> {
        // SAFETY: loading the FMU's shared library runs its initialisers, which is what
        // every host does.
        let lib = unsafe { Library::new(path) }.map_err(|e| crate::host::load_error(&e))?;
        macro_rules! sym {
            ($name:literal) => {
                // SAFETY: the symbol is typed with the FMI 3.0 signature of its name.
                *unsafe { lib.get($name) }
                    .map_err(|e| format!("{}: {e}", String::from_utf8_lossy($name)))?
            };
        }
        Ok(Api3 {
            instantiate_me: sym!(b"fmi3InstantiateModelExchange"),
            instantiate_cs: sym!(b"fmi3InstantiateCoSimulation"),
            free_instance: sym!(b"fmi3FreeInstance"),
            set_debug_logging: sym!(b"fmi3SetDebugLogging"),
            enter_initialization_mode: sym!(b"fmi3EnterInitializationMode"),
            exit_initialization_mode: sym!(b"fmi3ExitInitializationMode"),
            enter_event_mode: sym!(b"fmi3EnterEventMode"),
            terminate: sym!(b"fmi3Terminate"),
            reset: sym!(b"fmi3Reset"),
            get_float64: sym!(b"fmi3GetFloat64"),
            set_float64: sym!(b"fmi3SetFloat64"),
            get_fmu_state: sym!(b"fmi3GetFMUState"),
            set_fmu_state: sym!(b"fmi3SetFMUState"),
            free_fmu_state: sym!(b"fmi3FreeFMUState"),
            update_discrete_states: sym!(b"fmi3UpdateDiscreteStates"),
            enter_continuous_time_mode: sym!(b"fmi3EnterContinuousTimeMode"),
            completed_integrator_step: sym!(b"fmi3CompletedIntegratorStep"),
            set_time: sym!(b"fmi3SetTime"),
            set_continuous_states: sym!(b"fmi3SetContinuousStates"),
            get_derivatives: sym!(b"fmi3GetContinuousStateDerivatives"),
            get_event_indicators: sym!(b"fmi3GetEventIndicators"),
            get_continuous_states: sym!(b"fmi3GetContinuousStates"),
            get_nominals: sym!(b"fmi3GetNominalsOfContinuousStates"),
            enter_step_mode: sym!(b"fmi3EnterStepMode"),
            do_step: sym!(b"fmi3DoStep"),
            _lib: lib,
        })
    }
}

/// Every message an instance logged, in order.
#[derive(Default, Clone)]
pub struct Log3(pub Arc<Mutex<Vec<(Status, String)>>>);

impl Log3 {
    pub fn len(&self) -> usize {
        self.0.lock().map(|m| m.len()).unwrap_or(0)
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The messages logged after the first `n`.
    pub fn since(&self, n: usize) -> Vec<String> {
        self.0
            .lock()
            .map(|m| m.iter().skip(n).map(|(_, s)| s.clone()).collect())
            .unwrap_or_default()
    }
    /// Whether a message of status `at_least` or worse was logged after the first `n`.
    pub fn since_status(&self, n: usize, at_least: Status) -> bool {
        self.0
            .lock()
            .map(|m| m.iter().skip(n).any(|(st, _)| *st >= at_least))
            .unwrap_or(false)
    }
    pub fn last(&self) -> String {
        self.0
            .lock()
            .ok()
            .and_then(|m| m.last().map(|(_, s)| s.clone()))
            .unwrap_or_default()
    }
}

unsafe extern "C" fn log3(
    env: *mut c_void,
    status: Status,
    _cat: *const c_char,
    msg: *const c_char,
) {
    if env.is_null() || msg.is_null() {
        return;
    }
    // SAFETY: env is the Mutex behind the Log3 of the instance (it outlives it); msg is
    // the FMU's NUL-terminated message, valid during the call.
    unsafe {
        let m = &*(env as *const Mutex<Vec<(Status, String)>>);
        let s = CStr::from_ptr(msg).to_string_lossy().into_owned();
        if let Ok(mut v) = m.lock() {
            v.push((status, s));
        }
    }
}

/// Which interface an FMI 3.0 instance is made for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind3 {
    CoSimulation {
        event_mode: bool,
    },
    /// Co-Simulation with event mode and early return allowed (an FMU that may return early
    /// stops its step at an event, with eventHandlingNeeded).
    CoSimulationEarlyReturn,
    ModelExchange,
}

impl Kind3 {
    /// The interface's name as a host would say it.
    pub fn name(self) -> &'static str {
        match self {
            Kind3::CoSimulation { event_mode: false } => "Co-Simulation",
            Kind3::CoSimulation { event_mode: true } => "Co-Simulation with event mode",
            Kind3::CoSimulationEarlyReturn => "Co-Simulation with event mode and early return",
            Kind3::ModelExchange => "Model Exchange",
        }
    }
    /// The host handles events in Event Mode (Co-Simulation with eventModeUsed).
    pub fn event_mode(self) -> bool {
        matches!(
            self,
            Kind3::CoSimulation { event_mode: true } | Kind3::CoSimulationEarlyReturn
        )
    }
}

/// One live FMI 3.0 instance, freed on drop.
pub struct Inst3<'a> {
    pub api: &'a Api3,
    pub c: Instance,
    pub log: Log3,
}

impl<'a> Inst3<'a> {
    /// Instantiates `kind` with `token`; `None` when the FMU returned NULL.
    pub fn new(api: &'a Api3, u: &Unpacked3, kind: Kind3, token: &str) -> Option<Inst3<'a>> {
        Self::instantiate(api, u, kind, token).ok()
    }

    /// Instantiates `kind` with `token`; when the FMU returns NULL, `Err` holds what it
    /// logged.
    pub fn instantiate(
        api: &'a Api3,
        u: &Unpacked3,
        kind: Kind3,
        token: &str,
    ) -> Result<Inst3<'a>, Vec<String>> {
        Self::with_logging(api, u, kind, token, false)
    }

    /// [`Inst3::instantiate`] with `loggingOn` as given.
    pub fn with_logging(
        api: &'a Api3,
        u: &Unpacked3,
        kind: Kind3,
        token: &str,
        logging_on: bool,
    ) -> Result<Inst3<'a>, Vec<String>> {
        let log = Log3::default();
        let env = Arc::as_ptr(&log.0) as *mut c_void;
        let cstr = |s: &str| CString::new(s).map_err(|_| vec![format!("{s:?} holds a NUL")]);
        let name = cstr("fmu-check")?;
        let token = cstr(token)?;
        let res = cstr(&u.resource_path())?;
        // SAFETY: valid strings for the call; env stays alive in `log` as long as the
        // instance (freed in Drop before log is dropped).
        let c = unsafe {
            match kind {
                Kind3::ModelExchange => (api.instantiate_me)(
                    name.as_ptr(),
                    token.as_ptr(),
                    res.as_ptr(),
                    false,
                    logging_on,
                    env,
                    Some(log3),
                ),
                Kind3::CoSimulation { .. } | Kind3::CoSimulationEarlyReturn => {
                    (api.instantiate_cs)(
                        name.as_ptr(),
                        token.as_ptr(),
                        res.as_ptr(),
                        false,
                        logging_on,
                        kind.event_mode(),
                        kind == Kind3::CoSimulationEarlyReturn,
                        null(),
                        0,
                        env,
                        Some(log3),
                        null(),
                    )
                }
            }
        };
        if c.is_null() {
            Err(log.since(0))
        } else {
            Ok(Inst3 { api, c, log })
        }
    }

    pub fn enter_init(&self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        // SAFETY: a live instance.
        unsafe {
            (self.api.enter_initialization_mode)(
                self.c,
                tolerance.is_some(),
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn call(&self, f: F0) -> Status {
        // SAFETY: a live instance; f is one of its library's F0 functions.
        unsafe { f(self.c) }
    }
    pub fn get_float64(&self, vrs: &[u32], n_values: usize) -> (Status, Vec<f64>) {
        let mut out = vec![f64::NAN; n_values];
        // SAFETY: a live instance; out holds n_values values.
        let s = unsafe {
            (self.api.get_float64)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n_values)
        };
        (s, out)
    }
    pub fn set_float64(&self, vrs: &[u32], values: &[f64]) -> Status {
        // SAFETY: a live instance; the slices are valid for their lengths.
        unsafe {
            (self.api.set_float64)(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }
    pub fn read(&self, f: FArr, n: usize) -> (Status, Vec<f64>) {
        let mut out = vec![f64::NAN; n];
        // SAFETY: a live instance; out holds n values.
        let s = unsafe { f(self.c, out.as_mut_ptr(), n) };
        (s, out)
    }
    pub fn set_states(&self, x: &[f64]) -> Status {
        // SAFETY: a live instance; x holds x.len() values.
        unsafe { (self.api.set_continuous_states)(self.c, x.as_ptr(), x.len()) }
    }
    pub fn set_time(&self, t: f64) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.api.set_time)(self.c, t) }
    }
    /// fmi3UpdateDiscreteStates: status, and the six outputs (flags as the bytes written).
    pub fn update_discrete_states(&self) -> (Status, [u8; 5], f64) {
        let mut b = [7u8; 5];
        let mut next = f64::NAN;
        let p = b.as_mut_ptr();
        // SAFETY: a live instance; five writable bytes and a writable f64.
        let s = unsafe {
            (self.api.update_discrete_states)(
                self.c,
                p,
                p.add(1),
                p.add(2),
                p.add(3),
                p.add(4),
                &mut next,
            )
        };
        (s, b, next)
    }
    pub fn completed_integrator_step(&self) -> (Status, [u8; 2]) {
        let mut b = [7u8; 2];
        let p = b.as_mut_ptr();
        // SAFETY: a live instance; two writable bytes.
        let s = unsafe { (self.api.completed_integrator_step)(self.c, false, p, p.add(1)) };
        (s, b)
    }
    /// fmi3DoStep: status, [eventHandlingNeeded, terminateSimulation, earlyReturn] and
    /// lastSuccessfulTime.
    pub fn do_step(&self, t: f64, h: f64) -> (Status, [u8; 3], f64) {
        let mut b = [7u8; 3];
        let mut last = f64::NAN;
        let p = b.as_mut_ptr();
        // SAFETY: a live instance; three writable bytes and a writable f64.
        let s =
            unsafe { (self.api.do_step)(self.c, t, h, false, p, p.add(1), p.add(2), &mut last) };
        (s, b, last)
    }
    pub fn get_state(&self) -> (Status, FmuState) {
        let mut s: FmuState = null_mut();
        // SAFETY: a live instance; a writable state pointer.
        let st = unsafe { (self.api.get_fmu_state)(self.c, &mut s) };
        (st, s)
    }
    pub fn set_state(&self, s: FmuState) -> Status {
        // SAFETY: a live instance; s came from its fmi3GetFMUState.
        unsafe { (self.api.set_fmu_state)(self.c, s) }
    }
    pub fn free_state(&self, mut s: FmuState) -> Status {
        // SAFETY: a live instance; s came from its fmi3GetFMUState and is freed once.
        unsafe { (self.api.free_fmu_state)(self.c, &mut s) }
    }
}

impl Drop for Inst3<'_> {
    fn drop(&mut self) {
        // SAFETY: the instance was made by this library and is freed once.
        unsafe { (self.api.free_instance)(self.c) }
    }
}
