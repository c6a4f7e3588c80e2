//! The Playful language, as one ordinary library shared by the Rust code
//! generator (`playful-rustgen`, behind the `playful!` macro and the
//! `codegen` command), the LRPD learner and the simulator.
//!
//! ```text
//! text ──lexer──▶ tokens ──parser──▶ ast::Script ──check(Library)──▶ ir::Program
//!                                       │                              ├─▶ interp (reference interpreter)
//!                                       │                              ├─▶ btcpp (BehaviorTree.CPP XML)
//!                                       └──printer (canonical text)    └─▶ playful-rustgen (Rust tokens)
//! ```

//! The public API is the model (`ast`, `ir`, `library`), the exporters
//! and host tools (`btcpp`, `trace`) and the re-exports below; the front
//! end's stages (lexer, parser, checker, printer, interpreter, diagnostics)
//! are private modules.

pub mod ast;
pub mod btcpp;
pub mod ir;
pub mod library;
pub mod trace;

mod check;
mod diag;
mod interp;
mod lexer;
mod parser;
mod printer;
mod span;
mod suggest;

pub use check::{check, MAX_AMBIGUITIES, MAX_BRANCH_DEPTH, MAX_NODES};
pub use diag::{render_all, Diagnostic};
pub use interp::{command_of, Command, Interpreter, SimpleWorld, Step, World};
pub use ir::Program;
pub use lexer::Keyword;
pub use library::Library;
pub use parser::{parse, parse_condition, MAX_NESTING};
pub use printer::{condition as print_condition, print, print_spanned};
pub use span::{Source, Span};
pub use suggest::closest;

/// Parses and checks `text` against `library`; on failure returns every
/// error rendered rustc-style against `name`.
pub fn compile_str(name: &str, text: &str, library: &Library) -> Result<Program, String> {
    compile_script(name, text, library).map(|(_, program)| program)
}

/// [`compile_str`], keeping the parsed script too (the checked program
/// keeps no copy of it): for its canonical print or its length as written.
pub fn compile_script(
    name: &str,
    text: &str,
    library: &Library,
) -> Result<(ast::Script, Program), String> {
    let source = Source::new(name, text);
    let script = parse(text).map_err(|d| diag::render_all(&d, &source))?;
    let program = check(&script, library).map_err(|d| diag::render_all(&d, &source))?;
    Ok((script, program))
}

/// Parses and checks `text`, returning the raw diagnostics.
pub fn compile_diagnostics(text: &str, library: &Library) -> Result<Program, Vec<Diagnostic>> {
    let script = parse(text)?;
    check(&script, library)
}
