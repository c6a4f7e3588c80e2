//! The checked program: every name resolved against a [`Library`], every
//! branch use expanded into a tree of nodes (depth-first, in declaration
//! order), every argument resolved to a constant. The interpreter and the Rust
//! code generator both run on this one representation.

use crate::ast::CmpOp;
use crate::library::{Library, Literal};
use crate::span::Span;

/// Index into [`Library::resources`].
pub type ResourceId = usize;
/// Index into [`Library::targets`].
pub type TargetId = usize;
/// Index into [`Library::motors`].
pub type MotorId = usize;
/// Index into [`Library::sensors`].
pub type SensorId = usize;
/// Index into [`Library::evaluations`].
pub type EvalId = usize;
/// Index into [`Library::features`].
pub type FeatureId = usize;
/// Index into [`Program::arg_sets`]; `0` is the empty set.
pub type ArgSetId = usize;
/// Index into [`Program::nodes`].
pub type NodeId = usize;

/// A resolved condition.
#[derive(Debug, Clone, PartialEq)]
pub enum Cond {
    /// A constant.
    Const(bool),
    /// `feature op value`.
    Cmp {
        /// The feature compared.
        feature: FeatureId,
        /// The operator.
        op: CmpOp,
        /// The bound.
        value: f64,
        /// The feature's name in the script.
        span: Span,
    },
    /// `feature in [lo, hi]`.
    In {
        /// The feature.
        feature: FeatureId,
        /// Lower bound (included).
        lo: f64,
        /// Upper bound (included).
        hi: f64,
        /// The feature's name in the script.
        span: Span,
    },
    /// A named evaluation of the node's target (for targeted evaluations).
    Eval {
        /// The evaluation.
        eval: EvalId,
        /// The target it evaluates, when it takes one.
        target: Option<TargetId>,
        /// Its full argument set (defaults filled in).
        args: ArgSetId,
        /// The evaluation's name in the script.
        span: Span,
    },
    /// Negation.
    Not(Box<Cond>),
    /// Conjunction.
    And(Box<Cond>, Box<Cond>),
    /// Disjunction.
    Or(Box<Cond>, Box<Cond>),
}

/// What a condition's leaves read, for [`Cond::is`]: feature values (NaN
/// when unknown) and evaluation results (`None` when unknown).
pub trait Facts {
    /// The value of a numeric feature.
    fn feature(&self, feature: FeatureId) -> f64;
    /// The result of a named evaluation, if known.
    fn evaluation(&self, eval: EvalId, target: Option<TargetId>, args: ArgSetId) -> Option<bool>;
}

/// A consumer of [`Cond::definitely`]: what each leaf of "the condition is
/// definitely true" (or "definitely false") becomes, and how they combine.
/// The interpreter and the checker compute booleans (through [`Cond::is`]);
/// the Rust code generator and the BehaviorTree.CPP export build code.
pub trait Definitely {
    /// What a condition becomes.
    type Out;
    /// A constant, already negated when asking for "definitely false".
    fn constant(&mut self, b: bool) -> Self::Out;
    /// `feature op value` is true; the operator is already negated when
    /// asking for "definitely false" (`d > 2` fails as `d <= 2`), so a NaN
    /// feature is neither.
    fn compare(&mut self, feature: FeatureId, op: CmpOp, value: f64) -> Self::Out;
    /// `lo <= feature <= hi` (`inside`) or `feature < lo || feature > hi`
    /// (not `inside`) is true.
    fn interval(&mut self, feature: FeatureId, lo: f64, hi: f64, inside: bool) -> Self::Out;
    /// The evaluation definitely returns `want`.
    fn evaluation(
        &mut self,
        eval: EvalId,
        target: Option<TargetId>,
        args: ArgSetId,
        want: bool,
    ) -> Self::Out;
    /// Both hold; `b` is built only when `a` leaves it undecided.
    fn both(&mut self, a: Self::Out, b: impl FnOnce(&mut Self) -> Self::Out) -> Self::Out;
    /// Either holds; `b` is built only when `a` leaves it undecided.
    fn either(&mut self, a: Self::Out, b: impl FnOnce(&mut Self) -> Self::Out) -> Self::Out;
}

/// [`Definitely`] on booleans, reading [`Facts`].
struct Truth<'f, F: ?Sized>(&'f F);

