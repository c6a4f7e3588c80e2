//! The LRPD algorithm end to end: one or several demonstrations in, a
//! checked Playful script and a learning report out.
//!
//! 1. **detect**: per demonstration, features and inverse-model emissions
//!    for every frame, and per resource, Viterbi over the resource's
//!    associations ([`activation`]);
//! 2. **evaluate**: per resource, when each association is active, as
//!    intervals of `d` — by default the parsimonious segmentation of
//!    [`segment`], which also estimates the
//!    resource's reaction delay; or any [`Classifier`] with the constant
//!    delay ([`Evaluator`]);
//! 3. **flat tree**: rounded to the printing grid and made disjoint per
//!    resource;
//! 4. **groups**: factorization into branches (tolerance Δ);
//! 5. **script**: printed by the language's canonical printer (which sets
//!    the script's spans to the text) and checked, with structured
//!    diagnostics on failure ([`LearnError::Check`]).
//!
//! Several demonstrations of one strategy (different visitors, start
//! poses, people) are **pooled** ([`learn_pooled`]): each is decoded on its
//! own, and the evaluations are learned from all their frames together, so
//! that one demonstration's evidence resolves another's ambiguities.

use crate::activation::{self, ActivationError, ResourceActivations, SegmentMerge, Switching};
use crate::demo::Demonstration;
use crate::evaluate::segment::{self, Evidence, SegmentParams};
use crate::evaluate::{Classifier, Domain, IntervalClassifier, Samples};
use crate::factor::{self, FlatEntry};
use crate::inverse::{InverseParams, Primitive};
use crate::report::{self, Report};
use playful::ast::Script;
use playful::{Diagnostic, Library, Program, Source};

/// How the evaluations (the `whenever` conditions) are learned.
#[derive(Clone)]
pub enum Evaluator {
    /// The parsimonious segmentation of `d` per resource, with the reaction
    /// delay estimated per resource (the default).
    Segments(SegmentParams),
    /// The paper's intervals of `d`, per association, with the constant
    /// delay [`LearnOptions::reaction_delay_s`].
    Intervals(IntervalClassifier),
    /// Any other [`Classifier`] (e.g.
    /// [`TreeClassifier`](crate::evaluate::TreeClassifier)), with the
    /// constant delay [`LearnOptions::reaction_delay_s`].
    Classifier(std::sync::Arc<dyn Classifier + Send + Sync>),
}

impl std::fmt::Debug for Evaluator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Evaluator::Segments(p) => f.debug_tuple("Segments").field(p).finish(),
            Evaluator::Intervals(c) => f.debug_tuple("Intervals").field(c).finish(),
            Evaluator::Classifier(_) => f.write_str("Classifier(..)"),
        }
    }
}

impl PartialEq for Evaluator {
    /// Same parameters; a [`Evaluator::Classifier`] equals only itself (the
    /// same shared classifier).
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (Evaluator::Segments(a), Evaluator::Segments(b)) => a == b,
            (Evaluator::Intervals(a), Evaluator::Intervals(b)) => a == b,
            (Evaluator::Classifier(a), Evaluator::Classifier(b)) => std::sync::Arc::ptr_eq(a, b),
            _ => false,
        }
    }
}

impl Default for Evaluator {
    fn default() -> Self {
        Evaluator::Segments(SegmentParams::default())
    }
}

