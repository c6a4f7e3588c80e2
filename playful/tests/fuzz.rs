//! Bad input never panics: random bytes, random unicode, random token soups,
//! truncated and mutated scripts and deep nesting all give diagnostics (or a
//! valid program), through the lexer, parser, checker, printer, renderer,
//! library reader and interpreter.
//!
//! A plain loop with a seeded generator, so it is deterministic and fast.

mod common;

use common::{grasping, script};
use playful::SimpleWorld;
use playful::{check, parse, print, Interpreter, Library, Source};
use std::time::Instant;

/// SplitMix64: small, fast, good enough to drive a fuzzer.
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
        (self.next() % n as u64) as usize
    }

    fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.below(v.len())]
    }
}

const TOKENS: &[&str] = &[
    "targeting",
    "whenever",
    "while",
    "priority",
    "of",
    "if",
    "in",
    "not",
    "and",
    "or",
    "true",
    "false",
    "visitor",
    "stand",
    "intercept",
    "d",
    "A",
    "B",
    "waving",
    "go_toward",
    "look_at",
    "turning_toward",
    "looking_at",
    "pointing_at",
    "arm_freeze",
    "human_detection",
    "seen",
    "close",
    "ball",
    "grasp",
    "head_search",
    "ball_detection",
    "out",
    "speed",
    "x",
    ":",
    ",",
    "|",
    ";",
    "=",
    "[",
    "]",
    "(",
    ")",
    "<",
    "<=",
    ">",
    ">=",
    "->",
    "==",
    "!",
    "-",
    ".",
    "1",
    "2.7",
    "-1",
    "0.6",
    "1e3",
    "1e999",
    "2m",
    "\"s\"",
    "\"a\\\"b\"",
    "\"unterminated",
    "\\",
    "#c",
    "\n",
    "\n",
    "\n",
    "\n    ",
    "\n\t",
    "\n  ",
    " ",
    " ",
    "\r\n",
    "é",
    "\u{0}",
    "\u{FEFF}",
];

fn random_bytes(rng: &mut Rng) -> String {
    let n = rng.below(80);
    let bytes: Vec<u8> = (0..n).map(|_| rng.next() as u8).collect();
    String::from_utf8_lossy(&bytes).into_owned()
}

fn random_unicode(rng: &mut Rng) -> String {
    let n = rng.below(60);
    (0..n)
        .map(|_| match rng.below(4) {
            0 => char::from_u32(rng.below(0x11_0000) as u32).unwrap_or('\u{FFFD}'),
            1 => rng.pick(&['\n', ' ', '\t', ':', '#', '"', '(', '[', ',', '|']),
            2 => char::from_u32(0x80 + rng.below(0x800) as u32).unwrap_or('x'),
            _ => (b'a' + rng.below(26) as u8) as char,
        })
        .collect()
}

fn token_soup(rng: &mut Rng) -> String {
    let n = rng.below(40);
    let mut s = String::new();
    for _ in 0..n {
        s.push_str(rng.pick(TOKENS));
        if rng.below(3) > 0 {
            s.push(' ');
        }
    }
    s
}

/// A structurally plausible script: statements and branches made of valid
/// pieces, with an occasional wrong piece.
fn plausible(rng: &mut Rng) -> String {
    let names = [
        "waving",
        "arm_freeze",
        "go_toward",
        "look_at",
        "A",
        "B",
        "C",
        "ball_detection",
        "head_search",
        "grasp",
    ];
    let targets = ["visitor", "stand", "intercept", "ball", "waving"];
    let conds = [
        "d > 2.7",
        "d in [0.6, 2.0]",
        "d in [3, 2]",
        "seen",
        "not close",
        "d <= 1 or seen",
        "(d > 1 and not d > 3)",
        "close(threshold=0.1)",
        "dd > 1",
    ];
    let mut s = String::new();
    let stmt = |rng: &mut Rng, s: &mut String| {
        if rng.below(2) == 0 {
            s.push_str(&format!("targeting {}: ", rng.pick(&targets)));
        }
        s.push_str(rng.pick(&names));
        if rng.below(2) == 0 {
            s.push_str(&format!(", whenever {}", rng.pick(&conds)));
        }
        for _ in 0..rng.below(3) {
            s.push_str(&format!(", priority of {}", rng.below(5) as i64 - 1));
            if rng.below(2) == 0 {
                s.push_str(&format!(" if {}", rng.pick(&conds)));
            }
        }
        if rng.below(4) == 0 {
            s.push_str(rng.pick(&[
                " | out=ball",
                " | speed=0.5",
                " | speed=speed",
                " | k=[1, 2]",
            ]));
        }
        s.push('\n');
    };
    for _ in 0..rng.below(5) {
        stmt(rng, &mut s);
    }
    for b in ["A", "B", "C"].iter().take(rng.below(4)) {
        s.push_str(b);
        if rng.below(3) == 0 {
            s.push_str(" | speed=1");
        }
        s.push_str(":\n");
        for _ in 0..1 + rng.below(3) {
            s.push_str("    ");
            stmt(rng, &mut s);
        }
    }
    s
}

fn truncate(rng: &mut Rng, s: &str) -> String {
    let chars: Vec<char> = s.chars().collect();
    let n = rng.below(chars.len() + 1);
    chars[..n].iter().collect()
}

