//! The broken-loop sine sweep through cosim for the shipped controller (adaptation on, the
//! estimator running) and for plain DI, side by side.

use std::fmt::Write as _;
use std::path::Path;

use evaluation::EvalError;
use evaluation::closed_loop_cases::{
    Case, DURATION, Extras, Fault, SEED, SPEEDS, VARIANTS, attitude_case, fault_cases, plant_at,
    scenario_with,
};
use evaluation::cosim::run_master;
use evaluation::loop_metrics::Axis;
use evaluation::loop_sweep::{
    FREQUENCIES, Phasor, SweepMargins, break_input, duration, ensemble_transfer, loop_phasors,
    margins, scenario_in, sine_signal,
};
use evaluation::parallel;
use evaluation::paths::workspace_root;
use evaluation::robustness::fly;
use evaluation::robustness::linear::{LinearCase, analyse};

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

/// The seeds each point of a sweep in turbulence is flown with.
fn turbulence_seeds() -> Vec<u64> {
    (0..TURBULENCE_SEEDS as u64).map(|i| SEED + i).collect()
}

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
            seeds: turbulence_seeds(),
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
    swept(&seeds, |w, seed| {
        let mut named = named.clone();
        if let Some(seed) = seed {
            named.push(("heli.seed".into(), seed.to_string()));
        }
        let run = run_master(ssp, &scenario_in(condition.speed, axis, w, &named), &dir)?;
        loop_phasors(&run.table, axis, w, 0.0)
    })
}

/// The margins of a sweep: `fly(ω, seed)` for every frequency of [`FREQUENCIES`] and every
/// one of `seeds`, on all cores, the seeds' phasors at each frequency averaged by
/// [`ensemble_transfer`].
fn swept<S: Copy + Send + Sync>(
    seeds: &[S],
    fly: impl Fn(f64, S) -> Result<(Phasor, Phasor), EvalError> + Sync,
) -> Result<SweepMargins, EvalError> {
    let jobs: Vec<(f64, S)> = FREQUENCIES
        .iter()
        .flat_map(|&w| seeds.iter().map(move |&s| (w, s)))
        .collect();
    let runs = parallel::map(&jobs, |&(w, seed)| fly(w, seed));
    Ok(margins(&ensemble_points(runs, seeds.len())?))
}

/// The measured points of a sweep from its runs in [`FREQUENCIES`] order, `per_frequency`
/// (seeds) runs at each frequency averaged by [`ensemble_transfer`].
fn ensemble_points(
    runs: Vec<Result<(Phasor, Phasor), EvalError>>,
    per_frequency: usize,
) -> Result<Vec<(f64, Phasor)>, EvalError> {
    let mut runs = runs.into_iter();
    let mut points = Vec::with_capacity(FREQUENCIES.len());
    for w in FREQUENCIES {
        let phasors = runs
            .by_ref()
            .take(per_frequency)
            .collect::<Result<Vec<_>, EvalError>>()?;
        points.push((w, ensemble_transfer(&phasors)));
    }
    Ok(points)
}

/// The flights a trained sweep starts from, and whether each is flown with the square-wave
/// excitation: the states the linear analysis of `linear.md` finds nearest the
/// specifications. Each fault case and the calm 10° case at every speed without
/// excitation (as users fly); the noisy 10° case at hover and 20 m/s with and without it.
fn trained_cases() -> Vec<(Case, bool)> {
    let mut cases: Vec<(Case, bool)> = fault_cases().into_iter().map(|c| (c, false)).collect();
    cases.extend(
        SPEEDS
            .iter()
            .map(|&v| (attitude_case(v, 10.0, false), false)),
    );
    for v in [0.0, 20.0] {
        for excitation in [true, false] {
            cases.push((attitude_case(v, 10.0, true), excitation));
        }
    }
    // The noisy 5° states whose snapshots at 39 s miss a specification by the linear
    // analysis (`linear.md`), swept so that the two measures meet in the same kind of state.
    for (v, excitation) in [(0.0, false), (10.0, true), (20.0, true), (20.0, false)] {
        cases.push((attitude_case(v, 5.0, true), excitation));
    }
    cases
}

