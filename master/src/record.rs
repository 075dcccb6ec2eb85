//! Recording rows: a CSV file written as the run goes (flushed at the end and on failure,
//! so a failed run leaves everything up to the failure), and an in-memory copy of the
//! columns the plots need.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::engine::RowSink;
use crate::error::CosimError;

/// Writes `time,<names>` and one line per row; floats in their shortest exact form.
pub struct CsvSink {
    path: PathBuf,
    out: std::io::BufWriter<std::fs::File>,
    names: Vec<String>,
    /// Columns kept in memory: (name, column index).
    keep: Vec<(String, usize)>,
    /// Times of the kept rows.
    pub times: Vec<f64>,
    /// Kept columns, in `keep` order.
    pub kept: Vec<Vec<f64>>,
    rows: u64,
    line: Vec<u8>,
    float: ryu::Buffer,
}

fn write_err(path: &Path, e: std::io::Error) -> CosimError {
    CosimError::Output(format!("{}: {e}", path.display()))
}

impl CsvSink {
    /// A sink writing to `path`, keeping `keep` columns in memory.
    pub fn create(path: &Path, keep: &[String]) -> Result<Self, CosimError> {
        let file = std::fs::File::create(path).map_err(|e| write_err(path, e))?;
        Ok(Self {
            path: path.to_owned(),
            out: std::io::BufWriter::new(file),
            names: Vec::new(),
            keep: keep.iter().map(|k| (k.clone(), usize::MAX)).collect(),
            times: Vec::new(),
            kept: vec![Vec::new(); keep.len()],
            rows: 0,
            line: Vec::new(),
            float: ryu::Buffer::new(),
        })
    }

    /// Flushes what was written.
    pub fn finish(&mut self) -> Result<u64, CosimError> {
        self.out.flush().map_err(|e| write_err(&self.path, e))?;
        Ok(self.rows)
    }

    /// A kept column by name.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.keep
            .iter()
            .position(|(n, _)| n == name)
            .map(|i| self.kept[i].as_slice())
    }
}

impl RowSink for CsvSink {
    fn header(&mut self, names: &[String]) -> Result<(), CosimError> {
        self.names = names.to_vec();
        for (name, index) in &mut self.keep {
            *index = names.iter().position(|n| n == name).unwrap_or(usize::MAX);
        }
        let mut line = String::from("time");
        for n in names {
            line.push(',');
            line.push_str(n);
        }
        line.push('\n');
        self.out
            .write_all(line.as_bytes())
            .map_err(|e| write_err(&self.path, e))
    }

    fn row(&mut self, time: f64, values: &[f64]) -> Result<(), CosimError> {
        // Shortest round-trip form (ryu), into one reused buffer: no allocation per row.
        self.line.clear();
        self.line
            .extend_from_slice(self.float.format(time).as_bytes());
        for &v in values {
            self.line.push(b',');
            self.line.extend_from_slice(self.float.format(v).as_bytes());
        }
        self.line.push(b'\n');
        self.out
            .write_all(&self.line)
            .map_err(|e| write_err(&self.path, e))?;
        self.times.push(time);
        for ((_, index), col) in self.keep.iter().zip(&mut self.kept) {
            col.push(values.get(*index).copied().unwrap_or(f64::NAN));
        }
        self.rows += 1;
        if self.rows % 1000 == 0 {
            self.out.flush().map_err(|e| write_err(&self.path, e))?;
        }
        Ok(())
    }
}

/// A sink that keeps nothing: for a run measured by its scenario's metrics only (a
/// campaign's runs), wrapped in a [`crate::metrics::MetricSink`].
pub struct NoRecording;

impl RowSink for NoRecording {
    fn header(&mut self, _: &[String]) -> Result<(), CosimError> {
        Ok(())
    }
    fn row(&mut self, _: f64, _: &[f64]) -> Result<(), CosimError> {
        Ok(())
    }
}
