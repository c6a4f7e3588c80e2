//! The two demonstrators' strategies of the paper, written by hand as
//! [`Policy`]s over `d` (visitor–stand distance): what a learner should
//! recover from a demonstration made with them.
//!
//! They follow the learned scripts of the paper's listings; where the listed
//! intervals leave a gap, the boundary is put in the middle of the gap.
//!
//! Demonstrator 1 ("goes in front of the stand while actively pointing
//! towards it"):
//!
//! | resource | d > 4.65 | 2.7 < d ≤ 4.65 | 2.6 < d ≤ 2.7 | 2.05 < d ≤ 2.6 | 0.6 < d ≤ 2.05 | d ≤ 0.6 |
//! |---|---|---|---|---|---|---|
//! | wheels rotation | turn_toward visitor | turn_toward visitor | turn_toward stand | turn_toward stand | turn_toward stand | turn_toward stand |
//! | head | look_at visitor | look_at visitor | look_at stand | look_at stand | look_at stand | look_at stand |
//! | wheels translation | go_toward intercept | go_toward intercept | go_toward intercept | go_stop | go_toward stand | free |
//! | arm | arm_freeze | waving | point_toward stand | point_toward stand | point_toward stand | point_toward stand |
//!
//! Demonstrator 2 ("goes toward the visitor before backing toward the
//! stand"); the listing's garbled `targeting waving: pointing_at` is read as
//! pointing at the stand:
//!
//! | resource | d ≥ 5.1 | 4.7 < d < 5.1 | 4.15 < d ≤ 4.7 | 3.75 < d ≤ 4.15 | 3.1 < d ≤ 3.75 | 0.8 ≤ d ≤ 3.1 | 0.7 ≤ d < 0.8 | d < 0.7 |
//! |---|---|---|---|---|---|---|---|---|
//! | wheels rotation, head | free | turn_toward / look_at visitor | ← | ← | ← | ← | ← | ← |
//! | wheels translation | go_stop | go_stop | go_toward visitor | go_toward visitor | go_toward visitor | go_toward stand | go_toward stand | free |
//! | arm | arm_freeze | arm_freeze | arm_freeze | waving | point_toward stand | point_toward stand | free | free |

use crate::control::{Arm, Head, MotorCommands, Rotation, Target, Translation};
use crate::sim::{Observation, Policy};

/// Demonstrator 1's strategy (see the module documentation).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Demonstrator1;

/// Demonstrator 2's strategy (see the module documentation).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Demonstrator2;

impl Demonstrator1 {
    /// The commands for visitor–stand distance `d`.
    pub fn commands(d: f64) -> MotorCommands {
        let focus = if d > 2.7 {
            Target::Visitor
        } else {
            Target::Stand
        };
        let translation = if d > 2.6 {
            Some(Translation::GoToward(Target::Intercept))
        } else if d > 2.05 {
            Some(Translation::GoStop)
        } else if d > 0.6 {
            Some(Translation::GoToward(Target::Stand))
        } else {
            None
        };
        let arm = if d > 4.65 {
            Arm::ArmFreeze
        } else if d > 2.7 {
            Arm::Waving
        } else {
            Arm::PointToward(Target::Stand)
        };
        MotorCommands {
            rotation: Some(Rotation::TurnToward(focus)),
            translation,
            head: Some(Head::LookAt(focus)),
            arm: Some(arm),
        }
    }
}

impl Demonstrator2 {
    /// The commands for visitor–stand distance `d`.
    pub fn commands(d: f64) -> MotorCommands {
        let watching = d < 5.1;
        let translation = if d > 4.7 {
            Some(Translation::GoStop)
        } else if d > 3.1 {
            Some(Translation::GoToward(Target::Visitor))
        } else if d >= 0.7 {
            Some(Translation::GoToward(Target::Stand))
        } else {
            None
        };
        let arm = if d > 4.15 {
            Some(Arm::ArmFreeze)
        } else if d > 3.75 {
            Some(Arm::Waving)
        } else if d >= 0.8 {
            Some(Arm::PointToward(Target::Stand))
        } else {
            None
        };
        MotorCommands {
            rotation: watching.then_some(Rotation::TurnToward(Target::Visitor)),
            translation,
            head: watching.then_some(Head::LookAt(Target::Visitor)),
            arm,
        }
    }
}

impl Policy for Demonstrator1 {
    fn decide(&mut self, obs: &Observation) -> MotorCommands {
        Self::commands(obs.d)
    }
}

impl Policy for Demonstrator2 {
    fn decide(&mut self, obs: &Observation) -> MotorCommands {
        Self::commands(obs.d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{simulate, AgentConfig, StopRule};
    use crate::visitor::{Behavior, ScriptedVisitor, VisitorParams, VisitorVariation};
    use crate::world::WorldConfig;

    #[test]
    fn demonstrator1_ends_in_front_of_the_stand_pointing_at_it() {
        let world = WorldConfig::default();
        let params = VisitorParams::sample(
            Behavior::Approach,
            &VisitorVariation::slow(Behavior::Approach),
            9,
        )
        .unwrap();
        let mut visitor = ScriptedVisitor::new(params, &world).unwrap();
        let agent = AgentConfig::human(&world, 9);
        let traj = simulate(
            &world,
            &mut visitor,
            &agent,
            &mut Demonstrator1,
            &StopRule::visitor_at_stand(0.6, 90.0),
        )
        .unwrap();
        assert!(
            (20.0..60.0).contains(&traj.duration()),
            "{} s",
            traj.duration()
        );
        // Visited the intercept point while the visitor was far.
        let reached_intercept = traj.ticks.iter().zip(traj.d()).any(|(k, d)| {
            d > 2.7 && nalgebra::distance(&k.pose.position, &world.intercept()) < 0.4
        });
        assert!(reached_intercept);
        let last = traj.ticks.last().unwrap();
        assert!(nalgebra::distance(&last.pose.position, &world.stand()) < 0.5);
        assert_eq!(last.commands.arm, Some(Arm::PointToward(Target::Stand)));
    }

    #[test]
    fn demonstrator2_goes_toward_the_visitor_then_back() {
        let world = WorldConfig::default();
        let params = VisitorParams::sample(
            Behavior::Approach,
            &VisitorVariation::slow(Behavior::Approach),
            4,
        )
        .unwrap();
        let mut visitor = ScriptedVisitor::new(params, &world).unwrap();
        let agent = AgentConfig::human(&world, 4);
        let traj = simulate(
            &world,
            &mut visitor,
            &agent,
            &mut Demonstrator2,
            &StopRule::visitor_at_stand(0.6, 90.0),
        )
        .unwrap();
        let far_x = traj
            .ticks
            .iter()
            .map(|k| k.pose.position.x)
            .fold(f64::INFINITY, f64::min);
        let start_x = traj.ticks[0].pose.position.x;
        assert!(start_x - far_x > 1.0, "went only {} m", start_x - far_x);
        let last = traj.ticks.last().unwrap();
        assert!(last.pose.position.x - far_x > 0.8, "did not come back");
    }
}
