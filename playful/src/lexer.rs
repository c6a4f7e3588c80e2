//! The lexer: source text to tokens with spans, including the layout tokens
//! (`Newline`, `Indent`, `Dedent`) that give branch bodies their structure.
//!
//! Comments run from `#` to the end of the line. Blank and comment-only lines
//! produce no tokens. Inside `(...)` and `[...]` line breaks are ignored, so a
//! long interval or argument list may wrap. A tab in indentation advances to
//! the next multiple of four columns; a carriage return is blank space. A
//! byte-order mark at the start of the text is skipped.

use crate::diag::Diagnostic;
use crate::span::Span;

/// What a token is.
#[derive(Debug, Clone, PartialEq)]
pub enum TokenKind {
    /// A name: `[A-Za-z_][A-Za-z0-9_]*` that is not a keyword.
    Ident(String),
    /// A number literal, possibly negative (`-1`, `2.7`, `1e-3`).
    Number(f64),
    /// A double-quoted string literal (escapes `\"`, `\\`, `\n`, `\t`).
    Str(String),
    /// A keyword of the script language.
    Keyword(Keyword),
    /// `:`
    Colon,
    /// `,`
    Comma,
    /// `|`
    Pipe,
    /// `;`
    Semi,
    /// `=`
    Eq,
    /// `[`
    LBracket,
    /// `]`
    RBracket,
    /// `(`
    LParen,
    /// `)`
    RParen,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
    /// `->`
    Arrow,
    /// End of a logical line.
    Newline,
    /// The indentation grew.
    Indent,
    /// The indentation shrank back to an enclosing level.
    Dedent,
    /// End of input.
    Eof,
}

/// The reserved words of the script language.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Keyword {
    /// `targeting`
    Targeting,
    /// `whenever`
    Whenever,
    /// `while` (Playful 1.x synonym of `whenever`)
    While,
    /// `priority`
    Priority,
    /// `of`
    Of,
    /// `if`
    If,
    /// `in`
    In,
    /// `not`
    Not,
    /// `and`
    And,
    /// `or`
    Or,
    /// `true`
    True,
    /// `false`
    False,
}

impl Keyword {
    /// All keywords with their spelling.
    pub const ALL: [(&'static str, Keyword); 12] = [
        ("targeting", Keyword::Targeting),
        ("whenever", Keyword::Whenever),
        ("while", Keyword::While),
        ("priority", Keyword::Priority),
        ("of", Keyword::Of),
        ("if", Keyword::If),
        ("in", Keyword::In),
        ("not", Keyword::Not),
        ("and", Keyword::And),
        ("or", Keyword::Or),
        ("true", Keyword::True),
        ("false", Keyword::False),
    ];

    /// The keyword spelled `s`, if any.
    #[allow(clippy::should_implement_trait)] // returns an `Option`, not a `Result`
    pub fn from_str(s: &str) -> Option<Keyword> {
        Keyword::ALL
            .iter()
            .find(|(name, _)| *name == s)
            .map(|(_, k)| *k)
    }

    /// How the keyword is written.
    pub fn as_str(self) -> &'static str {
        Keyword::ALL
            .iter()
            .find(|(_, k)| *k == self)
            .map(|(name, _)| *name)
            .unwrap_or("?")
    }
}

/// A token and where it was written.
#[derive(Debug, Clone, PartialEq)]
pub struct Token {
    /// What it is.
    pub kind: TokenKind,
    /// Where it is.
    pub span: Span,
}

