//! Opening an FMU: unpacking the archive into a private directory, reading its model
//! description and loading its linux64 binary, with an error a user can act on for each
//! way this can fail.

pub mod description;
pub mod import;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use description::{DescriptionError, ModelDescription};
use import::{Instance, Library, LoadError};

/// Why an FMU cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    /// The file does not exist.
    #[error("{0}: no such FMU file")]
    NotFound(PathBuf),
    /// The file is not a zip archive.
    #[error("{path}: not an FMU (not a zip archive: {message})")]
    NotAZip {
        /// The file.
        path: PathBuf,
        /// The unzipper's message.
        message: String,
    },
    /// Unpacking failed.
    #[error("{path}: cannot unpack: {message}")]
    Unpack {
        /// The file.
        path: PathBuf,
        /// What failed.
        message: String,
    },
    /// No `modelDescription.xml` at the archive's root.
    #[error("{0}: the archive has no modelDescription.xml at its root")]
    NoModelDescription(PathBuf),
    /// The model description is not valid.
    #[error("{path}: modelDescription.xml {source}")]
    InvalidDescription {
        /// The file.
        path: PathBuf,
        /// Where and what.
        source: DescriptionError,
    },
    /// Not FMI 2.0.
    #[error("{path}: fmiVersion \"{version}\" is not supported (only FMI 2.0)")]
    UnsupportedVersion {
        /// The file.
        path: PathBuf,
        /// The declared version.
        version: String,
    },
    /// No Co-Simulation interface.
    #[error("{0}: the FMU does not support Co-Simulation (no <CoSimulation> element)")]
    NoCoSimulation(PathBuf),
    /// No binary for this platform.
    #[error("{path}: no binary for linux64 ({expected}); the FMU has: {available}")]
    NoBinary {
        /// The file.
        path: PathBuf,
        /// What was looked for.
        expected: String,
        /// What the archive offers.
        available: String,
    },
    /// The binary did not load.
    #[error(transparent)]
    Load(#[from] LoadError),
    /// fmi2Instantiate returned NULL.
    #[error("{path}: fmi2Instantiate of \"{instance}\" failed{}", if messages.is_empty() { String::new() } else { format!(": {}", messages.join(" | ")) })]
    Instantiate {
        /// The file.
        path: PathBuf,
        /// The instance name.
        instance: String,
        /// What the FMU logged (a rejected GUID says so here).
        messages: Vec<String>,
    },
}

/// An unpacked, loaded FMU.
pub struct Fmu {
    path: PathBuf,
    dir: tempfile::TempDir,
    description: ModelDescription,
    library: Arc<Library>,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu").field("path", &self.path).finish()
    }
}

/// Unpacks `path` into a fresh private directory.
fn unpack(path: &Path) -> Result<tempfile::TempDir, FmuError> {
    let file = std::fs::File::open(path).map_err(|_| FmuError::NotFound(path.to_owned()))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| FmuError::NotAZip {
        path: path.to_owned(),
        message: e.to_string(),
    })?;
    let dir = tempfile::Builder::new()
        .prefix("cosim-fmu-")
        .tempdir()
        .map_err(|e| FmuError::Unpack {
            path: path.to_owned(),
            message: e.to_string(),
        })?;
    archive.extract(dir.path()).map_err(|e| FmuError::Unpack {
        path: path.to_owned(),
        message: e.to_string(),
    })?;
    Ok(dir)
}

/// Reads and checks the model description of an unpacked FMU.
fn read_description(path: &Path, dir: &Path) -> Result<ModelDescription, FmuError> {
    let text = std::fs::read_to_string(dir.join("modelDescription.xml"))
        .map_err(|_| FmuError::NoModelDescription(path.to_owned()))?;
    let md = ModelDescription::parse(&text).map_err(|source| FmuError::InvalidDescription {
        path: path.to_owned(),
        source,
    })?;
    if md.fmi_version != "2.0" {
        return Err(FmuError::UnsupportedVersion {
            path: path.to_owned(),
            version: md.fmi_version.clone(),
        });
    }
    if md.co_simulation.is_none() {
        return Err(FmuError::NoCoSimulation(path.to_owned()));
    }
    Ok(md)
}

/// The binaries an unpacked FMU offers, as `platform/file`.
fn available_binaries(dir: &Path) -> String {
    let mut found = Vec::new();
    if let Ok(platforms) = std::fs::read_dir(dir.join("binaries")) {
        for p in platforms.flatten() {
            if let Ok(files) = std::fs::read_dir(p.path()) {
                for f in files.flatten() {
                    found.push(format!(
                        "{}/{}",
                        p.file_name().to_string_lossy(),
                        f.file_name().to_string_lossy()
                    ));
                }
            }
        }
    }
    found.sort();
    if found.is_empty() {
        "no binaries at all (a source-only FMU?)".into()
    } else {
        found.join(", ")
    }
}

impl Fmu {
    /// Reads only the model description of the FMU at `path` (no binary is loaded).
    pub fn describe(path: &Path) -> Result<ModelDescription, FmuError> {
        let dir = unpack(path)?;
        read_description(path, dir.path())
    }

    /// Unpacks, checks and loads the FMU at `path`.
    pub fn open(path: &Path) -> Result<Self, FmuError> {
        let dir = unpack(path)?;
        let description = read_description(path, dir.path())?;
        let identifier = description
            .co_simulation
            .as_ref()
            .map(|c| c.model_identifier.clone())
            .unwrap_or_default();
        let binary = dir
            .path()
            .join("binaries/linux64")
            .join(format!("{identifier}.so"));
        if !binary.exists() {
            return Err(FmuError::NoBinary {
                path: path.to_owned(),
                expected: format!("binaries/linux64/{identifier}.so"),
                available: available_binaries(dir.path()),
            });
        }
        let library = Library::open(&binary)?;
        Ok(Self {
            path: path.to_owned(),
            dir,
            description,
            library,
        })
    }

    /// The FMU file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The model description.
    pub fn description(&self) -> &ModelDescription {
        &self.description
    }

    /// The `resources` directory as a `file:///` URI.
    pub fn resource_uri(&self) -> String {
        let path = self.dir.path().join("resources");
        let mut uri = String::from("file://");
        for b in path.to_string_lossy().bytes() {
            match b {
                b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'/' | b'-' | b'_' | b'.' | b'~' => {
                    uri.push(b as char)
                }
                other => uri.push_str(&format!("%{other:02X}")),
            }
        }
        uri
    }

    /// A new Co-Simulation instance.
    pub fn instantiate(&self, name: &str, logging_on: bool) -> Result<Instance, FmuError> {
        Instance::instantiate(
            self.library.clone(),
            name,
            &self.description.guid,
            &self.resource_uri(),
            logging_on,
        )
        .map_err(|messages| FmuError::Instantiate {
            path: self.path.clone(),
            instance: name.to_owned(),
            messages,
        })
    }

    /// A new instance presenting `guid` instead of the FMU's own (to test GUID checks).
    pub fn instantiate_with_guid(&self, name: &str, guid: &str) -> Result<Instance, FmuError> {
        Instance::instantiate(
            self.library.clone(),
            name,
            guid,
            &self.resource_uri(),
            false,
        )
        .map_err(|messages| FmuError::Instantiate {
            path: self.path.clone(),
            instance: name.to_owned(),
            messages,
        })
    }
}
