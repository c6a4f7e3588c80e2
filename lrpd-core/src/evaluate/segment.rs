//! The default evaluation: one **parsimonious segmentation** of `d` per
//! resource. Instead of a majority vote per association and per bin (the
//! paper's intervals, [`super::IntervalClassifier`]), every resource's
//! decoded activations are explained jointly by the simplest labelling of
//! `d` that fits them nearly as well as the best one.
//!
//! # The criterion
//!
//! `d` (delayed by the resource's reaction delay) is cut into bins of
//! [`SegmentParams::bin`]. A labelling gives every bin one of the
//! resource's states (an association, or *idle*: no statement). Its cost, in
//! seconds of demonstration, is
//!
//! ```text
//! cost = Σ_frames mismatch(frame, label of its bin)
//!      + switch_cost_s × (number of segments − 1)
//!      + statement_cost_s × (number of associations used)
//! ```
//!
//! with `mismatch` 0 where the decoded state is the label, `alias_cost`
//! where the label's association explains the frame within
//! [`ALIAS_NATS`] of the best one (the emission mask of detection; for the
//! arm, 0 once it has done so for the whole decoded run for more than
//! [`SegmentParams::arm_alias_run_s`], see `settled_aliases`), 1
//! otherwise (0 too for a state exactly tied with the decoded one where
//! the decoder switched between them, see `tied_switches`), and
//! `1 + reject_cost` where the frame rejects the label
//! outright (its emission more than
//! [`REJECT_NATS`](crate::activation::REJECT_NATS) below the best; idle
//! where an association explains the frame clearly, or where the resource
//! moves: a brief but unmistakable activation such as a short wave
//! outweighs its segment's price). A frame decoded idle while the resource
//! moves counts for its best association as an alias
//! ([`Evidence::fallback`]). Each is times the frame's duration; plus
//! `branch_cost` where the
//! label's target is none of the targets the other resources are decoded
//! with at that frame (body, head and arm usually share one), where the
//! frame is decoded with a stop (or idle) or one of its candidates (the
//! decoded state and its aliases) has one of those targets: branch
//! consistency chooses among explanations, and never argues for an aliased
//! stop against a decoded target no other resource has. Segments are
//! at least `min_width` wide. A bin's frames weigh together at most
//! `bin_cap_s` seconds (scaled down alike): a visitor who stands still
//! puts many frames in one bin, one situation seen many times, which must
//! not outweigh the transitions a walking visitor shows once. It is a
//! description-length trade-off: a
//! segment or a statement is worth keeping only when it explains more than
//! its price of demonstration time, so a few mislabelled frames never make
//! an interval, two aliased targets never alternate (the persistent one is
//! cheaper, and the frames where they differ decide), and bins no frame
//! fell in take their neighbours' label (gap filling).
//!
//! The minimum is found exactly by dynamic programming over (bin, label,
//! run length capped at the minimum width): O(bins × labels² × width).
//! Statements are then dropped greedily while dropping one costs less than
//! `statement_cost_s`. Then an idle stretch narrower than
//! [`SegmentParams::switch_gap`] between two associations is the switch
//! from one to the other, and is split between them; so is a third
//! target's stretch that narrow between two other targets (the gaze, the
//! trunk or the arm sweeping across it on the way). Last, a switch
//! between two associations goes to the middle of the stretch of `d`
//! where either explains the frames ([`SegmentParams::switch_share`]):
//! where the demonstration cannot tell when one became the other, the
//! middle is the smallest worst-case error.
//!
//! # The reaction delay
//!
//! Each resource's delay is the lag `L` in `[0, max_delay_s]` (steps of
//! `delay_step_s`) whose delayed `d(t − L)` the resource's activations are
//! the cleanest function of: the lowest segmentation cost, plus the prior
//! `delay_prior_weight × (L − delay_prior_s)²`. A demonstration in which `d`
//! only decreases (one approach) cannot tell lags apart, and the prior
//! decides; one where the visitor also comes back or leaves (a return, or
//! several pooled demonstrations) can, because a wrong lag puts the same
//! switch at two values of `d`.

use serde::{Deserialize, Serialize};

use super::Domain;

/// An association "explains" a frame as well as the best one when its log
/// emission is within this many nats of the best state's.
pub const ALIAS_NATS: f64 = 1.0;

/// Constants of the criterion (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentParams {
    /// Bin width along `d`, m.
    pub bin: f64,
    /// Narrowest segment, m.
    pub min_width: f64,
    /// Price of one more segment, seconds of demonstration.
    pub switch_cost_s: f64,
    /// Price of one more statement (association used), seconds.
    pub statement_cost_s: f64,
    /// Mismatch of a frame whose decoded state the label explains as well.
    pub alias_cost: f64,
    /// Extra mismatch of a label whose target no other resource has there.
    pub branch_cost: f64,
    /// The same for the body's rotation, whose branch is the head's target
    /// (the trunk follows the gaze onto a new target).
    pub gaze_cost: f64,
    /// Extra mismatch of a label the frame rejects outright.
    pub reject_cost: f64,
    /// Most seconds of demonstration one bin of `d` weighs, s: where the
    /// visitor stands still, many frames fall in one bin, but they show
    /// one situation, not many, and must not outweigh the transitions a
    /// moving visitor shows once each (a bin a walking visitor crosses
    /// holds a few hundredths of a second).
    pub bin_cap_s: f64,
    /// An interval end this close to the covered range's end is left open, m.
    pub edge_margin: f64,
    /// Largest reaction delay tried, s.
    pub max_delay_s: f64,
    /// Step of the delays tried, s.
    pub delay_step_s: f64,
    /// The prior's centre, s.
    pub delay_prior_s: f64,
    /// The prior's weight, seconds of cost per s² of lag difference.
    pub delay_prior_weight: f64,
    /// For the arm: seconds after which an alias that has explained every
    /// frame of the decoded run costs no more than the decoded state
    /// (`settled_aliases`). A still arm is frozen and, aimed at a
    /// target, still pointing: while a visitor takes 10–15 s to leave,
    /// the decoder's persistence, one decision, would otherwise count as
    /// seconds of evidence. For the body and the head, persistence through
    /// a long aliased stretch is the evidence wanted (a walk's arrival at
    /// the target it went to, a target the gaze stayed on).
    pub arm_alias_run_s: f64,
    /// Widest idle stretch of `d` between two associations that is read as
    /// the switch between them, m: it is bridged, half to each neighbour
    /// (`bridge_switches`). A person's gaze, turn or arm takes 0.3–0.5 s
    /// to go from one target or movement to the next, half a metre of a
    /// walking visitor's `d`, and those frames fit neither; a resource left
    /// free that briefly is the switch itself, not a band where it is free.
    /// So is a third target's stretch that narrow between two other
    /// targets: the gaze sweeping from the visitor to the stand crosses
    /// the intercept's bearing, which fits best for those frames.
    pub switch_gap: f64,
    /// A switch between two associations is placed in the middle of the
    /// stretch of `d` where either of them explains the demonstration: a
    /// bin counts when at least this share of its frames are explained
    /// (decoded, or within `ALIAS_NATS`) by the other side's label
    /// (`center_switches`; 0 leaves every switch where the labelling put
    /// it). While a visitor walks in line with the stand, looking at
    /// either is the same head pose; a still arm aimed at the stand is
    /// frozen and pointing alike: nothing in the recording shows where in
    /// such a stretch the one became the other, and the decoder's
    /// persistence in time, not evidence, would otherwise put the switch
    /// at one end of it (the end the longer-lasting pass through it
    /// favours). The middle is the smallest worst-case error.
    ///
    /// The learner sets it to 0 for the body's walk: `go_toward` a target
    /// explains standing anywhere within its arrival band (a person stops
    /// 0.5–1.1 m short), so a stop the recording does show, a walk that
    /// halts short of the target, looks like part of such a stretch, and
    /// centring it moved the ideal demonstrator's freezes by 0.2–0.7 m.
    pub switch_share: f64,
    /// How much later than its own reaction delay the body's turn may
    /// follow the gaze's labelling (`follow`), s: people turn the head onto
    /// a new target first and the trunk a step or two after it (a standing
    /// person's stepping turn lets a target run ahead by up to ~40°), so
    /// a turn that shares the gaze's targets can lag its switches by more
    /// than the delay the turn's own segmentation finds.
    pub follow_lag_s: f64,
}

impl Default for SegmentParams {
    /// 0.02 m bins, 0.2 m segments, 0.25 s per segment, 0.5 s per statement,
    /// aliased frames at 0.15, branch inconsistency 0.12 (a little below
    /// the alias cost: it picks among the explanations of a frame but does
    /// not outweigh the one the frame was decoded with, so a walk's switch
    /// stays where its decoded motion switched; 0.4 for the body's turn
    /// against the head's targets, which the trunk follows: at 0.5 a
    /// trunk kept on the visitor took the gaze's stand wherever the two
    /// line up, at 0.3 a trunk switching with the gaze ran ahead of it),
    /// rejected labels 2 more, 1 s per bin at most,
    /// 0.2 m edges; the arm's aliases settled after 5 s; idle stretches
    /// narrower than 0.5 m between two associations bridged; switches
    /// centred where 90 % of the frames fit either side; delays 0–0.8 s by
    /// 0.05 s around a 0.5 s prior weighted
    /// 2 s/s²: a person's visual latency (~0.1 s) and reaction (0.15–0.5 s),
    /// plus the tenth of a second or so a smooth movement takes to show
    /// (on the robustness grid's realistic people 0.5 s places the
    /// switches best; 0.4 s and 0.6 s reproduce fewer behaviors); the
    /// turn following the gaze up to 1 s later than its own delay.
    fn default() -> Self {
        SegmentParams {
            bin: 0.02,
            min_width: 0.2,
            switch_cost_s: 0.25,
            statement_cost_s: 0.5,
            alias_cost: 0.15,
            branch_cost: 0.12,
            gaze_cost: 0.4,
            reject_cost: 2.0,
            bin_cap_s: 1.0,
            edge_margin: 0.2,
            max_delay_s: 0.8,
            delay_step_s: 0.05,
            delay_prior_s: 0.5,
            delay_prior_weight: 2.0,
            arm_alias_run_s: 5.0,
            switch_gap: 0.5,
            switch_share: 0.9,
            follow_lag_s: 1.0,
        }
    }
}

