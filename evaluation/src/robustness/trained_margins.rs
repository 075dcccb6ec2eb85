//! A gain or a delay at an actuator from a state trained in turbulence: the shipped
//! controller flies a noisy case to its end (the network trained in turbulence, the
//! estimates as the closed-loop data gave them), then the cyclic's effectiveness steps to k,
//! or its transport delay to τ, and the loop flies on without manoeuvres or excitation;
//! held or lost, judged on the attitude loops that actuator drives.

use std::path::Path;

use crate::EvalError;
use crate::closed_loop_cases::{DURATION, Extras, VARIANTS, attitude_case};
use crate::loop_metrics::{axis_excursion_from, rms_following_error};
use crate::robustness::fly;
use crate::sim_margins::{Actuator, Perturbation};

/// How long the loop flies on after the gain steps (s).
pub const AFTER: f64 = 20.0;
/// The RMS error of each judged loop over the last half of [`AFTER`], at most this for the
/// loop to hold (°).
pub const HELD_RMS_DEG: f64 = 0.5;
/// The largest excursion from trim of each judged loop's attitude for the loop to hold (°).
pub const HELD_ATTITUDE_DEG: f64 = 30.0;

/// One flight's outcome after the step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// Largest RMS model-following error of the judged loops over the last half of
    /// [`AFTER`] (°; infinite if the run ended early).
    pub rms_deg: f64,
    /// Largest excursion of φ or θ from trim of the judged loops after the step (°).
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

/// Where and what a trained-state flight inserts when its case ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// The actuator it goes in (and the loops judged).
    pub actuator: Actuator,
    /// A gain on its effectiveness or a transport delay.
    pub perturbation: Perturbation,
}

/// Flies the noisy case of `degrees` (°) steps and doublets at `speed` (m/s) with the
/// excitation on or off, then inserts `step` and flies [`AFTER`] s more; `seed` replaces
/// the case's turbulence and noise seed when given.
pub fn fly_step(
    ssp: &Path,
    speed: f64,
    degrees: f64,
    excitation: bool,
    step: Step,
    seed: Option<u64>,
) -> Result<Outcome, EvalError> {
    let toml = step
        .perturbation
        .plant_inputs(step.actuator)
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
    // The last half after the step, the final sample included.
    let (from, to) = (DURATION + AFTER / 2.0, DURATION + AFTER + 1e-6);
    let (mut peak, mut rms) = (0.0f64, 0.0f64);
    for &axis in step.actuator.loops() {
        peak = peak.max(axis_excursion_from(t, axis, DURATION)?);
        // A run that ended early has no samples there (NaN): it did not hold.
        let r = rms_following_error(t, axis, from, to)?;
        rms = rms.max(if r.is_nan() { f64::INFINITY } else { r });
    }
    Ok(Outcome {
        rms_deg: rms.to_degrees(),
        peak_deg: peak.to_degrees(),
        completed: flight.metrics.completed,
    })
}
