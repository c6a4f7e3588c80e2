//! Both figures are written as SVG and PNG, with their text and legends.

use std::path::{Path, PathBuf};

use stand_sim::{
    plot_timeline, plot_top_down, record, simulate, AgentConfig, Behavior, Demonstrator1,
    MocapNoise, PlotError, ScriptedVisitor, StopRule, Timeline, TimelineSample, TopDown,
    Trajectory, VisitorParams, VisitorVariation, WorldConfig,
};
use stand_sim::{top_down_size, TIMELINE_SIZE};

/// A fresh output folder for one test.
fn out_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("stand-sim-plots-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn demonstration_run() -> Trajectory {
    let world = WorldConfig::default();
    let params = VisitorParams::sample(
        Behavior::Approach,
        &VisitorVariation::slow(Behavior::Approach),
        3,
    )
    .unwrap();
    let mut visitor = ScriptedVisitor::new(params, &world).unwrap();
    simulate(
        &world,
        &mut visitor,
        &AgentConfig::human(&world, 3),
        &mut Demonstrator1::new(),
        &StopRule::visitor_at_stand(0.6, 90.0),
    )
    .unwrap()
}

/// Decodes a PNG: (width, height, number of distinct colours, pixels).
fn decode_png(path: &Path) -> (u32, u32, usize, Vec<[u8; 3]>) {
    let decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb, "plotters writes RGB");
    let pixels: Vec<[u8; 3]> = buf[..info.buffer_size()]
        .chunks(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    let mut distinct = pixels.clone();
    distinct.sort_unstable();
    distinct.dedup();
    (info.width, info.height, distinct.len(), pixels)
}

/// Pixels close to `rgb`.
fn count_near(pixels: &[[u8; 3]], rgb: [u8; 3], tolerance: i32) -> usize {
    pixels
        .iter()
        .filter(|p| (0..3).all(|i| (p[i] as i32 - rgb[i] as i32).abs() <= tolerance))
        .count()
}

