//! The learning report: decoded activations per resource (as segments, for
//! plots), each association's intervals, the branches, and the fit — the
//! share of frames on which the learned script, replayed on the
//! demonstration's `d`, commands what the decoder detected.

use crate::activation::ResourceActivations;
use crate::demo::Demonstration;
use crate::factor::{FlatEntry, Group};
use crate::features::{FrameFeatures, TARGETS};
use playful::interp::{Interpreter, SimpleWorld};
use playful::{Library, Program};
use serde::{Deserialize, Serialize};

/// The label of the idle state (no association explains the motion).
pub const IDLE: &str = "free";

/// Version of the report's JSON layout.
pub const REPORT_VERSION: u32 = 1;

/// A run of frames with one decoded association.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    /// First frame.
    pub start: usize,
    /// Last frame (inclusive).
    pub end: usize,
    /// Time of the first and last frame, s.
    pub t: [f64; 2],
    /// `d` at the first and last frame, m.
    pub d: [f64; 2],
    /// The association (`look_at visitor`).
    pub association: String,
}

/// One resource's decoded activations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResourceReport {
    /// Resource name.
    pub resource: String,
    /// The HMM's states.
    pub states: Vec<String>,
    /// The decoded path as segments.
    pub segments: Vec<Segment>,
    /// Share of frames where the learned script commands the decoded association.
    pub agreement: f64,
}

/// One learned association.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AssociationReport {
    /// `go_toward stand`.
    pub association: String,
    /// Resource name.
    pub resource: String,
    /// Intervals of `d` (`null` ends are open).
    pub intervals: Vec<[Option<f64>; 2]>,
    /// The branch it was grouped into.
    pub branch: Option<String>,
}

/// One branch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BranchReport {
    /// The branch's name.
    pub name: String,
    /// Its target.
    pub target: String,
    /// Its member associations.
    pub members: Vec<String>,
}

/// The whole report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Report {
    /// [`REPORT_VERSION`].
    pub version: u32,
    /// The demonstration's source.
    pub source: String,
    /// Number of frames.
    pub frames: usize,
    /// Duration, s.
    pub duration_s: f64,
    /// Range of `d` covered, m.
    pub d_range: [f64; 2],
    /// Per resource.
    pub resources: Vec<ResourceReport>,
    /// Per learned association.
    pub associations: Vec<AssociationReport>,
    /// Per branch.
    pub branches: Vec<BranchReport>,
    /// Frames where the script agrees with the decoded activations, over
    /// all resources.
    pub fit: f64,
    /// The learned script.
    pub script: String,
}

fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// Builds the report.
#[allow(clippy::too_many_arguments)]
pub fn build(
    demo: &Demonstration,
    feats: &[FrameFeatures],
    acts: &[ResourceActivations],
    flat: &[FlatEntry],
    groups: &[Group],
    program: &Program,
    library: &Library,
    text: &str,
) -> Report {
    let label = |motor: usize, target: Option<usize>| match target {
        Some(t) => format!("{} {}", library.motors[motor].name, TARGETS[t]),
        None => library.motors[motor].name.clone(),
    };
    // Replay the script on the demonstration's d.
    let mut interp = Interpreter::new(program.clone());
    let mut world = SimpleWorld {
        features: vec![0.0; library.features.len().max(1)],
        evaluations: Vec::new(),
    };
    let mut replay: Vec<Vec<Option<String>>> = Vec::with_capacity(feats.len());
    for f in feats {
        world.features[0] = f.d;
        let step = interp.tick(&world);
        replay.push(
            step.commands
                .iter()
                .map(|c| {
                    c.map(|c| {
                        let t = c.target.map(|t| {
                            TARGETS
                                .iter()
                                .position(|n| *n == library.targets[t].name)
                                .unwrap_or(0)
                        });
                        label(c.motor, t)
                    })
                })
                .collect(),
        );
    }
    let mut agree_total = 0usize;
    let mut count_total = 0usize;
    let mut resources = Vec::new();
    for ra in acts {
        let mut names: Vec<String> = ra.states.iter().map(|(m, a)| label(*m, a.target)).collect();
        names.push(IDLE.to_string());
        let mut segments = Vec::new();
        let mut start = 0;
        for i in 1..=ra.path.len() {
            if i == ra.path.len() || ra.path[i] != ra.path[start] {
                let end = i - 1;
                segments.push(Segment {
                    start,
                    end,
                    t: [feats[start].t, feats[end].t],
                    d: [feats[start].d, feats[end].d],
                    association: names.get(ra.path[start]).cloned().unwrap_or_default(),
                });
                start = i;
            }
        }
        let agree = ra
            .path
            .iter()
            .zip(&replay)
            .filter(|(s, r)| {
                let commanded = r.get(ra.resource).cloned().flatten();
                match commanded {
                    Some(c) => names.get(**s) == Some(&c),
                    None => **s == ra.states.len(),
                }
            })
            .count();
        agree_total += agree;
        count_total += ra.path.len();
        resources.push(ResourceReport {
            resource: library.resources[ra.resource].name.clone(),
            states: names,
            segments,
            agreement: agree as f64 / ra.path.len().max(1) as f64,
        });
    }
    let associations = flat
        .iter()
        .enumerate()
        .map(|(i, e)| AssociationReport {
            association: label(e.motor, e.association.target),
            resource: library.resources[e.resource].name.clone(),
            intervals: e
                .domain
                .intervals
                .iter()
                .map(|&(a, b)| [finite(a), finite(b)])
                .collect(),
            branch: groups
                .iter()
                .find(|g| g.members.contains(&i))
                .map(|g| g.name.clone()),
        })
        .collect();
    let branches = groups
        .iter()
        .map(|g| BranchReport {
            name: g.name.clone(),
            target: TARGETS[g.target].to_string(),
            members: g
                .members
                .iter()
                .map(|&m| label(flat[m].motor, flat[m].association.target))
                .collect(),
        })
        .collect();
    let (dmin, dmax) = feats
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), f| {
            (a.min(f.d), b.max(f.d))
        });
    Report {
        version: REPORT_VERSION,
        source: demo.source.clone(),
        frames: feats.len(),
        duration_s: feats.last().map(|f| f.t).unwrap_or(0.0)
            - feats.first().map(|f| f.t).unwrap_or(0.0),
        d_range: [dmin, dmax],
        resources,
        associations,
        branches,
        fit: agree_total as f64 / count_total.max(1) as f64,
        script: text.to_string(),
    }
}
