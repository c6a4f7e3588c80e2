//! The paper's two kinds of figures, each written both as SVG and as PNG:
//!
//! * [`plot_timeline`], like figure "states": one row per resource, the
//!   visitor–stand distance `d` on the x axis, increasing to the right as in
//!   the paper ("from right to left, decreasing distance": the run reads from
//!   right to left), one coloured bar per run of the same target-primitive
//!   label, and a legend. Colours follow the target, as in the paper: reds for
//!   the visitor, blues for the stand, greens for the intercept point (one
//!   shade per primitive); violet for `waving`, greys for `arm_freeze` and the
//!   stop primitives; other labels get colours from a fixed palette.
//! * [`plot_top_down`], like figure "generalization": the corridor from above,
//!   the agent's path in blue and the visitor's in red, light to dark with
//!   time, orientation arrows (the agent's body yaw; the visitor's walking
//!   direction), the stand (black square) and the intercept point (green dot).
//!
//! Text in both formats is laid out (and, in PNG, rasterised) with DejaVu
//! Sans, embedded in the binary from `assets/DejaVuSans.ttf` (Bitstream Vera
//! licence, `assets/DejaVuSans-LICENSE.txt`) through plotters' `ab_glyph`
//! backend, so no system font is needed. SVG files keep the text as `<text>`
//! elements (the viewer's sans-serif font renders it).

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::OnceLock;

use lrpd_core::demo::Demonstration;
use nalgebra::Point2;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::body::Pose;
use crate::control::{Primitive, Resource, Target};
use crate::error::PlotError;
use crate::sim::Trajectory;
use crate::world::WorldConfig;

static DEJAVU_SANS: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
const FONT: &str = "sans-serif";

/// Registers the embedded font once.
fn ensure_font() -> Result<(), PlotError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font(FONT, FontStyle::Normal, DEJAVU_SANS).is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(PlotError::Font)
    }
}

/// One sample of an activation timeline.
#[derive(Debug, Clone, PartialEq)]
pub struct TimelineSample {
    /// Visitor–stand distance, metres.
    pub d: f64,
    /// One label per resource of the [`Timeline`] (`None`: free / inactive).
    pub labels: Vec<Option<String>>,
}

/// Input of [`plot_timeline`]: resource names (rows, top to bottom) and the
/// samples in time order.
#[derive(Debug, Clone, PartialEq)]
pub struct Timeline {
    /// Row names.
    pub resources: Vec<String>,
    /// Samples in time order.
    pub samples: Vec<TimelineSample>,
}

impl Timeline {
    /// The ground-truth labels of a run (`primitive target` strings, e.g.
    /// `turn_toward visitor`), rows in [`Resource::ALL`] order.
    pub fn from_trajectory(trajectory: &Trajectory) -> Self {
        let samples = trajectory
            .ticks
            .iter()
            .zip(trajectory.d())
            .map(|(tick, d)| TimelineSample {
                d,
                labels: tick
                    .commands
                    .labels()
                    .iter()
                    .map(|l| l.map(|l| l.to_string()))
                    .collect(),
            })
            .collect();
        Self {
            resources: Resource::ALL.iter().map(|r| r.name().to_string()).collect(),
            samples,
        }
    }
}

fn draw_error(file: &Path) -> impl Fn(String) -> PlotError + '_ {
    move |message| PlotError::Draw {
        file: file.display().to_string(),
        message,
    }
}

