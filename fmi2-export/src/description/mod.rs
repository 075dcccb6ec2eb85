//! `modelDescription.xml` generated from a model's variable table and its [`ModelInfo`]: the
//! one source of truth for what an FMI tool reads. `cargo xtask package` writes the file and
//! a test in each FMU crate fails when the committed copy is not what this produces.

mod units;

use std::fmt::Write;

pub use units::{BASE_UNITS, UNITS, UnitDefinition};

use crate::logger::STANDARD_CATEGORIES;
use crate::model::Fmi2Model;
use crate::variables::{Causality, Initial, Start, VarType, VariableSpec};

/// The `DefaultExperiment` of a model description.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    /// `startTime` (s).
    pub start: f64,
    /// `stopTime` (s).
    pub stop: f64,
    /// `stepSize` (s).
    pub step: f64,
}

/// What a model description says besides its variables.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelInfo {
    /// `description`: one sentence on what the model is.
    pub description: &'static str,
    /// `version` of the model.
    pub version: &'static str,
    /// The default experiment.
    pub default_experiment: DefaultExperiment,
    /// Whether `fmi2GetDirectionalDerivative` gives derivatives (`providesDirectionalDerivative`).
    pub provides_directional_derivative: bool,
}

/// The author and licence every FMU here declares.
const AUTHOR: &str = "X-Cell testbed";
/// The licence of the FMUs.
const LICENSE: &str = "MIT OR Apache-2.0";
/// `generationTool`.
const GENERATION_TOOL: &str = "fmi2-export (cargo xtask package)";

/// Why a model description cannot be generated.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DescriptionError {
    /// A variable names a unit the unit table does not define.
    #[error("{variable}: unit {unit} is not defined in fmi2-export's unit table")]
    UnknownUnit {
        /// The variable.
        variable: &'static str,
        /// Its unit.
        unit: &'static str,
    },
    /// An output or state derivative declares no dependencies.
    #[error("{0}: an output or state derivative must declare its dependencies")]
    UndeclaredDependencies(&'static str),
    /// A dependency names no variable, or a variable that is not an input or a state.
    #[error("{variable}: dependency {name} is not an input or a continuous state")]
    BadDependency {
        /// The variable declaring it.
        variable: &'static str,
        /// The name it gave.
        name: &'static str,
    },
    /// A derivative's state has no variable.
    #[error("{0}: the state it is the derivative of has no variable")]
    NoState(&'static str),
    /// The variable table is inconsistent.
    #[error("variable table: {0}")]
    Table(String),
}

fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

/// A real number as the XML writes it: the shortest form that reads back to the same value.
pub fn real_text(x: f64) -> String {
    let plain = format!("{x}");
    let exponent = format!("{x:e}");
    if plain.len() <= exponent.len() {
        plain
    } else {
        exponent
    }
}

fn bool_text(b: bool) -> &'static str {
    if b { "true" } else { "false" }
}

/// The 1-based index of each variable, by name, and whether it is a continuous state.
struct Indices<'a> {
    specs: &'a [VariableSpec],
    states: Vec<u32>,
}

impl<'a> Indices<'a> {
    fn new(specs: &'a [VariableSpec]) -> Self {
        let states = specs.iter().filter_map(|s| s.derivative_of).collect();
        Self { specs, states }
    }

    fn of_vr(&self, vr: u32) -> Option<usize> {
        self.specs
            .iter()
            .position(|s| s.var_type == VarType::Real && s.vr == vr)
            .map(|i| i + 1)
    }

    fn is_state(&self, spec: &VariableSpec) -> bool {
        spec.var_type == VarType::Real && self.states.contains(&spec.vr)
    }

    fn dependency(
        &self,
        variable: &'static str,
        name: &'static str,
    ) -> Result<usize, DescriptionError> {
        let bad = || DescriptionError::BadDependency { variable, name };
        let i = self
            .specs
            .iter()
            .position(|s| s.name == name)
            .ok_or_else(bad)?;
        let spec = &self.specs[i];
        if spec.causality == Causality::Input || self.is_state(spec) {
            Ok(i + 1)
        } else {
            Err(bad())
        }
    }

    fn dependencies(&self, spec: &VariableSpec) -> Result<String, DescriptionError> {
        let names = spec
            .dependencies
            .ok_or(DescriptionError::UndeclaredDependencies(spec.name))?;
        let mut indices = names
            .iter()
            .map(|n| self.dependency(spec.name, n))
            .collect::<Result<Vec<_>, _>>()?;
        indices.sort_unstable();
        indices.dedup();
        Ok(indices
            .iter()
            .map(usize::to_string)
            .collect::<Vec<_>>()
            .join(" "))
    }
}

