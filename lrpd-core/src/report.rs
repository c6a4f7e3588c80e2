//! The learning report: decoded activations per resource (as segments, for
//! plots), each association's intervals, the branches, and the fit — the
//! share of frames on which the learned script, replayed on the
//! demonstration's `d`, commands what the decoder detected.

use crate::activation::ResourceActivations;
use crate::demo::Demonstration;
use crate::factor::{FlatEntry, Group};
use crate::vocabulary::{Primitive, Target};
use playful::{Interpreter, SimpleWorld};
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
    /// Duration, s (of pooled demonstrations: the sum of theirs).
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
    /// Frames where the script's command explains the motion as well as
    /// the decoded activation does (it is the decoded association, or one
    /// within `ALIAS_NATS` of it), over all resources: at least `fit`.
    /// Where the demonstration cannot tell two associations apart, the
    /// decoder's choice between them is persistence, not evidence, and the
    /// script may choose the other (see `SegmentParams::switch_share`).
    #[serde(default)]
    pub explained: f64,
    /// The learned script.
    pub script: String,
    /// How many demonstrations were pooled.
    #[serde(default = "one")]
    pub demonstrations: usize,
    /// The grouped script did not check, and the learner fell back to the
    /// flat tree (one statement per association, no branches).
    #[serde(default)]
    pub grouping_fell_back: bool,
    /// Per resource, the reaction delay the evaluations used.
    #[serde(default)]
    pub delays: Vec<Delay>,
    /// What the demonstration could not tell apart.
    #[serde(default)]
    pub ambiguities: Vec<Ambiguity>,
    /// What the learner read off the person before decoding (pooled
    /// demonstrations: read together, as one person's).
    #[serde(default)]
    pub calibration: Calibration,
}

/// What the learner read off the demonstrating person before decoding.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Calibration {
    /// The head's share of the gaze the head's models used.
    pub head_gain: HeadGain,
    /// The side of the arm the person gestures with, as the arm's models
    /// read it.
    pub arm_side: ArmSide,
}

impl Calibration {
    /// Two lines (no final newline), each prefixed with `prefix`: the
    /// head's share and the arm's side.
    pub fn lines(&self, prefix: &str) -> String {
        format!(
            "{prefix}{}\n{prefix}{}",
            self.head_gain.line(),
            self.arm_side.line()
        )
    }
}

/// The side of the gesturing arm (`InverseParams::arm_side`): given, or
/// estimated from where the hand hangs, waves and points from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ArmSide {
    /// 1: the left shoulder; −1: the right.
    pub side: f64,
    /// Estimated from the demonstrations (true) or the options' constant.
    pub estimated: bool,
    /// How many frames the estimate read.
    pub frames: usize,
    /// Mean cost per frame read of the left arm's reading of the hand.
    pub cost_left: f64,
    /// The same of the right arm's.
    pub cost_right: f64,
}

impl ArmSide {
    /// One line: `gesturing arm: right, estimated on 412 frames (mean cost
    /// 0.10 against 1.90 from the left shoulder)`.
    pub fn line(&self) -> String {
        let name = if self.side < 0.0 { "right" } else { "left" };
        if !self.estimated {
            return format!("gesturing arm: {name}, given");
        }
        let (chosen, other, shoulder) = if self.side < 0.0 {
            (self.cost_right, self.cost_left, "left")
        } else {
            (self.cost_left, self.cost_right, "right")
        };
        format!(
            "gesturing arm: {name}, estimated on {} frames (mean cost {chosen:.2} against {other:.2} from the {shoulder} shoulder)",
            self.frames
        )
    }
}

impl Default for ArmSide {
    fn default() -> Self {
        ArmSide {
            side: 1.0,
            estimated: false,
            frames: 0,
            cost_left: 0.0,
            cost_right: 0.0,
        }
    }
}

/// The head's share of the gaze (`InverseParams::head_gain`): given, or
/// estimated from the demonstrations (frames where the head holds still
/// turned away from the trunk, read at 10 Hz).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HeadGain {
    /// The share used (1: the head turns all the way onto what the person
    /// looks at).
    pub gain: f64,
    /// Estimated from the demonstrations (true) or the options' constant.
    pub estimated: bool,
    /// How many frames the estimate read.
    pub frames: usize,
    /// Mean cost per frame read of share 1 (the head taken for the gaze).
    pub cost_at_one: f64,
    /// The same of the share used.
    pub cost_chosen: f64,
}

