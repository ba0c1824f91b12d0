//! The clog's FMU variables: one table, from which the glue derives the get/set dispatch,
//! modelDescription.xml and the start values.
use crate::ClogContact;
use fmu_src::{Variable, VariableTable};

/// The value references of the clog's variables: the one place each number is written.
pub const VR_X: u32 = 10;
pub const VR_V: u32 = 11;
pub const VR_C: u32 = 12;
pub const VR_X_CLOG: u32 = 1;
pub const VR_STIFFNESS: u32 = 2;
pub const VR_DAMPING: u32 = 3;
pub const VR_BREAKTHROUGH_FORCE: u32 = 4;
pub const VR_FRICTION_FORCE: u32 = 5;
pub const VR_FRICTION_VELOCITY: u32 = 6;
pub const VR_LENGTH: u32 = 7;
pub const VR_LABEL: u32 = 8;
pub const VR_IMPEDANCE: u32 = 9;
pub const VR_ROUND_TRIP: u32 = 13;
pub const VR_F_CONTACT: u32 = 20;
pub const VR_PENETRATION: u32 = 21;
pub const VR_BROKEN: u32 = 22;
pub const VR_BREAKTHROUGHS: u32 = 23;
pub const VR_BREAKTHROUGH_TIME: u32 = 24;
pub const VR_PEAK_FORCE: u32 = 25;
pub const VR_TLM_WAVE: u32 = 26;
pub const VR_TLM_ZC: u32 = 27;
pub const VR_X_END: u32 = 28;
pub const VR_WORK: u32 = 29;
pub const VR_Z_TOUCH: u32 = 30;
pub const VR_Z_END: u32 = 31;
pub const VR_Z_BREAKTHROUGH: u32 = 32;

