//! The committed `modelDescription/heli/modelDescription.xml` is what heli.fmu's variable
//! declarations generate (`cargo xtask package` writes it).

use fmu_heli::fmu::HeliFmu;

#[test]
fn the_committed_model_description_is_the_generated_one() {
    let generated = fmi2_export::description::render::<HeliFmu>().expect("the declarations render");
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../modelDescription/heli/modelDescription.xml"
    );
    let committed = std::fs::read_to_string(path).expect("the committed model description");
    assert!(
        generated == committed,
        "{path} is not what the declarations generate: run `cargo xtask package` and commit it"
    );
}
