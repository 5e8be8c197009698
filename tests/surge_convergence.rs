//! Surge and swab (issue 21) as a dynamic answer: a steady trip in, elastic string with
//! wall friction, in the paper's well and in a 3-D turning well with drill pipe, heavy-weight
//! pipe and collars, gives the same surge and ECD at the bit and at the shoe when Δs or Δt
//! is halved; and a string of several sections surges by the sum of its sections' annular
//! losses, each over its own gap (the exact annulus solution and a textbook slot formula,
//! worked here section by section).
#![allow(clippy::field_reassign_with_default)]

mod common;

use std::f64::consts::{FRAC_PI_4, PI};
use std::path::PathBuf;

use common::{
    build, exact_annulus_gradient, rigid_vertical, scratch_dir, smooth_motion, surge_at_speed,
};
use dynamic_torque_drag::drillstring::Section;
use dynamic_torque_drag::well::WellConfig;
use dynamic_torque_drag::{FrictionModel, InitialFriction, ModelConfig, Simulation};
use model_kit::units::{GRAVITY_M_S2, INCH_M};

/// Trip speed [m/s, down] and the half-cosine ramp to it [s].
const SPEED_M_S: f64 = 0.5;
const RAMP_S: f64 = 2.0;
/// The steady part of the trip the means are taken over [s].
const STEADY_FROM_S: f64 = 10.0;
const TRIP_S: f64 = 20.0;
/// Communication step [s]; the model sub-steps at its own Δt.
const H_S: f64 = 0.01;

/// A section from the bit up of OD and ID [in], linear mass [kg/m] and length [m] (None:
/// to the surface).
fn section(name: &str, od: f64, id: f64, linear_mass: f64, length: Option<f64>) -> Section {
    Section {
        name: name.into(),
        od: od * INCH_M,
        id: id * INCH_M,
        linear_mass,
        length,
        ..Section::paper_drill_pipe()
    }
}

/// Collars, heavy-weight pipe and the paper's drill pipe, from the bit up.
fn bottom_hole_assembly() -> Vec<Section> {
    vec![
        section("6½ in collars", 6.5, 2.8125, 136.6, Some(120.0)),
        section("5 in HWDP", 5.0, 3.0, 74.4, Some(140.0)),
        Section::paper_drill_pipe(),
    ]
}

/// The survey of a 3-D well: vertical to 500 m, building 2°/30 m while turning from north
/// to east at 3°/30 m until 1400 m, the turn going on alone to 90° azimuth at 1600 m, then
/// dropping to 35° by 2200 m and holding to TD 3000 m. Stations every 30 m.
fn turning_survey() -> PathBuf {
    let inclination = |md: f64| -> f64 {
        if md <= 500.0 {
            0.0
        } else if md <= 1400.0 {
            (md - 500.0) * 2.0 / 30.0
        } else if md <= 1600.0 {
            60.0
        } else if md <= 2200.0 {
            60.0 - (md - 1600.0) * 25.0 / 600.0
        } else {
            35.0
        }
    };
    let azimuth = |md: f64| -> f64 { ((md - 500.0).max(0.0) * 3.0 / 30.0).min(90.0) };
    let mut text = String::from("md,inclination,azimuth\n");
    for k in 0..=100 {
        let md = 30.0 * k as f64;
        text += &format!("{md},{:.12},{:.12}\n", inclination(md), azimuth(md));
    }
    let path = scratch_dir("surge-convergence").join("turning.csv");
    std::fs::write(&path, text).unwrap();
    path
}

/// The paper's well, string, friction and mud (Bingham, open end, pumps off), the bit at
/// 2600 m of 2700 m, a casing shoe in the build at 1200 m.
fn papers_well() -> ModelConfig {
    let mut c = ModelConfig::default();
    c.friction.model = FrictionModel::ElasticKarnopp;
    c.friction.initial = InitialFriction::SlackOff;
    c.friction.shoe_depth = 1200.0;
    c.string.bit_depth = 2600.0;
    c
}

