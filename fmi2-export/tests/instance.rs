//! Behavioural tests of [`Instance`]: the FMI 2.0 call sequence, instantiation, settability,
//! reset, FMU states, `fmi2DoStep` and logging, against a small damped-oscillator model.
//!
//! Everything here is safe code; the C glue is tested inside `src/ffi/tests.rs`.

use std::sync::{Arc, LazyLock, Mutex};

use fmi2_export::instance::InstantiateError;
use fmi2_export::{
    Call, Causality, DefaultExperiment, Fmi2Model, FmuKind, Initial, Instance, InstanceInfo,
    Logger, MachineState, ModelError, ModelInfo, SavedState, Start, Status, StatusKind, VarType,
    Variability, VariableSpec, VariableTable,
};
use serde::{Deserialize, Serialize};

// ---------------------------------------------------------------------------------------------
// The mock model: a damped oscillator  x' = v,  v' = -k x - d v + u
// ---------------------------------------------------------------------------------------------

const OSC_GUID: &str = "{5b0d7c1e-0sc1-4a7e-9d21-0123456789ab}";

// Real value references.
const VR_X: u32 = 0;
const VR_V: u32 = 1;
const VR_DER_X: u32 = 2;
const VR_DER_V: u32 = 3;
const VR_K: u32 = 4;
const VR_D: u32 = 5;
const VR_U: u32 = 6;
const VR_Y: u32 = 7;
const VR_OMEGA: u32 = 8;
const VR_X_MAX: u32 = 9;
const VR_TIME: u32 = 10;
const VR_U_DISCRETE: u32 = 11;
// Integer, Boolean and String value references (each type has its own numbering).
const VR_N_SUB: u32 = 0;
const VR_INPUT_ENABLED: u32 = 0;
const VR_LABEL: u32 = 0;

/// The value of `k` that makes `fmi2ExitInitializationMode` fail.
const UNLUCKY_K: f64 = 13.0;
/// The value of the discrete input `mode_cmd` that makes `do_step` and `get_derivatives` fail.
const FAIL_CMD: f64 = -1.0;

const START_X: f64 = 1.0;
const START_K: f64 = 4.0;
const START_D: f64 = 0.1;
const START_X_MAX: f64 = 5.0;
const START_N_SUB: i32 = 10;
const START_LABEL: &str = "oscillator";

static OSC_VARIABLES: LazyLock<VariableTable> = LazyLock::new(|| {
    use Causality as C;
    use Variability as V;
    VariableTable::new(vec![
        VariableSpec::real("x", VR_X, C::Local, V::Continuous)
            .initial(Initial::Exact)
            .start(Start::Real(START_X)),
        VariableSpec::real("v", VR_V, C::Local, V::Continuous)
            .initial(Initial::Exact)
            .start(Start::Real(0.0)),
        VariableSpec::real("der(x)", VR_DER_X, C::Local, V::Continuous).derivative_of(VR_X),
        VariableSpec::real("der(v)", VR_DER_V, C::Local, V::Continuous).derivative_of(VR_V),
        VariableSpec::real("k", VR_K, C::Parameter, V::Fixed)
            .start(Start::Real(START_K))
            .bounds(0.1, 100.0),
        VariableSpec::real("d", VR_D, C::Parameter, V::Tunable)
            .start(Start::Real(START_D))
            .bounds(0.0, 10.0),
        VariableSpec::real("u", VR_U, C::Input, V::Continuous)
            .start(Start::Real(0.0))
            .bounds(-10.0, 10.0),
        VariableSpec::real("y", VR_Y, C::Output, V::Continuous),
        VariableSpec::real("omega", VR_OMEGA, C::CalculatedParameter, V::Fixed),
        VariableSpec::real("x_max", VR_X_MAX, C::Parameter, V::Fixed)
            .start(Start::Real(START_X_MAX))
            .bounds(0.0, 1000.0),
        VariableSpec::real("time", VR_TIME, C::Independent, V::Continuous),
        VariableSpec::real("mode_cmd", VR_U_DISCRETE, C::Input, V::Discrete)
            .start(Start::Real(0.0)),
        VariableSpec::real("n_sub", VR_N_SUB, C::Parameter, V::Fixed)
            .of_type(VarType::Integer)
            .start(Start::Integer(START_N_SUB))
            .bounds(1.0, 1000.0),
        VariableSpec::real("input_enabled", VR_INPUT_ENABLED, C::Parameter, V::Fixed)
            .of_type(VarType::Boolean)
            .start(Start::Boolean(true)),
        VariableSpec::real("label", VR_LABEL, C::Parameter, V::Fixed)
            .of_type(VarType::String)
            .start(Start::String(START_LABEL)),
    ])
});

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Osc {
    time: f64,
    x: f64,
    v: f64,
    k: f64,
    d: f64,
    u: f64,
    mode_cmd: f64,
    omega: f64,
    x_max: f64,
    n_sub: i32,
    input_enabled: bool,
    label: String,
}

impl Osc {
    fn acceleration(&self, x: f64, v: f64) -> f64 {
        let u = if self.input_enabled { self.u } else { 0.0 };
        -self.k * x - self.d * v + u
    }
}

