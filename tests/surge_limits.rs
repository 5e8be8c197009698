//! Surge and swab (issue 21) at the edges of its parameters: a yield stress of zero is the
//! Newtonian fluid, a flow index outside the range the API RP 13D friction factors are fitted
//! to is refused, every accepted mud gives a finite gradient of the flow's sign at any
//! speed, an open end whose bore all but closes tends to the closed end, and a narrow
//! annulus or a fast trip gives a finite surge, never a NaN.
#![allow(clippy::field_reassign_with_default)]

mod common;

use common::{build, rigid_vertical, surge_at_speed};
use dynamic_torque_drag::drillstring::Section;
use dynamic_torque_drag::rheology::{Conduit, FLOW_INDEX_RANGE, HerschelBulkley, PA_PER_FANN_DIAL};
use model_kit::units::INCH_M;

/// Wall shear rate of the Fann 35 at 300 rpm [1/s].
const FANN_300_SHEAR_RATE: f64 = 511.0;

/// The paper's 5 in drill pipe with ID `id` [m] (its mass the steel's).
fn pipe(id: f64) -> Section {
    let mut s = Section::paper_drill_pipe();
    s.id = id;
    s.linear_mass = 7850.0 * s.steel_area();
    s
}

#[test]
fn a_yield_stress_of_zero_is_the_newtonian_limit() {
    // Independent result: with τ_y = 0 and n = 1 every rheology is the Newtonian fluid.
    // Fann readings 2x/x/0/0 give n = log₂ 2 = 1 and μ = 1.066 lbf/100 ft² × x / 511 1/s, the
    // Bingham plastic of that PV and YP 0, so the surge is the same to rounding; and a
    // Bingham yield point falling to 0 takes the surge continuously to the Newtonian one (the
    // yield term is 3 YP/h per length: linear in YP).
    let x = 20.0;
    let mu = PA_PER_FANN_DIAL * x / FANN_300_SHEAR_RATE;
    let hb = HerschelBulkley::from_fann(2.0 * x, x, 0.0, 0.0).unwrap();
    assert_eq!(hb.flow_index, 1.0);
    assert_eq!(hb.yield_stress, 0.0);
    assert!((hb.consistency / mu - 1.0).abs() < 1e-15);
    let surge = |fann: bool, yp: f64, float_valve: bool| {
        let mut c = rigid_vertical(vec![pipe(4.276 * INCH_M)], 2700.0, 8.5 * INCH_M, mu, yp);
        c.fluid.float_valve = float_valve;
        if fann {
            (c.fluid.fann_600, c.fluid.fann_300) = (2.0 * x, x);
        }
        surge_at_speed(&mut build(&c, 0.0), 0.5)
    };
    for float_valve in [true, false] {
        let newtonian = surge(false, 0.0, float_valve);
        let fann = surge(true, 0.0, float_valve);
        eprintln!(
            "float valve {float_valve}: Bingham YP 0 {newtonian:.6} Pa, Fann 2x/x/0/0 {fann:.6} Pa"
        );
        assert!(newtonian > 0.0 && (fann / newtonian - 1.0).abs() < 1e-12);
        let mut previous = f64::INFINITY;
        for yp in [1.0, 1e-2, 1e-4, 1e-6] {
            let s = surge(false, yp, float_valve);
            let excess = s - newtonian;
            assert!(
                excess > 0.0 && excess < previous,
                "YP {yp}: {s} vs {newtonian}"
            );
            // About 3 YP/h over the length (h the radial gap); the open end a little less.
            let slot = 3.0 * yp / (0.5 * 3.5 * INCH_M) * 2700.0;
            assert!(excess < 1.05 * slot, "YP {yp}: {excess} Pa, slot {slot} Pa");
            previous = excess;
        }
        assert!(previous < 1e-5 * newtonian);
    }
}

