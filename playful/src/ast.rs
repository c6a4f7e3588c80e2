//! The script's abstract syntax tree, exactly as written (names unresolved),
//! every node with its source span. See `docs/grammar.md` for the grammar.

use crate::span::Span;

/// A name as written, with its span.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ident {
    /// The name.
    pub name: String,
    /// Where it was written.
    pub span: Span,
}

impl Ident {
    /// A name with a default span (for scripts built in code, e.g. by the learner).
    pub fn new(name: impl Into<String>) -> Ident {
        Ident {
            name: name.into(),
            span: Span::default(),
        }
    }
}

/// A number literal with its span.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Number {
    /// The value (always finite).
    pub value: f64,
    /// Where it was written.
    pub span: Span,
}

impl Number {
    /// A number with a default span.
    pub fn new(value: f64) -> Number {
        Number {
            value,
            span: Span::default(),
        }
    }
}

/// A whole script: the root statements (in order) and the named branch
/// definitions (in order). The order of statements has no meaning at run time
/// except to break priority ties; it is kept so printing is faithful.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Script {
    /// Statements at the top level: the body of the implicit root branch.
    pub statements: Vec<Statement>,
    /// `NAME:` blocks.
    pub branches: Vec<BranchDef>,
}

/// A named branch: `NAME [| k=v; ...]:` followed by an indented body.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchDef {
    /// The branch name.
    pub name: Ident,
    /// Parameters with their default values.
    pub params: Vec<Arg>,
    /// The statements of its body.
    pub body: Vec<Statement>,
}

/// One statement: `[targeting T:] NAME [, whenever C] [, priority of P [if C]]* [| k=v; ...]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Statement {
    /// The target bound by `targeting T:`.
    pub target: Option<Ident>,
    /// A motor primitive, a sensor primitive or a branch.
    pub name: Ident,
    /// The `whenever` (or `while`) condition; none means always.
    pub condition: Option<Cond>,
    /// The priority chain, tried in order; empty means priority 1.
    pub priority: Vec<PriorityClause>,
    /// Arguments after `|`.
    pub args: Vec<Arg>,
    /// The whole statement.
    pub span: Span,
}

impl Statement {
    /// A bare statement running `name` (for scripts built in code).
    pub fn new(name: impl Into<String>) -> Statement {
        Statement {
            target: None,
            name: Ident::new(name),
            condition: None,
            priority: Vec::new(),
            args: Vec::new(),
            span: Span::default(),
        }
    }
}

/// `priority of P [if C]`.
#[derive(Debug, Clone, PartialEq)]
pub struct PriorityClause {
    /// The priority; a negative one disables the statement.
    pub value: Number,
    /// When this priority applies; none means always.
    pub condition: Option<Cond>,
}

/// `k = v`.
#[derive(Debug, Clone, PartialEq)]
pub struct Arg {
    /// The parameter name.
    pub name: Ident,
    /// Its value.
    pub value: Value,
}

/// An argument value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A number.
    Number(Number),
    /// A string.
    Str(String, Span),
    /// `true` or `false`.
    Bool(bool, Span),
    /// `[v, v, ...]`.
    List(Vec<Value>, Span),
    /// A name: a parameter of the enclosing branch, or a target (`out=ball`).
    Name(Ident),
}

impl Value {
    /// Where the value was written.
    pub fn span(&self) -> Span {
        match self {
            Value::Number(n) => n.span,
            Value::Str(_, s) | Value::Bool(_, s) | Value::List(_, s) => *s,
            Value::Name(i) => i.span,
        }
    }
}

/// A comparison operator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CmpOp {
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
}

impl CmpOp {
    /// How it is written.
    pub fn as_str(self) -> &'static str {
        match self {
            CmpOp::Lt => "<",
            CmpOp::Le => "<=",
            CmpOp::Gt => ">",
            CmpOp::Ge => ">=",
        }
    }

    /// Applies the comparison (false when either side is NaN).
    pub fn apply(self, a: f64, b: f64) -> bool {
        match self {
            CmpOp::Lt => a < b,
            CmpOp::Le => a <= b,
            CmpOp::Gt => a > b,
            CmpOp::Ge => a >= b,
        }
    }

    /// The operator that holds exactly when this one fails on non-NaN values.
    pub fn negate(self) -> CmpOp {
        match self {
            CmpOp::Lt => CmpOp::Ge,
            CmpOp::Le => CmpOp::Gt,
            CmpOp::Gt => CmpOp::Le,
            CmpOp::Ge => CmpOp::Lt,
        }
    }
}

/// A condition (an activation rule).
#[derive(Debug, Clone, PartialEq)]
pub enum Cond {
    /// `true` / `false`.
    Bool(bool, Span),
    /// `FEATURE op NUMBER`, e.g. `d > 2.7`.
    Cmp {
        /// The numeric feature.
        feature: Ident,
        /// The operator.
        op: CmpOp,
        /// The bound.
        value: Number,
    },
    /// `FEATURE in [LO, HI]` (both ends included).
    In {
        /// The numeric feature.
        feature: Ident,
        /// Lower bound.
        lo: Number,
        /// Upper bound.
        hi: Number,
        /// The `[LO, HI]` part.
        span: Span,
    },
    /// A named evaluation, optionally with arguments: `seen`, `close(threshold=0.5)`.
    Eval {
        /// The evaluation.
        name: Ident,
        /// Its arguments.
        args: Vec<Arg>,
    },
    /// `not C`.
    Not(Box<Cond>, Span),
    /// `C and C`.
    And(Box<Cond>, Box<Cond>),
    /// `C or C`.
    Or(Box<Cond>, Box<Cond>),
}

impl Cond {
    /// A span pointing at the condition (its first token for compound ones).
    pub fn span(&self) -> Span {
        match self {
            Cond::Bool(_, s) | Cond::Not(_, s) => *s,
            Cond::Cmp { feature, value, .. } => feature.span.to(value.span),
            Cond::In { feature, span, .. } => feature.span.to(*span),
            Cond::Eval { name, .. } => name.span,
            Cond::And(a, b) | Cond::Or(a, b) => a.span().to(b.span()),
        }
    }
}
