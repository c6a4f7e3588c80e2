//! The realistic demonstrator and visitor: measured properties of generated
//! runs fall in the ranges documented in `stand-sim/src/person/` and
//! `stand-sim/src/pedestrian.rs`, runs are seeded, and every Pepper truth script
//! in `examples/scripts/` demonstrates and learns without error.

use std::f64::consts::PI;

use playful::{compile_str, Library, Program};
use stand_sim::scenario::{self, DemonstratorSetup, HumanKind};
use stand_sim::Population;
use stand_sim::Resource;
use stand_sim::{
    record, wrap_angle, Arm, Behavior, MocapNoise, Pedestrian, PersonRun, Pose, Trajectory,
    VisitorMotion, WorldConfig,
};

const DEG: f64 = PI / 180.0;

fn program(text: &str) -> Program {
    compile_str("test.pf", text, &Library::pepper()).expect("script compiles")
}

fn run(text: &str, behavior: Behavior, seed: u64, setup: Option<&DemonstratorSetup>) -> PersonRun {
    let world = WorldConfig::default();
    let mut visitor = Pedestrian::sampled(behavior, &world, seed).expect("visitor");
    scenario::person_run(
        Population::Typical,
        &program(text),
        &world,
        &mut visitor,
        setup,
        seed,
    )
    .expect("run")
}

fn scripts_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/scripts")
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Per-switch delays of `resource`, seconds: the k-th change of the decided
/// command against the k-th change of the command in effect.
fn delays(run: &PersonRun, resource: Resource) -> Vec<f64> {
    let dt = run.trajectory.world.dt;
    let changes = |labels: Vec<_>| {
        let mut prev = None;
        let mut out = Vec::new();
        for (k, l) in labels.into_iter().enumerate() {
            if l != prev {
                out.push((k, l));
                prev = l;
            }
        }
        out
    };
    let decided = changes(run.decided.iter().map(|c| c.label(resource)).collect());
    let effective = changes(
        run.trajectory
            .ticks
            .iter()
            .map(|k| k.commands.label(resource))
            .collect(),
    );
    assert!(effective.len() <= decided.len());
    decided
        .iter()
        .zip(&effective)
        .map(|(d, e)| {
            assert_eq!(d.1, e.1, "switches are executed in order");
            (e.0 - d.0) as f64 * dt
        })
        .collect()
}

#[test]
fn per_switch_delays_are_human_and_the_head_reacts_first() {
    let text = std::fs::read_to_string(scripts_dir().join("greeter.pf")).unwrap();
    let (mut head_first, mut persons) = (0, 0);
    let (mut all_head, mut all_arm) = (Vec::new(), Vec::new());
    let mut all = Vec::new();
    for seed in 1..=30 {
        let r = run(&text, Behavior::Approach, seed, None);
        let mut head = delays(&r, Resource::Head);
        let mut arm = delays(&r, Resource::Arm);
        for resource in Resource::ALL {
            all.extend(delays(&r, resource));
        }
        if !head.is_empty() && !arm.is_empty() {
            persons += 1;
            all_head.extend(&head);
            all_arm.extend(&arm);
            if median(&mut head) < median(&mut arm) {
                head_first += 1;
            }
        }
    }
    let (lo, hi) = all
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    println!("{} delays in [{lo:.3}, {hi:.3}] s; head first in {head_first} of {persons}; medians head {:.3} arm {:.3}",
        all.len(), median(&mut all_head), median(&mut all_arm));
    assert!(all.len() > 100);
    assert!(
        lo >= 0.15 - 1e-9 && hi <= 0.5 + 0.0101,
        "delays in [{lo}, {hi}]"
    );
    assert!(hi - lo > 0.15, "delays vary per switch");
    assert!(persons >= 25 && head_first as f64 >= 0.75 * persons as f64);
    assert!(median(&mut all_head) + 0.03 < median(&mut all_arm));
}

/// Head yaw relative to the body at each tick.
fn head_relative(t: &Trajectory) -> Vec<f64> {
    t.ticks
        .iter()
        .map(|k| wrap_angle(k.head_yaw - k.pose.yaw))
        .collect()
}

