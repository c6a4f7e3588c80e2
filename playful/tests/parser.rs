//! The surface syntax: the paper's forms, the Playful 1.x forms, layout,
//! conditions and their precedence, spans, and syntax errors.

use playful::ast::{CmpOp, Cond, Script, Value};
use playful::parse_condition;
use playful::{parse, print, Diagnostic};

fn ok(src: &str) -> Script {
    parse(src).unwrap_or_else(|e| panic!("{src:?}: {e:#?}"))
}

fn err(src: &str) -> Vec<Diagnostic> {
    match parse(src) {
        Ok(s) => panic!("{src:?} parsed: {s:#?}"),
        Err(e) => e,
    }
}

fn cond(src: &str) -> Cond {
    parse_condition(src).unwrap_or_else(|e| panic!("{src:?}: {e:#?}"))
}

/// The condition in canonical form with every operator parenthesized, to
/// show the tree's shape.
fn shape(c: &Cond) -> String {
    match c {
        Cond::Bool(b, _) => b.to_string(),
        Cond::Cmp { feature, op, value } => {
            format!("{}{}{}", feature.name, op.as_str(), value.value)
        }
        Cond::In {
            feature, lo, hi, ..
        } => format!("{} in {}..{}", feature.name, lo.value, hi.value),
        Cond::Eval { name, args } => {
            if args.is_empty() {
                name.name.clone()
            } else {
                format!("{}({})", name.name, args.len())
            }
        }
        Cond::Not(c, _) => format!("(not {})", shape(c)),
        Cond::And(a, b) => format!("({} and {})", shape(a), shape(b)),
        Cond::Or(a, b) => format!("({} or {})", shape(a), shape(b)),
    }
}

#[test]
fn while_is_a_synonym_of_whenever() {
    let a = ok("targeting Ball: smile, while distance<4, priority of 2\n");
    let b = ok("targeting Ball: smile, whenever distance < 4, priority of 2\n");
    assert_eq!(a, b);
    assert_eq!(
        print(&a),
        "targeting Ball: smile, whenever distance < 4.0, priority of 2\n"
    );
}

#[test]
fn priority_chains() {
    let s = ok("smile, priority of 2 if is_happy, priority of -1\n");
    let p = &s.statements[0].priority;
    assert_eq!(p.len(), 2);
    assert_eq!(p[0].value.value, 2.0);
    assert_eq!(shape(p[0].condition.as_ref().unwrap()), "is_happy");
    assert_eq!(p[1].value.value, -1.0);
    assert!(p[1].condition.is_none());
    // A condition and a chain, in either order.
    let a = ok("x, whenever d > 1, priority of 1 if a or b, priority of 0.5\n");
    let b = ok("x, priority of 1 if a or b, whenever d > 1, priority of 0.5\n");
    assert_eq!(a, b);
    assert_eq!(
        print(&a),
        "x, whenever d > 1.0, priority of 1 if a or b, priority of 0.5\n"
    );
}

#[test]
fn arguments_of_every_type() {
    let s = ok("follow | speed=0.1 ; name=\"a \\\"b\\\"\" ; r=[2,3] ; on=true ; off=false ; p=speed ; neg=-2.5e-1\n");
    let a = &s.statements[0].args;
    let names: Vec<&str> = a.iter().map(|a| a.name.name.as_str()).collect();
    assert_eq!(names, ["speed", "name", "r", "on", "off", "p", "neg"]);
    assert!(matches!(a[0].value, Value::Number(n) if n.value == 0.1));
    assert!(matches!(&a[1].value, Value::Str(s, _) if s == "a \"b\""));
    match &a[2].value {
        Value::List(items, _) => assert_eq!(items.len(), 2),
        v => panic!("{v:?}"),
    }
    assert!(matches!(a[3].value, Value::Bool(true, _)));
    assert!(matches!(a[4].value, Value::Bool(false, _)));
    assert!(matches!(&a[5].value, Value::Name(i) if i.name == "speed"));
    assert!(matches!(a[6].value, Value::Number(n) if n.value == -0.25));
    assert_eq!(
        print(&s),
        "follow | speed=0.1; name=\"a \\\"b\\\"\"; r=[2, 3]; on=true; off=false; p=speed; neg=-0.25\n"
    );
    // Nested and empty lists; a list may wrap over lines.
    let s = ok("x | l=[[1, 2], [],\n   [\"s\", true]]\ny\n");
    assert_eq!(s.statements.len(), 2);
    assert_eq!(print(&s), "x | l=[[1, 2], [], [\"s\", true]]\ny\n");
}

