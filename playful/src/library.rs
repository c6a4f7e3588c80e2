//! Primitive libraries: what one robot offers to scripts — resources, targets,
//! motor and sensor primitives, named evaluations, numeric features and
//! aliases — read from a small declaration file by the same lexer as scripts.
//!
//! ```text
//! robot pepper
//! resource head "head yaw"
//! target visitor
//! sensor human_detection feeds visitor
//! motor look_at on head targeted "keeps the target centred" | speed=0.5
//! evaluation close targeted | threshold=0.3
//! feature d "distance from the visitor to the stand, metres"
//! alias looking_at = look_at
//! ```
//!
//! Every name lives in one namespace. Parameters are declared with their
//! default value, whose type (number, boolean, string, list of numbers) is the
//! parameter's type. The built-in [`Library::pepper`] is `libraries/pepper.pfl`.

use std::collections::{HashMap, HashSet};

use crate::diag::Diagnostic;
use crate::lexer::{lex, TokenKind};
use crate::parser::{Failed, PResult, Parser};
use crate::span::{Source, Span};
use crate::suggest;

/// A typed constant: a parameter's default or an argument's resolved value.
#[derive(Debug, Clone, PartialEq)]
pub enum Literal {
    /// A number.
    Number(f64),
    /// A boolean.
    Bool(bool),
    /// A string.
    Str(String),
    /// A list of numbers.
    List(Vec<f64>),
}

impl Literal {
    /// The type's name, for messages.
    pub fn type_name(&self) -> &'static str {
        match self {
            Literal::Number(_) => "number",
            Literal::Bool(_) => "boolean",
            Literal::Str(_) => "string",
            Literal::List(_) => "list of numbers",
        }
    }

    /// Whether `other` has the same type.
    pub fn same_type(&self, other: &Literal) -> bool {
        std::mem::discriminant(self) == std::mem::discriminant(other)
    }
}

/// A declared parameter of a primitive or evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamDecl {
    /// The name.
    pub name: String,
    /// The default value; its type is the parameter's type.
    pub default: Literal,
}

/// A plain named declaration (resource, target, feature).
#[derive(Debug, Clone, PartialEq)]
pub struct Decl {
    /// The name.
    pub name: String,
    /// Its description.
    pub doc: Option<String>,
    /// Where it was declared.
    pub span: Span,
}

/// A motor primitive: drives one resource, optionally toward a target.
#[derive(Debug, Clone, PartialEq)]
pub struct MotorDecl {
    /// The canonical name.
    pub name: String,
    /// Index into [`Library::resources`].
    pub resource: usize,
    /// Whether it must be associated to a target.
    pub targeted: bool,
    /// Its parameters.
    pub params: Vec<ParamDecl>,
    /// Its description.
    pub doc: Option<String>,
    /// Where it was declared.
    pub span: Span,
}

/// A sensor primitive: keeps one or more targets up to date.
#[derive(Debug, Clone, PartialEq)]
pub struct SensorDecl {
    /// The name.
    pub name: String,
    /// Indices into [`Library::targets`]; the first is the default `out`.
    pub feeds: Vec<usize>,
    /// Its parameters.
    pub params: Vec<ParamDecl>,
    /// Its description.
    pub doc: Option<String>,
    /// Where it was declared.
    pub span: Span,
}

/// A named evaluation: a boolean the robot computes, optionally of a target.
#[derive(Debug, Clone, PartialEq)]
pub struct EvalDecl {
    /// The name.
    pub name: String,
    /// Whether it reads the statement's target.
    pub targeted: bool,
    /// Its parameters.
    pub params: Vec<ParamDecl>,
    /// Its description.
    pub doc: Option<String>,
    /// Where it was declared.
    pub span: Span,
}

/// `alias NAME = CANONICAL`.
#[derive(Debug, Clone, PartialEq)]
pub struct AliasDecl {
    /// The alias.
    pub name: String,
    /// The canonical name it stands for.
    pub of: String,
    /// Where it was declared.
    pub span: Span,
}

/// What a name refers to in a library (aliases resolved).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NameKind {
    /// A resource.
    Resource(usize),
    /// A target.
    Target(usize),
    /// A motor primitive.
    Motor(usize),
    /// A sensor primitive.
    Sensor(usize),
    /// A named evaluation.
    Evaluation(usize),
    /// A numeric feature.
    Feature(usize),
}

