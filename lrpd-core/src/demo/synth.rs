//! Synthetic C3D recordings: a demonstration's rows written as the markers
//! a [`MarkerMap`] names, so that a mocap pipeline (its marker names, its
//! map) can be tried on a simulated demonstration (`codegen demonstrate -o
//! DEMO.c3d --markers MAP.json`).
//!
//! Markers are placed so that the map reads the rows back: the body and
//! visitor markers symmetrically around their point (a yaw pair that is part
//! of the body list straddles the body point), a yaw pair 0.24 m apart
//! across or along its heading (the head's at 1.6 m), the hand marker at the
//! hand. A marker is missing (residual -1) where a quantity it feeds is. The
//! file is float data in millimetres at the rows' (uniform) rate, time from
//! frame 0. A map whose markers cannot reproduce the rows (a marker given
//! two places, one marker of a yaw pair in the body list) is an error.

use std::collections::HashMap;

use c3dio::prelude::{C3d, MarkerPoint};

use super::c3d::read_recording;
use super::error::{DemoError, Location};
use super::gaps::{RawRow, COLUMNS};
use super::marker_map::{MarkerMap, StandMarkers, YawMarkers};

fn error(message: impl Into<String>) -> DemoError {
    DemoError::C3d {
        loc: Box::new(Location::none()),
        message: message.into(),
    }
}

/// An empty float-format C3D recording in millimetres of the markers
/// `labels`, at `rate` Hz, frames 1 to `frames`, with the parameter groups
/// readers expect; its points are for the caller to push, one row of
/// `labels.len()` per frame.
pub fn empty_c3d(labels: &[String], rate: f32, frames: u16) -> C3d {
    let mut c3d = C3d::new();
    for group in [
        "POINT",
        "ANALOG",
        "EVENT",
        "EVENT_CONTEXT",
        "FORCE_PLATFORM",
        "MANUFACTURER",
        "SEG",
    ] {
        c3d.parameters.insert_group(group, String::new());
    }
    c3d.points.labels = labels.to_vec();
    c3d.points.descriptions = labels.iter().map(|_| String::new()).collect();
    c3d.points.units = ['m', 'm', ' ', ' '];
    c3d.points.frame_rate = rate;
    c3d.points.scale_factor = 1.0;
    c3d.points.first_frame = 1;
    c3d.points.last_frame = frames;
    c3d
}

/// Offsets (metres, in the heading frame: along, across) of `n` markers
/// placed symmetrically around a point (their mean is 0).
fn symmetric(n: usize, radius: f64) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            if n == 1 {
                [0.0, 0.0]
            } else {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                [radius * a.cos(), radius * a.sin()]
            }
        })
        .collect()
}

/// One frame's marker positions (metres) by name; `None` = missing.
type Placed = HashMap<String, Option<[f64; 3]>>;

fn place(
    placed: &mut Placed,
    name: &str,
    at: Option<[f64; 3]>,
    frame: usize,
) -> Result<(), DemoError> {
    match placed.get(name) {
        Some(prev) => {
            let same = match (prev, at) {
                (Some(p), Some(q)) => (0..3).all(|k| (p[k] - q[k]).abs() < 1e-9),
                _ => true,
            };
            if !same {
                return Err(error(format!(
                    "cannot write marker '{name}' for this map: it would need two places at frame {frame} \
                     (it feeds two quantities)"
                )));
            }
            if at.is_none() {
                placed.insert(name.to_string(), None);
            }
        }
        None => {
            placed.insert(name.to_string(), at);
        }
    }
    Ok(())
}

/// The point `(x, y, z)` plus `offset` (along, across) in the frame of
/// `heading`.
fn at(x: f64, y: f64, z: f64, heading: f64, offset: [f64; 2]) -> [f64; 3] {
    let (s, c) = heading.sin_cos();
    [
        x + offset[0] * c - offset[1] * s,
        y + offset[0] * s + offset[1] * c,
        z,
    ]
}

/// The two markers of a yaw pair, 0.24 m apart, around `(x, y, z)`.
fn pair(yaw: &YawMarkers, x: f64, y: f64, z: f64, heading: f64) -> [[f64; 3]; 2] {
    match yaw {
        // front, back
        YawMarkers::FrontBack { .. } => [
            at(x, y, z, heading, [0.12, 0.0]),
            at(x, y, z, heading, [-0.12, 0.0]),
        ],
        // left, right
        YawMarkers::LeftRight { .. } => [
            at(x, y, z, heading, [0.0, 0.12]),
            at(x, y, z, heading, [0.0, -0.12]),
        ],
    }
}

