//! A heaving rig floor and heave compensation (SPEC §12) against closed forms: without a
//! compensator the hook follows the floor on its line; a passive gas spring follows the
//! single-degree-of-freedom transmissibility of the hook on it, the string a spring to the
//! ground; an active drum loop leaves the residual of its lag and bandwidth; the motor
//! stays within its limits and says so when it cannot follow.

mod common;

use std::f64::consts::TAU;

use common::{
    STEP_S, STRING_LOAD_N, abs, assert_within_the_loop, div, harmonic, heave, mul,
    spring_string_inputs,
};

use drawworks::model::gas_force;
use drawworks::{
    ControlMode, Drawworks, DrawworksConfig, Error, HeaveCompensation, HeaveProfile, StepInputs,
};
use model_kit::units::GRAVITY_M_S2;

/// One run: the heave `profile`, the string a spring `k_s` to the ground below the hook
/// (0: off bottom, a constant load), `inputs` otherwise; returns the drawworks after
/// `seconds` and the samples (time, hook displacement up, block displacement up, residual,
/// motor power) of the last `periods` whole periods, and the warnings.
struct Run {
    samples: Vec<[f64; 5]>,
    warnings: Vec<String>,
    drawworks: Drawworks,
}

fn run(
    config: DrawworksConfig,
    profile: HeaveProfile,
    k_s: f64,
    brake: bool,
    periods: usize,
) -> Run {
    let mut dw = Drawworks::new(config).unwrap();
    dw.initialize(STRING_LOAD_N).unwrap();
    let settle = profile.start + profile.ramp + 3.0 * profile.period;
    let total = settle + periods as f64 * profile.period;
    let steps = (total / STEP_S).round() as usize;
    let first = ((settle / STEP_S).round()) as usize;
    let (mut samples, mut warnings) = (Vec::new(), Vec::new());
    for k in 0..steps {
        let t = k as f64 * STEP_S;
        let (h, v) = profile.at(t);
        let inputs = spring_string_inputs(dw.outputs(), k_s, brake, (h, v));
        dw.step(STEP_S, &inputs).unwrap();
        warnings.extend(dw.take_warnings());
        if k + 1 > first {
            let o = dw.outputs();
            samples.push([
                t + STEP_S,
                -o.hook_displacement,
                -dw.state().block_displacement,
                o.hook_heave_residual,
                o.motor_power,
            ]);
        }
    }
    Run {
        samples,
        warnings,
        drawworks: dw,
    }
}

fn column(r: &Run, i: usize) -> Vec<(f64, f64)> {
    r.samples.iter().map(|s| (s[0], s[i])).collect()
}

fn passive() -> DrawworksConfig {
    DrawworksConfig {
        heave_compensation: HeaveCompensation::Passive,
        ..DrawworksConfig::default()
    }
}

fn active() -> DrawworksConfig {
    DrawworksConfig {
        heave_compensation: HeaveCompensation::Active,
        sheave_efficiency: 1.0,
        ..DrawworksConfig::default()
    }
}

#[test]
fn without_compensation_the_hook_follows_the_floor_on_its_line() {
    // Brake set: the crown heaves, the block hangs on the line (k, c) below it, so
    // X/Y = (k + icω)/(k − mω² + icω), 1.0014 at 10 s: the heave passes 1:1.
    let c = DrawworksConfig::default();
    for period in [8.0, 10.0, 14.0] {
        let w = TAU / period;
        let r = run(c.clone(), heave(period, 2.0), 0.0, true, 3);
        let floor = (0.0, -2.0); // 2 sin ωt = Im(2 e^{iωt}) -> a e^{iωt} with a = -2i
        let hook = harmonic(&column(&r, 1), w);
        let closed = div(
            (c.line_stiffness, c.line_damping * w),
            (
                c.line_stiffness - c.travelling_mass * w * w,
                c.line_damping * w,
            ),
        );
        let ratio = div(hook, floor);
        assert!(
            abs((ratio.0 - closed.0, ratio.1 - closed.1)) < 2e-4,
            "T = {period}: {ratio:?} vs {closed:?}"
        );
        // Nothing takes the heave up: the residual is the heave itself (at a step's end
        // the floor's heave as it moved over the step, from its start at its velocity).
        for s in &r.samples {
            let (h, v) = heave(period, 2.0).at(s[0] - STEP_S);
            assert!((s[3] - (h + v * STEP_S)).abs() < 1e-12);
        }
    }
}

