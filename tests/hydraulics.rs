//! Circulation (issue 15): the hook load, the pressures and the bit's hydraulics against a
//! free body of the steel alone, computed here from the wall shears and pressure gradients
//! that `fluid.rs` reports. The free body: the steel's weight, the pressure on its bottom
//! face (the lateral walls of a uniform tube carry no axial pressure force), the shear of
//! the pipe flow (down) and of the annular flow (up) on its walls, and at the bit the
//! nozzles' pressure drop on the bore and their jet reaction. None of it uses the
//! effective force.
#![allow(clippy::field_reassign_with_default)]

mod common;

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
use std::path::Path;

use common::{build, frictionless, vertical};
use dynamic_torque_drag::fluid::Fluid;
use dynamic_torque_drag::models::{StaticMode, static_hook_load};
use dynamic_torque_drag::well::WellConfig;
use dynamic_torque_drag::{FrictionModel, ModelConfig, Simulation, StepInput};
use model_kit::units::GRAVITY_M_S2;

const G: f64 = GRAVITY_M_S2;

/// The paper's string (5-in pipe, 1.1 sg, PV 20 mPa·s, YP 3 Pa, 8.5-in hole), frictionless,
/// in a vertical hole `length` deep. The free body is a plain tube (no tool joints), whose
/// displaced volume is its body area A_s: steel density m / A_s (SPEC §9).
fn vertical_tube(length: f64) -> ModelConfig {
    let mut c = frictionless(vertical(length));
    let pipe = &c.string.sections[0];
    c.string.steel_density = pipe.linear_mass / pipe.steel_area();
    c
}

/// The paper's well: vertical to 1000 m, build at 300 m radius to 90°, horizontal to 2700 m.
fn paper_well(mut c: ModelConfig) -> ModelConfig {
    c.well = WellConfig::default();
    c
}

fn with_rate(c: &ModelConfig, q: f64) -> ModelConfig {
    let mut c = c.clone();
    c.fluid.pump_rate = q;
    c
}

/// Pressures and forces of the free body, from the geometry and fluid.rs's flows.
struct FreeBody {
    /// Hook load (real axial force of the steel at the top) [N].
    hook_load: f64,
    /// Standpipe pressure [Pa].
    standpipe: f64,
    /// Annular pressure at the bit [Pa].
    bottom_hole: f64,
    /// Real axial force of the steel at depth s (frictionless), and the pressures there.
    real_force_at: Box<dyn Fn(f64) -> (f64, f64, f64)>,
}

/// Free body of a frictionless uniform string of the paper's pipe in the built-in profile.
fn free_body(c: &ModelConfig) -> FreeBody {
    let length = c.well.total_depth;
    let tvd = {
        let c = c.clone();
        move |s: f64| tvd_frame(&c, s)
    };
    let pipe = c.string.sections[0].clone();
    let fluid: Fluid = c.fluid.clone();
    let (a_i, a_o) = (FRAC_PI_4 * pipe.id * pipe.id, FRAC_PI_4 * pipe.od * pipe.od);
    let a_s = a_o - a_i;
    let rho = fluid.mud_density;
    let q = fluid.pump_rate;
    let inner = fluid.pipe_flow(pipe.id);
    let annulus = fluid.annular_flow(pipe.od);
    let back = fluid.annulus_back_pressure;
    let tvd_bit = tvd(length);
    let tvd_a = tvd.clone();
    let p_annulus = move |s: f64| back + rho * G * tvd_a(s) + annulus.pressure_gradient * s;
    let bottom_hole = p_annulus(length);
    // Bit nozzles: ΔP = ρ q² / (2 C_d² A_n²), jet reaction ρ q (q/A_n − q/A_i).
    let (bit_drop, jet) = if fluid.bit_nozzle_area > 0.0 {
        let a_n = fluid.bit_nozzle_area;
        (
            rho * q * q / (2.0 * 0.95 * 0.95 * a_n * a_n),
            rho * q * (q / a_n - q / a_i),
        )
    } else {
        (0.0, 0.0)
    };
    let p_bit_inside = bottom_hole + bit_drop;
    let p_inner = move |tvd_s: f64, s: f64| {
        p_bit_inside - rho * G * (tvd_bit - tvd_s) + inner.pressure_gradient * (length - s)
    };
    let steel_weight = pipe.linear_mass * G;
    // Per length along s: shear of the pipe flow down, of the annular flow up.
    let shear = PI * pipe.id * inner.wall_shear - PI * pipe.od * annulus.wall_shear;
    let bottom_face = -bottom_hole * a_s + bit_drop * a_i - jet;
    let real_force_at = Box::new(move |s: f64| {
        let t = tvd(s);
        let weight_below = steel_weight * (tvd_bit - t);
        let force = weight_below + shear * (length - s) + bottom_face;
        (force, p_inner(t, s), p_annulus(s))
    });
    let (hook_load, standpipe, _) = real_force_at(0.0);
    FreeBody {
        hook_load,
        standpipe,
        bottom_hole,
        real_force_at,
    }
}

