//! The bit: a prescribed WOB (negative = a pull on a stuck bit) and drilling on bottom
//! (issue 9). Each test says in a comment which independent result it compares with.
#![allow(clippy::field_reassign_with_default)]

#[path = "../../tests/common/mod.rs"]
mod common;
mod shipped;

use std::path::Path;

use common::{build, buoyed_weight, run, vertical};
use dynamic_torque_drag::bit::{BitConfig, BitModel};
use dynamic_torque_drag::models::{StaticMode, static_hook_load};
use dynamic_torque_drag::{FrictionModel, ModelConfig, StepInput};
use rig::{RigFile, RigSample};
use shipped::rig_scenario;

// Compared with: the force balance of a vertical string (no wall contact) pulled at the
// bit: hook load = buoyed weight + pull.
#[test]
fn negative_prescribed_wob_pulls_on_a_stuck_bit() {
    let length = 1500.0;
    let c = vertical(length);
    let pull = 50e3;
    let mut sim = build(&c, -pull);
    let expected = buoyed_weight(&c, &c.string.sections[0]) * length + pull;
    let at_start = sim.outputs().hook_load;
    assert!(
        (at_start - expected).abs() / expected < 1e-3,
        "{at_start} vs {expected}"
    );
    for _ in 0..100 {
        sim.advance(0.01, &StepInput::ramp_to(0.0, -pull))
            .expect("a pull is accepted");
    }
    let later = sim.outputs().hook_load;
    assert!(
        (later - expected).abs() / expected < 1e-3,
        "{later} vs {expected}"
    );
    assert_eq!(sim.outputs().wob, -pull);
}

// Compared with: a master's rounding of a zero WOB (−1e-3 N) is a zero WOB to within
// 1e-3 N: the run goes on and the hook load is the hanging one.
#[test]
fn rounding_below_zero_wob_never_ends_a_run() {
    let length = 1000.0;
    let c = vertical(length);
    let mut sim = build(&c, 0.0);
    for k in 0..50 {
        let wob = if k % 2 == 0 { -1e-3 } else { 0.0 };
        let input = StepInput {
            wob,
            wob_rate: -1e-3,
            ..Default::default()
        };
        sim.advance(0.01, &input).expect("rounding is accepted");
    }
    let expected = buoyed_weight(&c, &c.string.sections[0]) * length;
    let load = sim.outputs().hook_load;
    assert!(
        (load - expected).abs() / expected < 1e-3,
        "{load} vs {expected}"
    );
    let refused = sim.advance(0.01, &StepInput::ramp_to(0.0, f64::NAN));
    assert!(refused.is_err(), "a NaN WOB is still refused");
}

fn on_bottom(mut c: ModelConfig, bit: BitConfig) -> ModelConfig {
    c.bit = BitConfig {
        bit_model: BitModel::OnBottom,
        ..bit
    };
    c
}

// Compared with: the statics of a vertical string lowered by δ past the tag: the string
// (compliance Σ Δs/EA) and the rock (1/k) in series carry W = δ / (Σ Δs/EA + 1/k); the
// hook load drops by W from the buoyed weight, and the bit sits W/k into the rock.
#[test]
fn tagging_bottom_from_above_builds_the_wob_of_string_and_rock_in_series() {
    let length = 1000.0;
    let offset = 0.5;
    let stiffness = 1e6;
    let c = on_bottom(
        vertical(length),
        BitConfig {
            bottom_offset: offset,
            contact_stiffness: stiffness,
            motor_speed: 0.0,
            ..BitConfig::default()
        },
    );
    let mut sim = build(&c, 0.0);
    let compliance: f64 = sim.mesh().seg_stiffness.iter().map(|k| 1.0 / k).sum();
    let weight = buoyed_weight(&c, &c.string.sections[0]) * length;
    let delta = 0.1;
    let (mut tagged_at, mut free_before_tag) = (None, true);
    run(
        &mut sim,
        30.0,
        0.01,
        0.0,
        |t| (0.1 * t).min(offset + delta),
        |s| {
            let o = s.outputs();
            if o.on_bottom == 1 && tagged_at.is_none() {
                tagged_at = Some(o.time);
            }
            if tagged_at.is_none() {
                free_before_tag &= o.wob_downhole == 0.0 && o.bit_displacement < offset;
            }
        },
    );
    assert!(
        free_before_tag,
        "the bit is free until it reaches the bottom"
    );
    // Bit reaches the bottom when the hook has moved the offset (plus a wave travel time).
    let tag = tagged_at.expect("the bit tags bottom");
    assert!((tag - offset / 0.1).abs() < 0.5, "tagged at {tag} s");
    let o = sim.outputs();
    let expected = delta / (compliance + 1.0 / stiffness);
    assert!(
        (o.wob_downhole - expected).abs() / expected < 0.01,
        "{} vs {expected}",
        o.wob_downhole
    );
    assert!(
        (weight - o.hook_load - o.wob_downhole).abs() / o.wob_downhole < 0.01,
        "{} vs {}",
        weight - o.hook_load,
        o.wob_downhole
    );
    let penetration = o.bit_displacement - offset;
    let static_penetration = o.wob_downhole / stiffness;
    assert!(
        (penetration - static_penetration).abs() / static_penetration < 0.01,
        "{penetration} vs {static_penetration}"
    );
    assert_eq!(o.rop, 0.0, "no motor, no rotation: no drilling");
    assert!((o.hole_depth - (length + offset)).abs() < 1e-9);
}