#[test]
fn passive_compensator_follows_the_single_degree_of_freedom_transmissibility() {
    // SPEC §12: X/Y = (k_c + icω)/(k_c + k_s − m ω² + icω), Y the block's heave, m the
    // hook below the gas spring; on bottom (the string a 2e5 N/m spring, 2 m heave) and
    // off bottom (k_s = 0, 0.5 m: the hook's own resonance at sqrt(k_c/m) = 7 s is in the
    // band), within 3 % at three wave periods.
    let c = passive();
    for (k_s, amplitude) in [(2e5, 2.0), (0.0, 0.5)] {
        for period in [8.0, 10.0, 14.0] {
            let w = TAU / period;
            let r = run(c.clone(), heave(period, amplitude), k_s, true, 4);
            let hook = harmonic(&column(&r, 1), w);
            let block = harmonic(&column(&r, 2), w);
            let ratio = div(hook, block);
            let kc = c.compensator_stiffness;
            let cc = c.compensator_damping * w;
            let closed = div((kc, cc), (kc + k_s - c.compensated_mass * w * w, cc));
            let error = abs((ratio.0 - closed.0, ratio.1 - closed.1)) / abs(closed);
            eprintln!(
                "passive k_s = {k_s:e}, T = {period} s: |X/Y| ours {:.4}, closed form {:.4}, error {:.2} %",
                abs(ratio),
                abs(closed),
                100.0 * error
            );
            assert!(
                error < 0.03,
                "k_s = {k_s}, T = {period}: {ratio:?} vs {closed:?}"
            );
            let stroke = r.drawworks.outputs().compensator_stroke;
            assert!(
                stroke.abs() < c.compensator_stroke_length / 2.0,
                "the hook never reached a stop"
            );
        }
    }
}

#[test]
fn passive_gas_spring_is_pre_charged_at_mid_stroke_with_the_stiffness_n_p_a2_over_v() {
    let c = passive();
    let mut dw = Drawworks::new(c.clone()).unwrap();
    dw.initialize(STRING_LOAD_N).unwrap();
    let load = STRING_LOAD_N + c.compensated_mass * GRAVITY_M_S2;
    assert_eq!(dw.state().compensator_load, load);
    assert_eq!(dw.outputs().compensator_stroke, 0.0);
    // k_c = n p A²/V: the slope of F (L/(L − u))^n at mid-stroke.
    let e = 1e-4;
    let slope = (gas_force(&c, load, e) - gas_force(&c, load, -e)) / (2.0 * e);
    assert!((slope / c.compensator_stiffness - 1.0).abs() < 1e-6);
    // 50 kN more string load: the hook settles where the gas carries it (brake set, the
    // compensator's damping takes the ringing out), u = L (1 − (F/(F + ΔW))^{1/n}).
    let more = 50e3;
    for _ in 0..200_000 {
        let inputs = StepInputs {
            hook_load: STRING_LOAD_N + more,
            brake_engaged: true,
            ..StepInputs::default()
        };
        dw.step(STEP_S, &inputs).unwrap();
    }
    let n = c.compensator_polytropic_exponent;
    let l = n * load / c.compensator_stiffness;
    let expected = l * (1.0 - (load / (load + more)).powf(1.0 / n));
    let stroke = dw.outputs().compensator_stroke;
    assert!(
        (stroke - expected).abs() < 1e-4 * expected,
        "{stroke} vs {expected}"
    );
    // The weight indicator still reads everything the lines carry.
    let total = STRING_LOAD_N + more + c.travelling_mass * GRAVITY_M_S2;
    assert!((dw.outputs().line_force / total - 1.0).abs() < 1e-6);
}

