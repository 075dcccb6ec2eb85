//! `summary.csv` and `summary.md` of a campaign folder: a study's tables, read from
//! `runs.parquet`. The runs are grouped by chosen columns (by default the scenario and every
//! axis); per group and metric come how many runs have a value and their mean, median,
//! minimum and maximum, or for a yes/no metric the share that is true with its 95% Wilson
//! interval. With a comparison, `comparison.csv` and a section of the page give, for the
//! rest of the grouping, the ratio of two settings' means of each metric.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::record::Field;

use super::CampaignError;
use super::charts::quantile;
use super::report::wilson;
use super::table::{Cell, ROLES, Role, TABLE};
use crate::tabular::{csv_field, markdown_header};

/// The summary's files in the campaign folder.
pub const FILES: [&str; 3] = ["summary.csv", "summary.md", "comparison.csv"];

/// What to summarise and how.
#[derive(Debug, Clone, Default)]
pub struct SummaryOptions {
    /// The columns that make a group (axes, parameters, `scenario`, `seed`...); none: the
    /// scenario and every axis.
    pub by: Vec<String>,
    /// The metrics to tabulate, as names with `*` wildcards; none: every metric.
    pub metrics: Vec<String>,
    /// Compare two settings of an axis.
    pub compare: Option<Comparison>,
}

/// Two settings of one axis to set against each other: `axis=first/second`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Comparison {
    /// The axis (its column).
    pub axis: String,
    /// The setting in the numerator.
    pub first: String,
    /// The setting in the denominator.
    pub second: String,
}

impl std::str::FromStr for Comparison {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = || {
            format!("\"{s}\": a comparison is AXIS=FIRST/SECOND, e.g. controller=nnrfc/plain_di")
        };
        let (axis, settings) = s.split_once('=').ok_or_else(bad)?;
        let (first, second) = settings.split_once('/').ok_or_else(bad)?;
        if [axis, first, second].iter().any(|p| p.trim().is_empty()) {
            return Err(bad());
        }
        Ok(Self {
            axis: axis.trim().to_owned(),
            first: first.trim().to_owned(),
            second: second.trim().to_owned(),
        })
    }
}

/// A row of the table: column → cell (a null cell is no entry).
type TableRow = BTreeMap<String, Cell>;

/// A group: its labels (one per grouping column) and its rows.
type Group<'a> = (Vec<String>, Vec<&'a TableRow>);

/// `runs.parquet` read back: the columns of each role, and the rows.
struct Table {
    axes: Vec<String>,
    metrics: Vec<String>,
    columns: Vec<String>,
    rows: Vec<TableRow>,
}

fn read(path: &Path) -> Result<Table, CampaignError> {
    let failed = |e: &dyn std::fmt::Display| CampaignError::Read {
        path: path.to_owned(),
        message: e.to_string(),
    };
    let file = std::fs::File::open(path).map_err(|e| failed(&e))?;
    let reader = SerializedFileReader::new(file).map_err(|e| failed(&e))?;
    let metadata = reader.metadata().file_metadata();
    let listed = |role: Role| -> Result<Vec<String>, CampaignError> {
        let Some((key, _)) = ROLES.iter().find(|(_, r)| *r == role) else {
            return Ok(Vec::new());
        };
        let value = metadata
            .key_value_metadata()
            .and_then(|kv| kv.iter().find(|k| k.key == *key))
            .and_then(|k| k.value.clone())
            .ok_or_else(|| {
                failed(&format!(
                    "no \"{key}\" in its metadata: not a table cosim wrote (cosim campaign table DIR makes it again)"
                ))
            })?;
        serde_json::from_str(&value).map_err(|e| failed(&format!("\"{key}\": {e}")))
    };
    let (axes, metrics) = (listed(Role::Axis)?, listed(Role::Metric)?);
    let columns = metadata
        .schema_descr()
        .columns()
        .iter()
        .map(|c| c.name().to_owned())
        .collect();
    let mut rows = Vec::new();
    for row in reader.get_row_iter(None).map_err(|e| failed(&e))? {
        let row = row.map_err(|e| failed(&e))?;
        let cells = row
            .get_column_iter()
            .filter_map(|(name, field)| {
                let cell = match field {
                    Field::Bool(b) => Cell::Flag(*b),
                    Field::Long(i) => Cell::Integer(*i),
                    Field::Double(x) => Cell::Real(*x),
                    Field::Str(s) => Cell::Text(s.clone()),
                    _ => return None,
                };
                Some((name.clone(), cell))
            })
            .collect();
        rows.push(cells);
    }
    Ok(Table {
        axes,
        metrics,
        columns,
        rows,
    })
}

