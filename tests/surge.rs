//! Surge and swab (issue 21, SPEC §11) against independent results: the exact laminar
//! Newtonian flow of a concentric annulus with a moving inner wall (its ODE integrated
//! here by finite differences), a published Bingham surge example, a power-law one, the
//! open-end split worked by hand, and the lag of the bit's surge behind the hook's by the
//! axial wave's travel time.
#![allow(clippy::field_reassign_with_default)]

mod common;

use std::f64::consts::{FRAC_PI_4, PI};

use common::{build, exact_annulus_gradient, frictionless, surge_at_speed, vertical};
use dynamic_torque_drag::rheology::{HerschelBulkley, PA_PER_FANN_DIAL};
use dynamic_torque_drag::{FrictionModel, ModelConfig};
use model_kit::units::{GRAVITY_M_S2, INCH_M, PA_PER_PSI};

const FT_M: f64 = 0.3048;
/// Pounds per gallon in kg/m³.
const PPG: f64 = 119.826_427;
/// lbf/100 ft² in Pa.
const LBF_100FT2: f64 = 0.478_802_589_8;

/// A rigid, frictionless, uniform string of OD `od` and ID `id` [m] in a vertical hole of
/// diameter `hole` and depth `length`, in a mud of density `rho`, PV `pv`, YP `yp`.
fn rigid_string(
    length: f64,
    od: f64,
    id: f64,
    hole: f64,
    rho: f64,
    pv: f64,
    yp: f64,
) -> ModelConfig {
    let mut c = frictionless(vertical(length));
    c.friction.model = FrictionModel::Rigid;
    let pipe = &mut c.string.sections[0];
    pipe.od = od;
    pipe.id = id;
    pipe.linear_mass = 7850.0 * FRAC_PI_4 * (od * od - id * id);
    c.fluid.hole_diameter = hole;
    c.fluid.mud_density = rho;
    c.fluid.plastic_viscosity = pv;
    c.fluid.yield_point = yp;
    c
}

#[test]
fn exact_annulus_solution_integrated_here_gives_the_spec_numbers() {
    // SPEC §11: 5 in in 8½ in, 30 mPa·s, 0.5 m/s closed end: G ≈ 85 Pa/m.
    let (rp, rh) = (2.5 * INCH_M, 4.25 * INCH_M);
    let g = exact_annulus_gradient(rp, rh, 0.030, 0.5, 0.5 * PI * rp * rp);
    assert!((g - 85.5).abs() < 0.5, "{g} Pa/m");
}

#[test]
fn newtonian_closed_end_surge_matches_the_exact_annulus_solution_within_3_percent() {
    // 5 in pipe in an 8½ in vertical hole 2700 m deep, 30 mPa·s, 1000 kg/m³ (Re ≈ 930,
    // laminar), float valve, running in at 0.5 m/s: about 2.3 bar (SPEC §11).
    let (od, hole, length, v) = (5.0 * INCH_M, 8.5 * INCH_M, 2700.0, 0.5);
    let mut c = rigid_string(length, od, 4.276 * INCH_M, hole, 1000.0, 0.030, 0.0);
    c.fluid.float_valve = true;
    let mut sim = build(&c, 0.0);
    let ours = surge_at_speed(&mut sim, v);
    let exact =
        length * exact_annulus_gradient(0.5 * od, 0.5 * hole, 0.030, v, v * FRAC_PI_4 * od * od);
    eprintln!(
        "surge: ours {:.4} bar, exact {:.4} bar",
        ours / 1e5,
        exact / 1e5
    );
    assert!((ours / exact - 1.0).abs() < 0.03, "{ours} vs {exact}");
    assert!((exact / 1e5 - 2.3).abs() < 0.05, "{exact}");
    // Pulling out swabs by as much, and the bottom-hole pressure carries it.
    let swab = surge_at_speed(&mut sim, -v);
    assert!((swab + ours).abs() < 1e-9 * ours, "{swab} vs {ours}");
    let o = sim.outputs();
    let static_bhp = 1000.0 * GRAVITY_M_S2 * length;
    assert!((o.bottom_hole_pressure - (static_bhp + swab)).abs() < 1e-6 * static_bhp);
    assert!((o.ecd_bit - 1000.0 * (1.0 + swab / static_bhp)).abs() < 1e-6);
}