// Compared with: steady drilling of a vertical string lowered at a constant speed v: the
// bit follows the bottom at v, so the drilling law (Detournay et al. 2008) fixes the WOB,
// W = W* + ζ ε a (2π v / Ω), Ω the motor speed; the hole deepens by v t. The string has
// a little torsional damping (0.1 N·m·s/rad per m): without any, the motor's reactive
// torque, which grows with the WOB, and the ROP, which grows with the bit speed, drive
// an axial-torsional oscillation of the frictionless vertical string that never settles.
#[test]
fn steady_drilling_rop_equals_the_drilling_law_at_the_downhole_wob_and_bit_speed() {
    let length = 1000.0;
    let bit = BitConfig::default();
    let mut c = on_bottom(vertical(length), bit.clone());
    c.rotation.torsional_damping = 0.1;
    let mut sim = build(&c, 0.0);
    let v = 36.0 / 3600.0;
    let duration = 80.0;
    let mut late = Vec::new();
    run(
        &mut sim,
        duration,
        0.01,
        0.0,
        |t| v * t,
        |s| {
            if s.outputs().time > duration - 20.0 {
                late.push(*s.outputs());
            }
        },
    );
    let mean = |f: fn(&dynamic_torque_drag::Outputs) -> f64| {
        late.iter().map(f).sum::<f64>() / late.len() as f64
    };
    let omega = bit.motor_speed + sim.outputs().bit_rotary_speed;
    let expected_wob = bit.wob_threshold
        + bit.cutting_ratio
            * bit.specific_energy
            * 0.5
            * bit.bit_diameter
            * std::f64::consts::TAU
            * v
            / omega;
    let wob = mean(|o| o.wob_downhole);
    let rop = mean(|o| o.rop);
    assert!(
        (rop - v).abs() / v < 0.01,
        "ROP {} m/h vs {} m/h",
        rop * 3600.0,
        v * 3600.0
    );
    assert!(
        (wob - expected_wob).abs() / expected_wob < 0.01,
        "WOB {wob} vs {expected_wob}"
    );
    let o = sim.outputs();
    assert!((o.rop - bit.rop(o.wob_downhole, omega)).abs() < 1e-9 + 0.01 * v);
    // Torque law fed to the string: the bit torque is μ_b W D / 3 and the string winds.
    assert!(
        (o.bit_torque - bit.torque(o.wob_downhole, omega)).abs() < 1e-6 * o.bit_torque.abs() + 1e-9
    );
    assert!(
        o.string_twist > 0.0,
        "the motor's reactive torque winds the string"
    );
    assert_eq!(o.on_bottom, 1);
    let drilled = o.hole_depth - length;
    assert!(
        drilled > 0.5 * v * duration && drilled < v * duration,
        "{drilled}"
    );
}

