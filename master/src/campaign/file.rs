//! Campaign files (TOML) as written, and the checks that turn them into a [`Campaign`].
//!
//! A campaign names a system, one or more scenarios, the parameters to vary (a grid of
//! `[[axis]]` tables, random `[sample]`s, or both), the campaign seed and how many seeded
//! replicates each point gets. Unknown keys are errors, as in scenarios.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::CampaignError;
use super::sample::{Distribution, Method};
use super::sobol;

/// `[[axis]]` as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct AxisSpec {
    name: Option<String>,
    parameters: Vec<String>,
    values: Vec<toml::Value>,
    labels: Option<Vec<String>>,
    #[serde(default)]
    same_seed: bool,
}

/// One sampled parameter as written: its distribution, and other parameters that take the
/// same drawn value (a fault's time and the start of the metrics' window after it).
#[derive(Debug, Clone, Deserialize)]
struct SampleParameterSpec {
    #[serde(flatten)]
    distribution: Distribution,
    #[serde(default)]
    also: Vec<String>,
    #[serde(default)]
    relative: bool,
}

/// `[sample]` as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct SampleSpec {
    count: usize,
    #[serde(default)]
    method: Method,
    parameters: BTreeMap<String, SampleParameterSpec>,
}

/// The file as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct CampaignFile {
    description: Option<String>,
    system: String,
    #[serde(default)]
    fmus: Vec<String>,
    scenarios: Vec<String>,
    seed: u64,
    #[serde(default = "one")]
    replicates: usize,
    #[serde(default)]
    seed_parameters: Vec<String>,
    metrics: Option<Vec<String>>,
    #[serde(default)]
    parameters: BTreeMap<String, toml::Value>,
    #[serde(default)]
    axis: Vec<AxisSpec>,
    sample: Option<SampleSpec>,
}

fn one() -> usize {
    1
}

/// One grid axis: a list of settings, each giving values to the same parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The column that names the setting in the results (a label, or the value shown).
    pub name: String,
    /// The parameters (`component.variable`, or `scenario.` paths) this axis sets.
    pub parameters: Vec<String>,
    /// Per setting: its label and one value per parameter.
    pub settings: Vec<(String, Vec<toml::Value>)>,
    /// Whether the settings fly the same seeds (a paired comparison: two controllers in the
    /// same turbulence and noise); otherwise each setting has seeds of its own.
    pub same_seed: bool,
}

/// A sampled parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledParameter {
    /// The parameter.
    pub name: String,
    /// Its distribution.
    pub distribution: Distribution,
    /// Parameters that take the same drawn value.
    pub also: Vec<String>,
    /// Whether the drawn value multiplies each parameter's nominal value (see
    /// [`super::nominal`]) instead of being the value.
    pub relative: bool,
}

/// Random samples of some parameters, each sample combined with every grid point.
#[derive(Debug, Clone, PartialEq)]
pub struct Samples {
    /// How many.
    pub count: usize,
    /// How the unit cube is filled.
    pub method: Method,
    /// The sampled parameters, in name order.
    pub parameters: Vec<SampledParameter>,
}

/// A checked campaign: paths resolved against the file's folder.
#[derive(Debug, Clone, PartialEq)]
pub struct Campaign {
    /// The campaign file.
    pub path: PathBuf,
    /// Free text.
    pub description: Option<String>,
    /// The system (.ssp or .ssd).
    pub system: PathBuf,
    /// Folders searched for FMUs the system does not carry.
    pub fmus: Vec<PathBuf>,
    /// The scenarios, each flown at every point.
    pub scenarios: Vec<PathBuf>,
    /// The campaign seed: samples and per-run seeds derive from it.
    pub seed: u64,
    /// Runs per point, each with its own seed.
    pub replicates: usize,
    /// Integer parameters that receive each run's seed (`heli.seed`).
    pub seed_parameters: Vec<String>,
    /// The metrics collected (`None`: every metric the scenarios declare).
    pub metrics: Option<Vec<String>>,
    /// Values every run gets (`component.variable` or `scenario.` paths), in name order.
    pub parameters: Vec<(String, toml::Value)>,
    /// The grid, outermost axis first.
    pub axes: Vec<Axis>,
    /// The random samples, if any.
    pub samples: Option<Samples>,
}

