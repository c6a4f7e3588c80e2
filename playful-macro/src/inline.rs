//! An inline script (`script { ... }`) reaches the macro as Rust tokens, its
//! layout gone. This module rebuilds the source text from each token's line
//! and column (`proc_macro2` with `span-locations`; real positions inside a
//! proc macro since Rust 1.88), keeping relative indentation, and remembers
//! which byte range of the text came from which token, so a diagnostic's
//! [`playful::Span`] maps back to the original token.

use proc_macro2::{Delimiter, Group, Span, TokenStream, TokenTree};

/// The text of an inline script and where each piece came from.
pub struct Rebuilt {
    /// The script, as the Playful lexer will read it.
    pub text: String,
    /// `(start, end, span)`: bytes `start..end` of `text` are the token at `span`.
    pub tokens: Vec<(usize, usize, Span)>,
    /// The closing brace of `script { ... }` (errors at the end of input).
    pub close: Span,
}

struct Piece {
    text: String,
    span: Span,
    line: usize,
    col: usize,
}

fn flatten(stream: TokenStream, out: &mut Vec<Piece>) {
    for tt in stream {
        match tt {
            TokenTree::Group(g) => {
                let (open, close) = match g.delimiter() {
                    Delimiter::Parenthesis => ("(", ")"),
                    Delimiter::Bracket => ("[", "]"),
                    Delimiter::Brace => ("{", "}"),
                    Delimiter::None => ("", ""),
                };
                if !open.is_empty() {
                    out.push(piece(open.to_string(), g.span_open()));
                }
                flatten(g.stream(), out);
                if !close.is_empty() {
                    out.push(piece(close.to_string(), g.span_close()));
                }
            }
            other => {
                let text = other.to_string();
                out.push(piece(text, other.span()));
            }
        }
    }
}

fn piece(text: String, span: Span) -> Piece {
    let lc = span.start();
    Piece {
        text,
        span,
        line: lc.line,
        col: lc.column,
    }
}

/// Rebuilds the text of `script { ... }`. Lines keep their relative
/// positions (blank lines included, so line numbers count from the line of
/// the first token); columns are shifted so the least indented line starts
/// at column 1. A first line that shares its line with the `{` is treated
/// as unindented.
pub fn rebuild(group: &Group) -> Result<Rebuilt, String> {
    let mut pieces = Vec::new();
    flatten(group.stream(), &mut pieces);
    let close = group.span_close();
    let Some(first) = pieces.first() else {
        return Ok(Rebuilt {
            text: String::new(),
            tokens: Vec::new(),
            close,
        });
    };
    if pieces.iter().all(|p| p.line == 0) && pieces.len() > 1 {
        return Err(
            "the inline form needs token line/column information, which this compiler does not give to proc macros; use `file = \"...\"`"
                .to_string(),
        );
    }
    let first_line = first.line;
    let shares_brace_line = group.span_open().start().line == first_line;
    // The base indentation: the least column of a line's first token.
    let mut base = usize::MAX;
    let mut prev_line = usize::MAX;
    for p in &pieces {
        if p.line != prev_line {
            prev_line = p.line;
            if !(shares_brace_line && p.line == first_line) {
                base = base.min(p.col);
            }
        }
    }
    if base == usize::MAX {
        base = first.col;
    }
    let first_shift = if shares_brace_line {
        first.col.saturating_sub(base)
    } else {
        0
    };

    let mut text = String::new();
    let mut tokens = Vec::with_capacity(pieces.len());
    let mut line = first_line;
    let mut col = 0usize; // relative column of the next character
    for p in &pieces {
        if p.line > line {
            for _ in line..p.line {
                text.push('\n');
            }
            line = p.line;
            col = 0;
        }
        let shift = if p.line == first_line { first_shift } else { 0 };
        let want = p.col.saturating_sub(base).saturating_sub(shift);
        if want > col {
            text.extend(std::iter::repeat_n(' ', want - col));
            col = want;
        } else if want < col && !text.ends_with([' ', '\n']) && !text.is_empty() {
            // Out-of-order positions (tokens from another macro): keep
            // the tokens apart.
            text.push(' ');
            col += 1;
        }
        let start = text.len();
        text.push_str(&p.text);
        tokens.push((start, text.len(), p.span));
        match p.text.rfind('\n') {
            Some(i) => {
                line += p.text.matches('\n').count();
                col = p.text[i + 1..].chars().count();
            }
            None => col += p.text.chars().count(),
        }
    }
    text.push('\n');
    Ok(Rebuilt {
        text,
        tokens,
        close,
    })
}

impl Rebuilt {
    /// The index of the token holding byte `offset` (or the last one
    /// before it); `None` past the last token.
    fn token_at(&self, offset: usize) -> Option<usize> {
        let last = self.tokens.last()?;
        if offset > last.1 {
            // Past the last token's line: the end of the input.
            return None;
        }
        match self.tokens.binary_search_by(|(s, _, _)| s.cmp(&offset)) {
            Ok(i) => Some(i),
            Err(0) => Some(0),
            Err(i) => Some(i - 1),
        }
    }

    /// The spans of the first and last tokens a diagnostic covers.
    pub fn range(&self, span: playful::Span) -> (Span, Span) {
        match self.token_at(span.start) {
            None => (self.close, self.close),
            Some(a) => {
                let end = if span.end > span.start {
                    span.end - 1
                } else {
                    span.start
                };
                let b = self.token_at(end).unwrap_or(a).max(a);
                (self.tokens[a].2, self.tokens[b].2)
            }
        }
    }

    /// The span of the token a diagnostic starts at.
    pub fn start(&self, span: playful::Span) -> Span {
        self.range(span).0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn group(src: &str) -> Group {
        let ts: TokenStream = src.parse().unwrap();
        match ts.into_iter().next() {
            Some(TokenTree::Group(g)) => g,
            _ => panic!("not a group"),
        }
    }

    #[test]
    fn layout_is_rebuilt() {
        let g = group(
            "{\n        ball_detection | out=ball\n        head_search, priority of -1\n\n        A:\n            look_at, whenever d in [0.6,2.0] and x<=1\n    }",
        );
        let r = rebuild(&g).unwrap();
        assert_eq!(
            r.text,
            "ball_detection | out=ball\nhead_search, priority of -1\n\nA:\n    look_at, whenever d in [0.6,2.0] and x<=1\n"
        );
        let script = playful::parse(&r.text).unwrap();
        assert_eq!(script.statements.len(), 2);
        assert_eq!(script.branches[0].body.len(), 1);
    }

    #[test]
    fn one_line_form() {
        let r = rebuild(&group("{ head_search }")).unwrap();
        assert_eq!(r.text, "head_search\n");
        let r = rebuild(&group("{ a\n      b:\n        c\n}")).unwrap();
        assert_eq!(r.text, "a\nb:\n  c\n");
    }

    #[test]
    fn spans_map_back() {
        let g = group("{\n  targeting waving: pointing_at\n}");
        let r = rebuild(&g).unwrap();
        let d = playful::parse(&r.text)
            .map(|s| playful::check(&s, &playful::Library::pepper()))
            .unwrap()
            .unwrap_err();
        let start = r.start(d[0].span).start();
        // `waving` is on line 2 of the Rust text, at 0-based column 12.
        assert_eq!((start.line, start.column), (2, 12));
    }
}
