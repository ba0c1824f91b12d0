//! A raw FMI 2.0 host: loads an FMU's shared library with libloading and calls its C
//! functions exactly as a C master would, with a C logger that formats messages the way
//! fmpy does. fmu-check and the tests use it to send what tidy hosts never send.
// FMU states are opaque handles owned by the library under test, never dereferenced here.
#![allow(
    non_snake_case,
    clippy::missing_safety_doc,
    clippy::not_unsafe_ptr_arg_deref
)]

use libloading::Library;
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

pub type Component = *mut c_void;
pub type FmuState = *mut c_void;
pub type Status = c_int;
pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;

/// Extracts the FMU archive `fmu` into a new temporary directory; the directory and the
/// text of its modelDescription.xml (FMI 2.0 and FMI 3.0 alike).
pub fn unpack(fmu: &Path) -> Result<(tempfile::TempDir, String), String> {
    let f = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut z = zip::ZipArchive::new(f)
        .map_err(|e| format!("{}: not a zip archive: {e}", fmu.display()))?;
    let dir = tempfile::Builder::new()
        .prefix("fmu-check-")
        .tempdir()
        .map_err(|e| e.to_string())?;
    z.extract(dir.path())
        .map_err(|e| format!("{}: {e}", fmu.display()))?;
    let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
        .map_err(|e| format!("modelDescription.xml: {e}"))?;
    Ok((dir, xml))
}

/// Where an FMU is unpacked: a temporary directory of its own (removed with it), or a
/// directory another process unpacked it into (fmu-check's child processes use their
/// parent's, so that a child the FMU crashes leaves nothing behind).
pub enum Dir {
    Temp(tempfile::TempDir),
    At(PathBuf),
}

impl Dir {
    pub fn path(&self) -> &Path {
        match self {
            Dir::Temp(t) => t.path(),
            Dir::At(p) => p,
        }
    }
}

/// An FMU unpacked into a temporary directory.
pub struct Unpacked {
    pub dir: Dir,
    pub id: String,
}

impl Unpacked {
    /// Unpacks `fmu` and takes its Co-Simulation model identifier from its description.
    pub fn open(fmu: &Path) -> Result<Self, String> {
        let (dir, xml) = unpack(fmu)?;
        Self::with(Dir::Temp(dir), &xml)
    }

    /// The FMU already unpacked in `dir` (by another process, which removes it).
    pub fn at(dir: &Path) -> Result<Self, String> {
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))
            .map_err(|e| format!("modelDescription.xml: {e}"))?;
        Self::with(Dir::At(dir.to_path_buf()), &xml)
    }

    fn with(dir: Dir, xml: &str) -> Result<Self, String> {
        let md = model_description::ModelDescription::from_xml(xml)
            .map_err(|e| format!("modelDescription.xml does not parse: {e:?}"))?;
        Ok(Unpacked {
            dir,
            id: md.co_simulation.model_identifier,
        })
    }
    pub fn from_file(fmu: &Path, id: &str) -> Self {
        let dir = tempfile::Builder::new()
            .prefix("fmu test %20 ")
            .tempdir()
            .expect("tempdir");
        let f = std::fs::File::open(fmu).expect("open fmu");
        zip::ZipArchive::new(f)
            .expect("zip")
            .extract(dir.path())
            .expect("extract");
        Unpacked {
            dir: Dir::Temp(dir),
            id: id.to_string(),
        }
    }
    pub fn xml(&self) -> String {
        std::fs::read_to_string(self.dir.path().join("modelDescription.xml"))
            .expect("modelDescription.xml")
    }
    pub fn description(&self) -> model_description::ModelDescription {
        model_description::ModelDescription::from_xml(&self.xml())
            .expect("parse modelDescription.xml")
    }
    pub fn guid(&self) -> String {
        self.description().guid
    }
    pub fn library(&self) -> PathBuf {
        self.dir
            .path()
            .join("binaries/linux64")
            .join(format!("{}.so", self.id))
    }
    pub fn resource_uri(&self) -> String {
        format!("file://{}/resources", self.dir.path().display())
    }
    pub fn vr(&self, name: &str) -> u32 {
        self.description()
            .variable(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .1
            .value_reference
    }
}