#[test]
fn a_flow_index_outside_the_api_correlations_is_refused_naming_it() {
    // R600 barely above R300 (n → 0: the turbulent a = (log n + 3.93)/50 is negative below
    // n = 1.2e-4, and from n ≈ 0.2 down the turbulent f falls so far below the laminar 16/Re
    // that the gradient drops by a third and more across the transition), and R600 far
    // above 2 R300 (a dilatant fluid, n up to 38 within the dial's range; no mud).
    for (r600, r300, r6, r3) in [
        (40.0, 39.9999, 0.0, 0.0),
        (40.0, 39.0, 0.0, 0.0),
        (20.0, 19.0, 10.0, 8.0),
        (5.0, 1.0, 0.0, 0.0),
        (300.0, 1e-9, 0.0, 0.0),
    ] {
        let e = HerschelBulkley::from_fann(r600, r300, r6, r3)
            .unwrap_err()
            .to_string();
        assert!(e.contains("fann_600") && e.contains("flow index"), "{e}");
        println!("{r600}/{r300}/{r6}/{r3}: {e}");
        let mut c = rigid_vertical(vec![pipe(4.276 * INCH_M)], 1000.0, 8.5 * INCH_M, 0.02, 3.0);
        (
            c.fluid.fann_600,
            c.fluid.fann_300,
            c.fluid.fann_6,
            c.fluid.fann_3,
        ) = (r600, r300, r6, r3);
        let e = c
            .build(std::path::Path::new("."), 0.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("fann_600"), "{e}");
    }
    // The range's ends are accepted: 3/1 (n = 1.58, a brine's rounded readings) and 4/1.
    for (r600, r300) in [(3.0, 1.0), (4.0, 1.0), (40.0, 34.82)] {
        let n = HerschelBulkley::from_fann(r600, r300, 0.0, 0.0)
            .unwrap()
            .flow_index;
        assert!(
            (FLOW_INDEX_RANGE.0..=FLOW_INDEX_RANGE.1).contains(&n),
            "{n}"
        );
    }
}

#[test]
fn every_accepted_mud_gives_a_finite_gradient_of_the_flows_sign_at_any_speed() {
    // Over 1e-4 to 1e2 m/s in a 1 in and a 3½ in gap and a 4 in bore, for n across the
    // accepted range, yield stresses 0 and 10 Pa and consistencies 1e-3 to 10 Pa·sⁿ: finite,
    // of the velocity's sign, rising with the speed for n >= 0.3; below, the API method's
    // own drop across the laminar-turbulent transition (Dodge & Metzner's f at Re_G =
    // 4270 − 1370 n is under the laminar 16/Re_G at 3470 − 1370 n) stays under 15 % of the
    // gradient reached (estimated by hand before the run: 9 % at n = 0.2; found 10.8 %).
    let (lo, hi) = FLOW_INDEX_RANGE;
    let mut worst_drop: f64 = 0.0;
    for n in [lo, 0.25, 0.3, 0.5, 0.8, 1.0, 1.5, hi] {
        for yield_stress in [0.0, 10.0] {
            for consistency in [1e-3, 1e-2, 0.1, 1.0, 10.0] {
                let mud = HerschelBulkley {
                    yield_stress,
                    flow_index: n,
                    consistency,
                };
                for (conduit, d) in [
                    (Conduit::Annulus, 2.0 * INCH_M),
                    (Conduit::Annulus, 3.5 * INCH_M),
                    (Conduit::Pipe, 4.0 * INCH_M),
                ] {
                    let mut peak: f64 = 0.0;
                    for k in 0..=300 {
                        let v = 1e-4 * 10f64.powf(k as f64 / 50.0);
                        let (up, re) = mud.gradient(conduit, v, d, 1100.0);
                        let (down, _) = mud.gradient(conduit, -v, d, 1100.0);
                        assert!(
                            up.is_finite() && re.is_finite() && up > 0.0 && down == -up,
                            "{mud:?} {conduit:?} D {d}: v {v}: {up}, Re {re}"
                        );
                        if n >= 0.3 {
                            assert!(up >= peak, "{mud:?} {conduit:?} D {d}: falls at v {v}");
                        }
                        peak = peak.max(up);
                        worst_drop = worst_drop.max(1.0 - up / peak);
                    }
                }
            }
        }
    }
    eprintln!(
        "largest fall of the gradient below the one reached at a lower speed: {:.1} %",
        100.0 * worst_drop
    );
    assert!(worst_drop < 0.15);
}

