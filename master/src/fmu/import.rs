//! The import side's C boundary: loading an FMU's binary and calling its `fmi2*` functions.
//! Every import-side `unsafe` of the project is in this module.
//!
//! [`Library`] resolves the 34 functions of FMI 2.0 Co-Simulation (the set FMPy requires
//! too); [`Instance`] owns one `fmi2Component` and exposes each call as a safe method that
//! returns the FMU's status. The FMU's log messages arrive through a small C shim (the logger
//! callback is variadic) and are kept with the instance until [`Instance::take_messages`].

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

pub use fmi2_abi::Status;
use fmi2_abi::functions::fn_types as t;
use fmi2_abi::types::{CallbackFunctions, Component, RawEnum};
use fmi2_abi::{FUNCTION_NAMES, FmuKind, MODEL_EXCHANGE_ONLY, StatusKind};

/// A message the FMU sent to the logger callback.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct LogMessage {
    /// The instance name the FMU gave.
    pub instance: String,
    /// The status the FMU gave.
    pub status: String,
    /// The category.
    pub category: String,
    /// The formatted text.
    pub message: String,
}

/// Why a binary could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// dlopen failed.
    #[error("cannot load {path}: {message}")]
    Open {
        /// The binary.
        path: PathBuf,
        /// The loader's message.
        message: String,
    },
    /// A function of FMI 2.0 Co-Simulation is not exported.
    #[error("{path} does not export {symbol} (every FMI 2.0 Co-Simulation function is required)")]
    MissingSymbol {
        /// The binary.
        path: PathBuf,
        /// The function.
        symbol: String,
    },
}

/// A call that returned fmi2Error or fmi2Fatal (or an unknown status).
#[derive(Debug, Clone, thiserror::Error)]
#[error("{call} returned {status}{}", if messages.is_empty() { String::new() } else { format!(": {}", messages.join(" | ")) })]
pub struct CallError {
    /// The function.
    pub call: &'static str,
    /// The status name.
    pub status: &'static str,
    /// Whether the instance is unusable (fmi2Fatal).
    pub fatal: bool,
    /// What the FMU logged during the call.
    pub messages: Vec<String>,
}

/// The functions the master calls, with the standard's types; the other Co-Simulation
/// functions are checked present.
struct Api {
    instantiate: t::fmi2Instantiate,
    free_instance: t::fmi2FreeInstance,
    setup_experiment: t::fmi2SetupExperiment,
    enter_initialization_mode: t::fmi2EnterInitializationMode,
    exit_initialization_mode: t::fmi2ExitInitializationMode,
    terminate: t::fmi2Terminate,
    reset: t::fmi2Reset,
    get_real: t::fmi2GetReal,
    set_real: t::fmi2SetReal,
    get_integer: t::fmi2GetInteger,
    set_integer: t::fmi2SetInteger,
    get_boolean: t::fmi2GetBoolean,
    set_boolean: t::fmi2SetBoolean,
    set_string: t::fmi2SetString,
    do_step: t::fmi2DoStep,
    get_real_status: t::fmi2GetRealStatus,
    get_boolean_status: t::fmi2GetBooleanStatus,
    get_fmu_state: t::fmi2GetFMUstate,
    free_fmu_state: t::fmi2FreeFMUstate,
    serialized_fmu_state_size: t::fmi2SerializedFMUstateSize,
    serialize_fmu_state: t::fmi2SerializeFMUstate,
}

/// The 34 functions of FMI 2.0 Co-Simulation (common and CS): all but the Model Exchange
/// ones.
pub fn co_simulation_functions() -> impl Iterator<Item = &'static str> {
    FUNCTION_NAMES
        .into_iter()
        .filter(|name| !MODEL_EXCHANGE_ONLY.contains(name))
}

/// A loaded FMU binary.
pub struct Library {
    path: PathBuf,
    api: Api,
    // Declared last: dropped after `api`, whose pointers point into it.
    _library: libloading::Library,
}

