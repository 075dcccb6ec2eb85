//! heli.fmu: the plant behind the FMI 2.0 interface (Co-Simulation and Model Exchange).
//!
//! The plant is trimmed when initialization ends (or earlier, if an importer reads a
//! calculated parameter during initialization); the trim and reference derivatives are
//! published as calculated parameters. In Model Exchange the turbulence and sensor noise
//! are off: wind comes only from the wind inputs.

pub mod structure;
pub mod variables;

use fmi2_export::{
    DefaultExperiment, Fmi2Model, FmuKind, InstanceInfo, Logger, ModelError, ModelInfo, VarType,
    VariableTable,
};
use serde::{Deserialize, Serialize};

use variables::{ExtraOutput, FAULTS, SETTINGS, SWITCHES, Slot, TRIM, VARIABLES};
use xcell::params::Params;
use xcell::plant::{Plant, PlantConfig};
use xcell::state::*;
use xcell::yaw_gyro::YawGyro;

/// The GUID of `modelDescription/heli/modelDescription.xml`.
pub const GUID: &str = "{6c1a0f1e-58b2-4e0c-9d1a-7e3b2a6f0c01}";

/// The scenario settings: the plant's configuration and the heading-lock gyro's (read and
/// written through [`variables::SETTINGS`] and [`variables::SWITCHES`]).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Scenario {
    /// Heading-lock gyro gains and switch.
    pub gyro: YawGyro,
    /// Trim speed, altitude, turbulence, noise, integration step, seed.
    pub config: PlantConfig,
}

/// The FMU model: parameters and inputs as set by the importer, and the plant once trimmed.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct HeliFmu {
    kind: FmuKind,
    params: Params,
    scenario: Scenario,
    controls: Controls,
    faults: Faults,
    wind_ned: [f64; 3],
    /// Cyclic transport delays [lon, lat] (s).
    delays: [f64; 2],
    start_time: f64,
    plant: Option<Plant>,
    outputs_stale: bool,
}

impl HeliFmu {
    fn is_me(&self) -> bool {
        self.kind == FmuKind::ModelExchange
    }

    /// The trimmed plant, building it from the current parameters if needed.
    fn plant(&mut self, log: &mut Logger) -> Result<&mut Plant, ModelError> {
        if self.plant.is_none() {
            let mut config = self.scenario.config.clone();
            if self.is_me() {
                config.turbulence_w20 = 0.0;
                config.sensor_noise = 0.0;
                config.imu_suspension = false;
            }
            let plant = Plant::new(self.params.clone(), self.scenario.gyro, config, self.faults)
                .map_err(|e| ModelError::Failed(format!("trim failed: {e}")))?;
            let t = plant.trim_point();
            log.debug("logTrim", || {
                format!(
                    "trimmed at {} m/s: phi {:.4} rad, theta {:.4} rad, collective {:.4} rad, throttle {:.3}, residual {:.1e}",
                    t.speed, t.phi, t.theta, t.actuators.col, t.actuators.throttle, t.residual
                )
            });
            self.plant = Some(plant);
            self.outputs_stale = true;
        }
        self.plant
            .as_mut()
            .ok_or_else(|| ModelError::Failed("the plant could not be built".into()))
    }

    /// The plant with the inputs the importer set (trimmed first if needed).
    fn with_inputs(&mut self, log: &mut Logger) -> Result<&mut Plant, ModelError> {
        let (controls, faults, wind, start) =
            (self.controls, self.faults, self.wind_ned, self.start_time);
        let delays = self.delays;
        let fresh = self.plant.is_none();
        let plant = self.plant(log)?;
        if fresh {
            plant.set_time(start);
        }
        plant.controls = controls;
        plant.faults = faults;
        plant.wind_ned = wind;
        plant.cyclic_delay.delay = delays;
        Ok(plant)
    }

    /// The plant with its inputs and outputs up to date (for reading).
    fn sync(&mut self, log: &mut Logger) -> Result<&mut Plant, ModelError> {
        let (stale, me) = (self.outputs_stale, self.is_me());
        self.outputs_stale = false;
        let plant = self.with_inputs(log)?;
        if stale {
            plant.refresh_outputs(!me);
        }
        Ok(plant)
    }

