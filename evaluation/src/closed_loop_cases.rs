//! The closed-loop scenarios of the evaluation as scenario files for `cosim` on
//! `closed_loop.ssp`: attitude steps and doublets at each flight condition, calm and noisy,
//! and the fault cases, each for every controller variant; and the metrics of a run.

use std::fmt::Write;

use crate::EvalError;
use crate::cosim::Table;
use crate::loop_metrics::{
    Axis, Manoeuvre, SAFE_ATTITUDE, control_activity, largest_excursion, rms_following_error,
    step_response,
};

/// Flight conditions (m/s).
pub const SPEEDS: [f64; 3] = [0.0, 10.0, 20.0];
/// Length of every run (s).
pub const DURATION: f64 = 40.0;
/// When faults strike (s).
pub const FAULT_TIME: f64 = 20.0;
/// Seed of turbulence and noise (reported with the tables).
pub const SEED: u64 = 2011;
/// Amplitude of the cyclic excitation, each axis (rad).
pub const EXCITATION_AMPLITUDE: f64 = 0.002;
/// Half period of the square-wave excitation [lon, lat] (s): 31 and 39 rad/s.
///
/// Above the flapping corner 1/τ_e ≈ 8.4 rad/s the flapping answers the cyclic as an
/// integrator (b1 ≈ B_lat δ/jω), which fixes the scale of B_lat and A_lon; slower
/// excitation (0.2 s doublets) only fixes the ratio B_lat/B_b1 along the quasi-steady
/// flapping the closed-loop manoeuvres produce, and the estimator then sometimes returns
/// both halved. Near the servo bandwidth (33 rad/s) the servos still pass it, and the
/// attitude answers it as 1/ω³: about 0.1 deg RMS of model-following error instead of 0.4.
/// Different frequencies on the two axes keep them uncorrelated over the window.
pub const EXCITATION_HALF_PERIOD: [f64; 2] = [0.1, 0.08];

/// The excitation [lon, lat] at `t` (rad): the square waves the scenarios give cosim as
/// repeating doublets (+A for a half period, then −A), for loops flown without cosim.
pub fn excitation(t: f64) -> [f64; 2] {
    EXCITATION_HALF_PERIOD.map(|half| {
        // As cosim, a time within a nanosecond of an edge is past it.
        if ((t + 1e-9) / half).floor().rem_euclid(2.0) < 1.0 {
            EXCITATION_AMPLITUDE
        } else {
            -EXCITATION_AMPLITUDE
        }
    })
}

/// A controller variant: which derivatives, and whether the network adapts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Variant {
    /// Short name for tables.
    pub name: &'static str,
    /// `nnrfc.use_estimates`.
    pub use_estimates: bool,
    /// `nnrfc.adaptation`.
    pub adaptation: bool,
}

/// Plain DI on a priori derivatives, DI on estimates, NN on a priori, and the NN-RFC.
pub const VARIANTS: [Variant; 4] = [
    Variant {
        name: "DI a priori",
        use_estimates: false,
        adaptation: false,
    },
    Variant {
        name: "DI estimates",
        use_estimates: true,
        adaptation: false,
    },
    Variant {
        name: "NN a priori",
        use_estimates: false,
        adaptation: true,
    },
    Variant {
        name: "NN-RFC",
        use_estimates: true,
        adaptation: true,
    },
];

/// What happens at [`FAULT_TIME`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fault {
    /// A plant input (fault multiplier) takes a value.
    Input(&'static str, f64),
    /// The flight condition changes: the attitude commands step to the trim attitude of
    /// another speed (perturbations about the start trim, rad).
    Condition {
        /// The new speed (m/s).
        speed: f64,
        /// Δφ, Δθ to its trim (rad).
        attitude: [f64; 2],
    },
}

/// One scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// Name for tables.
    pub name: String,
    /// Flight condition (m/s).
    pub speed: f64,
    /// Light turbulence and 5% sensor noise.
    pub noisy: bool,
    /// Attitude manoeuvres (perturbations about trim).
    pub manoeuvres: Vec<Manoeuvre>,
    /// The fault, if any.
    pub fault: Option<Fault>,
    /// The axis the fault acts on (None: both), for the fault goal.
    pub affected: Option<Axis>,
}

