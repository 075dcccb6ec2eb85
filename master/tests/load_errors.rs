//! Every way an FMU, a system description or a scenario can be unusable, provoked one at a
//! time from a valid original, and the message the user gets: through the library
//! (`Fmu::open`, `ResolvedSystem::load`, `Scenario::parse`, `Simulation::prepare`) and, for a
//! representative subset, through the `cosim` command line (exit code and stderr).
//!
//! Each family starts with a test that its unmodified original is accepted, so that every
//! refusal below is caused by the one change the test makes.

mod support;

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::Output;
use std::sync::OnceLock;

use master::engine::{RunOptions, Simulation};
use master::error::{CosimError, EXIT_INVALID_INPUT, EXIT_USAGE};
use master::fmu::description::DescriptionError;
use master::fmu::import::LoadError;
use master::fmu::{Fmu, FmuError};
use master::scenario::{Scenario, ScenarioError};
use master::ssp::SspError;
use master::system::ResolvedSystem;
use support::{cosim, fmu_dir, heli_fmu, heli_ssp, p};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

// ---------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------

/// The entries of heli.fmu (read once).
fn heli_entries() -> &'static [(String, Vec<u8>)] {
    static ENTRIES: OnceLock<Vec<(String, Vec<u8>)>> = OnceLock::new();
    ENTRIES.get_or_init(|| {
        let mut zip = zip::ZipArchive::new(std::fs::File::open(heli_fmu()).expect("heli.fmu"))
            .expect("heli.fmu is a zip archive");
        (0..zip.len())
            .map(|i| {
                let mut f = zip.by_index(i).expect("entry");
                let mut bytes = Vec::new();
                f.read_to_end(&mut bytes).expect("read entry");
                (f.name().expect("entry name").into_owned(), bytes)
            })
            .collect()
    })
}

/// heli's modelDescription.xml.
fn heli_md() -> String {
    let (_, bytes) = heli_entries()
        .iter()
        .find(|(n, _)| n == "modelDescription.xml")
        .expect("heli.fmu has a modelDescription.xml");
    String::from_utf8(bytes.clone()).expect("UTF-8")
}

/// Writes a zip archive of `entries` (names ending in `/` are directories).
fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) {
    let mut zip = ZipWriter::new(std::fs::File::create(path).expect("create archive"));
    let options = SimpleFileOptions::default().compression_method(CompressionMethod::Stored);
    for (name, bytes) in entries {
        if name.ends_with('/') {
            zip.add_directory(name.as_str(), options)
                .expect("directory");
        } else {
            zip.start_file(name.as_str(), options).expect("entry");
            zip.write_all(bytes).expect("write entry");
        }
    }
    zip.finish().expect("finish archive");
}

/// heli.fmu repackaged into `dir/name` after `change` edits its entries.
fn repack_heli(
    dir: &Path,
    name: &str,
    change: impl FnOnce(&mut Vec<(String, Vec<u8>)>),
) -> PathBuf {
    let mut entries = heli_entries().to_vec();
    change(&mut entries);
    let path = dir.join(name);
    write_zip(&path, &entries);
    path
}

/// heli.fmu repackaged with its model description replaced by `md`.
fn heli_with_md(dir: &Path, name: &str, md: &str) -> PathBuf {
    repack_heli(dir, name, |entries| {
        for (n, bytes) in entries.iter_mut() {
            if n == "modelDescription.xml" {
                *bytes = md.as_bytes().to_vec();
            }
        }
    })
}

/// The 1-based line of the first occurrence of `needle` in `text`.
fn line_of(text: &str, needle: &str) -> usize {
    let at = text
        .find(needle)
        .unwrap_or_else(|| panic!("{needle:?} not in the text"));
    text[..at].matches('\n').count() + 1
}

/// `text` with the one occurrence of `from` replaced (panics if it is not there exactly once,
/// so a test cannot silently stop changing anything).
fn replace_once(text: &str, from: &str, to: &str) -> String {
    assert_eq!(text.matches(from).count(), 1, "{from:?} must occur once");
    text.replacen(from, to, 1)
}

fn open_err(path: &Path) -> FmuError {
    Fmu::open(path).expect_err("the FMU must be refused")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Asserts that cosim exited with `code` and said each of `needles` on stderr.
fn assert_cli(out: &Output, code: u8, needles: &[&str]) {
    let err = stderr(out);
    assert_eq!(
        out.status.code(),
        Some(i32::from(code)),
        "exit code; stdout:\n{}\nstderr:\n{err}",
        String::from_utf8_lossy(&out.stdout)
    );
    for n in needles {
        assert!(err.contains(n), "stderr lacks {n:?}:\n{err}");
    }
}

/// faulty_source.fmu (built once per test binary) and its variant without fmi2DoStep.
fn faulty_fmus() -> &'static (PathBuf, PathBuf) {
    static FMUS: OnceLock<(PathBuf, PathBuf)> = OnceLock::new();
    FMUS.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("load_errors");
        let good = c_fmus::faulty_source::build(&dir);
        let no_step = c_fmus::faulty_source::build_with(
            &dir,
            "no_do_step.fmu",
            &[c_fmus::faulty_source::WITHOUT_DO_STEP],
        );
        (good, no_step)
    })
}

// ---------------------------------------------------------------------------------------
// 1. FMUs
// ---------------------------------------------------------------------------------------

#[test]
fn fmu_the_originals_open_and_instantiate() {
    let fmu = Fmu::open(&heli_fmu()).expect("heli.fmu opens");
    fmu.instantiate("heli", false).expect("heli instantiates");
    let dir = tempfile::tempdir().expect("tmp");
    let repacked = heli_with_md(dir.path(), "same.fmu", &heli_md());
    let fmu = Fmu::open(&repacked).expect("repackaged unchanged, heli.fmu still opens");
    fmu.instantiate("heli", false)
        .expect("and instantiates (the repackaging itself breaks nothing)");
    let faulty = Fmu::open(&faulty_fmus().0).expect("faulty_source.fmu opens");
    faulty
        .instantiate("sensor", false)
        .expect("faulty_source instantiates");
}

#[test]
fn fmu_file_missing() {
    let path = Path::new("/nonexistent/dir/heli.fmu");
    let e = open_err(path);
    assert!(matches!(e, FmuError::NotFound(_)), "{e:?}");
    assert_eq!(e.to_string(), "/nonexistent/dir/heli.fmu: no such FMU file");
    assert!(matches!(Fmu::describe(path), Err(FmuError::NotFound(_))));
}

#[test]
fn fmu_not_a_zip() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("x.fmu");
    std::fs::write(&path, "this is a text file, not an archive\n").expect("write");
    let e = open_err(&path);
    assert!(matches!(e, FmuError::NotAZip { .. }), "{e:?}");
    let m = e.to_string();
    assert!(
        m.starts_with(&format!(
            "{}: not an FMU (not a zip archive",
            path.display()
        )),
        "{m}"
    );
}

#[test]
fn fmu_truncated_archive_is_not_a_zip() {
    let dir = tempfile::tempdir().expect("tmp");
    let bytes = std::fs::read(heli_fmu()).expect("heli.fmu");
    let path = dir.path().join("cut.fmu");
    std::fs::write(&path, &bytes[..bytes.len() / 2]).expect("write");
    let e = open_err(&path);
    assert!(matches!(e, FmuError::NotAZip { .. }), "{e:?}");
    assert!(e.to_string().contains("not a zip archive"), "{e}");
}

#[test]
fn fmu_entry_escaping_the_archive_cannot_be_unpacked() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = repack_heli(dir.path(), "evil.fmu", |entries| {
        entries.push(("../../outside.txt".into(), b"escape".to_vec()));
    });
    let e = open_err(&path);
    assert!(matches!(e, FmuError::Unpack { .. }), "{e:?}");
    assert!(
        e.to_string()
            .starts_with(&format!("{}: cannot unpack:", path.display())),
        "{e}"
    );
}

#[test]
fn fmu_without_model_description() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = repack_heli(dir.path(), "nomd.fmu", |entries| {
        entries.retain(|(n, _)| n != "modelDescription.xml");
    });
    let e = open_err(&path);
    assert!(matches!(e, FmuError::NoModelDescription(_)), "{e:?}");
    assert_eq!(
        e.to_string(),
        format!(
            "{}: the archive has no modelDescription.xml at its root",
            path.display()
        )
    );
}

