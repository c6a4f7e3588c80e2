//! Source positions: byte spans with line and column, and the source files they point into.

use std::fmt;
use std::sync::OnceLock;

/// A region of source text: byte offsets plus the 1-based line and column of its start.
///
/// Spans never take part in equality: two AST nodes that differ only in where
/// they were written compare equal, so `parse(print(ast)) == ast` holds.
#[derive(Clone, Copy, Default)]
pub struct Span {
    /// Byte offset of the first character.
    pub start: usize,
    /// Byte offset one past the last character.
    pub end: usize,
    /// 1-based line of `start`.
    pub line: usize,
    /// 1-based column (in characters) of `start`.
    pub col: usize,
}

impl Span {
    /// A span covering `self` through `other`.
    pub fn to(self, other: Span) -> Span {
        if other.end >= self.end {
            Span {
                end: other.end,
                ..self
            }
        } else {
            self
        }
    }

    /// Length in bytes (at least 1, so a caret is always drawn).
    pub fn len(&self) -> usize {
        self.end.saturating_sub(self.start).max(1)
    }

    /// Whether the span covers no text.
    pub fn is_empty(&self) -> bool {
        self.end <= self.start
    }
}

impl PartialEq for Span {
    fn eq(&self, _: &Span) -> bool {
        true
    }
}

impl Eq for Span {}

impl fmt::Debug for Span {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.line, self.col)
    }
}

/// A named piece of source text that diagnostics can quote.
#[derive(Debug, Clone)]
pub struct Source {
    /// The file name shown in diagnostics (`<inline>` for macro input).
    pub name: String,
    /// The whole text.
    pub text: String,
    /// Byte offset of the start of every line, computed on first use (so
    /// that quoting a line costs a binary search, not a scan).
    line_starts: OnceLock<Vec<usize>>,
}

impl Source {
    /// A source with a display name.
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> Source {
        Source {
            name: name.into(),
            text: text.into(),
            line_starts: OnceLock::new(),
        }
    }

    fn line_starts(&self) -> &[usize] {
        self.line_starts.get_or_init(|| {
            std::iter::once(0)
                .chain(
                    self.text
                        .bytes()
                        .enumerate()
                        .filter(|(_, b)| *b == b'\n')
                        .map(|(i, _)| i + 1),
                )
                .collect()
        })
    }

    /// The full text of 1-based line `line`, without its line break (empty
    /// past the end). Constant time after the first call.
    pub fn line_text(&self, line: usize) -> &str {
        let starts = self.line_starts();
        let Some(&start) = starts.get(line.saturating_sub(1)) else {
            return "";
        };
        let end = starts.get(line).map_or(self.text.len(), |&next| next - 1);
        let l = self.text.get(start..end).unwrap_or("");
        l.strip_suffix('\r').unwrap_or(l)
    }
}