#[test]
fn sensor_statement_feeding_a_target() {
    let s = ok("ball_detection | out=ball\n");
    let st = &s.statements[0];
    assert_eq!(st.name.name, "ball_detection");
    assert!(matches!(&st.args[0].value, Value::Name(i) if i.name == "ball"));
}

#[test]
fn named_branch_blocks() {
    let src = "\
root_stmt
A:
    turning_toward
    looking_at

B:
    A
    pointing_at
ball_interaction | speed=0.1 ; base=1 :
    smile, while distance < 3, priority of 2
    follow | speed=speed
last
";
    let s = ok(src);
    let roots: Vec<&str> = s.statements.iter().map(|s| s.name.name.as_str()).collect();
    assert_eq!(roots, ["root_stmt", "last"]);
    let names: Vec<&str> = s.branches.iter().map(|b| b.name.name.as_str()).collect();
    assert_eq!(names, ["A", "B", "ball_interaction"]);
    assert_eq!(s.branches[1].body[0].name.name, "A");
    let bi = &s.branches[2];
    assert_eq!(bi.params.len(), 2);
    assert_eq!(bi.params[1].name.name, "base");
    assert_eq!(bi.body.len(), 2);
    assert_eq!((bi.name.span.line, bi.name.span.col), (9, 1));
    // Any consistent indentation works; tabs count as four columns.
    let t = ok("A:\n\tx\n    y\n");
    assert_eq!(t.branches[0].body.len(), 2);
    let t = ok("A:\n  x\n  y\n");
    assert_eq!(t.branches[0].body.len(), 2);
}

#[test]
fn targeting_on_a_primitive_or_a_branch() {
    let s = ok("targeting visitor: A, whenever d > 2.7\ntargeting intercept: go_toward\nA:\n    targeting stand: look_at\n");
    assert_eq!(s.statements[0].target.as_ref().unwrap().name, "visitor");
    assert_eq!(s.statements[0].name.name, "A");
    assert_eq!(s.statements[1].target.as_ref().unwrap().name, "intercept");
    assert_eq!(s.branches[0].body[0].target.as_ref().unwrap().name, "stand");
}

#[test]
fn comments_blank_lines_and_line_ends() {
    let src = "# heading\n\n   # indented comment\nx, whenever d > 1 # trailing\n\nA: # header comment\n    # inside\n    y # end\n\n# the end\n";
    let s = ok(src);
    assert_eq!(s.statements.len(), 1);
    assert_eq!(s.branches[0].body.len(), 1);
    assert_eq!(print(&s), "x, whenever d > 1.0\n\nA:\n    y\n");
    // CRLF line breaks and no final line break.
    let s = ok("x\r\nA:\r\n    y\r\n\r\nz");
    assert_eq!(print(&s), "z\nx\n\nA:\n    y\n".replace("z\nx", "x\nz"));
    // An empty script.
    assert_eq!(ok(""), Script::default());
    assert_eq!(ok("\n\n# only comments\n"), Script::default());
}

#[test]
fn condition_forms() {
    assert_eq!(shape(&cond("seen")), "seen");
    assert_eq!(shape(&cond("close(threshold=0.5)")), "close(1)");
    assert_eq!(
        shape(&cond("close(threshold=0.5, other=[1,2]; s=\"x\")")),
        "close(3)"
    );
    assert_eq!(shape(&cond("close()")), "close");
    assert_eq!(shape(&cond("d > 2.7")), "d>2.7");
    assert_eq!(shape(&cond("d <= 1")), "d<=1");
    assert_eq!(shape(&cond("d>=-1")), "d>=-1");
    assert_eq!(shape(&cond("d<1")), "d<1");
    assert_eq!(shape(&cond("d in [0.6, 2.0]")), "d in 0.6..2");
    assert_eq!(shape(&cond("d in [-1,1e1]")), "d in -1..10");
    assert_eq!(shape(&cond("true")), "true");
    assert_eq!(shape(&cond("not false")), "(not false)");
    match cond("d <= 1") {
        Cond::Cmp { op, .. } => assert_eq!(op, CmpOp::Le),
        c => panic!("{c:?}"),
    }
}