#[test]
fn fmu_truncated_model_description_names_the_line() {
    let dir = tempfile::tempdir().expect("tmp");
    let md = heli_md();
    // Cut after the 20th complete variable: the file ends inside <ModelVariables>.
    let mut at = 0;
    for _ in 0..20 {
        at += md[at..].find("</ScalarVariable>").expect("variable") + "</ScalarVariable>".len();
    }
    let cut = &md[..at];
    let last_line = cut.matches('\n').count() + 1;
    let opened = line_of(&md, "<ModelVariables>");
    let path = heli_with_md(dir.path(), "cut.fmu", cut);
    let e = open_err(&path);
    match &e {
        FmuError::InvalidDescription {
            source: DescriptionError::Xml { line, message },
            ..
        } => {
            assert_eq!(*line, last_line, "{e}");
            assert!(
                message.contains("ModelVariables")
                    && message.contains(&format!("opened at line {opened}")),
                "{e}"
            );
        }
        other => panic!("expected an XML error, got {other:?}"),
    }
    let m = e.to_string();
    assert!(
        m.starts_with(&format!(
            "{}: modelDescription.xml line {last_line}:",
            path.display()
        )),
        "{m}"
    );
    // Cut inside a start tag: the line of that tag is named.
    let tag = md
        .find("<ScalarVariable name=\"delta_ped\"")
        .expect("delta_ped");
    let cut = &md[..tag + 30];
    let path = heli_with_md(dir.path(), "cut_tag.fmu", cut);
    match open_err(&path) {
        FmuError::InvalidDescription {
            source: DescriptionError::Xml { line, .. },
            ..
        } => assert_eq!(line, line_of(&md, "<ScalarVariable name=\"delta_ped\"")),
        other => panic!("expected an XML error, got {other:?}"),
    }
}

#[test]
fn fmu_unusable_variable_is_a_content_error_with_its_line() {
    let dir = tempfile::tempdir().expect("tmp");
    let md = heli_md();
    let bad = replace_once(
        &md,
        "name=\"delta_lat\" valueReference=\"2\"",
        "name=\"delta_lat\" valueReference=\"two\"",
    );
    let path = heli_with_md(dir.path(), "vr.fmu", &bad);
    let e = open_err(&path);
    assert!(
        matches!(
            &e,
            FmuError::InvalidDescription {
                source: DescriptionError::Content { .. },
                ..
            }
        ),
        "{e:?}"
    );
    let line = line_of(&md, "name=\"delta_lat\" valueReference");
    assert!(
        e.to_string().contains(&format!(
            "line {line}: variable delta_lat has no valid valueReference"
        )),
        "{e}"
    );
}

#[test]
fn fmu_version_1_0_is_refused() {
    let dir = tempfile::tempdir().expect("tmp");
    let md = replace_once(&heli_md(), "fmiVersion=\"2.0\"", "fmiVersion=\"1.0\"");
    let path = heli_with_md(dir.path(), "v1.fmu", &md);
    let e = open_err(&path);
    assert!(
        matches!(&e, FmuError::UnsupportedVersion { version, .. } if version == "1.0"),
        "{e:?}"
    );
    assert_eq!(
        e.to_string(),
        format!(
            "{}: fmiVersion \"1.0\" is not supported (only FMI 2.0)",
            path.display()
        )
    );
}

#[test]
fn fmu_without_co_simulation_is_refused() {
    let dir = tempfile::tempdir().expect("tmp");
    let md = heli_md();
    let start = md.find("<CoSimulation").expect("CoSimulation");
    let end = start + md[start..].find("/>").expect("end of CoSimulation") + 2;
    let me_only = format!("{}{}", &md[..start], &md[end..]);
    assert!(me_only.contains("<ModelExchange"));
    let path = heli_with_md(dir.path(), "me.fmu", &me_only);
    let e = open_err(&path);
    assert!(matches!(e, FmuError::NoCoSimulation(_)), "{e:?}");
    assert_eq!(
        e.to_string(),
        format!(
            "{}: the FMU does not support Co-Simulation (no <CoSimulation> element)",
            path.display()
        )
    );
}

#[test]
fn fmu_without_linux64_binary_lists_what_it_has() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = repack_heli(dir.path(), "win.fmu", |entries| {
        for (n, _) in entries.iter_mut() {
            if n == "binaries/linux64/heli.so" {
                *n = "binaries/win64/heli.dll".into();
            }
        }
    });
    let e = open_err(&path);
    match &e {
        FmuError::NoBinary {
            expected,
            available,
            ..
        } => {
            assert_eq!(expected, "binaries/linux64/heli.so");
            assert_eq!(available, "win64/heli.dll");
        }
        other => panic!("expected NoBinary, got {other:?}"),
    }
    assert_eq!(
        e.to_string(),
        format!(
            "{}: no binary for linux64 (binaries/linux64/heli.so); the FMU has: win64/heli.dll",
            path.display()
        )
    );
    // No binaries at all.
    let path = repack_heli(dir.path(), "src.fmu", |entries| {
        entries.retain(|(n, _)| !n.starts_with("binaries/"));
    });
    assert!(
        open_err(&path)
            .to_string()
            .contains("the FMU has: no binaries at all"),
    );
}

#[test]
fn fmu_binary_that_does_not_load() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = repack_heli(dir.path(), "garbage.fmu", |entries| {
        for (n, bytes) in entries.iter_mut() {
            if n == "binaries/linux64/heli.so" {
                *bytes = b"not an ELF shared object".to_vec();
            }
        }
    });
    let e = open_err(&path);
    assert!(matches!(e, FmuError::Load(LoadError::Open { .. })), "{e:?}");
    assert!(
        e.to_string().starts_with("cannot load ") && e.to_string().contains("heli.so"),
        "{e}"
    );
}

#[test]
fn fmu_binary_missing_a_symbol() {
    // faulty_source compiled without fmi2DoStep.
    let e = open_err(&faulty_fmus().1);
    match &e {
        FmuError::Load(LoadError::MissingSymbol { symbol, path }) => {
            assert_eq!(symbol, "fmi2DoStep");
            // Named inside the FMU (the unpacked copy is gone when the user reads it).
            let shown = format!(
                "{}!binaries/linux64/faulty_source.so",
                faulty_fmus().1.display()
            );
            assert_eq!(path.display().to_string(), shown, "{e}");
        }
        other => panic!("expected MissingSymbol, got {other:?}"),
    }
    assert!(
        e.to_string().contains(
            "does not export fmi2DoStep (every FMI 2.0 Co-Simulation function is required)"
        ),
        "{e}"
    );
    // A tiny library exporting only the two version functions: the first missing one of the
    // 34 Co-Simulation functions is named.
    let dir = tempfile::tempdir().expect("tmp");
    let c = dir.path().join("tiny.c");
    std::fs::write(
        &c,
        "__attribute__((visibility(\"default\"))) const char *fmi2GetTypesPlatform(void) { return \"default\"; }\n\
         __attribute__((visibility(\"default\"))) const char *fmi2GetVersion(void) { return \"2.0\"; }\n",
    )
    .expect("write C");
    let so = dir.path().join("tiny.so");
    c_fmus::compile_shared_library(&[&c], &[], &so, &[]);
    let md = c_fmus::faulty_source::model_description();
    let path = dir.path().join("tiny.fmu");
    c_fmus::write_fmu(
        &path,
        md.as_bytes(),
        "faulty_source",
        &std::fs::read(&so).expect("so"),
    )
    .expect("write FMU");
    match open_err(&path) {
        FmuError::Load(LoadError::MissingSymbol { symbol, .. }) => {
            assert_eq!(symbol, "fmi2SetDebugLogging")
        }
        other => panic!("expected MissingSymbol, got {other:?}"),
    }
}

#[test]
fn fmu_rejected_guid_reports_what_the_fmu_logged() {
    let dir = tempfile::tempdir().expect("tmp");
    let md = heli_md();
    let guid = master::fmu::description::ModelDescription::parse(&md)
        .expect("heli's description")
        .guid;
    let changed = replace_once(
        &md,
        &format!("guid=\"{guid}\""),
        "guid=\"{00000000-0000-0000-0000-000000000000}\"",
    );
    let path = heli_with_md(dir.path(), "guid.fmu", &changed);
    let fmu = Fmu::open(&path).expect("the archive itself is fine");
    let e = fmu
        .instantiate("heli", false)
        .expect_err("heli refuses a foreign GUID");
    match &e {
        FmuError::Instantiate {
            instance, messages, ..
        } => {
            assert_eq!(instance, "heli");
            assert!(
                messages.iter().any(|m| m.contains("GUID")
                    && m.contains("{00000000-0000-0000-0000-000000000000}")
                    && m.contains(&guid)),
                "{messages:?}"
            );
        }
        other => panic!("expected Instantiate, got {other:?}"),
    }
    let m = e.to_string();
    assert!(
        m.starts_with(&format!(
            "{}: fmi2Instantiate of \"heli\" failed: ",
            path.display()
        )) && m.contains("GUID"),
        "{m}"
    );
    // The same through instantiate_with_guid on the original.
    let original = Fmu::open(&heli_fmu()).expect("heli.fmu");
    let e = original
        .instantiate_with_guid("heli", "{wrong}")
        .expect_err("refused");
    assert!(e.to_string().contains("GUID"), "{e}");
}

// ---------------------------------------------------------------------------------------
// 2. Systems
// ---------------------------------------------------------------------------------------

/// A valid system: heli with two system connectors. Each test changes one thing.
const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="base">
  <ssd:System name="root">
    <ssd:Connectors>
      <ssd:Connector name="lat_cmd" kind="input"><ssc:Real/></ssd:Connector>
      <ssd:Connector name="roll" kind="output"><ssc:Real/></ssd:Connector>
    </ssd:Connectors>
    <ssd:Elements>
      <ssd:Component name="heli" source="heli.fmu">
        <ssd:Connectors>
          <ssd:Connector name="delta_lat" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="delta_lon" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="phi" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="theta" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
            <ssv:Parameter name="trim_speed"><ssv:Real value="0"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startConnector="lat_cmd" endElement="heli" endConnector="delta_lat"/>
      <ssd:Connection startElement="heli" startConnector="phi" endConnector="roll"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>