fn text(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Mixes `c` with white (`amount` > 0) or black (`amount` < 0).
fn shade(c: (u8, u8, u8), amount: f64) -> RGBColor {
    let mix = |v: u8| {
        let v = v as f64;
        let out = if amount >= 0.0 {
            v + (255.0 - v) * amount
        } else {
            v * (1.0 + amount)
        };
        out.round().clamp(0.0, 255.0) as u8
    };
    RGBColor(mix(c.0), mix(c.1), mix(c.2))
}

/// The colour of a label (see the module documentation).
fn label_color(label: &str, fallback_index: usize) -> RGBColor {
    let (primitive, target) = match label.rsplit_once(' ') {
        Some((p, t)) => match Target::from_name(t) {
            Some(t) => (p, Some(t)),
            None => (label, None),
        },
        None => (label, None),
    };
    if let Some(target) = target {
        let base = match target {
            Target::Visitor => (214, 39, 40),
            Target::Stand => (31, 119, 180),
            Target::Intercept => (44, 160, 44),
        };
        let amount = match Primitive::from_name(primitive) {
            Some(Primitive::TurnToward) => 0.0,
            Some(Primitive::LookAt) => -0.35,
            Some(Primitive::GoToward) => 0.3,
            Some(Primitive::PointToward) => 0.55,
            _ => -0.6,
        };
        return shade(base, amount);
    }
    match Primitive::from_name(primitive) {
        Some(Primitive::Waving) => RGBColor(148, 103, 189),
        Some(Primitive::ArmFreeze) => RGBColor(170, 170, 170),
        Some(Primitive::TurnStop | Primitive::GoStop) => RGBColor(90, 90, 90),
        _ => {
            const PALETTE: [(u8, u8, u8); 6] = [
                (255, 127, 14),
                (140, 86, 75),
                (227, 119, 194),
                (188, 189, 34),
                (23, 190, 207),
                (127, 127, 127),
            ];
            let c = PALETTE[fallback_index % PALETTE.len()];
            RGBColor(c.0, c.1, c.2)
        }
    }
}

/// A run of equal labels in one row: its extent in `d`.
struct Run {
    row: usize,
    label: String,
    lo: f64,
    hi: f64,
}

fn runs(timeline: &Timeline) -> Vec<Run> {
    let mut out = Vec::new();
    let n = timeline.samples.len();
    for row in 0..timeline.resources.len() {
        let mut k = 0;
        while k < n {
            let label = timeline.samples[k].labels[row].clone();
            let mut end = k + 1;
            while end < n && timeline.samples[end].labels[row] == label {
                end += 1;
            }
            if let Some(label) = label {
                // The run covers its samples and reaches the next sample's d.
                let last = end.min(n - 1);
                let (lo, hi) = timeline.samples[k..=last]
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
                        (lo.min(s.d), hi.max(s.d))
                    });
                out.push(Run { row, label, lo, hi });
            }
            k = end;
        }
    }
    out
}

fn check_timeline(timeline: &Timeline, file: &Path) -> Result<(), PlotError> {
    let name = file.display().to_string();
    if timeline.samples.is_empty() || timeline.resources.is_empty() {
        return Err(PlotError::Empty {
            file: name,
            what: "no samples or no resources".to_string(),
        });
    }
    for (i, s) in timeline.samples.iter().enumerate() {
        if s.labels.len() != timeline.resources.len() {
            return Err(PlotError::Draw {
                file: name,
                message: format!(
                    "sample {i} has {} labels for {} resources",
                    s.labels.len(),
                    timeline.resources.len()
                ),
            });
        }
        if !s.d.is_finite() {
            return Err(PlotError::Draw {
                file: name,
                message: format!("sample {i}: d = {} is not finite", s.d),
            });
        }
    }
    Ok(())
}

/// Size of the timeline figure, pixels.
pub const TIMELINE_SIZE: (u32, u32) = (1200, 420);

