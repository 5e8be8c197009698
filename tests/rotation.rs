//! Verification of the torsional field and the combined axial-torsional friction (SPEC §6,
//! issue 8) against independent results. Each test says what it compares with.
#![allow(clippy::field_reassign_with_default)]

mod common;

use std::f64::consts::{FRAC_PI_2, FRAC_PI_6, PI};
use std::path::Path;

use common::{
    Mean, Period, build, buoyed_weight, frictionless, run_turning, smooth_motion, vertical,
};
use dynamic_torque_drag::drillstring::Section;
use dynamic_torque_drag::models::{StaticMode, static_hook_load, static_surface_torque};
use dynamic_torque_drag::rotation::TopDriveModel;
use dynamic_torque_drag::{FrictionModel, InitialFriction, ModelConfig, Simulation, StepInput};

/// Half-cosine ramp from 0 to 1 over `ramp` seconds, then 1.
fn ramp(t: f64, ramp: f64) -> f64 {
    if t < ramp {
        0.5 * (1.0 - (PI * t / ramp).cos())
    } else {
        1.0
    }
}

/// ∫ N ds of the paper's planar well off bottom with the frictionless tension (SPEC §6):
/// vertical N = 0; build (φ = s/R from 0 to 90°) F = q g R (1 − sin φ), so
/// N = |F/R − q g sin φ| = q g |1 − 2 sin φ|, whose integral over the build is
/// q g R (2√3 − 2 − π/6); horizontal N = q g over its length.
fn frictionless_contact_integral(c: &ModelConfig) -> f64 {
    let w = &c.well;
    assert_eq!(w.final_inclination, FRAC_PI_2, "the paper's planar well");
    let qg = buoyed_weight(c, &c.string.sections[0]);
    let build = w.build_radius * (2.0 * 3f64.sqrt() - 2.0 - FRAC_PI_6);
    let horizontal = w.total_depth - w.kop_depth - w.build_radius * FRAC_PI_2;
    qg * (build + horizontal)
}

/// The analytic soft-string surface torque of `c` turning steadily at `omega` off bottom in
/// the paper's planar well (SPEC §6): μ_d r_c ∫ N ds + c ω L, c the torsional damping
/// and the mud's Couette drag [N·m].
fn analytic_torque(c: &ModelConfig, omega: f64) -> f64 {
    let pipe = &c.string.sections[0];
    let mud = c.fluid.couette_damping(pipe.od).1;
    c.friction.mu_dynamic * pipe.contact_radius() * frictionless_contact_integral(c)
        + (c.rotation.torsional_damping + mud) * omega * c.well.total_depth
}

/// `c` off bottom turned up to `omega` over 5 s, held to 40 s: the means over the last 20 s
/// of the surface torque, the top-drive torque and the top-drive speed.
fn steady_turning(c: &ModelConfig, omega: f64) -> [f64; 3] {
    let mut sim = build(c, 0.0);
    let (duration, window) = (40.0, 20.0);
    let late = || Mean::after(duration - window);
    let (mut torque, mut motor, mut speed) = (late(), late(), late());
    run_turning(
        &mut sim,
        duration,
        0.01,
        |_| 0.0,
        |t| omega * ramp(t, 5.0),
        |s| {
            let o = s.outputs();
            torque.sample(o.time, o.surface_torque);
            motor.sample(o.time, o.top_drive_torque);
            speed.sample(o.time, o.top_drive_speed);
        },
    );
    [torque.value(), motor.value(), speed.value()]
}

