//! Checks a script file against the Pepper library (or a library file) and prints it canonically.
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let text = std::fs::read_to_string(&args[1]).unwrap();
    let lib = match args.get(2) {
        Some(p) => playful::Library::parse(&std::fs::read_to_string(p).unwrap()).unwrap(),
        None => playful::Library::pepper(),
    };
    let source = playful::Source::new(&args[1], &text);
    let checked = playful::parse(&text).and_then(|s| playful::check(&s, &lib).map(|_| s));
    match checked {
        Ok(script) => print!("{}", playful::print(&script)),
        Err(d) => print!("{}", playful::render_all(&d, &source)),
    }
}
