//! Mud rheology (API RP 13D, *Rheology and Hydraulics of Oil-well Drilling Fluids*, 2010,
//! §7-8): a Herschel-Bulkley mud τ = τ_y + K γ̇ⁿ, from the Fann 35 readings R600, R300,
//! R6, R3 of a mud report (τ_y = 1.066 (2 R3 − R6), n = log₂((R600 − τ_y)/(R300 − τ_y)),
//! K = 1.066 (R300 − τ_y)/511ⁿ in lbf/100 ft² and lbf·sⁿ/100 ft², 1.066 lbf/100 ft² =
//! 0.5104 Pa per dial unit); R6 = R3 = 0 is the power law. Without readings the mud is the
//! Bingham plastic of `plastic_viscosity` and `yield_point`, the Herschel-Bulkley fluid
//! with n = 1, K = PV, τ_y = YP. In a pipe (α = 0) or annulus (α = 1, slot) of hydraulic
//! diameter D at mean velocity v: geometry factor G = ((3 − α) n + 1)/((4 − α) n) (1 + α/2),
//! wall shear rate γ̇_w = 8 G v / D, wall stress τ_w = ((4 − α)/(3 − α))ⁿ τ_y + K γ̇_wⁿ,
//! generalised Reynolds number Re_G = 8 ρ v² / τ_w (the field-unit ρ v²/(19.36 τ_w) in SI),
//! laminar below 3470 − 1370 n (gradient 4 τ_w / D, Fanning f = 16 / Re_G), turbulent
//! above 4270 − 1370 n (f = a / Re_G^b, a = (log n + 3.93)/50, b = (1.75 − log n)/7),
//! f linear in Re_G between (as Baker Hughes, *Drilling Fluids Reference Manual*, 2006,
//! ch. 9 writes the transition), gradient 2 f ρ v² / D. The yield stress is regularized
//! as Papanastasiou (1987) does, τ_y (1 − exp(−γ̇_w / γ̇₃)) with γ̇₃ = 5.11 1/s, the
//! lowest shear rate a Fann 35 measures (3 rpm): without it a yield stress gives a surge
//! of about 3 τ_y per gap and length at any speed however small, and a string ringing at
//! rest by mm/s would flicker by bars (a real well's gel, mud compressibility and hole
//! compliance take such motion up). It is within 1 % of the unregularized stress from
//! γ̇_w = 24 1/s on (an annular velocity of about 0.2 m/s in a 2 in gap). For n = 1 the laminar annulus
//! gradient is 12 PV v / h² + 3 YP / h (gap h): Bourgoyne et al.'s slot formula for the
//! laminar annular flow of a Bingham mud (*Applied Drilling Engineering*, 1986, ch. 4).
//!

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// Shear stress of one Fann 35 dial unit with the standard R1-B1-F1 bob and spring
/// [Pa]: 1.066 lbf/100 ft² (API RP 13D).
pub const PA_PER_FANN_DIAL: f64 = 1.066 * 0.478_802_589_8;
/// Wall shear rate of the Fann 35 at 300 rpm [1/s] (1.703 rpm⁻¹ s⁻¹ × 300).
const FANN_300_SHEAR_RATE: f64 = 511.0;
/// The lowest shear rate a Fann 35 measures, at 3 rpm [1/s]: below it the yield stress
/// fades out ([`HerschelBulkley::gradient`]).
pub const FANN_3_SHEAR_RATE: f64 = 5.11;

/// A Herschel-Bulkley mud, τ = τ_y + K γ̇ⁿ (Bingham: n = 1; power law: τ_y = 0).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct HerschelBulkley {
    /// Yield stress τ_y [Pa].
    pub yield_stress: f64,
    /// Flow behaviour index n [1].
    pub flow_index: f64,
    /// Consistency index K [Pa·sⁿ].
    pub consistency: f64,
}

/// Flow behaviour indices n the API RP 13D friction factors are used for [1]: the range
/// of Dodge & Metzner's (1959) chart, which the turbulent f = a/Re_G^b and the transition
/// Reynolds numbers 3470 − 1370 n, 4270 − 1370 n come from. Outside it they are no longer a
/// fit of anything (below n ≈ 1.2e-4 a turns negative; above 2.53 the laminar range ends at
/// a negative Reynolds number); drilling muds lie within 0.2-1.
pub const FLOW_INDEX_RANGE: (f64, f64) = (0.2, 2.0);

/// Where the mud flows: the two conduits of API RP 13D.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Conduit {
    /// Inside a pipe (α = 0).
    Pipe,
    /// A concentric annulus as a slot (α = 1).
    Annulus,
}

impl HerschelBulkley {
    /// The Bingham plastic of plastic viscosity `pv` [Pa·s] and yield point `yp` [Pa].
    pub fn bingham(pv: f64, yp: f64) -> Self {
        HerschelBulkley {
            yield_stress: yp,
            flow_index: 1.0,
            consistency: pv,
        }
    }

