//! `dtd`: the command-line tool. Runs a scenario file with the same solver the FMU uses,
//! writes CSV and PNG results, prints static soft-string loads, and benchmarks the solver.

mod plot;

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use clap::{Parser, Subcommand};
use dynamic_torque_drag::fluid::StandpipeWatch;
use dynamic_torque_drag::kernel::{self, Kernel};
use dynamic_torque_drag::models::{StaticMode, static_hook_load, static_surface_torque};
use dynamic_torque_drag::rig::RigFile;
use dynamic_torque_drag::scenario::{
    HookProfile, RotationProfile, Scenario, ScenarioFile, WobProfile,
};
use dynamic_torque_drag::solver::CFL_SAFETY;
use dynamic_torque_drag::{FrictionModel, ModelConfig, Simulation};

#[derive(Parser)]
#[command(
    name = "dtd",
    version,
    about = "Dynamic torque and drag of a drill string"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario: writes timeseries.csv, profile.csv (with buckling and strength),
    /// hook_load.png, profile.png and, when the string turns, torque.png.
    Run {
        /// Scenario TOML file (see scenarios/).
        scenario: PathBuf,
        /// Output folder (created if missing).
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// Couple the drawworks and the string in-process, step by step, on a rig scenario
    /// (see scenarios/rig/): writes timeseries.csv and rig.png (and drilling.png when
    /// the bit reaches bottom).
    Rig {
        /// Rig scenario TOML file.
        scenario: PathBuf,
        /// Output folder (created if missing).
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// Print the static soft-string hook loads (pick-up, slack-off, rotating) of a scenario's model.
    Static {
        /// Scenario TOML file.
        scenario: PathBuf,
    },
    /// Benchmark: the paper's 60 s trip-out case at Δt = 2e-4 s, Δs = 9 m.
    Bench {
        /// Simulated time [s].
        #[arg(long, default_value_t = 60.0)]
        duration: f64,
    },
}

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        Command::Run { scenario, out } => run(&scenario, &out),
        Command::Rig { scenario, out } => rig(&scenario, &out),
        Command::Static { scenario } => print_static(&scenario),
        Command::Bench { duration } => bench(duration),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("dtd: error: {e}");
            ExitCode::FAILURE
        }
    }
}

type CliResult = Result<(), Box<dyn std::error::Error>>;

/// Prints a run's progress on stderr with the wall time since `started`.
fn progress(started: Instant) -> impl FnMut(f64) {
    move |fraction| {
        eprintln!(
            "dtd: {:>3.0}% ({:.1} s wall)",
            fraction * 100.0,
            started.elapsed().as_secs_f64()
        )
    }
}

/// Creates the output folder `out` (and its parents).
fn create_dir(out: &Path) -> CliResult {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(())
}

/// Prints a warning naming `path` each time the standpipe pressure of `(time, pressure)`
/// samples rises above any rig's rating.
fn warn_standpipe(path: &Path, samples: impl IntoIterator<Item = (f64, f64)>) {
    let mut watch = StandpipeWatch::default();
    for (time, pressure) in samples {
        if let Some(w) = watch.observe(time, pressure) {
            eprintln!("dtd: warning: {}: {w}", path.display());
        }
    }
}

/// Loads a scenario and prints its warnings (legal but suspicious values).
fn load(path: &Path) -> Result<ScenarioFile, Box<dyn std::error::Error>> {
    let file = ScenarioFile::load(path)?;
    for w in &file.warnings {
        eprintln!("dtd: warning: {w}");
    }
    Ok(file)
}

fn run(path: &Path, out: &Path) -> CliResult {
    let file = load(path)?;
    let name = &file.scenario.name;
    eprintln!(
        "dtd: running `{name}` ({} s simulated)",
        file.scenario.duration
    );
    let started = Instant::now();
    let (series, sim) = file.run(progress(started))?;
    warn_standpipe(path, series.iter().map(|o| (o.time, o.standpipe_pressure)));
    create_dir(out)?;
    write_series(&out.join("timeseries.csv"), &series)?;
    let profile = sim.profile();
    write_profile(&out.join("profile.csv"), &profile)?;
    plot::hook_load(&out.join("hook_load.png"), name, &series)?;
    if sim.state().rotating {
        plot::torque(&out.join("torque.png"), name, &series)?;
    }
    plot::profile(
        &out.join("profile.png"),
        &format!("{name}: end of run"),
        &profile,
    )?;
    let last = series.last().expect("at least the initial sample");
    eprintln!(
        "dtd: done in {:.2} s; hook load {:.1} kN at start, {:.1} kN at the end; results in {}",
        started.elapsed().as_secs_f64(),
        series[0].hook_load / 1e3,
        last.hook_load / 1e3,
        out.display()
    );
    Ok(())
}