/// True vertical depth of the built-in profile (vertical, circular build, straight).
fn tvd_frame(c: &ModelConfig, s: f64) -> f64 {
    let w = &c.well;
    if s <= w.kop_depth {
        return s;
    }
    let build_end = w.kop_depth + w.build_radius * w.final_inclination;
    if s <= build_end {
        w.kop_depth + w.build_radius * ((s - w.kop_depth) / w.build_radius).sin()
    } else {
        w.kop_depth
            + w.build_radius * w.final_inclination.sin()
            + (s - build_end) * w.final_inclination.cos()
    }
}

/// Switches the pumps to `q` on a string at rest and lets it settle (mud drag damps it).
fn settle_elastic(c: &ModelConfig, q: f64) -> Simulation {
    let mut c = c.clone();
    c.friction.model = FrictionModel::ElasticConstant;
    c.fluid.pipe_drag_coefficient = 100.0;
    let mut sim = build(&c, 0.0);
    sim.set_pump_rate(q).expect("valid rate");
    for _ in 0..1000 {
        sim.advance(0.01, &StepInput::ramp_to(0.0, 0.0)).unwrap();
    }
    sim
}

fn assert_close(what: &str, model: f64, expected: f64, tolerance: f64) {
    assert!(
        (model - expected).abs() <= tolerance,
        "{what}: model {model:.3} vs free body {expected:.3} (tolerance {tolerance})"
    );
}

/// Effective force of the free body at every node vs the simulation's profile.
fn assert_profile(sim: &Simulation, c: &ModelConfig, body: &FreeBody, tolerance: f64) {
    let pipe = &c.string.sections[0];
    let (a_i, a_o) = (FRAC_PI_4 * pipe.id * pipe.id, FRAC_PI_4 * pipe.od * pipe.od);
    let profile = sim.profile();
    for (md, effective) in profile.md.iter().zip(&profile.effective_force) {
        let (real, p_i, p_o) = (body.real_force_at)(*md);
        assert_close(
            &format!("effective force at {md:.0} m"),
            *effective,
            real - p_i * a_i + p_o * a_o,
            tolerance,
        );
    }
}

