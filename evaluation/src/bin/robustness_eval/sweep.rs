//! The broken-loop sine sweep through cosim for the shipped controller (adaptation on, the
//! estimator running) and for plain DI, side by side.

use std::fmt::Write as _;
use std::path::Path;

use evaluation::EvalError;
use evaluation::closed_loop_cases::{SEED, SPEEDS};
use evaluation::cosim::run_master;
use evaluation::loop_metrics::Axis;
use evaluation::loop_sweep::{
    FREQUENCIES, SweepMargins, ensemble_transfer, loop_phasors, margins, scenario_in,
};
use evaluation::parallel;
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

/// Turbulence seeds each point of a sweep in turbulence is flown with, its phasors averaged
/// (`ensemble_transfer`).
const TURBULENCE_SEEDS: usize = 4;

/// One condition swept: its name, speed, plant parameters, the turbulence seeds (none in
/// calm air) and whether plain DI is swept beside the shipped controller (calm air only:
/// there it is the linearization's check).
struct Condition {
    name: String,
    speed: f64,
    plant: Vec<(String, String)>,
    seeds: Vec<u64>,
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
            seeds: Vec::new(),
            with_plain_di: true,
        });
    }
    for speed in SPEEDS {
        all.push(Condition {
            name: format!("light turbulence (W20 7.6 m/s), 5% noise, {TURBULENCE_SEEDS} seeds"),
            speed,
            plant: vec![
                ("heli.turbulence_W20".into(), "7.6".into()),
                ("heli.sensor_noise".into(), "0.05".into()),
            ],
            seeds: (0..TURBULENCE_SEEDS as u64).map(|i| SEED + i).collect(),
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
            seeds: Vec::new(),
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
    // Every (frequency, seed) run, on all cores; calm air: one run per frequency.
    let seeds: Vec<Option<u64>> = if condition.seeds.is_empty() {
        vec![None]
    } else {
        condition.seeds.iter().copied().map(Some).collect()
    };
    let jobs: Vec<(f64, Option<u64>)> = FREQUENCIES
        .iter()
        .flat_map(|&w| seeds.iter().map(move |&s| (w, s)))
        .collect();
    let runs = parallel::map(&jobs, |&(w, seed)| {
        let mut named = named.clone();
        if let Some(seed) = seed {
            named.push(("heli.seed".into(), seed.to_string()));
        }
        let run = run_master(ssp, &scenario_in(condition.speed, axis, w, &named), &dir)?;
        loop_phasors(&run.table, axis, w)
    });
    let mut runs = runs.into_iter();
    let mut points = Vec::with_capacity(FREQUENCIES.len());
    for w in FREQUENCIES {
        let phasors = runs
            .by_ref()
            .take(seeds.len())
            .collect::<Result<Vec<_>, EvalError>>()?;
        points.push((w, ensemble_transfer(&phasors)));
    }
    Ok(margins(&points))
}

/// Sweeps the shipped controller in every condition (plain DI beside it in calm air);
/// writes `sweep.md`.
pub fn study(ssp: &Path, out: &Path) -> Result<(), EvalError> {
    let mut md = format!(
        "# Broken-loop sweep, shipped controller and plain DI\n\nA sine of 0.002 rad at the loop break (`excitation_lat` / `excitation_lon`), 17 frequencies 0.5–40 rad/s, 10 periods each (at least 12 s), no other input; L(jω) = −C/U fitted over the last 60%. The shipped controller runs with its estimates and adaptation on and the estimator connected (the sweep is its only excitation); faults are in effect from the start. In turbulence each point is flown with {TURBULENCE_SEEDS} turbulence seeds and L = −ΣC/ΣU over them (one record moves the phase margin by ±4° and the gain margin by ±1 dB from seed to seed). GM+ is the upper gain margin (a −180° crossing with |L| < 1, at the phase crossover given), GM− the lower one (a crossing with |L| > 1, at low frequency where the attitude loop integrates twice); the ±6 dB requirement asks for GM+ ≥ 6 dB and GM− ≤ −6 dB. Command: `cargo run --release -p evaluation --bin robustness-eval -- --only sweep`.\n\n| speed | condition | axis | controller | ωc rad/s | PM ° | GM+ dB | phase crossover rad/s | GM− dB (at rad/s) | specs |\n|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for condition in conditions() {
        for axis in [Axis::Roll, Axis::Pitch] {
            let controllers = if condition.with_plain_di { 2 } else { 1 };
            for (name, parameters) in &CONTROLLERS[..controllers] {
                let m = sweep(ssp, &condition, axis, parameters)?;
                let met = m.meets_specs();
                let _ = writeln!(
                    md,
                    "| {} | {} | {} | {name} | {} | {} | {} | {} | {} | {} |",
                    condition.speed,
                    condition.name,
                    axis.name(),
                    opt(m.crossover, 2),
                    opt(m.phase_margin, 1),
                    opt(m.gain_margin_db, 1),
                    opt(m.phase_crossover, 1),
                    m.lower_gain_margin_db.map_or("-".into(), |g| format!(
                        "{g:.1} ({})",
                        opt(m.lower_phase_crossover, 1)
                    )),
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
