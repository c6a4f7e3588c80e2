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
//! **Overlap rule.** Overlap is decided on the features alone. Conditions are
//! evaluated in three-valued (Kleene) logic where every named evaluation is
//! *unknown*; two statements are reported only when some assignment of the
//! features makes both conditions *definitely* true. Statements whose overlap
//! depends on named evaluations, or whose priorities are conditional, are
//! never reported: at run time the tie goes to the statement declared first
//! (depth-first order), in the interpreter and in compiled code alike.

use std::collections::HashMap;

use crate::ast::{self, Script, Statement, Value};
use crate::diag::Diagnostic;
use crate::ir::{compare_paths, BranchInfo, Cond, Node, NodeKind, PriorityClause, Program};
use crate::library::{literal_of, Library, Literal, NameKind, ParamDecl};
use crate::span::Span;
use crate::suggest;

/// The most nodes an expanded program may have (branch reuse can multiply).
pub const MAX_NODES: usize = 10_000;

/// Checks `script` against `library`.
pub fn check(script: &Script, library: &Library) -> Result<Program, Vec<Diagnostic>> {
    let mut c = Checker {
        lib: library,
        script,
        errors: Vec::new(),
        branch_index: HashMap::new(),
        arg_sets: vec![Vec::new()],
        nodes: Vec::new(),
        too_large: false,
    };
    c.collect_branches();
    c.check_cycles();
    let root: Vec<&Statement> = script.statements.iter().collect();
    if c.errors_fatal_for_expansion() {
        // Still resolve every statement so that all errors are reported.
        c.resolve_all_statically();
    } else {
        c.expand(&root, None, &[], None, 0, &mut Vec::new());
        c.resolve_unused_branches();
    }
    if c.errors.is_empty() {
        c.check_overlaps();
    }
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

fn dedup(errors: &mut Vec<Diagnostic>) {
    let mut seen: Vec<(usize, String)> = Vec::new();
    errors.retain(|d| {
        let key = (d.span.start, d.message.clone());
        if seen.contains(&key) {
            false
        } else {
            seen.push(key);
            true
        }
    });
}

struct Checker<'a> {
    lib: &'a Library,
    script: &'a Script,
    errors: Vec<Diagnostic>,
    branch_index: HashMap<String, usize>,
    arg_sets: Vec<Vec<(String, Literal)>>,
    nodes: Vec<Node>,
    too_large: bool,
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
                continue;
            }
            if let Some(kind) = self.lib.lookup(name) {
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
                continue;
            }
            self.branch_index.insert(name.clone(), i);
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

    /// Reports each cycle once, at the use that closes it.
    fn check_cycles(&mut self) {
        // 0 = unvisited, 1 = on stack, 2 = done
        let n = self.script.branches.len();
        let mut state = vec![0u8; n];
        let mut stack: Vec<usize> = Vec::new();
        for start in 0..n {
            if state[start] == 0 {
                self.cycle_dfs(start, &mut state, &mut stack);
            }
        }
    }

    fn cycle_dfs(&mut self, b: usize, state: &mut [u8], stack: &mut Vec<usize>) {
        state[b] = 1;
        stack.push(b);
        let body = &self.script.branches[b].body;
        for s in body {
            let Some(&callee) = self.branch_index.get(&s.name.name) else {
                continue;
            };
            match state[callee] {
                0 => self.cycle_dfs(callee, state, stack),
                1 => {
                    let pos = stack.iter().position(|&x| x == callee).unwrap_or(0);
                    let mut names: Vec<&str> = stack[pos..]
                        .iter()
                        .map(|&i| self.script.branches[i].name.name.as_str())
                        .collect();
                    names.push(self.script.branches[callee].name.name.as_str());
                    let chain = names.join(" -> ");
                    let msg = format!(
                        "branch `{}` uses itself: {}",
                        self.script.branches[callee].name.name, chain
                    );
                    self.err(Diagnostic::error(s.name.span, msg).help(
                        "a branch cannot contain itself, directly or through other branches",
                    ));
                }
                _ => {}
            }
        }
        stack.pop();
        state[b] = 2;
    }

    fn errors_fatal_for_expansion(&self) -> bool {
        !self.errors.is_empty()
    }

    /// Resolves every statement without expanding (used when the branch
    /// structure itself is broken), so name errors are still all reported.
    fn resolve_all_statically(&mut self) {
        let lib = self.lib;
        for s in &self.script.statements {
            self.static_statement(s, None, lib);
        }
        for (i, b) in self.script.branches.iter().enumerate() {
            for s in &b.body {
                self.static_statement(s, Some(i), lib);
            }
        }
    }

    fn static_statement(&mut self, s: &Statement, branch: Option<usize>, lib: &Library) {
        let target = self.resolve_target(s);
        let _ = target;
        let _ = self.resolve_callee(s, lib);
        let env = self.default_env(branch);
        if let Some(c) = &s.condition {
            let _ = self.cond(c, Some(0), &env);
        }
        for p in &s.priority {
            if let Some(c) = &p.condition {
                let _ = self.cond(c, Some(0), &env);
            }
        }
    }

    fn default_env(&self, branch: Option<usize>) -> Vec<(String, Literal)> {
        branch
            .and_then(|b| self.script.branches.get(b))
            .map(|b| {
                b.params
                    .iter()
                    .filter_map(|a| literal_of(&a.value).map(|l| (a.name.name.clone(), l)))
                    .collect()
            })
            .unwrap_or_default()
    }

    /// Branches no statement uses are still checked, with their defaults and no target.
    fn resolve_unused_branches(&mut self) {
        let used: Vec<usize> = self
            .nodes
            .iter()
            .filter_map(|n| match n.kind {
                NodeKind::Branch(b) => Some(b),
                _ => None,
            })
            .collect();
        let lib = self.lib;
        for (i, b) in self.script.branches.iter().enumerate() {
            if used.contains(&i) || self.branch_index.get(&b.name.name) != Some(&i) {
                continue;
            }
            for s in &b.body {
                let env = self.default_env(Some(i));
                let _ = self.resolve_callee(s, lib);
                let _ = self.resolve_target(s);
                if let Some(c) = &s.condition {
                    let _ = self.cond(c, Some(0), &env);
                }
            }
        }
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
                let kind = if self.branch_index.contains_key(&t.name) {
                    Some("a branch")
                } else {
                    None
                };
                if let Some(k) = kind {
                    self.err(
                        Diagnostic::error(t.span, format!("`{}` is {k}, not a target", t.name))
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
                let mut cands = lib.primitive_names();
                cands.extend(self.script.branches.iter().map(|b| b.name.name.as_str()));
                let help = suggest::did_you_mean(name, cands);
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
            let Ok(callee) = self.resolve_callee(s, lib) else {
                continue;
            };
            // A target that failed to resolve was reported already; carry a
            // placeholder so no "needs a target" error follows from it.
            let target_failed = own.is_err();
            let own = own.unwrap_or(None);
            let target = if target_failed {
                Some(usize::MAX)
            } else {
                own.or(inherited)
            };
            let condition = s
                .condition
                .as_ref()
                .and_then(|c| self.cond(c, target, env).ok());
            let condition_ok = s.condition.is_none() || condition.is_some();
            let mut priority = Vec::new();
            let mut prio_ok = true;
            for p in &s.priority {
                let cond = match &p.condition {
                    Some(c) => match self.cond(c, target, env) {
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
            let kind = match callee {
                Callee::Motor(m) => {
                    let decl = &lib.motors[m];
                    if own.is_some() && !decl.targeted && !target_failed {
                        let tspan = s.target.as_ref().map(|t| t.span).unwrap_or(s.name.span);
                        self.err(
                            Diagnostic::error(
                                s.name.span,
                                format!("`{}` does not take a target", s.name.name),
                            )
                            .note("the target is given here", Some(tspan))
                            .help(format!("remove `targeting ...:` before `{}`", s.name.name)),
                        );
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
                        continue;
                    }
                    let Ok(args) = self.args(&s.args, &decl.params, env, &s.name.name) else {
                        continue;
                    };
                    NodeKind::Motor { motor: m, args }
                }
                Callee::Sensor(x) => {
                    let decl = &lib.sensors[x];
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
                        continue;
                    }
                    let mut out = decl.feeds.first().copied();
                    let mut rest = Vec::new();
                    for a in &s.args {
                        if a.name.name == "out" {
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
                                    }
                                    Some(k) => self.err(Diagnostic::error(
                                        t.span,
                                        format!("`{}` is {}, not a target", t.name, k.describe()),
                                    )),
                                    None => {
                                        let help =
                                            suggest::did_you_mean(&t.name, lib.target_names());
                                        self.err(
                                            Diagnostic::error(
                                                t.span,
                                                format!("unknown target `{}`", t.name),
                                            )
                                            .maybe_help(help),
                                        )
                                    }
                                },
                                v => self.err(Diagnostic::error(
                                    v.span(),
                                    "`out` names the target the sensor feeds",
                                )),
                            }
                        } else {
                            rest.push(a.clone());
                        }
                    }
                    let Ok(args) = self.args(&rest, &decl.params, env, &s.name.name) else {
                        continue;
                    };
                    let Some(out) = out else { continue };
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
                let mut benv: Vec<(String, Literal)> = def
                    .params
                    .iter()
                    .filter_map(|a| literal_of(&a.value).map(|l| (a.name.name.clone(), l)))
                    .collect();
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
                let body: Vec<&Statement> = def.body.iter().collect();
                uses.push(s.name.span);
                self.expand(&body, target, &benv, Some(id), depth + 1, uses);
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
                                lo.value, hi.value
                            ),
                        )
                        .help(format!("did you mean `[{}, {}]`?", hi.value, lo.value)),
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
        let nres = self.lib.resources.len();
        let prog_nodes = &self.nodes;
        let mut found = Vec::new();
        for r in 0..nres {
            let motors: Vec<usize> = prog_nodes
                .iter()
                .enumerate()
                .filter(|(_, n)| match n.kind {
                    NodeKind::Motor { motor, .. } => self.lib.motors[motor].resource == r,
                    _ => false,
                })
                .map(|(i, _)| i)
                .collect();
            for (ai, &a) in motors.iter().enumerate() {
                for &b in &motors[ai + 1..] {
                    if let Some(d) = self.overlap(a, b, r) {
                        found.push(d);
                    }
                }
            }
        }
        self.errors.extend(found);
    }

    /// The path of a node: its priorities (when all static) and its conditions.
    fn path_of(&self, n: usize) -> Option<(Vec<f64>, Vec<&Cond>, Vec<usize>)> {
        let mut ids = vec![n];
        let mut cur = self.nodes[n].parent;
        while let Some(c) = cur {
            ids.push(c);
            cur = self.nodes[c].parent;
        }
        ids.reverse();
        let mut prios = Vec::new();
        let mut conds = Vec::new();
        for &i in &ids {
            let node = &self.nodes[i];
            prios.push(node.static_priority()?);
            if let Some(c) = &node.condition {
                conds.push(c);
            }
        }
        Some((prios, conds, ids))
    }

    fn overlap(&self, a: usize, b: usize, resource: usize) -> Option<Diagnostic> {
        let (pa, ca, ia) = self.path_of(a)?;
        let (pb, cb, ib) = self.path_of(b)?;
        if pa.iter().chain(&pb).any(|p| *p < 0.0) {
            return None;
        }
        if compare_paths(&pa, &pb) != std::cmp::Ordering::Equal {
            return None;
        }
        let witness = find_overlap(&ca, &cb, self.lib.features.len())?;
        // Point at the later instance; if both come from the same statement,
        // at the use where their paths part.
        let split = ia.iter().zip(&ib).take_while(|(x, y)| x == y).count();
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

/// The most sample points the overlap search visits before giving up (and
/// reporting nothing).
const MAX_SAMPLES: usize = 100_000;

/// A feature assignment where all conditions of `a` and all of `b` are
/// definitely true, if there is one. Exact for conditions made of
/// comparisons and intervals: truth only changes at the bounds, so testing
/// every bound, the midpoints between them and a point beyond each end
/// covers every cell.
pub(crate) fn find_overlap(a: &[&Cond], b: &[&Cond], nfeatures: usize) -> Option<Vec<Option<f64>>> {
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
            s.push(first - 1.0);
            for w in v.windows(2) {
                s.push(w[0]);
                s.push((w[0] + w[1]) / 2.0);
            }
            s.push(*last);
            s.push(last + 1.0);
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
