//! What the learner reads off the demonstrations before decoding them:
//! the head's share of the gaze ([`InverseParams::head_gain`]).
//!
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
//! (the prior). Linear in the frames, a few per cent of a learn.

use crate::demo::Demonstration;
use crate::features::{compute_range_with, wrap, FeatureScratch, FrameFeatures};
use crate::inverse::{look_at_fixation, InverseParams};
use crate::report::HeadGain;
use crate::vocabulary::Target;

/// The shares tried, from 1 (the head turns all the way) down to 0.5.
pub(crate) const HEAD_GAINS: [f64; 11] =
    [1.0, 0.95, 0.9, 0.85, 0.8, 0.75, 0.7, 0.65, 0.6, 0.55, 0.5];

/// A frame counts only where the head is turned at least this far from
/// the trunk, rad (10°): nearer, every share reads nearly the same gaze.
pub const INFORMATIVE_OFFSET: f64 = 0.175;

/// The fraction of share 1's cost by which another share must beat it.
pub const GAIN_MARGIN: f64 = 0.2;

/// Fewest informative frames (at 10 Hz: 2 s) for a share other than 1.
const MIN_FRAMES: usize = 20;

/// The rate the frames are read at, Hz.
const RATE_HZ: f64 = 10.0;

/// At most this many frames are read of one demonstration (10 minutes at
/// 10 Hz): a longer one is read at a lower rate, evenly.
const MAX_READ: usize = 6000;

/// Estimates the head's share of the gaze from `demos` (see the module
/// documentation), the other constants `params`'.
pub(crate) fn head_gain(demos: &[Demonstration], params: &InverseParams) -> HeadGain {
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
        let step = (demo.frames[n - 1].t - demo.frames[0].t) / (n as f64 - 1.0);
        let every = if step > 0.0 && step.is_finite() {
            ((1.0 / (RATE_HZ * step)).round() as usize).clamp(1, 1000)
        } else {
            1
        }
        .max(n.div_ceil(MAX_READ));
        let span = crate::activation::BLOCK_FRAMES * every;
        for start in (0..n).step_by(span) {
            compute_range_with::<false>(demo, start, start + span, every, &mut block, &mut scratch);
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
            let found = head_gain(&[watching(share)], &p);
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
        let found = head_gain(&[demo], &InverseParams::default());
        assert_eq!((found.gain, found.frames), (1.0, 0));
    }
}
