//! The transient scenarios the accuracy of the FMU is judged on, written as a host
//! would drive the FMU: start values by variable name, then input changes at given
//! times (each applied before the doStep that starts there). The reference solutions
//! in `tests/reference/` and the accuracy tests and benches all use these definitions.
use crate::LeachateRobot;
use fmu_src::FmuModel;

/// A start value or an input change.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    pub name: &'static str,
    pub description: &'static str,
    pub duration: f64,
    pub start: Vec<(&'static str, Value)>,
    /// (time, input, value), sorted by time.
    pub events: Vec<(f64, &'static str, f64)>,
}

const DEG: f64 = std::f64::consts::PI / 180.0;

/// Every scenario, in the order of the accuracy table.
pub fn all() -> Vec<Scenario> {
    use Value::*;
    let mut v = vec![
        Scenario {
            name: "paper_line",
            description: "the paper's line B→C, hydraulics, compensation 2",
            duration: 40.0,
            start: vec![],
            events: vec![],
        },
        Scenario {
            name: "paper_line_ideal",
            description: "the paper's line with ideal actuators (hydraulics off), compensation 2",
            duration: 40.0,
            start: vec![("hydraulics", Boolean(false))],
            events: vec![],
        },
        Scenario {
            name: "force_step",
            description: "200 N step on F_tool.x at t = 10 s",
            duration: 20.0,
            start: vec![],
            events: vec![(10.0, "F_tool.x", 200.0)],
        },
        Scenario {
            name: "force_pulse",
            description: "0.5 s pulse of 200 N on F_tool.x at t = 10 s",
            duration: 15.0,
            start: vec![],
            events: vec![(10.0, "F_tool.x", 200.0), (10.5, "F_tool.x", 0.0)],
        },
        Scenario {
            name: "supply_drop",
            description: "p_supply step 21 → 5 MPa at t = 10 s",
            duration: 15.0,
            start: vec![],
            events: vec![(10.0, "p_supply", 5e6)],
        },
        Scenario {
            name: "ripple",
            description: "Scenario A: 1 °/s ripple at 2 Hz on J1",
            duration: 20.0,
            start: vec![
                ("traj.ripple_amplitude", Real(DEG)),
                ("traj.ripple_frequency", Real(2.0)),
            ],
            events: vec![],
        },
        Scenario {
            name: "kv50_j3",
            description:
                "servo[3].K_v = 50 1/s: J3's loop is unstable and settles in a limit cycle",
            duration: 20.0,
            start: vec![("servo[3].K_v", Real(50.0))],
            events: vec![],
        },
        Scenario {
            name: "kv30_j1",
            description: "servo[1].K_v = 30 1/s: J1's loop is unstable",
            duration: 20.0,
            start: vec![("servo[1].K_v", Real(30.0))],
            events: vec![],
        },
        Scenario {
            name: "temperature_step",
            description: "temperature step 293 → 333 K at t = 10 s",
            duration: 15.0,
            start: vec![],
            events: vec![(10.0, "temperature", 333.15)],
        },
    ];
    v.push(random_inputs(7));
    v
}

pub fn by_name(name: &str) -> Option<Scenario> {
    all().into_iter().find(|s| s.name == name)
}

/// Joint-target mode with every input stepping every 0.5 s for 6 s (seeded): targets
/// within ±3° of B's configuration, F_tool within ±150 N per axis, p_supply in
/// 12…21 MPa, temperature in 283…313 K.
pub fn random_inputs(seed: u64) -> Scenario {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut rnd = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let m = LeachateRobot::new();
    let q0 = m.inputs.q_target;
    let mut events = vec![];
    for k in 1..12 {
        let t = 0.5 * k as f64;
        for (i, name) in [
            "q_target[1]",
            "q_target[2]",
            "q_target[3]",
            "q_target[4]",
            "q_target[5]",
        ]
        .iter()
        .enumerate()
        {
            events.push((t, *name, q0[i] + (rnd() - 0.5) * 6.0 * DEG));
        }
        for name in ["F_tool.x", "F_tool.y", "F_tool.z"] {
            events.push((t, name, (rnd() - 0.5) * 300.0));
        }
        events.push((t, "p_supply", 12e6 + 9e6 * rnd()));
        events.push((t, "temperature", 283.15 + 30.0 * rnd()));
    }
    Scenario {
        name: "random_inputs",
        description: "joint targets, tool force, supply pressure and temperature stepping every 0.5 s (seed 7)",
        duration: 6.0,
        start: vec![("trajectory", Value::Integer(0))],
        events,
    }
}

impl Scenario {
    /// Applies a value by variable name to the model (through its variable table, as
    /// an fmi2Set* would).
    pub fn set(m: &mut LeachateRobot, name: &str, v: Value) -> Result<(), String> {
        let table = LeachateRobot::build_table();
        let var = table
            .by_name(name)
            .ok_or_else(|| format!("no variable {name}"))?;
        use fmu_src::Access;
        match (&var.access, v) {
            (Access::Real(_, Some(f)), Value::Real(x)) => f(m, x),
            (Access::Integer(_, Some(f)), Value::Integer(x)) => f(m, x),
            (Access::Boolean(_, Some(f)), Value::Boolean(x)) => f(m, x),
            _ => return Err(format!("{name} cannot be set to {v:?}")),
        }
        Ok(())
    }

    /// A model with this scenario's start values.
    pub fn model(&self) -> Result<LeachateRobot, String> {
        let mut m = LeachateRobot::new();
        for (n, v) in &self.start {
            Self::set(&mut m, n, *v)?;
        }
        Ok(m)
    }
}

impl Scenario {
    /// Applies the input changes due at the communication point `t` of a run stepped at
    /// `comm` (those at or before t + comm/2 from index `*next` on); returns whether any
    /// was applied.
    pub fn apply_due(
        &self,
        m: &mut LeachateRobot,
        t: f64,
        comm: f64,
        next: &mut usize,
    ) -> Result<bool, String> {
        let mut any = false;
        while *next < self.events.len() && self.events[*next].0 <= t + 0.5 * comm {
            let (_, name, x) = self.events[*next];
            Self::set(m, name, Value::Real(x))?;
            *next += 1;
            any = true;
        }
        Ok(any)
    }

    /// Runs the scenario natively (the FMU's own stepping, without the C ABI) at
    /// communication step `comm`; `edit` adjusts the model first, `after(k, sim)` sees
    /// the simulator after each step k.
    pub fn simulate(
        &self,
        comm: f64,
        edit: impl FnOnce(&mut LeachateRobot),
        mut after: impl FnMut(usize, &crate::Simulator),
    ) -> Result<crate::Simulator, String> {
        let mut m = self.model()?;
        edit(&mut m);
        let mut sim = crate::Simulator::new(&m.config, &m.inputs, 0.0)?;
        let n = (self.duration / comm).round() as usize;
        let mut next = 0;
        for k in 0..n {
            let t = k as f64 * comm;
            self.apply_due(&mut m, t, comm, &mut next)?;
            sim.update_target(&m.inputs);
            sim.step(t, comm, &m.inputs)
                .map_err(|e| format!("{} at t = {t} s: {e}", self.name))?;
            after(k, &sim);
        }
        Ok(sim)
    }
}

/// A stored RK4 reference (`tests/reference/<name>.csv`, made by the `reference`
/// example): tcp_error every 10 ms (m) and its convergence bound (m).
pub struct Reference {
    pub rows: Vec<[f64; 3]>,
    pub convergence: f64,
}

impl Reference {
    pub fn path(name: &str) -> std::path::PathBuf {
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/reference")
            .join(format!("{name}.csv"))
    }

    pub fn read(name: &str) -> Result<Reference, String> {
        let p = Self::path(name);
        let text = std::fs::read_to_string(&p)
            .map_err(|e| format!("{}: {e} (run the reference example)", p.display()))?;
        // "# RK4 at 1e-5 s; max |difference| to the RK4 solution at 2e-5 s: X um"
        let convergence = text
            .lines()
            .find(|l| l.contains("max |difference|"))
            .and_then(|l| l.rsplit(':').next())
            .and_then(|x| x.trim().trim_end_matches("um").trim().parse::<f64>().ok())
            .ok_or_else(|| format!("{}: no convergence line", p.display()))?
            * 1e-6;
        let mut rows = vec![];
        for l in text.lines().filter(|l| !l.starts_with('#')) {
            let v: Vec<f64> = l
                .split(',')
                .map(|x| x.parse().map_err(|e| format!("{}: {e}", p.display())))
                .collect::<Result<_, _>>()?;
            rows.push([v[1] * 1e-6, v[2] * 1e-6, v[3] * 1e-6]);
        }
        Ok(Reference { rows, convergence })
    }
}