impl<F: Facts + ?Sized> Definitely for Truth<'_, F> {
    type Out = bool;

    fn constant(&mut self, b: bool) -> bool {
        b
    }

    fn compare(&mut self, feature: FeatureId, op: CmpOp, value: f64) -> bool {
        op.apply(self.0.feature(feature), value)
    }

    fn interval(&mut self, feature: FeatureId, lo: f64, hi: f64, inside: bool) -> bool {
        let v = self.0.feature(feature);
        if inside {
            lo <= v && v <= hi
        } else {
            v < lo || v > hi
        }
    }

    fn evaluation(&mut self, e: EvalId, t: Option<TargetId>, a: ArgSetId, want: bool) -> bool {
        self.0.evaluation(e, t, a) == Some(want)
    }

    fn both(&mut self, a: bool, b: impl FnOnce(&mut Self) -> bool) -> bool {
        a && b(self)
    }

    fn either(&mut self, a: bool, b: impl FnOnce(&mut Self) -> bool) -> bool {
        a || b(self)
    }
}

impl Cond {
    /// The condition's semantics, written once: three-valued (Kleene) logic,
    /// as the pair "definitely true" (`want`) / "definitely false" (not
    /// `want`). `not c` is definitely true when `c` is definitely false, a
    /// conjunction is definitely false when either side is, a comparison on
    /// a NaN feature is neither, and an unknown evaluation is neither.
    /// Negation is pushed down to the leaves, so `v` never sees a `not`.
    pub fn definitely<V: Definitely>(&self, want: bool, v: &mut V) -> V::Out {
        match self {
            Cond::Const(b) => v.constant(*b == want),
            Cond::Cmp {
                feature, op, value, ..
            } => v.compare(*feature, if want { *op } else { op.negate() }, *value),
            Cond::In {
                feature, lo, hi, ..
            } => v.interval(*feature, *lo, *hi, want),
            Cond::Eval {
                eval, target, args, ..
            } => v.evaluation(*eval, *target, *args, want),
            Cond::Not(c) => c.definitely(!want, v),
            Cond::And(a, b) | Cond::Or(a, b) => {
                // "True and" / "false or" need both sides.
                let x = a.definitely(want, v);
                if matches!(self, Cond::And(..)) == want {
                    v.both(x, |v| b.definitely(want, v))
                } else {
                    v.either(x, |v| b.definitely(want, v))
                }
            }
        }
    }

    /// Whether the condition is definitely `want` given `facts` (see
    /// [`Cond::definitely`]).
    pub fn is<F: Facts + ?Sized>(&self, want: bool, facts: &F) -> bool {
        self.definitely(want, &mut Truth(facts))
    }

    /// Calls `f` on every feature the condition reads.
    pub fn for_each_feature(&self, f: &mut impl FnMut(FeatureId)) {
        match self {
            Cond::Cmp { feature, .. } | Cond::In { feature, .. } => f(*feature),
            Cond::Not(c) => c.for_each_feature(f),
            Cond::And(a, b) | Cond::Or(a, b) => {
                a.for_each_feature(f);
                b.for_each_feature(f);
            }
            Cond::Const(_) | Cond::Eval { .. } => {}
        }
    }

    /// Calls `f` on every bound a feature is compared with (both ends of an
    /// interval), left to right: the points where the condition's truth can
    /// change.
    pub fn for_each_bound(&self, f: &mut impl FnMut(FeatureId, f64)) {
        match self {
            Cond::Cmp { feature, value, .. } => f(*feature, *value),
            Cond::In {
                feature, lo, hi, ..
            } => {
                f(*feature, *lo);
                f(*feature, *hi);
            }
            Cond::Not(c) => c.for_each_bound(f),
            Cond::And(a, b) | Cond::Or(a, b) => {
                a.for_each_bound(f);
                b.for_each_bound(f);
            }
            Cond::Const(_) | Cond::Eval { .. } => {}
        }
    }

    /// Calls `f` on every feature and evaluation the condition names, with
    /// the name's span in the script: `Ok(feature)` or `Err(evaluation)`.
    pub fn for_each_name(&self, f: &mut impl FnMut(Result<FeatureId, EvalId>, Span)) {
        match self {
            Cond::Cmp { feature, span, .. } | Cond::In { feature, span, .. } => {
                f(Ok(*feature), *span)
            }
            Cond::Eval { eval, span, .. } => f(Err(*eval), *span),
            Cond::Not(c) => c.for_each_name(f),
            Cond::And(a, b) | Cond::Or(a, b) => {
                a.for_each_name(f);
                b.for_each_name(f);
            }
            Cond::Const(_) => {}
        }
    }