impl NameKind {
    /// "a primitive", "a target", ... for messages.
    pub fn describe(self) -> &'static str {
        match self {
            NameKind::Resource(_) => "a resource",
            NameKind::Target(_) => "a target",
            NameKind::Motor(_) => "a primitive",
            NameKind::Sensor(_) => "a sensor primitive",
            NameKind::Evaluation(_) => "an evaluation",
            NameKind::Feature(_) => "a feature",
        }
    }
}

/// One robot's primitive library.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Library {
    /// The robot's name (`robot NAME`).
    pub name: String,
    /// Resources, in declaration order.
    pub resources: Vec<Decl>,
    /// Targets.
    pub targets: Vec<Decl>,
    /// Motor primitives.
    pub motors: Vec<MotorDecl>,
    /// Sensor primitives.
    pub sensors: Vec<SensorDecl>,
    /// Named evaluations.
    pub evaluations: Vec<EvalDecl>,
    /// Numeric features.
    pub features: Vec<Decl>,
    /// Aliases.
    pub aliases: Vec<AliasDecl>,
}

/// The text of the built-in Pepper library.
pub const PEPPER_SOURCE: &str = include_str!("../libraries/pepper.pfl");

impl Library {
    /// The paper's Pepper library (resources wheels rotation, wheels
    /// translation, head, arm; eight motor primitives, four of them targeted;
    /// targets visitor, stand, intercept; feature `d`; the aliases used by
    /// Listings 2 and 3).
    pub fn pepper() -> Library {
        // The built-in file is checked by a unit test; an empty library is
        // the only way to not panic here.
        Library::parse(PEPPER_SOURCE).unwrap_or_default()
    }

    /// Reads a library declaration file.
    pub fn parse(src: &str) -> Result<Library, Vec<Diagnostic>> {
        LibraryReader::read(src)
    }

    /// Reads a library file, rendering errors against `source`.
    pub fn parse_source(source: &Source) -> Result<Library, String> {
        Library::parse(&source.text).map_err(|d| crate::diag::render_all(&d, source))
    }

    /// What `name` refers to; aliases resolve to their canonical primitive.
    pub fn lookup(&self, name: &str) -> Option<NameKind> {
        let canonical = self
            .aliases
            .iter()
            .find(|a| a.name == name)
            .map(|a| a.of.as_str())
            .unwrap_or(name);
        self.lookup_canonical(canonical)
    }

    fn lookup_canonical(&self, name: &str) -> Option<NameKind> {
        fn pos<'a>(mut v: impl Iterator<Item = &'a str>, name: &str) -> Option<usize> {
            v.position(|n| n == name)
        }
        if let Some(i) = pos(self.resources.iter().map(|d| d.name.as_str()), name) {
            return Some(NameKind::Resource(i));
        }
        if let Some(i) = pos(self.targets.iter().map(|d| d.name.as_str()), name) {
            return Some(NameKind::Target(i));
        }
        if let Some(i) = pos(self.motors.iter().map(|d| d.name.as_str()), name) {
            return Some(NameKind::Motor(i));
        }
        if let Some(i) = pos(self.sensors.iter().map(|d| d.name.as_str()), name) {
            return Some(NameKind::Sensor(i));
        }
        if let Some(i) = pos(self.evaluations.iter().map(|d| d.name.as_str()), name) {
            return Some(NameKind::Evaluation(i));
        }
        if let Some(i) = pos(self.features.iter().map(|d| d.name.as_str()), name) {
            return Some(NameKind::Feature(i));
        }
        None
    }

    /// Names (canonical and aliases) of everything a statement can run.
    pub fn primitive_names(&self) -> Vec<&str> {
        let mut v: Vec<&str> = self.motors.iter().map(|m| m.name.as_str()).collect();
        v.extend(self.sensors.iter().map(|s| s.name.as_str()));
        v.extend(self.aliases.iter().map(|a| a.name.as_str()));
        v
    }

    /// Target names.
    pub fn target_names(&self) -> Vec<&str> {
        self.targets.iter().map(|t| t.name.as_str()).collect()
    }

    /// Index of a resource by name.
    pub fn resource(&self, name: &str) -> Option<usize> {
        self.resources.iter().position(|r| r.name == name)
    }

    /// Index of a target by name.
    pub fn target(&self, name: &str) -> Option<usize> {
        self.targets.iter().position(|t| t.name == name)
    }

    /// Index of a motor primitive by canonical name or alias.
    pub fn motor(&self, name: &str) -> Option<usize> {
        match self.lookup(name) {
            Some(NameKind::Motor(i)) => Some(i),
            _ => None,
        }
    }

    /// Index of a feature by name.
    pub fn feature(&self, name: &str) -> Option<usize> {
        self.features.iter().position(|f| f.name == name)
    }

    /// The motor primitives that drive resource `r`, in declaration order.
    pub fn motors_on(&self, r: usize) -> impl Iterator<Item = (usize, &MotorDecl)> {
        self.motors
            .iter()
            .enumerate()
            .filter(move |(_, m)| m.resource == r)
    }
}

