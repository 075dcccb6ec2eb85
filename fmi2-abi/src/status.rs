//! FMI 2.0 status codes, FMU kinds and status kinds as safe Rust enums.

/// The `fmi2Status` returned by every FMI 2.0 function (values as in `fmi2FunctionTypes.h`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub enum Status {
    /// `fmi2OK`: all well.
    Ok = 0,
    /// `fmi2Warning`: things are not quite right, but the computation can continue.
    Warning = 1,
    /// `fmi2Discard`: the step could not be completed; the importer may retry or stop.
    Discard = 2,
    /// `fmi2Error`: the call failed; the instance can only be reset, restored or freed.
    Error = 3,
    /// `fmi2Fatal`: the instance is corrupted; it can only be freed.
    Fatal = 4,
    /// `fmi2Pending`: an asynchronous step is under way (never returned by this layer).
    Pending = 5,
}

impl Status {
    /// The C value of this status.
    pub fn raw(self) -> u32 {
        self as u32
    }

    /// The status for a C value, if it is one of the six of the standard.
    pub fn from_raw(raw: u32) -> Option<Self> {
        Some(match raw {
            0 => Self::Ok,
            1 => Self::Warning,
            2 => Self::Discard,
            3 => Self::Error,
            4 => Self::Fatal,
            5 => Self::Pending,
            _ => return None,
        })
    }

    /// The name the standard gives this status (`fmi2OK`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Self::Ok => "fmi2OK",
            Self::Warning => "fmi2Warning",
            Self::Discard => "fmi2Discard",
            Self::Error => "fmi2Error",
            Self::Fatal => "fmi2Fatal",
            Self::Pending => "fmi2Pending",
        }
    }
}

/// The interface an instance was created for (`fmi2Type`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum FmuKind {
    /// `fmi2ModelExchange`: the importer integrates the states.
    ModelExchange,
    /// `fmi2CoSimulation`: the FMU integrates itself inside `fmi2DoStep`.
    CoSimulation,
}

impl FmuKind {
    /// The C `fmi2Type` value of this kind.
    pub const fn raw(self) -> u32 {
        match self {
            Self::ModelExchange => 0,
            Self::CoSimulation => 1,
        }
    }

    /// The kind for a C `fmi2Type` value, if valid.
    pub fn from_raw(raw: u32) -> Option<Self> {
        match raw {
            0 => Some(Self::ModelExchange),
            1 => Some(Self::CoSimulation),
            _ => None,
        }
    }

    /// The name the standard gives this kind.
    pub fn name(self) -> &'static str {
        match self {
            Self::ModelExchange => "fmi2ModelExchange",
            Self::CoSimulation => "fmi2CoSimulation",
        }
    }
}

/// The kind of status an importer asks for with `fmi2Get*Status` (`fmi2StatusKind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusKind {
    /// `fmi2DoStepStatus`.
    DoStepStatus,
    /// `fmi2PendingStatus`.
    PendingStatus,
    /// `fmi2LastSuccessfulTime`.
    LastSuccessfulTime,
    /// `fmi2Terminated`.
    Terminated,
}

impl StatusKind {
    /// The C `fmi2StatusKind` value of this kind.
    pub const fn raw(self) -> u32 {
        match self {
            Self::DoStepStatus => 0,
            Self::PendingStatus => 1,
            Self::LastSuccessfulTime => 2,
            Self::Terminated => 3,
        }
    }

    /// The status kind for a C value, if valid.
    pub fn from_raw(raw: u32) -> Option<Self> {
        Some(match raw {
            0 => Self::DoStepStatus,
            1 => Self::PendingStatus,
            2 => Self::LastSuccessfulTime,
            3 => Self::Terminated,
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn raw_values_match_the_standard_header() {
        for raw in 0..6 {
            assert_eq!(Status::from_raw(raw).map(Status::raw), Some(raw));
        }
        assert_eq!(Status::from_raw(6), None);
        assert_eq!(FmuKind::from_raw(1), Some(FmuKind::CoSimulation));
        assert_eq!(FmuKind::from_raw(7), None);
        assert_eq!(StatusKind::from_raw(3), Some(StatusKind::Terminated));
        assert_eq!(StatusKind::from_raw(4), None);
        for kind in [FmuKind::ModelExchange, FmuKind::CoSimulation] {
            assert_eq!(FmuKind::from_raw(kind.raw()), Some(kind));
        }
        for raw in 0..4 {
            assert_eq!(StatusKind::from_raw(raw).map(StatusKind::raw), Some(raw));
        }
    }
}
