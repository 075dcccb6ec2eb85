//! The C function types of the 44 FMI 2.0 functions, written with the standard's type names,
//! and their names.
//!
//! The export layer coerces every symbol it emits to the alias here, so a symbol whose
//! signature drifts does not compile; the importer calls the symbols it resolves through the
//! same aliases. The C header generated from this module by cbindgen is compiled, in the
//! `tests` crate, against the official FMI 2.0 headers with
//! `__builtin_types_compatible_p(fmi2XxxRS, fmi2XxxTYPE*)` for each function: together the two
//! checks prove the signatures equal the standard's.
#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_int, c_uint, c_void};

use crate::types::{CallbackFunctions, EventInfoC};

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
pub type fmi2GetTypesPlatformRS = unsafe extern "C" fn() -> *const c_char;
/// `fmi2GetVersion`.
pub type fmi2GetVersionRS = unsafe extern "C" fn() -> *const c_char;
/// `fmi2SetDebugLogging`.
pub type fmi2SetDebugLoggingRS =
    unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status;
/// `fmi2Instantiate`.
pub type fmi2InstantiateRS = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
/// `fmi2FreeInstance`.
pub type fmi2FreeInstanceRS = unsafe extern "C" fn(fmi2Component);
/// `fmi2SetupExperiment`.
pub type fmi2SetupExperimentRS = unsafe extern "C" fn(
    fmi2Component,
    fmi2Boolean,
    fmi2Real,
    fmi2Real,
    fmi2Boolean,
    fmi2Real,
) -> fmi2Status;
/// `fmi2EnterInitializationMode`.
pub type fmi2EnterInitializationModeRS = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
/// `fmi2ExitInitializationMode`.
pub type fmi2ExitInitializationModeRS = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
/// `fmi2Terminate`.
pub type fmi2TerminateRS = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
/// `fmi2Reset`.
pub type fmi2ResetRS = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
/// `fmi2GetReal`.
pub type fmi2GetRealRS = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *mut fmi2Real,
) -> fmi2Status;
/// `fmi2GetInteger`.
pub type fmi2GetIntegerRS = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *mut fmi2Integer,
) -> fmi2Status;
/// `fmi2GetBoolean`.
pub type fmi2GetBooleanRS = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *mut fmi2Boolean,
) -> fmi2Status;
/// `fmi2GetString`.
pub type fmi2GetStringRS = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *mut fmi2String,
) -> fmi2Status;
/// `fmi2SetReal`.
pub type fmi2SetRealRS = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Real,
) -> fmi2Status;
/// `fmi2SetInteger`.
pub type fmi2SetIntegerRS = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Integer,
) -> fmi2Status;
/// `fmi2SetBoolean`.
pub type fmi2SetBooleanRS = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Boolean,
) -> fmi2Status;
/// `fmi2SetString`.
pub type fmi2SetStringRS = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2String,
) -> fmi2Status;
/// `fmi2GetFMUstate`.
pub type fmi2GetFMUstateRS = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
/// `fmi2SetFMUstate`.
pub type fmi2SetFMUstateRS = unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status;
/// `fmi2FreeFMUstate`.
pub type fmi2FreeFMUstateRS = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
/// `fmi2SerializedFMUstateSize`.
pub type fmi2SerializedFMUstateSizeRS =
    unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status;
/// `fmi2SerializeFMUstate`.
pub type fmi2SerializeFMUstateRS =
    unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status;
/// `fmi2DeSerializeFMUstate`.
pub type fmi2DeSerializeFMUstateRS =
    unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status;
/// `fmi2GetDirectionalDerivative`.
pub type fmi2GetDirectionalDerivativeRS = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2ValueReference,
    usize,
    *const fmi2Real,
    *mut fmi2Real,
) -> fmi2Status;
/// `fmi2EnterEventMode`.
pub type fmi2EnterEventModeRS = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
/// `fmi2NewDiscreteStates`.
pub type fmi2NewDiscreteStatesRS =
    unsafe extern "C" fn(fmi2Component, *mut fmi2EventInfo) -> fmi2Status;
/// `fmi2EnterContinuousTimeMode`.
pub type fmi2EnterContinuousTimeModeRS = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
/// `fmi2CompletedIntegratorStep`.
pub type fmi2CompletedIntegratorStepRS = unsafe extern "C" fn(
    fmi2Component,
    fmi2Boolean,
    *mut fmi2Boolean,
    *mut fmi2Boolean,
) -> fmi2Status;
/// `fmi2SetTime`.
pub type fmi2SetTimeRS = unsafe extern "C" fn(fmi2Component, fmi2Real) -> fmi2Status;
/// `fmi2SetContinuousStates`.
pub type fmi2SetContinuousStatesRS =
    unsafe extern "C" fn(fmi2Component, *const fmi2Real, usize) -> fmi2Status;
/// `fmi2GetDerivatives`.
pub type fmi2GetDerivativesRS =
    unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
/// `fmi2GetEventIndicators`.
pub type fmi2GetEventIndicatorsRS =
    unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
/// `fmi2GetContinuousStates`.
pub type fmi2GetContinuousStatesRS =
    unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
/// `fmi2GetNominalsOfContinuousStates`.
pub type fmi2GetNominalsOfContinuousStatesRS =
    unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
/// `fmi2SetRealInputDerivatives`.
pub type fmi2SetRealInputDerivativesRS = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Integer,
    *const fmi2Real,
) -> fmi2Status;
/// `fmi2GetRealOutputDerivatives`.
pub type fmi2GetRealOutputDerivativesRS = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Integer,
    *mut fmi2Real,
) -> fmi2Status;
/// `fmi2DoStep`.
pub type fmi2DoStepRS =
    unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
/// `fmi2CancelStep`.
pub type fmi2CancelStepRS = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
/// `fmi2GetStatus`.
pub type fmi2GetStatusRS =
    unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Status) -> fmi2Status;
/// `fmi2GetRealStatus`.
pub type fmi2GetRealStatusRS =
    unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Real) -> fmi2Status;
/// `fmi2GetIntegerStatus`.
pub type fmi2GetIntegerStatusRS =
    unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status;
/// `fmi2GetBooleanStatus`.
pub type fmi2GetBooleanStatusRS =
    unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status;
/// `fmi2GetStringStatus`.
pub type fmi2GetStringStatusRS =
    unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2String) -> fmi2Status;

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
