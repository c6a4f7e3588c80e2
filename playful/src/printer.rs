//! The canonical printer: a [`Script`] back to text. `print(parse(s))` is a
//! fixed point and `parse(print(ast)) == ast`. The learner writes its scripts
//! through [`print_spanned`], which also sets every span of the script to
//! where the text puts it, exactly as parsing the text would.
//!
//! Layout: root statements first, one per line; then each branch after a
//! blank line, its body indented by four spaces. `while` is printed as
//! `whenever`; numbers in conditions keep at least one decimal (`2.0`);
//! parentheses appear only where precedence needs them.

use crate::ast::*;
use crate::span::Span;

/// Prints a whole script.
pub fn print(script: &Script) -> String {
    print_spanned(&mut script.clone())
}

/// Prints a whole script and sets every span in it (names, numbers,
/// values, conditions, statements) to where the text puts it: the spans
/// [`parse`](crate::parse) gives the text, so that checking the script
/// reports, and compiles to, exactly what compiling the text does.
pub fn print_spanned(script: &mut Script) -> String {
    let mut w = Writer::default();
    for s in &mut script.statements {
        w.statement(s);
        w.raw("\n");
    }
    for b in &mut script.branches {
        if !w.out.is_empty() {
            w.raw("\n");
        }
        b.name.span = w.token(&b.name.name);
        if !b.params.is_empty() {
            w.raw(" | ");
            w.args(&mut b.params, "; ");
            w.raw(" ");
        }
        w.raw(":\n");
        for s in &mut b.body {
            w.raw("    ");
            w.statement(s);
            w.raw("\n");
        }
    }
    w.out
}

/// Prints a condition with minimal parentheses.
pub fn condition(c: &Cond) -> String {
    let mut w = Writer::default();
    w.cond(&mut c.clone(), 0);
    w.out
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

/// The text printed so far and where its current line starts.
#[derive(Default)]
struct Writer {
    out: String,
    /// 1-based line of the end of `out` minus one (0 before any line break).
    breaks: usize,
    /// Byte offset of the current line's start.
    line_start: usize,
    /// The span of the last token written.
    last: Span,
}

impl Writer {
    /// Appends text that is not a token (blanks, separators, line breaks).
    fn raw(&mut self, s: &str) {
        self.out.push_str(s);
        if let Some(i) = s.rfind('\n') {
            self.breaks += s.matches('\n').count();
            self.line_start = self.out.len() - s.len() + i + 1;
        }
    }

    /// Appends one token (no line break in it) and returns its span.
    fn token(&mut self, s: &str) -> Span {
        let start = self.out.len();
        let col = self.out[self.line_start..].chars().count() + 1;
        self.out.push_str(s);
        self.last = Span {
            start,
            end: self.out.len(),
            line: self.breaks + 1,
            col,
        };
        self.last
    }

    fn statement(&mut self, s: &mut Statement) {
        let first = if let Some(t) = &mut s.target {
            let kw = self.token("targeting");
            self.raw(" ");
            t.span = self.token(&t.name);
            self.token(":");
            self.raw(" ");
            s.name.span = self.token(&s.name.name);
            kw
        } else {
            s.name.span = self.token(&s.name.name);
            s.name.span
        };
        if let Some(c) = &mut s.condition {
            self.token(",");
            self.raw(" ");
            self.token("whenever");
            self.raw(" ");
            self.cond(c, 0);
        }
        for p in &mut s.priority {
            self.token(",");
            self.raw(" ");
            self.token("priority");
            self.raw(" ");
            self.token("of");
            self.raw(" ");
            p.value.span = self.token(&plain_number(p.value.value));
            if let Some(c) = &mut p.condition {
                self.raw(" ");
                self.token("if");
                self.raw(" ");
                self.cond(c, 0);
            }
        }
        if !s.args.is_empty() {
            self.raw(" ");
            self.token("|");
            self.raw(" ");
            self.args(&mut s.args, "; ");
        }
        s.span = first.to(self.last);
    }

    /// `k=v` joined by `sep`.
    fn args(&mut self, a: &mut [Arg], sep: &str) {
        for (i, a) in a.iter_mut().enumerate() {
            if i > 0 {
                self.raw(sep);
            }
            a.name.span = self.token(&a.name.name);
            self.token("=");
            self.value(&mut a.value);
        }
    }

    fn value(&mut self, v: &mut Value) {
        match v {
            Value::Number(n) => n.span = self.token(&plain_number(n.value)),
            Value::Str(s, span) => {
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
                *span = self.token(&o);
            }
            Value::Bool(b, span) => *span = self.token(if *b { "true" } else { "false" }),
            Value::List(items, span) => {
                let open = self.token("[");
                for (i, item) in items.iter_mut().enumerate() {
                    if i > 0 {
                        self.raw(", ");
                    }
                    self.value(item);
                }
                *span = open.to(self.token("]"));
            }
            Value::Name(i) => i.span = self.token(&i.name),
        }
    }

    // Precedence: or = 1, and = 2, not = 3, atoms = 4.
    fn cond(&mut self, c: &mut Cond, min: u8) {
        let p = match c {
            Cond::Bool(..) | Cond::Cmp { .. } | Cond::In { .. } | Cond::Eval { .. } => 4,
            Cond::Not(..) => 3,
            Cond::And(..) => 2,
            Cond::Or(..) => 1,
        };
        let parens = p < min;
        if parens {
            self.token("(");
        }
        match c {
            Cond::Bool(b, span) => *span = self.token(if *b { "true" } else { "false" }),
            Cond::Cmp { feature, op, value } => {
                feature.span = self.token(&feature.name);
                self.raw(" ");
                self.token(op.as_str());
                self.raw(" ");
                value.span = self.token(&bound(value.value));
            }
            Cond::In {
                feature,
                lo,
                hi,
                span,
            } => {
                feature.span = self.token(&feature.name);
                self.raw(" ");
                self.token("in");
                self.raw(" ");
                let open = self.token("[");
                lo.span = self.token(&bound(lo.value));
                self.token(",");
                self.raw(" ");
                hi.span = self.token(&bound(hi.value));
                *span = open.to(self.token("]"));
            }
            Cond::Eval { name, args } => {
                name.span = self.token(&name.name);
                if !args.is_empty() {
                    self.token("(");
                    self.args(args, ", ");
                    self.token(")");
                }
            }
            Cond::Not(inner, span) => {
                *span = self.token("not");
                self.raw(" ");
                self.cond(inner, 3);
            }
            // Left-associative: the right operand needs parentheses at equal precedence.
            Cond::And(a, b) => {
                self.cond(a, 2);
                self.raw(" ");
                self.token("and");
                self.raw(" ");
                self.cond(b, 3);
            }
            Cond::Or(a, b) => {
                self.cond(a, 1);
                self.raw(" ");
                self.token("or");
                self.raw(" ");
                self.cond(b, 2);
            }
        }
        if parens {
            self.token(")");
        }
    }
}
