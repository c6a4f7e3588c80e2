//! An example firmware crate: the paper's Listing 2, compiled from its
//! `.pf` file by `playful!`, in a `#![no_std]` crate with no allocator. The
//! control loop turns the robot's raw range reading into the behavior's
//! feature `d`, ticks the behavior and maps each resource's command to
//! actuator set-points. `.ci/firmware.sh` builds it for a Cortex-M4F target
//! when that target is installed.
//!
//! Each tick can also be recorded ([`control_recorded`]) into a
//! fixed-capacity ring buffer ([`Recorder`], `playful_trace::Ring`: no
//! allocation, overwrites the oldest, no panic), dumped on demand through
//! any `core::fmt::Write` (a UART) with [`dump`]; `codegen replay DUMP -o
//! timeline.svg` draws it.

#![cfg_attr(not(test), no_std)]

playful_macro::playful! {
    /// The stand scenario's behavior (Listing 2 of the paper).
    pub mod listing2;
    library = pepper;
    file = "../scripts/listing2.pf";
}

use listing2::{Arm, Head, Target, WheelsRotation, WheelsTranslation};

/// What the robot's sensors report this control period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Readings {
    /// Distance from the visitor to the stand, millimetres; negative when
    /// no visitor is tracked.
    pub visitor_to_stand_mm: i32,
}

impl listing2::World for Readings {
    fn d(&self) -> f64 {
        if self.visitor_to_stand_mm < 0 {
            // No visitor: every comparison on `d` is false.
            f64::NAN
        } else {
            f64::from(self.visitor_to_stand_mm) / 1000.0
        }
    }
}

/// Actuator set-points: what the motor drivers receive.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SetPoints {
    /// Body rotation: 0 stop, otherwise the target to face (1 + index).
    pub rotate_toward: u8,
    /// Base translation: 0 free, 1 stop, otherwise the target (2 + index).
    pub translate: u8,
    /// Head: 0 free, otherwise the target to look at (1 + index).
    pub look_at: u8,
    /// Arm: 0 free, 1 freeze, 2 waving, otherwise the target to point at (3 + index).
    pub arm: u8,
    /// How many commands changed this period (motor drivers to restart).
    pub changed: u8,
}

fn target_code(t: Target) -> u8 {
    // At most three targets: the cast cannot truncate.
    t.index() as u8
}

/// Events the recorder holds: 19 per tick for Listing 2 (1 tick mark,
/// 1 feature, 13 nodes, 4 resources), so about the last 215 ticks; 16 bytes
/// each, 64 KiB.
pub const RECORDER_EVENTS: usize = 4096;

/// The flight recorder: the last [`RECORDER_EVENTS`] trace events.
pub type Recorder = playful_trace::Ring<RECORDER_EVENTS>;

/// A recorder, ready in a `static` (its constructor is `const`).
pub const EMPTY_RECORDER: Recorder = Recorder::new();

/// One control period: ticks the behavior and returns the set-points.
pub fn control(behavior: &mut listing2::Behavior, readings: &Readings) -> SetPoints {
    set_points(behavior.tick(readings))
}

/// [`control`], recording the tick into `recorder`.
pub fn control_recorded(
    behavior: &mut listing2::Behavior,
    readings: &Readings,
    recorder: &mut Recorder,
) -> SetPoints {
    set_points(behavior.tick_traced(readings, recorder))
}

/// Writes the recorder's dump (`# playful-trace v1` CSV) to `out`.
pub fn dump<W: core::fmt::Write>(recorder: &Recorder, out: &mut W) -> core::fmt::Result {
    recorder.write_csv(&listing2::TRACE_NAMES, out)
}

fn set_points(step: listing2::Step) -> SetPoints {
    let c = step.commands;
    let rotate_toward = match c.wheels_rotation {
        Some(WheelsRotation::TurnToward { target }) => 1 + target_code(target),
        Some(WheelsRotation::TurnStop) | None => 0,
    };
    let translate = match c.wheels_translation {
        None => 0,
        Some(WheelsTranslation::GoStop) => 1,
        Some(WheelsTranslation::GoToward { target }) => 2 + target_code(target),
    };
    let look_at = match c.head {
        None => 0,
        Some(Head::LookAt { target }) => 1 + target_code(target),
    };
    let arm = match c.arm {
        None => 0,
        Some(Arm::ArmFreeze) => 1,
        Some(Arm::Waving) => 2,
        Some(Arm::PointToward { target }) => 3 + target_code(target),
    };
    let s = step.started;
    let t = step.stopped;
    let changed = [
        s.wheels_rotation.is_some() || t.wheels_rotation.is_some(),
        s.wheels_translation.is_some() || t.wheels_translation.is_some(),
        s.head.is_some() || t.head.is_some(),
        s.arm.is_some() || t.arm.is_some(),
    ]
    .iter()
    .filter(|x| **x)
    .count() as u8;
    SetPoints {
        rotate_toward,
        translate,
        look_at,
        arm,
        changed,
    }
}

/// The behavior, ready in a `static` (its constructor is `const`).
pub static INITIAL: listing2::Behavior = listing2::Behavior::new();

#[cfg(test)]
mod tests {
    use super::*;

    struct Buf {
        bytes: [u8; 8192],
        len: usize,
    }

    impl core::fmt::Write for Buf {
        fn write_str(&mut self, s: &str) -> core::fmt::Result {
            let end = self.len + s.len();
            self.bytes
                .get_mut(self.len..end)
                .ok_or(core::fmt::Error)?
                .copy_from_slice(s.as_bytes());
            self.len = end;
            Ok(())
        }
    }

    #[test]
    fn the_recorder_keeps_the_last_ticks() {
        let mut b = INITIAL;
        let mut rec = EMPTY_RECORDER;
        for mm in (0..=6000).rev().step_by(10) {
            let r = Readings {
                visitor_to_stand_mm: mm,
            };
            let plain = control(&mut b.clone(), &r);
            assert_eq!(control_recorded(&mut b, &r, &mut rec), plain);
        }
        assert_eq!(rec.len(), RECORDER_EVENTS);
        assert_eq!(rec.ticks(), 601);
        assert!(rec.lost() > 0);
        let mut out = Buf {
            bytes: [0; 8192],
            len: 0,
        };
        // The buffer is too small for the whole dump: an error, no panic.
        assert!(dump(&rec, &mut out).is_err());
        let text = core::str::from_utf8(&out.bytes[..out.len]).unwrap_or("");
        assert!(
            text.starts_with("# playful-trace v1\nfeature,0,d\n"),
            "{text}"
        );
        assert!(text.contains("node,12,point_toward,stand,3,8\n"), "{text}");
    }

    #[test]
    fn a_visitor_walking_to_the_stand() {
        let mut b = INITIAL;
        let far = control(
            &mut b,
            &Readings {
                visitor_to_stand_mm: 5000,
            },
        );
        // Freeze the arm, head to the intercept point, watch the visitor.
        assert_eq!(far.arm, 1);
        assert_eq!(far.translate, 2 + 2);
        assert_eq!(far.look_at, 1);
        assert_eq!(far.changed, 4);
        let near = control(
            &mut b,
            &Readings {
                visitor_to_stand_mm: 1000,
            },
        );
        assert_eq!(near.arm, 3 + 1);
        assert_eq!(near.translate, 2 + 1);
        assert_eq!(near.rotate_toward, 1 + 1);
        let lost = control(
            &mut b,
            &Readings {
                visitor_to_stand_mm: -1,
            },
        );
        assert_eq!(
            lost,
            SetPoints {
                changed: 4,
                ..SetPoints::default()
            }
        );
    }
}
