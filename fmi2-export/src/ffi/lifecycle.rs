//! Instantiation, logging, experiment set-up and the calls that only move the state machine.

use super::*;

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