// Compared with: the fundamental torsional period of a fixed-free shaft, 4 L / c_t with
// c_t = sqrt(G / ρ_s) (here sqrt(G A_s / linear mass)): the top held at constant speed
// after a step, the free bit's speed oscillates about it.
#[test]
fn frictionless_vertical_string_twists_at_four_l_over_c_t() {
    let length = 1000.0;
    let mut c = frictionless(vertical(length));
    c.numerics.segment_length = 5.0;
    let pipe = &c.string.sections[0];
    let c_t = (pipe.shear_modulus() * pipe.steel_area() / pipe.linear_mass).sqrt();
    let period = 4.0 * length / c_t;
    let mut sim = build(&c, 0.0);
    let (omega, rise, h) = (1.0, 0.02, 2e-4);
    let mut ringing = Period::new(rise, h);
    run_turning(
        &mut sim,
        rise + 6.2 * period,
        h,
        |_| 0.0,
        |t| omega * (t / rise).min(1.0),
        |s| {
            let o = s.outputs();
            ringing.sample(o.time, o.bit_rotary_speed - omega);
        },
    );
    let measured = ringing.measured();
    assert!(
        (measured - period).abs() / period < 0.01,
        "period {measured} s vs 4L/c_t {period} s"
    );
}

/// Paper's case with μ_s = μ_d (no break-off effects), nothing mobilised at rest.
fn paper_case_even_friction() -> ModelConfig {
    let mut c = ModelConfig::default();
    c.friction.mu_static = c.friction.mu_dynamic;
    c.friction.initial = InitialFriction::None;
    c
}

// Compared with: the analytic soft-string torque of the paper's planar well (SPEC §6),
// T = μ_d r_c ∫ N ds with the frictionless tension, for the static (Johancsik) model and
// for the dynamic model turning steadily off bottom, where the viscous moment c ω L adds.
// (Coulomb friction of a string sliding one way damps no torsional vibration: without the
// viscous moment, the start-up leaves a torsional mode ringing at about ±35 % of the
// torque for ever, and a time average converges slowly.)
#[test]
fn steady_rotation_off_bottom_gives_analytic_soft_string_torque() {
    let mut c = paper_case_even_friction();
    c.rotation.torsional_damping = 0.05;
    let friction = analytic_torque(&c, 0.0);

    let mesh = c.mesh(Path::new(".")).unwrap();
    let static_torque = static_surface_torque(&mesh, 0.0, 0.0);
    assert!(
        (static_torque - friction).abs() / friction < 0.01,
        "static {static_torque} N·m vs analytic {friction} N·m"
    );

    let omega = 2.0 * PI; // 60 rpm
    let expected = analytic_torque(&c, omega);
    let [dynamic, _, _] = steady_turning(&c, omega);
    assert!(
        (dynamic - expected).abs() / expected < 0.01,
        "dynamic {dynamic} N·m vs analytic {expected} N·m"
    );
    let rigid = {
        let mut c = c.clone();
        c.friction.model = FrictionModel::Static;
        c.rotation.torsional_damping = 0.0;
        let mut sim = build(&c, 0.0);
        run_turning(&mut sim, 1.0, 0.01, |_| 0.0, |_| omega, |_| {});
        sim.outputs().surface_torque
    };
    assert!(
        (rigid - static_torque).abs() < 1e-6 * static_torque,
        "static model run {rigid} vs static soft string {static_torque}"
    );
}

/// Mean hook load over the last `window` s of a trip at `speed` while turning at `omega`.
fn rotating_trip_hook_load(c: &ModelConfig, speed: f64, omega: f64, duration: f64) -> f64 {
    let window = 5.0;
    let trip = smooth_motion(speed, 5.0);
    let mut sim = build(c, 0.0);
    let mut load = Mean::after(duration - window);
    run_turning(
        &mut sim,
        duration,
        0.01,
        // Start turning first, then trip with a half-cosine velocity ramp.
        |t| trip((t - 5.0).max(0.0)),
        |t| omega * ramp(t, 5.0),
        |s| load.sample(s.outputs().time, s.outputs().hook_load),
    );
    load.value()
}