#[repr(C)]
pub struct CallbackFunctions {
    pub logger: *const c_void,
    pub allocate: *const c_void,
    pub free: *const c_void,
    pub step_finished: *const c_void,
    pub env: *mut c_void,
}

#[repr(C)]
struct TestEnv {
    sink: extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    ctx: *mut c_void,
}

unsafe extern "C" {
    // the C library's allocator: FMI 2.0 hosts must hand the FMU allocateMemory and
    // freeMemory (an FMU that does not set canNotUseMemoryManagementFunctions calls them)
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
    fn test_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
}

/// One logged line: (instance name, status, category, message).
pub type Line = (String, Status, String, String);

/// Messages received by one logger, in order.
#[derive(Default, Clone)]
pub struct Messages(pub Arc<Mutex<Vec<Line>>>);

impl Messages {
    pub fn all(&self) -> Vec<Line> {
        self.0.lock().unwrap().clone()
    }
    pub fn clear(&self) {
        self.0.lock().unwrap().clear()
    }
    /// The last message text, or "".
    pub fn last(&self) -> String {
        self.0
            .lock()
            .unwrap()
            .last()
            .map(|l| l.3.clone())
            .unwrap_or_default()
    }
    pub fn contains(&self, needle: &str) -> bool {
        self.0.lock().unwrap().iter().any(|l| l.3.contains(needle))
    }
}

extern "C" fn sink(
    ctx: *mut c_void,
    inst: *const c_char,
    status: c_int,
    cat: *const c_char,
    msg: *const c_char,
) {
    // SAFETY: ctx is the Arc<Mutex<..>> pointer installed by `Host::callbacks`; the strings are NUL-terminated.
    unsafe {
        let m = &*(ctx as *const Mutex<Vec<Line>>);
        let s = |p: *const c_char| CStr::from_ptr(p).to_string_lossy().into_owned();
        m.lock().unwrap().push((s(inst), status, s(cat), s(msg)));
    }
}

/// Logger plumbing that must outlive the instances using it.
pub struct LogBox {
    _env: Box<TestEnv>,
    pub callbacks: Box<CallbackFunctions>,
    pub messages: Messages,
}

impl LogBox {
    pub fn new() -> Self {
        let messages = Messages::default();
        let mut env = Box::new(TestEnv {
            sink,
            ctx: Arc::as_ptr(&messages.0) as *mut c_void,
        });
        let callbacks = Box::new(CallbackFunctions {
            logger: test_logger as *const c_void,
            allocate: calloc as *const c_void,
            free: free as *const c_void,
            step_finished: std::ptr::null(),
            env: &mut *env as *mut TestEnv as *mut c_void,
        });
        LogBox {
            _env: env,
            callbacks,
            messages,
        }
    }
}

impl Default for LogBox {
    fn default() -> Self {
        Self::new()
    }
}

type F0 = unsafe extern "C" fn(Component) -> Status;
type FGet<T> = unsafe extern "C" fn(Component, *const c_uint, usize, *mut T) -> Status;
type FSet<T> = unsafe extern "C" fn(Component, *const c_uint, usize, *const T) -> Status;