#[test]
fn condition_precedence() {
    let cases = [
        ("a or b and c", "(a or (b and c))"),
        ("a and b or c", "((a and b) or c)"),
        ("not a and b", "((not a) and b)"),
        ("not a or not b", "((not a) or (not b))"),
        ("not (a or b)", "(not (a or b))"),
        ("(a or b) and c", "((a or b) and c)"),
        ("a or b or c", "((a or b) or c)"),
        ("a and b and c", "((a and b) and c)"),
        ("a and (b and c)", "(a and (b and c))"),
        ("not not a", "(not (not a))"),
        ("((a))", "a"),
        (
            "d > 1 and d in [2, 3] or not seen",
            "((d>1 and d in 2..3) or (not seen))",
        ),
        ("T or F and F", "(T or (F and F))"),
    ];
    for (src, want) in cases {
        assert_eq!(shape(&cond(src)), want, "{src}");
    }
    // The printer puts back only the parentheses that are needed.
    let c = cond("(a and b) or (not (c or d)) and (e or f)");
    assert_eq!(
        playful::print_condition(&c),
        "a and b or not (c or d) and (e or f)"
    );
}

#[test]
fn conditions_may_wrap_inside_parentheses() {
    let s = ok("x, whenever (d > 1 and\n    d < 2)\ny\n");
    assert_eq!(s.statements.len(), 2);
}

#[test]
fn spans_of_every_node() {
    let src = "\nx, whenever d > 1\ntargeting visitor: go_toward, whenever d in [0.6,2.0] or seen, priority of 2 if not close | speed=0.5\n";
    let s = ok(src);
    let st = &s.statements[1];
    let pos = |sp: playful::Span| (sp.line, sp.col, &src[sp.start..sp.end]);
    assert_eq!(pos(st.target.as_ref().unwrap().span), (3, 11, "visitor"));
    assert_eq!(pos(st.name.span), (3, 20, "go_toward"));
    assert_eq!(pos(st.span).0, 3);
    assert_eq!(pos(st.span).1, 1);
    assert!(pos(st.span).2.starts_with("targeting visitor"));
    assert!(pos(st.span).2.ends_with("speed=0.5"));
    let Some(Cond::Or(a, b)) = &st.condition else {
        panic!()
    };
    let Cond::In {
        feature,
        lo,
        hi,
        span,
    } = &**a
    else {
        panic!()
    };
    assert_eq!(pos(feature.span), (3, 40, "d"));
    assert_eq!(pos(lo.span), (3, 46, "0.6"));
    assert_eq!(pos(hi.span), (3, 50, "2.0"));
    assert_eq!(pos(*span), (3, 45, "[0.6,2.0]"));
    assert_eq!(pos(b.span()), (3, 58, "seen"));
    let pc = &st.priority[0];
    assert_eq!(pos(pc.value.span), (3, 76, "2"));
    let Some(Cond::Not(inner, not_span)) = &pc.condition else {
        panic!()
    };
    assert_eq!(pos(*not_span), (3, 81, "not"));
    assert_eq!(pos(inner.span()), (3, 85, "close"));
    assert_eq!(pos(st.args[0].name.span), (3, 93, "speed"));
    assert_eq!(pos(st.args[0].value.span()), (3, 99, "0.5"));
    // Compound condition spans cover their operands.
    assert_eq!(
        pos(st.condition.as_ref().unwrap().span()).2,
        "d in [0.6,2.0] or seen"
    );
    let src2 = "A | k=[1, 2] :\n    x | s=\"q\"\n";
    let pos2 = |sp: playful::Span| (sp.line, sp.col, &src2[sp.start..sp.end]);
    let s = ok(src2);
    assert_eq!(pos2(s.branches[0].params[0].value.span()), (1, 7, "[1, 2]"));
    assert_eq!(
        pos2(s.branches[0].body[0].args[0].value.span()),
        (2, 11, "\"q\"")
    );
    // Columns count characters, not bytes.
    let s = ok("x | s=\"é\" ; t=1\n");
    assert_eq!(s.statements[0].args[1].name.span.col, 13);
}