/// The prefix of a parameter that sets a field of the scenario file instead of an FMU
/// variable: `scenario.fault.1.time` is the time of the first `[[fault]]`.
pub const SCENARIO_PREFIX: &str = "scenario.";

/// Columns every result row has; parameters, axes and metrics may not take these names.
pub const FIXED_COLUMNS: [&str; 11] = [
    "id",
    "index",
    "scenario",
    "point",
    "sample",
    "replicate",
    "seed",
    "status",
    "error",
    "wall_time_s",
    "worker",
];

impl Campaign {
    /// Reads and checks a campaign file.
    pub fn load(path: &Path) -> Result<Self, CampaignError> {
        let text = std::fs::read_to_string(path).map_err(|e| CampaignError::Read {
            path: path.to_owned(),
            message: e.to_string(),
        })?;
        Self::parse(&text, path)
    }

    /// Parses campaign text as the file `path` (relative paths resolve against its folder).
    pub fn parse(text: &str, path: &Path) -> Result<Self, CampaignError> {
        let raw: CampaignFile = toml::from_str(text).map_err(|e| CampaignError::Invalid {
            path: path.to_owned(),
            message: e.to_string(),
        })?;
        let invalid = |message: String| CampaignError::Invalid {
            path: path.to_owned(),
            message,
        };
        let dir = path.parent().unwrap_or(Path::new("."));
        if raw.scenarios.is_empty() {
            return Err(invalid("scenarios is empty: name at least one".into()));
        }
        if raw.replicates == 0 {
            return Err(invalid("replicates must be at least 1".into()));
        }
        if raw.replicates > 1 && raw.seed_parameters.is_empty() {
            return Err(invalid(format!(
                "replicates = {} but no seed_parameters: the replicates would be the same run",
                raw.replicates
            )));
        }
        let mut axes = Vec::new();
        for (i, a) in raw.axis.iter().enumerate() {
            axes.push(axis(a, i).map_err(invalid)?);
        }
        let samples = match &raw.sample {
            None => None,
            Some(s) => {
                if s.count == 0 {
                    return Err(invalid("[sample] count must be at least 1".into()));
                }
                if s.parameters.is_empty() {
                    return Err(invalid("[sample] names no parameters".into()));
                }
                if s.method == Method::Sobol && s.parameters.len() > sobol::MAX_DIMS {
                    return Err(invalid(format!(
                        "[sample] method \"sobol\" has direction numbers for at most {} parameters, not {}; use \"latin-hypercube\"",
                        sobol::MAX_DIMS,
                        s.parameters.len()
                    )));
                }
                for (name, p) in &s.parameters {
                    p.distribution
                        .check()
                        .map_err(|m| invalid(format!("[sample] {name}: {m}")))?;
                    let mut targets = std::iter::once(name).chain(&p.also);
                    if p.relative
                        && let Some(t) = targets.find(|t| t.starts_with(SCENARIO_PREFIX))
                    {
                        return Err(invalid(format!(
                            "[sample] {name}: relative = true, but {t} is a scenario field, which has no nominal value"
                        )));
                    }
                }
                Some(Samples {
                    count: s.count,
                    method: s.method,
                    parameters: s
                        .parameters
                        .iter()
                        .map(|(k, p)| SampledParameter {
                            name: k.clone(),
                            distribution: p.distribution.clone(),
                            also: p.also.clone(),
                            relative: p.relative,
                        })
                        .collect(),
                })
            }
        };
        for (name, v) in &raw.parameters {
            scalar_value(v).map_err(|m| invalid(format!("[parameters] {name}: {m}")))?;
        }
        let campaign = Self {
            path: path.to_owned(),
            description: raw.description,
            system: dir.join(&raw.system),
            fmus: raw.fmus.iter().map(|f| dir.join(f)).collect(),
            scenarios: raw.scenarios.iter().map(|s| dir.join(s)).collect(),
            seed: raw.seed,
            replicates: raw.replicates,
            seed_parameters: raw.seed_parameters,
            metrics: raw.metrics,
            parameters: raw.parameters.into_iter().collect(),
            axes,
            samples,
        };
        campaign.check_names().map_err(invalid)?;
        Ok(campaign)
    }

