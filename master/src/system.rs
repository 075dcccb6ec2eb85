//! A system resolved against its FMUs: every connector, connection and parameter checked
//! for existence, causality and type, and the Gauss-Seidel order derived.

use std::path::{Path, PathBuf};

use crate::error::CosimError;
use crate::fmu::Fmu;
use crate::fmu::description::{VarType, Variable};
use crate::ssp::{self, ConnectorKind, ParameterValue, SystemFiles};

/// One end of a connection.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Endpoint {
    /// Variable `variable` (index into the FMU's variables) of component `component`.
    Component {
        /// Component index.
        component: usize,
        /// Variable index (0-based) in the FMU's model description.
        variable: usize,
    },
    /// A connector of the system itself.
    System {
        /// Index into the system's connectors.
        connector: usize,
    },
}

/// A checked connection.
#[derive(Debug, Clone, PartialEq)]
pub struct Link {
    /// Where the value comes from.
    pub from: Endpoint,
    /// Where it goes.
    pub to: Endpoint,
    /// Line in the SSD.
    pub line: usize,
}

/// A component with its FMU loaded.
#[derive(Debug)]
pub struct ComponentSpec {
    /// Instance name.
    pub name: String,
    /// The FMU file.
    pub path: PathBuf,
    /// Where the FMU came from, as a user finds it (`system.ssp!resources/x.fmu`).
    pub shown_path: String,
    /// The loaded FMU.
    pub fmu: Fmu,
    /// Declared connectors, resolved to variable indices, in SSD order.
    pub connectors: Vec<usize>,
    /// Parameter values from the SSD bindings: (variable index, value, origin).
    pub parameters: Vec<(usize, ParameterValue, String)>,
}

/// A system connector.
#[derive(Debug, Clone, PartialEq)]
pub struct SystemConnector {
    /// Name.
    pub name: String,
    /// Kind.
    pub kind: ConnectorKind,
}

/// A system ready to instantiate.
#[derive(Debug)]
pub struct ResolvedSystem {
    /// The SSD's name.
    pub name: String,
    /// The file the user gave.
    pub origin: PathBuf,
    /// Components in SSD order.
    pub components: Vec<ComponentSpec>,
    /// System connectors in SSD order.
    pub connectors: Vec<SystemConnector>,
    /// Connections in SSD order.
    pub links: Vec<Link>,
    /// DefaultExperiment start.
    pub start_time: Option<f64>,
    /// DefaultExperiment stop.
    pub stop_time: Option<f64>,
    _files: SystemFiles,
}

fn compatible(a: VarType, b: VarType) -> bool {
    use VarType::*;
    matches!(
        (a, b),
        (Real, Real) | (Integer | Enumeration, Integer | Enumeration) | (Boolean, Boolean)
    )
}

fn ssd_type(name: &str) -> Option<VarType> {
    Some(match name {
        "Real" => VarType::Real,
        "Integer" => VarType::Integer,
        "Boolean" => VarType::Boolean,
        "String" => VarType::String,
        "Enumeration" => VarType::Enumeration,
        _ => return None,
    })
}

fn causality_fits(kind: ConnectorKind, variable: &Variable) -> bool {
    match kind {
        ConnectorKind::Input => variable.causality == "input",
        ConnectorKind::Output => variable.causality == "output",
        ConnectorKind::Parameter => variable.causality == "parameter",
        ConnectorKind::CalculatedParameter => variable.causality == "calculatedParameter",
        ConnectorKind::Inout => matches!(variable.causality.as_str(), "input" | "output"),
    }
}

