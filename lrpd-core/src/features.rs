//! Derived per-frame quantities of a demonstration: velocities, yaw rates,
//! bearings and distances to each target, the pointing direction of the arm
//! and the hand's motion relative to the body. The inverse models read
//! these; nothing here knows about primitives.

use crate::demo::{Demonstration, Frame};
use nalgebra::{Point2, Point3, Vector2, Vector3};

/// Left shoulder position in the body frame (metres: forward, left, up);
/// the right one mirrors it.
pub const SHOULDER_OFFSET: [f64; 3] = [0.0, 0.2, 1.4];

/// Half-width of the centred window used to differentiate positions, seconds.
pub const DERIVATIVE_WINDOW_S: f64 = 0.2;

/// Half-width of the centred window of [`FrameFeatures::head_yaw_rate`],
/// seconds: short, so that a gaze shift shows where it starts (a saccade
/// turns the head at 150–400 °/s; 1° of mocap noise over 0.1 s is 10 °/s).
pub const HEAD_RATE_WINDOW_S: f64 = 0.05;

/// Length of the sliding window over which hand oscillation energy is measured, seconds.
pub const WAVING_WINDOW_S: f64 = 0.6;

/// Length of the short window of [`FrameFeatures::hand_motion`], seconds
/// (half a period of a slow wave).
pub const MOTION_WINDOW_S: f64 = 0.3;

/// Length of the window over which the hand's sideways reversals are
/// counted, seconds: long enough to hold two periods of a slow (1.2 Hz) wave.
pub const DRIFT_WINDOW_S: f64 = 1.4;

/// How far ahead a waving hand's next sideways event must lie, seconds
/// ([`FrameFeatures::hand_waves_on`]): two events per period, so 0.42 s
/// apart at 1.2 Hz; a wave's last event is where it ends.
pub const WAVE_AHEAD_S: f64 = 0.5;

/// Length of the window before a frame over which
/// [`FrameFeatures::hand_amplitude`] averages the swing's amplitude,
/// seconds (more than half a period of a slow, 1.2 Hz, wave).
pub const FADE_WINDOW_S: f64 = 0.5;

/// Length of the window after a frame over which
/// [`FrameFeatures::hand_fading`] averages the amplitude *now*, seconds.
pub const FADE_NOW_S: f64 = 0.1;

/// Half-width of the short difference giving the hand's sideways speed for
/// the swing's amplitude, seconds.
pub const AMPLITUDE_DERIVATIVE_S: f64 = 0.03;

/// The wave frequency that turns the hand's sideways speed into an
/// amplitude (speed over 2π·f), Hz: the middle of people's 1.2–2 Hz. The
/// ratio [`FrameFeatures::hand_fading`] hardly depends on it (its
/// numerator and denominator scale alike).
pub const AMPLITUDE_WAVE_HZ: f64 = 1.6;

/// How far ahead [`FrameFeatures::yaw_ahead`] looks, seconds: a standing
/// person's stepping turn is minimum-jerk, and the first half second of a
/// large one (2–4 s at 60–120 °/s) turns the body only a few degrees.
pub const TURN_AHEAD_S: f64 = 1.0;

/// How far ahead [`FrameFeatures::velocity_ahead`] looks, seconds: long
/// enough that a braking walker who turns back (a reversal with a pause of
/// a second or so) is walking again by then, while one who stops still
/// stands.
pub const STOP_AHEAD_S: f64 = 2.0;

/// The sideways hand speed a reversal must cross in both directions, m/s
/// (well above the ~0.07 m/s a 1 cm mocap noise gives the differentiated
/// position, well below the 0.75–2.5 m/s of a wave's peak).
pub const REVERSAL_HYSTERESIS: f64 = 0.15;

/// Speed from which the body counts as walking, m/s (people stand below
/// ~0.1 m/s and walk at 0.6–1.4; 0.3 is where stepping turns become steering).
pub const WALKING_SPEED: f64 = 0.3;

/// Cosine of the largest angle between a walk and the bearing to a target
/// for the walk to count as toward it (40°).
pub const WALKED_TOWARD_COS: f64 = 0.766;

/// How long the direction of the last walk is remembered
/// ([`FrameFeatures::walked_toward`]), seconds.
pub const WALK_MEMORY_S: f64 = 20.0;

/// How long a person who has stood still since their last walk is still
/// taken to wait where it took them ([`FrameFeatures::waiting_for`]),
/// seconds: a demonstrator may wait at a meeting point for a minute.
pub const WAIT_MEMORY_S: f64 = 120.0;

/// How far a waiting person may drift over `WALK_MEMORY_S`, m (postural
/// sway and a shuffle, not a walk).
pub const WAIT_RADIUS: f64 = 0.3;

