//! What the master's integration tests share: where the packaged FMUs and systems are, and
//! running the `cosim` binary. (Each test binary uses a part of it.)
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The workspace root.
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the master crate is inside the workspace")
        .to_path_buf()
}

/// `target/fmu`, where `cargo xtask package` puts heli.fmu.
pub fn fmu_dir() -> PathBuf {
    workspace_root().join("target/fmu")
}

/// A packaged file; panics with the command that makes it.
fn packaged(path: PathBuf) -> PathBuf {
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask package` first",
        path.display()
    );
    path
}

/// `target/fmu/heli.fmu`.
pub fn heli_fmu() -> PathBuf {
    packaged(fmu_dir().join("heli.fmu"))
}

/// `target/ssp/heli.ssp`.
pub fn heli_ssp() -> PathBuf {
    packaged(workspace_root().join("target/ssp/heli.ssp"))
}

/// The cosim binary run with `args`.
pub fn cosim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(args)
        .output()
        .expect("run cosim")
}

/// A path as a command-line argument.
pub fn p(path: &Path) -> &str {
    path.to_str().expect("UTF-8 path")
}

/// The entries of the zip archive at `path`: (name, bytes).
pub fn zip_entries(path: &Path) -> Vec<(String, Vec<u8>)> {
    use std::io::Read;
    let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut zip = zip::ZipArchive::new(file).expect("a zip archive");
    (0..zip.len())
        .map(|i| {
            let mut f = zip.by_index(i).expect("entry");
            let mut bytes = Vec::new();
            f.read_to_end(&mut bytes).expect("read entry");
            (f.name().expect("entry name").into_owned(), bytes)
        })
        .collect()
}

/// Writes `entries` as a zip archive at `path` (stored, directories as names ending in `/`).
pub fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) {
    use std::io::Write;
    use zip::write::SimpleFileOptions;
    let mut zip = zip::ZipWriter::new(std::fs::File::create(path).expect("create archive"));
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    for (name, bytes) in entries {
        if name.ends_with('/') {
            zip.add_directory(name.as_str(), options)
                .expect("directory");
        } else {
            zip.start_file(name.as_str(), options).expect("entry");
            zip.write_all(bytes).expect("write entry");
        }
    }
    zip.finish().expect("finish archive");
}

/// heli.fmu repacked as `path` with its model description passed through `edit`.
pub fn heli_with_edited_md(path: &Path, edit: impl FnOnce(String) -> String) {
    let mut entries = zip_entries(&heli_fmu());
    let (_, bytes) = entries
        .iter_mut()
        .find(|(n, _)| n == "modelDescription.xml")
        .expect("heli.fmu has a modelDescription.xml");
    let md = String::from_utf8(bytes.clone()).expect("UTF-8");
    let edited = edit(md.clone());
    assert_ne!(edited, md, "the edit changes the model description");
    *bytes = edited.into_bytes();
    write_zip(path, &entries);
}

/// heli.ssp unpacked into `dir` (SystemStructure.ssd and resources/heli.fmu), its FMU
/// replaced by heli.fmu with `edit` applied to the model description; returns the SSD.
pub fn heli_system_with_edited_md(dir: &Path, edit: impl FnOnce(String) -> String) -> PathBuf {
    let entries = zip_entries(&heli_ssp());
    let (_, ssd) = entries
        .iter()
        .find(|(n, _)| n == "SystemStructure.ssd")
        .expect("heli.ssp has an SSD");
    let ssd_path = dir.join("SystemStructure.ssd");
    std::fs::write(&ssd_path, ssd).expect("write SSD");
    std::fs::create_dir_all(dir.join("resources")).expect("resources");
    heli_with_edited_md(&dir.join("resources/heli.fmu"), edit);
    ssd_path
}

/// summary.json of the output folder `dir`.
pub fn summary(dir: &Path) -> serde_json::Value {
    let path = dir.join("summary.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).expect("summary.json is JSON")
}