// Compared with: Coulomb friction against the slip vector (SPEC §6): the axial drag of a
// string that trips at v while turning falls by v / |(v, r_c ω)|; the static soft string
// with μ_d v/|w| gives the hook load. Turning fast, the drag vanishes: the frictionless
// (rotating) hook load.
#[test]
fn rotating_slow_trip_loses_axial_drag_by_v_over_slip_speed() {
    let c = paper_case_even_friction();
    let mesh = c.mesh(Path::new(".")).unwrap();
    let rc = c.string.sections[0].contact_radius();
    let frictionless = static_hook_load(&mesh, StaticMode::Rotating, 0.0);
    let pick_up = static_hook_load(&mesh, StaticMode::PickUp, 0.0);

    let (speed, omega): (f64, f64) = (-0.1, 2.0 * PI); // trip out at 0.1 m/s, 60 rpm
    let factor = speed.abs() / speed.hypot(rc * omega);
    let reduced = {
        let mut c = c.clone();
        c.friction.mu_dynamic *= factor;
        c.friction.mu_static = c.friction.mu_dynamic;
        c.mesh(Path::new(".")).unwrap()
    };
    let expected = static_hook_load(&reduced, StaticMode::PickUp, 0.0);
    let dynamic = rotating_trip_hook_load(&c, speed, omega, 30.0);
    let drag = dynamic - frictionless;
    assert!(
        (dynamic - expected).abs() < 0.02 * (expected - frictionless),
        "hook load {dynamic} N vs static with μ v/|w| {expected} N (drag {drag} N, without rotation {} N)",
        pick_up - frictionless
    );

    let fast = rotating_trip_hook_load(&c, -0.005, 4.0 * PI, 30.0);
    assert!(
        (fast - frictionless).abs() < 0.02 * (pick_up - frictionless),
        "slow trip turning at 120 rpm: {fast} N vs frictionless {frictionless} N"
    );
}

// Compared with: the quasi-static break-off front. Started slowly from rest (static
// friction μ_s > μ_d), the string breaks free from the top down: the part above the front
// already slides at μ_d, the node at the front holds up to μ_s N r_c. When the front
// reaches the bit, the surface torque is ∫ μ_d N r_c ds plus one node's (μ_s − μ_d) N r_c;
// the ∫ μ_s N r_c ds of a string breaking free all at once bounds it from above and is
// not reached (see docs/rotation.md).
#[test]
fn start_up_torque_peaks_when_the_break_off_front_reaches_the_bit() {
    let mut c = ModelConfig::default();
    c.friction.initial = InitialFriction::None;
    let pipe = &c.string.sections[0];
    let integral = pipe.contact_radius() * frictionless_contact_integral(&c);
    let (sliding, all_at_once) = (
        c.friction.mu_dynamic * integral,
        c.friction.mu_static * integral,
    );
    let mut sim = build(&c, 0.0);
    let omega = 0.5;
    let (mut peak, mut bit_turned_at) = (0.0f64, None);
    run_turning(
        &mut sim,
        30.0,
        0.01,
        |_| 0.0,
        |t| omega * ramp(t, 2.0),
        |s| {
            let o = s.outputs();
            if bit_turned_at.is_none() {
                peak = peak.max(o.surface_torque);
                if o.bit_rotary_speed > 0.01 * omega {
                    bit_turned_at = Some(o.time);
                }
            }
        },
    );
    let turned = bit_turned_at.expect("the bit turns once the front reaches it");
    assert!(
        (peak - sliding).abs() / sliding < 0.01 && peak < all_at_once,
        "peak {peak} N·m before the bit turned at {turned} s vs ∫ μ_d N r_c ds = {sliding} N·m (∫ μ_s N r_c ds = {all_at_once} N·m)"
    );
}

// Compared with: the first-stage (axial-only) sweep. The torsional path with nothing
// turning must give the same hook loads: its combined law is Eq. 7 for a node at rest and
// for a node sliding on, and differs only in the stick test of a node moving inside the
// band, which also asks whether friction can stop the node's momentum within the step
// (docs/rotation.md; 1.5e-4 of the hook load at most on this trip).
#[test]
fn torsional_path_without_turning_reproduces_axial_results() {
    let c = ModelConfig::default();
    let mut axial = build(&c, 0.0);
    let mut both = build(&c, 0.0);
    let mut state = both.state().clone();
    state.rotating = true;
    both.set_state(state).unwrap();
    let hook = |t: f64| -0.5 * ramp(t, 4.0) * t;
    let mut loads = Vec::new();
    run_turning(
        &mut axial,
        10.0,
        0.01,
        hook,
        |_| 0.0,
        |s| loads.push(s.outputs().hook_load),
    );
    let mut k = 0;
    run_turning(
        &mut both,
        10.0,
        0.01,
        hook,
        |_| 0.0,
        |s| {
            let (got, axial) = (s.outputs().hook_load, loads[k]);
            assert!(
                (got - axial).abs() < 5e-4 * axial,
                "step {k}: {got} N vs {axial} N"
            );
            assert_eq!(s.outputs().surface_torque, 0.0);
            k += 1;
        },
    );
    let bits = [axial.state(), both.state()].map(|s| *s.displacement.last().unwrap());
    assert!((bits[0] - bits[1]).abs() < 1e-3, "bit at {bits:?} m");
}

