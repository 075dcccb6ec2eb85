//! `SystemStructure.ssd` (SSP 1.0): components, connectors, connections, parameter bindings
//! (inline or in `.ssv` files) and the default experiment.

use std::path::Path;

use super::SspError;
use crate::xml::{self, Element, XmlError};

/// The role of a connector.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum ConnectorKind {
    /// `input`.
    Input,
    /// `output`.
    Output,
    /// `parameter`.
    Parameter,
    /// `calculatedParameter`.
    CalculatedParameter,
    /// `inout` (SSP 1.0 system connectors).
    Inout,
}

impl ConnectorKind {
    fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "input" => Self::Input,
            "output" => Self::Output,
            "parameter" => Self::Parameter,
            "calculatedParameter" => Self::CalculatedParameter,
            "inout" => Self::Inout,
            _ => return None,
        })
    }

    /// The SSP name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Input => "input",
            Self::Output => "output",
            Self::Parameter => "parameter",
            Self::CalculatedParameter => "calculatedParameter",
            Self::Inout => "inout",
        }
    }
}

/// A connector of the system or of a component.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Connector {
    /// Name (for a component: the FMU variable).
    pub name: String,
    /// Kind.
    pub kind: ConnectorKind,
    /// Declared type (`Real`, `Integer`, `Boolean`, `String`, `Enumeration`), if any.
    pub type_name: Option<String>,
    /// Line in the SSD.
    pub line: usize,
}

/// A parameter value from a binding.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum ParameterValue {
    /// `ssv:Real`.
    Real(f64),
    /// `ssv:Integer` (and Enumeration).
    Integer(i64),
    /// `ssv:Boolean`.
    Boolean(bool),
    /// `ssv:String`.
    String(String),
}

/// A parameter binding entry, resolved to a component variable.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Parameter {
    /// Component the parameter belongs to.
    pub component: String,
    /// Variable name within the component.
    pub variable: String,
    /// Value.
    pub value: ParameterValue,
    /// Where it was declared (file and line).
    pub origin: String,
}

/// A component (FMU) of the system.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Component {
    /// Instance name.
    pub name: String,
    /// `source` URI of the FMU.
    pub source: String,
    /// Declared connectors.
    pub connectors: Vec<Connector>,
    /// Line in the SSD.
    pub line: usize,
}

/// A connection; `None` elements are the system's own connectors.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Connection {
    /// Start element (component) or `None` for a system connector.
    pub start_element: Option<String>,
    /// Start connector.
    pub start_connector: String,
    /// End element or `None` for a system connector.
    pub end_element: Option<String>,
    /// End connector.
    pub end_connector: String,
    /// Line in the SSD.
    pub line: usize,
}

/// The top-level system.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct System {
    /// Name.
    pub name: String,
    /// System-level connectors.
    pub connectors: Vec<Connector>,
    /// Components in document order.
    pub components: Vec<Component>,
    /// Connections in document order.
    pub connections: Vec<Connection>,
}

/// A whole system structure description.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SystemStructure {
    /// The SSD's `name`.
    pub name: String,
    /// The system.
    pub system: System,
    /// Every parameter binding, resolved to component variables, in document order.
    pub parameters: Vec<Parameter>,
    /// `DefaultExperiment` start time.
    pub start_time: Option<f64>,
    /// `DefaultExperiment` stop time.
    pub stop_time: Option<f64>,
}

fn fail(file: &str, e: XmlError) -> SspError {
    SspError::Xml {
        file: file.to_owned(),
        line: e.line,
        message: e.message,
    }
}

fn connectors(el: &Element, file: &str) -> Result<Vec<Connector>, SspError> {
    el.nested("Connectors", "Connector")
        .map(|c| {
            let name = c
                .attr("name")
                .ok_or_else(|| fail(file, c.error("a Connector has no name")))?;
            let kind_text = c
                .attr("kind")
                .ok_or_else(|| fail(file, c.error(format!("connector {name} has no kind"))))?;
            let kind = ConnectorKind::parse(kind_text).ok_or_else(|| {
                fail(
                    file,
                    c.error(format!(
                        "connector {name}: kind \"{kind_text}\" is not one of input, output, parameter, calculatedParameter, inout"
                    )),
                )
            })?;
            let type_name = c
                .children
                .iter()
                .find(|t| matches!(t.name.as_str(), "Real" | "Integer" | "Boolean" | "String" | "Enumeration"))
                .map(|t| t.name.clone());
            Ok(Connector {
                name: name.to_owned(),
                kind,
                type_name,
                line: c.line,
            })
        })
        .collect()
}