/// Wraps an angle to (-π, π].
#[inline]
pub fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    // Differences of two wrapped angles lie in (-2π, 2π]: one step suffices.
    if a > -PI && a <= PI {
        return a;
    }
    if a > PI && a <= 3.0 * PI {
        return a - TAU;
    }
    if a <= -PI && a > -3.0 * PI {
        return a + TAU;
    }
    let two_pi = TAU;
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
    /// Body acceleration (world frame), m/s²: the velocity's centred
    /// difference over ±`DERIVATIVE_WINDOW_S`.
    pub acceleration: Vector2<f64>,
    /// Body yaw rate, rad/s.
    pub yaw_rate: f64,
    /// How far the body turns over the next `TURN_AHEAD_S`, rad (wrapped;
    /// 0 at the recording's end): a step that has begun but barely shows.
    pub yaw_ahead: f64,
    /// The body's velocity `STOP_AHEAD_S` later (zero past the recording's
    /// end), m/s: whether a braking walker comes to rest or walks on.
    pub velocity_ahead: Vector2<f64>,
    /// Head heading (world frame).
    pub head_yaw: f64,
    /// Head yaw rate (world frame), rad/s: the centred difference over
    /// ±`HEAD_RATE_WINDOW_S` (a gaze shift under way).
    pub head_yaw_rate: f64,
    /// Positions of the targets (visitor, stand, intercept).
    pub targets: [Point2<f64>; 3],
    /// Shoulder-to-hand vector, world frame.
    pub arm: Vector3<f64>,
    /// Reversals of the hand's sideways (body-frame) velocity over the
    /// drift window (`DRIFT_WINDOW_S`, centred), with a hysteresis of
    /// `REVERSAL_HYSTERESIS`: a wave at `f` Hz gives about `2·f·1.4`
    /// (3.4 at 1.2 Hz, 5.6 at 2 Hz), raising, lowering or holding the arm
    /// at most one.
    pub hand_reversals: f64,
    /// RMS distance of the body-relative hand position from its mean over
    /// the waving window, m: ~1.5 cm of mocap noise for a still hand, about
    /// amplitude/√2 for a waving one.
    pub hand_spread: f64,
    /// The same over the short window `MOTION_WINDOW_S`: whether the hand
    /// moves *now* (a wave's end shows here 0.15 s after it, in the waving
    /// window 0.3 s and in the reversal count 0.4–0.7 s after).
    pub hand_motion: f64,
    /// The sideways swing's mean amplitude over the `FADE_WINDOW_S` before
    /// this frame, m. A frame's amplitude is the hand's distance from the
    /// centre of the waving window combined with its sideways speed over
    /// 2π·`AMPLITUDE_WAVE_HZ`: a sinusoid's amplitude whatever its phase,
    /// so it follows the envelope of a wave, not its swings.
    pub hand_amplitude: f64,
    /// The mean amplitude over the `FADE_NOW_S` from this frame over
    /// [`Self::hand_amplitude`]: about 1 while a wave goes on, falling as
    /// it fades out (a person who stops waving lets the swings die down
    /// over 0.3–0.6 s after deciding to, where a hand that simply stops
    /// keeps it near 1 until it stops). 1 where the recording ends within
    /// `FADE_NOW_S`.
    pub hand_fading: f64,
    /// Whether the hand's sideways velocity crosses the reversal threshold
    /// (`REVERSAL_HYSTERESIS`, either way) within the next `WAVE_AHEAD_S`
    /// (or the recording ends first): a wave goes on past this frame. The
    /// windows above reach both ways and outlast a wave's end by half
    /// their length; this marks the end at the last swing.
    pub hand_waves_on: bool,
    /// Bearing from the body to each target (cached for [`Self::bearing`]).
    pub bearings: [f64; 3],
    /// Distance from the body to each target.
    pub distances: [f64; 3],
    /// Rate at which each target's bearing from the body turns, rad/s
    /// (the target's velocity relative to the body, across the bearing,
    /// over the distance): how fast a target runs ahead of a standing
    /// person's heading (0 for a fixed point and a still body).
    pub bearing_rates: [f64; 3],
    /// Rate at which each target's distance from the body grows, m/s
    /// (the target's velocity relative to the body, along the bearing).
    pub distance_rates: [f64; 3],
    /// Horizontal bearing from the shoulder to each target.
    pub shoulder_bearings: [f64; 3],
    /// Horizontal direction of the shoulder→hand vector.
    pub arm_azimuth: f64,
    /// Horizontal length of the shoulder→hand vector, m.
    pub arm_reach: f64,
    /// Rate of change of the shoulder→hand vector (world frame), m/s: an
    /// arm on its way to a pose.
    pub arm_velocity: Vector3<f64>,

    /// The target the last walk went toward (bit `k` for target `k`): at
    /// the last frame (this one or earlier, at most `WALK_MEMORY_S` back)
    /// where the body walked at `WALKING_SPEED` or more with some target
    /// within 40° of its velocity, the best aligned one. Standing where a
    /// walk toward a target ended is still going toward it, even once a
    /// visitor walks on or past (the last steps, at a bearing that swings,
    /// aim at none).
    pub walked_toward: u8,
    /// The same beyond `WALK_MEMORY_S` (up to `WAIT_MEMORY_S`) for a
    /// person who has not moved more than `WAIT_RADIUS` over the last
    /// `WALK_MEMORY_S`: still waiting where the last walk took them
    /// (0 otherwise, and within `WALK_MEMORY_S`, where `walked_toward`
    /// holds the bit).
    pub waiting_for: u8,
}