/// The 3-D well with collars, HWDP and drill pipe, a Herschel-Bulkley mud from Fann
/// readings 60/40/8/6, cased (μ 0.2) to the shoe at 1800 m, open hole (μ 0.3) below, the
/// bit at 2900 m of 3000 m.
fn turning_well(survey: PathBuf) -> ModelConfig {
    let mut c = papers_well();
    c.well = WellConfig {
        survey_file: Some(survey),
        ..WellConfig::default()
    };
    c.string.sections = bottom_hole_assembly();
    c.string.bit_depth = 2900.0;
    c.friction.shoe_depth = 1800.0;
    c.fluid.fann_600 = 60.0;
    c.fluid.fann_300 = 40.0;
    c.fluid.fann_6 = 8.0;
    c.fluid.fann_3 = 6.0;
    c
}

/// The means over the steady part of a trip in: surge at the bit [Pa], ECD at the bit and
/// the shoe [kg/m³], and the surge's last value and its spread (max − min) there [Pa].
#[derive(Debug, Clone, Copy)]
struct Steady {
    surge: f64,
    ecd_bit: f64,
    ecd_shoe: f64,
    last: f64,
    spread: f64,
}

/// Trips `c` in at [`SPEED_M_S`] with segments `ds` [m] and time step `dt` [s].
fn trip_in(c: &ModelConfig, ds: f64, dt: f64) -> Steady {
    let mut c = c.clone();
    c.numerics.segment_length = ds;
    c.numerics.max_time_step = dt;
    c.numerics.automatic_time_step = false;
    let mut sim = build(&c, 0.0);
    assert_eq!(sim.time_step(), dt, "Δt {dt} within the mesh's limit");
    let hook = smooth_motion(SPEED_M_S, RAMP_S);
    let (mut sum, mut count) = ([0.0; 3], 0);
    let (mut lo, mut hi, mut last) = (f64::INFINITY, f64::NEG_INFINITY, 0.0);
    common::run(&mut sim, TRIP_S, H_S, 0.0, hook, |s: &Simulation| {
        let o = s.outputs();
        assert!(
            o.surge_pressure.is_finite() && o.ecd_bit.is_finite() && o.ecd_shoe.is_finite(),
            "{o:?}"
        );
        if o.time >= STEADY_FROM_S - 1e-9 {
            for (acc, x) in sum
                .iter_mut()
                .zip([o.surge_pressure, o.ecd_bit, o.ecd_shoe])
            {
                *acc += x;
            }
            count += 1;
            (lo, hi, last) = (
                lo.min(o.surge_pressure),
                hi.max(o.surge_pressure),
                o.surge_pressure,
            );
        }
    });
    let n = count as f64;
    Steady {
        surge: sum[0] / n,
        ecd_bit: sum[1] / n,
        ecd_shoe: sum[2] / n,
        last,
        spread: hi - lo,
    }
}

/// Runs the halvings of Δs (at the finest Δt) and of Δt (at Δs 9 m) and checks that the
/// steady surge moves by less than 0.5 % and the ECDs by less than 0.1 kg/m³ per halving.
///
/// Tolerances, set before the runs: in a steady trip every segment moves at the hook's
/// speed, so the steady surge Σ G(v) Δs does not depend on Δs or Δt at all; what moves it
/// is the ringing the start leaves (mean-free over the 10 s window but for its decay and
/// the rheology's nonlinearity) and, in the ECDs, the TVD of the nodes summed as Σ Δs cos φ
/// (the chord's error (Δs/R)²/24 of the curved sections' TVD, about 0.01 kg/m³ here).
fn converges(name: &str, c: &ModelConfig) {
    let dt = 2e-4;
    let by_ds: Vec<(f64, Steady)> = [9.0, 4.5, 2.25]
        .into_iter()
        .map(|ds| (ds, trip_in(c, ds, dt / 2.0)))
        .collect();
    let by_dt: Vec<(f64, Steady)> = [dt, dt / 2.0, dt / 4.0]
        .into_iter()
        .map(|dt| (dt, trip_in(c, 9.0, dt)))
        .collect();
    for (what, runs) in [("Δs [m]", &by_ds), ("Δt [s]", &by_dt)] {
        for (x, r) in runs.iter() {
            eprintln!(
                "{name}: {what} {x}: surge {:.4} bar (last {:.4}, spread {:.4}), ECD bit {:.3}, shoe {:.3} kg/m³",
                r.surge / 1e5,
                r.last / 1e5,
                r.spread / 1e5,
                r.ecd_bit,
                r.ecd_shoe
            );
        }
        for pair in runs.windows(2) {
            let ((x0, a), (x1, b)) = (pair[0], pair[1]);
            let moved = b.surge / a.surge - 1.0;
            eprintln!(
                "{name}: {what} {x0} -> {x1}: surge moves {:+.4} %, ECD bit {:+.4}, shoe {:+.4} kg/m³",
                100.0 * moved,
                b.ecd_bit - a.ecd_bit,
                b.ecd_shoe - a.ecd_shoe
            );
            assert!(
                a.surge > 0.0 && moved.abs() < 5e-3,
                "{name}: {what} {x0} -> {x1}: {a:?} {b:?}"
            );
            assert!((b.ecd_bit - a.ecd_bit).abs() < 0.1, "{name}: {a:?} {b:?}");
            assert!((b.ecd_shoe - a.ecd_shoe).abs() < 0.1, "{name}: {a:?} {b:?}");
        }
    }
}