"#;

/// The sensor component of faulty_source.fmu, to insert before `</ssd:Elements>`.
const SENSOR: &str = r#"      <ssd:Component name="sensor" source="faulty_source.fmu">
        <ssd:Connectors>
          <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="failed" kind="output"><ssc:Boolean/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
"#;

/// Writes `text` as `dir/SystemStructure.ssd`.
fn write_ssd(dir: &Path, text: &str) -> PathBuf {
    let path = dir.join("SystemStructure.ssd");
    std::fs::write(&path, text).expect("write SSD");
    path
}

/// Loads `text` with heli.fmu and faulty_source.fmu found through the search path.
fn load(text: &str) -> Result<ResolvedSystem, CosimError> {
    let dir = tempfile::tempdir().expect("tmp");
    let path = write_ssd(dir.path(), text);
    let search = [
        fmu_dir(),
        faulty_fmus().0.parent().expect("faulty dir").to_path_buf(),
    ];
    ResolvedSystem::load(&path, &search)
}

/// The message of an `Invalid` refusal of `text`.
fn invalid(text: &str) -> String {
    match load(text) {
        Err(CosimError::Invalid(m)) => m,
        Err(other) => panic!("expected an Invalid error, got {other:?}"),
        Ok(_) => panic!("the system was accepted"),
    }
}

fn with_sensor(text: &str) -> String {
    replace_once(
        text,
        "    </ssd:Elements>",
        &format!("{SENSOR}    </ssd:Elements>"),
    )
}

/// A connection line added to the base.
fn with_connection(text: &str, connection: &str) -> String {
    replace_once(
        text,
        "    </ssd:Connections>",
        &format!("      {connection}\n    </ssd:Connections>"),
    )
}

#[test]
fn system_the_original_loads() {
    let s = load(SSD).expect("the base system loads");
    assert_eq!(s.components.len(), 1);
    assert_eq!(s.links.len(), 2);
    let s = load(&with_sensor(SSD)).expect("with the sensor too");
    assert_eq!(s.components.len(), 2);
    let s = load(&with_connection(
        &with_sensor(SSD),
        r#"<ssd:Connection startElement="sensor" startConnector="y" endElement="heli" endConnector="delta_lon"/>"#,
    ))
    .expect("and a sensor connection");
    assert_eq!(s.links.len(), 3);
}

#[test]
fn system_connection_to_unknown_component() {
    let text = replace_once(SSD, "endElement=\"heli\"", "endElement=\"rotor\"");
    let m = invalid(&text);
    let line = line_of(&text, "endElement=\"rotor\"");
    assert!(
        m.ends_with(&format!(
            "connection at line {line}: no component rotor in the system (components: heli)"
        )),
        "{m}"
    );
}

#[test]
fn system_connection_to_unknown_variable() {
    let text = replace_once(
        SSD,
        "endElement=\"heli\" endConnector=\"delta_lat\"",
        "endElement=\"heli\" endConnector=\"delta_latt\"",
    );
    let m = invalid(&text);
    assert!(
        m.contains("component heli has no variable delta_latt"),
        "{m}"
    );
    // A system connector that does not exist.
    let text = replace_once(SSD, "endConnector=\"roll\"", "endConnector=\"rol\"");
    let m = invalid(&text);
    assert!(
        m.contains("the system has no connector rol (system connectors: lat_cmd, roll)"),
        "{m}"
    );
    // A variable that exists but is not declared among the component's connectors.
    let text = replace_once(SSD, "startConnector=\"phi\"", "startConnector=\"psi\"");
    let m = invalid(&text);
    assert!(
        m.contains("heli.psi is not declared among heli's connectors"),
        "{m}"
    );
    // A declared component connector that is no variable of the FMU.
    let text = replace_once(
        SSD,
        "<ssd:Connector name=\"theta\" kind=\"output\">",
        "<ssd:Connector name=\"thetta\" kind=\"output\">",
    );
    let m = invalid(&text);
    let line = line_of(&text, "name=\"thetta\"");
    assert!(
        m.contains(&format!(
            "component heli (line {line}): connector thetta is not a variable of"
        )),
        "{m}"
    );
}

#[test]
fn system_type_mismatches() {
    // A Boolean output into a Real input.
    let text = with_connection(
        &with_sensor(SSD),
        r#"<ssd:Connection startElement="sensor" startConnector="failed" endElement="heli" endConnector="delta_lon"/>"#,
    );
    let m = invalid(&text);
    let line = line_of(&text, "startConnector=\"failed\"");
    assert!(
        m.ends_with(&format!(
            "connection at line {line}: sensor.failed is Boolean but heli.delta_lon is Real"
        )),
        "{m}"
    );
    // A Real output into a system connector declared Boolean.
    let text = replace_once(
        SSD,
        "<ssd:Connector name=\"roll\" kind=\"output\"><ssc:Real/>",
        "<ssd:Connector name=\"roll\" kind=\"output\"><ssc:Boolean/>",
    );
    let m = invalid(&text);
    assert!(m.contains("heli.phi is Real but roll is Boolean"), "{m}");
    // A component connector declared Integer on a Real variable.
    let text = replace_once(
        SSD,
        "<ssd:Connector name=\"delta_lat\" kind=\"input\"><ssc:Real/>",
        "<ssd:Connector name=\"delta_lat\" kind=\"input\"><ssc:Integer/>",
    );
    let m = invalid(&text);
    let line = line_of(&text, "<ssc:Integer/>");
    assert!(
        m.contains(&format!(
            "component heli (line {line}): connector delta_lat is declared Integer but the FMU variable is Real"
        )),
        "{m}"
    );
}

#[test]
fn system_declared_causality_must_match() {
    let text = replace_once(
        SSD,
        "<ssd:Connector name=\"theta\" kind=\"output\">",
        "<ssd:Connector name=\"theta\" kind=\"input\">",
    );
    let m = invalid(&text);
    assert!(
        m.contains("connector theta is declared input but the FMU variable has causality output"),
        "{m}"
    );
}

#[test]
fn system_input_fed_twice() {
    let text = with_connection(
        SSD,
        r#"<ssd:Connection startConnector="lat_cmd" endElement="heli" endConnector="delta_lat"/>"#,
    );
    let first = line_of(&text, "endConnector=\"delta_lat\"");
    let m = invalid(&text);
    assert!(
        m.contains(&format!(
            "heli.delta_lat is already fed by the connection at line {first}"
        )),
        "{m}"
    );
    // Fed by a component and by the system.
    let text = with_connection(
        &with_sensor(SSD),
        r#"<ssd:Connection startElement="sensor" startConnector="y" endElement="heli" endConnector="delta_lat"/>"#,
    );
    assert!(invalid(&text).contains("heli.delta_lat is already fed"));
}

#[test]
fn system_output_as_an_end_and_input_as_a_start() {
    let text = with_connection(
        SSD,
        r#"<ssd:Connection startConnector="lat_cmd" endElement="heli" endConnector="theta"/>"#,
    );
    let m = invalid(&text);
    assert!(
        m.contains(
            "heli.theta cannot end a connection (it must be a component input or a system output)"
        ),
        "{m}"
    );
    let text = with_connection(
        SSD,
        r#"<ssd:Connection startElement="heli" startConnector="delta_lon" endConnector="roll"/>"#,
    );
    let m = invalid(&text);
    assert!(
        m.contains("heli.delta_lon cannot start a connection (it must be a component output or a system input)"),
        "{m}"
    );
    // A system output cannot feed anything.
    let text = with_connection(
        SSD,
        r#"<ssd:Connection startConnector="roll" endElement="heli" endConnector="delta_lon"/>"#,
    );
    assert!(invalid(&text).contains("roll cannot start a connection"));
}

#[test]
fn system_fmu_not_found() {
    let text = replace_once(SSD, "source=\"heli.fmu\"", "source=\"resources/hely.fmu\"");
    let line = line_of(&text, "source=\"resources/hely.fmu\"");
    let m = invalid(&text);
    assert!(
        m.contains(&format!(
            "component heli (line {line}): FMU \"resources/hely.fmu\" not found beside the system nor in {}",
            fmu_dir().display()
        )),
        "{m}"
    );
    // Without search directories, it is sought only beside the system.
    let dir = tempfile::tempdir().expect("tmp");
    let path = write_ssd(dir.path(), SSD);
    match ResolvedSystem::load(&path, &[]) {
        Err(CosimError::Invalid(m)) => {
            assert!(
                m.ends_with("FMU \"heli.fmu\" not found beside the system"),
                "{m}"
            )
        }
        other => panic!("expected Invalid, got {other:?}"),
    }
}

#[test]
fn system_fmu_errors_pass_through() {
    let dir = tempfile::tempdir().expect("tmp");
    std::fs::write(dir.path().join("heli.fmu"), "text").expect("write");
    let path = write_ssd(dir.path(), SSD);
    match ResolvedSystem::load(&path, &[]) {
        Err(e @ CosimError::Fmu(FmuError::NotAZip { .. })) => {
            assert_eq!(e.exit_code(), EXIT_INVALID_INPUT)
        }
        other => panic!("expected an FMU error, got {other:?}"),
    }
}