    /// Calls `f` on every evaluation the condition calls.
    pub fn for_each_eval(&self, f: &mut impl FnMut(EvalId, Option<TargetId>, ArgSetId)) {
        match self {
            Cond::Eval {
                eval, target, args, ..
            } => f(*eval, *target, *args),
            Cond::Not(c) => c.for_each_eval(f),
            Cond::And(a, b) | Cond::Or(a, b) => {
                a.for_each_eval(f);
                b.for_each_eval(f);
            }
            Cond::Const(_) | Cond::Cmp { .. } | Cond::In { .. } => {}
        }
    }
}

/// One `priority of P [if C]` clause.
#[derive(Debug, Clone, PartialEq)]
pub struct PriorityClause {
    /// The priority.
    pub value: f64,
    /// When it applies (none: always).
    pub condition: Option<Cond>,
}

/// What a node runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NodeKind {
    /// A use of a named branch; its children follow it in [`Program::nodes`].
    Branch(usize),
    /// A motor primitive.
    Motor {
        /// The primitive.
        motor: MotorId,
        /// Its full argument set.
        args: ArgSetId,
    },
    /// A sensor primitive feeding a target.
    Sensor {
        /// The sensor.
        sensor: SensorId,
        /// The target it feeds.
        out: TargetId,
        /// Its full argument set.
        args: ArgSetId,
    },
}

/// One statement instance in the expanded tree.
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    /// The enclosing branch use, or none at the root.
    pub parent: Option<NodeId>,
    /// 0 for root statements.
    pub depth: usize,
    /// What it runs.
    pub kind: NodeKind,
    /// The target in effect: its own `targeting`, else the inherited one.
    pub target: Option<TargetId>,
    /// Its `whenever` condition.
    pub condition: Option<Cond>,
    /// Its priority chain; never empty (a statement without one has `[1]`).
    pub priority: Vec<PriorityClause>,
    /// One past the last node of its subtree.
    pub end: NodeId,
    /// The statement's name token in the script.
    pub span: Span,
}

impl Node {
    /// The priority when the chain is a single unconditional clause.
    pub fn static_priority(&self) -> Option<f64> {
        match self.priority.as_slice() {
            [PriorityClause {
                value,
                condition: None,
            }] => Some(*value),
            _ => None,
        }
    }
}

/// A named branch definition.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchInfo {
    /// Its name.
    pub name: String,
    /// Its parameters and their defaults.
    pub params: Vec<(String, Literal)>,
}

/// A checked, expanded program.
#[derive(Debug, Clone, PartialEq)]
pub struct Program {
    /// The library it was checked against.
    pub library: Library,
    /// Named branches, in definition order.
    pub branches: Vec<BranchInfo>,
    /// The expanded tree, depth-first in declaration order.
    pub nodes: Vec<Node>,
    /// Interned argument sets, full (defaults filled in), in parameter order.
    pub arg_sets: Vec<Vec<(String, Literal)>>,
}

impl Program {
    /// The nodes on the path from the root to `n`, root first.
    pub fn path(&self, n: NodeId) -> Vec<NodeId> {
        let mut p = vec![n];
        let mut cur = self.nodes.get(n).and_then(|x| x.parent);
        while let Some(c) = cur {
            p.push(c);
            cur = self.nodes.get(c).and_then(|x| x.parent);
        }
        p.reverse();
        p
    }

    /// Motor nodes driving resource `r`, in declaration (depth-first) order.
    pub fn motor_nodes_on(&self, r: ResourceId) -> Vec<NodeId> {
        self.nodes
            .iter()
            .enumerate()
            .filter(|(_, n)| match n.kind {
                NodeKind::Motor { motor, .. } => {
                    self.library.motors.get(motor).map(|m| m.resource) == Some(r)
                }
                _ => false,
            })
            .map(|(i, _)| i)
            .collect()
    }

