//! The module's types, which depend on the library alone (so a real module
//! and its stub share them): `Target`, one enum of primitives per resource,
//! `Commands`, `Sensors`, `Step`, the `Node` table and the `World` trait.

use proc_macro2::{Span as PSpan, TokenStream};
use quote::{quote, quote_spanned};

use super::names::Names;
use super::Options;
use playful::ir::{NodeKind, Program};
use playful::library::{Library, Literal, ParamDecl};
use playful::Span;

fn doc(text: &Option<String>, fallback: String) -> TokenStream {
    let text = match text {
        Some(t) => format!(" {t}"),
        None => format!(" {fallback}"),
    };
    quote!(#[doc = #text])
}

/// The Rust type of a parameter in a primitive's variant.
pub(super) fn field_type(l: &Literal) -> TokenStream {
    match l {
        Literal::Number(_) => quote!(f64),
        Literal::Bool(_) => quote!(bool),
        Literal::Str(_) => quote!(&'static str),
        Literal::List(_) => quote!(&'static [f64]),
    }
}

/// The Rust type of an evaluation method's parameter.
fn arg_type(l: &Literal) -> TokenStream {
    match l {
        Literal::Number(_) => quote!(f64),
        Literal::Bool(_) => quote!(bool),
        Literal::Str(_) => quote!(&str),
        Literal::List(_) => quote!(&[f64]),
    }
}

/// `Target`, the resource enums, `Commands`, `Sensors` and `Step`.
pub(super) fn library_items(lib: &Library, names: &Names) -> TokenStream {
    let variants: Vec<_> = names.targets.iter().map(|n| n.id()).collect();
    let target_docs = lib
        .targets
        .iter()
        .map(|t| doc(&t.doc, format!("The target `{}`.", t.name)));
    let target_names = lib.targets.iter().map(|t| t.name.as_str());
    let indices = 0..variants.len();
    let ntargets = variants.len();

    let mut resource_enums = Vec::new();
    for (r, res) in lib.resources.iter().enumerate() {
        let ty = names.resource_types[r].id();
        let rdoc = format!(
            " The primitives of resource `{}`{}.",
            res.name,
            res.doc
                .as_ref()
                .map(|d| format!(" ({d})"))
                .unwrap_or_default()
        );
        let mut vars = Vec::new();
        let mut name_arms = Vec::new();
        let mut target_arms = Vec::new();
        for (m, decl) in lib.motors_on(r) {
            let v = names.motors[m].id();
            let vdoc = doc(&decl.doc, format!("The primitive `{}`.", decl.name));
            let fields: Vec<_> = names.motor_params[m].iter().map(|n| n.id()).collect();
            let types = decl.params.iter().map(|p| field_type(&p.default));
            let pname = decl.name.as_str();
            if decl.targeted {
                vars.push(quote!(#vdoc #v { target: Target, #(#fields: #types),* }));
                name_arms.push(quote!(#ty::#v { .. } => #pname));
                target_arms
                    .push(quote!(#ty::#v { target, .. } => ::core::option::Option::Some(target)));
            } else if decl.params.is_empty() {
                vars.push(quote!(#vdoc #v));
                name_arms.push(quote!(#ty::#v => #pname));
                target_arms.push(quote!(#ty::#v => ::core::option::Option::None));
            } else {
                vars.push(quote!(#vdoc #v { #(#fields: #types),* }));
                name_arms.push(quote!(#ty::#v { .. } => #pname));
                target_arms.push(quote!(#ty::#v { .. } => ::core::option::Option::None));
            }
        }
        resource_enums.push(quote! {
            #[doc = #rdoc]
            #[derive(::core::fmt::Debug, ::core::clone::Clone, ::core::marker::Copy, ::core::cmp::PartialEq)]
            pub enum #ty { #(#vars),* }
            impl #ty {
                /// The primitive's name in the library.
                pub const fn name(&self) -> &'static str { match *self { #(#name_arms),* } }
                /// The target the primitive is associated with, for targeted primitives.
                pub const fn target(&self) -> ::core::option::Option<Target> {
                    match *self { #(#target_arms),* }
                }
            }
        });
    }

    let rfields: Vec<_> = names.resource_fields.iter().map(|n| n.id()).collect();
    let rtypes: Vec<_> = names.resource_types.iter().map(|n| n.id()).collect();
    let rdocs = lib
        .resources
        .iter()
        .map(|r| format!(" Resource `{}`.", r.name));

    let mut sfields = Vec::new();
    let mut sdocs = Vec::new();
    for (s, sd) in lib.sensors.iter().enumerate() {
        for (t, n) in &names.sensor_fields[s] {
            sfields.push(n.id());
            let tname = lib.targets.get(*t).map(|t| t.name.as_str()).unwrap_or("");
            sdocs.push(format!(" `{}` runs, feeding `{tname}`.", sd.name));
        }
    }

    quote! {
        /// The targets of the library: sensory items primitives are associated with.
        #[derive(::core::fmt::Debug, ::core::clone::Clone, ::core::marker::Copy, ::core::cmp::PartialEq, ::core::cmp::Eq, ::core::hash::Hash, ::core::cmp::PartialOrd, ::core::cmp::Ord)]
        pub enum Target { #(#target_docs #variants),* }
        impl Target {
            /// Every target, in library order.
            pub const ALL: [Target; #ntargets] = [#(Target::#variants),*];
            /// The target's name in the library.
            pub const fn name(self) -> &'static str { match self { #(Target::#variants => #target_names),* } }
            /// The target's position in the library (and in [`Target::ALL`]).
            pub const fn index(self) -> usize { match self { #(Target::#variants => #indices),* } }
        }
        #(#resource_enums)*
        /// One command (or none) per resource.
        #[derive(::core::fmt::Debug, ::core::clone::Clone, ::core::marker::Copy, ::core::cmp::PartialEq, ::core::default::Default)]
        pub struct Commands { #(#[doc = #rdocs] pub #rfields: ::core::option::Option<#rtypes>),* }
        impl Commands {
            /// No resource commanded.
            pub const NONE: Commands = Commands { #(#rfields: ::core::option::Option::None),* };
        }
        /// The sensor primitives running this tick, per fed target.
        #[derive(::core::fmt::Debug, ::core::clone::Clone, ::core::marker::Copy, ::core::cmp::PartialEq, ::core::cmp::Eq, ::core::default::Default)]
        pub struct Sensors { #(#[doc = #sdocs] pub #sfields: bool),* }
        impl Sensors {
            /// No sensor running.
            pub const NONE: Sensors = Sensors { #(#sfields: false),* };
        }
        /// The result of one tick.
        #[derive(::core::fmt::Debug, ::core::clone::Clone, ::core::marker::Copy, ::core::cmp::PartialEq, ::core::default::Default)]
        pub struct Step {
            /// Per resource, the winning primitive (or none).
            pub commands: Commands,
            /// Per resource, the command that started this tick (the resource's
            /// command changed and the new one is not none).
            pub started: Commands,
            /// Per resource, the command that stopped this tick (the resource's
            /// command changed and the old one was not none).
            pub stopped: Commands,
            /// The sensor primitives running this tick.
            pub sensors: Sensors,
        }
        /// One node of the expanded behavior tree, for host tools decoding traces.
        #[derive(::core::fmt::Debug, ::core::clone::Clone, ::core::marker::Copy, ::core::cmp::PartialEq, ::core::cmp::Eq)]
        pub struct Node {
            /// The primitive's (canonical) or branch's name.
            pub name: &'static str,
            /// The target in effect at the node.
            pub target: ::core::option::Option<Target>,
            /// The enclosing branch use, as an index into [`NODES`].
            pub parent: ::core::option::Option<usize>,
            /// 1-based line of the statement in the script.
            pub line: u32,
            /// 1-based column of the statement's name in the script.
            pub column: u32,
        }
    }
}

/// `NODES` for a checked program.
pub(super) fn node_table(program: &Program, names: &Names) -> TokenStream {
    let lib = &program.library;
    let rows = program.nodes.iter().map(|n| {
        let name = match n.kind {
            NodeKind::Branch(b) => program.branches.get(b).map(|x| x.name.as_str()),
            NodeKind::Motor { motor, .. } => lib.motors.get(motor).map(|m| m.name.as_str()),
            NodeKind::Sensor { sensor, .. } => lib.sensors.get(sensor).map(|s| s.name.as_str()),
        }
        .unwrap_or("");
        let target = match n.target.and_then(|t| names.targets.get(t)) {
            Some(v) => {
                let v = v.id();
                quote!(::core::option::Option::Some(Target::#v))
            }
            None => quote!(::core::option::Option::None),
        };
        let parent = match n.parent {
            Some(p) => quote!(::core::option::Option::Some(#p)),
            None => quote!(::core::option::Option::None),
        };
        let line = u32::try_from(n.span.line).unwrap_or(u32::MAX);
        let column = u32::try_from(n.span.col).unwrap_or(u32::MAX);
        quote!(Node { name: #name, target: #target, parent: #parent, line: #line, column: #column })
    });
    quote! {
        /// The expanded tree, depth-first in declaration order (branch uses
        /// are followed by their bodies).
        pub const NODES: &[Node] = &[#(#rows),*];
    }
}

/// `NODES` of a stub.
pub(super) fn empty_node_table() -> TokenStream {
    quote! {
        /// The expanded tree (empty: the script failed to compile).
        pub const NODES: &[Node] = &[];
    }
}

/// Where each feature and evaluation is first named in the script (the
/// earliest span among the program's conditions).
pub(super) fn first_uses(program: &Program) -> (Vec<Option<Span>>, Vec<Option<Span>>) {
    let lib = &program.library;
    let mut features = vec![None; lib.features.len()];
    let mut evals = vec![None; lib.evaluations.len()];
    for c in program.conditions() {
        c.for_each_name(&mut |name, span| {
            let slot = match name {
                Ok(f) => features.get_mut(f),
                Err(e) => evals.get_mut(e),
            };
            if let Some(slot) = slot {
                if slot.is_none_or(|s: Span| span.start < s.start) {
                    *slot = Some(span);
                }
            }
        });
    }
    (features, evals)
}

/// Which features and evaluations the expanded program reads.
pub(super) fn used(program: &Program) -> (Vec<bool>, Vec<bool>) {
    let lib = &program.library;
    let mut features = vec![false; lib.features.len()];
    let mut evals = vec![false; lib.evaluations.len()];
    for c in program.conditions() {
        c.for_each_feature(&mut |f| {
            if let Some(u) = features.get_mut(f) {
                *u = true;
            }
        });
        c.for_each_eval(&mut |e, _, _| {
            if let Some(u) = evals.get_mut(e) {
                *u = true;
            }
        });
    }
    (features, evals)
}

/// The `World` trait. With a program: one required method per feature and
/// evaluation it uses, each at the span of its first use. Without (a stub):
/// every library feature and evaluation, with default bodies.
pub(super) fn world_trait(
    program: Option<&Program>,
    lib: &Library,
    names: &Names,
    options: &Options,
) -> TokenStream {
    let (used_f, used_e, spans_f, spans_e) = match program {
        Some(p) => {
            let (uf, ue) = used(p);
            let (sf, se) = first_uses(p);
            (uf, ue, sf, se)
        }
        None => (
            vec![true; lib.features.len()],
            vec![true; lib.evaluations.len()],
            vec![None; lib.features.len()],
            vec![None; lib.evaluations.len()],
        ),
    };
    let stub = program.is_none();
    let span_of = |s: Option<Span>| match s {
        Some(s) => options.span(s),
        None => PSpan::call_site(),
    };
    let mut methods = Vec::new();
    for (f, decl) in lib.features.iter().enumerate() {
        if !used_f.get(f).copied().unwrap_or(false) {
            continue;
        }
        let sp = span_of(spans_f.get(f).copied().flatten());
        let m = names.features[f].ident(sp);
        let d = doc(
            &decl.doc,
            format!("The current value of feature `{}`.", decl.name),
        );
        let body = if stub {
            quote!({ ::core::primitive::f64::NAN })
        } else {
            quote_spanned!(sp=> ;)
        };
        methods.push(quote_spanned! {sp=>
            #d
            #[doc = " A NaN value makes every comparison on the feature false."]
            fn #m(&self) -> f64 #body
        });
    }
    for (e, decl) in lib.evaluations.iter().enumerate() {
        if !used_e.get(e).copied().unwrap_or(false) {
            continue;
        }
        let sp = span_of(spans_e.get(e).copied().flatten());
        let m = names.evaluations[e].ident(sp);
        let d = doc(&decl.doc, format!("The evaluation `{}`.", decl.name));
        let target = if decl.targeted {
            quote_spanned!(sp=> target: Target,)
        } else {
            quote!()
        };
        let params = params(&decl.params, &names.evaluation_params[e], sp);
        let body = if stub {
            quote!({ false })
        } else {
            quote_spanned!(sp=> ;)
        };
        methods.push(quote_spanned! {sp=>
            #d
            fn #m(&self, #target #params) -> bool #body
        });
    }
    let doc = if stub {
        " What the behavior reads from the robot's world state (stub: the script failed to compile)."
    } else {
        " What the behavior reads from the robot's world state: one method per feature and evaluation the script uses. Implement it on your robot's state."
    };
    quote! {
        #[doc = #doc]
        pub trait World { #(#methods)* }
    }
}

fn params(decls: &[ParamDecl], names: &[super::names::Name], sp: PSpan) -> TokenStream {
    let items = decls.iter().zip(names).map(|(d, n)| {
        let id = n.ident(sp);
        let ty = arg_type(&d.default);
        quote_spanned!(sp=> #id: #ty)
    });
    quote!(#(#items),*)
}
