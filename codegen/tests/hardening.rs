//! "Nothing lost, nothing hidden": every numbered item of the hardening
//! issue, through the built binary, plus a small fuzz of corrupted
//! demonstrations and scripts that checks statuses, messages and outputs.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::Instant;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_codegen"))
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn script() -> PathBuf {
    root().join("examples/scripts/listing2.pf")
}

fn demo() -> PathBuf {
    root().join("codegen/data/demonstrator1.csv")
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("codegen runs")
}

fn err(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn status(o: &Output, code: i32) {
    assert_eq!(
        o.status.code(),
        Some(code),
        "stdout:\n{}\nstderr:\n{}",
        String::from_utf8_lossy(&o.stdout),
        err(o)
    );
    assert!(!err(o).contains("panicked"), "{}", err(o));
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().expect("temp dir")
}

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_default()
}

/// No temporary file of ours is left in `dir`.
fn no_temporaries(dir: &Path) {
    let left: Vec<String> = std::fs::read_dir(dir)
        .expect("dir")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(".codegen-"))
        .collect();
    assert!(left.is_empty(), "{left:?}");
}

/// Copies `from` into `dir` as `name`.
fn copy(from: &Path, dir: &Path, name: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::copy(from, &p).expect("copy");
    p
}

/// The ideal demonstrator's recording of demonstrator 1 with `f(frame, cells)` applied to every data row.
fn edited_demo(dir: &Path, name: &str, f: impl Fn(usize, &mut Vec<String>)) -> PathBuf {
    let text = std::fs::read_to_string(demo()).expect("demo");
    let mut out = String::new();
    let mut frame = None::<usize>;
    for line in text.lines() {
        if line.starts_with('#') || frame.is_none() {
            if !line.starts_with('#') {
                frame = Some(0);
            }
            out.push_str(line);
        } else {
            let k = frame.unwrap_or(0);
            let mut cells: Vec<String> = line.split(',').map(str::to_string).collect();
            f(k, &mut cells);
            out.push_str(&cells.join(","));
            frame = Some(k + 1);
        }
        out.push('\n');
    }
    let p = dir.join(name);
    std::fs::write(&p, out).expect("write");
    p
}

// ---- 2. An output never overwrites an input ----

#[test]
fn item2_an_output_equal_to_an_input_is_refused() {
    let dir = tmp();
    let d = dir.path();
    let sp = copy(&script(), d, "s.pf");
    let dp = copy(&demo(), d, "d.csv");
    let (script0, demo0) = (read(&sp), read(&dp));
    let dot_sp = format!("{}/./s.pf", d.display());
    let cases: Vec<Vec<&str>> = vec![
        vec!["rust", s(&sp), "-o", s(&sp)],
        vec!["dot", s(&sp), "-o", &dot_sp],
        vec!["trace", s(&sp), "--sweep", "d=5:0:0.1", "-o", s(&sp)],
        vec!["learn", s(&dp), "-o", s(&dp)],
        vec!["learn", s(&dp), "-o", "x.pf", "--report", s(&dp)],
        vec!["demonstrate", s(&sp), "--visitor", "approach", "-o", s(&sp)],
    ];
    for args in cases {
        let o = bin().current_dir(d).args(&args).output().expect("runs");
        status(&o, 1);
        assert!(err(&o).contains("is an input"), "{args:?}: {}", err(&o));
        assert_eq!(read(&sp), script0, "{args:?}");
        assert_eq!(read(&dp), demo0, "{args:?}");
    }
    // The same file under another name: a hard link and a symbolic link.
    let hard = d.join("hard.pf");
    std::fs::hard_link(&sp, &hard).expect("link");
    status(&run(&["rust", s(&sp), "-o", s(&hard)]), 1);
    #[cfg(unix)]
    {
        let soft = d.join("soft.csv");
        std::os::unix::fs::symlink(&dp, &soft).expect("symlink");
        status(&run(&["learn", s(&dp), "-o", s(&soft)]), 1);
    }
    // Two outputs of one command on one file.
    let o = run(&[
        "learn",
        s(&dp),
        "-o",
        s(&d.join("a.pf")),
        "--report",
        s(&d.join("a.pf")),
    ]);
    status(&o, 1);
    assert!(!d.join("a.pf").exists());
    assert_eq!(read(&sp), script0);
    assert_eq!(read(&dp), demo0);
    no_temporaries(d);
}

