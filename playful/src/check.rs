//! The checker: resolves a [`Script`] against a [`Library`] and expands its
//! branches into a [`Program`], reporting every error at once, each at the
//! offending token.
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

use std::collections::HashMap;

use crate::ast::{self, Script, Statement, Value};
use crate::diag::Diagnostic;
use crate::ir::{compare_paths, BranchInfo, Cond, Node, NodeKind, PriorityClause, Program};
use crate::library::{literal_of, Library, Literal, NameKind, ParamDecl};
use crate::printer::bound;
use crate::span::Span;
use crate::suggest;

/// The most nodes an expanded program may have (branch reuse can multiply).
pub const MAX_NODES: usize = 10_000;

/// The deepest branch uses may nest (a branch using a branch using ...).
pub const MAX_BRANCH_DEPTH: usize = 64;

/// The most ambiguity errors reported for one script (each pair of
/// statements is one error; past this many the search stops).
pub const MAX_AMBIGUITIES: usize = 50;

/// A motor node's priorities, conditions and node ids along its path, root first.
type Path<'n> = (Vec<f64>, Vec<&'n Cond>, Vec<usize>);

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
    let root: Vec<&Statement> = script.statements.iter().collect();
    c.expand(&root, None, &[], None, 0, &mut Vec::new());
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
            script: script.clone(),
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

/// What a statement's name resolves to.
enum Callee {
    Motor(usize),
    Sensor(usize),
    Branch(usize),
}

impl<'a> Checker<'a> {
    fn err(&mut self, d: Diagnostic) {
        self.errors.push(d);
    }

    fn collect_branches(&mut self) {
        for (i, b) in self.script.branches.iter().enumerate() {
            let name = &b.name.name;
            if let Some(&first) = self.branch_index.get(name) {
                let first_span = self.script.branches[first].name.span;
                self.err(
                    Diagnostic::error(b.name.span, format!("branch `{name}` is defined twice"))
                        .note("first defined here", Some(first_span)),
                );
            } else if let Some(kind) = self.lib.lookup(name) {
                self.err(
                    Diagnostic::error(
                        b.name.span,
                        format!(
                            "branch `{name}` has the name of {} of the library",
                            kind.describe()
                        ),
                    )
                    .help("rename the branch"),
                );
            } else {
                self.branch_index.insert(name.clone(), i);
            }
            let mut seen: Vec<&str> = Vec::new();
            for p in &b.params {
                if seen.contains(&p.name.name.as_str()) {
                    self.err(Diagnostic::error(
                        p.name.span,
                        format!("parameter `{}` is declared twice", p.name.name),
                    ));
                }
                seen.push(&p.name.name);
                if literal_of(&p.value).is_none() {
                    self.err(Diagnostic::error(
                        p.value.span(),
                        "a branch parameter's default must be a number, boolean, string or list of numbers",
                    ));
                }
            }
        }
    }

    /// Reports each cycle once, at the use that closes it. Iterative, so a
    /// long chain of branches cannot overflow the stack.
    fn check_cycles(&mut self) {
        let script = self.script;
        let n = script.branches.len();
        // 0 = unvisited, 1 = on the stack, 2 = done
        let mut state = vec![0u8; n];
        for start in 0..n {
            if state[start] != 0 {
                continue;
            }
            state[start] = 1;
            // (branch, index of the next statement of its body to visit)
            let mut stack: Vec<(usize, usize)> = vec![(start, 0)];
            while let Some(top) = stack.last_mut() {
                let (b, i) = *top;
                let body = &script.branches[b].body;
                let Some(s) = body.get(i) else {
                    state[b] = 2;
                    stack.pop();
                    continue;
                };
                top.1 += 1;
                let Some(&callee) = self.branch_index.get(&s.name.name) else {
                    continue;
                };
                match state[callee] {
                    0 => {
                        state[callee] = 1;
                        stack.push((callee, 0));
                    }
                    1 => {
                        let pos = stack.iter().position(|&(x, _)| x == callee).unwrap_or(0);
                        let mut names: Vec<&str> = stack[pos..]
                            .iter()
                            .map(|&(x, _)| script.branches[x].name.name.as_str())
                            .collect();
                        names.push(script.branches[callee].name.name.as_str());
                        let msg = format!(
                            "branch `{}` uses itself: {}",
                            script.branches[callee].name.name,
                            names.join(" -> ")
                        );
                        self.err(Diagnostic::error(s.name.span, msg).help(
                            "a branch cannot contain itself, directly or through other branches",
                        ));
                    }
                    _ => {}
                }
            }
        }
    }

