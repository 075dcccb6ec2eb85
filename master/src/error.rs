//! The errors of the master and the exit codes they map to.

use crate::fmu::FmuError;
use crate::scenario::ScenarioError;
use crate::ssp::SspError;

/// Exit code of a usage error (bad command line).
pub const EXIT_USAGE: u8 = 2;
/// Exit code of invalid input (FMU, system or scenario cannot be used).
pub const EXIT_INVALID_INPUT: u8 = 3;
/// Exit code of a run that failed or stopped early (an FMU returned Error, Fatal or Discard).
pub const EXIT_RUN_FAILED: u8 = 4;
/// Exit code of a failure to write results.
pub const EXIT_OUTPUT: u8 = 5;
/// Exit code of a run stopped by SIGINT or SIGTERM (results up to there written, temporary
/// folders removed); 128 + SIGINT, as shells report an interrupted command.
pub const EXIT_INTERRUPTED: u8 = 130;

/// Everything that keeps a system from being run.
#[derive(Debug, thiserror::Error)]
pub enum CosimError {
    /// The command line is wrong.
    #[error("{0}")]
    Usage(String),
    /// An FMU cannot be opened or instantiated.
    #[error(transparent)]
    Fmu(#[from] FmuError),
    /// The system description cannot be read.
    #[error(transparent)]
    Ssp(#[from] SspError),
    /// The scenario cannot be read.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// The system or scenario does not fit the FMUs (unknown names, types, causalities).
    #[error("{0}")]
    Invalid(String),
    /// An FMU failed while the system was set up (before the first step).
    #[error("{0}")]
    Setup(String),
    /// Results could not be written.
    #[error("{0}")]
    Output(String),
}

impl CosimError {
    /// The process exit code for this error.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Usage(_) => EXIT_USAGE,
            Self::Fmu(_) | Self::Ssp(_) | Self::Scenario(_) | Self::Invalid(_) => {
                EXIT_INVALID_INPUT
            }
            Self::Setup(_) => EXIT_RUN_FAILED,
            Self::Output(_) => EXIT_OUTPUT,
        }
    }
}
