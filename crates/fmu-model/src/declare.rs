//! How a model declares its variables: each one once, with its name, attributes, and how to
//! read and write it in the model. Value references, get/set dispatch, modelDescription.xml
//! and the FMU's documentation all follow from the declaration.
//!
//! ```
//! # use fmu_model::Declarations;
//! struct Lag { u: f64, y: f64 }
//! let mut d = Declarations::<Lag>::new();
//! d.real("u", |m| m.u).set(|m, v| m.u = v).input().start(0.0).describe("Input");
//! d.real("y", |m| m.y).output().describe("Output, no direct feedthrough");
//! let declared = d.finish().unwrap();
//! assert_eq!(declared.variables[1].value_reference, 1);
//! ```
//!
//! `#[derive(FmuInterface)]` writes these calls for the fields of a struct; a model whose
//! variables are not plain fields (a parameter registry, values inside a nested state)
//! writes them itself in [`crate::Interface::declare`], in loops where that is shorter.
//!
//! Value references are given in declaration order from 0; [`Declarations::next_value_reference`]
//! restarts the count and [`VariableBuilder::vr`] gives one variable its own.

use std::marker::PhantomData;

use crate::model::{FmuModel, Interface, ModelResult};
use crate::variable::{
    Causality, Initial, RealAttributes, Text, ValueReference, Variability, Variable, VariableType,
};

/// Reads a value of type `T` from the model.
pub type Get<M, T> = Box<dyn Fn(&M) -> T + Send + Sync>;
/// Writes a value of type `T` into the model; an `Err` refuses it (the layer then leaves
/// every value of the call as it was).
pub type Set<M, T> = Box<dyn Fn(&mut M, T) -> ModelResult<()> + Send + Sync>;

/// A Real variable that is element `index` of an array of the model's: the layer may read
/// (and, with `set`, write) a run of consecutive elements of one array as one slice copy
/// instead of one getter call per value ([`Declarations::real_element`]).
pub struct RealElement<M> {
    /// The array, read.
    pub get: fn(&M) -> &[f64],
    /// The array, written: `None` for a read-only variable or one with its own setter.
    pub set: Option<fn(&mut M) -> &mut [f64]>,
    /// The variable's position in the array.
    pub index: usize,
}

impl<M> Clone for RealElement<M> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<M> Copy for RealElement<M> {}

/// How the layer reads and writes one variable.
pub enum Access<M> {
    Real(Get<M, f64>, Option<Set<M, f64>>),
    Integer(Get<M, i32>, Option<Set<M, i32>>),
    Boolean(Get<M, bool>, Option<Set<M, bool>>),
    String(Get<M, String>, Option<Set<M, String>>),
}

/// A value type of FMI 2.0: `f64` (Real), `i32` (Integer), `bool` (Boolean), `String`.
pub trait Value: Sized + 'static {
    /// The type with no attributes set.
    fn empty_type() -> VariableType;
    fn set_start(kind: &mut VariableType, start: Self);
    fn access<M>(get: Get<M, Self>, set: Option<Set<M, Self>>) -> Access<M>;
    /// Gives `access` (of this type) its setter.
    fn give_setter<M>(access: &mut Access<M>, set: Set<M, Self>);
    /// The getter of `access`, if it is of this type.
    fn getter<M>(access: &Access<M>) -> Option<&Get<M, Self>>;
    /// The setter of `access`, if it is of this type and settable.
    fn setter<M>(access: &Access<M>) -> Option<&Set<M, Self>>;
}

