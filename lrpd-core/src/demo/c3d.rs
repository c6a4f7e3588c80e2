//! The C3D motion-capture reader and the [`MarkerMap`] from marker labels to
//! demonstration entities.
//!
//! C3D files are parsed with the `c3dio` crate. Each demonstration entity is
//! computed from markers named by a [`MarkerMap`]:
//!
//! * body position: centroid (x, y) of the `body` markers;
//! * body yaw / head yaw: heading of a marker pair, either front/back
//!   (direction back → front) or left/right (direction right → left turned
//!   by -90°);
//! * hand: the `hand` marker (x, y, z);
//! * visitor and stand: centroid (x, y) of their markers.
//!
//! A point whose residual is negative (the C3D "invalid point" flag) is a
//! dropout; an entity is a dropout whenever any of its markers is (and a yaw
//! whose two markers coincide on the floor is a dropout too). Dropouts are
//! then filled by the shared [`validate`](super::gaps::validate), rows being
//! 0-based frame indices of the file. Coordinates are converted to metres
//! from the file's `POINT:UNITS` (`mm`, `cm`, `m`; blank means `mm`), and
//! time is `frame index / POINT:RATE`, starting at 0. The C3D laboratory
//! frame is taken as the world frame (z up).

use std::panic::{catch_unwind, AssertUnwindSafe};

use c3dio::C3d;
use serde::{Deserialize, Serialize};

use super::error::{DemoError, Location, Row};
use super::frame::Demonstration;
use super::gaps::{validate, RawRow, RawTable};
use super::load::LoadOptions;

/// A pair of markers giving a heading on the floor.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum YawMarkers {
    /// Heading from the `back` marker toward the `front` marker.
    FrontBack {
        /// Marker in front.
        front: String,
        /// Marker behind.
        back: String,
    },
    /// Heading perpendicular to the right → left direction (forward is the
    /// left direction turned clockwise by 90°).
    LeftRight {
        /// Marker on the left.
        left: String,
        /// Marker on the right.
        right: String,
    },
}

impl YawMarkers {
    fn labels(&self) -> [&str; 2] {
        match self {
            YawMarkers::FrontBack { front, back } => [front, back],
            YawMarkers::LeftRight { left, right } => [left, right],
        }
    }

    /// The heading (radians, counter-clockwise from +x) given the floor
    /// positions of the pair's first and second markers, in the order of
    /// the variant's fields. `None` when the two coincide.
    pub fn heading(&self, first: [f64; 2], second: [f64; 2]) -> Option<f64> {
        let dx = first[0] - second[0];
        let dy = first[1] - second[1];
        if dx == 0.0 && dy == 0.0 {
            return None;
        }
        Some(match self {
            YawMarkers::FrontBack { .. } => dy.atan2(dx),
            // forward = (left - right) rotated by -90°: (x, y) -> (y, -x)
            YawMarkers::LeftRight { .. } => (-dx).atan2(dy),
        })
    }
}

/// Which C3D marker labels make up each demonstration entity.
///
/// Deserializable (e.g. from JSON); missing keys take their default.
/// Labels are compared exactly after trimming surrounding spaces.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MarkerMap {
    /// Markers whose centroid is the body position (at least one).
    pub body: Vec<String>,
    /// Marker pair giving the body yaw.
    pub body_yaw: YawMarkers,
    /// Marker pair giving the head yaw.
    pub head_yaw: YawMarkers,
    /// The hand marker.
    pub hand: String,
    /// Markers whose centroid is the visitor position (at least one).
    pub visitor: Vec<String>,
    /// Markers whose centroid is the stand position (at least one).
    pub stand: Vec<String>,
}

impl Default for MarkerMap {
    /// Vicon Plug-in Gait names for the demonstrator (pelvis `LASI`, `RASI`,
    /// `LPSI`, `RPSI`; head `LFHD`, `RFHD`; left finger `LFIN`) plus single
    /// `VISITOR` and `STAND` markers.
    fn default() -> Self {
        let s = |x: &str| x.to_string();
        MarkerMap {
            body: vec![s("LASI"), s("RASI"), s("LPSI"), s("RPSI")],
            body_yaw: YawMarkers::LeftRight {
                left: s("LASI"),
                right: s("RASI"),
            },
            head_yaw: YawMarkers::LeftRight {
                left: s("LFHD"),
                right: s("RFHD"),
            },
            hand: s("LFIN"),
            visitor: vec![s("VISITOR")],
            stand: vec![s("STAND")],
        }
    }
}

