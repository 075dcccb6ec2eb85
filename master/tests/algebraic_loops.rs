//! Gauss-Seidel needs an order in which every FMU steps after those it depends on directly;
//! a cycle of direct feedthrough has none and is an algebraic loop, whether it runs through
//! two FMUs or from an FMU's output straight back to its own input.

mod support;

use std::path::{Path, PathBuf};

use master::engine::{RunOptions, Simulation};
use master::error::CosimError;
use master::scenario::{Algorithm, Scenario};
use master::system::ResolvedSystem;
use support::{fmu_dir, workspace_root};

/// `systems/closed_loop` in `dir` with its FMUs in `dir/resources`, the connection that
/// feeds `nnrfc.excitation.lat` from the system replaced by `connection`.
fn closed_loop_with(dir: &Path, connection: &str) -> PathBuf {
    let ssd =
        std::fs::read_to_string(workspace_root().join("systems/closed_loop/SystemStructure.ssd"))
            .expect("the closed-loop SSD");
    let from = r#"<ssd:Connection startConnector="excitation_lat" endElement="nnrfc" endConnector="excitation.lat"/>"#;
    assert_eq!(
        ssd.matches(from).count(),
        1,
        "the SSD feeds excitation.lat once"
    );
    let ssd = ssd.replace(from, connection);
    std::fs::create_dir_all(dir.join("resources")).expect("resources");
    for fmu in ["heli.fmu", "estimator.fmu", "nnrfc.fmu"] {
        std::fs::copy(fmu_dir().join(fmu), dir.join("resources").join(fmu)).expect("copy FMU");
    }
    let path = dir.join("SystemStructure.ssd");
    std::fs::write(&path, ssd).expect("write SSD");
    path
}

fn prepare(system: &Path, algorithm: Algorithm) -> Result<Simulation, CosimError> {
    let resolved = ResolvedSystem::load(system, &[]).expect("the system loads");
    let scenario =
        Scenario::parse("[experiment]\nstop = 1.0\nstep = 0.02\n", Path::new(".")).expect("parses");
    Simulation::prepare(
        resolved,
        scenario,
        RunOptions {
            algorithm: Some(algorithm),
            ..RunOptions::default()
        },
    )
}

fn algebraic_loop(system: &Path) -> String {
    match prepare(system, Algorithm::GaussSeidel) {
        Err(e @ CosimError::Invalid(_)) => e.to_string(),
        Err(other) => panic!("expected an algebraic loop, got {other:?}"),
        Ok(sim) => panic!("accepted, order {:?}", sim.settings().order),
    }
}

#[test]
fn the_closed_loop_as_shipped_orders_under_gauss_seidel() {
    let dir = tempfile::tempdir().expect("tmp");
    let original = r#"<ssd:Connection startConnector="excitation_lat" endElement="nnrfc" endConnector="excitation.lat"/>"#;
    let system = closed_loop_with(dir.path(), original);
    prepare(&system, Algorithm::GaussSeidel).expect("heli breaks the heli-nnrfc cycle");
}

#[test]
fn a_feedthrough_self_loop_is_an_algebraic_loop() {
    let dir = tempfile::tempdir().expect("tmp");
    let system = closed_loop_with(
        dir.path(),
        r#"<ssd:Connection startElement="nnrfc" startConnector="delta_lat" endElement="nnrfc" endConnector="excitation.lat"/>"#,
    );
    let m = algebraic_loop(&system);
    assert!(
        m.contains("algebraic loop")
            && m.contains("nnrfc.delta_lat -> nnrfc.excitation.lat")
            && m.contains("Jacobi"),
        "{m}"
    );
    // Jacobi delays the connection by a step: no loop to order.
    prepare(&system, Algorithm::Jacobi).expect("Jacobi runs it");
}

/// Two nnrfc instances, each one's lateral cyclic fed into the other's lateral excitation.
const TWO: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="two">
  <ssd:System name="root">
    <ssd:Elements>
      <ssd:Component name="a" source="nnrfc.fmu">
        <ssd:Connectors>
          <ssd:Connector name="excitation.lat" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="delta_lat" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="b" source="nnrfc.fmu">
        <ssd:Connectors>
          <ssd:Connector name="excitation.lat" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="delta_lat" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="a" startConnector="delta_lat" endElement="b" endConnector="excitation.lat"/>
      <ssd:Connection startElement="b" startConnector="delta_lat" endElement="a" endConnector="excitation.lat"/>
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>
"#;

#[test]
fn a_feedthrough_loop_through_two_fmus_is_an_algebraic_loop() {
    let dir = tempfile::tempdir().expect("tmp");
    std::fs::copy(fmu_dir().join("nnrfc.fmu"), dir.path().join("nnrfc.fmu")).expect("copy");
    let path = dir.path().join("SystemStructure.ssd");
    std::fs::write(&path, TWO).expect("write");
    let m = algebraic_loop(&path);
    assert!(m.contains("algebraic loop") && m.contains("a, b"), "{m}");
}
