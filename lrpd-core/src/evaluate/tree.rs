//! A second evaluation classifier, plugged in through [`Classifier`]: a
//! depth-limited decision tree (CART, Gini impurity) over `d`.
//!
//! Where [`IntervalClassifier`](super::IntervalClassifier) marks each bin of
//! `d` by majority and smooths the runs, the tree splits the covered range
//! recursively at the threshold that best separates active from inactive
//! frames, at most `max_depth` times along any branch, never leaving a leaf
//! narrower than `min_width`. Its active leaves, merged where they touch,
//! are the domain: at most 2^`max_depth` leaves, so a deep tree can follow a
//! split activation and a shallow one gives the simplest threshold.

use super::{Classifier, Domain, Samples};
use serde::{Deserialize, Serialize};

/// A depth-limited decision tree over `d` (feature column 0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TreeClassifier {
    /// Most splits along any root-to-leaf path.
    pub max_depth: usize,
    /// Candidate thresholds lie on a grid of this width, m.
    pub bin: f64,
    /// Narrowest leaf, m.
    pub min_width: f64,
    /// An interval end this close to the end of the covered range is left
    /// open (as for the interval classifier), m.
    pub edge_margin: f64,
}

impl Default for TreeClassifier {
    fn default() -> Self {
        TreeClassifier {
            max_depth: 3,
            bin: 0.02,
            min_width: 0.1,
            edge_margin: 0.2,
        }
    }
}

/// Per-bin counts with prefix sums: frames and active frames below bin `i`.
struct Prefix {
    total: Vec<u64>,
    on: Vec<u64>,
}

impl Prefix {
    fn counts(&self, a: usize, b: usize) -> (u64, u64) {
        (self.total[b] - self.total[a], self.on[b] - self.on[a])
    }
}

/// Gini impurity of a node, times its frame count: `2·on·off / total`.
fn weighted_gini(total: u64, on: u64) -> f64 {
    if total == 0 {
        return 0.0;
    }
    let (t, o) = (total as f64, on as f64);
    2.0 * o * (t - o) / t
}

impl TreeClassifier {
    /// Grows the tree over bins `a..b`, pushing its leaves `(a, b, active)`
    /// in order.
    fn grow(
        &self,
        p: &Prefix,
        a: usize,
        b: usize,
        depth: usize,
        min_bins: usize,
        leaves: &mut Vec<(usize, usize, bool)>,
    ) {
        let (total, on) = p.counts(a, b);
        let majority = 2 * on > total;
        let here = weighted_gini(total, on);
        if depth == 0 || here == 0.0 || b - a < 2 * min_bins {
            leaves.push((a, b, majority));
            return;
        }
        let mut best: Option<(f64, usize)> = None;
        for s in a + min_bins..=b - min_bins {
            let (tl, ol) = p.counts(a, s);
            let (tr, or) = p.counts(s, b);
            let g = weighted_gini(tl, ol) + weighted_gini(tr, or);
            if best.is_none_or(|(bg, _)| g < bg) {
                best = Some((g, s));
            }
        }
        match best {
            Some((g, s)) if g < here - 1e-9 => {
                self.grow(p, a, s, depth - 1, min_bins, leaves);
                self.grow(p, s, b, depth - 1, min_bins, leaves);
            }
            _ => leaves.push((a, b, majority)),
        }
    }
}

