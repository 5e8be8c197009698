//! Verification of the solver against independent results (issue 2, item 10). Each test
//! says in a comment what it compares with.
#![allow(clippy::field_reassign_with_default)]

mod common;

use std::f64::consts::FRAC_PI_2;
use std::path::Path;

use common::{
    Mean, Period, build, buoyed_weight, frictionless, run, scratch_dir, smooth_motion, vertical,
    wave_speed,
};

use dynamic_torque_drag::drillstring::Section;
use dynamic_torque_drag::fluid::Fluid;
use dynamic_torque_drag::models::{StaticMode, rigid_string_forces, static_hook_load};
use dynamic_torque_drag::well::{Well, WellConfig};
use dynamic_torque_drag::{Error, FrictionModel, InitialFriction, ModelConfig};
use model_kit::units::{GRAVITY_M_S2, INCH_M};

// Compared with: d'Alembert — a disturbance at the top of a bar reaches the far end after
// L/c, c = sqrt(EA/ρA).
#[test]
fn bit_starts_moving_after_wave_travel_time() {
    let length = 1000.0;
    let mut c = frictionless(vertical(length));
    c.numerics.segment_length = 5.0;
    c.numerics.max_time_step = 2e-4;
    let travel = length / wave_speed(&c.string.sections[0]);
    let mut sim = build(&c, 0.0);
    let v_hook = 0.01;
    let mut arrival = None;
    run(
        &mut sim,
        1.5 * travel,
        2e-4,
        0.0,
        |t| v_hook * t,
        |s| {
            // The front reaches the free end and doubles there: take the time the bit passes
            // the hook velocity, the middle of the front.
            if arrival.is_none() && s.outputs().bit_velocity >= v_hook {
                arrival = Some(s.outputs().time);
            }
        },
    );
    let arrival = arrival.expect("the wave reached the bit");
    assert!(
        (arrival - travel).abs() / travel < 0.01,
        "arrival {arrival} s vs L/c {travel} s"
    );
}

// Compared with: the fundamental period of a fixed-free bar, 4L/c.
#[test]
fn fixed_free_string_rings_at_four_l_over_c() {
    let length = 1000.0;
    let mut c = frictionless(vertical(length));
    c.numerics.segment_length = 5.0;
    let period = 4.0 * length / wave_speed(&c.string.sections[0]);
    let mut sim = build(&c, 0.0);
    let lift = 0.01;
    let (ramp, h) = (0.02, 2e-4);
    let hook = move |t: f64| if t < ramp { lift * t / ramp } else { lift };
    let mut ringing = Period::new(ramp, h);
    run(&mut sim, ramp + 6.2 * period, h, 0.0, hook, |s| {
        let o = s.outputs();
        ringing.sample(o.time, o.bit_displacement - lift);
    });
    let measured = ringing.measured();
    assert!(
        (measured - period).abs() / period < 0.01,
        "period {measured} s vs 4L/c {period} s"
    );
}

// Compared with: the closed form of a hanging string, hook load = m g L (1 − ρ_mud/ρ_steel)
// (displaced volume = mass / steel density, SPEC §9).
#[test]
fn hanging_hook_load_equals_buoyed_weight() {
    let length = 2000.0;
    let c = vertical(length);
    let expected = buoyed_weight(&c, &c.string.sections[0]) * length;
    let mut sim = build(&c, 0.0);
    let at_rest = sim.outputs().hook_load;
    assert!(
        (at_rest - expected).abs() / expected < 1e-3,
        "{at_rest} vs {expected}"
    );
    run(&mut sim, 2.0, 0.01, 0.0, |_| 0.0, |_| {});
    let later = sim.outputs().hook_load;
    assert!(
        (later - expected).abs() / expected < 1e-3,
        "{later} vs {expected}"
    );
}