fn draw_timeline<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    timeline: &Timeline,
    title: &str,
) -> Result<(), String> {
    root.fill(&WHITE).map_err(text)?;
    let (plot_area, legend_area) = root.split_horizontally(TIMELINE_SIZE.0 - 250);
    let all_runs = runs(timeline);
    let (d_lo, d_hi) = timeline
        .samples
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
            (lo.min(s.d), hi.max(s.d))
        });
    let pad = ((d_hi - d_lo) * 0.02).max(0.05);
    let rows = timeline.resources.len();
    let mut chart = ChartBuilder::on(&plot_area)
        .caption(title, (FONT, 22))
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(150)
        .build_cartesian_2d((d_lo - pad)..(d_hi + pad), 0.0..rows as f64)
        .map_err(text)?;
    chart
        .configure_mesh()
        .disable_y_mesh()
        .disable_y_axis()
        .x_desc("d: visitor–stand distance (m)  — time runs from right to left")
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 15))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(text)?;
    // Legend entries: distinct labels, colours fixed by first appearance.
    let mut legend: BTreeMap<String, RGBColor> = BTreeMap::new();
    let mut unknown = 0;
    for run in &all_runs {
        if !legend.contains_key(&run.label) {
            legend.insert(run.label.clone(), label_color(&run.label, unknown));
            unknown += 1;
        }
    }
    let y_of = |row: usize| (rows - 1 - row) as f64;
    chart
        .draw_series(all_runs.iter().map(|run| {
            let color = legend[&run.label];
            let y = y_of(run.row);
            Rectangle::new([(run.lo, y + 0.18), (run.hi, y + 0.82)], color.filled())
        }))
        .map_err(text)?;
    // Row names left of the plot, at each row's centre.
    let name_style =
        TextStyle::from((FONT, 16).into_font()).pos(Pos::new(HPos::Right, VPos::Center));
    for (row, name) in timeline.resources.iter().enumerate() {
        let (_, y) = chart.backend_coord(&(d_lo - pad, y_of(row) + 0.5));
        let (x, _) = chart.backend_coord(&(d_lo - pad, 0.0));
        root.draw(&Text::new(name.clone(), (x - 8, y), name_style.clone()))
            .map_err(text)?;
    }
    // Legend: sorted by target, then by name.
    let mut entries: Vec<(&String, &RGBColor)> = legend.iter().collect();
    let rank = |label: &str| match label
        .rsplit_once(' ')
        .and_then(|(_, t)| Target::from_name(t))
    {
        Some(t) => t as usize,
        None => 3,
    };
    entries.sort_by_key(|(label, _)| (rank(label), (*label).clone()));
    let legend_style =
        TextStyle::from((FONT, 15).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
    legend_area
        .draw(&Text::new(
            "target-primitive",
            (10, 48),
            TextStyle::from((FONT, 16).into_font()),
        ))
        .map_err(text)?;
    for (i, (label, color)) in entries.iter().enumerate() {
        let y = 84 + 24 * i as i32;
        legend_area
            .draw(&Rectangle::new([(10, y - 8), (34, y + 8)], color.filled()))
            .map_err(text)?;
        legend_area
            .draw(&Text::new((*label).clone(), (42, y), legend_style.clone()))
            .map_err(text)?;
    }
    root.present().map_err(text)?;
    Ok(())
}

/// Draws the activation timeline to `svg` and `png` (see the module
/// documentation). Fails on an empty timeline, a sample whose label count
/// differs from the resource count, a non-finite `d`, or a write error.
pub fn plot_timeline(
    timeline: &Timeline,
    title: &str,
    svg: &Path,
    png: &Path,
) -> Result<(), PlotError> {
    ensure_font()?;
    check_timeline(timeline, svg)?;
    draw_timeline(
        SVGBackend::new(svg, TIMELINE_SIZE).into_drawing_area(),
        timeline,
        title,
    )
    .map_err(draw_error(svg))?;
    draw_timeline(
        BitMapBackend::new(png, TIMELINE_SIZE).into_drawing_area(),
        timeline,
        title,
    )
    .map_err(draw_error(png))?;
    Ok(())
}

/// Input of [`plot_top_down`].
#[derive(Debug, Clone, PartialEq)]
pub struct TopDown {
    /// The corridor, stand and intercept to draw.
    pub world: WorldConfig,
    /// Legend name of the agent ("demonstrator", "robot", ...).
    pub agent_name: String,
    /// Agent poses with their times, in time order.
    pub agent: Vec<(f64, Pose)>,
    /// Visitor positions with their times, in time order.
    pub visitor: Vec<(f64, Point2<f64>)>,
}

