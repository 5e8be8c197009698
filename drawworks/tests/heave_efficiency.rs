//! Heave (issue 24) with the sheaves' default efficiency 0.9615 rather than frictionless
//! ones: do the closed forms of `tests/heave.rs` need it? With the brake set the line does
//! not run over the sheaves, whose friction state stays at rest (σ = 0, every line W/n), so
//! the efficiency cannot enter: the motion is that of frictionless sheaves bit for bit. With
//! the brake released and the drum held by its speed loop at a zero command, the drum gives
//! a little as the line's pull swings, the sheave friction turns with the fast line's
//! travel, and the closed forms still hold (the drum's loop a stiff spring at wave
//! frequencies): `none` passes the heave as the line alone does, `passive` follows the
//! single-degree-of-freedom transmissibility of the hook on the gas spring, and the active
//! drum, whose drive feeds the measured fast-line tension forward, leaves the residual of
//! its loop's lag and bandwidth (its test in `tests/heave.rs` runs frictionless sheaves).

mod common;

use std::f64::consts::TAU;

use common::{
    STEP_S, STRING_LOAD_N, abs, assert_within_the_loop, div, harmonic, heave, mul,
    spring_string_inputs,
};

use drawworks::{ControlMode, Drawworks, DrawworksConfig, HeaveCompensation, HeaveProfile};

/// The sheave efficiency of the default drawworks [1].
const DEFAULT_EFFICIENCY: f64 = 0.9615;

/// The samples of one run over its last `periods` whole periods after three to settle:
/// (time, hook up, block up, heave residual, sheave friction state σ), and the warnings.
struct Run {
    hook: Vec<(f64, f64)>,
    block: Vec<(f64, f64)>,
    residual: Vec<(f64, f64)>,
    sheave_friction: Vec<f64>,
    warnings: usize,
}

/// The drawworks `config` in speed-command mode at a zero command under the heave
/// `profile`, the string a spring `k_s` [N/m] to the ground below the hook (0: a constant
/// load), the brake set or released.
fn run(config: DrawworksConfig, profile: HeaveProfile, k_s: f64, brake: bool) -> Run {
    assert_eq!(config.control_mode, ControlMode::SpeedCommand);
    let mut dw = Drawworks::new(config).unwrap();
    dw.initialize(STRING_LOAD_N).unwrap();
    let settle = profile.start + profile.ramp + 3.0 * profile.period;
    let total = settle + 3.0 * profile.period;
    let steps = (total / STEP_S).round() as usize;
    let first = (settle / STEP_S).round() as usize;
    let mut r = Run {
        hook: Vec::new(),
        block: Vec::new(),
        residual: Vec::new(),
        sheave_friction: Vec::new(),
        warnings: 0,
    };
    for k in 0..steps {
        let (h, v) = profile.at(k as f64 * STEP_S);
        let inputs = spring_string_inputs(dw.outputs(), k_s, brake, (h, v));
        dw.step(STEP_S, &inputs).unwrap();
        r.warnings += dw.take_warnings().len();
        if k + 1 > first {
            let t = (k + 1) as f64 * STEP_S;
            let (o, s) = (dw.outputs(), dw.state());
            r.hook.push((t, -o.hook_displacement));
            r.block.push((t, -s.block_displacement));
            r.residual.push((t, o.hook_heave_residual));
            r.sheave_friction.push(s.sheave_friction);
        }
    }
    r
}

fn with_efficiency(mode: HeaveCompensation, k: f64) -> DrawworksConfig {
    DrawworksConfig {
        heave_compensation: mode,
        sheave_efficiency: k,
        ..DrawworksConfig::default()
    }
}

#[test]
fn with_the_brake_set_the_sheave_efficiency_does_not_enter() {
    // The line does not run: σ stays 0 and T_i = F K^{0·i}/n, whatever K.
    assert_eq!(
        DrawworksConfig::default().sheave_efficiency,
        DEFAULT_EFFICIENCY
    );
    for (mode, k_s) in [
        (HeaveCompensation::None, 0.0),
        (HeaveCompensation::Passive, 2e5),
    ] {
        let real = run(
            with_efficiency(mode, DEFAULT_EFFICIENCY),
            heave(10.0, 2.0),
            k_s,
            true,
        );
        let ideal = run(with_efficiency(mode, 1.0), heave(10.0, 2.0), k_s, true);
        assert!(real.sheave_friction.iter().all(|&s| s == 0.0));
        assert_eq!(real.hook, ideal.hook, "{mode:?}");
        assert_eq!(real.block, ideal.block, "{mode:?}");
    }
}

