//! Expansion: every statement resolved into a node, every branch use
//! followed by its body (depth-first, in declaration order), with the
//! target and the parameters in scope; the limits on size and depth; and
//! the bodies the expansion never reaches, checked all the same.

use super::resolve::Callee;
use super::{list, Checker, MAX_BRANCH_DEPTH, MAX_NODES, PLACEHOLDER_TARGET};
use crate::ast::{Statement, Value};
use crate::diag::Diagnostic;
use crate::ir::{Node, NodeKind, PriorityClause};
use crate::library::{literal_of, Literal, NameKind, ParamDecl};
use crate::span::Span;
use crate::suggest;

impl Checker<'_> {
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
    pub(super) fn check_unexpanded_branches(&mut self) {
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

    /// Expands the script's root statements.
    pub(super) fn expand_root(&mut self) {
        let root: Vec<&Statement> = self.script.statements.iter().collect();
        self.expand(&root, None, &[], None, 0, &mut Vec::new());
    }

    /// Expands `stmts` (the body of a branch, or the root) into nodes:
    /// `inherited` is the target in scope, `env` the parameters, `uses` the
    /// branch uses leading here.
    fn expand(
        &mut self,
        stmts: &[&Statement],
        inherited: Option<usize>,
        env: &[(String, Literal)],
        parent: Option<usize>,
        depth: usize,
        uses: &mut Vec<Span>,
    ) {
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
            self.statement(s, inherited, env, parent, depth, uses);
        }
    }

    /// One statement: its node, when every part of it checks, and for a
    /// branch use the branch's body below it. Its target, name, conditions
    /// and arguments are all checked, whichever of them is wrong.
    fn statement(
        &mut self,
        s: &Statement,
        inherited: Option<usize>,
        env: &[(String, Literal)],
        parent: Option<usize>,
        depth: usize,
        uses: &mut Vec<Span>,
    ) {
        let lib = self.lib;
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
        let missing_target =
            target.is_none() && matches!(callee, Ok(Callee::Motor(m)) if lib.motors[m].targeted);
        let cond_target = if missing_target {
            Some(PLACEHOLDER_TARGET)
        } else {
            target
        };
        // The conditions are checked even when the name is wrong: their
        // errors are independent of it.
        let condition = s.condition.as_ref().map(|c| self.cond(c, cond_target, env));
        let priority = self.priority_chain(s, cond_target, env);
        let Ok(callee) = callee else {
            return;
        };
        let kind = match callee {
            Callee::Motor(m) => self.motor(s, m, own, target, env, uses),
            Callee::Sensor(x) => self.sensor(s, x, env),
            Callee::Branch(b) => Some(NodeKind::Branch(b)),
        };
        let (Some(kind), Ok(condition), Ok(priority)) = (kind, condition.transpose(), priority)
        else {
            return;
        };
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
            self.branch_use(s, b, id, target, env, depth, uses);
        }
    }

    /// The statement's priority chain (`[1]` when it has none), every
    /// clause's condition checked.
    fn priority_chain(
        &mut self,
        s: &Statement,
        target: Option<usize>,
        env: &[(String, Literal)],
    ) -> Result<Vec<PriorityClause>, ()> {
        let mut priority = Vec::new();
        let mut ok = true;
        for p in &s.priority {
            let condition = match &p.condition {
                Some(c) => self.cond(c, target, env).map_err(|()| ok = false).ok(),
                None => None,
            };
            priority.push(PriorityClause {
                value: p.value.value,
                condition,
            });
        }
        if priority.is_empty() {
            priority.push(PriorityClause {
                value: 1.0,
                condition: None,
            });
        }
        if ok {
            Ok(priority)
        } else {
            Err(())
        }
    }

    /// A motor statement: a target exactly when the primitive is targeted,
    /// and its arguments.
    fn motor(
        &mut self,
        s: &Statement,
        m: usize,
        own: Option<usize>,
        target: Option<usize>,
        env: &[(String, Literal)],
        uses: &[Span],
    ) -> Option<NodeKind> {
        let lib = self.lib;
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
            let mut d = Diagnostic::error(s.name.span, format!("`{}` needs a target", s.name.name))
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
        match (ok, args) {
            (true, Ok(args)) => Some(NodeKind::Motor { motor: m, args }),
            _ => None,
        }
    }

    /// A sensor statement: no `targeting`, the target it feeds (`out`, by
    /// default its first), and its other arguments.
    fn sensor(&mut self, s: &Statement, x: usize, env: &[(String, Literal)]) -> Option<NodeKind> {
        let lib = self.lib;
        let decl = &lib.sensors[x];
        let mut ok = true;
        if let Some(t) = &s.target {
            self.err(
                Diagnostic::error(
                    t.span,
                    format!("sensor `{}` feeds a target; it is not targeted", decl.name),
                )
                .help(format!("write `{} | out=TARGET`", s.name.name)),
            );
            ok = false;
        }
        let mut out = decl.feeds.first().copied();
        let mut rest = Vec::new();
        let mut out_given = false;
        for a in &s.args {
            if a.name.name != "out" {
                rest.push(a.clone());
                continue;
            }
            if out_given {
                self.err(Diagnostic::error(
                    a.name.span,
                    "argument `out` is given twice",
                ));
                ok = false;
                continue;
            }
            out_given = true;
            match self.sensor_out(x, &a.value) {
                Some(t) => out = Some(t),
                None => ok = false,
            }
        }
        let args = self.args(&rest, &decl.params, env, &s.name.name);
        match (ok, args, out) {
            (true, Ok(args), Some(out)) => Some(NodeKind::Sensor {
                sensor: x,
                out,
                args,
            }),
            _ => None,
        }
    }

    /// The target a sensor's `out=` names, if it is one the sensor feeds.
    fn sensor_out(&mut self, x: usize, value: &Value) -> Option<usize> {
        let lib = self.lib;
        let decl = &lib.sensors[x];
        let Value::Name(t) = value else {
            self.err(Diagnostic::error(
                value.span(),
                "`out` names the target the sensor feeds",
            ));
            return None;
        };
        match lib.lookup(&t.name) {
            Some(NameKind::Target(ti)) if decl.feeds.contains(&ti) => return Some(ti),
            Some(NameKind::Target(_)) => {
                let fed: Vec<&str> = decl
                    .feeds
                    .iter()
                    .map(|&f| lib.targets[f].name.as_str())
                    .collect();
                self.err(
                    Diagnostic::error(
                        t.span,
                        format!("sensor `{}` does not feed target `{}`", decl.name, t.name),
                    )
                    .help(format!("it feeds {}", list(&fed))),
                );
            }
            Some(k) => {
                self.err(Diagnostic::error(
                    t.span,
                    format!("`{}` is {}, not a target", t.name, k.describe()),
                ));
            }
            None => {
                let help = suggest::did_you_mean(&t.name, lib.target_names());
                self.err(
                    Diagnostic::error(t.span, format!("unknown target `{}`", t.name))
                        .maybe_help(help),
                );
            }
        }
        None
    }

    /// The body of branch `b` below its use, node `id`: the parameters are
    /// the defaults overridden by the use's arguments; a cycle (reported by
    /// `check_cycles`) or too deep a nesting is not expanded.
    #[allow(clippy::too_many_arguments)]
    fn branch_use(
        &mut self,
        s: &Statement,
        b: usize,
        id: usize,
        target: Option<usize>,
        env: &[(String, Literal)],
        depth: usize,
        uses: &mut Vec<Span>,
    ) {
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
            return;
        }
        if depth + 1 >= MAX_BRANCH_DEPTH {
            if !self.too_deep {
                self.too_deep = true;
                self.err(
                    Diagnostic::error(
                        s.name.span,
                        format!("branches are nested more than {MAX_BRANCH_DEPTH} deep here"),
                    )
                    .help("flatten some branches"),
                );
            }
            return;
        }
        let script = self.script;
        let body: Vec<&Statement> = script.branches[b].body.iter().collect();
        uses.push(s.name.span);
        self.expanding.push(b);
        self.expand(&body, target, &benv, Some(id), depth + 1, uses);
        self.expanding.pop();
        uses.pop();
        let end = self.nodes.len();
        self.nodes[id].end = end;
    }
}