impl TopDown {
    /// From a simulated run.
    pub fn from_trajectory(trajectory: &Trajectory, agent_name: &str) -> Self {
        Self {
            world: trajectory.world,
            agent_name: agent_name.to_string(),
            agent: trajectory.ticks.iter().map(|k| (k.t, k.pose)).collect(),
            visitor: trajectory.ticks.iter().map(|k| (k.t, k.visitor)).collect(),
        }
    }

    /// From a demonstration (e.g. a noisy recording); `world` gives the
    /// corridor (the stand drawn is the demonstration's first frame's).
    pub fn from_demonstration(demo: &Demonstration, world: &WorldConfig, agent_name: &str) -> Self {
        let mut world = *world;
        if let Some(f) = demo.frames.first() {
            world.stand = [f.stand.x, f.stand.y];
        }
        Self {
            world,
            agent_name: agent_name.to_string(),
            agent: demo
                .frames
                .iter()
                .map(|f| (f.t, Pose::new(f.body.x, f.body.y, f.body_yaw)))
                .collect(),
            visitor: demo.frames.iter().map(|f| (f.t, f.visitor)).collect(),
        }
    }
}

/// Plotted region of the top-down figure: x range, y range (metres).
const VIEW_X: (f64, f64) = (-1.5, 6.5);
const VIEW_Y: (f64, f64) = (-1.0, 3.4);
/// Pixel margins of the top-down figure: left, right, top, bottom.
const MARGINS: (u32, u32, u32, u32) = (60, 20, 50, 50);
/// Width of the top-down figure, pixels (the height follows from equal axes).
pub const TOP_DOWN_WIDTH: u32 = 1000;

/// Size of the top-down figure, pixels (equal scale on both axes).
pub fn top_down_size() -> (u32, u32) {
    let plot_w = (TOP_DOWN_WIDTH - MARGINS.0 - MARGINS.1) as f64;
    let plot_h = plot_w * (VIEW_Y.1 - VIEW_Y.0) / (VIEW_X.1 - VIEW_X.0);
    (
        TOP_DOWN_WIDTH,
        plot_h.round() as u32 + MARGINS.2 + MARGINS.3,
    )
}

/// Colour at fraction `u` of the run, from `light` to `dark`.
fn ramp(light: (u8, u8, u8), dark: (u8, u8, u8), u: f64) -> RGBColor {
    let u = u.clamp(0.0, 1.0);
    let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * u).round() as u8;
    RGBColor(
        mix(light.0, dark.0),
        mix(light.1, dark.1),
        mix(light.2, dark.2),
    )
}

const AGENT_LIGHT: (u8, u8, u8) = (170, 200, 255);
const AGENT_DARK: (u8, u8, u8) = (0, 30, 140);
const VISITOR_LIGHT: (u8, u8, u8) = (255, 185, 185);
const VISITOR_DARK: (u8, u8, u8) = (150, 0, 0);

/// An arrow from `p` along `yaw`, `length` metres, as three line pieces.
fn arrow(p: Point2<f64>, yaw: f64, length: f64) -> [Vec<(f64, f64)>; 2] {
    let tip = (p.x + length * yaw.cos(), p.y + length * yaw.sin());
    let head = 0.35 * length;
    let wing = |a: f64| {
        (
            tip.0 + head * (yaw + a).cos(),
            tip.1 + head * (yaw + a).sin(),
        )
    };
    [vec![(p.x, p.y), tip], vec![wing(2.6), tip, wing(-2.6)]]
}

