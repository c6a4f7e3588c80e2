//! Writes the differential test's random scripts to files, for checks that
//! run outside Cargo (the BehaviorTree.CPP interop, `.ci/btcpp-interop.sh`):
//! `cargo run --example random_scripts -- COUNT DIR` writes
//! `DIR/rK.pf` and `DIR/rK.lib` (`pepper` or `custom`), the first COUNT
//! scripts of the differential test's default seed (the very same scripts
//! it compiles), and `DIR/custom.pfl`.

#[path = "../tests/differential/gen.rs"]
mod gen;

fn main() {
    let mut args = std::env::args().skip(1);
    let count: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(200);
    let dir = std::path::PathBuf::from(args.next().unwrap_or_else(|| "random-scripts".into()));
    if let Err(e) = std::fs::create_dir_all(&dir) {
        eprintln!("error: {}: {e}", dir.display());
        std::process::exit(1);
    }
    let libs = gen::libraries();
    let write = |name: String, text: &str| {
        if let Err(e) = std::fs::write(dir.join(&name), text) {
            eprintln!("error: {}: {e}", dir.join(&name).display());
            std::process::exit(1);
        }
    };
    write("custom.pfl".into(), gen::CUSTOM);
    for (k, (which, text, _)) in gen::cases(count, gen::DEFAULT_SEED, &libs)
        .into_iter()
        .enumerate()
    {
        write(format!("r{k}.pf"), &text);
        write(
            format!("r{k}.lib"),
            if which == 0 { "pepper\n" } else { "custom\n" },
        );
    }
}
