//! The contact force in wells of any direction (issue 13): turning a well about the
//! vertical changes nothing, the contact force is continuous as a dogleg goes to zero,
//! and a 3-D survey gives the loads of an independent soft-string integration.
#![allow(clippy::field_reassign_with_default)]

mod common;

use std::path::{Path, PathBuf};

use common::{build, scratch_dir, static_loads};

use dynamic_torque_drag::well::WellConfig;
use dynamic_torque_drag::{ModelConfig, StepInput};
use model_kit::units::GRAVITY_M_S2;
use nalgebra::Vector3;

/// A survey station: MD [m], inclination [deg], azimuth [deg].
type Station = (f64, f64, f64);

/// Writes `stations` as a survey CSV in a fresh temporary folder.
fn survey_file(tag: &str, stations: &[Station]) -> PathBuf {
    let dir = scratch_dir(&format!("geometry-{tag}"));
    let path = dir.join("survey.csv");
    let mut text = String::from("md,inclination,azimuth\n");
    for (md, inc, az) in stations {
        text += &format!("{md:.17e},{inc:.17e},{az:.17e}\n");
    }
    std::fs::write(&path, text).unwrap();
    path
}

/// The paper's model (pipe, friction) in air in the well of `survey`.
fn in_air(survey: &Path, mu: f64, segment_length: f64) -> ModelConfig {
    let mut c = ModelConfig::default();
    c.well = WellConfig {
        survey_file: Some(survey.to_path_buf()),
        ..WellConfig::default()
    };
    c.fluid.enabled = false;
    c.friction.mu_static = mu;
    c.friction.mu_dynamic = mu;
    c.numerics.segment_length = segment_length;
    c
}

/// The paper's well (vertical to 1000 m, R = 300 m build to 90°, horizontal to 2700 m)
/// as four survey stations with the build and horizontal at azimuth `az` [deg].
fn paper_well(az: f64) -> Vec<Station> {
    let end_of_build = 1000.0 + 300.0 * std::f64::consts::FRAC_PI_2;
    vec![
        (0.0, 0.0, az),
        (1000.0, 0.0, az),
        (end_of_build, 90.0, az),
        (2700.0, 90.0, az),
    ]
}

fn close(a: f64, b: f64, relative: f64) -> bool {
    (a - b).abs() <= relative * a.abs().max(b.abs()).max(1.0)
}

// Compared with: symmetry. Turning a well about the vertical changes no force; in the
// horizontal section the pipe lies on the low side with its whole weight, N = q g.
#[test]
fn well_turned_about_the_vertical_gives_identical_loads_and_profiles() {
    let reference = in_air(&survey_file("az0", &paper_well(0.0)), 0.2, 9.0);
    let loads0 = static_loads(&reference, 0.0);
    let mut sim0 = build(&reference, 0.0);
    let weight_per_length = reference.string.sections[0].linear_mass * GRAVITY_M_S2;
    let horizontal = sim0.profile();
    let last = horizontal.contact_force.len() - 2;
    assert!(
        close(horizontal.contact_force[last], weight_per_length, 1e-9),
        "horizontal hole carries the pipe's weight: N = {} N/m, q g = {weight_per_length} N/m",
        horizontal.contact_force[last]
    );
    let trip_out = |sim: &mut dynamic_torque_drag::Simulation| {
        for k in 1..=200 {
            let input = StepInput::ramp_to(-0.005 * k as f64, 0.0);
            sim.advance(0.01, &input).unwrap();
        }
        sim.outputs().hook_load
    };
    let hook0 = trip_out(&mut sim0);
    let profile0 = sim0.profile();
    for az in [37.0, 120.0, 245.0] {
        let turned = in_air(&survey_file(&format!("az{az}"), &paper_well(az)), 0.2, 9.0);
        let loads = static_loads(&turned, 0.0);
        for (a, b) in loads.iter().zip(&loads0) {
            assert!(
                close(*a, *b, 1e-9),
                "azimuth {az}: static {a} N, at 0°: {b} N"
            );
        }
        let mut sim = build(&turned, 0.0);
        let hook = trip_out(&mut sim);
        assert!(
            close(hook, hook0, 1e-9),
            "azimuth {az}: trip out {hook} N, at 0°: {hook0} N"
        );
        let profile = sim.profile();
        for (i, (n, n0)) in profile
            .contact_force
            .iter()
            .zip(&profile0.contact_force)
            .enumerate()
        {
            assert!(
                close(*n, *n0, 1e-9),
                "azimuth {az}, node {i}: N = {n}, at 0°: {n0}"
            );
        }
        for (f, f0) in profile
            .effective_force
            .iter()
            .zip(&profile0.effective_force)
        {
            assert!(close(*f, *f0, 1e-9), "azimuth {az}: F = {f}, at 0°: {f0}");
        }
    }
}

