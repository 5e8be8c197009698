//! Slips and connections (SPEC §11): the string's top held in the slips, stands taken off
//! and added at its top with the state carried over.

mod common;

use std::path::Path;

use common::{build, buoyed_weight, frictionless, vertical};
use dynamic_torque_drag::connection::{set_stands_removed, top_segments_after};
use dynamic_torque_drag::{ModelConfig, Simulation, StepInput};

const STAND_M: f64 = 28.0;
const H: f64 = 0.01;

/// Kinetic energy of the string [J].
fn kinetic_energy(sim: &Simulation) -> f64 {
    let (m, v) = (&sim.mesh().node_mass, &sim.state().velocity);
    m.iter().zip(v).map(|(m, v)| 0.5 * m * v * v).sum()
}

/// Mass of the string [kg].
fn mass(sim: &Simulation) -> f64 {
    sim.mesh().node_mass.iter().sum()
}

/// One step `H` with the hook (string frame) going from `from` to `to`.
fn step(sim: &mut Simulation, from: f64, to: f64) {
    let input = StepInput {
        hook_displacement: from,
        hook_velocity: Some((to - from) / H),
        ..Default::default()
    };
    sim.advance(H, &input).expect("step");
}

/// Holds the hook (or the slips) where the top is for `duration` seconds.
fn hold(sim: &mut Simulation, duration: f64) {
    for _ in 0..(duration / H).round() as usize {
        let top = sim.outputs().hook_displacement;
        step(sim, top, top);
    }
}

/// The paper's string in a vertical frictionless hole of `depth` m in its mud, with the
/// mud's drag on the moving pipe exactly `drag` N·s/m² (no Couette term).
fn vertical_case(depth: f64, drag: f64) -> ModelConfig {
    let mut c = frictionless(vertical(depth));
    c.fluid.mud_damping_scale = 0.0;
    c.fluid.pipe_drag_coefficient = drag;
    c
}

/// Pulls one stand out: slips off, the hook up `STAND_M` at `speed` with half-cosine
/// ramps of `ramp` s, back to rest, slips set after `settle` s, the stand broken out.
/// Returns the hook load in the middle of the pull.
fn pull_stand(
    c: &ModelConfig,
    sim: &mut Simulation,
    stands: i32,
    speed: f64,
    ramp: f64,
    settle: f64,
) -> f64 {
    sim.set_slips(false);
    let top = sim.outputs().hook_displacement;
    // Distance −x(t) of a trapezoidal speed with half-cosine ramps: total STAND_M.
    let cruise = STAND_M / speed;
    let duration = cruise + ramp;
    let x = move |t: f64| -> f64 {
        let ramp_distance = |tau: f64| {
            speed
                * (tau / 2.0
                    - ramp / (2.0 * std::f64::consts::PI)
                        * (std::f64::consts::PI * tau / ramp).sin())
        };
        if t <= 0.0 {
            0.0
        } else if t < ramp {
            ramp_distance(t)
        } else if t < cruise {
            ramp_distance(ramp) + speed * (t - ramp)
        } else if t < duration {
            STAND_M - ramp_distance(duration - t)
        } else {
            STAND_M
        }
    };
    let steps = (duration / H).round() as usize;
    let middle = steps / 2;
    let mut load = f64::NAN;
    for k in 0..steps {
        let t = k as f64 * H;
        step(sim, top - x(t), top - x(t + H));
        if k + 1 == middle {
            load = sim.outputs().hook_load;
        }
    }
    hold(sim, settle);
    sim.set_slips(true);
    set_stands_removed(c, Path::new("."), sim, stands, STAND_M).expect("stand broken out");
    load
}

