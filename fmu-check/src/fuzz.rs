//! Seeded random FMI 2.0 CS call sequences that mix valid and invalid calls of every
//! function (NULL arrays, implausible counts, unknown and mistyped value references,
//! NaN/Inf/denormal values, steps of every size, calls in every state, state round
//! trips with corrupted blobs), each status checked against [`crate::oracle`]; a
//! failing sequence is shrunk to a minimal reproducer.
use crate::host::*;
use crate::oracle::{Call, Cfg, Oracle, SetVerdict, Settable};
use crate::report::{robustness, unexpected_is_robustness};
use std::collections::HashMap;
use std::ffi::{c_char, c_int, CString};
use std::ptr::{null, null_mut};

pub struct Rng(pub u64);
impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    pub fn below(&mut self, n: u64) -> u64 {
        self.next_u64() % n
    }
    pub fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len() as u64) as usize]
    }
    pub fn real(&mut self) -> f64 {
        self.pick(&[
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            1e-310,
            -1e-310,
            1e300,
            -1e300,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            2.7,
            21e6,
            293.15,
        ])
    }
}

/// How a crash trace marks a call given NULL where the standard asks for a pointer (some
/// of the kinds pass NULL arrays or out-pointers when told to; the status getters may
/// still refuse a NULL for a kind they do not have).
pub const NULL_MARK: &str = " (NULL for the pointers it takes)";

/// What each call kind of [`sequence`] exercises (for crash traces).
pub const KINDS: [&str; 24] = [
    "fmi2SetDebugLogging",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetReal",
    "fmi2SetReal",
    "fmi2SetReal",
    "fmi2Set/GetInteger",
    "fmi2Set/GetBoolean",
    "fmi2Set/GetString",
    "fmi2DoStep",
    "fmi2DoStep",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2Serialize/DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative/RealInput/OutputDerivatives",
    "fmi2Get*Status",
    "fmi2GetReal with an implausible count",
];

/// A loaded FMU with its value references by type and its capability flags.
pub struct Fmu {
    pub u: Unpacked,
    pub api: Api,
    pub reals: Vec<u32>,
    pub ints: Vec<u32>,
    pub bools: Vec<u32>,
    pub strings: Vec<u32>,
    /// canGetAndSetFMUstate / canSerializeFMUstate: state calls are only made when set.
    pub states: bool,
    pub serialize: bool,
    /// providesDirectionalDerivative.
    pub derivatives: bool,
    /// canInterpolateInputs, and maxOutputDerivativeOrder ≥ 1.
    pub interpolates: bool,
    pub output_derivatives: bool,
    /// The names of `<LogCategories>` (fmi2SetDebugLogging accepts those only: FMI 2.0.4 §2.1.5).
    pub categories: Vec<String>,
    /// When each Real, Integer, Boolean and String variable may be set and to what (by the
    /// type's letter r, i, b, s and the value reference).
    pub settable: HashMap<(char, u32), Settable>,
    /// This project's contract (`--strict`, the default here): a refused call leaves the
    /// instance as it was, and a call the reference holds valid (it predicts success for
    /// it) succeeds, or the FMU says why it refused it (a message from that call; see
    /// `oracle::unexplained_refusal`). `false` is the standard's reading: the reference may
    /// also move the instance to its error state after any refusal it predicts, and a valid call
    /// may be refused silently.
    pub strict: bool,
}