    /// Every varied parameter once, and no column name taken twice.
    fn check_names(&self) -> Result<(), String> {
        let mut seen: BTreeMap<&str, &str> = BTreeMap::new();
        let varied = self
            .parameters
            .iter()
            .map(|(p, _)| (p.as_str(), "[parameters]"))
            .chain(
                self.axes
                    .iter()
                    .flat_map(|a| a.parameters.iter().map(move |p| (p.as_str(), "an axis"))),
            )
            .chain(self.samples.iter().flat_map(|s| {
                s.parameters.iter().flat_map(|p| {
                    std::iter::once(&p.name)
                        .chain(&p.also)
                        .map(|n| (n.as_str(), "[sample]"))
                })
            }))
            .chain(
                self.seed_parameters
                    .iter()
                    .map(|p| (p.as_str(), "seed_parameters")),
            );
        for (name, by) in varied {
            if !name.contains('.') {
                return Err(format!(
                    "{name} ({by}) is not component.variable nor a scenario.{{path}}"
                ));
            }
            if let Some(first) = seen.insert(name, by) {
                return Err(format!("{name} is varied twice: by {first} and by {by}"));
            }
        }
        for a in &self.axes {
            // An unnamed axis is named by its first parameter, whose column it shares.
            let own_parameter = a.parameters.first() == Some(&a.name);
            if FIXED_COLUMNS.contains(&a.name.as_str())
                || (seen.contains_key(a.name.as_str()) && !own_parameter)
            {
                return Err(format!(
                    "axis name \"{}\" is taken by a column of the results; choose another",
                    a.name
                ));
            }
        }
        if let Some(metrics) = &self.metrics
            && let Some(m) = metrics.iter().find(|m| FIXED_COLUMNS.contains(&m.as_str()))
        {
            return Err(format!(
                "metric \"{m}\" has the name of a column of the results; rename it in the scenario"
            ));
        }
        Ok(())
    }
}

/// Checks one `[[axis]]` (number `i` from 0).
fn axis(a: &AxisSpec, i: usize) -> Result<Axis, String> {
    let at = format!("axis {}", i + 1);
    if a.parameters.is_empty() {
        return Err(format!("{at}: parameters is empty"));
    }
    if a.values.is_empty() {
        return Err(format!("{at}: values is empty"));
    }
    let mut settings = Vec::new();
    for (j, v) in a.values.iter().enumerate() {
        let values = match v {
            toml::Value::Array(items) => {
                if items.len() != a.parameters.len() {
                    return Err(format!(
                        "{at}: value {} has {} entries for {} parameters",
                        j + 1,
                        items.len(),
                        a.parameters.len()
                    ));
                }
                items.clone()
            }
            scalar => vec![scalar.clone(); a.parameters.len()],
        };
        for x in &values {
            scalar_value(x).map_err(|m| format!("{at}: value {}: {m}", j + 1))?;
        }
        let label = match &a.labels {
            Some(labels) => labels.get(j).cloned().ok_or_else(|| {
                format!(
                    "{at}: {} values but {} labels",
                    a.values.len(),
                    labels.len()
                )
            })?,
            None => {
                let mut shown: Vec<String> = values.iter().map(shown).collect();
                shown.dedup();
                shown.join("/")
            }
        };
        settings.push((label, values));
    }
    if let Some(labels) = &a.labels
        && labels.len() != a.values.len()
    {
        return Err(format!(
            "{at}: {} values but {} labels",
            a.values.len(),
            labels.len()
        ));
    }
    Ok(Axis {
        name: a.name.clone().unwrap_or_else(|| a.parameters[0].clone()),
        parameters: a.parameters.clone(),
        settings,
        same_seed: a.same_seed,
    })
}