/// The 34 FMI 2.0 CS functions of one loaded library.
pub struct Api {
    _lib: Library,
    pub get_types_platform: unsafe extern "C" fn() -> *const c_char,
    pub get_version: unsafe extern "C" fn() -> *const c_char,
    pub set_debug_logging:
        unsafe extern "C" fn(Component, c_int, usize, *const *const c_char) -> Status,
    pub instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const CallbackFunctions,
        c_int,
        c_int,
    ) -> Component,
    pub free_instance: unsafe extern "C" fn(Component),
    pub setup_experiment: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status,
    pub enter_initialization_mode: F0,
    pub exit_initialization_mode: F0,
    pub terminate: F0,
    pub reset: F0,
    pub get_real: FGet<f64>,
    pub get_integer: FGet<c_int>,
    pub get_boolean: FGet<c_int>,
    pub get_string: FGet<*const c_char>,
    pub set_real: FSet<f64>,
    pub set_integer: FSet<c_int>,
    pub set_boolean: FSet<c_int>,
    pub set_string: FSet<*const c_char>,
    pub get_fmu_state: unsafe extern "C" fn(Component, *mut FmuState) -> Status,
    pub set_fmu_state: unsafe extern "C" fn(Component, FmuState) -> Status,
    pub free_fmu_state: unsafe extern "C" fn(Component, *mut FmuState) -> Status,
    pub serialized_fmu_state_size: unsafe extern "C" fn(Component, FmuState, *mut usize) -> Status,
    pub serialize_fmu_state:
        unsafe extern "C" fn(Component, FmuState, *mut c_char, usize) -> Status,
    pub deserialize_fmu_state:
        unsafe extern "C" fn(Component, *const c_char, usize, *mut FmuState) -> Status,
    pub get_directional_derivative: unsafe extern "C" fn(
        Component,
        *const c_uint,
        usize,
        *const c_uint,
        usize,
        *const f64,
        *mut f64,
    ) -> Status,
    pub set_real_input_derivatives:
        unsafe extern "C" fn(Component, *const c_uint, usize, *const c_int, *const f64) -> Status,
    pub get_real_output_derivatives:
        unsafe extern "C" fn(Component, *const c_uint, usize, *const c_int, *mut f64) -> Status,
    pub do_step: unsafe extern "C" fn(Component, f64, f64, c_int) -> Status,
    pub cancel_step: F0,
    pub get_status: unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status,
    pub get_real_status: unsafe extern "C" fn(Component, c_int, *mut f64) -> Status,
    pub get_integer_status: unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status,
    pub get_boolean_status: unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status,
    pub get_string_status: unsafe extern "C" fn(Component, c_int, *mut *const c_char) -> Status,
    /// Model Exchange's own functions, when the library exports them all.
    pub me: Option<MeApi>,
}

/// fmi2EventInfo.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct EventInfo {
    pub new_discrete_states_needed: c_int,
    pub terminate_simulation: c_int,
    pub nominals_of_continuous_states_changed: c_int,
    pub values_of_continuous_states_changed: c_int,
    pub next_event_time_defined: c_int,
    pub next_event_time: f64,
}

type FArr = unsafe extern "C" fn(Component, *mut f64, usize) -> Status;

/// The 10 functions of FMI 2.0 Model Exchange.
pub struct MeApi {
    pub enter_event_mode: F0,
    pub new_discrete_states: unsafe extern "C" fn(Component, *mut EventInfo) -> Status,
    pub enter_continuous_time_mode: F0,
    pub completed_integrator_step:
        unsafe extern "C" fn(Component, c_int, *mut c_int, *mut c_int) -> Status,
    pub set_time: unsafe extern "C" fn(Component, f64) -> Status,
    pub set_continuous_states: unsafe extern "C" fn(Component, *const f64, usize) -> Status,
    pub get_event_indicators: FArr,
    pub get_continuous_states: FArr,
    pub get_derivatives: FArr,
    pub get_nominals_of_continuous_states: FArr,
}

macro_rules! opt_sym {
    ($lib:expr, $name:literal) => {
        // SAFETY: the symbol, if present, has the FMI 2.0 signature of the field it fills.
        unsafe { $lib.get($name).ok().map(|s| *s) }
    };
}

