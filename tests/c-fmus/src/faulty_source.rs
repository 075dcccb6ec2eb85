//! `faulty_source`, a failing sensor as an FMI 2.0 Co-Simulation FMU written by hand in C
//! (`tests/c/fmu/faulty_source.c`, `tests/c/fmu/faulty_source.modelDescription.xml`): output
//! `y` equals the parameter `value` until time reaches the parameter `t_fail`, then it is NaN
//! (and the Boolean output `failed` turns true). Fed into heli.fmu it makes heli refuse an
//! input with fmi2Error in the middle of a run, which is what the master's failure handling
//! is tested with.

use std::path::{Path, PathBuf};

use crate::{build_fmu, compile_shared_library, declared_guid, fmi2_headers, source_dir};

/// The FMU's `modelIdentifier` (and the name of its binary and archive).
pub const MODEL_IDENTIFIER: &str = "faulty_source";

/// The GUID of the model description and the C source.
pub const GUID: &str = "{9d4c2b7e-3f1a-4e85-b6d0-5a8c1e2f7b93}";

/// The `-D` flag that leaves `fmi2DoStep` out of the binary (an FMU importers must refuse).
pub const WITHOUT_DO_STEP: &str = "-DFAULTY_SOURCE_WITHOUT_DO_STEP";

/// The `-D` flag that makes the FMU abort its process when the sensor fails, instead of
/// turning `y` to NaN (an FMU crash, which a campaign must survive).
pub const CRASH: &str = "-DFAULTY_SOURCE_CRASH";

/// The model description text; panics if it is missing.
pub fn model_description() -> String {
    let path = source_dir().join("faulty_source.modelDescription.xml");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Compiles `faulty_source.c` into the shared library `output` with the `-D` flags `defines`
/// (e.g. [`WITHOUT_DO_STEP`]); panics if compiling fails or if the source and the model
/// description disagree on the GUID.
pub fn compile(output: &Path, defines: &[&str]) {
    let source = source_dir().join("faulty_source.c");
    let code =
        std::fs::read_to_string(&source).unwrap_or_else(|e| panic!("{}: {e}", source.display()));
    assert!(
        code.contains(&format!("#define GUID \"{GUID}\"")),
        "{} does not define the GUID {GUID}",
        source.display()
    );
    assert_eq!(
        declared_guid(&model_description()),
        Some(GUID),
        "the model description's GUID"
    );
    compile_shared_library(
        &[&source, &source_dir().join("unsupported.c")],
        &[&fmi2_headers(), &source_dir()],
        output,
        defines,
    );
}

/// Builds `out_dir/<file_name>` from the C source compiled with `defines` and returns its
/// path.
pub fn build_with(out_dir: &Path, file_name: &str, defines: &[&str]) -> PathBuf {
    build_fmu(
        out_dir,
        file_name,
        MODEL_IDENTIFIER,
        &model_description(),
        |library| compile(library, defines),
    )
}

/// Builds `out_dir/faulty_source.fmu` and returns its path.
pub fn build(out_dir: &Path) -> PathBuf {
    build_with(out_dir, &format!("{MODEL_IDENTIFIER}.fmu"), &[])
}
