//! What a drilling engineer sets up every week (issue 11): a bit above the well's total
//! depth, friction factors per depth interval (cased and open hole) and buoyancy from the
//! displaced volume. Each test says what independent result it compares with.
#![allow(clippy::field_reassign_with_default)]

mod common;

use std::path::{Path, PathBuf};

use common::{build, run, scratch_dir, static_loads};

use dynamic_torque_drag::integrity::Buckling;
use dynamic_torque_drag::well::WellConfig;
use dynamic_torque_drag::{Error, FrictionModel, InitialFriction, ModelConfig, StepInput};
use model_kit::units::GRAVITY_M_S2;

/// A straight hole at `inclination_deg` from the surface to `md` [m], as a survey CSV.
fn straight_survey(tag: &str, inclination_deg: f64, md: f64) -> PathBuf {
    let dir = scratch_dir(&format!("engineering-{tag}"));
    let path = dir.join("survey.csv");
    std::fs::write(
        &path,
        format!("md,inclination,azimuth\n0,{inclination_deg},30\n{md},{inclination_deg},30\n"),
    )
    .unwrap();
    path
}

// Compared with: the same string in a well that ends at the bit. The string hangs in the
// upper part of the paper's well (bit at 1200 m MD, inside the build); the hole below the
// bit carries no load, so a well cut at 1200 m (a profile ending inside the build) gives
// the same static loads, the same initial hook load and the same nodes.
#[test]
fn short_string_in_paper_well_equals_string_in_well_cut_at_bit() {
    let bit = 1200.0;
    let mut hanging = ModelConfig::default();
    hanging.string.bit_depth = bit;
    let mut cut = ModelConfig::default();
    cut.well.total_depth = bit;
    let (a, b) = (
        hanging.mesh(Path::new(".")).unwrap(),
        cut.mesh(Path::new(".")).unwrap(),
    );
    assert_eq!(a.node_md, b.node_md);
    assert!((a.node_md.last().unwrap() - bit).abs() < 1e-9);
    for wob in [0.0, 50e3] {
        let (la, lb) = (static_loads(&hanging, wob), static_loads(&cut, wob));
        for (x, y) in la.iter().zip(&lb) {
            assert!((x - y).abs() <= 1e-9 * x.abs(), "{la:?} vs {lb:?}");
        }
    }
    // Frictionless (rotating), the hook carries the buoyed weight of the vertical depth
    // of the bit, 1000 m + R sin(200 m / R), not that of the whole well's.
    let pipe = &hanging.string.sections[0];
    let w = pipe.linear_mass * (1.0 - 1100.0 / 7850.0) * GRAVITY_M_S2;
    let tvd = 1000.0 + 300.0 * (200.0f64 / 300.0).sin();
    let rotating = static_loads(&hanging, 0.0)[2];
    assert!(
        (rotating - w * tvd).abs() < 1e-4 * w * tvd,
        "{rotating} vs {}",
        w * tvd
    );
    let start = |c: &ModelConfig| build(c, 0.0).outputs().hook_load;
    assert!((start(&hanging) - start(&cut)).abs() < 1e-9 * start(&cut));
}

// Compared with: the minimum-curvature arc. A profile ending inside the build ends at the
// inclination (TD − KOP)/R.
#[test]
fn profile_may_end_inside_the_build() {
    let c = WellConfig {
        total_depth: 1200.0,
        ..WellConfig::default()
    };
    let well = dynamic_torque_drag::well::Well::from_profile(&c).unwrap();
    assert_eq!(well.total_depth(), 1200.0);
    let expected = 200.0 / 300.0;
    let frame = well.frame_at(1200.0);
    assert!((frame.inclination - expected).abs() < 1e-12);
    assert!((frame.curvature() - 1.0 / 300.0).abs() < 1e-12);
}

#[test]
fn bit_below_total_depth_is_refused() {
    let mut c = ModelConfig::default();
    c.string.bit_depth = 2700.5;
    match c.mesh(Path::new(".")) {
        Err(Error::InvalidParameter { name, allowed, .. }) => {
            assert_eq!(name, "bit_depth");
            assert!(allowed.contains("2700"), "{allowed}");
        }
        other => panic!("expected a bit_depth error, got {other:?}"),
    }
}

