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

pub mod ast;
pub mod btcpp;
pub mod check;
pub mod diag;
pub mod interp;
pub mod ir;
pub mod lexer;
pub mod library;
pub mod parser;
pub mod printer;
pub mod span;
pub mod suggest;
pub mod trace;

pub use check::check;
pub use diag::Diagnostic;
pub use interp::{Interpreter, Step, World};
pub use ir::Program;
pub use library::Library;
pub use parser::parse;
pub use printer::print;
pub use span::{Source, Span};

/// Parses and checks `text` against `library`; on failure returns every
/// error rendered rustc-style against `name`.
pub fn compile_str(name: &str, text: &str, library: &Library) -> Result<Program, String> {
    let source = Source::new(name, text);
    let script = parse(text).map_err(|d| diag::render_all(&d, &source))?;
    check(&script, library).map_err(|d| diag::render_all(&d, &source))
}

/// Parses and checks `text`, returning the raw diagnostics.
pub fn compile_diagnostics(text: &str, library: &Library) -> Result<Program, Vec<Diagnostic>> {
    let script = parse(text)?;
    check(&script, library)
}
