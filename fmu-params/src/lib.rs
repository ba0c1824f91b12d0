//! Blocks of variables declared on the struct that holds them, with no FMI in them:
//! `#[derive(Parameters)]` (from `fmu-derive`, re-exported here) turns each field with
//! `#[fmu(...)]` into a [`Field`] — its value reference within the block, name, role, unit,
//! range, description and an [`Access`] that reads and writes it — and a model composes the
//! blocks of its parts with [`Block::nest`]. Physics crates depend on this crate alone; the
//! FMI glue (`fmu-src`) turns fields into FMU variables.
//!
//! ```
//! use fmu_params::{Block, Field, Parameters, Role};
//!
//! #[derive(Parameters)]
//! pub struct Valve {
//!     /// Spool time constant
//!     #[fmu(vr = 0, unit = "s", display = "ms", min = 1e-6)]
//!     pub tau: f64,
//!     /// Rated flow at the rated pressure drop
//!     #[fmu(vr = 1, name = "Q_N", unit = "m3/s", display = "L/min", min = 0.0, tunable)]
//!     pub rated_flow: f64,
//! }
//!
//! pub struct Model { pub valves: [Valve; 2] }
//!
//! // the valves' blocks at 100 and 110, named valve[1].tau, valve[1].Q_N, valve[2].tau, ...
//! let block = Block::new("", 0, |m: &Model| m, |m: &mut Model| m);
//! let fields: Vec<Field<Model>> = (0..2)
//!     .flat_map(|i| {
//!         let b = block.nest(&format!("valve[{}].", i + 1), 100 + 10 * i as u32,
//!             move |m| &m.valves[i], move |m| &mut m.valves[i]);
//!         Valve::fields(&b)
//!     })
//!     .collect();
//! assert_eq!(fields[3].name, "valve[2].Q_N");
//! assert_eq!(fields[3].vr, 111);
//! assert_eq!(fields[3].role, Role::Tunable);
//! assert_eq!(fields[3].description, "Rated flow at the rated pressure drop");
//! // each field's value reference is a constant of the struct: no other code repeats it
//! assert_eq!(Valve::VR_RATED_FLOW, 1);
//! ```
//!
//! The attributes of a field (`#[fmu(skip)]` leaves one out; a field with neither is a
//! compile error, so a new field cannot be forgotten):
//!
//! * `vr = N` — value reference, an offset from the block's base (required);
//! * `name = "…"` — default: the field's name (`field[{}]` for an array); `{}` stands for the
//!   1-based element of an array field and `{xyz}` for x, y, z;
//! * `fixed` (default), `tunable`, `input` or `output` (read only, no direct feedthrough) —
//!   the field's [`Role`];
//! * `unit = "…"`, `display = "…"` (a display unit needs a unit), `quantity = "…"`;
//! * `min = …`, `max = …` — any expression (literals are checked for min ≤ max);
//! * `stride = N` — value references between array elements (default 1), `len = N` — the
//!   element count of an indexable field that is not an array (`{xyz}` implies 3);
//! * `group` — the field is itself a `Parameters` block (or an array of them): `vr` is its
//!   base, `prefix = "…"` its name prefix (default: `field.`, or `field[{}].` for an
//!   array).
//!
//! The derive also gives the struct a constant `VR_<FIELD>` per declared field (its value
//! reference within the block; the first element's for an array or a group), for code that
//! must name a variable by reference (dependencies, feedthrough, input derivatives).
//!
//! The doc comment of a field is its description (required). Field types: `f64` (Real),
//! `i32` and `usize` (Integer; a `usize` needs `min` ≥ 0), `bool` (Boolean), `String`
//! (String), arrays of these, and indexable types of Reals (nalgebra's vectors) with `len` or
//! `{xyz}`.
use std::sync::Arc;

/// `#[derive(Parameters)]`: see the crate's documentation.
pub use fmu_derive::Parameters;

type Get<M, T> = Box<dyn Fn(&M) -> T + Send + Sync>;
type Set<M, T> = Box<dyn Fn(&mut M, T) + Send + Sync>;

/// How a value is read from and written to the model `M` (no setter: read only).
pub enum Access<M> {
    Real(Get<M, f64>, Option<Set<M, f64>>),
    Integer(Get<M, i32>, Option<Set<M, i32>>),
    Boolean(Get<M, bool>, Option<Set<M, bool>>),
    String(Get<M, String>, Option<Set<M, String>>),
}