    fn default_env(&self, branch: usize) -> Vec<(String, Literal)> {
        self.script
            .branches
            .get(branch)
            .map(|b| {
                b.params
                    .iter()
                    .filter_map(|a| literal_of(&a.value).map(|l| (a.name.name.clone(), l)))
                    .collect()
            })
            .unwrap_or_default()
    }

    /// Bodies the expansion never reached (unused branches, duplicate
    /// definitions, branches with a library name, bodies under a statement
    /// whose condition was wrong) are still checked, with their defaults and a
    /// placeholder target; the nodes they produce are thrown away.
    fn check_unexpanded_branches(&mut self) {
        let used: Vec<usize> = self
            .nodes
            .iter()
            .filter_map(|n| match n.kind {
                NodeKind::Branch(b) => Some(b),
                _ => None,
            })
            .collect();
        let script = self.script;
        let kept_nodes = std::mem::take(&mut self.nodes);
        let kept_sets = self.arg_sets.len();
        for (i, b) in script.branches.iter().enumerate() {
            if used.contains(&i) {
                continue;
            }
            let env = self.default_env(i);
            let body: Vec<&Statement> = b.body.iter().collect();
            self.expanding.push(i);
            self.expand(
                &body,
                Some(PLACEHOLDER_TARGET),
                &env,
                None,
                1,
                &mut Vec::new(),
            );
            self.expanding.pop();
            self.nodes.clear();
        }
        self.nodes = kept_nodes;
        self.arg_sets.truncate(kept_sets);
    }

    fn resolve_target(&mut self, s: &Statement) -> Result<Option<usize>, ()> {
        let Some(t) = &s.target else { return Ok(None) };
        match self.lib.lookup(&t.name) {
            Some(NameKind::Target(i)) => Ok(Some(i)),
            Some(kind) => {
                let help =
                    suggest::did_you_mean(&t.name, self.lib.target_names()).unwrap_or_else(|| {
                        format!("the targets are {}", list(&self.lib.target_names()))
                    });
                self.err(
                    Diagnostic::error(
                        t.span,
                        format!("`{}` is {}, not a target", t.name, kind.describe()),
                    )
                    .help(help),
                );
                Err(())
            }
            None => {
                if self.branch_index.contains_key(&t.name) {
                    self.err(
                        Diagnostic::error(
                            t.span,
                            format!("`{}` is a branch, not a target", t.name),
                        )
                        .help(format!(
                            "the targets are {}",
                            list(&self.lib.target_names())
                        )),
                    );
                } else {
                    let help = suggest::did_you_mean(&t.name, self.lib.target_names())
                        .unwrap_or_else(|| {
                            format!("the targets are {}", list(&self.lib.target_names()))
                        });
                    self.err(
                        Diagnostic::error(t.span, format!("unknown target `{}`", t.name))
                            .help(help),
                    );
                }
                Err(())
            }
        }
    }

    fn resolve_callee(&mut self, s: &Statement, lib: &Library) -> Result<Callee, ()> {
        let name = &s.name.name;
        if let Some(&b) = self.branch_index.get(name) {
            return Ok(Callee::Branch(b));
        }
        match lib.lookup(name) {
            Some(NameKind::Motor(m)) => Ok(Callee::Motor(m)),
            Some(NameKind::Sensor(x)) => Ok(Callee::Sensor(x)),
            Some(kind) => {
                let mut d = Diagnostic::error(
                    s.name.span,
                    format!("`{name}` is {}, not a primitive or branch", kind.describe()),
                );
                if matches!(kind, NameKind::Target(_)) {
                    d = d.help(format!(
                        "to associate a primitive with `{name}`, write `targeting {name}: PRIMITIVE`"
                    ));
                }
                self.err(d);
                Err(())
            }
            None => {
                let script = self.script;
                let help = self
                    .callee_suggestions
                    .entry(name.clone())
                    .or_insert_with(|| {
                        let mut cands = lib.primitive_names();
                        cands.extend(script.branches.iter().map(|b| b.name.name.as_str()));
                        suggest::did_you_mean(name, cands)
                    })
                    .clone();
                self.err(
                    Diagnostic::error(s.name.span, format!("unknown primitive or branch `{name}`"))
                        .maybe_help(help),
                );
                Err(())
            }
        }
    }

