//! The FMI 2.0 call-sequence state machine (FMI 2.0.4, sections 3.2.3 and 4.2.4).
//!
//! Every exported function is a [`Call`]; [`Call::allowed_in`] says whether the standard
//! permits it in a [`MachineState`]. The instance checks this before doing anything else and
//! answers an illegal call with a logged "illegal call sequence" and `fmi2Error`.

use serde::{Deserialize, Serialize};

/// The states of the FMI 2.0 state machines of Model Exchange and Co-Simulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum MachineState {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Model Exchange: event mode.
    EventMode,
    /// Model Exchange: continuous-time mode.
    ContinuousTimeMode,
    /// Co-Simulation: the last step (or initialization) completed.
    StepComplete,
    /// Co-Simulation: the last `fmi2DoStep` returned `fmi2Discard`.
    StepFailed,
    /// After `fmi2Terminate`.
    Terminated,
    /// A call returned `fmi2Error`; reset, restore a state or free.
    Error,
    /// A call returned `fmi2Fatal`; free only.
    Fatal,
}

impl MachineState {
    /// The name of the state as the standard's figures give it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Instantiated => "instantiated",
            Self::InitializationMode => "initializationMode",
            Self::EventMode => "eventMode",
            Self::ContinuousTimeMode => "continuousTimeMode",
            Self::StepComplete => "stepComplete",
            Self::StepFailed => "stepFailed",
            Self::Terminated => "terminated",
            Self::Error => "error",
            Self::Fatal => "fatal",
        }
    }

    fn bit(self) -> u16 {
        1 << (self as u16)
    }
}

/// Every FMI 2.0 function that takes an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[allow(missing_docs)] // each variant is the fmi2 function of the same name
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetEventIndicators,
    GetContinuousStates,
    GetDerivatives,
    GetNominalsOfContinuousStates,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

const fn mask(states: &[MachineState]) -> u16 {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= 1 << (states[i] as u16);
        i += 1;
    }
    m
}

use MachineState as S;

const ANY_BUT_FATAL: u16 = mask(&[
    S::Instantiated,
    S::InitializationMode,
    S::EventMode,
    S::ContinuousTimeMode,
    S::StepComplete,
    S::StepFailed,
    S::Terminated,
    S::Error,
]);
const GETTERS: u16 = mask(&[
    S::InitializationMode,
    S::EventMode,
    S::ContinuousTimeMode,
    S::StepComplete,
    S::StepFailed,
    S::Terminated,
    S::Error,
]);
const ME_STATE_GETTERS: u16 = mask(&[
    S::InitializationMode,
    S::EventMode,
    S::ContinuousTimeMode,
    S::Terminated,
    S::Error,
]);
const CS_STATUS: u16 = mask(&[S::StepComplete, S::StepFailed, S::Terminated]);