impl std::fmt::Debug for Library {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Library").field("path", &self.path).finish()
    }
}

/// Resolves `name` as a function pointer of type `T`.
///
/// # Safety
/// `T` must be the function type the library defines under `name`.
unsafe fn symbol<T: Copy>(
    lib: &libloading::Library,
    path: &Path,
    name: &str,
) -> Result<T, LoadError> {
    let mut bytes = name.as_bytes().to_vec();
    bytes.push(0);
    // SAFETY: by the contract, T is the symbol's type; the pointer is used only while
    // `lib` is alive (Library keeps it).
    unsafe { lib.get::<T>(&bytes) }
        .map(|s| *s)
        .map_err(|_| LoadError::MissingSymbol {
            path: path.to_owned(),
            symbol: name.to_owned(),
        })
}

impl Library {
    /// Loads the binary at `path` and resolves every Co-Simulation function.
    pub fn open(path: &Path) -> Result<Arc<Self>, LoadError> {
        // SAFETY: loading a shared object runs its initializers; an FMU binary is trusted
        // code by the nature of FMI (the importer runs it in-process).
        let lib = unsafe { libloading::Library::new(path) }.map_err(|e| LoadError::Open {
            path: path.to_owned(),
            message: e.to_string(),
        })?;
        for name in co_simulation_functions() {
            // SAFETY: only checks presence; the pointer type is not used.
            unsafe { symbol::<*const c_void>(&lib, path, name) }?;
        }
        // SAFETY: each type is the fmi2FunctionTypes.h signature of the named function.
        let api = unsafe {
            Api {
                instantiate: symbol(&lib, path, "fmi2Instantiate")?,
                free_instance: symbol(&lib, path, "fmi2FreeInstance")?,
                setup_experiment: symbol(&lib, path, "fmi2SetupExperiment")?,
                enter_initialization_mode: symbol(&lib, path, "fmi2EnterInitializationMode")?,
                exit_initialization_mode: symbol(&lib, path, "fmi2ExitInitializationMode")?,
                terminate: symbol(&lib, path, "fmi2Terminate")?,
                reset: symbol(&lib, path, "fmi2Reset")?,
                get_real: symbol(&lib, path, "fmi2GetReal")?,
                set_real: symbol(&lib, path, "fmi2SetReal")?,
                get_integer: symbol(&lib, path, "fmi2GetInteger")?,
                set_integer: symbol(&lib, path, "fmi2SetInteger")?,
                get_boolean: symbol(&lib, path, "fmi2GetBoolean")?,
                set_boolean: symbol(&lib, path, "fmi2SetBoolean")?,
                set_string: symbol(&lib, path, "fmi2SetString")?,
                do_step: symbol(&lib, path, "fmi2DoStep")?,
                get_real_status: symbol(&lib, path, "fmi2GetRealStatus")?,
                get_boolean_status: symbol(&lib, path, "fmi2GetBooleanStatus")?,
                get_fmu_state: symbol(&lib, path, "fmi2GetFMUstate")?,
                free_fmu_state: symbol(&lib, path, "fmi2FreeFMUstate")?,
                serialized_fmu_state_size: symbol(&lib, path, "fmi2SerializedFMUstateSize")?,
                serialize_fmu_state: symbol(&lib, path, "fmi2SerializeFMUstate")?,
            }
        };
        Ok(Arc::new(Self {
            path: path.to_owned(),
            api,
            _library: lib,
        }))
    }

