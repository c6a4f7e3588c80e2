//! Flat tree, then factorization (Algorithm LRPD, lines 7–9): per resource a
//! flat list of associations with their domains, rounded to the printing
//! grid and made disjoint; then associations that share a target and whose
//! domains match within Δ are grouped into named branches, and a group that
//! holds all of another group's primitives reuses it as a sub-branch (as B
//! holds A in the paper's Listing 2).

use crate::evaluate::Domain;
use crate::inverse::Association;
use crate::vocabulary::{Primitive, Target};
use playful::ast::{BranchDef, CmpOp, Cond, Ident, Number, Script, Statement};
use playful::Library;

/// One association of the flat tree.
#[derive(Debug, Clone, PartialEq)]
pub struct FlatEntry {
    /// Resource index.
    pub resource: usize,
    /// Motor index in the library.
    pub motor: usize,
    /// The association.
    pub association: Association,
    /// Where it is active (rounded, disjoint from its resource's others).
    pub domain: Domain,
}

/// A group of associations that became a branch.
#[derive(Debug, Clone, PartialEq)]
pub struct Group {
    /// The branch name.
    pub name: String,
    /// Its target ([`Target::index`]).
    pub target: usize,
    /// Indices into the flat tree.
    pub members: Vec<usize>,
    /// The domain of the branch statement (intersection of its members').
    pub domain: Domain,
}

/// Rounds `x` to the grid.
fn snap(x: f64, grid: f64) -> f64 {
    if x.is_infinite() {
        x
    } else {
        ((x / grid).round() * grid * 1e6).round() / 1e6
    }
}

/// Rounds every entry's ends to `grid` and separates intervals of the same
/// resource that would touch or overlap after rounding (closed intervals
/// sharing an end both hold there): the later one starts one grid step up.
///
/// Two intervals of a resource that overlap before rounding (a classifier
/// fits each association on its own, so their edges can cross by a few
/// centimetres) first meet in the middle of their overlap: rounding each
/// overlapping end on its own, then moving the later one a grid step past
/// the earlier, would put the switch up to two grid steps away from both.
pub fn round_and_separate(entries: &mut [FlatEntry], grid: f64) {
    meet_in_the_middle(entries);
    for e in entries.iter_mut() {
        for iv in &mut e.domain.intervals {
            iv.0 = snap(iv.0, grid);
            iv.1 = snap(iv.1, grid);
        }
    }
    let nres = entries.iter().map(|e| e.resource + 1).max().unwrap_or(0);
    for r in 0..nres {
        // (entry, interval) pairs of this resource, by lower end.
        let mut ivs: Vec<(usize, usize)> = Vec::new();
        for (ei, e) in entries.iter().enumerate() {
            if e.resource == r {
                for ii in 0..e.domain.intervals.len() {
                    ivs.push((ei, ii));
                }
            }
        }
        ivs.sort_by(|a, b| {
            entries[a.0].domain.intervals[a.1]
                .0
                .total_cmp(&entries[b.0].domain.intervals[b.1].0)
        });
        // Sweep by lower end, keeping the furthest upper end seen: an
        // interval that starts inside an earlier one is trimmed to start one
        // grid step after it (and vanishes if nothing is left).
        let mut reach: Option<(f64, bool)> = None; // (upper end, from an open-below interval)
        for &(ei, ii) in &ivs {
            let cur = &mut entries[ei].domain.intervals[ii];
            if let Some((hi, open_below)) = reach {
                // Open ends print as strict comparisons, so `d < x` and `d > x` don't meet.
                let strict = (open_below || cur.1 == f64::INFINITY) && cur.0 == hi;
                if cur.0 <= hi && !strict {
                    cur.0 = snap(hi + grid, grid);
                }
            }
            if cur.0 <= cur.1 {
                let open_below = cur.0 == f64::NEG_INFINITY;
                match reach {
                    Some((hi, _)) if hi >= cur.1 => {}
                    _ => reach = Some((cur.1, open_below)),
                }
            }
        }
    }
    for e in entries.iter_mut() {
        e.domain
            .intervals
            .retain(|iv| iv.0 < iv.1 || (iv.0 == iv.1 && iv.0.is_finite()));
    }
}

