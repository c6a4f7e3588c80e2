//! The differential test's script generator, shared by its build script
//! and by `examples/random_scripts.rs` (which writes the same scripts to
//! files for the BehaviorTree.CPP interop check): random well-formed Playful
//! scripts over the Pepper library and a small custom library.

#![allow(dead_code)]

use playful::library::{Library, Literal};

/// The custom library: several resources, targets and sensors feeding more
/// than one target, parameters of every type, targeted and untargeted
/// evaluations with parameters, and names that are Rust keywords.
pub const CUSTOM: &str = include_str!("custom.pfl");

pub const DEFAULT_SEED: u64 = 0x5EED_2024_0BEE_F00D;

/// Scripts always included (library 0: Pepper, 1: custom), before the random
/// ones: shapes the generator must get right that random draws hit rarely.
pub const FIXED: &[(usize, &str)] = &[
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
pub struct Rng(pub u64);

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
    pub fn chance(&mut self, percent: u64) -> bool {
        self.next() % 100 < percent
    }
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

const NUMBERS: [&str; 9] = [
    "0.0", "0.5", "1.0", "1.5", "2.0", "2.5", "3.0", "-1.0", "4.0",
];

pub struct Gen<'a> {
    pub rng: &'a mut Rng,
    pub lib: &'a Library,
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

    pub fn script(&mut self) -> String {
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

/// The libraries: 0 Pepper, 1 the custom one.
pub fn libraries() -> [Library; 2] {
    [
        Library::pepper(),
        Library::parse(CUSTOM).expect("the custom library parses"),
    ]
}

/// The first `count` scripts drawn from `seed` that the checker accepts
/// (the fixed ones first), each with its library (0 or 1) and program.
pub fn cases(
    count: usize,
    seed: u64,
    libs: &[Library; 2],
) -> Vec<(usize, String, playful::Program)> {
    let mut rng = Rng(seed);
    let mut out = Vec::new();
    let mut attempts = 0usize;
    while out.len() < count && attempts < count * 400 {
        attempts += 1;
        let (which, text) = match FIXED.get(out.len()) {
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
        match playful::compile_diagnostics(&text, &libs[which]) {
            Ok(p) => out.push((which, text, p)),
            Err(e) if out.len() < FIXED.len() => panic!("fixed script {} fails: {e:?}", out.len()),
            Err(_) => continue,
        }
    }
    assert!(
        out.len() == count,
        "only {} of {count} scripts passed the checker in {attempts} attempts",
        out.len()
    );
    out
}