    /// Expands `stmts` (the body of `branch`, or the root) into nodes.
    fn expand(
        &mut self,
        stmts: &[&Statement],
        inherited: Option<usize>,
        env: &[(String, Literal)],
        parent: Option<usize>,
        depth: usize,
        uses: &mut Vec<Span>,
    ) {
        let lib = self.lib;
        for s in stmts {
            if self.nodes.len() >= MAX_NODES {
                if !self.too_large {
                    self.too_large = true;
                    self.err(
                        Diagnostic::error(
                            s.name.span,
                            format!("the expanded behavior tree has more than {MAX_NODES} nodes"),
                        )
                        .help("branch reuse multiplies nodes; flatten some branches"),
                    );
                }
                return;
            }
            let own = self.resolve_target(s);
            let callee = self.resolve_callee(s, lib);
            // A target that failed to resolve was reported already; carry a
            // placeholder so no "needs a target" error follows from it.
            let target_failed = own.is_err();
            let own = own.unwrap_or(None);
            let target = if target_failed {
                Some(PLACEHOLDER_TARGET)
            } else {
                own.or(inherited)
            };
            // A targeted primitive without a target gets one error; its
            // targeted evaluations are not also reported as lacking one.
            let missing_target = target.is_none()
                && matches!(callee, Ok(Callee::Motor(m)) if lib.motors[m].targeted);
            let cond_target = if missing_target {
                Some(PLACEHOLDER_TARGET)
            } else {
                target
            };
            // The conditions are checked even when the name is wrong: their
            // errors are independent of it.
            let condition = s
                .condition
                .as_ref()
                .and_then(|c| self.cond(c, cond_target, env).ok());
            let condition_ok = s.condition.is_none() || condition.is_some();
            let mut priority = Vec::new();
            let mut prio_ok = true;
            for p in &s.priority {
                let cond = match &p.condition {
                    Some(c) => match self.cond(c, cond_target, env) {
                        Ok(c) => Some(c),
                        Err(()) => {
                            prio_ok = false;
                            None
                        }
                    },
                    None => None,
                };
                priority.push(PriorityClause {
                    value: p.value.value,
                    condition: cond,
                });
            }
            if priority.is_empty() {
                priority.push(PriorityClause {
                    value: 1.0,
                    condition: None,
                });
            }
            let Ok(callee) = callee else {
                continue;
            };
            let kind = match callee {
                Callee::Motor(m) => {
                    let decl = &lib.motors[m];
                    let mut ok = true;
                    if own.is_some() && !decl.targeted {
                        let tspan = s.target.as_ref().map(|t| t.span).unwrap_or(s.name.span);
                        self.err(
                            Diagnostic::error(
                                s.name.span,
                                format!("`{}` does not take a target", s.name.name),
                            )
                            .note("the target is given here", Some(tspan))
                            .help(format!("remove `targeting ...:` before `{}`", s.name.name)),
                        );
                        ok = false;
                    }
                    if decl.targeted && target.is_none() {
                        let mut d = Diagnostic::error(
                            s.name.span,
                            format!("`{}` needs a target", s.name.name),
                        )
                        .help(format!(
                            "write `targeting TARGET: {}` (targets: {})",
                            s.name.name,
                            list(&lib.target_names())
                        ));
                        if let Some(u) = uses.last() {
                            d = d.note(
                                "the enclosing branch is used here without a target",
                                Some(*u),
                            );
                        }
                        self.err(d);
                        ok = false;
                    }
                    let args = self.args(&s.args, &decl.params, env, &s.name.name);
                    let (true, Ok(args)) = (ok, args) else {
                        continue;
                    };
                    NodeKind::Motor { motor: m, args }
                }
                Callee::Sensor(x) => {
                    let decl = &lib.sensors[x];
                    let mut ok = true;
                    if let Some(t) = &s.target {
                        self.err(
                            Diagnostic::error(
                                t.span,
                                format!(
                                    "sensor `{}` feeds a target; it is not targeted",
                                    decl.name
                                ),
                            )
                            .help(format!("write `{} | out=TARGET`", s.name.name)),
                        );
                        ok = false;
                    }
                    let mut out = decl.feeds.first().copied();
                    let mut rest = Vec::new();
                    let mut out_given: Option<Span> = None;
                    for a in &s.args {
                        if a.name.name != "out" {
                            rest.push(a.clone());
                            continue;
                        }
                        if out_given.is_some() {
                            self.err(Diagnostic::error(
                                a.name.span,
                                "argument `out` is given twice",
                            ));
                            ok = false;
                            continue;
                        }
                        out_given = Some(a.name.span);
                        match &a.value {
                            Value::Name(t) => match lib.lookup(&t.name) {
                                Some(NameKind::Target(ti)) if decl.feeds.contains(&ti) => {
                                    out = Some(ti)
                                }
                                Some(NameKind::Target(_)) => {
                                    let fed: Vec<&str> = decl
                                        .feeds
                                        .iter()
                                        .map(|&f| lib.targets[f].name.as_str())
                                        .collect();
                                    self.err(
                                        Diagnostic::error(
                                            t.span,
                                            format!(
                                                "sensor `{}` does not feed target `{}`",
                                                decl.name, t.name
                                            ),
                                        )
                                        .help(format!("it feeds {}", list(&fed))),
                                    );
                                    ok = false;
                                }
                                Some(k) => {
                                    self.err(Diagnostic::error(
                                        t.span,
                                        format!("`{}` is {}, not a target", t.name, k.describe()),
                                    ));
                                    ok = false;
                                }
                                None => {
                                    let help = suggest::did_you_mean(&t.name, lib.target_names());
                                    self.err(
                                        Diagnostic::error(
                                            t.span,
                                            format!("unknown target `{}`", t.name),
                                        )
                                        .maybe_help(help),
                                    );
                                    ok = false;
                                }
                            },
                            v => {
                                self.err(Diagnostic::error(
                                    v.span(),
                                    "`out` names the target the sensor feeds",
                                ));
                                ok = false;
                            }
                        }
                    }
                    let args = self.args(&rest, &decl.params, env, &s.name.name);
                    let (true, Ok(args), Some(out)) = (ok, args, out) else {
                        continue;
                    };
                    NodeKind::Sensor {
                        sensor: x,
                        out,
                        args,
                    }
                }
                Callee::Branch(b) => NodeKind::Branch(b),
            };
            if !condition_ok || !prio_ok {
                continue;
            }
            let id = self.nodes.len();
            self.nodes.push(Node {
                parent,
                depth,
                kind,
                target,
                condition,
                priority,
                end: id + 1,
                span: s.name.span,
            });
            if let NodeKind::Branch(b) = kind {
                let def = &self.script.branches[b];
                // The branch's parameters: defaults overridden by the call.
                let mut benv: Vec<(String, Literal)> = self.default_env(b);
                let decls: Vec<ParamDecl> = benv
                    .iter()
                    .map(|(n, l)| ParamDecl {
                        name: n.clone(),
                        default: l.clone(),
                    })
                    .collect();
                if let Ok(set) = self.args(&s.args, &decls, env, &s.name.name) {
                    benv = self.arg_sets[set].clone();
                }
                if self.expanding.contains(&b) {
                    // A cycle, reported by `check_cycles`: do not recurse.
                    continue;
                }
                if depth + 1 >= MAX_BRANCH_DEPTH {
                    if !self.too_deep {
                        self.too_deep = true;
                        self.err(
                            Diagnostic::error(
                                s.name.span,
                                format!(
                                    "branches are nested more than {MAX_BRANCH_DEPTH} deep here"
                                ),
                            )
                            .help("flatten some branches"),
                        );
                    }
                    continue;
                }
                let body: Vec<&Statement> = def.body.iter().collect();
                uses.push(s.name.span);
                self.expanding.push(b);
                self.expand(&body, target, &benv, Some(id), depth + 1, uses);
                self.expanding.pop();
                uses.pop();
                let end = self.nodes.len();
                self.nodes[id].end = end;
            }
        }
    }

