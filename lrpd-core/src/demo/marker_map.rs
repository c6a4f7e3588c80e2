//! The [`MarkerMap`]: which markers of a motion-capture [`Recording`] give
//! each quantity of the demonstration schema, its JSON form, and turning a
//! recording into a [`Demonstration`] with it.
//!
//! * body position: centroid (x, y) of the `body` markers;
//! * body yaw / head yaw: heading of a marker pair, either back → front or
//!   the right → left direction turned by -90° (forward when y is left);
//! * hand: the `hand` marker (x, y, z);
//! * visitor: centroid (x, y) of its markers;
//! * stand: centroid (x, y) of its markers, or a fixed point.
//!
//! A wanted name matches a label exactly, or the label with its subject
//! prefix stripped (`LASI` matches `Subject:LASI`); two or more matches are
//! an error listing them. An entity is missing in a frame whenever one of
//! its markers is (a heading whose two markers coincide on the floor too);
//! dropouts are then filled by the shared [`validate`](super::gaps::validate),
//! rows being 0-based frame indices. Time is `frame / rate`, from 0. The
//! laboratory frame of the file is the world frame (z up).

use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::c3d::{read_recording, Recording};
use super::error::{DemoError, Location, Row};
use super::frame::Demonstration;
use super::gaps::{validate, RawRow, RawTable};
use super::load::LoadOptions;

/// A pair of markers giving a heading on the floor.
///
/// JSON: `{"left": A, "right": B}` or `{"back": A, "front": B}` (the older
/// `{"left_right": {...}}` / `{"front_back": {...}}` forms are read too).
#[derive(Debug, Clone, PartialEq, Eq)]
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
    /// The two labels, in the order of the variant's fields.
    pub fn labels(&self) -> [&str; 2] {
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

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct YawJson {
    left: Option<String>,
    right: Option<String>,
    front: Option<String>,
    back: Option<String>,
    left_right: Option<LeftRightJson>,
    front_back: Option<FrontBackJson>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LeftRightJson {
    left: String,
    right: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FrontBackJson {
    front: String,
    back: String,
}

impl<'de> Deserialize<'de> for YawMarkers {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let j = YawJson::deserialize(d)?;
        let form = "a heading is {\"left\": A, \"right\": B} or {\"back\": A, \"front\": B}";
        match j {
            YawJson {
                left: Some(left),
                right: Some(right),
                front: None,
                back: None,
                left_right: None,
                front_back: None,
            } => Ok(YawMarkers::LeftRight { left, right }),
            YawJson {
                left: None,
                right: None,
                front: Some(front),
                back: Some(back),
                left_right: None,
                front_back: None,
            } => Ok(YawMarkers::FrontBack { front, back }),
            YawJson {
                left: None,
                right: None,
                front: None,
                back: None,
                left_right: Some(p),
                front_back: None,
            } => Ok(YawMarkers::LeftRight {
                left: p.left,
                right: p.right,
            }),
            YawJson {
                left: None,
                right: None,
                front: None,
                back: None,
                left_right: None,
                front_back: Some(p),
            } => Ok(YawMarkers::FrontBack {
                front: p.front,
                back: p.back,
            }),
            _ => Err(D::Error::custom(form)),
        }
    }
}

impl Serialize for YawMarkers {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(2))?;
        match self {
            YawMarkers::FrontBack { front, back } => {
                m.serialize_entry("back", back)?;
                m.serialize_entry("front", front)?;
            }
            YawMarkers::LeftRight { left, right } => {
                m.serialize_entry("left", left)?;
                m.serialize_entry("right", right)?;
            }
        }
        m.end()
    }
}

/// Where the stand is: the centroid of markers, or a fixed point.
///
/// JSON: a list of marker names, or `{"fixed": [x, y]}` in the file's units.
#[derive(Debug, Clone, PartialEq)]
pub enum StandMarkers {
    /// The centroid (x, y) of these markers.
    Markers(Vec<String>),
    /// A fixed floor point, in the recording's units (`POINT:UNITS`).
    Fixed([f64; 2]),
}

#[derive(Deserialize)]
#[serde(untagged)]
enum StandJson {
    One(String),
    Many(Vec<String>),
    Fixed(FixedJson),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FixedJson {
    fixed: [f64; 2],
}

impl<'de> Deserialize<'de> for StandMarkers {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        match StandJson::deserialize(d) {
            Ok(StandJson::One(s)) => Ok(StandMarkers::Markers(vec![s])),
            Ok(StandJson::Many(v)) => Ok(StandMarkers::Markers(v)),
            Ok(StandJson::Fixed(f)) => Ok(StandMarkers::Fixed(f.fixed)),
            Err(_) => Err(D::Error::custom(
                "the stand is a list of marker names or {\"fixed\": [x, y]} (in the file's units)",
            )),
        }
    }
}

