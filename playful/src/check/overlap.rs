//! Overlap analysis: two motor statements that drive the same resource
//! with tied static priorities while their conditions can definitely hold
//! at once (see the overlap rule in [`super`]).

use super::{Checker, MAX_AMBIGUITIES};
use crate::diag::Diagnostic;
use crate::ir::{compare_paths, Cond, Facts, NodeKind};

/// A motor node's priorities, conditions and node ids along its path, root first.
type Path<'n> = (Vec<f64>, Vec<&'n Cond>, Vec<usize>);

/// The most sample points the overlap search visits for one pair of
/// statements before giving up (and reporting nothing for that pair).
const MAX_SAMPLES: usize = 100_000;

/// The most sample points the overlap search visits for a whole script; past
/// that it stops, reporting what it found (only huge expanded trees get there).
const MAX_OVERLAP_WORK: usize = 2_000_000;

/// One assignment of the features, where every named evaluation is unknown.
struct Sample<'x>(&'x [f64]);

impl Facts for Sample<'_> {
    fn feature(&self, feature: usize) -> f64 {
        self.0.get(feature).copied().unwrap_or(f64::NAN)
    }

    fn evaluation(&self, _: usize, _: Option<usize>, _: usize) -> Option<bool> {
        None
    }
}

impl Checker<'_> {
    pub(super) fn check_overlaps(&mut self) {
        // A statement naming a branch that was rejected for having a
        // library name resolved to the library's primitive instead; its
        // ambiguities would be follow-on errors.
        let shadowed: Vec<&str> = self
            .script
            .branches
            .iter()
            .filter(|b| self.lib.lookup(&b.name.name).is_some())
            .map(|b| b.name.name.as_str())
            .collect();
        let nres = self.lib.resources.len();
        // Each motor node's priority path and conditions, computed once.
        let paths: Vec<Option<Path>> = (0..self.nodes.len())
            .map(|n| match self.nodes[n].kind {
                NodeKind::Motor { motor, .. }
                    if !shadowed.contains(&self.lib.motors[motor].name.as_str())
                        && !self.lib.aliases.iter().any(|a| {
                            a.of == self.lib.motors[motor].name
                                && shadowed.contains(&a.name.as_str())
                        }) =>
                {
                    self.path_of(n)
                }
                _ => None,
            })
            .collect();
        let mut found = Vec::new();
        let mut budget = MAX_OVERLAP_WORK;
        'resources: for r in 0..nres {
            let motors: Vec<usize> = (0..self.nodes.len())
                .filter(|&n| paths[n].is_some())
                .filter(|&n| match self.nodes[n].kind {
                    NodeKind::Motor { motor, .. } => self.lib.motors[motor].resource == r,
                    _ => false,
                })
                .collect();
            for (ai, &a) in motors.iter().enumerate() {
                for &b in &motors[ai + 1..] {
                    if found.len() >= MAX_AMBIGUITIES || budget == 0 {
                        break 'resources;
                    }
                    if let (Some(pa), Some(pb)) = (&paths[a], &paths[b]) {
                        if let Some(d) = self.overlap(a, pa, b, pb, r, &mut budget) {
                            found.push(d);
                        }
                    }
                }
            }
        }
        self.errors.extend(found);
    }

    /// The path of a node: its priorities (when all static and none
    /// negative), its conditions and its node ids, root first.
    fn path_of(&self, n: usize) -> Option<Path<'_>> {
        let nodes = &self.nodes;
        let mut ids = vec![n];
        let mut cur = nodes[n].parent;
        while let Some(c) = cur {
            ids.push(c);
            cur = nodes[c].parent;
        }
        ids.reverse();
        let mut prios = Vec::new();
        let mut conds = Vec::new();
        for &i in &ids {
            let node = &nodes[i];
            let p = node.static_priority()?;
            if p < 0.0 {
                return None;
            }
            prios.push(p);
            if let Some(c) = &node.condition {
                conds.push(c);
            }
        }
        Some((prios, conds, ids))
    }

    fn overlap(
        &self,
        a: usize,
        (pa, ca, ia): &Path,
        b: usize,
        (pb, cb, ib): &Path,
        resource: usize,
        budget: &mut usize,
    ) -> Option<Diagnostic> {
        if compare_paths(pa, pb) != std::cmp::Ordering::Equal {
            return None;
        }
        let witness = find_overlap(ca, cb, self.lib.features.len(), budget)?;
        // Point at the later instance; if both come from the same statement,
        // at the use where their paths part.
        let split = ia.iter().zip(ib.iter()).take_while(|(x, y)| x == y).count();
        let (sa, sb) = (self.nodes[a].span, self.nodes[b].span);
        let at = if sa.start == sb.start {
            ib.get(split).map(|&i| self.nodes[i].span).unwrap_or(sb)
        } else {
            sb
        };
        let name = |n: usize| match self.nodes[n].kind {
            NodeKind::Motor { motor, .. } => self.lib.motors[motor].name.clone(),
            _ => String::new(),
        };
        let mut point = String::new();
        for (f, v) in witness.iter().enumerate() {
            if let Some(v) = v {
                if !point.is_empty() {
                    point.push_str(", ");
                }
                point.push_str(&format!("{} = {}", self.lib.features[f].name, fmt_num(*v)));
            }
        }
        let when = if point.is_empty() {
            "always".to_string()
        } else {
            format!("e.g. at {point}")
        };
        Some(
            Diagnostic::error(
                at,
                format!(
                    "ambiguous: `{}` and `{}` both drive `{}` with the same priority, and both hold {when}",
                    name(b),
                    name(a),
                    self.lib.resources[resource].name
                ),
            )
            .note("the other statement is here", Some(sa))
            .help("make the conditions disjoint or give one statement a higher `priority of`"),
        )
    }
}