/// Whether `name` matches `pattern`, where `*` stands for any run of characters.
fn matches(pattern: &str, name: &str) -> bool {
    let mut parts = pattern.split('*');
    let first = parts.next().unwrap_or("");
    let Some(mut rest) = name.strip_prefix(first) else {
        return false;
    };
    let parts: Vec<&str> = parts.collect();
    let Some((last, middle)) = parts.split_last() else {
        return rest.is_empty();
    };
    for part in middle {
        match rest.find(part) {
            Some(at) => rest = &rest[at + part.len()..],
            None => return false,
        }
    }
    rest.len() >= last.len() && rest.ends_with(last)
}

/// One metric over one group of runs.
#[derive(Debug, Clone, PartialEq)]
enum Statistic {
    /// Numbers: count, mean, median, minimum, maximum.
    Numbers {
        n: usize,
        mean: f64,
        median: f64,
        min: f64,
        max: f64,
    },
    /// Yes/no: count, how many true, the share and its 95% Wilson interval.
    Flags {
        n: usize,
        yes: usize,
        share: (f64, f64, f64),
    },
    /// No run of the group has a value.
    Empty,
}

fn statistic(values: &[&Cell]) -> Statistic {
    let flags: Vec<bool> = values
        .iter()
        .filter_map(|v| match v {
            Cell::Flag(b) => Some(*b),
            _ => None,
        })
        .collect();
    if !flags.is_empty() {
        let yes = flags.iter().filter(|b| **b).count();
        return Statistic::Flags {
            n: flags.len(),
            yes,
            share: wilson(yes, flags.len()),
        };
    }
    let mut x: Vec<f64> = values
        .iter()
        .filter_map(|v| v.number())
        .filter(|x| x.is_finite())
        .collect();
    if x.is_empty() {
        return Statistic::Empty;
    }
    x.sort_by(f64::total_cmp);
    let n = x.len();
    Statistic::Numbers {
        n,
        mean: x.iter().sum::<f64>() / n as f64,
        median: quantile(&x, 0.5),
        min: x[0],
        max: x[n - 1],
    }
}

/// Rows grouped by the labels of `by`, groups in the order they first appear.
fn groups<'a>(rows: &'a [TableRow], by: &[String]) -> Vec<Group<'a>> {
    let mut out: Vec<Group<'a>> = Vec::new();
    for row in rows {
        let key: Vec<String> = by
            .iter()
            .map(|c| row.get(c).map_or_else(String::new, Cell::text))
            .collect();
        match out.iter_mut().find(|(k, _)| *k == key) {
            Some((_, members)) => members.push(row),
            None => out.push((key, vec![row])),
        }
    }
    out
}

