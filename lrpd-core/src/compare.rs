//! Fidelity of one script against another (a learned script against the
//! ground truth), open loop over a sweep of `d`: which associations each
//! commands where, how far apart their interval ends are, whether the
//! branch structure is the same, and per resource the share of the sweep on
//! which both command the same primitive and target.
//!
//! Interval ends are compared within the swept range: an open end (`d < b`)
//! and a bound beyond the range both count as the range's end, so only
//! what the demonstration could show is judged.

use playful::interp::{Interpreter, SimpleWorld};
use playful::ir::NodeKind;
use playful::Program;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The result of [`compare`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Comparison {
    /// Associations (`go_toward stand`) both scripts command somewhere.
    pub common: Vec<String>,
    /// Associations only the truth commands.
    pub missing: Vec<String>,
    /// Associations only the learned script commands.
    pub extra: Vec<String>,
    /// The largest distance between corresponding interval ends of the common
    /// associations, m (infinite when their interval counts differ).
    pub max_boundary_error_m: f64,
    /// Branch uses of each: (target, sorted primitives below it).
    pub branches: [Vec<String>; 2],
    /// Same associations and same branch structure.
    pub structure_match: bool,
    /// Per resource: share of the sweep where both command the same thing.
    pub open_loop: Vec<(String, f64)>,
}

/// Where each association is commanded along the sweep: label → intervals.
pub type Domains = BTreeMap<String, Vec<(f64, f64)>>;

/// Sweeps `d` from `hi` down to `lo` in `step`s and records, per resource,
/// each association's intervals and the per-tick labels.
pub fn sweep(program: &Program, lo: f64, hi: f64, step: f64) -> (Domains, Vec<Vec<String>>) {
    let lib = &program.library;
    let mut interp = Interpreter::new(program.clone());
    let mut world = SimpleWorld {
        features: vec![f64::NAN; lib.features.len()],
        evaluations: vec![false; lib.evaluations.len()],
    };
    let d = lib.feature("d").unwrap_or(0);
    let n = (((hi - lo) / step).round().max(0.0) as usize) + 1;
    let mut labels: Vec<Vec<String>> = vec![Vec::with_capacity(n); lib.resources.len()];
    let mut domains: Domains = BTreeMap::new();
    for i in 0..n {
        let x = hi - i as f64 * step;
        if let Some(v) = world.features.get_mut(d) {
            *v = x;
        }
        let stepped = interp.tick(&world);
        for (r, c) in stepped.commands.iter().enumerate() {
            let label = match c {
                Some(c) => {
                    let m = &lib.motors[c.motor].name;
                    match c.target {
                        Some(t) => format!("{m} {}", lib.targets[t].name),
                        None => m.clone(),
                    }
                }
                None => String::new(),
            };
            if !label.is_empty() {
                let ivs = domains.entry(label.clone()).or_default();
                match ivs.last_mut() {
                    // Sweeping downward: extend the current interval's lower end.
                    Some(iv) if (iv.0 - x - step).abs() < step * 0.5 => iv.0 = x,
                    _ => ivs.push((x, x)),
                }
            }
            if let Some(l) = labels.get_mut(r) {
                l.push(label);
            }
        }
    }
    for ivs in domains.values_mut() {
        ivs.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    (domains, labels)
}

fn branch_uses(p: &Program) -> Vec<String> {
    let mut out = Vec::new();
    for (i, n) in p.nodes.iter().enumerate() {
        if let NodeKind::Branch(_) = n.kind {
            let mut prims: Vec<String> = p.nodes[i + 1..n.end.min(p.nodes.len())]
                .iter()
                .filter_map(|c| match c.kind {
                    NodeKind::Motor { motor, .. } => Some(p.library.motors[motor].name.clone()),
                    _ => None,
                })
                .collect();
            prims.sort();
            prims.dedup();
            let target = n
                .target
                .and_then(|t| p.library.targets.get(t))
                .map(|t| t.name.clone())
                .unwrap_or_default();
            out.push(format!("{target}: {}", prims.join(" ")));
        }
    }
    out.sort();
    out
}

/// Compares `learned` with `truth` over `d` in `[lo, hi]`.
pub fn compare(learned: &Program, truth: &Program, lo: f64, hi: f64, step: f64) -> Comparison {
    let (dl, ll) = sweep(learned, lo, hi, step);
    let (dt, lt) = sweep(truth, lo, hi, step);
    let common: Vec<String> = dt.keys().filter(|k| dl.contains_key(*k)).cloned().collect();
    let missing: Vec<String> = dt
        .keys()
        .filter(|k| !dl.contains_key(*k))
        .cloned()
        .collect();
    let extra: Vec<String> = dl
        .keys()
        .filter(|k| !dt.contains_key(*k))
        .cloned()
        .collect();
    let mut max_err: f64 = 0.0;
    for k in &common {
        let (a, b) = (&dl[k], &dt[k]);
        if a.len() != b.len() {
            max_err = f64::INFINITY;
            continue;
        }
        for (x, y) in a.iter().zip(b) {
            max_err = max_err.max((x.0 - y.0).abs()).max((x.1 - y.1).abs());
        }
    }
    let branches = [branch_uses(learned), branch_uses(truth)];
    let structure_match = missing.is_empty() && extra.is_empty() && branches[0] == branches[1];
    let open_loop = truth
        .library
        .resources
        .iter()
        .enumerate()
        .map(|(r, res)| {
            let (a, b) = (&ll[r], &lt[r]);
            let same = a.iter().zip(b).filter(|(x, y)| x == y).count();
            (res.name.clone(), same as f64 / a.len().max(1) as f64)
        })
        .collect();
    Comparison {
        common,
        missing,
        extra,
        max_boundary_error_m: max_err,
        branches,
        structure_match,
        open_loop,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use playful::Library;

    #[test]
    fn a_script_matches_itself_and_shifted_bounds_are_measured() {
        let lib = Library::pepper();
        let a = playful::compile_str(
            "a",
            "waving, whenever d in [1.0, 2.0]\narm_freeze, whenever d > 3.0\n",
            &lib,
        )
        .unwrap();
        let b = playful::compile_str(
            "b",
            "waving, whenever d in [1.1, 2.0]\narm_freeze, whenever d > 3.0\n",
            &lib,
        )
        .unwrap();
        let same = compare(&a, &a, 0.0, 6.0, 0.01);
        assert!(same.structure_match);
        assert_eq!(same.max_boundary_error_m, 0.0);
        let c = compare(&b, &a, 0.0, 6.0, 0.01);
        assert!(c.structure_match);
        assert!(
            (c.max_boundary_error_m - 0.1).abs() < 0.011,
            "{}",
            c.max_boundary_error_m
        );
        let arm = c.open_loop.iter().find(|(r, _)| r == "arm").unwrap().1;
        assert!(arm < 1.0 && arm > 0.95);
    }
}
