//! nnrfc.fmu: the controller behind the FMI 2.0 Co-Simulation interface.
//!
//! The settings are read and checked when initialization ends, and the a priori model is
//! trimmed then (an out-of-range setting or a speed that does not trim fails initialization
//! with the reason). The cyclic outputs are the law at the present inputs (direct
//! feedthrough, declared in the model structure); `fmi2DoStep` applies the law at the inputs
//! of the communication point it starts from and moves the reference models, the network and
//! the derivatives in use to the next. `fmi2GetDirectionalDerivative` gives the exact
//! Jacobian of the cyclic outputs with respect to the inputs. NaN or infinite measurements
//! hold the last outputs with a logged warning; a NaN estimate or command is not used.

pub mod variables;

use fmi2_export::{
    DefaultExperiment, Fmi2Model, InstanceInfo, Logger, ModelError, ModelInfo, VarType,
    VariableTable,
};
use serde::{Deserialize, Serialize};

use crate::config::Config;
use crate::config::SETTINGS;
use crate::controller::{Controller, Inputs, Outputs};
use crate::derivatives::N_DERIVATIVES;
use crate::gate::Estimate;
use variables::{INPUTS, Out, Slot, VARIABLES};

/// The GUID of `modelDescription/nnrfc/modelDescription.xml`.
pub const GUID: &str = "{b3d5e7a2-6c41-4f08-9e2d-7a1c5b3f8e60}";

/// Held steps logged one by one; later ones every 100th.
const LOGGED_HOLDS: u64 = 10;

/// The FMU model.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct NnrfcFmu {
    config: Config,
    inputs: Inputs,
    estimates: [f64; N_DERIVATIVES],
    estimate_ok: [bool; N_DERIVATIVES],
    /// The estimates' `.ci95_fit` half-widths (a state saved before they were inputs has
    /// none).
    #[serde(default)]
    estimate_ci95: [f64; N_DERIVATIVES],
    controller: Option<Controller>,
    /// Steps whose attitude command or excitation was NaN, infinite or implausible.
    replaced_commands: u64,
}

impl NnrfcFmu {
    fn outputs(&self) -> Option<Outputs> {
        self.controller
            .as_ref()
            .map(|c| c.outputs(&self.inputs.measured, &self.inputs.commands))
    }

    fn read_real(&self, slot: Slot) -> f64 {
        let ctl = self.controller.as_ref();
        let o = |f: fn(&Outputs) -> f64| self.outputs().as_ref().map_or(0.0, f);
        match slot {
            Slot::Input(i) => INPUTS[i].real(&self.inputs).unwrap_or(0.0),
            Slot::Estimate(k) => self.estimates[k],
            Slot::EstimateCi95(k) => self.estimate_ci95[k],
            Slot::Setting(i) => SETTINGS[i].real(&self.config).unwrap_or(0.0),
            Slot::Trim(i) => ctl.map_or(0.0, |c| {
                let t = c.apriori().trim;
                [t.phi, t.theta, t.a1, t.b1][i]
            }),
            Slot::Apriori(k) => ctl.map_or(0.0, |c| c.apriori().derivatives.to_array()[k]),
            Slot::Model(k) => ctl.map_or(0.0, |c| c.model().to_array()[k]),
            Slot::Output(Out::DeltaLon) => o(|o| o.delta_lon),
            Slot::Output(Out::DeltaLat) => o(|o| o.delta_lat),
            Slot::Output(Out::NuAdRoll) => o(|o| o.nu_ad[0]),
            Slot::Output(Out::NuAdPitch) => o(|o| o.nu_ad[1]),
            Slot::Output(Out::NetworkRoll) => {
                ctl.map_or(0.0, |c| c.network_output(&self.inputs.measured)[0])
            }
            Slot::Output(Out::NetworkPitch) => {
                ctl.map_or(0.0, |c| c.network_output(&self.inputs.measured)[1])
            }
            Slot::Output(Out::HedgeRoll) => o(|o| o.hedge[0]),
            Slot::Output(Out::HedgePitch) => o(|o| o.hedge[1]),
            Slot::Output(Out::PhiRm) => o(|o| o.reference[0]),
            Slot::Output(Out::ThetaRm) => o(|o| o.reference[1]),
            Slot::Output(Out::WeightsRoll) => ctl.map_or(0.0, |c| c.weight_norms()[0]),
            Slot::Output(Out::WeightsPitch) => ctl.map_or(0.0, |c| c.weight_norms()[1]),
            _ => 0.0,
        }
    }