fn parameter_value(p: &Element, file: &str) -> Result<ParameterValue, SspError> {
    let name = p.attr("name").unwrap_or("?");
    let entry = p.children.first().ok_or_else(|| {
        fail(
            file,
            p.error(format!("parameter {name} has no value element")),
        )
    })?;
    let value = entry.attr("value").ok_or_else(|| {
        fail(
            file,
            entry.error(format!("parameter {name} has no value attribute")),
        )
    })?;
    let bad = |what: &str| {
        fail(
            file,
            entry.error(format!(
                "parameter {name}: \"{value}\" is not a valid {what}"
            )),
        )
    };
    Ok(match entry.name.as_str() {
        "Real" => ParameterValue::Real(value.trim().parse().map_err(|_| bad("Real"))?),
        "Integer" | "Enumeration" => {
            ParameterValue::Integer(value.trim().parse().map_err(|_| bad("Integer"))?)
        }
        "Boolean" => ParameterValue::Boolean(match value.trim() {
            "true" | "1" => true,
            "false" | "0" => false,
            _ => return Err(bad("Boolean")),
        }),
        "String" => ParameterValue::String(value.to_owned()),
        other => {
            return Err(fail(
                file,
                entry.error(format!("parameter {name}: type {other} is not supported")),
            ));
        }
    })
}

/// The parameters of a `ParameterSet` element, as (name, value, line).
fn parameter_set(
    set: &Element,
    file: &str,
) -> Result<Vec<(String, ParameterValue, usize)>, SspError> {
    set.nested("Parameters", "Parameter")
        .map(|p| {
            let name = p
                .attr("name")
                .ok_or_else(|| fail(file, p.error("a Parameter has no name")))?;
            Ok((name.to_owned(), parameter_value(p, file)?, p.line))
        })
        .collect()
}

/// The parameter sets of every `ParameterBinding` of `el` (inline and referenced).
fn bindings(
    el: &Element,
    file: &str,
    base: &Path,
) -> Result<Vec<(String, ParameterValue, String)>, SspError> {
    let mut out = Vec::new();
    for b in el.nested("ParameterBindings", "ParameterBinding") {
        let prefix = b.attr("prefix").unwrap_or("");
        let mut add = |entries: Vec<(String, ParameterValue, usize)>, origin: &str| {
            for (name, value, line) in entries {
                let name = name.strip_prefix(prefix).unwrap_or(&name).to_owned();
                out.push((name, value, format!("{origin}: line {line}")));
            }
        };
        if let Some(source) = b.attr("source") {
            let path = base.join(source.strip_prefix("file:").unwrap_or(source));
            let text = std::fs::read_to_string(&path).map_err(|e| SspError::Reference {
                file: file.to_owned(),
                what: "parameter values",
                reference: source.to_owned(),
                message: e.to_string(),
            })?;
            let root = xml::parse(&text).map_err(|e| fail(source, e))?;
            if root.name != "ParameterSet" {
                return Err(fail(
                    source,
                    root.error(format!(
                        "the root element is <{}>, not <ssv:ParameterSet>",
                        root.name
                    )),
                ));
            }
            add(parameter_set(&root, source)?, source);
        }
        for set in b.nested("ParameterValues", "ParameterSet") {
            add(parameter_set(set, file)?, file);
        }
    }
    Ok(out)
}

