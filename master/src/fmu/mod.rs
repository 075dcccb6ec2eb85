//! Opening an FMU: unpacking the archive into a private directory, reading its model
//! description and loading its linux64 binary, with an error a user can act on for each
//! way this can fail.

pub mod description;
mod elf;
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
    /// The path as messages name it (`system.ssp!resources/x.fmu` inside an archive).
    shown: PathBuf,
    dir: tempfile::TempDir,
    description: ModelDescription,
    library: Arc<Library>,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu").field("path", &self.path).finish()
    }
}

/// Unpacks `path` (named `shown` in messages) into a fresh private directory.
fn unpack(path: &Path, shown: &Path) -> Result<tempfile::TempDir, FmuError> {
    let file = std::fs::File::open(path).map_err(|_| FmuError::NotFound(shown.to_owned()))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| FmuError::NotAZip {
        path: shown.to_owned(),
        message: e.to_string(),
    })?;
    let dir = tempfile::Builder::new()
        .prefix("cosim-fmu-")
        .tempdir()
        .map_err(|e| FmuError::Unpack {
            path: shown.to_owned(),
            message: e.to_string(),
        })?;
    archive.extract(dir.path()).map_err(|e| FmuError::Unpack {
        path: shown.to_owned(),
        message: e.to_string(),
    })?;
    Ok(dir)
}

/// `error` with the unpacked binary's path `real` replaced by `shown` (the unpacked copy
/// is gone when the user reads the message).
fn shown_load_error(error: LoadError, real: &Path, shown: &Path) -> LoadError {
    let real_text = real.display().to_string();
    let shown_text = shown.display().to_string();
    match error {
        LoadError::Open { message, .. } => LoadError::Open {
            path: shown.to_owned(),
            message: message.replace(&real_text, &shown_text),
        },
        LoadError::MissingSymbol { symbol, .. } => LoadError::MissingSymbol {
            path: shown.to_owned(),
            symbol,
        },
    }
}

/// Reads and checks the model description of an unpacked FMU (`path` as messages name it).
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
        let dir = unpack(path, path)?;
        read_description(path, dir.path())
    }

    /// Unpacks, checks and loads the FMU at `path`.
    pub fn open(path: &Path) -> Result<Self, FmuError> {
        Self::open_as(path, path)
    }

    /// Unpacks, checks and loads the FMU at `path`, naming it `shown` in every message
    /// (`system.ssp!resources/x.fmu` for an FMU unpacked from an archive), and files
    /// inside it `shown!entry`.
    pub fn open_as(path: &Path, shown: &Path) -> Result<Self, FmuError> {
        let dir = unpack(path, shown)?;
        let description = read_description(shown, dir.path())?;
        let identifier = description
            .co_simulation
            .as_ref()
            .map(|c| c.model_identifier.clone())
            .unwrap_or_default();
        let binary = dir
            .path()
            .join("binaries/linux64")
            .join(format!("{identifier}.so"));
        let entry = format!("binaries/linux64/{identifier}.so");
        if !binary.exists() {
            return Err(FmuError::NoBinary {
                path: shown.to_owned(),
                expected: entry,
                available: available_binaries(dir.path()),
            });
        }
        let shown_binary = PathBuf::from(format!("{}!{entry}", shown.display()));
        elf::check(&binary).map_err(|why| LoadError::Open {
            path: shown_binary.clone(),
            message: format!("not a loadable linux64 shared object: {why}"),
        })?;
        let library =
            Library::open(&binary).map_err(|e| shown_load_error(e, &binary, &shown_binary))?;
        Ok(Self {
            path: path.to_owned(),
            shown: shown.to_owned(),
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
            path: self.shown.clone(),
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
            path: self.shown.clone(),
            instance: name.to_owned(),
            messages,
        })
    }
}
