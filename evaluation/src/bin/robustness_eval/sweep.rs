//! The broken-loop sine sweep through cosim for the shipped controller (adaptation on, the
//! estimator running) and for plain DI, side by side.

use std::fmt::Write as _;
use std::path::Path;

use evaluation::EvalError;
use evaluation::closed_loop_cases::{SEED, SPEEDS};
use evaluation::cosim::run_master;
use evaluation::loop_metrics::Axis;
use evaluation::loop_sweep::{FREQUENCIES, SweepMargins, loop_transfer, margins, scenario_in};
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

/// One condition swept: its name, speed, plant parameters and whether plain DI is swept
/// beside the shipped controller (calm air only: there it is the linearization's check).
struct Condition {
    name: String,
    speed: f64,
    plant: Vec<(String, String)>,
    with_plain_di: bool,
}

/// Calm and noisy air at every speed; at hover each plant fault in effect from the start.
fn conditions() -> Vec<Condition> {
    let mut all = Vec::new();
    for speed in SPEEDS {
        all.push(Condition {
            name: "calm".into(),
            speed,
            plant: Vec::new(),
            with_plain_di: true,
        });
    }
    for speed in SPEEDS {
        all.push(Condition {
            name: "light turbulence (W20 7.6 m/s), 5% noise".into(),
            speed,
            plant: vec![
                ("heli.turbulence_W20".into(), "7.6".into()),
                ("heli.sensor_noise".into(), "0.05".into()),
                ("heli.seed".into(), SEED.to_string()),
            ],
            with_plain_di: false,
        });
    }
    for (name, variable, value) in [
        ("lateral cyclic effectiveness 50%", "heli.eff_lat", "0.5"),
        (
            "longitudinal cyclic effectiveness 60%",
            "heli.eff_lon",
            "0.6",
        ),
        ("hub stiffness -20%", "heli.fault_hub_stiffness", "0.8"),
    ] {
        all.push(Condition {
            name: format!("after: {name}"),
            speed: 0.0,
            plant: vec![(variable.into(), value.into())],
            with_plain_di: false,
        });
    }
    all
}

/// The sweep of one controller, condition and axis.
fn sweep(
    ssp: &Path,
    condition: &Condition,
    axis: Axis,
    parameters: &[(&str, &str)],
) -> Result<SweepMargins, EvalError> {
    let dir = workspace_root().join("scenarios");
    let mut named = condition.plant.clone();
    named.extend(
        parameters
            .iter()
            .map(|(k, v)| (format!("nnrfc.{k}"), (*v).to_owned())),
    );
    let mut points = Vec::with_capacity(FREQUENCIES.len());
    for w in FREQUENCIES {
        let scenario = scenario_in(condition.speed, axis, w, &named);
        let run = run_master(ssp, &scenario, &dir)?;
        points.push((w, loop_transfer(&run.table, axis, w)?));
    }
    Ok(margins(&points))
}

/// Sweeps the shipped controller in every condition (plain DI beside it in calm air);
/// writes `sweep.md`.
pub fn study(ssp: &Path, out: &Path) -> Result<(), EvalError> {
    let mut md = String::from(
        "# Broken-loop sweep, shipped controller and plain DI\n\nA sine of 0.002 rad at the loop break (`excitation_lat` / `excitation_lon`), 17 frequencies 0.5–40 rad/s, 10 periods each (at least 12 s), no other input; L(jω) = −C/U fitted over the last 60%. The shipped controller runs with its estimates and adaptation on and the estimator connected (the sweep is its only excitation); faults are in effect from the start. Command: `cargo run --release -p evaluation --bin robustness-eval -- --only sweep`.\n\n| speed | condition | axis | controller | ωc rad/s | PM ° | GM dB | phase crossover rad/s | specs |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for condition in conditions() {
        for axis in [Axis::Roll, Axis::Pitch] {
            let controllers = if condition.with_plain_di { 2 } else { 1 };
            for (name, parameters) in &CONTROLLERS[..controllers] {
                let m = sweep(ssp, &condition, axis, parameters)?;
                let met = m.gain_margin_db.is_none_or(|g| g >= 6.0)
                    && m.phase_margin.is_some_and(|p| p >= 45.0)
                    && m.crossover.is_some_and(|w| w <= 10.0);
                let _ = writeln!(
                    md,
                    "| {} | {} | {} | {name} | {} | {} | {} | {} | {} |",
                    condition.speed,
                    condition.name,
                    axis.name(),
                    opt(m.crossover, 2),
                    opt(m.phase_margin, 1),
                    opt(m.gain_margin_db, 1),
                    opt(m.phase_crossover, 1),
                    if met { "met" } else { "**not met**" }
                );
                eprintln!(
                    "robustness-eval: sweep {} m/s {} {} {name}: {m:?}",
                    condition.speed,
                    condition.name,
                    axis.name()
                );
            }
        }
    }
    write(out, "sweep.md", &md)
}