impl ResolvedSystem {
    /// Reads the system at `path`, opens every FMU (sources resolve against the system, then
    /// `search`) and checks every name, causality and type.
    pub fn load(path: &Path, search: &[PathBuf]) -> Result<Self, CosimError> {
        let (files, structure) = ssp::read_system(path)?;
        let sys = &structure.system;
        let invalid = |m: String| CosimError::Invalid(format!("{}: {m}", path.display()));
        let mut components = Vec::new();
        for c in &sys.components {
            if let Some(why) = files.refuse_source(&c.source) {
                return Err(invalid(format!(
                    "component {} (line {}): {why}",
                    c.name, c.line
                )));
            }
            let fmu_path = files.resolve(&c.source, search).ok_or_else(|| {
                invalid(format!(
                    "component {} (line {}): FMU \"{}\" not found beside the system{}",
                    c.name,
                    c.line,
                    c.source,
                    if search.is_empty() {
                        String::new()
                    } else {
                        format!(
                            " nor in {}",
                            search
                                .iter()
                                .map(|p| p.display().to_string())
                                .collect::<Vec<_>>()
                                .join(", ")
                        )
                    }
                ))
            })?;
            let shown_path = files.shown(&fmu_path);
            let fmu = Fmu::open_as(&fmu_path, Path::new(&shown_path))?;
            let md = fmu.description();
            let mut connectors = Vec::new();
            for conn in &c.connectors {
                let index = md
                    .variables
                    .iter()
                    .position(|v| v.name == conn.name)
                    .ok_or_else(|| {
                        invalid(format!(
                            "component {} (line {}): connector {} is not a variable of {shown_path}",
                            c.name, conn.line, conn.name,
                        ))
                    })?;
                let v = &md.variables[index];
                if !causality_fits(conn.kind, v) {
                    return Err(invalid(format!(
                        "component {} (line {}): connector {} is declared {} but the FMU variable has causality {}",
                        c.name,
                        conn.line,
                        conn.name,
                        conn.kind.name(),
                        v.causality
                    )));
                }
                if let Some(t) = conn.type_name.as_deref().and_then(ssd_type)
                    && !compatible(t, v.var_type)
                {
                    return Err(invalid(format!(
                        "component {} (line {}): connector {} is declared {} but the FMU variable is {}",
                        c.name,
                        conn.line,
                        conn.name,
                        t.name(),
                        v.var_type.name()
                    )));
                }
                connectors.push(index);
            }
            components.push(ComponentSpec {
                name: c.name.clone(),
                shown_path,
                path: fmu_path,
                fmu,
                connectors,
                parameters: Vec::new(),
            });
        }
        for p in &structure.parameters {
            let Some(component) = components.iter_mut().find(|c| c.name == p.component) else {
                return Err(invalid(format!(
                    "{}: parameter for unknown component {}",
                    p.origin, p.component
                )));
            };
            let md = component.fmu.description();
            let index = md
                .variables
                .iter()
                .position(|v| v.name == p.variable)
                .ok_or_else(|| {
                    invalid(format!(
                        "{}: {} has no variable {}",
                        p.origin, component.name, p.variable
                    ))
                })?;
            let v = &md.variables[index];
            if !(v.causality == "parameter" || (v.causality == "input")) {
                return Err(invalid(format!(
                    "{}: {}.{} has causality {}; only parameters and inputs take values before initialization",
                    p.origin, component.name, p.variable, v.causality
                )));
            }
            if let Some(why) = crate::scenario::Value::from(p.value.clone()).refusal(v) {
                return Err(invalid(format!(
                    "{}: {}.{}: {why}",
                    p.origin, component.name, p.variable
                )));
            }
            component
                .parameters
                .push((index, p.value.clone(), p.origin.clone()));
        }
        let connectors: Vec<SystemConnector> = sys
            .connectors
            .iter()
            .map(|c| SystemConnector {
                name: c.name.clone(),
                kind: c.kind,
            })
            .collect();
        let mut links: Vec<Link> = Vec::new();
        for conn in &sys.connections {
            let at = format!("connection at line {}", conn.line);
            let endpoint =
                |element: &Option<String>,
                 connector: &str|
                 -> Result<(Endpoint, Option<VarType>, bool, bool), CosimError> {
                    match element {
                        None => {
                            let i = connectors.iter().position(|c| c.name == connector).ok_or_else(|| {
                            invalid(format!(
                                "{at}: the system has no connector {connector} (system connectors: {})",
                                list(connectors.iter().map(|c| c.name.as_str()))
                            ))
                        })?;
                            let k = connectors[i].kind;
                            // A system input feeds components; a system output is fed by them.
                            let (source, sink) = (
                                matches!(
                                    k,
                                    ConnectorKind::Input
                                        | ConnectorKind::Inout
                                        | ConnectorKind::Parameter
                                ),
                                matches!(k, ConnectorKind::Output | ConnectorKind::Inout),
                            );
                            let ty = sys.connectors[i].type_name.as_deref().and_then(ssd_type);
                            Ok((Endpoint::System { connector: i }, ty, source, sink))
                        }
                        Some(name) => {
                            let ci = components.iter().position(|c| &c.name == name).ok_or_else(
                                || {
                                    invalid(format!(
                                        "{at}: no component {name} in the system (components: {})",
                                        list(components.iter().map(|c| c.name.as_str()))
                                    ))
                                },
                            )?;
                            let md = components[ci].fmu.description();
                            let vi = md
                                .variables
                                .iter()
                                .position(|v| v.name == connector)
                                .ok_or_else(|| {
                                    invalid(format!(
                                        "{at}: component {name} has no variable {connector}"
                                    ))
                                })?;
                            if !components[ci].connectors.contains(&vi) {
                                return Err(invalid(format!(
                                    "{at}: {name}.{connector} is not declared among {name}'s connectors in the SSD"
                                )));
                            }
                            let v = &md.variables[vi];
                            if v.var_type == VarType::String {
                                return Err(invalid(format!(
                                    "{at}: {name}.{connector} is a String; String connections are not supported"
                                )));
                            }
                            let source = v.causality == "output";
                            let sink = matches!(v.causality.as_str(), "input" | "parameter");
                            Ok((
                                Endpoint::Component {
                                    component: ci,
                                    variable: vi,
                                },
                                Some(v.var_type),
                                source,
                                sink,
                            ))
                        }
                    }
                };
            let (from, from_type, from_source, _) =
                endpoint(&conn.start_element, &conn.start_connector)?;
            let (to, to_type, _, to_sink) = endpoint(&conn.end_element, &conn.end_connector)?;
            let name = |e: &Option<String>, c: &str| match e {
                Some(e) => format!("{e}.{c}"),
                None => c.to_owned(),
            };
            let (from_name, to_name) = (
                name(&conn.start_element, &conn.start_connector),
                name(&conn.end_element, &conn.end_connector),
            );
            if !from_source {
                return Err(invalid(format!(
                    "{at}: {from_name} cannot start a connection (it must be a component output or a system input)"
                )));
            }
            if !to_sink {
                return Err(invalid(format!(
                    "{at}: {to_name} cannot end a connection (it must be a component input or a system output)"
                )));
            }
            if let (Some(a), Some(b)) = (from_type, to_type)
                && !compatible(a, b)
            {
                return Err(invalid(format!(
                    "{at}: {from_name} is {} but {to_name} is {}",
                    a.name(),
                    b.name()
                )));
            }
            if let Some(other) = links.iter().find(|l| l.to == to) {
                return Err(invalid(format!(
                    "{at}: {to_name} is already fed by the connection at line {}",
                    other.line
                )));
            }
            links.push(Link {
                from,
                to,
                line: conn.line,
            });
        }
        Ok(Self {
            name: structure.name.clone(),
            origin: path.to_owned(),
            components,
            connectors,
            links,
            start_time: structure.start_time,
            stop_time: structure.stop_time,
            _files: files,
        })
    }

    /// The display name of an endpoint (`component.variable` or the connector name).
    pub fn endpoint_name(&self, e: Endpoint) -> String {
        match e {
            Endpoint::Component {
                component,
                variable,
            } => {
                let c = &self.components[component];
                format!(
                    "{}.{}",
                    c.name,
                    c.fmu.description().variables[variable].name
                )
            }
            Endpoint::System { connector } => self.connectors[connector].name.clone(),
        }
    }
}

fn list<'a>(names: impl Iterator<Item = &'a str>) -> String {
    let v: Vec<&str> = names.collect();
    if v.is_empty() {
        "none".into()
    } else {
        v.join(", ")
    }
}
