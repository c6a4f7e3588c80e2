//! Reading demonstrations: the streaming fast path ([`read_fast`]) against
//! the full readers, on a synthetic 10-minute 100 Hz recording (60 000
//! rows, shortest round-trip numbers, a few dropouts), CSV and JSON.
//!
//! `cargo bench -p lrpd-core --bench read`

use std::io::Cursor;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use lrpd_core::demo::{read_csv, read_fast, read_json, Format, LoadOptions, COLUMNS};

/// 60 000 rows of a smooth scene with noise, every 97th row missing
/// `hand_x` and every 331st row missing the visitor.
fn rows() -> Vec<[Option<f64>; 12]> {
    let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut noise = move || {
        x = x
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((x >> 11) as f64 / 9_007_199_254_740_992.0 - 0.5) * 0.02
    };
    (0..60_000)
        .map(|i| {
            let t = i as f64 * 0.01;
            let s = (t * 0.05).sin();
            let mut r = [
                Some(t),
                Some(3.0 + s + noise()),
                Some(2.0 + 0.5 * s + noise()),
                Some(0.3 * s + noise()),
                Some(0.5 * s + noise()),
                Some(3.2 + s + noise()),
                Some(2.1 + noise()),
                Some(1.0 + noise()),
                Some(6.0 - 4.0 * (t * 0.01).sin().abs() + noise()),
                Some(1.0 + noise()),
                Some(4.7),
                Some(3.0),
            ];
            if i % 97 == 5 {
                r[5] = None;
            }
            if i % 331 == 7 {
                r[8] = None;
                r[9] = None;
            }
            r
        })
        .collect()
}

fn csv_text(rows: &[[Option<f64>; 12]]) -> Vec<u8> {
    let mut out = String::from("# lrpd-demonstration v1\n# source: \"bench\"\n");
    out.push_str(&COLUMNS.join(","));
    out.push('\n');
    for r in rows {
        let cells: Vec<String> = r
            .iter()
            .map(|c| c.map(|v| format!("{v}")).unwrap_or_default())
            .collect();
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out.into_bytes()
}

fn json_text(rows: &[[Option<f64>; 12]]) -> Vec<u8> {
    let v = |c: Option<f64>| c.map(|v| format!("{v:?}")).unwrap_or_else(|| "null".into());
    let mut out = String::from(
        "{\"schema\":\"lrpd-demonstration\",\"version\":1,\"source\":\"bench\",\"frames\":[\n",
    );
    for (i, r) in rows.iter().enumerate() {
        out.push_str(&format!(
            "{{\"t\":{},\"body\":[{},{}],\"body_yaw\":{},\"head_yaw\":{},\"hand\":[{},{},{}],\"visitor\":[{},{}],\"stand\":[{},{}]}}{}\n",
            v(r[0]), v(r[1]), v(r[2]), v(r[3]), v(r[4]), v(r[5]), v(r[6]), v(r[7]), v(r[8]), v(r[9]), v(r[10]), v(r[11]),
            if i + 1 < rows.len() { "," } else { "" }
        ));
    }
    out.push_str("]}\n");
    out.into_bytes()
}

fn bench(c: &mut Criterion) {
    let rows = rows();
    let options = LoadOptions::default();
    let mut group = c.benchmark_group("read_10min");
    group.sample_size(10);
    group.throughput(Throughput::Elements(rows.len() as u64));
    for (name, format, text) in [
        ("csv", Format::Csv, csv_text(&rows)),
        ("json", Format::Json, json_text(&rows)),
    ] {
        let len = Some(text.len() as u64);
        let fast = read_fast(Cursor::new(&text), format, len, &options)
            .expect("reads")
            .expect("fast path");
        let full = match format {
            Format::Csv => read_csv(text.as_slice(), &options),
            _ => read_json(text.as_slice(), &options),
        }
        .expect("valid");
        assert_eq!(
            fast, full,
            "{name}: the fast path gives the full reader's demonstration"
        );
        group.bench_function(format!("{name}_streaming"), |b| {
            b.iter(|| read_fast(Cursor::new(&text), format, len, &options))
        });
        group.bench_function(format!("{name}_full"), |b| {
            b.iter(|| match format {
                Format::Csv => read_csv(text.as_slice(), &options),
                _ => read_json(text.as_slice(), &options),
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
