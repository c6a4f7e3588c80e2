//! The Rust code generator: a checked [`Program`] to the tokens of one
//! self-contained Rust module — statically typed, allocation-free, only
//! `::core` paths, ready for `#![no_std]` firmware. The `playful!` macro
//! (crate `playful-macro`) expands to it, and the `codegen` command writes
//! the very same tokens to a file (through `prettyplease`).
//!
//! # The generated module
//!
//! For the paper's Listing 2 against the Pepper library (abridged):
//!
//! ```text
//! pub const SCRIPT: &str = "...";                  // the script compiled
//! pub enum Target { Visitor, Stand, Intercept }    // every library target
//! pub enum WheelsRotation { TurnToward { target: Target }, TurnStop }
//! pub enum WheelsTranslation { GoToward { target: Target }, GoStop }
//! pub enum Head { LookAt { target: Target } }
//! pub enum Arm { PointToward { target: Target }, Waving, ArmFreeze }
//! pub struct Commands { pub wheels_rotation: Option<WheelsRotation>, ..., pub arm: Option<Arm> }
//! pub struct Sensors { pub human_detection: bool, pub odometry_stand: bool, pub odometry_intercept: bool }
//! pub struct Step { pub commands: Commands, pub started: Commands, pub stopped: Commands, pub sensors: Sensors }
//! pub trait World { fn d(&self) -> f64; }           // one method per feature / evaluation used
//! pub struct Node { pub name: &'static str, pub target: Option<Target>, pub parent: Option<usize>, pub line: u32, pub column: u32 }
//! pub const NODES: &[Node] = &[...];               // the expanded tree, depth-first
//! pub struct Behavior { .. }
//! impl Behavior {
//!     pub const fn new() -> Behavior;
//!     pub fn tick<W: World + ?Sized>(&mut self, world: &W) -> Step;
//!     pub const fn commands(&self) -> &Commands;
//!     pub fn reset(&mut self);
//! }
//! ```
//!
//! * Every resource has an enum of **all** its library primitives (not only
//!   the ones the script uses), so the robot's driver code keeps compiling
//!   when a re-learned script uses a different subset. A targeted
//!   primitive's variant carries `target: Target`; parameters become typed
//!   fields (`f64`, `bool`, `&'static str`, `&'static [f64]`).
//! * The `World` trait has one method per feature (`fn d(&self) -> f64`) and
//!   per evaluation (`fn close(&self, target: Target, threshold: f64) ->
//!   bool`) the script actually uses. Each declaration carries the span of
//!   the script's first use of the name, so a missing or mistyped method is
//!   reported at the script's identifier.
//! * `Sensors` has one `bool` per (sensor, fed target): named after the
//!   sensor when it feeds one target, `sensor_target` otherwise.
//! * Names: types and variants are `CamelCase` (`go_toward` -> `GoToward`),
//!   fields and methods keep the Playful name (raw identifiers for Rust
//!   keywords); a collision gets a suffix (a resource `step` becomes the
//!   enum `StepResource`).
//!
//! # The tick
//!
//! [`playful::Interpreter`] is the contract and the generated `tick` reproduces it
//! exactly, as straight-line code:
//!
//! * each feature is read once; each node's activation is a `bool` local
//!   (`parent && condition && priority >= 0`), constants folded at build
//!   time;
//! * conditions use the interpreter's holds/fails duality: `not c` compiles
//!   to "c definitely fails" (`d > 2` becomes `d <= 2`, an interval its
//!   outside), so a comparison on NaN is false whichever way it is negated,
//!   with no extra state;
//! * when every priority on a resource's candidates is a constant and the
//!   interpreter's rule (priority paths root first, ties to the earlier node)
//!   orders them totally, the winner order is resolved here and the resource
//!   becomes an `if / else if` chain; otherwise the tick folds the
//!   candidates in declaration order with the interpreter's path comparison
//!   (paths padded with NaN, which compares as "no difference");
//! * a resource whose command differs from the previous tick's reports the
//!   old one as stopped and the new one as started.
//!
//! No heap, no `dyn`, no maps, no string comparisons, no indexing, no
//! panicking path.
//!
//! # Writing the module to a file
//!
//! The tokens start with inner attributes (the header doc and the lints the
//! generated code is exempt from), so the file must be a module of its own
//! (`mod behavior;` or `#[path = "..."] mod behavior;`), not `include!`d.
//!
//! ```
//! use playful_rustgen::{generate, Options};
//!
//! let text = "waving, whenever d in [2.9, 4.6]\narm_freeze, whenever d > 4.7\n";
//! let program = playful::compile_str("script.pf", text, &playful::Library::pepper()).unwrap();
//! let tokens = generate(
//!     &program,
//!     &Options { header: Some("Generated from script.pf.".into()), ..Options::default() },
//! );
//! let code = tokens.to_string();
//! assert!(code.starts_with("# ! [doc = \" Generated from script.pf.\"]"));
//! assert!(code.contains("pub struct Behavior"));
//! ```