/// Reads a library file. Every name lookup while reading goes through a
/// hash map, so reading costs time linear in the file's size.
struct LibraryReader {
    p: Parser,
    lib: Library,
    /// Every declared name, with where it was declared first.
    names: HashMap<String, Span>,
    /// Resource and target indices by name.
    resource_ix: HashMap<String, usize>,
    target_ix: HashMap<String, usize>,
}

/// Candidate lists longer than this get no "did you mean" (an adversarial
/// library with many misspellings would otherwise cost quadratic time).
const MAX_SUGGESTION_CANDIDATES: usize = 512;

/// Records `names` as `kind(index)` in `kinds`, keeping an earlier entry.
fn index_names<'a>(
    kinds: &mut HashMap<&'a str, NameKind>,
    names: impl Iterator<Item = &'a str>,
    kind: fn(usize) -> NameKind,
) {
    for (i, n) in names.enumerate() {
        kinds.entry(n).or_insert(kind(i));
    }
}

/// `did_you_mean` over `candidates`, unless there are too many of them.
fn suggest_among(name: &str, candidates: &[Decl]) -> Option<String> {
    if candidates.len() > MAX_SUGGESTION_CANDIDATES {
        return None;
    }
    suggest::did_you_mean(name, candidates.iter().map(|d| d.name.as_str()))
}

impl LibraryReader {
    fn read(src: &str) -> Result<Library, Vec<Diagnostic>> {
        let tokens = lex(src)?;
        let mut r = LibraryReader {
            p: Parser::new(tokens),
            lib: Library::default(),
            names: HashMap::new(),
            resource_ix: HashMap::new(),
            target_ix: HashMap::new(),
        };
        let mut pending_aliases = Vec::new();
        loop {
            match r.p.peek().kind.clone() {
                TokenKind::Eof => break,
                TokenKind::Newline | TokenKind::Dedent | TokenKind::Indent => {
                    r.p.bump();
                }
                TokenKind::Ident(word) => {
                    let kw = r.p.bump();
                    let res = match word.as_str() {
                        "robot" => r.robot(),
                        "resource" => r.plain(Kind::Resource),
                        "target" => r.plain(Kind::Target),
                        "feature" => r.plain(Kind::Feature),
                        "motor" => r.motor(),
                        "sensor" => r.sensor(),
                        "evaluation" => r.evaluation(),
                        "alias" => r.alias().map(|a| pending_aliases.push(a)),
                        other => {
                            r.p.errors.push(
                                Diagnostic::error(
                                    kw.span,
                                    format!("unknown declaration `{other}`"),
                                )
                                .maybe_help(suggest::did_you_mean(
                                    other,
                                    [
                                        "robot",
                                        "resource",
                                        "target",
                                        "feature",
                                        "motor",
                                        "sensor",
                                        "evaluation",
                                        "alias",
                                    ],
                                ))
                                .note(
                                    "a library line starts with robot, resource, target, feature, motor, sensor, evaluation or alias",
                                    None,
                                ),
                            );
                            Err(Failed)
                        }
                    };
                    match res {
                        Ok(()) => {
                            if !r.p.eat(&TokenKind::Newline) && !r.p.at(&TokenKind::Eof) {
                                let _ = r.p.error_here::<()>("end of line");
                                r.p.recover_line();
                            }
                        }
                        Err(Failed) => r.p.recover_line(),
                    }
                }
                _ => {
                    let _ =
                        r.p.error_here::<()>("a declaration (resource, target, motor, ...)");
                    r.p.recover_line();
                }
            }
        }
        // What every declared name is, by name (first declaration wins, as
        // in `lookup_canonical`).
        let mut kinds: HashMap<&str, NameKind> = HashMap::new();
        {
            let lib = &r.lib;
            let k = &mut kinds;
            index_names(
                k,
                lib.resources.iter().map(|d| d.name.as_str()),
                NameKind::Resource,
            );
            index_names(
                k,
                lib.targets.iter().map(|d| d.name.as_str()),
                NameKind::Target,
            );
            index_names(
                k,
                lib.motors.iter().map(|d| d.name.as_str()),
                NameKind::Motor,
            );
            index_names(
                k,
                lib.sensors.iter().map(|d| d.name.as_str()),
                NameKind::Sensor,
            );
            index_names(
                k,
                lib.evaluations.iter().map(|d| d.name.as_str()),
                NameKind::Evaluation,
            );
            index_names(
                k,
                lib.features.iter().map(|d| d.name.as_str()),
                NameKind::Feature,
            );
        }
        let kinds: HashMap<String, NameKind> =
            kinds.into_iter().map(|(k, v)| (k.to_string(), v)).collect();
        let mut alias_of: HashMap<String, String> = HashMap::new();
        for (name, of, span, of_span) in pending_aliases {
            // An alias of an earlier alias stands for the same primitive.
            let of = match alias_of.get(&of) {
                Some(a) => a.clone(),
                None => of,
            };
            match kinds.get(&of).copied() {
                Some(NameKind::Motor(_)) | Some(NameKind::Sensor(_)) => {
                    if r.declare(&name, span).is_ok() {
                        alias_of.entry(name.clone()).or_insert_with(|| of.clone());
                        r.lib.aliases.push(AliasDecl { name, of, span });
                    }
                }
                Some(k) => r.p.errors.push(Diagnostic::error(
                    of_span,
                    format!(
                        "an alias must name a primitive, but `{of}` is {}",
                        k.describe()
                    ),
                )),
                None => {
                    let cands = r.lib.primitive_names();
                    let help = if cands.len() > MAX_SUGGESTION_CANDIDATES {
                        None
                    } else {
                        suggest::did_you_mean(&of, cands)
                    };
                    r.p.errors.push(
                        Diagnostic::error(of_span, format!("unknown primitive `{of}`"))
                            .maybe_help(help),
                    );
                }
            }
        }
        if r.p.errors.is_empty() {
            Ok(r.lib)
        } else {
            // Alias errors are found last; report in source order.
            r.p.errors.sort_by_key(|d| (d.span.line, d.span.col));
            Err(r.p.errors)
        }
    }