#[test]
fn syntax_errors_at_the_offending_token() {
    let cases: &[(&str, (usize, usize), &str)] = &[
        ("x, whenevr d > 1\n", (1, 4), "expected `whenever`, `while` or `priority` after `,`, found `whenevr`"),
        ("x, priority of\n", (1, 15), "expected a number after `priority of`, found end of line"),
        ("x, priority 2\n", (1, 13), "expected `of` after `priority`, found number `2`"),
        ("x, whenever\n", (1, 12), "expected a condition, found end of line"),
        ("x, whenever d in [1 2]\n", (1, 21), "expected `,` between the interval bounds, found number `2`"),
        ("x, whenever d in 1\n", (1, 18), "expected `[` after `in`, found number `1`"),
        ("x, whenever (d > 1\n", (1, 13), "unclosed `(`"),
        ("x, whenever (d > 1]\n", (1, 19), "expected `)`, found `]`"),
        ("x, whenever d in [1, 2\n", (1, 18), "unclosed `[`"),
        ("x, whenever e(k=1\n", (1, 14), "unclosed `(`"),
        ("x, whenever e(k=1 y\n", (1, 19), "expected `,` or `)`, found `y`"),
        ("x, whenever d > y\n", (1, 17), "expected a number after the comparison, found `y`"),
        ("x, whenever d == 1\n", (1, 15), "expected `<`, `<=`, `>`, `>=` or `in` after a feature, found `=`"),
        ("x y\n", (1, 3), "expected `,`, `|` or end of line, found `y`"),
        ("x | a\n", (1, 6), "expected `=` after the argument name, found end of line"),
        ("x | a=1 b=2\n", (1, 9), "expected `;` or end of the arguments, found `b`"),
        ("x | a=\n", (1, 7), "expected a value (number, string, `true`, `false`, list or name), found end of line"),
        ("targeting : x\n", (1, 11), "expected a target name after `targeting`, found `:`"),
        ("targeting t x\n", (1, 13), "expected `:` after the target, found `x`"),
        ("whenever\n", (1, 1), "expected a primitive or branch name, found keyword `whenever`"),
        ("x, whenever d > 1, whenever d < 2\n", (1, 20), "a statement has at most one `whenever` condition"),
        ("  x\n", (1, 1), "unexpected indentation: only the body of a branch (`NAME:`) is indented"),
        ("A:\nx\n", (1, 1), "branch `A` has an empty body"),
        ("A: x\n", (1, 4), "expected end of line after branch header `A:`, found `x`"),
        ("A:\n    B:\n        x\n", (2, 5), "branch definitions cannot be nested"),
        ("A:\n    x\n        y\n", (3, 1), "unexpected indentation inside a branch body"),
        ("A:\n    x\n  y\n", (3, 3), "unindent does not match any outer indentation level"),
        ("x $ y\n", (1, 3), "unexpected character `$`"),
        ("x | s=\"abc\n", (1, 7), "unterminated string literal"),
        ("x | s=\"a\\qb\"\n", (1, 9), "unknown escape `\\q` in string"),
        ("x | n=2m\n", (1, 7), "invalid number `2m`"),
        ("x | n=1.2.3\n", (1, 7), "invalid number `1.2.3`"),
        ("x | n=1e999\n", (1, 7), "invalid number `1e999`"),
        ("x, whenever d != 1\n", (1, 15), "comparisons `==` and `!=` are not supported on numbers; use an interval such as `d in [a, b]`"),
        ("x -> y\n", (1, 3), "expected `,`, `|` or end of line, found `->`"),
        ("x | k=[1, 2\n", (1, 7), "unclosed `[`"),
        ("x | k=[1, 2\ny\n", (2, 1), "expected `,` or `]`, found `y`"),
    ];
    for (src, pos, msg) in cases {
        let e = err(src);
        assert_eq!(
            ((e[0].span.line, e[0].span.col), e[0].message.as_str()),
            (*pos, *msg),
            "{src:?}: {e:#?}"
        );
    }
    let e = err("whenever\n");
    assert_eq!(
        e[0].help.as_deref(),
        Some("keywords cannot be used as names")
    );
}

#[test]
fn every_syntax_error_at_once_and_no_cascade() {
    let src = "\
x, whenevr d > 1
ok_line
y, priority of
A | k= :
    inside, whenever
    still_inside
z | a=1 b=2
B:
    fine
    bad bad
";
    let e = err(src);
    let pos: Vec<(usize, usize)> = e.iter().map(|d| (d.span.line, d.span.col)).collect();
    // One error per broken line; the bad header's body is skipped, not
    // reported as an unexpected indentation.
    assert_eq!(pos, [(1, 4), (3, 15), (4, 8), (7, 9), (10, 9)], "{e:#?}");
}

