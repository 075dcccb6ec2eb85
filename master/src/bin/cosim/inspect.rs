//! `cosim inspect`: an FMU's identity, capabilities, default experiment and variables.

use std::path::Path;

use master::error::CosimError;
use master::fmu::Fmu;
use master::show;

/// "can A, B; no C" from (capability, declared) pairs.
fn capabilities(list: &[(&str, bool)]) -> String {
    let names = |has: bool| -> Vec<&str> {
        list.iter()
            .filter(|(_, h)| *h == has)
            .map(|(n, _)| *n)
            .collect()
    };
    let (can, cannot) = (names(true), names(false));
    let mut parts = Vec::new();
    if !can.is_empty() {
        parts.push(format!("can {}", can.join(", ")));
    }
    if !cannot.is_empty() {
        parts.push(format!("no {}", cannot.join(", ")));
    }
    parts.join("; ")
}

/// A declared range as `min .. max` (either side may be absent).
fn range(min: Option<f64>, max: Option<f64>) -> String {
    match (min, max) {
        (None, None) => String::new(),
        (lo, hi) => format!(
            "{} .. {}",
            lo.map(show::number).unwrap_or_default(),
            hi.map(show::number).unwrap_or_default()
        )
        .trim()
        .to_owned(),
    }
}

/// Prints what the FMU at `path` declares.
pub fn inspect(path: &Path) -> Result<(), CosimError> {
    let md = Fmu::describe(path)?;
    say!(
        "{}  (FMI {}, GUID {})",
        md.model_name,
        md.fmi_version,
        md.guid
    );
    if let Some(d) = &md.description {
        say!("{d}");
    }
    if let Some(cs) = &md.co_simulation {
        say!(
            "Co-Simulation: modelIdentifier {}; {}",
            cs.model_identifier,
            capabilities(&[
                ("handle a variable step", cs.variable_step),
                ("get and set its state", cs.can_get_and_set_state),
                ("serialize its state", cs.can_serialize_state),
                ("directional derivatives", cs.directional_derivatives),
            ])
        );
    }
    say!(
        "Model Exchange: {}",
        if md.model_exchange { "yes" } else { "no" }
    );
    if let Some(e) = md.default_experiment {
        let parts: Vec<String> = [
            ("start", e.start, " s"),
            ("stop", e.stop, " s"),
            ("step", e.step, " s"),
            ("tolerance", e.tolerance, ""),
        ]
        .iter()
        .filter_map(|(name, value, unit)| {
            value.map(|v| format!("{name} {}{unit}", show::number(v)))
        })
        .collect();
        if !parts.is_empty() {
            say!("Default experiment: {}", parts.join(", "));
        }
    }
    say!(
        "\n{:<34} {:>5} {:<20} {:<11} {:<8} {:<10} {:>12} {:<16}  description",
        "name",
        "vr",
        "causality",
        "variability",
        "type",
        "unit",
        "start",
        "range"
    );
    for v in &md.variables {
        say!(
            "{:<34} {:>5} {:<20} {:<11} {:<8} {:<10} {:>12} {:<16}  {}",
            v.name,
            v.vr,
            v.causality,
            v.variability,
            v.var_type.name(),
            v.unit.as_deref().unwrap_or(""),
            v.start.as_deref().unwrap_or(""),
            range(v.min, v.max),
            v.description.as_deref().unwrap_or("")
        );
    }
    Ok(())
}