#[test]
fn bingham_casing_surge_matches_guo_and_liu_example_2_8_within_5_percent() {
    // Guo & Liu, Applied Drilling Circulation Systems (2011), Illustrative Example 2.8:
    // 10¾ in casing, closed (float shoe), run at 110 ft/min into a 14¾ in hole at 6400 ft
    // TVD, 15.5 ppg, PV 37 cP, YP 6 lbf/100 ft², laminar. Their method: mud velocity
    // v_m = v_p d_p²/(d_h² − d_p²) = 2.08 ft/s, effective velocity v_e = v_m + κ v_p with
    // Burkhardt's clinging κ = 0.45, Bingham slot loss
    // Δp = [PV v_e / (1000 (d_h − d_p)²) + YP / (200 (d_h − d_p))] L (psi, ft, in, cP).
    // The book prints v_e = 2.08 − 0.45 × 110/60 = 1.25 ft/s and Δp = 67 psi: it subtracts
    // the clinging its own Eq. 2.80 adds for a pipe moving down (v_p < 0 in v_m − κ v_p);
    // with the sign as the equation has it v_e = 2.905 ft/s and Δp = 91.0 psi.
    let (dp, dh): (f64, f64) = (10.75, 14.75);
    let vp = 110.0 / 60.0;
    let vm = vp * dp * dp / (dh * dh - dp * dp);
    let ve = vm + 0.45 * vp;
    let depth_ft = 6400.0;
    let book =
        (37.0 * ve / (1000.0 * (dh - dp) * (dh - dp)) + 6.0 / (200.0 * (dh - dp))) * depth_ft;
    assert!((book - 91.0).abs() < 0.2, "{book} psi");
    let mut c = rigid_string(
        depth_ft * FT_M,
        dp * INCH_M,
        9.95 * INCH_M,
        dh * INCH_M,
        15.5 * PPG,
        0.037,
        6.0 * LBF_100FT2,
    );
    c.fluid.float_valve = true;
    let mut sim = build(&c, 0.0);
    let ours = surge_at_speed(&mut sim, vp * FT_M) / PA_PER_PSI;
    eprintln!("surge: ours {ours:.2} psi, Guo & Liu (sign corrected) {book:.2} psi");
    assert!((ours / book - 1.0).abs() < 0.05, "{ours} vs {book} psi");
    // Their EMW check: 15.5 + Δp/(0.052 × 6400) ≈ 15.77 ppg, below the 15.8 ppg fracture.
    let emw = sim.outputs().ecd_bit / PPG;
    assert!(
        (emw - (15.5 + book / (0.052 * depth_ft))).abs() < 0.02,
        "{emw} ppg"
    );
}

#[test]
fn power_law_surge_matches_lapeyrouse_example_1_within_5_percent() {
    // Lapeyrouse, Formulas and Calculations for Drilling, Production and Workover (2nd ed.,
    // 2002), ch. 5 surge and swab, Example 1 (plugged pipe): 14 300 ft of 4½ in drill pipe
    // in a 7⅞ in hole, 15.0 ppg, R600 140, R300 80 (n = 0.8069, K = 0.522), run at an
    // average 270 ft/min, maximum 1.5 × that; mud velocity (0.45 + d_p²/(d_h² − d_p²)) v_p;
    // Ps = [2.4 v_m (2n + 1) / ((d_h − d_p) 3n)]ⁿ K L / (300 (d_h − d_p)) = 716 psi. Their K
    // takes a dial unit for 1 lbf/100 ft², API RP 13D (2010, ours) 1.066 lbf/100 ft²; to
    // compare like for like, give ours readings / 1.066. The collars (700 ft) are not in
    // their figure and not in this string.
    let pl = HerschelBulkley::from_fann(140.0 / 1.066, 80.0 / 1.066, 0.0, 0.0).unwrap();
    assert!((pl.flow_index - 0.8069).abs() < 1e-3, "{}", pl.flow_index);
    let k_dial = pl.consistency / LBF_100FT2;
    assert!((k_dial - 0.522).abs() < 0.003, "{k_dial}");
    let (dp, dh) = (4.5, 7.875);
    let length_ft = 14_300.0;
    let mut c = rigid_string(
        length_ft * FT_M,
        dp * INCH_M,
        3.82 * INCH_M,
        dh * INCH_M,
        15.0 * PPG,
        0.02,
        0.0,
    );
    c.fluid.float_valve = true;
    c.fluid.fann_600 = 140.0 / 1.066;
    c.fluid.fann_300 = 80.0 / 1.066;
    let mut sim = build(&c, 0.0);
    let ours = surge_at_speed(&mut sim, 1.5 * 270.0 / 60.0 * FT_M) / PA_PER_PSI;
    eprintln!("surge: ours {ours:.1} psi, Lapeyrouse 716 psi");
    assert!((ours / 716.0 - 1.0).abs() < 0.05, "{ours} psi");
}