impl Value for f64 {
    fn empty_type() -> VariableType {
        VariableType::Real(RealAttributes::default())
    }
    fn set_start(kind: &mut VariableType, start: Self) {
        if let VariableType::Real(a) = kind {
            a.start = Some(start);
        }
    }
    fn access<M>(get: Get<M, Self>, set: Option<Set<M, Self>>) -> Access<M> {
        Access::Real(get, set)
    }
    fn give_setter<M>(access: &mut Access<M>, set: Set<M, Self>) {
        if let Access::Real(_, slot) = access {
            *slot = Some(set);
        }
    }
    fn getter<M>(access: &Access<M>) -> Option<&Get<M, Self>> {
        match access {
            Access::Real(get, _) => Some(get),
            _ => None,
        }
    }
    fn setter<M>(access: &Access<M>) -> Option<&Set<M, Self>> {
        match access {
            Access::Real(_, set) => set.as_ref(),
            _ => None,
        }
    }
}

impl Value for i32 {
    fn empty_type() -> VariableType {
        VariableType::Integer { start: None, min: None, max: None }
    }
    fn set_start(kind: &mut VariableType, start: Self) {
        if let VariableType::Integer { start: s, .. } = kind {
            *s = Some(start);
        }
    }
    fn access<M>(get: Get<M, Self>, set: Option<Set<M, Self>>) -> Access<M> {
        Access::Integer(get, set)
    }
    fn give_setter<M>(access: &mut Access<M>, set: Set<M, Self>) {
        if let Access::Integer(_, slot) = access {
            *slot = Some(set);
        }
    }
    fn getter<M>(access: &Access<M>) -> Option<&Get<M, Self>> {
        match access {
            Access::Integer(get, _) => Some(get),
            _ => None,
        }
    }
    fn setter<M>(access: &Access<M>) -> Option<&Set<M, Self>> {
        match access {
            Access::Integer(_, set) => set.as_ref(),
            _ => None,
        }
    }
}

impl Value for bool {
    fn empty_type() -> VariableType {
        VariableType::Boolean { start: None }
    }
    fn set_start(kind: &mut VariableType, start: Self) {
        if let VariableType::Boolean { start: s } = kind {
            *s = Some(start);
        }
    }
    fn access<M>(get: Get<M, Self>, set: Option<Set<M, Self>>) -> Access<M> {
        Access::Boolean(get, set)
    }
    fn give_setter<M>(access: &mut Access<M>, set: Set<M, Self>) {
        if let Access::Boolean(_, slot) = access {
            *slot = Some(set);
        }
    }
    fn getter<M>(access: &Access<M>) -> Option<&Get<M, Self>> {
        match access {
            Access::Boolean(get, _) => Some(get),
            _ => None,
        }
    }
    fn setter<M>(access: &Access<M>) -> Option<&Set<M, Self>> {
        match access {
            Access::Boolean(_, set) => set.as_ref(),
            _ => None,
        }
    }
}

impl Value for String {
    fn empty_type() -> VariableType {
        VariableType::String { start: None }
    }
    fn set_start(kind: &mut VariableType, start: Self) {
        if let VariableType::String { start: s } = kind {
            *s = Some(start);
        }
    }
    fn access<M>(get: Get<M, Self>, set: Option<Set<M, Self>>) -> Access<M> {
        Access::String(get, set)
    }
    fn give_setter<M>(access: &mut Access<M>, set: Set<M, Self>) {
        if let Access::String(_, slot) = access {
            *slot = Some(set);
        }
    }
    fn getter<M>(access: &Access<M>) -> Option<&Get<M, Self>> {
        match access {
            Access::String(get, _) => Some(get),
            _ => None,
        }
    }
    fn setter<M>(access: &Access<M>) -> Option<&Set<M, Self>> {
        match access {
            Access::String(_, set) => set.as_ref(),
            _ => None,
        }
    }
}

/// A text attribute that may be absent: `"m"`, `Some("deg")`, `None`.
pub trait OptionalText {
    fn into_text(self) -> Option<Text>;
}

impl OptionalText for &'static str {
    fn into_text(self) -> Option<Text> {
        Some(self.into())
    }
}

impl OptionalText for String {
    fn into_text(self) -> Option<Text> {
        Some(self.into())
    }
}