/// The sweep of the shipped controller on `axis` from the state `case`'s flight leaves it
/// in: the case flown to its end, with the square-wave `excitation` or without (weights
/// trained, estimates as they came, the fault in effect), then the sine at the loop break
/// from [`DURATION`] on, the excitation over and the adaptation still running. Noisy cases
/// are flown with [`TURBULENCE_SEEDS`] seeds.
fn trained_sweep(
    ssp: &Path,
    case: &Case,
    excitation: bool,
    axis: Axis,
) -> Result<SweepMargins, EvalError> {
    let dir = workspace_root().join("scenarios");
    let seeds = if case.noisy {
        turbulence_seeds()
    } else {
        vec![SEED]
    };
    swept(&seeds, |w, seed| {
        let extras = Extras {
            no_excitation: !excitation,
            parameters: vec![("heli.seed".into(), seed.to_string())],
            toml: format!("\n{}", sine_signal(axis, w, DURATION)),
            record: vec![break_input(axis).into()],
            stop: Some(DURATION + duration(w)),
        };
        let run = run_master(ssp, &scenario_with(case, &VARIANTS[3], &extras), &dir)?;
        loop_phasors(&run.table, axis, w, DURATION)
    })
}

/// Sweeps the shipped controller in every condition (plain DI beside it in calm air);
/// writes `sweep.md`.
pub fn study(ssp: &Path, out: &Path) -> Result<(), EvalError> {
    let mut md = format!(
        "# Broken-loop sweep, shipped controller and plain DI\n\nA sine of 0.002 rad at the loop break (`excitation_lat` / `excitation_lon`), {n} frequencies 0.5–40 rad/s (1–2 rad/s apart from 12.5 to 25 rad/s, where the phase stays near −180°), 10 periods each (at least 12 s), no other input; L(jω) = −C/U fitted over the last 60%. The shipped controller runs with its estimates and adaptation on and the estimator connected (the sweep is its only excitation); faults are in effect from the start. In turbulence each point is flown with {TURBULENCE_SEEDS} turbulence seeds and L = −ΣC/ΣU over them (one record moves the phase margin by ±4° and the gain margin by ±1 dB from seed to seed). GM+ is the upper gain margin (a −180° crossing with |L| < 1, at the phase crossover given), GM− the lower one (a crossing with |L| > 1, at low frequency where the attitude loop integrates twice); the ±6 dB requirement asks for GM+ ≥ 6 dB and GM− ≤ −6 dB. Command: `cargo run --release -p evaluation --bin robustness-eval -- --only sweep`.\n\n| speed | condition | axis | controller | ωc rad/s | PM ° | GM+ dB | phase crossover rad/s | GM− dB (at rad/s) | specs |\n|---|---|---|---|---|---|---|---|---|---|\n",
        n = FREQUENCIES.len(),
    );
    for condition in conditions() {
        for axis in [Axis::Roll, Axis::Pitch] {
            let controllers = if condition.with_plain_di { 2 } else { 1 };
            for (name, parameters) in &CONTROLLERS[..controllers] {
                let m = sweep(ssp, &condition, axis, parameters)?;
                let _ = writeln!(
                    md,
                    "| {} | {} | {} | {name} | {} |",
                    condition.speed,
                    condition.name,
                    axis.name(),
                    row(&m)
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

/// Sweeps the shipped controller from the states of [`trained_cases`] and analyses the same
/// states linearly (`adaptive_loop.py` on nnrfc's state saved at [`DURATION`] in the same
/// flight, first seed); writes `sweep_trained.md`.
pub fn trained_study(ssp: &Path, out: &Path, snapshots: &Path) -> Result<(), EvalError> {
    let mut sweeps = Vec::new();
    let mut linear = Vec::new();
    for (n, (case, excitation)) in trained_cases().into_iter().enumerate() {
        let on = if excitation { "on" } else { "off" };
        let extras = Extras {
            no_excitation: !excitation,
            stop: Some(DURATION + 0.1),
            ..Extras::default()
        };
        let stem = format!("trained{n}_excitation_{on}");
        let flight = fly(
            ssp,
            &case,
            &VARIANTS[3],
            &extras,
            Some((&[DURATION], snapshots, &stem)),
        )?;
        for (time, file) in flight.snapshots {
            let (speed, plant) = plant_at(&case, time);
            linear.push(LinearCase {
                label: stem.clone(),
                speed,
                snapshot: Some(file),
                plant,
                controller: Default::default(),
            });
        }
        for axis in [Axis::Roll, Axis::Pitch] {
            let m = trained_sweep(ssp, &case, excitation, axis)?;
            eprintln!(
                "robustness-eval: trained sweep {} {} excitation {on} {}: {m:?}",
                speed_flown(&case),
                case.name,
                axis.name()
            );
            sweeps.push((n, case.clone(), on, axis, m));
        }
    }
    let results = analyse(&linear, snapshots)?;
    let mut md = format!(
        "# Broken-loop sweep from trained states\n\nThe shipped controller swept from where a flight leaves it: the case flown for {DURATION} s (the network trained, the estimates as the closed-loop data gave them, a fault in effect since 20 s), with the square-wave excitation or without it, then the sine at the loop break with the excitation over and the adaptation still running. Noisy cases are flown with {TURBULENCE_SEEDS} seeds each. Beside each sweep, the linear analysis (`adaptive_loop.py`, as in `linear.md`) of nnrfc's state saved at {DURATION} s in the same flight (first seed). Command: `cargo run --release -p evaluation --bin robustness-eval -- --only trained-sweep`.\n\n| speed | trained in | excitation | axis | sweep ωc rad/s | PM ° | GM+ dB | phase crossover rad/s | GM− dB (at rad/s) | specs | linear ωc rad/s | PM ° | GM+ dB | specs |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
    );
    for (n, case, on, axis, m) in &sweeps {
        let stem = format!("trained{n}_excitation_{on}");
        let lin = linear
            .iter()
            .zip(&results)
            .find(|(c, _)| c.label == stem)
            .map(|(_, r)| match axis {
                Axis::Roll => r.roll,
                Axis::Pitch => r.pitch,
            });
        let lin = lin.map_or("- | - | - | -".into(), |a| {
            format!(
                "{} | {} | {} | {}",
                opt(a.crossover_rad_s, 2),
                opt(a.phase_margin_deg, 1),
                opt(a.gain_margin_db, 1),
                if a.meets() { "met" } else { "**not met**" }
            )
        });
        let _ = writeln!(
            md,
            "| {} | {} | {on} | {} | {} | {lin} |",
            speed_flown(case),
            case.name,
            axis.name(),
            row(m)
        );
    }
    write(out, "sweep_trained.md", &md)
}

/// The speed a case ends at (m/s): its own, or "0 → 10" where the flight condition changed.
fn speed_flown(case: &Case) -> String {
    match case.fault {
        Some(Fault::Condition { speed, .. }) => format!("{} → {speed}", case.speed),
        _ => case.speed.to_string(),
    }
}

/// The measured columns of a sweep's row: ωc, PM, GM+, its phase crossover, GM− and
/// whether the specifications are met.
fn row(m: &SweepMargins) -> String {
    format!(
        "{} | {} | {} | {} | {} | {}",
        opt(m.crossover, 2),
        opt(m.phase_margin, 1),
        opt(m.gain_margin_db, 1),
        opt(m.phase_crossover, 1),
        m.lower_gain_margin_db.map_or("-".into(), |g| format!(
            "{g:.1} ({})",
            opt(m.lower_phase_crossover, 1)
        )),
        if m.meets_specs() {
            "met"
        } else {
            "**not met**"
        }
    )
}