/// Steps (held 6 s) then doublets (2 s halves) of `degrees` in roll and pitch.
pub fn attitude_case(speed: f64, degrees: f64, noisy: bool) -> Case {
    let a = degrees.to_radians();
    let m = |axis, start, amplitude, hold| Manoeuvre {
        axis,
        start,
        amplitude,
        hold,
    };
    Case {
        name: format!(
            "{degrees:.0} deg steps and doublets, {}",
            if noisy { "noisy" } else { "calm" }
        ),
        speed,
        noisy,
        manoeuvres: vec![
            m(Axis::Roll, 2.0, a, 6.0),
            m(Axis::Pitch, 14.0, a, 6.0),
            m(Axis::Roll, 26.0, a, 2.0),
            m(Axis::Pitch, 32.0, a, 2.0),
        ],
        fault: None,
        affected: None,
    }
}

/// 5 degree doublets in roll and pitch before and after `fault` at hover.
pub fn fault_case(name: &str, fault: Fault, affected: Option<Axis>) -> Case {
    Case {
        fault: Some(fault),
        affected,
        ..doublet_case(name, 0.0)
    }
}

/// 5 degree doublets (2 s halves) in roll at 2 and 22 s and in pitch at 10 and 30 s, at
/// `speed` in calm air: the fault cases' manoeuvres, before and after [`FAULT_TIME`].
pub fn doublet_case(name: &str, speed: f64) -> Case {
    let a = 5f64.to_radians();
    let d = |axis, start| Manoeuvre {
        axis,
        start,
        amplitude: a,
        hold: 2.0,
    };
    Case {
        name: name.to_string(),
        speed,
        noisy: false,
        manoeuvres: vec![
            d(Axis::Roll, 2.0),
            d(Axis::Pitch, 10.0),
            d(Axis::Roll, 22.0),
            d(Axis::Pitch, 30.0),
        ],
        fault: None,
        affected: None,
    }
}

/// The plant as it is at `time` in `case`: speed, and fault inputs once the fault struck.
pub fn plant_at(case: &Case, time: f64) -> (f64, std::collections::BTreeMap<String, f64>) {
    let mut plant = std::collections::BTreeMap::new();
    let struck = time >= FAULT_TIME;
    match case.fault {
        Some(Fault::Input(name, value)) if struck => {
            plant.insert(name.to_string(), value);
            (case.speed, plant)
        }
        Some(Fault::Condition { speed, .. }) if struck => (speed, plant),
        _ => (case.speed, plant),
    }
}

/// The four fault scenarios of the issue.
pub fn fault_cases() -> Vec<Case> {
    // Trim attitude at 10 m/s minus hover (heli-trim: φ 4.34° vs 5.10°, θ −4.19° vs 0°).
    let to_10 = [(4.34f64 - 5.10).to_radians(), (-4.19f64).to_radians()];
    vec![
        fault_case(
            "lateral cyclic effectiveness 50%",
            Fault::Input("eff_lat", 0.5),
            Some(Axis::Roll),
        ),
        fault_case(
            "longitudinal cyclic effectiveness 60%",
            Fault::Input("eff_lon", 0.6),
            Some(Axis::Pitch),
        ),
        fault_case(
            "hub stiffness -20%",
            Fault::Input("fault_hub_stiffness", 0.8),
            None,
        ),
        fault_case(
            "hover to 10 m/s",
            Fault::Condition {
                speed: 10.0,
                attitude: to_10,
            },
            None,
        ),
    ]
}

/// Every case: steps and doublets of 5 and 10 degrees at each speed, calm and noisy, then
/// the faults.
pub fn all_cases() -> Vec<Case> {
    let mut cases = Vec::new();
    for speed in SPEEDS {
        for degrees in [5.0, 10.0] {
            for noisy in [false, true] {
                cases.push(attitude_case(speed, degrees, noisy));
            }
        }
    }
    cases.extend(fault_cases());
    cases
}

fn signal(out: &mut String, target: &str, kind: &str, add: bool, fields: &[(&str, f64)]) {
    let _ = writeln!(
        out,
        "\n[[signal]]\ntarget = \"{target}\"\nkind = \"{kind}\""
    );
    if add {
        let _ = writeln!(out, "mode = \"add\"");
    }
    for (k, v) in fields {
        let _ = writeln!(out, "{k} = {v:?}");
    }
}