/// One resource's evidence for the segmentation.
#[derive(Debug, Clone, Copy)]
pub struct Evidence<'a> {
    /// Decoded state per frame (`k` is idle).
    pub path: &'a [usize],
    /// Per frame, the states within [`ALIAS_NATS`] of the best (bit `s`).
    pub masks: &'a [u32],
    /// Per frame, the states the frame rejects outright (bit `s`; see
    /// [`crate::activation::ResourceActivations::rejected`]): a label among
    /// them costs `reject_cost` more (empty: none).
    pub rejected: &'a [u32],
    /// Per frame decoded idle while the resource moves, the association
    /// that stands in for idle (see
    /// [`crate::activation::ResourceActivations::fallback`]; empty: none).
    pub fallback: &'a [u8],
    /// Per state, its target bit (`1 << target`), 0 when untargeted.
    pub target_bits: &'a [u8],
    /// Per frame, the targets the other resources are decoded with.
    pub others: &'a [u8],
    /// Number of association states (idle is `k`).
    pub k: usize,
    /// The first frame of each pooled recording after the first (ascending;
    /// empty for one recording): the delay never reaches across them.
    pub starts: &'a [usize],
    /// Per frame, the aliases settled in the decoded run
    /// (`settled_aliases`) and the states tied across a switch
    /// (`tied_switches`): they cost what the decoded state costs
    /// (empty: none).
    pub settled: &'a [u32],
}

/// Per frame, the states (bit `s`) that have been aliases of the decoded
/// state (within [`ALIAS_NATS`] of the best) on every frame of its run
/// for more than `alias_run_s` seconds. The decoder keeps a state through
/// such a stretch by persistence, one decision not to switch, not by
/// evidence that grows with the stretch's length: the alias pays
/// `alias_cost` for `alias_run_s` (about one switch's price) and then
/// explains the frames as well as the decoded state does. A frozen arm
/// left aimed at a target is pointing's alias for as long as the visitor
/// takes to leave; without the cap those seconds would outweigh any
/// segment's price and write islands of the decoded label.
pub fn settled_aliases(
    path: &[usize],
    masks: &[u32],
    starts: &[usize],
    dt: f64,
    alias_run_s: f64,
) -> Vec<u32> {
    if !(alias_run_s.is_finite() && dt > 0.0) || masks.len() != path.len() {
        return Vec::new();
    }
    let need = (alias_run_s / dt).round().max(1.0) as u32;
    let mut age = [0u32; 32];
    // The states whose age is not 0 (only those are touched per frame).
    let mut live = 0u32;
    let mut out = Vec::with_capacity(path.len());
    let mut next_start = starts.iter().copied().peekable();
    for (t, (&s, &mask)) in path.iter().zip(masks).enumerate() {
        let new_recording = next_start.peek() == Some(&t);
        if new_recording {
            next_start.next();
        }
        let aliases = mask & !(1u32.checked_shl(s as u32).unwrap_or(0));
        // A new decoded run (or recording) starts every age over, and a
        // state that is no longer an alias loses its own.
        let restart = t == 0 || path[t - 1] != s || new_recording;
        let mut stale = if restart { live } else { live & !aliases };
        while stale != 0 {
            age[stale.trailing_zeros() as usize] = 0;
            stale &= stale - 1;
        }
        live = aliases;
        let mut settled = 0u32;
        let mut bits = aliases;
        while bits != 0 {
            let j = bits.trailing_zeros() as usize;
            age[j] = age[j].saturating_add(1);
            if age[j] > need {
                settled |= 1 << j;
            }
            bits &= bits - 1;
        }
        out.push(settled);
    }
    out
}

/// Per frame, the states (bit `s`) that cost what the decoded state costs
/// because the decoder's switch between two states fell in a stretch where
/// they are exactly tied (`ties`, from
/// [`ResourceActivations::ties`](crate::activation::ResourceActivations::ties)).
/// After a walk, standing where it ended is `go_toward` that target and
/// `go_stop` with the same residual to the last bit; where in that
/// stretch the decoder leaves the one for the other is decided by the
/// rounding of its sums (a change of summation order moves it by seconds),
/// not by the recording. So around each switch from `a` to `b` (not
/// across pooled recordings, never through idle), over the frames before
/// it that are still decoded `a` and after it still `b`, as long as both
/// are tied, every tied state is settled: the segmentation places the
/// switch by the rest of the evidence and its own parsimony. Linear in the
/// frames (each run is scanned from its two ends at most); empty where no
/// switch falls in a tie.
pub fn tied_switches(path: &[usize], ties: &[u32], starts: &[usize], k: usize) -> Vec<u32> {
    let n = path.len();
    if ties.len() != n {
        return Vec::new();
    }
    // Allocated at the first switch inside a tie (most resources have none).
    let mut out = Vec::new();
    let bit = |s: usize| 1u32.checked_shl(s as u32).unwrap_or(0);
    for t in 1..n {
        let (a, b) = (path[t - 1], path[t]);
        if a == b || a >= k || b >= k || starts.binary_search(&t).is_ok() {
            continue;
        }
        let both = bit(a) | bit(b);
        if ties[t - 1] & both != both && ties[t] & both != both {
            continue;
        }
        if out.is_empty() {
            out = vec![0u32; n];
        }
        let mut u = t;
        while u > 0 && path[u - 1] == a && ties[u - 1] & both == both {
            u -= 1;
            out[u] |= ties[u] & !bit(a);
            if starts.binary_search(&u).is_ok() {
                break;
            }
        }
        let mut v = t;
        while v < n && path[v] == b && ties[v] & both == both {
            out[v] |= ties[v] & !bit(b);
            v += 1;
            if v < n && starts.binary_search(&v).is_ok() {
                break;
            }
        }
    }
    out
}

/// The result for one resource.
#[derive(Debug, Clone, PartialEq)]
pub struct Segmentation {
    /// The chosen reaction delay, s.
    pub delay_s: f64,
    /// Per association state, its domain (`None` when unused).
    pub domains: Vec<Option<Domain>>,
    /// The criterion's value, seconds.
    pub cost: f64,
    /// Segments the demonstration cannot tell from another association.
    pub ambiguities: Vec<Ambiguity>,
    /// The label of every bin (`k` is idle), from the low end of `d`.
    pub(crate) labelling: Vec<usize>,
    /// Per bin and label (`bins × (k + 1)`), the mismatch of labelling
    /// the bin so, at the chosen delay (seconds).
    pub(crate) bin_cost: Vec<f64>,
}

/// Share of a segment's frames on which another association must explain
/// the motion as well as the chosen one for the segment to count as
/// ambiguous.
pub const AMBIGUOUS_SHARE: f64 = 0.8;

/// A segment of the labelling that another association explains as well
/// (within [`ALIAS_NATS`]) on at least [`AMBIGUOUS_SHARE`] of its frames.
#[derive(Debug, Clone, PartialEq)]
pub struct Ambiguity {
    /// The segment's range of (delayed) `d`, m.
    pub d: (f64, f64),
    /// The state chosen.
    pub chosen: usize,
    /// The states that explain it as well, with the share of its frames.
    pub alternatives: Vec<(usize, f64)>,
    /// Seconds of demonstration in the segment.
    pub seconds: f64,
}

/// Which frames are read and how they fall into bins: frames `0, stride,
/// 2·stride, …`, each with `d` delayed by `shift` frames (never reaching
/// back into an earlier pooled recording), in bins of `bin` from `lo`.
#[derive(Debug, Clone, Copy)]
struct Binning {
    shift: usize,
    stride: usize,
    lo: f64,
    bins: usize,
    bin: f64,
    /// The evidence holds the read frames only (see [`Strided`]): its
    /// entry `i` is frame `i · stride`.
    gathered: bool,
}

impl Binning {
    /// The labelling's own binning at delay `delay_s`: frames every
    /// ~0.05 s (20 Hz: a visitor at 0.3–1.3 m/s moves 1.5–6.5 cm of `d`
    /// between them, a few bins, which the minimum width and the gap
    /// filling bridge).
    fn fine(delay_s: f64, dt: f64, lo: f64, bins: usize, bin: f64) -> Binning {
        Binning {
            shift: (delay_s / dt).round() as usize,
            stride: ((0.05 / dt).round() as usize).max(1),
            lo,
            bins,
            bin,
            gathered: false,
        }
    }

    /// `(index into the evidence, bin)` of every read frame with a finite
    /// delayed `d` (the index is the frame unless the evidence is gathered).
    fn frames<'a>(
        &self,
        ev: &'a Evidence<'_>,
        d: &'a [f64],
    ) -> impl Iterator<Item = (usize, usize)> + 'a {
        let b = *self;
        let mut next_start = 0;
        let mut start = 0;
        let (step, scale) = if b.gathered {
            (1, b.stride.max(1))
        } else {
            (b.stride.max(1), 1)
        };
        (0..ev.path.len()).step_by(step).filter_map(move |i| {
            let t = i * scale;
            while next_start < ev.starts.len() && ev.starts[next_start] <= t {
                start = ev.starts[next_start];
                next_start += 1;
            }
            let x = d[t.saturating_sub(b.shift).max(start)];
            x.is_finite()
                .then(|| (i, (((x - b.lo) / b.bin) as usize).min(b.bins - 1)))
        })
    }
}

/// A resource's evidence at every `stride`-th frame only, contiguous: the
/// delay search reads the same frames for every lag it tries, so they are
/// gathered once instead of being fetched from all over the recording
/// each time (only the delayed `d` differs between lags).
struct Strided {
    path: Vec<usize>,
    masks: Vec<u32>,
    rejected: Vec<u32>,
    fallback: Vec<u8>,
    others: Vec<u8>,
    settled: Vec<u32>,
}

impl Strided {
    fn new(ev: &Evidence<'_>, stride: usize) -> Strided {
        fn gather<T: Copy>(v: &[T], n: usize, stride: usize) -> Vec<T> {
            (0..n)
                .step_by(stride.max(1))
                .map_while(|t| v.get(t).copied())
                .collect()
        }
        let n = ev.path.len();
        Strided {
            path: gather(ev.path, n, stride),
            masks: gather(ev.masks, n, stride),
            rejected: gather(ev.rejected, n, stride),
            fallback: gather(ev.fallback, n, stride),
            others: gather(ev.others, n, stride),
            settled: gather(ev.settled, n, stride),
        }
    }

    /// `ev` with these frames' evidence.
    fn evidence<'a>(&'a self, ev: &Evidence<'a>) -> Evidence<'a> {
        Evidence {
            path: &self.path,
            masks: &self.masks,
            rejected: &self.rejected,
            fallback: &self.fallback,
            others: &self.others,
            settled: &self.settled,
            ..*ev
        }
    }
}

/// The union of the target bits of the states in `states` (bit `s`).
fn targets_of(mut states: u32, target_bits: &[u8]) -> u8 {
    let mut bits = 0u8;
    while states != 0 {
        let j = states.trailing_zeros() as usize;
        bits |= target_bits.get(j).copied().unwrap_or(0);
        states &= states - 1;
    }
    bits
}

/// The terms of the criterion one frame's evidence contributes to one
/// label's cost, as bits (see [`frame_terms`]); a label takes its terms in
/// the order of the bits, lowest first.
mod term {
    /// The label is the decoded state: −w.
    pub const DECODED: u8 = 1;
    /// The label stands in for idle (moving, decoded idle): −alias gain.
    pub const FALLBACK: u8 = 2;
    /// The label explains the frame as well: −alias gain.
    pub const ALIAS: u8 = 4;
    /// The frame rejects the label: +reject.
    pub const REJECT: u8 = 8;
    /// The label's target is none of the other resources': +branch.
    pub const BRANCH: u8 = 16;
}