    /// Resolves arguments against declared parameters; returns the interned
    /// full argument set.
    fn args(
        &mut self,
        args: &[ast::Arg],
        params: &[ParamDecl],
        env: &[(String, Literal)],
        owner: &str,
    ) -> Result<usize, ()> {
        let mut values: Vec<(String, Literal)> = params
            .iter()
            .map(|p| (p.name.clone(), p.default.clone()))
            .collect();
        let mut ok = true;
        let mut given: Vec<&str> = Vec::new();
        for a in args {
            let Some(pi) = params.iter().position(|p| p.name == a.name.name) else {
                let help =
                    suggest::did_you_mean(&a.name.name, params.iter().map(|p| p.name.as_str()))
                        .unwrap_or_else(|| {
                            if params.is_empty() {
                                format!("`{owner}` takes no arguments")
                            } else {
                                let names: Vec<&str> =
                                    params.iter().map(|p| p.name.as_str()).collect();
                                format!("`{owner}` takes {}", list(&names))
                            }
                        });
                self.err(
                    Diagnostic::error(
                        a.name.span,
                        format!("unknown argument `{}` for `{owner}`", a.name.name),
                    )
                    .help(help),
                );
                ok = false;
                continue;
            };
            if given.contains(&a.name.name.as_str()) {
                self.err(Diagnostic::error(
                    a.name.span,
                    format!("argument `{}` is given twice", a.name.name),
                ));
                ok = false;
                continue;
            }
            given.push(&a.name.name);
            let value = match &a.value {
                Value::Name(n) => match env.iter().find(|(k, _)| *k == n.name) {
                    Some((_, v)) => v.clone(),
                    None => {
                        let help = suggest::did_you_mean(
                            &n.name,
                            env.iter().map(|(k, _)| k.as_str()),
                        )
                        .unwrap_or_else(|| {
                            "a name as a value refers to a parameter of the enclosing branch"
                                .to_string()
                        });
                        self.err(
                            Diagnostic::error(n.span, format!("unknown parameter `{}`", n.name))
                                .help(help),
                        );
                        ok = false;
                        continue;
                    }
                },
                v => match literal_of(v) {
                    Some(l) => l,
                    None => {
                        self.err(Diagnostic::error(
                            v.span(),
                            "a list argument may only hold numbers",
                        ));
                        ok = false;
                        continue;
                    }
                },
            };
            let expected = &params[pi].default;
            if !expected.same_type(&value) {
                self.err(Diagnostic::error(
                    a.value.span(),
                    format!(
                        "argument `{}` of `{owner}` is a {}, found a {}",
                        a.name.name,
                        expected.type_name(),
                        value.type_name()
                    ),
                ));
                ok = false;
                continue;
            }
            values[pi].1 = value;
        }
        if !ok {
            return Err(());
        }
        if values.is_empty() {
            return Ok(0);
        }
        if let Some(i) = self.arg_sets.iter().position(|s| *s == values) {
            return Ok(i);
        }
        self.arg_sets.push(values);
        Ok(self.arg_sets.len() - 1)
    }

