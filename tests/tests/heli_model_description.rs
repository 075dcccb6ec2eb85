//! The generated `modelDescription/heli/modelDescription.xml`, read back, against the variable
//! table of heli.fmu: one source of truth, enforced.

use std::collections::BTreeSet;
use std::str::FromStr;

use fmi2_export::{Causality, Fmi2Model, FmuKind, InstanceInfo, Logger};
use fmu_heli::fmu::HeliFmu;
use testbed_tests::model_description::{
    self, ModelDescription, assert_agrees_with_table, assert_header,
};
use testbed_tests::workspace_root;
use xcell::state::{N_PLANT, STATE_NAMES};

fn facts() -> ModelDescription {
    let path = workspace_root().join("modelDescription/heli/modelDescription.xml");
    model_description::parse(&std::fs::read_to_string(path).expect("read the model description"))
}

#[test]
fn header_matches_the_rust_model() {
    let f = facts();
    assert_header(
        &f,
        HeliFmu::GUID,
        &["heli", "heli"],
        HeliFmu::LOG_CATEGORIES,
    );
    let cap = |elem: &str, key: &str| f.capability(elem, key);
    for elem in ["ModelExchange", "CoSimulation"] {
        assert_eq!(cap(elem, "canGetAndSetFMUstate"), Some("true"), "{elem}");
        assert_eq!(cap(elem, "canSerializeFMUstate"), Some("true"), "{elem}");
        assert_eq!(
            cap(elem, "canNotUseMemoryManagementFunctions"),
            Some("true"),
            "{elem}"
        );
        assert_eq!(cap(elem, "providesDirectionalDerivative"), None, "{elem}");
    }
    assert_eq!(cap("CoSimulation", "canInterpolateInputs"), Some("false"));
    const { assert!(HeliFmu::SUPPORTS_MODEL_EXCHANGE && HeliFmu::SUPPORTS_CO_SIMULATION) };
}

#[test]
fn every_variable_agrees_with_the_rust_table() {
    assert_agrees_with_table(&facts(), HeliFmu::variables());
}

#[test]
fn model_structure_lists_outputs_states_and_initial_unknowns() {
    let f = facts();
    let outputs: Vec<usize> = f
        .variables
        .iter()
        .filter(|v| v.causality == "output")
        .map(|v| v.index)
        .collect();
    assert_eq!(
        f.outputs.iter().map(|u| u.index).collect::<Vec<_>>(),
        outputs
    );
    // The derivatives, in the order of the Model Exchange state vector.
    let ders: Vec<usize> = STATE_NAMES
        .iter()
        .map(|s| {
            f.variable(&format!("der({s})"))
                .expect("derivative variable")
                .index
        })
        .collect();
    assert_eq!(
        f.derivatives.iter().map(|u| u.index).collect::<Vec<_>>(),
        ders
    );
    for (k, s) in STATE_NAMES.iter().enumerate() {
        let der = &f.variables[ders[k] - 1];
        assert_eq!(der.derivative, f.variable(s).map(|v| v.index), "der({s})");
    }
    // FMPy's rule: outputs with initial approx/calculated, calculated parameters, and the
    // states and derivatives that are not exact, in ascending order.
    let expected: Vec<usize> = f
        .variables
        .iter()
        .filter(|v| {
            let calc = v.initial.as_deref().is_none_or(|i| i != "exact");
            (v.causality == "output" && calc)
                || v.causality == "calculatedParameter"
                || (STATE_NAMES.contains(&v.name.as_str()) && calc)
                || v.derivative.is_some()
        })
        .map(|v| v.index)
        .collect();
    assert_eq!(
        f.initial_unknowns
            .iter()
            .map(|u| u.index)
            .collect::<Vec<_>>(),
        expected
    );
}

