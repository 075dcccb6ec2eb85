//! Scenario files (TOML): experiment overrides, signals on inputs and system connectors,
//! parameter overrides, faults at given times, what to record and what to plot.
//!
//! Unknown keys are errors. Every field a signal kind does not use is refused too, so a
//! typo (`amplitdue`) cannot silently fall back to a default.

mod conflicts;
pub mod metric;
pub mod signal;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::fmu::description::{VarType, Variable};
use crate::ssp::ParameterValue;
pub use metric::{Metric, MetricKind};
pub use signal::{Interpolation, Mode, Origin, Shape, Signal, Sweep};

/// Why a scenario cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file cannot be read.
    #[error("{path}: {message}")]
    Read {
        /// The file.
        path: PathBuf,
        /// The OS error.
        message: String,
    },
    /// The TOML is malformed or has unknown keys.
    #[error("{path}: {message}")]
    Syntax {
        /// The file.
        path: PathBuf,
        /// The parser's message (with line and column).
        message: String,
    },
    /// A value is not acceptable.
    #[error("{path}: {message}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}

/// Co-simulation algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Algorithm {
    /// All FMUs step from the same values, then exchange.
    Jacobi,
    /// FMUs step in dependency order, each seeing the fresh outputs of those before it.
    GaussSeidel,
}

impl Algorithm {
    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Self::Jacobi => "jacobi",
            Self::GaussSeidel => "gauss-seidel",
        }
    }
}

/// `[experiment]`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Experiment {
    /// Start time (s).
    pub start: Option<f64>,
    /// Stop time (s).
    pub stop: Option<f64>,
    /// Communication step (s).
    pub step: Option<f64>,
    /// Algorithm.
    pub algorithm: Option<Algorithm>,
    /// `"fmpy"`: reproduce the conventions of `fmpy.ssp.simulate_ssp` (see the engine).
    pub compat: Option<String>,
}

/// `[[signal]]` as written: every field a kind might use, checked against the kind.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct SignalSpec {
    target: String,
    kind: String,
    mode: Option<Mode>,
    value: Option<f64>,
    initial: Option<f64>,
    start: Option<f64>,
    amplitude: Option<f64>,
    unit_time: Option<f64>,
    duration: Option<f64>,
    period: Option<f64>,
    f0: Option<f64>,
    f1: Option<f64>,
    sweep: Option<Sweep>,
    file: Option<String>,
    column: Option<String>,
    interpolation: Option<Interpolation>,
    end: Option<f64>,
}

/// `[[fault]]`: `target` takes `value` from `time` on.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct FaultSpec {
    target: String,
    time: f64,
    value: f64,
}

/// `[record]`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Record {
    /// Record exactly these (`component.variable` or system connector names).
    pub signals: Option<Vec<String>>,
    /// Record these in addition to the default set.
    #[serde(default)]
    pub add: Vec<String>,
}

/// `[snapshots]`: FMU states saved during the run (`fmi2GetFMUstate` and
/// `fmi2SerializeFMUstate`), for analysis at a point of a flight (a linearization with the
/// adaptive element's weights of that moment, say) or to start another tool there.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Snapshots {
    /// When (s): at the first communication point at or after each.
    #[serde(default)]
    pub times: Vec<f64>,
    /// Of which components (default: every one that declares `canSerializeFMUstate`).
    #[serde(default)]
    pub components: Vec<String>,
}

/// `[[plot]]`: one PNG of named signals against time.
#[derive(Debug, Clone, PartialEq, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct Plot {
    /// Title (and, slugged, the file name unless `file` is given).
    pub title: String,
    /// Signals to draw.
    pub signals: Vec<String>,
    /// File name within the output directory.
    pub file: Option<String>,
    /// Label of the value axis.
    pub y_label: Option<String>,
    /// Validity of a plotted signal: signal name → a recorded Boolean signal (an estimate's
    /// `.ok`, say); samples where it is false are drawn as gaps, not as values.
    #[serde(default)]
    pub valid: BTreeMap<String, String>,
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
    description: Option<String>,
    #[serde(default)]
    experiment: Experiment,
    #[serde(default)]
    parameters: BTreeMap<String, toml::Value>,
    #[serde(default)]
    signal: Vec<SignalSpec>,
    #[serde(default)]
    fault: Vec<FaultSpec>,
    #[serde(default)]
    record: Record,
    #[serde(default)]
    plot: Vec<Plot>,
    #[serde(default)]
    snapshots: Snapshots,
    #[serde(default)]
    metric: Vec<metric::MetricSpec>,
}

