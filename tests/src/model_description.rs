//! The generated `modelDescription.xml` files, read with the project's one reader
//! (`master::fmu::description`), against the Rust side they are generated from.

use fmi2_export::{Start, VarType, VariableTable};
pub use master::fmu::description::{ModelDescription, Unknown, Variable};

/// Parses a model description the tests know to be well formed.
pub fn parse(xml: &str) -> ModelDescription {
    ModelDescription::parse(xml).expect("well-formed model description")
}

/// The header facts every FMU of the project shares: `guid`, FMI 2.0, the interfaces'
/// model identifiers in order, and the standard log categories followed by `own_categories`.
pub fn assert_header(
    md: &ModelDescription,
    guid: &str,
    identifiers: &[&str],
    own_categories: &[&str],
) {
    assert_eq!(md.guid, guid);
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_identifiers(), identifiers);
    let mut categories: Vec<&str> = fmi2_export::logger::STANDARD_CATEGORIES.to_vec();
    categories.extend_from_slice(own_categories);
    assert_eq!(md.log_categories, categories);
}

/// Every variable of `f` equals its declaration in `table`, in order: name, value reference,
/// type, causality, variability, description, initial, start, bounds, unit and derivative.
pub fn assert_agrees_with_table(f: &ModelDescription, table: &VariableTable) {
    assert!(table.problems().is_empty(), "{:?}", table.problems());
    let rust = table.variables();
    assert_eq!(f.variables.len(), rust.len(), "number of variables");
    for (x, r) in f.variables.iter().zip(rust) {
        let at = format!("variable {} ({})", x.index, r.name);
        assert_eq!(
            x.name, r.name,
            "{at}: name (order matters: ModelStructure uses indices)"
        );
        assert_eq!(x.vr, r.vr, "{at}: valueReference");
        assert_eq!(x.var_type.name(), r.var_type.name(), "{at}: type");
        assert_eq!(x.causality, r.causality.name(), "{at}: causality");
        assert_eq!(x.variability, r.variability.name(), "{at}: variability");
        assert_eq!(
            x.description.as_deref().unwrap_or_default(),
            r.description,
            "{at}: description"
        );
        let xml_initial = x
            .initial
            .clone()
            .or_else(|| r.effective_initial().map(|i| i.name().to_owned()));
        assert_eq!(
            xml_initial.as_deref(),
            r.effective_initial().map(|i| i.name()),
            "{at}: initial"
        );
        let start = match r.start {
            None => None,
            Some(Start::Real(v)) => Some(v.to_string()),
            Some(Start::Integer(v)) => Some(v.to_string()),
            Some(Start::Boolean(v)) => Some(v.to_string()),
            Some(Start::String(v)) => Some(v.to_owned()),
        };
        match (&x.start, &start) {
            (Some(a), Some(b)) if r.var_type == VarType::Real => {
                let (a, b): (f64, f64) = (
                    a.parse().expect("numeric start"),
                    b.parse().expect("numeric start"),
                );
                assert_eq!(a, b, "{at}: start");
            }
            (a, b) => assert_eq!(a, b, "{at}: start"),
        }
        if r.var_type != VarType::Boolean {
            assert_eq!(x.min, r.min, "{at}: min");
            assert_eq!(x.max, r.max, "{at}: max");
        }
        assert_eq!(x.unit.as_deref(), r.unit, "{at}: unit");
        let state_index = r.derivative_of.and_then(|vr| {
            rust.iter()
                .position(|s| s.vr == vr && s.var_type == VarType::Real)
                .map(|i| i + 1)
        });
        assert_eq!(x.derivative, state_index, "{at}: derivative");
        if let Some(u) = &x.unit {
            assert!(
                f.units.contains(u),
                "{at}: unit {u} is not in UnitDefinitions"
            );
        }
    }
}
