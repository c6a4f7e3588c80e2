//! `playful!`: compiles a Playful script at build time into a typed,
//! allocation-free Rust module. A thin shell: it reads the macro's settings,
//! loads the script and the library, runs the shared front end
//! (`playful::parse`, `playful::check`) and hands the checked tree to
//! `playful_rustgen`, which also serves the `codegen` command.
//!
//! Depend on this crate and import the macro with
//! `use playful_macro::playful;`. The generated code uses nothing but
//! `::core`, so the crate using it may be `#![no_std]`.

mod inline;
mod input;
mod report;

use std::path::PathBuf;

use playful::{Library, Source};
use playful_rustgen::{self as rustgen, Options, ScriptSource};
use proc_macro2::TokenStream;
use quote::quote;

use input::{Input, LibrarySpec, ScriptSpec};
use report::Origin;

/// Compiles a Playful script into a Rust module.
///
/// ```text
/// playful! {
///     [#[attributes]] [pub] mod NAME;
///     library = pepper;                   // the built-in Pepper library, or
///     library = "path/to/robot.pfl";      // a library file of your robot, or
///     library { resource head ... }       // its declarations written inline
///     file = "path/to/script.pf";         // a script file, or
///     script { ... }                      // the script written inline
/// }
/// ```
///
/// Paths are relative to `CARGO_MANIFEST_DIR` (the directory of the crate's
/// `Cargo.toml`). A script file is used as the learner wrote it, and the
/// expansion includes it (and the library file) with `include_str!` /
/// `include_bytes!`, so editing it rebuilds the crate.
///
/// An inline script keeps its layout: the macro rebuilds the text from each
/// token's line and column, so branch bodies are indented as in any `.pf`
/// file. Inside `script { ... }`, write comments with `//` (Rust's tokenizer
/// runs first).
///
/// The expansion's `Behavior::tick_traced` names the `no_std` tracing
/// runtime as `::playful_trace`: a crate using `playful!` also depends on
/// `playful-trace`.
///
/// # Examples
///
/// The paper's Listing 1, inline, against a library file:
///
/// ```
/// use playful_macro::playful;
///
/// playful! {
///     mod grasp;
///     library = "../examples/libraries/grasping.pfl";
///     script {
///         ball_detection | out=ball
///         head_search, priority of 1
///         targeting ball: look_at, whenever seen, priority of 2
///         targeting ball: grasp, whenever close
///     }
/// }
///
/// struct Robot { ball_seen: bool, ball_near: bool }
///
/// impl grasp::World for Robot {
///     fn seen(&self, _target: grasp::Target) -> bool { self.ball_seen }
///     fn close(&self, _target: grasp::Target, _threshold: f64) -> bool { self.ball_near }
/// }
///
/// let mut behavior = grasp::Behavior::new();
/// let step = behavior.tick(&Robot { ball_seen: true, ball_near: false });
/// assert_eq!(step.commands.head, Some(grasp::Head::LookAt { target: grasp::Target::Ball }));
/// assert!(step.sensors.ball_detection);
/// assert_eq!(step.started.head, step.commands.head);
/// ```
///
/// The paper's Listing 2 from its file, against the built-in Pepper library:
///
/// ```
/// use playful_macro::playful;
///
/// playful! {
///     pub mod listing2;
///     library = pepper;
///     file = "../examples/scripts/listing2.pf";
/// }
///
/// struct Visitor { distance: f64 }
/// impl listing2::World for Visitor {
///     fn d(&self) -> f64 { self.distance }
/// }
///
/// let mut behavior = listing2::Behavior::new();
/// let step = behavior.tick(&Visitor { distance: 3.0 });
/// use listing2::{Arm, Target, WheelsTranslation};
/// assert_eq!(step.commands.arm, Some(Arm::Waving));
/// assert_eq!(
///     step.commands.wheels_translation,
///     Some(WheelsTranslation::GoToward { target: Target::Intercept })
/// );
/// ```
///
/// # The generated module
///
/// `Target` (every library target), one enum per resource with all its
/// primitives (`WheelsTranslation::GoToward { target }`, parameters as typed
/// fields), `Commands` (one `Option` per resource), `Sensors`, `Step`
/// (`commands`, `started`, `stopped`, `sensors`), the `World` trait (one
/// method per feature and evaluation the script uses), the `NODES` table
/// and `Behavior` (`const fn new()`, `tick(&mut self, &impl World) ->
/// Step`). See `playful_rustgen` for the details and the exact semantics.
///
/// # Errors
///
/// Every error of the script is a compile error at the offending token
/// (for a file, at the path, with `FILE:LINE:COL` and the source line),
/// all at once. The module is still emitted, as a stub with the library's
/// types, so code using it does not fail with follow-on errors.
#[proc_macro]
pub fn playful(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    expand(input.into()).into()
}

/// A script loaded from the macro's settings, with where it came from.
enum Loaded {
    Inline(inline::Rebuilt),
    File {
        lit: syn::LitStr,
        source: Source,
        path: PathBuf,
    },
}

fn manifest_dir() -> PathBuf {
    std::env::var_os("CARGO_MANIFEST_DIR")
        .map(PathBuf::from)
        .unwrap_or_default()
}

