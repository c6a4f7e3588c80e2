//! Rust names for the library's declarations: `CamelCase` types and variants,
//! `snake_case` fields and methods, raw identifiers for Rust keywords, and a
//! suffix wherever two names would collide. One [`Names`] is computed per
//! library, so a module and its stub agree on every name.

use proc_macro2::{Ident, Span};

use playful::library::Library;

/// Rust keywords that can be written raw (`r#type`).
const RAW_OK: &[&str] = &[
    "as", "break", "const", "continue", "else", "enum", "extern", "false", "fn", "for", "if",
    "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return", "static",
    "struct", "trait", "true", "type", "unsafe", "use", "where", "while", "async", "await", "dyn",
    "abstract", "become", "box", "do", "final", "macro", "override", "priv", "typeof", "unsized",
    "virtual", "yield", "try", "gen",
];

/// Keywords that cannot be raw identifiers: they get a trailing `_`.
const NO_RAW: &[&str] = &["self", "Self", "super", "crate", "_"];

/// Items every generated module defines at its top level.
pub(crate) const RESERVED_TYPES: &[&str] = &[
    "Target", "Commands", "Sensors", "Step", "World", "Behavior", "Node", "NODES", "SCRIPT",
];

/// A Rust identifier, kept as text until it is turned into tokens.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Name {
    /// The identifier without any `r#` prefix (what `Debug` prints).
    pub plain: String,
    /// Whether it must be written raw.
    pub raw: bool,
}

impl Name {
    fn new(plain: String) -> Name {
        let raw = RAW_OK.contains(&plain.as_str());
        Name { plain, raw }
    }

    /// The identifier token at `span`.
    pub fn ident(&self, span: Span) -> Ident {
        if self.raw {
            Ident::new_raw(&self.plain, span)
        } else {
            Ident::new(&self.plain, span)
        }
    }

    /// The identifier token at the call site.
    pub fn id(&self) -> Ident {
        self.ident(Span::call_site())
    }
}

/// A field, method or parameter name for a Playful name.
pub(crate) fn snake(name: &str) -> String {
    if NO_RAW.contains(&name) || name.is_empty() {
        format!("{name}_")
    } else {
        name.to_string()
    }
}

/// A type or variant name for a Playful name: `go_toward` -> `GoToward`.
pub(crate) fn camel(name: &str) -> String {
    let mut out = String::new();
    for part in name.split('_') {
        let mut chars = part.chars();
        if let Some(first) = chars.next() {
            out.extend(first.to_uppercase());
            out.push_str(chars.as_str());
        }
    }
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, 'N');
    }
    if NO_RAW.contains(&out.as_str()) {
        out.push('_');
    }
    out
}

/// Hands out names that differ from every name handed out before (and from
/// the reserved ones) by appending `suffix`, then `2`, `3`, ...
struct Namer {
    taken: Vec<String>,
}

impl Namer {
    fn new(reserved: &[&str]) -> Namer {
        Namer {
            taken: reserved.iter().map(|s| s.to_string()).collect(),
        }
    }

    fn take(&mut self, wanted: String, suffix: &str) -> Name {
        let mut candidate = wanted.clone();
        if self.taken.contains(&candidate) {
            candidate = format!("{wanted}{suffix}");
        }
        let mut n = 2;
        while self.taken.contains(&candidate) {
            candidate = format!("{wanted}{suffix}{n}");
            n += 1;
        }
        self.taken.push(candidate.clone());
        Name::new(candidate)
    }
}

/// Every Rust name a generated module uses for the library's declarations,
/// indexed like the library's own vectors.
#[derive(Debug, Clone)]
pub(crate) struct Names {
    /// `Target` variants, by target.
    pub targets: Vec<Name>,
    /// The primitive enum of each resource.
    pub resource_types: Vec<Name>,
    /// The `Commands` field of each resource.
    pub resource_fields: Vec<Name>,
    /// The variant of each motor primitive in its resource's enum.
    pub motors: Vec<Name>,
    /// The fields of each motor primitive's variant, one per parameter.
    pub motor_params: Vec<Vec<Name>>,
    /// Per sensor, the `Sensors` field of each target it feeds.
    pub sensor_fields: Vec<Vec<(usize, Name)>>,
    /// The `World` method reading each feature.
    pub features: Vec<Name>,
    /// The `World` method computing each evaluation.
    pub evaluations: Vec<Name>,
    /// The parameters of each evaluation's method.
    pub evaluation_params: Vec<Vec<Name>>,
}