#[test]
fn deep_nesting_is_an_error_not_a_crash() {
    let limit = playful::MAX_NESTING;
    for n in [limit + 1, 1000, 100_000] {
        for src in [
            format!("x, whenever {}d > 1{}\n", "(".repeat(n), ")".repeat(n)),
            format!("x, whenever {}d > 1\n", "not ".repeat(n)),
            format!("x | a={}1{}\n", "[".repeat(n), "]".repeat(n)),
            format!("x, whenever d > 1{}\n", " and d > 1".repeat(n)),
            format!("x, whenever d > 1{}\n", " or not d > 1".repeat(n)),
            format!("x, whenever close(a={}1{})\n", "[".repeat(n), "]".repeat(n)),
            format!("x, whenever {}\n", "(".repeat(n)),
        ] {
            let e = err(&src);
            assert_eq!(e.len(), 1, "{e:#?}");
            assert_eq!(
                e[0].message,
                format!("nested too deeply: more than {limit} levels")
            );
            assert_eq!(e[0].span.line, 1);
        }
    }
    // Right at the limit everything works, including checking and printing.
    let lib = playful::Library::pepper();
    for src in [
        format!(
            "waving, whenever {}d > 1{}\n",
            "(".repeat(limit - 1),
            ")".repeat(limit - 1)
        ),
        format!("waving, whenever {}d > 1\n", "not ".repeat(limit - 1)),
        format!("waving, whenever d > 1{}\n", " and d > 1".repeat(limit - 1)),
        format!("waving, whenever d > 1{}\n", " or d < 0".repeat(limit - 1)),
    ] {
        let s = ok(&src);
        let printed = print(&s);
        assert_eq!(ok(&printed), s);
        playful::check(&s, &lib).unwrap();
    }
    // One level more is too many: 100 parentheses around an atom make 101 levels.
    for src in [
        format!(
            "x, whenever {}d > 1{}\n",
            "(".repeat(limit),
            ")".repeat(limit)
        ),
        format!("x, whenever {}d > 1\n", "not ".repeat(limit)),
        format!("x, whenever d > 1{}\n", " and d > 1".repeat(limit)),
        format!(
            "x, whenever not ({}d > 1)\n",
            "d > 1 and ".repeat(limit - 2)
        ),
    ] {
        let e = err(&src);
        assert_eq!(e.len(), 1, "{e:#?}");
        assert!(e[0].message.starts_with("nested too deeply"));
    }
    // `not`, parentheses and 97 operators: 100 levels exactly.
    ok(&format!(
        "x, whenever not ({}d > 1)\n",
        "d > 1 and ".repeat(limit - 3)
    ));
    // A list nested to the limit parses (the checker rejects non-numeric lists).
    ok(&format!(
        "x | a={}1{}\n",
        "[".repeat(limit),
        "]".repeat(limit)
    ));
    let e = err(&format!(
        "x | a={}1{}\n",
        "[".repeat(limit + 1),
        "]".repeat(limit + 1)
    ));
    assert_eq!((e[0].span.line, e[0].span.col), (1, 7 + limit));
}

#[test]
fn byte_order_mark_carriage_returns_and_trailing_separators() {
    // A byte-order mark at the start is skipped; columns start after it.
    let s = ok("\u{FEFF}x, whenever d > 1\n");
    assert_eq!(s.statements[0].name.span.col, 1);
    // Anywhere else it is an unexpected character.
    let e = err("x\n\u{FEFF}y\n");
    assert_eq!((e[0].span.line, e[0].span.col), (2, 1));
    // A stray carriage return is blank space, also in indentation.
    let s = ok("A:\n\r    x\r\n    y\n");
    assert_eq!(s.branches[0].body.len(), 2);
    // No trailing separators.
    let e = err("x | a=1;\n");
    assert_eq!(e[0].message, "expected an argument name, found end of line");
    let e = err("x, whenever e(a=1,)\n");
    assert_eq!(e[0].message, "expected an argument name, found `)`");
    let e = err("x | a=[1,]\n");
    assert_eq!(
        e[0].message,
        "expected a value (number, string, `true`, `false`, list or name), found `]`"
    );
}