#[test]
fn fann_readings_give_the_api_13d_herschel_bulkley_parameters() {
    // A mud report's readings 600/300/6/3 = 60/40/8/6: τ_y = 1.066 (2·6 − 8) = 4.264
    // lbf/100 ft², n = log₂(56/36) = 0.6374, K = 1.066 · 36 / 511ⁿ lbf·sⁿ/100 ft².
    let hb = HerschelBulkley::from_fann(60.0, 40.0, 8.0, 6.0).unwrap();
    assert!((hb.yield_stress - 4.0 * PA_PER_FANN_DIAL).abs() < 1e-12);
    let n = (56.0f64 / 36.0).log2();
    assert!((hb.flow_index - n).abs() < 1e-12 && (n - 0.6374).abs() < 1e-4);
    assert!((hb.consistency - PA_PER_FANN_DIAL * 36.0 / 511f64.powf(n)).abs() < 1e-12);
    for (r600, r300, r6, r3) in [
        (40.0, 40.0, 8.0, 6.0),
        (60.0, 40.0, 8.0, 2.0),
        (60.0, 40.0, 2.0, 6.0),
    ] {
        let e = HerschelBulkley::from_fann(r600, r300, r6, r3)
            .unwrap_err()
            .to_string();
        assert!(e.contains("fann_"), "{e}");
    }
}

#[test]
fn open_end_split_gives_bore_and_annulus_the_same_drop_as_worked_by_hand() {
    // Newtonian mud (30 mPa·s, laminar everywhere), open-ended 5 in × 4.276 in pipe in an
    // 8½ in hole 2700 m deep, pumps off, running in at 0.5 m/s. By hand, with the API RP
    // 13D laminar gradients of a Newtonian fluid:
    //   annulus  G_a = 48 μ (Q_a + v K_w) / (A_a D_h²), D_h = hole − OD,
    //   bore     G_b = 32 μ q / (A_i D_i²) (q up the bore relative to the pipe),
    //   Q_a = v A_o − q and G_a = G_b, so q = v (A_o + K_w) c_a / (c_a + c_b) with
    //   c_a = 48 / (A_a D_h²), c_b = 32 / (A_i D_i²).
    // Numbers: A_o = 12.668e-3, A_i = 9.265e-3, A_a = 23.942e-3 m², K_w = 9.892e-3 m²,
    // c_a = 2.5368e5, c_b = 2.9280e5 m⁻⁴, q = 5.2362e-3 m³/s (46 % of v(A_o + K_w)), and
    // the surge 2700 G_b = 1.2419 bar, 54 % of the closed end's 2.318 bar.
    let (od, id, hole, length, v, mu) = (
        5.0 * INCH_M,
        4.276 * INCH_M,
        8.5 * INCH_M,
        2700.0,
        0.5,
        0.030,
    );
    let (rp, rh) = (0.5 * od, 0.5 * hole);
    let a_o = FRAC_PI_4 * od * od;
    let a_i = FRAC_PI_4 * id * id;
    let a_a = FRAC_PI_4 * hole * hole - a_o;
    let k_w = PI * (rh * rh - rp * rp) / (2.0 * (rh / rp).ln()) - PI * rp * rp;
    let c_a = 48.0 / (a_a * (hole - od).powi(2));
    let c_b = 32.0 / (a_i * id * id);
    let q = v * (a_o + k_w) * c_a / (c_a + c_b);
    let by_hand = length * mu * c_b * q;
    assert!((by_hand / 1e5 - 1.2419).abs() < 5e-4, "{by_hand}");
    let c = rigid_string(length, od, id, hole, 1000.0, mu, 0.0);
    assert!(!c.fluid.float_valve, "open end is the default");
    let mut sim = build(&c, 0.0);
    let ours = surge_at_speed(&mut sim, v);
    eprintln!(
        "open end: ours {:.5} bar, by hand {:.5} bar",
        ours / 1e5,
        by_hand / 1e5
    );
    assert!((ours / by_hand - 1.0).abs() < 1e-6, "{ours} vs {by_hand}");
    // With the pumps on, the pump fixes the bore's flow: all displaced mud goes up the
    // annulus, as with a float valve.
    let mut pumped = c.clone();
    pumped.fluid.pump_rate = 0.01;
    let mut closed = pumped.clone();
    closed.fluid.float_valve = true;
    let (mut a, mut b) = (build(&pumped, 0.0), build(&closed, 0.0));
    assert_eq!(surge_at_speed(&mut a, v), surge_at_speed(&mut b, v));
}

