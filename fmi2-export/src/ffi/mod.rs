//! The C side of the export layer: every `unsafe` of the FMI 2.0 export lives in this module.
//!
//! [`export_fmi2!`](crate::export_fmi2) emits the 44 `fmi2*` symbols of Model Exchange and
//! Co-Simulation from the function table of `fmi2-abi`; each calls the generic function of
//! the same name here, one submodule per job (life cycle, values, FMU states, Model
//! Exchange, Co-Simulation); this module holds what they share: the instance handle and its
//! cookie, the pointer checks and the panic guard.
//!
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

mod co_simulation;
mod export;
mod lifecycle;
mod model_exchange;
mod state;
mod values;

pub use co_simulation::*;
pub use lifecycle::*;
pub use model_exchange::*;
pub use state::*;
pub use values::*;

#[cfg(test)]
mod tests;
