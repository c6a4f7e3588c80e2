//! Derived per-frame quantities of a demonstration: velocities, yaw rates,
//! bearings and distances to each target, the pointing direction of the arm
//! and the hand's motion relative to the body. The inverse models read
//! these; nothing here knows about primitives.

use crate::demo::{Demonstration, Frame};
use nalgebra::{Point2, Point3, Vector2, Vector3};

/// Left shoulder position in the body frame (metres: forward, left, up).
pub const SHOULDER_OFFSET: [f64; 3] = [0.0, 0.2, 1.4];

/// The targets the Pepper library tracks, in library order.
pub const TARGETS: [&str; 3] = ["visitor", "stand", "intercept"];

/// Half-width of the centred window used to differentiate positions, seconds.
pub const DERIVATIVE_WINDOW_S: f64 = 0.1;

/// Length of the sliding window over which hand oscillation energy is measured, seconds.
pub const WAVING_WINDOW_S: f64 = 0.6;

/// Wraps an angle to (-π, π].
pub fn wrap(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut x = a % two_pi;
    if x <= -std::f64::consts::PI {
        x += two_pi;
    } else if x > std::f64::consts::PI {
        x -= two_pi;
    }
    x
}

/// Everything derived about one frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameFeatures {
    /// Time, seconds.
    pub t: f64,
    /// The paper's `d`: visitor–stand distance, metres.
    pub d: f64,
    /// Body position.
    pub body: Point2<f64>,
    /// Body heading.
    pub body_yaw: f64,
    /// Body velocity (world frame), m/s.
    pub velocity: Vector2<f64>,
    /// Body yaw rate, rad/s.
    pub yaw_rate: f64,
    /// Head heading (world frame).
    pub head_yaw: f64,
    /// Positions of the targets (visitor, stand, intercept).
    pub targets: [Point2<f64>; 3],
    /// Left shoulder, world frame.
    pub shoulder: Point3<f64>,
    /// Shoulder-to-hand vector, world frame.
    pub arm: Vector3<f64>,
    /// Hand velocity relative to the body (in the body frame), m/s.
    pub hand_rel_velocity: Vector3<f64>,
    /// RMS of the hand's body-relative speed over the waving window, m/s.
    pub hand_rms_speed: f64,
    /// Mean body-relative hand displacement over the waving window per
    /// second (drift), m/s: separates steady arm motion from oscillation.
    pub hand_drift_speed: f64,
    /// RMS distance of the body-relative hand position from its mean over
    /// the waving window, m: ~1.5 cm of mocap noise for a still hand, about
    /// amplitude/√2 for a waving one.
    pub hand_spread: f64,
}

impl FrameFeatures {
    /// Bearing from the body to target `i`.
    pub fn bearing(&self, i: usize) -> f64 {
        let v = self.targets[i] - self.body;
        v.y.atan2(v.x)
    }

    /// Distance from the body to target `i`.
    pub fn distance(&self, i: usize) -> f64 {
        nalgebra::distance(&self.targets[i], &self.body)
    }

    /// Bearing from the shoulder to target `i` (horizontal).
    pub fn shoulder_bearing(&self, i: usize) -> f64 {
        let v = self.targets[i] - Point2::new(self.shoulder.x, self.shoulder.y);
        v.y.atan2(v.x)
    }
}

fn shoulder_of(f: &Frame) -> Point3<f64> {
    let (s, c) = f.body_yaw.sin_cos();
    let [fx, ly, z] = SHOULDER_OFFSET;
    Point3::new(f.body.x + c * fx - s * ly, f.body.y + s * fx + c * ly, z)
}

/// Hand position in the body frame (forward, left, up), relative to the body centre.
fn hand_in_body(f: &Frame) -> Vector3<f64> {
    let (s, c) = f.body_yaw.sin_cos();
    let dx = f.hand.x - f.body.x;
    let dy = f.hand.y - f.body.y;
    Vector3::new(c * dx + s * dy, -s * dx + c * dy, f.hand.z)
}

/// Computes the features of every frame. Derivatives use a centred
/// difference over ±[`DERIVATIVE_WINDOW_S`] (one-sided at the ends).
pub fn compute(demo: &Demonstration) -> Vec<FrameFeatures> {
    let frames = &demo.frames;
    let n = frames.len();
    if n == 0 {
        return Vec::new();
    }
    let dt = if n > 1 {
        (frames[n - 1].t - frames[0].t) / (n as f64 - 1.0)
    } else {
        0.01
    };
    let half = ((DERIVATIVE_WINDOW_S / dt.max(1e-6)).round() as usize).max(1);
    let rel: Vec<Vector3<f64>> = frames.iter().map(hand_in_body).collect();
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let a = i.saturating_sub(half);
        let b = (i + half).min(n - 1);
        let span = (frames[b].t - frames[a].t).max(1e-9);
        let (fa, fb) = (&frames[a], &frames[b]);
        let velocity = if b > a {
            (fb.body - fa.body) / span
        } else {
            Vector2::zeros()
        };
        let yaw_rate = if b > a {
            wrap(fb.body_yaw - fa.body_yaw) / span
        } else {
            0.0
        };
        let hand_rel_velocity = if b > a {
            (rel[b] - rel[a]) / span
        } else {
            Vector3::zeros()
        };
        let f = &frames[i];
        let shoulder = shoulder_of(f);
        out.push(FrameFeatures {
            t: f.t,
            d: f.d(),
            body: f.body,
            body_yaw: f.body_yaw,
            velocity,
            yaw_rate,
            head_yaw: f.head_yaw,
            targets: [f.visitor, f.stand, f.intercept()],
            shoulder,
            arm: f.hand - shoulder,
            hand_rel_velocity,
            hand_rms_speed: 0.0,
            hand_drift_speed: 0.0,
            hand_spread: 0.0,
        });
    }
    // Sliding-window hand statistics, centred, with prefix sums: O(n).
    let w = ((WAVING_WINDOW_S / dt.max(1e-6)).round() as usize).max(2);
    let mut sq = vec![0.0; n + 1];
    let mut pos = vec![Vector3::zeros(); n + 1];
    let mut pos_sq = vec![0.0; n + 1];
    for (i, (f, r)) in out.iter().zip(&rel).enumerate() {
        sq[i + 1] = sq[i] + f.hand_rel_velocity.norm_squared();
        pos[i + 1] = pos[i] + r;
        pos_sq[i + 1] = pos_sq[i] + r.norm_squared();
    }
    for (i, o) in out.iter_mut().enumerate() {
        let a = i.saturating_sub(w / 2);
        let b = (i + w / 2).min(n - 1);
        let count = (b - a + 1) as f64;
        o.hand_rms_speed = ((sq[b + 1] - sq[a]) / count).sqrt();
        let mean = (pos[b + 1] - pos[a]) / count;
        let var = (pos_sq[b + 1] - pos_sq[a]) / count - mean.norm_squared();
        o.hand_spread = var.max(0.0).sqrt();
        let span = (frames[b].t - frames[a].t).max(1e-9);
        o.hand_drift_speed = if b > a {
            (rel[b] - rel[a]).norm() / span
        } else {
            0.0
        };
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_range() {
        assert!((wrap(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
        assert!((wrap(-0.5) + 0.5).abs() < 1e-12);
        assert!((wrap(7.0) - (7.0 - std::f64::consts::TAU)).abs() < 1e-12);
    }
}