impl OptionalText for Option<&'static str> {
    fn into_text(self) -> Option<Text> {
        self.map(Text::from)
    }
}

/// A declaration the standard or the layer cannot take.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum DeclarationError {
    #[error("variable name {0:?} is declared twice")]
    DuplicateName(String),
    #[error("value reference {vr} is declared twice ({first:?} and {second:?})")]
    DuplicateValueReference { vr: ValueReference, first: String, second: String },
    #[error("{0:?} is an input or a parameter but was declared without a setter (`.set`)")]
    NoSetter(String),
    #[error("{variable:?} depends on {dependency:?}, which is not declared")]
    UnknownDependency { variable: String, dependency: String },
    #[error(
        "{0} continuous states declared, more than the {MAX_CONTINUOUS_STATES} this layer takes"
    )]
    TooManyStates(usize),
    #[error("continuous states are declared twice")]
    StatesDeclaredTwice,
}

/// The most continuous states a model may declare (the state variables' getters read the
/// state vector into a stack buffer of this size: no allocation on fmi2GetReal).
pub const MAX_CONTINUOUS_STATES: usize = 64;

/// One continuous state of a Model Exchange model ([`Declarations::continuous_states`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ContinuousState {
    /// The state variable's name; its derivative is named `der(<name>)`.
    pub name: String,
    /// Unit of the state and of its derivative, names of [`crate::units::UNITS`].
    pub unit: &'static str,
    pub derivative_unit: &'static str,
    /// The state's order of magnitude (fmi2GetNominalsOfContinuousStates, attribute
    /// `nominal`): an integrator's absolute tolerance is its relative one times this.
    pub nominal: f64,
    pub description: String,
    /// The names of the states and inputs its derivative depends on (ModelStructure
    /// Derivatives / ContinuousStateDerivative `dependencies`); `None`: on every known.
    pub dependencies: Option<Vec<String>>,
}

/// A state with the names its derivative depends on.
impl<N: Into<String>, D: Into<String>> From<(N, &'static str, &'static str, f64, D, Vec<String>)>
    for ContinuousState
{
    fn from(
        (name, unit, derivative_unit, nominal, description, dependencies): (
            N,
            &'static str,
            &'static str,
            f64,
            D,
            Vec<String>,
        ),
    ) -> Self {
        let mut state = ContinuousState::from((name, unit, derivative_unit, nominal, description));
        state.dependencies = Some(dependencies);
        state
    }
}

/// The declarations of model `M`, in order.
pub struct Declarations<M> {
    variables: Vec<Variable>,
    access: Vec<Access<M>>,
    may_refuse: Vec<bool>,
    elements: Vec<Option<RealElement<M>>>,
    /// Dependencies by name, resolved into value references by [`Declarations::finish`].
    dependencies: Vec<Option<Vec<String>>>,
    next_value_reference: ValueReference,
    /// How many continuous states were declared, if [`Declarations::continuous_states`] was
    /// called; a second call is an error.
    states: Option<Result<usize, DeclarationError>>,
}

/// The finished declaration: every variable and, at the same index, how to access it.
pub struct Declared<M> {
    pub variables: Vec<Variable>,
    pub access: Vec<Access<M>>,
    /// Whether the setter at the same index may refuse a value ([`VariableBuilder::try_set`]);
    /// a [`VariableBuilder::set`] setter never does. The export layer keeps the previous
    /// values of a batch, to set them back, only when the batch has such a setter.
    pub may_refuse: Vec<bool>,
    /// For a variable declared with [`Declarations::real_element`], where it lives.
    pub elements: Vec<Option<RealElement<M>>>,
}

impl<M: 'static> Default for Declarations<M> {
    fn default() -> Self {
        Self::new()
    }
}

