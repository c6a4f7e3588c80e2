//! Target-primitive activation detection (Algorithm LRPD, lines 3 and 5):
//! per resource, an HMM whose states are that resource's associations, with
//! the inverse models' Gaussian emissions, decoded by Viterbi.
//!
//! **Transitions.** The paper uses a uniform matrix. We default to a sticky
//! one (self-transition probability [`DEFAULT_STAY`]): on simulated
//! demonstrations with ground truth it recovers the labels better, because
//! a person keeps doing what they do for many frames at 100 Hz (measured by
//! the `activation_accuracy_uniform_vs_sticky` test, which asserts it and
//! prints both figures).

use crate::evaluate::segment::ALIAS_NATS;
use crate::features::{compute_range_with, FeatureScratch, FrameFeatures};
use crate::hmm::{HmmError, StreamingViterbi, Transitions};
use crate::inverse::{
    log_emissions_into, reads_hand_windows, Association, InverseParams, Primitive,
};
use crate::vocabulary::Target;
use playful::Library;

/// The default self-transition probability of the sticky HMM.
pub const DEFAULT_STAY: f64 = 0.998;

/// The transitions of the learner's per-resource HMMs: the structured
/// matrices the streaming decoder runs in O(T·K) memory-light passes (an
/// arbitrary dense matrix, [`Transitions::Dense`], would need the O(T·K²)
/// whole-recording decoder and is not offered).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Switching {
    /// Every transition has probability 1/K (the paper's choice).
    Uniform,
    /// Self-transition probability `stay` (in [0, 1]); the rest spread
    /// uniformly over the other states.
    Sticky {
        /// Probability of staying in the same state.
        stay: f64,
    },
}

impl Default for Switching {
    /// Sticky, `stay` = [`DEFAULT_STAY`].
    fn default() -> Self {
        Switching::Sticky { stay: DEFAULT_STAY }
    }
}

impl From<Switching> for Transitions {
    fn from(s: Switching) -> Self {
        match s {
            Switching::Uniform => Transitions::Uniform,
            Switching::Sticky { stay } => Transitions::Sticky { stay },
        }
    }
}

/// One resource's associations (the HMM states) and its decoded activations.
#[derive(Debug, Clone, PartialEq)]
pub struct ResourceActivations {
    /// The resource's index in the library.
    pub resource: usize,
    /// The states: (motor index in the library, association).
    pub states: Vec<(usize, Association)>,
    /// The decoded state per frame; `states.len()` is the idle state.
    pub path: Vec<usize>,
    /// The path's log-probability.
    pub log_prob: f64,
    /// Per frame, the association states whose log emission is within
    /// `ALIAS_NATS` of the frame's best state (bit `s` for state `s`;
    /// states past 31 are never marked): which associations explain the
    /// frame as well as the decoded one, for the evaluation's aliasing cost.
    pub masks: Vec<u32>,
    /// Per frame, the association states the frame's evidence rejects
    /// outright: their log emission is more than `REJECT_NATS` below the
    /// best state's (bit `s`, as [`Self::masks`]). Labelling such a frame
    /// with one costs the evaluation more than an ordinary mismatch, so a
    /// brief but unmistakable activation (a short wave) is kept.
    pub rejected: Vec<u32>,
    /// Per frame decoded idle while the resource moves (its stop
    /// primitive rejected), the association explaining the frame best, if
    /// within `FALLBACK_NATS` of idle; `NO_FALLBACK` otherwise. Moving
    /// is not being left free (a free resource holds still), so the
    /// evaluation counts such a frame for its best association, as an
    /// alias, and against leaving the resource free: a brief raise-and-wave
    /// too short to be recognised is not written as no statement.
    pub fallback: Vec<u8>,
    /// Per frame, the association states whose log emission equals that
    /// of the resource's first stop state (within `TIE_NATS`, 10⁻⁹ nats; bit `s`,
    /// as [`Self::masks`]; the stop among them; empty without a stop state):
    /// models that reduce to the same residual there (`go_stop` and
    /// `go_toward` a target the person walked to and stands at), between
    /// which the decoder's choice of where to switch is floating-point
    /// rounding, not evidence (see `evaluate::segment::tied_switches`).
    pub ties: Vec<u32>,
}

/// Two log emissions this close are equal ([`ResourceActivations::ties`]),
/// nats: far below any difference the evidence makes, far above the
/// rounding of one residual.
pub const TIE_NATS: f64 = 1e-9;

/// [`ResourceActivations::fallback`] of a frame without one.
pub const NO_FALLBACK: u8 = u8::MAX;

/// How far below idle's log emission a moving frame's best association
/// may be to stand in for it, nats.
pub const FALLBACK_NATS: f64 = 3.0;

/// A state is rejected by a frame ([`ResourceActivations::rejected`]) when
/// its log emission is this many nats below the best state's (about 4 σ).
pub const REJECT_NATS: f64 = 8.0;