/// Levenshtein distance between two strings, compared case-insensitively.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.to_lowercase().chars().collect();
    let b: Vec<char> = b.to_lowercase().chars().collect();
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    let mut current = vec![0; b.len() + 1];
    for (i, ca) in a.iter().enumerate() {
        current[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitute = previous[j] + usize::from(ca != cb);
            current[j + 1] = substitute.min(previous[j + 1] + 1).min(current[j] + 1);
        }
        std::mem::swap(&mut previous, &mut current);
    }
    previous[b.len()]
}

/// The available label closest to `wanted` by edit distance, if close enough
/// (at most half of the longer length, and at least one character in common).
fn closest<'a>(wanted: &str, available: &'a [String]) -> Option<&'a String> {
    let mut best: Option<(usize, &String)> = None;
    for label in available {
        let d = edit_distance(wanted, label);
        if best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, label));
        }
    }
    best.and_then(|(d, label)| {
        let limit = wanted.chars().count().max(label.chars().count()) / 2;
        (d <= limit.max(1)).then_some(label)
    })
}

/// Resolved column indices of the markers of one entity.
struct Resolved {
    body: Vec<usize>,
    body_yaw: [usize; 2],
    head_yaw: [usize; 2],
    hand: usize,
    visitor: Vec<usize>,
    stand: Vec<usize>,
}

fn find(labels: &[String], wanted: &str, role: &str) -> Result<usize, DemoError> {
    let wanted_trimmed = wanted.trim();
    labels
        .iter()
        .position(|l| l.trim() == wanted_trimmed)
        .ok_or_else(|| DemoError::MarkerNotFound {
            loc: Box::new(Location::none()),
            marker: wanted_trimmed.to_string(),
            role: role.to_string(),
            available: labels.iter().map(|l| l.trim().to_string()).collect(),
            suggestion: closest(wanted_trimmed, labels).map(|l| l.trim().to_string()),
        })
}

fn find_all(labels: &[String], wanted: &[String], role: &str) -> Result<Vec<usize>, DemoError> {
    if wanted.is_empty() {
        return Err(DemoError::InvalidMarkerMap {
            loc: Box::new(Location::none()),
            message: format!("no {role} marker listed"),
        });
    }
    wanted.iter().map(|w| find(labels, w, role)).collect()
}

fn resolve(map: &MarkerMap, labels: &[String]) -> Result<Resolved, DemoError> {
    let pair = |yaw: &YawMarkers, role: &str| -> Result<[usize; 2], DemoError> {
        let [a, b] = yaw.labels();
        Ok([find(labels, a, role)?, find(labels, b, role)?])
    };
    Ok(Resolved {
        body: find_all(labels, &map.body, "body")?,
        body_yaw: pair(&map.body_yaw, "body yaw")?,
        head_yaw: pair(&map.head_yaw, "head yaw")?,
        hand: find(labels, &map.hand, "hand")?,
        visitor: find_all(labels, &map.visitor, "visitor")?,
        stand: find_all(labels, &map.stand, "stand")?,
    })
}

/// Describes the markers of an entity for error messages: `marker 'A'` or
/// `markers 'A', 'B'`.
fn describe_markers<S: AsRef<str>>(labels: &[S]) -> String {
    let quoted: Vec<String> = labels
        .iter()
        .map(|l| format!("'{}'", l.as_ref().trim()))
        .collect();
    if quoted.len() == 1 {
        format!("marker {}", quoted.join(", "))
    } else {
        format!("markers {}", quoted.join(", "))
    }
}