// Compared with: the free body of the steel alone, vertical frictionless 2700 m string, at
// pump rates that put the pipe and the annulus flows in each regime; static, rigid and
// elastic (pumps switched on, settled) models; with and without annular back pressure.
#[test]
fn vertical_string_hook_load_matches_free_body_in_every_flow_regime() {
    let length = 2700.0;
    let base = vertical_tube(length);
    let pipe = &base.string.sections[0];
    let regime = |re: f64| match re {
        r if r <= 2000.0 => 0,
        r if r <= 3000.0 => 1,
        _ => 2,
    };
    let mut seen_pipe = [false; 3];
    let mut seen_annulus = [false; 3];
    for (q, back) in [
        (0.005, 0.0),
        (0.012, 0.0),
        (0.025, 0.0),
        (0.030, 2e6),
        (0.040, 0.0),
    ] {
        let mut c = with_rate(&base, q);
        c.fluid.annulus_back_pressure = back;
        seen_pipe[regime(c.fluid.pipe_flow(pipe.id).reynolds)] = true;
        seen_annulus[regime(c.fluid.annular_flow(pipe.od).reynolds)] = true;
        let body = free_body(&c);
        let tol = 1e-9 * body.hook_load.abs() + 1e-6;

        let mesh = c.mesh(Path::new(".")).unwrap();
        let static_load = static_hook_load(&mesh, StaticMode::Rotating, 0.0);
        assert_close(
            &format!("static, q = {q}"),
            static_load,
            body.hook_load,
            tol,
        );
        for model in [FrictionModel::Static, FrictionModel::Rigid] {
            let mut cm = c.clone();
            cm.friction.model = model;
            let sim = build(&cm, 0.0);
            let out = sim.outputs();
            assert_close(
                &format!("{model:?}, q = {q}"),
                out.hook_load,
                body.hook_load,
                tol,
            );
            assert_close("standpipe", out.standpipe_pressure, body.standpipe, 1e-3);
            assert_close(
                "bottom hole",
                out.bottom_hole_pressure,
                body.bottom_hole,
                1e-3,
            );
            assert_profile(&sim, &cm, &body, 1e-6 * body.hook_load);
        }
        // Elastic: start pumps off, switch on, settle. The residual ringing after 10 s of
        // mud drag (decay 1.7/s) is far below 1 N.
        let mut off = c.clone();
        off.fluid.pump_rate = 0.0;
        let sim = settle_elastic(&off, q);
        assert_close(
            &format!("elastic, q = {q}"),
            sim.outputs().hook_load,
            body.hook_load,
            1.0,
        );
        assert_close(
            "elastic standpipe",
            sim.outputs().standpipe_pressure,
            body.standpipe,
            1e-3,
        );
        assert_profile(&sim, &c, &body, 1.0);
    }
    assert_eq!(
        seen_pipe, [true; 3],
        "pipe regimes laminar/transitional/turbulent"
    );
    assert_eq!(seen_annulus, [true; 3], "annulus regimes");
}

// Compared with: the hand numbers for the paper's string in a vertical 2700 m hole
// at 25 L/s: inner shear about +32 kN, annular shear about −8 kN, annular friction on the
// bottom face about −3 kN, so the hook load rises by about +21 kN (not +64 kN).
#[test]
fn pumps_on_rise_at_25_l_per_s_is_about_21_kn() {
    let c = vertical_tube(2700.0);
    let off = build(&c, 0.0).outputs().hook_load;
    let on = build(&with_rate(&c, 0.025), 0.0).outputs().hook_load;
    let rise = on - off;
    assert!((19e3..23e3).contains(&rise), "rise {rise} N");
}

// Compared with: the pumps-off limit. At q = 0 the fluid terms are buoyancy only (hook
// load = (m − ρ A_s) g L, standpipe = back pressure, bottom hole = ρ g L). For a Newtonian
// mud (YP = 0) the laminar losses vanish linearly with q, so the rise does too; a Bingham
// mud keeps a finite gradient as q → 0 (the yield stress), so there the limit is q = 0 itself.
#[test]
fn pumps_off_limit() {
    let length = 2700.0;
    let c = vertical_tube(length);
    let pipe = &c.string.sections[0];
    let buoyed = (pipe.linear_mass - c.fluid.mud_density * pipe.steel_area()) * G * length;
    let out = *build(&c, 0.0).outputs();
    assert_close("pumps off", out.hook_load, buoyed, 1e-6 * buoyed);
    assert_eq!(out.standpipe_pressure, 0.0);
    assert_close(
        "bottom hole",
        out.bottom_hole_pressure,
        c.fluid.mud_density * G * length,
        1e-6,
    );
    let mut newtonian = c.clone();
    newtonian.fluid.yield_point = 0.0;
    let rise = |q: f64| build(&with_rate(&newtonian, q), 0.0).outputs().hook_load - buoyed;
    let (r1, r2) = (rise(1e-4), rise(2e-4));
    assert!(r1.abs() < 50.0, "rise at 0.1 L/s: {r1} N");
    assert!((r2 / r1 - 2.0).abs() < 1e-6, "laminar rise ∝ q: {r1} {r2}");
}