/// A number for the page: four significant figures.
fn figure(x: f64) -> String {
    if !x.is_finite() {
        return "–".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    let digits = (3 - x.abs().log10().floor() as i32).clamp(0, 8) as usize;
    format!("{x:.digits$}")
}

fn cell(s: &Statistic) -> String {
    match s {
        Statistic::Numbers { mean, .. } => figure(*mean),
        Statistic::Flags { share, .. } => format!(
            "{:.0}% ({:.0}–{:.0})",
            100.0 * share.0,
            100.0 * share.1,
            100.0 * share.2
        ),
        Statistic::Empty => "–".into(),
    }
}

fn failed_runs(rows: &[&TableRow]) -> usize {
    rows.iter()
        .filter(|r| r.get("status") == Some(&Cell::Text("failed".into())))
        .count()
}

/// Writes the summary of `dir`'s runs.parquet and returns the page's path.
pub fn write(dir: &Path, options: &SummaryOptions) -> Result<PathBuf, CampaignError> {
    let table = read(&dir.join(TABLE))?;
    let by: Vec<String> = if options.by.is_empty() {
        std::iter::once("scenario".to_owned())
            .chain(table.axes.iter().cloned())
            .collect()
    } else {
        options.by.clone()
    };
    if let Some(unknown) = by.iter().find(|c| !table.columns.contains(c)) {
        return Err(CampaignError::Invalid {
            path: dir.join(TABLE),
            message: format!(
                "no column \"{unknown}\" to group by; the columns are {}",
                table.columns.join(", ")
            ),
        });
    }
    let metrics: Vec<&String> = table
        .metrics
        .iter()
        .filter(|m| options.metrics.is_empty() || options.metrics.iter().any(|p| matches(p, m)))
        .collect();
    if table.metrics.is_empty() {
        let all: Vec<&TableRow> = table.rows.iter().collect();
        return Err(CampaignError::Invalid {
            path: dir.join(TABLE),
            message: format!(
                "no run measured anything ({} of {} runs failed; their errors are in the table and the report)",
                failed_runs(&all),
                all.len()
            ),
        });
    }
    if metrics.is_empty() {
        return Err(CampaignError::Invalid {
            path: dir.join(TABLE),
            message: format!(
                "no metric matches {:?}; the metrics are {}",
                options.metrics,
                table.metrics.join(", ")
            ),
        });
    }
    if let Some(c) = &options.compare {
        check_comparison(dir, &table, c)?;
    }
    let out = |e: std::io::Error, p: &Path| CampaignError::Output(format!("{}: {e}", p.display()));
    let grouped = groups(&table.rows, &by);
    let mut csv: String = by.iter().map(|c| csv_field(c) + ",").collect();
    csv.push_str("runs,failed,metric,n,mean,median,min,max,share,share_low,share_high\n");
    let mut md = format!(
        "# Summary of {}\n\nPer group: runs, failed runs, and per metric the mean over the runs that have a value (a yes/no metric: the share that is yes, with its 95% Wilson interval). Medians, extremes and counts are in summary.csv.\n\n",
        dir.display()
    );
    let header: Vec<&str> = by
        .iter()
        .map(String::as_str)
        .chain(["runs", "failed"])
        .chain(metrics.iter().map(|m| m.as_str()))
        .collect();
    md.push_str(&markdown_header(&header));
    for (key, rows) in &grouped {
        let failed = failed_runs(rows);
        let prefix: String = key.iter().map(|k| csv_field(k) + ",").collect();
        let mut line: Vec<String> = key.clone();
        line.extend([rows.len().to_string(), failed.to_string()]);
        for m in &metrics {
            let values: Vec<&Cell> = rows.iter().filter_map(|r| r.get(*m)).collect();
            let s = statistic(&values);
            let numbers = match &s {
                Statistic::Numbers {
                    n,
                    mean,
                    median,
                    min,
                    max,
                } => format!("{n},{mean},{median},{min},{max},,,"),
                Statistic::Flags { n, share, .. } => {
                    format!("{n},,,,,{},{},{}", share.0, share.1, share.2)
                }
                Statistic::Empty => "0,,,,,,,".into(),
            };
            let _ = writeln!(
                csv,
                "{prefix}{},{failed},{},{numbers}",
                rows.len(),
                csv_field(m)
            );
            line.push(cell(&s));
        }
        let _ = writeln!(md, "| {} |", line.join(" | "));
    }
    let summary = dir.join(FILES[0]);
    std::fs::write(&summary, csv).map_err(|e| out(e, &summary))?;
    if let Some(c) = &options.compare {
        md.push_str(&comparison(dir, &table, &by, &metrics, c)?);
    }
    let page = dir.join(FILES[1]);
    std::fs::write(&page, md).map_err(|e| out(e, &page))?;
    Ok(page)
}

/// Why `c` cannot be made of `table` (its axis or a setting missing), before anything is
/// written.
fn check_comparison(dir: &Path, table: &Table, c: &Comparison) -> Result<(), CampaignError> {
    let invalid = |message: String| CampaignError::Invalid {
        path: dir.join(TABLE),
        message,
    };
    if !table.columns.contains(&c.axis) {
        return Err(invalid(format!(
            "no column \"{}\" to compare along",
            c.axis
        )));
    }
    for setting in [&c.first, &c.second] {
        if !table
            .rows
            .iter()
            .any(|r| r.get(&c.axis).map(Cell::text).as_ref() == Some(setting))
        {
            return Err(invalid(format!("no run has {} = \"{setting}\"", c.axis)));
        }
    }
    Ok(())
}

/// `comparison.csv`, and the page's section: per group of the grouping without the axis,
/// each metric's mean over the runs at `first` divided by its mean over those at `second`.
fn comparison(
    dir: &Path,
    table: &Table,
    by: &[String],
    metrics: &[&String],
    c: &Comparison,
) -> Result<String, CampaignError> {
    let rest: Vec<String> = by.iter().filter(|b| **b != c.axis).cloned().collect();
    let mut csv: String = rest.iter().map(|b| csv_field(b) + ",").collect();
    csv.push_str("metric,mean_first,mean_second,ratio\n");
    let mut md = format!(
        "\n## {first} against {second}\n\nPer group, each metric's mean over the runs with {axis} = {first} divided by its mean over those with {axis} = {second} (their means in brackets).\n\n",
        axis = c.axis,
        first = c.first,
        second = c.second
    );
    let header: Vec<&str> = rest
        .iter()
        .map(String::as_str)
        .chain(metrics.iter().map(|m| m.as_str()))
        .collect();
    md.push_str(&markdown_header(&header));
    for (key, rows) in groups(&table.rows, &rest) {
        let mut line = key.clone();
        let prefix: String = key.iter().map(|k| csv_field(k) + ",").collect();
        for m in metrics {
            let mean = |setting: &str| {
                let values: Vec<&Cell> = rows
                    .iter()
                    .filter(|r| r.get(&c.axis).map(Cell::text).as_deref() == Some(setting))
                    .filter_map(|r| r.get(*m))
                    .collect();
                match statistic(&values) {
                    Statistic::Numbers { mean, .. } => mean,
                    Statistic::Flags { share, .. } => share.0,
                    Statistic::Empty => f64::NAN,
                }
            };
            let (a, b) = (mean(&c.first), mean(&c.second));
            let ratio = a / b;
            let _ = writeln!(csv, "{prefix}{},{a},{b},{ratio}", csv_field(m));
            line.push(format!("{} ({} / {})", figure(ratio), figure(a), figure(b)));
        }
        let _ = writeln!(md, "| {} |", line.join(" | "));
    }
    let path = dir.join(FILES[2]);
    std::fs::write(&path, csv)
        .map_err(|e| CampaignError::Output(format!("{}: {e}", path.display())))?;
    Ok(md)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wildcards_match_as_a_shell_would() {
        assert!(matches("*_within_5pct", "M_a1_within_5pct"));
        assert!(matches("roll_*_after", "roll_error_rms_deg_after"));
        assert!(matches("safe", "safe"));
        assert!(matches("*", "anything"));
        assert!(!matches("roll_*", "pitch_error"));
        assert!(!matches("a*b*c", "abd"));
        assert!(!matches("safe", "safe_roll"));
        assert!(matches("a*a", "aa"));
        assert!(!matches("ab*ba", "aba"));
    }

    #[test]
    fn statistics_are_the_textbook_ones() {
        let v = [3.0, 1.0, 2.0, 10.0].map(Cell::Real);
        let refs: Vec<&Cell> = v.iter().collect();
        assert_eq!(
            statistic(&refs),
            Statistic::Numbers {
                n: 4,
                mean: 4.0,
                median: 2.5,
                min: 1.0,
                max: 10.0
            }
        );
        let f = [Cell::Flag(true), Cell::Flag(false)];
        let refs: Vec<&Cell> = f.iter().collect();
        assert!(matches!(
            statistic(&refs),
            Statistic::Flags { n: 2, yes: 1, .. }
        ));
        assert_eq!(statistic(&[]), Statistic::Empty);
        assert_eq!(statistic(&[&Cell::Text("x".into())]), Statistic::Empty);
    }

    #[test]
    fn a_comparison_is_read_from_axis_first_second() {
        let c: Comparison = "controller=nnrfc/plain_di".parse().expect("parses");
        assert_eq!(
            c,
            Comparison {
                axis: "controller".into(),
                first: "nnrfc".into(),
                second: "plain_di".into()
            }
        );
        for bad in ["controller", "controller=nnrfc", "=a/b", "c=/b"] {
            assert!(bad.parse::<Comparison>().is_err(), "{bad}");
        }
    }
}
