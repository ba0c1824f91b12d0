//! The variables of the plant's discrete state (friction modes, encoder counts) and of the
//! switching functions that end it, Model Exchange's event indicators.
use super::{vr, LeachateRobot, V};

/// `friction_mode[j]`, `bearing_mode[j]`, `encoder_count[j]` (discrete outputs) and the
/// event indicators.
pub(super) fn variables() -> Vec<V> {
    let mut v = vec![];
    // the discrete state of the realistic effects and the switching functions that end it
    let modes = |m: &LeachateRobot| {
        m.sim
            .as_ref()
            .map_or(crate::plant::REGULARISED, |s| s.modes)
    };
    for i in 0..5 {
        v.push(
            V::integer(
                vr::FRICTION_MODE + i as u32 + 1,
                &format!("friction_mode[{}]", i + 1),
                move |m| modes(m).friction[i].code(),
            )
            .output()
            .discrete()
            .depends_on(&[])
            .describe("The motor's dry-friction mode: 0 none (no dry friction, or hydraulics off), 1 stuck, 2 sliding forward, 3 sliding backward"),
        );
        v.push(
            V::integer(
                vr::ENCODER_COUNT + i as u32 + 1,
                &format!("encoder_count[{}]", i + 1),
                move |m| modes(m).counts[i].clamp(i32::MIN as i64, i32::MAX as i64) as i32,
            )
            .output()
            .discrete()
            .depends_on(&[])
            .describe("The count the servo's encoder reads (its angle is this times servo.encoder_resolution; 0 with an ideal encoder)"),
        );
    }
    for i in 0..5 {
        v.push(
            V::integer(
                vr::BEARING_MODE + i as u32 + 1,
                &format!("bearing_mode[{}]", i + 1),
                move |m| modes(m).bearing[i].code(),
            )
            .output()
            .discrete()
            .depends_on(&[])
            .describe("The joint bearing's dry-friction mode: 0 none (no bearing friction), 1 stuck (the link held), 2 sliding forward, 3 sliding backward"),
        );
    }
    let indicator = |m: &LeachateRobot, k: usize| {
        m.sim
            .as_ref()
            .map_or(1.0, |s| s.me_indicators(&m.inputs)[k])
    };
    for k in 0..crate::plant::SWITCHES {
        let (name, unit, what) = if k < 5 {
            (
                format!("event.J{}.friction", k + 1),
                "1",
                "Event indicator of the motor's friction mode: sliding, its speed in the mode's direction (rad/s); stuck, the breakaway level less |drive| (N.m at the motor); 1 without dry friction",
            )
        } else if k < 10 {
            (
                format!("event.J{}.encoder", k - 4),
                "rad",
                "Event indicator of the encoder's count: the distance of the motor-side angle to the nearer edge of the count it reads; 1 with an ideal encoder",
            )
        } else {
            (
                format!("event.J{}.bearing", k - 9),
                "1",
                "Event indicator of the joint bearing's friction mode: sliding, the link's rate in the mode's direction (rad/s); stuck, the breakaway level less the torque it holds (N.m); 1 without bearing friction",
            )
        };
        let var = V::real(vr::EVENT_INDICATORS + k as u32 + 1, &name, move |m| {
            indicator(m, k)
        })
        .local()
        .describe(what);
        v.push(if unit == "rad" { var.unit("rad") } else { var });
    }
    v
}
