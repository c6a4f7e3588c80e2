//! What the learner reads off the demonstrations before decoding them:
//! the head's share of the gaze ([`InverseParams::head_gain`]) and the
//! side of the arm the person gestures with ([`InverseParams::arm_side`]).
//!
//! **The arm's side.** The recording tracks one hand; the arm's models read
//! it from its shoulder. A right-handed person who points with the right
//! arm, read from the left shoulder, has a hand hanging at rest 0.4 m to
//! that shoulder's right, reaching out sideways: pointing, not a free arm
//! (the robustness harness's `--arm right` reproduces the behavior in
//! 61 % of runs that way). Read at 10 Hz, three kinds of frames tell the
//! side, and each side costs what its shoulder makes of them: a hand
//! hanging at rest ([`HANGING_BELOW`]) or raised above the shoulder (a
//! wave, [`RAISED_ABOVE`]) is [`ARM_SIDE_OFFSET`] to its arm's side of the
//! trunk (σ [`SIGMA_SIDE`]); a hand held out, still or following a target ([`HELD_WITHIN`]), at
//! `point_reach` or more is aimed from its shoulder at a target (the
//! pointing residual of the target it fits best). A pointing hand may be
//! across the body, so its sideways place tells nothing. Each frame's cost
//! is capped at the idle residual; the right arm is taken if it beats the
//! left by [`SIDE_MARGIN`] of the left's cost on at least [`MIN_FRAMES`]
//! frames, the left otherwise (the prior).
//!
//! **The head's share.**
//! A person looking at something off to the side turns the head only part
//! of the way and lets the eyes do the rest; motion capture records the
//! head. How far the head turns differs from person to person (Fuller's
//! "head movers" and "non-movers"), and a `look_at` that takes the head
//! for the gaze reads a person whose head turns 70 % of the way as looking
//! at nothing (the robustness harness's `--head-share 0.6` reproduces the
//! behavior in 60 % of runs that way, 91 % with the share estimated).
//!
//! The estimate: at 10 Hz (at most [`MAX_READ`] frames of a
//! demonstration, evenly spread), on the frames where the head holds still
//! (turning slower than half `gaze_shift_rate` against the trunk) and is turned at least
//! [`INFORMATIVE_OFFSET`] from the trunk, each candidate share's cost is
//! the fixation residual of the target the gaze fits best
//! ([`crate::inverse::look_at_fixation`]), capped at the idle state's
//! residual (a head that looks at none of the targets costs the same
//! whatever the share). The cheapest share wins if it beats 1 by
//! [`GAIN_MARGIN`] of its cost; otherwise the head is taken for the gaze
//! (the prior).
//!
//! Both read at most [`MAX_READ`] frames of a demonstration: an hour's
//! learning time does not measurably change (the README's "Learning,
//! where it stands (session 16)").

use crate::demo::Demonstration;
use crate::features::{compute_range_with, wrap, FeatureScratch, FrameFeatures, SHOULDER_OFFSET};
use crate::inverse::{look_at_fixation, InverseParams};
use crate::learn::LearnOptions;
use crate::report::{ArmSide, Calibration, HeadGain};
use crate::vocabulary::Target;

/// The shares tried, from 1 (the head turns all the way) down to 0.5.
pub(crate) const HEAD_GAINS: [f64; 11] =
    [1.0, 0.95, 0.9, 0.85, 0.8, 0.75, 0.7, 0.65, 0.6, 0.55, 0.5];

/// A frame counts only where the head is turned at least this far from
/// the trunk, rad (10°): nearer, every share reads nearly the same gaze.
pub const INFORMATIVE_OFFSET: f64 = 0.175;

/// The fraction of share 1's cost by which another share must beat it.
pub const GAIN_MARGIN: f64 = 0.2;

/// Fewest informative frames (at 10 Hz: 2 s) for a share other than 1,
/// and of frames that tell the arm's side for the right arm.
const MIN_FRAMES: usize = 20;

/// The fraction of the left arm's cost by which the right must beat it.
pub const SIDE_MARGIN: f64 = 0.2;

