//! Fuzzing the CSV and JSON demonstration readers and the plausibility
//! checks: 10 000+ mutated CSV files and 1 000+ mutated JSON files. Each
//! case must read, or fail with an error that says where (a line, frame or
//! column; only an empty file has nothing to point at), and never panic.
//! Also the line-ending, byte-order-mark and located-header regressions.

use lrpd_core::demo::{
    check_plausible, read_csv, read_json, save_json, DemoError, LoadOptions, Row,
};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const HEADER: &str =
    "t,body_x,body_y,body_yaw,head_yaw,hand_x,hand_y,hand_z,visitor_x,visitor_y,stand_x,stand_y";

/// A plausible 80-frame CSV demonstration: the visitor walks 4 m toward
/// the stand at 0.5 m/s, the demonstrator turns toward it.
fn base_csv() -> String {
    let mut s = format!("# lrpd-demonstration v1\n# source: \"fuzz\"\n{HEADER}\n");
    for i in 0..80 {
        let t = i as f64 * 0.1;
        let vx = 8.0 - 0.5 * t;
        s.push_str(&format!(
            "{t},4.7,2.2,{:.3},{:.3},4.9,2.3,1.1,{vx},1.5,4.0,3.0\n",
            0.01 * i as f64,
            0.02 * i as f64
        ));
    }
    s
}

/// A value a corrupted cell may hold.
fn junk(rng: &mut ChaCha8Rng) -> String {
    let pool = [
        "", "NaN", "nan", "inf", "-inf", "1e308", "-1e308", "1e-320", "abc", "1e", "--1", "0x10",
        "\"1\"", "\"", "1,2", " ", "0", "-0", "1e999", "+5", "∞", "١",
    ];
    if rng.gen_bool(0.3) {
        format!("{}", rng.gen_range(-1e4..1e4))
    } else {
        pool[rng.gen_range(0..pool.len())].to_string()
    }
}

/// One mutation of a CSV text.
fn mutate_csv(rng: &mut ChaCha8Rng, text: &str) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let n = lines.len();
    if n < 4 {
        return format!("{text}1,2\n");
    }
    match rng.gen_range(0..12) {
        // A cell.
        0..=2 => {
            let l = rng.gen_range(2..n);
            let mut cells: Vec<String> = lines[l].split(',').map(str::to_string).collect();
            let c = rng.gen_range(0..cells.len());
            cells[c] = junk(rng);
            lines[l] = cells.join(",");
        }
        // Delete, duplicate or swap lines.
        3 => {
            lines.remove(rng.gen_range(0..n));
        }
        4 => {
            let l = rng.gen_range(0..n);
            let dup = lines[l].clone();
            lines.insert(l, dup);
        }
        5 => {
            let (a, b) = (rng.gen_range(0..n), rng.gen_range(0..n));
            lines.swap(a, b);
        }
        // The header.
        6 => {
            let l = 2;
            let mut cells: Vec<String> = lines[l].split(',').map(str::to_string).collect();
            let c = rng.gen_range(0..cells.len());
            match rng.gen_range(0..3) {
                0 => cells[c] = "visitor_x".to_string(),
                1 => {
                    cells.remove(c);
                }
                _ => cells.push("extra".to_string()),
            }
            lines[l] = cells.join(",");
        }
        // Extra or missing commas.
        7 => {
            let l = rng.gen_range(2..n);
            if rng.gen_bool(0.5) {
                lines[l].push(',');
            } else if let Some(p) = lines[l].rfind(',') {
                lines[l].truncate(p);
            }
        }
        // Line ends: CRLF or CR.
        8 => {
            let sep = if rng.gen_bool(0.5) { "\r\n" } else { "\r" };
            return lines.join(sep) + sep;
        }
        // Truncation at any byte.
        9 => {
            let cut = rng.gen_range(0..text.len());
            return String::from_utf8_lossy(&text.as_bytes()[..cut]).into_owned();
        }
        // Random bytes (lossily valid UTF-8 so the text-level code runs).
        10 => {
            let mut b = text.as_bytes().to_vec();
            for _ in 0..rng.gen_range(1..5) {
                let at = rng.gen_range(0..b.len());
                b[at] = rng.gen();
            }
            return String::from_utf8_lossy(&b).into_owned();
        }
        // A byte-order mark, a version line, comments.
        _ => match rng.gen_range(0..3) {
            0 => lines[0] = format!("\u{feff}{}", lines[0]),
            1 => lines[0] = "# lrpd-demonstration v7".to_string(),
            _ => lines.insert(rng.gen_range(0..n), "# a comment".to_string()),
        },
    }
    lines.join("\n") + "\n"
}