impl Serialize for StandMarkers {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            StandMarkers::Markers(v) => v.serialize(s),
            StandMarkers::Fixed(p) => {
                use serde::ser::SerializeMap;
                let mut m = s.serialize_map(Some(1))?;
                m.serialize_entry("fixed", p)?;
                m.end()
            }
        }
    }
}

/// A list of names, given in JSON as a list or as one string.
fn one_or_many<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<String>, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum OneOrMany {
        One(String),
        Many(Vec<String>),
    }
    match OneOrMany::deserialize(d) {
        Ok(OneOrMany::One(s)) => Ok(vec![s]),
        Ok(OneOrMany::Many(v)) => Ok(v),
        Err(_) => Err(D::Error::custom("expected a marker name or a list of them")),
    }
}

/// Which markers of a recording give each quantity of the demonstration.
///
/// Deserializable from JSON (see `docs/marker-maps.md`); missing keys take
/// their default (Vicon Plug-in Gait names plus `VISITOR` and `STAND`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MarkerMap {
    /// Markers whose centroid is the body position (at least one).
    #[serde(deserialize_with = "one_or_many")]
    pub body: Vec<String>,
    /// Marker pair giving the body yaw.
    pub body_yaw: YawMarkers,
    /// Marker pair giving the head yaw.
    pub head_yaw: YawMarkers,
    /// The hand marker.
    pub hand: String,
    /// Markers whose centroid is the visitor position (at least one).
    #[serde(deserialize_with = "one_or_many")]
    pub visitor: Vec<String>,
    /// The stand: markers whose centroid it is, or a fixed point.
    pub stand: StandMarkers,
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
            stand: StandMarkers::Markers(vec![s("STAND")]),
        }
    }
}

fn invalid_map(message: impl Into<String>) -> DemoError {
    DemoError::InvalidMarkerMap {
        loc: Box::new(Location::none()),
        message: message.into(),
    }
}

impl MarkerMap {
    /// Reads a marker map from JSON text. Errors carry the line and column
    /// (the caller adds the path with [`DemoError::with_path`]).
    pub fn from_json(text: &str) -> Result<MarkerMap, DemoError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let map: MarkerMap =
            serde_json::from_str(text).map_err(|e| DemoError::InvalidMarkerMap {
                loc: Box::new(Location::at(Row::Text {
                    line: e.line(),
                    column: e.column(),
                })),
                message: strip_position(&e.to_string()),
            })?;
        map.check()?;
        Ok(map)
    }

    /// Checks what JSON cannot: non-empty lists and names, a finite fixed
    /// stand.
    pub fn check(&self) -> Result<(), DemoError> {
        let lists: [(&str, &[String]); 2] = [("body", &self.body), ("visitor", &self.visitor)];
        for (role, list) in lists {
            if list.is_empty() {
                return Err(invalid_map(format!("'{role}' lists no marker")));
            }
        }
        let mut names: Vec<(&str, &str)> = Vec::new();
        names.extend(self.body.iter().map(|n| ("body", n.as_str())));
        names.extend(self.body_yaw.labels().map(|n| ("body_yaw", n)));
        names.extend(self.head_yaw.labels().map(|n| ("head_yaw", n)));
        names.push(("hand", &self.hand));
        names.extend(self.visitor.iter().map(|n| ("visitor", n.as_str())));
        match &self.stand {
            StandMarkers::Markers(list) => {
                if list.is_empty() {
                    return Err(invalid_map(
                        "'stand' lists no marker (give markers or {\"fixed\": [x, y]})",
                    ));
                }
                names.extend(list.iter().map(|n| ("stand", n.as_str())));
            }
            StandMarkers::Fixed(p) => {
                if !p.iter().all(|v| v.is_finite()) {
                    return Err(invalid_map("'stand' fixed point is not finite"));
                }
            }
        }
        if let Some((role, _)) = names.iter().find(|(_, n)| n.trim().is_empty()) {
            return Err(invalid_map(format!("'{role}' has an empty marker name")));
        }
        Ok(())
    }
}

/// serde_json appends ` at line L column C`; the location says it already.
fn strip_position(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(i) => message[..i].to_string(),
        None => message.to_string(),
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

/// The label without its subject prefix (`Subject:LASI` → `LASI`).
fn unprefixed(label: &str) -> &str {
    label.rsplit_once(':').map_or(label, |(_, n)| n)
}

/// The available label closest to `wanted` by edit distance (comparing
/// with and without subject prefixes), if close enough (at most half of
/// the longer length, and at least one character in common).
fn closest<'a>(wanted: &str, available: &'a [String]) -> Option<&'a String> {
    let mut best: Option<(usize, &String)> = None;
    for label in available {
        let d = edit_distance(wanted, label).min(edit_distance(wanted, unprefixed(label)));
        if best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, label));
        }
    }
    best.and_then(|(d, label)| {
        let limit = wanted
            .chars()
            .count()
            .max(unprefixed(label).chars().count())
            / 2;
        (d <= limit.max(1)).then_some(label)
    })
}