/// A parameter override value.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum Value {
    /// A number (Real, Integer or Boolean 0/1 as the variable's type requires).
    Number(f64),
    /// A Boolean.
    Boolean(bool),
    /// A String.
    Text(String),
}

impl Value {
    /// Why this value cannot be given to a variable of type `ty` (what setting it would
    /// refuse), or `None` if it fits: integers must be whole and within i32, Booleans may be
    /// written 0 or 1.
    pub fn misfit(&self, ty: VarType) -> Option<String> {
        let fits = match (ty, self) {
            (VarType::Real, Value::Number(_)) | (VarType::Boolean, Value::Boolean(_)) => true,
            (VarType::Integer | VarType::Enumeration, Value::Number(x)) => {
                x.fract() == 0.0 && (f64::from(i32::MIN)..=f64::from(i32::MAX)).contains(x)
            }
            (VarType::Boolean, Value::Number(x)) => *x == 0.0 || *x == 1.0,
            (VarType::String, Value::Text(_)) => true,
            _ => false,
        };
        let shown = match self {
            Value::Number(x) => x.to_string(),
            Value::Boolean(b) => b.to_string(),
            Value::Text(t) => format!("\"{t}\""),
        };
        let article = match ty {
            VarType::Integer | VarType::Enumeration => "an",
            _ => "a",
        };
        (!fits).then(|| {
            format!(
                "{shown} is not a value for {article} {} variable",
                ty.name()
            )
        })
    }
}

impl Value {
    /// Why this value cannot be given to `variable`: a type it does not fit (see
    /// [`Value::misfit`]) or a number outside the declared min/max; `None` if it fits.
    pub fn refusal(&self, variable: &Variable) -> Option<String> {
        self.misfit(variable.var_type).or_else(|| match self {
            Value::Number(x) => variable.out_of_range(*x),
            Value::Boolean(_) | Value::Text(_) => None,
        })
    }
}

impl From<ParameterValue> for Value {
    fn from(v: ParameterValue) -> Self {
        match v {
            ParameterValue::Real(x) => Value::Number(x),
            ParameterValue::Integer(i) => Value::Number(i as f64),
            ParameterValue::Boolean(b) => Value::Boolean(b),
            ParameterValue::String(s) => Value::Text(s),
        }
    }
}

/// A checked scenario.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scenario {
    /// Where it came from (for messages and the summary).
    pub path: Option<PathBuf>,
    /// Free-text description.
    pub description: Option<String>,
    /// Experiment overrides.
    pub experiment: Experiment,
    /// Parameter overrides, `component.variable` → value.
    pub parameters: Vec<(String, Value)>,
    /// Signals (faults included, as steps in set mode), in file order.
    pub signals: Vec<Signal>,
    /// What to record.
    pub record: Record,
    /// What to plot.
    pub plots: Vec<Plot>,
    /// FMU states to save during the run.
    pub snapshots: Snapshots,
    /// What the run measures (summary.json `metrics`).
    pub metrics: Vec<Metric>,
}

fn need(spec: &SignalSpec, i: usize, field: &str, v: Option<f64>) -> Result<f64, String> {
    let v = v.ok_or_else(|| {
        format!(
            "signal {} ({}): kind \"{}\" needs {field}",
            i + 1,
            spec.target,
            spec.kind
        )
    })?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!(
            "signal {} ({}): {field} = {v} is not finite",
            i + 1,
            spec.target
        ))
    }
}

fn positive(spec: &SignalSpec, i: usize, field: &str, v: Option<f64>) -> Result<f64, String> {
    let v = need(spec, i, field, v)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!(
            "signal {} ({}): {field} must be positive, not {v}",
            i + 1,
            spec.target
        ))
    }
}

