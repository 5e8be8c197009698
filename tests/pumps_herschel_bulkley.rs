//! The pumps' friction losses of a Herschel-Bulkley mud (issue 21): with Fann readings the
//! circulation (standpipe pressure, annular pressure, ECD) follows the same API RP 13D
//! rheology as the surge, not the Bingham plastic of `plastic_viscosity` and `yield_point`.

mod common;

use common::{build, vertical};
use model_kit::units::{GRAVITY_M_S2, INCH_M, PA_PER_PSI};

/// The Fann 35 readings at 600, 300, 6 and 3 rpm of the mud (a water-based mud report).
const FANN: [f64; 4] = [60.0, 40.0, 8.0, 6.0];
/// Pump rate [m³/s] (475 gpm).
const PUMP_M3_S: f64 = 0.03;
/// One US gallon per minute [m³/s].
const GPM_M3_S: f64 = 3.785_411_784e-3 / 60.0;
/// One pound per gallon [kg/m³].
const PPG_KG_M3: f64 = 119.826_427;
/// One psi per foot [Pa/m].
const PSI_PER_FT_PA_M: f64 = PA_PER_PSI / 0.3048;

/// API RP 13D (2010) §7-8 in its field units, by hand: the frictional pressure gradient
/// [psi/ft] of `gpm` through a pipe (α = 0, diameter `d` in) or an annulus (α = 1, hole
/// `d` and pipe `dp` in) for the readings [`FANN`] and a mud of `ppg`.
fn api_13d_psi_per_ft(alpha: f64, gpm: f64, d: f64, dp: f64, ppg: f64) -> (f64, f64) {
    // The dial readings in lbf/100 ft² (1.066 each), the yield stress from the two lowest.
    let [r600, r300, r6, r3] = FANN.map(|r| 1.066 * r);
    let tau_y = 2.0 * r3 - r6;
    let n = 3.32 * ((r600 - tau_y) / (r300 - tau_y)).log10();
    let k = (r300 - tau_y) / 511f64.powf(n); // lbf sⁿ/100 ft²
    let dh = d - dp;
    let v = 24.51 * gpm / (d * d - dp * dp); // ft/min
    let g = ((3.0 - alpha) * n + 1.0) / ((4.0 - alpha) * n) * (1.0 + alpha / 2.0);
    let shear_rate = 1.6 * g * v / dh; // 1/s
    let tau_w = ((4.0 - alpha) / (3.0 - alpha)).powf(n) * tau_y + k * shear_rate.powf(n);
    let reynolds = ppg * v * v / (19.36 * tau_w);
    let f = if reynolds < 3470.0 - 1370.0 * n {
        16.0 / reynolds
    } else {
        assert!(reynolds > 4270.0 - 1370.0 * n, "a case in the transition");
        (n.log10() + 3.93) / 50.0 / reynolds.powf((1.75 - n.log10()) / 7.0)
    };
    (1.076 * ppg * v * v * f / (1e5 * dh), reynolds)
}

// Independent result: API RP 13D's field-unit formulas by hand (ft/min, in, ppg,
// lbf/100 ft², psi/ft), a turbulent flow inside the 5 in drill pipe (Re_G ≈ 6300) and a
// laminar one in the 8½ in annulus (Re_G ≈ 1100); and the U-tube: with the pumps on and
// nothing moving, the standpipe pressure is the two frictional drops (no nozzles), and the
// ECD at the bit is the mud's density plus the annulus's drop over g and depth.
#[test]
fn the_pumps_friction_follows_api_13d_for_a_herschel_bulkley_mud() {
    let depth = 2700.0;
    let mut c = vertical(depth);
    [
        c.fluid.fann_600,
        c.fluid.fann_300,
        c.fluid.fann_6,
        c.fluid.fann_3,
    ] = FANN;
    c.fluid.pump_rate = PUMP_M3_S;
    let s = &c.string.sections[0];
    let (od, id, hole) = (s.od / INCH_M, s.id / INCH_M, c.fluid.hole_diameter / INCH_M);
    let (gpm, ppg) = (PUMP_M3_S / GPM_M3_S, c.fluid.mud_density / PPG_KG_M3);
    let (pipe, re_pipe) = api_13d_psi_per_ft(0.0, gpm, id, 0.0, ppg);
    let (annulus, re_annulus) = api_13d_psi_per_ft(1.0, gpm, hole, od, ppg);
    let ours_pipe = c.fluid.pipe_flow(s.id);
    let ours_annulus = c.fluid.annular_flow(s.od);
    for (what, ours, re_ours, hand, re_hand) in [
        (
            "pipe",
            ours_pipe.pressure_gradient,
            ours_pipe.reynolds,
            pipe,
            re_pipe,
        ),
        (
            "annulus",
            ours_annulus.pressure_gradient,
            ours_annulus.reynolds,
            annulus,
            re_annulus,
        ),
    ] {
        let ours_psi = ours / PSI_PER_FT_PA_M;
        println!(
            "{what}: {ours_psi:.6} psi/ft (Re_G {re_ours:.0}), API RP 13D by hand {hand:.6} psi/ft (Re_G {re_hand:.0}): {:+.3} %",
            100.0 * (ours_psi / hand - 1.0)
        );
        // The field units' rounded constants (24.51, 1.6, 19.36, 1.076) carry about 0.1 %.
        assert!(
            (ours_psi / hand - 1.0).abs() < 3e-3,
            "{what}: {ours_psi} psi/ft"
        );
        assert!(
            (re_ours / re_hand - 1.0).abs() < 3e-3,
            "{what}: Re {re_ours}"
        );
        // The wall shear the mud puts on the pipe is the conduit's mean, τ = D_h/4 dp/dx.
        let dh = if what == "pipe" {
            s.id
        } else {
            c.fluid.hole_diameter - s.od
        };
        let wall = if what == "pipe" {
            ours_pipe
        } else {
            ours_annulus
        }
        .wall_shear;
        assert!((wall / (0.25 * dh * ours) - 1.0).abs() < 1e-12, "{what}");
    }

    let sim = build(&c, 0.0);
    let out = sim.outputs();
    let standpipe = (pipe + annulus) * depth / 0.3048;
    let ecd = c.fluid.mud_density + annulus * PSI_PER_FT_PA_M / GRAVITY_M_S2;
    println!(
        "standpipe {:.1} psi, by hand {standpipe:.1} psi; ECD at the bit {:.3} kg/m³, by hand {ecd:.3} kg/m³",
        out.standpipe_pressure / PA_PER_PSI,
        out.ecd_bit
    );
    assert!((out.standpipe_pressure / PA_PER_PSI / standpipe - 1.0).abs() < 3e-3);
    assert!((out.ecd_bit / ecd - 1.0).abs() < 1e-4);
}
