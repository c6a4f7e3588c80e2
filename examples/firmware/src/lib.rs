//! An example firmware crate: the paper's Listing 2, compiled from its
//! `.pf` file by `playful!`, in a `#![no_std]` crate with no allocator. The
//! control loop turns the robot's raw range reading into the behavior's
//! feature `d`, ticks the behavior and maps each resource's command to
//! actuator set-points. `.ci/firmware.sh` builds it for a Cortex-M4F target
//! when that target is installed.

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

/// One control period: ticks the behavior and returns the set-points.
pub fn control(behavior: &mut listing2::Behavior, readings: &Readings) -> SetPoints {
    let step = behavior.tick(readings);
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