impl FrameFeatures {
    /// Bearing from the body to target `i`.
    pub fn bearing(&self, i: usize) -> f64 {
        self.bearings.get(i).copied().unwrap_or(f64::NAN)
    }

    /// Distance from the body to target `i`.
    pub fn distance(&self, i: usize) -> f64 {
        self.distances.get(i).copied().unwrap_or(f64::NAN)
    }

    /// Bearing from the shoulder to target `i` (horizontal).
    pub fn shoulder_bearing(&self, i: usize) -> f64 {
        self.shoulder_bearings.get(i).copied().unwrap_or(f64::NAN)
    }
}

/// The gesturing arm's shoulder (`side` 1: the left, −1: the right), given
/// `(sin, cos)` of the body yaw.
fn shoulder_of(f: &Frame, (s, c): (f64, f64), side: f64) -> Point3<f64> {
    let [fx, ly, z] = SHOULDER_OFFSET;
    let ly = ly * side;
    Point3::new(f.body.x + c * fx - s * ly, f.body.y + s * fx + c * ly, z)
}

/// Hand position in the body frame (forward, left, up), relative to the body centre.
fn hand_in_body(f: &Frame, (s, c): (f64, f64)) -> Vector3<f64> {
    let dx = f.hand.x - f.body.x;
    let dy = f.hand.y - f.body.y;
    Vector3::new(c * dx + s * dy, -s * dx + c * dy, f.hand.z)
}

/// Computes the features of every frame. Derivatives use a centred
/// difference over ±`DERIVATIVE_WINDOW_S` (one-sided at the ends).
pub fn compute(demo: &Demonstration) -> Vec<FrameFeatures> {
    compute_range(demo, 0, demo.frames.len())
}

/// The features of frames `start..end` only (windows still reach outside
/// the range, as far as the recording goes), so a long recording can be
/// processed block by block in bounded memory. The window sums of a block
/// are taken from the block's own running sums, so they may differ from
/// [`compute`]'s in the last bits.
pub fn compute_range(demo: &Demonstration, start: usize, end: usize) -> Vec<FrameFeatures> {
    let mut out = Vec::new();
    compute_range_into(demo, start, end, &mut out, &mut FeatureScratch::default());
    out
}

/// Working buffers of [`compute_range_into`], kept between blocks so a
/// long recording is processed without allocating per block.
#[derive(Debug, Default, Clone)]
pub struct FeatureScratch {
    yaw_sc: Vec<(f64, f64)>,
    rel: Vec<Vector3<f64>>,
    pos: Vec<Vector3<f64>>,
    pos_sq: Vec<f64>,
    amplitude: Vec<f64>,
    reversals: Vec<u32>,
    alternations: Vec<u32>,
    next_event: Vec<usize>,
    /// The walk memory carried from one block to the next: the frame the
    /// next block must start at, and the last aimed walking frame before
    /// it with its target bit.
    walk: Option<(usize, Option<(usize, u8)>)>,
    vel: Vec<Vector2<f64>>,
    /// Per frame from the recording's first, the target bit its walk aims
    /// at (0: none), as far as blocks were computed in order: a later range
    /// (the detection's clean-up) reads its walk memory from here instead
    /// of recomputing up to `WALK_MEMORY_S` of velocities. Tagged with the
    /// recording (its first frame's address and length) and the stride
    /// (one entry per `stride`-th frame).
    aims: Vec<u8>,
    aims_of: (usize, usize, usize),
}

/// [`compute_range`] into `out` (cleared first), reusing `scratch`.
pub fn compute_range_into(
    demo: &Demonstration,
    start: usize,
    end: usize,
    out: &mut Vec<FrameFeatures>,
    scratch: &mut FeatureScratch,
) {
    compute_range_with::<true>(demo, start, end, 1, 1.0, out, scratch);
}

