//! The variable table of a model: the Rust side of `ModelVariables` in `modelDescription.xml`.
//!
//! The export layer checks every get and set against this table (value reference, type,
//! causality and variability rules of FMI 2.0 section 2.2.7, finiteness, `min`/`max`) so a
//! model only ever sees valid requests. The model description is generated from this table
//! ([`crate::description`]).

use crate::machine::MachineState;

/// The base type of a scalar variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    /// `Real` (f64).
    Real,
    /// `Integer` (i32).
    Integer,
    /// `Boolean` (fmi2Boolean).
    Boolean,
    /// `String`.
    String,
}

impl VarType {
    /// The XML element name of the type.
    pub fn name(self) -> &'static str {
        match self {
            Self::Real => "Real",
            Self::Integer => "Integer",
            Self::Boolean => "Boolean",
            Self::String => "String",
        }
    }
}

/// The `causality` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[allow(missing_docs)] // the variants are the XML values
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl Causality {
    /// The XML value.
    pub fn name(self) -> &'static str {
        match self {
            Self::Parameter => "parameter",
            Self::CalculatedParameter => "calculatedParameter",
            Self::Input => "input",
            Self::Output => "output",
            Self::Local => "local",
            Self::Independent => "independent",
        }
    }
}

/// The `variability` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[allow(missing_docs)] // the variants are the XML values
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    /// The XML value.
    pub fn name(self) -> &'static str {
        match self {
            Self::Constant => "constant",
            Self::Fixed => "fixed",
            Self::Tunable => "tunable",
            Self::Discrete => "discrete",
            Self::Continuous => "continuous",
        }
    }
}

/// The `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[allow(missing_docs)] // the variants are the XML values
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Initial {
    /// The XML value.
    pub fn name(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Approx => "approx",
            Self::Calculated => "calculated",
        }
    }
}

/// A start value of one of the four base types.
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)] // one variant per base type
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// One scalar variable as the model description declares it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VariableSpec {
    /// Variable name (structured naming convention).
    pub name: &'static str,
    /// Value reference, unique within the base type.
    pub vr: u32,
    /// Base type.
    pub var_type: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Explicit `initial`, or `None` for the default of the causality/variability pair.
    pub initial: Option<Initial>,
    /// Start value, where the XML has one.
    pub start: Option<Start>,
    /// Lower bound (Real and Integer), checked on every set.
    pub min: Option<f64>,
    /// Upper bound (Real and Integer), checked on every set.
    pub max: Option<f64>,
    /// Unit name as declared in `UnitDefinitions`.
    pub unit: Option<&'static str>,
    /// One-line description.
    pub description: &'static str,
    /// For a state derivative: the value reference of its state (the XML `derivative`).
    pub derivative_of: Option<u32>,
    /// Whether NaN and infinities are values the model takes (a sample marked missing, say)
    /// rather than errors of the importer.
    pub non_finite_allowed: bool,
    /// For an output or a state derivative: the names of the inputs and states its value
    /// depends on directly (`ModelStructure` dependencies); `None` for other variables.
    pub dependencies: Option<&'static [&'static str]>,
}

/// A name built at run time (`format!("{name}.ok")`), kept for the life of the program as
/// variable tables need `&'static str`; tables are built once, so this leaks a bounded amount.
pub fn static_name(name: String) -> &'static str {
    Box::leak(name.into_boxed_str())
}

