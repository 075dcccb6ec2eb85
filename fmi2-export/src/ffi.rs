//! The C side of the export layer: every `unsafe` of the FMI 2.0 export lives in this module.
//!
//! [`export_fmi2!`](crate::export_fmi2) emits the 44 `fmi2*` symbols of Model Exchange and
//! Co-Simulation; each is one line that calls the generic function of the same name here.
//! These functions turn C pointers into Rust values (null pointers are refused with a logged
//! message, never dereferenced), run the safe [`Instance`] method inside `catch_unwind`
//! (a panic becomes `fmi2Fatal` with its message logged) and write the results back.
//!
//! # Safety
//!
//! The importer must keep the FMI 2.0 pointer contract: an `fmi2Component` comes from this
//! FMU's `fmi2Instantiate` and is not used after `fmi2FreeInstance`; every array holds the
//! number of elements its length argument says; strings are NUL-terminated. Within that
//! contract nothing here is undefined behaviour; outside it, null pointers, foreign instance
//! pointers (checked by a cookie) and unknown FMU state handles are detected and refused.

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::instance::{Instance, SavedState};
use crate::logger::{LogSink, Logger};
use crate::machine::Call;
use crate::model::{Fmi2Model, InstanceInfo};
use crate::status::{FmuKind, Status, StatusKind};
use crate::uri::resource_dir_from_uri;

pub use fmi2_abi::types::{
    CallbackFunctions, Component, EventInfoC, FmuState, LoggerCallback, RawBoolean, RawEnum,
    ValueReference,
};

const COOKIE: u64 = 0x584d_4649_3252_5331; // "XMFI2RS1"
const FREED: u64 = 0xdead_dead_dead_dead;

/// What an `fmi2Component` points to: a cookie to detect foreign pointers, then the instance.
/// `repr(C)` keeps the cookie at offset 0, so checking a foreign pointer reads only its first
/// 8 bytes (Rust's own layout may put the cookie after the instance, kilobytes further on).
#[repr(C)]
struct Handle<M: Fmi2Model> {
    cookie: u64,
    instance: Instance<M>,
}

/// The importer's logger callback as a [`LogSink`].
struct CLogSink {
    callback: LoggerCallback,
    environment: *mut c_void,
}

