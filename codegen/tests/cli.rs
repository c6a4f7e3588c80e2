//! End-to-end tests of the `codegen` binary, run as a user would.

mod common;

use std::path::{Path, PathBuf};

use common::{assert_status, root, run, s, stderr, stdout, tmp};
use std::process::Command;

fn scripts(name: &str) -> PathBuf {
    root().join("examples/scripts").join(name)
}

/// The ideal demonstrator's recording of demonstrator 1 from the entrance
/// (shared by the learning tests).
fn demo_csv(_dir: &Path) -> PathBuf {
    root().join("codegen/data/demonstrator1.csv")
}

/// The module compiles on its own as a library crate (with its one
/// dependency, the `no_std` tracing runtime `playful-trace`).
fn compiles(module: &Path, dir: &Path) {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_string());
    let trace = dir.join("libplayful_trace.rmeta");
    let o = Command::new(&rustc)
        .args([
            "--edition",
            "2021",
            "--crate-type",
            "lib",
            "--crate-name",
            "playful_trace",
            "--emit",
            "metadata",
            "-o",
        ])
        .arg(&trace)
        .arg(root().join("playful-trace/src/lib.rs"))
        .output()
        .expect("run rustc");
    assert!(o.status.success(), "{}", stderr(&o));
    let o = Command::new(rustc)
        .arg("--extern")
        .arg(format!("playful_trace={}", trace.display()))
        .args([
            "--edition",
            "2021",
            "--crate-type",
            "lib",
            "--emit",
            "metadata",
            "-o",
        ])
        .arg(dir.join("module.rmeta"))
        .arg(module)
        .output()
        .expect("run rustc");
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn main_job_writes_every_output_and_the_script_checks() {
    let dir = tmp();
    let out = dir.path().join("out");
    let o = run(&["--out", s(&out)]);
    assert_status(&o, 0);
    let text = stdout(&o);
    assert!(text.contains("associations"), "{text}");
    assert!(text.contains("fit:"), "{text}");
    for f in [
        "learned.pf",
        "learned.rs",
        "metrics.json",
        "demonstration-timeline.svg",
        "demonstration-timeline.png",
        "robot-timeline.svg",
        "robot-timeline.png",
        "robot-approach.svg",
        "robot-approach.png",
    ] {
        let p = out.join(f);
        assert!(p.is_file(), "{f} missing");
        assert!(
            std::fs::metadata(&p).map(|m| m.len()).unwrap_or(0) > 0,
            "{f} empty"
        );
    }
    let check = run(&["check", s(&out.join("learned.pf"))]);
    assert_status(&check, 0);
    let module = std::fs::read_to_string(out.join("learned.rs")).unwrap_or_default();
    assert!(module.starts_with("//!"), "{module}");
    assert!(module.contains("learned.pf"));
    assert!(module.contains("demonstrator1-realistic-*.csv"), "{module}");
    compiles(&out.join("learned.rs"), dir.path());
    let metrics: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("metrics.json")).unwrap_or_default(),
    )
    .expect("metrics.json is JSON");
    // The headline results, pinned: from three pooled demonstrations of
    // one realistic person, the learned script has Listing 2's structure
    // (same associations and outermost branch uses) and fits the decoded
    // frames (below).
    assert_eq!(metrics["report"]["demonstrations"], 3, "{metrics}");
    let seconds = metrics["report"]["duration_s"].as_f64().unwrap_or(0.0);
    assert!(
        (seconds - 140.0).abs() < 0.1,
        "the recordings' durations add up: {seconds}"
    );
    // The script commands the decoded association on at least 90 % of
    // the frames (93.6 % when this was written, 92.5 % now), and one that
    // explains the frame as well on at least 95 % (97.7 %).
    let fit = metrics["report"]["fit"].as_f64().expect("fit is a number");
    assert!(fit >= 0.9, "fit {fit}");
    let explained = metrics["report"]["explained"].as_f64().expect("a number");
    assert!(
        explained >= 0.95 && explained >= fit,
        "explained {explained}"
    );
    assert_eq!(metrics["fidelity"]["structure_match"], true, "{metrics}");
    // Every association of the body's turn, the head and the arm switches
    // within 0.3 m of the truth (0.1-0.2 m when this was written). The
    // walk's freeze cannot be identified (the person stands at the
    // intercept when the visitor reaches 2.6 m, and beyond the approach's
    // 6.3 m only standing is seen): its placement is reported instead.
    let boundaries = metrics["fidelity"]["boundaries"]
        .as_array()
        .expect("boundaries");
    assert_eq!(boundaries.len(), 10, "{metrics}");
    for b in boundaries {
        let name = b["association"].as_str().unwrap_or_default();
        if !name.starts_with("wheels_translation") {
            assert!(b["error_m"].as_f64().is_some_and(|e| e <= 0.3), "{b}");
        }
    }
    assert!(
        text.contains("wheels_translation: go_stop or go_toward"),
        "the unidentifiable stop is reported: {text}"
    );
    // The headline: the strategy is reproduced at the behavior level in the
    // three scenarios, and metrics.json says so per run.
    assert!(
        text.contains("strategy reproduced (behavior level, every scenario): true"),
        "{text}"
    );
    assert_eq!(metrics["fidelity"]["strategy_reproduced"], true);
    let runs = metrics["fidelity"]["closed_loop"].as_array().expect("runs");
    assert_eq!(runs.len(), 3);
    for r in runs {
        assert_eq!(r["behavior_reproduced"], true, "{r}");
        assert!(
            r["behavior_agreement"].as_f64().unwrap_or(0.0) >= 0.9,
            "{r}"
        );
    }
    // No temporary files left behind.
    for e in std::fs::read_dir(&out).expect("out dir").flatten() {
        assert!(!e.file_name().to_string_lossy().starts_with(".codegen-"));
    }
}