fn read(lit: &syn::LitStr, what: &str) -> Result<(PathBuf, String), syn::Error> {
    let rel = lit.value();
    let path = manifest_dir().join(&rel);
    std::fs::read_to_string(&path)
        .map(|text| (path, text))
        .map_err(|e| {
            syn::Error::new(
                lit.span(),
                format!(
                    "cannot read {what} `{rel}`: {e}\nnote: the path is relative to CARGO_MANIFEST_DIR (the directory of the crate's Cargo.toml)"
                ),
            )
        })
}

fn load_library(
    spec: &LibrarySpec,
    errors: &mut Vec<syn::Error>,
) -> Option<(Library, Option<PathBuf>)> {
    match spec {
        LibrarySpec::Builtin(id) => {
            let name = id.to_string();
            if name == "pepper" {
                Some((Library::pepper(), None))
            } else {
                let help = match playful::closest(&name, ["pepper"]) {
                    Some(s) => format!("did you mean `{s}`?"),
                    None => "the built-in library is `pepper`; for your own robot, give its library file: `library = \"robot.pfl\";`".to_string(),
                };
                errors.push(syn::Error::new(
                    id.span(),
                    format!("unknown built-in library `{name}`\nhelp: {help}"),
                ));
                None
            }
        }
        LibrarySpec::Inline(group) => {
            let r = match inline::rebuild(group) {
                Ok(r) => r,
                Err(msg) => {
                    errors.push(syn::Error::new(group.span_open(), msg));
                    return None;
                }
            };
            match Library::parse(&r.text) {
                Ok(lib) => Some((lib, None)),
                Err(ds) => {
                    errors.extend(report::errors(&ds, &Origin::Inline(&r)));
                    None
                }
            }
        }
        LibrarySpec::File(lit) => match read(lit, "library file") {
            Ok((path, text)) => match Library::parse(&text) {
                Ok(lib) => Some((lib, Some(path))),
                Err(ds) => {
                    let source = Source::new(lit.value(), text);
                    errors.extend(report::errors(
                        &ds,
                        &Origin::File {
                            lit,
                            source: &source,
                        },
                    ));
                    None
                }
            },
            Err(e) => {
                errors.push(e);
                None
            }
        },
    }
}

fn load_script(spec: &ScriptSpec, errors: &mut Vec<syn::Error>) -> Option<Loaded> {
    match spec {
        ScriptSpec::Inline(group) => match inline::rebuild(group) {
            Ok(r) => Some(Loaded::Inline(r)),
            Err(msg) => {
                errors.push(syn::Error::new(group.span_open(), msg));
                None
            }
        },
        ScriptSpec::File(lit) => match read(lit, "script file") {
            Ok((path, text)) => Some(Loaded::File {
                lit: lit.clone(),
                source: Source::new(lit.value(), text),
                path,
            }),
            Err(e) => {
                errors.push(e);
                None
            }
        },
    }
}

fn expand(tokens: TokenStream) -> TokenStream {
    let input: Input = match syn::parse2(tokens) {
        Ok(i) => i,
        Err(e) => return e.to_compile_error(),
    };
    let mut errors = input.errors.clone();
    let library = input
        .library
        .as_ref()
        .and_then(|l| load_library(l, &mut errors));
    let script = input
        .script
        .as_ref()
        .and_then(|s| load_script(s, &mut errors));

    let mut track: Vec<PathBuf> = Vec::new();
    if let Some((_, Some(p))) = &library {
        track.push(p.clone());
    }
    let mut body = None;
    if let (Some((lib, _)), Some(loaded)) = (&library, &script) {
        let (text, origin, script_source) = match loaded {
            Loaded::Inline(r) => (
                r.text.as_str(),
                Origin::Inline(r),
                ScriptSource::Text(r.text.clone()),
            ),
            Loaded::File { lit, source, path } => (
                source.text.as_str(),
                Origin::File { lit, source },
                ScriptSource::File(path.clone()),
            ),
        };
        match playful::compile_diagnostics(text, lib) {
            Ok(program) if errors.is_empty() => {
                let map = |s: playful::Span| origin.span(s);
                let options = Options {
                    header: None,
                    script: Some(script_source),
                    track: track.clone(),
                    spans: Some(&map),
                };
                body = Some(rustgen::generate(&program, &options));
            }
            Ok(_) => {}
            Err(ds) => errors.extend(report::errors(&ds, &origin)),
        }
    }
    let body = match body {
        Some(b) => b,
        None => {
            // Keep tracking the files, so fixing them rebuilds the crate.
            if let Some(Loaded::File { path, .. }) = &script {
                track.push(path.clone());
            }
            let options = Options {
                track,
                ..Options::default()
            };
            match &library {
                Some((lib, _)) => rustgen::stub(lib, &options),
                None => rustgen::stub(&Library::default(), &options),
            }
        }
    };
    let Input {
        attrs, vis, name, ..
    } = &input;
    let has_doc = attrs.iter().any(|a| a.path().is_ident("doc"));
    let doc = if has_doc {
        quote!()
    } else {
        let what = match &input.script {
            Some(ScriptSpec::File(l)) => format!(" The behavior compiled from `{}`.", l.value()),
            _ => " The behavior compiled from an inline Playful script.".to_string(),
        };
        quote!(#[doc = #what])
    };
    let errors = errors.iter().map(syn::Error::to_compile_error);
    quote! {
        #(#errors)*
        #doc
        #(#attrs)*
        #vis mod #name { #body }
    }
}
