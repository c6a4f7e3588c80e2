//! The two nodes the paper added to every generated script before running it
//! on the Pepper ("Implementation and result"):
//!
//! * a higher-priority **safety node** that deactivates the robot when its
//!   battery is low or its head is touched: `go_stop`, `turn_stop`,
//!   `arm_freeze`, and the head released (the body model has no head-stop
//!   primitive; a free head settles at the centre of the body, the rest
//!   posture, at `head_return_rate`);
//! * a lower-priority **default node** active when no visitor is detected:
//!   the robot goes back to the stand (`go_toward stand`, `turn_toward
//!   stand`) while moving its head and arm idly (seeded random bouts of
//!   `look_at` stand / intercept / free head, and of `arm_freeze` / `waving`).
//!
//! Both are a [`Policy`] wrapper, [`ExtraNodes`], around any inner policy:
//! the reference interpreter ([`crate::drive::ScriptPolicy`]) or a behavior
//! compiled with `playful!`. The [`Flags`] come from a [`FlagSource`] each
//! tick (a closure `FnMut(&Observation) -> Flags`, or a [`Schedule`]).
//!
//! Arbitration, as Playful's priorities would do it with the nodes added at
//! the root of the script:
//!
//! 1. the inner policy is ticked every tick (like every Playful node, it
//!    keeps being evaluated whatever wins the resources); when no visitor is
//!    detected it sees `d = NaN`, as the feature cannot be measured, so no
//!    `whenever d ...` condition of the script holds;
//! 2. safety flag set: the safety node takes all four resources;
//! 3. otherwise, visitor detected: the script's commands, unchanged;
//! 4. otherwise, per resource: the script's command if it has one that does
//!    not target the visitor (a `targeting visitor:` node cannot activate
//!    without its target), else the default node's.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::control::{Arm, Head, MotorCommands, Rotation, Target, Translation};
use crate::sim::{Observation, Policy};
use crate::world::WorldConfig;

/// The robot's state flags for one tick.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Flags {
    /// The battery is low (safety node).
    pub battery_low: bool,
    /// The head's touch sensor is pressed (safety node).
    pub head_touched: bool,
    /// A visitor is detected (otherwise the default node takes over).
    pub visitor_detected: bool,
}

impl Flags {
    /// Nothing wrong, a visitor detected: the script runs alone.
    pub const NOMINAL: Flags = Flags {
        battery_low: false,
        head_touched: false,
        visitor_detected: true,
    };

    /// The safety node must act.
    pub fn unsafe_now(&self) -> bool {
        self.battery_low || self.head_touched
    }
}

/// Supplies the [`Flags`] of each tick.
pub trait FlagSource {
    /// The flags at this observation.
    fn flags(&mut self, obs: &Observation) -> Flags;
}

impl<F: FnMut(&Observation) -> Flags> FlagSource for F {
    fn flags(&mut self, obs: &Observation) -> Flags {
        self(obs)
    }
}

/// Flags by time windows, and a visitor detected while it is inside a
/// rectangle (by default the corridor: the robot's cameras cover it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Schedule {
    /// `[start, end)` windows, seconds, in which the battery is low.
    pub battery_low: Vec<(f64, f64)>,
    /// `[start, end)` windows, seconds, in which the head is touched.
    pub head_touched: Vec<(f64, f64)>,
    /// The detection area `[x_min, y_min, x_max, y_max]`, m.
    pub detection_area: [f64; 4],
}

impl Schedule {
    /// No safety event; the visitor detected while inside the corridor
    /// `[0, length] × [0, width]`.
    pub fn corridor(world: &WorldConfig) -> Schedule {
        Schedule {
            battery_low: Vec::new(),
            head_touched: Vec::new(),
            detection_area: [0.0, 0.0, world.corridor_length, world.corridor_width],
        }
    }
}

fn within(windows: &[(f64, f64)], t: f64) -> bool {
    windows.iter().any(|&(a, b)| t >= a && t < b)
}

impl FlagSource for Schedule {
    fn flags(&mut self, obs: &Observation) -> Flags {
        let [x0, y0, x1, y1] = self.detection_area;
        let v = obs.visitor;
        Flags {
            battery_low: within(&self.battery_low, obs.t),
            head_touched: within(&self.head_touched, obs.t),
            visitor_detected: v.x >= x0 && v.x <= x1 && v.y >= y0 && v.y <= y1,
        }
    }
}

/// The safety node's commands: everything stopped, head released.
pub const SAFE_STOP: MotorCommands = MotorCommands {
    rotation: Some(Rotation::TurnStop),
    translation: Some(Translation::GoStop),
    head: None,
    arm: Some(Arm::ArmFreeze),
};

/// Which node commanded the robot at the last tick.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ActiveNode {
    /// The safety node (all resources).
    Safety,
    /// The script alone.
    Script,
    /// The default node (at least one resource).
    Default,
}