impl<M: 'static> Declarations<M> {
    pub fn new() -> Self {
        Declarations {
            variables: Vec::new(),
            access: Vec::new(),
            may_refuse: Vec::new(),
            elements: Vec::new(),
            dependencies: Vec::new(),
            next_value_reference: 0,
            states: None,
        }
    }

    /// The variables declared after this call are numbered from `vr` on.
    pub fn next_value_reference(&mut self, vr: ValueReference) -> &mut Self {
        self.next_value_reference = vr;
        self
    }

    /// A variable of type `T` named `name`, read by `get`; local until said otherwise, and
    /// read-only until [`VariableBuilder::set`] says how to write it.
    pub fn variable<T: Value>(
        &mut self,
        name: impl Into<String>,
        get: impl Fn(&M) -> T + Send + Sync + 'static,
    ) -> VariableBuilder<'_, M, T> {
        let vr = self.next_value_reference;
        self.next_value_reference = vr.wrapping_add(1);
        self.variables.push(Variable::new(name.into(), vr, T::empty_type()));
        self.access.push(T::access(Box::new(get), None));
        self.may_refuse.push(false);
        self.elements.push(None);
        self.dependencies.push(None);
        VariableBuilder { index: self.variables.len() - 1, declarations: self, value: PhantomData }
    }

    pub fn real(
        &mut self,
        name: impl Into<String>,
        get: impl Fn(&M) -> f64 + Send + Sync + 'static,
    ) -> VariableBuilder<'_, M, f64> {
        self.variable(name, get)
    }

    /// A Real that is element `index` of the array `array` gives (read-only until
    /// [`VariableBuilder::set_element`] or [`VariableBuilder::set`]); reading it reads
    /// `array(model)[index]`. Consecutive value references in the same array are read and
    /// written by the layer as one slice.
    pub fn real_element(
        &mut self,
        name: impl Into<String>,
        array: fn(&M) -> &[f64],
        index: usize,
    ) -> VariableBuilder<'_, M, f64> {
        let builder = self.variable(name, move |m: &M| array(m)[index]);
        let element = RealElement { get: array, set: None, index };
        builder.declarations.elements[builder.index] = Some(element);
        builder
    }

    pub fn integer(
        &mut self,
        name: impl Into<String>,
        get: impl Fn(&M) -> i32 + Send + Sync + 'static,
    ) -> VariableBuilder<'_, M, i32> {
        self.variable(name, get)
    }

    pub fn boolean(
        &mut self,
        name: impl Into<String>,
        get: impl Fn(&M) -> bool + Send + Sync + 'static,
    ) -> VariableBuilder<'_, M, bool> {
        self.variable(name, get)
    }

    pub fn string(
        &mut self,
        name: impl Into<String>,
        get: impl Fn(&M) -> String + Send + Sync + 'static,
    ) -> VariableBuilder<'_, M, String> {
        self.variable(name, get)
    }

    /// Checks names and value references for duplicates and resolves the dependencies.
    pub fn finish(self) -> Result<Declared<M>, DeclarationError> {
        if let Some(Err(error)) = self.states {
            return Err(error);
        }
        let mut variables = self.variables;
        let mut by_name = std::collections::HashMap::new();
        let mut by_vr = std::collections::HashMap::new();
        for (i, variable) in variables.iter().enumerate() {
            if by_name.insert(variable.name.clone(), variable.value_reference).is_some() {
                return Err(DeclarationError::DuplicateName(variable.name.clone()));
            }
            if let Some(first) = by_vr.insert(variable.value_reference, i) {
                return Err(DeclarationError::DuplicateValueReference {
                    vr: variable.value_reference,
                    first: variables[first].name.clone(),
                    second: variable.name.clone(),
                });
            }
        }
        for (variable, access) in variables.iter().zip(&self.access) {
            let settable = match access {
                Access::Real(_, set) => set.is_some(),
                Access::Integer(_, set) => set.is_some(),
                Access::Boolean(_, set) => set.is_some(),
                Access::String(_, set) => set.is_some(),
            };
            let set_by_importer =
                matches!(variable.causality, Causality::Input | Causality::Parameter);
            if set_by_importer && !settable {
                return Err(DeclarationError::NoSetter(variable.name.clone()));
            }
        }
        for (variable, names) in variables.iter_mut().zip(self.dependencies) {
            let Some(names) = names else { continue };
            let mut vrs = Vec::with_capacity(names.len());
            for name in names {
                match by_name.get(&name) {
                    Some(&vr) => vrs.push(vr),
                    None => {
                        return Err(DeclarationError::UnknownDependency {
                            variable: variable.name.clone(),
                            dependency: name,
                        });
                    }
                }
            }
            variable.dependencies = Some(vrs);
        }
        let (access, may_refuse, elements) = (self.access, self.may_refuse, self.elements);
        Ok(Declared { variables, access, may_refuse, elements })
    }
}

