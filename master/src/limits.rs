//! How large a run may be before cosim asks for `--allow-long`: its step count and the size
//! of its CSV, estimated before it starts from the steps and the recorded columns.

use crate::error::CosimError;
use crate::show;

/// Most steps a run makes without `--allow-long`.
pub const MAX_STEPS: u64 = 10_000_000;
/// Most bytes of CSV a run is estimated to write without `--allow-long` (2 GB).
pub const MAX_CSV_BYTES: u64 = 2_000_000_000;
/// Bytes per value assumed by the estimate: a shortest round-trip float of 17 significant
/// digits with sign, point and separator is at most 24 and mostly 18 to 21.
pub const CSV_BYTES_PER_VALUE: u64 = 20;

/// The size of a run, known before it starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct RunSize {
    /// Communication steps.
    pub steps: u64,
    /// CSV rows.
    pub rows: u64,
    /// CSV columns, time included.
    pub columns: u64,
    /// Estimated CSV size (bytes): the header plus [`CSV_BYTES_PER_VALUE`] per value.
    pub csv_bytes: u64,
}

impl RunSize {
    /// The size of `rows` rows of `columns` columns (time included) under a header of
    /// `header_bytes` bytes, in `steps` steps.
    pub fn estimate(steps: u64, rows: u64, columns: u64, header_bytes: u64) -> Self {
        Self {
            steps,
            rows,
            columns,
            csv_bytes: rows
                .saturating_mul(columns)
                .saturating_mul(CSV_BYTES_PER_VALUE)
                .saturating_add(header_bytes),
        }
    }

    /// `"501 rows of 51 columns, about 511 kB of CSV"`.
    pub fn describe(&self) -> String {
        format!(
            "{} rows of {} columns, about {} of CSV",
            self.rows,
            self.columns,
            show::bytes(self.csv_bytes as f64)
        )
    }

    /// Refuses a run over [`MAX_STEPS`] or [`MAX_CSV_BYTES`] unless `allow_long`.
    pub fn check(&self, allow_long: bool) -> Result<(), CosimError> {
        if allow_long {
            return Ok(());
        }
        let steps_over = self.steps > MAX_STEPS;
        let bytes_over = self.csv_bytes > MAX_CSV_BYTES;
        if !(steps_over || bytes_over) {
            return Ok(());
        }
        Err(CosimError::Usage(format!(
            "the run would make {} steps{} and write about {} of CSV in {} rows of {} columns{}; shorten it, take a longer step or record fewer signals ([record] signals), or pass --allow-long to run it anyway",
            self.steps,
            if steps_over {
                format!(" (the limit is {MAX_STEPS} steps)")
            } else {
                String::new()
            },
            show::bytes(self.csv_bytes as f64),
            self.rows,
            self.columns,
            if bytes_over {
                format!(" (the limit is {})", show::bytes(MAX_CSV_BYTES as f64))
            } else {
                String::new()
            },
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn within_the_limits_passes_and_beyond_needs_allow_long() {
        let small = RunSize::estimate(500, 501, 51, 600);
        assert!(small.check(false).is_ok());
        assert_eq!(small.csv_bytes, 501 * 51 * 20 + 600);
        let long = RunSize::estimate(MAX_STEPS + 1, MAX_STEPS + 2, 2, 20);
        let m = long.check(false).expect_err("too many steps").to_string();
        assert!(
            m.contains("10000001 steps") && m.contains("--allow-long"),
            "{m}"
        );
        assert!(long.check(true).is_ok());
        let wide = RunSize::estimate(5_000_000, 5_000_001, 51, 600);
        let m = wide.check(false).expect_err("too much CSV").to_string();
        assert!(
            m.contains("5000000 steps and") && m.contains("(the limit is 2.00 GB)"),
            "{m}"
        );
    }

    #[test]
    fn huge_runs_saturate_instead_of_overflowing() {
        let s = RunSize::estimate(u64::MAX, u64::MAX, 1000, 10);
        assert_eq!(s.csv_bytes, u64::MAX);
    }
}
