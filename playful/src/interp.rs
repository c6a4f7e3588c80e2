//! The reference interpreter: ticks a checked [`Program`] against a world
//! state, deterministically, with no threads and no clock of its own.
//!
//! Each tick, for every node in depth-first declaration order:
//! 1. a node is **active** when its parent is active, its `whenever`
//!    condition definitely holds and its priority is `>= 0`;
//! 2. its priority is the value of the first clause of its chain whose `if`
//!    holds (a chain where none holds disables the node); a statement without
//!    `priority of` has priority 1;
//! 3. an active motor node is a candidate for its primitive's resource; each
//!    resource goes to the candidate whose priority path (root first) is
//!    greatest in lexicographic order — priorities are compared along the
//!    tree path, parent first. When the paths tie (equal up to the shorter
//!    one), the node declared first wins.
//!
//! Conditions use three-valued logic: a comparison on a NaN feature is
//! neither true nor false, `not` keeps it unknown, and a node activates only
//! when its condition is definitely true — so nothing activates on a NaN.
//!
//! A resource's command is its winner's primitive, target (for targeted
//! primitives) and arguments. A command that differs from the previous tick's
//! is reported as stopped (the old one) and started (the new one).

use crate::ir::*;
use crate::library::Literal;
use playful_trace::{NoTracer, Tracer};

/// What the interpreter reads from the robot's world state.
pub trait World {
    /// The current value of a numeric feature.
    fn feature(&self, feature: FeatureId) -> f64;
    /// The current value of a named evaluation of `target` (for targeted
    /// evaluations) with its full argument set.
    fn evaluate(&self, eval: EvalId, target: Option<TargetId>, args: &[(String, Literal)]) -> bool;
}

/// A world given by a vector of feature values and one value per evaluation
/// (the same whatever the target and arguments).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SimpleWorld {
    /// Feature values, by [`FeatureId`].
    pub features: Vec<f64>,
    /// Evaluation results, by [`EvalId`] (missing ones are false).
    pub evaluations: Vec<bool>,
}

impl World for SimpleWorld {
    fn feature(&self, feature: FeatureId) -> f64 {
        self.features.get(feature).copied().unwrap_or(f64::NAN)
    }

    fn evaluate(&self, eval: EvalId, _: Option<TargetId>, _: &[(String, Literal)]) -> bool {
        self.evaluations.get(eval).copied().unwrap_or(false)
    }
}

/// What one resource is commanded to do.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Command {
    /// The motor primitive.
    pub motor: MotorId,
    /// Its target, for targeted primitives.
    pub target: Option<TargetId>,
    /// Its argument set ([`Program::arg_sets`]).
    pub args: ArgSetId,
}

/// The result of one tick.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Step {
    /// Per resource (by [`ResourceId`]): the winning command, or none.
    pub commands: Vec<Option<Command>>,
    /// Commands that started this tick, by resource order.
    pub started: Vec<(ResourceId, Command)>,
    /// Commands that stopped this tick, by resource order.
    pub stopped: Vec<(ResourceId, Command)>,
    /// Active sensor statements: the sensor and the target it feeds, in
    /// declaration order, without repeats.
    pub sensors: Vec<(SensorId, TargetId)>,
}

/// Runs a program tick by tick.
#[derive(Debug, Clone)]
pub struct Interpreter {
    program: Program,
    paths: Vec<Vec<NodeId>>,
    resource_of: Vec<Option<ResourceId>>,
    active: Vec<bool>,
    prio: Vec<f64>,
    best: Vec<Option<NodeId>>,
    step: Step,
    ticks: u64,
    used_features: Vec<FeatureId>,
}

impl Interpreter {
    /// An interpreter at tick 0 (every resource free).
    pub fn new(program: Program) -> Interpreter {
        let n = program.nodes.len();
        let paths = (0..n).map(|i| program.path(i)).collect();
        let resource_of = program
            .nodes
            .iter()
            .map(|node| match node.kind {
                NodeKind::Motor { motor, .. } => {
                    program.library.motors.get(motor).map(|m| m.resource)
                }
                _ => None,
            })
            .collect();
        let nres = program.library.resources.len();
        Interpreter {
            paths,
            resource_of,
            active: vec![false; n],
            prio: vec![0.0; n],
            best: vec![None; nres],
            step: Step {
                commands: vec![None; nres],
                ..Step::default()
            },
            ticks: 0,
            used_features: program.used_features(),
            program,
        }
    }

    /// The program being run.
    pub fn program(&self) -> &Program {
        &self.program
    }

    /// How many ticks have run.
    pub fn ticks(&self) -> u64 {
        self.ticks
    }

    /// Back to tick 0: every resource free, no transitions pending.
    pub fn reset(&mut self) {
        for c in &mut self.step.commands {
            *c = None;
        }
        self.step.started.clear();
        self.step.stopped.clear();
        self.step.sensors.clear();
        self.ticks = 0;
    }