// Independent result: in a vertical frictionless hole the hook load at a steady pull is
// the string's buoyed weight plus the mud's drag, (q_b g + c v) per metre; a stand less
// takes (q_b g + c v) × 28 m off it, and at rest in the slips q_b g × 28 m.
#[test]
fn each_stand_out_takes_one_stands_buoyed_weight_off_the_hook_load() {
    let (depth, drag, speed) = (1000.0, 50.0, 0.5);
    let c = vertical_case(depth, drag);
    let w = buoyed_weight(&c, &c.string.sections[0]);
    let mut sim = build(&c, 0.0);
    sim.set_slips(true);
    let mut pulls = Vec::new();
    let mut slips = vec![sim.outputs().slips_load];
    for stand in 1..=10 {
        pulls.push(pull_stand(&c, &mut sim, stand, speed, 5.0, 30.0));
        slips.push(sim.outputs().slips_load);
    }
    let moving = (w + drag * speed) * STAND_M;
    for (k, pair) in pulls.windows(2).enumerate() {
        let drop = pair[0] - pair[1];
        println!(
            "stand {}: hook load at {speed} m/s falls by {drop:.3} N, expected {moving:.3} N",
            k + 2
        );
        assert!(
            (drop - moving).abs() < 1e-3 * moving,
            "stand {}: {drop} N, expected {moving} N",
            k + 2
        );
    }
    for (k, pair) in slips.windows(2).enumerate() {
        let drop = pair[0] - pair[1];
        println!(
            "stand {}: slips load falls by {drop:.3} N, expected {:.3} N",
            k + 1,
            w * STAND_M
        );
        assert!(
            (drop - w * STAND_M).abs() < 1e-3 * w * STAND_M,
            "stand {}: {drop} N",
            k + 1
        );
    }
}

// Independent result: pulling the hook up 28 m raises a hanging string at rest by 28 m,
// whatever its stretch; a connection does not move the bit. What remains is the Poisson
// effect of the mud's pressure, which the model applies at the connection (where the
// pipe now is): the pressure term (1 − 2ν) ρ g z A_s falls by (1 − 2ν) ρ g 28 m A_s along
// the string below, lengthening it by that over EA per metre.
#[test]
fn the_bit_ends_ten_stands_higher() {
    let (depth, drag) = (2700.0, 50.0);
    let c = vertical_case(depth, drag);
    let s = &c.string.sections[0];
    let mut sim = build(&c, 0.0);
    let start = sim.outputs().bit_depth;
    assert!(
        (start - depth).abs() < 1e-9,
        "bit depth at the start {start}"
    );
    sim.set_slips(true);
    for stand in 1..=10 {
        pull_stand(&c, &mut sim, stand, 0.9, 3.0, 40.0);
    }
    hold(&mut sim, 20.0);
    let end = sim.outputs().bit_depth;
    let poisson_strain = (1.0 - 2.0 * s.poisson_ratio)
        * c.fluid.mud_density
        * model_kit::units::GRAVITY_M_S2
        * STAND_M
        * s.steel_area()
        / (s.young_modulus * s.steel_area());
    let lengthening: f64 = (1..=10)
        .map(|k| poisson_strain * (depth - k as f64 * STAND_M))
        .sum();
    let expected = start - 10.0 * STAND_M + lengthening;
    println!(
        "bit depth {start:.4} -> {end:.4} m: {:.4} m higher; 10 stands {:.1} m, Poisson lengthening {:.4} m",
        start - end,
        10.0 * STAND_M,
        lengthening
    );
    assert!(
        (end - expected).abs() < 0.01,
        "{end} m, expected {expected} m"
    );
    assert!((start - end - 10.0 * STAND_M).abs() < 0.02);
}

// Independent result: a string at rest stays at rest when pipe is taken off or added at
// its top (nothing moves, no kinetic energy appears), and its mass changes by exactly the
// pipe's, linear mass × length.
#[test]
fn a_connection_creates_no_energy_or_mass() {
    for ds in [7.0, 9.0] {
        let mut c = vertical_case(1500.0, 0.0);
        c.string.bit_depth = 1400.0;
        c.numerics.segment_length = ds;
        let linear_mass = c.string.sections[0].linear_mass;
        let mut sim = build(&c, 0.0);
        sim.set_slips(true);
        for stands in [1, 3, 2, -1, 0] {
            let (mass_before, removed_before) = (mass(&sim), sim.top_removed());
            let bit = sim.outputs().bit_depth;
            set_stands_removed(&c, Path::new("."), &mut sim, stands, STAND_M).unwrap();
            let pipe = (sim.top_removed() - removed_before) * linear_mass;
            let mass_after = mass(&sim);
            assert!(
                (mass_before - mass_after - pipe).abs() < 1e-9 * mass_before,
                "Δs {ds}, {stands} stands: mass {mass_before} -> {mass_after}, pipe {pipe} kg"
            );
            let mut most = kinetic_energy(&sim);
            for _ in 0..500 {
                hold(&mut sim, H);
                most = most.max(kinetic_energy(&sim));
            }
            println!(
                "Δs {ds} m, {stands} stands: largest kinetic energy after {most:e} J, bit {bit} -> {} m",
                sim.outputs().bit_depth
            );
            assert!(most < 1e-12, "Δs {ds}, {stands} stands: {most} J appeared");
        }
    }
}

