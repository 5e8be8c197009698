//! Drawworks physics against closed forms: block and tackle hoisting, lowering and at
//! rest, the weight indicator, the block's natural frequency on its line, the power limit,
//! the brake, the slips; and the refusals.

use drawworks::tackle::{hoisting_efficiency, lowering_factor};
use drawworks::{Drawworks, DrawworksConfig, Error, Outputs, StepInputs};
use model_kit::units::GRAVITY_M_S2;

const STRING_LOAD_N: f64 = 800e3;

fn config(lines: u32) -> DrawworksConfig {
    DrawworksConfig {
        lines,
        ..DrawworksConfig::default()
    }
}

fn weight(c: &DrawworksConfig) -> f64 {
    c.travelling_mass * GRAVITY_M_S2
}

/// Runs `seconds` with `inputs` in 10 ms steps; returns the outputs after every step.
fn run(dw: &mut Drawworks, inputs: StepInputs, seconds: f64) -> Vec<Outputs> {
    let steps = (seconds / 0.01).round() as usize;
    (0..steps)
        .map(|_| {
            dw.step(0.01, &inputs).unwrap();
            *dw.outputs()
        })
        .collect()
}

fn moving(speed: f64) -> StepInputs {
    StepInputs {
        hook_load: STRING_LOAD_N,
        hook_speed_command: speed,
        ..Default::default()
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn at_rest_every_line_carries_the_load_over_n() {
    // Frictionless split at rest: fast = dead = (W + m g)/n; the indicator shows W + m g.
    let c = config(10);
    let mut dw = Drawworks::new(c.clone()).unwrap();
    dw.initialize(STRING_LOAD_N).unwrap();
    let total = STRING_LOAD_N + weight(&c);
    let out = run(
        &mut dw,
        StepInputs {
            brake_engaged: true,
            ..moving(0.0)
        },
        2.0,
    );
    let o = out.last().unwrap();
    assert!(rel(o.fast_line_tension, total / 10.0) < 1e-9);
    assert!(rel(o.dead_line_tension, total / 10.0) < 1e-9);
    assert!(rel(o.measured_hook_load, total) < 1e-9);
    assert!(o.hook_displacement.abs() < 1e-9 && o.drum_speed == 0.0);
}

#[test]
fn constant_speed_hoisting_fast_line_tension_is_load_over_n_e() {
    // Bourgoyne's block-and-tackle: F_fast = (W + m g)/(n E), E = K(1 − Kⁿ)/(n(1 − K)),
    // dead line = F_fast Kⁿ, at a steady 0.5 m/s with the string load held constant.
    for n in [6, 8, 10] {
        let c = config(n);
        let k = c.sheave_efficiency;
        let mut dw = Drawworks::new(c.clone()).unwrap();
        dw.initialize(STRING_LOAD_N).unwrap();
        let o = *run(&mut dw, moving(-0.5), 40.0).last().unwrap();
        let total = STRING_LOAD_N + weight(&c);
        let fast = total / (f64::from(n) * hoisting_efficiency(n, k));
        assert!(
            (o.hook_velocity + 0.5).abs() < 1e-4,
            "{n} lines: {}",
            o.hook_velocity
        );
        assert!(
            rel(o.fast_line_tension, fast) < 1e-4,
            "{n} lines: {} vs {fast}",
            o.fast_line_tension
        );
        assert!(rel(o.dead_line_tension, fast * k.powi(n as i32)) < 1e-4);
        // Power at the drum = fast-line tension × fast-line speed = W v / E.
        assert!(rel(o.motor_power, fast * f64::from(n) * 0.5) < 1e-3);
    }
}

#[test]
fn constant_speed_lowering_fast_line_tension_follows_the_reversed_friction() {
    // Lowering (module doc of `tackle`): F_fast = W (1 − K) Kⁿ/(1 − Kⁿ),
    // dead line = W (1 − K)/(1 − Kⁿ); the motor regenerates W v × lowering factor.
    for n in [6, 8, 10] {
        let c = config(n);
        let k = c.sheave_efficiency;
        let mut dw = Drawworks::new(c.clone()).unwrap();
        dw.initialize(STRING_LOAD_N).unwrap();
        let o = *run(&mut dw, moving(0.5), 40.0).last().unwrap();
        let total = STRING_LOAD_N + weight(&c);
        let fast = total * lowering_factor(n, k) / f64::from(n);
        let dead = total * (1.0 - k) / (1.0 - k.powi(n as i32));
        assert!((o.hook_velocity - 0.5).abs() < 1e-4);
        assert!(rel(o.fast_line_tension, fast) < 1e-4, "{n} lines");
        assert!(rel(o.dead_line_tension, dead) < 1e-4, "{n} lines");
        assert!(o.motor_power < 0.0, "regenerating: {}", o.motor_power);
        assert!(rel(-o.motor_power, fast * f64::from(n) * 0.5) < 1e-3);
    }
}

#[test]
fn weight_indicator_reads_the_same_load_lighter_hoisting_than_lowering() {
    // n T_dead: hoisting (W+mg) n K^{n−1}(1−K)/(1−Kⁿ), lowering (W+mg) n (1−K)/(1−Kⁿ);
    // their ratio is K^{n−1} (0.702 for 10 lines at K = 0.9615).
    let c = config(10);
    let k = c.sheave_efficiency;
    let total = STRING_LOAD_N + weight(&c);
    let mut measured = Vec::new();
    for speed in [-0.5, 0.5] {
        let mut dw = Drawworks::new(c.clone()).unwrap();
        dw.initialize(STRING_LOAD_N).unwrap();
        measured.push(
            run(&mut dw, moving(speed), 40.0)
                .last()
                .unwrap()
                .measured_hook_load,
        );
    }
    let factor = 10.0 * (1.0 - k) / (1.0 - k.powi(10));
    assert!(rel(measured[0], total * factor * k.powi(9)) < 1e-4);
    assert!(rel(measured[1], total * factor) < 1e-4);
    assert!(measured[0] < total && measured[1] > total);
}

#[test]
fn block_rings_on_its_line_at_the_damped_natural_frequency() {
    // Drum held by the brake: the block is a mass on a damped spring,
    // ω_d = √(k/m − (c/2m)²); a load step ΔW settles at ΔW/k with log decrement 2π ζ/√(1−ζ²).
    let c = config(10);
    let (k, m, damping) = (c.line_stiffness, c.travelling_mass, c.line_damping);
    let mut dw = Drawworks::new(c.clone()).unwrap();
    dw.initialize(STRING_LOAD_N).unwrap();
    let step = 50e3;
    let inputs = StepInputs {
        hook_load: STRING_LOAD_N + step,
        brake_engaged: true,
        ..Default::default()
    };
    let h = 1e-4;
    let mut crossings = Vec::new();
    let mut peaks = Vec::new();
    let mut last = (0.0, 0.0);
    for i in 1..=300_000 {
        dw.step(h, &inputs).unwrap();
        let o = *dw.outputs();
        let t = i as f64 * h;
        if last.1 > 0.0 && o.hook_velocity <= 0.0 {
            // Downward swing ends: interpolate the zero of the velocity, keep the peak.
            crossings.push(t - h * o.hook_velocity / (o.hook_velocity - last.1));
            peaks.push(o.hook_displacement - step / k);
        }
        last = (t, o.hook_velocity);
    }
    let periods: Vec<f64> = crossings.windows(2).map(|w| w[1] - w[0]).collect();
    let period = periods.iter().sum::<f64>() / periods.len() as f64;
    let zeta = damping / (2.0 * (k * m).sqrt());
    let omega_d = (k / m - (damping / (2.0 * m)).powi(2)).sqrt();
    assert!(
        rel(period, std::f64::consts::TAU / omega_d) < 1e-3,
        "{period}"
    );
    let decrement = (peaks[0] / peaks[1]).ln();
    let expected = std::f64::consts::TAU * zeta / (1.0 - zeta * zeta).sqrt();
    assert!(rel(decrement, expected) < 0.02, "{decrement} vs {expected}");
    assert!(rel(dw.outputs().hook_displacement, step / k) < 1e-3);
}

#[test]
fn motor_power_limit_caps_the_hoisting_speed_at_power_times_efficiency_over_load() {
    // Steady hoisting at the power limit: P = F_fast n v = (W + m g) v / E, so
    // v = P E / (W + m g), whatever speed the driller asks for.
    let c = config(10);
    let load = 2.0e6;
    let mut dw = Drawworks::new(c.clone()).unwrap();
    dw.initialize(load).unwrap();
    let inputs = StepInputs {
        hook_load: load,
        hook_speed_command: -3.0,
        ..Default::default()
    };
    let o = *run(&mut dw, inputs, 60.0).last().unwrap();
    let e = hoisting_efficiency(10, c.sheave_efficiency);
    let v = c.motor_power_limit * e / (load + weight(&c));
    assert!(
        rel(-o.hook_velocity, v) < 1e-3,
        "{} vs {v}",
        o.hook_velocity
    );
    assert!(rel(o.motor_power, c.motor_power_limit) < 1e-6);
    assert!(
        o.motor_torque < c.motor_torque_limit,
        "the torque limit is not what binds"
    );
}

#[test]
fn brake_holds_its_load_and_lets_a_heavier_one_slip() {
    // Static friction of the brake: below brake_holding_torque nothing moves (and the driller's
    // lever does nothing); above it the drum pays out. Once paying out, the sheave friction
    // lowers the fast-line tension to the lowering factor 0.80 of W/n (10 lines), which
    // helps the brake: a load 20 % too heavy at rest slips and is caught again; 50 % too
    // heavy runs away.
    let c = config(10);
    let r = c.drum_radius;
    let holdable = c.brake_holding_torque / r * 10.0 - weight(&c);
    let mut dw = Drawworks::new(c.clone()).unwrap();
    dw.initialize(0.9 * holdable).unwrap();
    let held = StepInputs {
        hook_load: 0.9 * holdable,
        hook_speed_command: -1.0,
        brake_engaged: true,
        ..Default::default()
    };
    let o = *run(&mut dw, held, 5.0).last().unwrap();
    assert!(o.hook_displacement.abs() < 1e-9 && o.drum_speed == 0.0);
    assert!(rel(o.brake_torque, (0.9 * holdable + weight(&c)) * r / 10.0) < 1e-9);
    let too_heavy = StepInputs {
        hook_load: 1.5 * holdable,
        ..held
    };
    let o = *run(&mut dw, too_heavy, 2.0).last().unwrap();
    assert!(o.drum_speed < -0.1 && o.hook_velocity > 0.01, "{o:?}");
    assert_eq!(o.brake_torque, c.brake_holding_torque);
    assert!(matches!(
        dw.initialize(1.2 * holdable),
        Err(Error::BrakeCannotHold { .. })
    ));
}

#[test]
fn releasing_the_brake_hands_the_load_to_the_motor_without_a_drop() {
    // The drive's integral holds the load torque while braked: at release the hook stays.
    let mut dw = Drawworks::new(config(10)).unwrap();
    dw.initialize(STRING_LOAD_N).unwrap();
    let out = run(&mut dw, moving(0.0), 5.0);
    let worst = out
        .iter()
        .map(|o| o.hook_displacement.abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-3, "the hook moved {worst} m");
}

#[test]
fn string_in_the_slips_lifts_only_when_the_lines_carry_its_weight() {
    // Picking up off the slips: the block stays while line pull − m g < W, then rises; the
    // line force at lift-off is W + m g.
    let c = config(10);
    let mut dw = Drawworks::new(c.clone()).unwrap();
    dw.initialize(0.0).unwrap();
    let inputs = StepInputs {
        string_in_slips: true,
        ..moving(-0.2)
    };
    let mut lift_off = None;
    for _ in 0..3000 {
        dw.step(1e-3, &inputs).unwrap();
        let o = *dw.outputs();
        if o.hook_velocity < 0.0 {
            lift_off = Some(o);
            break;
        }
        assert_eq!(o.hook_displacement, 0.0);
    }
    let o = lift_off.expect("the string lifts");
    assert!(
        rel(o.line_force, STRING_LOAD_N + weight(&c)) < 0.01,
        "{}",
        o.line_force
    );
}

#[test]
fn wrap_layers_step_the_drum_radius() {
    // Nested layers: r_j = r₀ + j d √3/2 after each full layer of wraps 2π r.
    let c = DrawworksConfig {
        wraps_per_layer: 40,
        ..config(10)
    };
    let (r0, d) = (c.drum_radius, c.line_diameter);
    let layer0 = 40.0 * std::f64::consts::TAU * r0;
    assert_eq!(c.drum_radius_at(0.5 * layer0), r0);
    assert!(rel(c.drum_radius_at(layer0 + 1.0), r0 + d * 0.75f64.sqrt()) < 1e-12);
    // Spooling 28 m of block travel (280 m of line) moves the radius up across layers.
    let mut dw = Drawworks::new(c).unwrap();
    dw.initialize(STRING_LOAD_N).unwrap();
    let o = *run(&mut dw, moving(-1.0), 30.0).last().unwrap();
    assert!(o.drum_radius > r0 + d, "{}", o.drum_radius);
    assert!(
        (o.hook_velocity + 1.0).abs() < 0.01,
        "the loop follows the command"
    );
}

#[test]
fn state_round_trips_through_serde_and_continues_identically() {
    let mut dw = Drawworks::new(config(10)).unwrap();
    dw.initialize(STRING_LOAD_N).unwrap();
    run(&mut dw, moving(-0.7), 3.0);
    let saved = serde_json::to_string(dw.state()).unwrap();
    let a = run(&mut dw, moving(0.3), 2.0);
    dw.set_state(serde_json::from_str(&saved).unwrap()).unwrap();
    let b = run(&mut dw, moving(0.3), 2.0);
    assert_eq!(a, b);
}

#[test]
fn impossible_parameters_are_refused_naming_the_field() {
    let cases: Vec<(DrawworksConfig, &str)> = vec![
        (
            DrawworksConfig {
                lines: 0,
                ..config(10)
            },
            "lines",
        ),
        (
            DrawworksConfig {
                sheave_efficiency: 1.01,
                ..config(10)
            },
            "sheave_efficiency",
        ),
        (
            DrawworksConfig {
                sheave_efficiency: f64::NAN,
                ..config(10)
            },
            "sheave_efficiency",
        ),
        (
            DrawworksConfig {
                travelling_mass: -1.0,
                ..config(10)
            },
            "travelling_mass",
        ),
        (
            DrawworksConfig {
                line_stiffness: 0.0,
                ..config(10)
            },
            "line_stiffness",
        ),
        (
            DrawworksConfig {
                line_damping: -5.0,
                ..config(10)
            },
            "line_damping",
        ),
        (
            DrawworksConfig {
                motor_power_limit: f64::INFINITY,
                ..config(10)
            },
            "motor_power_limit",
        ),
        (
            DrawworksConfig {
                wraps_per_layer: 10,
                initial_line_on_drum: 1e6,
                ..config(10)
            },
            "initial_line_on_drum",
        ),
    ];
    for (c, field) in cases {
        match Drawworks::new(c) {
            Err(Error::InvalidParameter { name, .. } | Error::OutOfRange { name, .. }) => {
                assert_eq!(name, field)
            }
            other => panic!("{field}: {other:?}"),
        }
    }
}

#[test]
fn suspicious_parameters_run_with_a_warning_naming_them() {
    assert_eq!(config(10).validate(), Ok(vec![]));
    for (c, field) in [
        (
            DrawworksConfig {
                sheave_efficiency: 0.85,
                ..config(10)
            },
            "sheave_efficiency = 0.85: legal but below 0.9",
        ),
        (config(20), "lines = 20: legal but above 16"),
        (
            DrawworksConfig {
                motor_power_limit: 1.2e7,
                ..config(10)
            },
            "motor_power_limit = 1.2e7 W: legal but above 1e7 W",
        ),
    ] {
        let warnings = c.validate().unwrap();
        assert_eq!(warnings.len(), 1, "{warnings:?}");
        assert!(warnings[0].starts_with(field), "{warnings:?}");
        assert!(Drawworks::new(c).is_ok(), "{field}: legal, so it runs");
    }
}

#[test]
fn bad_inputs_are_refused_and_change_nothing() {
    let mut dw = Drawworks::new(config(10)).unwrap();
    dw.initialize(STRING_LOAD_N).unwrap();
    run(&mut dw, moving(-0.5), 1.0);
    let before = dw.state().clone();
    for (inputs, h) in [
        (
            StepInputs {
                hook_load: f64::NAN,
                ..moving(0.0)
            },
            0.01,
        ),
        (
            StepInputs {
                hook_load: -3e7,
                ..moving(0.0)
            },
            0.01,
        ),
        (
            StepInputs {
                hook_speed_command: f64::INFINITY,
                ..moving(0.0)
            },
            0.01,
        ),
        (
            StepInputs {
                hook_speed_command: 20.0,
                ..moving(0.0)
            },
            0.01,
        ),
        (
            StepInputs {
                wob_setpoint: -1e300,
                ..moving(0.0)
            },
            0.01,
        ),
        (
            StepInputs {
                hook_load: 1e300,
                ..moving(0.0)
            },
            0.01,
        ),
        (moving(0.0), 0.0),
        (moving(0.0), f64::NAN),
        (moving(0.0), -1e300),
    ] {
        let e = dw.step(h, &inputs).unwrap_err();
        assert!(
            matches!(e, Error::InvalidInput { .. } | Error::OutOfRange { .. }),
            "{e:?}"
        );
        assert_eq!(dw.state(), &before);
        // Numbers are shown readably: 1e300, not 300 digits.
        let message = e.to_string();
        assert!(message.len() < 200, "{message}");
    }
    let e = dw
        .step(
            0.01,
            &StepInputs {
                hook_load: -1e300,
                ..moving(0.0)
            },
        )
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "hook_load = -1e300 N: outside the valid range [-2e7, 2e7] N"
    );
    // A master's rounding of zero is not an error.
    dw.step(
        0.01,
        &StepInputs {
            hook_load: -1e-3,
            ..moving(0.0)
        },
    )
    .unwrap();
    // The drawworks starts holding the string: a string pushing the hook up is refused at
    // initialization, not in a step.
    assert!(dw.initialize(-5.0).is_err());
}

#[test]
fn internal_step_is_a_tenth_of_the_fastest_time_scale() {
    let dw = Drawworks::new(config(10)).unwrap();
    assert_eq!(dw.internal_step(), 1e-3);
    let stiff = Drawworks::new(DrawworksConfig {
        line_stiffness: 1e9,
        ..config(10)
    })
    .unwrap();
    // √(1e9/35000) = 169 rad/s dominates the sum 169 + 0.69 (damping) + 5 (speed_gain/J)
    // + 2.5 (√(speed_integral_gain/J)) + 14.8 (drum on line) = 192 rad/s: dt = 0.1/192.
    assert!((stiff.internal_step() - 0.1 / 192.0).abs() < 1e-6);
}

#[test]
fn a_stopped_line_keeps_the_tension_split_it_ran_with() {
    // Dahl sheave friction: hoisting stopped by the brake (the drum never turns back), the
    // lines keep the hoisting split, dead/fast = Kⁿ; 0.5 m of lowering (5 m of fast line,
    // 100 s₀) turns it to the lowering split, dead/fast = K⁻ⁿ.
    let c = config(10);
    let k = c.sheave_efficiency;
    let mut dw = Drawworks::new(c.clone()).unwrap();
    dw.initialize(STRING_LOAD_N).unwrap();
    run(&mut dw, moving(-0.5), 10.0);
    let braked = StepInputs {
        brake_engaged: true,
        ..moving(0.0)
    };
    let o = *run(&mut dw, braked, 10.0).last().unwrap();
    assert_eq!(o.drum_speed, 0.0);
    assert!(rel(o.dead_line_tension / o.fast_line_tension, k.powi(10)) < 1e-6);
    run(&mut dw, moving(0.5), 1.0);
    let o = *run(&mut dw, braked, 10.0).last().unwrap();
    assert!(rel(o.dead_line_tension / o.fast_line_tension, k.powi(-10)) < 1e-6);
}

#[test]
fn a_hook_load_rate_equals_the_same_ramp_in_small_steps() {
    // hook_load_rate: each sub-step takes the load at its middle, so one 1 s step with a
    // rate equals a thousand 1 ms steps given the ramp's mid-step values.
    let rate = 2.0e5;
    let mut one = Drawworks::new(config(10)).unwrap();
    one.initialize(STRING_LOAD_N).unwrap();
    let mut many = one.clone();
    one.step(
        1.0,
        &StepInputs {
            hook_load_rate: rate,
            ..moving(-0.3)
        },
    )
    .unwrap();
    for k in 0..1000 {
        let load = STRING_LOAD_N + rate * (k as f64 + 0.5) * 1e-3;
        many.step(
            1e-3,
            &StepInputs {
                hook_load: load,
                ..moving(-0.3)
            },
        )
        .unwrap();
    }
    let (a, b) = (one.outputs(), many.outputs());
    assert!((a.hook_displacement - b.hook_displacement).abs() < 1e-12);
    assert!((a.fast_line_tension - b.fast_line_tension).abs() < 1e-6);
    assert!(
        a.line_force > STRING_LOAD_N + 1.0e5,
        "the ramp reached the lines"
    );
}
