//! The streaming readers (`demo::read_fast`, `demo::load_streaming`) give
//! exactly the full readers' results: the same demonstration, bit for bit,
//! whenever they decide, and otherwise nothing (the full reader decides,
//! with its own located error). Checked on generated files in the common
//! layout (which the fast path must take), on unusual but valid layouts,
//! and on corrupted files.

use std::io::Cursor;

use lrpd_core::demo::{
    load, load_streaming, read_csv, read_fast, read_json, Demonstration, Format, LoadOptions,
    COLUMNS,
};

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        self.0 >> 11
    }
    fn unit(&mut self) -> f64 {
        self.next() as f64 / 9_007_199_254_740_992.0
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n.max(1)
    }
}

type Row = [Option<f64>; 12];

/// Rows with time increasing, wrapped and unwrapped angles, short dropout
/// runs (sometimes at the ends), and numbers of every magnitude.
fn rows(rng: &mut Rng, n: usize) -> Vec<Row> {
    let mut t = rng.unit() * 10.0 - 5.0;
    (0..n)
        .map(|i| {
            t += 0.001 + rng.unit() * 0.02;
            let mut r: Row = [None; 12];
            r[0] = Some(t);
            for (c, cell) in r.iter_mut().enumerate().skip(1) {
                let v = match rng.below(10) {
                    0 => (rng.unit() - 0.5) * 1e6,
                    1 => (rng.unit() - 0.5) * 1e-6,
                    2 => f64::from(u32::try_from(rng.below(7)).unwrap_or(0)) - 3.0,
                    3 if c == 3 || c == 4 => (rng.unit() - 0.5) * 40.0,
                    _ => (rng.unit() - 0.5) * 20.0,
                };
                let missing = rng.below(25) == 0 && i % 7 != 3;
                *cell = (!missing).then_some(v);
            }
            r
        })
        .collect()
}