    /// The binary's path.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

type ReceiveFn = extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

/// What `componentEnvironment` points to: the Rust receiver and its state.
#[repr(C)]
struct Environment {
    receive: ReceiveFn,
    user: *mut c_void,
}

unsafe extern "C" {
    fn cosim_fill_callbacks(callbacks: *mut CallbackFunctions, environment: *mut Environment);
}

/// The messages an instance has logged.
#[derive(Debug, Default)]
struct LogBook {
    messages: Mutex<Vec<LogMessage>>,
}

fn status_name(raw: c_int) -> String {
    u32::try_from(raw)
        .ok()
        .and_then(Status::from_raw)
        .map(|s| s.name().to_owned())
        .unwrap_or_else(|| format!("status {raw}"))
}

/// Receives one formatted message from the shim.
extern "C" fn receive(
    user: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        if user.is_null() {
            return;
        }
        // SAFETY: `user` is the LogBook the instance owns for as long as the FMU can call
        // back; the strings are NUL-terminated (the shim passes "" for NULL).
        let book = unsafe { &*(user as *const LogBook) };
        let text = |p: *const c_char| {
            if p.is_null() {
                String::new()
            } else {
                // SAFETY: see above.
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        let entry = LogMessage {
            instance: text(instance),
            status: status_name(status),
            category: text(category),
            message: text(message),
        };
        if let Ok(mut m) = book.messages.lock() {
            m.push(entry);
        }
    });
}

/// The interface an instance is created for (only Co-Simulation here).
const CO_SIMULATION: RawEnum = FmuKind::CoSimulation.raw();
/// `fmi2LastSuccessfulTime`.
const LAST_SUCCESSFUL_TIME: RawEnum = StatusKind::LastSuccessfulTime.raw();
/// `fmi2Terminated`.
const TERMINATED: RawEnum = StatusKind::Terminated.raw();

/// One Co-Simulation instance of an FMU.
pub struct Instance {
    library: Arc<Library>,
    component: Component,
    name: String,
    book: Arc<LogBook>,
    _environment: Box<Environment>,
    _callbacks: Box<CallbackFunctions>,
}

// SAFETY: FMI 2.0 lets an importer call an instance from any thread as long as calls do
// not overlap; Instance is not Sync, and &mut self on every call rules out overlap.
unsafe impl Send for Instance {}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .finish()
    }
}

fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

impl Instance {
    /// `fmi2Instantiate` for Co-Simulation; `Err` carries what the FMU logged.
    pub fn instantiate(
        library: Arc<Library>,
        name: &str,
        guid: &str,
        resource_uri: &str,
        logging_on: bool,
    ) -> Result<Self, Vec<String>> {
        let book = Arc::new(LogBook::default());
        let mut environment = Box::new(Environment {
            receive,
            user: Arc::as_ptr(&book) as *mut c_void,
        });
        let mut callbacks = Box::new(CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        });
        // SAFETY: both boxes are live and keep their addresses for the instance's lifetime.
        unsafe { cosim_fill_callbacks(&mut *callbacks, &mut *environment) };
        let (c_name, c_guid, c_uri) = (c_string(name), c_string(guid), c_string(resource_uri));
        // SAFETY: arguments as fmi2Instantiate requires; the strings live through the call
        // (the FMU copies what it keeps), the callbacks as long as the instance.
        let component = unsafe {
            (library.api.instantiate)(
                c_name.as_ptr(),
                CO_SIMULATION,
                c_guid.as_ptr(),
                c_uri.as_ptr(),
                &*callbacks,
                0,
                c_int::from(logging_on),
            )
        };
        let drained = book
            .messages
            .lock()
            .map(|mut m| std::mem::take(&mut *m))
            .unwrap_or_default();
        if component.is_null() {
            return Err(drained.into_iter().map(|m| m.message).collect());
        }
        if let Ok(mut m) = book.messages.lock() {
            *m = drained;
        }
        Ok(Self {
            library,
            component,
            name: name.to_owned(),
            book,
            _environment: environment,
            _callbacks: callbacks,
        })
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Everything the FMU logged since the last call of this function.
    pub fn take_messages(&self) -> Vec<LogMessage> {
        self.book
            .messages
            .lock()
            .map(|mut m| std::mem::take(&mut *m))
            .unwrap_or_default()
    }