/// Metres per unit of the C3D `POINT:UNITS` text.
fn unit_scale(units: &str) -> Result<f64, DemoError> {
    match units.trim().to_ascii_lowercase().as_str() {
        "" | "mm" => Ok(1e-3),
        "cm" => Ok(1e-2),
        "m" => Ok(1.0),
        other => Err(DemoError::C3d {
            loc: Box::new(Location::none()),
            message: format!("unsupported POINT:UNITS '{other}' (expected mm, cm or m)"),
        }),
    }
}

fn c3d_error(message: impl Into<String>) -> DemoError {
    DemoError::C3d {
        loc: Box::new(Location::none()),
        message: message.into(),
    }
}

/// Byte order of a C3D file's integers.
#[derive(Clone, Copy, PartialEq)]
enum Endian {
    Little,
    Big,
}

fn word(bytes: &[u8], at: usize, endian: Endian) -> Option<u16> {
    let b: [u8; 2] = bytes.get(at..at.checked_add(2)?)?.try_into().ok()?;
    Some(match endian {
        Endian::Little => u16::from_le_bytes(b),
        Endian::Big => u16::from_be_bytes(b),
    })
}

/// One record of the C3D parameter section, as c3dio walks it.
struct Record {
    /// The group id byte: negative for a group, positive for a parameter.
    id: i8,
    /// The name, trimmed and upper-case.
    label: String,
    /// Byte offset of the parameter's type byte (parameters only).
    content: usize,
}

/// Walks the parameter section exactly as c3dio does: from byte 512 + 4
/// to the start of the data section (`end`), each record's offset being
/// relative to the byte after its name, until a group id of 0 or the end.
/// Every byte c3dio would read must lie inside the section; a record that
/// reaches past it (c3dio would index out of bounds), a name length or
/// group id of -128 (it takes their absolute value) or dimensions whose
/// product overflows are errors.
fn walk_parameters(bytes: &[u8], end: usize, endian: Endian) -> Result<Vec<Record>, DemoError> {
    let section = bytes.get(512..end).unwrap_or_default();
    let len = section.len();
    let mut out = Vec::new();
    let mut index = 4usize;
    let past = |at: usize, what: &str| {
        c3d_error(format!(
            "parameter record at byte {}: its {what} runs past the parameter section (which ends at byte {end})",
            512 + at
        ))
    };
    // `index` strictly increases (each record is at least 4 bytes): the walk ends.
    while index + 1 < len {
        let id = i8::from_ne_bytes([section[index + 1]]);
        if id == 0 {
            break;
        }
        let name_len = i8::from_ne_bytes([section[index]]);
        if id == i8::MIN || name_len == i8::MIN {
            return Err(c3d_error(format!(
                "parameter record at byte {}: {} -128 is out of range (C3D allows -127 to 127)",
                512 + index,
                if id == i8::MIN {
                    "group id"
                } else {
                    "name length"
                }
            )));
        }
        let mut i = index + 2;
        let n = usize::from(name_len.unsigned_abs());
        let name = section.get(i..i + n).ok_or_else(|| past(index, "name"))?;
        let label = String::from_utf8_lossy(name).trim().to_ascii_uppercase();
        i += n;
        let offset = word(section, i, endian).ok_or_else(|| past(index, "offset"))?;
        let next = usize::from(offset) + i;
        i += 2;
        let content = i;
        if id > 0 {
            let kind = i8::from_ne_bytes([*section.get(i).ok_or_else(|| past(index, "type"))?]);
            let size = match kind {
                -1 | 1 => 1usize,
                2 => 2,
                4 => 4,
                // c3dio refuses the type with an error: nothing more to check.
                _ => {
                    out.push(Record {
                        id,
                        label,
                        content: 512 + content,
                    });
                    break;
                }
            };
            let ndims = usize::from(
                *section
                    .get(i + 1)
                    .ok_or_else(|| past(index, "dimensions"))?,
            );
            i += 2;
            let dims = section
                .get(i..i + ndims)
                .ok_or_else(|| past(index, "dimensions"))?;
            i += ndims;
            let product = dims
                .iter()
                .filter(|&&d| d != 0 && (kind == -1 || d != 1))
                .try_fold(1usize, |a, &d| a.checked_mul(usize::from(d)))
                .and_then(|p| p.checked_mul(size))
                .ok_or_else(|| {
                    c3d_error(format!(
                        "parameter '{label}' (byte {}): dimensions {dims:?} overflow",
                        512 + index
                    ))
                })?;
            if i + product > len {
                // c3dio refuses this with an error.
                out.push(Record {
                    id,
                    label,
                    content: 512 + content,
                });
                break;
            }
            i += product;
        }
        let dlen = usize::from(*section.get(i).ok_or_else(|| past(index, "description"))?);
        section
            .get(i + 1..i + 1 + dlen)
            .ok_or_else(|| past(index, "description"))?;
        out.push(Record {
            id,
            label,
            content: 512 + content,
        });
        index = next;
    }
    Ok(out)
}