#[test]
fn none_passes_the_heave_as_the_line_alone_with_the_drum_on_its_speed_loop() {
    // Closed form (tests/heave.rs): the block on the line (k, c) under the heaving crown,
    // X/Y = (k + icω)/(k − mω² + icω). The drum on its PI loop (drum-side stiffness
    // K_i = 5e4 N·m/rad) gives under the block's inertial swing m ω² Y/n of fast-line pull
    // about 1 mm of hook motion at 10 s, 0.05 % of a 2 m heave, and the sheave friction's
    // turn over its 5 cm of travel modulates the fast line by as much again: within 1 %,
    // with and without the efficiency, at three wave periods.
    for k in [DEFAULT_EFFICIENCY, 1.0] {
        let c = with_efficiency(HeaveCompensation::None, k);
        for period in [8.0, 10.0, 14.0] {
            let w = TAU / period;
            let r = run(c.clone(), heave(period, 2.0), 0.0, false);
            let ratio = div(harmonic(&r.hook, w), (0.0, -2.0));
            let closed = div(
                (c.line_stiffness, c.line_damping * w),
                (
                    c.line_stiffness - c.travelling_mass * w * w,
                    c.line_damping * w,
                ),
            );
            let error = abs((ratio.0 - closed.0, ratio.1 - closed.1)) / abs(closed);
            let sigma = r.sheave_friction.iter().fold(0.0f64, |m, s| m.max(s.abs()));
            eprintln!(
                "none, K {k}, brake released, T = {period} s: |X/Y| ours {:.5}, closed form {:.5}, error {:.3} %, largest |σ| {sigma:.3}",
                abs(ratio),
                abs(closed),
                100.0 * error
            );
            assert!(error < 0.01, "K {k}, T = {period}: {ratio:?} vs {closed:?}");
            assert_eq!(r.warnings, 0);
        }
    }
}

#[test]
fn passive_follows_its_transmissibility_with_the_drum_on_its_speed_loop() {
    // Closed form (SPEC §12): hook over block X/Y = (k_c + icω)/(k_c + k_s − m ω² + icω),
    // m the compensated hook mass; on bottom (the string a 2e5 N/m spring, 2 m heave) and
    // off bottom (0.5 m), the 3 %, with and without the efficiency. The block's
    // own motion is measured, so the drum's give enters only through it.
    for k in [DEFAULT_EFFICIENCY, 1.0] {
        let c = with_efficiency(HeaveCompensation::Passive, k);
        for (k_s, amplitude) in [(2e5, 2.0), (0.0, 0.5)] {
            for period in [8.0, 10.0, 14.0] {
                let w = TAU / period;
                let r = run(c.clone(), heave(period, amplitude), k_s, false);
                let ratio = div(harmonic(&r.hook, w), harmonic(&r.block, w));
                let kc = c.compensator_stiffness;
                let cc = c.compensator_damping * w;
                let closed = div((kc, cc), (kc + k_s - c.compensated_mass * w * w, cc));
                let error = abs((ratio.0 - closed.0, ratio.1 - closed.1)) / abs(closed);
                let block = abs(harmonic(&r.block, w)) / amplitude;
                eprintln!(
                    "passive, K {k}, brake released, k_s {k_s:e}, T = {period} s: |X/Y| ours {:.4}, closed form {:.4}, error {:.3} %; block/heave {block:.5}",
                    abs(ratio),
                    abs(closed),
                    100.0 * error
                );
                assert!(
                    error < 0.03,
                    "K {k}, k_s {k_s}, T = {period}: {ratio:?} vs {closed:?}"
                );
            }
        }
    }
}

#[test]
fn active_residual_with_the_default_efficiency_matches_the_loop() {
    // The loop's first-order estimate |1 − e^{−iωτ}/(1 + iω/ω_b)| within the 10 %
    // with the default efficiency, at three wave periods, as tests/heave.rs asserts it with
    // frictionless sheaves: the drive's feed-forward of the measured fast-line tension
    // takes the tension's jump at each reversal of the drum (hoisting vs lowering split,
    // about 91 vs 59 kN here) out of what the speed loop must reject.
    let c = with_efficiency(HeaveCompensation::Active, DEFAULT_EFFICIENCY);
    for period in [8.0, 10.0, 14.0] {
        let w = TAU / period;
        let r = run(c.clone(), heave(period, 0.5), 0.0, false);
        let delay = (
            (w * c.heave_measurement_lag).cos(),
            -(w * c.heave_measurement_lag).sin(),
        );
        let passed = mul(
            delay,
            div((1.0, 0.0), (1.0, w / c.heave_compensation_bandwidth)),
        );
        let closed = abs((1.0 - passed.0, -passed.1));
        let residual = abs(harmonic(&r.residual, w)) / 0.5;
        let hook = abs(harmonic(&r.hook, w)) / 0.5;
        let sigma = r.sheave_friction.iter().fold(0.0f64, |m, s| m.max(s.abs()));
        eprintln!(
            "active, K {DEFAULT_EFFICIENCY}, T = {period} s: residual ours {residual:.4} ({:+.1} %), hook {hook:.4} ({:+.1} %), closed form {closed:.4}, largest |σ| {sigma:.3}",
            100.0 * (residual / closed - 1.0),
            100.0 * (hook / closed - 1.0)
        );
        // The drum does reverse: the sheave friction turns over fully each half wave.
        assert!(sigma > 0.99, "T = {period}: |σ| only {sigma}");
        assert_within_the_loop(period, residual, hook, closed);
        assert_eq!(r.warnings, 0, "T = {period}");
    }
}