#[test]
fn main_job_demonstrations_regenerate_with_the_same_seed() {
    let dir = tmp();
    for visitor in ["approach", "pass-by", "return"] {
        let out = dir.path().join(format!("{visitor}.csv"));
        let o = run(&[
            "demonstrate",
            s(&scripts("demonstrator1.pf")),
            "--visitor",
            visitor,
            "--seed",
            "3",
            "-o",
            s(&out),
        ]);
        assert_status(&o, 0);
        let made = std::fs::read_to_string(&out).unwrap_or_default();
        let name = format!("codegen/data/demonstrator1-realistic-{visitor}.csv");
        let stored = std::fs::read_to_string(root().join(&name)).unwrap_or_default();
        assert!(
            made == stored,
            "{name} is stale (the simulator changed?): regenerate it with `cargo run -p codegen -- demonstrate examples/scripts/demonstrator1.pf --visitor {visitor} --seed 3 -o {name}`"
        );
    }
}

#[test]
fn embedded_demonstration_regenerates_with_the_same_seed() {
    let dir = tmp();
    let out = dir.path().join("demo.csv");
    let labels = dir.path().join("labels.csv");
    let o = run(&[
        "demonstrate",
        s(&scripts("demonstrator1.pf")),
        "--human",
        "ideal",
        "--visitor",
        "approach",
        "--seed",
        "1",
        "--start",
        "0.5,2.5,0",
        "--pace",
        "0.15",
        "-o",
        s(&out),
        "--labels",
        s(&labels),
    ]);
    assert_status(&o, 0);
    let made = std::fs::read_to_string(&out).unwrap_or_default();
    let stored = std::fs::read_to_string(demo_csv(dir.path())).unwrap_or_default();
    assert_eq!(made, stored, "codegen/data/demonstrator1.csv is stale (the simulator changed?): regenerate it with `cargo run -p codegen -- demonstrate examples/scripts/demonstrator1.pf --human ideal --visitor approach --seed 1 --start 0.5,2.5,0 --pace 0.15 -o codegen/data/demonstrator1.csv`");
    let l = std::fs::read_to_string(&labels).unwrap_or_default();
    assert!(
        l.starts_with("t,resource,primitive,target"),
        "{}",
        &l[..l.len().min(80)]
    );
}

