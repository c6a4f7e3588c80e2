//! Shared by the demonstration file tests: random demonstrations that every
//! writer must round-trip exactly, and their values as bits.

use std::f64::consts::PI;

use lrpd_core::demo::{flat_values, Demonstration, Frame};
use nalgebra::{Point2, Point3};
use proptest::prelude::*;

/// Any finite f64, including subnormals, huge values and -0.0.
pub fn finite() -> impl Strategy<Value = f64> {
    any::<f64>().prop_filter("finite", |v| v.is_finite())
}

fn yaw() -> impl Strategy<Value = f64> {
    (-PI..=PI).prop_filter("in (-pi, pi]", |v| *v > -PI)
}

/// Demonstrations of 2 to 30 frames with time stamps drawn from `times`.
pub fn demonstrations(times: impl Strategy<Value = f64>) -> impl Strategy<Value = Demonstration> {
    let frame = (
        (finite(), finite()),
        yaw(),
        yaw(),
        (finite(), finite(), finite()),
        (finite(), finite()),
        (finite(), finite()),
    );
    (
        prop::collection::vec(times, 2..30),
        prop::collection::vec(frame, 30),
        ".*",
    )
        .prop_filter_map("two distinct times", |(mut times, frames, source)| {
            times.sort_by(f64::total_cmp);
            times.dedup_by(|a, b| a == b);
            if times.len() < 2 {
                return None;
            }
            let frames = times
                .iter()
                .zip(frames)
                .map(|(&t, (b, by, hy, h, v, s))| Frame {
                    t,
                    body: Point2::new(b.0, b.1),
                    body_yaw: by,
                    head_yaw: hy,
                    hand: Point3::new(h.0, h.1, h.2),
                    visitor: Point2::new(v.0, v.1),
                    stand: Point2::new(s.0, s.1),
                })
                .collect();
            Some(Demonstration {
                version: 1,
                source,
                frames,
            })
        })
}

/// Every value of every frame, as bits.
pub fn bits(d: &Demonstration) -> Vec<u64> {
    d.frames
        .iter()
        .flat_map(|f| flat_values(f).map(f64::to_bits))
        .collect()
}