fn c_text(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

impl LogSink for CLogSink {
    fn deliver(&mut self, instance_name: &str, status: Status, category: &str, message: &str) {
        let name = c_text(instance_name);
        let category = c_text(category);
        let message = c_text(message);
        // SAFETY: the callback is the importer's fmi2CallbackLogger; all strings are valid,
        // NUL-terminated and outlive the call; "%s" consumes exactly one string argument.
        unsafe {
            (self.callback)(
                self.environment,
                name.as_ptr(),
                status.raw(),
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_owned()
    }
}

/// Resolves `c` to its instance, or `None` for NULL or a pointer this FMU did not create.
///
/// # Safety
/// `c` is NULL or a pointer returned by `fmi2Instantiate` of this FMU and not yet freed.
unsafe fn handle<'a, M: Fmi2Model>(c: Component) -> Option<&'a mut Handle<M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: a live Handle<M> by the contract above, or (the misuse the cookie catches) some
    // other pointer to at least 8 readable bytes: only the cookie at offset 0 is read, unaligned,
    // before the handle is known to be ours.
    let cookie = unsafe { std::ptr::read_unaligned(c as *const u64) };
    if cookie != COOKIE {
        return None;
    }
    // SAFETY: the cookie says `c` is a Handle<M> this FMU created and has not freed.
    Some(unsafe { &mut *(c as *mut Handle<M>) })
}

/// Runs `f` on the instance behind `c`, turning a panic into `fmi2Fatal`.
///
/// # Safety
/// As for [`handle`].
unsafe fn with_instance<M: Fmi2Model>(
    c: Component,
    call: Call,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> RawEnum {
    // SAFETY: forwarded contract.
    let Some(h) = (unsafe { handle::<M>(c) }) else {
        return Status::Error.raw();
    };
    match catch_unwind(AssertUnwindSafe(|| f(&mut h.instance))) {
        Ok(status) => status.raw(),
        Err(payload) => {
            let text = panic_text(payload.as_ref());
            let _ = catch_unwind(AssertUnwindSafe(|| {
                h.instance.mark_fatal(call.name(), &text)
            }));
            Status::Fatal.raw()
        }
    }
}

/// A slice from a C array, or `Err` naming the argument if it is NULL with `n > 0`.
///
/// # Safety
/// `ptr` is NULL or points to at least `n` valid elements.
unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(format!("{what} is NULL but its length is {n}"));
    }
    // SAFETY: non-null and, by contract, `n` elements long.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// A mutable slice from a C array, or `Err` naming the argument if it is NULL with `n > 0`.
///
/// # Safety
/// `ptr` is NULL or points to at least `n` writable elements.
unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(format!("{what} is NULL but its length is {n}"));
    }
    // SAFETY: non-null and, by contract, `n` writable elements long.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// A Rust string from a C string (`None` for NULL; invalid UTF-8 is replaced).
///
/// # Safety
/// `p` is NULL or a NUL-terminated string.
unsafe fn text(p: *const c_char) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null and NUL-terminated by contract.
    Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// Writes `value` through `out` if it is not NULL; `false` if it is.
///
/// # Safety
/// `out` is NULL or valid for writes.
unsafe fn put<T>(out: *mut T, value: T) -> bool {
    if out.is_null() {
        return false;
    }
    // SAFETY: non-null and writable by contract.
    unsafe { out.write(value) };
    true
}

fn boolean(b: bool) -> RawBoolean {
    RawBoolean::from(b)
}

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform<M: Fmi2Model>() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version<M: Fmi2Model>() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn instantiate<M: Fmi2Model>(
    instance_name: *const c_char,
    fmu_type: RawEnum,
    guid: *const c_char,
    resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: RawBoolean,
    logging_on: RawBoolean,
) -> Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `functions` is NULL or a valid fmi2CallbackFunctions by contract.
        let callbacks = unsafe { functions.as_ref() };
        // SAFETY: NUL-terminated or NULL by contract.
        let name = unsafe { text(instance_name) };
        let sink: Option<Box<dyn LogSink>> = callbacks.and_then(|cb| {
            cb.logger.map(|callback| {
                Box::new(CLogSink {
                    callback,
                    environment: cb.component_environment,
                }) as Box<dyn LogSink>
            })
        });
        let mut log = Logger::new(
            name.as_deref().unwrap_or("?"),
            sink,
            logging_on != 0,
            M::LOG_CATEGORIES,
        );
        let Some(name) = name else {
            log.error("fmi2Instantiate: instanceName is NULL");
            return std::ptr::null_mut();
        };
        // SAFETY: as above.
        let Some(guid) = (unsafe { text(guid) }) else {
            log.error("fmi2Instantiate: fmuGUID is NULL");
            return std::ptr::null_mut();
        };
        let Some(kind) = FmuKind::from_raw(fmu_type) else {
            log.error(&format!("fmi2Instantiate: fmuType {fmu_type} is neither fmi2ModelExchange nor fmi2CoSimulation"));
            return std::ptr::null_mut();
        };
        // SAFETY: as above.
        let resource_dir = match unsafe { text(resource_location) } {
            None => None,
            Some(uri) => match resource_dir_from_uri(&uri) {
                Ok(dir) => Some(dir),
                Err(why) => {
                    log.log(
                        Status::Warning,
                        "logStatusWarning",
                        &format!("fmi2Instantiate: resource location ignored: {why}"),
                    );
                    None
                }
            },
        };
        let info = InstanceInfo {
            instance_name: name,
            kind,
            resource_dir,
        };
        match Instance::<M>::instantiate(info, &guid, log) {
            Ok(instance) => Box::into_raw(Box::new(Handle {
                cookie: COOKIE,
                instance,
            })) as Component,
            Err(_) => std::ptr::null_mut(),
        }
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`: frees the instance and every FMU state it still owns.
///
/// # Safety
/// See the module documentation.
pub unsafe fn free_instance<M: Fmi2Model>(c: Component) {
    // SAFETY: forwarded contract.
    let Some(h) = (unsafe { handle::<M>(c) }) else {
        return;
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        for address in h.instance.take_issued_states() {
            // SAFETY: every registered address came from Box::into_raw of a SavedState<M>
            // and is removed from the registry before it is freed.
            drop(unsafe { Box::from_raw(address as *mut SavedState<M>) });
        }
        h.cookie = FREED;
        // SAFETY: `c` came from Box::into_raw in `instantiate` and is freed exactly once.
        drop(unsafe { Box::from_raw(c as *mut Handle<M>) });
    }));
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_debug_logging<M: Fmi2Model>(
    c: Component,
    logging_on: RawBoolean,
    n_categories: usize,
    categories: *const *const c_char,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::SetDebugLogging, |inst| {
            let list = match slice(categories, n_categories, "categories[]") {
                Ok(l) => l,
                Err(why) => return inst.refuse_call(Call::SetDebugLogging, &why),
            };
            let mut names = Vec::with_capacity(list.len());
            for &p in list {
                match text(p) {
                    Some(s) => names.push(s),
                    None => return inst.refuse_call(Call::SetDebugLogging, "a category is NULL"),
                }
            }
            inst.set_debug_logging(logging_on != 0, &names)
        })
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn setup_experiment<M: Fmi2Model>(
    c: Component,
    tolerance_defined: RawBoolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: RawBoolean,
    stop_time: f64,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::SetupExperiment, |inst| {
            inst.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start_time,
                (stop_time_defined != 0).then_some(stop_time),
            )
        })
    }
}

macro_rules! simple_call {
    ($(#[$doc:meta])* $fn_name:ident, $call:ident, $method:ident) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// See the module documentation.
        pub unsafe fn $fn_name<M: Fmi2Model>(c: Component) -> RawEnum {
            // SAFETY: forwarded contract.
            unsafe { with_instance::<M>(c, Call::$call, |inst| inst.$method()) }
        }
    };
}

simple_call!(
    /// `fmi2EnterInitializationMode`.
    enter_initialization_mode, EnterInitializationMode, enter_initialization_mode
);
simple_call!(
    /// `fmi2ExitInitializationMode`.
    exit_initialization_mode, ExitInitializationMode, exit_initialization_mode
);
simple_call!(
    /// `fmi2Terminate`.
    terminate, Terminate, terminate
);
simple_call!(
    /// `fmi2Reset`.
    reset, Reset, reset
);
simple_call!(
    /// `fmi2EnterEventMode`.
    enter_event_mode, EnterEventMode, enter_event_mode
);
simple_call!(
    /// `fmi2EnterContinuousTimeMode`.
    enter_continuous_time_mode, EnterContinuousTimeMode, enter_continuous_time_mode
);
simple_call!(
    /// `fmi2CancelStep` (never allowed: no step is ever pending).
    cancel_step, CancelStep, cancel_step
);

/// `fmi2GetReal`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_real<M: Fmi2Model>(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    value: *mut f64,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::GetReal, |inst| {
            match (slice(vr, nvr, "vr[]"), slice_mut(value, nvr, "value[]")) {
                (Ok(vr), Ok(value)) => inst.get_real(vr, value),
                (Err(why), _) | (_, Err(why)) => inst.refuse_call(Call::GetReal, &why),
            }
        })
    }
}

/// `fmi2GetInteger`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_integer<M: Fmi2Model>(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    value: *mut c_int,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::GetInteger, |inst| {
            match (slice(vr, nvr, "vr[]"), slice_mut(value, nvr, "value[]")) {
                (Ok(vr), Ok(value)) => inst.get_integer(vr, value),
                (Err(why), _) | (_, Err(why)) => inst.refuse_call(Call::GetInteger, &why),
            }
        })
    }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_boolean<M: Fmi2Model>(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    value: *mut RawBoolean,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::GetBoolean, |inst| {
            match (slice(vr, nvr, "vr[]"), slice_mut(value, nvr, "value[]")) {
                (Ok(vr), Ok(out)) => {
                    let mut values = vec![false; vr.len()];
                    let status = inst.get_boolean(vr, &mut values);
                    for (o, v) in out.iter_mut().zip(values) {
                        *o = boolean(v);
                    }
                    status
                }
                (Err(why), _) | (_, Err(why)) => inst.refuse_call(Call::GetBoolean, &why),
            }
        })
    }
}

/// `fmi2GetString`: the strings stay valid until the next call on the instance.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_string<M: Fmi2Model>(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    value: *mut *const c_char,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::GetString, |inst| {
            match (slice(vr, nvr, "vr[]"), slice_mut(value, nvr, "value[]")) {
                (Ok(vr), Ok(out)) => match inst.get_string(vr) {
                    Ok(strings) => {
                        for (o, s) in out.iter_mut().zip(strings) {
                            *o = s.as_ptr();
                        }
                        Status::Ok
                    }
                    Err(status) => status,
                },
                (Err(why), _) | (_, Err(why)) => inst.refuse_call(Call::GetString, &why),
            }
        })
    }
}

/// `fmi2SetReal`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_real<M: Fmi2Model>(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    value: *const f64,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::SetReal, |inst| {
            match (slice(vr, nvr, "vr[]"), slice(value, nvr, "value[]")) {
                (Ok(vr), Ok(value)) => inst.set_real(vr, value),
                (Err(why), _) | (_, Err(why)) => inst.refuse_call(Call::SetReal, &why),
            }
        })
    }
}

/// `fmi2SetInteger`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_integer<M: Fmi2Model>(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    value: *const c_int,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::SetInteger, |inst| {
            match (slice(vr, nvr, "vr[]"), slice(value, nvr, "value[]")) {
                (Ok(vr), Ok(value)) => inst.set_integer(vr, value),
                (Err(why), _) | (_, Err(why)) => inst.refuse_call(Call::SetInteger, &why),
            }
        })
    }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_boolean<M: Fmi2Model>(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    value: *const RawBoolean,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::SetBoolean, |inst| {
            match (slice(vr, nvr, "vr[]"), slice(value, nvr, "value[]")) {
                (Ok(vr), Ok(value)) => {
                    let values: Vec<bool> = value.iter().map(|&b| b != 0).collect();
                    inst.set_boolean(vr, &values)
                }
                (Err(why), _) | (_, Err(why)) => inst.refuse_call(Call::SetBoolean, &why),
            }
        })
    }
}

/// `fmi2SetString`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_string<M: Fmi2Model>(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    value: *const *const c_char,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::SetString, |inst| {
            match (slice(vr, nvr, "vr[]"), slice(value, nvr, "value[]")) {
                (Ok(vr), Ok(value)) => {
                    let mut values = Vec::with_capacity(value.len());
                    for &p in value {
                        match text(p) {
                            Some(s) => values.push(s),
                            None => {
                                return inst.refuse_call(
                                    Call::SetString,
                                    "a value is NULL; nothing was set",
                                );
                            }
                        }
                    }
                    inst.set_string(vr, &values)
                }
                (Err(why), _) | (_, Err(why)) => inst.refuse_call(Call::SetString, &why),
            }
        })
    }
}

/// The saved state behind a handle this instance issued, or `None`.
///
/// # Safety
/// Sound for any `state`: only addresses registered by this instance are dereferenced.
unsafe fn owned_state<'a, M: Fmi2Model>(
    inst: &Instance<M>,
    state: FmuState,
) -> Option<&'a mut SavedState<M>> {
    if state.is_null() || !inst.owns_state(state as usize) {
        return None;
    }
    // SAFETY: registered addresses are live Box<SavedState<M>> allocations of this instance.
    Some(unsafe { &mut *(state as *mut SavedState<M>) })
}

/// Hands a new saved state to the importer and registers its handle.
fn issue_state<M: Fmi2Model>(inst: &mut Instance<M>, saved: Box<SavedState<M>>) -> FmuState {
    let ptr = Box::into_raw(saved) as FmuState;
    inst.register_state(ptr as usize);
    ptr
}

/// `fmi2GetFMUstate`: a new state, or the importer's existing one overwritten.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_fmu_state<M: Fmi2Model>(c: Component, state: *mut FmuState) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::GetFMUstate, |inst| {
            if state.is_null() {
                return inst.refuse_call(Call::GetFMUstate, "FMUstate is NULL");
            }
            if let Some(existing) = owned_state(inst, *state) {
                return inst.overwrite_fmu_state(existing);
            }
            match inst.get_fmu_state() {
                Ok(saved) => {
                    *state = issue_state(inst, saved);
                    Status::Ok
                }
                Err(status) => status,
            }
        })
    }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_fmu_state<M: Fmi2Model>(c: Component, state: FmuState) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::SetFMUstate, |inst| {
            match owned_state(inst, state) {
                Some(saved) => inst.set_fmu_state(saved),
                None => inst.refuse_call(
                    Call::SetFMUstate,
                    "FMUstate is not a live state of this instance",
                ),
            }
        })
    }
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn free_fmu_state<M: Fmi2Model>(c: Component, state: *mut FmuState) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::FreeFMUstate, |inst| {
            if !inst.admit_state_call(Call::FreeFMUstate) {
                return Status::Error;
            }
            if state.is_null() {
                return inst.refuse_call(Call::FreeFMUstate, "FMUstate is NULL");
            }
            if (*state).is_null() {
                return Status::Ok;
            }
            if !inst.unregister_state(*state as usize) {
                return inst.refuse_call(
                    Call::FreeFMUstate,
                    "FMUstate is not a live state of this instance",
                );
            }
            drop(Box::from_raw(*state as *mut SavedState<M>));
            *state = std::ptr::null_mut();
            Status::Ok
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn serialized_fmu_state_size<M: Fmi2Model>(
    c: Component,
    state: FmuState,
    size: *mut usize,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::SerializedFMUstateSize, |inst| {
            if !inst.admit_state_call(Call::SerializedFMUstateSize) {
                return Status::Error;
            }
            let Some(saved) = owned_state(inst, state) else {
                return inst.refuse_call(
                    Call::SerializedFMUstateSize,
                    "FMUstate is not a live state of this instance",
                );
            };
            match inst.serialize_state(saved) {
                Ok(bytes) if put(size, bytes.len()) => Status::Ok,
                Ok(_) => inst.refuse_call(Call::SerializedFMUstateSize, "size is NULL"),
                Err(status) => status,
            }
        })
    }
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn serialize_fmu_state<M: Fmi2Model>(
    c: Component,
    state: FmuState,
    bytes: *mut c_char,
    size: usize,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::SerializeFMUstate, |inst| {
            if !inst.admit_state_call(Call::SerializeFMUstate) {
                return Status::Error;
            }
            let Some(saved) = owned_state(inst, state) else {
                return inst.refuse_call(
                    Call::SerializeFMUstate,
                    "FMUstate is not a live state of this instance",
                );
            };
            let data = match inst.serialize_state(saved) {
                Ok(d) => d,
                Err(status) => return status,
            };
            if size < data.len() {
                return inst.refuse_call(
                    Call::SerializeFMUstate,
                    &format!(
                        "buffer of {size} bytes is smaller than the state ({} bytes)",
                        data.len()
                    ),
                );
            }
            match slice_mut(bytes as *mut u8, data.len(), "serializedState[]") {
                Ok(out) => {
                    out.copy_from_slice(&data);
                    Status::Ok
                }
                Err(why) => inst.refuse_call(Call::SerializeFMUstate, &why),
            }
        })
    }
}

/// `fmi2DeSerializeFMUstate`: into the importer's existing state if it gives one.
///
/// # Safety
/// See the module documentation.
pub unsafe fn deserialize_fmu_state<M: Fmi2Model>(
    c: Component,
    bytes: *const c_char,
    size: usize,
    state: *mut FmuState,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::DeSerializeFMUstate, |inst| {
            if !inst.admit_state_call(Call::DeSerializeFMUstate) {
                return Status::Error;
            }
            if state.is_null() {
                return inst.refuse_call(Call::DeSerializeFMUstate, "FMUstate is NULL");
            }
            let data = match slice(bytes as *const u8, size, "serializedState[]") {
                Ok(d) => d,
                Err(why) => return inst.refuse_call(Call::DeSerializeFMUstate, &why),
            };
            let saved = match inst.deserialize_state(data) {
                Ok(s) => s,
                Err(status) => return status,
            };
            match owned_state(inst, *state) {
                Some(existing) => *existing = saved,
                None => *state = issue_state(inst, Box::new(saved)),
            }
            Status::Ok
        })
    }
}

/// `fmi2GetDirectionalDerivative`.
///
/// # Safety
/// See the module documentation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_directional_derivative<M: Fmi2Model>(
    c: Component,
    unknown: *const ValueReference,
    n_unknown: usize,
    known: *const ValueReference,
    n_known: usize,
    dv_known: *const f64,
    dv_unknown: *mut f64,
) -> RawEnum {
    let call = Call::GetDirectionalDerivative;
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, call, |inst| {
            let args = (
                slice(unknown, n_unknown, "vUnknown_ref[]"),
                slice(known, n_known, "vKnown_ref[]"),
                slice(dv_known, n_known, "dvKnown[]"),
                slice_mut(dv_unknown, n_unknown, "dvUnknown[]"),
            );
            match args {
                (Ok(u), Ok(k), Ok(dk), Ok(du)) => inst.get_directional_derivative(u, k, dk, du),
                (Err(why), ..) | (_, Err(why), ..) | (_, _, Err(why), _) | (.., Err(why)) => {
                    inst.refuse_call(call, &why)
                }
            }
        })
    }
}

/// `fmi2NewDiscreteStates`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn new_discrete_states<M: Fmi2Model>(c: Component, info: *mut EventInfoC) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::NewDiscreteStates, |inst| {
            match inst.new_discrete_states() {
                Ok(ev) => {
                    let written = put(
                        info,
                        EventInfoC {
                            new_discrete_states_needed: boolean(ev.new_discrete_states_needed),
                            terminate_simulation: boolean(ev.terminate_simulation),
                            nominals_of_continuous_states_changed: boolean(ev.nominals_changed),
                            values_of_continuous_states_changed: boolean(ev.values_changed),
                            next_event_time_defined: boolean(ev.next_event_time.is_some()),
                            next_event_time: ev.next_event_time.unwrap_or(0.0),
                        },
                    );
                    if written {
                        Status::Ok
                    } else {
                        inst.refuse_call(Call::NewDiscreteStates, "fmi2eventInfo is NULL")
                    }
                }
                Err(status) => status,
            }
        })
    }
}

/// `fmi2CompletedIntegratorStep`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn completed_integrator_step<M: Fmi2Model>(
    c: Component,
    _no_set_prior: RawBoolean,
    enter_event_mode: *mut RawBoolean,
    terminate_simulation: *mut RawBoolean,
) -> RawEnum {
    let call = Call::CompletedIntegratorStep;
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, call, |inst| {
            if enter_event_mode.is_null() || terminate_simulation.is_null() {
                return inst.refuse_call(call, "enterEventMode or terminateSimulation is NULL");
            }
            match inst.completed_integrator_step() {
                Ok((event, stop)) => {
                    put(enter_event_mode, boolean(event));
                    put(terminate_simulation, boolean(stop));
                    Status::Ok
                }
                Err(status) => status,
            }
        })
    }
}

/// `fmi2SetTime`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_time<M: Fmi2Model>(c: Component, time: f64) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe { with_instance::<M>(c, Call::SetTime, |inst| inst.set_time(time)) }
}

/// `fmi2SetContinuousStates`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_continuous_states<M: Fmi2Model>(
    c: Component,
    x: *const f64,
    nx: usize,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::SetContinuousStates, |inst| {
            match slice(x, nx, "x[]") {
                Ok(x) => inst.set_continuous_states(x),
                Err(why) => inst.refuse_call(Call::SetContinuousStates, &why),
            }
        })
    }
}

macro_rules! state_vector_call {
    ($(#[$doc:meta])* $fn_name:ident, $call:ident, $method:ident, $what:literal) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// See the module documentation.
        pub unsafe fn $fn_name<M: Fmi2Model>(c: Component, x: *mut f64, n: usize) -> RawEnum {
            // SAFETY: forwarded contract.
            unsafe {
                with_instance::<M>(c, Call::$call, |inst| match slice_mut(x, n, $what) {
                    Ok(x) => inst.$method(x),
                    Err(why) => inst.refuse_call(Call::$call, &why),
                })
            }
        }
    };
}

state_vector_call!(
    /// `fmi2GetDerivatives`.
    get_derivatives, GetDerivatives, get_derivatives, "derivatives[]"
);
state_vector_call!(
    /// `fmi2GetEventIndicators`.
    get_event_indicators, GetEventIndicators, get_event_indicators, "eventIndicators[]"
);
state_vector_call!(
    /// `fmi2GetContinuousStates`.
    get_continuous_states, GetContinuousStates, get_continuous_states, "x[]"
);
state_vector_call!(
    /// `fmi2GetNominalsOfContinuousStates`.
    get_nominals_of_continuous_states, GetNominalsOfContinuousStates, get_nominals, "x_nominal[]"
);

/// `fmi2SetRealInputDerivatives` (refused: inputs are not interpolated).
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_real_input_derivatives<M: Fmi2Model>(
    c: Component,
    _vr: *const ValueReference,
    _nvr: usize,
    _order: *const c_int,
    _value: *const f64,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::SetRealInputDerivatives, |inst| {
            inst.set_real_input_derivatives()
        })
    }
}

/// `fmi2GetRealOutputDerivatives` (refused: no output derivatives).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_real_output_derivatives<M: Fmi2Model>(
    c: Component,
    _vr: *const ValueReference,
    _nvr: usize,
    _order: *const c_int,
    _value: *mut f64,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Call::GetRealOutputDerivatives, |inst| {
            inst.get_real_output_derivatives()
        })
    }
}

/// `fmi2DoStep`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn do_step<M: Fmi2Model>(
    c: Component,
    t: f64,
    h: f64,
    _no_set_prior: RawBoolean,
) -> RawEnum {
    // SAFETY: forwarded contract.
    unsafe { with_instance::<M>(c, Call::DoStep, |inst| inst.do_step(t, h)) }
}

macro_rules! status_call {
    ($(#[$doc:meta])* $fn_name:ident, $call:ident, $method:ident, $out:ty, $convert:expr) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// See the module documentation.
        pub unsafe fn $fn_name<M: Fmi2Model>(c: Component, kind: RawEnum, value: *mut $out) -> RawEnum {
            // SAFETY: forwarded contract.
            unsafe {
                with_instance::<M>(c, Call::$call, |inst| {
                    let Some(kind) = StatusKind::from_raw(kind) else {
                        return inst.refuse_call(Call::$call, &format!("{kind} is not an fmi2StatusKind"));
                    };
                    if value.is_null() {
                        return inst.refuse_call(Call::$call, "value is NULL");
                    }
                    match inst.$method(kind) {
                        Ok(v) => {
                            put(value, $convert(v));
                            Status::Ok
                        }
                        Err(status) => status,
                    }
                })
            }
        }
    };
}

status_call!(
    /// `fmi2GetStatus`.
    get_status, GetStatus, get_status, RawEnum, |s: Status| s.raw()
);
status_call!(
    /// `fmi2GetRealStatus`.
    get_real_status, GetRealStatus, get_real_status, f64, |v: f64| v
);
status_call!(
    /// `fmi2GetIntegerStatus`.
    get_integer_status, GetIntegerStatus, get_integer_status, c_int, |v: i32| v
);
status_call!(
    /// `fmi2GetBooleanStatus`.
    get_boolean_status, GetBooleanStatus, get_boolean_status, RawBoolean, boolean
);
status_call!(
    /// `fmi2GetStringStatus`.
    get_string_status, GetStringStatus, get_string_status, *const c_char, |_: &str| std::ptr::null()
);

/// Emits the 44 FMI 2.0 symbols of Model Exchange and Co-Simulation for a model type.
///
/// Invoke it once, in the cdylib crate of an FMU, behind the feature that builds the FMU
/// (two FMUs linked into one binary would otherwise share `fmi2DoStep`). The symbols are made
/// from [`fmi2_function_table!`](fmi2_abi::fmi2_function_table), the one place their
/// signatures are written: each is an `unsafe extern "C"` function of the standard's
/// signature that forwards to the generic function of this module of the same name.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        const _: () = {
            use $crate::abi::*;
            use $crate::ffi as f;
            type Fmu = $model;
            $crate::abi_table!($crate::export_fmi2_symbols);
        };
    };
}

/// From the table: one `#[no_mangle]` symbol per row, forwarding to `ffi::<rust name>`.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi2_symbols {
    ($($name:ident $rust:ident ($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty;)*) => {
        $(
            #[doc = concat!("`", stringify!($name), "`: see the FMI 2.0 standard.")]
            ///
            /// # Safety
            /// The importer keeps the standard's pointer contract (`fmi2_export::ffi`).
            #[unsafe(no_mangle)]
            #[allow(unused_unsafe)]
            pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
                // SAFETY: the caller's contract, forwarded.
                unsafe { f::$rust::<Fmu>($($arg),*) }
            }
        )*
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::{DefaultExperiment, ModelInfo};
    use crate::logger::Logger;
    use crate::model::ModelError;
    use crate::variables::{Causality, Start, VarType, Variability, VariableSpec, VariableTable};
    use std::ptr::{null, null_mut};
    use std::sync::LazyLock;

    const GUID: &std::ffi::CStr = c"{panic-model-0001}";
    const CO_SIMULATION: RawEnum = 1;
    const MODEL_EXCHANGE: RawEnum = 0;
    const OK: RawEnum = 0;
    const ERROR: RawEnum = 3;
    const FATAL: RawEnum = 4;
    const VR_Y: ValueReference = 0;
    const VR_P: ValueReference = 1;
    const VR_FLAG: ValueReference = 0;
    const VR_LABEL: ValueReference = 0;

    static VARIABLES: LazyLock<VariableTable> = LazyLock::new(|| {
        VariableTable::new(vec![
            VariableSpec::real("y", VR_Y, Causality::Output, Variability::Continuous),
            VariableSpec::real("p", VR_P, Causality::Parameter, Variability::Tunable)
                .start(Start::Real(1.0)),
            VariableSpec::real("flag", VR_FLAG, Causality::Output, Variability::Discrete)
                .of_type(VarType::Boolean),
            VariableSpec::real("label", VR_LABEL, Causality::Parameter, Variability::Fixed)
                .of_type(VarType::String)
                .start(Start::String("panicky")),
        ])
    });

    /// A Co-Simulation model whose `do_step` panics.
    #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
    struct PanicModel {
        y: f64,
        p: f64,
        label: String,
    }

    impl Fmi2Model for PanicModel {
        const MODEL_IDENTIFIER: &'static str = "PanicModel";
        const GUID: &'static str = "{panic-model-0001}";
        const SUPPORTS_MODEL_EXCHANGE: bool = false;
        const SUPPORTS_CO_SIMULATION: bool = true;

        fn variables() -> &'static VariableTable {
            &VARIABLES
        }

        fn model_info() -> ModelInfo {
            ModelInfo {
                description: "a test model",

                version: "0",

                default_experiment: DefaultExperiment {
                    start: 0.0,

                    stop: 1.0,

                    step: 0.1,
                },

                provides_directional_derivative: false,
            }
        }

        fn instantiate(_info: &InstanceInfo) -> Result<Self, ModelError> {
            Ok(Self {
                y: 0.5,
                p: 1.0,
                label: "panicky".into(),
            })
        }

        fn exit_initialization_mode(&mut self, _log: &mut Logger) -> Result<(), ModelError> {
            Ok(())
        }

        fn get_real(
            &mut self,
            vrs: &[u32],
            values: &mut [f64],
            _log: &mut Logger,
        ) -> Result<(), ModelError> {
            for (vr, v) in vrs.iter().zip(values.iter_mut()) {
                *v = if *vr == VR_P { self.p } else { self.y };
            }
            Ok(())
        }

        fn set_real(&mut self, vrs: &[u32], values: &[f64]) {
            for (vr, v) in vrs.iter().zip(values) {
                if *vr == VR_P {
                    self.p = *v;
                }
            }
        }

        fn get_boolean(&mut self, _vrs: &[u32], values: &mut [bool]) -> Result<(), ModelError> {
            values.fill(true);
            Ok(())
        }

        fn get_string(&mut self, vrs: &[u32], values: &mut Vec<String>) -> Result<(), ModelError> {
            values.extend(vrs.iter().map(|_| self.label.clone()));
            Ok(())
        }

        fn set_string(&mut self, _vrs: &[u32], values: &[String]) {
            if let Some(v) = values.first() {
                self.label = v.clone();
            }
        }

        fn do_step(&mut self, _t: f64, _h: f64, _log: &mut Logger) -> Result<(), ModelError> {
            panic!("deliberate panic in do_step");
        }
    }

    type M = PanicModel;

    fn new_instance(name: &std::ffi::CStr) -> Component {
        // SAFETY: valid C strings; NULL resource location and callbacks are allowed.
        let c = unsafe {
            instantiate::<M>(
                name.as_ptr(),
                CO_SIMULATION,
                GUID.as_ptr(),
                null(),
                null(),
                0,
                0,
            )
        };
        assert!(!c.is_null(), "instantiate");
        c
    }

    /// An instance in stepComplete.
    fn initialized(name: &std::ffi::CStr) -> Component {
        let c = new_instance(name);
        // SAFETY: `c` is a live instance of M.
        unsafe {
            assert_eq!(setup_experiment::<M>(c, 0, 0.0, 0.0, 1, 10.0), OK);
            assert_eq!(enter_initialization_mode::<M>(c), OK);
            assert_eq!(exit_initialization_mode::<M>(c), OK);
        }
        c
    }

    type Captured = std::sync::Arc<std::sync::Mutex<Vec<(Status, String)>>>;

    /// Replaces the instance's logger by one that captures every message (a C logger callback
    /// is variadic and cannot be defined in stable Rust).
    fn capture(c: Component) -> Captured {
        let seen = Captured::default();
        let store = seen.clone();
        let sink = move |_: &str, status: Status, _: &str, text: &str| {
            store.lock().expect("lock").push((status, text.to_owned()));
        };
        // SAFETY: `c` is a live instance of M.
        let h = unsafe { handle::<M>(c) }.expect("a live instance");
        let name = h.instance.logger().instance_name().to_owned();
        *h.instance.logger() = Logger::new(&name, Some(Box::new(sink)), false, M::LOG_CATEGORIES);
        seen
    }

    fn wants(c: Component, category: &str) -> bool {
        // SAFETY: `c` is a live instance of M.
        let h = unsafe { handle::<M>(c) }.expect("a live instance");
        h.instance.logger().wants(category)
    }

    fn get_p(c: Component) -> (RawEnum, f64) {
        let mut value = f64::NAN;
        // SAFETY: one value reference, one value.
        let status = unsafe { get_real::<M>(c, &VR_P, 1, &mut value) };
        (status, value)
    }

    fn set_p(c: Component, value: f64) -> RawEnum {
        // SAFETY: one value reference, one value.
        unsafe { set_real::<M>(c, &VR_P, 1, &value) }
    }

    #[test]
    fn a_panic_in_do_step_becomes_fatal_and_the_instance_can_only_be_freed() {
        let c = initialized(c"panicky");
        let seen = capture(c);
        assert_eq!(get_p(c), (OK, 1.0));
        // SAFETY: `c` is live until free_instance at the end.
        unsafe {
            assert_eq!(do_step::<M>(c, 0.0, 0.1, 1), Status::Fatal.raw());
            {
                let log = seen.lock().expect("lock");
                assert_eq!(log.len(), 1, "{log:?}");
                assert_eq!(log[0].0, Status::Fatal);
                assert!(log[0].1.contains("fmi2DoStep"), "{log:?}");
                assert!(log[0].1.contains("deliberate panic in do_step"), "{log:?}");
            }
            assert_eq!(do_step::<M>(c, 0.0, 0.1, 1), ERROR, "fatal: nothing more");
            let log = seen.lock().expect("lock");
            assert!(log[1].1.contains("illegal call sequence"), "{log:?}");
            assert!(log[1].1.contains("fatal"), "{log:?}");
        }
        let (status, value) = get_p(c);
        assert_eq!(status, ERROR);
        assert!(value.is_nan(), "nothing written in the fatal state");
        // SAFETY: as above.
        unsafe {
            assert_eq!(reset::<M>(c), ERROR);
            assert_eq!(terminate::<M>(c), ERROR);
            let mut s: FmuState = null_mut();
            assert_eq!(get_fmu_state::<M>(c, &mut s), ERROR);
            assert!(s.is_null());
            let mut status = 99;
            assert_eq!(get_status::<M>(c, 0, &mut status), ERROR);
            assert_eq!(status, 99);
            free_instance::<M>(c);
        }
    }

    #[test]
    fn a_panic_in_one_instance_leaves_the_others_alone() {
        let a = initialized(c"a");
        let b = initialized(c"b");
        // SAFETY: both live until freed below.
        unsafe {
            assert_eq!(do_step::<M>(a, 0.0, 0.1, 1), FATAL);
            assert_eq!(set_p(b, 3.0), OK);
            assert_eq!(get_p(b), (OK, 3.0));
            let mut status = 99;
            assert_eq!(get_status::<M>(b, 0, &mut status), OK);
            assert_eq!(status, OK);
            free_instance::<M>(a);
            free_instance::<M>(b);
        }
    }

    #[test]
    fn null_components_are_refused_and_freeing_null_is_harmless() {
        let c: Component = null_mut();
        let mut value = 0.0;
        let mut s: FmuState = null_mut();
        // SAFETY: NULL components are part of the checked contract.
        unsafe {
            assert_eq!(get_real::<M>(c, &VR_P, 1, &mut value), ERROR);
            assert_eq!(set_real::<M>(c, &VR_P, 1, &value), ERROR);
            assert_eq!(setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0), ERROR);
            assert_eq!(enter_initialization_mode::<M>(c), ERROR);
            assert_eq!(do_step::<M>(c, 0.0, 0.1, 1), ERROR);
            assert_eq!(reset::<M>(c), ERROR);
            assert_eq!(get_fmu_state::<M>(c, &mut s), ERROR);
            assert_eq!(free_fmu_state::<M>(c, &mut s), ERROR);
            assert_eq!(set_debug_logging::<M>(c, 1, 0, null()), ERROR);
            free_instance::<M>(c);
        }
        assert!(s.is_null());
    }

    /// A foreign component is refused having read only its first 8 bytes: the cookie sits at
    /// offset 0 of the handle whatever the model's size (heli's handle once had it kilobytes
    /// in, and a small foreign buffer near the end of the stack crashed the importer).
    #[test]
    fn a_foreign_component_is_refused_reading_only_its_first_word() {
        assert_eq!(std::mem::offset_of!(Handle<M>, cookie), 0);
        let mut word = [0u8; 8];
        let c: Component = word.as_mut_ptr().cast();
        let mut value = 0.0;
        // SAFETY: `c` points to 8 readable bytes, all a foreign-pointer check may read.
        unsafe {
            assert_eq!(do_step::<M>(c, 0.0, 0.1, 1), ERROR);
            assert_eq!(get_real::<M>(c, &VR_P, 1, &mut value), ERROR);
            free_instance::<M>(c);
        }
        assert_eq!(
            word, [0u8; 8],
            "nothing was written through the foreign pointer"
        );
    }

    #[test]
    fn instantiate_returns_null_for_bad_arguments() {
        // SAFETY: valid or NULL C strings, NULL callbacks.
        unsafe {
            let bad = |name: *const c_char, kind: RawEnum, guid: *const c_char| {
                instantiate::<M>(name, kind, guid, null(), null(), 0, 0).is_null()
            };
            assert!(bad(null(), CO_SIMULATION, GUID.as_ptr()), "NULL name");
            assert!(
                bad(c"".as_ptr(), CO_SIMULATION, GUID.as_ptr()),
                "empty name"
            );
            assert!(bad(c"x".as_ptr(), CO_SIMULATION, null()), "NULL GUID");
            assert!(
                bad(c"x".as_ptr(), CO_SIMULATION, c"{other}".as_ptr()),
                "GUID"
            );
            assert!(bad(c"x".as_ptr(), 2, GUID.as_ptr()), "fmuType 2");
            assert!(bad(c"x".as_ptr(), MODEL_EXCHANGE, GUID.as_ptr()), "no ME");
            // A resource location that is not a file URI is only a warning.
            let c = instantiate::<M>(
                c"x".as_ptr(),
                CO_SIMULATION,
                GUID.as_ptr(),
                c"http://example.invalid/r".as_ptr(),
                null(),
                0,
                0,
            );
            assert!(!c.is_null());
            free_instance::<M>(c);
        }
    }

    #[test]
    fn null_argument_pointers_are_refused_not_dereferenced() {
        let c = initialized(c"nulls");
        let mut value = 0.0;
        // SAFETY: NULL arrays with a nonzero length are detected; `c` is live.
        unsafe {
            assert_eq!(get_real::<M>(c, null(), 1, &mut value), ERROR);
            assert_eq!(get_real::<M>(c, &VR_P, 1, null_mut()), ERROR);
            assert_eq!(set_real::<M>(c, &VR_P, 1, null()), ERROR);
            // Zero-length arrays may be NULL.
            assert_eq!(get_real::<M>(c, null(), 0, null_mut()), OK);
            assert_eq!(set_real::<M>(c, null(), 0, null()), OK);
            assert_eq!(get_fmu_state::<M>(c, null_mut()), ERROR);
            assert_eq!(free_fmu_state::<M>(c, null_mut()), ERROR);
            assert_eq!(get_status::<M>(c, 0, null_mut()), ERROR);
            assert_eq!(get_status::<M>(c, 17, &mut 0), ERROR, "not a status kind");
            assert_eq!(set_debug_logging::<M>(c, 1, 1, null()), ERROR);
            let categories = [null::<c_char>()];
            assert_eq!(set_debug_logging::<M>(c, 1, 1, categories.as_ptr()), ERROR);
            let seen = capture(c);
            assert!(!wants(c, "logEvents"));
            let categories = [c"logEvents".as_ptr()];
            assert_eq!(set_debug_logging::<M>(c, 1, 1, categories.as_ptr()), OK);
            assert!(wants(c, "logEvents"));
            assert!(!wants(c, "logStatusError"));
            assert_eq!(set_debug_logging::<M>(c, 0, 0, null()), OK);
            assert!(
                !wants(c, "logEvents"),
                "fmi2False switches debug logging off"
            );
            assert_eq!(set_debug_logging::<M>(c, 1, 0, null()), OK);
            assert!(wants(c, "logStatusError"), "no categories: all of them");
            let categories = [c"logBogus".as_ptr()];
            assert_eq!(set_debug_logging::<M>(c, 1, 1, categories.as_ptr()), ERROR);
            assert!(seen.lock().expect("lock")[0].1.contains("logBogus"));
            let mut flag: RawBoolean = 7;
            assert_eq!(get_boolean::<M>(c, &VR_FLAG, 1, &mut flag), OK);
            assert_eq!(flag, 1, "fmi2True is 1");
            free_instance::<M>(c);
        }
    }

    #[test]
    fn fmu_states_round_trip_through_raw_pointers() {
        let c = initialized(c"states");
        // SAFETY: `c` is live until freed; state handles come from `c` or are checked.
        unsafe {
            let mut s: FmuState = null_mut();
            assert_eq!(get_fmu_state::<M>(c, &mut s), OK);
            assert!(!s.is_null());
            assert_eq!(set_p(c, 2.0), OK);
            assert_eq!(set_fmu_state::<M>(c, s), OK);
            assert_eq!(get_p(c), (OK, 1.0), "restored");

            // Getting into an existing handle overwrites it in place.
            assert_eq!(set_p(c, 3.0), OK);
            let first = s;
            assert_eq!(get_fmu_state::<M>(c, &mut s), OK);
            assert_eq!(s, first, "the importer's handle is reused");
            assert_eq!(set_p(c, 4.0), OK);
            assert_eq!(set_fmu_state::<M>(c, s), OK);
            assert_eq!(get_p(c), (OK, 3.0));

            // Serialize and deserialize into a new handle.
            let mut size = 0usize;
            assert_eq!(serialized_fmu_state_size::<M>(c, s, &mut size), OK);
            assert!(size > GUID.to_bytes().len());
            let mut buffer = vec![0 as c_char; size];
            assert_eq!(
                serialize_fmu_state::<M>(c, s, buffer.as_mut_ptr(), size - 1),
                ERROR,
                "buffer too small"
            );
            assert_eq!(
                serialize_fmu_state::<M>(c, s, buffer.as_mut_ptr(), size),
                OK
            );
            let mut s2: FmuState = null_mut();
            assert_eq!(set_p(c, 5.0), OK);
            assert_eq!(
                deserialize_fmu_state::<M>(c, buffer.as_ptr(), size, &mut s2),
                OK
            );
            assert!(!s2.is_null());
            assert_ne!(s2, s);
            assert_eq!(set_fmu_state::<M>(c, s2), OK);
            assert_eq!(get_p(c), (OK, 3.0));
            // Corrupted bytes are refused and leave the handle alone.
            let mut corrupt = buffer.clone();
            corrupt[0] = 0;
            let mut s3: FmuState = null_mut();
            assert_eq!(
                deserialize_fmu_state::<M>(c, corrupt.as_ptr(), size, &mut s3),
                ERROR
            );
            assert!(s3.is_null());
            assert_eq!(deserialize_fmu_state::<M>(c, null(), size, &mut s3), ERROR);

            // A pointer this instance did not issue is refused, not dereferenced.
            let mut local = 0u64;
            let foreign = (&raw mut local).cast::<c_void>();
            assert_eq!(set_fmu_state::<M>(c, foreign), ERROR);
            assert_eq!(set_fmu_state::<M>(c, null_mut()), ERROR);
            let mut size = 0usize;
            assert_eq!(serialized_fmu_state_size::<M>(c, foreign, &mut size), ERROR);
            let mut f = foreign;
            assert_eq!(free_fmu_state::<M>(c, &mut f), ERROR);
            assert_eq!(f, foreign, "left alone");
            assert_eq!(local, 0);

            // A state of another instance is refused too.
            let other = initialized(c"other");
            assert_eq!(set_fmu_state::<M>(other, s), ERROR);
            free_instance::<M>(other);

            // Free one handle; it is then unknown. Freeing a NULL handle is a no-op.
            let freed = s2;
            assert_eq!(free_fmu_state::<M>(c, &mut s2), OK);
            assert!(s2.is_null());
            assert_eq!(free_fmu_state::<M>(c, &mut s2), OK);
            assert_eq!(set_fmu_state::<M>(c, freed), ERROR, "a freed handle");
            // `s` is still outstanding: free_instance frees it with the instance.
            free_instance::<M>(c);
        }
    }

    #[test]
    fn status_queries_go_through_the_c_types() {
        let c = initialized(c"status");
        // SAFETY: `c` is live until freed.
        unsafe {
            let mut status: RawEnum = 99;
            assert_eq!(get_status::<M>(c, 0, &mut status), OK);
            assert_eq!(status, OK);
            let mut t = f64::NAN;
            assert_eq!(get_real_status::<M>(c, 2, &mut t), OK);
            assert_eq!(t, 0.0);
            let mut terminated: RawBoolean = 7;
            assert_eq!(get_boolean_status::<M>(c, 3, &mut terminated), OK);
            assert_eq!(terminated, 0);
            let mut i: c_int = 7;
            assert_eq!(get_integer_status::<M>(c, 0, &mut i), ERROR);
            let mut text: *const c_char = c"sentinel".as_ptr();
            assert_eq!(get_string_status::<M>(c, 1, &mut text), ERROR);
            assert_eq!(cancel_step::<M>(c), ERROR);
            // Model Exchange functions in a Co-Simulation instance.
            assert_eq!(enter_event_mode::<M>(c), ERROR);
            assert_eq!(set_time::<M>(c, 0.0), ERROR);
            free_instance::<M>(c);
        }
    }

    #[test]
    fn strings_cross_the_interface_and_stay_valid_until_the_next_call() {
        let c = new_instance(c"strings");
        // SAFETY: `c` is live until freed; the returned pointers are read before the next call.
        unsafe {
            let values = [c"a\u{e9}b".as_ptr()];
            assert_eq!(set_string::<M>(c, &VR_LABEL, 1, values.as_ptr()), OK);
            let nulls = [null::<c_char>()];
            assert_eq!(set_string::<M>(c, &VR_LABEL, 1, nulls.as_ptr()), ERROR);
            assert_eq!(enter_initialization_mode::<M>(c), OK);
            let mut out = [null::<c_char>(); 2];
            let vrs = [VR_LABEL, VR_LABEL];
            assert_eq!(get_string::<M>(c, vrs.as_ptr(), 2, out.as_mut_ptr()), OK);
            for p in out {
                assert!(!p.is_null());
                assert_eq!(std::ffi::CStr::from_ptr(p).to_str(), Ok("a\u{e9}b"));
            }
            free_instance::<M>(c);
        }
    }

    /// Live `Tracker`s: each `TrackedModel` (in an instance or in a saved state) holds one.
    static LIVE_TRACKERS: std::sync::atomic::AtomicIsize = std::sync::atomic::AtomicIsize::new(0);

    #[derive(Debug, PartialEq, serde::Serialize, serde::Deserialize)]
    #[serde(from = "u8", into = "u8")]
    struct Tracker;

    impl Tracker {
        fn new() -> Self {
            LIVE_TRACKERS.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
            Self
        }
    }
    impl Clone for Tracker {
        fn clone(&self) -> Self {
            Self::new()
        }
    }
    impl Drop for Tracker {
        fn drop(&mut self) {
            LIVE_TRACKERS.fetch_sub(1, std::sync::atomic::Ordering::SeqCst);
        }
    }
    impl From<u8> for Tracker {
        fn from(_: u8) -> Self {
            Self::new()
        }
    }
    impl From<Tracker> for u8 {
        fn from(_: Tracker) -> u8 {
            0
        }
    }

    static TRACKED_VARIABLES: LazyLock<VariableTable> = LazyLock::new(|| {
        VariableTable::new(vec![VariableSpec::real(
            "y",
            0,
            Causality::Output,
            Variability::Continuous,
        )])
    });

    /// A model that counts its live copies, to see that the C layer frees what it allocates.
    #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
    struct TrackedModel {
        tracker: Tracker,
    }

    impl Fmi2Model for TrackedModel {
        const MODEL_IDENTIFIER: &'static str = "TrackedModel";
        const GUID: &'static str = "{tracked-model}";
        const SUPPORTS_MODEL_EXCHANGE: bool = false;
        const SUPPORTS_CO_SIMULATION: bool = true;

        fn variables() -> &'static VariableTable {
            &TRACKED_VARIABLES
        }

        fn model_info() -> ModelInfo {
            ModelInfo {
                description: "a test model",

                version: "0",

                default_experiment: DefaultExperiment {
                    start: 0.0,

                    stop: 1.0,

                    step: 0.1,
                },

                provides_directional_derivative: false,
            }
        }

        fn instantiate(_info: &InstanceInfo) -> Result<Self, ModelError> {
            Ok(Self {
                tracker: Tracker::new(),
            })
        }

        fn exit_initialization_mode(&mut self, _log: &mut Logger) -> Result<(), ModelError> {
            Ok(())
        }

        fn get_real(
            &mut self,
            _vrs: &[u32],
            values: &mut [f64],
            _log: &mut Logger,
        ) -> Result<(), ModelError> {
            values.fill(0.0);
            Ok(())
        }

        fn set_real(&mut self, _vrs: &[u32], _values: &[f64]) {}
    }

    #[test]
    fn free_fmu_state_and_free_instance_release_every_copy() {
        type T = TrackedModel;
        let live = || LIVE_TRACKERS.load(std::sync::atomic::Ordering::SeqCst);
        assert_eq!(live(), 0);
        // SAFETY: valid C strings, NULL callbacks; handles come from this instance.
        unsafe {
            let c = instantiate::<T>(
                c"tracked".as_ptr(),
                CO_SIMULATION,
                c"{tracked-model}".as_ptr(),
                null(),
                null(),
                0,
                0,
            );
            assert!(!c.is_null());
            assert_eq!(live(), 1, "the instance's model");
            let mut states: [FmuState; 3] = [null_mut(); 3];
            for s in &mut states {
                assert_eq!(get_fmu_state::<T>(c, s), OK);
            }
            assert_eq!(live(), 4);
            assert_eq!(
                get_fmu_state::<T>(c, &mut states[0]),
                OK,
                "overwrite in place"
            );
            assert_eq!(live(), 4);
            let mut size = 0;
            assert_eq!(serialized_fmu_state_size::<T>(c, states[0], &mut size), OK);
            let mut bytes = vec![0 as c_char; size];
            assert_eq!(
                serialize_fmu_state::<T>(c, states[0], bytes.as_mut_ptr(), size),
                OK
            );
            assert_eq!(live(), 4, "serializing makes no lasting copy");
            assert_eq!(
                deserialize_fmu_state::<T>(c, bytes.as_ptr(), size, &mut states[1]),
                OK
            );
            assert_eq!(
                live(),
                4,
                "deserializing into an existing handle replaces its copy"
            );
            assert_eq!(free_fmu_state::<T>(c, &mut states[2]), OK);
            assert_eq!(live(), 3);
            assert_eq!(set_fmu_state::<T>(c, states[1]), OK);
            assert_eq!(reset::<T>(c), OK);
            assert_eq!(live(), 3, "set and reset replace the model");
            free_instance::<T>(c);
            assert_eq!(
                live(),
                0,
                "free_instance frees the model and the states left"
            );
        }
    }
}