fn draw_top_down<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    input: &TopDown,
    title: &str,
) -> Result<(), String> {
    root.fill(&WHITE).map_err(text)?;
    let (left, right, top, bottom) = MARGINS;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FONT, 22))
        .margin_right(right)
        .margin_top(top.saturating_sub(40))
        .x_label_area_size(bottom)
        .y_label_area_size(left)
        .build_cartesian_2d(VIEW_X.0..VIEW_X.1, VIEW_Y.0..VIEW_Y.1)
        .map_err(text)?;
    chart
        .configure_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 14))
        .light_line_style(RGBColor(240, 240, 240))
        .draw()
        .map_err(text)?;
    let w = &input.world;
    // Corridor: walls solid, open ends dashed-looking (light).
    let wall = ShapeStyle::from(&BLACK).stroke_width(3);
    for y in [0.0, w.corridor_width] {
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(0.0, y), (w.corridor_length, y)],
                wall,
            )))
            .map_err(text)?;
    }
    let open = ShapeStyle::from(&RGBColor(190, 190, 190)).stroke_width(1);
    for x in [0.0, w.corridor_length] {
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(x, 0.0), (x, w.corridor_width)],
                open,
            )))
            .map_err(text)?;
    }
    // Paths, light to dark with time.
    let t_end = input
        .agent
        .iter()
        .map(|a| a.0)
        .chain(input.visitor.iter().map(|v| v.0))
        .fold(f64::NEG_INFINITY, f64::max);
    let t_start = input
        .agent
        .iter()
        .map(|a| a.0)
        .chain(input.visitor.iter().map(|v| v.0))
        .fold(f64::INFINITY, f64::min);
    let span = (t_end - t_start).max(1e-9);
    let frac = |t: f64| (t - t_start) / span;
    // About 600 segments and 30 arrows per path at most.
    let step = |n: usize| (n / 600).max(1);
    let arrow_every = (span / 30.0).max(0.5);
    let agent_points: Vec<(f64, Point2<f64>)> =
        input.agent.iter().map(|(t, p)| (*t, p.position)).collect();
    for (points, light, dark) in [
        (&agent_points, AGENT_LIGHT, AGENT_DARK),
        (&input.visitor, VISITOR_LIGHT, VISITOR_DARK),
    ] {
        let s = step(points.len());
        let picked: Vec<&(f64, Point2<f64>)> =
            points.iter().step_by(s).chain(points.last()).collect();
        chart
            .draw_series(picked.windows(2).map(|seg| {
                let color = ramp(light, dark, frac(seg[1].0));
                PathElement::new(
                    vec![(seg[0].1.x, seg[0].1.y), (seg[1].1.x, seg[1].1.y)],
                    color.stroke_width(2),
                )
            }))
            .map_err(text)?;
    }
    // Orientation arrows: agent body yaw; visitor walking direction. One
    // every `arrow_every` seconds at most, and only where the pose changed
    // (moved 0.2 m or turned 20°) since the last arrow, so that standing
    // still does not pile arrows up.
    let mut next = f64::NEG_INFINITY;
    let mut last: Option<Pose> = None;
    for (t, pose) in &input.agent {
        let changed = last.is_none_or(|l| {
            nalgebra::distance(&l.position, &pose.position) >= 0.2
                || crate::body::wrap_angle(l.yaw - pose.yaw).abs() >= 20f64.to_radians()
        });
        if *t >= next && changed {
            next = t + arrow_every;
            last = Some(*pose);
            let color = ramp(AGENT_LIGHT, AGENT_DARK, frac(*t));
            for piece in arrow(pose.position, pose.yaw, 0.3) {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        piece,
                        color.stroke_width(2),
                    )))
                    .map_err(text)?;
            }
        }
    }
    let mut next = f64::NEG_INFINITY;
    for pair in input.visitor.windows(2) {
        let (t, p) = pair[0];
        let (t1, p1) = pair[1];
        let v = (p1 - p) / (t1 - t).max(1e-9);
        if t >= next && v.norm() > 0.2 {
            next = t + arrow_every;
            let color = ramp(VISITOR_LIGHT, VISITOR_DARK, frac(t));
            for piece in arrow(p, v.y.atan2(v.x), 0.25) {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        piece,
                        color.stroke_width(2),
                    )))
                    .map_err(text)?;
            }
        }
    }
    // Stand and intercept.
    let stand = w.stand();
    let intercept = w.intercept();
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [
                (stand.x - 0.12, stand.y - 0.12),
                (stand.x + 0.12, stand.y + 0.12),
            ],
            BLACK.filled(),
        )))
        .map_err(text)?;
    let green = RGBColor(30, 170, 60);
    chart
        .draw_series(std::iter::once(Circle::new(
            (intercept.x, intercept.y),
            7,
            green.filled(),
        )))
        .map_err(text)?;
    let small = TextStyle::from((FONT, 14).into_font());
    chart
        .draw_series([
            Text::new("stand", (stand.x - 0.55, stand.y + 0.25), small.clone()),
            Text::new(
                "intercept",
                (intercept.x - 0.4, intercept.y - 0.12),
                small.clone(),
            ),
        ])
        .map_err(text)?;
    // Legend along the bottom band (y < 0).
    let legend_y = -0.6;
    let mut x = -1.3;
    let entries: [(&str, RGBColor); 2] = [
        (
            input.agent_name.as_str(),
            ramp(AGENT_LIGHT, AGENT_DARK, 0.8),
        ),
        ("visitor", ramp(VISITOR_LIGHT, VISITOR_DARK, 0.8)),
    ];
    let legend_style =
        TextStyle::from((FONT, 15).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
    for (name, color) in entries {
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(x, legend_y), (x + 0.4, legend_y)],
                color.stroke_width(3),
            )))
            .map_err(text)?;
        chart
            .draw_series(std::iter::once(Text::new(
                name.to_string(),
                (x + 0.5, legend_y),
                legend_style.clone(),
            )))
            .map_err(text)?;
        // Line, gap and about 0.09 m per character at this font size.
        x += 0.9 + 0.09 * name.chars().count() as f64;
    }
    chart
        .draw_series([Rectangle::new(
            [(x, legend_y - 0.1), (x + 0.2, legend_y + 0.1)],
            BLACK.filled(),
        )])
        .map_err(text)?;
    chart
        .draw_series([Text::new(
            "stand",
            (x + 0.35, legend_y),
            legend_style.clone(),
        )])
        .map_err(text)?;
    x += 1.1;
    chart
        .draw_series([Circle::new((x + 0.1, legend_y), 7, green.filled())])
        .map_err(text)?;
    chart
        .draw_series([Text::new(
            "intercept",
            (x + 0.35, legend_y),
            legend_style.clone(),
        )])
        .map_err(text)?;
    x += 1.5;
    chart
        .draw_series([Text::new("light → dark: time", (x, legend_y), legend_style)])
        .map_err(text)?;
    root.present().map_err(text)?;
    Ok(())
}