impl Fmu {
    /// Loads the library of an unpacked FMU.
    pub fn new(u: Unpacked) -> Fmu {
        let api = Api::load(&u.library());
        let md = u.description();
        let by = |k: &str| -> Vec<u32> {
            md.model_variables
                .variables
                .iter()
                .filter(|v| {
                    matches!(
                        (&v.kind, k),
                        (model_description::VariableKind::Real(_), "r")
                            | (model_description::VariableKind::Integer(_), "i")
                            // an Enumeration is read and set as an Integer (FMI 2.0 §2.1.7)
                            | (model_description::VariableKind::Enumeration(_), "i")
                            | (model_description::VariableKind::Boolean(_), "b")
                            | (model_description::VariableKind::String(_), "s")
                    )
                })
                .map(|v| v.value_reference)
                .collect()
        };
        let (reals, ints, bools, strings) = (by("r"), by("i"), by("b"), by("s"));
        let cs = &md.co_simulation;
        let (states, serialize) = (cs.can_get_and_set_fmu_state, cs.can_serialize_fmu_state);
        let derivatives = cs.provides_directional_derivative;
        let (interpolates, output_derivatives) = (
            cs.can_interpolate_inputs,
            cs.max_output_derivative_order >= 1,
        );
        let categories = md
            .log_categories
            .as_ref()
            .map(|l| l.categories.iter().map(|c| c.name.clone()).collect())
            .unwrap_or_default();
        let settable = md
            .model_variables
            .variables
            .iter()
            .filter_map(|v| {
                use model_description::VariableKind as K;
                let (letter, min, max, typed) = match &v.kind {
                    K::Real(r) => (
                        'r',
                        r.min.map(|x| x.0),
                        r.max.map(|x| x.0),
                        r.declared_type.is_some(),
                    ),
                    K::Integer(i) => (
                        'i',
                        i.min.map(f64::from),
                        i.max.map(f64::from),
                        i.declared_type.is_some(),
                    ),
                    K::Boolean(_) => ('b', Some(0.0), Some(1.0), false),
                    K::String(_) => ('s', None, None, false),
                    _ => return None,
                };
                let mut rule = Settable::new(
                    v.causality().as_str(),
                    v.variability().as_str(),
                    v.initial.map(|i| i.as_str()),
                    min,
                    max,
                );
                rule.range_known = !typed;
                rule.boolean = letter == 'b';
                Some(((letter, v.value_reference), rule))
            })
            .fold(
                HashMap::new(),
                |mut m: HashMap<(char, u32), Settable>, (k, rule)| {
                    // aliases share a reference: where their verdicts differ, it is left open
                    m.entry(k)
                        .and_modify(|r| {
                            for s in 0..3 {
                                if r.in_state[s] != rule.in_state[s] {
                                    r.in_state[s] = SetVerdict::Open;
                                }
                            }
                            r.range_known &=
                                rule.range_known && (r.min, r.max) == (rule.min, rule.max);
                        })
                        .or_insert(rule);
                    m
                },
            );
        Fmu {
            categories,
            settable,
            u,
            api,
            reals,
            ints,
            bools,
            strings,
            states,
            serialize,
            derivatives,
            interpolates,
            output_derivatives,
            strict: true,
        }
    }
}

impl Fmu {
    /// What setting the references of type `letter` to `values` is in Instantiated, Init and
    /// StepComplete ([`Settable`]); open for a reference the description does not hold.
    pub fn verdict(&self, letter: char, vrs: &[u32], values: &[f64]) -> [SetVerdict; 3] {
        std::array::from_fn(|k| {
            SetVerdict::all(vrs.iter().zip(values).map(|(vr, &x)| {
                self.settable
                    .get(&(letter, *vr))
                    .map_or(SetVerdict::Open, |rule| rule.verdict(k, x))
            }))
        })
    }
}

/// Where a sequence left the standard: the call, what went wrong, and the calls made. The
/// one failure type of the three fuzzers (FMI 2.0 Co-Simulation, Model Exchange, FMI 3.0).
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    pub step: usize,
    pub message: String,
    pub trace: Vec<String>,
}

impl From<(usize, String, Vec<String>)> for Failure {
    fn from((step, message, trace): (usize, String, Vec<String>)) -> Failure {
        Failure {
            step,
            message,
            trace,
        }
    }
}

