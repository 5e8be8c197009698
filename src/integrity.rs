//! Engineering limits of the string (SPEC §9): buckling of the compressed string against
//! the hole wall, and the von Mises stress of the pipe body against the grade's yield.
//!
//! **Buckling.** Critical loads are compressive effective forces (F < 0 is compression;
//! Lubinski's effective force decides buckling, not the real axial force). With I the
//! body's second moment of area, w the buoyed weight per length [N/m], r the radial
//! clearance (hole diameter − pipe OD)/2 and φ the inclination:
//! - inclined straight hole, sinusoidal: Dawson & Paslay (1984, JPT 36(10) 1734-1738),
//!   F_s = 2 sqrt(E I w sin φ / r); helical: Chen, Lin & Cheatham (1990, "Tubing and
//!   casing buckling in horizontal wells", J. Pet. Technol. 42(2) 140-141), F_h = 2√2 sqrt(E I w sin φ / r);
//! - vertical hole: Lubinski (1950, API Drilling and Production Practice) for the onset of
//!   sinusoidal buckling, F_s = 1.94 (E I w²)^(1/3), and the helical load of Chen & Cheatham
//!   for vertical hole, F_h = 5.55 (E I w²)^(1/3) (constants as collected by Cunha 2004,
//!   SPE Drilling & Completion 19(1) 13-19);
//! - curved hole: a compressed string is pressed against the wall by F k as well as by its
//!   weight (He & Kyllingstad 1995, SPE Drilling & Completion 10(1) 10-15; Mitchell 1999,
//!   SPE Journal 4(4) 349-355). We take that literally: the lateral load w sin φ of the
//!   straight-hole criteria becomes the model's own wall contact force (Eq. 4) at the
//!   critical compression, F = c sqrt(E I N(F) / r), c = 2 or 2√2, solved by bisection.
//!   In a build in the vertical plane N = F k + w sin φ, so
//!   F = (c² E I k / 2r)(1 + sqrt(1 + 4 r w sin φ / (c² E I k²))): it reduces to
//!   Dawson-Paslay as k → 0, lies below Mitchell's closed form (4 E I k / r)(1 + sqrt(1 +
//!   r w sin φ / (4 E I k²))) (conservative, by up to a factor 2 in tight builds), and in a
//!   drop section, where the curvature lifts the pipe off the low side, it falls.
//!
//! The critical load of a node is the larger of the inclined/curved and the vertical
//! criterion (the vertical one governs near vertical, where w sin φ → 0). The buckling
//! margin of a node is F_s + F (N): positive while the compression −F stays below the
//! sinusoidal critical load. **Soft-string results beyond helical buckling are not
//! trustworthy**: the model knows no helix, so it misses the extra wall force of the helix
//! (and lock-up) and the bending stress it adds.
//!
//! **Strength.** Per node the triaxial von Mises stress of the pipe body at its inner and
//! outer wall (API TR 5C3 / ISO/TR 10400 §8, Lamé thick-wall stresses), the larger of the
//! two, with the bending stress ±E k OD/2 of a pipe that follows the hole's curvature
//! (wall radius, not tool joints), the torsional shear T r / J and the radial and hoop
//! stresses of the inner and annular (gauge) pressures. Utilisation = σ_vm / yield.

use std::f64::consts::SQRT_2;

use serde::{Deserialize, Serialize};

use crate::drillstring::Section;
use crate::error::{Error, Result};

/// Lubinski's constant of the onset of sinusoidal buckling in vertical hole [1].
const LUBINSKI_SINUSOIDAL: f64 = 1.94;
/// Chen & Cheatham's constant of helical buckling in vertical hole [1].
const CHEN_CHEATHAM_HELICAL_VERTICAL: f64 = 5.55;
/// Relative width at which the bisection for the curved-hole critical load stops.
const BISECTION_TOLERANCE: f64 = 1e-13;
/// Iteration limit of that bisection.
const BISECTIONS: usize = 200;