impl TokenKind {
    /// How the token is described in "expected X, found Y" messages.
    pub fn describe(&self) -> String {
        match self {
            TokenKind::Ident(s) => format!("`{s}`"),
            TokenKind::Number(n) => format!("number `{n}`"),
            TokenKind::Str(s) => format!("string {s:?}"),
            TokenKind::Keyword(k) => format!("keyword `{}`", k.as_str()),
            TokenKind::Colon => "`:`".into(),
            TokenKind::Comma => "`,`".into(),
            TokenKind::Pipe => "`|`".into(),
            TokenKind::Semi => "`;`".into(),
            TokenKind::Eq => "`=`".into(),
            TokenKind::LBracket => "`[`".into(),
            TokenKind::RBracket => "`]`".into(),
            TokenKind::LParen => "`(`".into(),
            TokenKind::RParen => "`)`".into(),
            TokenKind::Lt => "`<`".into(),
            TokenKind::Le => "`<=`".into(),
            TokenKind::Gt => "`>`".into(),
            TokenKind::Ge => "`>=`".into(),
            TokenKind::Arrow => "`->`".into(),
            TokenKind::Newline => "end of line".into(),
            TokenKind::Indent => "an indented block".into(),
            TokenKind::Dedent => "end of the indented block".into(),
            TokenKind::Eof => "end of input".into(),
        }
    }
}

struct Cursor<'a> {
    src: &'a str,
    pos: usize,
    line: usize,
    col: usize,
}

impl<'a> Cursor<'a> {
    fn peek(&self) -> Option<char> {
        match self.src.as_bytes().get(self.pos) {
            // ASCII fast path.
            Some(&b) if b < 0x80 => Some(b as char),
            Some(_) => self.src.get(self.pos..).and_then(|s| s.chars().next()),
            None => None,
        }
    }

    fn peek2(&self) -> Option<char> {
        self.src.get(self.pos..).and_then(|s| s.chars().nth(1))
    }

    fn bump(&mut self) -> Option<char> {
        let c = self.peek()?;
        self.pos += c.len_utf8();
        if c == '\n' {
            self.line += 1;
            self.col = 1;
        } else {
            self.col += 1;
        }
        Some(c)
    }

    fn here(&self) -> Span {
        Span {
            start: self.pos,
            end: self.pos,
            line: self.line,
            col: self.col,
        }
    }

    fn span_from(&self, start: Span) -> Span {
        Span {
            end: self.pos,
            ..start
        }
    }
}

