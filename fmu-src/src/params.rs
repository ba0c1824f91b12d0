//! The parameter blocks of `fmu-params` (re-exported here, so a model that depends on the
//! glue alone can derive them) and their FMU variables: a [`Field`] becomes a
//! [`Variable`] with the causality and variability of its [`Role`], and
//! [`BlockVariables::variables`] gives a derived block's variables directly.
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
//! let vars: Vec<Variable<Valve>> = Valve::variables(&Block::new("valve.", 100, |m| m, |m| m));
//! assert_eq!(vars[1].name, "valve.Q_N");
//! assert_eq!(vars[1].vr, 101);
//! assert_eq!(vars[1].variability, fmu_src::model_description::Variability::Tunable);
//! ```
pub use fmu_params::{element_name, to_f64, Access, BaseType, Block, Field, Parameters, Role};

use crate::variables::Variable;

impl<M> From<Field<M>> for Variable<M> {
    fn from(f: Field<M>) -> Self {
        let v = Variable::from_access(f.vr, &f.name, f.access);
        let mut v = match f.role {
            Role::Fixed => v.fixed(),
            Role::Tunable => v.tunable(),
            Role::Input => v.input(),
            Role::Output => v.output(),
            Role::Local => v.local(),
        }
        .describe(&f.description);
        if let Some(s) = f.derivative_of {
            v = v.derivative_of(s);
        }
        if let Some(d) = &f.depends_on {
            v = v.depends_on(d);
        }
        v.unit = f.unit;
        v.display_unit = f.display_unit;
        v.quantity = f.quantity;
        v.min = f.min;
        v.max = f.max;
        v
    }
}

/// The FMU variables of a derived block (`fmu_src::Parameters`, implemented for every
/// [`Parameters`] block).
pub trait BlockVariables: Parameters {
    /// The block's fields as variables, placed by `block`.
    fn variables<M: 'static>(block: &Block<M, Self>) -> Vec<Variable<M>> {
        Self::fields(block)
            .into_iter()
            .map(Variable::from)
            .collect()
    }
}

impl<T: Parameters + ?Sized> BlockVariables for T {}