#[test]
fn surge_and_ecd_of_a_steady_trip_in_the_papers_well_converge() {
    converges("paper's well", &papers_well());
}

#[test]
fn surge_and_ecd_of_a_steady_trip_in_a_turning_well_with_a_bha_converge() {
    converges("3-D well, BHA", &turning_well(turning_survey()));
}

/// The sections of a 2700 m string from the bit up: (OD, ID [m], length [m]).
fn lengths(sections: &[Section], depth: f64) -> Vec<(f64, f64, f64)> {
    let below: f64 = sections.iter().filter_map(|s| s.length).sum();
    sections
        .iter()
        .map(|s| (s.od, s.id, s.length.unwrap_or(depth - below)))
        .collect()
}

#[test]
fn closed_end_surge_of_three_sections_is_the_sum_of_their_exact_annulus_losses() {
    // Independent result: the exact laminar Newtonian annulus (pipe wall moving) of each
    // section, its ODE integrated by finite differences, times the section's length; a
    // float valve, so each section's annulus carries v A_o of its own OD. Within 3 %: the
    // model's slot formula is 0.46 % off the exact annulus for the drill pipe (tests/surge.rs)
    // and closer for the collars' narrower gap.
    let (depth, hole, mu, v) = (2700.0, 8.5 * INCH_M, 0.030, 0.5);
    let sections = bottom_hole_assembly();
    let mut c = rigid_vertical(sections.clone(), depth, hole, mu, 0.0);
    c.fluid.float_valve = true;
    let ours = surge_at_speed(&mut build(&c, 0.0), v);
    let exact: f64 = lengths(&sections, depth)
        .into_iter()
        .map(|(od, _, l)| {
            l * exact_annulus_gradient(0.5 * od, 0.5 * hole, mu, v, v * FRAC_PI_4 * od * od)
        })
        .sum();
    eprintln!(
        "three sections, closed end: ours {:.4} bar, exact annulus per section {:.4} bar ({:+.2} %)",
        ours / 1e5,
        exact / 1e5,
        100.0 * (ours / exact - 1.0)
    );
    assert!((ours / exact - 1.0).abs() < 0.03, "{ours} vs {exact}");
}