/// A parameter's type, dimensions and the offset of its data.
fn parameter_shape(bytes: &[u8], r: &Record) -> Option<(i8, Vec<usize>, usize)> {
    let kind = i8::from_ne_bytes([*bytes.get(r.content)?]);
    let n = usize::from(*bytes.get(r.content + 1)?);
    let dims = bytes
        .get(r.content + 2..r.content + 2 + n)?
        .iter()
        .map(|&d| usize::from(d))
        .collect();
    Some((kind, dims, r.content + 2 + n))
}

/// The parameter `group:name` of the walked `records`.
fn find_record<'a>(records: &'a [Record], group: &str, name: &str) -> Option<&'a Record> {
    let group_id = records
        .iter()
        .find(|r| r.id < 0 && r.label == group)?
        .id
        .checked_neg()?;
    records.iter().find(|r| r.id == group_id && r.label == name)
}

/// The integer values (type 1 or 2) of a parameter.
fn integer_values(bytes: &[u8], endian: Endian, r: &Record) -> Option<Vec<i64>> {
    let (kind, dims, data) = parameter_shape(bytes, r)?;
    let count = dims
        .iter()
        .try_fold(1usize, |a, &d| a.checked_mul(d))?
        .min(16);
    (0..count)
        .map(|k| match kind {
            1 => bytes
                .get(data + k)
                .map(|&b| i64::from(i8::from_ne_bytes([b]))),
            2 => word(bytes, data + 2 * k, endian)
                .map(|w| i64::from(i16::from_ne_bytes(w.to_ne_bytes()))),
            _ => None,
        })
        .collect()
}

/// The first float value (type 4) of a parameter.
fn float_value(bytes: &[u8], endian: Endian, r: &Record) -> Option<f32> {
    let (kind, _, data) = parameter_shape(bytes, r)?;
    if kind != 4 {
        return None;
    }
    let b: [u8; 4] = bytes.get(data..data + 4)?.try_into().ok()?;
    Some(match endian {
        Endian::Little => f32::from_le_bytes(b),
        Endian::Big => f32::from_be_bytes(b),
    })
}

/// Finds the integer value of parameter `group:name` by walking the C3D
/// parameter section (only what the sanity checks need).
fn find_integer_parameter(
    records: &[Record],
    bytes: &[u8],
    endian: Endian,
    group: &str,
    name: &str,
) -> Option<i64> {
    let r = find_record(records, group, name)?;
    integer_values(bytes, endian, r)?.first().copied()
}

/// The groups c3dio adds when a file lacks them, numbering them after the
/// largest group id (an `i8`).
const C3DIO_REQUIRED_GROUPS: [&str; 8] = [
    "POINT",
    "ANALOG",
    "FORCE_PLATFORM",
    "EVENT",
    "EVENT_CONTEXT",
    "TRIAL",
    "MANUFACTURER",
    "SEG",
];

