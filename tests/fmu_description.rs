//! One source of truth: the checked-in `modelDescription/modelDescription.xml` is what the
//! variable table generates, and the table itself is consistent.

use std::path::Path;

use dynamic_torque_drag::fmi2::model_description::{
    DESCRIPTION, model_description_xml, variables_markdown,
};
use dynamic_torque_drag::fmi2::variables::{Causality, INTEGERS, REALS, Values};
use test_support::check_or_bless;

#[test]
fn checked_in_model_description_matches_the_variable_table() {
    check_or_bless(
        Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/modelDescription/modelDescription.xml"
        )),
        &model_description_xml(),
        "modelDescription/modelDescription.xml drifted from src/fmi2/variables.rs: run `DTD_BLESS=1 cargo test --test fmu_description` and review the diff",
    );
}

/// README.md's variable tables sit between a begin line and this end line.
const README_END: &str = "<!-- end of the variables table -->\n";

#[test]
fn readme_variable_tables_match_the_variable_tables() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/README.md");
    let mut readme = std::fs::read_to_string(path).expect("README.md");
    for (begin_marker, generated) in [
        (
            "<!-- variables table: generated from src/fmi2/variables.rs -->\n",
            variables_markdown(),
        ),
        (
            "<!-- variables table: generated from drawworks/src/fmi2/variables.rs -->\n",
            drawworks::fmi2::model_description::variables_markdown(),
        ),
    ] {
        let begin = readme
            .find(begin_marker)
            .unwrap_or_else(|| panic!("README has the marker {begin_marker}"))
            + begin_marker.len();
        let end = begin
            + readme[begin..]
                .find(README_END)
                .expect("README has the end marker");
        readme = format!("{}{generated}{}", &readme[..begin], &readme[end..]);
    }
    check_or_bless(
        Path::new(path),
        &readme,
        "README.md's variable tables drifted from src/fmi2/variables.rs or drawworks/src/fmi2/variables.rs: run `DTD_BLESS=1 cargo test --test fmu_description` and review the diff",
    );
}

#[test]
fn every_parameter_has_a_range_holding_its_default() {
    let problems = DESCRIPTION.range_problems();
    assert!(problems.is_empty(), "{problems:#?}");
}

#[test]
fn value_references_and_names_are_unique() {
    assert_eq!(DESCRIPTION.check_unique(), Ok(()));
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
