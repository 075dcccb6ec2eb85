//! `cargo run --release -p evaluation --bin bench-nnrfc`: the controller's cost per step
//! against the 20 ms budget, and the closed loop's real-time factor through cosim against
//! the same loop as direct Rust calls.
//!
//! The flight is the CI fault scenario (hover, 5 degree roll and pitch doublets, cyclic
//! excitation, lateral cyclic effectiveness 50% at 20 s, NN-RFC with the estimator at
//! its defaults, adaptive MDM at window 100; 2000 steps of 20 ms). Direct: plant, estimator and controller
//! libraries called in a loop (`evaluation::closed_loop::fly`), each controller and
//! estimator step timed. cosim: `closed_loop.ssp` with the scenario of
//! `closed_loop_cases::scenario`, run in memory. Runs alternate, medians of 5 each.
//! Writes target/bench/nnrfc.json.

use std::time::Instant;

use evaluation::EvalError;
use evaluation::bench::{median, percentile, write_report};
use evaluation::closed_loop::{FaultEvent, Run, fly};
use evaluation::closed_loop_cases::{VARIANTS, excitation, fault_cases, scenario};
use evaluation::cosim::run_master;
use evaluation::paths::{packaged, workspace_root};
use fmu_nnrfc::Config;
use xcell::Faults;
use xcell::plant::PlantConfig;

const REPEATS: usize = 5;
const DURATION: f64 = 40.0;

fn commands(t: f64) -> [f64; 2] {
    let a = 5f64.to_radians();
    let doublet = |t0: f64| {
        if (t0..t0 + 2.0).contains(&t) {
            a
        } else if (t0 + 2.0..t0 + 4.0).contains(&t) {
            -a
        } else {
            0.0
        }
    };
    [doublet(2.0) + doublet(22.0), doublet(10.0) + doublet(30.0)]
}

/// Nanosecond timings as ascending microseconds.
fn sorted_us(ns: &[u64]) -> Vec<f64> {
    let mut us: Vec<f64> = ns.iter().map(|&t| t as f64 / 1e3).collect();
    us.sort_by(f64::total_cmp);
    us
}

/// The benchmark takes no arguments (a misspelt one is an error, not ignored).
#[derive(clap::Parser)]
#[command(
    name = "bench-nnrfc",
    about = "See the module documentation and the README's Speed section"
)]
struct Options {}

fn main() -> std::process::ExitCode {
    let _: Options = clap::Parser::parse();
    evaluation::run_main("bench-nnrfc", bench)
}

fn bench() -> Result<(), EvalError> {
    let ssp = packaged("target/ssp/closed_loop.ssp")?;
    let nn_rfc = VARIANTS[3];
    let text = scenario(&fault_cases()[0], &nn_rfc);
    let dir = workspace_root().join("scenarios");
    let run = Run {
        plant: PlantConfig {
            seed: 2011,
            ..PlantConfig::default()
        },
        controller: Config::default(),
        estimator: Some(fmu_estimator::Config::for_mode(
            fmu_estimator::Mode::Adaptive,
        )),
        commands,
        excitation,
        fault: Some(FaultEvent {
            time: 20.0,
            faults: Faults {
                eff_lat: 0.5,
                ..Faults::default()
            },
        }),
        duration: DURATION,
    };
    let (mut direct, mut cosim) = (Vec::new(), Vec::new());
    let (mut controller_ns, mut estimator_ns) = (Vec::new(), Vec::new());
    for _ in 0..REPEATS {
        let clock = Instant::now();
        let trace = fly(&run)?;
        direct.push(clock.elapsed().as_secs_f64());
        controller_ns.extend(trace.controller_ns);
        estimator_ns.extend(trace.estimator_ns);
        let clock = Instant::now();
        let m = run_master(&ssp, &text, &dir)?;
        cosim.push(clock.elapsed().as_secs_f64());
        if m.table.rows.len() != 2001 {
            return Err(EvalError::Model(format!(
                "the cosim run stopped early: {:?}",
                m.outcome.ending
            )));
        }
    }
    let (d, c) = (median(direct), median(cosim));
    let (controller_us, estimator_us) = (sorted_us(&controller_ns), sorted_us(&estimator_ns));
    let quantiles = |v: &[f64]| [0.5, 0.99, 1.0].map(|p| percentile(v, p));
    let (ctl, est) = (quantiles(&controller_us), quantiles(&estimator_us));
    println!(
        "1. controller step (NN-RFC, 2 axes, 30-unit network), {} steps",
        controller_ns.len()
    );
    println!(
        "   median {:.2} µs, p99 {:.2} µs, worst {:.2} µs: {:.0} times inside the 20 ms budget (median)",
        ctl[0],
        ctl[1],
        ctl[2],
        20_000.0 / ctl[0]
    );
    println!(
        "   estimator step beside it: median {:.1} µs, p99 {:.0} µs, worst {:.0} µs",
        est[0], est[1], est[2]
    );
    println!("2. closed loop, 40 s at 50 Hz (medians of {REPEATS})");
    println!(
        "   direct Rust calls  {:.3} s   real-time factor {:.0}",
        d,
        DURATION / d
    );
    println!(
        "   cosim (in memory)  {:.3} s   real-time factor {:.0}   cosim / direct = {:.3}",
        c,
        DURATION / c,
        c / d
    );
    let json = serde_json::json!({
        "controller_step_us": {"median": ctl[0], "p99": ctl[1], "worst": ctl[2]},
        "estimator_step_us": {"median": est[0], "p99": est[1], "worst": est[2]},
        "direct_s": d, "cosim_s": c,
        "direct_rtf": DURATION / d, "cosim_rtf": DURATION / c,
    });
    write_report("nnrfc", &json)
}