/// A hand this far below the shoulder's height or more (m), and within
/// [`HANGING_FORWARD`] of the trunk's frontal plane, hangs at rest: an arm
/// of 0.6–0.7 m hangs 0.55–0.65 m below; a pointing hand is within 0.3 m
/// of the shoulder's height, or reaches forward.
pub const HANGING_BELOW: f64 = 0.4;

/// See [`HANGING_BELOW`], m.
pub const HANGING_FORWARD: f64 = 0.12;

/// A hand this far above the shoulder's height or more (m) is raised (a
/// wave, above and outward of its shoulder).
pub const RAISED_ABOVE: f64 = 0.15;

/// Where a hanging or raised hand is, to its arm's side of the trunk, m
/// (the shoulder's 0.2 m and a little outward), and its σ.
pub const ARM_SIDE_OFFSET: f64 = 0.25;

/// See [`ARM_SIDE_OFFSET`], m.
pub const SIGMA_SIDE: f64 = 0.1;

/// A hand that moved at most this far over the last reading (0.1 s) is
/// held, m (0.6 m/s: still, or following a walking target): an arm held
/// out is aimed. At 0.03 m, pointing at a walking visitor told nothing, and
/// 9 more of the 200 right-armed development cases were read as left-armed.
pub const HELD_WITHIN: f64 = 0.06;

/// The rate the frames are read at, Hz.
const RATE_HZ: f64 = 10.0;

/// At most this many frames are read of one demonstration (10 minutes at
/// 10 Hz): a longer one is read at a lower rate, evenly.
const MAX_READ: usize = 6000;

/// What the learner reads off the person of `demos` before decoding them,
/// per `options`: each estimate, or the value its [`InverseParams`] give
/// where the options say not to estimate it. Pooled recordings are read
/// as one person's (each one alone, the pass-by's and the return's fewer
/// gestures chose the wrong side more often: on the harness, a
/// right-armed person's pooled development set fell 81.3 → 79.0 %).
pub(crate) fn calibrate(demos: &[Demonstration], options: &LearnOptions) -> Calibration {
    Calibration {
        head_gain: head_gain(demos, &options.inverse, options.estimate_head_gain),
        arm_side: arm_side(demos, &options.inverse, options.estimate_arm_side),
    }
}

/// Every how many frames a demonstration is read (10 Hz, at most
/// [`MAX_READ`] frames).
fn reading_step(demo: &Demonstration) -> usize {
    let every = demo
        .frame_step()
        .map_or(1, |step| crate::learn::decimation(step, RATE_HZ));
    every.max(demo.frames.len().div_ceil(MAX_READ))
}

