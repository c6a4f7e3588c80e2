//! The LRPD algorithm end to end: a demonstration in, a checked Playful
//! script and a learning report out.
//!
//! 1. features and inverse-model emissions for every frame;
//! 2. per resource, Viterbi over the resource's associations;
//! 3. per active association, an evaluation (intervals of `d`);
//! 4. the flat tree, rounded to the printing grid and made disjoint per resource;
//! 5. factorization into branches (tolerance Δ);
//! 6. the script, printed by the language's canonical printer and checked.

use crate::activation::{self, ActivationError, ResourceActivations, SegmentMerge, DEFAULT_STAY};
use crate::demo::Demonstration;
use crate::evaluate::{Classifier, IntervalClassifier, Samples};
use crate::factor::{self, FlatEntry};
use crate::hmm::Transitions;
use crate::inverse::InverseParams;
use crate::report::{self, Report};
use playful::ast::Script;
use playful::{Library, Program};

/// Learner settings.
#[derive(Debug, Clone, PartialEq)]
pub struct LearnOptions {
    /// The inverse models' σ_i and thresholds.
    pub inverse: InverseParams,
    /// HMM transitions (default: sticky, stay = [`DEFAULT_STAY`]).
    pub transitions: Transitions,
    /// The evaluation classifier.
    pub classifier: IntervalClassifier,
    /// Δ: domains matching within this many metres are grouped (paper: 0.3).
    pub tolerance: f64,
    /// Interval ends are rounded to this grid, m (paper: 0.1).
    pub grid: f64,
    /// Associations active for less than this long in total are dropped, s.
    pub min_active_s: f64,
    /// The demonstrator's reaction delay, s: activations are matched with
    /// the value of `d` this long before (0 = none).
    pub reaction_delay_s: f64,
    /// Decoded segments shorter than this are relabelled to a neighbour
    /// when it explains them almost as well (see [`SegmentMerge`]), s.
    pub merge_below_s: f64,
    /// The largest mean loss per frame accepted for that, nats.
    pub merge_max_loss: f64,
}

impl Default for LearnOptions {
    fn default() -> Self {
        LearnOptions {
            inverse: InverseParams::default(),
            transitions: Transitions::Sticky { stay: DEFAULT_STAY },
            classifier: IntervalClassifier::default(),
            tolerance: 0.3,
            grid: 0.1,
            min_active_s: 0.5,
            reaction_delay_s: 0.4,
            merge_below_s: 2.0,
            merge_max_loss: 1.0,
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
    /// The learned script did not pass the checker (a learner bug).
    #[error("the learned script does not check:\n{0}")]
    Check(String),
}

/// The learner's output.
#[derive(Debug, Clone)]
pub struct Learned {
    /// The script.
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
/// options' [`IntervalClassifier`].
pub fn learn(
    demo: &Demonstration,
    library: &Library,
    options: &LearnOptions,
) -> Result<Learned, LearnError> {
    learn_with(demo, library, options, &options.classifier)
}

/// [`learn`] with any evaluation classifier (e.g.
/// [`TreeClassifier`](crate::evaluate::TreeClassifier)); `options.classifier`
/// is not used.
pub fn learn_with(
    demo: &Demonstration,
    library: &Library,
    options: &LearnOptions,
    classifier: &dyn Classifier,
) -> Result<Learned, LearnError> {
    if demo.frames.len() < 2 {
        return Err(LearnError::TooShort(demo.frames.len()));
    }
    let n = demo.frames.len();
    let dt = (demo.frames[n - 1].t - demo.frames[0].t) / (n as f64 - 1.0);
    let merge = SegmentMerge {
        min_frames: if dt > 0.0 {
            (options.merge_below_s / dt).round() as usize
        } else {
            0
        },
        max_loss: options.merge_max_loss,
    };
    let activation::Detected {
        activations: acts,
        t: ts,
        d: ds,
    } = activation::detect_demo(
        demo,
        library,
        &options.inverse,
        &options.transitions,
        &merge,
    )?;
    let shift = if dt > 0.0 {
        (options.reaction_delay_s / dt).round() as usize
    } else {
        0
    };
    let columns = vec![(0..n)
        .map(|i| ds[i.saturating_sub(shift)])
        .collect::<Vec<f64>>()];
    let names = ["d"];
    let samples = Samples {
        names: &names,
        columns: &columns,
    };
    let min_frames = if dt > 0.0 {
        (options.min_active_s / dt).ceil() as usize
    } else {
        1
    };
    let paths: Vec<(&[usize], usize)> = acts
        .iter()
        .map(|ra| (ra.path.as_slice(), ra.states.len()))
        .collect();
    let all_domains = classifier.fit_resources(samples, &paths);
    let mut flat = Vec::new();
    for (ra, domains) in acts.iter().zip(all_domains) {
        let mut counts = vec![0usize; ra.states.len() + 1];
        for &s in &ra.path {
            if let Some(c) = counts.get_mut(s) {
                *c += 1;
            }
        }
        for (si, ((motor, assoc), domain)) in ra.states.iter().zip(domains).enumerate() {
            if counts[si] < min_frames {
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
    let range = ds
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &d| {
            (a.min(d), b.max(d))
        });
    let mut groups = factor::group(&flat, options.tolerance, range, options.grid);
    let mut script = factor::build_script(&flat, &mut groups, library);
    let mut text = playful::print(&script);
    let program = match playful::compile_str("<learned>", &text, library) {
        Ok(p) => p,
        Err(grouped) => {
            // The flat tree is disjoint per resource by construction: fall
            // back to it rather than fail (and say why, if even it fails).
            groups.clear();
            script = factor::build_script(&flat, &mut groups, library);
            text = playful::print(&script);
            playful::compile_str("<learned>", &text, library)
                .map_err(|flat| LearnError::Check(format!("{grouped}\n{flat}")))?
        }
    };
    let report = report::build(
        demo, &ts, &ds, &acts, &flat, &groups, &program, library, &text,
    );
    Ok(Learned {
        script,
        text,
        program,
        flat,
        groups,
        activations: acts,
        report,
    })
}