// Compared with: the single-factor model. With the shoe at 0 the cased/open factors are
// not used at all; a shoe at the bit with mu_cased = mu_dynamic (all cased) and a shoe
// just below the surface with mu_open = mu_dynamic (all open) give the same loads.
#[test]
fn shoe_at_zero_is_the_single_factor() {
    let mut single = ModelConfig::default();
    single.friction.mu_cased = 0.05;
    single.friction.mu_open = 0.6;
    single.friction.mu_open_static = 0.7;
    let reference = static_loads(&ModelConfig::default(), 0.0);
    assert_eq!(static_loads(&single, 0.0), reference);
    let mut all_cased = ModelConfig::default();
    all_cased.friction.shoe_depth = 2700.0;
    all_cased.friction.mu_cased = all_cased.friction.mu_dynamic;
    let mut all_open = ModelConfig::default();
    all_open.friction.shoe_depth = 1e-6;
    all_open.friction.mu_open = all_open.friction.mu_dynamic;
    for c in [&all_cased, &all_open] {
        for (x, y) in static_loads(c, 0.0).iter().zip(&reference) {
            assert!((x - y).abs() <= 1e-6 * y, "{x} vs {y}");
        }
    }
    // The dynamic model too: the same 2 s of a trip out, node for node.
    let trip = |c: &ModelConfig| {
        let mut sim = build(c, 0.0);
        for k in 1..=200 {
            sim.advance(
                0.01,
                &StepInput::ramp_to(-0.25 * (k as f64 * 0.01).powi(2), 0.0),
            )
            .unwrap();
        }
        sim.outputs().hook_load
    };
    assert_eq!(trip(&single), trip(&ModelConfig::default()));
}

/// In air, in a straight hole at 60°, shoe at 700 m MD (not on a node), MD 2000 m.
fn inclined_cased_open(tag: &str) -> (ModelConfig, f64, f64, f64) {
    let (inclination, md, shoe) = (60.0f64, 2000.0, 700.0);
    let mut c = ModelConfig::default();
    c.well = WellConfig {
        survey_file: Some(straight_survey(tag, inclination, md)),
        ..WellConfig::default()
    };
    c.fluid.enabled = false;
    c.friction.shoe_depth = shoe;
    (c, inclination.to_radians(), md, shoe)
}

// Compared with: the closed form of a straight inclined hole, where the contact force is
// w sin φ whatever the tension: pick-up (slack-off) hook load
// = w L cos φ ± w sin φ (μ_cased L_cased + μ_open L_open).
#[test]
fn cased_and_open_hole_friction_match_closed_form() {
    let (c, phi, length, shoe) = inclined_cased_open("closed");
    assert!(
        shoe % c.numerics.segment_length > 1.0,
        "the shoe cuts a segment"
    );
    let w = c.string.sections[0].linear_mass * GRAVITY_M_S2;
    let f = &c.friction;
    let drag = w * phi.sin() * (f.mu_cased * shoe + f.mu_open * (length - shoe));
    let weight = w * length * phi.cos();
    let [pick_up, slack_off, rotating] = static_loads(&c, 0.0);
    for (got, expected) in [
        (pick_up, weight + drag),
        (slack_off, weight - drag),
        (rotating, weight),
    ] {
        assert!(
            (got - expected).abs() < 1e-9 * expected,
            "{got} vs {expected}"
        );
    }
}