/// `--human wide`: a person of the wide population, said so in the summary;
/// an unknown kind is a usage error that names the three.
#[test]
fn demonstrate_draws_a_person_of_the_wide_population() {
    let dir = tmp();
    let out = dir.path().join("wide.csv");
    let args = |human: &'static str, out: &std::path::Path| {
        let mut a = vec![
            "demonstrate".to_string(),
            scripts("greeter.pf").display().to_string(),
        ];
        for x in [
            "--human",
            human,
            "--visitor",
            "approach",
            "--seed",
            "2",
            "-o",
        ] {
            a.push(x.to_string());
        }
        a.push(out.display().to_string());
        a
    };
    let a = args("wide", &out);
    let o = run(&a.iter().map(String::as_str).collect::<Vec<_>>());
    assert_status(&o, 0);
    assert!(stdout(&o).contains("(wide demonstrator,"), "{}", stdout(&o));
    let typical = dir.path().join("typical.csv");
    let a = args("realistic", &typical);
    assert_status(&run(&a.iter().map(String::as_str).collect::<Vec<_>>()), 0);
    let (w, t) = (
        std::fs::read_to_string(&out).unwrap_or_default(),
        std::fs::read_to_string(&typical).unwrap_or_default(),
    );
    assert!(
        w.lines().count() > 2000 && w != t,
        "{} lines",
        w.lines().count()
    );
    let a = args("perfect", &dir.path().join("x.csv"));
    let o = run(&a.iter().map(String::as_str).collect::<Vec<_>>());
    assert_status(&o, 2);
    assert!(
        stderr(&o).contains("expected `realistic`, `ideal` or `wide`, found `perfect`"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn check_accepts_good_scripts() {
    for f in ["listing2.pf", "listing3-stand.pf"] {
        let o = run(&["check", s(&scripts(f))]);
        assert_status(&o, 0);
        assert!(stdout(&o).contains(": ok"));
    }
    // Listing 1 needs its own library.
    let lib = root().join("examples/libraries/grasping.pfl");
    assert_status(
        &run(&["check", s(&scripts("listing1.pf")), "--library", s(&lib)]),
        0,
    );
    let o = run(&["check", s(&scripts("listing1.pf"))]);
    assert_status(&o, 1);
    assert!(
        stderr(&o).contains("listing1.pf:3:11: error: unknown target `ball`"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn check_reports_listing3_errors_rustc_style() {
    let o = run(&["check", s(&scripts("listing3.pf"))]);
    assert_status(&o, 1);
    let err = stderr(&o);
    assert!(err.contains("listing3.pf:8:11: error:"), "{err}");
    assert!(err.contains("`waving`"), "{err}");
    assert!(err.contains("not a target"), "{err}");
    assert!(err.contains('^'), "{err}");
    assert!(err.contains("targeting waving: pointing_at"), "{err}");
}

#[test]
fn check_missing_file_and_bad_library() {
    let dir = tmp();
    let o = run(&["check", s(&dir.path().join("nope.pf"))]);
    assert_status(&o, 1);
    assert!(stderr(&o).contains("nope.pf"));
    let lib = dir.path().join("bad.pfl");
    std::fs::write(&lib, "robot\n!!!\n").expect("write");
    let o = run(&["check", s(&scripts("listing2.pf")), "--library", s(&lib)]);
    assert_status(&o, 1);
    assert!(stderr(&o).contains("bad.pfl:"), "{}", stderr(&o));
}

#[test]
fn usage_errors_exit_2() {
    assert_status(&run(&["check"]), 2);
    assert_status(&run(&["frobnicate"]), 2);
    assert_status(&run(&["learn", "x.csv"]), 2);
    assert_status(
        &run(&["demonstrate", "x.pf", "--visitor", "dance", "-o", "y.csv"]),
        2,
    );
    assert_status(
        &run(&["trace", s(&scripts("listing2.pf")), "--sweep", "d=1:2"]),
        2,
    );
    assert_status(&run(&["--bogus"]), 2);
    let help = run(&["--help"]);
    assert_status(&help, 0);
    assert!(stdout(&help).contains("Exit status"));
    for sub in [
        "learn",
        "check",
        "rust",
        "demonstrate",
        "simulate",
        "score",
        "plot",
        "dot",
        "trace",
    ] {
        let h = run(&[sub, "--help"]);
        assert_status(&h, 0);
        assert!(stdout(&h).contains("Exit status"), "{sub}");
    }
}

/// `--decode-rate 50` learns the 100 Hz demonstration at every other
/// frame: the script checks and its report spans the same recording; a
/// negative or non-finite rate is a usage error that writes nothing.
#[test]
fn learn_at_a_decode_rate() {
    let dir = tmp();
    let demo = demo_csv(dir.path());
    let (full, half) = (dir.path().join("full.json"), dir.path().join("half.json"));
    for (rate, report) in [("0", &full), ("50", &half)] {
        let script = dir.path().join(format!("r{rate}.pf"));
        let o = run(&[
            "learn",
            s(&demo),
            "-o",
            s(&script),
            "--decode-rate",
            rate,
            "--report",
            s(report),
        ]);
        assert_status(&o, 0);
        assert_status(&run(&["check", s(&script)]), 0);
    }
    let read = |p: &std::path::Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(p).unwrap_or_default()).expect("report")
    };
    let (full, half) = (read(&full), read(&half));
    assert!(!half["associations"].as_array().expect("array").is_empty());
    // The same span of d and of time, whatever the rate.
    for (a, b) in full["d_range"]
        .as_array()
        .expect("d_range")
        .iter()
        .zip(half["d_range"].as_array().expect("d_range"))
    {
        let (a, b) = (a.as_f64().expect("num"), b.as_f64().expect("num"));
        assert!((a - b).abs() < 0.05, "{a} {b}");
    }
    for bad in ["--decode-rate=-1", "--decode-rate=NaN", "--decode-rate=inf"] {
        let script = dir.path().join("bad.pf");
        let o = run(&["learn", s(&demo), "-o", s(&script), bad]);
        assert_status(&o, 2);
        assert!(stderr(&o).contains("--decode-rate"), "{}", stderr(&o));
        assert!(!script.exists());
    }
}

#[test]
fn learn_a_file_and_a_directory() {
    let dir = tmp();
    let script = dir.path().join("learned.pf");
    let report = dir.path().join("report.json");
    let o = run(&[
        "learn",
        s(&demo_csv(dir.path())),
        "-o",
        s(&script),
        "--tolerance",
        "0.3",
        "--report",
        s(&report),
    ]);
    assert_status(&o, 0);
    assert_status(&run(&["check", s(&script)]), 0);
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report).unwrap_or_default())
            .expect("report JSON");
    assert!(r["associations"].is_array());

    // The report plots as a timeline.
    let fig = dir.path().join("t.svg");
    let o = run(&["plot", "timeline", "--report", s(&report), "-o", s(&fig)]);
    assert_status(&o, 0);
    assert!(std::fs::read_to_string(&fig)
        .unwrap_or_default()
        .contains("<svg"));

    let demos = dir.path().join("demos");
    std::fs::create_dir(&demos).expect("mkdir");
    std::fs::copy(demo_csv(dir.path()), demos.join("a.csv")).expect("copy");
    let outdir = dir.path().join("scripts");
    let o = run(&["learn", s(&demos), "-o", s(&outdir)]);
    assert_status(&o, 0);
    assert!(outdir.join("a.pf").is_file());
    assert!(stderr(&o).contains("[1/1]"), "{}", stderr(&o));

    // Label files are skipped; a bad file fails alone, naming itself.
    std::fs::write(
        demos.join("b.csv"),
        "t,resource,primitive,target\n0,head,,\n",
    )
    .expect("write");
    std::fs::write(demos.join("c.json"), "{\"frames\": [1,").expect("write");
    std::fs::write(demos.join("d.c3d"), [0u8; 100]).expect("write");
    let o = run(&["learn", s(&demos), "-o", s(&outdir)]);
    assert_status(&o, 1);
    let err = stderr(&o);
    assert!(err.contains("skipping") && err.contains("b.csv"), "{err}");
    assert!(err.contains("c.json:"), "{err}");
    assert!(err.contains("d.c3d: invalid C3D"), "{err}");
    assert!(err.contains("2 of 3 demonstrations failed"), "{err}");
    assert!(!outdir.join("c.pf").exists() && !outdir.join("d.pf").exists());
}

fn bad_demo(dir: &Path, cell: &str) -> PathBuf {
    let text = std::fs::read_to_string(demo_csv(dir)).unwrap_or_default();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    // Replace the third column of the fifth data row.
    let header = lines.iter().position(|l| !l.starts_with('#')).unwrap_or(0);
    let row = header + 5;
    let mut cells: Vec<String> = lines[row].split(',').map(str::to_string).collect();
    cells[2] = cell.to_string();
    lines[row] = cells.join(",");
    let p = dir.join(format!("bad-{}.csv", cell.len()));
    std::fs::write(&p, lines.join("\n") + "\n").expect("write");
    p
}

#[test]
fn learn_rejects_nan_and_non_numeric_cells_with_row_and_column() {
    let dir = tmp();
    for cell in ["NaN", "abc"] {
        let demo = bad_demo(dir.path(), cell);
        let script = dir.path().join("x.pf");
        let o = run(&["learn", s(&demo), "-o", s(&script)]);
        assert_status(&o, 1);
        let err = stderr(&o);
        assert!(err.contains(":8:"), "{cell}: {err}");
        assert!(err.contains("column '"), "{cell}: {err}");
        assert!(!script.exists());
    }
}

#[test]
fn a_failing_step_leaves_earlier_outputs_untouched() {
    let dir = tmp();
    let out = dir.path().join("out.rs");
    std::fs::write(&out, "previous").expect("write");
    let o = run(&["rust", s(&scripts("listing3.pf")), "-o", s(&out)]);
    assert_status(&o, 1);
    assert_eq!(
        std::fs::read_to_string(&out).unwrap_or_default(),
        "previous"
    );
    let script = dir.path().join("learned.pf");
    std::fs::write(&script, "previous").expect("write");
    let demo = bad_demo(dir.path(), "abc");
    assert_status(&run(&["learn", s(&demo), "-o", s(&script)]), 1);
    assert_eq!(
        std::fs::read_to_string(&script).unwrap_or_default(),
        "previous"
    );
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .expect("dir")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        names.iter().all(|n| !n.starts_with(".codegen-")),
        "{names:?}"
    );
}

