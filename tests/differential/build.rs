//! Generates the differential test's modules: random well-formed Playful
//! scripts (a seeded RNG over the Pepper library and a small custom library
//! with evaluations and parameters), kept when the checker accepts them, each
//! compiled by `playful::rustgen` into `pub mod mK { ... }`, plus the glue
//! that lets the test drive each module against the reference interpreter.
//!
//! `PLAYFUL_DIFF_SCRIPTS` (default 500) sets how many scripts,
//! `PLAYFUL_DIFF_SCRIPT_SEED` (default below) the seed they are drawn from.

use std::fmt::Write as _;
use std::path::PathBuf;

use playful::library::{Library, Literal};
use playful::rustgen::{self, Options, ScriptSource};

/// The custom library: several resources, targets and sensors feeding more
/// than one target, parameters of every type, targeted and untargeted
/// evaluations with parameters, and names that are Rust keywords.
const CUSTOM: &str = include_str!("custom.pfl");

const DEFAULT_SEED: u64 = 0x5EED_2024_0BEE_F00D;

/// Scripts always included (library 0: Pepper, 1: custom), before the random
/// ones: shapes the generator must get right that random draws hit rarely.
const FIXED: &[(usize, &str)] = &[
    // Paths [1,2], [1], [1,3]: the prefix rule makes ties that no fixed
    // order reproduces, so the resource needs the run-time fold.
    (
        1,
        "B1\nspin, whenever busy | rate=1.0\nB2\n\nB1:\n    spin, whenever calm, priority of 2 | rate=2.0\n\nB2:\n    spin, priority of 3 | rate=3.0\n",
    ),
    // A nested `targeting` replaces the inherited target; `not` over an
    // interval and an evaluation; a conditional chain with no fallback.
    (
        1,
        "targeting ball: B0, whenever not d in [1.0, 2.0]\n\nB0:\n    look\n    targeting cup: reach, whenever not near(threshold=1.5), priority of 2 if type > 0.5\n",
    ),
    // Priority 0 runs; a negative one never does; ties between equal
    // commands on one resource.
    (
        0,
        "waving, whenever d > 1.0, priority of 0\narm_freeze, whenever d > 2.0, priority of -1\ntargeting visitor: look_at, whenever d < 3.0\ntargeting visitor: A, whenever d >= 3.0\n\nA:\n    looking_at\n",
    ),
];

/// SplitMix64: small, seedable, good enough to draw scripts.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn chance(&mut self, percent: u64) -> bool {
        self.next() % 100 < percent
    }
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

const NUMBERS: [&str; 9] = [
    "0.0", "0.5", "1.0", "1.5", "2.0", "2.5", "3.0", "-1.0", "4.0",
];

struct Gen<'a> {
    rng: &'a mut Rng,
    lib: &'a Library,
}

