//! The broken-loop sine sweep through cosim for the shipped controller (adaptation on, the
//! estimator running) and for plain DI, side by side.

use std::fmt::Write as _;
use std::path::Path;

use evaluation::EvalError;
use evaluation::closed_loop_cases::SPEEDS;
use evaluation::cosim::run_master;
use evaluation::loop_metrics::Axis;
use evaluation::loop_sweep::{FREQUENCIES, SweepMargins, loop_transfer, margins, scenario_with};
use evaluation::paths::workspace_root;

use super::{opt, write};

/// The controllers swept: name and `nnrfc` parameters.
const CONTROLLERS: [(&str, &[(&str, &str)]); 2] = [
    ("NN-RFC (shipped)", &[]),
    (
        "plain DI",
        &[("use_estimates", "false"), ("adaptation", "false")],
    ),
];

/// The sweep of one controller, speed and axis.
fn sweep(
    ssp: &Path,
    speed: f64,
    axis: Axis,
    parameters: &[(&str, &str)],
) -> Result<SweepMargins, EvalError> {
    let dir = workspace_root().join("scenarios");
    let mut points = Vec::with_capacity(FREQUENCIES.len());
    for w in FREQUENCIES {
        let run = run_master(ssp, &scenario_with(speed, axis, w, parameters), &dir)?;
        points.push((w, loop_transfer(&run.table, axis, w)?));
    }
    Ok(margins(&points))
}

/// Sweeps both controllers at every speed and axis; writes `sweep.md`.
pub fn study(ssp: &Path, out: &Path) -> Result<(), EvalError> {
    let mut md = String::from(
        "# Broken-loop sweep, shipped controller and plain DI\n\nA sine of 0.002 rad at the loop break (`excitation_lat` / `excitation_lon`), 17 frequencies 0.5–40 rad/s, 10 periods each (at least 12 s), no other input; L(jω) = −C/U fitted over the last 60%. The shipped controller runs with its estimates and adaptation on and the estimator connected (the sweep is its only excitation). Command: `cargo run --release -p evaluation --bin robustness-eval -- --only sweep`.\n\n| speed | axis | controller | ωc rad/s | PM ° | GM dB | phase crossover rad/s | specs |\n|---|---|---|---|---|---|---|---|\n",
    );
    for speed in SPEEDS {
        for axis in [Axis::Roll, Axis::Pitch] {
            for (name, parameters) in CONTROLLERS {
                let m = sweep(ssp, speed, axis, parameters)?;
                let met = m.gain_margin_db.is_none_or(|g| g >= 6.0)
                    && m.phase_margin.is_some_and(|p| p >= 45.0)
                    && m.crossover.is_some_and(|w| w <= 10.0);
                let _ = writeln!(
                    md,
                    "| {speed} | {} | {name} | {} | {} | {} | {} | {} |",
                    axis.name(),
                    opt(m.crossover, 2),
                    opt(m.phase_margin, 1),
                    opt(m.gain_margin_db, 1),
                    opt(m.phase_crossover, 1),
                    if met { "met" } else { "**not met**" }
                );
                eprintln!(
                    "robustness-eval: sweep {speed} m/s {} {name}: {m:?}",
                    axis.name()
                );
            }
        }
    }
    write(out, "sweep.md", &md)
}
