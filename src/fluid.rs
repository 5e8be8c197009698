//! Drilling fluid: Bingham-plastic friction losses and wall shear (Eqs. 8-13), used for
//! the steady pressure profiles inside the pipe and in the annulus (Eqs. 21-22), and the
//! pressure drop and jet of the bit nozzles.
//!
//! Flow convention (SPEC §2): the pump drives the mud **down the pipe** and **up the
//! annulus**. Inside, friction lowers the pressure going down (Eq. 8: − loss); in the
//! annulus it raises the pressure going down (Eq. 9: + loss). The inner flow drags the
//! steel down by π τ_wi D_i and the annular flow drags it up by π τ_wo D_o; how these
//! enter the effective force is `mesh.rs`'s business (SPEC §2: the inner shear is internal).
//!
//! Bit nozzles (Bourgoyne et al., *Applied Drilling Engineering*, 1986, ch. 4, flow
//! through jet bit nozzles; also Guo & Liu, *Applied Drilling Circulation Systems*, 2011,
//! Eq. 2.86): nozzle velocity v_n = q / A_n, pressure drop ΔP_bit = ρ q² / (2 C_d² A_n²)
//! with the usual discharge coefficient C_d = 0.95, jet impact force ρ q v_n; the field-unit
//! formulas ΔP = 8.311e-5 ρ q² / (C_d² A_t²) and F_j = 0.01823 C_d q sqrt(ρ ΔP) in SI.
//!
//! Reynolds number of a Bingham plastic: Re = ρ v̄ D_h / μ_a with the apparent viscosity of
//! Bourgoyne et al., *Applied Drilling Engineering* (SPE Textbook Series 2, 1986, §4.6):
//! pipe μ_a = PV + YP·D/(6 v̄), annulus (slot approximation) μ_a = PV + YP·(D_w − D_o)/(8 v̄),
//! which are the field-unit formulas μ_a = μ_p + 6.66 τ_y d/v̄ and μ_p + 5 τ_y (d₂−d₁)/v̄
//! written in SI. Friction factors are the paper's Darcy factors (Eqs. 12-13), laminar
//! 64/Re (pipe) or 96/Re (annulus) up to Re = 2000, Blasius 0.3164/Re^0.25 above 3000,
//! linear interpolation in Re between.
//!
//! A mud given by its Fann readings (`fann_600` > 0) is the Herschel-Bulkley fluid of API
//! RP 13D for the pumps' losses as for the surge (`HerschelBulkley::gradient` of the
//! `rheology` module: generalised Reynolds number, laminar 16/Re_G, turbulent a/Re_G^b), so
//! that the annulus the surge and the ECDs start from is the same mud's; the wall shear is
//! the conduit's mean, D_h/4 times the gradient, as above.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, require_non_negative, require_positive};
use crate::limits::MIN_NOZZLE_AREA_M2;
use crate::rheology::{Conduit, HerschelBulkley};
use model_kit::units::{INCH_M, PA_PER_PSI};

/// Standpipe pressure rating [Pa]: 7500 psi (51.7 MPa), the working pressure of the
/// largest rig mud systems (offshore mud pumps, standpipe manifolds and rotary hoses;
/// land rigs are rated 5000 psi, 34.5 MPa). A computed standpipe pressure above it is
/// legal (the physics holds) but no rig could pump it: a pump rate or nozzle area in the
/// wrong unit, say, so it runs with a warning ([`StandpipeWatch`]).
pub const STANDPIPE_RATING_PA: f64 = 7500.0 * PA_PER_PSI;

/// Watches the standpipe pressure of a run for pressures beyond [`STANDPIPE_RATING_PA`]:
/// one warning each time it rises above the rating, none while it stays there.
#[derive(Debug, Clone, Copy, Default)]
pub struct StandpipeWatch {
    above: bool,
}