/// [`compute_range_into`], with the hand's window statistics
/// ([`FrameFeatures::hand_spread`], [`FrameFeatures::hand_motion`] and
/// [`FrameFeatures::hand_reversals`], [`FrameFeatures::hand_waves_on`])
/// only when `HAND` is set (one copy of the loop each, so the common one
/// is the same code): without them they are NaN (`hand_waves_on` true),
/// the range reads only the derivatives' few frames beyond
/// its ends instead of the windows' hundred or so, and every other feature
/// is the same, bit for bit (none depends on where the range starts).
///
/// `side` is the gesturing arm's side ([`crate::InverseParams::arm_side`]:
/// 1 the left shoulder, −1 the right): the arm's features are taken from
/// that shoulder.
///
/// With `stride` k > 1, only every k-th frame of the range (`start`, a
/// multiple of k, then `start + k`, ...) gets its features, each the same
/// as at stride 1 except for the walk memory, which is kept from those
/// frames alone; the windows still read every frame they cover.
pub(crate) fn compute_range_with<const HAND: bool>(
    demo: &Demonstration,
    start: usize,
    end: usize,
    stride: usize,
    side: f64,
    out: &mut Vec<FrameFeatures>,
    scratch: &mut FeatureScratch,
) {
    let hand = HAND;
    let stride = stride.max(1);
    out.clear();
    let frames = &demo.frames;
    let n = frames.len();
    let end = end.min(n);
    if start >= end {
        return;
    }
    let dt = demo.frame_step().unwrap_or(0.01);
    let half = ((DERIVATIVE_WINDOW_S / dt.max(1e-6)).round() as usize).max(1);
    let head_half = ((HEAD_RATE_WINDOW_S / dt.max(1e-6)).round() as usize).clamp(1, half);
    let w = ((WAVING_WINDOW_S / dt.max(1e-6)).round() as usize).max(2);
    let sw = ((MOTION_WINDOW_S / dt.max(1e-6)).round() as usize).max(2);
    let dw = ((DRIFT_WINDOW_S / dt.max(1e-6)).round() as usize).max(2);
    let fw = ((FADE_WINDOW_S / dt.max(1e-6)).round() as usize).clamp(2, dw / 2);
    let nw = ((FADE_NOW_S / dt.max(1e-6)).round() as usize).max(1);
    let turn_ahead = ((TURN_AHEAD_S / dt.max(1e-6)).round() as usize).max(1);
    let stop_ahead = ((STOP_AHEAD_S / dt.max(1e-6)).round() as usize).max(1);
    let ahead = ((WAVE_AHEAD_S / dt.max(1e-6)).round() as usize).clamp(1, dw / 2);
    // Frames lo..hi feed the sliding windows of start..end.
    // The reversal count of a frame reads velocities `half` further out.
    let halo = if hand {
        w.max(dw) / 2 + half + 2
    } else {
        half + 2
    };
    let lo = start.saturating_sub(halo);
    let hi = (end + halo).min(n);
    let FeatureScratch {
        yaw_sc,
        rel,
        pos,
        pos_sq,
        amplitude,
        reversals,
        alternations,
        next_event,
        walk,
        vel,
        aims,
        aims_of,
    } = scratch;
    let this = (frames.as_ptr() as usize, n, stride);
    if *aims_of != this {
        aims.clear();
        *aims_of = this;
    }
    let velocity_of = |i: usize| -> Vector2<f64> {
        let a = i.saturating_sub(half);
        let b = (i + half).min(n - 1);
        let span = (frames[b].t - frames[a].t).max(1e-9);
        if b > a {
            (frames[b].body - frames[a].body) / span
        } else {
            Vector2::zeros()
        }
    };
    let memory = ((WALK_MEMORY_S / dt.max(1e-6)).round() as usize).max(1);
    let wait_memory = ((WAIT_MEMORY_S / dt.max(1e-6)).round() as usize).max(memory);
    // The target a frame walking at `v` goes most directly toward, within 40°.
    let aimed_at = |j: usize, v: Vector2<f64>| -> Option<u8> {
        let speed_sq = v.norm_squared();
        if speed_sq < WALKING_SPEED * WALKING_SPEED {
            return None;
        }
        let g = &frames[j];
        let mut best = (WALKED_TOWARD_COS, None);
        for (k, t) in [g.visitor, g.stand, g.intercept()].iter().enumerate() {
            let to = t - g.body;
            let cos = v.dot(&to) / (speed_sq * to.norm_squared()).sqrt().max(1e-12);
            if cos >= best.0 {
                best = (cos, Some(1u8 << k));
            }
        }
        best.1
    };
    let aimed = |j: usize| aimed_at(j, velocity_of(j));
    // The last aimed walking frame before `start`: carried from the
    // previous block, or found by scanning the memory window.
    // Only every `stride`-th frame is one (see `stride` above); `aims`
    // holds one entry per such frame.
    let first_scan = start.saturating_sub(wait_memory).div_ceil(stride) * stride;
    let mut last_aim = match *walk {
        Some((next, last)) if next == start => last,
        _ if start.div_ceil(stride) <= aims.len() => (first_scan..start)
            .step_by(stride)
            .rev()
            .find_map(|j| (aims[j / stride] != 0).then(|| (j, aims[j / stride]))),
        _ => (first_scan..start)
            .step_by(stride)
            .rev()
            .find_map(|j| aimed(j).map(|bit| (j, bit))),
    };

    yaw_sc.clear();
    yaw_sc.extend(frames[lo..hi].iter().map(|f| f.body_yaw.sin_cos()));
    // Velocities of frames lo..hi, for the accelerations of start..end.
    vel.clear();
    vel.extend((lo..hi).map(velocity_of));
    if hand {
        rel.clear();
        rel.extend(
            frames[lo..hi]
                .iter()
                .zip(yaw_sc.iter())
                .map(|(f, sc)| hand_in_body(f, *sc)),
        );
        // Sliding-window hand statistics, centred, with running sums over
        // lo..hi (indices below are local to lo): O(frames).
        let m = rel.len();
        pos.clear();
        pos.resize(m + 1, Vector3::zeros());
        pos_sq.clear();
        pos_sq.resize(m + 1, 0.0);
        // The running sums in registers (the same additions as
        // `pos[i] + r`, without a round trip through memory per frame).
        let (mut sum, mut sum_sq) = (Vector3::zeros(), 0.0);
        for (i, r) in rel.iter().enumerate() {
            sum += r;
            sum_sq += r.norm_squared();
            pos[i + 1] = sum;
            pos_sq[i + 1] = sum_sq;
        }
        // Reversals of the sideways hand velocity: crossings of +h (from below)
        // and of −h (from above) are events; an event of the other sign than
        // the previous one is a reversal. A window counts the reversals among
        // its own events (the first event's predecessor lies outside), so the
        // count depends on the window's frames alone, whatever the block.
        let velocity_at = |j: usize| -> f64 {
            let g = lo + j;
            let (a, b) = (g.saturating_sub(half), (g + half).min(n - 1));
            if b > a && a >= lo && b < hi {
                (rel[b - lo].y - rel[a - lo].y) / ((b - a) as f64 * dt.max(1e-9))
            } else {
                0.0
            }
        };
        // The sideways swing's amplitude per frame (see
        // `FrameFeatures::hand_amplitude`), as a running sum.
        {
            let k = ((AMPLITUDE_DERIVATIVE_S / dt.max(1e-6)).round() as usize).max(1);
            // Speed over ω, per metre of the difference over 2k frames.
            let scale =
                1.0 / (std::f64::consts::TAU * AMPLITUDE_WAVE_HZ * 2.0 * k as f64 * dt.max(1e-9));
            let inv_w = 1.0 / (2 * (w / 2) + 1) as f64;
            let amplitude_at = |j: usize| -> f64 {
                let (a, b) = (j.saturating_sub(w / 2), (j + w / 2).min(m - 1));
                let centre = if b - a == 2 * (w / 2) {
                    (pos[b + 1].y - pos[a].y) * inv_w
                } else {
                    (pos[b + 1].y - pos[a].y) / (b - a + 1) as f64
                };
                let (p, q) = (j.saturating_sub(k), (j + k).min(m - 1));
                let swing = if q - p == 2 * k {
                    (rel[q].y - rel[p].y) * scale
                } else if q > p {
                    (rel[q].y - rel[p].y) * scale * (2 * k) as f64 / (q - p) as f64
                } else {
                    0.0
                };
                let off = rel[j].y - centre;
                (off * off + swing * swing).sqrt()
            };
            amplitude.clear();
            amplitude.resize(m + 1, 0.0);
            let mut total = 0.0;
            for j in 0..m {
                total += amplitude_at(j);
                amplitude[j + 1] = total;
            }
        }
        reversals.clear();
        reversals.resize(m + 1, 0);
        alternations.clear();
        alternations.resize(m, 0);
        let h = REVERSAL_HYSTERESIS;
        let mut previous = velocity_at(0);
        let mut last = 0i8;
        for j in 0..m {
            let v = velocity_at(j);
            let event = if j > 0 && v > h && previous <= h {
                1
            } else if j > 0 && v < -h && previous >= -h {
                -1
            } else {
                0
            };
            previous = v;
            let alt = u32::from(event != 0 && last != 0 && event != last);
            if event != 0 {
                last = event;
                // Marks an event (2) and whether it alternates (bit 0).
                alternations[j] = 2 | alt;
            }
            reversals[j + 1] = reversals[j] + alt;
        }
        // The first event at or after each frame.
        next_event.clear();
        next_event.resize(m + 1, usize::MAX);
        for j in (0..m).rev() {
            next_event[j] = if alternations[j] != 0 {
                j
            } else {
                next_event[j + 1]
            };
        }
    }
    out.reserve((end - start).div_ceil(stride));
    for i in (start..end).step_by(stride) {
        let a = i.saturating_sub(half);
        let b = (i + half).min(n - 1);
        let span = (frames[b].t - frames[a].t).max(1e-9);
        let (fa, fb) = (&frames[a], &frames[b]);
        let velocity = vel[i - lo];
        let acceleration = if b > a {
            (vel[b - lo] - vel[a - lo]) / span
        } else {
            Vector2::zeros()
        };
        let aim = aimed_at(i, velocity);
        if let Some(bit) = aim {
            last_aim = Some((i, bit));
        }
        if i / stride == aims.len() {
            aims.push(aim.unwrap_or(0));
        }
        let (walked_toward, waiting_for) = match last_aim {
            Some((j, bit)) if i - j <= memory => (bit, 0),
            Some((j, bit))
                if i - j <= wait_memory
                    && (frames[i].body - frames[i - memory].body).norm() <= WAIT_RADIUS =>
            {
                (0, bit)
            }
            _ => (0, 0),
        };
        let yaw_rate = if b > a {
            wrap(fb.body_yaw - fa.body_yaw) / span
        } else {
            0.0
        };
        let head_yaw_rate = {
            let (a, b) = (i.saturating_sub(head_half), (i + head_half).min(n - 1));
            if b > a {
                wrap(frames[b].head_yaw - frames[a].head_yaw)
                    / (frames[b].t - frames[a].t).max(1e-9)
            } else {
                0.0
            }
        };
        let f = &frames[i];
        let shoulder = shoulder_of(f, yaw_sc[i - lo], side);
        let targets = [f.visitor, f.stand, f.intercept()];
        let arm = f.hand - shoulder;
        let arm_velocity = if b > a {
            let arm_a = fa.hand - shoulder_of(fa, yaw_sc[a - lo], side);
            let arm_b = fb.hand - shoulder_of(fb, yaw_sc[b - lo], side);
            (arm_b - arm_a) / span
        } else {
            Vector3::zeros()
        };
        let mut bearings = [0.0; 3];
        let mut distances = [0.0; 3];
        let mut shoulder_bearings = [0.0; 3];
        let mut bearing_rates = [0.0; 3];
        let mut distance_rates = [0.0; 3];
        let moved = if b > a {
            [
                fb.visitor - fa.visitor,
                fb.stand - fa.stand,
                fb.intercept() - fa.intercept(),
            ]
        } else {
            [Vector2::zeros(); 3]
        };

        // The frame's seven angles (bearings, shoulder bearings, arm
        // azimuth) in one pass over lanes, which the compiler vectorizes.
        let (mut ys, mut xs) = ([0.0; 8], [1.0; 8]);
        for (k, t) in targets.iter().enumerate() {
            let v = t - f.body;
            (ys[k], xs[k]) = (v.y, v.x);
            distances[k] = v.norm();
            let rel = moved[k] / span - velocity;
            bearing_rates[k] = (v.x * rel.y - v.y * rel.x) / v.norm_squared().max(1e-6);
            distance_rates[k] = v.dot(&rel) / distances[k].max(1e-6);
            let w = t - Point2::new(shoulder.x, shoulder.y);
            (ys[3 + k], xs[3 + k]) = (w.y, w.x);
        }
        (ys[6], xs[6]) = (arm.y, arm.x);
        let angles = fast_atan2_lanes(ys, xs);
        bearings.copy_from_slice(&angles[..3]);
        shoulder_bearings.copy_from_slice(&angles[3..6]);
        // The hand statistics of the sliding windows (see above).
        let (hand_spread, hand_motion, hand_reversals, hand_fading, hand_amplitude) = if !hand {
            (f64::NAN, f64::NAN, f64::NAN, f64::NAN, f64::NAN)
        } else {
            // The mean amplitude over the frames a..=b (local to lo).
            let mean_amplitude =
                |a: usize, b: usize| (amplitude[b + 1] - amplitude[a]) / (b - a + 1) as f64;
            let li = i - lo;
            let behind = mean_amplitude((i.saturating_sub(fw) - lo).min(li), li);
            let now = mean_amplitude(li, (i + nw).min(n - 1) - lo);
            let fading = if i + nw < n {
                now / behind.max(1e-3)
            } else {
                1.0
            };
            // RMS distance from the mean over the centred window of `width`.
            let spread = |width: usize| {
                let a = i.saturating_sub(width / 2) - lo;
                let b = (i + width / 2).min(n - 1) - lo;
                let count = (b - a + 1) as f64;
                let mean = (pos[b + 1] - pos[a]) / count;
                let var = (pos_sq[b + 1] - pos_sq[a]) / count - mean.norm_squared();
                var.max(0.0).sqrt()
            };
            let (hand_spread, hand_motion) = (spread(w), spread(sw));
            let (a, b) = (i.saturating_sub(dw / 2) - lo, (i + dw / 2).min(n - 1) - lo);
            let mut count = reversals[b + 1] - reversals[a];
            if let Some(&f) = next_event.get(a) {
                if f <= b {
                    count -= alternations[f] & 1;
                }
            }
            (hand_spread, hand_motion, f64::from(count), fading, behind)
        };
        let yaw_ahead = frames
            .get(i + turn_ahead)
            .map_or(0.0, |g| wrap(g.body_yaw - f.body_yaw));
        let velocity_ahead = if i + stop_ahead < n {
            velocity_of(i + stop_ahead)
        } else {
            Vector2::zeros()
        };
        let hand_waves_on = !hand
            || i + ahead >= n
            || next_event
                .get(i + 1 - lo)
                .is_some_and(|&e| e <= i + ahead - lo);
        out.push(FrameFeatures {
            t: f.t,
            d: f.d(),
            body: f.body,
            body_yaw: f.body_yaw,
            velocity,
            acceleration,
            yaw_rate,
            yaw_ahead,
            velocity_ahead,
            head_yaw: f.head_yaw,
            head_yaw_rate,
            targets,
            arm,
            hand_reversals,
            hand_spread,
            hand_motion,
            hand_amplitude,
            hand_fading,
            hand_waves_on,
            bearings,
            distances,
            bearing_rates,
            distance_rates,
            shoulder_bearings,
            arm_azimuth: angles[6],
            arm_reach: (arm.x * arm.x + arm.y * arm.y).sqrt(),
            walked_toward,
            waiting_for,
            arm_velocity,
        });
    }
    *walk = Some((end, last_aim));
}