#[test]
fn system_parameter_bindings_are_checked() {
    let text = replace_once(SSD, "name=\"trim_speed\"", "name=\"trim_sped\"");
    let m = invalid(&text);
    assert!(m.contains("heli has no variable trim_sped"), "{m}");
    let text = replace_once(SSD, "name=\"trim_speed\"", "name=\"phi\"");
    let m = invalid(&text);
    assert!(
        m.contains("heli.phi has causality output; only parameters and inputs"),
        "{m}"
    );
    let text = replace_once(SSD, "<ssv:Real value=\"0\"/>", "<ssv:Real value=\"fast\"/>");
    match load(&text) {
        Err(CosimError::Ssp(e @ SspError::Xml { .. })) => {
            assert!(
                e.to_string()
                    .contains("parameter trim_speed: \"fast\" is not a valid Real"),
                "{e}"
            )
        }
        other => panic!("expected an SSP error, got {other:?}"),
    }
    // A well-formed value of the wrong type for the variable (seed is an Integer).
    let text = replace_once(SSD, "name=\"trim_speed\"", "name=\"seed\"");
    let text = replace_once(
        &text,
        "<ssv:Real value=\"0\"/>",
        "<ssv:Real value=\"1.5\"/>",
    );
    let m = invalid(&text);
    assert!(
        m.contains("heli.seed: 1.5 is not a value for an Integer variable"),
        "{m}"
    );
}

fn ssp_err(text: &str) -> SspError {
    match load(text) {
        Err(CosimError::Ssp(e)) => e,
        other => panic!("expected an SSP error, got {other:?}"),
    }
}

#[test]
fn system_malformed_xml_names_the_line() {
    let text = replace_once(
        SSD,
        "<ssd:Connector name=\"delta_lon\" kind=\"input\"><ssc:Real/></ssd:Connector>",
        "<ssd:Connector name=\"delta_lon\" kind=\"input\"><ssc:Real/></ssd:Connectr>",
    );
    let line = line_of(&text, "</ssd:Connectr>");
    match ssp_err(&text) {
        SspError::Xml { line: l, file, .. } => {
            assert_eq!(l, line);
            assert!(file.ends_with("SystemStructure.ssd"), "{file}");
        }
        other => panic!("expected an XML error, got {other:?}"),
    }
    // Truncated: the end of the file, and where the open element started.
    let cut = &SSD[..SSD.find("<ssd:Connections>").expect("connections")];
    match ssp_err(cut) {
        e @ SspError::Xml { .. } => {
            let m = e.to_string();
            assert!(
                m.contains(&format!("line {}:", cut.matches('\n').count() + 1))
                    && m.contains("ends inside <System>"),
                "{m}"
            );
        }
        other => panic!("expected an XML error, got {other:?}"),
    }
    // An unknown connector kind.
    let text = replace_once(
        SSD,
        "name=\"theta\" kind=\"output\"",
        "name=\"theta\" kind=\"outptu\"",
    );
    let e = ssp_err(&text);
    assert!(
        e.to_string().contains(&format!(
            "line {}: connector theta: kind \"outptu\" is not one of",
            line_of(&text, "outptu")
        )),
        "{e}"
    );
}

#[test]
fn system_ssp_version_2_is_refused() {
    let text = replace_once(
        SSD,
        "version=\"1.0\" name=\"base\"",
        "version=\"2.0\" name=\"base\"",
    );
    let e = ssp_err(&text);
    let m = e.to_string();
    assert!(matches!(e, SspError::Xml { line: 2, .. }), "{m}");
    assert!(
        m.contains("SSP version \"2.0\" is not supported (only \"1.0\")"),
        "{m}"
    );
}

#[test]
fn system_structure_errors() {
    let text = replace_once(
        SSD,
        "<ssd:Component name=\"heli\" source=\"heli.fmu\">",
        "<ssd:Component name=\"heli\">",
    );
    assert!(
        ssp_err(&text)
            .to_string()
            .contains("component heli has no source")
    );
    let text = with_sensor(SSD).replace("name=\"sensor\"", "name=\"heli\"");
    assert!(
        ssp_err(&text)
            .to_string()
            .contains("two components are called heli")
    );
    let text = replace_once(
        SSD,
        "ssd:SystemStructureDescription xmlns",
        "ssd:SystemStructure xmlns",
    )
    .replace(
        "</ssd:SystemStructureDescription>",
        "</ssd:SystemStructure>",
    );
    assert!(
        ssp_err(&text)
            .to_string()
            .contains("the root element is <SystemStructure>")
    );
}

#[test]
fn system_file_errors() {
    match ResolvedSystem::load(Path::new("/nonexistent/system.ssp"), &[]) {
        Err(CosimError::Ssp(e @ SspError::NotFound(_))) => {
            assert_eq!(
                e.to_string(),
                "/nonexistent/system.ssp: no such system file"
            )
        }
        other => panic!("expected NotFound, got {other:?}"),
    }
    let dir = tempfile::tempdir().expect("tmp");
    // A corrupt .ssp: the first half of heli.ssp, and a text file.
    let bytes = std::fs::read(heli_ssp()).expect("heli.ssp");
    let cut = dir.path().join("cut.ssp");
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).expect("write");
    let text = dir.path().join("text.ssp");
    std::fs::write(&text, SSD).expect("write");
    for path in [&cut, &text] {
        match ResolvedSystem::load(path, &[]) {
            Err(CosimError::Ssp(e @ SspError::NotAZip { .. })) => assert!(
                e.to_string()
                    .starts_with(&format!("{}: not an SSP archive (", path.display())),
                "{e}"
            ),
            other => panic!("expected NotAZip, got {other:?}"),
        }
    }
    // An archive without SystemStructure.ssd.
    let empty = dir.path().join("empty.ssp");
    write_zip(&empty, &[("resources/readme.txt".into(), b"x".to_vec())]);
    match ResolvedSystem::load(&empty, &[]) {
        Err(CosimError::Ssp(e @ SspError::NoSsd(_))) => assert!(
            e.to_string()
                .ends_with("the archive has no SystemStructure.ssd at its root"),
            "{e}"
        ),
        other => panic!("expected NoSsd, got {other:?}"),
    }
    // An archive whose SSD is malformed names the file inside the archive.
    let bad = dir.path().join("bad.ssp");
    write_zip(
        &bad,
        &[(
            "SystemStructure.ssd".into(),
            SSD.replace("</ssd:Elements>", "</ssd:Element>")
                .into_bytes(),
        )],
    );
    match ResolvedSystem::load(&bad, &[]) {
        Err(CosimError::Ssp(SspError::Xml { file, line, .. })) => {
            assert_eq!(file, format!("{}!SystemStructure.ssd", bad.display()));
            assert_eq!(line, line_of(SSD, "</ssd:Elements>"));
        }
        other => panic!("expected an XML error, got {other:?}"),
    }
}

// ---------------------------------------------------------------------------------------
// 3. Scenarios
// ---------------------------------------------------------------------------------------

/// A valid scenario for heli.ssp using every section; each test changes one thing.
const SCENARIO: &str = r#"
description = "every section"
[experiment]
start = 0.0
stop = 1.0
step = 0.02
algorithm = "jacobi"
[parameters]
"heli.trim_speed" = 0.0
"heli.seed" = 3
[[signal]]
target = "delta_lon"
kind = "3211"
amplitude = 0.002
unit_time = 0.1
start = 0.1
[[signal]]
target = "heli.eff_lat"
kind = "step"
start = 0.5
value = 0.8
[[signal]]
target = "delta_lat"
kind = "constant"
value = 0.001
[[fault]]
target = "heli.fault_engine_power"
time = 0.5
value = 0.9
[record]
add = ["heli.truth.q"]
[[plot]]
title = "Pitch"
signals = ["heli.q", "heli.truth.q", "delta_lon"]
"#;

fn parse_err(text: &str) -> ScenarioError {
    Scenario::parse(text, Path::new(".")).expect_err("the scenario must be refused")
}

/// The message of `Simulation::prepare` refusing `text` on heli.ssp.
fn prepare_err(text: &str) -> CosimError {
    let scenario = Scenario::parse(text, Path::new(".")).expect("the scenario parses");
    let system = ResolvedSystem::load(&heli_ssp(), &[]).expect("heli.ssp loads");
    Simulation::prepare(system, scenario, RunOptions::default())
        .expect_err("the scenario must be refused against heli.ssp")
}

fn prepare_invalid(text: &str) -> String {
    match prepare_err(text) {
        e @ CosimError::Invalid(_) => {
            assert_eq!(e.exit_code(), EXIT_INVALID_INPUT);
            e.to_string()
        }
        other => panic!("expected Invalid, got {other:?}"),
    }
}