/// Splits `src` into tokens. Returns every lexical error found (the lexer
/// skips a bad character and goes on, so all of them are reported at once).
pub fn lex(src: &str) -> Result<Vec<Token>, Vec<Diagnostic>> {
    let mut cur = Cursor {
        src,
        // A byte-order mark at the very start is not part of the text.
        pos: if src.starts_with('\u{FEFF}') { 3 } else { 0 },
        line: 1,
        col: 1,
    };
    let mut tokens: Vec<Token> = Vec::new();
    let mut errors = Vec::new();
    let mut indents: Vec<usize> = vec![0];
    let mut depth = 0usize; // open ( and [
    let mut at_line_start = true;

    loop {
        if at_line_start && depth == 0 {
            // Measure indentation of the next non-blank, non-comment line.
            let mut width = 0usize;
            let start = cur.here();
            loop {
                match cur.peek() {
                    Some(' ') => {
                        width += 1;
                        cur.bump();
                    }
                    Some('\t') => {
                        width = (width / 4 + 1) * 4;
                        cur.bump();
                    }
                    // A carriage return (of a CRLF line break, or a stray
                    // one) is blank space of no width.
                    Some('\r') => {
                        cur.bump();
                    }
                    _ => break,
                }
            }
            match cur.peek() {
                None => break,
                Some('\n') | Some('#') => {
                    skip_to_eol(&mut cur);
                    if cur.peek() == Some('\n') {
                        cur.bump();
                    }
                    continue;
                }
                Some(_) => {}
            }
            at_line_start = false;
            let top = indents.last().copied().unwrap_or(0);
            let here = cur.here();
            if width > top {
                indents.push(width);
                tokens.push(Token {
                    kind: TokenKind::Indent,
                    span: Span {
                        start: start.start,
                        end: here.start,
                        line: here.line,
                        col: 1,
                    },
                });
            } else if width < top {
                while indents.last().is_some_and(|&w| w > width) {
                    indents.pop();
                    tokens.push(Token {
                        kind: TokenKind::Dedent,
                        span: here,
                    });
                }
                if indents.last().copied().unwrap_or(0) != width {
                    errors.push(Diagnostic::error(
                        here,
                        "unindent does not match any outer indentation level",
                    ));
                    indents.push(width);
                }
            }
        }

        let start = cur.here();
        let Some(c) = cur.peek() else { break };
        match c {
            '\n' => {
                cur.bump();
                if depth == 0 {
                    tokens.push(Token {
                        kind: TokenKind::Newline,
                        span: start.to(Span {
                            end: start.start + 1,
                            ..start
                        }),
                    });
                    at_line_start = true;
                }
            }
            ' ' | '\t' | '\r' => {
                cur.bump();
            }
            '#' => skip_to_eol(&mut cur),
            '"' => {
                cur.bump();
                let mut s = String::new();
                let mut closed = false;
                while let Some(c) = cur.peek() {
                    if c == '\n' {
                        break;
                    }
                    cur.bump();
                    match c {
                        '"' => {
                            closed = true;
                            break;
                        }
                        '\\' => {
                            // A backslash at the end of the line escapes
                            // nothing: the string is unterminated.
                            if matches!(cur.peek(), None | Some('\n')) {
                                break;
                            }
                            let esc = cur.here();
                            match cur.bump() {
                                Some('n') => s.push('\n'),
                                Some('t') => s.push('\t'),
                                Some('"') => s.push('"'),
                                Some('\\') => s.push('\\'),
                                Some(other) => {
                                    let at = Span {
                                        start: esc.start - 1,
                                        col: esc.col - 1,
                                        ..cur.span_from(esc)
                                    };
                                    errors.push(
                                        Diagnostic::error(
                                            at,
                                            format!(
                                                "unknown escape `\\{}` in string",
                                                other.escape_debug()
                                            ),
                                        )
                                        .help("the escapes are `\\\"`, `\\\\`, `\\n` and `\\t`"),
                                    );
                                }
                                None => break,
                            }
                        }
                        c => s.push(c),
                    }
                }
                if closed {
                    tokens.push(Token {
                        kind: TokenKind::Str(s),
                        span: cur.span_from(start),
                    });
                } else {
                    errors.push(Diagnostic::error(
                        cur.span_from(start),
                        "unterminated string literal",
                    ));
                }
            }
            c if c.is_ascii_digit()
                || (c == '-' && cur.peek2().is_some_and(|d| d.is_ascii_digit() || d == '.'))
                || (c == '.' && cur.peek2().is_some_and(|d| d.is_ascii_digit())) =>
            {
                lex_number(&mut cur, start, &mut tokens, &mut errors);
            }
            c if c.is_ascii_alphabetic() || c == '_' => {
                let mut s = String::new();
                while let Some(c) = cur.peek() {
                    if c.is_ascii_alphanumeric() || c == '_' {
                        s.push(c);
                        cur.bump();
                    } else {
                        break;
                    }
                }
                let kind = match Keyword::from_str(&s) {
                    Some(k) => TokenKind::Keyword(k),
                    None => TokenKind::Ident(s),
                };
                tokens.push(Token {
                    kind,
                    span: cur.span_from(start),
                });
            }
            _ => {
                cur.bump();
                let two = |cur: &mut Cursor, next: char| {
                    if cur.peek() == Some(next) {
                        cur.bump();
                        true
                    } else {
                        false
                    }
                };
                let kind = match c {
                    ':' => Some(TokenKind::Colon),
                    ',' => Some(TokenKind::Comma),
                    '|' => Some(TokenKind::Pipe),
                    ';' => Some(TokenKind::Semi),
                    '=' => Some(TokenKind::Eq),
                    '[' => {
                        depth += 1;
                        Some(TokenKind::LBracket)
                    }
                    ']' => {
                        depth = depth.saturating_sub(1);
                        Some(TokenKind::RBracket)
                    }
                    '(' => {
                        depth += 1;
                        Some(TokenKind::LParen)
                    }
                    ')' => {
                        depth = depth.saturating_sub(1);
                        Some(TokenKind::RParen)
                    }
                    '<' => Some(if two(&mut cur, '=') {
                        TokenKind::Le
                    } else {
                        TokenKind::Lt
                    }),
                    '>' => Some(if two(&mut cur, '=') {
                        TokenKind::Ge
                    } else {
                        TokenKind::Gt
                    }),
                    '-' if two(&mut cur, '>') => Some(TokenKind::Arrow),
                    _ => None,
                };
                match kind {
                    Some(kind) => tokens.push(Token {
                        kind,
                        span: cur.span_from(start),
                    }),
                    None => {
                        let msg = match c {
                            '!' if cur.peek() == Some('=') => "comparisons `==` and `!=` are not supported on numbers; use an interval such as `d in [a, b]`".to_string(),
                            _ => format!("unexpected character `{}`", c.escape_debug()),
                        };
                        errors.push(Diagnostic::error(cur.span_from(start), msg));
                    }
                }
            }
        }
    }
    let end = cur.here();
    if tokens
        .last()
        .is_some_and(|t| !matches!(t.kind, TokenKind::Newline))
    {
        tokens.push(Token {
            kind: TokenKind::Newline,
            span: end,
        });
    }
    while indents.len() > 1 {
        indents.pop();
        tokens.push(Token {
            kind: TokenKind::Dedent,
            span: end,
        });
    }
    tokens.push(Token {
        kind: TokenKind::Eof,
        span: end,
    });
    if errors.is_empty() {
        Ok(tokens)
    } else {
        Err(errors)
    }
}

