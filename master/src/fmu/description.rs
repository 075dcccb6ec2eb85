//! The project's one reader of `modelDescription.xml`: identity, the interfaces and their
//! capabilities, units, log categories, variables and the model structure, with line numbers
//! in every error. cosim runs FMUs from it; the tests check the generated descriptions with it.

use crate::xml::{self, Element, XmlError};

/// Base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum VarType {
    /// `Real`.
    Real,
    /// `Integer`.
    Integer,
    /// `Boolean`.
    Boolean,
    /// `String`.
    String,
    /// `Enumeration` (handled as Integer).
    Enumeration,
}

impl VarType {
    /// The XML element name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Real => "Real",
            Self::Integer => "Integer",
            Self::Boolean => "Boolean",
            Self::String => "String",
            Self::Enumeration => "Enumeration",
        }
    }
}

/// One `ScalarVariable`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Variable {
    /// `name`.
    pub name: String,
    /// `valueReference`.
    pub vr: u32,
    /// Base type.
    pub var_type: VarType,
    /// `causality` (default local).
    pub causality: String,
    /// `variability` (default continuous).
    pub variability: String,
    /// `initial`, if given.
    pub initial: Option<String>,
    /// `start`, as written.
    pub start: Option<String>,
    /// `unit`.
    pub unit: Option<String>,
    /// Declared `min` (in the variable's unit), from the variable or its declared type; for
    /// an Enumeration without one, the smallest item value.
    pub min: Option<f64>,
    /// Declared `max`, likewise (for an Enumeration: the largest item value).
    pub max: Option<f64>,
    /// `description`.
    pub description: Option<String>,
    /// 1-based index in `ModelVariables`.
    pub index: usize,
    /// `derivative`: the index of the state this variable is the derivative of.
    pub derivative: Option<usize>,
}

impl Variable {
    /// Why `x` is outside the declared range (`"100 is above its declared max 25 m/s"`), or
    /// `None` if it is within it.
    pub fn out_of_range(&self, x: f64) -> Option<String> {
        let unit = self
            .unit
            .as_deref()
            .map(|u| format!(" {u}"))
            .unwrap_or_default();
        if let Some(min) = self.min
            && x < min
        {
            return Some(format!("{x} is below its declared min {min}{unit}"));
        }
        if let Some(max) = self.max
            && x > max
        {
            return Some(format!("{x} is above its declared max {max}{unit}"));
        }
        None
    }
}

/// The Co-Simulation element.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
pub struct CoSimulation {
    /// `modelIdentifier`: the binary's name.
    pub model_identifier: String,
    /// `canHandleVariableCommunicationStepSize`.
    pub variable_step: bool,
    /// `canGetAndSetFMUstate`.
    pub can_get_and_set_state: bool,
    /// `canSerializeFMUstate`.
    pub can_serialize_state: bool,
    /// `providesDirectionalDerivative`.
    pub directional_derivatives: bool,
}

/// `DefaultExperiment`.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct DefaultExperiment {
    /// `startTime`.
    pub start: Option<f64>,
    /// `stopTime`.
    pub stop: Option<f64>,
    /// `stepSize`.
    pub step: Option<f64>,
    /// `tolerance`.
    pub tolerance: Option<f64>,
}

/// An `Unknown` of `ModelStructure`.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Unknown {
    /// The variable's 1-based index.
    pub index: usize,
    /// The indices it depends on; `None` (no `dependencies` attribute): on every known.
    pub dependencies: Option<Vec<usize>>,
}

