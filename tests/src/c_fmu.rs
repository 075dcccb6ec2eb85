//! `pd_attitude`, an FMI 2.0 Co-Simulation FMU written by hand in C (`tests/c/fmu/`): a
//! stateless proportional-derivative attitude stabilizer built with the system C compiler
//! against the official headers. It shows that importers load FMUs this project's Rust export
//! layer did not produce, and it costs next to nothing per step (for measuring a master's own
//! overhead).

use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::model_description::ModelDescriptionFacts;
use crate::{compile_c, fmi2_headers, workspace_root};

/// The FMU's `modelIdentifier` (and the name of its binary and archive).
pub const MODEL_IDENTIFIER: &str = "pd_attitude";

/// The directory of the C source and the model description.
pub fn source_dir() -> PathBuf {
    workspace_root().join("tests/c/fmu")
}

/// The model description text; panics if it is missing.
pub fn model_description() -> String {
    let path = source_dir().join("modelDescription.xml");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Compiles `pd_attitude.c` into the shared library `output` (C11, warnings as errors, -O2,
/// only the FMI functions exported, no undefined symbols); panics with the compiler's
/// messages on failure, or if the source and the model description disagree on the GUID.
pub fn compile_pd_attitude(output: &Path) {
    let source = source_dir().join("pd_attitude.c");
    let md = model_description();
    let facts = ModelDescriptionFacts::parse(&md);
    let guid = &facts.guid;
    assert!(!guid.is_empty(), "modelDescription.xml has no guid");
    let code =
        std::fs::read_to_string(&source).unwrap_or_else(|e| panic!("{}: {e}", source.display()));
    assert!(
        code.contains(&format!("#define GUID \"{guid}\"")),
        "{} does not define the GUID {guid} of modelDescription.xml",
        source.display()
    );
    assert_eq!(
        facts.model_identifiers,
        [MODEL_IDENTIFIER],
        "the model identifiers of modelDescription.xml"
    );
    // compile_c passes -O1 before these options; the last -O wins.
    compile_c(
        &[&source],
        &[&fmi2_headers()],
        output,
        &[
            "-O2",
            "-fPIC",
            "-shared",
            "-fvisibility=hidden",
            "-Wl,-z,defs",
        ],
    );
}

/// Writes an FMU archive: `modelDescription.xml`, `binaries/linux64/pd_attitude.so` and an
/// empty `resources/`, with fixed timestamps (the same inputs give the same bytes).
pub fn write_fmu(
    fmu: &Path,
    model_description: &[u8],
    binary: &[u8],
) -> zip::result::ZipResult<()> {
    let mut zip = ZipWriter::new(std::fs::File::create(fmu)?);
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    zip.start_file("modelDescription.xml", options)?;
    zip.write_all(model_description)?;
    zip.start_file(format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), options)?;
    zip.write_all(binary)?;
    zip.add_directory("resources/", options)?;
    zip.finish()?;
    Ok(())
}

/// Builds `out_dir/pd_attitude.fmu` from the C source and returns its path; panics with a
/// clear message if compiling or writing fails.
pub fn build_pd_attitude_fmu(out_dir: &Path) -> PathBuf {
    std::fs::create_dir_all(out_dir)
        .unwrap_or_else(|e| panic!("cannot create {}: {e}", out_dir.display()));
    let build = tempfile::tempdir().expect("temporary build directory");
    let library = build.path().join(format!("{MODEL_IDENTIFIER}.so"));
    compile_pd_attitude(&library);
    let binary = std::fs::read(&library).unwrap_or_else(|e| panic!("{}: {e}", library.display()));
    let fmu = out_dir.join(format!("{MODEL_IDENTIFIER}.fmu"));
    write_fmu(&fmu, model_description().as_bytes(), &binary)
        .unwrap_or_else(|e| panic!("writing {}: {e}", fmu.display()));
    fmu
}