/// The index of the label `wanted` names (see the module documentation).
pub fn find_marker(labels: &[String], wanted: &str, role: &str) -> Result<usize, DemoError> {
    let wanted = wanted.trim();
    let exact: Vec<usize> = (0..labels.len())
        .filter(|&i| labels[i].trim() == wanted)
        .collect();
    let matches = if exact.is_empty() && !wanted.contains(':') {
        (0..labels.len())
            .filter(|&i| unprefixed(labels[i].trim()) == wanted)
            .collect()
    } else {
        exact
    };
    match matches.as_slice() {
        [one] => Ok(*one),
        [] => Err(DemoError::MarkerNotFound {
            loc: Box::new(Location::none()),
            marker: wanted.to_string(),
            role: role.to_string(),
            available: labels.iter().map(|l| l.trim().to_string()).collect(),
            suggestion: closest(wanted, labels).map(|l| l.trim().to_string()),
        }),
        many => {
            let names: Vec<String> = many
                .iter()
                .map(|&i| format!("'{}' (point {})", labels[i].trim(), i + 1))
                .collect();
            Err(invalid_map(format!(
                "marker '{wanted}' ({role}) is ambiguous: it matches {}; write the full name",
                names.join(", ")
            )))
        }
    }
}

fn find_all(labels: &[String], wanted: &[String], role: &str) -> Result<Vec<usize>, DemoError> {
    if wanted.is_empty() {
        return Err(invalid_map(format!("no {role} marker listed")));
    }
    wanted
        .iter()
        .map(|w| find_marker(labels, w, role))
        .collect()
}

/// Resolved column indices of the markers of each entity.
struct Resolved {
    body: Vec<usize>,
    body_yaw: [usize; 2],
    head_yaw: [usize; 2],
    hand: usize,
    visitor: Vec<usize>,
    stand: Result<Vec<usize>, [f64; 2]>,
}

fn resolve(map: &MarkerMap, labels: &[String]) -> Result<Resolved, DemoError> {
    map.check()?;
    let pair = |yaw: &YawMarkers, role: &str| -> Result<[usize; 2], DemoError> {
        let [a, b] = yaw.labels();
        Ok([find_marker(labels, a, role)?, find_marker(labels, b, role)?])
    };
    Ok(Resolved {
        body: find_all(labels, &map.body, "body")?,
        body_yaw: pair(&map.body_yaw, "body yaw")?,
        head_yaw: pair(&map.head_yaw, "head yaw")?,
        hand: find_marker(labels, &map.hand, "hand")?,
        visitor: find_all(labels, &map.visitor, "visitor")?,
        stand: match &map.stand {
            StandMarkers::Markers(list) => Ok(find_all(labels, list, "stand")?),
            StandMarkers::Fixed(p) => Err(*p),
        },
    })
}

/// Describes the markers of an entity for error messages: `marker 'A'` or
/// `markers 'A', 'B'`.
fn describe_markers(labels: &[String], cols: &[usize]) -> String {
    let quoted: Vec<String> = cols
        .iter()
        .map(|&c| format!("'{}'", labels[c].trim()))
        .collect();
    if quoted.len() == 1 {
        format!("marker {}", quoted.join(", "))
    } else {
        format!("markers {}", quoted.join(", "))
    }
}

impl Recording {
    /// The demonstration the learner sees: the map's quantities per frame
    /// (metres, world-frame yaws), dropouts filled up to `max_gap` frames.
    /// Errors name the markers and the frames.
    pub fn demonstration(
        &self,
        map: &MarkerMap,
        max_gap: usize,
    ) -> Result<Demonstration, DemoError> {
        self.table(map).and_then(|t| validate(t, max_gap))
    }

    /// The map's quantities per frame before dropouts are filled (a missing
    /// value is `None`), as the gap check takes them, rows being frames.
    pub fn table(&self, map: &MarkerMap) -> Result<RawTable, DemoError> {
        let (entities, rows) = self.mapped(map)?;
        let mut table = RawTable::new(String::new());
        for (c, e) in entities.iter().enumerate() {
            table.set_entity(c + 1, e.as_str());
        }
        for (f, values) in rows.into_iter().enumerate() {
            table.push(Row::Frame(f), values);
        }
        Ok(table)
    }

    /// The map's quantities per frame in [`COLUMNS`](super::COLUMNS) order,
    /// metres and radians, `None` where a marker is missing (no filling).
    pub fn rows(&self, map: &MarkerMap) -> Result<Vec<RawRow>, DemoError> {
        Ok(self.mapped(map)?.1)
    }