    fn read_real(&mut self, slot: Slot, log: &mut Logger) -> Result<f64, ModelError> {
        Ok(match slot {
            Slot::Control(i) => self.controls.to_array()[i],
            Slot::Fault(i) => FAULTS[i].real(&self.faults).unwrap_or(0.0),
            Slot::Wind(i) => self.wind_ned[i],
            Slot::Delay(i) => self.delays[i],
            Slot::Setting(i) => SETTINGS[i].real(&self.scenario).unwrap_or(0.0),
            Slot::Vehicle(i) => self.params.get(i).unwrap_or(0.0),
            Slot::Sensed(i) => self.sync(log)?.outputs().sensed[i],
            Slot::Truth(i) => self.sync(log)?.outputs().truth[i],
            Slot::State(i) => self.sync(log)?.state()[i],
            Slot::Derivative(i) => {
                let plant = self.sync(log)?;
                let mut dx = [0.0; N_PLANT];
                plant.plant_derivatives(&mut dx);
                dx[i]
            }
            Slot::Extra(e) => extra(self.sync(log)?, e),
            Slot::Trim(i) => (TRIM[i].read)(self.plant(log)?.trim_point()),
            Slot::Reference(i) => self
                .plant(log)?
                .reference_derivatives()
                .get(i)
                .map(|d| d.value)
                .unwrap_or(0.0),
            Slot::InEffect(i) => self
                .with_inputs(log)?
                .derivatives_in_effect()
                .get(i)
                .map(|d| d.value)
                .unwrap_or(0.0),
            // Integer and Boolean variables: not read as Real.
            Slot::Switch(_) | Slot::Seed => 0.0,
        })
    }
}

fn extra(plant: &Plant, e: ExtraOutput) -> f64 {
    let o = plant.outputs();
    let af = &o.airframe;
    match e {
        ExtraOutput::Thrust => af.thrust,
        ExtraOutput::MainRotorTorque => af.main_torque,
        ExtraOutput::TailRotorThrust => -af.tail_force,
        ExtraOutput::EnginePower => af.engine_power,
        ExtraOutput::Throttle => o.actuators.throttle,
        ExtraOutput::ServoLon => o.actuators.lon,
        ExtraOutput::ServoLat => o.actuators.lat,
        ExtraOutput::ServoCol => o.actuators.col,
        ExtraOutput::ServoTail => o.actuators.tail,
        ExtraOutput::GustU => o.gust[0],
        ExtraOutput::GustV => o.gust[1],
        ExtraOutput::GustW => o.gust[2],
        ExtraOutput::Airspeed => af.airspeed,
        ExtraOutput::InflowRatio => af.lambda0,
    }
}

fn step_failure(e: xcell::plant::StepError) -> ModelError {
    ModelError::Discard(e.to_string())
}

