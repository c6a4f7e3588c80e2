//! One demonstration of one truth script, decoded: per resource, the share
//! of frames whose decoded association is the label, and the most frequent
//! confusions; then the learned script and its reaction delays.
//!
//! ```text
//! cargo run --release -p stand-sim --example diagnose -- SCRIPT.pf [realistic|ideal|wide] [SEED]
//! ```
//!
//! Environment:
//! * `DIAGNOSE_VISITOR=approach|pass-by|return` (default approach), or
//!   `pool`: the harness's three pooled demonstrations (script, delays and
//!   segments only);
//! * `DIAGNOSE_SEGMENTS=RESOURCE`: that resource's decoded segments;
//! * `DIAGNOSE_FRAMES=RESOURCE[:STEP]`: every STEP-th frame (default 10) of
//!   that resource: time, `d`, body position and speed, distances to the
//!   targets, the walk memory, every association's squared residual r²
//!   (capped at 99.9), the label and the decoded association: what each
//!   inverse model makes of the motion, frame by frame.

use std::collections::BTreeMap;

use lrpd_core::vocabulary::{Primitive, Resource, Target};
use lrpd_core::{residual_sq, Association, InverseParams};
use playful::Library;
use stand_sim::scenario::{self, HumanKind};
use stand_sim::Behavior;
use stand_sim::WorldConfig;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = args
        .first()
        .ok_or("usage: diagnose SCRIPT.pf [realistic|ideal|wide] [SEED]")?;
    let kind = args
        .get(1)
        .map(|k| HumanKind::from_name(k).ok_or("realistic, ideal or wide"))
        .transpose()?
        .unwrap_or_default();
    let seed: u64 = args.get(2).map(|s| s.parse()).transpose()?.unwrap_or(1);
    let text = std::fs::read_to_string(path)?;
    let truth = playful::compile_str(path, &text, &Library::pepper())?;
    let world = WorldConfig::default();
    if std::env::var("DIAGNOSE_VISITOR").as_deref() == Ok("pool") {
        return pooled(kind, &truth, &world, seed);
    }
    let behavior = match std::env::var("DIAGNOSE_VISITOR").as_deref() {
        Err(_) | Ok("approach") => Behavior::Approach,
        Ok("pass-by") => Behavior::PassBy,
        Ok("return") => Behavior::Return,
        Ok(other) => {
            return Err(
                format!("DIAGNOSE_VISITOR={other}: approach, pass-by, return or pool").into(),
            )
        }
    };
    let mut visitor = scenario::visitor_for(kind, behavior, &world, seed)?;
    let setup = harness_setup(kind, &truth, &world, seed)?;
    let rec = scenario::demonstrate_as(kind, &truth, &world, &mut *visitor, setup.as_ref(), seed)?;
    let learned = lrpd_core::learn(&rec.demonstration, &Library::pepper(), &Default::default())?;
    for r in &learned.report.resources {
        let mut decoded = vec![String::new(); rec.demonstration.frames.len()];
        for s in &r.segments {
            for d in decoded.iter_mut().take(s.end + 1).skip(s.start) {
                *d = s.association.clone();
            }
        }
        let labels: Vec<String> = rec
            .labels
            .iter()
            .filter(|l| l.resource.name() == r.resource)
            .map(|l| l.label.map_or("free".to_string(), |l| l.to_string()))
            .collect();
        let mut confusion: BTreeMap<(String, String), usize> = BTreeMap::new();
        for (d, l) in decoded.iter().zip(&labels) {
            *confusion.entry((l.clone(), d.clone())).or_default() += 1;
        }
        let same: usize = confusion
            .iter()
            .filter(|((l, d), _)| l == d)
            .map(|(_, n)| n)
            .sum();
        println!(
            "{}: {:.3} of frames",
            r.resource,
            same as f64 / labels.len().max(1) as f64
        );
        let mut wrong: Vec<_> = confusion.iter().filter(|((l, d), _)| l != d).collect();
        wrong.sort_by(|a, b| b.1.cmp(a.1));
        for ((l, d), n) in wrong.iter().take(4) {
            println!("    label {l:<22} decoded {d:<22} {n} frames");
        }
    }
    segments(&learned);
    if let Ok(spec) = std::env::var("DIAGNOSE_FRAMES") {
        frames(&rec, &learned, &spec)?;
    }
    script(&learned);
    Ok(())
}

/// `DIAGNOSE_SEGMENTS`: that resource's decoded segments of 10 frames or more.
fn segments(learned: &lrpd_core::Learned) {
    let Ok(which) = std::env::var("DIAGNOSE_SEGMENTS") else {
        return;
    };
    for r in learned
        .report
        .resources
        .iter()
        .filter(|r| r.resource == which)
    {
        for s in r.segments.iter().filter(|s| s.end - s.start >= 10) {
            println!(
                "    {:<24} t {:6.2}-{:6.2}  d {:.2}-{:.2}",
                s.association, s.t[0], s.t[1], s.d[0], s.d[1]
            );
        }
    }
}