mod names;
mod shapes;
mod tick;

use std::path::PathBuf;

use proc_macro2::TokenStream;
use quote::quote;

use playful::ir::Program;
use playful::library::{Library, Literal};
use playful::Command;
use playful::Span;

use names::Names;

/// Where the module's `SCRIPT` constant comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum ScriptSource {
    /// The text itself, as a string literal.
    Text(String),
    /// `include_str!` of this absolute path: the crate is rebuilt when the
    /// file changes.
    File(PathBuf),
}

/// How to generate a module.
#[derive(Default)]
pub struct Options<'a> {
    /// Lines of a header comment, emitted as the module's inner doc
    /// (`//! ...` once pretty-printed). Only valid where inner attributes
    /// are: a file used as a module, or the inside of `mod x { ... }`.
    pub header: Option<String>,
    /// The `SCRIPT` constant: the script the program was checked from
    /// (e.g. [`ScriptSource::Text`] of `playful::print(&script)`, its
    /// canonical print); `None`: the module has no `SCRIPT` constant (the
    /// checked program keeps no copy of the script it came from).
    pub script: Option<ScriptSource>,
    /// Further files the module depends on (e.g. a library file), tracked
    /// with `include_bytes!` so editing them rebuilds the crate.
    pub track: Vec<PathBuf>,
    /// Maps a script span to a token span, so rustc reports problems with
    /// the generated code (a missing `World` method, ...) at the script's
    /// identifier. By default every token has the call-site span.
    pub spans: Option<&'a dyn Fn(Span) -> proc_macro2::Span>,
}

impl Options<'_> {
    fn span(&self, s: Span) -> proc_macro2::Span {
        match self.spans {
            Some(f) => f(s),
            None => proc_macro2::Span::call_site(),
        }
    }
}

impl std::fmt::Debug for Options<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Options")
            .field("header", &self.header)
            .field("script", &self.script)
            .field("track", &self.track)
            .field("spans", &self.spans.map(|_| "fn"))
            .finish()
    }
}

/// The module generated for `program`: its items (preceded by the header
/// and the module's inner attributes), to be placed in `mod NAME { ... }` or
/// written as a file.
pub fn generate(program: &Program, options: &Options) -> TokenStream {
    let names = Names::new(&program.library);
    let prelude = prelude(options);
    let script = script_const(options);
    let shapes = shapes::library_items(&program.library, &names);
    let world = shapes::world_trait(Some(program), &program.library, &names, options);
    let nodes = shapes::node_table(program, &names);
    let behavior = tick::behavior(program, &names, options);
    quote! {
        #prelude
        #script
        #shapes
        #world
        #nodes
        #behavior
    }
}

/// A stand-in module for a script that failed to compile: the library's
/// types, a `World` trait whose every method (one per library feature and
/// evaluation) has a default body, and a `Behavior` that commands nothing.
/// The `playful!` macro emits it beside its errors so that code using the
/// module does not fail with a cascade of "cannot find" errors.
pub fn stub(library: &Library, options: &Options) -> TokenStream {
    let names = Names::new(library);
    let prelude = prelude(options);
    let shapes = shapes::library_items(library, &names);
    let world = shapes::world_trait(None, library, &names, options);
    let nodes = shapes::empty_node_table();
    let behavior = tick::stub_behavior(library, &names);
    quote! {
        #prelude
        /// The script (it failed to compile).
        pub const SCRIPT: &str = "";
        #shapes
        #world
        #nodes
        #behavior
    }
}