/// A value a parameter can take: a finite number, a Boolean or a string.
pub fn scalar_value(v: &toml::Value) -> Result<(), String> {
    match v {
        toml::Value::Float(x) if !x.is_finite() => Err(format!("{x} is not finite")),
        toml::Value::Float(_)
        | toml::Value::Integer(_)
        | toml::Value::Boolean(_)
        | toml::Value::String(_) => Ok(()),
        other => Err(format!("{other} is not a number, Boolean or string")),
    }
}

/// A value as a label: strings without quotes.
pub fn shown(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"
system = "closed_loop.ssp"
scenarios = ["a.toml"]
seed = 7
replicates = 2
seed_parameters = ["heli.seed"]
[[axis]]
name = "speed"
parameters = ["heli.trim_speed", "nnrfc.trim_speed"]
values = [0.0, 10.0]
[[axis]]
name = "variant"
parameters = ["nnrfc.adaptation", "nnrfc.use_estimates"]
values = [[true, true], [false, false]]
labels = ["nnrfc", "plain_di"]
[sample]
count = 3
parameters = { "heli.turbulence_W20" = { distribution = "uniform", low = 0.0, high = 15.0 } }
"#;

    #[test]
    fn a_campaign_parses_with_paths_beside_the_file() {
        let c = Campaign::parse(GOOD, Path::new("studies/c.toml")).expect("parses");
        assert_eq!(c.system, Path::new("studies/closed_loop.ssp"));
        assert_eq!(
            c.axes[0].settings[1].0, "10.0",
            "one label for equal values"
        );
        assert_eq!(c.axes[1].settings[1].0, "plain_di");
        assert_eq!(c.axes[0].settings[0].1.len(), 2);
    }

    #[test]
    fn mistakes_are_named() {
        let cases = [
            (GOOD.replace("seed = 7", "sed = 7"), "sed"),
            (
                GOOD.replace("[[true, true], [false, false]]", "[[true], [false, false]]"),
                "1 entries for 2",
            ),
            (
                GOOD.replace("\"heli.seed\"", "\"heli.trim_speed\""),
                "varied twice",
            ),
            (GOOD.replace("low = 0.0", "low = 20.0"), "low"),
            (
                GOOD.replace("name = \"speed\"", "name = \"status\""),
                "taken",
            ),
            (
                GOOD.replace("seed_parameters = [\"heli.seed\"]", ""),
                "same run",
            ),
            (
                GOOD.replace("high = 15.0", "high = 15.0, hihg = 1.0"),
                "hihg",
            ),
            (
                GOOD.replace("high = 15.0 }", "high = 15.0, also = [\"heli.seed\"] }"),
                "varied twice",
            ),
            (
                GOOD.replace(
                    "count = 3\n",
                    &format!(
                        "count = 3\nmethod = \"sobol\"\n[sample.parameters]\n{}",
                        (0..22)
                            .map(|i| format!("\"heli.p{i}\" = {{ distribution = \"uniform\", low = 0.0, high = 1.0 }}\n"))
                            .collect::<String>()
                    ),
                )
                .replace(
                    "parameters = { \"heli.turbulence_W20\" = { distribution = \"uniform\", low = 0.0, high = 15.0 } }\n",
                    "",
                ),
                "at most 21 parameters",
            ),
        ];
        for (text, expected) in cases {
            let e = Campaign::parse(&text, Path::new("c.toml")).expect_err(expected);
            assert!(e.to_string().contains(expected), "{expected}: {e}");
        }
    }
}
