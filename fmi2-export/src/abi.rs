//! The C function types of the 44 exported symbols, written with the standard's type names.
//!
//! [`export_fmi2!`](crate::export_fmi2) coerces every symbol it emits to the alias here, so a
//! symbol whose signature drifts does not compile. The C header generated from this module by
//! cbindgen is compiled, in the `tests` crate, against the official FMI 2.0 headers with
//! `__builtin_types_compatible_p(fmi2XxxRS, fmi2XxxTYPE*)` for each function: together the two
//! checks prove the exported signatures equal the standard's.
#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_int, c_uint, c_void};

use crate::ffi::{CallbackFunctions, EventInfoC};

/// `fmi2Component`.
pub type fmi2Component = *mut c_void;
/// `fmi2FMUstate`.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2Status` (a C enum, passed as `unsigned int`).
pub type fmi2Status = c_uint;
/// `fmi2Type`.
pub type fmi2Type = c_uint;
/// `fmi2StatusKind`.
pub type fmi2StatusKind = c_uint;
/// `fmi2Boolean`.
pub type fmi2Boolean = c_int;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = c_uint;
/// `fmi2String`.
pub type fmi2String = *const c_char;
/// `fmi2Byte`.
pub type fmi2Byte = c_char;
/// `fmi2CallbackFunctions`.
pub type fmi2CallbackFunctions = CallbackFunctions;
/// `fmi2EventInfo`.
pub type fmi2EventInfo = EventInfoC;

/// Size in bytes of `fmi2CallbackFunctions` on a 64-bit platform (checked in Rust and in C).
pub const FMI2RS_CALLBACK_FUNCTIONS_SIZE: usize = 40;
/// Size in bytes of `fmi2EventInfo` (checked in Rust and in C).
pub const FMI2RS_EVENT_INFO_SIZE: usize = 32;
const _: () = assert!(size_of::<CallbackFunctions>() == FMI2RS_CALLBACK_FUNCTIONS_SIZE);
const _: () = assert!(size_of::<EventInfoC>() == FMI2RS_EVENT_INFO_SIZE);

/// `fmi2GetTypesPlatform`.
pub type fmi2GetTypesPlatformRS = extern "C" fn() -> *const c_char;
/// `fmi2GetVersion`.
pub type fmi2GetVersionRS = extern "C" fn() -> *const c_char;
/// `fmi2SetDebugLogging`.
pub type fmi2SetDebugLoggingRS =
    extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status;
/// `fmi2Instantiate`.
pub type fmi2InstantiateRS = extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
/// `fmi2FreeInstance`.
pub type fmi2FreeInstanceRS = extern "C" fn(fmi2Component);
/// `fmi2SetupExperiment`.
pub type fmi2SetupExperimentRS = extern "C" fn(
    fmi2Component,
    fmi2Boolean,
    fmi2Real,
    fmi2Real,
    fmi2Boolean,
    fmi2Real,
) -> fmi2Status;
/// `fmi2EnterInitializationMode`.
pub type fmi2EnterInitializationModeRS = extern "C" fn(fmi2Component) -> fmi2Status;
/// `fmi2ExitInitializationMode`.
pub type fmi2ExitInitializationModeRS = extern "C" fn(fmi2Component) -> fmi2Status;
/// `fmi2Terminate`.
pub type fmi2TerminateRS = extern "C" fn(fmi2Component) -> fmi2Status;
/// `fmi2Reset`.
pub type fmi2ResetRS = extern "C" fn(fmi2Component) -> fmi2Status;
/// `fmi2GetReal`.
pub type fmi2GetRealRS =
    extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> fmi2Status;
/// `fmi2GetInteger`.
pub type fmi2GetIntegerRS =
    extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Integer) -> fmi2Status;
/// `fmi2GetBoolean`.
pub type fmi2GetBooleanRS =
    extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Boolean) -> fmi2Status;
/// `fmi2GetString`.
pub type fmi2GetStringRS =
    extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2String) -> fmi2Status;
/// `fmi2SetReal`.
pub type fmi2SetRealRS =
    extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Real) -> fmi2Status;