#[test]
fn the_bits_surge_lags_the_hooks_by_the_axial_wave_travel_time() {
    // An elastic, frictionless string 2000 m long in a vertical hole, Newtonian mud, float
    // valve; the hook starts down at 0.5 m/s at t = 0. Each segment's surge is its own
    // velocity's: the top segment's starts at once, the bottom one's when the wave arrives,
    // L / c later (c = sqrt(E A / m), 5 in pipe). No mud drag, so the front stays sharp.
    let length = 2000.0;
    let mut c = frictionless(vertical(length));
    c.friction.model = FrictionModel::ElasticKarnopp;
    c.fluid.plastic_viscosity = 0.030;
    c.fluid.yield_point = 0.0;
    c.fluid.float_valve = true;
    c.fluid.mud_damping_scale = 0.0;
    let pipe = &c.string.sections[0];
    let wave_speed = (pipe.young_modulus * pipe.steel_area() / pipe.linear_mass).sqrt();
    let travel = length / wave_speed;
    let mut sim = build(&c, 0.0);
    let n = sim.mesh().segments();
    let h = 1e-3;
    let (mut top_start, mut bit_start) = (None, None);
    let steady = {
        // The bottom segment's steady surge increment at 0.5 m/s, from a rigid reference run.
        let mut rigid = c.clone();
        rigid.friction.model = FrictionModel::Rigid;
        let mut r = build(&rigid, 0.0);
        surge_at_speed(&mut r, 0.5);
        let p = r.profile().surge_pressure;
        p[n] - p[n - 1]
    };
    common::run(
        &mut sim,
        2.0 * travel,
        h,
        0.0,
        |t| 0.5 * t,
        |s| {
            let p = s.profile().surge_pressure;
            let t = s.outputs().time;
            if top_start.is_none() && p[1] - p[0] > 0.5 * steady {
                top_start = Some(t);
            }
            if bit_start.is_none() && p[n] - p[n - 1] > 0.5 * steady {
                bit_start = Some(t);
            }
        },
    );
    let (top, bit) = (
        top_start.expect("top surges"),
        bit_start.expect("bit surges"),
    );
    eprintln!("surge starts: top {top:.4} s, bit {bit:.4} s, L/c = {travel:.4} s");
    assert!(top < 0.02 * travel, "{top}");
    assert!(
        ((bit - top) / travel - 1.0).abs() < 0.02,
        "lag {} vs {travel}",
        bit - top
    );
}

#[test]
fn no_motion_no_surge_and_air_has_none() {
    let c = rigid_string(
        2000.0,
        5.0 * INCH_M,
        4.276 * INCH_M,
        8.5 * INCH_M,
        1100.0,
        0.02,
        3.0,
    );
    let mut sim = build(&c, 0.0);
    assert_eq!(surge_at_speed(&mut sim, 0.0), 0.0);
    assert!((sim.outputs().ecd_bit - 1100.0).abs() < 1e-9);
    assert_eq!(sim.outputs().ecd_shoe, 0.0, "no shoe");
    let mut air = c.clone();
    air.fluid.enabled = false;
    let mut sim = build(&air, 0.0);
    assert_eq!(surge_at_speed(&mut sim, 0.5), 0.0);
    assert_eq!(sim.outputs().ecd_bit, 0.0);
}

