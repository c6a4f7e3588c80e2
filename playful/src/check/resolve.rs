//! Name resolution: branch definitions (duplicates, library names,
//! parameters), branch cycles, and what a statement's name, its target and a
//! condition's feature refer to, each unknown name with "did you mean".

use super::{list, Checker};
use crate::ast::{self, Statement};
use crate::diag::Diagnostic;
use crate::library::{literal_of, Library, NameKind};
use crate::suggest;

/// What a statement's name resolves to.
pub(super) enum Callee {
    Motor(usize),
    Sensor(usize),
    Branch(usize),
}

impl Checker<'_> {
    pub(super) fn collect_branches(&mut self) {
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
    pub(super) fn check_cycles(&mut self) {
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

    pub(super) fn resolve_target(&mut self, s: &Statement) -> Result<Option<usize>, ()> {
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

    pub(super) fn resolve_callee(&mut self, s: &Statement, lib: &Library) -> Result<Callee, ()> {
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

    pub(super) fn feature(&mut self, f: &ast::Ident) -> Result<usize, ()> {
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
}