#[test]
fn autodriller_pre_charge_carries_the_drilling_hook_load_and_the_hook_starts_on_its_stop() {
    let c = DrawworksConfig {
        control_mode: ControlMode::Autodriller,
        ..passive()
    };
    let mut dw = Drawworks::new(c.clone()).unwrap();
    dw.initialize_with(&StepInputs {
        hook_load: STRING_LOAD_N,
        wob_setpoint: 100e3,
        ..StepInputs::default()
    })
    .unwrap();
    let hook = c.compensated_mass * GRAVITY_M_S2;
    assert_eq!(dw.state().compensator_load, STRING_LOAD_N - 100e3 + hook);
    // Off bottom the hook load exceeds the pre-charge by the set point: fully extended.
    assert_eq!(
        dw.outputs().compensator_stroke,
        c.compensator_stroke_length / 2.0
    );
    assert_eq!(dw.outputs().hook_displacement, 0.0);
}

/// |1 − e^{−iωτ} H(iω)|, H = 1/(1 + iω/ω_b): the residual of the active loop per heave.
fn active_residual(c: &DrawworksConfig, w: f64) -> f64 {
    let delay = (
        (w * c.heave_measurement_lag).cos(),
        -(w * c.heave_measurement_lag).sin(),
    );
    let h = div((1.0, 0.0), (1.0, w / c.heave_compensation_bandwidth));
    let passed = mul(delay, h);
    abs((1.0 - passed.0, -passed.1))
}

#[test]
fn active_compensation_leaves_the_residual_of_its_lag_and_bandwidth() {
    // Off bottom, a constant string load, the drum loop against a 0.5 m heave the land
    // rig's motors can follow: the residual (output) and the hook's own motion against
    // the sea floor match |1 − e^{−iωτ} H(iω)| within 10 %; the motor stays within its
    // power limit and never warns.
    let c = active();
    for period in [8.0, 10.0, 14.0] {
        let w = TAU / period;
        let amplitude = 0.5;
        let r = run(c.clone(), heave(period, amplitude), 0.0, false, 3);
        let closed = active_residual(&c, w);
        let residual = abs(harmonic(&column(&r, 3), w)) / amplitude;
        let hook = abs(harmonic(&column(&r, 1), w)) / amplitude;
        eprintln!(
            "active T = {period} s: residual ours {:.4} (hook {:.4}), closed form {closed:.4}",
            residual, hook
        );
        assert_within_the_loop(period, residual, hook, closed);
        let peak = r.samples.iter().map(|s| s[4].abs()).fold(0.0, f64::max);
        assert!(peak <= c.motor_power_limit * (1.0 + 1e-9), "{peak} W");
        assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    }
}

#[test]
fn a_heave_the_motor_cannot_follow_warns_and_the_residual_grows() {
    // 2 m at 10 s needs some 2-3 MW on the 8000 kg.m2 drum: the land rig's 1.5 MW holds it
    // back; the power stays within the limit, a warning says so, and the residual is
    // larger than the loop's own.
    let c = active();
    let (period, amplitude) = (10.0, 2.0);
    let w = TAU / period;
    let r = run(c.clone(), heave(period, amplitude), 0.0, false, 3);
    assert!(!r.warnings.is_empty());
    assert!(
        r.warnings[0].contains("cannot follow the heave"),
        "{}",
        r.warnings[0]
    );
    let peak = r.samples.iter().map(|s| s[4].abs()).fold(0.0, f64::max);
    assert!(peak <= c.motor_power_limit * (1.0 + 1e-9), "{peak} W");
    let residual = abs(harmonic(&column(&r, 3), w)) / amplitude;
    let closed = active_residual(&c, w);
    eprintln!("active beyond the motor: residual {residual:.4}, the loop's own {closed:.4}");
    assert!(residual > 1.5 * closed, "{residual} vs {closed}");
    // An offshore drawworks (6 MW, 40 kN.m) follows the same heave without a warning.
    let offshore = DrawworksConfig {
        motor_power_limit: 6e6,
        motor_torque_limit: 4e4,
        ..c
    };
    let r = run(offshore.clone(), heave(period, amplitude), 0.0, false, 3);
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    let residual = abs(harmonic(&column(&r, 3), w)) / amplitude;
    assert!(
        (residual / closed - 1.0).abs() < 0.10,
        "{residual} vs {closed}"
    );
}

