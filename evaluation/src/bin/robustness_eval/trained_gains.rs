//! Margins by simulation from trained states (`evaluation::robustness::trained_margins`):
//! gains at each cyclic actuator after the noisy 10° case, and transport delays there after
//! the noisy 5° and 10° cases (the longitudinal actuator at fewer values); every speed, with
//! and without the excitation, over three turbulence seeds.

use std::fmt::Write as _;
use std::path::Path;

use evaluation::EvalError;
use evaluation::closed_loop_cases::{DURATION, SPEEDS};
use evaluation::parallel;
use evaluation::robustness::trained_margins::{
    AFTER, HELD_ATTITUDE_DEG, HELD_RMS_DEG, Outcome, Step, fly_step,
};
use evaluation::sim_margins::{Actuator, Perturbation};
use master::tabular::markdown_header;

use super::write;

/// The gains put at the lateral actuator when the 10° case ends.
const GAINS: [f64; 10] = [0.5, 1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.2, 2.5, 3.0];
/// The transport delays put at the lateral actuator (s).
const DELAYS: [f64; 4] = [0.08, 0.1, 0.12, 0.15];
/// The gains put at the longitudinal actuator: the goal's ends and beyond.
const LON_GAINS: [f64; 4] = [0.5, 2.0, 2.5, 3.0];
/// The transport delays put at the longitudinal actuator (s).
const LON_DELAYS: [f64; 3] = [0.1, 0.12, 0.15];
/// The turbulence and noise seeds each state is trained with (the first is the cases' own).
const SEEDS: [u64; 3] = [2011, 2012, 2013];

/// One row of a table: the case's amplitude (°), speed (m/s) and excitation.
type Row = (f64, f64, bool);

/// Flies every row, step and seed at `actuator`; the outcomes in row, step, seed order.
fn fly_all(
    ssp: &Path,
    rows: &[Row],
    actuator: Actuator,
    steps: &[Perturbation],
) -> Result<Vec<Outcome>, EvalError> {
    let jobs: Vec<(Row, Step, u64)> = rows
        .iter()
        .flat_map(|&row| {
            steps.iter().map(move |&perturbation| {
                let step = Step {
                    actuator,
                    perturbation,
                };
                (row, step)
            })
        })
        .flat_map(|(row, step)| SEEDS.map(|seed| (row, step, seed)))
        .collect();
    parallel::map(&jobs, |&((degrees, speed, excitation), step, seed)| {
        fly_step(ssp, speed, degrees, excitation, step, Some(seed))
    })
    .into_iter()
    .collect()
}

/// The markdown table of `outcomes` for `rows` × `columns`: held with every seed, or lost
/// with how many, then the worst seed's RMS and largest excursion from trim (°).
fn table(rows: &[Row], columns: &[String], outcomes: &[Outcome]) -> String {
    let titles = ["case", "speed", "excitation"]
        .map(String::from)
        .into_iter();
    let mut md = markdown_header(&titles.chain(columns.iter().cloned()).collect::<Vec<_>>());
    let per_row = columns.len() * SEEDS.len();
    for (&(degrees, speed, excitation), chunk) in rows.iter().zip(outcomes.chunks(per_row)) {
        let on = if excitation { "on" } else { "off" };
        let _ = write!(md, "| {degrees}° noisy | {speed} | {on} |");
        for seeds in chunk.chunks(SEEDS.len()) {
            let lost = seeds.iter().filter(|o| !o.held()).count();
            let worst = seeds.iter().fold((0.0f64, 0.0f64), |(r, p), o| {
                (r.max(o.rms_deg), p.max(o.peak_deg))
            });
            let verdict = if lost == 0 {
                "held".to_string()
            } else {
                format!("**lost** ({lost} of {})", SEEDS.len())
            };
            let _ = write!(md, " {verdict} {:.2} / {:.1} |", worst.0, worst.1);
        }
        md.push('\n');
    }
    md
}

/// Every (amplitude, speed, excitation) for the amplitudes given.
fn rows(amplitudes: &[f64]) -> Vec<Row> {
    amplitudes
        .iter()
        .flat_map(|&d| SPEEDS.iter().map(move |&v| (d, v)))
        .flat_map(|(d, v)| [true, false].map(|e| (d, v, e)))
        .collect()
}

/// Flies every trained state, step and seed; writes `trained_gains.md`.
pub fn study(ssp: &Path, out: &Path) -> Result<(), EvalError> {
    let gain_rows = rows(&[10.0]);
    let delay_rows = rows(&[5.0, 10.0]);
    let mut md = format!(
        "# Gains and delays from trained states\n\nThe shipped controller flies the noisy steps and doublets (W20 7.6 m/s, 5% noise) for {DURATION} s, with the square-wave excitation or without it, with each of the turbulence and noise seeds {SEEDS:?}; then the effectiveness of one cyclic (`heli.eff_lat` or `heli.eff_lon`) steps to k, or its transport delay (`heli.delay_lat`, `heli.delay_lon`) to a value, and the loop flies {AFTER} s more, no manoeuvres, no excitation, the estimator and the adaptation running (so a k the estimator identifies is compensated). Held: the run completes, and the attitude loop that cyclic drives (roll for the lateral, pitch for the longitudinal) stays within {HELD_ATTITUDE_DEG}° of trim with an RMS model-following error over the last {} s of at most {HELD_RMS_DEG}°. Each cell: held (with every seed) or **lost** (with how many), then the worst seed's RMS and largest excursion from trim (°). Goals (issue 11): k from 0.5 to 2 held, and a delay of 100 ms. Command: `cargo run --release -p evaluation --bin robustness-eval -- --only trained-gains`.\n",
        AFTER / 2.0
    );
    let studies: [(Actuator, &[f64], &[f64]); 2] = [
        (Actuator::Lateral, &GAINS, &DELAYS),
        (Actuator::Longitudinal, &LON_GAINS, &LON_DELAYS),
    ];
    for (actuator, gains, delays) in studies {
        let name = actuator.name();
        let steps: Vec<Perturbation> = gains.iter().map(|&k| Perturbation::Gain(k)).collect();
        let outcomes = fly_all(ssp, &gain_rows, actuator, &steps)?;
        let columns: Vec<String> = gains.iter().map(|k| format!("k {k}")).collect();
        let _ = write!(md, "\n## Gains at the {name} actuator\n\n");
        md.push_str(&table(&gain_rows, &columns, &outcomes));
        eprintln!("robustness-eval: trained gains at the {name} actuator done");
        let steps: Vec<Perturbation> = delays.iter().map(|&d| Perturbation::Delay(d)).collect();
        let outcomes = fly_all(ssp, &delay_rows, actuator, &steps)?;
        let columns: Vec<String> = delays
            .iter()
            .map(|s| format!("{:.0} ms", s * 1000.0))
            .collect();
        let _ = write!(md, "\n## Delays at the {name} actuator\n\n");
        md.push_str(&table(&delay_rows, &columns, &outcomes));
        eprintln!("robustness-eval: trained delays at the {name} actuator done");
    }
    write(out, "trained_gains.md", &md)
}
