//! Checks a script file against the Pepper library (or a library file) and prints it canonically.
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let text = std::fs::read_to_string(&args[1]).unwrap();
    let lib = match args.get(2) {
        Some(p) => playful::Library::parse(&std::fs::read_to_string(p).unwrap()).unwrap(),
        None => playful::Library::pepper(),
    };
    match playful::compile_script(&args[1], &text, &lib) {
        Ok((script, _)) => print!("{}", playful::print(&script)),
        Err(e) => print!("{e}"),
    }
}
