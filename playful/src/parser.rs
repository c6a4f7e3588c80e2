//! The parser: tokens to a [`Script`]. Recursive descent over the grammar in
//! `docs/grammar.md`; on a syntax error it records a diagnostic, skips to the
//! end of the line and goes on, so every syntax error is reported at once.

use crate::ast::*;
use crate::diag::Diagnostic;
use crate::lexer::{lex, Keyword, Token, TokenKind};
use crate::span::Span;

/// Parses a whole script.
pub fn parse(src: &str) -> Result<Script, Vec<Diagnostic>> {
    let tokens = lex(src)?;
    let mut p = Parser::new(tokens);
    let script = p.script();
    if p.errors.is_empty() {
        Ok(script)
    } else {
        Err(p.errors)
    }
}

/// Parses one condition (e.g. `d in [0.6, 2.0] and not seen`).
pub fn parse_condition(src: &str) -> Result<Cond, Vec<Diagnostic>> {
    let tokens = lex(src)?;
    let mut p = Parser::new(tokens);
    let c = p.condition();
    if let Ok(c) = c {
        p.eat(&TokenKind::Newline);
        if p.at(&TokenKind::Eof) && p.errors.is_empty() {
            return Ok(c);
        }
        let t = p.peek().clone();
        p.errors.push(Diagnostic::error(
            t.span,
            format!("expected end of condition, found {}", t.kind.describe()),
        ));
    }
    Err(p.errors)
}

/// The deepest a condition or a list may nest. A condition has at most this
/// many levels as written: an atom is one level, and each `not`, each
/// `and` / `or` operator and each pair of parentheses adds one level above
/// what it encloses (so a chain `a and b and c` is three levels: the chain
/// is a left-nested tree). A list value has at most this many nested
/// brackets. Deeper input gets an error instead of overflowing the stack of
/// the recursive-descent parser, the checker or the printer.
pub const MAX_NESTING: usize = 100;

/// A recursive-descent parser over a token vector; also used by the library
/// declaration reader.
pub(crate) struct Parser {
    tokens: Vec<Token>,
    pos: usize,
    /// Errors found so far.
    pub(crate) errors: Vec<Diagnostic>,
    /// Open parentheses and `not`s around the condition being parsed.
    nesting: usize,
    /// Open brackets around the value being parsed.
    list_depth: usize,
}

/// Marker for "an error was recorded; recover".
pub(crate) struct Failed;

pub(crate) type PResult<T> = Result<T, Failed>;

impl Parser {
    pub(crate) fn new(tokens: Vec<Token>) -> Parser {
        Parser {
            tokens,
            pos: 0,
            errors: Vec::new(),
            nesting: 0,
            list_depth: 0,
        }
    }

    /// Records the "nested too deeply" error at `span`.
    fn too_deep<T>(&mut self, span: Span) -> PResult<T> {
        self.errors.push(
            Diagnostic::error(
                span,
                format!("nested too deeply: more than {MAX_NESTING} levels"),
            )
            .help("split the condition or the value into simpler parts"),
        );
        Err(Failed)
    }

    /// Enters a `(` or a `not` at the current token. Whatever follows is at
    /// least one level deeper still, so this fails when that would pass
    /// [`MAX_NESTING`].
    fn enter(&mut self) -> PResult<()> {
        if self.nesting + 2 > MAX_NESTING {
            let span = self.peek().span;
            return self.too_deep(span);
        }
        self.nesting += 1;
        Ok(())
    }

    fn leave(&mut self) {
        self.nesting = self.nesting.saturating_sub(1);
    }

    pub(crate) fn peek(&self) -> &Token {
        let last = self.tokens.len().saturating_sub(1);
        &self.tokens[self.pos.min(last)]
    }

    fn peek_at(&self, n: usize) -> &TokenKind {
        let last = self.tokens.len().saturating_sub(1);
        &self.tokens[(self.pos + n).min(last)].kind
    }

    pub(crate) fn at(&self, kind: &TokenKind) -> bool {
        &self.peek().kind == kind
    }

    pub(crate) fn at_kw(&self, kw: Keyword) -> bool {
        self.peek().kind == TokenKind::Keyword(kw)
    }

    pub(crate) fn bump(&mut self) -> Token {
        let t = self.peek().clone();
        if self.pos < self.tokens.len() {
            self.pos += 1;
        }
        t
    }

