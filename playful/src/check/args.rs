//! Arguments: each one names a declared parameter (once) and has its type;
//! a name as a value is a parameter of the enclosing branch. The full set
//! (defaults filled in) is interned in the program's argument sets.

use super::{list, Checker};
use crate::ast::{self, Value};
use crate::diag::Diagnostic;
use crate::library::{literal_of, Literal, ParamDecl};
use crate::suggest;

impl Checker<'_> {
    /// Resolves arguments against declared parameters; returns the interned
    /// full argument set.
    pub(super) fn args(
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
}