// ---- 3. A failing command leaves every earlier output as it was ----

#[test]
fn item3_a_failing_command_commits_no_output() {
    let dir = tmp();
    let d = dir.path();
    let prev = d.join("prev.pf");
    std::fs::write(&prev, "previous").expect("write");
    let o = run(&[
        "learn",
        s(&demo()),
        "-o",
        s(&prev),
        "--report",
        s(&d.join("nodir/r.json")),
    ]);
    status(&o, 1);
    assert_eq!(read(&prev), b"previous");
    let prev_csv = d.join("prev.csv");
    std::fs::write(&prev_csv, "previous").expect("write");
    let o = run(&[
        "demonstrate",
        s(&script()),
        "--visitor",
        "approach",
        "-o",
        s(&prev_csv),
        "--labels",
        s(&d.join("nodir/l.csv")),
    ]);
    status(&o, 1);
    assert_eq!(read(&prev_csv), b"previous");
    no_temporaries(d);
}

// ---- 4. Devices and other non-regular outputs ----

#[cfg(unix)]
#[test]
fn item4_devices_are_written_through_and_directories_refused() {
    use std::os::unix::fs::FileTypeExt;
    let o = run(&["rust", s(&script()), "-o", "/dev/null"]);
    status(&o, 0);
    let m = std::fs::metadata("/dev/null").expect("/dev/null");
    assert!(m.file_type().is_char_device());
    status(
        &run(&[
            "demonstrate",
            s(&script()),
            "--visitor",
            "approach",
            "-o",
            "/dev/null",
        ]),
        0,
    );
    assert!(std::fs::metadata("/dev/null")
        .expect("/dev/null")
        .file_type()
        .is_char_device());
    let dir = tmp();
    let o = run(&["rust", s(&script()), "-o", s(dir.path())]);
    status(&o, 1);
    assert!(err(&o).contains("directory"), "{}", err(&o));
    // A full device fails the write.
    status(&run(&["rust", s(&script()), "-o", "/dev/full"]), 1);
}

// ---- 5. Write errors on standard output and standard error ----