// Compared with: the free body in the paper's curved well (frictionless, so the contact
// force does not enter the axial balance): steel weight times TVD, shears over the whole
// length, bottom-face pressure at the TVD of the bit. Static and elastic (settled).
// Tolerance: the mesh takes cos φ at segment middles; over the build that errs by about
// Δs²/(24 R) in TVD, and the segment across the end of the build (where dφ/ds jumps) by up to
// Δs²/(8 R): together Δs²/(6 R) = 0.045 m of TVD, i.e. 485 Pa and about 15 N.
#[test]
fn curved_well_frictionless_matches_free_body() {
    let c = paper_well(vertical_tube(1.0));
    for q in [0.0, 0.025, 0.04] {
        let cq = with_rate(&c, q);
        let body = free_body(&cq);
        let sim = build(&cq, 0.0);
        assert_close(
            &format!("static, q = {q}"),
            sim.outputs().hook_load,
            body.hook_load,
            20.0,
        );
        let tvd_tolerance = 9.0f64.powi(2) / (6.0 * c.well.build_radius);
        let pressure_tolerance = c.fluid.mud_density * G * tvd_tolerance;
        assert_close(
            "standpipe",
            sim.outputs().standpipe_pressure,
            body.standpipe,
            pressure_tolerance,
        );
        assert_close(
            "bottom hole",
            sim.outputs().bottom_hole_pressure,
            body.bottom_hole,
            pressure_tolerance,
        );
        assert_profile(&sim, &cq, &body, 20.0);
        let elastic = settle_elastic(&c, q);
        assert_close(
            &format!("elastic, q = {q}"),
            elastic.outputs().hook_load,
            body.hook_load,
            20.0,
        );
    }
}

// Compared with: a fine RK4 integration of the steel's real force from the bit up in the
// paper's well with friction (pick-up, μ = 0.2): dF_a/ds = −(w_s cos φ + π D_i τ_wi
// − π D_o τ_wo + μ N), with the contact force N from the lateral balance of a curved tube
// under pressure, N = |F_e k − q_e g sin φ|, F_e = F_a − P_i A_i + P_o A_o (the pressures'
// lateral resultant P A k). Model at Δs = 1 m; tolerance 1e-3 as the hand solution of the
// build section in tests/physics.rs.
#[test]
fn curved_well_pick_up_with_circulation_matches_integrated_free_body() {
    let mut c = paper_well(vertical_tube(1.0));
    c.numerics.segment_length = 1.0;
    let mu = 0.2;
    for (q, nozzles) in [
        (0.0, 0.0),
        (0.025, 0.0),
        (0.025, 3.0 * FRAC_PI_4 * 0.5_f64.powi(2) * 6.4516e-4),
    ] {
        let mut cq = with_rate(&c, q);
        cq.fluid.bit_nozzle_area = nozzles;
        cq.friction.mu_dynamic = mu;
        cq.friction.mu_static = mu;
        let mesh = cq.mesh(Path::new(".")).unwrap();
        let model = static_hook_load(&mesh, StaticMode::PickUp, 0.0);
        let expected = integrate_pick_up(&cq, mu);
        assert!(
            (model - expected).abs() / expected < 1e-3,
            "q = {q}, nozzles {nozzles}: model {model} vs integrated {expected}"
        );
    }
}

