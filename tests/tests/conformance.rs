//! heli.fmu driven by an independent importer written in C against the official FMI 2.0
//! headers (`tests/c/conformance.c`): call sequence, argument checks, NULL and foreign
//! pointers, FMU state bit-exactness, two instances, reset, Discard and Model Exchange.

use c_fmus::{compile_c, fmi2_headers};
use testbed_tests::model_description;
use testbed_tests::{unpack, workspace_root};

const USED: [&str; 14] = [
    "phi",
    "q",
    "ax",
    "truth.u",
    "truth.r",
    "Omega",
    "delta_lat",
    "delta_lon",
    "trim_speed",
    "turbulence_W20",
    "sensor_noise",
    "seed",
    "P_eng_max",
    "trim.theta",
];

#[test]
fn an_independent_c_importer_finds_heli_fmu_conformant() {
    let fmu = unpack("heli");
    let facts = model_description::parse(&fmu.model_description);
    let exe = fmu.dir.path().join("conformance");
    let source = workspace_root().join("tests/c/conformance.c");
    compile_c(&[&source], &[&fmi2_headers()], &exe, &["-ldl", "-lm"]);
    let resources = format!("file://{}/resources", fmu.dir.path().display());
    let mut cmd = std::process::Command::new(&exe);
    cmd.arg(&fmu.binary).arg(&facts.guid).arg(resources);
    for name in USED {
        let v = facts
            .variable(name)
            .unwrap_or_else(|| panic!("{name} is not in the model description"));
        cmd.arg(format!("{name}={}", v.vr));
    }
    let out = cmd.output().expect("run the conformance program");
    let report = String::from_utf8_lossy(&out.stdout);
    let failed: Vec<&str> = report.lines().filter(|l| l.starts_with("FAIL")).collect();
    assert!(
        out.status.success() && failed.is_empty(),
        "conformance failures (exit {:?}):\n{}\nstderr:\n{}",
        out.status.code(),
        failed.join("\n"),
        String::from_utf8_lossy(&out.stderr)
    );
    let passed = report.lines().filter(|l| l.starts_with("ok")).count();
    assert!(passed > 120, "only {passed} checks ran:\n{report}");
}