#[test]
fn open_end_surge_of_three_sections_splits_as_worked_by_hand() {
    // Independent result, pumps off, open end: the same relative flux q rises in every
    // section's bore (a rigid pipe), Hagen-Poiseuille 128 μ q/(π D⁴) in each, and the
    // annulus of each section carries v A_o − q by the exact annulus solution; q makes the
    // two drops from the bit to the surface equal. Both drops are linear in q, so two
    // evaluations give it. Within 3 % (the slot formula's error, as above). 100 mPa·s keeps
    // every bore laminar (checked below): at 30 mPa·s the collars' and the HWDP's bores
    // carry q at Re 2800-3000, in API RP 13D's transition (2100-2900 for n = 1), where the
    // model's gradient is rightly above Hagen-Poiseuille's (+7.7 % on the surge).
    let (depth, hole, mu, v) = (2700.0, 8.5 * INCH_M, 0.100, 0.5);
    let sections = bottom_hole_assembly();
    let c = rigid_vertical(sections.clone(), depth, hole, mu, 0.0);
    assert!(!c.fluid.float_valve);
    let ours = surge_at_speed(&mut build(&c, 0.0), v);
    let parts = lengths(&sections, depth);
    let annulus = |q: f64| -> f64 {
        parts
            .iter()
            .map(|&(od, _, l)| {
                l * exact_annulus_gradient(0.5 * od, 0.5 * hole, mu, v, v * FRAC_PI_4 * od * od - q)
            })
            .sum()
    };
    let bore = |q: f64| -> f64 {
        parts
            .iter()
            .map(|&(_, id, l)| l * 128.0 * mu * q / (PI * id.powi(4)))
            .sum()
    };
    let q1 = 1e-3;
    let (f0, f1) = (annulus(0.0) - bore(0.0), annulus(q1) - bore(q1));
    let q = -f0 * q1 / (f1 - f0);
    for &(_, id, _) in &parts {
        let reynolds = 1000.0 * (q / (FRAC_PI_4 * id * id)) * id / mu;
        assert!(reynolds < 2100.0, "bore {id} m: Re {reynolds}");
    }
    let by_hand = annulus(q);
    let closed = annulus(0.0);
    eprintln!(
        "three sections, open end: q = {q:.4e} m³/s up the bore; ours {:.4} bar, by hand {:.4} bar ({:+.2} %), closed end by hand {:.4} bar",
        ours / 1e5,
        by_hand / 1e5,
        100.0 * (ours / by_hand - 1.0),
        closed / 1e5
    );
    assert!(q > 0.0 && by_hand < closed);
    assert!((ours / by_hand - 1.0).abs() < 0.03, "{ours} vs {by_hand}");
}

#[test]
fn bingham_surge_of_three_sections_matches_the_textbook_slot_formula_per_section() {
    // Independent result: the field method of Burkhardt (1961) as Bourgoyne et al. and Guo &
    // Liu teach it, section by section: mud velocity v d_p²/(d_h² − d_p²) plus the clinging
    // 0.45 v (closed end), laminar Bingham slot loss 12 PV v_e/h² + 3 YP/h over the
    // section's own radial gap h = (d_h − d_p)/2 (in field units PV v/(1000 (d_h − d_p)²) +
    // YP/(200 (d_h − d_p)) psi/ft). The paper's mud (PV 20 mPa·s, YP 3 Pa). Within 5 %:
    // the exact solution's clinging (K_w/A_a, 0.41 for 5 in in 8½ in) is a little below
    // Burkhardt's 0.45, a few % of the viscous term.
    let (depth, hole, pv, yp, v) = (2700.0, 8.5 * INCH_M, 0.020, 3.0, 0.5);
    let sections = bottom_hole_assembly();
    let mut c = rigid_vertical(sections.clone(), depth, hole, pv, yp);
    c.fluid.float_valve = true;
    let mut sim = build(&c, 0.0);
    let ours = surge_at_speed(&mut sim, v);
    let textbook: f64 = lengths(&sections, depth)
        .into_iter()
        .map(|(od, _, l)| {
            let gap = 0.5 * (hole - od);
            let ve = v * (od * od / (hole * hole - od * od) + 0.45);
            l * (12.0 * pv * ve / (gap * gap) + 3.0 * yp / gap)
        })
        .sum();
    let ecd = sim.outputs().ecd_bit;
    eprintln!(
        "three sections, Bingham: ours {:.4} bar, textbook {:.4} bar ({:+.2} %); ECD at the bit {ecd:.3} kg/m³",
        ours / 1e5,
        textbook / 1e5,
        100.0 * (ours / textbook - 1.0)
    );
    assert!((ours / textbook - 1.0).abs() < 0.05, "{ours} vs {textbook}");
    let expected = 1000.0 + ours / (GRAVITY_M_S2 * depth);
    assert!(
        (ecd - expected).abs() < 1e-9 * expected,
        "{ecd} vs {expected}"
    );
}
