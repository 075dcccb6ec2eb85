//! Nominal values of parameters, for samples drawn relative to them (`relative = true`: a
//! drawn 1.2 is 20% above nominal): the scenario's `[parameters]` value if it sets one,
//! else the system's parameter binding, else the FMU's declared start.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use super::CampaignError;
use crate::ssp::ParameterValue;
use crate::system::ResolvedSystem;

/// The system's nominal value of each of `names` (`component.variable`): its binding, else
/// the FMU's start; an error names a parameter that has no numeric one.
pub fn system_nominals(
    system: &Path,
    search: &[PathBuf],
    names: &BTreeSet<String>,
) -> Result<BTreeMap<String, f64>, CampaignError> {
    if names.is_empty() {
        return Ok(BTreeMap::new());
    }
    let invalid = |message: String| CampaignError::Invalid {
        path: system.to_owned(),
        message,
    };
    let resolved = ResolvedSystem::load(system, search).map_err(|e| invalid(e.to_string()))?;
    let mut out = BTreeMap::new();
    for name in names {
        let (component, variable) = name
            .split_once('.')
            .ok_or_else(|| invalid(format!("{name} is not component.variable")))?;
        let c = resolved
            .components
            .iter()
            .find(|c| c.name == component)
            .ok_or_else(|| invalid(format!("{name}: the system has no component {component}")))?;
        let description = c.fmu.description();
        let index = description
            .variables
            .iter()
            .position(|v| v.name == variable)
            .ok_or_else(|| invalid(format!("{name}: {component} has no variable {variable}")))?;
        let bound = c.parameters.iter().find(|(i, _, _)| *i == index);
        let value = match bound {
            Some((_, ParameterValue::Real(x), _)) => Some(*x),
            Some((_, ParameterValue::Integer(i), _)) => Some(*i as f64),
            Some(_) => None,
            None => description.variables[index]
                .start
                .as_deref()
                .and_then(|s| s.trim().parse::<f64>().ok()),
        };
        let value = value.ok_or_else(|| {
            invalid(format!(
                "{name}: no numeric start value or binding to draw relative to"
            ))
        })?;
        out.insert(name.clone(), value);
    }
    Ok(out)
}

/// The nominal value of `name` for a scenario whose document is `base`: its own
/// `[parameters]` value if numeric, else the system's.
pub fn nominal(base: &toml::Table, system: &BTreeMap<String, f64>, name: &str) -> Option<f64> {
    let own = base
        .get("parameters")
        .and_then(|p| p.get(name))
        .and_then(|v| match v {
            toml::Value::Float(x) => Some(*x),
            toml::Value::Integer(i) => Some(*i as f64),
            _ => None,
        });
    own.or_else(|| system.get(name).copied())
}
