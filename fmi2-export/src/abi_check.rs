//! The compile-time check that every symbol [`export_fmi2!`](crate::export_fmi2) emits has
//! the standard's function type ([`fmi2_abi::functions`]).

/// Coerces each symbol emitted by [`export_fmi2!`](crate::export_fmi2) to its alias above.
#[doc(hidden)]
#[macro_export]
macro_rules! abi_check {
    () => {
        const _: abi::fmi2GetTypesPlatformRS = fmi2GetTypesPlatform;
        const _: abi::fmi2GetVersionRS = fmi2GetVersion;
        const _: abi::fmi2SetDebugLoggingRS = fmi2SetDebugLogging;
        const _: abi::fmi2InstantiateRS = fmi2Instantiate;
        const _: abi::fmi2FreeInstanceRS = fmi2FreeInstance;
        const _: abi::fmi2SetupExperimentRS = fmi2SetupExperiment;
        const _: abi::fmi2EnterInitializationModeRS = fmi2EnterInitializationMode;
        const _: abi::fmi2ExitInitializationModeRS = fmi2ExitInitializationMode;
        const _: abi::fmi2TerminateRS = fmi2Terminate;
        const _: abi::fmi2ResetRS = fmi2Reset;
        const _: abi::fmi2GetRealRS = fmi2GetReal;
        const _: abi::fmi2GetIntegerRS = fmi2GetInteger;
        const _: abi::fmi2GetBooleanRS = fmi2GetBoolean;
        const _: abi::fmi2GetStringRS = fmi2GetString;
        const _: abi::fmi2SetRealRS = fmi2SetReal;
        const _: abi::fmi2SetIntegerRS = fmi2SetInteger;
        const _: abi::fmi2SetBooleanRS = fmi2SetBoolean;
        const _: abi::fmi2SetStringRS = fmi2SetString;
        const _: abi::fmi2GetFMUstateRS = fmi2GetFMUstate;
        const _: abi::fmi2SetFMUstateRS = fmi2SetFMUstate;
        const _: abi::fmi2FreeFMUstateRS = fmi2FreeFMUstate;
        const _: abi::fmi2SerializedFMUstateSizeRS = fmi2SerializedFMUstateSize;
        const _: abi::fmi2SerializeFMUstateRS = fmi2SerializeFMUstate;
        const _: abi::fmi2DeSerializeFMUstateRS = fmi2DeSerializeFMUstate;
        const _: abi::fmi2GetDirectionalDerivativeRS = fmi2GetDirectionalDerivative;
        const _: abi::fmi2EnterEventModeRS = fmi2EnterEventMode;
        const _: abi::fmi2NewDiscreteStatesRS = fmi2NewDiscreteStates;
        const _: abi::fmi2EnterContinuousTimeModeRS = fmi2EnterContinuousTimeMode;
        const _: abi::fmi2CompletedIntegratorStepRS = fmi2CompletedIntegratorStep;
        const _: abi::fmi2SetTimeRS = fmi2SetTime;
        const _: abi::fmi2SetContinuousStatesRS = fmi2SetContinuousStates;
        const _: abi::fmi2GetDerivativesRS = fmi2GetDerivatives;
        const _: abi::fmi2GetEventIndicatorsRS = fmi2GetEventIndicators;
        const _: abi::fmi2GetContinuousStatesRS = fmi2GetContinuousStates;
        const _: abi::fmi2GetNominalsOfContinuousStatesRS = fmi2GetNominalsOfContinuousStates;
        const _: abi::fmi2SetRealInputDerivativesRS = fmi2SetRealInputDerivatives;
        const _: abi::fmi2GetRealOutputDerivativesRS = fmi2GetRealOutputDerivatives;
        const _: abi::fmi2DoStepRS = fmi2DoStep;
        const _: abi::fmi2CancelStepRS = fmi2CancelStep;
        const _: abi::fmi2GetStatusRS = fmi2GetStatus;
        const _: abi::fmi2GetRealStatusRS = fmi2GetRealStatus;
        const _: abi::fmi2GetIntegerStatusRS = fmi2GetIntegerStatus;
        const _: abi::fmi2GetBooleanStatusRS = fmi2GetBooleanStatus;
        const _: abi::fmi2GetStringStatusRS = fmi2GetStringStatus;
    };
}
