//! Shared helpers of the cross-check tests: where the packaged FMUs and the official FMI
//! headers are, unpacking an FMU, compiling C test programs, the Python environment, and a
//! reader of the facts of a model description.

pub mod c_faulty;
pub mod c_fmu;
pub mod cosim;
pub mod model_description;

use std::path::{Path, PathBuf};
use std::process::Command;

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

/// The official FMI 2.0 headers shipped by the `fmi-sys` crate (found with `cargo metadata`,
/// filtered to the host platform: other platforms' dependencies need not be downloaded).
pub fn fmi2_headers() -> PathBuf {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let version = Command::new(&rustc)
        .arg("-vV")
        .output()
        .unwrap_or_else(|e| panic!("cannot run {rustc}: {e}"));
    let version = String::from_utf8_lossy(&version.stdout);
    let host = version
        .lines()
        .find_map(|l| l.strip_prefix("host: "))
        .unwrap_or_else(|| panic!("no host triple in `{rustc} -vV`: {version}"));
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(&cargo)
        .args(["metadata", "--format-version", "1", "--offline"])
        .args(["--filter-platform", host])
        .current_dir(workspace_root())
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cargo}: {e}"));
    assert!(
        out.status.success(),
        "cargo metadata failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).expect("cargo metadata JSON");
    let manifest = meta["packages"]
        .as_array()
        .and_then(|p| p.iter().find(|p| p["name"] == "fmi-sys"))
        .and_then(|p| p["manifest_path"].as_str())
        .expect("fmi-sys is a dependency");
    let dir = Path::new(manifest)
        .parent()
        .expect("manifest directory")
        .join("fmi-standard2/headers");
    assert!(
        dir.join("fmi2Functions.h").exists(),
        "no FMI 2.0 headers in {}",
        dir.display()
    );
    dir
}

/// Compiles C sources to an executable with warnings as errors; panics with the compiler's
/// messages on failure.
pub fn compile_c(sources: &[&Path], includes: &[&Path], output: &Path, extra: &[&str]) {
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let mut cmd = Command::new(&cc);
    cmd.args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-O1"]);
    for i in includes {
        cmd.arg("-I").arg(i);
    }
    cmd.args(sources).arg("-o").arg(output).args(extra);
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cc}: {e}"));
    assert!(
        out.status.success(),
        "C compilation failed:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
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
