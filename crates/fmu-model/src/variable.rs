//! A model's variables as FMI 2.0 declares them (spec 2.2.7, ScalarVariable).

/// An FMI value reference: the handle of a variable in `fmi2Get*`/`fmi2Set*`.
pub type ValueReference = u32;

/// Spec 2.2.7, attribute `causality`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// Spec 2.2.7, attribute `variability`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// Spec 2.2.7, attribute `initial`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The attributes of a Real variable (spec 2.2.7, element `Real`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RealAttributes {
    /// Physical quantity, e.g. `"Angle"`; also names the variable's SimpleType.
    pub quantity: Option<&'static str>,
    /// Unit, a name from [`crate::units::UNITS`], e.g. `"m/s"`.
    pub unit: Option<&'static str>,
    /// Display unit, e.g. `"deg"` for a variable in `"rad"`.
    pub display_unit: Option<&'static str>,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
    /// Values outside [min, max] are clamped with fmi2Warning instead of refused with
    /// fmi2Error (a thruster command, as a motor driver would). Not an FMI attribute: it is
    /// said in the variable's description.
    pub saturating: bool,
}

/// The type of a variable, with its type-specific attributes.
#[derive(Clone, Debug, PartialEq)]
pub enum VariableType {
    Real(RealAttributes),
    Integer {
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean {
        start: Option<bool>,
    },
    String {
        start: Option<String>,
    },
}

impl VariableType {
    /// The element name in modelDescription.xml and in log messages.
    pub fn name(&self) -> &'static str {
        match self {
            VariableType::Real(_) => "Real",
            VariableType::Integer { .. } => "Integer",
            VariableType::Boolean { .. } => "Boolean",
            VariableType::String { .. } => "String",
        }
    }
}

/// One ScalarVariable.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub value_reference: ValueReference,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` leaves the attribute out (the standard's default for the combination applies).
    pub initial: Option<Initial>,
    pub kind: VariableType,
    /// For outputs (and calculated parameters): the value references of the inputs this one
    /// depends on directly (ModelStructure `dependencies`). `Some(vec![])`: no direct
    /// feedthrough. `None`: may depend on every input (the attribute is left out).
    pub dependencies: Option<Vec<ValueReference>>,
}

impl Variable {
    fn new(
        value_reference: ValueReference,
        name: &str,
        description: &str,
        kind: VariableType,
    ) -> Self {
        Variable {
            name: name.to_string(),
            value_reference,
            description: description.to_string(),
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: None,
            kind,
            dependencies: None,
        }
    }

    /// A Real variable; causality local and variability continuous until said otherwise.
    pub fn real(value_reference: ValueReference, name: &str, description: &str) -> Self {
        Self::new(
            value_reference,
            name,
            description,
            VariableType::Real(RealAttributes::default()),
        )
    }

    pub fn integer(value_reference: ValueReference, name: &str, description: &str) -> Self {
        Self::new(
            value_reference,
            name,
            description,
            VariableType::Integer {
                start: None,
                min: None,
                max: None,
            },
        )
    }

    pub fn boolean(value_reference: ValueReference, name: &str, description: &str) -> Self {
        Self::new(
            value_reference,
            name,
            description,
            VariableType::Boolean { start: None },
        )
    }

    pub fn string(value_reference: ValueReference, name: &str, description: &str) -> Self {
        Self::new(
            value_reference,
            name,
            description,
            VariableType::String { start: None },
        )
    }

    /// causality="parameter", variability="fixed", initial="exact" (needs a start value).
    pub fn parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self.initial = Some(Initial::Exact);
        self
    }

    /// causality="parameter", variability="tunable": may be set between steps.
    pub fn tunable_parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Tunable;
        self.initial = Some(Initial::Exact);
        self
    }

    /// causality="input" (continuous for Real, discrete otherwise); needs a start value.
    pub fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self.variability = self.natural_variability();
        self.initial = None;
        self
    }

    /// causality="output", initial="calculated", no direct feedthrough until
    /// [`Variable::depends_on`] says otherwise.
    pub fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self.variability = self.natural_variability();
        self.initial = Some(Initial::Calculated);
        self.dependencies = Some(Vec::new());
        self
    }

    /// causality="local", initial="calculated".
    pub fn local(mut self) -> Self {
        self.causality = Causality::Local;
        self.variability = self.natural_variability();
        self.initial = Some(Initial::Calculated);
        self
    }

    fn natural_variability(&self) -> Variability {
        match self.kind {
            VariableType::Real(_) => Variability::Continuous,
            _ => Variability::Discrete,
        }
    }

    pub fn variability(mut self, variability: Variability) -> Self {
        self.variability = variability;
        self
    }

    /// Direct dependencies of an output on inputs (ModelStructure).
    pub fn depends_on(mut self, inputs: &[ValueReference]) -> Self {
        self.dependencies = Some(inputs.to_vec());
        self
    }

    fn real_attributes(&mut self) -> &mut RealAttributes {
        match &mut self.kind {
            VariableType::Real(attributes) => attributes,
            other => panic!(
                "variable {}: {} has no Real attributes",
                self.name,
                other.name()
            ),
        }
    }

    pub fn quantity(mut self, quantity: &'static str) -> Self {
        self.real_attributes().quantity = Some(quantity);
        self
    }

    pub fn unit(mut self, unit: &'static str) -> Self {
        self.real_attributes().unit = Some(unit);
        self
    }

    pub fn display_unit(mut self, display_unit: &'static str) -> Self {
        self.real_attributes().display_unit = Some(display_unit);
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

    /// Start value of a Real.
    pub fn start(mut self, start: f64) -> Self {
        self.real_attributes().start = Some(start);
        self
    }

    pub fn start_integer(mut self, start: i32) -> Self {
        if let VariableType::Integer { start: s, .. } = &mut self.kind {
            *s = Some(start);
        } else {
            panic!(
                "variable {}: start_integer on a {}",
                self.name,
                self.kind.name()
            );
        }
        self
    }

    pub fn integer_range(mut self, min: i32, max: i32) -> Self {
        if let VariableType::Integer {
            min: lo, max: hi, ..
        } = &mut self.kind
        {
            *lo = Some(min);
            *hi = Some(max);
        } else {
            panic!(
                "variable {}: integer_range on a {}",
                self.name,
                self.kind.name()
            );
        }
        self
    }

    pub fn start_boolean(mut self, start: bool) -> Self {
        if let VariableType::Boolean { start: s } = &mut self.kind {
            *s = Some(start);
        } else {
            panic!(
                "variable {}: start_boolean on a {}",
                self.name,
                self.kind.name()
            );
        }
        self
    }

    pub fn start_string(mut self, start: &str) -> Self {
        if let VariableType::String { start: s } = &mut self.kind {
            *s = Some(start.to_string());
        } else {
            panic!(
                "variable {}: start_string on a {}",
                self.name,
                self.kind.name()
            );
        }
        self
    }
}
