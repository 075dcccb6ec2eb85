//! The facts of a `modelDescription.xml` the consistency tests compare with the Rust side.

use fmi2_export::{Start, VarType, VariableTable};
use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};

/// One `ScalarVariable`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct XmlVariable {
    /// 1-based index in `ModelVariables`.
    pub index: usize,
    /// `name`.
    pub name: String,
    /// `valueReference`.
    pub vr: u32,
    /// `causality` (default local).
    pub causality: String,
    /// `variability` (default continuous).
    pub variability: String,
    /// `description` (empty when absent).
    pub description: String,
    /// `initial`, if given.
    pub initial: Option<String>,
    /// Element name: Real, Integer, Boolean or String.
    pub kind: String,
    /// `start`, if given.
    pub start: Option<String>,
    /// `min`, if given.
    pub min: Option<f64>,
    /// `max`, if given.
    pub max: Option<f64>,
    /// `unit`, if given.
    pub unit: Option<String>,
    /// `derivative` (index of the state), if given.
    pub derivative: Option<usize>,
}

/// An `Unknown` of `ModelStructure`.
#[derive(Debug, Clone, PartialEq)]
pub struct XmlUnknown {
    /// `index`.
    pub index: usize,
    /// `dependencies`, `None` when the attribute is absent (depends on everything).
    pub dependencies: Option<Vec<usize>>,
}

/// What the tests read from a model description.
#[derive(Debug, Clone, Default)]
pub struct ModelDescriptionFacts {
    /// `guid`.
    pub guid: String,
    /// `fmiVersion`.
    pub fmi_version: String,
    /// The model identifiers of ModelExchange and CoSimulation.
    pub model_identifiers: Vec<String>,
    /// Declared unit names.
    pub units: Vec<String>,
    /// Declared log categories.
    pub log_categories: Vec<String>,
    /// Variables in order.
    pub variables: Vec<XmlVariable>,
    /// `ModelStructure/Outputs`.
    pub outputs: Vec<XmlUnknown>,
    /// `ModelStructure/Derivatives`.
    pub derivatives: Vec<XmlUnknown>,
    /// `ModelStructure/InitialUnknowns`.
    pub initial_unknowns: Vec<XmlUnknown>,
    /// Attributes of `ModelExchange` and `CoSimulation` (element, key, value).
    pub capabilities: Vec<(String, String, String)>,
}

fn attributes(e: &BytesStart<'_>) -> Vec<(String, String)> {
    e.attributes()
        .filter_map(Result::ok)
        .map(|a| {
            let key = a.key.as_ref().to_owned();
            let value = a
                .normalized_value(quick_xml::XmlVersion::Explicit1_0)
                .map(|v| v.into_owned())
                .unwrap_or_default();
            (key, value)
        })
        .collect()
}

fn attr(list: &[(String, String)], key: &str) -> Option<String> {
    list.iter().find(|(k, _)| k == key).map(|(_, v)| v.clone())
}

impl ModelDescriptionFacts {
    /// The value of capability attribute `key` of interface element `element`
    /// (`CoSimulation`, `ModelExchange`), if declared.
    pub fn capability(&self, element: &str, key: &str) -> Option<&str> {
        self.capabilities
            .iter()
            .find(|(e, k, _)| e == element && k == key)
            .map(|(_, _, v)| v.as_str())
    }

    /// Checks the header every FMU here shares: the GUID, FMI 2.0, the model identifier of
    /// each interface element in order, the standard log categories followed by the model's
    /// own.
    pub fn assert_header(&self, guid: &str, identifiers: &[&str], own_categories: &[&str]) {
        assert_eq!(self.guid, guid);
        assert_eq!(self.fmi_version, "2.0");
        assert_eq!(self.model_identifiers, identifiers);
        let mut categories: Vec<&str> = fmi2_export::logger::STANDARD_CATEGORIES.to_vec();
        categories.extend_from_slice(own_categories);
        assert_eq!(self.log_categories, categories);
    }