/// How a command of the interpreter prints as the generated module's value
/// (its `{:?}`): `TurnToward { target: Visitor }`, `Waving`,
/// `Grasp { target: Ball, speed: 0.2 }`. Lets host tools and tests compare
/// compiled and interpreted runs.
pub fn command_debug(program: &Program, command: &Command) -> String {
    let names = Names::new(&program.library);
    let lib = &program.library;
    let Some(motor) = lib.motors.get(command.motor) else {
        return String::new();
    };
    let variant = names
        .motors
        .get(command.motor)
        .map(|n| n.plain.clone())
        .unwrap_or_default();
    let mut fields: Vec<String> = Vec::new();
    if motor.targeted {
        if let Some(t) = command.target.and_then(|t| names.targets.get(t)) {
            fields.push(format!("target: {}", t.plain));
        }
    }
    let args = program.arg_sets.get(command.args);
    let params = names.motor_params.get(command.motor);
    for (i, p) in motor.params.iter().enumerate() {
        let value = args
            .and_then(|a| a.iter().find(|(n, _)| *n == p.name))
            .map(|(_, v)| v)
            .unwrap_or(&p.default);
        let field = params
            .and_then(|f| f.get(i))
            .map(|n| n.plain.clone())
            .unwrap_or_default();
        fields.push(format!("{field}: {}", literal_debug(value)));
    }
    if fields.is_empty() {
        variant
    } else {
        format!("{variant} {{ {} }}", fields.join(", "))
    }
}

fn literal_debug(l: &Literal) -> String {
    match l {
        Literal::Number(v) => format!("{v:?}"),
        Literal::Bool(b) => format!("{b:?}"),
        Literal::Str(s) => format!("{:?}", s.as_str()),
        Literal::List(v) => format!("{:?}", v.as_slice()),
    }
}

/// The header doc, the lints the generated code is exempt from, and the
/// `include_bytes!` of tracked files.
fn prelude(options: &Options) -> TokenStream {
    let header = options.header.iter().flat_map(|h| h.lines()).map(|line| {
        let line = format!(" {line}");
        quote!(#![doc = #line])
    });
    let track = options.track.iter().map(|p| {
        let p = p.to_string_lossy().into_owned();
        quote!(
            const _: &[u8] = ::core::include_bytes!(#p);
        )
    });
    quote! {
        #(#header)*
        #![allow(
            dead_code,
            unused,
            unused_results,
            unused_qualifications,
            unused_doc_comments,
            unreachable_pub,
            missing_docs,
            missing_copy_implementations,
            trivial_casts,
            trivial_numeric_casts,
            non_camel_case_types,
            non_snake_case,
            non_upper_case_globals,
            clippy::all,
            clippy::pedantic,
            clippy::nursery
        )]
        #(#track)*
    }
}