/// Per value of `others`, the labels whose target it lacks (bit l).
fn penalised_labels(ev: &Evidence<'_>) -> Vec<u64> {
    let labels = ev.k + 1;
    (0..256u32)
        .map(|others| {
            if others == 0 {
                return 0;
            }
            (0..labels.min(64)).fold(0u64, |acc, l| {
                let bit = u32::from(ev.target_bits.get(l).copied().unwrap_or(0));
                if bit != 0 && others & bit == 0 {
                    acc | (1 << l)
                } else {
                    acc
                }
            })
        })
        .collect()
}

/// Calls `apply(label, term)` for every term (a [`term`] bit) frame `t`'s
/// evidence contributes to a label's cost, in the order [`bin_costs`] adds
/// them: the decoded state (or the fallback), the aliases, the rejected
/// labels, the branch-inconsistent ones. Labels past the evidence's are
/// the caller's to ignore.
#[inline(always)]
fn frame_terms(ev: &Evidence<'_>, t: usize, penalised: &[u64], mut apply: impl FnMut(usize, u8)) {
    let s = ev.path[t];
    match ev.fallback.get(t).copied() {
        // Moving, decoded idle: the best association counts as an
        // alias, and leaving the resource free does not match.
        Some(f) if s == ev.k && f != crate::activation::NO_FALLBACK => {
            apply(usize::from(f), term::FALLBACK);
        }
        _ => apply(s, term::DECODED),
    }
    let mut mask =
        ev.masks.get(t).copied().unwrap_or(0) & !(1u32.checked_shl(s as u32).unwrap_or(0));
    let settled = ev.settled.get(t).copied().unwrap_or(0);
    while mask != 0 {
        let j = mask.trailing_zeros() as usize;
        apply(
            j,
            if settled & (1 << j) != 0 {
                term::DECODED
            } else {
                term::ALIAS
            },
        );
        mask &= mask - 1;
    }
    let mut rejected = ev.rejected.get(t).copied().unwrap_or(0);
    while rejected != 0 {
        apply(rejected.trailing_zeros() as usize, term::REJECT);
        rejected &= rejected - 1;
    }
    // Branch consistency chooses among the frame's candidates (the
    // decoded state and its aliases): against a decoded target, only
    // for a candidate with a target the other resources have, never for
    // an aliased stop (standing where a walk ended is not stopping); a
    // decoded stop keeps its claim against an aliased target no other
    // resource has (a freeze between two walks).
    let others = ev.others.get(t).copied().unwrap_or(0);
    let candidates =
        ev.masks.get(t).copied().unwrap_or(0) | 1u32.checked_shl(s as u32).unwrap_or(0);
    let decoded_untargeted = ev.target_bits.get(s).copied().unwrap_or(0) == 0;
    let mut pen = if decoded_untargeted || targets_of(candidates, ev.target_bits) & others != 0 {
        penalised.get(usize::from(others)).copied().unwrap_or(0)
    } else {
        0
    };
    while pen != 0 {
        apply(pen.trailing_zeros() as usize, term::BRANCH);
        pen &= pen - 1;
    }
}

/// The values of the terms for frames of weight `w` (seconds each).
#[derive(Debug, Clone, Copy)]
struct TermValues {
    w: f64,
    alias_gain: f64,
    reject: f64,
    branch: f64,
}

impl TermValues {
    fn new(w: f64, p: &SegmentParams) -> Self {
        TermValues {
            w,
            alias_gain: (1.0 - p.alias_cost) * w,
            reject: p.reject_cost * w,
            branch: p.branch_cost * w,
        }
    }

    /// `c` with the term added.
    #[inline(always)]
    fn add(&self, c: f64, term: u8) -> f64 {
        match term {
            term::DECODED => c - self.w,
            term::FALLBACK | term::ALIAS => c - self.alias_gain,
            term::REJECT => c + self.reject,
            _ => c + self.branch,
        }
    }
}

/// Per-bin label costs (seconds) over the frames of `binning`.
fn bin_costs(
    ev: &Evidence<'_>,
    d: &[f64],
    binning: Binning,
    dt: f64,
    p: &SegmentParams,
) -> Vec<f64> {
    let Binning { stride, bins, .. } = binning;
    let labels = ev.k + 1;
    let mut cost = vec![0.0; bins * labels];
    let mut total = vec![0.0; bins];
    let values = TermValues::new(dt * stride as f64, p);
    let penalised = penalised_labels(ev);
    for (t, b) in binning.frames(ev, d) {
        // Every label costs w, less what the frame's evidence forgives.
        total[b] += values.w;
        let row = &mut cost[b * labels..(b + 1) * labels];
        frame_terms(ev, t, &penalised, |l, term| {
            if let Some(c) = row.get_mut(l) {
                *c = values.add(*c, term);
            }
        });
    }
    add_totals(&mut cost, &total, labels, p.bin_cap_s);
    cost
}

/// Adds each bin's frames' total weight to each of its labels' costs, and
/// scales a bin holding more than `cap` seconds of frames down to `cap`
/// (see [`SegmentParams::bin_cap_s`]).
fn add_totals(cost: &mut [f64], total: &[f64], labels: usize, cap: f64) {
    for (b, &tot) in total.iter().enumerate() {
        let scale = if tot > cap { cap / tot } else { 1.0 };
        for c in &mut cost[b * labels..(b + 1) * labels] {
            *c += tot;
            if scale < 1.0 {
                *c *= scale;
            }
        }
    }
}

/// [`bin_costs`] for many delays over the same (gathered) frames: each
/// frame's terms are found once, as one byte per label, and each delay only
/// adds them up (the same additions in the same order per cost, so the
/// same costs bit for bit). Holds `frames × labels` bytes: the delay search
/// reads at most ~10 000 frames.
struct TermTable {
    /// Per frame, per label, its [`term`] bits.
    terms: Vec<u8>,
    /// Per combination of term bits, the values added in order (zeros for
    /// absent terms: adding +0 leaves every cost, never −0, unchanged).
    steps: [[f64; 4]; 32],
    labels: usize,
    w: f64,
    /// [`SegmentParams::bin_cap_s`].
    cap: f64,
}

impl TermTable {
    /// `None` where a label past 31 could take terms (never in the
    /// learner: a resource has a handful of states).
    fn new(ev: &Evidence<'_>, w: f64, p: &SegmentParams) -> Option<TermTable> {
        let labels = ev.k + 1;
        if labels > 32 {
            return None;
        }
        let values = TermValues::new(w, p);
        let penalised = penalised_labels(ev);
        let mut terms = vec![0u8; ev.path.len() * labels];
        for (t, row) in terms.chunks_exact_mut(labels).enumerate() {
            frame_terms(ev, t, &penalised, |l, term| {
                if let Some(c) = row.get_mut(l) {
                    *c |= term;
                }
            });
        }
        let mut steps = [[0.0; 4]; 32];
        for (bits, step) in steps.iter_mut().enumerate() {
            let bits = bits as u8;
            let value = |term: u8| {
                if bits & term != 0 {
                    // The term's value: what adding it to 0 adds.
                    values.add(0.0, term)
                } else {
                    0.0
                }
            };
            // DECODED and FALLBACK never meet in one label.
            step[0] = if bits & term::DECODED != 0 {
                value(term::DECODED)
            } else {
                value(term::FALLBACK)
            };
            step[1] = value(term::ALIAS);
            step[2] = value(term::REJECT);
            step[3] = value(term::BRANCH);
        }
        Some(TermTable {
            terms,
            steps,
            labels,
            w,
            cap: p.bin_cap_s,
        })
    }

    /// [`bin_costs`] of the gathered evidence the table was made from, its
    /// frames in the bins `frame_bins` (`u32::MAX`: not read).
    fn costs(&self, frame_bins: &[u32], bins: usize) -> Vec<f64> {
        let labels = self.labels;
        let mut cost = vec![0.0; bins * labels];
        let mut total = vec![0.0; bins];
        for (t, &b) in frame_bins.iter().enumerate() {
            if b == u32::MAX {
                continue;
            }
            let b = b as usize;
            total[b] += self.w;
            let row = &mut cost[b * labels..(b + 1) * labels];
            let terms = &self.terms[t * labels..(t + 1) * labels];
            for (c, &bits) in row.iter_mut().zip(terms) {
                let [a, x, y, z] = self.steps[usize::from(bits & 31)];
                *c = *c + a + x + y + z;
            }
        }
        add_totals(&mut cost, &total, labels, self.cap);
        cost
    }
}

/// The exact minimum of the criterion's first two terms over labellings of
/// `bins` bins with runs of at least `width` bins, labels restricted to
/// `allowed`: (cost, label per bin).
fn best_labelling(
    cost: &[f64],
    labels: usize,
    bins: usize,
    width: usize,
    switch: f64,
    allowed: &[bool],
) -> (f64, Vec<usize>) {
    let w = width.clamp(1, bins.max(1));
    let states = labels * w;
    let idx = |l: usize, r: usize| l * w + (r - 1);
    let mut score = vec![f64::INFINITY; states];
    let mut back = vec![u32::MAX; bins * states];
    for l in 0..labels {
        if allowed[l] {
            score[idx(l, 1)] = cost[l];
        }
    }
    let mut next = vec![f64::INFINITY; states];
    for b in 1..bins {
        // The best finished run (length w) to switch from, and the second
        // best (a switch must change the label).
        let (mut best, mut best_l, mut second) = (f64::INFINITY, usize::MAX, f64::INFINITY);
        for l in 0..labels {
            let s = score[idx(l, w)];
            if s < best {
                second = best;
                best = s;
                best_l = l;
            } else if s < second {
                second = s;
            }
        }
        next.iter_mut().for_each(|x| *x = f64::INFINITY);
        let row = &cost[b * labels..(b + 1) * labels];
        let bk = &mut back[b * states..(b + 1) * states];
        for l in 0..labels {
            if !allowed[l] {
                continue;
            }
            // Continue a run.
            for r in 1..=w {
                let from = if r == w {
                    // From a run of w−1 or of w (capped).
                    let a = if w > 1 {
                        score[idx(l, w - 1)]
                    } else {
                        f64::INFINITY
                    };
                    let c = score[idx(l, w)];
                    if c <= a {
                        (c, idx(l, w))
                    } else {
                        (a, idx(l, w - 1))
                    }
                } else if r > 1 {
                    (score[idx(l, r - 1)], idx(l, r - 1))
                } else {
                    (f64::INFINITY, usize::MAX)
                };
                if from.0 < next[idx(l, r)] {
                    next[idx(l, r)] = from.0 + row[l];
                    bk[idx(l, r)] = from.1 as u32;
                }
            }
            // Start a new run of l after a finished run of another label.
            let (s, from_l) = if best_l != l {
                (best, best_l)
            } else {
                (second, usize::MAX)
            };
            if s.is_finite() {
                let v = s + switch + row[l];
                if v < next[idx(l, 1)] {
                    next[idx(l, 1)] = v;
                    // Find the state of the run switched from.
                    let from = if from_l != usize::MAX {
                        idx(from_l, w)
                    } else {
                        (0..labels)
                            .filter(|&m| m != l)
                            .map(|m| idx(m, w))
                            .min_by(|&a, &b| score[a].total_cmp(&score[b]))
                            .unwrap_or(0)
                    };
                    bk[idx(l, 1)] = from as u32;
                }
            }
        }
        std::mem::swap(&mut score, &mut next);
    }
    // End on a finished run when one exists, otherwise on any.
    let finished = (0..labels).map(|l| idx(l, w));
    let mut end = finished
        .min_by(|&a, &b| score[a].total_cmp(&score[b]))
        .unwrap_or(0);
    if !score[end].is_finite() {
        end = (0..states)
            .min_by(|&a, &b| score[a].total_cmp(&score[b]))
            .unwrap_or(0);
    }
    let total = score[end];
    let mut out = vec![0; bins];
    let mut cur = end;
    for b in (0..bins).rev() {
        out[b] = cur / w;
        if b > 0 {
            let prev = back[b * states + cur];
            if prev == u32::MAX {
                break;
            }
            cur = prev as usize;
        }
    }
    (total, out)
}