#[test]
fn rust_writes_a_formatted_module() {
    let dir = tmp();
    let out = dir.path().join("m.rs");
    let o = run(&["rust", s(&scripts("listing2.pf")), "-o", s(&out)]);
    assert_status(&o, 0);
    let text = std::fs::read_to_string(&out).unwrap_or_default();
    assert!(
        text.starts_with("//! Generated by `codegen`"),
        "{}",
        &text[..text.len().min(200)]
    );
    assert!(text.contains("pub struct Behavior"));
    assert!(text.contains("\n    "), "not formatted");
    assert!(text.contains("listing2.pf"));
    compiles(&out, dir.path());
}

#[test]
fn simulate_and_plot_trajectory() {
    let dir = tmp();
    let traj = dir.path().join("traj.csv");
    let o = run(&[
        "simulate",
        s(&scripts("listing2.pf")),
        "--visitor",
        "pass-by",
        "--seconds",
        "10",
        "-o",
        s(&traj),
    ]);
    assert_status(&o, 0);
    let text = std::fs::read_to_string(&traj).unwrap_or_default();
    assert!(text.starts_with("t,x,y,"));
    assert!(text.lines().count() > 10);

    // A recorded track as the visitor.
    let track = dir.path().join("track.csv");
    std::fs::write(&track, "t,x,y\n0,0,1.5\n5,2.5,1.5\n10,5,1.5\n").expect("write");
    let fig = dir.path().join("traj.png");
    let o = run(&[
        "plot",
        "trajectory",
        s(&scripts("listing2.pf")),
        "--visitor",
        s(&track),
        "-o",
        s(&fig),
    ]);
    assert_status(&o, 0);
    let png = std::fs::read(&fig).unwrap_or_default();
    assert!(png.starts_with(b"\x89PNG"));

    // A bad track: row and column.
    std::fs::write(&track, "t,x,y\n0,0,1.5\n1,zz,1.5\n").expect("write");
    let o = run(&[
        "simulate",
        s(&scripts("listing2.pf")),
        "--visitor",
        s(&track),
        "-o",
        s(&traj),
    ]);
    assert_status(&o, 1);
    assert!(stderr(&o).contains("row 3, column 2"), "{}", stderr(&o));
    // A bad figure extension is a usage error.
    let o = run(&[
        "plot",
        "trajectory",
        s(&scripts("listing2.pf")),
        "--visitor",
        "approach",
        "-o",
        "x.gif",
    ]);
    assert_status(&o, 2);
}