impl MeApi {
    fn load(lib: &Library) -> Option<MeApi> {
        Some(MeApi {
            enter_event_mode: opt_sym!(lib, b"fmi2EnterEventMode")?,
            new_discrete_states: opt_sym!(lib, b"fmi2NewDiscreteStates")?,
            enter_continuous_time_mode: opt_sym!(lib, b"fmi2EnterContinuousTimeMode")?,
            completed_integrator_step: opt_sym!(lib, b"fmi2CompletedIntegratorStep")?,
            set_time: opt_sym!(lib, b"fmi2SetTime")?,
            set_continuous_states: opt_sym!(lib, b"fmi2SetContinuousStates")?,
            get_event_indicators: opt_sym!(lib, b"fmi2GetEventIndicators")?,
            get_continuous_states: opt_sym!(lib, b"fmi2GetContinuousStates")?,
            get_derivatives: opt_sym!(lib, b"fmi2GetDerivatives")?,
            get_nominals_of_continuous_states: opt_sym!(lib, b"fmi2GetNominalsOfContinuousStates")?,
        })
    }
}

macro_rules! sym {
    ($lib:expr, $name:literal) => {
        // SAFETY: the symbol has the FMI 2.0 signature of the field it fills.
        unsafe {
            *$lib
                .get($name)
                .unwrap_or_else(|e| panic!("missing {}: {e}", String::from_utf8_lossy($name)))
        }
    };
}

/// Loads `path` with its symbols global (RTLD_GLOBAL), for FMUs whose binary expects a
/// host library already in the process (PythonFMU's needs libpython). Kept loaded.
pub fn preload(path: &Path) -> Result<(), String> {
    use libloading::os::unix::{Library as UnixLibrary, RTLD_GLOBAL, RTLD_NOW};
    // SAFETY: loading a shared library; its initialisers run as they would in any host.
    let lib = unsafe { UnixLibrary::open(Some(path), RTLD_NOW | RTLD_GLOBAL) }
        .map_err(|e| format!("cannot preload {}: {e}", path.display()))?;
    std::mem::forget(lib);
    Ok(())
}

/// Why a binary does not load, in the loader's own words (dlerror's text, which
/// libloading keeps as the error's source), with the hint a missing symbol calls for.
pub fn load_error(e: &libloading::Error) -> String {
    let mut why = e.to_string();
    let mut src = std::error::Error::source(e);
    while let Some(s) = src {
        why = format!("{why}: {s}");
        src = s.source();
    }
    let hint = if why.contains("undefined symbol") {
        " (the binary expects a library the host process already holds, as PythonFMU's expects \
         libpython: load it first with --preload LIBRARY)"
    } else {
        ""
    };
    // dlerror's text names the file
    format!("the binary does not load: {why}{hint}")
}

impl Api {
    /// [`Api::load`], with a failure to load or a missing function as a message.
    pub fn try_load(path: &Path) -> Result<Api, String> {
        // SAFETY: as in `load`.
        if let Err(e) = unsafe { Library::new(path) } {
            return Err(load_error(&e));
        }
        std::panic::catch_unwind(|| Api::load(path)).map_err(|p| {
            p.downcast_ref::<String>()
                .cloned()
                .unwrap_or_else(|| "a function is missing".into())
        })
    }