/// `fmi2SetInteger`.
pub type fmi2SetIntegerRS = extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Integer,
) -> fmi2Status;
/// `fmi2SetBoolean`.
pub type fmi2SetBooleanRS = extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Boolean,
) -> fmi2Status;
/// `fmi2SetString`.
pub type fmi2SetStringRS =
    extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2String) -> fmi2Status;
/// `fmi2GetFMUstate`.
pub type fmi2GetFMUstateRS = extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
/// `fmi2SetFMUstate`.
pub type fmi2SetFMUstateRS = extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status;
/// `fmi2FreeFMUstate`.
pub type fmi2FreeFMUstateRS = extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
/// `fmi2SerializedFMUstateSize`.
pub type fmi2SerializedFMUstateSizeRS =
    extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status;
/// `fmi2SerializeFMUstate`.
pub type fmi2SerializeFMUstateRS =
    extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status;
/// `fmi2DeSerializeFMUstate`.
pub type fmi2DeSerializeFMUstateRS =
    extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status;
/// `fmi2GetDirectionalDerivative`.
pub type fmi2GetDirectionalDerivativeRS = extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2ValueReference,
    usize,
    *const fmi2Real,
    *mut fmi2Real,
) -> fmi2Status;
/// `fmi2EnterEventMode`.
pub type fmi2EnterEventModeRS = extern "C" fn(fmi2Component) -> fmi2Status;
/// `fmi2NewDiscreteStates`.
pub type fmi2NewDiscreteStatesRS = extern "C" fn(fmi2Component, *mut fmi2EventInfo) -> fmi2Status;
/// `fmi2EnterContinuousTimeMode`.
pub type fmi2EnterContinuousTimeModeRS = extern "C" fn(fmi2Component) -> fmi2Status;
/// `fmi2CompletedIntegratorStep`.
pub type fmi2CompletedIntegratorStepRS =
    extern "C" fn(fmi2Component, fmi2Boolean, *mut fmi2Boolean, *mut fmi2Boolean) -> fmi2Status;
/// `fmi2SetTime`.
pub type fmi2SetTimeRS = extern "C" fn(fmi2Component, fmi2Real) -> fmi2Status;
/// `fmi2SetContinuousStates`.
pub type fmi2SetContinuousStatesRS =
    extern "C" fn(fmi2Component, *const fmi2Real, usize) -> fmi2Status;
/// `fmi2GetDerivatives`.
pub type fmi2GetDerivativesRS = extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
/// `fmi2GetEventIndicators`.
pub type fmi2GetEventIndicatorsRS =
    extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
/// `fmi2GetContinuousStates`.
pub type fmi2GetContinuousStatesRS =
    extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
/// `fmi2GetNominalsOfContinuousStates`.
pub type fmi2GetNominalsOfContinuousStatesRS =
    extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
/// `fmi2SetRealInputDerivatives`.
pub type fmi2SetRealInputDerivativesRS = extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Integer,
    *const fmi2Real,
) -> fmi2Status;
/// `fmi2GetRealOutputDerivatives`.
pub type fmi2GetRealOutputDerivativesRS = extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Integer,
    *mut fmi2Real,
) -> fmi2Status;
/// `fmi2DoStep`.
pub type fmi2DoStepRS = extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
/// `fmi2CancelStep`.
pub type fmi2CancelStepRS = extern "C" fn(fmi2Component) -> fmi2Status;
/// `fmi2GetStatus`.
pub type fmi2GetStatusRS =
    extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Status) -> fmi2Status;
/// `fmi2GetRealStatus`.
pub type fmi2GetRealStatusRS =
    extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Real) -> fmi2Status;
/// `fmi2GetIntegerStatus`.
pub type fmi2GetIntegerStatusRS =
    extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status;
/// `fmi2GetBooleanStatus`.
pub type fmi2GetBooleanStatusRS =
    extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status;
/// `fmi2GetStringStatus`.
pub type fmi2GetStringStatusRS =
    extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2String) -> fmi2Status;

/// The names of the 44 exported functions, for tests that look every symbol up.
pub const FUNCTION_NAMES: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The ten of them only Model Exchange has; the other 34 are Co-Simulation's (common + CS).
pub const MODEL_EXCHANGE_ONLY: [&str; 10] = [
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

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
