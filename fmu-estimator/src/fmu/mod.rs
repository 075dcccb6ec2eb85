//! estimator.fmu: the online estimator behind the FMI 2.0 Co-Simulation interface.
//!
//! The settings are read when initialization ends and checked then (an out-of-range or
//! contradictory setting fails initialization with the reason). Each `fmi2DoStep` takes the
//! inputs set for the communication point it starts at as one sample; the outputs after it
//! are the estimates including that sample (no direct feedthrough). A sample with a NaN or an
//! infinity is refused: the outputs keep their values, every `.ok` turns false, and a warning
//! is logged.

pub mod variables;

use fmi2_export::{
    DefaultExperiment, Fmi2Model, InstanceInfo, Logger, ModelError, ModelInfo, VarType,
    VariableTable,
};
use serde::{Deserialize, Serialize};

use crate::config::{Config, MODES};
use crate::estimator::Estimator;
use crate::extract::Method;
use crate::signals::{N_CHANNELS, N_INPUTS};
use variables::{SETTINGS, Slot, VARIABLES};

/// The GUID of `modelDescription/estimator/modelDescription.xml`.
pub const GUID: &str = "{4f9e2c61-8a3b-4d17-b5e0-2c7a9d1e6f38}";

/// Refused samples after the first that are logged one by one; later ones every 100th.
const LOGGED_REFUSALS: u64 = 10;

/// The settings as the importer set them (read and written through [`SETTINGS`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    mode: i32,
    method: i32,
    window: i32,
    max_neurons: i32,
    spread: f64,
    goal: f64,
    goal_r_dot: f64,
    validation_mse: f64,
    excitation_gate: f64,
    prefilter_hz: f64,
    gyro_model: bool,
    #[serde(default)]
    noise_correction: bool,
    channels: [bool; N_CHANNELS],
}

impl Default for Settings {
    fn default() -> Self {
        let c = Config::default();
        Self {
            mode: 4,
            method: 1,
            window: c.window as i32,
            max_neurons: c.max_neurons as i32,
            spread: c.spread,
            goal: c.goal,
            goal_r_dot: c.goal_r_dot,
            validation_mse: c.validation_mse,
            excitation_gate: crate::config::EXCITATION_GATE,
            prefilter_hz: crate::config::PREFILTER_HZ,
            gyro_model: false,
            noise_correction: false,
            channels: [true; N_CHANNELS],
        }
    }
}

impl Settings {
    /// The estimator configuration, or why the settings do not make one.
    fn config(&self) -> Result<Config, String> {
        let mode = usize::try_from(self.mode)
            .ok()
            .and_then(|m| MODES.get(m).copied())
            .ok_or_else(|| format!("mode = {} is not one of 0 to 6", self.mode))?;
        let method = match self.method {
            0 => Method::Delta,
            1 => Method::ModifiedDelta,
            m => return Err(format!("method = {m} is neither 0 (DM) nor 1 (MDM)")),
        };
        let mut variant = mode.variant();
        if variant.excitation_gate.is_some() {
            variant.excitation_gate = Some(self.excitation_gate);
        }
        if variant.prefilter_hz.is_some() {
            variant.prefilter_hz = Some(self.prefilter_hz);
        }
        if self.gyro_model {
            // The thesis mode feeds the networks what the study fed its own: no gyro model.
            if !variant.servo_model || mode == crate::Mode::Thesis {
                return Err(format!(
                    "gyro_model is a setting of the modes past the thesis (1 to 6), not {}",
                    mode.name()
                ));
            }
            variant.gyro_model = true;
        }
        if self.noise_correction {
            // Appendix C as the study ran it has no such correction.
            if mode == crate::Mode::Thesis {
                return Err(
                    "noise_correction is a setting of the modes past the thesis (1 to 6), not thesis"
                        .into(),
                );
            }
            variant.noise_correction = true;
        }
        let config = Config {
            window: usize::try_from(self.window).unwrap_or(0),
            method,
            spread: self.spread,
            goal: self.goal,
            goal_r_dot: self.goal_r_dot,
            validation_mse: self.validation_mse,
            max_neurons: usize::try_from(self.max_neurons).unwrap_or(0),
            channels: self.channels,
            variant,
        };
        config.check().map_err(|e| e.to_string())?;
        Ok(config)
    }
}

/// The configuration the FMU runs at its default settings (mode 4 `adaptive`, MDM, window
/// 100): what a user who changes nothing flies.
pub fn default_config() -> Result<Config, String> {
    Settings::default().config()
}

/// The FMU model.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct EstimatorFmu {
    settings: Settings,
    inputs: [f64; N_INPUTS],
    channels: [f64; N_CHANNELS],
    estimator: Option<Estimator>,
    refused: u64,
}

impl EstimatorFmu {
    fn read_real(&self, slot: Slot) -> f64 {
        let s = &self.settings;
        let out = |k: usize| self.estimator.as_ref().map(|e| e.outputs()[k]);
        match slot {
            Slot::Input(i) => self.inputs[i],
            Slot::Channel(i) => self.channels[i],
            Slot::Setting(i) => SETTINGS[i].real(s).unwrap_or(0.0),
            Slot::Value(k) => out(k).map_or(0.0, |o| o.value),
            Slot::Ci95(k) => out(k).map_or(0.0, |o| o.ci95),
            Slot::Ci95Fit(k) => out(k).map_or(0.0, |o| o.ci95_fit),
            _ => 0.0,
        }
    }