fn skip_to_eol(cur: &mut Cursor) {
    while let Some(c) = cur.peek() {
        if c == '\n' {
            break;
        }
        cur.bump();
    }
}

fn lex_number(
    cur: &mut Cursor,
    start: Span,
    tokens: &mut Vec<Token>,
    errors: &mut Vec<Diagnostic>,
) {
    let mut s = String::new();
    if cur.peek() == Some('-') {
        s.push('-');
        cur.bump();
    }
    while let Some(c) = cur.peek() {
        let exp_sign = (c == '-' || c == '+') && s.ends_with(['e', 'E']);
        if c.is_ascii_digit() || c == '.' || c == 'e' || c == 'E' || exp_sign {
            s.push(c);
            cur.bump();
        } else {
            break;
        }
    }
    // A number directly followed by letters (`2m`) is one bad token.
    let mut bad_suffix = false;
    while let Some(c) = cur.peek() {
        if c.is_ascii_alphanumeric() || c == '_' {
            bad_suffix = true;
            cur.bump();
        } else {
            break;
        }
    }
    let span = cur.span_from(start);
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && !bad_suffix => tokens.push(Token {
            kind: TokenKind::Number(v),
            span,
        }),
        _ => errors.push(Diagnostic::error(
            span,
            format!(
                "invalid number `{}`",
                cur.src.get(span.start..span.end).unwrap_or(&s)
            ),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(src: &str) -> Vec<TokenKind> {
        lex(src).unwrap().into_iter().map(|t| t.kind).collect()
    }

    #[test]
    fn layout_tokens() {
        let k = kinds("A:\n    x\n    y # c\n\nz\n");
        assert_eq!(
            k,
            vec![
                TokenKind::Ident("A".into()),
                TokenKind::Colon,
                TokenKind::Newline,
                TokenKind::Indent,
                TokenKind::Ident("x".into()),
                TokenKind::Newline,
                TokenKind::Ident("y".into()),
                TokenKind::Newline,
                TokenKind::Dedent,
                TokenKind::Ident("z".into()),
                TokenKind::Newline,
                TokenKind::Eof,
            ]
        );
    }

    #[test]
    fn numbers_and_ops() {
        let k = kinds("d in [0.6,2.0] priority of -1 d<=1");
        assert!(k.contains(&TokenKind::Number(-1.0)));
        assert!(k.contains(&TokenKind::Le));
        assert!(k.contains(&TokenKind::Number(0.6)));
    }

    #[test]
    fn spans_have_columns() {
        let toks = lex("targeting waving: x").unwrap();
        assert_eq!(toks[1].span.col, 11);
        assert_eq!(toks[1].span.line, 1);
    }

    #[test]
    fn bad_characters_are_errors() {
        let e = lex("x $ y\nz @").unwrap_err();
        assert_eq!(e.len(), 2);
        assert_eq!((e[1].span.line, e[1].span.col), (2, 3));
    }
}