#[test]
fn on_bottom_refuses_rigid_strings_and_too_stiff_a_rock() {
    let mut c = on_bottom(vertical(500.0), BitConfig::default());
    c.friction.model = FrictionModel::Static;
    let message = c.build(Path::new("."), 0.0).unwrap_err().to_string();
    assert!(
        message.contains("bit_model") && message.contains("elastic"),
        "{message}"
    );
    let mut c = on_bottom(vertical(500.0), BitConfig::default());
    c.bit.contact_stiffness = 5e10;
    let message = c.build(Path::new("."), 0.0).unwrap_err().to_string();
    assert!(
        message.contains("contact_stiffness") && message.contains("at most"),
        "{message}"
    );
}

/// Means of `f` over the samples after `from` seconds.
fn mean_after(series: &[RigSample], from: f64, f: fn(&RigSample) -> f64) -> f64 {
    let late: Vec<f64> = series.iter().filter(|s| s.time >= from).map(f).collect();
    late.iter().sum::<f64>() / late.len() as f64
}

/// Runs a rig scenario of `scenarios/rig/`, optionally with the top drive at (rpm, ROP
/// limit m/s).
fn rig_run(name: &str, turning: Option<(f64, f64)>) -> (RigFile, Vec<RigSample>) {
    let mut file = rig_scenario(name);
    if let Some((rpm, rop_limit)) = turning {
        file.scenario.driller.rotary_speed_rpm = vec![[0.0, rpm]];
        file.scenario.drawworks.rop_limit = rop_limit;
    }
    let (series, _) = file.run(|_| {}).expect("runs");
    (file, series)
}

// Compared with: the static soft string (Johancsik) of the same well and string sliding
// down with the downhole WOB W the run settles to: the surface WOB the autodriller holds is
// the hook-load change HL_slack-off(0) − HL_slack-off(W), so surface − downhole WOB must be
// the drag change HL(0) − HL(W) − W the static model gives for that W (within 2 %). And the
// ROP is the drilling law's at W and the motor's speed.
#[test]
fn autodriller_sliding_holds_the_set_point_and_loses_the_static_drag_to_the_bit() {
    let (file, series) = rig_run("autodriller_sliding.toml", None);
    let settled = file.scenario.duration - 60.0;
    let surface = mean_after(&series, settled, |s| s.surface_wob);
    let downhole = mean_after(&series, settled, |s| s.wob_downhole);
    let rop = mean_after(&series, settled, |s| s.rop_m_h) / 3600.0;
    assert!(
        series.iter().any(|s| s.tagged == 1),
        "the autodriller sees the tag"
    );
    assert!(
        (surface - 100e3).abs() < 1e3,
        "surface WOB {surface} holds the 100 kN set point"
    );
    let spread = series
        .iter()
        .filter(|s| s.time >= settled)
        .map(|s| (s.wob_downhole - downhole).abs())
        .fold(0.0, f64::max);
    assert!(
        spread < 0.05 * downhole,
        "downhole WOB settled: ±{spread} N about {downhole} N"
    );
    let mesh = file.scenario.model.mesh(&file.base).unwrap();
    let drag = static_hook_load(&mesh, StaticMode::SlackOff, 0.0)
        - static_hook_load(&mesh, StaticMode::SlackOff, downhole)
        - downhole;
    let difference = surface - downhole;
    eprintln!(
        "sliding: surface {surface:.0} N, downhole {downhole:.0} N, static drag {drag:.0} N, ROP {:.2} m/h",
        rop * 3600.0
    );
    assert!(
        (difference - drag).abs() / drag < 0.02,
        "surface − downhole WOB {difference} N vs static drag {drag} N"
    );
    let bit = &file.scenario.model.bit;
    let law = bit.rop(downhole, bit.motor_speed);
    assert!((rop - law).abs() / law < 0.02, "ROP {rop} vs law {law}");
}