/// Estimates the side of the gesturing arm from `demos` (see the module
/// documentation), the pointing σ and cap `params`'; without `estimate`,
/// `params`' side as given.
pub(crate) fn arm_side(demos: &[Demonstration], params: &InverseParams, estimate: bool) -> ArmSide {
    if !estimate {
        return ArmSide {
            side: params.arm_side,
            ..Default::default()
        };
    }
    let cap = params.idle_residual * params.idle_residual;
    let [_, shoulder_left, shoulder_z] = SHOULDER_OFFSET;
    // Per side (left, right): the cost of its evidence.
    let mut cost = [0.0f64; 2];
    let mut frames = 0usize;
    for demo in demos {
        let every = reading_step(demo);
        let mut previous: Option<&crate::demo::Frame> = None;
        for f in demo.frames.iter().step_by(every) {
            let before = previous.replace(f);
            let (s, c) = f.body_yaw.sin_cos();
            let (dx, dy) = (f.hand.x - f.body.x, f.hand.y - f.body.y);
            let (forward, left) = (c * dx + s * dy, -s * dx + c * dy);
            if !(forward.is_finite() && left.is_finite() && f.hand.z.is_finite()) {
                continue;
            }
            let hanging =
                f.hand.z <= shoulder_z - HANGING_BELOW && forward.abs() <= HANGING_FORWARD;
            let raised = f.hand.z >= shoulder_z + RAISED_ABOVE;
            let held = before.is_some_and(|b| (f.hand - b.hand).norm() <= HELD_WITHIN);
            let hand = nalgebra::Point2::new(f.hand.x, f.hand.y);
            let shoulder =
                |side: f64| f.body + nalgebra::Vector2::new(-s, c) * (side * shoulder_left);
            let reaches = [1.0, -1.0].map(|side| (hand - shoulder(side)).norm());
            let aimed = held && reaches.iter().all(|&r| r >= params.point_reach);
            let evidence = hanging || raised || aimed;
            let mut costs = [0.0f64; 2];
            for (k, side) in [1.0f64, -1.0].into_iter().enumerate() {
                costs[k] = if hanging || raised {
                    // At rest or waving, the hand is on its arm's side.
                    let e = (left - side * ARM_SIDE_OFFSET) / SIGMA_SIDE;
                    (e * e).min(cap)
                } else if aimed {
                    // Held out: aimed from its shoulder at a target.
                    let from = shoulder(side);
                    let arm = hand - from;
                    let azimuth = arm.y.atan2(arm.x);
                    [f.visitor, f.stand, f.intercept()]
                        .iter()
                        .map(|t| {
                            let to = t - from;
                            let e = wrap(to.y.atan2(to.x) - azimuth) / params.sigma_point;
                            e * e
                        })
                        .fold(cap, f64::min)
                } else {
                    0.0
                };
            }
            if evidence {
                frames += 1;
                cost[0] += costs[0];
                cost[1] += costs[1];
            }
        }
    }
    let per = |c: f64| if frames > 0 { c / frames as f64 } else { 0.0 };
    let right = frames >= MIN_FRAMES && cost[1] < (1.0 - SIDE_MARGIN) * cost[0];
    ArmSide {
        side: if right { -1.0 } else { 1.0 },
        estimated: true,
        frames,
        cost_left: per(cost[0]),
        cost_right: per(cost[1]),
    }
}