fn header<M: Fmi2Model>(out: &mut String, info: &ModelInfo) {
    let _ = writeln!(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(out, "<fmiModelDescription");
    let attributes = [
        ("fmiVersion", "2.0".to_string()),
        ("modelName", M::MODEL_IDENTIFIER.to_string()),
        ("guid", M::GUID.to_string()),
        ("description", info.description.to_string()),
        ("author", AUTHOR.to_string()),
        ("version", info.version.to_string()),
        ("license", LICENSE.to_string()),
        ("generationTool", GENERATION_TOOL.to_string()),
        ("variableNamingConvention", "structured".to_string()),
        ("numberOfEventIndicators", M::N_EVENT_INDICATORS.to_string()),
    ];
    let last = attributes.len() - 1;
    for (k, (name, value)) in attributes.iter().enumerate() {
        let end = if k == last { ">" } else { "" };
        let _ = writeln!(out, "  {name}=\"{}\"{end}", escape(value));
    }
    // Only when true: false is the attribute's default.
    let directional = if info.provides_directional_derivative {
        "\n    providesDirectionalDerivative=\"true\""
    } else {
        ""
    };
    if M::SUPPORTS_MODEL_EXCHANGE {
        let _ = write!(
            out,
            "\n  <ModelExchange\n    modelIdentifier=\"{}\"\n    completedIntegratorStepNotNeeded=\"true\"\n    canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n    canSerializeFMUstate=\"true\"{directional}/>\n",
            M::MODEL_IDENTIFIER
        );
    }
    if M::SUPPORTS_CO_SIMULATION {
        let _ = write!(
            out,
            "\n  <CoSimulation\n    modelIdentifier=\"{}\"\n    canHandleVariableCommunicationStepSize=\"true\"\n    canInterpolateInputs=\"false\"\n    maxOutputDerivativeOrder=\"0\"\n    canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n    canSerializeFMUstate=\"true\"{directional}/>\n",
            M::MODEL_IDENTIFIER
        );
    }
}

fn unit_definitions(out: &mut String, specs: &[VariableSpec]) -> Result<(), DescriptionError> {
    let mut used: Vec<&'static UnitDefinition> = Vec::new();
    for spec in specs {
        if let Some(unit) = spec.unit {
            let def = units::find(unit).ok_or(DescriptionError::UnknownUnit {
                variable: spec.name,
                unit,
            })?;
            if !used.contains(&def) {
                used.push(def);
            }
        }
    }
    used.sort_by_key(|u| u.name);
    out.push_str("\n  <UnitDefinitions>\n");
    for u in used {
        let base: Vec<String> = BASE_UNITS
            .iter()
            .zip(u.exponents)
            .filter(|(_, e)| *e != 0)
            .map(|(b, e)| format!("{b}=\"{e}\""))
            .collect();
        if base.is_empty() {
            let _ = writeln!(out, "    <Unit name=\"{}\"/>", escape(u.name));
        } else {
            let _ = writeln!(
                out,
                "    <Unit name=\"{}\">\n      <BaseUnit {}/>\n    </Unit>",
                escape(u.name),
                base.join(" ")
            );
        }
    }
    out.push_str("  </UnitDefinitions>\n");
    Ok(())
}

fn log_categories<M: Fmi2Model>(out: &mut String) {
    out.push_str("\n  <LogCategories>\n");
    for c in STANDARD_CATEGORIES.iter().chain(M::LOG_CATEGORIES) {
        let _ = writeln!(out, "    <Category name=\"{}\"/>", escape(c));
    }
    out.push_str("  </LogCategories>\n");
}

/// A start value as the XML gives it, before XML escaping.
pub fn start_value_text(start: &Start) -> String {
    match start {
        Start::Real(x) => real_text(*x),
        Start::Integer(i) => i.to_string(),
        Start::Boolean(b) => bool_text(*b).to_string(),
        Start::String(s) => (*s).to_string(),
    }
}

fn start_text(start: &Start) -> String {
    escape(&start_value_text(start))
}

fn variable(
    out: &mut String,
    spec: &VariableSpec,
    ix: &Indices<'_>,
) -> Result<(), DescriptionError> {
    let _ = write!(
        out,
        "    <ScalarVariable name=\"{}\" valueReference=\"{}\"",
        escape(spec.name),
        spec.vr
    );
    if !spec.description.is_empty() {
        let _ = write!(out, " description=\"{}\"", escape(spec.description));
    }
    let _ = write!(
        out,
        " causality=\"{}\" variability=\"{}\"",
        spec.causality.name(),
        spec.variability.name()
    );
    if let Some(initial) = spec.initial {
        let _ = write!(out, " initial=\"{}\"", initial.name());
    }
    let _ = write!(out, ">\n      <{}", spec.var_type.name());
    if let Some(unit) = spec.unit {
        let _ = write!(out, " unit=\"{}\"", escape(unit));
    }
    if let Some(min) = spec.min {
        let _ = write!(out, " min=\"{}\"", real_text(min));
    }
    if let Some(max) = spec.max {
        let _ = write!(out, " max=\"{}\"", real_text(max));
    }
    if let Some(start) = &spec.start {
        let _ = write!(out, " start=\"{}\"", start_text(start));
    }
    if let Some(state) = spec.derivative_of {
        let index = ix
            .of_vr(state)
            .ok_or(DescriptionError::NoState(spec.name))?;
        let _ = write!(out, " derivative=\"{index}\"");
    }
    out.push_str("/>\n    </ScalarVariable>\n");
    Ok(())
}

fn unknowns(out: &mut String, element: &str, list: &[(usize, Option<String>)]) {
    if list.is_empty() {
        return;
    }
    let _ = writeln!(out, "    <{element}>");
    for (index, deps) in list {
        match deps {
            Some(d) => {
                let _ = writeln!(
                    out,
                    "      <Unknown index=\"{index}\" dependencies=\"{d}\"/>"
                );
            }
            None => {
                let _ = writeln!(out, "      <Unknown index=\"{index}\"/>");
            }
        }
    }
    let _ = writeln!(out, "    </{element}>");
}

fn model_structure(
    out: &mut String,
    specs: &[VariableSpec],
    ix: &Indices<'_>,
) -> Result<(), DescriptionError> {
    let mut outputs = Vec::new();
    let mut derivatives = Vec::new();
    let mut initial = Vec::new();
    for (k, spec) in specs.iter().enumerate() {
        let index = k + 1;
        let calculated = matches!(
            spec.effective_initial(),
            Some(Initial::Approx | Initial::Calculated)
        );
        if spec.causality == Causality::Output {
            outputs.push((index, Some(ix.dependencies(spec)?)));
        }
        if spec.derivative_of.is_some() {
            derivatives.push((index, Some(ix.dependencies(spec)?)));
        }
        // FMI 2.0 section 2.2.8: outputs and states computed in initialization, calculated
        // parameters and state derivatives; their dependencies there are left undeclared
        // (on everything), since the trim and the settings of initialization feed them all.
        let initial_unknown = spec.causality == Causality::CalculatedParameter
            || spec.derivative_of.is_some()
            || (calculated && (spec.causality == Causality::Output || ix.is_state(spec)));
        if initial_unknown {
            initial.push((index, None));
        }
    }
    out.push_str("\n  <ModelStructure>\n");
    unknowns(out, "Outputs", &outputs);
    unknowns(out, "Derivatives", &derivatives);
    unknowns(out, "InitialUnknowns", &initial);
    out.push_str("  </ModelStructure>\n");
    Ok(())
}

/// The `modelDescription.xml` of model `M`.
pub fn render<M: Fmi2Model>() -> Result<String, DescriptionError> {
    let info = M::model_info();
    let table = M::variables();
    let problems = table.problems();
    if !problems.is_empty() {
        return Err(DescriptionError::Table(problems.join("; ")));
    }
    let specs = table.variables();
    let ix = Indices::new(specs);
    let mut out = String::new();
    header::<M>(&mut out, &info);
    unit_definitions(&mut out, specs)?;
    log_categories::<M>(&mut out);
    let e = info.default_experiment;
    let _ = write!(
        out,
        "\n  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>\n",
        real_text(e.start),
        real_text(e.stop),
        real_text(e.step)
    );
    out.push_str("\n  <ModelVariables>\n");
    for spec in specs {
        variable(&mut out, spec, &ix)?;
    }
    out.push_str("  </ModelVariables>\n");
    model_structure(&mut out, specs, &ix)?;
    out.push_str("\n</fmiModelDescription>\n");
    Ok(out)
}
