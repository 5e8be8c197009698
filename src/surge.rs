//! Surge and swab (SPEC §11): the pressure the moving pipe puts on the hole, from the mud
//! it displaces, per segment at the segment's own velocity (an elastic string's bit moves
//! after its hook), with the pumps' flow added.
//!
//! **Displaced flow.** Take a plane fixed in the hole at a segment. The pipe crossing it at
//! v (+ down) pushes v A_o of steel and bore into the hole below it, so mass conservation
//! gives the upward annular flux Q_a = v A_o − q + Q_p, with q the bore's upward flux
//! *relative to the pipe* (the same all along a rigid pipe, its bore volume fixed) and Q_p
//! the pumps' rate down the bore. Closed end (`float_valve`): q = 0, all displaced mud goes
//! up the annulus. Open end with the pumps off (the top open, as in a trip): q is the flux
//! at which the bore and the annulus, both open at the surface and joined below the bit,
//! give the same frictional pressure drop from the bit to surface (the hydrostatic heads are
//! equal); the bore path includes the bit nozzles, ρ q|q| / (2 C_d² A_n²). With the pumps
//! on, the positive-displacement pump fixes the bore flow (q = −Q_p), so an open end
//! behaves as a closed one.
//!
//! **Clinging (no slip at the pipe wall).** The laminar Newtonian flow in a concentric
//! annulus, u(r) = −Γ r²/(4μ) + A ln r + B with u(r_p) = w (the wall's upward speed, −v) and
//! u(r_h) = 0, carries Q = Γ K_p/μ + w K_w with
//! K_p = π/8 [(r_h⁴ − r_p⁴) − (r_h² − r_p²)² / ln(r_h/r_p)] and
//! K_w = π (r_h² − r_p²) / (2 ln(r_h/r_p)) − π r_p² (Bird, Stewart & Lightfoot, *Transport
//! Phenomena*, 2002, §2.4 and problem 2B.7). So the gradient is that of a fixed-wall
//! annulus carrying the *effective* flux Q_e = Q_a − w K_w = Q_a + v K_w: the clinging of
//! the exact solution, K_w / A_annulus ≈ 0.39-0.5 (Burkhardt's 1961 slot value is about
//! 0.45). The gradient of Q_e follows the mud's rheology below; for a Newtonian mud in
//! laminar flow it is the exact solution's within the slot approximation of API RP 13D
//! (0.35 % for 5 in pipe in an 8½ in hole, `tests/surge.rs`). The same Q_e is used in
//! turbulent flow (Burkhardt's turbulent clinging is larger, 0.1 d_p/d_h + 0.41): a
//! simplification.
//!
//! **Rheology** (API RP 13D, *Rheology and Hydraulics of Oil-well Drilling Fluids*, 2010,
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
//! **What it is and is not.** Surge is the change of the annular pressure the motion makes:
//! the gradient at Q_a (pumps plus motion) minus the gradient at the pumps' flow alone,
//! both by this rheology, summed up the annulus. It is steady flow at each segment's
//! current velocity: no mud compressibility, no pressure waves, no inertia of the mud,
//! no gel breaking (Lal 1983 describes what a transient model adds). It is an output of
//! the model: the string's force balance keeps the circulation of the pumps
//! ([`crate::mesh`]) and the Couette drag of the mud ([`crate::fluid::Fluid::couette_damping`]),
//! so the surge does not act back on the hook load.

use model_kit::units::GRAVITY_M_S2;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::fluid::{Fluid, NOZZLE_DISCHARGE_COEFFICIENT};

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

    /// The mud of `fluid`: Herschel-Bulkley from its Fann readings when `fann_600` > 0,
    /// else its Bingham plastic.
    pub fn of(fluid: &Fluid) -> Result<Self> {
        if fluid.fann_600 > 0.0 {
            Self::from_fann(fluid.fann_600, fluid.fann_300, fluid.fann_6, fluid.fann_3)
        } else {
            Ok(Self::bingham(fluid.plastic_viscosity, fluid.yield_point))
        }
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

/// The exact laminar Newtonian flow of a concentric annulus with a moving inner wall,
/// pipe radius `rp`, hole radius `rh` [m]: (K_p, K_w) of Q = Γ K_p / μ + w K_w [m⁴, m²]
/// (module comment).
pub fn annulus_flow_constants(rp: f64, rh: f64) -> (f64, f64) {
    use std::f64::consts::PI;
    let (rp2, rh2) = (rp * rp, rh * rh);
    let log = (rh / rp).ln();
    let poiseuille = PI / 8.0 * ((rh2 * rh2 - rp2 * rp2) - (rh2 - rp2) * (rh2 - rp2) / log);
    let couette = PI * (rh2 - rp2) / (2.0 * log) - PI * rp2;
    (poiseuille, couette)
}

/// What the surge needs of one segment, constant in time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurgeSegment {
    /// Length Δs [m].
    pub length: f64,
    /// Outer area A_o = π OD²/4 [m²].
    pub outer_area: f64,
    /// Bore area A_i [m²].
    pub bore_area: f64,
    /// Bore diameter ID [m].
    pub bore_diameter: f64,
    /// Annulus area [m²].
    pub annulus_area: f64,
    /// Hydraulic diameter of the annulus, hole minus OD [m].
    pub annulus_diameter: f64,
    /// Clinging flux per pipe speed K_w of the exact annulus solution [m²].
    pub clinging: f64,
}

