//! `cosim inspect`: an FMU's identity, capabilities, default experiment and variables.

use std::path::Path;

use master::error::CosimError;
use master::fmu::Fmu;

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
            "Co-Simulation: modelIdentifier {}, variable step {}, get/set state {}, serialize state {}, directional derivatives {}",
            cs.model_identifier,
            cs.variable_step,
            cs.can_get_and_set_state,
            cs.can_serialize_state,
            cs.directional_derivatives
        );
    }
    say!(
        "Model Exchange: {}",
        if md.model_exchange { "yes" } else { "no" }
    );
    if let Some(e) = md.default_experiment {
        say!(
            "Default experiment: start {:?}, stop {:?}, step {:?}, tolerance {:?}",
            e.start,
            e.stop,
            e.step,
            e.tolerance
        );
    }
    say!(
        "\n{:<34} {:>5} {:<20} {:<11} {:<8} {:<10} {:>12}  description",
        "name",
        "vr",
        "causality",
        "variability",
        "type",
        "unit",
        "start"
    );
    for v in &md.variables {
        say!(
            "{:<34} {:>5} {:<20} {:<11} {:<8} {:<10} {:>12}  {}",
            v.name,
            v.vr,
            v.causality,
            v.variability,
            v.var_type.name(),
            v.unit.as_deref().unwrap_or(""),
            v.start.as_deref().unwrap_or(""),
            v.description.as_deref().unwrap_or("")
        );
    }
    Ok(())
}