/// A state as (name, unit, derivative's unit, nominal, description), as a domain crate
/// that knows nothing of FMI can list them.
impl<N: Into<String>, D: Into<String>> From<(N, &'static str, &'static str, f64, D)>
    for ContinuousState
{
    fn from(
        (name, unit, derivative_unit, nominal, description): (
            N,
            &'static str,
            &'static str,
            f64,
            D,
        ),
    ) -> Self {
        ContinuousState {
            name: name.into(),
            unit,
            derivative_unit,
            nominal,
            description: description.into(),
            dependencies: None,
        }
    }
}

impl<M: FmuModel> Declarations<M> {
    /// The model's continuous states, which make it a Model Exchange FMU too (FMI 2.0
    /// chapter 3): for each one a local continuous Real variable (`initial="calculated"`,
    /// its start follows from the parameters) and its derivative `der(<name>)` (local, with
    /// `derivative` naming the state), read through [`FmuModel::continuous_states`] and
    /// [`FmuModel::derivatives`]. Call once, with the states in the order of the model's
    /// state vector.
    pub fn continuous_states<S: Into<ContinuousState>>(
        &mut self,
        states: impl IntoIterator<Item = S>,
    ) {
        let states: Vec<ContinuousState> = states.into_iter().map(Into::into).collect();
        let n = states.len();
        self.states = Some(match (&self.states, n) {
            (Some(_), _) => Err(DeclarationError::StatesDeclaredTwice),
            (None, n) if n > MAX_CONTINUOUS_STATES => Err(DeclarationError::TooManyStates(n)),
            (None, n) => Ok(n),
        });
        if n > MAX_CONTINUOUS_STATES {
            return;
        }
        let mut state_vrs = Vec::with_capacity(n);
        for (i, state) in states.iter().enumerate() {
            let get = move |m: &M| {
                let mut x = [0.0; MAX_CONTINUOUS_STATES];
                m.continuous_states(&mut x[..n]);
                x[i]
            };
            let builder = self.real(state.name.clone(), get).local().unit(state.unit);
            let vr = builder.declarations.variables[builder.index].value_reference;
            builder.nominal(state.nominal).describe(state.description.clone());
            state_vrs.push(vr);
        }
        for (i, state) in states.iter().enumerate() {
            let get = move |m: &M| {
                let mut dx = [0.0; MAX_CONTINUOUS_STATES];
                m.derivatives(&mut dx[..n]);
                dx[i]
            };
            let mut builder =
                self.real(format!("der({})", state.name), get).local().unit(state.derivative_unit);
            builder.variable().derivative_of = Some(state_vrs[i]);
            let builder = match &state.dependencies {
                Some(names) => builder.depends_on(names.clone()),
                None => builder,
            };
            builder.describe(format!("Time derivative of {}", state.name));
        }
    }
}

impl<M: Interface> Declared<M> {
    /// The declaration of model `M`.
    pub fn of() -> Result<Declared<M>, DeclarationError> {
        let mut declarations = Declarations::new();
        M::declare(&mut declarations);
        declarations.finish()
    }
}