#[test]
fn an_active_state_round_trips_with_its_heave_history() {
    let c = active();
    let mut dw = Drawworks::new(c).unwrap();
    dw.initialize(STRING_LOAD_N).unwrap();
    let p = heave(10.0, 1.0);
    let inputs = |k: usize| {
        let (h, v) = p.at(k as f64 * 0.01);
        StepInputs {
            hook_load: STRING_LOAD_N,
            rig_heave: h,
            rig_heave_velocity: v,
            ..StepInputs::default()
        }
    };
    for k in 0..1000 {
        dw.step(0.01, &inputs(k)).unwrap();
    }
    assert!(!dw.state().heave_history.is_empty());
    let json = serde_json::to_string(dw.state()).unwrap();
    let mut copy = dw.clone();
    copy.set_state(serde_json::from_str(&json).unwrap())
        .unwrap();
    for k in 1000..1500 {
        dw.step(0.01, &inputs(k)).unwrap();
        copy.step(0.01, &inputs(k)).unwrap();
    }
    assert_eq!(dw.outputs(), copy.outputs());
}

#[test]
fn impossible_compensators_are_refused_naming_the_field() {
    let heavy = DrawworksConfig {
        compensated_mass: 40_000.0,
        ..passive()
    };
    let e = Drawworks::new(heavy).unwrap_err();
    assert!(
        matches!(
            e,
            Error::InvalidParameter {
                name: "compensated_mass",
                ..
            }
        ),
        "{e}"
    );
    let stiff = DrawworksConfig {
        compensator_stiffness: 1e6,
        ..passive()
    };
    // Refused once the load is known (the gas column n F/k_c = 0.84 m < the 7.62 m stroke).
    let mut dw = Drawworks::new(stiff).unwrap();
    let e = dw.initialize(STRING_LOAD_N).unwrap_err();
    assert!(e.to_string().contains("gas column"), "{e}");
    let mut dw2 = Drawworks::new(DrawworksConfig::default()).unwrap();
    let e = dw2
        .step(
            0.01,
            &StepInputs {
                rig_heave: f64::NAN,
                ..StepInputs::default()
            },
        )
        .unwrap_err();
    assert!(e.to_string().contains("rig_heave"), "{e}");
}

/// The string a spring `k_s` to the ground below the hook (hook load `W0 − k_s x`, brake
/// set, no compensation, held over each one-sub-step step: the block and the spring then
/// form one symplectic Euler scheme), the floor moved by `floor(t)` → (heave, velocity)
/// for `seconds`: the samples (time, hook displacement, hook load, line force, weight-indicator reading).
fn spring_string(k_s: f64, seconds: f64, floor: impl Fn(f64) -> (f64, f64)) -> Vec<[f64; 5]> {
    let mut dw = Drawworks::new(DrawworksConfig::default()).unwrap();
    dw.initialize(STRING_LOAD_N).unwrap();
    let mut samples = Vec::new();
    for k in 0..(seconds / STEP_S).round() as usize {
        let (h, v) = floor(k as f64 * STEP_S);
        let o = *dw.outputs();
        let inputs = StepInputs {
            hook_load: STRING_LOAD_N - k_s * o.hook_displacement,
            brake_engaged: true,
            rig_heave: h,
            rig_heave_velocity: v,
            ..StepInputs::default()
        };
        dw.step(STEP_S, &inputs).unwrap();
        let o = dw.outputs();
        samples.push([
            (k + 1) as f64 * STEP_S,
            o.hook_displacement,
            STRING_LOAD_N - k_s * o.hook_displacement,
            o.line_force,
            o.measured_hook_load,
        ]);
    }
    samples
}