/// Estimates the head's share of the gaze from `demos` (see the module
/// documentation), the other constants `params`'; without `estimate`,
/// `params`' share as given.
pub(crate) fn head_gain(
    demos: &[Demonstration],
    params: &InverseParams,
    estimate: bool,
) -> HeadGain {
    if !estimate {
        return HeadGain {
            gain: params.head_gain,
            ..Default::default()
        };
    }
    let cap = params.idle_residual * params.idle_residual;
    let mut cost = [0.0f64; HEAD_GAINS.len()];
    let mut frames = 0usize;
    let mut p = *params;
    let mut block: Vec<FrameFeatures> = Vec::new();
    let mut scratch = FeatureScratch::default();
    for demo in demos {
        let n = demo.frames.len();
        if n < 2 {
            continue;
        }
        let every = reading_step(demo);
        let span = crate::activation::BLOCK_FRAMES * every;
        for start in (0..n).step_by(span) {
            compute_range_with::<false>(
                demo,
                start,
                start + span,
                every,
                1.0,
                &mut block,
                &mut scratch,
            );
            for f in &block {
                let offset = wrap(f.head_yaw - f.body_yaw).abs();
                let still = (f.head_yaw_rate - f.yaw_rate).abs() < 0.5 * params.gaze_shift_rate;
                if offset < INFORMATIVE_OFFSET || !still {
                    continue;
                }
                frames += 1;
                for (c, &g) in cost.iter_mut().zip(&HEAD_GAINS) {
                    p.head_gain = g;
                    let best = (0..Target::ALL.len())
                        .map(|t| look_at_fixation(f, t, &p))
                        .fold(cap, f64::min);
                    *c += best;
                }
            }
        }
    }
    let per = |c: f64| if frames > 0 { c / frames as f64 } else { 0.0 };
    let (best, best_cost) =
        cost.iter().enumerate().fold(
            (0, cost[0]),
            |acc, (i, &c)| if c < acc.1 { (i, c) } else { acc },
        );
    let chosen = if frames >= MIN_FRAMES && best_cost < (1.0 - GAIN_MARGIN) * cost[0] {
        best
    } else {
        0
    };
    HeadGain {
        gain: HEAD_GAINS[chosen],
        estimated: true,
        frames,
        cost_at_one: per(cost[0]),
        cost_chosen: per(cost[chosen]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::demo::Frame;
    use nalgebra::{Point2, Point3};

    /// 40 s at 100 Hz of a person standing at the origin facing +x while a
    /// visitor walks past 3 m ahead, from 2.5 m to the left to 2.5 m to
    /// the right, the head turned `share` of the way onto the visitor.
    fn watching(share: f64) -> Demonstration {
        Demonstration {
            version: 1,
            source: String::new(),
            frames: (0..4000)
                .map(|i| {
                    let t = i as f64 * 0.01;
                    let visitor = Point2::new(3.0, 2.5 - 5.0 * t / 40.0);
                    Frame {
                        t,
                        body: Point2::origin(),
                        body_yaw: 0.0,
                        head_yaw: share * visitor.y.atan2(visitor.x),
                        hand: Point3::new(0.0, 0.2, 0.9),
                        visitor,
                        stand: Point2::new(-2.0, -3.0),
                    }
                })
                .collect(),
        }
    }

    #[test]
    fn the_head_s_share_is_recovered() {
        let p = InverseParams::default();
        for share in [1.0, 0.9, 0.75, 0.6] {
            let found = head_gain(&[watching(share)], &p, true);
            assert!((found.gain - share).abs() < 0.026, "{share}: {found:?}");
            assert!(found.estimated && found.frames >= MIN_FRAMES, "{found:?}");
            assert!(found.cost_chosen <= found.cost_at_one);
        }
    }

    #[test]
    fn a_head_facing_the_trunk_tells_nothing_and_keeps_1() {
        // The visitor straight ahead all along: no frame is turned off the
        // trunk, so no share is estimated from them.
        let mut demo = watching(1.0);
        for f in &mut demo.frames {
            f.visitor = Point2::new(3.0, 0.0);
            f.head_yaw = 0.0;
        }
        let found = head_gain(&[demo], &InverseParams::default(), true);
        assert_eq!((found.gain, found.frames), (1.0, 0));
    }

    #[test]
    fn the_arm_s_side_is_where_the_hand_hangs_and_points_from() {
        let p = InverseParams::default();
        // The hand hanging 0.25 m to one side of a trunk turned 0.7 rad,
        // for the first half; then held up across the body (too near the
        // other shoulder to be aimed from it: no evidence).
        let demo = |hanging_left: f64| {
            let mut d = watching(1.0);
            for (i, f) in d.frames.iter_mut().enumerate() {
                f.body_yaw = 0.7;
                let (s, c) = f.body_yaw.sin_cos();
                let (left, z) = if i < 2000 {
                    (hanging_left, 0.8)
                } else {
                    (-0.4 * hanging_left.signum(), 1.35)
                };
                f.hand = Point3::new(0.1 * c - left * s, 0.1 * s + left * c, z);
            }
            d
        };
        let right = arm_side(&[demo(-0.25)], &p, true);
        assert_eq!(right.side, -1.0, "{right:?}");
        assert!(
            right.cost_right < 0.01 && right.cost_left > 5.0,
            "{right:?}"
        );
        assert_eq!(arm_side(&[demo(0.25)], &p, true).side, 1.0);
        // Never hanging: pointing at the stand, held still from the right
        // shoulder (0.2 m right of the trunk), tells the side by its aim.
        let mut pointing = watching(1.0);
        for f in &mut pointing.frames {
            let shoulder = Point2::new(0.0, -0.2);
            let u = (f.stand - shoulder).normalize();
            let hand = shoulder + u * 0.6;
            f.hand = Point3::new(hand.x, hand.y, 1.3);
        }
        let found = arm_side(&[pointing], &p, true);
        assert_eq!(found.side, -1.0, "{found:?}");
        // A hand that never hangs, waves or holds still aimed tells
        // nothing: the left arm, the prior.
        let mut moving = demo(-0.25);
        for (i, f) in moving.frames.iter_mut().enumerate() {
            f.hand.z = 1.35;
            f.hand.x += 0.1 * (i as f64 * 0.3).sin();
        }
        let found = arm_side(&[moving], &p, true);
        assert_eq!((found.side, found.frames), (1.0, 0), "{found:?}");
    }
}
