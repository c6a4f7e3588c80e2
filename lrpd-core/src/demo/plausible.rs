//! Plausibility of a demonstration for the stand scenario: checks that what
//! parsed is a recording of people, not garbage that happens to parse.
//!
//! [`check_plausible`] refuses (with the frame and column where it applies):
//!
//! | check | limit ([`Plausibility::default`]) |
//! |---|---|
//! | every position (body, hand, visitor, stand) within the scene's scale | \|x\|, \|y\|, \|z\| ≤ 1 000 m |
//! | the visitor moves | path length ≥ 0.5 m |
//! | `d` (visitor–stand distance) spans a range | max − min ≥ 0.5 m |
//! | people move at physically possible speeds (visitor and demonstrator, measured over ≥ 0.2 s so mocap noise does not count) | ≤ 5 m/s |
//!
//! A frame-to-frame jump (a dropout written as zeros instead of an empty
//! cell, a unit mix-up) fails the speed check. The limits are generous on
//! purpose: a person walks at 0.3–1.5 m/s, runs at up to ~5 m/s, and a
//! stand scene spans tens of metres; the project's simulated demonstrations
//! are far inside them.

use super::error::{DemoError, Location, Row};
use super::frame::Demonstration;

/// The limits of [`check_plausible`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plausibility {
    /// Largest absolute coordinate, metres.
    pub max_coordinate: f64,
    /// Shortest total path of the visitor, metres.
    pub min_visitor_travel: f64,
    /// Smallest range of `d`, metres.
    pub min_d_range: f64,
    /// Fastest speed of a person, m/s.
    pub max_speed: f64,
    /// Shortest time over which a speed is measured, s.
    pub speed_window: f64,
}

impl Default for Plausibility {
    fn default() -> Self {
        Plausibility {
            max_coordinate: 1000.0,
            min_visitor_travel: 0.5,
            min_d_range: 0.5,
            max_speed: 5.0,
            speed_window: 0.2,
        }
    }
}

fn implausible(row: Option<Row>, column: Option<&str>, message: String) -> DemoError {
    DemoError::Implausible {
        loc: Box::new(Location {
            row,
            column: column.map(str::to_string),
            ..Location::none()
        }),
        message,
    }
}

/// Checks `demo` against the default limits (see the module documentation).
/// Rows in errors are 0-based frame indices.
pub fn check_plausible(demo: &Demonstration) -> Result<(), DemoError> {
    check_plausible_with(demo, &Plausibility::default())
}

/// Checks `demo` against `limits`.
pub fn check_plausible_with(demo: &Demonstration, limits: &Plausibility) -> Result<(), DemoError> {
    let frames = &demo.frames;
    for (i, f) in frames.iter().enumerate() {
        let cells = [
            ("body_x", f.body.x),
            ("body_y", f.body.y),
            ("hand_x", f.hand.x),
            ("hand_y", f.hand.y),
            ("hand_z", f.hand.z),
            ("visitor_x", f.visitor.x),
            ("visitor_y", f.visitor.y),
            ("stand_x", f.stand.x),
            ("stand_y", f.stand.y),
        ];
        for (name, v) in cells {
            if v.is_nan() || v.abs() > limits.max_coordinate {
                return Err(implausible(
                    Some(Row::Frame(i)),
                    Some(name),
                    format!(
                        "{v} m is outside the scene (positions must lie within ±{} m)",
                        limits.max_coordinate
                    ),
                ));
            }
        }
    }
    let travel: f64 = frames
        .windows(2)
        .map(|w| nalgebra::distance(&w[0].visitor, &w[1].visitor))
        .sum();
    if travel.is_nan() || travel < limits.min_visitor_travel {
        return Err(implausible(
            None,
            Some("visitor_x"),
            format!(
                "the visitor does not move: {travel:.3} m in total over {} frames (at least {} m); nothing can be learned from a still visitor",
                frames.len(),
                limits.min_visitor_travel
            ),
        ));
    }
    let (lo, hi) = frames
        .iter()
        .map(|f| f.d())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), d| {
            (lo.min(d), hi.max(d))
        });
    if (hi - lo).is_nan() || hi - lo < limits.min_d_range {
        return Err(implausible(
            None,
            None,
            format!(
                "d (visitor to stand) only spans [{lo:.3}, {hi:.3}] m: at least {} m of range is needed to learn conditions on it",
                limits.min_d_range
            ),
        ));
    }
    for (who, column, pos) in [
        (
            "visitor",
            "visitor_x",
            (|f: &super::Frame| f.visitor) as fn(&super::Frame) -> _,
        ),
        ("demonstrator", "body_x", |f: &super::Frame| f.body),
    ] {
        // Two pointers: frame j is the first at least `speed_window` after i.
        let mut j = 0;
        for i in 0..frames.len() {
            j = j.max(i + 1);
            while j < frames.len() && frames[j].t - frames[i].t < limits.speed_window {
                j += 1;
            }
            let Some(fj) = frames
                .get(j)
                .or_else(|| (i + 1 < frames.len()).then(|| &frames[frames.len() - 1]))
            else {
                break;
            };
            let dt = fj.t - frames[i].t;
            if dt <= 0.0 {
                continue;
            }
            let dist = nalgebra::distance(&pos(&frames[i]), &pos(fj));
            let speed = dist / dt;
            // Over a window shorter than `speed_window` (the end of the
            // recording), allow the distance a person covers in the window.
            let allowed = limits.max_speed * dt.max(limits.speed_window);
            if dist > allowed {
                // Point at the largest single step inside the window.
                let last = j.min(frames.len() - 1);
                let k = (i..last)
                    .max_by(|&a, &b| {
                        let step =
                            |k: usize| nalgebra::distance(&pos(&frames[k]), &pos(&frames[k + 1]));
                        step(a).total_cmp(&step(b))
                    })
                    .unwrap_or(i);
                return Err(implausible(
                    Some(Row::Frame(k + 1)),
                    Some(column),
                    format!(
                        "the {who} moves {dist:.2} m in {dt:.3} s ({speed:.1} m/s; a person moves at most {} m/s): a jump in the data after frame {k}, such as a dropout written as 0 instead of an empty cell?",
                        limits.max_speed
                    ),
                ));
            }
        }
    }
    Ok(())
}
