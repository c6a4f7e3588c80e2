//! The BehaviorTree.CPP v4 export: a checked [`Program`] as a
//! `<root BTCPP_format="4">` XML document that keeps Playful's semantics
//! exactly inside BT.CPP, with a `<TreeNodesModel>` declaring every custom
//! node and its ports (so Groot2 opens it). The mapping, in short (the full
//! page is `docs/btcpp.md`):
//!
//! * the main tree is a `ReactiveSequence` over an optional arbitration
//!   prelude and a `Parallel` with one child per library resource (named
//!   `resource:NAME`) and one per sensor statement; every child keeps
//!   returning RUNNING, so each tick re-evaluates every statement;
//! * a resource is a `ReactiveFallback` over its candidate statements in
//!   winner order, each a `ReactiveSequence` of its path's conditions and the
//!   primitive's action node, closed by a "free" leaf that keeps running;
//! * when the priorities are conditional, or ties make no fixed order, the
//!   prelude computes priorities (`pf_pN`), activations (`pf_aN`) and the
//!   interpreter's fold (`pf_wR`, the winning node) on the blackboard, and
//!   the resource's fallback selects on `pf_wR`;
//! * a feature is a blackboard entry of its name (a `double`; NaN when
//!   unknown); comparisons are `ScriptCondition`s written so that NaN makes
//!   them false: `d > 2.7` is `!(d <= 2.7)` (BT.CPP's `a <= b` is `!(a > b)`,
//!   true on NaN), `not d > 2.7` is `!(d > 2.7)`;
//! * an evaluation is a custom `Condition` node of its name with ports
//!   `target` (for targeted ones) and its parameters; `not` over it is an
//!   `Inverter`.

use std::fmt::Write as _;

use crate::ast::CmpOp;
use crate::ir::linear_order;
use crate::ir::{Cond, Definitely, NodeId, NodeKind, Program};
use crate::library::{Library, Literal, ParamDecl};

/// Escapes text for an XML attribute or element.
fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            c => o.push(c),
        }
    }
    o
}

/// A number as a BT.CPP script literal: shortest round-trip decimal, always
/// with a `.` (so it lexes as a real, never as a 64-bit integer).
fn num(v: f64) -> String {
    let v = if v == 0.0 { 0.0 } else { v };
    let s = format!("{v}");
    if s.contains('.') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

/// A port value.
fn literal(l: &Literal) -> String {
    match l {
        Literal::Number(v) => format!("{v}"),
        Literal::Bool(b) => b.to_string(),
        Literal::Str(s) => s.clone(),
        Literal::List(v) => v
            .iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(";"),
    }
}

/// IEEE `f OP v` (false on NaN) in BT.CPP's script: the complement
/// negated, since BT.CPP evaluates `a OP b` as "not the complement".
fn ieee(f: &str, op: CmpOp, v: f64) -> String {
    let compl = match op {
        CmpOp::Gt => "<=",
        CmpOp::Ge => "<",
        CmpOp::Lt => ">=",
        CmpOp::Le => ">",
    };
    format!("!({f} {compl} {})", num(v))
}

fn has_eval(c: &Cond) -> bool {
    let mut any = false;
    c.for_each_eval(&mut |_, _, _| any = true);
    any
}

struct Ex<'a> {
    prog: &'a Program,
    out: String,
    depth: usize,
}

/// [`Definitely`] on BehaviorTree.CPP script text (IEEE comparisons).
struct ScriptText<'e, 'a>(&'e Ex<'a>);

impl Definitely for ScriptText<'_, '_> {
    type Out = String;

    fn constant(&mut self, b: bool) -> String {
        b.to_string()
    }

    fn compare(&mut self, feature: usize, op: CmpOp, value: f64) -> String {
        ieee(&self.0.feature(feature), op, value)
    }