/// The learned script and its reaction delays.
fn script(learned: &lrpd_core::Learned) {
    println!("{}", learned.text);
    for d in &learned.report.delays {
        println!("delay {}: {:.2} s", d.resource, d.delay_s);
    }
}

/// The start pose the robustness harness gives a realistic or wide
/// person (the ideal demonstrator's own default otherwise).
fn harness_setup(
    kind: HumanKind,
    truth: &playful::Program,
    world: &WorldConfig,
    seed: u64,
) -> Result<Option<scenario::DemonstratorSetup>, Box<dyn std::error::Error>> {
    Ok(match kind {
        HumanKind::Ideal => None,
        _ => Some(scenario::default_setup(kind, truth, world, seed)?),
    })
}

/// `DIAGNOSE_VISITOR=pool`: the three demonstrations the robustness
/// harness pools (approach, pass-by and return visitors, one start pose),
/// learned together: the script, the delays and, with `DIAGNOSE_SEGMENTS`,
/// that resource's segments (time within their own recording).
fn pooled(
    kind: HumanKind,
    truth: &playful::Program,
    world: &WorldConfig,
    seed: u64,
) -> Result<(), Box<dyn std::error::Error>> {
    let setup = harness_setup(kind, truth, world, seed)?;
    let mut demos = Vec::new();
    for behavior in [Behavior::Approach, Behavior::PassBy, Behavior::Return] {
        let mut visitor = scenario::visitor_for(kind, behavior, world, seed)?;
        let rec =
            scenario::demonstrate_as(kind, truth, world, &mut *visitor, setup.as_ref(), seed)?;
        demos.push(rec.demonstration);
    }
    let learned = lrpd_core::learn_pooled(&demos, &Library::pepper(), &Default::default())?;
    segments(&learned);
    script(&learned);
    Ok(())
}

/// The `DIAGNOSE_FRAMES` table of one resource.
fn frames(
    rec: &stand_sim::Recording,
    learned: &lrpd_core::Learned,
    spec: &str,
) -> Result<(), Box<dyn std::error::Error>> {
    let (name, step) = spec.split_once(':').unwrap_or((spec, "10"));
    let resource =
        Resource::from_name(name).ok_or(format!("DIAGNOSE_FRAMES: no resource {name}"))?;
    let step: usize = step.parse::<usize>()?.max(1);
    let report = learned
        .report
        .resources
        .iter()
        .find(|r| r.resource == name)
        .ok_or(format!("DIAGNOSE_FRAMES: {name} was not decoded"))?;
    let features = lrpd_core::frame_features(&rec.demonstration);
    let mut decoded = vec![String::new(); features.len()];
    for s in &report.segments {
        for d in decoded.iter_mut().take(s.end + 1).skip(s.start) {
            *d = s.association.clone();
        }
    }
    let labels: Vec<String> = rec
        .labels
        .iter()
        .filter(|l| l.resource == resource)
        .map(|l| l.label.map_or("free".to_string(), |l| l.to_string()))
        .collect();
    let associations: Vec<Association> = Primitive::ALL
        .into_iter()
        .filter(|p| p.resource() == resource)
        .flat_map(|p| {
            let targets: Vec<Option<usize>> = if p.targeted() {
                Target::ALL.iter().map(|t| Some(t.index())).collect()
            } else {
                vec![None]
            };
            targets.into_iter().map(move |target| Association {
                primitive: p,
                target,
            })
        })
        .collect();
    let head: Vec<String> = associations
        .iter()
        .map(|a| a.label(a.primitive.name()))
        .collect();
    println!("{name}: r² of {}", head.join(" | "));
    let params = InverseParams::default();
    for (i, f) in features.iter().enumerate().step_by(step) {
        let r2: String = associations
            .iter()
            .map(|a| format!(" {:5.1}", residual_sq(*a, f, &params).min(99.9)))
            .collect();
        println!(
            "{:7.2} d {:5.2} body ({:5.2}, {:5.2}) v {:4.2} dist {:4.2} {:4.2} {:4.2} walked {} |{r2} | {:<22} {}",
            f.t,
            f.d,
            f.body.x,
            f.body.y,
            f.velocity.norm(),
            f.distances[0],
            f.distances[1],
            f.distances[2],
            f.walked_toward,
            labels.get(i).map_or("", String::as_str),
            decoded[i]
        );
        if resource == Resource::Head {
            // The gaze against the bearings (degrees): how it moves.
            println!(
                "          head {:7.1} body {:7.1} bearings {:7.1} {:7.1} {:7.1}",
                f.head_yaw.to_degrees(),
                f.body_yaw.to_degrees(),
                f.bearings[0].to_degrees(),
                f.bearings[1].to_degrees(),
                f.bearings[2].to_degrees()
            );
        }
    }
    Ok(())
}
