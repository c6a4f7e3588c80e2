//! The JSON demonstration format: reader and writer.
//!
//! Layout (see `docs/demonstration-schema.md`):
//!
//! ```json
//! {"schema":"lrpd-demonstration","version":1,"source":"sim seed 7","frames":[
//! {"t":0.0,"body":[1.0,2.0],"body_yaw":0.0,"head_yaw":0.1,"hand":[1.0,2.2,1.1],"visitor":[5.0,0.0],"stand":[0.0,3.0]},
//! {"t":0.1,"body":[1.0,null],"body_yaw":null,"head_yaw":0.1,"hand":null,"visitor":[5.0,0.0],"stand":[0.0,3.0]}
//! ]}
//! ```
//!
//! Every frame key is required. A dropout is `null`, either for one
//! coordinate (`[1.0,null]`) or for a whole entity (`"hand":null`). `t`
//! cannot be `null`. Unknown keys are ignored. Validation and gap filling
//! are the shared ones of [`validate`](super::gaps::validate), with frame
//! indices (0-based) as rows.

use std::io::{Read, Write};

use serde::{Deserialize, Deserializer, Serialize};

use super::error::{DemoError, Location, Row};
use super::frame::{Demonstration, SCHEMA_VERSION};
use super::gaps::{validate, RawRow, RawTable};
use super::load::{check_writable, LoadOptions};

/// The value of the top-level `schema` key.
pub const SCHEMA_NAME: &str = "lrpd-demonstration";

/// Deserializes a required key (no implicit `None` when the key is absent).
fn required<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<T, D::Error> {
    T::deserialize(d)
}

/// The part of the document read first, to check schema and version before
/// interpreting frames.
#[derive(Deserialize)]
struct Header {
    #[serde(deserialize_with = "required")]
    schema: String,
    #[serde(deserialize_with = "required")]
    version: serde_json::Value,
}

/// A frame as stored, with explicit dropouts.
#[derive(Deserialize)]
struct InFrame {
    #[serde(deserialize_with = "required")]
    t: Option<f64>,
    #[serde(deserialize_with = "required")]
    body: Option<[Option<f64>; 2]>,
    #[serde(deserialize_with = "required")]
    body_yaw: Option<f64>,
    #[serde(deserialize_with = "required")]
    head_yaw: Option<f64>,
    #[serde(deserialize_with = "required")]
    hand: Option<[Option<f64>; 3]>,
    #[serde(deserialize_with = "required")]
    visitor: Option<[Option<f64>; 2]>,
    #[serde(deserialize_with = "required")]
    stand: Option<[Option<f64>; 2]>,
}

impl InFrame {
    fn raw(&self) -> RawRow {
        let [body_x, body_y] = self.body.unwrap_or([None; 2]);
        let [hand_x, hand_y, hand_z] = self.hand.unwrap_or([None; 3]);
        let [visitor_x, visitor_y] = self.visitor.unwrap_or([None; 2]);
        let [stand_x, stand_y] = self.stand.unwrap_or([None; 2]);
        [
            self.t,
            body_x,
            body_y,
            self.body_yaw,
            self.head_yaw,
            hand_x,
            hand_y,
            hand_z,
            visitor_x,
            visitor_y,
            stand_x,
            stand_y,
        ]
    }
}

/// The whole document.
#[derive(Deserialize)]
struct Document {
    #[serde(default)]
    source: Option<String>,
    #[serde(deserialize_with = "required")]
    frames: Vec<InFrame>,
}

/// A frame as written (no dropouts: the written demonstration is complete).
#[derive(Serialize)]
struct OutFrame {
    t: f64,
    body: [f64; 2],
    body_yaw: f64,
    head_yaw: f64,
    hand: [f64; 3],
    visitor: [f64; 2],
    stand: [f64; 2],
}

fn json_error(e: &serde_json::Error) -> DemoError {
    let row = (e.line() > 0).then(|| Row::Text {
        line: e.line(),
        column: e.column(),
    });
    // serde_json appends " at line L column C": the location already says it.
    let full = e.to_string();
    let suffix = format!(" at line {} column {}", e.line(), e.column());
    let message = full.strip_suffix(&suffix).unwrap_or(&full).to_string();
    DemoError::Json {
        loc: Box::new(Location {
            row,
            ..Location::none()
        }),
        message,
    }
}