/// Where an interval of a resource starts inside an earlier one of the same
/// resource and ends beyond it, both ends move to the middle of the
/// overlap. (An interval within another is left to the rounding sweep.)
fn meet_in_the_middle(entries: &mut [FlatEntry]) {
    let nres = entries.iter().map(|e| e.resource + 1).max().unwrap_or(0);
    for r in 0..nres {
        let mut ivs: Vec<(usize, usize)> = Vec::new();
        for (ei, e) in entries.iter().enumerate().filter(|(_, e)| e.resource == r) {
            ivs.extend((0..e.domain.intervals.len()).map(|ii| (ei, ii)));
        }
        let lower =
            |entries: &[FlatEntry], (ei, ii): (usize, usize)| entries[ei].domain.intervals[ii].0;
        ivs.sort_by(|&a, &b| lower(entries, a).total_cmp(&lower(entries, b)));
        // The interval reaching furthest up so far.
        let mut reach: Option<(usize, usize)> = None;
        for &(ei, ii) in &ivs {
            let cur = entries[ei].domain.intervals[ii];
            if let Some((pe, pi)) = reach {
                let prev = entries[pe].domain.intervals[pi];
                if pe != ei && cur.0 < prev.1 && cur.1 > prev.1 && cur.0 > prev.0 {
                    let middle = 0.5 * (cur.0 + prev.1);
                    if middle.is_finite() {
                        entries[pe].domain.intervals[pi].1 = middle;
                        entries[ei].domain.intervals[ii].0 = middle;
                    }
                }
            }
            let up = entries[ei].domain.intervals[ii].1;
            if reach.is_none_or(|(pe, pi)| up > entries[pe].domain.intervals[pi].1) {
                reach = Some((ei, ii));
            }
        }
    }
}

/// Groups associations sharing a target whose domains match within
/// `tolerance` on the covered `range` of `d` (one per resource per group);
/// `grid` is the rounding step of the interval ends.
/// Groups of one are not groups.
pub fn group(entries: &[FlatEntry], tolerance: f64, range: (f64, f64), grid: f64) -> Vec<Group> {
    let mut groups: Vec<Group> = Vec::new();
    for (i, e) in entries.iter().enumerate() {
        let Some(t) = e.association.target else {
            continue;
        };
        let found = groups.iter_mut().find(|g| {
            g.target == t
                && g.members.iter().all(|&m| entries[m].resource != e.resource)
                && g.members
                    .iter()
                    .all(|&m| entries[m].domain.matches(&e.domain, tolerance, range))
        });
        match found {
            Some(g) => {
                g.domain = g.domain.intersect(&e.domain);
                g.members.push(i);
            }
            None => groups.push(Group {
                name: String::new(),
                target: t,
                members: vec![i],
                domain: e.domain.clone(),
            }),
        }
    }
    // A member's open end prints as a strict comparison (`d < b`), which a
    // neighbour on its resource may meet exactly (`d in [b, c]`). Where the
    // intersection makes such an end a closed bound, pull it in one grid step.
    for g in &mut groups {
        let strict_hi: Vec<f64> = g
            .members
            .iter()
            .flat_map(|&m| entries[m].domain.intervals.iter())
            .filter(|iv| iv.0 == f64::NEG_INFINITY)
            .map(|iv| iv.1)
            .collect();
        let strict_lo: Vec<f64> = g
            .members
            .iter()
            .flat_map(|&m| entries[m].domain.intervals.iter())
            .filter(|iv| iv.1 == f64::INFINITY)
            .map(|iv| iv.0)
            .collect();
        for iv in &mut g.domain.intervals {
            if iv.0.is_finite() && iv.1.is_finite() {
                if strict_hi.contains(&iv.1) {
                    iv.1 = snap(iv.1 - grid, grid);
                }
                if strict_lo.contains(&iv.0) {
                    iv.0 = snap(iv.0 + grid, grid);
                }
            }
        }
        g.domain.intervals.retain(|iv| iv.0 <= iv.1);
    }
    groups.retain(|g| g.members.len() >= 2 && !g.domain.intervals.is_empty());
    close_gaps(entries, &mut groups, tolerance);
    groups
}

