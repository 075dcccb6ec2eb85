//! `runs.parquet`: the journal's rows as one table, a row per run in expansion order. The
//! fixed columns first (see [`super::file::FIXED_COLUMNS`]), then one per axis (its setting's
//! label), one per varied parameter and one per metric, each typed by its values: all
//! Booleans a BOOLEAN column, all integers INT64, numbers DOUBLE, otherwise UTF8 strings;
//! a run that has no value there (a failed run's metrics) is null.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

use parquet::basic::{LogicalType, Repetition, Type as Physical};
use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::Type;

use super::CampaignError;
use super::journal::{Row, Status};

/// The table's file name.
pub const TABLE: &str = "runs.parquet";

/// A column's values, one per row.
enum Column {
    Text(Vec<Option<String>>),
    Integer(Vec<Option<i64>>),
    Real(Vec<Option<f64>>),
    Flag(Vec<Option<bool>>),
}

/// A cell before its column's type is known (and as the summary reads it back).
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Cell {
    Text(String),
    Integer(i64),
    Real(f64),
    Flag(bool),
}

impl Cell {
    fn from_toml(v: &toml::Value) -> Self {
        match v {
            toml::Value::Integer(i) => Self::Integer(*i),
            toml::Value::Float(x) => Self::Real(*x),
            toml::Value::Boolean(b) => Self::Flag(*b),
            toml::Value::String(s) => Self::Text(s.clone()),
            other => Self::Text(other.to_string()),
        }
    }

    fn from_json(v: &serde_json::Value) -> Option<Self> {
        match v {
            serde_json::Value::Null => None,
            serde_json::Value::Bool(b) => Some(Self::Flag(*b)),
            serde_json::Value::Number(n) => Some(match n.as_i64() {
                Some(i) if !n.is_f64() => Self::Integer(i),
                _ => Self::Real(n.as_f64().unwrap_or(f64::NAN)),
            }),
            serde_json::Value::String(s) => Some(Self::Text(s.clone())),
            other => Some(Self::Text(other.to_string())),
        }
    }

    /// The cell as a number, if it is one.
    pub(super) fn number(&self) -> Option<f64> {
        match self {
            Self::Integer(i) => Some(*i as f64),
            Self::Real(x) => Some(*x),
            _ => None,
        }
    }

    /// The cell as text (a label, a CSV field).
    pub(super) fn text(&self) -> String {
        match self {
            Self::Text(s) => s.clone(),
            Self::Integer(i) => i.to_string(),
            Self::Real(x) => x.to_string(),
            Self::Flag(b) => b.to_string(),
        }
    }
}

/// Each cell through `pick` (None where it is null or of another type).
fn typed<T>(cells: &[Option<Cell>], pick: impl Fn(&Cell) -> Option<T>) -> Vec<Option<T>> {
    cells.iter().map(|c| c.as_ref().and_then(&pick)).collect()
}

/// The narrowest column type that holds every cell.
fn column(cells: Vec<Option<Cell>>) -> Column {
    let present: Vec<&Cell> = cells.iter().flatten().collect();
    let all = |f: fn(&Cell) -> bool| !present.is_empty() && present.iter().all(|c| f(c));
    if all(|c| matches!(c, Cell::Flag(_))) {
        Column::Flag(typed(&cells, |c| match c {
            Cell::Flag(b) => Some(*b),
            _ => None,
        }))
    } else if all(|c| matches!(c, Cell::Integer(_))) {
        Column::Integer(typed(&cells, |c| match c {
            Cell::Integer(i) => Some(*i),
            _ => None,
        }))
    } else if present
        .iter()
        .all(|c| matches!(c, Cell::Integer(_) | Cell::Real(_)))
    {
        Column::Real(typed(&cells, |c| match c {
            Cell::Integer(i) => Some(*i as f64),
            Cell::Real(x) => Some(*x),
            _ => None,
        }))
    } else {
        Column::Text(typed(&cells, |c| Some(c.text())))
    }
}

/// What a column of the table holds beyond the fixed ones; named in the file's key-value
/// metadata ([`ROLES`]) so readers (`cosim campaign summary`, pyarrow) need not guess.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// One of [`super::file::FIXED_COLUMNS`].
    Fixed,
    /// An axis's setting: its label, or the value of the parameter that names the axis.
    Axis,
    /// A parameter's value.
    Parameter,
    /// A metric's value.
    Metric,
}

/// The metadata keys that list the axis, parameter and metric columns (JSON arrays).
pub const ROLES: [(&str, Role); 3] = [
    ("cosim.axes", Role::Axis),
    ("cosim.parameters", Role::Parameter),
    ("cosim.metrics", Role::Metric),
];