/// Idle is rejected by a frame when an association's log emission is this
/// many nats above the idle state's constant one.
pub const IDLE_REJECT_NATS: f64 = 3.0;

/// Errors of the detection step.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ActivationError {
    /// The library has a primitive no inverse model exists for.
    #[error(
        "no inverse model for primitive `{0}` (the learner knows the Pepper library's primitives)"
    )]
    NoInverseModel(String),
    /// The library has a target the demonstration does not record.
    #[error(
        "the demonstration does not record target `{0}` (it records visitor, stand and intercept)"
    )]
    UnknownTarget(String),
    /// The decoder failed.
    #[error("decoding failed: {0}")]
    Decode(String),
}

/// The associations of every resource of `library`, with their motor index.
pub fn associations(library: &Library) -> Result<Vec<Vec<(usize, Association)>>, ActivationError> {
    let mut targets = Vec::new();
    for t in &library.targets {
        match Target::from_name(&t.name).map(Target::index) {
            Some(i) => targets.push(i),
            None => return Err(ActivationError::UnknownTarget(t.name.clone())),
        }
    }
    let mut out = vec![Vec::new(); library.resources.len()];
    for (mi, m) in library.motors.iter().enumerate() {
        let prim = Primitive::from_name(&m.name)
            .ok_or_else(|| ActivationError::NoInverseModel(m.name.clone()))?;
        if m.targeted {
            for &t in &targets {
                out[m.resource].push((
                    mi,
                    Association {
                        primitive: prim,
                        target: Some(t),
                    },
                ));
            }
        } else {
            out[m.resource].push((
                mi,
                Association {
                    primitive: prim,
                    target: None,
                },
            ));
        }
    }
    Ok(out)
}

/// Frames per block when a demonstration is processed block by block.
pub const BLOCK_FRAMES: usize = 4096;

/// Frames per sub-block whose emission rows are computed and decoded
/// together (their features, ~300 bytes a frame, fit the L1 cache).
const SUB_BLOCK_FRAMES: usize = 64;

/// What [`detect_demo`] returns.
#[derive(Debug, Clone, PartialEq)]
pub struct Detected {
    /// Per resource.
    pub activations: Vec<ResourceActivations>,
    /// Each decoded frame's time, s.
    pub t: Vec<f64>,
    /// Each decoded frame's `d`, m.
    pub d: Vec<f64>,
}

/// Decodes every resource's activations of a demonstration in one pass over
/// blocks of [`BLOCK_FRAMES`] frames: each block's features are computed,
/// turned into each resource's emission rows and fed to that resource's
/// [`StreamingViterbi`], then dropped. Memory holds the backpointers (one
/// byte per state and frame), never every frame's features or the whole
/// emission matrices; the segment clean-up recomputes the emissions of the
/// few short segments it looks at.
///
/// With `every` k > 1, only the recording's frames 0, k, 2k, ... are
/// decoded (the activations, `t` and `d` are theirs), each from its
/// features at the recording's own rate (the windows read every frame),
/// and each decoded frame's evidence weighs k in the decoding, so that the
/// decoder's trade-off between evidence and switching stays per second.
pub fn detect_demo(
    demo: &crate::demo::Demonstration,
    library: &Library,
    params: &InverseParams,
    switching: Switching,
    merge: &SegmentMerge,
    every: usize,
) -> Result<Detected, ActivationError> {
    let transitions = Transitions::from(switching);
    let every = every.max(1);
    let n = demo.frames.len().div_ceil(every);
    let mut ts = Vec::with_capacity(n);
    let mut ds = Vec::with_capacity(n);
    let mut source = DemoFeatures {
        demo,
        every,
        side: params.arm_side,
        block: Vec::with_capacity(BLOCK_FRAMES),
        scratch: FeatureScratch::default(),
    };
    let weight = every as f64;
    let activations = detect_from(
        &mut source,
        library,
        params,
        &transitions,
        merge,
        weight,
        |block| {
            ts.extend(block.iter().map(|f| f.t));
            ds.extend(block.iter().map(|f| f.d));
        },
    )?;
    Ok(Detected {
        activations,
        t: ts,
        d: ds,
    })
}

/// Where detection takes frame features from. A source is cloned for the
/// clean-up on a second thread, once every block has been read (so the
/// clone carries everything the blocks left behind, e.g. the walk memory).
trait FeatureSource: Clone + Send {
    /// Number of frames.
    fn frames(&self) -> usize;
    /// The features of frames `start..end` (clipped); the hand's window
    /// statistics only with `hand` (see [`compute_range_with`]).
    fn range(&mut self, start: usize, end: usize, hand: bool) -> &[FrameFeatures];
    /// The same into a vector of the caller's (cleared first).
    fn range_into(&mut self, start: usize, end: usize, out: &mut Vec<FrameFeatures>);
}