/// Rejects parameter sections whose values c3dio would overflow on: a
/// group id or name length of -128 (it takes their absolute value), group
/// ids too large to number the groups it adds, parameter dimensions whose
/// product overflows, a `TRIAL:ACTUAL_START_FIELD`/`ACTUAL_END_FIELD` pair
/// that is inverted or beyond its 16-bit arithmetic, and a non-finite or
/// out-of-range `POINT:FRAMES` / `POINT:LONG_FRAMES`.
fn precheck_parameters(records: &[Record], bytes: &[u8], endian: Endian) -> Result<(), DemoError> {
    let mut max_group = 0i8;
    for r in records {
        if r.id < 0 {
            max_group = max_group.max(-r.id);
        }
    }
    let missing = C3DIO_REQUIRED_GROUPS
        .iter()
        .filter(|g| !records.iter().any(|r| r.id < 0 && r.label == **g))
        .count();
    if usize::from(max_group.unsigned_abs()) + missing > 127 {
        let limit = 127 - missing;
        return Err(c3d_error(format!(
            "parameter group id {max_group} is too large to read: the file lacks {missing} of the standard groups,              which are numbered after the largest id (ids up to {limit} can be read)"
        )));
    }
    let field = |name: &str| -> Result<Option<usize>, DemoError> {
        let Some(r) = find_record(records, "TRIAL", name) else {
            return Ok(None);
        };
        let Some(v) = integer_values(bytes, endian, r) else {
            return Ok(None);
        };
        if v.len() != 2 {
            return Ok(None);
        }
        // c3dio: low as u16 + high as u16 * 65535, in 16-bit arithmetic.
        let (low, high) = (v[0] as i16 as u16, v[1] as i16 as u16);
        if high > 1 {
            return Err(c3d_error(format!(
                "TRIAL:{name} = [{}, {}]: the high word {high} is out of range (at most 1)",
                v[0], v[1]
            )));
        }
        Ok(Some(usize::from(low) + usize::from(high) * 65535))
    };
    let (first, last) = (field("ACTUAL_START_FIELD")?, field("ACTUAL_END_FIELD")?);
    if let (Some(first), Some(last)) = (first, last) {
        if last < first {
            return Err(c3d_error(format!(
                "TRIAL:ACTUAL_START_FIELD {first} is after TRIAL:ACTUAL_END_FIELD {last} (an inverted frame range)"
            )));
        }
    }
    for name in ["FRAMES", "LONG_FRAMES"] {
        let Some(r) = find_record(records, "POINT", name) else {
            continue;
        };
        if let Some(v) = float_value(bytes, endian, r) {
            if !v.is_finite() || v < 0.0 {
                return Err(c3d_error(format!(
                    "POINT:{name} is {v}, not a finite frame count"
                )));
            }
            if f64::from(v) > f64::from(u32::MAX) {
                return Err(c3d_error(format!(
                    "POINT:{name} is {v}, more frames than a C3D file can hold"
                )));
            }
        }
    }
    Ok(())
}