    fn read_integer(&self, slot: Slot) -> Option<i32> {
        let s = &self.settings;
        let e = self.estimator.as_ref();
        let clamp = |v: u64| i32::try_from(v).unwrap_or(i32::MAX);
        Some(match slot {
            Slot::Setting(i) => return SETTINGS[i].integer(s),
            Slot::NetSize(c) => e.map_or(0, |e| clamp(e.net_size(c) as u64)),
            Slot::MemoryBytes => e.map_or(0, |e| clamp(e.memory_bytes() as u64)),
            Slot::Retrains => e.map_or(0, |e| clamp(e.retrains())),
            Slot::Samples => e.map_or(0, |e| clamp(e.window_len() as u64)),
            _ => return None,
        })
    }
}

impl Fmi2Model for EstimatorFmu {
    const MODEL_IDENTIFIER: &'static str = "estimator";
    const GUID: &'static str = GUID;
    const SUPPORTS_MODEL_EXCHANGE: bool = false;
    const SUPPORTS_CO_SIMULATION: bool = true;
    const LOG_CATEGORIES: &'static [&'static str] = &["logTraining"];

    fn variables() -> &'static VariableTable {
        &VARIABLES.table
    }

    fn model_info() -> ModelInfo {
        ModelInfo {
            description: "Online RBF identification of the X-Cell .60 on a moving window and its stability and control derivatives by the Delta and Modified Delta methods (Kantue 2011 ch. 4, appendix C)",
            version: env!("CARGO_PKG_VERSION"),
            default_experiment: DefaultExperiment {
                start: 0.0,
                stop: 10.0,
                step: 0.02,
            },
            provides_directional_derivative: false,
        }
    }

    fn check_restored(&self) -> Result<(), String> {
        match &self.estimator {
            Some(e) => e.check_restored(),
            None => Ok(()),
        }
    }

    fn instantiate(_info: &InstanceInfo) -> Result<Self, ModelError> {
        Ok(Self {
            settings: Settings::default(),
            inputs: [0.0; N_INPUTS],
            channels: [0.0; N_CHANNELS],
            estimator: None,
            refused: 0,
        })
    }

    fn exit_initialization_mode(&mut self, log: &mut Logger) -> Result<(), ModelError> {
        let config = self.settings.config().map_err(ModelError::Failed)?;
        log.debug("logTraining", || format!("estimator settings: {config:?}"));
        let estimator = Estimator::new(config).map_err(|e| ModelError::Failed(e.to_string()))?;
        self.estimator = Some(estimator);
        Ok(())
    }

    fn get_real(
        &mut self,
        vrs: &[u32],
        values: &mut [f64],
        _log: &mut Logger,
    ) -> Result<(), ModelError> {
        VARIABLES.fill(VarType::Real, vrs, values, |slot| {
            Some(self.read_real(slot))
        })
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) {
        for (vr, &v) in vrs.iter().zip(values) {
            let s = &mut self.settings;
            match VARIABLES.slot(VarType::Real, *vr) {
                Some(Slot::Input(i)) => self.inputs[i] = v,
                Some(Slot::Channel(i)) => self.channels[i] = v,
                Some(Slot::Setting(i)) => {
                    SETTINGS[i].set_real(s, v);
                }
                // Outputs are refused by the export layer before they get here.
                _ => {}
            }
        }
    }

    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), ModelError> {
        VARIABLES.fill(VarType::Integer, vrs, values, |slot| {
            self.read_integer(slot)
        })
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) {
        for (vr, &v) in vrs.iter().zip(values) {
            // Outputs are refused by the export layer before they get here.
            if let Some(Slot::Setting(i)) = VARIABLES.slot(VarType::Integer, *vr) {
                SETTINGS[i].set_integer(&mut self.settings, v);
            }
        }
    }

    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), ModelError> {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            *out = match VARIABLES.slot(VarType::Boolean, *vr) {
                Some(Slot::Setting(i)) => SETTINGS[i].boolean(&self.settings).unwrap_or(false),
                Some(Slot::Enable(c)) => self.settings.channels[c],
                Some(Slot::Ok(k)) => self.estimator.as_ref().is_some_and(|e| e.outputs()[k].ok),
                _ => return Err(ModelError::Failed(format!("no Boolean variable {vr}"))),
            };
        }
        Ok(())
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) {
        for (vr, &v) in vrs.iter().zip(values) {
            match VARIABLES.slot(VarType::Boolean, *vr) {
                Some(Slot::Setting(i)) => {
                    SETTINGS[i].set_boolean(&mut self.settings, v);
                }
                Some(Slot::Enable(c)) => self.settings.channels[c] = v,
                _ => {}
            }
        }
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut Logger) -> Result<(), ModelError> {
        let estimator = self
            .estimator
            .as_mut()
            .ok_or_else(|| ModelError::Failed("the estimator was not initialized".into()))?;
        let report = estimator.step(&self.inputs, &self.channels, h);
        if report.refused {
            self.refused += 1;
            if self.refused <= LOGGED_REFUSALS || self.refused % 100 == 0 {
                log.warning(&format!(
                    "sample at t = {t} refused (NaN or infinite input; {} so far): estimates held, .ok false",
                    self.refused
                ));
            }
        }
        if report.retrained() > 0 {
            log.debug("logTraining", || {
                format!("t = {t}: {} channel(s) retrained", report.retrained())
            });
        }
        Ok(())
    }
}
