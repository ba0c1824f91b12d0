//! The FMI 3.0 call contract through the raw C ABI of the FMI 3.0 FMUs, as a C importer
//! would call it: instantiation checks, FMI 3.0's state table (with its names in the
//! messages), arrays with nValues checked, NULL pointers, the types and functions this FMU
//! does not have answering with a message, Co-Simulation with and without event mode, Model
//! Exchange, and FMU states that stay with their standard.
use integration_tests::{root, Unpacked, UnpackedExt};
use libloading::Library;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::{Arc, Mutex};

type Inst = *mut c_void;
type Status = c_int;
const OK: Status = 0;
const ERROR: Status = 3;
type LogFn = unsafe extern "C" fn(*mut c_void, Status, *const c_char, *const c_char);

struct Log(Mutex<Vec<String>>);

unsafe extern "C" fn logger(env: *mut c_void, _s: Status, _c: *const c_char, m: *const c_char) {
    // SAFETY: env is the Arc'd Log this test passed; m a NUL-terminated message.
    unsafe {
        let log = &*(env as *const Log);
        log.0
            .lock()
            .unwrap()
            .push(CStr::from_ptr(m).to_string_lossy().into_owned());
    }
}

struct Fmu3 {
    lib: Library,
    token: String,
    u: Unpacked,
    log: Arc<Log>,
}

macro_rules! f {
    ($fmu:expr, $name:literal, $ty:ty) => {{
        // SAFETY: the symbol has the FMI 3.0 signature written at the call.
        let s: libloading::Symbol<$ty> = unsafe {
            $fmu.lib
                .get($name)
                .unwrap_or_else(|e| panic!("{}: {e}", String::from_utf8_lossy($name)))
        };
        *s
    }};
}

impl Fmu3 {
    fn open(id: &str) -> Fmu3 {
        let path = root().join("target/fmu/fmi3").join(format!("{id}.fmu"));
        let u = Unpacked::from_file(&path, id);
        let xml = u.xml();
        let token = xml
            .split("instantiationToken=\"")
            .nth(1)
            .and_then(|t| t.split('"').next())
            .unwrap()
            .to_string();
        let so = u.dir.path().join(format!("binaries/x86_64-linux/{id}.so"));
        // SAFETY: loading the FMU's shared library.
        let lib = unsafe { Library::new(&so) }.expect("load");
        Fmu3 {
            lib,
            token,
            u,
            log: Arc::new(Log(Mutex::new(vec![]))),
        }
    }
    fn vr(&self, name: &str) -> u32 {
        let xml = self.u.xml();
        let at = xml
            .find(&format!("name=\"{name}\" valueReference=\""))
            .unwrap_or_else(|| panic!("{name}"));
        xml[at..]
            .split("valueReference=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap()
            .parse()
            .unwrap()
    }
    fn messages(&self) -> String {
        self.log.0.lock().unwrap().join("\n")
    }
    fn cs(&self, event_mode: bool) -> Inst {
        let inst = f!(
            self,
            b"fmi3InstantiateCoSimulation",
            unsafe extern "C" fn(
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
                Option<LogFn>,
                *const c_void,
            ) -> Inst
        );
        let (n, t) = (
            CString::new("cs").unwrap(),
            CString::new(self.token.clone()).unwrap(),
        );
        // SAFETY: valid strings; the log outlives the instance.
        unsafe {
            inst(
                n.as_ptr(),
                t.as_ptr(),
                null(),
                false,
                false,
                event_mode,
                false,
                null(),
                0,
                Arc::as_ptr(&self.log) as *mut c_void,
                Some(logger),
                null(),
            )
        }
    }
    fn me(&self, token: &str) -> Inst {
        let inst = f!(
            self,
            b"fmi3InstantiateModelExchange",
            unsafe extern "C" fn(
                *const c_char,
                *const c_char,
                *const c_char,
                bool,
                bool,
                *mut c_void,
                Option<LogFn>,
            ) -> Inst
        );
        let (n, t) = (CString::new("me").unwrap(), CString::new(token).unwrap());
        // SAFETY: valid strings; the log outlives the instance.
        unsafe {
            inst(
                n.as_ptr(),
                t.as_ptr(),
                null(),
                false,
                false,
                Arc::as_ptr(&self.log) as *mut c_void,
                Some(logger),
            )
        }
    }
    fn init(&self, c: Inst) -> (Status, Status) {
        let enter = f!(
            self,
            b"fmi3EnterInitializationMode",
            unsafe extern "C" fn(Inst, bool, f64, f64, bool, f64) -> Status
        );
        let exit = f!(
            self,
            b"fmi3ExitInitializationMode",
            unsafe extern "C" fn(Inst) -> Status
        );
        // SAFETY: a live instance.
        unsafe { (enter(c, false, 0.0, 0.0, false, 0.0), exit(c)) }
    }
    fn step(&self, c: Inst, t: f64, h: f64) -> (Status, [bool; 3], f64) {
        let step = f!(
            self,
            b"fmi3DoStep",
            unsafe extern "C" fn(
                Inst,
                f64,
                f64,
                bool,
                *mut bool,
                *mut bool,
                *mut bool,
                *mut f64,
            ) -> Status
        );
        let (mut a, mut b, mut e, mut last) = (true, true, true, -1.0);
        // SAFETY: a live instance and writable flags.
        let s = unsafe { step(c, t, h, true, &mut a, &mut b, &mut e, &mut last) };
        (s, [a, b, e], last)
    }
    fn get_f64(&self, c: Inst, vrs: &[u32], n: usize) -> (Status, Vec<f64>) {
        let get = f!(
            self,
            b"fmi3GetFloat64",
            unsafe extern "C" fn(Inst, *const u32, usize, *mut f64, usize) -> Status
        );
        let mut v = vec![f64::NAN; n];
        // SAFETY: arrays of the lengths passed.
        let s = unsafe { get(c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), n) };
        (s, v)
    }
    fn set_f64(&self, c: Inst, vrs: &[u32], v: &[f64]) -> Status {
        let set = f!(
            self,
            b"fmi3SetFloat64",
            unsafe extern "C" fn(Inst, *const u32, usize, *const f64, usize) -> Status
        );
        // SAFETY: arrays of the lengths passed.
        unsafe { set(c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) }
    }
    fn free(&self, c: Inst) {
        let free = f!(self, b"fmi3FreeInstance", unsafe extern "C" fn(Inst));
        // SAFETY: a live instance, freed once.
        unsafe { free(c) }
    }
}