/// Rejects files whose header would make c3dio misbehave: out-of-range
/// sections, impossible frame ranges, and dimensions that would make it
/// allocate far more memory than the file could hold.
fn precheck(bytes: &[u8]) -> Result<(), DemoError> {
    let (Some(&parameter_block), Some(&magic)) = (bytes.first(), bytes.get(1)) else {
        return Err(c3d_error("file too short"));
    };
    if bytes.len() < 512 {
        return Err(c3d_error(format!(
            "file too short ({} bytes; a C3D header alone is 512)",
            bytes.len()
        )));
    }
    if magic != 0x50 {
        return Err(c3d_error(format!(
            "not a C3D file (second byte is 0x{magic:02x}, expected 0x50)"
        )));
    }
    let parameter_start = 512 * (usize::from(parameter_block).max(1) - 1);
    if parameter_block < 2 || bytes.len() < parameter_start + 512 {
        return Err(c3d_error(format!(
            "parameter section (block {parameter_block}) is outside the file"
        )));
    }
    let endian = match bytes.get(parameter_start + 3) {
        Some(0x54) | Some(0x55) => Endian::Little,
        Some(0x56) => Endian::Big,
        other => {
            return Err(c3d_error(format!(
                "unknown processor type {:?} (expected 0x54, 0x55 or 0x56)",
                other.copied().unwrap_or(0)
            )))
        }
    };
    let header = |w: usize| word(bytes, 2 * w, endian).map_or(0, usize::from);
    let (markers, analog_per_frame) = (header(1), header(2));
    let (first, last) = (header(3), header(4));
    let data_block = header(8);
    let analog_per_channel = header(9);
    if data_block <= usize::from(parameter_block) {
        return Err(c3d_error(format!(
            "data section (block {data_block}) does not follow the parameters (block {parameter_block})"
        )));
    }
    if last < first || last - first + 1 > usize::from(u16::MAX) {
        return Err(c3d_error(format!("invalid frame range {first}..{last}")));
    }
    let declared = (last - first + 1).saturating_mul(markers).saturating_mul(8);
    if declared > bytes.len() {
        return Err(c3d_error(format!(
            "header declares {} frames of {markers} markers but the file holds only {} bytes",
            last - first + 1,
            bytes.len()
        )));
    }
    let section_end = 512 * (data_block.max(1) - 1);
    if section_end < 1024 || section_end > bytes.len() {
        return Err(c3d_error(format!(
            "data section (block {data_block}) is outside the file or leaves no parameter block"
        )));
    }
    let records = walk_parameters(bytes, section_end, endian)?;
    // c3dio indexes a frame's points with 16-bit byte offsets.
    let used_points = find_integer_parameter(&records, bytes, endian, "POINT", "USED").unwrap_or(0);
    if markers > 4095 || used_points > 4095 {
        return Err(c3d_error(format!(
            "{} markers: more than the 4095 a C3D frame can index",
            markers.max(usize::try_from(used_points).unwrap_or(0))
        )));
    }
    precheck_parameters(&records, bytes, endian)?;
    // Time events: c3dio indexes the header's 18 event slots by their count.
    let labelled_events = word(bytes, 298, endian) == Some(0x3039);
    let header_events = word(bytes, 300, endian).map_or(0, |w| i16::from_ne_bytes(w.to_ne_bytes()));
    let param_events = find_integer_parameter(&records, bytes, endian, "EVENT", "USED");
    for (what, n) in [
        (
            "header event count",
            labelled_events.then_some(i64::from(header_events)),
        ),
        ("EVENT:USED", param_events),
    ] {
        if let Some(n) = n {
            if !(0..=18).contains(&n) {
                return Err(c3d_error(format!("{what} {n} is out of range (0 to 18)")));
            }
        }
    }
    let used = find_integer_parameter(&records, bytes, endian, "ANALOG", "USED").unwrap_or(0);
    let used = usize::try_from(used).unwrap_or(0);
    let analog_product = used.saturating_mul(analog_per_channel);
    if analog_product != 0 && analog_product != analog_per_frame {
        return Err(c3d_error(format!(
            "inconsistent analog dimensions: {used} channels x {analog_per_channel} samples \
             per frame, but the header says {analog_per_frame} samples per frame"
        )));
    }
    Ok(())
}

/// Parses C3D bytes with c3dio, turning malformed input into errors.
fn parse(bytes: &[u8]) -> Result<C3d, DemoError> {
    precheck(bytes)?;
    // c3dio insists on whole 512-byte blocks; some writers do not pad the end.
    let mut padded = bytes.to_vec();
    padded.resize(bytes.len().div_ceil(512) * 512, 0);
    // c3dio indexes raw bytes and may still panic on corrupt files: contain that.
    let parsed = catch_unwind(AssertUnwindSafe(|| {
        C3d::from_bytes(&padded).map_err(|e| format!("{e:?}"))
    }));
    match parsed {
        Ok(Ok(c3d)) => Ok(c3d),
        Ok(Err(e)) => Err(c3d_error(e)),
        Err(_) => Err(c3d_error("corrupt file (the C3D parser gave up)")),
    }
}

