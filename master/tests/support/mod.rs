//! What the master's integration tests share: where the packaged FMUs and systems are, and
//! running the `cosim` binary. (Each test binary uses a part of it.)
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The workspace root.
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the master crate is inside the workspace")
        .to_path_buf()
}

/// `target/fmu`, where `cargo xtask package` puts heli.fmu.
pub fn fmu_dir() -> PathBuf {
    workspace_root().join("target/fmu")
}

/// A packaged file; panics with the command that makes it.
fn packaged(path: PathBuf) -> PathBuf {
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask package` first",
        path.display()
    );
    path
}

/// `target/fmu/heli.fmu`.
pub fn heli_fmu() -> PathBuf {
    packaged(fmu_dir().join("heli.fmu"))
}

/// `target/ssp/heli.ssp`.
pub fn heli_ssp() -> PathBuf {
    packaged(workspace_root().join("target/ssp/heli.ssp"))
}

/// The cosim binary run with `args`.
pub fn cosim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(args)
        .output()
        .expect("run cosim")
}

/// A path as a command-line argument.
pub fn p(path: &Path) -> &str {
    path.to_str().expect("UTF-8 path")
}

/// The entries of the zip archive at `path`: (name, bytes).
pub fn zip_entries(path: &Path) -> Vec<(String, Vec<u8>)> {
    use std::io::Read;
    let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut zip = zip::ZipArchive::new(file).expect("a zip archive");
    (0..zip.len())
        .map(|i| {
            let mut f = zip.by_index(i).expect("entry");
            let mut bytes = Vec::new();
            f.read_to_end(&mut bytes).expect("read entry");
            (f.name().expect("entry name").into_owned(), bytes)
        })
        .collect()
}

/// Writes `entries` as a zip archive at `path` (stored, directories as names ending in `/`).
pub fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) {
    use std::io::Write;
    use zip::write::SimpleFileOptions;
    let mut zip = zip::ZipWriter::new(std::fs::File::create(path).expect("create archive"));
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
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

/// heli.fmu repacked as `path` with its model description passed through `edit`.
pub fn heli_with_edited_md(path: &Path, edit: impl FnOnce(String) -> String) {
    let mut entries = zip_entries(&heli_fmu());
    let (_, bytes) = entries
        .iter_mut()
        .find(|(n, _)| n == "modelDescription.xml")
        .expect("heli.fmu has a modelDescription.xml");
    let md = String::from_utf8(bytes.clone()).expect("UTF-8");
    let edited = edit(md.clone());
    assert_ne!(edited, md, "the edit changes the model description");
    *bytes = edited.into_bytes();
    write_zip(path, &entries);
}

/// heli.ssp unpacked into `dir` (SystemStructure.ssd and resources/heli.fmu), its FMU
/// replaced by heli.fmu with `edit` applied to the model description; returns the SSD.
pub fn heli_system_with_edited_md(dir: &Path, edit: impl FnOnce(String) -> String) -> PathBuf {
    let entries = zip_entries(&heli_ssp());
    let (_, ssd) = entries
        .iter()
        .find(|(n, _)| n == "SystemStructure.ssd")
        .expect("heli.ssp has an SSD");
    let ssd_path = dir.join("SystemStructure.ssd");
    std::fs::write(&ssd_path, ssd).expect("write SSD");
    std::fs::create_dir_all(dir.join("resources")).expect("resources");
    heli_with_edited_md(&dir.join("resources/heli.fmu"), edit);
    ssd_path
}

/// summary.json of the output folder `dir`.
pub fn summary(dir: &Path) -> serde_json::Value {
    let path = dir.join("summary.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).expect("summary.json is JSON")
}

/// The failing-sensor system: sensor.y feeds heli.delta_lat; heli's roll is a system output.
pub const SENSOR_SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="failing_sensor">
  <ssd:System name="root">
    <ssd:Connectors>
      <ssd:Connector name="roll" kind="output"><ssc:Real/></ssd:Connector>
    </ssd:Connectors>
    <ssd:Elements>
      <ssd:Component name="sensor" source="faulty_source.fmu">
        <ssd:Connectors>
          <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="failed" kind="output"><ssc:Boolean/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="sensor"><ssv:Parameters>
            <ssv:Parameter name="value"><ssv:Real value="0.01"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="heli" source="heli.fmu">
        <ssd:Connectors>
          <ssd:Connector name="delta_lat" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="phi" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="sensor" startConnector="y" endElement="heli" endConnector="delta_lat"/>
      <ssd:Connection startElement="heli" startConnector="phi" endConnector="roll"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="2"/>
</ssd:SystemStructureDescription>
"#;

/// The rows of a Parquet table as JSON objects (column name → value; null where null).
pub fn parquet_rows(path: &Path) -> Vec<serde_json::Map<String, serde_json::Value>> {
    use parquet::file::reader::{FileReader, SerializedFileReader};
    use parquet::record::Field;
    let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let reader = SerializedFileReader::new(file).expect("a Parquet file");
    reader
        .get_row_iter(None)
        .expect("rows")
        .map(|row| {
            row.expect("a row")
                .get_column_iter()
                .map(|(name, field)| {
                    let value = match field {
                        Field::Null => serde_json::Value::Null,
                        Field::Bool(b) => serde_json::Value::Bool(*b),
                        Field::Long(i) => serde_json::json!(i),
                        Field::Double(x) => serde_json::json!(x),
                        Field::Str(s) => serde_json::Value::String(s.clone()),
                        other => panic!("{name}: unexpected {other:?}"),
                    };
                    (name.clone(), value)
                })
                .collect()
        })
        .collect()
}

/// The failing-sensor system packed as an archive with its FMUs: faulty_source compiled to
/// abort its process when the sensor fails, and heli.fmu.
pub fn crashing_sensor_ssp(dir: &Path) -> PathBuf {
    let fmu = c_fmus::faulty_source::build_with(
        dir,
        "faulty_source.fmu",
        &[c_fmus::faulty_source::CRASH],
    );
    let ssp = dir.join("crashing_sensor.ssp");
    write_zip(
        &ssp,
        &[
            ("SystemStructure.ssd".into(), SENSOR_SSD.as_bytes().to_vec()),
            (
                "faulty_source.fmu".into(),
                std::fs::read(fmu).expect("the FMU"),
            ),
            (
                "heli.fmu".into(),
                std::fs::read(heli_fmu()).expect("heli.fmu"),
            ),
        ],
    );
    ssp
}

/// A campaign of the crashing sensor: `t_fail` values (a run of 2 s crashes at those
/// below 2 s), in light turbulence, `replicates` seeds each.
pub fn crash_campaign(dir: &Path, ssp: &Path, t_fail: &str, replicates: usize) -> PathBuf {
    let scenario = dir.join("sensor.toml");
    std::fs::write(
        &scenario,
        "[experiment]\nstop = 2.0\nstep = 0.02\n[parameters]\n\"heli.turbulence_W20\" = 7.6\n[[metric]]\nname = \"roll_rms_rad\"\nkind = \"rms\"\nsignal = \"roll\"\n",
    )
    .expect("scenario");
    let file = dir.join("crash.toml");
    std::fs::write(
        &file,
        format!(
            "system = \"{}\"\nscenarios = [\"sensor.toml\"]\nseed = 5\nreplicates = {replicates}\nseed_parameters = [\"heli.seed\"]\n[[axis]]\nname = \"t_fail\"\nparameters = [\"sensor.t_fail\"]\nvalues = {t_fail}\n",
            ssp.display()
        ),
    )
    .expect("campaign");
    file
}