/// The surge model of a meshed string: segment geometry, the mud, the well's depths.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Surge {
    segments: Vec<SurgeSegment>,
    mud: HerschelBulkley,
    density: f64,
    closed_end: bool,
    /// Total nozzle area of the bit [m²] (0: none).
    nozzle_area: f64,
    /// True vertical depth of each node [m]: Σ Δs cos φ, as the hydrostatic head is summed.
    node_tvd: Vec<f64>,
    /// The casing shoe: measured and vertical depth [m] (None: no shoe).
    shoe: Option<(f64, f64)>,
    enabled: bool,
}

/// Surge results at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SurgeOutputs {
    /// Surge pressure at the bit [Pa; + surge, − swab].
    pub bottom_hole: f64,
    /// Equivalent circulating density at the bit [kg/m³].
    pub ecd_bit: f64,
    /// Equivalent circulating density at the shoe [kg/m³] (0 without a shoe).
    pub ecd_shoe: f64,
    /// Bore flux relative to the pipe, up [m³/s] (open end with the pumps off).
    pub bore_flux: f64,
}

impl Surge {
    /// The surge model of segments `segments` (top down) with inclinations
    /// `inclination` [rad] in `fluid`; `shoe` the casing shoe's (MD, TVD) [m] if any.
    pub fn new(
        segments: Vec<SurgeSegment>,
        inclination: &[f64],
        fluid: &Fluid,
        shoe: Option<(f64, f64)>,
    ) -> Result<Self> {
        let mut node_tvd = vec![0.0; segments.len() + 1];
        for (i, (s, phi)) in segments.iter().zip(inclination).enumerate() {
            node_tvd[i + 1] = node_tvd[i] + s.length * phi.cos();
        }
        Ok(Surge {
            segments,
            mud: HerschelBulkley::of(fluid)?,
            density: fluid.effective_density(),
            closed_end: fluid.float_valve,
            nozzle_area: fluid.bit_nozzle_area,
            node_tvd,
            shoe,
            enabled: fluid.enabled,
        })
    }

    /// The mud's rheology the surge uses.
    pub fn mud(&self) -> &HerschelBulkley {
        &self.mud
    }

    /// True vertical depth of each node [m].
    pub fn node_tvd(&self) -> &[f64] {
        &self.node_tvd
    }

    /// Frictional gradient of the annulus of segment `i` [Pa/m, + pressure rising
    /// downward] for upward flux `flux` [m³/s] past the pipe moving at `v` [m/s, + down].
    fn annulus_gradient(&self, i: usize, flux: f64, v: f64) -> f64 {
        let s = &self.segments[i];
        if s.annulus_area <= 0.0 {
            return 0.0;
        }
        let effective = (flux + v * s.clinging) / s.annulus_area;
        self.mud
            .gradient(
                Conduit::Annulus,
                effective,
                s.annulus_diameter,
                self.density,
            )
            .0
    }

    /// Frictional pressure drop up the bore from the bit to surface for the upward flux
    /// `q` relative to the pipe [m³/s], nozzles included [Pa].
    fn bore_drop(&self, q: f64) -> f64 {
        let pipe: f64 = self
            .segments
            .iter()
            .map(|s| {
                let v = q / s.bore_area;
                self.mud
                    .gradient(Conduit::Pipe, v, s.bore_diameter, self.density)
                    .0
                    * s.length
            })
            .sum();
        let nozzles = if self.nozzle_area > 0.0 {
            let c = NOZZLE_DISCHARGE_COEFFICIENT * self.nozzle_area;
            self.density * q * q.abs() / (2.0 * c * c)
        } else {
            0.0
        };
        pipe + nozzles
    }

    /// Frictional pressure drop up the annulus [Pa] for bore flux `q` (relative to the
    /// pipe, up), pump rate `pump`, segment velocities from node velocities `v`.
    fn annulus_drop(&self, q: f64, pump: f64, v: &[f64]) -> f64 {
        (0..self.segments.len())
            .map(|i| {
                let vs = 0.5 * (v[i] + v[i + 1]);
                let flux = vs * self.segments[i].outer_area - q + pump;
                self.annulus_gradient(i, flux, vs) * self.segments[i].length
            })
            .sum()
    }

