//! The automatic time step (`automatic_time_step`, issue 10) against the paper's
//! Δt = 2e-4 s on every paper scenario, and its bound from the bit contact on bottom.
//! Release build (`cargo test --release --test time_step`); nothing here is timed.
#![allow(clippy::field_reassign_with_default)]

mod common;

use std::path::{Path, PathBuf};

use common::vertical;
use dynamic_torque_drag::bit::{BitConfig, BitModel};
use dynamic_torque_drag::scenario::ScenarioFile;
use dynamic_torque_drag::solver::CFL_SAFETY;
use dynamic_torque_drag::{ModelConfig, Outputs, StepInput};

/// The largest difference the automatic step may make to a result [%].
const HALF_PERCENT: f64 = 0.5;

/// The paper's scenarios: `scenarios/*.toml` and their calibrated variants.
fn paper_scenarios() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut found: Vec<PathBuf> = [root.clone(), root.join("calibrated")]
        .iter()
        .flat_map(|dir| std::fs::read_dir(dir).expect("scenario folder"))
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    found.sort();
    found
}

/// Means of `x` over consecutive windows of `n` samples.
fn window_means(x: &[f64], n: usize) -> Vec<f64> {
    x.chunks(n)
        .map(|c| c.iter().sum::<f64>() / c.len() as f64)
        .collect()
}

/// Largest |a − b| over the samples, in % of `scale`.
fn largest_difference(a: &[f64], b: &[f64], scale: f64) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
        / scale
        * 100.0
}

/// The results compared, each as the difference in %: (hook load at every output
/// sample, hook load in 1 s means, the stable hook load = the mean over the last third
/// of the run, the final bit displacement), all against the largest hook load of the
/// run except the last two (against themselves).
fn differences(reference: &[Outputs], other: &[Outputs]) -> [f64; 4] {
    let load = |s: &[Outputs]| s.iter().map(|o| o.hook_load).collect::<Vec<_>>();
    let (a, b) = (load(reference), load(other));
    let peak = a.iter().map(|x| x.abs()).fold(0.0, f64::max);
    let per_second = (1.0 / (reference[1].time - reference[0].time)).round() as usize;
    let stable = |x: &[f64]| {
        let tail = &x[2 * x.len() / 3..];
        tail.iter().sum::<f64>() / tail.len() as f64
    };
    let bit = |s: &[Outputs]| s.last().expect("samples").bit_displacement;
    [
        largest_difference(&a, &b, peak),
        largest_difference(
            &window_means(&a, per_second),
            &window_means(&b, per_second),
            peak,
        ),
        (stable(&a) - stable(&b)).abs() / stable(&a).abs() * 100.0,
        (bit(reference) - bit(other)).abs() / bit(reference).abs() * 100.0,
    ]
}

// Compared with: the same scenario at the paper's Δt = 2e-4 s. Every paper scenario
// (and its calibrated variants): the stable hook load (the paper's quoted results) and
// the final bit displacement move by less than 0.5 %; the trips' hook load at every
// output sample too. The drilling runs' hook load is printed, not asserted: at single
// samples it moves by 1-2.4 % during the stick-slip transients, but Δt = 1.9e-4 s and
// 1e-4 s move it by as much against 2e-4 s (docs/speed.md), so there the 2e-4 s solution
// itself is not converged to 0.5 %; in 1 s means it moves by up to 0.4 %, and by 0.58 %
// and 0.73 % in the calibration-B2 variants of the oscillating-WOB cases. That is why
// the automatic step is not the default.
#[test]
fn automatic_time_step_moves_every_paper_scenario_by_less_than_half_a_percent() {
    let scenarios = paper_scenarios();
    assert!(scenarios.len() >= 14, "{scenarios:?}");
    let mut failures = Vec::new();
    for path in &scenarios {
        let file = ScenarioFile::load(path).expect("paper scenario");
        assert_eq!(file.scenario.model.numerics.max_time_step, 2e-4);
        assert!(!file.scenario.model.numerics.automatic_time_step);
        let (reference, fixed) = file.run(|_| {}).expect("runs at 2e-4 s");
        let mut automatic = file.clone();
        automatic.scenario.model.numerics.automatic_time_step = true;
        let (series, sim) = automatic.run(|_| {}).expect("runs at the automatic step");
        assert_eq!(fixed.time_step(), 2e-4);
        assert_eq!(sim.time_step(), CFL_SAFETY * sim.mesh().cfl_limit);
        let d = differences(&reference, &series);
        let name = path.file_stem().unwrap().to_string_lossy();
        eprintln!(
            "{name:<36} dt {:.3e} s: every sample {:.3} %, 1 s means {:.3} %, stable {:.3} %, bit {:.3} %",
            sim.time_step(),
            d[0],
            d[1],
            d[2],
            d[3]
        );
        let drilling = file.scenario.wob.mean != 0.0;
        let checked = if drilling { &d[2..] } else { &d[..] };
        if checked.iter().any(|x| x.is_nan() || *x >= HALF_PERCENT) {
            failures.push(format!("{name}: {d:?}"));
        }
    }
    assert!(failures.is_empty(), "moved by 0.5 % or more: {failures:?}");
}