/// Mean hook load over the last `window` seconds of a constant-speed trip at `speed`.
fn slow_trip_hook_load(c: &ModelConfig, speed: f64, duration: f64, window: f64) -> (f64, f64) {
    let mut sim = build(c, 0.0);
    let mut load = Mean::after(duration - window);
    let mut stick = 0.0f64;
    run(
        &mut sim,
        duration,
        0.01,
        0.0,
        smooth_motion(speed, 10.0),
        |s| {
            let o = s.outputs();
            load.sample(o.time, o.hook_load);
            if o.time > duration - window {
                stick = stick.max(o.stick_fraction);
            }
        },
    );
    (load.value(), stick)
}

// Compared with: the static soft string (Johancsik) — the quasi-static limit of the
// dynamic model is the static pick-up / slack-off load.
#[test]
fn slow_trip_out_converges_to_static_pick_up() {
    let mut c = ModelConfig::default();
    c.friction.initial = InitialFriction::PickUp;
    let mesh = c.mesh(Path::new(".")).unwrap();
    let expected = static_hook_load(&mesh, StaticMode::PickUp, 0.0);
    let (dynamic, stick) = slow_trip_hook_load(&c, -0.05, 40.0, 4.0);
    assert!(
        (dynamic - expected).abs() / expected < 0.01,
        "{dynamic} vs static {expected}"
    );
    assert_eq!(stick, 0.0, "every node slides in a steady trip");
}

// Compared with: the static soft-string slack-off load (quasi-static limit).
#[test]
fn slow_trip_in_converges_to_static_slack_off() {
    let mut c = ModelConfig::default();
    c.friction.initial = InitialFriction::SlackOff;
    let mesh = c.mesh(Path::new(".")).unwrap();
    let expected = static_hook_load(&mesh, StaticMode::SlackOff, 0.0);
    let (dynamic, stick) = slow_trip_hook_load(&c, 0.05, 40.0, 4.0);
    assert!(
        (dynamic - expected).abs() / expected < 0.01,
        "{dynamic} vs static {expected}"
    );
    assert_eq!(stick, 0.0);
}

// Compared with: the static soft-string sliding load with the bit force −WOB (steady
// sliding drilling is quasi-static at ROP 36 m/h).
#[test]
fn steady_sliding_drilling_matches_static_slack_off_with_wob() {
    let mut c = ModelConfig::default();
    c.friction.initial = InitialFriction::SlackOff;
    let wob = 100e3;
    let mesh = c.mesh(Path::new(".")).unwrap();
    let expected = static_hook_load(&mesh, StaticMode::SlackOff, wob);
    let rop = 36.0 / 3600.0;
    let mut sim = build(&c, wob);
    let duration = 40.0;
    let mut load = Mean::after(duration - 4.0);
    run(
        &mut sim,
        duration,
        0.01,
        wob,
        |t| rop * t,
        |s| load.sample(s.outputs().time, s.outputs().hook_load),
    );
    let dynamic = load.value();
    assert!(
        (dynamic - expected).abs() / expected < 0.01,
        "{dynamic} vs static {expected}"
    );
}

// Compared with: a hand solution of the soft-string ODE through a circular build with the
// string in tension against the high side: dF/dφ + μF = −wR cos φ + μ wR sin φ, solved as
// F = A cos φ + B sin φ + C e^{−μφ}, A = −2μwR/(1+μ²), B = wR(μ²−1)/(1+μ²), plus w·KOP.
#[test]
fn static_build_section_matches_hand_calculation() {
    let (kop, radius, mu, bit_tension) = (500.0, 300.0, 0.2, 200e3);
    let mut c = ModelConfig::default();
    c.fluid.enabled = false;
    c.numerics.segment_length = 1.0;
    c.well = WellConfig {
        kop_depth: kop,
        build_radius: radius,
        final_inclination: FRAC_PI_2,
        total_depth: kop + radius * FRAC_PI_2,
        ..WellConfig::default()
    };
    c.friction.mu_dynamic = mu;
    let mesh = c.mesh(Path::new(".")).unwrap();
    let mut forces = vec![0.0; mesh.segments()];
    let hook = rigid_string_forces(&mesh, 1.0, 0.0, 0.0, bit_tension, &mut forces);

    let w = c.string.sections[0].linear_mass * GRAVITY_M_S2;
    let wr = w * radius;
    let a = -2.0 * mu * wr / (1.0 + mu * mu);
    let b = wr * (mu * mu - 1.0) / (1.0 + mu * mu);
    let cc = (bit_tension - b) * (mu * FRAC_PI_2).exp();
    assert!(
        bit_tension > wr,
        "the hand solution assumes contact on the high side"
    );
    let expected = a + cc + w * kop;
    assert!(
        (hook - expected).abs() / expected < 1e-3,
        "{hook} vs hand {expected}"
    );
}

