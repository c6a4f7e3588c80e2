//! Conditions: `whenever` and `priority of ... if` resolved to
//! [`Cond`]s: features compared, intervals not empty, evaluations known, of
//! the right kind, with a target in scope when they take one.

use super::Checker;
use crate::ast;
use crate::diag::Diagnostic;
use crate::ir::Cond;
use crate::library::{Literal, NameKind};
use crate::printer::bound;
use crate::suggest;

impl Checker<'_> {
    /// Resolves a condition. `target` is the target in scope (`Some(0)` is
    /// passed when checking statically, so missing-target errors are left to
    /// the expansion).
    pub(super) fn cond(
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
                    span: feature.span,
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
                    span: feature.span,
                })
            }
            ast::Cond::Eval { name, args } => self.evaluation(name, args, target, env),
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

    /// A named evaluation: known, of the right kind, with a target in scope
    /// when it takes one, and its arguments.
    fn evaluation(
        &mut self,
        name: &ast::Ident,
        args: &[ast::Arg],
        target: Option<usize>,
        env: &[(String, Literal)],
    ) -> Result<Cond, ()> {
        match self.lib.lookup(&name.name) {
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
                    span: name.span,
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
        }
    }
}
