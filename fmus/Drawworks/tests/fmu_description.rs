//! One source of truth: the checked-in `fmus/Drawworks/modelDescription.xml` and the
//! README's Drawworks table are what the drawworks' declaration (`drawworks/src/variables.rs`)
//! generates, and the declaration itself is consistent.

use drawworks::variables::{BOOLEANS, Causality, INTEGERS, REALS, Values};
use drawworks::{Drawworks, DrawworksConfig};
use drawworks_fmu::model_description::DESCRIPTION;
use test_support::FmuFiles;

/// The FMU's generated files, checked in.
const FILES: FmuFiles = FmuFiles {
    dir: env!("CARGO_MANIFEST_DIR"),
    name: "fmus/Drawworks",
    declaration: "drawworks/src/variables.rs",
    package: "drawworks_fmu",
};

#[test]
fn checked_in_model_description_matches_the_variable_table() {
    FILES.check_model_description(&DESCRIPTION.model_description_xml());
}

#[test]
fn checked_in_fmi3_model_description_matches_the_variable_table() {
    FILES.check_fmi3_model_description(
        &drawworks_fmu::model_description::model_description_xml_fmi3(),
    );
}

#[test]
fn fmi3_value_references_are_unique_across_all_variables() {
    assert_eq!(
        fmi3::model_description::check_unique::<drawworks_fmu::instance::Instance>(),
        Ok(())
    );
}

#[test]
fn readme_variable_table_matches_the_variable_table() {
    FILES.check_readme_table(
        "Drawworks variables table",
        &DESCRIPTION.variables_markdown(),
    );
}

/// The outputs after initialization at `hook_load` [N] with `config`.
fn initialized(config: DrawworksConfig, hook_load: f64) -> Values {
    let mut dw = Drawworks::new(config.clone()).unwrap();
    dw.initialize(hook_load).unwrap();
    Values {
        config,
        hook_load,
        outputs: *dw.outputs(),
        ..Values::default()
    }
}

#[test]
fn outputs_declared_independent_at_initialization_are() {
    // Another hook load and other parameters (lines, sheaves, block mass, line).
    let other = DrawworksConfig {
        lines: 8,
        sheave_efficiency: 0.95,
        travelling_mass: 20e3,
        line_stiffness: 5e6,
        ..DrawworksConfig::default()
    };
    let (a, b) = (
        initialized(DrawworksConfig::default(), 0.0),
        initialized(other, 1.5e6),
    );
    let reals = REALS
        .iter()
        .map(|v| (v.name, v.details, (v.get)(&a) == (v.get)(&b)));
    let booleans = BOOLEANS
        .iter()
        .map(|v| (v.name, v.details, (v.get)(&a) == (v.get)(&b)));
    let declared: Vec<_> = reals
        .chain(booleans)
        .filter(|(_, details, _)| details.initial_depends_on.is_some())
        .collect();
    assert_eq!(declared.len(), 8, "{declared:?}");
    for (name, details, same) in declared {
        assert_eq!(
            details.initial_depends_on,
            Some(&[][..]),
            "{name}: only 'none' is declared so far"
        );
        assert!(same, "{name} is declared independent but moved");
    }
    // And a dependent one does depend: the test can fail.
    let tension = REALS
        .iter()
        .find(|v| v.name == "fast_line_tension")
        .unwrap();
    assert_ne!((tension.get)(&a), (tension.get)(&b));
}

#[test]
fn every_input_has_a_range() {
    assert!(
        REALS
            .iter()
            .filter(|v| v.causality != Causality::Output)
            .all(|v| v.range.is_some()),
        "every input has a range too"
    );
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
    let before = values.clone();
    let refusal = real("sheave_efficiency")
        .write(&mut values, 1.05)
        .unwrap_err();
    assert_eq!(
        refusal,
        "sheave_efficiency = 1.05: outside the valid range [0.5, 1]"
    );
    for bad in [f64::NAN, -1e300, 1e300, -3e7] {
        let refusal = real("hook_load").write(&mut values, bad).unwrap_err();
        assert!(
            refusal.starts_with("hook_load = ")
                && refusal.contains("outside the valid range [-2e7, 2e7] N"),
            "{refusal}"
        );
        assert!(refusal.len() < 100, "{refusal}");
    }
    for (name, bad) in [
        ("wob_setpoint", -1.0),
        ("hook_speed_command", f64::INFINITY),
    ] {
        let refusal = real(name).write(&mut values, bad).unwrap_err();
        assert!(refusal.starts_with(&format!("{name} = ")), "{refusal}");
    }
    for lines in [0, -3, 25] {
        let refusal = integer("lines").write(&mut values, lines).unwrap_err();
        assert!(refusal.starts_with("lines = "), "{refusal}");
    }
    assert_eq!(
        values.config, before.config,
        "a refused value changes nothing"
    );
    let warning = real("sheave_efficiency")
        .write(&mut values, 0.8)
        .unwrap()
        .expect("a suspicious value warns");
    assert!(warning.contains("suspicious"), "{warning}");
    assert!(
        REALS
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .all(|v| v.set.is_none())
    );
}