    /// The last tick's result.
    pub fn last(&self) -> &Step {
        &self.step
    }

    /// Evaluates the whole tree once against `world`.
    pub fn tick<W: World + ?Sized>(&mut self, world: &W) -> &Step {
        self.tick_traced(world, &mut NoTracer)
    }

    /// [`Interpreter::tick`], telling `tracer` what happens (see
    /// [`playful_trace`]): the features the program uses, read once each in
    /// library order; every node's activation; every resource's winning node
    /// and whether its command changed. Compiled modules' `tick_traced` make
    /// the very same calls.
    pub fn tick_traced<W: World + ?Sized, T: Tracer + ?Sized>(
        &mut self,
        world: &W,
        tracer: &mut T,
    ) -> &Step {
        tracer.begin();
        for &f in &self.used_features {
            tracer.feature(f, world.feature(f));
        }
        let prog = &self.program;
        for b in &mut self.best {
            *b = None;
        }
        self.step.sensors.clear();
        let mut i = 0;
        while i < prog.nodes.len() {
            let node = &prog.nodes[i];
            let parent_active = node.parent.is_none_or(|p| self.active[p]);
            let mut on = parent_active
                && node
                    .condition
                    .as_ref()
                    .is_none_or(|c| holds(c, world, prog));
            if on {
                let p = priority(&node.priority, world, prog);
                self.prio[i] = p;
                on = p >= 0.0;
            }
            self.active[i] = on;
            if !on {
                // Nothing below an inactive node can be active.
                for j in i + 1..node.end.min(prog.nodes.len()) {
                    self.active[j] = false;
                }
                i = node.end.max(i + 1);
                continue;
            }
            match node.kind {
                NodeKind::Motor { .. } => {
                    if let Some(r) = self.resource_of[i] {
                        let better = match self.best[r] {
                            None => true,
                            Some(b) => self.beats(i, b),
                        };
                        if better {
                            self.best[r] = Some(i);
                        }
                    }
                }
                NodeKind::Sensor { sensor, out, .. } => {
                    if !self.step.sensors.contains(&(sensor, out)) {
                        self.step.sensors.push((sensor, out));
                    }
                }
                NodeKind::Branch(_) => {}
            }
            i += 1;
        }
        for (n, a) in self.active.iter().enumerate() {
            tracer.activation(n, *a);
        }
        self.step.started.clear();
        self.step.stopped.clear();
        for r in 0..self.best.len() {
            let new = self.best[r].and_then(|n| command_of(prog, n));
            let old = self.step.commands[r];
            tracer.winner(r, self.best[r], new != old);
            if new != old {
                if let Some(o) = old {
                    self.step.stopped.push((r, o));
                }
                if let Some(n) = new {
                    self.step.started.push((r, n));
                }
                self.step.commands[r] = new;
            }
        }
        self.ticks += 1;
        &self.step
    }

    /// Whether node `a` strictly beats node `b` (priority paths, root first).
    fn beats(&self, a: NodeId, b: NodeId) -> bool {
        let (pa, pb) = (&self.paths[a], &self.paths[b]);
        for (x, y) in pa.iter().zip(pb) {
            let (u, v) = (self.prio[*x], self.prio[*y]);
            if u > v {
                return true;
            }
            if u < v {
                return false;
            }
        }
        false
    }
}

/// The command a motor node gives.
pub fn command_of(prog: &Program, n: NodeId) -> Option<Command> {
    let node = prog.nodes.get(n)?;
    match node.kind {
        NodeKind::Motor { motor, args } => {
            let targeted = prog.library.motors.get(motor)?.targeted;
            Some(Command {
                motor,
                target: if targeted { node.target } else { None },
                args,
            })
        }
        _ => None,
    }
}

fn priority<W: World + ?Sized>(chain: &[PriorityClause], world: &W, prog: &Program) -> f64 {
    for c in chain {
        if c.condition.as_ref().is_none_or(|c| holds(c, world, prog)) {
            return c.value;
        }
    }
    f64::NEG_INFINITY
}

/// A world state as conditions read it (every evaluation is known).
struct Scene<'a, W: ?Sized> {
    world: &'a W,
    prog: &'a Program,
}

impl<W: World + ?Sized> Facts for Scene<'_, W> {
    fn feature(&self, feature: FeatureId) -> f64 {
        self.world.feature(feature)
    }

    fn evaluation(&self, eval: EvalId, target: Option<TargetId>, args: ArgSetId) -> Option<bool> {
        let args = self.prog.arg_sets.get(args).map_or(&[][..], Vec::as_slice);
        Some(self.world.evaluate(eval, target, args))
    }
}

/// Whether the condition definitely holds in `world` ([`Cond::definitely`]).
fn holds<W: World + ?Sized>(c: &Cond, world: &W, prog: &Program) -> bool {
    c.is(true, &Scene { world, prog })
}