#[test]
fn large_head_saccades_peak_at_250_to_400_deg_per_s() {
    let text = std::fs::read_to_string(scripts_dir().join("watcher.pf")).unwrap();
    let mut peaks = Vec::new();
    for seed in 1..=20 {
        let r = run(&text, Behavior::Approach, seed, None);
        let dt = r.trajectory.world.dt;
        let h = head_relative(&r.trajectory);
        for s in r
            .saccades
            .iter()
            .filter(|s| s.amplitude.abs() >= 40.0 * DEG)
        {
            let k0 = (s.t0 / dt).round() as usize;
            let k1 = ((s.t0 + s.duration) / dt).round() as usize + 2;
            let peak = (k0.max(2)..k1.min(h.len() - 2))
                .map(|k| (wrap_angle(h[k + 2] - h[k - 2]) / (4.0 * dt)).abs())
                .fold(0.0, f64::max);
            // Undershoot: the head lands short of where it aimed.
            peaks.push(peak / DEG);
        }
        assert!(r.saccades.iter().all(|s| s.peak <= 400.0 * DEG + 1e-9));
    }
    let (lo, hi) = peaks
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    println!(
        "{} large saccades, peak head speeds {lo:.0}-{hi:.0} deg/s",
        peaks.len()
    );
    assert!(peaks.len() >= 20);
    assert!(lo >= 245.0 && hi <= 410.0, "peaks {lo}-{hi} deg/s");
}

#[test]
fn waving_oscillates_at_1_2_to_2_hz_above_the_shoulder() {
    let text = "go_stop\ntargeting visitor: turn_toward\nwaving\n";
    let mut freqs = Vec::new();
    for seed in 1..=15 {
        let r = run(text, Behavior::Approach, seed, None);
        let t = &r.trajectory;
        let dt = t.world.dt;
        let waving: Vec<usize> = (0..t.ticks.len())
            .filter(|&k| t.ticks[k].commands.arm == Some(Arm::Waving))
            .collect();
        // From 1.5 s after the wave started, 8 s of it.
        let from = waving[0] + (1.5 / dt) as usize;
        let to = (from + (8.0 / dt) as usize).min(t.ticks.len());
        let lateral: Vec<f64> = t.ticks[from..to]
            .iter()
            .map(|k| {
                let v = k.hand.xy() - k.pose.position;
                let (s, c) = (-k.pose.yaw).sin_cos();
                s * v.x + c * v.y
            })
            .collect();
        let mean = lateral.iter().sum::<f64>() / lateral.len() as f64;
        let ups = lateral
            .windows(2)
            .filter(|w| w[0] < mean && w[1] >= mean)
            .count();
        let f = ups as f64 / ((to - from) as f64 * dt);
        let (lo, hi) = lateral
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        let above = t.ticks[from..to]
            .iter()
            .all(|k| k.hand.z > r.traits.shoulder_height);
        assert!(above, "seed {seed}: the hand waves above the shoulder");
        assert!(
            (0.18..=0.42).contains(&(hi - lo)),
            "seed {seed}: sweep {} m",
            hi - lo
        );
        assert!(
            (f - r.traits.wave_frequency).abs() < 0.1,
            "seed {seed}: {f} Hz"
        );
        freqs.push(f);
    }
    let (lo, hi) = freqs
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    println!("waving {lo:.2}-{hi:.2} Hz");
    assert!(lo >= 1.15 && hi <= 2.05);
}

/// Speeds over a sliding 1.1 s window (one stride: the sway cancels).
fn smoothed_speeds(t: &Trajectory) -> Vec<f64> {
    let dt = t.world.dt;
    let w = (1.1 / dt).round() as usize;
    (0..t.ticks.len().saturating_sub(w))
        .map(|k| (t.ticks[k + w].pose.position - t.ticks[k].pose.position).norm() / (w as f64 * dt))
        .collect()
}