/// The table's columns, in order, with what each holds.
fn columns(rows: &[&Row]) -> Result<Vec<(String, Role, Column)>, CampaignError> {
    let text =
        |f: &dyn Fn(&Row) -> Option<String>| Column::Text(rows.iter().map(|r| f(r)).collect());
    let int =
        |f: &dyn Fn(&Row) -> Option<i64>| Column::Integer(rows.iter().map(|r| f(r)).collect());
    let out = vec![
        ("id".to_owned(), text(&|r| Some(r.place.id.clone()))),
        ("index".to_owned(), int(&|r| Some(r.place.index as i64))),
        (
            "scenario".to_owned(),
            text(&|r| Some(r.place.scenario.clone())),
        ),
        ("point".to_owned(), int(&|r| Some(r.place.point as i64))),
        (
            "sample".to_owned(),
            int(&|r| r.place.sample.map(|s| s as i64)),
        ),
        (
            "replicate".to_owned(),
            int(&|r| Some(r.place.replicate as i64)),
        ),
        ("seed".to_owned(), int(&|r| r.place.seed.map(|s| s as i64))),
        (
            "status".to_owned(),
            text(&|r| {
                Some(match r.status {
                    Status::Ok => "ok".into(),
                    Status::Failed => "failed".into(),
                })
            }),
        ),
        ("error".to_owned(), text(&|r| r.error.clone())),
        (
            "wall_time_s".to_owned(),
            Column::Real(rows.iter().map(|r| Some(r.wall_time_s)).collect()),
        ),
        ("worker".to_owned(), text(&|r| Some(r.worker.clone()))),
    ];
    let mut out: Vec<(String, Role, Column)> =
        out.into_iter().map(|(n, c)| (n, Role::Fixed, c)).collect();
    let names = |f: &dyn Fn(&Row) -> Vec<String>| {
        let mut all: Vec<String> = rows.iter().flat_map(|r| f(r)).collect();
        all.sort();
        all.dedup();
        all
    };
    let parameters = names(&|r| r.place.parameters.keys().cloned().collect());
    // An unnamed axis is named by its parameter: that parameter's column says its setting.
    for axis in names(&|r| r.place.axes.keys().cloned().collect())
        .into_iter()
        .filter(|a| !parameters.contains(a))
    {
        let labels = text(&|r| r.place.axes.get(&axis).cloned());
        out.push((axis, Role::Axis, labels));
    }
    for p in parameters {
        let cells = rows
            .iter()
            .map(|r| r.place.parameters.get(&p).map(Cell::from_toml))
            .collect();
        let role = if rows.iter().any(|r| r.place.axes.contains_key(&p)) {
            Role::Axis
        } else {
            Role::Parameter
        };
        out.push((p, role, column(cells)));
    }
    for m in names(&|r| r.metrics.keys().cloned().collect()) {
        let cells = rows
            .iter()
            .map(|r| r.metrics.get(&m).and_then(Cell::from_json))
            .collect();
        out.push((m, Role::Metric, column(cells)));
    }
    let mut seen: BTreeMap<&str, ()> = BTreeMap::new();
    for (name, _, _) in &out {
        if seen.insert(name, ()).is_some() {
            return Err(CampaignError::Output(format!(
                "two columns of the results are named \"{name}\" (an axis, parameter or metric); rename one"
            )));
        }
    }
    Ok(out)
}

fn failed(e: impl std::fmt::Display) -> CampaignError {
    CampaignError::Output(format!("{TABLE}: {e}"))
}

/// Definition levels and the present values of an optional column.
fn split<T: Clone>(values: &[Option<T>]) -> (Vec<i16>, Vec<T>) {
    let levels = values.iter().map(|v| i16::from(v.is_some())).collect();
    let present = values.iter().flatten().cloned().collect();
    (levels, present)
}