#[test]
fn timeline_svg_and_png() {
    let dir = out_dir("timeline");
    let traj = demonstration_run();
    let timeline = Timeline::from_trajectory(&traj);
    let (svg, png) = (dir.join("states.svg"), dir.join("states.png"));
    plot_timeline(&timeline, "Demonstrator 1", &svg, &png).unwrap();

    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg"));
    for label in [
        "wheels_rotation",
        "wheels_translation",
        "head",
        "arm",
        "turn_toward visitor",
        "turn_toward stand",
        "go_toward intercept",
        "go_stop",
        "go_toward stand",
        "look_at visitor",
        "look_at stand",
        "waving",
        "arm_freeze",
        "point_toward stand",
        "Demonstrator 1",
    ] {
        // plotters writes each text as `<text ...>\nLABEL\n</text>`.
        assert!(
            text.contains(&format!(">\n{label}\n</text>")),
            "SVG lacks the text `{label}`"
        );
    }
    assert!(text.matches("<rect").count() > 10);

    let (w, h, colours, pixels) = decode_png(&png);
    assert_eq!((w, h), TIMELINE_SIZE);
    assert!(colours > 20, "{colours} colours");
    // The visitor red (turn_toward visitor) and the stand blue are painted.
    assert!(count_near(&pixels, [214, 39, 40], 2) > 500);
    assert!(count_near(&pixels, [31, 119, 180], 2) > 500);
    // Text was rasterised: dark anti-aliased glyph pixels in the legend area.
    let legend_dark = pixels
        .iter()
        .enumerate()
        .filter(|(i, p)| (*i as u32 % w) > w - 250 && p.iter().all(|&c| c < 100))
        .count();
    assert!(
        legend_dark > 300,
        "legend text missing ({legend_dark} dark pixels)"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn top_down_svg_and_png() {
    let dir = out_dir("top-down");
    let traj = demonstration_run();
    let (svg, png) = (
        dir.join("generalization.svg"),
        dir.join("generalization.png"),
    );
    plot_top_down(
        &TopDown::from_trajectory(&traj, "demonstrator"),
        "Demonstration",
        &svg,
        &png,
    )
    .unwrap();
    let text = std::fs::read_to_string(&svg).unwrap();
    for label in [
        "demonstrator",
        "visitor",
        "stand",
        "intercept",
        "x (m)",
        "y (m)",
    ] {
        assert!(text.contains(label), "SVG lacks `{label}`");
    }
    let (w, h, colours, pixels) = decode_png(&png);
    assert_eq!((w, h), top_down_size());
    // Equal scale on both axes: 8 m × 4.4 m in the plot area.
    assert!(h > 500 && h < 700, "height {h}");
    assert!(colours > 50, "{colours} colours");
    // Blue-ish agent and red-ish visitor strokes.
    let blue = pixels
        .iter()
        .filter(|p| p[2] > 120 && p[0] < 100 && p[1] < 120)
        .count();
    let red = pixels
        .iter()
        .filter(|p| p[0] > 120 && p[1] < 80 && p[2] < 80)
        .count();
    assert!(blue > 300 && red > 300, "blue {blue}, red {red}");

    // The same figure from a noisy recording.
    let rec = record(&traj, &MocapNoise::seeded(1), "noisy").unwrap();
    let from_demo = TopDown::from_demonstration(&rec.demonstration, &traj.world, "demonstrator");
    plot_top_down(
        &from_demo,
        "Recorded",
        &dir.join("rec.svg"),
        &dir.join("rec.png"),
    )
    .unwrap();
    assert!(std::fs::metadata(dir.join("rec.png")).unwrap().len() > 10_000);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_inputs_are_errors() {
    let dir = out_dir("errors");
    let empty = Timeline {
        resources: vec!["head".into()],
        samples: vec![],
    };
    let (svg, png) = (dir.join("a.svg"), dir.join("a.png"));
    assert!(matches!(
        plot_timeline(&empty, "t", &svg, &png),
        Err(PlotError::Empty { .. })
    ));
    let ragged = Timeline {
        resources: vec!["head".into(), "arm".into()],
        samples: vec![TimelineSample {
            d: 1.0,
            labels: vec![Some("look_at visitor".into())],
        }],
    };
    assert!(plot_timeline(&ragged, "t", &svg, &png).is_err());
    let nan = Timeline {
        resources: vec!["head".into()],
        samples: vec![TimelineSample {
            d: f64::NAN,
            labels: vec![None],
        }],
    };
    assert!(plot_timeline(&nan, "t", &svg, &png).is_err());
    // Unwritable destination.
    let ok = Timeline {
        resources: vec!["head".into()],
        samples: vec![
            TimelineSample {
                d: 2.0,
                labels: vec![Some("custom thing".into())],
            },
            TimelineSample {
                d: 1.0,
                labels: vec![Some("custom thing".into())],
            },
        ],
    };
    let missing = dir.join("no/such/dir");
    assert!(matches!(
        plot_timeline(&ok, "t", &missing.join("x.svg"), &missing.join("x.png")),
        Err(PlotError::Draw { .. })
    ));
    plot_timeline(&ok, "t", &svg, &png).unwrap();
    let mut top = TopDown::from_trajectory(&demonstration_run(), "robot");
    top.visitor[3].1.x = f64::NAN;
    let (svg2, png2) = (dir.join("b.svg"), dir.join("b.png"));
    assert!(matches!(
        plot_top_down(&top, "t", &svg2, &png2),
        Err(PlotError::Draw { .. })
    ));
    top.agent.clear();
    top.visitor.clear();
    assert!(matches!(
        plot_top_down(&top, "t", &svg2, &png2),
        Err(PlotError::Empty { .. })
    ));
    assert!(std::fs::read_to_string(&svg)
        .unwrap()
        .contains("custom thing"));
    std::fs::remove_dir_all(&dir).unwrap();
}