fn integrate_pick_up(c: &ModelConfig, mu: f64) -> f64 {
    let length = c.well.total_depth;
    let (kop, radius) = (c.well.kop_depth, c.well.build_radius);
    let build_end = kop + radius * FRAC_PI_2;
    let body = free_body(c);
    let pipe = &c.string.sections[0];
    let (a_i, a_o) = (FRAC_PI_4 * pipe.id * pipe.id, FRAC_PI_4 * pipe.od * pipe.od);
    let rho = c.fluid.mud_density;
    let inner = c.fluid.pipe_flow(pipe.id);
    let annulus = c.fluid.annular_flow(pipe.od);
    let w_s = pipe.linear_mass * G;
    let w_b = (pipe.linear_mass - rho * (a_o - a_i)) * G;
    let shear = PI * pipe.id * inner.wall_shear - PI * pipe.od * annulus.wall_shear;
    let inclination = |s: f64| ((s - kop) / radius).clamp(0.0, FRAC_PI_2);
    // dF_a/ds at s for real force f.
    let slope = |s: f64, f: f64| {
        let phi = inclination(s);
        let (_, p_i, p_o) = (body.real_force_at)(s);
        let effective = f - p_i * a_i + p_o * a_o;
        let curvature = if s > kop && s < build_end {
            1.0 / radius
        } else {
            0.0
        };
        let contact = (effective * curvature - w_b * phi.sin()).abs();
        -(w_s * phi.cos() + shear + mu * contact)
    };
    let (bottom, _, _) = (body.real_force_at)(length);
    let steps = 270_000;
    let h = -length / steps as f64;
    let (mut s, mut f) = (length, bottom);
    for _ in 0..steps {
        let k1 = slope(s, f);
        let k2 = slope(s + 0.5 * h, f + 0.5 * h * k1);
        let k3 = slope(s + 0.5 * h, f + 0.5 * h * k2);
        let k4 = slope(s + h, f + h * k3);
        f += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        s += h;
    }
    f
}

// Compared with: the free body with bit nozzles (three 16/32-in jets): the hook load rises
// by ΔP_bit A_i − ρ q (v_n − v_i) over the open-ended string, the standpipe pressure by
// ΔP_bit; the outputs report both.
#[test]
fn bit_nozzles_add_pressure_drop_and_pump_open_force() {
    let length = 2700.0;
    let nozzles = 3.0 * FRAC_PI_4 * 0.5_f64.powi(2) * 6.4516e-4;
    let mut c = with_rate(&vertical_tube(length), 0.025);
    let open = build(&c, 0.0).outputs().hook_load;
    c.fluid.bit_nozzle_area = nozzles;
    let body = free_body(&c);
    let out = *build(&c, 0.0).outputs();
    let a_i = FRAC_PI_4 * c.string.sections[0].id.powi(2);
    let drop = 1100.0 * 0.025f64.powi(2) / (2.0 * 0.95 * 0.95 * nozzles * nozzles);
    let pump_open = drop * a_i - 1100.0 * 0.025 * (0.025 / nozzles - 0.025 / a_i);
    assert_close("bit pressure drop", out.bit_pressure_drop, drop, 1e-6);
    assert_close("pump-open force", out.pump_open_force, pump_open, 1e-6);
    assert_close("hook load", out.hook_load, body.hook_load, 1e-3);
    assert_close("rise", out.hook_load - open, pump_open, 1e-3);
    assert_close("standpipe", out.standpipe_pressure, body.standpipe, 1e-3);
    // Elastic string settles to the same.
    let mut off = c.clone();
    off.fluid.pump_rate = 0.0;
    let sim = settle_elastic(&off, 0.025);
    assert_close("elastic", sim.outputs().hook_load, body.hook_load, 1.0);
}

