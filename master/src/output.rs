//! The output folder: what cosim owns in it (results.csv, summary.json and the files a
//! summary lists), cleared before a run writes, so an old run's plots and summary never sit
//! beside new results; and writing summary.json.

use std::path::{Path, PathBuf};

use crate::error::CosimError;
use crate::report::Summary;

/// The CSV of a run.
pub const RESULTS: &str = "results.csv";
/// The summary of a run.
pub const SUMMARY: &str = "summary.json";

fn output_error(path: &Path, e: impl std::fmt::Display) -> CosimError {
    CosimError::Output(format!("{}: {e}", path.display()))
}

/// The file names an earlier summary.json in `dir` lists as written (its `files`, each
/// reduced to its name within `dir`); none if there is no readable summary.
fn listed_by_earlier_summary(dir: &Path) -> Vec<String> {
    let Ok(text) = std::fs::read_to_string(dir.join(SUMMARY)) else {
        return Vec::new();
    };
    let Ok(json) = serde_json::from_str::<serde_json::Value>(&text) else {
        return Vec::new();
    };
    json.get("files")
        .and_then(|f| f.as_array())
        .map(|files| {
            files
                .iter()
                .filter_map(|f| f.as_str())
                .filter_map(|f| Path::new(f).file_name())
                .map(|n| n.to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default()
}

/// Creates `dir` and removes from it results.csv, summary.json, every file an earlier
/// summary.json there lists and the `planned` file names this run will write; only plain
/// files directly in `dir` are removed. Returns the names removed.
pub fn prepare_dir(dir: &Path, planned: &[String]) -> Result<Vec<String>, CosimError> {
    std::fs::create_dir_all(dir).map_err(|e| output_error(dir, e))?;
    let mut names = vec![RESULTS.to_owned(), SUMMARY.to_owned()];
    names.extend(listed_by_earlier_summary(dir));
    names.extend(planned.iter().cloned());
    let mut removed = Vec::new();
    for name in names {
        if removed.contains(&name) {
            continue;
        }
        let path = dir.join(&name);
        let is_file = std::fs::symlink_metadata(&path).is_ok_and(|m| !m.is_dir());
        if is_file {
            std::fs::remove_file(&path).map_err(|e| output_error(&path, e))?;
            removed.push(name);
        }
    }
    Ok(removed)
}

/// Writes `summary` as `dir/summary.json` and returns its path.
pub fn write_summary(dir: &Path, summary: &Summary) -> Result<PathBuf, CosimError> {
    let path = dir.join(SUMMARY);
    let json = serde_json::to_string_pretty(summary).map_err(|e| output_error(&path, e))?;
    std::fs::write(&path, json).map_err(|e| output_error(&path, e))?;
    Ok(path)
}

/// Writes a serialized FMU state as `<component>@<time>.fmustate` in `dir` (listed in the
/// summary's files, so the next run in `dir` clears it); returns the path.
pub fn write_snapshot(
    dir: &Path,
    component: &str,
    time: f64,
    bytes: &[u8],
) -> Result<PathBuf, CosimError> {
    let name: String = component
        .chars()
        .map(|c| {
            if c.is_alphanumeric() || c == '_' || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect();
    let path = dir.join(format!("{name}@{}.fmustate", crate::show::number(time)));
    std::fs::write(&path, bytes).map_err(|e| output_error(&path, e))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clears_what_cosim_owns_and_nothing_else() {
        let dir = tempfile::tempdir().expect("tmp");
        let out = dir.path().join("out");
        std::fs::create_dir_all(out.join("sub")).expect("mkdir");
        for name in ["results.csv", "old_plot.png", "notes.txt", "next.png"] {
            std::fs::write(out.join(name), "x").expect("write");
        }
        std::fs::write(dir.path().join("precious.txt"), "x").expect("write");
        std::fs::write(
            out.join(SUMMARY),
            r#"{"files": ["somewhere/else/old_plot.png", "../precious.txt", "sub", "gone.png"]}"#,
        )
        .expect("write");
        let removed = prepare_dir(&out, &["next.png".to_owned()]).expect("cleared");
        assert_eq!(
            removed,
            ["results.csv", "summary.json", "old_plot.png", "next.png"]
        );
        assert!(out.join("notes.txt").exists(), "not cosim's");
        assert!(out.join("sub").is_dir(), "directories stay");
        assert!(
            dir.path().join("precious.txt").exists(),
            "outside the folder"
        );
    }
}
