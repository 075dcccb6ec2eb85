//! Gain margins by simulation from trained states: the shipped controller flies a noisy
//! 10° case to its end (the network trained in turbulence, the estimates as the closed-loop
//! data gave them), then the lateral cyclic's effectiveness steps to k and the loop flies on
//! 20 s more without manoeuvres or excitation; held or lost, k by k.

use std::fmt::Write as _;
use std::path::Path;

use evaluation::EvalError;
use evaluation::closed_loop_cases::{DURATION, Extras, SPEEDS, VARIANTS, attitude_case};
use evaluation::loop_metrics::{Axis, rms_following_error};
use evaluation::parallel;
use evaluation::robustness::fly;
use master::tabular::markdown_header;

use super::write;

/// The gains put at the lateral actuator when the case ends.
const GAINS: [f64; 9] = [0.5, 1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.5, 3.0];
/// How long the loop flies on after the gain steps (s).
const AFTER: f64 = 20.0;
/// The roll RMS error over the last half of that, at most this for the loop to hold (°).
const HELD_RMS_DEG: f64 = 0.5;
/// The largest roll attitude for the loop to hold (°).
const HELD_ATTITUDE_DEG: f64 = 30.0;

/// One flight's outcome: roll RMS error over the last half after the step, peak |φ| (°).
struct Outcome {
    rms_deg: f64,
    peak_deg: f64,
    completed: bool,
}

impl Outcome {
    fn held(&self) -> bool {
        self.completed && self.rms_deg <= HELD_RMS_DEG && self.peak_deg <= HELD_ATTITUDE_DEG
    }
}

/// Flies every trained state and gain; writes `trained_gains.md`.
pub fn study(ssp: &Path, out: &Path) -> Result<(), EvalError> {
    let jobs: Vec<(f64, bool, f64)> = SPEEDS
        .iter()
        .flat_map(|&speed| [true, false].map(|excitation| (speed, excitation)))
        .flat_map(|(speed, excitation)| GAINS.map(|k| (speed, excitation, k)))
        .collect();
    let outcomes = parallel::map(
        &jobs,
        |&(speed, excitation, k)| -> Result<Outcome, EvalError> {
            let extras = Extras {
                no_excitation: !excitation,
                stop: Some(DURATION + AFTER),
                toml: format!(
                    "\n[[fault]]\ntarget = \"heli.eff_lat\"\ntime = {DURATION:?}\nvalue = {k:?}\n"
                ),
                ..Extras::default()
            };
            let flight = fly(
                ssp,
                &attitude_case(speed, 10.0, true),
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
        },
    )
    .into_iter()
    .collect::<Result<Vec<_>, _>>()?;
    let mut md = format!(
        "# Gains from trained states\n\nThe shipped controller flies the noisy 10° steps and doublets (W20 7.6 m/s, 5% noise) for {DURATION} s, with the square-wave excitation or without it; then `heli.eff_lat` steps to k and the loop flies {AFTER} s more, no manoeuvres, no excitation, the estimator and the adaptation running (so a k the estimator identifies is compensated). Held: the run completes, |φ| stays within {HELD_ATTITUDE_DEG}° and the roll RMS model-following error over the last {} s is at most {HELD_RMS_DEG}°. Each cell: held or **lost**, that RMS and the peak |φ| (°). Goal (issue 11): k from 0.5 to 2 held. Command: `cargo run --release -p evaluation --bin robustness-eval -- --only trained-gains`.\n\n",
        AFTER / 2.0
    );
    let titles = ["speed", "excitation"].map(String::from).into_iter();
    md.push_str(&markdown_header(
        &titles
            .chain(GAINS.map(|k| format!("k {k}")))
            .collect::<Vec<_>>(),
    ));
    for (row, chunk) in outcomes.chunks(GAINS.len()).enumerate() {
        let (speed, excitation, _) = jobs[row * GAINS.len()];
        let _ = write!(
            md,
            "| {speed} | {} |",
            if excitation { "on" } else { "off" }
        );
        for o in chunk {
            let verdict = if o.held() { "held" } else { "**lost**" };
            let _ = write!(md, " {verdict} {:.2} / {:.1} |", o.rms_deg, o.peak_deg);
        }
        md.push('\n');
        eprintln!("robustness-eval: trained gains {speed} m/s excitation {excitation} done");
    }
    write(out, "trained_gains.md", &md)
}