/// Buckling state of a node.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize, Default)]
#[repr(u8)]
pub enum Buckling {
    /// Compression below the sinusoidal critical load (or tension).
    #[default]
    None = 0,
    /// Sinusoidal (lateral) buckling: compression between the two critical loads.
    Sinusoidal = 1,
    /// Helical buckling: compression at or above the helical critical load.
    Helical = 2,
}

impl Buckling {
    /// Numeric code for CSV output: 0 none, 1 sinusoidal, 2 helical.
    pub fn code(self) -> u8 {
        self as u8
    }
}

/// What is constant per segment for the limits: pipe body, hole, critical loads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentLimits {
    /// Critical compressive effective force of sinusoidal buckling [N, > 0].
    pub critical_sinusoidal: f64,
    /// Critical compressive effective force of helical buckling [N, > 0].
    pub critical_helical: f64,
    /// Outer and inner radius of the pipe body [m].
    pub radii: (f64, f64),
    /// Steel area A_s, inner area A_i and outer area A_o of the body [m²].
    pub areas: (f64, f64, f64),
    /// Polar moment of area J [m⁴].
    pub polar_moment: f64,
    /// Bending stress of a pipe that follows the hole, E k OD / 2 [Pa].
    pub bending_stress: f64,
}

impl SegmentLimits {
    /// Limits of `section` in a hole of diameter `hole_diameter` [m] and curvature
    /// `curvature` [1/m], buoyed weight per length `weight` [N/m]; `contact(F)` is the
    /// wall contact force per length at effective force F (w sin φ in straight hole).
    pub fn new(
        section: &Section,
        hole_diameter: f64,
        curvature: f64,
        weight: f64,
        contact: impl Fn(f64) -> f64,
    ) -> Self {
        let ei = section.young_modulus * section.moment_of_inertia();
        let clearance = 0.5 * (hole_diameter - section.od);
        let (critical_sinusoidal, critical_helical) =
            critical_loads(ei, weight, clearance, contact);
        let quarter = std::f64::consts::FRAC_PI_4;
        SegmentLimits {
            critical_sinusoidal,
            critical_helical,
            radii: (0.5 * section.od, 0.5 * section.id),
            areas: (
                section.steel_area(),
                quarter * section.id * section.id,
                quarter * section.od * section.od,
            ),
            polar_moment: section.polar_moment(),
            bending_stress: section.young_modulus * curvature * 0.5 * section.od,
        }
    }

    /// Von Mises stress [Pa] of the body at effective force `force` [N], inner and annular
    /// pressure `p_in`, `p_out` [Pa] and torque `torque` [N·m]: the largest over the inner
    /// and outer wall and both sides of the bend.
    pub fn von_mises(&self, force: f64, p_in: f64, p_out: f64, torque: f64) -> f64 {
        let (steel, inner, outer) = self.areas;
        let (ro, ri) = self.radii;
        // Real axial force from the effective one (Eq. 2).
        let axial = (force + p_in * inner - p_out * outer) / steel;
        let (ro2, ri2) = (ro * ro, ri * ri);
        let wall = ro2 - ri2;
        // Lamé: (radial, hoop) at the inner and the outer wall.
        let at_inner = (-p_in, (p_in * (ro2 + ri2) - 2.0 * p_out * ro2) / wall);
        let at_outer = (-p_out, (2.0 * p_in * ri2 - p_out * (ro2 + ri2)) / wall);
        [(at_inner, ri), (at_outer, ro)]
            .into_iter()
            .flat_map(|((radial, hoop), r)| {
                let shear = torque * r / self.polar_moment;
                // Bending grows linearly with the distance from the axis.
                let bending = self.bending_stress * r / ro;
                [axial + bending, axial - bending].map(|a| {
                    (0.5 * ((a - hoop).powi(2) + (hoop - radial).powi(2) + (radial - a).powi(2))
                        + 3.0 * shear * shear)
                        .sqrt()
                })
            })
            .fold(0.0, f64::max)
    }
}