/// Learner settings.
#[derive(Debug, Clone, PartialEq)]
pub struct LearnOptions {
    /// The inverse models' σ_i and thresholds.
    pub inverse: InverseParams,
    /// HMM transitions (default: sticky, stay =
    /// [`DEFAULT_STAY`](crate::activation::DEFAULT_STAY); only the
    /// structured ones the streaming decoder runs).
    pub transitions: Switching,
    /// How the evaluations are learned.
    pub evaluator: Evaluator,
    /// Δ: domains matching within this many metres are grouped (paper: 0.3).
    pub tolerance: f64,
    /// Interval ends are rounded to this grid, m (paper: 0.1).
    pub grid: f64,
    /// Associations active for less than this long in total are dropped, s.
    pub min_active_s: f64,
    /// The demonstrator's reaction delay, s, for classifiers that take it
    /// as given ([`Evaluator::Intervals`], [`Evaluator::Classifier`]): activations are
    /// matched with the value of `d` this long before (0 = none). The
    /// segmentation estimates its own per resource.
    pub reaction_delay_s: f64,
    /// Decoded segments shorter than this are relabelled to a neighbour
    /// when it explains them almost as well (a mean loss per frame of at most
    /// [`merge_max_loss`](Self::merge_max_loss)), s.
    pub merge_below_s: f64,
    /// The largest mean loss per frame accepted for that, nats.
    pub merge_max_loss: f64,
    /// The rate the activations are decoded at, Hz (default 0: every
    /// frame). A recording sampled at least twice as fast is decoded at
    /// every `k`-th frame (`k` the whole number of times this rate fits in
    /// its own; 0, negative or not finite: every frame): those frames'
    /// features are computed from the whole recording, their evidence
    /// weighs `k` in the decoding (the trade-off between evidence and
    /// switching stays per second), and the evaluation reads them alone.
    ///
    /// 50 learns an hour at 100 Hz in about 0.6 of the time on one core
    /// and about half on two; the robustness harness's realistic
    /// demonstrations reproduce the behavior in up to two runs in a
    /// hundred fewer (the README's "Speed, session 15" has the figures).
    pub decode_rate_hz: f64,
    /// Whether the head's share of the gaze
    /// ([`InverseParams::head_gain`]) is estimated from the demonstrations
    /// (default) or taken from [`inverse`](Self::inverse) as given.
    pub estimate_head_gain: bool,
    /// Whether the side of the gesturing arm ([`InverseParams::arm_side`])
    /// is estimated from the demonstrations (default) or taken from
    /// [`inverse`](Self::inverse) as given.
    pub estimate_arm_side: bool,
}

impl Default for LearnOptions {
    fn default() -> Self {
        LearnOptions {
            inverse: InverseParams::default(),
            transitions: Switching::default(),
            evaluator: Evaluator::default(),
            tolerance: 0.3,
            grid: 0.1,
            min_active_s: 0.5,
            reaction_delay_s: 0.4,
            merge_below_s: 2.0,
            merge_max_loss: 1.0,
            decode_rate_hz: 0.0,
            estimate_head_gain: true,
            estimate_arm_side: true,
        }
    }
}

/// What went wrong while learning.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LearnError {
    /// Detection failed.
    #[error(transparent)]
    Activation(#[from] ActivationError),
    /// Fewer than two frames.
    #[error("a demonstration needs at least 2 frames, this one has {0}")]
    TooShort(usize),
    /// Nothing to learn from.
    #[error("no demonstration given")]
    NoDemonstration,
    /// The learned script did not pass the checker (a learner bug): the
    /// grouped script and, after the fallback, the flat tree.
    #[error("the learned script does not check:\n{grouped}\n{flat}")]
    Check {
        /// The grouped script's text and diagnostics.
        grouped: Rejected,
        /// The flat tree's.
        flat: Rejected,
    },
}

/// A learned script the checker rejected: its canonical text and the
/// checker's diagnostics, whose spans point into that text (displayed
/// rustc-style against it, as `<learned>`).
#[derive(Debug, Clone, PartialEq)]
pub struct Rejected {
    /// The script's canonical text.
    pub text: String,
    /// Every error the checker found.
    pub diagnostics: Vec<Diagnostic>,
}

impl std::fmt::Display for Rejected {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let source = Source::new("<learned>", self.text.as_str());
        f.write_str(&playful::render_all(&self.diagnostics, &source))
    }
}

/// Prints `script` with its spans set to the text ([`playful::print_spanned`])
/// and checks it: the program is the one compiling the text gives, and the
/// diagnostics point into the text.
fn check_printed(script: &mut Script, library: &Library) -> Result<(String, Program), Rejected> {
    let text = playful::print_spanned(script);
    match playful::check(script, library) {
        Ok(program) => Ok((text, program)),
        Err(diagnostics) => Err(Rejected { text, diagnostics }),
    }
}

/// The learner's output.
#[derive(Debug, Clone)]
pub struct Learned {
    /// The script, its spans pointing into [`text`](Self::text).
    pub script: Script,
    /// Its canonical text.
    pub text: String,
    /// The checked program.
    pub program: Program,
    /// The flat tree (after rounding).
    pub flat: Vec<FlatEntry>,
    /// The groups that became branches.
    pub groups: Vec<factor::Group>,
    /// The decoded activations per resource.
    pub activations: Vec<ResourceActivations>,
    /// The report.
    pub report: Report,
}