#[test]
fn instantiation_checks_its_token_and_refuses_scheduled_execution() {
    let fmu = Fmu3::open("LeachateRobot");
    let version = f!(
        fmu,
        b"fmi3GetVersion",
        unsafe extern "C" fn() -> *const c_char
    );
    // SAFETY: a static string.
    assert_eq!(
        unsafe { CStr::from_ptr(version()) }.to_str().unwrap(),
        "3.0"
    );
    assert!(fmu.me("{00000000-0000-0000-0000-000000000000}").is_null());
    assert!(fmu
        .messages()
        .contains("fmi3InstantiateModelExchange: instantiationToken"));
    // the FMI 2.0 GUID is not the FMI 3.0 token
    let guid2 = Unpacked::new("LeachateRobot").guid();
    assert!(fmu.me(&guid2).is_null());
    let se = f!(
        fmu,
        b"fmi3InstantiateScheduledExecution",
        unsafe extern "C" fn(
            *const c_char,
            *const c_char,
            *const c_char,
            bool,
            bool,
            *mut c_void,
            Option<LogFn>,
            *const c_void,
            *const c_void,
            *const c_void,
        ) -> Inst
    );
    let n = CString::new("se").unwrap();
    // SAFETY: valid arguments; callbacks unused.
    let c = unsafe {
        se(
            n.as_ptr(),
            n.as_ptr(),
            null(),
            false,
            false,
            Arc::as_ptr(&fmu.log) as *mut c_void,
            Some(logger),
            null(),
            null(),
            null(),
        )
    };
    assert!(c.is_null());
    assert!(fmu
        .messages()
        .contains("does not support Scheduled Execution"));
}

