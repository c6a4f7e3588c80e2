//! Held-out truth scripts: random stand strategies the learner was not
//! tuned on ([`unseen_truth`]), for the robustness grid's `--unseen` rows.
//!
//! The project's eight truth scripts are what the learner was developed
//! against; a user's strategy is none of them. Each unseen script is drawn
//! from one seed, per resource, as a sequence of one to three associations
//! along `d`, the nearest first:
//!
//! * body translation: `go_stop`, or `go_toward` the visitor, the stand or
//!   the intercept;
//! * attention (the body's turn and the gaze, together as one branch, or,
//!   in a third of the scripts, the turn held on the visitor while the gaze
//!   switches): the visitor or the stand;
//! * arm: `arm_freeze`, `waving`, or `point_toward` the stand or the
//!   visitor.
//!
//! Neighbouring associations differ; switches lie at 1.0–5.0 m of `d`, at
//! least 0.6 m apart (the narrowest band a person shows for more than a
//! moment at a visitor's walking pace) and on a 0.1 m grid. Every script is
//! one a person could perform in the corridor: the vocabulary is the
//! paper's, and only a floor point is never looked at.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Narrowest band of `d` between two switches of one resource, m.
pub const MIN_BAND_M: f64 = 0.6;

/// The range of `d` the switches are drawn in, m.
pub const SWITCH_RANGE_M: (f64, f64) = (1.0, 5.0);

/// The Playful text of the unseen truth script number `seed` (the same
/// seed, the same script). It checks against `Library::pepper()`.
pub fn unseen_truth(seed: u64) -> String {
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x756e_7365_656e);
    let mut out = format!("# Unseen truth script {seed} (stand_sim::harness::unseen_truth).\n");
    let mut branches = String::new();
    // Body translation.
    let walks = ["go_stop", "visitor", "stand", "intercept"];
    for (label, cond) in sequence(&mut rng, &walks) {
        let statement = match label {
            "go_stop" => "go_stop".to_string(),
            target => format!("targeting {target}: go_toward"),
        };
        out.push_str(&line(&statement, &cond));
    }
    // Attention: the turn and the gaze as one branch, or apart.
    let targets = ["visitor", "stand"];
    if rng.gen_bool(1.0 / 3.0) {
        out.push_str("targeting visitor: turn_toward\n");
        for (target, cond) in sequence(&mut rng, &targets) {
            out.push_str(&line(&format!("targeting {target}: look_at"), &cond));
        }
    } else {
        for (target, cond) in sequence(&mut rng, &targets) {
            out.push_str(&line(&format!("targeting {target}: A"), &cond));
        }
        branches.push_str("\nA:\n    turn_toward\n    look_at\n");
    }
    // Arm.
    let arms = ["arm_freeze", "waving", "point stand", "point visitor"];
    for (label, cond) in sequence(&mut rng, &arms) {
        let statement = match label.strip_prefix("point ") {
            Some(target) => format!("targeting {target}: point_toward"),
            None => label.to_string(),
        };
        out.push_str(&line(&statement, &cond));
    }
    out.push_str(&branches);
    out
}

fn line(statement: &str, cond: &str) -> String {
    if cond.is_empty() {
        format!("{statement}\n")
    } else {
        format!("{statement}, whenever {cond}\n")
    }
}

/// One to three labels along `d` with their conditions (empty: always),
/// neighbours different, switches at least [`MIN_BAND_M`] apart.
fn sequence<'a>(rng: &mut ChaCha8Rng, labels: &[&'a str]) -> Vec<(&'a str, String)> {
    let n = *[1usize, 2, 2, 3, 3].choose(rng).expect("non-empty");
    let mut chosen: Vec<&str> = Vec::with_capacity(n);
    while chosen.len() < n {
        let l = *labels.choose(rng).expect("non-empty");
        if chosen.last() != Some(&l) {
            chosen.push(l);
        }
    }
    // Switches on a 0.1 m grid, ascending, at least MIN_BAND_M apart.
    let (lo, hi) = SWITCH_RANGE_M;
    let step = (MIN_BAND_M * 10.0).round() as i64;
    let (lo10, hi10) = ((lo * 10.0).round() as i64, (hi * 10.0).round() as i64);
    let mut cuts: Vec<i64> = Vec::new();
    while cuts.len() + 1 < n {
        let c = rng.gen_range(lo10..=hi10);
        if cuts.iter().all(|&x| (x - c).abs() >= step) {
            cuts.push(c);
        }
    }
    cuts.sort_unstable();
    let m = |c: i64| format!("{:.1}", c as f64 / 10.0);
    chosen
        .into_iter()
        .enumerate()
        .map(|(i, l)| {
            let cond = match (i.checked_sub(1).map(|j| cuts[j]), cuts.get(i)) {
                (None, None) => String::new(),
                (None, Some(&b)) => format!("d < {}", m(b)),
                (Some(a), None) => format!("d > {}", m(a)),
                (Some(a), Some(&b)) => format!("d in [{}, {}]", m(a), m(b)),
            };
            (l, cond)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unseen_truths_check_differ_and_are_reproducible() {
        let library = playful::Library::pepper();
        let mut texts = std::collections::BTreeSet::new();
        for seed in 1..=200 {
            let text = unseen_truth(seed);
            assert_eq!(text, unseen_truth(seed), "seed {seed} reproducible");
            if let Err(e) = playful::compile_str("unseen", &text, &library) {
                panic!("seed {seed}:\n{text}\n{e}");
            }
            texts.insert(text);
        }
        assert_eq!(texts.len(), 200, "every seed its own script");
    }

    #[test]
    fn switches_lie_in_range_and_apart() {
        for seed in 1..=200 {
            let text = unseen_truth(seed);
            // Every number written is a switch of some resource.
            let numbers: Vec<f64> = text
                .lines()
                .filter(|l| l.contains("whenever"))
                .flat_map(|l| {
                    l.split(|c: char| !(c.is_ascii_digit() || c == '.'))
                        .filter_map(|w| w.parse::<f64>().ok())
                        .collect::<Vec<_>>()
                })
                .collect();
            for x in &numbers {
                assert!((SWITCH_RANGE_M.0..=SWITCH_RANGE_M.1).contains(x), "{text}");
            }
            for l in text.lines().filter(|l| l.contains(" in [")) {
                let v: Vec<f64> = l
                    .split(|c: char| !(c.is_ascii_digit() || c == '.'))
                    .filter_map(|w| w.parse::<f64>().ok())
                    .collect();
                assert!(v[1] - v[0] >= MIN_BAND_M - 1e-9, "{l}");
            }
        }
    }
}