/// The kind of value a field holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

impl BaseType {
    pub fn name(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        }
    }
}

impl<M> Access<M> {
    /// The value in `m` as text (a Real in its shortest exact form: two Reals give the
    /// same text only if they are the same number).
    pub fn text(&self, m: &M) -> String {
        match self {
            Access::Real(g, _) => g(m).to_string(),
            Access::Integer(g, _) => g(m).to_string(),
            Access::Boolean(g, _) => g(m).to_string(),
            Access::String(g, _) => g(m),
        }
    }
    pub fn base_type(&self) -> BaseType {
        match self {
            Access::Real(..) => BaseType::Real,
            Access::Integer(..) => BaseType::Integer,
            Access::Boolean(..) => BaseType::Boolean,
            Access::String(..) => BaseType::String,
        }
    }
    pub fn is_settable(&self) -> bool {
        match self {
            Access::Real(_, s) => s.is_some(),
            Access::Integer(_, s) => s.is_some(),
            Access::Boolean(_, s) => s.is_some(),
            Access::String(_, s) => s.is_some(),
        }
    }
}

/// What a field is to the outside world.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Set before the run starts, then constant.
    Fixed,
    /// Set before the run or between steps, changing the model's behaviour from then on.
    Tunable,
    /// Set by the environment during the run.
    Input,
    /// Read by the environment; nothing sets it (and no input reaches it within a step).
    Output,
    /// Internal, visible for plotting: a continuous state or a derivative that is no output.
    Local,
}

/// One declared field: where it is, what it is and how to reach it.
pub struct Field<M> {
    /// Value reference (the block's base plus the field's offset).
    pub vr: u32,
    pub name: String,
    pub description: String,
    pub role: Role,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub quantity: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For the time derivative of a continuous state (Model Exchange): the state's value
    /// reference. A state is a Real field with a setter that some derivative names.
    pub derivative_of: Option<u32>,
    /// For a derivative or output in Model Exchange: the states and inputs it depends on
    /// (`None`: all of them).
    pub depends_on: Option<Vec<u32>>,
    pub access: Access<M>,
}

impl<M> Field<M> {
    fn new(vr: u32, name: String, access: Access<M>) -> Self {
        Field {
            vr,
            name,
            description: String::new(),
            role: Role::Fixed,
            unit: None,
            display_unit: None,
            quantity: None,
            min: None,
            max: None,
            derivative_of: None,
            depends_on: None,
            access,
        }
    }
    pub fn role(mut self, role: Role) -> Self {
        self.role = role;
        self
    }
    pub fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }
    /// Unit plus the display unit a tool shows by default.
    pub fn units(mut self, unit: &'static str, display: &'static str) -> Self {
        self.unit = Some(unit);
        self.display_unit = Some(display);
        self
    }
    pub fn quantity(mut self, q: &'static str) -> Self {
        self.quantity = Some(q);
        self
    }
    pub fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    pub fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
    /// The time derivative of the state at value reference `state`.
    pub fn derivative_of(mut self, state: u32) -> Self {
        self.derivative_of = Some(state);
        self
    }
    /// In Model Exchange, depends on exactly these states and inputs.
    pub fn depends_on(mut self, vrs: Vec<u32>) -> Self {
        self.depends_on = Some(vrs);
        self
    }
    pub fn describe(mut self, d: &str) -> Self {
        self.description = d.to_string();
        self
    }
    pub fn base_type(&self) -> BaseType {
        self.access.base_type()
    }
}

type GetRef<M, S> = Arc<dyn Fn(&M) -> &S + Send + Sync>;
type GetMut<M, S> = Arc<dyn Fn(&mut M) -> &mut S + Send + Sync>;

/// Where a block of fields lives in a model `M`: its name prefix, its value-reference base
/// and the accessors of the struct `S` that holds it.
pub struct Block<M, S: ?Sized> {
    pub prefix: String,
    pub vr: u32,
    get: GetRef<M, S>,
    get_mut: GetMut<M, S>,
}

impl<M, S: ?Sized> Clone for Block<M, S> {
    fn clone(&self) -> Self {
        Block {
            prefix: self.prefix.clone(),
            vr: self.vr,
            get: self.get.clone(),
            get_mut: self.get_mut.clone(),
        }
    }
}