    fn declare(&mut self, name: &str, span: Span) -> PResult<()> {
        if let Some(first) = self.names.get(name) {
            let first = *first;
            self.p.errors.push(
                Diagnostic::error(span, format!("`{name}` is declared twice"))
                    .note("first declared here", Some(first)),
            );
            return Err(Failed);
        }
        self.names.insert(name.to_string(), span);
        Ok(())
    }

    fn doc(&mut self) -> Option<String> {
        if let TokenKind::Str(s) = self.p.peek().kind.clone() {
            self.p.bump();
            Some(s)
        } else {
            None
        }
    }

    fn params(&mut self) -> PResult<Vec<ParamDecl>> {
        if !self.p.eat(&TokenKind::Pipe) {
            return Ok(Vec::new());
        }
        let args = self.p.args_until(&[TokenKind::Newline, TokenKind::Eof])?;
        let mut out: Vec<ParamDecl> = Vec::new();
        let mut seen: HashSet<String> = HashSet::new();
        for a in args {
            if !seen.insert(a.name.name.clone()) {
                self.p.errors.push(Diagnostic::error(
                    a.name.span,
                    format!("parameter `{}` is declared twice", a.name.name),
                ));
                return Err(Failed);
            }
            let default = match literal_of(&a.value) {
                Some(l) => l,
                None => {
                    self.p.errors.push(Diagnostic::error(
                        a.value.span(),
                        "a parameter default must be a number, boolean, string or list of numbers",
                    ));
                    return Err(Failed);
                }
            };
            out.push(ParamDecl {
                name: a.name.name,
                default,
            });
        }
        Ok(out)
    }

    fn robot(&mut self) -> PResult<()> {
        let name = self.p.ident("the robot's name")?;
        self.lib.name = name.name;
        Ok(())
    }

    fn plain(&mut self, kind: Kind) -> PResult<()> {
        loop {
            let name = self.p.ident("a name")?;
            self.declare(&name.name, name.span)?;
            let doc = self.doc();
            let d = Decl {
                name: name.name,
                doc,
                span: name.span,
            };
            match kind {
                Kind::Resource => {
                    self.resource_ix
                        .insert(d.name.clone(), self.lib.resources.len());
                    self.lib.resources.push(d)
                }
                Kind::Target => {
                    self.target_ix
                        .insert(d.name.clone(), self.lib.targets.len());
                    self.lib.targets.push(d)
                }
                Kind::Feature => self.lib.features.push(d),
            }
            if !self.p.eat(&TokenKind::Comma) {
                return Ok(());
            }
        }
    }

    fn word(&mut self, w: &str) -> bool {
        if self.p.peek().kind == TokenKind::Ident(w.to_string()) {
            self.p.bump();
            true
        } else {
            false
        }
    }