/// Refuses fields a kind does not use (so a misplaced field is not silently ignored).
fn only(spec: &SignalSpec, i: usize, allowed: &[&str]) -> Result<(), String> {
    let present = [
        ("value", spec.value.is_some()),
        ("initial", spec.initial.is_some()),
        ("start", spec.start.is_some()),
        ("amplitude", spec.amplitude.is_some()),
        ("unit_time", spec.unit_time.is_some()),
        ("duration", spec.duration.is_some()),
        ("period", spec.period.is_some()),
        ("f0", spec.f0.is_some()),
        ("f1", spec.f1.is_some()),
        ("sweep", spec.sweep.is_some()),
        ("file", spec.file.is_some()),
        ("column", spec.column.is_some()),
        ("interpolation", spec.interpolation.is_some()),
    ];
    for (name, set) in present {
        if set && !allowed.contains(&name) {
            return Err(format!(
                "signal {} ({}): kind \"{}\" does not use {name} (it uses: {})",
                i + 1,
                spec.target,
                spec.kind,
                allowed.join(", ")
            ));
        }
    }
    Ok(())
}

fn shape(spec: &SignalSpec, i: usize, dir: &Path) -> Result<Shape, String> {
    Ok(match spec.kind.as_str() {
        "constant" => {
            only(spec, i, &["value"])?;
            Shape::Constant {
                value: need(spec, i, "value", spec.value)?,
            }
        }
        "step" => {
            only(spec, i, &["start", "value", "initial"])?;
            Shape::Step {
                start: need(spec, i, "start", spec.start)?,
                value: need(spec, i, "value", spec.value)?,
                initial: spec.initial,
            }
        }
        "doublet" => {
            only(spec, i, &["start", "amplitude", "duration", "period"])?;
            let duration = positive(spec, i, "duration", spec.duration)?;
            let period = match spec.period {
                None => None,
                Some(p) if p.is_finite() && p >= 2.0 * duration => Some(p),
                Some(p) => {
                    return Err(format!(
                        "signal {} ({}): period = {p} must be at least the doublet's length 2 x duration = {}",
                        i + 1,
                        spec.target,
                        2.0 * duration
                    ));
                }
            };
            Shape::Doublet {
                start: need(spec, i, "start", spec.start)?,
                amplitude: need(spec, i, "amplitude", spec.amplitude)?,
                duration,
                period,
            }
        }
        "3211" => {
            only(spec, i, &["start", "amplitude", "unit_time"])?;
            Shape::Multistep3211 {
                start: need(spec, i, "start", spec.start)?,
                amplitude: need(spec, i, "amplitude", spec.amplitude)?,
                unit_time: positive(spec, i, "unit_time", spec.unit_time)?,
            }
        }
        "sine_sweep" => {
            only(
                spec,
                i,
                &["start", "amplitude", "duration", "f0", "f1", "sweep"],
            )?;
            let f0 = positive(spec, i, "f0", spec.f0)?;
            let f1 = positive(spec, i, "f1", spec.f1)?;
            Shape::SineSweep {
                start: need(spec, i, "start", spec.start)?,
                amplitude: need(spec, i, "amplitude", spec.amplitude)?,
                duration: positive(spec, i, "duration", spec.duration)?,
                f0,
                f1,
                sweep: spec.sweep.unwrap_or(Sweep::Linear),
            }
        }
        "table" => {
            only(spec, i, &["file", "column", "interpolation"])?;
            let file = spec.file.as_deref().ok_or_else(|| {
                format!(
                    "signal {} ({}): kind \"table\" needs file",
                    i + 1,
                    spec.target
                )
            })?;
            let path = dir.join(file);
            let column = spec.column.clone().unwrap_or_else(|| spec.target.clone());
            let (times, values) = signal::read_table(&path, &column)
                .map_err(|e| format!("signal {} ({}): {e}", i + 1, spec.target))?;
            Shape::Table {
                times,
                values,
                interpolation: spec.interpolation.unwrap_or(Interpolation::Hold),
            }
        }
        other => {
            return Err(format!(
                "signal {} ({}): unknown kind \"{other}\" (constant, step, doublet, 3211, sine_sweep, table)",
                i + 1,
                spec.target
            ));
        }
    })
}

fn value(name: &str, v: &toml::Value) -> Result<Value, String> {
    match v {
        toml::Value::Float(x) if x.is_finite() => Ok(Value::Number(*x)),
        toml::Value::Integer(x) => Ok(Value::Number(*x as f64)),
        toml::Value::Boolean(b) => Ok(Value::Boolean(*b)),
        toml::Value::String(s) => Ok(Value::Text(s.clone())),
        other => Err(format!(
            "parameter {name}: {other} is not a number, boolean or string"
        )),
    }
}

