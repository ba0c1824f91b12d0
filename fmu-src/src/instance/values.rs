//! Getting and setting values: every reference and value checked before anything changes.
use super::*;

impl<M: FmuModel> Instance<M> {
    /// Reads `vrs` of type `ty` with `read`, after the state check and lazy initialisation.
    pub(super) fn get_with<T>(
        &mut self,
        func: Op,
        ty: BaseType,
        vrs: &[u32],
        out: &mut [T],
        read: impl Fn(&Access<M>, &M) -> T,
    ) -> Res {
        if let Err(s) = self.allowed(func) {
            return s;
        }
        let table = self.table.shared();
        let mut vars = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            match lookup(&table, func, vr, ty) {
                Ok(v) => {
                    if let Err(m) = self.intermediate_ok(v, false) {
                        return self.report(GlueError::invalid(func, m));
                    }
                    vars.push(v)
                }
                Err(e) => return self.report(e),
            }
        }
        // the references are checked before anything is initialised or evaluated
        if let Err(s) = self.me_fresh(func) {
            return s;
        }
        for (o, v) in out.iter_mut().zip(vars) {
            *o = read(&v.access, &self.model);
        }
        Status::Ok
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Res {
        self.get_with(Op::GetReal, BaseType::Real, vrs, out, |a, m| match a {
            Access::Real(g, _) => g(m),
            _ => f64::NAN,
        })
    }
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Res {
        self.get_with(
            Op::GetInteger,
            BaseType::Integer,
            vrs,
            out,
            |a, m| match a {
                Access::Integer(g, _) => g(m),
                _ => 0,
            },
        )
    }
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Res {
        self.get_with(
            Op::GetBoolean,
            BaseType::Boolean,
            vrs,
            out,
            |a, m| match a {
                Access::Boolean(g, _) => g(m),
                _ => false,
            },
        )
    }
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [String]) -> Res {
        self.get_with(Op::GetString, BaseType::String, vrs, out, |a, m| match a {
            Access::String(g, _) => g(m),
            _ => String::new(),
        })
    }

    /// In Intermediate Update Mode, whether the host may read (`set` false) or set `v`: one
    /// of the variables it registered, and the callback allows the access. Always in any other
    /// state.
    pub(super) fn intermediate_ok(&self, v: &Variable<M>, set: bool) -> Result<(), String> {
        if self.state != FmiState::StepInProgress {
            return Ok(());
        }
        let (get_allowed, set_requested) = self
            .cs3
            .as_ref()
            .map_or((false, false), |c| c.intermediate_access);
        if !self.intermediate_vrs().contains(&v.vr) {
            return Err(format!(
                "'{}' is not one of the requiredIntermediateVariables given at instantiation, so it cannot be {} in Intermediate Update Mode",
                v.name,
                if set { "set" } else { "read" }
            ));
        }
        if set && v.causality != Causality::Input {
            return Err(format!(
                "'{}' is {}: only inputs are set in Intermediate Update Mode",
                v.name,
                article(v.causality.as_str())
            ));
        }
        match (set, get_allowed, set_requested) {
            (false, false, _) => Err(format!(
                "this intermediate update has intermediateVariableGetAllowed = false: '{}' cannot be read",
                v.name
            )),
            (true, _, false) => Err(format!(
                "this intermediate update has intermediateVariableSetRequested = false: '{}' cannot be set",
                v.name
            )),
            _ => Ok(()),
        }
    }

    /// Whether `v` may be set in the current state; `Err` carries the reason.
    pub(super) fn settable(&self, v: &Variable<M>) -> Result<(), String> {
        self.intermediate_ok(v, true)?;
        match v.causality {
            Causality::Input
                if self.state == FmiState::ContinuousTimeMode
                    && v.variability != Variability::Continuous =>
            {
                return Err(format!(
                    "'{}' is a discrete input: in Model Exchange it can change in event mode only",
                    v.name
                ))
            }
            Causality::Input => return Ok(()),
            Causality::Parameter => {}
            c => {
                return Err(format!(
                    "'{}' is {} and cannot be set",
                    v.name,
                    article(c.as_str())
                ))
            }
        }
        match (self.state, v.variability) {
            (FmiState::Instantiated | FmiState::InitializationMode, _) => Ok(()),
            (FmiState::StepComplete | FmiState::EventMode, Variability::Tunable) => Ok(()),
            (FmiState::StepComplete | FmiState::EventMode, Variability::Fixed) => Err(format!(
                "'{}' is a fixed parameter and cannot change after initialization",
                v.name
            )),
            (FmiState::ContinuousTimeMode, _) => Err(format!(
                "'{}' is a parameter: in Model Exchange it can change in event mode only",
                v.name
            )),
            _ => Err(format!(
                "'{}' cannot be set in state {:?}",
                v.name, self.state
            )),
        }
    }

    /// Validates every pair first, then applies them: a refused call changes nothing.
    /// A parameter changed after initialisation is written on a copy of the model, whose
    /// own consistency check ([`FmuModel::parameters_changed`]) must accept it before the
    /// copy replaces the instance's model.
    pub(super) fn set_with<T: Copy>(
        &mut self,
        func: Op,
        ty: BaseType,
        vrs: &[u32],
        values: &[T],
        check: impl Fn(&Variable<M>, T) -> Result<(), String>,
        write: impl Fn(&Access<M>, &mut M, T),
    ) -> Res {
        if let Err(s) = self.allowed(func) {
            return s;
        }
        let table = self.table.shared();
        let mut vars = Vec::with_capacity(vrs.len());
        for (&vr, &val) in vrs.iter().zip(values) {
            let v = match lookup(&table, func, vr, ty) {
                Ok(v) => v,
                Err(e) => return self.report(e),
            };
            if let Err(m) = self.settable(v).and_then(|_| check(v, val)) {
                return self.report(GlueError::invalid(func, m));
            }
            vars.push(v);
        }
        let parameters = vars.iter().any(|v| v.causality == Causality::Parameter);
        self.me_dirty = true;
        match self.state {
            FmiState::StepComplete | FmiState::EventMode if parameters => {
                let mut copy = self.model.clone();
                for (v, &val) in vars.iter().zip(values) {
                    write(&v.access, &mut copy, val);
                }
                let mut log = self.new_log();
                let r = copy.parameters_changed(&mut log);
                self.flush(log);
                if let Err(e) = r {
                    let st = e.status();
                    if st == Status::Fatal {
                        self.state = FmiState::Fatal;
                    }
                    let what = if st == Status::Fatal {
                        "the instance cannot go on"
                    } else {
                        "the call is refused and nothing changed"
                    };
                    let name = Func::from(func).name(self.standard);
                    return self.fail(st, &format!("{name}: {e}; {what}"));
                }
                self.model = copy;
            }
            state => {
                for (v, &val) in vars.iter().zip(values) {
                    write(&v.access, &mut self.model, val);
                }
                if matches!(state, FmiState::InitializationMode | FmiState::Instantiated) {
                    self.init_dirty = true;
                }
            }
        }
        Status::Ok
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Res {
        self.set_with(
            Op::SetReal,
            BaseType::Real,
            vrs,
            values,
            check_real,
            |a, m, x| {
                if let Access::Real(_, Some(s)) = a {
                    s(m, x)
                }
            },
        )
    }
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Res {
        self.set_with(
            Op::SetInteger,
            BaseType::Integer,
            vrs,
            values,
            check_integer,
            |a, m, x| {
                if let Access::Integer(_, Some(s)) = a {
                    s(m, x)
                }
            },
        )
    }
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Res {
        self.set_with(
            Op::SetBoolean,
            BaseType::Boolean,
            vrs,
            values,
            |_, _| Ok(()),
            |a, m, x| {
                if let Access::Boolean(_, Some(s)) = a {
                    s(m, x)
                }
            },
        )
    }
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Res {
        self.set_with(
            Op::SetString,
            BaseType::String,
            vrs,
            values,
            |v, x| check_string(v, x),
            |a, m, x| {
                if let Access::String(_, Some(s)) = a {
                    s(m, x.to_string())
                }
            },
        )
    }
}

