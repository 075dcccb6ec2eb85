//! The linear analysis with the adaptive element in the loop: `evaluation/python/adaptive_loop.py`
//! on a list of cases (a flight condition, the controller's state — trim with zero weights or a
//! cosim snapshot — and the plant as it was flown), and its margins read back.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::EvalError;
use crate::paths::{packaged, python_tool, venv_python};

/// One state to analyse.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinearCase {
    /// What the state is (for tables).
    pub label: String,
    /// The plant's trim speed (m/s).
    pub speed: f64,
    /// nnrfc.fmu's serialized state, or None for trim with zero weights.
    pub snapshot: Option<PathBuf>,
    /// heli.fmu parameters and fault inputs of the flight (name → value).
    pub plant: BTreeMap<String, f64>,
    /// nnrfc.fmu settings (trim states only).
    pub controller: BTreeMap<String, f64>,
}

/// The margins at one loop break.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
pub struct AxisMargins {
    /// Upper gain margin (dB, a −180° crossing with |L| < 1; None: infinite).
    pub gain_margin_db: Option<f64>,
    /// Lower gain margin (dB, < 0: the crossing with |L| > 1 closest to 0 dB; None: none).
    #[serde(default)]
    pub lower_gain_margin_db: Option<f64>,
    /// Phase margin (deg; None: no crossover).
    pub phase_margin_deg: Option<f64>,
    /// Gain-crossover frequency (rad/s).
    pub crossover_rad_s: Option<f64>,
    /// Disk margin α (python-control `disk_margins`, balanced).
    pub disk_margin: Option<f64>,
    /// The disk margin as a symmetric gain margin (dB).
    pub disk_gain_margin_db: Option<f64>,
    /// The disk margin as a phase margin (deg).
    pub disk_phase_margin_deg: Option<f64>,
}

impl AxisMargins {
    /// The loop specifications ([`crate::loop_sweep::meets_loop_specs`]) on these margins.
    pub fn meets(&self) -> bool {
        crate::loop_sweep::meets_loop_specs(
            self.gain_margin_db,
            self.lower_gain_margin_db,
            self.phase_margin_deg,
            self.crossover_rad_s,
        )
    }
}

/// The analysis of one case.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
pub struct LinearResult {
    /// Trim speed (m/s).
    pub speed: f64,
    /// The case's label.
    pub state: String,
    /// Largest real part of the closed loop's eigenvalues (1/s).
    pub max_real_eigenvalue: Option<f64>,
    /// The update law's gains per axis, d(ν_net)/dt per [attitude, rate, acceleration]
    /// error (zero without adaptation).
    pub update_gains: BTreeMap<String, Vec<f64>>,
    /// Roll loop broken at the lateral cyclic.
    pub roll: AxisMargins,
    /// Pitch loop broken at the longitudinal cyclic.
    pub pitch: AxisMargins,
}

/// Eigenvalues at zero or below: the heading and position integrators sit at zero, found
/// by the linearization to about 1e-6.
pub const ZERO_EIGENVALUE: f64 = 1e-6;

impl LinearResult {
    /// Every specification met: no eigenvalue in the right half plane, both loops' margins.
    pub fn meets(&self) -> bool {
        self.max_real_eigenvalue
            .is_some_and(|e| e <= ZERO_EIGENVALUE)
            && self.roll.meets()
            && self.pitch.meets()
    }
}

/// Runs adaptive_loop.py on `cases` (written to `work/linear_cases.json`; results to
/// `work/linear.json`).
pub fn analyse(cases: &[LinearCase], work: &Path) -> Result<Vec<LinearResult>, EvalError> {
    let input = work.join("linear_cases.json");
    let output = work.join("linear.json");
    let text = serde_json::to_string_pretty(cases).map_err(|e| EvalError::file(&input, e))?;
    std::fs::write(&input, text).map_err(|e| EvalError::file(&input, e))?;
    let o = std::process::Command::new(venv_python()?)
        .arg(python_tool("adaptive_loop.py"))
        .arg(packaged("target/fmu/heli.fmu")?)
        .arg(packaged("target/fmu/nnrfc.fmu")?)
        .arg("--cases")
        .arg(&input)
        .arg("--json")
        .arg(&output)
        .output()
        .map_err(|e| EvalError::Tool {
            tool: "adaptive_loop.py".into(),
            why: e.to_string(),
        })?;
    // Exit 1 means a specification is not met, which the tables show; anything else failed.
    if !matches!(o.status.code(), Some(0 | 1)) {
        return Err(EvalError::Tool {
            tool: "adaptive_loop.py".into(),
            why: String::from_utf8_lossy(&o.stderr).into_owned(),
        });
    }
    let text = std::fs::read_to_string(&output).map_err(|e| EvalError::file(&output, e))?;
    serde_json::from_str(&text).map_err(|e| EvalError::file(&output, e))
}