impl Names {
    /// Names for every declaration of `lib`.
    pub fn new(lib: &Library) -> Names {
        let mut t = Namer::new(&[]);
        let targets = lib
            .targets
            .iter()
            .map(|d| t.take(camel(&d.name), "_"))
            .collect();
        let mut types = Namer::new(RESERVED_TYPES);
        let resource_types = lib
            .resources
            .iter()
            .map(|d| types.take(camel(&d.name), "Resource"))
            .collect();
        let mut fields = Namer::new(&[]);
        let resource_fields = lib
            .resources
            .iter()
            .map(|d| fields.take(snake(&d.name), "_"))
            .collect();
        let mut variants: Vec<Namer> = lib.resources.iter().map(|_| Namer::new(&[])).collect();
        let mut motors = Vec::new();
        let mut motor_params = Vec::new();
        for m in &lib.motors {
            let name = match variants.get_mut(m.resource) {
                Some(v) => v.take(camel(&m.name), "_"),
                None => Name::new(camel(&m.name)),
            };
            motors.push(name);
            let mut p = Namer::new(if m.targeted { &["target"] } else { &[] });
            motor_params.push(
                m.params
                    .iter()
                    .map(|d| p.take(snake(&d.name), "_"))
                    .collect(),
            );
        }
        let mut s = Namer::new(&[]);
        let sensor_fields = lib
            .sensors
            .iter()
            .map(|sd| {
                sd.feeds
                    .iter()
                    .map(|&tid| {
                        let wanted = if sd.feeds.len() == 1 {
                            snake(&sd.name)
                        } else {
                            let target = lib.targets.get(tid).map(|t| t.name.as_str());
                            snake(&format!("{}_{}", sd.name, target.unwrap_or("target")))
                        };
                        (tid, s.take(wanted, "_"))
                    })
                    .collect()
            })
            .collect();
        let mut methods = Namer::new(&[]);
        let features = lib
            .features
            .iter()
            .map(|d| methods.take(snake(&d.name), "_"))
            .collect();
        let evaluations = lib
            .evaluations
            .iter()
            .map(|d| methods.take(snake(&d.name), "_"))
            .collect();
        let evaluation_params = lib
            .evaluations
            .iter()
            .map(|e| {
                let mut p = Namer::new(if e.targeted {
                    &["target", "world"]
                } else {
                    &["world"]
                });
                e.params
                    .iter()
                    .map(|d| p.take(snake(&d.name), "_"))
                    .collect()
            })
            .collect();
        Names {
            targets,
            resource_types,
            resource_fields,
            motors,
            motor_params,
            sensor_fields,
            features,
            evaluations,
            evaluation_params,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn camel_and_snake() {
        assert_eq!(camel("go_toward"), "GoToward");
        assert_eq!(camel("A"), "A");
        assert_eq!(camel("_x__y"), "XY");
        assert_eq!(camel("_"), "N");
        assert_eq!(camel("self"), "Self_");
        assert_eq!(snake("self"), "self_");
        assert_eq!(snake("d"), "d");
        assert!(Name::new("type".into()).raw);
        assert_eq!(Name::new("type".into()).id().to_string(), "r#type");
    }

    #[test]
    fn collisions_get_suffixes() {
        let lib = Library::parse(
            "resource step\nresource Step\ntarget a\nmotor m on step\nmotor n on Step | target=1\n",
        )
        .unwrap();
        let n = Names::new(&lib);
        assert_eq!(n.resource_types[0].plain, "StepResource");
        assert_eq!(n.resource_types[1].plain, "StepResource2");
        assert_eq!(n.motor_params[1][0].plain, "target");
        let lib =
            Library::parse("resource r\ntarget a\nmotor m on r targeted | target=1\n").unwrap();
        assert_eq!(Names::new(&lib).motor_params[0][0].plain, "target_");
    }
}