// Compared with: the closed form N = sqrt((F k)² + 2 F q g κ_z + (q g sin φ)²) bounded by
// its straight-hole value q g sin φ plus F k: as the dogleg d over one segment goes to 0
// the contact force must go continuously to q g sin φ, whatever the azimuth.
#[test]
fn contact_force_is_continuous_as_the_dogleg_goes_to_zero() {
    let segment = 9.0;
    let (top, inc, az): (f64, f64, f64) = (56.0 * segment, 45.0, 120.0);
    let tension = 200e3;
    for direction in [(1.0_f64, 0.0_f64), (0.0, 1.0), (0.6, 0.8)] {
        let mut previous: Option<(f64, f64)> = None;
        for dogleg in [0.0_f64, 1e-12, 1e-8, 1e-5, 1e-2] {
            // A dogleg of `dogleg` rad over the segment [top, top + Δs] (a mix of build
            // and turn), between two holds with identical consecutive stations.
            let d_inc = (dogleg * direction.0).to_degrees();
            let d_az = (dogleg * direction.1 / inc.to_radians().sin()).to_degrees();
            let stations = [
                (0.0, 0.0, az),
                (top - 100.0, inc, az),
                (top, inc, az),
                (top + segment, inc + d_inc, az + d_az),
                (top + 111.0 * segment, inc + d_inc, az + d_az),
            ];
            let tag = format!("dogleg-{dogleg:e}-{}", direction.0);
            let c = in_air(&survey_file(&tag, &stations), 0.2, segment);
            let mesh = c.mesh(Path::new(".")).unwrap();
            let seg = mesh
                .node_md
                .iter()
                .position(|md| (md - top).abs() < 1e-6)
                .expect("a node at the dogleg");
            let q = c.string.sections[0].linear_mass * GRAVITY_M_S2;
            let n = mesh.segment_contact(seg, tension, 0.0);
            let hold = mesh.segment_contact(seg - 5, tension, 0.0);
            let straight = q * inc.to_radians().sin();
            assert!(
                close(hold, straight, 1e-9),
                "hold above: N = {hold}, q g sin φ = {straight}"
            );
            let bound = tension * dogleg / segment + q * dogleg + 1e-9 * straight;
            assert!(
                (n - straight).abs() <= bound,
                "dogleg {dogleg:e}: N = {n} N/m departs from {straight} by more than {bound}"
            );
            if let Some((d0, n0)) = previous {
                let step = tension * (dogleg - d0) / segment + q * (dogleg - d0) + 1e-9 * straight;
                assert!(
                    (n - n0).abs() <= step,
                    "jump at dogleg {dogleg:e}: {n0} → {n}"
                );
            }
            previous = Some((dogleg, n));
        }
    }
}

/// Unit tangent of inclination and azimuth [rad] (x north, y east, z down).
fn unit_tangent(inc: f64, az: f64) -> Vector3<f64> {
    Vector3::new(inc.sin() * az.cos(), inc.sin() * az.sin(), inc.cos())
}

