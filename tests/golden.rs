//! The `codegen` path: `playful_rustgen` writes Listing 2's module as a file
//! (checked in as `tests/golden/listing2_behavior.rs`), which compiles as an
//! ordinary module and behaves exactly like the `playful!` expansion of the
//! same script. A second test regenerates the file and compares it, so it
//! cannot go stale: run with `PLAYFUL_BLESS=1` to rewrite it.

// Kept exactly as `prettyplease` (the `codegen` path) prints it.
#[rustfmt::skip]
#[path = "golden/listing2_behavior.rs"]
mod golden;

playful_macro::playful! {
    mod expanded;
    library = pepper;
    file = "examples/scripts/listing2.pf";
}

const SCRIPT: &str = include_str!("../examples/scripts/listing2.pf");
const GOLDEN: &str = "tests/golden/listing2_behavior.rs";

/// What the codegen path writes for Listing 2.
fn generate() -> String {
    let program = playful::compile_str(
        "examples/scripts/listing2.pf",
        SCRIPT,
        &playful::Library::pepper(),
    )
    .expect("listing 2 checks");
    let tokens = playful_rustgen::generate(
        &program,
        &playful_rustgen::Options {
            header: Some(
                "Listing 2 of the paper, compiled by `playful-rustgen` (the `codegen` path).\n\
                 Generated from examples/scripts/listing2.pf: do not edit; regenerate with\n\
                 `PLAYFUL_BLESS=1 cargo test --test golden`."
                    .to_string(),
            ),
            script: Some(playful_rustgen::ScriptSource::Text(SCRIPT.to_string())),
            ..Default::default()
        },
    );
    let file: syn::File = syn::parse2(tokens).expect("the generated module parses");
    prettyplease::unparse(&file)
}

#[test]
fn golden_file_is_up_to_date() {
    let fresh = generate();
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(GOLDEN);
    if std::env::var_os("PLAYFUL_BLESS").is_some() {
        std::fs::write(&path, &fresh).expect("write the golden file");
    }
    let checked_in = std::fs::read_to_string(&path).expect("golden file");
    assert!(
        checked_in == fresh,
        "{GOLDEN} is stale: regenerate it with `PLAYFUL_BLESS=1 cargo test --test golden`"
    );
}

struct Visitor(f64);

impl golden::World for Visitor {
    fn d(&self) -> f64 {
        self.0
    }
}

impl expanded::World for Visitor {
    fn d(&self) -> f64 {
        self.0
    }
}

#[test]
fn the_file_behaves_like_the_macro_expansion() {
    assert_eq!(golden::SCRIPT, expanded::SCRIPT);
    assert_eq!(golden::NODES.len(), expanded::NODES.len());
    let mut a = golden::Behavior::new();
    let mut b = expanded::Behavior::new();
    // d from 6 down to 0 and back, every bound of the script, and NaN.
    let mut ds: Vec<f64> = (0..=120).map(|i| 6.0 - f64::from(i) * 0.05).collect();
    ds.extend([
        2.1,
        2.5,
        0.6,
        2.0,
        2.7,
        4.7,
        2.9,
        4.6,
        f64::NAN,
        3.0,
        f64::INFINITY,
        -1.0,
    ]);
    ds.extend((0..=60).map(|i| f64::from(i) * 0.1));
    let mut changes = 0;
    for d in ds {
        let sa = a.tick(&Visitor(d));
        let sb = b.tick(&Visitor(d));
        assert_eq!(format!("{sa:?}"), format!("{sb:?}"), "at d = {d}");
        if format!("{:?}", sa.started) != format!("{:?}", golden::Commands::NONE) {
            changes += 1;
        }
    }
    assert!(
        changes > 10,
        "the sweep should change commands often ({changes})"
    );
}
