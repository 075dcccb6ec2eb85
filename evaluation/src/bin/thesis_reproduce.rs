//! `cargo xtask reproduce` (or `cargo run --release -p evaluation --bin thesis-reproduce
//! [-- --quick] [--out DIR]`): the study's estimation grid flown with the estimator's thesis
//! mode and counted as the study counts ([`evaluation::reproduction`]). Writes
//! `DIR/thesis_tables.csv` and `DIR/thesis_tables.md` (default `out/reproduction`).
//! `--quick` flies hover only, ideal and turbulence, DM and MDM, stack 150 (what CI runs).

use std::path::PathBuf;

use clap::Parser;
use evaluation::EvalError;
use evaluation::estimation::STEP;
use evaluation::paths::workspace_root;
use evaluation::reproduction::{Grid, csv, fly, markdown};
use fmu_estimator::signals::DERIVATIVES;

/// The study's grid with the thesis mode.
#[derive(Parser)]
#[command(name = "thesis-reproduce")]
struct Options {
    /// Hover only, stack 150.
    #[arg(long)]
    quick: bool,
    /// Only these trim speeds (m/s: 0, 10, 20; repeatable).
    #[arg(long)]
    speed: Vec<f64>,
    /// Only this case (`ideal` or `noisy`).
    #[arg(long)]
    case: Option<String>,
    /// Only this method (`DM` or `MDM`).
    #[arg(long)]
    method: Option<String>,
    /// Only these stacks (50, 100, 150; repeatable).
    #[arg(long)]
    stack: Vec<usize>,
    /// newrb's spread instead of the thesis's 0.8326 (to measure a hypothesis).
    #[arg(long)]
    spread: Option<f64>,
    /// newrb's MSE goal instead of the thesis's 1e-7 (to measure a hypothesis).
    #[arg(long)]
    goal: Option<f64>,
    /// The OLS collinearity floor instead of the thesis mode's (to measure a hypothesis).
    #[arg(long)]
    collinearity: Option<f64>,
    /// Feed the networks the commanded deltas instead of the nominal servo models'
    /// deflections (to measure a hypothesis).
    #[arg(long)]
    commands: bool,
    /// Train the DM's networks on absolute values as thesis 4.5.3 describes the DM, not on
    /// the sample differences appendix C prepares for both methods (to measure a hypothesis).
    #[arg(long)]
    dm_on_absolute_values: bool,
    /// Start of the 3211 (s; default 0.5).
    #[arg(long)]
    start: Option<f64>,
    /// Unit time of the 3211 (s; default 0.5: a 3.5 s multistep).
    #[arg(long)]
    unit_time: Option<f64>,
    /// Flight length (s; default 10).
    #[arg(long)]
    length: Option<f64>,
    /// Turbulence W20 of the noisy case (m/s; default 7.6).
    #[arg(long)]
    w20: Option<f64>,
    /// Sensor noise of the noisy case (fraction of a typical excursion; default 0.05).
    #[arg(long)]
    sensor_noise: Option<f64>,
    /// The additive part of the noisy case's sensor noise as a multiple of the plant's (1;
    /// 0: multiplicative only; the thesis gives "a mixture of additive and multiplicative
    /// noise" without the shares; to measure a hypothesis).
    #[arg(long)]
    additive_noise: Option<f64>,
    /// Score derivative NAME against VALUE (SI) instead of the plant's reference, at every
    /// speed flown (`X_a1=-9.81`; repeatable; to measure how far a count moves with the
    /// reference).
    #[arg(long, value_name = "NAME=VALUE")]
    reference: Vec<String>,
    /// Start each window empty and score from the first full window, instead of full of
    /// trim samples from the first step as appendix C (to measure a hypothesis).
    #[arg(long)]
    no_padding: bool,
    /// In the noisy case put the sensor noise on the sensed accelerations only, the states
    /// the networks take as inputs noise-free (to measure a hypothesis).
    #[arg(long)]
    noise_on_outputs_only: bool,
    /// In the noisy case keep the flapping angles and their rates noise-free, the noise on
    /// the variables thesis 4.1.4 lists as recorded only (to measure a hypothesis).
    #[arg(long)]
    flapping_noise_free: bool,
    /// In the noisy case hold each sensor-noise draw for this many 20 ms steps (1: a fresh
    /// draw every step; 5: 0.1 s, a Simulink Band-Limited White Noise block's default
    /// sample time; to measure a hypothesis).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..=500))]
    noise_hold: u64,
    /// Pad the window with zeros, a Simulink Buffer block's default initial condition,
    /// instead of the trim sample (to measure a hypothesis).
    #[arg(long)]
    pad_with_zeros: bool,
    /// Read each derivative's series through appendix C's row bookkeeping (estimates stored
    /// by the input's position in each step's active list, read back by its position in the
    /// last step's) instead of by name (to measure a hypothesis).
    #[arg(long)]
    appendix_c_rows: bool,
    /// Count the FMU's shipped default instead of the thesis mode (default output
    /// `out/reproduction/shipped`).
    #[arg(long)]
    shipped: bool,
    /// Output folder (default `out/reproduction`).
    #[arg(long)]
    out: Option<PathBuf>,
}

fn main() -> std::process::ExitCode {
    let o = Options::parse();
    evaluation::run_main("thesis-reproduce", || reproduce(&o))
}