// Compared with: the stability limit Δt <= Δs/c of the explicit central difference.
#[test]
fn time_step_above_cfl_is_refused_and_below_runs_stable() {
    let mut c = ModelConfig::default();
    let limit = c.mesh(Path::new(".")).unwrap().cfl_limit;
    c.numerics.max_time_step = 1.01 * limit;
    match c.build(Path::new("."), 0.0) {
        Err(Error::TimeStepAboveCfl {
            requested,
            limit: l,
        }) => {
            assert_eq!(requested, 1.01 * limit);
            assert_eq!(l, limit);
        }
        other => panic!("expected a CFL error, got {other:?}"),
    }
    c.numerics.max_time_step = 0.9 * limit;
    let mut sim = build(&c, 0.0);
    assert_eq!(sim.time_step(), 0.9 * limit);
    let initial = sim.outputs().hook_load;
    let mut worst: f64 = 0.0;
    run(&mut sim, 20.0, 0.01, 0.0, smooth_motion(-0.5, 2.0), |s| {
        worst = worst.max((s.outputs().hook_load - initial).abs());
    });
    assert!(
        worst.is_finite() && worst < 0.5 * initial,
        "hook load left {worst} N from start"
    );
}

// Compared with: the geometry of a circle, k = 1/R, through the minimum-curvature method.
#[test]
fn survey_of_circular_arc_gives_curvature_one_over_radius() {
    let dir = scratch_dir("arc");
    let path = dir.join("arc.csv");
    let radius = 500.0;
    let mut text = String::from("md,inclination,azimuth\n0,0,30\n400,0,30\n");
    for k in 1..=20 {
        let md = 400.0 + 30.0 * k as f64;
        let inc = ((md - 400.0) / radius).to_degrees();
        text += &format!("{md},{inc},30\n");
    }
    std::fs::write(&path, text).unwrap();
    let well = Well::from_survey_csv(&path).unwrap();
    for md in [420.0, 555.0, 700.0, 950.0] {
        let frame = well.frame_at(md);
        assert!(
            (frame.curvature() - 1.0 / radius).abs() < 1e-9 / radius,
            "k = {}",
            frame.curvature()
        );
        let inc = (md - 400.0) / radius;
        assert!((frame.inclination - inc).abs() < 1e-9);
        let kappa = frame.curvature_vector;
        assert!(
            (kappa.z * radius + inc.sin()).abs() < 1e-9,
            "a building arc curves up: κ_z = −k sin φ"
        );
        assert!(
            frame.tangent.cross(&kappa).z.abs() * radius < 1e-9,
            "a planar arc has a horizontal binormal"
        );
    }
    assert_eq!(well.frame_at(200.0).curvature(), 0.0);
}

