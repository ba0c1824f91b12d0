//! The core's operations with FMI 3.0's arguments: arrays, clocks answered "none",
//! intermediate update and early return, Event and Step Mode.
use crate::error::GlueError;
use crate::instance::cs3::IntermediateUpdate;
use crate::model::FmuModel;
use crate::ops::fmi3::Fmi3Fn;
use crate::ops::Op;
use crate::variables::arrays::{layout, Layout, TIME_VR};

use crate::instance::cs3::Cs3;
use crate::instance::{check_names, Instance};
use crate::lifecycle::{Interface, Standard};
use crate::logging::LogSink;
use crate::model::Status;
use crate::variables::TableHandle;

impl<M: FmuModel> Instance<M> {
    /// An FMI 3.0 instance: `token` must be this build's instantiation token (the
    /// SHA-256 of its FMI 3.0 description); `event_mode_used`: a Co-Simulation host that
    /// handles events (initialisation ends in Event Mode). `Err` carries the message for
    /// the host.
    pub fn new3(
        name: &str,
        token: &str,
        interface: Interface,
        event_mode_used: bool,
        resource_location: Option<String>,
        logging_on: bool,
        sink: LogSink,
    ) -> Result<Self, String> {
        let table = TableHandle::acquire(M::table_cache(), M::build_table);
        let expected = super::token_with::<M>(&table);
        let func = match interface {
            Interface::CoSimulation => "fmi3InstantiateCoSimulation",
            Interface::ModelExchange => "fmi3InstantiateModelExchange",
        };
        if interface == Interface::ModelExchange && !M::MODEL_EXCHANGE {
            return Err(format!(
                "{func}: {} supports Co-Simulation only",
                M::info().model_identifier
            ));
        }
        if token != expected {
            return Err(format!(
                "{func}: instantiationToken {token} does not match this binary's {expected}; the modelDescription.xml is from another build"
            ));
        }
        check_names(func, name, resource_location.as_deref())?;
        let mut i = Self::build(
            (name, resource_location, logging_on, sink),
            table,
            expected,
            Standard::Fmi3,
            interface,
        );
        if interface == Interface::CoSimulation {
            i.cs3 = Some(Cs3::new(event_mode_used));
        }
        i.layout = Some(std::sync::Arc::new(layout(&i.table)));
        Ok(i)
    }

    /// Takes fmi3InstantiateCoSimulation's early-return and intermediate-update arguments:
    /// each of `required` (FMI 3.0 references) must be a variable with
    /// `intermediateUpdate="true"`; `Err` names the first that is not. A callback from a host
    /// is kept only when the model provides intermediate updates.
    pub(crate) fn take_cs_arguments(
        &mut self,
        early_return_allowed: bool,
        hook: Option<IntermediateUpdate>,
        required: &[u32],
    ) -> Result<(), String> {
        let lay = self.layout3();
        let mut scalars = Vec::new();
        for &vr in required {
            let Some(els) = lay.elements(vr) else {
                return Err(format!(
                    "fmi3InstantiateCoSimulation: requiredIntermediateVariables names {vr}, which is not a variable of this FMU"
                ));
            };
            for &e in els {
                match self.table.get(e) {
                    Some(v) if M::is_intermediate(v) => scalars.push(e),
                    Some(v) => {
                        return Err(format!(
                            "fmi3InstantiateCoSimulation: requiredIntermediateVariables names '{}', which has no intermediateUpdate=\"true\" (the host may get or set only continuous Real inputs and outputs in Intermediate Update Mode{})",
                            v.name,
                            if M::PROVIDES_INTERMEDIATE_UPDATE { "" } else { ", and this FMU provides no intermediate update" }
                        ))
                    }
                    None => unreachable!("the layout's elements are the table's"),
                }
            }
        }
        let Some(cs) = self.cs3.as_mut() else {
            return Err("fmi3InstantiateCoSimulation: not a Co-Simulation instance".into());
        };
        cs.early_return_allowed = early_return_allowed;
        cs.hook = hook.filter(|_| M::PROVIDES_INTERMEDIATE_UPDATE);
        cs.intermediate_vrs = scalars;
        Ok(())
    }

    fn layout3(&self) -> std::sync::Arc<Layout> {
        self.layout
            .clone()
            .unwrap_or_else(|| std::sync::Arc::new(layout(&self.table)))
    }

    /// The table's scalars behind FMI 3.0 value references `vrs` (the time variable as
    /// `None` where `with_time`), checked against the host's `n_values`.
    fn expand3(
        &mut self,
        f: Op,
        vrs: &[u32],
        n_values: usize,
        with_time: bool,
    ) -> Result<Vec<Option<u32>>, Status> {
        self.allowed(f)?;
        let lay = self.layout3();
        let mut out = Vec::with_capacity(n_values);
        for &vr in vrs {
            if vr == TIME_VR && with_time {
                out.push(None);
                continue;
            }
            match lay.elements(vr) {
                Some(e) => out.extend(e.iter().map(|x| Some(*x))),
                None if vr == TIME_VR => {
                    return Err(self.report(GlueError::invalid(
                        f,
                        "'time' is the independent variable and cannot be set",
                    )))
                }
                None => {
                    return Err(self.report(GlueError::invalid(
                        f,
                        format!("unknown value reference {vr}"),
                    )))
                }
            }
        }
        if out.len() != n_values {
            return Err(self.report(GlueError::invalid(
                f,
                format!(
                    "nValues = {n_values}, but the {} value references hold {} values",
                    vrs.len(),
                    out.len()
                ),
            )));
        }
        Ok(out)
    }