#[test]
fn plot_timeline_from_demo_and_script() {
    let dir = tmp();
    let fig = dir.path().join("tl.svg");
    let o = run(&[
        "plot",
        "timeline",
        "--demo",
        s(&demo_csv(dir.path())),
        "--script",
        s(&scripts("listing2.pf")),
        "-o",
        s(&fig),
    ]);
    assert_status(&o, 0);
    assert!(std::fs::read_to_string(&fig)
        .unwrap_or_default()
        .contains("<svg"));
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .expect("dir")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, vec!["tl.svg".to_string()]);
}

#[test]
fn score_truth_against_itself_is_perfect() {
    let l2 = scripts("listing2.pf");
    let o = run(&[
        "score",
        s(&l2),
        "--truth",
        s(&l2),
        "--visitor",
        "approach",
        "--json",
    ]);
    assert_status(&o, 0);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON");
    assert_eq!(v["structure_match"], true);
    assert_eq!(v["max_boundary_error_m"], 0.0);
    assert_eq!(v["strategy_reproduced"], true);
    assert_eq!(v["behavior_reproduced"], true);
    assert_eq!(v["behavior_agreement"], 1.0);
    for r in v["open_loop"].as_array().expect("array") {
        assert_eq!(r["agreement"], 1.0);
    }
    let runs = v["closed_loop"].as_array().expect("runs");
    assert_eq!(runs.len(), 1);
    assert_eq!(runs[0]["behavior_agreement"], 1.0);
    assert_eq!(runs[0]["command_agreement"], 1.0);
    assert_eq!(runs[0]["checks"]["gaze"], 1.0);
    assert_eq!(runs[0]["commands"].as_array().map(Vec::len), Some(4));
    let o = run(&[
        "score",
        s(&scripts("listing3-stand.pf")),
        "--truth",
        s(&l2),
        "--visitor",
        "approach",
    ]);
    assert_status(&o, 0);
    let text = stdout(&o);
    assert!(text.contains("structure_match: false"), "{text}");
    assert!(text.contains("behavior "), "{text}");
    assert!(
        text.contains("strategy reproduced (behavior level, every scenario): false"),
        "{text}"
    );
    let o = run(&["score", s(&scripts("listing3.pf")), "--truth", s(&l2)]);
    assert_status(&o, 1);
    // The open-loop range: LO:HI, finite, LO < HI.
    let o = run(&[
        "score",
        s(&l2),
        "--truth",
        s(&l2),
        "--visitor",
        "approach",
        "--range",
        "0.5:4.5",
    ]);
    assert_status(&o, 0);
    assert!(
        stdout(&o).contains("sweep of d 4.50 -> 0.50 by 0.005"),
        "{}",
        stdout(&o)
    );
    for bad in ["4:1", "x:2", "1", "0:inf"] {
        assert_status(
            &run(&["score", s(&l2), "--truth", s(&l2), "--range", bad]),
            2,
        );
    }
}