/// `atan2(y, x)` to within 2e-5 rad, several times faster than the libm
/// call (a minimax polynomial on [0, 1] plus octant reduction). The inverse
/// models' σ are a hundred times coarser.
#[inline]
pub fn fast_atan2(y: f64, x: f64) -> f64 {
    use std::f64::consts::PI;
    let (ax, ay) = (x.abs(), y.abs());
    let (num, den) = if ax >= ay { (ay, ax) } else { (ax, ay) };
    if den == 0.0 {
        return if x.is_sign_negative() && y == 0.0 {
            PI.copysign(y)
        } else {
            0.0f64.copysign(y)
        };
    }
    if !(num.is_finite() && den.is_finite()) {
        return y.atan2(x);
    }
    atan2_reduced(y, x, num / den, ay > ax)
}

/// The end of [`fast_atan2`] once the octant is reduced: `z` = the smaller
/// of |x| and |y| over the larger, `steep` when |y| > |x|.
#[inline(always)]
fn atan2_reduced(y: f64, x: f64, z: f64, steep: bool) -> f64 {
    use std::f64::consts::{FRAC_PI_2, PI};
    let z2 = z * z;
    // atan(z) on [0, 1] (Abramowitz & Stegun 4.4.49), error <= 1e-5.
    let a = z
        * (0.999_866_0
            + z2 * (-0.330_299_5 + z2 * (0.180_141_0 + z2 * (-0.085_133_0 + z2 * 0.020_835_1))));
    let mut a = a;
    if steep {
        a = FRAC_PI_2 - a;
    }
    if x < 0.0 {
        a = PI - a;
    }
    a.copysign(y)
}