/// 1000 m of the paper's pipe in a vertical hole on bottom, on the default rock (a stiff
/// contact).
fn on_bottom() -> ModelConfig {
    let mut c = vertical(1000.0);
    c.bit = BitConfig {
        bit_model: BitModel::OnBottom,
        bottom_offset: 0.0,
        motor_speed: 0.0,
        ..BitConfig::default()
    };
    c
}

/// Stable WOB [N] after lowering the hook 5 cm past the tag over 2 s and holding it 3 s.
fn settled_wob(c: &ModelConfig) -> f64 {
    let mut sim = c.build(Path::new("."), 0.0).expect("builds");
    let h = 0.01;
    let mut wob = Vec::new();
    for k in 0..500 {
        let t = (k + 1) as f64 * h;
        sim.advance(h, &StepInput::ramp_to(0.025 * t.min(2.0), 0.0))
            .expect("steps");
        if t > 4.0 {
            wob.push(sim.outputs().wob_downhole);
        }
    }
    wob.iter().sum::<f64>() / wob.len() as f64
}

// Compared with: the central-difference stability limit of a damped oscillator, Δt ≤
// (2/ω)(√(1+ξ²) − ξ), ω² = (k_seg + k)/m, ξ = c/(2mω) (Belytschko & Hughes 1983), by hand
// here; and the same drilling on bottom at 2e-4 s. The paper's rock is too stiff for the
// bit node at 0.9 × the CFL limit: that step is refused, the automatic one takes the
// contact's limit instead and settles on the WOB of the 2e-4 s run.
#[test]
fn automatic_time_step_keeps_the_bit_contact_stable() {
    let mut c = on_bottom();
    let mesh = c.mesh(Path::new(".")).expect("mesh");
    let n = mesh.segments();
    let (m, k_seg) = (mesh.node_mass[n], mesh.seg_stiffness[n - 1]);
    let omega = ((k_seg + c.bit.contact_stiffness) / m).sqrt();
    let xi = c.bit.contact_damping / (2.0 * m * omega);
    let by_hand = CFL_SAFETY * 2.0 / omega * ((1.0 + xi * xi).sqrt() - xi);
    let cfl_step = CFL_SAFETY * mesh.cfl_limit;
    assert!(by_hand < cfl_step, "{by_hand} vs {cfl_step}");

    c.numerics.max_time_step = cfl_step;
    let refused = c
        .build(Path::new("."), 0.0)
        .expect_err("too stiff at 0.9 CFL");
    assert!(
        refused.to_string().contains("contact_stiffness"),
        "{refused}"
    );

    c.numerics.automatic_time_step = true;
    let sim = c
        .build(Path::new("."), 0.0)
        .expect("the automatic step fits");
    let dt = sim.time_step();
    assert!((dt - by_hand).abs() <= 1e-12 * by_hand, "{dt} vs {by_hand}");
    let automatic = settled_wob(&c);
    let reference = settled_wob(&on_bottom());
    assert!(automatic > 1e4, "the bit pushes on the rock: {automatic} N");
    let moved = (automatic - reference).abs() / reference * 100.0;
    eprintln!(
        "on bottom: dt {dt:.3e} s (0.9 CFL {cfl_step:.3e} s), settled WOB {automatic:.1} N vs {reference:.1} N at 2e-4 s ({moved:.4} %)"
    );
    assert!(
        moved < HALF_PERCENT,
        "{automatic} N vs {reference} N at 2e-4 s: {moved:.3} %"
    );
}