#[test]
fn dot_prints_the_tree() {
    let o = run(&["dot", s(&scripts("listing2.pf"))]);
    assert_status(&o, 0);
    let text = stdout(&o);
    assert!(text.starts_with("digraph"));
    assert!(text.contains("whenever d > 2.7"), "{text}");
    assert!(text.contains("targeting stand"), "{text}");
    assert!(text.contains("look_at → visitor"), "{text}");
    assert_status(&run(&["dot", s(&scripts("listing3.pf"))]), 1);
}

#[test]
fn trace_sweeps_a_feature() {
    let o = run(&[
        "trace",
        s(&scripts("listing2.pf")),
        "--sweep",
        "d=5.5:0.5:0.01",
    ]);
    assert_status(&o, 0);
    let text = stdout(&o);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "tick,d,resource,primitive,target");
    assert_eq!(lines.len(), 1 + 501 * 4);
    assert!(lines[1].starts_with("0,5.5,"));
    assert!(text.contains(",go_toward,intercept"));
    // Free resources: empty primitive and target.
    assert!(lines.iter().any(|l| l.ends_with(",,")), "no free resource");
    let o = run(&["trace", s(&scripts("listing2.pf")), "--sweep", "q=1:0:0.1"]);
    assert_status(&o, 1);
    assert!(stderr(&o).contains("no feature `q`"));
}

