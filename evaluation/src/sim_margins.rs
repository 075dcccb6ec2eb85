//! Margins by simulation, the practice for adaptive flight controllers where frequency
//! margins are not defined: a gain k and, separately, a pure delay inserted at an actuator
//! (the plant's `eff_lat`/`eff_lon` and `delay_lat`/`delay_lon` inputs) while the closed loop
//! flies 5° doublets in roll and pitch; the loop "holds" when it stays safe and has settled
//! at the end, and bisection finds the gain and delay at which it stops holding.

use std::fmt::Write;
use std::path::Path;

use master::engine::Ending;

use crate::EvalError;
use crate::cosim::{Table, run_master};
use crate::loop_metrics::{Axis, SAFE_ATTITUDE, largest_excursion, rms_following_error};

/// Length of a margin run (s): roll doublet from 2 s, pitch doublet from 7 s, both 1 s
/// halves, then 7 s held.
pub const DURATION: f64 = 19.0;
/// Where the settling window starts (s): 8 s after the pitch doublet began.
pub const SETTLED_FROM: f64 = 15.0;
/// The largest RMS model-following error over the settling window that counts as settled
/// (rad): 0.5°, about five times the calm nominal error with the estimator running and ten
/// times below a limit cycle that the eye sees.
pub const SETTLED_RMS: f64 = 0.5 * std::f64::consts::PI / 180.0;
/// Doublet amplitude (rad): 5°.
pub const DOUBLET: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// Where the perturbation is inserted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Actuator {
    /// Lateral cyclic (the roll loop).
    Lateral,
    /// Longitudinal cyclic (the pitch loop).
    Longitudinal,
    /// Both cyclics at once.
    Both,
}

impl Actuator {
    /// Name for tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::Lateral => "lateral",
            Self::Longitudinal => "longitudinal",
            Self::Both => "both",
        }
    }

    /// The attitude loops it drives: roll for the lateral cyclic, pitch for the longitudinal.
    pub fn loops(self) -> &'static [Axis] {
        match self {
            Self::Lateral => &[Axis::Roll],
            Self::Longitudinal => &[Axis::Pitch],
            Self::Both => &[Axis::Roll, Axis::Pitch],
        }
    }

    fn axes(self) -> &'static [&'static str] {
        match self {
            Self::Lateral => &["lat"],
            Self::Longitudinal => &["lon"],
            Self::Both => &["lat", "lon"],
        }
    }
}

/// What is inserted at the actuator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Perturbation {
    /// The cyclic perturbation scaled by k (1 is none).
    Gain(f64),
    /// The cyclic delayed by this many seconds (0 is none).
    Delay(f64),
}

impl Perturbation {
    /// The plant inputs (`heli.eff_<axis>` or `heli.delay_<axis>`) that insert it at
    /// `actuator`, each with its value.
    pub fn plant_inputs(self, actuator: Actuator) -> Vec<(String, f64)> {
        let (input, value) = match self {
            Self::Gain(k) => ("eff", k),
            Self::Delay(d) => ("delay", d),
        };
        actuator
            .axes()
            .iter()
            .map(|axis| (format!("heli.{input}_{axis}"), value))
            .collect()
    }
}

/// The controller flown: `nnrfc` parameters beyond the speed.
#[derive(Debug, Clone, PartialEq)]
pub struct Flown {
    /// Name for tables.
    pub name: &'static str,
    /// `"nnrfc.<name>" = value` lines for `[parameters]` (the shipped controller: none).
    pub parameters: Vec<(&'static str, String)>,
}

impl Flown {
    /// nnrfc.fmu at its defaults, the estimator connected at its defaults.
    pub fn shipped() -> Self {
        Self {
            name: "NN-RFC (shipped)",
            parameters: Vec::new(),
        }
    }

    /// The shipped controller with its derivatives frozen at a priori (adaptation on): no
    /// estimate makes up for a perturbed gain, so what holds is the loop's own margin, the
    /// one a broken-loop sweep measures.
    pub fn frozen_derivatives() -> Self {
        Self {
            name: "NN-RFC, a priori derivatives",
            parameters: vec![("use_estimates", "false".into())],
        }
    }

    /// Plain dynamic inversion on a priori derivatives.
    pub fn plain_di() -> Self {
        Self {
            name: "plain DI",
            parameters: vec![
                ("use_estimates", "false".into()),
                ("adaptation", "false".into()),
            ],
        }
    }
}

/// The scenario of one margin run.
pub fn scenario(speed: f64, flown: &Flown, actuator: Actuator, p: Perturbation) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "description = \"margin by simulation: {} at {speed} m/s, {p:?} at the {} actuator\"\n\n[experiment]\nstart = 0.0\nstop = {DURATION:?}\nstep = 0.02\nalgorithm = \"jacobi\"\n\n[parameters]\n\"heli.trim_speed\" = {speed:?}\n\"nnrfc.trim_speed\" = {speed:?}",
        flown.name,
        actuator.name()
    );
    for (k, v) in &flown.parameters {
        let _ = writeln!(s, "\"nnrfc.{k}\" = {v}");
    }
    for (input, value) in p.plant_inputs(actuator) {
        let _ = writeln!(s, "\"{input}\" = {value:?}");
    }
    for (target, start) in [("phi_ref", 2.0), ("theta_ref", 7.0)] {
        let _ = writeln!(
            s,
            "\n[[signal]]\ntarget = \"{target}\"\nkind = \"doublet\"\nstart = {start:?}\namplitude = {DOUBLET:?}\nduration = 1.0"
        );
    }
    let _ = writeln!(
        s,
        "\n[record]\nsignals = [\"heli.truth.phi\", \"heli.truth.theta\", \"nnrfc.phi_rm\", \"nnrfc.theta_rm\", \"nnrfc.trim.phi\", \"nnrfc.trim.theta\", \"nnrfc.delta_lon\", \"nnrfc.delta_lat\"]"
    );
    s
}