/// Features computed from a demonstration on demand, into one reused
/// buffer: decoded frame `j` is the recording's frame `j * every`.
#[derive(Clone)]
struct DemoFeatures<'a> {
    demo: &'a crate::demo::Demonstration,
    every: usize,
    /// The gesturing arm's side ([`InverseParams::arm_side`]).
    side: f64,
    block: Vec<FrameFeatures>,
    scratch: FeatureScratch,
}

impl DemoFeatures<'_> {
    /// Decoded frames `start..end` as the recording's (clipped).
    fn recorded(&self, start: usize, end: usize) -> (usize, usize) {
        let n = self.demo.frames.len();
        (
            start.saturating_mul(self.every).min(n),
            end.saturating_mul(self.every).min(n),
        )
    }
}

impl FeatureSource for DemoFeatures<'_> {
    fn frames(&self) -> usize {
        self.demo.frames.len().div_ceil(self.every)
    }
    fn range(&mut self, start: usize, end: usize, hand: bool) -> &[FrameFeatures] {
        let (a, b) = self.recorded(start, end);
        let (demo, every, side, block, scratch) = (
            self.demo,
            self.every,
            self.side,
            &mut self.block,
            &mut self.scratch,
        );
        if hand {
            compute_range_with::<true>(demo, a, b, every, side, block, scratch);
        } else {
            compute_range_with::<false>(demo, a, b, every, side, block, scratch);
        }
        &self.block
    }
    fn range_into(&mut self, start: usize, end: usize, out: &mut Vec<FrameFeatures>) {
        let (a, b) = self.recorded(start, end);
        compute_range_with::<true>(
            self.demo,
            a,
            b,
            self.every,
            self.side,
            out,
            &mut self.scratch,
        );
    }
}

/// Recordings of at least this many blocks are decoded on two threads
/// when the machine has two cores or more.
const PARALLEL_FROM_BLOCKS: usize = 4;

/// Where an error of the detection arose, in the order the one-thread
/// decoding meets them: a block's rows (block, sub-block, resource), then
/// a resource's path (after every block). The first one is reported.
type ErrorAt = ((usize, usize, usize, usize), HmmError);

/// One resource's decoder while the blocks stream by, and its per-frame
/// evidence.
struct Decoder<'s> {
    resource: usize,
    /// How many recorded frames each decoded frame stands for: its
    /// emissions weigh that much in the decoding (not in the masks).
    weight: f64,
    states: &'s [(usize, Association)],
    stream: StreamingViterbi,
    /// The resource's stop primitives' states (bit s).
    stops: u32,
    masks: Vec<u32>,
    rejected: Vec<u32>,
    fallback: Vec<u8>,
    ties: Vec<u32>,
}

impl Decoder<'_> {
    /// Feeds sub-block `sub` of block `block`.
    fn push(
        &mut self,
        sub: &[FrameFeatures],
        at: (usize, usize),
        params: &InverseParams,
        idle: f64,
        rows: &mut Vec<f64>,
    ) -> Result<(), ErrorAt> {
        emission_rows(self.states, sub, params, idle, rows);
        let k = self.states.len() + 1;
        alias_masks(
            rows,
            k,
            self.stops,
            &mut self.masks,
            &mut self.rejected,
            &mut self.fallback,
            &mut self.ties,
        );
        if self.weight != 1.0 {
            rows.iter_mut().for_each(|x| *x *= self.weight);
        }
        // The rows are finite: the idle score is checked, and every
        // association's is `emission_of`'s (finite, or a finite penalty).
        self.stream
            .push_finite(rows)
            .map_err(|e| ((0, at.0, at.1, self.resource), e))
    }

    /// The decoded path, cleaned up (see [`merge_short_segments`]) with
    /// the emission rows of its short segments recomputed from `source`.
    fn finish(
        self,
        source: &mut impl FeatureSource,
        params: &InverseParams,
        idle: f64,
        merge: &SegmentMerge,
        rows: &mut Vec<f64>,
    ) -> Result<ResourceActivations, ErrorAt> {
        let k = self.states.len() + 1;
        let path = self
            .stream
            .finish()
            .map_err(|e| ((1, 0, 0, self.resource), e))?;
        let mut states_path = path.states;
        // The clean-up only ever reads frames of segments that are short
        // now: their rows are recomputed, the rest never materialise.
        let mut short = ShortRows::default();
        // Only a resource whose models read the hand's windows needs them
        // (and the hundred frames beyond each end they reach).
        let hand = self
            .states
            .iter()
            .any(|(_, a)| reads_hand_windows(a.primitive));
        for (a, b) in short_segments(&states_path, merge.min_frames) {
            let block = source.range(a, b, hand);
            emission_rows(self.states, block, params, idle, rows);
            short.add(a, b, rows);
        }
        merge_short_segments(
            &mut states_path,
            |t| short.row(t, k),
            merge.min_frames,
            merge.max_loss,
        );
        Ok(ResourceActivations {
            resource: self.resource,
            states: self.states.to_vec(),
            path: states_path,
            log_prob: path.log_prob,
            masks: self.masks,
            rejected: self.rejected,
            fallback: self.fallback,
            ties: self.ties,
        })
    }
}