/// A labelling tried while dropping statements: its full cost, the labels
/// per bin, the labels used and the labels allowed.
type Trial = (f64, Vec<usize>, Vec<bool>, Vec<bool>);

/// The labelling with the statement term: statements are dropped greedily
/// while that lowers the full criterion. Returns (full cost, labels).
fn parsimonious(
    cost: &[f64],
    labels: usize,
    bins: usize,
    width: usize,
    p: &SegmentParams,
) -> (f64, Vec<usize>) {
    let idle = labels - 1;
    let mut allowed = vec![true; labels];
    let full = |allowed: &[bool]| {
        let (c, l) = best_labelling(cost, labels, bins, width, p.switch_cost_s, allowed);
        let mut used = vec![false; labels];
        for &x in &l {
            used[x] = true;
        }
        let statements = used
            .iter()
            .enumerate()
            .filter(|(i, u)| **u && *i != idle)
            .count();
        (c + p.statement_cost_s * statements as f64, l, used)
    };
    let (mut best, mut labelling, mut used) = full(&allowed);
    loop {
        let mut improved: Option<Trial> = None;
        for l in 0..labels {
            if l == idle || !used[l] {
                continue;
            }
            let mut trial = allowed.clone();
            trial[l] = false;
            let (c, lab, u) = full(&trial);
            if c < best && improved.as_ref().is_none_or(|(bc, ..)| c < *bc) {
                improved = Some((c, lab, u, trial));
            }
        }
        match improved {
            Some((c, lab, u, trial)) => {
                best = c;
                labelling = lab;
                used = u;
                allowed = trial;
            }
            None => break,
        }
    }
    (best, labelling)
}

/// Segments one resource: chooses the reaction delay, then the labelling,
/// and turns it into a domain per association state.
pub fn segment(ev: &Evidence<'_>, d: &[f64], dt: f64, p: &SegmentParams) -> Segmentation {
    segment_shared(
        ev,
        d,
        dt,
        p,
        &SharedBins::new(d, ev.path.len(), ev.starts, dt, p),
    )
}

/// The finite range of `d` (a distance, never −0, so the comparisons give
/// `f64::min` and `f64::max`'s values), in one branch-free pass.
fn finite_range(d: &[f64]) -> (f64, f64) {
    d.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, z), &b| {
            let finite = b.is_finite();
            (
                if finite && b < a { b } else { a },
                if finite && b > z { b } else { z },
            )
        })
}

/// What the segmentations of one demonstration's resources share (the same
/// `d`, frames and parameters): the range of `d` and, per delay the search
/// tries, the bin of every frame it reads, found once (by the first
/// resource that tries the delay) instead of once per resource.
pub(crate) struct SharedBins<'a> {
    d: &'a [f64],
    frames: usize,
    starts: &'a [usize],
    dt: f64,
    params: SegmentParams,
    range: (f64, f64),
    /// Per delay step, the bin of each read frame (`u32::MAX`: `d` not
    /// finite), found for every step at once when there are at most 64
    /// (shared by the threads segmenting resources side by side: the
    /// first to need them finds them, the other waits).
    all_steps: std::sync::OnceLock<Vec<Vec<u32>>>,
    /// The same, step by step, when there are more.
    per_step: Vec<std::sync::OnceLock<Vec<u32>>>,
}

impl<'a> SharedBins<'a> {
    /// For evidence of `frames` frames (pooled recordings starting at
    /// `starts`) segmented along `d` with frame duration `dt`.
    pub(crate) fn new(
        d: &'a [f64],
        frames: usize,
        starts: &'a [usize],
        dt: f64,
        p: &SegmentParams,
    ) -> Self {
        SharedBins {
            d,
            frames,
            starts,
            dt,
            params: *p,
            range: finite_range(d),
            all_steps: std::sync::OnceLock::new(),
            per_step: (0..=delay_steps(p))
                .map(|_| std::sync::OnceLock::new())
                .collect(),
        }
    }

    /// Whether these are the bins of `ev` and `d` segmented with `dt` and `p`.
    fn fits(&self, ev: &Evidence<'_>, d: &[f64], dt: f64, p: &SegmentParams) -> bool {
        std::ptr::eq(self.d, d)
            && self.frames == ev.path.len()
            && self.starts == ev.starts
            && self.dt.to_bits() == dt.to_bits()
            && self.params == *p
    }

    /// The bins of `binning`'s frames (gathered), for delay step `step`
    /// (`binning.shift` is that step's). The first call finds every step's
    /// at once, in one pass over `d`: the delayed values of a frame lie
    /// within a few cache lines before it, where a pass per delay would
    /// fetch a line per frame from all over the recording each time.
    fn bins(&self, step: usize, binning: Binning) -> &[u32] {
        let steps = self.per_step.len();
        if steps <= 64 {
            let all = self.all_steps.get_or_init(|| {
                let shifts: Vec<usize> = (0..steps).map(|i| self.shift(i)).collect();
                self.frame_bins(&shifts, binning)
            });
            return all.get(step).map_or(&[], Vec::as_slice);
        }
        self.per_step[step]
            .get_or_init(|| {
                let bins = self.frame_bins(&[binning.shift], binning);
                bins.into_iter().next().unwrap_or_default()
            })
            .as_slice()
    }

    /// The delay search's shift of step `i`, frames.
    fn shift(&self, i: usize) -> usize {
        let lag = i as f64 * self.params.delay_step_s;
        (lag / self.dt).round() as usize
    }

    /// For each of `shifts`, the bin of every read frame, as
    /// `Binning::frames` reads them (`u32::MAX`: `d` not finite).
    fn frame_bins(&self, shifts: &[usize], binning: Binning) -> Vec<Vec<u32>> {
        let Binning {
            stride,
            lo,
            bins,
            bin,
            ..
        } = binning;
        let stride = stride.max(1);
        let (d, starts) = (self.d, self.starts);
        let count = self.frames.div_ceil(stride);
        let mut out: Vec<Vec<u32>> = shifts.iter().map(|_| Vec::with_capacity(count)).collect();
        let (mut next_start, mut start) = (0, 0);
        for t in (0..self.frames).step_by(stride) {
            while next_start < starts.len() && starts[next_start] <= t {
                start = starts[next_start];
                next_start += 1;
            }
            for (v, &shift) in out.iter_mut().zip(shifts) {
                let x = d[t.saturating_sub(shift).max(start)];
                v.push(if x.is_finite() {
                    (((x - lo) / bin) as usize).min(bins - 1) as u32
                } else {
                    u32::MAX
                });
            }
        }
        out
    }
}

/// The number of delay steps after 0 the search may try.
fn delay_steps(p: &SegmentParams) -> usize {
    if p.delay_step_s > 0.0 {
        (p.max_delay_s / p.delay_step_s).floor().max(0.0) as usize
    } else {
        0
    }
}

/// [`segment`] with the bins the resources of one demonstration share.
pub(crate) fn segment_with(
    ev: &Evidence<'_>,
    d: &[f64],
    dt: f64,
    p: &SegmentParams,
    shared: &SharedBins<'_>,
) -> Segmentation {
    if !shared.fits(ev, d, dt, p) {
        return segment(ev, d, dt, p);
    }
    segment_shared(ev, d, dt, p, shared)
}

/// [`segment_with`] once `shared` is known to be made for `ev`, `d`, `dt`
/// and `p`.
fn segment_shared(
    ev: &Evidence<'_>,
    d: &[f64],
    dt: f64,
    p: &SegmentParams,
    shared: &SharedBins<'_>,
) -> Segmentation {
    let labels = ev.k + 1;
    let (lo, hi) = shared.range;
    if !(lo.is_finite() && hi.is_finite()) || ev.path.is_empty() || dt.is_nan() || dt <= 0.0 {
        return Segmentation {
            delay_s: 0.0,
            domains: vec![None; ev.k],
            cost: 0.0,
            ambiguities: Vec::new(),
            labelling: Vec::new(),
            bin_cost: Vec::new(),
        };
    }
    let bin = p.bin.max(1e-4);
    let bins = (((hi - lo) / bin).ceil() as usize).clamp(1, 100_000);
    let width = ((p.min_width / bin).round() as usize).max(1);
    // The delay: on frames every ~0.1 s (at most 10 000), coarse steps of two
    // `delay_step_s` first, then the neighbours of the best.
    let stride = ((0.1 / dt).round() as usize)
        .max(ev.path.len() / 10_000)
        .max(1);
    let steps = delay_steps(p);
    let allowed = vec![true; labels];
    let mut tried = vec![f64::NAN; steps + 1];
    let strided = Strided::new(ev, stride);
    let coarse = strided.evidence(ev);
    let table = TermTable::new(&coarse, dt * stride as f64, p);
    let mut try_lag = |i: usize| -> f64 {
        if tried[i].is_nan() {
            let lag = i as f64 * p.delay_step_s;
            let shift = shared.shift(i);
            let binning = Binning {
                shift,
                stride,
                lo,
                bins,
                bin,
                gathered: true,
            };
            let cost = match &table {
                Some(table) => table.costs(shared.bins(i, binning), bins),
                None => bin_costs(&coarse, d, binning, dt, p),
            };
            let (c, _) = best_labelling(&cost, labels, bins, width, p.switch_cost_s, &allowed);
            tried[i] = c + p.delay_prior_weight * (lag - p.delay_prior_s).powi(2);
        }
        tried[i]
    };
    let mut best_i = 0;
    for i in (0..=steps).step_by(2) {
        if try_lag(i) < try_lag(best_i) {
            best_i = i;
        }
    }
    for i in [best_i.saturating_sub(1), (best_i + 1).min(steps)] {
        if try_lag(i) < try_lag(best_i) {
            best_i = i;
        }
    }
    let best_delay = (try_lag(best_i), best_i as f64 * p.delay_step_s);
    let delay_s = best_delay.1;
    let binning = Binning::fine(delay_s, dt, lo, bins, bin);
    let cost = bin_costs(ev, d, binning, dt, p);
    let (mut total, mut labelling) = parsimonious(&cost, labels, bins, width, p);
    let gap_bins = if p.switch_gap.is_finite() && p.switch_gap > 0.0 {
        (p.switch_gap / bin).round() as usize
    } else {
        0
    };
    if bridge_switches(&mut labelling, ev.k, ev.target_bits, gap_bins) {
        total = criterion(&labelling, &cost, labels, p);
    }
    if p.switch_share > 0.0
        && center_switches(ev, d, binning, &mut labelling, width, p.switch_share)
    {
        total = criterion(&labelling, &cost, labels, p);
    }
    let domains = domains_of(&labelling, ev.k, shared.range, bin, p);
    let ambiguities = ambiguities(ev, d, binning, dt, &labelling);
    Segmentation {
        delay_s,
        domains,
        cost: total,
        ambiguities,
        labelling,
        bin_cost: cost,
    }
}