    /// Node `n` as `primitive`, `primitive target` (a targeted primitive)
    /// or the branch's name.
    pub fn describe(&self, n: NodeId) -> String {
        let lib = &self.library;
        let Some(node) = self.nodes.get(n) else {
            return String::new();
        };
        match node.kind {
            NodeKind::Motor { motor, .. } => {
                let name = lib.motors.get(motor).map_or("", |m| m.name.as_str());
                let targeted = lib.motors.get(motor).is_some_and(|m| m.targeted);
                match node.target.and_then(|t| lib.targets.get(t)) {
                    Some(t) if targeted => format!("{name} {}", t.name),
                    _ => name.to_string(),
                }
            }
            NodeKind::Sensor { sensor, .. } => lib
                .sensors
                .get(sensor)
                .map(|s| s.name.clone())
                .unwrap_or_default(),
            NodeKind::Branch(b) => self
                .branches
                .get(b)
                .map(|x| x.name.clone())
                .unwrap_or_default(),
        }
    }

    /// A condition as script text, every operand of `not`, `and` and `or`
    /// in parentheses: `(d > 4.7) and (not (close(visitor)))`.
    pub fn cond_text(&self, c: &Cond) -> String {
        let lib = &self.library;
        let feature = |f: FeatureId| {
            lib.features
                .get(f)
                .map(|d| d.name.clone())
                .unwrap_or_else(|| format!("feature{f}"))
        };
        match c {
            Cond::Const(b) => b.to_string(),
            Cond::Cmp {
                feature: f,
                op,
                value,
                ..
            } => format!("{} {} {}", feature(*f), op.as_str(), value),
            Cond::In {
                feature: f, lo, hi, ..
            } => format!("{} in [{lo},{hi}]", feature(*f)),
            Cond::Eval { eval, target, .. } => {
                let name = lib
                    .evaluations
                    .get(*eval)
                    .map(|e| e.name.clone())
                    .unwrap_or_default();
                match target.and_then(|t| lib.targets.get(t)) {
                    Some(t) => format!("{name}({})", t.name),
                    None => name,
                }
            }
            Cond::Not(a) => format!("not ({})", self.cond_text(a)),
            Cond::And(a, b) => format!("({}) and ({})", self.cond_text(a), self.cond_text(b)),
            Cond::Or(a, b) => format!("({}) or ({})", self.cond_text(a), self.cond_text(b)),
        }
    }

    /// Every condition of the expanded tree: each node's `whenever`, then
    /// its priority clauses' `if`s, node by node.
    pub fn conditions(&self) -> impl Iterator<Item = &Cond> {
        self.nodes.iter().flat_map(|n| {
            n.condition
                .iter()
                .chain(n.priority.iter().filter_map(|p| p.condition.as_ref()))
        })
    }

    /// The features the program's conditions and priority clauses read, in
    /// library order: what a traced tick reports, once each.
    pub fn used_features(&self) -> Vec<FeatureId> {
        let mut used = vec![false; self.library.features.len()];
        for c in self.conditions() {
            c.for_each_feature(&mut |f| {
                if let Some(u) = used.get_mut(f) {
                    *u = true;
                }
            });
        }
        used.iter()
            .enumerate()
            .filter(|(_, u)| **u)
            .map(|(f, _)| f)
            .collect()
    }
}

/// Compares two priority paths the way the scheduler does: element by
/// element from the root; the first difference decides (higher wins). When
/// one path is a prefix of the other the two are tied, and declaration order
/// breaks the tie (the earlier node wins).
pub fn compare_paths(a: &[f64], b: &[f64]) -> std::cmp::Ordering {
    for (x, y) in a.iter().zip(b) {
        match x.partial_cmp(y) {
            Some(std::cmp::Ordering::Equal) | None => continue,
            Some(o) => return o,
        }
    }
    std::cmp::Ordering::Equal
}

/// The order in which a resource's candidates win when every priority on
/// their paths is constant: each candidate beats every later one (strictly
/// greater path, or a tied path and declared earlier). `None` when the
/// interpreter's rule is not a total order on them (a path tied with two
/// paths that differ, through the prefix rule).
pub fn linear_order(cands: &[NodeId], paths: &[Vec<f64>]) -> Option<Vec<usize>> {
    if cands.len() > 256 {
        return None;
    }
    let dominates = |i: usize, j: usize| match compare_paths(&paths[i], &paths[j]) {
        std::cmp::Ordering::Greater => true,
        std::cmp::Ordering::Equal => cands[i] < cands[j],
        std::cmp::Ordering::Less => false,
    };
    let mut remaining: Vec<usize> = (0..cands.len()).collect();
    let mut order = Vec::with_capacity(cands.len());
    while !remaining.is_empty() {
        let pos = remaining
            .iter()
            .position(|&k| remaining.iter().all(|&j| j == k || dominates(k, j)))?;
        order.push(remaining.remove(pos));
    }
    Some(order)
}