// Independent result: the kinetic energy of the string below a connection is carried
// over; the pipe taken off takes its own with it, so nothing is gained even in the paper's
// well (build, friction) just after a pull.
#[test]
fn a_connection_in_the_papers_well_gains_no_kinetic_energy() {
    let c = ModelConfig::default();
    let mut sim = build(&c, 0.0);
    for k in 0..1000 {
        let (a, b) = (-(k as f64) * 0.9 * H, -((k + 1) as f64) * 0.9 * H);
        step(&mut sim, a.max(-STAND_M), b.max(-STAND_M));
    }
    hold(&mut sim, 5.0);
    sim.set_slips(true);
    let before = kinetic_energy(&sim);
    set_stands_removed(&c, Path::new("."), &mut sim, 1, STAND_M).unwrap();
    let after = kinetic_energy(&sim);
    println!("kinetic energy {before:e} -> {after:e} J");
    assert!(after <= before + 1e-12);
}

#[test]
fn stands_change_only_in_the_slips_and_within_the_string_and_well() {
    let c = vertical_case(500.0, 0.0);
    let mut sim = build(&c, 0.0);
    let base = Path::new(".");
    let state = sim.state().clone();
    let refuse = |sim: &mut Simulation, stands: i32, length: f64, words: &str| {
        let e = set_stands_removed(&c, base, sim, stands, length)
            .unwrap_err()
            .to_string();
        assert!(e.contains(words), "{e}");
        println!("{e}");
    };
    refuse(
        &mut sim,
        1,
        STAND_M,
        "only while the string is in the slips",
    );
    sim.set_slips(true);
    refuse(&mut sim, -1, STAND_M, "beyond the well's total depth");
    refuse(&mut sim, 18, STAND_M, "would be left");
    refuse(&mut sim, 1, -28.0, "stand_length");
    refuse(&mut sim, 100_000, STAND_M, "stands_removed");
    sim.set_slips(false);
    assert_eq!(sim.state(), &state, "a refusal changed the state");
}

#[test]
fn the_nodes_below_a_connection_stay() {
    let top = [9.0; 10];
    assert_eq!(top_segments_after(&top, 0.0, 9.0).unwrap(), top.to_vec());
    // 28 m off: the new top falls 8 m above the node at 36 m, which goes: 17 m to 45 m.
    assert_eq!(
        top_segments_after(&top, 28.0, 9.0).unwrap(),
        [17.0, 9.0, 9.0, 9.0, 9.0, 9.0]
    );
    // 27 m off: on the node at 27 m; the top segment is the next one, 9 m.
    assert_eq!(top_segments_after(&top, 27.0, 9.0).unwrap(), [9.0; 7]);
    // 28 m on: three segments of 9.33 m above, none shorter than the 9 m below; 27 m on:
    // three of 9 m; 5 m on: one of 5 m.
    let added = top_segments_after(&top, -28.0, 9.0).unwrap();
    assert_eq!(added[..3], [28.0 / 3.0; 3]);
    assert_eq!(added[3..], top);
    assert_eq!(top_segments_after(&top, -27.0, 9.0).unwrap()[..4], [9.0; 4]);
    assert_eq!(
        top_segments_after(&top, -5.0, 9.0).unwrap()[..2],
        [5.0, 9.0]
    );
    assert!(top_segments_after(&top, 90.0, 9.0).is_none());
}

#[test]
fn in_the_slips_the_top_holds_and_the_hook_carries_nothing() {
    let c = vertical_case(1000.0, 0.0);
    let mut sim = build(&c, 0.0);
    let weight = sim.outputs().hook_load;
    sim.set_slips(true);
    let o = *sim.outputs();
    assert_eq!(o.hook_load, 0.0);
    assert_eq!(o.slips_load, weight);
    // The hook moves; the top does not.
    step(&mut sim, 0.0, -0.5);
    assert_eq!(sim.outputs().hook_displacement, 0.0);
    assert_eq!(sim.state().displacement[0], 0.0);
}
