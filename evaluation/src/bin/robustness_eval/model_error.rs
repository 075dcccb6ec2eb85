//! The plant's physical parameters off nominal: tracking of plain DI and the shipped
//! controller, and the linear specifications at the end of each flight.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use evaluation::EvalError;
use evaluation::closed_loop_cases::{Extras, SPEEDS, VARIANTS, attitude_case};
use evaluation::robustness::fly;
use evaluation::robustness::linear::LinearCase;
use evaluation::robustness::model_error::DISPERSIONS;

use super::{linear_table, write};

/// The controller's state is analysed here (s): the end of the run.
const SNAPSHOT: f64 = 39.0;

/// Flies every dispersion at every speed with both controllers; writes `model_error.md`.
pub fn study(ssp: &Path, out: &Path, snapshots: &Path) -> Result<(), EvalError> {
    let mut runs = String::from(
        "| speed | plant | DI RMS roll/pitch ° | NN-RFC RMS roll/pitch ° | DI max ° | NN-RFC max ° | safe DI / NN-RFC |\n|---|---|---|---|---|---|---|\n",
    );
    let mut linear = Vec::new();
    for speed in SPEEDS {
        let case = attitude_case(speed, 5.0, false);
        for (n, d) in DISPERSIONS.iter().enumerate() {
            let Some(parameter) = d.parameter_line() else {
                continue;
            };
            let extras = Extras {
                no_excitation: true,
                parameters: vec![parameter],
                ..Extras::default()
            };
            let mut rms = Vec::new();
            for (k, v) in [(0, &VARIANTS[0]), (3, &VARIANTS[3])] {
                let stem = format!("model_error_{n}_{speed}_{k}");
                let f = fly(
                    ssp,
                    &case,
                    v,
                    &extras,
                    Some((&[SNAPSHOT], snapshots, &stem)),
                )?;
                let whole = |m: &evaluation::closed_loop_cases::Metrics| {
                    // RMS over the whole run from both halves (equal lengths).
                    [0, 1].map(|a| {
                        ((m.rms_before_deg[a].powi(2) + m.rms_after_deg[a].powi(2)) / 2.0).sqrt()
                    })
                };
                rms.push((
                    whole(&f.metrics),
                    f.metrics.largest_excursion_deg,
                    f.metrics.safe,
                ));
                for (_, file) in &f.snapshots {
                    let mut plant = BTreeMap::new();
                    plant.insert(d.parameter.to_string(), d.value().unwrap_or(f64::NAN));
                    linear.push(LinearCase {
                        label: format!("{}, {}", v.name, d.name),
                        speed,
                        snapshot: Some(file.clone()),
                        plant,
                        controller: BTreeMap::new(),
                    });
                }
            }
            if let [(di, di_max, di_safe), (nn, nn_max, nn_safe)] = rms[..] {
                let _ = writeln!(
                    runs,
                    "| {speed} | {} | {:.3} / {:.3} | {:.3} / {:.3} | {di_max:.1} | {nn_max:.1} | {di_safe} / {nn_safe} |",
                    d.name, di[0], di[1], nn[0], nn[1]
                );
                eprintln!(
                    "robustness-eval: model error {speed} m/s {}: DI {:.3}/{:.3}, NN-RFC {:.3}/{:.3} deg",
                    d.name, di[0], di[1], nn[0], nn[1]
                );
            }
        }
    }
    let table = linear_table(&linear, out)?;
    let md = format!(
        "# Model error\n\nheli.fmu's parameters off the nominal X-Cell that nnrfc.fmu's a priori model is built on, one at a time (τ_e through the stabilizer bar's Lock number γ_fb), the calm 5° steps and doublets (40 s, no excitation) flown by plain DI and the NN-RFC as shipped. RMS: model-following error over the whole run. Then the linear analysis (`adaptive_loop.py`) of each controller's state at {SNAPSHOT} s with the dispersed plant. Command: `cargo run --release -p evaluation --bin robustness-eval -- --only model-error`.\n\n{runs}\n## Specifications with the dispersed plant\n\n{table}"
    );
    write(out, "model_error.md", &md)
}