impl Fmi2Model for HeliFmu {
    const MODEL_IDENTIFIER: &'static str = "heli";
    const GUID: &'static str = GUID;
    const SUPPORTS_MODEL_EXCHANGE: bool = true;
    const SUPPORTS_CO_SIMULATION: bool = true;
    const LOG_CATEGORIES: &'static [&'static str] = &["logTrim"];
    const N_STATES: usize = N_PLANT;

    fn variables() -> &'static VariableTable {
        &VARIABLES.table
    }

    fn model_info() -> ModelInfo {
        ModelInfo {
            description: "MIT X-Cell .60 miniature helicopter: nonlinear 6-DOF plant of Kantue (2011) ch. 2 after Gavrilets, Mettler and Feron (2003), trimmed at initialization",
            version: env!("CARGO_PKG_VERSION"),
            default_experiment: DefaultExperiment {
                start: 0.0,
                stop: 60.0,
                step: 0.02,
            },
            provides_directional_derivative: false,
        }
    }

    fn check_restored(&self) -> Result<(), String> {
        let Some(plant) = &self.plant else {
            return Ok(());
        };
        if plant.helicopter().params != self.params {
            return Err("the plant's parameters are not the FMU's".into());
        }
        // The substep count of a step is h / integration_step: a corrupted step would spin.
        let step = plant.config().integration_step;
        if let Some(why) = VARIABLES
            .table
            .by_name("integration_step")
            .and_then(|spec| spec.value_refusal(step))
        {
            return Err(format!("the plant's integration_step = {step}: {why}"));
        }
        if !plant.state().iter().all(|x| x.is_finite()) {
            return Err("non-finite plant state".into());
        }
        plant.cyclic_delay.check()?;
        Ok(())
    }

    fn instantiate(info: &InstanceInfo) -> Result<Self, ModelError> {
        Ok(Self {
            kind: info.kind,
            params: Params::default(),
            scenario: Scenario::default(),
            controls: Controls::default(),
            faults: Faults::default(),
            wind_ned: [0.0; 3],
            delays: [0.0; 2],
            start_time: 0.0,
            plant: None,
            outputs_stale: true,
        })
    }

    fn setup_experiment(
        &mut self,
        start_time: f64,
        _stop_time: Option<f64>,
        _tolerance: Option<f64>,
    ) {
        self.start_time = start_time;
    }

    fn exit_initialization_mode(&mut self, log: &mut Logger) -> Result<(), ModelError> {
        self.sync(log).map(|_| ())
    }

    fn get_real(
        &mut self,
        vrs: &[u32],
        values: &mut [f64],
        log: &mut Logger,
    ) -> Result<(), ModelError> {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            let slot = VARIABLES
                .slot(VarType::Real, *vr)
                .ok_or_else(|| ModelError::Failed(format!("no Real variable {vr}")))?;
            *out = self.read_real(slot, log)?;
        }
        Ok(())
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) {
        for (vr, &v) in vrs.iter().zip(values) {
            let Some(slot) = VARIABLES.slot(VarType::Real, *vr) else {
                continue;
            };
            match slot {
                Slot::Control(i) => {
                    let mut c = self.controls.to_array();
                    c[i] = v;
                    self.controls = Controls::from_array(c);
                }
                Slot::Fault(i) => {
                    FAULTS[i].set_real(&mut self.faults, v);
                }
                Slot::Wind(i) => self.wind_ned[i] = v,
                Slot::Delay(i) => self.delays[i] = v,
                Slot::Setting(i) => {
                    SETTINGS[i].set_real(&mut self.scenario, v);
                    self.plant = None;
                }
                Slot::Vehicle(i) => {
                    if let Some(p) = self.params.get_mut(i) {
                        *p = v;
                    }
                    self.plant = None;
                }
                // Outputs, states, derivatives and calculated parameters are refused by the
                // export layer before they get here.
                _ => {}
            }
        }
        self.outputs_stale = true;
    }

    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), ModelError> {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            *out = match VARIABLES.slot(VarType::Integer, *vr) {
                Some(Slot::Seed) => self.scenario.config.seed as i32,
                _ => return Err(ModelError::Failed(format!("no Integer variable {vr}"))),
            };
        }
        Ok(())
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) {
        for (vr, &v) in vrs.iter().zip(values) {
            if let Some(Slot::Seed) = VARIABLES.slot(VarType::Integer, *vr) {
                self.scenario.config.seed = v.max(0) as u64;
                self.plant = None;
            }
        }
    }

    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), ModelError> {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            *out = match VARIABLES.slot(VarType::Boolean, *vr) {
                Some(Slot::Switch(i)) => SWITCHES[i].boolean(&self.scenario).unwrap_or(false),
                _ => return Err(ModelError::Failed(format!("no Boolean variable {vr}"))),
            };
        }
        Ok(())
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) {
        for (vr, &v) in vrs.iter().zip(values) {
            match VARIABLES.slot(VarType::Boolean, *vr) {
                Some(Slot::Switch(i)) => {
                    SWITCHES[i].set_boolean(&mut self.scenario, v);
                }
                _ => continue,
            }
            self.plant = None;
        }
    }

    fn do_step(&mut self, _t: f64, h: f64, log: &mut Logger) -> Result<(), ModelError> {
        // The step samples the outputs at its end; refreshing them before it would be waste.
        self.with_inputs(log)?.step(h).map_err(step_failure)?;
        self.outputs_stale = false;
        Ok(())
    }

    fn set_time(&mut self, t: f64) {
        self.start_time = t;
        if let Some(plant) = self.plant.as_mut() {
            plant.set_time(t);
        }
        self.outputs_stale = true;
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) {
        if let Some(plant) = self.plant.as_ref() {
            x.copy_from_slice(plant.state());
        }
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        if let Some(plant) = self.plant.as_mut() {
            let mut state = [0.0; N_PLANT];
            state.copy_from_slice(x);
            let t = plant.time();
            plant.set_state(&state, t);
        }
        self.outputs_stale = true;
    }

    fn get_derivatives(&mut self, dx: &mut [f64], log: &mut Logger) -> Result<(), ModelError> {
        let plant = self.sync(log)?;
        let mut d = [0.0; N_PLANT];
        plant.plant_derivatives(&mut d);
        if let Some(i) = d.iter().position(|v| !v.is_finite()) {
            return Err(ModelError::Failed(format!(
                "derivative of {} is {} at the states set",
                STATE_NAMES[i], d[i]
            )));
        }
        dx.copy_from_slice(&d);
        Ok(())
    }

    fn get_nominals_of_continuous_states(&mut self, x: &mut [f64]) {
        x.copy_from_slice(&STATE_NOMINALS);
    }
}