/// The members' resources of a group, as a bit set.
fn resources_of(entries: &[FlatEntry], g: &Group) -> u64 {
    g.members
        .iter()
        .fold(0, |acc, &m| acc | 1u64 << entries[m].resource.min(63))
}

/// Closes the gaps intersection leaves between two groups of the same
/// resources: where one group's interval ends at `x1` and the other's
/// begins at `x2`, no more than `tolerance` above, and nothing else is said
/// of those resources in between, the members disagree by `x2 − x1` on
/// where they switch, and the intersection would leave every one of them
/// free there, which none of them was. When the gaze is a member and its
/// own statements meet within the gap, both groups meet where the gaze
/// switched instead: the head turns onto a new target first and the trunk
/// follows, with its dead-band and lag. (Meeting in the middle of the gap
/// instead reproduced fewer behaviors on the robustness grid than leaving
/// the gap: 93.5 % pooled against 93.6 %, and 94.1 % where the gaze leads.)
fn close_gaps(entries: &[FlatEntry], groups: &mut [Group], tolerance: f64) {
    let grouped: Vec<usize> = groups.iter().flat_map(|g| g.members.clone()).collect();
    let sets: Vec<u64> = groups.iter().map(|g| resources_of(entries, g)).collect();
    // Each group's gaze members' own intervals (the entries' domains,
    // which closing the groups' gaps leaves as they are).
    let gazes: Vec<Vec<(f64, f64)>> = groups
        .iter()
        .map(|g| {
            g.members
                .iter()
                .filter(|&&m| entries[m].association.primitive == Primitive::LookAt)
                .flat_map(|&m| entries[m].domain.intervals.iter().copied())
                .collect()
        })
        .collect();
    for a in 0..groups.len() {
        for b in (0..groups.len()).filter(|&b| b != a && sets[b] == sets[a]) {
            let set = sets[a];
            for ia in 0..groups[a].domain.intervals.len() {
                let x1 = groups[a].domain.intervals[ia].1;
                if !x1.is_finite() {
                    continue;
                }
                let Some(ib) = groups[b]
                    .domain
                    .intervals
                    .iter()
                    .position(|iv| iv.0 > x1 && iv.0 - x1 <= tolerance + 1e-9)
                else {
                    continue;
                };
                let x2 = groups[b].domain.intervals[ib].0;
                // Nothing else on these resources within the gap.
                let inside = |iv: &(f64, f64)| iv.1 > x1 && iv.0 < x2;
                let others = entries.iter().enumerate().any(|(i, e)| {
                    !grouped.contains(&i)
                        && set & (1u64 << e.resource.min(63)) != 0
                        && e.domain.intervals.iter().any(inside)
                });
                let other_groups = groups.iter().enumerate().any(|(j, g)| {
                    j != a && j != b && sets[j] & set != 0 && g.domain.intervals.iter().any(inside)
                });
                if others || other_groups {
                    continue;
                }
                // Where the gaze's own statements meet, if they do.
                let within = |x: f64| x >= x1 - 1e-9 && x <= x2 + 1e-9;
                let hi = gazes[a].iter().map(|iv| iv.1).find(|&x| within(x));
                let lo = gazes[b].iter().map(|iv| iv.0).find(|&x| within(x));
                if let (Some(hi), Some(lo)) = (hi, lo) {
                    if hi <= lo {
                        groups[a].domain.intervals[ia].1 = hi;
                        groups[b].domain.intervals[ib].0 = lo;
                    }
                }
            }
        }
    }
}

/// A bound as the printed script has it: the printer writes the shortest
/// decimal that reads back to the same value, and -0 as 0.
fn bound(v: f64) -> Number {
    Number::new(if v == 0.0 { 0.0 } else { v })
}