/// Learns a script from `demo` for `library` (the Pepper library, or one
/// whose primitives and targets the inverse models know), with the
/// options' [`Evaluator`].
pub fn learn(
    demo: &Demonstration,
    library: &Library,
    options: &LearnOptions,
) -> Result<Learned, LearnError> {
    learn_pooled(std::slice::from_ref(demo), library, options)
}

/// Learns one script from several demonstrations of the same strategy
/// (see the module documentation), with the options' [`Evaluator`].
pub fn learn_pooled(
    demos: &[Demonstration],
    library: &Library,
    options: &LearnOptions,
) -> Result<Learned, LearnError> {
    // What the learner reads off the person before decoding them: pooled
    // recordings are taken to be of one person, and read together.
    let calibration = crate::calibrate::calibrate(demos, options);
    let mut calibrated = options.clone();
    calibrated.inverse.head_gain = calibration.head_gain.gain;
    calibrated.inverse.arm_side = calibration.arm_side.side;
    let options = &calibrated;
    let detected = detect_all(demos, library, options)?;
    let evaluated = match &options.evaluator {
        Evaluator::Segments(p) => evaluate_segments(&detected, p),
        Evaluator::Intervals(c) => evaluate_with(&detected, options, c),
        Evaluator::Classifier(c) => evaluate_with(&detected, options, c.as_ref()),
    };
    let mut learned = finish(demos, detected, evaluated, library, options)?;
    learned.report.calibration = calibration;
    Ok(learned)
}

/// Stage 1: every demonstration decoded, concatenated frame by frame.
struct Pooled {
    /// Per resource, the activations over all frames (paths and masks
    /// concatenated).
    acts: Vec<ResourceActivations>,
    /// Each frame's time (each demonstration's own clock).
    t: Vec<f64>,
    /// Each frame's `d`.
    d: Vec<f64>,
    /// The first frame of each demonstration after the first.
    starts: Vec<usize>,
    /// Frame duration, s (the first demonstration's mean step).
    dt: f64,
}

fn detect_all(
    demos: &[Demonstration],
    library: &Library,
    options: &LearnOptions,
) -> Result<Pooled, LearnError> {
    let first = demos.first().ok_or(LearnError::NoDemonstration)?;
    let mut pooled: Option<Pooled> = None;
    // Every demonstration has two frames or more (checked below).
    let step = |demo: &Demonstration| demo.frame_step().unwrap_or(0.0);
    for demo in demos {
        if demo.frames.len() < 2 {
            return Err(LearnError::TooShort(demo.frames.len()));
        }
    }
    // A recording too short to keep two frames is decoded whole.
    let every = |demo: &Demonstration| match decimation(step(demo), options.decode_rate_hz) {
        k if demo.frames.len().div_ceil(k) >= 2 => k,
        _ => 1,
    };
    let dt = step(first) * every(first) as f64;
    for demo in demos {
        let k = every(demo);
        let merge = SegmentMerge {
            min_frames: if dt > 0.0 {
                (options.merge_below_s / (step(demo) * k as f64).max(1e-9)).round() as usize
            } else {
                0
            },
            max_loss: options.merge_max_loss,
        };
        let detected = activation::detect_demo(
            demo,
            library,
            &options.inverse,
            options.transitions,
            &merge,
            k,
        )?;
        match &mut pooled {
            None => {
                pooled = Some(Pooled {
                    acts: detected.activations,
                    t: detected.t,
                    d: detected.d,
                    starts: Vec::new(),
                    dt,
                })
            }
            Some(p) => {
                p.starts.push(p.d.len());
                p.t.extend(detected.t);
                p.d.extend(detected.d);
                for (acc, ra) in p.acts.iter_mut().zip(detected.activations) {
                    acc.path.extend(ra.path);
                    acc.masks.extend(ra.masks);
                    acc.rejected.extend(ra.rejected);
                    acc.fallback.extend(ra.fallback);
                    acc.ties.extend(ra.ties);
                    acc.log_prob += ra.log_prob;
                }
            }
        }
    }
    pooled.ok_or(LearnError::NoDemonstration)
}

/// Every how many frames a recording with frame step `step` (s) is
/// decoded at `rate_hz` (see [`LearnOptions::decode_rate_hz`]): 1 unless
/// it is sampled at least twice as fast.
pub(crate) fn decimation(step: f64, rate_hz: f64) -> usize {
    if !(step > 0.0 && rate_hz > 0.0 && rate_hz.is_finite()) {
        return 1;
    }
    let k = (1.0 / (step * rate_hz) + 1e-9).floor();
    if k.is_finite() && k >= 2.0 {
        k.min(1000.0) as usize
    } else {
        1
    }
}