#[test]
fn co_simulation_with_arrays_counts_and_the_state_table() {
    let fmu = Fmu3::open("LeachateRobot");
    let c = fmu.cs(false);
    assert!(!c.is_null(), "{}", fmu.messages());
    let (q, target, tcp) = (fmu.vr("q"), fmu.vr("q_target"), fmu.vr("tcp.x"));
    // FMI 3.0 reads start values in Instantiated; a host boolean byte other than 0/1 is
    // true (read as a byte, never as a Rust bool)
    assert_eq!(fmu.get_f64(c, &[target], 5).0, OK);
    let set_b = f!(
        fmu,
        b"fmi3SetBoolean",
        unsafe extern "C" fn(Inst, *const u32, usize, *const u8, usize) -> Status
    );
    let get_b = f!(
        fmu,
        b"fmi3GetBoolean",
        unsafe extern "C" fn(Inst, *const u32, usize, *mut u8, usize) -> Status
    );
    let hyd = fmu.vr("hydraulics");
    let mut back = [9u8];
    // SAFETY: arrays of one.
    unsafe {
        assert_eq!(set_b(c, &hyd, 1, &2u8, 1), OK);
        assert_eq!(get_b(c, &hyd, 1, back.as_mut_ptr(), 1), OK);
    }
    assert_eq!(back[0], 1);
    // a step before initialisation: FMI 3.0's name and state in the message
    assert_eq!(fmu.step(c, 0.0, 0.01).0, ERROR);
    assert!(fmu
        .messages()
        .contains("fmi3DoStep: Illegal call sequence (not allowed in Instantiated)"));
    assert_eq!(fmu.init(c), (OK, OK));
    let (s, qs) = fmu.get_f64(c, &[q], 5);
    assert_eq!(s, OK);
    assert!((qs[2] - 1.255).abs() < 0.01, "{qs:?}");
    // nValues must match the arrays' sizes
    assert_eq!(fmu.get_f64(c, &[q], 4).0, ERROR);
    assert!(fmu
        .messages()
        .contains("nValues = 4, but the 1 value references hold 5 values"));
    assert_eq!(fmu.get_f64(c, &[q, tcp], 6).0, OK);
    // the independent variable reads the clock and cannot be set
    let time = 0xFFFF_FF00;
    assert_eq!(fmu.get_f64(c, &[time], 1), (OK, vec![0.0]));
    assert_eq!(fmu.set_f64(c, &[time], &[1.0]), ERROR);
    // a whole array input; a bad element refused with nothing changed
    let (_, t5) = fmu.get_f64(c, &[target], 5);
    let mut bad = t5.clone();
    bad[4] = f64::NAN;
    assert_eq!(fmu.set_f64(c, &[target], &bad), ERROR);
    assert_eq!(fmu.get_f64(c, &[target], 5).1, t5);
    // NULL arrays with counts
    let get = f!(
        fmu,
        b"fmi3GetFloat64",
        unsafe extern "C" fn(Inst, *const u32, usize, *mut f64, usize) -> Status
    );
    // SAFETY: NULLs with non-zero counts are what is refused.
    unsafe {
        assert_eq!(get(c, null(), 1, null_mut(), 0), ERROR);
        assert_eq!(get(c, &q, 1, null_mut(), 5), ERROR);
        assert_eq!(get(c, null(), 0, null_mut(), 0), OK);
    }
    let (s, flags, last) = fmu.step(c, 0.0, 0.01);
    assert_eq!((s, flags), (OK, [false, false, false]));
    assert!((last - 0.01).abs() < 1e-15);
    // no Float32 (or other) variables: refused by reference, fine for none
    let get32 = f!(
        fmu,
        b"fmi3GetFloat32",
        unsafe extern "C" fn(Inst, *const u32, usize, *mut f32, usize) -> Status
    );
    let mut x = [0f32];
    // SAFETY: arrays of the lengths passed.
    unsafe {
        assert_eq!(get32(c, &q, 1, x.as_mut_ptr(), 1), ERROR);
        assert_eq!(get32(c, null(), 0, null_mut(), 0), OK);
    }
    assert!(fmu.messages().contains("is not a Float32 variable"));
    // what FMI 3.0 has and this FMU does not: said so
    let cfg = f!(
        fmu,
        b"fmi3EnterConfigurationMode",
        unsafe extern "C" fn(Inst) -> Status
    );
    let ev = f!(
        fmu,
        b"fmi3EnterEventMode",
        unsafe extern "C" fn(Inst) -> Status
    );
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(cfg(c), ERROR);
        assert_eq!(ev(c), ERROR, "eventModeUsed = false");
    }
    assert!(fmu.messages().contains("no structural parameters"));
    assert!(fmu.messages().contains("eventModeUsed = false"));
    fmu.free(c);
}