impl Gen<'_> {
    fn number(&mut self) -> String {
        self.rng.pick(&NUMBERS).to_string()
    }

    fn value_of(&mut self, l: &Literal, env: &[String]) -> String {
        match l {
            Literal::Number(_) => {
                if !env.is_empty() && self.rng.chance(40) {
                    self.rng.pick(env).clone()
                } else {
                    self.number()
                }
            }
            Literal::Bool(_) => (if self.rng.chance(50) { "true" } else { "false" }).into(),
            Literal::Str(_) => self
                .rng
                .pick(&["\"slow\"", "\"fast\"", "\"a b\""])
                .to_string(),
            Literal::List(_) => {
                let n = self.rng.below(3);
                let items: Vec<String> = (0..n).map(|_| self.number()).collect();
                format!("[{}]", items.join(", "))
            }
        }
    }

    fn cond(&mut self, depth: usize, env: &[String]) -> String {
        let leaf = depth == 0 || self.rng.chance(45);
        if leaf {
            let nf = self.lib.features.len();
            let ne = self.lib.evaluations.len();
            let r = self.rng.below(100);
            if r < 40 && nf > 0 {
                let f = self.lib.features[self.rng.below(nf)].name.clone();
                let op = self.rng.pick(&["<", "<=", ">", ">="]);
                let v = self.number();
                format!("{f} {op} {v}")
            } else if r < 70 && nf > 0 {
                let f = self.lib.features[self.rng.below(nf)].name.clone();
                let a: f64 = self.number().parse().unwrap_or(0.0);
                let b: f64 = self.number().parse().unwrap_or(0.0);
                let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
                format!("{f} in [{lo:?}, {hi:?}]")
            } else if r < 92 && ne > 0 {
                let e = &self.lib.evaluations[self.rng.below(ne)];
                let name = e.name.clone();
                let params = e.params.clone();
                let mut args = Vec::new();
                for p in &params {
                    if self.rng.chance(40) {
                        let v = self.value_of(&p.default, env);
                        args.push(format!("{}={v}", p.name));
                    }
                }
                if args.is_empty() {
                    name
                } else {
                    format!("{name}({})", args.join(", "))
                }
            } else {
                (if self.rng.chance(70) { "true" } else { "false" }).into()
            }
        } else {
            match self.rng.below(3) {
                0 => format!("not {}", self.atom(depth - 1, env)),
                1 => format!(
                    "{} and {}",
                    self.atom(depth - 1, env),
                    self.atom(depth - 1, env)
                ),
                _ => format!(
                    "{} or {}",
                    self.atom(depth - 1, env),
                    self.atom(depth - 1, env)
                ),
            }
        }
    }

    /// A condition that binds tighter than `and`/`or` (parenthesised when compound).
    fn atom(&mut self, depth: usize, env: &[String]) -> String {
        let c = self.cond(depth, env);
        if c.contains(' ') && (c.contains(" and ") || c.contains(" or ") || c.starts_with("not ")) {
            format!("({c})")
        } else {
            c
        }
    }

    fn priority(&mut self, env: &[String]) -> String {
        match self.rng.below(10) {
            0..=3 => String::new(),
            4..=6 => format!(
                ", priority of {}",
                self.rng.pick(&["0", "1", "2", "3", "-1", "1.5", "2"])
            ),
            _ => {
                let n = 1 + self.rng.below(3);
                let mut s = String::new();
                for _ in 0..n {
                    let v = self.rng.pick(&["0", "1", "2", "3", "-1", "0.5"]);
                    let c = self.cond(2, env);
                    s.push_str(&format!(", priority of {v} if {c}"));
                }
                if self.rng.chance(60) {
                    s.push_str(&format!(
                        ", priority of {}",
                        self.rng.pick(&["1", "0", "2"])
                    ));
                }
                s
            }
        }
    }

    /// One statement; `branches` are the names it may use.
    fn statement(
        &mut self,
        branches: &[(String, Vec<String>)],
        env: &[String],
        in_branch: bool,
    ) -> String {
        let lib = self.lib;
        let r = self.rng.below(100);
        let mut head = String::new();
        let target = |g: &mut Gen| -> String {
            let t = &lib.targets[g.rng.below(lib.targets.len())].name;
            format!("targeting {t}: ")
        };
        let mut args: Vec<String> = Vec::new();
        let name;
        if r < 12 && !lib.sensors.is_empty() {
            let s = &lib.sensors[self.rng.below(lib.sensors.len())];
            name = s.name.clone();
            if self.rng.chance(70) {
                let t = s.feeds[self.rng.below(s.feeds.len())];
                args.push(format!("out={}", lib.targets[t].name));
            }
            for p in &s.params {
                if self.rng.chance(30) {
                    let v = self.value_of(&p.default, env);
                    args.push(format!("{}={v}", p.name));
                }
            }
        } else if r < 30 && !branches.is_empty() {
            let (b, params) = self.rng.pick(branches).clone();
            name = b;
            if self.rng.chance(75) {
                head = target(self);
            }
            for p in &params {
                if self.rng.chance(50) {
                    let v = self.value_of(&Literal::Number(0.0), env);
                    args.push(format!("{p}={v}"));
                }
            }
        } else {
            let m = &lib.motors[self.rng.below(lib.motors.len())];
            name = if self.rng.chance(20) {
                lib.aliases
                    .iter()
                    .find(|a| a.of == m.name)
                    .map(|a| a.name.clone())
                    .unwrap_or_else(|| m.name.clone())
            } else {
                m.name.clone()
            };
            if m.targeted && (!in_branch || self.rng.chance(50)) {
                head = target(self);
            }
            for p in &m.params {
                if self.rng.chance(35) {
                    let v = self.value_of(&p.default, env);
                    args.push(format!("{}={v}", p.name));
                }
            }
        }
        let mut s = format!("{head}{name}");
        if self.rng.chance(80) {
            let depth = self.rng.below(4);
            let c = self.cond(depth, env);
            s.push_str(&format!(", whenever {c}"));
        }
        s.push_str(&self.priority(env));
        if !args.is_empty() {
            s.push_str(&format!(" | {}", args.join(" ; ")));
        }
        s
    }

    fn script(&mut self) -> String {
        let nb = self.rng.below(4);
        // Branch `Bk` may use only `Bj` with j > k: no cycles.
        let defs: Vec<(String, Vec<String>)> = (0..nb)
            .map(|k| {
                let params = if self.rng.chance(40) {
                    vec!["p".to_string()]
                } else {
                    Vec::new()
                };
                (format!("B{k}"), params)
            })
            .collect();
        let mut out = String::new();
        let roots = 1 + self.rng.below(6);
        for _ in 0..roots {
            let s = self.statement(&defs, &[], false);
            out.push_str(&s);
            out.push('\n');
        }
        for (k, (name, params)) in defs.iter().enumerate() {
            out.push('\n');
            if params.is_empty() {
                out.push_str(&format!("{name}:\n"));
            } else {
                let defaults: Vec<String> = params
                    .iter()
                    .map(|p| format!("{p}={}", self.number()))
                    .collect();
                out.push_str(&format!("{name} | {} :\n", defaults.join(" ; ")));
            }
            let body = 1 + self.rng.below(4);
            for _ in 0..body {
                let s = self.statement(&defs[k + 1..], params, true);
                out.push_str("    ");
                out.push_str(&s);
                out.push('\n');
            }
        }
        out
    }
}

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
    for n in &program.nodes {
        let conds = n
            .condition
            .iter()
            .chain(n.priority.iter().filter_map(|p| p.condition.as_ref()));
        for c in conds {
            c.for_each_feature(&mut |f| used_f[f] = true);
            c.for_each_eval(&mut |e, _, _| used_e[e] = true);
        }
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
    let _ = writeln!(
        s,
        "}}\nfn reset(&mut self) {{ {m}::Behavior::reset(self) }}\n}}"
    );
    s
}

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=custom.pfl");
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
    let libs = [
        Library::pepper(),
        Library::parse(CUSTOM).expect("the custom library parses"),
    ];
    let mut rng = Rng(seed);
    let mut modules = String::new();
    let mut cases = String::new();
    let mut dispatch = String::new();
    let mut accepted = 0usize;
    let mut attempts = 0usize;
    let mut fold_modules = 0usize;
    while accepted < count && attempts < count * 400 {
        attempts += 1;
        let (which, text) = match FIXED.get(accepted) {
            Some((which, text)) => (*which, text.to_string()),
            None => {
                let which = usize::from(rng.chance(55));
                (
                    which,
                    Gen {
                        rng: &mut rng,
                        lib: &libs[which],
                    }
                    .script(),
                )
            }
        };
        let lib = &libs[which];
        let program = match playful::compile_diagnostics(&text, lib) {
            Ok(p) => p,
            Err(e) if accepted < FIXED.len() => panic!("fixed script {accepted} fails: {e:?}"),
            Err(_) => continue,
        };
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
        accepted += 1;
    }
    assert!(
        accepted == count,
        "only {accepted} of {count} scripts passed the checker in {attempts} attempts"
    );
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