    /// The table's scalars behind FMI 3.0 value references `vrs` (no `time`), checked
    /// against the host's `n_values`.
    fn scalars3(&mut self, f: Op, vrs: &[u32], n_values: usize) -> Result<Vec<u32>, Status> {
        Ok(self
            .expand3(f, vrs, n_values, false)?
            .into_iter()
            .flatten()
            .collect())
    }

    /// fmi3GetFloat64 (arrays expanded, `time` answered from the clock).
    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        let scalars = match self.expand3(Op::GetReal, vrs, out.len(), true) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let known: Vec<u32> = scalars.iter().flatten().copied().collect();
        let mut tmp = vec![0.0; known.len()];
        if !known.is_empty() {
            let s = self.get_real(&known, &mut tmp);
            if s != Status::Ok {
                return s;
            }
        }
        let mut it = tmp.into_iter();
        for (o, sc) in out.iter_mut().zip(&scalars) {
            *o = match sc {
                Some(_) => it.next().unwrap_or(f64::NAN),
                None => self.clock.time,
            };
        }
        Status::Ok
    }

    /// fmi3GetOutputDerivatives: one order per reference, a value per element (arrays
    /// expanded), from [`Instance::output_derivatives`].
    pub fn output_derivatives3(&mut self, vrs: &[u32], orders: &[i32], out: &mut [f64]) -> Status {
        let scalars = match self.expand3(Op::GetRealOutputDerivatives, vrs, out.len(), false) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let lay = self.layout3();
        let per_element: Vec<i32> = vrs
            .iter()
            .zip(orders)
            .flat_map(|(vr, o)| std::iter::repeat_n(*o, lay.elements(*vr).map_or(0, |e| e.len())))
            .collect();
        let scalars: Vec<u32> = scalars.into_iter().flatten().collect();
        self.output_derivatives(&scalars, &per_element, out)
    }

    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        match self.scalars3(Op::SetReal, vrs, values.len()) {
            Ok(scalars) => self.set_real(&scalars, values),
            Err(s) => s,
        }
    }

    pub fn get_int32(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        match self.scalars3(Op::GetInteger, vrs, out.len()) {
            Ok(scalars) => self.get_integer(&scalars, out),
            Err(s) => s,
        }
    }

    pub fn set_int32(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        match self.scalars3(Op::SetInteger, vrs, values.len()) {
            Ok(scalars) => self.set_integer(&scalars, values),
            Err(s) => s,
        }
    }

    pub fn get_boolean3(&mut self, vrs: &[u32], out: &mut [bool]) -> Status {
        match self.scalars3(Op::GetBoolean, vrs, out.len()) {
            Ok(scalars) => self.get_boolean(&scalars, out),
            Err(s) => s,
        }
    }

    pub fn set_boolean3(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        match self.scalars3(Op::SetBoolean, vrs, values.len()) {
            Ok(scalars) => self.set_boolean(&scalars, values),
            Err(s) => s,
        }
    }

    pub fn get_string3(&mut self, vrs: &[u32], out: &mut [String]) -> Status {
        match self.scalars3(Op::GetString, vrs, out.len()) {
            Ok(scalars) => self.get_string(&scalars, out),
            Err(s) => s,
        }
    }

    pub fn set_string3(&mut self, vrs: &[u32], values: &[&str]) -> Status {
        match self.scalars3(Op::SetString, vrs, values.len()) {
            Ok(scalars) => self.set_string(&scalars, values),
            Err(s) => s,
        }
    }

    /// A getter or setter of a type this FMU has no variables of: fine for no references,
    /// otherwise each reference is unknown for that type.
    pub fn no_variables_of(&mut self, f: Fmi3Fn, type_name: &str, vrs: &[u32]) -> Status {
        if let Err(s) = self.allowed3(f) {
            return s;
        }
        match vrs.first() {
            None => Status::Ok,
            Some(vr) => self.fail(
                Status::Error,
                &format!(
                    "fmi3{}{type_name}: value reference {vr} is not a {type_name} variable (this model has none)",
                    if f == Fmi3Fn::GetOther { "Get" } else { "Set" }
                ),
            ),
        }
    }

    /// fmi3GetDirectionalDerivative: arrays expanded; one seed per known scalar, one
    /// sensitivity per unknown scalar.
    pub fn directional3(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        let u = match self.scalars3(Op::GetDirectionalDerivative, unknowns, out.len()) {
            Ok(u) => u,
            Err(s) => return s,
        };
        let k = match self.scalars3(Op::GetDirectionalDerivative, knowns, seed.len()) {
            Ok(k) => k,
            Err(s) => return s,
        };
        self.directional_derivative(&u, &k, seed, out)
    }

    /// fmi3GetAdjointDerivative: sensitivity_k = Σ_u seed_u·∂u/∂k, column by column of the
    /// directional derivatives.
    pub fn adjoint3(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        if let Err(s) = self.allowed3(Fmi3Fn::GetAdjointDerivative) {
            return s;
        }
        let u = match self.scalars3(Op::GetDirectionalDerivative, unknowns, seed.len()) {
            Ok(u) => u,
            Err(s) => return s,
        };
        let k = match self.scalars3(Op::GetDirectionalDerivative, knowns, out.len()) {
            Ok(k) => k,
            Err(s) => return s,
        };
        let mut result = vec![0.0; k.len()];
        let mut column = vec![0.0; u.len()];
        for (r, &kv) in result.iter_mut().zip(&k) {
            let s = self.directional_derivative(&u, &[kv], &[1.0], &mut column);
            if s != Status::Ok {
                return s;
            }
            *r = column.iter().zip(seed).map(|(c, w)| c * w).sum();
        }
        out.copy_from_slice(&result);
        Status::Ok
    }
}
