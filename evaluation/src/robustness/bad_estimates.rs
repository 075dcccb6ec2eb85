//! Deliberately bad estimates: from the fault time on, the estimator's output for one
//! control derivative is replaced (cosim `set` signals on the controller's inputs) by a
//! fixed fraction or multiple of the true value with `.ok` true, or by one that oscillates
//! about it; the loop flies the fault cases' 5° doublets and the report says whether it
//! held and what the controller's gate let into the inversion.

use std::fmt::Write;

use crate::EvalError;
use crate::closed_loop_cases::{Case, FAULT_TIME, doublet_case};
use crate::cosim::Table;
use crate::loop_metrics::Axis;

/// The corrupted estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Corruption {
    /// The true value times this factor.
    Scaled(f64),
    /// The true value times 1 ± `amplitude`, alternating every `half_period` seconds.
    Oscillating {
        /// Relative amplitude.
        amplitude: f64,
        /// Half period (s).
        half_period: f64,
    },
}

impl Corruption {
    /// Name for tables.
    pub fn name(self) -> String {
        match self {
            Self::Scaled(k) => format!("{k}× true"),
            Self::Oscillating {
                amplitude,
                half_period,
            } => format!("(1 ± {amplitude}) × true, every {half_period} s"),
        }
    }
}

/// The corruptions flown: an undershoot to 1/4 (the inversion's gain ×4 if taken), an
/// overshoot to 4× (gain /4), and a square-wave oscillation between 1/2 and 3/2.
pub const CORRUPTIONS: [Corruption; 3] = [
    Corruption::Scaled(0.25),
    Corruption::Scaled(4.0),
    Corruption::Oscillating {
        amplitude: 0.5,
        half_period: 1.0,
    },
];

/// The derivatives corrupted (the inversion divides by each), with the axis whose loop gain
/// they set: control derivatives and springs.
pub const DERIVATIVES: [(&str, Axis); 4] = [
    ("B_lat", Axis::Roll),
    ("L_b1", Axis::Roll),
    ("A_lon", Axis::Pitch),
    ("M_a1", Axis::Pitch),
];

/// The flight: the fault cases' doublets (roll and pitch before and after) at `speed`,
/// nothing else changed; the corruption starts at [`FAULT_TIME`] and acts on `axis`.
pub fn case(speed: f64, derivative: &str, axis: Axis, corruption: Corruption) -> Case {
    Case {
        affected: Some(axis),
        ..doublet_case(
            &format!("{derivative} estimate {}", corruption.name()),
            speed,
        )
    }
}

/// The scenario TOML that corrupts `derivative` (true value `truth`) from [`FAULT_TIME`],
/// claiming `.ok` and no interval (`.ci95_fit` 0, so the gate does not move it).
pub fn signals(derivative: &str, truth: f64, corruption: Corruption) -> String {
    let mut s = String::new();
    let base = match corruption {
        Corruption::Scaled(k) => k * truth,
        Corruption::Oscillating { .. } => truth,
    };
    let _ = writeln!(
        s,
        "\n[[signal]]\ntarget = \"nnrfc.{derivative}\"\nkind = \"step\"\nstart = {FAULT_TIME:?}\nvalue = {base:?}\n\n[[signal]]\ntarget = \"nnrfc.{derivative}.ok\"\nkind = \"step\"\nstart = {FAULT_TIME:?}\nvalue = 1.0\n\n[[signal]]\ntarget = \"nnrfc.{derivative}.ci95_fit\"\nkind = \"step\"\nstart = {FAULT_TIME:?}\nvalue = 0.0"
    );
    if let Corruption::Oscillating {
        amplitude,
        half_period,
    } = corruption
    {
        let _ = writeln!(
            s,
            "\n[[signal]]\ntarget = \"nnrfc.{derivative}\"\nkind = \"doublet\"\nmode = \"add\"\nstart = {FAULT_TIME:?}\namplitude = {:?}\nduration = {half_period:?}\nperiod = {:?}",
            amplitude * truth,
            2.0 * half_period
        );
    }
    s
}

/// What the gate let into the inversion over the corrupted part of the run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GateRecord {
    /// Smallest value in use over true value.
    pub min_ratio: f64,
    /// Largest value in use over true value.
    pub max_ratio: f64,
    /// The smallest factor of the inversion's gain on that axis against the right one,
    /// (true spring × true control) / (spring in use × control in use).
    pub smallest_gain_factor: f64,
    /// The largest such factor.
    pub largest_gain_factor: f64,
}

/// Reads the gate's record of a run that recorded `nnrfc.model.*` and `heli.truth.*` of
/// the axis's spring and control derivative.
pub fn gate_record(table: &Table, derivative: &str, axis: Axis) -> Result<GateRecord, EvalError> {
    let spring = match axis {
        Axis::Roll => "L_b1",
        Axis::Pitch => "M_a1",
    };
    let used = table.column(&format!("nnrfc.model.{derivative}"))?;
    let truth = table.column(&format!("heli.truth.{derivative}"))?;
    let used_spring = table.column(&format!("nnrfc.model.{spring}"))?;
    let true_spring = table.column(&format!("heli.truth.{spring}"))?;
    let mut r = GateRecord {
        min_ratio: f64::INFINITY,
        max_ratio: f64::NEG_INFINITY,
        smallest_gain_factor: f64::INFINITY,
        largest_gain_factor: 0.0,
    };
    for (i, &t) in table.times.iter().enumerate() {
        if t < FAULT_TIME {
            continue;
        }
        let ratio = used[i] / truth[i];
        r.min_ratio = r.min_ratio.min(ratio);
        r.max_ratio = r.max_ratio.max(ratio);
        let gain = (true_spring[i] * truth[i]) / (used_spring[i] * used[i]);
        r.smallest_gain_factor = r.smallest_gain_factor.min(gain);
        r.largest_gain_factor = r.largest_gain_factor.max(gain);
    }
    Ok(r)
}

/// The signals a bad-estimate run records beyond the case's own.
pub fn record() -> Vec<String> {
    ["L_b1", "M_a1", "A_lon", "B_lat"]
        .iter()
        .map(|n| format!("heli.truth.{n}"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_oscillating_corruption_is_a_set_base_and_an_added_square_wave() {
        let c = CORRUPTIONS[2];
        let text = signals("B_lat", 35.0, c);
        assert!(
            text.contains("target = \"nnrfc.B_lat\"\nkind = \"step\"\nstart = 20.0\nvalue = 35.0"),
            "{text}"
        );
        assert!(text.contains("target = \"nnrfc.B_lat.ok\""), "{text}");
        assert!(text.contains("target = \"nnrfc.B_lat.ci95_fit\""), "{text}");
        assert!(
            text.contains(
                "mode = \"add\"\nstart = 20.0\namplitude = 17.5\nduration = 1.0\nperiod = 2.0"
            ),
            "{text}"
        );
        let text = signals("A_lon", 40.0, CORRUPTIONS[0]);
        assert!(text.contains("value = 10.0"), "{text}");
        assert!(!text.contains("doublet"), "{text}");
    }
}
