//! `#[derive(FmuInterface)]`: implements `fmu_model::Interface` for a struct whose fields are
//! the model's variables, so that each variable is declared once, on the field it lives in.
//! The reference of the attributes is `docs/exporter.md`; in short:
//!
//! ```ignore
//! /// A first-order lag. (The struct's doc comment is the FMU's documentation.)
//! #[derive(Clone, Serialize, Deserialize, FmuInterface)]
//! #[fmu(stop_time = 10.0, step_size = 0.01, log_category(name = "logStep", description = "..."))]
//! pub struct Lag {
//!     /// Input of the lag (a field's doc comment is the variable's description)
//!     #[fmu(input, start = 0.0)]
//!     u: f64,
//!     /// Time constant
//!     #[fmu(parameter, unit = "s", quantity = "Time", min = 1e-9, start = 1.0)]
//!     tau: f64,
//!     /// Output
//!     #[fmu(output)]
//!     y: f64,
//!     /// Six commands: thruster_cmd[1] .. thruster_cmd[6]
//!     #[fmu(input, name = "thruster_cmd", unit = "1", min = -1.0, max = 1.0, start = 0.0)]
//!     commands: [f64; 6],
//!     state: Internal, // no #[fmu]: not a variable
//! }
//! ```
//!
//! A model attribute `continuous_states = <expr>` makes the model Model Exchange too: the
//! expression lists its states (`Declarations::continuous_states`), declared after the fields,
//! and the model implements `FmuModel::continuous_states`, `set_continuous_states` and
//! `derivatives`.
//!
//! Field types: `f64` (Real), `i32` (Integer), `bool` (Boolean), `String`, and arrays
//! `[T; N]` of them, declared as the variables `name[1]` .. `name[N]`. Value references
//! follow the declaration order from 0 (`vr = N` restarts the count at a field). Outputs are
//! read-only; inputs and parameters are written into the field. `Interface::at_start` is
//! the struct with every field at its `start` (or `Default::default()`).

use proc_macro::TokenStream;
use proc_macro2::{Span, TokenStream as Tokens};
use quote::quote;
use syn::spanned::Spanned;
use syn::{
    Attribute, Data, DeriveInput, Expr, ExprArray, Fields, Ident, Lit, LitStr, Type,
    parse_macro_input,
};

#[proc_macro_derive(FmuInterface, attributes(fmu))]
pub fn derive_fmu_interface(input: TokenStream) -> TokenStream {
    let input = parse_macro_input!(input as DeriveInput);
    match expand(&input) {
        Ok(tokens) => tokens.into(),
        Err(error) => error.to_compile_error().into(),
    }
}

