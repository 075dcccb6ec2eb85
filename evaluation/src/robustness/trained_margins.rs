//! A gain or a delay at the lateral actuator from a state trained in turbulence: the shipped
//! controller flies a noisy case to its end (the network trained in turbulence, the
//! estimates as the closed-loop data gave them), then the lateral cyclic's effectiveness
//! steps to k, or its transport delay to τ, and the loop flies on without manoeuvres or
//! excitation; held or lost.

use std::path::Path;

use crate::EvalError;
use crate::closed_loop_cases::{DURATION, Extras, VARIANTS, attitude_case};
use crate::loop_metrics::{Axis, rms_following_error};
use crate::robustness::fly;
use crate::sim_margins::{Actuator, Perturbation};

/// How long the loop flies on after the gain steps (s).
pub const AFTER: f64 = 20.0;
/// The roll RMS error over the last half of [`AFTER`], at most this for the loop to hold (°).
pub const HELD_RMS_DEG: f64 = 0.5;
/// The largest roll attitude for the loop to hold (°).
pub const HELD_ATTITUDE_DEG: f64 = 30.0;

/// One flight's outcome after the step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// Roll RMS model-following error over the last half of [`AFTER`] (°; infinite if the
    /// run ended early).
    pub rms_deg: f64,
    /// Largest |φ| after the step (°).
    pub peak_deg: f64,
    /// Whether the run reached its stop time.
    pub completed: bool,
}

impl Outcome {
    /// Whether the loop held: completed, within [`HELD_ATTITUDE_DEG`] and at most
    /// [`HELD_RMS_DEG`] RMS.
    pub fn held(&self) -> bool {
        self.completed && self.rms_deg <= HELD_RMS_DEG && self.peak_deg <= HELD_ATTITUDE_DEG
    }
}

/// Flies the noisy case of `degrees` (°) steps and doublets at `speed` (m/s) with the
/// excitation on or off, then inserts `step` at the lateral actuator (a gain on its
/// effectiveness or a transport delay) and flies [`AFTER`] s more; `seed` replaces the case's
/// turbulence and noise seed when given.
pub fn fly_step(
    ssp: &Path,
    speed: f64,
    degrees: f64,
    excitation: bool,
    step: Perturbation,
    seed: Option<u64>,
) -> Result<Outcome, EvalError> {
    let toml = step
        .plant_inputs(Actuator::Lateral)
        .iter()
        .map(|(target, value)| {
            format!("\n[[fault]]\ntarget = \"{target}\"\ntime = {DURATION:?}\nvalue = {value:?}\n")
        })
        .collect();
    let extras = Extras {
        no_excitation: !excitation,
        stop: Some(DURATION + AFTER),
        toml,
        parameters: seed
            .map(|s| vec![("heli.seed".to_string(), s.to_string())])
            .unwrap_or_default(),
        ..Extras::default()
    };
    let flight = fly(
        ssp,
        &attitude_case(speed, degrees, true),
        &VARIANTS[3],
        &extras,
        None,
    )?;
    let t = &flight.table;
    let phi = t.column("heli.truth.phi")?;
    let peak = t
        .times
        .iter()
        .zip(&phi)
        .filter(|(time, _)| **time >= DURATION)
        .fold(0.0f64, |peak, (_, p)| peak.max(p.to_degrees().abs()));
    // The last half after the step, the final sample included.
    let (from, to) = (DURATION + AFTER / 2.0, DURATION + AFTER + 1e-6);
    let rms = rms_following_error(t, Axis::Roll, from, to)?;
    Ok(Outcome {
        rms_deg: if rms.is_nan() {
            f64::INFINITY
        } else {
            rms.to_degrees()
        },
        peak_deg: peak,
        completed: flight.metrics.completed,
    })
}