    fn interval(&mut self, feature: usize, lo: f64, hi: f64, inside: bool) -> String {
        let f = self.0.feature(feature);
        if inside {
            format!(
                "({} && {})",
                ieee(&f, CmpOp::Ge, lo),
                ieee(&f, CmpOp::Le, hi)
            )
        } else {
            format!(
                "({} || {})",
                ieee(&f, CmpOp::Lt, lo),
                ieee(&f, CmpOp::Gt, hi)
            )
        }
    }

    fn evaluation(&mut self, _: usize, _: Option<usize>, _: usize, _: bool) -> String {
        "false".into()
    }

    fn both(&mut self, a: String, b: impl FnOnce(&mut Self) -> String) -> String {
        format!("({a} && {})", b(self))
    }

    fn either(&mut self, a: String, b: impl FnOnce(&mut Self) -> String) -> String {
        format!("({a} || {})", b(self))
    }
}

impl Ex<'_> {
    fn line(&mut self, s: &str) {
        for _ in 0..self.depth {
            self.out.push_str("  ");
        }
        self.out.push_str(s);
        self.out.push('\n');
    }

    fn open(&mut self, s: &str) {
        self.line(s);
        self.depth += 1;
    }

    fn close(&mut self, s: &str) {
        self.depth = self.depth.saturating_sub(1);
        self.line(s);
    }

    fn feature(&self, f: usize) -> String {
        self.prog
            .library
            .features
            .get(f)
            .map(|x| x.name.clone())
            .unwrap_or_default()
    }

    /// The script for "definitely holds" (`positive`) or "definitely fails"
    /// of an evaluation-free condition ([`Cond::definitely`]).
    fn script(&self, c: &Cond, positive: bool) -> String {
        c.definitely(positive, &mut ScriptText(self))
    }

    fn eval_node(&mut self, eval: usize, target: Option<usize>, args: usize) {
        let lib = &self.prog.library;
        let Some(e) = lib.evaluations.get(eval) else {
            return;
        };
        let mut attrs = String::new();
        if let Some(t) = target.and_then(|t| lib.targets.get(t)) {
            let _ = write!(attrs, " target=\"{}\"", esc(&t.name));
        }
        let set = self.prog.arg_sets.get(args).cloned().unwrap_or_default();
        for (k, v) in &set {
            let _ = write!(attrs, " {}=\"{}\"", esc(k), esc(&literal(v)));
        }
        let id = esc(&e.name);
        self.line(&format!("<{id}{attrs}/>"));
    }

    /// A subtree that succeeds when `c` definitely holds (`positive`) or
    /// definitely fails, and fails otherwise.
    fn cond(&mut self, c: &Cond, positive: bool) {
        if !has_eval(c) {
            let code = esc(&self.script(c, positive));
            self.line(&format!("<ScriptCondition code=\"{code}\"/>"));
            return;
        }
        match c {
            Cond::Eval {
                eval, target, args, ..
            } => {
                if positive {
                    self.eval_node(*eval, *target, *args);
                } else {
                    self.open("<Inverter>");
                    self.eval_node(*eval, *target, *args);
                    self.close("</Inverter>");
                }
            }
            Cond::Not(x) => self.cond(x, !positive),
            Cond::And(a, b) | Cond::Or(a, b) => {
                let and = matches!(c, Cond::And(..)) == positive;
                let tag = if and {
                    "ReactiveSequence"
                } else {
                    "ReactiveFallback"
                };
                self.open(&format!("<{tag}>"));
                self.cond(a, positive);
                self.cond(b, positive);
                self.close(&format!("</{tag}>"));
            }
            _ => {}
        }
    }

    /// A static priority of a node, when its chain is one constant.
    fn static_prio(&self, n: NodeId) -> Option<f64> {
        let node = self.prog.nodes.get(n)?;
        let mut chain = Vec::new();
        for c in &node.priority {
            match &c.condition {
                None | Some(Cond::Const(true)) => {
                    chain.push((c.value, true));
                    break;
                }
                Some(Cond::Const(false)) => {}
                Some(_) => chain.push((c.value, false)),
            }
        }
        match chain.as_slice() {
            [] => Some(f64::NEG_INFINITY),
            [(v, true)] => Some(*v),
            _ => None,
        }
    }

    /// The guard of node `n`: every condition on its path, and `pf_pK >= 0`
    /// for dynamic priorities. `None`: never active (a constant negative
    /// priority on the path).
    fn guard(&mut self, n: NodeId) -> Option<()> {
        for k in self.prog.path(n) {
            match self.static_prio(k) {
                Some(v) if v < 0.0 => return None,
                _ => {}
            }
        }
        for k in self.prog.path(n) {
            let node = &self.prog.nodes[k];
            if let Some(c) = node.condition.clone() {
                if !matches!(c, Cond::Const(true)) {
                    self.cond(&c, true);
                }
            }
            if self.static_prio(k).is_none() {
                self.line(&format!("<ScriptCondition code=\"pf_p{k} &gt;= 0.0\"/>"));
            }
        }
        Some(())
    }

    fn never_active(&self, n: NodeId) -> bool {
        self.prog.path(n).iter().any(|&k| {
            matches!(self.static_prio(k), Some(v) if v < 0.0)
                || matches!(self.prog.nodes[k].condition, Some(Cond::Const(false)))
        })
    }

    fn always_active(&self, n: NodeId) -> bool {
        self.prog.path(n).iter().all(|&k| {
            matches!(self.static_prio(k), Some(v) if v >= 0.0)
                && matches!(self.prog.nodes[k].condition, None | Some(Cond::Const(true)))
        })
    }

    fn label(&self, n: NodeId) -> String {
        let node = &self.prog.nodes[n];
        let lib = &self.prog.library;
        let name = match node.kind {
            NodeKind::Branch(b) => self.prog.branches.get(b).map(|x| x.name.clone()),
            NodeKind::Motor { motor, .. } => lib.motors.get(motor).map(|m| m.name.clone()),
            NodeKind::Sensor { sensor, .. } => lib.sensors.get(sensor).map(|s| s.name.clone()),
        }
        .unwrap_or_default();
        let target = node
            .target
            .and_then(|t| lib.targets.get(t))
            .map(|t| format!("targeting {}: ", t.name))
            .unwrap_or_default();
        format!("{target}{name} (line {})", node.span.line)
    }

    /// The action node of motor or sensor node `n`.
    fn action(&mut self, n: NodeId) {
        let node = &self.prog.nodes[n];
        let lib = &self.prog.library;
        let mut attrs = String::new();
        let (id, args) = match node.kind {
            NodeKind::Motor { motor, args } => {
                let Some(m) = lib.motors.get(motor) else {
                    return;
                };
                if m.targeted {
                    if let Some(t) = node.target.and_then(|t| lib.targets.get(t)) {
                        let _ = write!(attrs, " target=\"{}\"", esc(&t.name));
                    }
                }
                (m.name.clone(), args)
            }
            NodeKind::Sensor { sensor, out, args } => {
                let Some(s) = lib.sensors.get(sensor) else {
                    return;
                };
                if let Some(t) = lib.targets.get(out) {
                    let _ = write!(attrs, " out=\"{}\"", esc(&t.name));
                }
                (s.name.clone(), args)
            }
            NodeKind::Branch(_) => return,
        };
        for (k, v) in self.prog.arg_sets.get(args).cloned().unwrap_or_default() {
            if k == "out" && matches!(node.kind, NodeKind::Sensor { .. }) {
                continue;
            }
            let _ = write!(attrs, " {}=\"{}\"", esc(&k), esc(&literal(&v)));
        }
        let label = esc(&self.label(n));
        self.line(&format!("<{} name=\"{label}\"{attrs}/>", esc(&id)));
    }

    fn free(&mut self) {
        self.open("<KeepRunningUntilFailure name=\"free\">");
        self.line("<AlwaysSuccess/>");
        self.close("</KeepRunningUntilFailure>");
    }

    /// A candidate: its guard and its action, reactive.
    fn candidate(&mut self, n: NodeId, guard: impl FnOnce(&mut Self)) {
        let label = esc(&self.label(n));
        self.open(&format!("<ReactiveSequence name=\"{label}\">"));
        guard(self);
        self.action(n);
        self.close("</ReactiveSequence>");
    }

    /// The static priority paths of `cands`, when all are constant.
    fn static_paths(&self, cands: &[NodeId]) -> Option<Vec<Vec<f64>>> {
        cands
            .iter()
            .map(|&c| {
                self.prog
                    .path(c)
                    .iter()
                    .map(|&k| self.static_prio(k))
                    .collect()
            })
            .collect()
    }

    /// The prelude's priority subtree of node `k`: sets `pf_pK`.
    fn priority(&mut self, k: NodeId) {
        let chain = self.prog.nodes[k].priority.clone();
        self.open(&format!(
            "<ReactiveFallback name=\"priority of {}\">",
            esc(&self.label(k))
        ));
        let mut closed = false;
        for clause in &chain {
            let set = format!("<Script code=\"pf_p{k} := {}\"/>", esc(&num(clause.value)));
            match &clause.condition {
                None | Some(Cond::Const(true)) => {
                    self.line(&set);
                    closed = true;
                    break;
                }
                Some(Cond::Const(false)) => {}
                Some(c) => {
                    self.open("<ReactiveSequence>");
                    self.cond(c, true);
                    self.line(&set);
                    self.close("</ReactiveSequence>");
                }
            }
        }
        if !closed {
            self.line(&format!("<Script code=\"pf_p{k} := -1.0\"/>"));
        }
        self.close("</ReactiveFallback>");
    }

    /// The prelude's activation subtree of node `n`: sets `pf_aN` to 1 or 0.
    fn activation(&mut self, n: NodeId) {
        self.open(&format!(
            "<ReactiveFallback name=\"active: {}\">",
            esc(&self.label(n))
        ));
        self.open("<ReactiveSequence>");
        let _ = self.guard(n);
        self.line(&format!("<Script code=\"pf_a{n} := 1.0\"/>"));
        self.close("</ReactiveSequence>");
        self.line(&format!("<Script code=\"pf_a{n} := 0.0\"/>"));
        self.close("</ReactiveFallback>");
    }

    /// A path element: a constant or a prelude priority.
    fn path_elems(&self, n: NodeId) -> Vec<Result<f64, String>> {
        self.prog
            .path(n)
            .iter()
            .map(|&k| match self.static_prio(k) {
                Some(v) => Ok(v),
                None => Err(format!("pf_p{k}")),
            })
            .collect()
    }

    /// Script: path of `a` strictly beats path of `b` (root first, first
    /// difference decides, equal up to the shorter: no).
    fn beats(&self, a: NodeId, b: NodeId) -> String {
        let (pa, pb) = (self.path_elems(a), self.path_elems(b));
        fn go(pa: &[Result<f64, String>], pb: &[Result<f64, String>]) -> String {
            let (Some(x), Some(y)) = (pa.first(), pb.first()) else {
                return "false".into();
            };
            let rest = || go(&pa[1..], &pb[1..]);
            match (x, y) {
                (Ok(x), Ok(y)) if x > y => "true".into(),
                (Ok(x), Ok(y)) if x < y => "false".into(),
                (Ok(_), Ok(_)) => rest(),
                _ => {
                    let s = |e: &Result<f64, String>| match e {
                        Ok(v) => num(*v),
                        Err(s) => s.clone(),
                    };
                    let (x, y) = (s(x), s(y));
                    format!("({x} > {y} || (!({x} < {y}) && {}))", rest())
                }
            }
        }
        go(&pa, &pb)
    }
}

