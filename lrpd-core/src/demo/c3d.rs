//! The C3D motion-capture reader: a file's bytes to a [`Recording`] (its
//! markers in metres, rates, units, processor type and analog channels).
//!
//! C3D files are parsed with the `c3dio` crate (the patched copy in
//! `vendor/c3dio`, see its `PATCHES.md`). Before `c3dio` sees the bytes,
//! the header and the parameter section are walked here exactly as `c3dio`
//! will walk them, and everything it would overflow on or index out of
//! bounds with is refused with one plain message. What the point data does
//! not need (analog channels, force platforms, events) never blocks it: a
//! problem there is a [`Recording::warnings`] entry.
//!
//! A point whose residual word is negative (the C3D "invalid point" flag)
//! is missing. Coordinates are converted to metres from the file's
//! `POINT:UNITS` (`mm`, `cm`, `m`, also `mete`/`meter(s)`/`metre(s)`,
//! `millimeters`...; blank or absent means `mm`, as the C3D specification
//! says). Turning a recording into a demonstration is
//! [`marker_map`](super::marker_map)'s job.

use std::panic::{catch_unwind, AssertUnwindSafe};

use c3dio::C3d;
use serde::Serialize;

use super::error::{DemoError, Location};

/// Metres per unit of the C3D `POINT:UNITS` text, `None` when unknown.
/// The text is trimmed of spaces and NUL padding; C3D strings are padded,
/// and some writers cut `meters` to the 4 characters `mete`.
pub fn unit_scale(units: &str) -> Option<f64> {
    let u = units
        .trim_matches(|c: char| c.is_whitespace() || c == '\0')
        .to_ascii_lowercase();
    match u.as_str() {
        "" | "mm" | "mill" | "millimeter" | "millimeters" | "millimetre" | "millimetres" => {
            Some(1e-3)
        }
        "cm" | "cent" | "centimeter" | "centimeters" | "centimetre" | "centimetres" => Some(1e-2),
        "m" | "mete" | "metr" | "meter" | "meters" | "metre" | "metres" => Some(1.0),
        _ => None,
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

/// Walks the parameter section exactly as (patched) c3dio does: from byte
/// `start` + 4 (`start` being the header's parameter block)
/// to the start of the data section (`end`), each record's offset being
/// relative to the byte after its name, until a group id of 0 or the end.
/// Every byte c3dio would read must lie inside the section; a record that
/// reaches past it (c3dio would index out of bounds), a name length or
/// group id of -128 (it takes their absolute value) or dimensions whose
/// product overflows are errors.
fn walk_parameters(
    bytes: &[u8],
    start: usize,
    end: usize,
    endian: Endian,
) -> Result<Vec<Record>, DemoError> {
    let section = bytes.get(start..end).unwrap_or_default();
    let len = section.len();
    let mut out = Vec::new();
    let mut index = 4usize;
    let past = |at: usize, what: &str| {
        c3d_error(format!(
            "parameter record at byte {}: its {what} runs past the parameter section (which ends at byte {end})",
            start + at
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
                start + index,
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
                // c3dio refuses the type too: say which parameter.
                other => {
                    let name = full_name(&out, id, &label);
                    let at = start + index;
                    return Err(c3d_error(format!(
                        "parameter {name} (byte {at}): unknown data type {other} \
                         (expected -1, 1, 2 or 4)"
                    )));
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
                        start + index
                    ))
                })?;
            if i + product > len {
                // c3dio refuses this too: say which parameter.
                return Err(c3d_error(format!(
                    "parameter {} (byte {}): its data ({} bytes for dimensions {dims:?}) runs past \
                     the parameter section, which ends at byte {end}",
                    full_name(&out, id, &label),
                    start + index,
                    product
                )));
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
            content: start + content,
        });
        index = next;
    }
    Ok(out)
}

/// `GROUP:NAME` of a parameter of group `id`, from the groups walked so far
/// (`group 3:NAME` when its group is not known yet).
fn full_name(records: &[Record], id: i8, label: &str) -> String {
    match records
        .iter()
        .find(|r| r.id < 0 && r.id.checked_neg() == Some(id))
    {
        Some(group) => format!("{}:{label}", group.label),
        None => format!("{label} (group {id})"),
    }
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
fn precheck(bytes: &[u8]) -> Result<Processor, DemoError> {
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
    let (processor, endian) = match bytes.get(parameter_start + 3) {
        Some(0x54) => (Processor::Intel, Endian::Little),
        Some(0x55) => (Processor::Dec, Endian::Little),
        Some(0x56) => (Processor::SgiMips, Endian::Big),
        other => {
            return Err(c3d_error(format!(
                "unknown processor type {:?} (expected 0x54, 0x55 or 0x56)",
                other.copied().unwrap_or(0)
            )))
        }
    };
    let header = |w: usize| word(bytes, 2 * w, endian).map_or(0, usize::from);
    let markers = header(1);
    let (first, last) = (header(3), header(4));
    let data_block = header(8);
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
    let records = walk_parameters(bytes, parameter_start, section_end, endian)?;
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
    Ok(processor)
}

/// The processor type a C3D file was written on (byte 4 of its parameter
/// section), which fixes its byte order and float format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Processor {
    /// Intel (little-endian, IEEE floats): 0x54.
    Intel,
    /// DEC VAX/PDP-11 (little-endian, DEC floats): 0x55.
    Dec,
    /// SGI/MIPS (big-endian, IEEE floats): 0x56.
    SgiMips,
}

impl Processor {
    /// The name printed by `codegen markers`: `Intel`, `DEC`, `SGI/MIPS`.
    pub fn name(self) -> &'static str {
        match self {
            Processor::Intel => "Intel",
            Processor::Dec => "DEC",
            Processor::SgiMips => "SGI/MIPS",
        }
    }
}