fn reproduce(o: &Options) -> Result<(), EvalError> {
    let out = o.out.clone().unwrap_or_else(|| {
        let out = workspace_root().join("out/reproduction");
        if o.shipped { out.join("shipped") } else { out }
    });
    std::fs::create_dir_all(&out).map_err(|e| EvalError::file(&out, e))?;
    let mut grid = Grid::full();
    if o.quick {
        grid.speeds = vec![0];
        grid.stacks = vec![150];
    }
    grid.narrow(&o.speed, o.case.as_deref(), o.method.as_deref(), &o.stack)?;
    grid.spread = o.spread;
    grid.goal = o.goal;
    grid.commands = o.commands;
    grid.collinearity = o.collinearity;
    grid.dm_on_absolute_values = o.dm_on_absolute_values;
    grid.padded = !o.no_padding;
    grid.pad_with_zeros = o.pad_with_zeros;
    grid.retime(o.start, o.unit_time, o.length)?;
    grid.set_air(o.w20, o.sensor_noise)?;
    grid.set_additive_noise(o.additive_noise)?;
    grid.set_references(&o.reference)?;
    grid.plan.noisy_states = !o.noise_on_outputs_only;
    grid.plan.noisy_flapping = !o.flapping_noise_free;
    grid.plan.noise_hold = o.noise_hold as usize;
    grid.shipped = o.shipped;
    grid.appendix_c_rows = o.appendix_c_rows;
    let counts = fly(&grid)?;
    let csv_path = out.join("thesis_tables.csv");
    std::fs::write(&csv_path, csv(&counts)).map_err(|e| EvalError::file(&csv_path, e))?;
    let md_path = out.join("thesis_tables.md");
    let md = format!(
        "# The study's estimation tables, {}\n\nCommand: `{}`{}.{} One 3211 flight per control ({} s at 50 Hz, from {} s, {} s unit), each derivative counted on the flight of its control over every step{}: steps within 5% (the study's \"95% confidence\") and, in brackets, within 40% (\"60%\") of the plant's reference. Turbulence: W20 {} m/s and {}% sensor noise. At hover the study's count (Kantue 2011, Tables 4.2-4.19) follows ours after the slash.\n{}",
        if o.shipped {
            "counted for the shipped default (adaptive mode, the FMU's settings at each stack and method)"
        } else {
            "reproduced with the thesis mode"
        },
        command(),
        if o.quick {
            " (`--quick`: hover, stack 150)"
        } else {
            ""
        },
        departures(&grid),
        grid.plan.steps as f64 * STEP,
        grid.plan.start,
        grid.plan.unit,
        if grid.padded {
            ", the window starting full of trim samples (the flight's first) as appendix C's does"
        } else {
            " from the first full window"
        },
        grid.plan.noisy.turbulence_w20,
        (grid.plan.noisy.sensor_noise * 1e5).round() / 1e3,
        markdown(&counts)
    );
    std::fs::write(&md_path, md).map_err(|e| EvalError::file(&md_path, e))?;
    println!(
        "thesis-reproduce: {} cells; wrote {} and {}",
        counts.len(),
        csv_path.display(),
        md_path.display()
    );
    Ok(())
}

/// The command of this run: `cargo xtask reproduce` when it is that task's, else the binary
/// with the options given (`--out` left out).
fn command() -> String {
    let mut args = Vec::new();
    let mut given = std::env::args().skip(1);
    while let Some(a) = given.next() {
        if a == "--out" {
            given.next();
        } else if !a.starts_with("--out=") {
            args.push(a);
        }
    }
    if args.iter().all(|a| a == "--quick") {
        "cargo xtask reproduce".to_string()
    } else {
        format!(
            "cargo run --release -p evaluation --bin thesis-reproduce -- {}",
            args.join(" ")
        )
    }
}

/// The hypotheses measured in this run, where it departs from the thesis mode (empty if none).
fn departures(grid: &Grid) -> String {
    let mut d = Vec::new();
    if let Some(v) = grid.spread {
        d.push(format!("spread {v}"));
    }
    if let Some(v) = grid.goal {
        d.push(format!("goal {v}"));
    }
    if let Some(v) = grid.collinearity {
        d.push(format!("collinearity floor {v}"));
    }
    if grid.commands {
        d.push("the commanded deltas instead of the deflections".to_string());
    }
    if grid.dm_on_absolute_values {
        d.push("the DM on absolute values".to_string());
    }
    if grid.appendix_c_rows {
        d.push("appendix C's row bookkeeping".to_string());
    }
    if !grid.plan.noisy_states {
        d.push("the sensor noise on the accelerations only".to_string());
    }
    if !grid.plan.noisy_flapping {
        d.push("the flapping angles and rates noise-free".to_string());
    }
    if grid.plan.noise_hold > 1 {
        d.push(format!(
            "each sensor-noise draw held for {} steps",
            grid.plan.noise_hold
        ));
    }
    for &(k, value) in &grid.references {
        d.push(format!(
            "{} scored against {value} instead of the plant's reference",
            DERIVATIVES[k].name
        ));
    }
    if grid.plan.additive_noise != 1.0 {
        d.push(format!(
            "the additive sensor noise {} times the plant's",
            grid.plan.additive_noise
        ));
    }
    if grid.padded && grid.pad_with_zeros {
        d.push("the window padded with zeros, not the trim sample".to_string());
    }
    if d.is_empty() {
        String::new()
    } else {
        format!(" Hypotheses measured: {}.", d.join(", "))
    }
}