/// [`fast_atan2`] of every lane, bit for bit: the common case branch-free
/// over all lanes (so it vectorizes), and the lanes again one by one when
/// one of them is a special case (a zero or non-finite operand).
#[inline(always)]
pub fn fast_atan2_lanes<const N: usize>(y: [f64; N], x: [f64; N]) -> [f64; N] {
    let mut out = [0.0; N];
    let mut special = false;
    for ((o, &y), &x) in out.iter_mut().zip(&y).zip(&x) {
        let (ax, ay) = (x.abs(), y.abs());
        let flat = ax >= ay;
        let num = if flat { ay } else { ax };
        let den = if flat { ax } else { ay };
        special |= den == 0.0 || !(num.is_finite() && den.is_finite());
        *o = atan2_reduced(y, x, num / den, ay > ax);
    }
    if special {
        for ((o, &y), &x) in out.iter_mut().zip(&y).zip(&x) {
            *o = fast_atan2(y, x);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_match_the_whole() {
        use crate::demo::{Demonstration, Frame};
        use nalgebra::{Point2, Point3};
        let demo = Demonstration {
            version: 1,
            source: String::new(),
            frames: (0..1000)
                .map(|i| {
                    let t = i as f64 * 0.01;
                    Frame {
                        t,
                        body: Point2::new(t.sin(), 0.3 * t),
                        body_yaw: wrap(0.7 * t),
                        head_yaw: wrap(-0.4 * t),
                        hand: Point3::new(0.2 * (9.0 * t).sin(), 0.3, 1.2 + 0.1 * t.cos()),
                        visitor: Point2::new(5.0 - 0.1 * t, 1.5),
                        stand: Point2::new(4.7, 2.7),
                    }
                })
                .collect(),
        };
        let whole = compute(&demo);
        let mut blocks = Vec::new();
        for start in (0..1000).step_by(97) {
            blocks.extend(compute_range(&demo, start, start + 97));
        }
        assert_eq!(whole.len(), blocks.len());
        for (a, b) in whole.iter().zip(&blocks) {
            assert_eq!(
                (a.t, a.d, a.velocity, a.yaw_rate),
                (b.t, b.d, b.velocity, b.yaw_rate)
            );
            assert!((a.hand_spread - b.hand_spread).abs() < 1e-9);
            assert!((a.hand_reversals - b.hand_reversals).abs() < 1e-9);
            assert!((a.hand_amplitude - b.hand_amplitude).abs() < 1e-9);
            assert!((a.hand_fading - b.hand_fading).abs() < 1e-9);
        }
    }

    /// A walk toward the stand, a stop and a wave, at 100 Hz, the hand
    /// `ahead` m ahead of the body.
    fn walk_stop_wave(ahead: f64) -> Demonstration {
        Demonstration {
            version: 1,
            source: String::new(),
            frames: (0..1500)
                .map(|i| {
                    let t = i as f64 * 0.01;
                    Frame {
                        t,
                        body: Point2::new(0.8 * t.min(4.0), 2.0),
                        body_yaw: 0.1 * t.sin(),
                        head_yaw: wrap(0.5 - 0.05 * t),
                        hand: Point3::new(
                            0.8 * t.min(4.0) + ahead,
                            2.2 + 0.2 * (9.0 * t).sin(),
                            1.5,
                        ),
                        visitor: Point2::new(9.0 - 0.5 * t, 1.0),
                        stand: Point2::new(4.7, 2.7),
                    }
                })
                .collect(),
        }
    }

    #[test]
    fn the_right_arm_read_from_the_right_shoulder_is_the_left_from_the_left() {
        // A wave with the left hand, and the same hand moved 0.4 m across
        // the trunk: read from the right shoulder (side -1), the arm's
        // pose, reach and motion are the left arm's from the left
        // shoulder (the bearings from the shoulder to the targets are the
        // right shoulder's own).
        let left = walk_stop_wave(0.3);
        let mut right = left.clone();
        for f in &mut right.frames {
            let (s, c) = f.body_yaw.sin_cos();
            f.hand.x += s * 2.0 * SHOULDER_OFFSET[1];
            f.hand.y -= c * 2.0 * SHOULDER_OFFSET[1];
        }
        let mut scratch = FeatureScratch::default();
        let (mut a, mut b) = (Vec::new(), Vec::new());
        compute_range_with::<true>(&left, 0, 1500, 1, 1.0, &mut a, &mut scratch);
        let mut scratch = FeatureScratch::default();
        compute_range_with::<true>(&right, 0, 1500, 1, -1.0, &mut b, &mut scratch);
        for (i, (x, y)) in a.iter().zip(&b).enumerate() {
            assert!((x.arm - y.arm).norm() < 1e-9, "{i}");
            assert!((x.arm_azimuth - y.arm_azimuth).abs() < 1e-9, "{i}");
            assert!((x.arm_reach - y.arm_reach).abs() < 1e-9, "{i}");
            assert!((x.hand_spread - y.hand_spread).abs() < 1e-9, "{i}");
            assert!((x.hand_reversals - y.hand_reversals).abs() < 1e-9, "{i}");
        }
    }

    #[test]
    fn a_stride_gives_every_kth_frame_of_the_whole() {
        let demo = walk_stop_wave(0.0);
        let whole = compute(&demo);
        for every in [2, 3] {
            let mut scratch = FeatureScratch::default();
            let (mut block, mut strided) = (Vec::new(), Vec::new());
            // In blocks, as the detection reads them (each a multiple of
            // the stride), then one range again from the cache of aims.
            for start in (0..1500).step_by(96) {
                compute_range_with::<true>(
                    &demo,
                    start,
                    start + 96,
                    every,
                    1.0,
                    &mut block,
                    &mut scratch,
                );
                strided.extend_from_slice(&block);
            }
            let expected: Vec<&FrameFeatures> = whole.iter().step_by(every).collect();
            assert_eq!(strided.len(), expected.len());
            for (a, b) in expected.iter().zip(&strided) {
                assert_eq!(
                    (a.t, a.velocity, a.yaw_rate, a.bearings),
                    (b.t, b.velocity, b.yaw_rate, b.bearings)
                );
                assert_eq!(
                    (a.walked_toward, a.waiting_for),
                    (b.walked_toward, b.waiting_for),
                    "t {}",
                    a.t
                );
                assert!((a.hand_spread - b.hand_spread).abs() < 1e-9);
                assert!((a.hand_reversals - b.hand_reversals).abs() < 1e-9);
            }
            compute_range_with::<true>(&demo, 600, 900, every, 1.0, &mut block, &mut scratch);
            let again: Vec<&FrameFeatures> = whole[600..900].iter().step_by(every).collect();
            assert_eq!(block.len(), again.len());
            for (a, b) in again.iter().zip(&block) {
                assert_eq!(
                    (a.t, a.walked_toward, a.waiting_for),
                    (b.t, b.walked_toward, b.waiting_for)
                );
            }
        }
    }

    #[test]
    fn fast_atan2_is_accurate() {
        let mut worst = 0.0f64;
        for i in 0..2000 {
            for j in 0..50 {
                let a = i as f64 * std::f64::consts::TAU / 2000.0;
                let r = 0.001 + j as f64 * 0.7;
                let (y, x) = (r * a.sin(), r * a.cos());
                worst = worst.max(wrap(fast_atan2(y, x) - y.atan2(x)).abs());
            }
        }
        assert!(worst < 2e-5, "{worst}");
        assert_eq!(fast_atan2(0.0, -1.0), std::f64::consts::PI);
        assert_eq!(fast_atan2(0.0, 0.0), 0.0);
    }

    #[test]
    fn fast_atan2_lanes_match_one_by_one() {
        let values = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.3,
            -2.5,
            1e-300,
            7.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        let mut pairs = Vec::new();
        for &y in &values {
            for &x in &values {
                pairs.push((y, x));
            }
        }
        for i in 0..2000 {
            let a = i as f64 * 0.0137;
            pairs.push(((3.0 * a).sin() * a, (1.7 * a).cos()));
        }
        for chunk in pairs.chunks(8) {
            let (mut ys, mut xs) = ([0.0; 8], [1.0; 8]);
            for (i, &(y, x)) in chunk.iter().enumerate() {
                (ys[i], xs[i]) = (y, x);
            }
            let lanes = fast_atan2_lanes(ys, xs);
            for i in 0..8 {
                assert_eq!(
                    lanes[i].to_bits(),
                    fast_atan2(ys[i], xs[i]).to_bits(),
                    "{} {}",
                    ys[i],
                    xs[i]
                );
            }
        }
    }

    #[test]
    fn wrap_range() {
        assert!((wrap(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
        assert!((wrap(-0.5) + 0.5).abs() < 1e-12);
        assert!((wrap(7.0) - (7.0 - std::f64::consts::TAU)).abs() < 1e-12);
    }
}