    fn motor(&mut self) -> PResult<()> {
        let name = self.p.ident("the primitive's name")?;
        self.declare(&name.name, name.span)?;
        if !self.word("on") {
            return self.p.error_here("`on RESOURCE`");
        }
        let res = self.p.ident("a resource name")?;
        let resource = match self.resource_ix.get(&res.name).copied() {
            Some(r) => r,
            None => {
                let help = suggest_among(&res.name, &self.lib.resources);
                self.p.errors.push(
                    Diagnostic::error(res.span, format!("unknown resource `{}`", res.name))
                        .maybe_help(help)
                        .note(
                            "declare resources before the primitives that use them",
                            None,
                        ),
                );
                return Err(Failed);
            }
        };
        let targeted = self.word("targeted");
        let doc = self.doc();
        let params = self.params()?;
        self.lib.motors.push(MotorDecl {
            name: name.name,
            resource,
            targeted,
            params,
            doc,
            span: name.span,
        });
        Ok(())
    }

    fn sensor(&mut self) -> PResult<()> {
        let name = self.p.ident("the sensor's name")?;
        self.declare(&name.name, name.span)?;
        if !self.word("feeds") {
            return self.p.error_here("`feeds TARGET`");
        }
        let mut feeds = Vec::new();
        loop {
            let t = self.p.ident("a target name")?;
            match self.target_ix.get(&t.name).copied() {
                Some(i) => feeds.push(i),
                None => {
                    let help = suggest_among(&t.name, &self.lib.targets);
                    self.p.errors.push(
                        Diagnostic::error(t.span, format!("unknown target `{}`", t.name))
                            .maybe_help(help)
                            .note("declare targets before the sensors that feed them", None),
                    );
                    return Err(Failed);
                }
            }
            if !self.p.eat(&TokenKind::Comma) {
                break;
            }
        }
        let doc = self.doc();
        let params = self.params()?;
        self.lib.sensors.push(SensorDecl {
            name: name.name,
            feeds,
            params,
            doc,
            span: name.span,
        });
        Ok(())
    }

    fn evaluation(&mut self) -> PResult<()> {
        let name = self.p.ident("the evaluation's name")?;
        self.declare(&name.name, name.span)?;
        let targeted = self.word("targeted");
        let doc = self.doc();
        let params = self.params()?;
        self.lib.evaluations.push(EvalDecl {
            name: name.name,
            targeted,
            params,
            doc,
            span: name.span,
        });
        Ok(())
    }

    fn alias(&mut self) -> PResult<(String, String, Span, Span)> {
        let name = self.p.ident("the alias")?;
        self.p.expect(&TokenKind::Eq, "`=`")?;
        let of = self.p.ident("the primitive it stands for")?;
        Ok((name.name, of.name, name.span, of.span))
    }
}

enum Kind {
    Resource,
    Target,
    Feature,
}

/// The literal a value denotes, when it is a constant (not a name).
pub(crate) fn literal_of(v: &crate::ast::Value) -> Option<Literal> {
    use crate::ast::Value;
    match v {
        Value::Number(n) => Some(Literal::Number(n.value)),
        Value::Bool(b, _) => Some(Literal::Bool(*b)),
        Value::Str(s, _) => Some(Literal::Str(s.clone())),
        Value::List(items, _) => items
            .iter()
            .map(|i| match i {
                Value::Number(n) => Some(n.value),
                _ => None,
            })
            .collect::<Option<Vec<f64>>>()
            .map(Literal::List),
        Value::Name(_) => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pepper_parses() {
        let lib = Library::parse(PEPPER_SOURCE).expect("pepper library");
        assert_eq!(lib.resources.len(), 4);
        assert_eq!(lib.motors.len(), 8);
        assert_eq!(lib.motors.iter().filter(|m| m.targeted).count(), 4);
        assert_eq!(lib.target_names(), vec!["visitor", "stand", "intercept"]);
        assert_eq!(lib.lookup("pointing_at"), Some(NameKind::Motor(5)));
        assert_eq!(lib.lookup("d"), Some(NameKind::Feature(0)));
    }

    #[test]
    fn library_errors() {
        let e = Library::parse("resource head\nmotor look on hed targeted\nalias x = lok\n")
            .unwrap_err();
        assert_eq!(e.len(), 2);
        assert!(e[0].message.contains("unknown resource `hed`"));
        assert_eq!(e[0].help.as_deref(), Some("did you mean `head`?"));
        assert!(e[1].message.contains("unknown primitive `lok`"));
    }
}
