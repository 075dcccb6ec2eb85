//! One FMU instance: every FMI 2.0 function as a safe method that enforces the standard.
//!
//! Each method checks the call sequence first, then its arguments against the variable
//! table, and only then calls the model. A refused call logs why and returns `fmi2Error`
//! without touching the model; a model failure moves the instance to the error state.

use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;
use std::ffi::CString;

use crate::logger::{Logger, status_category};
use crate::machine::{Call, MachineState};
use crate::model::{Fmi2Model, InstanceInfo, ModelError};
use crate::state_blob;
use crate::status::{FmuKind, Status, StatusKind};
use crate::variables::VarType;

/// Relative tolerance of the check of `currentCommunicationPoint` against the FMU's time.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// A saved FMU state (`fmi2FMUstate`): the model and the instance's own bookkeeping.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "M: Fmi2Model")]
pub struct SavedState<M: Fmi2Model> {
    model: M,
    machine: MachineState,
    time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    terminate_requested: bool,
    last_step_status: u32,
}

/// The results of `fmi2NewDiscreteStates` (`fmi2EventInfo`), in Rust types.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EventInfo {
    /// Another event iteration is needed.
    pub new_discrete_states_needed: bool,
    /// The model asks the importer to stop.
    pub terminate_simulation: bool,
    /// The nominals of the states changed.
    pub nominals_changed: bool,
    /// The values of the states changed.
    pub values_changed: bool,
    /// The time of the next time event, if any.
    pub next_event_time: Option<f64>,
}

/// An FMU instance wrapping a model `M`.
pub struct Instance<M: Fmi2Model> {
    info: InstanceInfo,
    log: Logger,
    machine: MachineState,
    model: M,
    time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    terminate_requested: bool,
    last_step_status: Status,
    strings: Vec<CString>,
    issued_states: BTreeSet<usize>,
}

impl<M: Fmi2Model> std::fmt::Debug for Instance<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("info", &self.info)
            .field("machine", &self.machine)
            .field("time", &self.time)
            .finish()
    }
}

/// Why `fmi2Instantiate` refused, already logged to the importer's callback.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("fmi2Instantiate: {0}")]
pub struct InstantiateError(pub String);

impl<M: Fmi2Model> Instance<M> {
    /// `fmi2Instantiate` after pointer decoding: checks GUID, type and name, creates the model.
    pub fn instantiate(
        info: InstanceInfo,
        guid: &str,
        mut log: Logger,
    ) -> Result<Self, InstantiateError> {
        let refuse = |log: &mut Logger, msg: String| {
            log.error(&format!("fmi2Instantiate: {msg}"));
            Err(InstantiateError(msg))
        };
        if info.instance_name.is_empty() {
            return refuse(&mut log, "the instance name must not be empty".into());
        }
        if guid != M::GUID {
            return refuse(
                &mut log,
                format!(
                    "GUID \"{guid}\" does not match this FMU's \"{}\" (model description of another version?)",
                    M::GUID
                ),
            );
        }
        let supported = match info.kind {
            FmuKind::ModelExchange => M::SUPPORTS_MODEL_EXCHANGE,
            FmuKind::CoSimulation => M::SUPPORTS_CO_SIMULATION,
        };
        if !supported {
            return refuse(
                &mut log,
                format!(
                    "{} is not supported by {}",
                    info.kind.name(),
                    M::MODEL_IDENTIFIER
                ),
            );
        }
        let model = match M::instantiate(&info) {
            Ok(m) => m,
            Err(e) => return refuse(&mut log, e.to_string()),
        };
        log.debug("logEvents", || {
            format!(
                "instantiated {} as {}",
                M::MODEL_IDENTIFIER,
                info.kind.name()
            )
        });
        Ok(Self {
            info,
            log,
            machine: MachineState::Instantiated,
            model,
            time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            terminate_requested: false,
            last_step_status: Status::Ok,
            strings: Vec::new(),
            issued_states: BTreeSet::new(),
        })
    }

    /// The state of the call-sequence machine.
    pub fn machine_state(&self) -> MachineState {
        self.machine
    }

    /// The instance's current time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The wrapped model, for tests and diagnostics.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The instance's logger.
    pub fn logger(&mut self) -> &mut Logger {
        &mut self.log
    }

