//! The robustness of nnrfc.fmu as shipped (adaptation on, the estimator running) beside
//! plain dynamic inversion, through cosim on `target/ssp/closed_loop.ssp`, written as one
//! Markdown table per study into `--out` (default `out/closed_loop/robustness`):
//!
//! - `flights.md`: every closed-loop case with and without the square-wave excitation, the
//!   fault goals, what the estimator gave from the closed-loop data;
//! - `linear.md`: the loop with the adaptive element's update law, at trim and from
//!   controller snapshots taken in those flights (trained, before and after each fault);
//! - `sweep.md`: the broken-loop sine sweep;
//! - `sweep_trained.md`: the same sweep from the states the flights leave the controller in;
//! - `margins.md`: gain and time-delay margins by simulation (bisection);
//! - `trained_gains.md`: gains and delays at each cyclic actuator from states trained in
//!   turbulence;
//! - `bad_estimates.md`: estimator outputs replaced by 1/4, 4× and oscillating values;
//! - `model_error.md`: the plant's inertias, hub stiffness, mass and flapping time constant
//!   off nominal.
//!
//! `cargo run --release -p evaluation --bin robustness-eval [-- --only STUDY ...] [--out DIR]`

mod bad_estimates;
mod flights;
mod margins;
mod model_error;
mod sweep;
mod trained_gains;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::{Parser, ValueEnum};
use evaluation::EvalError;
use evaluation::paths::{packaged, venv_python, workspace_root};
use evaluation::robustness::linear::{LinearCase, analyse};

/// One study of the evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Study {
    /// Every case with and without excitation, and the linear analysis of their snapshots.
    Flights,
    /// The broken-loop sine sweep, shipped and plain DI.
    Sweep,
    /// The broken-loop sine sweep of the shipped controller from trained states.
    TrainedSweep,
    /// Gain and delay margins by simulation.
    Margins,
    /// Gains at the lateral actuator from states trained in turbulence, by simulation.
    TrainedGains,
    /// Deliberately bad estimates.
    BadEstimates,
    /// Plant parameters off nominal.
    ModelError,
}

/// The robustness evaluation of the shipped controller beside plain DI.
#[derive(Parser)]
#[command(name = "robustness-eval")]
struct Options {
    /// Run only these studies (default: all).
    #[arg(long, value_enum)]
    only: Vec<Study>,
    /// Output directory (default out/closed_loop/robustness).
    #[arg(long)]
    out: Option<PathBuf>,
}

fn main() -> std::process::ExitCode {
    let o = Options::parse();
    evaluation::run_main("robustness-eval", || evaluate(&o))
}

fn evaluate(o: &Options) -> Result<(), EvalError> {
    let out = o
        .out
        .clone()
        .unwrap_or_else(|| workspace_root().join("out/closed_loop/robustness"));
    let ssp = packaged("target/ssp/closed_loop.ssp")?;
    let wanted = |s: Study| o.only.is_empty() || o.only.contains(&s);
    if wanted(Study::Flights) || wanted(Study::ModelError) || wanted(Study::TrainedSweep) {
        // Their linear analysis runs python-control: say so before the flights.
        venv_python()?;
    }
    let snapshots = out.join("snapshots");
    std::fs::create_dir_all(&snapshots).map_err(|e| EvalError::file(&snapshots, e))?;
    if wanted(Study::Flights) {
        flights::study(&ssp, &out, &snapshots)?;
    }
    if wanted(Study::Sweep) {
        sweep::study(&ssp, &out)?;
    }
    if wanted(Study::TrainedSweep) {
        sweep::trained_study(&ssp, &out, &snapshots)?;
    }
    if wanted(Study::Margins) {
        margins::study(&ssp, &out)?;
    }
    if wanted(Study::TrainedGains) {
        trained_gains::study(&ssp, out.as_path())?;
    }
    if wanted(Study::BadEstimates) {
        bad_estimates::study(&ssp, &out)?;
    }
    if wanted(Study::ModelError) {
        model_error::study(&ssp, &out, &snapshots)?;
    }
    eprintln!("robustness-eval: wrote {}", out.display());
    Ok(())
}

/// Writes `text` to `out/name`.
fn write(out: &Path, name: &str, text: &str) -> Result<(), EvalError> {
    let path = out.join(name);
    std::fs::write(&path, text).map_err(|e| EvalError::file(&path, e))
}

/// A figure to `digits` decimals, `-` if there is none.
fn opt(x: Option<f64>, digits: usize) -> String {
    x.map_or("-".into(), |v| format!("{v:.digits$}"))
}

/// The linear analysis of `cases` (in `out`) as a markdown table: speed, label, max Re(λ),
/// per axis GM, PM, crossover and disk margin, whether every specification is met, and how
/// many states meet them all.
fn linear_table(cases: &[LinearCase], out: &Path) -> Result<String, EvalError> {
    let results = analyse(cases, out)?;
    let axis = |m: &evaluation::robustness::linear::AxisMargins| {
        format!(
            "{} / {} | {} | {} | {} ({} dB)",
            opt(m.gain_margin_db, 1),
            opt(m.lower_gain_margin_db, 1),
            opt(m.phase_margin_deg, 1),
            opt(m.crossover_rad_s, 2),
            opt(m.disk_margin, 2),
            opt(m.disk_gain_margin_db, 1)
        )
    };
    let mut md = String::from(LINEAR_HEADER);
    for r in &results {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} |",
            r.speed,
            r.state,
            r.max_real_eigenvalue
                .map_or("-".into(), |e| format!("{e:.1e}")),
            axis(&r.roll),
            axis(&r.pitch),
            if r.meets() { "met" } else { "**not met**" }
        );
    }
    let met = results.iter().filter(|r| r.meets()).count();
    let _ = writeln!(
        md,
        "\n{met} of {} states meet every specification.",
        results.len()
    );
    Ok(md)
}

/// The header of the tables of [`linear_table`].
const LINEAR_HEADER: &str = "| speed | state | max Re(λ) | roll GM+ / GM− dB | roll PM ° | roll ωc | roll disk α (GM) | pitch GM+ / GM− dB | pitch PM ° | pitch ωc | pitch disk α (GM) | specs |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