/// What fmi2SetReal accepts for `v`: finite and inside the declared [min, max].
pub(super) fn check_real<M>(v: &Variable<M>, x: f64) -> Result<(), String> {
    if !x.is_finite() {
        return Err(format!("'{}' = {x} is not finite", v.name));
    }
    if v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
        return Err(format!(
            "'{}' = {x} is outside [{}, {}]",
            v.name,
            v.min.unwrap_or(f64::NEG_INFINITY),
            v.max.unwrap_or(f64::INFINITY)
        ));
    }
    Ok(())
}

/// What fmi2SetInteger accepts for `v`: inside the declared [min, max].
pub(super) fn check_integer<M>(v: &Variable<M>, x: i32) -> Result<(), String> {
    let xf = x as f64;
    if v.min.is_some_and(|lo| xf < lo) || v.max.is_some_and(|hi| xf > hi) {
        return Err(format!(
            "'{}' = {x} is outside [{}, {}]",
            v.name,
            v.min.unwrap_or(i32::MIN as f64),
            v.max.unwrap_or(i32::MAX as f64)
        ));
    }
    Ok(())
}

/// What fmi2SetString accepts for `v`: at most [`MAX_STRING_BYTES`].
pub(super) fn check_string<M>(v: &Variable<M>, x: &str) -> Result<(), String> {
    if x.len() > MAX_STRING_BYTES {
        return Err(format!(
            "'{}': a String of {} bytes is longer than the {MAX_STRING_BYTES} bytes accepted",
            v.name,
            x.len()
        ));
    }
    Ok(())
}

pub(super) fn article(causality: &str) -> String {
    match causality.as_bytes().first() {
        Some(b'a' | b'e' | b'i' | b'o' | b'u' | b'I') => format!("an {causality}"),
        _ => format!("a {causality}"),
    }
}

/// The variable `vr` of type `ty`, or why not.
pub(super) fn lookup<M>(
    table: &VariableTable<M>,
    func: Op,
    vr: u32,
    ty: BaseType,
) -> Result<&Variable<M>, GlueError> {
    match table.get(vr) {
        None => Err(GlueError::invalid(
            func,
            format!("unknown value reference {vr}"),
        )),
        Some(v) if v.base_type() != ty => Err(GlueError::invalid(
            func,
            format!(
                "value reference {vr} ('{}') is {}, not {}",
                v.name,
                article(v.base_type().name()),
                article(ty.name())
            ),
        )),
        Some(v) => Ok(v),
    }
}