/// Critical compressive loads (sinusoidal, helical) [N] of a pipe of bending stiffness
/// `ei` [N·m²] and buoyed weight `weight` [N/m] with radial clearance `clearance` [m];
/// `contact(F)` is the wall contact force per length at effective force F (F < 0
/// compression; w sin φ in straight hole). See the module comment for the criteria.
pub fn critical_loads(
    ei: f64,
    weight: f64,
    clearance: f64,
    contact: impl Fn(f64) -> f64,
) -> (f64, f64) {
    let vertical = (ei * weight * weight).cbrt();
    // F = c sqrt(E I N(−F) / r): F − c sqrt(E I N(−F) / r) is negative at 0 and grows
    // without bound (N grows at most linearly in F), so bisect for its root.
    let inclined = |c: f64| {
        let excess = |load: f64| load - c * (ei * contact(-load) / clearance).sqrt();
        let mut high = c * (ei * weight.abs() / clearance).sqrt() + 1.0;
        while excess(high) < 0.0 {
            high *= 2.0;
        }
        let mut low = 0.0;
        for _ in 0..BISECTIONS {
            let mid = 0.5 * (low + high);
            if excess(mid) < 0.0 {
                low = mid;
            } else {
                high = mid;
            }
            if high - low <= BISECTION_TOLERANCE * high {
                break;
            }
        }
        0.5 * (low + high)
    };
    (
        inclined(2.0).max(LUBINSKI_SINUSOIDAL * vertical),
        inclined(2.0 * SQRT_2).max(CHEN_CHEATHAM_HELICAL_VERTICAL * vertical),
    )
}

/// Checks that every section fits in the hole (buckling needs a clearance).
pub fn validate_clearance(sections: &[Section], hole_diameter: f64) -> Result<()> {
    for s in sections {
        if !(hole_diameter.is_finite() && s.od < hole_diameter) {
            return Err(Error::param(
                "hole_diameter",
                hole_diameter,
                &format!("must exceed the pipe OD {} m of `{}`", s.od, s.name),
            ));
        }
    }
    Ok(())
}

/// Buckling and strength at one node.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NodeLimits {
    /// Sinusoidal critical load (the smaller of the adjacent segments') [N].
    pub critical_sinusoidal: f64,
    /// Helical critical load (the smaller of the adjacent segments') [N].
    pub critical_helical: f64,
    /// Buckling state at the node's effective force.
    pub buckling: Buckling,
    /// Buckling margin F_s + F [N]: < 0 where the node is buckled.
    pub margin: f64,
    /// Von Mises stress (the larger of the adjacent segments' bodies) [Pa].
    pub von_mises: f64,
    /// Von Mises stress over the yield strength [1].
    pub utilisation: f64,
}

/// Limits at a node between the segments `adjacent` (the one above and the one below,
/// where there is one, each with the torque it carries [N·m]) with effective force `force`
/// [N], inner and annular pressure `(p_in, p_out)` [Pa] and the pipe's yield strength
/// `yield_strength` [Pa].
pub fn node_limits(
    adjacent: [Option<(&SegmentLimits, f64)>; 2],
    force: f64,
    (p_in, p_out): (f64, f64),
    yield_strength: f64,
) -> NodeLimits {
    let (mut sinusoidal, mut helical, mut von_mises) = (f64::INFINITY, f64::INFINITY, 0.0f64);
    for (l, torque) in adjacent.into_iter().flatten() {
        sinusoidal = sinusoidal.min(l.critical_sinusoidal);
        helical = helical.min(l.critical_helical);
        von_mises = von_mises.max(l.von_mises(force, p_in, p_out, torque));
    }
    let buckling = if -force >= helical {
        Buckling::Helical
    } else if -force >= sinusoidal {
        Buckling::Sinusoidal
    } else {
        Buckling::None
    };
    NodeLimits {
        critical_sinusoidal: sinusoidal,
        critical_helical: helical,
        buckling,
        margin: sinusoidal + force,
        von_mises,
        utilisation: von_mises / yield_strength,
    }
}