/// Writes `rows` (schema columns, metres and radians, `None` = dropout) as
/// the bytes of a C3D file whose markers `map` reads back as `rows`.
/// Times must be uniform; `source` is not stored (C3D has no place for it).
pub fn write_c3d(rows: &[RawRow], map: &MarkerMap) -> Result<Vec<u8>, DemoError> {
    map.check()?;
    if rows.len() < 2 {
        return Err(error("a recording needs at least 2 frames"));
    }
    if rows.len() > usize::from(u16::MAX) {
        return Err(error(format!(
            "{} frames: more than the 65 535 a C3D header can count",
            rows.len()
        )));
    }
    let times: Vec<f64> = rows
        .iter()
        .map(|r| r[0].ok_or_else(|| error("a frame has no time")))
        .collect::<Result<_, _>>()?;
    let dt = times[1] - times[0];
    let uniform = dt > 0.0
        && times
            .windows(2)
            .all(|w| ((w[1] - w[0]) - dt).abs() <= 1e-6 * dt.max(1e-3));
    if !uniform {
        return Err(error(
            "C3D frames are uniform in time: this demonstration's time steps are not",
        ));
    }
    let rate = 1.0 / dt;
    let in_body = |n: &str| map.body.iter().any(|b| b == n);
    let [ya, yb] = map.body_yaw.labels();
    let yaw_in_body = match (in_body(ya), in_body(yb)) {
        (true, true) => true,
        (false, false) => false,
        _ => {
            return Err(error(format!(
                "cannot write this map: only one of the body yaw markers '{ya}', '{yb}' is a body marker \
                 (both or neither must be)"
            )))
        }
    };
    let mut labels: Vec<String> = Vec::new();
    let mut frames: Vec<Placed> = Vec::with_capacity(rows.len());
    for (f, r) in rows.iter().enumerate() {
        let mut placed = Placed::new();
        let body = match (r[1], r[2], r[3]) {
            (Some(x), Some(y), yaw) => Some((x, y, yaw)),
            _ => None,
        };
        // Body yaw pair, straddling the body point.
        let heading = r[3];
        let yaw_points = match (body, heading) {
            (Some((x, y, _)), Some(h)) => Some(pair(&map.body_yaw, x, y, 1.0, h)),
            _ => None,
        };
        place(&mut placed, ya, yaw_points.map(|p| p[0]), f)?;
        place(&mut placed, yb, yaw_points.map(|p| p[1]), f)?;
        // The other body markers, symmetric around the body point.
        let others: Vec<&String> = map
            .body
            .iter()
            .filter(|n| !yaw_in_body || (n.as_str() != ya && n.as_str() != yb))
            .collect();
        let offsets = symmetric(others.len(), 0.1);
        for (n, o) in others.iter().zip(offsets) {
            let p = body.map(|(x, y, _)| at(x, y, 1.0, heading.unwrap_or(0.0), o));
            // With the yaw pair in the body list, a missing yaw makes the
            // body missing too (it is their centroid).
            let p = if yaw_in_body && yaw_points.is_none() {
                None
            } else {
                p
            };
            place(&mut placed, n, p, f)?;
        }
        // Head yaw pair at 1.6 m above the body.
        let head = match (body, r[4]) {
            (Some((x, y, _)), Some(h)) => Some(pair(&map.head_yaw, x, y, 1.6, h)),
            _ => None,
        };
        let [ha, hb] = map.head_yaw.labels();
        place(&mut placed, ha, head.map(|p| p[0]), f)?;
        place(&mut placed, hb, head.map(|p| p[1]), f)?;
        let hand = match (r[5], r[6], r[7]) {
            (Some(x), Some(y), Some(z)) => Some([x, y, z]),
            _ => None,
        };
        place(&mut placed, &map.hand, hand, f)?;
        let visitor = match (r[8], r[9]) {
            (Some(x), Some(y)) => Some((x, y)),
            _ => None,
        };
        for (n, o) in map.visitor.iter().zip(symmetric(map.visitor.len(), 0.1)) {
            place(
                &mut placed,
                n,
                visitor.map(|(x, y)| at(x, y, 1.6, 0.0, o)),
                f,
            )?;
        }
        match &map.stand {
            StandMarkers::Markers(list) => {
                let stand = match (r[10], r[11]) {
                    (Some(x), Some(y)) => Some((x, y)),
                    _ => None,
                };
                for (n, o) in list.iter().zip(symmetric(list.len(), 0.1)) {
                    place(&mut placed, n, stand.map(|(x, y)| at(x, y, 1.1, 0.0, o)), f)?;
                }
            }
            StandMarkers::Fixed(p) => {
                // Read back in the file's units: millimetres.
                let fixed = [p[0] * 1e-3, p[1] * 1e-3];
                if let (Some(x), Some(y)) = (r[10], r[11]) {
                    if (x - fixed[0]).abs() > 1e-6 || (y - fixed[1]).abs() > 1e-6 {
                        return Err(error(format!(
                            "the map's fixed stand ({}, {}) mm is not this demonstration's stand \
                             ({:.4}, {:.4}) m at frame {f}",
                            p[0], p[1], x, y
                        )));
                    }
                }
            }
        }
        if f == 0 {
            let mut names: Vec<&String> = placed.keys().collect();
            names.sort();
            labels = names.into_iter().cloned().collect();
        }
        frames.push(placed);
    }
    let mut c3d = empty_c3d(&labels, rate as f32, rows.len() as u16);
    for placed in &frames {
        let row = labels
            .iter()
            .map(|n| match placed.get(n).copied().flatten() {
                Some(p) => {
                    let mut m = MarkerPoint::new(
                        (p[0] * 1e3) as f32,
                        (p[1] * 1e3) as f32,
                        (p[2] * 1e3) as f32,
                    );
                    m.residual = 1.0;
                    m
                }
                None => {
                    let mut m = MarkerPoint::new(0.0, 0.0, 0.0);
                    m.residual = -1.0;
                    m
                }
            })
            .collect();
        c3d.points.push_row(row);
    }
    let bytes = c3d
        .to_bytes()
        .map_err(|e| error(format!("cannot write the C3D file: {e}")))?;
    check_round_trip(&bytes, rows, map)?;
    Ok(bytes)
}

