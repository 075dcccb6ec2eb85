//! `cargo run --release -p evaluation --bin bench-campaign`: what a campaign costs.
//!
//! The smoke campaign (`campaigns/smoke.toml`, 12 closed-loop runs of 10 s) three ways, in
//! alternating blocks, medians reported:
//! - `cosim campaign run --jobs 1` and `--jobs 2`: throughput in runs per second, and the
//!   speed-up of two workers on this machine's cores;
//! - the same 12 runs as plain `cosim run`s one after another (each run's rendered scenario
//!   without its plots, so both sides do the same work but the CSV that `cosim run` always
//!   writes): the campaign's overhead per run against the run itself; and against the
//!   runs' own time inside the worker (from the journal), the pool's own cost.
//!
//! Needs `cargo xtask package` and `cargo build --release -p master` (the cosim binary).

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use evaluation::EvalError;
use evaluation::bench::{median, write_report};
use evaluation::paths::{built, packaged, workspace_root};
use master::campaign::{Campaign, expand};

const BLOCKS: usize = 5;

/// Runs `cosim args` and returns its wall time (s); a failure is an error.
fn timed(cosim: &Path, args: &[&str]) -> Result<f64, EvalError> {
    let started = Instant::now();
    let out = Command::new(cosim)
        .args(args)
        .output()
        .map_err(|e| EvalError::Tool {
            tool: "cosim".into(),
            why: e.to_string(),
        })?;
    let wall = started.elapsed().as_secs_f64();
    if !out.status.success() {
        return Err(EvalError::Tool {
            tool: format!("cosim {}", args.join(" ")),
            why: String::from_utf8_lossy(&out.stderr).into_owned(),
        });
    }
    Ok(wall)
}

fn path_arg(p: &Path) -> Result<&str, EvalError> {
    p.to_str().ok_or_else(|| EvalError::file(p, "not UTF-8"))
}

fn main() -> std::process::ExitCode {
    match bench() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bench-campaign: {e}");
            std::process::ExitCode::from(e.exit_code())
        }
    }
}

fn bench() -> Result<(), EvalError> {
    let cosim = built(
        "target/release/cosim",
        "run `cargo build --release -p master`",
    )?;
    let system = packaged("target/ssp/closed_loop.ssp")?;
    let file = workspace_root().join("campaigns/smoke.toml");
    let campaign = Campaign::load(&file).map_err(|e| EvalError::file(&file, e))?;
    let runs = expand(&campaign).map_err(|e| EvalError::file(&file, e))?;
    let tmp = tempfile::tempdir().map_err(|e| EvalError::file("temporary folder", e))?;
    // The plain runs' scenarios: each run's rendered scenario without its plots.
    let mut scenarios = Vec::new();
    for run in &runs {
        let mut doc: toml::Table = run
            .scenario_text
            .parse()
            .map_err(|e| EvalError::file(&file, e))?;
        doc.remove("plot");
        let path = tmp.path().join(format!("{}.toml", run.place.id));
        let text = toml::to_string(&doc).map_err(|e| EvalError::file(&path, e))?;
        std::fs::write(&path, text).map_err(|e| EvalError::file(&path, e))?;
        scenarios.push(path);
    }
    let n = runs.len() as f64;
    let (mut one, mut two, mut plain) = (Vec::new(), Vec::new(), Vec::new());
    // The runs' own time inside the worker (loading, setting up, flying), from the journal.
    let mut inside = Vec::new();
    for block in 0..BLOCKS {
        for jobs in [1, 2] {
            let out = tmp.path().join(format!("campaign-{block}-{jobs}"));
            let t = timed(
                &cosim,
                &[
                    "campaign",
                    "run",
                    path_arg(&file)?,
                    "--out",
                    path_arg(&out)?,
                    "--jobs",
                    &jobs.to_string(),
                    "--quiet",
                ],
            )?;
            if jobs == 1 {
                one.push(t);
                let journal =
                    master::campaign::Journal::open(&out).map_err(|e| EvalError::file(&out, e))?;
                inside.push(journal.rows().iter().map(|r| r.wall_time_s).sum::<f64>());
            } else {
                two.push(t);
            }
        }
        let mut t = 0.0;
        for s in &scenarios {
            let out = tmp.path().join(format!("plain-{block}"));
            t += timed(
                &cosim,
                &[
                    "run",
                    path_arg(&system)?,
                    "--scenario",
                    path_arg(s)?,
                    "--out",
                    path_arg(&out)?,
                    "--quiet",
                ],
            )?;
        }
        plain.push(t);
        println!(
            "block {}: campaign 1 worker {:.2} s, 2 workers {:.2} s, plain runs {:.2} s",
            block + 1,
            one[block],
            two[block],
            plain[block]
        );
    }
    let (one, two, plain, inside) = (median(one), median(two), median(plain), median(inside));
    let speedup = one / two;
    let overhead = one / plain - 1.0;
    let pool = one / inside - 1.0;
    println!(
        "\n{} runs, medians of {BLOCKS} blocks:\n  campaign, 1 worker   {:.2} runs/s ({:.3} s per run)\n  campaign, 2 workers  {:.2} runs/s: {speedup:.2}x one worker (goal >= 1.8)\n  plain cosim run      {:.3} s per run: the campaign per run {:+.1}% against it (goal <= 5%)\n  inside the worker    {:.3} s per run: the pool's own cost (expansion, processes, journal, table) {:+.1}%",
        runs.len(),
        n / one,
        one / n,
        n / two,
        plain / n,
        100.0 * overhead,
        inside / n,
        100.0 * pool
    );
    let report = serde_json::json!({
        "runs": runs.len(),
        "blocks": BLOCKS,
        "campaign_1_worker_runs_per_s": n / one,
        "campaign_2_workers_runs_per_s": n / two,
        "speedup_2_over_1": speedup,
        "plain_cosim_run_s_per_run": plain / n,
        "campaign_1_worker_s_per_run": one / n,
        "overhead_per_run": overhead,
        "inside_worker_s_per_run": inside / n,
        "pool_overhead": pool,
    });
    write_report("campaign", &report)
}
