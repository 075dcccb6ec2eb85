//! The 44 FMI 2.0 functions, each written once in [`fmi2_function_table!`] with the
//! standard's type names: their function types ([`fn_types`]) and names are made from it
//! here, the symbols the export layer emits are made from it in `fmi2-export`, and the
//! importer calls the symbols it resolves through the same types.
//!
//! [`DECLARATIONS`], the same table as Rust source, is translated to C by cbindgen and
//! compiled in the `tests` crate against the official FMI 2.0 headers with
//! `__builtin_types_compatible_p(fmi2XxxRS, fmi2XxxTYPE*)` for each function: the proof that
//! the table's signatures are the standard's.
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

/// Hands the table of the 44 FMI 2.0 functions to the macro `$then`, one row per function:
/// its C name, the name of the export layer's implementation, and its parameters and result
/// in the standard's types (the aliases above). The one place each signature is written: the
/// function types of this module, the symbols `fmi2-export` emits and the C check against the
/// standard's headers are all made from it.
#[macro_export]
macro_rules! fmi2_function_table {
    ($then:path) => {
        $then! {
            fmi2GetTypesPlatform get_types_platform () -> fmi2String;
            fmi2GetVersion get_version () -> fmi2String;
            fmi2SetDebugLogging set_debug_logging (
                c: fmi2Component, logging_on: fmi2Boolean, n_categories: usize,
                categories: *const fmi2String
            ) -> fmi2Status;
            fmi2Instantiate instantiate (
                instance_name: fmi2String, fmu_type: fmi2Type, guid: fmi2String,
                resource_location: fmi2String, functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean, logging_on: fmi2Boolean
            ) -> fmi2Component;
            fmi2FreeInstance free_instance (c: fmi2Component) -> ();
            fmi2SetupExperiment setup_experiment (
                c: fmi2Component, tolerance_defined: fmi2Boolean, tolerance: fmi2Real,
                start_time: fmi2Real, stop_time_defined: fmi2Boolean, stop_time: fmi2Real
            ) -> fmi2Status;
            fmi2EnterInitializationMode enter_initialization_mode (c: fmi2Component) -> fmi2Status;
            fmi2ExitInitializationMode exit_initialization_mode (c: fmi2Component) -> fmi2Status;
            fmi2Terminate terminate (c: fmi2Component) -> fmi2Status;
            fmi2Reset reset (c: fmi2Component) -> fmi2Status;
            fmi2GetReal get_real (
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real
            ) -> fmi2Status;
            fmi2GetInteger get_integer (
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *mut fmi2Integer
            ) -> fmi2Status;
            fmi2GetBoolean get_boolean (
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *mut fmi2Boolean
            ) -> fmi2Status;
            fmi2GetString get_string (
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *mut fmi2String
            ) -> fmi2Status;
            fmi2SetReal set_real (
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *const fmi2Real
            ) -> fmi2Status;
            fmi2SetInteger set_integer (
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *const fmi2Integer
            ) -> fmi2Status;
            fmi2SetBoolean set_boolean (
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *const fmi2Boolean
            ) -> fmi2Status;
            fmi2SetString set_string (
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *const fmi2String
            ) -> fmi2Status;
            fmi2GetFMUstate get_fmu_state (c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status;
            fmi2SetFMUstate set_fmu_state (c: fmi2Component, state: fmi2FMUstate) -> fmi2Status;
            fmi2FreeFMUstate free_fmu_state (c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status;
            fmi2SerializedFMUstateSize serialized_fmu_state_size (
                c: fmi2Component, state: fmi2FMUstate, size: *mut usize
            ) -> fmi2Status;
            fmi2SerializeFMUstate serialize_fmu_state (
                c: fmi2Component, state: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize
            ) -> fmi2Status;
            fmi2DeSerializeFMUstate deserialize_fmu_state (
                c: fmi2Component, bytes: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate
            ) -> fmi2Status;
            fmi2GetDirectionalDerivative get_directional_derivative (
                c: fmi2Component, unknown: *const fmi2ValueReference, n_unknown: usize,
                known: *const fmi2ValueReference, n_known: usize, dv_known: *const fmi2Real,
                dv_unknown: *mut fmi2Real
            ) -> fmi2Status;
            fmi2EnterEventMode enter_event_mode (c: fmi2Component) -> fmi2Status;
            fmi2NewDiscreteStates new_discrete_states (
                c: fmi2Component, event_info: *mut fmi2EventInfo
            ) -> fmi2Status;
            fmi2EnterContinuousTimeMode enter_continuous_time_mode (c: fmi2Component) -> fmi2Status;
            fmi2CompletedIntegratorStep completed_integrator_step (
                c: fmi2Component, no_set_fmu_state_prior: fmi2Boolean,
                enter_event_mode: *mut fmi2Boolean, terminate_simulation: *mut fmi2Boolean
            ) -> fmi2Status;
            fmi2SetTime set_time (c: fmi2Component, time: fmi2Real) -> fmi2Status;
            fmi2SetContinuousStates set_continuous_states (
                c: fmi2Component, x: *const fmi2Real, nx: usize
            ) -> fmi2Status;
            fmi2GetDerivatives get_derivatives (
                c: fmi2Component, derivatives: *mut fmi2Real, nx: usize
            ) -> fmi2Status;
            fmi2GetEventIndicators get_event_indicators (
                c: fmi2Component, indicators: *mut fmi2Real, ni: usize
            ) -> fmi2Status;
            fmi2GetContinuousStates get_continuous_states (
                c: fmi2Component, x: *mut fmi2Real, nx: usize
            ) -> fmi2Status;
            fmi2GetNominalsOfContinuousStates get_nominals_of_continuous_states (
                c: fmi2Component, x_nominal: *mut fmi2Real, nx: usize
            ) -> fmi2Status;
            fmi2SetRealInputDerivatives set_real_input_derivatives (
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                order: *const fmi2Integer, value: *const fmi2Real
            ) -> fmi2Status;
            fmi2GetRealOutputDerivatives get_real_output_derivatives (
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                order: *const fmi2Integer, value: *mut fmi2Real
            ) -> fmi2Status;
            fmi2DoStep do_step (
                c: fmi2Component, current_communication_point: fmi2Real,
                communication_step_size: fmi2Real, no_set_fmu_state_prior: fmi2Boolean
            ) -> fmi2Status;
            fmi2CancelStep cancel_step (c: fmi2Component) -> fmi2Status;
            fmi2GetStatus get_status (
                c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Status
            ) -> fmi2Status;
            fmi2GetRealStatus get_real_status (
                c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Real
            ) -> fmi2Status;
            fmi2GetIntegerStatus get_integer_status (
                c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Integer
            ) -> fmi2Status;
            fmi2GetBooleanStatus get_boolean_status (
                c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Boolean
            ) -> fmi2Status;
            fmi2GetStringStatus get_string_status (
                c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2String
            ) -> fmi2Status;
        }
    };
}

/// From the table: the function types `fmi2XxxRS`, the names, and the declarations as Rust
/// source for the C check.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi2_function_types {
    ($($name:ident $rust:ident ($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty;)*) => {
        /// The function types, each named as its function (`fmi2GetReal` has the type
        /// `fn_types::fmi2GetReal`).
        pub mod fn_types {
            #![allow(non_camel_case_types)]
            use super::*;
            $(
                #[doc = concat!("`", stringify!($name), "`.")]
                pub type $name = unsafe extern "C" fn($($ty),*) -> $ret;
            )*
        }

        /// The names of the 44 functions, in the standard's order.
        pub const FUNCTION_NAMES: [&str; [$(stringify!($name)),*].len()] = [$(stringify!($name)),*];
        const _: () = assert!(FUNCTION_NAMES.len() == 44);

        /// The function types as Rust source, `pub type fmi2XxxRS = unsafe extern "C"
        /// fn(...) -> ...;` one per line: what the C check gives cbindgen to translate.
        pub const DECLARATIONS: &str = concat!($(
            "pub type ", stringify!($name), "RS = unsafe extern \"C\" fn(",
            $(stringify!($ty), ", ",)* ") -> ", stringify!($ret), ";\n",
        )*);
    };
}

fmi2_function_table!(crate::fmi2_function_types);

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
