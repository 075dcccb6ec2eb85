//! SSP 1.0 system descriptions: an `.ssp` archive or a `SystemStructure.ssd` beside its FMUs.

pub mod ssd;

use std::path::{Path, PathBuf};

pub use ssd::{
    Component, Connection, Connector, ConnectorKind, Parameter, ParameterValue, System,
    SystemStructure,
};

/// Why a system description cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum SspError {
    /// The file does not exist.
    #[error("{0}: no such system file")]
    NotFound(PathBuf),
    /// An `.ssp` that is not a zip archive.
    #[error("{path}: not an SSP archive ({message})")]
    NotAZip {
        /// The file.
        path: PathBuf,
        /// The unzipper's message.
        message: String,
    },
    /// The archive lacks `SystemStructure.ssd`.
    #[error("{0}: the archive has no SystemStructure.ssd at its root")]
    NoSsd(PathBuf),
    /// Malformed or unusable XML, with the file and line.
    #[error("{file}: line {line}: {message}")]
    Xml {
        /// The file (SSD or SSV).
        file: String,
        /// The line.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A referenced file (parameter values) is missing.
    #[error("{file}: {what} \"{reference}\" cannot be read: {message}")]
    Reference {
        /// The referring file.
        file: String,
        /// What kind of reference.
        what: &'static str,
        /// The reference.
        reference: String,
        /// Why.
        message: String,
    },
    /// Anything else.
    #[error("{0}")]
    Other(String),
}

/// Where a system's files live: an unpacked archive, or the SSD's directory.
#[derive(Debug)]
pub struct SystemFiles {
    /// The directory component sources and references resolve against.
    pub base: PathBuf,
    /// The path the user gave.
    pub origin: PathBuf,
    _unpacked: Option<tempfile::TempDir>,
}

impl SystemFiles {
    /// Opens an `.ssp` archive (unpacked privately) or an `.ssd` file.
    pub fn open(path: &Path) -> Result<(Self, String), SspError> {
        if !path.exists() {
            return Err(SspError::NotFound(path.to_owned()));
        }
        let is_archive = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("ssp"));
        if is_archive {
            let file =
                std::fs::File::open(path).map_err(|_| SspError::NotFound(path.to_owned()))?;
            let mut zip = zip::ZipArchive::new(file).map_err(|e| SspError::NotAZip {
                path: path.to_owned(),
                message: e.to_string(),
            })?;
            let dir = tempfile::Builder::new()
                .prefix("cosim-ssp-")
                .tempdir()
                .map_err(|e| {
                    SspError::Other(format!("cannot create a temporary directory: {e}"))
                })?;
            zip.extract(dir.path()).map_err(|e| SspError::NotAZip {
                path: path.to_owned(),
                message: e.to_string(),
            })?;
            let ssd = dir.path().join("SystemStructure.ssd");
            let text =
                std::fs::read_to_string(&ssd).map_err(|_| SspError::NoSsd(path.to_owned()))?;
            Ok((
                Self {
                    base: dir.path().to_owned(),
                    origin: path.to_owned(),
                    _unpacked: Some(dir),
                },
                text,
            ))
        } else {
            let text = std::fs::read_to_string(path)
                .map_err(|e| SspError::Other(format!("{}: {e}", path.display())))?;
            let base = path
                .parent()
                .map(Path::to_path_buf)
                .unwrap_or_else(|| PathBuf::from("."));
            Ok((
                Self {
                    base,
                    origin: path.to_owned(),
                    _unpacked: None,
                },
                text,
            ))
        }
    }

    /// How a user finds `path`: inside an archive `<system.ssp>!<entry>` (the unpacked copy
    /// is gone after the run), otherwise the path itself.
    pub fn shown(&self, path: &Path) -> String {
        match (&self._unpacked, path.strip_prefix(&self.base)) {
            (Some(_), Ok(entry)) => format!("{}!{}", self.origin.display(), entry.display()),
            _ => path.display().to_string(),
        }
    }

    /// Why a component `source` cannot be used: inside an archive, a source must be a
    /// relative path that stays inside it (no absolute path, no `..`); `None` if it can.
    pub fn refuse_source(&self, source: &str) -> Option<String> {
        self._unpacked.as_ref()?;
        let relative = source.strip_prefix("file:").unwrap_or(source);
        let path = Path::new(relative);
        let escapes = path.is_absolute()
            || path
                .components()
                .any(|c| matches!(c, std::path::Component::ParentDir));
        escapes.then(|| {
            format!(
                "source \"{source}\" points outside the archive {}; the FMUs of an SSP are entries of it (resources/x.fmu)",
                self.origin.display()
            )
        })
    }

    /// Resolves a component `source` URI: relative to the system, then in `search` dirs.
    pub fn resolve(&self, source: &str, search: &[PathBuf]) -> Option<PathBuf> {
        let relative = source
            .strip_prefix("file:")
            .unwrap_or(source)
            .trim_start_matches("./");
        let direct = if Path::new(relative).is_absolute() {
            PathBuf::from(relative)
        } else {
            self.base.join(relative)
        };
        if direct.exists() {
            return Some(direct);
        }
        let file_name = Path::new(relative).file_name()?;
        search
            .iter()
            .map(|d| d.join(file_name))
            .find(|p| p.exists())
    }
}

/// Reads a system from an `.ssp` or `.ssd` path.
pub fn read_system(path: &Path) -> Result<(SystemFiles, SystemStructure), SspError> {
    let (files, text) = SystemFiles::open(path)?;
    let name = if files._unpacked.is_some() {
        format!("{}!SystemStructure.ssd", path.display())
    } else {
        path.display().to_string()
    };
    let structure = ssd::parse(&text, &name, &files.base)?;
    Ok((files, structure))
}