    /// Checks the call sequence and the interface; logs and returns `false` if refused.
    fn admit(&mut self, call: Call) -> bool {
        if call.is_model_exchange_only() && self.info.kind != FmuKind::ModelExchange {
            self.log.error(&format!(
                "{}: not available in a {} instance",
                call.name(),
                self.info.kind.name()
            ));
            return false;
        }
        if call.is_co_simulation_only() && self.info.kind != FmuKind::CoSimulation {
            self.log.error(&format!(
                "{}: not available in a {} instance",
                call.name(),
                self.info.kind.name()
            ));
            return false;
        }
        if !call.allowed_in(self.machine) {
            self.log.error(&format!(
                "{}: illegal call sequence: not allowed in state {}",
                call.name(),
                self.machine.name()
            ));
            return false;
        }
        true
    }

    /// Logs a refusal and returns `fmi2Error` without changing any state.
    fn refuse(&mut self, call: Call, why: &str) -> Status {
        self.log.error(&format!("{}: {why}", call.name()));
        Status::Error
    }

    /// Maps a model error to a status, moving to the error state where the standard says so.
    fn model_failed(&mut self, call: Call, err: &ModelError) -> Status {
        match err {
            ModelError::Failed(msg) => {
                self.log.error(&format!("{}: {msg}", call.name()));
                self.machine = MachineState::Error;
                Status::Error
            }
            ModelError::Unsupported(_) => self.refuse(call, &err.to_string()),
            ModelError::Discard(msg) => {
                let text = format!("{}: {msg}", call.name());
                self.log
                    .log(Status::Discard, status_category(Status::Discard), &text);
                Status::Discard
            }
        }
    }