#[test]
fn walking_peaks_at_the_personal_pace_accelerates_gently_and_stops_short() {
    let text = "targeting stand: go_toward\ntargeting stand: turn_toward\n";
    let world = WorldConfig::default();
    let mut peaks = Vec::new();
    for seed in 1..=20 {
        let r = run(text, Behavior::Approach, seed, None);
        let t = &r.trajectory;
        assert_eq!(
            t.agent.start,
            DemonstratorSetup::from_entrance(&world).start
        );
        let v = smoothed_speeds(t);
        let peak = v.iter().copied().fold(0.0, f64::max);
        let dt = t.world.dt;
        let lag = (0.5 / dt) as usize;
        let accel = (0..v.len().saturating_sub(lag))
            .map(|k| (v[k + lag] - v[k]).abs() / (lag as f64 * dt))
            .fold(0.0, f64::max);
        let last = t.ticks.last().unwrap().pose.position;
        let stop = nalgebra::distance(&last, &world.stand());
        println!("seed {seed}: pace {:.2} peak {peak:.2} m/s, accel {accel:.2} m/s², stop {stop:.2} m (wanted {:.2})",
            r.traits.peak_speed, r.traits.stop_distance[1]);
        assert!(peak <= r.traits.peak_speed + 0.05 && peak >= 0.7 * r.traits.peak_speed);
        assert!((0.45..=1.35).contains(&peak));
        assert!(accel <= 1.05, "seed {seed}: {accel} m/s²");
        assert!(
            (0.5..=1.1).contains(&stop),
            "seed {seed}: stopped {stop} m from the stand"
        );
        assert!((stop - r.traits.stop_distance[1]).abs() < 0.1);
        peaks.push(peak);
    }
    let (lo, hi) = peaks
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    assert!(lo < 0.8 && hi > 1.0, "paces vary per person: {lo}-{hi}");
}

#[test]
fn sideways_and_backward_walks_are_slower() {
    // Facing the stand while walking to the visitor coming in: backwards.
    let back = "targeting visitor: go_toward\ntargeting stand: turn_toward\n";
    let front = "targeting visitor: go_toward\ntargeting visitor: turn_toward\n";
    for seed in 1..=5 {
        let b = run(back, Behavior::Approach, seed, None);
        let f = run(front, Behavior::Approach, seed, None);
        // The first walk out toward the visitor coming in (before they meet).
        let first = |r: &PersonRun| {
            smoothed_speeds(&r.trajectory)[..400]
                .iter()
                .copied()
                .fold(0.0, f64::max)
        };
        let (pb, pf) = (first(&b), first(&f));
        assert!(
            pb < 0.85 * pf,
            "seed {seed}: backwards {pb} vs forwards {pf} m/s"
        );
    }
}

#[test]
fn standing_turns_come_in_steps_past_a_dead_band() {
    let text = "go_stop\ntargeting visitor: turn_toward\n";
    for seed in 1..=10 {
        let r = run(text, Behavior::PassBy, seed, None);
        let t = &r.trajectory;
        let dt = t.world.dt;
        let w = 5;
        let rate: Vec<f64> = (w..t.ticks.len() - w)
            .map(|k| {
                wrap_angle(t.ticks[k + w].pose.yaw - t.ticks[k - w].pose.yaw)
                    / (2.0 * w as f64 * dt)
            })
            .collect();
        let peak = rate.iter().map(|r| r.abs()).fold(0.0, f64::max) / DEG;
        let still = rate.iter().filter(|r| r.abs() < 5.0 * DEG).count() as f64 / rate.len() as f64;
        // Onsets of steps: the heading error to the (true) visitor then.
        let mut onset_errors = Vec::new();
        for k in 1..rate.len() {
            if rate[k].abs() >= 15.0 * DEG && rate[k - 1].abs() < 15.0 * DEG {
                let tick = &t.ticks[k + w];
                let to = tick.visitor - tick.pose.position;
                onset_errors.push(wrap_angle(to.y.atan2(to.x) - tick.pose.yaw).abs() / DEG);
            }
        }
        println!("seed {seed}: {} steps, peak {peak:.0} deg/s, still {still:.2}, onset errors {onset_errors:.0?}", r.stepping_turns);
        assert!(
            r.stepping_turns >= 3,
            "seed {seed}: {} steps",
            r.stepping_turns
        );
        assert!(
            (55.0..=125.0).contains(&peak),
            "seed {seed}: peak {peak} deg/s"
        );
        assert!(still > 0.3, "seed {seed}: turning all the time ({still})");
        assert!(
            onset_errors.iter().all(|&e| e >= 4.0),
            "seed {seed}: {onset_errors:?}"
        );
    }
}

