//! Order statistics the benchmark binaries report.

/// The median of `v` (the upper one of an even count).
pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The `p`-quantile (0 to 1) of an ascending `sorted`, nearest rank.
pub fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

/// Writes a benchmark's figures to `target/bench/<name>.json` and says where.
pub fn write_report(name: &str, report: &serde_json::Value) -> Result<(), crate::EvalError> {
    let dir = crate::paths::workspace_root().join("target/bench");
    std::fs::create_dir_all(&dir).map_err(|e| crate::EvalError::file(&dir, e))?;
    let path = dir.join(format!("{name}.json"));
    let text =
        serde_json::to_string_pretty(report).map_err(|e| crate::EvalError::file(&path, e))?;
    std::fs::write(&path, text).map_err(|e| crate::EvalError::file(&path, e))?;
    println!("wrote {}", path.display());
    Ok(())
}
