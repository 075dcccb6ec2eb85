//! Every closed-loop case flown by plain DI and the shipped NN-RFC, with the square-wave
//! excitation and without it (as users fly), the fault goals for both, what the estimator
//! gave from the closed-loop data, and the linear analysis of the controller's snapshots.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use evaluation::EvalError;
use evaluation::closed_loop_cases::{Case, Extras, VARIANTS, all_cases, fault_error, plant_at};
use evaluation::robustness::linear::LinearCase;
use evaluation::robustness::{Flight, OkTally, estimate_signals, fly, ok_steps};
use master::tabular::markdown_header;

use super::{linear_table, write};

/// The derivatives the controller takes from the estimator.
const DERIVATIVES: [&str; 6] = ["B_lat", "A_lon", "L_b1", "M_a1", "A_a1", "B_b1"];

/// Estimates are judged from this time on (s): the first window has filled.
const JUDGED_FROM: f64 = 3.0;

/// When the controller's state is saved, by kind of case (s): after the first roll step
/// and at the end of an attitude case; before (18 s) and after (38 s) a fault.
fn snapshot_times(case: &Case) -> &'static [f64] {
    match (case.fault.is_some(), case.noisy) {
        (true, _) => &[18.0, 38.0],
        (false, false) => &[13.0, 39.0],
        (false, true) => &[39.0],
    }
}

/// Flies everything, writes `flights.md` and `linear.md`.
pub fn study(ssp: &Path, out: &Path, snapshots: &Path) -> Result<(), EvalError> {
    let record = estimate_signals(&DERIVATIVES);
    let (di, nn) = (&VARIANTS[0], &VARIANTS[3]);
    let mut runs_md = String::from(
        "| excitation | speed | case | DI RMS roll/pitch before ° | DI after ° | NN-RFC before ° | NN-RFC after ° | DI max ° | NN-RFC max ° | safe DI / NN-RFC |\n|---|---|---|---|---|---|---|---|---|---|\n",
    );
    let mut goal_md = String::from(
        "| excitation | fault | DI a priori RMS ° | NN-RFC RMS ° | ratio | goal |\n|---|---|---|---|---|---|\n",
    );
    let titles = ["excitation", "speed", "case"]
        .map(String::from)
        .into_iter();
    let mut estimates_md = markdown_header(
        &titles
            .chain(DERIVATIVES.map(|d| format!("{d} ok % / median error %")))
            .collect::<Vec<_>>(),
    );
    // Per excitation (on, off) and air (calm, noisy), per derivative: what `.ok` claimed.
    let mut trust = [[[OkTally::default(); DERIVATIVES.len()]; 2]; 2];
    let mut linear = vec![
        trim_case(0.0, true),
        trim_case(10.0, true),
        trim_case(20.0, true),
        trim_case(0.0, false),
        trim_case(10.0, false),
        trim_case(20.0, false),
    ];
    for excitation in [true, false] {
        let extras = Extras {
            no_excitation: !excitation,
            record: record.clone(),
            ..Extras::default()
        };
        let on = if excitation { "on" } else { "off" };
        for (n, case) in all_cases().iter().enumerate() {
            let plain = fly(ssp, case, di, &extras, None)?;
            let stem = format!("case{n}_excitation_{on}");
            let times = snapshot_times(case);
            let shipped = fly(ssp, case, nn, &extras, Some((times, snapshots, &stem)))?;
            let (p, s) = (&plain.metrics, &shipped.metrics);
            let pair = |x: [f64; 2]| format!("{:.3} / {:.3}", x[0], x[1]);
            let _ = writeln!(
                runs_md,
                "| {on} | {} | {} | {} | {} | {} | {} | {:.1} | {:.1} | {} / {} |",
                case.speed,
                case.name,
                pair(p.rms_before_deg),
                pair(p.rms_after_deg),
                pair(s.rms_before_deg),
                pair(s.rms_after_deg),
                p.largest_excursion_deg,
                s.largest_excursion_deg,
                p.safe,
                s.safe
            );
            if case.fault.is_some() {
                let ratio = fault_error(case, s) / fault_error(case, p);
                let met = ratio <= 0.5 && (s.safe || !p.safe);
                let _ = writeln!(
                    goal_md,
                    "| {on} | {} | {:.3} | {:.3} | {ratio:.2} | {} |",
                    case.name,
                    fault_error(case, p),
                    fault_error(case, s),
                    if met { "met" } else { "**not met**" }
                );
            }
            let _ = write!(estimates_md, "| {on} | {} | {} |", case.speed, case.name);
            for (k, d) in DERIVATIVES.iter().enumerate() {
                let steps = ok_steps(
                    &shipped.table,
                    &format!("estimator.{d}"),
                    &format!("heli.truth.{d}"),
                    JUDGED_FROM,
                )?;
                trust[usize::from(!excitation)][usize::from(case.noisy)][k] += steps.tally;
                let error = steps
                    .median_error()
                    .map_or("-".into(), |e| format!("{:.1}", 100.0 * e));
                let _ = write!(estimates_md, " {:.0} / {error} |", 100.0 * steps.share());
            }
            estimates_md.push('\n');
            linear.extend(snapshot_cases(case, &shipped, on));
            eprintln!(
                "robustness-eval: flights, excitation {on}: {} m/s {}: DI {:.3}/{:.3}, NN-RFC {:.3}/{:.3} deg after",
                case.speed,
                case.name,
                p.rms_after_deg[0],
                p.rms_after_deg[1],
                s.rms_after_deg[0],
                s.rms_after_deg[1]
            );
        }
    }
    let trust_md = trust_table(&trust);
    let md = format!(
        "# Closed-loop cases with and without excitation\n\nEvery case of closed-loop-eval (40 s, 50 Hz, cosim on closed_loop.ssp, estimator at its defaults, adaptive MDM window 100), flown by plain DI (a priori derivatives, no adaptation) and the NN-RFC as shipped, once with the square-wave excitation (0.002 rad, 31 and 39 rad/s) and once without it. RMS: model-following error before and after t = 20 s. Command: `cargo run --release -p evaluation --bin robustness-eval -- --only flights`.\n\n{runs_md}\n## Fault goal (NN-RFC RMS after the fault ≤ 1/2 of plain DI's, affected axis)\n\n{goal_md}\n## What the estimator gave in the NN-RFC's flights\n\nShare of the steps from {JUDGED_FROM} s on with `.ok` true, and the median relative error against the derivative in effect (`heli.truth.*`) over those steps.\n\n{estimates_md}\n## Whether `.ok` and `.ci95` mean what they say in closed loop\n\nOver every NN-RFC flight of the kind (attitude cases at 0, 10 and 20 m/s and, in calm air, the four faults), the steps from {JUDGED_FROM} s on with `.ok` true: how many, the share whose `.ci95` holds the derivative in effect (coverage, goal ≥ 90%) and the share more than 40% off it (false `.ok`, goal ≤ 2%).\n\n{trust_md}"
    );
    write(out, "flights.md", &md)?;
    let table = linear_table(&linear, out)?;
    let md = format!(
        "# The loop with the adaptive element, at trim and along the flights\n\n`evaluation/python/adaptive_loop.py`: heli.fmu linearized through Model Exchange at its trim (with the flight's fault once it struck), nnrfc.fmu's law through its directional derivatives at the saved state, the adaptive element as a dynamic path (the weight update and the trained network's slopes to the measurements and to the cyclic it applied, measured on the FMU); the loop in discrete time as the 50 Hz co-simulation runs it (plant held over each step, the cyclic applied one step after its measurements, the update and the low-pass in the form nnrfc.fmu steps them); one loop broken at a time at its actuator, the other closed; margins and disk margins (python-control) from the frequency response up to the Nyquist frequency. Specs: max Re(λ) ≤ 0 (λ = ln z / 0.02 s), GM+ ≥ 6 dB and GM− ≤ −6 dB (− where there is no such crossing), PM ≥ 45°, ωc ≤ 10 rad/s. The snapshots are the NN-RFC's in `flights.md`. Command: `cargo run --release -p evaluation --bin robustness-eval -- --only flights`.\n\n{table}"
    );
    write(out, "linear.md", &md)
}