/// Whether an error says where: a row or column, or it is about the whole
/// file (empty, or a property of the whole recording).
fn located(e: &DemoError) -> bool {
    let loc = e.location();
    loc.row.is_some()
        || loc.column.is_some()
        || matches!(e, DemoError::Empty { .. } | DemoError::Implausible { .. })
}

/// Reads and checks; returns whether it was accepted.
fn exercise(result: Result<lrpd_core::demo::Demonstration, DemoError>, case: &str) -> bool {
    let result = result.and_then(|d| check_plausible(&d).map(|()| d));
    match result {
        Ok(d) => {
            assert!(d.frames.len() >= 2);
            assert!(d
                .frames
                .iter()
                .all(|f| f.t.is_finite() && f.d().is_finite()));
            true
        }
        Err(e) => {
            let m = e.to_string();
            assert!(located(&e), "unlocated error for {case:?}: {m}");
            assert!(!m.contains("panicked"), "{m}");
            assert!(
                m.len() < 2000,
                "an error echoes too much: {}",
                &m[..m.len().min(600)]
            );
            false
        }
    }
}

#[test]
fn ten_thousand_mutated_csv_files() {
    let base = base_csv();
    assert!(exercise(
        read_csv(base.as_bytes(), &LoadOptions::default()),
        "base"
    ));
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let (mut accepted, mut refused) = (0, 0);
    for _ in 0..10_500 {
        let mut text = mutate_csv(&mut rng, &base);
        if rng.gen_bool(0.2) {
            text = mutate_csv(&mut rng, &text);
        }
        if exercise(read_csv(text.as_bytes(), &LoadOptions::default()), &text) {
            accepted += 1;
        } else {
            refused += 1;
        }
    }
    eprintln!("csv fuzz: {accepted} accepted, {refused} refused");
    assert!(accepted > 1000 && refused > 1000, "{accepted} / {refused}");
}

fn base_json() -> String {
    let d = read_csv(base_csv().as_bytes(), &LoadOptions::default()).expect("base");
    let mut out = Vec::new();
    save_json(&d, &mut out).expect("json");
    String::from_utf8(out).expect("utf-8")
}

fn mutate_json(rng: &mut ChaCha8Rng, text: &str) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let n = lines.len();
    match rng.gen_range(0..7) {
        0 => {
            let l = rng.gen_range(1..n - 1);
            let values = [
                "null", "\"x\"", "1e999", "[]", "{}", "[1]", "-1e308", "true",
            ];
            let v = values[rng.gen_range(0..values.len())];
            // Replace one number in the line.
            let line = &lines[l];
            let starts: Vec<usize> = line
                .char_indices()
                .filter(|(i, c)| {
                    (c.is_ascii_digit() || *c == '-') && line[..*i].ends_with([':', '[', ','])
                })
                .map(|(i, _)| i)
                .collect();
            if let Some(&s) = starts.get(rng.gen_range(0..starts.len().max(1))) {
                let end = line[s..]
                    .find([',', ']', '}'])
                    .map_or(line.len(), |e| s + e);
                lines[l] = format!("{}{v}{}", &line[..s], &line[end..]);
            }
        }
        1 => {
            let keys = [
                "\"t\"",
                "\"body\"",
                "\"hand\"",
                "\"visitor\"",
                "\"stand\"",
                "\"head_yaw\"",
            ];
            let k = keys[rng.gen_range(0..keys.len())];
            let l = rng.gen_range(1..n - 1);
            lines[l] = lines[l].replacen(k, "\"zz\"", 1);
        }
        2 => {
            let cut = rng.gen_range(0..text.len());
            return String::from_utf8_lossy(&text.as_bytes()[..cut]).into_owned();
        }
        3 => {
            let mut b = text.as_bytes().to_vec();
            for _ in 0..rng.gen_range(1..4) {
                let at = rng.gen_range(0..b.len());
                b[at] = rng.gen();
            }
            return String::from_utf8_lossy(&b).into_owned();
        }
        4 => {
            let header = [
                "{\"schema\":\"lrpd-demonstration\",\"version\":2,",
                "{\"schema\":\"other\",\"version\":1,",
                "{\"version\":1,",
                "\u{feff}{\"schema\":\"lrpd-demonstration\",\"version\":1,",
            ][rng.gen_range(0..4)];
            lines[0] = lines[0].replacen(
                "{\"schema\":\"lrpd-demonstration\",\"version\":1,",
                header,
                1,
            );
        }
        5 => {
            let l = rng.gen_range(1..n - 1);
            lines.remove(l);
        }
        _ => {
            let (a, b) = (rng.gen_range(1..n - 1), rng.gen_range(1..n - 1));
            lines.swap(a, b);
        }
    }
    lines.join("\n") + "\n"
}