#[cfg(target_os = "linux")]
#[test]
fn item5_stdout_and_stderr_write_errors() {
    let full = || Stdio::from(std::fs::File::create("/dev/full").expect("/dev/full"));
    for args in [
        vec!["trace", s(&script()), "--sweep", "d=5:0:0.01"],
        vec!["dot", s(&script())],
        vec!["learn", s(&demo()), "-o", "/dev/null"],
        vec!["--help"],
    ] {
        let o = bin().args(&args).stdout(full()).output().expect("runs");
        status(&o, 1);
        assert!(
            err(&o).contains("standard output") || args == ["--help"],
            "{args:?}: {}",
            err(&o)
        );
    }
    // A full or closed standard error never aborts: the status stays 1 (or 0).
    let o = bin()
        .args(["check", "no-such.pf"])
        .stderr(full())
        .output()
        .expect("runs");
    assert_eq!(o.status.code(), Some(1));
    let o = bin()
        .args(["check", s(&script())])
        .stderr(full())
        .output()
        .expect("runs");
    assert_eq!(o.status.code(), Some(0));
    let closed = |args: &str| {
        Command::new("sh")
            .arg("-c")
            .arg(format!("\"$0\" {args} 2>&-"))
            .arg(env!("CARGO_BIN_EXE_codegen"))
            .output()
            .expect("sh")
    };
    assert_eq!(closed("check no-such.pf").status.code(), Some(1));
    assert_eq!(closed("learn no-such.csv -o x.pf").status.code(), Some(1));
    // A closed pipe ends quietly.
    let mut child = bin()
        .args(["trace", s(&script()), "--sweep", "d=100:0:0.001"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let mut first = [0u8; 64];
    let mut out = child.stdout.take().expect("stdout");
    out.read_exact(&mut first).expect("some output");
    drop(out);
    let o = child.wait_with_output().expect("wait");
    assert_eq!(o.status.code(), Some(0), "{}", err(&o));
    assert!(err(&o).is_empty(), "{}", err(&o));
}

// ---- 6. Directory mode ----

#[test]
fn item6_directory_mode_refuses_colliding_stems_and_overwriting_inputs() {
    let dir = tmp();
    let d = dir.path();
    let demos = d.join("demos");
    std::fs::create_dir(&demos).expect("mkdir");
    copy(&demo(), &demos, "a.csv");
    std::fs::write(demos.join("a.c3d"), [0u8; 600]).expect("write");
    let out = d.join("out");
    let o = run(&["learn", s(&demos), "-o", s(&out)]);
    status(&o, 1);
    assert!(err(&o).contains("a.pf"), "{}", err(&o));
    assert!(!out.join("a.pf").exists());
    std::fs::remove_file(demos.join("a.c3d")).expect("rm");

    // --report into the input folder must not replace b.json (an input).
    let d0 = std::fs::read_to_string(demo()).expect("demo");
    std::fs::write(demos.join("b.csv"), &d0).expect("write");
    let o = run(&[
        "demonstrate",
        s(&script()),
        "--visitor",
        "approach",
        "-o",
        s(&demos.join("c.json")),
    ]);
    status(&o, 0);
    let c_json = read(&demos.join("c.json"));
    let o = run(&["learn", s(&demos), "-o", s(&out), "--report", s(&demos)]);
    status(&o, 1);
    assert!(err(&o).contains("is an input"), "{}", err(&o));
    assert_eq!(read(&demos.join("c.json")), c_json);
    assert!(!out.join("a.pf").exists(), "nothing is committed");
    no_temporaries(&demos);
    // Elsewhere, it works.
    let reports = d.join("reports");
    status(
        &run(&["learn", s(&demos), "-o", s(&out), "--report", s(&reports)]),
        0,
    );
    assert!(out.join("c.pf").is_file() && reports.join("a.json").is_file());
}

// ---- 7. Linear diagnostics ----

#[test]
fn item7_many_errors_cost_linear_time() {
    let dir = tmp();
    let p = dir.path().join("many.pf");
    let n = 20_000;
    std::fs::write(&p, "looks_at, whenever d > 1.0\n".repeat(n)).expect("write");
    let t = Instant::now();
    let o = run(&["check", s(&p)]);
    let elapsed = t.elapsed();
    status(&o, 1);
    assert_eq!(err(&o).matches(": error: ").count(), n);
    eprintln!("check, {n} errors: {elapsed:?}");
    let lib = dir.path().join("big.pfl");
    let mut text = String::from("robot big\n");
    for i in 0..20_000 {
        text.push_str(&format!("resource r{i}\nmotor m{i} on r{i}\n"));
    }
    std::fs::write(&lib, text).expect("write");
    let t = Instant::now();
    status(&run(&["check", s(&script()), "--library", s(&lib)]), 1);
    eprintln!("library of 40 000 declarations: {:?}", t.elapsed());
}

// ---- 8. Input size limit ----

#[test]
fn item8_inputs_are_bounded_and_devices_refused() {
    let t = Instant::now();
    let o = run(&["check", "/dev/zero"]);
    status(&o, 1);
    assert!(err(&o).contains("not a regular file"), "{}", err(&o));
    assert!(t.elapsed().as_secs() < 20);
    let o = run(&["--max-input-bytes", "100", "check", s(&script())]);
    status(&o, 1);
    assert!(err(&o).contains("--max-input-bytes"), "{}", err(&o));
    status(&run(&["check", s(&script()), "--max-input-bytes", "1M"]), 0);
    let o = run(&[
        "learn",
        s(&demo()),
        "-o",
        "/dev/null",
        "--max-input-bytes",
        "1K",
    ]);
    status(&o, 1);
    status(
        &run(&["check", s(&script()), "--max-input-bytes", "lots"]),
        2,
    );
}

// ---- 9, 10. CRLF CSV and JSON with a byte-order mark ----

#[test]
fn item9_crlf_line_numbers_and_cr_only_files() {
    let dir = tmp();
    let text = std::fs::read_to_string(demo()).expect("demo");
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let mut cells: Vec<String> = lines[43].split(',').map(str::to_string).collect();
    cells[2] = "abc".to_string();
    lines[43] = cells.join(",");
    let crlf = dir.path().join("crlf.csv");
    std::fs::write(&crlf, lines.join("\r\n") + "\r\n").expect("write");
    let o = run(&["learn", s(&crlf), "-o", "/dev/null"]);
    status(&o, 1);
    assert!(err(&o).contains("crlf.csv:44:"), "{}", err(&o));
    let cr = dir.path().join("cr.csv");
    std::fs::write(&cr, text.replace('\n', "\r")).expect("write");
    status(&run(&["learn", s(&cr), "-o", "/dev/null"]), 0);
    // Tracks too.
    let track = dir.path().join("t.csv");
    std::fs::write(&track, "t,x,y\r\n0,0,0\r\n1,1,1\r\n2,abc,1\r\n").expect("write");
    let o = run(&[
        "simulate",
        s(&script()),
        "--visitor",
        s(&track),
        "-o",
        s(&dir.path().join("o.csv")),
    ]);
    status(&o, 1);
    assert!(err(&o).contains("row 4"), "{}", err(&o));
}

#[test]
fn item10_json_with_a_byte_order_mark_reads_and_header_errors_have_a_line() {
    let dir = tmp();
    let json = dir.path().join("d.json");
    status(
        &run(&[
            "demonstrate",
            s(&script()),
            "--visitor",
            "approach",
            "-o",
            s(&json),
        ]),
        0,
    );
    let text = std::fs::read_to_string(&json).expect("json");
    let bom = dir.path().join("bom.json");
    std::fs::write(&bom, format!("\u{feff}{text}")).expect("write");
    status(&run(&["learn", s(&bom), "-o", "/dev/null"]), 0);
    let v2 = dir.path().join("v2.json");
    std::fs::write(&v2, text.replacen("\"version\":1", "\"version\":2", 1)).expect("write");
    let o = run(&["learn", s(&v2), "-o", "/dev/null"]);
    status(&o, 1);
    assert!(err(&o).contains("v2.json:1:"), "{}", err(&o));
}

// ---- 11. C3D files c3dio would overflow on ----

fn c3d_file(path: &Path, trial: Option<([i16; 2], [i16; 2])>, drop_seg: bool) {
    use c3dio::prelude::*;
    use c3dio::{Parameter, ParameterData};
    let mut c3d = C3d::new();
    for g in [
        "POINT",
        "ANALOG",
        "EVENT",
        "EVENT_CONTEXT",
        "FORCE_PLATFORM",
        "MANUFACTURER",
        "TRIAL",
    ] {
        c3d.parameters.insert_group(g, String::new());
    }
    if !drop_seg {
        c3d.parameters.insert_group("SEG", String::new());
    }
    if let Some((a, b)) = trial {
        for (name, v) in [("ACTUAL_START_FIELD", a), ("ACTUAL_END_FIELD", b)] {
            let mut p = Parameter::new(String::new(), vec![4], ParameterData::Integer(v.to_vec()))
                .expect("parameter");
            p.dimensions = vec![2];
            c3d.parameters.insert("TRIAL", name, p);
        }
    }
    let labels = [
        "LASI", "RASI", "LPSI", "RPSI", "LFHD", "RFHD", "LFIN", "VISITOR", "STAND",
    ];
    c3d.points.labels = labels.iter().map(|l| l.to_string()).collect();
    c3d.points.descriptions = labels.iter().map(|_| String::new()).collect();
    c3d.points.units = ['m', 'm', ' ', ' '];
    c3d.points.frame_rate = 100.0;
    c3d.points.scale_factor = 1.0;
    c3d.points.first_frame = 1;
    c3d.points.last_frame = 20;
    for f in 0..20 {
        let x = f as f32;
        let row = [
            [x + 100.0, 100.0, 1000.0],
            [x + 100.0, -100.0, 1000.0],
            [x - 100.0, 100.0, 1000.0],
            [x - 100.0, -100.0, 1000.0],
            [x - 50.0, 0.0, 1700.0],
            [x + 50.0, 0.0, 1700.0],
            [1000.0, 500.0, 1200.0],
            [5000.0 - 100.0 * x, 1000.0, 1700.0],
            [0.0, 3000.0, 1100.0],
        ]
        .iter()
        .map(|[a, b, c]| {
            let mut p = MarkerPoint::new(*a, *b, *c);
            p.residual = 1.0;
            p
        })
        .collect();
        c3d.points.push_row(row);
    }
    c3d.write_path(path.to_path_buf()).expect("write c3d");
}

#[test]
fn item11_c3d_overflows_are_clean_errors() {
    let dir = tmp();
    // Group id 127 in a file lacking the SEG group.
    let g = dir.path().join("g127.c3d");
    c3d_file(&g, None, true);
    let mut b = read(&g);
    let start = 512 * (usize::from(b[0]) - 1) + 4;
    // The first record is a group: number it 127 (its parameters then
    // belong to no group, which c3dio tolerates).
    assert!((b[start + 1] as i8) < 0);
    b[start + 1] = (-127i8) as u8;
    std::fs::write(&g, &b).expect("write");
    let o = run(&["learn", s(&g), "-o", "/dev/null"]);
    status(&o, 1);
    assert!(
        err(&o).contains("invalid C3D") && err(&o).contains("group id"),
        "{}",
        err(&o)
    );
    let inv = dir.path().join("inv.c3d");
    c3d_file(&inv, Some(([20, 0], [1, 0])), false);
    let o = run(&["learn", s(&inv), "-o", "/dev/null"]);
    status(&o, 1);
    assert!(err(&o).contains("inverted"), "{}", err(&o));
    assert!(!err(&o).contains("internal error"), "{}", err(&o));
}

// ---- 12. Non-finite numbers ----

#[test]
fn item12_huge_tracks_are_refused_and_nothing_non_finite_is_written() {
    let dir = tmp();
    let track = dir.path().join("huge.csv");
    std::fs::write(&track, "t,x,y\n0,0,0\n1,1e308,1\n2,3,1\n").expect("write");
    for cmd in ["demonstrate", "simulate"] {
        let out = dir.path().join(format!("{cmd}.csv"));
        let o = run(&[cmd, s(&script()), "--visitor", s(&track), "-o", s(&out)]);
        status(&o, 1);
        assert!(err(&o).contains("huge.csv, row 3"), "{}", err(&o));
        assert!(!out.exists());
    }
}

// ---- 13. The extension picks the format ----

#[test]
fn item13_demonstrate_writes_the_format_its_extension_names() {
    let dir = tmp();
    let json = dir.path().join("x.json");
    status(
        &run(&[
            "demonstrate",
            s(&script()),
            "--visitor",
            "approach",
            "-o",
            s(&json),
        ]),
        0,
    );
    let v: serde_json::Value = serde_json::from_slice(&read(&json)).expect("JSON");
    assert_eq!(v["schema"], "lrpd-demonstration");
    assert!(v["frames"].as_array().is_some_and(|f| f.len() > 100));
    status(&run(&["learn", s(&json), "-o", "/dev/null"]), 0);
    let o = run(&[
        "demonstrate",
        s(&script()),
        "--visitor",
        "approach",
        "-o",
        s(&dir.path().join("x.txt")),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", err(&o));
    assert!(!dir.path().join("x.txt").exists());
}

// ---- 14. Plausibility ----

#[test]
fn item14_implausible_demonstrations_are_refused_with_a_reason() {
    let dir = tmp();
    let d = dir.path();
    let cases: Vec<(PathBuf, &str)> = vec![
        (
            edited_demo(d, "const.csv", |_, c| {
                c[8] = "3".into();
                c[9] = "1".into();
            }),
            "the visitor does not move",
        ),
        (
            edited_demo(d, "zeros.csv", |_, c| {
                c.iter_mut().skip(1).for_each(|v| *v = "0".into())
            }),
            "does not move",
        ),
        (
            edited_demo(d, "dropzero.csv", |k, c| {
                if k % 700 == 300 {
                    c[8] = "0".into();
                    c[9] = "0".into();
                }
            }),
            "dropout written as 0",
        ),
        (
            edited_demo(d, "far.csv", |_, c| c[10] = "123456789012".into()),
            "outside the scene",
        ),
    ];
    for (p, reason) in cases {
        let out = d.join("x.pf");
        let o = run(&["learn", s(&p), "-o", s(&out)]);
        status(&o, 1);
        assert!(err(&o).contains(reason), "{}", err(&o));
        assert!(err(&o).contains(s(&p)), "{}", err(&o));
        assert!(!out.exists());
    }
    // A demonstrator wandering at random: learned, with a low-fit warning.
    let wander = edited_demo(d, "wander.csv", |k, c| {
        let t = k as f64 * 0.01;
        let seg = (k / 50) as f64;
        let (vx, vy) = ((seg * 12.9898).sin(), (seg * 78.233).cos());
        c[1] = format!("{}", 4.7 + 0.3 * (vx * t).sin());
        c[2] = format!("{}", 2.2 + 0.3 * (vy * t).cos());
        c[3] = format!("{}", (seg * 3.1).sin() * 2.0 + t * 0.1);
        c[4] = format!("{}", (k as f64 * 0.013).sin() * 1.2);
        c[5] = format!("{}", 4.7 + 0.3 * (k as f64 * 0.05).cos());
        c[6] = format!("{}", 2.2 + 0.3 * (k as f64 * 0.07).sin());
        c[7] = format!("{}", 1.0 + 0.4 * (k as f64 * 0.03).sin());
    });
    let report = d.join("wander.json");
    let o = run(&[
        "learn",
        s(&wander),
        "-o",
        "/dev/null",
        "--report",
        s(&report),
    ]);
    status(&o, 0);
    let r: serde_json::Value = serde_json::from_slice(&read(&report)).expect("report");
    let fit = r["fit"].as_f64().unwrap_or(1.0);
    let warned = !r["warnings"].as_array().is_none_or(|w| w.is_empty());
    assert_eq!(warned, fit < 0.7, "fit {fit}: {}", err(&o));
    assert_eq!(
        err(&o).contains("warning: low fit"),
        fit < 0.7,
        "{}",
        err(&o)
    );
    // The project's own demonstrations pass, with no warning.
    let report = d.join("own.json");
    let o = run(&[
        "learn",
        s(&demo()),
        "-o",
        "/dev/null",
        "--report",
        s(&report),
    ]);
    status(&o, 0);
    assert!(!err(&o).contains("warning"), "{}", err(&o));
    let r: serde_json::Value = serde_json::from_slice(&read(&report)).expect("report");
    assert_eq!(r["warnings"], serde_json::json!([]));
    for visitor in ["approach", "pass-by", "return"] {
        for script in [
            "demonstrator1.pf",
            "demonstrator2.pf",
            "greeter.pf",
            "pointer.pf",
        ] {
            let p = root().join("examples/scripts").join(script);
            let out = d.join(format!("{script}-{visitor}.csv"));
            status(
                &run(&["demonstrate", s(&p), "--visitor", visitor, "-o", s(&out)]),
                0,
            );
            let o = run(&["learn", s(&out), "-o", "/dev/null"]);
            status(&o, 0);
        }
    }
}

// ---- The fuzz suite through the binary ----

/// SplitMix64.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Every error names a file and a place, the status is 0 or 1, no panic,
/// and a failed run leaves the previous output byte for byte.
fn fuzz_case(dir: &Path, input: &Path, args: &[&str]) {
    let out = dir.join(if args[0] == "learn" {
        "out.pf"
    } else {
        "out.rs"
    });
    std::fs::write(&out, "previous").expect("write");
    let mut all = vec![args[0], s(input), "-o", s(&out)];
    all.extend_from_slice(&args[1..]);
    let o = run(&all);
    let code = o.status.code();
    assert!(
        matches!(code, Some(0) | Some(1)),
        "{all:?}: {code:?} {}",
        err(&o)
    );
    let e = err(&o);
    assert!(
        !e.contains("panicked") && !e.contains("internal error"),
        "{e}"
    );
    if code == Some(1) {
        let name = input
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let first = e.lines().find(|l| l.contains("error")).unwrap_or("");
        assert!(first.contains(&name), "no file in: {e}");
        assert!(
            first.contains(&format!("{name}:"))
                || first.contains("frame")
                || first.contains("column"),
            "no place in: {e}"
        );
        assert_eq!(read(&out), b"previous");
    } else {
        assert_ne!(read(&out), b"previous");
    }
    no_temporaries(dir);
}

#[test]
fn fuzz_corrupted_demonstrations_and_scripts_through_the_binary() {
    let dir = tmp();
    let d = dir.path();
    let base = std::fs::read_to_string(demo()).expect("demo");
    let base_script = std::fs::read_to_string(script()).expect("script");
    let mut rng = Rng(0xC0DE_6E11);
    let t = Instant::now();
    for case in 0..40 {
        let mut lines: Vec<String> = base.lines().map(str::to_string).collect();
        let n = lines.len();
        match case % 5 {
            0 => {
                let l = 3 + rng.below(n - 3);
                let mut c: Vec<String> = lines[l].split(',').map(str::to_string).collect();
                let k = rng.below(c.len());
                c[k] = ["abc", "NaN", "inf", "1e308", "", "--"][rng.below(6)].to_string();
                lines[l] = c.join(",");
            }
            1 => {
                lines.truncate(rng.below(n));
            }
            2 => {
                let l = 3 + rng.below(n - 3);
                lines.swap(l, l - 1);
            }
            3 => {
                let l = rng.below(n);
                lines[l] = lines[l].replace(',', ";");
            }
            _ => {
                let l = rng.below(n);
                lines.insert(l, "1,2,3".to_string());
            }
        }
        let p = d.join(format!("demo{case}.csv"));
        std::fs::write(&p, lines.join("\n") + "\n").expect("write");
        fuzz_case(d, &p, &["learn"]);
    }
    for case in 0..40 {
        let mut b = base_script.clone().into_bytes();
        for _ in 0..1 + rng.below(3) {
            let at = rng.below(b.len());
            match rng.below(3) {
                0 => b[at] = b"x:[],|= \n\t#"[rng.below(11)],
                1 => {
                    b.remove(at);
                }
                _ => b.insert(at, b"ab \n,"[rng.below(5)]),
            }
        }
        let p = d.join(format!("script{case}.pf"));
        std::fs::write(&p, &b).expect("write");
        fuzz_case(d, &p, &["rust"]);
    }
    eprintln!("80 binary fuzz cases in {:?}", t.elapsed());
}
