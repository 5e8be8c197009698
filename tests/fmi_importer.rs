//! The built FMU loaded by the `fmi` crate, a second importer independent of fmpy: it
//! unpacks the archive, parses the model description, instantiates, steps a trip out and
//! rolls back with the FMU state.

use std::path::Path;
use std::process::Command;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::import;
use fmi::traits::{FmiImport, FmiStatus};

fn built_fmu() -> std::path::PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let status = Command::new(env!("CARGO"))
        .args(["run", "--release", "-q", "-p", "fmu_build"])
        .current_dir(root)
        .status()
        .expect("run fmu_build");
    assert!(status.success(), "fmu_build failed");
    root.join("target/fmu/DynamicTorqueDrag.fmu")
}

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("variable {name}"))
        .value_reference
}

#[test]
fn fmi_crate_runs_a_trip_out_and_rolls_back() {
    let import: Fmi2Import = import::from_path(built_fmu()).expect("the fmi crate accepts the FMU");
    assert_eq!(import.model_description().fmi_version, "2.0");
    let (hook, load) = (vr(&import, "hook_displacement"), vr(&import, "hook_load"));
    let mut cs = import
        .instantiate_cs("fmi-crate", false, true)
        .expect("instantiate");
    cs.setup_experiment(None, 0.0, None).unwrap();
    cs.enter_initialization_mode().unwrap();
    cs.exit_initialization_mode().unwrap();
    let mut value = [0.0];
    cs.get_real(&[load], &mut value).unwrap();
    let initial = value[0];
    let h = 0.01;
    let step = |cs: &mut fmi::fmi2::instance::InstanceCS, k: usize| {
        let t = k as f64 * h;
        cs.set_real(&[hook], &[-0.5 * (t - 1.0).max(0.0)]).unwrap();
        cs.do_step(t, h, true).unwrap();
        let mut v = [0.0];
        cs.get_real(&[load], &mut v).unwrap();
        v[0]
    };
    for k in 0..400 {
        step(&mut cs, k);
    }
    let state = cs.get_fmu_state().expect("FMU state");
    let ahead: Vec<f64> = (400..500).map(|k| step(&mut cs, k)).collect();
    cs.set_fmu_state(&state).ok().expect("restore");
    let again: Vec<f64> = (400..500).map(|k| step(&mut cs, k)).collect();
    assert_eq!(ahead, again, "rollback repeats bit-identically");
    // Sanity of the values this importer read: finite, and a trip out stays within 20%
    // of the initial (pick-up at rest) load.
    assert!(ahead.iter().all(|x| x.is_finite()));
    assert!(
        (ahead[99] - initial).abs() < 0.2 * initial,
        "{} vs {initial}",
        ahead[99]
    );
    cs.terminate().unwrap();
}