/// Stage 2: per resource, each state's domain (`None`: never active) and
/// the reaction delay used.
struct Evaluated {
    domains: Vec<Vec<Option<Domain>>>,
    delays: Vec<f64>,
    /// Per resource, the segments the demonstration cannot single out.
    ambiguities: Vec<Vec<segment::Ambiguity>>,
    /// Associations active less than `min_active_s` are dropped (the
    /// segmentation prices statements itself).
    drop_short: bool,
}

fn target_bit(ra: &ResourceActivations, s: usize) -> u8 {
    ra.states
        .get(s)
        .and_then(|(_, a)| a.target)
        .map_or(0, |t| 1u8 << t.min(7))
}

/// Per frame, the target `ra` is decoded with, as a bit, when that is
/// unambiguous: no state with another target explains the frame as well
/// ([`ResourceActivations::masks`]); 0 otherwise.
fn clear_targets(ra: &ResourceActivations) -> Vec<u8> {
    frame_targets(ra, |bit, rivals| if rivals & !bit == 0 { bit } else { 0 })
}

/// Per frame decoded with a target, the targets of its candidates (the
/// decoded state and the states that explain the frame as well), as bits;
/// 0 where the decoded state has no target.
fn candidate_targets(ra: &ResourceActivations) -> Vec<u8> {
    frame_targets(ra, |bit, rivals| if bit != 0 { bit | rivals } else { 0 })
}

/// Per frame, `pick(decoded target bit, targets of the frame's aliases)`.
fn frame_targets(ra: &ResourceActivations, pick: impl Fn(u8, u8) -> u8) -> Vec<u8> {
    let bits: Vec<u8> = (0..ra.states.len().min(32))
        .map(|s| target_bit(ra, s))
        .collect();
    let rivals_of = |mask: u32| {
        let mut rivals = 0u8;
        let mut m = mask;
        while m != 0 {
            let j = m.trailing_zeros() as usize;
            rivals |= bits.get(j).copied().unwrap_or(0);
            m &= m - 1;
        }
        rivals
    };
    // The rivals of every mask of a resource's handful of states, once.
    let table: Vec<u8> = if bits.len() <= 8 {
        (0..1u32 << bits.len()).map(rivals_of).collect()
    } else {
        Vec::new()
    };
    ra.path
        .iter()
        .zip(&ra.masks)
        .map(|(&s, &mask)| {
            let bit = bits.get(s).copied().unwrap_or(0);
            let rivals = match table.get(mask as usize) {
                Some(&r) => r,
                None => rivals_of(mask),
            };
            pick(bit, rivals)
        })
        .collect()
}

/// A resource's parts of its [`Evidence`] beside its activations: its
/// states' target bits, the other resources' targets per frame, its
/// settled aliases, and the constants it is segmented with.
type Parts = (Vec<u8>, Vec<u8>, Vec<u32>, SegmentParams);

/// The segmentation's evidence of one resource.
fn evidence<'a>(ra: &'a ResourceActivations, part: &'a Parts, starts: &'a [usize]) -> Evidence<'a> {
    let (bits, others, settled, _) = part;
    Evidence {
        path: &ra.path,
        masks: &ra.masks,
        rejected: &ra.rejected,
        fallback: &ra.fallback,
        target_bits: bits,
        others,
        k: ra.states.len(),
        starts,
        settled,
    }
}

/// Recordings of at least this many frames (pooled) are segmented on two
/// threads when there are two cores.
const PARALLEL_SEGMENTS_FROM: usize = 16_384;

