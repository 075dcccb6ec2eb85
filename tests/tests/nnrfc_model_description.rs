//! The generated `modelDescription/nnrfc/modelDescription.xml`, read back, against the variable
//! table of nnrfc.fmu, and its model structure against the law: an output listed as
//! depending on an input moves when that input moves, and one not listed does not.

use fmi2_export::{Causality, Fmi2Model, FmuKind, InstanceInfo, Logger, VarType};
use fmu_nnrfc::fmu::NnrfcFmu;
use testbed_tests::model_description::{
    self, ModelDescription, assert_agrees_with_table, assert_header,
};
use testbed_tests::workspace_root;

fn facts() -> ModelDescription {
    let path = workspace_root().join("modelDescription/nnrfc/modelDescription.xml");
    model_description::parse(&std::fs::read_to_string(path).expect("read the model description"))
}

#[test]
fn header_matches_the_rust_model() {
    let f = facts();
    assert_header(&f, NnrfcFmu::GUID, &["nnrfc"], NnrfcFmu::LOG_CATEGORIES);
    let cap = |key: &str| f.capability("CoSimulation", key);
    assert_eq!(cap("providesDirectionalDerivative"), Some("true"));
    assert_eq!(cap("canGetAndSetFMUstate"), Some("true"));
    assert_eq!(cap("canSerializeFMUstate"), Some("true"));
}

#[test]
fn every_variable_agrees_with_the_rust_table() {
    assert_agrees_with_table(&facts(), NnrfcFmu::variables());
}

#[test]
fn declared_dependencies_are_the_measured_ones() {
    let f = facts();
    let table = NnrfcFmu::variables();
    let info = InstanceInfo {
        instance_name: "deps".into(),
        kind: FmuKind::CoSimulation,
        resource_dir: None,
    };
    let mut log = Logger::silent("deps");
    let mut m = NnrfcFmu::instantiate(&info).expect("instantiate");
    // The declarations hold for every setting: with the low-pass on the adaptive output off,
    // the network's output (a function of the attitude, rates and flapping of both axes)
    // feeds straight through to the cyclic; at the default 30 rad/s it enters only through
    // the filter's state, and some declared dependencies are then flat.
    let bandwidth = table
        .by_name("adaptive_bandwidth")
        .expect("adaptive_bandwidth")
        .vr;
    m.set_real(&[bandwidth], &[0.0]);
    m.exit_initialization_mode(&mut log).expect("initialize");
    // Inputs at trim with offsets, and some steps so that the network has weights.
    let real_inputs: Vec<&fmi2_export::VariableSpec> = table
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Input && v.var_type == VarType::Real)
        .collect();
    let base: Vec<f64> = (0..real_inputs.len())
        .map(|i| 0.01 * (i as f64 + 1.0) * if i % 2 == 0 { 1.0 } else { -1.0 })
        .collect();
    let vrs: Vec<u32> = real_inputs.iter().map(|v| v.vr).collect();
    m.set_real(&vrs, &base);
    for k in 0..50 {
        m.do_step(k as f64 * 0.02, 0.02, &mut log).expect("step");
    }
    let index_of = |vr: u32, ty: VarType| {
        f.variables
            .iter()
            .zip(table.variables())
            .find(|(_, r)| r.vr == vr && r.var_type == ty)
            .map(|(x, _)| x.index)
            .expect("listed")
    };
    for unknown in &f.outputs {
        let spec = &table.variables()[unknown.index - 1];
        if spec.var_type != VarType::Real {
            continue;
        }
        let declared = unknown.dependencies.clone().unwrap_or_default();
        let read = |m: &mut NnrfcFmu, log: &mut Logger| {
            let mut v = [0.0];
            m.get_real(&[spec.vr], &mut v, log).expect("output");
            v[0]
        };
        let y0 = read(&mut m, &mut log);
        for (i, input) in real_inputs.iter().enumerate() {
            let mut x = base.clone();
            x[i] += 1e-3;
            m.set_real(&vrs, &x);
            let moved = read(&mut m, &mut log) != y0;
            m.set_real(&vrs, &base);
            let listed = declared.contains(&index_of(input.vr, VarType::Real));
            // Estimates enter the law through the state: never a direct dependency.
            if input.name.starts_with(|c: char| c.is_ascii_uppercase()) {
                assert!(!moved, "{} moved with estimate {}", spec.name, input.name);
            } else if spec.name.starts_with("hedge.") {
                // Zero away from the cyclic limit: structurally dependent, locally flat.
                assert!(
                    !moved || listed,
                    "{} on {}: moved but not listed",
                    spec.name,
                    input.name
                );
            } else {
                assert_eq!(
                    moved, listed,
                    "{} on {}: moved {moved}, listed {listed}",
                    spec.name, input.name
                );
            }
        }
    }
}
