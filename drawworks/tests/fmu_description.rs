//! One source of truth: the checked-in `drawworks/modelDescription.xml` is what the
//! Drawworks FMU's variables table generates, and the table itself is consistent.

use std::path::Path;

use drawworks::fmi2::model_description::{DESCRIPTION, model_description_xml};
use drawworks::fmi2::variables::{Causality, INTEGERS, REALS, Values};
use test_support::check_or_bless;

#[test]
fn checked_in_model_description_matches_the_variable_table() {
    check_or_bless(
        Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription.xml")),
        &model_description_xml(),
        "drawworks/modelDescription.xml drifted from drawworks/src/fmi2/variables.rs: run `DTD_BLESS=1 cargo test -p drawworks --test fmu_description` and review the diff",
    );
}

#[test]
fn value_references_and_names_are_unique() {
    assert_eq!(DESCRIPTION.check_unique(), Ok(()));
}

#[test]
fn every_parameter_round_trips_its_default_and_impossible_values_are_refused() {
    let defaults = Values::default();
    let mut values = Values::default();
    for v in REALS.iter().filter(|v| v.causality != Causality::Output) {
        let set = v.set.expect("inputs and parameters are settable");
        set(&mut values, (v.get)(&defaults))
            .unwrap_or_else(|e| panic!("{}: default refused: {e}", v.name));
        assert_eq!((v.get)(&values), (v.get)(&defaults), "{}", v.name);
    }
    let real = |name: &str| REALS.iter().find(|v| v.name == name).unwrap();
    let integer = |name: &str| INTEGERS.iter().find(|v| v.name == name).unwrap();
    let refusal = (real("sheave_efficiency").set.unwrap())(&mut values, 1.05).unwrap_err();
    assert!(refusal.contains("sheave_efficiency"), "{refusal}");
    let refusal = (real("hook_load").set.unwrap())(&mut values, f64::NAN).unwrap_err();
    assert!(refusal.contains("hook_load"), "{refusal}");
    for lines in [0, -3] {
        let refusal = (integer("lines").set.unwrap())(&mut values, lines).unwrap_err();
        assert!(refusal.contains("lines"), "{refusal}");
    }
    assert!(
        REALS
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .all(|v| v.set.is_none())
    );
}