fn evaluate_segments(p: &Pooled, params: &SegmentParams) -> Evaluated {
    let n = p.d.len();
    let mut domains = Vec::new();
    let mut delays = Vec::new();
    let mut ambiguities = Vec::new();
    // Each resource's unambiguous target per frame, once.
    let clear: Vec<Vec<u8>> = p.acts.iter().map(clear_targets).collect();
    // The range and delayed bins of `d`, the same for every resource.
    let shared = segment::SharedBins::new(&p.d, n, &p.starts, p.dt, params);
    // The resource whose states look at targets (the head), if any.
    let drives =
        |ra: &ResourceActivations, p: Primitive| ra.states.iter().any(|(_, a)| a.primitive == p);
    let gaze = p.acts.iter().position(|ra| drives(ra, Primitive::LookAt));
    // The resources are segmented independently: side by side on two
    // cores for a long recording, the results in resource order.
    let parallel = n >= PARALLEL_SEGMENTS_FROM && crate::parallel::two_cores();
    // A resource's evidence for the segmentation: its states' target
    // bits, the other resources' targets per frame, its settled aliases
    // and its constants.
    let parts = |r: usize| -> Parts {
        let ra = &p.acts[r];
        let bits: Vec<u8> = (0..ra.states.len()).map(|s| target_bit(ra, s)).collect();
        // The body's turn follows the gaze: people turn the head onto a
        // new target first and the trunk after it, so for the body's
        // rotation the head's target is the branch (and weighs more);
        // every other resource is consistent with all the others.
        let follows_gaze = gaze.filter(|&g| g != r && drives(ra, Primitive::TurnToward));
        let mut params = *params;
        // The body's walk keeps its switches where the labelling put
        // them (see `SegmentParams::switch_share`).
        if drives(ra, Primitive::GoToward) {
            params.switch_share = 0.0;
        }
        let others = if let Some(g) = follows_gaze {
            // Whichever of its candidates the head looks at.
            params.branch_cost = params.gaze_cost;
            candidate_targets(&p.acts[g])
        } else {
            let mut others = vec![0u8; n];
            for (_, c) in clear.iter().enumerate().filter(|(o, _)| *o != r) {
                for (x, y) in others.iter_mut().zip(c) {
                    *x |= y;
                }
            }
            others
        };
        // A still arm's aliases settle (see `SegmentParams::arm_alias_run_s`).
        let mut settled = if drives(ra, Primitive::ArmFreeze) {
            segment::settled_aliases(&ra.path, &ra.masks, &p.starts, p.dt, params.arm_alias_run_s)
        } else {
            Vec::new()
        };
        // Where the decoder switched inside an exact tie, the tied states
        // settle too (see `segment::tied_switches`).
        let tied = segment::tied_switches(&ra.path, &ra.ties, &p.starts, ra.states.len());
        if settled.is_empty() {
            settled = tied;
        } else {
            for (x, y) in settled.iter_mut().zip(&tied) {
                *x |= y;
            }
        }
        (bits, others, settled, params)
    };
    // Each resource's segmentation, with its parts (the turn's are read
    // again below).
    let (mut segmented, kept): (Vec<segment::Segmentation>, Vec<Parts>) =
        crate::parallel::map_jobs(p.acts.len(), parallel, |r| {
            let part = parts(r);
            let seg = segment::segment_with(
                &evidence(&p.acts[r], &part, &p.starts),
                &p.d,
                p.dt,
                &part.3,
                &shared,
            );
            (seg, part)
        })
        .into_iter()
        .unzip();
    // The body's turn takes the gaze's labelling where that explains it
    // as well as its own (`segment::follow`).
    if let Some(g) = gaze {
        for r in (0..p.acts.len()).filter(|&r| r != g && drives(&p.acts[r], Primitive::TurnToward))
        {
            let (head, turn) = (&p.acts[g], &p.acts[r]);
            // Per head state, the turn's state toward its target (the
            // head's idle is the turn's idle).
            let toward: Vec<Option<usize>> = (0..head.states.len())
                .map(|l| {
                    let bit = target_bit(head, l);
                    (0..turn.states.len()).find(|&s| {
                        bit != 0
                            && turn.states[s].1.primitive == Primitive::TurnToward
                            && target_bit(turn, s) == bit
                    })
                })
                .collect();
            let mapped: Option<Vec<usize>> = segmented[g]
                .labelling
                .iter()
                .map(|&l| toward.get(l).copied().unwrap_or(Some(turn.states.len())))
                .collect();
            if let Some(mapped) = mapped {
                let part = &kept[r];
                let ev = evidence(&p.acts[r], part, &p.starts);
                if let Some(seg) =
                    segment::follow(&segmented[r], &ev, &p.d, p.dt, &part.3, &shared, &mapped)
                {
                    segmented[r] = seg;
                }
            }
        }
    }
    for seg in segmented {
        delays.push(seg.delay_s);
        domains.push(seg.domains);
        ambiguities.push(seg.ambiguities);
    }
    Evaluated {
        domains,
        delays,
        ambiguities,
        drop_short: false,
    }
}