/// What a flight changes in a case flown by a variant: the excitation, parameters, signals
/// and snapshots beyond the evaluation's own.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Extras {
    /// Fly without the square-wave excitation (as users' scenarios do).
    pub no_excitation: bool,
    /// `("component.name", value)` parameters, replacing the case's own of the same name.
    pub parameters: Vec<(String, String)>,
    /// Scenario TOML appended as it is (`[[signal]]`s on estimator outputs, `[snapshots]`).
    pub toml: String,
    /// Signals recorded beyond the case's.
    pub record: Vec<String>,
    /// Fly on past the case's [`DURATION`] to this time (s), the manoeuvres and the
    /// excitation over.
    pub stop: Option<f64>,
}

/// The scenario file of `case` flown by `variant`.
pub fn scenario(case: &Case, variant: &Variant) -> String {
    scenario_with(case, variant, &Extras::default())
}

/// The scenario file of `case` flown by `variant` with `extras`.
pub fn scenario_with(case: &Case, variant: &Variant, extras: &Extras) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "description = \"{} at {} m/s, {}\"\n\n[experiment]\nstart = 0.0\nstop = {:?}\nstep = 0.02\nalgorithm = \"jacobi\"\n\n[parameters]",
        case.name,
        case.speed,
        variant.name,
        extras.stop.unwrap_or(DURATION)
    );
    let (w20, noise) = if case.noisy { (7.6, 0.05) } else { (0.0, 0.0) };
    let mut parameters: Vec<(String, String)> = [
        ("heli.trim_speed", format!("{:?}", case.speed)),
        ("heli.turbulence_W20", format!("{w20:?}")),
        ("heli.sensor_noise", format!("{noise:?}")),
        ("heli.seed", SEED.to_string()),
        ("nnrfc.trim_speed", format!("{:?}", case.speed)),
        ("nnrfc.use_estimates", variant.use_estimates.to_string()),
        ("nnrfc.adaptation", variant.adaptation.to_string()),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v))
    .collect();
    for (k, v) in &extras.parameters {
        match parameters.iter_mut().find(|(name, _)| name == k) {
            Some(p) => p.1.clone_from(v),
            None => parameters.push((k.clone(), v.clone())),
        }
    }
    for (k, v) in &parameters {
        let _ = writeln!(s, "\"{k}\" = {v}");
    }
    let mut used = [false; 2];
    for m in &case.manoeuvres {
        let (target, k) = match m.axis {
            Axis::Roll => ("phi_ref", 0),
            Axis::Pitch => ("theta_ref", 1),
        };
        let fields = [("start", m.start), ("value", m.amplitude)];
        signal(&mut s, target, "step", used[k], &fields);
        let back = [("start", m.start + m.hold), ("value", -m.amplitude)];
        if m.hold >= 6.0 {
            signal(&mut s, target, "step", true, &back);
        } else {
            // A doublet: +A for the hold, −A for as long, then back.
            let fields = [("start", m.start + m.hold), ("value", -2.0 * m.amplitude)];
            signal(&mut s, target, "step", true, &fields);
            let fields = [("start", m.start + 2.0 * m.hold), ("value", m.amplitude)];
            signal(&mut s, target, "step", true, &fields);
        }
        used[k] = true;
    }
    let excitation = [
        ("excitation_lat", EXCITATION_HALF_PERIOD[1]),
        ("excitation_lon", EXCITATION_HALF_PERIOD[0]),
    ];
    for (target, half_period) in excitation.into_iter().filter(|_| !extras.no_excitation) {
        let mut fields = vec![
            ("start", 0.0),
            ("amplitude", EXCITATION_AMPLITUDE),
            ("duration", half_period),
            ("period", 2.0 * half_period),
        ];
        if extras.stop.is_some() {
            // Flown on past the case, the excitation ends with it.
            fields.push(("end", DURATION));
        }
        signal(&mut s, target, "doublet", false, &fields);
    }
    match case.fault {
        Some(Fault::Input(name, value)) => {
            let _ = writeln!(
                s,
                "\n[[fault]]\ntarget = \"heli.{name}\"\ntime = {FAULT_TIME:?}\nvalue = {value:?}"
            );
        }
        Some(Fault::Condition { attitude, .. }) => {
            for (target, v, k) in [("phi_ref", attitude[0], 0), ("theta_ref", attitude[1], 1)] {
                let fields = [("start", FAULT_TIME), ("value", v)];
                signal(&mut s, target, "step", used[k], &fields);
                used[k] = true;
            }
        }
        None => {}
    }
    let _ = writeln!(
        s,
        "\n[record]\nsignals = [\"heli.truth.phi\", \"heli.truth.theta\", \"heli.truth.u\", \"nnrfc.phi_rm\", \"nnrfc.theta_rm\", \"nnrfc.trim.phi\", \"nnrfc.trim.theta\", \"nnrfc.delta_lon\", \"nnrfc.delta_lat\", \"nnrfc.model.L_b1\", \"nnrfc.model.M_a1\", \"nnrfc.model.A_a1\", \"nnrfc.model.B_b1\", \"nnrfc.model.A_lon\", \"nnrfc.model.B_lat\", \"nnrfc.nu_ad.roll\", \"nnrfc.nu_ad.pitch\"{}]\n{}",
        extras
            .record
            .iter()
            .map(|r| format!(", \"{r}\""))
            .collect::<String>(),
        extras.toml
    );
    s
}