    /// Marks the instance as corrupted after a panic (called by the FFI layer).
    pub fn mark_fatal(&mut self, call_name: &str, message: &str) {
        self.machine = MachineState::Fatal;
        let text = format!("{call_name}: internal error (panic): {message}");
        self.log
            .log(Status::Fatal, status_category(Status::Fatal), &text);
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Status {
        if !self.admit(Call::SetDebugLogging) {
            return Status::Error;
        }
        match self.log.set_debug_logging(on, categories) {
            Ok(()) => Status::Ok,
            Err(why) => self.refuse(Call::SetDebugLogging, &why),
        }
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        let call = Call::SetupExperiment;
        if !self.admit(call) {
            return Status::Error;
        }
        if !start.is_finite() {
            return self.refuse(call, &format!("start time {start} is not finite"));
        }
        if let Some(stop) = stop
            && !(stop.is_finite() && stop >= start)
        {
            return self.refuse(
                call,
                &format!("stop time {stop} is not a finite time after start {start}"),
            );
        }
        if let Some(tol) = tolerance
            && !(tol.is_finite() && tol > 0.0)
        {
            return self.refuse(call, &format!("tolerance {tol} is not a positive number"));
        }
        self.time = start;
        self.last_successful_time = start;
        self.stop_time = stop;
        self.model.setup_experiment(start, stop, tolerance);
        Status::Ok
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Status {
        let call = Call::EnterInitializationMode;
        if !self.admit(call) {
            return Status::Error;
        }
        match self.model.enter_initialization_mode(&mut self.log) {
            Ok(()) => {
                self.machine = MachineState::InitializationMode;
                Status::Ok
            }
            Err(e) => self.model_failed(call, &e),
        }
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Status {
        let call = Call::ExitInitializationMode;
        if !self.admit(call) {
            return Status::Error;
        }
        match self.model.exit_initialization_mode(&mut self.log) {
            Ok(()) => {
                self.machine = match self.info.kind {
                    FmuKind::ModelExchange => MachineState::EventMode,
                    FmuKind::CoSimulation => MachineState::StepComplete,
                };
                Status::Ok
            }
            Err(e) => {
                let status = self.model_failed(call, &e);
                // An initialization that cannot complete leaves nothing to continue from.
                self.machine = MachineState::Error;
                status.max(Status::Error)
            }
        }
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Status {
        if !self.admit(Call::Terminate) {
            return Status::Error;
        }
        self.model.terminate(&mut self.log);
        self.machine = MachineState::Terminated;
        Status::Ok
    }

    /// `fmi2Reset`: back to the instantiated state with all start values.
    pub fn reset(&mut self) -> Status {
        let call = Call::Reset;
        if !self.admit(call) {
            return Status::Error;
        }
        match M::instantiate(&self.info) {
            Ok(model) => {
                self.model = model;
                self.machine = MachineState::Instantiated;
                self.time = 0.0;
                self.stop_time = None;
                self.last_successful_time = 0.0;
                self.terminate_requested = false;
                self.last_step_status = Status::Ok;
                Status::Ok
            }
            Err(e) => self.model_failed(call, &e),
        }
    }

    /// Checks that every value reference of `vrs` names a variable of type `ty`.
    fn lookup(&self, ty: VarType, vrs: &[u32]) -> Result<(), String> {
        let table = M::variables();
        match vrs.iter().find(|&&vr| table.find(ty, vr).is_none()) {
            Some(vr) => Err(format!(
                "no {} variable has value reference {vr}",
                ty.name()
            )),
            None => Ok(()),
        }
    }

    /// Checks that an array of values has one element per value reference (the C interface
    /// passes one length for both; the safe one must not hand the model unequal slices).
    fn check_len(&mut self, call: Call, what: &str, n_vrs: usize, n_values: usize) -> bool {
        if n_vrs != n_values {
            self.refuse(
                call,
                &format!("{n_vrs} value references but {n_values} {what}; nothing was done"),
            );
            return false;
        }
        true
    }

    /// Checks that every variable of `vrs` may be set now and, for numbers, that each value
    /// is finite and within its bounds.
    fn check_settable(
        &self,
        ty: VarType,
        vrs: &[u32],
        numbers: Option<&[f64]>,
    ) -> Result<(), String> {
        let table = M::variables();
        for (k, &vr) in vrs.iter().enumerate() {
            let spec = table
                .find(ty, vr)
                .ok_or_else(|| format!("no {} variable has value reference {vr}", ty.name()))?;
            if let Some(why) = spec.set_refusal(self.machine) {
                return Err(format!(
                    "cannot set {} (causality {}, variability {}) in state {}: {why}",
                    spec.name,
                    spec.causality.name(),
                    spec.variability.name(),
                    self.machine.name()
                ));
            }
            if let Some(v) = numbers.and_then(|n| n.get(k))
                && let Some(why) = spec.value_refusal(*v)
            {
                return Err(format!(
                    "{} = {v} refused: {why}; nothing was set",
                    spec.name
                ));
            }
        }
        Ok(())
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Status {
        let call = Call::GetReal;
        if !self.admit(call) || !self.check_len(call, "values", vrs.len(), values.len()) {
            return Status::Error;
        }
        if let Err(why) = self.lookup(VarType::Real, vrs) {
            return self.refuse(call, &why);
        }
        match self.model.get_real(vrs, values, &mut self.log) {
            Ok(()) => Status::Ok,
            Err(e) => self.model_failed(call, &e),
        }
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Status {
        let call = Call::GetInteger;
        if !self.admit(call) || !self.check_len(call, "values", vrs.len(), values.len()) {
            return Status::Error;
        }
        if let Err(why) = self.lookup(VarType::Integer, vrs) {
            return self.refuse(call, &why);
        }
        match self.model.get_integer(vrs, values) {
            Ok(()) => Status::Ok,
            Err(e) => self.model_failed(call, &e),
        }
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Status {
        let call = Call::GetBoolean;
        if !self.admit(call) || !self.check_len(call, "values", vrs.len(), values.len()) {
            return Status::Error;
        }
        if let Err(why) = self.lookup(VarType::Boolean, vrs) {
            return self.refuse(call, &why);
        }
        match self.model.get_boolean(vrs, values) {
            Ok(()) => Status::Ok,
            Err(e) => self.model_failed(call, &e),
        }
    }

    /// `fmi2GetString`: the returned strings stay valid until the next call on this instance.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<&[CString], Status> {
        let call = Call::GetString;
        if !self.admit(call) {
            return Err(Status::Error);
        }
        if let Err(why) = self.lookup(VarType::String, vrs) {
            return Err(self.refuse(call, &why));
        }
        let mut values = Vec::with_capacity(vrs.len());
        if let Err(e) = self.model.get_string(vrs, &mut values) {
            return Err(self.model_failed(call, &e));
        }
        self.strings = values
            .into_iter()
            .map(|s| CString::new(s.replace('\0', " ")).unwrap_or_default())
            .collect();
        Ok(&self.strings)
    }

    /// `fmi2SetReal`: all values are checked before any is applied.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        let call = Call::SetReal;
        if !self.admit(call) || !self.check_len(call, "values", vrs.len(), values.len()) {
            return Status::Error;
        }
        if let Err(why) = self.check_settable(VarType::Real, vrs, Some(values)) {
            return self.refuse(call, &why);
        }
        self.model.set_real(vrs, values);
        Status::Ok
    }

    /// `fmi2SetInteger`: all values are checked before any is applied.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        let call = Call::SetInteger;
        if !self.admit(call) || !self.check_len(call, "values", vrs.len(), values.len()) {
            return Status::Error;
        }
        let numbers: Vec<f64> = values.iter().map(|&v| f64::from(v)).collect();
        if let Err(why) = self.check_settable(VarType::Integer, vrs, Some(&numbers)) {
            return self.refuse(call, &why);
        }
        self.model.set_integer(vrs, values);
        Status::Ok
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        let call = Call::SetBoolean;
        if !self.admit(call) || !self.check_len(call, "values", vrs.len(), values.len()) {
            return Status::Error;
        }
        if let Err(why) = self.check_settable(VarType::Boolean, vrs, None) {
            return self.refuse(call, &why);
        }
        self.model.set_boolean(vrs, values);
        Status::Ok
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Status {
        let call = Call::SetString;
        if !self.admit(call) || !self.check_len(call, "values", vrs.len(), values.len()) {
            return Status::Error;
        }
        if let Err(why) = self.check_settable(VarType::String, vrs, None) {
            return self.refuse(call, &why);
        }
        self.model.set_string(vrs, values);
        Status::Ok
    }

    /// `fmi2GetFMUstate`: a copy of everything needed to continue from here.
    pub fn get_fmu_state(&mut self) -> Result<Box<SavedState<M>>, Status> {
        if !self.admit(Call::GetFMUstate) {
            return Err(Status::Error);
        }
        Ok(Box::new(self.snapshot()))
    }

    fn snapshot(&self) -> SavedState<M> {
        SavedState {
            model: self.model.clone(),
            machine: self.machine,
            time: self.time,
            stop_time: self.stop_time,
            last_successful_time: self.last_successful_time,
            terminate_requested: self.terminate_requested,
            last_step_status: self.last_step_status.raw(),
        }
    }

    /// Copies a saved state into an existing one (reuse of an `fmi2FMUstate`).
    pub fn overwrite_fmu_state(&mut self, target: &mut SavedState<M>) -> Status {
        if !self.admit(Call::GetFMUstate) {
            return Status::Error;
        }
        *target = self.snapshot();
        Status::Ok
    }

    /// `fmi2SetFMUstate`.
    pub fn set_fmu_state(&mut self, saved: &SavedState<M>) -> Status {
        let call = Call::SetFMUstate;
        if !self.admit(call) {
            return Status::Error;
        }
        // A state of the other interface (same FMU and GUID, so it deserializes) would put
        // this instance into a state its state machine does not have.
        let foreign = match saved.machine {
            MachineState::EventMode | MachineState::ContinuousTimeMode => {
                self.info.kind != FmuKind::ModelExchange
            }
            MachineState::StepComplete | MachineState::StepFailed => {
                self.info.kind != FmuKind::CoSimulation
            }
            MachineState::Fatal => true,
            _ => false,
        };
        if foreign {
            return self.refuse(
                call,
                &format!(
                    "the FMU state was saved in state {}, which a {} instance cannot enter",
                    saved.machine.name(),
                    self.info.kind.name()
                ),
            );
        }
        self.model = saved.model.clone();
        self.machine = saved.machine;
        self.time = saved.time;
        self.stop_time = saved.stop_time;
        self.last_successful_time = saved.last_successful_time;
        self.terminate_requested = saved.terminate_requested;
        self.last_step_status = Status::from_raw(saved.last_step_status).unwrap_or(Status::Ok);
        Status::Ok
    }

    /// Checks that `fmi2FreeFMUstate` (or any other state call) is allowed now.
    pub fn admit_state_call(&mut self, call: Call) -> bool {
        self.admit(call)
    }

    /// Records a state handle given to the importer.
    pub fn register_state(&mut self, address: usize) {
        self.issued_states.insert(address);
    }

    /// Forgets a state handle; `false` if this instance never issued it.
    pub fn unregister_state(&mut self, address: usize) -> bool {
        self.issued_states.remove(&address)
    }

    /// Whether `address` is a live state handle of this instance.
    pub fn owns_state(&self, address: usize) -> bool {
        self.issued_states.contains(&address)
    }

    /// Every live state handle (freed with the instance).
    pub fn take_issued_states(&mut self) -> Vec<usize> {
        std::mem::take(&mut self.issued_states)
            .into_iter()
            .collect()
    }

    /// Logs a refusal of a state call for a reason the FFI layer found.
    pub fn refuse_call(&mut self, call: Call, why: &str) -> Status {
        self.refuse(call, why)
    }

    /// `fmi2SerializeFMUstate` content (layout in [`crate::state_blob`]).
    pub fn serialize_state(&mut self, saved: &SavedState<M>) -> Result<Vec<u8>, Status> {
        state_blob::encode(M::GUID, saved)
            .map_err(|e| self.refuse(Call::SerializeFMUstate, &format!("cannot serialize: {e}")))
    }

    /// `fmi2DeSerializeFMUstate` content: refuses bytes of another FMU or layout, truncated
    /// or changed bytes, and a state that decodes but is not one this model can be in (a
    /// parameter or input outside its declared bounds, or the model's own consistency check).
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<SavedState<M>, Status> {
        let call = Call::DeSerializeFMUstate;
        let mut saved: SavedState<M> = match state_blob::decode(M::GUID, bytes) {
            Ok(s) => s,
            Err(e) => return Err(self.refuse(call, &e.to_string())),
        };
        // The model's own consistency first: reading values of an inconsistent model may
        // already compute with what is corrupted.
        let checked = saved
            .model
            .check_restored()
            .and_then(|()| self.restored_values_in_bounds(&mut saved.model));
        let time_ok = saved.time.is_finite()
            && saved.last_successful_time.is_finite()
            && saved.stop_time.is_none_or(f64::is_finite)
            && Status::from_raw(saved.last_step_status).is_some();
        match checked {
            Ok(()) if time_ok => Ok(saved),
            Ok(()) => Err(self.refuse(
                call,
                "corrupt serialized state: time or status out of range",
            )),
            Err(why) => Err(self.refuse(call, &format!("corrupt serialized state: {why}"))),
        }
    }

    /// Every bounded Real and Integer parameter and input of a restored model within its
    /// declared `min`/`max` (and finite).
    fn restored_values_in_bounds(&mut self, model: &mut M) -> Result<(), String> {
        let table = M::variables();
        for spec in table.variables() {
            let bounded = spec.min.is_some() || spec.max.is_some();
            let settable = matches!(
                spec.causality,
                crate::variables::Causality::Parameter | crate::variables::Causality::Input
            );
            if !bounded || !settable {
                continue;
            }
            let value = match spec.var_type {
                VarType::Real => {
                    let mut v = [0.0];
                    model
                        .get_real(&[spec.vr], &mut v, &mut self.log)
                        .map_err(|e| e.to_string())?;
                    v[0]
                }
                VarType::Integer => {
                    let mut v = [0];
                    model
                        .get_integer(&[spec.vr], &mut v)
                        .map_err(|e| e.to_string())?;
                    f64::from(v[0])
                }
                VarType::Boolean | VarType::String => continue,
            };
            if let Some(why) = spec.value_refusal(value) {
                return Err(format!("{} = {value}: {why}", spec.name));
            }
        }
        Ok(())
    }

    /// `fmi2GetDirectionalDerivative`.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Status {
        let call = Call::GetDirectionalDerivative;
        if !self.admit(call)
            || !self.check_len(call, "seed values", knowns.len(), dv_known.len())
            || !self.check_len(call, "result values", unknowns.len(), dv_unknown.len())
        {
            return Status::Error;
        }
        if let Err(why) = self
            .lookup(VarType::Real, unknowns)
            .and(self.lookup(VarType::Real, knowns))
        {
            return self.refuse(call, &why);
        }
        if let Some(bad) = dv_known.iter().find(|v| !v.is_finite()) {
            return self.refuse(call, &format!("seed value {bad} is not finite"));
        }
        match self
            .model
            .directional_derivative(unknowns, knowns, dv_known, dv_unknown)
        {
            Ok(()) => Status::Ok,
            Err(e) => self.model_failed(call, &e),
        }
    }

    // ----- Model Exchange -----

    /// `fmi2EnterEventMode`.
    pub fn enter_event_mode(&mut self) -> Status {
        if !self.admit(Call::EnterEventMode) {
            return Status::Error;
        }
        self.machine = MachineState::EventMode;
        Status::Ok
    }

    /// `fmi2NewDiscreteStates`: this layer's models have no discrete states or time events.
    pub fn new_discrete_states(&mut self) -> Result<EventInfo, Status> {
        if !self.admit(Call::NewDiscreteStates) {
            return Err(Status::Error);
        }
        Ok(EventInfo::default())
    }

    /// `fmi2EnterContinuousTimeMode`.
    pub fn enter_continuous_time_mode(&mut self) -> Status {
        if !self.admit(Call::EnterContinuousTimeMode) {
            return Status::Error;
        }
        self.machine = MachineState::ContinuousTimeMode;
        Status::Ok
    }

    /// `fmi2CompletedIntegratorStep`: returns (enterEventMode, terminateSimulation).
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), Status> {
        if !self.admit(Call::CompletedIntegratorStep) {
            return Err(Status::Error);
        }
        Ok((false, false))
    }

    /// `fmi2SetTime`.
    pub fn set_time(&mut self, t: f64) -> Status {
        let call = Call::SetTime;
        if !self.admit(call) {
            return Status::Error;
        }
        if !t.is_finite() {
            return self.refuse(call, &format!("time {t} is not finite"));
        }
        self.time = t;
        self.model.set_time(t);
        Status::Ok
    }

    fn check_state_count(&mut self, call: Call, n: usize) -> bool {
        if n != M::N_STATES {
            self.refuse(
                call,
                &format!(
                    "nx = {n}, but this model has {} continuous states",
                    M::N_STATES
                ),
            );
            return false;
        }
        true
    }

    /// `fmi2SetContinuousStates`.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        let call = Call::SetContinuousStates;
        if !self.admit(call) || !self.check_state_count(call, x.len()) {
            return Status::Error;
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return self.refuse(
                call,
                &format!("state {i} = {} is not finite; nothing was set", x[i]),
            );
        }
        self.model.set_continuous_states(x);
        Status::Ok
    }

    /// `fmi2GetContinuousStates`.
    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Status {
        let call = Call::GetContinuousStates;
        if !self.admit(call) || !self.check_state_count(call, x.len()) {
            return Status::Error;
        }
        self.model.get_continuous_states(x);
        Status::Ok
    }

    /// `fmi2GetDerivatives`.
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Status {
        let call = Call::GetDerivatives;
        if !self.admit(call) || !self.check_state_count(call, dx.len()) {
            return Status::Error;
        }
        match self.model.get_derivatives(dx, &mut self.log) {
            Ok(()) => Status::Ok,
            Err(e) => self.model_failed(call, &e),
        }
    }

    /// `fmi2GetNominalsOfContinuousStates`.
    pub fn get_nominals(&mut self, x: &mut [f64]) -> Status {
        let call = Call::GetNominalsOfContinuousStates;
        if !self.admit(call) || !self.check_state_count(call, x.len()) {
            return Status::Error;
        }
        self.model.get_nominals_of_continuous_states(x);
        Status::Ok
    }

    /// `fmi2GetEventIndicators`.
    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> Status {
        let call = Call::GetEventIndicators;
        if !self.admit(call) {
            return Status::Error;
        }
        if z.len() != M::N_EVENT_INDICATORS {
            return self.refuse(
                call,
                &format!(
                    "ni = {}, but this model has {} event indicators",
                    z.len(),
                    M::N_EVENT_INDICATORS
                ),
            );
        }
        self.model.get_event_indicators(z);
        Status::Ok
    }

    // ----- Co-Simulation -----

    /// `fmi2SetRealInputDerivatives`: refused (`canInterpolateInputs` is false).
    pub fn set_real_input_derivatives(&mut self) -> Status {
        let call = Call::SetRealInputDerivatives;
        if !self.admit(call) {
            return Status::Error;
        }
        self.refuse(
            call,
            "input derivatives are not supported (canInterpolateInputs=false)",
        )
    }

    /// `fmi2GetRealOutputDerivatives`: refused (`maxOutputDerivativeOrder` is 0).
    pub fn get_real_output_derivatives(&mut self) -> Status {
        let call = Call::GetRealOutputDerivatives;
        if !self.admit(call) {
            return Status::Error;
        }
        self.refuse(
            call,
            "output derivatives are not provided (maxOutputDerivativeOrder=0)",
        )
    }

    /// `fmi2DoStep`: checks the communication point, step size and stop time, then steps.
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        let call = Call::DoStep;
        if !self.admit(call) {
            return Status::Error;
        }
        if !(h.is_finite() && h > 0.0) {
            return self.refuse(
                call,
                &format!("communication step size {h} must be positive and finite"),
            );
        }
        let scale = 1.0_f64.max(t.abs()).max(self.time.abs());
        if !t.is_finite() || (t - self.time).abs() > TIME_TOLERANCE * scale {
            return self.refuse(
                call,
                &format!(
                    "communication point {t} differs from the FMU's time {}",
                    self.time
                ),
            );
        }
        if let Some(stop) = self.stop_time
            && t + h > stop + TIME_TOLERANCE * scale
        {
            return self.refuse(
                call,
                &format!("step to {} goes beyond the stop time {stop}", t + h),
            );
        }
        match self.model.do_step(t, h, &mut self.log) {
            Ok(()) => {
                self.time = t + h;
                self.last_successful_time = self.time;
                self.last_step_status = Status::Ok;
                Status::Ok
            }
            Err(ModelError::Discard(msg)) => {
                self.machine = MachineState::StepFailed;
                self.terminate_requested = true;
                self.last_step_status = Status::Discard;
                self.model_failed(call, &ModelError::Discard(msg))
            }
            Err(e) => self.model_failed(call, &e),
        }
    }

    /// `fmi2CancelStep`: always an illegal call, since no step is ever pending.
    pub fn cancel_step(&mut self) -> Status {
        if self.admit(Call::CancelStep) {
            return self.refuse(Call::CancelStep, "no step is pending");
        }
        Status::Error
    }

    /// `fmi2GetStatus`.
    pub fn get_status(&mut self, kind: StatusKind) -> Result<Status, Status> {
        let call = Call::GetStatus;
        if !self.admit(call) {
            return Err(Status::Error);
        }
        match kind {
            StatusKind::DoStepStatus => Ok(self.last_step_status),
            _ => Err(self.refuse(call, "only fmi2DoStepStatus is a status of kind fmi2Status")),
        }
    }

    /// `fmi2GetRealStatus`.
    pub fn get_real_status(&mut self, kind: StatusKind) -> Result<f64, Status> {
        let call = Call::GetRealStatus;
        if !self.admit(call) {
            return Err(Status::Error);
        }
        match kind {
            StatusKind::LastSuccessfulTime => Ok(self.last_successful_time),
            _ => Err(self.refuse(call, "only fmi2LastSuccessfulTime is a Real status")),
        }
    }

    /// `fmi2GetIntegerStatus`: there is no Integer status in FMI 2.0.
    pub fn get_integer_status(&mut self, _kind: StatusKind) -> Result<i32, Status> {
        let call = Call::GetIntegerStatus;
        if !self.admit(call) {
            return Err(Status::Error);
        }
        Err(self.refuse(call, "FMI 2.0 defines no Integer status"))
    }

    /// `fmi2GetBooleanStatus`.
    pub fn get_boolean_status(&mut self, kind: StatusKind) -> Result<bool, Status> {
        let call = Call::GetBooleanStatus;
        if !self.admit(call) {
            return Err(Status::Error);
        }
        match kind {
            StatusKind::Terminated => Ok(self.terminate_requested),
            _ => Err(self.refuse(call, "only fmi2Terminated is a Boolean status")),
        }
    }

    /// `fmi2GetStringStatus`: this FMU never returns `fmi2Pending`.
    pub fn get_string_status(&mut self, _kind: StatusKind) -> Result<&'static str, Status> {
        let call = Call::GetStringStatus;
        if !self.admit(call) {
            return Err(Status::Error);
        }
        Err(self.refuse(call, "no asynchronous step is ever pending in this FMU"))
    }
}
