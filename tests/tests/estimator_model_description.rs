//! The generated `modelDescription/estimator/modelDescription.xml`, read back, against the Rust
//! variable table of estimator.fmu, and the one rule the table cannot say: the estimator's
//! outputs depend on no input at the same instant (a sample enters at the next step).

use fmi2_export::{Causality, Fmi2Model, FmuKind, InstanceInfo, Logger};
use fmu_estimator::fmu::EstimatorFmu;
use testbed_tests::model_description::{
    self, ModelDescription, assert_agrees_with_table, assert_header,
};
use testbed_tests::workspace_root;

fn facts() -> ModelDescription {
    let path = workspace_root().join("modelDescription/estimator/modelDescription.xml");
    model_description::parse(&std::fs::read_to_string(path).expect("read the model description"))
}

#[test]
fn header_matches_the_rust_model() {
    let f = facts();
    assert_header(
        &f,
        EstimatorFmu::GUID,
        &["estimator"],
        EstimatorFmu::LOG_CATEGORIES,
    );
    const { assert!(!EstimatorFmu::SUPPORTS_MODEL_EXCHANGE && EstimatorFmu::SUPPORTS_CO_SIMULATION) };
    let cap = |key: &str| f.capability("CoSimulation", key);
    assert_eq!(cap("canGetAndSetFMUstate"), Some("true"));
    assert_eq!(cap("canSerializeFMUstate"), Some("true"));
}

#[test]
fn every_variable_agrees_with_the_rust_table() {
    assert_agrees_with_table(&facts(), EstimatorFmu::variables());
}

#[test]
fn outputs_are_listed_with_no_direct_dependency_and_it_is_true() {
    let f = facts();
    let outputs: Vec<usize> = f
        .variables
        .iter()
        .filter(|v| v.causality == "output")
        .map(|v| v.index)
        .collect();
    for list in [&f.outputs, &f.initial_unknowns] {
        assert_eq!(list.iter().map(|u| u.index).collect::<Vec<_>>(), outputs);
    }
    assert!(
        f.outputs
            .iter()
            .all(|u| u.dependencies.as_deref() == Some(&[][..]))
    );
    // In initialization the outputs follow the settings: their dependencies there are
    // left undeclared (on every known), which the standard reads as complete.
    assert!(f.initial_unknowns.iter().all(|u| u.dependencies.is_none()));
    // Setting an input between steps changes no output until the next step.
    let info = InstanceInfo {
        instance_name: "deps".into(),
        kind: FmuKind::CoSimulation,
        resource_dir: None,
    };
    let mut log = Logger::silent("deps");
    let mut m = EstimatorFmu::instantiate(&info).expect("instantiate");
    m.exit_initialization_mode(&mut log).expect("initialize");
    let table = EstimatorFmu::variables();
    let reals: Vec<u32> = table
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && v.var_type == fmi2_export::VarType::Real)
        .map(|v| v.vr)
        .collect();
    let inputs: Vec<u32> = table
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.vr)
        .collect();
    let mut before = vec![0.0; reals.len()];
    m.get_real(&reals, &mut before, &mut log).expect("outputs");
    m.set_real(&inputs, &vec![0.3; inputs.len()]);
    let mut after = vec![0.0; reals.len()];
    m.get_real(&reals, &mut after, &mut log).expect("outputs");
    assert_eq!(before, after);
}
