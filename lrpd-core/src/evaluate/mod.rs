//! Evaluations (Algorithm LRPD, line 6): for each association that was
//! active, a binary classifier over the features saying when it is active.
//!
//! The default, [`IntervalClassifier`], identifies intervals of the feature
//! `d`'s co-domain, as the paper does: it bins the frames by `d`, marks a bin
//! active when most of its frames are, closes holes and drops islands
//! narrower than `min_width` (so a few mislabelled frames at segment edges
//! change nothing), and returns the runs of active bins as closed intervals;
//! a run that reaches the end of the range the demonstration covered is left
//! open (`d > a` or `d < b`). Other classifiers plug in through
//! [`Classifier`] (and [`Evaluator::Classifier`](crate::learn::Evaluator::Classifier)); the crate
//! has a second one, [`TreeClassifier`], a depth-limited decision tree.

use serde::{Deserialize, Serialize};

pub mod segment;
mod tree;

pub use segment::SegmentParams;
pub use tree::TreeClassifier;

/// Where an evaluation is true, on one feature: a sorted list of disjoint
/// intervals; `-inf` / `+inf` ends mean "open" (`d < b`, `d > a`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Domain {
    /// The intervals `(lo, hi)`.
    pub intervals: Vec<(f64, f64)>,
}

impl Domain {
    /// Whether `x` lies in the domain (ends included, open ends strict).
    pub fn contains(&self, x: f64) -> bool {
        self.intervals.iter().any(|&(lo, hi)| {
            let above = if lo == f64::NEG_INFINITY {
                true
            } else {
                x >= lo
            };
            let below = if hi == f64::INFINITY { true } else { x <= hi };
            above && below && !x.is_nan()
        })
    }

    /// Whether the two domains match within `tolerance` on the range
    /// `[lo, hi]` the demonstration covered: the same number of intervals,
    /// and each pair of ends within `tolerance` of each other once clipped
    /// to the range (an open end counts as the range's end).
    pub fn matches(&self, other: &Domain, tolerance: f64, range: (f64, f64)) -> bool {
        let clip = |x: f64| x.clamp(range.0, range.1);
        let close = |a: f64, b: f64| (clip(a) - clip(b)).abs() <= tolerance + 1e-9;
        self.intervals.len() == other.intervals.len()
            && self
                .intervals
                .iter()
                .zip(&other.intervals)
                .all(|(x, y)| close(x.0, y.0) && close(x.1, y.1))
    }

    /// The intersection of two domains.
    pub fn intersect(&self, other: &Domain) -> Domain {
        let mut out = Vec::new();
        for &(a0, a1) in &self.intervals {
            for &(b0, b1) in &other.intervals {
                let lo = a0.max(b0);
                let hi = a1.min(b1);
                if lo < hi || (lo == hi && lo.is_finite()) {
                    out.push((lo, hi));
                }
            }
        }
        out.sort_by(|x, y| x.0.total_cmp(&y.0));
        Domain { intervals: out }
    }
}

/// The training data: feature values per frame, one column per feature.
#[derive(Debug, Clone, Copy)]
pub struct Samples<'a> {
    /// Feature names, in column order.
    pub names: &'a [&'a str],
    /// One column per feature, one value per frame.
    pub columns: &'a [Vec<f64>],
}

/// A binary classifier over the features.
pub trait Classifier {
    /// Learns when an association is active; `None` when it never is.
    fn fit(&self, samples: Samples<'_>, active: &[bool]) -> Option<Domain>;

    /// Learns every state of one resource at once from its decoded `path`
    /// (state per frame, `k` states): the result for state `s` is
    /// `fit(samples, path == s)`. Override to share work between states.
    fn fit_states(&self, samples: Samples<'_>, path: &[usize], k: usize) -> Vec<Option<Domain>> {
        (0..k)
            .map(|s| {
                let active: Vec<bool> = path.iter().map(|&p| p == s).collect();
                self.fit(samples, &active)
            })
            .collect()
    }

    /// [`Classifier::fit_states`] for several resources' paths (each with
    /// its number of states) over the same samples. Override to share work
    /// between resources.
    fn fit_resources(
        &self,
        samples: Samples<'_>,
        paths: &[(&[usize], usize)],
    ) -> Vec<Vec<Option<Domain>>> {
        paths
            .iter()
            .map(|(path, k)| self.fit_states(samples, path, *k))
            .collect()
    }
}

/// The paper's classifier: intervals of `d` (feature column 0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IntervalClassifier {
    /// Bin width along `d`, m.
    pub bin: f64,
    /// Narrowest island kept and widest hole closed, m.
    pub min_width: f64,
    /// A bin is active when more than this share of its frames are.
    pub min_share: f64,
    /// An interval end this close to the end of the covered range is left
    /// open: the first and last moments of a recording show the
    /// demonstrator still reacting, not a boundary of the behavior, m.
    pub edge_margin: f64,
}