impl StandpipeWatch {
    /// The warning when `pressure` [Pa] at `time` [s] has just risen above the rating.
    pub fn observe(&mut self, time: f64, pressure: f64) -> Option<String> {
        let above = pressure > STANDPIPE_RATING_PA;
        let rising = above && !self.above;
        self.above = above;
        rising.then(|| {
            format!(
                "standpipe_pressure = {} Pa ({:.0} psi) at t = {} s: legal but above the {} Pa (7500 psi) rating of the largest rig mud systems, which is suspicious: check pump_rate (m3/s) and bit_nozzle_area (m2); the model runs with it",
                crate::error::number(pressure),
                pressure / PA_PER_PSI,
                crate::error::number(time),
                crate::error::number(STANDPIPE_RATING_PA),
            )
        })
    }
}
/// Reynolds number up to which the flow is laminar.
const RE_LAMINAR: f64 = 2000.0;
/// Reynolds number from which the flow is turbulent.
const RE_TURBULENT: f64 = 3000.0;
/// Discharge coefficient of bit nozzles (Bourgoyne et al. 1986, ch. 4).
pub const NOZZLE_DISCHARGE_COEFFICIENT: f64 = 0.95;

/// The drilling fluid and its circulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Fluid {
    /// Whether the string is in mud at all (false: in air, no buoyancy); `fluid_enabled` in
    /// scenario files and the FMU.
    #[serde(rename = "fluid_enabled", alias = "enabled")]
    pub enabled: bool,
    /// Mud density [kg/m³].
    pub mud_density: f64,
    /// Bingham plastic viscosity PV [Pa·s].
    pub plastic_viscosity: f64,
    /// Bingham yield point YP [Pa].
    pub yield_point: f64,
    /// Pump rate [m³/s].
    pub pump_rate: f64,
    /// Annular pressure at surface (gauge) [Pa].
    pub annulus_back_pressure: f64,
    /// Hole (wellbore) diameter [m].
    pub hole_diameter: f64,
    /// Viscous drag of the mud on the moving pipe, force per length per velocity
    /// [N·s/m²]: the optional damping of SPEC §2. 0 (the default) keeps the paper's model,
    /// which has none.
    pub pipe_drag_coefficient: f64,
    /// Scale of the laminar Couette drag of the mud on the moving and turning pipe
    /// ([`Fluid::couette_damping`]), on with the fluid: 1 (the default) = the formula,
    /// 0 = none.
    pub mud_damping_scale: f64,
    /// Total flow area of the bit nozzles A_n [m²]; 0 = no bit pressure drop.
    pub bit_nozzle_area: f64,
    /// A float valve closes the string's lower end: the pipe's motion sends all the mud it
    /// displaces up the annulus (the `surge` module); false (the default): open end, the
    /// displaced mud splits between bore and annulus while the pumps are off.
    pub float_valve: bool,
    /// Fann 35 dial reading at 600 rpm [1]; > 0: the mud (the pumps' losses and the surge)
    /// is the API RP 13D Herschel-Bulkley fluid of the four readings, 0 (the default): the
    /// Bingham plastic of `plastic_viscosity` and `yield_point`.
    pub fann_600: f64,
    /// Fann 35 dial reading at 300 rpm [1].
    pub fann_300: f64,
    /// Fann 35 dial reading at 6 rpm [1] (0 with `fann_3` = 0: a power-law mud).
    pub fann_6: f64,
    /// Fann 35 dial reading at 3 rpm [1].
    pub fann_3: f64,
}

impl Default for Fluid {
    /// The paper's mud (1.1 g/cm³, PV 20 mPa·s, YP 3 Pa), enabled, no circulation,
    /// in an 8.5-inch hole (the paper gives no hole size).
    fn default() -> Self {
        Fluid {
            enabled: true,
            mud_density: 1100.0,
            plastic_viscosity: 0.020,
            yield_point: 3.0,
            pump_rate: 0.0,
            annulus_back_pressure: 0.0,
            hole_diameter: 8.5 * INCH_M,
            pipe_drag_coefficient: 0.0,
            mud_damping_scale: 1.0,
            bit_nozzle_area: 0.0,
            float_valve: false,
            fann_600: 0.0,
            fann_300: 0.0,
            fann_6: 0.0,
            fann_3: 0.0,
        }
    }
}

/// Friction loss and wall shear of one steady flow.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FlowLoss {
    /// Frictional pressure gradient λ/D_h · ρ v²/2 [Pa/m].
    pub pressure_gradient: f64,
    /// Wall shear stress τ_w = λ/4 · ρ v²/2 [Pa].
    pub wall_shear: f64,
    /// Reynolds number with the Bingham apparent viscosity, or API RP 13D's generalised one
    /// for a Herschel-Bulkley mud [1] (0 without flow).
    pub reynolds: f64,
}

