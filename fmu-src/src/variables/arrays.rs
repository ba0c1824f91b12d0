//! How the model's table appears in FMI 3.0: scalars, and arrays for the families
//! `name[1]…name[n]`, each with its FMI 3.0 value reference.
use super::{Variable, VariableTable};
use std::collections::BTreeMap;

pub const TIME_VR: u32 = 0xFFFF_FF00;
/// Array variables get `ARRAY_VR_BASE` + the value reference of their first element.
pub const ARRAY_VR_BASE: u32 = 0x4000_0000;

/// One FMI 3.0 variable: a scalar of the table, or an array of its scalars.
#[derive(Debug, Clone, PartialEq)]
pub struct Var3 {
    pub vr: u32,
    pub name: String,
    /// The table's value references behind it (one for a scalar).
    pub elements: Vec<u32>,
    pub array: bool,
}

/// The FMI 3.0 view of a table: its variables and, per FMI 3.0 value reference, the
/// scalars it stands for.
#[derive(Debug, Clone, Default)]
pub struct Layout {
    pub vars: Vec<Var3>,
    by_vr: BTreeMap<u32, usize>,
    /// Table value reference → the FMI 3.0 variable it belongs to.
    owner: BTreeMap<u32, u32>,
}

impl Layout {
    /// The scalars behind FMI 3.0 value reference `vr` (the time variable: none).
    pub fn elements(&self, vr: u32) -> Option<&[u32]> {
        self.by_vr
            .get(&vr)
            .map(|&i| self.vars[i].elements.as_slice())
    }
    /// The FMI 3.0 variable a table scalar appears in.
    pub fn owner(&self, scalar: u32) -> Option<u32> {
        self.owner.get(&scalar).copied()
    }
}

/// `name[k]` → (`name`, k).
fn element_of(name: &str) -> Option<(&str, usize)> {
    let open = name.rfind('[')?;
    let inner = name.strip_suffix(']')?.get(open + 1..)?;
    let k: usize = inner.parse().ok()?;
    let base = &name[..open];
    (!base.is_empty() && !base.contains('[') && !base.contains('(')).then_some((base, k))
}

/// Whether two scalars can be elements of one array: same type, causality, variability,
/// initial, unit, display unit, quantity, range and nominal, and neither in the state vector.
fn same_kind<M>(a: &Variable<M>, b: &Variable<M>) -> bool {
    a.base_type() == b.base_type()
        && a.causality == b.causality
        && a.variability == b.variability
        && a.initial == b.initial
        && a.unit == b.unit
        && a.display_unit == b.display_unit
        && a.quantity == b.quantity
        && a.min == b.min
        && a.max == b.max
        && a.nominal == b.nominal
        && a.description == b.description
}

/// The FMI 3.0 layout of `table`: runs of `name[1]…name[n]` (n ≥ 2, consecutive in the
/// table, of one kind, none a state or derivative) become the array `name`; everything else
/// stays a scalar of the same name and value reference.
pub fn layout<M>(table: &VariableTable<M>) -> Layout {
    let vars: Vec<&Variable<M>> = table.iter().collect();
    let in_state_vector = |v: &Variable<M>| {
        table.state_index(v.vr).is_some() || table.derivative_index(v.vr).is_some()
    };
    let mut out = Layout::default();
    let mut i = 0;
    while i < vars.len() {
        let v = vars[i];
        let mut run = 1;
        if let (Some((base, 1)), false) = (element_of(&v.name), in_state_vector(v)) {
            while i + run < vars.len() {
                let w = vars[i + run];
                match element_of(&w.name) {
                    Some((b, k))
                        if b == base && k == run + 1 && same_kind(v, w) && !in_state_vector(w) =>
                    {
                        run += 1
                    }
                    _ => break,
                }
            }
            if run >= 2 {
                let base = base.to_string();
                let elements: Vec<u32> = vars[i..i + run].iter().map(|w| w.vr).collect();
                let vr = ARRAY_VR_BASE + v.vr;
                for e in &elements {
                    out.owner.insert(*e, vr);
                }
                out.by_vr.insert(vr, out.vars.len());
                out.vars.push(Var3 {
                    vr,
                    name: base,
                    elements,
                    array: true,
                });
                i += run;
                continue;
            }
        }
        out.owner.insert(v.vr, v.vr);
        out.by_vr.insert(v.vr, out.vars.len());
        out.vars.push(Var3 {
            vr: v.vr,
            name: v.name.clone(),
            elements: vec![v.vr],
            array: false,
        });
        i += 1;
    }
    out
}
