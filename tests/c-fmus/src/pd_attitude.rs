//! `pd_attitude` (`tests/c/fmu/pd_attitude.c`, `modelDescription.xml`): a stateless
//! proportional-derivative attitude stabilizer. It costs next to nothing per step, which
//! makes it the FMU for measuring a master's own overhead.

use std::path::{Path, PathBuf};

use crate::{build_fmu, compile_shared_library, declared_guid, fmi2_headers, source_dir};

/// The FMU's `modelIdentifier` (and the name of its binary and archive).
pub const MODEL_IDENTIFIER: &str = "pd_attitude";

/// The model description text; panics if it is missing.
pub fn model_description() -> String {
    let path = source_dir().join("modelDescription.xml");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Compiles `pd_attitude.c` into the shared library `output`; panics with the compiler's
/// messages on failure, or if the source and the model description disagree on the GUID or
/// the model identifier.
pub fn compile(output: &Path) {
    let source = source_dir().join("pd_attitude.c");
    let md = model_description();
    let guid = declared_guid(&md).unwrap_or_else(|| panic!("modelDescription.xml has no guid"));
    let code =
        std::fs::read_to_string(&source).unwrap_or_else(|e| panic!("{}: {e}", source.display()));
    assert!(
        code.contains(&format!("#define GUID \"{guid}\"")),
        "{} does not define the GUID {guid} of modelDescription.xml",
        source.display()
    );
    assert!(
        md.contains(&format!("modelIdentifier=\"{MODEL_IDENTIFIER}\"")),
        "modelDescription.xml does not name the model identifier {MODEL_IDENTIFIER}"
    );
    compile_shared_library(
        &[&source, &source_dir().join("unsupported.c")],
        &[&fmi2_headers(), &source_dir()],
        output,
        &[],
    );
}

/// Builds `out_dir/pd_attitude.fmu` and returns its path.
pub fn build(out_dir: &Path) -> PathBuf {
    build_fmu(
        out_dir,
        &format!("{MODEL_IDENTIFIER}.fmu"),
        MODEL_IDENTIFIER,
        &model_description(),
        compile,
    )
}
