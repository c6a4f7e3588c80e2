//! Boundary error: how far apart the two scripts switch each shared
//! association on or off along the sweep.
//!
//! An association's **boundaries** are the values of `d` where the script
//! starts or stops commanding it on its resource over the sweep (midway
//! between the two samples that differ), plus the sweep's first and last
//! value when it is commanded there. The **boundary error** of an
//! association both scripts have is the Hausdorff distance between the two
//! boundary sets: every switch of one has a switch of the other at most
//! that far away, whatever the number of intervals (an association that one
//! script never commands over the sweep has the sweep's whole span as its
//! error). The script's **largest boundary error** is the maximum over the
//! shared associations.

use serde::{Deserialize, Serialize};

use super::structure::Association;
use super::sweep::{Named, Sweep};

/// The boundary error of one association present in both scripts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BoundaryError {
    /// `resource: primitive target`.
    pub association: String,
    /// Hausdorff distance between the boundary sets, m.
    pub error_m: f64,
}

/// Where `association` (on resource index `res` of `samples`) switches on or
/// off over `values`.
pub fn boundaries(samples: &[Vec<Named>], values: &[f64], res: usize, a: &Association) -> Vec<f64> {
    let on: Vec<bool> = samples
        .iter()
        .map(|s| matches!(s.get(res), Some(Some((p, t))) if *p == a.primitive && *t == a.target))
        .collect();
    let mut out = Vec::new();
    if on.first() == Some(&true) {
        out.push(values[0]);
    }
    for i in 1..on.len().min(values.len()) {
        if on[i] != on[i - 1] {
            out.push((values[i] + values[i - 1]) / 2.0);
        }
    }
    if on.len() > 1 && on.last() == Some(&true) {
        out.push(values[values.len() - 1]);
    }
    out
}

/// The Hausdorff distance between two boundary sets; `span` when exactly
/// one of them is empty.
pub fn hausdorff(a: &[f64], b: &[f64], span: f64) -> f64 {
    let one = |x: &[f64], y: &[f64]| {
        x.iter()
            .map(|p| {
                y.iter()
                    .map(|q| (p - q).abs())
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max)
    };
    match (a.is_empty(), b.is_empty()) {
        (true, true) => 0.0,
        (false, false) => one(a, b).max(one(b, a)),
        _ => span,
    }
}

/// The boundary error of each association in `shared`, given both scripts'
/// sweeps and resource names (rounded to the micrometre).
pub fn boundary_errors<'a>(
    shared: impl IntoIterator<Item = &'a Association>,
    learned: (&[Vec<Named>], &[String]),
    truth: (&[Vec<Named>], &[String]),
    sweep: &Sweep,
) -> Vec<BoundaryError> {
    let values = sweep.values();
    let mut out = Vec::new();
    for a in shared {
        let (Some(li), Some(ti)) = (
            learned.1.iter().position(|r| *r == a.resource),
            truth.1.iter().position(|r| *r == a.resource),
        ) else {
            continue;
        };
        let e = hausdorff(
            &boundaries(learned.0, &values, li, a),
            &boundaries(truth.0, &values, ti, a),
            sweep.span(),
        );
        out.push(BoundaryError {
            association: a.to_string(),
            error_m: (e * 1e6).round() / 1e6,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hausdorff_is_symmetric_and_tolerates_counts() {
        assert!((hausdorff(&[1.0, 2.0], &[1.1], 6.0) - 0.9).abs() < 1e-12);
        assert!((hausdorff(&[1.1], &[1.0, 2.0], 6.0) - 0.9).abs() < 1e-12);
        assert_eq!(hausdorff(&[], &[], 6.0), 0.0);
        assert_eq!(hausdorff(&[1.0], &[], 6.0), 6.0);
    }
}
