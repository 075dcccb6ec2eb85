//! Getting and setting variables, and directional derivatives.

use super::*;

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
