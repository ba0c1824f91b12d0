//! `#[derive(Parameters)]`: the fields of a struct as the fields of a `fmu-params` block
//! (which the FMI glue, `fmu-src`, turns into FMU variables). The attributes are documented
//! on the `fmu_params` crate; what can be checked at compile time is
//! checked here (every field annotated or skipped, a value reference and a description for
//! each, value references distinct within the struct, known attribute names, a unit before a
//! display unit, units only on Reals, literal ranges with min ≤ max, `usize` fields with a
//! minimum ≥ 0, a literal unit that the unit grammar reads and a display unit of the same
//! dimension, every unit error of a struct at once).
use proc_macro::TokenStream;
use proc_macro2::{Span, TokenStream as Tokens};
use quote::{quote, quote_spanned};
use syn::spanned::Spanned;
use syn::{
    parse_macro_input, Attribute, Data, DeriveInput, Error, Expr, ExprLit, ExprUnary, Fields, Lit,
    LitStr, Type, UnOp,
};

#[proc_macro_derive(Parameters, attributes(fmu))]
pub fn derive_parameters(input: TokenStream) -> TokenStream {
    let input = parse_macro_input!(input as DeriveInput);
    match expand(&input) {
        Ok(t) => t.into(),
        Err(e) => {
            // the error, and an empty implementation with the value-reference constants, so
            // the compiler says only the error (not also "no function `variables`" at every use)
            let errors = e.to_compile_error();
            let fallback = fallback(&input);
            quote!(#errors #fallback).into()
        }
    }
}

/// What a struct whose derive failed still gets: `Parameters` with no fields, and the
/// `VR_*` constants of the fields whose value reference can be read.
fn fallback(input: &DeriveInput) -> Tokens {
    let ident = &input.ident;
    let krate = params_crate();
    let (imp, ty, wh) = input.generics.split_for_impl();
    let mut consts = Vec::new();
    if let Data::Struct(data) = &input.data {
        for f in &data.fields {
            if let (Some(name), Ok(Some(a))) = (&f.ident, parse_attrs(&f.attrs)) {
                if let (false, Some((vr, _))) = (a.skip, a.vr) {
                    let konst = syn::Ident::new(
                        &format!("VR_{}", name.to_string().to_uppercase()),
                        name.span(),
                    );
                    consts.push(quote!(#[allow(dead_code)] pub const #konst: u32 = #vr;));
                }
            }
        }
    }
    quote! {
        #[automatically_derived]
        impl #imp #ident #ty #wh {
            #(#consts)*
        }
        #[automatically_derived]
        impl #imp #krate::Parameters for #ident #ty #wh {
            fn fields<M: 'static>(_: &#krate::Block<M, Self>) -> ::std::vec::Vec<#krate::Field<M>> {
                ::std::vec::Vec::new()
            }
        }
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Real,
    Integer,
    /// An Integer held as `usize`.
    Index,
    Boolean,
    Text,
}

#[derive(Clone, Copy, PartialEq)]
enum Role {
    Fixed,
    Tunable,
    Input,
    Output,
    Local,
}

#[derive(Default)]
struct Attrs {
    skip: bool,
    group: bool,
    vr: Option<(u32, Span)>,
    name: Option<LitStr>,
    prefix: Option<LitStr>,
    role: Option<(Role, Span)>,
    unit: Option<LitStr>,
    display: Option<LitStr>,
    quantity: Option<LitStr>,
    min: Option<Expr>,
    max: Option<Expr>,
    stride: Option<u32>,
    len: Option<usize>,
    /// Model Exchange: a continuous state, the field whose derivative this is, and the
    /// fields a derivative or output depends on.
    state: bool,
    derivative_of: Option<syn::Ident>,
    depends_on: Option<(Vec<syn::Ident>, Span)>,
}

fn parse_attrs(attrs: &[Attribute]) -> syn::Result<Option<Attrs>> {
    let mut found = false;
    let mut a = Attrs::default();
    for attr in attrs.iter().filter(|a| a.path().is_ident("fmu")) {
        found = true;
        attr.parse_nested_meta(|meta| {
            let key = meta
                .path
                .get_ident()
                .map(|i| i.to_string())
                .unwrap_or_default();
            let role = |a: &mut Attrs, r: Role| {
                if a.role.is_some() {
                    return Err(meta.error("give one of fixed, tunable, input and output"));
                }
                a.role = Some((r, meta.path.span()));
                Ok(())
            };
            match key.as_str() {
                "skip" => a.skip = true,
                "group" => a.group = true,
                "fixed" => role(&mut a, Role::Fixed)?,
                "tunable" => role(&mut a, Role::Tunable)?,
                "input" => role(&mut a, Role::Input)?,
                "output" => role(&mut a, Role::Output)?,
                "vr" => {
                    let v: syn::LitInt = meta.value()?.parse()?;
                    a.vr = Some((v.base10_parse()?, v.span()));
                }
                "stride" => a.stride = Some(meta.value()?.parse::<syn::LitInt>()?.base10_parse()?),
                "len" => a.len = Some(meta.value()?.parse::<syn::LitInt>()?.base10_parse()?),
                "name" => a.name = Some(meta.value()?.parse()?),
                "prefix" => a.prefix = Some(meta.value()?.parse()?),
                "unit" => a.unit = Some(meta.value()?.parse()?),
                "display" => a.display = Some(meta.value()?.parse()?),
                "quantity" => a.quantity = Some(meta.value()?.parse()?),
                "min" => a.min = Some(meta.value()?.parse()?),
                "max" => a.max = Some(meta.value()?.parse()?),
                "state" => a.state = true,
                "derivative_of" => a.derivative_of = Some(meta.value()?.parse()?),
                "depends_on" => {
                    let list: syn::ExprArray = meta.value()?.parse()?;
                    let mut names = Vec::new();
                    for e in &list.elems {
                        match e {
                            Expr::Path(p) if p.path.get_ident().is_some() => {
                                names.push(p.path.get_ident().expect("an ident").clone())
                            }
                            _ => {
                                return Err(Error::new_spanned(
                                    e,
                                    "depends_on lists fields of this struct: depends_on = [x, u]",
                                ))
                            }
                        }
                    }
                    a.depends_on = Some((names, list.bracket_token.span.join()));
                }
                _ => {
                    return Err(meta.error(format!(
                        "unknown fmu attribute '{key}' (known: vr, name, fixed, tunable, input, output, unit, display, \
                         quantity, min, max, stride, len, group, prefix, skip, state, derivative_of, depends_on)"
                    )))
                }
            }
            Ok(())
        })?;
    }
    Ok(found.then_some(a))
}

/// The field's documentation: its `///` lines, joined.
/// A literal unit and display unit, read by the unit grammar the packager runs (fmu-units):
/// an expression that does not read, or a display unit of another dimension, is a compile
/// error. A bare name the grammar does not know (`furlong`) may be one of the model's own
/// units (`FmuModel::units`), which the packager checks.
fn check_units(unit: &LitStr, display: Option<&LitStr>) -> syn::Result<()> {
    let u = unit.value();
    let mut resolved = match fmu_units::resolve(&u) {
        Ok(r) => r,
        Err(_) if !u.is_empty() && u.chars().all(char::is_alphabetic) => return Ok(()),
        Err(e) => return Err(Error::new_spanned(unit, e.to_string())),
    };
    if let Some(d) = display {
        resolved
            .add_display(&d.value())
            .map_err(|e| Error::new_spanned(d, e))?;
    }
    Ok(())
}

fn doc_of(attrs: &[Attribute]) -> String {
    let mut lines = Vec::new();
    for a in attrs.iter().filter(|a| a.path().is_ident("doc")) {
        if let syn::Meta::NameValue(nv) = &a.meta {
            if let Expr::Lit(ExprLit {
                lit: Lit::Str(s), ..
            }) = &nv.value
            {
                lines.push(s.value().trim().to_string());
            }
        }
    }
    lines
        .into_iter()
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}

fn kind_of(ty: &Type) -> Option<Kind> {
    let Type::Path(p) = ty else { return None };
    let last = p.path.segments.last()?.ident.to_string();
    Some(match last.as_str() {
        "f64" => Kind::Real,
        "i32" => Kind::Integer,
        "usize" => Kind::Index,
        "bool" => Kind::Boolean,
        "String" => Kind::Text,
        _ => return None,
    })
}

/// A literal number (with an optional minus sign), to check ranges at compile time.
fn literal(e: &Expr) -> Option<f64> {
    match e {
        Expr::Lit(ExprLit {
            lit: Lit::Float(f), ..
        }) => f.base10_parse().ok(),
        Expr::Lit(ExprLit {
            lit: Lit::Int(i), ..
        }) => i.base10_parse().ok(),
        Expr::Unary(ExprUnary {
            op: UnOp::Neg(_),
            expr,
            ..
        }) => literal(expr).map(|x| -x),
        _ => None,
    }
}

/// The element type and length of `[T; N]`.
fn array_of(ty: &Type) -> Option<(&Type, usize)> {
    let Type::Array(a) = ty else { return None };
    let Expr::Lit(ExprLit {
        lit: Lit::Int(n), ..
    }) = &a.len
    else {
        return None;
    };
    Some((&a.elem, n.base10_parse().ok()?))
}

/// The path of the crate that holds `Parameters`, `Block` and `Field`: `fmu-params` when the
/// deriving crate depends on it (physics crates), else `fmu-src`'s re-export of it (models
/// that depend on the glue alone).
fn params_crate() -> Tokens {
    use proc_macro_crate::{crate_name, FoundCrate};
    let named = |n: &str| {
        let id = syn::Ident::new(n, Span::call_site());
        quote!(::#id)
    };
    match crate_name("fmu-params") {
        Ok(FoundCrate::Name(n)) => named(&n),
        // the crate's own doctests and tests reach it by name
        Ok(FoundCrate::Itself) => quote!(::fmu_params),
        Err(_) => match crate_name("fmu-src") {
            Ok(FoundCrate::Name(n)) => {
                let p = named(&n);
                quote!(#p::params)
            }
            _ => quote!(::fmu_params),
        },
    }
}

fn expand(input: &DeriveInput) -> syn::Result<Tokens> {
    let ident = &input.ident;
    let krate = params_crate();
    let Data::Struct(data) = &input.data else {
        return Err(Error::new_spanned(
            ident,
            "Parameters is derived for structs",
        ));
    };
    let Fields::Named(fields) = &data.fields else {
        return Err(Error::new_spanned(
            ident,
            "Parameters needs a struct with named fields",
        ));
    };
    let mut body = Vec::new();
    let mut consts = Vec::new();
    // (first vr, count, stride, span, field) of the scalar variables, for the overlap check
    let mut used: Vec<(u32, u32, u32, Span, String)> = Vec::new();
    // the unit errors of every field, said together
    let mut unit_errors: Vec<Error> = Vec::new();
    // (name, vr, element count, stride, is a state) of every variable field, for the
    // symbolic derivative_of and depends_on
    let mut declared: Vec<(String, u32, u32, u32, bool)> = Vec::new();
    for f in &fields.named {
        if let (Some(id), Ok(Some(a))) = (&f.ident, parse_attrs(&f.attrs)) {
            if let (false, false, Some((vr, _))) = (a.skip, a.group, a.vr) {
                let count = array_of(&f.ty).map(|(_, n)| n).or(a.len).unwrap_or(1) as u32;
                declared.push((id.to_string(), vr, count, a.stride.unwrap_or(1), a.state));
            }
        }
    }
    let find = |id: &syn::Ident| declared.iter().find(|d| id == d.0.as_str());
    for f in &fields.named {
        let fname = f.ident.as_ref().expect("named");
        let fstr = fname.to_string();
        let Some(a) = parse_attrs(&f.attrs)? else {
            return Err(Error::new_spanned(
                f,
                format!("field '{fstr}' needs #[fmu(...)] or #[fmu(skip)]"),
            ));
        };
        if a.skip {
            continue;
        }
        let Some((vr, vr_span)) = a.vr else {
            return Err(Error::new_spanned(
                f,
                format!("field '{fstr}' needs a value reference: #[fmu(vr = N, ...)]"),
            ));
        };
        let stride = a.stride.unwrap_or(1);
        if stride == 0 {
            return Err(Error::new(vr_span, "stride must be at least 1"));
        }
        // the field's value reference as a constant, so no other code repeats the number
        let konst = syn::Ident::new(&format!("VR_{}", fstr.to_uppercase()), fname.span());
        let doc = format!(
            "Value reference of `{fstr}` (its first element, for an array or a group), from the \
             base of the block that holds the struct."
        );
        consts.push(quote_spanned! {f.span()=>
            #[doc = #doc]
            pub const #konst: u32 = #vr;
        });
        let array = array_of(&f.ty);
        let (elem_ty, len) = match (array, a.len) {
            (Some((t, n)), None) => (t, Some(n)),
            (Some(_), Some(_)) => {
                return Err(Error::new_spanned(
                    &f.ty,
                    "len is for indexable types that are not arrays: an array gives its own",
                ))
            }
            (None, Some(n)) => (&f.ty, Some(n)),
            (None, None) => {
                let xyz = a.name.as_ref().is_some_and(|n| n.value().contains("{xyz}"));
                (&f.ty, xyz.then_some(3))
            }
        };
        if len.is_none() && a.stride.is_some() {
            return Err(Error::new_spanned(
                f,
                format!("'{fstr}' is a single variable: stride is for arrays"),
            ));
        }
        if let (Some(n), Some(name)) = (len, &a.name) {
            let v = name.value();
            if !v.contains("{}") && !v.contains("{xyz}") {
                return Err(Error::new_spanned(
                    name,
                    format!(
                        "'{fstr}' has {n} elements: its name needs {{}} (1-based index) or {{xyz}}"
                    ),
                ));
            }
            if v.contains("{xyz}") && n != 3 {
                return Err(Error::new_spanned(name, "{xyz} names 3 elements"));
            }
        }
        if a.group {
            for (bad, what) in [
                (a.unit.is_some(), "unit"),
                (a.display.is_some(), "display"),
                (a.min.is_some(), "min"),
                (a.max.is_some(), "max"),
                (a.role.is_some(), "fixed/tunable/input/output"),
                (a.name.is_some(), "name (a group takes prefix)"),
                (a.state, "state"),
                (a.derivative_of.is_some(), "derivative_of"),
                (a.depends_on.is_some(), "depends_on"),
            ] {
                if bad {
                    return Err(Error::new_spanned(
                        f,
                        format!("'{fstr}' is a group: {what} belongs on the group's own fields"),
                    ));
                }
            }
            // default: `field.`, or `field[{}].` for an array of blocks
            let prefix = a.prefix.as_ref().map(|p| p.value()).unwrap_or_else(|| {
                if len.is_some() {
                    format!("{fstr}[{{}}].")
                } else {
                    format!("{fstr}.")
                }
            });
            if let (Some(p), Some(_)) = (&a.prefix, len) {
                if !prefix.contains("{}") {
                    return Err(Error::new_spanned(
                        p,
                        format!(
                            "'{fstr}' is an array of blocks: its prefix needs {{}} (1-based index)"
                        ),
                    ));
                }
            }
            let ty = elem_ty;
            body.push(match len {
                None => quote_spanned! {f.span()=>
                    v.extend(<#ty as #krate::Parameters>::fields(&block.nest(
                        #prefix, #vr, |s: &Self| &s.#fname, |s: &mut Self| &mut s.#fname)));
                },
                Some(n) => quote_spanned! {f.span()=>
                    for i in 0..#n {
                        let b = block.nest(
                            &#krate::element_name(#prefix, i),
                            #vr + #stride * i as u32,
                            move |s: &Self| &s.#fname[i],
                            move |s: &mut Self| &mut s.#fname[i],
                        );
                        v.extend(<#ty as #krate::Parameters>::fields(&b));
                    }
                },
            });
            continue;
        }
        if a.prefix.is_some() {
            return Err(Error::new_spanned(
                f,
                "prefix is for groups (#[fmu(group, ...)])",
            ));
        }
        // an indexable non-array (nalgebra's vectors) holds Reals
        let indexable = array.is_none() && len.is_some();
        let Some(kind) = (if indexable {
            Some(Kind::Real)
        } else {
            kind_of(elem_ty)
        }) else {
            return Err(Error::new_spanned(
                elem_ty,
                "a variable field is f64, i32, usize, bool or String (or an array of them, or \
                 indexable with len); a struct of variables takes #[fmu(group, ...)]",
            ));
        };
        let doc = doc_of(&f.attrs);
        if doc.is_empty() {
            return Err(Error::new_spanned(
                f,
                format!("document '{fstr}' (/// …): the comment is its description"),
            ));
        }
        if let (Some(d), None) = (&a.display, &a.unit) {
            return Err(Error::new_spanned(d, "a display unit needs a unit"));
        }
        if kind != Kind::Real {
            for (bad, what) in [
                (a.unit.is_some(), "unit"),
                (a.quantity.is_some(), "quantity"),
            ] {
                if bad {
                    return Err(Error::new_spanned(
                        f,
                        format!("'{fstr}' is not a Real: it takes no {what}"),
                    ));
                }
            }
        }
        if matches!(kind, Kind::Boolean | Kind::Text) && (a.min.is_some() || a.max.is_some()) {
            return Err(Error::new_spanned(
                f,
                format!("'{fstr}' is a Boolean or String: it takes no min or max"),
            ));
        }
        if let (Some(lo), Some(max)) = (a.min.as_ref().and_then(literal), &a.max) {
            if let Some(hi) = literal(max).filter(|hi| lo > *hi) {
                return Err(Error::new_spanned(
                    max,
                    format!("max {hi} is below min {lo}"),
                ));
            }
        }
        if let Some(u) = &a.unit {
            if let Err(e) = check_units(u, a.display.as_ref()) {
                unit_errors.push(e);
            }
        }
        if kind == Kind::Index && !a.min.as_ref().and_then(literal).is_some_and(|m| m >= 0.0) {
            return Err(Error::new_spanned(
                f,
                format!("'{fstr}' is a usize: give it a literal min ≥ 0 so no negative value reaches it"),
            ));
        }
        let count = len.unwrap_or(1) as u32;
        for (v0, n0, s0, _, other) in &used {
            let mine: Vec<u32> = (0..count).map(|i| vr + stride * i).collect();
            if let Some(clash) = (0..*n0).map(|i| v0 + s0 * i).find(|x| mine.contains(x)) {
                return Err(Error::new(
                    vr_span,
                    format!("value reference {clash} of '{fstr}' is taken by '{other}'"),
                ));
            }
        }
        used.push((vr, count, stride, vr_span, fstr.clone()));
        // default: the field's name, `field[{}]` for an array
        let name = a.name.as_ref().map(|n| n.value()).unwrap_or_else(|| {
            if len.is_some() {
                format!("{fstr}[{{}}]")
            } else {
                fstr.clone()
            }
        });
        let me_role = a.state || a.derivative_of.is_some();
        let role = match a.role {
            Some((Role::Fixed | Role::Tunable | Role::Input, span)) if me_role => {
                return Err(Error::new(
                    span,
                    format!(
                        "'{fstr}' is a state or a derivative: a local (the default) or an output"
                    ),
                ));
            }
            Some((r, _)) => r,
            None if me_role => Role::Local,
            None => Role::Fixed,
        };
        if me_role && kind != Kind::Real {
            return Err(Error::new_spanned(
                f,
                format!("'{fstr}' is a state or a derivative: it must be a Real (f64)"),
            ));
        }
        let mut chain = Vec::new();
        chain.push(match role {
            Role::Fixed => quote!(.role(#krate::Role::Fixed)),
            Role::Tunable => quote!(.role(#krate::Role::Tunable)),
            Role::Input => quote!(.role(#krate::Role::Input)),
            Role::Output => quote!(.role(#krate::Role::Output)),
            Role::Local => quote!(.role(#krate::Role::Local)),
        });
        if let Some(s) = &a.derivative_of {
            if a.state {
                return Err(Error::new_spanned(
                    s,
                    format!("'{fstr}' is a state and a derivative: a second derivative is a state of its own"),
                ));
            }
            let Some(&(_, svr, scount, sstride, is_state)) = find(s) else {
                return Err(Error::new_spanned(
                    s,
                    format!(
                        "derivative_of = {s}: no field '{s}' with a value reference in this struct"
                    ),
                ));
            };
            if !is_state {
                return Err(Error::new_spanned(
                    s,
                    format!("derivative_of = {s}: '{s}' is not a state (mark it #[fmu(state)])"),
                ));
            }
            if scount != len.unwrap_or(1) as u32 {
                return Err(Error::new_spanned(
                    s,
                    format!(
                        "'{fstr}' has {} elements, its state '{s}' {scount}",
                        len.unwrap_or(1)
                    ),
                ));
            }
            chain.push(match len {
                None => quote!(.derivative_of(block.vr + #svr)),
                Some(_) => quote!(.derivative_of(block.vr + #svr + #sstride * i as u32)),
            });
        }
        if let Some((names, span)) = &a.depends_on {
            if role != Role::Output && a.derivative_of.is_none() {
                return Err(Error::new(
                    *span,
                    format!("'{fstr}': depends_on is for derivatives and outputs"),
                ));
            }
            let mut offsets = Vec::new();
            for n in names {
                let Some(&(_, v0, c0, s0, _)) = find(n) else {
                    return Err(Error::new_spanned(
                        n,
                        format!("depends_on: no field '{n}' with a value reference in this struct"),
                    ));
                };
                offsets.extend((0..c0).map(|i| v0 + s0 * i));
            }
            chain.push(quote!(.depends_on(::std::vec![#(block.vr + #offsets),*])));
        }
        match (&a.unit, &a.display) {
            (Some(u), Some(d)) => chain.push(quote!(.units(#u, #d))),
            (Some(u), None) => chain.push(quote!(.unit(#u))),
            _ => {}
        }
        if let Some(q) = &a.quantity {
            chain.push(quote!(.quantity(#q)));
        }
        if let Some(m) = &a.min {
            chain.push(quote!(.min(#krate::to_f64(#m))));
        }
        if let Some(m) = &a.max {
            chain.push(quote!(.max(#krate::to_f64(#m))));
        }
        chain.push(quote!(.describe(#doc)));
        let ctor = match (kind, matches!(role, Role::Output | Role::Local) && !a.state) {
            (Kind::Real, false) => quote!(real),
            (Kind::Integer | Kind::Index, false) => quote!(integer),
            (Kind::Boolean, false) => quote!(boolean),
            (Kind::Text, false) => quote!(string),
            (Kind::Real, true) => quote!(read_real),
            (Kind::Integer | Kind::Index, true) => quote!(read_integer),
            (Kind::Boolean, true) => quote!(read_boolean),
            (Kind::Text, true) => quote!(read_string),
        };
        let read = |place: Tokens| match kind {
            Kind::Index => quote!(#place as i32),
            Kind::Text => quote!(#place.clone()),
            _ => place,
        };
        let write = match kind {
            Kind::Index => quote!(x as usize),
            _ => quote!(x),
        };
        // no setter on outputs and locals, but on a state (set_continuous_states uses it)
        let output = matches!(role, Role::Output | Role::Local) && !a.state;
        body.push(match len {
            None => {
                let get = read(quote!(s.#fname));
                let set = (!output).then(|| quote!(, |s: &mut Self, x| s.#fname = #write));
                quote_spanned! {f.span()=>
                    v.push(block.#ctor(#vr, #name, |s: &Self| #get #set) #(#chain)*);
                }
            }
            Some(n) => {
                let get = read(quote!(s.#fname[i]));
                let set = (!output).then(|| quote!(, move |s: &mut Self, x| s.#fname[i] = #write));
                quote_spanned! {f.span()=>
                    for i in 0..#n {
                        v.push(block.#ctor(#vr + #stride * i as u32, &#krate::element_name(#name, i),
                            move |s: &Self| #get #set) #(#chain)*);
                    }
                }
            }
        });
    }
    if let Some(mut e) = unit_errors.first().cloned() {
        for o in &unit_errors[1..] {
            e.combine(o.clone());
        }
        return Err(e);
    }
    let (imp, ty, wh) = input.generics.split_for_impl();
    Ok(quote! {
        #[automatically_derived]
        impl #imp #ident #ty #wh {
            #(#consts)*
        }
        #[automatically_derived]
        impl #imp #krate::Parameters for #ident #ty #wh {
            fn fields<M: 'static>(block: &#krate::Block<M, Self>) -> ::std::vec::Vec<#krate::Field<M>> {
                let mut v = ::std::vec::Vec::new();
                #(#body)*
                v
            }
        }
    })
}