/// The struct's `#[fmu(...)]`.
#[derive(Default)]
struct ModelAttributes {
    model_identifier: Option<LitStr>,
    model_name: Option<LitStr>,
    description: Option<LitStr>,
    start_time: Option<Expr>,
    stop_time: Option<Expr>,
    step_size: Option<Expr>,
    tolerance: Option<Expr>,
    log_categories: Vec<(LitStr, LitStr)>,
    documentation: Option<LitStr>,
    needs_resources: bool,
    sampled_by: Option<LitStr>,
    continuous_states: Option<Expr>,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Role {
    Input,
    Output,
    Parameter,
    Tunable,
    Local,
}

/// A field's `#[fmu(...)]`.
struct VariableAttributes {
    role: Role,
    name: Option<LitStr>,
    description: Option<LitStr>,
    start: Option<Expr>,
    vr: Option<Expr>,
    real: Vec<(Ident, Expr)>,
    integer: Vec<(Ident, Expr)>,
    saturating: bool,
    depends_on: Vec<LitStr>,
}

fn doc_lines(attributes: &[Attribute]) -> Vec<String> {
    attributes
        .iter()
        .filter(|a| a.path().is_ident("doc"))
        .filter_map(|a| match &a.meta {
            syn::Meta::NameValue(nv) => match &nv.value {
                Expr::Lit(syn::ExprLit { lit: Lit::Str(s), .. }) => Some(s.value()),
                _ => None,
            },
            _ => None,
        })
        .map(|line| line.strip_prefix(' ').unwrap_or(&line).to_string())
        .collect()
}

fn model_attributes(input: &DeriveInput) -> syn::Result<ModelAttributes> {
    let mut model = ModelAttributes::default();
    for attribute in input.attrs.iter().filter(|a| a.path().is_ident("fmu")) {
        attribute.parse_nested_meta(|meta| {
            let key = meta.path.get_ident().map(Ident::to_string).unwrap_or_default();
            match key.as_str() {
                "model_identifier" => model.model_identifier = Some(meta.value()?.parse()?),
                "model_name" => model.model_name = Some(meta.value()?.parse()?),
                "description" => model.description = Some(meta.value()?.parse()?),
                "documentation" => model.documentation = Some(meta.value()?.parse()?),
                "start_time" => model.start_time = Some(meta.value()?.parse()?),
                "stop_time" => model.stop_time = Some(meta.value()?.parse()?),
                "step_size" => model.step_size = Some(meta.value()?.parse()?),
                "tolerance" => model.tolerance = Some(meta.value()?.parse()?),
                "needs_resources" => model.needs_resources = true,
                "sampled_by" => model.sampled_by = Some(meta.value()?.parse()?),
                "continuous_states" => model.continuous_states = Some(meta.value()?.parse()?),
                "log_category" => {
                    let (mut name, mut description) = (None, None);
                    meta.parse_nested_meta(|inner| {
                        if inner.path.is_ident("name") {
                            name = Some(inner.value()?.parse::<LitStr>()?);
                        } else if inner.path.is_ident("description") {
                            description = Some(inner.value()?.parse::<LitStr>()?);
                        } else {
                            return Err(inner.error("expected `name` or `description`"));
                        }
                        Ok(())
                    })?;
                    match (name, description) {
                        (Some(n), Some(d)) => model.log_categories.push((n, d)),
                        _ => {
                            return Err(meta.error(
                                "log_category needs name = \"...\" and description = \"...\"",
                            ));
                        }
                    }
                }
                _ => {
                    return Err(meta.error(
                        "unknown model attribute; expected model_identifier, model_name, \
                         description, documentation, start_time, stop_time, step_size, \
                         tolerance, log_category(..), needs_resources, sampled_by or \
                         continuous_states",
                    ));
                }
            }
            Ok(())
        })?;
    }
    Ok(model)
}

fn variable_attributes(attribute: &Attribute) -> syn::Result<VariableAttributes> {
    let mut role = None;
    let mut variable = VariableAttributes {
        role: Role::Local,
        name: None,
        description: None,
        start: None,
        vr: None,
        real: Vec::new(),
        integer: Vec::new(),
        saturating: false,
        depends_on: Vec::new(),
    };
    attribute.parse_nested_meta(|meta| {
        let Some(key) = meta.path.get_ident().cloned() else {
            return Err(meta.error("expected an attribute name"));
        };
        let mut set_role = |r: Role| {
            if role.replace(r).is_some() {
                Err(meta.error("a variable has one of input, output, parameter, tunable, local"))
            } else {
                Ok(())
            }
        };
        match key.to_string().as_str() {
            "input" => set_role(Role::Input)?,
            "output" => set_role(Role::Output)?,
            "parameter" => set_role(Role::Parameter)?,
            "tunable" => set_role(Role::Tunable)?,
            "local" => set_role(Role::Local)?,
            "name" => variable.name = Some(meta.value()?.parse()?),
            "description" => variable.description = Some(meta.value()?.parse()?),
            "start" => variable.start = Some(meta.value()?.parse()?),
            "vr" => variable.vr = Some(meta.value()?.parse()?),
            "saturating" => variable.saturating = true,
            "unit" | "quantity" | "display_unit" | "nominal" => {
                variable.real.push((key, meta.value()?.parse()?));
            }
            "min" | "max" => {
                let value: Expr = meta.value()?.parse()?;
                variable.real.push((key.clone(), value.clone()));
                variable.integer.push((key, value));
            }
            "depends_on" => {
                let list: ExprArray = meta.value()?.parse()?;
                for element in list.elems {
                    match element {
                        Expr::Lit(syn::ExprLit { lit: Lit::Str(name), .. }) => {
                            variable.depends_on.push(name)
                        }
                        other => {
                            return Err(syn::Error::new(
                                other.span(),
                                "depends_on lists variable names as strings",
                            ));
                        }
                    }
                }
            }
            _ => {
                return Err(meta.error(
                    "unknown variable attribute; expected input, output, parameter, tunable, \
                     local, name, description, start, vr, unit, quantity, display_unit, min, \
                     max, nominal, saturating or depends_on",
                ));
            }
        }
        Ok(())
    })?;
    variable.role = role.ok_or_else(|| {
        syn::Error::new(
            attribute.span(),
            "say what the variable is: input, output, parameter, tunable or local",
        )
    })?;
    Ok(variable)
}

/// The value type of a field: the element type and, for an array, its length.
fn value_type(ty: &Type) -> syn::Result<(&'static str, Option<Expr>)> {
    let (element, length) = match ty {
        Type::Array(array) => (&*array.elem, Some(array.len.clone())),
        other => (other, None),
    };
    let name = match element {
        Type::Path(path) => path.path.get_ident().map(Ident::to_string).unwrap_or_default(),
        _ => String::new(),
    };
    let kind = match name.as_str() {
        "f64" => "Real",
        "i32" => "Integer",
        "bool" => "Boolean",
        "String" => "String",
        _ => {
            return Err(syn::Error::new(
                ty.span(),
                "an FMU variable is f64, i32, bool, String or an array [T; N] of them",
            ));
        }
    };
    Ok((kind, length))
}

/// The builder calls of one variable after `d.variable(name, get)`.
fn attribute_calls(
    field: &Ident,
    kind: &str,
    variable: &VariableAttributes,
    element: &Tokens,
    description: &str,
) -> syn::Result<Tokens> {
    let mut calls = Tokens::new();
    let role = match variable.role {
        Role::Input => quote!(.input()),
        Role::Output => quote!(.output()),
        Role::Parameter => quote!(.parameter()),
        Role::Tunable => quote!(.tunable_parameter()),
        Role::Local => quote!(.local()),
    };
    calls.extend(role);
    if matches!(variable.role, Role::Input | Role::Parameter | Role::Tunable) {
        calls.extend(quote!(.set(move |m: &mut Self, v| m.#field #element = v)));
    }
    if let Some(start) = &variable.start {
        calls.extend(quote!(.start(::core::convert::Into::into(#start))));
    }
    let typed = match kind {
        "Real" => &variable.real,
        "Integer" => &variable.integer,
        _ => &Vec::new(),
    };
    for (key, value) in typed {
        calls.extend(quote!(.#key(#value)));
    }
    let other_attributes = match kind {
        "Real" => false,
        "Integer" => variable.real.iter().any(|(k, _)| k != "min" && k != "max"),
        _ => !variable.real.is_empty(),
    };
    if other_attributes || (variable.saturating && kind != "Real") {
        return Err(syn::Error::new(
            field.span(),
            format!("this attribute does not apply to a {kind} variable"),
        ));
    }
    if variable.saturating {
        calls.extend(quote!(.saturating()));
    }
    if !variable.depends_on.is_empty() {
        let names = &variable.depends_on;
        calls.extend(quote!(.depends_on([#(#names),*])));
    }
    calls.extend(quote!(.describe(#description)));
    Ok(calls)
}

fn expand(input: &DeriveInput) -> syn::Result<Tokens> {
    let model = model_attributes(input)?;
    let ident = &input.ident;
    let Data::Struct(data) = &input.data else {
        return Err(syn::Error::new(input.span(), "FmuInterface is derived for a struct"));
    };
    let Fields::Named(fields) = &data.fields else {
        return Err(syn::Error::new(input.span(), "FmuInterface needs named fields"));
    };

    let mut declarations = Tokens::new();
    let mut starts = Tokens::new();
    for field in &fields.named {
        let name = field.ident.as_ref().expect("named field");
        let attributes: Vec<_> = field.attrs.iter().filter(|a| a.path().is_ident("fmu")).collect();
        let variable = match attributes.as_slice() {
            [] => {
                starts.extend(quote!(#name: ::core::default::Default::default(),));
                continue;
            }
            [one] => variable_attributes(one)?,
            [_, second, ..] => {
                return Err(syn::Error::new(second.span(), "one #[fmu(...)] per field"));
            }
        };
        let (kind, length) = value_type(&field.ty)?;
        let variable_name = variable.name.as_ref().map_or_else(|| name.to_string(), LitStr::value);
        let description = variable
            .description
            .as_ref()
            .map_or_else(|| doc_lines(&field.attrs).join(" ").trim().to_string(), LitStr::value);
        if let Some(vr) = &variable.vr {
            declarations.extend(quote!(d.next_value_reference(#vr);));
        }
        match &length {
            None => {
                let calls = attribute_calls(name, kind, &variable, &Tokens::new(), &description)?;
                let get = if kind == "String" {
                    quote!(|m: &Self| ::core::clone::Clone::clone(&m.#name))
                } else {
                    quote!(|m: &Self| m.#name)
                };
                declarations.extend(quote!(d.variable(#variable_name, #get) #calls;));
                starts.extend(match &variable.start {
                    Some(start) => quote!(#name: ::core::convert::Into::into(#start),),
                    None => quote!(#name: ::core::default::Default::default(),),
                });
            }
            Some(length) => {
                let element = quote!([i]);
                let calls = attribute_calls(name, kind, &variable, &element, &description)?;
                let get = if kind == "String" {
                    quote!(move |m: &Self| ::core::clone::Clone::clone(&m.#name[i]))
                } else {
                    quote!(move |m: &Self| m.#name[i])
                };
                declarations.extend(quote! {
                    for i in 0..#length {
                        d.variable(::std::format!("{}[{}]", #variable_name, i + 1), #get) #calls;
                    }
                });
                starts.extend(match &variable.start {
                    Some(start) => quote!(
                        #name: ::core::array::from_fn(|_| ::core::convert::Into::into(#start)),
                    ),
                    None => quote!(#name: ::core::default::Default::default(),),
                });
            }
        }
    }

    let identifier = model
        .model_identifier
        .clone()
        .unwrap_or_else(|| LitStr::new(&ident.to_string(), Span::call_site()));
    let mut info = Tokens::new();
    if let Some(name) = &model.model_name {
        info.extend(quote!(info.model_name = #name.into();));
    }
    if let Some(description) = &model.description {
        info.extend(quote!(info.description = #description.into();));
    }
    let experiment_field = |field: &str, value: &Option<Expr>| {
        let field = Ident::new(field, Span::call_site());
        value.as_ref().map(|v| quote!(info.default_experiment.#field = #v;))
    };
    info.extend(experiment_field("start_time", &model.start_time));
    info.extend(experiment_field("stop_time", &model.stop_time));
    info.extend(experiment_field("step_size", &model.step_size));
    if let Some(tolerance) = &model.tolerance {
        info.extend(quote!(info.default_experiment.tolerance = Some(#tolerance);));
    }
    for (name, description) in &model.log_categories {
        info.extend(quote!(info.log_categories.push((#name.into(), #description.into()));));
    }
    match &model.documentation {
        Some(path) => info.extend(quote!(
            info.documentation = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/", #path)).into();
        )),
        None => {
            let text = doc_lines(&input.attrs).join("\n");
            info.extend(quote!(info.documentation = #text.into();));
        }
    }
    if model.needs_resources {
        info.extend(quote!(info.needs_resources = true;));
    }
    if let Some(parameter) = &model.sampled_by {
        info.extend(quote!(info.sample_period_parameter = Some(#parameter.into());));
    }

    // After the fields: the states and their derivatives take the next value references.
    if let Some(states) = &model.continuous_states {
        declarations.extend(quote!(d.continuous_states(#states);));
    }

    let (impl_generics, type_generics, where_clause) = input.generics.split_for_impl();
    Ok(quote! {
        impl #impl_generics ::fmu_model::Interface for #ident #type_generics #where_clause {
            fn info() -> ::fmu_model::ModelInfo {
                let mut info = ::fmu_model::ModelInfo::from_package(#identifier, ::fmu_model::package!());
                #info
                info
            }

            fn declare(d: &mut ::fmu_model::Declarations<Self>) {
                #declarations
            }

            fn at_start() -> ::core::option::Option<Self> {
                ::core::option::Option::Some(Self { #starts })
            }
        }
    })
}
