//! The `Behavior` type and its `tick`: conditions compiled to straight-line
//! boolean code (holds/fails duality, constants folded), priorities to `f64`
//! locals, and each resource's winner to an `if` chain resolved at build
//! time or to a fold that reproduces the interpreter's path comparison.

use proc_macro2::{Ident, Literal as PLiteral, Span as PSpan, TokenStream};
use quote::{format_ident, quote, quote_spanned};

use super::names::Names;
use super::shapes::first_uses;
use super::Options;
use playful::ast::CmpOp;
use playful::command_of;
use playful::ir::{linear_order, Cond, Definitely, NodeId, NodeKind, Program};
use playful::library::{Library, Literal};

/// A boolean known at build time, or an expression of the tick.
#[derive(Clone)]
enum B {
    Const(bool),
    Expr(TokenStream),
}

impl B {
    fn tokens(&self) -> TokenStream {
        match self {
            B::Const(b) => quote!(#b),
            B::Expr(t) => t.clone(),
        }
    }

    fn is_false(&self) -> bool {
        matches!(self, B::Const(false))
    }
}

fn and(a: B, b: B) -> B {
    match (a, b) {
        (B::Const(false), _) | (_, B::Const(false)) => B::Const(false),
        (B::Const(true), x) | (x, B::Const(true)) => x,
        (B::Expr(a), B::Expr(b)) => B::Expr(quote!((#a && #b))),
    }
}

fn or(a: B, b: B) -> B {
    match (a, b) {
        (B::Const(true), _) | (_, B::Const(true)) => B::Const(true),
        (B::Const(false), x) | (x, B::Const(false)) => x,
        (B::Expr(a), B::Expr(b)) => B::Expr(quote!((#a || #b))),
    }
}

/// A priority known at build time, or an `f64` local of the tick.
#[derive(Clone)]
enum P {
    Const(f64),
    Var(Ident),
}

/// An `f64` literal (a leading `-` as its own token, so negative values
/// survive every token round trip).
pub(super) fn num(v: f64) -> TokenStream {
    let abs = PLiteral::f64_suffixed(v.abs());
    if v.is_sign_negative() {
        quote!(-#abs)
    } else {
        quote!(#abs)
    }
}

/// The tokens of a constant argument.
pub(super) fn literal(l: &Literal) -> TokenStream {
    match l {
        Literal::Number(v) => num(*v),
        Literal::Bool(b) => quote!(#b),
        Literal::Str(s) => {
            let s = PLiteral::string(s);
            quote!(#s)
        }
        Literal::List(v) => {
            let items = v.iter().map(|x| num(*x));
            quote!(&[#(#items),*])
        }
    }
}

/// `text` as the tail of a Rust identifier: ASCII letters, digits and `_`
/// (anything else becomes `_`), lower case.
fn snake(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect()
}

/// The doc comment beside node `n`'s locals in the tick: the statement's
/// line in the script, what it runs, its condition and its priority chain,
/// so every branch of the tick maps back to a statement.
fn node_doc(prog: &Program, n: NodeId) -> TokenStream {
    let Some(node) = prog.nodes.get(n) else {
        return quote!();
    };
    let mut text = format!(" line {}: `{}`", node.span.line, prog.describe(n));
    if let Some(p) = node.parent {
        text.push_str(&format!(" (in `{}`)", prog.describe(p)));
    }
    if let Some(c) = &node.condition {
        text.push_str(&format!(", whenever {}", prog.cond_text(c)));
    }
    let static_one = matches!(node.static_priority(), Some(v) if v == 1.0);
    if !static_one {
        for p in &node.priority {
            text.push_str(&format!(", priority of {}", p.value));
            if let Some(c) = &p.condition {
                text.push_str(&format!(" if {}", prog.cond_text(c)));
            }
        }
    }
    quote!(#[doc = #text])
}

/// `if cond { then } else ...`, chaining `else if` when `rest` is an `if`.
fn else_if(
    cond: &TokenStream,
    then: TokenStream,
    rest: &TokenStream,
    rest_is_if: bool,
) -> TokenStream {
    if rest_is_if {
        quote!(if #cond { #then } else #rest)
    } else {
        quote!(if #cond { #then } else { #rest })
    }
}

fn op_tokens(op: CmpOp) -> TokenStream {
    match op {
        CmpOp::Lt => quote!(<),
        CmpOp::Le => quote!(<=),
        CmpOp::Gt => quote!(>),
        CmpOp::Ge => quote!(>=),
    }
}

struct Gen<'a> {
    prog: &'a Program,
    names: &'a Names,
    feature_spans: Vec<PSpan>,
    eval_spans: Vec<PSpan>,
}

impl Gen<'_> {
    fn feature(&self, f: usize) -> TokenStream {
        let sp = self
            .feature_spans
            .get(f)
            .copied()
            .unwrap_or_else(PSpan::call_site);
        let name = self
            .prog
            .library
            .features
            .get(f)
            .map_or(String::new(), |d| snake(&d.name));
        let id = format_ident!("f{}_{}", f, name, span = sp);
        quote!(#id)
    }

    /// The condition definitely holds (`neg == false`) or definitely fails
    /// (`neg == true`), with the interpreter's semantics
    /// ([`Cond::definitely`]), constants folded.
    fn cond(&self, c: &Cond, neg: bool) -> B {
        c.definitely(!neg, &mut Code(self))
    }

    fn eval_call(&self, eval: usize, target: Option<usize>, args: usize) -> TokenStream {
        let lib = &self.prog.library;
        let sp = self
            .eval_spans
            .get(eval)
            .copied()
            .unwrap_or_else(PSpan::call_site);
        let m = match self.names.evaluations.get(eval) {
            Some(n) => n.ident(sp),
            None => return quote!(false),
        };
        let mut items = Vec::new();
        let targeted = lib.evaluations.get(eval).is_some_and(|e| e.targeted);
        if targeted {
            if let Some(t) = target.and_then(|t| self.names.targets.get(t)) {
                let t = t.id();
                items.push(quote!(Target::#t));
            }
        }
        if let Some(decl) = lib.evaluations.get(eval) {
            let set = self.prog.arg_sets.get(args);
            for p in &decl.params {
                let v = set
                    .and_then(|s| s.iter().find(|(n, _)| *n == p.name))
                    .map(|(_, v)| v)
                    .unwrap_or(&p.default);
                items.push(literal(v));
            }
        }
        quote_spanned!(sp=> world.#m(#(#items),*))
    }

    /// The value of motor node `n`'s command.
    fn command(&self, n: NodeId) -> TokenStream {
        let lib = &self.prog.library;
        let Some(cmd) = command_of(self.prog, n) else {
            return quote!();
        };
        let Some(decl) = lib.motors.get(cmd.motor) else {
            return quote!();
        };
        let ty = self.names.resource_types[decl.resource].id();
        let v = self.names.motors[cmd.motor].id();
        let mut fields = Vec::new();
        if decl.targeted {
            if let Some(t) = cmd.target.and_then(|t| self.names.targets.get(t)) {
                let t = t.id();
                fields.push(quote!(target: Target::#t));
            }
        }
        let set = self.prog.arg_sets.get(cmd.args);
        for (i, p) in decl.params.iter().enumerate() {
            let value = set
                .and_then(|s| s.iter().find(|(n, _)| *n == p.name))
                .map(|(_, v)| v)
                .unwrap_or(&p.default);
            let f = self.names.motor_params[cmd.motor][i].id();
            let value = literal(value);
            fields.push(quote!(#f: #value));
        }
        if fields.is_empty() {
            quote!(#ty::#v)
        } else {
            quote!(#ty::#v { #(#fields),* })
        }
    }
}

/// [`Definitely`] on code: each leaf an expression of the tick's locals.
struct Code<'g, 'a>(&'g Gen<'a>);

impl Definitely for Code<'_, '_> {
    type Out = B;

    fn constant(&mut self, b: bool) -> B {
        B::Const(b)
    }

    fn compare(&mut self, feature: usize, op: CmpOp, value: f64) -> B {
        let (f, op, v) = (self.0.feature(feature), op_tokens(op), num(value));
        B::Expr(quote!((#f #op #v)))
    }

    fn interval(&mut self, feature: usize, lo: f64, hi: f64, inside: bool) -> B {
        let (f, lo, hi) = (self.0.feature(feature), num(lo), num(hi));
        if inside {
            B::Expr(quote!((#lo <= #f && #f <= #hi)))
        } else {
            B::Expr(quote!((#f < #lo || #f > #hi)))
        }
    }

    fn evaluation(&mut self, eval: usize, target: Option<usize>, args: usize, want: bool) -> B {
        let call = self.0.eval_call(eval, target, args);
        if want {
            B::Expr(call)
        } else {
            B::Expr(quote!((!#call)))
        }
    }

    fn both(&mut self, a: B, b: impl FnOnce(&mut Self) -> B) -> B {
        if a.is_false() {
            return a;
        }
        and(a, b(self))
    }

    fn either(&mut self, a: B, b: impl FnOnce(&mut Self) -> B) -> B {
        if matches!(a, B::Const(true)) {
            return a;
        }
        or(a, b(self))
    }
}

/// The `Behavior` type for a checked program.
pub(super) fn behavior(prog: &Program, names: &Names, options: &Options) -> TokenStream {
    let lib = &prog.library;
    let (fs, es) = first_uses(prog);
    let to_span = |s: Option<playful::Span>| match s {
        Some(s) => options.span(s),
        None => PSpan::call_site(),
    };
    let g = Gen {
        prog,
        names,
        feature_spans: fs.iter().map(|s| to_span(*s)).collect(),
        eval_spans: es.iter().map(|s| to_span(*s)).collect(),
    };

    // Feature reads.
    let (used_f, _) = super::shapes::used(prog);
    let reads = used_f
        .iter()
        .enumerate()
        .filter(|(_, u)| **u)
        .map(|(f, _)| {
            let local = g.feature(f);
            let sp = g.feature_spans[f];
            let m = names.features[f].ident(sp);
            quote_spanned!(sp=> let #local: f64 = world.#m();)
        });
    let reads: Vec<TokenStream> = reads.collect();
    let trace_features: Vec<TokenStream> = used_f
        .iter()
        .enumerate()
        .filter(|(_, u)| **u)
        .map(|(f, _)| {
            let local = g.feature(f);
            quote!(tracer.feature(#f, #local);)
        })
        .collect();

    // Activations and priorities, node by node.
    let n = prog.nodes.len();
    let mut active: Vec<B> = Vec::with_capacity(n);
    let mut prio: Vec<P> = Vec::with_capacity(n);
    let mut lets: Vec<TokenStream> = Vec::new();
    for (i, node) in prog.nodes.iter().enumerate() {
        let label = snake(&prog.describe(i));
        let doc = node_doc(prog, i);
        let parent = match node.parent {
            Some(p) => active.get(p).cloned().unwrap_or(B::Const(false)),
            None => B::Const(true),
        };
        if parent.is_false() {
            active.push(B::Const(false));
            prio.push(P::Const(0.0));
            continue;
        }
        let cond = match &node.condition {
            Some(c) => g.cond(c, false),
            None => B::Const(true),
        };
        let cond_is_true = matches!(cond, B::Const(true));
        let gate = and(parent, cond);
        // The priority chain, constant clauses folded.
        let mut chain: Vec<(f64, B)> = Vec::new();
        for clause in &node.priority {
            let c = match &clause.condition {
                Some(c) => g.cond(c, false),
                None => B::Const(true),
            };
            if c.is_false() {
                continue;
            }
            let last = matches!(c, B::Const(true));
            chain.push((clause.value, c));
            if last {
                break;
            }
        }
        let static_prio = match chain.as_slice() {
            [] => Some(f64::NEG_INFINITY),
            [(v, B::Const(true))] => Some(*v),
            _ => None,
        };
        match static_prio {
            Some(v) => {
                prio.push(P::Const(v));
                if v < 0.0 || gate.is_false() {
                    active.push(B::Const(false));
                } else if cond_is_true {
                    // Same activation as the parent: a named copy, so the
                    // winner chains name the statement itself.
                    match gate {
                        B::Const(b) => active.push(B::Const(b)),
                        B::Expr(e) => {
                            let id = format_ident!("n{}_{}", i, label);
                            lets.push(quote!(#doc let #id: bool = #e;));
                            active.push(B::Expr(quote!(#id)));
                        }
                    }
                } else {
                    match gate {
                        B::Const(b) => active.push(B::Const(b)),
                        B::Expr(e) => {
                            let id = format_ident!("n{}_{}", i, label);
                            lets.push(quote!(#doc let #id: bool = #e;));
                            active.push(B::Expr(quote!(#id)));
                        }
                    }
                }
            }
            None => {
                if gate.is_false() {
                    active.push(B::Const(false));
                    prio.push(P::Const(0.0));
                    continue;
                }
                let mut value = quote!(::core::primitive::f64::NEG_INFINITY);
                let mut is_if = false;
                for (v, c) in chain.iter().rev() {
                    let v = num(*v);
                    value = match c {
                        B::Const(_) => quote!(#v),
                        B::Expr(c) => else_if(c, quote!(#v), &value, is_if),
                    };
                    is_if = matches!(c, B::Expr(_));
                }
                let p = format_ident!("p{}_{}", i, label);
                let a = format_ident!("n{}_{}", i, label);
                match gate {
                    B::Const(_) => lets.push(quote!(#doc let #p: f64 = #value;)),
                    B::Expr(e) => lets.push(quote!(
                        #doc
                        let #p: f64 = if #e { #value } else { ::core::primitive::f64::NEG_INFINITY };
                    )),
                }
                lets.push(quote!(let #a: bool = #p >= 0f64;));
                active.push(B::Expr(quote!(#a)));
                prio.push(P::Var(p));
            }
        }
    }

    // Each resource's winner.
    let mut needs_fold = false;
    let mut winners: Vec<TokenStream> = Vec::new();
    // For `tick_traced`: each resource's winning node (the same order or
    // fold, without merging equal commands).
    let mut winner_nodes: Vec<TokenStream> = Vec::new();
    for r in 0..lib.resources.len() {
        let ty = names.resource_types[r].id();
        let local = format_ident!("r{}_{}", r, snake(&lib.resources[r].name));
        let cands: Vec<NodeId> = prog
            .motor_nodes_on(r)
            .into_iter()
            .filter(|&c| !active[c].is_false())
            .collect();
        let static_paths: Option<Vec<Vec<f64>>> = cands
            .iter()
            .map(|&c| {
                prog.path(c)
                    .iter()
                    .map(|&k| match prio.get(k) {
                        Some(P::Const(v)) => Some(*v),
                        _ => None,
                    })
                    .collect()
            })
            .collect();
        // A lone candidate wins whenever it is active, whatever its priority.
        let order = if cands.len() <= 1 {
            Some((0..cands.len()).collect())
        } else {
            static_paths
                .as_ref()
                .and_then(|paths| linear_order(&cands, paths))
        };
        let wlocal = format_ident!("w{}", r);
        let wvalue = match &order {
            Some(order) => {
                let mut chain: Vec<(B, NodeId)> = Vec::new();
                for &k in order {
                    let c = cands[k];
                    chain.push((active[c].clone(), c));
                    if matches!(active[c], B::Const(true)) {
                        break;
                    }
                }
                let mut value = quote!(::core::option::Option::None);
                let mut is_if = false;
                for (b, c) in chain.iter().rev() {
                    let some = quote!(::core::option::Option::Some(#c));
                    value = match b {
                        B::Const(_) => some,
                        B::Expr(e) => else_if(e, some, &value, is_if),
                    };
                    is_if = matches!(b, B::Expr(_));
                }
                value
            }
            None => {
                let depth = cands.iter().map(|&c| prog.path(c).len()).max().unwrap_or(0);
                let picks = cands.iter().map(|&c| {
                    let mut items: Vec<TokenStream> = prog
                        .path(c)
                        .iter()
                        .map(|&k| match prio.get(k) {
                            Some(P::Const(v)) => num(*v),
                            Some(P::Var(id)) => quote!(#id),
                            None => quote!(::core::primitive::f64::NAN),
                        })
                        .collect();
                    while items.len() < depth {
                        items.push(quote!(::core::primitive::f64::NAN));
                    }
                    let pick = quote!(__playful_pick(&mut best, #c, [#(#items),*]););
                    match &active[c] {
                        B::Const(_) => pick,
                        B::Expr(e) => quote!(if #e { #pick }),
                    }
                });
                let picks: Vec<TokenStream> = picks.collect();
                quote!({
                    let mut best: ::core::option::Option<(usize, [f64; #depth])> = ::core::option::Option::None;
                    #(#picks)*
                    match best {
                        ::core::option::Option::Some((c, _)) => ::core::option::Option::Some(c),
                        ::core::option::Option::None => ::core::option::Option::None,
                    }
                })
            }
        };
        let rfield = names.resource_fields[r].id();
        winner_nodes.push(quote! {
            let #wlocal: ::core::option::Option<usize> = #wvalue;
            tracer.winner(#r, #wlocal, commands.#rfield != old.#rfield);
        });
        let value = match order {
            Some(order) => {
                // Group consecutive candidates giving the same command.
                let mut groups: Vec<(B, NodeId)> = Vec::new();
                for k in order {
                    let c = cands[k];
                    let same = groups
                        .last()
                        .is_some_and(|(_, prev)| command_of(prog, *prev) == command_of(prog, c));
                    if same {
                        if let Some((b, _)) = groups.last_mut() {
                            *b = or(b.clone(), active[c].clone());
                        }
                    } else {
                        groups.push((active[c].clone(), c));
                    }
                    if matches!(groups.last(), Some((B::Const(true), _))) {
                        break;
                    }
                }
                let mut value = quote!(::core::option::Option::None);
                let mut is_if = false;
                for (b, c) in groups.iter().rev() {
                    let cmd = g.command(*c);
                    let some = quote!(::core::option::Option::Some(#cmd));
                    value = match b {
                        B::Const(_) => some,
                        B::Expr(e) => else_if(e, some, &value, is_if),
                    };
                    is_if = matches!(b, B::Expr(_));
                }
                value
            }
            None => {
                needs_fold = true;
                let depth = cands.iter().map(|&c| prog.path(c).len()).max().unwrap_or(0);
                let best = format_ident!("b{}", r);
                let picks = cands.iter().map(|&c| {
                    let path = prog.path(c);
                    let mut items: Vec<TokenStream> = path
                        .iter()
                        .map(|&k| match prio.get(k) {
                            Some(P::Const(v)) => num(*v),
                            Some(P::Var(id)) => quote!(#id),
                            None => quote!(::core::primitive::f64::NAN),
                        })
                        .collect();
                    while items.len() < depth {
                        items.push(quote!(::core::primitive::f64::NAN));
                    }
                    let cmd = g.command(c);
                    let pick = quote!(__playful_pick(&mut #best, #cmd, [#(#items),*]););
                    match &active[c] {
                        B::Const(_) => pick,
                        B::Expr(e) => quote!(if #e { #pick }),
                    }
                });
                let picks: Vec<TokenStream> = picks.collect();
                quote!({
                    let mut #best: ::core::option::Option<(#ty, [f64; #depth])> = ::core::option::Option::None;
                    #(#picks)*
                    match #best {
                        ::core::option::Option::Some((c, _)) => ::core::option::Option::Some(c),
                        ::core::option::Option::None => ::core::option::Option::None,
                    }
                })
            }
        };
        let rdoc = format!(
            " Resource `{}`: the command of its highest-priority active statement.",
            lib.resources[r].name
        );
        winners.push(quote!(#[doc = #rdoc] let #local: ::core::option::Option<#ty> = #value;));
    }
    let rfields: Vec<Ident> = names.resource_fields.iter().map(|n| n.id()).collect();
    let rlocals: Vec<Ident> = (0..lib.resources.len())
        .map(|r| format_ident!("r{}_{}", r, snake(&lib.resources[r].name)))
        .collect();

    // Sensors: one flag per (sensor, fed target).
    let mut sensor_values = Vec::new();
    for (s, fields) in names.sensor_fields.iter().enumerate() {
        for (t, field) in fields {
            let mut b = B::Const(false);
            for (i, node) in prog.nodes.iter().enumerate() {
                if let NodeKind::Sensor { sensor, out, .. } = node.kind {
                    if sensor == s && out == *t {
                        b = or(b, active[i].clone());
                    }
                }
            }
            let f = field.id();
            let v = b.tokens();
            sensor_values.push(quote!(#f: #v));
        }
    }

    let trace_active: Vec<TokenStream> = active
        .iter()
        .enumerate()
        .map(|(i, a)| {
            let a = a.tokens();
            quote!(tracer.activation(#i, #a);)
        })
        .collect();
    let trace_names = trace_names(prog, names);
    let helpers = if needs_fold { fold_helpers() } else { quote!() };
    let doc = behavior_doc();
    // The commands of this tick against the last: shared by `tick` and
    // `tick_traced`.
    let step_diff = quote! {
        let commands = Commands { #(#rfields: #rlocals),* };
        let sensors = Sensors { #(#sensor_values),* };
        let old = self.commands;
        let mut started = Commands::NONE;
        let mut stopped = Commands::NONE;
        #(
            if commands.#rfields != old.#rfields {
                started.#rfields = commands.#rfields;
                stopped.#rfields = old.#rfields;
            }
        )*
    };
    quote! {
        #helpers
        #doc
        #[derive(::core::fmt::Debug, ::core::clone::Clone, ::core::marker::Copy, ::core::cmp::PartialEq)]
        pub struct Behavior { commands: Commands }
        impl ::core::default::Default for Behavior {
            fn default() -> Behavior { Behavior::new() }
        }
        impl Behavior {
            /// A behavior at tick 0: every resource free.
            pub const fn new() -> Behavior { Behavior { commands: Commands::NONE } }
            /// The commands of the last tick.
            pub const fn commands(&self) -> &Commands { &self.commands }
            /// Back to tick 0: every resource free, no transitions pending.
            pub fn reset(&mut self) { self.commands = Commands::NONE; }
            /// Evaluates the whole tree once against `world`: every statement
            /// is re-evaluated (fully reactive), each resource goes to its
            /// highest-priority active statement, and the commands that
            /// changed since the last tick are reported as stopped and
            /// started.
            pub fn tick<W: World + ?::core::marker::Sized>(&mut self, world: &W) -> Step {
                #(#reads)*
                #(#lets)*
                #(#winners)*
                #step_diff
                self.commands = commands;
                Step { commands, started, stopped, sensors }
            }
            /// [`Behavior::tick`], telling `tracer` what happens: the
            /// features read, every node's activation (indices into
            /// [`NODES`]), every resource's winning node and whether its
            /// command changed — the calls the reference interpreter's
            /// `tick_traced` makes. With `::playful_trace::NoTracer` (not
            /// `enabled`) it is `tick`.
            pub fn tick_traced<W: World + ?::core::marker::Sized, T: ::playful_trace::Tracer + ?::core::marker::Sized>(
                &mut self,
                world: &W,
                tracer: &mut T,
            ) -> Step {
                if !tracer.enabled() {
                    return self.tick(world);
                }
                tracer.begin();
                #(#reads)*
                #(#trace_features)*
                #(#lets)*
                #(#trace_active)*
                #(#winners)*
                #step_diff
                #(#winner_nodes)*
                self.commands = commands;
                Step { commands, started, stopped, sensors }
            }
        }
        #trace_names
    }
}

/// `TRACE_NAMES`: what a dump of the ring-buffer recorder needs to be read
/// without the script (`::playful_trace::Ring::write_csv`).
fn trace_names(prog: &Program, _names: &Names) -> TokenStream {
    let owned = playful::trace::OwnedNames::new(prog);
    owned.with(|n| {
        let features = n.features.iter();
        let resources = n.resources.iter();
        let nodes = n.nodes.iter().map(|node| {
            let name = node.name;
            let target = match node.target {
                Some(t) => quote!(::core::option::Option::Some(#t)),
                None => quote!(::core::option::Option::None),
            };
            let resource = match node.resource {
                Some(r) => quote!(::core::option::Option::Some(#r)),
                None => quote!(::core::option::Option::None),
            };
            let parent = match node.parent {
                Some(p) => quote!(::core::option::Option::Some(#p)),
                None => quote!(::core::option::Option::None),
            };
            quote!(::playful_trace::NodeName { name: #name, target: #target, resource: #resource, parent: #parent })
        });
        quote! {
            /// The names a trace dump needs (`::playful_trace::Ring::write_csv`):
            /// library features and resources, and the expanded tree.
            pub const TRACE_NAMES: ::playful_trace::Names<'static> = ::playful_trace::Names {
                features: &[#(#features),*],
                resources: &[#(#resources),*],
                nodes: &[#(#nodes),*],
            };
        }
    })
}

fn behavior_doc() -> TokenStream {
    quote! {
        /// The compiled behavior: holds the previous tick's commands (to report
        /// what started and stopped), nothing else. `const`-constructible,
        /// no heap.
    }
}

/// The interpreter's priority-path comparison, on NaN-padded arrays (NaN
/// compares as "no difference", exactly like the end of the shorter path).
fn fold_helpers() -> TokenStream {
    quote! {
        #[inline(always)]
        fn __playful_beats<const D: usize>(a: &[f64; D], b: &[f64; D]) -> bool {
            for (x, y) in a.iter().zip(b.iter()) {
                if *x > *y {
                    return true;
                }
                if *x < *y {
                    return false;
                }
            }
            false
        }
        #[inline(always)]
        fn __playful_pick<C, const D: usize>(
            best: &mut ::core::option::Option<(C, [f64; D])>,
            candidate: C,
            path: [f64; D],
        ) {
            let better = match best {
                ::core::option::Option::Some((_, b)) => __playful_beats(&path, b),
                ::core::option::Option::None => true,
            };
            if better {
                *best = ::core::option::Option::Some((candidate, path));
            }
        }
    }
}

/// The `Behavior` of a stub: commands nothing.
pub(super) fn stub_behavior(_lib: &Library, _names: &Names) -> TokenStream {
    let doc = behavior_doc();
    quote! {
        #doc
        #[derive(::core::fmt::Debug, ::core::clone::Clone, ::core::marker::Copy, ::core::cmp::PartialEq)]
        pub struct Behavior { commands: Commands }
        impl ::core::default::Default for Behavior {
            fn default() -> Behavior { Behavior::new() }
        }
        impl Behavior {
            /// A behavior at tick 0.
            pub const fn new() -> Behavior { Behavior { commands: Commands::NONE } }
            /// The commands of the last tick.
            pub const fn commands(&self) -> &Commands { &self.commands }
            /// Back to tick 0.
            pub fn reset(&mut self) { self.commands = Commands::NONE; }
            /// Commands nothing (the script failed to compile).
            pub fn tick<W: World + ?::core::marker::Sized>(&mut self, world: &W) -> Step {
                Step {
                    commands: Commands::NONE,
                    started: Commands::NONE,
                    stopped: Commands::NONE,
                    sensors: Sensors::NONE,
                }
            }
            /// Commands nothing (the script failed to compile).
            pub fn tick_traced<W: World + ?::core::marker::Sized, T: ::playful_trace::Tracer + ?::core::marker::Sized>(
                &mut self,
                world: &W,
                tracer: &mut T,
            ) -> Step {
                tracer.begin();
                self.tick(world)
            }
        }
        /// The names a trace dump needs (the script failed to compile: no nodes).
        pub const TRACE_NAMES: ::playful_trace::Names<'static> = ::playful_trace::Names {
            features: &[],
            resources: &[],
            nodes: &[],
        };
    }
}