/// The models of the custom nodes: every motor (Action, with its resource
/// as metadata), sensor (Action) and evaluation (Condition) of the library.
fn models(lib: &Library, out: &mut Ex<'_>) {
    let ports = |out: &mut Ex<'_>, params: &[ParamDecl]| {
        for p in params {
            out.line(&format!(
                "<input_port name=\"{}\" default=\"{}\"/>",
                esc(&p.name),
                esc(&literal(&p.default))
            ));
        }
    };
    out.open("<TreeNodesModel>");
    for m in &lib.motors {
        out.open(&format!("<Action ID=\"{}\">", esc(&m.name)));
        if m.targeted {
            out.line("<input_port name=\"target\" type=\"std::string\">the target</input_port>");
        }
        ports(out, &m.params);
        let res = lib
            .resources
            .get(m.resource)
            .map(|r| r.name.as_str())
            .unwrap_or("");
        out.open("<MetadataFields>");
        out.line(&format!("<Metadata resource=\"{}\"/>", esc(res)));
        out.close("</MetadataFields>");
        out.close("</Action>");
    }
    for s in &lib.sensors {
        out.open(&format!("<Action ID=\"{}\">", esc(&s.name)));
        out.line("<input_port name=\"out\" type=\"std::string\">the target it feeds</input_port>");
        ports(out, &s.params);
        out.open("<MetadataFields>");
        out.line("<Metadata sensor=\"true\"/>");
        out.close("</MetadataFields>");
        out.close("</Action>");
    }
    for e in &lib.evaluations {
        out.open(&format!("<Condition ID=\"{}\">", esc(&e.name)));
        if e.targeted {
            out.line("<input_port name=\"target\" type=\"std::string\">the target</input_port>");
        }
        ports(out, &e.params);
        out.close("</Condition>");
    }
    out.close("</TreeNodesModel>");
}