// Compared with: the same closed form, reached by the rigid model at constant speed and
// the elastic Karnopp model in a slow steady trip out (quasi-static).
#[test]
fn rigid_and_elastic_models_use_the_interval_factors() {
    let (mut c, phi, length, shoe) = inclined_cased_open("dynamic");
    let w = c.string.sections[0].linear_mass * GRAVITY_M_S2;
    let f = c.friction.clone();
    let pick_up =
        w * length * phi.cos() + w * phi.sin() * (f.mu_cased * shoe + f.mu_open * (length - shoe));
    c.friction.initial = InitialFriction::PickUp;
    for model in [FrictionModel::Rigid, FrictionModel::ElasticKarnopp] {
        c.friction.model = model;
        let mut sim = build(&c, 0.0);
        let (speed, h) = (-0.05, 0.01);
        let (mut sum, mut count, mut k) = (0.0, 0, 0);
        let hook = |t: f64| speed * (t - 1.0 + (-t).exp());
        run(&mut sim, 3000.0 * h, h, 0.0, hook, |s| {
            if k >= 2600 {
                sum += s.outputs().hook_load;
                count += 1;
            }
            k += 1;
        });
        let mean = sum / count as f64;
        assert!(
            (mean - pick_up).abs() < 0.005 * pick_up,
            "{model:?}: {mean} vs closed form {pick_up}"
        );
    }
}

// Compared with: SPEC §9. The body area A_s misses the tool joints: with the paper's pipe
// in 1.1 sg mud the body-area convention (steel_density = m / A_s) makes the buoyed string
// 1.3 % heavier than m (1 − ρ_mud/ρ_steel).
#[test]
fn buoyancy_from_displaced_volume_is_1_3_percent_lighter_than_body_area() {
    let mut c = ModelConfig::default();
    c.friction.mu_dynamic = 0.0;
    c.friction.mu_static = 0.0;
    let pipe = c.string.sections[0].clone();
    let hanging = |c: &ModelConfig| static_loads(c, 0.0)[2];
    let ours = hanging(&c);
    let vertical_depth = 1000.0 + 300.0;
    let expected = pipe.linear_mass * (1.0 - 1100.0 / 7850.0) * GRAVITY_M_S2 * vertical_depth;
    assert!(
        (ours - expected).abs() < 1e-4 * expected,
        "{ours} vs {expected}"
    );
    c.string.steel_density = pipe.linear_mass / pipe.steel_area();
    let body_area = hanging(&c);
    let expected_body =
        (pipe.linear_mass - 1100.0 * pipe.steel_area()) * GRAVITY_M_S2 * vertical_depth;
    assert!((body_area - expected_body).abs() < 1e-4 * expected_body);
    let excess = body_area / ours - 1.0;
    assert!((excess - 0.013).abs() < 0.001, "{excess}");
}

/// Bending stiffness E I [N·m²], buoyed weight w [N/m] and radial clearance r [m] of the
/// paper's pipe in its mud and 8.5-in hole, by hand.
fn pipe_numbers(c: &ModelConfig) -> (f64, f64, f64) {
    let p = &c.string.sections[0];
    let ei = p.young_modulus * std::f64::consts::PI / 64.0 * (p.od.powi(4) - p.id.powi(4));
    let w = p.linear_mass * GRAVITY_M_S2 * (1.0 - c.fluid.mud_density / c.string.steel_density);
    (ei, w, 0.5 * (c.fluid.hole_diameter - p.od))
}

// Compared with: hand calculations. Vertical hole, Lubinski and Chen-Cheatham:
// 1.94 (E I w²)^(1/3) and 5.55 (E I w²)^(1/3); for the paper's pipe E I = 1.230e6 N·m²,
// w = 245.0 N/m: 8.14 kN and 23.3 kN. Horizontal hole, Dawson-Paslay and Chen et al.:
// 2 sqrt(E I w / r) and 2√2 sqrt(E I w / r) with r = 0.04445 m: 164.7 kN and 232.9 kN.
#[test]
fn critical_buckling_loads_match_hand_calculation_vertical_and_horizontal() {
    let c = ModelConfig::default();
    let mesh = c.mesh(Path::new(".")).unwrap();
    let (ei, w, r) = pipe_numbers(&c);
    assert!((ei - 1.230e6).abs() < 0.001e6, "EI {ei}");
    assert!((w - 245.0).abs() < 0.1, "w {w}");
    let vertical = (ei * w * w).cbrt();
    let horizontal = (ei * w / r).sqrt();
    let top = &mesh.seg_limits[0];
    let bottom = mesh.seg_limits.last().unwrap();
    for (got, expected, hand) in [
        (top.critical_sinusoidal, 1.94 * vertical, 8.14e3),
        (top.critical_helical, 5.55 * vertical, 23.3e3),
        (bottom.critical_sinusoidal, 2.0 * horizontal, 164.7e3),
        (
            bottom.critical_helical,
            2.0 * std::f64::consts::SQRT_2 * horizontal,
            232.9e3,
        ),
    ] {
        assert!(
            (got - expected).abs() < 1e-9 * expected,
            "{got} vs {expected}"
        );
        assert!((got - hand).abs() < 0.002 * hand, "{got} vs hand {hand}");
    }
}

