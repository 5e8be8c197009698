//! Speed through the real FMU (issue 10), loaded by the `fmi` crate: the paper's trip-out
//! case at 10 ms and 1 ms communication steps, and turning at 60 rpm at 10 ms, against the
//! physics alone, all in the same run, and the cost per `fmi2DoStep` beyond the physics. "Physics alone" is the library
//! advancing the same time steps in calls of 1 s, so that its per-call work (outputs,
//! friction-state classification) is spread over 5000 time steps. Each figure is the
//! smallest CPU time of the thread over a few repetitions (the machine is shared).
//!
//! `cargo run --release -p fmu_build && cargo run --release --example fmu_bench [FMU]`
//! (another FMU file, say an earlier build, in place of the one just built).

use std::ffi::CString;
use std::path::Path;

use dynamic_torque_drag::kernel::thread_cpu_time;
use dynamic_torque_drag::scenario::HookProfile;
use dynamic_torque_drag::{ModelConfig, StepInput};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::import;
use fmi::schema::fmi2::{Causality, ScalarVariableElement};
use fmi::traits::FmiImport;

/// The bench's hook motion: 10 m up over 20 s from 5 s, 2 s ramps.
const HOOK: HookProfile = HookProfile::Trapezoidal {
    distance: -10.0,
    start: 5.0,
    duration: 20.0,
    ramp_time: 2.0,
};
/// Simulated time of every run [s].
const DURATION: f64 = 20.0;
/// Repetitions of every run; the fastest counts.
const REPEATS: usize = 3;
/// Top-drive speed of the turning runs [rpm], reached over the first 2 s.
const RPM: f64 = 60.0;

/// Top-drive speed at `t` of a run turning at `rpm` [rad/s].
fn top_drive(rpm: f64, t: f64) -> f64 {
    rpm * std::f64::consts::TAU / 60.0 * (t / 2.0).min(1.0)
}

fn cpu() -> f64 {
    thread_cpu_time().expect("the thread's CPU time (clock_gettime)")
}

/// What the master reads after every step.
#[derive(Clone, Copy, PartialEq)]
enum Reads {
    /// The hook load only, as a drawworks coupling does.
    HookLoad,
    /// Every output, as an observer that records everything does.
    Everything,
}

/// The output value references of `import`: (reals, booleans, strings).
fn outputs(import: &Fmi2Import) -> (Vec<u32>, Vec<u32>, Vec<u32>) {
    let mut found = (Vec::new(), Vec::new(), Vec::new());
    for v in &import.model_description().model_variables.variables {
        if v.causality != Causality::Output {
            continue;
        }
        match v.elem {
            ScalarVariableElement::Real(_) => found.0.push(v.value_reference),
            ScalarVariableElement::Boolean(_) => found.1.push(v.value_reference),
            ScalarVariableElement::String => found.2.push(v.value_reference),
            _ => panic!("output {} of an unexpected type", v.name),
        }
    }
    found
}

/// CPU time [s] of [`DURATION`] through the FMU at steps of `h`, turning at `rpm`,
/// reading `reads`.
fn through_fmu(import: &Fmi2Import, h: f64, rpm: f64, reads: Reads) -> f64 {
    let vr = |name: &str| {
        let vars = &import.model_description().model_variables.variables;
        vars.iter()
            .find(|v| v.name == name)
            .expect(name)
            .value_reference
    };
    let (hook, speed, load) = (
        vr("hook_displacement"),
        vr("top_drive_speed"),
        vr("hook_load"),
    );
    let (reals, booleans, strings) = match reads {
        Reads::HookLoad => (vec![load], Vec::new(), Vec::new()),
        Reads::Everything => outputs(import),
    };
    let mut real_values = vec![0.0; reals.len()];
    let mut boolean_values = vec![0; booleans.len()];
    let mut string_values = vec![CString::default(); strings.len()];
    let mut cs = import
        .instantiate_cs("bench", false, false)
        .expect("instantiate");
    cs.setup_experiment(None, 0.0, None).unwrap();
    cs.enter_initialization_mode().unwrap();
    cs.exit_initialization_mode().unwrap();
    let steps = (DURATION / h).round() as usize;
    let started = cpu();
    for k in 0..steps {
        let t = k as f64 * h;
        let inputs = [HOOK.kinematics(t + h).0, top_drive(rpm, t + h)];
        cs.set_real(&[hook, speed], &inputs).unwrap();
        cs.do_step(t, h, true).unwrap();
        cs.get_real(&reals, &mut real_values).unwrap();
        if reads == Reads::Everything {
            cs.get_boolean(&booleans, &mut boolean_values).unwrap();
            cs.get_string(&strings, &mut string_values).unwrap();
        }
    }
    let spent = cpu() - started;
    assert!(real_values.iter().all(|x| x.is_finite()));
    cs.terminate().unwrap();
    spent
}

/// CPU time [s] of the physics alone, turning at `rpm`: the library advancing the same
/// time steps in calls of 1 s.
fn physics_alone(rpm: f64) -> f64 {
    let mut sim = ModelConfig::default().build(Path::new("."), 0.0).unwrap();
    let h = 1.0;
    let started = cpu();
    for k in 0..(DURATION / h).round() as usize {
        let t = k as f64 * h;
        let input = StepInput {
            top_drive_speed: top_drive(rpm, t + h),
            ..StepInput::ramp_to(HOOK.kinematics(t + h).0, 0.0)
        };
        sim.advance(h, &input).unwrap();
    }
    let spent = cpu() - started;
    assert!(sim.outputs().hook_load.is_finite());
    spent
}

/// Smallest of [`REPEATS`] runs of `run` [s].
fn fastest(mut run: impl FnMut() -> f64) -> f64 {
    (0..REPEATS).map(|_| run()).fold(f64::INFINITY, f64::min)
}

fn main() {
    let built = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmu/DynamicTorqueDrag.fmu");
    let fmu = std::env::args_os().nth(1).map_or(built, Into::into);
    let import: Fmi2Import = import::from_path(&fmu).expect("built FMU");
    println!("{}", fmu.display());
    println!(
        "paper trip out, {DURATION} s simulated, dt 2e-4 s, ds 9 m; CPU time of the thread, fastest of {REPEATS}"
    );
    for rpm in [0.0, RPM] {
        let turning = if rpm == 0.0 {
            String::new()
        } else {
            format!(", {rpm} rpm")
        };
        let physics = fastest(|| physics_alone(rpm));
        println!(
            "  {:<44} {physics:>7.3} s CPU {:>6.0}x real time",
            format!("physics alone (library, 1 s calls){turning}"),
            DURATION / physics
        );
        let cases = if rpm == 0.0 {
            vec![
                (0.01, Reads::HookLoad, "hook_load read"),
                (0.01, Reads::Everything, "every output read"),
                (0.001, Reads::HookLoad, "hook_load read"),
                (0.001, Reads::Everything, "every output read"),
            ]
        } else {
            vec![(0.01, Reads::HookLoad, "hook_load read")]
        };
        for (h, reads, what) in cases {
            let fmu = fastest(|| through_fmu(&import, h, rpm, reads));
            let steps = DURATION / h;
            println!(
                "  {:<44} {fmu:>7.3} s CPU {:>6.0}x real time; beyond the physics {:>6.2} us per fmi2DoStep",
                format!("FMU, {} ms steps{turning}, {what}", h * 1e3),
                DURATION / fmu,
                (fmu - physics) / steps * 1e6
            );
        }
    }
}