impl Scenario {
    /// Reads and checks a scenario file.
    pub fn load(path: &Path) -> Result<Self, ScenarioError> {
        let text = std::fs::read_to_string(path).map_err(|e| ScenarioError::Read {
            path: path.to_owned(),
            message: e.to_string(),
        })?;
        let dir = path.parent().unwrap_or(Path::new("."));
        Self::parse(&text, dir)
            .map_err(|e| match e {
                ScenarioError::Syntax { message, .. } => ScenarioError::Syntax {
                    path: path.to_owned(),
                    message,
                },
                ScenarioError::Invalid { message, .. } => ScenarioError::Invalid {
                    path: path.to_owned(),
                    message,
                },
                other => other,
            })
            .map(|mut s| {
                s.path = Some(path.to_owned());
                s
            })
    }

    /// Parses scenario text; `dir` resolves table files.
    pub fn parse(text: &str, dir: &Path) -> Result<Self, ScenarioError> {
        let raw: ScenarioFile = toml::from_str(text).map_err(|e| ScenarioError::Syntax {
            path: PathBuf::from("<scenario>"),
            message: e.to_string(),
        })?;
        let invalid = |message: String| ScenarioError::Invalid {
            path: PathBuf::from("<scenario>"),
            message,
        };
        let e = &raw.experiment;
        for (name, v) in [("start", e.start), ("stop", e.stop), ("step", e.step)] {
            if let Some(v) = v
                && !v.is_finite()
            {
                return Err(invalid(format!("experiment.{name} = {v} is not finite")));
            }
        }
        if let Some(step) = e.step
            && step <= 0.0
        {
            return Err(invalid(format!(
                "experiment.step must be positive, not {step}"
            )));
        }
        if let (Some(a), Some(b)) = (e.start, e.stop)
            && b <= a
        {
            return Err(invalid(format!(
                "experiment.stop ({b}) must be after experiment.start ({a})"
            )));
        }
        if let Some(c) = &e.compat
            && c != "fmpy"
        {
            return Err(invalid(format!(
                "experiment.compat = \"{c}\": the only compatibility mode is \"fmpy\""
            )));
        }
        let mut signals = Vec::new();
        for (i, spec) in raw.signal.iter().enumerate() {
            let signal = Signal {
                target: spec.target.clone(),
                mode: spec.mode.unwrap_or(Mode::Set),
                shape: shape(spec, i, dir).map_err(invalid)?,
                end: spec.end,
                origin: Origin::Signal(i + 1),
            };
            if let Some(end) = spec.end {
                let (from, _) = signal.shape.active();
                if !end.is_finite() || end <= from {
                    return Err(invalid(format!(
                        "signal {} ({}): end = {end} must be a finite time after the signal starts ({from} s)",
                        i + 1,
                        spec.target
                    )));
                }
            }
            signals.push(signal);
        }
        // Faults in time order (stable): a later fault on a target replaces an earlier one.
        let mut faults: Vec<(usize, _)> = raw.fault.iter().enumerate().collect();
        faults.sort_by(|a, b| a.1.time.total_cmp(&b.1.time));
        for (i, f) in faults {
            if !(f.time.is_finite() && f.value.is_finite()) {
                return Err(invalid(format!(
                    "fault {} ({}): time and value must be finite",
                    i + 1,
                    f.target
                )));
            }
            signals.push(Signal {
                target: f.target.clone(),
                mode: Mode::Set,
                shape: Shape::Step {
                    start: f.time,
                    value: f.value,
                    initial: None,
                },
                end: None,
                origin: Origin::Fault(i + 1),
            });
        }
        if let Some(m) = conflicts::overlapping_sets(&signals) {
            return Err(invalid(m));
        }
        if let Some(t) = raw.snapshots.times.iter().find(|t| !t.is_finite()) {
            return Err(invalid(format!("[snapshots] time {t} is not finite")));
        }
        if raw.record.signals.is_some() && !raw.record.add.is_empty() {
            return Err(invalid(
                "[record] has both signals and add: signals records exactly its list, add adds to the default set of every declared connector; give one of them".into(),
            ));
        }
        let parameters = raw
            .parameters
            .iter()
            .map(|(k, v)| value(k, v).map(|v| (k.clone(), v)))
            .collect::<Result<Vec<_>, _>>()
            .map_err(invalid)?;
        for p in &raw.plot {
            if p.signals.is_empty() {
                return Err(invalid(format!("plot \"{}\" names no signals", p.title)));
            }
        }
        let mut metrics: Vec<Metric> = Vec::new();
        for spec in &raw.metric {
            let m = spec.check().map_err(invalid)?;
            if metrics.iter().any(|other| other.name == m.name) {
                return Err(invalid(format!(
                    "metric {}: two metrics have this name",
                    m.name
                )));
            }
            metrics.push(m);
        }
        Ok(Self {
            path: None,
            description: raw.description,
            experiment: raw.experiment,
            parameters,
            signals,
            record: raw.record,
            plots: raw.plot,
            snapshots: raw.snapshots,
            metrics,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"
description = "hover identification"
[experiment]
stop = 40.0
step = 0.02
algorithm = "gauss-seidel"
[parameters]
"heli.turbulence_W20" = 7.6
"heli.seed" = 3
[[signal]]
target = "heli.delta_lon"
kind = "3211"
mode = "add"
amplitude = 0.004
unit_time = 0.5
start = 2.0
[[fault]]
target = "heli.eff_lat"
time = 20.0
value = 0.5
[[plot]]
title = "Attitude"
signals = ["heli.phi"]
"#;

    #[test]
    fn a_full_scenario_parses() {
        let s = Scenario::parse(GOOD, Path::new(".")).expect("parses");
        assert_eq!(s.experiment.algorithm, Some(Algorithm::GaussSeidel));
        assert_eq!(s.signals.len(), 2);
        assert_eq!(s.signals[1].value(19.9), None);
        assert_eq!(s.signals[1].value(20.0), Some(0.5));
        assert_eq!(s.parameters.len(), 2);
    }

    #[test]
    fn a_repeating_excitation_ends_where_it_is_told_and_not_before_it_starts() {
        let text = "[experiment]\nstop = 10.0\nstep = 0.02\n[[signal]]\ntarget = \"x\"\nkind = \"doublet\"\nstart = 0.0\namplitude = 1.0\nduration = 0.1\nperiod = 0.2\nend = 4.0\n";
        let s = Scenario::parse(text, Path::new(".")).expect("parses");
        let x = &s.signals[0];
        assert_eq!(x.value(3.98), Some(-1.0));
        assert_eq!(x.value(4.0), None);
        assert_eq!(x.value(9.0), None);
        assert_eq!(x.active(), (0.0, 4.0));
        // A later signal on the same target may take over from the end.
        let relay = format!(
            "{text}[[signal]]\ntarget = \"x\"\nkind = \"step\"\nstart = 4.0\nvalue = 2.0\n"
        );
        let s = Scenario::parse(&relay, Path::new(".")).expect("no overlap");
        assert_eq!(s.signals[1].value(5.0), Some(2.0));
        let early = text.replace("end = 4.0", "end = 0.0");
        let e = Scenario::parse(&early, Path::new(".")).expect_err("ends before it starts");
        assert!(e.to_string().contains("end = 0"), "{e}");
    }

    #[test]
    fn typos_and_misused_fields_are_errors() {
        let typo = GOOD.replace("amplitude = 0.004", "amplitdue = 0.004");
        let e = Scenario::parse(&typo, Path::new(".")).expect_err("typo");
        assert!(e.to_string().contains("amplitdue"), "{e}");
        let misplaced = GOOD.replace("unit_time = 0.5", "unit_time = 0.5\nf0 = 1.0");
        let e = Scenario::parse(&misplaced, Path::new(".")).expect_err("misplaced");
        assert!(e.to_string().contains("does not use f0"), "{e}");
        let section = GOOD.replace("[experiment]", "[experimnet]");
        assert!(Scenario::parse(&section, Path::new(".")).is_err());
        let kind = GOOD.replace("kind = \"3211\"", "kind = \"3212\"");
        assert!(
            Scenario::parse(&kind, Path::new("."))
                .expect_err("kind")
                .to_string()
                .contains("3212")
        );
        let step = GOOD.replace("step = 0.02", "step = -0.02");
        assert!(Scenario::parse(&step, Path::new(".")).is_err());
        let missing = GOOD.replace("unit_time = 0.5\n", "");
        assert!(
            Scenario::parse(&missing, Path::new("."))
                .expect_err("missing")
                .to_string()
                .contains("unit_time")
        );
    }
}
