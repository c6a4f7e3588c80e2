//! Tracing on the host: the [`playful_trace`] runtime re-exported, plus
//! [`Recorder`], the growable recorder that `codegen trace`, the simulator
//! and the tests share (one tracer for every host tool), and the names that
//! turn a recording into a dump or into `primitive target` labels.

pub use playful_trace::{
    write_event, write_header, Event, Names, NoTracer, NodeName, Ring, Tracer, DUMP_MAGIC,
};

use crate::interp::command_of;
use crate::ir::{FeatureId, NodeId, NodeKind, Program};

/// What one tick reported.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TickRecord {
    /// The features read, in the order reported.
    pub features: Vec<(FeatureId, f64)>,
    /// Every node's activation, by node index.
    pub active: Vec<bool>,
    /// Every resource's winning node and whether its command changed, by
    /// resource index.
    pub winners: Vec<(Option<NodeId>, bool)>,
}

/// A tracer that keeps every tick (host tools and tests).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Recorder {
    /// The ticks recorded, oldest first.
    pub ticks: Vec<TickRecord>,
}

impl Recorder {
    fn last(&mut self) -> &mut TickRecord {
        if self.ticks.is_empty() {
            self.ticks.push(TickRecord::default());
        }
        let n = self.ticks.len() - 1;
        &mut self.ticks[n]
    }

    /// The recording as the event sequence a [`Ring`] would hold.
    pub fn events(&self) -> Vec<Event> {
        let mut out = Vec::new();
        for (t, rec) in self.ticks.iter().enumerate() {
            let mut ring = Collect(&mut out);
            ring.push(Event::Tick(t as u32));
            for &(f, v) in &rec.features {
                ring.feature(f, v);
            }
            for (n, &a) in rec.active.iter().enumerate() {
                ring.activation(n, a);
            }
            for (r, &(w, c)) in rec.winners.iter().enumerate() {
                ring.winner(r, w, c);
            }
        }
        out
    }

    /// The recording in the dump format of [`playful_trace`] (CSV).
    pub fn to_csv(&self, program: &Program) -> String {
        let mut s = String::new();
        OwnedNames::new(program).with(|names| {
            let _ = write_header(names, &mut s);
        });
        for e in self.events() {
            let _ = write_event(&e, &mut s);
        }
        s
    }

    /// Per tick, per resource: the winner's `(primitive, target)` names
    /// (target `""` when untargeted), none when free.
    pub fn commands_named(&self, program: &Program) -> Vec<Vec<Option<(String, String)>>> {
        self.ticks
            .iter()
            .map(|t| {
                t.winners
                    .iter()
                    .map(|(w, _)| w.and_then(|n| command_names(program, n)))
                    .collect()
            })
            .collect()
    }
}

struct Collect<'a>(&'a mut Vec<Event>);

impl Collect<'_> {
    fn push(&mut self, e: Event) {
        self.0.push(e);
    }
}

impl Tracer for Collect<'_> {
    fn feature(&mut self, feature: usize, value: f64) {
        self.push(Event::Feature {
            feature: feature.min(u16::MAX as usize) as u16,
            value,
        });
    }
    fn activation(&mut self, node: usize, active: bool) {
        self.push(Event::Activation {
            node: node.min(u16::MAX as usize) as u16,
            active,
        });
    }
    fn winner(&mut self, resource: usize, node: Option<usize>, changed: bool) {
        self.push(Event::Winner {
            resource: resource.min(u16::MAX as usize) as u16,
            node: node.map(|n| n.min(u16::MAX as usize) as u16),
            changed,
        });
    }
}

impl Tracer for Recorder {
    fn begin(&mut self) {
        self.ticks.push(TickRecord::default());
    }
    fn feature(&mut self, feature: usize, value: f64) {
        self.last().features.push((feature, value));
    }
    fn activation(&mut self, node: usize, active: bool) {
        let last = self.last();
        if last.active.len() <= node {
            last.active.resize(node + 1, false);
        }
        last.active[node] = active;
    }
    fn winner(&mut self, resource: usize, node: Option<usize>, changed: bool) {
        let last = self.last();
        if last.winners.len() <= resource {
            last.winners.resize(resource + 1, (None, false));
        }
        last.winners[resource] = (node, changed);
    }
}

/// The command a motor node gives, by names: `(primitive, target)`, the
/// target `""` when the primitive is untargeted.
pub fn command_names(program: &Program, node: NodeId) -> Option<(String, String)> {
    let lib = &program.library;
    let c = command_of(program, node)?;
    let prim = lib.motors.get(c.motor)?.name.clone();
    let target = c
        .target
        .and_then(|t| lib.targets.get(t))
        .map(|t| t.name.clone())
        .unwrap_or_default();
    Some((prim, target))
}

/// One node's names, owned: name, target, resource, parent.
type NodeRow = (String, Option<String>, Option<usize>, Option<usize>);

/// The names of a program, owned, for [`Names`].
#[derive(Debug, Clone, PartialEq)]
pub struct OwnedNames {
    features: Vec<String>,
    resources: Vec<String>,
    nodes: Vec<NodeRow>,
}

impl OwnedNames {
    /// The program's features, resources and nodes.
    pub fn new(program: &Program) -> OwnedNames {
        let lib = &program.library;
        let nodes = program
            .nodes
            .iter()
            .map(|n| {
                let (name, resource) = match n.kind {
                    NodeKind::Branch(b) => (program.branches.get(b).map(|x| x.name.clone()), None),
                    NodeKind::Motor { motor, .. } => {
                        let m = lib.motors.get(motor);
                        (m.map(|m| m.name.clone()), m.map(|m| m.resource))
                    }
                    NodeKind::Sensor { sensor, .. } => {
                        (lib.sensors.get(sensor).map(|s| s.name.clone()), None)
                    }
                };
                // Motor nodes: the command's target (targeted primitives
                // only); sensors: the target fed; branches: the one in effect.
                let target = match n.kind {
                    NodeKind::Motor { motor, .. } => {
                        if lib.motors.get(motor).is_some_and(|m| m.targeted) {
                            n.target
                        } else {
                            None
                        }
                    }
                    NodeKind::Sensor { out, .. } => Some(out),
                    NodeKind::Branch(_) => n.target,
                }
                .and_then(|t| lib.targets.get(t))
                .map(|t| t.name.clone());
                (name.unwrap_or_default(), target, resource, n.parent)
            })
            .collect();
        OwnedNames {
            features: lib.features.iter().map(|f| f.name.clone()).collect(),
            resources: lib.resources.iter().map(|r| r.name.clone()).collect(),
            nodes,
        }
    }

    /// Calls `f` with the [`Names`] view of these names.
    pub fn with<R>(&self, f: impl FnOnce(&Names<'_>) -> R) -> R {
        let features: Vec<&str> = self.features.iter().map(String::as_str).collect();
        let resources: Vec<&str> = self.resources.iter().map(String::as_str).collect();
        let nodes: Vec<NodeName<'_>> = self
            .nodes
            .iter()
            .map(|(name, target, resource, parent)| NodeName {
                name,
                target: target.as_deref(),
                resource: *resource,
                parent: *parent,
            })
            .collect();
        f(&Names {
            features: &features,
            resources: &resources,
            nodes: &nodes,
        })
    }
}

/// Formats `events` as dump rows (no header).
pub fn events_csv(events: &[Event]) -> String {
    let mut s = String::new();
    for e in events {
        let _ = write_event(e, &mut s);
    }
    s
}