fn evaluate_with(p: &Pooled, options: &LearnOptions, classifier: &dyn Classifier) -> Evaluated {
    let shift = if p.dt > 0.0 {
        (options.reaction_delay_s / p.dt).round() as usize
    } else {
        0
    };
    // d delayed within each demonstration.
    let mut column = Vec::with_capacity(p.d.len());
    let mut bounds = vec![0];
    bounds.extend(&p.starts);
    bounds.push(p.d.len());
    for w in bounds.windows(2) {
        let (a, b) = (w[0], w[1]);
        column.extend((a..b).map(|i| p.d[i.saturating_sub(shift).max(a)]));
    }
    let columns = vec![column];
    let names = ["d"];
    let samples = Samples {
        names: &names,
        columns: &columns,
    };
    let paths: Vec<(&[usize], usize)> = p
        .acts
        .iter()
        .map(|ra| (ra.path.as_slice(), ra.states.len()))
        .collect();
    Evaluated {
        domains: classifier.fit_resources(samples, &paths),
        delays: vec![options.reaction_delay_s; p.acts.len()],
        ambiguities: vec![Vec::new(); p.acts.len()],
        drop_short: true,
    }
}

/// Stages 3–5: flat tree, groups, script, report.
fn finish(
    demos: &[Demonstration],
    p: Pooled,
    evaluated: Evaluated,
    library: &Library,
    options: &LearnOptions,
) -> Result<Learned, LearnError> {
    let min_frames = if p.dt > 0.0 {
        (options.min_active_s / p.dt).ceil() as usize
    } else {
        1
    };
    let mut flat = Vec::new();
    for (ra, domains) in p.acts.iter().zip(evaluated.domains.iter().cloned()) {
        let mut counts = vec![0usize; ra.states.len() + 1];
        for (a, b) in activation::runs(&ra.path) {
            if let Some(c) = counts.get_mut(ra.path[a]) {
                *c += b - a;
            }
        }
        for (si, ((motor, assoc), domain)) in ra.states.iter().zip(domains).enumerate() {
            if evaluated.drop_short && counts[si] < min_frames {
                continue;
            }
            if let Some(domain) = domain {
                flat.push(FlatEntry {
                    resource: ra.resource,
                    motor: *motor,
                    association: *assoc,
                    domain,
                });
            }
        }
    }
    factor::round_and_separate(&mut flat, options.grid);
    flat.retain(|e| !e.domain.intervals.is_empty());
    let range =
        p.d.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &d| {
                (a.min(d), b.max(d))
            });
    let mut groups = factor::group(&flat, options.tolerance, range, options.grid);
    let mut script = factor::build_script(&flat, &mut groups, library);
    let mut fell_back = false;
    let (text, program) = match check_printed(&mut script, library) {
        Ok(checked) => checked,
        Err(grouped) => {
            fell_back = true;
            // The flat tree is disjoint per resource by construction: fall
            // back to it rather than fail (and say why, if even it fails).
            groups.clear();
            script = factor::build_script(&flat, &mut groups, library);
            check_printed(&mut script, library)
                .map_err(|flat| LearnError::Check { grouped, flat })?
        }
    };
    let mut report = report::build(
        &demos[0], &p.t, &p.d, &p.acts, &flat, &groups, &program, library, &text,
    );
    if demos.len() > 1 {
        report.source = demos
            .iter()
            .map(|d| d.source.as_str())
            .collect::<Vec<_>>()
            .join(" + ");
        // Each recording keeps its own clock: the durations add up.
        report.duration_s = demos
            .iter()
            .map(|d| match (d.frames.first(), d.frames.last()) {
                (Some(a), Some(b)) => b.t - a.t,
                _ => 0.0,
            })
            .sum();
    }
    report.demonstrations = demos.len();
    report.grouping_fell_back = fell_back;
    report.delays = p
        .acts
        .iter()
        .zip(&evaluated.delays)
        .map(|(ra, &delay_s)| report::Delay {
            resource: library.resources[ra.resource].name.clone(),
            delay_s,
            estimated: !evaluated.drop_short,
        })
        .collect();
    let name = |ra: &ResourceActivations, s: usize| {
        ra.states
            .get(s)
            .map(|(m, a)| a.label(&library.motors[*m].name))
            .unwrap_or_default()
    };
    for (ra, found) in p.acts.iter().zip(&evaluated.ambiguities) {
        for a in found {
            let chosen = name(ra, a.chosen);
            let alternatives: Vec<String> =
                a.alternatives.iter().map(|(s, _)| name(ra, *s)).collect();
            let mut ways: Vec<String> = alternatives
                .iter()
                .map(|b| format!("from {b}: {}", report::separating_demonstration(&chosen, b)))
                .collect();
            ways.dedup();
            let separate_by = ways.join("; ");
            report.ambiguities.push(report::Ambiguity {
                resource: library.resources[ra.resource].name.clone(),
                d: [a.d.0, a.d.1],
                chosen,
                alternatives,
                why: format!(
                    "decoded on most of its {:.1} s and the cheaper labelling (fewest statements, intervals and switches)",
                    a.seconds
                ),
                separate_by,
            });
        }
    }
    Ok(Learned {
        script,
        text,
        program,
        flat,
        groups,
        activations: p.acts,
        report,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_decode_rate_picks_a_whole_decimation() {
        // 100 Hz at 50 Hz: every other frame; at 25 Hz every fourth; a
        // rate not reached twice over, or none, decodes every frame.
        assert_eq!(decimation(0.01, 50.0), 2);
        assert_eq!(decimation(0.01, 25.0), 4);
        assert_eq!(decimation(0.01, 60.0), 1);
        assert_eq!(decimation(1.0 / 120.0, 50.0), 2);
        assert_eq!(decimation(0.02, 50.0), 1);
        for rate in [0.0, -50.0, f64::NAN, f64::INFINITY] {
            assert_eq!(decimation(0.01, rate), 1, "{rate}");
        }
        assert_eq!(decimation(0.0, 50.0), 1);
        assert_eq!(decimation(1e-9, 1e-9), 1000);
    }

    /// `n` frames at 100 Hz of a person standing still, the head held
    /// `head_yaw` off the trunk, while the visitor drifts `drift` m a frame.
    fn standing(n: usize, head_yaw: f64, drift: f64) -> Demonstration {
        use crate::demo::Frame;
        use nalgebra::{Point2, Point3};
        Demonstration {
            version: 1,
            source: String::new(),
            frames: (0..n)
                .map(|i| Frame {
                    t: i as f64 * 0.01,
                    body: Point2::new(1.0, 1.0),
                    body_yaw: 0.0,
                    head_yaw,
                    hand: Point3::new(1.0, 1.2, 0.8),
                    visitor: Point2::new(4.0, 1.0 + drift * i as f64),
                    stand: Point2::new(4.7, 2.7),
                })
                .collect(),
        }
    }

    #[test]
    fn a_recording_too_short_to_halve_learns_whole() {
        // Two and three frames at 100 Hz: at 50 Hz the first would keep
        // one decoded frame, so it is decoded whole, as at every frame.
        for n in [2usize, 3] {
            let demo = standing(n, 0.0, 0.0);
            let lib = Library::pepper();
            let whole = learn(&demo, &lib, &LearnOptions::default());
            let fast = LearnOptions {
                decode_rate_hz: 50.0,
                ..LearnOptions::default()
            };
            let half = learn(&demo, &lib, &fast);
            assert_eq!(whole.is_ok(), half.is_ok(), "{n} frames");
            if let (Ok(a), Ok(b)) = (whole, half) {
                assert_eq!(a.text, b.text, "{n} frames");
            }
        }
    }
    #[test]
    fn a_head_share_or_arm_side_given_out_of_range_is_an_error() {
        let demo = standing(200, 0.5, 0.01);
        let lib = Library::pepper();
        for gain in [0.0, -0.5, 1.5, f64::NAN, f64::INFINITY] {
            let mut options = LearnOptions {
                estimate_head_gain: false,
                ..LearnOptions::default()
            };
            options.inverse.head_gain = gain;
            let err = learn(&demo, &lib, &options).expect_err("refused");
            assert!(
                err.to_string().contains("head's share of the gaze"),
                "{gain}: {err}"
            );
        }
        for side in [0.0, 0.5, f64::NAN] {
            let mut options = LearnOptions {
                estimate_arm_side: false,
                ..LearnOptions::default()
            };
            options.inverse.arm_side = side;
            let err = learn(&demo, &lib, &options).expect_err("refused");
            assert!(err.to_string().contains("gesturing arm"), "{side}: {err}");
        }
        // Given and in range, it is used as given and reported so.
        let mut options = LearnOptions {
            estimate_head_gain: false,
            ..LearnOptions::default()
        };
        options.inverse.head_gain = 0.8;
        let learned = learn(&demo, &lib, &options).expect("learns");
        assert_eq!(learned.report.calibration.head_gain.gain, 0.8);
        assert!(!learned.report.calibration.head_gain.estimated);
        // Estimated: the head held 0.5 rad off the trunk while the
        // visitor's bearing grows to 0.59 rad fits no smaller share.
        let learned = learn(&demo, &lib, &LearnOptions::default()).expect("learns");
        assert_eq!(learned.report.calibration.head_gain.gain, 1.0);
        assert!(learned.report.calibration.head_gain.estimated);
    }

    use crate::inverse::Association;

    /// One resource's activations: `states` (primitive, target), the
    /// decoded state and the aliases' mask per frame.
    fn resource(
        index: usize,
        states: &[(Primitive, Option<usize>)],
        frame: impl Fn(usize) -> (usize, u32),
        n: usize,
    ) -> ResourceActivations {
        let (path, masks) = (0..n).map(frame).unzip();
        ResourceActivations {
            resource: index,
            states: states
                .iter()
                .map(|&(primitive, target)| (index, Association { primitive, target }))
                .collect(),
            path,
            log_prob: 0.0,
            masks,
            rejected: vec![0; n],
            fallback: Vec::new(),
            ties: Vec::new(),
        }
    }

    #[test]
    fn the_body_turn_follows_the_gaze() {
        // 10 s at 100 Hz, d from 5 m down to 0. The head looks at the
        // visitor, then at the stand from d = 3; the body's turn is decoded
        // toward the visitor down to d = 1.5, but from d = 3 on the stand
        // explains it as well (a slow turn onto a target behind that
        // follows the visitor at first); the arm points at the visitor
        // throughout (a beckoner's arm has a target of its own).
        let n = 1000;
        let d: Vec<f64> = (0..n).map(|i| 5.0 - 5.0 * i as f64 / n as f64).collect();
        let (visitor, stand) = (Some(0), Some(1));
        let dd = d.clone();
        let body = resource(
            0,
            &[
                (Primitive::TurnToward, visitor),
                (Primitive::TurnToward, stand),
                (Primitive::TurnStop, None),
            ],
            move |i| match dd[i] {
                x if x > 3.0 => (0, 0b001),
                x if x > 1.5 => (0, 0b011),
                _ => (1, 0b010),
            },
            n,
        );
        let dd = d.clone();
        let head = resource(
            1,
            &[(Primitive::LookAt, visitor), (Primitive::LookAt, stand)],
            move |i| if dd[i] > 3.0 { (0, 0b01) } else { (1, 0b10) },
            n,
        );
        let arm = resource(
            2,
            &[
                (Primitive::PointToward, visitor),
                (Primitive::PointToward, stand),
            ],
            |_| (0, 0b01),
            n,
        );
        let pooled = Pooled {
            acts: vec![body, head, arm],
            t: (0..n).map(|i| i as f64 * 0.01).collect(),
            d,
            starts: Vec::new(),
            dt: 0.01,
        };
        let e = evaluate_segments(&pooled, &SegmentParams::default());
        let stand_domain = e.domains[0][1]
            .as_ref()
            .expect("the body turns to the stand");
        // The body joins the head at d = 3 (less the reaction delay's
        // 0.2 m of d), not where its decoded turn switched.
        assert!(stand_domain.contains(2.5), "{stand_domain:?}");
        let visitor_domain = e.domains[0][0].as_ref().expect("and first to the visitor");
        assert!(!visitor_domain.contains(2.5), "{visitor_domain:?}");
        // Without a head the arm's target is the branch: the turn stays
        // with the visitor it is decoded with, past d = 3 where the stand
        // explains it too, down to the middle of that stretch (its switch
        // is centred, see `SegmentParams::switch_share`; without that, down
        // to the decoded 1.5).
        let mut no_head = pooled;
        no_head.acts.remove(1);
        let e = evaluate_segments(&no_head, &SegmentParams::default());
        let visitor_domain = e.domains[0][0].as_ref().expect("the visitor");
        assert!(visitor_domain.contains(2.7), "{visitor_domain:?}");
        let uncentred = SegmentParams {
            switch_share: 0.0,
            ..Default::default()
        };
        let e = evaluate_segments(&no_head, &uncentred);
        let visitor_domain = e.domains[0][0].as_ref().expect("the visitor");
        assert!(visitor_domain.contains(2.0), "{visitor_domain:?}");
    }
}