#[test]
fn a_thousand_mutated_json_files() {
    let base = base_json();
    assert!(exercise(
        read_json(base.as_bytes(), &LoadOptions::default()),
        "base"
    ));
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let (mut accepted, mut refused) = (0, 0);
    for _ in 0..1_500 {
        let text = mutate_json(&mut rng, &base);
        if exercise(read_json(text.as_bytes(), &LoadOptions::default()), &text) {
            accepted += 1;
        } else {
            refused += 1;
        }
    }
    eprintln!("json fuzz: {accepted} accepted, {refused} refused");
    assert!(accepted > 100 && refused > 300, "{accepted} / {refused}");
}

fn line_of(e: &DemoError) -> Option<usize> {
    match e.location().row {
        Some(Row::Line(l)) | Some(Row::Text { line: l, .. }) => Some(l),
        _ => None,
    }
}

#[test]
fn crlf_and_cr_files_number_lines_as_an_editor_does() {
    let base = base_csv();
    let mut lines: Vec<String> = base.lines().map(str::to_string).collect();
    // Line 44 (1-based) holds a bad value.
    let mut cells: Vec<String> = lines[43].split(',').map(str::to_string).collect();
    cells[2] = "abc".to_string();
    lines[43] = cells.join(",");
    for sep in ["\n", "\r\n", "\r"] {
        let text = lines.join(sep) + sep;
        let e = read_csv(text.as_bytes(), &LoadOptions::default()).expect_err("bad value");
        assert_eq!(line_of(&e), Some(44), "{sep:?}: {e}");
        assert!(e.to_string().len() < 200, "{e}");
    }
    // A CR-only file reads.
    let cr = base.replace('\n', "\r");
    assert!(read_csv(cr.as_bytes(), &LoadOptions::default()).is_ok());
}

#[test]
fn json_accepts_a_byte_order_mark_and_locates_header_errors() {
    let base = base_json();
    let bom = format!("\u{feff}{base}");
    assert!(read_json(bom.as_bytes(), &LoadOptions::default()).is_ok());
    let v2 = base.replacen("\"version\":1", "\"version\":2", 1);
    let e = read_json(v2.as_bytes(), &LoadOptions::default()).expect_err("version");
    assert!(
        matches!(e.location().row, Some(Row::Text { line: 1, .. })),
        "{e}"
    );
    let pretty = base.replacen("{\"schema\"", "{\n  \"schema\"", 1).replacen(
        "\"lrpd-demonstration\"",
        "\"other\"",
        1,
    );
    let e = read_json(pretty.as_bytes(), &LoadOptions::default()).expect_err("schema");
    assert_eq!(line_of(&e), Some(2), "{e}");
}

#[test]
fn implausible_demonstrations_are_refused_with_a_reason() {
    let base = base_csv();
    let edit = |f: &dyn Fn(usize, &mut Vec<String>)| -> String {
        let mut out = String::new();
        for (i, l) in base.lines().enumerate() {
            if i < 3 {
                out.push_str(l);
            } else {
                let mut c: Vec<String> = l.split(',').map(str::to_string).collect();
                f(i - 3, &mut c);
                out.push_str(&c.join(","));
            }
            out.push('\n');
        }
        out
    };
    let check = |text: &str, expect: &str| {
        let d = read_csv(text.as_bytes(), &LoadOptions::default()).expect("parses");
        let e = check_plausible(&d).expect_err(expect);
        assert!(e.to_string().contains(expect), "{e}");
    };
    check(
        &edit(&|_, c| {
            c[8] = "3".into();
            c[9] = "1".into();
        }),
        "the visitor does not move",
    );
    check(
        &edit(&|_, c| c.iter_mut().skip(1).for_each(|v| *v = "0".into())),
        "does not move",
    );
    check(
        &edit(&|i, c| {
            if i == 40 {
                c[8] = "0".into();
                c[9] = "0".into();
            }
        }),
        "dropout written as 0",
    );
    check(
        &edit(&|_, c| c[10] = "123456789012".into()),
        "outside the scene",
    );
    // The visitor circles the stand: it moves, but d does not change.
    check(
        &edit(&|i, c| {
            let a = i as f64 * 0.05;
            c[8] = format!("{}", 4.0 + 2.0 * a.cos());
            c[9] = format!("{}", 3.0 + 2.0 * a.sin());
        }),
        "only spans",
    );
}