fn csv(rows: &[Row], order: &[usize], extra: bool, comment_every: usize) -> Vec<u8> {
    let mut out = String::from("# lrpd-demonstration v1\n# source: \"gen \\\"quoted\\\"\"\n");
    let mut names: Vec<&str> = order.iter().map(|&c| COLUMNS[c]).collect();
    if extra {
        names.push("note");
    }
    out.push_str(&names.join(","));
    out.push('\n');
    for (i, r) in rows.iter().enumerate() {
        if comment_every > 0 && i % comment_every == 1 {
            out.push_str("# a comment, with \"quotes\"\n");
        }
        let mut cells: Vec<String> = order
            .iter()
            .map(|&c| r[c].map(|v| format!("{v}")).unwrap_or_default())
            .collect();
        if extra {
            cells.push("x".to_string());
        }
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out.into_bytes()
}

fn json(rows: &[Row], source: bool) -> Vec<u8> {
    let v = |c: Option<f64>| c.map(|v| format!("{v:?}")).unwrap_or_else(|| "null".into());
    let pair = |a: Option<f64>, b: Option<f64>| {
        if a.is_none() && b.is_none() {
            "null".to_string()
        } else {
            format!("[{},{}]", v(a), v(b))
        }
    };
    let mut out = String::from("{\"schema\":\"lrpd-demonstration\",\"version\":1,");
    if source {
        out.push_str("\"source\":\"gen \\u00e9\\n\",");
    }
    out.push_str("\"frames\":[\n");
    for (i, r) in rows.iter().enumerate() {
        out.push_str(&format!(
            "{{\"t\":{},\"body\":{},\"body_yaw\":{},\"head_yaw\":{},\"hand\":[{},{},{}],\"visitor\":{},\"stand\":[{}, {}]}}{}\n",
            v(r[0]),
            pair(r[1], r[2]),
            v(r[3]),
            v(r[4]),
            v(r[5]),
            v(r[6]),
            v(r[7]),
            pair(r[8], r[9]),
            v(r[10]),
            v(r[11]),
            if i + 1 < rows.len() { "," } else { "" }
        ));
    }
    out.push_str("]}\n");
    out.into_bytes()
}

fn bits(d: &Demonstration) -> Vec<u64> {
    d.frames
        .iter()
        .flat_map(|f| {
            [
                f.t,
                f.body.x,
                f.body.y,
                f.body_yaw,
                f.head_yaw,
                f.hand.x,
                f.hand.y,
                f.hand.z,
                f.visitor.x,
                f.visitor.y,
                f.stand.x,
                f.stand.y,
            ]
        })
        .map(f64::to_bits)
        .collect()
}

/// The full reader's result.
fn full(format: Format, bytes: &[u8]) -> Result<Demonstration, String> {
    let options = LoadOptions::default();
    match format {
        Format::Csv => read_csv(bytes, &options),
        _ => read_json(bytes, &options),
    }
    .map_err(|e| e.to_string())
}

/// Checks the contract on `bytes`; returns whether the fast path decided.
fn check(format: Format, bytes: &[u8], what: &str) -> bool {
    let fast = read_fast(
        Cursor::new(bytes),
        format,
        Some(bytes.len() as u64),
        &LoadOptions::default(),
    )
    .expect("in-memory reads do not fail");
    let Some(fast) = fast else {
        return false;
    };
    match full(format, bytes) {
        Ok(full) => {
            assert_eq!(fast.source, full.source, "{what}: source");
            assert_eq!(fast.version, full.version, "{what}: version");
            assert!(bits(&fast) == bits(&full), "{what}: frames differ");
        }
        Err(e) => panic!("{what}: the fast path accepted what the full reader refuses: {e}"),
    }
    true
}

#[test]
fn the_common_layouts_are_streamed_and_give_the_full_readers_frames() {
    let mut rng = Rng(7);
    let natural: Vec<usize> = (0..12).collect();
    for case in 0..40 {
        let n = [2, 3, 50, 300, 5000, 20_000][case % 6];
        let rows = rows(&mut rng, n);
        let mut order = natural.clone();
        if case % 3 == 1 {
            order.reverse();
        }
        let extra = case % 4 == 2;
        let comments = if case % 6 == 5 { 17 } else { 0 };
        let text = csv(&rows, &order, extra, comments);
        // Dropout runs longer than the default gap limit are impossible
        // here (at most 1 in 25 cells, never on every 7th row); a missing
        // first value is filled from the next.
        let decided = check(Format::Csv, &text, &format!("csv case {case}"));
        if full(Format::Csv, &text).is_ok() {
            assert!(
                decided,
                "csv case {case}: the common layout was not streamed"
            );
        }
        let text = json(&rows, case % 2 == 0);
        let decided = check(Format::Json, &text, &format!("json case {case}"));
        if full(Format::Json, &text).is_ok() {
            assert!(
                decided,
                "json case {case}: the common layout was not streamed"
            );
        }
    }
}

#[test]
fn corrupted_and_unusual_files_are_never_accepted_differently() {
    let mut rng = Rng(11);
    let natural: Vec<usize> = (0..12).collect();
    let base_rows = rows(&mut rng, 120);
    let bases = [
        (Format::Csv, csv(&base_rows, &natural, false, 0)),
        (Format::Json, json(&base_rows, true)),
    ];
    let junk: &[&[u8]] = &[
        b"\r\n",
        b"\r",
        b" ",
        b"\"",
        b",",
        b"\n",
        b"\n\n",
        b"#",
        b"-",
        b"e",
        b".",
        b"0",
        b"9",
        b"nan",
        b"inf",
        b"1e400",
        b"null",
        b"[",
        b"]",
        b"{",
        b"}",
        b":",
        b"\xEF\xBB\xBF",
        b"\xff",
        b"\xc3\xa9",
        b"\t",
        b"+",
        b"\\",
        b"\"t\":1,",
    ];
    for (format, base) in &bases {
        for case in 0..3000 {
            let mut bytes = base.clone();
            for _ in 0..1 + rng.below(3) {
                let at = rng.below(bytes.len() as u64 + 1) as usize;
                match rng.below(4) {
                    0 => {
                        let j = junk[rng.below(junk.len() as u64) as usize];
                        bytes.splice(at..at, j.iter().copied());
                    }
                    1 if at < bytes.len() => {
                        bytes.remove(at);
                    }
                    2 if at < bytes.len() => {
                        bytes[at] = junk[rng.below(junk.len() as u64) as usize][0];
                    }
                    _ => bytes.truncate(at),
                }
            }
            check(*format, &bytes, &format!("{format:?} mutation {case}"));
        }
    }
}

#[test]
fn load_streaming_is_load() {
    let dir = std::env::temp_dir().join(format!("lrpd-demo-stream-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let mut rng = Rng(5);
    let natural: Vec<usize> = (0..12).collect();
    let rows = rows(&mut rng, 400);
    let good_csv = csv(&rows, &natural, false, 0);
    let mut bad_csv = good_csv.clone();
    let at = bad_csv.len() / 2;
    bad_csv.splice(at..at, b"x".iter().copied());
    let crlf = String::from_utf8(good_csv.clone())
        .expect("utf-8")
        .replace('\n', "\r\n")
        .into_bytes();
    let mut long_gap = String::from("t,body_x,body_y,body_yaw,head_yaw,hand_x,hand_y,hand_z,visitor_x,visitor_y,stand_x,stand_y\n");
    for i in 0..40 {
        let hand = if (5..30).contains(&i) {
            String::new()
        } else {
            "1".into()
        };
        long_gap.push_str(&format!("{i},1,2,0,0,{hand},1,1,3,4,5,6\n"));
    }
    let files: Vec<(&str, Vec<u8>)> = vec![
        ("good.csv", good_csv),
        ("bad.csv", bad_csv),
        ("crlf.csv", crlf),
        ("gap.csv", long_gap.into_bytes()),
        ("good.json", json(&rows, false)),
        (
            "bad.json",
            b"{\"schema\":\"lrpd-demonstration\",\"version\":2,\"frames\":[]}".to_vec(),
        ),
        ("empty.csv", Vec::new()),
    ];
    for (name, bytes) in files {
        let path = dir.join(name);
        std::fs::write(&path, &bytes).expect("write");
        let a = load(&path, &LoadOptions::default()).map_err(|e| e.to_string());
        let b = load_streaming(&path, &LoadOptions::default()).map_err(|e| e.to_string());
        match (&a, &b) {
            (Ok(a), Ok(b)) => {
                assert_eq!(a.source, b.source, "{name}");
                assert!(bits(a) == bits(b), "{name}");
            }
            (Err(a), Err(b)) => assert_eq!(a, b, "{name}"),
            _ => panic!("{name}: load gives {a:?}, load_streaming {b:?}"),
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Dense dropout runs of up to `longest` frames in every column (and no
/// other missing cell), so that
/// many runs cross the seams between the chunks the fast path parses on
/// its own (about a megabyte each) and are joined there.
fn runs_across_seams(rng: &mut Rng, n: usize, longest: u64) -> Vec<Row> {
    let mut rows = rows(rng, n);
    for r in &mut rows {
        for cell in r.iter_mut() {
            cell.get_or_insert(1.5);
        }
    }
    for c in 1..12 {
        let mut i = 0;
        while i < n {
            if rng.below(12) == 0 {
                let len = 1 + rng.below(longest) as usize;
                for r in rows.iter_mut().skip(i).take(len) {
                    r[c] = None;
                }
                i += len + 1;
            } else {
                i += 1;
            }
        }
    }
    rows
}

#[test]
fn dropout_runs_across_chunk_seams_are_filled_as_by_the_full_reader() {
    let mut rng = Rng(11);
    let natural: Vec<usize> = (0..12).collect();
    for case in 0..6 {
        // 10 frames is the default gap limit: the last cases also have
        // runs too long (the full reader's error is the answer).
        let longest = if case < 4 { 10 } else { 11 };
        let rows = runs_across_seams(&mut rng, 30_000, longest);
        let text = csv(&rows, &natural, false, 0);
        assert!(text.len() > 3 << 20, "several chunks");
        let decided = check(Format::Csv, &text, &format!("seams case {case}"));
        match full(Format::Csv, &text) {
            Ok(_) => assert!(decided && case < 4, "seams case {case}: not streamed"),
            Err(e) => assert!(!decided && case >= 4, "seams case {case}: {e}"),
        }
    }
}

#[test]
fn time_going_back_at_any_row_is_left_to_the_full_reader() {
    let mut rng = Rng(13);
    let natural: Vec<usize> = (0..12).collect();
    let rows = rows(&mut rng, 30_000);
    for at in [1, 5_000, 9_999, 17_123, 29_999] {
        let mut bad = rows.clone();
        bad[at][0] = bad[at - 1][0];
        let text = csv(&bad, &natural, false, 0);
        assert!(
            !check(Format::Csv, &text, &format!("time repeated at {at}")),
            "time repeated at row {at} was streamed"
        );
        assert!(full(Format::Csv, &text).is_err());
    }
}
