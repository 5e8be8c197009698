//! One source of truth: the checked-in `fmus/DynamicTorqueDrag/modelDescription.xml` and
//! the README's variables table are what the string model's declaration
//! (`src/variables.rs`) generates, and the declaration itself is consistent.

use dynamic_torque_drag::variables::{Causality, INTEGERS, REALS, Values};
use dynamic_torque_drag_fmu::model_description::DESCRIPTION;
use test_support::FmuFiles;

/// The FMU's generated files, checked in.
const FILES: FmuFiles = FmuFiles {
    dir: env!("CARGO_MANIFEST_DIR"),
    name: "fmus/DynamicTorqueDrag",
    declaration: "src/variables.rs",
    package: "dynamic_torque_drag_fmu",
};

#[test]
fn checked_in_model_description_matches_the_variable_table() {
    FILES.check_model_description(&DESCRIPTION.model_description_xml());
}

#[test]
fn checked_in_fmi3_model_description_matches_the_variable_table() {
    FILES.check_fmi3_model_description(
        &dynamic_torque_drag_fmu::model_description::model_description_xml_fmi3(),
    );
}

#[test]
fn fmi3_value_references_are_unique_across_all_variables() {
    assert_eq!(
        fmi3::model_description::check_unique::<dynamic_torque_drag_fmu::instance::Instance>(),
        Ok(())
    );
}

#[test]
fn readme_variable_table_matches_the_variable_table() {
    FILES.check_readme_table("variables table", &DESCRIPTION.variables_markdown());
}

#[test]
fn every_settable_variable_round_trips_its_default() {
    let defaults = Values::default();
    let mut values = Values::default();
    for v in REALS.iter().filter(|v| v.causality != Causality::Output) {
        v.write(&mut values, (v.get)(&defaults))
            .unwrap_or_else(|e| panic!("{}: default refused: {e}", v.name));
        assert_eq!((v.get)(&values), (v.get)(&defaults), "{}", v.name);
    }
    for v in INTEGERS {
        v.write(&mut values, (v.get)(&defaults)).unwrap();
        if v.name == "stands_removed" {
            // A count, not an Enumeration: 0 (none taken off) is its default.
            continue;
        }
        let refused = v.write(&mut values, 0).unwrap_err();
        assert!(
            refused.contains("outside the valid range"),
            "{}: 0 is no item: {refused}",
            v.name
        );
    }
    assert!(
        REALS
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .all(|v| v.set.is_none())
    );
}