    /// Reads the facts; panics with the parser's message on malformed XML.
    pub fn parse(xml: &str) -> Self {
        let mut reader = Reader::from_str(xml);
        let mut facts = Self::default();
        let mut section = String::new();
        let mut current: Option<XmlVariable> = None;
        loop {
            let event = reader.read_event().expect("well-formed model description");
            let (e, empty) = match &event {
                Event::Start(e) => (e.clone(), false),
                Event::Empty(e) => (e.clone(), true),
                Event::End(e) => {
                    let tag = e.name().as_ref().to_owned();
                    if tag == "ScalarVariable"
                        && let Some(v) = current.take()
                    {
                        facts.variables.push(v);
                    }
                    if matches!(tag.as_str(), "Outputs" | "Derivatives" | "InitialUnknowns") {
                        section.clear();
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let tag = e.name().as_ref().to_owned();
            let a = attributes(&e);
            match tag.as_str() {
                "fmiModelDescription" => {
                    facts.guid = attr(&a, "guid").unwrap_or_default();
                    facts.fmi_version = attr(&a, "fmiVersion").unwrap_or_default();
                }
                "ModelExchange" | "CoSimulation" => {
                    facts
                        .model_identifiers
                        .push(attr(&a, "modelIdentifier").unwrap_or_default());
                    for (k, v) in a {
                        facts.capabilities.push((tag.clone(), k, v));
                    }
                }
                "Unit" => facts.units.push(attr(&a, "name").unwrap_or_default()),
                "Category" => facts
                    .log_categories
                    .push(attr(&a, "name").unwrap_or_default()),
                "ScalarVariable" => {
                    let v = XmlVariable {
                        index: facts.variables.len() + 1,
                        name: attr(&a, "name").unwrap_or_default(),
                        vr: attr(&a, "valueReference")
                            .and_then(|s| s.parse().ok())
                            .unwrap_or(u32::MAX),
                        causality: attr(&a, "causality").unwrap_or_else(|| "local".into()),
                        variability: attr(&a, "variability").unwrap_or_else(|| "continuous".into()),
                        description: attr(&a, "description").unwrap_or_default(),
                        initial: attr(&a, "initial"),
                        ..XmlVariable::default()
                    };
                    if empty {
                        facts.variables.push(v);
                    } else {
                        current = Some(v);
                    }
                }
                "Real" | "Integer" | "Boolean" | "String" => {
                    if let Some(v) = current.as_mut() {
                        v.kind = tag.clone();
                        v.start = attr(&a, "start");
                        v.min = attr(&a, "min").and_then(|s| s.parse().ok());
                        v.max = attr(&a, "max").and_then(|s| s.parse().ok());
                        v.unit = attr(&a, "unit");
                        v.derivative = attr(&a, "derivative").and_then(|s| s.parse().ok());
                    }
                }
                "Outputs" | "Derivatives" | "InitialUnknowns" => section = tag.clone(),
                "Unknown" => {
                    let unknown = XmlUnknown {
                        index: attr(&a, "index").and_then(|s| s.parse().ok()).unwrap_or(0),
                        dependencies: attr(&a, "dependencies").map(|d| {
                            d.split_whitespace()
                                .filter_map(|x| x.parse().ok())
                                .collect()
                        }),
                    };
                    match section.as_str() {
                        "Outputs" => facts.outputs.push(unknown),
                        "Derivatives" => facts.derivatives.push(unknown),
                        "InitialUnknowns" => facts.initial_unknowns.push(unknown),
                        _ => {}
                    }
                }
                _ => {}
            }
        }
        facts
    }

    /// The variable with this name.
    pub fn variable(&self, name: &str) -> Option<&XmlVariable> {
        self.variables.iter().find(|v| v.name == name)
    }
}

/// Asserts that the XML's variables are the Rust table's, one by one and in order: name,
/// value reference, type, causality, variability, description, initial, start, bounds, unit,
/// derivative, and that every unit is declared.
pub fn assert_agrees_with_table(f: &ModelDescriptionFacts, table: &VariableTable) {
    assert!(table.problems().is_empty(), "{:?}", table.problems());
    let rust = table.variables();
    assert_eq!(f.variables.len(), rust.len(), "number of variables");
    for (x, r) in f.variables.iter().zip(rust) {
        let at = format!("variable {} ({})", x.index, r.name);
        assert_eq!(
            x.name, r.name,
            "{at}: name (order matters: ModelStructure uses indices)"
        );
        assert_eq!(x.vr, r.vr, "{at}: valueReference");
        assert_eq!(x.kind, r.var_type.name(), "{at}: type");
        assert_eq!(x.causality, r.causality.name(), "{at}: causality");
        assert_eq!(x.variability, r.variability.name(), "{at}: variability");
        assert_eq!(x.description, r.description, "{at}: description");
        let xml_initial = x
            .initial
            .clone()
            .or_else(|| r.effective_initial().map(|i| i.name().to_owned()));
        assert_eq!(
            xml_initial.as_deref(),
            r.effective_initial().map(|i| i.name()),
            "{at}: initial"
        );
        let start = match r.start {
            None => None,
            Some(Start::Real(v)) => Some(v.to_string()),
            Some(Start::Integer(v)) => Some(v.to_string()),
            Some(Start::Boolean(v)) => Some(v.to_string()),
            Some(Start::String(v)) => Some(v.to_owned()),
        };
        match (&x.start, &start) {
            (Some(a), Some(b)) if r.var_type == VarType::Real => {
                let (a, b): (f64, f64) = (
                    a.parse().expect("numeric start"),
                    b.parse().expect("numeric start"),
                );
                assert_eq!(a, b, "{at}: start");
            }
            (a, b) => assert_eq!(a, b, "{at}: start"),
        }
        if r.var_type != VarType::Boolean {
            assert_eq!(x.min, r.min, "{at}: min");
            assert_eq!(x.max, r.max, "{at}: max");
        }
        assert_eq!(x.unit.as_deref(), r.unit, "{at}: unit");
        let state_index = r.derivative_of.and_then(|vr| {
            rust.iter()
                .position(|s| s.vr == vr && s.var_type == VarType::Real)
                .map(|i| i + 1)
        });
        assert_eq!(x.derivative, state_index, "{at}: derivative");
        if let Some(u) = &x.unit {
            assert!(
                f.units.contains(u),
                "{at}: unit {u} is not in UnitDefinitions"
            );
        }
    }
}