// Compared with: the closed form of the criterion in a vertical-plane build, where the
// wall force of a compressed pipe is N = F k + w sin φ: F = c sqrt(E I N / r) gives
// F = (c² E I k / 2r)(1 + sqrt(1 + 4 r w sin φ / (c² E I k²))); it exceeds the
// straight-hole Dawson-Paslay load at the same inclination and stays below Mitchell's
// closed form (4 E I k / r)(1 + sqrt(1 + r w sin φ / (4 E I k²))).
#[test]
fn build_section_critical_load_matches_closed_form() {
    let c = ModelConfig::default();
    let mesh = c.mesh(Path::new(".")).unwrap();
    let (ei, w, r) = pipe_numbers(&c);
    let k = 1.0 / 300.0;
    let seg = mesh
        .seg_inclination
        .iter()
        .position(|&phi| phi > 0.7)
        .unwrap();
    let phi = mesh.seg_inclination[seg];
    for (c2, got) in [
        (4.0, mesh.seg_limits[seg].critical_sinusoidal),
        (8.0, mesh.seg_limits[seg].critical_helical),
    ] {
        let a = c2 * ei * k / (2.0 * r);
        let expected = a * (1.0 + (1.0 + 4.0 * r * w * phi.sin() / (c2 * ei * k * k)).sqrt());
        assert!(
            (got - expected).abs() < 1e-3 * expected,
            "{got} vs {expected}"
        );
    }
    let sinusoidal = mesh.seg_limits[seg].critical_sinusoidal;
    let straight = 2.0 * (ei * w * phi.sin() / r).sqrt();
    let mitchell = 4.0 * ei * k / r * (1.0 + (1.0 + r * w * phi.sin() / (4.0 * ei * k * k)).sqrt());
    assert!(straight < sinusoidal && sinusoidal < mitchell);
}

// Compared with: where the compression is largest against the smallest critical load.
// Sliding drilling in the paper's well (slack-off, WOB 100 kN, μ 0.2): the drag of the
// horizontal and the build leaves the vertical section in compression, growing down to
// the kick-off at 1000 m, where the vertical critical loads (8 and 23 kN) are far below
// the build's (hundreds of kN). So the string buckles first at the last node above the
// kick-off, helically, and the soft-string answer is not to be trusted there.
#[test]
fn paper_slack_off_case_buckles_first_above_the_kick_off() {
    let mut c = ModelConfig::default();
    c.friction.initial = InitialFriction::SlackOff;
    let sim = build(&c, 100e3);
    let o = sim.outputs();
    let last_vertical = sim
        .mesh()
        .node_md
        .iter()
        .copied()
        .filter(|&md| md <= 1000.0)
        .fold(0.0, f64::max);
    assert_eq!(o.buckling_margin_md, last_vertical);
    assert_eq!(o.helically_buckled, 1);
    let profile = sim.profile();
    let node = profile
        .md
        .iter()
        .position(|&md| md == last_vertical)
        .unwrap();
    let limits = profile.limits[node];
    assert_eq!(limits.buckling, Buckling::Helical);
    let force = profile.effective_force[node];
    assert!((o.buckling_margin_min - (limits.critical_sinusoidal + force)).abs() < 1e-6);
    // Buckled only in the vertical section; the build and the horizontal stay straight.
    for (md, l) in profile.md.iter().zip(&profile.limits) {
        if *md > 1000.0 {
            assert_eq!(l.buckling, Buckling::None, "at {md} m");
        }
    }
    // Picking up, the whole string is in tension: no buckling.
    let pick_up = build(&ModelConfig::default(), 0.0);
    assert_eq!(pick_up.outputs().helically_buckled, 0);
    assert!(pick_up.outputs().buckling_margin_min > 0.0);
}

