//! A campaign expanded into runs, deterministically: scenarios × grid points (first axis
//! outermost) × samples × replicates, each run with its scenario rendered (the varied
//! parameters written into its `[parameters]` or into the scenario field they name), its
//! seed and its id.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::CampaignError;
use super::file::{Campaign, SCENARIO_PREFIX};
use super::identity::{run_id, run_seed, system_digest};
use super::nominal::{nominal, system_nominals};
use super::sample::unit_points;
use crate::scenario::Scenario;

/// What defines a run and where it sits in the campaign: in the runs a driver sends and in
/// the rows that come back (flattened into both).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Place {
    /// The run id (see [`run_id`]).
    pub id: String,
    /// Position in the campaign's expansion (from 0).
    pub index: usize,
    /// The scenario's name (its file stem).
    pub scenario: String,
    /// Grid point (from 0; 0 when there is no grid).
    pub point: usize,
    /// Sample number (from 0), if the campaign samples.
    pub sample: Option<usize>,
    /// Replicate (from 0).
    pub replicate: usize,
    /// The run's seed, if the campaign has seed parameters.
    pub seed: Option<u64>,
    /// Axis name → the setting's label.
    pub axes: BTreeMap<String, String>,
    /// Every varied parameter (seed parameters included) → its value in this run.
    pub parameters: BTreeMap<String, toml::Value>,
}

/// Everything a worker needs to make one run, and where it sits in the campaign.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunSpec {
    /// The run's id and place.
    #[serde(flatten)]
    pub place: Place,
    /// The system.
    pub system: PathBuf,
    /// Folders searched for FMUs.
    pub fmus: Vec<PathBuf>,
    /// The run's scenario, rendered.
    pub scenario_text: String,
    /// The folder the scenario's table files resolve against.
    pub scenario_dir: PathBuf,
    /// The metrics to report (`None`: all the scenario declares).
    pub metrics: Option<Vec<String>>,
}

/// The 0-based index of a 1-based `segment` into an array of `len`.
fn index(len: usize, segment: &str, path: &str) -> Result<usize, String> {
    match segment.parse::<usize>() {
        Ok(n) if (1..=len).contains(&n) => Ok(n - 1),
        _ => Err(format!(
            "{SCENARIO_PREFIX}{path}: \"{segment}\" is not an entry 1..{len} of the array"
        )),
    }
}

/// One level down `segment`.
fn step<'a>(
    here: &'a mut toml::Value,
    segment: &str,
    path: &str,
) -> Result<&'a mut toml::Value, String> {
    match here {
        toml::Value::Table(t) => Ok(t
            .entry(segment.to_owned())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()))),
        toml::Value::Array(a) => {
            let i = index(a.len(), segment, path)?;
            Ok(&mut a[i])
        }
        _ => Err(format!(
            "{SCENARIO_PREFIX}{path}: {segment} is below a value, not a table"
        )),
    }
}

/// The scenario text with `parameters` written in.
pub fn render(
    base: &toml::Table,
    parameters: &BTreeMap<String, toml::Value>,
) -> Result<String, String> {
    let mut doc = base.clone();
    for (name, value) in parameters {
        match name.strip_prefix(SCENARIO_PREFIX) {
            Some(path) => patch(&mut doc, path, value.clone())?,
            None => match doc
                .entry("parameters".to_owned())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()))
            {
                toml::Value::Table(p) => {
                    p.insert(name.clone(), value.clone());
                }
                _ => return Err("the scenario's parameters is not a table".into()),
            },
        }
    }
    toml::to_string(&doc).map_err(|e| e.to_string())
}

/// Writes `value` into the scenario document at `path` (`fault.1.time`: arrays count from 1,
/// as the scenario's own messages do; missing tables are made).
fn patch(doc: &mut toml::Table, path: &str, value: toml::Value) -> Result<(), String> {
    let mut root = toml::Value::Table(std::mem::take(doc));
    let result = set(&mut root, path, value);
    if let toml::Value::Table(t) = root {
        *doc = t;
    }
    result
}

/// [`patch`] on the document as a value.
fn set(root: &mut toml::Value, path: &str, value: toml::Value) -> Result<(), String> {
    let segments: Vec<&str> = path.split('.').collect();
    let Some((last, walk)) = segments.split_last() else {
        return Err(format!("{SCENARIO_PREFIX}{path}: an empty path"));
    };
    let mut here = root;
    for s in walk {
        here = step(here, s, path)?;
    }
    match here {
        toml::Value::Table(t) => {
            t.insert((*last).to_owned(), value);
            Ok(())
        }
        toml::Value::Array(a) => {
            let i = index(a.len(), last, path)?;
            a[i] = value;
            Ok(())
        }
        _ => Err(format!(
            "{SCENARIO_PREFIX}{path}: {last} is not inside a table"
        )),
    }
}

/// A grid point: per axis, the setting's index.
fn grid_points(campaign: &Campaign) -> Vec<Vec<usize>> {
    let mut points = vec![Vec::new()];
    for axis in &campaign.axes {
        points = points
            .into_iter()
            .flat_map(|p| {
                (0..axis.settings.len()).map(move |i| {
                    let mut q = p.clone();
                    q.push(i);
                    q
                })
            })
            .collect();
    }
    points
}

/// The scenario's name in results: its file stem.
fn scenario_name(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| path.display().to_string())
}

