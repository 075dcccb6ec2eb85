//! How a run ended, and what it produced besides its rows.

use crate::fmu::import::LogMessage;

/// How a run ended.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "outcome", rename_all = "lowercase")]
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
}

impl Ending {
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
}