fn fmt_num(v: f64) -> String {
    let r = (v * 1000.0).round() / 1000.0;
    format!("{r}")
}

/// A feature assignment where all conditions of `a` and all of `b` are
/// definitely true, if there is one. Exact for conditions made of
/// comparisons and intervals: truth only changes at the bounds, so testing
/// every bound, the midpoints between them and a point beyond each end
/// covers every cell.
fn find_overlap(
    a: &[&Cond],
    b: &[&Cond],
    nfeatures: usize,
    budget: &mut usize,
) -> Option<Vec<Option<f64>>> {
    let mut bps: Vec<Vec<f64>> = vec![Vec::new(); nfeatures];
    for c in a.iter().chain(b) {
        c.for_each_bound(&mut |f, v| {
            if let Some(b) = bps.get_mut(f) {
                b.push(v);
            }
        });
    }
    let mut samples: Vec<Vec<f64>> = Vec::new();
    let mut used = vec![false; nfeatures];
    for (f, v) in bps.iter_mut().enumerate() {
        v.sort_by(|x, y| x.total_cmp(y));
        v.dedup();
        let mut s = Vec::new();
        if let (Some(first), Some(last)) = (v.first(), v.last()) {
            used[f] = true;
            // Beyond each end by at least 1 (more for large bounds, where
            // adding 1 would round back to the bound).
            s.push(first - first.abs().max(1.0));
            for w in v.windows(2) {
                s.push(w[0]);
                // Halves first, so huge bounds do not overflow.
                s.push(w[0] / 2.0 + w[1] / 2.0);
            }
            s.push(*last);
            s.push(last + last.abs().max(1.0));
        } else {
            s.push(0.0);
        }
        samples.push(s);
    }
    let total = samples
        .iter()
        .try_fold(1usize, |acc, s| acc.checked_mul(s.len()))?;
    if total > MAX_SAMPLES {
        return None;
    }
    if total > *budget {
        *budget = 0;
        return None;
    }
    *budget -= total;
    let mut idx = vec![0usize; nfeatures];
    let mut x = vec![0.0; nfeatures];
    for _ in 0..total {
        for f in 0..nfeatures {
            x[f] = samples[f][idx[f]];
        }
        let all = |cs: &[&Cond]| cs.iter().all(|c| c.is(true, &Sample(&x)));
        if all(a) && all(b) {
            return Some(
                x.iter()
                    .zip(&used)
                    .map(|(v, u)| if *u { Some(*v) } else { None })
                    .collect(),
            );
        }
        for f in 0..nfeatures {
            idx[f] += 1;
            if idx[f] < samples[f].len() {
                break;
            }
            idx[f] = 0;
        }
    }
    None
}