    /// What feeds each column after `t` (`markers 'A', 'B'`), and the rows.
    fn mapped(&self, map: &MarkerMap) -> Result<([String; 11], Vec<RawRow>), DemoError> {
        let labels = &self.labels;
        let r = resolve(map, labels)?;
        let body = describe_markers(labels, &r.body);
        let body_yaw = describe_markers(labels, &r.body_yaw);
        let head_yaw = describe_markers(labels, &r.head_yaw);
        let hand = describe_markers(labels, &[r.hand]);
        let visitor = describe_markers(labels, &r.visitor);
        let stand = match &r.stand {
            Ok(cols) => describe_markers(labels, cols),
            Err(_) => "fixed point".to_string(),
        };
        let entities = [
            body.clone(),
            body,
            body_yaw,
            head_yaw,
            hand.clone(),
            hand.clone(),
            hand,
            visitor.clone(),
            visitor,
            stand.clone(),
            stand,
        ];
        let mut rows = Vec::with_capacity(self.frames());
        let fixed_stand = r.stand.as_ref().err().map(|p| p.map(|v| v * self.scale));
        for f in 0..self.frames() {
            let marker = |col: usize| self.point(f, col);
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
            let stand = match (&r.stand, fixed_stand) {
                (Ok(cols), _) => centroid(cols),
                (Err(_), p) => p,
            };
            let values: RawRow = [
                Some(f as f64 / self.rate),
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
            rows.push(values);
        }
        Ok((entities, rows))
    }
}

/// Reads a C3D file's bytes into a demonstration using `options.markers`
/// (warnings of the reader are dropped; [`read_recording`] keeps them).
///
/// Errors carry frame indices and marker names but no path;
/// [`load`](super::load) adds the path.
pub fn read_c3d(bytes: &[u8], options: &LoadOptions) -> Result<Demonstration, DemoError> {
    read_recording(bytes)?.demonstration(&options.markers, options.max_gap)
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

    fn labels(names: &[&str]) -> Vec<String> {
        names.iter().map(|n| n.to_string()).collect()
    }

    #[test]
    fn names_match_exactly_or_without_the_subject_prefix() {
        let l = labels(&["Bob:LASI", "RASI", "Ann:LFIN", "Bob:LFIN"]);
        assert_eq!(find_marker(&l, "LASI", "body").ok(), Some(0));
        assert_eq!(find_marker(&l, "RASI", "body").ok(), Some(1));
        assert_eq!(find_marker(&l, "Bob:LFIN", "hand").ok(), Some(3));
        let e = find_marker(&l, "LFIN", "hand").err().map(|e| e.to_string());
        let e = e.unwrap_or_default();
        assert!(
            e.contains("ambiguous") && e.contains("'Ann:LFIN'") && e.contains("'Bob:LFIN'"),
            "{e}"
        );
        // A prefixed name does not match another subject's marker.
        assert!(find_marker(&l, "Ann:LASI", "body").is_err());
    }

    #[test]
    fn maps_read_both_heading_forms_and_a_fixed_stand() {
        let map = MarkerMap::from_json(
            r#"{"body": "Pelvis", "body_yaw": {"back": "B", "front": "F"},
                "head_yaw": {"left": "L", "right": "R"}, "hand": "H",
                "visitor": ["V1", "V2"], "stand": {"fixed": [1000, 2000]}}"#,
        )
        .expect("valid map");
        assert_eq!(map.body, vec!["Pelvis".to_string()]);
        assert_eq!(
            map.body_yaw,
            YawMarkers::FrontBack {
                front: "F".into(),
                back: "B".into()
            }
        );
        assert_eq!(map.stand, StandMarkers::Fixed([1000.0, 2000.0]));
        // Written back and read again, the map is the same.
        let text = serde_json::to_string(&map).unwrap_or_default();
        assert_eq!(MarkerMap::from_json(&text).ok(), Some(map));
    }

    #[test]
    fn bad_maps_say_what_and_where() {
        let cases = [
            (r#"{"body": []}"#, "'body' lists no marker"),
            (r#"{"body_yaw": {"left": "A"}}"#, "a heading is"),
            (
                r#"{"body_yaw": {"left": "A", "front": "B"}}"#,
                "a heading is",
            ),
            (r#"{"stand": {"fixed": [1]}}"#, "the stand is"),
            ("{\n  \"hand\": 3}", "line 2"),
            (r#"{"hands": "X"}"#, "unknown field"),
            (r#"{"visitor": [""]}"#, "empty marker name"),
        ];
        for (text, wanted) in cases {
            let e = MarkerMap::from_json(text).err().map(|e| e.to_string());
            let e = e.unwrap_or_default();
            assert!(e.contains(wanted), "{text}: {e}");
        }
    }
}
