//! The Model Exchange calls: events, time, continuous states and their derivatives.

use super::*;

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
