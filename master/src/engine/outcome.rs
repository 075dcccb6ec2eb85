//! How a run ended, and what it produced besides its rows.

use crate::error::{CosimError, EXIT_INTERRUPTED, EXIT_OUTPUT, EXIT_RUN_FAILED};
use crate::fmu::import::LogMessage;

/// How a run ended.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "outcome", rename_all = "snake_case")]
pub enum Ending {
    /// Ran to the stop time.
    Completed,
    /// An FMU discarded a step; the run stopped there.
    Discarded {
        /// Component.
        component: String,
        /// Time of the failed step's start (s).
        time: f64,
        /// Whether the FMU asked to terminate (fmi2Terminated).
        terminated: bool,
        /// What the FMU logged.
        messages: Vec<String>,
    },
    /// An FMU returned fmi2Error or fmi2Fatal.
    Failed {
        /// Component.
        component: String,
        /// The call.
        call: String,
        /// Status name.
        status: String,
        /// Simulated time when it happened (s).
        time: f64,
        /// What the FMU logged.
        messages: Vec<String>,
    },
    /// A signal (SIGINT, SIGTERM) asked the run to stop; it stopped after the step in
    /// progress.
    Interrupted {
        /// Simulated time reached (s).
        time: f64,
        /// The signal's name.
        signal: String,
    },
    /// A row could not be written (a full disk); the run stopped there.
    OutputFailed {
        /// Simulated time of the row that was not written (s).
        time: f64,
        /// Why.
        message: String,
    },
    /// The run could not start or go on for a reason that is no FMU status (an FMU that
    /// does not instantiate, initial outputs that do not settle); made from the error.
    Error {
        /// The error.
        message: String,
        /// The exit code of the error.
        exit_code: u8,
    },
}

impl Ending {
    /// The ending of a run that returned `error`.
    pub fn from_error(error: &CosimError) -> Self {
        Self::Error {
            message: error.to_string(),
            exit_code: error.exit_code(),
        }
    }

    /// The name of the ending, as `outcome` and `status` in summary.json.
    pub fn status(&self) -> &'static str {
        match self {
            Self::Completed => "completed",
            Self::Discarded { .. } => "discarded",
            Self::Failed { .. } => "failed",
            Self::Interrupted { .. } => "interrupted",
            Self::OutputFailed { .. } => "output_failed",
            Self::Error { .. } => "error",
        }
    }

    /// The process exit code of a run that ended so.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Completed => 0,
            Self::Discarded { .. } | Self::Failed { .. } => EXIT_RUN_FAILED,
            Self::Interrupted { .. } => EXIT_INTERRUPTED,
            Self::OutputFailed { .. } => EXIT_OUTPUT,
            Self::Error { exit_code, .. } => *exit_code,
        }
    }

    /// One line for the terminal.
    pub fn describe(&self) -> String {
        match self {
            Self::Completed => "completed".into(),
            Self::Discarded {
                component,
                time,
                terminated,
                messages,
            } => format!(
                "stopped at t = {time}: {component} discarded the step{}{}",
                if *terminated {
                    " and asked to terminate"
                } else {
                    ""
                },
                if messages.is_empty() {
                    String::new()
                } else {
                    format!(": {}", messages.join(" | "))
                }
            ),
            Self::Failed {
                component,
                call,
                status,
                time,
                messages,
            } => format!(
                "failed at t = {time}: {component}: {call} returned {status}{}",
                if messages.is_empty() {
                    String::new()
                } else {
                    format!(": {}", messages.join(" | "))
                }
            ),
            Self::Interrupted { time, signal } => format!("interrupted at t = {time} by {signal}"),
            Self::OutputFailed { time, message } => {
                format!("stopped at t = {time}: results could not be written: {message}")
            }
            Self::Error { message, .. } => format!("not run: {message}"),
        }
    }
}

/// What a run produced besides its rows.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RunOutcome {
    /// How it ended.
    pub ending: Ending,
    /// Steps completed.
    pub steps: u64,
    /// Simulated time reached (s).
    pub final_time: f64,
    /// Wall time of the stepping loop (s).
    pub wall_time: f64,
    /// Wall time inside each component's calls (s), in component order.
    pub fmu_time: Vec<(String, f64)>,
    /// Every message the FMUs logged (instance, status, category, text).
    pub messages: Vec<LogMessage>,
    /// The FMU states the scenario's `[snapshots]` asked for, in the order taken.
    #[serde(skip)]
    pub snapshots: Vec<Snapshot>,
}

/// One saved FMU state.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    /// The component.
    pub component: String,
    /// The communication point it was taken at (s).
    pub time: f64,
    /// `fmi2SerializeFMUstate`'s bytes, or why there are none.
    pub state: Result<Vec<u8>, String>,
}
