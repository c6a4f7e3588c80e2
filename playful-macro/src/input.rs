//! The macro's own syntax: `[attrs] [vis] mod NAME;` then, in any order,
//! `library = pepper;`, `library = "file.pfl";` or `library { ... }`, and
//! `file = "x.pf";` or `script { ... }`. Parsed with `syn`; every mistake is collected and
//! reported at its token.

use proc_macro2::{Delimiter, Group, Span, TokenStream, TokenTree};
use syn::parse::{Parse, ParseStream};
use syn::{Attribute, Ident, LitStr, Token, Visibility};

/// The library a script is checked against.
pub enum LibrarySpec {
    /// A library built into the `playful` crate (`pepper`).
    Builtin(Ident),
    /// A library declaration file, relative to `CARGO_MANIFEST_DIR`.
    File(LitStr),
    /// `library { ... }`: the declarations written inline.
    Inline(Group),
}

/// Where the script comes from.
pub enum ScriptSpec {
    /// A `.pf` file, relative to `CARGO_MANIFEST_DIR`.
    File(LitStr),
    /// `script { ... }`: the script written inline, as tokens.
    Inline(Group),
}

/// Everything the macro was given. `library` and `script` are `None` when
/// missing or malformed; `errors` says why.
pub struct Input {
    /// Attributes on the module (`#[doc]`, `#[cfg]`, ...).
    pub attrs: Vec<Attribute>,
    /// The module's visibility.
    pub vis: Visibility,
    /// The module's name.
    pub name: Ident,
    /// The library setting.
    pub library: Option<LibrarySpec>,
    /// The script setting.
    pub script: Option<ScriptSpec>,
    /// Problems with the settings (the header parsed, so a stub module can
    /// still be emitted).
    pub errors: Vec<syn::Error>,
}

const KEYS: [&str; 3] = ["library", "file", "script"];

impl Parse for Input {
    fn parse(input: ParseStream) -> syn::Result<Input> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        if !input.peek(Token![mod]) {
            return Err(input.error(
                "expected `mod NAME;` first, e.g. `playful! { mod listing2; library = pepper; file = \"scripts/listing2.pf\"; }`",
            ));
        }
        input.parse::<Token![mod]>()?;
        let name: Ident = input.parse()?;
        input.parse::<Token![;]>()?;
        let mut out = Input {
            attrs,
            vis,
            name,
            library: None,
            script: None,
            errors: Vec::new(),
        };
        let mut library_seen = false;
        let mut script_seen = false;
        while !input.is_empty() {
            if let Err(e) = out.setting(input, &mut library_seen, &mut script_seen) {
                // A misspelt key already explains why its setting is missing.
                let msg = e.to_string();
                library_seen |= msg.contains("did you mean `library`");
                script_seen |=
                    msg.contains("did you mean `file`") || msg.contains("did you mean `script`");
                out.errors.push(e);
                // Skip to the next `;` (or the end) and go on.
                while !input.is_empty() && !input.peek(Token![;]) {
                    let _: TokenTree = input.parse()?;
                }
                let _ = input.parse::<Option<Token![;]>>();
            }
        }
        if !library_seen {
            out.errors.push(syn::Error::new(
                out.name.span(),
                "missing the library: add `library = pepper;` or `library = \"path/to/robot.pfl\";`",
            ));
        }
        if !script_seen {
            out.errors.push(syn::Error::new(
                out.name.span(),
                "missing the script: add `file = \"path/to/script.pf\";` or `script { ... }`",
            ));
        }
        Ok(out)
    }
}