    pub fn load(path: &Path) -> Api {
        // SAFETY: loading an FMU library runs no initialisers of concern (Rust cdylib).
        let lib = unsafe { Library::new(path) }.expect("load FMU library");
        Api {
            get_types_platform: sym!(lib, b"fmi2GetTypesPlatform"),
            get_version: sym!(lib, b"fmi2GetVersion"),
            set_debug_logging: sym!(lib, b"fmi2SetDebugLogging"),
            instantiate: sym!(lib, b"fmi2Instantiate"),
            free_instance: sym!(lib, b"fmi2FreeInstance"),
            setup_experiment: sym!(lib, b"fmi2SetupExperiment"),
            enter_initialization_mode: sym!(lib, b"fmi2EnterInitializationMode"),
            exit_initialization_mode: sym!(lib, b"fmi2ExitInitializationMode"),
            terminate: sym!(lib, b"fmi2Terminate"),
            reset: sym!(lib, b"fmi2Reset"),
            get_real: sym!(lib, b"fmi2GetReal"),
            get_integer: sym!(lib, b"fmi2GetInteger"),
            get_boolean: sym!(lib, b"fmi2GetBoolean"),
            get_string: sym!(lib, b"fmi2GetString"),
            set_real: sym!(lib, b"fmi2SetReal"),
            set_integer: sym!(lib, b"fmi2SetInteger"),
            set_boolean: sym!(lib, b"fmi2SetBoolean"),
            set_string: sym!(lib, b"fmi2SetString"),
            get_fmu_state: sym!(lib, b"fmi2GetFMUstate"),
            set_fmu_state: sym!(lib, b"fmi2SetFMUstate"),
            free_fmu_state: sym!(lib, b"fmi2FreeFMUstate"),
            serialized_fmu_state_size: sym!(lib, b"fmi2SerializedFMUstateSize"),
            serialize_fmu_state: sym!(lib, b"fmi2SerializeFMUstate"),
            deserialize_fmu_state: sym!(lib, b"fmi2DeSerializeFMUstate"),
            get_directional_derivative: sym!(lib, b"fmi2GetDirectionalDerivative"),
            set_real_input_derivatives: sym!(lib, b"fmi2SetRealInputDerivatives"),
            get_real_output_derivatives: sym!(lib, b"fmi2GetRealOutputDerivatives"),
            do_step: sym!(lib, b"fmi2DoStep"),
            cancel_step: sym!(lib, b"fmi2CancelStep"),
            get_status: sym!(lib, b"fmi2GetStatus"),
            get_real_status: sym!(lib, b"fmi2GetRealStatus"),
            get_integer_status: sym!(lib, b"fmi2GetIntegerStatus"),
            get_boolean_status: sym!(lib, b"fmi2GetBooleanStatus"),
            get_string_status: sym!(lib, b"fmi2GetStringStatus"),
            me: MeApi::load(&lib),
            _lib: lib,
        }
    }
}

/// One live instance with its logger; freed on drop.
pub struct Inst<'a> {
    pub api: &'a Api,
    pub c: Component,
    pub log: LogBox,
}

impl<'a> Inst<'a> {
    /// Instantiates (Co-Simulation) or returns the logger's messages on failure.
    pub fn new(
        api: &'a Api,
        name: &str,
        guid: &str,
        resources: &str,
        logging_on: bool,
    ) -> Result<Self, Vec<Line>> {
        Self::new_as(api, name, guid, resources, logging_on, 1)
    }

    /// Instantiates for Model Exchange (fmuType 0).
    pub fn new_me(
        api: &'a Api,
        name: &str,
        guid: &str,
        resources: &str,
        logging_on: bool,
    ) -> Result<Self, Vec<Line>> {
        Self::new_as(api, name, guid, resources, logging_on, 0)
    }