/// A model description.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
pub struct ModelDescription {
    /// `fmiVersion`.
    pub fmi_version: String,
    /// `modelName`.
    pub model_name: String,
    /// `guid`.
    pub guid: String,
    /// `description`.
    pub description: Option<String>,
    /// The Co-Simulation interface, if declared.
    pub co_simulation: Option<CoSimulation>,
    /// Whether Model Exchange is declared.
    pub model_exchange: bool,
    /// Variables in order.
    pub variables: Vec<Variable>,
    /// `ModelStructure/Outputs`.
    pub outputs: Vec<Unknown>,
    /// `ModelStructure/Derivatives`.
    pub derivatives: Vec<Unknown>,
    /// `ModelStructure/InitialUnknowns`.
    pub initial_unknowns: Vec<Unknown>,
    /// `DefaultExperiment`.
    pub default_experiment: Option<DefaultExperiment>,
    /// The `ModelExchange` and `CoSimulation` elements with every attribute, in document
    /// order.
    pub interfaces: Vec<(String, Vec<(String, String)>)>,
    /// `UnitDefinitions`: the unit names.
    pub units: Vec<String>,
    /// `LogCategories`: the category names.
    pub log_categories: Vec<String>,
}

/// Why a model description cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DescriptionError {
    /// Not well-formed XML.
    #[error("line {line}: {message}")]
    Xml {
        /// Line of the problem.
        line: usize,
        /// The parser's message.
        message: String,
    },
    /// Well-formed but not a usable FMI 2.0 model description.
    #[error("line {line}: {message}")]
    Content {
        /// Line of the problem.
        line: usize,
        /// What is wrong.
        message: String,
    },
}

fn content(el: &Element, message: String) -> DescriptionError {
    DescriptionError::Content {
        line: el.line,
        message,
    }
}

fn xml_error(e: XmlError) -> DescriptionError {
    DescriptionError::Content {
        line: e.line,
        message: e.message,
    }
}

/// `TypeDefinitions/SimpleType` elements by name.
type SimpleTypes<'a> = Vec<(&'a str, &'a Element)>;

/// A numeric attribute of the type element, else of its declared type's element.
fn bound(
    typed: &Element,
    declared: Option<&Element>,
    key: &str,
) -> Result<Option<f64>, DescriptionError> {
    match typed.number(key).map_err(xml_error)? {
        Some(x) => Ok(Some(x)),
        None => match declared {
            Some(d) => d.number(key).map_err(xml_error),
            None => Ok(None),
        },
    }
}

/// The range of an Enumeration's items (`Item value`), if it has any.
fn item_range(declared: Option<&Element>) -> (Option<f64>, Option<f64>) {
    let values: Vec<f64> = declared
        .map(|d| {
            d.children
                .iter()
                .filter(|c| c.name == "Item")
                .filter_map(|c| c.attr("value").and_then(|v| v.trim().parse().ok()))
                .collect()
        })
        .unwrap_or_default();
    (
        values.iter().copied().reduce(f64::min),
        values.iter().copied().reduce(f64::max),
    )
}

fn variable(
    sv: &Element,
    index: usize,
    types: &SimpleTypes<'_>,
) -> Result<Variable, DescriptionError> {
    let name = sv
        .attr("name")
        .ok_or_else(|| content(sv, "a ScalarVariable has no name".into()))?
        .to_owned();
    let vr = sv
        .attr("valueReference")
        .and_then(|v| v.trim().parse().ok())
        .ok_or_else(|| content(sv, format!("variable {name} has no valid valueReference")))?;
    let typed = sv
        .children
        .iter()
        .find(|c| {
            matches!(
                c.name.as_str(),
                "Real" | "Integer" | "Boolean" | "String" | "Enumeration"
            )
        })
        .ok_or_else(|| content(sv, format!("variable {name} has no type element")))?;
    let var_type = match typed.name.as_str() {
        "Real" => VarType::Real,
        "Integer" => VarType::Integer,
        "Boolean" => VarType::Boolean,
        "String" => VarType::String,
        _ => VarType::Enumeration,
    };
    // The declared type's element of the same kind (SimpleType name="T"><Real .../>).
    let declared = typed.attr("declaredType").and_then(|t| {
        types
            .iter()
            .find(|(n, _)| *n == t)
            .and_then(|(_, st)| st.children.iter().find(|c| c.name == typed.name))
    });
    let (mut min, mut max) = match var_type {
        VarType::Real | VarType::Integer | VarType::Enumeration => (
            bound(typed, declared, "min")?,
            bound(typed, declared, "max")?,
        ),
        VarType::Boolean | VarType::String => (None, None),
    };
    if var_type == VarType::Enumeration {
        let (lo, hi) = item_range(declared);
        min = min.or(lo);
        max = max.or(hi);
    }
    let text = |k: &str| sv.attr(k).map(str::to_owned);
    let unit = typed
        .attr("unit")
        .or_else(|| declared.and_then(|d| d.attr("unit")))
        .map(str::to_owned);
    Ok(Variable {
        name,
        vr,
        var_type,
        causality: text("causality").unwrap_or_else(|| "local".into()),
        variability: text("variability").unwrap_or_else(|| "continuous".into()),
        initial: text("initial"),
        start: typed.attr("start").map(str::to_owned),
        unit,
        min,
        max,
        description: text("description"),
        index,
        derivative: typed.attr("derivative").and_then(|d| d.trim().parse().ok()),
    })
}