/// The declaration of the variable just added: its attributes and how it is set.
pub struct VariableBuilder<'d, M, T> {
    declarations: &'d mut Declarations<M>,
    index: usize,
    value: PhantomData<T>,
}

impl<M: 'static, T: Value> VariableBuilder<'_, M, T> {
    fn variable(&mut self) -> &mut Variable {
        &mut self.declarations.variables[self.index]
    }

    /// How the importer's value is written into the model; it never refuses.
    pub fn set(self, set: impl Fn(&mut M, T) + Send + Sync + 'static) -> Self {
        let set = move |m: &mut M, v| {
            set(m, v);
            Ok(())
        };
        self.give_setter(Box::new(set), false)
    }

    /// [`VariableBuilder::set`] for a model that may refuse a value it alone can judge.
    pub fn try_set(
        self,
        set: impl Fn(&mut M, T) -> ModelResult<()> + Send + Sync + 'static,
    ) -> Self {
        self.give_setter(Box::new(set), true)
    }

    fn give_setter(self, set: Set<M, T>, may_refuse: bool) -> Self {
        T::give_setter(&mut self.declarations.access[self.index], set);
        self.declarations.may_refuse[self.index] = may_refuse;
        // A setter of its own: the layer writes through it, not into the array.
        if let Some(element) = &mut self.declarations.elements[self.index] {
            element.set = None;
        }
        self
    }

    pub fn describe(mut self, description: impl Into<String>) -> Self {
        self.variable().description = description.into();
        self
    }

    /// This variable's own value reference; the ones after it follow on from it.
    pub fn vr(mut self, vr: ValueReference) -> Self {
        self.variable().value_reference = vr;
        self.declarations.next_value_reference = vr.wrapping_add(1);
        self
    }

    /// causality="input" (continuous for Real, discrete otherwise); needs a start value.
    pub fn input(mut self) -> Self {
        let v = self.variable();
        v.causality = Causality::Input;
        v.variability = v.base_type().natural_variability();
        v.initial = None;
        self
    }

    /// causality="output", initial="calculated", no direct feedthrough until
    /// [`VariableBuilder::depends_on`] says otherwise.
    pub fn output(mut self) -> Self {
        let v = self.variable();
        v.causality = Causality::Output;
        v.variability = v.base_type().natural_variability();
        v.initial = Some(Initial::Calculated);
        self.declarations.dependencies[self.index] = Some(Vec::new());
        self
    }

    /// causality="parameter", variability="fixed", initial="exact" (needs a start value).
    pub fn parameter(mut self) -> Self {
        let v = self.variable();
        v.causality = Causality::Parameter;
        v.variability = Variability::Fixed;
        v.initial = Some(Initial::Exact);
        self
    }

    /// causality="parameter", variability="tunable": may be set between steps.
    pub fn tunable_parameter(self) -> Self {
        self.parameter().variability(Variability::Tunable)
    }

    /// causality="local", initial="calculated".
    pub fn local(mut self) -> Self {
        let v = self.variable();
        v.causality = Causality::Local;
        v.variability = v.base_type().natural_variability();
        v.initial = Some(Initial::Calculated);
        self
    }

    pub fn variability(mut self, variability: Variability) -> Self {
        self.variable().variability = variability;
        self
    }

    pub fn initial(mut self, initial: Option<Initial>) -> Self {
        self.variable().initial = initial;
        self
    }

    pub fn start(mut self, start: T) -> Self {
        T::set_start(&mut self.variable().kind, start);
        self
    }

    /// The inputs this output depends on directly, by name (ModelStructure `dependencies`).
    pub fn depends_on<S: Into<String>>(self, inputs: impl IntoIterator<Item = S>) -> Self {
        self.declarations.dependencies[self.index] =
            Some(inputs.into_iter().map(Into::into).collect());
        self
    }
}