/// Draws the top-down figure to `svg` and `png` (see the module
/// documentation). Fails if there is no position at all, on a non-finite
/// value, or on a write error.
pub fn plot_top_down(
    input: &TopDown,
    title: &str,
    svg: &Path,
    png: &Path,
) -> Result<(), PlotError> {
    ensure_font()?;
    if input.agent.is_empty() && input.visitor.is_empty() {
        return Err(PlotError::Empty {
            file: svg.display().to_string(),
            what: "no agent and no visitor positions".to_string(),
        });
    }
    let agent_ok = input.agent.iter().all(|(t, p)| {
        t.is_finite() && p.position.x.is_finite() && p.position.y.is_finite() && p.yaw.is_finite()
    });
    let visitor_ok = input
        .visitor
        .iter()
        .all(|(t, p)| t.is_finite() && p.x.is_finite() && p.y.is_finite());
    if !(agent_ok && visitor_ok) {
        return Err(PlotError::Draw {
            file: svg.display().to_string(),
            message: "a time, position or yaw is not finite".to_string(),
        });
    }
    let size = top_down_size();
    draw_top_down(SVGBackend::new(svg, size).into_drawing_area(), input, title)
        .map_err(draw_error(svg))?;
    draw_top_down(
        BitMapBackend::new(png, size).into_drawing_area(),
        input,
        title,
    )
    .map_err(draw_error(png))?;
    Ok(())
}