impl Default for IntervalClassifier {
    fn default() -> Self {
        IntervalClassifier {
            bin: 0.02,
            min_width: 0.1,
            min_share: 0.5,
            edge_margin: 0.2,
        }
    }
}

impl IntervalClassifier {
    /// The range of the finite values of `xs`, and the bin of each value
    /// (`usize::MAX` for NaN and infinities).
    fn bins_of(&self, xs: &[f64]) -> Option<(f64, f64, usize, Vec<usize>)> {
        let finite = xs.iter().filter(|x| x.is_finite());
        let lo = finite.clone().fold(f64::INFINITY, |a, &b| a.min(b));
        let hi = finite.fold(f64::NEG_INFINITY, |a, &b| a.max(b));
        if !(lo.is_finite() && hi.is_finite()) {
            return None;
        }
        let bin = self.bin.max(1e-6);
        let n = (((hi - lo) / bin).ceil() as usize).clamp(1, 1_000_000);
        let index = xs
            .iter()
            .map(|x| {
                if x.is_finite() {
                    (((x - lo) / bin) as usize).min(n - 1)
                } else {
                    usize::MAX
                }
            })
            .collect();
        Some((lo, hi, n, index))
    }

    /// Intervals from per-bin frame counts: `on[i]` of `total[i]` active.
    fn domain_from_counts(&self, lo: f64, hi: f64, total: &[u32], on: &[u32]) -> Option<Domain> {
        let n = total.len();
        if !on.iter().any(|c| *c > 0) {
            return None;
        }
        let bin = self.bin.max(1e-6);
        // Bins with no frames take their nearest non-empty neighbour's value.
        let mut state: Vec<Option<bool>> = (0..n)
            .map(|i| {
                (total[i] > 0).then(|| f64::from(on[i]) > self.min_share * f64::from(total[i]))
            })
            .collect();
        fill_empty(&mut state);
        let mut bins: Vec<bool> = state.into_iter().map(|s| s.unwrap_or(false)).collect();
        let w = ((self.min_width / bin).round() as usize).max(1);
        // Close short holes, then drop short islands.
        smooth_runs(&mut bins, false, w);
        smooth_runs(&mut bins, true, w);
        let mut intervals = Vec::new();
        let mut i = 0;
        while i < n {
            if !bins[i] {
                i += 1;
                continue;
            }
            let start = i;
            while i < n && bins[i] {
                i += 1;
            }
            let (a, b) = (lo + start as f64 * bin, lo + i as f64 * bin);
            let a = if start == 0 || a - lo <= self.edge_margin {
                f64::NEG_INFINITY
            } else {
                a
            };
            let b = if i == n || hi - b <= self.edge_margin {
                f64::INFINITY
            } else {
                b
            };
            intervals.push((a, b));
        }
        (!intervals.is_empty()).then_some(Domain { intervals })
    }
}

impl Classifier for IntervalClassifier {
    fn fit(&self, samples: Samples<'_>, active: &[bool]) -> Option<Domain> {
        let xs: &[f64] = samples.columns.first().map(|c| c.as_slice()).unwrap_or(&[]);
        let (lo, hi, n, index) = self.bins_of(xs)?;
        let mut total = vec![0u32; n];
        let mut on = vec![0u32; n];
        for (&i, a) in index.iter().zip(active) {
            if let Some(t) = total.get_mut(i) {
                *t += 1;
                if *a {
                    on[i] += 1;
                }
            }
        }
        self.domain_from_counts(lo, hi, &total, &on)
    }

    /// One pass over the frames for all states: per-state bin counts.
    fn fit_states(&self, samples: Samples<'_>, path: &[usize], k: usize) -> Vec<Option<Domain>> {
        self.fit_resources(samples, &[(path, k)])
            .pop()
            .unwrap_or_default()
    }

    /// The frames are binned once for all resources.
    fn fit_resources(
        &self,
        samples: Samples<'_>,
        paths: &[(&[usize], usize)],
    ) -> Vec<Vec<Option<Domain>>> {
        let xs: &[f64] = samples.columns.first().map(|c| c.as_slice()).unwrap_or(&[]);
        let Some(bins) = self.bins_of(xs) else {
            return paths.iter().map(|(_, k)| vec![None; *k]).collect();
        };
        paths
            .iter()
            .map(|(path, k)| self.fit_binned(&bins, path, *k))
            .collect()
    }
}

impl IntervalClassifier {
    fn fit_binned(
        &self,
        (lo, hi, n, index): &(f64, f64, usize, Vec<usize>),
        path: &[usize],
        k: usize,
    ) -> Vec<Option<Domain>> {
        let (lo, hi, n) = (*lo, *hi, *n);
        let mut total = vec![0u32; n];
        let mut on = vec![0u32; n * k];
        for (&i, &s) in index.iter().zip(path) {
            if i < n {
                total[i] += 1;
                if s < k {
                    on[s * n + i] += 1;
                }
            }
        }
        (0..k)
            .map(|s| self.domain_from_counts(lo, hi, &total, &on[s * n..(s + 1) * n]))
            .collect()
    }
}

