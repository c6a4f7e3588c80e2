//! Structure: which associations a script can command and how it groups
//! them into branches.
//!
//! * An **association** is a (resource, canonical primitive, target) a motor
//!   node of the expanded tree commands (target `""` for untargeted
//!   primitives), whatever the statement's spelling or alias.
//! * A **branch use** is an outermost use of a branch (depth 0 in the
//!   expanded tree): its target and the sorted set of associations below it.
//!   How a branch is factored inside (`B: A, point_toward` or the same three
//!   primitives listed flat) is naming, not structure, so nested uses do not
//!   count; branch names do not count either.
//! * The structures **match** when the two scripts have the same
//!   associations and the same branch uses.

use std::collections::BTreeSet;
use std::fmt;

use playful::ir::{Node, NodeKind};
use playful::Program;
use serde::{Deserialize, Serialize};

/// One association: resource, canonical primitive, target (`""` when the
/// primitive is untargeted).
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct Association {
    /// Resource name.
    pub resource: String,
    /// Canonical primitive name.
    pub primitive: String,
    /// Target name, `""` for untargeted primitives.
    pub target: String,
}

impl fmt::Display for Association {
    /// `resource: primitive target` or `resource: primitive`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.target.is_empty() {
            write!(f, "{}: {}", self.resource, self.primitive)
        } else {
            write!(f, "{}: {} {}", self.resource, self.primitive, self.target)
        }
    }
}

/// The association a motor node commands (`None` for other nodes).
pub fn association_of(program: &Program, node: &Node) -> Option<Association> {
    let lib = &program.library;
    let NodeKind::Motor { motor, .. } = node.kind else {
        return None;
    };
    let m = lib.motors.get(motor)?;
    let resource = lib.resources.get(m.resource)?.name.clone();
    let target = if m.targeted {
        node.target
            .and_then(|t| lib.targets.get(t))
            .map(|t| t.name.clone())
            .unwrap_or_default()
    } else {
        String::new()
    };
    Some(Association {
        resource,
        primitive: m.name.clone(),
        target,
    })
}

/// Every association a program's motor nodes can command.
pub fn associations(program: &Program) -> BTreeSet<Association> {
    program
        .nodes
        .iter()
        .filter_map(|n| association_of(program, n))
        .collect()
}

/// One outermost branch use: its target (`""` when untargeted) and the
/// associations below it.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub struct BranchUse {
    /// The use's target.
    pub target: String,
    /// The sorted associations of the motor nodes below it.
    pub associations: Vec<Association>,
}

impl fmt::Display for BranchUse {
    /// `target: assoc, assoc`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let members: Vec<String> = self.associations.iter().map(|a| a.to_string()).collect();
        write!(f, "{}: {}", self.target, members.join(", "))
    }
}

/// The outermost branch uses of a program, sorted.
pub fn branch_uses(program: &Program) -> Vec<BranchUse> {
    let lib = &program.library;
    let mut uses = Vec::new();
    for (i, n) in program.nodes.iter().enumerate() {
        if !matches!(n.kind, NodeKind::Branch(_)) || n.depth != 0 {
            continue;
        }
        let target = n
            .target
            .and_then(|t| lib.targets.get(t))
            .map(|t| t.name.clone())
            .unwrap_or_default();
        let mut members: Vec<Association> = program
            .nodes
            .get(i + 1..n.end)
            .unwrap_or(&[])
            .iter()
            .filter_map(|m| association_of(program, m))
            .collect();
        members.sort();
        members.dedup();
        uses.push(BranchUse {
            target,
            associations: members,
        });
    }
    uses.sort();
    uses
}

/// How the structures of a learned script and the truth compare.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Structure {
    /// Same associations and same branch uses.
    pub structure_match: bool,
    /// Associations only the truth has.
    pub missing_associations: Vec<String>,
    /// Associations only the learned script has.
    pub extra_associations: Vec<String>,
    /// Branch uses only the truth has.
    pub missing_branches: Vec<String>,
    /// Branch uses only the learned script has.
    pub extra_branches: Vec<String>,
}

/// Compares the structures of `learned` and `truth`.
pub fn structure(learned: &Program, truth: &Program) -> Structure {
    let (la, ta) = (associations(learned), associations(truth));
    let missing_associations: Vec<String> = ta.difference(&la).map(|a| a.to_string()).collect();
    let extra_associations: Vec<String> = la.difference(&ta).map(|a| a.to_string()).collect();
    let (lb, tb) = (branch_uses(learned), branch_uses(truth));
    let missing_branches: Vec<String> = tb
        .iter()
        .filter(|b| !lb.contains(b))
        .map(|b| b.to_string())
        .collect();
    let extra_branches: Vec<String> = lb
        .iter()
        .filter(|b| !tb.contains(b))
        .map(|b| b.to_string())
        .collect();
    Structure {
        structure_match: missing_associations.is_empty()
            && extra_associations.is_empty()
            && lb == tb,
        missing_associations,
        extra_associations,
        missing_branches,
        extra_branches,
    }
}
