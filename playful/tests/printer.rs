//! The canonical printer: `parse(print(ast)) == ast` for random trees, and
//! `print(parse(s))` is a fixed point.

use playful::ast::*;
use playful::Keyword;
use playful::Span;
use playful::{parse, print, print_spanned};
use proptest::prelude::*;

fn ident() -> impl Strategy<Value = Ident> {
    "[A-Za-z_][A-Za-z0-9_]{0,7}"
        .prop_filter("not a keyword", |s| Keyword::from_str(s).is_none())
        .prop_map(Ident::new)
}

fn number() -> impl Strategy<Value = Number> {
    prop_oneof![
        (-20i32..20).prop_map(f64::from),
        (-2000i32..2000).prop_map(|i| f64::from(i) / 100.0),
        any::<f64>().prop_filter("finite", |v| v.is_finite()),
        Just(-0.0),
        Just(1e-300),
        Just(f64::MAX),
        Just(f64::MIN_POSITIVE),
    ]
    .prop_map(Number::new)
}

fn string() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<String>(),
        "[ -~]{0,10}",
        proptest::collection::vec(
            prop_oneof![
                Just('"'),
                Just('\\'),
                Just('\n'),
                Just('\t'),
                Just('\r'),
                Just('#'),
                Just(':'),
                Just('é'),
                Just('\u{1F600}'),
                Just('a'),
            ],
            0..8
        )
        .prop_map(|v| v.into_iter().collect()),
    ]
}

fn value() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        number().prop_map(Value::Number),
        string().prop_map(|s| Value::Str(s, Default::default())),
        any::<bool>().prop_map(|b| Value::Bool(b, Default::default())),
        ident().prop_map(Value::Name),
    ];
    leaf.prop_recursive(3, 12, 4, |inner| {
        proptest::collection::vec(inner, 0..4).prop_map(|v| Value::List(v, Default::default()))
    })
}

fn arg() -> impl Strategy<Value = Arg> {
    (ident(), value()).prop_map(|(name, value)| Arg { name, value })
}

fn op() -> impl Strategy<Value = CmpOp> {
    prop_oneof![
        Just(CmpOp::Lt),
        Just(CmpOp::Le),
        Just(CmpOp::Gt),
        Just(CmpOp::Ge)
    ]
}

fn condition() -> impl Strategy<Value = Cond> {
    let leaf = prop_oneof![
        any::<bool>().prop_map(|b| Cond::Bool(b, Default::default())),
        (ident(), op(), number()).prop_map(|(feature, op, value)| Cond::Cmp { feature, op, value }),
        (ident(), number(), number()).prop_map(|(feature, lo, hi)| Cond::In {
            feature,
            lo,
            hi,
            span: Default::default()
        }),
        (ident(), proptest::collection::vec(arg(), 0..3))
            .prop_map(|(name, args)| Cond::Eval { name, args }),
    ];
    leaf.prop_recursive(6, 48, 2, |inner| {
        prop_oneof![
            inner
                .clone()
                .prop_map(|c| Cond::Not(Box::new(c), Default::default())),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Cond::And(Box::new(a), Box::new(b))),
            (inner.clone(), inner).prop_map(|(a, b)| Cond::Or(Box::new(a), Box::new(b))),
        ]
    })
}

fn statement() -> impl Strategy<Value = Statement> {
    (
        proptest::option::of(ident()),
        ident(),
        proptest::option::of(condition()),
        proptest::collection::vec(
            (number(), proptest::option::of(condition()))
                .prop_map(|(value, condition)| PriorityClause { value, condition }),
            0..3,
        ),
        proptest::collection::vec(arg(), 0..3),
    )
        .prop_map(|(target, name, condition, priority, args)| Statement {
            target,
            name,
            condition,
            priority,
            args,
            span: Default::default(),
        })
}

fn branch() -> impl Strategy<Value = BranchDef> {
    (
        ident(),
        proptest::collection::vec(arg(), 0..3),
        proptest::collection::vec(statement(), 1..4),
    )
        .prop_map(|(name, params, body)| BranchDef { name, params, body })
}

fn script() -> impl Strategy<Value = Script> {
    (
        proptest::collection::vec(statement(), 0..5),
        proptest::collection::vec(branch(), 0..3),
    )
        .prop_map(|(statements, branches)| Script {
            statements,
            branches,
        })
}