fn fill_empty(state: &mut [Option<bool>]) {
    let n = state.len();
    let known: Vec<usize> = (0..n).filter(|&i| state[i].is_some()).collect();
    if known.is_empty() {
        return;
    }
    let mut k = 0;
    for i in 0..n {
        if state[i].is_some() {
            continue;
        }
        while k + 1 < known.len() && known[k + 1] < i {
            k += 1;
        }
        let left = known[k];
        let pick = if left > i {
            left
        } else if k + 1 < known.len() && known[k + 1] - i < i - left {
            known[k + 1]
        } else {
            left
        };
        state[i] = state[pick];
    }
}

/// Flips interior runs of `value` shorter than `w` bins.
fn smooth_runs(bins: &mut [bool], value: bool, w: usize) {
    let n = bins.len();
    let mut i = 0;
    while i < n {
        if bins[i] != value {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && bins[i] == value {
            i += 1;
        }
        let interior = start > 0 && i < n;
        // Islands (value = true) are dropped even at the ends of the range.
        if i - start < w && (interior || value) {
            for b in &mut bins[start..i] {
                *b = !value;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fit(xs: &[f64], active: &[bool]) -> Option<Domain> {
        let columns = vec![xs.to_vec()];
        IntervalClassifier::default().fit(
            Samples {
                names: &["d"],
                columns: &columns,
            },
            active,
        )
    }

    #[test]
    fn recovers_an_interval_despite_edge_noise() {
        let xs: Vec<f64> = (0..600).map(|i| 6.0 - i as f64 * 0.01).collect();
        let mut active: Vec<bool> = xs.iter().map(|x| (2.0..=4.0).contains(x)).collect();
        // A few mislabelled frames near the edges and one stray frame.
        active[195] = true; // d = 4.05
        active[398] = false; // d = 2.02
        active[500] = true; // d = 1.0
        let d = fit(&xs, &active).unwrap();
        assert_eq!(d.intervals.len(), 1, "{d:?}");
        let (a, b) = d.intervals[0];
        assert!((a - 2.0).abs() < 0.05 && (b - 4.0).abs() < 0.06, "{a} {b}");
    }

    #[test]
    fn open_ends_and_splits() {
        let xs: Vec<f64> = (0..600).map(|i| 6.0 - i as f64 * 0.01).collect();
        let active: Vec<bool> = xs.iter().map(|x| *x > 4.5 || *x < 1.0).collect();
        let d = fit(&xs, &active).unwrap();
        assert_eq!(d.intervals.len(), 2);
        assert_eq!(d.intervals[0].0, f64::NEG_INFINITY);
        assert_eq!(d.intervals[1].1, f64::INFINITY);
        assert!(fit(&xs, &vec![false; 600]).is_none());
    }

    #[test]
    fn fitting_all_states_at_once_equals_one_by_one() {
        let xs: Vec<f64> = (0..900).map(|i| 6.0 - i as f64 * 0.0066).collect();
        let path: Vec<usize> = xs
            .iter()
            .enumerate()
            .map(|(i, x)| {
                if *x > 4.0 {
                    0
                } else if *x > 2.0 {
                    1 + i % 2
                } else {
                    3
                }
            })
            .collect();
        let columns = vec![xs.clone()];
        let samples = Samples {
            names: &["d"],
            columns: &columns,
        };
        let c = IntervalClassifier::default();
        let all = c.fit_states(samples, &path, 4);
        for (s, got) in all.iter().enumerate() {
            let active: Vec<bool> = path.iter().map(|&p| p == s).collect();
            assert_eq!(got, &c.fit(samples, &active), "state {s}");
        }
        assert!(all[0].is_some() && all[3].is_some());
    }

    #[test]
    fn domain_matching() {
        let a = Domain {
            intervals: vec![(2.7, f64::INFINITY)],
        };
        let b = Domain {
            intervals: vec![(2.9, f64::INFINITY)],
        };
        assert!(a.matches(&b, 0.3, (0.0, 6.0)));
        assert!(!a.matches(&b, 0.1, (0.0, 6.0)));
        let open = Domain {
            intervals: vec![(f64::NEG_INFINITY, f64::INFINITY)],
        };
        let almost = Domain {
            intervals: vec![(f64::NEG_INFINITY, 5.6)],
        };
        assert!(open.matches(&almost, 0.3, (0.5, 5.8)));
        assert!(!open.matches(&almost, 0.1, (0.5, 5.8)));
        assert_eq!(a.intersect(&b).intervals, vec![(2.9, f64::INFINITY)]);
    }
}