    /// Resolves a condition. `target` is the target in scope (`Some(0)` is
    /// passed when checking statically, so missing-target errors are left to
    /// the expansion).
    fn cond(
        &mut self,
        c: &ast::Cond,
        target: Option<usize>,
        env: &[(String, Literal)],
    ) -> Result<Cond, ()> {
        match c {
            ast::Cond::Bool(b, _) => Ok(Cond::Const(*b)),
            ast::Cond::Cmp { feature, op, value } => {
                let f = self.feature(feature)?;
                Ok(Cond::Cmp {
                    feature: f,
                    op: *op,
                    value: value.value,
                })
            }
            ast::Cond::In {
                feature,
                lo,
                hi,
                span,
            } => {
                let f = self.feature(feature);
                if lo.value > hi.value {
                    self.err(
                        Diagnostic::error(
                            *span,
                            format!(
                                "empty interval: the lower bound {} is above the upper bound {}",
                                bound(lo.value),
                                bound(hi.value)
                            ),
                        )
                        .help(format!(
                            "did you mean `[{}, {}]`?",
                            bound(hi.value),
                            bound(lo.value)
                        )),
                    );
                    return Err(());
                }
                Ok(Cond::In {
                    feature: f?,
                    lo: lo.value,
                    hi: hi.value,
                })
            }
            ast::Cond::Eval { name, args } => match self.lib.lookup(&name.name) {
                Some(NameKind::Evaluation(e)) => {
                    let decl = &self.lib.evaluations[e];
                    if decl.targeted && target.is_none() {
                        self.err(
                            Diagnostic::error(
                                name.span,
                                format!("evaluation `{}` needs a target", name.name),
                            )
                            .help("use it in a statement with `targeting TARGET:`"),
                        );
                        return Err(());
                    }
                    let params = decl.params.clone();
                    let targeted = decl.targeted;
                    let a = self.args(args, &params, env, &name.name)?;
                    Ok(Cond::Eval {
                        eval: e,
                        target: if targeted { target } else { None },
                        args: a,
                    })
                }
                Some(NameKind::Feature(_)) => {
                    self.err(
                        Diagnostic::error(
                            name.span,
                            format!("`{}` is a numeric feature, not an evaluation", name.name),
                        )
                        .help(format!(
                            "compare it, e.g. `{0} > 1.0` or `{0} in [0.5, 2.0]`",
                            name.name
                        )),
                    );
                    Err(())
                }
                Some(kind) => {
                    self.err(Diagnostic::error(
                        name.span,
                        format!("`{}` is {}, not an evaluation", name.name, kind.describe()),
                    ));
                    Err(())
                }
                None if self.branch_index.contains_key(&name.name) => {
                    self.err(
                        Diagnostic::error(
                            name.span,
                            format!("`{}` is a branch, not an evaluation", name.name),
                        )
                        .help("a condition names an evaluation or compares a feature"),
                    );
                    Err(())
                }
                None => {
                    let mut cands: Vec<&str> = self
                        .lib
                        .evaluations
                        .iter()
                        .map(|e| e.name.as_str())
                        .collect();
                    cands.extend(self.lib.features.iter().map(|f| f.name.as_str()));
                    let help = suggest::did_you_mean(&name.name, cands);
                    self.err(
                        Diagnostic::error(name.span, format!("unknown evaluation `{}`", name.name))
                            .maybe_help(help),
                    );
                    Err(())
                }
            },
            ast::Cond::Not(inner, _) => Ok(Cond::Not(Box::new(self.cond(inner, target, env)?))),
            ast::Cond::And(a, b) => {
                let a = self.cond(a, target, env);
                let b = self.cond(b, target, env);
                Ok(Cond::And(Box::new(a?), Box::new(b?)))
            }
            ast::Cond::Or(a, b) => {
                let a = self.cond(a, target, env);
                let b = self.cond(b, target, env);
                Ok(Cond::Or(Box::new(a?), Box::new(b?)))
            }
        }
    }

