//! The canonical printer: a [`Script`] back to text. `print(parse(s))` is a
//! fixed point and `parse(print(ast)) == ast`. The learner writes its scripts
//! through it.
//!
//! Layout: root statements first, one per line; then each branch after a
//! blank line, its body indented by four spaces. `while` is printed as
//! `whenever`; numbers in conditions keep at least one decimal (`2.0`);
//! parentheses appear only where precedence needs them.

use crate::ast::*;

/// Prints a whole script.
pub fn print(script: &Script) -> String {
    let mut out = String::new();
    for s in &script.statements {
        out.push_str(&statement(s));
        out.push('\n');
    }
    for b in &script.branches {
        if !out.is_empty() {
            out.push('\n');
        }
        out.push_str(&b.name.name);
        if !b.params.is_empty() {
            out.push_str(" | ");
            out.push_str(&args(&b.params));
            out.push(' ');
        }
        out.push_str(":\n");
        for s in &b.body {
            out.push_str("    ");
            out.push_str(&statement(s));
            out.push('\n');
        }
    }
    out
}

/// Prints one statement (no line break).
pub fn statement(s: &Statement) -> String {
    let mut out = String::new();
    if let Some(t) = &s.target {
        out.push_str("targeting ");
        out.push_str(&t.name);
        out.push_str(": ");
    }
    out.push_str(&s.name.name);
    if let Some(c) = &s.condition {
        out.push_str(", whenever ");
        out.push_str(&condition(c));
    }
    for p in &s.priority {
        out.push_str(", priority of ");
        out.push_str(&plain_number(p.value.value));
        if let Some(c) = &p.condition {
            out.push_str(" if ");
            out.push_str(&condition(c));
        }
    }
    if !s.args.is_empty() {
        out.push_str(" | ");
        out.push_str(&args(&s.args));
    }
    out
}

fn args(a: &[Arg]) -> String {
    a.iter()
        .map(|a| format!("{}={}", a.name.name, value(&a.value)))
        .collect::<Vec<_>>()
        .join("; ")
}

fn value(v: &Value) -> String {
    match v {
        Value::Number(n) => plain_number(n.value),
        Value::Str(s, _) => {
            let mut o = String::from("\"");
            for c in s.chars() {
                match c {
                    '"' => o.push_str("\\\""),
                    '\\' => o.push_str("\\\\"),
                    '\n' => o.push_str("\\n"),
                    '\t' => o.push_str("\\t"),
                    c => o.push(c),
                }
            }
            o.push('"');
            o
        }
        Value::Bool(b, _) => b.to_string(),
        Value::List(items, _) => format!(
            "[{}]",
            items.iter().map(value).collect::<Vec<_>>().join(", ")
        ),
        Value::Name(i) => i.name.clone(),
    }
}

/// A number as Rust's shortest round-trip form (`2`, `0.6`, `-1`).
pub fn plain_number(v: f64) -> String {
    if v == 0.0 {
        return "0".into(); // also prints -0.0 as 0
    }
    format!("{v}")
}

/// A number with at least one decimal (`2.0`, `0.6`), as the paper writes bounds.
pub fn bound(v: f64) -> String {
    let s = plain_number(v);
    if s.contains(['.', 'e', 'E']) {
        s
    } else {
        format!("{s}.0")
    }
}

/// Prints a condition with minimal parentheses.
pub fn condition(c: &Cond) -> String {
    cond_prec(c, 0)
}

// Precedence: or = 1, and = 2, not = 3, atoms = 4.
fn cond_prec(c: &Cond, min: u8) -> String {
    let (p, s) = match c {
        Cond::Bool(b, _) => (4, b.to_string()),
        Cond::Cmp { feature, op, value } => (
            4,
            format!("{} {} {}", feature.name, op.as_str(), bound(value.value)),
        ),
        Cond::In {
            feature, lo, hi, ..
        } => (
            4,
            format!(
                "{} in [{}, {}]",
                feature.name,
                bound(lo.value),
                bound(hi.value)
            ),
        ),
        Cond::Eval { name, args } => {
            if args.is_empty() {
                (4, name.name.clone())
            } else {
                let a = args
                    .iter()
                    .map(|a| format!("{}={}", a.name.name, value(&a.value)))
                    .collect::<Vec<_>>()
                    .join(", ");
                (4, format!("{}({a})", name.name))
            }
        }
        Cond::Not(inner, _) => (3, format!("not {}", cond_prec(inner, 3))),
        // Left-associative: the right operand needs parentheses at equal precedence.
        Cond::And(a, b) => (2, format!("{} and {}", cond_prec(a, 2), cond_prec(b, 3))),
        Cond::Or(a, b) => (1, format!("{} or {}", cond_prec(a, 1), cond_prec(b, 2))),
    };
    if p < min {
        format!("({s})")
    } else {
        s
    }
}
