//! The in-memory demonstration: one recording of a demonstrator, a visitor and a stand.
//!
//! All positions are metres and all angles radians, in one fixed world frame
//! (x forward along the corridor, y to the left, z up). Angles are
//! counter-clockwise from +x, wrapped to (-π, π].

use nalgebra::{Point2, Point3};
use serde::{Deserialize, Serialize};

/// Version of the demonstration schema written by this crate.
pub const SCHEMA_VERSION: u32 = 1;

/// One time step of a demonstration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Frame {
    /// Time stamp, seconds, strictly increasing along a demonstration.
    pub t: f64,
    /// Demonstrator's body position on the floor.
    pub body: Point2<f64>,
    /// Demonstrator's body heading (world frame).
    pub body_yaw: f64,
    /// Demonstrator's head heading (world frame, not relative to the body).
    pub head_yaw: f64,
    /// Demonstrator's left hand (world frame, z above the floor).
    pub hand: Point3<f64>,
    /// Visitor position on the floor.
    pub visitor: Point2<f64>,
    /// Stand position on the floor.
    pub stand: Point2<f64>,
}

/// A whole recording: frames in time order plus where it came from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Demonstration {
    /// Schema version (see [`SCHEMA_VERSION`]).
    pub version: u32,
    /// Free-form origin ("sim seed 7", a file name, ...).
    pub source: String,
    /// The frames, strictly increasing in `t`.
    pub frames: Vec<Frame>,
}

impl Demonstration {
    /// The mean frame step, s: the recording's span over its frames less
    /// one (`None` with fewer than two frames).
    pub fn frame_step(&self) -> Option<f64> {
        match (self.frames.first(), self.frames.last()) {
            (Some(a), Some(b)) if self.frames.len() > 1 => {
                Some((b.t - a.t) / (self.frames.len() as f64 - 1.0))
            }
            _ => None,
        }
    }
}

/// Where the virtual `intercept` target sits relative to the stand (metres,
/// world frame): a fixed point in front of the stand, toward the corridor.
pub const INTERCEPT_OFFSET: [f64; 2] = [-0.7, -0.7];

impl Frame {
    /// The `intercept` target: the fixed point in front of the stand.
    pub fn intercept(&self) -> Point2<f64> {
        Point2::new(
            self.stand.x + INTERCEPT_OFFSET[0],
            self.stand.y + INTERCEPT_OFFSET[1],
        )
    }

    /// The paper's feature `d`: distance from the visitor to the stand, metres.
    pub fn d(&self) -> f64 {
        nalgebra::distance(&self.visitor, &self.stand)
    }
}