    fn check(&self, call: &'static str, raw: RawEnum) -> Result<Status, CallError> {
        match Status::from_raw(raw) {
            Some(s @ (Status::Ok | Status::Warning | Status::Discard | Status::Pending)) => Ok(s),
            other => {
                let messages = self
                    .book
                    .messages
                    .lock()
                    .map(|m| {
                        m.iter()
                            .filter(|e| e.status != "fmi2OK")
                            .map(|e| e.message.clone())
                            .collect()
                    })
                    .unwrap_or_default();
                Err(CallError {
                    call,
                    status: other.map(Status::name).unwrap_or("an unknown status"),
                    fatal: other != Some(Status::Error),
                    messages,
                })
            }
        }
    }

    fn lengths(call: &'static str, a: usize, b: usize) -> Result<(), CallError> {
        if a == b {
            Ok(())
        } else {
            Err(CallError {
                call,
                status: "not called",
                fatal: false,
                messages: vec![format!("{a} value references but {b} values")],
            })
        }
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Status, CallError> {
        // SAFETY: live component; plain values.
        let raw = unsafe {
            (self.library.api.setup_experiment)(
                self.component,
                c_int::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", raw)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<Status, CallError> {
        // SAFETY: live component.
        let raw = unsafe { (self.library.api.enter_initialization_mode)(self.component) };
        self.check("fmi2EnterInitializationMode", raw)
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<Status, CallError> {
        // SAFETY: live component.
        let raw = unsafe { (self.library.api.exit_initialization_mode)(self.component) };
        self.check("fmi2ExitInitializationMode", raw)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<Status, CallError> {
        // SAFETY: live component.
        let raw = unsafe { (self.library.api.terminate)(self.component) };
        self.check("fmi2Terminate", raw)
    }

    /// `fmi2Reset`.
    pub fn reset(&mut self) -> Result<Status, CallError> {
        // SAFETY: live component.
        let raw = unsafe { (self.library.api.reset)(self.component) };
        self.check("fmi2Reset", raw)
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<Status, CallError> {
        Self::lengths("fmi2GetReal", vrs.len(), values.len())?;
        // SAFETY: both arrays hold vrs.len() elements.
        let raw = unsafe {
            (self.library.api.get_real)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
            )
        };
        self.check("fmi2GetReal", raw)
    }

    /// `fmi2SetReal`.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Status, CallError> {
        Self::lengths("fmi2SetReal", vrs.len(), values.len())?;
        // SAFETY: both arrays hold vrs.len() elements.
        let raw = unsafe {
            (self.library.api.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.check("fmi2SetReal", raw)
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<Status, CallError> {
        Self::lengths("fmi2GetInteger", vrs.len(), values.len())?;
        // SAFETY: both arrays hold vrs.len() elements.
        let raw = unsafe {
            (self.library.api.get_integer)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
            )
        };
        self.check("fmi2GetInteger", raw)
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, CallError> {
        Self::lengths("fmi2SetInteger", vrs.len(), values.len())?;
        // SAFETY: both arrays hold vrs.len() elements.
        let raw = unsafe {
            (self.library.api.set_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.check("fmi2SetInteger", raw)
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<Status, CallError> {
        Self::lengths("fmi2GetBoolean", vrs.len(), values.len())?;
        let mut raw_values = vec![0; vrs.len()];
        // SAFETY: both arrays hold vrs.len() elements.
        let raw = unsafe {
            (self.library.api.get_boolean)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                raw_values.as_mut_ptr(),
            )
        };
        for (v, r) in values.iter_mut().zip(&raw_values) {
            *v = *r != 0;
        }
        self.check("fmi2GetBoolean", raw)
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<Status, CallError> {
        Self::lengths("fmi2SetBoolean", vrs.len(), values.len())?;
        let raw_values: Vec<c_int> = values.iter().map(|&b| c_int::from(b)).collect();
        // SAFETY: both arrays hold vrs.len() elements.
        let raw = unsafe {
            (self.library.api.set_boolean)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                raw_values.as_ptr(),
            )
        };
        self.check("fmi2SetBoolean", raw)
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<Status, CallError> {
        Self::lengths("fmi2SetString", vrs.len(), values.len())?;
        let owned: Vec<CString> = values.iter().map(|s| c_string(s)).collect();
        let pointers: Vec<*const c_char> = owned.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: both arrays hold vrs.len() elements; the strings outlive the call.
        let raw = unsafe {
            (self.library.api.set_string)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                pointers.as_ptr(),
            )
        };
        self.check("fmi2SetString", raw)
    }

    /// `fmi2DoStep`.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Status, CallError> {
        // SAFETY: live component; plain values.
        let raw = unsafe { (self.library.api.do_step)(self.component, t, h, 1) };
        self.check("fmi2DoStep", raw)
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: whether the FMU asks the master to stop.
    pub fn terminated(&mut self) -> Result<bool, CallError> {
        let mut value: c_int = 0;
        // SAFETY: `value` is a valid out-pointer.
        let raw = unsafe {
            (self.library.api.get_boolean_status)(self.component, TERMINATED, &mut value)
        };
        self.check("fmi2GetBooleanStatus", raw).map(|_| value != 0)
    }

    /// The instance's state as bytes: `fmi2GetFMUstate`, `fmi2SerializedFMUstateSize`,
    /// `fmi2SerializeFMUstate`, then `fmi2FreeFMUstate` (the FMU must declare
    /// `canGetAndSetFMUstate` and `canSerializeFMUstate`).
    pub fn serialize_state(&mut self) -> Result<Vec<u8>, CallError> {
        let mut state: *mut c_void = std::ptr::null_mut();
        // SAFETY: live component; `state` is a valid out-pointer the FMU fills.
        let raw = unsafe { (self.library.api.get_fmu_state)(self.component, &mut state) };
        self.check("fmi2GetFMUstate", raw)?;
        let mut size: usize = 0;
        // SAFETY: `state` came from fmi2GetFMUstate of this component; `size` is valid.
        let raw = unsafe {
            (self.library.api.serialized_fmu_state_size)(self.component, state, &mut size)
        };
        let result = self.check("fmi2SerializedFMUstateSize", raw).and_then(|_| {
            let mut bytes = vec![0u8; size];
            // SAFETY: `bytes` holds `size` bytes, the size the FMU asked for.
            let raw = unsafe {
                (self.library.api.serialize_fmu_state)(
                    self.component,
                    state,
                    bytes.as_mut_ptr() as *mut c_char,
                    size,
                )
            };
            self.check("fmi2SerializeFMUstate", raw).map(|_| bytes)
        });
        // SAFETY: `state` came from fmi2GetFMUstate and is freed once.
        let raw = unsafe { (self.library.api.free_fmu_state)(self.component, &mut state) };
        let bytes = result?;
        self.check("fmi2FreeFMUstate", raw)?;
        Ok(bytes)
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&mut self) -> Result<f64, CallError> {
        let mut value = f64::NAN;
        // SAFETY: `value` is a valid out-pointer.
        let raw = unsafe {
            (self.library.api.get_real_status)(self.component, LAST_SUCCESSFUL_TIME, &mut value)
        };
        self.check("fmi2GetRealStatus", raw).map(|_| value)
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: the component came from fmi2Instantiate and is freed exactly once, before
        // the callbacks and environment it refers to.
        unsafe { (self.library.api.free_instance)(self.component) };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn co_simulation_needs_34_functions_with_do_step_and_without_set_time() {
        let names: Vec<&str> = co_simulation_functions().collect();
        assert_eq!(names.len(), 34);
        assert!(names.contains(&"fmi2DoStep") && names.contains(&"fmi2GetBooleanStatus"));
        assert!(!names.contains(&"fmi2SetTime"));
    }
}