/// Every span of a script, in a fixed order, with its byte range, line and
/// column (spans take no part in the AST's equality).
fn spans(s: &Script) -> Vec<(usize, usize, usize, usize)> {
    fn push(out: &mut Vec<(usize, usize, usize, usize)>, s: Span) {
        out.push((s.start, s.end, s.line, s.col));
    }
    fn value(out: &mut Vec<(usize, usize, usize, usize)>, v: &Value) {
        push(out, v.span());
        if let Value::List(items, _) = v {
            for i in items {
                value(out, i);
            }
        }
    }
    fn args(out: &mut Vec<(usize, usize, usize, usize)>, a: &[Arg]) {
        for a in a {
            push(out, a.name.span);
            value(out, &a.value);
        }
    }
    fn cond(out: &mut Vec<(usize, usize, usize, usize)>, c: &Cond) {
        push(out, c.span());
        match c {
            Cond::Bool(..) => {}
            Cond::Cmp { feature, value, .. } => {
                push(out, feature.span);
                push(out, value.span);
            }
            Cond::In {
                feature,
                lo,
                hi,
                span,
            } => {
                push(out, feature.span);
                push(out, lo.span);
                push(out, hi.span);
                push(out, *span);
            }
            Cond::Eval { name, args: a } => {
                push(out, name.span);
                args(out, a);
            }
            Cond::Not(inner, _) => cond(out, inner),
            Cond::And(a, b) | Cond::Or(a, b) => {
                cond(out, a);
                cond(out, b);
            }
        }
    }
    fn statement(out: &mut Vec<(usize, usize, usize, usize)>, s: &Statement) {
        push(out, s.span);
        if let Some(t) = &s.target {
            push(out, t.span);
        }
        push(out, s.name.span);
        if let Some(c) = &s.condition {
            cond(out, c);
        }
        for p in &s.priority {
            push(out, p.value.span);
            if let Some(c) = &p.condition {
                cond(out, c);
            }
        }
        args(out, &s.args);
    }
    let mut out = Vec::new();
    for st in &s.statements {
        statement(&mut out, st);
    }
    for b in &s.branches {
        push(&mut out, b.name.span);
        args(&mut out, &b.params);
        for st in &b.body {
            statement(&mut out, st);
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn print_then_parse_is_identity(s in script()) {
        let text = print(&s);
        let back = match parse(&text) {
            Ok(b) => b,
            Err(e) => return Err(TestCaseError::fail(format!("{text}\n{e:#?}"))),
        };
        prop_assert_eq!(&back, &s, "{}", text);
        prop_assert_eq!(print(&back), text);
    }

    #[test]
    fn print_spanned_gives_the_parser_spans(s in script()) {
        let mut placed = s.clone();
        let text = print_spanned(&mut placed);
        prop_assert_eq!(&text, &print(&s));
        let back = parse(&text).map_err(|e| TestCaseError::fail(format!("{text}\n{e:#?}")))?;
        prop_assert_eq!(spans(&placed), spans(&back), "{}", text);
    }

    #[test]
    fn conditions_round_trip(c in condition()) {
        let text = playful::print_condition(&c);
        let back = playful::parse_condition(&text);
        prop_assert!(back.is_ok(), "{} {:?}", text, back);
        prop_assert_eq!(back.unwrap(), c, "{}", text);
    }
}

#[test]
fn minimal_parentheses() {
    let c = |s: &str| playful::print_condition(&playful::parse_condition(s).unwrap());
    assert_eq!(c("(a and b) or c"), "a and b or c");
    assert_eq!(c("a and (b or c)"), "a and (b or c)");
    assert_eq!(c("(a or b) or c"), "a or b or c");
    assert_eq!(c("a or (b or c)"), "a or (b or c)");
    assert_eq!(c("a and (b and c)"), "a and (b and c)");
    assert_eq!(c("not (not a)"), "not not a");
    assert_eq!(c("not (a and b)"), "not (a and b)");
    assert_eq!(c("(not a) and b"), "not a and b");
    assert_eq!(c("((d > 1))"), "d > 1.0");
}

#[test]
fn canonical_numbers_and_strings() {
    let p = |s: &str| print(&parse(s).unwrap());
    assert_eq!(
        p("x, whenever d in [2,3]\n"),
        "x, whenever d in [2.0, 3.0]\n"
    );
    assert_eq!(p("x, whenever d > 1e-3\n"), "x, whenever d > 0.001\n");
    assert_eq!(p("x, whenever d > -0\n"), "x, whenever d > 0.0\n");
    assert_eq!(p("x, priority of 2.50\n"), "x, priority of 2.5\n");
    assert_eq!(p("x, priority of -1\n"), "x, priority of -1\n");
    assert_eq!(
        p("x | a=1.0;b=1e2;c=\"t\\tn\\n\\\\q\\\"\"\n"),
        "x | a=1; b=100; c=\"t\\tn\\n\\\\q\\\"\"\n"
    );
    assert_eq!(p("x|a=[ ]\n"), "x | a=[]\n");
    assert_eq!(p("A|k=1:\n  x\n"), "A | k=1 :\n    x\n");
}

#[test]
fn print_is_a_fixed_point_on_handwritten_scripts() {
    for src in [
        "targeting Ball: smile, while distance<4, priority of 2\nstay_put, priority of 1\n",
        "ball_interaction | speed=0.1 :\n    smile, while distance < 3, priority of 2\n    follow | speed=speed\n",
        "targeting Ball: ball_interaction, priority of 1 | base_score=1.0 ; speed=0.1\n",
        "x, whenever not (a or b) and c(k=[1,2]) or d in [-1,1], priority of 2 if e, priority of -1 | s=\"a#b\" # c\n",
        "\n\n# c\nA:\n\n    x # c\n\n\n    y\nz\n",
    ] {
        let once = print(&parse(src).unwrap());
        let twice = print(&parse(&once).unwrap());
        assert_eq!(once, twice, "{src}");
        assert_eq!(parse(&once).unwrap(), parse(src).unwrap());
    }
}