/// What a C3D file holds: its markers (coordinates in metres), point rate,
/// units, processor type, analog channels, and the problems that did not
/// stop the points from being read.
#[derive(Debug, Clone)]
pub struct Recording {
    /// Marker labels, in file order, trimmed (`Subject:LASI` when the
    /// system prefixes subjects).
    pub labels: Vec<String>,
    /// Points per second (`POINT:RATE`, or the header's rate).
    pub rate: f64,
    /// `POINT:UNITS` as written, trimmed (`mm` when the file has none).
    pub units: String,
    /// Metres per unit of the file.
    pub scale: f64,
    /// The processor type the file was written on.
    pub processor: Processor,
    /// Analog channel labels, trimmed (empty when the file has none or
    /// they could not be read).
    pub analog_labels: Vec<String>,
    /// Analog samples per second (0 when there are none).
    pub analog_rate: f64,
    /// Problems that did not stop the points from being read (analog data,
    /// force platforms, events), one line each.
    pub warnings: Vec<String>,
    frames: usize,
    /// `frames x labels.len()` positions in metres; `None` = missing.
    points: Vec<Option<[f64; 3]>>,
}

impl Recording {
    /// The number of frames.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// The position (metres) of marker `marker` (an index into `labels`) at
    /// frame `frame`, or `None` when it is missing there.
    pub fn point(&self, frame: usize, marker: usize) -> Option<[f64; 3]> {
        if marker >= self.labels.len() {
            return None;
        }
        *self.points.get(frame * self.labels.len() + marker)?
    }

    /// The share (0 to 1) of frames in which marker `marker` is missing
    /// (0 for a recording without frames).
    pub fn missing_share(&self, marker: usize) -> f64 {
        if self.frames == 0 {
            return 0.0;
        }
        let missing = (0..self.frames)
            .filter(|&f| self.point(f, marker).is_none())
            .count();
        missing as f64 / self.frames as f64
    }

    /// The subject of a label: the text before its last `:`
    /// (`Subject:LASI` → `Subject`), or `None`.
    pub fn subject_of(label: &str) -> Option<&str> {
        label.rsplit_once(':').map(|(s, _)| s)
    }
}

/// A C3D string without its padding (spaces and NUL characters).
fn clean(text: &str) -> String {
    text.trim_matches(|c: char| c.is_whitespace() || c == '\0')
        .to_string()
}

/// Parses C3D bytes with c3dio, turning malformed input into errors.
fn parse(bytes: &[u8]) -> Result<(C3d, Processor), DemoError> {
    let processor = precheck(bytes)?;
    // c3dio insists on whole 512-byte blocks; some writers do not pad the end.
    let mut padded = bytes.to_vec();
    padded.resize(bytes.len().div_ceil(512) * 512, 0);
    // c3dio indexes raw bytes and may still panic on corrupt files: contain that.
    let parsed = catch_unwind(AssertUnwindSafe(|| {
        C3d::from_bytes(&padded).map_err(|e| e.to_string())
    }));
    match parsed {
        Ok(Ok(c3d)) => Ok((c3d, processor)),
        Ok(Err(e)) => Err(c3d_error(e)),
        Err(_) => Err(c3d_error("corrupt file (the C3D parser gave up)")),
    }
}

/// Reads a C3D file's bytes into a [`Recording`].
///
/// Errors (a file that really cannot be read) are one plain message naming
/// the section or parameter and the reason, without the path;
/// [`load`](super::load) adds it.
pub fn read_recording(bytes: &[u8]) -> Result<Recording, DemoError> {
    let (c3d, processor) = parse(bytes)?;
    let points = &c3d.points;
    let rate = f64::from(points.frame_rate);
    if !(rate.is_finite() && rate > 0.0) {
        return Err(c3d_error(format!(
            "POINT:RATE {rate} is not a positive frame rate"
        )));
    }
    let units = clean(&points.units.iter().collect::<String>());
    let scale = unit_scale(&units).ok_or_else(|| {
        c3d_error(format!(
            "POINT:UNITS '{units}' is not a length unit (expected mm, cm or m)"
        ))
    })?;
    let columns = points.cols();
    let mut labels: Vec<String> = points.labels.iter().map(|l| clean(l)).collect();
    // Unlabelled columns are named by their 1-based number, as ezc3d does.
    labels.truncate(columns);
    while labels.len() < columns {
        labels.push(format!("point{}", labels.len() + 1));
    }
    let frames = points.rows();
    let mut values = Vec::with_capacity(frames * columns);
    let mut non_finite = 0usize;
    for f in 0..frames {
        for m in 0..columns {
            let value = points.get(f, m).and_then(|p| {
                if p.residual < 0.0 {
                    return None;
                }
                let v = p.point.map(|v| f64::from(v) * scale);
                if v.iter().all(|x| x.is_finite()) {
                    Some(v)
                } else {
                    non_finite += 1;
                    None
                }
            });
            values.push(value);
        }
    }
    let mut warnings: Vec<String> = c3d.warnings().to_vec();
    if non_finite > 0 {
        warnings.push(format!(
            "{non_finite} point(s) with non-finite coordinates are taken as missing"
        ));
    }
    let analog_labels: Vec<String> = c3d.analog.labels.iter().map(|l| clean(l)).collect();
    let analog_rate = f64::from(c3d.analog.rate);
    Ok(Recording {
        labels,
        rate,
        units,
        scale,
        processor,
        analog_labels,
        analog_rate: if analog_rate.is_finite() {
            analog_rate
        } else {
            0.0
        },
        warnings,
        frames,
        points: values,
    })
}