/// Flow through the bit nozzles.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BitFlow {
    /// Pressure drop across the nozzles ΔP_bit = ρ q² / (2 C_d² A_n²) [Pa].
    pub pressure_drop: f64,
    /// Mean nozzle (jet) velocity q / A_n [m/s].
    pub jet_velocity: f64,
}

impl Fluid {
    /// Checks the numbers (only those that matter when the fluid is enabled).
    pub fn validate(&self) -> Result<()> {
        if !self.enabled {
            return Ok(());
        }
        require_positive("mud_density", self.mud_density)?;
        require_positive("plastic_viscosity", self.plastic_viscosity)?;
        require_non_negative("yield_point", self.yield_point)?;
        require_non_negative("pump_rate", self.pump_rate)?;
        require_positive("hole_diameter", self.hole_diameter)?;
        require_non_negative("pipe_drag_coefficient", self.pipe_drag_coefficient)?;
        require_non_negative("mud_damping_scale", self.mud_damping_scale)?;
        require_non_negative("bit_nozzle_area", self.bit_nozzle_area)?;
        if self.bit_nozzle_area > 0.0 && self.bit_nozzle_area < MIN_NOZZLE_AREA_M2 {
            return Err(Error::param(
                "bit_nozzle_area",
                self.bit_nozzle_area,
                "must be 0 (no bit nozzles) or at least 2e-5 m2 (one 7/32-in nozzle, the smallest made)",
            ));
        }
        if self.fann_600 > 0.0 {
            HerschelBulkley::from_fann(self.fann_600, self.fann_300, self.fann_6, self.fann_3)?;
        } else if let Some((name, value)) = [
            ("fann_300", self.fann_300),
            ("fann_6", self.fann_6),
            ("fann_3", self.fann_3),
        ]
        .into_iter()
        .find(|(_, r)| *r != 0.0)
        {
            return Err(Error::param(
                name,
                value,
                "needs fann_600 > 0 (without fann_600 the mud is the Bingham plastic of plastic_viscosity and yield_point: give all four Fann readings or none)",
            ));
        }
        if !self.annulus_back_pressure.is_finite() {
            return Err(Error::param(
                "annulus_back_pressure",
                self.annulus_back_pressure,
                "must be finite",
            ));
        }
        Ok(())
    }

    /// Mud drag coefficient in force, 0 without mud [N·s/m²].
    pub fn effective_drag(&self) -> f64 {
        if self.enabled {
            self.pipe_drag_coefficient
        } else {
            0.0
        }
    }

    /// Viscous drag of the mud on a pipe of outer diameter `od` [m] centred in the hole,
    /// per length, times `mud_damping_scale` (0 without mud): (axial [N·s/m²], torsional
    /// [N·m·s/rad per m]). Laminar Couette flow of a Newtonian fluid of the plastic
    /// viscosity μ = PV between the pipe (radius r_p) and the wall (r_h) at rest: the pipe
    /// moving axially at v feels 2 π μ v / ln(r_h/r_p), turning at ω the moment
    /// 4 π μ ω r_p² r_h² / (r_h² − r_p²) (SPEC §10; Bird, Stewart & Lightfoot, *Transport
    /// Phenomena*, 2002, §2.4 and Example 3.6-3). The yield point adds a resistance that
    /// does not grow with the speed (a Bingham mud sheared across the whole gap feels
    /// about 2 π r_p² τ_y per length in rotation): a friction, not a damping, left out.
    pub fn couette_damping(&self, od: f64) -> (f64, f64) {
        if !self.enabled || od >= self.hole_diameter {
            return (0.0, 0.0);
        }
        let mu = self.mud_damping_scale * self.plastic_viscosity;
        let (rp, rh) = (0.5 * od, 0.5 * self.hole_diameter);
        let axial = 2.0 * std::f64::consts::PI * mu / (rh / rp).ln();
        let torsional = 4.0 * std::f64::consts::PI * mu * rp * rp * rh * rh / (rh * rh - rp * rp);
        (axial, torsional)
    }

    /// The mud's rheology: Herschel-Bulkley from its Fann readings when `fann_600` > 0,
    /// else its Bingham plastic of `plastic_viscosity` and `yield_point`.
    pub fn rheology(&self) -> Result<HerschelBulkley> {
        if self.fann_600 > 0.0 {
            HerschelBulkley::from_fann(self.fann_600, self.fann_300, self.fann_6, self.fann_3)
        } else {
            Ok(HerschelBulkley::bingham(
                self.plastic_viscosity,
                self.yield_point,
            ))
        }
    }

