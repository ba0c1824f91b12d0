//! The variable table: the one declaration of every FMU variable.
//!
//! Each [`Variable`] carries its stable value reference, name, causality, variability,
//! initial, unit, display unit, description, range and the accessor that reads and
//! writes it on the model. The get/set dispatch, `modelDescription.xml`, the GUID and
//! the start values all come from this table; nothing restates it.
use model_description::{Causality, Initial, Variability};
use std::sync::{Arc, Mutex};

pub mod arrays;

pub use fmu_params::{Access, BaseType};

/// Which knowns an output or calculated variable depends on (ModelStructure).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Deps {
    /// Omit the attribute: depends on all knowns.
    All,
    /// Depends on exactly these value references (empty = none).
    Only(Vec<u32>),
}

/// One row of the table.
pub struct Variable<M> {
    pub vr: u32,
    pub name: String,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` = the FMI default for the causality/variability combination.
    pub initial: Option<Initial>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub quantity: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
    /// Direct dependence of an output on inputs during stepping (ModelStructure/Outputs).
    pub output_deps: Deps,
    /// Dependence of an initial unknown on the knowns of initialisation.
    pub initial_deps: Deps,
    /// For a state derivative (Model Exchange): the value reference of its state.
    pub derivative_of: Option<u32>,
    /// In Model Exchange, the continuous states (and inputs beyond `output_deps`) a
    /// derivative or output depends on; `None` for a derivative means all knowns.
    pub state_deps: Option<Deps>,
    pub access: Access<M>,
}

impl<M> Variable<M> {
    /// A variable reached through `access`: continuous if a Real, discrete otherwise.
    pub fn from_access(vr: u32, name: &str, access: Access<M>) -> Self {
        let discrete = access.base_type() != BaseType::Real;
        let mut v = Self::new(vr, name, access);
        if discrete {
            v.variability = Variability::Discrete;
        }
        v
    }

    fn new(vr: u32, name: &str, access: Access<M>) -> Self {
        Variable {
            vr,
            name: name.to_string(),
            description: String::new(),
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: None,
            unit: None,
            display_unit: None,
            quantity: None,
            min: None,
            max: None,
            nominal: None,
            output_deps: Deps::All,
            initial_deps: Deps::All,
            derivative_of: None,
            state_deps: None,
            access,
        }
    }

    /// A Real read by `get`; make it settable with [`Variable::set_real`].
    pub fn real(vr: u32, name: &str, get: impl Fn(&M) -> f64 + Send + Sync + 'static) -> Self {
        Self::new(vr, name, Access::Real(Box::new(get), None))
    }
    pub fn integer(vr: u32, name: &str, get: impl Fn(&M) -> i32 + Send + Sync + 'static) -> Self {
        let mut v = Self::new(vr, name, Access::Integer(Box::new(get), None));
        v.variability = Variability::Discrete;
        v
    }
    pub fn boolean(vr: u32, name: &str, get: impl Fn(&M) -> bool + Send + Sync + 'static) -> Self {
        let mut v = Self::new(vr, name, Access::Boolean(Box::new(get), None));
        v.variability = Variability::Discrete;
        v
    }
    pub fn string(vr: u32, name: &str, get: impl Fn(&M) -> String + Send + Sync + 'static) -> Self {
        let mut v = Self::new(vr, name, Access::String(Box::new(get), None));
        v.variability = Variability::Discrete;
        v
    }

    /// Settable Real (panics at table construction if the variable is not a Real: a
    /// programming error in the table, caught by the table's own tests).
    pub fn set_real(mut self, set: impl Fn(&mut M, f64) + Send + Sync + 'static) -> Self {
        match &mut self.access {
            Access::Real(_, s) => *s = Some(Box::new(set)),
            _ => panic!("{}: set_real on a non-Real", self.name),
        }
        self
    }
    pub fn set_integer(mut self, set: impl Fn(&mut M, i32) + Send + Sync + 'static) -> Self {
        match &mut self.access {
            Access::Integer(_, s) => *s = Some(Box::new(set)),
            _ => panic!("{}: set_integer on a non-Integer", self.name),
        }
        self
    }
    pub fn set_boolean(mut self, set: impl Fn(&mut M, bool) + Send + Sync + 'static) -> Self {
        match &mut self.access {
            Access::Boolean(_, s) => *s = Some(Box::new(set)),
            _ => panic!("{}: set_boolean on a non-Boolean", self.name),
        }
        self
    }
    pub fn set_string(mut self, set: impl Fn(&mut M, String) + Send + Sync + 'static) -> Self {
        match &mut self.access {
            Access::String(_, s) => *s = Some(Box::new(set)),
            _ => panic!("{}: set_string on a non-String", self.name),
        }
        self
    }

    /// `causality="parameter" variability="fixed"`.
    pub fn fixed(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self
    }
    /// `causality="parameter" variability="tunable"`.
    pub fn tunable(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Tunable;
        self
    }
    /// `causality="input"`; continuous for Real, discrete otherwise.
    pub fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self
    }
    /// `causality="output"`; `calculated` initial, no direct feedthrough by default.
    pub fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self.output_deps = Deps::Only(vec![]);
        self
    }
    pub fn local(mut self) -> Self {
        self.causality = Causality::Local;
        self
    }
    pub fn discrete(mut self) -> Self {
        self.variability = Variability::Discrete;
        self
    }
    pub fn initial(mut self, i: Initial) -> Self {
        self.initial = Some(i);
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
    pub fn describe(mut self, d: &str) -> Self {
        self.description = d.to_string();
        self
    }
    pub fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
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
    pub fn nominal(mut self, n: f64) -> Self {
        self.nominal = Some(n);
        self
    }
    /// Direct feedthrough: the output depends on these inputs within a step.
    pub fn feedthrough(mut self, vrs: &[u32]) -> Self {
        self.output_deps = Deps::Only(vrs.to_vec());
        self
    }
    /// At initialisation this unknown depends on exactly these knowns.
    pub fn initial_depends_on(mut self, vrs: &[u32]) -> Self {
        self.initial_deps = Deps::Only(vrs.to_vec());
        self
    }

    /// The time derivative of the continuous state `state` (a Real local or output):
    /// `der(x)` of Model Exchange. Derivatives are listed in the table in the order of
    /// the model's state vector.
    pub fn derivative_of(mut self, state: u32) -> Self {
        self.derivative_of = Some(state);
        self
    }
    /// A continuous state: a Real local whose value the glue sets through
    /// fmi2SetContinuousStates, never through fmi2SetReal.
    pub fn state(self) -> Self {
        self.local()
    }
    /// In Model Exchange, this derivative or output depends on these states and inputs
    /// (for an output: beyond its [`Variable::feedthrough`] inputs).
    pub fn depends_on(mut self, vrs: &[u32]) -> Self {
        self.state_deps = Some(Deps::Only(vrs.to_vec()));
        self
    }

    pub fn base_type(&self) -> BaseType {
        self.access.base_type()
    }
}

/// The table of one model, with a lookup by value reference.
pub struct VariableTable<M> {
    vars: Vec<Variable<M>>,
    /// (value reference, index into `vars`), sorted by value reference.
    by_vr: Vec<(u32, usize)>,
    /// Indices of the Reals a step must leave finite (outputs, locals, calculated
    /// parameters), in table order: checked after every step without walking the table.
    computed_reals: Vec<usize>,
    /// The continuous states of Model Exchange as (state, derivative) indices into
    /// `vars`, in the order of the model's state vector (the derivatives' table order).
    states: Vec<(usize, usize)>,
}

impl<M> VariableTable<M> {
    /// Builds the table; fails on a duplicate value reference or name, or a settable
    /// flag that does not fit the causality.
    pub fn new(vars: Vec<Variable<M>>) -> Result<Self, String> {
        let mut by_vr: Vec<(u32, usize)> =
            vars.iter().enumerate().map(|(i, v)| (v.vr, i)).collect();
        by_vr.sort_unstable();
        for w in by_vr.windows(2) {
            if w[0].0 == w[1].0 {
                return Err(format!(
                    "value reference {} is used by '{}' and '{}'",
                    w[0].0, vars[w[0].1].name, vars[w[1].1].name
                ));
            }
        }
        let mut names: Vec<&str> = vars.iter().map(|v| v.name.as_str()).collect();
        names.sort_unstable();
        for w in names.windows(2) {
            if w[0] == w[1] {
                return Err(format!("variable name '{}' is used twice", w[0]));
            }
        }
        let computed_reals = vars
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                matches!(v.access, Access::Real(..))
                    && matches!(
                        v.causality,
                        Causality::Output | Causality::Local | Causality::CalculatedParameter
                    )
            })
            .map(|(i, _)| i)
            .collect();
        let index_of = |vr: u32| {
            by_vr
                .binary_search_by_key(&vr, |&(v, _)| v)
                .ok()
                .map(|i| by_vr[i].1)
        };
        let mut states: Vec<(usize, usize)> = Vec::new();
        for (d, v) in vars.iter().enumerate() {
            let Some(svr) = v.derivative_of else { continue };
            let Some(s) = index_of(svr) else {
                return Err(format!(
                    "'{}' is the derivative of value reference {svr}, which is not in the table",
                    v.name
                ));
            };
            let sv = &vars[s];
            let continuous_real = |x: &Variable<M>| {
                matches!(x.access, Access::Real(..))
                    && x.variability == Variability::Continuous
                    && matches!(x.causality, Causality::Local | Causality::Output)
            };
            if !continuous_real(v) || !continuous_real(sv) {
                return Err(format!(
                    "'{}' and its state '{}' must both be continuous Real locals or outputs",
                    v.name, sv.name
                ));
            }
            if sv.derivative_of.is_some() {
                return Err(format!(
                    "'{}' is a state and a derivative: second derivatives are states of their own",
                    sv.name
                ));
            }
            if states.iter().any(|&(s2, _)| s2 == s) {
                return Err(format!("state '{}' has two derivatives", sv.name));
            }
            states.push((s, d));
        }
        // parameters and inputs are set through their setters; a continuous state may have
        // one too (FmuModel::set_continuous_states uses it by default), nothing else
        for (i, v) in vars.iter().enumerate() {
            let needs_setter = matches!(v.causality, Causality::Parameter | Causality::Input);
            let is_state = states.iter().any(|&(s, _)| s == i);
            if needs_setter != v.access.is_settable() && !(is_state && v.access.is_settable()) {
                let c = v.causality.as_str();
                let article = if c.starts_with(['a', 'e', 'i', 'o', 'u']) {
                    "an"
                } else {
                    "a"
                };
                return Err(format!(
                    "'{}': {article} {c} must {}have a setter",
                    v.name,
                    if needs_setter { "" } else { "not " }
                ));
            }
        }
        Ok(VariableTable {
            vars,
            by_vr,
            computed_reals,
            states,
        })
    }

    /// The continuous states and their derivatives, in state-vector order.
    pub fn states(&self) -> impl Iterator<Item = (&Variable<M>, &Variable<M>)> + '_ {
        self.states
            .iter()
            .map(|&(s, d)| (&self.vars[s], &self.vars[d]))
    }

    /// The number of continuous states.
    pub fn state_count(&self) -> usize {
        self.states.len()
    }

    /// Position of variable `vr` in the state vector, if it is a state.
    pub fn state_index(&self, vr: u32) -> Option<usize> {
        self.states.iter().position(|&(s, _)| self.vars[s].vr == vr)
    }

    /// Position of variable `vr` in the state vector, if it is a state derivative.
    pub fn derivative_index(&self, vr: u32) -> Option<usize> {
        self.states.iter().position(|&(_, d)| self.vars[d].vr == vr)
    }

    pub fn get(&self, vr: u32) -> Option<&Variable<M>> {
        self.by_vr
            .binary_search_by_key(&vr, |&(v, _)| v)
            .ok()
            .map(|i| &self.vars[self.by_vr[i].1])
    }

    pub fn by_name(&self, name: &str) -> Option<&Variable<M>> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// Value reference of `name`; panics if absent (for tables' own constant lookups).
    pub fn vr(&self, name: &str) -> u32 {
        self.by_name(name)
            .map(|v| v.vr)
            .unwrap_or_else(|| panic!("no variable '{name}'"))
    }

    /// The Real outputs, locals and calculated parameters, in table order.
    pub fn computed_reals(&self) -> impl Iterator<Item = &Variable<M>> + '_ {
        self.computed_reals.iter().map(|&i| &self.vars[i])
    }

    pub fn iter(&self) -> std::slice::Iter<'_, Variable<M>> {
        self.vars.iter()
    }

    pub fn len(&self) -> usize {
        self.vars.len()
    }

    pub fn is_empty(&self) -> bool {
        self.vars.is_empty()
    }
}

/// A model's table shared by its live instances. The table is built when the first
/// instance needs it and dropped when the last one is freed, so nothing stays allocated
/// after every instance is gone (an FMU library unloaded and reloaded many times, as
/// fmpy does per run, leaks nothing). A model declares one as a `static`:
///
/// ```ignore
/// fn table_cache() -> &'static TableCache<Self> {
///     static C: TableCache<MyModel> = TableCache::new();
///     &C
/// }
/// ```
pub struct TableCache<M> {
    inner: Mutex<(usize, Option<Arc<VariableTable<M>>>)>,
}

impl<M> TableCache<M> {
    pub const fn new() -> Self {
        TableCache {
            inner: Mutex::new((0, None)),
        }
    }
}

impl<M> Default for TableCache<M> {
    fn default() -> Self {
        Self::new()
    }
}

/// A counted reference to a model's table; releases it on drop.
pub struct TableHandle<M: 'static> {
    table: Arc<VariableTable<M>>,
    cache: &'static TableCache<M>,
}

impl<M> TableHandle<M> {
    /// The table of `cache`, built with `build` if no instance holds it now.
    pub fn acquire(
        cache: &'static TableCache<M>,
        build: impl FnOnce() -> VariableTable<M>,
    ) -> Self {
        let mut g = cache.inner.lock().unwrap_or_else(|p| p.into_inner());
        let table = match &g.1 {
            Some(t) => t.clone(),
            None => {
                let t = Arc::new(build());
                g.1 = Some(t.clone());
                t
            }
        };
        g.0 += 1;
        TableHandle { table, cache }
    }
}

impl<M> TableHandle<M> {
    /// Another reference to the same table (for borrowing it while the owner mutates).
    pub fn shared(&self) -> Arc<VariableTable<M>> {
        self.table.clone()
    }
}

impl<M> std::ops::Deref for TableHandle<M> {
    type Target = VariableTable<M>;
    fn deref(&self) -> &VariableTable<M> {
        &self.table
    }
}

impl<M> Drop for TableHandle<M> {
    fn drop(&mut self) {
        let mut g = self.cache.inner.lock().unwrap_or_else(|p| p.into_inner());
        g.0 = g.0.saturating_sub(1);
        if g.0 == 0 {
            g.1 = None;
        }
    }
}