    fn feature(&mut self, f: &ast::Ident) -> Result<usize, ()> {
        match self.lib.lookup(&f.name) {
            Some(NameKind::Feature(i)) => Ok(i),
            Some(kind) => {
                self.err(
                    Diagnostic::error(
                        f.span,
                        format!("`{}` is {}, not a numeric feature", f.name, kind.describe()),
                    )
                    .help(format!(
                        "the numeric features are {}",
                        list(
                            &self
                                .lib
                                .features
                                .iter()
                                .map(|x| x.name.as_str())
                                .collect::<Vec<_>>()
                        )
                    )),
                );
                Err(())
            }
            None => {
                let mut cands: Vec<&str> =
                    self.lib.features.iter().map(|x| x.name.as_str()).collect();
                cands.extend(self.lib.evaluations.iter().map(|e| e.name.as_str()));
                let help = suggest::did_you_mean(&f.name, cands);
                self.err(
                    Diagnostic::error(f.span, format!("unknown feature `{}`", f.name))
                        .maybe_help(help),
                );
                Err(())
            }
        }
    }

    fn check_overlaps(&mut self) {
        // A statement naming a branch that was rejected for having a
        // library name resolved to the library's primitive instead; its
        // ambiguities would be follow-on errors.
        let shadowed: Vec<&str> = self
            .script
            .branches
            .iter()
            .filter(|b| self.lib.lookup(&b.name.name).is_some())
            .map(|b| b.name.name.as_str())
            .collect();
        let nres = self.lib.resources.len();
        // Each motor node's priority path and conditions, computed once.
        let paths: Vec<Option<Path>> = (0..self.nodes.len())
            .map(|n| match self.nodes[n].kind {
                NodeKind::Motor { motor, .. }
                    if !shadowed.contains(&self.lib.motors[motor].name.as_str())
                        && !self.lib.aliases.iter().any(|a| {
                            a.of == self.lib.motors[motor].name
                                && shadowed.contains(&a.name.as_str())
                        }) =>
                {
                    self.path_of(n)
                }
                _ => None,
            })
            .collect();
        let mut found = Vec::new();
        let mut budget = MAX_OVERLAP_WORK;
        'resources: for r in 0..nres {
            let motors: Vec<usize> = (0..self.nodes.len())
                .filter(|&n| paths[n].is_some())
                .filter(|&n| match self.nodes[n].kind {
                    NodeKind::Motor { motor, .. } => self.lib.motors[motor].resource == r,
                    _ => false,
                })
                .collect();
            for (ai, &a) in motors.iter().enumerate() {
                for &b in &motors[ai + 1..] {
                    if found.len() >= MAX_AMBIGUITIES || budget == 0 {
                        break 'resources;
                    }
                    if let (Some(pa), Some(pb)) = (&paths[a], &paths[b]) {
                        if let Some(d) = self.overlap(a, pa, b, pb, r, &mut budget) {
                            found.push(d);
                        }
                    }
                }
            }
        }
        self.errors.extend(found);
    }

    /// The path of a node: its priorities (when all static and none
    /// negative), its conditions and its node ids, root first.
    fn path_of(&self, n: usize) -> Option<Path<'_>> {
        let nodes = &self.nodes;
        let mut ids = vec![n];
        let mut cur = nodes[n].parent;
        while let Some(c) = cur {
            ids.push(c);
            cur = nodes[c].parent;
        }
        ids.reverse();
        let mut prios = Vec::new();
        let mut conds = Vec::new();
        for &i in &ids {
            let node = &nodes[i];
            let p = node.static_priority()?;
            if p < 0.0 {
                return None;
            }
            prios.push(p);
            if let Some(c) = &node.condition {
                conds.push(c);
            }
        }
        Some((prios, conds, ids))
    }

    fn overlap(
        &self,
        a: usize,
        (pa, ca, ia): &Path,
        b: usize,
        (pb, cb, ib): &Path,
        resource: usize,
        budget: &mut usize,
    ) -> Option<Diagnostic> {
        if compare_paths(pa, pb) != std::cmp::Ordering::Equal {
            return None;
        }
        let witness = find_overlap(ca, cb, self.lib.features.len(), budget)?;
        // Point at the later instance; if both come from the same statement,
        // at the use where their paths part.
        let split = ia.iter().zip(ib.iter()).take_while(|(x, y)| x == y).count();
        let (sa, sb) = (self.nodes[a].span, self.nodes[b].span);
        let at = if sa.start == sb.start {
            ib.get(split).map(|&i| self.nodes[i].span).unwrap_or(sb)
        } else {
            sb
        };
        let name = |n: usize| match self.nodes[n].kind {
            NodeKind::Motor { motor, .. } => self.lib.motors[motor].name.clone(),
            _ => String::new(),
        };
        let mut point = String::new();
        for (f, v) in witness.iter().enumerate() {
            if let Some(v) = v {
                if !point.is_empty() {
                    point.push_str(", ");
                }
                point.push_str(&format!("{} = {}", self.lib.features[f].name, fmt_num(*v)));
            }
        }
        let when = if point.is_empty() {
            "always".to_string()
        } else {
            format!("e.g. at {point}")
        };
        Some(
            Diagnostic::error(
                at,
                format!(
                    "ambiguous: `{}` and `{}` both drive `{}` with the same priority, and both hold {when}",
                    name(b),
                    name(a),
                    self.lib.resources[resource].name
                ),
            )
            .note("the other statement is here", Some(sa))
            .help("make the conditions disjoint or give one statement a higher `priority of`"),
        )
    }
}