#[test]
fn scenario_the_original_is_accepted() {
    let scenario = Scenario::parse(SCENARIO, Path::new(".")).expect("parses");
    assert_eq!(scenario.signals.len(), 4);
    let system = ResolvedSystem::load(&heli_ssp(), &[]).expect("heli.ssp loads");
    let sim = Simulation::prepare(system, scenario, RunOptions::default())
        .expect("consistent with heli.ssp");
    assert!(sim.recorded_names().iter().any(|n| n == "heli.truth.q"));
}

#[test]
fn scenario_typo_in_a_key_names_the_key() {
    for (from, to, key) in [
        ("amplitude = 0.002", "amplitdue = 0.002", "amplitdue"),
        ("stop = 1.0", "stpo = 1.0", "stpo"),
        ("[experiment]", "[experimnet]", "experimnet"),
        ("[record]\nadd", "[record]\nadds", "adds"),
        ("title = \"Pitch\"", "titel = \"Pitch\"", "titel"),
        ("time = 0.5", "tiem = 0.5", "tiem"),
    ] {
        let e = parse_err(&replace_once(SCENARIO, from, to));
        assert!(matches!(e, ScenarioError::Syntax { .. }), "{e:?}");
        let m = e.to_string();
        assert!(m.contains(key) && m.contains("unknown field"), "{key}: {m}");
    }
    // Malformed TOML names line and column.
    let e = parse_err(&replace_once(SCENARIO, "step = 0.02", "step = = 0.02"));
    assert!(
        e.to_string()
            .contains(&format!("line {}", line_of(SCENARIO, "step = 0.02"))),
        "{e}"
    );
}

#[test]
fn scenario_doublet_period_shorter_than_the_doublet() {
    let doublet = "kind = \"doublet\"\nstart = 0.0\namplitude = 0.001\nduration = 0.2";
    let spec = |extra: &str| {
        replace_once(
            SCENARIO,
            "kind = \"constant\"\nvalue = 0.001",
            &format!("{doublet}{extra}"),
        )
    };
    assert!(Scenario::parse(&spec("\nperiod = 1.0"), Path::new(".")).is_ok());
    let e = parse_err(&spec("\nperiod = 0.3"));
    assert!(matches!(e, ScenarioError::Invalid { .. }), "{e:?}");
    assert!(
        e.to_string()
            .contains("signal 3 (delta_lat): period = 0.3 must be at least the doublet's length 2 x duration = 0.4"),
        "{e}"
    );
    // period belongs to doublets only.
    let e = parse_err(&replace_once(
        SCENARIO,
        "value = 0.001",
        "value = 0.001\nperiod = 1.0",
    ));
    assert!(e.to_string().contains("does not use period"), "{e}");
}

#[test]
fn scenario_unknown_signal_kind() {
    let e = parse_err(&replace_once(
        SCENARIO,
        "kind = \"constant\"",
        "kind = \"ramp\"",
    ));
    assert!(matches!(e, ScenarioError::Invalid { .. }), "{e:?}");
    assert!(
        e.to_string().contains(
            "signal 3 (delta_lat): unknown kind \"ramp\" (constant, step, doublet, 3211, sine_sweep, table)"
        ),
        "{e}"
    );
    // An unknown mode is a syntax error naming the value.
    let e = parse_err(&replace_once(
        SCENARIO,
        "kind = \"constant\"",
        "kind = \"constant\"\nmode = \"multiply\"",
    ));
    assert!(e.to_string().contains("multiply"), "{e}");
}

#[test]
fn scenario_field_not_used_by_the_kind() {
    let e = parse_err(&replace_once(
        SCENARIO,
        "kind = \"constant\"",
        "kind = \"constant\"\namplitude = 0.1",
    ));
    assert!(
        e.to_string().contains(
            "signal 3 (delta_lat): kind \"constant\" does not use amplitude (it uses: value)"
        ),
        "{e}"
    );
    let e = parse_err(&replace_once(
        SCENARIO,
        "unit_time = 0.1",
        "unit_time = 0.1\nduration = 1.0",
    ));
    assert!(
        e.to_string()
            .contains("kind \"3211\" does not use duration (it uses: start, amplitude, unit_time)"),
        "{e}"
    );
}

#[test]
fn scenario_missing_required_field() {
    let e = parse_err(&replace_once(SCENARIO, "unit_time = 0.1\n", ""));
    assert!(
        e.to_string()
            .contains("signal 1 (delta_lon): kind \"3211\" needs unit_time"),
        "{e}"
    );
    let e = parse_err(&replace_once(SCENARIO, "value = 0.001\n", ""));
    assert!(
        e.to_string()
            .contains("signal 3 (delta_lat): kind \"constant\" needs value"),
        "{e}"
    );
    // target and kind are required by the syntax.
    let e = parse_err(&replace_once(SCENARIO, "target = \"delta_lat\"\n", ""));
    assert!(e.to_string().contains("missing field `target`"), "{e}");
}

#[test]
fn scenario_bad_numbers() {
    let e = parse_err(&replace_once(SCENARIO, "step = 0.02", "step = -0.02"));
    assert!(
        e.to_string()
            .contains("experiment.step must be positive, not -0.02"),
        "{e}"
    );
    let e = parse_err(&replace_once(SCENARIO, "step = 0.02", "step = 0.0"));
    assert!(
        e.to_string().contains("experiment.step must be positive"),
        "{e}"
    );
    let e = parse_err(&replace_once(SCENARIO, "stop = 1.0", "stop = nan"));
    assert!(
        e.to_string()
            .contains("experiment.stop = NaN is not finite"),
        "{e}"
    );
    let e = parse_err(&replace_once(SCENARIO, "stop = 1.0", "stop = -1.0"));
    assert!(
        e.to_string()
            .contains("experiment.stop (-1) must be after experiment.start (0)"),
        "{e}"
    );
    let e = parse_err(&replace_once(
        SCENARIO,
        "unit_time = 0.1",
        "unit_time = -0.1",
    ));
    assert!(e.to_string().contains("unit_time must be positive"), "{e}");
    let e = parse_err(&replace_once(SCENARIO, "value = 0.001", "value = inf"));
    assert!(e.to_string().contains("value = inf is not finite"), "{e}");
    let e = parse_err(&replace_once(SCENARIO, "time = 0.5", "time = nan"));
    assert!(
        e.to_string().contains("time and value must be finite"),
        "{e}"
    );
    let e = parse_err(&replace_once(
        SCENARIO,
        "algorithm = \"jacobi\"",
        "algorithm = \"newton\"",
    ));
    assert!(e.to_string().contains("newton"), "{e}");
}

#[test]
fn scenario_target_that_does_not_exist_lists_components_and_connectors() {
    let m = prepare_invalid(&replace_once(
        SCENARIO,
        "target = \"delta_lat\"",
        "target = \"delta_latt\"",
    ));
    assert!(
        m.contains("scenario signal on delta_latt: no component or system connector is called that (components: heli; system connectors: delta_lon, delta_lat, delta_col, delta_ped, delta_thr, u, v, w,"),
        "{m}"
    );
    let m = prepare_invalid(&replace_once(
        SCENARIO,
        "target = \"heli.eff_lat\"",
        "target = \"heli.eff_latt\"",
    ));
    assert!(
        m.contains("scenario signal on heli.eff_latt: heli has no variable eff_latt"),
        "{m}"
    );
    let m = prepare_invalid(&replace_once(
        SCENARIO,
        "\"heli.seed\" = 3",
        "\"heli.sead\" = 3",
    ));
    assert!(
        m.contains("scenario parameter heli.sead: heli has no variable sead"),
        "{m}"
    );
    let m = prepare_invalid(&replace_once(
        SCENARIO,
        "add = [\"heli.truth.q\"]",
        "add = [\"heli.truth.qq\"]",
    ));
    assert!(
        m.contains("recorded signal heli.truth.qq: heli has no variable truth.qq"),
        "{m}"
    );
}

#[test]
fn scenario_signal_on_an_output_or_a_fixed_parameter_is_refused() {
    let m = prepare_invalid(&replace_once(
        SCENARIO,
        "target = \"heli.eff_lat\"",
        "target = \"heli.phi\"",
    ));
    assert!(
        m.contains("scenario signal on heli.phi: it has causality output and variability continuous; only inputs and tunable parameters can change during a run"),
        "{m}"
    );
    let m = prepare_invalid(&replace_once(
        SCENARIO,
        "target = \"heli.eff_lat\"",
        "target = \"heli.trim_speed\"",
    ));
    assert!(
        m.contains("it has causality parameter and variability fixed"),
        "{m}"
    );
    // A fault is refused the same way, and called a fault.
    let m = prepare_invalid(&replace_once(
        SCENARIO,
        "target = \"heli.fault_engine_power\"",
        "target = \"heli.m\"",
    ));
    assert!(
        m.contains("fault 1 on heli.m: it has causality parameter"),
        "{m}"
    );
}

#[test]
fn scenario_plot_of_an_unrecorded_signal() {
    let m = prepare_invalid(&replace_once(
        SCENARIO,
        "add = [\"heli.truth.q\"]",
        "add = []",
    ));
    assert!(
        m.contains("plot \"Pitch\": heli.truth.q is not recorded (add it to [record] add)"),
        "{m}"
    );
    let e = parse_err(&replace_once(
        SCENARIO,
        "signals = [\"heli.q\", \"heli.truth.q\", \"delta_lon\"]",
        "signals = []",
    ));
    assert!(
        e.to_string().contains("plot \"Pitch\" names no signals"),
        "{e}"
    );
}