fn visitor_path(
    behavior: Behavior,
    seed: u64,
    seconds: f64,
) -> (Pedestrian, Vec<nalgebra::Point2<f64>>) {
    let world = WorldConfig::default();
    let mut v = Pedestrian::sampled(behavior, &world, seed).unwrap();
    let mut path = vec![v.position()];
    for _ in 0..(seconds / world.dt) as usize {
        v.step(world.dt);
        path.push(v.position());
    }
    (v, path)
}

#[test]
fn pedestrians_walk_at_0_3_to_1_3_m_per_s_and_stop_where_documented() {
    let world = WorldConfig::default();
    let stand = world.stand();
    let dt = world.dt;
    for seed in 1..=20 {
        for behavior in [Behavior::Approach, Behavior::PassBy, Behavior::Return] {
            let (v, path) = visitor_path(behavior, seed, 90.0);
            let speeds: Vec<f64> = path.windows(2).map(|w| (w[1] - w[0]).norm() / dt).collect();
            let max = speeds.iter().copied().fold(0.0, f64::max);
            let mut moving: Vec<f64> = speeds.iter().copied().filter(|&s| s > 0.05).collect();
            let cruise = median(&mut moving);
            assert!(max <= 1.3 + 1e-9, "seed {seed} {behavior:?}: {max} m/s");
            assert!(
                cruise >= 0.28,
                "seed {seed} {behavior:?}: cruising at {cruise} m/s"
            );
            assert!((cruise - v.params().speed).abs() < 0.2 * v.params().speed + 0.05);
            let d: Vec<f64> = path.iter().map(|p| nalgebra::distance(p, &stand)).collect();
            let closest = d.iter().copied().fold(f64::MAX, f64::min);
            assert!(
                d[0] >= 5.3,
                "seed {seed} {behavior:?}: starts {} m away",
                d[0]
            );
            assert!(
                closest >= 0.44,
                "seed {seed} {behavior:?}: came within {closest} m of the stand"
            );
            // Where it stood still after walking in (not at the start).
            let entered = speeds.iter().position(|&s| s > 0.1).unwrap();
            // Still for a second or more (not a turn on the spot).
            let mut stood = Vec::new();
            let mut still_run = Vec::new();
            for k in entered..speeds.len() {
                if speeds[k] < 0.01 {
                    still_run.push(d[k]);
                } else {
                    if still_run.len() as f64 * dt >= 1.0 {
                        stood.append(&mut still_run);
                    }
                    still_run.clear();
                }
            }
            match behavior {
                Behavior::Approach | Behavior::Return => {
                    let range = if behavior == Behavior::Approach {
                        0.45..=0.6
                    } else {
                        0.68..=1.02
                    };
                    assert!(
                        stood.len() as f64 * dt >= 0.85 * v.params().dwell,
                        "seed {seed} {behavior:?}: stood {} s",
                        stood.len() as f64 * dt
                    );
                    assert!(
                        stood.iter().all(|x| range.contains(x)),
                        "seed {seed} {behavior:?}: stood at {stood:?}"
                    );
                    // Then it leaves.
                    assert!(
                        path.last().unwrap().x < 0.0,
                        "seed {seed} {behavior:?}: did not leave"
                    );
                }
                Behavior::PassBy => {
                    assert!((0.95..=1.55).contains(&closest), "seed {seed}: {closest}");
                    assert!(stood.is_empty());
                }
            }
        }
    }
}

#[test]
fn paths_are_curved() {
    // Heading changes while walking in (not a straight line).
    let mut curved = 0;
    for seed in 1..=10 {
        let (_, path) = visitor_path(Behavior::PassBy, seed, 20.0);
        let inside: Vec<_> = path.iter().filter(|p| (0.0..5.0).contains(&p.x)).collect();
        let ys: Vec<f64> = inside.iter().map(|p| p.y).collect();
        let (lo, hi) = ys
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        if hi - lo > 0.05 {
            curved += 1;
        }
    }
    assert!(curved >= 8, "{curved} of 10 curved");
}