/// A list of names built at run time, kept for the life of the program like [`static_name`].
pub fn static_names(names: Vec<&'static str>) -> &'static [&'static str] {
    Box::leak(names.into_boxed_slice())
}

impl VariableSpec {
    /// A Real variable with no start, bounds, unit or description: the base the builders refine.
    pub const fn real(
        name: &'static str,
        vr: u32,
        causality: Causality,
        variability: Variability,
    ) -> Self {
        Self {
            name,
            vr,
            var_type: VarType::Real,
            causality,
            variability,
            initial: None,
            start: None,
            min: None,
            max: None,
            unit: None,
            description: "",
            derivative_of: None,
            non_finite_allowed: false,
            dependencies: None,
        }
    }

    /// A fixed parameter whose base type is that of its start value.
    pub const fn parameter(name: &'static str, vr: u32, start: Start) -> Self {
        let var_type = match &start {
            Start::Real(_) => VarType::Real,
            Start::Integer(_) => VarType::Integer,
            Start::Boolean(_) => VarType::Boolean,
            Start::String(_) => VarType::String,
        };
        Self::real(name, vr, Causality::Parameter, Variability::Fixed)
            .of_type(var_type)
            .start(start)
    }

    /// The same variable with another base type.
    pub const fn of_type(mut self, var_type: VarType) -> Self {
        self.var_type = var_type;
        self
    }

    /// The same variable with a start value.
    pub const fn start(mut self, start: Start) -> Self {
        self.start = Some(start);
        self
    }

    /// The same variable with bounds.
    pub const fn bounds(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }

    /// The same variable with a unit.
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }

    /// The same variable with a description.
    pub const fn describe(mut self, description: &'static str) -> Self {
        self.description = description;
        self
    }

    /// The same variable with an explicit `initial`.
    pub const fn initial(mut self, initial: Initial) -> Self {
        self.initial = Some(initial);
        self
    }

    /// The same variable taking NaN and infinities as values (the model handles them).
    pub const fn non_finite_allowed(mut self) -> Self {
        self.non_finite_allowed = true;
        self
    }

    /// The same variable declared as the derivative of the state with value reference `state_vr`.
    pub const fn derivative_of(mut self, state_vr: u32) -> Self {
        self.derivative_of = Some(state_vr);
        self
    }

    /// The same variable declared to depend directly on the named inputs and states (an
    /// output or a state derivative; an empty list: on none).
    pub const fn depends_on(mut self, names: &'static [&'static str]) -> Self {
        self.dependencies = Some(names);
        self
    }

    /// The `initial` in force: the explicit one or the default of FMI 2.0 table 2.2.7.
    pub fn effective_initial(&self) -> Option<Initial> {
        if self.initial.is_some() {
            return self.initial;
        }
        match (self.causality, self.variability) {
            (Causality::Parameter, _) => Some(Initial::Exact),
            (Causality::CalculatedParameter, _) => Some(Initial::Calculated),
            (Causality::Input, _) | (Causality::Independent, _) => None,
            (_, Variability::Constant) => Some(Initial::Exact),
            _ => Some(Initial::Calculated),
        }
    }

    /// Why this variable cannot be set in `state`, or `None` if it can (FMI 2.0 section 2.2.7).
    pub fn set_refusal(&self, state: MachineState) -> Option<&'static str> {
        if self.variability == Variability::Constant {
            return Some("it is a constant");
        }
        let initial = self.effective_initial();
        let input = self.causality == Causality::Input;
        let allowed = match state {
            MachineState::Instantiated => {
                input || matches!(initial, Some(Initial::Exact) | Some(Initial::Approx))
            }
            MachineState::InitializationMode => input || initial == Some(Initial::Exact),
            MachineState::EventMode | MachineState::StepComplete => {
                input
                    || (self.causality == Causality::Parameter
                        && self.variability == Variability::Tunable)
            }
            MachineState::ContinuousTimeMode => {
                input && self.variability == Variability::Continuous
            }
            _ => false,
        };
        if allowed {
            None
        } else {
            Some(match state {
                MachineState::Instantiated | MachineState::InitializationMode => {
                    "only inputs and variables with initial=\"exact\" (or \"approx\" before initialization) can be set now"
                }
                MachineState::ContinuousTimeMode => {
                    "only continuous inputs can be set in continuous-time mode"
                }
                _ => "only inputs and tunable parameters can be set after initialization",
            })
        }
    }

    /// Why `value` is not acceptable for this Real or Integer variable, or `None` if it is.
    pub fn value_refusal(&self, value: f64) -> Option<String> {
        if !value.is_finite() {
            return (!self.non_finite_allowed).then(|| format!("{value} is not a finite number"));
        }
        if let Some(min) = self.min
            && value < min
        {
            return Some(format!("{value} is below min = {min}"));
        }
        if let Some(max) = self.max
            && value > max
        {
            return Some(format!("{value} is above max = {max}"));
        }
        None
    }
}

/// A model's variables, with constant-time look-up by type and value reference.
#[derive(Debug, Clone)]
pub struct VariableTable {
    variables: Vec<VariableSpec>,
    /// For each base type, position + 1 of the variable with each value reference (0: none).
    index: [Vec<u32>; 4],
}

fn type_slot(t: VarType) -> usize {
    match t {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
        VarType::String => 3,
    }
}

impl VariableTable {
    /// A table of `variables` in model-description order.
    pub fn new(variables: Vec<VariableSpec>) -> Self {
        let mut index: [Vec<u32>; 4] = Default::default();
        for (i, v) in variables.iter().enumerate() {
            let slot = &mut index[type_slot(v.var_type)];
            let vr = v.vr as usize;
            if vr < 1 << 20 {
                if slot.len() <= vr {
                    slot.resize(vr + 1, 0);
                }
                if slot[vr] == 0 {
                    slot[vr] = i as u32 + 1;
                }
            }
        }
        Self { variables, index }
    }

    /// All variables in model-description order.
    pub fn variables(&self) -> &[VariableSpec] {
        &self.variables
    }

    /// The variable with this type and value reference.
    pub fn find(&self, var_type: VarType, vr: u32) -> Option<&VariableSpec> {
        let slot = &self.index[type_slot(var_type)];
        match slot.get(vr as usize) {
            Some(&i) if i > 0 => self.variables.get(i as usize - 1),
            _ => None,
        }
    }

    /// The variable with this name.
    pub fn by_name(&self, name: &str) -> Option<&VariableSpec> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The 1-based position of a variable in `ModelVariables` (the index `ModelStructure` uses).
    pub fn position(&self, name: &str) -> Option<usize> {
        self.variables
            .iter()
            .position(|v| v.name == name)
            .map(|i| i + 1)
    }

