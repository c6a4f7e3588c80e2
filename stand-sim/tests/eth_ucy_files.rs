//! The ETH/UCY converter on the real files bundled in `stand-sim/data/eth-ucy`.

use std::path::PathBuf;

use stand_sim::eth_ucy::{self, LongEnough, FRAMES_PER_SECOND};
use stand_sim::{
    simulate, AgentConfig, Demonstrator2, Placement, StopRule, TrackError, TrackVisitor,
    VisitorMotion, WorldConfig,
};

/// The bundled data folder. Panics with a clear message if it is absent:
/// these tests must not pass silently without their data.
fn data_dir() -> PathBuf {
    let dir = PathBuf::from(eth_ucy::DATA_DIR);
    assert!(
        dir.join("biwi_eth.txt").is_file(),
        "ETH/UCY data not found at {}",
        dir.display()
    );
    dir
}

#[test]
fn lists_every_pedestrian_of_every_file() {
    let dir = data_dir();
    // Distinct pedestrian ids per file (counted with `cut -f2 | sort -u`).
    for (file, pedestrians) in [
        ("biwi_eth.txt", 360),
        ("biwi_hotel.txt", 389),
        ("crowds_zara01.txt", 148),
        ("students003.txt", 434),
    ] {
        let list = eth_ucy::list(dir.join(file)).unwrap();
        assert_eq!(list.len(), pedestrians, "{file}");
        assert!(list.windows(2).all(|w| w[0].id < w[1].id));
        for p in &list {
            // Samples are 0.4 s apart: duration = (samples − 1) · 0.4.
            assert!(
                (p.duration - (p.samples as f64 - 1.0) * 0.4).abs() < 1e-9,
                "{file} #{}",
                p.id
            );
            assert!(p.path_length >= p.displacement - 1e-9);
        }
    }
}

#[test]
fn pedestrian_1_of_biwi_eth_matches_the_file() {
    let path = data_dir().join("biwi_eth.txt");
    let track = eth_ucy::pedestrian(&path, 1).unwrap();
    let s = track.samples();
    // First rows of the file: "780 1.0 8.46 3.59", "790 1.0 9.57 3.79".
    assert!((s[0].t - 780.0 / FRAMES_PER_SECOND).abs() < 1e-12);
    assert_eq!((s[0].position.x, s[0].position.y), (8.46, 3.59));
    assert!((s[1].t - s[0].t - 0.4).abs() < 1e-12);
    assert_eq!((s[1].position.x, s[1].position.y), (9.57, 3.79));
    assert!(s.windows(2).all(|w| w[1].t > w[0].t));
    assert!(matches!(
        eth_ucy::pedestrian(&path, 99_999),
        Err(TrackError::UnknownPedestrian { id: 99_999, .. })
    ));
}

#[test]
fn picks_a_long_straight_walker_and_replays_it_in_the_corridor() {
    let world = WorldConfig::default();
    let path = data_dir().join("students003.txt");
    let criteria = LongEnough::default();
    let (info, track) = eth_ucy::pick(&path, &criteria).unwrap();
    assert!(info.duration >= 8.0 && info.path_length >= 7.0);
    assert!(info.displacement >= 0.8 * info.path_length);
    assert_eq!(track.samples().len(), info.samples);
    // The first such pedestrian: nobody with a smaller id qualifies.
    for p in eth_ucy::list(&path).unwrap() {
        if p.id < info.id {
            assert!(
                p.duration < 8.0 || p.path_length < 7.0 || p.displacement < 0.8 * p.path_length
            );
        }
    }

    // Placed automatically: starts at (−1, 1.5), travels toward +x.
    let placement = Placement::auto(&track, &world);
    let mut visitor = TrackVisitor::new(&track, &placement);
    assert!((visitor.position() - nalgebra::Point2::new(-1.0, 1.5)).norm() < 1e-9);
    let end = visitor.placed().samples().last().unwrap().position;
    assert!((end.y - 1.5).abs() < 1e-9 && end.x > 4.5, "ends at {end}");
    let resampled = track.resample(world.dt);
    assert_eq!(
        resampled.len(),
        (info.duration / world.dt).round() as usize + 1
    );

    // A demonstrator runs against the real walker.
    let traj = simulate(
        &world,
        &mut visitor,
        &AgentConfig::human(&world, 1),
        &mut Demonstrator2::new(),
        &StopRule::duration(info.duration),
    )
    .unwrap();
    let last = traj.ticks.last().unwrap();
    assert!((last.visitor - end).norm() < 0.2);
}

#[test]
fn impossible_criteria_are_an_error() {
    let path = data_dir().join("crowds_zara01.txt");
    let criteria = LongEnough {
        min_duration: 1e6,
        ..LongEnough::default()
    };
    assert!(matches!(
        eth_ucy::pick(&path, &criteria),
        Err(TrackError::NoLongPedestrian { .. })
    ));
}
