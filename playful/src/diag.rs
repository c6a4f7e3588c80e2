//! Diagnostics: an error message at a span, rendered like rustc (`FILE:LINE:COL: error: ...`,
//! the source line, a caret under the offending token, then notes and help).

use crate::span::{Source, Span};
use std::fmt::Write as _;

/// One error about a script or a library file.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    /// What is wrong, one line, starting lower-case.
    pub message: String,
    /// The offending token.
    pub span: Span,
    /// Extra lines (`note: ...`), each optionally pointing elsewhere.
    pub notes: Vec<(String, Option<Span>)>,
    /// A suggestion (`help: did you mean ...?`).
    pub help: Option<String>,
}

impl Diagnostic {
    /// An error at `span`.
    pub fn error(span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            message: message.into(),
            span,
            notes: Vec::new(),
            help: None,
        }
    }

    /// Adds a note, optionally pointing at another span.
    pub fn note(mut self, note: impl Into<String>, span: Option<Span>) -> Diagnostic {
        self.notes.push((note.into(), span));
        self
    }

    /// Sets the help line.
    pub fn help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }

    /// Sets the help line when there is one.
    pub fn maybe_help(mut self, help: Option<String>) -> Diagnostic {
        if help.is_some() {
            self.help = help;
        }
        self
    }

    /// The message with its help appended, for places that show one line
    /// (e.g. a `compile_error!`).
    pub fn short(&self) -> String {
        match &self.help {
            Some(h) => format!("{}\nhelp: {}", self.message, h),
            None => self.message.clone(),
        }
    }

    /// Renders the diagnostic against its source, rustc style:
    ///
    /// ```text
    /// listing3.pf:8:11: error: `waving` is a primitive, not a target
    ///   |
    /// 8 | targeting waving: pointing_at, whenever d in [0.8,3.7]
    ///   |           ^^^^^^
    ///   = help: the targets are `visitor`, `stand`, `intercept`
    /// ```
    pub fn render(&self, source: &Source) -> String {
        let mut out = String::new();
        let _ = writeln!(
            out,
            "{}:{}:{}: error: {}",
            source.name, self.span.line, self.span.col, self.message
        );
        render_snippet(&mut out, source, self.span);
        // `=` lines up with the gutter's `|`, whatever the line number's width.
        let pad = " ".repeat(self.span.line.to_string().len());
        for (note, span) in &self.notes {
            match span {
                Some(s) => {
                    let _ = writeln!(
                        out,
                        "{pad} = note: {} (at {}:{}:{})",
                        note, source.name, s.line, s.col
                    );
                }
                None => {
                    let _ = writeln!(out, "{pad} = note: {}", note);
                }
            }
        }
        if let Some(h) = &self.help {
            let _ = writeln!(out, "{pad} = help: {}", h);
        }
        out
    }
}

/// Lines longer than this many characters are quoted as a window around
/// the caret (so that many errors on one huge line cost linear time).
const MAX_QUOTED_CHARS: usize = 160;

fn render_snippet(out: &mut String, source: &Source, span: Span) {
    let full = source.line_text(span.line);
    let number = span.line.to_string();
    let pad = " ".repeat(number.len());
    let col = span.col.max(1);
    // The quoted part of the line: all of it, or a window around the caret.
    let (line, col, prefix, suffix) = if full.len() <= MAX_QUOTED_CHARS {
        (full, col, "", "")
    } else {
        let first = col.saturating_sub(MAX_QUOTED_CHARS / 2).max(1);
        let mut idx = full.char_indices().map(|(i, _)| i).skip(first - 1);
        let start = idx.next().unwrap_or(full.len());
        let end = idx.nth(MAX_QUOTED_CHARS - 1).unwrap_or(full.len());
        (
            &full[start..end],
            col - first + 1,
            if start > 0 { "..." } else { "" },
            if end < full.len() { "..." } else { "" },
        )
    };
    // Width in characters of the span, clipped to the line.
    let line_chars: Vec<char> = line.chars().collect();
    let available = line_chars.len().saturating_sub(col - 1).max(1);
    let width = source
        .text
        .get(span.start..span.end.max(span.start))
        .map(|s| s.chars().take(available).take_while(|c| *c != '\n').count())
        .unwrap_or(1)
        .clamp(1, available);
    let lead: String = prefix
        .chars()
        .map(|_| ' ')
        .chain(
            line_chars
                .iter()
                .take(col - 1)
                .map(|c| if *c == '\t' { '\t' } else { ' ' }),
        )
        .collect();
    let _ = writeln!(out, "{pad} |");
    let _ = writeln!(out, "{number} | {prefix}{line}{suffix}");
    let _ = writeln!(out, "{pad} | {lead}{}", "^".repeat(width));
}

/// Renders several diagnostics, one after the other.
pub fn render_all(diags: &[Diagnostic], source: &Source) -> String {
    diags.iter().map(|d| d.render(source)).collect()
}