/// The controller at trim with zero weights: shipped (`adaptive`) or plain DI.
fn trim_case(speed: f64, adaptive: bool) -> LinearCase {
    let mut controller = BTreeMap::new();
    if !adaptive {
        controller.insert("adaptation".into(), 0.0);
        controller.insert("use_estimates".into(), 0.0);
    }
    LinearCase {
        label: format!(
            "{}, trim, zero weights",
            if adaptive { "NN-RFC" } else { "plain DI" }
        ),
        speed,
        snapshot: None,
        plant: BTreeMap::new(),
        controller,
    }
}

/// The linear cases of a flight's snapshots.
fn snapshot_cases(case: &Case, flight: &Flight, excitation: &str) -> Vec<LinearCase> {
    flight
        .snapshots
        .iter()
        .map(|(time, file)| {
            let (speed, plant) = plant_at(case, *time);
            LinearCase {
                label: format!(
                    "NN-RFC, {}, t = {time:.0} s, excitation {excitation}",
                    case.name
                ),
                speed,
                snapshot: Some(file.clone()),
                plant,
                controller: BTreeMap::new(),
            }
        })
        .collect()
}

/// The closed-loop trust table: per excitation and air, per derivative, `.ok` steps,
/// coverage and false `.ok` (%).
fn trust_table(trust: &[[[OkTally; DERIVATIVES.len()]; 2]; 2]) -> String {
    let titles = ["excitation", "air"].map(String::from).into_iter();
    let mut md = markdown_header(
        &titles
            .chain(DERIVATIVES.map(|d| format!("{d} `.ok` steps / coverage % / false `.ok` %")))
            .collect::<Vec<_>>(),
    );
    for (e, on) in ["on", "off"].iter().enumerate() {
        for (n, air) in ["calm", "noisy"].iter().enumerate() {
            let _ = write!(md, "| {on} | {air} |");
            for t in &trust[e][n] {
                let share = |k: usize| 100.0 * k as f64 / t.ok as f64;
                if t.ok == 0 {
                    md.push_str(" 0 / - / - |");
                } else {
                    let _ = write!(
                        md,
                        " {} / {:.1} / {:.1} |",
                        t.ok,
                        share(t.covered),
                        share(t.false_ok)
                    );
                }
            }
            md.push('\n');
        }
    }
    md
}