    pub(crate) fn eat(&mut self, kind: &TokenKind) -> bool {
        if self.at(kind) {
            self.bump();
            true
        } else {
            false
        }
    }

    pub(crate) fn error_here<T>(&mut self, expected: &str) -> PResult<T> {
        let t = self.peek().clone();
        self.errors.push(Diagnostic::error(
            t.span,
            format!("expected {expected}, found {}", t.kind.describe()),
        ));
        Err(Failed)
    }

    pub(crate) fn expect(&mut self, kind: &TokenKind, expected: &str) -> PResult<Token> {
        if self.at(kind) {
            Ok(self.bump())
        } else {
            self.error_here(expected)
        }
    }

    /// Expects the bracket closing the one opened at `open`. When the input
    /// ends first, the error points at the unclosed bracket.
    fn close(&mut self, kind: &TokenKind, open: Span, expected: &str) -> PResult<Token> {
        if self.at(kind) {
            return Ok(self.bump());
        }
        let t = self.peek().clone();
        let (opening, closing) = match kind {
            TokenKind::RParen => ("(", ")"),
            _ => ("[", "]"),
        };
        let d = if matches!(
            t.kind,
            TokenKind::Newline | TokenKind::Eof | TokenKind::Dedent
        ) {
            Diagnostic::error(open, format!("unclosed `{opening}`"))
                .help(format!("close it with `{closing}`"))
        } else {
            Diagnostic::error(
                t.span,
                format!("expected {expected}, found {}", t.kind.describe()),
            )
            .note(format!("to close the `{opening}` here"), Some(open))
        };
        self.errors.push(d);
        Err(Failed)
    }

    pub(crate) fn ident(&mut self, what: &str) -> PResult<Ident> {
        match self.peek().kind.clone() {
            TokenKind::Ident(name) => {
                let t = self.bump();
                Ok(Ident { name, span: t.span })
            }
            TokenKind::Keyword(k) => {
                let t = self.peek().clone();
                self.errors.push(
                    Diagnostic::error(
                        t.span,
                        format!("expected {what}, found keyword `{}`", k.as_str()),
                    )
                    .help("keywords cannot be used as names"),
                );
                Err(Failed)
            }
            _ => self.error_here(what),
        }
    }

    pub(crate) fn number(&mut self, what: &str) -> PResult<Number> {
        match self.peek().kind {
            TokenKind::Number(value) => {
                let t = self.bump();
                Ok(Number {
                    value,
                    span: t.span,
                })
            }
            _ => self.error_here(what),
        }
    }

    /// Skips to just after the next line end (and any nested block after it).
    pub(crate) fn recover_line(&mut self) {
        let mut depth = 0usize;
        loop {
            match self.peek().kind {
                TokenKind::Eof => return,
                TokenKind::Newline if depth == 0 => {
                    self.bump();
                    if !self.at(&TokenKind::Indent) {
                        return;
                    }
                }
                TokenKind::Indent => {
                    depth += 1;
                    self.bump();
                }
                TokenKind::Dedent => {
                    if depth == 0 {
                        return;
                    }
                    depth -= 1;
                    self.bump();
                    if depth == 0 {
                        return;
                    }
                }
                _ => {
                    self.bump();
                }
            }
        }
    }

    fn script(&mut self) -> Script {
        let mut script = Script::default();
        loop {
            match self.peek().kind {
                TokenKind::Eof => break,
                TokenKind::Newline => {
                    self.bump();
                }
                TokenKind::Indent => {
                    let t = self.bump();
                    self.errors.push(Diagnostic::error(
                        t.span,
                        "unexpected indentation: only the body of a branch (`NAME:`) is indented",
                    ));
                    self.skip_block();
                }
                TokenKind::Dedent => {
                    self.bump();
                }
                _ => {
                    if self.at_branch_header() {
                        if let Ok(b) = self.branch() {
                            script.branches.push(b);
                        }
                    } else {
                        match self.statement() {
                            Ok(s) => script.statements.push(s),
                            Err(Failed) => self.recover_line(),
                        }
                    }
                }
            }
        }
        script
    }

    fn skip_block(&mut self) {
        let mut depth = 1usize;
        while depth > 0 {
            match self.bump().kind {
                TokenKind::Indent => depth += 1,
                TokenKind::Dedent => depth -= 1,
                TokenKind::Eof => return,
                _ => {}
            }
        }
    }