    /// Density of the mud the string sits in (0 when the fluid is disabled) [kg/m³].
    pub fn effective_density(&self) -> f64 {
        if self.enabled { self.mud_density } else { 0.0 }
    }

    /// Flow inside a pipe of inner diameter `id` (Eqs. 8, 10, 12).
    pub fn pipe_flow(&self, id: f64) -> FlowLoss {
        let area = std::f64::consts::FRAC_PI_4 * id * id;
        self.flow(Conduit::Pipe, area, id, 6.0, 64.0)
    }

    /// Flow in the annulus between the hole and a pipe of outer diameter `od` (Eqs. 9, 11, 13).
    pub fn annular_flow(&self, od: f64) -> FlowLoss {
        let dh = self.hole_diameter - od;
        let area = std::f64::consts::FRAC_PI_4 * (self.hole_diameter.powi(2) - od * od);
        self.flow(Conduit::Annulus, area, dh, 8.0, 96.0)
    }

    /// Pressure drop and jet velocity of the bit nozzles (none when `bit_nozzle_area` is 0).
    pub fn bit_flow(&self) -> BitFlow {
        if !self.enabled || self.pump_rate == 0.0 || self.bit_nozzle_area == 0.0 {
            return BitFlow::default();
        }
        let jet_velocity = self.pump_rate / self.bit_nozzle_area;
        BitFlow {
            pressure_drop: self.mud_density * jet_velocity * jet_velocity
                / (2.0 * NOZZLE_DISCHARGE_COEFFICIENT * NOZZLE_DISCHARGE_COEFFICIENT),
            jet_velocity,
        }
    }

    /// Darcy friction factor from the Reynolds number (Eqs. 12-13).
    pub fn friction_factor(reynolds: f64, laminar_constant: f64) -> f64 {
        let laminar = |re: f64| laminar_constant / re;
        let turbulent = |re: f64| 0.3164 / re.powf(0.25);
        if reynolds <= RE_LAMINAR {
            laminar(reynolds)
        } else if reynolds > RE_TURBULENT {
            turbulent(reynolds)
        } else {
            let x = (reynolds - RE_LAMINAR) / (RE_TURBULENT - RE_LAMINAR);
            (1.0 - x) * laminar(RE_LAMINAR) + x * turbulent(RE_TURBULENT)
        }
    }

    fn flow(
        &self,
        conduit: Conduit,
        area: f64,
        hydraulic_diameter: f64,
        yield_divisor: f64,
        laminar: f64,
    ) -> FlowLoss {
        if !self.enabled || self.pump_rate == 0.0 || area <= 0.0 {
            return FlowLoss::default();
        }
        let velocity = self.pump_rate / area;
        if self.fann_600 > 0.0 {
            // A Herschel-Bulkley mud (the readings `validate` accepted; others never reach
            // a model, and would leave the Bingham plastic below).
            if let Ok(mud) = self.rheology() {
                let (gradient, reynolds) =
                    mud.gradient(conduit, velocity, hydraulic_diameter, self.mud_density);
                return FlowLoss {
                    pressure_gradient: gradient,
                    wall_shear: 0.25 * hydraulic_diameter * gradient,
                    reynolds,
                };
            }
        }
        let apparent_viscosity = self.plastic_viscosity
            + self.yield_point * hydraulic_diameter / (yield_divisor * velocity);
        let reynolds = self.mud_density * velocity * hydraulic_diameter / apparent_viscosity;
        // λ ρ v²/2; laminar, λ = C/Re makes it C μ_a v / (2 D_h), written so because μ_a v
        // = PV v + YP D_h / divisor stays finite as v → 0, where Re underflows and C/Re overflows.
        let stress = if reynolds <= RE_LAMINAR {
            laminar
                * (self.plastic_viscosity * velocity
                    + self.yield_point * hydraulic_diameter / yield_divisor)
                / (2.0 * hydraulic_diameter)
        } else {
            Fluid::friction_factor(reynolds, laminar) * 0.5 * self.mud_density * velocity * velocity
        };
        FlowLoss {
            pressure_gradient: stress / hydraulic_diameter,
            wall_shear: stress / 4.0,
            reynolds,
        }
    }
}