fn fmt_num(v: f64) -> String {
    let r = (v * 1000.0).round() / 1000.0;
    format!("{r}")
}

fn list(names: &[&str]) -> String {
    let v: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    v.join(", ")
}

/// Three-valued truth: `Some(b)` when definite, `None` when it depends on an evaluation.
fn kleene(c: &Cond, x: &[f64]) -> Option<bool> {
    match c {
        Cond::Const(b) => Some(*b),
        Cond::Cmp { feature, op, value } => {
            let v = x.get(*feature).copied().unwrap_or(f64::NAN);
            Some(op.apply(v, *value))
        }
        Cond::In { feature, lo, hi } => {
            let v = x.get(*feature).copied().unwrap_or(f64::NAN);
            Some(*lo <= v && v <= *hi)
        }
        Cond::Eval { .. } => None,
        Cond::Not(c) => kleene(c, x).map(|b| !b),
        Cond::And(a, b) => match (kleene(a, x), kleene(b, x)) {
            (Some(false), _) | (_, Some(false)) => Some(false),
            (Some(true), Some(true)) => Some(true),
            _ => None,
        },
        Cond::Or(a, b) => match (kleene(a, x), kleene(b, x)) {
            (Some(true), _) | (_, Some(true)) => Some(true),
            (Some(false), Some(false)) => Some(false),
            _ => None,
        },
    }
}