/// How one margin run went.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// Whether the loop held: completed, safe and settled.
    pub held: bool,
    /// Largest attitude excursion from trim (deg).
    pub excursion_deg: f64,
    /// RMS model-following error over the settling window, roll and pitch (deg).
    pub settled_rms_deg: [f64; 2],
}

/// Judges a margin run's table.
pub fn judge(table: &Table, completed: bool) -> Result<Outcome, EvalError> {
    let excursion = if table.rows.is_empty() {
        f64::INFINITY
    } else {
        largest_excursion(table)?
    };
    let rms = [Axis::Roll, Axis::Pitch].map(|a| {
        rms_following_error(table, a, SETTLED_FROM, DURATION + 1e-9).unwrap_or(f64::INFINITY)
    });
    let settled = rms.iter().all(|r| r.is_finite() && *r <= SETTLED_RMS);
    Ok(Outcome {
        held: completed && excursion < SAFE_ATTITUDE && settled,
        excursion_deg: excursion.to_degrees(),
        settled_rms_deg: rms.map(f64::to_degrees),
    })
}

/// Flies one margin run through cosim.
pub fn fly(
    ssp: &Path,
    dir: &Path,
    speed: f64,
    flown: &Flown,
    actuator: Actuator,
    p: Perturbation,
) -> Result<Outcome, EvalError> {
    let run = run_master(ssp, &scenario(speed, flown, actuator, p), dir)?;
    judge(&run.table, run.outcome.ending == Ending::Completed)
}

/// The margins of one controller, speed and actuator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Margins {
    /// The smallest k above 1 at which the loop stops holding (None: holds up to `k_max`).
    pub gain_up: Option<f64>,
    /// The largest k below 1 at which it stops holding (None: holds down to `k_min`).
    pub gain_down: Option<f64>,
    /// The smallest delay at which it stops holding (s; None: holds up to `delay_max`).
    pub delay: Option<f64>,
}

/// Bisection of a monotone hold/fail boundary between `held` (holds) and `lost` (does not)
/// to `tolerance`: the first value found failing.
fn bisect(
    mut held: f64,
    mut lost: f64,
    tolerance: f64,
    mut holds: impl FnMut(f64) -> Result<bool, EvalError>,
) -> Result<f64, EvalError> {
    while (lost - held).abs() > tolerance {
        let mid = 0.5 * (held + lost);
        if holds(mid)? {
            held = mid;
        } else {
            lost = mid;
        }
    }
    Ok(lost)
}

/// Search bounds and tolerances of [`margins`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Search {
    /// Largest gain tried.
    pub k_max: f64,
    /// Smallest gain tried.
    pub k_min: f64,
    /// Longest delay tried (s).
    pub delay_max: f64,
    /// Gain tolerance (in k).
    pub k_tolerance: f64,
    /// Delay tolerance (s).
    pub delay_tolerance: f64,
}

impl Default for Search {
    fn default() -> Self {
        Self {
            k_max: 4.0,
            k_min: 0.1,
            delay_max: 0.4,
            k_tolerance: 0.05,
            delay_tolerance: 0.005,
        }
    }
}

/// Finds the gain and delay margins by bisection (each bound first checked to fail).
pub fn margins(
    ssp: &Path,
    dir: &Path,
    speed: f64,
    flown: &Flown,
    actuator: Actuator,
    search: &Search,
) -> Result<Margins, EvalError> {
    let holds = |p: Perturbation| -> Result<bool, EvalError> {
        Ok(fly(ssp, dir, speed, flown, actuator, p)?.held)
    };
    let gain_up = if holds(Perturbation::Gain(search.k_max))? {
        None
    } else {
        Some(bisect(1.0, search.k_max, search.k_tolerance, |k| {
            holds(Perturbation::Gain(k))
        })?)
    };
    let gain_down = if holds(Perturbation::Gain(search.k_min))? {
        None
    } else {
        Some(bisect(1.0, search.k_min, search.k_tolerance, |k| {
            holds(Perturbation::Gain(k))
        })?)
    };
    let delay = if holds(Perturbation::Delay(search.delay_max))? {
        None
    } else {
        Some(bisect(
            0.0,
            search.delay_max,
            search.delay_tolerance,
            |d| holds(Perturbation::Delay(d)),
        )?)
    };
    Ok(Margins {
        gain_up,
        gain_down,
        delay,
    })
}