/// Reads a C3D file's bytes into a demonstration using `options.markers`.
///
/// Errors carry frame indices and marker names but no path;
/// [`load`](super::load) adds the path.
pub fn read_c3d(bytes: &[u8], options: &LoadOptions) -> Result<Demonstration, DemoError> {
    let c3d = parse(bytes)?;
    let points = &c3d.points;
    let rate = f64::from(points.frame_rate);
    if !(rate.is_finite() && rate > 0.0) {
        return Err(c3d_error(format!("invalid frame rate {rate}")));
    }
    let units: String = points.units.iter().collect();
    let scale = unit_scale(&units)?;
    let labels = &points.labels;
    let map = &options.markers;
    let r = resolve(map, labels)?;

    let mut table = RawTable::new(String::new());
    let body = describe_markers(&map.body);
    let body_yaw = describe_markers(&map.body_yaw.labels());
    let head_yaw = describe_markers(&map.head_yaw.labels());
    let hand = describe_markers(&[map.hand.as_str()]);
    let visitor = describe_markers(&map.visitor);
    let stand = describe_markers(&map.stand);
    let entities = [
        (1, &body),
        (2, &body),
        (3, &body_yaw),
        (4, &head_yaw),
        (5, &hand),
        (6, &hand),
        (7, &hand),
        (8, &visitor),
        (9, &visitor),
        (10, &stand),
        (11, &stand),
    ];
    for (c, e) in entities {
        table.set_entity(c, e.as_str());
    }

    for f in 0..points.rows() {
        // Marker position in metres, or None for an invalid point.
        let marker = |col: usize| -> Option<[f64; 3]> {
            let p = points.get(f, col)?;
            if p.residual < 0.0 {
                return None;
            }
            Some(p.point.map(|v| f64::from(v) * scale))
        };
        let centroid = |cols: &[usize]| -> Option<[f64; 2]> {
            let mut sum = [0.0, 0.0];
            for &c in cols {
                let p = marker(c)?;
                sum[0] += p[0];
                sum[1] += p[1];
            }
            let n = cols.len() as f64;
            Some([sum[0] / n, sum[1] / n])
        };
        let yaw = |yaw: &YawMarkers, cols: [usize; 2]| -> Option<f64> {
            let a = marker(cols[0])?;
            let b = marker(cols[1])?;
            yaw.heading([a[0], a[1]], [b[0], b[1]])
        };
        let body = centroid(&r.body);
        let hand = marker(r.hand);
        let visitor = centroid(&r.visitor);
        let stand = centroid(&r.stand);
        let values: RawRow = [
            Some(f as f64 / rate),
            body.map(|p| p[0]),
            body.map(|p| p[1]),
            yaw(&map.body_yaw, r.body_yaw),
            yaw(&map.head_yaw, r.head_yaw),
            hand.map(|p| p[0]),
            hand.map(|p| p[1]),
            hand.map(|p| p[2]),
            visitor.map(|p| p[0]),
            visitor.map(|p| p[1]),
            stand.map(|p| p[0]),
            stand.map(|p| p[1]),
        ];
        table.push(Row::Frame(f), values);
    }
    validate(table, options.max_gap)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edit_distance_counts_insertions_deletions_substitutions() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("LFIN", "lfin"), 0);
        assert_eq!(edit_distance("LFIN", "LFIN2"), 1);
    }

    #[test]
    fn closest_picks_the_nearest_label_or_nothing() {
        let labels = vec!["LASI".to_string(), "RFIN".to_string(), "STAND".to_string()];
        assert_eq!(closest("LFIN", &labels).map(String::as_str), Some("RFIN"));
        assert_eq!(closest("XYZWVUTS", &labels), None);
    }

    #[test]
    fn headings_follow_the_frame_conventions() {
        let fb = YawMarkers::FrontBack {
            front: "F".into(),
            back: "B".into(),
        };
        let lr = YawMarkers::LeftRight {
            left: "L".into(),
            right: "R".into(),
        };
        // Facing +y: front is at +y of back; left is at -x of right.
        let a = fb.heading([0.0, 1.0], [0.0, 0.0]).unwrap_or(f64::NAN);
        assert!((a - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        let b = lr.heading([-1.0, 0.0], [1.0, 0.0]).unwrap_or(f64::NAN);
        assert!((b - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        // Facing +x: left is at +y.
        let c = lr.heading([0.0, 1.0], [0.0, -1.0]).unwrap_or(f64::NAN);
        assert!(c.abs() < 1e-12);
        assert_eq!(fb.heading([1.0, 1.0], [1.0, 1.0]), None);
    }
}
