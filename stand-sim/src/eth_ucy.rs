//! Real pedestrian tracks from the ETH/UCY files (`frame pedestrian_id x y`,
//! tab or space separated, one observation per line, a pedestrian's lines not
//! contiguous) turned into [`Track`]s.
//!
//! Time is `frame / 25` seconds: the files sample every 10 frames, 0.4 s
//! (2.5 Hz). Frames and ids are written as decimals (`780`, `1.0`) and must be
//! whole numbers. Errors give the file, the 1-based line and the 1-based
//! column.

use std::collections::BTreeMap;
use std::path::Path;

use nalgebra::Point2;

use crate::error::TrackError;
use crate::track::{Track, TrackSample};

/// The ETH/UCY recordings bundled with the project (`stand-sim/data/eth-ucy`:
/// `biwi_eth.txt`, `biwi_hotel.txt`, `crowds_zara01.txt`, `students003.txt`,
/// with their provenance in its `README.md`), as a path in the source tree.
pub const DATA_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/eth-ucy");

/// The bundled ETH/UCY files, in [`DATA_DIR`].
pub const FILES: [&str; 4] = [
    "biwi_eth.txt",
    "biwi_hotel.txt",
    "crowds_zara01.txt",
    "students003.txt",
];

/// Video frames per second of the ETH/UCY recordings (10 frames = 0.4 s).
pub const FRAMES_PER_SECOND: f64 = 25.0;

/// Summary of one pedestrian of a file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PedestrianInfo {
    /// Pedestrian id in the file.
    pub id: u32,
    /// Number of observations.
    pub samples: usize,
    /// Time from first to last observation, seconds.
    pub duration: f64,
    /// Length of the walked polyline, metres.
    pub path_length: f64,
    /// Distance from the first to the last observation, metres.
    pub displacement: f64,
}

/// What [`pick`] considers "long enough".
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LongEnough {
    /// Minimum duration, seconds.
    pub min_duration: f64,
    /// Minimum walked length, metres.
    pub min_path_length: f64,
    /// Minimum net displacement / path length (1 = perfectly straight), so
    /// that the pedestrian actually goes somewhere.
    pub min_straightness: f64,
}

impl Default for LongEnough {
    /// At least 8 s and 7 m (a corridor crossing from x = −1 to x = 6), with
    /// straightness ≥ 0.8.
    fn default() -> Self {
        Self {
            min_duration: 8.0,
            min_path_length: 7.0,
            min_straightness: 0.8,
        }
    }
}

/// Every pedestrian's observations, grouped by id and sorted by frame.
fn read_all(path: &Path) -> Result<BTreeMap<u32, Vec<TrackSample>>, TrackError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| TrackError::Io {
        file: file.clone(),
        source,
    })?;
    parse(&file, &text)
}

/// Parses the text of an ETH/UCY file; `file` names it in errors.
fn parse(file: &str, text: &str) -> Result<BTreeMap<u32, Vec<TrackSample>>, TrackError> {
    const NAMES: [&str; 4] = ["frame", "pedestrian_id", "x", "y"];
    // (frame, sample, line) per pedestrian, sorted afterwards.
    let mut by_id: BTreeMap<u32, Vec<(u64, TrackSample, u64)>> = BTreeMap::new();
    for (index, line) in text.lines().enumerate() {
        let row = index as u64 + 1;
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split_whitespace().collect();
        if fields.len() != 4 {
            return Err(TrackError::FieldCount {
                file: file.to_string(),
                row,
                expected: 4,
                found: fields.len(),
            });
        }
        let mut values = [0.0; 4];
        for (column, (cell, slot)) in fields.iter().zip(values.iter_mut()).enumerate() {
            let value: f64 = cell.parse().map_err(|_| TrackError::Parse {
                file: file.to_string(),
                row,
                column: column + 1,
                name: NAMES[column].to_string(),
                value: cell.to_string(),
            })?;
            let integral = column < 2;
            let ok = value.is_finite()
                && (!integral
                    || (value >= 0.0 && value.fract() == 0.0 && value <= u32::MAX as f64));
            if !ok {
                return Err(TrackError::BadValue {
                    file: file.to_string(),
                    row,
                    column: column + 1,
                    name: NAMES[column].to_string(),
                    reason: if integral {
                        format!("{value} is not a non-negative whole number")
                    } else {
                        format!("{value} is not finite")
                    },
                });
            }
            *slot = value;
        }
        let [frame, id, x, y] = values;
        by_id.entry(id as u32).or_default().push((
            frame as u64,
            TrackSample {
                t: frame / FRAMES_PER_SECOND,
                position: Point2::new(x, y),
            },
            row,
        ));
    }
    let mut out = BTreeMap::new();
    for (id, mut rows) in by_id {
        rows.sort_by_key(|r| r.0);
        if let Some(w) = rows.windows(2).find(|w| w[0].0 == w[1].0) {
            return Err(TrackError::NotIncreasing {
                file: file.to_string(),
                row: w[1].2,
                column: 1,
                name: "frame".to_string(),
                t: w[1].1.t,
                previous: w[0].1.t,
            });
        }
        out.insert(id, rows.into_iter().map(|r| r.1).collect());
    }
    Ok(out)
}