    /// `NAME :` newline, or `NAME | ... :` newline.
    fn at_branch_header(&self) -> bool {
        if !matches!(self.peek().kind, TokenKind::Ident(_)) {
            return false;
        }
        match self.peek_at(1) {
            TokenKind::Colon => true,
            TokenKind::Pipe => {
                // A header when the line ends with `:`.
                let mut i = 2;
                loop {
                    match self.peek_at(i) {
                        TokenKind::Newline | TokenKind::Eof => {
                            return matches!(self.peek_at(i - 1), TokenKind::Colon)
                        }
                        _ => i += 1,
                    }
                }
            }
            _ => false,
        }
    }

    fn branch(&mut self) -> PResult<BranchDef> {
        let name = self.ident("a branch name")?;
        let mut params = Vec::new();
        if self.eat(&TokenKind::Pipe) {
            match self.args_until(&[TokenKind::Colon]) {
                Ok(a) => params = a,
                Err(Failed) => {
                    self.recover_line();
                    return Err(Failed);
                }
            }
        }
        if self.expect(&TokenKind::Colon, "`:`").is_err() {
            self.recover_line();
            return Err(Failed);
        }
        if !self.at(&TokenKind::Newline) {
            let t = self.peek().clone();
            self.errors.push(
                Diagnostic::error(
                    t.span,
                    format!(
                        "expected end of line after branch header `{}:`, found {}",
                        name.name,
                        t.kind.describe()
                    ),
                )
                .help("a branch body goes on the following lines, indented"),
            );
            self.recover_line();
            return Err(Failed);
        }
        self.bump();
        if !self.eat(&TokenKind::Indent) {
            self.errors.push(
                Diagnostic::error(
                    name.span,
                    format!("branch `{}` has an empty body", name.name),
                )
                .help("indent the statements of the branch on the lines below its header"),
            );
            return Err(Failed);
        }
        let mut body = Vec::new();
        loop {
            match self.peek().kind {
                TokenKind::Dedent => {
                    self.bump();
                    break;
                }
                TokenKind::Eof => break,
                TokenKind::Newline => {
                    self.bump();
                }
                TokenKind::Indent => {
                    let t = self.bump();
                    self.errors.push(Diagnostic::error(
                        t.span,
                        "unexpected indentation inside a branch body",
                    ));
                    self.skip_block();
                }
                _ => {
                    if self.at_branch_header() {
                        let t = self.peek().clone();
                        self.errors.push(
                            Diagnostic::error(t.span, "branch definitions cannot be nested").help(
                                "define the branch at the top level and name it in this body",
                            ),
                        );
                        self.recover_line();
                        continue;
                    }
                    match self.statement() {
                        Ok(s) => body.push(s),
                        Err(Failed) => self.recover_line(),
                    }
                }
            }
        }
        Ok(BranchDef { name, params, body })
    }

    fn statement(&mut self) -> PResult<Statement> {
        let start = self.peek().span;
        let mut target = None;
        if self.eat(&TokenKind::Keyword(Keyword::Targeting)) {
            target = Some(self.ident("a target name after `targeting`")?);
            self.expect(&TokenKind::Colon, "`:` after the target")?;
        }
        let name = self.ident("a primitive or branch name")?;
        let mut condition: Option<Cond> = None;
        let mut priority = Vec::new();
        let mut args = Vec::new();
        while self.eat(&TokenKind::Comma) {
            if self.at_kw(Keyword::Whenever) || self.at_kw(Keyword::While) {
                let kw = self.bump();
                let c = self.condition()?;
                if condition.is_some() {
                    self.errors.push(
                        Diagnostic::error(
                            kw.span,
                            "a statement has at most one `whenever` condition",
                        )
                        .help("combine the conditions with `and` / `or`"),
                    );
                    return Err(Failed);
                }
                condition = Some(c);
            } else if self.at_kw(Keyword::Priority) {
                self.bump();
                self.expect(&TokenKind::Keyword(Keyword::Of), "`of` after `priority`")?;
                let value = self.number("a number after `priority of`")?;
                let cond = if self.eat(&TokenKind::Keyword(Keyword::If)) {
                    Some(self.condition()?)
                } else {
                    None
                };
                priority.push(PriorityClause {
                    value,
                    condition: cond,
                });
            } else {
                return self.error_here("`whenever`, `while` or `priority` after `,`");
            }
        }
        if self.eat(&TokenKind::Pipe) {
            args = self.args_until(&[TokenKind::Newline, TokenKind::Eof, TokenKind::Dedent])?;
        }
        let end = self.tokens[self.pos.saturating_sub(1).min(self.tokens.len() - 1)].span;
        match self.peek().kind {
            TokenKind::Newline => {
                self.bump();
            }
            TokenKind::Eof | TokenKind::Dedent => {}
            _ => return self.error_here("`,`, `|` or end of line"),
        }
        Ok(Statement {
            target,
            name,
            condition,
            priority,
            args,
            span: start.to(end),
        })
    }