// Compared with: itself — a state saved with the pumps off and restored after they were
// switched on gives back the pumps-off outputs (masters roll back across a pump change).
#[test]
fn restored_state_restores_the_pump_rate() {
    let c = vertical_tube(2700.0);
    let mut sim = build(&c, 0.0);
    let saved = sim.state().clone();
    let off = *sim.outputs();
    sim.set_pump_rate(0.025).unwrap();
    sim.advance(0.1, &StepInput::ramp_to(0.0, 0.0)).unwrap();
    assert!(sim.outputs().standpipe_pressure > 1e6);
    sim.set_state(saved).unwrap();
    assert_eq!(*sim.outputs(), off);
    assert!(sim.set_pump_rate(-1.0).is_err());
    assert!(sim.set_pump_rate(f64::NAN).is_err());
}

// Compared with: hand values of the piecewise-linear pump profile, and the refusals of bad
// profiles (with the file's line) as a user would write them.
#[test]
fn pump_profile_interpolates_and_refuses_bad_input() {
    use dynamic_torque_drag::scenario::{PumpProfile, ScenarioFile};
    let p = PumpProfile {
        time: vec![5.0, 10.0, 20.0],
        rate: vec![0.0, 0.03, 0.01],
    };
    p.validate().unwrap();
    for (t, q) in [
        (0.0, 0.0),
        (5.0, 0.0),
        (7.5, 0.015),
        (10.0, 0.03),
        (15.0, 0.02),
        (99.0, 0.01),
    ] {
        assert!((p.at(t) - q).abs() < 1e-15, "q({t}) = {} vs {q}", p.at(t));
    }
    let dir = std::env::temp_dir().join(format!("dtd-pumps-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let head = "name = \"x\"\nduration = 1.0\n[hook]\nprofile = \"still\"\n";
    for (body, expected) in [
        (
            "[pump]\ntime = [0.0, 2.0, 1.0]\nrate = [0.0, 0.01, 0.02]\n",
            "must increase",
        ),
        (
            "[pump]\ntime = [0.0, 1.0]\nrate = [0.0]\n",
            "as many rates as times",
        ),
        ("[pump]\ntime = [0.0]\nrate = [-0.01]\n", "pump.rate"),
        (
            "[model.fluid]\npump_rate = 0.02\n[pump]\ntime = [0.0]\nrate = [0.01]\n",
            "not both",
        ),
    ] {
        let path = dir.join("bad.toml");
        std::fs::write(&path, format!("{head}{body}")).unwrap();
        let message = ScenarioFile::load(&path).unwrap_err().to_string();
        assert!(message.contains(expected), "{message}");
        assert!(message.contains("bad.toml"), "{message}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn nozzle_areas_below_the_smallest_nozzle_are_refused_and_the_smallest_gives_finite_pressures() {
    // 0 < A < 2e-5 m² (one 7/32-in nozzle) would give a bit drop ρ q²/(2 C_d² A²) without
    // bound (1e-300 m²: infinite); at 2e-5 m² and the largest pump rate it is finite.
    let mut c = ModelConfig::default();
    c.friction.model = FrictionModel::Static;
    c.fluid.pump_rate = 0.2;
    c.fluid.bit_nozzle_area = 1e-300;
    let e = c
        .build(Path::new("."), 0.0)
        .expect_err("refused")
        .to_string();
    assert!(
        e.contains("bit_nozzle_area") && e.contains("2e-5 m2"),
        "{e}"
    );
    c.fluid.bit_nozzle_area = 2e-5;
    let sim = build(&c, 0.0);
    let drop = c.fluid.mud_density * 0.04 / (2.0 * 0.95f64.powi(2) * 4e-10);
    let o = sim.outputs();
    assert!(
        (o.bit_pressure_drop - drop).abs() < 1e-9 * drop,
        "{}",
        o.bit_pressure_drop
    );
    assert!(o.standpipe_pressure.is_finite() && o.hook_load.is_finite());
}
