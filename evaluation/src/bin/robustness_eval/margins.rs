//! Gain and time-delay margins by simulation (bisection) for the shipped controller and
//! plain DI at every speed and actuator.

use std::fmt::Write as _;
use std::path::Path;

use evaluation::EvalError;
use evaluation::closed_loop_cases::SPEEDS;
use evaluation::paths::workspace_root;
use evaluation::sim_margins::{
    Actuator, DURATION, Flown, SETTLED_FROM, SETTLED_RMS, Search, margins,
};

use super::write;

/// The goals: gains from 0.5 to 2 held, and a delay of 0.1 s.
const GOAL_GAIN: [f64; 2] = [0.5, 2.0];
const GOAL_DELAY: f64 = 0.1;

/// Bisects every case; writes `margins.md`.
pub fn study(ssp: &Path, out: &Path) -> Result<(), EvalError> {
    let dir = workspace_root().join("scenarios");
    let search = Search::default();
    let mut md = format!(
        "# Margins by simulation\n\nA gain k on the cyclic (heli.fmu's `eff_lat`/`eff_lon`) or a pure delay (`delay_lat`/`delay_lon`) at one actuator or both, while the loop flies 5° doublets in roll (from 2 s) and pitch (from 7 s), 1 s halves, {DURATION} s, no excitation. The loop holds when the run completes, the attitude stays within 30° and the RMS model-following error from {SETTLED_FROM} s is at most {:.1}° on both axes. Bisection to k ± {} and {} ms, between k = {} and {} and delays up to {} ms; 'held' when the bound itself held. Goals: k from {} to {} held and a delay margin of at least {} ms. Command: `cargo run --release -p evaluation --bin robustness-eval -- --only margins`.\n\n| speed | actuator | controller | k up | k down | delay margin ms | goals |\n|---|---|---|---|---|---|---|\n",
        SETTLED_RMS.to_degrees(),
        search.k_tolerance,
        1e3 * search.delay_tolerance,
        search.k_min,
        search.k_max,
        1e3 * search.delay_max,
        GOAL_GAIN[0],
        GOAL_GAIN[1],
        1e3 * GOAL_DELAY
    );
    for speed in SPEEDS {
        for actuator in [Actuator::Lateral, Actuator::Longitudinal, Actuator::Both] {
            for flown in [
                Flown::shipped(),
                Flown::frozen_derivatives(),
                Flown::plain_di(),
            ] {
                let m = margins(ssp, &dir, speed, &flown, actuator, &search)?;
                let met = m.gain_up.is_none_or(|k| k > GOAL_GAIN[1])
                    && m.gain_down.is_none_or(|k| k < GOAL_GAIN[0])
                    && m.delay.is_none_or(|d| d > GOAL_DELAY);
                let show = |x: Option<f64>, held: String| x.map_or(held, |v| format!("{v:.2}"));
                let _ = writeln!(
                    md,
                    "| {speed} | {} | {} | {} | {} | {} | {} |",
                    actuator.name(),
                    flown.name,
                    show(m.gain_up, format!("held to {}", search.k_max)),
                    show(m.gain_down, format!("held to {}", search.k_min)),
                    m.delay.map_or(
                        format!("held to {:.0}", 1e3 * search.delay_max),
                        |d| format!("{:.0}", 1e3 * d)
                    ),
                    if met { "met" } else { "**not met**" }
                );
                eprintln!(
                    "robustness-eval: margins {speed} m/s {} {}: {m:?}",
                    actuator.name(),
                    flown.name
                );
            }
        }
    }
    write(out, "margins.md", &md)
}