#[test]
fn demonstrate_set_up_is_checked() {
    let dir = tmp();
    let out = dir.path().join("demo.csv");
    let script = scripts("demonstrator1.pf");
    let base = [
        "demonstrate",
        s(&script),
        "--visitor",
        "approach",
        "-o",
        s(&out),
    ];
    // A malformed pose is a usage error.
    let o = run(&[&base[..], &["--start", "1,2"]].concat());
    assert_status(&o, 2);
    assert!(stderr(&o).contains("x,y,yaw"), "{}", stderr(&o));
    // Out-of-range values are bad input, and nothing is written.
    let o = run(&[&base[..], &["--pace", "0"]].concat());
    assert_status(&o, 1);
    assert!(stderr(&o).contains("pace"), "{}", stderr(&o));
    let o = run(&[&base[..], &["--start", "9,1,0"]].concat());
    assert_status(&o, 1);
    assert!(stderr(&o).contains("start"), "{}", stderr(&o));
    assert!(!out.exists());
    // A walk from the entrance at a stroll.
    let o = run(&[&base[..], &["--start", "0.5,2.5,0", "--pace", "0.15"]].concat());
    assert_status(&o, 0);
    assert!(out.exists());
}

#[test]
fn learn_with_the_tree_classifier() {
    let dir = tmp();
    let script = dir.path().join("tree.pf");
    let demo = demo_csv(dir.path());
    let o = run(&["learn", s(&demo), "-o", s(&script), "--classifier", "tree"]);
    assert_status(&o, 0);
    assert!(
        stdout(&o).contains("targeting stand: go_toward"),
        "{}",
        stdout(&o)
    );
    assert_status(&run(&["check", s(&script)]), 0);
    let o = run(&[
        "learn",
        s(&demo),
        "-o",
        s(&script),
        "--classifier",
        "forest",
    ]);
    assert_status(&o, 2);
    assert!(stderr(&o).contains("interval"), "{}", stderr(&o));
}

#[test]
fn btcpp_exports_a_version_4_tree_atomically() {
    let dir = tmp();
    let xml = dir.path().join("l2.xml");
    let o = run(&["btcpp", s(&scripts("listing2.pf")), "-o", s(&xml)]);
    assert_status(&o, 0);
    let text = std::fs::read_to_string(&xml).unwrap_or_default();
    assert!(text.contains("<root BTCPP_format=\"4\""), "{text}");
    assert!(text.contains("<TreeNodesModel>"), "{text}");
    // A malformed script: an error at file:line:col, status 1, no file.
    let bad = dir.path().join("bad.pf");
    std::fs::write(&bad, "waving, whenever d >\n").unwrap_or_default();
    let out = dir.path().join("bad.xml");
    let o = run(&["btcpp", s(&bad), "-o", s(&out)]);
    assert_status(&o, 1);
    assert!(stderr(&o).contains("bad.pf:1:"), "{}", stderr(&o));
    assert!(!out.exists());
    // A write error: status 1.
    let o = run(&[
        "btcpp",
        s(&scripts("listing2.pf")),
        "-o",
        "/nonexistent-dir/t.xml",
    ]);
    assert_status(&o, 1);
}

#[test]
fn trace_dumps_replay_as_timelines_and_bad_dumps_point_at_line_and_column() {
    let dir = tmp();
    for ext in ["csv", "json"] {
        let dump = dir.path().join(format!("trace.{ext}"));
        let o = run(&[
            "trace",
            s(&scripts("listing2.pf")),
            "--sweep",
            "d=6:0:0.05",
            "--nan-every",
            "10",
            "--dump",
            s(&dump),
            "-o",
            s(&dir.path().join("trace.csv.out")),
        ]);
        assert_status(&o, 0);
        let svg = dir.path().join(format!("t-{ext}.svg"));
        let o = run(&["replay", s(&dump), "-o", s(&svg)]);
        assert_status(&o, 0);
        assert!(std::fs::metadata(&svg)
            .map(|m| m.len() > 1000)
            .unwrap_or(false));
    }
    let text = std::fs::read_to_string(dir.path().join("trace.csv")).unwrap_or_default();
    assert!(
        text.starts_with("# playful-trace v1\nfeature,0,d\n"),
        "{text}"
    );
    let bad = dir.path().join("bad.csv");
    std::fs::write(
        &bad,
        "# playful-trace v1\nfeature,0,d\nresource,0,arm\ntick,0\nw,0,,2\n",
    )
    .unwrap_or_default();
    let o = run(&["replay", s(&bad), "-o", s(&dir.path().join("x.svg"))]);
    assert_status(&o, 1);
    assert!(stderr(&o).contains("bad.csv:5:6: error:"), "{}", stderr(&o));
    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, "{\"format\": \"playful-trace\",\n \"version\": x}").unwrap_or_default();
    let o = run(&["replay", s(&bad), "-o", s(&dir.path().join("x.svg"))]);
    assert_status(&o, 1);
    assert!(stderr(&o).contains("bad.json:2:"), "{}", stderr(&o));
    assert!(!dir.path().join("x.svg").exists());
}