/// Feeds one block to `decoders`, a few frames at a time, so that the
/// frames' features stay in the L1 cache while each association's model
/// reads them (the same rows, in the same order, as one resource at a
/// time); stops at a decoder's first error.
fn push_block(
    decoders: &mut [Decoder<'_>],
    block: &[FrameFeatures],
    index: usize,
    params: &InverseParams,
    idle: f64,
    rows: &mut Vec<f64>,
) -> Result<(), ErrorAt> {
    for (s, sub) in block.chunks(SUB_BLOCK_FRAMES).enumerate() {
        for d in decoders.iter_mut() {
            d.push(sub, (index, s), params, idle, rows)?;
        }
    }
    Ok(())
}

/// The shared detection: features block by block into every resource's
/// streaming decoder (`each_block` sees every block once, in order), then
/// each resource's path is finished and cleaned up. With two cores and a
/// long recording, a second thread decodes some of the resources (each
/// resource's arithmetic is the same on either thread, so the result is
/// too) while this one computes the features and decodes the others.
fn detect_from(
    source: &mut impl FeatureSource,
    library: &Library,
    params: &InverseParams,
    transitions: &Transitions,
    merge: &SegmentMerge,
    weight: f64,
    mut each_block: impl FnMut(&[FrameFeatures]),
) -> Result<Vec<ResourceActivations>, ActivationError> {
    let decode = |e: HmmError| ActivationError::Decode(e.to_string());
    let assoc = associations(library)?;
    let idle = -0.5 * params.idle_residual * params.idle_residual;
    if !idle.is_finite() {
        return Err(ActivationError::Decode(format!(
            "the idle residual must be finite, found {}",
            params.idle_residual
        )));
    }
    if params.arm_side != 1.0 && params.arm_side != -1.0 {
        return Err(ActivationError::Decode(format!(
            "the gesturing arm's side must be 1 (left) or -1 (right), found {}",
            params.arm_side
        )));
    }
    if !(params.head_gain > 0.0 && params.head_gain <= 1.0) {
        return Err(ActivationError::Decode(format!(
            "the head's share of the gaze must be in (0, 1], found {}",
            params.head_gain
        )));
    }
    let n = source.frames();
    let mut decoders = Vec::with_capacity(assoc.len());
    for (r, states) in assoc.iter().enumerate() {
        if states.is_empty() {
            continue;
        }
        let k = states.len() + 1;
        let log_pi = vec![-(k as f64).ln(); k];
        let stops = states
            .iter()
            .enumerate()
            .take(32)
            .fold(0u32, |acc, (s, (_, a))| {
                if matches!(
                    a.primitive,
                    Primitive::TurnStop | Primitive::GoStop | Primitive::ArmFreeze
                ) {
                    acc | (1 << s)
                } else {
                    acc
                }
            });
        decoders.push(Decoder {
            resource: r,
            weight,
            states,
            stream: StreamingViterbi::new(&log_pi, transitions, n).map_err(decode)?,
            stops,
            masks: Vec::with_capacity(n),
            rejected: Vec::with_capacity(n),
            fallback: Vec::with_capacity(n),
            ties: Vec::with_capacity(n),
        });
    }
    let parallel = decoders.len() > 1
        && n.div_ceil(BLOCK_FRAMES) >= PARALLEL_FROM_BLOCKS
        && crate::parallel::two_cores();
    let results = if parallel {
        detect_two_threads(source, decoders, params, idle, merge, &mut each_block)
    } else {
        let mut rows = Vec::new();
        let mut pushed = Ok(());
        for (index, start) in (0..n).step_by(BLOCK_FRAMES).enumerate() {
            let block = source.range(start, start + BLOCK_FRAMES, true);
            each_block(block);
            pushed = push_block(&mut decoders, block, index, params, idle, &mut rows);
            if pushed.is_err() {
                break;
            }
        }
        pushed.map_err(|e| vec![e]).and_then(|()| {
            decoders
                .into_iter()
                .map(|d| d.finish(source, params, idle, merge, &mut rows))
                .collect::<Result<Vec<_>, _>>()
                .map_err(|e| vec![e])
        })
    };
    results.map_err(|errors| {
        let first = errors.into_iter().min_by_key(|(at, _)| *at);
        first.map_or_else(
            || ActivationError::Decode("decoding failed".to_string()),
            |(_, e)| decode(e),
        )
    })
}

/// [`detect_from`]'s decoding on two threads: this one computes each
/// block's features, hands the block to a worker and decodes the resource
/// with the fewest states (which balances the features) while the worker
/// decodes the others; then this thread and a worker finish and clean up
/// the resources, each taking the next one not yet taken. Returns the activations in resource
/// order, or every error met (the caller reports the first in the
/// one-thread order). A worker's panic is this thread's.
fn detect_two_threads<S: FeatureSource>(
    source: &mut S,
    mut decoders: Vec<Decoder<'_>>,
    params: &InverseParams,
    idle: f64,
    merge: &SegmentMerge,
    each_block: &mut impl FnMut(&[FrameFeatures]),
) -> Result<Vec<ResourceActivations>, Vec<ErrorAt>> {
    use std::sync::{mpsc, Arc};
    let n = source.frames();
    let mine_at = (0..decoders.len())
        .min_by_key(|&i| decoders[i].states.len())
        .unwrap_or(0);
    let mut mine = vec![decoders.remove(mine_at)];
    let mut theirs = decoders;
    let mut rows = Vec::new();
    let mut errors = Vec::new();
    let pushed = std::thread::scope(|scope| {
        let (to_worker, blocks) = mpsc::sync_channel::<(usize, Arc<Vec<FrameFeatures>>)>(1);
        let (to_main, returned) = mpsc::channel::<Arc<Vec<FrameFeatures>>>();
        let theirs = &mut theirs;
        let worker = scope.spawn(move || {
            let mut rows = Vec::new();
            let mut pushed = Ok(());
            for (index, block) in blocks {
                if pushed.is_ok() {
                    pushed = push_block(theirs, &block, index, params, idle, &mut rows);
                }
                // Back to the main thread for reuse (it may be done).
                let _ = to_main.send(block);
            }
            pushed
        });
        let mut pushed = Ok(());
        let mut spare: Vec<Vec<FrameFeatures>> = Vec::new();
        for (index, start) in (0..n).step_by(BLOCK_FRAMES).enumerate() {
            spare.extend(returned.try_iter().filter_map(|b| Arc::try_unwrap(b).ok()));
            let mut buffer = spare.pop().unwrap_or_default();
            source.range_into(start, start + BLOCK_FRAMES, &mut buffer);
            each_block(&buffer);
            let block = Arc::new(buffer);
            // The worker keeps reading blocks after an error of its own.
            let _ = to_worker.send((index, Arc::clone(&block)));
            if pushed.is_ok() {
                pushed = push_block(&mut mine, &block, index, params, idle, &mut rows);
            }
        }
        drop(to_worker);
        [pushed, join(worker)]
    });
    errors.extend(pushed.into_iter().filter_map(Result::err));
    if !errors.is_empty() {
        return Err(errors);
    }
    // Every block is read: the clean-up's source is the one the blocks
    // left (the walk memory included), cloned for the worker; the
    // resources are finished in turn by whichever thread is free.
    let mut decoders: Vec<Decoder<'_>> = mine.into_iter().chain(theirs).collect();
    decoders.sort_by_key(|d| d.resource);
    let finished = crate::parallel::map_items_with(decoders, true, source, |source, d| {
        d.finish(source, params, idle, merge, &mut Vec::new())
    });
    let mut all = Vec::new();
    for finished in finished {
        match finished {
            Ok(ra) => all.push(ra),
            Err(e) => errors.push(e),
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    all.sort_by_key(|ra| ra.resource);
    Ok(all)
}

/// A scoped thread's result; its panic is the caller's.
fn join<T>(handle: std::thread::ScopedJoinHandle<'_, T>) -> T {
    match handle.join() {
        Ok(v) => v,
        Err(panic) => std::panic::resume_unwind(panic),
    }
}

/// One resource's emission rows for `block` into `rows` (its associations,
/// then the idle state): one association (column) at a time, so each
/// primitive's inverse model runs in a loop of its own.
fn emission_rows(
    states: &[(usize, Association)],
    block: &[FrameFeatures],
    params: &InverseParams,
    idle: f64,
    rows: &mut Vec<f64>,
) {
    let k = states.len() + 1;
    rows.clear();
    rows.resize(block.len() * k, idle);
    // A column at a time into a short contiguous buffer (a loop without
    // per-cell iterator checks), then spread over the rows.
    let mut buffer = [0.0f64; SUB_BLOCK_FRAMES];
    let sub_rows = rows.chunks_mut(SUB_BLOCK_FRAMES * k);
    for (frames, sub_rows) in block.chunks(SUB_BLOCK_FRAMES).zip(sub_rows) {
        let column = &mut buffer[..frames.len()];
        for (j, (_, a)) in states.iter().enumerate() {
            log_emissions_into(*a, frames, params, column.iter_mut());
            for (row, &c) in sub_rows.chunks_exact_mut(k).zip(column.iter()) {
                row[j] = c;
            }
        }
    }
}

/// Appends, per row of width `k` (the last column idle), the mask of the
/// association columns within `ALIAS_NATS` of the row's best, the
/// rejected states ([`ResourceActivations::rejected`]) and the fallback
/// ([`ResourceActivations::fallback`]); `stops` marks the resource's stop
/// states.
fn alias_masks(
    rows: &[f64],
    k: usize,
    stops: u32,
    out: &mut Vec<u32>,
    rejected: &mut Vec<u32>,
    fallback: &mut Vec<u8>,
    ties: &mut Vec<u32>,
) {
    let frames = rows.len() / k.max(1);
    out.reserve(frames);
    rejected.reserve(frames);
    fallback.reserve(frames);
    if stops != 0 {
        ties.reserve(frames);
    }
    // A resource's handful of states: the row in registers (the same
    // comparisons as the general loop, fused into one pass).
    macro_rules! small {
        ($($n:literal)*) => {
            match k {
                $($n => {
                    // A sub-block's rows at a time into arrays, appended
                    // in one go (no capacity check per row).
                    const AT_ONCE: usize = SUB_BLOCK_FRAMES;
                    let (mut ms, mut rs, mut fs, mut ts) =
                        ([0u32; AT_ONCE], [0u32; AT_ONCE], [0u8; AT_ONCE], [0u32; AT_ONCE]);
                    for chunk in rows.as_chunks::<$n>().0.chunks(AT_ONCE) {
                        for (i, row) in chunk.iter().enumerate() {
                            (ms[i], rs[i], fs[i], ts[i]) = alias_row(row, stops);
                        }
                        let len = chunk.len();
                        out.extend_from_slice(&ms[..len]);
                        rejected.extend_from_slice(&rs[..len]);
                        fallback.extend_from_slice(&fs[..len]);
                        if stops != 0 {
                            ties.extend_from_slice(&ts[..len]);
                        }
                    }
                    return;
                })*
                _ => {}
            }
        };
    }
    small!(2 3 4 5 6 7 8 9);
    for row in rows.chunks_exact(k) {
        let (m, r, f, tie) = alias_row(row, stops);
        out.push(m);
        rejected.push(r);
        fallback.push(f);
        if stops != 0 {
            ties.push(tie);
        }
    }
}

/// [`alias_masks`] of one row (the last entry idle): the alias mask, the
/// rejected states, the fallback and the ties.
#[inline(always)]
fn alias_row(row: &[f64], stops: u32) -> (u32, u32, u8, u32) {
    let Some((&idle, assoc)) = row.split_last() else {
        return (0, 0, NO_FALLBACK, 0);
    };
    // The best association (the first of equals) and the best state. A
    // NaN never wins either comparison, as it never wins `f64::max`, and
    // the sign of a zero best does not matter below (only `best - c` with
    // c > 0 is read).
    // The value here, its index only where the fallback reads it.
    let best_assoc = assoc
        .iter()
        .fold(f64::NEG_INFINITY, |b, &x| if x > b { x } else { b });
    // The first entry equal to the best is the one the strict `>` scan
    // keeps (none when nothing beat −∞).
    let best_j = || {
        if best_assoc == f64::NEG_INFINITY {
            return NO_FALLBACK;
        }
        let j = assoc.iter().position(|&x| x == best_assoc).unwrap_or(0);
        j.min(usize::from(NO_FALLBACK)) as u8
    };
    let best = if best_assoc > idle { best_assoc } else { idle };
    let (alias, reject) = (best - ALIAS_NATS, best - REJECT_NATS);
    // The associations whose emission equals the first stop state's
    // (exactly, but for rounding: the same residual computed twice); none
    // without a stop (NaN bounds).
    let x0 = match assoc.get(stops.trailing_zeros() as usize) {
        Some(&x0) if stops != 0 => x0,
        _ => f64::NAN,
    };
    let (m, mut r, tie) = masks_of(assoc, alias, reject, (x0 - TIE_NATS, x0 + TIE_NATS));
    // Idle (no statement) is rejected where an association explains
    // the frame clearly better than the idle state does, and where the
    // resource moves (a stop state rejected) with an association close
    // enough to stand in for idle (moving is not being left free).
    let k = row.len();
    let idle_bit = if k <= 32 { 1u32 << (k - 1) } else { 0 };
    let moving = r & stops != 0;
    let f = if moving && best_assoc >= idle - FALLBACK_NATS {
        r |= idle_bit;
        best_j()
    } else {
        NO_FALLBACK
    };
    if idle < best - IDLE_REJECT_NATS {
        r |= idle_bit;
    }
    (m, r, f, tie)
}

/// The bits `j < 32` of the entries of `assoc` at least `alias`, of
/// those below `reject`, and of those within `[tie.0, tie.1]` (false for
/// a NaN either way).
#[inline(always)]
fn masks_of(assoc: &[f64], alias: f64, reject: f64, tie: (f64, f64)) -> (u32, u32, u32) {
    let (mut m, mut r, mut e) = (0u32, 0u32, 0u32);
    let mut j = 0;
    // Two entries per SSE2 compare (the same ordered comparisons).
    #[cfg(target_arch = "x86_64")]
    let assoc = {
        use std::arch::x86_64::{
            _mm_and_pd, _mm_cmpge_pd, _mm_cmple_pd, _mm_cmplt_pd, _mm_movemask_pd, _mm_set1_pd,
            _mm_set_pd,
        };
        // SAFETY: SSE2 is part of the x86_64 baseline, so these
        // register-only intrinsics are always available.
        unsafe {
            let (a, b) = (_mm_set1_pd(alias), _mm_set1_pd(reject));
            let (lo, hi) = (_mm_set1_pd(tie.0), _mm_set1_pd(tie.1));
            for &[x0, x1] in assoc.as_chunks::<2>().0.iter().take(16) {
                let x = _mm_set_pd(x1, x0);
                m |= (_mm_movemask_pd(_mm_cmpge_pd(x, a)) as u32) << j;
                r |= (_mm_movemask_pd(_mm_cmplt_pd(x, b)) as u32) << j;
                let within = _mm_and_pd(_mm_cmpge_pd(x, lo), _mm_cmple_pd(x, hi));
                e |= (_mm_movemask_pd(within) as u32) << j;
                j += 2;
            }
        }
        &assoc[j.min(assoc.len())..]
    };
    for &x in assoc.iter().take(32usize.saturating_sub(j)) {
        m |= u32::from(x >= alias) << j;
        r |= u32::from(x < reject) << j;
        e |= u32::from(x >= tie.0 && x <= tie.1) << j;
        j += 1;
    }
    (m, r, e)
}

/// The `[start, end)` frame ranges of the segments of `path` shorter than
/// `min_frames`.
fn short_segments(path: &[usize], min_frames: usize) -> Vec<(usize, usize)> {
    runs(path).filter(|(a, b)| b - a < min_frames).collect()
}

/// The `[start, end)` frame ranges of the constant runs of `path` (its
/// segments), in order.
pub(crate) fn runs(path: &[usize]) -> impl Iterator<Item = (usize, usize)> + '_ {
    let mut start = 0;
    std::iter::from_fn(move || {
        let &label = path.get(start)?;
        let mut end = start + 1;
        // Eight frames at a time while they all hold the label (branch-free
        // within the eight, so it vectorizes): segments are long.
        while let Some(chunk) = path.get(end..end + 8) {
            if chunk.iter().fold(0, |acc, &s| acc | (s ^ label)) != 0 {
                break;
            }
            end += 8;
        }
        while path.get(end) == Some(&label) {
            end += 1;
        }
        let run = (start, end);
        start = end;
        Some(run)
    })
}

/// Emission rows of some frame ranges (ascending, disjoint).
#[derive(Debug, Default)]
struct ShortRows {
    /// `(start, end, offset into data)`.
    spans: Vec<(usize, usize, usize)>,
    data: Vec<f64>,
}

impl ShortRows {
    /// Adds the rows of frames `start..end`.
    fn add(&mut self, start: usize, end: usize, rows: &[f64]) {
        self.spans.push((start, end, self.data.len()));
        self.data.extend_from_slice(rows);
    }

    /// Frame `t`'s row of width `k`, if `t` lies in a stored range.
    fn row(&self, t: usize, k: usize) -> Option<&[f64]> {
        let i = self.spans.partition_point(|s| s.1 <= t);
        let &(start, end, offset) = self.spans.get(i)?;
        if t < start || t >= end {
            return None;
        }
        let at = offset + (t - start) * k;
        self.data.get(at..at + k)
    }
}

/// Clean-up of the decoded path: a short segment that a neighbouring
/// segment's association explains almost as well is given to that neighbour.
/// This removes target aliasing — the visitor walking past the intercept
/// point makes `turn_toward intercept` fit for a moment as well as
/// `turn_toward visitor` — without touching short segments the data
/// really single out (a brief wave costs many nats per frame to relabel).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentMerge {
    /// Segments shorter than this many frames are candidates.
    pub min_frames: usize,
    /// Largest mean log-likelihood loss per frame, in nats, accepted to relabel.
    pub max_loss: f64,
}

/// Relabels short segments (see [`SegmentMerge`]) to their cheaper
/// neighbour, among those at least as long as the segment itself, until
/// no short segment can be relabelled within the loss
/// bound, with the emission row of frame `t` given by `row(t)`. Only frames
/// of segments shorter than `min_frames` (in the path as given) are ever
/// asked for; a missing row counts as zeros.
pub fn merge_short_segments<'r>(
    path: &mut [usize],
    row: impl Fn(usize) -> Option<&'r [f64]>,
    min_frames: usize,
    max_loss: f64,
) {
    if path.is_empty() || min_frames == 0 {
        return;
    }
    // Segments as (start, end exclusive, label).
    let mut segs: Vec<(usize, usize, usize)> = runs(path).map(|(a, b)| (a, b, path[a])).collect();
    let loss_of = |a: usize, b: usize, from: usize, to: usize| -> f64 {
        (a..b)
            .map(|t| {
                let r = row(t).unwrap_or_default();
                r.get(from).copied().unwrap_or(0.0) - r.get(to).copied().unwrap_or(0.0)
            })
            .sum::<f64>()
            / (b - a) as f64
    };
    // The cheapest relabelling of segment `si`, if within bounds.
    let candidate = |segs: &[(usize, usize, usize)], si: usize| -> Option<(f64, usize)> {
        let (a, b, label) = segs[si];
        if b - a >= min_frames {
            return None;
        }
        let mut best: Option<(f64, usize)> = None;
        let neighbours = [si.checked_sub(1), (si + 1 < segs.len()).then_some(si + 1)];
        for n in neighbours.into_iter().flatten() {
            let c = segs[n].2;
            // Only into a neighbour at least as long: a blip at the end of
            // a fixation (the gaze leaving across a third target) joins
            // the fixation, never the fixation the blip.
            if segs[n].1 - segs[n].0 < b - a {
                continue;
            }
            let loss = loss_of(a, b, label, c);
            if loss <= max_loss && best.is_none_or(|(l, _)| loss < l) {
                best = Some((loss, c));
            }
        }
        best
    };
    // Passes from left to right: relabel each short segment that a
    // neighbour explains within the bound, fuse equal neighbours; stop when
    // a pass changes nothing. Each pass is linear in the number of frames.
    loop {
        let mut changed = false;
        let mut out: Vec<(usize, usize, usize)> = Vec::with_capacity(segs.len());
        let mut i = 0;
        while i < segs.len() {
            let mut seg = segs[i];
            // Neighbours as they are now: the fused one on the left.
            let view = [out.last().copied(), Some(seg), segs.get(i + 1).copied()];
            let window: Vec<(usize, usize, usize)> = view.iter().flatten().copied().collect();
            let at = usize::from(out.last().is_some());
            if let Some((_, label)) = candidate(&window, at) {
                seg.2 = label;
                changed = true;
            }
            match out.last_mut() {
                Some(last) if last.2 == seg.2 => last.1 = seg.1,
                _ => out.push(seg),
            }
            i += 1;
        }
        segs = out;
        if !changed {
            break;
        }
    }
    for (a, b, label) in segs {
        for s in &mut path[a..b] {
            *s = label;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_aliased_segment_merges_but_a_distinct_one_stays() {
        // Two states; frames 10..14 slightly prefer state 1 (aliasing),
        // frames 30..34 strongly prefer it.
        let k = 2;
        let mut log_b = vec![0.0; 50 * k];
        let mut path = vec![0usize; 50];
        for t in 10..14 {
            log_b[t * k] = -0.2;
            path[t] = 1;
        }
        for t in 30..34 {
            log_b[t * k] = -8.0;
            path[t] = 1;
        }
        merge_short_segments(&mut path, |t| log_b.get(t * k..t * k + k), 10, 1.0);
        assert!(path[10..14].iter().all(|&s| s == 0));
        assert!(path[30..34].iter().all(|&s| s == 1));
    }

    #[test]
    fn a_blip_after_a_short_fixation_joins_the_fixation_not_the_reverse() {
        // States: 0 stand, 1 visitor, 2 intercept, 3 idle. The gaze rests
        // on the stand, looks at the visitor for 60 frames (the intercept,
        // in line with it, a little worse), then leaves across the
        // intercept's bearing for 8 frames (the intercept a little better)
        // and rests on the stand again after 40 idle frames.
        let k = 4;
        let mut log_b = vec![-10.0; 300 * k];
        let mut path = vec![0usize; 300];
        let mut set = |t: usize, row: [f64; 4], s: usize| {
            log_b[t * k..t * k + k].copy_from_slice(&row);
            path[t] = s;
        };
        for t in 0..100 {
            set(t, [0.0, -40.0, -40.0, -4.5], 0);
        }
        for t in 100..160 {
            set(t, [-40.0, -0.1, -0.35, -4.5], 1);
        }
        for t in 160..168 {
            set(t, [-40.0, -1.5, -0.9, -4.5], 2);
        }
        for t in 168..208 {
            set(t, [-20.0, -40.0, -20.0, -4.5], 3);
        }
        for t in 208..300 {
            set(t, [0.0, -40.0, -40.0, -4.5], 0);
        }
        merge_short_segments(&mut path, |t| log_b.get(t * k..t * k + k), 200, 1.0);
        // The fixation keeps its target and takes the blip; it never
        // becomes the blip's target.
        assert!(
            path[100..168].iter().all(|&s| s == 1),
            "{:?}",
            &path[95..170]
        );
        assert!(path[168..208].iter().all(|&s| s == 3));
    }
}