impl Call {
    /// The C name of the function.
    pub fn name(self) -> &'static str {
        match self {
            Self::SetDebugLogging => "fmi2SetDebugLogging",
            Self::FreeInstance => "fmi2FreeInstance",
            Self::SetupExperiment => "fmi2SetupExperiment",
            Self::EnterInitializationMode => "fmi2EnterInitializationMode",
            Self::ExitInitializationMode => "fmi2ExitInitializationMode",
            Self::Terminate => "fmi2Terminate",
            Self::Reset => "fmi2Reset",
            Self::GetReal => "fmi2GetReal",
            Self::GetInteger => "fmi2GetInteger",
            Self::GetBoolean => "fmi2GetBoolean",
            Self::GetString => "fmi2GetString",
            Self::SetReal => "fmi2SetReal",
            Self::SetInteger => "fmi2SetInteger",
            Self::SetBoolean => "fmi2SetBoolean",
            Self::SetString => "fmi2SetString",
            Self::GetFMUstate => "fmi2GetFMUstate",
            Self::SetFMUstate => "fmi2SetFMUstate",
            Self::FreeFMUstate => "fmi2FreeFMUstate",
            Self::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Self::SerializeFMUstate => "fmi2SerializeFMUstate",
            Self::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Self::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Self::EnterEventMode => "fmi2EnterEventMode",
            Self::NewDiscreteStates => "fmi2NewDiscreteStates",
            Self::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Self::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Self::SetTime => "fmi2SetTime",
            Self::SetContinuousStates => "fmi2SetContinuousStates",
            Self::GetEventIndicators => "fmi2GetEventIndicators",
            Self::GetContinuousStates => "fmi2GetContinuousStates",
            Self::GetDerivatives => "fmi2GetDerivatives",
            Self::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
            Self::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Self::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Self::DoStep => "fmi2DoStep",
            Self::CancelStep => "fmi2CancelStep",
            Self::GetStatus => "fmi2GetStatus",
            Self::GetRealStatus => "fmi2GetRealStatus",
            Self::GetIntegerStatus => "fmi2GetIntegerStatus",
            Self::GetBooleanStatus => "fmi2GetBooleanStatus",
            Self::GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// The set of states in which the standard allows this call, as a bit mask.
    fn mask(self) -> u16 {
        match self {
            Self::SetDebugLogging
            | Self::FreeInstance
            | Self::Reset
            | Self::GetFMUstate
            | Self::SetFMUstate
            | Self::FreeFMUstate
            | Self::SerializedFMUstateSize
            | Self::SerializeFMUstate
            | Self::DeSerializeFMUstate => ANY_BUT_FATAL,
            Self::SetupExperiment | Self::EnterInitializationMode => mask(&[S::Instantiated]),
            Self::ExitInitializationMode => mask(&[S::InitializationMode]),
            Self::Terminate => mask(&[
                S::EventMode,
                S::ContinuousTimeMode,
                S::StepComplete,
                S::StepFailed,
            ]),
            Self::GetReal
            | Self::GetInteger
            | Self::GetBoolean
            | Self::GetString
            | Self::GetDirectionalDerivative => GETTERS,
            Self::SetReal => mask(&[
                S::Instantiated,
                S::InitializationMode,
                S::EventMode,
                S::ContinuousTimeMode,
                S::StepComplete,
            ]),
            Self::SetInteger | Self::SetBoolean | Self::SetString => mask(&[
                S::Instantiated,
                S::InitializationMode,
                S::EventMode,
                S::StepComplete,
            ]),
            Self::EnterEventMode => mask(&[S::EventMode, S::ContinuousTimeMode]),
            Self::NewDiscreteStates | Self::EnterContinuousTimeMode => mask(&[S::EventMode]),
            Self::CompletedIntegratorStep | Self::SetContinuousStates => {
                mask(&[S::ContinuousTimeMode])
            }
            Self::SetTime => mask(&[S::EventMode, S::ContinuousTimeMode]),
            Self::GetEventIndicators | Self::GetContinuousStates => ME_STATE_GETTERS,
            Self::GetDerivatives => {
                mask(&[S::EventMode, S::ContinuousTimeMode, S::Terminated, S::Error])
            }
            Self::GetNominalsOfContinuousStates => mask(&[
                S::Instantiated,
                S::EventMode,
                S::ContinuousTimeMode,
                S::Terminated,
                S::Error,
            ]),
            Self::SetRealInputDerivatives => {
                mask(&[S::Instantiated, S::InitializationMode, S::StepComplete])
            }
            Self::GetRealOutputDerivatives => {
                mask(&[S::StepComplete, S::StepFailed, S::Terminated, S::Error])
            }
            Self::DoStep => mask(&[S::StepComplete]),
            // This layer never returns fmi2Pending, so no step is ever in progress.
            Self::CancelStep => 0,
            Self::GetStatus
            | Self::GetRealStatus
            | Self::GetIntegerStatus
            | Self::GetBooleanStatus
            | Self::GetStringStatus => CS_STATUS,
        }
    }

    /// Whether the standard allows this call in `state`.
    pub fn allowed_in(self, state: MachineState) -> bool {
        self.mask() & state.bit() != 0
    }

    /// Whether the call belongs to the Model Exchange interface only.
    pub fn is_model_exchange_only(self) -> bool {
        matches!(
            self,
            Self::EnterEventMode
                | Self::NewDiscreteStates
                | Self::EnterContinuousTimeMode
                | Self::CompletedIntegratorStep
                | Self::SetTime
                | Self::SetContinuousStates
                | Self::GetEventIndicators
                | Self::GetContinuousStates
                | Self::GetDerivatives
                | Self::GetNominalsOfContinuousStates
        )
    }

    /// Whether the call belongs to the Co-Simulation interface only.
    pub fn is_co_simulation_only(self) -> bool {
        matches!(
            self,
            Self::SetRealInputDerivatives
                | Self::GetRealOutputDerivatives
                | Self::DoStep
                | Self::CancelStep
                | Self::GetStatus
                | Self::GetRealStatus
                | Self::GetIntegerStatus
                | Self::GetBooleanStatus
                | Self::GetStringStatus
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_after_a_completed_step() {
        assert!(Call::DoStep.allowed_in(S::StepComplete));
        for s in [
            S::Instantiated,
            S::InitializationMode,
            S::StepFailed,
            S::Terminated,
            S::Error,
        ] {
            assert!(!Call::DoStep.allowed_in(s), "{s:?}");
        }
    }

    #[test]
    fn fatal_allows_nothing_but_free() {
        // FreeInstance is handled before the state check; every other call is rejected.
        assert!(!Call::Reset.allowed_in(S::Fatal));
        assert!(!Call::GetReal.allowed_in(S::Fatal));
        assert!(!Call::SetFMUstate.allowed_in(S::Fatal));
    }

    #[test]
    fn getters_are_refused_before_initialization() {
        assert!(!Call::GetReal.allowed_in(S::Instantiated));
        assert!(Call::GetReal.allowed_in(S::InitializationMode));
        assert!(Call::GetReal.allowed_in(S::Error));
    }
}
