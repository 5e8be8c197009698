//! One source of truth: the checked-in `modelDescription/modelDescription.xml` is what the
//! variable table generates, and the table itself is consistent.

use dynamic_torque_drag::fmi2::model_description::model_description_xml;
use dynamic_torque_drag::fmi2::variables::{BOOLEANS, Causality, INTEGERS, REALS, STRINGS, Values};

#[test]
fn checked_in_model_description_matches_the_variable_table() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    );
    let checked_in = std::fs::read_to_string(path).expect("modelDescription.xml is checked in");
    let generated = model_description_xml();
    if std::env::var_os("DTD_BLESS").is_some() {
        std::fs::write(path, &generated).unwrap();
    } else {
        assert!(
            checked_in == generated,
            "modelDescription/modelDescription.xml drifted from src/fmi2/variables.rs: run `DTD_BLESS=1 cargo test --test fmu_description` and review the diff"
        );
    }
}

#[test]
fn value_references_and_names_are_unique() {
    let mut names: Vec<&str> = REALS.iter().map(|v| v.name).collect();
    names.extend(INTEGERS.iter().map(|v| v.name));
    names.extend(BOOLEANS.iter().map(|v| v.name));
    names.extend(STRINGS.iter().map(|v| v.name));
    let count = names.len();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), count, "duplicate variable names");
    for vrs in [
        REALS.iter().map(|v| v.vr).collect::<Vec<_>>(),
        INTEGERS.iter().map(|v| v.vr).collect(),
        BOOLEANS.iter().map(|v| v.vr).collect(),
        STRINGS.iter().map(|v| v.vr).collect(),
    ] {
        let mut sorted = vrs.clone();
        sorted.dedup();
        assert_eq!(sorted.len(), vrs.len(), "duplicate value references");
    }
}

#[test]
fn every_settable_variable_round_trips_its_default() {
    let defaults = Values::default();
    let mut values = Values::default();
    for v in REALS.iter().filter(|v| v.causality != Causality::Output) {
        let set = v.set.expect("inputs and parameters are settable");
        set(&mut values, (v.get)(&defaults))
            .unwrap_or_else(|e| panic!("{}: default refused: {e}", v.name));
        assert_eq!((v.get)(&values), (v.get)(&defaults), "{}", v.name);
    }
    for v in INTEGERS {
        (v.set.unwrap())(&mut values, (v.get)(&defaults)).unwrap();
        assert!(
            (v.set.unwrap())(&mut values, 0).is_err(),
            "{}: 0 is no item",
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
