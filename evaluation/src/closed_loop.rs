//! The closed loop of plant, estimator and controller as plain library calls at the
//! communication rate: the direct-call peer of the co-simulation in `bench-nnrfc`.

use std::time::Instant;

use fmu_estimator::{Config as EstimatorConfig, Estimator};
use fmu_nnrfc::controller::Commands;
use fmu_nnrfc::derivatives::NAMES;
use fmu_nnrfc::gate::Estimate;
use fmu_nnrfc::{Config, Controller, Measurements};
use xcell::plant::{Plant, PlantConfig};
use xcell::yaw_gyro::YawGyro;
use xcell::{Controls, Faults, Params};

use crate::EvalError;

/// Communication step (s).
pub const STEP: f64 = 0.02;

/// A fault switched on at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaultEvent {
    /// When (s).
    pub time: f64,
    /// The faults from then on.
    pub faults: Faults,
}

/// One closed-loop run.
#[derive(Debug, Clone)]
pub struct Run {
    /// Plant settings (speed, turbulence, noise, seed).
    pub plant: PlantConfig,
    /// Controller settings.
    pub controller: Config,
    /// Estimator settings, or none (the controller runs on a priori derivatives).
    pub estimator: Option<EstimatorConfig>,
    /// Attitude commands as perturbations from trim (rad) at a time (s).
    pub commands: fn(f64) -> [f64; 2],
    /// Excitation added to the cyclic (rad) at a time, so the estimator sees information.
    pub excitation: fn(f64) -> [f64; 2],
    /// Fault, if any.
    pub fault: Option<FaultEvent>,
    /// Duration (s).
    pub duration: f64,
}

/// What a run recorded at each communication point.
#[derive(Debug, Clone, Default)]
pub struct Trace {
    /// Time (s).
    pub time: Vec<f64>,
    /// Commanded attitude [φ_ref, θ_ref] (rad, absolute).
    pub command: Vec<[f64; 2]>,
    /// True attitude [φ, θ] (rad).
    pub attitude: Vec<[f64; 2]>,
    /// Reference model attitude [φ_rm, θ_rm] (rad).
    pub reference: Vec<[f64; 2]>,
    /// Cyclic applied [δ_lon, δ_lat] (rad).
    pub cyclic: Vec<[f64; 2]>,
    /// Adaptive element output [roll, pitch] (rad/s³).
    pub nu_ad: Vec<[f64; 2]>,
    /// Derivatives in use by the inversion ([`NAMES`] order).
    pub model: Vec<[f64; 6]>,
    /// Wall time of each controller step (ns).
    pub controller_ns: Vec<u64>,
    /// Wall time of each estimator step (ns; empty without an estimator).
    pub estimator_ns: Vec<u64>,
    /// Where the run stopped early, if it did.
    pub failure: Option<String>,
}

fn elapsed_ns(since: Instant) -> u64 {
    u64::try_from(since.elapsed().as_nanos()).unwrap_or(u64::MAX)
}

/// Flies `run`; an error when the plant does not trim or a setting is refused.
pub fn fly(run: &Run) -> Result<Trace, EvalError> {
    let model = |e: &dyn std::fmt::Display| EvalError::Model(e.to_string());
    let mut plant = Plant::new(
        Params::default(),
        YawGyro::default(),
        run.plant.clone(),
        Faults::default(),
    )
    .map_err(|e| model(&e))?;
    let mut controller = Controller::new(run.controller.clone()).map_err(|e| model(&e))?;
    let mut estimator = match run.estimator.clone() {
        Some(c) => Some(Estimator::new(c).map_err(|e| model(&e))?),
        None => None,
    };
    let trim = controller.apriori().trim;
    let steps = (run.duration / STEP).round() as usize;
    let mut trace = Trace::default();
    let mut estimates = [None; 6];
    for k in 0..steps {
        let t = k as f64 * STEP;
        if let Some(f) = run.fault
            && t >= f.time
        {
            plant.faults = f.faults;
        }
        let s = plant.outputs().sensed;
        let truth = plant.outputs().truth;
        let m = Measurements {
            phi: s[3],
            theta: s[4],
            p: s[6],
            q: s[7],
            a1: s[9],
            b1: s[10],
            p_dot: s[14],
            q_dot: s[15],
        };
        let c = (run.commands)(t);
        let commands = Commands {
            phi_ref: c[0],
            theta_ref: c[1],
            excitation: (run.excitation)(t),
        };
        let clock = Instant::now();
        let out = controller.step(&m, &commands, &estimates, STEP);
        trace.controller_ns.push(elapsed_ns(clock));
        let cyclic = [out.delta_lon, out.delta_lat];
        trace.time.push(t);
        trace.command.push([trim.phi + c[0], trim.theta + c[1]]);
        trace.attitude.push([truth[3], truth[4]]);
        trace.reference.push(out.reference);
        trace.cyclic.push(cyclic);
        trace.nu_ad.push(out.nu_ad);
        trace.model.push(controller.model().to_array());
        let controls = Controls {
            lon: cyclic[0],
            lat: cyclic[1],
            ..Controls::default()
        };
        if let Some(est) = estimator.as_mut() {
            // Network inputs: u v w p q r phi theta a1 b1 and the five deltas.
            let inputs = [
                s[0], s[1], s[2], s[6], s[7], s[8], s[3], s[4], s[9], s[10], cyclic[0], cyclic[1],
                0.0, 0.0, 0.0,
            ];
            let channels = [s[11], s[12], s[13], s[14], s[15], s[16], s[17], s[18]];
            let clock = Instant::now();
            est.step(&inputs, &channels, STEP);
            trace.estimator_ns.push(elapsed_ns(clock));
            let outs = est.outputs();
            let signals = fmu_estimator::signals::DERIVATIVES;
            estimates = NAMES.map(|name| {
                signals
                    .iter()
                    .position(|d| d.name == name)
                    .map(|i| Estimate {
                        value: outs[i].value,
                        ok: outs[i].ok,
                        ci95: outs[i].ci95_fit,
                    })
            });
        }
        plant.controls = controls;
        if let Err(e) = plant.step(STEP) {
            trace.failure = Some(e.to_string());
            break;
        }
    }
    Ok(trace)
}
