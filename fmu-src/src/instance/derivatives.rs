//! Directional derivatives: the model's partials, completed by differences of the model.
use super::values::lookup;
use super::*;

impl<M: FmuModel> Instance<M> {
    /// fmi2GetDirectionalDerivative: dv_unknown = (∂unknowns/∂knowns)·dv_known at the
    /// current state, over the declared dependencies (other pairs are structural zeros).
    /// Co-Simulation: outputs by the inputs and parameters they feed through, from the
    /// model's partials ([`FmuModel::directional_derivative`]). Model Exchange: state
    /// derivatives by states from [`FmuModel::state_jacobian`], outputs by inputs from the
    /// model's partials where it has them, and every other pair (outputs by states,
    /// derivatives by inputs) by central differences of the model itself, evaluated on a
    /// copy so that the instance is untouched.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        out: &mut [f64],
    ) -> Res {
        const F: Op = Op::GetDirectionalDerivative;
        if let Err(s) = self.allowed(Op::GetDirectionalDerivative) {
            return s;
        }
        if let Err(s) = self.me_fresh(F) {
            return s;
        }
        if let Some(bad) = dv_known.iter().find(|x| !x.is_finite()) {
            return self.report(GlueError::invalid(
                F,
                format!("seed value {bad} is not finite"),
            ));
        }
        let me = self.interface == Interface::ModelExchange;
        let table = self.table.shared();
        let n = table.state_count();
        // knowns: inputs and parameters (None), and in Model Exchange the states (Some)
        let mut known_state = Vec::with_capacity(knowns.len());
        for &k in knowns {
            match lookup(&table, F, k, BaseType::Real) {
                Err(e) => return self.report(e),
                Ok(_) if me && table.state_index(k).is_some() => {
                    known_state.push(table.state_index(k))
                }
                Ok(v) if !matches!(v.causality, Causality::Input | Causality::Parameter) => {
                    let what = if me {
                        "an input, parameter or continuous state"
                    } else {
                        "an input or parameter"
                    };
                    return self.report(GlueError::invalid(
                        F,
                        format!("known '{}' is not {what}", v.name),
                    ));
                }
                Ok(_) => known_state.push(None),
            }
        }
        // unknowns: outputs (None), and in Model Exchange the state derivatives (Some)
        let mut unknown_vars = Vec::with_capacity(unknowns.len());
        let mut unknown_der = Vec::with_capacity(unknowns.len());
        for &u in unknowns {
            let v = match lookup(&table, F, u, BaseType::Real) {
                Err(e) => return self.report(e),
                Ok(v) => v,
            };
            let der = if me { table.derivative_index(u) } else { None };
            if der.is_none() && v.causality != Causality::Output {
                let what = if me {
                    "an output or state derivative"
                } else {
                    "an output"
                };
                return self.report(GlueError::invalid(
                    F,
                    format!("unknown '{}' is not {what}", v.name),
                ));
            }
            unknown_vars.push(v);
            unknown_der.push(der);
        }
        let wants_jacobian = me
            && known_state.iter().any(Option::is_some)
            && unknown_der.iter().any(Option::is_some);
        let jacobian = if wants_jacobian && M::PROVIDES_STATE_JACOBIAN {
            match self.model.state_jacobian() {
                Some(j) if j.len() == n * n => Some(j),
                _ => {
                    return self.report(GlueError::invalid(
                        F,
                        "the model's ∂der(x)/∂x is not available",
                    ))
                }
            }
        } else {
            None
        };
        // central-difference columns, one per known, made when first needed
        let mut columns: Vec<Option<Vec<f64>>> = vec![None; knowns.len()];
        let mut result = vec![0.0; unknowns.len()];
        for (ui, v) in unknown_vars.iter().enumerate() {
            for (ki, &k) in knowns.iter().enumerate() {
                let dk = dv_known[ki];
                let declared = match (&v.output_deps, &v.state_deps, unknown_der[ui]) {
                    // a derivative: its Model Exchange dependencies (none declared: all)
                    (_, None, Some(_)) => true,
                    (_, Some(Deps::All), _) => true,
                    (_, Some(Deps::Only(d)), Some(_)) => d.contains(&k),
                    // an output: what it feeds through, and in Model Exchange its states
                    (Deps::All, _, None) => me,
                    (Deps::Only(a), extra, None) => {
                        a.contains(&k)
                            || (me
                                && match extra {
                                    Some(Deps::Only(b)) => b.contains(&k),
                                    Some(Deps::All) => true,
                                    None => n > 0,
                                })
                    }
                };
                if !declared {
                    continue; // structural zero
                }
                let analytic = match (unknown_der[ui], known_state[ki], &jacobian) {
                    (Some(i), Some(j), Some(jac)) => Some(jac[i * n + j]),
                    (None, None, _) => self.model.directional_derivative(unknowns[ui], k),
                    _ => None,
                };
                let d = match analytic {
                    Some(d) => d,
                    None if me => {
                        if columns[ki].is_none() {
                            match self.difference_column(
                                known_state[ki],
                                k,
                                &unknown_vars,
                                &unknown_der,
                            ) {
                                Ok(c) => columns[ki] = Some(c),
                                Err(e) => {
                                    return self.report(GlueError::invalid(
                                        F,
                                        format!("∂/∂(vr {k}) by differences: {e}"),
                                    ))
                                }
                            }
                        }
                        columns[ki].as_ref().map_or(0.0, |c| c[ui])
                    }
                    None => {
                        return self.report(GlueError::invalid(
                            F,
                            format!("∂{}/∂(vr {k}) is not available", v.name),
                        ));
                    }
                };
                result[ui] += d * dk;
            }
        }
        out.copy_from_slice(&result);
        Status::Ok
    }

    /// Model Exchange: ∂unknowns/∂known by central differences of the model, each side
    /// evaluated on a copy at the instance's time (the instance itself is not touched).
    pub(super) fn difference_column(
        &self,
        state: Option<usize>,
        known: u32,
        unknowns: &[&Variable<M>],
        der: &[Option<usize>],
    ) -> Result<Vec<f64>, String> {
        let n = self.table.state_count();
        let table = self.table.shared();
        let (x0, scale) = match state {
            Some(j) => {
                let mut x = vec![0.0; n];
                self.model.continuous_states(&mut x);
                let mut nom = vec![1.0; n];
                self.model.nominals_of_continuous_states(&mut nom);
                (x[j], nom[j])
            }
            None => match table.get(known).map(|v| &v.access) {
                Some(Access::Real(g, Some(_))) => (g(&self.model), 1.0),
                _ => return Err("the known cannot be set".into()),
            },
        };
        let h = 1e-6 * x0.abs().max(scale);
        let side = |delta: f64| -> Result<Vec<f64>, String> {
            let mut m = self.model.clone();
            match state {
                Some(j) => {
                    let mut x = vec![0.0; n];
                    m.continuous_states(&mut x);
                    x[j] += delta;
                    m.set_continuous_states(&x);
                }
                None => {
                    if let Some(Access::Real(_, Some(set))) = table.get(known).map(|v| &v.access) {
                        set(&mut m, x0 + delta);
                    }
                }
            }
            m.evaluate(self.clock.time, &mut Log::default())
                .map_err(|e| e.to_string())?;
            let mut dx = vec![0.0; n];
            m.derivatives(&mut dx);
            Ok(unknowns
                .iter()
                .zip(der)
                .map(|(v, d)| match (d, &v.access) {
                    (Some(i), _) => dx[*i],
                    (None, Access::Real(g, _)) => g(&m),
                    _ => f64::NAN,
                })
                .collect())
        };
        let (up, down) = (side(h)?, side(-h)?);
        let col: Vec<f64> = up
            .iter()
            .zip(&down)
            .map(|(a, b)| (a - b) / (2.0 * h))
            .collect();
        match col.iter().position(|c| !c.is_finite()) {
            Some(i) => Err(format!("'{}' is not finite nearby", unknowns[i].name)),
            None => Ok(col),
        }
    }
}