impl Fmi2Model for Osc {
    const MODEL_IDENTIFIER: &'static str = "Osc";
    const GUID: &'static str = OSC_GUID;
    const SUPPORTS_MODEL_EXCHANGE: bool = true;
    const SUPPORTS_CO_SIMULATION: bool = true;
    const LOG_CATEGORIES: &'static [&'static str] = &["logModel"];
    const N_STATES: usize = 2;
    const N_EVENT_INDICATORS: usize = 1;

    fn variables() -> &'static VariableTable {
        &OSC_VARIABLES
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
            time: 0.0,
            x: START_X,
            v: 0.0,
            k: START_K,
            d: START_D,
            u: 0.0,
            mode_cmd: 0.0,
            omega: 0.0,
            x_max: START_X_MAX,
            n_sub: START_N_SUB,
            input_enabled: true,
            label: START_LABEL.to_owned(),
        })
    }

    fn setup_experiment(&mut self, start: f64, _stop: Option<f64>, _tol: Option<f64>) {
        self.time = start;
    }

    fn exit_initialization_mode(&mut self, log: &mut Logger) -> Result<(), ModelError> {
        if self.k == UNLUCKY_K {
            return Err(ModelError::Failed(format!("k = {UNLUCKY_K} is unlucky")));
        }
        self.omega = self.k.sqrt();
        log.debug("logModel", || format!("omega = {}", self.omega));
        Ok(())
    }

    fn get_real(
        &mut self,
        vrs: &[u32],
        values: &mut [f64],
        _log: &mut Logger,
    ) -> Result<(), ModelError> {
        for (vr, value) in vrs.iter().zip(values.iter_mut()) {
            *value = match *vr {
                VR_X | VR_Y => self.x,
                VR_V | VR_DER_X => self.v,
                VR_DER_V => self.acceleration(self.x, self.v),
                VR_K => self.k,
                VR_D => self.d,
                VR_U => self.u,
                VR_OMEGA => self.omega,
                VR_X_MAX => self.x_max,
                VR_TIME => self.time,
                VR_U_DISCRETE => self.mode_cmd,
                other => return Err(ModelError::Failed(format!("vr {other} reached the model"))),
            };
        }
        Ok(())
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) {
        // Indexing on purpose: a model may rely on the layer passing equally long slices.
        for (i, vr) in vrs.iter().enumerate() {
            let value = values[i];
            match *vr {
                VR_X => self.x = value,
                VR_V => self.v = value,
                VR_K => self.k = value,
                VR_D => self.d = value,
                VR_U => self.u = value,
                VR_U_DISCRETE => self.mode_cmd = value,
                VR_X_MAX => self.x_max = value,
                other => panic!("set_real of vr {other} reached the model"),
            }
        }
    }

    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), ModelError> {
        for (vr, value) in vrs.iter().zip(values.iter_mut()) {
            assert_eq!(*vr, VR_N_SUB);
            *value = self.n_sub;
        }
        Ok(())
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) {
        for (i, vr) in vrs.iter().enumerate() {
            assert_eq!(*vr, VR_N_SUB);
            self.n_sub = values[i];
        }
    }

    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), ModelError> {
        for (vr, value) in vrs.iter().zip(values.iter_mut()) {
            assert_eq!(*vr, VR_INPUT_ENABLED);
            *value = self.input_enabled;
        }
        Ok(())
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) {
        for (i, vr) in vrs.iter().enumerate() {
            assert_eq!(*vr, VR_INPUT_ENABLED);
            self.input_enabled = values[i];
        }
    }

    fn get_string(&mut self, vrs: &[u32], values: &mut Vec<String>) -> Result<(), ModelError> {
        for vr in vrs {
            assert_eq!(*vr, VR_LABEL);
            values.push(self.label.clone());
        }
        Ok(())
    }

    fn set_string(&mut self, vrs: &[u32], values: &[String]) {
        for (i, vr) in vrs.iter().enumerate() {
            assert_eq!(*vr, VR_LABEL);
            self.label = values[i].clone();
        }
    }

    /// Semi-implicit Euler with `n_sub` substeps; nothing is committed if the step discards.
    fn do_step(&mut self, t: f64, h: f64, log: &mut Logger) -> Result<(), ModelError> {
        if self.mode_cmd == FAIL_CMD {
            return Err(ModelError::Failed("commanded failure".into()));
        }
        let dt = h / f64::from(self.n_sub);
        let (mut x, mut v) = (self.x, self.v);
        for _ in 0..self.n_sub {
            v += dt * self.acceleration(x, v);
            x += dt * v;
        }
        if x.abs() > self.x_max {
            return Err(ModelError::Discard(format!(
                "|x| = {} would exceed x_max = {} at t = {}",
                x.abs(),
                self.x_max,
                t + h
            )));
        }
        self.x = x;
        self.v = v;
        self.time = t + h;
        log.debug("logModel", || format!("stepped from {t} by {h}"));
        Ok(())
    }

    fn set_time(&mut self, t: f64) {
        self.time = t;
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) {
        x.copy_from_slice(&[self.x, self.v]);
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.x = x[0];
        self.v = x[1];
    }

    fn get_derivatives(&mut self, dx: &mut [f64], _log: &mut Logger) -> Result<(), ModelError> {
        if self.mode_cmd == FAIL_CMD {
            return Err(ModelError::Failed("commanded failure".into()));
        }
        dx.copy_from_slice(&[self.v, self.acceleration(self.x, self.v)]);
        Ok(())
    }

    fn get_event_indicators(&mut self, z: &mut [f64]) {
        z[0] = self.x_max - self.x.abs();
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), ModelError> {
        let en = if self.input_enabled { 1.0 } else { 0.0 };
        for (i, &unknown) in unknowns.iter().enumerate() {
            let mut sum = 0.0;
            for (j, &known) in knowns.iter().enumerate() {
                let partial = match (unknown, known) {
                    (VR_DER_X, VR_V) | (VR_Y, VR_X) => 1.0,
                    (VR_DER_V, VR_X) => -self.k,
                    (VR_DER_V, VR_V) => -self.d,
                    (VR_DER_V, VR_U) => en,
                    _ => 0.0,
                };
                sum += partial * dv_known[j];
            }
            dv_unknown[i] = sum;
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// A second model: Co-Simulation only, another GUID, and an instantiate that can fail.
// ---------------------------------------------------------------------------------------------

const CS_ONLY_GUID: &str = "{cs-only-0000-0000-000000000000}";

static CS_ONLY_VARIABLES: LazyLock<VariableTable> = LazyLock::new(|| {
    VariableTable::new(vec![VariableSpec::real(
        "out",
        0,
        Causality::Output,
        Variability::Continuous,
    )])
});

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct CsOnly {
    out: f64,
}

impl Fmi2Model for CsOnly {
    const MODEL_IDENTIFIER: &'static str = "CsOnly";
    const GUID: &'static str = CS_ONLY_GUID;
    const SUPPORTS_MODEL_EXCHANGE: bool = false;
    const SUPPORTS_CO_SIMULATION: bool = true;

    fn variables() -> &'static VariableTable {
        &CS_ONLY_VARIABLES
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

    fn instantiate(info: &InstanceInfo) -> Result<Self, ModelError> {
        if info.instance_name == "refuse-me" {
            return Err(ModelError::Failed(
                "this model refuses to be instantiated".into(),
            ));
        }
        Ok(Self { out: 0.0 })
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
        values.fill(self.out);
        Ok(())
    }

    fn set_real(&mut self, _vrs: &[u32], _values: &[f64]) {}

    fn do_step(&mut self, _t: f64, h: f64, _log: &mut Logger) -> Result<(), ModelError> {
        self.out += h;
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Test harness: a capturing logger and helpers that drive an instance into each state.
// ---------------------------------------------------------------------------------------------

#[derive(Debug, Clone, PartialEq)]
struct Msg {
    instance: String,
    status: Status,
    category: String,
    text: String,
}

#[derive(Clone, Default)]
struct Seen(Arc<Mutex<Vec<Msg>>>);

impl Seen {
    fn all(&self) -> Vec<Msg> {
        self.0.lock().expect("log lock").clone()
    }
    fn len(&self) -> usize {
        self.0.lock().expect("log lock").len()
    }
    fn since(&self, n: usize) -> Vec<Msg> {
        self.all()[n..].to_vec()
    }
    fn texts_since(&self, n: usize) -> Vec<String> {
        self.since(n).into_iter().map(|m| m.text).collect()
    }
}

fn capturing_logger(name: &str, known: &'static [&'static str]) -> (Logger, Seen) {
    let seen = Seen::default();
    let store = seen.0.clone();
    let sink = move |instance: &str, status: Status, category: &str, text: &str| {
        store.lock().expect("log lock").push(Msg {
            instance: instance.to_owned(),
            status,
            category: category.to_owned(),
            text: text.to_owned(),
        });
    };
    (Logger::new(name, Some(Box::new(sink)), false, known), seen)
}

fn info(name: &str, kind: FmuKind) -> InstanceInfo {
    InstanceInfo {
        instance_name: name.to_owned(),
        kind,
        resource_dir: None,
    }
}

fn new_osc(kind: FmuKind) -> (Instance<Osc>, Seen) {
    let (log, seen) = capturing_logger("osc1", Osc::LOG_CATEGORIES);
    let inst = Instance::<Osc>::instantiate(info("osc1", kind), OSC_GUID, log)
        .expect("the oscillator instantiates");
    assert_eq!(inst.machine_state(), MachineState::Instantiated);
    (inst, seen)
}

const STOP: f64 = 10.0;
const H: f64 = 0.01;

fn ok(status: Status, what: &str) {
    assert_eq!(status, Status::Ok, "{what}");
}

fn initialize(inst: &mut Instance<Osc>) {
    ok(inst.setup_experiment(None, 0.0, Some(STOP)), "setup");
    ok(inst.enter_initialization_mode(), "enter init");
    ok(inst.exit_initialization_mode(), "exit init");
}

/// A fresh instance of `kind` driven into `target` by legal calls only.
fn drive(kind: FmuKind, target: MachineState) -> (Instance<Osc>, Seen) {
    use MachineState as S;
    let (mut inst, seen) = new_osc(kind);
    match target {
        S::Instantiated => {}
        S::InitializationMode => {
            ok(inst.setup_experiment(None, 0.0, Some(STOP)), "setup");
            ok(inst.enter_initialization_mode(), "enter init");
        }
        S::StepComplete => {
            initialize(&mut inst);
            ok(inst.do_step(0.0, H), "first step");
        }
        S::EventMode => initialize(&mut inst),
        S::ContinuousTimeMode => {
            initialize(&mut inst);
            ok(inst.enter_continuous_time_mode(), "enter CT mode");
        }
        S::StepFailed => {
            ok(inst.set_real(&[VR_X_MAX, VR_U], &[1.05, 10.0]), "x_max, u");
            initialize(&mut inst);
            discard_soon(&mut inst);
        }
        S::Terminated => {
            initialize(&mut inst);
            if kind == FmuKind::CoSimulation {
                ok(inst.do_step(0.0, H), "first step");
            }
            ok(inst.terminate(), "terminate");
        }
        S::Error => {
            ok(inst.set_real(&[VR_K], &[UNLUCKY_K]), "unlucky k");
            ok(inst.setup_experiment(None, 0.0, Some(STOP)), "setup");
            ok(inst.enter_initialization_mode(), "enter init");
            assert_eq!(inst.exit_initialization_mode(), Status::Error);
        }
        S::Fatal => {
            initialize(&mut inst);
            inst.mark_fatal("fmi2Test", "simulated panic");
        }
    }
    assert_eq!(inst.machine_state(), target, "drive to {target:?}");
    (inst, seen)
}

/// Steps until the model discards; returns the time the failed step started from.
fn discard_soon(inst: &mut Instance<Osc>) -> f64 {
    for _ in 0..1000 {
        let t = inst.time();
        match inst.do_step(t, 0.1) {
            Status::Ok => {}
            Status::Discard => return t,
            other => panic!("unexpected {other:?}"),
        }
    }
    panic!("the model never discarded");
}

fn reals(inst: &mut Instance<Osc>, vrs: &[u32]) -> Vec<f64> {
    let mut values = vec![f64::NAN; vrs.len()];
    ok(inst.get_real(vrs, &mut values), "get_real");
    values
}

fn real(inst: &mut Instance<Osc>, vr: u32) -> f64 {
    reals(inst, &[vr])[0]
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

// ---------------------------------------------------------------------------------------------
// The call sequence
// ---------------------------------------------------------------------------------------------

/// Every `Call` variant. `standard_states` below matches on `Call` without a wildcard, so a new
/// variant does not compile until it is added there; `every_call_is_listed_once` then insists
/// it is listed here too.
const ALL_CALLS: [Call; 41] = [
    Call::SetDebugLogging,
    Call::FreeInstance,
    Call::SetupExperiment,
    Call::EnterInitializationMode,
    Call::ExitInitializationMode,
    Call::Terminate,
    Call::Reset,
    Call::GetReal,
    Call::GetInteger,
    Call::GetBoolean,
    Call::GetString,
    Call::SetReal,
    Call::SetInteger,
    Call::SetBoolean,
    Call::SetString,
    Call::GetFMUstate,
    Call::SetFMUstate,
    Call::FreeFMUstate,
    Call::SerializedFMUstateSize,
    Call::SerializeFMUstate,
    Call::DeSerializeFMUstate,
    Call::GetDirectionalDerivative,
    Call::EnterEventMode,
    Call::NewDiscreteStates,
    Call::EnterContinuousTimeMode,
    Call::CompletedIntegratorStep,
    Call::SetTime,
    Call::SetContinuousStates,
    Call::GetEventIndicators,
    Call::GetContinuousStates,
    Call::GetDerivatives,
    Call::GetNominalsOfContinuousStates,
    Call::SetRealInputDerivatives,
    Call::GetRealOutputDerivatives,
    Call::DoStep,
    Call::CancelStep,
    Call::GetStatus,
    Call::GetRealStatus,
    Call::GetIntegerStatus,
    Call::GetBooleanStatus,
    Call::GetStringStatus,
];

const ALL_STATES: [MachineState; 9] = [
    MachineState::Instantiated,
    MachineState::InitializationMode,
    MachineState::EventMode,
    MachineState::ContinuousTimeMode,
    MachineState::StepComplete,
    MachineState::StepFailed,
    MachineState::Terminated,
    MachineState::Error,
    MachineState::Fatal,
];

/// Where FMI 2.0 allows each call, written out independently of the layer from the tables of
/// FMI 2.0.4 section 3.2.3 (Model Exchange) and 4.2.4 (Co-Simulation). `stepInProgress` and
/// `stepCanceled` never occur (no asynchronous steps), and nothing is allowed in `fatal`.
/// The interface restriction (ME-only / CS-only) is separate: see `standard_interface`.
fn standard_states(call: Call) -> Vec<MachineState> {
    use MachineState::*;
    let v: &[MachineState] = match call {
        // "x" in every column but fatal (and stepInProgress).
        Call::SetDebugLogging
        | Call::FreeInstance
        | Call::Reset
        | Call::GetFMUstate
        | Call::SetFMUstate
        | Call::FreeFMUstate
        | Call::SerializedFMUstateSize
        | Call::SerializeFMUstate
        | Call::DeSerializeFMUstate => &[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error,
        ],
        Call::SetupExperiment => &[Instantiated],
        Call::EnterInitializationMode => &[Instantiated],
        Call::ExitInitializationMode => &[InitializationMode],
        Call::Terminate => &[EventMode, ContinuousTimeMode, StepComplete, StepFailed],
        // Getters: not before initialization mode; still in terminated and error.
        Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::GetString => &[
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error,
        ],
        // SetReal is the only setter allowed in continuous-time mode (continuous inputs).
        Call::SetReal => &[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            StepComplete,
        ],
        Call::SetInteger | Call::SetBoolean | Call::SetString => {
            &[Instantiated, InitializationMode, EventMode, StepComplete]
        }
        Call::GetDirectionalDerivative => &[
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error,
        ],
        Call::EnterEventMode => &[EventMode, ContinuousTimeMode],
        Call::NewDiscreteStates => &[EventMode],
        Call::EnterContinuousTimeMode => &[EventMode],
        Call::CompletedIntegratorStep => &[ContinuousTimeMode],
        Call::SetTime => &[EventMode, ContinuousTimeMode],
        Call::SetContinuousStates => &[ContinuousTimeMode],
        Call::GetEventIndicators | Call::GetContinuousStates => &[
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ],
        Call::GetDerivatives => &[EventMode, ContinuousTimeMode, Terminated, Error],
        Call::GetNominalsOfContinuousStates => &[
            Instantiated,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ],
        Call::SetRealInputDerivatives => &[Instantiated, InitializationMode, StepComplete],
        Call::GetRealOutputDerivatives => &[StepComplete, StepFailed, Terminated, Error],
        Call::DoStep => &[StepComplete],
        // Only in stepInProgress, which this layer never enters.
        Call::CancelStep => &[],
        Call::GetStatus
        | Call::GetRealStatus
        | Call::GetIntegerStatus
        | Call::GetBooleanStatus
        | Call::GetStringStatus => &[StepComplete, StepFailed, Terminated],
    };
    v.to_vec()
}

/// Which interface a call belongs to per the standard: `Some(kind)` for one only, `None` for both.
fn standard_interface(call: Call) -> Option<FmuKind> {
    match call {
        Call::EnterEventMode
        | Call::NewDiscreteStates
        | Call::EnterContinuousTimeMode
        | Call::CompletedIntegratorStep
        | Call::SetTime
        | Call::SetContinuousStates
        | Call::GetEventIndicators
        | Call::GetContinuousStates
        | Call::GetDerivatives
        | Call::GetNominalsOfContinuousStates => Some(FmuKind::ModelExchange),
        Call::SetRealInputDerivatives
        | Call::GetRealOutputDerivatives
        | Call::DoStep
        | Call::CancelStep
        | Call::GetStatus
        | Call::GetRealStatus
        | Call::GetIntegerStatus
        | Call::GetBooleanStatus
        | Call::GetStringStatus => Some(FmuKind::CoSimulation),
        _ => None,
    }
}

fn kind_states(kind: FmuKind) -> Vec<MachineState> {
    use MachineState::*;
    match kind {
        FmuKind::CoSimulation => vec![
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error,
            Fatal,
        ],
        FmuKind::ModelExchange => vec![
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
            Fatal,
        ],
    }
}

#[test]
fn every_call_is_listed_once() {
    for (i, a) in ALL_CALLS.iter().enumerate() {
        for b in &ALL_CALLS[..i] {
            assert_ne!(a, b, "listed twice");
        }
        assert!(a.name().starts_with("fmi2"), "{a:?}");
    }
    // 44 exported symbols = 41 calls on an instance + fmi2GetTypesPlatform, fmi2GetVersion
    // and fmi2Instantiate.
    assert_eq!(ALL_CALLS.len(), 44 - 3);
}

#[test]
fn the_masks_are_the_tables_of_the_standard() {
    for call in ALL_CALLS {
        let expected = standard_states(call);
        for state in ALL_STATES {
            assert_eq!(
                call.allowed_in(state),
                expected.contains(&state),
                "{} in {}",
                call.name(),
                state.name()
            );
        }
        assert_eq!(
            call.is_model_exchange_only(),
            standard_interface(call) == Some(FmuKind::ModelExchange),
            "{}",
            call.name()
        );
        assert_eq!(
            call.is_co_simulation_only(),
            standard_interface(call) == Some(FmuKind::CoSimulation),
            "{}",
            call.name()
        );
    }
}

#[test]
fn representative_rules_of_the_standard_hold() {
    use MachineState::*;
    // fmi2DoStep only after a completed step (or initialization).
    for s in ALL_STATES {
        assert_eq!(Call::DoStep.allowed_in(s), s == StepComplete, "{s:?}");
    }
    // No getter before initialization mode.
    for c in [
        Call::GetReal,
        Call::GetInteger,
        Call::GetBoolean,
        Call::GetString,
    ] {
        assert!(!c.allowed_in(Instantiated));
        assert!(c.allowed_in(InitializationMode));
        assert!(c.allowed_in(Error), "values stay readable for diagnosis");
    }
    // In continuous-time mode only Real setters (for continuous inputs).
    assert!(Call::SetReal.allowed_in(ContinuousTimeMode));
    for c in [Call::SetInteger, Call::SetBoolean, Call::SetString] {
        assert!(!c.allowed_in(ContinuousTimeMode));
    }
    // No setter once the step failed or the instance terminated.
    for c in [Call::SetReal, Call::SetInteger] {
        assert!(!c.allowed_in(StepFailed));
        assert!(!c.allowed_in(Terminated));
    }
    // fatal: nothing at all, not even reset or restoring a state.
    for c in ALL_CALLS {
        assert!(!c.allowed_in(Fatal), "{c:?}");
    }
    // error: reset and FMU states restore, no terminate.
    assert!(Call::Reset.allowed_in(Error));
    assert!(Call::SetFMUstate.allowed_in(Error));
    assert!(!Call::Terminate.allowed_in(Error));
    assert!(!Call::SetupExperiment.allowed_in(EventMode));
}

/// The status of the `Instance` method that implements `call`, with valid arguments; `None`
/// for `fmi2FreeInstance`, which only the C layer implements.
fn invoke(
    inst: &mut Instance<Osc>,
    call: Call,
    saved: &SavedState<Osc>,
    bytes: &[u8],
) -> Option<Status> {
    fn st<T>(r: Result<T, Status>) -> Status {
        r.map_or_else(|s| s, |_| Status::Ok)
    }
    let t = inst.time();
    Some(match call {
        Call::SetDebugLogging => inst.set_debug_logging(true, &["logModel".to_owned()]),
        Call::FreeInstance => return None,
        Call::SetupExperiment => inst.setup_experiment(Some(1e-6), 0.0, Some(STOP)),
        Call::EnterInitializationMode => inst.enter_initialization_mode(),
        Call::ExitInitializationMode => inst.exit_initialization_mode(),
        Call::Terminate => inst.terminate(),
        Call::Reset => inst.reset(),
        Call::GetReal => inst.get_real(&[VR_X, VR_K], &mut [0.0; 2]),
        Call::GetInteger => inst.get_integer(&[VR_N_SUB], &mut [0]),
        Call::GetBoolean => inst.get_boolean(&[VR_INPUT_ENABLED], &mut [false]),
        Call::GetString => st(inst.get_string(&[VR_LABEL])),
        // The input u is settable wherever fmi2SetReal is allowed.
        Call::SetReal => inst.set_real(&[VR_U], &[0.5]),
        // The Integer/Boolean/String variables are fixed parameters, settable only before
        // initialization ends: empty lists keep the status about the call sequence alone.
        Call::SetInteger => inst.set_integer(&[], &[]),
        Call::SetBoolean => inst.set_boolean(&[], &[]),
        Call::SetString => inst.set_string(&[], &[]),
        Call::GetFMUstate => st(inst.get_fmu_state()),
        Call::SetFMUstate => inst.set_fmu_state(saved),
        Call::FreeFMUstate => {
            if inst.admit_state_call(call) {
                Status::Ok
            } else {
                Status::Error
            }
        }
        Call::SerializedFMUstateSize | Call::SerializeFMUstate => {
            if inst.admit_state_call(call) {
                st(inst.serialize_state(saved))
            } else {
                Status::Error
            }
        }
        Call::DeSerializeFMUstate => {
            if inst.admit_state_call(call) {
                st(inst.deserialize_state(bytes))
            } else {
                Status::Error
            }
        }
        Call::GetDirectionalDerivative => {
            inst.get_directional_derivative(&[VR_DER_V], &[VR_X], &[1.0], &mut [0.0])
        }
        Call::EnterEventMode => inst.enter_event_mode(),
        Call::NewDiscreteStates => st(inst.new_discrete_states()),
        Call::EnterContinuousTimeMode => inst.enter_continuous_time_mode(),
        Call::CompletedIntegratorStep => st(inst.completed_integrator_step()),
        Call::SetTime => inst.set_time(t),
        Call::SetContinuousStates => inst.set_continuous_states(&[START_X, 0.0]),
        Call::GetEventIndicators => inst.get_event_indicators(&mut [0.0]),
        Call::GetContinuousStates => inst.get_continuous_states(&mut [0.0; 2]),
        Call::GetDerivatives => inst.get_derivatives(&mut [0.0; 2]),
        Call::GetNominalsOfContinuousStates => inst.get_nominals(&mut [0.0; 2]),
        Call::SetRealInputDerivatives => inst.set_real_input_derivatives(),
        Call::GetRealOutputDerivatives => inst.get_real_output_derivatives(),
        Call::DoStep => inst.do_step(t, H),
        Call::CancelStep => inst.cancel_step(),
        Call::GetStatus => st(inst.get_status(StatusKind::DoStepStatus)),
        Call::GetRealStatus => st(inst.get_real_status(StatusKind::LastSuccessfulTime)),
        Call::GetIntegerStatus => st(inst.get_integer_status(StatusKind::DoStepStatus)),
        Call::GetBooleanStatus => st(inst.get_boolean_status(StatusKind::Terminated)),
        Call::GetStringStatus => st(inst.get_string_status(StatusKind::PendingStatus)),
    })
}

/// What an allowed call returns: OK, except the functions this layer never provides.
fn allowed_status(call: Call) -> Status {
    match call {
        Call::SetRealInputDerivatives
        | Call::GetRealOutputDerivatives
        | Call::GetIntegerStatus
        | Call::GetStringStatus => Status::Error,
        _ => Status::Ok,
    }
}

/// The state after an allowed call.
fn state_after(call: Call, before: MachineState, kind: FmuKind) -> MachineState {
    use MachineState::*;
    match call {
        Call::EnterInitializationMode => InitializationMode,
        Call::ExitInitializationMode => match kind {
            FmuKind::ModelExchange => EventMode,
            FmuKind::CoSimulation => StepComplete,
        },
        Call::Terminate => Terminated,
        Call::Reset => Instantiated,
        Call::EnterEventMode => EventMode,
        Call::EnterContinuousTimeMode => ContinuousTimeMode,
        Call::DoStep => StepComplete,
        _ => before,
    }
}

#[test]
fn every_call_in_every_reachable_state_follows_the_standard() {
    let mut checked = 0;
    for kind in [FmuKind::CoSimulation, FmuKind::ModelExchange] {
        for state in kind_states(kind) {
            for call in ALL_CALLS {
                let (mut inst, seen) = drive(kind, state);
                // A state of this very instance, so restoring it keeps the state.
                let saved = match inst.get_fmu_state() {
                    Ok(s) => *s,
                    Err(_) => *drive(kind, MachineState::Instantiated)
                        .0
                        .get_fmu_state()
                        .expect("a state to restore"),
                };
                let bytes = inst.serialize_state(&saved).expect("serializable");
                let model_before = inst.model().clone();
                let time_before = inst.time();
                let n = seen.len();

                let Some(status) = invoke(&mut inst, call, &saved, &bytes) else {
                    continue;
                };
                checked += 1;

                let interface_ok = standard_interface(call).is_none_or(|k| k == kind);
                let standard_ok = interface_ok && standard_states(call).contains(&state);
                let layer_ok = (call.is_model_exchange_only() && kind == FmuKind::ModelExchange)
                    || (call.is_co_simulation_only() && kind == FmuKind::CoSimulation)
                    || (!call.is_model_exchange_only() && !call.is_co_simulation_only());
                let layer_ok = layer_ok && call.allowed_in(state);
                let ctx = format!("{} in {} ({})", call.name(), state.name(), kind.name());
                assert_eq!(layer_ok, standard_ok, "masks vs standard: {ctx}");

                let new = seen.since(n);
                if standard_ok {
                    assert_eq!(status, allowed_status(call), "{ctx}: {new:?}");
                    assert_eq!(
                        inst.machine_state(),
                        state_after(call, state, kind),
                        "{ctx}"
                    );
                    assert!(
                        new.iter().all(|m| !m.text.contains("illegal call sequence")
                            && !m.text.contains("not available")),
                        "{ctx}: {new:?}"
                    );
                    if status == Status::Error {
                        // A refusal of an allowed but unprovided function still explains itself.
                        assert_eq!(new.len(), 1, "{ctx}: {new:?}");
                        assert!(new[0].text.contains(call.name()), "{ctx}: {new:?}");
                    }
                } else {
                    assert_eq!(status, Status::Error, "{ctx}");
                    assert_eq!(inst.machine_state(), state, "{ctx}: state changed");
                    assert_eq!(inst.model(), &model_before, "{ctx}: model changed");
                    assert_eq!(inst.time().to_bits(), time_before.to_bits(), "{ctx}");
                    assert_eq!(new.len(), 1, "{ctx}: exactly one message: {new:?}");
                    let msg = &new[0];
                    assert_eq!(msg.status, Status::Error, "{ctx}");
                    assert_eq!(msg.category, "logStatusError", "{ctx}");
                    assert_eq!(msg.instance, "osc1", "{ctx}");
                    assert!(msg.text.contains(call.name()), "{ctx}: {}", msg.text);
                    if interface_ok {
                        assert!(
                            msg.text.contains("illegal call sequence"),
                            "{ctx}: {}",
                            msg.text
                        );
                        assert!(msg.text.contains(state.name()), "{ctx}: {}", msg.text);
                    } else {
                        assert!(msg.text.contains("not available"), "{ctx}: {}", msg.text);
                        assert!(msg.text.contains(kind.name()), "{ctx}: {}", msg.text);
                    }
                }
            }
        }
    }
    assert_eq!(checked, 2 * 7 * 40);
}

#[test]
fn a_fatal_instance_refuses_even_reset_and_state_restore() {
    let (mut inst, seen) = drive(FmuKind::CoSimulation, MachineState::Fatal);
    let fatal = seen.all();
    assert_eq!(fatal.len(), 1);
    assert_eq!(fatal[0].status, Status::Fatal);
    assert_eq!(fatal[0].category, "logStatusFatal");
    assert!(fatal[0].text.contains("simulated panic"), "{fatal:?}");
    let saved = drive(FmuKind::CoSimulation, MachineState::StepComplete)
        .0
        .get_fmu_state()
        .expect("donor state");
    assert_eq!(inst.reset(), Status::Error);
    assert_eq!(inst.set_fmu_state(&saved), Status::Error);
    assert_eq!(inst.machine_state(), MachineState::Fatal);
}

// ---------------------------------------------------------------------------------------------
// fmi2Instantiate
// ---------------------------------------------------------------------------------------------

fn try_instantiate<M: Fmi2Model>(
    name: &str,
    kind: FmuKind,
    guid: &str,
) -> (Result<Instance<M>, InstantiateError>, Seen) {
    let (log, seen) = capturing_logger(name, M::LOG_CATEGORIES);
    (
        Instance::<M>::instantiate(info(name, kind), guid, log),
        seen,
    )
}

#[test]
fn instantiate_refuses_a_wrong_guid() {
    let (result, seen) = try_instantiate::<Osc>("osc", FmuKind::CoSimulation, "{not-the-guid}");
    let err = result.expect_err("wrong GUID");
    assert!(err.0.contains("{not-the-guid}"), "{err}");
    assert!(err.0.contains(OSC_GUID), "{err}");
    let log = seen.all();
    assert_eq!(log.len(), 1);
    assert_eq!(log[0].status, Status::Error);
    assert!(log[0].text.starts_with("fmi2Instantiate"), "{log:?}");
    assert!(log[0].text.contains("GUID"), "{log:?}");
    // The GUID check is exact: no trimming, no case folding.
    let upper = OSC_GUID.to_uppercase();
    assert!(
        try_instantiate::<Osc>("osc", FmuKind::CoSimulation, &upper)
            .0
            .is_err()
    );
    let spaced = format!(" {OSC_GUID}");
    assert!(
        try_instantiate::<Osc>("osc", FmuKind::CoSimulation, &spaced)
            .0
            .is_err()
    );
}

#[test]
fn instantiate_refuses_an_empty_instance_name() {
    let (result, seen) = try_instantiate::<Osc>("", FmuKind::ModelExchange, OSC_GUID);
    let err = result.expect_err("empty name");
    assert!(err.0.contains("instance name"), "{err}");
    let log = seen.all();
    assert_eq!(log.len(), 1);
    assert!(log[0].text.contains("fmi2Instantiate"), "{log:?}");
    assert!(log[0].text.contains("must not be empty"), "{log:?}");
}

#[test]
fn instantiate_refuses_an_unsupported_interface() {
    let (result, seen) = try_instantiate::<CsOnly>("cs", FmuKind::ModelExchange, CS_ONLY_GUID);
    let err = result.expect_err("no Model Exchange");
    assert!(err.0.contains("fmi2ModelExchange"), "{err}");
    let log = seen.all();
    assert_eq!(log.len(), 1);
    assert!(log[0].text.contains("fmi2Instantiate"), "{log:?}");
    assert!(log[0].text.contains("not supported by CsOnly"), "{log:?}");
    // The other interface works.
    let (result, _) = try_instantiate::<CsOnly>("cs", FmuKind::CoSimulation, CS_ONLY_GUID);
    let mut inst = result.expect("Co-Simulation is supported");
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    assert_eq!(inst.do_step(0.0, 0.5), Status::Ok);
    let mut out = [0.0];
    assert_eq!(inst.get_real(&[0], &mut out), Status::Ok);
    assert_eq!(out, [0.5]);
}

#[test]
fn instantiate_reports_a_model_that_refuses() {
    let (result, seen) =
        try_instantiate::<CsOnly>("refuse-me", FmuKind::CoSimulation, CS_ONLY_GUID);
    let err = result.expect_err("model refuses");
    assert!(err.0.contains("refuses to be instantiated"), "{err}");
    let log = seen.all();
    assert_eq!(log.len(), 1);
    assert!(log[0].text.contains("fmi2Instantiate"), "{log:?}");
    assert_eq!(log[0].instance, "refuse-me");
}

#[test]
fn instantiation_starts_at_the_start_values_and_the_table_is_sound() {
    assert_eq!(Osc::variables().problems(), Vec::<String>::new());
    assert_eq!(CsOnly::variables().problems(), Vec::<String>::new());
    let (mut inst, seen) = drive(FmuKind::CoSimulation, MachineState::InitializationMode);
    assert_eq!(
        reals(&mut inst, &[VR_X, VR_V, VR_K, VR_D, VR_U, VR_X_MAX]),
        [START_X, 0.0, START_K, START_D, 0.0, START_X_MAX]
    );
    let mut n = [0];
    ok(inst.get_integer(&[VR_N_SUB], &mut n), "n_sub");
    assert_eq!(n, [START_N_SUB]);
    let mut b = [false];
    ok(
        inst.get_boolean(&[VR_INPUT_ENABLED], &mut b),
        "input_enabled",
    );
    assert_eq!(b, [true]);
    let label = inst.get_string(&[VR_LABEL, VR_LABEL]).expect("label");
    assert_eq!(label.len(), 2);
    assert_eq!(label[0].to_str().expect("UTF-8"), START_LABEL);
    // Nothing was logged on the way: every call was legal.
    assert_eq!(seen.all(), vec![]);
}

// ---------------------------------------------------------------------------------------------
// Settability (FMI 2.0 section 2.2.7)
// ---------------------------------------------------------------------------------------------

/// Asserts that setting Real `vr` to `value` is refused with a message naming the variable,
/// and that the variable keeps its value.
fn assert_set_real_refused(inst: &mut Instance<Osc>, seen: &Seen, vr: u32, value: f64) {
    let name = Osc::variables()
        .find(VarType::Real, vr)
        .expect("known vr")
        .name;
    let before = inst.model().clone();
    let n = seen.len();
    assert_eq!(inst.set_real(&[vr], &[value]), Status::Error, "{name}");
    assert_eq!(inst.model(), &before, "{name} was applied");
    let texts = seen.texts_since(n);
    assert_eq!(texts.len(), 1, "{texts:?}");
    assert!(texts[0].contains("fmi2SetReal"), "{texts:?}");
    assert!(texts[0].contains(name), "{texts:?}");
}

#[test]
fn a_fixed_parameter_is_settable_until_initialization_ends() {
    let (mut inst, seen) = new_osc(FmuKind::CoSimulation);
    ok(inst.set_real(&[VR_K], &[9.0]), "k in instantiated");
    ok(inst.setup_experiment(None, 0.0, Some(STOP)), "setup");
    ok(inst.enter_initialization_mode(), "enter init");
    ok(inst.set_real(&[VR_K], &[16.0]), "k in initialization mode");
    assert_eq!(real(&mut inst, VR_K), 16.0);
    ok(inst.exit_initialization_mode(), "exit init");
    assert_eq!(real(&mut inst, VR_OMEGA), 4.0, "omega = sqrt(k) at exit");
    let n = seen.len();
    assert_set_real_refused(&mut inst, &seen, VR_K, 1.0);
    let text = &seen.texts_since(n)[0];
    assert!(text.contains("stepComplete"), "{text}");
    assert!(text.contains("fixed"), "{text}");
    assert_eq!(real(&mut inst, VR_K), 16.0);
    // Model Exchange: not in event mode nor in continuous-time mode either.
    let (mut me, seen) = drive(FmuKind::ModelExchange, MachineState::EventMode);
    assert_set_real_refused(&mut me, &seen, VR_K, 1.0);
    ok(me.enter_continuous_time_mode(), "CT");
    assert_set_real_refused(&mut me, &seen, VR_K, 1.0);
}

#[test]
fn a_tunable_parameter_is_settable_between_steps_but_not_in_continuous_time_mode() {
    let (mut inst, seen) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    ok(inst.set_real(&[VR_D], &[2.5]), "d in stepComplete");
    assert_eq!(real(&mut inst, VR_D), 2.5);
    assert_eq!(inst.model().d, 2.5);
    // The new damping is used by the next step.
    let t = inst.time();
    ok(inst.do_step(t, H), "step with the new d");
    assert_eq!(seen.all(), vec![]);

    let (mut me, seen) = drive(FmuKind::ModelExchange, MachineState::EventMode);
    ok(me.set_real(&[VR_D], &[3.0]), "d in event mode");
    ok(me.enter_continuous_time_mode(), "CT");
    let n = seen.len();
    assert_set_real_refused(&mut me, &seen, VR_D, 1.0);
    let text = &seen.texts_since(n)[0];
    assert!(text.contains("continuousTimeMode"), "{text}");
    assert!(text.contains("only continuous inputs"), "{text}");
}

#[test]
fn outputs_calculated_parameters_derivatives_and_time_are_never_settable() {
    let cases = [
        (FmuKind::CoSimulation, MachineState::Instantiated),
        (FmuKind::CoSimulation, MachineState::InitializationMode),
        (FmuKind::CoSimulation, MachineState::StepComplete),
        (FmuKind::ModelExchange, MachineState::EventMode),
        (FmuKind::ModelExchange, MachineState::ContinuousTimeMode),
    ];
    for (kind, state) in cases {
        let (mut inst, seen) = drive(kind, state);
        for vr in [VR_Y, VR_OMEGA, VR_DER_X, VR_DER_V, VR_TIME] {
            assert_set_real_refused(&mut inst, &seen, vr, 0.5);
        }
        assert_eq!(inst.machine_state(), state);
    }
}

#[test]
fn initial_exact_states_are_settable_only_before_initialization_ends() {
    let (mut inst, seen) = new_osc(FmuKind::CoSimulation);
    ok(
        inst.set_real(&[VR_X, VR_V], &[0.25, -0.5]),
        "x, v in instantiated",
    );
    ok(inst.setup_experiment(None, 0.0, Some(STOP)), "setup");
    ok(inst.enter_initialization_mode(), "enter init");
    ok(inst.set_real(&[VR_X], &[0.5]), "x in initialization mode");
    ok(inst.exit_initialization_mode(), "exit");
    assert_eq!(reals(&mut inst, &[VR_X, VR_V]), [0.5, -0.5]);
    assert_set_real_refused(&mut inst, &seen, VR_X, 0.0);
}

#[test]
fn a_continuous_input_is_settable_in_every_setting_state() {
    let cases = [
        (FmuKind::CoSimulation, MachineState::Instantiated),
        (FmuKind::CoSimulation, MachineState::InitializationMode),
        (FmuKind::CoSimulation, MachineState::StepComplete),
        (FmuKind::ModelExchange, MachineState::EventMode),
        (FmuKind::ModelExchange, MachineState::ContinuousTimeMode),
    ];
    for (kind, state) in cases {
        let (mut inst, seen) = drive(kind, state);
        ok(inst.set_real(&[VR_U], &[-2.0]), &format!("u in {state:?}"));
        assert_eq!(inst.model().u, -2.0);
        assert_eq!(inst.machine_state(), state);
        assert_eq!(seen.all(), vec![], "{state:?}");
    }
    // A discrete input only in those states but continuous-time mode.
    for (kind, state) in cases {
        let (mut inst, seen) = drive(kind, state);
        if state == MachineState::ContinuousTimeMode {
            let n = seen.len();
            assert_set_real_refused(&mut inst, &seen, VR_U_DISCRETE, 1.0);
            assert!(seen.texts_since(n)[0].contains("only continuous inputs"));
        } else {
            ok(
                inst.set_real(&[VR_U_DISCRETE], &[1.0]),
                &format!("mode_cmd in {state:?}"),
            );
            assert_eq!(inst.model().mode_cmd, 1.0);
        }
    }
    // In continuous-time mode the input acts on the derivatives at once.
    let (mut me, _) = drive(FmuKind::ModelExchange, MachineState::ContinuousTimeMode);
    ok(me.set_real(&[VR_U], &[3.0]), "u");
    let mut dx = [0.0; 2];
    ok(me.get_derivatives(&mut dx), "derivatives");
    assert_eq!(dx, [0.0, -START_K * START_X + 3.0]);
}

#[test]
fn non_finite_and_out_of_bounds_values_are_refused_and_nothing_of_the_batch_is_applied() {
    let (mut inst, seen) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    let before = inst.model().clone();
    let bad_batches: [(&[u32], &[f64]); 7] = [
        (&[VR_U, VR_D], &[5.0, f64::NAN]),
        (&[VR_U, VR_D], &[5.0, f64::INFINITY]),
        (&[VR_D, VR_U], &[1.0, f64::NEG_INFINITY]),
        (&[VR_U, VR_D], &[10.5, 1.0]),
        (&[VR_D, VR_U], &[1.0, -10.000001]),
        (&[VR_D, VR_U], &[-0.1, 1.0]),
        (&[VR_U, VR_D, VR_U], &[1.0, 2.0, f64::NAN]),
    ];
    for (vrs, values) in bad_batches {
        let n = seen.len();
        assert_eq!(inst.set_real(vrs, values), Status::Error, "{values:?}");
        assert_eq!(inst.model(), &before, "{values:?} partly applied");
        let texts = seen.texts_since(n);
        assert_eq!(texts.len(), 1);
        assert!(texts[0].contains("nothing was set"), "{texts:?}");
    }
    assert_eq!(
        inst.machine_state(),
        MachineState::StepComplete,
        "a refusal is no error"
    );
    // The bounds themselves are inclusive.
    ok(inst.set_real(&[VR_U, VR_D], &[10.0, 0.0]), "at the bounds");
    ok(inst.set_real(&[VR_U], &[-10.0]), "at the lower bound");
    // A variable without bounds still needs a finite value (x before initialization).
    let (mut fresh, seen) = new_osc(FmuKind::CoSimulation);
    assert_set_real_refused(&mut fresh, &seen, VR_X, f64::NAN);
    ok(fresh.set_real(&[VR_X], &[-1e300]), "huge but finite");
}

#[test]
fn a_batch_with_one_unsettable_variable_applies_nothing() {
    let (mut inst, _) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    let before = inst.model().clone();
    assert_eq!(inst.set_real(&[VR_U, VR_K], &[1.0, 2.0]), Status::Error);
    assert_eq!(inst.model(), &before);
}

#[test]
fn unknown_value_references_are_refused_on_get_and_set() {
    let (mut inst, seen) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    let before = inst.model().clone();
    let mut values = [7.0, 7.0];
    let n = seen.len();
    assert_eq!(inst.get_real(&[VR_X, 99], &mut values), Status::Error);
    assert_eq!(values, [7.0, 7.0], "nothing is written for a refused get");
    assert!(seen.texts_since(n)[0].contains("value reference 99"));
    assert_eq!(inst.get_real(&[u32::MAX], &mut [0.0]), Status::Error);
    assert_eq!(inst.set_real(&[VR_U, 99], &[1.0, 1.0]), Status::Error);
    // Value references are per type: Real 4 (k) is no Integer, Integer 0 is no Real... 0 is x.
    assert_eq!(inst.get_integer(&[VR_K], &mut [0]), Status::Error);
    assert_eq!(inst.set_integer(&[1], &[5]), Status::Error);
    assert_eq!(inst.get_boolean(&[1], &mut [false]), Status::Error);
    assert_eq!(inst.set_boolean(&[1], &[false]), Status::Error);
    assert_eq!(inst.get_string(&[1]).map(|s| s.len()), Err(Status::Error));
    assert_eq!(inst.set_string(&[1], &["x".into()]), Status::Error);
    assert_eq!(
        inst.get_directional_derivative(&[99], &[VR_X], &[1.0], &mut [0.0]),
        Status::Error
    );
    assert_eq!(
        inst.get_directional_derivative(&[VR_DER_V], &[99], &[1.0], &mut [0.0]),
        Status::Error
    );
    assert_eq!(inst.model(), &before);
    assert_eq!(inst.machine_state(), MachineState::StepComplete);
}

#[test]
fn integer_parameters_are_checked_against_their_bounds() {
    let (mut inst, seen) = new_osc(FmuKind::CoSimulation);
    for bad in [0, -1, 1001, i32::MIN, i32::MAX] {
        let n = seen.len();
        assert_eq!(
            inst.set_integer(&[VR_N_SUB], &[bad]),
            Status::Error,
            "{bad}"
        );
        assert_eq!(inst.model().n_sub, START_N_SUB);
        let texts = seen.texts_since(n);
        assert!(texts[0].contains("fmi2SetInteger"), "{texts:?}");
        assert!(texts[0].contains("n_sub"), "{texts:?}");
    }
    ok(inst.set_integer(&[VR_N_SUB], &[1]), "lower bound");
    ok(inst.set_integer(&[VR_N_SUB], &[1000]), "upper bound");
    assert_eq!(inst.model().n_sub, 1000);
    initialize(&mut inst);
    assert_eq!(inst.set_integer(&[VR_N_SUB], &[5]), Status::Error, "fixed");
    assert_eq!(inst.model().n_sub, 1000);
    let mut n = [0];
    ok(inst.get_integer(&[VR_N_SUB], &mut n), "get");
    assert_eq!(n, [1000]);
}

#[test]
fn boolean_and_string_parameters_follow_the_same_rules() {
    let (mut inst, _) = new_osc(FmuKind::CoSimulation);
    ok(inst.set_boolean(&[VR_INPUT_ENABLED], &[false]), "bool");
    ok(inst.set_string(&[VR_LABEL], &["spring".into()]), "string");
    initialize(&mut inst);
    assert_eq!(
        inst.set_boolean(&[VR_INPUT_ENABLED], &[true]),
        Status::Error
    );
    assert_eq!(
        inst.set_string(&[VR_LABEL], &["other".into()]),
        Status::Error
    );
    let mut b = [true];
    ok(inst.get_boolean(&[VR_INPUT_ENABLED], &mut b), "get bool");
    assert_eq!(b, [false]);
    let s = inst.get_string(&[VR_LABEL]).expect("get string");
    assert_eq!(s[0].to_str().expect("UTF-8"), "spring");
}

#[test]
fn mismatched_lengths_of_value_references_and_values_are_refused() {
    // The C interface passes one length for both arrays; the safe one must not let a short
    // value slice skip the value checks or reach the model.
    let (mut inst, seen) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    let before = inst.model().clone();
    assert_eq!(inst.set_real(&[VR_U, VR_D], &[1.0]), Status::Error);
    assert_eq!(inst.set_real(&[VR_U], &[1.0, 2.0]), Status::Error);
    assert_eq!(inst.get_real(&[VR_X, VR_V], &mut [0.0]), Status::Error);
    assert_eq!(inst.get_integer(&[VR_N_SUB], &mut []), Status::Error);
    assert_eq!(
        inst.get_boolean(&[VR_INPUT_ENABLED], &mut []),
        Status::Error
    );
    assert_eq!(inst.set_string(&[], &["x".into()]), Status::Error);
    assert_eq!(
        inst.get_directional_derivative(&[VR_DER_V], &[VR_X, VR_V], &[1.0], &mut [0.0]),
        Status::Error
    );
    assert_eq!(
        inst.get_directional_derivative(&[VR_DER_V], &[VR_X], &[1.0], &mut []),
        Status::Error
    );
    assert_eq!(inst.model(), &before);
    assert_eq!(inst.machine_state(), MachineState::StepComplete);
    assert!(seen.all().iter().all(|m| m.status == Status::Error));
    // Before initialization ends too (where fixed parameters are settable).
    let (mut fresh, _) = new_osc(FmuKind::CoSimulation);
    assert_eq!(fresh.set_integer(&[VR_N_SUB], &[]), Status::Error);
    assert_eq!(fresh.set_boolean(&[VR_INPUT_ENABLED], &[]), Status::Error);
    assert_eq!(fresh.model().n_sub, START_N_SUB);
}

#[test]
fn model_exchange_state_vectors_must_have_the_model_length_and_be_finite() {
    let (mut me, _) = drive(FmuKind::ModelExchange, MachineState::ContinuousTimeMode);
    let before = me.model().clone();
    assert_eq!(me.set_continuous_states(&[1.0]), Status::Error);
    assert_eq!(me.set_continuous_states(&[1.0, 2.0, 3.0]), Status::Error);
    assert_eq!(me.set_continuous_states(&[0.5, f64::NAN]), Status::Error);
    assert_eq!(me.get_continuous_states(&mut [0.0; 3]), Status::Error);
    assert_eq!(me.get_derivatives(&mut [0.0; 1]), Status::Error);
    assert_eq!(me.get_nominals(&mut []), Status::Error);
    assert_eq!(me.get_event_indicators(&mut [0.0; 2]), Status::Error);
    assert_eq!(me.set_time(f64::NAN), Status::Error);
    assert_eq!(me.model(), &before);
    ok(me.set_time(0.5), "time");
    ok(me.set_continuous_states(&[0.5, 2.0]), "states");
    let mut x = [0.0; 2];
    ok(me.get_continuous_states(&mut x), "get states");
    assert_eq!(x, [0.5, 2.0]);
    let mut dx = [0.0; 2];
    ok(me.get_derivatives(&mut dx), "derivatives");
    assert_eq!(dx, [2.0, -START_K * 0.5 - START_D * 2.0]);
    let mut z = [0.0];
    ok(me.get_event_indicators(&mut z), "event indicators");
    assert_eq!(z, [START_X_MAX - 0.5]);
    let mut nominal = [0.0; 2];
    ok(me.get_nominals(&mut nominal), "nominals");
    assert_eq!(nominal, [1.0, 1.0]);
    assert_eq!(me.model().time, 0.5);
    assert_eq!(me.time(), 0.5);
    let mut dd = [0.0; 2];
    ok(
        me.get_directional_derivative(&[VR_DER_X, VR_DER_V], &[VR_X, VR_V], &[1.0, 1.0], &mut dd),
        "directional derivative",
    );
    assert_eq!(dd, [1.0, -START_K - START_D]);
    assert_eq!(
        me.get_directional_derivative(&[VR_DER_V], &[VR_X], &[f64::NAN], &mut [0.0]),
        Status::Error
    );
    assert_eq!(me.completed_integrator_step(), Ok((false, false)));
    ok(me.enter_event_mode(), "event mode");
    assert_eq!(
        me.new_discrete_states(),
        Ok(fmi2_export::EventInfo::default())
    );
}

// ---------------------------------------------------------------------------------------------
// fmi2Reset
// ---------------------------------------------------------------------------------------------

#[test]
fn reset_restores_the_start_values_and_the_instantiated_state() {
    for kind in [FmuKind::CoSimulation, FmuKind::ModelExchange] {
        let (mut inst, _) = new_osc(kind);
        let fresh = inst.model().clone();
        ok(
            inst.set_real(&[VR_K, VR_X, VR_U], &[9.0, 0.5, 2.0]),
            "reals",
        );
        ok(inst.set_integer(&[VR_N_SUB], &[3]), "int");
        ok(inst.set_boolean(&[VR_INPUT_ENABLED], &[false]), "bool");
        ok(inst.set_string(&[VR_LABEL], &["changed".into()]), "string");
        ok(inst.setup_experiment(None, 1.5, Some(STOP)), "setup");
        ok(inst.enter_initialization_mode(), "enter");
        ok(inst.exit_initialization_mode(), "exit");
        if kind == FmuKind::CoSimulation {
            ok(inst.do_step(1.5, 0.25), "step");
            assert_eq!(inst.time(), 1.75);
        } else {
            ok(inst.enter_continuous_time_mode(), "CT");
            ok(inst.set_time(2.0), "time");
        }
        assert_ne!(inst.model(), &fresh);

        ok(inst.reset(), "reset");
        assert_eq!(inst.machine_state(), MachineState::Instantiated);
        assert_eq!(inst.model(), &fresh, "{kind:?}");
        assert_eq!(inst.time(), 0.0);
        // The call sequence starts over, and the getters see the start values.
        ok(inst.setup_experiment(None, 0.0, Some(STOP)), "setup again");
        ok(inst.enter_initialization_mode(), "enter again");
        assert_eq!(
            reals(&mut inst, &[VR_K, VR_X, VR_U]),
            [START_K, START_X, 0.0]
        );
        let s = inst.get_string(&[VR_LABEL]).expect("label");
        assert_eq!(s[0].to_str().expect("UTF-8"), START_LABEL);
        ok(inst.exit_initialization_mode(), "exit again");
    }
}

#[test]
fn reset_clears_the_step_status_of_a_failed_step() {
    let (mut inst, _) = drive(FmuKind::CoSimulation, MachineState::StepFailed);
    ok(inst.reset(), "reset from stepFailed");
    initialize(&mut inst);
    assert_eq!(inst.get_status(StatusKind::DoStepStatus), Ok(Status::Ok));
    assert_eq!(inst.get_boolean_status(StatusKind::Terminated), Ok(false));
    assert_eq!(
        inst.get_real_status(StatusKind::LastSuccessfulTime),
        Ok(0.0)
    );
}

// ---------------------------------------------------------------------------------------------
// FMU state
// ---------------------------------------------------------------------------------------------

/// Steps `n` times and returns every Real and the time after each step, as bits.
fn trajectory(inst: &mut Instance<Osc>, n: usize) -> Vec<Vec<u64>> {
    let all: Vec<u32> = (0..=VR_TIME).collect();
    (0..n)
        .map(|_| {
            let t = inst.time();
            ok(inst.do_step(t, 0.05), "step");
            let mut row = bits(&reals(inst, &all));
            row.push(inst.time().to_bits());
            row
        })
        .collect()
}

#[test]
fn get_step_set_step_is_bit_identical() {
    let (mut inst, _) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    ok(inst.set_real(&[VR_U, VR_D], &[0.3, 0.7]), "inputs");
    let saved = inst.get_fmu_state().expect("get state");
    let model_at_save = inst.model().clone();
    let first = trajectory(&mut inst, 40);
    // Change a tunable and an input, so restoring has something to undo.
    ok(inst.set_real(&[VR_U, VR_D], &[-3.0, 2.0]), "inputs");
    ok(inst.set_fmu_state(&saved), "set state");
    assert_eq!(inst.model(), &model_at_save);
    assert_eq!(inst.machine_state(), MachineState::StepComplete);
    let second = trajectory(&mut inst, 40);
    assert_eq!(first, second);
    // The saved state is not consumed: restore again.
    ok(inst.set_fmu_state(&saved), "set state twice");
    assert_eq!(trajectory(&mut inst, 40), first);
}

#[test]
fn overwriting_a_saved_state_takes_the_current_one() {
    let (mut inst, _) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    let mut saved = inst.get_fmu_state().expect("get state");
    trajectory(&mut inst, 5);
    let later = inst.model().clone();
    let later_time = inst.time();
    ok(inst.overwrite_fmu_state(&mut saved), "overwrite");
    trajectory(&mut inst, 5);
    ok(inst.set_fmu_state(&saved), "restore");
    assert_eq!(inst.model(), &later);
    assert_eq!(inst.time(), later_time);
}

#[test]
fn a_state_restores_the_time_the_step_status_and_leaves_error() {
    let (mut inst, _) = new_osc(FmuKind::CoSimulation);
    ok(
        inst.set_real(&[VR_X_MAX, VR_U], &[1.05, 10.0]),
        "setup discard",
    );
    initialize(&mut inst);
    let saved = inst.get_fmu_state().expect("state at t = 0");
    let t_fail = discard_soon(&mut inst);
    assert!(t_fail > 0.0);
    assert_eq!(inst.machine_state(), MachineState::StepFailed);
    ok(inst.set_fmu_state(&saved), "restore from stepFailed");
    assert_eq!(inst.machine_state(), MachineState::StepComplete);
    assert_eq!(inst.time(), 0.0);
    assert_eq!(inst.get_status(StatusKind::DoStepStatus), Ok(Status::Ok));
    assert_eq!(inst.get_boolean_status(StatusKind::Terminated), Ok(false));
    assert_eq!(
        inst.get_real_status(StatusKind::LastSuccessfulTime),
        Ok(0.0)
    );
    ok(inst.do_step(0.0, 0.01), "steps again");
    // From the error state too.
    let (mut broken, _) = drive(FmuKind::CoSimulation, MachineState::Error);
    ok(broken.set_fmu_state(&saved), "restore from error");
    assert_eq!(broken.machine_state(), MachineState::StepComplete);
    ok(broken.do_step(0.0, 0.01), "steps after the restore");
}

#[test]
fn serialized_states_round_trip_bit_exactly_into_another_instance() {
    let (mut a, _) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    ok(a.set_real(&[VR_U], &[0.123_456_789_012_345_67]), "input");
    trajectory(&mut a, 7);
    let saved = a.get_fmu_state().expect("get");
    let bytes = a.serialize_state(&saved).expect("serialize");
    assert_eq!(&bytes[..8], b"FMI2RSST");

    let (mut b, seen_b) = new_osc(FmuKind::CoSimulation);
    let restored = b.deserialize_state(&bytes).expect("deserialize");
    assert_eq!(
        b.serialize_state(&restored).expect("serialize again"),
        bytes,
        "serialize(deserialize(bytes)) == bytes"
    );
    ok(b.set_fmu_state(&restored), "set into another instance");
    assert_eq!(b.machine_state(), MachineState::StepComplete);
    assert_eq!(b.model(), a.model());
    assert_eq!(b.time().to_bits(), a.time().to_bits());
    assert_eq!(trajectory(&mut a, 30), trajectory(&mut b, 30));
    assert_eq!(seen_b.all(), vec![]);
}

#[test]
fn corrupted_truncated_and_foreign_serialized_states_are_refused() {
    let (mut inst, seen) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    let saved = inst.get_fmu_state().expect("get");
    let bytes = inst.serialize_state(&saved).expect("serialize");
    let guid_at = 16;
    let header = guid_at + OSC_GUID.len();
    assert_eq!(&bytes[guid_at..header], OSC_GUID.as_bytes());

    let mut bad_magic = bytes.clone();
    bad_magic[0] ^= 0x20;
    let mut bad_format = bytes.clone();
    bad_format[8] = bad_format[8].wrapping_add(1);
    let mut bad_guid = bytes.clone();
    bad_guid[guid_at + 3] ^= 0x01;
    let mut bad_guid_len = bytes.clone();
    bad_guid_len[12] = bad_guid_len[12].wrapping_add(1);
    // The serialized state of another FMU (another GUID).
    let (cs, _) = try_instantiate::<CsOnly>("cs", FmuKind::CoSimulation, CS_ONLY_GUID);
    let mut cs = cs.expect("cs");
    let other_state = cs.get_fmu_state().expect("cs state");
    let other = cs.serialize_state(&other_state).expect("cs bytes");

    // One byte of the body changed (the model's first value), and the same with the
    // checksum recomputed (a forged state: decodes, then the model's values are checked).
    let body_at = header + 8;
    let mut flipped = bytes.clone();
    flipped[body_at + 3] ^= 0x10;
    let mut longer = bytes.clone();
    longer.push(0);
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("empty", Vec::new(), "not a serialized FMU state"),
        ("7 bytes", bytes[..7].to_vec(), "not a serialized FMU state"),
        ("magic only", bytes[..8].to_vec(), "truncated"),
        ("no body", bytes[..header].to_vec(), "truncated"),
        ("header cut", bytes[..header - 1].to_vec(), "truncated"),
        (
            "one byte short",
            bytes[..bytes.len() - 1].to_vec(),
            "truncated",
        ),
        ("one byte more", longer, "trailing"),
        ("half", bytes[..bytes.len() / 2].to_vec(), "truncated"),
        ("bad magic", bad_magic, "not a serialized FMU state"),
        ("bad format", bad_format, "layout version"),
        ("bad GUID", bad_guid, "another FMU"),
        ("bad GUID length", bad_guid_len, "another FMU"),
        ("other FMU", other, "another FMU"),
        ("a body byte flipped", flipped, "checksum"),
    ];
    let before = inst.model().clone();
    for (what, data, why) in cases {
        let n = seen.len();
        assert!(inst.deserialize_state(&data).is_err(), "{what} accepted");
        let texts = seen.texts_since(n);
        assert_eq!(texts.len(), 1, "{what}: {texts:?}");
        assert!(
            texts[0].contains("fmi2DeSerializeFMUstate"),
            "{what}: {texts:?}"
        );
        assert!(texts[0].contains(why), "{what}: {texts:?}");
    }
    assert_eq!(inst.model(), &before);
    assert_eq!(inst.machine_state(), MachineState::StepComplete);
    // And the intact bytes still work.
    assert!(inst.deserialize_state(&bytes).is_ok());
}

#[test]
fn a_state_of_the_other_interface_is_refused() {
    // One FMU, one GUID, two interfaces: an ME state (event mode) makes no sense in a CS
    // instance (and a CS state in stepComplete none in an ME instance).
    let (mut me, _) = drive(FmuKind::ModelExchange, MachineState::EventMode);
    let me_state = me.get_fmu_state().expect("ME state");
    let me_bytes = me.serialize_state(&me_state).expect("ME bytes");
    let (mut cs, seen) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    let cs_state = cs.get_fmu_state().expect("CS state");
    let before = cs.model().clone();
    let n = seen.len();
    assert_eq!(cs.set_fmu_state(&me_state), Status::Error);
    assert_eq!(cs.machine_state(), MachineState::StepComplete);
    assert_eq!(cs.model(), &before);
    let texts = seen.texts_since(n);
    assert!(texts[0].contains("fmi2SetFMUstate"), "{texts:?}");
    assert!(texts[0].contains("eventMode"), "{texts:?}");
    let via_bytes = cs
        .deserialize_state(&me_bytes)
        .expect("same GUID, same format");
    assert_eq!(cs.set_fmu_state(&via_bytes), Status::Error);
    assert_eq!(me.set_fmu_state(&cs_state), Status::Error);
    assert_eq!(me.machine_state(), MachineState::EventMode);
    // A state that claims the fatal state (crafted: the machine state follows the model in
    // the bincode body) deserializes but is never restored.
    let model_len = bincode::serialize(cs.model()).expect("bincode").len();
    let cs_bytes = cs.serialize_state(&cs_state).expect("CS bytes");
    let at = 16 + OSC_GUID.len() + 8 + model_len;
    // A forged blob: changed, then its checksum recomputed.
    let reseal = |mut b: Vec<u8>| {
        let n = b.len() - 8;
        let sum = fmi2_export::state_blob::fnv1a(&b[..n]);
        b[n..].copy_from_slice(&sum.to_le_bytes());
        b
    };
    let machine = |b: &[u8]| u32::from_le_bytes(b[at..at + 4].try_into().expect("4 bytes"));
    assert_eq!(
        machine(&cs_bytes),
        MachineState::StepComplete as u32,
        "layout"
    );
    let mut fatal = cs_bytes.clone();
    fatal[at..at + 4].copy_from_slice(&(MachineState::Fatal as u32).to_le_bytes());
    let fatal = cs
        .deserialize_state(&reseal(fatal))
        .expect("a valid encoding");
    let n = seen.len();
    assert_eq!(cs.set_fmu_state(&fatal), Status::Error);
    assert!(seen.texts_since(n)[0].contains("fatal"));
    assert_eq!(cs.machine_state(), MachineState::StepComplete);
    let mut nonsense = cs_bytes;
    nonsense[at..at + 4].copy_from_slice(&99u32.to_le_bytes());
    assert!(
        cs.deserialize_state(&reseal(nonsense)).is_err(),
        "no such machine state"
    );
    // States common to both machines remain exchangeable.
    let (mut init, _) = drive(FmuKind::ModelExchange, MachineState::InitializationMode);
    let init_state = init.get_fmu_state().expect("init state");
    let (mut cs2, _) = new_osc(FmuKind::CoSimulation);
    ok(
        cs2.set_fmu_state(&init_state),
        "initializationMode is in both",
    );
}

// ---------------------------------------------------------------------------------------------
// fmi2DoStep
// ---------------------------------------------------------------------------------------------

#[test]
fn do_step_refuses_bad_communication_points_and_step_sizes_without_changing_anything() {
    let (mut inst, seen) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    let t = inst.time();
    assert_eq!(t, H);
    let before = inst.model().clone();
    let cases: [(f64, f64, &str); 10] = [
        (t + 1e-3, H, "differs from the FMU's time"),
        (t - 1e-3, H, "differs from the FMU's time"),
        (0.0, H, "differs from the FMU's time"),
        (f64::NAN, H, "differs from the FMU's time"),
        (f64::INFINITY, H, "differs from the FMU's time"),
        (t, 0.0, "must be positive"),
        (t, -H, "must be positive"),
        (t, f64::NAN, "must be positive"),
        (t, f64::INFINITY, "must be positive"),
        (t, STOP, "beyond the stop time"),
    ];
    for (ct, h, why) in cases {
        let n = seen.len();
        assert_eq!(inst.do_step(ct, h), Status::Error, "t = {ct}, h = {h}");
        assert_eq!(
            inst.machine_state(),
            MachineState::StepComplete,
            "t = {ct}, h = {h}"
        );
        assert_eq!(inst.model(), &before, "t = {ct}, h = {h}");
        assert_eq!(inst.time(), t);
        let texts = seen.texts_since(n);
        assert_eq!(texts.len(), 1);
        assert!(texts[0].contains("fmi2DoStep"), "{texts:?}");
        assert!(texts[0].contains(why), "t = {ct}, h = {h}: {texts:?}");
    }
    assert_eq!(inst.get_status(StatusKind::DoStepStatus), Ok(Status::Ok));
    assert_eq!(inst.get_real_status(StatusKind::LastSuccessfulTime), Ok(t));
    // A communication point within the relative tolerance is accepted.
    ok(inst.do_step(t * (1.0 + 1e-12), H), "within tolerance");
    assert_eq!(inst.time(), t * (1.0 + 1e-12) + H);

    // Steps may end at the stop time (up to rounding: 0.1 + 0.1 + 0.1 > 0.3), not after it.
    let (mut inst, _) = new_osc(FmuKind::CoSimulation);
    ok(inst.setup_experiment(None, 0.0, Some(0.3)), "stop at 0.3");
    ok(inst.enter_initialization_mode(), "enter");
    ok(inst.exit_initialization_mode(), "exit");
    for _ in 0..3 {
        step_once_by(&mut inst, 0.1);
    }
    assert!((inst.time() - 0.3).abs() < 1e-15);
    let t = inst.time();
    assert_eq!(inst.do_step(t, 1e-6), Status::Error, "past the stop time");
    assert_eq!(inst.time(), t);
}

fn step_once_by(inst: &mut Instance<Osc>, h: f64) {
    let t = inst.time();
    ok(inst.do_step(t, h), &format!("step from {t} by {h}"));
}

#[test]
fn do_step_without_stop_time_accepts_any_step() {
    let (mut inst, _) = new_osc(FmuKind::CoSimulation);
    ok(inst.set_real(&[VR_X_MAX], &[1000.0]), "no discard");
    ok(
        inst.set_integer(&[VR_N_SUB], &[1000]),
        "a stable substep for a long step",
    );
    ok(inst.setup_experiment(None, 100.0, None), "no stop");
    ok(inst.enter_initialization_mode(), "enter");
    ok(inst.exit_initialization_mode(), "exit");
    assert_eq!(inst.time(), 100.0);
    assert_eq!(inst.do_step(0.0, 1.0), Status::Error, "the time is 100");
    ok(inst.do_step(100.0, 50.0), "long step");
    assert_eq!(inst.time(), 150.0);
    assert_eq!(inst.model().time, 150.0);
}

#[test]
fn setup_experiment_refuses_nonsense() {
    let (mut inst, seen) = new_osc(FmuKind::CoSimulation);
    for (tol, start, stop) in [
        (None, f64::NAN, None),
        (None, f64::INFINITY, None),
        (None, f64::NEG_INFINITY, Some(0.0)),
        (None, 1.0, Some(0.5)),
        (None, 0.0, Some(f64::INFINITY)),
        (Some(0.0), 0.0, None),
        (Some(-1e-6), 0.0, None),
        (Some(f64::NAN), 0.0, None),
    ] {
        assert_eq!(inst.setup_experiment(tol, start, stop), Status::Error);
        assert_eq!(inst.machine_state(), MachineState::Instantiated);
        assert_eq!(inst.time(), 0.0);
    }
    assert_eq!(seen.len(), 8);
    ok(
        inst.setup_experiment(Some(1e-4), 2.0, Some(2.0)),
        "start = stop",
    );
}

#[test]
fn a_discarded_step_keeps_the_state_before_it_and_asks_to_terminate() {
    let (mut inst, seen) = new_osc(FmuKind::CoSimulation);
    ok(
        inst.set_real(&[VR_X_MAX, VR_U], &[1.05, 10.0]),
        "discard setup",
    );
    initialize(&mut inst);
    assert_eq!(inst.get_boolean_status(StatusKind::Terminated), Ok(false));
    // Step until just before the discard, remembering the state then.
    let mut t_fail = 0.0;
    let mut before = inst.model().clone();
    for _ in 0..1000 {
        t_fail = inst.time();
        before = inst.model().clone();
        let n = seen.len();
        match inst.do_step(t_fail, 0.1) {
            Status::Ok => continue,
            Status::Discard => {
                let log = seen.since(n);
                assert_eq!(log.len(), 1, "{log:?}");
                assert_eq!(log[0].status, Status::Discard);
                assert_eq!(log[0].category, "logStatusDiscard");
                assert!(log[0].text.contains("fmi2DoStep"), "{log:?}");
                assert!(log[0].text.contains("exceed x_max"), "{log:?}");
                break;
            }
            other => panic!("{other:?}"),
        }
    }
    assert!(t_fail > 0.0, "at least one step succeeded");
    assert_eq!(inst.machine_state(), MachineState::StepFailed);
    assert_eq!(
        inst.model(),
        &before,
        "the model is as before the failed step"
    );
    assert_eq!(inst.time(), t_fail);
    assert_eq!(
        inst.get_status(StatusKind::DoStepStatus),
        Ok(Status::Discard)
    );
    assert_eq!(inst.get_boolean_status(StatusKind::Terminated), Ok(true));
    assert_eq!(
        inst.get_real_status(StatusKind::LastSuccessfulTime),
        Ok(t_fail)
    );
    assert_eq!(
        inst.get_real_status(StatusKind::DoStepStatus),
        Err(Status::Error)
    );
    assert_eq!(
        inst.get_boolean_status(StatusKind::DoStepStatus),
        Err(Status::Error)
    );
    assert_eq!(inst.get_status(StatusKind::Terminated), Err(Status::Error));
    // Outputs at the last successful time are still readable; no retry, no new inputs.
    assert_eq!(real(&mut inst, VR_Y), before.x);
    assert_eq!(inst.do_step(t_fail, 0.01), Status::Error);
    assert_eq!(inst.set_real(&[VR_U], &[0.0]), Status::Error);
    ok(inst.terminate(), "terminate after a discard");
    assert_eq!(inst.machine_state(), MachineState::Terminated);
    assert_eq!(inst.get_boolean_status(StatusKind::Terminated), Ok(true));
}

#[test]
fn a_failed_initialization_moves_to_error_and_reset_recovers() {
    let (mut inst, seen) = new_osc(FmuKind::CoSimulation);
    ok(inst.set_real(&[VR_K], &[UNLUCKY_K]), "unlucky");
    ok(inst.setup_experiment(None, 0.0, Some(STOP)), "setup");
    ok(inst.enter_initialization_mode(), "enter");
    let n = seen.len();
    assert_eq!(inst.exit_initialization_mode(), Status::Error);
    assert_eq!(inst.machine_state(), MachineState::Error);
    let log = seen.since(n);
    assert_eq!(log.len(), 1, "{log:?}");
    assert_eq!(log[0].status, Status::Error);
    assert!(
        log[0].text.contains("fmi2ExitInitializationMode"),
        "{log:?}"
    );
    assert!(log[0].text.contains("unlucky"), "{log:?}");
    // Still readable for diagnosis, but no stepping, no terminate.
    assert_eq!(real(&mut inst, VR_K), UNLUCKY_K);
    assert_eq!(inst.do_step(0.0, H), Status::Error);
    assert_eq!(inst.terminate(), Status::Error);
    assert_eq!(inst.set_real(&[VR_K], &[4.0]), Status::Error);

    ok(inst.reset(), "reset from error");
    assert_eq!(inst.machine_state(), MachineState::Instantiated);
    assert_eq!(inst.model().k, START_K);
    initialize(&mut inst);
    assert_eq!(inst.machine_state(), MachineState::StepComplete);
    assert_eq!(real(&mut inst, VR_OMEGA), START_K.sqrt());
    ok(inst.do_step(0.0, H), "steps after the reset");
}

#[test]
fn a_failing_step_moves_to_error_without_advancing_time() {
    let (mut inst, seen) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    let t = inst.time();
    ok(
        inst.set_real(&[VR_U_DISCRETE], &[FAIL_CMD]),
        "command a failure",
    );
    let n = seen.len();
    assert_eq!(inst.do_step(t, H), Status::Error);
    assert_eq!(inst.machine_state(), MachineState::Error);
    assert_eq!(inst.time(), t);
    let log = seen.since(n);
    assert_eq!(log.len(), 1, "{log:?}");
    assert_eq!(log[0].status, Status::Error);
    assert!(log[0].text.contains("fmi2DoStep"), "{log:?}");
    assert!(log[0].text.contains("commanded failure"), "{log:?}");
    assert_eq!(real(&mut inst, VR_TIME), t, "readable in the error state");
    assert_eq!(
        inst.do_step(t, H),
        Status::Error,
        "no stepping out of error"
    );
    assert_eq!(
        inst.get_status(StatusKind::DoStepStatus),
        Err(Status::Error)
    );
    ok(inst.reset(), "reset");
    initialize(&mut inst);
    ok(inst.do_step(0.0, H), "steps after the reset");

    let (mut me, _) = drive(FmuKind::ModelExchange, MachineState::EventMode);
    ok(
        me.set_real(&[VR_U_DISCRETE], &[FAIL_CMD]),
        "command a failure",
    );
    ok(me.enter_continuous_time_mode(), "CT");
    assert_eq!(me.get_derivatives(&mut [0.0; 2]), Status::Error);
    assert_eq!(me.machine_state(), MachineState::Error);
    ok(
        me.get_continuous_states(&mut [0.0; 2]),
        "states stay readable",
    );
}

#[test]
fn integration_matches_a_reference_computed_here() {
    // Two steps of the model's own method, computed independently.
    let (mut inst, _) = new_osc(FmuKind::CoSimulation);
    ok(inst.set_integer(&[VR_N_SUB], &[2]), "n_sub");
    ok(inst.set_real(&[VR_U], &[1.0]), "u");
    initialize(&mut inst);
    ok(inst.do_step(0.0, 0.2), "step");
    let (mut x, mut v) = (START_X, 0.0);
    for _ in 0..2 {
        v += 0.1 * (-START_K * x - START_D * v + 1.0);
        x += 0.1 * v;
    }
    assert_eq!(reals(&mut inst, &[VR_X, VR_V, VR_Y]), [x, v, x]);
    assert_eq!(real(&mut inst, VR_TIME), 0.2);
}

// ---------------------------------------------------------------------------------------------
// Logging
// ---------------------------------------------------------------------------------------------

fn step_once(inst: &mut Instance<Osc>) {
    step_once_by(inst, H);
}

#[test]
fn errors_are_always_delivered_even_with_logging_off() {
    let (mut inst, seen) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    assert_eq!(
        seen.all(),
        vec![],
        "nothing when all is well and logging is off"
    );
    assert_eq!(inst.enter_initialization_mode(), Status::Error);
    assert_eq!(inst.set_real(&[VR_K], &[1.0]), Status::Error);
    let log = seen.all();
    assert_eq!(log.len(), 2);
    for m in &log {
        assert_eq!(m.status, Status::Error);
        assert_eq!(m.category, "logStatusError");
        assert_eq!(m.instance, "osc1");
    }
    // Explicitly switching debug logging off does not silence errors either.
    ok(inst.set_debug_logging(false, &[]), "off");
    assert_eq!(inst.do_step(0.0, H), Status::Error);
    assert_eq!(seen.len(), 3);
}

#[test]
fn debug_messages_follow_the_enabled_categories() {
    let (mut inst, seen) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    step_once(&mut inst);
    assert_eq!(seen.len(), 0, "logging off: no debug message");

    ok(
        inst.set_debug_logging(true, &["logModel".into()]),
        "logModel on",
    );
    let n = seen.len();
    step_once(&mut inst);
    let log = seen.since(n);
    assert_eq!(log.len(), 1, "{log:?}");
    assert_eq!(log[0].status, Status::Ok);
    assert_eq!(log[0].category, "logModel");
    assert!(log[0].text.contains("stepped from"), "{log:?}");

    ok(
        inst.set_debug_logging(true, &["logEvents".into()]),
        "only logEvents",
    );
    let n = seen.len();
    step_once(&mut inst);
    assert_eq!(seen.since(n), vec![], "logModel is not enabled");

    ok(inst.set_debug_logging(true, &["logAll".into()]), "logAll");
    let n = seen.len();
    step_once(&mut inst);
    assert_eq!(seen.since(n).len(), 1, "logAll includes logModel");

    ok(inst.set_debug_logging(true, &[]), "all categories");
    let n = seen.len();
    step_once(&mut inst);
    assert_eq!(
        seen.since(n).len(),
        1,
        "an empty list enables every category"
    );

    ok(inst.set_debug_logging(false, &[]), "off again");
    let n = seen.len();
    step_once(&mut inst);
    assert_eq!(seen.since(n), vec![]);
}

#[test]
fn logging_on_at_instantiation_enables_every_category() {
    let seen = Seen::default();
    let store = seen.0.clone();
    let sink = move |i: &str, s: Status, c: &str, t: &str| {
        store.lock().expect("lock").push(Msg {
            instance: i.into(),
            status: s,
            category: c.into(),
            text: t.into(),
        });
    };
    let log = Logger::new("loud", Some(Box::new(sink)), true, Osc::LOG_CATEGORIES);
    let mut inst = Instance::<Osc>::instantiate(info("loud", FmuKind::CoSimulation), OSC_GUID, log)
        .expect("instantiate");
    assert!(
        seen.all()
            .iter()
            .any(|m| m.category == "logEvents" && m.text.contains("instantiated Osc")),
        "{:?}",
        seen.all()
    );
    initialize(&mut inst);
    assert!(
        seen.all()
            .iter()
            .any(|m| m.category == "logModel" && m.text.contains("omega = 2")),
        "{:?}",
        seen.all()
    );
}

#[test]
fn unknown_log_categories_are_refused_and_change_nothing() {
    let (mut inst, seen) = drive(FmuKind::CoSimulation, MachineState::StepComplete);
    ok(
        inst.set_debug_logging(true, &["logModel".into()]),
        "logModel on",
    );
    let n = seen.len();
    assert_eq!(
        inst.set_debug_logging(false, &["logModel".into(), "logNonsense".into()]),
        Status::Error
    );
    let log = seen.since(n);
    assert_eq!(log.len(), 1);
    assert_eq!(log[0].status, Status::Error);
    assert!(log[0].text.contains("fmi2SetDebugLogging"), "{log:?}");
    assert!(log[0].text.contains("logNonsense"), "{log:?}");
    assert_eq!(inst.machine_state(), MachineState::StepComplete);
    // The earlier setting is still in force.
    let n = seen.len();
    step_once(&mut inst);
    assert_eq!(seen.since(n).len(), 1);
    // Categories are case sensitive and not prefixes.
    assert_eq!(
        inst.set_debug_logging(true, &["logmodel".into()]),
        Status::Error
    );
    assert_eq!(inst.set_debug_logging(true, &["log".into()]), Status::Error);
    // Standard categories are known to every model.
    for c in [
        "logEvents",
        "logStatusWarning",
        "logStatusDiscard",
        "logStatusError",
        "logStatusFatal",
        "logAll",
    ] {
        ok(inst.set_debug_logging(true, &[c.into()]), c);
    }
}

#[test]
fn a_logger_without_sink_drops_everything_quietly() {
    let log = Logger::silent("quiet");
    let mut inst =
        Instance::<Osc>::instantiate(info("quiet", FmuKind::CoSimulation), OSC_GUID, log)
            .expect("instantiate");
    assert!(!inst.logger().wants("logModel"));
    assert_eq!(
        inst.do_step(0.0, H),
        Status::Error,
        "refused, and nowhere to log"
    );
    ok(inst.set_debug_logging(true, &[]), "on");
    assert!(
        !inst.logger().wants("logModel"),
        "no sink: nothing is wanted"
    );
    assert_eq!(inst.logger().instance_name(), "quiet");
}
