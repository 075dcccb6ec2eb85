//! Shared helpers of the cross-check tests: where the packaged FMUs are, unpacking an FMU,
//! the Python environment and fmi-sim, and a reader of the facts of a model description.
//! (The C test FMUs and the C build helpers are the `c-fmus` crate; the studies, their
//! cases and metrics are the `evaluation` crate.)

pub mod cosim;
pub mod model_description;

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

/// The workspace root.
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from(".."))
}

/// The packaged FMU `target/fmu/<name>.fmu`; panics with the command that builds it.
pub fn fmu_path(name: &str) -> PathBuf {
    let path = workspace_root()
        .join("target/fmu")
        .join(format!("{name}.fmu"));
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask package` first (`cargo xtask test` does)",
        path.display()
    );
    path
}

/// An FMU unpacked into a private temporary directory.
pub struct Unpacked {
    /// The directory (removed when dropped).
    pub dir: tempfile::TempDir,
    /// The linux64 binary.
    pub binary: PathBuf,
    /// The model description text.
    pub model_description: String,
}

/// Unpacks `target/fmu/<name>.fmu`.
pub fn unpack(name: &str) -> Unpacked {
    let file = std::fs::File::open(fmu_path(name)).expect("open the FMU");
    let mut archive = zip::ZipArchive::new(file).expect("the FMU is a zip archive");
    let dir = tempfile::tempdir().expect("temporary directory");
    archive.extract(dir.path()).expect("extract the FMU");
    let binary = dir
        .path()
        .join("binaries/linux64")
        .join(format!("{name}.so"));
    let model_description = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
        .expect("modelDescription.xml in the FMU");
    Unpacked {
        dir,
        binary,
        model_description,
    }
}

/// rust-fmi's simulator `fmi-sim` as `cargo xtask setup` installs it (`target/tools/bin`);
/// panics with the command that installs it.
pub fn fmi_sim() -> PathBuf {
    let exe = workspace_root().join("target/tools/bin/fmi-sim");
    assert!(
        exe.exists(),
        "{} is missing: run `cargo xtask setup` (`cargo xtask test` does)",
        exe.display()
    );
    exe
}

/// The interpreter of the project's virtual environment; panics with the command that
/// creates it.
pub fn venv_python() -> PathBuf {
    let python = workspace_root().join(".venv/bin/python");
    assert!(
        python.exists(),
        "{} is missing: run `cargo xtask setup` (`cargo xtask test` does)",
        python.display()
    );
    python
}

/// The value reference of every variable of an FMU imported by rust-fmi, by name.
pub fn value_references(import: &Fmi2Import) -> HashMap<String, u32> {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .map(|v| (v.name.clone(), v.value_reference))
        .collect()
}