/// The line and column of the top-level key `"key"` (its first occurrence
/// one object level deep), or no row when it cannot be found.
fn key_location(bytes: &[u8], key: &str) -> Location {
    let needle = format!("\"{key}\"");
    let needle = needle.as_bytes();
    let (mut depth, mut in_string, mut escaped) = (0usize, false, false);
    let (mut line, mut col) = (1usize, 1usize);
    for (i, &b) in bytes.iter().enumerate() {
        if in_string {
            if escaped {
                escaped = false;
            } else if b == b'\\' {
                escaped = true;
            } else if b == b'"' {
                in_string = false;
            }
        } else {
            match b {
                b'"' => {
                    if depth == 1 && bytes[i..].starts_with(needle) {
                        return Location::at(Row::Text { line, column: col });
                    }
                    in_string = true;
                }
                b'{' | b'[' => depth += 1,
                b'}' | b']' => depth = depth.saturating_sub(1),
                _ => {}
            }
        }
        if b == b'\n' {
            line += 1;
            col = 1;
        } else if (b & 0xC0) != 0x80 {
            col += 1;
        }
    }
    Location::none()
}

/// Reads a JSON demonstration.
///
/// Errors carry frame indices (or line/column for syntax errors) but no path;
/// [`load`](super::load) adds the path.
pub fn read_json<R: Read>(
    mut reader: R,
    options: &LoadOptions,
) -> Result<Demonstration, DemoError> {
    let mut bytes = Vec::new();
    reader.read_to_end(&mut bytes).map_err(DemoError::io)?;
    // A UTF-8 byte-order mark (as CSV and scripts accept) is not JSON: drop it.
    let bytes = bytes
        .strip_prefix(b"\xEF\xBB\xBF".as_slice())
        .unwrap_or(&bytes);
    if bytes.iter().all(u8::is_ascii_whitespace) {
        return Err(DemoError::Empty {
            loc: Box::new(Location::none()),
        });
    }
    let header: Header = serde_json::from_slice(bytes).map_err(|e| json_error(&e))?;
    if header.schema != SCHEMA_NAME {
        return Err(DemoError::WrongSchema {
            loc: Box::new(key_location(bytes, "schema")),
            found: header.schema.chars().take(40).collect(),
        });
    }
    if header.version.as_u64() != Some(u64::from(SCHEMA_VERSION)) {
        return Err(DemoError::UnsupportedVersion {
            loc: Box::new(key_location(bytes, "version")),
            found: header.version.to_string().chars().take(40).collect(),
            supported: SCHEMA_VERSION,
        });
    }
    let doc: Document = serde_json::from_slice(bytes).map_err(|e| json_error(&e))?;
    let mut table = RawTable::new(doc.source.unwrap_or_default());
    for (i, frame) in doc.frames.iter().enumerate() {
        table.push(Row::Frame(i), frame.raw());
    }
    validate(table, options.max_gap)
}

/// Writes a demonstration as JSON, one frame per line. Numbers use the
/// shortest round-trip formatting, so reading the output back gives
/// bit-identical finite values.
///
/// Refuses (with the same errors as the readers) demonstrations that could
/// not be read back: non-finite values, non-increasing time, fewer than two
/// frames.
pub fn save_json<W: Write>(demo: &Demonstration, mut writer: W) -> Result<(), DemoError> {
    check_writable(demo)?;
    let to_json = |e: serde_json::Error| DemoError::Json {
        loc: Box::new(Location::none()),
        message: e.to_string(),
    };
    let mut out = String::new();
    out.push_str(&format!(
        "{{\"schema\":\"{SCHEMA_NAME}\",\"version\":{SCHEMA_VERSION},\"source\":{},\"frames\":[\n",
        serde_json::to_string(&demo.source).map_err(to_json)?
    ));
    for (i, f) in demo.frames.iter().enumerate() {
        let frame = OutFrame {
            t: f.t,
            body: [f.body.x, f.body.y],
            body_yaw: f.body_yaw,
            head_yaw: f.head_yaw,
            hand: [f.hand.x, f.hand.y, f.hand.z],
            visitor: [f.visitor.x, f.visitor.y],
            stand: [f.stand.x, f.stand.y],
        };
        out.push_str(&serde_json::to_string(&frame).map_err(to_json)?);
        out.push_str(if i + 1 < demo.frames.len() {
            ",\n"
        } else {
            "\n"
        });
    }
    out.push_str("]}\n");
    writer.write_all(out.as_bytes()).map_err(DemoError::io)?;
    writer.flush().map_err(DemoError::io)
}