    /// Instantiates with the raw `fmu_type` (0 ME, 1 CS, anything else for the refusal).
    pub fn new_as(
        api: &'a Api,
        name: &str,
        guid: &str,
        resources: &str,
        logging_on: bool,
        fmu_type: c_int,
    ) -> Result<Self, Vec<Line>> {
        let log = LogBox::new();
        let n = CString::new(name).unwrap();
        let g = CString::new(guid).unwrap();
        let r = CString::new(resources).unwrap();
        // SAFETY: valid strings and callback struct that outlive the call (and the instance).
        let c = unsafe {
            (api.instantiate)(
                n.as_ptr(),
                fmu_type,
                g.as_ptr(),
                r.as_ptr(),
                &*log.callbacks,
                0,
                logging_on as c_int,
            )
        };
        if c.is_null() {
            Err(log.messages.all())
        } else {
            Ok(Inst { api, c, log })
        }
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> Status {
        // SAFETY: live component.
        unsafe {
            (self.api.setup_experiment)(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        }
    }
    /// fmi2SetupExperiment with a defined tolerance.
    pub fn setup_with_tolerance(&self, start: f64, stop: Option<f64>, tolerance: f64) -> Status {
        // SAFETY: live component.
        unsafe {
            (self.api.setup_experiment)(
                self.c,
                1,
                tolerance,
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn enter_init(&self) -> Status {
        // SAFETY: live component.
        unsafe { (self.api.enter_initialization_mode)(self.c) }
    }
    pub fn exit_init(&self) -> Status {
        // SAFETY: live component.
        unsafe { (self.api.exit_initialization_mode)(self.c) }
    }
    /// The FMU answered `got` to a call the standard lets a host make here and expects
    /// fmi2OK from: a finding that names the call and the clause, and what the FMU logged.
    fn require_ok(&self, call: &str, got: Status, clause: &str) {
        if got != OK {
            panic!(
                "{call} returned {got} where it must succeed ({clause}); the FMU's last message: '{}'",
                self.log.messages.last()
            );
        }
    }
    /// setup + enter + exit, each required to succeed.
    pub fn init(&self, start: f64, stop: Option<f64>) {
        const INIT: &str = "FMI 2.0 §2.1.6, initialisation from the default experiment";
        self.require_ok("fmi2SetupExperiment", self.setup(start, stop), INIT);
        self.require_ok("fmi2EnterInitializationMode", self.enter_init(), INIT);
        self.require_ok("fmi2ExitInitializationMode", self.exit_init(), INIT);
    }
    pub fn step(&self, t: f64, h: f64) -> Status {
        // SAFETY: live component.
        unsafe { (self.api.do_step)(self.c, t, h, 1) }
    }
    pub fn get_reals(&self, vrs: &[u32]) -> (Status, Vec<f64>) {
        let mut v = vec![0.0; vrs.len()];
        // SAFETY: arrays of matching length.
        let s = unsafe { (self.api.get_real)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn get_real(&self, vr: u32) -> f64 {
        let (s, v) = self.get_reals(&[vr]);
        self.require_ok(
            &format!("fmi2GetReal(vr {vr})"),
            s,
            "FMI 2.0 §2.1.7, a variable of the description read in a state that allows it",
        );
        v[0]
    }
    pub fn set_real(&self, vr: u32, x: f64) -> Status {
        // SAFETY: arrays of length 1.
        unsafe { (self.api.set_real)(self.c, &vr, 1, &x) }
    }
    pub fn set_integer(&self, vr: u32, x: i32) -> Status {
        // SAFETY: arrays of length 1.
        unsafe { (self.api.set_integer)(self.c, &vr, 1, &x) }
    }
    pub fn set_boolean(&self, vr: u32, x: bool) -> Status {
        let v = x as c_int;
        // SAFETY: arrays of length 1.
        unsafe { (self.api.set_boolean)(self.c, &vr, 1, &v) }
    }
    pub fn get_integer(&self, vr: u32) -> (Status, i32) {
        let mut v: c_int = 0;
        // SAFETY: arrays of length 1.
        let s = unsafe { (self.api.get_integer)(self.c, &vr, 1, &mut v) };
        (s, v)
    }
    /// fmi2GetBoolean, with the C value as it came (the standard allows only 0 and 1).
    pub fn get_boolean(&self, vr: u32) -> (Status, c_int) {
        let mut v: c_int = -1;
        // SAFETY: arrays of length 1.
        let s = unsafe { (self.api.get_boolean)(self.c, &vr, 1, &mut v) };
        (s, v)
    }
    pub fn get_string(&self, vr: u32) -> (Status, Option<String>) {
        let mut p: *const c_char = std::ptr::null();
        // SAFETY: arrays of length 1; a returned pointer is a NUL-terminated string owned by the FMU.
        let s = unsafe { (self.api.get_string)(self.c, &vr, 1, &mut p) };
        let v = (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned());
        (s, v)
    }
    pub fn set_string(&self, vr: u32, x: &str) -> Status {
        let v = CString::new(x).unwrap();
        let p = v.as_ptr();
        // SAFETY: arrays of length 1; the string outlives the call.
        unsafe { (self.api.set_string)(self.c, &vr, 1, &p) }
    }
    /// fmi2SetDebugLogging with the named categories (none: all of them).
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Status {
        let owned: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c).unwrap())
            .collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: an array of valid C strings of the given length.
        unsafe { (self.api.set_debug_logging)(self.c, on as c_int, ptrs.len(), ptrs.as_ptr()) }
    }
    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> (Status, f64) {
        let mut t = f64::NAN;
        // SAFETY: live component, writable pointer.
        let s = unsafe { (self.api.get_real_status)(self.c, 2, &mut t) };
        (s, t)
    }
    /// fmi2GetBooleanStatus(fmi2Terminated), with the C value as it came.
    pub fn terminated(&self) -> (Status, c_int) {
        let mut b: c_int = -1;
        // SAFETY: live component, writable pointer.
        let s = unsafe { (self.api.get_boolean_status)(self.c, 3, &mut b) };
        (s, b)
    }
    pub fn terminate(&self) -> Status {
        // SAFETY: live component.
        unsafe { (self.api.terminate)(self.c) }
    }
    pub fn reset(&self) -> Status {
        // SAFETY: live component.
        unsafe { (self.api.reset)(self.c) }
    }
    /// fmi2GetDirectionalDerivative of `unknowns` for the seed `seed` on `knowns`.
    pub fn directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> (Status, Vec<f64>) {
        assert_eq!(knowns.len(), seed.len(), "one seed value per known");
        let mut out = vec![f64::NAN; unknowns.len()];
        // SAFETY: arrays of the lengths passed.
        let s = unsafe {
            (self.api.get_directional_derivative)(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        (s, out)
    }
    pub fn get_state(&self) -> FmuState {
        let mut s: FmuState = std::ptr::null_mut();
        // SAFETY: live component, writable pointer.
        let st = unsafe { (self.api.get_fmu_state)(self.c, &mut s) };
        self.require_ok("fmi2GetFMUstate", st, STATE_CLAUSE);
        if s.is_null() {
            panic!(
                "fmi2GetFMUstate returned fmi2OK but no FMUstate (a NULL pointer; {STATE_CLAUSE})"
            );
        }
        s
    }
    pub fn set_state(&self, s: FmuState) -> Status {
        // SAFETY: live component; s from this library.
        unsafe { (self.api.set_fmu_state)(self.c, s) }
    }
    pub fn free_state(&self, mut s: FmuState) {
        // SAFETY: s from this library.
        let st = unsafe { (self.api.free_fmu_state)(self.c, &mut s) };
        self.require_ok("fmi2FreeFMUstate", st, STATE_CLAUSE);
        if !s.is_null() {
            panic!(
                "fmi2FreeFMUstate left the FMUstate pointer set: FMI 2.0 §2.1.8 says it returns a null pointer in its argument, so a host cannot tell a freed state from a live one"
            );
        }
    }
    pub fn serialize(&self, s: FmuState) -> Vec<u8> {
        let mut n = 0usize;
        // SAFETY: live component, s from this library, buffer of the reported size.
        let st = unsafe { (self.api.serialized_fmu_state_size)(self.c, s, &mut n) };
        self.require_ok("fmi2SerializedFMUstateSize", st, STATE_CLAUSE);
        let mut buf = vec![0u8; n];
        // SAFETY: as above, the buffer of the size the FMU reported.
        let st = unsafe {
            (self.api.serialize_fmu_state)(self.c, s, buf.as_mut_ptr() as *mut c_char, n)
        };
        self.require_ok("fmi2SerializeFMUstate", st, STATE_CLAUSE);
        buf
    }
    pub fn deserialize(&self, blob: &[u8]) -> (Status, FmuState) {
        let mut s: FmuState = std::ptr::null_mut();
        // SAFETY: blob readable for its length.
        let st = unsafe {
            (self.api.deserialize_fmu_state)(
                self.c,
                blob.as_ptr() as *const c_char,
                blob.len(),
                &mut s,
            )
        };
        (st, s)
    }
}

/// What FMI 2.0 says of FMU states, for the findings of the state calls.
const STATE_CLAUSE: &str =
    "FMI 2.0 §2.1.8, an FMU with canGetAndSetFMUstate and canSerializeFMUstate";

/// Model Exchange calls (the library must export them: [`Api::me`]).
impl Inst<'_> {
    pub fn me(&self) -> &MeApi {
        self.api
            .me
            .as_ref()
            .expect("the library exports Model Exchange")
    }
    pub fn enter_event_mode(&self) -> Status {
        // SAFETY: live component.
        unsafe { (self.me().enter_event_mode)(self.c) }
    }
    pub fn enter_continuous_time_mode(&self) -> Status {
        // SAFETY: live component.
        unsafe { (self.me().enter_continuous_time_mode)(self.c) }
    }
    pub fn new_discrete_states(&self) -> (Status, EventInfo) {
        let mut e = EventInfo::default();
        // SAFETY: live component, writable struct.
        let s = unsafe { (self.me().new_discrete_states)(self.c, &mut e) };
        (s, e)
    }
    /// (status, enterEventMode, terminateSimulation)
    pub fn completed_integrator_step(&self) -> (Status, bool, bool) {
        let (mut ev, mut term) = (-1, -1);
        // SAFETY: live component, writable flags.
        let s = unsafe { (self.me().completed_integrator_step)(self.c, 1, &mut ev, &mut term) };
        (s, ev == 1, term == 1)
    }
    pub fn set_time(&self, t: f64) -> Status {
        // SAFETY: live component.
        unsafe { (self.me().set_time)(self.c, t) }
    }
    pub fn set_states(&self, x: &[f64]) -> Status {
        // SAFETY: an array of the length passed.
        unsafe { (self.me().set_continuous_states)(self.c, x.as_ptr(), x.len()) }
    }
    fn read(&self, f: FArr, n: usize) -> (Status, Vec<f64>) {
        let mut v = vec![f64::NAN; n];
        // SAFETY: an array of the length passed.
        let s = unsafe { f(self.c, v.as_mut_ptr(), n) };
        (s, v)
    }
    pub fn get_states(&self, n: usize) -> (Status, Vec<f64>) {
        self.read(self.me().get_continuous_states, n)
    }
    pub fn get_derivatives(&self, n: usize) -> (Status, Vec<f64>) {
        self.read(self.me().get_derivatives, n)
    }
    pub fn get_event_indicators(&self, n: usize) -> (Status, Vec<f64>) {
        self.read(self.me().get_event_indicators, n)
    }
    pub fn get_nominals(&self, n: usize) -> (Status, Vec<f64>) {
        self.read(self.me().get_nominals_of_continuous_states, n)
    }
    /// setup, initialisation, the first event iteration, into continuous-time mode.
    pub fn init_me(&self, start: f64) -> EventInfo {
        self.init(start, None);
        let (s, e) = self.new_discrete_states();
        const ME: &str = "FMI 2.0 §3.2, the first event iteration after initialisation";
        self.require_ok("fmi2NewDiscreteStates", s, ME);
        self.require_ok(
            "fmi2EnterContinuousTimeMode",
            self.enter_continuous_time_mode(),
            ME,
        );
        e
    }
}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        // SAFETY: the component is live and freed once.
        unsafe { (self.api.free_instance)(self.c) }
    }
}
