//! The safe trait an FMU model implements, and the errors it reports.
//!
//! The export layer has already checked the call sequence, the value references, the types,
//! causality rules, finiteness and bounds before any of these methods is called.

use serde::Serialize;
use serde::de::DeserializeOwned;
use std::path::PathBuf;

use crate::description::ModelInfo;
use crate::logger::Logger;
use crate::status::FmuKind;
use crate::variables::VariableTable;

/// What a model function can report besides success.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The call failed; the instance moves to the error state (`fmi2Error`).
    #[error("{0}")]
    Failed(String),
    /// A step cannot be completed; the state before the step is kept (`fmi2Discard`).
    #[error("{0}")]
    Discard(String),
    /// The function is not provided by this FMU (`fmi2Error`, state unchanged).
    #[error("{0} is not supported by this FMU")]
    Unsupported(&'static str),
}

/// What the importer told `fmi2Instantiate`, as the model sees it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InstanceInfo {
    /// The instance name.
    pub instance_name: String,
    /// Model Exchange or Co-Simulation.
    pub kind: FmuKind,
    /// The FMU's `resources` directory, decoded from the resource location URI.
    pub resource_dir: Option<PathBuf>,
}

/// A model that the export layer can expose through the FMI 2.0 C interface.
///
/// A model is plain data (`Clone` for `fmi2GetFMUstate`, serde for
/// `fmi2SerializeFMUstate`): everything it needs to continue bit for bit must be in it.
pub trait Fmi2Model: Clone + Serialize + DeserializeOwned + 'static {
    /// The `modelIdentifier` of the model description.
    const MODEL_IDENTIFIER: &'static str;
    /// The `guid` of the model description; `fmi2Instantiate` refuses any other.
    const GUID: &'static str;
    /// Whether the model description declares `<ModelExchange>`.
    const SUPPORTS_MODEL_EXCHANGE: bool;
    /// Whether the model description declares `<CoSimulation>`.
    const SUPPORTS_CO_SIMULATION: bool;
    /// Log categories of the model beyond the standard ones.
    const LOG_CATEGORIES: &'static [&'static str] = &[];
    /// Number of continuous states (Model Exchange).
    const N_STATES: usize = 0;
    /// Number of event indicators (Model Exchange).
    const N_EVENT_INDICATORS: usize = 0;

    /// The model's variables: the `ModelVariables` and `ModelStructure` of its model
    /// description are generated from them.
    fn variables() -> &'static VariableTable;

    /// What the model description says besides the variables.
    fn model_info() -> ModelInfo;

    /// Whether a model read back by `fmi2DeSerializeFMUstate` is one this model can be in
    /// (lengths and indices consistent with its settings, settings within their ranges); the
    /// reason if not. The blob's integrity is checked before; this catches a state that is
    /// whole but not one this FMU wrote, or wrote under other settings.
    fn check_restored(&self) -> Result<(), String> {
        Ok(())
    }

    /// A new model with every variable at its start value.
    fn instantiate(info: &InstanceInfo) -> Result<Self, ModelError>;

    /// `fmi2SetupExperiment`: start time, optional stop time and tolerance.
    fn setup_experiment(
        &mut self,
        _start_time: f64,
        _stop_time: Option<f64>,
        _tolerance: Option<f64>,
    ) {
    }

    /// `fmi2EnterInitializationMode`.
    fn enter_initialization_mode(&mut self, _log: &mut Logger) -> Result<(), ModelError> {
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: everything calculated from the parameters is final now.
    fn exit_initialization_mode(&mut self, log: &mut Logger) -> Result<(), ModelError>;

    /// Read Real variables (value references already checked).
    fn get_real(
        &mut self,
        vrs: &[u32],
        values: &mut [f64],
        log: &mut Logger,
    ) -> Result<(), ModelError>;

    /// Write Real variables (already checked for settability, finiteness and bounds).
    fn set_real(&mut self, vrs: &[u32], values: &[f64]);

    /// Read Integer variables.
    fn get_integer(&mut self, _vrs: &[u32], _values: &mut [i32]) -> Result<(), ModelError> {
        Err(ModelError::Unsupported("fmi2GetInteger"))
    }

    /// Write Integer variables (already checked).
    fn set_integer(&mut self, _vrs: &[u32], _values: &[i32]) {}

    /// Read Boolean variables.
    fn get_boolean(&mut self, _vrs: &[u32], _values: &mut [bool]) -> Result<(), ModelError> {
        Err(ModelError::Unsupported("fmi2GetBoolean"))
    }

    /// Write Boolean variables (already checked).
    fn set_boolean(&mut self, _vrs: &[u32], _values: &[bool]) {}

    /// Read String variables.
    fn get_string(&mut self, _vrs: &[u32], _values: &mut Vec<String>) -> Result<(), ModelError> {
        Err(ModelError::Unsupported("fmi2GetString"))
    }

    /// Write String variables (already checked).
    fn set_string(&mut self, _vrs: &[u32], _values: &[String]) {}

    /// Co-Simulation: advance from `t` by `h` seconds (both checked against the FMU's time).
    fn do_step(&mut self, _t: f64, _h: f64, _log: &mut Logger) -> Result<(), ModelError> {
        Err(ModelError::Unsupported("fmi2DoStep"))
    }

    /// Model Exchange: the independent variable.
    fn set_time(&mut self, _t: f64) {}

    /// Model Exchange: the continuous state vector.
    fn get_continuous_states(&mut self, _x: &mut [f64]) {}

    /// Model Exchange: set the continuous state vector (already checked finite).
    fn set_continuous_states(&mut self, _x: &[f64]) {}

    /// Model Exchange: the state derivatives at the current time, states and inputs.
    fn get_derivatives(&mut self, _dx: &mut [f64], _log: &mut Logger) -> Result<(), ModelError> {
        Err(ModelError::Unsupported("fmi2GetDerivatives"))
    }

    /// Model Exchange: nominal magnitudes of the states.
    fn get_nominals_of_continuous_states(&mut self, x: &mut [f64]) {
        x.fill(1.0);
    }

    /// Model Exchange: event indicators (none by default).
    fn get_event_indicators(&mut self, _z: &mut [f64]) {}

    /// `fmi2GetDirectionalDerivative`: `dv_unknown = J(unknowns, knowns) * dv_known`.
    fn directional_derivative(
        &mut self,
        _unknowns: &[u32],
        _knowns: &[u32],
        _dv_known: &[f64],
        _dv_unknown: &mut [f64],
    ) -> Result<(), ModelError> {
        Err(ModelError::Unsupported("fmi2GetDirectionalDerivative"))
    }

    /// `fmi2Terminate`.
    fn terminate(&mut self, _log: &mut Logger) {}
}
