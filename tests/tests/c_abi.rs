//! The C interface of the export layer, checked by C compilers against the official FMI 2.0
//! headers: signature identity at compile time, and every symbol present in heli.fmu.

use std::path::{Path, PathBuf};

use c_fmus::{compile_c, fmi2_headers};
use testbed_tests::{unpack, workspace_root};

/// Generates the C header of the export ABI with cbindgen into `dir`.
fn generate_header(dir: &Path) -> PathBuf {
    let mut config = cbindgen::Config {
        language: cbindgen::Language::C,
        include_guard: Some("FMI2RS_ABI_H".into()),
        usize_is_size_t: true,
        includes: vec!["fmi2FunctionTypes.h".into()],
        ..cbindgen::Config::default()
    };
    let standard_types = [
        "fmi2Component",
        "fmi2FMUstate",
        "fmi2Status",
        "fmi2Type",
        "fmi2StatusKind",
        "fmi2Boolean",
        "fmi2Integer",
        "fmi2Real",
        "fmi2ValueReference",
        "fmi2String",
        "fmi2Byte",
        "fmi2CallbackFunctions",
        "fmi2EventInfo",
        "CallbackFunctions",
        "EventInfoC",
        "LoggerCallback",
    ];
    config.export.exclude = standard_types.iter().map(|s| s.to_string()).collect();
    config.export.include = fmi2_export::abi::FUNCTION_NAMES
        .iter()
        .map(|n| format!("{n}RS"))
        .chain([
            "FMI2RS_CALLBACK_FUNCTIONS_SIZE".into(),
            "FMI2RS_EVENT_INFO_SIZE".into(),
        ])
        .collect();
    // The function table as Rust source (the types cbindgen translates), with the two
    // struct sizes the C side checks.
    let source = dir.join("fmi2rs_abi.rs");
    let sizes = format!(
        "pub const FMI2RS_CALLBACK_FUNCTIONS_SIZE: usize = {};\n\
         pub const FMI2RS_EVENT_INFO_SIZE: usize = {};\n",
        fmi2_export::abi::FMI2RS_CALLBACK_FUNCTIONS_SIZE,
        fmi2_export::abi::FMI2RS_EVENT_INFO_SIZE,
    );
    std::fs::write(
        &source,
        format!("{}{sizes}", fmi2_export::abi::DECLARATIONS),
    )
    .expect("write the declarations");
    let header = dir.join("fmi2rs_abi.h");
    cbindgen::Builder::new()
        .with_src(&source)
        .with_config(config)
        .generate()
        .expect("cbindgen parses the function table")
        .write_to_file(&header);
    header
}

#[test]
fn exported_signatures_equal_the_standard_function_types() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let header = generate_header(dir.path());
    let text = std::fs::read_to_string(&header).expect("read the header");
    for name in fmi2_export::abi::FUNCTION_NAMES {
        assert!(
            text.contains(&format!("{name}RS")),
            "{name}RS missing from the generated header"
        );
    }
    let source = workspace_root().join("tests/c/abi_check.c");
    let headers = fmi2_headers();
    compile_c(
        &[&source],
        &[dir.path(), &headers],
        &dir.path().join("abi_check"),
        &[],
    );
}

#[test]
fn the_check_rejects_a_signature_that_differs() {
    // The same mechanism must fail on a deliberately wrong type: int instead of fmi2Status.
    let dir = tempfile::tempdir().expect("temporary directory");
    let source = dir.path().join("wrong.c");
    std::fs::write(
        &source,
        "#include \"fmi2FunctionTypes.h\"\n\
         typedef int (*wrongRS)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);\n\
         _Static_assert(__builtin_types_compatible_p(wrongRS, fmi2DoStepTYPE *), \"differs\");\n\
         int main(void) { return 0; }\n",
    )
    .expect("write");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let status = std::process::Command::new(cc)
        .arg("-std=c11")
        .arg("-I")
        .arg(fmi2_headers())
        .arg(&source)
        .arg("-o")
        .arg(dir.path().join("wrong"))
        .output()
        .expect("run the C compiler");
    assert!(
        !status.status.success(),
        "a wrong signature must not compile"
    );
}

#[test]
fn heli_fmu_exports_all_44_functions_and_nothing_else_named_fmi2() {
    let fmu = unpack("heli");
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&fmu.binary)
        .output()
        .expect("run nm");
    let symbols: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().last().map(str::to_owned))
        .filter(|s| s.starts_with("fmi2"))
        .collect();
    let mut expected: Vec<String> = fmi2_export::abi::FUNCTION_NAMES
        .iter()
        .map(|s| s.to_string())
        .collect();
    let mut found = symbols.clone();
    expected.sort();
    found.sort();
    assert_eq!(found, expected);
}