/// `learn A B -o S.pf`: one script from pooled demonstrations. From beside
/// the stand demonstrator 1's freeze is invisible (and the learner says it
/// cannot tell it apart); pooled with one from the entrance it is learned.
/// A directory pools with --pool; a demonstration of another strategy is
/// reported as a conflict.
#[test]
fn learn_pools_demonstrations_and_reports_conflicts() {
    let dir = tmp();
    let pool = dir.path().join("pool");
    std::fs::create_dir_all(&pool).expect("dir");
    let beside = pool.join("beside.csv");
    let entrance = pool.join("entrance.csv");
    let d1 = scripts("demonstrator1.pf");
    for (out, extra) in [
        (&beside, vec![]),
        (&entrance, vec!["--start", "0.5,2.5,0", "--pace", "0.15"]),
    ] {
        let mut a = vec![
            "demonstrate",
            s(&d1),
            "--human",
            "ideal",
            "--visitor",
            "approach",
            "-o",
            s(out),
        ];
        a.extend(extra);
        assert_status(&run(&a), 0);
    }
    let alone = dir.path().join("alone.pf");
    let o = run(&["learn", s(&beside), "-o", s(&alone)]);
    assert_status(&o, 0);
    assert!(!stdout(&o).contains("go_stop"), "{}", stdout(&o));
    assert!(
        stderr(&o).contains("cannot tell apart: wheels_translation"),
        "{}",
        stderr(&o)
    );
    let pooled = dir.path().join("pooled.pf");
    let report = dir.path().join("pooled.json");
    let o = run(&[
        "learn",
        s(&beside),
        s(&entrance),
        "-o",
        s(&pooled),
        "--report",
        s(&report),
    ]);
    assert_status(&o, 0);
    let text = std::fs::read_to_string(&pooled).unwrap_or_default();
    assert!(text.contains("go_stop, whenever d in"), "{text}");
    assert!(
        stderr(&o).contains("2 pooled demonstrations"),
        "{}",
        stderr(&o)
    );
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report).unwrap_or_default()).expect("JSON");
    assert_eq!(r["demonstrations"], 2);
    assert_eq!(r["delays"].as_array().map(Vec::len), Some(4));
    // The directory with --pool gives the same script.
    let from_dir = dir.path().join("dir.pf");
    let o = run(&["learn", s(&pool), "--pool", "-o", s(&from_dir)]);
    assert_status(&o, 0);
    assert_eq!(std::fs::read_to_string(&from_dir).unwrap_or_default(), text);
    // Another strategy pooled in: reported.
    let other = dir.path().join("greeter.csv");
    assert_status(
        &run(&[
            "demonstrate",
            s(&scripts("greeter.pf")),
            "--human",
            "ideal",
            "--visitor",
            "approach",
            "-o",
            s(&other),
        ]),
        0,
    );
    let o = run(&[
        "learn",
        s(&beside),
        s(&entrance),
        s(&other),
        "-o",
        s(&dir.path().join("mixed.pf")),
    ]);
    assert_status(&o, 0);
    assert!(
        stderr(&o).contains("conflicts with the pooled script"),
        "{}",
        stderr(&o)
    );
    // Pooling needs the segmentation.
    let o = run(&[
        "learn",
        s(&beside),
        s(&entrance),
        "--classifier",
        "tree",
        "-o",
        s(&dir.path().join("t.pf")),
    ]);
    assert_status(&o, 2);
}