/// Reads `bytes` back through `map` and checks the values that come back
/// are the rows' (to the file's float precision; time to the f32 rate).
fn check_round_trip(bytes: &[u8], rows: &[RawRow], map: &MarkerMap) -> Result<(), DemoError> {
    let back = read_recording(bytes)?.rows(map)?;
    for (f, (a, b)) in rows.iter().zip(&back).enumerate() {
        for c in 1..COLUMNS.len() {
            if let (Some(x), Some(y)) = (a[c], b[c]) {
                let d = if super::gaps::is_angle_column(c) {
                    super::gaps::wrap_angle(x - y).abs()
                } else {
                    (x - y).abs()
                };
                if d > 1e-4 {
                    return Err(error(format!(
                        "cannot write this map: column '{}' at frame {f} would read back as {y} instead of {x}",
                        COLUMNS[c]
                    )));
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows() -> Vec<RawRow> {
        (0..50)
            .map(|f| {
                let t = f as f64 / 50.0;
                let mut r: RawRow = [
                    Some(t),
                    Some(0.5 + t),
                    Some(2.0),
                    Some(0.3),
                    Some(-2.9),
                    Some(0.7 + t),
                    Some(2.2),
                    Some(1.1),
                    Some(6.0 - t),
                    Some(1.0),
                    Some(4.7),
                    Some(2.7),
                ];
                if f == 10 {
                    r[4] = None; // a head-yaw dropout
                }
                r
            })
            .collect()
    }

    #[test]
    fn a_written_recording_reads_back_through_its_map() {
        let map = MarkerMap::default();
        let bytes = write_c3d(&rows(), &map).expect("writes");
        let back = read_recording(&bytes)
            .expect("reads")
            .rows(&map)
            .expect("maps");
        assert_eq!(back.len(), 50);
        for (a, b) in rows().iter().zip(&back) {
            for c in 0..COLUMNS.len() {
                match (a[c], b[c]) {
                    (Some(x), Some(y)) => assert!((x - y).abs() < 1e-4, "{c}: {x} {y}"),
                    (x, y) => assert_eq!(x.is_none(), y.is_none(), "{c}"),
                }
            }
        }
    }

    #[test]
    fn maps_that_cannot_be_written_are_errors() {
        // The hand and a head marker in one place.
        let map = MarkerMap {
            hand: "LFHD".into(),
            ..MarkerMap::default()
        };
        let e = write_c3d(&rows(), &map).err().map(|e| e.to_string());
        assert!(e.unwrap_or_default().contains("'LFHD'"));
        // RASI is not a body marker.
        let map = MarkerMap {
            body: vec!["LASI".into(), "LPSI".into()],
            ..MarkerMap::default()
        };
        let e = write_c3d(&rows(), &map).err().map(|e| e.to_string());
        assert!(e
            .unwrap_or_default()
            .contains("only one of the body yaw markers"));
        let mut uneven = rows();
        uneven[5][0] = Some(0.101);
        let e = write_c3d(&uneven, &MarkerMap::default())
            .err()
            .map(|e| e.to_string());
        assert!(e.unwrap_or_default().contains("uniform"));
    }
}