/// The `Unknown`s of one `ModelStructure` section, each index within 1..=`n`.
fn unknowns(
    structure: &Element,
    section: &str,
    n: usize,
) -> Result<Vec<Unknown>, DescriptionError> {
    structure
        .nested(section, "Unknown")
        .map(|u| {
            let index: usize = u
                .attr("index")
                .and_then(|v| v.trim().parse().ok())
                .filter(|i| (1..=n).contains(i))
                .ok_or_else(|| {
                    content(
                        u,
                        format!("an {section}/Unknown has no index within 1..{n}"),
                    )
                })?;
            let dependencies = match u.attr("dependencies") {
                None => None,
                Some(d) => Some(
                    d.split_whitespace()
                        .map(|x| x.parse::<usize>())
                        .collect::<Result<Vec<_>, _>>()
                        .map_err(|_| content(u, format!("dependencies \"{d}\" are not indices")))?,
                ),
            };
            Ok(Unknown {
                index,
                dependencies,
            })
        })
        .collect()
}

impl ModelDescription {
    /// Parses `text`; errors carry the line they refer to.
    pub fn parse(text: &str) -> Result<Self, DescriptionError> {
        let root = xml::parse(text).map_err(|e| DescriptionError::Xml {
            line: e.line,
            message: e.message,
        })?;
        if root.name != "fmiModelDescription" {
            return Err(content(
                &root,
                format!(
                    "the root element is <{}>, not <fmiModelDescription>",
                    root.name
                ),
            ));
        }
        let attr = |k: &str| root.attr(k).map(str::to_owned);
        let mut md = Self {
            fmi_version: attr("fmiVersion").unwrap_or_default(),
            model_name: attr("modelName").unwrap_or_default(),
            guid: attr("guid")
                .ok_or_else(|| content(&root, "fmiModelDescription has no guid".into()))?,
            description: attr("description"),
            model_exchange: root.child("ModelExchange").is_some(),
            ..Self::default()
        };
        if let Some(cs) = root.child("CoSimulation") {
            md.co_simulation = Some(CoSimulation {
                model_identifier: cs
                    .attr("modelIdentifier")
                    .ok_or_else(|| content(cs, "CoSimulation has no modelIdentifier".into()))?
                    .to_owned(),
                variable_step: cs.flag("canHandleVariableCommunicationStepSize"),
                can_get_and_set_state: cs.flag("canGetAndSetFMUstate"),
                can_serialize_state: cs.flag("canSerializeFMUstate"),
                directional_derivatives: cs.flag("providesDirectionalDerivative"),
            });
        }
        if let Some(de) = root.child("DefaultExperiment") {
            md.default_experiment = Some(DefaultExperiment {
                start: de.number("startTime").map_err(xml_error)?,
                stop: de.number("stopTime").map_err(xml_error)?,
                step: de.number("stepSize").map_err(xml_error)?,
                tolerance: de.number("tolerance").map_err(xml_error)?,
            });
        }
        let types: SimpleTypes<'_> = root
            .nested("TypeDefinitions", "SimpleType")
            .filter_map(|t| t.attr("name").map(|n| (n, t)))
            .collect();
        for (i, sv) in root.nested("ModelVariables", "ScalarVariable").enumerate() {
            md.variables.push(variable(sv, i + 1, &types)?);
        }
        let n = md.variables.len();
        if let Some(structure) = root.child("ModelStructure") {
            md.outputs = unknowns(structure, "Outputs", n)?;
            md.derivatives = unknowns(structure, "Derivatives", n)?;
            md.initial_unknowns = unknowns(structure, "InitialUnknowns", n)?;
        }
        for interface in ["ModelExchange", "CoSimulation"] {
            if let Some(el) = root.child(interface) {
                md.interfaces
                    .push((interface.to_owned(), el.attributes.clone()));
            }
        }
        let names = |outer: &str, inner: &str| -> Vec<String> {
            root.nested(outer, inner)
                .filter_map(|e| e.attr("name").map(str::to_owned))
                .collect()
        };
        md.units = names("UnitDefinitions", "Unit");
        md.log_categories = names("LogCategories", "Category");
        Ok(md)
    }