    /// API RP 13D (2010) parameters from the Fann 35 dial readings at 600, 300, 6 and
    /// 3 rpm [dial units]; refuses readings no mud gives, and a flow index outside
    /// [`FLOW_INDEX_RANGE`].
    pub fn from_fann(r600: f64, r300: f64, r6: f64, r3: f64) -> Result<Self> {
        let readings = [
            ("fann_600", r600),
            ("fann_300", r300),
            ("fann_6", r6),
            ("fann_3", r3),
        ];
        for (name, r) in readings {
            crate::error::require_non_negative(name, r)?;
        }
        if r600 <= r300 || r300 <= 0.0 {
            return Err(Error::param(
                "fann_600",
                r600,
                &format!(
                    "must exceed fann_300 = {r300} > 0 (a mud's dial reading rises with the speed)"
                ),
            ));
        }
        if r6 > r300 || r3 > r6 {
            return Err(Error::param(
                "fann_6",
                r6,
                &format!("must lie between fann_3 = {r3} and fann_300 = {r300}"),
            ));
        }
        // Yield stress in dial units, the low-shear yield point 2 R3 − R6.
        let tau_y = 2.0 * r3 - r6;
        if tau_y < 0.0 {
            return Err(Error::param(
                "fann_6",
                r6,
                &format!(
                    "gives a negative yield stress 2 fann_3 - fann_6 = {tau_y}: at most twice fann_3 = {r3}"
                ),
            ));
        }
        if tau_y >= r300 {
            return Err(Error::param(
                "fann_3",
                r3,
                "gives a yield stress 2 fann_3 - fann_6 at or above fann_300",
            ));
        }
        let n = ((r600 - tau_y) / (r300 - tau_y)).log2();
        let (lo, hi) = FLOW_INDEX_RANGE;
        if !(lo..=hi).contains(&n) {
            return Err(Error::param(
                "fann_600",
                r600,
                &format!(
                    "gives with fann_300 = {r300} the flow index n = log2((fann_600 - tau_y)/(fann_300 - tau_y)) = {n:.4}, outside [{lo}, {hi}] where API RP 13D's friction factors hold (a drilling mud's n is 0.2-1)"
                ),
            ));
        }
        Ok(HerschelBulkley {
            yield_stress: PA_PER_FANN_DIAL * tau_y,
            flow_index: n,
            consistency: PA_PER_FANN_DIAL * (r300 - tau_y) / FANN_300_SHEAR_RATE.powf(n),
        })
    }

    /// Frictional pressure gradient [Pa/m, the sign of `velocity`] and generalised Reynolds
    /// number of a steady flow at mean velocity `velocity` [m/s] through `conduit` of
    /// hydraulic diameter `diameter` [m] (pipe: its ID; annulus: hole minus pipe), mud
    /// density `density` [kg/m³] (API RP 13D, see the module comment). No flow: 0.
    pub fn gradient(
        &self,
        conduit: Conduit,
        velocity: f64,
        diameter: f64,
        density: f64,
    ) -> (f64, f64) {
        let v = velocity.abs();
        if v == 0.0 {
            return (0.0, 0.0);
        }
        let n = self.flow_index;
        // x^n, without the power for a Bingham mud (n = 1: the open-end split calls it often).
        let pow = |x: f64| if n == 1.0 { x } else { x.powf(n) };
        let alpha = match conduit {
            Conduit::Pipe => 0.0,
            Conduit::Annulus => 1.0,
        };
        let geometry = ((3.0 - alpha) * n + 1.0) / ((4.0 - alpha) * n) * (1.0 + 0.5 * alpha);
        let shear_rate = 8.0 * geometry * v / diameter;
        // Regularized (Papanastasiou 1987): the yield stress fades below the lowest shear
        // rate it is measured at, so a vanishing flow has a vanishing gradient.
        let fade = -(-shear_rate / FANN_3_SHEAR_RATE).exp_m1();
        let wall_stress = fade * pow((4.0 - alpha) / (3.0 - alpha)) * self.yield_stress
            + self.consistency * pow(shear_rate);
        if wall_stress == 0.0 {
            // A flow so slow that its wall stress underflows (a subnormal speed): none, not
            // the 0/0 of its Reynolds number.
            return (0.0, 0.0);
        }
        let reynolds = 8.0 * density * v * v / wall_stress;
        let laminar_end = 3470.0 - 1370.0 * n;
        let turbulent_start = 4270.0 - 1370.0 * n;
        let gradient = if reynolds <= laminar_end {
            4.0 * wall_stress / diameter
        } else {
            let a = (n.log10() + 3.93) / 50.0;
            let b = (1.75 - n.log10()) / 7.0;
            let f = if reynolds >= turbulent_start {
                a / reynolds.powf(b)
            } else {
                let x = (reynolds - laminar_end) / (turbulent_start - laminar_end);
                (1.0 - x) * 16.0 / laminar_end + x * a / turbulent_start.powf(b)
            };
            2.0 * f * density * v * v / diameter
        };
        (gradient.copysign(velocity), reynolds)
    }
}
