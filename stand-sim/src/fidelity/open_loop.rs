//! Open-loop agreement: per resource, the share of the sweep's samples at
//! which both scripts command the same primitive with the same target, or
//! both leave the resource free. Resources are the truth library's; one the
//! learned script's library lacks counts as free there. Strict: no motion
//! equivalence is taken into account (there is no robot state in a sweep).

use serde::{Deserialize, Serialize};

use super::sweep::Named;

/// Agreement on one resource.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResourceAgreement {
    /// Resource name (`wheels_rotation`, ...).
    pub resource: String,
    /// Share of samples (open loop) or ticks (closed loop) in agreement.
    pub agreement: f64,
}

/// Open-loop agreement per truth resource, from both scripts' sweeps.
pub fn open_loop(
    learned: (&[Vec<Named>], &[String]),
    truth: (&[Vec<Named>], &[String]),
) -> Vec<ResourceAgreement> {
    let (ls, lres) = learned;
    let (ts, tres) = truth;
    tres.iter()
        .enumerate()
        .map(|(ti, name)| {
            let li = lres.iter().position(|r| r == name);
            let same = ts
                .iter()
                .enumerate()
                .filter(|(i, sample)| {
                    let t = sample.get(ti).cloned().flatten();
                    let l = li.and_then(|li| ls.get(*i).and_then(|s| s.get(li)).cloned().flatten());
                    t == l
                })
                .count();
            ResourceAgreement {
                resource: name.clone(),
                agreement: same as f64 / ts.len().max(1) as f64,
            }
        })
        .collect()
}

/// The lowest agreement of a list (1 when it is empty).
pub fn worst(agreements: &[ResourceAgreement]) -> f64 {
    agreements.iter().map(|r| r.agreement).fold(1.0, f64::min)
}