/// Tangent at `md` on the minimum-curvature path of `stations` (its own slerp, written
/// for this test).
fn path_tangent(stations: &[Station], md: f64) -> Vector3<f64> {
    let j = stations
        .windows(2)
        .position(|w| md <= w[1].0)
        .unwrap_or(stations.len() - 2);
    let (a, b) = (stations[j], stations[j + 1]);
    let ta = unit_tangent(a.1.to_radians(), a.2.to_radians());
    let tb = unit_tangent(b.1.to_radians(), b.2.to_radians());
    let angle = ta.angle(&tb);
    let x = ((md - a.0) / (b.0 - a.0)).clamp(0.0, 1.0);
    if angle < 1e-12 {
        return ta;
    }
    (ta * ((1.0 - x) * angle).sin() + tb * (x * angle).sin()) / angle.sin()
}

/// Independent 3-D soft string: integrates the vector equilibrium of a string element,
/// d(F t)/ds + q g ẑ + N + friction = 0, from the bit (F = 0) up, with the contact force
/// the length of N = −(F dt/ds + q g (ẑ − (ẑ·t) t)) and sliding friction μ|N| along t
/// (`mu` signed: + when the string moves up), by the midpoint rule on 5 cm steps with
/// dt/ds from central differences of the tangent.
fn independent_hook_load(stations: &[Station], weight: f64, mu: f64) -> f64 {
    let depth = stations.last().unwrap().0;
    let steps = (depth / 0.05).round() as usize;
    let ds = depth / steps as f64;
    let z = Vector3::new(0.0, 0.0, 1.0);
    let gradient = |md: f64, f: f64| {
        let t = path_tangent(stations, md);
        let h = 1e-3;
        let dt = (path_tangent(stations, (md + h).min(depth))
            - path_tangent(stations, (md - h).max(0.0)))
            / ((md + h).min(depth) - (md - h).max(0.0));
        let normal = dt * f + (z - t * z.dot(&t)) * weight;
        // dF/ds along the string, going up: −(weight along t + friction).
        -(weight * t.z + mu * normal.norm())
    };
    let mut force = 0.0;
    for k in (0..steps).rev() {
        let s1 = (k + 1) as f64 * ds;
        let mid = force - 0.5 * ds * gradient(s1, force);
        force -= ds * gradient(s1 - 0.5 * ds, mid);
    }
    force
}

// Compared with: an independent integration of the 3-D soft-string equilibrium (above),
// for a well that builds and turns, holds, then drops and turns; and the rotating load
// with the closed form q g × TVD.
#[test]
fn three_dimensional_survey_matches_an_independent_soft_string() {
    let stations = [
        (0.0, 0.0, 0.0),
        (800.0, 0.0, 0.0),
        (1400.0, 60.0, 120.0),
        (2000.0, 60.0, 120.0),
        (2600.0, 30.0, 245.0),
        (3000.0, 30.0, 245.0),
    ];
    let mu = 0.25;
    let c = in_air(&survey_file("3d", &stations), mu, 1.0);
    let [pick_up, slack_off, rotating] = static_loads(&c, 0.0);
    let weight = c.string.sections[0].linear_mass * GRAVITY_M_S2;
    let expected_pick_up = independent_hook_load(&stations, weight, mu);
    let expected_slack_off = independent_hook_load(&stations, weight, -mu);
    let expected_rotating = independent_hook_load(&stations, weight, 0.0);
    let tvd: f64 = {
        let n = 300_000;
        let ds = 3000.0 / n as f64;
        (0..n)
            .map(|k| path_tangent(&stations, (k as f64 + 0.5) * ds).z * ds)
            .sum()
    };
    assert!(
        close(expected_rotating, weight * tvd, 1e-6),
        "the independent integration itself: {expected_rotating} vs q g TVD {}",
        weight * tvd
    );
    for (name, model, expected) in [
        ("pick-up", pick_up, expected_pick_up),
        ("slack-off", slack_off, expected_slack_off),
        ("rotating", rotating, expected_rotating),
    ] {
        assert!(
            close(model, expected, 1e-4),
            "{name}: model {:.2} kN, independent {:.2} kN",
            model / 1e3,
            expected / 1e3
        );
    }
    assert!(
        pick_up > rotating * 1.1 && slack_off < rotating * 0.9,
        "friction acts"
    );
}