/// One random sequence of `calls` calls, leaving out those marked in `skip` (each call
/// draws from its own generator, so leaving one out changes no other: that is what
/// shrinking needs). Checked against the oracle call by call.
pub fn sequence(f: &Fmu, seed: u64, calls: usize, skip: &[bool]) -> Result<(), Failure> {
    let guid = f.u.guid();
    if std::env::var_os("FMU_CHECK_TRACE").is_some() {
        eprintln!(
            "CALL -: fmi2Instantiate(instanceName = \"fuzz %s\", loggingOn = {})",
            seed.is_multiple_of(2)
        );
    }
    let res = f.u.resource_uri();
    let mut inst = Inst::new(&f.api, "fuzz %s", &guid, &res, seed.is_multiple_of(2)).unwrap();
    // debug logging as the host set it: on or off for every category, or (after a call
    // that named some categories only) not known
    let mut logging: Option<bool> = Some(seed.is_multiple_of(2));
    let mut trace: Vec<String> = Vec::new();
    let mut oracle = Oracle::new();
    oracle.strict = f.strict;
    let mut states: Vec<(FmuState, Vec<Cfg>)> = vec![];
    let api = &f.api;
    let vr_of = |r: &mut Rng, own: &[u32], all: &[&[u32]]| -> u32 {
        match r.below(10) {
            0 => 999_999,
            1 => {
                let other = r.pick(all);
                if other.is_empty() {
                    999_998
                } else {
                    r.pick(other)
                }
            }
            _ => {
                if own.is_empty() {
                    999_997
                } else {
                    r.pick(own)
                }
            }
        }
    };
    let all: [&[u32]; 4] = [&f.reals, &f.ints, &f.bools, &f.strings];
    // an earlier call of this sequence returned fmi2Error: the FMU may keep its error state
    let mut errored = false;
    let tracing = std::env::var_os("FMU_CHECK_TRACE").is_some();
    for (step, _) in skip.iter().enumerate().take(calls).filter(|(_, s)| !**s) {
        let mut r = call_rng(seed, 0, step);
        let before = inst.log.messages.all().len();
        let mut what = r.below(24);
        if (17..=20).contains(&what) && !f.states || what == 20 && !f.serialize {
            what = 6; // no state calls to an FMU that does not declare them
        }
        let n = r.pick(&[0usize, 1, 2, 3]);
        let null_arrays = r.below(8) == 0;
        if std::env::var_os("FMU_CHECK_TRACE").is_some() {
            // before the call, so a crash is reported with the call (and its NULLs)
            // (only where a NULL is surely wrong: arrays with a count above 0, the FMU
            // state's out-pointer; the kinds that decide later what they pass are not marked)
            let takes_null = matches!(what, 6..=9) && n > 0 || what == 17;
            // (the status getters and the strings say it themselves, once they know)
            if !matches!(what, 12 | 22) {
                eprintln!(
                    "CALL {step}: {}{}",
                    KINDS[what as usize],
                    if null_arrays && takes_null {
                        NULL_MARK
                    } else {
                        ""
                    }
                );
            }
        }
        // SAFETY: every pointer passed is NULL or valid for the count passed (or the
        // count is above the FMU's plausibility limit, which it refuses before reading).
        let t = oracle.time();
        let valid_vrs = |vrs: &[u32], own: &[u32]| vrs.iter().all(|v| own.contains(v));
        let (status, call): (c_int, Call) = unsafe {
            match what {
                0 => {
                    // a category of the description's, or one it does not have
                    let mut names: Vec<&str> = f.categories.iter().map(|c| c.as_str()).collect();
                    names.push("bogus category");
                    let cat = r.pick(&names);
                    let cats = [CString::new(cat).unwrap()];
                    let ptrs: Vec<*const c_char> = cats.iter().map(|c| c.as_ptr()).collect();
                    let k = r.below(2) as usize;
                    let known = f.categories.iter().any(|c| c == cat);
                    let valid = k == 0 || (!null_arrays && known);
                    let on = r.below(2) as c_int;
                    let s = (api.set_debug_logging)(
                        inst.c,
                        on,
                        k,
                        if null_arrays && k > 0 {
                            null()
                        } else {
                            ptrs.as_ptr()
                        },
                    );
                    if s == OK {
                        logging = if k == 0 { Some(on == 1) } else { None };
                    }
                    (s, Call::SetDebugLogging { valid })
                }
                1 => {
                    let start = r.pick(&[0.0, 0.0, 1.0, f64::NAN, -5.0]);
                    let stop = r.pick(&[10.0, 100.0, 0.5, f64::NAN, -1.0]);
                    let (tol_defined, tol) = (r.below(2) == 1, r.real());
                    let stop_defined = r.below(2) == 1;
                    let s = (api.setup_experiment)(
                        inst.c,
                        tol_defined as c_int,
                        tol,
                        start,
                        stop_defined as c_int,
                        stop,
                    );
                    let call = Call::Setup {
                        tolerance: tol_defined.then_some(tol),
                        start,
                        stop: stop_defined.then_some(stop),
                    };
                    (s, call)
                }
                2 => ((api.enter_initialization_mode)(inst.c), Call::EnterInit),
                3 => ((api.exit_initialization_mode)(inst.c), Call::ExitInit),
                4 => ((api.terminate)(inst.c), Call::Terminate),
                5 => ((api.reset)(inst.c), Call::Reset),
                6 | 7 => {
                    let vrs: Vec<u32> = (0..n).map(|_| vr_of(&mut r, &f.reals, &all)).collect();
                    let mut out = vec![0.0; n];
                    let s = (api.get_real)(
                        inst.c,
                        if null_arrays { null() } else { vrs.as_ptr() },
                        n,
                        if null_arrays {
                            null_mut()
                        } else {
                            out.as_mut_ptr()
                        },
                    );
                    let args_ok = !null_arrays && valid_vrs(&vrs, &f.reals);
                    (s, Call::Get { n, args_ok })
                }
                8 | 9 => {
                    let vrs: Vec<u32> = (0..n).map(|_| vr_of(&mut r, &f.reals, &all)).collect();
                    let vals: Vec<f64> = (0..n).map(|_| r.real()).collect();
                    let s = (api.set_real)(
                        inst.c,
                        vrs.as_ptr(),
                        n,
                        if null_arrays { null() } else { vals.as_ptr() },
                    );
                    let args_ok = !null_arrays && valid_vrs(&vrs, &f.reals);
                    let verdict = f.verdict('r', &vrs, &vals);
                    (
                        s,
                        Call::Set {
                            n,
                            args_ok,
                            verdict,
                        },
                    )
                }
                10 => {
                    let vrs: Vec<u32> = (0..n).map(|_| vr_of(&mut r, &f.ints, &all)).collect();
                    let vals: Vec<c_int> = (0..n)
                        .map(|_| r.pick(&[0, 1, 2, 3, -1, i32::MAX, i32::MIN]))
                        .collect();
                    let args_ok = valid_vrs(&vrs, &f.ints);
                    if r.below(2) == 0 {
                        let s = (api.set_integer)(inst.c, vrs.as_ptr(), n, vals.as_ptr());
                        let as_real: Vec<f64> = vals.iter().map(|&v| f64::from(v)).collect();
                        let verdict = f.verdict('i', &vrs, &as_real);
                        (
                            s,
                            Call::Set {
                                n,
                                args_ok,
                                verdict,
                            },
                        )
                    } else {
                        let mut out = vec![0; n];
                        let s = (api.get_integer)(inst.c, vrs.as_ptr(), n, out.as_mut_ptr());
                        (s, Call::Get { n, args_ok })
                    }
                }
                11 => {
                    let vrs: Vec<u32> = (0..n).map(|_| vr_of(&mut r, &f.bools, &all)).collect();
                    let vals: Vec<c_int> = (0..n).map(|_| r.pick(&[0, 1, 7])).collect();
                    let args_ok = valid_vrs(&vrs, &f.bools);
                    if r.below(2) == 0 {
                        let s = (api.set_boolean)(inst.c, vrs.as_ptr(), n, vals.as_ptr());
                        // fmi2True and fmi2False only (7 is neither)
                        let as_real: Vec<f64> = vals.iter().map(|&v| f64::from(v)).collect();
                        let verdict = f.verdict('b', &vrs, &as_real);
                        (
                            s,
                            Call::Set {
                                n,
                                args_ok,
                                verdict,
                            },
                        )
                    } else {
                        let mut out = vec![0; n];
                        let s = (api.get_boolean)(inst.c, vrs.as_ptr(), n, out.as_mut_ptr());
                        (s, Call::Get { n, args_ok })
                    }
                }
                12 => {
                    let vrs: Vec<u32> = (0..n).map(|_| vr_of(&mut r, &f.strings, &all)).collect();
                    let texts: Vec<CString> = (0..n)
                        .map(|_| CString::new(r.pick(&["", "a %s %n", "ok"])).unwrap())
                        .collect();
                    let mut ptrs: Vec<*const c_char> = texts.iter().map(|c| c.as_ptr()).collect();
                    let null_text = n > 0 && r.below(4) == 0;
                    if null_text {
                        ptrs[0] = null();
                    }
                    if tracing {
                        let mark = if null_text { NULL_MARK } else { "" };
                        eprintln!("CALL {step}: {}{mark}", KINDS[12]);
                    }
                    let args_ok = valid_vrs(&vrs, &f.strings);
                    if r.below(2) == 0 {
                        let s = (api.set_string)(inst.c, vrs.as_ptr(), n, ptrs.as_ptr());
                        (
                            s,
                            Call::Set {
                                n,
                                args_ok: args_ok && !null_text,
                                verdict: f.verdict('s', &vrs, &vec![0.0; n]),
                            },
                        )
                    } else {
                        let mut out = vec![null(); n];
                        let s = (api.get_string)(inst.c, vrs.as_ptr(), n, out.as_mut_ptr());
                        (s, Call::Get { n, args_ok })
                    }
                }
                13..=15 => {
                    let h = r.pick(&[
                        0.01,
                        0.01,
                        0.1,
                        1e-9,
                        0.0,
                        -0.01,
                        f64::NAN,
                        f64::INFINITY,
                        1e-310,
                        1e9,
                    ]);
                    let cp = if r.below(6) == 0 {
                        t + r.pick(&[1.0, -1.0, f64::NAN])
                    } else {
                        t
                    };
                    ((api.do_step)(inst.c, cp, h, 1), Call::DoStep { cp, h })
                }
                16 => ((api.cancel_step)(inst.c), Call::CancelStep),
                17 => {
                    let mut s: FmuState = null_mut();
                    let st =
                        (api.get_fmu_state)(inst.c, if null_arrays { null_mut() } else { &mut s });
                    if st == OK {
                        states.push((s, oracle.now.clone()));
                    }
                    (st, Call::GetState { null: null_arrays })
                }
                18 => {
                    let (s, from) = if states.is_empty() || r.below(5) == 0 {
                        (null_mut(), None)
                    } else {
                        let (s, cfgs) = &states[r.below(states.len() as u64) as usize];
                        (*s, Some(cfgs.clone()))
                    };
                    ((api.set_fmu_state)(inst.c, s), Call::SetState { from })
                }
                19 => {
                    let st = if states.is_empty() {
                        let mut none: FmuState = null_mut();
                        (api.free_fmu_state)(inst.c, &mut none)
                    } else {
                        let i = r.below(states.len() as u64) as usize;
                        let mut s = states.swap_remove(i).0;
                        (api.free_fmu_state)(inst.c, &mut s)
                    };
                    (st, Call::FreeState)
                }
                20 => {
                    if states.is_empty() {
                        let mut size = 0usize;
                        let st = (api.serialized_fmu_state_size)(inst.c, null_mut(), &mut size);
                        (
                            st,
                            Call::SerialRoundTrip {
                                intact: false,
                                size_refused: false,
                            },
                        )
                    } else {
                        let (s, cfgs) = states[r.below(states.len() as u64) as usize].clone();
                        let mut size = 0usize;
                        let st = (api.serialized_fmu_state_size)(inst.c, s, &mut size);
                        if st != OK {
                            // the size of a state the FMU made: valid (this project's
                            // contract holds it to that; the standard's reading lets it fail)
                            (
                                st,
                                Call::SerialRoundTrip {
                                    intact: false,
                                    size_refused: true,
                                },
                            )
                        } else {
                            let mut buf = vec![0u8; size];
                            let full = r.below(5) != 0;
                            let st = (api.serialize_fmu_state)(
                                inst.c,
                                s,
                                buf.as_mut_ptr() as *mut c_char,
                                if full { size } else { size / 2 },
                            );
                            let mut flipped = false;
                            if st == OK && !buf.is_empty() && r.below(2) == 0 {
                                let k = r.below(buf.len() as u64) as usize;
                                buf[k] ^= 1 << r.below(8);
                                flipped = true;
                            }
                            let mut s2: FmuState = null_mut();
                            let st2 = (api.deserialize_fmu_state)(
                                inst.c,
                                buf.as_ptr() as *const c_char,
                                buf.len(),
                                &mut s2,
                            );
                            // a state read back from a damaged blob is not kept: the
                            // standard asks no integrity check of an FMU, so what it holds
                            // is undefined (restoring it would judge the FMU on garbage)
                            if st2 == OK && full && !flipped {
                                states.push((s2, cfgs));
                            } else if st2 == OK {
                                (api.free_fmu_state)(inst.c, &mut s2);
                            }
                            (
                                st.max(st2),
                                Call::SerialRoundTrip {
                                    intact: full && !flipped,
                                    size_refused: false,
                                },
                            )
                        }
                    }
                }
                21 => {
                    let vrs = [vr_of(&mut r, &f.reals, &all)];
                    let mut out = [0.0];
                    let order = [1];
                    match r.below(3) {
                        0 => {
                            let s = (api.get_directional_derivative)(
                                inst.c,
                                vrs.as_ptr(),
                                1,
                                vrs.as_ptr(),
                                1,
                                out.as_ptr(),
                                out.as_mut_ptr(),
                            );
                            let args_ok = f.derivatives && valid_vrs(&vrs, &f.reals);
                            (s, Call::DirectionalDerivative { args_ok })
                        }
                        1 => {
                            let s = (api.set_real_input_derivatives)(
                                inst.c,
                                vrs.as_ptr(),
                                1,
                                order.as_ptr(),
                                out.as_ptr(),
                            );
                            (
                                s,
                                Call::SetInputDerivatives {
                                    supported: f.interpolates,
                                },
                            )
                        }
                        _ => {
                            let s = (api.get_real_output_derivatives)(
                                inst.c,
                                vrs.as_ptr(),
                                1,
                                order.as_ptr(),
                                out.as_mut_ptr(),
                            );
                            (
                                s,
                                Call::GetOutputDerivatives {
                                    supported: f.output_derivatives,
                                },
                            )
                        }
                    }
                }
                22 => {
                    let kind = r.pick(&[0, 1, 2, 3, 9, -1]);
                    let mut rv = 0.0;
                    let mut iv = 0;
                    let mut sv: *const c_char = null();
                    let which = r.below(5) as u8;
                    if tracing {
                        let mark = if null_arrays && matches!(which, 0 | 1 | 3) {
                            NULL_MARK
                        } else {
                            ""
                        };
                        eprintln!("CALL {step}: {}{mark}", KINDS[22]);
                    }
                    let s = match which {
                        0 => (api.get_status)(
                            inst.c,
                            kind,
                            if null_arrays { null_mut() } else { &mut iv },
                        ),
                        1 => (api.get_real_status)(
                            inst.c,
                            kind,
                            if null_arrays { null_mut() } else { &mut rv },
                        ),
                        2 => (api.get_integer_status)(inst.c, kind, &mut iv),
                        3 => (api.get_boolean_status)(
                            inst.c,
                            kind,
                            if null_arrays { null_mut() } else { &mut iv },
                        ),
                        _ => (api.get_string_status)(inst.c, kind, &mut sv),
                    };
                    let null = null_arrays && matches!(which, 0 | 1 | 3);
                    (s, Call::Status { which, kind, null })
                }
                _ => {
                    // huge count: must be refused before any pointer is read
                    let vr = [0u32];
                    let mut out = [0.0];
                    let s = (api.get_real)(inst.c, vr.as_ptr(), 1 << 30, out.as_mut_ptr());
                    (s, Call::HugeCount)
                }
            }
        };
        let name = KINDS[what as usize];
        trace.push(format!(
            "{name}{} -> {}",
            call.args(),
            crate::report::status_name(status, false)
        ));
        let said: Vec<String> = inst.log.messages.all()[before..]
            .iter()
            .map(|l| l.3.clone())
            .collect();
        let said = crate::report::said_text(&said);
        let fail = |message: String, trace: Vec<String>| Failure {
            step,
            message,
            trace,
        };
        if !(0..=5).contains(&status) {
            return Err(fail(
                format!(
                    "{name}{} returned {status}, which is none of fmi2Status's values",
                    call.args()
                ),
                trace,
            ));
        }
        let logged = inst.log.messages.all().len() > before;
        // a reason is a message of status Warning or worse from the call
        let explained = inst.log.messages.all()[before..]
            .iter()
            .any(|l| l.1 >= WARNING);
        if let Err(u) = oracle.observe(&call, status, explained) {
            // a silent refusal of a valid call breaks this project's contract, not the standard
            let robust = u.silent_refusal
                || unexpected_is_robustness(status, &u.predicted, errored && f.strict);
            let m = format!("{name}{} {}; the FMU said {said}", call.args(), u.message);
            return Err(fail(if robust { robustness(m) } else { m }, trace));
        }
        if status >= WARNING && !logged && logging == Some(true) {
            return Err(fail(
                robustness(format!(
                    "{name}{} returned {} without a message, with debug logging on (FMI 2.0.4 §2.1.3: the logger should say why)",
                    call.args(),
                    crate::report::status_name(status, false)
                )),
                trace,
            ));
        }
        // with debug logging off, an FMU should not log information (messages of status
        // fmi2OK: warnings and worse the host may still show, FMI 2.0.4 §2.1.3)
        let informed = inst.log.messages.all()[before..].iter().any(|l| l.1 == OK);
        if status == OK && informed && logging == Some(false) && what != 0 {
            return Err(fail(
                robustness(format!(
                    "{name}{} returned fmi2OK and logged {said} with debug logging off (FMI 2.0.4 §2.1.5: the logger should only be called for the categories enabled)",
                    call.args()
                )),
                trace,
            ));
        }
        errored |= status == ERROR;
    }
    // The instance stays usable after Reset (or, after a panic or fatal error, a new one is).
    if std::env::var_os("FMU_CHECK_TRACE").is_some() {
        // a crash from here on is not the last call's
        eprintln!("CALL end: fmi2FreeFMUstate of the states kept, fmi2Reset, a new run");
    }
    // SAFETY: live component; states made by it.
    unsafe {
        for (mut s, _) in states.drain(..) {
            (api.free_fmu_state)(inst.c, &mut s);
        }
        if (api.reset)(inst.c) != OK {
            inst = Inst::new(&f.api, "after fatal", &guid, &res, false).unwrap();
        }
    }
    inst.init(0.0, None);
    if inst.step(0.0, 0.01) != OK {
        return Err(Failure {
            step: calls,
            message: format!("not usable after Reset: {}", inst.log.messages.last()),
            trace,
        });
    }
    Ok(())
}