impl HeadGain {
    /// One line: `head's share of the gaze: 0.70, estimated on 58 frames
    /// (mean cost 0.10 against 2.90 with the head taken for the gaze)`.
    pub fn line(&self) -> String {
        if !self.estimated {
            format!("head's share of the gaze: {:.2}, given", self.gain)
        } else if self.gain == 1.0 {
            format!(
                "head's share of the gaze: 1 (the head taken for the gaze), estimated on {} frames",
                self.frames
            )
        } else {
            format!(
                "head's share of the gaze: {:.2}, estimated on {} frames (mean cost {:.2} against {:.2} with the head taken for the gaze)",
                self.gain, self.frames, self.cost_chosen, self.cost_at_one
            )
        }
    }
}

impl Default for HeadGain {
    fn default() -> Self {
        HeadGain {
            gain: 1.0,
            estimated: false,
            frames: 0,
            cost_at_one: 0.0,
            cost_chosen: 0.0,
        }
    }
}

/// A learned segment another association explains as well: the
/// demonstration cannot tell the two apart there.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Ambiguity {
    /// Resource name.
    pub resource: String,
    /// The range of `d`, m.
    pub d: [f64; 2],
    /// The association the script uses there.
    pub chosen: String,
    /// Those that explain the same frames as well.
    pub alternatives: Vec<String>,
    /// Why the chosen one.
    pub why: String,
    /// Which demonstration would separate them.
    pub separate_by: String,
}

impl Ambiguity {
    /// One line: `head: look_at visitor or look_at intercept for d in [2.0, 3.1]: ...`.
    pub fn line(&self) -> String {
        format!(
            "{}: {} or {} for d in [{:.1}, {:.1}]: chose {} ({}); to tell them apart: {}",
            self.resource,
            self.chosen,
            self.alternatives.join(" or "),
            self.d[0],
            self.d[1],
            self.chosen,
            self.why,
            self.separate_by
        )
    }
}

/// Which demonstration would separate association `a` from `b` (names as
/// `primitive [target]`).
pub(crate) fn separating_demonstration(a: &str, b: &str) -> String {
    let prim = |s: &str| s.split(' ').next().unwrap_or("").to_string();
    let target = |s: &str| s.split(' ').nth(1).map(str::to_string);
    let (pa, pb) = (prim(a), prim(b));
    let mut pair = [Primitive::from_name(&pa), Primitive::from_name(&pb)];
    pair.sort_unstable();
    match pair {
        [Some(Primitive::GoToward), Some(Primitive::GoStop)] => {
            let t = target(a).or_else(|| target(b)).unwrap_or_default();
            format!("start farther from the {t}, so that walking there is visible")
        }
        [Some(Primitive::TurnToward), Some(Primitive::TurnStop)] => {
            "a visitor who moves across the demonstrator's view (a pass-by), so that turning with them shows".into()
        }
        [Some(Primitive::PointToward), Some(Primitive::ArmFreeze)] => {
            "a target that moves while pointed at (the visitor), or a freeze away from every target".into()
        }
        [Some(Primitive::GoToward), Some(Primitive::GoToward)]
            if [a, b].iter().all(|s| {
                target(s).is_some_and(|t| Target::from_name(&t) != Some(Target::Visitor))
            }) =>
        {
            format!(
                "a walk that ends within reach of only one of the {} and the {} (standing where both are within the 0.5–1.1 m a person stops short of a target is arriving at both): start on the side of the one meant, away from the other",
                target(a).unwrap_or_default(),
                target(b).unwrap_or_default()
            )
        }
        _ if pa == pb => format!(
            "a visitor who passes by or comes back, so that the {} and the {} lie in different directions",
            target(a).unwrap_or_default(),
            target(b).unwrap_or_default()
        ),
        _ => "a demonstration in which the two move the body differently".into(),
    }
}

fn one() -> usize {
    1
}

/// One resource's reaction delay.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Delay {
    /// Resource name.
    pub resource: String,
    /// The delay, s: activations were matched with `d` this long before.
    pub delay_s: f64,
    /// Estimated from the demonstration (true) or the options' constant.
    pub estimated: bool,
}

fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// Builds the report.
#[allow(clippy::too_many_arguments)]
pub(crate) fn build(
    demo: &Demonstration,
    ts: &[f64],
    ds: &[f64],
    acts: &[ResourceActivations],
    flat: &[FlatEntry],
    groups: &[Group],
    program: &Program,
    library: &Library,
    text: &str,
) -> Report {
    let label = |motor: usize, target: Option<usize>| match target {
        Some(t) => format!("{} {}", library.motors[motor].name, Target::ALL[t].name()),
        None => library.motors[motor].name.clone(),
    };
    // Replay the script on the demonstration's d: per frame, the command
    // of each resource as (motor, target index into Target::ALL).
    let replay = Replay::new(program, ds);
    // Whether state `s` of `ra` agrees with row `cell`'s command.
    let agrees = |ra: &ResourceActivations, s: usize, cell: usize| {
        let commanded = replay.at(cell, ra.resource);
        match commanded {
            Some((m, t)) => ra
                .states
                .get(s)
                .is_some_and(|(sm, a)| *sm == m && a.target == t),
            None => s == ra.states.len(),
        }
    };
    // Few cells (a piecewise replay): whether each state agrees with each
    // cell's command, once per resource.
    let tables: Vec<Vec<bool>> = acts
        .iter()
        .map(|ra| {
            let width = ra.states.len() + 1;
            match replay.cells() {
                Some(c) if c.saturating_mul(width) <= 1 << 16 => (0..c)
                    .flat_map(|cell| (0..width).map(move |s| (s, cell)))
                    .map(|(s, cell)| agrees(ra, s, cell))
                    .collect(),
                _ => Vec::new(),
            }
        })
        .collect();
    // The frames' cells a few thousand at a time (no vector of every
    // frame's cell), and how many of each resource's decoded states agree.
    const CHUNK: usize = 4096;
    let mut agreeing = vec![0usize; acts.len()];
    // And how many frames the command explains as well as the decoded
    // state does (it, or an association within `ALIAS_NATS`).
    let mut explaining = vec![0usize; acts.len()];
    let mut cells = Vec::with_capacity(CHUNK.min(ds.len()));
    let mut hint = 0;
    for (c, chunk) in ds.chunks(CHUNK).enumerate() {
        let first = c * CHUNK;
        cells.clear();
        cells.extend(
            chunk
                .iter()
                .enumerate()
                .map(|(i, &d)| replay.cell_near(first + i, d, &mut hint)),
        );
        for (((ra, table), agree), explain) in acts
            .iter()
            .zip(&tables)
            .zip(&mut agreeing)
            .zip(&mut explaining)
        {
            let path = ra.path.get(first..).unwrap_or_default();
            let masks = ra.masks.get(first..).unwrap_or_default();
            let width = ra.states.len() + 1;
            if !table.is_empty() && width <= 32 {
                // Per cell, the states agreeing with its command as bits.
                let bits = |cell: usize| {
                    table[cell * width..(cell + 1) * width]
                        .iter()
                        .enumerate()
                        .fold(0u32, |b, (s, &a)| b | (u32::from(a) << s))
                };
                let mut last = (usize::MAX, 0u32);
                for (i, (&s, &cell)) in path.iter().zip(&cells).enumerate() {
                    let mask = masks.get(i).copied().unwrap_or(0);
                    if last.0 != cell {
                        last = (cell, bits(cell));
                    }
                    let own = 1u32.checked_shl(s as u32).unwrap_or(0);
                    *agree += usize::from(last.1 & own != 0);
                    *explain += usize::from(last.1 & (own | mask) != 0);
                }
                continue;
            }
            for (i, (&s, &cell)) in path.iter().zip(&cells).enumerate() {
                if agrees(ra, s, cell) {
                    *agree += 1;
                    *explain += 1;
                    continue;
                }
                let mut mask = masks.get(i).copied().unwrap_or(0);
                while mask != 0 {
                    if agrees(ra, mask.trailing_zeros() as usize, cell) {
                        *explain += 1;
                        break;
                    }
                    mask &= mask - 1;
                }
            }
        }
    }
    let explain_total: usize = explaining.iter().sum();
    let mut agree_total = 0usize;
    let mut count_total = 0usize;
    let mut resources = Vec::new();
    for (ra, &agree) in acts.iter().zip(&agreeing) {
        let mut names: Vec<String> = ra.states.iter().map(|(m, a)| label(*m, a.target)).collect();
        names.push(IDLE.to_string());
        let mut segments = Vec::new();
        for (start, i) in crate::activation::runs(&ra.path) {
            let end = i - 1;
            segments.push(Segment {
                start,
                end,
                t: [ts[start], ts[end]],
                d: [ds[start], ds[end]],
                association: names.get(ra.path[start]).cloned().unwrap_or_default(),
            });
        }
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
            target: Target::ALL[g.target].name().to_string(),
            members: g
                .members
                .iter()
                .map(|&m| label(flat[m].motor, flat[m].association.target))
                .collect(),
        })
        .collect();
    let (dmin, dmax) = ds
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &d| {
            (a.min(d), b.max(d))
        });
    Report {
        version: REPORT_VERSION,
        source: demo.source.clone(),
        frames: ds.len(),
        duration_s: ts.last().copied().unwrap_or(0.0) - ts.first().copied().unwrap_or(0.0),
        d_range: [dmin, dmax],
        resources,
        associations,
        branches,
        fit: agree_total as f64 / count_total.max(1) as f64,
        explained: explain_total as f64 / count_total.max(1) as f64,
        script: text.to_string(),
        demonstrations: 1,
        grouping_fell_back: false,
        delays: Vec::new(),
        calibration: Calibration::default(),
        ambiguities: Vec::new(),
    }
}