/// Collects the bounds each feature is compared against.
fn breakpoints(c: &Cond, out: &mut [Vec<f64>]) {
    match c {
        Cond::Cmp { feature, value, .. } => {
            if let Some(v) = out.get_mut(*feature) {
                v.push(*value)
            }
        }
        Cond::In { feature, lo, hi } => {
            if let Some(v) = out.get_mut(*feature) {
                v.push(*lo);
                v.push(*hi);
            }
        }
        Cond::Not(c) => breakpoints(c, out),
        Cond::And(a, b) | Cond::Or(a, b) => {
            breakpoints(a, out);
            breakpoints(b, out);
        }
        Cond::Const(_) | Cond::Eval { .. } => {}
    }
}

/// The most sample points the overlap search visits for one pair of
/// statements before giving up (and reporting nothing for that pair).
const MAX_SAMPLES: usize = 100_000;

/// The most sample points the overlap search visits for a whole script; past
/// that it stops, reporting what it found (only huge expanded trees get there).
const MAX_OVERLAP_WORK: usize = 2_000_000;

/// A feature assignment where all conditions of `a` and all of `b` are
/// definitely true, if there is one. Exact for conditions made of
/// comparisons and intervals: truth only changes at the bounds, so testing
/// every bound, the midpoints between them and a point beyond each end
/// covers every cell.
pub(crate) fn find_overlap(
    a: &[&Cond],
    b: &[&Cond],
    nfeatures: usize,
    budget: &mut usize,
) -> Option<Vec<Option<f64>>> {
    let mut bps: Vec<Vec<f64>> = vec![Vec::new(); nfeatures];
    for c in a.iter().chain(b) {
        breakpoints(c, &mut bps);
    }
    let mut samples: Vec<Vec<f64>> = Vec::new();
    let mut used = vec![false; nfeatures];
    for (f, v) in bps.iter_mut().enumerate() {
        v.sort_by(|x, y| x.total_cmp(y));
        v.dedup();
        let mut s = Vec::new();
        if let (Some(first), Some(last)) = (v.first(), v.last()) {
            used[f] = true;
            // Beyond each end by at least 1 (more for large bounds, where
            // adding 1 would round back to the bound).
            s.push(first - first.abs().max(1.0));
            for w in v.windows(2) {
                s.push(w[0]);
                // Halves first, so huge bounds do not overflow.
                s.push(w[0] / 2.0 + w[1] / 2.0);
            }
            s.push(*last);
            s.push(last + last.abs().max(1.0));
        } else {
            s.push(0.0);
        }
        samples.push(s);
    }
    let total = samples
        .iter()
        .try_fold(1usize, |acc, s| acc.checked_mul(s.len()))?;
    if total > MAX_SAMPLES {
        return None;
    }
    if total > *budget {
        *budget = 0;
        return None;
    }
    *budget -= total;
    let mut idx = vec![0usize; nfeatures];
    let mut x = vec![0.0; nfeatures];
    for _ in 0..total {
        for f in 0..nfeatures {
            x[f] = samples[f][idx[f]];
        }
        let all = |cs: &[&Cond]| cs.iter().all(|c| kleene(c, &x) == Some(true));
        if all(a) && all(b) {
            return Some(
                x.iter()
                    .zip(&used)
                    .map(|(v, u)| if *u { Some(*v) } else { None })
                    .collect(),
            );
        }
        for f in 0..nfeatures {
            idx[f] += 1;
            if idx[f] < samples[f].len() {
                break;
            }
            idx[f] = 0;
        }
    }
    None
}

/// Renders the checked program's motor node as `primitive` or `target.primitive`.
pub fn describe_node(p: &Program, n: usize) -> String {
    let Some(node) = p.nodes.get(n) else {
        return String::new();
    };
    match node.kind {
        NodeKind::Motor { motor, .. } => match node.target {
            Some(t) if p.library.motors[motor].targeted => {
                format!(
                    "{} {}",
                    p.library.motors[motor].name, p.library.targets[t].name
                )
            }
            _ => p.library.motors[motor].name.clone(),
        },
        NodeKind::Sensor { sensor, .. } => p.library.sensors[sensor].name.clone(),
        NodeKind::Branch(b) => p
            .branches
            .get(b)
            .map(|x| x.name.clone())
            .unwrap_or_default(),
    }
}