impl<M: 'static> VariableBuilder<'_, M, f64> {
    /// The setter of a [`Declarations::real_element`]: the importer's value is written to
    /// `array(model)[index]`; it never refuses. On a variable not declared as an element it
    /// is a programming error: the declaration panics.
    pub fn set_element(self, array: fn(&mut M) -> &mut [f64]) -> Self {
        let element = self.declarations.elements[self.index]
            .expect("set_element on a variable declared with real_element");
        let index = element.index;
        let set = move |m: &mut M, v: f64| {
            array(m)[index] = v;
            Ok(())
        };
        let builder = self.give_setter(Box::new(set), false);
        let element = RealElement { set: Some(array), ..element };
        builder.declarations.elements[builder.index] = Some(element);
        builder
    }

    fn real_attributes(&mut self) -> &mut RealAttributes {
        match &mut self.variable().kind {
            VariableType::Real(attributes) => attributes,
            _ => unreachable!("a Real builder declares a Real"),
        }
    }

    /// The unit, a name of [`crate::units::UNITS`].
    pub fn unit(mut self, unit: impl OptionalText) -> Self {
        self.real_attributes().unit = unit.into_text();
        self
    }

    /// The unit and, where the catalog has one, its first display unit (`deg` for `rad`).
    pub fn unit_displayed(self, unit: &'static str) -> Self {
        let display = crate::units::unit(unit).and_then(|u| u.display_units.first());
        self.unit(unit).display_unit(display.map(|d| d.name))
    }

    /// The physical quantity; it also names the variable's SimpleType.
    pub fn quantity(mut self, quantity: impl OptionalText) -> Self {
        self.real_attributes().quantity = quantity.into_text();
        self
    }

    pub fn display_unit(mut self, display_unit: impl OptionalText) -> Self {
        self.real_attributes().display_unit = display_unit.into_text();
        self
    }

    /// Unit, quantity and display unit at once (of a signal defined elsewhere).
    pub fn physical(
        self,
        unit: impl OptionalText,
        quantity: impl OptionalText,
        display_unit: impl OptionalText,
    ) -> Self {
        self.unit(unit).quantity(quantity).display_unit(display_unit)
    }

    /// The range, inclusive; an infinite bound is left out (FMI's default).
    pub fn range(mut self, min: f64, max: f64) -> Self {
        let attributes = self.real_attributes();
        attributes.min = min.is_finite().then_some(min);
        attributes.max = max.is_finite().then_some(max);
        self
    }

    pub fn min(mut self, min: f64) -> Self {
        self.real_attributes().min = Some(min);
        self
    }

    pub fn max(mut self, max: f64) -> Self {
        self.real_attributes().max = Some(max);
        self
    }

    pub fn nominal(mut self, nominal: f64) -> Self {
        self.real_attributes().nominal = Some(nominal);
        self
    }

    /// Clamp values outside [min, max] with a warning instead of refusing them.
    pub fn saturating(mut self) -> Self {
        self.real_attributes().saturating = true;
        self
    }
}

impl<M: 'static> VariableBuilder<'_, M, i32> {
    pub fn min(mut self, min: i32) -> Self {
        if let VariableType::Integer { min: lo, .. } = &mut self.variable().kind {
            *lo = Some(min);
        }
        self
    }

