//! The estimator's OLS centre selection against sysidentpy's FROLS (Householder-based error
//! reduction ratio, sysidentpy 0.9.0) on the same candidate matrix from a real window: both
//! must choose the same regressors in the same order.

use evaluation::estimation::{frols_problem, write_matrix, write_values};
use fmu_estimator::ols::{OlsWorkspace, Stop};
use testbed_tests::venv_python;

/// Regressors compared (the adaptive mode's networks have up to about this many).
const TERMS: usize = 20;

#[test]
fn ols_and_sysidentpy_frols_choose_the_same_regressors() {
    let (matrix, rows, columns, target) = frols_problem().expect("the problem");
    let mut ws = OlsWorkspace::new(rows, columns);
    let stop = Stop {
        goal: 0.0,
        max_regressors: TERMS,
        collinearity: 1e-10,
    };
    ws.select(&matrix, rows, columns, 0, &target, stop, None)
        .expect("a selection");
    let ours = ws.chosen().to_vec();
    assert_eq!(ours.len(), TERMS);

    let dir = tempfile::tempdir().expect("temporary directory");
    let (m, t) = (dir.path().join("psi.bin"), dir.path().join("y.bin"));
    write_matrix(&m, &matrix, rows, columns).expect("write");
    write_values(&t, &target).expect("write");
    let script = evaluation::paths::python_tool("frols_select.py");
    let out = std::process::Command::new(venv_python())
        .arg(script)
        .arg(&m)
        .arg(&t)
        .arg(TERMS.to_string())
        .arg("1")
        .output()
        .expect("run sysidentpy");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let theirs: Vec<usize> = json["chosen"]
        .as_array()
        .expect("chosen")
        .iter()
        .map(|v| v.as_u64().expect("an index") as usize)
        .collect();
    assert_eq!(
        ours, theirs,
        "regressors chosen, in order ({rows} x {columns} candidates)"
    );
}