/// Bridges every run narrower than `max_bins` between two associations
/// that is the switch from one to the other: an idle run (label `k`), or a
/// third target's run between two other targets (`bits`: each state's
/// target bit, 0 when untargeted). The first half takes the lower
/// neighbour's label, the rest the upper one's (all of it when both are
/// the same; a third target's run only between two different ones).
/// Going from one target to another, the gaze, the trunk or the arm sweeps
/// across whatever target lies between: for the tenth of a second or two
/// it takes, that target fits best, and it is the transit, not a band of
/// `d` where the person attends to it. Returns whether anything changed.
fn bridge_switches(labelling: &mut [usize], k: usize, bits: &[u8], max_bins: usize) -> bool {
    let target = |l: usize| {
        if l < k {
            bits.get(l).copied().unwrap_or(0)
        } else {
            0
        }
    };
    let mut changed = false;
    let mut b = 0;
    while b < labelling.len() {
        let run = labelling[b];
        let start = b;
        while b < labelling.len() && labelling[b] == run {
            b += 1;
        }
        if start == 0 || b == labelling.len() || b - start >= max_bins {
            continue;
        }
        let (lower, upper) = (labelling[start - 1], labelling[b]);
        // Idle, or three targets, pairwise different.
        let (r, l, u) = (target(run), target(lower), target(upper));
        let transit = run == k || (r != 0 && l != 0 && u != 0 && r != l && r != u && l != u);
        if !transit {
            continue;
        }
        let mid = start + (b - start) / 2;
        for (i, l) in labelling[start..b].iter_mut().enumerate() {
            *l = if start + i < mid { lower } else { upper };
        }
        changed = true;
    }
    changed
}

/// Moves every switch between two associations `a` (below) and `b`
/// (above), both at least `width` bins wide, to the middle of the stretch
/// of `d` where the demonstration cannot place it: from the lowest bin
/// down to which `b` explains `a`'s frames to the highest bin up to which
/// `a` explains `b`'s (a frame is explained when the label is its decoded
/// state, its idle fallback or within [`ALIAS_NATS`] of it; a stretch
/// may hold one unexplained frame plus `1 − share` of its frames, and
/// ends on a bin wholly explained). Each side keeps at least `width`
/// bins. The labelling alone puts such a switch where the decoder's
/// persistence in time left it, at one end of the stretch: while the
/// visitor walks in line with the stand the gaze on either is one head
/// pose, and the frames of whichever pass through that stretch lasted
/// longer decide. O(frames × states + bins). Returns whether anything
/// changed.
fn center_switches(
    ev: &Evidence<'_>,
    d: &[f64],
    binning: Binning,
    labelling: &mut [usize],
    width: usize,
    share: f64,
) -> bool {
    let bins = labelling.len();
    let k = ev.k.min(32);
    // Per bin, its frames and how many each state explains: found at the
    // first switch that could move.
    let mut table: Option<(Vec<u32>, Vec<u32>)> = None;
    let mut changed = false;
    let mut a0 = 0;
    while a0 < bins {
        let a = labelling[a0];
        let mut s = a0;
        while s < bins && labelling[s] == a {
            s += 1;
        }
        if s == bins {
            break;
        }
        let b = labelling[s];
        let mut b1 = s;
        while b1 < bins && labelling[b1] == b {
            b1 += 1;
        }
        if a < k && b < k && s - a0 >= width && b1 - s >= width {
            let (total, explained) =
                table.get_or_insert_with(|| explained_per_bin(ev, d, binning, bins, k));
            let lo = reach(total, explained, k, share, (s, a0), b);
            let hi = reach(total, explained, k, share, (s, b1), a);
            let mid = ((lo + hi) / 2).clamp(a0 + width, b1 - width);
            let seen: u32 = total[lo..hi].iter().sum();
            if seen > 0 && mid != s {
                for l in &mut labelling[a0..b1] {
                    *l = a;
                }
                for l in &mut labelling[mid..b1] {
                    *l = b;
                }
                changed = true;
                a0 = mid;
                continue;
            }
        }
        a0 = s;
    }
    changed
}

/// Per bin of `binning`, its frames, and per state (`bins × k`) the frames
/// it explains: the decoded state, the idle fallback and the aliases.
fn explained_per_bin(
    ev: &Evidence<'_>,
    d: &[f64],
    binning: Binning,
    bins: usize,
    k: usize,
) -> (Vec<u32>, Vec<u32>) {
    let mut total = vec![0u32; bins];
    let mut explained = vec![0u32; bins * k];
    for (t, b) in binning.frames(ev, d) {
        total[b] += 1;
        let mut mask = ev.masks.get(t).copied().unwrap_or(0);
        let s = ev.path[t];
        if s < k {
            mask |= 1 << s;
        }
        if let Some(&f) = ev.fallback.get(t) {
            if s == ev.k && usize::from(f) < k {
                mask |= 1 << f;
            }
        }
        while mask != 0 {
            let j = mask.trailing_zeros() as usize;
            if j < k {
                explained[b * k + j] += 1;
            }
            mask &= mask - 1;
        }
    }
    (total, explained)
}

/// How far from bin boundary `from` toward `until` (down when `until` is
/// below) state `l` explains the bins ([`explained_per_bin`]): at most one
/// frame plus (1 − share) of the frames passed may be unexplained; the
/// reach ends after a bin wholly explained.
fn reach(
    total: &[u32],
    explained: &[u32],
    k: usize,
    share: f64,
    (from, until): (usize, usize),
    l: usize,
) -> usize {
    let down = until < from;
    let (mut seen, mut bad, mut best) = (0.0, 0.0, from);
    let mut i = from;
    while i != until {
        let bin = if down { i - 1 } else { i };
        seen += f64::from(total[bin]);
        bad += f64::from(total[bin] - explained[bin * k + l]);
        if bad > 1.0 + (1.0 - share) * seen {
            break;
        }
        i = if down { i - 1 } else { i + 1 };
        if total[bin] == explained[bin * k + l] {
            best = i;
        }
    }
    best
}

/// The summed mismatch of a labelling (`cost`: bins × `labels`; a label
/// beyond the last counts as idle).
fn mismatch_of(labelling: &[usize], cost: &[f64], labels: usize) -> f64 {
    labelling
        .iter()
        .enumerate()
        .map(|(b, &l)| cost[b * labels + l.min(labels - 1)])
        .sum()
}

/// The criterion of a labelling: its bins' mismatches, the switches and
/// the statements (associations used).
fn criterion(labelling: &[usize], cost: &[f64], labels: usize, p: &SegmentParams) -> f64 {
    let mismatch = mismatch_of(labelling, cost, labels);
    let switches = labelling.windows(2).filter(|w| w[0] != w[1]).count();
    let mut used = vec![false; labels];
    for &l in labelling {
        used[l] = true;
    }
    let statements = used[..labels - 1].iter().filter(|u| **u).count();
    mismatch + p.switch_cost_s * switches as f64 + p.statement_cost_s * statements as f64
}

/// The domain of every association state in a labelling of bins of `bin`
/// over `range` (interval ends within `edge_margin` of the range's ends
/// left open).
fn domains_of(
    labelling: &[usize],
    k: usize,
    (lo, hi): (f64, f64),
    bin: f64,
    p: &SegmentParams,
) -> Vec<Option<Domain>> {
    let bins = labelling.len();
    let mut domains: Vec<Option<Domain>> = vec![None; k];
    let mut b = 0;
    while b < bins {
        let l = labelling[b];
        let start = b;
        while b < bins && labelling[b] == l {
            b += 1;
        }
        if l >= k {
            continue;
        }
        let a = lo + start as f64 * bin;
        let z = lo + b as f64 * bin;
        let a = if start == 0 || a - lo <= p.edge_margin {
            f64::NEG_INFINITY
        } else {
            a
        };
        let z = if b == bins || hi - z <= p.edge_margin {
            f64::INFINITY
        } else {
            z
        };
        domains[l]
            .get_or_insert_with(Domain::default)
            .intervals
            .push((a, z));
    }
    domains
}

/// The body's turn described by the gaze's labelling instead of its own:
/// `mapped` gives every bin the turn's state toward the target the head
/// looks at there (idle where the head is). Shared with the gaze, the
/// turn's statements and switches are the branch's, so they cost nothing
/// more; it is taken when its frames' mismatch alone is no more than the
/// turn's own full criterion (mismatch, switches and statements). A
/// person turns the trunk after the head onto the same target, and a turn
/// that the demonstration cannot tell from the gaze's is written as one
/// branch with it, not as a second set of intervals a few centimetres off.
pub(crate) fn follow(
    own: &Segmentation,
    ev: &Evidence<'_>,
    d: &[f64],
    dt: f64,
    p: &SegmentParams,
    shared: &SharedBins<'_>,
    mapped: &[usize],
) -> Option<Segmentation> {
    let labels = ev.k + 1;
    let bins = own.labelling.len();
    if bins == 0 || mapped.len() != bins || own.bin_cost.len() != bins * labels {
        return None;
    }
    if mapped == own.labelling.as_slice() {
        return None;
    }
    let bin = p.bin.max(1e-4);
    // At the turn's own delay, or when that does not explain it, at the
    // delay up to `follow_lag_s` later (in the delay search's coarse steps,
    // two `delay_step_s`) that explains it best: the trunk joins the gaze
    // late, onto the same target a step or two after it.
    let mut best = (
        mismatch_of(mapped, &own.bin_cost, labels),
        own.delay_s,
        None,
    );
    let step = 2.0 * p.delay_step_s;
    let explained = best.0 <= own.cost;
    let steps = if p.follow_lag_s.is_finite() && step > 0.0 && !explained {
        (p.follow_lag_s / step).round().clamp(0.0, 100.0) as usize
    } else {
        0
    };
    for i in 1..=steps {
        let delay_s = own.delay_s + i as f64 * step;
        let cost = bin_costs(
            ev,
            d,
            Binning::fine(delay_s, dt, shared.range.0, bins, bin),
            dt,
            p,
        );
        let mismatch = mismatch_of(mapped, &cost, labels);
        if mismatch < best.0 {
            best = (mismatch, delay_s, Some(cost));
        }
    }
    let (mismatch, delay_s, later) = best;
    if mismatch.is_nan() || mismatch > own.cost {
        return None;
    }
    let binning = Binning::fine(delay_s, dt, shared.range.0, bins, bin);
    Some(Segmentation {
        delay_s,
        domains: domains_of(mapped, ev.k, shared.range, bin, p),
        cost: mismatch,
        ambiguities: ambiguities(ev, d, binning, dt, mapped),
        labelling: mapped.to_vec(),
        bin_cost: later.unwrap_or_else(|| own.bin_cost.clone()),
    })
}

