//! Campaigns: Monte Carlo and grid studies of a system. A campaign file ([`file`]) is
//! expanded into runs ([`expand`]) with ids and seeds that depend only on what defines each
//! run ([`identity`]); the runs are made by worker processes ([`execute`] in each, [`pool`]
//! to run them locally) and journaled as they finish ([`journal`]), which is what resuming
//! reads; [`table`] writes the results as Parquet, [`report`] as a page of plots and [`summary`]
//! as a study's tables read back from the Parquet.

mod charts;
pub mod execute;
pub mod expand;
pub mod file;
pub mod identity;
pub mod journal;
pub mod nominal;
pub mod origin;
pub mod pool;
pub mod report;
pub mod sample;
pub mod sobol;
pub mod summary;
pub mod table;

use std::path::PathBuf;

pub use expand::{RunSpec, expand};
pub use file::Campaign;
pub use journal::{Journal, Row, Status};

/// Why a campaign cannot be run or its results written.
#[derive(Debug, thiserror::Error)]
pub enum CampaignError {
    /// A file cannot be read.
    #[error("{path}: {message}")]
    Read {
        /// The file.
        path: PathBuf,
        /// The OS error.
        message: String,
    },
    /// The campaign file (or a file it names) is not acceptable.
    #[error("{path}: {message}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// One run of the expansion cannot be made.
    #[error("run {index} ({place}): {message}")]
    Run {
        /// Its position in the expansion.
        index: usize,
        /// Scenario, axis settings, sample and replicate.
        place: String,
        /// What is wrong.
        message: String,
    },
    /// The worker processes cannot be started or spoken to.
    #[error("worker: {0}")]
    Worker(String),
    /// Results cannot be written.
    #[error("{0}")]
    Output(String),
}

impl CampaignError {
    /// The process exit code: invalid input 3, output 5, a worker that cannot run 4.
    pub fn exit_code(&self) -> u8 {
        use crate::error::{EXIT_INVALID_INPUT, EXIT_OUTPUT, EXIT_RUN_FAILED};
        match self {
            Self::Read { .. } | Self::Invalid { .. } | Self::Run { .. } => EXIT_INVALID_INPUT,
            Self::Worker(_) => EXIT_RUN_FAILED,
            Self::Output(_) => EXIT_OUTPUT,
        }
    }
}