    /// `k=v ; k=v` up to (not including) one of `ends`.
    pub(crate) fn args_until(&mut self, ends: &[TokenKind]) -> PResult<Vec<Arg>> {
        let mut args = Vec::new();
        loop {
            let name = self.ident("an argument name")?;
            self.expect(&TokenKind::Eq, "`=` after the argument name")?;
            let value = self.value()?;
            args.push(Arg { name, value });
            if self.eat(&TokenKind::Semi) {
                continue;
            }
            if ends.iter().any(|e| self.at(e)) {
                return Ok(args);
            }
            return self.error_here("`;` or end of the arguments");
        }
    }

    pub(crate) fn value(&mut self) -> PResult<Value> {
        let t = self.peek().clone();
        match t.kind {
            TokenKind::Number(v) => {
                self.bump();
                Ok(Value::Number(Number {
                    value: v,
                    span: t.span,
                }))
            }
            TokenKind::Str(s) => {
                self.bump();
                Ok(Value::Str(s, t.span))
            }
            TokenKind::Keyword(Keyword::True) => {
                self.bump();
                Ok(Value::Bool(true, t.span))
            }
            TokenKind::Keyword(Keyword::False) => {
                self.bump();
                Ok(Value::Bool(false, t.span))
            }
            TokenKind::Ident(name) => {
                self.bump();
                Ok(Value::Name(Ident { name, span: t.span }))
            }
            TokenKind::LBracket => {
                if self.list_depth >= MAX_NESTING {
                    return self.too_deep(t.span);
                }
                self.bump();
                self.list_depth += 1;
                let items = self.list_items();
                self.list_depth -= 1;
                let items = items?;
                let close = self.close(&TokenKind::RBracket, t.span, "`,` or `]`")?;
                Ok(Value::List(items, t.span.to(close.span)))
            }
            _ => self.error_here("a value (number, string, `true`, `false`, list or name)"),
        }
    }

    /// The items of a list, after its `[`.
    fn list_items(&mut self) -> PResult<Vec<Value>> {
        let mut items = Vec::new();
        if !self.at(&TokenKind::RBracket) {
            loop {
                items.push(self.value()?);
                if !self.eat(&TokenKind::Comma) {
                    break;
                }
            }
        }
        Ok(items)
    }

    /// condition := or
    pub(crate) fn condition(&mut self) -> PResult<Cond> {
        self.or_cond().map(|(c, _)| c)
    }

    /// Checks a condition of `levels` levels (see [`MAX_NESTING`]) built
    /// inside the currently open parentheses and `not`s, each of which adds
    /// at least one more level.
    fn check_levels(&mut self, levels: usize, at: Span) -> PResult<()> {
        if levels + self.nesting > MAX_NESTING {
            return self.too_deep(at);
        }
        Ok(())
    }

    /// Each of these returns the condition and its number of levels.
    fn or_cond(&mut self) -> PResult<(Cond, usize)> {
        self.left_assoc(Keyword::Or, Self::and_cond, Cond::Or)
    }

    fn and_cond(&mut self) -> PResult<(Cond, usize)> {
        self.left_assoc(Keyword::And, Self::unary, Cond::And)
    }

    /// `operand { kw operand }`, folded to the left.
    fn left_assoc(
        &mut self,
        kw: Keyword,
        operand: fn(&mut Self) -> PResult<(Cond, usize)>,
        make: fn(Box<Cond>, Box<Cond>) -> Cond,
    ) -> PResult<(Cond, usize)> {
        let (mut left, mut height) = operand(self)?;
        while self.at_kw(kw) {
            let op = self.bump();
            let (right, h) = operand(self)?;
            height = height.max(h) + 1;
            self.check_levels(height, op.span)?;
            left = make(Box::new(left), Box::new(right));
        }
        Ok((left, height))
    }

