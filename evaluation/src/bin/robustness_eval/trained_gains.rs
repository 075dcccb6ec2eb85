//! Gain margins by simulation from trained states (`evaluation::robustness::trained_gains`):
//! every speed, with and without the excitation, each gain, over three turbulence seeds.

use std::fmt::Write as _;
use std::path::Path;

use evaluation::EvalError;
use evaluation::closed_loop_cases::{DURATION, SPEEDS};
use evaluation::parallel;
use evaluation::robustness::trained_gains::{
    AFTER, HELD_ATTITUDE_DEG, HELD_RMS_DEG, Outcome, fly_gain,
};
use master::tabular::markdown_header;

use super::write;

/// The gains put at the lateral actuator when the case ends.
const GAINS: [f64; 10] = [0.5, 1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.2, 2.5, 3.0];
/// The turbulence and noise seeds each state is trained with (the first is the cases' own).
const SEEDS: [u64; 3] = [2011, 2012, 2013];

/// Flies every trained state, gain and seed; writes `trained_gains.md`.
pub fn study(ssp: &Path, out: &Path) -> Result<(), EvalError> {
    let jobs: Vec<(f64, bool, f64, u64)> = SPEEDS
        .iter()
        .flat_map(|&speed| [true, false].map(|excitation| (speed, excitation)))
        .flat_map(|(speed, excitation)| GAINS.map(|k| (speed, excitation, k)))
        .flat_map(|(speed, excitation, k)| SEEDS.map(|seed| (speed, excitation, k, seed)))
        .collect();
    let outcomes = parallel::map(&jobs, |&(speed, excitation, k, seed)| {
        fly_gain(ssp, speed, excitation, k, Some(seed))
    })
    .into_iter()
    .collect::<Result<Vec<Outcome>, _>>()?;
    let mut md = format!(
        "# Gains from trained states\n\nThe shipped controller flies the noisy 10° steps and doublets (W20 7.6 m/s, 5% noise) for {DURATION} s, with the square-wave excitation or without it, with each of the turbulence and noise seeds {SEEDS:?}; then `heli.eff_lat` steps to k and the loop flies {AFTER} s more, no manoeuvres, no excitation, the estimator and the adaptation running (so a k the estimator identifies is compensated). Held: the run completes, |φ| stays within {HELD_ATTITUDE_DEG}° and the roll RMS model-following error over the last {} s is at most {HELD_RMS_DEG}°. Each cell: held (with every seed) or **lost** (with how many), then the worst seed's RMS and peak |φ| (°). Goal (issue 11): k from 0.5 to 2 held. Command: `cargo run --release -p evaluation --bin robustness-eval -- --only trained-gains`.\n\n",
        AFTER / 2.0
    );
    let titles = ["speed", "excitation"].map(String::from).into_iter();
    md.push_str(&markdown_header(
        &titles
            .chain(GAINS.map(|k| format!("k {k}")))
            .collect::<Vec<_>>(),
    ));
    let per_row = GAINS.len() * SEEDS.len();
    for (row, chunk) in outcomes.chunks(per_row).enumerate() {
        let (speed, excitation, _, _) = jobs[row * per_row];
        let _ = write!(
            md,
            "| {speed} | {} |",
            if excitation { "on" } else { "off" }
        );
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
        eprintln!("robustness-eval: trained gains {speed} m/s excitation {excitation} done");
    }
    write(out, "trained_gains.md", &md)
}