/// Inputs and states each output and derivative is found to depend on, by perturbing every
/// known at several operating points through the model's own interface.
fn measured_dependencies(f: &ModelDescription) -> Vec<(usize, BTreeSet<usize>)> {
    let inputs: Vec<(usize, u32, f64)> = f
        .variables
        .iter()
        .filter(|v| v.causality == "input")
        .map(|v| {
            (
                v.index,
                v.vr,
                v.start
                    .as_deref()
                    .and_then(|s| s.parse().ok())
                    .unwrap_or(0.0),
            )
        })
        .collect();
    let unknowns: Vec<(usize, u32)> = f
        .outputs
        .iter()
        .chain(&f.derivatives)
        .map(|u| (u.index, f.variables[u.index - 1].vr))
        .collect();
    let state_index: Vec<usize> = STATE_NAMES
        .iter()
        .map(|s| f.variable(s).expect("state variable").index)
        .collect();
    let vrs: Vec<u32> = unknowns.iter().map(|u| u.1).collect();
    let input_vrs: Vec<u32> = inputs.iter().map(|i| i.1).collect();
    let mut deps = vec![BTreeSet::new(); unknowns.len()];
    let mut log = Logger::silent("dependencies");
    for (k, speed) in [0.0, 5.0, 10.0, 20.0].into_iter().enumerate() {
        let info = InstanceInfo {
            instance_name: "dependencies".into(),
            kind: FmuKind::ModelExchange,
            resource_dir: None,
        };
        let mut m = HeliFmu::instantiate(&info).expect("instantiate");
        let speed_vr = f.variable("trim_speed").expect("trim_speed").vr;
        m.set_real(&[speed_vr], &[speed]);
        m.exit_initialization_mode(&mut log).expect("trim");
        let mut x0 = vec![0.0; N_PLANT];
        m.get_continuous_states(&mut x0);
        // A generic point near trim, so that no dependency vanishes by symmetry.
        for (i, x) in x0.iter_mut().enumerate() {
            *x += 1e-3
                * (((i * 7 + k * 3) % 11) as f64 - 5.0)
                * if STATE_NAMES[i] == "Omega" { 10.0 } else { 1.0 };
        }
        let u0: Vec<f64> = inputs
            .iter()
            .enumerate()
            .map(|(i, inp)| inp.2 + 0.01 * (((i + k) % 5) as f64 - 2.0))
            .collect();
        let mut eval = |x: &[f64], u: &[f64]| {
            m.set_real(&input_vrs, u);
            m.set_continuous_states(x);
            let mut out = vec![0.0; vrs.len()];
            m.get_real(&vrs, &mut out, &mut log).expect("get");
            out
        };
        let base = eval(&x0, &u0);
        let mut record = |out: &[f64], known: usize| {
            for (j, (o, b)) in out.iter().zip(&base).enumerate() {
                if (o - b).abs() > 1e-13 * b.abs().max(1.0) {
                    deps[j].insert(known);
                }
            }
        };
        for s in 0..N_PLANT {
            let mut x = x0.clone();
            x[s] += 1e-5 * x0[s].abs().max(1.0);
            record(&eval(&x, &u0), state_index[s]);
        }
        for (i, inp) in inputs.iter().enumerate() {
            let mut u = u0.clone();
            u[i] += 1e-5;
            record(&eval(&x0, &u), inp.0);
        }
    }
    unknowns.iter().map(|u| u.0).zip(deps).collect()
}

#[test]
fn declared_dependencies_match_the_measured_ones() {
    let f = facts();
    let inputs: BTreeSet<usize> = f
        .variables
        .iter()
        .filter(|v| v.causality == "input")
        .map(|v| v.index)
        .collect();
    let declared: Vec<&testbed_tests::model_description::Unknown> =
        f.outputs.iter().chain(&f.derivatives).collect();
    for ((index, measured), unknown) in measured_dependencies(&f).iter().zip(declared) {
        let name = &f.variables[index - 1].name;
        let listed: BTreeSet<usize> = unknown
            .dependencies
            .clone()
            .unwrap_or_else(|| panic!("{name}: dependencies must be declared"))
            .into_iter()
            .collect();
        for m in measured {
            assert!(
                listed.contains(m),
                "{name} depends on {} but does not declare it",
                f.variables[m - 1].name
            );
        }
        // Feedthrough from inputs must be exact, or a master sees loops that are not there.
        let listed_inputs: BTreeSet<&usize> = listed.intersection(&inputs).collect();
        let measured_inputs: BTreeSet<&usize> = measured.intersection(&inputs).collect();
        assert_eq!(
            listed_inputs, measured_inputs,
            "{name}: direct feedthrough from inputs"
        );
    }
}

#[test]
fn rust_fmi_parses_the_model_description() {
    let path = workspace_root().join("modelDescription/heli/modelDescription.xml");
    let xml = std::fs::read_to_string(path).expect("read");
    let md = fmi_schema::fmi2::Fmi2ModelDescription::from_str(&xml)
        .expect("rust-fmi's strict parser accepts it");
    assert_eq!(md.guid, HeliFmu::GUID);
    assert_eq!(md.num_states(), HeliFmu::N_STATES);
    assert_eq!(
        md.model_variables
            .variables
            .iter()
            .filter(|v| v.causality == fmi_schema::fmi2::Causality::Input)
            .count(),
        HeliFmu::variables()
            .variables()
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .count()
    );
}