fn mutate(rng: &mut Rng, s: &str) -> String {
    let mut chars: Vec<char> = s.chars().collect();
    for _ in 0..1 + rng.below(4) {
        if chars.is_empty() {
            break;
        }
        let i = rng.below(chars.len());
        match rng.below(4) {
            0 => {
                chars.remove(i);
            }
            1 => chars.insert(
                i,
                rng.pick(&[
                    '(', ')', '[', ']', ':', ',', '|', ' ', '\n', '"', '#', '-', '\t', 'x', '9',
                ]),
            ),
            2 => {
                let j = rng.below(chars.len());
                chars.swap(i, j);
            }
            _ => {
                let t: Vec<char> = rng.pick(TOKENS).chars().collect();
                chars.splice(i..i, t);
            }
        }
    }
    chars.into_iter().collect()
}

fn nested(rng: &mut Rng) -> String {
    let n = 1 + rng.below(1000);
    match rng.below(5) {
        0 => format!(
            "x, whenever {}d > 1{}\n",
            "(".repeat(n),
            ")".repeat(rng.below(n + 1))
        ),
        1 => format!("x, whenever {}seen\n", "not ".repeat(n)),
        2 => format!("x | k={}\n", "[".repeat(n)),
        3 => format!("x, whenever d > 1{}\n", " and (d > 1".repeat(n)),
        _ => format!("{}x\n", " ".repeat(n)),
    }
}

/// Runs everything on `text`; panics only on a broken invariant.
fn exercise(text: &str, libs: &[Library], stats: &mut [usize; 3]) {
    let source = Source::new("fuzz.pf", text);
    match parse(text) {
        Err(diags) => {
            assert!(!diags.is_empty());
            assert_located(&diags, &source);
            stats[0] += 1;
        }
        Ok(ast) => {
            // The canonical form re-parses to the same tree and is a fixed point.
            let printed = print(&ast);
            let back = parse(&printed)
                .unwrap_or_else(|e| panic!("printed form of {text:?} fails: {printed:?} {e:?}"));
            assert_eq!(back, ast, "{text:?} -> {printed:?}");
            assert_eq!(print(&back), printed);
            for lib in libs {
                match check(&ast, lib) {
                    Err(diags) => {
                        assert!(!diags.is_empty());
                        let sorted = diags.windows(2).all(|w| {
                            (w[0].span.line, w[0].span.col) <= (w[1].span.line, w[1].span.col)
                        });
                        assert!(sorted, "{diags:#?}");
                        assert_located(&diags, &source);
                        stats[1] += 1;
                    }
                    Ok(program) => {
                        let mut it = Interpreter::new(program);
                        for d in [f64::NAN, 0.0, 1.0, 2.7, 5.0] {
                            it.tick(&SimpleWorld {
                                features: vec![d],
                                evaluations: vec![true, false],
                            });
                        }
                        stats[2] += 1;
                    }
                }
            }
        }
    }
}

/// The library reader shares the lexer and parts of the parser.
fn exercise_library(text: &str) {
    let source = Source::new("fuzz.pfl", text);
    if let Err(d) = Library::parse(text) {
        assert!(!d.is_empty());
        assert_located(&d, &source);
    }
}

/// Every diagnostic renders as `FILE:LINE:COL: error: ...` with a line and
/// column inside the file (a line past the end is the end-of-file line).
fn assert_located(diags: &[playful::Diagnostic], source: &Source) {
    let lines = source.text.split('\n').count().max(1);
    for d in diags {
        let r = d.render(source);
        let head = format!("{}:{}:{}: error: ", source.name, d.span.line, d.span.col);
        assert!(r.starts_with(&head), "{r}");
        assert!(d.span.line >= 1 && d.span.line <= lines + 1, "{r}");
        assert!(d.span.col >= 1, "{r}");
    }
}

#[test]
fn random_input_never_panics() {
    const CASES: usize = 100_000;
    let libs = [Library::pepper(), grasping()];
    let seeds: Vec<String> = [
        "listing1.pf",
        "listing2.pf",
        "listing3.pf",
        "listing3-stand.pf",
    ]
    .iter()
    .map(|f| script(f))
    .chain([
        playful::library::PEPPER_SOURCE.to_string(),
        common::TEST_LIBRARY.to_string(),
    ])
    .collect();
    let mut rng = Rng(0x5EED_0F91_A7F0_1100);
    let mut stats = [0usize; 3];
    let start = Instant::now();
    for i in 0..CASES {
        let text = match i % 8 {
            0 => random_bytes(&mut rng),
            1 => random_unicode(&mut rng),
            2 => token_soup(&mut rng),
            3 => {
                let s = seeds[rng.below(seeds.len())].clone();
                truncate(&mut rng, &s)
            }
            4 => {
                let s = seeds[rng.below(seeds.len())].clone();
                mutate(&mut rng, &s)
            }
            5 => plausible(&mut rng),
            6 => {
                let s = plausible(&mut rng);
                mutate(&mut rng, &s)
            }
            _ => {
                if rng.below(20) == 0 {
                    nested(&mut rng)
                } else {
                    let s = plausible(&mut rng);
                    truncate(&mut rng, &s)
                }
            }
        };
        exercise(&text, &libs, &mut stats);
        if i % 4 == 0 {
            exercise_library(&text);
        }
    }
    let elapsed = start.elapsed();
    eprintln!(
        "fuzz: {CASES} inputs in {elapsed:?}: {} syntax errors, {} check errors, {} programs run",
        stats[0], stats[1], stats[2]
    );
    // Every kind of outcome is reached, so the generators are not degenerate.
    assert!(stats.iter().all(|&n| n > 1000), "{stats:?}");
}