/// The condition of a domain: `d in [a, b]`, `d > a`, `d < b`, joined by `or`.
pub fn domain_condition(domain: &Domain, feature: &str) -> Option<Cond> {
    let f = || Ident::new(feature);
    let mut conds =
        domain
            .intervals
            .iter()
            .filter_map(|&(lo, hi)| match (lo.is_finite(), hi.is_finite()) {
                (false, false) => None,
                (true, false) => Some(Cond::Cmp {
                    feature: f(),
                    op: CmpOp::Gt,
                    value: bound(lo),
                }),
                (false, true) => Some(Cond::Cmp {
                    feature: f(),
                    op: CmpOp::Lt,
                    value: bound(hi),
                }),
                (true, true) => Some(Cond::In {
                    feature: f(),
                    lo: bound(lo),
                    hi: bound(hi),
                    span: Default::default(),
                }),
            });
    let first = conds.next()?;
    Some(conds.fold(first, |acc, c| Cond::Or(Box::new(acc), Box::new(c))))
}

fn upper(d: &Domain) -> f64 {
    d.intervals
        .last()
        .map(|iv| iv.1)
        .unwrap_or(f64::NEG_INFINITY)
}

/// Builds the script: root statements for ungrouped associations (by
/// resource, then by decreasing upper end of their domain), then a
/// `targeting T: BRANCH` statement per group, and the branch definitions
/// named A, B, C... from the smallest primitive set up. A group whose set
/// equals a branch's reuses it; one that holds all of a branch's primitives
/// names that branch in its body.
pub fn build_script(entries: &[FlatEntry], groups: &mut [Group], library: &Library) -> Script {
    let mut script = Script::default();
    let grouped: Vec<usize> = groups.iter().flat_map(|g| g.members.clone()).collect();
    let mut flat: Vec<usize> = (0..entries.len())
        .filter(|i| !grouped.contains(i))
        .collect();
    flat.sort_by(|&a, &b| {
        entries[a]
            .resource
            .cmp(&entries[b].resource)
            .then(upper(&entries[b].domain).total_cmp(&upper(&entries[a].domain)))
    });
    for i in flat {
        let e = &entries[i];
        let mut s = Statement::new(library.motors[e.motor].name.clone());
        s.target = e
            .association
            .target
            .map(|t| Ident::new(Target::ALL[t].name()));
        s.condition = domain_condition(&e.domain, "d");
        script.statements.push(s);
    }
    // Primitive sets of the groups, smallest first, deduplicated into branches.
    let set_of = |g: &Group| {
        let mut v: Vec<usize> = g.members.iter().map(|&m| entries[m].motor).collect();
        v.sort_unstable();
        v
    };
    let mut order: Vec<usize> = (0..groups.len()).collect();
    order.sort_by_key(|&g| (set_of(&groups[g]).len(), groups[g].members[0]));
    let mut branches: Vec<(String, Vec<usize>)> = Vec::new();
    for &gi in &order {
        let set = set_of(&groups[gi]);
        if let Some((name, _)) = branches.iter().find(|(_, s)| *s == set) {
            groups[gi].name = name.clone();
            continue;
        }
        let name = branch_name(branches.len());
        // The largest existing branch whose set this one contains.
        let sub = branches
            .iter()
            .filter(|(_, s)| s.len() < set.len() && s.iter().all(|m| set.contains(m)))
            .max_by_key(|(_, s)| s.len())
            .cloned();
        let mut body = Vec::new();
        let mut rest = set.clone();
        if let Some((sub_name, sub_set)) = sub {
            body.push(Statement::new(sub_name));
            rest.retain(|m| !sub_set.contains(m));
        }
        // Members in resource order.
        rest.sort_by_key(|&m| library.motors[m].resource);
        for m in rest {
            body.push(Statement::new(library.motors[m].name.clone()));
        }
        script.branches.push(BranchDef {
            name: Ident::new(name.clone()),
            params: Vec::new(),
            body,
        });
        branches.push((name.clone(), set));
        groups[gi].name = name;
    }
    let mut gs: Vec<&Group> = groups.iter().collect();
    gs.sort_by(|a, b| upper(&b.domain).total_cmp(&upper(&a.domain)));
    for g in gs {
        let mut s = Statement::new(g.name.clone());
        s.target = Some(Ident::new(Target::ALL[g.target].name()));
        s.condition = domain_condition(&g.domain, "d");
        script.statements.push(s);
    }
    script
}