#[test]
fn scenario_file_errors_name_the_file() {
    let e = Scenario::load(Path::new("/nonexistent/s.toml")).expect_err("missing");
    assert!(matches!(e, ScenarioError::Read { .. }), "{e:?}");
    assert!(e.to_string().starts_with("/nonexistent/s.toml: "), "{e}");
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("typo.toml");
    std::fs::write(&path, replace_once(SCENARIO, "amplitude", "amplitdue")).expect("write");
    let e = Scenario::load(&path).expect_err("typo");
    assert!(
        e.to_string().starts_with(&format!("{}: ", path.display()))
            && e.to_string().contains("amplitdue"),
        "{e}"
    );
    // A table signal whose file is missing.
    let e = parse_err(&replace_once(
        SCENARIO,
        "kind = \"constant\"\nvalue = 0.001",
        "kind = \"table\"\nfile = \"nowhere.csv\"",
    ));
    assert!(
        e.to_string().contains("signal 3 (delta_lat): ") && e.to_string().contains("nowhere.csv"),
        "{e}"
    );
}

// ---------------------------------------------------------------------------------------
// The same refusals through the command line
// ---------------------------------------------------------------------------------------

#[test]
fn cli_inspect_reports_fmu_errors_with_exit_code_3() {
    let dir = tempfile::tempdir().expect("tmp");
    let text = dir.path().join("x.fmu");
    std::fs::write(&text, "text").expect("write");
    assert_cli(
        &cosim(&["inspect", p(&text)]),
        EXIT_INVALID_INPUT,
        &["cosim: ", "x.fmu: not an FMU (not a zip archive"],
    );
    assert_cli(
        &cosim(&["inspect", "/nonexistent/heli.fmu"]),
        EXIT_INVALID_INPUT,
        &["cosim: /nonexistent/heli.fmu: no such FMU file"],
    );
    let md = replace_once(&heli_md(), "fmiVersion=\"2.0\"", "fmiVersion=\"1.0\"");
    let v1 = heli_with_md(dir.path(), "v1.fmu", &md);
    assert_cli(
        &cosim(&["inspect", p(&v1)]),
        EXIT_INVALID_INPUT,
        &["fmiVersion \"1.0\" is not supported (only FMI 2.0)"],
    );
    let md = heli_md();
    let cut = &md[..md.find("<ModelStructure>").expect("structure")];
    let cut_path = heli_with_md(dir.path(), "cut.fmu", cut);
    assert_cli(
        &cosim(&["inspect", p(&cut_path)]),
        EXIT_INVALID_INPUT,
        &[&format!(
            "modelDescription.xml line {}: the file ends inside <fmiModelDescription>",
            cut.matches('\n').count() + 1
        )],
    );
    // The original is fine.
    let ok = cosim(&["inspect", p(&heli_fmu())]);
    assert_eq!(ok.status.code(), Some(0), "{}", stderr(&ok));
}

#[test]
fn cli_check_reports_system_errors_with_exit_code_3() {
    let dir = tempfile::tempdir().expect("tmp");
    let fmus = p(&fmu_dir()).to_owned();
    let ok = write_ssd(dir.path(), SSD);
    let out = cosim(&["check", p(&ok), "--fmus", &fmus]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));

    let sub = tempfile::tempdir().expect("tmp");
    let bad = write_ssd(
        sub.path(),
        &replace_once(SSD, "endElement=\"heli\"", "endElement=\"rotor\""),
    );
    assert_cli(
        &cosim(&["check", p(&bad), "--fmus", &fmus]),
        EXIT_INVALID_INPUT,
        &["no component rotor in the system (components: heli)"],
    );
    let sub = tempfile::tempdir().expect("tmp");
    let text = replace_once(
        SSD,
        "version=\"1.0\" name=\"base\"",
        "version=\"2.0\" name=\"base\"",
    );
    let v2 = write_ssd(sub.path(), &text);
    assert_cli(
        &cosim(&["check", p(&v2), "--fmus", &fmus]),
        EXIT_INVALID_INPUT,
        &["SystemStructure.ssd: line 2: SSP version", "2.0"],
    );
    let sub = tempfile::tempdir().expect("tmp");
    let missing = write_ssd(sub.path(), SSD);
    assert_cli(
        &cosim(&["check", p(&missing)]),
        EXIT_INVALID_INPUT,
        &["FMU \"heli.fmu\" not found beside the system"],
    );
    let corrupt = dir.path().join("corrupt.ssp");
    std::fs::write(&corrupt, "PK\u{3}\u{4} garbage").expect("write");
    assert_cli(
        &cosim(&["check", p(&corrupt)]),
        EXIT_INVALID_INPUT,
        &["corrupt.ssp: not an SSP archive ("],
    );
    // An FMU without a linux64 binary, named through the system.
    let sub = tempfile::tempdir().expect("tmp");
    repack_heli(sub.path(), "heli.fmu", |entries| {
        for (n, _) in entries.iter_mut() {
            if n == "binaries/linux64/heli.so" {
                *n = "binaries/win64/heli.dll".into();
            }
        }
    });
    let win = write_ssd(sub.path(), SSD);
    assert_cli(
        &cosim(&["check", p(&win)]),
        EXIT_INVALID_INPUT,
        &["no binary for linux64 (binaries/linux64/heli.so); the FMU has: win64/heli.dll"],
    );
    // A binary missing a symbol.
    let sub = tempfile::tempdir().expect("tmp");
    std::fs::copy(&faulty_fmus().1, sub.path().join("faulty_source.fmu")).expect("copy");
    let text = with_sensor(SSD);
    let no_step = write_ssd(sub.path(), &text);
    assert_cli(
        &cosim(&["check", p(&no_step), "--fmus", &fmus]),
        EXIT_INVALID_INPUT,
        &["does not export fmi2DoStep"],
    );
}

#[test]
fn cli_run_reports_a_rejected_guid_with_exit_code_3() {
    let dir = tempfile::tempdir().expect("tmp");
    let md = heli_md();
    let guid = master::fmu::description::ModelDescription::parse(&md)
        .expect("heli's description")
        .guid;
    heli_with_md(
        dir.path(),
        "heli.fmu",
        &replace_once(&md, &format!("guid=\"{guid}\""), "guid=\"{not-heli}\""),
    );
    let ssd = write_ssd(dir.path(), SSD);
    let out = cosim(&[
        "run",
        p(&ssd),
        "--out",
        p(&dir.path().join("out")),
        "--quiet",
    ]);
    assert_cli(
        &out,
        EXIT_INVALID_INPUT,
        &["fmi2Instantiate of \"heli\" failed: ", "GUID", "{not-heli}"],
    );
}

