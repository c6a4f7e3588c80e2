//! Turns the front end's [`Diagnostic`]s into `syn::Error`s at the right
//! tokens: for an inline script, the offending token itself (through the
//! rebuilt text's span map); for a script or library file, the path literal,
//! with `FILE:LINE:COL` and the rendered source line in the message.

use playful::{Diagnostic, Source};
use proc_macro2::Span;
use syn::LitStr;

use crate::inline::Rebuilt;
use crate::input::span_range;

/// Where the text a diagnostic points into came from.
pub enum Origin<'a> {
    /// `script { ... }`.
    Inline(&'a Rebuilt),
    /// A file named by a path literal.
    File {
        /// The literal naming the file.
        lit: &'a LitStr,
        /// The file's text, named as the literal names it.
        source: &'a Source,
    },
}

impl Origin<'_> {
    /// The token span a script span maps to (for generated code).
    pub fn span(&self, s: playful::Span) -> Span {
        match self {
            Origin::Inline(r) => r.start(s),
            Origin::File { lit, .. } => lit.span(),
        }
    }
}

/// One diagnostic as a `syn::Error`.
pub fn error(d: &Diagnostic, origin: &Origin) -> syn::Error {
    match origin {
        Origin::Inline(r) => {
            let mut msg = d.message.clone();
            for (note, span) in &d.notes {
                match span {
                    Some(s) => {
                        let at = r.start(*s).start();
                        msg.push_str(&format!(
                            "\nnote: {note} (line {}, column {})",
                            at.line,
                            at.column + 1
                        ));
                    }
                    None => msg.push_str(&format!("\nnote: {note}")),
                }
            }
            if let Some(h) = &d.help {
                msg.push_str(&format!("\nhelp: {h}"));
            }
            let (a, b) = r.range(d.span);
            syn::Error::new_spanned(span_range(a, b), msg)
        }
        Origin::File { lit, source } => {
            let rendered = d.render(source);
            let rest = rendered.split_once('\n').map(|(_, r)| r).unwrap_or("");
            let msg = format!(
                "{}\n --> {}:{}:{}\n{}",
                d.message,
                source.name,
                d.span.line,
                d.span.col,
                rest.trim_end()
            );
            syn::Error::new(lit.span(), msg)
        }
    }
}

/// Every diagnostic, combined into one error (reported as one
/// `compile_error!` each).
pub fn errors(ds: &[Diagnostic], origin: &Origin) -> Vec<syn::Error> {
    ds.iter().map(|d| error(d, origin)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_errors_name_the_file_line_and_column() {
        let text = include_str!("../../examples/scripts/listing3.pf");
        let source = Source::new("scripts/listing3.pf", text);
        let lit = LitStr::new("scripts/listing3.pf", Span::call_site());
        let diags = playful::compile_diagnostics(text, &playful::Library::pepper()).unwrap_err();
        let e = errors(
            &diags,
            &Origin::File {
                lit: &lit,
                source: &source,
            },
        );
        assert_eq!(e.len(), 1);
        let msg = e[0].to_string();
        assert!(
            msg.starts_with(
                "`waving` is a primitive, not a target\n --> scripts/listing3.pf:8:11\n"
            ),
            "{msg}"
        );
        assert!(msg.contains("targeting waving: pointing_at"), "{msg}");
        assert!(msg.contains("^^^^^^"), "{msg}");
    }
}