// Compared with: three textbook results of the von Mises stress of a tube (API TR 5C3 /
// ISO 10400 triaxial check): pure torque √3 T r_o / J; a closed-end thick tube under
// internal pressure at its bore √3 P r_o² / (r_o² − r_i²); and equal pressures inside and
// out, where only the effective stress F / A_s and the bending E k OD/2 count.
#[test]
fn von_mises_matches_textbook_cases() {
    let c = ModelConfig::default();
    let mesh = c.mesh(Path::new(".")).unwrap();
    let l = mesh.seg_limits[0];
    let p = &c.string.sections[0];
    let (ro, ri) = (0.5 * p.od, 0.5 * p.id);
    let j = std::f64::consts::PI / 2.0 * (ro.powi(4) - ri.powi(4));
    let torque = 30e3;
    let pure_torsion = l.von_mises(0.0, 0.0, 0.0, torque);
    let expected = 3f64.sqrt() * torque * ro / j;
    assert!((pure_torsion - expected).abs() < 1e-9 * expected);
    let pressure = 30e6;
    let closed_end = l.von_mises(0.0, pressure, 0.0, 0.0);
    let expected = 3f64.sqrt() * pressure * ro * ro / (ro * ro - ri * ri);
    assert!(
        (closed_end - expected).abs() < 1e-9 * expected,
        "{closed_end} vs {expected}"
    );
    // A node in the build: bending adds E k OD / 2 at the outer wall.
    let seg = mesh.seg_curvature.iter().position(|&k| k > 0.0).unwrap() + 5;
    let b = mesh.seg_limits[seg];
    let force = 150e3;
    let got = b.von_mises(force, 12e6, 12e6, 0.0);
    let expected = force / p.steel_area() + p.young_modulus * (1.0 / 300.0) * ro;
    assert!(
        (got - expected).abs() < 1e-6 * expected,
        "{got} vs {expected}"
    );
}

// Compared with: a hand-worked node. The paper's string picked up, in the build at
// 1200 m MD: utilisation = (F / A_s + E k OD/2) / yield with the node's effective force
// (no flow: inner and annular pressure equal, so only the effective stress counts); the
// largest utilisation is where tension and bending together peak.
#[test]
fn utilisation_of_a_hand_worked_node() {
    let c = ModelConfig::default();
    let sim = build(&c, 0.0);
    let profile = sim.profile();
    let p = &c.string.sections[0];
    let node = profile.md.iter().position(|&md| md > 1200.0).unwrap();
    let force = profile.effective_force[node];
    let stress = force / p.steel_area() + p.young_modulus / 300.0 * 0.5 * p.od;
    let expected = stress / (105_000.0 * 6894.757);
    let got = profile.limits[node].utilisation;
    assert!((got - expected).abs() < 1e-9, "{got} vs {expected}");
    let o = sim.outputs();
    let worst = profile
        .limits
        .iter()
        .map(|l| l.utilisation)
        .fold(0.0, f64::max);
    assert_eq!(o.max_utilisation, worst);
    let at = profile
        .md
        .iter()
        .position(|&md| md == o.max_utilisation_md)
        .unwrap();
    assert_eq!(profile.limits[at].utilisation, worst);
    // A lower grade is more utilised by the same loads.
    let mut e75 = c.clone();
    e75.string.yield_strength = 75_000.0 * 6894.757;
    let weaker = build(&e75, 0.0);
    assert!((weaker.outputs().max_utilisation - worst * 105.0 / 75.0).abs() < 1e-9);
}