impl Classifier for TreeClassifier {
    fn fit(&self, samples: Samples<'_>, active: &[bool]) -> Option<Domain> {
        let xs: &[f64] = samples.columns.first().map(|c| c.as_slice()).unwrap_or(&[]);
        let finite = xs.iter().filter(|x| x.is_finite());
        let lo = finite.clone().fold(f64::INFINITY, |a, &b| a.min(b));
        let hi = finite.fold(f64::NEG_INFINITY, |a, &b| a.max(b));
        if !(lo.is_finite() && hi.is_finite()) {
            return None;
        }
        let bin = self.bin.max(1e-6);
        let n = (((hi - lo) / bin).ceil() as usize).clamp(1, 1_000_000);
        let mut total = vec![0u64; n + 1];
        let mut on = vec![0u64; n + 1];
        for (x, a) in xs.iter().zip(active) {
            if x.is_finite() {
                let i = (((x - lo) / bin) as usize).min(n - 1);
                total[i + 1] += 1;
                on[i + 1] += u64::from(*a);
            }
        }
        if on.iter().all(|c| *c == 0) {
            return None;
        }
        for i in 1..=n {
            total[i] += total[i - 1];
            on[i] += on[i - 1];
        }
        let prefix = Prefix { total, on };
        let min_bins = ((self.min_width / bin).round() as usize).max(1);
        let mut leaves = Vec::new();
        self.grow(&prefix, 0, n, self.max_depth, min_bins, &mut leaves);
        let mut intervals: Vec<(f64, f64)> = Vec::new();
        let mut open: Option<usize> = None;
        for (i, &(a, b, active)) in leaves.iter().enumerate() {
            if active && open.is_none() {
                open = Some(a);
            }
            let closes = open.is_some() && (!active || i + 1 == leaves.len());
            if closes {
                let start = open.take().unwrap_or(a);
                let end = if active { b } else { a };
                let x0 = lo + start as f64 * bin;
                let x1 = (lo + end as f64 * bin).min(hi);
                let x0 = if start == 0 || x0 - lo <= self.edge_margin {
                    f64::NEG_INFINITY
                } else {
                    x0
                };
                let x1 = if end == n || hi - x1 <= self.edge_margin {
                    f64::INFINITY
                } else {
                    x1
                };
                intervals.push((x0, x1));
            }
        }
        (!intervals.is_empty()).then_some(Domain { intervals })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fit(tree: &TreeClassifier, xs: &[f64], active: impl Fn(f64) -> bool) -> Option<Domain> {
        let columns = vec![xs.to_vec()];
        let names = ["d"];
        let flags: Vec<bool> = xs.iter().map(|&x| active(x)).collect();
        tree.fit(
            Samples {
                names: &names,
                columns: &columns,
            },
            &flags,
        )
    }

    fn sweep() -> Vec<f64> {
        (0..=6000).map(|i| 6.0 - i as f64 * 0.001).collect()
    }

    #[test]
    fn finds_a_closed_interval() {
        let d = fit(&TreeClassifier::default(), &sweep(), |x| {
            (2.0..=3.0).contains(&x)
        });
        let d = d.expect("active somewhere");
        assert_eq!(d.intervals.len(), 1);
        let (a, b) = d.intervals[0];
        assert!(
            (a - 2.0).abs() <= 0.02 && (b - 3.0).abs() <= 0.02,
            "{a} {b}"
        );
    }

    #[test]
    fn open_ends_and_split_activations() {
        let d = fit(&TreeClassifier::default(), &sweep(), |x| {
            !(1.0..=4.5).contains(&x)
        })
        .expect("active");
        assert_eq!(d.intervals.len(), 2);
        assert_eq!(d.intervals[0].0, f64::NEG_INFINITY);
        assert!((d.intervals[0].1 - 1.0).abs() <= 0.02);
        assert!((d.intervals[1].0 - 4.5).abs() <= 0.02);
        assert_eq!(d.intervals[1].1, f64::INFINITY);
    }

    #[test]
    fn depth_bounds_the_leaves_and_noise_is_ignored() {
        // Three active bands: depth 1 keeps one threshold; the greedy
        // splits spend depth on the widest band first and need depth 5 to
        // isolate all three here.
        let bands = |x: f64| (0.5..1.0).contains(&x) || (2.0..2.5).contains(&x) || x > 4.0;
        let shallow = TreeClassifier {
            max_depth: 1,
            ..Default::default()
        };
        let d = fit(&shallow, &sweep(), bands).expect("active");
        assert_eq!(d.intervals.len(), 1);
        let deep = TreeClassifier {
            max_depth: 5,
            ..Default::default()
        };
        let d = fit(&deep, &sweep(), bands).expect("active");
        assert_eq!(d.intervals.len(), 3, "{:?}", d.intervals);
        // Mislabelled frames scattered around an edge (one in five within
        // 5 cm of it) move that end by at most half the narrowest leaf.
        let xs = sweep();
        let flags: Vec<bool> = xs
            .iter()
            .enumerate()
            .map(|(i, &x)| (2.0..=3.0).contains(&x) != ((x - 3.0).abs() < 0.05 && i % 5 == 0))
            .collect();
        let columns = vec![xs.clone()];
        let samples = Samples {
            names: &["d"],
            columns: &columns,
        };
        let d = TreeClassifier::default()
            .fit(samples, &flags)
            .expect("active");
        assert_eq!(d.intervals.len(), 1, "{:?}", d.intervals);
        assert!((d.intervals[0].0 - 2.0).abs() <= 0.05, "{:?}", d.intervals);
        assert!((d.intervals[0].1 - 3.0).abs() <= 0.05, "{:?}", d.intervals);
    }

    #[test]
    fn never_active_or_no_finite_values() {
        assert_eq!(fit(&TreeClassifier::default(), &sweep(), |_| false), None);
        assert_eq!(
            fit(&TreeClassifier::default(), &[f64::NAN, f64::NAN], |_| true),
            None
        );
    }
}