/// The default node: back to the stand, idle head and arm.
#[derive(Debug, Clone)]
pub struct DefaultNode {
    rng: ChaCha8Rng,
    head: Option<Head>,
    arm: Arm,
    head_until: f64,
    arm_until: f64,
    /// Shortest and longest idle bout, seconds.
    pub bout_s: (f64, f64),
}

impl DefaultNode {
    /// Idle bouts of 1–3 s drawn from a ChaCha8 generator seeded with `seed`.
    pub fn seeded(seed: u64) -> DefaultNode {
        DefaultNode {
            rng: ChaCha8Rng::seed_from_u64(seed),
            head: None,
            arm: Arm::ArmFreeze,
            head_until: f64::NEG_INFINITY,
            arm_until: f64::NEG_INFINITY,
            bout_s: (1.0, 3.0),
        }
    }

    fn bout(&mut self) -> f64 {
        let (lo, hi) = self.bout_s;
        if hi > lo {
            self.rng.gen_range(lo..hi)
        } else {
            lo.max(0.0)
        }
    }

    /// The default node's commands at time `t`.
    pub fn decide(&mut self, t: f64) -> MotorCommands {
        if t >= self.head_until {
            self.head = match self.rng.gen_range(0..3u8) {
                0 => Some(Head::LookAt(Target::Stand)),
                1 => Some(Head::LookAt(Target::Intercept)),
                _ => None,
            };
            self.head_until = t + self.bout();
        }
        if t >= self.arm_until {
            self.arm = if self.rng.gen_bool(0.3) {
                Arm::Waving
            } else {
                Arm::ArmFreeze
            };
            self.arm_until = t + self.bout();
        }
        MotorCommands {
            rotation: Some(Rotation::TurnToward(Target::Stand)),
            translation: Some(Translation::GoToward(Target::Stand)),
            head: self.head,
            arm: Some(self.arm),
        }
    }
}

/// An inner policy with the safety node above it and the default node
/// below it (see the module doc for the arbitration).
#[derive(Debug, Clone)]
pub struct ExtraNodes<P, F> {
    inner: P,
    flags: F,
    default: DefaultNode,
    last: Option<(Flags, ActiveNode)>,
}

impl<P: Policy, F: FlagSource> ExtraNodes<P, F> {
    /// Wraps `inner`; `flags` is asked every tick; the default node's idle
    /// motion is seeded with `seed`.
    pub fn new(inner: P, flags: F, seed: u64) -> Self {
        ExtraNodes {
            inner,
            flags,
            default: DefaultNode::seeded(seed),
            last: None,
        }
    }

    /// The flags and the node that won at the last tick.
    pub fn last(&self) -> Option<(Flags, ActiveNode)> {
        self.last
    }

    /// The inner policy.
    pub fn inner(&self) -> &P {
        &self.inner
    }
}

fn targets_visitor(c: &MotorCommands) -> [bool; 4] {
    let v = Some(Target::Visitor);
    let l = c.labels();
    [0, 1, 2, 3].map(|i| l[i].is_some_and(|l| l.target == v))
}

