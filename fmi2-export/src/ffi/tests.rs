//! The C side exercised through raw pointers: panics, foreign and null pointers, states.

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