// Compared with: the combined friction of SPEC §6: turning at r_c ω ≫ the ROP leaves only
// the share v/|w| ≈ ROP/(r_c ω) (≈ 4 % at 60 rpm and 50 m/h) of the axial drag, so the
// downhole WOB comes to the surface WOB. What is left is the drag share of the tare: the
// autodriller tares while approaching at its ROP limit (120 m/h), faster than it then
// drills, so the tare holds more axial drag than the drilling string and the downhole WOB
// ends a little above the surface WOB: by about (v_a/|w_a| − v_d/|w_d|) × the sliding
// friction of the whole string (≈ 80 kN), some 4 kN at 60 rpm; the bound is a quarter of
// the sliding difference. The ROP limit is raised to
// 120 m/h: at 120 rpm + the motor's 150 rpm the bit drills 64 m/h at 100 kN, and the
// default 60 m/h limit would hold the surface WOB below its set point.
#[test]
fn autodriller_with_rotation_brings_the_downhole_wob_to_the_surface_wob() {
    let mut differences = Vec::new();
    for rpm in [0.0, 60.0, 120.0] {
        let (file, series) = rig_run("autodriller_sliding.toml", Some((rpm, 120.0 / 3600.0)));
        let settled = file.scenario.duration - 60.0;
        let surface = mean_after(&series, settled, |s| s.surface_wob);
        let downhole = mean_after(&series, settled, |s| s.wob_downhole);
        eprintln!(
            "{rpm} rpm: surface {surface:.0} N, downhole {downhole:.0} N, ROP {:.2} m/h, surface torque {:.0} N·m, hook load {:.0} N",
            mean_after(&series, settled, |s| s.rop_m_h),
            mean_after(&series, settled, |s| s.surface_torque),
            mean_after(&series, settled, |s| s.hook_load)
        );
        // Turning, the loop holds the mean within 2 % (98.5 kN at 120 rpm: not settled
        // further in the 300 s).
        assert!(
            (surface - 100e3).abs() < 2e3,
            "{rpm} rpm: surface WOB {surface}"
        );
        differences.push(surface - downhole);
    }
    let [sliding, slow, fast] = differences[..] else {
        unreachable!()
    };
    assert!(
        slow.abs() < 0.25 * sliding && fast.abs() < 0.25 * sliding,
        "60 rpm leaves {slow} N, 120 rpm {fast} N of the sliding {sliding} N"
    );
    assert!(
        fast < 0.0 && slow < 0.0,
        "the tare's drag share shows: 60 rpm {slow} N, 120 rpm {fast} N"
    );
}

// Compared with: kinematics: the bit hangs 0.5 m above the bottom, so it tags when the hook
// has moved 0.5 m, give or take the change of the string's stretch as it starts to slide
// (a few centimetres); the rest of the hook travel builds WOB, and the weight indicator's
// drop shows the tag at surface some seconds later (filter and threshold).
#[test]
fn tagging_bottom_in_the_rig_builds_the_wob_and_the_surface_sees_it() {
    let (_, series) = rig_run("tag_bottom.toml", None);
    let downhole_tag = series
        .iter()
        .find(|s| s.on_bottom == 1)
        .expect("tags bottom");
    let surface_tag = series
        .iter()
        .find(|s| s.tagged == 1)
        .expect("the display sees it");
    assert!(
        (downhole_tag.hook_displacement - 0.5).abs() < 0.05,
        "tag with the hook at {} m",
        downhole_tag.hook_displacement
    );
    assert!(
        surface_tag.time >= downhole_tag.time && surface_tag.time < downhole_tag.time + 10.0,
        "seen at surface at {} s",
        surface_tag.time
    );
    assert!(
        series
            .iter()
            .filter(|s| s.time < downhole_tag.time)
            .all(|s| s.wob_downhole == 0.0)
    );
    let last = series.last().unwrap();
    assert!(
        last.wob_downhole > 10e3 && last.surface_wob > last.wob_downhole,
        "{last:?}"
    );
    assert_eq!(
        last.rop_m_h, 0.0,
        "no motor, no rotation: the bit does not drill"
    );
}