/// Parses the SSD `text` (named `file` in messages); `base` resolves referenced files.
pub fn parse(text: &str, file: &str, base: &Path) -> Result<SystemStructure, SspError> {
    let root = xml::parse(text).map_err(|e| fail(file, e))?;
    if root.name != "SystemStructureDescription" {
        return Err(fail(
            file,
            root.error(format!(
                "the root element is <{}>, not <ssd:SystemStructureDescription>",
                root.name
            )),
        ));
    }
    match root.attr("version") {
        Some("1.0") => {}
        Some(other) => {
            return Err(fail(
                file,
                root.error(format!(
                    "SSP version \"{other}\" is not supported (only \"1.0\")"
                )),
            ));
        }
        None => {
            return Err(fail(
                file,
                root.error("the description has no version (only SSP \"1.0\" is supported)"),
            ));
        }
    }
    let sys = root
        .child("System")
        .ok_or_else(|| fail(file, root.error("the description has no <ssd:System>")))?;
    let elements = sys.child("Elements");
    if let Some(nested) = elements.and_then(|e| e.child("System")) {
        return Err(fail(
            file,
            nested.error("nested systems are not supported; flatten the system"),
        ));
    }
    let mut components = Vec::new();
    let mut parameters = Vec::new();
    for c in sys.nested("Elements", "Component") {
        let name = c
            .attr("name")
            .ok_or_else(|| fail(file, c.error("a Component has no name")))?
            .to_owned();
        let source = c
            .attr("source")
            .ok_or_else(|| fail(file, c.error(format!("component {name} has no source"))))?
            .to_owned();
        if components.iter().any(|k: &Component| k.name == name) {
            return Err(fail(
                file,
                c.error(format!("two components are called {name}")),
            ));
        }
        for (variable, value, origin) in bindings(c, file, base)? {
            parameters.push(Parameter {
                component: name.clone(),
                variable,
                value,
                origin,
            });
        }
        components.push(Component {
            connectors: connectors(c, file)?,
            name,
            source,
            line: c.line,
        });
    }
    // System-level bindings name parameters as <component>.<variable>.
    for (qualified, value, origin) in bindings(sys, file, base)? {
        let component = components
            .iter()
            .filter(|c| qualified.starts_with(&format!("{}.", c.name)))
            .max_by_key(|c| c.name.len())
            .ok_or_else(|| {
                SspError::Other(format!(
                    "{origin}: parameter {qualified} names no component (system-level parameters are <component>.<variable>)"
                ))
            })?;
        parameters.push(Parameter {
            component: component.name.clone(),
            variable: qualified[component.name.len() + 1..].to_owned(),
            value,
            origin,
        });
    }
    let mut connections = Vec::new();
    for c in sys.nested("Connections", "Connection") {
        let need = |k: &str| {
            c.attr(k)
                .map(str::to_owned)
                .ok_or_else(|| fail(file, c.error(format!("a Connection has no {k}"))))
        };
        connections.push(Connection {
            start_element: c.attr("startElement").map(str::to_owned),
            start_connector: need("startConnector")?,
            end_element: c.attr("endElement").map(str::to_owned),
            end_connector: need("endConnector")?,
            line: c.line,
        });
    }
    let (mut start_time, mut stop_time) = (None, None);
    if let Some(de) = root.child("DefaultExperiment") {
        start_time = de.number("startTime").map_err(|e| fail(file, e))?;
        stop_time = de.number("stopTime").map_err(|e| fail(file, e))?;
    }
    Ok(SystemStructure {
        name: root.attr("name").unwrap_or("system").to_owned(),
        system: System {
            name: sys.attr("name").unwrap_or("system").to_owned(),
            connectors: connectors(sys, file)?,
            components,
            connections,
        },
        parameters,
        start_time,
        stop_time,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="loop">
  <ssd:System name="root">
    <ssd:Connectors><ssd:Connector name="phi_cmd" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors>
    <ssd:Elements>
      <ssd:Component name="heli" source="resources/heli.fmu">
        <ssd:Connectors>
          <ssd:Connector name="phi" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="delta_lat" kind="input"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
            <ssv:Parameter name="trim_speed"><ssv:Real value="10"/></ssv:Parameter>
            <ssv:Parameter name="seed"><ssv:Integer value="7"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startConnector="phi_cmd" endElement="heli" endConnector="delta_lat"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="5"/>
</ssd:SystemStructureDescription>"#;

    #[test]
    fn reads_components_connections_bindings_and_experiment() {
        let s = parse(SSD, "test.ssd", Path::new(".")).expect("parses");
        assert_eq!(s.system.components.len(), 1);
        assert_eq!(s.system.connectors[0].kind, ConnectorKind::Input);
        assert_eq!(s.system.connections[0].start_element, None);
        assert_eq!(s.parameters.len(), 2);
        assert_eq!(s.parameters[0].value, ParameterValue::Real(10.0));
        assert_eq!(s.parameters[1].value, ParameterValue::Integer(7));
        assert_eq!(s.stop_time, Some(5.0));
    }

    #[test]
    fn errors_name_the_file_and_line() {
        let bad = SSD.replace("kind=\"output\"", "kind=\"outptu\"");
        let e = parse(&bad, "test.ssd", Path::new(".")).expect_err("refused");
        assert!(
            e.to_string().starts_with("test.ssd: line 10:") && e.to_string().contains("outptu"),
            "{e}"
        );
        let v = SSD.replace(
            "version=\"1.0\" name=\"loop\"",
            "version=\"2.0\" name=\"loop\"",
        );
        assert!(parse(&v, "t", Path::new(".")).is_err());
        let r = SSD.replace("<ssv:Real value=\"10\"/>", "<ssv:Real value=\"ten\"/>");
        assert!(
            parse(&r, "t", Path::new("."))
                .expect_err("bad real")
                .to_string()
                .contains("ten")
        );
    }
}