    pub fn max(mut self, max: i32) -> Self {
        if let VariableType::Integer { max: hi, .. } = &mut self.variable().kind {
            *hi = Some(max);
        }
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Default)]
    struct M {
        a: f64,
        n: i32,
        flag: bool,
        text: String,
    }

    fn declared() -> Result<Declared<M>, DeclarationError> {
        let mut d = Declarations::<M>::new();
        d.real("a", |m| m.a).set(|m, v| m.a = v).input().start(1.5);
        d.next_value_reference(10);
        d.integer("n", |m| m.n).output().depends_on(["a"]);
        d.boolean("flag", |m| m.flag).set(|m, v| m.flag = v).parameter().start(true);
        d.string("text", |m| m.text.clone())
            .try_set(|m, v| {
                if v.is_empty() {
                    return Err(crate::ModelError::error("empty"));
                }
                m.text = v;
                Ok(())
            })
            .vr(3)
            .parameter()
            .start("x".to_string());
        d.finish()
    }

    #[test]
    fn value_references_follow_declaration_order_and_restarts() {
        let declared = declared().unwrap();
        let vrs: Vec<_> = declared.variables.iter().map(|v| v.value_reference).collect();
        assert_eq!(vrs, [0, 10, 11, 3]);
        assert_eq!(declared.variables[1].dependencies, Some(vec![0]));
        assert_eq!(declared.variables[0].causality, Causality::Input);
        assert_eq!(declared.variables[2].variability, Variability::Fixed);
    }

    #[test]
    fn access_reads_and_writes_the_field() {
        let declared = declared().unwrap();
        let mut m = M::default();
        match &declared.access[0] {
            Access::Real(get, Some(set)) => {
                set(&mut m, 2.5).unwrap();
                assert_eq!(get(&m), 2.5);
            }
            _ => panic!("a is a settable Real"),
        }
        assert!(matches!(&declared.access[1], Access::Integer(_, None)));
        // Only the try_set setter may refuse a value.
        assert_eq!(declared.may_refuse, [false, false, false, true]);
        match &declared.access[3] {
            Access::String(get, Some(set)) => {
                assert!(set(&mut m, String::new()).is_err());
                set(&mut m, "y".into()).unwrap();
                assert_eq!(get(&m), "y");
            }
            _ => panic!("text is a settable String"),
        }
    }

    #[test]
    fn duplicates_and_unknown_dependencies_are_refused() {
        let mut d = Declarations::<M>::new();
        d.real("a", |m| m.a);
        d.real("a", |m| m.a);
        assert_eq!(d.finish().err(), Some(DeclarationError::DuplicateName("a".into())));
        let mut d = Declarations::<M>::new();
        d.real("a", |m| m.a).vr(4);
        d.real("b", |m| m.a).vr(4);
        assert!(matches!(d.finish(), Err(DeclarationError::DuplicateValueReference { vr: 4, .. })));
        let mut d = Declarations::<M>::new();
        d.real("y", |m| m.a).output().depends_on(["nope"]);
        assert!(matches!(d.finish(), Err(DeclarationError::UnknownDependency { .. })));
    }

    #[test]
    fn an_element_reads_and_writes_its_array_and_a_setter_of_its_own_takes_it_out() {
        struct Arrays {
            v: [f64; 2],
            other: f64,
        }
        let mut d = Declarations::<Arrays>::new();
        d.real_element("v0", |m| &m.v, 0).set_element(|m| &mut m.v).input().start(0.0);
        d.real_element("v1", |m| &m.v, 1).set(|m, x| m.other = x).input().start(0.0);
        let declared = d.finish().unwrap();
        let mut m = Arrays { v: [1.5, -2.0], other: 0.0 };
        let (Access::Real(get0, Some(set0)), Access::Real(get1, Some(set1))) =
            (&declared.access[0], &declared.access[1])
        else {
            panic!("two settable Reals");
        };
        assert_eq!((get0(&m), get1(&m)), (1.5, -2.0));
        set0(&mut m, 4.0).unwrap();
        set1(&mut m, 7.0).unwrap();
        assert_eq!((m.v, m.other), ([4.0, -2.0], 7.0), "v1's own setter, not the array");
        let [e0, e1] = [declared.elements[0].unwrap(), declared.elements[1].unwrap()];
        assert_eq!((e0.index, e1.index), (0, 1));
        assert!(e0.set.is_some() && e1.set.is_none(), "the layer writes v1 through its setter");
        assert_eq!((e0.get)(&m), &[4.0, -2.0]);
    }
}