// Compared with: the same analytic soft-string torque, reached through the speed loop:
// in steady rotation the PI loop holds the set point with zero error, and the motor
// torque equals the torque the string needs.
#[test]
fn speed_controlled_top_drive_holds_set_point_and_delivers_the_soft_string_torque() {
    let mut c = paper_case_even_friction();
    c.rotation.torsional_damping = 0.05;
    c.rotation.top_drive_model = TopDriveModel::SpeedControlled;
    let omega = 2.0 * PI;
    let expected = analytic_torque(&c, omega);
    let [torque, motor, speed] = steady_turning(&c, omega);
    assert!(
        (speed - omega).abs() < 1e-3 * omega,
        "quill {speed} rad/s vs set point {omega}"
    );
    assert!(
        (torque - expected).abs() / expected < 0.01 && (motor - expected).abs() / expected < 0.01,
        "surface {torque} N·m, motor {motor} N·m vs analytic {expected} N·m"
    );
}

// Compared with: a rigid body's moment balance. The rigid model turns the string as one
// body: accelerating it at α takes the soft-string torque plus α Σ I_i.
#[test]
fn rigid_model_turns_as_one_body() {
    let mut c = paper_case_even_friction();
    c.friction.model = FrictionModel::Rigid;
    let mesh = c.mesh(Path::new(".")).unwrap();
    let friction = static_surface_torque(&mesh, 0.0, 0.0);
    let inertia: f64 = mesh.node_inertia.iter().sum();
    let alpha = 0.5;
    let mut sim = build(&c, 0.0);
    let mut checked = 0;
    run_turning(
        &mut sim,
        2.0,
        0.01,
        |_| 0.0,
        |t| alpha * t,
        |s| {
            let o = s.outputs();
            if o.time > 0.5 {
                let mud: f64 = mesh.node_mud_torsional_drag.iter().sum();
                let expected = friction + inertia * alpha + mud * o.top_drive_speed;
                assert!(
                    (o.surface_torque - expected).abs() < 1e-6 * expected,
                    "{} vs {expected}",
                    o.surface_torque
                );
                assert!(o.bit_rotary_speed == o.top_drive_speed);
                checked += 1;
            }
        },
    );
    assert!(checked > 100);
}

#[test]
fn torsional_damping_that_would_reverse_a_rotation_in_one_step_is_refused() {
    // Explicit drag: one step changes ω by −c Δt ω / I' (I' = ρ J_p, the polar inertia per
    // length), so c Δt / I' > 1 reverses it. 2-in pipe (OD 50.8 mm, ID 40 mm, 5.5 kg/m:
    // ρ = 5.5 / A_s, I' = ρ π (OD⁴ − ID⁴)/32 = 3.0e-3 kg·m²/m) at Δt = 2e-4 s: c = 100 gives
    // 6.6, c = 10 gives 0.66.
    let mut c = ModelConfig::default();
    let pipe = &mut c.string.sections[0];
    (pipe.od, pipe.id, pipe.linear_mass) = (0.0508, 0.04, 5.5);
    let inertia = 5.5 / (PI / 4.0 * (0.0508f64.powi(2) - 0.04f64.powi(2))) * PI / 32.0
        * (0.0508f64.powi(4) - 0.04f64.powi(4));
    c.rotation.torsional_damping = 100.0;
    let e = c
        .build(Path::new("."), 0.0)
        .expect_err("refused")
        .to_string();
    assert!(
        e.contains("torsional_damping") && e.contains("reverse a rotation"),
        "{e}"
    );
    let ratio = common::number_after(&e, "now ");
    assert!(
        (ratio - 100.0 * 2e-4 / inertia).abs() < 2e-3 * ratio,
        "{ratio}"
    );
    c.rotation.torsional_damping = 10.0;
    assert!(c.build(Path::new("."), 0.0).is_ok());
}