impl<P: Policy, F: FlagSource> Policy for ExtraNodes<P, F> {
    fn decide(&mut self, obs: &Observation) -> MotorCommands {
        let flags = self.flags.flags(obs);
        let seen = if flags.visitor_detected {
            *obs
        } else {
            Observation {
                d: f64::NAN,
                ..*obs
            }
        };
        let script = self.inner.decide(&seen);
        let (out, node) = if flags.unsafe_now() {
            (SAFE_STOP, ActiveNode::Safety)
        } else if flags.visitor_detected {
            (script, ActiveNode::Script)
        } else {
            let default = self.default.decide(obs.t);
            let blocked = targets_visitor(&script);
            let pick = |i: usize| blocked[i];
            let out = MotorCommands {
                rotation: script.rotation.filter(|_| !pick(0)).or(default.rotation),
                translation: script
                    .translation
                    .filter(|_| !pick(1))
                    .or(default.translation),
                head: script.head.filter(|_| !pick(2)).or(default.head),
                arm: script.arm.filter(|_| !pick(3)).or(default.arm),
            };
            (out, ActiveNode::Default)
        };
        self.last = Some((flags, node));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drive::ScriptPolicy;
    use crate::scenario::run_robot;
    use crate::track::{Placement, Track, TrackSample, TrackVisitor};
    use crate::visitor::{Behavior, ScriptedVisitor};
    use nalgebra::Point2;
    use playful::{compile_str, Library};

    fn demonstrator2() -> ScriptPolicy {
        let text = include_str!("../../examples/scripts/demonstrator2.pf");
        let p = compile_str("demonstrator2.pf", text, &Library::pepper()).unwrap();
        ScriptPolicy::new(p).unwrap()
    }

    #[test]
    fn safety_overrides_everything() {
        let world = WorldConfig::default();
        let mut visitor = ScriptedVisitor::sampled(Behavior::Approach, &world, 1).unwrap();
        let mut schedule = Schedule::corridor(&world);
        schedule.battery_low = vec![(5.0, 8.0)];
        schedule.head_touched = vec![(12.0, 14.5)];
        let mut policy = ExtraNodes::new(demonstrator2(), schedule.clone(), 1);
        let run = run_robot(&world, &mut visitor, &mut policy, 20.0).unwrap();
        let mut stopped = 0;
        for (k, tick) in run.ticks.iter().enumerate() {
            let t = tick.t;
            if within(&schedule.battery_low, t) || within(&schedule.head_touched, t) {
                assert_eq!(tick.commands, SAFE_STOP, "t = {t}");
                stopped += 1;
                // After 1.5 s of safety the base has come to rest.
                if (6.5..8.0).contains(&t) || (13.5..14.5).contains(&t) {
                    let next = &run.ticks[k + 1];
                    let moved = nalgebra::distance(&tick.pose.position, &next.pose.position);
                    assert!(moved < 1e-6, "moving at t = {t}: {moved}");
                    assert!((tick.pose.yaw - next.pose.yaw).abs() < 1e-6);
                }
            } else {
                assert_ne!(tick.commands, SAFE_STOP, "t = {t}");
            }
        }
        assert_eq!(stopped, 550);
        // Detected visitor and no flag: the script alone.
        let mut plain = demonstrator2();
        let mut flagged = ExtraNodes::new(demonstrator2(), |_: &Observation| Flags::NOMINAL, 3);
        let mut v1 = ScriptedVisitor::sampled(Behavior::PassBy, &world, 2).unwrap();
        let mut v2 = v1.clone();
        let a = run_robot(&world, &mut v1, &mut plain, 15.0).unwrap();
        let b = run_robot(&world, &mut v2, &mut flagged, 15.0).unwrap();
        assert_eq!(a.ticks, b.ticks);
        assert_eq!(flagged.last().map(|l| l.1), Some(ActiveNode::Script));
    }

    #[test]
    fn default_node_takes_over_when_the_visitor_leaves() {
        // A pedestrian walking in slowly and lingering at d = 3.4 m (the
        // script sends the robot toward them), then out through the
        // entrance and away.
        let samples = [
            (0.0, -1.0),
            (6.0, 1.5),
            (10.0, 1.5),
            (14.0, -4.0),
            (30.0, -12.0),
        ]
        .iter()
        .map(|&(t, x)| TrackSample {
            t,
            position: Point2::new(x, 1.5),
        })
        .collect();
        let track = Track::new("in and out", samples).unwrap();
        let world = WorldConfig::default();
        let placement = Placement {
            start: [-1.0, 1.5],
            rotation: 0.0,
            delay: 0.0,
        };
        let schedule = Schedule::corridor(&world);
        let mut policy = ExtraNodes::new(demonstrator2(), schedule, 5);
        let mut visitor = TrackVisitor::new(&track, &placement);
        let run = run_robot(&world, &mut visitor, &mut policy, 30.0).unwrap();
        let stand = world.stand();
        let at = |t: f64| {
            run.ticks
                .iter()
                .find(|k| k.t >= t)
                .map(|k| nalgebra::distance(&k.pose.position, &stand))
                .unwrap()
        };
        // The script went toward the visitor while they were in the corridor.
        let farthest = run
            .ticks
            .iter()
            .filter(|k| k.t < 12.0)
            .map(|k| nalgebra::distance(&k.pose.position, &stand))
            .fold(0.0, f64::max);
        assert!(farthest > 1.0, "never left the stand: {farthest}");
        // Once the visitor is out, the default node drives.
        for k in run.ticks.iter().filter(|k| k.visitor.x < -0.5) {
            assert_eq!(
                k.commands.translation,
                Some(Translation::GoToward(Target::Stand))
            );
            assert_eq!(
                k.commands.rotation,
                Some(Rotation::TurnToward(Target::Stand))
            );
            assert!(!matches!(
                k.commands.head,
                Some(Head::LookAt(Target::Visitor))
            ));
        }
        assert_eq!(policy.last().map(|l| l.1), Some(ActiveNode::Default));
        // ... and brings the robot back beside the stand.
        assert!(at(29.0) < 0.8, "not back: {} m from the stand", at(29.0));
        assert!(at(29.0) < farthest - 0.5);
        // Idle motion: the arm and head change during the default phase.
        let idle: Vec<_> = run.ticks.iter().filter(|k| k.t > 16.0).collect();
        let arms: std::collections::HashSet<_> = idle.iter().map(|k| k.commands.arm).collect();
        let heads: std::collections::HashSet<_> = idle.iter().map(|k| k.commands.head).collect();
        assert!(arms.len() >= 2 && heads.len() >= 2, "{arms:?} {heads:?}");
    }

    #[test]
    fn the_default_node_is_seeded() {
        let mut a = DefaultNode::seeded(9);
        let mut b = DefaultNode::seeded(9);
        for k in 0..1000 {
            let t = k as f64 * 0.01;
            assert_eq!(a.decide(t), b.decide(t));
        }
    }
}