/// A struct whose fields are declared (`#[derive(Parameters)]`).
pub trait Parameters {
    /// The struct's fields, placed by `block`.
    fn fields<M: 'static>(block: &Block<M, Self>) -> Vec<Field<M>>;
}

// Closures handed to these get higher-ranked signatures (`for<'a> Fn(&'a M) -> &'a S`),
// which a closure built inside `Arc::new` would not.
fn getter<M, S: ?Sized, F: Fn(&M) -> &S>(f: F) -> F {
    f
}
fn getter_mut<M, S: ?Sized, F: Fn(&mut M) -> &mut S>(f: F) -> F {
    f
}

impl<M: 'static, S: ?Sized + 'static> Block<M, S> {
    pub fn new(
        prefix: &str,
        vr: u32,
        get: impl Fn(&M) -> &S + Send + Sync + 'static,
        get_mut: impl Fn(&mut M) -> &mut S + Send + Sync + 'static,
    ) -> Self {
        Block {
            prefix: prefix.to_string(),
            vr,
            get: Arc::new(get),
            get_mut: Arc::new(get_mut),
        }
    }

    /// The block of a part `T` of `S`: `prefix` appended to this block's, `vr` added.
    pub fn nest<T: ?Sized + 'static>(
        &self,
        prefix: &str,
        vr: u32,
        get: impl Fn(&S) -> &T + Send + Sync + 'static,
        get_mut: impl Fn(&mut S) -> &mut T + Send + Sync + 'static,
    ) -> Block<M, T> {
        let (g, gm) = (self.get.clone(), self.get_mut.clone());
        Block {
            prefix: format!("{}{prefix}", self.prefix),
            vr: self.vr + vr,
            get: Arc::new(getter(move |m: &M| get(g(m)))),
            get_mut: Arc::new(getter_mut(move |m: &mut M| get_mut(gm(m)))),
        }
    }

    fn name(&self, name: &str) -> String {
        format!("{}{name}", self.prefix)
    }
}

// For each base type: `read_<type>` (an output: nothing sets it) and `<type>` (read and
// written), both through `S`.
macro_rules! accessors {
    ($($ty:ty => $rw:ident, $ro:ident, $access:ident;)*) => {
        impl<M: 'static, S: ?Sized + 'static> Block<M, S> {
            $(
                #[doc = concat!("A field of `", stringify!($ty), "` read through `S` (nothing sets it).")]
                pub fn $ro(
                    &self,
                    vr: u32,
                    name: &str,
                    get: impl Fn(&S) -> $ty + Send + Sync + 'static,
                ) -> Field<M> {
                    let g = self.get.clone();
                    Field::new(self.vr + vr, self.name(name), Access::$access(Box::new(move |m| get(g(m))), None))
                }

                #[doc = concat!("A field of `", stringify!($ty), "` read and written through `S`.")]
                pub fn $rw(
                    &self,
                    vr: u32,
                    name: &str,
                    get: impl Fn(&S) -> $ty + Send + Sync + 'static,
                    set: impl Fn(&mut S, $ty) + Send + Sync + 'static,
                ) -> Field<M> {
                    let (g, gm) = (self.get.clone(), self.get_mut.clone());
                    Field::new(
                        self.vr + vr,
                        self.name(name),
                        Access::$access(Box::new(move |m| get(g(m))), Some(Box::new(move |m, x| set(gm(m), x)))),
                    )
                }
            )*
        }
    };
}

accessors! {
    f64 => real, read_real, Real;
    i32 => integer, read_integer, Integer;
    bool => boolean, read_boolean, Boolean;
    String => string, read_string, String;
}

/// The name of element `i` (0-based) of an array field: `{}` → i + 1, `{xyz}` → x, y, z.
pub fn element_name(pattern: &str, i: usize) -> String {
    const XYZ: [&str; 3] = ["x", "y", "z"];
    pattern
        .replace("{xyz}", XYZ.get(i).copied().unwrap_or("?"))
        .replace("{}", &(i + 1).to_string())
}

/// A bound of a derived field as f64 (literals of either kind, constants).
pub fn to_f64(x: impl Into<f64>) -> f64 {
    x.into()
}