#[test]
fn a_floor_going_down_onto_a_string_on_bottom_slackens_the_line_and_the_block_rests_on_it() {
    // Quasi-static: the floor goes down 5 m and back over 2000 s (cosine). The block hangs
    // on its line (k) from the crown and on the string (k_s): x = −k y/(k + k_s), the line
    // pulling F = m g + W0 − k_s x, until F reaches 0 at x_s = (W0 + m g)/k_s, the floor at
    // y_s = −x_s (k + k_s)/k. Lower still, the lines are slack (they cannot push) and the
    // block rests on the string at x_s: the string's top carries the block's weight, hook
    // load −m g, the weight indicator reads 0 (the block, meeting the slack at 7 mm/s,
    // swings by its v/ω = 3 mm about x_s: 1.6e-3 of the weight). Back up, the line takes
    // the block again at y_s (with a snatch of a few kN, the swing's speed on the line's
    // √(k m), ringing out at 2 % damping) and the hook follows the taut path again, checked
    // from 0.5 m above y_s on.
    let c = DrawworksConfig::default();
    let (k, k_s, m) = (c.line_stiffness, 2e5, c.travelling_mass);
    let weight = m * GRAVITY_M_S2;
    let x_s = (STRING_LOAD_N + weight) / k_s;
    let y_s = -x_s * (k + k_s) / k;
    let (depth, period) = (5.0, 2000.0);
    let w = TAU / period;
    let floor = |t: f64| {
        (
            -depth * (1.0 - (w * t).cos()) / 2.0,
            -depth * w * (w * t).sin() / 2.0,
        )
    };
    let samples = spring_string(k_s, period, floor);
    let (mut slack, mut taut) = (0, 0);
    for s in &samples {
        let (y, _) = floor(s[0]);
        if y < y_s - 0.05 {
            slack += 1;
            assert!(
                s[3] == 0.0 && s[4] == 0.0,
                "t = {}: line force {} N, reading {} N",
                s[0],
                s[3],
                s[4]
            );
            assert!(
                (s[1] - x_s).abs() < 1e-3 * x_s,
                "t = {}: x = {} against {x_s}",
                s[0],
                s[1]
            );
            assert!(
                (s[2] + weight).abs() < 2e-3 * weight,
                "t = {}: hook load {} against {}",
                s[0],
                s[2],
                -weight
            );
        } else if y > y_s + 0.5 {
            taut += 1;
            let x = -k * y / (k + k_s);
            assert!(
                (s[1] - x).abs() < 2e-3 * x_s,
                "t = {}: x = {} against {x}",
                s[0],
                s[1]
            );
            assert!(
                (s[3] - (weight + STRING_LOAD_N - k_s * x)).abs() < 2e-3 * (STRING_LOAD_N + weight),
                "t = {}: F = {}",
                s[0],
                s[3]
            );
        }
    }
    assert!(
        slack > 10_000 && taut > 100_000,
        "{slack} slack, {taut} taut samples"
    );
}

#[test]
fn a_block_the_floor_drops_away_from_falls_freely_onto_the_string() {
    // The floor drops 10 m in 1 s, faster than the block can fall: from rest at x = 0 the
    // block is a free mass on the string, m ẍ = m g + W0 − k_s x, so it swings about
    // x_s = (W0 + m g)/k_s with amplitude x_s at ω = √(k_s/m): down to 2 x_s, back to 0 at
    // 2π/ω, its energy ½ m v² + ½ k_s (x − x_s)² kept (the lines slack once the crown has
    // dropped their 7 cm of stretch, in 7 ms; symplectic Euler at the 1 ms sub-step keeps
    // the energy within about ω dt / 2 = 1.2e-3 of it).
    let c = DrawworksConfig::default();
    let (k_s, m) = (2e5, c.travelling_mass);
    let x_s = (STRING_LOAD_N + m * GRAVITY_M_S2) / k_s;
    let w = (k_s / m).sqrt();
    let period = TAU / w;
    let floor = |t: f64| {
        if t < 1.0 {
            (-10.0 * t, -10.0)
        } else {
            (-10.0, 0.0)
        }
    };
    let samples = spring_string(k_s, period, floor);
    let deepest = samples.iter().map(|s| s[1]).fold(f64::MIN, f64::max);
    assert!(
        (deepest - 2.0 * x_s).abs() < 2e-3 * x_s,
        "deepest {deepest} against {}",
        2.0 * x_s
    );
    let last = samples.last().unwrap();
    assert!(
        last[1].abs() < 1e-2 * x_s,
        "after one period x = {} against 0",
        last[1]
    );
    let energy = 0.5 * k_s * x_s * x_s;
    for pair in samples.windows(2).skip(10) {
        let v = (pair[1][1] - pair[0][1]) / STEP_S;
        let x = 0.5 * (pair[1][1] + pair[0][1]);
        let e = 0.5 * m * v * v + 0.5 * k_s * (x - x_s).powi(2);
        assert!(
            (e - energy).abs() < 3e-3 * energy,
            "t = {}: energy {e} against {energy}",
            pair[1][0]
        );
        assert_eq!(pair[1][3], 0.0);
    }
}
