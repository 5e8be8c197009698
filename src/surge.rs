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
//! 0.45). The gradient of Q_e follows the mud's rheology; for a Newtonian mud in
//! laminar flow it is the exact solution's within the slot approximation of API RP 13D
//! (0.35 % for 5 in pipe in an 8½ in hole, `tests/surge.rs`). The same Q_e is used in
//! turbulent flow (Burkhardt's turbulent clinging is larger, 0.1 d_p/d_h + 0.41): a
//! simplification.
//!
//! **Rheology**: the pressure gradient of that flux in the annulus (and of the bore's
//! flux in the pipe) is the mud's, by API RP 13D ([`crate::rheology`]).
//!
//! **What it is and is not.** Surge is the change of the annular pressure the motion makes:
//! the gradient at Q_a (pumps plus motion) minus the gradient at the pumps' flow alone,
//! both by this rheology, summed up the annulus. It is steady flow at each segment's
//! current velocity: no mud compressibility, no pressure waves, no inertia of the mud,
//! no gel breaking (Lal 1983 describes what a transient model adds). It is an output of
//! the model: the string's force balance keeps the circulation of the pumps (the mesh's
//! hydraulics, which use this module) and the Couette drag of the mud
//! ([`crate::fluid::Fluid::couette_damping`]), so the surge does not act back on the hook
//! load.

use model_kit::units::GRAVITY_M_S2;

use crate::error::Result;
use crate::fluid::{Fluid, NOZZLE_DISCHARGE_COEFFICIENT};
use crate::rheology::{Conduit, HerschelBulkley};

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
            mud: fluid.rheology()?,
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