fn info(id: u32, samples: &[TrackSample]) -> PedestrianInfo {
    let path_length = samples
        .windows(2)
        .map(|w| nalgebra::distance(&w[0].position, &w[1].position))
        .sum();
    let (first, last) = (samples[0], samples[samples.len() - 1]);
    PedestrianInfo {
        id,
        samples: samples.len(),
        duration: last.t - first.t,
        path_length,
        displacement: nalgebra::distance(&first.position, &last.position),
    }
}

/// Every pedestrian of the file with its duration and path length, by id.
pub fn list(path: impl AsRef<Path>) -> Result<Vec<PedestrianInfo>, TrackError> {
    Ok(read_all(path.as_ref())?
        .iter()
        .map(|(id, samples)| info(*id, samples))
        .collect())
}

/// One pedestrian's track (time `frame / 25` s, positions as in the file).
/// Fails if the id is absent or the pedestrian has a single observation.
pub fn pedestrian(path: impl AsRef<Path>, id: u32) -> Result<Track, TrackError> {
    let path = path.as_ref();
    let file = path.display().to_string();
    let mut all = read_all(path)?;
    let samples = all
        .remove(&id)
        .ok_or_else(|| TrackError::UnknownPedestrian {
            file: file.clone(),
            id,
        })?;
    Track::new(format!("{file} pedestrian {id}"), samples)
}

/// The first pedestrian (smallest id) satisfying `criteria`, with its track.
pub fn pick(
    path: impl AsRef<Path>,
    criteria: &LongEnough,
) -> Result<(PedestrianInfo, Track), TrackError> {
    let path = path.as_ref();
    pick_up_to(path, criteria, 1)?
        .into_iter()
        .next()
        .ok_or_else(|| TrackError::NoLongPedestrian {
            file: path.display().to_string(),
            min_duration: criteria.min_duration,
            min_path_length: criteria.min_path_length,
        })
}

/// Up to `n` pedestrians satisfying `criteria`, smallest ids first, with
/// their tracks.
pub fn pick_up_to(
    path: impl AsRef<Path>,
    criteria: &LongEnough,
    n: usize,
) -> Result<Vec<(PedestrianInfo, Track)>, TrackError> {
    let path = path.as_ref();
    let file = path.display().to_string();
    let mut out = Vec::new();
    for (id, samples) in read_all(path)? {
        if out.len() >= n {
            break;
        }
        if samples.len() < 2 {
            continue;
        }
        let i = info(id, &samples);
        if i.duration >= criteria.min_duration
            && i.path_length >= criteria.min_path_length
            && i.displacement >= criteria.min_straightness * i.path_length
        {
            let track = Track::new(format!("{file} pedestrian {id}"), samples)?;
            out.push((i, track));
        }
    }
    Ok(out)
}

/// `n` long-enough pedestrians ([`LongEnough::default`]) from the bundled
/// files ([`DATA_DIR`]), taken in turn from each file (smallest ids first),
/// named `FILE-STEM #ID`.
pub fn bundled_tracks(n: usize) -> Result<Vec<(String, Track)>, TrackError> {
    let per_file = n.div_ceil(FILES.len());
    let mut by_file = Vec::new();
    for f in FILES {
        let path = Path::new(DATA_DIR).join(f);
        let stem = f.trim_end_matches(".txt");
        by_file.push(
            pick_up_to(&path, &LongEnough::default(), per_file)?
                .into_iter()
                .map(|(i, t)| (format!("{stem} #{}", i.id), t))
                .collect::<Vec<_>>(),
        );
    }
    let mut out = Vec::new();
    for k in 0..per_file {
        for tracks in &by_file {
            if let Some(t) = tracks.get(k) {
                if out.len() < n {
                    out.push(t.clone());
                }
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_non_contiguous_rows_and_sorts_frames() {
        let text = "20\t1.0\t2.0\t0.0\n0\t1.0\t0.0\t0.0\n0\t2.0\t5.0\t5.0\n10\t1.0\t1.0\t0.0\n10\t2.0\t5.0\t6.0\n";
        let all = parse("mini.txt", text).unwrap();
        assert_eq!(all.len(), 2);
        let p1 = &all[&1];
        assert_eq!(
            p1.iter().map(|s| s.t).collect::<Vec<_>>(),
            vec![0.0, 0.4, 0.8]
        );
        assert_eq!(p1[2].position, Point2::new(2.0, 0.0));
        let i = info(1, p1);
        assert!((i.duration - 0.8).abs() < 1e-12 && (i.path_length - 2.0).abs() < 1e-12);
    }

    #[test]
    fn errors_name_line_and_column() {
        match parse("f.txt", "0\t1\t0\t0\n10\t1\tx\t0\n") {
            Err(TrackError::Parse {
                row, column, name, ..
            }) => {
                assert_eq!((row, column, name.as_str()), (2, 3, "x"))
            }
            other => panic!("{other:?}"),
        }
        match parse("f.txt", "0\t1\t0\n") {
            Err(TrackError::FieldCount { row, found, .. }) => assert_eq!((row, found), (1, 3)),
            other => panic!("{other:?}"),
        }
        match parse("f.txt", "0\t1.5\t0\t0\n") {
            Err(TrackError::BadValue { row, column, .. }) => assert_eq!((row, column), (1, 2)),
            other => panic!("{other:?}"),
        }
        match parse("f.txt", "0\t1\t0\t0\n\n0\t1\t1\t1\n") {
            Err(TrackError::NotIncreasing { row, .. }) => assert_eq!(row, 3),
            other => panic!("{other:?}"),
        }
    }
}