#[test]
fn co_simulation_in_event_mode_and_model_exchange() {
    let fmu = Fmu3::open("ClogContact");
    let c = fmu.cs(true);
    assert_eq!(fmu.init(c), (OK, OK));
    assert_eq!(
        fmu.step(c, 0.0, 0.01).0,
        ERROR,
        "Event Mode after initialisation"
    );
    let update = f!(
        fmu,
        b"fmi3UpdateDiscreteStates",
        unsafe extern "C" fn(
            Inst,
            *mut bool,
            *mut bool,
            *mut bool,
            *mut bool,
            *mut bool,
            *mut f64,
        ) -> Status
    );
    let step_mode = f!(
        fmu,
        b"fmi3EnterStepMode",
        unsafe extern "C" fn(Inst) -> Status
    );
    let (mut a, mut b, mut d, mut e, mut g, mut t) = (true, true, true, true, true, 0.0);
    // SAFETY: writable flags; NULL is what is refused in the second call.
    unsafe {
        assert_eq!(
            update(c, &mut a, &mut b, &mut d, &mut e, &mut g, &mut t),
            OK
        );
        assert!(!(a || b || d || e || g));
        assert_eq!(
            update(c, null_mut(), &mut b, &mut d, &mut e, &mut g, &mut t),
            ERROR
        );
        assert_eq!(step_mode(c), OK);
    }
    assert_eq!(fmu.step(c, 0.0, 0.01).0, OK);
    fmu.free(c);

    let me = fmu.me(&fmu.token.clone());
    assert!(!me.is_null());
    assert_eq!(fmu.init(me), (OK, OK));
    let n_z = f!(
        fmu,
        b"fmi3GetNumberOfEventIndicators",
        unsafe extern "C" fn(Inst, *mut usize) -> Status
    );
    let get_z = f!(
        fmu,
        b"fmi3GetEventIndicators",
        unsafe extern "C" fn(Inst, *mut f64, usize) -> Status
    );
    let n_x = f!(
        fmu,
        b"fmi3GetNumberOfContinuousStates",
        unsafe extern "C" fn(Inst, *mut usize) -> Status
    );
    let (mut nz, mut nx) = (0usize, 9usize);
    let mut z = [0.0; 3];
    // SAFETY: writable counts and an array of 3.
    unsafe {
        assert_eq!(n_z(me, &mut nz), OK);
        assert_eq!(n_x(me, &mut nx), OK);
        assert_eq!((nz, nx), (3, 0));
        assert_eq!(get_z(me, z.as_mut_ptr(), 3), OK);
        assert_eq!(get_z(me, z.as_mut_ptr(), 2), ERROR);
    }
    // the indicators are variables too (the ModelStructure's EventIndicator elements)
    let (s, zv) = fmu.get_f64(
        me,
        &[fmu.vr("z.touch"), fmu.vr("z.end"), fmu.vr("z.breakthrough")],
        3,
    );
    assert_eq!(s, OK);
    assert_eq!(zv, z);
    assert_eq!(
        fmu.step(me, 0.0, 0.01).0,
        ERROR,
        "no doStep in Model Exchange"
    );
    assert!(fmu
        .messages()
        .contains("fmi3DoStep: not supported in Model Exchange"));
    fmu.free(me);
}

#[test]
fn fmu_states_stay_with_their_standard() {
    let fmu = Fmu3::open("ClogContact");
    let c = fmu.cs(false);
    assert_eq!(fmu.init(c), (OK, OK));
    let get = f!(
        fmu,
        b"fmi3GetFMUState",
        unsafe extern "C" fn(Inst, *mut *mut c_void) -> Status
    );
    let size = f!(
        fmu,
        b"fmi3SerializedFMUStateSize",
        unsafe extern "C" fn(Inst, *mut c_void, *mut usize) -> Status
    );
    let ser = f!(
        fmu,
        b"fmi3SerializeFMUState",
        unsafe extern "C" fn(Inst, *mut c_void, *mut u8, usize) -> Status
    );
    let de = f!(
        fmu,
        b"fmi3DeserializeFMUState",
        unsafe extern "C" fn(Inst, *const u8, usize, *mut *mut c_void) -> Status
    );
    let free_state = f!(
        fmu,
        b"fmi3FreeFMUState",
        unsafe extern "C" fn(Inst, *mut *mut c_void) -> Status
    );
    let mut s: *mut c_void = null_mut();
    let mut n = 0usize;
    // SAFETY: a live instance, states of this library, buffers of the sizes reported.
    unsafe {
        assert_eq!(get(c, &mut s), OK);
        assert_eq!(size(c, s, &mut n), OK);
        let mut buf = vec![0u8; n];
        assert_eq!(ser(c, s, buf.as_mut_ptr(), n), OK);
        let mut back: *mut c_void = null_mut();
        assert_eq!(de(c, buf.as_ptr(), n, &mut back), OK);
        assert_eq!(free_state(c, &mut back), OK);
        // the same bytes into an FMI 2.0 instance of the same model: refused
        let api = integration_tests::Api::load(&Unpacked::new("ClogContact").library());
        let u2 = Unpacked::new("ClogContact");
        let i2 = integration_tests::Inst::new(&api, "two", &u2.guid(), "", false).unwrap();
        i2.init(0.0, None);
        assert_eq!(i2.deserialize(&buf).0, ERROR);
        assert!(
            i2.log
                .messages
                .contains("another model or interface version"),
            "{:?}",
            i2.log.messages.all()
        );
        assert_eq!(free_state(c, &mut s), OK);
    }
    fmu.free(c);
}