    /// Problems of the table itself: duplicate names or value references, start values of the
    /// wrong type or out of bounds. Empty for a sound table; every FMU crate tests this.
    pub fn problems(&self) -> Vec<String> {
        let mut problems = Vec::new();
        for (i, a) in self.variables.iter().enumerate() {
            for b in &self.variables[..i] {
                if a.name == b.name {
                    problems.push(format!("duplicate name {}", a.name));
                }
                if a.var_type == b.var_type && a.vr == b.vr {
                    problems.push(format!(
                        "{} and {} share value reference {}",
                        a.name, b.name, a.vr
                    ));
                }
            }
            let start_type_ok = match (a.start, a.var_type) {
                (None, _) => true,
                (Some(Start::Real(x)), VarType::Real) => a.value_refusal(x).is_none(),
                (Some(Start::Integer(x)), VarType::Integer) => {
                    a.value_refusal(f64::from(x)).is_none()
                }
                (Some(Start::Boolean(_)), VarType::Boolean) => true,
                (Some(Start::String(_)), VarType::String) => true,
                _ => false,
            };
            if !start_type_ok {
                problems.push(format!(
                    "{}: start value of the wrong type or out of bounds",
                    a.name
                ));
            }
            if a.effective_initial() == Some(Initial::Calculated) && a.start.is_some() {
                problems.push(format!(
                    "{}: initial=calculated must not have a start value",
                    a.name
                ));
            }
            let needs_start = a.causality == Causality::Input
                || matches!(
                    a.effective_initial(),
                    Some(Initial::Exact) | Some(Initial::Approx)
                );
            if needs_start && a.start.is_none() {
                problems.push(format!("{}: needs a start value", a.name));
            }
            if a.vr >= 1 << 20 {
                problems.push(format!(
                    "{}: value reference {} is too large for the index",
                    a.name, a.vr
                ));
            }
        }
        problems
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const P: VariableSpec = VariableSpec::real("m", 1, Causality::Parameter, Variability::Fixed)
        .start(Start::Real(8.2))
        .bounds(0.1, 100.0);
    const IN: VariableSpec =
        VariableSpec::real("delta_lat", 2, Causality::Input, Variability::Continuous)
            .start(Start::Real(0.0));
    const TUNE: VariableSpec =
        VariableSpec::real("eff", 3, Causality::Parameter, Variability::Tunable)
            .start(Start::Real(1.0));
    const OUT: VariableSpec =
        VariableSpec::real("phi", 4, Causality::Output, Variability::Continuous);

    #[test]
    fn non_finite_values_are_refused_unless_the_variable_takes_them() {
        assert!(IN.value_refusal(f64::NAN).is_some());
        let missing = IN.bounds(-1.0, 1.0).non_finite_allowed();
        assert_eq!(missing.value_refusal(f64::NAN), None);
        assert_eq!(missing.value_refusal(f64::INFINITY), None);
        assert!(
            missing.value_refusal(2.0).is_some(),
            "bounds still hold for numbers"
        );
    }

    #[test]
    fn fixed_parameters_can_only_be_set_before_initialization_ends() {
        assert!(P.set_refusal(MachineState::Instantiated).is_none());
        assert!(P.set_refusal(MachineState::InitializationMode).is_none());
        assert!(P.set_refusal(MachineState::StepComplete).is_some());
        assert!(TUNE.set_refusal(MachineState::StepComplete).is_none());
        assert!(TUNE.set_refusal(MachineState::ContinuousTimeMode).is_some());
    }

    #[test]
    fn inputs_are_settable_everywhere_but_outputs_never() {
        for s in [
            MachineState::Instantiated,
            MachineState::InitializationMode,
            MachineState::StepComplete,
            MachineState::ContinuousTimeMode,
        ] {
            assert!(IN.set_refusal(s).is_none(), "{s:?}");
            assert!(OUT.set_refusal(s).is_some(), "{s:?}");
        }
    }

    #[test]
    fn non_finite_and_out_of_range_values_are_refused() {
        assert!(P.value_refusal(f64::NAN).is_some());
        assert!(P.value_refusal(f64::INFINITY).is_some());
        assert!(P.value_refusal(0.0).is_some());
        assert!(P.value_refusal(101.0).is_some());
        assert!(P.value_refusal(9.0).is_none());
    }

    #[test]
    fn a_sound_table_has_no_problems_and_a_broken_one_has() {
        let good = VariableTable::new(vec![P, IN, TUNE, OUT]);
        assert!(good.problems().is_empty());
        assert_eq!(good.find(VarType::Real, 3).map(|v| v.name), Some("eff"));
        assert!(good.find(VarType::Real, 99).is_none());
        assert!(good.find(VarType::Integer, 1).is_none());
        assert_eq!(good.position("phi"), Some(4));
        let bad = VariableTable::new(vec![P, P]);
        assert_eq!(bad.problems().len(), 2);
    }
}