    /// The bore flux of an open end with the pumps off: the root of annulus drop − bore
    /// drop, which falls as q rises, bracketed by 0 and the extreme displaced fluxes
    /// (Illinois false position).
    fn open_end_split(&self, v: &[f64]) -> f64 {
        if self.segments.iter().any(|s| s.bore_area <= 0.0) {
            // A solid section (`pipe_id` 0) closes the string: the bore carries nothing.
            return 0.0;
        }
        let displaced =
            (0..self.segments.len()).map(|i| 0.5 * (v[i] + v[i + 1]) * self.segments[i].outer_area);
        let (lo, hi) = displaced.fold((0.0f64, 0.0f64), |(lo, hi), q| (lo.min(q), hi.max(q)));
        if lo == hi {
            return 0.0;
        }
        let f = |q: f64| self.annulus_drop(q, 0.0, v) - self.bore_drop(q);
        let (mut a, mut b) = (lo, hi);
        let (mut fa, mut fb) = (f(a), f(b));
        if fa <= 0.0 {
            return a;
        }
        if fb >= 0.0 {
            return b;
        }
        // Converged when the drops agree to 1e-10 of their spread over the bracket.
        let tolerance = 1e-10 * (fa - fb);
        let mut side = 0;
        for _ in 0..200 {
            let c = (a * fb - b * fa) / (fb - fa);
            let fc = f(c);
            if fc.abs() <= tolerance || b - a <= 1e-15 * (hi - lo) {
                return c;
            }
            // Illinois: halve the end kept twice in a row, so both ends move.
            if fc > 0.0 {
                (a, fa) = (c, fc);
                if side == 1 {
                    fb *= 0.5;
                }
                side = 1;
            } else {
                (b, fb) = (c, fc);
                if side == -1 {
                    fa *= 0.5;
                }
                side = -1;
            }
        }
        0.5 * (a + b)
    }

    /// Fills `surge` [Pa] with the surge pressure at each node (the annular pressure change
    /// the motion makes, 0 at the surface) for node velocities `v` [m/s, + down] and pump
    /// rate `pump` [m³/s]; `annular_pressure` [Pa] is the annulus of the pumps' flow alone
    /// (without the surge), from which the ECDs follow.
    pub fn compute(
        &self,
        v: &[f64],
        pump: f64,
        annular_pressure: &[f64],
        surge: &mut [f64],
    ) -> SurgeOutputs {
        let n = self.segments.len();
        surge[0] = 0.0;
        let moving = v.iter().any(|&x| x != 0.0);
        let q = if !self.enabled || !moving {
            0.0
        } else if self.closed_end || pump > 0.0 {
            -pump
        } else {
            self.open_end_split(v)
        };
        for i in 0..n {
            let change = if self.enabled && moving {
                let vs = 0.5 * (v[i] + v[i + 1]);
                let flux = vs * self.segments[i].outer_area - q;
                let at_rest = self.annulus_gradient(i, pump, 0.0);
                self.annulus_gradient(i, flux, vs) - at_rest
            } else {
                0.0
            };
            surge[i + 1] = surge[i] + change * self.segments[i].length;
        }
        let ecd = |pressure: f64, tvd: f64| {
            if tvd > 0.0 {
                pressure / (GRAVITY_M_S2 * tvd)
            } else {
                0.0
            }
        };
        let bit_pressure = annular_pressure[n] + surge[n];
        let ecd_shoe = match self.shoe {
            None => 0.0,
            Some((md, tvd)) => {
                let bit_md: f64 = self.segments.iter().map(|s| s.length).sum();
                if md >= bit_md {
                    // Below the bit the mud is at rest: its head only.
                    let below = self.density * GRAVITY_M_S2 * (tvd - self.node_tvd[n]);
                    ecd(bit_pressure + below, tvd)
                } else {
                    let mut top = 0.0;
                    let mut i = 0;
                    while i + 1 < n && top + self.segments[i].length < md {
                        top += self.segments[i].length;
                        i += 1;
                    }
                    let x = (md - top) / self.segments[i].length;
                    let at = |p: &[f64]| (1.0 - x) * p[i] + x * p[i + 1];
                    ecd(at(annular_pressure) + at(surge), at(&self.node_tvd))
                }
            }
        };
        SurgeOutputs {
            bottom_hole: surge[n],
            ecd_bit: ecd(bit_pressure, self.node_tvd[n]),
            ecd_shoe,
            bore_flux: q,
        }
    }
}