/// The segments of `labelling` another state explains as well.
fn ambiguities(
    ev: &Evidence<'_>,
    d: &[f64],
    binning: Binning,
    dt: f64,
    labelling: &[usize],
) -> Vec<Ambiguity> {
    let Binning {
        stride, lo, bins, ..
    } = binning;
    let k = ev.k.min(32);
    // Per bin: frames, and frames on which state j is as good as the label.
    let mut total = vec![0u32; bins];
    let mut alias = vec![0u32; bins * k];
    for (t, b) in binning.frames(ev, d) {
        let l = labelling[b];
        let mask = ev.masks.get(t).copied().unwrap_or(0);
        if l >= k || (mask & (1 << l) == 0 && ev.path[t] != l) {
            continue;
        }
        total[b] += 1;
        for j in (0..k).filter(|&j| j != l && mask & (1 << j) != 0) {
            alias[b * k + j] += 1;
        }
    }
    let mut out = Vec::new();
    let mut b = 0;
    while b < bins {
        let l = labelling[b];
        let first = b;
        while b < bins && labelling[b] == l {
            b += 1;
        }
        if l >= k {
            continue;
        }
        let frames: u32 = total[first..b].iter().sum();
        if frames == 0 {
            continue;
        }
        let alternatives: Vec<(usize, f64)> = (0..k)
            .filter_map(|j| {
                let n: u32 = (first..b).map(|i| alias[i * k + j]).sum();
                let share = f64::from(n) / f64::from(frames);
                (j != l && share >= AMBIGUOUS_SHARE).then_some((j, share))
            })
            .collect();
        if !alternatives.is_empty() {
            out.push(Ambiguity {
                d: (lo + first as f64 * binning.bin, lo + b as f64 * binning.bin),
                chosen: l,
                alternatives,
                seconds: f64::from(frames) * dt * stride.max(1) as f64,
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn evidence<'a>(path: &'a [usize], masks: &'a [u32], k: usize) -> Evidence<'a> {
        Evidence {
            path,
            masks,
            rejected: &[],
            fallback: &[],
            target_bits: &[],
            others: &[],
            k,
            starts: &[],
            settled: &[],
        }
    }

    #[test]
    fn a_switch_inside_an_exact_tie_settles_the_tied_states() {
        // Decoded 0 on frames 0..100, 1 on 100..200, idle (k = 2) from 200
        // to 260, then 0 again. States 0 and 1 tie on frames 40..160 (the
        // stop ties with itself everywhere: bit 1).
        let path: Vec<usize> = (0..300)
            .map(|t| match t {
                0..100 => 0,
                100..200 => 1,
                200..260 => 2,
                _ => 0,
            })
            .collect();
        let ties: Vec<u32> = (0..300)
            .map(|t| if (40..160).contains(&t) { 0b11 } else { 0b10 })
            .collect();
        let settled = tied_switches(&path, &ties, &[], 2);
        // Before the switch the other state settles, after it the first.
        assert!((40..100).all(|t| settled[t] == 0b10));
        assert!((100..160).all(|t| settled[t] == 0b01));
        // Outside the tie, and around the switches through idle, nothing.
        assert!((0..40).chain(160..300).all(|t| settled[t] == 0));
        // A pooled recording starting at frame 120 ends the stretch there,
        // and one starting at the switch itself keeps it from settling.
        let split = tied_switches(&path, &ties, &[120], 2);
        assert!((100..120).all(|t| split[t] == 0b01));
        assert!((120..160).all(|t| split[t] == 0));
        assert!(tied_switches(&path, &ties, &[100], 2)
            .iter()
            .all(|&b| b == 0));
        // Mismatched lengths: none.
        assert!(tied_switches(&path, &ties[..10], &[], 2).is_empty());
    }

    #[test]
    fn the_term_table_gives_bin_costs_bit_for_bit() {
        // Random evidence (an LCG), every kind of term, some NaN `d`.
        let mut x = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            x = x
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (x >> 33) as u32
        };
        for k in [1usize, 3, 5, 8] {
            let n = 3000;
            let path: Vec<usize> = (0..n).map(|_| next() as usize % (k + 1)).collect();
            let masks: Vec<u32> = (0..n).map(|_| next() & ((1 << k) - 1)).collect();
            let rejected: Vec<u32> = (0..n).map(|_| next() & ((1 << (k + 1)) - 1)).collect();
            let fallback: Vec<u8> = (0..n)
                .map(|_| match next() % 3 {
                    0 => crate::activation::NO_FALLBACK,
                    _ => (next() as usize % k) as u8,
                })
                .collect();
            let others: Vec<u8> = (0..n).map(|_| (next() % 8) as u8).collect();
            let target_bits: Vec<u8> = (0..=k).map(|s| [0, 1, 2, 4][s % 4]).collect();
            // Gathered at stride 7: entry i is frame 7i of `d`.
            let d: Vec<f64> = (0..n * 7)
                .map(|i| {
                    if i % 97 == 5 {
                        f64::NAN
                    } else {
                        f64::from(next() % 6000) * 0.001
                    }
                })
                .collect();
            let ev = Evidence {
                path: &path,
                masks: &masks,
                rejected: &rejected,
                fallback: &fallback,
                target_bits: &target_bits,
                others: &others,
                k,
                starts: &[1000],
                settled: &[],
            };
            let p = SegmentParams::default();
            let (dt, stride) = (0.01, 7);
            let table = TermTable::new(&ev, dt * stride as f64, &p).expect("a table");
            for shift in [0, 3, 40] {
                let binning = Binning {
                    shift,
                    stride,
                    lo: 0.0,
                    bins: 300,
                    bin: 0.02,
                    gathered: true,
                };
                let a = bin_costs(&ev, &d, binning, dt, &p);
                let frame_bins: Vec<u32> = {
                    let mut v = vec![u32::MAX; n];
                    for (t, b) in binning.frames(&ev, &d) {
                        v[t] = b as u32;
                    }
                    v
                };
                let shared = SharedBins::new(&d, n * stride, &[1000], dt, &p);
                // The shared bins are `Binning::frames`'s, found for all
                // steps at once or for one.
                let one = shared.frame_bins(&[shift], binning);
                assert_eq!(one[0], frame_bins);
                for step in [0, 3, 16] {
                    let at = Binning {
                        shift: shared.shift(step),
                        ..binning
                    };
                    let alone = shared.frame_bins(&[at.shift], at).remove(0);
                    assert_eq!(shared.bins(step, at), &alone[..]);
                }
                let b = table.costs(&frame_bins, 300);
                let bits = |v: &[f64]| v.iter().map(|c| c.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&a), bits(&b), "k {k} shift {shift}");
            }
        }
    }

    /// d falls from 6 to 0 over 60 s at 100 Hz; `label(d)` per frame.
    /// The default criterion without a reaction delay.
    fn no_delay() -> SegmentParams {
        SegmentParams {
            max_delay_s: 0.0,
            ..Default::default()
        }
    }

    /// A fast visitor: d falls from 6 to 0 in 6 s at 100 Hz; `label(d)`.
    fn fast(label: impl Fn(f64) -> usize) -> (Vec<f64>, Vec<usize>) {
        let d: Vec<f64> = (0..600).map(|i| 6.0 - i as f64 * 0.01).collect();
        let path = d.iter().map(|&x| label(x)).collect();
        (d, path)
    }

    #[test]
    fn an_alias_settles_after_its_run_length_in_one_decoded_run() {
        // 10 s decoded 0 with 1 aliased throughout, then 1 s decoded 1,
        // then a new recording at frame 1100 decoded 0 with the alias.
        let path: Vec<usize> = (0..1600)
            .map(|t| if (1000..1100).contains(&t) { 1 } else { 0 })
            .collect();
        let masks = vec![0b11u32; path.len()];
        let settled = settled_aliases(&path, &masks, &[1100], 0.01, 5.0);
        let bit = |t: usize| settled[t] & 0b10 != 0;
        assert!(!bit(0) && !bit(499) && bit(500) && bit(999));
        // The decoded state is never its own alias; a new run and a new
        // recording start over.
        assert!((1000..1100).all(|t| settled[t] & 0b01 == 0 && !bit(t)));
        assert!(!bit(1100) && !bit(1600 - 1));
        assert!(settled_aliases(&path, &masks, &[], 0.01, f64::INFINITY).is_empty());
    }

    #[test]
    fn a_still_arm_leaving_pointing_writes_no_island() {
        // An approach: d 6 → 3 in 10 s decoded 1 (a frozen arm); then a
        // visitor who leaves, d 3 → 8 in 15 s, decoded 0 (pointing, held by
        // persistence) with 1 aliased on every frame (the arm froze aimed).
        let approach = 1000;
        let mut d: Vec<f64> = (0..approach).map(|i| 6.0 - 0.003 * i as f64).collect();
        d.extend((0..1500).map(|i| 3.0 + 5.0 * i as f64 / 1500.0));
        let path: Vec<usize> = (0..d.len()).map(|t| usize::from(t < approach)).collect();
        let masks: Vec<u32> = path
            .iter()
            .map(|&s| if s == 0 { 0b11 } else { 0b10 })
            .collect();
        let starts = [approach];
        let p = no_delay();
        let segment_as = |settled: &[u32]| {
            let ev = Evidence {
                starts: &starts,
                settled,
                ..evidence(&path, &masks, 2)
            };
            segment(&ev, &d, 0.01, &p)
        };
        // Every aliased second costs: the leaving visitor's far range,
        // which the approach never reached, is an island of pointing.
        let plain = segment_as(&[]);
        assert!(
            plain.domains[0].as_ref().is_some_and(|x| x.contains(7.0)),
            "{plain:?}"
        );
        // Settled after 5 s, the persistence no longer outweighs a segment.
        let settled = settled_aliases(&path, &masks, &starts, 0.01, p.arm_alias_run_s);
        let capped = segment_as(&settled);
        assert!(capped.domains[0].is_none(), "{capped:?}");
        assert!(capped.domains[1]
            .as_ref()
            .is_some_and(|x| x.contains(7.0) && x.contains(4.0)));
    }

    /// The gaze's segmentation of a head decoded on state 0 above `at`
    /// and on state 1 below, with no alias.
    fn gaze_switching_at(d: &[f64], at: f64, p: &SegmentParams) -> Segmentation {
        let path: Vec<usize> = d.iter().map(|&x| usize::from(x < at)).collect();
        let masks: Vec<u32> = path.iter().map(|&s| 1 << s).collect();
        segment(&evidence(&path, &masks, 2), d, 0.01, p)
    }

    #[test]
    fn a_turn_the_gaze_explains_follows_the_gazes_switch() {
        // The head switches from state 0 to 1 at d = 3.0; the body's turn
        // is decoded switching at 2.7, with both states aliased in between
        // (the trunk lags the head onto the new target).
        let (d, path) = fast(|x| usize::from(x < 2.7));
        let p = no_delay();
        let shared = SharedBins::new(&d, d.len(), &[], 0.01, &p);
        let head = gaze_switching_at(&d, 3.0, &p);
        let aliased: Vec<u32> = d
            .iter()
            .zip(&path)
            .map(|(&x, &s)| {
                if (2.7..3.0).contains(&x) {
                    0b11
                } else {
                    1 << s
                }
            })
            .collect();
        let turn_ev = evidence(&path, &aliased, 2);
        let own = segment(&turn_ev, &d, 0.01, &p);
        assert!(own.domains[1].as_ref().is_some_and(|x| !x.contains(2.85)));
        assert!(head.domains[1].as_ref().is_some_and(|x| x.contains(2.85)));
        let followed = follow(&own, &turn_ev, &d, 0.01, &p, &shared, &head.labelling)
            .expect("the gaze's labelling explains the turn as well");
        assert_eq!(followed.domains, head.domains);
        assert!(followed.cost <= own.cost);
        // Where the turn's frames say otherwise (no alias), it keeps its own.
        let clear: Vec<u32> = path.iter().map(|&s| 1 << s).collect();
        let turn_ev = evidence(&path, &clear, 2);
        let own = segment(&turn_ev, &d, 0.01, &p);
        // (2.8 s before the turn: more than `follow_lag_s` can bridge.)
        let head = gaze_switching_at(&d, 5.5, &p);
        assert!(follow(&own, &turn_ev, &d, 0.01, &p, &shared, &head.labelling).is_none());
    }

    #[test]
    fn a_turn_that_lags_the_gaze_follows_it_at_a_later_delay() {
        // The head switches from state 0 to 1 at d = 3.0; the trunk turns
        // onto the same target 1.6 s later (d = 1.4 for this 1 m/s
        // visitor), its frames clear of any alias: more mismatched frames
        // at its own delay than its own labelling's price.
        let (d, path) = fast(|x| usize::from(x < 1.4));
        let p = no_delay();
        let shared = SharedBins::new(&d, d.len(), &[], 0.01, &p);
        let head = gaze_switching_at(&d, 3.0, &p);
        let clear: Vec<u32> = path.iter().map(|&s| 1 << s).collect();
        let turn_ev = evidence(&path, &clear, 2);
        let own = segment(&turn_ev, &d, 0.01, &p);
        assert!(own.domains[1].as_ref().is_some_and(|x| !x.contains(2.0)));
        let followed = follow(&own, &turn_ev, &d, 0.01, &p, &shared, &head.labelling)
            .expect("a later delay explains the turn by the gaze's switch");
        assert_eq!(followed.domains, head.domains);
        // The lag is found as far as it is allowed (1 s of the 1.6 s).
        assert!(
            (followed.delay_s - 1.0).abs() < 0.06,
            "{}",
            followed.delay_s
        );
        // Without the lag, the turn keeps its own switch.
        let strict = SegmentParams {
            follow_lag_s: 0.0,
            ..p
        };
        assert!(follow(&own, &turn_ev, &d, 0.01, &strict, &shared, &head.labelling).is_none());
    }

    #[test]
    fn a_brief_idle_switch_between_two_associations_is_bridged() {
        // State 0 above d = 3.4, idle (2) down to 3.0, state 1 below: the
        // 0.4 m the head takes to go from one target to the other.
        let (d, path) = fast(|x| {
            if x > 3.4 {
                0
            } else if x > 3.0 {
                2
            } else {
                1
            }
        });
        let masks: Vec<u32> = path
            .iter()
            .map(|&s| if s < 2 { 1 << s } else { 0 })
            .collect();
        let ev = evidence(&path, &masks, 2);
        let contains = |seg: &Segmentation, s: usize, x: f64| {
            seg.domains[s].as_ref().is_some_and(|dom| dom.contains(x))
        };
        let unbridged = segment(
            &ev,
            &d,
            0.01,
            &SegmentParams {
                switch_gap: 0.0,
                ..no_delay()
            },
        );
        assert!(!contains(&unbridged, 0, 3.2) && !contains(&unbridged, 1, 3.2));
        let bridged = segment(&ev, &d, 0.01, &no_delay());
        assert!(
            contains(&bridged, 0, 3.3) && contains(&bridged, 1, 3.1),
            "{bridged:?}"
        );
        // A free band wider than a switch, and a free end, stay free.
        let mut labels = vec![0, 0, 2, 2, 2, 1, 1, 2, 2];
        assert!(!bridge_switches(&mut labels, 2, &[], 3));
        assert!(bridge_switches(&mut labels, 2, &[], 4));
        assert_eq!(labels, [0, 0, 0, 1, 1, 1, 1, 2, 2]);
    }

    #[test]
    fn a_target_swept_past_on_the_way_is_the_switch() {
        // States: 0 visitor, 1 stand, 2 intercept, 3 freeze (untargeted);
        // idle is 4. The gaze goes from the visitor to the stand across
        // the intercept: its narrow run is the switch, split between them.
        let bits = [1, 2, 4, 0];
        let mut labels = vec![0, 0, 0, 2, 2, 2, 2, 1, 1, 1];
        assert!(!bridge_switches(&mut labels, 4, &bits, 4));
        assert!(bridge_switches(&mut labels, 4, &bits, 5));
        assert_eq!(labels, [0, 0, 0, 0, 0, 1, 1, 1, 1, 1]);
        // A third target between two runs of one target is attended to,
        // not swept past (the gaze leaves and comes back); an untargeted
        // run (a freeze between two pointings) is a movement of its own.
        for mut labels in [vec![0, 0, 2, 2, 0, 0], vec![0, 0, 3, 3, 1, 1]] {
            let before = labels.clone();
            assert!(!bridge_switches(&mut labels, 4, &bits, 5));
            assert_eq!(labels, before);
        }
    }

    #[test]
    fn a_switch_the_demonstration_cannot_place_goes_to_the_middle() {
        // States: 0 `look_at visitor`, 1 `look_at stand` (idle is 2). The
        // visitor walks in (d 6 → 2 in 4 s, decoded 0), in line with the
        // stand from d = 3.3 on (the stand explains the gaze too). Then
        // the visitor walks back out slowly (d 1 → 6 in 15 s): decoded 1,
        // the visitor in line with the stand up to d = 4.2 and clear of
        // it below d = 1.5, where only the stand explains the gaze.
        // Nothing shows where in [1.5, 3.3] the gaze switched targets.
        let mut d = Vec::new();
        let (mut path, mut masks) = (Vec::new(), Vec::new());
        for i in 0..400 {
            let x = 6.0 - i as f64 * 0.01;
            d.push(x);
            path.push(0);
            masks.push(if x < 3.3 { 0b11 } else { 0b01 });
        }
        for i in 0..1500 {
            let x = 1.0 + i as f64 * (5.0 / 1500.0);
            d.push(x);
            path.push(if x > 4.2 { 0 } else { 1 });
            masks.push(if x > 4.2 {
                0b01
            } else if x > 1.5 {
                0b11
            } else {
                0b10
            });
        }
        let ev = evidence(&path, &masks, 2);
        let switch = |p: &SegmentParams| {
            let seg = segment(&ev, &d, 0.01, p);
            let stand = seg.domains[1].clone().expect("the stand");
            let visitor = seg.domains[0].clone().expect("the visitor");
            assert_eq!((stand.intervals.len(), visitor.intervals.len()), (1, 1));
            assert_eq!(stand.intervals[0].1, visitor.intervals[0].0, "{seg:?}");
            visitor.intervals[0].0
        };
        // Left where the labelling puts it: at the end the slower pass
        // favours.
        let at_end = switch(&SegmentParams {
            switch_share: 0.0,
            ..no_delay()
        });
        assert!((at_end - 3.3).abs() < 0.06, "{at_end}");
        // Centred: halfway between 1.5 and 3.3.
        let centred = switch(&no_delay());
        assert!((centred - 2.4).abs() < 0.06, "{centred}");
        // A switch the frames do place stays: decoded 0 above 3.0, 1
        // below, each explaining only itself.
        let (d, path) = fast(|x| usize::from(x <= 3.0));
        let masks: Vec<u32> = path.iter().map(|&s| 1 << s).collect();
        let seg = segment(&evidence(&path, &masks, 2), &d, 0.01, &no_delay());
        let visitor = seg.domains[0].clone().expect("the visitor");
        assert!((visitor.intervals[0].0 - 3.0).abs() < 0.03, "{seg:?}");
    }

    #[test]
    fn a_brief_unmistakable_activation_survives_parsimony() {
        // 0.45 s of state 1 (a short wave) in state 0 (a frozen arm): less
        // than its segments' and statement's price (1 s) as mere mismatches,
        // more once its frames reject state 0 outright.
        let inside = |x: f64| (3.0..3.45).contains(&x);
        let (d, path) = fast(|x| usize::from(inside(x)));
        let masks: Vec<u32> = path.iter().map(|&s| 1 << s).collect();
        let plain = segment(&evidence(&path, &masks, 2), &d, 0.01, &no_delay());
        assert!(plain.domains[1].is_none(), "{:?}", plain.domains);
        let rejected: Vec<u32> = path.iter().map(|&s| u32::from(s == 1)).collect();
        let ev = Evidence {
            rejected: &rejected,
            ..evidence(&path, &masks, 2)
        };
        let kept = segment(&ev, &d, 0.01, &no_delay());
        let wave = kept.domains[1].as_ref().expect("the wave is kept");
        assert!(wave.contains(3.2) && !wave.contains(3.7) && !wave.contains(2.7));
    }

    #[test]
    fn a_moving_resource_decoded_idle_is_not_left_free() {
        // The arm moves in d ∈ [3.0, 3.45] (a raise too short to oscillate):
        // decoded idle, state 0 rejected, state 1 its best explanation.
        let inside = |x: f64| (3.0..3.45).contains(&x);
        let (d, path) = fast(|x| if inside(x) { 2 } else { 0 });
        let masks: Vec<u32> = path.iter().map(|&s| if s == 0 { 1 } else { 0 }).collect();
        // State 0 rejected; idle too, once it has a stand-in (detection's
        // rule: moving is not being left free).
        let rejected: Vec<u32> = path.iter().map(|&s| u32::from(s == 2)).collect();
        let free = Evidence {
            rejected: &rejected,
            ..evidence(&path, &masks, 2)
        };
        let s = segment(&free, &d, 0.01, &no_delay());
        // Without a stand-in the gap stays free (no statement there).
        assert!(s.domains[1].is_none());
        assert!(!s.domains[0].as_ref().is_some_and(|a| a.contains(3.2)));
        let fallback: Vec<u8> = path
            .iter()
            .map(|&s| {
                if s == 2 {
                    1
                } else {
                    crate::activation::NO_FALLBACK
                }
            })
            .collect();
        let rejected: Vec<u32> = path
            .iter()
            .map(|&s| if s == 2 { 0b101 } else { 0 })
            .collect();
        let ev = Evidence {
            fallback: &fallback,
            rejected: &rejected,
            ..free
        };
        let s = segment(&ev, &d, 0.01, &no_delay());
        let raise = s.domains[1].as_ref().expect("the raise is an association");
        assert!(raise.contains(3.2));
    }

    fn approach(label: impl Fn(f64) -> usize) -> (Vec<f64>, Vec<usize>) {
        let d: Vec<f64> = (0..6000).map(|i| 6.0 - i as f64 * 0.001).collect();
        let path = d.iter().map(|&x| label(x)).collect();
        (d, path)
    }

    #[test]
    fn branch_consistency_picks_the_target_the_others_share() {
        // States: 0 `go_toward visitor`, 1 `go_toward stand`, 2 `go_stop`.
        // Decoded 1, except 10 s at [2, 3] m decoded 0 with 1 as an alias
        // (the visitor in line with the stand).
        let (d, path) = approach(|x| if (2.0..3.0).contains(&x) { 0 } else { 1 });
        let masks: Vec<u32> = path
            .iter()
            .map(|&s| if s == 0 { 0b11 } else { 0b10 })
            .collect();
        let bits = [1u8, 2, 0];
        let alone = Evidence {
            target_bits: &bits,
            ..evidence(&path, &masks, 3)
        };
        let s = segment(&alone, &d, 0.01, &no_delay());
        assert!(s.domains[0].as_ref().is_some_and(|a| a.contains(2.5)));
        // The other resources are decoded with the stand there: the aliased
        // stand is chosen, and the stretch does not split the walk.
        let others = vec![2u8; path.len()];
        let shared = Evidence {
            others: &others,
            ..alone
        };
        let s = segment(&shared, &d, 0.01, &no_delay());
        assert!(s.domains[0].is_none(), "{:?}", s.domains);
        assert_eq!(s.domains[1].as_ref().map(|a| a.intervals.len()), Some(1));
    }

    #[test]
    fn branch_consistency_never_argues_for_an_aliased_stop() {
        // States: 0 `go_toward visitor`, 1 `go_toward stand`, 2 `go_stop`;
        // one frame, one bin, the other resources on the visitor.
        let bits = [1u8, 2, 0];
        let others = [1u8];
        let d = [3.0];
        let binning = Binning {
            shift: 0,
            stride: 1,
            lo: 2.0,
            bins: 1,
            bin: 2.0,
            gathered: false,
        };
        let p = SegmentParams::default();
        let cost = |decoded: usize, masks: u32| {
            let path = [decoded];
            let masks = [masks];
            let ev = Evidence {
                target_bits: &bits,
                others: &others,
                ..evidence(&path, &masks, 3)
            };
            bin_costs(&ev, &d, binning, 1.0, &p)
        };
        // Standing where a walk to the stand ended (decoded the stand, the
        // stop an alias): no candidate has the visitor, so the stand keeps
        // its claim and the stop pays its alias cost.
        let c = cost(1, 0b110);
        assert!(c[1].abs() < 1e-12, "{c:?}");
        assert!((c[2] - p.alias_cost).abs() < 1e-12, "{c:?}");
        // With the visitor among the candidates, the stand pays for its
        // target no other resource has.
        let c = cost(1, 0b111);
        assert!((c[1] - p.branch_cost).abs() < 1e-12, "{c:?}");
        assert!((c[0] - p.alias_cost).abs() < 1e-12, "{c:?}");
        // A decoded stop (a freeze between two walks) keeps its claim
        // against an aliased target no other resource has.
        let c = cost(2, 0b110);
        assert!(c[2].abs() < 1e-12, "{c:?}");
        assert!((c[1] - p.alias_cost - p.branch_cost).abs() < 1e-12, "{c:?}");
    }

    #[test]
    fn a_fragmented_interval_set_collapses() {
        // State 0 below 3 m, state 1 above, with islands of the other state
        // 5–15 cm wide sprinkled in both halves (what a noisy decoder gives).
        let (d, path) = approach(|x| {
            let island = ((x * 10.0) as usize).is_multiple_of(7) && (x * 100.0) % 10.0 < 1.0;
            match (x < 3.0, island) {
                (true, false) | (false, true) => 0,
                _ => 1,
            }
        });
        let masks = vec![0u32; path.len()];
        let s = segment(
            &evidence(&path, &masks, 2),
            &d,
            0.01,
            &SegmentParams {
                max_delay_s: 0.0,
                ..Default::default()
            },
        );
        let a = s.domains[0].as_ref().expect("state 0");
        let b = s.domains[1].as_ref().expect("state 1");
        assert_eq!(a.intervals.len(), 1, "{a:?}");
        assert_eq!(b.intervals.len(), 1, "{b:?}");
        assert!((a.intervals[0].1 - 3.0).abs() < 0.05, "{a:?}");
        assert_eq!(a.intervals[0].0, f64::NEG_INFINITY);
    }

    #[test]
    fn an_aliased_stretch_keeps_the_persistent_label() {
        // Decoded: 0 everywhere except a 5 s stretch at [2, 2.5] m decoded
        // as 1 while 0 explains it as well (the mask); and 1 is not aliased
        // anywhere else. The persistent state 0 keeps the stretch.
        let (d, path) = approach(|x| usize::from((2.0..2.5).contains(&x)));
        let masks: Vec<u32> = path
            .iter()
            .map(|&s| if s == 1 { 0b11 } else { 0b01 })
            .collect();
        let s = segment(&evidence(&path, &masks, 2), &d, 0.01, &Default::default());
        assert!(s.domains[1].is_none(), "{:?}", s.domains);
        let a = s.domains[0].as_ref().expect("state 0");
        assert_eq!(a.intervals, vec![(f64::NEG_INFINITY, f64::INFINITY)]);
        // Without the alias evidence, the stretch is its own statement.
        let masks: Vec<u32> = path.iter().map(|&s| 1 << s).collect();
        let s = segment(&evidence(&path, &masks, 2), &d, 0.01, &Default::default());
        assert!(s.domains[1].is_some(), "{:?}", s.domains);
    }

    #[test]
    fn a_visitor_standing_still_weighs_one_situation() {
        // The visitor walks in from 6 m to 0.5 m in 6 s (state 0), then
        // stands at 0.5 m for 10 s, decoded 1 with 0 explaining it as
        // well (the targets all in one place at the end of an approach).
        // Ten seconds in one bin are one situation: state 0 keeps it.
        let mut d: Vec<f64> = (0..550).map(|i| 6.0 - i as f64 * 0.01).collect();
        let mut path = vec![0usize; d.len()];
        d.extend(std::iter::repeat_n(0.5, 1000));
        path.extend(std::iter::repeat_n(1, 1000));
        let masks: Vec<u32> = path
            .iter()
            .map(|&s| if s == 1 { 0b11 } else { 0b01 })
            .collect();
        let s = segment(&evidence(&path, &masks, 2), &d, 0.01, &no_delay());
        assert!(s.domains[1].is_none(), "{:?}", s.domains);
        // Counted frame by frame, the ten seconds make their own interval.
        let uncapped = SegmentParams {
            bin_cap_s: f64::INFINITY,
            ..no_delay()
        };
        let s = segment(&evidence(&path, &masks, 2), &d, 0.01, &uncapped);
        assert!(s.domains[1].is_some(), "{:?}", s.domains);
    }

    #[test]
    fn an_unidentifiable_segment_is_reported() {
        // Below 2 m state 1 is decoded, and state 0 explains every one of
        // those frames as well (a reached target and a stop).
        let (d, path) = approach(|x| usize::from(x < 2.0));
        let masks: Vec<u32> = path
            .iter()
            .map(|&s| if s == 1 { 0b11 } else { 0b01 })
            .collect();
        // (The body's walk, whose switches stay where the labelling put
        // them: see `SegmentParams::switch_share`.)
        let p = SegmentParams {
            statement_cost_s: 0.0,
            alias_cost: 1.0,
            switch_share: 0.0,
            ..Default::default()
        };
        let s = segment(&evidence(&path, &masks, 2), &d, 0.01, &p);
        assert_eq!(s.ambiguities.len(), 1, "{:?}", s.ambiguities);
        let a = &s.ambiguities[0];
        assert_eq!(a.chosen, 1);
        assert_eq!(a.alternatives.len(), 1);
        assert_eq!(a.alternatives[0].0, 0);
        assert!(a.d.1 <= 2.05 && a.seconds > 15.0, "{a:?}");
    }

    #[test]
    fn the_delay_is_recovered_where_d_comes_back() {
        // The visitor approaches (6 → 1 m), then leaves (1 → 6 m), at 0.5
        // m/s; the demonstrator switches from state 1 to 0 when d crosses
        // 3 m, 0.3 s late each time.
        let dt = 0.01;
        let n = 2000;
        let d: Vec<f64> = (0..n)
            .map(|i| {
                let t = i as f64 * dt;
                if t < 10.0 {
                    6.0 - 0.5 * t
                } else {
                    1.0 + 0.5 * (t - 10.0)
                }
            })
            .collect();
        let lag = 30;
        let path: Vec<usize> = (0..n)
            .map(|i: usize| usize::from(d[i.saturating_sub(lag)] >= 3.0))
            .collect();
        let masks: Vec<u32> = path.iter().map(|&s| 1 << s).collect();
        let p = SegmentParams {
            delay_prior_weight: 0.1,
            ..Default::default()
        };
        let s = segment(&evidence(&path, &masks, 2), &d, dt, &p);
        assert!((s.delay_s - 0.3).abs() <= 0.1, "delay {}", s.delay_s);
        let a = s.domains[0].as_ref().expect("state 0");
        assert!((a.intervals[0].1 - 3.0).abs() < 0.06, "{a:?}");
    }
}
