//! The checker: resolves a [`Script`] against a [`Library`] and expands its
//! branches into a [`Program`], reporting every error at once, each at the
//! offending token. This module owns the entry point and the state shared by
//! the rules; each rule is a module of its own:
//!
//! * [`resolve`]: branch definitions, branch cycles, and the names of
//!   statements, targets and features;
//! * [`expand`]: branch uses expanded into the tree of nodes;
//! * [`args`]: arguments against declared parameters;
//! * [`conditions`]: `whenever` and `priority of ... if` conditions;
//! * [`overlap`]: statements that provably tie on a resource.
//!
//! Errors: unknown primitive, target, evaluation, feature, branch or argument
//! (with "did you mean"); a name of the wrong kind (a primitive where a
//! target belongs); a targeted primitive or evaluation without a target in
//! scope, or a target on an untargeted primitive; branch cycles; duplicate
//! branches; empty intervals; argument type errors; and two statements that
//! drive the same resource with tied priority while their conditions provably
//! hold at once.
//!
//! Limits: branches nest at most [`MAX_BRANCH_DEPTH`] deep, the expanded tree
//! has at most [`MAX_NODES`] nodes, at most [`MAX_AMBIGUITIES`] ambiguities
//! are reported.
//!
//! **No cascades.** A statement whose target is wrong is still expanded, with
//! a placeholder target, so nothing below it reports a missing target; a
//! targeted primitive without a target is reported once, not also for its
//! targeted evaluations; a cycle is reported once and not expanded; one error
//! inside a branch used several times is reported once. Branch bodies the
//! expansion never reaches (unused branches, duplicate definitions, bodies
//! under a statement whose own condition is wrong) are still checked, with
//! their parameters' defaults and a placeholder target.
//!
//! **Overlap rule.** Two motor nodes are *ambiguous* when they drive the same
//! resource, every node on both paths has a single unconditional priority
//! `>= 0`, the two priority paths tie (equal element by element from the
//! root, up to the shorter one — see [`compare_paths`]), and the conditions
//! along both paths can hold at once. Overlap is decided on the features
//! alone. Conditions are evaluated in three-valued (Kleene) logic where every
//! named evaluation is *unknown*; two statements are reported only when some
//! assignment of the features makes all conditions on both paths
//! *definitely* true (found exactly, by testing every bound, the midpoints
//! between bounds and a point beyond each end). Statements whose overlap
//! depends on named evaluations, or whose priorities are conditional, are
//! never reported: at run time the tie goes to the statement declared first
//! (depth-first order), in the interpreter and in compiled code alike. The
//! error points at the later statement (or, for two instances of one
//! statement through different branch uses, at the use where their paths
//! part) with a note at the other. Ambiguities are looked for among the
//! statements that resolved, alongside the other errors.

mod args;
mod conditions;
mod expand;
mod overlap;
mod resolve;

use std::collections::HashMap;

use crate::ast::Script;
use crate::diag::Diagnostic;
use crate::ir::{BranchInfo, Node, Program};
use crate::library::{literal_of, Library, Literal};

/// The most nodes an expanded program may have (branch reuse can multiply).
pub const MAX_NODES: usize = 10_000;

/// The deepest branch uses may nest (a branch using a branch using ...).
pub const MAX_BRANCH_DEPTH: usize = 64;

/// The most ambiguity errors reported for one script (each pair of
/// statements is one error; past this many the search stops).
pub const MAX_AMBIGUITIES: usize = 50;

/// The target given to statements whose own target failed to resolve (the
/// error was reported) and to branch bodies checked without a use, so that no
/// "needs a target" error follows from them.
const PLACEHOLDER_TARGET: usize = usize::MAX;

/// Checks `script` against `library`.
pub fn check(script: &Script, library: &Library) -> Result<Program, Vec<Diagnostic>> {
    let mut c = Checker {
        lib: library,
        script,
        errors: Vec::new(),
        callee_suggestions: HashMap::new(),
        branch_index: HashMap::new(),
        arg_sets: vec![Vec::new()],
        nodes: Vec::new(),
        too_large: false,
        too_deep: false,
        expanding: Vec::new(),
    };
    c.collect_branches();
    c.check_cycles();
    c.expand_root();
    c.check_unexpanded_branches();
    c.check_overlaps();
    dedup(&mut c.errors);
    if c.errors.is_empty() {
        let branches = script
            .branches
            .iter()
            .map(|b| BranchInfo {
                name: b.name.name.clone(),
                params: b
                    .params
                    .iter()
                    .filter_map(|a| literal_of(&a.value).map(|l| (a.name.name.clone(), l)))
                    .collect(),
            })
            .collect();
        Ok(Program {
            library: library.clone(),
            branches,
            nodes: c.nodes,
            arg_sets: c.arg_sets,
        })
    } else {
        c.errors.sort_by_key(|d| (d.span.line, d.span.col));
        Err(c.errors)
    }
}

/// Drops repeated diagnostics (same place, same message), keeping the
/// first; a hash set keeps this linear in the number of errors.
fn dedup(errors: &mut Vec<Diagnostic>) {
    let mut seen: std::collections::HashSet<(usize, String)> = std::collections::HashSet::new();
    errors.retain(|d| seen.insert((d.span.start, d.message.clone())));
}

struct Checker<'a> {
    lib: &'a Library,
    script: &'a Script,
    errors: Vec<Diagnostic>,
    branch_index: HashMap<String, usize>,
    arg_sets: Vec<Vec<(String, Literal)>>,
    nodes: Vec<Node>,
    too_large: bool,
    too_deep: bool,
    /// The branches whose bodies are being expanded (innermost last).
    expanding: Vec<usize>,
    /// "Did you mean" for each unknown callee name seen so far (a script
    /// repeating one misspelling costs one search).
    callee_suggestions: HashMap<String, Option<String>>,
}

impl Checker<'_> {
    fn err(&mut self, d: Diagnostic) {
        self.errors.push(d);
    }
}

fn list(names: &[&str]) -> String {
    let v: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    v.join(", ")
}