fn rig(path: &Path, out: &Path) -> CliResult {
    let file = RigFile::load(path)?;
    for w in &file.warnings {
        eprintln!("dtd: warning: {w}");
    }
    let name = &file.scenario.name;
    eprintln!(
        "dtd: coupling drawworks and string on `{name}` ({} s simulated)",
        file.scenario.duration
    );
    let started = Instant::now();
    let (series, rig) = file.run(progress(started))?;
    // The rig's pump rate is constant: the standpipe pressure at the end is the run's.
    let end = rig.string.outputs();
    warn_standpipe(path, [(end.time, end.standpipe_pressure)]);
    create_dir(out)?;
    write_series(&out.join("timeseries.csv"), &series)?;
    plot::rig(&out.join("rig.png"), name, &series)?;
    if series.iter().any(|s| s.on_bottom == 1 || s.tagged == 1) {
        plot::drilling(&out.join("drilling.png"), name, &series)?;
    }
    let last = series.last().expect("at least the initial sample");
    eprintln!(
        "dtd: done in {:.2} s (coupling step at most {:e} s, drawworks sub-step {:e} s); hook load {:.1} kN at start, {:.1} kN at the end, hook at {:.3} m; results in {}",
        started.elapsed().as_secs_f64(),
        rig.string.time_step(),
        rig.drawworks.internal_step(),
        series[0].hook_load / 1e3,
        last.hook_load / 1e3,
        last.hook_displacement,
        out.display()
    );
    Ok(())
}

fn write_series<T: serde::Serialize>(path: &Path, series: &[T]) -> CliResult {
    let mut w = csv::Writer::from_path(path).map_err(|e| format!("{}: {e}", path.display()))?;
    for o in series {
        w.serialize(o)?;
    }
    w.flush()?;
    Ok(())
}

fn write_profile(path: &Path, p: &dynamic_torque_drag::Profile) -> CliResult {
    let mut w = csv::Writer::from_path(path).map_err(|e| format!("{}: {e}", path.display()))?;
    w.write_record([
        "md",
        "displacement",
        "velocity",
        "effective_force",
        "contact_force",
        "friction_state",
        "friction_force",
        "torque",
        "rotary_speed",
        "friction_moment",
        "buckling_state",
        "critical_sinusoidal_load",
        "critical_helical_load",
        "buckling_margin",
        "von_mises_stress",
        "utilisation",
    ])?;
    for i in 0..p.md.len() {
        w.write_record(&[
            p.md[i].to_string(),
            p.displacement[i].to_string(),
            p.velocity[i].to_string(),
            p.effective_force[i].to_string(),
            p.contact_force[i].to_string(),
            p.friction[i].code().to_string(),
            p.friction_force[i].to_string(),
            p.torque[i].to_string(),
            p.rotary_speed[i].to_string(),
            p.friction_moment[i].to_string(),
            p.limits[i].buckling.code().to_string(),
            p.limits[i].critical_sinusoidal.to_string(),
            p.limits[i].critical_helical.to_string(),
            p.limits[i].margin.to_string(),
            p.limits[i].von_mises.to_string(),
            p.limits[i].utilisation.to_string(),
        ])?;
    }
    w.flush()?;
    Ok(())
}

fn print_static(path: &Path) -> CliResult {
    let file = load(path)?;
    let model = &file.scenario.model;
    let mesh = model.mesh(&file.base)?;
    let wob = file.scenario.wob.mean;
    let f = &model.friction;
    let friction = if f.shoe_depth > 0.0 {
        format!(
            "mu_cased = {} above the shoe at {} m MD, mu_open = {} below",
            f.mu_cased, f.shoe_depth, f.mu_open
        )
    } else {
        format!("mu_d = {}", f.mu_dynamic)
    };
    println!("static soft string, {friction}, WOB = {:.1} kN:", wob / 1e3);
    for (label, mode) in [
        ("pick-up", StaticMode::PickUp),
        ("slack-off", StaticMode::SlackOff),
        ("rotating", StaticMode::Rotating),
    ] {
        let load = static_hook_load(&mesh, mode, wob);
        println!("  {label:<10} {:>10.2} kN", load / 1e3);
    }
    let torque_on_bit = file
        .scenario
        .rotation
        .as_ref()
        .map_or(0.0, |r| r.torque_on_bit(0.0));
    let torque = static_surface_torque(&mesh, wob, torque_on_bit);
    println!(
        "  rotating surface torque {:>7.2} kN·m (soft string, torque on bit {:.2} kN·m)",
        torque / 1e3,
        torque_on_bit / 1e3
    );
    let h = mesh.hydraulics;
    warn_standpipe(path, [(0.0, h.standpipe_pressure)]);
    println!(
        "circulation at {:.1} L/s: standpipe {:.1} bar, bottom hole {:.1} bar, bit drop {:.1} bar, pump-open force {:.2} kN",
        h.pump_rate * 1e3,
        h.standpipe_pressure / 1e5,
        h.bottom_hole_pressure / 1e5,
        h.bit_pressure_drop / 1e5,
        h.pump_open_force / 1e3
    );
    Ok(())
}