#[test]
fn cli_check_reports_scenario_errors_with_exit_code_3() {
    let dir = tempfile::tempdir().expect("tmp");
    let ssp = p(&heli_ssp()).to_owned();
    let write = |name: &str, text: &str| {
        let path = dir.path().join(name);
        std::fs::write(&path, text).expect("write scenario");
        path
    };
    let ok = write("ok.toml", SCENARIO);
    let out = cosim(&["check", &ssp, "--scenario", p(&ok)]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let typo = write(
        "typo.toml",
        &replace_once(SCENARIO, "amplitude", "amplitdue"),
    );
    assert_cli(
        &cosim(&["check", &ssp, "--scenario", p(&typo)]),
        EXIT_INVALID_INPUT,
        &["typo.toml: ", "unknown field `amplitdue`"],
    );
    let kind = write(
        "kind.toml",
        &replace_once(SCENARIO, "kind = \"constant\"", "kind = \"ramp\""),
    );
    assert_cli(
        &cosim(&["check", &ssp, "--scenario", p(&kind)]),
        EXIT_INVALID_INPUT,
        &["kind.toml: signal 3 (delta_lat): unknown kind \"ramp\""],
    );
    let target = write(
        "target.toml",
        &replace_once(SCENARIO, "target = \"delta_lat\"", "target = \"nose\""),
    );
    assert_cli(
        &cosim(&["check", &ssp, "--scenario", p(&target)]),
        EXIT_INVALID_INPUT,
        &[
            "scenario signal on nose: no component or system connector is called that (components: heli; system connectors: delta_lon,",
        ],
    );
    let output = write(
        "output.toml",
        &replace_once(
            SCENARIO,
            "target = \"heli.eff_lat\"",
            "target = \"heli.phi\"",
        ),
    );
    assert_cli(
        &cosim(&["check", &ssp, "--scenario", p(&output)]),
        EXIT_INVALID_INPUT,
        &["scenario signal on heli.phi: it has causality output"],
    );
    let plot = write(
        "plot.toml",
        &replace_once(SCENARIO, "add = [\"heli.truth.q\"]", "add = []"),
    );
    assert_cli(
        &cosim(&["check", &ssp, "--scenario", p(&plot)]),
        EXIT_INVALID_INPUT,
        &["plot \"Pitch\": heli.truth.q is not recorded"],
    );
    assert_cli(
        &cosim(&["check", &ssp, "--scenario", "/nonexistent/s.toml"]),
        EXIT_INVALID_INPUT,
        &["/nonexistent/s.toml: "],
    );
}

#[test]
fn cli_usage_errors_exit_2() {
    let ssp = p(&heli_ssp()).to_owned();
    let out = cosim(&["run"]);
    assert_eq!(
        out.status.code(),
        Some(i32::from(EXIT_USAGE)),
        "{}",
        stderr(&out)
    );
    let out = cosim(&["run", &ssp, "--algorithm", "newton"]);
    assert_eq!(
        out.status.code(),
        Some(i32::from(EXIT_USAGE)),
        "{}",
        stderr(&out)
    );
    assert!(stderr(&out).contains("\"newton\" is not jacobi or gauss-seidel"));
    let out = cosim(&["frobnicate"]);
    assert_eq!(out.status.code(), Some(i32::from(EXIT_USAGE)));
    // A step that is not positive, given on the command line.
    let dir = tempfile::tempdir().expect("tmp");
    let out = cosim(&[
        "run",
        &ssp,
        "--step=-0.5",
        "--quiet",
        "--out",
        p(dir.path()),
    ]);
    assert_cli(&out, EXIT_USAGE, &["the step must be positive, not -0.5"]);
    let out = cosim(&["run", &ssp, "--stop=0", "--quiet", "--out", p(dir.path())]);
    assert_cli(
        &out,
        EXIT_USAGE,
        &["the stop time 0 must be after the start time 0"],
    );
}

// ---------------------------------------------------------------------------------------
// Parameter values against the declared types and ranges
// ---------------------------------------------------------------------------------------

#[test]
fn scenario_parameter_outside_its_declared_range_is_invalid_input() {
    let (trim, seed) = ("\"heli.trim_speed\" = 0.0", "\"heli.seed\" = 3");
    for (from, line, needle) in [
        (
            trim,
            "\"heli.trim_speed\" = 100",
            "scenario parameter heli.trim_speed: 100 is above its declared max 25 m/s",
        ),
        (
            trim,
            "\"heli.trim_speed\" = -1.0",
            "scenario parameter heli.trim_speed: -1 is below its declared min 0 m/s",
        ),
        (
            seed,
            "\"heli.seed\" = -3",
            "scenario parameter heli.seed: -3 is below its declared min 0",
        ),
        (
            seed,
            "\"heli.seed\" = 2.5",
            "scenario parameter heli.seed: 2.5 is not a value for an Integer variable",
        ),
        (
            seed,
            "\"heli.gyro_on\" = 2",
            "scenario parameter heli.gyro_on: 2 is not a value for a Boolean variable",
        ),
    ] {
        let text = replace_once(SCENARIO, from, line);
        let m = prepare_invalid(&text);
        assert!(m.contains(needle), "{line}: {m}");
    }
    // The bounds themselves are fine.
    let text = replace_once(
        SCENARIO,
        "\"heli.trim_speed\" = 0.0",
        "\"heli.trim_speed\" = 25",
    );
    let scenario = Scenario::parse(&text, Path::new(".")).expect("parses");
    let system = ResolvedSystem::load(&heli_ssp(), &[]).expect("heli.ssp");
    Simulation::prepare(system, scenario, RunOptions::default()).expect("25 m/s is allowed");
}

#[test]
fn ssd_parameter_outside_its_declared_range_is_invalid_input() {
    let text = replace_once(SSD, "<ssv:Real value=\"0\"/>", "<ssv:Real value=\"100\"/>");
    let m = invalid(&text);
    assert!(
        m.contains("heli.trim_speed: 100 is above its declared max 25 m/s"),
        "{m}"
    );
}

#[test]
fn cli_check_and_run_refuse_a_parameter_above_its_max() {
    let dir = tempfile::tempdir().expect("tmp");
    let scenario = dir.path().join("fast.toml");
    std::fs::write(&scenario, "[parameters]\n\"heli.trim_speed\" = 100\n").expect("write");
    let ssp = p(&heli_ssp()).to_owned();
    let needle = "scenario parameter heli.trim_speed: 100 is above its declared max 25 m/s";
    let out = cosim(&["check", &ssp, "--scenario", p(&scenario)]);
    assert_cli(&out, EXIT_INVALID_INPUT, &[needle]);
    assert!(
        !String::from_utf8_lossy(&out.stdout).contains("consistent"),
        "check must not call it consistent"
    );
    let out_dir = dir.path().join("out");
    let out = cosim(&[
        "run",
        &ssp,
        "--scenario",
        p(&scenario),
        "--out",
        p(&out_dir),
        "--quiet",
    ]);
    assert_cli(&out, EXIT_INVALID_INPUT, &[needle]);
    assert!(!out_dir.exists(), "refused before anything is written");
}

// ---------------------------------------------------------------------------------------
// Scenario ambiguities
// ---------------------------------------------------------------------------------------

#[test]
fn scenario_two_set_signals_on_one_target_at_once_are_refused() {
    let two = format!(
        "{SCENARIO}\n[[signal]]\ntarget = \"delta_lat\"\nkind = \"step\"\nstart = 0.5\nvalue = 0.002\n"
    );
    let e = parse_err(&two);
    assert!(
        e.to_string().contains(
            "signal 3 and signal 4 both set delta_lat from t = 0.5 s on: the later would silently win"
        ),
        "{e}"
    );
    // A fault is a set signal from its time on.
    let fault =
        format!("{SCENARIO}\n[[fault]]\ntarget = \"heli.eff_lat\"\ntime = 0.7\nvalue = 0.4\n");
    let e = parse_err(&fault);
    assert!(
        e.to_string()
            .contains("signal 2 and fault 2 both set heli.eff_lat from t = 0.7 s on"),
        "{e}"
    );
    // Windows that do not meet, and added signals, are fine.
    let apart = format!(
        "{SCENARIO}\n[[signal]]\ntarget = \"delta_lon\"\nkind = \"doublet\"\nstart = 0.9\namplitude = 0.001\nduration = 0.05\n"
    );
    Scenario::parse(&apart, Path::new("."))
        .expect("the 3211 ends at 0.8 s, the doublet starts at 0.9 s");
    let added = format!(
        "{SCENARIO}\n[[signal]]\ntarget = \"delta_lat\"\nkind = \"constant\"\nmode = \"add\"\nvalue = 0.002\n"
    );
    Scenario::parse(&added, Path::new(".")).expect("add onto a set signal");
}

#[test]
fn a_fault_and_its_recovery_on_one_target_are_a_sequence_in_time_order() {
    // Written recovery first: still applied in time order, the later value winning.
    let text = "[experiment]\nstop = 1.0\nstep = 0.02\n[[fault]]\ntarget = \"heli.eff_lon\"\ntime = 0.6\nvalue = 1.0\n[[fault]]\ntarget = \"heli.eff_lon\"\ntime = 0.3\nvalue = 0.5\n";
    let s = Scenario::parse(text, Path::new(".")).expect("a fault and its recovery");
    let value_at = |t: f64| {
        s.signals
            .iter()
            .filter(|sig| sig.target == "heli.eff_lon")
            .fold(1.0, |v, sig| sig.apply(t, v))
    };
    assert_eq!(value_at(0.1), 1.0);
    assert_eq!(value_at(0.4), 0.5);
    assert_eq!(value_at(0.8), 1.0);
    // Two faults on one target at one time conflict.
    let same = "[[fault]]\ntarget = \"heli.eff_lon\"\ntime = 0.3\nvalue = 1.0\n[[fault]]\ntarget = \"heli.eff_lon\"\ntime = 0.3\nvalue = 0.5\n";
    let e = parse_err(same);
    assert!(
        e.to_string()
            .contains("fault 1 and fault 2 both set heli.eff_lon"),
        "{e}"
    );
}

#[test]
fn scenario_record_with_both_signals_and_add_is_refused() {
    let both = replace_once(
        SCENARIO,
        "add = [\"heli.truth.q\"]",
        "signals = [\"heli.q\"]\nadd = [\"heli.truth.q\"]",
    );
    let e = parse_err(&both);
    assert!(
        e.to_string().contains("[record] has both signals and add"),
        "{e}"
    );
}

#[test]
fn scenario_fault_on_an_unknown_variable_is_called_a_fault() {
    let m = prepare_invalid(&replace_once(
        SCENARIO,
        "target = \"heli.fault_engine_power\"",
        "target = \"heli.fault_engine_powr\"",
    ));
    assert!(
        m.contains("fault 1 on heli.fault_engine_powr: heli has no variable fault_engine_powr"),
        "{m}"
    );
    assert!(!m.contains("signal"), "{m}");
}

#[test]
fn scenario_table_with_a_utf8_byte_order_mark_is_read() {
    let dir = tempfile::tempdir().expect("tmp");
    std::fs::write(
        dir.path().join("input.csv"),
        "\u{feff}time,delta_lat\n0,0.001\n0.5,0.002\n",
    )
    .expect("write");
    let text = replace_once(
        SCENARIO,
        "kind = \"constant\"\nvalue = 0.001",
        "kind = \"table\"\nfile = \"input.csv\"",
    );
    let s = Scenario::parse(&text, dir.path()).expect("a BOM before the header is no error");
    let table = s
        .signals
        .iter()
        .find(|s| s.target == "delta_lat")
        .expect("the table signal");
    assert_eq!(
        (table.value(0.1), table.value(0.6)),
        (Some(0.001), Some(0.002))
    );
}

// ---------------------------------------------------------------------------------------
// Files inside an SSP archive
// ---------------------------------------------------------------------------------------

/// An SSP archive `dir/name` of `ssd` with `fmus` (entry name, bytes) beside it.
fn write_ssp(dir: &Path, name: &str, ssd: &str, fmus: &[(String, Vec<u8>)]) -> PathBuf {
    let mut entries = vec![("SystemStructure.ssd".to_owned(), ssd.as_bytes().to_vec())];
    entries.extend_from_slice(fmus);
    let path = dir.join(name);
    write_zip(&path, &entries);
    path
}

/// The message of loading `ssp`, which must be refused.
fn load_err(ssp: &Path) -> String {
    match ResolvedSystem::load(ssp, &[]) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("{} was accepted", ssp.display()),
    }
}