/// Writes `rows` as `path` (through a temporary file beside it, renamed when complete, so a
/// reader never sees half a table).
pub fn write(path: &Path, rows: &[&Row]) -> Result<(), CampaignError> {
    let cols = columns(rows)?;
    let fields = cols
        .iter()
        .map(|(name, _, c)| {
            let (physical, logical) = match c {
                Column::Text(_) => (Physical::BYTE_ARRAY, Some(LogicalType::String)),
                Column::Integer(_) => (Physical::INT64, None),
                Column::Real(_) => (Physical::DOUBLE, None),
                Column::Flag(_) => (Physical::BOOLEAN, None),
            };
            Type::primitive_type_builder(name, physical)
                .with_repetition(Repetition::OPTIONAL)
                .with_logical_type(logical)
                .build()
                .map(Arc::new)
                .map_err(failed)
        })
        .collect::<Result<Vec<_>, _>>()?;
    let schema = Type::group_type_builder("runs")
        .with_fields(fields)
        .build()
        .map_err(failed)?;
    let partial = path.with_extension("parquet.partial");
    let file = std::fs::File::create(&partial)
        .map_err(|e| CampaignError::Output(format!("{}: {e}", partial.display())))?;
    let roles = ROLES
        .iter()
        .map(|(key, role)| {
            let names: Vec<&str> = cols
                .iter()
                .filter(|(_, r, _)| r == role)
                .map(|(n, _, _)| n.as_str())
                .collect();
            let list = serde_json::to_string(&names).map_err(failed)?;
            Ok(KeyValue::new((*key).to_owned(), list))
        })
        .collect::<Result<Vec<_>, CampaignError>>()?;
    let properties = Arc::new(
        WriterProperties::builder()
            .set_key_value_metadata(Some(roles))
            .build(),
    );
    let mut writer =
        SerializedFileWriter::new(file, Arc::new(schema), properties).map_err(failed)?;
    let mut group = writer.next_row_group().map_err(failed)?;
    for (_, _, c) in &cols {
        let Some(mut w) = group.next_column().map_err(failed)? else {
            return Err(failed("the writer has fewer columns than the schema"));
        };
        match c {
            Column::Text(v) => {
                let (levels, present) = split(v);
                let bytes: Vec<ByteArray> = present
                    .into_iter()
                    .map(|s| ByteArray::from(s.into_bytes()))
                    .collect();
                w.typed::<ByteArrayType>()
                    .write_batch(&bytes, Some(&levels), None)
                    .map_err(failed)?;
            }
            Column::Integer(v) => {
                let (levels, present) = split(v);
                w.typed::<Int64Type>()
                    .write_batch(&present, Some(&levels), None)
                    .map_err(failed)?;
            }
            Column::Real(v) => {
                let (levels, present) = split(v);
                w.typed::<DoubleType>()
                    .write_batch(&present, Some(&levels), None)
                    .map_err(failed)?;
            }
            Column::Flag(v) => {
                let (levels, present) = split(v);
                w.typed::<BoolType>()
                    .write_batch(&present, Some(&levels), None)
                    .map_err(failed)?;
            }
        }
        w.close().map_err(failed)?;
    }
    group.close().map_err(failed)?;
    writer.close().map_err(failed)?;
    std::fs::rename(&partial, path)
        .map_err(|e| CampaignError::Output(format!("{}: {e}", path.display())))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::campaign::expand::Place;
    use crate::campaign::file::FIXED_COLUMNS;

    #[test]
    fn the_fixed_columns_are_the_ones_campaign_files_may_not_take_and_cells_keep_their_type() {
        let mut row = Row {
            place: Place {
                id: "a".into(),
                index: 0,
                scenario: "s".into(),
                point: 0,
                sample: None,
                replicate: 0,
                seed: Some(7),
                axes: BTreeMap::from([("speed".to_owned(), "0.0".to_owned())]),
                parameters: BTreeMap::from([("heli.seed".to_owned(), toml::Value::Integer(7))]),
            },
            status: Status::Ok,
            error: None,
            metrics: BTreeMap::from([
                ("rms".to_owned(), serde_json::json!(0.5)),
                ("safe".to_owned(), serde_json::json!(true)),
            ]),
            wall_time_s: 1.0,
            worker: "local-1".into(),
        };
        let mut failed = row.clone();
        failed.place.id = "b".into();
        failed.status = Status::Failed;
        failed.metrics = BTreeMap::from([("rms".to_owned(), serde_json::Value::Null)]);
        row.place.index = 1;
        let cols = columns(&[&failed, &row]).expect("columns");
        let names: Vec<&str> = cols.iter().map(|(n, _, _)| n.as_str()).collect();
        assert_eq!(&names[..FIXED_COLUMNS.len()], FIXED_COLUMNS);
        assert_eq!(
            &names[FIXED_COLUMNS.len()..],
            ["speed", "heli.seed", "rms", "safe"]
        );
        let typed = |n: &str| &cols.iter().find(|(c, _, _)| c == n).expect(n).2;
        let role = |n: &str| cols.iter().find(|(c, _, _)| c == n).expect(n).1;
        assert_eq!(
            ["id", "speed", "heli.seed", "rms"].map(role),
            [Role::Fixed, Role::Axis, Role::Parameter, Role::Metric]
        );
        assert!(matches!(typed("heli.seed"), Column::Integer(v) if v == &[Some(7), Some(7)]));
        assert!(matches!(typed("rms"), Column::Real(v) if v == &[None, Some(0.5)]));
        assert!(matches!(typed("safe"), Column::Flag(v) if v == &[None, Some(true)]));
    }
}
