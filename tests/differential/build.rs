//! Generates the differential test's modules: random well-formed Playful
//! scripts (a seeded RNG over the Pepper library and a small custom library
//! with evaluations and parameters), kept when the checker accepts them, each
//! compiled by `playful_rustgen` into `pub mod mK { ... }`, plus the glue
//! that lets the test drive each module against the reference interpreter.
//!
//! `PLAYFUL_DIFF_SCRIPTS` (default 500) sets how many scripts,
//! `PLAYFUL_DIFF_SCRIPT_SEED` (default below) the seed they are drawn from.

use std::fmt::Write as _;
use std::path::PathBuf;

use playful::library::{Library, Literal};

#[path = "gen.rs"]
mod gen;
use gen::DEFAULT_SEED;
use playful_rustgen::{self as rustgen, Options, ScriptSource};

/// A Rust identifier for a Playful name, as the generator spells it.
fn ident(name: &str) -> String {
    const RAW: &[&str] = &[
        "as", "break", "const", "continue", "else", "enum", "extern", "false", "fn", "for", "if",
        "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return",
        "static", "struct", "trait", "true", "type", "unsafe", "use", "where", "while", "async",
        "await", "dyn", "abstract", "become", "box", "do", "final", "macro", "override", "priv",
        "typeof", "unsized", "virtual", "yield", "try", "gen",
    ];
    if RAW.contains(&name) {
        format!("r#{name}")
    } else {
        name.to_string()
    }
}

fn arg_type(l: &Literal) -> &'static str {
    match l {
        Literal::Number(_) => "f64",
        Literal::Bool(_) => "bool",
        Literal::Str(_) => "&str",
        Literal::List(_) => "&[f64]",
    }
}

fn arg_value(l: &Literal, name: &str) -> String {
    match l {
        Literal::Number(_) => format!("Arg::N({name})"),
        Literal::Bool(_) => format!("Arg::B({name})"),
        Literal::Str(_) => format!("Arg::S({name})"),
        Literal::List(_) => format!("Arg::L({name})"),
    }
}

/// `impl World for TestWorld` and `impl Compiled for Behavior` for module `m`
/// compiled against `lib`, reading what `program` uses.
fn glue(m: &str, lib: &Library, program: &playful::Program) -> String {
    let mut used_f = vec![false; lib.features.len()];
    let mut used_e = vec![false; lib.evaluations.len()];
    for c in program.conditions() {
        c.for_each_feature(&mut |f| used_f[f] = true);
        c.for_each_eval(&mut |e, _, _| used_e[e] = true);
    }
    let mut s = String::new();
    let _ = writeln!(s, "impl {m}::World for TestWorld {{");
    for (f, d) in lib.features.iter().enumerate() {
        if used_f[f] {
            let _ = writeln!(
                s,
                "fn {}(&self) -> f64 {{ self.feature({f}) }}",
                ident(&d.name)
            );
        }
    }
    for (e, d) in lib.evaluations.iter().enumerate() {
        if !used_e[e] {
            continue;
        }
        let mut params = String::new();
        let mut args = Vec::new();
        let target = if d.targeted {
            params.push_str(&format!(", target: {m}::Target"));
            "Some(target.index())"
        } else {
            "None"
        };
        for p in &d.params {
            let id = ident(&p.name);
            params.push_str(&format!(", {id}: {}", arg_type(&p.default)));
            args.push(arg_value(&p.default, &id));
        }
        let _ = writeln!(
            s,
            "fn {}(&self{params}) -> bool {{ self.eval({e}, {target}, &[{}]) }}",
            ident(&d.name),
            args.join(", ")
        );
    }
    let _ = writeln!(s, "}}");
    let _ = writeln!(s, "impl Compiled for {m}::Behavior {{");
    let _ = writeln!(s, "fn step(&mut self, w: &TestWorld, o: &mut Observed) {{");
    let _ = writeln!(s, "let s = self.tick(w);");
    let _ = writeln!(s, "{m}_record(&s, o);\n}}");
    let _ = writeln!(
        s,
        "fn step_traced(&mut self, w: &TestWorld, o: &mut Observed, rec: &mut Recorder) {{"
    );
    let _ = writeln!(s, "let s = self.tick_traced(w, rec);");
    let _ = writeln!(s, "{m}_record(&s, o);\n}}");
    let _ = writeln!(
        s,
        "fn reset(&mut self) {{ {m}::Behavior::reset(self) }}\n}}"
    );
    let _ = writeln!(s, "fn {m}_record(s: &{m}::Step, o: &mut Observed) {{");
    for (r, d) in lib.resources.iter().enumerate() {
        let f = ident(&d.name);
        let _ = writeln!(
            s,
            "o.resource({r}, s.commands.{f}.as_ref().map(|c| c as &dyn core::fmt::Debug), s.started.{f}.as_ref().map(|c| c as &dyn core::fmt::Debug), s.stopped.{f}.as_ref().map(|c| c as &dyn core::fmt::Debug));"
        );
    }
    for (k, sd) in lib.sensors.iter().enumerate() {
        for &t in &sd.feeds {
            let field = if sd.feeds.len() == 1 {
                ident(&sd.name)
            } else {
                ident(&format!("{}_{}", sd.name, lib.targets[t].name))
            };
            let _ = writeln!(s, "if s.sensors.{field} {{ o.sensor({k}, {t}); }}");
        }
    }
    let _ = writeln!(s, "}}");
    s
}

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=custom.pfl");
    println!("cargo:rerun-if-changed=gen.rs");
    println!("cargo:rerun-if-env-changed=PLAYFUL_DIFF_SCRIPTS");
    println!("cargo:rerun-if-env-changed=PLAYFUL_DIFF_SCRIPT_SEED");
    let count: usize = std::env::var("PLAYFUL_DIFF_SCRIPTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(500);
    let seed: u64 = std::env::var("PLAYFUL_DIFF_SCRIPT_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(DEFAULT_SEED);
    let libs = gen::libraries();
    let mut modules = String::new();
    let mut cases = String::new();
    let mut dispatch = String::new();
    let mut fold_modules = 0usize;
    for (accepted, (which, text, program)) in gen::cases(count, seed, &libs).into_iter().enumerate()
    {
        let lib = &libs[which];
        let m = format!("m{accepted}");
        let tokens = rustgen::generate(
            &program,
            &Options {
                script: Some(ScriptSource::Text(text.clone())),
                ..Options::default()
            },
        );
        let code = tokens.to_string();
        if code.contains("__playful_pick") {
            fold_modules += 1;
        }
        let _ = writeln!(modules, "pub mod {m} {{ {code} }}");
        let _ = writeln!(modules, "{}", glue(&m, lib, &program));
        let _ = writeln!(cases, "Case {{ library: {which}, script: {text:?} }},");
        let _ = writeln!(
            dispatch,
            "{accepted} => Some(Box::new({m}::Behavior::new())),"
        );
    }
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR"));
    std::fs::write(out.join("modules.rs"), modules).expect("write modules.rs");
    let glue = format!(
        "/// The scripts, in module order.\npub const CASES: &[Case] = &[\n{cases}];\n\
         /// How many modules use the run-time priority fold.\npub const FOLD_MODULES: usize = {fold_modules};\n\
         /// The scripts' seed.\npub const SCRIPT_SEED: u64 = {seed};\n\
         /// A fresh compiled behavior for case `k`.\npub fn compiled(k: usize) -> Option<Box<dyn Compiled>> {{\nmatch k {{\n{dispatch}_ => None,\n}}\n}}\n"
    );
    std::fs::write(out.join("cases.rs"), glue).expect("write cases.rs");
}