/// A command as (motor index, [`Target::index`]).
type Replayed = Option<(usize, Option<usize>)>;

/// The script's commands as a function of `d`. The learner's scripts read
/// only `d`, so their commands are constant between the bounds their
/// conditions name: the interpreter is ticked once per bound and once
/// between each pair of bounds, and each frame takes the value of its cell
/// (exact, O(log bounds) per frame, no per-frame storage). Other programs
/// are ticked frame by frame up front.
enum Replay {
    /// Sorted bounds, and the commands of each cell: cell 2i is below
    /// bounds[i] (above bounds[i-1]), cell 2i+1 is exactly bounds[i]; the
    /// last entry is for NaN.
    Cells(Vec<f64>, Vec<Vec<Replayed>>),
    /// Commands per frame.
    Frames(Vec<Vec<Replayed>>),
}

impl Replay {
    fn new(program: &Program, ds: &[f64]) -> Replay {
        let lib = &program.library;
        let target_index = |t: usize| {
            lib.targets
                .get(t)
                .and_then(|x| Target::from_name(&x.name).map(Target::index))
        };
        let mut interp = Interpreter::new(program.clone());
        let mut world = SimpleWorld {
            features: vec![0.0; lib.features.len().max(1)],
            evaluations: vec![false; lib.evaluations.len()],
        };
        let mut eval_at = |d: f64| -> Vec<Replayed> {
            world.features[0] = d;
            interp
                .tick(&world)
                .commands
                .iter()
                .map(|c| c.map(|c| (c.motor, c.target.and_then(target_index))))
                .collect()
        };
        let mut bounds = Vec::new();
        let mut piecewise = lib.features.len() == 1 && lib.evaluations.is_empty();
        for c in program.conditions() {
            c.for_each_bound(&mut |_, b| bounds.push(b));
            c.for_each_eval(&mut |_, _, _| piecewise = false);
        }
        if !piecewise {
            return Replay::Frames(ds.iter().map(|&d| eval_at(d)).collect());
        }
        bounds.sort_by(|a, b| a.total_cmp(b));
        bounds.dedup();
        let mut cells = Vec::with_capacity(2 * bounds.len() + 2);
        for i in 0..=bounds.len() {
            let x = match (i.checked_sub(1).map(|j| bounds[j]), bounds.get(i)) {
                (None, Some(b)) => b - 1.0,
                (Some(a), Some(b)) => (a + b) / 2.0,
                (Some(a), None) => a + 1.0,
                (None, None) => 0.0,
            };
            cells.push(eval_at(x));
            if let Some(b) = bounds.get(i) {
                cells.push(eval_at(*b));
            }
        }
        cells.push(eval_at(f64::NAN));
        Replay::Cells(bounds, cells)
    }

    /// The row of commands that applies at frame `frame`, whose feature is `d`.
    fn cell(&self, frame: usize, d: f64) -> usize {
        match self {
            Replay::Cells(bounds, cells) => {
                if d.is_nan() {
                    cells.len() - 1
                } else {
                    let i = bounds.partition_point(|b| *b < d);
                    if bounds.get(i) == Some(&d) {
                        2 * i + 1
                    } else {
                        2 * i
                    }
                }
            }
            Replay::Frames(_) => frame,
        }
    }

