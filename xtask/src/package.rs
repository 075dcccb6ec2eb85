//! Packaging an FMU crate's release cdylib with its model description: `modelDescription.xml`
//! at the archive's root, the library under `binaries/<platform>/`, the documentation under
//! `documentation/` (FMI 2.0, section 2.3).

use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use fmi2_export::{Fmi2Model, VariableTable};

use crate::docs;

/// An FMU crate of the workspace.
#[derive(Debug, Clone, Copy)]
pub struct FmuCrate {
    /// The FMU's name and `modelIdentifier`.
    pub name: &'static str,
    /// The Cargo package.
    pub package: &'static str,
    /// The library name (the cdylib is `lib<lib>.so`).
    pub lib: &'static str,
    /// The FMU's variable declarations (its `Fmi2Model::variables`).
    pub variables: fn() -> &'static VariableTable,
}

/// Every FMU the project builds.
pub const FMUS: &[FmuCrate] = &[
    FmuCrate {
        name: "heli",
        package: "fmu-heli",
        lib: "fmu_heli",
        variables: <fmu_heli::fmu::HeliFmu as Fmi2Model>::variables,
    },
    FmuCrate {
        name: "estimator",
        package: "fmu-estimator",
        lib: "fmu_estimator",
        variables: <fmu_estimator::fmu::EstimatorFmu as Fmi2Model>::variables,
    },
    FmuCrate {
        name: "nnrfc",
        package: "fmu-nnrfc",
        lib: "fmu_nnrfc",
        variables: <fmu_nnrfc::fmu::NnrfcFmu as Fmi2Model>::variables,
    },
];

/// What can go wrong while packaging.
#[derive(Debug, thiserror::Error)]
pub enum PackageError {
    /// A file is missing or unreadable.
    #[error("{path}: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The archive could not be written.
    #[error("writing {path}: {message}")]
    Write {
        /// The archive.
        path: PathBuf,
        /// What failed.
        message: String,
    },
    /// The model description does not name the binary's model identifier.
    #[error("{0}")]
    Mismatch(String),
}

fn read(path: &Path) -> Result<Vec<u8>, PackageError> {
    std::fs::read(path).map_err(|source| PackageError::Read {
        path: path.to_owned(),
        source,
    })
}

/// Writes `target/fmu/<name>.fmu` from the release cdylib and `modelDescription/<name>/`.
pub fn package_fmu(root: &Path, fmu: &FmuCrate) -> Result<PathBuf, PackageError> {
    let source_dir = root.join("modelDescription").join(fmu.name);
    let md_path = source_dir.join("modelDescription.xml");
    let md = read(&md_path)?;
    let md_text = String::from_utf8_lossy(&md);
    let identifier = format!("modelIdentifier=\"{}\"", fmu.name);
    if !md_text.contains(&identifier) {
        return Err(PackageError::Mismatch(format!(
            "{} does not declare {identifier}",
            md_path.display()
        )));
    }
    let binary = read(
        &root
            .join("target/release")
            .join(format!("lib{}.so", fmu.lib)),
    )?;
    let about = read(&source_dir.join("about.html"))?;
    let html = docs::render(
        fmu.name,
        (fmu.variables)(),
        &String::from_utf8_lossy(&about),
    );

    let out_dir = root.join("target/fmu");
    let out = out_dir.join(format!("{}.fmu", fmu.name));
    let write_err = |message: String| PackageError::Write {
        path: out.clone(),
        message,
    };
    std::fs::create_dir_all(&out_dir).map_err(|e| write_err(e.to_string()))?;
    let file = std::fs::File::create(&out).map_err(|e| write_err(e.to_string()))?;
    let mut zip = ZipWriter::new(file);
    // Fixed timestamps and permissions: the same sources give the same archive.
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    let entries: [(String, &[u8]); 3] = [
        ("modelDescription.xml".into(), &md),
        (format!("binaries/linux64/{}.so", fmu.name), &binary),
        ("documentation/index.html".into(), html.as_bytes()),
    ];
    for (name, data) in entries {
        zip.start_file(name, options)
            .map_err(|e| write_err(e.to_string()))?;
        zip.write_all(data).map_err(|e| write_err(e.to_string()))?;
    }
    zip.add_directory("resources/", options)
        .map_err(|e| write_err(e.to_string()))?;
    zip.finish().map_err(|e| write_err(e.to_string()))?;
    Ok(out)
}

/// Writes `target/ssp/<system>.ssp` for `systems/<system>/SystemStructure.ssd`: the SSD at the
/// root and every FMU it references as `resources/<name>.fmu`, taken from `target/fmu/`.
pub fn package_system(root: &Path, system: &str) -> Result<PathBuf, PackageError> {
    let ssd_path = root
        .join("systems")
        .join(system)
        .join("SystemStructure.ssd");
    let ssd = read(&ssd_path)?;
    let text = String::from_utf8_lossy(&ssd).into_owned();
    let mut fmus = Vec::new();
    for part in text.split("source=\"").skip(1) {
        let source = part.split('"').next().unwrap_or_default();
        let name = source.strip_prefix("resources/").ok_or_else(|| {
            PackageError::Mismatch(format!(
                "{}: component source \"{source}\" is not under resources/",
                ssd_path.display()
            ))
        })?;
        if !fmus.iter().any(|(n, _): &(String, Vec<u8>)| n == name) {
            fmus.push((name.to_owned(), read(&root.join("target/fmu").join(name))?));
        }
    }
    let out_dir = root.join("target/ssp");
    let out = out_dir.join(format!("{system}.ssp"));
    let write_err = |message: String| PackageError::Write {
        path: out.clone(),
        message,
    };
    std::fs::create_dir_all(&out_dir).map_err(|e| write_err(e.to_string()))?;
    let file = std::fs::File::create(&out).map_err(|e| write_err(e.to_string()))?;
    let mut zip = ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    zip.start_file("SystemStructure.ssd", options)
        .map_err(|e| write_err(e.to_string()))?;
    zip.write_all(&ssd).map_err(|e| write_err(e.to_string()))?;
    for (name, data) in &fmus {
        zip.start_file(format!("resources/{name}"), options)
            .map_err(|e| write_err(e.to_string()))?;
        zip.write_all(data).map_err(|e| write_err(e.to_string()))?;
    }
    zip.finish().map_err(|e| write_err(e.to_string()))?;
    Ok(out)
}

/// The systems kept in the repository (`systems/<name>/SystemStructure.ssd`), sorted.
pub fn systems(root: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(root.join("systems"))
        .map(|d| {
            d.flatten()
                .filter(|e| e.path().join("SystemStructure.ssd").exists())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}
