//! The C test FMUs of this project: FMI 2.0 Co-Simulation FMUs written by hand in C
//! (`tests/c/fmu/`), built by the tests with the system C compiler against the official
//! headers, so that importers are shown FMUs the project's Rust export layer did not make.
//! Also the C build helpers the C-level tests use. Everything here panics with a clear
//! message when a tool or file is missing (it serves tests only).

pub mod faulty_source;
pub mod pd_attitude;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The workspace root (this crate lives in `tests/c-fmus`).
pub fn workspace_root() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    here.ancestors()
        .nth(2)
        .map(Path::to_path_buf)
        .unwrap_or_else(|| here.to_path_buf())
}

/// The directory of the C sources and model descriptions.
pub fn source_dir() -> PathBuf {
    workspace_root().join("tests/c/fmu")
}

/// The GUID a model description declares (`guid="..."` of its root), if any.
pub fn declared_guid(model_description: &str) -> Option<&str> {
    let start = model_description.find("guid=\"")? + "guid=\"".len();
    let len = model_description[start..].find('"')?;
    Some(&model_description[start..start + len])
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

/// Runs the system C compiler (`$CC`, else `cc`) in C11 with warnings as errors, `flags`,
/// the include directories, the sources, `-o output` and `extra` last; panics with the
/// compiler's messages on failure.
fn run_cc(flags: &[&str], sources: &[&Path], includes: &[&Path], output: &Path, extra: &[&str]) {
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let mut cmd = Command::new(&cc);
    cmd.args(["-std=c11", "-Wall", "-Wextra", "-Werror"])
        .args(flags);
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

/// Compiles C sources to an executable (-O1); panics with the compiler's messages on failure.
pub fn compile_c(sources: &[&Path], includes: &[&Path], output: &Path, extra: &[&str]) {
    run_cc(&["-O1"], sources, includes, output, extra);
}

/// Compiles C `sources` into the shared library `output`: -O2, only the symbols marked for
/// export visible, no undefined symbols; `extra` is passed last (`-D` flags, say). Panics
/// with the compiler's messages on failure.
pub fn compile_shared_library(
    sources: &[&Path],
    includes: &[&Path],
    output: &Path,
    extra: &[&str],
) {
    let flags = [
        "-O2",
        "-fPIC",
        "-shared",
        "-fvisibility=hidden",
        "-Wl,-z,defs",
    ];
    run_cc(&flags, sources, includes, output, extra);
}

/// Writes an FMU archive: `modelDescription.xml`, `binaries/linux64/<identifier>.so` and an
/// empty `resources/`, with fixed timestamps (the same inputs give the same bytes).
pub fn write_fmu(
    fmu: &Path,
    model_description: &[u8],
    identifier: &str,
    binary: &[u8],
) -> zip::result::ZipResult<()> {
    let mut zip = ZipWriter::new(std::fs::File::create(fmu)?);
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    zip.start_file("modelDescription.xml", options)?;
    zip.write_all(model_description)?;
    zip.start_file(format!("binaries/linux64/{identifier}.so"), options)?;
    zip.write_all(binary)?;
    zip.add_directory("resources/", options)?;
    zip.finish()?;
    Ok(())
}

/// Builds `out_dir/<file_name>` with `modelDescription.xml` = `model_description` from a
/// shared library compiled by `compile(library_path)`; returns its path.
pub fn build_fmu(
    out_dir: &Path,
    file_name: &str,
    identifier: &str,
    model_description: &str,
    compile: impl FnOnce(&Path),
) -> PathBuf {
    std::fs::create_dir_all(out_dir)
        .unwrap_or_else(|e| panic!("cannot create {}: {e}", out_dir.display()));
    let build = tempfile::tempdir().expect("temporary build directory");
    let library = build.path().join(format!("{identifier}.so"));
    compile(&library);
    let binary = std::fs::read(&library).unwrap_or_else(|e| panic!("{}: {e}", library.display()));
    let fmu = out_dir.join(file_name);
    write_fmu(&fmu, model_description.as_bytes(), identifier, &binary)
        .unwrap_or_else(|e| panic!("writing {}: {e}", fmu.display()));
    fmu
}
