//! Reaction delays: every change of a resource's decided command (a
//! "switch") takes effect after a delay drawn for that switch, log-normal
//! around the person's median for the resource and clipped to 0.15–0.5 s.
//! Each resource keeps its own queue; a switch never overtakes an earlier
//! one of the same resource (it takes effect at least one tick after it).

use std::collections::VecDeque;

use rand_chacha::ChaCha8Rng;

use crate::control::{MotorCommands, Resource};
use crate::human::standard_normal;

/// Shortest per-switch delay, s.
pub const MIN_DELAY: f64 = 0.15;
/// Longest per-switch delay, s.
pub const MAX_DELAY: f64 = 0.5;

/// Whether `a` and `b` command `resource` alike.
pub fn same(resource: Resource, a: &MotorCommands, b: &MotorCommands) -> bool {
    a.label(resource) == b.label(resource)
}

/// Copies `resource`'s command from `from` into `to`.
pub fn copy(resource: Resource, from: &MotorCommands, to: &mut MotorCommands) {
    match resource {
        Resource::WheelsRotation => to.rotation = from.rotation,
        Resource::WheelsTranslation => to.translation = from.translation,
        Resource::Head => to.head = from.head,
        Resource::Arm => to.arm = from.arm,
    }
}

/// The per-resource delay queues of one person.
#[derive(Debug, Clone)]
pub struct Reaction {
    medians: [f64; 4],
    spread: f64,
    decided: MotorCommands,
    effective: MotorCommands,
    /// Per resource: (time it takes effect, command) in order.
    pending: [VecDeque<(f64, MotorCommands)>; 4],
    last_due: [f64; 4],
}

impl Reaction {
    /// Everything free at first; `medians` in [`Resource::ALL`] order.
    pub fn new(medians: [f64; 4], spread: f64) -> Self {
        Self {
            medians,
            spread,
            decided: MotorCommands::FREE,
            effective: MotorCommands::FREE,
            pending: Default::default(),
            last_due: [f64::NEG_INFINITY; 4],
        }
    }

    /// The delay of one switch of resource `r`, s.
    fn draw(&self, r: usize, rng: &mut ChaCha8Rng) -> f64 {
        let d = self.medians[r] * (self.spread * standard_normal(rng)).exp();
        if d.is_finite() {
            d.clamp(MIN_DELAY, MAX_DELAY)
        } else {
            self.medians[r].clamp(MIN_DELAY, MAX_DELAY)
        }
    }

    /// Takes the commands decided at time `t` (tick length `dt`); returns
    /// the commands in effect at `t`.
    pub fn step(
        &mut self,
        t: f64,
        dt: f64,
        decided: MotorCommands,
        rng: &mut ChaCha8Rng,
    ) -> MotorCommands {
        for (r, resource) in Resource::ALL.into_iter().enumerate() {
            if !same(resource, &decided, &self.decided) {
                let due = (t + self.draw(r, rng)).max(self.last_due[r] + dt);
                self.last_due[r] = due;
                self.pending[r].push_back((due, decided));
            }
            // Half a tick of slack: `due` and `t` are sums of float steps.
            while let Some(&(due, c)) = self.pending[r].front() {
                if due > t + 0.5 * dt {
                    break;
                }
                copy(resource, &c, &mut self.effective);
                self.pending[r].pop_front();
            }
        }
        self.decided = decided;
        self.effective
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::{Head, Target};
    use rand::SeedableRng;

    #[test]
    fn switches_are_delayed_in_order_within_the_bounds() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut r = Reaction::new([0.25; 4], 0.8);
        let look = |t| MotorCommands {
            head: Some(Head::LookAt(t)),
            ..MotorCommands::FREE
        };
        let dt = 0.01;
        let mut effective = Vec::new();
        for k in 0..300 {
            // A flip every 5 ticks: faster than any delay.
            let c = if (k / 5) % 2 == 0 {
                look(Target::Visitor)
            } else {
                look(Target::Stand)
            };
            effective.push(r.step(
                k as f64 * dt,
                dt,
                if k < 100 { c } else { look(Target::Stand) },
                &mut rng,
            ));
        }
        assert!(effective[..15].iter().all(|c| *c == MotorCommands::FREE));
        assert_eq!(*effective.last().unwrap(), look(Target::Stand));
        let changes = effective.windows(2).filter(|w| w[0] != w[1]).count();
        assert_eq!(changes, 20, "every switch is executed once, none merged");
    }
}