/// The paper's trip-out case on `config` (turning at `rpm`, reached at 2 s), run with the
/// axial sweep `kernel`: (wall time, CPU time of this thread) [s] and the simulation.
fn bench_case(
    config: &ModelConfig,
    rpm: f64,
    duration: f64,
    kernel: Kernel,
) -> Result<(f64, f64, Simulation), Box<dyn std::error::Error>> {
    let config = config.clone();
    let file = ScenarioFile {
        scenario: Scenario {
            name: "bench".into(),
            duration,
            output_step: 0.01,
            model: config,
            hook: HookProfile::Trapezoidal {
                distance: -10.0,
                start: 5.0f64.min(duration / 4.0),
                duration: 20.0f64.min(duration / 2.0),
                ramp_time: 2.0f64.min(duration / 8.0),
            },
            wob: WobProfile::default(),
            pump: None,
            rotation: (rpm != 0.0).then(|| RotationProfile {
                time: vec![0.0, 2.0],
                top_drive_rpm: vec![0.0, rpm],
                torque_on_bit: Vec::new(),
            }),
            input_interpolation: Default::default(),
        },
        base: PathBuf::from("."),
        warnings: Vec::new(),
    };
    let (started, cpu) = (Instant::now(), kernel::thread_cpu_time());
    let (_, sim) = file.run_with(kernel, |_| {})?;
    let cpu = kernel::thread_cpu_time().zip(cpu).map(|(b, a)| b - a);
    let wall = started.elapsed().as_secs_f64();
    Ok((wall, cpu.unwrap_or(wall), sim))
}

fn bench(duration: f64) -> CliResult {
    if !(duration.is_finite() && duration > 0.0) {
        return Err(format!("--duration {duration}: must be a number > 0").into());
    }
    println!(
        "benchmark: the paper's trip-out hook motion, {duration} s simulated (10 km string: at most 4 s), 10 ms communication steps, paper string dt = 2e-4 s, ds = 9 m, one thread"
    );
    println!(
        "real-time factor = simulated / CPU time of the thread (wall time in brackets: it also counts other processes on a shared machine)"
    );
    println!(
        "  {:<44} {:<9} {:>9} {:>18} {:>14} {:>8}",
        "case", "kernel", "CPU [s]", "real-time factor", "M node-upd/s", "speed-up"
    );
    let paper = |model: FrictionModel| {
        let mut config = ModelConfig::default();
        config.friction.model = model;
        config
    };
    // 10 km string: the paper's profile (R = 300 m build to 90°) with the kick-off moved
    // down so that 7 km of horizontal follow, Δs = 1 m, Δt = CFL_SAFETY × the CFL limit.
    let mut long = paper(FrictionModel::ElasticKarnopp);
    long.well.total_depth = 10_000.0;
    long.well.kop_depth = 10_000.0 - 7_000.0 - std::f64::consts::FRAC_PI_2 * 300.0;
    long.numerics.segment_length = 1.0;
    long.numerics.max_time_step = CFL_SAFETY * long.mesh(Path::new("."))?.cfl_limit;
    let long_label = format!(
        "10 km, 7 km horizontal, ds 1 m, dt {:.0} us",
        long.numerics.max_time_step * 1e6
    );
    for (label, config, rpm, duration) in [
        (
            "elastic_karnopp, axial".to_string(),
            paper(FrictionModel::ElasticKarnopp),
            0.0,
            duration,
        ),
        (
            "elastic_karnopp, 60 rpm".to_string(),
            paper(FrictionModel::ElasticKarnopp),
            60.0,
            duration,
        ),
        (
            "elastic_constant (no stick test)".to_string(),
            paper(FrictionModel::ElasticConstant),
            0.0,
            duration,
        ),
        (long_label, long, 0.0, duration.min(4.0)),
    ] {
        let mut reference_cpu = f64::NAN;
        for kernel in Kernel::available() {
            let (wall, cpu, sim) = bench_case(&config, rpm, duration, kernel)?;
            let steps = (duration / sim.time_step()).ceil();
            let nodes = sim.mesh().segments() as f64 + 1.0;
            if kernel == Kernel::Reference {
                reference_cpu = cpu;
            }
            println!(
                "  {label:<44} {:<9} {cpu:>9.3} {:>8.1}x ({:>6.1}x) {:>14.1} {:>7.2}x",
                kernel.name(),
                duration / cpu,
                duration / wall,
                steps * nodes / cpu / 1e6,
                reference_cpu / cpu,
            );
        }
    }
    println!(
        "  (the fast kernel covers the axial Karnopp sweep; the other cases run the reference sweep under both names)"
    );
    println!("{}", MACHINE_LIMIT);
    Ok(())
}

/// The estimate of this machine's limit for the axial Karnopp scheme (docs/speed.md).
const MACHINE_LIMIT: &str = "limit estimate per node-update (docs/speed.md): ~36 flops + 1 sqrt, ~200 B of array traffic (25 doubles, 60 kB working set at 301 nodes: L2)";