/// The smallest subsequence of a failing FMI 2.0 Co-Simulation sequence that still fails
/// ([`shrink_with`] over [`sequence`]).
pub fn shrink(f: &Fmu, seed: u64, calls: usize, first: &Failure) -> Failure {
    shrink_with(calls, first, |skip| sequence(f, seed, calls, skip))
}

/// The smallest subsequence of a failing sequence that still fails, for any of the fuzzers:
/// `run(skip)` replays the sequence with the calls marked in `skip` left out (each call draws
/// from its own generator, so leaving one out changes no other). The calls after the failing
/// one are dropped, then each earlier call is left out when the rest still fails in the same
/// class (a deviation must not shrink into a robustness finding the same sequence also shows).
pub fn shrink_with(
    calls: usize,
    first: &Failure,
    run: impl Fn(&[bool]) -> Result<(), Failure>,
) -> Failure {
    let mut skip = vec![false; calls];
    for s in skip.iter_mut().skip(first.step + 1) {
        *s = true;
    }
    let robust = |m: &str| m.starts_with(crate::report::ROBUSTNESS);
    let same = |r: Result<(), Failure>| {
        r.err()
            .filter(|e| robust(&e.message) == robust(&first.message))
    };
    for k in (0..first.step.min(calls)).rev() {
        skip[k] = true;
        if same(run(&skip)).is_none() {
            skip[k] = false;
        }
    }
    same(run(&skip)).unwrap_or_else(|| first.clone())
}

/// The generator of call `step` of the sequence of `seed` (`salt` tells the fuzzers apart).
pub fn call_rng(seed: u64, salt: u64, step: usize) -> Rng {
    Rng(seed ^ salt ^ (step as u64 + 1).wrapping_mul(0xD1B5_4A32_D192_ED03))
}

#[cfg(test)]
mod shrink_tests {
    use super::*;

    #[test]
    fn shrinking_keeps_exactly_the_calls_the_failure_needs() {
        // fails at its last call when calls 3 and 7 both ran (and 9 is where it shows)
        let run = |skip: &[bool]| -> Result<(), Failure> {
            let ran = |k: usize| !skip[k];
            if ran(3) && ran(7) && ran(9) {
                let trace = (0..10).filter(|&k| ran(k)).map(|k| k.to_string()).collect();
                Err(Failure {
                    step: 9,
                    message: "deviation".into(),
                    trace,
                })
            } else {
                Ok(())
            }
        };
        let first = run(&[false; 12]).unwrap_err();
        let min = shrink_with(12, &first, run);
        assert_eq!(min.trace, ["3", "7", "9"]);
    }
}