impl Input {
    fn setting(
        &mut self,
        input: ParseStream,
        library_seen: &mut bool,
        script_seen: &mut bool,
    ) -> syn::Result<()> {
        let key: Ident = input.parse().map_err(|e| {
            syn::Error::new(
                e.span(),
                "expected `library = ...;`, `library { ... }`, `file = \"...\";` or `script { ... }`",
            )
        })?;
        let k = key.to_string();
        match k.as_str() {
            "library" if input.peek(syn::token::Brace) => {
                let group = match input.parse::<TokenTree>()? {
                    TokenTree::Group(g) => g,
                    other => return Err(syn::Error::new(other.span(), "expected `{`")),
                };
                let _ = input.parse::<Option<Token![;]>>()?;
                if *library_seen {
                    return Err(syn::Error::new(key.span(), "the library is given twice"));
                }
                *library_seen = true;
                self.library = Some(LibrarySpec::Inline(group));
            }
            "library" => {
                input.parse::<Token![=]>()?;
                let spec = if input.peek(LitStr) {
                    LibrarySpec::File(input.parse()?)
                } else if input.peek(Ident) {
                    LibrarySpec::Builtin(input.parse()?)
                } else {
                    return Err(input.error(
                        "expected a built-in library name (`pepper`), a library file path (`\"robot.pfl\"`) or `library { ... }`",
                    ));
                };
                input.parse::<Token![;]>()?;
                if *library_seen {
                    return Err(syn::Error::new(key.span(), "the library is given twice"));
                }
                *library_seen = true;
                self.library = Some(spec);
            }
            "file" => {
                input.parse::<Token![=]>()?;
                let path: LitStr = input.parse()?;
                input.parse::<Token![;]>()?;
                if *script_seen {
                    return Err(syn::Error::new(
                        key.span(),
                        "the script is given twice (`file = ...` and `script { ... }` are alternatives)",
                    ));
                }
                *script_seen = true;
                self.script = Some(ScriptSpec::File(path));
            }
            "script" => {
                let group = match input.parse::<TokenTree>() {
                    Ok(TokenTree::Group(g)) if g.delimiter() == Delimiter::Brace => g,
                    Ok(other) => {
                        return Err(syn::Error::new(
                            other.span(),
                            "expected `{` after `script`: `script { ... }`",
                        ))
                    }
                    Err(_) => {
                        return Err(syn::Error::new(
                            key.span(),
                            "expected `{` after `script`: `script { ... }`",
                        ))
                    }
                };
                let _ = input.parse::<Option<Token![;]>>()?;
                if *script_seen {
                    return Err(syn::Error::new(
                        key.span(),
                        "the script is given twice (`file = ...` and `script { ... }` are alternatives)",
                    ));
                }
                *script_seen = true;
                self.script = Some(ScriptSpec::Inline(group));
            }
            _ => {
                let mut msg = format!("unknown setting `{k}`");
                if let Some(s) = playful::closest(&k, KEYS) {
                    msg.push_str(&format!("\nhelp: did you mean `{s}`?"));
                } else {
                    msg.push_str("\nhelp: the settings are `library`, `file` and `script`");
                }
                return Err(syn::Error::new(key.span(), msg));
            }
        }
        Ok(())
    }
}

/// A token stream made of two tokens at `start` and `end`, so that a
/// `syn::Error::new_spanned` on it covers the source from one to the other.
pub fn span_range(start: Span, end: Span) -> TokenStream {
    let mut ts = TokenStream::new();
    ts.extend([
        TokenTree::Ident(proc_macro2::Ident::new("start", start)),
        TokenTree::Ident(proc_macro2::Ident::new("end", end)),
    ]);
    ts
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(src: &str) -> syn::Result<Input> {
        syn::parse_str::<Input>(src)
    }

    #[test]
    fn both_forms_parse() {
        let i = parse("pub mod a; library = pepper; file = \"x.pf\";").unwrap();
        assert!(i.errors.is_empty());
        assert_eq!(i.name.to_string(), "a");
        assert!(matches!(i.library, Some(LibrarySpec::Builtin(_))));
        assert!(matches!(i.script, Some(ScriptSpec::File(_))));
        let i = parse("mod b; script { head_search } library = \"l.pfl\";").unwrap();
        assert!(i.errors.is_empty());
        assert!(matches!(i.library, Some(LibrarySpec::File(_))));
        let i = parse("mod c; library { resource head } script { x }").unwrap();
        assert!(i.errors.is_empty());
        assert!(matches!(i.library, Some(LibrarySpec::Inline(_))));
        assert!(matches!(i.script, Some(ScriptSpec::Inline(_))));
    }

    #[test]
    fn mistakes_are_all_reported() {
        let i = parse("mod a; libary = pepper; file = \"x.pf\"; file = \"y.pf\";").unwrap();
        let msgs: Vec<String> = i.errors.iter().map(|e| e.to_string()).collect();
        assert_eq!(msgs.len(), 2, "{msgs:?}");
        assert!(msgs[0].contains("did you mean `library`"));
        assert!(msgs[1].contains("given twice"));
        let i = parse("mod a; file = \"x.pf\";").unwrap();
        assert!(i.errors[0].to_string().contains("missing the library"));
        assert!(parse("library = pepper;").is_err());
    }
}