    /// The variable with this name.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Whether output `output` depends directly on input `input` (per ModelStructure; an
    /// output without a dependency list depends on every input).
    pub fn feedthrough(&self, output: &Variable, input: &Variable) -> bool {
        match self.outputs.iter().find(|u| u.index == output.index) {
            Some(Unknown {
                dependencies: Some(deps),
                ..
            }) => deps.contains(&input.index),
            _ => true,
        }
    }

    /// The `modelIdentifier` of each interface, in document order.
    pub fn model_identifiers(&self) -> Vec<&str> {
        self.interfaces
            .iter()
            .filter_map(|(_, attributes)| {
                attributes
                    .iter()
                    .find(|(k, _)| k == "modelIdentifier")
                    .map(|(_, v)| v.as_str())
            })
            .collect()
    }

    /// The attribute `key` of interface `element` (`ModelExchange` or `CoSimulation`).
    pub fn capability(&self, element: &str, key: &str) -> Option<&str> {
        self.interfaces
            .iter()
            .filter(|(e, _)| e == element)
            .flat_map(|(_, attributes)| attributes.iter())
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{1}">
  <CoSimulation modelIdentifier="m" canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="1" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="z" valueReference="3" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2" dependencies="1"/><Unknown index="3" dependencies=""/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn reads_variables_capabilities_and_feedthrough() {
        let md = ModelDescription::parse(GOOD).expect("parses");
        assert_eq!(md.guid, "{1}");
        assert_eq!(
            md.co_simulation
                .as_ref()
                .map(|c| c.model_identifier.as_str()),
            Some("m")
        );
        let (u, y, z) = (
            md.variable("u").expect("u"),
            md.variable("y").expect("y"),
            md.variable("z").expect("z"),
        );
        assert!(md.feedthrough(y, u));
        assert!(!md.feedthrough(z, u));
    }