/// A, B, ..., Z, AA, AB, ...
pub fn branch_name(i: usize) -> String {
    let letters = b"ABCDEFGHIJKLMNOPQRSTUVWXYZ";
    let mut n = i;
    let mut s = Vec::new();
    loop {
        s.push(letters[n % 26]);
        if n < 26 {
            break;
        }
        n = n / 26 - 1;
    }
    s.reverse();
    String::from_utf8(s).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vocabulary::Primitive;

    fn entry(primitive: Primitive, target: Option<usize>, intervals: Vec<(f64, f64)>) -> FlatEntry {
        FlatEntry {
            resource: 3,
            motor: 0,
            association: Association { primitive, target },
            domain: Domain { intervals },
        }
    }

    #[test]
    fn overlapping_fits_meet_in_the_middle_of_their_overlap() {
        // Fitted one by one (the tree classifier), pointing reaches up to
        // 3.85 and waving down to 3.83: rounded on their own and separated,
        // waving would start at 4.0, 0.2 m from where the two met.
        let mut flat = vec![
            entry(
                Primitive::PointToward,
                Some(1),
                vec![(f64::NEG_INFINITY, 3.85)],
            ),
            entry(Primitive::Waving, None, vec![(3.83, 4.15)]),
            entry(Primitive::ArmFreeze, None, vec![(4.15, f64::INFINITY)]),
        ];
        round_and_separate(&mut flat, 0.1);
        assert_eq!(flat[0].domain.intervals, vec![(f64::NEG_INFINITY, 3.8)]);
        assert_eq!(flat[1].domain.intervals, vec![(3.8, 4.2)]);
        // An open end meets a closed one (`d > 4.2` is strict).
        assert_eq!(flat[2].domain.intervals, vec![(4.2, f64::INFINITY)]);
    }

    fn on(resource: usize, e: FlatEntry) -> FlatEntry {
        FlatEntry { resource, ..e }
    }

    #[test]
    fn a_group_meets_its_neighbour_where_the_gaze_switched() {
        // The head switches from the stand to the visitor at 1.5, the
        // trunk (aliased while the two line up) at 1.8: the intersections
        // would leave both free over [1.5, 1.8].
        let (rotation, head) = (0, 2);
        let inf = f64::INFINITY;
        let flat = vec![
            on(
                rotation,
                entry(Primitive::TurnToward, Some(0), vec![(1.8, inf)]),
            ),
            on(
                rotation,
                entry(Primitive::TurnToward, Some(1), vec![(-inf, 1.8)]),
            ),
            on(head, entry(Primitive::LookAt, Some(0), vec![(1.5, inf)])),
            on(head, entry(Primitive::LookAt, Some(1), vec![(-inf, 1.5)])),
        ];
        let groups = group(&flat, 0.3, (0.5, 6.0), 0.1);
        assert_eq!(groups.len(), 2, "{groups:?}");
        let visitor = groups.iter().find(|g| g.target == 0).unwrap();
        let stand = groups.iter().find(|g| g.target == 1).unwrap();
        assert_eq!(visitor.domain.intervals, vec![(1.5, inf)]);
        assert_eq!(stand.domain.intervals, vec![(-inf, 1.5)]);
        // Without the gaze, the disagreement stays a gap.
        let groups = group(
            &flat[..2]
                .iter()
                .cloned()
                .chain([
                    on(3, entry(Primitive::PointToward, Some(0), vec![(1.5, inf)])),
                    on(3, entry(Primitive::PointToward, Some(1), vec![(-inf, 1.5)])),
                ])
                .collect::<Vec<_>>(),
            0.3,
            (0.5, 6.0),
            0.1,
        );
        let visitor = groups.iter().find(|g| g.target == 0).unwrap();
        assert_eq!(visitor.domain.intervals, vec![(1.8, inf)]);
    }

    #[test]
    fn an_interval_inside_another_is_left_to_the_sweep() {
        let mut flat = vec![
            entry(Primitive::ArmFreeze, None, vec![(1.0, 5.0)]),
            entry(Primitive::Waving, None, vec![(2.0, 3.0)]),
        ];
        round_and_separate(&mut flat, 0.1);
        assert_eq!(flat[0].domain.intervals, vec![(1.0, 5.0)]);
        assert!(flat[1].domain.intervals.is_empty());
    }
}