/// The figures of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct Metrics {
    /// Whether the run reached its end (no Discard or error).
    pub completed: bool,
    /// Largest attitude excursion from trim (deg).
    pub largest_excursion_deg: f64,
    /// Whether that stayed within [`SAFE_ATTITUDE`] and the run completed.
    pub safe: bool,
    /// Mean rise time over the manoeuvres that rose (s).
    pub rise_time: Option<f64>,
    /// Largest overshoot (%).
    pub overshoot_percent: f64,
    /// Largest settling time, if every manoeuvre settled (s).
    pub settling_time: Option<f64>,
    /// RMS model-following error, roll and pitch, before the fault time (deg).
    pub rms_before_deg: [f64; 2],
    /// The same after it (deg).
    pub rms_after_deg: [f64; 2],
    /// RMS cyclic rate [lon, lat] over the run (rad/s).
    pub activity: [f64; 2],
}

/// Metrics of a recorded run of `case`.
pub fn metrics(case: &Case, table: &Table, completed: bool) -> Result<Metrics, EvalError> {
    let steps: Vec<_> = case
        .manoeuvres
        .iter()
        .map(|m| step_response(table, m))
        .collect::<Result<_, _>>()?;
    let rises: Vec<f64> = steps.iter().filter_map(|s| s.rise_time).collect();
    let settling: Option<Vec<f64>> = steps.iter().map(|s| s.settling_time).collect();
    let end = table.times.last().copied().unwrap_or(0.0) + 1e-9;
    let excursion = largest_excursion(table)?;
    let rms = |from, to| -> Result<[f64; 2], EvalError> {
        Ok([
            rms_following_error(table, Axis::Roll, from, to)?.to_degrees(),
            rms_following_error(table, Axis::Pitch, from, to)?.to_degrees(),
        ])
    };
    Ok(Metrics {
        completed,
        largest_excursion_deg: excursion.to_degrees(),
        safe: completed && excursion < SAFE_ATTITUDE,
        rise_time: (!rises.is_empty()).then(|| rises.iter().sum::<f64>() / rises.len() as f64),
        overshoot_percent: steps
            .iter()
            .map(|s| s.overshoot_percent)
            .fold(0.0, f64::max),
        settling_time: settling.map(|v| v.into_iter().fold(0.0, f64::max)),
        rms_before_deg: rms(0.0, FAULT_TIME)?,
        rms_after_deg: rms(FAULT_TIME, end)?,
        activity: [
            control_activity(table, Axis::Pitch, 0.0, end)?,
            control_activity(table, Axis::Roll, 0.0, end)?,
        ],
    })
}

/// The after-fault RMS error the fault goal compares: the affected axis, else the larger (deg).
pub fn fault_error(case: &Case, m: &Metrics) -> f64 {
    match case.affected {
        Some(Axis::Roll) => m.rms_after_deg[0],
        Some(Axis::Pitch) => m.rms_after_deg[1],
        None => m.rms_after_deg[0].max(m.rms_after_deg[1]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_excitation_is_the_square_wave_the_scenarios_describe() {
        // Lon: +A on [0, 0.1), −A on [0.1, 0.2); lat with 0.08 s halves; on the 50 Hz grid.
        let at = |k: u32| excitation(f64::from(k) * 0.02);
        let a = EXCITATION_AMPLITUDE;
        assert_eq!(at(0), [a, a]);
        assert_eq!(at(4), [a, -a]);
        assert_eq!(at(5), [-a, -a]);
        assert_eq!(at(8), [-a, a]);
        assert_eq!(at(10), [a, a]);
        let text = scenario(&fault_cases()[0], &VARIANTS[0]);
        assert!(text.contains("target = \"excitation_lat\"\nkind = \"doublet\"\nstart = 0.0\namplitude = 0.002\nduration = 0.08\nperiod = 0.16"), "{text}");
    }
}