    /// d(output)/d(input) at the present point for Real variables `unknown`, `known`.
    fn partial(
        &self,
        controller: &Controller,
        unknown: u32,
        known: u32,
    ) -> Result<f64, ModelError> {
        let column = match VARIABLES.slot(VarType::Real, known) {
            Some(Slot::Input(i)) => Some(i),
            // Estimates enter the law through the state only.
            Some(Slot::Estimate(_) | Slot::EstimateCi95(_)) => None,
            _ => {
                return Err(ModelError::Failed(format!(
                    "value reference {known} is not an input: directional derivatives are with respect to inputs"
                )));
            }
        };
        let row = match VARIABLES.slot(VarType::Real, unknown) {
            Some(Slot::Output(Out::DeltaLon)) => 0,
            Some(Slot::Output(Out::DeltaLat)) => 1,
            Some(Slot::Output(_) | Slot::Model(_)) => {
                return Err(ModelError::Failed(format!(
                    "value reference {unknown}: directional derivatives are given for delta_lon and delta_lat"
                )));
            }
            _ => {
                return Err(ModelError::Failed(format!(
                    "value reference {unknown} is not an output"
                )));
            }
        };
        Ok(column.map_or(0.0, |c| {
            let rows = controller.jacobian(&self.inputs.measured, &self.inputs.commands);
            INPUTS[c].real(&rows[row]).unwrap_or(0.0)
        }))
    }
}