fn script_const(options: &Options) -> TokenStream {
    match &options.script {
        Some(ScriptSource::File(p)) => {
            let p = p.to_string_lossy().into_owned();
            quote! {
                /// The script this module was compiled from.
                pub const SCRIPT: &str = ::core::include_str!(#p);
            }
        }
        Some(ScriptSource::Text(t)) => quote! {
            /// The script this module was compiled from.
            pub const SCRIPT: &str = #t;
        },
        None => TokenStream::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use playful::Command;

    const LISTING2: &str = include_str!("../../examples/scripts/listing2.pf");

    fn code(script: &str, lib: &Library) -> String {
        let p = playful::compile_str("test.pf", script, lib).expect("checks");
        generate(&p, &Options::default()).to_string()
    }

    #[test]
    fn the_script_constant_is_the_text_given() {
        let p = playful::compile_str("test.pf", LISTING2, &Library::pepper()).expect("checks");
        let with = generate(
            &p,
            &Options {
                script: Some(ScriptSource::Text("go_stop\n".into())),
                ..Options::default()
            },
        )
        .to_string();
        assert!(
            with.contains("pub const SCRIPT : & str = \"go_stop\\n\""),
            "{with}"
        );
        let without = generate(&p, &Options::default()).to_string();
        assert!(!without.contains("SCRIPT"), "{without}");
    }

    #[test]
    fn listing2_is_straight_line_core_only_code() {
        let c = code(LISTING2, &Library::pepper());
        // Static priorities in a total order: `if` chains, no run-time fold.
        assert!(!c.contains("__playful_pick"), "{c}");
        assert!(c.contains(
            "pub trait World { # [doc = \" distance from the visitor to the stand, metres\"]"
        ));
        assert!(c.contains("fn d (& self) -> f64 ;"), "{c}");
        for banned in [
            "std ::", "alloc ::", "Box", "Vec", "dyn ", "unwrap", "expect", "panic", "String",
        ] {
            assert!(!c.contains(banned), "generated code mentions `{banned}`");
        }
        // NaN-safe negation: `not d > 2` is `d <= 2`, never `!(d > 2)`.
        let c = code("waving, whenever not d > 2.0\n", &Library::pepper());
        assert!(c.contains("(f0_d <= 2f64)"), "{c}");
        let c = code("waving, whenever not d in [1.0, 2.0]\n", &Library::pepper());
        assert!(c.contains("(f0_d < 1f64 || f0_d > 2f64)"), "{c}");
    }

    #[test]
    fn conditional_priorities_use_the_run_time_fold() {
        let c = code(
            "waving, whenever d > 1.0, priority of 2 if d > 3.0, priority of 1\narm_freeze, whenever d < 5.0, priority of 1.5\n",
            &Library::pepper(),
        );
        assert!(c.contains("__playful_pick"), "{c}");
        assert!(c.contains("NEG_INFINITY"), "{c}");
    }

    #[test]
    fn a_cyclic_tie_order_falls_back_to_the_fold() {
        // Paths [1,2], [1] and [1,3] (declaration order): the prefix rule
        // ties the first two and the last two, but [1,3] beats [1,2], so no
        // fixed order reproduces the interpreter; the fold does.
        let lib = Library::parse("resource r\nmotor x on r | k=0.0\nevaluation e\nevaluation f\n")
            .expect("library");
        let script = "B1\nx, whenever e | k=1.0\nB2\n\nB1:\n    x, whenever f, priority of 2 | k=2.0\n\nB2:\n    x, priority of 3 | k=3.0\n";
        let c = code(script, &lib);
        assert!(c.contains("__playful_pick"), "{c}");
        // Without the middle statement the order is total again.
        let script = "B1\nB2\n\nB1:\n    x, whenever f, priority of 2 | k=2.0\n\nB2:\n    x, priority of 3 | k=3.0\n";
        let c = code(script, &lib);
        assert!(!c.contains("__playful_pick"), "{c}");
    }

    #[test]
    fn the_stub_declares_every_library_method_with_a_default() {
        let lib = Library::parse(
            "resource r\ntarget t\nmotor x on r targeted\nevaluation e targeted | k=1.0 ; s=\"a\"\nfeature type\n",
        )
        .expect("library");
        let c = stub(&lib, &Options::default()).to_string();
        assert!(
            c.contains("fn r#type (& self) -> f64 { :: core :: primitive :: f64 :: NAN }"),
            "{c}"
        );
        assert!(
            c.contains("fn e (& self , target : Target , k : f64 , s : & str) -> bool { false }"),
            "{c}"
        );
        assert!(c.contains("X { target : Target"), "{c}");
        assert!(c.contains("pub const NODES : & [Node] = & [] ;"), "{c}");
    }

    #[test]
    fn commands_print_as_the_generated_values() {
        let lib = Library::parse(
            "resource arm\ntarget ball\nmotor grasp on arm targeted | speed=0.2 ; path=[1.0, 2.5] ; how=\"soft\"\nmotor rest on arm\n",
        )
        .expect("library");
        let p = playful::compile_str("t.pf", "targeting ball: grasp | speed=-0.5\n", &lib)
            .expect("checks");
        let cmd = playful::command_of(&p, 0).expect("a motor node");
        assert_eq!(
            command_debug(&p, &cmd),
            "Grasp { target: Ball, speed: -0.5, path: [1.0, 2.5], how: \"soft\" }"
        );
        let rest = Command {
            motor: 1,
            target: None,
            args: 0,
        };
        assert_eq!(command_debug(&p, &rest), "Rest");
        let c = generate(&p, &Options::default()).to_string();
        assert!(c.contains("speed : - 0.5f64"), "{c}");
    }
}
