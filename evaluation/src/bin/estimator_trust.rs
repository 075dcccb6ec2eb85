//! `cargo run --release -p evaluation --bin estimator-trust [-- --out DIR]`: whether the
//! estimator's `.ci95` and `.ok` mean what they say, at the FMU's defaults and for the
//! equation-error peer on the same window. One flight per condition (0, 10, 20 m/s; ideal,
//! and light turbulence with 5% noise) with the manoeuvres in turn (3211s of 0.2 s unit on
//! the lateral cyclic at 1 s, the longitudinal at 10 s, the collective at 19 s; 28 s at
//! 50 Hz). Writes `DIR/trust.md` (default `out/estimation`).

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Parser;
use evaluation::EvalError;
use evaluation::estimation::Case;
use evaluation::paths::workspace_root;
use evaluation::trust::{Judgement, fly, judge_all};
use fmu_estimator::{Config, Mode};

/// The in-turn trust flights.
#[derive(Parser)]
#[command(name = "estimator-trust")]
struct Options {
    /// Output folder (default `out/estimation`).
    #[arg(long)]
    out: Option<PathBuf>,
}

fn main() -> std::process::ExitCode {
    let o = Options::parse();
    evaluation::run_main("estimator-trust", || evaluate(&o))
}

/// A share to one decimal, `-` if there is none.
fn share(x: Option<f64>) -> String {
    x.map_or("-".into(), |v| format!("{v:.1}"))
}

fn row(md: &mut String, speed: f64, case: Case, setting: &str, name: &str, j: &Judgement) {
    let _ = writeln!(
        md,
        "| {speed} | {} | {setting} | {name} | {:.1} | {:.1} | {:.1} | {} | {} | {} | {} |",
        case.name(),
        j.within_5,
        j.within_40,
        j.ok_share,
        share(j.coverage),
        share(j.false_ok),
        share(j.median_ci_percent),
        share(j.median_ok_error_percent),
    );
}

fn evaluate(o: &Options) -> Result<(), EvalError> {
    let out = o
        .out
        .clone()
        .unwrap_or_else(|| workspace_root().join("out/estimation"));
    std::fs::create_dir_all(&out).map_err(|e| EvalError::file(&out, e))?;
    let shipped = fmu_estimator::fmu::default_config().map_err(EvalError::Model)?;
    let peer = Config {
        variant: Mode::EquationError.variant(),
        ..shipped.clone()
    };
    let mut md = String::from(
        "# Trust in the estimates: in-turn flights\n\nOne flight per condition with the manoeuvres in turn (3211s of 0.2 s unit: lateral cyclic at 1 s, longitudinal at 10 s, collective at 19 s; 28 s at 50 Hz), replayed through the estimator at the FMU's defaults (adaptive, MDM, window 100) and through the equation-error peer (mode 6) on the same window. Scored from 3 s after the derivative's own manoeuvre starts; `.ok` judged over the whole flight. Coverage: share of `.ok` steps whose interval holds the plant's reference (goal ≥ 90%); false `.ok`: share of `.ok` steps more than 40% off (goal ≤ 2%). Command: `cargo run --release -p evaluation --bin estimator-trust`.\n\n| speed | case | setting | derivative | within 5% | within 40% | `.ok` share | coverage | false `.ok` | median ci95 % | median `.ok` error % |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (condition, speed) in [0.0, 10.0, 20.0].into_iter().enumerate() {
        for case in [Case::Ideal, Case::Noisy] {
            let data = fly(speed, case, condition as u64)?;
            for (setting, config) in [("default", &shipped), ("equation error", &peer)] {
                for (name, judgement) in judge_all(&data, config)? {
                    if let Some(j) = judgement {
                        row(&mut md, speed, case, setting, name, &j);
                    }
                }
            }
            eprintln!("estimator-trust: {speed} m/s {} done", case.name());
        }
    }
    let path = out.join("trust.md");
    std::fs::write(&path, md).map_err(|e| EvalError::file(&path, e))?;
    eprintln!("estimator-trust: wrote {}", path.display());
    Ok(())
}