/// The angle the survey `stations` turn through between MD 0 and `depth` [rad]: each
/// interval's dogleg (the angle between its end tangents) times the share of it above
/// `depth` (the minimum-curvature arc turns uniformly).
fn survey_turning(stations: &[Station], depth: f64) -> f64 {
    stations
        .windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let dogleg = unit_tangent(a.1.to_radians(), a.2.to_radians())
                .angle(&unit_tangent(b.1.to_radians(), b.2.to_radians()));
            dogleg * ((depth.min(b.0) - a.0) / (b.0 - a.0)).clamp(0.0, 1.0)
        })
        .sum()
}

// Compared with: the survey itself. Whatever Δs and wherever the nodes fall against the
// kick-off, the end of the build and the 3-D well's stations, the segments' curvatures
// times their lengths add up to the survey's turning (the sum of its doglegs) to rounding.
// A curvature sampled at each segment's midpoint turns a segment straddling a station by
// all or none of the angle the well turns along it, off by up to Δs/R per station.
#[test]
fn the_mesh_turns_the_survey_angle_at_any_segment_length() {
    let three_d = [
        (0.0, 0.0, 0.0),
        (800.0, 0.0, 0.0),
        (1400.0, 60.0, 120.0),
        (2000.0, 60.0, 120.0),
        (2600.0, 30.0, 245.0),
        (3000.0, 30.0, 245.0),
    ];
    for (tag, stations) in [("paper", paper_well(0.0)), ("3d", three_d.to_vec())] {
        let survey = survey_file(&format!("turning-{tag}"), &stations);
        for segment in [9.0, 7.0, 4.5] {
            for shift in 0..9 {
                let mut c = in_air(&survey, 0.2, segment);
                c.string.bit_depth = 2591.0 + f64::from(shift);
                let mesh = c.mesh(Path::new(".")).unwrap();
                let turning: f64 = (mesh.seg_curvature.iter())
                    .zip(&mesh.seg_length)
                    .map(|(k, ds)| k * ds)
                    .sum();
                let expected = survey_turning(&stations, c.string.bit_depth);
                assert!(
                    (turning - expected).abs() < 1e-9,
                    "{tag} well, Δs {segment} m, bit at {} m: the mesh turns {turning} rad, the survey {expected} rad",
                    c.string.bit_depth
                );
            }
        }
    }
}