/// Every run of `campaign`, in order; refuses a run whose scenario does not parse and two
/// runs that would be the same run.
pub fn expand(campaign: &Campaign) -> Result<Vec<RunSpec>, CampaignError> {
    let system = system_digest(&campaign.system, &campaign.fmus)?;
    // Per sample: (parameter, drawn value, whether it multiplies the nominal value).
    let samples: Vec<Vec<(String, f64, bool)>> = match &campaign.samples {
        None => vec![Vec::new()],
        Some(s) => unit_points(s.method, s.count, s.parameters.len(), campaign.seed)
            .into_iter()
            .map(|u| {
                s.parameters
                    .iter()
                    .zip(u)
                    .flat_map(|(p, u)| {
                        let x = p.distribution.quantile(u);
                        std::iter::once(&p.name)
                            .chain(&p.also)
                            .map(move |n| (n.clone(), x, p.relative))
                    })
                    .collect()
            })
            .collect(),
    };
    let relative: BTreeSet<String> = campaign
        .samples
        .iter()
        .flat_map(|s| s.parameters.iter().filter(|p| p.relative))
        .flat_map(|p| std::iter::once(&p.name).chain(&p.also).cloned())
        .collect();
    let nominals = system_nominals(&campaign.system, &campaign.fmus, &relative)?;
    let points = grid_points(campaign);
    let mut runs = Vec::new();
    let mut ids: BTreeMap<String, usize> = BTreeMap::new();
    for scenario_path in &campaign.scenarios {
        let text = std::fs::read_to_string(scenario_path).map_err(|e| CampaignError::Read {
            path: scenario_path.clone(),
            message: e.to_string(),
        })?;
        let base: toml::Table =
            text.parse()
                .map_err(|e: toml::de::Error| CampaignError::Invalid {
                    path: scenario_path.clone(),
                    message: e.to_string(),
                })?;
        let dir = scenario_path
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_else(|| PathBuf::from("."));
        let name = scenario_name(scenario_path);
        for (point, settings) in points.iter().enumerate() {
            for (sample, drawn) in samples.iter().enumerate() {
                for replicate in 0..campaign.replicates {
                    let mut axes = BTreeMap::new();
                    let mut parameters: BTreeMap<String, toml::Value> =
                        campaign.parameters.iter().cloned().collect();
                    for (axis, &k) in campaign.axes.iter().zip(settings) {
                        let (label, values) = &axis.settings[k];
                        axes.insert(axis.name.clone(), label.clone());
                        for (p, v) in axis.parameters.iter().zip(values) {
                            parameters.insert(p.clone(), v.clone());
                        }
                    }
                    for (p, x, relative) in drawn {
                        let value = if *relative {
                            let n = nominal(&base, &nominals, p).ok_or_else(|| {
                                CampaignError::Invalid {
                                    path: scenario_path.clone(),
                                    message: format!("{p}: no nominal value to draw relative to"),
                                }
                            })?;
                            x * n
                        } else {
                            *x
                        };
                        parameters.insert(p.clone(), toml::Value::Float(value));
                    }
                    let sample = campaign.samples.as_ref().map(|_| sample);
                    // Axes whose settings fly the same seeds are left out of the place.
                    let seeded: Vec<String> = campaign
                        .axes
                        .iter()
                        .zip(settings)
                        .filter(|(a, _)| !a.same_seed)
                        .map(|(a, &k)| format!("{}={}", a.name, a.settings[k].0))
                        .collect();
                    let place = format!(
                        "{name}|{}|{}|{replicate}",
                        seeded.join(","),
                        sample.map_or("-".into(), |s| s.to_string()),
                    );
                    let seed = (!campaign.seed_parameters.is_empty())
                        .then(|| run_seed(campaign.seed, &place));
                    if let Some(seed) = seed {
                        for p in &campaign.seed_parameters {
                            parameters.insert(p.clone(), toml::Value::Integer(seed as i64));
                        }
                    }
                    let index = runs.len();
                    let fail = |message: String| CampaignError::Run {
                        index,
                        place: place.clone(),
                        message,
                    };
                    let scenario_text = render(&base, &parameters).map_err(&fail)?;
                    Scenario::parse(&scenario_text, &dir).map_err(|e| fail(e.to_string()))?;
                    let id = run_id(&system, &scenario_text);
                    if let Some(first) = ids.insert(id.clone(), index) {
                        return Err(fail(format!(
                            "it is the same run as run {first} (same system, scenario, values and seed)"
                        )));
                    }
                    runs.push(RunSpec {
                        place: Place {
                            id,
                            index,
                            scenario: name.clone(),
                            point,
                            sample,
                            replicate,
                            seed,
                            axes,
                            parameters,
                        },
                        system: campaign.system.clone(),
                        fmus: campaign.fmus.clone(),
                        scenario_text,
                        scenario_dir: dir.clone(),
                        metrics: campaign.metrics.clone(),
                    });
                }
            }
        }
    }
    Ok(runs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_and_scenario_fields_are_written_into_the_scenario() {
        let base: toml::Table =
            "[experiment]\nstop = 10.0\n[[fault]]\ntarget = \"heli.eff_lat\"\ntime = 5.0\nvalue = 0.5\n"
                .parse()
                .expect("toml");
        let mut p = BTreeMap::new();
        p.insert("heli.seed".to_owned(), toml::Value::Integer(4));
        p.insert("scenario.fault.1.time".to_owned(), toml::Value::Float(7.5));
        p.insert(
            "scenario.experiment.step".to_owned(),
            toml::Value::Float(0.02),
        );
        let text = render(&base, &p).expect("renders");
        let s = Scenario::parse(&text, Path::new(".")).expect("parses");
        assert_eq!(s.experiment.step, Some(0.02));
        assert_eq!(s.signals[0].value(7.4), None);
        assert_eq!(s.signals[0].value(7.5), Some(0.5));
        assert_eq!(s.parameters.len(), 1);
        let mut bad = BTreeMap::new();
        bad.insert("scenario.fault.2.time".to_owned(), toml::Value::Float(1.0));
        let e = render(&base, &bad).expect_err("no second fault");
        assert!(e.contains("1..1"), "{e}");
    }
}