    /// [`Replay::cell`], first trying the bound interval `*hint` held the
    /// previous frame's `d` in (`d` changes little from frame to frame),
    /// then updating it.
    fn cell_near(&self, frame: usize, d: f64, hint: &mut usize) -> usize {
        if let Replay::Cells(bounds, _) = self {
            if !d.is_nan() {
                // The first bound not below `d`: `*hint` when `d` lies in
                // (bounds[hint − 1], bounds[hint]], else a binary search.
                let i = *hint;
                let above = i
                    .checked_sub(1)
                    .is_none_or(|j| bounds.get(j).is_some_and(|b| *b < d));
                let below = bounds
                    .get(i)
                    .is_none_or(|b| b.partial_cmp(&d) != Some(std::cmp::Ordering::Less));
                let i = if i <= bounds.len() && above && below {
                    i
                } else {
                    bounds.partition_point(|b| *b < d)
                };
                *hint = i;
                return if bounds.get(i) == Some(&d) {
                    2 * i + 1
                } else {
                    2 * i
                };
            }
        }
        self.cell(frame, d)
    }

    /// The number of cells of a piecewise replay (`None`: one per frame).
    fn cells(&self) -> Option<usize> {
        match self {
            Replay::Cells(_, rows) => Some(rows.len()),
            Replay::Frames(_) => None,
        }
    }

    /// The command of `resource` in row `cell` (see [`Replay::cell`]).
    fn at(&self, cell: usize, resource: usize) -> Replayed {
        let row = match self {
            Replay::Cells(_, rows) | Replay::Frames(rows) => rows.get(cell),
        };
        row.and_then(|r| r.get(resource)).copied().flatten()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_point_targets_of_a_walk_are_told_apart_by_where_it_ends() {
        let between = separating_demonstration("go_toward stand", "go_toward intercept");
        assert!(between.contains("within reach of only one"), "{between}");
        assert!(between.contains("stand") && between.contains("intercept"));
        // The visitor moves: a pass-by separates it from a point.
        let moving = separating_demonstration("go_toward visitor", "go_toward stand");
        assert!(moving.contains("passes by"), "{moving}");
        let stop = separating_demonstration("go_stop", "go_toward stand");
        assert!(stop.contains("farther from the stand"), "{stop}");
    }

    #[test]
    fn piecewise_replay_equals_ticking() {
        let lib = Library::pepper();
        let text = "waving, whenever d in [1.0, 2.0]\narm_freeze, whenever d > 2.0 or d < 0.5\ntargeting stand: look_at, whenever not d > 3.5 and d >= 2.5\n";
        let program = playful::compile_str("t", text, &lib).unwrap();
        let demo = Demonstration {
            version: 1,
            source: String::new(),
            frames: (0..700)
                .map(|i| crate::demo::Frame {
                    t: i as f64 * 0.01,
                    body: nalgebra::Point2::new(0.0, 0.0),
                    body_yaw: 0.0,
                    head_yaw: 0.0,
                    hand: nalgebra::Point3::new(0.0, 0.0, 1.0),
                    visitor: nalgebra::Point2::new(i as f64 * 0.01, 0.0),
                    stand: nalgebra::Point2::new(0.0, 0.0),
                })
                .collect(),
        };
        let feats: Vec<crate::features::FrameFeatures> = crate::features::compute(&demo);
        let ds: Vec<f64> = feats.iter().map(|f| f.d).collect();
        let fast = Replay::new(&program, &ds);
        let mut interp = Interpreter::new(program.clone());
        for (i, f) in feats.iter().enumerate() {
            let got: Vec<Replayed> = (0..lib.resources.len())
                .map(|r| fast.at(fast.cell(i, f.d), r))
                .collect();
            let world = SimpleWorld {
                features: vec![f.d],
                evaluations: vec![],
            };
            let want: Vec<Replayed> = interp
                .tick(&world)
                .commands
                .iter()
                .map(|c| {
                    c.map(|c| {
                        (
                            c.motor,
                            c.target.and_then(|t| {
                                Target::from_name(&lib.targets[t].name).map(Target::index)
                            }),
                        )
                    })
                })
                .collect();
            assert_eq!(got, want, "at d = {}", f.d);
        }
    }
}