#[test]
fn ssp_files_inside_the_archive_are_named_archive_bang_path() {
    let dir = tempfile::tempdir().expect("tmp");
    let ssd = replace_once(SSD, "source=\"heli.fmu\"", "source=\"resources/heli.fmu\"");
    // Not an FMU at all.
    let ssp = write_ssp(
        dir.path(),
        "text.ssp",
        &ssd,
        &[("resources/heli.fmu".into(), b"text".to_vec())],
    );
    let m = load_err(&ssp);
    let shown = format!("{}!resources/heli.fmu", ssp.display());
    assert!(m.starts_with(&format!("{shown}: not an FMU")), "{m}");
    assert!(!m.contains("cosim-ssp-"), "{m}");
    // A binary that does not load: the binary is named inside the FMU inside the SSP.
    let dir2 = tempfile::tempdir().expect("tmp");
    let garbage = repack_heli(dir2.path(), "heli.fmu", |entries| {
        for (n, bytes) in entries.iter_mut() {
            if n == "binaries/linux64/heli.so" {
                *bytes = b"not an ELF shared object".to_vec();
            }
        }
    });
    let bytes = std::fs::read(&garbage).expect("read");
    let ssp = write_ssp(
        dir.path(),
        "garbage.ssp",
        &ssd,
        &[("resources/heli.fmu".into(), bytes)],
    );
    let m = load_err(&ssp);
    assert!(
        m.contains(&format!(
            "{}!resources/heli.fmu!binaries/linux64/heli.so",
            ssp.display()
        )),
        "{m}"
    );
    assert!(!m.contains("cosim-"), "{m}");
    // A connector that is not a variable of the FMU.
    let bad = replace_once(
        &ssd,
        "name=\"theta\" kind=\"output\"",
        "name=\"thetaa\" kind=\"output\"",
    );
    let heli = std::fs::read(heli_fmu()).expect("heli.fmu");
    let ssp = write_ssp(
        dir.path(),
        "connector.ssp",
        &bad,
        &[("resources/heli.fmu".into(), heli)],
    );
    let m = load_err(&ssp);
    assert!(
        m.contains(&format!(
            "connector thetaa is not a variable of {}!resources/heli.fmu",
            ssp.display()
        )),
        "{m}"
    );
}

#[test]
fn ssp_component_sources_outside_the_archive_are_refused() {
    let dir = tempfile::tempdir().expect("tmp");
    let outside = dir.path().join("heli.fmu");
    std::fs::copy(heli_fmu(), &outside).expect("copy");
    let sub = dir.path().join("sub");
    std::fs::create_dir_all(&sub).expect("sub");
    for source in [
        p(&outside).to_owned(),
        "../heli.fmu".to_owned(),
        format!("file://{}", p(&outside)),
    ] {
        let ssd = replace_once(SSD, "source=\"heli.fmu\"", &format!("source=\"{source}\""));
        let ssp = write_ssp(&sub, "outside.ssp", &ssd, &[]);
        let m = load_err(&ssp);
        assert!(
            m.contains(&format!(
                "component heli (line {}): source \"{source}\" points outside the archive",
                line_of(&ssd, "<ssd:Component name=\"heli\"")
            )),
            "{source}: {m}"
        );
    }
}

// ---------------------------------------------------------------------------------------
// Binaries checked before they are loaded
// ---------------------------------------------------------------------------------------

/// heli.fmu with its binary replaced by `bytes`, as `dir/heli.fmu`, and the SSD beside it.
fn system_with_binary(dir: &Path, bytes: Vec<u8>) -> PathBuf {
    repack_heli(dir, "heli.fmu", |entries| {
        for (n, b) in entries.iter_mut() {
            if n == "binaries/linux64/heli.so" {
                *b = bytes.clone();
            }
        }
    });
    write_ssd(dir, SSD)
}

fn heli_so() -> Vec<u8> {
    heli_entries()
        .iter()
        .find(|(n, _)| n == "binaries/linux64/heli.so")
        .map(|(_, b)| b.clone())
        .expect("heli.fmu has a linux64 binary")
}

#[test]
fn cli_a_truncated_binary_is_refused_before_it_is_loaded() {
    // Cut inside the second loadable segment: dlopen maps it past the end of the file and
    // dies of SIGBUS touching it. It must be an error (exit 3), in a child process here so
    // that a crash cannot take the test binary with it.
    let so = heli_so();
    let dir = tempfile::tempdir().expect("tmp");
    let ssd = system_with_binary(dir.path(), so[..400_000].to_vec());
    let out = cosim(&["check", p(&ssd)]);
    assert_cli(
        &out,
        EXIT_INVALID_INPUT,
        &[
            "heli.fmu!binaries/linux64/heli.so: not a loadable linux64 shared object: truncated",
            "the file has 400000 bytes",
        ],
    );
}

#[test]
fn binaries_of_another_kind_are_refused_with_what_they_are() {
    let so = heli_so();
    let cases: Vec<(Vec<u8>, &str)> = vec![
        (b"MZ\x90\x00 a Windows DLL".to_vec(), "not an ELF file"),
        (
            {
                let mut b = so.clone();
                b[4] = 1;
                b
            },
            "a 32-bit ELF file",
        ),
        (
            {
                let mut b = so.clone();
                b[18] = 183;
                b[19] = 0;
                b
            },
            "built for aarch64 (ELF machine 183), not x86_64",
        ),
        (so[..40].to_vec(), "40 bytes: too short for an ELF header"),
        (
            so[..so.len() - 100].to_vec(),
            "the section header table ends at byte",
        ),
    ];
    for (bytes, needle) in cases {
        let dir = tempfile::tempdir().expect("tmp");
        let ssd = system_with_binary(dir.path(), bytes);
        let out = cosim(&["check", p(&ssd)]);
        assert_cli(&out, EXIT_INVALID_INPUT, &[needle]);
    }
}

// ---------------------------------------------------------------------------------------
// What inspect prints
// ---------------------------------------------------------------------------------------

#[test]
fn cli_inspect_prints_values_and_units_not_rust_debug_forms() {
    let out = cosim(&["inspect", p(&heli_fmu())]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        stdout
            .lines()
            .any(|l| l == "Default experiment: start 0 s, stop 60 s, step 0.02 s"),
        "{stdout}"
    );
    assert!(
        stdout.lines().any(|l| l
            == "Co-Simulation: modelIdentifier heli; can handle a variable step, get and set its state, serialize its state; no directional derivatives"),
        "{stdout}"
    );
    // The header (the variables' own start values and texts may say true or false).
    let header: String = stdout
        .lines()
        .take_while(|l| !l.starts_with("name "))
        .collect::<Vec<_>>()
        .join("\n");
    for debug in ["Some(", "None", " true", " false"] {
        assert!(!header.contains(debug), "{debug:?} in:\n{header}");
    }
    // The declared range is shown with the unit.
    let trim = stdout
        .lines()
        .find(|l| l.starts_with("trim_speed "))
        .expect("trim_speed");
    assert!(trim.contains("0 .. 25"), "{trim}");
    // Only what is declared: a stop time alone, and a tolerance.
    let dir = tempfile::tempdir().expect("tmp");
    let md = replace_once(
        &heli_md(),
        r#"<DefaultExperiment startTime="0" stopTime="60" stepSize="0.02"/>"#,
        r#"<DefaultExperiment stopTime="60" tolerance="1e-6"/>"#,
    );
    let fmu = heli_with_md(dir.path(), "de.fmu", &md);
    let out = cosim(&["inspect", p(&fmu)]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout
            .lines()
            .any(|l| l == "Default experiment: stop 60 s, tolerance 1e-6"),
        "{stdout}"
    );
}

#[test]
fn snapshots_of_an_unknown_component_or_at_no_time_are_refused() {
    let m = prepare_invalid("[snapshots]\ntimes = [1.0]\ncomponents = [\"helli\"]\n");
    assert!(
        m.contains("[snapshots] component helli: the system has heli"),
        "{m}"
    );
    let e = parse_err("[snapshots]\ntimes = [nan]\n");
    assert!(
        e.to_string().contains("[snapshots] time NaN is not finite"),
        "{e}"
    );
}