#[test]
fn an_open_end_whose_bore_all_but_closes_surges_as_a_closed_one() {
    // Independent result: the bore's resistance grows as 1/D⁴ (Hagen-Poiseuille), so the
    // share of the displaced mud going up a bore of 1 mm is of the order of the annulus's
    // resistance over the bore's, 1e-8: the surge is the closed end's. Down to 1 µm, and with
    // nozzles of the smallest area made, finite and no larger than closed.
    let surge = |id: f64, float_valve: bool, nozzles: f64| {
        let mut c = rigid_vertical(vec![pipe(id)], 2700.0, 8.5 * INCH_M, 0.020, 3.0);
        c.fluid.float_valve = float_valve;
        c.fluid.bit_nozzle_area = nozzles;
        c.fluid.mud_density = 1100.0;
        surge_at_speed(&mut build(&c, 0.0), 0.5)
    };
    let closed = surge(4.276 * INCH_M, true, 0.0);
    let full_bore = surge(4.276 * INCH_M, false, 0.0);
    // The full bore takes part of the flow (the yield stress's share of the annulus's drop
    // does not fall with it: 87 % of the closed end here).
    assert!(full_bore < closed, "{full_bore} vs {closed}");
    for id in [25e-3, 10e-3, 1e-3, 1e-4, 1e-6] {
        for nozzles in [0.0, 2e-5] {
            let open = surge(id, false, nozzles);
            let shut = surge(id, true, nozzles);
            eprintln!(
                "bore {:.0e} m, nozzles {nozzles:e} m²: open {:.5} bar, closed {:.5} bar",
                id,
                open / 1e5,
                shut / 1e5
            );
            assert!(open.is_finite() && open > 0.0 && open <= shut * (1.0 + 1e-12));
            if id <= 1e-3 {
                assert!(
                    (open / shut - 1.0).abs() < 1e-6,
                    "bore {id}: {open} vs {shut}"
                );
            }
        }
    }
}

#[test]
fn a_narrow_annulus_or_a_fast_trip_gives_a_finite_surge() {
    // A 5 in pipe in a hole 2 mm wider (a 1 mm gap) and trips up to 10 m/s, both ends, the
    // paper's mud: finite, rising with the speed, of the motion's sign.
    for hole in [5.0 * INCH_M + 2e-3, 8.5 * INCH_M, 17.5 * INCH_M] {
        for float_valve in [true, false] {
            let mut c = rigid_vertical(vec![pipe(4.276 * INCH_M)], 2700.0, hole, 0.020, 3.0);
            c.fluid.float_valve = float_valve;
            c.fluid.mud_density = 1100.0;
            let mut sim = build(&c, 0.0);
            let mut previous = 0.0;
            for v in [1e-3, 0.1, 1.0, 3.0, 10.0] {
                let surge = surge_at_speed(&mut sim, v);
                let swab = surge_at_speed(&mut sim, -v);
                let o = sim.outputs();
                assert!(
                    surge.is_finite() && surge > previous && (swab + surge).abs() < 1e-9 * surge,
                    "hole {hole}, float valve {float_valve}, {v} m/s: {surge}, {swab}"
                );
                assert!(o.ecd_bit.is_finite() && o.bottom_hole_pressure.is_finite());
                previous = surge;
            }
            eprintln!(
                "hole {:.4} m, float valve {float_valve}: surge at 10 m/s {:.1} bar",
                hole,
                previous / 1e5
            );
        }
    }
}
