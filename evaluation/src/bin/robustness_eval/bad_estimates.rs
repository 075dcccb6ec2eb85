//! Deliberately bad estimates fed to the shipped controller with `.ok` true: what the gate
//! let in and whether the loop held.

use std::fmt::Write as _;
use std::path::Path;

use evaluation::EvalError;
use evaluation::closed_loop_cases::{Extras, FAULT_TIME, SPEEDS, VARIANTS, fault_error};
use evaluation::loop_metrics::{Axis, rms_following_error};
use evaluation::robustness::bad_estimates::{
    CORRUPTIONS, DERIVATIVES, case, gate_record, record, signals,
};
use evaluation::robustness::fly;
use evaluation::sim_margins::SETTLED_RMS;

use super::write;

/// The last doublet ends at 34 s; from here the loop must have settled (s).
const SETTLED_FROM: f64 = 36.0;

/// Flies every corruption at every speed; writes `bad_estimates.md`.
pub fn study(ssp: &Path, out: &Path) -> Result<(), EvalError> {
    let nn = &VARIANTS[3];
    let mut md = format!(
        "# Bad estimates\n\nFrom t = {FAULT_TIME} s the estimator's output for one control derivative reaches nnrfc.fmu replaced (cosim `set` signals on `nnrfc.<name>` and `nnrfc.<name>.ok` = true) by a multiple of the derivative in effect, or by one oscillating about it; the shipped controller flies 5° doublets in roll and pitch (2 s halves) at 2, 10, 22 and 30 s, no excitation, calm air, 40 s. Held: completed, within 30°, and the RMS model-following error from {SETTLED_FROM} s at most {:.1}° on both axes. 'In use': the controller's `model.<name>` over the derivative in effect, from {FAULT_TIME} s; 'gain factor': the range of (true spring × true control)/(spring × control in use) on that axis, the factor on the inversion's gain against the right one (compare the gains the loop holds by simulation, `margins.md`). Command: `cargo run --release -p evaluation --bin robustness-eval -- --only bad-estimates`.\n\n| speed | derivative | corrupted to | held | max ° | RMS after, axis ° | without corruption ° | in use / true | gain factor |\n|---|---|---|---|---|---|---|---|---|\n",
        SETTLED_RMS.to_degrees()
    );
    let extras = Extras {
        no_excitation: true,
        record: record(),
        ..Extras::default()
    };
    for speed in SPEEDS {
        for (derivative, axis) in DERIVATIVES {
            let nominal_case = case(speed, derivative, axis, CORRUPTIONS[0]);
            let nominal = fly(ssp, &nominal_case, nn, &extras, None)?;
            let at = nominal
                .table
                .times
                .iter()
                .position(|&t| t >= FAULT_TIME)
                .unwrap_or(0);
            let truth = nominal.table.column(&format!("heli.truth.{derivative}"))?[at];
            let reference = fault_error(&nominal_case, &nominal.metrics);
            for corruption in CORRUPTIONS {
                let c = case(speed, derivative, axis, corruption);
                let bad = Extras {
                    toml: signals(derivative, truth, corruption),
                    ..extras.clone()
                };
                let flight = fly(ssp, &c, nn, &bad, None)?;
                let end = flight.table.times.last().copied().unwrap_or(0.0) + 1e-9;
                let settled = [Axis::Roll, Axis::Pitch].iter().all(|&a| {
                    rms_following_error(&flight.table, a, SETTLED_FROM, end)
                        .is_ok_and(|r| r <= SETTLED_RMS)
                });
                let held = flight.metrics.safe && settled;
                let gate = gate_record(&flight.table, derivative, axis)?;
                let _ = writeln!(
                    md,
                    "| {speed} | {derivative} | {} | {} | {:.1} | {:.3} | {reference:.3} | {:.2}–{:.2} | {:.2}–{:.2} |",
                    corruption.name(),
                    if held { "yes" } else { "**no**" },
                    flight.metrics.largest_excursion_deg,
                    fault_error(&c, &flight.metrics),
                    gate.min_ratio,
                    gate.max_ratio,
                    gate.smallest_gain_factor,
                    gate.largest_gain_factor
                );
                eprintln!(
                    "robustness-eval: bad estimate {speed} m/s {derivative} {}: held {held}, gain factor {:.2}",
                    corruption.name(),
                    gate.largest_gain_factor
                );
            }
        }
    }
    write(out, "bad_estimates.md", &md)
}