pub(crate) fn table() -> VariableTable<ClogContact> {
    type V = Variable<ClogContact>;
    let vars = vec![
        V::real(VR_X_CLOG, "x_clog", |m| m.x_clog)
            .set_real(|m, x| m.x_clog = x)
            .fixed()
            .units("m", "mm")
            .describe("Position of the clog face along X"),
        V::real(VR_STIFFNESS, "stiffness", |m| m.stiffness)
            .set_real(|m, x| m.stiffness = x)
            .tunable()
            .units("N/m", "N/mm")
            .min(1e-3)
            .describe("Contact stiffness of the intact clog"),
        V::real(VR_DAMPING, "damping", |m| m.damping)
            .set_real(|m, x| m.damping = x)
            .tunable()
            .unit("N.s/m")
            .min(0.0)
            .describe("Contact damping of the intact clog"),
        V::real(VR_BREAKTHROUGH_FORCE, "breakthrough_force", |m| m.breakthrough_force)
            .set_real(|m, x| m.breakthrough_force = x)
            .tunable()
            .unit("N")
            .min(1e-6)
            .describe("Contact force at which the clog breaks"),
        V::real(VR_FRICTION_FORCE, "friction_force", |m| m.friction_force)
            .set_real(|m, x| m.friction_force = x)
            .tunable()
            .unit("N")
            .min(0.0)
            .describe("Sliding friction after breakthrough"),
        V::real(VR_FRICTION_VELOCITY, "friction_velocity", |m| m.friction_velocity)
            .set_real(|m, x| m.friction_velocity = x)
            .tunable()
            .units("m/s", "mm/s")
            .min(1e-9)
            .describe("Velocity scale of the smoothed friction sign, tanh(v/v_s)"),
        V::real(VR_LENGTH, "length", |m| m.length)
            .set_real(|m, x| m.length = x)
            .fixed()
            .units("m", "mm")
            .min(1e-6)
            .describe("Clog length along X; no force beyond it"),
        V::string(VR_LABEL, "label", |m| m.label.clone())
            .set_string(|m, s| m.label = s)
            .fixed()
            .describe("Free text naming the clog (reported in log messages)"),
        V::real(VR_IMPEDANCE, "impedance", |m| m.impedance)
            .set_real(|m, x| m.impedance = x)
            .fixed()
            .unit("N.s/m")
            .min(0.0)
            .describe("Characteristic impedance Z_c of the TLM port (0: no port; the force follows x_tip and v_tip)"),
        V::integer(VR_ROUND_TRIP, "round_trip", |m| m.round_trip)
            .set_integer(|m, x| m.round_trip = x)
            .fixed()
            .min(0.0)
            .max(2.0)
            .describe("TLM port: communication steps a wave takes robot → clog → robot in the master, 2 for Jacobi (fmpy's SSP simulator, libcosim), 1 for Gauss-Seidel; the clog's own spring is stiffened by the line's static compliance round_trip·h/(2·Z_c), so that line and clog in series have the stiffness k (0: no correction)"),
        V::real(VR_C, "tlm.c", |m| m.wave_in)
            .set_real(|m, x| m.wave_in = x)
            .input()
            .unit("N")
            .describe("TLM port: the wave arriving from the robot's end of the line (the robot's tlm.wave)"),
        V::real(VR_X, "x_tip", |m| m.x)
            .set_real(|m, x| m.x = x)
            .input()
            .units("m", "mm")
            .describe("Drill-tip position along X (with the TLM port: read at initialisation only, as the line's start)"),
        V::real(VR_V, "v_tip", |m| m.v)
            .set_real(|m, x| m.v = x)
            .input()
            .units("m/s", "mm/s")
            .describe("Drill-tip velocity along X (not used with the TLM port)"),
        V::real(VR_F_CONTACT, "F_contact.x", |m| m.contact_force())
            .output()
            .unit("N")
            .feedthrough(&[VR_X, VR_V, VR_C])
            .initial_depends_on(&[VR_X_CLOG, VR_STIFFNESS, VR_DAMPING, VR_IMPEDANCE, VR_X, VR_V, VR_C])
            .describe("Force of the clog on the tool along X (negative: pushes the drill back); with the TLM port, at the line's end for the wave tlm.c"),
        V::real(VR_PENETRATION, "penetration", |m| m.penetration())
            .output()
            .units("m", "mm")
            .feedthrough(&[VR_X])
            .initial_depends_on(&[VR_X_CLOG, VR_X])
            .describe("Tip position past the clog face"),
        V::boolean(VR_BROKEN, "broken", |m| m.broken)
            .output()
            .initial_depends_on(&[])
            .describe("The clog has broken through"),
        V::integer(VR_BREAKTHROUGHS, "breakthroughs", |m| m.breakthroughs)
            .output()
            .initial_depends_on(&[])
            .describe("Number of breakthroughs so far (0 or 1)"),
        V::real(VR_BREAKTHROUGH_TIME, "breakthrough_time", |m| m.breakthrough_time)
            .output()
            .discrete()
            .unit("s")
            .initial_depends_on(&[])
            .describe("Time of the breakthrough (−1 before it)"),
        V::real(VR_TLM_WAVE, "tlm.wave", |m| m.wave_out)
            .output()
            .unit("N")
            .initial_depends_on(&[])
            .describe("TLM port: the wave sent back to the robot (its tlm.c), c − 2·Z_c·u with u the line end's mean velocity over the last step (0 at the start: the line at rest)"),
        V::real(VR_TLM_ZC, "tlm.Zc", |m| m.impedance)
            .output()
            .unit("N.s/m")
            .initial_depends_on(&[VR_IMPEDANCE])
            .describe("TLM port: the impedance, for the robot's tlm.Zc"),
        V::real(VR_X_END, "x_end", |m| m.x_end)
            .output()
            .units("m", "mm")
            .initial_depends_on(&[VR_X])
            .describe("TLM port: the clog's end of the line, where the clog meets the tool (x_tip at the start)"),
        V::real(VR_WORK, "work", |m| m.work)
            .output()
            .unit("J")
            .initial_depends_on(&[])
            .describe("Work done on the clog by the tool: without the port, the held force times v_tip·h per step; with it, exact at the line's end (the line's own energy is in its waves: docs/coupling.md)"),
        V::real(VR_Z_TOUCH, "z.touch", |m| m.indicators()[0])
            .local()
            .units("m", "mm")
            .describe("Event indicator: penetration δ (contact begins or ends at 0)"),
        V::real(VR_Z_END, "z.end", |m| m.indicators()[1])
            .local()
            .units("m", "mm")
            .describe("Event indicator: L − δ (the tip leaves the clog at 0)"),
        V::real(VR_Z_BREAKTHROUGH, "z.breakthrough", |m| m.indicators()[2])
            .local()
            .unit("N")
            .describe(
                "Event indicator: F_b − |F| while intact (the clog breaks at 0), 1 N once broken",
            ),
        // continuous (a running maximum, non-smooth): Model Exchange raises it at every
        // completed integrator step, not only at events
        V::real(VR_PEAK_FORCE, "peak_force", |m| m.peak_force)
            .output()
            .unit("N")
            .initial_depends_on(&[VR_X_CLOG, VR_STIFFNESS, VR_DAMPING, VR_X, VR_V])
.describe("Largest contact force magnitude seen at a communication point (with the TLM port: at any instant; Model Exchange: at the host's completed steps and events)"),
    ];
    VariableTable::new(vars).expect("ClogContact variable table")
}