#[test]
fn ecd_at_the_shoe_reads_the_annulus_there() {
    // Closed end, Newtonian, vertical: the surge grows linearly with depth, so at a shoe
    // at 1000 m of 2700 the ECD is ρ + (surge × 1000/2700) / (g × 1000), the bit's.
    let mut c = rigid_string(
        2700.0,
        5.0 * INCH_M,
        4.276 * INCH_M,
        8.5 * INCH_M,
        1000.0,
        0.030,
        0.0,
    );
    c.fluid.float_valve = true;
    c.friction.shoe_depth = 1000.0;
    let mut sim = build(&c, 0.0);
    let surge = surge_at_speed(&mut sim, 0.5);
    let expected = 1000.0 + surge * (1000.0 / 2700.0) / (GRAVITY_M_S2 * 1000.0);
    let o = sim.outputs();
    assert!(
        (o.ecd_shoe - expected).abs() < 1e-6 * expected,
        "{} vs {expected}",
        o.ecd_shoe
    );
    assert!((o.ecd_bit - o.ecd_shoe).abs() < 1e-6 * expected && o.ecd_bit > 1000.5);
    // A shoe below the bit (the bit inside the casing) reads the bit's pressure plus the
    // still mud's head below it: ρ + surge / (g × 2800).
    let mut deep = c.clone();
    deep.well.total_depth = 3000.0;
    deep.well.kop_depth = 3000.0;
    deep.string.bit_depth = 2700.0;
    deep.friction.shoe_depth = 2800.0;
    let mut sim = build(&deep, 0.0);
    let surge = surge_at_speed(&mut sim, 0.5);
    let expected = 1000.0 + surge / (GRAVITY_M_S2 * 2800.0);
    let shoe = sim.outputs().ecd_shoe;
    assert!(
        (shoe - expected).abs() < 1e-6 * expected,
        "{shoe} vs {expected}"
    );
}

#[test]
fn yield_stress_fades_below_the_lowest_fann_shear_rate() {
    use dynamic_torque_drag::rheology::{Conduit, FANN_3_SHEAR_RATE};
    // The paper's mud in a 5 in × 8½ in annulus (D = 0.0889 m): the slot formula without
    // regularization is 4/D (1.5 YP + PV 12 v/D); at 0.5 m/s (γ̇_w = 67 1/s) the fade
    // 1 − exp(−γ̇_w/5.11) is 1 − 2e-6, at 1 mm/s (γ̇_w = 0.13 1/s) it is 0.026.
    let mud = HerschelBulkley::bingham(0.020, 3.0);
    let d = 3.5 * INCH_M;
    let plain = |v: f64| 4.0 / d * (1.5 * 3.0 + 0.020 * 12.0 * v / d);
    let (fast, _) = mud.gradient(Conduit::Annulus, 0.5, d, 1100.0);
    assert!(
        (fast / plain(0.5) - 1.0).abs() < 1e-5,
        "{fast} vs {}",
        plain(0.5)
    );
    let v = 1e-3;
    let fade = 1.0 - (-12.0 * v / d / FANN_3_SHEAR_RATE).exp();
    let (slow, _) = mud.gradient(Conduit::Annulus, -v, d, 1100.0);
    let expected = -4.0 / d * (1.5 * 3.0 * fade + 0.020 * 12.0 * v / d);
    assert!(
        (slow / expected - 1.0).abs() < 1e-9 && fade < 0.03,
        "{slow} vs {expected}"
    );
    assert_eq!(mud.gradient(Conduit::Annulus, 0.0, d, 1100.0).0, 0.0);
    // A subnormal speed has a gradient below that of a slow flow, not a NaN, in every
    // rheology.
    let power_law = HerschelBulkley::from_fann(60.0, 40.0, 0.0, 0.0).unwrap();
    for mud in [mud, power_law] {
        for conduit in [Conduit::Annulus, Conduit::Pipe] {
            let slow = mud.gradient(conduit, 1e-3, d, 1100.0).0;
            for v in [1e-310, -5e-324] {
                let (g, re) = mud.gradient(conduit, v, d, 1100.0);
                assert!(g.abs() < slow && re.is_finite(), "{v:e}: {g:e}, {re:e}");
            }
        }
    }
}

#[test]
fn a_solid_string_sends_all_displaced_mud_up_the_annulus() {
    // pipe_id 0 (no bore, found by the FMI call fuzzer: the open-end split divided by the
    // bore's zero area): the surge of the same string with a float valve.
    let surge = |float_valve: bool| {
        let mut config = rigid_string(2700.0, 0.127, 0.0, 0.2159, 1100.0, 0.030, 0.0);
        config.fluid.float_valve = float_valve;
        surge_at_speed(&mut build(&config, 0.0), 0.5)
    };
    let (open, closed) = (surge(false), surge(true));
    assert!(open.is_finite() && open > 0.0, "{open}");
    assert_eq!(open, closed);
}
