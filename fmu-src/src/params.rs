//! Blocks of variables declared on the struct that holds them: `#[derive(Parameters)]`
//! (from `fmu-derive`, re-exported here) turns each field with `#[fmu(...)]` into a
//! [`Variable`], and a model's table composes the blocks of its parts.
//!
//! ```
//! use fmu_src::{Block, Parameters, Variable};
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
//! let vars: Vec<Variable<Model>> = (0..2)
//!     .flat_map(|i| {
//!         let b = block.nest(&format!("valve[{}].", i + 1), 100 + 10 * i as u32,
//!             move |m| &m.valves[i], move |m| &mut m.valves[i]);
//!         Valve::variables(&b)
//!     })
//!     .collect();
//! assert_eq!(vars[3].name, "valve[2].Q_N");
//! assert_eq!(vars[3].vr, 111);
//! assert_eq!(vars[3].description, "Rated flow at the rated pressure drop");
//! ```
//!
//! The attributes of a field (`#[fmu(skip)]` leaves one out; a field with neither is a
//! compile error, so a new field cannot be forgotten):
//!
//! * `vr = N` — value reference, an offset from the block's base (required);
//! * `name = "…"` — default: the field's name (`field[{}]` for an array); `{}` stands for the
//!   1-based element of an array field and `{xyz}` for x, y, z;
//! * `fixed` (default), `tunable`, `input` or `output` (read only, no direct feedthrough) —
//!   causality and variability;
//! * `unit = "…"`, `display = "…"` (a display unit needs a unit), `quantity = "…"`;
//! * `min = …`, `max = …` — any expression (literals are checked for min ≤ max);
//! * `stride = N` — value references between array elements (default 1), `len = N` — the
//!   element count of an indexable field that is not an array (`{xyz}` implies 3);
//! * `group` — the field is itself a `Parameters` block (or an array of them): `vr` is its
//!   base, `prefix = "…"` its name prefix (default: `field.`, or `field[{}].` for an
//!   array).
//!
//! The doc comment of a field is its description (required). Field types: `f64` (Real),
//! `i32` and `usize` (Integer; a `usize` needs `min` ≥ 0), `bool` (Boolean), `String`
//! (String), arrays of these, and indexable types of Reals (nalgebra's vectors) with `len` or
//! `{xyz}`.
use crate::variables::Variable;
use std::sync::Arc;

type Get<M, S> = Arc<dyn Fn(&M) -> &S + Send + Sync>;
type GetMut<M, S> = Arc<dyn Fn(&mut M) -> &mut S + Send + Sync>;

/// Where a block of variables lives in a model `M`: its name prefix, its value-reference
/// base and the accessors of the struct `S` that holds it.
pub struct Block<M, S: ?Sized> {
    pub prefix: String,
    pub vr: u32,
    get: Get<M, S>,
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

/// A struct whose fields are variables (`#[derive(Parameters)]`).
pub trait Parameters {
    /// The struct's variables, placed by `block`.
    fn variables<M: 'static>(block: &Block<M, Self>) -> Vec<Variable<M>>;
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
    ($($ty:ty => $rw:ident, $ro:ident, $ctor:ident, $set:ident;)*) => {
        impl<M: 'static, S: ?Sized + 'static> Block<M, S> {
            $(
                #[doc = concat!("A variable of `", stringify!($ty), "` read through `S` (nothing sets it).")]
                pub fn $ro(
                    &self,
                    vr: u32,
                    name: &str,
                    get: impl Fn(&S) -> $ty + Send + Sync + 'static,
                ) -> Variable<M> {
                    let g = self.get.clone();
                    Variable::$ctor(self.vr + vr, &self.name(name), move |m| get(g(m)))
                }

                #[doc = concat!("A variable of `", stringify!($ty), "` read and written through `S`.")]
                pub fn $rw(
                    &self,
                    vr: u32,
                    name: &str,
                    get: impl Fn(&S) -> $ty + Send + Sync + 'static,
                    set: impl Fn(&mut S, $ty) + Send + Sync + 'static,
                ) -> Variable<M> {
                    let gm = self.get_mut.clone();
                    self.$ro(vr, name, get).$set(move |m, x| set(gm(m), x))
                }
            )*
        }
    };
}

accessors! {
    f64 => real, read_real, real, set_real;
    i32 => integer, read_integer, integer, set_integer;
    bool => boolean, read_boolean, boolean, set_boolean;
    String => string, read_string, string, set_string;
}

/// The name of element `i` (0-based) of an array variable: `{}` → i + 1, `{xyz}` → x, y, z.
pub fn element_name(pattern: &str, i: usize) -> String {
    const XYZ: [&str; 3] = ["x", "y", "z"];
    pattern
        .replace("{xyz}", XYZ.get(i).copied().unwrap_or("?"))
        .replace("{}", &(i + 1).to_string())
}

/// A bound of a derived variable as f64 (literals of either kind, constants).
pub fn to_f64(x: impl Into<f64>) -> f64 {
    x.into()
}