/// Closed-form static soft-string hook load (Johancsik) of a uniform string of weight `w`
/// [N/m] hanging to `bit_depth` [m] in the paper's profile: vertical to `kop`, a build of
/// radius `r` to horizontal, horizontal below, the bit free; `mu` signed (+ pulling out).
///
/// Horizontal: F = μ w L at the end of the build. Build, s = r φ down the hole: the
/// contact force is |F / r − w sin φ| (high side while the tension wins, low side below),
/// so with σ the side's sign and m = μ σ, dF/dφ = −w r cos φ − m (F − w r sin φ), linear:
/// F = C e^{−m φ} + A sin φ + B cos φ with A = w r (m² − 1) / (1 + m²),
/// B = −2 m w r / (1 + m²). Going up (φ falling) F − w r sin φ only ever turns from
/// negative to positive (where it is 0 its φ-derivative is −2 w r cos φ), so the string
/// leaves the low side at most once, at a φ* found by bisection. Vertical: + w kop.
fn closed_form_hook_load(kop: f64, r: f64, bit_depth: f64, w: f64, mu: f64) -> f64 {
    use std::f64::consts::FRAC_PI_2;
    let wr = w * r;
    // The build's solution from (φ0, F0) on the side of sign `side`, at φ.
    let solution = |phi0: f64, f0: f64, side: f64| {
        let m = mu * side;
        let (a, b) = (
            wr * (m * m - 1.0) / (1.0 + m * m),
            -2.0 * m * wr / (1.0 + m * m),
        );
        let c = (f0 - a * phi0.sin() - b * phi0.cos()) * (m * phi0).exp();
        move |phi: f64| c * (-m * phi).exp() + a * phi.sin() + b * phi.cos()
    };
    let bottom = mu * w * (bit_depth - kop - r * FRAC_PI_2);
    let side = |f: f64, phi: f64| (f - wr * phi.sin()).signum();
    let first_side = side(bottom, FRAC_PI_2);
    let first = solution(FRAC_PI_2, bottom, first_side);
    let excess = |phi: f64| first(phi) - wr * phi.sin();
    let top_of_build = if first_side < 0.0 && excess(0.0) > 0.0 {
        let (mut low, mut high) = (0.0, FRAC_PI_2);
        for _ in 0..200 {
            let mid = 0.5 * (low + high);
            if excess(mid) > 0.0 {
                low = mid;
            } else {
                high = mid;
            }
        }
        let switch = 0.5 * (low + high);
        solution(switch, wr * switch.sin(), 1.0)(0.0)
    } else {
        first(0.0)
    };
    top_of_build + w * kop
}

// Compared with: the closed form above, in air, μ 0.2, the bit 1120-1128 m into the
// horizontal, at Δs 9, 7 and 4.5 m: the static pick-up and slack-off loads (the steady
// state of a slow trip, tests/trip_friction.rs) must not depend on where the nodes fall
// against the kick-off and the end of the build beyond the scheme's second-order error.
// Sampled at the midpoints, a straddling segment's curvature was all or nothing, and the
// load moved by up to μ T Δs / (2 R) (0.9 kN at 9 m, 2e-3 of it; measured up to 9.9e-4,
// 7.8e-4, 6.9e-4 at 9, 7, 4.5 m: not converging) as the nodes shift. Turning each segment
// by the well's angle along it leaves the truncation error of the staggered balance (one
// force and one geometry per segment), O(Δs²): asserted below 1e-4 (Δs / 9 m)², i.e. 45 N
// at 9 m; measured 2.3e-5, 1.7e-5, 4.6e-6 (2-4e-7 Δs²/m² at the three Δs).
#[test]
fn the_static_hook_load_is_the_closed_form_soft_string_at_any_segment_length() {
    let survey = survey_file("closed-form", &paper_well(0.0));
    let mu = 0.2;
    for segment in [9.0, 7.0, 4.5] {
        let mut worst: f64 = 0.0;
        for shift in 0..9 {
            let mut c = in_air(&survey, mu, segment);
            c.string.bit_depth = 2591.0 + f64::from(shift);
            let w = c.string.sections[0].linear_mass * GRAVITY_M_S2;
            let [pick_up, slack_off, _] = static_loads(&c, 0.0);
            for (name, model, mu) in [("pick-up", pick_up, mu), ("slack-off", slack_off, -mu)] {
                let exact = closed_form_hook_load(1000.0, 300.0, c.string.bit_depth, w, mu);
                let error = model / exact - 1.0;
                worst = worst.max(error.abs());
                println!(
                    "Δs {segment} m, bit {} m, {name}: {model:.1} N, closed form {exact:.1} N ({error:+.2e})",
                    c.string.bit_depth
                );
            }
        }
        println!("Δs {segment} m: worst {worst:.2e}");
        let bound = 1e-4 * (segment / 9.0_f64).powi(2);
        assert!(
            worst < bound,
            "Δs {segment} m: the static load is off the closed form by up to {worst:.2e}, more than {bound:.2e}"
        );
    }
}
