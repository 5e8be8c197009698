//! The checked-in `fmus/Heave/modelDescription.xml` is what the declaration
//! (`drawworks/src/heave.rs`) generates.

use heave_fmu::model_description::DESCRIPTION;
use test_support::FmuFiles;

#[test]
fn checked_in_model_description_matches_the_variable_table() {
    FmuFiles {
        dir: env!("CARGO_MANIFEST_DIR"),
        name: "fmus/Heave",
        declaration: "drawworks/src/heave.rs",
        package: "heave_fmu",
    }
    .check_model_description(&DESCRIPTION.model_description_xml());
    DESCRIPTION.check_unique().unwrap();
    assert!(
        DESCRIPTION.range_problems().is_empty(),
        "{:?}",
        DESCRIPTION.range_problems()
    );
    assert!(DESCRIPTION.undefined_units().is_empty());
}