#[test]
fn a_shear_modulus_no_isotropic_pipe_has_is_refused_in_the_fmu_words() {
    // G = E/(2(1+ν)) lies in [E/3, E/2] for 0 <= ν < 0.5: 1e8 Pa is no pipe's.
    let mut c = ModelConfig::default();
    c.string.sections[0].shear_modulus = Some(1e8);
    let e = c
        .build(Path::new("."), 0.0)
        .expect_err("refused")
        .to_string();
    assert!(
        e.contains("shear_modulus = 1e8 Pa: outside the valid range [1e9, 2e11] Pa"),
        "{e}"
    );
}

/// A string held at rest by the speed loop (set point 0) with the torque on bit `tob`
/// from t = 0, stepped `duration` at 10 ms.
fn held_against_torque_on_bit(c: &ModelConfig, tob: f64, duration: f64) -> Simulation {
    let mut sim = build(c, 0.0);
    let h = 0.01;
    for _ in 0..(duration / h).round() as usize {
        let input = StepInput {
            top_drive_speed: 0.0,
            torque_on_bit: tob,
            ..Default::default()
        };
        sim.advance(h, &input).expect("a held string stays finite");
    }
    sim
}

// Compared with: the statics of a shaft, twist = T L / (G J) in each section. The speed
// loop (set point exactly 0) holds the top while the bit carries a torque: the string
// winds up and holds. Found (issue 25): non-finite at t ≈ 0.36 s, as the top's speed, a
// subnormal precursor of the approaching front, had a slip direction of 0/0.
#[test]
fn a_string_held_by_its_top_drive_winds_up_to_t_l_over_g_j_in_each_section() {
    let mut c = frictionless(vertical(1500.0));
    c.rotation.top_drive_model = TopDriveModel::SpeedControlled;
    c.rotation.torsional_damping = 0.5;
    let heavy = Section {
        name: "heavy-weight pipe".into(),
        od: 5.0 * 0.0254,
        id: 3.0 * 0.0254,
        linear_mass: 74.0,
        length: Some(300.0),
        ..Section::paper_drill_pipe()
    };
    c.string.sections = vec![heavy, Section::paper_drill_pipe()];
    let tob = 1.0e4;
    let sim = held_against_torque_on_bit(&c, tob, 20.0);
    let (m, s) = (sim.mesh(), sim.state());
    let node_at = |md: f64| {
        m.node_md
            .iter()
            .position(|x| (x - md).abs() < 1e-6)
            .unwrap_or_else(|| panic!("no node at {md} m"))
    };
    let top = s.top_drive;
    assert!(top.speed.abs() < 1e-4, "held: quill at {} rad/s", top.speed);
    for (section, (from, to)) in c
        .string
        .sections
        .iter()
        .zip([(1200.0, 1500.0), (0.0, 1200.0)])
    {
        let twist = s.angle[node_at(from)] - s.angle[node_at(to)];
        let expected = tob * (to - from) / (section.shear_modulus() * section.polar_moment());
        assert!(
            (twist - expected).abs() < 1e-3 * expected,
            "{}: twist {twist} rad vs T L / (G J) {expected} rad",
            section.name
        );
    }
    // The paper's case of the finding, every other parameter at its default: finite, and
    // the quill comes to rest where the drive can hold the string (within its 60 kN·m).
    let mut paper = ModelConfig::default();
    paper.rotation.top_drive_model = TopDriveModel::SpeedControlled;
    for tob in [1e3, 3e4] {
        let sim = held_against_torque_on_bit(&paper, tob, 3.0);
        assert!(
            sim.state().top_drive.speed.abs() < 1.0,
            "{tob} N·m: quill at {} rad/s",
            sim.state().top_drive.speed
        );
    }
}
