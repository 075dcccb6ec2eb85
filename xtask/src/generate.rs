//! `modelDescription/<fmu>/modelDescription.xml` written from each FMU's declarations, so the
//! committed contract is always what the code declares (each FMU crate's tests fail when the
//! committed file differs).

use std::path::Path;

use fmi2_export::Fmi2Model;

use crate::package::PackageError;

fn write<M: Fmi2Model>(root: &Path, name: &str) -> Result<bool, PackageError> {
    let xml = fmi2_export::description::render::<M>()
        .map_err(|e| PackageError::Mismatch(format!("{name}: {e}")))?;
    let path = root
        .join("modelDescription")
        .join(name)
        .join("modelDescription.xml");
    if std::fs::read_to_string(&path).ok().as_deref() == Some(xml.as_str()) {
        return Ok(false);
    }
    std::fs::write(&path, xml).map_err(|e| PackageError::Write {
        path: path.clone(),
        message: e.to_string(),
    })?;
    Ok(true)
}

/// Writes the three model descriptions; says which changed.
pub fn model_descriptions(root: &Path) -> Result<(), PackageError> {
    let changed = [
        ("heli", write::<fmu_heli::fmu::HeliFmu>(root, "heli")?),
        (
            "estimator",
            write::<fmu_estimator::fmu::EstimatorFmu>(root, "estimator")?,
        ),
        ("nnrfc", write::<fmu_nnrfc::fmu::NnrfcFmu>(root, "nnrfc")?),
    ];
    for (name, changed) in changed {
        if changed {
            eprintln!(
                "xtask: modelDescription/{name}/modelDescription.xml regenerated from the declarations"
            );
        }
    }
    Ok(())
}