/// Settled values of `scenarios/rig/vibrating_wob.toml` with the oscillating force at
/// `force` [N] and the bit's friction `bit_friction`, over the last 60 s (60 whole cycles of
/// the 1 Hz tool): (mean surface WOB, mean hook load, mean downhole WOB, downhole WOB half
/// range, mean ROP [m/s]), and the bit.
fn vibrating(force: f64, bit_friction: f64) -> ([f64; 5], BitConfig, f64) {
    let mut file = rig_scenario("vibrating_wob.toml");
    let bit = &mut file.scenario.model.bit;
    (bit.oscillator_force, bit.bit_friction) = (force, bit_friction);
    let bit = bit.clone();
    let lever = file.scenario.driller.speed.last().expect("a lever")[1];
    let (series, _) = file.run(|_| {}).expect("runs");
    let settled = file.scenario.duration - 60.0;
    let late: Vec<&RigSample> = series.iter().filter(|s| s.time > settled).collect();
    let (lo, hi) = late.iter().fold((f64::MAX, f64::MIN), |(lo, hi), s| {
        (lo.min(s.wob_downhole), hi.max(s.wob_downhole))
    });
    let values = [
        mean_after(&series, settled, |s| s.surface_wob),
        mean_after(&series, settled, |s| s.hook_load),
        mean_after(&series, settled, |s| s.wob_downhole),
        0.5 * (hi - lo),
        mean_after(&series, settled, |s| s.rop_m_h) / 3600.0,
    ];
    eprintln!(
        "tool {force} N, mu_b {bit_friction}: surface WOB {:.0} N, hook load {:.0} N, downhole WOB {:.0} ± {:.0} N (min {lo:.0}), ROP {:.2} m/h",
        values[0],
        values[1],
        values[2],
        values[3],
        values[4] * 3600.0
    );
    (values, bit, lever)
}

// Compared with: the drilling law at steady state. The hook descends at v, so the bit
// must drill at v on average; the law is linear in W above W*, so with the bit turning at
// the constant motor speed Ω the mean downhole WOB is W* + 2π ζ ε a v / Ω (100.4 kN at
// 36 m/h), however the WOB vibrates, as long as it stays above W* (no bit bounce). That
// holds without the oscillating force, and with it when the bit has no torque (μ_b = 0):
// with torque, the motor's reactive torque, rising and falling with the WOB, rocks the
// string, the bit speed drops when the WOB peaks, and the mean WOB must rise to keep the
// ROP (asserted as the direction). The bit sees the force whole (the rock, 1e8 N/m, is far
// stiffer than the string). The driller: on a stiff bottom the force hardly moves the
// string (0.5 mm at the bit), so without the torque the surface WOB is the still one
// (within 2 kN); with it the rocking takes axial drag away (combined friction, v/|w|): less
// surface WOB, more hook load, by more than 20 kN.
#[test]
fn vibrating_wob_on_bottom_keeps_the_drilling_laws_mean_and_only_the_rocking_takes_drag_away() {
    let (still, bit, v) = vibrating(0.0, BitConfig::default().bit_friction);
    let law_wob = bit.wob_threshold
        + std::f64::consts::TAU
            * bit.cutting_ratio
            * bit.specific_energy
            * 0.5
            * bit.bit_diameter
            * v
            / bit.motor_speed;
    let (shaken, _, _) = vibrating(50e3, BitConfig::default().bit_friction);
    let (no_torque, _, _) = vibrating(50e3, 0.0);
    for (name, [_, _, wob, half_range, rop]) in [
        ("still", still),
        ("shaken", shaken),
        ("no torque", no_torque),
    ] {
        assert!((rop - v).abs() < 0.01 * v, "{name}: ROP {rop} vs hook {v}");
        assert!(
            wob - half_range > bit.wob_threshold,
            "{name}: never below W*"
        );
    }
    assert!(
        (still[2] - law_wob).abs() < 0.01 * law_wob,
        "still: {} vs {law_wob}",
        still[2]
    );
    assert!(
        (no_torque[2] - law_wob).abs() < 0.01 * law_wob,
        "no torque: {} vs {law_wob}",
        no_torque[2]
    );
    assert!(
        shaken[2] > law_wob,
        "the torsional coupling raises the mean WOB"
    );
    for [_, _, _, half_range, _] in [shaken, no_torque] {
        assert!(
            (half_range - 50e3).abs() < 0.1 * 50e3,
            "the bit sees the tool"
        );
    }
    assert!(still[3] < 2e3, "without the tool the WOB is steady");
    assert!(
        (no_torque[0] - still[0]).abs() < 2e3,
        "an axial force at a bit on stiff rock takes no drag away: {} vs {}",
        no_torque[0],
        still[0]
    );
    assert!(
        shaken[0] < still[0] - 20e3 && shaken[1] > still[1] + 20e3,
        "the rocking takes drag away: surface WOB {} vs {}, hook load {} vs {}",
        shaken[0],
        still[0],
        shaken[1],
        still[1]
    );
}