/// The program as a BehaviorTree.CPP v4 XML document; `tree_id` names the
/// main tree.
pub fn export(program: &Program, tree_id: &str) -> String {
    let lib = &program.library;
    let mut x = Ex {
        prog: program,
        out: String::new(),
        depth: 0,
    };
    x.line("<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    x.line("<!-- Generated by `codegen btcpp` from a Playful script; see docs/btcpp.md. -->");
    let features: Vec<String> = program
        .used_features()
        .iter()
        .map(|&f| x.feature(f))
        .collect();
    x.line(&format!(
        "<!-- blackboard inputs: {} (double each, NaN when unknown) -->",
        if features.is_empty() {
            "none".to_string()
        } else {
            features.join(" ")
        }
    ));
    x.open(&format!(
        "<root BTCPP_format=\"4\" main_tree_to_execute=\"{}\">",
        esc(tree_id)
    ));
    x.open(&format!("<BehaviorTree ID=\"{}\">", esc(tree_id)));
    x.open("<ReactiveSequence name=\"tick\">");

    // Which resources need the run-time fold.
    let mut plans: Vec<(Vec<NodeId>, Option<Vec<usize>>)> = Vec::new();
    for r in 0..lib.resources.len() {
        let cands: Vec<NodeId> = program
            .motor_nodes_on(r)
            .into_iter()
            .filter(|&c| !x.never_active(c))
            .collect();
        let order = if cands.len() <= 1 {
            Some((0..cands.len()).collect())
        } else {
            x.static_paths(&cands)
                .and_then(|paths| linear_order(&cands, &paths))
        };
        plans.push((cands, order));
    }
    let dynamic_prio: Vec<NodeId> = (0..program.nodes.len())
        .filter(|&k| x.static_prio(k).is_none())
        .collect();
    let needs_prelude = !dynamic_prio.is_empty() || plans.iter().any(|(_, o)| o.is_none());
    if needs_prelude {
        x.open("<ReactiveSequence name=\"arbitration\">");
        for &k in &dynamic_prio {
            x.priority(k);
        }
        for (r, (cands, order)) in plans.iter().enumerate() {
            if order.is_some() {
                continue;
            }
            for &c in cands {
                x.activation(c);
            }
            let mut code = format!("pf_w{r} := -1.0");
            for (i, &c) in cands.iter().enumerate() {
                let mut take = String::from(&format!("pf_w{r} == -1.0") as &str);
                for &b in &cands[..i] {
                    let beats = x.beats(c, b);
                    if beats != "false" {
                        let _ = write!(take, " || (pf_w{r} == {}.0 && {beats})", b);
                    }
                }
                let _ = write!(
                    code,
                    "; pf_w{r} := (pf_a{c} == 1.0 && ({take})) ? {c}.0 : pf_w{r}"
                );
            }
            x.line(&format!(
                "<Script name=\"winner of {}\" code=\"{}\"/>",
                esc(&lib.resources[r].name),
                esc(&code)
            ));
        }
        x.close("</ReactiveSequence>");
    }

    x.open("<Parallel name=\"every resource\" success_count=\"-1\" failure_count=\"1\">");
    for (r, (cands, order)) in plans.iter().enumerate() {
        x.open(&format!(
            "<ReactiveFallback name=\"resource:{}\">",
            esc(&lib.resources[r].name)
        ));
        match order {
            Some(order) => {
                for &k in order {
                    let c = cands[k];
                    if x.always_active(c) {
                        x.action(c);
                        break;
                    }
                    x.candidate(c, |x| {
                        let _ = x.guard(c);
                    });
                }
            }
            None => {
                for &c in cands {
                    x.candidate(c, |x| {
                        x.line(&format!("<ScriptCondition code=\"pf_w{r} == {c}.0\"/>"));
                    });
                }
            }
        }
        x.free();
        x.close("</ReactiveFallback>");
    }
    let mut has_sensor = false;
    for (n, node) in program.nodes.iter().enumerate() {
        if !matches!(node.kind, NodeKind::Sensor { .. }) || x.never_active(n) {
            continue;
        }
        has_sensor = true;
        x.open(&format!(
            "<ReactiveFallback name=\"sensor:{}\">",
            esc(&x.label(n))
        ));
        x.candidate(n, |x| {
            let _ = x.guard(n);
        });
        x.free();
        x.close("</ReactiveFallback>");
    }
    if lib.resources.is_empty() && !has_sensor {
        // A `Parallel` needs a child: one that keeps running, commanding nothing.
        x.free();
    }
    x.close("</Parallel>");
    x.close("</ReactiveSequence>");
    x.close("</BehaviorTree>");
    models(lib, &mut x);
    x.close("</root>");
    x.out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn listing2_exports_reactive_nodes_with_exact_bounds() {
        let text = include_str!("../../examples/scripts/listing2.pf");
        let p = crate::compile_str("l2.pf", text, &Library::pepper()).expect("checks");
        let xml = export(&p, "listing2");
        assert!(xml.contains("<root BTCPP_format=\"4\""), "{xml}");
        assert!(xml.contains("code=\"!(d &lt;= 2.7)\""), "{xml}");
        assert!(
            xml.contains("code=\"(!(d &lt; 2.1) &amp;&amp; !(d &gt; 2.5))\""),
            "{xml}"
        );
        assert!(!xml.contains("Precondition"));
        assert!(!xml.contains("WithMemory"));
        assert!(xml.contains("<Action ID=\"go_toward\">"));
        assert!(!xml.contains("pf_w"), "static priorities need no fold");
    }

    #[test]
    fn conditional_priorities_use_the_blackboard_fold() {
        let text = "waving, whenever d > 1.0, priority of 2 if d > 3.0, priority of 1\narm_freeze, whenever d < 5.0, priority of 1.5\n";
        let p = crate::compile_str("t.pf", text, &Library::pepper()).expect("checks");
        let xml = export(&p, "t");
        assert!(xml.contains("pf_p0 := 2.0"), "{xml}");
        assert!(xml.contains("pf_w3 == 0.0"), "{xml}");
    }
}
