//! The Co-Simulation calls: input and output derivatives, the step and the status queries.

use super::*;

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