    fn unary(&mut self) -> PResult<(Cond, usize)> {
        if self.at_kw(Keyword::Not) {
            self.enter()?;
            let t = self.bump();
            let inner = self.unary();
            self.leave();
            let (inner, h) = inner?;
            self.check_levels(h + 1, t.span)?;
            return Ok((Cond::Not(Box::new(inner), t.span), h + 1));
        }
        if self.at(&TokenKind::LParen) {
            self.enter()?;
            let open = self.bump();
            let c = self.or_cond();
            self.leave();
            let (c, h) = c?;
            self.close(&TokenKind::RParen, open.span, "`)`")?;
            self.check_levels(h + 1, open.span)?;
            return Ok((c, h + 1));
        }
        self.primary().map(|c| (c, 1))
    }

    fn primary(&mut self) -> PResult<Cond> {
        let t = self.peek().clone();
        match t.kind {
            TokenKind::Keyword(Keyword::True) => {
                self.bump();
                Ok(Cond::Bool(true, t.span))
            }
            TokenKind::Keyword(Keyword::False) => {
                self.bump();
                Ok(Cond::Bool(false, t.span))
            }
            TokenKind::Ident(_) => {
                let name = self.ident("a name")?;
                let op = match self.peek().kind {
                    TokenKind::Lt => Some(CmpOp::Lt),
                    TokenKind::Le => Some(CmpOp::Le),
                    TokenKind::Gt => Some(CmpOp::Gt),
                    TokenKind::Ge => Some(CmpOp::Ge),
                    _ => None,
                };
                if let Some(op) = op {
                    self.bump();
                    let value = self.number("a number after the comparison")?;
                    return Ok(Cond::Cmp {
                        feature: name,
                        op,
                        value,
                    });
                }
                if self.at(&TokenKind::Eq) {
                    let t = self.peek().clone();
                    self.errors.push(
                        Diagnostic::error(
                            t.span,
                            "expected `<`, `<=`, `>`, `>=` or `in` after a feature, found `=`",
                        )
                        .help("equality is not supported on numbers; use an interval such as `d in [a, b]`"),
                    );
                    return Err(Failed);
                }
                if self.eat(&TokenKind::Keyword(Keyword::In)) {
                    let open = self.expect(&TokenKind::LBracket, "`[` after `in`")?;
                    let lo = self.number("the lower bound of the interval")?;
                    self.expect(&TokenKind::Comma, "`,` between the interval bounds")?;
                    let hi = self.number("the upper bound of the interval")?;
                    let close =
                        self.close(&TokenKind::RBracket, open.span, "`]` closing the interval")?;
                    return Ok(Cond::In {
                        feature: name,
                        lo,
                        hi,
                        span: open.span.to(close.span),
                    });
                }
                let mut args = Vec::new();
                if self.at(&TokenKind::LParen) {
                    let open = self.bump();
                    if !self.at(&TokenKind::RParen) {
                        loop {
                            let n = self.ident("an argument name")?;
                            self.expect(&TokenKind::Eq, "`=` after the argument name")?;
                            let v = self.value()?;
                            args.push(Arg { name: n, value: v });
                            if !(self.eat(&TokenKind::Comma) || self.eat(&TokenKind::Semi)) {
                                break;
                            }
                        }
                    }
                    self.close(&TokenKind::RParen, open.span, "`,` or `)`")?;
                }
                Ok(Cond::Eval { name, args })
            }
            _ => self.error_here("a condition"),
        }
    }

    #[allow(dead_code)]
    pub(crate) fn span_here(&self) -> Span {
        self.peek().span
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn precedence() {
        let c = parse_condition("a or b and not c").unwrap();
        match c {
            Cond::Or(_, r) => assert!(matches!(*r, Cond::And(_, _))),
            other => panic!("{other:?}"),
        }
        let c = parse_condition("(a or b) and c").unwrap();
        assert!(matches!(c, Cond::And(_, _)));
    }

    #[test]
    fn all_errors_at_once() {
        let e = parse("x, whenevr d > 1\ny, priority of\nz\n").unwrap_err();
        assert_eq!(e.len(), 2, "{e:?}");
        assert_eq!(e[0].span.line, 1);
        assert_eq!(e[1].span.line, 2);
    }

    #[test]
    fn branch_with_params() {
        let s = parse("ball_interaction | speed=0.1 :\n    follow | speed=speed\n").unwrap();
        assert_eq!(s.branches.len(), 1);
        assert_eq!(s.branches[0].params.len(), 1);
        assert_eq!(s.branches[0].body[0].args.len(), 1);
    }
}