impl Fmi2Model for NnrfcFmu {
    const MODEL_IDENTIFIER: &'static str = "nnrfc";
    const GUID: &'static str = GUID;
    const SUPPORTS_MODEL_EXCHANGE: bool = false;
    const SUPPORTS_CO_SIMULATION: bool = true;
    const LOG_CATEGORIES: &'static [&'static str] = &["logController"];

    fn variables() -> &'static VariableTable {
        &VARIABLES.table
    }

    fn model_info() -> ModelInfo {
        ModelInfo {
            description: "Neural-network reconfigurable attitude controller of the X-Cell .60: dynamic inversion through the flapping states with an RBF adaptive element and pseudo-control hedging (Kantue 2011 ch. 5)",
            version: env!("CARGO_PKG_VERSION"),
            default_experiment: DefaultExperiment {
                start: 0.0,
                stop: 10.0,
                step: 0.02,
            },
            provides_directional_derivative: true,
        }
    }

    fn check_restored(&self) -> Result<(), String> {
        match &self.controller {
            Some(c) => c.check_restored(),
            None => Ok(()),
        }
    }

    fn instantiate(_info: &InstanceInfo) -> Result<Self, ModelError> {
        Ok(Self {
            config: Config::default(),
            inputs: Inputs::default(),
            estimates: [0.0; N_DERIVATIVES],
            estimate_ok: [false; N_DERIVATIVES],
            estimate_ci95: [0.0; N_DERIVATIVES],
            controller: None,
            replaced_commands: 0,
        })
    }

    fn exit_initialization_mode(&mut self, log: &mut Logger) -> Result<(), ModelError> {
        let controller =
            Controller::new(self.config.clone()).map_err(|e| ModelError::Failed(e.to_string()))?;
        log.debug("logController", || {
            format!(
                "a priori model at {} m/s: {:?}",
                self.config.trim_speed,
                controller.apriori()
            )
        });
        self.controller = Some(controller);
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
            match VARIABLES.slot(VarType::Real, *vr) {
                Some(Slot::Input(i)) => {
                    INPUTS[i].set_real(&mut self.inputs, v);
                }
                Some(Slot::Estimate(k)) => self.estimates[k] = v,
                Some(Slot::EstimateCi95(k)) => self.estimate_ci95[k] = v,
                Some(Slot::Setting(i)) => {
                    SETTINGS[i].set_real(&mut self.config, v);
                }
                // Outputs and calculated parameters are refused by the export layer.
                _ => {}
            }
        }
    }

    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), ModelError> {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            *out = match VARIABLES.slot(VarType::Integer, *vr) {
                Some(Slot::Output(Out::HeldSteps)) => self
                    .controller
                    .as_ref()
                    .map_or(0, |c| i32::try_from(c.held_steps()).unwrap_or(i32::MAX)),
                _ => return Err(ModelError::Failed(format!("no Integer variable {vr}"))),
            };
        }
        Ok(())
    }

    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), ModelError> {
        let out = self.outputs();
        let ctl = self.controller.as_ref();
        for (vr, value) in vrs.iter().zip(values.iter_mut()) {
            *value = match VARIABLES.slot(VarType::Boolean, *vr) {
                Some(Slot::EstimateOk(k)) => self.estimate_ok[k],
                Some(Slot::Setting(i)) => SETTINGS[i].boolean(&self.config).unwrap_or(false),
                Some(Slot::Output(Out::SaturatedRoll)) => out.is_some_and(|o| o.saturated[0]),
                Some(Slot::Output(Out::SaturatedPitch)) => out.is_some_and(|o| o.saturated[1]),
                Some(Slot::FromEstimate(k)) => ctl.is_some_and(|c| c.accepted()[k]),
                _ => return Err(ModelError::Failed(format!("no Boolean variable {vr}"))),
            };
        }
        Ok(())
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) {
        for (vr, &v) in vrs.iter().zip(values) {
            match VARIABLES.slot(VarType::Boolean, *vr) {
                Some(Slot::EstimateOk(k)) => self.estimate_ok[k] = v,
                Some(Slot::Setting(i)) => {
                    SETTINGS[i].set_boolean(&mut self.config, v);
                }
                _ => {}
            }
        }
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut Logger) -> Result<(), ModelError> {
        let m = self.inputs.measured;
        let c = self.inputs.commands;
        let estimates: [Option<Estimate>; N_DERIVATIVES] = std::array::from_fn(|k| {
            Some(Estimate {
                value: self.estimates[k],
                ok: self.estimate_ok[k],
                ci95: self.estimate_ci95[k],
            })
        });
        let controller = self
            .controller
            .as_mut()
            .ok_or_else(|| ModelError::Failed("the controller was not initialized".into()))?;
        if !controller.commands_valid(&c) {
            self.replaced_commands += 1;
            let n = self.replaced_commands;
            if n <= LOGGED_HOLDS || n % 100 == 0 {
                log.warning(&format!(
                    "t = {t}: an attitude command beyond {:.3} rad or an excitation beyond {} rad (or NaN) ({n} so far): the last valid command is used, no excitation",
                    crate::controller::COMMAND_LIMIT,
                    crate::controller::EXCITATION_LIMIT
                ));
            }
        }
        let held_before = controller.held_steps();
        let accepted_before = controller.accepted();
        controller.step(&m, &c, &estimates, h);
        let held = controller.held_steps();
        if held > held_before && (held <= LOGGED_HOLDS || held % 100 == 0) {
            log.warning(&format!(
                "t = {t}: a measurement is NaN, infinite or beyond what the helicopter can show ({held} so far; limits |phi| pi, |theta| pi/2, |p|,|q| 20 rad/s, |a1|,|b1| 0.5 rad, |p_dot|,|q_dot| 500 rad/s2): cyclic held at its last value, controller state frozen"
            ));
        }
        let accepted = controller.accepted();
        if accepted != accepted_before {
            log.debug("logController", || {
                format!("t = {t}: estimates taken {accepted:?} (was {accepted_before:?})")
            });
        }
        Ok(())
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), ModelError> {
        let controller = self.controller.as_ref().ok_or_else(|| {
            ModelError::Failed("directional derivatives need an initialized controller".into())
        })?;
        for (u, out) in unknowns.iter().zip(dv_unknown.iter_mut()) {
            let mut sum = 0.0;
            for (k, dv) in knowns.iter().zip(dv_known) {
                sum += self.partial(controller, *u, *k)? * dv;
            }
            *out = sum;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use variables::vr;

    #[test]
    fn value_references_are_those_of_the_blocks() {
        let t = NnrfcFmu::variables();
        assert_eq!(t.by_name("delta_lon").map(|v| v.vr), Some(vr::OUTPUTS));
        assert_eq!(t.by_name("phi").map(|v| v.vr), Some(vr::INPUTS));
        assert!(t.problems().is_empty(), "{:?}", t.problems());
    }
}