    #[test]
    fn reads_units_categories_interfaces_and_every_model_structure_section() {
        let text = GOOD
            .replace(
                "<CoSimulation",
                r#"<ModelExchange modelIdentifier="m_me"/>
  <UnitDefinitions><Unit name="rad"/><Unit name="m/s"/></UnitDefinitions>
  <LogCategories><Category name="logAll"/></LogCategories>
  <CoSimulation"#,
            )
            .replace(
                r#"name="z" valueReference="3" causality="output"><Real/>"#,
                r#"name="z" valueReference="3" causality="output"><Real derivative="2"/>"#,
            )
            .replace(
                "</Outputs>",
                r#"</Outputs><Derivatives><Unknown index="3" dependencies="2"/></Derivatives><InitialUnknowns><Unknown index="2"/></InitialUnknowns>"#,
            );
        let md = ModelDescription::parse(&text).expect("parses");
        assert_eq!(md.units, ["rad", "m/s"]);
        assert_eq!(md.log_categories, ["logAll"]);
        assert_eq!(md.model_identifiers(), ["m_me", "m"]);
        assert_eq!(
            md.capability("CoSimulation", "canHandleVariableCommunicationStepSize"),
            Some("true")
        );
        assert_eq!(
            md.capability("ModelExchange", "canHandleVariableCommunicationStepSize"),
            None
        );
        assert_eq!(md.variable("z").and_then(|v| v.derivative), Some(2));
        assert_eq!(
            md.derivatives,
            [Unknown {
                index: 3,
                dependencies: Some(vec![2])
            }]
        );
        assert_eq!(
            md.initial_unknowns,
            [Unknown {
                index: 2,
                dependencies: None
            }]
        );
        // A section's index outside the variables is refused with its line, like Outputs'.
        let bad = text.replace(
            r#"<Unknown index="2"/></InitialUnknowns>"#,
            r#"<Unknown index="9"/></InitialUnknowns>"#,
        );
        let e = ModelDescription::parse(&bad).expect_err("index out of range");
        assert!(
            e.to_string()
                .contains("InitialUnknowns/Unknown has no index within 1..3"),
            "{e}"
        );
    }

    #[test]
    fn ranges_come_from_the_variable_its_declared_type_or_the_enumeration_items() {
        let text = GOOD
            .replace(
                "<CoSimulation",
                r#"<TypeDefinitions>
    <SimpleType name="Speed"><Real unit="m/s" min="0" max="25"/></SimpleType>
    <SimpleType name="Mode"><Enumeration><Item name="a" value="1"/><Item name="b" value="3"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <CoSimulation"#,
            )
            .replace(
                r#"<Real start="0"/>"#,
                r#"<Real declaredType="Speed" max="20" start="0"/>"#,
            )
            .replace(
                "</ModelVariables>",
                r#"<ScalarVariable name="mode" valueReference="4" causality="parameter" variability="fixed"><Enumeration declaredType="Mode" start="1"/></ScalarVariable>
  </ModelVariables>"#,
            );
        let md = ModelDescription::parse(&text).expect("parses");
        let u = md.variable("u").expect("u");
        assert_eq!(
            (u.min, u.max, u.unit.as_deref()),
            (Some(0.0), Some(20.0), Some("m/s"))
        );
        assert_eq!(
            u.out_of_range(21.0).as_deref(),
            Some("21 is above its declared max 20 m/s")
        );
        assert_eq!(
            u.out_of_range(-1.0).as_deref(),
            Some("-1 is below its declared min 0 m/s")
        );
        assert_eq!(u.out_of_range(20.0), None);
        let mode = md.variable("mode").expect("mode");
        assert_eq!((mode.min, mode.max), (Some(1.0), Some(3.0)));
        let y = md.variable("y").expect("y");
        assert_eq!((y.min, y.max), (None, None));
    }

    #[test]
    fn a_truncated_file_names_its_line() {
        let cut = &GOOD[..GOOD.find("<ScalarVariable name=\"z\"").expect("z")];
        match ModelDescription::parse(cut) {
            Err(DescriptionError::Xml { line, .. }) => assert!(line >= 6, "line {line}"),
            other => panic!("expected an XML error, got {other:?}"),
        }
    }

    #[test]
    fn missing_guid_and_bad_value_reference_are_content_errors() {
        let no_guid = GOOD.replace(" guid=\"{1}\"", "");
        assert!(matches!(
            ModelDescription::parse(&no_guid),
            Err(DescriptionError::Content { line: 2, .. })
        ));
        let bad_vr = GOOD.replace("valueReference=\"2\"", "valueReference=\"two\"");
        let err = ModelDescription::parse(&bad_vr).expect_err("refused");
        assert!(
            err.to_string().contains("line 6") && err.to_string().contains("y"),
            "{err}"
        );
    }
}