#[test]
fn human_capture_has_5_mm_and_half_degree_noise_and_short_dropouts() {
    let r = run(
        "go_stop\ntargeting visitor: turn_toward\n",
        Behavior::Approach,
        3,
        None,
    );
    let t = &r.trajectory;
    let rec = record(t, &MocapNoise::human(3), "x").unwrap();
    let exact = t.to_demonstration("x");
    let n = exact.frames.len() as f64;
    let pos = (rec
        .demonstration
        .frames
        .iter()
        .zip(&exact.frames)
        .map(|(a, b)| (a.body.x - b.body.x).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    let ang = (rec
        .demonstration
        .frames
        .iter()
        .zip(&exact.frames)
        .map(|(a, b)| wrap_angle(a.head_yaw - b.head_yaw).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    assert!((pos - 0.005).abs() < 0.0005, "position noise {pos}");
    assert!(
        (ang / DEG - 0.5).abs() < 0.05,
        "angle noise {} deg",
        ang / DEG
    );
    // Dropout runs of the body marker: 1-8 frames.
    let mut runs = Vec::new();
    let mut len = 0;
    for row in &rec.mocap.rows {
        if row[1].is_none() {
            len += 1;
        } else if len > 0 {
            runs.push(len);
            len = 0;
        }
    }
    assert!(!runs.is_empty());
    assert!(runs.iter().all(|&l| (1..=8).contains(&l)), "{runs:?}");
}

#[test]
fn one_seed_one_recording() {
    let text = std::fs::read_to_string(scripts_dir().join("demonstrator1.pf")).unwrap();
    let p = program(&text);
    let world = WorldConfig::default();
    let make = |seed| {
        let mut v =
            scenario::visitor_for(HumanKind::Realistic, Behavior::Approach, &world, seed).unwrap();
        scenario::demonstrate_as(HumanKind::Realistic, &p, &world, &mut *v, None, seed).unwrap()
    };
    let a = make(4);
    assert_eq!(a, make(4));
    assert_eq!(a.mocap.to_csv_string(), make(4).mocap.to_csv_string());
    assert_ne!(a.demonstration, make(5).demonstration);
}

#[test]
fn ideal_kind_is_todays_demonstrator() {
    let text = std::fs::read_to_string(scripts_dir().join("demonstrator2.pf")).unwrap();
    let p = program(&text);
    let world = WorldConfig::default();
    let setup = DemonstratorSetup::from_entrance(&world);
    for s in [None, Some(&setup)] {
        let mut v = scenario::visitor_for(HumanKind::Ideal, Behavior::Approach, &world, 2).unwrap();
        let a = scenario::demonstrate_as(HumanKind::Ideal, &p, &world, &mut *v, s, 2).unwrap();
        let mut v = scenario::demonstration_visitor(Behavior::Approach, &world, 2).unwrap();
        let expected = scenario::demonstrate_from(
            &p,
            &world,
            &mut v,
            s.unwrap_or(&DemonstratorSetup::beside_stand(&world)),
            2,
            &MocapNoise::seeded(2),
        )
        .unwrap();
        assert_eq!(a, expected);
    }
    assert_eq!(HumanKind::default(), HumanKind::Realistic);
    for k in HumanKind::KNOWN {
        assert_eq!(HumanKind::from_name(k.name()), Some(k));
    }
    assert_eq!(HumanKind::Ideal.population(), None);
    assert_eq!(HumanKind::Wide.population(), Some(Population::Wide));
    assert_eq!(HumanKind::from_name("perfect"), None);
}

#[test]
fn set_ups_are_checked_and_other_rates_work() {
    let p = program("targeting stand: go_toward\ntargeting visitor: look_at\nwaving\n");
    let world = WorldConfig::default();
    let mut bad = DemonstratorSetup::beside_stand(&world);
    bad.pace = 2.0;
    let mut v = Pedestrian::sampled(Behavior::Approach, &world, 1).unwrap();
    assert!(
        scenario::demonstrate_as(HumanKind::Realistic, &p, &world, &mut v, Some(&bad), 1).is_err()
    );
    bad = DemonstratorSetup::beside_stand(&world);
    bad.start = Pose::new(f64::NAN, 1.0, 0.0);
    assert!(
        scenario::demonstrate_as(HumanKind::Realistic, &p, &world, &mut v, Some(&bad), 1).is_err()
    );
    for dt in [0.005, 0.02, 1.0 / 120.0, 0.05] {
        let world = WorldConfig::with_dt(dt);
        let mut v = Pedestrian::sampled(Behavior::Approach, &world, 1).unwrap();
        let rec =
            scenario::demonstrate_as(HumanKind::Realistic, &p, &world, &mut v, None, 1).unwrap();
        let f = &rec.demonstration.frames;
        assert!(f.len() as f64 * dt >= 20.0, "{dt}: {} frames", f.len());
        assert!(f
            .iter()
            .all(|x| x.body.x.is_finite() && x.hand.z.is_finite()));
    }
    let world = WorldConfig::with_dt(f64::NAN);
    assert!(Pedestrian::sampled(Behavior::Approach, &world, 1).is_err());
}

#[test]
fn a_wide_population_person_demonstrates_end_to_end() {
    // The same script, seed and visitor: a person of the wide population
    // is another person (own pace, own delays), and the recording says so.
    let p = program("targeting stand: go_toward\ntargeting visitor: look_at\nwaving\n");
    let world = WorldConfig::default();
    let run = |kind| {
        let mut v = scenario::visitor_for(kind, Behavior::Approach, &world, 4).unwrap();
        scenario::demonstrate_as(kind, &p, &world, &mut *v, None, 4).unwrap()
    };
    let (typical, wide) = (run(HumanKind::Realistic), run(HumanKind::Wide));
    assert!(
        wide.demonstration.source.contains("wide human"),
        "{}",
        wide.demonstration.source
    );
    assert!(typical.demonstration.source.contains("realistic human"));
    assert_ne!(typical.demonstration.frames, wide.demonstration.frames);
    assert!(wide.demonstration.frames.len() as f64 * world.dt >= 20.0);
    assert!(wide
        .demonstration
        .frames
        .iter()
        .all(|x| x.body.x.is_finite() && x.hand.z.is_finite()));
}

/// Every `examples/scripts/*.pf` that checks against the Pepper library.
fn pepper_scripts() -> Vec<(String, Program)> {
    let mut out = Vec::new();
    let mut entries: Vec<_> = std::fs::read_dir(scripts_dir())
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .collect();
    entries.sort();
    for path in entries {
        if path.extension().is_some_and(|e| e == "pf") {
            let text = std::fs::read_to_string(&path).unwrap();
            let name = path.file_name().unwrap().to_string_lossy().to_string();
            if let Ok(p) = compile_str(&name, &text, &Library::pepper()) {
                out.push((name, p));
            }
        }
    }
    out
}

#[test]
fn every_pepper_script_demonstrates_and_learns() {
    let scripts = pepper_scripts();
    let names: Vec<&str> = scripts.iter().map(|(n, _)| n.as_str()).collect();
    for required in [
        "demonstrator1.pf",
        "demonstrator2.pf",
        "greeter.pf",
        "pointer.pf",
        "watcher.pf",
        "escort.pf",
        "listing3-stand.pf",
    ] {
        assert!(
            names.contains(&required),
            "{required} missing or not a Pepper script: {names:?}"
        );
    }
    let world = WorldConfig::default();
    for (name, p) in &scripts {
        for seed in 1..=5 {
            let start = std::time::Instant::now();
            let mut v =
                scenario::visitor_for(HumanKind::Realistic, Behavior::Approach, &world, seed)
                    .unwrap();
            let rec =
                scenario::demonstrate_as(HumanKind::Realistic, p, &world, &mut *v, None, seed)
                    .unwrap_or_else(|e| panic!("{name} seed {seed}: {e}"));
            let took = start.elapsed();
            let f = &rec.demonstration.frames;
            let duration = f.last().unwrap().t;
            let dmax = f.iter().map(|x| x.d()).fold(0.0, f64::max);
            let dmin = f.iter().map(|x| x.d()).fold(f64::MAX, f64::min);
            assert!(
                (20.0..=90.0).contains(&duration),
                "{name} seed {seed}: {duration} s"
            );
            assert!(
                dmax >= 5.0 && dmin <= 0.65,
                "{name} seed {seed}: d in [{dmin}, {dmax}]"
            );
            let learned =
                lrpd_core::learn(&rec.demonstration, &Library::pepper(), &Default::default());
            println!(
                "{name} seed {seed}: {duration:.1} s simulated in {took:?}, learn ok: {}",
                learned.is_ok()
            );
            match learned {
                Err(e) => panic!("{name} seed {seed}: learning failed: {e}"),
                // The grouped script checks: no fallback to the flat tree.
                Ok(l) => assert!(
                    !l.report.grouping_fell_back,
                    "{name} seed {seed}: grouping fell back:\n{}",
                    l.text
                ),
            }
        }
    }
}

#[test]
fn walking_sways_the_pelvis_and_standing_sways_a_little() {
    let text = "targeting stand: go_toward\ntargeting stand: turn_toward\n";
    for seed in 1..=10 {
        let r = run(text, Behavior::Approach, seed, None);
        let t = &r.trajectory;
        let v = smoothed_speeds(t);
        let w = (0.55 / t.world.dt) as usize;
        // Sideways (y) deviation from the stride-averaged path while
        // walking along +x at speed.
        let dev: Vec<f64> = (w..v.len().saturating_sub(w))
            .filter(|&k| v[k - w] > 0.5 && v[k.saturating_sub(2 * w)] > 0.5)
            .map(|k| {
                let mean = t.ticks[k - w..=k + w]
                    .iter()
                    .map(|x| x.pose.position.y)
                    .sum::<f64>()
                    / (2 * w + 1) as f64;
                t.ticks[k].pose.position.y - mean
            })
            .collect();
        let sway = dev.iter().map(|x| x.abs()).fold(0.0, f64::max);
        // Standing at the end: postural sway of a few millimetres.
        let end = &t.ticks[t.ticks.len() - 300..];
        let mean = end.iter().map(|x| x.pose.position.x).sum::<f64>() / end.len() as f64;
        let sd = (end
            .iter()
            .map(|x| (x.pose.position.x - mean).powi(2))
            .sum::<f64>()
            / end.len() as f64)
            .sqrt();
        println!(
            "seed {seed}: sway {:.1} cm (drawn {:.1}), standing sd {:.1} mm",
            sway * 100.0,
            r.traits.sway_amplitude * 100.0,
            sd * 1000.0
        );
        assert!(!dev.is_empty());
        assert!((0.01..=0.035).contains(&sway), "seed {seed}: sway {sway} m");
        assert!(
            (0.0005..=0.008).contains(&sd),
            "seed {seed}: standing sd {sd} m"
        );
    }
}

#[test]
fn pass_by_and_return_demonstrations_learn_too() {
    let world = WorldConfig::default();
    for (name, p) in pepper_scripts() {
        for behavior in [Behavior::PassBy, Behavior::Return] {
            for seed in 1..=2 {
                let mut v =
                    scenario::visitor_for(HumanKind::Realistic, behavior, &world, seed).unwrap();
                let rec =
                    scenario::demonstrate_as(HumanKind::Realistic, &p, &world, &mut *v, None, seed)
                        .unwrap_or_else(|e| panic!("{name} {behavior:?} seed {seed}: {e}"));
                let duration = rec.demonstration.frames.last().unwrap().t;
                assert!((20.0..=90.0).contains(&duration));
                match lrpd_core::learn(&rec.demonstration, &Library::pepper(), &Default::default())
                {
                    Err(e) => panic!("{name} {behavior:?} seed {seed}: learning failed: {e}"),
                    Ok(l) => assert!(
                        !l.report.grouping_fell_back,
                        "{name} {behavior:?} seed {seed}: grouping fell back"
                    ),
                }
            }
        }
    }
}
