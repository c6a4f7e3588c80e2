//! Signed boundary errors of learned scripts, per truth switch: reads the
//! robustness harness's JSON (`lrpd-out/robustness.json` or the file given)
//! and, for every case, sweeps `d` downward over 6 → 0 m; for each switch
//! of the truth on a resource (`d` where its command changes, from `A` to
//! `B`), finds the learned script's nearest switch from `A` to `B` on that
//! resource (within 1.5 m) and records learned − truth (positive: the
//! learned script switches earlier on an approach). Prints per script,
//! resource and switch the count found, the share missed, the mean and the
//! standard deviation (a developer tool: a systematic lag shows as a mean,
//! per-switch jitter as the spread). Unseen truths (`--unseen` runs) are
//! drawn again from their numbers.
//!
//! ```text
//! cargo run --release -p stand-sim --example bias -- [FILE.json] [realistic|ideal]
//! ```

use std::collections::BTreeMap;

use playful::Library;
use stand_sim::fidelity::sweep::{commands_on_d, Named};
use stand_sim::fidelity::Sweep;

fn switches(cmds: &[Vec<Named>], values: &[f64], res: usize) -> Vec<(f64, String, String)> {
    let name = |n: &Named| {
        n.as_ref().map_or("free".to_string(), |(p, t)| {
            format!("{p} {t}").trim().to_string()
        })
    };
    let mut out = Vec::new();
    for i in 1..cmds.len().min(values.len()) {
        let (a, b) = (&cmds[i - 1][res], &cmds[i][res]);
        if a != b {
            out.push((0.5 * (values[i - 1] + values[i]), name(a), name(b)));
        }
    }
    out
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = args
        .first()
        .cloned()
        .unwrap_or("lrpd-out/robustness.json".into());
    let kind = args.get(1).cloned().unwrap_or("realistic".into());
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path)?)?;
    let cases = json[&kind]["cases"]
        .as_array()
        .ok_or("no cases for that demonstrator")?;
    let lib = Library::pepper();
    let sweep = Sweep {
        from: 6.0,
        to: 0.0,
        step: 0.01,
    };
    let values = sweep.values();
    let mut truths = BTreeMap::new();
    // (script, resource, switch) → (errors, missed)
    let mut stats: BTreeMap<(String, String, String), (Vec<f64>, usize)> = BTreeMap::new();
    for case in cases {
        let (Some(script), Some(learned)) = (case["script"].as_str(), case["learned"].as_str())
        else {
            continue;
        };
        if !truths.contains_key(script) {
            // An unseen truth is drawn again from its number.
            let text = match script.strip_prefix("unseen").and_then(|i| i.parse().ok()) {
                Some(i) => stand_sim::harness::unseen_truth(i),
                None => std::fs::read_to_string(format!("examples/scripts/{script}.pf"))?,
            };
            truths.insert(
                script.to_string(),
                playful::compile_str(script, &text, &lib)?,
            );
        }
        let truth = &truths[script];
        let learned = playful::compile_str("<learned>", learned, &lib)?;
        let (tc, lc) = (
            commands_on_d(truth, &sweep, "truth")?,
            commands_on_d(&learned, &sweep, "learned")?,
        );
        for (res, r) in lib.resources.iter().enumerate() {
            let ls = switches(&lc, &values, res);
            for (d, a, b) in switches(&tc, &values, res) {
                let nearest = ls
                    .iter()
                    .filter(|(_, la, lb)| *la == a && *lb == b)
                    .map(|(ld, _, _)| ld - d)
                    .filter(|e| e.abs() <= 1.5)
                    .min_by(|x, y| x.abs().total_cmp(&y.abs()));
                let e = stats
                    .entry((
                        script.to_string(),
                        r.name.clone(),
                        format!("{a} → {b} at {d:.2}"),
                    ))
                    .or_default();
                match nearest {
                    Some(err) => e.0.push(err),
                    None => e.1 += 1,
                }
            }
        }
    }
    println!("| script | resource | truth switch | found | missed | mean, m | sd, m |");
    println!("|---|---|---|---|---|---|---|");
    let mut all = Vec::new();
    for ((script, res, sw), (errs, missed)) in &stats {
        let n = errs.len().max(1) as f64;
        let mean = errs.iter().sum::<f64>() / n;
        let sd = (errs.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / n).sqrt();
        all.extend(errs.iter().copied());
        println!(
            "| {script} | {res} | {sw} | {} | {missed} | {mean:+.2} | {sd:.2} |",
            errs.len()
        );
    }
    let n = all.len().max(1) as f64;
    let mean = all.iter().sum::<f64>() / n;
    let mad = all.iter().map(|e| e.abs()).sum::<f64>() / n;
    println!(
        "\nall found switches: {} mean {mean:+.3} m, mean |error| {mad:.3} m",
        all.len()
    );
    Ok(())
}