// Compared with: force continuity at a section change (Eq. 20) and the closed form of a
// hanging two-section string: the force at the joint is the buoyed weight of the collars.
#[test]
fn force_is_continuous_across_section_change() {
    let (length, collar_length) = (1500.0, 200.0);
    let mut c = vertical(length);
    let collar = Section {
        name: "6.5 in collar".into(),
        od: 6.5 * INCH_M,
        id: 2.8125 * INCH_M,
        linear_mass: 138.0,
        length: Some(collar_length),
        ..Section::paper_drill_pipe()
    };
    c.string.sections = vec![collar.clone(), Section::paper_drill_pipe()];
    let pipe = &c.string.sections[1];
    let buoyancy = 1.0 - c.fluid.mud_density / c.string.steel_density;
    let collar_weight = collar.linear_mass * buoyancy * GRAVITY_M_S2 * collar_length;
    let total =
        collar_weight + pipe.linear_mass * buoyancy * GRAVITY_M_S2 * (length - collar_length);
    let mut sim = build(&c, 0.0);
    run(&mut sim, 1.0, 0.01, 0.0, |_| 0.0, |_| {});
    let profile = sim.profile();
    let joint = profile
        .md
        .iter()
        .position(|&md| (md - (length - collar_length)).abs() < 1e-6)
        .expect("a node at the joint");
    let at_joint = profile.effective_force[joint];
    assert!(
        (at_joint - collar_weight).abs() / collar_weight < 1e-3,
        "{at_joint} vs {collar_weight}"
    );
    // Continuity (Eq. 20): the force carried down from the segment above the joint equals
    // the force carried up from the segment below it.
    let (m, f) = (sim.mesh(), sim.segment_forces());
    let from_above = f[joint - 1] - 0.5 * m.seg_load[joint - 1] * m.seg_length[joint - 1];
    let from_below = f[joint] + 0.5 * m.seg_load[joint] * m.seg_length[joint];
    assert!(
        (from_above - from_below).abs() < 1e-6 * collar_weight,
        "{from_above} vs {from_below}"
    );
    let hook = sim.outputs().hook_load;
    assert!((hook - total).abs() / total < 1e-3, "{hook} vs {total}");
}

// Compared with: the static model must reproduce itself: the static soft string driven
// at rest keeps the initial (pick-up) load, and the rigid model at constant velocity
// equals it too (no acceleration, centripetal term negligible in a 300 m radius).
#[test]
fn static_and_rigid_models_at_constant_speed_match_static_pick_up() {
    for model in [FrictionModel::Static, FrictionModel::Rigid] {
        let mut c = ModelConfig::default();
        c.friction.model = model;
        let mesh = c.mesh(Path::new(".")).unwrap();
        let expected = static_hook_load(&mesh, StaticMode::PickUp, 0.0);
        let mut sim = build(&c, 0.0);
        assert!((sim.outputs().hook_load - expected).abs() < 1e-6 * expected);
        run(&mut sim, 20.0, 0.01, 0.0, smooth_motion(-0.5, 5.0), |_| {});
        let o = sim.outputs();
        assert!(
            (o.hook_load - expected).abs() / expected < 1e-3,
            "{model:?}: {} vs {expected}",
            o.hook_load
        );
        assert!((o.bit_displacement - o.hook_displacement).abs() < 0.1);
    }
}

// Compared with: the laminar Darcy form λ ρ v²/2 with λ = 64/Re (pipe) at a moderate
// flow, and its limit as the flow vanishes, 32 YP / (6 D) (Bingham, apparent viscosity
// PV + YP D / (6 v)): a tiny pump rate must give that finite limit, not 0 × ∞ = NaN.
#[test]
fn laminar_losses_stay_finite_down_to_vanishing_flow() {
    let fluid = Fluid {
        pump_rate: 1e-4,
        ..Fluid::default()
    };
    let id = 0.1086;
    let area = std::f64::consts::FRAC_PI_4 * id * id;
    let v = fluid.pump_rate / area;
    let mu_a = fluid.plastic_viscosity + fluid.yield_point * id / (6.0 * v);
    let re = fluid.mud_density * v * id / mu_a;
    assert!(re < 2000.0, "laminar: Re = {re}");
    let darcy = 64.0 / re / id * 0.5 * fluid.mud_density * v * v;
    let got = fluid.pipe_flow(id).pressure_gradient;
    assert!((got - darcy).abs() < 1e-12 * darcy, "{got} vs {darcy}");
    for rate in [1e-12, 1e-300] {
        let tiny = Fluid {
            pump_rate: rate,
            ..Fluid::default()
        };
        let loss = tiny.pipe_flow(id);
        let limit = 32.0 * tiny.yield_point / (6.0 * id);
        assert!(
            (loss.pressure_gradient - limit).abs() < 1e-6 * limit,
            "{rate}: {} vs {limit}",
            loss.pressure_gradient
        );
        assert!(
            loss.wall_shear.is_finite() && tiny.annular_flow(0.127).pressure_gradient.is_finite()
        );
    }
}
