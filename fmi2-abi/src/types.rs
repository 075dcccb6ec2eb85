//! The C data types of FMI 2.0 as the functions pass them: handles, the enums as `unsigned
//! int`, `fmi2CallbackFunctions` and `fmi2EventInfo` (field order and types as in
//! `fmi2FunctionTypes.h`).

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`.
pub type Component = *mut c_void;
/// `fmi2FMUstate`.
pub type FmuState = *mut c_void;
/// `fmi2Status`, `fmi2Type` and `fmi2StatusKind` are C enums: passed as `unsigned int`.
pub type RawEnum = c_uint;
/// `fmi2Boolean`.
pub type RawBoolean = c_int;
/// `fmi2ValueReference`.
pub type ValueReference = c_uint;

/// `fmi2CallbackLogger`.
pub type LoggerCallback =
    unsafe extern "C" fn(*mut c_void, *const c_char, RawEnum, *const c_char, *const c_char, ...);

/// `fmi2CallbackFunctions` (field order and types as in `fmi2FunctionTypes.h`).
#[repr(C)]
pub struct CallbackFunctions {
    /// `logger`, may be NULL.
    pub logger: Option<LoggerCallback>,
    /// `allocateMemory` (not used: `canNotUseMemoryManagementFunctions="true"`).
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// `freeMemory` (not used).
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// `stepFinished` (not used: no asynchronous steps).
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, RawEnum)>,
    /// `componentEnvironment`, passed back to the logger untouched.
    pub component_environment: *mut c_void,
}

/// `fmi2EventInfo`.
#[repr(C)]
pub struct EventInfoC {
    /// `newDiscreteStatesNeeded`.
    pub new_discrete_states_needed: RawBoolean,
    /// `terminateSimulation`.
    pub terminate_simulation: RawBoolean,
    /// `nominalsOfContinuousStatesChanged`.
    pub nominals_of_continuous_states_changed: RawBoolean,
    /// `valuesOfContinuousStatesChanged`.
    pub values_of_continuous_states_changed: RawBoolean,
    /// `nextEventTimeDefined`.
    pub next_event_time_defined: RawBoolean,
    /// `nextEventTime`.
    pub next_event_time: f64,
}
