//! The built FMU loaded by the `fmi` crate, a second importer independent of fmpy: it
//! unpacks the archive, parses the model description, instantiates, steps a trip out and
//! rolls back with the FMU state.

use std::collections::BTreeMap;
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

/// Every output of `cs` now, by name: reals as exact (round-trip) text.
fn read_every_output(
    import: &Fmi2Import,
    cs: &mut fmi::fmi2::instance::InstanceCS,
) -> BTreeMap<String, String> {
    use fmi::schema::fmi2::{Causality, ScalarVariableElement};
    let mut read = BTreeMap::new();
    for v in &import.model_description().model_variables.variables {
        if v.causality != Causality::Output {
            continue;
        }
        let vr = [v.value_reference];
        let value = match v.elem {
            ScalarVariableElement::Real(_) => {
                let mut x = [0.0];
                cs.get_real(&vr, &mut x).unwrap();
                assert!(x[0].is_finite(), "{} = {}", v.name, x[0]);
                format!("{:?}", x[0])
            }
            ScalarVariableElement::Boolean(_) => {
                let mut x = [0];
                cs.get_boolean(&vr, &mut x).unwrap();
                x[0].to_string()
            }
            ScalarVariableElement::String => {
                let mut x = [std::ffi::CString::default()];
                cs.get_string(&vr, &mut x).unwrap();
                x[0].to_string_lossy().into_owned()
            }
            _ => panic!("output {} of an unexpected type", v.name),
        };
        read.insert(v.name.clone(), value);
    }
    read
}

/// The outputs the FMU computes only when they are read (the string-limit pass, the
/// friction states) are bit for bit those of an instance that reads every output after
/// every step: the same trip out at 1 ms steps in two instances, one reading everything
/// every step, the other the hook load only and everything every 37th step, after a
/// rollback and at the end.
#[test]
fn outputs_computed_when_read_equal_those_read_after_every_step() {
    let import: Fmi2Import = import::from_path(built_fmu()).expect("the fmi crate accepts the FMU");
    let (hook, load) = (vr(&import, "hook_displacement"), vr(&import, "hook_load"));
    let start = |name| {
        let mut cs = import
            .instantiate_cs(name, false, false)
            .expect("instantiate");
        cs.setup_experiment(None, 0.0, None).unwrap();
        cs.enter_initialization_mode().unwrap();
        cs.exit_initialization_mode().unwrap();
        cs
    };
    let (mut eager, mut lazy) = (start("eager"), start("lazy"));
    let h = 0.001;
    let step = |cs: &mut fmi::fmi2::instance::InstanceCS, k: usize| {
        let t = k as f64 * h;
        cs.set_real(&[hook], &[-0.5 * (t - 0.1).max(0.0)]).unwrap();
        cs.do_step(t, h, true).unwrap();
    };
    let mut compared = Vec::new();
    let mut rolled_back = false;
    let steps = 1500;
    let mut k = 0;
    while k < steps {
        step(&mut eager, k);
        step(&mut lazy, k);
        let everything = read_every_output(&import, &mut eager);
        let mut value = [0.0];
        lazy.get_real(&[load], &mut value).unwrap();
        assert_eq!(format!("{:?}", value[0]), everything["hook_load"]);
        if k % 37 == 0 || k == steps - 1 {
            assert_eq!(
                read_every_output(&import, &mut lazy),
                everything,
                "step {k}"
            );
            compared.push(everything);
        }
        k += 1;
        if k == 1000 && !rolled_back {
            // Roll both back 200 steps: the restored state's outputs are computed anew.
            let (a, b) = (
                eager.get_fmu_state().unwrap(),
                lazy.get_fmu_state().unwrap(),
            );
            for j in 1000..1200 {
                step(&mut eager, j);
                step(&mut lazy, j);
            }
            read_every_output(&import, &mut lazy);
            eager.set_fmu_state(&a).ok().unwrap();
            lazy.set_fmu_state(&b).ok().unwrap();
            assert_eq!(
                read_every_output(&import, &mut lazy),
                read_every_output(&import, &mut eager),
                "after the rollback"
            );
            rolled_back = true;
        }
    }
    // The comparison is not of constants: the outputs computed when read move.
    let (first, last) = (&compared[0], &compared[compared.len() - 1]);
    for name in [
        "max_utilisation",
        "buckling_margin_min",
        "friction_states",
        "hook_load",
    ] {
        assert_ne!(
            first[name], last[name],
            "{name} the same at the start and the end"
        );
    }
    eager.terminate().unwrap();
    lazy.terminate().unwrap();
}
